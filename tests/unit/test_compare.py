"""The csv-compare tube rule (`pymodelica_lite.compare`), tested on its own: against a
brute-force implementation of the rule as shared/reference/msl/README.md states it, and on
cases that must pass or fail for a known reason (shift, scale, missing signal, NaN, the time
widening at a step, duplicated time stamps at events)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pymodelica_lite.compare import compare_results, compare_signal, read_csv

TOL = 2e-3


def _tube_brute_force(t_ref, y_ref, t, y, tol=TOL, nominal=1e-3) -> np.ndarray:
    """Per result point: inside the tube? upper(t) = max{y_i : |t_i - t| <= X} + Y,
    lower(t) = min{...} - Y, the reference linearly interpolated at t included; points
    after the last reference time are not checked (True)."""
    t_ref, y_ref = np.asarray(t_ref, float), np.asarray(y_ref, float)
    X = tol*max(t_ref.max() - t_ref.min(), abs(t_ref.min()))
    Y = tol*max(y_ref.max() - y_ref.min(), abs(y_ref.min()), nominal)
    ok = []
    for ti, yi in zip(t, y):
        if ti > t_ref.max():
            ok.append(True)
            continue
        near = list(y_ref[np.abs(t_ref - ti) <= X]) + [np.interp(ti, t_ref, y_ref)]
        ok.append(bool(min(near) - Y <= yi <= max(near) + Y))
    return np.array(ok)


def _sine(n=1001, t_end=1.0):
    t = np.linspace(0.0, t_end, n)
    return t, np.sin(2*np.pi*2*t)


# ---------------------------------------------------------------- passes


def test_identical_signal_passes():
    t, y = _sine()
    c = compare_signal(t, y, t, y, name="y")
    assert c.passed and c.errors == 0 and c.checked == len(t) and c.max_excess == 0.0
    assert c.name == "y" and not c.missing and c.first_error_time is None


def test_small_value_error_within_tube_passes():
    t, y = _sine()
    # range 2 -> half-height Y = 2e-3*2 = 4e-3
    assert compare_signal(t, y, t, y + 3.5e-3).passed
    assert compare_signal(t, y, t, y - 3.5e-3).passed


def test_other_time_grid_passes():
    t, y = _sine(2001)
    t2 = np.sort(np.random.default_rng(0).uniform(0, 1, 777))
    assert compare_signal(t, y, t2, np.sin(2*np.pi*2*t2)).passed


def test_points_after_the_reference_are_not_checked():
    t, y = _sine()
    t2 = np.r_[t, 1.5, 2.0]
    y2 = np.r_[y, 100.0, -100.0]
    c = compare_signal(t, y, t2, y2)
    assert c.passed and c.checked == len(t)


# ---------------------------------------------------------------- must fail


def test_scaled_signal_fails():
    t, y = _sine()
    c = compare_signal(t, y, t, 1.01*y)  # 1 % of the amplitude > 0.2 % of the range
    assert not c.passed and c.errors > 0
    assert c.max_excess == pytest.approx(0.01 - 4e-3, rel=0.05)


def test_offset_signal_fails():
    t, y = _sine()
    c = compare_signal(t, y, t, y + 5e-3)
    assert not c.passed and c.errors > 0 and c.first_error_time is not None


def test_time_shifted_signal_fails():
    t, y = _sine()
    t2 = t + 0.02  # 10 x the time half-width X = 2e-3
    c = compare_signal(t, y, t2[t2 <= 1.0], np.sin(2*np.pi*2*t[t2 <= 1.0]))
    assert not c.passed


def test_single_outlier_fails():
    t, y = _sine()
    y2 = y.copy()
    y2[400] += 0.05
    c = compare_signal(t, y, t, y2)
    assert not c.passed and c.errors == 1 and c.first_error_time == pytest.approx(t[400])


def test_nan_in_result_fails():
    t, y = _sine()
    y2 = y.copy()
    y2[123] = np.nan
    c = compare_signal(t, y, t, y2)
    assert not c.passed and c.errors == 1 and c.first_error_time == pytest.approx(t[123])


def test_all_nan_result_fails():
    t, y = _sine()
    assert not compare_signal(t, y, t, np.full_like(y, np.nan)).passed


def test_nan_in_reference_fails():
    t, y = _sine()
    y_ref = y.copy()
    y_ref[10] = np.nan
    assert not compare_signal(t, y_ref, t, y).passed


def test_missing_signal_fails():
    t, y = _sine()
    header = ["time", "a", "b"]
    ref = (header, np.column_stack([t, y, 2*y]))
    res = (["time", "a"], np.column_stack([t, y]))
    out = compare_results(ref, res)
    assert [c.name for c in out] == ["a", "b"]
    assert out[0].passed
    assert not out[1].passed and out[1].missing


def test_missing_signal_of_a_simresult_fails():
    from pymodelica_lite.backend.results import SimResult

    t, y = _sine()
    r = SimResult("M", t, ["a"], y[None, :])
    out = compare_results((["time", "a", "b"], np.column_stack([t, y, y])), r)
    assert out[0].passed and not out[1].passed and out[1].missing


# ---------------------------------------------------------------- time widening at a step


def _step_reference(t_step=0.5):
    """A unit step at t_step, with the event row duplicated (left and right limits)."""
    t = np.linspace(0, 1, 1001)
    i = np.searchsorted(t, t_step)
    t_ref = np.r_[t[:i], t_step, t_step, t[i:][t[i:] > t_step]]
    y_ref = np.r_[np.zeros(i), 0.0, 1.0, np.ones(np.sum(t[i:] > t_step))]
    return t_ref, y_ref


def test_step_shifted_within_time_widening_passes():
    """The step comes 1.5 ms late (X = 2 ms for a 1 s run): the values differ by 1 (the
    whole range) at the points in between, and only the horizontal widening lets it pass."""
    t_ref, y_ref = _step_reference(0.5)
    t_res, y_res = _step_reference(0.5015)
    assert np.max(np.abs(np.interp(t_res, t_ref, y_ref) - y_res)) == 1.0
    assert compare_signal(t_ref, y_ref, t_res, y_res).passed
    assert compare_signal(t_ref, y_ref, t_res, y_res, tol=1e-4).passed is False


def test_step_shifted_beyond_time_widening_fails():
    t_ref, y_ref = _step_reference(0.5)
    t_res, y_res = _step_reference(0.505)
    c = compare_signal(t_ref, y_ref, t_res, y_res)
    assert not c.passed
    assert 0.502 <= c.first_error_time <= 0.505


def test_duplicated_time_stamps_in_reference_and_result():
    """Both files hold the event time twice; the left and right limits each pass, and so
    do values on the grid either side."""
    t_ref, y_ref = _step_reference(0.5)
    assert np.sum(t_ref == 0.5) == 2
    c = compare_signal(t_ref, y_ref, t_ref, y_ref)
    assert c.passed and c.checked == len(t_ref)
    # a result that has the event but with the limits swapped is outside the tube just
    # after the step (value 0 at t = 0.5 + 3 ms)
    t_bad, y_bad = _step_reference(0.5)
    y_bad = np.where(t_bad > 0.5, 0.0, y_bad)
    y_bad[np.argmax(t_bad > 0.5) + 5:] = 1.0  # back to 1 from 0.506 on
    assert not compare_signal(t_ref, y_ref, t_bad, y_bad).passed


def test_duplicated_time_stamps_in_result_only():
    t_ref = np.linspace(0, 1, 1001)
    y_ref = np.where(t_ref < 0.5, 0.0, 1.0)  # the reference has no duplicated row
    t_res, y_res = _step_reference(0.5)
    assert compare_signal(t_ref, y_ref, t_res, y_res).passed


# ---------------------------------------------------------------- the rule itself


def test_tube_height_uses_range_or_min_or_nominal():
    t = np.linspace(0, 1, 101)
    # range 1, |min| = 10: Y = 2e-3*10 = 0.02
    y = 10 + t
    assert compare_signal(t, y, t, y + 0.019).passed
    assert not compare_signal(t, y, t, y + 0.021).passed
    # an identically zero signal: Y = 2e-3*nominal = 2e-6
    z = np.zeros_like(t)
    assert compare_signal(t, z, t, z + 1.9e-6).passed
    assert not compare_signal(t, z, t, z + 2.1e-6).passed


def test_tube_width_uses_time_span_or_start_time():
    # t from 100 to 101: X = 2e-3*max(1, 100) = 0.2 s, a wide window
    t = np.linspace(100, 101, 1001)
    y = np.where(t < 100.5, 0.0, 1.0)
    assert compare_signal(t, y, t, np.where(t < 100.65, 0.0, 1.0)).passed
    assert not compare_signal(t, y, t, np.where(t < 100.75, 0.0, 1.0)).passed


@pytest.mark.parametrize("seed", range(6))
def test_agrees_with_brute_force_rule(seed):
    rng = np.random.default_rng(seed)
    # a jittered 2 ms grid: every window [t - X, t + X] (X = 4 ms) holds reference points
    t_ref = np.sort(np.linspace(0, 2, 1001) + np.r_[0, rng.uniform(-5e-4, 5e-4, 999), 0])
    t_ref = np.r_[t_ref[:200], t_ref[200], t_ref[200:]]  # one duplicated time stamp
    y_ref = np.sin(3*t_ref) + (t_ref >= t_ref[200])*0.5
    t = np.sort(rng.uniform(0, 2.2, 300))
    y = np.interp(t, t_ref, y_ref) + rng.normal(0, 3e-3, len(t))
    y[rng.integers(0, len(t), 5)] += 0.05
    expected = _tube_brute_force(t_ref, y_ref, t, y)
    c = compare_signal(t_ref, y_ref, t, y)
    assert c.errors == int(np.sum(~expected))
    assert c.checked == int(np.sum(t <= t_ref.max()))
    assert c.passed == bool(expected.all())


@pytest.mark.parametrize("seed", range(4))
def test_agrees_with_brute_force_rule_on_a_coarse_reference(seed):
    """Reference points further apart than the tube's time width 2X: where no reference
    point lies within +-X, only the interpolated reference counts."""
    rng = np.random.default_rng(100 + seed)
    t_ref = np.sort(np.r_[0.0, rng.uniform(0, 2, 40), 2.0])
    y_ref = np.cos(2*t_ref)
    t = np.sort(rng.uniform(0, 2, 400))
    y = np.interp(t, t_ref, y_ref) + rng.normal(0, 4e-3, len(t))
    expected = _tube_brute_force(t_ref, y_ref, t, y)
    c = compare_signal(t_ref, y_ref, t, y)
    assert 0 < c.errors == int(np.sum(~expected)) < len(t)


def test_coarse_reference_does_not_widen_the_tube():
    """A ramp given by its two end points: at t = 0.5 the tube is 0.5 +- 2e-3."""
    t_ref, y_ref = np.array([0.0, 1.0]), np.array([0.0, 1.0])
    assert compare_signal(t_ref, y_ref, [0.5], [0.5]).passed
    assert not _tube_brute_force(t_ref, y_ref, [0.5], [0.9]).any()
    assert not compare_signal(t_ref, y_ref, [0.5], [0.9]).passed


# ---------------------------------------------------------------- read_csv


def test_read_csv_reads_the_msl_format(tmp_path):
    p = tmp_path / "r.csv"
    p.write_text('"time","a.b","c"\n0,1,0.00050000000000000001\n0.5,2,3\n0.5,4,5\n1,6,7\n1,6,7\n',
                 encoding="utf-8")
    header, data = read_csv(p)
    assert header == ["time", "a.b", "c"]
    assert data.shape == (5, 3)
    assert data[0, 2] == 0.0005
    assert list(data[:, 0]) == [0, 0.5, 0.5, 1, 1]


def test_compare_results_on_a_reference_file(tmp_path):
    t, y = _sine()
    p = tmp_path / "ref.csv"
    lines = ['"time","y"'] + [f"{float(a)!r},{float(b)!r}" for a, b in zip(t, y)]
    p.write_text("\n".join(lines) + "\n", encoding="utf-8")
    ref = read_csv(p)
    good = compare_results(ref, (["time", "y"], np.column_stack([t, y])))
    bad = compare_results(ref, (["time", "y"], np.column_stack([t, 1.05*y])))
    assert good[0].passed and not bad[0].passed
    assert math.isfinite(bad[0].max_excess) and bad[0].max_excess > 0
