"""Integration of a run between events, and the run-time choice of states (R706).

Consumes a `RunState` and the integrators of its variant (`Variant.integrator`); produces
the solution over one window of output points (`window`) or at one time (`state_at`),
with the conditions c held constant, and raises `SimulationError` R706 with a time and the
states' values when the integration fails (`locate_failure` narrows the failure down to
one output interval first). CVODES integrates x' = xd(x) for an ODE after block
solution, else IDAS the semi-explicit form `x' = xd, 0 = F(...)`, in scaled time
`t = t0 + tau*h` so that one integrator serves any window. `switch_states` moves the
run to a better-conditioned choice of states (Mattsson & Söderlind's dummy derivatives
chosen numerically) when the current one degrades.
"""

from __future__ import annotations

import os
import re
import sys

import numpy as np

from ..errors import SimulationError
from .model import call, call_padded
from .simulate import RunState, raise_not_finite

SWITCH_BELOW = 0.5
LOCATE_STEPS = 2000  # steps of one probe when a failure is located (locate_failure)  # consider switching when the current choice's pivot quality is below


def window(st: RunState, t0: float, h: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The states (nx, n) and (xd, z) (nx + nz, n) at the n output points of (t0, t0 + h]
    from the current point."""
    v = st.variant
    f = v.integrator(n, st.options.tolerance, st.options.max_steps, st.idas_step0)
    z0 = np.concatenate([st.xd, st.z])
    x0 = (st.x if v.x_scale is None else st.x / v.x_scale) if v.nx else np.zeros(1)
    par = np.concatenate([st.p, st.c, [t0, h]])
    # through a CasADi function buffer: the results land in numpy arrays directly
    # (converting the DM results cost as much as the integration itself)
    buf, trigger = f.buffer()
    x0 = np.ascontiguousarray(x0, dtype=float)
    par = np.ascontiguousarray(par, dtype=float)
    z0 = np.ascontiguousarray(z0, dtype=float)
    xf = np.zeros(len(x0) * n)
    buf.set_arg(f.index_in("x0"), memoryview(x0))
    buf.set_arg(f.index_in("p"), memoryview(par))
    buf.set_res(f.index_out("xf"), memoryview(xf))
    zf = None
    if v.explicit_w is None:
        zf = np.zeros(len(z0) * n)
        buf.set_arg(f.index_in("z0"), memoryview(z0))
        buf.set_res(f.index_out("zf"), memoryview(zf))
    try:
        with _quiet():
            trigger()
    except RuntimeError as e:
        _integration_failed(st, t0, h, str(e))
    st.stats.integrator_calls += 1
    st.stats.solver = v.solver
    st.window_steps = int(buf.stats().get("nsteps", 0) or 0)
    st.stats.steps += st.window_steps
    xs = xf.reshape(n, -1).T if v.nx else np.zeros((0, n))
    if v.x_scale is not None and v.nx:
        xs = xs * v.x_scale[:, None]  # the integrator's states are x / nominal
    return xs, _algebraics(st, xs, zf, t0, h, n)


def _algebraics(st: RunState, xs: np.ndarray, zf, t0: float, h: float, n: int) -> np.ndarray:
    """(xd, z) at the window's points: from IDAS, or the explicit solution at the states."""
    v = st.variant
    if v.explicit_w is None:
        return zf.reshape(n, -1).T
    ts = t0 + h * np.arange(1, n + 1) / n
    if v.nx + v.nz < 500 or not v.f_w.sparsity_out(0).is_dense():
        return call_padded(v, "algebraics", v.f_w,
                           [xs, np.tile(st.p, (n, 1)).T, np.tile(st.c, (n, 1)).T,
                            ts.reshape(1, -1)], v.nx + v.nz, n)
    # point by point through one function buffer, p and c given once: the mapped call
    # over the window (with p and c repeated at every point) took 1.5-2 times as long,
    # and at 1,000 dampers this evaluation costs as much as the integration
    buf, trigger = v.f_w.buffer()
    x_rows = np.ascontiguousarray(xs.T, dtype=float)
    out = np.empty((n, v.nx + v.nz))
    p = np.ascontiguousarray(st.p, dtype=float)
    c = np.ascontiguousarray(st.c, dtype=float)
    t = np.zeros(1)
    buf.set_arg(1, memoryview(p))
    buf.set_arg(2, memoryview(c))
    buf.set_arg(3, memoryview(t))
    for k in range(n):
        buf.set_arg(0, memoryview(x_rows[k]))
        buf.set_res(0, memoryview(out[k]))
        t[0] = ts[k]
        trigger()
    return out.T


def state_at(st: RunState, t_a: float, x, xd, z, t: float, max_steps: int | None = None):
    """Integrate from (t_a, state) to t with the current conditions: (x, xd, z) at t
    (with at most `max_steps` steps, default the run's)."""
    if t <= t_a:
        return x, xd, z
    v = st.variant
    f = v.integrator(1, st.options.tolerance, max_steps or st.options.max_steps,
                     st.idas_step0)
    par = np.concatenate([st.p, st.c, [t_a, t - t_a]])
    x0 = (x if v.x_scale is None else x / v.x_scale) if v.nx else np.zeros(1)
    try:
        with _quiet():
            if v.explicit_w is not None:
                out = f(x0=x0, p=par)
                xf = _unscaled(v, np.array(out["xf"]).ravel()) if v.nx else np.zeros(0)
                zf = np.array(v.f_w(xf, st.p, st.c, t)).ravel()
            else:
                out = f(x0=x0, z0=np.concatenate([xd, z]), p=par)
                zf = np.array(out["zf"]).ravel()
                xf = _unscaled(v, np.array(out["xf"]).ravel()) if v.nx else np.zeros(0)
    except RuntimeError as e:
        _integration_failed(st, t_a, t - t_a, str(e))
    st.stats.integrator_calls += 1
    return xf, zf[:v.nx], zf[v.nx:]


def _unscaled(v, xf: np.ndarray) -> np.ndarray:
    """The states from the integrator's scaled ones (`Variant.x_scale`)."""
    return xf if v.x_scale is None else xf * v.x_scale


def locate_failure(st: RunState, t_a: float, h: float, err: SimulationError) -> None:
    """Narrow the failure down inside one output interval (bisection on how far the
    integration gets), then raise with that time and the state values there."""
    good, bad = t_a, t_a + h
    x, xd, z = st.x, st.xd, st.z
    # each probe covers half the interval before it: a few thousand steps tell where
    # the step size collapses (with the run's 100,000 a failing probe took 0.3 s, and
    # a finite escape time 8 s to report)
    probe = min(st.options.max_steps, LOCATE_STEPS)
    for _ in range(30):
        mid = 0.5 * (good + bad)
        try:
            x1, xd1, z1 = state_at(st, good, x, xd, z, mid, probe)
        except SimulationError:
            bad = mid
            continue
        if not (np.all(np.isfinite(x1)) and np.all(np.isfinite(z1))):
            bad = mid
            continue
        good, x, xd, z = mid, x1, xd1, z1
        if bad - good <= 1e-9 * max(1.0, abs(bad)):
            break
    d = st.variant.dae
    order = np.argsort(-np.abs(x)) if len(x) else []
    shown = [f"{d.x[i]} = {x[i]:.4g}" for i in list(order)[:6]]
    step = max(bad - good, 0.0)
    largest, span = _largest_value(st, x, xd, z, bad)
    raise SimulationError(
        "R706", f"the integration failed at t = {good:.6g}: {err.reason} "
                f"(the step size fell below {step:.2g} s){largest}", span,
        hint="the solution may grow without bound or the equations become singular "
             "there; the states are " + ", ".join(shown) if shown else
             "the equations may become singular there",
        time=good, variables=[d.x[i] for i in list(order)[:6]])


def _largest_value(st: RunState, x, xd, z, t: float) -> tuple[str, object]:
    """Where the integration stopped: the unknowns recomputed in BLT order at time t
    from the last good point. One that is not finite is R710 (with its equation);
    else the largest in magnitude and its equation, as (text for the message, span)."""
    plan = st.variant.dae_plan()
    if plan is None or not np.all(np.isfinite(x)):
        return "", None
    d = st.variant.dae
    with st.log.capture():
        values = call(plan.explicit, np.concatenate([xd, z]),
                      np.concatenate([x, st.p, st.c, [t]]))
    names = [*d.xd, *d.z]
    bad = [j for j in plan.order if not np.isfinite(values[j])]
    if bad:
        row = d.rows[plan.row_of[bad[0]]]
        raise_not_finite(st, names[bad[0]], values[bad[0]], (row.text, row.span), t,
                         "where the integration stopped")
    if not len(values):
        return "", None
    j = int(np.argmax(np.abs(values)))
    row = d.rows[plan.row_of[j]]
    return (f"; there {names[j]} = {values[j]:.4g}, from the equation '{row.text}'",
            row.span)


def _integration_failed(st: RunState, t0: float, h: float, message: str):
    """Raise R706 for a SUNDIALS failure, at the time its message names (scaled)."""
    detail = message.splitlines()[-1] if message else ""
    t_fail = t0
    # SUNDIALS' own text is the only place that says where it stopped
    mt = re.search(r"t = ([0-9.eE+-]+)", message)
    if mt:
        try:
            t_fail = t0 + float(mt.group(1)) * h
        except ValueError:
            pass
    names = list(st.variant.dae.x[:8])
    words = _solver_words(detail)
    raise SimulationError(
        "R706", f"the integrator failed near t = {t_fail:.6g}: {words}", None,
        hint="the model may be singular or stiff there (check the equations of "
             + ", ".join(names) + "); try a smaller tolerance or output interval",
        time=t_fail, variables=names, reason=words)


_SOLVER_FLAGS = [
    ("TOO_MUCH_WORK", "too many steps: the solution changes very fast there"),
    ("ERR_FAIL", "the error test failed repeatedly: the solution changes very fast or is not "
                 "smooth there"),
    ("ERR_FAILURE", "the error test failed repeatedly: the solution changes very fast or is "
                    "not smooth there"),
    ("RHSFUNC", "the equations could not be evaluated: a value became infinite or not a number"),
    ("RES_ERR", "the equations could not be evaluated: a value became infinite or not a number"),
    ("LSETUP", "the Jacobian became singular"),
    ("LSOLVE", "the Jacobian became singular"),
    ("CONV_FAIL", "the corrector iteration did not converge"),
    ("CONV_FAILURE", "the corrector iteration did not converge"),
    ("LINESEARCH", "the consistent initial values could not be found"),
]


def _solver_words(message: str) -> str:
    """A SUNDIALS failure in words (the message itself names C++ files)."""
    for flag, words in _SOLVER_FLAGS:
        if flag in message:
            return words
    return "the solver stopped"


class _quiet:  # noqa: N801 - a context manager used like a function
    """Silence what SUNDIALS prints on the C level (its messages name scaled window time
    and internal step data; pml reports failures itself, in the model's terms)."""

    def __enter__(self):
        try:
            sys.stdout.flush()
            sys.stderr.flush()
            self.saved = (os.dup(1), os.dup(2))
            self.null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(self.null, 1)
            os.dup2(self.null, 2)
        except (OSError, ValueError, AttributeError):  # no real file descriptors (embedded)
            self.saved = None
        return self

    def __exit__(self, *exc):
        if self.saved is not None:
            os.dup2(self.saved[0], 1)
            os.dup2(self.saved[1], 2)
            for fd in (*self.saved, self.null):
                os.close(fd)
        return False


# ---------------------------------------------------------------------------- state selection


def _graph_values(st: RunState) -> np.ndarray:
    d = st.variant.dae
    return st.model.selector.graph_values(d.graph_names, d.x, d.xd, d.z,
                                          np.concatenate([st.x, st.xd, st.z]))


def switch_states(st: RunState, *, initial: bool = False, force: bool = False) -> bool:
    """Switch to a better-conditioned choice of states where the current one is poor
    (Mattsson & Söderlind's dummy derivatives chosen numerically, block by block); True
    if switched. After initialization (`initial`) every block chooses, the static ones
    (Jacobian entries depending on parameters only) for the whole run; later only the
    dynamic blocks are looked at, and only they are re-chosen when `force`d (after a
    failed integration)."""
    sel = st.model.selector
    if sel is None:
        return False
    vals = _graph_values(st)
    best, count = sel.improve(st.dummies, vals, st.p, st.c, st.t, dynamic_only=not initial,
                              initial=initial, force=force, below=SWITCH_BELOW)
    if count:
        st.stats.selection_jacobians += 1
        st.stats.selection_entries += count
    if best == st.dummies:
        return False
    v = st.model.variant(best)
    if v is None:
        return False
    by_name = dict(zip(st.variant.dae.graph_names, vals))
    d = v.dae
    st.variant, st.dummies = v, best
    st.x = np.array([by_name[n] for n in d.x])
    st.xd = np.array([by_name[n] for n in d.xd])
    st.z = np.array([by_name[n] for n in d.z])
    st.stats.state_switches.append((st.t, d.x))
    return True


def switch_points(st: RunState, xs: np.ndarray, zs: np.ndarray, ts: np.ndarray,
                  stride: int = 1):
    """The points of a window (states xs, (xd, z) zs, times ts) where `switch_states`
    would switch, in order (a generator): a dynamic block's current choice has degraded
    below SWITCH_BELOW and a clearly better one exists. With `stride` > 1 (many output
    points per accepted step of the integrator) the choice is checked at every stride-th
    point and at the last, and only where such a probe finds it degraded are the points
    since the previous probe checked one by one: the first point found is the one a
    check of every point finds, unless the choice degraded and recovered between two
    probes, within about one step of the integrator (whose error control resolves the
    solution no finer). Without it, 10,000 output points of the pendulum cost six times
    500 (issue 9: the check was tied to the output grid)."""
    n = len(ts)
    if stride <= 1 or n <= stride:
        yield from _switch_points(st, xs, zs, ts)
        return
    probe = np.arange(stride - 1, n, stride)
    if probe[-1] != n - 1:
        probe = np.append(probe, n - 1)
    for f in _switch_points(st, xs[:, probe], zs[:, probe], ts[probe]):
        lo, hi = (int(probe[f - 1]) + 1 if f else 0), int(probe[f]) + 1
        for i in _switch_points(st, xs[:, lo:hi], zs[:, lo:hi], ts[lo:hi]):
            yield lo + int(i)


def _switch_points(st: RunState, xs: np.ndarray, zs: np.ndarray,
                   ts: np.ndarray) -> np.ndarray:
    """`switch_points` at every point given: one mapped evaluation of the dynamic blocks'
    Jacobian entries over all the points, the pivoting vectorized: no Python loop over
    them."""
    sel = st.model.selector
    d = st.variant.dae
    n = len(ts)
    vals = sel.graph_values(d.graph_names, d.x, d.xd, d.z, np.vstack([xs, zs]))
    st.stats.selection_jacobians += n
    st.stats.selection_entries += n * len(sel.nz_dynamic)
    return sel.wanted(st.dummies, vals, st.p, st.c, ts, SWITCH_BELOW)
