"""Flat definitions of the Modelica functions a model calls (spec 12).

Consumes the function classes called. While calls are lowered, `FunctionBuilder.signature`
specializes a function to the sizes of its array arguments (`P.f<u[3]>`): then every array
in its body has a known size, is split into scalars (`u[1]`, `u[2]`, ...) and every loop
over one is unrolled; the signature (its flat outputs and what each declared output is in
terms of them) is all that lowering a call needs. After flattening, `collect_functions`
builds the bodies of the functions the flat model calls, and of the functions those call
(a pass over the flat model, as OpenModelica's front end collects functions), producing
`FlatFunction`s. Inputs, outputs and protected variables are plain local names
(`Var("y")`).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import FlattenError
from ..flat import ir as F
from ..flat import names as N
from ..flat.builtins import BuiltinType, EnumerationType
from ..syntax import ast as A
from .calls import Signature, function_signature, record_fields, record_type, with_locals
from .scope import ClassRef, ComponentElement, Env, LookupScope, lookup_class, resolve_type
from .statements import Lowering, assignments
from .values import ArrayVal, RecordVal, Value


def specialized_name(full_name: str, input_names: list[str],
                     shapes: tuple[tuple[int, ...], ...]) -> str:
    """The name of a function specialized to the sizes of its array arguments, e.g.
    `P.poly<c[3]>`; a function without array arguments keeps its name."""
    sized = [f"{n}[{','.join(map(str, sh))}]" for n, sh in zip(input_names, shapes) if sh]
    return f"{full_name}<{','.join(sized)}>" if sized else full_name


@dataclass(frozen=True, slots=True)
class _Specialization:
    """A function specialized to its argument sizes: its signature, the parameters of its
    flat definition, and the environment of its body (every local name bound)."""

    ref: ClassRef
    signature: Signature
    inputs: tuple[F.FunctionParam, ...]
    protected: tuple[F.FunctionParam, ...]
    local_env: Env
    scalar_inputs: frozenset[str]  # inputs passed as one scalar (they may have defaults)


class FunctionBuilder:
    """The functions of one flattening: signatures while lowering, bodies afterwards."""

    def __init__(self, lw: Lowering) -> None:
        self.lw = lw
        self._specs: dict[str, _Specialization] = {}

    def signature(self, ref: ClassRef, shapes: tuple[tuple[int, ...], ...]) -> Signature:
        """The signature of `ref` for array arguments of `shapes` (built once)."""
        ins, _ = function_signature(ref)
        name = specialized_name(ref.full_name, [p.name for p in ins], shapes)
        spec = self._specs.get(name)
        if spec is None:
            spec = self._specs[name] = self._specialize(name, ref, shapes)
        return spec.signature

    def _specialize(self, name: str, ref: ClassRef, shapes) -> _Specialization:
        g = _scope_of(ref)
        inst = g.package_instance(ref)
        public_ins, _ = function_signature(ref)
        shape_of_input = {el.name: sh for el, sh in zip(public_ins, shapes)}
        local_env = inst.env
        leaves_of: dict[str, list] = {}
        names = frozenset(el.name for el in inst.component_elements())
        for el in inst.component_elements():
            c = el.clause.type_prefix.causality
            if c is A.Causality.INPUT and el.name in shape_of_input:
                dims = shape_of_input[el.name]
            elif c is A.Causality.INPUT:
                dims = tuple(d or 0 for d in self.lw.declared_sizes(el, local_env,
                                                                    local_names=names))
            else:
                dims = self._dims(el, local_env, ref.full_name, local_names=names)
            value, leaves_of[el.name] = self._local(el.name, el, dims, g, ref.full_name)
            local_env = local_env.with_iterator(el.name, value)
        groups: dict[A.Causality, list[F.FunctionParam]] = {c: [] for c in A.Causality}
        for el in inst.component_elements():
            c = el.clause.type_prefix.causality
            for leaf_name, leaf_el, dims in leaves_of[el.name]:
                groups[c].append(F.FunctionParam(leaf_name, _param_type(leaf_el), dims))
        results = tuple(local_env.iterators[el.name] for el in inst.component_elements()
                        if el.clause.type_prefix.causality is A.Causality.OUTPUT
                        and not el.protected)
        scalar_inputs = frozenset(el.name for el in inst.component_elements()
                                  if leaves_of[el.name] == [(el.name, el, ())])
        return _Specialization(
            ref, Signature(name, tuple(groups[A.Causality.OUTPUT]), results),
            tuple(groups[A.Causality.INPUT]), tuple(groups[A.Causality.NONE]), local_env,
            scalar_inputs)

    def _dims(self, el, env, fname: str, what: str | None = None, *,
              local_names: frozenset[str] = frozenset()) -> tuple[int, ...]:
        """The sizes of a function's output or protected variable (or of the field `what`
        of a record variable), in `env` (the inputs bound, so that `size(u, 1)` is known;
        a size that reads a scalar input's value is not known)."""
        out = self.lw.declared_sizes(el, env, strict=True, local_names=local_names)
        if None in out:
            raise FlattenError("F409", f"the size of '{what or el.name}' in the function "
                                       f"'{fname}' is not known from the sizes of the "
                                       f"arguments", el.decl.span,
                               hint="sizes may depend on the sizes of array inputs "
                                    "(size(u, 1)), not on input values")
        return out  # type: ignore[return-value]

    def _local(self, name: str, el, dims: tuple[int, ...], g: LookupScope, fname: str):
        """The value a function variable has in the body (scalars `Var("y")`, arrays split
        into `Var("y[2]")`, records into their fields `Var("h.L")`), and its flat
        parameters (one per scalar, array or record leaf) as (name, element, dims)."""
        rec = record_type(el)
        if rec is None:
            if dims:
                value = ArrayVal(dims, tuple(F.Var(n) for n in N.elements(name, dims)))
            else:
                value = F.Var(name)
            return value, [(name, el, dims)]
        if dims:
            raise FlattenError("F409", f"'{el.name}' of the function '{fname}' is an array of "
                                       f"records; arrays of records in functions are outside "
                                       f"the subset", el.decl.span)
        rec_env = g.package_instance(rec).env
        fields, leaves = [], []
        for f in record_fields(rec, g):
            v, ls = self._local(f"{name}.{f.name}", f,
                                self._dims(f, rec_env, fname, f"{name}.{f.name}"), g, fname)
            fields.append((f.name, v))
            leaves.extend(ls)
        # constants are read (h.rho) but neither passed nor assigned: their values
        return RecordVal(rec.full_name, (*fields, *self._record_constants(rec, g))), leaves

    def _record_constants(self, ref: ClassRef, g: LookupScope) -> list[tuple[str, Value]]:
        """(name, value) of the public constants of a record class."""
        return [(el.name, self.lw.lower(el.mod.binding.expr, el.mod.binding.env))
                for el in g.package_instance(ref).component_elements()
                if not el.protected and el.clause.type_prefix.variability
                is A.Variability.CONSTANT and el.mod.binding is not None]

    def function_of(self, name: str) -> ClassRef | None:
        """The function class of the specialization `name` (None if it is none)."""
        spec = self._specs.get(name)
        return spec.ref if spec is not None else None

    # ------------------------------------------------------------------ bodies
    def body(self, name: str) -> F.FlatFunction:
        """The flat definition of the specialization `name` (its signature was built)."""
        spec = self._specs[name]
        inst = _scope_of(spec.ref).package_instance(spec.ref)
        lw, local_env = self.lw, spec.local_env
        statements: list[F.Statement] = []
        defaults: dict[str, Value] = {}
        for el in inst.component_elements():
            b = el.mod.binding
            if b is None:
                continue
            value = lw.lower(b.expr, with_locals(b.env, local_env))
            if el.clause.type_prefix.causality is not A.Causality.INPUT:
                statements.extend(assignments(local_env.iterators[el.name], value,
                                              el.decl.span))
            elif el.name in spec.scalar_inputs:
                defaults[el.name] = value
        has_algorithm = False
        for section in inst.sections:
            if isinstance(section.node, A.AlgorithmSection):
                has_algorithm = True
                statements.extend(lw.lower_statements(section.node.statements,
                                                      with_locals(section.env, local_env)))
        external = _external_clause(spec.ref)
        if external is not None and not has_algorithm:
            statements.extend(self._external_body(spec, external, inst))
        _check_no_input_assigned(statements, spec)
        ins = tuple(F.FunctionParam(p.name, p.type, p.dims, defaults.get(p.name))
                    for p in spec.inputs)
        ref = spec.ref
        return F.FlatFunction(name, ins, spec.signature.outputs, spec.protected,
                              tuple(statements),
                              ref.definition.span if isinstance(ref.definition, A.ClassDef)
                              else None)

    def _external_body(self, spec: _Specialization, x: A.ExternalClause, inst):
        """The body of a function defined by its `external` clause (spec 12.9). Language
        "builtin" (spec 12.9.1.1) names a built-in function of the same name, or of the
        name the clause calls: the body is that call. Any other external function is
        refused when called (F409), naming it; loading a library that declares one is fine."""
        ref = spec.ref
        name = x.function or ref.full_name.rsplit(".", 1)[-1]
        if x.language != "builtin":
            raise FlattenError(
                "F409", f"the function '{ref.full_name}' is the external {x.language or 'C'} "
                        f"function '{name}', which pml cannot call", x.span,
                hint="pml calls external functions of language \"builtin\" only; write the "
                     "function's body as an algorithm section")
        ins, outs = function_signature(ref)
        args = x.args if x.args is not None else tuple(
            A.ComponentRef(parts=(A.RefPart(name=p.name, span=x.span),), span=x.span)
            for p in ins)
        if x.output is not None:
            target = x.output
        elif len(outs) == 1:
            target = A.ComponentRef(parts=(A.RefPart(name=outs[0].name, span=x.span),),
                                    span=x.span)
        else:
            raise FlattenError("F409", f"the external function '{ref.full_name}' has "
                                       f"{len(outs)} outputs and its clause names none",
                               x.span, hint="write 'external \"builtin\" y = f(u);'")
        call = A.Call(func=A.ComponentRef(parts=(A.RefPart(name=name, span=x.span),),
                                          is_global=True, span=x.span),
                      args=tuple(args), span=x.span)
        statement = A.Assignment(target=target, value=call, span=x.span)
        return self.lw.lower_statements((statement,), with_locals(inst.env, spec.local_env))

    def collect(self, roots) -> tuple[F.FlatFunction, ...]:
        """The flat definitions of the functions called in `roots` (flat equations,
        statements and variables) and of those they call, sorted by name."""
        if not self._specs:
            return ()  # no call of a Modelica function was lowered: nothing to look for
        built: dict[str, F.FlatFunction] = {}
        callees: dict[str, set[str]] = {}
        pending = sorted(self._called(roots))
        while pending:
            name = pending.pop()
            if name in built:
                continue
            fn = built[name] = self.body(name)
            callees[name] = self._called([fn])
            pending.extend(sorted(callees[name] - set(built)))
        self._check_recursion(callees, built)
        return tuple(built[n] for n in sorted(built))

    def _called(self, roots) -> set[str]:
        return {n for n in _called_names(roots) if n in self._specs}

    def _check_recursion(self, callees: dict[str, set[str]], built) -> None:
        """Recursive functions are outside the subset (their bodies are inlined)."""
        state: dict[str, int] = {}

        def visit(n: str) -> None:
            state[n] = 1
            for m in sorted(callees.get(n, ())):
                if state.get(m) == 1:
                    ref = self._specs[m].ref
                    raise FlattenError("F409", f"the function '{ref.full_name}' calls itself; "
                                               f"recursive functions are outside the subset",
                                       built[m].span)
                if m not in state:
                    visit(m)
            state[n] = 2

        for n in sorted(callees):
            if n not in state:
                visit(n)


def _external_clause(ref: ClassRef) -> A.ExternalClause | None:
    d = ref.definition
    if isinstance(d, A.ClassDef) and isinstance(d.specifier, A.LongClassSpecifier):
        return d.specifier.external
    return None


def _check_no_input_assigned(statements, spec: _Specialization) -> None:
    """An input of a function cannot be assigned in its body (spec 12.2)."""
    inputs = {n for p in spec.inputs for n in (N.elements(p.name, p.dims) if p.dims
                                                 else [p.name])}
    stack = list(statements)
    while stack:
        st = stack.pop()
        match st:
            case F.FlatAssign(target=F.Var(name=n)) if n in inputs:
                raise FlattenError("F412", f"'{n}' is an input of the function "
                                           f"'{spec.ref.full_name}' and cannot be assigned "
                                           f"(spec 12.2)", st.span,
                                   hint="assign a protected variable initialized from it")
            case F.FlatIfStatement(branches=bs, else_body=eb):
                stack.extend(x for _, body in bs for x in body)
                stack.extend(eb)
            case F.FlatForStatement(body=body) | F.FlatWhileStatement(body=body):
                stack.extend(body)
            case F.FlatWhenStatement(branches=bs):
                stack.extend(x for _, body in bs for x in body)


def _scope_of(ref: ClassRef) -> LookupScope:
    return ref.env.scope if isinstance(ref.env, Env) else ref.env


def _param_type(el: ComponentElement) -> F.BaseType:
    rt = resolve_type(lookup_class(el.clause.type_name, el.env))
    base = rt.base.definition
    if isinstance(base, BuiltinType):
        return base.base
    if isinstance(base, EnumerationType):
        return F.BaseType.ENUMERATION
    raise FlattenError("F409", f"the function variable '{el.name}' has the class type "
                               f"'{rt.base.full_name}'; only records (and predefined types) "
                               f"can be passed to functions", el.decl.span)


def _called_names(roots) -> set[str]:
    """The names of the functions called anywhere in `roots` (flat IR nodes)."""
    out: set[str] = set()
    stack = list(roots)
    while stack:
        x = stack.pop()
        match x:
            case F.Call(func=f, args=args):
                out.add(f)
                stack.extend(args)
            case F.Unary() | F.Binary() | F.IfExp() | F.ArrayLit():
                stack.extend(F.subexpressions(x))
            case F.FlatVar(binding=b, attributes=attrs):
                stack.extend(v for _, v in attrs)
                if b is not None:
                    stack.append(b)
            case F.FlatEquation(lhs=a, rhs=b) | F.FlatAssign(target=a, value=b):
                stack.extend((a, b))
            case F.FlatCallEquation(call=c) | F.FlatCallStatement(call=c):
                stack.append(c)
            case F.FlatIfEquation(branches=bs, else_body=eb) | \
                    F.FlatIfStatement(branches=bs, else_body=eb):
                for c, body in bs:
                    stack.append(c)
                    stack.extend(body)
                stack.extend(eb)
            case F.FlatWhenEquation(branches=bs) | F.FlatWhenStatement(branches=bs):
                for c, body in bs:
                    stack.append(c)
                    stack.extend(body)
            case F.FlatForStatement(range=r, body=body):
                stack.append(r)
                stack.extend(body)
            case F.FlatWhileStatement(condition=c, body=body):
                stack.append(c)
                stack.extend(body)
            case F.FlatAlgorithm(statements=sts):
                stack.extend(sts)
            case F.FlatFunction(inputs=ins, algorithm=sts):
                stack.extend(p.default for p in ins if p.default is not None)
                stack.extend(sts)
    return out
