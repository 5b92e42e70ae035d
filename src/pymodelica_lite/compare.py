"""Compare trajectories with a reference by the tube rule of the Modelica Association's
csv-compare tool (the rule the MSL regression tests use; shared/reference/msl/README.md).

For one signal of the reference with times t and values y: baseX = max(t_max - t_min,
|t_min|), baseY = max(y_max - y_min, |y_min|, nominal); the tube is the envelope of the
rectangles [t_i - X, t_i + X] x [y_i - Y, y_i + Y] around every reference point, with
X = tol*baseX and Y = tol*baseY (tol = 2e-3). A result point passes when it lies inside the
tube at its time: between min and max of the reference values within +-X (the reference
linearly interpolated at the point's time included), widened by Y. Result points after the
last reference time are not checked; a signal missing from the result fails.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

TOLERANCE = 2e-3
NOMINAL = 1e-3  # csv-compare >= 2.1.1 (PR #67): ideally-zero signals get a usable tube


@dataclass(frozen=True, slots=True)
class SignalComparison:
    name: str
    passed: bool
    checked: int  # result points inside the reference time span
    errors: int  # of those, points outside the tube
    max_excess: float  # largest distance outside the tube (0 when it passes)
    first_error_time: float | None
    missing: bool = False


def _range_table(values: np.ndarray, fn) -> list[np.ndarray]:
    table = [values]
    k = 1
    while 2 * k <= len(values):
        prev = table[-1]
        table.append(fn(prev[:-k], prev[k:]))
        k *= 2
    return table


def _range_query(table, lo: np.ndarray, hi: np.ndarray, fn) -> np.ndarray:
    """fn over values[lo:hi] for each pair (hi > lo), through a sparse table."""
    length = hi - lo
    level = np.floor(np.log2(np.maximum(length, 1))).astype(int)
    out = np.empty(len(lo))
    for lv in np.unique(level):
        sel = level == lv
        a = table[lv][lo[sel]]
        b = table[lv][hi[sel] - (1 << lv)]
        out[sel] = fn(a, b)
    return out


def compare_signal(t_ref, y_ref, t, y, *, name: str = "", tol: float = TOLERANCE,
                   nominal: float = NOMINAL) -> SignalComparison:
    """Check the result (t, y) against the reference (t_ref, y_ref) with the tube rule."""
    t_ref = np.asarray(t_ref, float)
    y_ref = np.asarray(y_ref, float)
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    base_x = max(t_ref.max() - t_ref.min(), abs(t_ref.min()))
    base_y = max(y_ref.max() - y_ref.min(), abs(y_ref.min()), nominal)
    X, Y = tol * base_x, tol * base_y
    inside = t <= t_ref.max() + 1e-12 * max(1.0, abs(t_ref.max()))
    tt, yy = t[inside], y[inside]
    if len(tt) == 0:
        return SignalComparison(name, True, 0, 0, 0.0, None)
    lo = np.searchsorted(t_ref, tt - X, side="left")
    hi = np.searchsorted(t_ref, tt + X, side="right")
    empty = hi <= lo  # no reference point within +-X: only the interpolated value counts
    lo_q = np.minimum(lo, len(t_ref) - 1)
    hi_q = np.minimum(np.maximum(hi, lo_q + 1), len(t_ref))
    mx = _range_query(_range_table(y_ref, np.maximum), lo_q, hi_q, np.maximum)
    mn = _range_query(_range_table(y_ref, np.minimum), lo_q, hi_q, np.minimum)
    # the reference interpolated at the result's times belongs to the set too
    interp = np.interp(tt, t_ref, y_ref)
    mx = np.where(empty, interp, mx)
    mn = np.where(empty, interp, mn)
    upper = np.maximum(mx, interp) + Y
    lower = np.minimum(mn, interp) - Y
    excess = np.maximum(yy - upper, lower - yy)
    bad = ~(excess <= 0)  # NaN counts as outside
    n_bad = int(bad.sum())
    first = float(tt[np.argmax(bad)]) if n_bad else None
    worst = float(np.nanmax(np.where(np.isnan(excess), np.inf, excess))) if n_bad else 0.0
    return SignalComparison(name, n_bad == 0, len(tt), n_bad, max(worst, 0.0), first)


def read_csv(path: str | Path) -> tuple[list[str], np.ndarray]:
    """Header and data of a result CSV (first column time, double-quoted names)."""
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        header = [h.strip() for h in next(reader)]
        rows = [[float(x) for x in row] for row in reader if row]
    return header, np.array(rows, dtype=float)


def compare_results(reference: tuple[list[str], np.ndarray], result, signals=None, *,
                    tol: float = TOLERANCE) -> list[SignalComparison]:
    """Compare every signal of a reference (header, data) with a result, which is a
    `SimResult` or another (header, data) pair."""
    header, data = reference
    names = list(signals) if signals is not None else header[1:]
    t_ref = data[:, 0]
    if isinstance(result, tuple):
        rh, rd = result
        lookup = {n: rd[:, i] for i, n in enumerate(rh)}
        t_res = rd[:, 0]
    else:
        lookup = None
        t_res = result.time
    out = []
    for n in names:
        y_ref = data[:, header.index(n)]
        if lookup is not None:
            y = lookup.get(n)
        else:
            y = result[n] if n in result else None
        if y is None:
            out.append(SignalComparison(n, False, 0, 0, math.inf, None, missing=True))
            continue
        out.append(compare_signal(t_ref, y_ref, t_res, y, name=n, tol=tol))
    return out
