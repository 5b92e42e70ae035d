"""ModelicaStandardTables in pml (pymodelica_lite/externals/tables.py) against independent
computations: numpy's `interp`, scipy's Akima1DInterpolator (method "akima" and "makima")
and PchipInterpolator (Fritsch–Butland slopes, the same three-point end rule), scipy's
RegularGridInterpolator (bilinear); Steffen's method against slopes worked out by hand
from his paper's formulas, and its monotonicity; the MSL documentation's CombiTimeTable
example. Where scipy and the C library may differ (the end slopes of Fritsch–Butland) the
module docstring says which rule pml follows."""

from __future__ import annotations

import pickle

import casadi as ca
import numpy as np
import pytest
from scipy.interpolate import Akima1DInterpolator, PchipInterpolator, RegularGridInterpolator

from pymodelica_lite.externals import EXTERNALS, ExternalError
from pymodelica_lite.externals import tables as T
from pymodelica_lite.externals.table_file import read_table

S, E = T.Smoothness, T.Extrapolation
X = np.array([0.0, 1.0, 2.5, 3.0, 4.2, 6.0, 7.0])
Y = np.array([0.0, 0.5, 2.0, 2.2, 1.0, 1.5, 3.0])
INSIDE = np.linspace(0.0, 7.0, 701)
OUTSIDE = np.array([-2.0, -0.5, 7.5, 9.0])


def _fn(smoothness, extrapolation, x=X, y=Y, order=0):
    """The table column as a numeric function of u (vectorized), through its SX."""
    cv = T.make_curve(x, y, smoothness, extrapolation)
    u = ca.SX.sym("u")
    f = ca.Function("f", [u], [T.curve_value(cv, u, extrapolation, order)])
    return lambda us: np.array(f(np.atleast_1d(us).reshape(1, -1))).ravel()


def _init1d(table, smoothness=S.LinearSegments, extrapolation=E.LastTwoPoints, columns=(2,)):
    table = np.asarray(table, float)
    return EXTERNALS["ModelicaStandardTables_CombiTable1D_init3"].evaluate(
        "NoName", "NoName", table.tolist(), *table.shape, list(columns), len(columns),
        int(smoothness), int(extrapolation), False, ",", 0)


def _init_time(table, smoothness=S.LinearSegments, extrapolation=E.LastTwoPoints,
               start=0.0, shift=0.0, events=T.TimeEvents.Always, columns=(2,)):
    table = np.asarray(table, float)
    return EXTERNALS["ModelicaStandardTables_CombiTimeTable_init3"].evaluate(
        "NoName", "NoName", table.tolist(), *table.shape, start, list(columns), len(columns),
        int(smoothness), int(extrapolation), shift, int(events), False, ",", 0)


def _call(name, *args):
    return EXTERNALS[name].evaluate(*args)


# ---------------------------------------------------------------------------------------
# 1-D interpolation


def test_linear_segments_are_numpys_interp_inside_and_the_end_lines_outside():
    f = _fn(S.LinearSegments, E.LastTwoPoints)
    np.testing.assert_allclose(f(INSIDE), np.interp(INSIDE, X, Y), rtol=0, atol=1e-14)
    left = Y[0] + (Y[1] - Y[0]) / (X[1] - X[0]) * (OUTSIDE - X[0])
    right = Y[-1] + (Y[-1] - Y[-2]) / (X[-1] - X[-2]) * (OUTSIDE - X[-1])
    expected = np.where(OUTSIDE < X[0], left, right)
    np.testing.assert_allclose(f(OUTSIDE), expected, atol=1e-13)


def test_a_large_table_with_a_jump():
    rng = np.random.default_rng(7)
    x = np.sort(rng.uniform(0, 10, 300))
    x[100] = x[101]  # a jump
    y = np.sin(x) + rng.normal(0, 0.01, x.size)
    us = np.concatenate([np.linspace(-1, 11, 3001), x])
    linear = _fn(S.LinearSegments, E.LastTwoPoints, x, y)
    small = np.searchsorted(x, us, side="right")  # the number of abscissae <= u
    inside = (us >= x[0]) & (us < x[-1])
    np.testing.assert_allclose(linear(us[inside]), np.interp(us[inside], x, y), atol=1e-12)
    const = _fn(S.ConstantSegments, E.HoldLastPoint, x, y)
    np.testing.assert_array_equal(const(us), y[np.clip(small - 1, 0, None)])
    xs = np.unique(x)
    ys = np.sin(xs)
    akima = _fn(S.ContinuousDerivative, E.LastTwoPoints, xs, ys)
    inside = (us >= xs[0]) & (us <= xs[-1])
    np.testing.assert_allclose(akima(us[inside]), Akima1DInterpolator(xs, ys)(us[inside]),
                               atol=1e-12)


def test_hold_last_point_holds_the_end_values():
    for sm in S:
        f = _fn(sm, E.HoldLastPoint)
        np.testing.assert_allclose(f(OUTSIDE), np.where(OUTSIDE < 0, Y[0], Y[-1]), atol=0,
                                   err_msg=sm.name)


def test_constant_segments_take_the_value_at_the_left_end_of_the_interval():
    f = _fn(S.ConstantSegments, E.HoldLastPoint)
    k = np.searchsorted(X, INSIDE, side="right") - 1
    np.testing.assert_array_equal(f(INSIDE), Y[k])


@pytest.mark.parametrize("smoothness, reference", [
    (S.ContinuousDerivative, lambda: Akima1DInterpolator(X, Y)),
    (S.ModifiedContinuousDerivative, lambda: Akima1DInterpolator(X, Y, method="makima")),
    (S.MonotoneContinuousDerivative1, lambda: PchipInterpolator(X, Y)),
])
def test_smooth_options_agree_with_scipy(smoothness, reference):
    ref = reference()
    f, df = _fn(smoothness, E.LastTwoPoints), _fn(smoothness, E.LastTwoPoints, order=1)
    np.testing.assert_allclose(f(INSIDE), ref(INSIDE), atol=1e-13)
    np.testing.assert_allclose(df(INSIDE), ref.derivative()(INSIDE), atol=1e-12)
    # outside: the straight line with the spline's slope at the end point
    d0, dn = ref.derivative()(X[0]), ref.derivative()(X[-1])
    expected = np.where(OUTSIDE < 0, Y[0] + d0 * (OUTSIDE - X[0]), Y[-1] + dn * (OUTSIDE - X[-1]))
    np.testing.assert_allclose(f(OUTSIDE), expected, atol=1e-12)


def test_steffen_slopes_by_hand_and_its_monotonicity():
    # x = 0..3, y = 0, 1, 1, 2: secants 1, 0, 1; inside the slopes are 0 (a flat secant on
    # one side), at the ends Steffen's p0 = m0 (1 + h0/(h0+h1)) - m1 h0/(h0+h1) = 1.5
    x, y = np.arange(4.0), np.array([0.0, 1.0, 1.0, 2.0])
    np.testing.assert_allclose(T.steffen_slopes(x, y), [1.5, 0.0, 0.0, 1.5])
    f = _fn(S.MonotoneContinuousDerivative2, E.LastTwoPoints, x, y)
    # the Hermite cubic on [0, 1] at 0.5: h10 h d0 + h01 y1 = 0.125 * 1.5 + 0.5
    assert f(0.5)[0] == pytest.approx(0.6875, abs=1e-15)
    # monotone data give a monotone curve with no overshoot
    xm, ym = np.array([0.0, 1.0, 1.5, 4.0, 4.5, 8.0]), np.array([0.0, 0.1, 2.0, 2.1, 5.0, 5.2])
    us = np.linspace(0, 8, 2001)
    v = _fn(S.MonotoneContinuousDerivative2, E.HoldLastPoint, xm, ym)(us)
    assert np.all(np.diff(v) >= -1e-12)
    assert v.min() >= 0 and v.max() <= 5.2 + 1e-12


@pytest.mark.parametrize("smoothness", [S.ContinuousDerivative, S.MonotoneContinuousDerivative1,
                                        S.MonotoneContinuousDerivative2,
                                        S.ModifiedContinuousDerivative])
def test_smooth_options_have_a_continuous_derivative_at_the_breakpoints(smoothness):
    df = _fn(smoothness, E.LastTwoPoints, order=1)
    for xi in X:
        left, right = df(np.nextafter(xi, -np.inf))[0], df(xi)[0]
        assert left == pytest.approx(right, abs=1e-9), xi


def test_periodic_repeats_the_table():
    for sm in (S.LinearSegments, S.ContinuousDerivative, S.ConstantSegments):
        f = _fn(sm, E.Periodic)
        period = X[-1] - X[0]
        us = np.linspace(0.013, period, 50, endpoint=False)  # off the jumps (rounding)
        np.testing.assert_allclose(f(us + 3 * period), f(us), atol=1e-12)
        np.testing.assert_allclose(f(us - 2 * period), f(us), atol=1e-12)


def test_no_extrapolation_is_nan_outside_only():
    f = _fn(S.LinearSegments, E.NoExtrapolation)
    assert np.all(np.isnan(f(OUTSIDE)))
    np.testing.assert_allclose(f(X), Y)  # the end points are inside


def test_a_repeated_abscissa_is_a_jump_taken_from_the_right():
    f = _fn(S.LinearSegments, E.LastTwoPoints, [0, 1, 1, 2], [0, 0, 1, 3])
    np.testing.assert_allclose(f([0.5, 0.999, 1.0, 1.5]), [0, 0, 1, 2], atol=1e-12)


def test_one_row_is_a_constant_and_two_rows_a_line_for_every_option():
    for sm in S:
        assert _fn(sm, E.LastTwoPoints, [2.0], [5.0])([-1, 2, 9]).tolist() == [5, 5, 5]
        if sm is not S.ConstantSegments:
            np.testing.assert_allclose(_fn(sm, E.LastTwoPoints, [0, 2], [1, 5])([-1, 1, 3]),
                                       [-1, 3, 7], err_msg=sm.name)


def test_table1d_functions_through_the_registry():
    tab = _init1d(np.column_stack([X, Y, 2 * Y]), S.ContinuousDerivative, columns=(2, 3))
    ref = Akima1DInterpolator(X, Y)
    get = "ModelicaStandardTables_CombiTable1D_getValue"
    assert _call(get, tab, 1, 3.7) == pytest.approx(ref(3.7), abs=1e-13)
    assert _call(get, tab, 2, 3.7) == pytest.approx(2 * ref(3.7), abs=1e-13)
    der = _call("ModelicaStandardTables_CombiTable1D_getDerValue", tab, 1, 3.7, 2.0)
    assert der == pytest.approx(2.0 * ref.derivative()(3.7), abs=1e-12)
    der2 = _call("ModelicaStandardTables_CombiTable1D_getDer2Value", tab, 1, 3.7, 2.0, 0.5)
    assert der2 == pytest.approx(4.0 * ref.derivative(2)(3.7) + 0.5 * ref.derivative()(3.7),
                                 abs=1e-11)
    assert _call("ModelicaStandardTables_CombiTable1D_minimumAbscissa", tab) == 0.0
    assert _call("ModelicaStandardTables_CombiTable1D_maximumAbscissa", tab) == 7.0
    with pytest.raises(ExternalError, match="column 3 is outside 1..2"):
        _call(get, tab, 3, 1.0)


def test_table_objects_are_picklable_data():
    tab = _init1d(np.column_stack([X, Y]), S.MonotoneContinuousDerivative2)
    again = pickle.loads(pickle.dumps(tab))
    assert again == tab and hash(again) == hash(tab)


@pytest.mark.parametrize("table, smoothness, message", [
    ([[0, 1], [2, 2], [1, 3]], S.LinearSegments, "must be increasing"),
    ([[0, 1], [1, 2], [1, 3]], S.ContinuousDerivative, "strictly increasing for "
                                                       "ContinuousDerivative"),
])
def test_bad_abscissae_are_refused_naming_the_rows(table, smoothness, message):
    with pytest.raises(ExternalError, match=message):
        _init1d(table, smoothness)


def test_bad_columns_and_usertab_are_refused():
    with pytest.raises(ExternalError, match="column 3 is not a column"):
        _init1d([[0, 1], [1, 2]], columns=(3,))
    with pytest.raises(ExternalError, match="usertab"):
        EXTERNALS["ModelicaStandardTables_CombiTable1D_init3"].evaluate(
            "NoName", "tab1", [], 0, 2, [2], 1, 1, 2, False, ",", 0)


# ---------------------------------------------------------------------------------------
# CombiTimeTable

DOC_TABLE = [[0, 0], [1, 0], [1, 1], [2, 4], [3, 9], [4, 16]]
VALUE = "ModelicaStandardTables_CombiTimeTable_getValue"
NEXT = "ModelicaStandardTables_CombiTimeTable_nextTimeEvent"


def _at(tab, t, nxt=None):
    """The value at t between events (the next event as the block computes it at t)."""
    nxt = _call(NEXT, tab, t) if nxt is None else nxt
    return _call(VALUE, tab, 1, t, nxt, nxt)


def test_the_documentation_example_of_combitimetable():
    # MSL CombiTimeTable documentation: extrapolation LastTwoPoints, timeEvents = 2
    tab = _init_time(DOC_TABLE, events=T.TimeEvents.AtDiscontinuities)
    assert tab.events == (1.0,)
    assert _call(NEXT, tab, 0.0) == 1.0 and _call(NEXT, tab, 1.0) == T.NO_EVENT
    assert _at(tab, 1.0, nxt=1.0) == 0.0  # before the event at t = 1
    assert _at(tab, 1.0) == 1.0  # after it
    assert _at(tab, 1.5) == 2.5
    assert _at(tab, 2.0) == 4.0
    assert _at(tab, 5.0) == 23.0


def test_time_events_at_every_breakpoint_keep_the_interval_until_the_event():
    tab = _init_time([[0, 0], [1, 2], [3, 3]], events=T.TimeEvents.Always)
    assert tab.events == (0.0, 1.0, 3.0)
    # slightly past t = 1 (an integrator's step) before the event: the first segment,
    # continued; after the event the second one
    assert _call(VALUE, tab, 1, 1.01, 1.0, 1.0) == pytest.approx(2.02)
    assert _call(VALUE, tab, 1, 1.01, 3.0, 1.0) == pytest.approx(2.005)


def test_start_time_and_shift_time():
    tab = _init_time([[0, 1], [1, 3]], start=2.0, shift=2.0)
    assert _call(NEXT, tab, 0.0) == 2.0  # the start is an event
    assert _at(tab, 1.9) == 0.0  # before startTime: 0 (the block adds its offset)
    assert _at(tab, 2.0, nxt=2.0) == 0.0  # at the start, before its event
    assert _at(tab, 2.5) == pytest.approx(2.0)  # table time 0.5
    assert _call(NEXT, tab, 2.5) == 3.0


def test_periodic_time_table_events_repeat_every_period():
    tab = _init_time([[0, 0], [1, 1], [2, 0]], extrapolation=E.Periodic)
    times = [0.0]
    for _ in range(6):
        times.append(_call(NEXT, tab, times[-1]))
    assert times == [0, 1, 2, 3, 4, 5, 6]
    assert _at(tab, 4.5) == pytest.approx(0.5)
    assert _at(tab, 5.25) == pytest.approx(0.75)
    # at t = 6 before its event: the end of the falling segment of the third period
    assert _call(VALUE, tab, 1, 6.0, 6.0, 6.0) == pytest.approx(0.0)


def test_smooth_time_tables_make_no_events_but_the_start():
    tab = _init_time(np.column_stack([X, Y]), S.ContinuousDerivative, start=-1.0,
                     events=T.TimeEvents.NoTimeEvents)
    assert tab.events == () and _call(NEXT, tab, 0.0) == T.NO_EVENT
    ref = Akima1DInterpolator(X, Y)
    assert _at(tab, 3.3) == pytest.approx(ref(3.3), abs=1e-13)


def test_constant_segments_always_make_events():
    tab = _init_time([[0, 1], [1, 2], [2, 5]], S.ConstantSegments,
                     events=T.TimeEvents.NoTimeEvents)
    assert tab.events == (0.0, 1.0, 2.0)
    assert _call(VALUE, tab, 1, 1.0, 1.0, 1.0) == 1.0  # left limit before the event
    assert _at(tab, 1.0) == 2.0


def test_time_table_bounds():
    tab = _init_time(DOC_TABLE)
    assert _call("ModelicaStandardTables_CombiTimeTable_minimumTime", tab) == 0.0
    assert _call("ModelicaStandardTables_CombiTimeTable_maximumTime", tab) == 4.0


# ---------------------------------------------------------------------------------------
# 2-D


def _init2d(table, smoothness=S.LinearSegments, extrapolation=E.LastTwoPoints):
    table = np.asarray(table, float)
    return EXTERNALS["ModelicaStandardTables_CombiTable2D_init3"].evaluate(
        "NoName", "NoName", table.tolist(), *table.shape, int(smoothness), int(extrapolation),
        False, ",", 0)


U1, U2 = np.array([0.0, 1.0, 3.0]), np.array([-1.0, 0.0, 2.0, 5.0])
V = np.array([[1, 2, 0, 4], [3, -1, 2, 2], [0, 5, 1, 1]], float)
TABLE2D = np.vstack([np.concatenate([[0.0], U2]), np.column_stack([U1, V])])


def test_bilinear_inside_agrees_with_scipy_and_extrapolates_the_edge_cells():
    tab = _init2d(TABLE2D)
    ref = RegularGridInterpolator((U1, U2), V, method="linear", bounds_error=False,
                                  fill_value=None)  # None: linear extrapolation
    rng = np.random.default_rng(1)
    pts = np.column_stack([rng.uniform(-1, 4, 40), rng.uniform(-2, 6, 40)])
    get = "ModelicaStandardTables_CombiTable2D_getValue"
    got = np.array([_call(get, tab, a, b) for a, b in pts])
    np.testing.assert_allclose(got, ref(pts), atol=1e-12)
    hold = _init2d(TABLE2D, extrapolation=E.HoldLastPoint)
    clipped = np.column_stack([np.clip(pts[:, 0], 0, 3), np.clip(pts[:, 1], -1, 5)])
    got = np.array([_call(get, hold, a, b) for a, b in pts])
    np.testing.assert_allclose(got, ref(clipped), atol=1e-12)
    assert _call("ModelicaStandardTables_CombiTable2D_minimumAbscissa", tab) == [0.0, -1.0]
    assert _call("ModelicaStandardTables_CombiTable2D_maximumAbscissa", tab) == [3.0, 5.0]
    d = _call("ModelicaStandardTables_CombiTable2D_getDerValue", tab, 0.5, 1.0, 1.0, 0.0)
    h = 1e-6
    assert d == pytest.approx((_call(get, tab, 0.5 + h, 1.0) - _call(get, tab, 0.5 - h, 1.0))
                              / (2 * h), abs=1e-6)


def test_smooth_2d_tables_are_refused_naming_the_option():
    with pytest.raises(ExternalError, match="ContinuousDerivative are not implemented"):
        _init2d(TABLE2D, S.ContinuousDerivative)


# ---------------------------------------------------------------------------------------
# Table files

TEXT = """#1
double tab1(6,2)   # comment line
  0   0
  1   0
  1   1
  2   4
  3   9
  4  16
double tab2(6,2)   # another comment line
  0   0
  2   0 2 2
  4   8; 6, 18
  8  32
"""


def test_text_format_of_the_documentation(tmp_path):
    path = tmp_path / "tables.txt"
    path.write_text(TEXT, encoding="utf-8")
    np.testing.assert_array_equal(read_table(str(path), "tab1"), DOC_TABLE)
    np.testing.assert_array_equal(read_table(str(path), "tab2"),
                                  [[0, 0], [2, 0], [2, 2], [4, 8], [6, 18], [8, 32]])
    with pytest.raises(ExternalError, match="no matrix 'tab3'") as info:
        read_table(str(path), "tab3")
    assert "tab1, tab2" in info.value.hint
    tab = EXTERNALS["ModelicaStandardTables_CombiTimeTable_init3"].evaluate(
        str(path), "tab1", [], 0, 2, 0.0, [2], 1, 1, 2, 0.0, 1, False, ",", 0)
    assert _at(tab, 1.5) == 2.5


def test_bad_table_files(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("double t(2,2)\n1 2 3 4\n", encoding="utf-8")
    with pytest.raises(ExternalError, match="starts with '#1'"):
        read_table(str(bad), "t")
    bad.write_text("#1\ndouble t(2,2)\n1 2 3\n", encoding="utf-8")
    with pytest.raises(ExternalError, match="declares 2x2 = 4 numbers, the file ends after 3"):
        read_table(str(bad), "t")
    with pytest.raises(ExternalError, match="cannot read the table file"):
        read_table(str(tmp_path / "missing.txt"), "t")
    with pytest.raises(ExternalError, match="MAT-file"):
        read_table(str(tmp_path / "t.mat"), "t")


def test_csv_files(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("time;y\n0;1\n1;3\n", encoding="utf-8")
    np.testing.assert_array_equal(read_table(str(path), "Values", ";", 1), [[0, 1], [1, 3]])
