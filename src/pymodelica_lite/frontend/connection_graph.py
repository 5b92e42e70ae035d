"""Virtual connection graphs of overdetermined connectors (spec 9.4): nodes and edges ->
spanning trees, the selected roots, and the connect edges broken by `equalityConstraint`.

Consumes the graph's nodes (the flat names of the instances of overdetermined records or
types inside connectors, `rev.frame_a.R`), its optional edges (one per pair of such
instances joined by a `connect`), and the `Connections.branch/root/potentialRoot`
statements; produces a frozen `SpanningForest`. Pure graph work on names: no lowering.

The construction (spec 9.4.2): the required edges (`Connections.branch`) must all be in
the trees, so the nodes they join are first merged (a loop of required edges alone cannot
be broken: F420). Each part of the merged graph has its definite roots (`Connections.root`;
two of them merged by required edges cannot be separated: F420); a part without any
selects the potential root of lowest priority (the first declared among equals); a part
with neither is F420. Trees then grow from all roots of a part at once, breadth first, in
the order the connects were written, so that every node hangs on its nearest root; every
optional edge left out is broken.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field, replace

import networkx as nx

from ..diagnostics import Note, Span
from ..errors import FlattenError
from ..flat import ir as F
from ..flat.rewrite import Rewriter
from .values import InstRef

BRANCH, ROOT, POTENTIAL_ROOT = "branch", "root", "potentialRoot"


@dataclass(frozen=True, slots=True)
class GraphStatement:
    """`Connections.branch(a, b)`, `Connections.root(a)` or
    `Connections.potentialRoot(a, priority)`, with its node names."""

    kind: str
    nodes: tuple[str, ...]
    span: Span
    priority: int = 0


@dataclass(frozen=True, slots=True)
class OptionalEdge:
    """A connect between two overdetermined instances: the two node names, the span of
    the connect, and its position among the connects (its identity)."""

    a: str
    b: str
    index: int
    span: Span


@dataclass(frozen=True, slots=True)
class SpanningForest:
    """The result of the construction: the selected roots, the indices of the broken
    optional edges, each node's distance from its root, and the second nodes of the
    branches each node starts (for `Connections.rooted`)."""

    roots: frozenset[str] = frozenset()
    broken: frozenset[int] = frozenset()
    depth: dict[str, int] = field(default_factory=dict)
    branches_from: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def is_root(self, node: str) -> bool:
        """`Connections.isRoot(node)`."""
        return node in self.roots

    def rooted(self, node: str, span: Span | None) -> bool:
        """`Connections.rooted(node)`: whether `node` is closer to the root than the other
        node of the one branch it starts (spec 9.4.1)."""
        others = self.branches_from.get(node, ())
        if len(others) != 1:
            raise FlattenError(
                "F420", f"Connections.rooted({node}) needs exactly one "
                        f"Connections.branch({node}, ...), with '{node}' as its first argument; "
                        f"there {'is' if len(others) == 1 else 'are'} {len(others)}", span,
                hint="rooted tells which side of a branch is nearer the root: declare the "
                     "branch in the same model")
        other = others[0]
        if node not in self.depth or other not in self.depth:
            return True  # a node no tree reaches is not simulated (F420 was raised before)
        return self.depth[node] < self.depth[other]


def span_forest(nodes: list[str], edges: list[OptionalEdge],
                statements: list[GraphStatement]) -> SpanningForest:
    """The spanning trees of the virtual connection graph (see the module docstring).
    `nodes` in flattening order (it decides ties)."""
    order = {n: i for i, n in enumerate(nodes)}
    for st in statements:
        for n in st.nodes:
            order.setdefault(n, len(order))
    for e in edges:
        order.setdefault(e.a, len(order))
        order.setdefault(e.b, len(order))
    if not statements and not edges:
        return SpanningForest()
    merged = _merge_required(order, statements)
    part_of = {n: merged.find(n) for n in order}
    parts = nx.MultiGraph()
    parts.add_nodes_from(sorted(set(part_of.values()), key=order.__getitem__))
    for e in edges:
        parts.add_edge(part_of[e.a], part_of[e.b], key=e.index)
    roots = _select_roots(parts, part_of, order, statements, edges)
    tree_edges = _grow(parts, roots, part_of, order, edges)
    broken = frozenset(e.index for e in edges if e.index not in tree_edges)
    depth = _depths(roots, statements, [e for e in edges if e.index in tree_edges], order)
    branches: dict[str, list[str]] = {}
    for st in statements:
        if st.kind == BRANCH:
            branches.setdefault(st.nodes[0], []).append(st.nodes[1])
    return SpanningForest(frozenset(roots), broken, depth,
                          {k: tuple(v) for k, v in branches.items()})


class _Merged:
    """Union-find over node names, the part's representative being its earliest node."""

    def __init__(self, order: dict[str, int]) -> None:
        self.order = order
        self.parent: dict[str, str] = {}

    def find(self, n: str) -> str:
        root = n
        while self.parent.get(root, root) != root:
            root = self.parent[root]
        while n != root:
            self.parent[n], n = root, self.parent.get(n, n)
        return root

    def union(self, a: str, b: str) -> bool:
        ra, rb = self.find(a), self.find(b)
        if ra == rb:
            return False
        if self.order[rb] < self.order[ra]:
            ra, rb = rb, ra
        self.parent[rb] = ra
        return True


def _merge_required(order: dict[str, int], statements: list[GraphStatement]) -> _Merged:
    merged = _Merged(order)
    for st in statements:
        if st.kind == BRANCH and not merged.union(*st.nodes):
            a, b = st.nodes
            raise FlattenError(
                "F420", f"Connections.branch({a}, {b}) closes a loop of branches: '{a}' and "
                        f"'{b}' are already joined by other Connections.branch statements", st.span,
                hint="a loop of the virtual connection graph must contain a connect "
                     "equation, which is broken by the equalityConstraint function; a loop "
                     "of branches alone cannot be broken")
    return merged


def _select_roots(parts: nx.MultiGraph, part_of: dict[str, str], order: dict[str, int],
                  statements: list[GraphStatement], edges: list[OptionalEdge]) -> set[str]:
    definite: dict[str, GraphStatement] = {}
    potential: dict[str, list[tuple[int, int, str]]] = {}
    for st in statements:
        node = st.nodes[0] if st.kind != BRANCH else None
        if st.kind == ROOT:
            other = definite.get(part_of[node])
            if other is not None and other.nodes[0] != node:
                raise FlattenError(
                    "F420", f"'{other.nodes[0]}' and '{node}' are both definite roots "
                            f"(Connections.root) and are joined by Connections.branch "
                            f"statements only, so no spanning tree can separate them", st.span,
                    hint="two roots may share a graph only where a connect equation between "
                         "them can be broken; one of them should be a potential root",
                    notes=[Note(f"the root '{other.nodes[0]}' is declared here", other.span)])
            definite[part_of[node]] = st
        elif st.kind == POTENTIAL_ROOT:
            potential.setdefault(part_of[node], []).append((st.priority, order[node], node))
    roots: set[str] = set()
    for component in nx.connected_components(parts):
        members = sorted(component, key=order.__getitem__)
        found = [definite[p].nodes[0] for p in members if p in definite]
        if found:
            roots.update(found)
            continue
        candidates = sorted(c for p in members for c in potential.get(p, ()))
        if not candidates:
            names = sorted((n for n, p in part_of.items() if p in component),
                           key=order.__getitem__)
            raise FlattenError(
                "F420", f"the virtual connection graph of {_list(names)} has no root: none of "
                        f"them is declared with Connections.root or Connections.potentialRoot",
                _first_span(statements, edges, names),
                hint="every part of the graph needs a root, e.g. a World, Fixed or Body "
                     "component connected to it (spec 9.4.2)")
        roots.add(candidates[0][2])
    return roots


def _grow(parts: nx.MultiGraph, roots: set[str], part_of: dict[str, str],
          order: dict[str, int], edges: list[OptionalEdge]) -> set[int]:
    """The optional edges of the trees grown breadth first from all roots together."""
    by_part: dict[str, list[OptionalEdge]] = {}
    for e in sorted(edges, key=lambda e: e.index):
        by_part.setdefault(part_of[e.a], []).append(e)
        by_part.setdefault(part_of[e.b], []).append(e)
    start = sorted({part_of[r] for r in roots}, key=order.__getitem__)
    reached = set(start)
    queue = deque(start)
    used: set[int] = set()
    while queue:
        p = queue.popleft()
        for e in by_part.get(p, ()):
            q = part_of[e.b] if part_of[e.a] == p else part_of[e.a]
            if q not in reached:
                reached.add(q)
                used.add(e.index)
                queue.append(q)
    return used


def _depths(roots: set[str], statements: list[GraphStatement], tree: list[OptionalEdge],
            order: dict[str, int]) -> dict[str, int]:
    g = nx.Graph()
    g.add_nodes_from(sorted(order, key=order.__getitem__))
    for st in statements:
        if st.kind == BRANCH:
            g.add_edge(*st.nodes)
    for e in tree:
        g.add_edge(e.a, e.b)
    depth: dict[str, int] = {}
    for r in sorted(roots, key=order.__getitem__):
        depth.update(nx.single_source_shortest_path_length(g, r))
    return depth


def _list(names: list[str]) -> str:
    shown = ", ".join(f"'{n}'" for n in names[:4])
    return shown + (f" and {len(names) - 4} more" if len(names) > 4 else "")


def _first_span(statements: list[GraphStatement], edges: list[OptionalEdge],
                names: list[str]) -> Span | None:
    """Where the first of `names` is used: a Connections statement, else a connect."""
    wanted = set(names)
    found = next((st.span for st in statements if wanted & set(st.nodes)), None)
    return found or next((e.span for e in edges if {e.a, e.b} & wanted), None)


# ---------------------------------------------------------------------------------------
# The graph's queries in equations: Connections.isRoot and Connections.rooted

IS_ROOT, ROOTED, CARDINALITY = "Connections.isRoot", "Connections.rooted", "cardinality"
QUERIES = frozenset({IS_ROOT, ROOTED, CARDINALITY})


def query(kind: str, node: str) -> F.Call:
    """The placeholder of `Connections.isRoot(node)` or `Connections.rooted(node)` in a
    flat expression, until the spanning trees are known (`resolve_queries`)."""
    return F.Call(kind, (F.Lit(node),))


def has_query(e) -> bool:
    """Whether the flat expression `e` asks the graph (contains a placeholder)."""
    match e:
        case F.Call(func=f, args=args):
            return f in QUERIES or any(has_query(a) for a in args)
        case F.Unary(operand=a):
            return has_query(a)
        case F.Binary(left=a, right=b):
            return has_query(a) or has_query(b)
        case F.IfExp(condition=c, then=t, else_=f):
            return has_query(c) or has_query(t) or has_query(f)
        case F.ArrayLit(elements=els):
            return any(has_query(x) for x in els)
    return False


class _Answers(Rewriter):
    def __init__(self, forest: SpanningForest, spans: dict[str, Span],
                 cardinality: dict[str, int]) -> None:
        self.forest = forest
        self.spans = spans
        self.cardinality = cardinality

    def leaf(self, e: F.Expr) -> F.Expr | None:
        if isinstance(e, F.Call) and e.func in QUERIES:
            node = e.args[0].value
            if e.func == CARDINALITY:
                return F.Lit(self.cardinality.get(node, 0))
            if e.func == IS_ROOT:
                return F.Lit(self.forest.is_root(node))
            return F.Lit(self.forest.rooted(node, self.spans.get(node)))
        return None


def resolve_queries(equations: list, forest: SpanningForest, spans: dict[str, Span],
                    cardinality: dict[str, int], is_parameter, fold) -> list:
    """`equations` with every graph query answered (and each `cardinality(c)`, from the
    number of connects of each connector), and the if-equations whose conditions asked
    resolved like parameter if-equations (spec 8.3.4): `is_parameter(cond)` says whether
    a condition can be evaluated now, `fold(cond, span)` evaluates it."""
    answers = _Answers(forest, spans, cardinality)
    out = []
    for eq in equations:
        out.extend(_resolve(eq, answers, is_parameter, fold))
    return out


def answer_elsewhere(variables: list, algorithms: list, forest: SpanningForest,
                     spans: dict[str, Span], cardinality: dict[str, int]) -> tuple[list, list]:
    """The variables (their bindings) and algorithms with every query answered."""
    answers = _Answers(forest, spans, cardinality)
    return ([replace(v, binding=answers.expr(v.binding)) if v.binding is not None
             and has_query(v.binding) else v for v in variables],
            [answers.algorithm(a) for a in algorithms])


def _resolve(eq, answers: _Answers, is_parameter, fold) -> list:
    if isinstance(eq, F.FlatIfEquation) and any(has_query(c) for c, _ in eq.branches):
        conds = [answers.expr(c) for c, _ in eq.branches]
        if all(is_parameter(c) for c in conds):
            for c, (_, body) in zip(conds, eq.branches):
                if fold(c, eq.span):
                    return [x for b in body for x in _resolve(b, answers, is_parameter, fold)]
            return [x for b in eq.else_body for x in _resolve(b, answers, is_parameter, fold)]
    if isinstance(eq, F.FlatIfEquation):
        return [replace(eq, branches=tuple(
            (answers.expr(c), tuple(x for b in body
                                    for x in _resolve(b, answers, is_parameter, fold)))
            for c, body in eq.branches), else_body=tuple(
            x for b in eq.else_body for x in _resolve(b, answers, is_parameter, fold)))]
    return [answers.equation(eq)]


def node_name(value, span: Span | None) -> str:
    """The node of the graph that the lowered argument of a `Connections.*` operator is:
    a record instance (`InstRef`) or a variable of an overdetermined type, by flat name."""
    if isinstance(value, InstRef):
        return value.path
    if isinstance(value, F.Var):
        return value.name
    raise FlattenError("F420", "the argument of a Connections operator must be an "
                               "overdetermined record or type in a connector (such as "
                               "frame_a.R)", span)
