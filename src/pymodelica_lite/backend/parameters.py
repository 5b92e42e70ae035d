"""Parameter values of a flat model, numerically (R7xx on failure).

Consumes a `FlatModel` and overrides; produces `{name: value}` for every parameter and
constant: bindings are evaluated in dependency order (a parameter bound to an expression
of others follows them, unless it is overridden itself), by the evaluator of flat
expressions that the front end uses too (`flat.evaluate`); a binding that calls a
Modelica function is evaluated through its CasADi form. Parameters without a binding
take their start value (spec 4.9.4), with a warning; one with neither is an error (R701),
not an invented 0; `fixed = false` parameters are computed by initialization and start
from their start value (default 0) here.
"""

from __future__ import annotations

import math
import warnings

import casadi as ca

from ..diagnostics import Note
from ..errors import ParameterError
from ..externals import EXTERNALS
from ..flat import ir as F
from ..flat.evaluate import Undefined, evaluate
from .symbolic import SymbolContext, to_sx


def parameter_names(model: F.FlatModel) -> list[str]:
    return [v.name for v in model.variables
            if v.variability in (F.Variability.PARAMETER, F.Variability.CONSTANT)]


def _py(value) -> float:
    if isinstance(value, F.EnumLit):
        return float(value.index)
    if isinstance(value, bool):
        return 1.0 if value else 0.0
    return float(value)


def evaluate_parameters(model: F.FlatModel, overrides: dict[str, float] | None = None,
                        functions=None) -> dict[str, float]:
    """Numeric values (floats; Booleans 0/1, enumerations their index)."""
    overrides = dict(overrides or {})
    # String parameters appear only in messages (never in numeric equations): no value here
    params = {v.name: v for v in model.variables
              if v.variability in (F.Variability.PARAMETER, F.Variability.CONSTANT)
              and v.type is not F.BaseType.STRING}
    for name in overrides:
        if name not in params:
            close = [n for n in params if n.endswith(name)][:5]
            raise ParameterError("R702", f"'{name}' is not a parameter of {model.name}", None,
                                 hint=("did you mean " + ", ".join(close) + "?") if close else
                                 "list the parameters with 'pml flatten'")
    values: dict[str, float] = {}
    state: dict[str, int] = {}
    fn_table = {f.name: f for f in (functions if functions is not None else model.functions)}
    objects = dict(model.external_objects)

    def value_of(name: str) -> float:
        if name in values:
            return values[name]
        if state.get(name) == 1:
            raise ParameterError("R701", f"the value of parameter '{name}' depends on itself",
                                 params[name].span)
        state[name] = 1
        v = params[name]
        if name in overrides:
            x = _py(overrides[name])
        elif v.binding is not None:
            x = _eval(v.binding, v)
        else:
            start = v.attribute("start")
            fixed = v.attribute("fixed")
            computed = isinstance(fixed, F.Lit) and fixed.value is False
            if start is None and not computed:
                raise ParameterError(
                    "R701", f"the parameter '{name}' has no value: it has neither a binding "
                            f"nor a start value", v.span,
                    hint=f"give it a value in its declaration or a modifier, or set it "
                         f"for a run with --override {name}=...")
            # a parameter computed by initialization (fixed = false) starts from its start
            # value, by default 0 (spec 4.9.4); one with only a start value takes it, with a
            # warning, as Modelica tools do
            x = _eval(start, v) if start is not None else 0.0
            if not computed:
                warnings.warn(f"parameter '{name}' has no value; using its start value {x}",
                              stacklevel=3)
        values[name] = x
        state[name] = 2
        return x

    def _eval(e: F.Expr, v: F.FlatVar) -> float:
        def variable(d: str) -> float:
            if d not in params:
                raise ParameterError(
                    "R701", f"the binding of parameter '{v.name}' uses '{d}', which is not a "
                            f"parameter", v.span, notes=[Note("declared here", v.span)])
            return value_of(d)

        try:
            x = _py(evaluate(e, variable))
        except Undefined as exc:
            if not _calls_a_function(e, fn_table):
                raise ParameterError("R701", f"cannot evaluate the value of '{v.name}': {exc}",
                                     v.span) from None
            x = _eval_through_functions(e, v, variable, fn_table, objects)
        if math.isnan(x):
            raise ParameterError("R701", f"the value of parameter '{v.name}' is not a number",
                                 v.span)
        return x

    for name in params:
        value_of(name)
    return values


def _calls_a_function(e: F.Expr, fn_table) -> bool:
    stack = [e]
    while stack:
        x = stack.pop()
        if isinstance(x, F.Call) and (x.func in fn_table or x.func in EXTERNALS):
            return True
        stack.extend(F.subexpressions(x))
    return False


def _eval_through_functions(e: F.Expr, v: F.FlatVar, variable, fn_table,
                            objects=None) -> float:
    """A binding that calls Modelica functions: their bodies run as the model's equations
    do, symbolically (backend/symbolic.py, inline_call), then the expression is evaluated.
    The binding is made a CasADi function of the parameters it uses once per expression
    (`_compiled`): a re-simulation with other parameter values then only evaluates it
    (inlining a table function's loops and branches again took 1 s of every run of the
    naval boat)."""
    names = tuple(sorted(F.variable_names(e)))
    values = [variable(d) for d in names]
    f = _compiled(e, names, fn_table, v, objects)
    try:
        if f is not None:
            return float(f(values))
        symbols = {d: ca.SX(x) for d, x in zip(names, values)}
        sx = to_sx(e, SymbolContext(symbols, fn_table, events=False, objects=objects or {}),
                   v.span)
        return float(ca.evalf(sx))
    except Exception as exc:  # noqa: BLE001 - casadi raises RuntimeError variants
        raise ParameterError("R701", f"cannot evaluate the value of '{v.name}': {exc}",
                             v.span) from None


_COMPILED: dict[int, tuple[F.Expr, ca.Function | None]] = {}


def _compiled(e: F.Expr, names: tuple[str, ...], fn_table, v: F.FlatVar, objects=None):
    """The binding `e` as a CasADi function of the vector of `names`, built once per
    expression (held with it, so that the id is not reused); None when the body cannot
    run on symbols (a loop bound or a while-condition that needs numbers): then it is
    inlined with the numbers at every evaluation, as before."""
    hit = _COMPILED.get(id(e))
    if hit is not None and hit[0] is e:
        return hit[1]
    if len(_COMPILED) > 4096:
        _COMPILED.clear()
    x = ca.SX.sym("p", len(names))
    symbols = {d: x[i] for i, d in enumerate(names)}
    try:
        sx = to_sx(e, SymbolContext(symbols, fn_table, events=False, objects=objects or {}),
                   v.span)
        f = ca.Function("binding", [x], [sx])
    except Exception:  # noqa: BLE001 - not symbolic: evaluated with numbers instead
        f = None
    _COMPILED[id(e)] = (e, f)
    return f
