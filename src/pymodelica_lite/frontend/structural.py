"""Structural evaluation: the values that must be known to build the flat model (array
sizes, for ranges, subscripts, conditions of conditional components and of if-equations
on parameters, constants), and Modelica functions called with literal arguments
(interpreted). I306 diagnostics.

Consumes the instance graph (parameter bindings, through their lowered values); produces
Python values and literal values. `StructuralEvaluator` implements the `Evaluator`
protocol (`frontend.constant`) that instances and lowering are given; it owns what one
flattening evaluates: the flat variables lowered so far (`leaves`), the parameters whose
values shaped the model (`structural`), the names being evaluated (cycle detection), the
lowered bindings, and the functions called (`frontend.functions.FunctionBuilder`). Other
parameters stay symbolic in the flat model.
"""

from __future__ import annotations

import itertools
from typing import TYPE_CHECKING

from ..diagnostics import Note, Span
from ..errors import InstantiationError
from ..flat import ir as F
from ..flat.builtins import BuiltinType
from ..syntax import ast as A
from .calls import Signature, function_signature
from .constant import cannot, fold
from .functions import FunctionBuilder
from .modifiers import Binding
from .scope import ClassRef, Env, LookupScope, lookup_class, resolve_type
from .statements import Lowering
from .values import ArrayVal, InstRef, RecordVal, Value, as_python, from_python

if TYPE_CHECKING:
    from .instance import InstComponent

_MAX_LOOP = 1_000_000
_MAX_DEPTH = 64  # nested calls of one function run while flattening


class StructuralEvaluator:
    """The structural values of one flattening (see the module docstring)."""

    def __init__(self, scope: LookupScope) -> None:
        self.scope = scope
        self.lw = Lowering(self)
        self.functions = FunctionBuilder(self.lw)
        # flat variable name -> (component, index), for every variable lowered so far
        self.leaves: dict[str, tuple[InstComponent, tuple[int, ...]]] = {}
        # parameters whose values shaped the model (changing them needs a new flattening)
        self.structural: set[str] = set()
        self._evaluating: set[object] = set()
        # lowered bindings by (id(expr), id(env)), holding both objects to keep ids unique
        self._lowered: dict[tuple[int, int], tuple[object, object, Value]] = {}

    # ------------------------------------------------------------------ the protocol
    def variable_value(self, name: str, span: Span | None, what: str):
        entry = self.leaves.get(name)
        if entry is None:
            raise cannot(what, f"'{name}' is unknown", span)
        comp, idx = entry
        self.structural.add(name)  # a value needed to build the model (size, range, ...)
        if comp.prefix.variability not in (A.Variability.PARAMETER, A.Variability.CONSTANT):
            raise cannot(what, f"'{name}' is not a parameter", span,
                         hint="array sizes, for ranges and conditions must be parameter "
                              "expressions",
                         notes=[Note(f"'{name}' is declared here", comp.span)])
        with self._guard(name, what, span, f"the value of '{name}' depends on itself"):
            value = self.parameter_value(comp, idx, span, what)
            return fold(self._calls_run(value, span, what), span, what, self)

    def _calls_run(self, v: Value, span, what: str) -> Value:
        """`v` with its calls of Modelica functions on arguments known now replaced by
        their results (a parameter bound to `f(p)` of parameters p was left a call when
        it was lowered: `ns = realFFTsamplePoints(f_max, f_res)` as an array size)."""
        run = lambda x: self._calls_run(x, span, what)  # noqa: E731
        match v:
            case ArrayVal(shape=shape, items=items):
                return ArrayVal(shape, tuple(run(x) for x in items))
            case F.Call(func=f, args=args, index=1, part=""):
                ref = self.functions.function_of(f)
                if ref is None:
                    return F.Call(f, tuple(run(a) for a in args))
                known = [from_python(fold(run(a), span, what, self)) for a in args]
                result = self.interpret(ref, known, span)
                return result if result is not None else v
            case F.Binary(op=op, left=a, right=b):
                return F.Binary(op, run(a), run(b))
            case F.Unary(op=op, operand=a):
                return F.Unary(op, run(a))
            case F.IfExp(condition=c, then=t, else_=e):
                return F.IfExp(run(c), run(t), run(e))
            case F.ArrayLit(elements=els):
                return F.ArrayLit(tuple(run(x) for x in els))
        return v

    def constant_value(self, comp: InstComponent, idx: tuple[int, ...],
                       span: Span | None) -> Value:
        """A constant (or a package element, which must be constant) as a literal value."""
        if comp.prefix.variability is not A.Variability.CONSTANT:
            raise InstantiationError(
                "I306", f"'{comp.path}' is not a constant: only constants can be used from "
                        f"outside a model (from a package or enclosing class)", span,
                notes=[Note("declared here", comp.span)])
        what = f"the constant '{comp.path}'"
        with self._guard((comp, idx), f"'{comp.path}'", span, "its value depends on itself"):
            py = fold(self.parameter_value(comp, idx, span, what), span, what, self)
        if comp.type.base.full_name == "Real" and isinstance(py, int) and \
                not isinstance(py, bool):
            py = float(py)
        return from_python(py)

    def dimension(self, sub, env: Env, comp: InstComponent) -> int:
        """One array dimension of a declaration (`:` takes the size of the binding)."""
        if isinstance(sub, A.Colon):
            return self._colon_dimension(sub, comp)
        n = self.lw.evaluate(sub, env, f"the size of '{comp.path}'")
        if isinstance(n, F.EnumLit):
            raise InstantiationError("I308", "enumeration-sized arrays are outside the subset",
                                     sub.span)
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise InstantiationError("I308", f"an array size must be a non-negative Integer, "
                                             f"found {n!r}", sub.span)
        return n

    def _colon_dimension(self, sub: A.Colon, comp: InstComponent) -> int:
        b = comp.element.mod.binding
        if b is None:
            raise InstantiationError("I308", f"the size of '{comp.path}' is ':' but it has no "
                                             f"binding to take the size from", comp.span)
        v = self.binding_value(b)
        dims = [s for s, _ in comp.element.subscripts()]
        k = next(i for i, s in enumerate(dims) if s is sub)
        shape = v.shape if isinstance(v, ArrayVal) else ()
        if k >= len(shape):
            raise InstantiationError("I308", f"the binding of '{comp.path}' has fewer "
                                             f"dimensions than its declaration", b.span)
        return shape[k]

    def condition(self, expr: A.Expr, env: Env, what: str) -> bool:
        x = self.lw.evaluate(expr, env, what)
        if not isinstance(x, bool):
            raise InstantiationError("I306", f"{what} must be a Boolean, found {x!r}",
                                     expr.span)
        return x

    def specialize(self, ref: ClassRef, shapes: tuple[tuple[int, ...], ...]) -> Signature:
        return self.functions.signature(ref, shapes)

    def interpret(self, ref: ClassRef, args: list[Value], span: Span | None,
                  outputs: int | None = None) -> Value | list[Value] | None:
        return _Interpreter(self.lw).call(ref, args, self._evaluating, outputs)

    # ------------------------------------------------------------------ bindings
    def binding_value(self, b: Binding) -> Value:
        """The lowered value of a binding, narrowed to the array element it stands for."""
        v = self._lowered_binding(b)
        for i in b.index:
            if not isinstance(v, ArrayVal):
                raise InstantiationError(
                    "I304", "the modifier of an array of components must be an array (or use "
                            "'each')", b.span,
                    hint="write 'each' before this modifier (or before the one that "
                         "encloses it) to give every element the same value")
            rows = v.rows()
            if i > len(rows):
                raise InstantiationError("I304", f"the array modifier has {len(rows)} "
                                                 f"elements, fewer than the component array",
                                         b.span)
            v = rows[i - 1]
        return v

    def _lowered_binding(self, b: Binding) -> Value:
        """`lower(b.expr, b.env)`, once per expression and environment: the elements of an
        array of components share one array binding, which must not be lowered per
        element."""
        key = (id(b.expr), id(b.env))
        hit = self._lowered.get(key)
        if hit is not None and hit[0] is b.expr and hit[1] is b.env:
            return hit[2]
        v = self.lw.lower(b.expr, b.env)
        self._lowered[key] = (b.expr, b.env, v)
        return v

    def parameter_value(self, comp: InstComponent, idx: tuple[int, ...], span: Span | None,
                        what: str) -> Value:
        """The value of a parameter or constant element: its binding, a record binding of
        the enclosing component, or (for a parameter without binding) its start value."""
        mod = comp.mod
        outer = self.enclosing_record_value(comp)  # a whole-record value wins over fields
        if outer is not None:
            return element_of(outer, idx, span, comp.path)
        b = mod.binding
        if b is not None:
            return element_of(self.binding_value(b), idx, span, comp.path)
        start = mod.sub("start")
        if start is not None and start.binding is not None:
            return element_of(self.binding_value(start.binding), idx, span, comp.path)
        raise cannot(what, f"'{comp.path}' has no value", span,
                     hint=f"give '{comp.path}' a binding, e.g. '{comp.name} = ...'",
                     notes=[Note("declared here", comp.span)])

    def enclosing_record_value(self, comp: InstComponent) -> Value | None:
        """The field `comp` of a record component bound as a whole (`Rec r = Rec(...)`)."""
        owner = comp.owner.owner
        if owner is None or owner.is_builtin:
            return None
        b = owner.element.mod.binding
        if b is None:
            return None
        v = self.binding_value(b)
        if isinstance(v, RecordVal):
            try:
                return v.field(comp.name)
            except KeyError:
                return None
        if isinstance(v, InstRef):
            return self.lw.leaf(v.instance.component(comp.name), (), comp.span)
        return None

    def _guard(self, key, what: str, span, why: str) -> _Guard:
        return _Guard(self._evaluating, key, what, span, why)


class _Guard:
    """Cycle detection: `key` is being evaluated inside the `with` block."""

    def __init__(self, evaluating: set, key, what: str, span, why: str) -> None:
        self.evaluating, self.key, self.what, self.span, self.why = evaluating, key, what, \
            span, why

    def __enter__(self) -> None:
        if self.key in self.evaluating:
            raise cannot(self.what, self.why, self.span)
        self.evaluating.add(self.key)

    def __exit__(self, *exc) -> bool:
        self.evaluating.discard(self.key)
        return False


def element_of(v: Value, idx: tuple[int, ...], span: Span | None, name: str) -> Value:
    """Element `idx` of an array value (a scalar stands for each of its elements)."""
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


# ---------------------------------------------------------------------------------------
# Modelica functions with literal arguments


class _Return(Exception):
    pass


class _Break(Exception):
    pass


class _NotRunnable(Exception):
    pass


class _Interpreter:
    """Runs a function's algorithm on literal values; gives up (None) on anything it does
    not run, and the call then stays a call. Arrays are literal `ArrayVal`s: a variable
    declared with sizes (known from the inputs' values, `output Real y[n]`, spec 12.4.4)
    starts as an array of zeros, and an assignment to `y[i]`, `y[2:n]` or `y[:, j]`
    replaces those elements. A function may call itself (to depth `_MAX_DEPTH`)."""

    def __init__(self, lw: Lowering) -> None:
        self.lw = lw
        self._inputs: set[str] = set()

    def call(self, ref: ClassRef, args: list[Value], evaluating: set,
             outputs: int | None = None) -> Value | list[Value] | None:
        depth = sum(1 for k in evaluating if isinstance(k, tuple) and k[:2] == ("call",
                                                                              ref.full_name))
        if depth >= _MAX_DEPTH:
            return None  # deep recursion: leave it to run time
        key = ("call", ref.full_name, depth)
        ins, outs = function_signature(ref)
        self._inputs = {p.name for p in ins}
        inst = (ref.env.scope if isinstance(ref.env, Env) else ref.env).package_instance(ref)
        local: dict[str, Value] = {p.name: a for p, a in zip(ins, args)}
        env = inst.env
        evaluating.add(key)
        try:
            for el in inst.component_elements():
                if el.name in local:
                    continue
                if el.mod.binding is not None:
                    local[el.name] = self._literal(self._lower(el.mod.binding.expr, env, local))
                else:
                    self._declare(el, env, local)
            for section in inst.sections:
                if isinstance(section.node, A.AlgorithmSection) and not section.node.initial:
                    try:
                        self._run(section.node.statements, section.env, local)
                    except _Return:
                        pass
                elif isinstance(section.node, A.EquationSection) and section.node.equations:
                    return None
        except _NotRunnable:
            return None
        finally:
            evaluating.discard(key)
        if outputs is None:
            return local.get(outs[0].name)
        results = [local.get(o.name) for o in outs[:outputs]]
        return None if any(r is None for r in results) else results

    def _declare(self, el, env: Env, local: dict[str, Value]) -> None:
        """A variable without binding: an array of zeros of its declared sizes (when they
        are known here), a scalar is unset until assigned."""
        dims = self.lw.declared_sizes(el, _bound(env, local))
        if not dims or None in dims:
            return
        base = resolve_type(lookup_class(el.clause.type_name, el.env)).base.definition
        if not isinstance(base, BuiltinType):
            return  # records and enumerations: only whole assignments
        zero = {F.BaseType.INTEGER: 0, F.BaseType.BOOLEAN: False,
                F.BaseType.STRING: ""}.get(base.base, 0.0)
        n = 1
        for d in dims:
            n *= d
        local[el.name] = ArrayVal(tuple(dims), (F.Lit(zero),) * n)

    def _lower(self, expr: A.Expr, env: Env, local: dict[str, Value]) -> Value:
        return self.lw.lower(expr, _bound(env, local))

    @staticmethod
    def _literal(v: Value) -> Value:
        py = as_python(v)
        if py is None:
            raise _NotRunnable()
        return from_python(py)

    def _truth(self, expr: A.Expr, env: Env, local) -> bool:
        return bool(as_python(self._literal(self._lower(expr, env, local))))

    def _assign(self, target: A.ComponentRef, value: Value, env: Env, local) -> None:
        if len(target.parts) != 1 or target.parts[0].name in self._inputs:
            raise _NotRunnable()  # an input assigned: F412 when its body is built
        part = target.parts[0]
        if not part.subscripts:
            local[part.name] = value
            return
        old = local.get(part.name)
        if not isinstance(old, ArrayVal) or len(part.subscripts) > len(old.shape):
            raise _NotRunnable()
        benv = _bound(env, local)
        selections = [self.lw._selection(sub, n, benv)
                      for sub, n in zip(part.subscripts, old.shape, strict=False)]
        selections += [(list(range(1, n + 1)), True) for n in old.shape[len(selections):]]
        shape = tuple(len(ix) for ix, keep in selections if keep)
        if (value.shape if isinstance(value, ArrayVal) else ()) != shape:
            raise _NotRunnable()  # a size mismatch: reported when the body is built
        items = list(old.items)
        new = value.items if isinstance(value, ArrayVal) else (value,)
        for k, idx in enumerate(itertools.product(*(ix for ix, _ in selections))):
            flat = 0
            for i, d in zip(idx, old.shape):
                flat = flat * d + (i - 1)
            items[flat] = new[k]
        local[part.name] = ArrayVal(old.shape, tuple(items))

    def _run(self, stmts, env: Env, local: dict[str, Value]) -> None:
        for st in stmts:
            match st:
                case A.Assignment(target=target, value=value):
                    self._assign(target, self._literal(self._lower(value, env, local)), env,
                                 local)
                case A.TupleAssignment(targets=outs, value=call):
                    values = self.lw.lower_outputs(call, _bound(env, local), len(outs.targets))
                    for t, v in zip(outs.targets, values):
                        if t is None:
                            continue
                        if not isinstance(t, A.ComponentRef):
                            raise _NotRunnable()
                        self._assign(t, self._literal(v), env, local)
                case A.IfStatement(branches=branches, else_body=else_body):
                    for cond, body in branches:
                        if self._truth(cond, env, local):
                            self._run(body, env, local)
                            break
                    else:
                        self._run(else_body, env, local)
                case A.WhileStatement(condition=cond, body=body):
                    self._while(cond, body, env, local)
                case A.ForStatement(indices=indices, body=body):
                    self._for(indices, body, env, local)
                case A.BreakStatement():
                    raise _Break()
                case A.ReturnStatement():
                    raise _Return()
                case A.CallStatement(call=call) if call.func.dotted in ("assert",):
                    continue
                case _:
                    raise _NotRunnable()

    def _while(self, cond, body, env: Env, local) -> None:
        n = 0
        while self._truth(cond, env, local):
            n += 1
            if n > _MAX_LOOP:
                raise _NotRunnable()
            try:
                self._run(body, env, local)
            except _Break:
                break

    def _for(self, indices, body, env: Env, local) -> None:
        if len(indices) != 1:
            raise _NotRunnable()
        it = indices[0]
        for value in self.lw.iterator_values(it, _bound(env, local)):
            local[it.name] = value
            try:
                self._run(body, env, local)
            except _Break:
                break
        local.pop(it.name, None)


def _bound(env: Env, local: dict[str, Value]) -> Env:
    e = env
    for k, v in local.items():
        e = e.with_iterator(k, v)
    return e
