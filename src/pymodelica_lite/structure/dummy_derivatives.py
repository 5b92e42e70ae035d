"""Static state selection by dummy derivatives, honouring `stateSelect`.

Consumes the `IndexReduction` and `Matching` of `pantelides.reduce_index` and produces a
`StateSelection`: the dummy derivatives (derivative variables that become algebraic
unknowns), the states (variables whose derivative stays a derivative) and, per level, the
equations, candidates and choice (`DummyLevel`, for dumps and run-time pivoting). The reduced
system — all equations, original and differentiated, in the unknowns
`StateSelection.unknowns(n_vars)` — is then structurally index 1.

Algorithm: S. E. Mattsson & G. Söderlind (1993), "Index reduction in differential-algebraic
equations using dummy derivatives", SIAM J. Sci. Comput. 14(3), 677–692, on the
structure only (static selection). Level 1 is the set of highest-level equations, with the
highest-derivative variables as candidates. At each level the equations that are derivatives
of others (H_i) get |H_i| dummies: a set of candidates that can be matched to H_i (a
structurally nonsingular square submatrix M_i of dH_i/dz_i). The next level's equations are
the ones H_i was differentiated from, and its candidates the selected dummies with one
derivative less — which keeps the choice consistent (a dummy's derivative is a dummy too).

Priorities: making d a dummy costs the variable p with der(p) = d its place as a state, so
candidates are tried in increasing priority of p; then preferring a p that is itself a
der(x) variable (so that declared variables, derivative aliases `v = der(x)` among them,
rather than der(x) stay states; `IncidenceGraph.declared`); then in increasing highest
priority further down p's chain (a look-ahead: such a dummy makes a preferred variable a
candidate one level down); then trying first the p whose chain has no variable
differentiated in the model's own equations (so that `w = der(phi)` keeps phi a state rather
than `R = cos(phi)`, whose derivative only the index reduction introduced: the rule of
Dymola and OpenModelica, and cos(phi) as a state loses phi's sign and is singular at
phi = 0); then chains without a fixed start value first (among equal priorities Dymola
keeps the variables whose start values are fixed); then trying first the candidates that
occur in the fewest of the level's equations (a body that every rigid constraint of the
level refers to, the hull all the parts are fixed to, keeps its position and angle as
states, and each part's position is computed from it by its own equation); then by index.
Trying candidates greedily in this
order and keeping each one that still extends the level's matching (augmenting path) is
optimal for this order, because the matchable subsets of a level form a transversal matroid
(Edmonds & Fulkerson 1965) — the same greedy as ModelingToolkit.jl's `dummy_derivative_graph!`.
A variable with `always` never becomes a dummy nor loses its state to one; when that leaves a
level short of dummies, or a variable with `never` stays a state, `StateSelectionError` is
raised. (A variable with `always` that never appears differentiated stays algebraic: there is
nothing to select. Whether the static choice stays valid along the trajectory is a numeric
question for the back end.)

Each level's matching runs from the variables with an explicit stack; equations visited by
a failed search are dead for the rest of the level (they form a Hall-violating set no later
path can enter), so a level costs about one pass over its edges.
"""

from __future__ import annotations

from ..diagnostics import InternalError
from .errors import SelectionFailure, StateSelectionError
from .graph import (
    DummyLevel,
    IncidenceGraph,
    IndexReduction,
    Matching,
    StateSelect,
    StateSelection,
)

__all__ = ["select_states"]

_ALWAYS = int(StateSelect.ALWAYS)
_NEVER = int(StateSelect.NEVER)


def select_states(reduction: IndexReduction, matching: Matching) -> StateSelection:
    """Dummy derivatives and states of the reduced graph (Mattsson & Söderlind 1993).

    `matching` is the one `reduce_index` returned; it must match every highest-level
    equation to a highest-derivative variable (the certificate that each level has enough
    candidates). Raises `StateSelectionError` when `stateSelect = always` or `never` cannot
    be honoured by a static selection.
    """
    g = reduction.graph
    _check_certificate(g, matching)
    pred = g.der_to_var()
    diff_to_eq = g.diff_to_eq()
    var_eqs = g.var_eqs()
    level_eqs = [i for i in range(g.n_eqs) if g.eq_to_diff[i] is None] if g.eq_to_diff else []
    candidates = [j for j in range(g.n_vars) if g.var_to_der[j] is None]
    declared = _declared_derivatives(g, diff_to_eq, var_eqs)
    levels: list[DummyLevel] = []
    while True:
        h = [i for i in level_eqs if diff_to_eq[i] is not None]  # H_i
        if not h:
            break
        levels.append(_choose(g, h, candidates, pred, var_eqs, declared))
        level_eqs = [diff_to_eq[i] for i in h]
        candidates = [pred[d] for d in levels[-1].dummies]
    return _finish(g, levels)


# ---------------------------------------------------------------------------------------


def _check_certificate(g: IncidenceGraph, matching: Matching) -> None:
    if len(matching.var_of_eq) != g.n_eqs:
        raise InternalError("select_states: matching and graph differ in size")
    for i in range(g.n_eqs):
        top = not g.eq_to_diff or g.eq_to_diff[i] is None
        j = matching.var_of_eq[i]
        if top and (j is None or g.var_to_der[j] is not None):
            raise InternalError(f"select_states: highest-level equation {i} is not matched "
                                "to a highest derivative (not a reduce_index result?)")


def _declared_derivatives(g: IncidenceGraph, diff_to_eq: list[int | None],
                          var_eqs: list[list[int]]) -> list[bool]:
    """Per variable x: whether der(x) occurs in an equation of the model itself (one that is
    not the derivative of another equation)."""
    declared = [False] * g.n_vars
    for x, k in enumerate(g.var_to_der):
        if k is not None:
            declared[x] = any(diff_to_eq[i] is None for i in var_eqs[k])
    return declared


def _key(g: IncidenceGraph, pred: list[int | None], declared: list[bool], n_eqs: int,
         d: int) -> tuple[int, ...]:
    """Order of trial as a dummy (smallest first): see the module docstring."""
    p = pred[d]
    chain_max, order, k, counting = g.priority(p), 0, p, True
    in_model, fixed = declared[p], p in g.fixed
    while pred[k] is not None:
        # der() links from p down to a declared variable (a derivative alias v = der(x)
        # is declared: it counts as a variable of the model, not as a der(x))
        counting = counting and not (g.declared is not None and k < g.declared)
        order += counting
        k = pred[k]
        chain_max = max(chain_max, g.priority(k))
        in_model = in_model or declared[k]
        fixed = fixed or k in g.fixed
    # among equal priorities, a chain with a fixed start value keeps its state (Dymola)
    return (g.priority(p), -order, chain_max, in_model, fixed, n_eqs, d)


def _choose(g, h, candidates, pred, var_eqs, declared) -> DummyLevel:
    """|h| dummies among `candidates` that can be matched to the equations `h` (the
    structurally nonsingular M_i of Mattsson & Söderlind 1993)."""
    in_level = dict.fromkeys(h, True)
    allowed, blocked = [], []
    for d in candidates:
        if pred[d] is None:
            continue  # not a derivative: cannot be a dummy derivative
        if g.priority(pred[d]) == _ALWAYS or g.priority(d) == _ALWAYS:
            blocked.append(d)
        else:
            allowed.append(d)
    adj = {d: [i for i in var_eqs[d] if i in in_level] for d in allowed}
    allowed = [d for d in allowed if adj[d]]
    allowed.sort(key=lambda d: _key(g, pred, declared, len(adj[d]), d))
    eq_mate: dict[int, int] = {}
    dead: set[int] = set()
    look = dict.fromkeys(allowed, 0)
    chosen: list[int] = []
    for d in allowed:
        if _augment_from_var(d, adj, eq_mate, dead, look):
            chosen.append(d)
            if len(chosen) == len(h):
                return DummyLevel(eqs=tuple(sorted(h)), candidates=tuple(sorted(allowed)),
                                  dummies=tuple(sorted(chosen)))
    short = tuple(i for i in h if i not in eq_mate)
    blocked = [d for d in blocked if any(i in in_level for i in var_eqs[d])]
    if not blocked:
        raise InternalError(f"select_states: equations {short} lack candidates "
                            "(the reduction is not structurally consistent)")
    raise StateSelectionError(short, tuple(sorted({_always_var(g, pred, d) for d in blocked})),
                              SelectionFailure.ALWAYS_CONFLICT)


def _always_var(g: IncidenceGraph, pred: list[int | None], d: int) -> int:
    return pred[d] if g.priority(pred[d]) == _ALWAYS else d


def _augment_from_var(root, adj, eq_mate, dead, look) -> bool:
    """Augmenting path from variable `root` to a free equation of the level (explicit
    stack; look-ahead for a free equation first). A failed search kills what it visited.
    `look[v]` skips v's equations already matched: within a level a matched equation stays
    matched, so the look-ahead costs one pass over each adjacency per level."""
    seen: set[int] = set()
    vars_, path, ptr = [root], [], [-1]  # path[t]: the equation linking vars_[t] onwards
    while vars_:
        v = vars_[-1]
        es = adj[v]
        if ptr[-1] < 0:
            ptr[-1] = 0
            q = look[v]
            while q < len(es) and es[q] in eq_mate:  # (dead equations are all matched)
                q += 1
            look[v] = q
            if q < len(es):
                path.append(es[q])
                for v, e in zip(vars_, path):
                    eq_mate[e] = v
                return True
        p = ptr[-1]
        while p < len(es) and (es[p] in seen or es[p] in dead):
            p += 1
        if p == len(es):
            vars_.pop()
            ptr.pop()
            if path:
                path.pop()
            continue
        e = es[p]
        ptr[-1] = p + 1
        seen.add(e)
        path.append(e)
        vars_.append(eq_mate[e])
        ptr.append(-1)
    dead.update(seen)
    return False


def _finish(g: IncidenceGraph, levels: list[DummyLevel]) -> StateSelection:
    """States: variables with a derivative that is not a dummy, not dummies themselves."""
    dummies = [d for level in levels for d in level.dummies]
    is_dummy = [False] * g.n_vars
    for d in dummies:
        is_dummy[d] = True
    states = tuple(
        j for j, k in enumerate(g.var_to_der)
        if k is not None and not is_dummy[k] and not is_dummy[j]
    )
    if g.state_priority:
        never = tuple(j for j in states if g.priority(j) == _NEVER)
        if never:
            raise StateSelectionError((), never, SelectionFailure.NEVER_IS_STATE)
    return StateSelection(states=states, dummies=tuple(sorted(dummies)), levels=tuple(levels))
