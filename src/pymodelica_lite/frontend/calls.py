"""Lowering of calls: built-in operators and functions, array built-ins, reductions,
Modelica functions (calls of their specialization to the argument sizes, one call per
element of an array or record output) and record constructors (spec 12.4, 12.6).

Consumes an `A.Call` and its `Env`; produces a `Value`. Functions called here are built
(frontend/functions.py) into `GlobalEnv.built_functions`, which flattening adds to the
flat model.
"""

from __future__ import annotations

from ..flat import ir as F
from ..syntax import ast as A
from . import arrays
from .builtins import BUILTIN_FUNCTIONS, SMOOTH_MATH
from .lower import FlattenError, lookup_function, lower
from .scope import ClassRef, ComponentElement, Env, resolve_type
from .values import (
    ArrayVal, InstRef, RecordVal, Value, array_map, from_rows, index_tuples,
    shape_of,
)

_ELEMENTWISE = (SMOOTH_MATH - {"atan2"}) | {"abs", "sign", "floor", "ceil", "integer", "der",
                                            "pre", "noEvent", "edge", "change"}
_BINARY_ELEMENTWISE = {"mod", "rem", "div", "atan2"}
_PASSTHROUGH = {"initial", "terminal", "sample", "delay", "homotopy", "semiLinear", "String",
                "cardinality"}


def lower_call(call: A.Call, env: Env) -> Value:
    target = lookup_function(call.func, env)
    if isinstance(target, str):
        return _builtin(target, call, env)
    rt = resolve_type(target)
    kind = rt.base.restriction
    if kind in (A.Restriction.RECORD, A.Restriction.OPERATOR_RECORD):
        return _record_constructor(rt.base, call, env)
    if kind not in (A.Restriction.FUNCTION, A.Restriction.OPERATOR_FUNCTION):
        raise FlattenError("F404", f"'{call.func.dotted}' is a {kind.value}, not a function",
                           call.span)
    return _function_call(rt.base, call, env)


# ---------------------------------------------------------------------------------------
# Built-ins


def _args(call: A.Call, env: Env) -> list[Value]:
    return [lower(a, env) for a in call.args]


def _check_arity(name: str, call: A.Call) -> None:
    lo, hi = BUILTIN_FUNCTIONS[name]
    n = len(call.args)
    if n < lo or (hi is not None and n > hi):
        want = f"{lo}" if lo == hi else (f"{lo} to {hi}" if hi is not None else f"at least {lo}")
        raise FlattenError("F404", f"{name}() takes {want} argument(s), {n} given", call.span)


def _int_arg(v: Value, call: A.Call, what: str) -> int:
    from .evaluate import fold

    x = fold(v, call.span, what)
    if isinstance(x, bool) or not isinstance(x, int):
        raise FlattenError("F404", f"{what} must be an Integer, found {x!r}", call.span)
    return x


def _builtin(name: str, call: A.Call, env: Env) -> Value:
    if call.iterators:
        return _reduction(name, call, env)
    if name not in ("assert",) and call.named:
        raise FlattenError("F404", f"{name}() takes no named arguments", call.named[0].span)
    _check_arity(name, call)
    span = call.span
    if name in ("reinit", "assert", "terminate"):
        raise FlattenError("F404", f"{name}(...) is an equation or statement, not an expression",
                           span)
    if name == "smooth":
        order = lower(call.args[0], env)
        x = lower(call.args[1], env)
        return array_map(lambda e: F.Call("smooth", (order, e)), x)
    args = _args(call, env)
    if name in _ELEMENTWISE:
        return array_map(lambda e: _fold_call(name, (e,)), args[0])
    if name in _BINARY_ELEMENTWISE or (name in ("min", "max") and len(args) == 2):
        return array_map(lambda a, b: _fold_call(name, (a, b)), args[0], args[1])
    if name in ("min", "max", "sum", "product"):
        return arrays.reduce(name, args[0], span)
    if name in _PASSTHROUGH:
        return F.Call(name, tuple(_as_arg(a) for a in args))
    if name == "Integer":
        v = args[0]
        if isinstance(v, F.EnumLit):
            return F.Lit(v.index)
        return F.Call("integer", (v,))
    return _array_builtin(name, args, call, env)


def _array_builtin(name: str, args: list[Value], call: A.Call, env: Env) -> Value:
    span = call.span
    match name:
        case "size":
            shape = shape_of(args[0])
            if len(args) == 1:
                return ArrayVal((len(shape),), tuple(F.Lit(n) for n in shape))
            k = _int_arg(args[1], call, "the dimension argument of size()")
            if not 1 <= k <= len(shape):
                raise FlattenError("F404", f"size(a, {k}): a has {len(shape)} dimension(s)", span)
            return F.Lit(shape[k - 1])
        case "ndims":
            return F.Lit(len(shape_of(args[0])))
        case "fill":
            dims = [_int_arg(a, call, "a size argument of fill()") for a in args[1:]]
            return arrays.fill(args[0], dims)
        case "zeros" | "ones":
            dims = [_int_arg(a, call, f"a size argument of {name}()") for a in args]
            return arrays.fill(F.Lit(0 if name == "zeros" else 1), dims)
        case "identity":
            return arrays.identity(_int_arg(args[0], call, "the size argument of identity()"))
        case "linspace":
            n = _int_arg(args[2], call, "the number of points of linspace()")
            return arrays.linspace(args[0], args[1], n, span)
        case "cat":
            k = _int_arg(args[0], call, "the dimension argument of cat()")
            return arrays.cat(k, args[1:], span)
        case "transpose":
            return arrays.transpose(args[0], span)
        case "cross":
            return arrays.cross(args[0], args[1], span)
        case "skew":
            return arrays.skew(args[0], span)
        case "scalar":
            v = args[0]
            if isinstance(v, ArrayVal):
                if len(v.items) != 1:
                    raise FlattenError("F404", "scalar() needs an array with one element", span)
                return v.items[0]
            return v
        case "vector":
            v = args[0]
            items = v.items if isinstance(v, ArrayVal) else (v,)
            return ArrayVal((len(items),), items)
        case "matrix":
            v = args[0]
            s = shape_of(v)
            if len(s) <= 2:
                return arrays.promote(v, 2)
            raise FlattenError("F404", "matrix() of an array with more than 2 dimensions", span)
        case "diagonal":
            v = args[0]
            n = len(v.items)
            return ArrayVal((n, n), tuple(v.items[i] if i == j else F.Lit(0)
                                          for i in range(n) for j in range(n)))
        case "outerProduct":
            a, b = args
            return ArrayVal((len(a.items), len(b.items)),
                            tuple(arrays._b("*", x, y) for x in a.items for y in b.items))
        case "symmetric":
            v = args[0]
            n = v.shape[0]
            return ArrayVal((n, n), tuple(v.at((i, j)) if i <= j else v.at((j, i))
                                          for i in range(1, n + 1) for j in range(1, n + 1)))
        case "array":
            return from_rows(args)
    raise FlattenError("F409", f"the built-in '{name}' is outside the subset", span)


def _reduction(name: str, call: A.Call, env: Env) -> Value:
    from .lower import _comprehension

    if name not in ("sum", "product", "min", "max"):
        raise FlattenError("F404", f"'{name}' cannot take an iterator ('for')", call.span)
    values = _comprehension(call.args[0], call.iterators, env, call.span)
    return arrays.reduce(name, values, call.span)


def _fold_call(name: str, args: tuple[F.Expr, ...]) -> F.Expr:
    from .evaluate import apply_builtin

    if all(isinstance(a, F.Lit) for a in args) and name not in ("der", "pre", "edge", "change",
                                                                  "noEvent"):
        value = apply_builtin(name, [a.value for a in args])
        if value is not None:
            return F.Lit(value)
    return F.Call(name, args)


def _as_arg(v: Value) -> F.Expr:
    if isinstance(v, ArrayVal):
        return F.ArrayLit(tuple(_as_arg(x) for x in v.items))
    return v


# ---------------------------------------------------------------------------------------
# Modelica functions and record constructors


def function_signature(ref: ClassRef) -> tuple[list[ComponentElement], list[ComponentElement]]:
    """(inputs, outputs) of a function class, in declaration order."""
    g = ref.env.global_env if isinstance(ref.env, Env) else ref.env
    inst = g.package_instance(ref)
    ins, outs = [], []
    for el in inst.component_elements():
        c = el.clause.type_prefix.causality
        if c is A.Causality.INPUT and not el.protected:
            ins.append(el)
        elif c is A.Causality.OUTPUT and not el.protected:
            outs.append(el)
    return ins, outs


def match_arguments(params: list[ComponentElement], call: A.Call, env: Env,
                    what: str) -> list[Value]:
    """Positional, then named, then default arguments (spec 12.4.1)."""
    slots: list[Value | None] = [None] * len(params)
    if len(call.args) > len(params):
        raise FlattenError("F404", f"{what} takes {len(params)} argument(s), "
                                   f"{len(call.args)} given", call.span)
    for i, a in enumerate(call.args):
        slots[i] = lower(a, env)
    names = [p.name for p in params]
    for na in call.named:
        if na.name not in names:
            raise FlattenError("F404", f"{what} has no argument '{na.name}'", na.span,
                               hint="its arguments are: " + ", ".join(names))
        k = names.index(na.name)
        if slots[k] is not None:
            raise FlattenError("F404", f"argument '{na.name}' of {what} is given twice", na.span)
        slots[k] = lower(na.value, env)
    # defaults may refer to earlier arguments: lower them with those bound
    for k, p in enumerate(params):
        if slots[k] is None:
            b = p.mod.binding
            if b is None:
                raise FlattenError("F404", f"{what}: no value for argument '{p.name}'", call.span)
            fenv = b.env
            for j, q in enumerate(params):
                if slots[j] is not None:
                    fenv = fenv.with_iterator(q.name, slots[j])
            slots[k] = lower(b.expr, fenv)
    return slots  # type: ignore[return-value]


def lower_outputs(call: A.Call, env: Env, n: int) -> list[Value]:
    """The first `n` outputs of a Modelica function call, `(a, b) = f(x)` (spec 8.3.1)."""
    target = lookup_function(call.func, env)
    rt = resolve_type(target) if not isinstance(target, str) else None
    if rt is None or rt.base.restriction not in (A.Restriction.FUNCTION,
                                                 A.Restriction.OPERATOR_FUNCTION):
        raise FlattenError("F404", f"'{call.func.dotted}' is not a Modelica function: the right "
                                   f"side of '(a, b) = ...' must call one", call.span)
    _, outs = function_signature(rt.base)
    if n > len(outs):
        raise FlattenError("F404", f"'{rt.base.full_name}' has {len(outs)} output(s), the left "
                                   f"side has {n} places", call.span)
    return _function_call(rt.base, call, env, outputs=n)


def _function_call(ref: ClassRef, call: A.Call, env: Env, outputs: int | None = None):
    """The value of the call (its first output), or with `outputs` a list of the first
    that many outputs."""
    ins, outs = function_signature(ref)
    if not outs:
        raise FlattenError("F404", f"the function '{ref.full_name}' has no output and cannot be "
                                   f"used in an expression", call.span)
    args = match_arguments(ins, call, env, f"'{ref.full_name}'")
    from .functions import check_argument_shapes, specialize, specialized_name

    check_argument_shapes(ref, ins, args, call.span)
    g = env.global_env
    flat_args = tuple(x for p, a in zip(ins, args) for x in _leaf_args(p, a, g, call.span))
    if outputs is None and all(_is_literal(a) for a in flat_args) and not any(
            isinstance(a, (InstRef, RecordVal)) for a in args):
        from .evaluate import call_function

        result = call_function(ref, list(args), call.span)
        if result is not None:
            return result
    shapes = tuple(shape_of(a) for a in args)
    name = specialized_name(ref.full_name, [p.name for p in ins], shapes)
    fn = specialize(name, ref, shapes, g)
    # the first output in terms of its leaves; each leaf is one call (the back end runs
    # the body once per call site): an array element `y[2]` or a record field `h.L`
    where: dict[str, tuple[int, str]] = {}
    for k, p in enumerate(fn.outputs, 1):
        if p.dims:
            for i in index_tuples(p.dims):
                part = "[" + ",".join(map(str, i)) + "]"
                where[p.name + part] = (k, part)
        else:
            where[p.name] = (k, "")
    values = [_map_leaves(v, lambda n: F.Call(name, flat_args, *where[n]))
              for v in g.function_results[name][:1 if outputs is None else outputs]]
    return values[0] if outputs is None else values


def _map_leaves(v: Value, fn) -> Value:
    if isinstance(v, ArrayVal):
        return ArrayVal(v.shape, tuple(_map_leaves(x, fn) for x in v.items))
    if isinstance(v, RecordVal):
        return RecordVal(v.type_name, tuple((n, _map_leaves(x, fn)) for n, x in v.fields))
    return fn(v.name) if isinstance(v, F.Var) else v  # a record constant keeps its value


def _leaf_args(param: ComponentElement, value: Value, g, span) -> list[F.Expr]:
    """The flat arguments for one input: a scalar or array as itself, a record as the
    values of its fields, in the order of the input's record type (see
    functions._local)."""
    from .functions import record_fields, record_type

    rec = record_type(param)
    if rec is None:
        if isinstance(value, (InstRef, RecordVal)):
            raise FlattenError("F404", f"the argument '{param.name}' must be a number or an "
                                       f"array, not a record", span)
        return [_as_arg(value)]
    if isinstance(value, ArrayVal) and value.items and all(
            isinstance(x, (InstRef, RecordVal)) for x in value.items):
        raise FlattenError("F409", f"the argument '{param.name}' is an array of records; arrays "
                                   f"of records as function arguments are outside the subset",
                           span, hint="pass the records one by one")
    if not isinstance(value, (InstRef, RecordVal)):
        raise FlattenError("F404", f"the argument '{param.name}' must be a record of type "
                                   f"'{rec.full_name}'", span)
    out: list[F.Expr] = []
    for f in record_fields(rec, g):
        v = _record_field(value, f.name, rec, span)
        out.extend(_leaf_args(f, v, g, span))
    return out


def _record_field(value: Value, name: str, rec: ClassRef, span) -> Value:
    from .lower import leaf

    if isinstance(value, RecordVal):
        for n, v in value.fields:
            if n == name:
                return v
    else:
        comp = value.instance.component(name) if value.instance.element(name) else None
        if comp is not None and comp.enabled:
            dims = comp.dims
            vals = [leaf(comp, idx, span) for idx in (index_tuples(dims) if dims else [()])]
            return ArrayVal(dims, tuple(vals)) if dims else vals[0]
    raise FlattenError("F404", f"the record passed has no field '{name}' of "
                               f"'{rec.full_name}'", span)


def _is_literal(e: F.Expr) -> bool:
    if isinstance(e, F.ArrayLit):
        return all(_is_literal(x) for x in e.elements)
    return isinstance(e, (F.Lit, F.EnumLit))


def _record_constructor(ref: ClassRef, call: A.Call, env: Env) -> RecordVal:
    g = env.global_env
    inst = g.package_instance(ref)
    fields = [el for el in inst.component_elements() if not el.protected
              and el.clause.type_prefix.variability is not A.Variability.CONSTANT]
    values = match_arguments(fields, call, env, f"the record constructor '{ref.full_name}'")
    return RecordVal(ref.full_name, tuple((f.name, v) for f, v in zip(fields, values)))
