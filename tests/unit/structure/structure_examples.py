"""Hand-built incidence graphs for the structure-pass tests (no front end involved).

`GraphBuilder` names variables and equations so that tests read like the model; the graph
itself is plain integers. The examples are the classic ones: a 3-equation chain, the
Cartesian pendulum (index 3), two inertias joined by an ideal gear, point masses rigidly
attached to one frame, and scalable chains for the timing tests.
"""

from __future__ import annotations

from pymodelica_lite.structure import IncidenceGraph, StateSelect


class GraphBuilder:
    """Variables by name (`der(x)` through `der`), equations as lists of variables."""

    def __init__(self) -> None:
        self.names: list[str] = []
        self.index: dict[str, int] = {}
        self.to_der: dict[int, int] = {}
        self.eqs: list[tuple[int, ...]] = []
        self.eq_names: list[str] = []
        self.prio: dict[int, int] = {}

    def var(self, name: str, state_select: StateSelect = StateSelect.DEFAULT) -> int:
        j = len(self.names)
        self.names.append(name)
        self.index[name] = j
        if state_select != StateSelect.DEFAULT:
            self.prio[j] = int(state_select)
        return j

    def der(self, j: int) -> int:
        k = self.var(f"der({self.names[j]})")
        self.to_der[j] = k
        return k

    def eq(self, name: str, *vars: int) -> int:
        self.eqs.append(tuple(vars))
        self.eq_names.append(name)
        return len(self.eqs) - 1

    def graph(self) -> IncidenceGraph:
        n = len(self.names)
        prio = tuple(self.prio.get(j, int(StateSelect.DEFAULT)) for j in range(n))
        return IncidenceGraph(
            eq_vars=tuple(self.eqs),
            n_vars=n,
            var_to_der=tuple(self.to_der.get(j) for j in range(n)),
            state_priority=prio if self.prio else (),
        )


def pendulum(**state_select: StateSelect) -> GraphBuilder:
    """x' = u, y' = v, u' = λx, v' = λy − g, x² + y² = L² (Cartesian pendulum, index 3)."""
    b = GraphBuilder()
    x, y, u, v = (b.var(n, state_select.get(n, StateSelect.DEFAULT)) for n in "xyuv")
    lam = b.var("lam")
    dx, dy, du, dv = b.der(x), b.der(y), b.der(u), b.der(v)
    b.eq("der(x) = u", dx, u)
    b.eq("der(y) = v", dy, v)
    b.eq("der(u) = lam*x", du, lam, x)
    b.eq("der(v) = lam*y - g", dv, lam, y)
    b.eq("x^2 + y^2 = L^2", x, y)
    return b


def ideal_gear() -> GraphBuilder:
    """Two inertias (double integrators) joined by an ideal gear, driven by a torque:
    J1 w1' = tau_drive - tau_a, J2 w2' = tau_b, phi1 = r phi2, 0 = r tau_a + tau_b."""
    b = GraphBuilder()
    phi1, w1, phi2, w2 = b.var("phi1"), b.var("w1"), b.var("phi2"), b.var("w2")
    tau_a, tau_b = b.var("tau_a"), b.var("tau_b")
    dphi1, dw1, dphi2, dw2 = b.der(phi1), b.der(w1), b.der(phi2), b.der(w2)
    b.eq("der(phi1) = w1", dphi1, w1)
    b.eq("J1*der(w1) = tau_drive - tau_a", dw1, tau_a)
    b.eq("der(phi2) = w2", dphi2, w2)
    b.eq("J2*der(w2) = tau_b", dw2, tau_b)
    b.eq("phi1 = r*phi2", phi1, phi2)
    b.eq("0 = r*tau_a + tau_b", tau_a, tau_b)
    return b


def rigid_masses(n: int = 3) -> GraphBuilder:
    """n point masses rigidly attached to one massless frame (1-D): s_k' = v_k,
    m_k v_k' = f_k + F_k(t), s_k = s_frame + r_k, and the frame's balance sum(f_k) = 0."""
    b = GraphBuilder()
    s = [b.var(f"s{k}") for k in range(n)]
    v = [b.var(f"v{k}") for k in range(n)]
    f = [b.var(f"f{k}") for k in range(n)]
    frame = b.var("s_frame")
    ds = [b.der(j) for j in s]
    dv = [b.der(j) for j in v]
    for k in range(n):
        b.eq(f"der(s{k}) = v{k}", ds[k], v[k])
        b.eq(f"m{k}*der(v{k}) = f{k} + F{k}", dv[k], f[k])
        b.eq(f"s{k} = s_frame + r{k}", s[k], frame)
    b.eq("0 = sum(f)", *f)
    return b


def planar_rigid(n: int = 2) -> GraphBuilder:
    """A hub body (x0, v0, phi, w) and n bodies fixed to it by rods, in one coordinate of
    the plane: x_k = x0 + l_k*c_k with the rod's own c_k = cos(phi), sn_k = sin(phi) (as a
    rod's rotation matrix); each body x_k' = v_k, m v_k' = f_k; the hub phi' = w,
    I w' = sum(l_k*sn_k*f_k) and m0 v0' = -sum(f_k)."""
    b = GraphBuilder()
    x0, v0, phi, w = b.var("x0"), b.var("v0"), b.var("phi"), b.var("w")
    xs = [b.var(f"x{k}") for k in range(1, n + 1)]
    vs = [b.var(f"v{k}") for k in range(1, n + 1)]
    fs = [b.var(f"f{k}") for k in range(1, n + 1)]
    cs = [b.var(f"c{k}") for k in range(1, n + 1)]
    sns = [b.var(f"sn{k}") for k in range(1, n + 1)]
    dx0, dv0, dphi, dw = b.der(x0), b.der(v0), b.der(phi), b.der(w)
    b.eq("der(x0) = v0", dx0, v0)
    b.eq("der(phi) = w", dphi, w)
    b.eq("m0*der(v0) = -sum(f)", dv0, *fs)
    b.eq("I*der(w) = sum(l*sn*f)", dw, *sns, *fs)
    for k in range(n):
        dx, dv = b.der(xs[k]), b.der(vs[k])
        b.eq(f"der(x{k + 1}) = v{k + 1}", dx, vs[k])
        b.eq(f"m*der(v{k + 1}) = f{k + 1}", dv, fs[k])
        b.eq(f"c{k + 1} = cos(phi)", cs[k], phi)
        b.eq(f"sn{k + 1} = sin(phi)", sns[k], phi)
        b.eq(f"x{k + 1} = x0 + l*c{k + 1}", xs[k], x0, cs[k])
    return b


def chain(n: int) -> IncidenceGraph:
    """x0 = 1, x_k = x_{k-1} + 1: n equations, one explicit assignment each."""
    return IncidenceGraph(
        eq_vars=((0,),) + tuple((k - 1, k) for k in range(1, n)),
        n_vars=n,
        var_to_der=(None,) * n,
    )


def ode_chain(n: int) -> IncidenceGraph:
    """x_k' = x_{k-1} - x_k: n states (variables 0..n-1, derivatives n..2n-1), index 0."""
    eqs = tuple((k, n + k) if k == 0 else (k - 1, k, n + k) for k in range(n))
    return IncidenceGraph(eq_vars=eqs, n_vars=2 * n,
                          var_to_der=tuple(range(n, 2 * n)) + (None,) * n)


def index2_chain(m: int) -> IncidenceGraph:
    """Hessenberg index 2: x_k' = f(x_k, z_{k-1}, z_k) for k < m, 0 = x_k + x_{k+1} - c for
    k < m-1. Variables: x_k = k, z_k = m + k (m-1 of them), x_k' = 2m - 1 + k: 3m-1 in all."""
    x = list(range(m))
    z = list(range(m, 2 * m - 1))
    dx = list(range(2 * m - 1, 3 * m - 1))
    eqs = []
    for k in range(m):
        vs = [dx[k], x[k]]
        if k > 0:
            vs.append(z[k - 1])
        if k < m - 1:
            vs.append(z[k])
        eqs.append(tuple(vs))
    eqs += [(x[k], x[k + 1]) for k in range(m - 1)]
    var_to_der = [None] * (3 * m - 1)
    for k in range(m):
        var_to_der[x[k]] = dx[k]
    return IncidenceGraph(eq_vars=tuple(eqs), n_vars=3 * m - 1, var_to_der=tuple(var_to_der))
