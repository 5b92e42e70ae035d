"""Flattening: an instantiated model -> `FlatModel` (variables, equations, algorithms,
functions). F4xx/I3xx diagnostics.

Consumes the top `ClassInstance` (built on demand through `frontend.instance`); produces
the frozen `flat.ir.FlatModel`. Walks the instance graph depth first in declaration
order (inherited elements first): every component of a predefined type becomes scalar
variables, bindings of non-parameters become equations, equation sections are lowered
(for-equations unrolled, if-equations on parameters resolved, array and record equations
split elementwise), connect-equations are handed to `frontend.connections`.
Over 600 lines: the walk and the helpers it alone uses (record equations, the type check
of equations, connector counts) stay together.
"""

from __future__ import annotations

import dataclasses

from collections.abc import Mapping
from dataclasses import dataclass

from ..diagnostics import Diagnostic, Note, Span, register_source
from ..errors import FlattenError, InstantiationError
from ..flat import ir as F
from ..flat import names as N
from ..flat.balance import assigned_names, equation_variables
from ..flat.builtins import ENUM_ATTRS, BuiltinType, EnumerationType, is_dynamic
from ..syntax import ast as A
from .drawing import DrawingCollector
from .connection_graph import (
    GraphStatement,
    SpanningForest,
    answer_elsewhere,
    has_query,
    node_name,
    resolve_queries,
)
from .calls import function_signature
from .connections import ConnectStatement, connection_equations, equality_constraint
from .externals import is_external_object, object_of
from .instance import ClassInstance, InstanceContext, InstComponent
from .library import Library
from .modifiers import EMPTY, Binding, Mod, Redeclaration, merge
from .printer_util import show_ast
from .scope import ClassRef, Env, LookupScope, resolve_global, resolve_type
from .statements import Lowering
from .structural import StructuralEvaluator, element_of
from .values import ArrayVal, InstRef, RecordVal, Value, index_tuples, shape_of

_VARIABILITY = {
    A.Variability.CONSTANT: F.Variability.CONSTANT,
    A.Variability.PARAMETER: F.Variability.PARAMETER,
    A.Variability.DISCRETE: F.Variability.DISCRETE,
    A.Variability.CONTINUOUS: F.Variability.CONTINUOUS,
}
_RANK = {v: k for k, v in enumerate((F.Variability.CONSTANT, F.Variability.PARAMETER,
                                      F.Variability.DISCRETE, F.Variability.CONTINUOUS))}
_MODEL_KINDS = {A.Restriction.MODEL, A.Restriction.BLOCK, A.Restriction.CLASS}


@dataclass(frozen=True, slots=True)
class _Prefix:
    """Prefixes that an enclosing structured component passes down to its elements."""

    variability: F.Variability = F.Variability.CONTINUOUS
    top_level: bool = True  # inputs/outputs keep their causality only at the top
    protected: bool = False
    flow: bool = False
    stream: bool = False


_PREFIXES: dict[tuple, _Prefix] = {}


@dataclass(frozen=True, slots=True)
class FlattenResult:
    """What flattening produces: the flat model (with the functions it calls) and the
    warnings found on the way."""

    model: F.FlatModel
    warnings: tuple[Diagnostic, ...] = ()


def flatten(library: Library, class_name: str,
            modifiers: dict[str, float | int | bool] | None = None, *,
            redeclare: Mapping[str, str] | None = None,
            auto_inner: bool = False) -> FlattenResult:
    """Instantiate and flatten the class `class_name` (a full name) of `library`;
    `modifiers` give new values to parameters (`{"n": 3, "mass.m": 2.0}`), as a modifier
    of the top class would. `redeclare` maps component paths to class names
    (`{"boat.propulsion": "Pkg.Jet"}`): exactly as if the model were extended with
    `redeclare Pkg.Jet propulsion` in the modification of `boat` (the class name is
    looked up from there: the model's elements, then its enclosing packages). With
    `auto_inner` (checking a component model on its own), an outer without an inner
    serves as its own inner, with a warning."""
    scope = LookupScope(library)
    ev = StructuralEvaluator(scope)
    ctx = InstanceContext(scope, ev, auto_inner=auto_inner)
    ref = resolve_global(tuple(class_name.split(".")), scope, None)
    model = _Flattener(ev, ctx).model(ref, modifiers or {}, redeclare or {})
    return FlattenResult(model, tuple(ctx.warnings))


_REDECLARE_FILE = "<redeclare>"


def _top_modification(values: Mapping[str, float | int | bool],
                      redeclarations: Mapping[str, str] = {},  # noqa: B006 - never mutated
                      env: Env | None = None) -> Mod:
    """The Mod of `Model(a.b = value, ..., a(redeclare C b), ...)` for values and
    redeclarations given outside any source file. A redeclaration's text
    (`path=Class`, one line each) is registered as the file `<redeclare>`, so that its
    errors show it with carets."""
    leaves: list[tuple[str, Mod]] = []
    lines = [f"{path}={cls}" for path, cls in redeclarations.items()]
    if lines:
        register_source(_REDECLARE_FILE, "\n".join(lines) + "\n")
    for row, (path, cls) in enumerate(redeclarations.items(), 1):
        leaves.append((path, _redeclaration(path, cls, row, env)))
    for name, value in sorted(values.items()):
        text = repr(value)
        span = Span("<parameters>", 1, 1, 1, len(name) + len(text) + 2)
        if isinstance(value, bool):
            lit = A.BoolLit(value=value, span=span)
        elif isinstance(value, int):
            lit = A.IntegerLit(value=value, span=span)
        else:
            lit = A.RealLit(text=repr(float(value)), span=span)
        leaves.append((name, Mod(binding=Binding(lit, None, span), span=span)))
    mod = EMPTY
    for name, leaf in leaves:
        span = leaf.span
        for part in reversed(name.split(".")[1:]):
            leaf = Mod(subs=((part, leaf),), span=span)
        first = name.split(".")[0]
        subs = dict(mod.subs)
        subs[first] = merge(leaf, subs.get(first), first) if first in subs else leaf
        mod = Mod(subs=tuple(subs.items()), span=span)
    return mod


def _redeclaration(path: str, cls: str, row: int, env: Env | None) -> Mod:
    """`redeclare cls <last part of path>` as the Mod that element receives; the spans
    point into the registered `<redeclare>` text (the element at the path, the class
    after the '=')."""
    whole = Span(_REDECLARE_FILE, row, 1, row, len(path) + len(cls) + 2)
    at = len(path) + 2
    cls_span = Span(_REDECLARE_FILE, row, at, row, at + len(cls))
    name = path.rsplit(".", 1)[-1]
    clause = A.ComponentClause(
        type_name=A.Name(parts=tuple(cls.split(".")), span=cls_span),
        components=(A.ComponentDecl(name=name, span=whole),), span=whole)
    return Mod(redeclare=Redeclaration(element=clause, env=env, span=whole), span=whole)


class _Flattener:
    def __init__(self, ev: StructuralEvaluator, ctx: InstanceContext) -> None:
        self.ev = ev
        self.ctx = ctx
        self.lw: Lowering = ev.lw
        self.variables: list[F.FlatVar] = []
        self.equations: list[F.AnyEquation] = []
        self.initial_equations: list[F.AnyEquation] = []
        self.algorithms: list[F.FlatAlgorithm] = []
        self.initial_algorithms: list[F.FlatAlgorithm] = []
        self.connects: list[ConnectStatement] = []
        self.graph_statements: list[GraphStatement] = []
        # flow variable -> (flat name, span) of its connector
        self.flow_vars: dict[str, tuple[str, Span]] = {}
        self.checked_connectors: set[str] = set()
        self.unbound_inputs: list[InstComponent] = []
        self.drawing = DrawingCollector(self.lw, ctx.warnings)

    # ------------------------------------------------------------------ model
    def model(self, ref: ClassRef, values: Mapping[str, float | int | bool],
              redeclarations: Mapping[str, str]) -> F.FlatModel:
        rt = resolve_type(ref)
        cd = rt.base.definition
        if not isinstance(cd, A.ClassDef):
            raise InstantiationError("I305", f"'{ref.full_name}' is a predefined type, not a "
                                             f"model", None)
        if cd.restriction not in _MODEL_KINDS:
            raise InstantiationError(
                "I305", f"'{ref.full_name}' is a {cd.restriction.value}; only a model, block "
                        f"or class can be simulated", cd.name_span)
        if cd.partial:
            raise InstantiationError(
                "I309", f"'{ref.full_name}' is partial and cannot be instantiated", cd.name_span,
                hint="partial classes are meant to be extended; instantiate a class that "
                     "extends it")
        # names in a redeclaration resolve as in a class that extends the model, beside
        # it: the model's elements, then its enclosing scopes (the instance is filled in
        # once it exists, before its elements are expanded)
        env = Env(None, cd, rt.base.env)
        mod = _top_modification(values, redeclarations, env)
        top = ClassInstance.create(ref, mod, path="", owner=None, ctx=self.ctx,
                                   created=lambda inst: setattr(env, "instance", inst))
        self.instance(top, _Prefix())
        connected, forest, cardinality = connection_equations(
            self.connects, self.flow_vars, self.lw, self.graph_statements)
        self.equations.extend(connected)
        if self.lw.graph_queries:
            self._answer_graph_queries(forest, cardinality)
        self._present_bus_signals()
        functions = self.ev.functions.collect([
            *self.variables, *self.equations, *self.initial_equations, *self.algorithms,
            *self.initial_algorithms])
        variables = _discrete_when_assigned(self.variables, self.equations, self.algorithms)
        return F.FlatModel(
            name=ref.full_name, variables=variables, equations=tuple(self.equations),
            initial_equations=tuple(self.initial_equations), algorithms=tuple(self.algorithms),
            initial_algorithms=tuple(self.initial_algorithms), functions=functions,
            experiment=_experiment(top, self.lw), span=cd.span, reference=_reference(top),
            unbound_inputs=tuple(_unbound(c) for c in self.unbound_inputs),
            structural_parameters=tuple(sorted(self.ev.structural)),
            external_objects=tuple(sorted(self.ev.external_objects.items())),
            drawing=self.drawing.drawing(top),
        )

    def _present_bus_signals(self) -> None:
        """Drop the signals declared in expandable connectors that are only potentially
        present (spec 9.1.3): those whose connection set (the connects between buses)
        holds no variable of another connector and that no other equation, algorithm or
        binding uses; their connection equations go with them."""
        bus = set()
        for v in self.variables:
            entry = self.ev.leaves.get(v.name)
            comp = entry[0] if entry is not None else None
            if comp is not None and comp.owner is not None and \
                    comp.owner.definition.restriction is A.Restriction.EXPANDABLE_CONNECTOR \
                    and comp.prefix.variability not in (A.Variability.PARAMETER,
                                                        A.Variability.CONSTANT):
                bus.add(v.name)
        if not bus:
            return
        parent: dict[str, str] = {}

        def root(n: str) -> str:
            while parent.get(n, n) != n:
                n = parent[n]
            return n

        links, used = [], set()
        for eq in self.equations:
            if isinstance(eq, F.FlatEquation) and eq.origin.kind is \
                    F.OriginKind.CONNECT_EQUALITY and isinstance(eq.lhs, F.Var) and \
                    isinstance(eq.rhs, F.Var):
                links.append(eq)
                parent[root(eq.lhs.name)] = root(eq.rhs.name)
            else:
                equation_variables(eq, used)
        for eq in self.initial_equations:
            equation_variables(eq, used)
        for alg in (*self.algorithms, *self.initial_algorithms):
            _statement_variables(alg.statements, used)
        for v in self.variables:
            if v.binding is not None:
                used |= F.variable_names(v.binding)
        linked = {n for eq in links for n in (eq.lhs.name, eq.rhs.name)}
        present = {root(n) for n in linked | used if n not in bus or n in used}
        gone = {n for n in bus if root(n) not in present}
        self.variables = [v for v in self.variables if v.name not in gone]
        dropped = {id(eq) for eq in links if eq.lhs.name in gone}
        self.equations = [eq for eq in self.equations if id(eq) not in dropped]
    def _answer_graph_queries(self, forest: SpanningForest, cardinality: dict[str, int]) -> None:
        """Connections.isRoot/rooted answered from the spanning trees, cardinality from the
        connects; the if-equations they decide resolved (spec 9.4, 8.3.4)."""
        def fold(c, span):
            return self.lw.fold(c, span, "the condition of an if-equation")

        spans = {st.nodes[0]: st.span for st in self.graph_statements}
        for eqs in (self.equations, self.initial_equations):
            eqs[:] = resolve_queries(eqs, forest, spans, cardinality, self._is_parameter_expr,
                                     fold)
        self.variables, self.algorithms = answer_elsewhere(
            self.variables, self.algorithms, forest, spans, cardinality)
        _, self.initial_algorithms = answer_elsewhere(
            [], self.initial_algorithms, forest, spans, cardinality)

    # ------------------------------------------------------------------ components
    def instance(self, inst: ClassInstance, prefix: _Prefix) -> None:
        for el in inst.component_elements():
            comp = inst.component(el.name)
            if el.prefixes.outer and comp.outer_target is not comp:
                continue  # its inner stands for it (resolved now: a missing inner is an error)
            if not comp.enabled:
                continue
            p = self._prefix(prefix, comp, inst)
            if comp.is_builtin:
                self._variables(comp, p)
                continue
            if is_external_object(comp.type.base):
                object_of(self.lw, comp, (), comp.span)  # built once, before the run
                continue
            if not comp.dims:
                _check_no_each(comp.element.mod, comp)
            for idx in comp.indices():
                sub = comp.instance(idx)
                if sub.definition.partial:
                    raise InstantiationError(
                        "I309", f"the component '{comp.path}' has the partial class "
                                f"'{sub.full_name}' as its type", comp.span,
                        hint=f"redeclare '{comp.name}' with a complete class, or declare it "
                             f"with one" + (" (it is replaceable)"
                                            if comp.element.prefixes.replaceable else ""),
                        notes=[Note(f"'{sub.full_name}' is declared partial here",
                                    sub.definition.name_span)])
                if comp.is_connector:
                    self._check_connector(sub, comp)
                drawn = self.drawing.enter(sub)
                self.instance(sub, p)
                self.drawing.leave(drawn)
                self._structured_binding(comp, idx, sub, p)
        self._sections(inst)

    def _check_connector(self, inst: ClassInstance, comp: InstComponent) -> None:
        """A connector class must have as many flow variables as non-causal potential
        variables (spec 9.3.1); checked once per connector class."""
        if inst.full_name in self.checked_connectors or \
                inst.definition.restriction is A.Restriction.EXPANDABLE_CONNECTOR:
            return
        self.checked_connectors.add(inst.full_name)
        flows, potentials = _connector_counts(inst, self._residue_size)
        if potentials and flows != len(potentials) or flows and not potentials:
            raise FlattenError(
                "F411", f"the connector '{inst.full_name}' is not balanced: it has {flows} flow "
                        f"variable{'s' if flows != 1 else ''} and {len(potentials)} potential "
                        f"variable{'s' if len(potentials) != 1 else ''}", inst.definition.name_span,
                hint="a physical connector pairs each potential variable (e.g. a position) "
                     "with one flow variable (e.g. a force); signals are declared input or "
                     "output", notes=[Note(f"used by '{comp.path}'", comp.span)])

    def _residue_size(self, constraint: ClassRef) -> int:
        """The size of the output of an equalityConstraint function (spec 9.4.1: a
        constant)."""
        _, outs = function_signature(constraint)
        sizes = self.lw.declared_sizes(outs[0], outs[0].env, strict=True) if outs else None
        if not outs or len(outs) != 1 or any(n is None for n in sizes) or len(sizes) != 1:
            raise FlattenError(
                "F420", f"'{constraint.full_name}' must have one output, a vector 'residue[n]' "
                        f"of a constant size n", constraint.span,
                hint="the equalityConstraint of an overdetermined record returns the "
                     "non-redundant residuals of R1 = R2 (spec 9.4.1)")
        return sizes[0]

    def _prefix(self, outer: _Prefix, comp: InstComponent, inst: ClassInstance) -> _Prefix:
        var = _VARIABILITY[comp.prefix.variability]
        if _RANK[outer.variability] < _RANK[var]:
            var = outer.variability
        top = outer.top_level and (inst.owner is None or inst.owner.is_connector)
        key = (var, top and (inst.owner is None or comp.is_connector or comp.is_builtin),
               outer.protected or comp.element.protected,
               outer.flow or comp.prefix.connector is A.Connector.FLOW,
               outer.stream or comp.prefix.connector is A.Connector.STREAM)
        p = _PREFIXES.get(key)
        if p is None:  # a few distinct values, asked for every component
            p = _PREFIXES[key] = _Prefix(variability=key[0], top_level=key[1],
                                         protected=key[2], flow=key[3], stream=key[4])
        return p

    def _variables(self, comp: InstComponent, p: _Prefix) -> None:
        if p.stream:
            _refuse_stream(comp)
        base = comp.type.base.definition
        if isinstance(base, EnumerationType):
            btype, enum_name = F.BaseType.ENUMERATION, base.name
        else:
            btype, enum_name = base.base, None
        var = p.variability
        if var is F.Variability.CONTINUOUS and btype is not F.BaseType.REAL:
            var = F.Variability.DISCRETE  # Integer, Boolean, String and enumerations
        mod = comp.mod
        causality = F.Causality.NONE
        if p.top_level and not (p.protected and comp.causality is A.Causality.INPUT):
            # a protected input connector of the model is no input of the model: its value
            # comes from a connection inside it (spec 9.3; MSL's V_internal pattern)
            causality = {A.Causality.INPUT: F.Causality.INPUT,
                         A.Causality.OUTPUT: F.Causality.OUTPUT}.get(comp.causality,
                                                                    F.Causality.NONE)
        attrs_allowed = base.attributes if isinstance(base, BuiltinType) else ENUM_ATTRS
        for name, sub in mod.subs:
            if name not in attrs_allowed:
                raise InstantiationError(
                    "I303", f"'{name}' is not an attribute of {comp.type.base.full_name} "
                            f"(in the modification of '{comp.path}')", sub.span or comp.span,
                    hint="the attributes are: " + ", ".join(attrs_allowed))
        dims = comp.dims
        for name, sub in mod.subs:
            if sub.each and sub.binding is not None and dims:
                v = self.ev.binding_value(sub.binding)
                if isinstance(v, ArrayVal):
                    raise InstantiationError(
                        "I304", f"'each {name}' gives every element of '{comp.name}' the whole "
                                f"array {show_ast(sub.binding.expr)}, but the '{name}' of one "
                                f"element is a scalar", sub.span,
                        hint="remove 'each' to give the i-th element the i-th value, or give "
                             "a scalar value")
        if not dims:
            _check_no_each(mod, comp)
        binding = None
        if var in (F.Variability.PARAMETER, F.Variability.CONSTANT):
            # a field of a record parameter bound as a whole, `Rec r = Rec(...)`: the
            # record's value overrides the field's own binding (spec 7.2.3)
            binding = self.ev.enclosing_record_value(comp)
        if binding is None and mod.binding is not None:
            binding = self.ev.binding_value(mod.binding)
        attr_values = [(n, self.ev.binding_value(s.binding)) for n, s in mod.subs
                       if s.binding is not None]
        desc = comp.element.decl.description.text if comp.element.decl.description else ""
        if binding is None and not p.top_level and comp.causality is A.Causality.INPUT \
                and not comp.is_connector and not _inside_connector(comp) \
                and var in (F.Variability.CONTINUOUS, F.Variability.DISCRETE):
            self.unbound_inputs.append(comp)
        if binding is not None and shape_of(binding)[:len(dims)] != dims and not (
                not dims and not shape_of(binding)):
            raise FlattenError(
                "F401", f"'{comp.path}' has size {_shape(dims)} but its binding has size "
                        f"{_shape(shape_of(binding))}", mod.binding.span)
        for idx in (index_tuples(dims) if dims else [()]):
            name = N.element(comp.path, idx)
            self.ev.leaves[name] = (comp, idx)
            attrs = tuple((n, self._attr(n, element_of(v, idx, comp.span, comp.path), comp))
                          for n, v in attr_values)
            value = element_of(binding, idx, comp.span, comp.path) if binding is not None else None
            if isinstance(value, (ArrayVal, InstRef, RecordVal)):
                raise FlattenError("F402", f"the binding of '{name}' is not a scalar",
                                   mod.binding.span)
            keep_binding = var in (F.Variability.PARAMETER, F.Variability.CONSTANT)
            if keep_binding and value is not None:
                _check_types(F.Var(name), value, mod.binding.span if mod.binding else comp.span,
                             self.ev.leaves)
            self.variables.append(F.FlatVar(
                name=name, type=btype, variability=var, span=comp.span, causality=causality,
                flow=p.flow, stream=p.stream, enum_type=enum_name,
                binding=value if keep_binding else None, attributes=attrs, description=desc,
                protected=p.protected, declared_in=comp.element.env.code.name,
            ))
            if p.flow:
                self.flow_vars[name] = _connector_of(comp)
            if value is not None and not keep_binding:
                _check_types(F.Var(name), value, mod.binding.span, self.ev.leaves)
                self.equations.append(F.FlatEquation(
                    F.Var(name), value, F.EquationOrigin(F.OriginKind.BINDING, name),
                    mod.binding.span))

    def _attr(self, name: str, v: Value, comp: InstComponent) -> F.Expr:
        """An attribute's scalar value; `fixed` is a parameter expression (spec 4.9.4),
        evaluated now, as the later phases read it as a literal."""
        e = _scalar_attr(v, name, comp)
        if name == "fixed" and not isinstance(e, F.Lit):
            value = self.lw.fold(e, comp.span, f"the fixed attribute of '{comp.path}'")
            if isinstance(value, bool):
                return F.Lit(value)
        return e

    def _structured_binding(self, comp: InstComponent, idx, sub: ClassInstance,
                            p: _Prefix) -> None:
        """`Rec r = expr` for a record component: equations field by field (parameters
        take the values through `evaluate.parameter_value` instead)."""
        b = comp.element.mod.binding
        if b is None or p.variability in (F.Variability.PARAMETER, F.Variability.CONSTANT):
            return
        value = element_of(self.ev.binding_value(b), idx, b.span, comp.path)
        target = InstRef(comp, idx)
        self.equations.extend(_equate(target, value, F.EquationOrigin(
            F.OriginKind.BINDING, comp.path), b.span, self.lw))

    # ------------------------------------------------------------------ sections
    def _sections(self, inst: ClassInstance) -> None:
        for section in inst.sections:
            node, env = section.node, section.env
            if isinstance(node, A.EquationSection):
                target = self.initial_equations if node.initial else self.equations
                origin = F.EquationOrigin(F.OriginKind.DECLARED, env.code.name)
                for eq in node.equations:
                    target.extend(self._equation(eq, env, origin, in_when=False))
            else:
                stmts = self.lw.lower_statements(node.statements, env)
                target = self.initial_algorithms if node.initial else self.algorithms
                target.append(F.FlatAlgorithm(stmts, node.span))

    def _equation(self, eq: A.Equation, env: Env, origin: F.EquationOrigin, *,
                  in_when: bool) -> list[F.AnyEquation]:
        match eq:
            case A.SimpleEquation(lhs=A.OutputList(targets=targets), rhs=call):
                values = self.lw.lower_outputs(call, env, len(targets))
                out = []
                for t, v in zip(targets, values):
                    if t is not None:  # an empty slot drops that output
                        out.extend(_equate(self.lw.lower(t, env), v, origin, eq.span, self.lw))
                return out
            case A.SimpleEquation(lhs=lhs, rhs=rhs):
                return _equate(self.lw.lower(lhs, env), self.lw.lower(rhs, env), origin,
                               eq.span, self.lw)
            case A.CallEquation(call=call):
                done = self._call_equation(call, env, origin, eq.span, in_when)
                return [] if done is None else [done]
            case A.ConnectEquation(a=a, b=b):
                if in_when:
                    raise FlattenError("F407", "connect cannot be used inside a when-equation",
                                       eq.span)
                self.connects.append(ConnectStatement(a, b, env, eq.span))
                return []
            case A.ForEquation(indices=indices, body=body):
                return self._for(indices, body, env, origin, in_when)
            case A.IfEquation():
                return self._if(eq, env, origin, in_when)
            case A.WhenEquation(branches=branches):
                if in_when:
                    raise FlattenError("F409", "when-equations cannot be nested", eq.span)
                out = []
                for cond, body in branches:
                    c = self.lw.lower(cond, env)
                    c = F.ArrayLit(c.items) if isinstance(c, ArrayVal) else c
                    eqs = [x for e in body for x in self._equation(e, env, origin, in_when=True)]
                    out.append((c, tuple(eqs)))
                return [F.FlatWhenEquation(tuple(out), origin, eq.span)]
        raise FlattenError("F409", f"{type(eq).__name__} is outside the subset", eq.span)

    def _for(self, indices, body, env: Env, origin, in_when: bool) -> list[F.AnyEquation]:
        it = indices[0]
        out: list[F.AnyEquation] = []
        for v in self.lw.iterator_values(it, env):
            inner = env.with_iterator(it.name, v)
            if len(indices) > 1:
                out.extend(self._for(indices[1:], body, inner, origin, in_when))
            else:
                for e in body:
                    out.extend(self._equation(e, inner, origin, in_when=in_when))
        return out

    def _if(self, eq: A.IfEquation, env: Env, origin, in_when: bool) -> list[F.AnyEquation]:
        conds = [self.lw.lower(c, env) for c, _ in eq.branches]
        asks_graph = any(has_query(c) for c in conds)  # decided once the graph is built
        if not asks_graph and all(self._is_parameter_expr(c) for c in conds):
            # a parameter if-equation is resolved now (spec 8.3.4)
            for (cond, body), c in zip(eq.branches, conds):
                if self.lw.fold(c, cond.span, "the condition of an if-equation"):
                    return [x for e in body for x in self._equation(e, env, origin,
                                                                    in_when=in_when)]
            return [x for e in eq.else_body for x in self._equation(e, env, origin,
                                                                    in_when=in_when)]
        if any(_has_connect(body) for _, body in eq.branches) or _has_connect(eq.else_body):
            raise FlattenError("F407", "connect inside an if-equation needs a parameter "
                                       "condition", eq.span)
        branches = []
        counts = []
        for (cond, body), c in zip(eq.branches, conds):
            eqs = [x for e in body for x in self._equation(e, env, origin, in_when=in_when)]
            branches.append((c, tuple(eqs)))
            counts.append(_count(eqs))
        else_eqs = [x for e in eq.else_body for x in self._equation(e, env, origin,
                                                                    in_when=in_when)]
        if not in_when and not asks_graph and any(n != _count(else_eqs) for n in counts):
            raise FlattenError(
                "F408", "the branches of this if-equation have different numbers of equations "
                        f"({', '.join(map(str, counts))} and {_count(else_eqs)} in 'else')",
                eq.span, hint="with a condition that changes during simulation every branch "
                              "must have the same number of equations (add an 'else')")
        if not in_when and any(isinstance(x, F.FlatIfEquation)
                               for body in (*(b for _, b in branches), else_eqs) for x in body):
            return _unnested(branches, else_eqs, origin, eq.span)
        return [F.FlatIfEquation(tuple(branches), tuple(else_eqs), origin, eq.span)]

    def _is_parameter_expr(self, e: F.Expr) -> bool:
        for name in _var_names(e):
            entry = self.ev.leaves.get(name)
            if entry is None or name == "time":
                return False
            comp = entry[0]
            if comp.prefix.variability not in (A.Variability.PARAMETER, A.Variability.CONSTANT):
                return False
            if _computed_at_initialization(comp):
                return False  # its value is known after initialization, not now
        return not _has_dynamic_call(e)

    def _call_equation(self, call: A.Call, env: Env, origin, span: Span, in_when: bool):
        name = call.func.dotted
        if name == "reinit":
            if not in_when:
                raise FlattenError("F404", "reinit can only be used inside a when-equation",
                                   span)
            if len(call.args) != 2:
                raise FlattenError("F404", "reinit(x, expr) takes two arguments", span)
            target = self.lw.lower(call.args[0], env)
            if not isinstance(target, F.Var):
                raise FlattenError("F404", "the first argument of reinit must be a variable",
                                   call.args[0].span)
            return F.FlatCallEquation(F.Call("reinit", (target, self.lw.lower(call.args[1], env))),
                                      origin, span)
        if name in ("assert", "terminate"):
            return F.FlatCallEquation(self.lw.lower_assert_like(call, env), origin, span)
        if name in _GRAPH_STATEMENTS:
            if in_when:
                raise FlattenError("F420", f"{name} cannot be used inside a when-equation", span)
            self.graph_statements.append(self._graph_statement(call, env, span))
            return None
        raise FlattenError("F404", f"'{name}(...)' cannot stand alone as an equation", span,
                           hint="a call used as an equation must be assert, terminate or reinit")


    def _graph_statement(self, call: A.Call, env: Env, span: Span) -> GraphStatement:
        """`Connections.branch(a, b)`, `root(a)` or `potentialRoot(a, priority=p)`."""
        kind = call.func.dotted.split(".")[1]
        n = 2 if kind == "branch" else 1
        extra = list(call.args[n:]) + [na.value for na in call.named if na.name == "priority"]
        bad = [na.name for na in call.named if na.name != "priority" or kind != "potentialRoot"]
        if len(call.args) < n or bad or len(extra) > (1 if kind == "potentialRoot" else 0):
            raise FlattenError("F404", f"wrong arguments of {call.func.dotted}: it takes "
                                       f"{'two records' if n == 2 else 'one record'}"
                                       f"{' and priority=p' if kind == 'potentialRoot' else ''}",
                               span)
        nodes = tuple(node_name(self.lw.lower(a, env), a.span) for a in call.args[:n])
        priority = 0
        if extra:
            priority = self.lw.evaluate(extra[0], env, "the priority of a potential root")
            if not isinstance(priority, int) or isinstance(priority, bool) or priority < 0:
                raise FlattenError("F404", "the priority of Connections.potentialRoot must be an "
                                           "Integer >= 0", extra[0].span)
        return GraphStatement(kind, nodes, span, priority)


# ---------------------------------------------------------------------------------------
# Helpers

_GRAPH_STATEMENTS = frozenset({"Connections.branch", "Connections.root",
                               "Connections.potentialRoot"})


def _connector_counts(inst: ClassInstance, residues) -> tuple[int, list[str]]:
    """(scalar flow variables, names of non-causal potential variables) of a connector; an
    overdetermined record counts as the size of its equalityConstraint's residue
    (`residues(function)`, spec 9.3.1)."""
    flows, potentials = 0, []
    for el in inst.component_elements():
        comp = inst.component(el.name)
        if el.clause.type_prefix.variability in (A.Variability.PARAMETER,
                                                 A.Variability.CONSTANT) or not comp.enabled:
            continue
        n = 1
        for d in comp.dims:
            n *= d
        if not comp.is_builtin:
            for idx in (comp.indices() if comp.dims else [()]):
                sub = comp.instance(idx)
                constraint = equality_constraint(sub)
                if constraint is not None:
                    potentials += [N.element(el.name, idx)] * residues(constraint)
                    continue
                f, p = _connector_counts(sub, residues)
                flows += f
                potentials += [f"{el.name}.{x}" for x in p]
            continue
        if comp.prefix.connector is A.Connector.FLOW:
            flows += n
        elif comp.prefix.connector is A.Connector.NONE and comp.causality is A.Causality.NONE:
            potentials += [el.name] * n
    return flows, potentials


def _refuse_stream(comp: InstComponent) -> None:
    """Stream variables need the stream operators and their connection equations (spec
    15): until those exist, treating them as potentials would be silently wrong."""
    owner = comp.owner.owner
    notes = [Note(f"in the connector '{owner.path}'", owner.span)] if owner is not None else []
    raise FlattenError(
        "F409", f"'{comp.path}' is a stream variable; stream connectors (inStream, "
                f"actualStream, spec 15) are outside the subset", comp.span,
        hint="model the transported quantity with potential and flow variables, or leave "
             "the fluid part out", notes=notes)


def _connector_of(comp: InstComponent) -> tuple[str, Span]:
    """The flat name and declaration of the connector a flow variable belongs to (the
    outermost connector component around it), or the variable's own."""
    found = (comp.owner.path or comp.path, comp.span)
    owner = comp.owner.owner
    while owner is not None:
        if owner.is_connector:
            found = (owner.owner.qualified(owner.name), owner.span)
        owner = owner.owner.owner
    return found


def _unbound(comp: InstComponent) -> tuple[str, str, Span]:
    owner = comp.owner.owner
    return (comp.path, owner.path if owner is not None else "",
            owner.span if owner is not None else comp.span)


def _inside_connector(comp: InstComponent) -> bool:
    """True if `comp` is an element of a connector (at any depth)."""
    owner = comp.owner.owner
    while owner is not None:
        if owner.is_connector:
            return True
        owner = owner.owner.owner
    return False


def _check_no_each(mod, comp: InstComponent) -> None:
    """'each' on the modification of a scalar is an error, unless that modification is
    part of the modification of an enclosing array of components: there 'each' keeps the
    array's split from reaching the element (spec 7.2.5, `b[3](s(each fixed = true))`)."""
    owner = comp.owner.owner
    while owner is not None:
        if owner.dims:
            return
        owner = owner.owner.owner
    for name, sub in mod.subs:
        if sub.each:
            raise InstantiationError(
                "I304", f"'each' is used in the modification of '{comp.name}', which is not an "
                        f"array", sub.span or comp.span, hint="remove 'each'")


def _has_connect(body) -> bool:
    for e in body:
        match e:
            case A.ConnectEquation():
                return True
            case A.ForEquation(body=b):
                if _has_connect(b):
                    return True
            case A.IfEquation(branches=bs, else_body=eb):
                if any(_has_connect(x) for _, x in bs) or _has_connect(eb):
                    return True
    return False


def _shape(dims) -> str:
    return "[" + ", ".join(map(str, dims)) + "]" if dims else "scalar"


def _scalar_attr(v: Value, name: str, comp: InstComponent) -> F.Expr:
    if isinstance(v, (ArrayVal, InstRef, RecordVal)):
        raise InstantiationError("I307", f"the attribute '{name}' of '{comp.path}' must be a "
                                         f"scalar (use 'each' for arrays)", comp.span)
    return v


def _unnested(branches, else_eqs, origin, span) -> list[F.AnyEquation]:
    """An if-equation with if-equations in its branches as one if-equation per equation
    place, the conditions joined: `if a then (if b then e1 else e2) else e3` is
    `if a and b then e1 elseif a then e2 else e3` (the k-th equations of the branches
    form the k-th equation, as for any if-equation). Other items of the branches (asserts)
    stay in an if-equation of their own."""
    out: list[F.AnyEquation] = []
    others = [(c, tuple(x for x in body if not isinstance(x, (F.FlatEquation,
                                                             F.FlatIfEquation))))
              for c, body in branches]
    other_else = tuple(x for x in else_eqs if not isinstance(x, (F.FlatEquation,
                                                               F.FlatIfEquation)))
    if other_else or any(b for _, b in others):
        out.append(F.FlatIfEquation(tuple(others), other_else, origin, span))
    for chain, last in _joined(branches, else_eqs):
        out.append(F.FlatIfEquation(tuple((c, (e,)) for c, e in chain), (last,), origin,
                                    span))
    return out


def _places(body):
    """The equation places of an if-equation's branch: for each equation, the chain of
    (condition, equation) that gives it and the equation when no condition holds."""
    for x in body:
        if isinstance(x, F.FlatEquation):
            yield [], x
        elif isinstance(x, F.FlatIfEquation):
            yield from _joined(x.branches, x.else_body)


def _joined(branches, else_body):
    """The places of an if-equation (see `_places`), its branches' places joined."""
    places = [list(_places(list(b))) for _, b in branches]
    for k, (conds, last) in enumerate(_places(list(else_body))):
        chain = []
        for (c, _), ps in zip(branches, places):
            inner, inner_last = ps[k]
            chain.extend((F.Binary("and", c, d), e) for d, e in inner)
            chain.append((c, inner_last))
        chain.extend(conds)
        yield chain, last


def _count(eqs) -> int:
    n = 0
    for e in eqs:
        if isinstance(e, F.FlatEquation):
            n += 1
        elif isinstance(e, F.FlatIfEquation):
            n += _count(e.else_body)
        elif isinstance(e, F.FlatWhenEquation):
            n += _count(e.branches[0][1]) if e.branches else 0
    return n


def _statement_variables(stmts, out: set[str]) -> None:
    """The names of the variables that algorithm statements read or assign, into `out`."""
    for st in stmts:
        match st:
            case F.FlatAssign(target=t, value=v):
                out |= F.variable_names(t) | F.variable_names(v)
            case F.FlatCallStatement(call=c):
                out |= F.variable_names(c)
            case F.FlatIfStatement(branches=bs, else_body=eb):
                for c, body in bs:
                    out |= F.variable_names(c)
                    _statement_variables(body, out)
                _statement_variables(eb, out)
            case F.FlatWhenStatement(branches=bs):
                for c, body in bs:
                    out |= F.variable_names(c)
                    _statement_variables(body, out)
            case F.FlatForStatement(range=r, body=body):
                out |= F.variable_names(r)
                _statement_variables(body, out)
            case F.FlatWhileStatement(condition=c, body=body):
                out |= F.variable_names(c)
                _statement_variables(body, out)


def _computed_at_initialization(comp) -> bool:
    """A parameter without binding whose `fixed = false`: initialization computes it (its
    initial equations or initial algorithm), so the flat model cannot use its value (spec
    8.6); an if-equation on it stays an if-equation, constant during the run."""
    if comp.prefix.variability is not A.Variability.PARAMETER or comp.mod.binding is not None:
        return False
    fixed = comp.mod.sub("fixed")
    if fixed is None or fixed.binding is None:
        return False
    return isinstance(fixed.binding.expr, A.BoolLit) and fixed.binding.expr.value is False


def _var_names(e) -> list[str]:
    if isinstance(e, ArrayVal):
        return [n for x in e.items for n in _var_names(x)]
    return sorted(F.variable_names(e))


def _has_dynamic_call(e) -> bool:
    match e:
        case F.Call(func=f, args=args):
            if is_dynamic(f):
                return True
            return any(_has_dynamic_call(a) for a in args)
        case F.Unary(operand=a):
            return _has_dynamic_call(a)
        case F.Binary(left=a, right=b):
            return _has_dynamic_call(a) or _has_dynamic_call(b)
        case F.IfExp(condition=c, then=t, else_=f):
            return any(_has_dynamic_call(x) for x in (c, t, f))
    return False


def _equate(lhs: Value, rhs: Value, origin: F.EquationOrigin, span: Span,
            lw: Lowering) -> list[F.FlatEquation]:
    """`lhs = rhs` for scalars, arrays (elementwise) and records (field by field)."""
    if isinstance(lhs, ArrayVal) or isinstance(rhs, ArrayVal):
        sl, sr = shape_of(lhs), shape_of(rhs)
        if sl != sr:
            raise FlattenError("F401", f"the two sides of this equation have different sizes: "
                                       f"{_shape(sl)} and {_shape(sr)}", span)
        out = []
        for a, b in zip(lhs.items, rhs.items):
            out.extend(_equate(a, b, origin, span, lw))
        return out
    if isinstance(lhs, (InstRef, RecordVal)) or isinstance(rhs, (InstRef, RecordVal)):
        lf, rf = _fields(lhs, span, lw), _fields(rhs, span, lw)
        # a record component's unknowns are its fields that are not parameters or
        # constants; a function's record result carries the constants too (their values):
        # those are left out, anything else must match
        if isinstance(lhs, InstRef) and isinstance(rhs, RecordVal):
            rf = _without_constants(rf, lhs)
        elif isinstance(rhs, InstRef) and isinstance(lhs, RecordVal):
            lf = _without_constants(lf, rhs)
        if [n for n, _ in lf] != [n for n, _ in rf]:
            raise FlattenError("F405", "the two sides of this record equation have different "
                                       "fields", span)
        rec = F.EquationOrigin(F.OriginKind.RECORD, origin.detail)
        out = []
        for (_, a), (_, b) in zip(lf, rf):
            out.extend(_equate(a, b, rec, span, lw))
        return out
    _check_types(lhs, rhs, span, lw.ev.leaves)
    return [F.FlatEquation(lhs, rhs, origin, span)]


_BOOLEAN_OPS = frozenset({"<", "<=", ">", ">=", "==", "<>", "and", "or", "not"})
_NUMBER_TYPES = (F.BaseType.REAL, F.BaseType.INTEGER)


def _kind(e: F.Expr, leaves) -> str | None:
    """'Boolean', 'String' or 'number' for a scalar flat expression whose type is plain to
    see (None where it is not: a call of a function, an enumeration)."""
    match e:
        case F.Lit(value=v):
            return "Boolean" if isinstance(v, bool) else "String" if isinstance(v, str) \
                else "number"
        case F.Var(name=name):
            entry = leaves.get(name)
            if entry is None:
                return "number" if name == "time" else None
            base = entry[0].type.base.definition
            t = getattr(base, "base", None)
            return "Boolean" if t is F.BaseType.BOOLEAN else "String" if t is \
                F.BaseType.STRING else "number" if t in _NUMBER_TYPES else None
        case F.Binary(op=op) | F.Unary(op=op):
            return "Boolean" if op in _BOOLEAN_OPS else "number"
        case F.IfExp(then=t):
            return _kind(t, leaves)
    return None


def _check_types(lhs: F.Expr, rhs: F.Expr, span: Span, leaves) -> None:
    """The two sides of an equation have one type (spec 8.3.1): a Boolean equated with a
    number, or a String with anything else, is F405 (it was reported as a structurally
    singular model)."""
    kl, kr = _kind(lhs, leaves), _kind(rhs, leaves)
    if kl is None or kr is None or kl == kr:
        return
    raise FlattenError("F405", f"type mismatch: the left side of this equation is a {kl} and "
                               f"the right side a {kr}", span,
                       hint="a Boolean is written from a relation (x > 0) or a Boolean "
                            "expression, a number from numbers; use if-expressions to "
                            "convert")


def _without_constants(fields: list, ref: InstRef) -> list:
    """`fields` of a record value without those that are constants of the record
    component `ref` (which has them as constants, not as unknowns)."""
    out = []
    for n, v in fields:
        el = ref.instance.element(n)
        if el is not None and getattr(el, "clause", None) is not None \
                and el.clause.type_prefix.variability is A.Variability.CONSTANT:
            continue
        out.append((n, v))
    return out


def _fields(v: Value, span: Span, lw: Lowering) -> list[tuple[str, Value]]:
    if isinstance(v, RecordVal):
        return list(v.fields)
    if isinstance(v, InstRef):
        inst = v.instance
        out = []
        for el in inst.component_elements():
            if el.clause.type_prefix.variability in (A.Variability.CONSTANT,
                                                     A.Variability.PARAMETER) or el.protected:
                continue
            comp = inst.component(el.name)
            if not comp.enabled:
                continue
            out.append((el.name, lw.leaves_of(comp, span)))
        return out
    raise FlattenError("F405", "a record is equated with a non-record value", span)


def _experiment(top: ClassInstance, lw: Lowering) -> F.Experiment:
    keys = {"StartTime": "start_time", "StopTime": "stop_time", "Interval": "interval",
            "Tolerance": "tolerance"}
    values: dict[str, float] = {}
    for ann, env in top.annotations:
        for arg in ann.modification.arguments:
            if isinstance(arg, A.ElementModification) and arg.name.parts == ("experiment",) \
                    and arg.modification is not None and arg.modification.class_modification:
                for sub in arg.modification.class_modification.arguments:
                    if isinstance(sub, A.ElementModification) and sub.name.parts[0] in keys \
                            and sub.modification is not None and sub.modification.binding:
                        try:
                            x = lw.evaluate(sub.modification.binding, env,
                                            "an experiment setting")
                            values[keys[sub.name.parts[0]]] = float(x)
                        except Exception:  # noqa: BLE001 - a bad annotation is ignored, as
                            continue  # annotations must not make a model invalid (spec 18)
    return F.Experiment(**values)


def _reference(top: ClassInstance) -> F.Reference | None:
    """The top class's `__pml_reference(source = "...", name = number, ...)` annotation
    (the last one found, the model's own before its bases'); a value that is not a
    number literal is left out (annotations must not make a model invalid, spec 18)."""
    for ann, _env in top.annotations:
        for arg in ann.modification.arguments:
            if not (isinstance(arg, A.ElementModification)
                    and arg.name.parts == ("__pml_reference",) and arg.modification is not None
                    and arg.modification.class_modification is not None):
                continue
            source, values = "", []
            for sub in arg.modification.class_modification.arguments:
                if not (isinstance(sub, A.ElementModification) and sub.modification is not None
                        and sub.modification.binding is not None):
                    continue
                key, value = ".".join(sub.name.parts), _literal(sub.modification.binding)
                if key == "source" and isinstance(value, str):
                    source = value
                elif isinstance(value, float):
                    values.append((key, value))
            return F.Reference(source=source, values=tuple(values))
    return None


def _literal(e: A.Expr) -> float | str | None:
    """A number (with an optional sign) or a string literal, else None."""
    match e:
        case A.RealLit(text=text):
            return float(text)
        case A.IntegerLit(value=v):
            return float(v)
        case A.UnaryOp(op=A.UnaryOperator.NEG | A.UnaryOperator.ENEG, operand=inner):
            v = _literal(inner)
            return -v if isinstance(v, float) else None
        case A.StringLit():
            return e.value
    return None


def _discrete_when_assigned(variables, equations, algorithms) -> tuple[F.FlatVar, ...]:
    """The variables with every Real that a when-equation or when-statement assigns made
    discrete-time (spec 3.8.4: it changes only at events and keeps its value between)."""
    assigned: set[str] = set()

    def equations_in(eqs, in_when: bool) -> None:
        for eq in eqs:
            match eq:
                case F.FlatEquation(lhs=lhs) if in_when:
                    for v in (lhs.elements if isinstance(lhs, F.ArrayLit) else (lhs,)):
                        if isinstance(v, F.Var):
                            assigned.add(v.name)
                case F.FlatIfEquation(branches=branches, else_body=else_body) if in_when:
                    for _, body in branches:
                        equations_in(body, True)
                    equations_in(else_body, True)
                case F.FlatWhenEquation(branches=branches):
                    for _, body in branches:
                        equations_in(body, True)

    def statements_in(sts) -> None:  # the when-statements at any depth
        for st in sts:
            match st:
                case F.FlatWhenStatement(branches=branches):
                    for _, body in branches:
                        assigned_names(body, assigned)
                case F.FlatIfStatement(branches=branches, else_body=else_body):
                    for _, body in branches:
                        statements_in(body)
                    statements_in(else_body)
                case F.FlatForStatement(body=body) | F.FlatWhileStatement(body=body):
                    statements_in(body)

    equations_in(equations, False)
    for alg in algorithms:
        statements_in(alg.statements)
    if not assigned:
        return tuple(variables)
    return tuple(dataclasses.replace(v, variability=F.Variability.DISCRETE)
                 if v.name in assigned and v.variability is F.Variability.CONTINUOUS else v
                 for v in variables)
