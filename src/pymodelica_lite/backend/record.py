"""Recording the points of a run, checking assertions there, and the output matrix (R708).

Consumes a `RunState`: `record_point` and `record_block` keep the current point or a block
of integrated points in `RunState.recording` (blocks share a variant, p and c) and check
the assertions at each of them; a failed error-level assertion is located in time and
raised as R708, a warning-level one warned about once. `output_matrix` produces the
outputs of every recorded point at the end of the run, either dense or, when all points
share one variant, in the compact layout of `SimResult` (the distinct values only):
evaluating or gathering outputs point by point cost more than the integration.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..errors import SimulationError
from .integrate import state_at
from .model import AssertCheck, call_mapped, call_padded
from .simulate import RecordedBlock, Recording, RunState, raise_not_finite


def record_point(st: RunState) -> None:
    """Keep the current point (a block of one, see `record_block`)."""
    record_block(st, st.x.reshape(-1, 1).copy(), st.xd.reshape(-1, 1).copy(),
                 st.z.reshape(-1, 1).copy(), np.array([st.t], dtype=float))


def record_block(st: RunState, xs: np.ndarray, xds: np.ndarray, zs: np.ndarray,
                 ts: np.ndarray) -> None:
    """Keep points of the current variant, p and c (one column each); the outputs of
    all of them are evaluated or gathered at the end, not point by point. Assertions are
    checked at every point."""
    v = st.variant
    _check_values(st, xs, xds, zs, ts)
    block = RecordedBlock(variant=v, xs=xs, xds=xds, zs=zs, p=st.p.copy(), c=st.c.copy(),
                          times=ts)
    rec = st.recording
    rec.times.extend(ts.tolist())
    rec.blocks.append(block)
    if v.asserts:
        _check_block_asserts(st, block)


def _check_values(st: RunState, xs: np.ndarray, xds: np.ndarray, zs: np.ndarray,
                  ts: np.ndarray) -> None:
    """Stop at the first point with a value that is not finite (R710) or beyond the
    divergence bound (R711): one vectorised test over the block, details only then."""
    bound = st.options.divergence_bound
    # the largest and smallest value of each array (no temporary array): NaN propagates
    # through max and min, so the test fails for NaN too, which is told apart only then
    ok = all(a.size == 0 or (a.max() <= bound and a.min() >= -bound) for a in (xs, xds, zs))
    if not ok:
        if not all(np.all(np.isfinite(a)) for a in (xs, xds, zs)):
            _not_finite_at(st, xs, xds, zs, ts)
        _diverged(st, np.vstack([xs, xds, zs]), ts, bound)


def _not_finite_at(st: RunState, xs, xds, zs, ts) -> None:
    """R710 at the first column with a value that is not finite: the first such
    unknown in the BLT order of F = 0 (the others follow from it), with its equation."""
    ok = np.all(np.isfinite(xs), axis=0) & np.all(np.isfinite(xds), axis=0) \
        & np.all(np.isfinite(zs), axis=0)
    k = int(np.argmin(ok))
    v, t = st.variant, float(ts[k])
    d = v.dae
    x, w = xs[:, k], np.concatenate([xds[:, k], zs[:, k]])
    if v.nx == 0 and v.explicit_w is not None:
        # no states: the unknowns are functions of time alone, and where they stop being
        # finite is found by bisection between the last good point and this one
        t, w = _first_not_finite(st, float(ts[k - 1]) if k else st.t, t)
    names = [*d.xd, *d.z]
    plan = v.dae_plan()
    if plan is not None and np.all(np.isfinite(x)):
        # in BLT order, what an unknown depends on comes before it: the first one that
        # is not finite is where it started
        bad = [j for j in plan.order if not np.isfinite(w[j])]
        if bad:
            row = d.rows[plan.row_of[bad[0]]]
            raise_not_finite(st, names[bad[0]], w[bad[0]], (row.text, row.span), t,
                             "during the integration")
    i = int(np.argmin(np.isfinite(x))) if not np.all(np.isfinite(x)) else None
    if i is not None and plan is not None:  # a state: the equation of its derivative
        row = d.rows[plan.row_of[i]]
        raise_not_finite(st, d.x[i], x[i], (row.text, row.span), t, "during the integration")
    j = int(np.argmin(np.isfinite(w)))
    raise_not_finite(st, names[j], w[j], ("", None), t, "during the integration")


def _first_not_finite(st: RunState, t_good: float, t_bad: float):
    """(t, w): the earliest time in (t_good, t_bad] where the explicit solution of a model
    without states is not finite (to 1e-12 of the interval), and the unknowns there."""
    v = st.variant
    x0 = np.zeros(0)

    def at(t: float) -> np.ndarray:
        return np.array(v.f_w(x0, st.p, st.c, t)).ravel()

    w = at(t_bad)
    for _ in range(60):
        if t_bad - t_good <= 1e-12 * max(1.0, abs(t_bad)):
            break
        mid = 0.5 * (t_good + t_bad)
        w_mid = at(mid)
        if np.all(np.isfinite(w_mid)):
            t_good = mid
        else:
            t_bad, w = mid, w_mid
    return t_bad, w


def _diverged(st: RunState, values: np.ndarray, ts: np.ndarray, bound: float) -> None:
    """R711 at the first column with a value beyond `bound`, naming those variables."""
    d = st.variant.dae
    names = [*d.x, *d.xd, *d.z]
    k = int(np.argmax(np.max(np.abs(values), axis=0) > bound))
    col = values[:, k]
    rows = [i for i in np.argsort(-np.abs(col)) if abs(col[i]) > bound]
    shown = ", ".join(f"{names[i]} = {col[i]:.4g}" for i in rows[:6])
    more = f" and {len(rows) - 6} more" if len(rows) > 6 else ""
    t = float(ts[k])
    raise SimulationError(
        "R711", f"the solution diverges at t = {t:.6g}: {shown}{more} (beyond "
                f"{bound:.3g})", None,
        hint="the model is unstable or its parameters have the wrong sign or size "
             "(the bound is SimOptions.divergence_bound)",
        time=t, variables=[names[i] for i in rows[:6]])


def _check_block_asserts(st: RunState, b: RecordedBlock) -> None:
    """The assertions at every point of the block, in the order of the points and then
    of the assertions: each condition at all points in one mapped call (one call per
    point and assertion cost more than the integration of a small model)."""
    v = st.variant
    n = len(b.times)
    args = [b.xs, b.xds, b.zs, np.tile(b.p, (n, 1)).T, np.tile(b.c, (n, 1)).T,
            np.asarray(b.times, dtype=float).reshape(1, -1)]
    failed = np.array([call_padded(v, ("assert", k), a.condition, args, 1, n)[0] == 0.0
                       for k, a in enumerate(v.asserts)]).reshape(len(v.asserts), n)
    for j in np.flatnonzero(failed.any(axis=0)):
        _check_asserts(st, b, int(j), np.flatnonzero(failed[:, j]))


def _check_asserts(st: RunState, b: RecordedBlock, j: int, ks) -> None:
    """The failed assertions `ks` at column j of block b: level 2 stops the run (at the
    located first violation), level 1 warns once per assertion."""
    t = float(b.times[j])
    args = (b.xs[:, j], b.xds[:, j], b.zs[:, j], b.p, b.c, t)
    for k in map(int, ks):
        a = st.variant.asserts[k]
        message = a.text(*args)
        if a.level == 2:
            t, where = _first_violation(st, a, b, j)
            message = a.text(*where) if where is not None else message
            raise SimulationError("R708", f"assertion failed at t = {t:.6g}: {message}",
                                  a.span, time=t)
        if k not in st.recording.warned:
            st.recording.warned.add(k)
            warnings.warn(f"assertion (warning level) at t = {t:.6g}: {message}",
                          stacklevel=7)


def _first_violation(st: RunState, a: AssertCheck, b: RecordedBlock, j: int):
    """When the assertion `a` first fails, between the point before column `j` (of
    block `b`, or the last recorded one) and column j: bisection on the integrated
    solution, to the tolerance of time events (assertions make no events of their
    own, so they are checked at the recorded points and then located). Returns the time
    and the point (x, xd, z, p, c, t) there (None where it was not located)."""
    blocks = st.recording.blocks
    if j > 0:
        t0, x0, xd0, z0 = float(b.times[j - 1]), b.xs[:, j - 1], b.xds[:, j - 1], b.zs[:, j - 1]
    elif len(blocks) > 1 and blocks[-2].variant is st.variant:
        prev = blocks[-2]
        t0, x0, xd0, z0 = (float(prev.times[-1]), prev.xs[:, -1], prev.xds[:, -1],
                           prev.zs[:, -1])
    else:
        return float(b.times[j]), None
    good, bad = t0, float(b.times[j])
    where = None
    try:
        for _ in range(60):
            if bad - good <= 1e-10 * max(1.0, abs(bad)):
                break
            mid = 0.5 * (good + bad)
            x, xd, z = state_at(st, t0, x0, xd0, z0, mid)
            if float(a.condition(x, xd, z, st.p, st.c, mid)) == 0.0:
                bad, where = mid, (x, xd, z, st.p, st.c, mid)
            else:
                good = mid
    except SimulationError:
        pass  # the integration itself fails there: report what is known
    return bad, where


def output_matrix(rec: Recording, n_outputs: int,
                  compact: bool = True) -> tuple[np.ndarray | None, tuple | None]:
    """The outputs of every recorded point: (dense outputs x points, None), or, when
    all points share one variant (every output is a variable, a signed alias or a
    constant), (None, (data, rows, signs, offsets)) with the distinct values only
    (see `SimResult`): gathering tens of thousands of alias rows cost more than the
    integration."""
    blocks = rec.blocks
    if not blocks:
        return np.zeros((n_outputs, 0)), None
    if compact and all(b.variant is blocks[0].variant for b in blocks):
        return None, _compact(blocks)
    cols = []
    i = 0
    while i < len(blocks):  # runs of blocks with the same variant, one mapped call each
        j = i
        while j < len(blocks) and blocks[j].variant is blocks[i].variant:
            j += 1
        cols.append(_evaluated(blocks[i:j]))
        i = j
    return np.hstack(cols), None


def _compact(blocks: list[RecordedBlock]) -> tuple:
    """Rows x, xd, z, the discrete rows of p, c and t of every point, with the variant's
    output index renumbered to them. An output that is a parameter (the same all run)
    is a constant of the index (0 * time + its signed value), not a row: copying
    thousands of parameters to every point cost a third of a large model's run."""
    v = blocks[0].variant
    idx, coef, const = v.out_index
    nx, nz = v.nx, v.nz
    npar, nc = len(blocks[0].p), len(blocks[0].c)
    fixed = v.dae.n_parameters  # rows of p that are parameters; the rest change at events
    total = sum(len(b.times) for b in blocks)
    data = np.empty((2 * nx + nz + npar - fixed + nc + 1, total))
    col = 0
    for b in blocks:
        k = len(b.times)
        cols = slice(col, col + k)
        data[:nx, cols] = b.xs
        data[nx:2 * nx, cols] = b.xds
        data[2 * nx:2 * nx + nz, cols] = b.zs
        data[2 * nx + nz:2 * nx + nz + npar - fixed, cols] = b.p[fixed:, None]
        data[2 * nx + nz + npar - fixed:-1, cols] = b.c[:, None]
        data[-1, cols] = b.times
        col += k
    first = 2 * nx + nz  # the first row of p in the output index
    par = (idx >= first) & (idx < first + fixed)
    if not par.any():
        return data, np.where(idx >= first, idx - fixed, idx), coef, const
    const = const.copy()
    const[par] = coef[par] * blocks[0].p[idx[par] - first]
    coef = np.where(par, 0.0, coef)
    idx = np.where(par, len(data) - 1, np.where(idx >= first, idx - fixed, idx))
    return data, idx, coef, const


def _evaluated(run: list[RecordedBlock]) -> np.ndarray:
    """The outputs of blocks of one variant, by one mapped call of its output function."""
    v = run[0].variant
    n = sum(len(b.times) for b in run)
    stack = [np.hstack([b.xs for b in run]), np.hstack([b.xds for b in run]),
             np.hstack([b.zs for b in run])]
    stack += [np.hstack([np.repeat(b.p[:, None], len(b.times), axis=1) for b in run]),
              np.hstack([np.repeat(b.c[:, None], len(b.times), axis=1) for b in run])]
    ts = np.concatenate([b.times for b in run]).reshape(1, -1)
    return call_mapped(v.out_map(n), [*stack, ts], len(v.output_names), n)
