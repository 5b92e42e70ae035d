"""Numeric state selection among the structurally valid dummy-derivative choices.

Consumes the structural state selection (`StateSelection.levels`: for each level of
differentiated equations, the candidate derivatives and the structural choice) and the
residuals as CasADi expressions of every graph variable; produces, at a point of the
solution (or at many points at once), the dummy derivatives whose Jacobian blocks are best
conditioned, and the quality of a given choice.

Mattsson & Söderlind (1993) choose the dummies of each level as columns of the Jacobian
of that level's equations with respect to its candidates that form a nonsingular block;
this is done here by pivoted Gram–Schmidt (largest remaining column first), column norms
scaled by stateSelect (a `prefer` variable is kept as a state unless the alternative is
much better conditioned; `always` never becomes a dummy).

The choice is made per independent block, as the dynamic-dummy-derivative methods of
Mattsson, Olsson & Elmqvist (2000, "Dynamic selection of states in Dymola") do: the
equations and candidates of all levels fall apart into the connected components of their
incidence (a level's equation is joined to the candidates in it, to the equation it was
differentiated from one level down, and a candidate to its integral one level down).
A chain of N relative-state dampers is N blocks of one constraint, not one of N. A block
whose Jacobian entries depend on parameters only is *static*: its choice is made once,
after initialization, and never revisited. Only the *dynamic* blocks (entries that depend
on the unknowns, discrete values, conditions or time, as the pendulum's `2x, 2y`) are
checked along the solution, each on its own few nonzeros, many points per CasADi call;
the Jacobian of the whole model is never formed.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..structure.graph import DummyLevel, IncidenceGraph, StateSelection, level_parts

_WEIGHT = {0: 1e6, 1: 10.0, 2: 1.0, 3: 0.1, 4: 0.0}  # by StateSelect: never .. always
_CONSTANT = 4.0  # weight factor of a candidate whose Jacobian entries are constant


@dataclass(frozen=True, slots=True, eq=False)
class SelectionBlock:
    """One independent part of the choice: its levels (equations, candidates and the
    structural dummies that belong to it, highest level first), the candidates' weights
    per level, whether its Jacobian entries depend on parameters only (`static`), and per
    level where each entry sits in the selector's vector of Jacobian nonzeros: entry
    (rows[k], cols[k]) of the level's (equations x candidates) block is value nz[k]."""

    levels: tuple[DummyLevel, ...]
    weights: tuple[np.ndarray, ...]
    static: bool
    entries: tuple[tuple[np.ndarray, np.ndarray, np.ndarray], ...]


class StateSelector:
    """The numeric choice of dummies, block by block (see the module docstring)."""

    def __init__(self, graph: IncidenceGraph, selection: StateSelection, residual: ca.SX,
                 var_syms: list, p_sym: ca.SX, c_sym: ca.SX, t: ca.SX,
                 n_parameters: int) -> None:
        self.graph = graph
        self.structural = selection
        self.levels = selection.levels
        self.der_to_var = graph.der_to_var()
        self.in_model = _differentiated_in_model(graph)
        self.n_vars = len(var_syms)
        groups = _components(graph, self.levels)
        rows = sorted({i for lv in self.levels for i in lv.eqs})
        cols = sorted({d for lv in self.levels for d in lv.candidates})
        v = ca.vertcat(*var_syms)
        # only the level equations' rows, only the candidates' columns: sparse and small
        jac = ca.jacobian(residual[rows], v[cols]) if rows else ca.SX(0, 0)
        jr, jc = jac.sparsity().get_triplet() if rows else ([], [])
        nz = jac.nz[:] if rows else ca.SX(0, 1)
        # entries that vary along a run: through the unknowns, the discrete values (the
        # rows of p after the parameters), the conditions or time
        varying = ca.vertcat(v, p_sym[n_parameters:], c_sym, t)
        moving = np.zeros(len(jr), dtype=bool)
        if len(jr):
            dep = ca.jacobian_sparsity(nz, varying)
            moving[sorted(set(dep.get_triplet()[0]))] = True
        self._moving = moving
        # entries that are nonzero numbers (the coefficient 1 of b in b = a + R*r)
        pivot = np.array([bool(nz[k].is_constant()) and float(nz[k]) != 0.0
                          for k in range(len(jr))], dtype=bool)
        nz_of: dict[int, list[tuple[int, int]]] = {}  # equation -> (candidate, nonzero)
        for k, (r, c) in enumerate(zip(jr, jc)):
            nz_of.setdefault(rows[r], []).append((cols[c], k))
        var_eqs = graph.var_eqs()
        blocks = []
        for levels in groups:
            static = not any(moving[k] for lv in levels for i in lv.eqs
                             for _, k in nz_of.get(i, ()))
            if not static and _unit_triangular(levels, nz_of, pivot):
                # the structural dummies are solved one by one, each from its own equation
                # with a constant nonzero coefficient (b = a + R*r for b, R = cos(phi) for
                # R, w = der(phi) for der(phi)): their block's determinant is that constant,
                # so the structural choice is valid whatever the motion. The column norms
                # would prefer the hub's angle and position as dummies (the longest
                # columns): a choice that degrades and is re-made again and again
                continue
            if static and len(levels) == 1 and len(levels[0].eqs) > 1:
                # a static level splits further, into the diagonal blocks of its BLT form
                blocks += [self._block([lv], nz_of, static)
                           for lv in _triangular_blocks(levels[0], var_eqs)]
            else:
                blocks.append(self._block(levels, nz_of, static))
        self.blocks = tuple(b for b in blocks if b is not None)
        self.nz_static = np.array(sorted({int(k) for b in self.blocks if b.static
                                          for e in b.entries for k in e[2]}), dtype=int)
        self.nz_dynamic = np.array(sorted({int(k) for b in self.blocks if not b.static
                                           for e in b.entries for k in e[2]}), dtype=int)
        args = [v, p_sym, c_sym, t]
        # ca.vec: one column whatever the shape of the selection (a mapped evaluation is
        # then one column per point)
        self.f_static = ca.Function("selection_static", args,
                                    [ca.vec(nz[self.nz_static.tolist()])]) \
            if len(self.nz_static) else None
        self.f_dynamic = ca.Function("selection_dynamic", args,
                                     [ca.vec(nz[self.nz_dynamic.tolist()])]) \
            if len(self.nz_dynamic) else None
        self.n_nz = len(jr)
        self._maps: dict[int, ca.Function] = {}
        self._perm: dict[tuple[str, ...], np.ndarray] = {}
        self.n_parameters = n_parameters
        self._dynamic = any(not b.static for b in self.blocks)
        # (dummies, parameter values, flags) -> the static blocks' choice (_improve_static)
        self._static_memo: dict[tuple, frozenset[int]] = {}

    # ------------------------------------------------------------------ construction

    def _block(self, levels: list[DummyLevel], nz_of: dict, static: bool):
        """The SelectionBlock of one component (None when it has no choice to make)."""
        if not any(len(lv.candidates) > len(lv.dummies) for lv in levels):
            return None
        entries, weights = [], []
        for lv in levels:
            r, c, k = [], [], []
            at = {d: b for b, d in enumerate(lv.candidates)}
            for a, i in enumerate(lv.eqs):
                for d, q in nz_of.get(i, ()):
                    if d in at:
                        r.append(a)
                        c.append(at[d])
                        k.append(q)
            entries.append((np.array(r, dtype=int), np.array(c, dtype=int),
                            np.array(k, dtype=int)))
            # a candidate whose entries in the level are constant (b = a + R*r in b) is a
            # dummy solved with fixed pivots whatever the motion: rather a dummy than one
            # entering through sin/cos (the angle), which then stays a state
            moving = np.zeros(len(lv.candidates), dtype=bool)
            for col, q in zip(c, k):
                moving[col] |= self._moving[q]
            weights.append(np.array([self._weight(d) * (1.0 if moving[b] else _CONSTANT)
                                     for b, d in enumerate(lv.candidates)]))
        return SelectionBlock(levels=tuple(levels), weights=tuple(weights), static=static,
                              entries=tuple(entries))

    def _weight(self, d: int) -> float:
        """How much a candidate derivative d should become a dummy (the variable whose
        derivative it is stops being a state)."""
        j = self.der_to_var[d]
        pr = self.graph.priority(j) if j is not None and self.graph.state_priority else 2
        w = _WEIGHT.get(int(pr), 1.0)
        k = j
        while k is not None and self.der_to_var[k] is not None:
            k = self.der_to_var[k]
        if k is not None and not self.in_model[k]:
            # a variable the model never differentiates (a rod's rotation matrix, a lever
            # arm: defined by the others): its derivative is a dummy before any other, so
            # that the pivoting compares the variables the model integrates (the rule of
            # dummy_derivatives' static choice)
            w *= 1e3
        declared = self.graph.declared
        if (j is not None and self.der_to_var[j] is not None
                and not (declared is not None and j < declared)):
            # d is the derivative of a der(x) variable: making it the dummy keeps the
            # original variables as states (x, vx rather than x, der(x)). A derivative
            # alias v = der(x) is a declared variable (graph.declared, the rule of
            # dummy_derivatives' `_key`): the factor would cancel its stateSelect (prefer's
            # 0.1 times 10 ties with a default variable's 1)
            w *= 10.0
        return w

    # ------------------------------------------------------------------ queries

    @property
    def switchable(self) -> bool:
        return bool(self.blocks)

    @property
    def dynamic(self) -> bool:
        """Whether some block's choice can change along a run."""
        return self._dynamic

    def valid(self, dummies: tuple[int, ...]) -> bool:
        """States must be variables of the model, not derivatives of them: the integrator
        form x' = xd cannot have der(x) both as a state and as x's derivative."""
        return all(self.der_to_var[j] is None for j in self.selection(dummies).states)

    def graph_values(self, names: tuple[str, ...], x_names, xd_names, z_names,
                     w: np.ndarray) -> np.ndarray:
        """The graph variables' values from w = (x, xd, z) stacked (one column per point),
        for a variant with these names (the permutation is kept per variant)."""
        key = (x_names, z_names)  # the graph order is the same in every variant
        perm = self._perm.get(key)
        if perm is None:
            at = {n: k for k, n in enumerate((*x_names, *xd_names, *z_names))}
            perm = self._perm[key] = np.array([at[n] for n in names], dtype=int)
        return w[perm]

    def improve(self, dummies: tuple[int, ...], values: np.ndarray, p, c, t, *,
                dynamic_only: bool, initial: bool, force: bool,
                below: float) -> tuple[tuple[int, ...], int]:
        """The dummies with each block's choice replaced by that block's best one where
        the current choice is poor (quality below `below`, or always when `initial` or
        `force`) and the best is clearly better (hysteresis: 1.5 times, unless `force`; at the
        `initial` choice any better one is taken).
        Returns the dummies and the number of Jacobian entries evaluated."""
        ds, count = set(dummies), 0
        if not dynamic_only:
            ds, count = self._improve_static(dummies, values, p, c, t, initial=initial,
                                             force=force, below=below)
        if self.dynamic:
            nz, k = self._values_at(values, p, c, t, static=False)
            ds = self._improve_blocks([b for b in self.blocks if not b.static], ds, nz,
                                      initial=initial, force=force, below=below)
            count += k
        out = tuple(sorted(ds))
        return (out if out == dummies or self.valid(out) else dummies), count

    def _improve_static(self, dummies: tuple[int, ...], values, p, c, t, *, initial: bool,
                        force: bool, below: float) -> tuple[set[int], int]:
        """`improve` on the static blocks only, (dummies, entries evaluated). Their entries
        depend on the parameters only, so the choice is remembered per parameter values
        (and dummies): a chain of 1,000 dampers chose in 0.1-0.4 s at every run."""
        key = (dummies, np.asarray(p[:self.n_parameters], dtype=float).tobytes(), initial,
               force, below)
        hit = self._static_memo.get(key)
        if hit is not None:
            return set(hit), 0
        static = [b for b in self.blocks if b.static]
        if not static:
            return set(dummies), 0
        nz = np.zeros(self.n_nz)
        nz[self.nz_static] = np.array(self.f_static(values, p, c, t)).ravel()
        ds = self._improve_blocks(static, set(dummies), nz, initial=initial, force=force,
                                  below=below)
        if len(self._static_memo) >= 32:
            self._static_memo.clear()
        self._static_memo[key] = frozenset(ds)
        return ds, len(self.nz_static)

    def _improve_blocks(self, blocks: list[SelectionBlock], ds: set[int], nz: np.ndarray, *,
                        initial: bool, force: bool, below: float) -> set[int]:
        """The dummies `ds` with the choice of each of `blocks` improved (see `improve`),
        at the Jacobian entries nz."""
        for b in blocks:
            current = _block_quality(b, ds, nz[:, None], self.der_to_var)[0]
            if not (force or initial) and current >= below:
                continue
            best, quality = _block_choice(b, ds, nz, self.der_to_var)
            own = {d for lv in b.levels for d in lv.candidates}
            # hysteresis along the run; the initial choice takes the best one outright
            # (there is no integration to restart yet)
            margin = 1.0 if initial else 1.5
            if best == ds & own or (not force and quality <= margin * current):
                continue
            ds = (ds - own) | best
        return ds

    def wanted(self, dummies: tuple[int, ...], values: np.ndarray, p, c,
               ts: np.ndarray, below: float) -> np.ndarray:
        """The indices of the points (values: one column per point, at times ts) where
        `improve` would switch some dynamic block: its current choice's quality is below
        `below` and its best choice differs and is more than 1.5 times better. One mapped
        evaluation of the dynamic entries, the pivoting vectorized over the points."""
        n = values.shape[1]
        f = self._maps.get(n)
        if f is None:
            f = self._maps[n] = self.f_dynamic.map(n)
        nz = np.zeros((self.n_nz, n))
        out = f(values, np.tile(p, (n, 1)).T, np.tile(c, (n, 1)).T, ts.reshape(1, -1))
        nz[self.nz_dynamic] = np.array(out)
        ds = set(dummies)
        want = np.zeros(n, dtype=bool)
        for b in self.blocks:
            if b.static:
                continue
            current = _block_quality(b, ds, nz, self.der_to_var)
            poor = current < below
            if not poor.any():
                continue
            same, quality = _batch_choice(b, ds, nz[:, poor], self.der_to_var)
            want[np.flatnonzero(poor)[~same & (quality > 1.5 * current[poor])]] = True
        return np.flatnonzero(want)

    def _values_at(self, values, p, c, t, *, static: bool) -> tuple[np.ndarray, int]:
        nz = np.zeros(self.n_nz)
        count = 0
        for f, idx in ((self.f_dynamic, self.nz_dynamic),
                       (self.f_static if static else None, self.nz_static)):
            if f is not None:
                nz[idx] = np.array(f(values, p, c, t)).ravel()
                count += len(idx)
        return nz, count

    def selection(self, dummies: tuple[int, ...]) -> StateSelection:
        """The StateSelection with these dummies (states follow from them)."""
        g = self.graph
        is_dummy = [False] * g.n_vars
        for d in dummies:
            is_dummy[d] = True
        states = tuple(j for j, k in enumerate(g.var_to_der)
                       if k is not None and not is_dummy[k] and not is_dummy[j])
        levels = tuple(DummyLevel(lv.eqs, lv.candidates,
                                  tuple(d for d in lv.candidates if is_dummy[d]))
                       for lv in self.levels)
        return StateSelection(states=states, dummies=tuple(sorted(dummies)), levels=levels)


# --------------------------------------------------------------------------- blocks


def _unit_triangular(levels: list[DummyLevel], nz_of: dict, pivot: np.ndarray) -> bool:
    """Whether on every level the structural dummies can be ordered so that each is solved
    from its own equation through a coefficient that is a nonzero number, the equations
    depending on earlier dummies only (a triangular block with constant diagonal: its
    determinant is a nonzero constant). Peels the equations left with one unsolved dummy,
    as an explicit chain is found; no matching library is needed."""
    for lv in levels:
        dummies = set(lv.dummies)
        if len(dummies) != len(lv.eqs):
            return False
        cols = {i: [(d, k) for d, k in nz_of.get(i, ()) if d in dummies] for i in lv.eqs}
        open_count = {i: len({d for d, _ in c}) for i, c in cols.items()}
        eqs_of: dict[int, list[int]] = {}
        for i, c in cols.items():
            for d in {d for d, _ in c}:
                eqs_of.setdefault(d, []).append(i)
        solved: set[int] = set()
        ready = [i for i in lv.eqs if open_count[i] == 1]
        done = 0
        while ready:
            i = ready.pop()
            if open_count[i] != 1:
                continue
            free = [(d, k) for d, k in cols[i] if d not in solved]
            if len({d for d, _ in free}) != 1 or not all(pivot[k] for _, k in free):
                return False  # its last dummy enters through a coefficient that may vanish
            d = free[0][0]
            solved.add(d)
            open_count[i] = 0
            done += 1
            for e in eqs_of[d]:
                if open_count[e] > 0:
                    open_count[e] -= 1
                    if open_count[e] == 1:
                        ready.append(e)
        if done != len(lv.eqs):
            return False  # a loop among the equations: the diagonal is not the whole story
    return True


def _differentiated_in_model(graph: IncidenceGraph) -> list[bool]:
    """Per variable x: whether der(x) occurs in an equation of the model itself (not only in
    the derivatives the index reduction added)."""
    diff_to_eq = graph.diff_to_eq()
    var_eqs = graph.var_eqs()
    return [k is not None and any(diff_to_eq[i] is None for i in var_eqs[k])
            for k in graph.var_to_der]


def _components(graph: IncidenceGraph, levels) -> list[list[DummyLevel]]:
    """The levels split into connected components (union-find over equations and
    candidates): each component as its levels, restricted to it, highest first."""
    root = level_parts(graph, levels)
    find = root.__getitem__
    comps: dict[tuple[str, int], list[DummyLevel]] = {}
    for lv in levels:
        eqs_of: dict[tuple[str, int], list[int]] = {}
        cands_of: dict[tuple[str, int], list[int]] = {}
        for i in lv.eqs:
            eqs_of.setdefault(find(("e", i)), []).append(i)
        for d in lv.candidates:
            cands_of.setdefault(find(("v", d)), []).append(d)
        dummies = set(lv.dummies)
        for r, eqs in eqs_of.items():
            cands = tuple(cands_of.get(r, ()))
            comps.setdefault(r, []).append(DummyLevel(
                eqs=tuple(eqs), candidates=cands,
                dummies=tuple(d for d in cands if d in dummies)))
    return [comps[r] for r in sorted(comps)]


def _triangular_blocks(lv: DummyLevel, var_eqs) -> list[DummyLevel]:
    """One level split into the diagonal blocks of its block-lower-triangular form with
    respect to its structural dummies (Tarjan's strongly connected components of the
    equations, an equation depending on the one its dummies are matched to), in order;
    each block's candidates are those of its equations that occur in no earlier block.
    Any choice that is nonsingular on every diagonal block leaves the level's matrix
    block triangular with those diagonal blocks, hence nonsingular: the blocks choose
    independently. (A chain of relative-state dampers: N blocks of one constraint, each
    choosing between der(s_rel) and one absolute derivative.) Unsplit when the
    structural dummies cannot be matched to the equations one to one."""
    eqs, dummies = list(lv.eqs), list(lv.dummies)
    d_pos = {d: b for b, d in enumerate(dummies)}
    eq_pos = {i: a for a, i in enumerate(eqs)}
    cands_of: list[list[int]] = [[] for _ in eqs]
    for d in lv.candidates:  # in candidate order
        for i in var_eqs[d]:
            if i in eq_pos:
                cands_of[eq_pos[i]].append(d)
    rows, cols = [], []
    for a, cs in enumerate(cands_of):
        for d in cs:
            if d in d_pos:
                rows.append(a)
                cols.append(d_pos[d])
    # lazy: scipy.sparse takes 0.3 s to import, and a run of a compiled (or cached) model
    # never gets here (benchmarks/startup.py)
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components, maximum_bipartite_matching

    n = len(eqs)
    inc = csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    match = maximum_bipartite_matching(inc, perm_type="column")  # eq -> dummy position
    if np.any(match < 0):
        return [lv]
    eq_of_dummy = np.empty(n, dtype=int)
    eq_of_dummy[match] = np.arange(n)
    dep_r = [a for a, b in zip(rows, cols) if eq_of_dummy[b] != a]
    dep_c = [eq_of_dummy[b] for a, b in zip(rows, cols) if eq_of_dummy[b] != a]
    graph = csr_matrix((np.ones(len(dep_r)), (dep_r, dep_c)), shape=(n, n))
    k, label = connected_components(graph, directed=True, connection="strong")
    order = _topological(k, label, dep_r, dep_c)
    members: list[list[int]] = [[] for _ in range(k)]
    for a in range(n):
        members[label[a]].append(a)
    seen: set[int] = set()
    out = []
    for comp in order:
        block_eqs = tuple(eqs[a] for a in members[comp])
        own = {d for a in members[comp] for d in cands_of[a]}
        cands = tuple(d for d in sorted(own) if d not in seen)
        seen |= own
        free = set(cands)
        out.append(DummyLevel(eqs=block_eqs, candidates=cands,
                              dummies=tuple(d for d in lv.dummies if d in free)))
    return out


def _topological(k: int, label: np.ndarray, dep_r: list[int], dep_c: list[int]) -> list[int]:
    """The k components in an order where a component comes after those its equations
    depend on (Kahn's algorithm on the condensation; ties by number)."""
    after: list[set[int]] = [set() for _ in range(k)]
    indeg = [0] * k
    for a, b in zip(dep_r, dep_c):
        ca_, cb = int(label[a]), int(label[b])
        if ca_ != cb and ca_ not in after[cb]:
            after[cb].add(ca_)
            indeg[ca_] += 1
    ready = [c for c in range(k) if indeg[c] == 0]
    heapq.heapify(ready)
    order = []
    while ready:
        c = heapq.heappop(ready)
        order.append(c)
        for e in sorted(after[c]):
            indeg[e] -= 1
            if indeg[e] == 0:
                heapq.heappush(ready, e)
    return order


def _dense(b: SelectionBlock, k: int, nz: np.ndarray) -> np.ndarray:
    """Level k of block b as (points, equations, candidates) from nz (entries, points)."""
    lv = b.levels[k]
    rows, cols, idx = b.entries[k]
    a = np.zeros((nz.shape[1], len(lv.eqs), len(lv.candidates)))
    a[:, rows, cols] = nz[idx].T
    return a


def _block_quality(b: SelectionBlock, ds: set[int], nz: np.ndarray,
                   der_to_var) -> np.ndarray:
    """The pivot quality (0: singular, 1: orthogonal) of the dummies `ds` in block b, at
    each point (column) of nz: the worst over its levels. Measured as `_block_choice`
    measures its own pick (same weights, same order of pivots, a lower level compared with
    the integrals of the dummies above only), so that the choice it just made rates as
    its quality: with two different measures a fresh best choice can rate below the
    switching threshold at once and the selection flips at every step."""
    q = np.ones(nz.shape[1])
    above: list[int] = []
    for k, lv in enumerate(b.levels):
        forced = [a for a, d in enumerate(lv.candidates) if d in ds]
        if len(forced) != len(lv.eqs):
            return np.zeros(nz.shape[1])
        at = {d: a for a, d in enumerate(lv.candidates)}
        ints = [at[j] for j in (der_to_var[d] for d in above) if j is not None and j in at]
        allowed = np.zeros(len(lv.candidates), dtype=bool)
        allowed[ints or list(range(len(lv.candidates)))] = True
        allowed[forced] = True
        q = np.minimum(q, _forced_quality(_dense(b, k, nz), forced, b.weights[k], allowed))
        above = [lv.candidates[a] for a in forced]
    return q


def _block_choice(b: SelectionBlock, ds: set[int], nz: np.ndarray,
                  der_to_var) -> tuple[set[int], float]:
    """Block b's best dummies at the point nz (a vector), level by level: a lower level
    chooses among the integrals of the dummies chosen above (Mattsson & Söderlind 1993:
    a dummy's integral is a dummy one level down)."""
    chosen: set[int] = set()
    quality = 1.0
    prev: list[int] | None = None
    for k, lv in enumerate(b.levels):
        allc = list(lv.candidates)
        cands = allc
        if prev is not None:
            ints = [der_to_var[d] for d in prev if der_to_var[d] is not None]
            cands = [d for d in ints if d in set(allc)] or allc
        full = _dense(b, k, nz[:, None])[0]
        cols = [allc.index(d) for d in cands]
        w = b.weights[k][cols]
        picked, q = _pivoted(full[:, cols], w, len(lv.dummies))
        prev = sorted(cands[j] for j in picked)
        chosen.update(prev)
        quality = min(quality, q)
    return chosen, quality


def _batch_choice(b: SelectionBlock, ds: set[int], nz: np.ndarray,
                  der_to_var) -> tuple[np.ndarray, np.ndarray]:
    """`_block_choice` at every point (column) of nz at once: whether the best choice
    equals the current dummies `ds`, and its quality. A lower level's columns outside the
    integrals of the dummies picked above are zeroed, which is `_block_choice`'s
    restriction to them (a zero column is never picked while another is not)."""
    pts = nz.shape[1]
    ar = np.arange(pts)
    same = np.ones(pts, dtype=bool)
    quality = np.ones(pts)
    prev: list[np.ndarray] = []  # per pick of the level above: the candidate picked
    prev_cands: list[int] = []
    for k, lv in enumerate(b.levels):
        a = _dense(b, k, nz)
        cands = list(lv.candidates)
        if prev:
            allowed = np.zeros((pts, len(cands)), dtype=bool)
            at = {d: c for c, d in enumerate(cands)}
            for pick in prev:
                for c_above, d in enumerate(prev_cands):
                    j = der_to_var[d]
                    if j is not None and j in at:
                        allowed[pick == c_above, at[j]] = True
            allowed[~allowed.any(axis=1)] = True  # none of them here: all candidates
            a = a * allowed[:, None, :]
        picks, q = _pivoted_batch(a, b.weights[k], len(lv.dummies))
        chosen = np.zeros((pts, len(cands)), dtype=bool)
        for pick in picks:
            chosen[ar, pick] = True
        current = np.array([d in ds for d in cands])
        same &= np.all(chosen == current, axis=1)
        quality = np.minimum(quality, q)
        prev, prev_cands = picks, cands
    return same, quality


def _pivoted_batch(a: np.ndarray, weights: np.ndarray, k: int):
    """`_pivoted` on a batch of blocks a (points, rows, cols): the k picks (each an
    array over the points) and the quality per point."""
    pts = a.shape[0]
    ar = np.arange(pts)
    r = a.copy()
    q = np.ones(pts)
    taken = np.zeros((pts, a.shape[2]), dtype=bool)
    picks = []
    for _ in range(k):
        norms = np.linalg.norm(r, axis=1)
        best = np.where(taken, -1.0, norms).max(axis=1)
        score = norms * weights
        score[taken] = -1.0
        score[:, weights == 0.0] = -0.5  # 'always': only if nothing else is left
        j = np.argmax(score, axis=1)
        nj = norms[ar, j]
        ok = (nj > 1e-300) & (best > 1e-300)
        q = np.where(ok, np.minimum(q, nj / np.where(ok, best, 1.0)), 0.0)
        u = r[ar, :, j] / np.where(ok, nj, 1.0)[:, None]
        r = r - u[:, :, None] * np.einsum("pm,pmk->pk", u, r)[:, None, :]
        taken[ar, j] = True
        picks.append(j)
    return picks, q


def _forced_quality(a: np.ndarray, forced: list[int], weights: np.ndarray,
                    allowed: np.ndarray) -> np.ndarray:
    """`_pivoted`'s quality of the columns `forced` for a batch of blocks a (points, rows,
    cols), vectorized over the points: the forced columns are pivoted in `_pivoted`'s order
    (largest weighted remaining norm first), each pivot compared with the largest remaining
    norm among the `allowed` columns."""
    pts = a.shape[0]
    ar = np.arange(pts)
    r = a.copy()
    q = np.ones(pts)
    pool = np.zeros((pts, a.shape[2]), dtype=bool)
    pool[:, forced] = True
    avail = np.tile(allowed, (pts, 1))
    always = weights == 0.0
    for _ in forced:
        norms = np.linalg.norm(r, axis=1)
        best = np.where(avail, norms, -1.0).max(axis=1)
        score = np.where(pool, norms*weights, -1.0)
        score[pool & always] = -0.5  # 'always': only if nothing else is left
        j = np.argmax(score, axis=1)
        nj = norms[ar, j]
        ok = (nj > 1e-300) & (best > 1e-300)
        q = np.where(ok, np.minimum(q, nj / np.where(ok, best, 1.0)), 0.0)
        u = r[ar, :, j] / np.where(ok, nj, 1.0)[:, None]
        r = r - u[:, :, None] * np.einsum("pm,pmk->pk", u, r)[:, None, :]
        pool[ar, j] = False
        avail[ar, j] = False
    return q


def _pivoted(block: np.ndarray, weights, k: int) -> tuple[list[int], float]:
    """Pick k columns of `block` by pivoted Gram-Schmidt on the weighted columns; the
    quality is the smallest pivot norm of a pick relative to the largest remaining column
    at that step: 1 when each pick was the best available, near 0 when a pick is nearly
    dependent on the earlier ones while another was not."""
    a = np.array(block, dtype=float)
    if a.size == 0 or k == 0:
        return [], 1.0
    w = np.array(weights, dtype=float)
    picked: list[int] = []
    quality = 1.0
    r = a.copy()
    for _ in range(k):
        norms = np.linalg.norm(r, axis=0)
        avail = norms.copy()
        avail[picked] = -1.0
        best = float(avail.max()) if avail.size else 0.0
        score = norms * w
        score[picked] = -1.0
        score[w == 0.0] = -0.5  # 'always': only if nothing else is left
        j = int(np.argmax(score))
        if norms[j] <= 1e-300 or best <= 1e-300:
            return picked + [j], 0.0
        quality = min(quality, norms[j] / best)
        q = r[:, j] / norms[j]
        r = r - np.outer(q, q @ r)
        picked.append(j)
    return picked, quality
