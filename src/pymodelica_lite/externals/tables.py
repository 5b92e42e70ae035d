"""ModelicaStandardTables: the external objects and functions behind the MSL's
`Modelica.Blocks.Tables.CombiTable1Ds/1Dv/2Ds/2Dv` and `Modelica.Blocks.Sources.CombiTimeTable`
(and the friction tables of `Modelica.Mechanics.Rotational`), written from the MSL 4.1.0
documentation of those blocks, not from the C sources.

Consumes the constructor arguments (Python values, while flattening); produces frozen data
(`Table1D`, `TimeTable`, `Table2D`: tuples of floats, picklable) and, for the value
functions, CasADi SX expressions of the arguments.

Every 1-D interpolation is a piecewise cubic in `u - origin` (`Curve`): piece 0 is the
extrapolation left of the table, pieces 1..n-1 the intervals, piece n the extrapolation
right of it; the piece of u is the number of abscissae <= u (so an abscissa given twice,
a jump, is taken from the right; an interval of length zero is never used). Smoothness:
- LinearSegments, ConstantSegments: the segments (jumps allowed by a repeated abscissa);
- ContinuousDerivative: Akima (1970) slopes, the two missing slopes at each end
  extrapolated linearly (Akima's end rule, as `scipy.interpolate.Akima1DInterpolator`);
- ModifiedContinuousDerivative: modified Akima ("makima": weights |m[i+1]-m[i]| +
  |m[i+1]+m[i]|/2, as scipy's `method="makima"`);
- MonotoneContinuousDerivative1: Fritsch–Butland (1984) slopes (the weighted harmonic mean
  inside, zero at a local extremum), at the two ends the shape-preserving three-point
  formula (both as `scipy.interpolate.PchipInterpolator`);
- MonotoneContinuousDerivative2: Steffen (1990) slopes, inside and at the ends (his
  one-sided rule with the same limiter).
A table of one row is a constant; of two rows, every smooth option is the straight line.
Extrapolation: HoldLastPoint (the end values), LastTwoPoints (the end slope: of the line
through the two end points for linear and constant segments, the spline's for the smooth
ones), Periodic (the table repeated with period u_max - u_min), NoExtrapolation (a NaN
outside, which the run reports at its time; the C library raises an error there).

CombiTimeTable adds `startTime` (before it the value is 0; the block adds its offset),
`shiftTime` (the table's time axis starts there), time events (`nextTimeEvent`: the next
abscissa after t, shifted, with period offsets for Periodic; all abscissae for
TimeEvents.Always, the repeated ones for AtDiscontinuities, none for NoTimeEvents; and
startTime) and the value between events: it is taken from the interval that ends at the
next event, so that it is one smooth function between two events, whatever the step of
the integrator (at the event time itself, the left limit before the event and the right
one after it, as the block's documentation describes).
2-D tables: LinearSegments (bilinear) and ConstantSegments, with HoldLastPoint,
LastTwoPoints and Periodic; the smooth 2-D options are refused, naming them.
"""

from __future__ import annotations

import enum
import math
import sys
from dataclasses import dataclass

import numpy as np

from . import ExternalError, register
from .table_file import read_table


class Smoothness(enum.IntEnum):
    """`Modelica.Blocks.Types.Smoothness`, by index."""

    LinearSegments = 1
    ContinuousDerivative = 2
    ConstantSegments = 3
    MonotoneContinuousDerivative1 = 4
    MonotoneContinuousDerivative2 = 5
    ModifiedContinuousDerivative = 6


class Extrapolation(enum.IntEnum):
    """`Modelica.Blocks.Types.Extrapolation`, by index."""

    HoldLastPoint = 1
    LastTwoPoints = 2
    Periodic = 3
    NoExtrapolation = 4


class TimeEvents(enum.IntEnum):
    """`Modelica.Blocks.Types.TimeEvents`, by index."""

    Always = 1
    AtDiscontinuities = 2
    NoTimeEvents = 3


# ---------------------------------------------------------------------------------------
# Data


@dataclass(frozen=True, slots=True)
class Curve:
    """One column as a piecewise cubic: piece k (0..n) is `a + b dx + c dx^2 + d dx^3`
    with dx = u - origin[k] (see the module docstring)."""

    x: tuple[float, ...]
    origin: tuple[float, ...]
    a: tuple[float, ...]
    b: tuple[float, ...]
    c: tuple[float, ...]
    d: tuple[float, ...]


@dataclass(frozen=True, slots=True)
class Table1D:
    """The object of `ExternalCombiTable1D`: one curve per selected column."""

    curves: tuple[Curve, ...]
    smoothness: Smoothness
    extrapolation: Extrapolation
    source: str  # "the table matrix" or the file and table name, for messages

    @property
    def u_min(self) -> float:
        return self.curves[0].x[0]

    def summary(self) -> str:
        """What the table holds, in a few words (`pml flatten`)."""
        return (f"CombiTable1D of {len(self.curves[0].x)} rows, {len(self.curves)} "
                f"column(s) from {self.source}, {self.smoothness.name}, "
                f"{self.extrapolation.name}")

    @property
    def u_max(self) -> float:
        return self.curves[0].x[-1]


@dataclass(frozen=True, slots=True)
class TimeTable:
    """The object of `ExternalCombiTimeTable` (times scaled by the block's timeScale)."""

    curves: tuple[Curve, ...]
    smoothness: Smoothness
    extrapolation: Extrapolation
    start_time: float
    shift_time: float
    events: tuple[float, ...]  # abscissae with a time event (unshifted), sorted
    source: str

    def summary(self) -> str:
        """What the table holds, in a few words (`pml flatten`)."""
        return (f"CombiTimeTable of {len(self.curves[0].x)} rows, {len(self.curves)} "
                f"column(s) from {self.source}, {self.smoothness.name}, "
                f"{self.extrapolation.name}, startTime {self.start_time:g}, shiftTime "
                f"{self.shift_time:g} (scaled), {len(self.events)} event time(s)")


@dataclass(frozen=True, slots=True)
class Table2D:
    """The object of `ExternalCombiTable2D`: grids u1 (rows) and u2 (columns), values
    row-major."""

    u1: tuple[float, ...]
    u2: tuple[float, ...]
    values: tuple[float, ...]
    smoothness: Smoothness
    extrapolation: Extrapolation
    source: str

    def summary(self) -> str:
        """What the table holds, in a few words (`pml flatten`)."""
        return (f"CombiTable2D of {len(self.u1)}x{len(self.u2)} points from {self.source}, "
                f"{self.smoothness.name}, {self.extrapolation.name}")


# ---------------------------------------------------------------------------------------
# Slopes of the smooth options (numpy, at construction)


def akima_slopes(x: np.ndarray, y: np.ndarray, modified: bool = False) -> np.ndarray:
    """Akima's (1970) derivative at each point; `modified`: the makima weights."""
    m = np.diff(y) / np.diff(x)
    if len(m) == 1:
        return np.array([m[0], m[0]])
    # two slopes added at each end, extrapolated linearly (Akima's end rule)
    mm = np.concatenate([[3 * m[0] - 2 * m[1], 2 * m[0] - m[1]], m,
                         [2 * m[-1] - m[-2], 3 * m[-1] - 2 * m[-2]]])
    dm = np.abs(np.diff(mm))
    if modified:
        dm = dm + np.abs(mm[1:] + mm[:-1]) / 2
    w1, w2 = dm[2:], dm[:-2]  # weights of m[i-1] and m[i] for point i
    left, right = mm[1:-2], mm[2:-1]
    s = w1 + w2
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(s > 0, (w1 * left + w2 * right) / np.where(s > 0, s, 1), (left + right) / 2)
    return t


def fritsch_butland_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Fritsch–Butland (1984): the weighted harmonic mean of the neighbouring secants
    inside (zero where they differ in sign or one is zero), the shape-preserving
    three-point formula at the ends."""
    h, m = np.diff(x), np.diff(y) / np.diff(x)
    n = len(x)
    if n == 2:
        return np.array([m[0], m[0]])
    d = np.zeros(n)
    for i in range(1, n - 1):
        if m[i - 1] * m[i] > 0:
            w1, w2 = 2 * h[i] + h[i - 1], h[i] + 2 * h[i - 1]
            d[i] = (w1 + w2) / (w1 / m[i - 1] + w2 / m[i])
    d[0] = _end_slope(h[0], h[1], m[0], m[1])
    d[-1] = _end_slope(h[-1], h[-2], m[-1], m[-2])
    return d


def _end_slope(h0: float, h1: float, m0: float, m1: float) -> float:
    """The three-point end derivative, limited to keep the shape (Moler, Numerical
    Computing with MATLAB, pchip)."""
    d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    if np.sign(d) != np.sign(m0):
        return 0.0
    if np.sign(m0) != np.sign(m1) and abs(d) > abs(3 * m0):
        return 3 * m0
    return float(d)


def steffen_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Steffen (1990), "A simple method for monotonic interpolation in one dimension",
    eqs. 11 (inside) and 26-27 (the ends)."""
    h, m = np.diff(x), np.diff(y) / np.diff(x)
    n = len(x)
    if n == 2:
        return np.array([m[0], m[0]])
    d = np.zeros(n)
    for i in range(1, n - 1):
        p = (m[i - 1] * h[i] + m[i] * h[i - 1]) / (h[i - 1] + h[i])
        d[i] = (np.sign(m[i - 1]) + np.sign(m[i])) * min(abs(m[i - 1]), abs(m[i]),
                                                         abs(p) / 2)
    for i, (h0, h1, m0, m1) in ((0, (h[0], h[1], m[0], m[1])),
                                (n - 1, (h[-1], h[-2], m[-1], m[-2]))):
        p = m0 * (1 + h0 / (h0 + h1)) - m1 * h0 / (h0 + h1)
        d[i] = 0.0 if p * m0 <= 0 else (2 * m0 if abs(p) > 2 * abs(m0) else p)
    return d


_SLOPES = {
    Smoothness.ContinuousDerivative: lambda x, y: akima_slopes(x, y),
    Smoothness.ModifiedContinuousDerivative: lambda x, y: akima_slopes(x, y, modified=True),
    Smoothness.MonotoneContinuousDerivative1: fritsch_butland_slopes,
    Smoothness.MonotoneContinuousDerivative2: steffen_slopes,
}


def make_curve(x, y, smoothness: Smoothness, extrapolation: Extrapolation) -> Curve:
    """The piecewise cubic of one column (abscissae checked by the caller)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = len(x)
    if n == 1:
        return Curve((float(x[0]),), (float(x[0]),) * 2, (float(y[0]),) * 2, (0.0,) * 2,
                     (0.0,) * 2, (0.0,) * 2)
    origin = np.concatenate([[x[0]], x[:-1], [x[-1]]])
    a = np.concatenate([[y[0]], y[:-1], [y[-1]]])
    b, c, d = np.zeros(n + 1), np.zeros(n + 1), np.zeros(n + 1)
    h = np.diff(x)
    with np.errstate(invalid="ignore", divide="ignore"):
        m = np.where(h > 0, np.diff(y) / np.where(h > 0, h, 1), 0.0)
    if smoothness is Smoothness.LinearSegments:
        b[1:n] = m
        end = (m[0], m[-1])
    elif smoothness is Smoothness.ConstantSegments:
        end = (m[0], m[-1])
    else:
        t = _SLOPES[smoothness](x, y)
        b[1:n] = t[:-1]
        c[1:n] = (3 * m - 2 * t[:-1] - t[1:]) / h
        d[1:n] = (t[:-1] + t[1:] - 2 * m) / h ** 2
        end = (t[0], t[-1])
    if extrapolation is Extrapolation.LastTwoPoints:
        b[0], b[n] = end
    return Curve(tuple(map(float, x)), tuple(map(float, origin)), tuple(map(float, a)),
                 tuple(map(float, b)), tuple(map(float, c)), tuple(map(float, d)))


# ---------------------------------------------------------------------------------------
# Evaluation (CasADi SX; numbers through the same expressions)


def _ca():
    import casadi as ca  # imported here: the front end folds through it, rarely

    return ca


# A piece is found by n comparisons and a coefficient picked by a chain of n if_else: the
# SX virtual machine evaluates every node, so one evaluation costs O(n) (measured by
# benchmarks/tables.py). CasADi 'linear' interpolants as binary-search lookups (O(log n))
# were tried: their call nodes in the model's SX crash `substitute_inplace` (CasADi 3.8.2,
# segmentation fault in backend/explicit.py), so the tables stay plain SX.


def _piece(ca, x: tuple[float, ...], u):
    """The number of abscissae <= u as an SX."""
    k = ca.SX(0)
    for xi in x:
        k = k + (xi <= u)
    return k


def _pick(ca, k, values: tuple[float, ...]):
    """values[k] for an SX index k (0 <= k < len(values), beyond: the last)."""
    if all(v == values[0] for v in values):
        return ca.SX(values[0])
    return ca.conditional(k, [ca.SX(v) for v in values[:-1]], ca.SX(values[-1]))


def _poly(ca, cv: Curve, k, u, order: int = 0):
    """The value (order 0) or a derivative (1, 2) of piece k at u."""
    dx = u - _pick(ca, k, cv.origin)
    a, b, c, d = (_pick(ca, k, v) for v in (cv.a, cv.b, cv.c, cv.d))
    if order == 0:
        return a + dx * (b + dx * (c + dx * d))
    if order == 1:
        return b + dx * (2 * c + 3 * d * dx)
    return 2 * c + 6 * d * dx


def _periodic(ca, x: tuple[float, ...], u):
    """u mapped into [x0, xn) by the period xn - x0 (and the period's number)."""
    period = x[-1] - x[0]
    p = ca.floor((u - x[0]) / period)
    return u - p * period, p


def curve_value(cv: Curve, u, extrapolation: Extrapolation, order: int = 0):
    """The SX value (or derivative) of one column at u."""
    ca = _ca()
    if extrapolation is Extrapolation.Periodic and len(cv.x) > 1:
        u, _ = _periodic(ca, cv.x, u)
    return _outside_nan(ca, cv, u, extrapolation, _poly(ca, cv, _piece(ca, cv.x, u), u, order))


def _outside_nan(ca, cv: Curve, u, extrapolation: Extrapolation, y):
    """NoExtrapolation: NaN outside the table (the run stops there, naming the time)."""
    if extrapolation is not Extrapolation.NoExtrapolation:
        return y
    return ca.if_else(ca.logic_or(u < cv.x[0], u > cv.x[-1]), ca.SX(math.nan), y)


def _column(obj, icol, what: str) -> Curve:
    ca = _ca()
    if isinstance(icol, ca.SX):
        if not icol.is_constant():
            raise ExternalError(f"{what}: the column number must be known before the run")
        icol = float(ca.evalf(icol))
    i = int(icol)
    if not 1 <= i <= len(obj.curves):
        raise ExternalError(f"{what}: column {i} is outside 1..{len(obj.curves)} (the "
                            f"number of columns selected by 'columns')")
    return obj.curves[i - 1]


def _time_value(obj: TimeTable, icol, t, nxt, order: int = 0):
    """CombiTimeTable's value at scaled time t, given the next time event (scaled)."""
    ca = _ca()
    cv = _column(obj, icol, "CombiTimeTable")
    tol = 1e-10 * (1 + abs(obj.shift_time) + max(abs(cv.x[0]), abs(cv.x[-1])))
    before = ca.logic_or(t < obj.start_time, nxt <= obj.start_time + 1e-10 *
                         (1 + abs(obj.start_time)))
    u = t - obj.shift_time
    x = cv.x
    events = bool(obj.events)
    if obj.extrapolation is Extrapolation.Periodic and len(x) > 1:
        period = x[-1] - x[0]
        if events:  # the period of the interval that ends at the next event
            p = ca.ceil((nxt - obj.shift_time - x[0]) / period - 1e-10) - 1
        else:
            p = ca.floor((u - x[0]) / period)
        u = u - p * period
        n_end = nxt - obj.shift_time - p * period
    else:
        n_end = nxt - obj.shift_time
    k = _piece(ca, x, u)
    if events:
        k = ca.fmin(k, _piece(ca, x, n_end - tol))  # the abscissae before the event
    y = _outside_nan(ca, cv, u, obj.extrapolation, _poly(ca, cv, k, u, order))
    return ca.if_else(before, ca.SX(0), y)


NO_EVENT = sys.float_info.max  # "no next event", as the C library's DBL_MAX


def _next_event(obj: TimeTable, t):
    """The next time event after t (scaled time; NO_EVENT when there is none)."""
    ca = _ca()
    inf = ca.SX(NO_EVENT)
    eps = 1e-9 * (1 + ca.fabs(t))
    nxt = inf
    x = obj.curves[0].x if obj.curves else (0.0,)
    if obj.events:
        if obj.extrapolation is Extrapolation.Periodic and len(x) > 1:
            period = x[-1] - x[0]
            u = t - obj.shift_time
            p = ca.floor((u - x[0] + eps) / period)
            r = u - p * period
            nxt = ca.SX(x[-1])
            for e in sorted(obj.events, reverse=True):
                nxt = ca.if_else(r + eps < e, e, nxt)
            nxt = nxt + p * period + obj.shift_time
        else:
            for e in sorted(obj.events, reverse=True):
                e = e + obj.shift_time
                nxt = ca.if_else(t + eps < e, e, nxt)
    if obj.start_time > -math.inf:
        nxt = ca.if_else(t + eps < obj.start_time, ca.fmin(nxt, obj.start_time), nxt)
    return nxt


def _cell(ca, g: tuple[float, ...], u, extrapolation: Extrapolation):
    """The cell index (0..n-2) of u on the grid g and the fraction within it (beyond
    the grid: extrapolated, or held at 0/1)."""
    if len(g) == 1:
        return ca.SX(0), ca.SX(0)
    if extrapolation is Extrapolation.Periodic:
        u, _ = _periodic(ca, g, u)
    k = ca.fmin(ca.fmax(_piece(ca, g, u) - 1, 0), len(g) - 2)
    lo = _pick(ca, k, g[:-1] + (g[-2],))
    hi = _pick(ca, k, g[1:] + (g[-1],))
    t = (u - lo) / (hi - lo)
    if extrapolation is Extrapolation.HoldLastPoint:
        t = ca.fmin(ca.fmax(t, 0), 1)
    return k, t


def _table2d_value(obj: Table2D, u1, u2, order=None):
    ca = _ca()
    n1, n2 = len(obj.u1), len(obj.u2)
    v = np.asarray(obj.values).reshape(n1, n2)
    if n1 == 1:
        v = np.vstack([v, v])
    if n2 == 1:
        v = np.hstack([v, v])
    if obj.smoothness is Smoothness.ConstantSegments:
        i = _const_index(ca, obj.u1, u1, obj.extrapolation)
        j = _const_index(ca, obj.u2, u2, obj.extrapolation)
        flat = tuple(float(z) for z in np.asarray(obj.values))
        return _pick(ca, i * n2 + j, flat)
    i, t1 = _cell(ca, obj.u1, u1, obj.extrapolation)
    j, t2 = _cell(ca, obj.u2, u2, obj.extrapolation)
    m2 = v.shape[1] - 1
    corners = [tuple(float(v[a + di, b + dj]) for a in range(v.shape[0] - 1)
                     for b in range(m2)) for di in (0, 1) for dj in (0, 1)]
    idx = i * m2 + j
    c00, c01, c10, c11 = (_pick(ca, idx, c) for c in corners)
    y = (1 - t1) * (1 - t2) * c00 + (1 - t1) * t2 * c01 + t1 * (1 - t2) * c10 + t1 * t2 * c11
    if obj.extrapolation is Extrapolation.NoExtrapolation:
        inside = ca.logic_and(ca.logic_and(obj.u1[0] <= u1, u1 <= obj.u1[-1]),
                              ca.logic_and(obj.u2[0] <= u2, u2 <= obj.u2[-1]))
        y = ca.if_else(inside, y, ca.SX(math.nan))
    return y


def _const_index(ca, g, u, extrapolation):
    if extrapolation is Extrapolation.Periodic and len(g) > 1:
        u, _ = _periodic(ca, g, u)
    return ca.fmin(ca.fmax(_piece(ca, g, u) - 1, 0), len(g) - 1)


# ---------------------------------------------------------------------------------------
# Construction


def _source_matrix(file_name: str, table_name: str, table, n_row: int, n_col: int,
                   delimiter: str, header_lines: int) -> tuple[np.ndarray, str]:
    """The table's matrix: from the model, or read from its file."""
    no_file = not file_name.strip() or file_name == "NoName"
    if no_file:
        if table_name.strip() and table_name != "NoName":
            raise ExternalError(
                f"the table '{table_name}' is to come from the C function 'usertab', which "
                f"pml does not have", hint="give the matrix as the parameter 'table', or "
                                           "read it from a file (tableOnFile, fileName)")
        m = np.asarray(table, float).reshape(n_row, n_col) if n_row * n_col else \
            np.zeros((n_row, n_col))
        return m, "the table matrix"
    m = read_table(file_name, table_name, delimiter, header_lines)
    return m, f"the table '{table_name}' of '{file_name}'"


def _check_abscissa(x: np.ndarray, smoothness: Smoothness, source: str, what: str) -> None:
    if not np.all(np.isfinite(x)):
        raise ExternalError(f"the {what} of {source} is not finite everywhere")
    dx = np.diff(x)
    smooth = smoothness not in (Smoothness.LinearSegments, Smoothness.ConstantSegments)
    if smooth and np.any(dx <= 0):
        i = int(np.argmax(dx <= 0))
        raise ExternalError(
            f"the {what} of {source} must be strictly increasing for {smoothness.name} "
            f"(rows {i + 1} and {i + 2}: {x[i]:g}, {x[i + 1]:g})",
            hint="repeat an abscissa (a jump) only with LinearSegments or ConstantSegments")
    if np.any(dx < 0):
        i = int(np.argmax(dx < 0))
        raise ExternalError(f"the {what} of {source} must be increasing (rows {i + 1} and "
                            f"{i + 2}: {x[i]:g}, {x[i + 1]:g})")


def _curves(m: np.ndarray, columns, smoothness, extrapolation, source: str):
    if m.ndim != 2 or m.shape[0] < 1 or m.shape[1] < 2:
        raise ExternalError(f"{source} must be a matrix of at least one row and two columns; "
                            f"it has size {m.shape}")
    cols = [int(c) for c in np.atleast_1d(np.asarray(columns, int))]
    for c in cols:
        if not 2 <= c <= m.shape[1]:
            raise ExternalError(f"column {c} is not a column of the values of {source} "
                                f"(columns 2..{m.shape[1]})",
                                hint="'columns' selects columns of the table, the first "
                                     "being the abscissa")
    x = m[:, 0]
    _check_abscissa(x, smoothness, source, "first column")
    if extrapolation is Extrapolation.Periodic and len(x) > 1 and x[-1] == x[0]:
        raise ExternalError(f"{source} has no length to repeat periodically")
    return tuple(make_curve(x, m[:, c - 1], smoothness, extrapolation) for c in cols)


def _enum(cls, v, what: str):
    i = getattr(v, "index", v)
    try:
        return cls(int(i))
    except ValueError:
        raise ExternalError(f"{what} = {v!r} is not a {cls.__name__}") from None


@register("ModelicaStandardTables_CombiTable1D_init3", evaluate=True, constructor=True)
def combi_table_1d(file_name, table_name, table, n_row, n_col, columns, n_columns,
                   smoothness, extrapolation, verbose, delimiter="", header_lines=0):
    """The object of `ExternalCombiTable1D`."""
    sm = _enum(Smoothness, smoothness, "smoothness")
    ex = _enum(Extrapolation, extrapolation, "extrapolation")
    m, source = _source_matrix(file_name, table_name, table, n_row, n_col, delimiter,
                               header_lines)
    return Table1D(_curves(m, columns, sm, ex, source), sm, ex, source)


@register("ModelicaStandardTables_CombiTimeTable_init3", evaluate=True, constructor=True)
def combi_time_table(file_name, table_name, table, n_row, n_col, start_time, columns,
                     n_columns, smoothness, extrapolation, shift_time, time_events, verbose,
                     delimiter="", header_lines=0):
    """The object of `ExternalCombiTimeTable` (times already divided by timeScale)."""
    sm = _enum(Smoothness, smoothness, "smoothness")
    ex = _enum(Extrapolation, extrapolation, "extrapolation")
    te = _enum(TimeEvents, time_events, "timeEvents")
    m, source = _source_matrix(file_name, table_name, table, n_row, n_col, delimiter,
                               header_lines)
    curves = _curves(m, columns, sm, ex, source)
    x = m[:, 0]
    if sm is Smoothness.ConstantSegments:
        te = TimeEvents.Always
    if te is TimeEvents.Always and len(x) > 1:
        events = tuple(float(e) for e in np.unique(x))
    elif te is TimeEvents.AtDiscontinuities:
        events = tuple(float(e) for e in np.unique(x[1:][np.diff(x) == 0]))
    else:
        events = ()
    return TimeTable(curves, sm, ex, float(start_time), float(shift_time), events, source)


@register("ModelicaStandardTables_CombiTable2D_init3", evaluate=True, constructor=True)
def combi_table_2d(file_name, table_name, table, n_row, n_col, smoothness, extrapolation,
                   verbose, delimiter="", header_lines=0):
    """The object of `ExternalCombiTable2D`: u1 in the first column, u2 in the first
    row, the values below and right of them."""
    sm = _enum(Smoothness, smoothness, "smoothness")
    ex = _enum(Extrapolation, extrapolation, "extrapolation")
    m, source = _source_matrix(file_name, table_name, table, n_row, n_col, delimiter,
                               header_lines)
    if sm not in (Smoothness.LinearSegments, Smoothness.ConstantSegments):
        raise ExternalError(f"2-D tables with smoothness {sm.name} are not implemented in "
                            f"pml", hint="use LinearSegments or ConstantSegments")
    if m.ndim != 2 or m.shape[0] < 2 or m.shape[1] < 2:
        raise ExternalError(f"{source} must have at least two rows and two columns (the "
                            f"grids and one value); it has size {m.shape}")
    u1, u2 = m[1:, 0], m[0, 1:]
    for g, what in ((u1, "first column"), (u2, "first row")):
        _check_abscissa(g, Smoothness.ContinuousDerivative, source, what)
    return Table2D(tuple(map(float, u1)), tuple(map(float, u2)),
                   tuple(float(v) for v in m[1:, 1:].ravel()), sm, ex, source)


def _numeric(symbolic):
    """The Python form of a value function: its SX at constant arguments."""

    def evaluate(obj, *args):
        ca = _ca()
        out = symbolic(obj, *[ca.SX(float(getattr(a, "index", a))) for a in args])
        return float(ca.evalf(out))

    return evaluate


def _value_function(name: str, objects=(0,)):
    def decorate(fn):
        register(name, symbolic=fn, evaluate=_numeric(fn), objects=objects)(fn)
        return fn
    return decorate


@_value_function("ModelicaStandardTables_CombiTable1D_getValue")
def _t1_value(obj: Table1D, icol, u):
    return curve_value(_column(obj, icol, "CombiTable1D"), u, obj.extrapolation)


@_value_function("ModelicaStandardTables_CombiTable1D_getDerValue")
def _t1_der(obj: Table1D, icol, u, der_u):
    return curve_value(_column(obj, icol, "CombiTable1D"), u, obj.extrapolation, 1) * der_u


@_value_function("ModelicaStandardTables_CombiTable1D_getDer2Value")
def _t1_der2(obj: Table1D, icol, u, der_u, der2_u):
    cv = _column(obj, icol, "CombiTable1D")
    return curve_value(cv, u, obj.extrapolation, 2) * der_u ** 2 + \
        curve_value(cv, u, obj.extrapolation, 1) * der2_u


@_value_function("ModelicaStandardTables_CombiTable1D_minimumAbscissa")
def _t1_min(obj: Table1D):
    return _ca().SX(obj.u_min)


@_value_function("ModelicaStandardTables_CombiTable1D_maximumAbscissa")
def _t1_max(obj: Table1D):
    return _ca().SX(obj.u_max)


@_value_function("ModelicaStandardTables_CombiTimeTable_getValue")
def _tt_value(obj: TimeTable, icol, t, nxt, pre_nxt):
    return _time_value(obj, icol, t, nxt)


@_value_function("ModelicaStandardTables_CombiTimeTable_getDerValue")
def _tt_der(obj: TimeTable, icol, t, nxt, pre_nxt, der_t):
    return _time_value(obj, icol, t, nxt, 1) * der_t


@_value_function("ModelicaStandardTables_CombiTimeTable_getDer2Value")
def _tt_der2(obj: TimeTable, icol, t, nxt, pre_nxt, der_t, der2_t):
    return _time_value(obj, icol, t, nxt, 2) * der_t ** 2 + \
        _time_value(obj, icol, t, nxt, 1) * der2_t


@_value_function("ModelicaStandardTables_CombiTimeTable_minimumTime")
def _tt_min(obj: TimeTable):
    return _ca().SX(obj.curves[0].x[0] if obj.curves else 0.0)


@_value_function("ModelicaStandardTables_CombiTimeTable_maximumTime")
def _tt_max(obj: TimeTable):
    return _ca().SX(obj.curves[0].x[-1] if obj.curves else 0.0)


@_value_function("ModelicaStandardTables_CombiTimeTable_nextTimeEvent")
def _tt_next(obj: TimeTable, t):
    return _next_event(obj, t)


@_value_function("ModelicaStandardTables_CombiTable2D_getValue")
def _t2_value(obj: Table2D, u1, u2):
    return _table2d_value(obj, u1, u2)


@_value_function("ModelicaStandardTables_CombiTable2D_getDerValue")
def _t2_der(obj: Table2D, u1, u2, der_u1, der_u2):
    ca = _ca()
    a, b, da, db = (ca.SX.sym(n) for n in ("u1", "u2", "du1", "du2"))
    dy = ca.jtimes(_table2d_value(obj, a, b), ca.vertcat(a, b), ca.vertcat(da, db))
    return ca.Function("dtable2d", [a, b, da, db], [dy])(u1, u2, der_u1, der_u2)


@register("ModelicaStandardTables_CombiTable2D_minimumAbscissa", evaluate=True,
          objects=(0,))
def _t2_min(obj: Table2D) -> list[float]:
    return [obj.u1[0], obj.u2[0]]


@register("ModelicaStandardTables_CombiTable2D_maximumAbscissa", evaluate=True,
          objects=(0,))
def _t2_max(obj: Table2D) -> list[float]:
    return [obj.u1[-1], obj.u2[-1]]
