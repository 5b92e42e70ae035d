"""Discontinuities against hand-computed truth: bouncing-ball impact times, a time event
from an if-expression, a saturated Coulomb friction law (if-expression on a state), and
when-clauses with pre()."""

from __future__ import annotations

import math

import numpy as np
import pytest
from e2e_models import compile_model

# ---------------------------------------------------------------- bouncing ball


def _bounces(h0: float, e: float, g: float, t_end: float):
    """Impact times t_k and impact speeds u_k (downwards) of a ball dropped from rest."""
    t = [math.sqrt(2*h0/g)]
    u = [g*t[0]]
    while True:
        nxt = t[-1] + 2*e*u[-1]/g  # flight time after the rebound at speed e*u
        if nxt > t_end:
            return np.array(t), np.array(u)
        t.append(nxt)
        u.append(e*u[-1])


def _ball_height(time: np.ndarray, t_k, u_k, h0: float, e: float, g: float) -> np.ndarray:
    h = np.empty_like(time)
    for j, tj in enumerate(time):
        k = np.searchsorted(t_k, tj, side="right")  # impacts so far
        if k == 0:
            h[j] = h0 - 0.5*g*tj**2
        else:
            tau = tj - t_k[k - 1]
            h[j] = e*u_k[k - 1]*tau - 0.5*g*tau**2
    return h


def test_bouncing_ball_impact_times():
    h0, e, g = 1.0, 0.8, 9.81
    t_k, u_k = _bounces(h0, e, g, 3.0)
    assert len(t_k) == 6
    m = compile_model("BouncingBall")
    r = m.simulate(stop_time=3, tolerance=1e-8, intervals=300)
    ev = np.array(r.stats.event_times)
    assert len(ev) == len(t_k), ev
    np.testing.assert_allclose(ev, t_k, atol=1e-6, rtol=0)
    # between the impacts the flight is the parabola
    np.testing.assert_allclose(r["h"], _ball_height(r.time, t_k, u_k, h0, e, g), atol=1e-6)
    assert r["h"].min() > -1e-6


def test_bouncing_ball_left_and_right_limits_at_impacts():
    """Each impact time appears twice in the result: the speed just before (-u_k) and just
    after (+e*u_k) the reinit."""
    h0, e, g = 1.0, 0.8, 9.81
    t_k, u_k = _bounces(h0, e, g, 3.0)
    m = compile_model("BouncingBall")
    r = m.simulate(stop_time=3, tolerance=1e-8, intervals=300)
    assert np.all(np.diff(r.time) >= 0)
    for tk, ev, uk in zip(t_k, r.stats.event_times, u_k):
        (idx,) = np.nonzero(r.time == ev)
        assert len(idx) == 2 and idx[1] == idx[0] + 1, (tk, idx)
        assert r["v"][idx[0]] == pytest.approx(-uk, rel=1e-6)
        assert r["v"][idx[1]] == pytest.approx(e*uk, rel=1e-6)
        assert r["h"][idx[0]] == pytest.approx(0.0, abs=1e-6)
        assert r["h"][idx[1]] == pytest.approx(0.0, abs=1e-6)


# ---------------------------------------------------------------- step (time event)


@pytest.mark.parametrize("t0", [0.3137, 0.62])
def test_step_source_is_located_exactly(t0):
    k, y0 = 2.5, -1.0
    m = compile_model("StepSource")
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=100, parameters={"t0": t0})
    assert r.stats.event_times == pytest.approx([t0], abs=1e-12)
    (idx,) = np.nonzero(r.time == r.stats.event_times[0])
    assert len(idx) == 2
    assert r["u"][idx[0]] == y0 and r["u"][idx[1]] == y0 + k
    before, after = r.time < t0, r.time > t0
    assert np.all(r["u"][before] == y0) and np.all(r["u"][after] == y0 + k)
    exact = np.where(r.time <= t0, y0*r.time, y0*t0 + (y0 + k)*(r.time - t0))
    np.testing.assert_allclose(r["x"], exact, atol=1e-9)


# ---------------------------------------------------------------- friction (if-expression)


def test_saturated_coulomb_friction():
    """m*v' = F - f(v), f = mu*m*g for v > v_eps, mu*m*g*v/v_eps for |v| <= v_eps. With
    F < mu*m*g the mass decelerates uniformly until v = v_eps at t1, then v relaxes
    exponentially to v_inf = F*v_eps/(mu*m*g) < v_eps and stays in the linear branch."""
    mass, g, mu, v_eps, F, v0 = 2.0, 9.81, 0.4, 0.05, 3.0, 2.0
    a1 = (F - mu*mass*g)/mass
    t1 = (v_eps - v0)/a1
    s1 = v0*t1 + 0.5*a1*t1**2
    kk = mu*g/v_eps
    v_inf = F*v_eps/(mu*mass*g)

    def exact(t):
        tau = np.maximum(t - t1, 0.0)
        v = np.where(t < t1, v0 + a1*t, v_inf + (v_eps - v_inf)*np.exp(-kk*tau))
        s = np.where(t < t1, v0*t + 0.5*a1*t**2,
                     s1 + v_inf*tau + (v_eps - v_inf)*(1 - np.exp(-kk*tau))/kk)
        return s, v

    m = compile_model("SlidingFriction")
    r = m.simulate(stop_time=1.5, tolerance=1e-8, intervals=150)
    assert r.stats.event_times == pytest.approx([t1], abs=1e-6)
    s, v = exact(r.time)
    np.testing.assert_allclose(r["v"], v, atol=1e-6)
    np.testing.assert_allclose(r["s"], s, atol=1e-6)
    assert r["f"][-1] == pytest.approx(F, rel=1e-6)  # at rest in the linear branch: f = F
    assert np.all(r["f"][r.time < t1 - 1e-3] == pytest.approx(mu*mass*g))


# ---------------------------------------------------------------- when + pre


def test_when_with_pre_counts_crossings():
    """sin(2*pi*f*t) rises through 0.5 at t_k = (1/12 + k)/f; count = pre(count) + 1,
    tLast = time, xSum = pre(xSum) + x with x = t^2/2."""
    f = 2.0
    t_k = (1/12 + np.arange(4))/f
    t_down = (5/12 + np.arange(4))/f  # the relation also changes (falling) there: events too
    m = compile_model("CrossingCounter")
    r = m.simulate(stop_time=2, tolerance=1e-8, intervals=200)
    np.testing.assert_allclose(r.stats.event_times, np.sort(np.r_[t_k, t_down]), atol=1e-6)
    far = np.min(np.abs(r.time[:, None] - t_k[None, :]), axis=1) > 1e-6
    n = np.searchsorted(t_k, r.time[far], side="right")
    np.testing.assert_array_equal(r["count"][far], n)  # falling crossings do not count
    np.testing.assert_allclose(r["tLast"][far], np.where(n > 0, t_k[np.maximum(n - 1, 0)], 0.0),
                               atol=1e-6)
    sums = np.concatenate([[0.0], np.cumsum(t_k**2/2)])
    np.testing.assert_allclose(r["xSum"][far], sums[n], atol=1e-6)


def test_discrete_start_values_are_honoured():
    """count(start = 5, fixed = true) and y(start = 0.7, fixed = true) are the values before
    the first event, and pre() sees them there."""
    m = compile_model("DiscreteStart")
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=20)
    assert r.stats.event_times == pytest.approx([0.1], abs=1e-6)
    assert r["count"][0] == 5 and r["y"][0] == pytest.approx(0.7)
    assert r["count"][-1] == 6 and r["y"][-1] == pytest.approx(1.4)


def test_when_with_pre_sampler():
    """when x >= tNext: tNext = pre(tNext) + period; count = pre(count) + 1; ys = sin(x),
    with tNext(start = 0.1, fixed = true): samples at 0.1, 0.35, 0.6, 0.85."""
    period = 0.25
    t_k = 0.1 + period*np.arange(4)
    m = compile_model("SampleCounter")
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=100)
    np.testing.assert_allclose(r.stats.event_times, t_k, atol=1e-6)
    far = np.min(np.abs(r.time[:, None] - t_k[None, :]), axis=1) > 1e-6
    n = np.searchsorted(t_k, r.time[far], side="right")
    np.testing.assert_array_equal(r["count"][far], n)
    np.testing.assert_allclose(r["tNext"][far], 0.1 + period*n, atol=1e-12)
    np.testing.assert_allclose(r["ys"][far], np.where(n > 0, np.sin(t_k[np.maximum(n - 1, 0)]),
                                                      0.0), atol=1e-6)


@pytest.mark.parametrize("p,x0", [(1.0, 1.0), (-1.0, 2.0)])
def test_a_relation_only_in_an_initial_equation(p, x0):
    """Its condition is part of the conditions like any other (it was missing from them,
    and indexing past their end failed inside CasADi)."""
    import pymodelica_lite as pml

    src = """
    model InitRel
      parameter Real p = 1;
      Real x;
    equation
      der(x) = -x;
    initial equation
      x = if p > 0 then 1 else 2;
    end InitRel;
    """
    r = pml.compile("InitRel", source=src).simulate(stop_time=1, intervals=4,
                                                    parameters={"p": p}, tolerance=1e-9)
    np.testing.assert_allclose(r["x"], x0 * np.exp(-r.time), rtol=1e-7)


def test_a_vector_when_condition_acts_when_any_element_rises():
    """when {x > 0.5, initial()}: initial() acts at the start, x > 0.5 when it rises; the
    elsewhen branch when sin(t) < -0.5 (t = pi + pi/6). It raised a CasADi error."""
    import pymodelica_lite as pml
    from pathlib import Path

    golden = Path(__file__).resolve().parents[1] / "golden" / "flatten" / "WhenElsewhen.nmo"
    src = golden.read_text(encoding="utf-8").split("// Result:")[0]
    r = pml.compile("WhenElsewhen.Test", source=src).simulate(stop_time=4.0, tolerance=1e-9)
    assert r["level"][0] == 1.0  # initial() rose at initialization
    # the relations switch at pi/6 and 5 pi/6 (x = 0.5) and at 7 pi/6 (x = -0.5)
    assert r.stats.event_times == pytest.approx([math.pi / 6, 5 * math.pi / 6,
                                                 7 * math.pi / 6], abs=1e-6)
    t, level = r.time, r["level"]
    assert np.all(level[t < 7 * math.pi / 6 - 1e-6] == 1.0)
    assert np.all(level[t > 7 * math.pi / 6 + 1e-6] == -1.0)


# ---------------------------------------------------------------- crossings that change nothing


@pytest.mark.slow
def test_coupled_clutches_locates_only_the_events_that_change_a_mode():
    """In CoupledClutches the break-away relations of a sliding clutch (`sa > tau0_max`)
    cross without changing anything: those crossings are no events (issue 10: they were
    27 of 53, each located and iterated). Every event located changes the mode of a
    clutch between its left and right limits, and the relations crossed on the way are
    counted apart."""
    import pymodelica_lite as pml

    m = pml.compile("Modelica.Mechanics.Rotational.Examples.CoupledClutches")
    r = m.simulate(stop_time=1.5, interval=0.0005, tolerance=1e-6)
    modes = np.vstack([r[f"clutch{k}.mode"] for k in (1, 2, 3)])
    same_time = np.flatnonzero(np.diff(r.time) == 0.0)  # left and right limits of events
    changed = [i for i in same_time if np.any(modes[:, i] != modes[:, i + 1])]
    assert r.stats.events == len(same_time) == len(changed) >= 8
    assert r.stats.inert_crossings >= 30
