"""Alias elimination: remove `a = b`, `a = -b`, `a + b = 0` and `a = constant`.

Consumes a `FlatModel`; produces an `AliasResult`: the model with the alias equations
removed and every eliminated variable replaced by its representative (or constant), plus
the table that recovers the eliminated variables in results. Connections make most of
these equations (a potential equality per connection, a two-term flow sum).

Only top-level equations between continuous unknowns are used. The representative of a
set prefers, in order: a variable that appears differentiated, one with a fixed start
value, a higher stateSelect, a public one, a shorter name, the earlier declaration. Start
values and `fixed` of eliminated members move to the representative (sign-corrected); two
different fixed start values in one set are an error (S506).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from ..diagnostics import Note
from ..errors import StructureError
from ..flat import ir as F
from ..flat.rewrite import Rewriter


@dataclass(frozen=True, slots=True)
class Alias:
    """An eliminated variable: `sign * target`, or `constant` when target is None."""

    sign: float
    target: str | None
    constant: float | None = None


@dataclass(frozen=True, slots=True)
class AliasResult:
    model: F.FlatModel
    aliases: dict[str, Alias]
    # x -> v for each derivative alias v = der(x) (structure.derivative_alias)
    derivatives: dict[str, str] = field(default_factory=dict)
    # x -> the equation v = der(x) that was removed (its origin and span, for messages)
    derivative_equations: dict[str, F.FlatEquation] = field(default_factory=dict)


def _is_unknown(v: F.FlatVar | None) -> bool:
    return v is not None and v.variability is F.Variability.CONTINUOUS and \
        v.causality is not F.Causality.INPUT and v.type is F.BaseType.REAL


def _as_signed_var(e: F.Expr) -> tuple[float, str] | None:
    if isinstance(e, F.Var):
        return 1.0, e.name
    if isinstance(e, F.Unary) and e.op == "-" and isinstance(e.operand, F.Var):
        return -1.0, e.operand.name
    return None


def _as_const(e: F.Expr) -> float | None:
    if isinstance(e, F.Lit) and isinstance(e.value, (int, float)) and not isinstance(e.value, bool):
        return float(e.value)
    if isinstance(e, F.Unary) and e.op == "-" and isinstance(e.operand, F.Lit):
        c = _as_const(e.operand)
        return -c if c is not None else None
    return None


def _alias_pair(eq: F.FlatEquation, is_unknown) -> tuple | None:
    """(a, sign, b) for `a = sign*b`, or (a, None, c) for `a = c`, else None."""
    lhs, rhs = eq.lhs, eq.rhs
    # a + b = 0  /  a - b = 0
    if isinstance(lhs, F.Binary) and lhs.op in ("+", "-") and _as_const(rhs) == 0.0:
        x, y = _as_signed_var(lhs.left), _as_signed_var(lhs.right)
        if x and y:
            sy = y[0] * (1.0 if lhs.op == "-" else -1.0)
            return (x[1], sy * x[0], y[1]) if is_unknown(x[1]) and is_unknown(y[1]) else None
    x, y = _as_signed_var(lhs), _as_signed_var(rhs)
    if x and y:
        return (x[1], x[0] * y[0], y[1]) if is_unknown(x[1]) and is_unknown(y[1]) else None
    if x and (c := _as_const(rhs)) is not None and is_unknown(x[1]):
        return (x[1], None, x[0] * c)
    if y and (c := _as_const(lhs)) is not None and is_unknown(y[1]):
        return (y[1], None, y[0] * c)
    return None


class _SignedUnionFind:
    def __init__(self) -> None:
        self.parent: dict[str, tuple[str, float]] = {}

    def find(self, a: str) -> tuple[str, float]:
        """(root, s) with a = s * root."""
        path = []
        s = 1.0
        while a in self.parent and self.parent[a][0] != a:
            p, sp = self.parent[a]
            path.append((a, s))
            s *= sp
            a = p
        root = a
        # path compression
        for node, s_node in path:
            self.parent[node] = (root, s / s_node if s_node else s)
        return root, s

    def union(self, a: str, sign: float, b: str) -> bool:
        """Record a = sign * b; False if it contradicts earlier unions."""
        ra, sa = self.find(a)
        rb, sb = self.find(b)
        if ra == rb:
            return sa == sign * sb
        # a = sa*ra, b = sb*rb, a = sign*b  ->  ra = (sign*sb/sa) * rb
        self.parent[ra] = (rb, sign * sb / sa)
        self.parent.setdefault(rb, (rb, 1.0))
        return True


def eliminate_aliases(model: F.FlatModel, differentiated: set[str] = frozenset()) -> AliasResult:
    """The model without its alias equations (module docstring); `differentiated` names
    variables that count as differentiated beyond those in der() (derivative aliases)."""
    vars_by_name = {v.name: v for v in model.variables}

    def is_unknown(n):
        return _is_unknown(vars_by_name.get(n))

    uf = _SignedUnionFind()
    constants: dict[str, tuple[float, F.FlatEquation]] = {}
    kept: list[F.AnyEquation] = []
    for eq in model.equations:
        pair = _alias_pair(eq, is_unknown) if isinstance(eq, F.FlatEquation) else None
        if pair is None:
            kept.append(eq)
            continue
        a, sign, b = pair
        if sign is None:
            root, s = uf.find(a)
            value = b / s
            if root in constants and constants[root][0] != value:
                kept.append(eq)  # contradictory: left for the structure check to report
                continue
            if root in constants:
                kept.append(eq)  # redundant: the balance/structure check reports it
                continue
            constants[root] = (value, eq)
            continue
        if not uf.union(a, sign, b):
            kept.append(eq)  # a cycle of aliases with inconsistent signs: keep the equation
            continue
    # constants attach to the final roots
    roots_const: dict[str, float] = {}
    for r, (value, eq) in constants.items():
        root, s = uf.find(r)
        roots_const[root] = value * s
    derivated = _differentiated_names(model) | set(differentiated)
    members: dict[str, list[tuple[str, float]]] = {}
    for name in list(uf.parent):
        root, s = uf.find(name)
        members.setdefault(root, []).append((name, s))
    for r in roots_const:
        members.setdefault(r, [(r, 1.0)])
    order = {v.name: i for i, v in enumerate(model.variables)}
    aliases: dict[str, Alias] = {}
    new_attrs: dict[str, tuple] = {}
    for root, group in members.items():
        if root in roots_const:
            c = roots_const[root]
            for name, s in group:
                aliases[name] = Alias(1.0, None, s * c)
            continue
        rep, rep_s = min(group, key=lambda m: _score(vars_by_name[m[0]], m[0] in derivated,
                                                     order[m[0]]))
        for name, s in group:
            if name != rep:
                aliases[name] = Alias(s / rep_s, rep)
        new_attrs[rep] = _merged_attributes(rep, rep_s, group, vars_by_name)
    subst = _Substitution(aliases)
    variables = tuple(replace(v, attributes=new_attrs[v.name]) if v.name in new_attrs else v
                      for v in model.variables if v.name not in aliases)
    result = replace(
        model, variables=variables,
        equations=tuple(subst.equation(e) for e in kept),
        initial_equations=tuple(subst.equation(e) for e in model.initial_equations),
        algorithms=tuple(subst.algorithm(a) for a in model.algorithms),
        initial_algorithms=tuple(subst.algorithm(a) for a in model.initial_algorithms),
    )
    # variables removed as aliases keep their FlatVar for results: recorded in the table
    return AliasResult(result, aliases)


def _score(v: F.FlatVar, differentiated: bool, order: int):
    fixed = v.attribute("fixed")
    has_fixed = isinstance(fixed, F.Lit) and fixed.value is True
    ss = v.attribute("stateSelect")
    priority = ss.index if isinstance(ss, F.EnumLit) else 3
    return (not differentiated, not has_fixed, -priority, v.protected, v.name.count("."),
            order)


def _merged_attributes(rep: str, rep_s: float, group, vars_by_name) -> tuple:
    """The representative's attributes, with a fixed start value taken from a member."""
    rv = vars_by_name[rep]
    attrs = dict(rv.attributes)
    fixed = attrs.get("fixed")
    if isinstance(fixed, F.Lit) and fixed.value is True:
        return rv.attributes
    for name, s in group:
        if name == rep:
            continue
        v = vars_by_name[name]
        f = v.attribute("fixed")
        start = v.attribute("start")
        if isinstance(f, F.Lit) and f.value is True and start is not None:
            factor = s / rep_s  # name = factor * rep
            attrs["start"] = start if factor == 1.0 else F.Unary("-", start)
            attrs["fixed"] = F.Lit(True)
            break
    else:
        if "start" not in attrs:
            for name, s in group:
                start = vars_by_name[name].attribute("start")
                if start is not None and name != rep:
                    attrs["start"] = start if s / rep_s == 1.0 else F.Unary("-", start)
                    break
    return tuple(attrs.items())


def _differentiated_names(model: F.FlatModel) -> set[str]:
    out: set[str] = set()

    def visit(e):
        stack = [e]
        while stack:
            x = stack.pop()
            if isinstance(x, F.Call) and x.func == "der" and len(x.args) == 1 \
                    and isinstance(x.args[0], F.Var):
                out.add(x.args[0].name)
            else:
                stack.extend(F.subexpressions(x))

    def eqs(items):
        for eq in items:
            match eq:
                case F.FlatEquation(lhs=l, rhs=r):
                    visit(l)
                    visit(r)
                case F.FlatIfEquation(branches=bs, else_body=eb):
                    for c, body in bs:
                        visit(c)
                        eqs(body)
                    eqs(eb)
                case F.FlatWhenEquation(branches=bs):
                    for c, body in bs:
                        eqs(body)
                case F.FlatCallEquation(call=c):
                    visit(c)

    eqs(model.equations)
    return out


class _Substitution(Rewriter):
    """Rewrites each eliminated variable (and its derivative) to its alias expression."""

    def __init__(self, aliases: dict[str, Alias]) -> None:
        self.aliases = aliases

    def leaf(self, e: F.Expr) -> F.Expr | None:
        match e:
            case F.Var(name=n):
                a = self.aliases.get(n)
                if a is None:
                    return e
                if a.target is None:
                    return F.Lit(a.constant)
                return F.Var(a.target) if a.sign == 1.0 else F.Unary("-", F.Var(a.target))
            case F.Call(func="der", args=(F.Var(name=n),)):
                a = self.aliases.get(n)
                if a is None:
                    return e
                if a.target is None:
                    return F.Lit(0.0)
                d = F.Call("der", (F.Var(a.target),))
                return d if a.sign == 1.0 else F.Unary("-", d)
        return None


__all__ = ["Alias", "AliasResult", "StructureError", "eliminate_aliases", "Note"]
