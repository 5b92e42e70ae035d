"""Explicit form of a DAE: solve `0 = F(x, w)` for `w = (xd, z)` by BLT when every block
is one equation affine in its variable (the reduced system is then an ODE, integrated
with CVODES instead of IDAS, as issue 4 asks).

Consumes a `DaeSystem`; produces SX expressions of `w` in terms of `(x, p, c, t)`, or None
when a block is an algebraic loop or nonlinear in its variable. Uses the structure
passes (`match`, `sort_blt`) on the sparsity of dF/dw, and CasADi's `substitute_inplace`
to resolve the chain of definitions without quadratic substitution.
"""

from __future__ import annotations

import casadi as ca

from ..structure.blt import sort_blt
from ..structure.graph import IncidenceGraph
from ..structure.matching import match
from .dae import DaeSystem

_MAX_LINEAR_BLOCK = 12  # larger linear loops stay with IDAS (a dense symbolic solve grows fast)


def blt_blocks(jac: ca.SX) -> list | None:
    """The BLT blocks of a square system from the sparsity of its Jacobian `jac`
    (equations by rows, unknowns by columns), or None when it is structurally singular."""
    n = jac.shape[1]
    sp = jac.sparsity()
    rows: list[list[int]] = [[] for _ in range(jac.shape[0])]
    colind, row = sp.colind(), sp.row()
    for j in range(n):
        for k in range(colind[j], colind[j + 1]):
            rows[row[k]].append(j)
    graph = IncidenceGraph(tuple(tuple(sorted(r)) for r in rows), n, tuple([None] * n))
    m = match(graph)
    if any(v is None for v in m.var_of_eq):
        return None
    return sort_blt(graph, m)


def explicit_solution(d: DaeSystem) -> ca.SX | None:
    w = ca.vertcat(d.xd_sym, d.z_sym)
    n = w.shape[0]
    F = d.residual
    if n == 0 or F.shape[0] != n:
        return None
    jac = ca.jacobian(F, w)
    blocks = blt_blocks(jac)
    if blocks is None:
        return None
    if any(len(b.eqs) > _MAX_LINEAR_BLOCK for b in blocks):
        return None
    if all(len(b.eqs) == 1 for b in blocks) and not ca.depends_on(jac, w):
        sol = _affine_triangular(F, w, jac, blocks)
        if sol is not None:
            return sol
    order: list[int] = []
    defs: list[ca.SX] = []
    for b in blocks:
        if len(b.eqs) == 1:
            i, j = b.eqs[0], b.vars[0]
            a = jac[i, j]
            if ca.depends_on(a, w[j]):
                return None  # nonlinear in its own variable: needs a Newton solve
            r0 = ca.substitute(F[i], w[j], ca.SX(0))
            order.append(j)
            defs.append(-r0 / a)
            continue
        # a small linear algebraic loop: solve it symbolically (Dymola's "linear systems")
        eqs, vs = list(b.eqs), list(b.vars)
        wb = ca.vertcat(*[w[j] for j in vs])
        fb = ca.vertcat(*[F[i] for i in eqs])
        jb = ca.jacobian(fb, wb)
        if ca.depends_on(jb, wb):
            return None  # a nonlinear loop: IDAS solves it with Newton iterations
        r0 = ca.substitute(fb, wb, ca.DM.zeros(len(vs)))
        sol = -ca.solve(jb, r0)
        for k, j in enumerate(vs):
            order.append(j)
            defs.append(sol[k])
    v = [w[j] for j in order]
    vdef, _ = ca.substitute_inplace(v, defs, [], False)
    out: list[ca.SX | None] = [None] * n
    for j, e in zip(order, vdef):
        out[j] = e
    return ca.vertcat(*out)


def _affine_triangular(F: ca.SX, w: ca.SX, jac: ca.SX, blocks) -> ca.SX:
    """The explicit solution when F is affine in w (dF/dw does not depend on w) and the
    BLT blocks are single equations, built with vector operations instead of one
    substitution per equation: with the matched pairs (i_k, j_k) in BLT order,
    w_j = -(F(0)_i + sum over the other columns of dF/dw[i, :] w) / dF/dw[i, j]."""
    n = w.shape[0]
    eqs = [b.eqs[0] for b in blocks]
    var = [b.vars[0] for b in blocks]
    r0 = ca.substitute(F, w, ca.DM.zeros(n))  # exact: F is affine in all of w
    # rows of the Jacobian in BLT order, so that the pivot of block k is entry (k, var[k])
    jp = jac[eqs, :]
    sp = jp.sparsity()
    rows, cols = sp.get_triplet()
    pivot = [k for k, (r, c) in enumerate(zip(rows, cols)) if c == var[r]]
    if len(pivot) != n:
        return None  # cannot happen for a perfect matching; stay on the safe side
    keep = [k for k, (r, c) in enumerate(zip(rows, cols)) if c != var[r]]
    diag = jp.nz[sorted(pivot, key=lambda k: rows[k])]  # the pivot of row k, k = 0..n-1
    # the other entries, in the same (column-major) order as the new pattern's nonzeros
    off = ca.SX(ca.Sparsity.triplet(n, n, [rows[k] for k in keep], [cols[k] for k in keep]),
                jp.nz[keep] if keep else ca.SX(0, 1))
    # dense: a definition that is a structural zero (a constant gain of 0) must keep its
    # place in the chain (substitute_inplace wants the pattern of w)
    defs = ca.densify(-(r0[eqs] + ca.mtimes(off, w)) / diag)
    # resolve the chain of definitions in BLT order (one vector: definitions in order)
    vdef, _ = ca.substitute_inplace([w[var]], [defs], [], False)
    inverse = [0] * n
    for k, j in enumerate(var):
        inverse[j] = k
    return vdef[0][inverse]
