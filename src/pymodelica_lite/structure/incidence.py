"""Build the continuous-time system and its incidence graph from a flat model.

Consumes an alias-eliminated `FlatModel`; produces a `ContinuousSystem`: the scalar
residual equations of the continuous part (a dynamic if-equation becomes one residual
per equation of its branches, `if c then r1 else r2`), the continuous unknowns, and the
`IncidenceGraph` whose variables are the unknowns followed by the derivatives that occur
(`der(x)`). Discrete variables, when-equations and assertions are kept aside for the
event handling; parameters, constants, top-level inputs and `time` are known.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..diagnostics import Span
from ..flat import ir as F
from ..flat import names as N
from ..flat.printer import expr as show
from .algorithms import algorithms_as_equations
from .graph import IncidenceGraph


@dataclass(frozen=True, slots=True)
class ScalarEquation:
    """`residual = 0`, with where it came from."""

    residual: F.Expr
    origin: F.EquationOrigin
    span: Span | None
    text: str  # the equation as the user wrote it (for messages)


@dataclass(frozen=True, slots=True)
class DiscreteDefinition:
    """`name = value` outside when, for a discrete variable (Boolean, Integer, enumeration,
    `discrete Real`): it changes only at events (spec 8.6), so it is evaluated at each
    step of the event iteration and at initialization, not solved with the continuous
    equations (where it is known, like a parameter)."""

    name: str
    value: F.Expr
    span: Span | None
    text: str


@dataclass(frozen=True, slots=True)
class ContinuousSystem:
    model: F.FlatModel
    unknowns: tuple[str, ...]  # graph variables 0..n-1
    derivatives: tuple[str, ...]  # graph variables n.. : the names x of der(x), in order
    equations: tuple[ScalarEquation, ...]
    graph: IncidenceGraph
    when_equations: tuple[F.FlatWhenEquation, ...]
    assertions: tuple[F.FlatCallEquation, ...]
    discrete: tuple[str, ...]  # discrete-time unknowns (changed only at events)
    definitions: tuple[DiscreteDefinition, ...] = ()  # discrete variables defined outside when

    def var_name(self, j: int) -> str:
        """The name of graph variable j: an unknown, or `der(x)` of one."""
        n = len(self.unknowns)
        return self.unknowns[j] if j < n else N.derivative(self.derivatives[j - n])

    def derivative_vars(self) -> range:
        """The graph variables that are derivatives (`der(x)` as the model writes it)."""
        return range(len(self.unknowns), self.graph.n_vars)

    def graph_names(self, graph: IncidenceGraph) -> list[str]:
        """The names of the variables of `graph`, this system's graph extended by index
        reduction: the new variables are derivatives of earlier ones."""
        der_to_var = graph.der_to_var()
        names: list[str] = []
        for j in range(graph.n_vars):
            names.append(self.var_name(j) if j < self.graph.n_vars
                         else N.derivative(names[der_to_var[j]]))
        return names


_PRIORITY = {"never": 0, "avoid": 1, "default": 2, "prefer": 3, "always": 4}


def build_system(model: F.FlatModel, priorities: dict[str, int] | None = None,
                 derivatives: dict[str, str] | None = None) -> ContinuousSystem:
    """The continuous system of `model` (see the module docstring). `derivatives` maps x
    to v for each derivative alias v = der(x) (`derivative_alias`): graph variable v is
    then the derivative of x (its `var_to_der` link), and der(x) is v wherever it occurs."""
    unknowns = [v.name for v in model.variables
                if v.variability is F.Variability.CONTINUOUS and v.causality is not F.Causality.INPUT]
    discrete = [v.name for v in model.variables
                if v.variability is F.Variability.DISCRETE and v.causality is not F.Causality.INPUT]
    index = {n: i for i, n in enumerate(unknowns)}
    equations: list[ScalarEquation] = []
    whens: list[F.FlatWhenEquation] = []
    asserts: list[F.FlatCallEquation] = []

    def add(eq):
        match eq:
            case F.FlatEquation(lhs=l, rhs=F.Call(func=f) as r) if f in algorithms:
                equations.append(ScalarEquation(_residual(l, r), eq.origin, eq.span,
                                                f"{show(l)} := ... (the algorithm section)"))
            case F.FlatEquation(lhs=l, rhs=r):
                equations.append(ScalarEquation(_residual(l, r), eq.origin, eq.span,
                                                f"{show(l)} = {show(r)}"))
            case F.FlatIfEquation():
                for res, text in _if_residuals(eq):
                    equations.append(ScalarEquation(res, eq.origin, eq.span, text))
            case F.FlatWhenEquation():
                whens.append(eq)
            case F.FlatCallEquation():
                asserts.append(eq)

    model = algorithms_as_equations(model)
    algorithms = {f.name for f in model.functions if f.kind is F.FunctionKind.ALGORITHM}
    definitions = _discrete_definitions(model, set(discrete))
    defining = {id(eq) for eq, _ in definitions}
    for eq in model.equations:
        if id(eq) not in defining:
            add(eq)
    derivs: list[str] = []
    der_index: dict[str, int] = {x: index[v] for x, v in (derivatives or {}).items()
                                 if x in index and v in index}
    eq_vars: list[tuple[int, ...]] = []
    for se in equations:
        vs: set[int] = set()
        for name, is_der in _occurrences(se.residual):
            if name not in index:
                continue
            if is_der:
                if name not in der_index:
                    der_index[name] = len(unknowns) + len(derivs)
                    derivs.append(name)
                vs.add(der_index[name])
            else:
                vs.add(index[name])
        eq_vars.append(tuple(sorted(vs)))
    n_vars = len(unknowns) + len(derivs)
    var_to_der: list[int | None] = [None] * n_vars
    for name, k in der_index.items():
        var_to_der[index[name]] = k
    prio = priorities or {}
    state_priority = tuple([prio.get(n, 2) for n in unknowns] + [2] * len(derivs))
    fixed = _fixed_chains(model, index, derivatives or {})
    graph = IncidenceGraph(tuple(eq_vars), n_vars, tuple(var_to_der), (), state_priority,
                           declared=len(unknowns), fixed=fixed)
    return ContinuousSystem(model, tuple(unknowns), tuple(derivs), tuple(equations), graph,
                            tuple(whens), tuple(asserts), tuple(discrete),
                            tuple(d for _, d in definitions))


def _fixed_chains(model: F.FlatModel, index: dict[str, int],
                  derivatives: dict[str, str]) -> frozenset[int]:
    """The unknowns with a fixed start value, and those joined to one by equations
    `v = der(x)` or derivative aliases (a mass's s, v and a = der(v) count as fixed when
    one of them is): among equal priorities state selection keeps them
    (`dummy_derivatives`)."""
    parent = {n: n for n in index}

    def find(n: str) -> str:
        while parent[n] != n:
            parent[n] = parent[parent[n]]
            n = parent[n]
        return n

    for eq in model.equations:
        if not isinstance(eq, F.FlatEquation):
            continue
        for a, b in ((eq.lhs, eq.rhs), (eq.rhs, eq.lhs)):
            if isinstance(a, F.Var) and a.name in index and isinstance(b, F.Call) and \
                    b.func == "der" and len(b.args) == 1 and isinstance(b.args[0], F.Var) \
                    and b.args[0].name in index:
                parent[find(a.name)] = find(b.args[0].name)
    for x, v in derivatives.items():
        if x in index and v in index:
            parent[find(v)] = find(x)
    roots = {find(v.name) for v in model.variables if v.name in index
             and isinstance(f := v.attribute("fixed"), F.Lit) and f.value is True}
    return frozenset(j for n, j in index.items() if find(n) in roots)


def _names_now(e: F.Expr) -> set[str]:
    """The variables `e` reads at the current instant: those inside pre() are their values
    before the event (a hysteresis `y = u > 1 or pre(y) and u > -1` defines y)."""
    out: set[str] = set()
    stack = [e]
    while stack:
        x = stack.pop()
        if isinstance(x, F.Var):
            out.add(x.name)
        elif not (isinstance(x, F.Call) and x.func == "pre"):
            stack.extend(F.subexpressions(x))
    return out


def _discrete_definitions(model: F.FlatModel, discrete: set[str]):
    """(equation, definition) for each equation outside when that defines a discrete
    variable explicitly (`v = expr` or `expr = v`, v not in expr), for the discrete
    variables that no when-equation assigns; one definition per variable, the first."""
    assigned = {e.lhs.name for w in model.equations if isinstance(w, F.FlatWhenEquation)
                for _, body in w.branches for e in body
                if isinstance(e, F.FlatEquation) and isinstance(e.lhs, F.Var)}
    free = discrete - assigned
    plain = _definitions_in_order(model, free, oriented=False)
    if len(plain) == sum(isinstance(eq, (F.FlatEquation, F.FlatIfEquation))
                         and _defines_some(eq, free) for eq in model.equations):
        return plain  # every candidate equation defines a variable: nothing to orient
    oriented = _definitions_in_order(model, free, oriented=True)
    return oriented if len(oriented) > len(plain) else plain


def _defines_some(eq, free: set[str]) -> bool:
    """Whether an equation could define a free discrete variable at all."""
    if isinstance(eq, F.FlatIfEquation):
        return _if_definition(eq, free) is not None
    return any(isinstance(t, F.Var) and t.name in free and t.name not in _names_now(v)
               for t, v in ((eq.lhs, eq.rhs), (eq.rhs, eq.lhs)))


def _definitions_in_order(model: F.FlatModel, free: set[str], oriented: bool):
    """The definitions taken equation by equation (the first that can define a variable
    does); with `oriented`, the aliases `a = b` of two free variables are taken last and
    oriented from the member another equation defines."""
    out, seen = [], set()

    def define(eq, target, value) -> None:
        seen.add(target.name)
        out.append((eq, DiscreteDefinition(target.name, value, eq.span,
                                           f"{show(eq.lhs)} = {show(eq.rhs)}")))

    aliases = []  # `a = b` of two free discrete variables: oriented below
    for eq in model.equations:
        if isinstance(eq, F.FlatIfEquation):
            d = _if_definition(eq, free - seen)
            if d is not None:
                seen.add(d.name)
                out.append((eq, d))
            continue
        if not isinstance(eq, F.FlatEquation):
            continue
        if oriented and isinstance(eq.lhs, F.Var) and isinstance(eq.rhs, F.Var) and \
                eq.lhs.name in free and eq.rhs.name in free:
            aliases.append(eq)
            continue
        for target, value in ((eq.lhs, eq.rhs), (eq.rhs, eq.lhs)):
            if isinstance(target, F.Var) and target.name in free and \
                    target.name not in seen and target.name not in _names_now(value):
                define(eq, target, value)
                break
    # a connection set of Boolean signals (`booleanPulse.y = triac.fire1`, `thyristor.fire
    # = triac.fire1`) is oriented from the member another equation defines: taken in
    # their order, the alias would define the source's output and leave its own
    # equation without a variable (S501)
    while aliases:
        rest = []
        for eq in aliases:
            a, b = eq.lhs, eq.rhs
            if (a.name in seen) != (b.name in seen):
                target, value = (b, a) if a.name in seen else (a, b)
                define(eq, target, value)
            else:
                rest.append(eq)
        if len(rest) == len(aliases):
            eq = next((e for e in rest if e.lhs.name not in seen), None)
            if eq is None:
                break  # both sides defined elsewhere: left to the continuous system
            define(eq, eq.lhs, eq.rhs)
            rest.remove(eq)
        aliases = rest
    return out


def _if_definition(eq: F.FlatIfEquation, free: set[str]) -> DiscreteDefinition | None:
    """An if-equation each of whose branches is one equation `v = e_k` of the same free
    discrete variable v (the MSL's digital sources: `if sampling then y = ... else y =
    quiet; end if`): the definition `v = if c_1 then e_1 elseif ... else e_else`."""
    bodies = [b for _, b in eq.branches] + [eq.else_body]
    if not all(len(b) == 1 and isinstance(b[0], F.FlatEquation) and isinstance(b[0].lhs, F.Var)
               for b in bodies):
        return None
    name = bodies[0][0].lhs.name
    if name not in free or any(b[0].lhs.name != name or name in _names_now(b[0].rhs)
                               for b in bodies):
        return None
    value = eq.else_body[0].rhs
    for c, body in reversed(eq.branches):
        value = F.IfExp(c, body[0].rhs, value)
    return DiscreteDefinition(name, value, eq.span, f"{name} = {show(value)}")


def _residual(lhs: F.Expr, rhs: F.Expr) -> F.Expr:
    if isinstance(rhs, F.Lit) and rhs.value == 0:
        return lhs
    if isinstance(lhs, F.Lit) and lhs.value == 0:
        return F.Unary("-", rhs)
    return F.Binary("-", lhs, rhs)


def _body_residuals(body) -> list[F.Expr]:
    """The residuals of one branch of an if-equation, a nested if-equation giving its
    own (IdealSwitchWithArc: `if off then if quenched then ... else ... end if; else`)."""
    out: list[F.Expr] = []
    for e in body:
        if isinstance(e, F.FlatEquation):
            out.append(_residual(e.lhs, e.rhs))
        elif isinstance(e, F.FlatIfEquation):
            out.extend(r for r, _ in _if_residuals(e))
    return out


def _if_residuals(eq: F.FlatIfEquation) -> list[tuple[F.Expr, str]]:
    branches = [(c, _body_residuals(body)) for c, body in eq.branches]
    else_res = _body_residuals(eq.else_body)
    n = min([len(else_res), *(len(r) for _, r in branches)])
    out = []
    for k in range(n):
        res = else_res[k]
        for c, eqs in reversed(branches):
            res = F.IfExp(c, eqs[k], res)
        out.append((res, f"equation {k + 1} of an if-equation"))
    return out


def _occurrences(e: F.Expr):
    """(name, is_derivative) for every variable in `e` (pre(x) is not an occurrence)."""
    stack = [e]
    while stack:
        x = stack.pop()
        match x:
            case F.Var(name=n):
                yield n, False
            case F.Call(func="der", args=(F.Var(name=n),)):
                yield n, True
            case F.Call(func="pre"):
                continue
            case F.Call(args=args):
                stack.extend(args)
            case F.Unary(operand=a):
                stack.append(a)
            case F.Binary(left=a, right=b):
                stack.extend((a, b))
            case F.IfExp(condition=c, then=t, else_=f):
                stack.extend((c, t, f))
            case F.ArrayLit(elements=els):
                stack.extend(els)


def state_priorities(model: F.FlatModel, values: dict[str, object]) -> dict[str, int]:
    """StateSelect of each variable as an integer priority (parameters evaluated)."""
    out = {}
    for v in model.variables:
        ss = v.attribute("stateSelect")
        if ss is None:
            continue
        if isinstance(ss, F.Var):
            ss = values.get(ss.name)
        if isinstance(ss, F.EnumLit):
            out[v.name] = _PRIORITY.get(ss.name, 2)
    return out
