"""Derivative aliases: `v = der(x)` makes v the derivative of x instead of an equation.

Consumes an `AliasResult` (the model after alias elimination); produces another, whose
model has each top-level equation `v = der(x)` (or `der(x) = v`) between two continuous
unknowns removed and `der(x)` replaced by v everywhere (equations, initial equations,
when-clauses, assertions), and whose `derivatives` table maps x to v. The incidence
(`incidence.build_system`) then links x to v as a variable to its derivative, so index
reduction differentiates through v (`d/dt x = v`, `d/dt v = der(v)`) and v, which keeps
its own attributes (start, fixed, stateSelect, nominal), is a state candidate like any
differentiated variable. This is how Modelica tools read the standard library's relative
states (`v_rel = der(s_rel)` with `stateSelect = prefer` on both) and a mass's
`v = der(s); a = der(v)`: the velocity is the position's derivative, not an unknown that
one more equation defines. Results still hold v, and `der(x)` as v's alias.

The compile driver aliases only the v with `stateSelect = prefer` or `always`, the ones
whose state candidacy the alias is for (`structure.preferred`); an ordinary `v = der(s)`
stays an equation. Aliasing those too would be what the specification allows, but it
changes the level structure of the dummy derivatives that the run-time selection pivots
in (a pendulum's `der(x) = vx` as an equation gives the level of the differentiated
constraint the candidates of both coordinates; as an alias, one level holds only the
structural choice's predecessors), which `backend/dynamic_states.py` would have to
follow first.

Not aliased: `v = der(x)` when v already is the derivative of another variable, when x
already has a derivative alias, or when it would close a cycle (`x = der(v)` after
`v = der(x)`); such equations stay ordinary ones. Sign and scale variants (`v = -der(x)`,
`v = k*der(x)`) stay equations too.
"""

from __future__ import annotations

from dataclasses import replace

from ..flat import ir as F
from ..flat.rewrite import Rewriter
from .alias import Alias, AliasResult, _is_unknown, eliminate_aliases

__all__ = ["eliminate_derivative_aliases"]


def eliminate_derivative_aliases(result: AliasResult,
                                 only: set[str] | None = None) -> AliasResult:
    """`result` with the derivative aliases of its model eliminated (module docstring);
    with `only`, just those whose v is in it (the compile driver passes the variables
    with stateSelect prefer or always: see the module docstring)."""
    model = result.model
    variables = {v.name: v for v in model.variables}

    def unknown(e: F.Expr) -> str | None:
        return e.name if isinstance(e, F.Var) and _is_unknown(variables.get(e.name)) else None

    def derivative(e: F.Expr) -> str | None:
        if isinstance(e, F.Call) and e.func == "der" and len(e.args) == 1:
            return unknown(e.args[0])
        return None

    to_der: dict[str, str] = {}  # x -> v
    of_der: dict[str, str] = {}  # v -> x
    removed: dict[int, str] = {}  # equation index -> x
    for k, eq in enumerate(model.equations):
        if not isinstance(eq, F.FlatEquation):
            continue
        v, x = unknown(eq.lhs), derivative(eq.rhs)
        if v is None or x is None:
            v, x = unknown(eq.rhs), derivative(eq.lhs)
        if v is None or x is None or v == x or x in to_der or v in of_der \
                or (only is not None and v not in only) or _reaches(to_der, v, x):
            continue
        to_der[x], of_der[v] = v, x
        removed[k] = x
    if not to_der:
        return result
    subst = _DerSubstitution(to_der)
    new = replace(
        model,
        equations=tuple(subst.equation(e) for k, e in enumerate(model.equations)
                        if k not in removed),
        initial_equations=tuple(subst.equation(e) for e in model.initial_equations),
        algorithms=tuple(subst.algorithm(a) for a in model.algorithms),
        initial_algorithms=tuple(subst.algorithm(a) for a in model.initial_algorithms),
    )
    eqs = {x: model.equations[k] for k, x in removed.items()}
    # a second `w = der(x)` is now `w = v`, an alias: eliminated in a second pass, whose
    # eliminations the first pass's aliases and the derivative links then go through
    second = eliminate_aliases(new, differentiated=set(to_der))
    if not second.aliases:
        return replace(result, model=new, derivatives=dict(sorted(to_der.items())),
                       derivative_equations=eqs)
    return _merged(result, second, to_der, eqs)


def _merged(first: AliasResult, second: AliasResult, to_der: dict[str, str],
            eqs: dict) -> AliasResult:
    """The aliases of both passes (first-pass targets resolved through the second), and
    each derivative link x -> v as rep(x) -> rep(v); a link whose two ends have different
    signs, or that meets another on the same variable, is an equation again."""
    def resolve(n: str) -> Alias:
        a = second.aliases.get(n)
        return a if a is not None else Alias(1.0, n)

    aliases = dict(second.aliases)
    for n, a in first.aliases.items():
        if a.target is None:
            aliases[n] = a
            continue
        b = resolve(a.target)
        aliases[n] = Alias(a.sign * b.sign, b.target,
                           None if b.constant is None else a.sign * b.constant)
    links: dict[str, str] = {}
    used: set[str] = set()
    back: list[F.FlatEquation] = []
    for x, v in sorted(to_der.items()):
        ax, av = resolve(x), resolve(v)
        if ax.target is not None and av.target is not None and ax.sign == av.sign \
                and ax.target not in links and av.target not in used:
            links[ax.target] = av.target
            used.add(av.target)
            continue
        # written back as the equation it was, in the second pass's variables
        rename = _Rename(second.aliases)
        back.append(replace(eqs.pop(x), lhs=rename.expr(F.Var(v)),
                            rhs=rename.derivative(F.Var(x))))
    model = replace(second.model, equations=second.model.equations + tuple(back))
    kept = {ax: eqs[x] for x in eqs if (ax := resolve(x).target) in links}
    return replace(first, model=model, aliases=aliases, derivatives=dict(sorted(links.items())),
                   derivative_equations=kept)


class _Rename:
    """A variable as its second-pass representative (sign or constant)."""

    def __init__(self, aliases: dict[str, Alias]) -> None:
        self.aliases = aliases

    def expr(self, e: F.Var) -> F.Expr:
        a = self.aliases.get(e.name)
        if a is None:
            return e
        if a.target is None:
            return F.Lit(a.constant)
        return F.Var(a.target) if a.sign == 1.0 else F.Unary("-", F.Var(a.target))

    def derivative(self, e: F.Var) -> F.Expr:
        """der(e) in the representatives' terms."""
        a = self.aliases.get(e.name)
        if a is None:
            return F.Call("der", (e,))
        if a.target is None:
            return F.Lit(0.0)
        d = F.Call("der", (F.Var(a.target),))
        return d if a.sign == 1.0 else F.Unary("-", d)


def _reaches(to_der: dict[str, str], start: str, target: str) -> bool:
    """Whether following derivative links from `start` reaches `target` (a new link
    target -> start would close a cycle)."""
    k, seen = start, set()
    while k in to_der and k not in seen:
        seen.add(k)
        k = to_der[k]
        if k == target:
            return True
    return start == target


class _DerSubstitution(Rewriter):
    """Rewrites `der(x)` to v for each derivative alias (and nothing else)."""

    def __init__(self, to_der: dict[str, str]) -> None:
        self.to_der = to_der

    def leaf(self, e: F.Expr) -> F.Expr | None:
        match e:
            case F.Call(func="der", args=(F.Var(name=n),)) if n in self.to_der:
                return F.Var(self.to_der[n])
        return None
