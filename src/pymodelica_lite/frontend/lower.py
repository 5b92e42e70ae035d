"""Lower syntax expressions to flat IR values: resolve names in their environment,
expand arrays, apply the array built-ins, fold constants. F4xx/L2xx diagnostics.

Consumes a `syntax.ast` expression and the `Env` it is written in; produces a `Value`
(a flat IR scalar expression, or an `ArrayVal`/`InstRef`/`RecordVal`). Component
references become `Var` with the flat name (`a.b[2].c`); constants are replaced by their
values; parameters stay symbolic; calls of Modelica functions stay calls of the function's
full name (recorded for the flat model); array built-ins (`size`, `sum`, `fill`, `cat`,
...) are evaluated here, since the flat model is scalar.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..diagnostics import PmlError, Span
from ..flat import ir as F
from ..syntax import ast as A
from .builtins import BUILTIN_FUNCTIONS, BuiltinType, EnumerationType
from .modifiers import InstantiationError
from .scope import (
    ClassElement, ClassRef, ComponentElement, Env, LookupError_, lookup_class, lookup_first,
    member_class, resolve_global, resolve_type, visible_names,
)
from .values import ArrayVal, InstRef, RecordVal, Value, array_map, from_rows, shape_of

if TYPE_CHECKING:
    from .instance import InstComponent


class FlattenError(PmlError):
    """Errors while flattening expressions, equations and connections (F4xx).

    F401 array size mismatch              F406 conditional component used
    F402 wrong use of an array or record   F407 connect error
    F403 subscript out of range           F408 if-equation branches unbalanced
    F404 wrong argument(s)                F409 unsupported construct
    F405 type error                       F410 balance (too many / few equations)
    """

    phase = "flatten"


_ARITH = {A.BinaryOperator.ADD: "+", A.BinaryOperator.SUB: "-", A.BinaryOperator.MUL: "*",
          A.BinaryOperator.DIV: "/", A.BinaryOperator.POW: "^"}
_ELEMENTWISE = {A.BinaryOperator.EADD: "+", A.BinaryOperator.ESUB: "-",
                A.BinaryOperator.EMUL: "*", A.BinaryOperator.EDIV: "/",
                A.BinaryOperator.EPOW: "^"}
_RELATIONAL = {A.BinaryOperator.LT: "<", A.BinaryOperator.LE: "<=", A.BinaryOperator.GT: ">",
               A.BinaryOperator.GE: ">=", A.BinaryOperator.EQ: "==", A.BinaryOperator.NE: "<>",
               A.BinaryOperator.AND: "and", A.BinaryOperator.OR: "or"}

END_MARK = "__end__"  # the iterator name that `end` in a subscript reads


# ---------------------------------------------------------------------------------------
# Scalar building with constant folding


def binary(op: str, a: F.Expr, b: F.Expr) -> F.Expr:
    if isinstance(a, F.Lit) and isinstance(b, F.Lit):
        folded = _fold_binary(op, a.value, b.value)
        if folded is not None:
            return F.Lit(folded)
    return F.Binary(op, a, b)


def _fold_binary(op: str, x, y):
    if isinstance(x, str) or isinstance(y, str):
        return x + y if op == "+" and isinstance(x, str) and isinstance(y, str) else None
    try:
        match op:
            case "+":
                return x + y
            case "-":
                return x - y
            case "*":
                return x * y
            case "/":
                return None if y == 0 else x / y
            case "^":
                r = x ** y
                return None if isinstance(r, complex) else r
            case "<":
                return x < y
            case "<=":
                return x <= y
            case ">":
                return x > y
            case ">=":
                return x >= y
            case "==":
                return x == y
            case "<>":
                return x != y
            case "and":
                return bool(x) and bool(y)
            case "or":
                return bool(x) or bool(y)
    except (TypeError, OverflowError, ValueError):
        return None
    return None


def unary(op: str, a: F.Expr) -> F.Expr:
    if isinstance(a, F.Lit) and not isinstance(a.value, str):
        if op == "-":
            return F.Lit(-a.value)
        if op == "not":
            return F.Lit(not a.value)
    return F.Unary(op, a)


# ---------------------------------------------------------------------------------------
# The lowering


def lower(expr: A.Expr, env: Env) -> Value:
    """The value of `expr` in `env` (see the module docstring)."""
    match expr:
        case A.IntegerLit(value=v):
            return F.Lit(v)
        case A.RealLit():
            return F.Lit(expr.value)
        case A.BoolLit(value=v):
            return F.Lit(v)
        case A.StringLit():
            return F.Lit(expr.value)
        case A.End():
            if END_MARK not in env.iterators:
                raise FlattenError("F402", "'end' can only be used inside subscripts", expr.span)
            return env.iterators[END_MARK]
        case A.ComponentRef():
            return lower_ref(expr, env)
        case A.UnaryOp(op=op, operand=operand):
            v = lower(operand, env)
            word = "not" if op is A.UnaryOperator.NOT else ("-" if op in (
                A.UnaryOperator.NEG, A.UnaryOperator.ENEG) else "+")
            if word == "+":
                return v
            return array_map(lambda x: unary(word, _scalar(x, expr.span)), v)
        case A.BinaryOp():
            return _lower_binary(expr, env)
        case A.IfExpr():
            return _lower_if(expr, env)
        case A.Range():
            return _lower_range(expr, env)
        case A.Call():
            from .calls import lower_call

            return lower_call(expr, env)
        case A.ArrayConstructor(elements=elements, iterators=iterators):
            if iterators:
                return _comprehension(elements[0], iterators, env, expr.span)
            return _stack([lower(e, env) for e in elements], expr.span)
        case A.MatrixConstructor(rows=rows):
            from .arrays import matrix_rows

            return matrix_rows([[lower(e, env) for e in row] for row in rows], expr.span)
    raise FlattenError("F409", f"this expression is outside the subset ({type(expr).__name__})",
                       getattr(expr, "span", None))


def _scalar(v: Value, span: Span | None) -> F.Expr:
    if isinstance(v, (ArrayVal, InstRef, RecordVal)):
        what = "an array" if isinstance(v, ArrayVal) else "a record or connector"
        raise FlattenError("F402", f"expected a scalar here, found {what}", span)
    return v


def _stack(values: list[Value], span: Span | None) -> Value:
    shapes = {shape_of(v) for v in values}
    if len(shapes) > 1:
        raise FlattenError("F401", "the elements of an array constructor have different sizes: "
                                   + ", ".join(_shape_text(s) for s in sorted(shapes)), span)
    return from_rows(values)


def _shape_text(shape: tuple[int, ...]) -> str:
    return "scalar" if not shape else "[" + ", ".join(map(str, shape)) + "]"


def _lower_binary(expr: A.BinaryOp, env: Env) -> Value:
    a = lower(expr.left, env)
    b = lower(expr.right, env)
    op = expr.op
    if op in _ELEMENTWISE or op in _RELATIONAL:
        word = _ELEMENTWISE.get(op) or _RELATIONAL[op]
        _check_same_shape(a, b, expr, allow_scalar=True)
        return array_map(lambda x, y: binary(word, _scalar(x, expr.span), _scalar(y, expr.span)),
                         a, b)
    word = _ARITH[op]
    sa, sb = shape_of(a), shape_of(b)
    if not sa and not sb:
        return binary(word, _scalar(a, expr.span), _scalar(b, expr.span))
    if word in ("+", "-"):
        if sa != sb:
            raise FlattenError("F401", f"'{word}' needs arrays of the same size, found "
                                       f"{_shape_text(sa)} and {_shape_text(sb)}", expr.span,
                               hint="use '.+'/'.-' to add a scalar to every element")
        return array_map(lambda x, y: binary(word, x, y), a, b)
    if word == "*":
        from .arrays import multiply

        return multiply(a, b, expr.span)
    if word == "/" and sb == ():
        return array_map(lambda x: binary("/", x, b), a)
    if word == "^" and sb == () and len(sa) == 2:
        from .arrays import matrix_power

        return matrix_power(a, b, expr.span)
    raise FlattenError("F401", f"'{word}' is not defined for {_shape_text(sa)} and "
                               f"{_shape_text(sb)}", expr.span,
                       hint="elementwise operators are written '.*', './', '.^'")


def _check_same_shape(a: Value, b: Value, expr, *, allow_scalar: bool) -> None:
    sa, sb = shape_of(a), shape_of(b)
    if sa and sb and sa != sb:
        raise FlattenError("F401", f"size mismatch: {_shape_text(sa)} and {_shape_text(sb)}",
                           expr.span)
    if not allow_scalar and (bool(sa) != bool(sb)):
        raise FlattenError("F401", f"size mismatch: {_shape_text(sa)} and {_shape_text(sb)}",
                           expr.span)


def _lower_if(expr: A.IfExpr, env: Env) -> Value:
    # a branch whose condition is known at translation (a for index, a structural
    # parameter) decides which values are lowered at all: the others may be invalid for
    # this index, as in `if k == 1 then 0 else s[k - 1]` (Dymola and OpenModelica agree)
    pending = []
    for cond, value in expr.branches:
        c = _scalar(lower(cond, env), cond.span)
        if isinstance(c, F.Lit):
            if c.value:
                result = lower(value, env)
                break
            continue
        pending.append((c, lower(value, env)))
    else:
        result = lower(expr.else_value, env)
    for c, v in reversed(pending):
        if shape_of(v) != shape_of(result):
            raise FlattenError("F401", "the branches of an if-expression have different sizes",
                               expr.span)
        result = array_map(lambda t, e, c=c: F.IfExp(c, t, e), v, result)
    return result


def _lower_range(expr: A.Range, env: Env) -> Value:
    from .evaluate import evaluate_scalar

    start = evaluate_scalar(expr.start, env, "the start of a range")
    stop = evaluate_scalar(expr.stop, env, "the end of a range")
    step = evaluate_scalar(expr.step, env, "the step of a range") if expr.step else 1
    return range_value(start, step, stop, expr.span)


def range_value(start, step, stop, span: Span | None) -> ArrayVal:
    if isinstance(start, F.EnumLit):
        raise FlattenError("F409", "ranges of enumerations are outside the subset", span)
    if step == 0:
        raise FlattenError("F404", "the step of a range cannot be zero", span)
    items = []
    if all(isinstance(x, int) and not isinstance(x, bool) for x in (start, step, stop)):
        items = list(range(start, stop + (1 if step > 0 else -1), step))
    else:
        n = int((stop - start) / step + 1e-10) + 1
        items = [start + k * step for k in range(max(n, 0))]
    return ArrayVal((len(items),), tuple(F.Lit(x) for x in items))


def _comprehension(body: A.Expr, iterators: tuple[A.ForIndex, ...], env: Env, span) -> Value:
    """`{e for i in I, j in J}` is `{{e for i in I} for j in J}`: the last iterator is the
    outer dimension (spec 10.4.2.1 as written; OpenModelica and Dymola agree)."""
    from .evaluate import iterator_values

    it = iterators[-1]
    values = iterator_values(it, env)
    rows = []
    for v in values:
        inner = env.with_iterator(it.name, v)
        if len(iterators) > 1:
            rows.append(_comprehension(body, iterators[:-1], inner, span))
        else:
            rows.append(lower(body, inner))
    return _stack(rows, span)


# ---------------------------------------------------------------------------------------
# Component references


def lower_ref(cref: A.ComponentRef, env: Env) -> Value:
    parts = cref.parts
    first = parts[0].name
    if cref.is_global:
        return _class_path(resolve_global((first,), env.global_env, cref.span), parts, 1, cref,
                           env)
    found = lookup_first(first, env, span=parts[0].span)
    if found is None:
        if first == "time" and len(parts) == 1:
            return F.TIME
        raise LookupError_("L210", f"unknown name '{first}'", parts[0].span,
                           hint=_did_you_mean(first, [n for n in dict.fromkeys(visible_names(env))
                                                      if n != first]))
    if found.is_iterator:
        value = _subscript_value(found.iterator, parts[0], env)
        for part in parts[1:]:  # fields of a record value (a function's record variable)
            value = _field_of(value, part, cref, env)
        return value
    if found.component is not None:
        comp = found.instance.component(first)
        return navigate(comp, parts, 0, cref, env)
    return _class_path(found.cls, parts, 1, cref, env)


def _field_of(value: Value, part: A.RefPart, cref: A.ComponentRef, env: Env) -> Value:
    if isinstance(value, RecordVal):
        for n, v in value.fields:
            if n == part.name:
                return _subscript_value(v, part, env)
        raise LookupError_("L210", f"'{cref.dotted}': the record has no field '{part.name}'",
                           part.span, hint=_did_you_mean(part.name, [n for n, _ in value.fields]))
    raise FlattenError("F402", f"'{cref.dotted}': only records have fields", part.span)


def _did_you_mean(name: str, candidates: list[str]) -> str | None:
    import difflib

    close = difflib.get_close_matches(name, candidates, n=3, cutoff=0.6)
    return ("did you mean " + " or ".join(f"'{c}'" for c in close) + "?") if close else None


def _class_path(ref: ClassRef, parts, i: int, cref: A.ComponentRef, env: Env) -> Value:
    """`Pkg.Sub.constant` or `Enum.literal`: walk classes, then a constant component."""
    g = env.global_env
    while i < len(parts):
        name = parts[i].name
        rt = resolve_type(ref)
        if isinstance(rt.base.definition, EnumerationType):
            enum = rt.base.definition
            idx = enum.index(name)
            if idx is None or i != len(parts) - 1:
                raise LookupError_("L211", f"'{name}' is not a literal of the enumeration "
                                           f"'{enum.name}'", parts[i].span,
                                   hint=_did_you_mean(name, list(enum.literals)))
            return F.EnumLit(enum.name, name, idx)
        if ref.is_builtin:
            raise LookupError_("L211", f"'{ref.full_name}' has no member '{name}'", parts[i].span)
        inst = g.package_instance(rt.base)
        el = inst.element(name)
        if isinstance(el, ClassElement):
            ref = el.ref()
            i += 1
            continue
        if isinstance(el, ComponentElement):
            comp = inst.component(name)
            return navigate(comp, parts, i, cref, env)
        raise LookupError_("L211", f"'{name}' is not an element of '{rt.base.full_name}'",
                           parts[i].span, hint=_did_you_mean(name, inst.element_names()))
    raise LookupError_("L215", f"'{cref.dotted}' is a class, not a value", cref.span)


def _subscript_value(value: Value, part: A.RefPart, env: Env) -> Value:
    if not part.subscripts:
        return value
    if not isinstance(value, ArrayVal):
        raise FlattenError("F402", f"'{part.name}' is a scalar and cannot be subscripted",
                           part.span)
    return subscript(value, part.subscripts, env, part.span)


def subscript(value: ArrayVal, subs, env: Env, span) -> Value:
    """`value[subs]` for an array value (slices keep their dimension)."""
    if len(subs) > len(value.shape):
        raise FlattenError("F403", f"{len(subs)} subscripts for an array with "
                                   f"{len(value.shape)} dimensions", span)
    selections = [_selection(s, n, env, span) for s, n in
                  zip(subs, value.shape, strict=False)]
    selections += [(list(range(1, n + 1)), True) for n in value.shape[len(subs):]]
    return _gather(lambda idx: value.at(idx), selections)


def _selection(sub, size: int, env: Env, span) -> tuple[list[int], bool]:
    """The indices one subscript selects, and whether it keeps its dimension."""
    if isinstance(sub, A.Colon):
        return list(range(1, size + 1)), True
    from .evaluate import fold

    v = lower(sub, env.with_iterator(END_MARK, F.Lit(size)))
    py = fold(v, sub.span, "a subscript")
    many = isinstance(py, list)
    idxs = py if many else [py]
    out = []
    for k in idxs:
        if isinstance(k, F.EnumLit):
            k = k.index
        if isinstance(k, bool) or not isinstance(k, int):
            raise FlattenError("F403", f"a subscript must be an Integer, found {k!r}", sub.span)
        if not 1 <= k <= size:
            raise FlattenError("F403", f"subscript {k} is out of range 1..{size}", sub.span)
        out.append(k)
    return out, many


def _gather(get, selections: list[tuple[list[int], bool]]) -> Value:
    import itertools

    shape = tuple(len(s) for s, keep in selections if keep)
    items = tuple(get(idx) for idx in itertools.product(*(s for s, _ in selections)))
    if not shape:
        return items[0]
    return ArrayVal(shape, items)


def navigate(comp: InstComponent, parts, i: int, cref: A.ComponentRef, env: Env) -> Value:
    """The value of `parts[i:]` starting at component `comp` (a component of an instance)."""
    target = comp.outer_target
    if target is not None:
        comp = target
    if not comp.enabled:
        raise FlattenError(
            "F406", f"'{comp.path}' is a conditional component that is not present "
                    f"(its condition is false)", cref.span,
            hint="a disabled conditional component may only appear in connect equations")
    part = parts[i]
    dims = comp.dims
    if not dims and not part.subscripts:  # the common case: a scalar without subscripts
        if i + 1 < len(parts):
            return _member(comp, (), parts, i, cref, env)
        return leaf(comp, (), cref.span)
    if len(part.subscripts) > len(dims):
        raise FlattenError("F403", f"'{comp.name}' has {len(dims)} dimension(s) but "
                                   f"{len(part.subscripts)} subscript(s)", part.span)
    selections = [_selection(s, n, env, part.span) for s, n in
                  zip(part.subscripts, dims, strict=False)]
    selections += [(list(range(1, n + 1)), True) for n in dims[len(part.subscripts):]]

    def element(idx: tuple[int, ...]) -> Value:
        if i + 1 < len(parts):
            return _member(comp, idx, parts, i, cref, env)
        return leaf(comp, idx, cref.span)

    return _gather(element, selections)


def _member(comp: InstComponent, idx, parts, i: int, cref, env: Env) -> Value:
    """`parts[i + 1:]` inside element `idx` of the structured component `comp`."""
    if comp.is_builtin:
        raise LookupError_("L211", f"'{comp.name}' has a predefined type and no "
                                   f"member '{parts[i + 1].name}'", parts[i + 1].span)
    inst = comp.instance(idx)
    nxt = parts[i + 1].name
    el = inst.element(nxt)
    if not isinstance(el, ComponentElement):
        raise LookupError_(
            "L211", f"'{nxt}' is not a component of '{comp.path}' "
                    f"(of type {inst.full_name})", parts[i + 1].span,
            hint=_did_you_mean(nxt, [e.name for e in inst.component_elements()]))
    return navigate(inst.component(nxt), parts, i + 1, cref, env)


def leaf(comp: InstComponent, idx: tuple[int, ...], span: Span | None) -> Value:
    """The value of one element of a component: a variable, a constant's value, or a
    reference to a structured element."""
    if not comp.is_builtin:
        return InstRef(comp, idx)
    var = comp.prefix.variability
    if var is A.Variability.CONSTANT or comp.owner.path is None:
        from .evaluate import constant_value

        return constant_value(comp, idx, span)
    name = comp.path + ("[" + ",".join(map(str, idx)) + "]" if idx else "")
    comp.owner.global_env.leaves[name] = (comp, idx)
    return F.Var(name)


def lookup_function(name: A.ComponentRef, env: Env) -> ClassRef | str:
    """A called name: a built-in function's name, or the class of a Modelica function or
    record constructor."""
    parts = name.parts
    dotted = ".".join(p.name for p in parts)
    if name.is_global:
        if len(parts) == 1 and dotted in BUILTIN_FUNCTIONS:
            return dotted
        return resolve_global(tuple(p.name for p in parts), env.global_env, name.span)
    found = lookup_first(parts[0].name, env)
    if found is None or found.cls is None:
        if len(parts) == 1 and dotted in BUILTIN_FUNCTIONS:
            return dotted
        if found is None:
            raise LookupError_("L210", f"unknown function '{dotted}'", name.span,
                               hint=_did_you_mean(dotted, [*BUILTIN_FUNCTIONS,
                                                           *visible_names(env)]))
        raise LookupError_("L213", f"'{dotted}' is a component, not a function", name.span)
    ref = found.cls
    if isinstance(ref.definition, BuiltinType) and len(parts) == 1 and dotted in BUILTIN_FUNCTIONS:
        return dotted  # Integer(...), String(...)
    for p in parts[1:]:
        ref = member_class(ref, p.name, env.global_env, name.span)
    return ref


__all__ = ["lower", "lower_ref", "navigate", "leaf", "subscript", "FlattenError", "binary",
           "unary", "range_value", "lookup_function", "END_MARK", "InstantiationError",
           "lookup_class"]
