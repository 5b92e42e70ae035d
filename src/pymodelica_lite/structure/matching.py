"""Maximum bipartite matching of equations to variables, and its structural diagnosis.

Consumes an `IncidenceGraph` (optionally restricted to some variables) and produces a
`Matching`; `diagnose` turns a maximum matching into the over- and under-determined parts of
the Dulmage–Mendelsohn decomposition as `Subsystem`s of sorted indices, which the caller names
(S501: too many / too few equations, with the user's names and spans).

The matching is Hopcroft & Karp (1973), "An n^5/2 algorithm for maximum matchings in
bipartite graphs": breadth-first layering from the free equations, then vertex-disjoint
shortest augmenting paths by a depth-first search with an explicit stack — never recursion
(networkx's recursive `hopcroft_karp_matching` overflowed at 1e4 equations, see
notes/casadi-3.8.md). A greedy pass in index order seeds it. Every loop runs in index order
over sorted adjacency, so the result is a function of the graph alone.
"""

from __future__ import annotations

from collections.abc import Collection

from ..diagnostics import InternalError
from .graph import IncidenceGraph, Matching, Subsystem

__all__ = ["match", "diagnose"]


def match(graph: IncidenceGraph, *, allowed_vars: Collection[int] | None = None) -> Matching:
    """A maximum matching of equations to variables (Hopcroft–Karp, iterative).

    With `allowed_vars`, only those variables may be matched (the others are known, e.g.
    states, or not yet of interest, e.g. lower derivatives); the rest stay unmatched.
    Deterministic: ties go to the smallest equation and variable index.
    """
    adj = _adjacency(graph, allowed_vars)
    var_of_eq: list[int | None] = [None] * graph.n_eqs
    eq_of_var: list[int | None] = [None] * graph.n_vars
    _greedy(adj, var_of_eq, eq_of_var)
    while True:
        dist, limit = _layers(adj, var_of_eq, eq_of_var)
        if limit is None:
            break
        _augment_shortest(adj, dist, limit, var_of_eq, eq_of_var)
    return Matching(var_of_eq=tuple(var_of_eq), eq_of_var=tuple(eq_of_var))


def diagnose(
    graph: IncidenceGraph,
    matching: Matching,
    *,
    allowed_vars: Collection[int] | None = None,
) -> tuple[Subsystem, Subsystem]:
    """The over- and under-determined parts of a maximum `matching` (Dulmage & Mendelsohn
    1958, "Coverings of bipartite graphs"): `(over, under)`.

    `over` holds the equations and variables reachable by alternating paths (equation →
    any of its variables → that variable's equation) from the unmatched equations: more
    equations than variables. `under` holds those reachable from the unmatched variables
    (variable → any equation containing it → that equation's variable): more variables
    than equations. Both are empty for a perfect matching. Pass the same `allowed_vars` as
    to `match`. A matching that is not maximum is a caller bug (`InternalError`).
    """
    adj = _adjacency(graph, allowed_vars)
    _check_consistent(matching, graph)
    var_adj: list[list[int]] = [[] for _ in range(graph.n_vars)]
    for i, vs in enumerate(adj):
        for j in vs:
            var_adj[j].append(i)
    allowed = _mask(graph.n_vars, allowed_vars)
    free_eqs = [i for i, j in enumerate(matching.var_of_eq) if j is None]
    free_vars = [j for j, i in enumerate(matching.eq_of_var) if i is None and allowed[j]]
    over = _alternating(free_eqs, adj, matching.eq_of_var, graph.n_eqs, graph.n_vars)
    under_vars, under_eqs = _alternating(
        free_vars, var_adj, matching.var_of_eq, graph.n_vars, graph.n_eqs
    )
    return Subsystem(eqs=over[0], vars=over[1]), Subsystem(eqs=under_eqs, vars=under_vars)


# ---------------------------------------------------------------------------------------


def _mask(n_vars: int, allowed_vars: Collection[int] | None) -> list[bool]:
    if allowed_vars is None:
        return [True] * n_vars
    mask = [False] * n_vars
    for j in allowed_vars:
        mask[j] = True
    return mask


def _adjacency(graph: IncidenceGraph, allowed_vars: Collection[int] | None) -> list[list[int]]:
    """Sorted, duplicate-free, allowed variables of each equation."""
    n = graph.n_vars
    mask = None if allowed_vars is None else _mask(n, allowed_vars)
    adj = []
    for i, vs in enumerate(graph.eq_vars):
        row = sorted(set(vs))
        if row and (row[0] < 0 or row[-1] >= n):
            raise InternalError(f"equation {i} refers to a variable outside 0..{n - 1}")
        if mask is not None:
            row = [j for j in row if mask[j]]
        adj.append(row)
    return adj


def _greedy(adj: list[list[int]], var_of_eq: list, eq_of_var: list) -> None:
    """Cheap initial assignment: each equation takes its first free variable."""
    for i, vs in enumerate(adj):
        for j in vs:
            if eq_of_var[j] is None:
                eq_of_var[j] = i
                var_of_eq[i] = j
                break


def _layers(adj: list[list[int]], var_of_eq: list, eq_of_var: list) -> tuple[list[int], int | None]:
    """Breadth-first layers of equations from the free ones (layer 0) along alternating
    paths; `limit` is the layer just past the shortest augmenting path (None: no path, the
    matching is maximum)."""
    inf = len(adj) + 1
    dist = [inf] * len(adj)
    queue = [i for i, j in enumerate(var_of_eq) if j is None and adj[i]]
    for i in queue:
        dist[i] = 0
    limit = None
    head = 0
    while head < len(queue):
        i = queue[head]
        head += 1
        d = dist[i]
        if limit is not None and d >= limit:
            break
        for j in adj[i]:
            k = eq_of_var[j]
            if k is None:
                if limit is None:
                    limit = d + 1
            elif dist[k] == inf:
                dist[k] = d + 1
                queue.append(k)
    return dist, limit


def _augment_shortest(adj, dist, limit, var_of_eq, eq_of_var) -> None:
    """One Hopcroft–Karp phase: from each free equation in index order, a depth-first search
    along the layers (explicit stack, per-equation edge pointers so that every edge is tried
    once per phase) and augmentation along the path found. Dead ends leave the layering."""
    dead = len(adj) + 1
    ptr = [0] * len(adj)
    for root in range(len(adj)):
        if var_of_eq[root] is not None or dist[root] != 0:
            continue
        eqs, path = [root], []  # path[t] links eqs[t] to eqs[t+1] (or is the free end)
        while eqs:
            i = eqs[-1]
            j = _next_layer_var(adj[i], ptr, i, dist, limit, eq_of_var)
            if j is None:
                dist[i] = dead
                eqs.pop()
                if path:
                    path.pop()
                continue
            path.append(j)
            k = eq_of_var[j]
            if k is None:  # free variable: flip the path
                for e, v in zip(eqs, path):
                    var_of_eq[e] = v
                    eq_of_var[v] = e
                break
            eqs.append(k)


def _next_layer_var(vs, ptr, i, dist, limit, eq_of_var) -> int | None:
    """The next variable of equation i leading one layer deeper (or to a free variable at
    the last layer), advancing i's edge pointer."""
    p, di = ptr[i], dist[i]
    while p < len(vs):
        j = vs[p]
        p += 1
        k = eq_of_var[j]
        if (k is None and di + 1 == limit) or (k is not None and dist[k] == di + 1):
            ptr[i] = p
            return j
    ptr[i] = p
    return None


def _check_consistent(matching: Matching, graph: IncidenceGraph) -> None:
    if len(matching.var_of_eq) != graph.n_eqs or len(matching.eq_of_var) != graph.n_vars:
        raise InternalError("matching and graph differ in size")
    for i, j in enumerate(matching.var_of_eq):
        if j is not None and matching.eq_of_var[j] != i:
            raise InternalError(f"matching is inconsistent at equation {i}")


def _alternating(starts, adj, mate, n_from, n_to) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """Vertices reachable from `starts` (one side) by alternating paths: any edge out, the
    matching edge back. Returns (sorted from-side, sorted to-side)."""
    seen_from = [False] * n_from
    seen_to = [False] * n_to
    stack = list(starts)
    for s in stack:
        seen_from[s] = True
    while stack:
        a = stack.pop()
        for b in adj[a]:
            if seen_to[b]:
                continue
            seen_to[b] = True
            c = mate[b]
            if c is None:
                raise InternalError("diagnose needs a maximum matching (augmenting path left)")
            if not seen_from[c]:
                seen_from[c] = True
                stack.append(c)
    return (
        tuple(a for a in range(n_from) if seen_from[a]),
        tuple(b for b in range(n_to) if seen_to[b]),
    )
