"""Lowering of calls: built-in operators and functions (by their entry in
`flat.builtins.BUILTINS`), array built-ins, reductions, Modelica functions (calls of
their specialization to the argument sizes, one call per element of an array or record
output) and record constructors (spec 12.4, 12.6).

Consumes an `A.Call` and its `Env`; produces a `Value`. A Modelica function called with
literal arguments is interpreted (`Evaluator.interpret`); otherwise the call names the
function's specialization, whose signature comes from `Evaluator.specialize`; the
bodies of the functions a flat model calls are built after flattening
(`frontend.functions.collect_functions`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..diagnostics import Note, PmlError
from ..errors import FlattenError, InstantiationError
from ..flat import ir as F
from ..flat import names as N
from ..flat.builtins import BUILTINS, REDUCTIONS, Kind, fold_builtin
from ..syntax import ast as A
from . import arrays
from . import connection_graph as graph
from .lower import ExpressionLowering, lookup_function
from .modifiers import EMPTY, Mod
from .operators import binary
from .scope import (
    ClassRef,
    ComponentElement,
    Env,
    LookupScope,
    lookup_class,
    lookup_first,
    resolve_type,
)
from .values import (
    ArrayVal,
    FunctionVal,
    InstRef,
    RecordVal,
    Value,
    array_map,
    from_python,
    from_rows,
    index_tuples,
    shape_of,
)


@dataclass(frozen=True, slots=True)
class Signature:
    """A function specialized to the sizes of its array arguments: its flat name
    (`P.f<u[3]>`), its flat outputs, and the value of each declared output in terms of
    the flat outputs (`Var("y[2]")`, a record of `Var("h.L")`, ...)."""

    name: str
    outputs: tuple[F.FunctionParam, ...]
    results: tuple[Value, ...]


class CallLowering(ExpressionLowering):
    """Expressions with calls (see the module docstring)."""

    def lower_call(self, call: A.Call, env: Env) -> Value:
        if not call.func.is_global and len(call.func.parts) == 1:
            fv = env.iterators.get(call.func.parts[0].name)
            if isinstance(fv, FunctionVal):  # a functional input called (spec 12.4.2)
                return self._function_call(fv.ref, call, env, bound=fv.bound)
        query = _graph_query(call, env)
        if query is not None:
            return self._graph_query(query, call, env)
        target = lookup_function(call.func, env)
        if isinstance(target, str):
            return self._builtin(target, call, env)
        rt = resolve_type(target)
        kind = rt.base.restriction
        if kind in (A.Restriction.RECORD, A.Restriction.OPERATOR_RECORD):
            return self._record_constructor(rt.base, call, env)
        if kind not in (A.Restriction.FUNCTION, A.Restriction.OPERATOR_FUNCTION):
            raise FlattenError("F404", f"'{call.func.dotted}' is a {kind.value}, not a function",
                               call.span)
        return self._function_call(rt.base, call, env, defaults=rt.mod)

    def _graph_query(self, kind: str, call: A.Call, env: Env) -> Value:
        """`Connections.isRoot(A.R)`, `Connections.rooted(A.R)` (spec 9.4.1) or
        `cardinality(c)`: a placeholder answered once all connect equations are known."""
        if len(call.args) != 1 or call.named:
            what = "a connector" if kind == graph.CARDINALITY else \
                "an overdetermined record or type in a connector"
            raise FlattenError("F404", f"{kind}() takes one argument, {what}", call.span)
        self.graph_queries = True
        return graph.query(kind, graph.node_name(self.lower(call.args[0], env),
                                                 call.args[0].span))

    def function_argument(self, func: A.Name, named, env: Env, span) -> FunctionVal:
        """`function g(p = v)` as an argument (spec 12.4.2.1): the function `g` with the
        inputs named bound to their values; they must be inputs of `g`."""
        cref = A.ComponentRef(parts=tuple(A.RefPart(name=n, span=func.span)
                                          for n in func.parts),
                              is_global=func.is_global, span=func.span)
        target = lookup_function(cref, env)
        if isinstance(target, str):
            raise FlattenError("F409", f"the built-in '{target}' cannot be passed as a function "
                                       f"argument", span, hint="wrap it in a Modelica function")
        ref = resolve_type(target).base
        if ref.restriction not in (A.Restriction.FUNCTION, A.Restriction.OPERATOR_FUNCTION):
            raise FlattenError("F404", f"'{func}' is a {ref.restriction.value}, not a "
                                       f"function", span)
        ins, _ = function_signature(ref)
        names = [p.name for p in ins]
        bound = []
        for na in named:
            if na.name not in names:
                raise FlattenError("F404", f"'{ref.full_name}' has no input '{na.name}'",
                                   na.span, hint="its inputs are: " + ", ".join(names))
            bound.append((na.name, self.lower(na.value, env)))
        return FunctionVal(ref, tuple(bound))

    # ------------------------------------------------------------------ built-ins
    def _builtin(self, name: str, call: A.Call, env: Env) -> Value:
        b = BUILTINS[name]
        if call.iterators:
            return self._reduction(name, call, env)
        if name != "assert" and call.named:
            call = _positional(b, call)
        n = len(call.args)
        if n < b.min_args or (b.max_args is not None and n > b.max_args):
            raise FlattenError("F404", f"{name}() takes {b.arity_text()} argument(s), {n} given",
                               call.span)
        if b.kind is Kind.STATEMENT:
            raise FlattenError("F404", f"{name}(...) is an equation or statement, not an "
                                       f"expression", call.span)
        if not b.runs:
            raise FlattenError("F409", f"{name}() is outside the subset: pml cannot simulate it "
                                       f"yet (spec {b.spec})", call.span)
        if name == "getInstanceName":
            return F.Lit(_instance_name(env))
        if name == "smooth":
            order = self.lower(call.args[0], env)
            return array_map(lambda e: F.Call("smooth", (order, e)),
                             self.lower(call.args[1], env))
        args = [self.lower(a, env) for a in call.args]
        if b.kind is Kind.ARRAY:
            return self._array_builtin(name, args, call)
        if b.kind is Kind.CONVERSION:
            return _conversion(name, args)
        if b.elementwise and name in REDUCTIONS and len(args) == 1:
            return arrays.reduce(name, args[0], call.span)  # min(v), max(v)
        if name in _OF_A_VARIABLE:
            _check_variables(name, args[0], call)
        if b.elementwise:
            return array_map(lambda *xs: _fold_call(name, xs), *args)
        return F.Call(name, tuple(_as_arg(a) for a in args))

    def _int_arg(self, v: Value, call: A.Call, what: str) -> int:
        x = self.fold(v, call.span, what)
        if isinstance(x, bool) or not isinstance(x, int):
            raise FlattenError("F404", f"{what} must be an Integer, found {x!r}", call.span)
        return x

    def _array_builtin(self, name: str, args: list[Value], call: A.Call) -> Value:
        span = call.span
        match name:
            case "sum" | "product":
                return arrays.reduce(name, args[0], span)
            case "size":
                shape = shape_of(args[0])
                if len(args) == 1:
                    return ArrayVal((len(shape),), tuple(F.Lit(n) for n in shape))
                k = self._int_arg(args[1], call, "the dimension argument of size()")
                if not 1 <= k <= len(shape):
                    raise FlattenError("F404", f"size(a, {k}): a has {len(shape)} dimension(s)",
                                       span)
                return F.Lit(shape[k - 1])
            case "ndims":
                return F.Lit(len(shape_of(args[0])))
            case "fill":
                dims = [self._int_arg(a, call, "a size argument of fill()") for a in args[1:]]
                return arrays.fill(args[0], dims)
            case "zeros" | "ones":
                dims = [self._int_arg(a, call, f"a size argument of {name}()") for a in args]
                return arrays.fill(F.Lit(0 if name == "zeros" else 1), dims)
            case "identity":
                return arrays.identity(self._int_arg(args[0], call,
                                                     "the size argument of identity()"))
            case "linspace":
                n = self._int_arg(args[2], call, "the number of points of linspace()")
                return arrays.linspace(args[0], args[1], n, span)
            case "cat":
                k = self._int_arg(args[0], call, "the dimension argument of cat()")
                return arrays.cat(k, args[1:], span)
            case "array":
                return from_rows(args)
        return _array_function(name, args, span)

    def _reduction(self, name: str, call: A.Call, env: Env) -> Value:
        if name not in REDUCTIONS:
            raise FlattenError("F404", f"'{name}' cannot take an iterator ('for')", call.span)
        values = self.comprehension(call.args[0], call.iterators, env, call.span)
        return arrays.reduce(name, values, call.span)

    # ------------------------------------------------------------------ functions
    def match_arguments(self, params: list[ComponentElement], call: A.Call, env: Env,
                        what: str, bound=(), defaults: Mod = EMPTY) -> list[Value]:
        """Positional, then named, then default arguments (spec 12.4.1); `bound` are the
        (name, value) of the inputs a function argument binds (spec 12.4.2.1); a binding in
        `defaults` (the modification of a short function class) comes before the
        declaration's own default."""
        slots: list[Value | None] = [None] * len(params)
        names = [p.name for p in params]
        for n, v in bound:
            slots[names.index(n)] = v
        free = [i for i, x in enumerate(slots) if x is None]
        if len(call.args) > len(free):
            raise FlattenError("F404", f"{what} takes {len(free)} argument(s), "
                                       f"{len(call.args)} given", call.span)
        for i, a in zip(free, call.args):
            slots[i] = self.lower(a, env)
        for na in call.named:
            if na.name not in names:
                raise FlattenError("F404", f"{what} has no argument '{na.name}'", na.span,
                                   hint="its arguments are: " + ", ".join(names))
            k = names.index(na.name)
            if slots[k] is not None:
                raise FlattenError("F404", f"argument '{na.name}' of {what} is given twice",
                                   na.span)
            slots[k] = self.lower(na.value, env)
        # defaults may refer to earlier arguments: lower them with those bound
        for k, p in enumerate(params):
            if slots[k] is None:
                given = defaults.sub(p.name) if defaults.subs else None
                b = given.binding if given is not None and given.binding else p.mod.binding
                if b is None:
                    raise FlattenError("F404", f"{what}: no value for argument '{p.name}'",
                                       call.span)
                fenv = b.env
                for j, q in enumerate(params):
                    if slots[j] is not None:
                        fenv = fenv.with_iterator(q.name, slots[j])
                slots[k] = self.lower(b.expr, fenv)
        return slots  # type: ignore[return-value]

    def lower_outputs(self, call: A.Call, env: Env, n: int) -> list[Value]:
        """The first `n` outputs of a Modelica function call, `(a, b) = f(x)` (spec 8.3.1)."""
        target = lookup_function(call.func, env)
        rt = resolve_type(target) if not isinstance(target, str) else None
        if rt is None or rt.base.restriction not in (A.Restriction.FUNCTION,
                                                     A.Restriction.OPERATOR_FUNCTION):
            raise FlattenError("F404", f"'{call.func.dotted}' is not a Modelica function: the "
                                       f"right side of '(a, b) = ...' must call one", call.span)
        _, outs = function_signature(rt.base)
        if n > len(outs):
            raise FlattenError("F404", f"'{rt.base.full_name}' has {len(outs)} output(s), the "
                                       f"left side has {n} places", call.span)
        return self._function_call(rt.base, call, env, outputs=n)

    def _function_call(self, ref: ClassRef, call: A.Call, env: Env, outputs: int | None = None,
                       bound=(), defaults: Mod = EMPTY):
        """The value of the call (its first output), or with `outputs` a list of the first
        that many outputs; `bound` as for `match_arguments`; `defaults` are the input values
        a short function class gives (`function f = g(k = 2)`, the World's
        `gravityAcceleration`)."""
        ins, outs = function_signature(ref)
        if not outs:
            raise FlattenError("F404", f"the function '{ref.full_name}' has no output and "
                                       f"cannot be used in an expression", call.span)
        args = self.match_arguments(ins, call, env, f"'{ref.full_name}'", bound, defaults)
        if any(isinstance(a, FunctionVal) for a in args):
            return self._with_function_arguments(ref, ins, args, call, outputs)
        return self.apply_function(ref, args, env.scope, call.span, outputs)

    def apply_function(self, ref: ClassRef, args: list[Value], g: LookupScope, span,
                       outputs: int | None = None):
        """The call of the function `ref` with the values of all its inputs, in order
        (as `_function_call`; also used for the generated `equalityConstraint` calls of
        broken connections, spec 9.4.2)."""
        ins, _ = function_signature(ref)
        if outputs is None:
            mapped = self._vectorized(ref, ins, args, g, span)
            if mapped is not None:
                return mapped
        self.check_argument_shapes(ref, ins, args, span)
        flat_args = tuple(x for p, a in zip(ins, args)
                          for x in self._leaf_args(p, a, g, span))
        plain = not any(isinstance(a, (InstRef, RecordVal)) for a in args)
        if plain and all(_is_literal(a) for a in flat_args):
            result = self.ev.interpret(ref, list(args), span, outputs)
            if result is not None:
                return result
        try:
            sig: Signature = self.ev.specialize(ref, tuple(shape_of(a) for a in args))
        except FlattenError as e:
            if not plain or "is not known from the sizes" not in e.diagnostics[0].message:
                raise
            # an output's size depends on an input's value (spec 12.4.4): the arguments
            # must be known at translation (parameters become structural), the call is run
            return self._run_now(ref, ins, args, span, outputs, e)
        # the outputs in terms of their leaves; each leaf is one call (the back end runs
        # the body once per call site): an array element `y[2]` or a record field `h.L`
        where: dict[str, tuple[int, str]] = {}
        for k, p in enumerate(sig.outputs, 1):
            if p.dims:
                for i in index_tuples(p.dims):
                    where[N.element(p.name, i)] = (k, N.element("", i))
            else:
                where[p.name] = (k, "")
        values = [_map_leaves(v, lambda n: F.Call(sig.name, flat_args, *where[n]))
                  for v in sig.results[:1 if outputs is None else outputs]]
        return values[0] if outputs is None else values

    def _with_function_arguments(self, ref: ClassRef, ins, args: list[Value], call: A.Call,
                                 outputs: int | None):
        """A call with functions among its arguments (spec 12.4.2): run while flattening,
        on the arguments' values (parameters become structural); pml compiles no function
        that takes a function."""
        def known(v: Value, what: str) -> Value:
            if isinstance(v, FunctionVal):
                return FunctionVal(v.ref, tuple((n, known(x, f"the argument '{n}' of "
                                                             f"'{v.ref.full_name}'"))
                                               for n, x in v.bound))
            try:
                return from_python(self.fold(v, call.span, what))
            except InstantiationError as e:
                raise FlattenError(
                    "F409", f"'{ref.full_name}' takes a function argument, so pml runs it "
                            f"while translating, and {what} is not known then "
                            f"({e.diagnostics[0].message})", call.span,
                    hint="pass parameters or constants to a function that takes a "
                         "function") from None

        values = [known(a, f"the argument '{p.name}'") for p, a in zip(ins, args)]
        result = self.ev.interpret(ref, values, call.span, outputs)
        if result is None:
            raise FlattenError("F409", f"pml cannot run '{ref.full_name}', which takes a "
                                       f"function argument, while translating", call.span)
        return result

    def _run_now(self, ref: ClassRef, ins, args: list[Value], span,
                 outputs: int | None, why: FlattenError):
        """The value of a call whose output sizes depend on its inputs' values: run on the
        arguments' values (F409 `why`, said more fully, when they are not known)."""
        d = why.diagnostics[0]
        known = []
        for p, a in zip(ins, args):
            try:
                known.append(from_python(self.fold(a, span, f"the argument '{p.name}'")))
            except InstantiationError as e:
                raise FlattenError(
                    "F409", f"{d.message}: they depend on the value of the argument "
                            f"'{p.name}', which is not known at translation "
                            f"({e.diagnostics[0].message})", span,
                    hint="pass parameters or constants to a function whose output sizes "
                         "depend on its inputs' values",
                    notes=[Note("the size is declared here", d.span)]) from None
        result = self.ev.interpret(ref, known, span, outputs)
        if result is None:
            raise FlattenError("F409", f"{d.message}, and pml cannot run the function while "
                                       f"translating", span, hint=d.hint,
                               notes=[Note("the size is declared here", d.span)])
        return result

    def _vectorized(self, ref: ClassRef, ins, args: list[Value], g: LookupScope, span):
        """A function of scalar inputs called with arrays for some of them is applied
        element by element (spec 12.4.6), or None where it is not such a call."""
        if not any(isinstance(a, ArrayVal) for a in args):
            return None
        shape = None
        for el, a in zip(ins, args):
            if not isinstance(a, ArrayVal) or self.declared_sizes(el, el.env) != () \
                    or record_type(el) is not None:
                continue
            if shape is not None and a.shape != shape:
                raise FlattenError("F401", f"the arguments of the vectorized call of "
                                           f"'{ref.full_name}' have different sizes", span)
            shape = a.shape
        if shape is None:
            return None
        mapped = [i for i, (el, a) in enumerate(zip(ins, args)) if isinstance(a, ArrayVal)
                  and a.shape == shape and self.declared_sizes(el, el.env) == ()]
        items = []
        for k in range(len(index_tuples(shape))):
            items.append(self.apply_function(
                ref, [a.items[k] if i in mapped else a for i, a in enumerate(args)], g, span))
        return ArrayVal(shape, tuple(items))

    def _leaf_args(self, param: ComponentElement, value: Value, g: LookupScope,
                   span) -> list[F.Expr]:
        """The flat arguments for one input: a scalar or array as itself, a record as the
        values of its fields, in the order of the input's record type."""
        rec = record_type(param)
        if rec is None:
            if isinstance(value, (InstRef, RecordVal)):
                raise FlattenError("F404", f"the argument '{param.name}' must be a number or "
                                           f"an array, not a record", span)
            return [_as_arg(value)]
        if isinstance(value, ArrayVal) and value.items and all(
                isinstance(x, (InstRef, RecordVal)) for x in value.items):
            raise FlattenError("F409", f"the argument '{param.name}' is an array of records; "
                                       f"arrays of records as function arguments are outside "
                                       f"the subset", span, hint="pass the records one by one")
        if not isinstance(value, (InstRef, RecordVal)):
            raise FlattenError("F404", f"the argument '{param.name}' must be a record of type "
                                       f"'{rec.full_name}'", span)
        out: list[F.Expr] = []
        for f in record_fields(rec, g):
            out.extend(self._leaf_args(f, self._record_field(value, f.name, rec, span), g, span))
        return out

    def _record_field(self, value: Value, name: str, rec: ClassRef, span) -> Value:
        if isinstance(value, RecordVal):
            for n, v in value.fields:
                if n == name:
                    return v
        else:
            comp = value.instance.component(name) if value.instance.element(name) else None
            if comp is not None and comp.enabled:
                return self.leaves_of(comp, span)
        raise FlattenError("F404", f"the record passed has no field '{name}' of "
                                   f"'{rec.full_name}'", span)

    def _record_constructor(self, ref: ClassRef, call: A.Call, env: Env) -> RecordVal:
        inst = env.scope.package_instance(ref)
        fields = [el for el in inst.component_elements() if not el.protected
                  and el.clause.type_prefix.variability is not A.Variability.CONSTANT]
        values = self.match_arguments(fields, call, env,
                                      f"the record constructor '{ref.full_name}'")
        return RecordVal(ref.full_name, tuple((f.name, v) for f, v in zip(fields, values)))

    # ------------------------------------------------------------------ sizes
    def declared_sizes(self, el: ComponentElement, env: Env, *, strict: bool = False,
                       local_names: frozenset[str] = frozenset()) -> tuple[int | None, ...]:
        """The declared sizes of a function variable (None for ':' or a size that cannot be
        evaluated here, such as one given by an input's value: a size that reads one of
        the function's `local_names` is not a model variable of that name); `strict`: an
        error in the size expression itself (an unknown name, say) is reported, not taken
        as unknown."""
        out: list[int | None] = []
        own = [(s, with_locals(el.env, env)) for s in (*el.clause.type_subscripts,
                                                       *el.decl.subscripts)]
        for s, senv in [*own, *_type_dims(el)]:
            if isinstance(s, A.Colon):
                out.append(None)
                continue
            try:
                v = self.lower(s, senv)
                if local_names and not isinstance(v, ArrayVal) and \
                        F.variable_names(v) & local_names:
                    out.append(None)
                    continue
                n = self.fold(v, s.span, f"the size of '{el.name}'")
                if isinstance(n, bool) or not isinstance(n, int) or n < 0:
                    raise FlattenError("F404", f"the size of '{el.name}' must be a non-negative "
                                               f"Integer, found {n!r}", s.span)
                out.append(n)
            except FlattenError:
                if strict:
                    raise
                out.append(None)
            except Exception:  # noqa: BLE001 - known only from the arguments
                out.append(None)
        return tuple(out)

    def check_argument_shapes(self, ref: ClassRef, ins, args, span) -> None:
        """Each argument has as many dimensions as its input, of the declared sizes."""
        env = _scope_of(ref).package_instance(ref).env
        for el, a in zip(ins, args):
            want = self.declared_sizes(el, env)
            got = shape_of(a)
            if len(want) != len(got) or any(w is not None and w != n for w, n in zip(want, got)):
                raise FlattenError("F401", f"the argument '{el.name}' of '{ref.full_name}' has "
                                           f"{_sizes_text(got)}, the function takes "
                                           f"{_sizes_text(want)}", span)


# ---------------------------------------------------------------------------------------
# Helpers


# operators whose argument must be a variable (spec 3.7.4, 3.7.5: pre, edge and change
# name a variable's value before an event; der of an expression is outside the subset)
_OF_A_VARIABLE = frozenset({"der", "pre", "edge", "change"})


def _type_dims(el: ComponentElement) -> list:
    """The array dimensions a function variable's type brings (`type Orientation =
    Real[3, 3]`), with the scope each is evaluated in; after the declaration's own."""
    if not el.clause.type_name.parts or el.clause.type_name.parts[0] in _PREDEFINED:
        return []
    try:
        rt = resolve_type(lookup_class(el.clause.type_name, el.env))
    except PmlError:  # an unknown type is reported where the variable is declared
        return []
    return list(rt.dims)


_PREDEFINED = frozenset({"Real", "Integer", "Boolean", "String"})


def _graph_query(call: A.Call, env: Env) -> str | None:
    """The graph query a call is (spec 9.4.1; `rooted` alone is the deprecated form, unless
    the name is declared), or `cardinality` (spec 3.7.4.3, answered with the connects),
    or None."""
    name = call.func.dotted
    if name in graph.QUERIES and (name != graph.CARDINALITY or lookup_first(name, env) is None):
        return name
    if name == "rooted" and lookup_first("rooted", env) is None:
        return graph.ROOTED
    return None


def _check_variables(name: str, v: Value, call: A.Call) -> None:
    items = v.items if isinstance(v, ArrayVal) else (v,)
    for x in items:
        if isinstance(x, F.Var) and x.name != "time":
            continue
        if name == "der":
            raise FlattenError("F409", "der() of an expression is outside the subset", call.span,
                               hint="introduce a variable for the expression (Real y = ...;) "
                                    "and write der(y)")
        raise FlattenError("F404", f"the argument of {name}() must be a variable (spec 3.7.5)",
                           call.span, hint=f"{name}() names the value of a variable before an "
                                           f"event; give the expression a variable")


def _positional(b, call: A.Call) -> A.Call:
    """`call` of the built-in `b` with its named arguments put in their places
    (`homotopy(actual = a, simplified = s)`), or F404 if `b` takes none of these names."""
    if not b.params:
        raise FlattenError("F404", f"{b.name}() takes no named arguments", call.named[0].span)
    slots: list = list(call.args) + [None] * (len(b.params) - len(call.args))
    for na in call.named:
        if na.name not in b.params:
            raise FlattenError("F404", f"{b.name}() has no argument '{na.name}'", na.span,
                               hint="its arguments are: " + ", ".join(b.params))
        k = b.params.index(na.name)
        if k >= len(slots) or slots[k] is not None:
            raise FlattenError("F404", f"argument '{na.name}' of {b.name}() is given twice",
                               na.span)
        slots[k] = na.value
    while slots and slots[-1] is None and b.defaults[len(slots) - 1] is not None:
        slots.pop()  # trailing arguments left to their defaults
    for k, s in enumerate(slots):
        if s is None and b.defaults[k] is not None:
            slots[k] = _literal_syntax(b.defaults[k], call.span)
    missing = [p for p, s in zip(b.params, slots) if s is None]
    if missing:
        raise FlattenError("F404", f"{b.name}(): no value for {', '.join(missing)}", call.span)
    return replace(call, args=tuple(slots), named=())


def _literal_syntax(value, span) -> A.Expr:
    """A default argument value as a syntax literal."""
    if isinstance(value, bool):
        return A.BoolLit(value=value, span=span)
    if isinstance(value, int):
        return A.IntegerLit(value=value, span=span)
    return A.RealLit(text=repr(float(value)), span=span)


def _instance_name(env: Env) -> str:
    """getInstanceName() where `env`'s code is (spec 3.7.4): the name of the model being
    translated, then the path of the instance the call is written in ("Model.a.b"); in a
    function, the function's name."""
    inst = env.instance
    if inst.path is None:
        return inst.full_name
    root = inst
    while root.owner is not None:
        root = root.owner.owner
    return f"{root.full_name}.{inst.path}" if inst.path else root.full_name


def _conversion(name: str, args: list[Value]) -> Value:
    v = args[0]
    if name == "Integer":
        if isinstance(v, F.EnumLit):
            return F.Lit(v.index)
        return F.Call("integer", (v,))
    return F.Call(name, tuple(_as_arg(a) for a in args))


def _array_function(name: str, args: list[Value], span) -> Value:
    """The array functions of one or two array arguments that need no Integer argument."""
    match name:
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
            if len(shape_of(v)) <= 2:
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
                            tuple(binary("*", x, y) for x in a.items for y in b.items))
        case "symmetric":
            v = args[0]
            n = v.shape[0]
            return ArrayVal((n, n), tuple(v.at((i, j)) if i <= j else v.at((j, i))
                                          for i in range(1, n + 1) for j in range(1, n + 1)))
    raise FlattenError("F409", f"the built-in '{name}' is outside the subset", span)


def _fold_call(name: str, args: tuple[F.Expr, ...]) -> F.Expr:
    if all(isinstance(a, F.Lit) for a in args):
        value = fold_builtin(name, [a.value for a in args])
        if value is not None:
            return F.Lit(value)
    return F.Call(name, args)


def _as_arg(v: Value) -> F.Expr:
    if isinstance(v, ArrayVal):
        return F.ArrayLit(tuple(_as_arg(x) for x in v.items))
    return v


def _map_leaves(v: Value, fn) -> Value:
    if isinstance(v, ArrayVal):
        return ArrayVal(v.shape, tuple(_map_leaves(x, fn) for x in v.items))
    if isinstance(v, RecordVal):
        return RecordVal(v.type_name, tuple((n, _map_leaves(x, fn)) for n, x in v.fields))
    return fn(v.name) if isinstance(v, F.Var) else v  # a record constant keeps its value


def _is_literal(e: F.Expr) -> bool:
    if isinstance(e, F.ArrayLit):
        return all(_is_literal(x) for x in e.elements)
    return isinstance(e, (F.Lit, F.EnumLit))


def _sizes_text(dims) -> str:
    return "a scalar" if not dims else "size [" + ", ".join(
        ":" if d is None else str(d) for d in dims) + "]"


def _scope_of(ref: ClassRef) -> LookupScope:
    return ref.env.scope if isinstance(ref.env, Env) else ref.env


def with_locals(env: Env, local_env: Env) -> Env:
    """`env` with the iterators of `local_env` bound (a function's local names shadow
    everything else in its body)."""
    e = env
    for k, v in local_env.iterators.items():
        e = e.with_iterator(k, v)
    return e


def function_signature(ref: ClassRef) -> tuple[list[ComponentElement], list[ComponentElement]]:
    """(inputs, outputs) of a function class, in declaration order."""
    inst = _scope_of(ref).package_instance(ref)
    ins, outs = [], []
    for el in inst.component_elements():
        c = el.clause.type_prefix.causality
        if c is A.Causality.INPUT and not el.protected:
            ins.append(el)
        elif c is A.Causality.OUTPUT and not el.protected:
            outs.append(el)
    return ins, outs


def record_type(el: ComponentElement) -> ClassRef | None:
    """The record class of a function variable or record field, or None."""
    rt = resolve_type(lookup_class(el.clause.type_name, el.env))
    if rt.base.restriction in (A.Restriction.RECORD, A.Restriction.OPERATOR_RECORD):
        return rt.base
    return None


def record_fields(ref: ClassRef, g: LookupScope) -> list[ComponentElement]:
    """The public fields of a record class that travel with a record into and out of a
    function, in declaration order: parameters too, not constants (a constant has its
    value everywhere, and a record constructor leaves it out, spec 12.6)."""
    return [el for el in g.package_instance(ref).component_elements() if not el.protected
            and el.clause.type_prefix.variability is not A.Variability.CONSTANT]
