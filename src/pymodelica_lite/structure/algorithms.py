"""Algorithm sections of a model as equations (spec 11.1.2).

Consumes a `FlatModel`; produces the same model with each algorithm section replaced by
one equation per variable it assigns (an initial algorithm section by initial equations),
`v_k = $algorithm<i>(u...)[k]`, where `$algorithm<i>` is a function made of the section
(`FlatFunction.kind` ALGORITHM; the name only has to differ from the model's functions):
its inputs are the variables the section reads and does not assign (and the derivatives it
reads), its outputs the variables it assigns. As the specification says, an assigned
variable starts each execution at its start value, so the function begins with `v_k :=
start`. Matching and BLT see an algorithm as a block whose equations each involve all its
inputs and outputs; the back end inlines the function.

A section's top-level when-statements that assign discrete variables become when-equations
(their assignments run in order at the event). An assert in a section becomes an output of
its function, the value of its condition where it stands (true where it is not reached),
checked by an assert equation. A discrete variable assigned by a section (outside a
when-statement) is defined by its equation, `d = $algorithm<i>(...)[k]`, which is
evaluated at events (structure/incidence.py, discrete definitions); pre(v) in a section
is v before the event, a known value like a parameter (an edge counter `n := if b and not
pre(b) then pre(n) + 1 else pre(n)`). reinit or terminate outside a top-level
when-statement need event semantics that equations do not give them here: S509 names
them.
"""

from __future__ import annotations

import dataclasses

from ..errors import StructureError
from ..flat import ir as F
from ..flat import names as N

__all__ = ["algorithms_as_equations"]

_NAME = "$algorithm"  # the generated functions' names: `$` keeps them apart from Modelica's


def algorithms_as_equations(model: F.FlatModel) -> F.FlatModel:
    """`model` with its algorithm sections as equations, and its initial algorithm
    sections as initial equations, through functions made of them (see above)."""
    if not model.algorithms and not model.initial_algorithms:
        return model
    variables = {v.name: v for v in model.variables}
    equations = list(model.equations)
    initial = list(model.initial_equations)
    functions = list(model.functions)
    for target, algs, tag in ((equations, model.algorithms, ""),
                              (initial, model.initial_algorithms, "init")):
        for i, alg in enumerate(algs):
            if not tag:  # when-statements of a section: when-equations (see _whens)
                whens, rest = _whens(alg, variables)
                equations.extend(whens)
                alg = dataclasses.replace(alg, statements=rest)
                if not rest:
                    continue
            fn, eqs = _as_function(alg, f"{_NAME}{tag}{i}", variables, initial=bool(tag))
            functions.append(fn)
            target.extend(eqs)
    return dataclasses.replace(model, equations=tuple(equations),
                               initial_equations=tuple(initial), functions=tuple(functions),
                               algorithms=(), initial_algorithms=())


def _computed_at_initialization(v: F.FlatVar) -> bool:
    """A parameter without binding and with `fixed = false` (initialization computes it)."""
    fixed = v.attribute("fixed")
    return v.variability is F.Variability.PARAMETER and v.binding is None and \
        isinstance(fixed, F.Lit) and fixed.value is False


def _whens(alg: F.FlatAlgorithm, variables: dict):
    """The top-level when-statements of an algorithm section whose branches only assign
    discrete variables (or reinit states, or terminate) as when-equations, and the other
    statements. A when-statement acts at its events only, on discrete variables, so it
    does not depend on the rest of the section, and its assignments run in order, as a
    when-equation's actions do (backend/events.py)."""
    whens, rest = [], []
    origin = F.EquationOrigin(F.OriginKind.DECLARED, "algorithm")
    for st in alg.statements:
        if not isinstance(st, F.FlatWhenStatement):
            rest.append(st)
            continue
        branches = []
        for cond, body in st.branches:
            eqs = []
            for b in body:
                match b:
                    case F.FlatAssign(target=F.Var(name=n), value=v) if n in variables and \
                            variables[n].variability is F.Variability.DISCRETE:
                        eqs.append(F.FlatEquation(F.Var(n), v, origin, b.span))
                    case F.FlatCallStatement(call=F.Call(func="reinit" | "terminate") as c):
                        eqs.append(F.FlatCallEquation(c, origin, b.span))
                    case _:
                        raise StructureError(
                            "S509", "inside a when-statement of an algorithm section only "
                                    "assignments to discrete variables, reinit and terminate "
                                    "can be simulated yet", b.span or st.span,
                            hint="write it as a when-equation")
            branches.append((cond, tuple(eqs)))
        whens.append(F.FlatWhenEquation(tuple(branches), origin, st.span))
    return whens, rest


def _as_function(alg: F.FlatAlgorithm, name: str, variables: dict, *,
                 initial: bool = False):
    assigned: dict[str, object] = {}  # name -> span of its first assignment
    read: list[F.Expr] = []
    asserts: dict[str, F.FlatCallStatement] = {}  # the output standing for each assert
    statements = _lift_asserts(alg.statements, asserts)
    _scan(statements, assigned, read, alg.span)
    for n, where in assigned.items():
        v = variables.get(n)
        if n in asserts:
            continue
        if initial and v is not None and _computed_at_initialization(v):
            continue  # an initial algorithm computes a fixed = false parameter (spec 8.6)
        if v is None or v.variability not in (F.Variability.CONTINUOUS,
                                              F.Variability.DISCRETE):
            raise StructureError(
                "S509", f"the algorithm assigns '{n}', which is not a variable of the model "
                        f"that an algorithm can compute", where or alg.span,
                hint="parameters and constants get their values from bindings")
    inputs: list[F.Expr] = []
    seen: set[str] = set()
    for e in read:
        key = _input_name(e)
        if key not in seen and not (isinstance(e, F.Var) and e.name in assigned):
            seen.add(key)
            inputs.append(e)
    start = [F.FlatAssign(F.Var(n), F.Lit(True) if n in asserts else _start(variables[n]),
                          alg.span) for n in assigned]
    fn = F.FlatFunction(
        name, tuple(F.FunctionParam(_input_name(e), F.BaseType.REAL) for e in inputs),
        tuple(F.FunctionParam(n, F.BaseType.BOOLEAN if n in asserts else F.BaseType.REAL)
              for n in assigned), (),
        (*start, *statements), alg.span, kind=F.FunctionKind.ALGORITHM)
    origin = F.EquationOrigin(F.OriginKind.DECLARED, "algorithm")
    eqs: list = []
    for k, n in enumerate(assigned, 1):
        value = F.Call(name, tuple(inputs), k)
        if n in asserts:  # assert(cond, ...) of the section: its condition is an output
            st = asserts[n]
            eqs.append(F.FlatCallEquation(F.Call("assert", (value, *st.call.args[1:])),
                                          origin, st.span))
        else:
            eqs.append(F.FlatEquation(F.Var(n), value, origin, alg.span))
    return fn, eqs


def _lift_asserts(stmts, found: dict) -> tuple:
    """`stmts` with each assert(condition, message, level) replaced by the assignment of
    its condition to a new output `$assert<k>` (true where the assert is not reached), so
    that the model checks it as an assert equation on the section's result."""
    out = []
    for st in stmts:
        match st:
            case F.FlatCallStatement(call=F.Call(func="assert", args=(cond, *_))):
                n = f"$assert{len(found)}"
                found[n] = st
                out.append(F.FlatAssign(F.Var(n), cond, st.span))
            case F.FlatIfStatement(branches=bs, else_body=eb):
                out.append(dataclasses.replace(
                    st, branches=tuple((c, _lift_asserts(b, found)) for c, b in bs),
                    else_body=_lift_asserts(eb, found)))
            case F.FlatForStatement(body=body) | F.FlatWhileStatement(body=body):
                out.append(dataclasses.replace(st, body=_lift_asserts(body, found)))
            case _:
                out.append(st)
    return tuple(out)


def _input_name(e: F.Expr) -> str:
    return e.name if isinstance(e, F.Var) else N.derivative(e.args[0].name)


def _start(v: F.FlatVar) -> F.Expr:
    s = v.attribute("start")
    return s if s is not None else F.Lit(0.0)


def _scan(stmts, assigned: dict, read: list[F.Expr], span) -> None:
    for st in stmts:
        match st:
            case F.FlatAssign(target=F.Var(name=n), value=v):
                _reads(v, read, st.span)
                assigned.setdefault(n, st.span)
            case F.FlatIfStatement(branches=branches, else_body=else_body):
                for c, body in branches:
                    _reads(c, read, st.span)
                    _scan(body, assigned, read, span)
                _scan(else_body, assigned, read, span)
            case F.FlatWhileStatement(condition=c, body=body):
                _reads(c, read, st.span)
                _scan(body, assigned, read, span)
            case F.FlatWhenStatement() | F.FlatCallStatement(
                    call=F.Call(func="reinit" | "terminate")):
                raise StructureError("S509", "when-statements inside other statements, reinit "
                                             "and terminate in algorithm sections are not yet "
                                             "supported by the simulator", st.span or span,
                                     hint="write them as equations (when-equations in an "
                                          "equation section)")
            case _:
                raise StructureError("S509", f"{type(st).__name__} in an algorithm section is "
                                             f"not yet supported by the simulator",
                                     getattr(st, "span", None) or span)


def _reads(e: F.Expr, read: list[F.Expr], span) -> None:
    stack = [e]
    while stack:
        x = stack.pop()
        if isinstance(x, F.Var):
            read.append(x)
        elif isinstance(x, F.Call) and x.func == "der" and isinstance(x.args[0], F.Var):
            read.append(x)
        elif isinstance(x, F.Call) and x.func == "pre":
            continue  # the value before the event: known, like a parameter, not an input
        else:
            stack.extend(reversed(F.subexpressions(x)))
