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

import difflib
import itertools
import math
from typing import TYPE_CHECKING

from ..diagnostics import Note, Span
from ..errors import FlattenError, InstantiationError, LookupError_
from ..flat import ir as F
from ..flat import names as N
from ..flat.builtins import BUILTINS, BuiltinType, EnumerationType
from ..syntax import ast as A
from . import arrays
from .constant import Evaluator, fold
from .operators import binary, product_tree, sum_tree, unary
from .scope import (
    ClassElement,
    ClassRef,
    ComponentElement,
    Env,
    lookup_first,
    member_class,
    resolve_global,
    resolve_type,
    visible_names,
)
from .values import (
    ArrayVal,
    InstRef,
    RecordVal,
    Value,
    array_map,
    from_python,
    from_rows,
    index_tuples,
    shape_of,
)

if TYPE_CHECKING:
    from .instance import InstComponent


_ARITH = {A.BinaryOperator.ADD: "+", A.BinaryOperator.SUB: "-", A.BinaryOperator.MUL: "*",
          A.BinaryOperator.DIV: "/", A.BinaryOperator.POW: "^"}
_ELEMENTWISE = {A.BinaryOperator.EADD: "+", A.BinaryOperator.ESUB: "-",
                A.BinaryOperator.EMUL: "*", A.BinaryOperator.EDIV: "/",
                A.BinaryOperator.EPOW: "^"}
_RELATIONAL = {A.BinaryOperator.LT: "<", A.BinaryOperator.LE: "<=", A.BinaryOperator.GT: ">",
               A.BinaryOperator.GE: ">=", A.BinaryOperator.EQ: "==", A.BinaryOperator.NE: "<>",
               A.BinaryOperator.AND: "and", A.BinaryOperator.OR: "or"}

END_MARK = "__end__"  # the iterator name that `end` in a subscript reads

# expressions nested deeper than this are refused (every walker of the flat model, and
# CasADi's, recurses on nesting): compute parts in intermediate variables
MAX_NESTING = 1000
_LINEAR_CHAIN = 32  # longer sums and products of scalars become balanced trees
# operators that chain left to right without parentheses, by precedence group
_CHAIN = {A.BinaryOperator.ADD: "+", A.BinaryOperator.SUB: "+", A.BinaryOperator.MUL: "*",
          A.BinaryOperator.DIV: "*", A.BinaryOperator.EADD: ".+", A.BinaryOperator.ESUB: ".+",
          A.BinaryOperator.EMUL: ".*", A.BinaryOperator.EDIV: ".*",
          A.BinaryOperator.AND: "and", A.BinaryOperator.OR: "or"}


# ---------------------------------------------------------------------------------------
# The lowering


class ExpressionLowering:
    """Expressions and component references (see the module docstring). Calls are lowered
    by the subclass (`frontend.calls.CallLowering`); what only structural evaluation
    knows (parameter values, constants, function signatures) is asked of `ev`."""

    def __init__(self, ev: Evaluator) -> None:
        self.ev = ev
        self._depth = 0  # nesting of the expression being lowered
        self._in_connect = False  # lowering the arguments of a connect equation
        self.graph_queries = False  # a Connections.isRoot/rooted was lowered (spec 9.4)

    def lower(self, expr: A.Expr, env: Env) -> Value:
        """The value of `expr` in `env` (see the module docstring)."""
        self._depth += 1
        try:
            if self._depth > MAX_NESTING:
                raise FlattenError(
                    "F409", f"this expression is nested more than {MAX_NESTING} levels deep, "
                            f"more than pml handles", getattr(expr, "span", None),
                    hint="compute parts of it in intermediate variables")
            match expr:  # the most frequent first
                case A.ComponentRef():
                    return self.lower_ref(expr, env)
                case A.FunctionPartial(func=func, named=named):
                    return self.function_argument(func, named, env, expr.span)
                case A.BinaryOp():
                    return self._binary(expr, env)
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
                        raise FlattenError("F402", "'end' can only be used inside subscripts",
                                           expr.span)
                    return env.iterators[END_MARK]
                case A.UnaryOp(op=op, operand=operand):
                    v = self.lower(operand, env)
                    word = "not" if op is A.UnaryOperator.NOT else ("-" if op in (
                        A.UnaryOperator.NEG, A.UnaryOperator.ENEG) else "+")
                    if word == "+":
                        return v
                    return array_map(lambda x: unary(word, _scalar(x, expr.span)), v)
                case A.IfExpr():
                    return self._if(expr, env)
                case A.Range():
                    return self._range(expr, env)
                case A.Call():
                    return self.lower_call(expr, env)
                case A.ArrayConstructor(elements=elements, iterators=iterators):
                    if iterators:
                        return self.comprehension(elements[0], iterators, env, expr.span)
                    return _stack([self.lower(e, env) for e in elements], expr.span)
                case A.MatrixConstructor(rows=rows):
                    return arrays.matrix_rows([[self.lower(e, env) for e in row] for row in rows],
                                              expr.span)
            raise FlattenError("F409", f"this expression is outside the subset "
                                       f"({type(expr).__name__})", getattr(expr, "span", None))
        finally:
            self._depth -= 1

    def lower_call(self, call: A.Call, env: Env) -> Value:
        """A call (implemented by `frontend.calls.CallLowering`)."""
        raise NotImplementedError

    def function_argument(self, func: A.Name, named, env: Env, span) -> Value:
        """A function partial application (implemented by `frontend.calls.CallLowering`)."""
        raise NotImplementedError

    # ------------------------------------------------------------------ evaluation
    def fold(self, v: Value, span: Span | None, what: str):
        """The Python value of a lowered value, parameters evaluated through `ev`."""
        return fold(v, span, what, self.ev)

    def evaluate(self, expr: A.Expr, env: Env, what: str):
        """The Python value of an expression that must be known at translation."""
        return fold(self.lower(expr, env), expr.span, what, self.ev)

    def iterator_values(self, it: A.ForIndex, env: Env) -> list[Value]:
        """The values a for-index takes: the elements of its range or array expression."""
        if it.range is None:
            raise InstantiationError("I306", f"'for {it.name}' without 'in' is outside the "
                                             f"subset", it.span,
                                     hint=f"write 'for {it.name} in 1:n'")
        v = self.lower(it.range, env)
        if not isinstance(v, ArrayVal):
            raise InstantiationError("I306", f"the range of '{it.name}' must be a vector",
                                     it.span)
        py = self.fold(v, it.range.span, f"the range of '{it.name}'")
        if len(v.shape) != 1:
            raise InstantiationError("I306", f"the range of '{it.name}' must be a vector",
                                     it.span)
        return [from_python(x) for x in py]

    # ------------------------------------------------------------------ operators
    def _binary(self, expr: A.BinaryOp, env: Env) -> Value:
        # a chain written without parentheses, a + b - c + ..., is a left-deep tree: its
        # spine is walked here, not recursed into (a 10,000-term sum), and a long sum or
        # product of scalars becomes a balanced tree (no walker of it recurses deeply)
        group = _CHAIN.get(expr.op)
        chain = [expr]
        while group is not None and isinstance(chain[-1].left, A.BinaryOp) and \
                _CHAIN.get(chain[-1].left.op) == group:
            chain.append(chain[-1].left)
        if len(chain) == 1:
            return self._apply(expr, self.lower(expr.left, env), self.lower(expr.right, env))
        chain.reverse()
        first = self.lower(chain[0].left, env)
        rights = [self.lower(node.right, env) for node in chain]
        if len(chain) > _LINEAR_CHAIN and not shape_of(first) and \
                not any(shape_of(r) for r in rights):
            ops = {node.op for node in chain}
            if ops <= {A.BinaryOperator.ADD, A.BinaryOperator.SUB}:
                return sum_tree([_scalar(first, expr.span)] + [
                    _scalar(r, node.span) if node.op is A.BinaryOperator.ADD
                    else unary("-", _scalar(r, node.span)) for node, r in zip(chain, rights)])
            if ops == {A.BinaryOperator.MUL}:
                return product_tree([_scalar(x, expr.span) for x in (first, *rights)])
        if len(chain) > MAX_NESTING:
            raise FlattenError("F409", f"this expression is a chain of {len(chain)} operations "
                                       f"that pml cannot regroup (more than {MAX_NESTING})",
                               expr.span, hint="compute parts of it in intermediate variables")
        acc = first
        for node, r in zip(chain, rights):
            acc = self._apply(node, acc, r)
        return acc

    def _apply(self, expr: A.BinaryOp, a: Value, b: Value) -> Value:
        """`a op b` for the lowered operands of the binary operation `expr`."""
        op = expr.op
        if op in _ELEMENTWISE or op in _RELATIONAL:
            word = _ELEMENTWISE.get(op) or _RELATIONAL[op]
            _check_same_shape(a, b, expr)
            return array_map(lambda x, y: binary(word, _scalar(x, expr.span),
                                                 _scalar(y, expr.span)), a, b)
        word = _ARITH[op]
        sa, sb = shape_of(a), shape_of(b)
        if not sa and not sb:
            return binary(word, _scalar(a, expr.span), _scalar(b, expr.span))
        if word in ("+", "-"):
            if sa != sb:
                raise FlattenError("F401", f"'{word}' needs arrays of the same size, found "
                                           f"{_shape_text(sa)} and {_shape_text(sb)}",
                                   expr.span,
                                   hint="use '.+'/'.-' to add a scalar to every element")
            return array_map(lambda x, y: binary(word, x, y), a, b)
        if word == "*":
            return arrays.multiply(a, b, expr.span)
        if word == "/" and sb == ():
            return array_map(lambda x: binary("/", x, b), a)
        if word == "^" and sb == () and len(sa) == 2:
            return arrays.matrix_power(a, b, expr.span)
        raise FlattenError("F401", f"'{word}' is not defined for {_shape_text(sa)} and "
                                   f"{_shape_text(sb)}", expr.span,
                           hint="elementwise operators are written '.*', './', '.^'")

    def _if(self, expr: A.IfExpr, env: Env) -> Value:
        # a branch whose condition is known at translation (a for index, a structural
        # parameter) decides which values are lowered at all: the others may be invalid
        # for this index, as in `if k == 1 then 0 else s[k - 1]` (Dymola and OpenModelica
        # agree)
        pending = []
        for cond, value in expr.branches:
            c = _scalar(self.lower(cond, env), cond.span)
            if isinstance(c, F.Lit):
                if c.value:
                    result = self.lower(value, env)
                    break
                continue
            pending.append((c, self.lower(value, env)))
        else:
            result = self.lower(expr.else_value, env)
        for c, v in reversed(pending):
            if shape_of(v) != shape_of(result):
                # branches of different sizes: the condition must be a parameter expression,
                # and only the branch it takes is the value
                result = v if self._size_condition(c, expr) else result
                continue
            result = _if_value(c, v, result, expr.span)
        return result

    def _size_condition(self, c: F.Expr, expr: A.IfExpr) -> bool:
        """The value of the condition `c` of an if-expression whose branches differ in
        size (a parameter expression: the parameters it reads become structural)."""
        try:
            x = self.fold(c, expr.span, "the condition of an if-expression whose branches "
                                        "have different sizes")
        except InstantiationError as e:
            raise FlattenError("F401", "the branches of an if-expression have different sizes "
                                       "and its condition is not known at translation: "
                                       + e.diagnostics[0].message, expr.span,
                               hint="branches of different sizes need a parameter condition "
                                    "(Modelica spec, if-expressions)") from None
        if not isinstance(x, bool):
            raise FlattenError("F404", f"the condition of an if-expression must be a Boolean, "
                                       f"found {x!r}", expr.span)
        return x

    def _range(self, expr: A.Range, env: Env) -> Value:
        start = self._bound(expr.start, env, "the start of a range")
        stop = self._bound(expr.stop, env, "the end of a range")
        step = self._bound(expr.step, env, "the step of a range") if expr.step else 1
        return range_value(start, step, stop, expr.span)

    def _bound(self, expr: A.Expr, env: Env, what: str):
        """A bound or step of a range: a scalar number (or an enumeration literal)."""
        x = self.evaluate(expr, env, what)
        if isinstance(x, (list, tuple)):
            raise FlattenError("F402", f"{what} must be a scalar, found an array", expr.span)
        if not isinstance(x, (int, float, F.EnumLit)):
            raise FlattenError("F404", f"{what} must be a number, found {x!r}", expr.span)
        return x

    def comprehension(self, body: A.Expr, iterators: tuple[A.ForIndex, ...], env: Env,
                      span) -> Value:
        """`{e for i in I, j in J}` is `{{e for i in I} for j in J}`: the last iterator is
        the outer dimension (spec 10.4.2.1 as written; OpenModelica and Dymola agree)."""
        it = iterators[-1]
        rows = []
        for v in self.iterator_values(it, env):
            inner = env.with_iterator(it.name, v)
            if len(iterators) > 1:
                rows.append(self.comprehension(body, iterators[:-1], inner, span))
            else:
                rows.append(self.lower(body, inner))
        return _stack(rows, span)

    # ------------------------------------------------------------------ references
    def lower_connector(self, cref: A.ComponentRef, env: Env) -> Value:
        """An argument of connect: the one place a conditional component may be named,
        besides its modifiers (spec 4.4.5)."""
        self._in_connect = True
        try:
            return self.lower_ref(cref, env)
        finally:
            self._in_connect = False

    def lower_ref(self, cref: A.ComponentRef, env: Env) -> Value:
        parts = cref.parts
        first = parts[0].name
        if cref.is_global:
            return self._class_path(resolve_global((first,), env.scope, cref.span), parts, 1,
                                    cref, env)
        found = lookup_first(first, env, span=parts[0].span)
        if found is None:
            if first == "time" and len(parts) == 1:
                return F.TIME
            raise LookupError_("L210", f"unknown name '{first}'", parts[0].span,
                               hint=did_you_mean(first, [n for n in dict.fromkeys(
                                   visible_names(env)) if n != first]))
        if found.is_iterator:
            value = self._subscripted(found.iterator, parts[0], env)
            for part in parts[1:]:  # fields of a record value (a function's record variable)
                value = self._field_of(value, part, cref, env)
            return value
        if found.component is not None:
            comp = found.instance.component(first)
            return self.navigate(comp, parts, 0, cref, env)
        return self._class_path(found.cls, parts, 1, cref, env)

    def _field_of(self, value: Value, part: A.RefPart, cref: A.ComponentRef, env: Env) -> Value:
        if isinstance(value, RecordVal):
            for n, v in value.fields:
                if n == part.name:
                    return self._subscripted(v, part, env)
            raise LookupError_("L210", f"'{cref.dotted}': the record has no field "
                                       f"'{part.name}'", part.span,
                               hint=did_you_mean(part.name, [n for n, _ in value.fields]))
        raise FlattenError("F402", f"'{cref.dotted}': only records have fields", part.span)

    def _class_path(self, ref: ClassRef, parts, i: int, cref: A.ComponentRef, env: Env) -> Value:
        """`Pkg.Sub.constant` or `Enum.literal`: walk classes, then a constant component."""
        g = env.scope
        while i < len(parts):
            name = parts[i].name
            rt = resolve_type(ref)
            if isinstance(rt.base.definition, EnumerationType):
                enum = rt.base.definition
                idx = enum.index(name)
                if idx is None or i != len(parts) - 1:
                    raise LookupError_("L211", f"'{name}' is not a literal of the enumeration "
                                               f"'{enum.name}'", parts[i].span,
                                       hint=did_you_mean(name, list(enum.literals)))
                return F.EnumLit(enum.name, name, idx)
            if ref.is_builtin:
                raise LookupError_("L211", f"'{ref.full_name}' has no member '{name}'",
                                   parts[i].span)
            inst = g.package_instance(rt.base)
            el = inst.element(name)
            if isinstance(el, ClassElement):
                ref = el.ref()
                i += 1
                continue
            if isinstance(el, ComponentElement):
                if el.protected:
                    raise _protected(name, rt.base.full_name, parts[i].span, el)
                return self.navigate(inst.component(name), parts, i, cref, env)
            raise LookupError_("L211", f"'{name}' is not an element of '{rt.base.full_name}'",
                               parts[i].span, hint=did_you_mean(name, inst.element_names()))
        raise LookupError_("L215", f"'{cref.dotted}' is a class, not a value", cref.span)

    def _subscripted(self, value: Value, part: A.RefPart, env: Env) -> Value:
        if not part.subscripts:
            return value
        if not isinstance(value, ArrayVal):
            raise FlattenError("F402", f"'{part.name}' is a scalar and cannot be subscripted",
                               part.span)
        return self.subscript(value, part.subscripts, env, part.span)

    def subscript(self, value: ArrayVal, subs, env: Env, span) -> Value:
        """`value[subs]` for an array value (slices keep their dimension)."""
        if len(subs) > len(value.shape):
            raise FlattenError("F403", f"{len(subs)} subscripts for an array with "
                                       f"{len(value.shape)} dimensions", span)
        selections, dynamic = [], {}
        for pos, (s, n) in enumerate(zip(subs, value.shape, strict=False)):
            try:
                selections.append(self._selection(s, n, env))
            except InstantiationError as e:
                index = self._dynamic_index(s, n, env, e)
                dynamic[pos] = index
                selections.append(([1], False))  # stands for the element chosen at run time
        selections += [(list(range(1, n + 1)), True) for n in value.shape[len(subs):]]
        if dynamic:
            return _gather(lambda idx: _choose(value, list(idx), dynamic, span), selections)
        return _gather(lambda idx: value.at(idx), selections)

    def _dynamic_index(self, sub, size: int, env: Env, error: InstantiationError) -> F.Expr:
        """A scalar subscript known only at run time (an Integer input of a function,
        `R.T[sequence[3], :]`): its expression, else the error that it cannot be folded."""
        if error.code != "I306" or isinstance(sub, A.Colon):
            raise error
        v = self.lower(sub, env.with_iterator(END_MARK, F.Lit(size)))
        if isinstance(v, ArrayVal) or not F.variable_names(v):
            raise error
        return v

    def _selection(self, sub, size: int, env: Env) -> tuple[list[int], bool]:
        """The indices one subscript selects, and whether it keeps its dimension."""
        if isinstance(sub, A.Colon):
            return list(range(1, size + 1)), True
        v = self.lower(sub, env.with_iterator(END_MARK, F.Lit(size)))
        py = self.fold(v, sub.span, "a subscript")
        many = isinstance(py, list)
        out = []
        for k in (py if many else [py]):
            if isinstance(k, F.EnumLit):
                k = k.index
            if isinstance(k, bool) or not isinstance(k, int):
                raise FlattenError("F403", f"a subscript must be an Integer, found {k!r}",
                                   sub.span)
            if not 1 <= k <= size:
                raise FlattenError("F403", f"subscript {k} is out of range 1..{size}", sub.span)
            out.append(k)
        return out, many

    def navigate(self, comp: InstComponent, parts, i: int, cref: A.ComponentRef,
                 env: Env) -> Value:
        """The value of `parts[i:]` starting at component `comp` (of an instance)."""
        target = comp.outer_target
        if target is not None:
            comp = target
        if not comp.enabled:
            raise FlattenError(
                "F406", f"'{comp.path}' is a conditional component that is not present "
                        f"(its condition is false)", cref.span,
                hint="a disabled conditional component may only appear in connect equations")
        if comp.element.condition() is not None and not self._in_connect:
            raise FlattenError(
                "F406", f"'{comp.path}' is a conditional component: it may only be modified or "
                        f"used in connect equations (spec 4.4.5), not in expressions", cref.span,
                hint="connect it, or declare it without a condition")
        part = parts[i]
        dims = comp.dims
        if not dims and not part.subscripts:  # the common case: a scalar without subscripts
            if i + 1 < len(parts):
                return self._member(comp, (), parts, i, cref, env)
            return self.leaf(comp, (), cref.span)
        if len(part.subscripts) > len(dims):
            raise FlattenError("F403", f"'{comp.name}' has {len(dims)} dimension(s) but "
                                       f"{len(part.subscripts)} subscript(s)", part.span)
        selections = [self._selection(s, n, env) for s, n in
                      zip(part.subscripts, dims, strict=False)]
        selections += [(list(range(1, n + 1)), True) for n in dims[len(part.subscripts):]]

        def element(idx: tuple[int, ...]) -> Value:
            if i + 1 < len(parts):
                return self._member(comp, idx, parts, i, cref, env)
            return self.leaf(comp, idx, cref.span)

        return _gather(element, selections)

    def _member(self, comp: InstComponent, idx, parts, i: int, cref, env: Env) -> Value:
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
                hint=did_you_mean(nxt, [e.name for e in inst.component_elements()
                                        if not e.protected]))
        if el.protected:
            raise _protected(nxt, inst.full_name, parts[i + 1].span, el)
        return self.navigate(inst.component(nxt), parts, i + 1, cref, env)

    def leaf(self, comp: InstComponent, idx: tuple[int, ...], span: Span | None) -> Value:
        """The value of one element of a component: a variable, a constant's value, or a
        reference to a structured element."""
        if not comp.is_builtin:
            return InstRef(comp, idx)
        if comp.prefix.variability is A.Variability.CONSTANT or comp.owner.path is None:
            return self.ev.constant_value(comp, idx, span)
        name = N.element(comp.path, idx)
        self.ev.leaves[name] = (comp, idx)
        if comp.prefix.variability is A.Variability.PARAMETER and \
                comp.type.base.full_name == "String" and comp.mod.binding is not None:
            # a String parameter is known while flattening (the compiled model has no
            # strings): `Strings.isEmpty(fileName)` runs then (the MSL's table blocks)
            return F.Lit(self.ev.variable_value(name, span, f"the String parameter '{name}'"))
        return F.Var(name)

    def leaves_of(self, comp: InstComponent, span: Span | None) -> Value:
        """The value of a whole component (an array of its elements' values)."""
        dims = comp.dims
        if not dims:
            return self.leaf(comp, (), span)
        vals = [self.leaf(comp, idx, span) for idx in index_tuples(dims)]
        return ArrayVal(dims, tuple(vals))


# ---------------------------------------------------------------------------------------
# Helpers


def _protected(name: str, owner: str, span: Span | None, el: ComponentElement) -> LookupError_:
    return LookupError_("L216", f"'{name}' is protected in '{owner}': it cannot be used from "
                                f"outside the class (spec 4.1)", span,
                        hint="use a public element, or declare it public",
                        notes=[Note("declared protected here", el.span)])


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


def _check_same_shape(a: Value, b: Value, expr) -> None:
    sa, sb = shape_of(a), shape_of(b)
    if sa and sb and sa != sb:
        raise FlattenError("F401", f"size mismatch: {_shape_text(sa)} and {_shape_text(sb)}",
                           expr.span)


def range_value(start, step, stop, span: Span | None) -> ArrayVal:
    if isinstance(start, F.EnumLit):
        raise FlattenError("F409", "ranges of enumerations are outside the subset", span)
    if step == 0:
        raise FlattenError("F404", "the step of a range cannot be zero", span)
    if not all(math.isfinite(x) for x in (start, step, stop)):
        raise FlattenError("F404", f"the range {start}:{step}:{stop} has a bound or a step "
                                   "that is not a finite number", span)
    if all(isinstance(x, int) and not isinstance(x, bool) for x in (start, step, stop)):
        r = range(start, stop + (1 if step > 0 else -1), step)
        _check_range_size(len(r), span)
        items = list(r)
    else:
        n = max(int((stop - start) / step + 1e-10) + 1, 0)
        _check_range_size(n, span)
        items = [start + k * step for k in range(n)]
    return ArrayVal((len(items),), tuple(F.Lit(x) for x in items))


MAX_RANGE = 10_000_000  # elements: a sanity bound (1e300 elements would never finish)


def _check_range_size(n: int, span: Span | None) -> None:
    if n > MAX_RANGE:
        raise FlattenError("F404", f"this range has {n:.3g} elements, more than pml handles "
                                   f"({MAX_RANGE:,})", span)


def did_you_mean(name: str, candidates: list[str]) -> str | None:
    close = difflib.get_close_matches(name, candidates, n=3, cutoff=0.6)
    return ("did you mean " + " or ".join(f"'{c}'" for c in close) + "?") if close else None


def _if_value(c: F.Expr, then: Value, else_: Value, span) -> Value:
    """`if c then then else else_` element by element, and field by field for records
    (the MSL's `R_rel = if ... then Frames.planarRotation(...) else ...`)."""
    if isinstance(then, RecordVal) and isinstance(else_, RecordVal):
        names = [n for n, _ in then.fields]
        if names != [n for n, _ in else_.fields]:
            raise FlattenError("F401", "the branches of an if-expression are records with "
                                       "different fields", span)
        return RecordVal(then.type_name, tuple(
            (n, _if_value(c, a, b, span)) for (n, a), (_, b) in zip(then.fields, else_.fields)))
    if isinstance(then, ArrayVal) and isinstance(else_, ArrayVal) and any(
            isinstance(x, RecordVal) for x in then.items):
        return ArrayVal(then.shape, tuple(_if_value(c, a, b, span)
                                          for a, b in zip(then.items, else_.items)))
    return array_map(lambda t, e: F.IfExp(c, t, e), then, else_)


def _choose(value: ArrayVal, idx: list[int], dynamic: dict[int, F.Expr], span) -> Value:
    """The element `idx` of `value` where the positions in `dynamic` are chosen at run
    time: `if i == 1 then v[1] elseif i == 2 then v[2] ...` (each a scalar expression)."""
    if not dynamic:
        item = value.at(tuple(idx))
        if isinstance(item, (InstRef, RecordVal, ArrayVal)):
            raise FlattenError("F409", "a subscript known only at run time must select "
                                       "numbers, not records", span)
        return item
    pos = min(dynamic)
    rest = {k: v for k, v in dynamic.items() if k != pos}
    index = dynamic[pos]
    n = value.shape[pos]
    out = _choose(value, idx[:pos] + [n] + idx[pos + 1:], rest, span)
    for k in range(n - 1, 0, -1):
        out = F.IfExp(F.Binary("==", index, F.Lit(k)),
                      _choose(value, idx[:pos] + [k] + idx[pos + 1:], rest, span), out)
    return out


def _gather(get, selections: list[tuple[list[int], bool]]) -> Value:
    shape = tuple(len(s) for s, keep in selections if keep)
    items = tuple(get(idx) for idx in itertools.product(*(s for s, _ in selections)))
    if not shape:
        return items[0]
    return ArrayVal(shape, items)


def lookup_function(name: A.ComponentRef, env: Env) -> ClassRef | str:
    """A called name: a built-in function's name, or the class of a Modelica function or
    record constructor."""
    parts = name.parts
    dotted = ".".join(p.name for p in parts)
    if name.is_global:
        if len(parts) == 1 and dotted in BUILTINS:
            return dotted
        return resolve_global(tuple(p.name for p in parts), env.scope, name.span)
    found = lookup_first(parts[0].name, env)
    if found is None or found.cls is None:
        if len(parts) == 1 and dotted in BUILTINS:
            return dotted
        if found is None:
            raise LookupError_("L210", f"unknown function '{dotted}'", name.span,
                               hint=did_you_mean(dotted, [*BUILTINS, *visible_names(env)]))
        member = _component_function(found, parts) if len(parts) > 1 else None
        if member is not None:
            return member
        raise LookupError_("L213", f"'{dotted}' is a component, not a function", name.span)
    ref = found.cls
    if isinstance(ref.definition, BuiltinType) and len(parts) == 1 and dotted in BUILTINS:
        return dotted  # Integer(...), String(...)
    for p in parts[1:]:
        ref = member_class(ref, p.name, env.scope, name.span)
    return ref


def _component_function(found, parts) -> ClassRef | None:
    """The function `c.f` named through a scalar component `c` whose class declares it
    (spec 5.3.2: the MultiBody World's `world.gravityAcceleration`), as a class of that
    component's instance, so that its modifications refer to the component's values."""
    if found.component is None or found.instance is None:
        return None
    comp = found.instance.component(parts[0].name)
    for i, part in enumerate(parts[1:], 1):
        comp = comp.outer_target or comp
        if comp.is_builtin or comp.dims or part.subscripts or parts[i - 1].subscripts:
            return None
        el = comp.instance(()).element(part.name)
        if isinstance(el, ClassElement) and i == len(parts) - 1:
            return el.ref()
        if not isinstance(el, ComponentElement):
            return None
        comp = comp.instance(()).component(part.name)
    return None
