"""Connection equations (spec 9.1–9.3): connect statements -> connection sets -> equations.

Consumes the connect statements collected while flattening (each with the environment of
the class it is written in) and the list of flow variables; produces flat equations.
Three steps, as in other tools: (1) collect: each `connect(a, b)` is expanded to the
matching primitive variables of `a` and `b`, each tagged inside or outside (`c.x` for a
connector `c` of the class itself is outside, `m.c.x` for a connector of a component `m`
is inside); (2) sets: the tagged variables are the nodes of a networkx graph, every flow
variable also being an inside node of its own, and the connected components are the
connection sets; (3) equations: n-1 equalities for a set of potentials, one sum (inside
+, outside -) for a set of flows, so an unconnected flow variable is zero. F407.
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx

from ..diagnostics import Note, Span
from ..errors import FlattenError
from ..flat import ir as F
from ..flat import names as N
from ..syntax import ast as A
from .operators import signed_sum
from .connection_graph import GraphStatement, OptionalEdge, SpanningForest, span_forest
from .scope import ClassElement, ClassRef, Env, lookup_first
from .statements import Lowering
from .values import ArrayVal, InstRef

INSIDE, OUTSIDE = "inside", "outside"


@dataclass(frozen=True, slots=True, eq=False)
class ConnectStatement:
    a: A.ComponentRef
    b: A.ComponentRef
    env: Env
    span: Span


@dataclass(frozen=True, slots=True)
class _Primitive:
    rel: str  # the name relative to the connected connector: "", ".v", "[2].i"
    var: str  # the flat variable name
    flow: bool
    stream: bool
    causality: A.Causality
    node: str | None = None  # the rel of the overdetermined instance it is part of


@dataclass(frozen=True, slots=True, eq=False)
class _Node:
    """An instance of an overdetermined record or type inside a connector (spec 9.4): a
    node of the virtual connection graph."""

    rel: str  # relative to the connected connector: ".R"
    name: str  # the flat name: "rev.frame_a.R"
    value: object  # its lowered value (an InstRef, or a Var of an overdetermined type)
    constraint: ClassRef  # its equalityConstraint function


def connection_equations(connects: list[ConnectStatement],
                         flow_vars: dict[str, tuple[str, Span]],
                         lw: Lowering,
                         graph_statements: list[GraphStatement] = ()) -> tuple[
                             list[F.FlatEquation], SpanningForest, dict[str, int]]:
    """The equations of the connection sets (see the module docstring), the spanning
    trees of the virtual connection graph (spec 9.4) that decided them, and the number
    of connects of each connector (by flat name, for `cardinality`); `flow_vars` are the
    flow variables of the model with the flat name and span of their connector,
    `graph_statements` the model's `Connections.branch/root/potentialRoot`."""
    leaves = lw.ev.leaves
    order = {name: i for i, name in enumerate(leaves)}
    graph = nx.Graph()
    seen_span: dict[tuple[str, str], Span] = {}
    causal: dict[tuple[str, str], tuple[A.Causality, Span]] = {}
    expanded = [(st, *_expand(st, lw)) for st in connects]
    edges: list[OptionalEdge] = []
    joined: list[tuple[ConnectStatement, _Node, _Node]] = []
    for st, _, nodes, _ in expanded:
        for na, nb in nodes:
            edges.append(OptionalEdge(na.name, nb.name, len(edges), st.span))
            joined.append((st, na, nb))
    forest = span_forest([], edges, list(graph_statements))
    cardinality: dict[str, int] = {}
    for _, _, _, ends in expanded:
        for end in ends:
            cardinality[end] = cardinality.get(end, 0) + 1
    broken = {(id(joined[i][0]), joined[i][1].rel) for i in forest.broken}
    out: list[F.FlatEquation] = []
    for i in sorted(forest.broken):
        out.extend(_equality_constraint(*joined[i], lw))
    for st, pairs, _, _ in expanded:
        for (pa, sa), (pb, sb) in pairs:
            if pa.node is not None and (id(st), pa.node) in broken:
                continue  # replaced by the equalityConstraint equations
            na, nb = (pa.var, sa), (pb.var, sb)
            graph.add_edge(na, nb)
            seen_span.setdefault(na, st.span)
            seen_span.setdefault(nb, st.span)
            for n, p, cref in ((na, pa, st.a), (nb, pb, st.b)):
                if p.causality is not A.Causality.NONE:
                    causal[n] = (p.causality, st.span, _is_protected(cref, st.env))
    for name in flow_vars:
        graph.add_node((name, INSIDE))
    flows = flow_vars
    sets = sorted((sorted(c, key=lambda n: (order.get(n[0], 0), n[1])) for c in
                   nx.connected_components(graph)), key=lambda s: (order.get(s[0][0], 0), s[0][1]))
    for members in sets:
        if members[0][0] in flows:
            out.append(_flow_sum(members, seen_span, flow_vars))
        else:
            _check_causality(members, causal)
            out.extend(_equalities(members, seen_span))
    return out, forest, cardinality


def _equality_constraint(st: ConnectStatement, a: _Node, b: _Node,
                         lw: Lowering) -> list[F.FlatEquation]:
    """`0 = R.equalityConstraint(a, b)` for a connect edge outside the spanning trees
    (spec 9.4.2), one equation per residue."""
    value = lw.apply_function(a.constraint, [a.value, b.value], st.env.scope, st.span)
    items = value.items if isinstance(value, ArrayVal) else (value,)
    origin = F.EquationOrigin(F.OriginKind.DECLARED, f"equalityConstraint({a.name}, {b.name})")
    return [F.FlatEquation(F.Lit(0.0), x, origin, st.span) for x in items]


def _flow_sum(members, spans, flow_vars: dict[str, tuple[str, Span]]) -> F.FlatEquation:
    terms = [F.Var(var) if side == INSIDE else F.Unary("-", F.Var(var))
             for var, side in members]
    expr = signed_sum(terms)
    if len(members) == 1:
        var = members[0][0]
        span = spans.get(members[0])
        connector, declared = flow_vars[var]
        return F.FlatEquation(F.Var(var), F.Lit(0.0), F.EquationOrigin(
            F.OriginKind.UNCONNECTED_FLOW, var, connector), span or declared)
    span = next((spans[m] for m in members if m in spans), None)
    names = ", ".join(v for v, _ in members)
    return F.FlatEquation(expr, F.Lit(0.0), F.EquationOrigin(F.OriginKind.FLOW_SUM, names), span)


def _equalities(members, spans) -> list[F.FlatEquation]:
    rep = members[0][0]
    out = []
    done = {rep}
    for var, side in members[1:]:
        if var in done:
            continue  # the same variable as inside and outside element
        done.add(var)
        span = spans.get((var, side)) or spans.get(members[0])
        out.append(F.FlatEquation(F.Var(rep), F.Var(var), F.EquationOrigin(
            F.OriginKind.CONNECT_EQUALITY, f"{rep} = {var}"), span))
    return out


def _check_causality(members, causal) -> None:
    """Spec 9.3: a set of causal variables has at most one source, an inside output or a
    public outside input; a protected outside connector is no source (its value comes from
    the set), and a set containing one needs no source of its own."""
    info = [(m, causal[m]) for m in members if m in causal]
    if not info:
        return
    sources = [m for m, (c, _, prot) in info if (c is A.Causality.OUTPUT and m[1] == INSIDE)
               or (c is A.Causality.INPUT and m[1] == OUTSIDE and not prot)]
    if len(sources) > 1:
        (a, _), (b, _) = sources[0], sources[1]
        raise FlattenError(
            "F407", f"'{a}' and '{b}' are both sources of the same signal (two outputs, or an "
                    f"input of this model and an output, are connected)", causal[sources[1]][1],
            hint="a signal can have only one source", notes=[Note("the other source is "
                                                                  "connected here",
                                                                  causal[sources[0]][1])])
    protected_outside = any(prot and m[1] == OUTSIDE for m, (_, _, prot) in info)
    if not sources and not protected_outside and any(
            c is A.Causality.INPUT for _, (c, _, _) in info):
        inputs = [m[0] for m, (c, _, _) in info if c is A.Causality.INPUT]
        raise FlattenError(
            "F407", f"the inputs {', '.join(repr(i) for i in inputs)} are connected to each "
                    f"other but to no output", info[0][1][1],
            hint="connect them to an output (or to an input of the enclosing model)")


def _side(cref: A.ComponentRef, env: Env) -> str:
    found = lookup_first(cref.parts[0].name, env)
    if found is None or found.component is None:
        raise FlattenError("F407", f"'{cref.dotted}' is not a connector of this model",
                           cref.span)
    comp = found.instance.component(cref.parts[0].name)
    return OUTSIDE if comp.is_connector else INSIDE


def _is_protected(cref: A.ComponentRef, env: Env) -> bool:
    """Whether the first part of `cref` is declared protected in the class of `env`."""
    found = lookup_first(cref.parts[0].name, env)
    assert found is not None and found.component is not None  # _side checked it
    return found.instance.component(cref.parts[0].name).element.protected


def _expand(st: ConnectStatement, lw: Lowering):
    leaves = lw.ev.leaves
    try:
        va = lw.lower_connector(st.a, st.env)
        vb = lw.lower_connector(st.b, st.env)
    except FlattenError as e:
        if e.code == "F406":
            return [], [], ()  # a connect to a disabled conditional component is removed (4.4.5)
        raise
    sa, sb = _side(st.a, st.env), _side(st.b, st.env)
    for v, cref in ((va, st.a), (vb, st.b)):
        if not _is_connector_value(v, leaves):
            raise FlattenError("F407", f"'{cref.dotted}' is not a connector", cref.span,
                               hint="connect takes two connectors (or elements of connectors)")
    sha, shb = _shape(va), _shape(vb)
    if sha != shb:
        raise FlattenError(
            "F407", f"'{st.a.dotted}' and '{st.b.dotted}' cannot be connected: "
                    f"'{st.a.dotted}' has size {_shape_text(sha)} and '{st.b.dotted}' has size "
                    f"{_shape_text(shb)}", st.span,
            hint="arrays of connectors are connected element by element and must have the "
                 "same sizes")
    pa, pb = _primitives(va, "", lw), _primitives(vb, "", lw)
    nodes_a, nodes_b = _nodes(va, "", lw), _nodes(vb, "", lw)
    ka, kb = {p.rel: p for p in pa}, {p.rel: p for p in pb}
    if set(ka) != set(kb):
        only_a = sorted(set(ka) - set(kb))
        only_b = sorted(set(kb) - set(ka))
        parts = []
        if only_a:
            parts.append(f"only '{st.a.dotted}' has {', '.join(_rel(r) for r in only_a)}")
        if only_b:
            parts.append(f"only '{st.b.dotted}' has {', '.join(_rel(r) for r in only_b)}")
        raise FlattenError("F407", f"'{st.a.dotted}' and '{st.b.dotted}' cannot be connected: "
                                   "they have different variables", st.span,
                           hint="; ".join(parts))
    pairs = []
    for rel, p in ka.items():
        q = kb[rel]
        if p.flow != q.flow or p.stream != q.stream:
            kind = "flow" if p.flow else ("stream" if p.stream else "potential")
            other = "flow" if q.flow else ("stream" if q.stream else "potential")
            raise FlattenError("F407", f"'{p.var}' is a {kind} variable but '{q.var}' is a "
                                       f"{other} variable", st.span,
                               hint="flow variables connect only to flow variables")
        if p.var == q.var and sa == sb:
            continue
        pairs.append(((p, sa), (q, sb)))
    by_rel = {n.rel: n for n in nodes_b}
    node_pairs = []
    for n in nodes_a:
        m = by_rel.get(n.rel)
        if m is None or m.constraint.full_name != n.constraint.full_name:
            raise FlattenError(
                "F420", f"'{n.name}' and '{m.name if m else st.b.dotted + n.rel}' cannot be "
                        f"connected: they are not of the same overdetermined type", st.span,
                hint="the overdetermined records of connected connectors must have the same "
                     "type (spec 9.4.1)")
        if n.name != m.name:
            node_pairs.append((n, m))
    return pairs, node_pairs, tuple(_end_name(v) for v in (va, vb) if _end_name(v))


def _end_name(v) -> str | None:
    """The flat name of a connected connector (for `cardinality`)."""
    if isinstance(v, InstRef):
        return v.path
    return v.name if isinstance(v, F.Var) else None


def _rel(r: str) -> str:
    return repr(r.lstrip(".")) if r else "a value"


def _shape(v) -> tuple[int, ...]:
    return v.shape if isinstance(v, ArrayVal) else ()


def _shape_text(shape) -> str:
    return "[" + ", ".join(map(str, shape)) + "]" if shape else "scalar"


def _connector_or_inside(comp) -> bool:
    c = comp
    while c is not None:
        if c.is_connector:
            return True
        c = c.owner.owner
    return False


def _is_connector_value(v, leaves) -> bool:
    """A connector, or an element of one (a component of a model is not)."""
    if isinstance(v, ArrayVal):
        return all(_is_connector_value(x, leaves) for x in v.items)
    if isinstance(v, InstRef):
        return _connector_or_inside(v.comp)
    if isinstance(v, F.Var):
        entry = leaves.get(v.name)
        return entry is not None and _connector_or_inside(entry[0])
    return False


def _primitives(v, rel: str, lw: Lowering, node: str | None = None) -> list[_Primitive]:
    if isinstance(v, ArrayVal):
        out = []
        for i, item in enumerate(v.items, 1):
            out.extend(_primitives(item, f"{rel}[{i}]", lw, node))
        return out
    if isinstance(v, F.Var):
        comp, _ = lw.ev.leaves[v.name]
        if comp.prefix.variability in (A.Variability.PARAMETER, A.Variability.CONSTANT):
            return []
        return [_Primitive(rel, v.name, comp.prefix.connector is A.Connector.FLOW,
                           comp.prefix.connector is A.Connector.STREAM, comp.causality, node)]
    if isinstance(v, InstRef):
        inst = v.instance
        if node is None and equality_constraint(inst) is not None:
            node = rel
        out = []
        for el in inst.component_elements():
            comp = inst.component(el.name)
            if not comp.enabled or el.clause.type_prefix.variability in (
                    A.Variability.PARAMETER, A.Variability.CONSTANT):
                continue
            for idx in (comp.indices() if comp.dims else [()]):
                sub = N.element(f"{rel}.{el.name}", idx)
                out.extend(_primitives(lw.leaf(comp, idx, comp.span), sub, lw, node))
        return out
    return []


def _nodes(v, rel: str, lw: Lowering) -> list[_Node]:
    """The instances of overdetermined records in the connector value `v`."""
    if isinstance(v, ArrayVal):
        return [n for i, item in enumerate(v.items, 1) for n in _nodes(item, f"{rel}[{i}]", lw)]
    if not isinstance(v, InstRef):
        return []
    inst = v.instance
    constraint = equality_constraint(inst)
    if constraint is not None:
        return [_Node(rel, v.path, v, constraint)]
    out = []
    for el in inst.component_elements():
        comp = inst.component(el.name)
        if comp.is_builtin or not comp.enabled or el.clause.type_prefix.variability in (
                A.Variability.PARAMETER, A.Variability.CONSTANT):
            continue
        for idx in (comp.indices() if comp.dims else [()]):
            out.extend(_nodes(lw.leaf(comp, idx, comp.span), N.element(f"{rel}.{el.name}", idx),
                              lw))
    return out


def equality_constraint(inst) -> ClassRef | None:
    """The `equalityConstraint` function of an overdetermined record instance (spec
    9.4.1), or None for any other class instance."""
    if inst.definition.restriction not in (A.Restriction.RECORD, A.Restriction.OPERATOR_RECORD):
        return None
    el = inst.element("equalityConstraint")
    return el.ref() if isinstance(el, ClassElement) else None
