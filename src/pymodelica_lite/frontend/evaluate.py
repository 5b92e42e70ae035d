"""Compile-time evaluation: structural parameters, constants, built-in math on literals,
and Modelica functions called with literal arguments (interpreted). I306 diagnostics.

Consumes lowered values and the instance graph (to find parameter bindings); produces
Python values. Only what must be known to build the flat model is evaluated: array sizes,
for ranges, subscripts, conditions of conditional components and of if-equations on
parameters, and constants. Other parameters stay symbolic in the flat model.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

from ..diagnostics import Note, Span
from ..flat import ir as F
from ..syntax import ast as A
from .modifiers import Binding, InstantiationError, Mod
from .values import ArrayVal, InstRef, RecordVal, Value, as_python, from_python

if TYPE_CHECKING:
    from .instance import InstComponent
    from .scope import ClassRef, Env

_MAX_LOOP = 1_000_000


def _cannot(what: str, why: str, span: Span | None, hint: str | None = None,
            notes=()) -> InstantiationError:
    return InstantiationError("I306", f"cannot evaluate {what} at compile time: {why}", span,
                              hint=hint, notes=notes)


# ---------------------------------------------------------------------------------------
# Folding values to Python


def fold(v: Value, span: Span | None, what: str):
    """The Python value of `v`, evaluating parameters through their bindings."""
    match v:
        case F.Lit(value=x):
            return x
        case F.EnumLit():
            return v
        case ArrayVal(items=items):
            out = [fold(x, span, what) for x in items]
            return _nest(out, v.shape)
        case F.Var(name=name):
            return _fold_var(name, span, what)
        case F.Unary(op=op, operand=a):
            x = fold(a, span, what)
            return (not x) if op == "not" else -x
        case F.Binary(op=op, left=a, right=b):
            from .lower import _fold_binary

            x, y = fold(a, span, what), fold(b, span, what)
            r = _fold_binary(op, _enum_index(x), _enum_index(y)) if op in (
                "==", "<>", "<", "<=", ">", ">=") else _fold_binary(op, x, y)
            if r is None:
                raise _cannot(what, f"'{op}' of {x!r} and {y!r} is undefined", span)
            return r
        case F.IfExp(condition=c, then=t, else_=e):
            return fold(t, span, what) if fold(c, span, what) else fold(e, span, what)
        case F.Call(func=func, args=args):
            if func in ("noEvent", "smooth"):
                return fold(args[-1], span, what)
            if func in ("der", "pre", "edge", "change", "initial", "terminal", "sample"):
                raise _cannot(what, f"it uses {func}(), which changes during simulation", span)
            vals = [fold(a, span, what) for a in args]
            r = apply_builtin(func, vals)
            if r is None:
                raise _cannot(what, f"the call of '{func}' cannot be evaluated", span)
            return r
        case F.ArrayLit(elements=els):
            return [fold(x, span, what) for x in els]
    raise _cannot(what, "it is not a number, Boolean or string expression", span)


def _enum_index(x):
    return x.index if isinstance(x, F.EnumLit) else x


def _nest(items: list, shape: tuple[int, ...]):
    if len(shape) <= 1:
        return items
    step = len(items) // shape[0]
    return [_nest(items[i * step:(i + 1) * step], shape[1:]) for i in range(shape[0])]


def _fold_var(name: str, span: Span | None, what: str):
    if name == "time":
        raise _cannot(what, "it depends on time", span)
    from .scope import GlobalEnv

    g: GlobalEnv = _current_global()
    entry = g.leaves.get(name)
    if entry is None:
        raise _cannot(what, f"'{name}' is unknown", span)
    comp, idx = entry
    g.structural.add(name)  # a value needed to build the model (size, range, condition)
    var = comp.prefix.variability
    if var not in (A.Variability.PARAMETER, A.Variability.CONSTANT):
        raise _cannot(
            what, f"'{name}' is not a parameter", span,
            hint="array sizes, for ranges and conditions must be parameter expressions",
            notes=[Note(f"'{name}' is declared here", comp.span)])
    if name in g.evaluating:
        raise _cannot(what, f"the value of '{name}' depends on itself", span)
    g.evaluating.add(name)
    try:
        value = parameter_value(comp, idx, span, what)
        return fold(value, span, what)
    finally:
        g.evaluating.discard(name)


_GLOBAL = []


def _current_global():
    return _GLOBAL[-1]


class evaluation_context:  # noqa: N801 - used as a `with` statement
    """Make `g` the global environment that folding resolves variables in."""

    def __init__(self, g) -> None:
        self.g = g

    def __enter__(self):
        _GLOBAL.append(self.g)
        return self.g

    def __exit__(self, *exc):
        _GLOBAL.pop()
        return False


# ---------------------------------------------------------------------------------------
# Bindings


def binding_value(b: Binding) -> Value:
    """The lowered value of a binding, narrowed to the array element it stands for."""
    v = _lowered_binding(b)
    for i in b.index:
        if not isinstance(v, ArrayVal):
            raise InstantiationError(
                "I304", "the modifier of an array of components must be an array (or use "
                        "'each')", b.span, hint="write 'each' to give every element the same value")
        rows = v.rows()
        if i > len(rows):
            raise InstantiationError("I304", f"the array modifier has {len(rows)} elements, "
                                             f"fewer than the component array", b.span)
        v = rows[i - 1]
    return v


def _lowered_binding(b: Binding) -> Value:
    """`lower(b.expr, b.env)`, once per expression and environment: the elements of an
    array of components share one array binding, which must not be lowered per element."""
    from .lower import lower

    g = _current_global()
    key = (id(b.expr), id(b.env))
    hit = g.lowered.get(key)
    if hit is not None and hit[0] is b.expr and hit[1] is b.env:
        return hit[2]
    v = lower(b.expr, b.env)
    g.lowered[key] = (b.expr, b.env, v)
    return v


def element_of(v: Value, idx: tuple[int, ...], span: Span | None, name: str) -> Value:
    if not idx:
        return v
    if not isinstance(v, ArrayVal) or len(v.shape) < len(idx):
        if not isinstance(v, ArrayVal):
            return v  # a scalar binding of an array is an error reported when flattening
        raise InstantiationError("I304", f"the value of '{name}' has the wrong size", span)
    sub = v.shape[:len(idx)]
    if any(i > n for i, n in zip(idx, sub)):
        raise InstantiationError("I304", f"the value of '{name}' has the wrong size", span)
    if len(v.shape) == len(idx):
        return v.at(idx)
    return v  # partial indexing is not produced by the flattener


def parameter_value(comp: InstComponent, idx: tuple[int, ...], span: Span | None,
                    what: str) -> Value:
    """The value of a parameter or constant element: its binding, a record binding of the
    enclosing component, or (for a parameter without binding) its start value."""
    mod = comp.mod
    outer = _enclosing_record_value(comp)  # a whole-record value wins over field bindings
    if outer is not None:
        return element_of(outer, idx, span, comp.path)
    b = mod.binding
    if b is not None:
        return element_of(binding_value(b), idx, span, comp.path)
    start = mod.sub("start")
    if start is not None and start.binding is not None:
        return element_of(binding_value(start.binding), idx, span, comp.path)
    raise _cannot(what, f"'{comp.path}' has no value", span,
                  hint=f"give '{comp.path}' a binding, e.g. '{comp.name} = ...'",
                  notes=[Note("declared here", comp.span)])


def _enclosing_record_value(comp: InstComponent) -> Value | None:
    owner = comp.owner.owner
    if owner is None or owner.is_builtin:
        return None
    b = owner.element.mod.binding
    if b is None:
        return None
    v = binding_value(b)
    if isinstance(v, RecordVal):
        try:
            return v.field(comp.name)
        except KeyError:
            return None
    if isinstance(v, InstRef):
        from .lower import leaf

        return leaf(v.instance.component(comp.name), (), comp.span)
    return None


def constant_value(comp: InstComponent, idx: tuple[int, ...], span: Span | None) -> Value:
    """A constant (or a package element, which must be constant) as a literal value."""
    if comp.prefix.variability is not A.Variability.CONSTANT:
        raise InstantiationError(
            "I306", f"'{comp.path}' is not a constant: only constants can be used from "
                    f"outside a model (from a package or enclosing class)", span,
            notes=[Note("declared here", comp.span)])
    g = _current_global()
    key = f"<const>{id(comp)}{idx}"
    if key in g.evaluating:
        raise _cannot(f"'{comp.path}'", "its value depends on itself", span)
    g.evaluating.add(key)
    try:
        v = parameter_value(comp, idx, span, f"the constant '{comp.path}'")
        py = fold(v, span, f"the constant '{comp.path}'")
    finally:
        g.evaluating.discard(key)
    if comp.type.base.full_name == "Real" and isinstance(py, int) and not isinstance(py, bool):
        py = float(py)
    return from_python(py)


# ---------------------------------------------------------------------------------------
# Structural values


def evaluate_scalar(expr: A.Expr, env: Env, what: str):
    from .lower import lower

    return fold(lower(expr, env), expr.span, what)


def evaluate_condition(expr: A.Expr, env: Env, what: str) -> bool:
    x = evaluate_scalar(expr, env, what)
    if not isinstance(x, bool):
        raise InstantiationError("I306", f"{what} must be a Boolean, found {x!r}", expr.span)
    return x


def evaluate_dimension(sub, env: Env, comp: InstComponent) -> int:
    """One array dimension of a declaration (`:` takes the size of the binding)."""
    if isinstance(sub, A.Colon):
        b = comp.element.mod.binding
        if b is None:
            raise InstantiationError("I308", f"the size of '{comp.path}' is ':' but it has no "
                                             f"binding to take the size from", comp.span)
        v = binding_value(b)
        dims = [s for s, _ in comp.element.subscripts()]
        k = next(i for i, s in enumerate(dims) if s is sub)
        shape = v.shape if isinstance(v, ArrayVal) else ()
        if k >= len(shape):
            raise InstantiationError("I308", f"the binding of '{comp.path}' has fewer "
                                             f"dimensions than its declaration", b.span)
        return shape[k]
    n = evaluate_scalar(sub, env, f"the size of '{comp.path}'")
    if isinstance(n, F.EnumLit):
        raise InstantiationError("I308", "enumeration-sized arrays are outside the subset",
                                 sub.span)
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise InstantiationError("I308", f"an array size must be a non-negative Integer, "
                                         f"found {n!r}", sub.span)
    return n


def iterator_values(it: A.ForIndex, env: Env) -> list[Value]:
    """The values a for-index takes: the elements of its range or array expression."""
    from .lower import lower

    if it.range is None:
        raise InstantiationError("I306", f"'for {it.name}' without 'in' is outside the subset",
                                 it.span, hint=f"write 'for {it.name} in 1:n'")
    v = lower(it.range, env)
    if not isinstance(v, ArrayVal):
        raise InstantiationError("I306", f"the range of '{it.name}' must be a vector", it.span)
    py = fold(v, it.range.span, f"the range of '{it.name}'")
    if len(v.shape) != 1:
        raise InstantiationError("I306", f"the range of '{it.name}' must be a vector", it.span)
    return [from_python(x) for x in py]


def split_mod(mod: Mod, index: tuple[int, ...], dims: tuple[int, ...], path: str) -> Mod:
    """The modification of one element of an array of components (spec 7.2.5): parts
    marked `each` apply unchanged, the others take their element of the array value."""
    if not index:
        return mod
    return _split(mod, index)


def _split(mod: Mod, index: tuple[int, ...]) -> Mod:
    if mod.each:
        return mod
    b = mod.binding
    if b is not None and not b.each:
        b = replace(b, index=b.index + index)
    subs = tuple((n, _split(m, index)) for n, m in mod.subs)
    return replace(mod, binding=b, subs=subs)


# ---------------------------------------------------------------------------------------
# Built-in functions on Python values


def _integer(x):
    return int(math.floor(x))


_MATH = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin, "acos": math.acos,
    "atan": math.atan, "sinh": math.sinh, "cosh": math.cosh, "tanh": math.tanh, "exp": math.exp,
    "log": math.log, "log10": math.log10, "sqrt": math.sqrt, "abs": abs,
    "floor": lambda x: float(math.floor(x)) if isinstance(x, float) else x,
    "ceil": lambda x: float(math.ceil(x)) if isinstance(x, float) else x,
    "integer": _integer, "sign": lambda x: (x > 0) - (x < 0),
}


def apply_builtin(name: str, args: list):
    """A built-in function on literal arguments, or None when it is not one of them (or
    the arguments are outside its domain)."""
    try:
        if name in _MATH and len(args) == 1:
            return _MATH[name](args[0])
        if name == "atan2":
            return math.atan2(args[0], args[1])
        if name in ("min", "max") and len(args) == 2:
            return min(args) if name == "min" else max(args)
        if name == "div":
            q = args[0] / args[1]
            r = math.trunc(q)
            return r if all(isinstance(a, int) for a in args) else float(r)
        if name == "mod":
            return args[0] - math.floor(args[0] / args[1]) * args[1]
        if name == "rem":
            return args[0] - math.trunc(args[0] / args[1]) * args[1]
        if name == "String":
            return str(args[0])
    except (ValueError, ZeroDivisionError, OverflowError, TypeError):
        return None
    return None


# ---------------------------------------------------------------------------------------
# Modelica functions with literal arguments


class _Return(Exception):
    pass


class _Break(Exception):
    pass


def call_function(ref: ClassRef, args: list[Value], span: Span | None) -> Value | None:
    """Interpret a Modelica function on literal arguments; None if its body holds
    something this interpreter does not run (it then stays a call)."""
    from .calls import function_signature

    g = _current_global()
    key = f"<call>{ref.full_name}"
    if key in g.evaluating:
        return None  # recursion: leave it to run time
    ins, outs = function_signature(ref)
    inst = g.package_instance(ref)
    local: dict[str, Value] = {p.name: a for p, a in zip(ins, args)}
    env = inst.env
    g.evaluating.add(key)
    try:
        for el in inst.component_elements():
            if el.name not in local and el.mod.binding is not None:
                local[el.name] = _literal(_lower_in(el.mod.binding.expr, env, local), span)
        for section in inst.sections:
            if isinstance(section.node, A.AlgorithmSection) and not section.node.initial:
                try:
                    _run(section.node.statements, section.env, local, span)
                except _Return:
                    pass
            elif isinstance(section.node, A.EquationSection) and section.node.equations:
                return None
    except _NotRunnable:
        return None
    finally:
        g.evaluating.discard(key)
    out = local.get(outs[0].name)
    return out


class _NotRunnable(Exception):
    pass


def _lower_in(expr: A.Expr, env: Env, local: dict[str, Value]) -> Value:
    from .lower import lower

    e = env
    for k, v in local.items():
        e = e.with_iterator(k, v)
    return lower(expr, e)


def _literal(v: Value, span) -> Value:
    py = as_python(v)
    if py is None:
        raise _NotRunnable()
    return from_python(py)


def _truth(expr: A.Expr, env: Env, local, span) -> bool:
    v = _literal(_lower_in(expr, env, local), span)
    return bool(as_python(v))


def _run(stmts, env: Env, local: dict[str, Value], span) -> None:
    for st in stmts:
        match st:
            case A.Assignment(target=target, value=value):
                if len(target.parts) != 1 or target.parts[0].subscripts:
                    raise _NotRunnable()
                local[target.parts[0].name] = _literal(_lower_in(value, env, local), span)
            case A.IfStatement(branches=branches, else_body=else_body):
                for cond, body in branches:
                    if _truth(cond, env, local, span):
                        _run(body, env, local, span)
                        break
                else:
                    _run(else_body, env, local, span)
            case A.WhileStatement(condition=cond, body=body):
                n = 0
                while _truth(cond, env, local, span):
                    n += 1
                    if n > _MAX_LOOP:
                        raise _NotRunnable()
                    try:
                        _run(body, env, local, span)
                    except _Break:
                        break
            case A.ForStatement(indices=indices, body=body):
                if len(indices) != 1:
                    raise _NotRunnable()
                it = indices[0]
                e = env
                for k, v in local.items():
                    e = e.with_iterator(k, v)
                for value in iterator_values(it, e):
                    local[it.name] = value
                    try:
                        _run(body, env, local, span)
                    except _Break:
                        break
                local.pop(it.name, None)
            case A.BreakStatement():
                raise _Break()
            case A.ReturnStatement():
                raise _Return()
            case A.CallStatement(call=call) if call.func.dotted in ("assert",):
                continue
            case _:
                raise _NotRunnable()
