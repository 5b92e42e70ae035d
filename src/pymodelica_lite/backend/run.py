"""The run driver: `CompiledModel` + `SimOptions` -> `SimResult`, as a list of phases.

initialize -> integrate window by window over the output grid (events handled between
windows, the states switched where their choice degrades) -> finish (`when terminal()`)
-> the output matrix. Each phase is a function of one `RunState` (`backend.simulate`);
this module holds the loop over the windows and builds the result.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import replace

import casadi as ca
import numpy as np

from ..diagnostics import Note
from ..errors import SimulationError, SimulationWarning
from .events import finish, first_event, handle_event
from .initialize import initialize
from .integrate import locate_failure, switch_points, switch_states, window
from .model import CompiledModel
from .record import output_matrix, record_block
from .results import SimResult
from .simulate import RunState, SimOptions


def simulate(model: CompiledModel, options: SimOptions,
             parameters: dict[str, float] | None = None, progress=None) -> SimResult:
    """One run of `model` with `options`, and parameter values other than the compiled
    ones where `parameters` gives them; `progress(t)` is called after each window."""
    t_start = time.perf_counter()
    st = RunState(model=model, options=options, variant=model.default,
                  dummies=model.default_dummies, p=model.parameter_values(parameters),
                  progress=progress)
    try:
        initialize(st)
        _integrate(st, np.linspace(options.start_time, options.stop_time,
                                   max(options.intervals, 1) + 1))
        finish(st)
    except SimulationError as e:
        _attach_solver_output(e, st)
        raise
    finally:
        st.log.close()
    values, compact = output_matrix(st.recording, len(st.variant.output_names))
    names, rows, index = model.result_layout()
    params = dict(zip(names, st.p[rows].tolist()))
    stats = st.stats
    stats.wall_time = time.perf_counter() - t_start
    d = model.dae
    result = SimResult(d.name, np.array(st.recording.times), model.output_names, values,
                       units=d.units, descriptions=d.descriptions, parameters=params,
                       stats=stats, index=index, compact=compact, drawing=model.flat.drawing)
    _check_bounds(st, result)
    return result


def _check_bounds(st: RunState, result: SimResult) -> None:
    """R713: a variable outside its min/max attributes at an output point, a warning
    per variable (its first violation); min/max make no events (spec 4.8.1: a tool may
    check them), so they are checked on the recorded points, vectorised."""
    d = st.model.dae
    if not d.bounds:
        return
    exprs = [ca.SX(np.nan) if b is None else b for _, lo, hi in d.bounds for b in (lo, hi)]
    f = ca.Function("bounds", [d.p_sym], [ca.vertcat(*exprs)])
    limits = np.array(f(st.p)).ravel().reshape(-1, 2)
    times = result.time
    for (name, _, _), (lo, hi) in zip(d.bounds, limits):
        if name not in result.names:
            continue
        y = np.asarray(result[name], dtype=float)
        below = y < lo - 1e-9 * max(1.0, abs(lo)) if np.isfinite(lo) else np.zeros(len(y), bool)
        above = y > hi + 1e-9 * max(1.0, abs(hi)) if np.isfinite(hi) else np.zeros(len(y), bool)
        bad = below | above
        if bad.any():
            k = int(np.argmax(bad))
            what = f"min = {lo:g}" if below[k] else f"max = {hi:g}"
            warnings.warn(SimulationWarning(
                "R713", f"{name} = {y[k]:.6g} at t = {times[k]:.6g} is outside its "
                        f"attribute {what} (first of {int(bad.sum())} output points)"),
                stacklevel=3)


def _attach_solver_output(e: SimulationError, st: RunState) -> None:
    """What the solvers printed during the run: counted in a note of the error, whole in
    its `solver_output` (never printed raw)."""
    note = st.log.note()
    if note is None:
        return
    e.solver_output = tuple(st.log.lines)
    d = e.diagnostics[0]
    e.diagnostics = (replace(d, notes=(*d.notes, Note(note))), *e.diagnostics[1:])


def _integrate(st: RunState, grid: np.ndarray) -> None:
    """From the initial point to the end of `grid` (or to a terminate())."""
    if st.terminated is not None:  # terminate() in a when initial()
        warnings.warn(f"terminate at t = {st.t:.6g}: {st.terminated}", stacklevel=3)
        return
    k = 0  # index of the last grid point reached
    short = 0  # after a failure: windows of at most this many intervals
    # after an event or a switch of states, windows of at most this many intervals,
    # doubled after each window without one: a window is integrated to its end before
    # its events are looked for, and the rest of the grid after each event of Chua's
    # circuit (104 events over 50,000 intervals) cost 50 times the integration
    ahead = 0
    since = 0  # output intervals since the last event or switch
    while k < len(grid) - 1:
        t_a = st.t
        n, h = _window_size(st, grid, k, short or ahead)
        try:
            xs, zs = window(st, t_a, h, n)
        except SimulationError as err:
            short = _after_failure(st, err, t_a, h, n, short)
            continue
        event_at = first_event(st, xs, zs, t_a, h, n)
        kept, switched = _keep(st, xs, zs, t_a, h, n, n if event_at is None else event_at)
        since += kept
        if switched or event_at is not None:  # the next one is expected as far ahead
            ahead, since = max(_MIN_AHEAD, 2 * (since + 1)), 0
        elif ahead and n >= ahead:  # (not after the rest of an interval, n = 1)
            ahead *= 2
        k += kept
        if st.progress is not None:
            st.progress(st.t)
        if switched or event_at is None:
            continue  # after a switch, the window is restarted from the switch point
        left_t = t_a + h * event_at / n if event_at else t_a
        handle_event(st, left_t, t_a + h * (event_at + 1) / n)
        if st.terminated is not None:
            warnings.warn(f"terminate at t = {st.t:.6g}: {st.terminated}", stacklevel=3)
            return
        if st.model.selector is not None:
            switch_states(st)  # the choice of states is checked at events too
        if abs(st.t - grid[k + 1] if k + 1 < len(grid) else 0) < 1e-14:
            k += 1


_MIN_AHEAD = 16  # the shortest window after an event (output intervals)


def _window_size(st: RunState, grid: np.ndarray, k: int, short: int) -> tuple[int, float]:
    """(output intervals, length) of the next window from grid point k: the rest of the
    grid, at most `short` intervals (after a failure or an event) and `max_window` at
    all, one after an event inside an interval (that interval is finished first)."""
    t_a = st.t
    remaining = grid[k + 1:]
    n = len(remaining)
    if short:
        n = min(n, short)
    if st.options.max_window:
        n = min(n, st.options.max_window)
    h = remaining[n - 1] - t_a
    if abs(t_a - grid[k]) > 1e-14 * max(1.0, abs(t_a)):
        n, h = 1, grid[k + 1] - t_a
    return n, h


def _after_failure(st: RunState, err: SimulationError, t_a: float, h: float, n: int,
                   short: int) -> int:
    """What to try after a failed window: IDAS with a small first step, then shorter
    windows (the current states may have become singular inside the window, or the
    solution fails somewhere in it), down to one output interval, then other states
    where the choice degrades; else the failure is located and raised. Returns the new
    window limit."""
    if st.step0 is None and st.variant.solver == "idas":
        st.step0 = min(1e-6, max(1e-12, 10 * st.options.tolerance))
        return short
    if n > 1:
        return max(1, n // 8)
    if st.model.selector is not None and switch_states(st, force=True):
        return short
    locate_failure(st, t_a, h, err)
    return short  # not reached: locate_failure raises


def _keep(st: RunState, xs, zs, t_a: float, h: float, n: int, upto: int) -> tuple[int, bool]:
    """Record the window's first `upto` points and move the run to the last of them; with
    dynamic state selection, only up to the first point where the choice of states has
    degraded and a better one was switched to (all points checked at once).
    Returns (points kept, whether the states switched)."""
    if not upto:
        return 0, False
    ts = t_a + h * np.arange(1, upto + 1) / n
    sel = st.model.selector
    start = 0
    if sel is not None and sel.dynamic:
        # about one check per accepted step of the integrator, not per output point
        stride = max(1, n // max(st.window_steps, 1))
        for i in switch_points(st, xs[:, :upto], zs[:, :upto], ts, stride):
            _advance(st, xs, zs, ts, start, i + 1)
            start = i + 1
            if switch_states(st):
                return i + 1, True
    if start < upto:
        _advance(st, xs, zs, ts, start, upto)
    return upto, False


def _advance(st: RunState, xs, zs, ts, a: int, b: int) -> None:
    """Record the points a..b-1 of a window and move the run to point b-1."""
    nx = st.variant.nx
    record_block(st, xs[:, a:b], zs[:nx, a:b], zs[nx:, a:b], ts[a:b])
    st.t = float(ts[b - 1])
    st.x = xs[:, b - 1].copy()
    st.xd, st.z = zs[:nx, b - 1].copy(), zs[nx:, b - 1].copy()
