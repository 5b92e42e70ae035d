"""Modelica.Blocks classes that the MSL reference examples do not cover, simulated against
closed forms: the transfer functions' step responses, the periodic sources' integrals, the
point-to-point profile, the integrator's reset, PID and LimPID in steady state, and the
Boolean blocks with memory."""

from __future__ import annotations

import math

import pytest

import pymodelica_lite as pml


def _run(body: str, stop: float = 1.0):
    m = pml.compile("M", source=f"model M\n{body}\nend M;\n")
    return m.simulate(stop_time=stop, interval=stop/1000, tolerance=1e-8)


@pytest.mark.slow
def test_integrator_reset_restarts_at_the_set_value():
    r = _run("""
  Modelica.Blocks.Sources.Constant c(k=2);
  Modelica.Blocks.Sources.BooleanStep b(startTime=0.5);
  Modelica.Blocks.Sources.Constant s(k=-1);
  Modelica.Blocks.Continuous.Integrator i(use_reset=true, use_set=true, y_start=1);
equation
  connect(c.y, i.u); connect(b.y, i.reset); connect(s.y, i.set);""")
    # y = 1 + 2t up to 0.5 (y = 2), then -1 + 2(t - 0.5)
    k = abs(r.time - 0.25).argmin()
    assert r["i.y"][k] == pytest.approx(1.5, abs=1e-6)
    assert r["i.y"][-1] == pytest.approx(0.0, abs=1e-6)


@pytest.mark.slow
def test_pulse_and_trapezoid_integrals():
    r = _run("""
  Modelica.Blocks.Sources.Pulse p(amplitude=3, width=25, period=0.2, startTime=0.1, offset=1, nperiod=3);
  Modelica.Blocks.Sources.Trapezoid tr(amplitude=2, rising=0.1, width=0.2, falling=0.1, period=0.5);
  Real zp(start=0, fixed=true);
  Real zt(start=0, fixed=true);
equation
  der(zp) = p.y;
  der(zt) = tr.y;""")
    # offset 1 for 1 s plus three pulses of 3 for 0.05 s; two trapezoids of area 2*(0.1/2 + 0.2 + 0.1/2)
    assert r["zp"][-1] == pytest.approx(1.0 + 3*3*0.05, abs=1e-6)
    assert r["zt"][-1] == pytest.approx(2*2*0.3, abs=1e-6)


@pytest.mark.slow
def test_transfer_functions_step_responses():
    r = _run("""
  Modelica.Blocks.Sources.Step st(startTime=0);
  Modelica.Blocks.Continuous.TransferFunction tf1(b={2}, a={0.5, 1},
    initType=Modelica.Blocks.Types.Init.InitialState);
  Modelica.Blocks.Continuous.TransferFunction tf2(b={1, 0}, a={1, 3, 2},
    initType=Modelica.Blocks.Types.Init.InitialState);
  Modelica.Blocks.Continuous.FirstOrder fo(k=2, T=0.5, initType=Modelica.Blocks.Types.Init.InitialState);
  Modelica.Blocks.Continuous.SecondOrder so(w=2, D=1, initType=Modelica.Blocks.Types.Init.InitialState);
  Modelica.Blocks.Continuous.CriticalDamping cd(n=3, f=1, normalized=false,
    initType=Modelica.Blocks.Types.Init.InitialState);
equation
  connect(st.y, tf1.u); connect(st.y, tf2.u); connect(st.y, fo.u); connect(st.y, so.u);
  connect(st.y, cd.u);""")
    w = 2*math.pi
    assert r["tf1.y"][-1] == pytest.approx(2*(1 - math.exp(-2.0)), abs=1e-6)
    assert r["fo.y"][-1] == pytest.approx(2*(1 - math.exp(-2.0)), abs=1e-6)
    assert r["tf2.y"][-1] == pytest.approx(math.exp(-1.0) - math.exp(-2.0), abs=1e-6)  # s/((s+1)(s+2))
    assert r["so.y"][-1] == pytest.approx(1 - math.exp(-2.0)*(1 + 2.0), abs=1e-6)  # double pole at -2
    assert r["cd.y"][-1] == pytest.approx(1 - math.exp(-w)*(1 + w + w*w/2), abs=1e-6)


@pytest.mark.slow
def test_kinematic_ptp_moves_every_axis_its_distance_in_one_common_time():
    r = _run("""
  Modelica.Blocks.Sources.KinematicPTP k(deltaq={1, -2}, qd_max={1}, qdd_max={2, 1}, startTime=0.1);
  Real v[2](each start=0, each fixed=true);
  Real q[2](each start=0, each fixed=true);
equation
  der(v) = k.y;
  der(q) = v;""", stop=4.0)
    # path speed <= 1/2 and acceleration <= 1/2 (axis 2 limits both): 1 s accelerating,
    # 1 s at constant speed, 1 s braking, from 0.1 s on
    assert (r["q[1]"][-1], r["q[2]"][-1]) == (pytest.approx(1.0, abs=1e-6), pytest.approx(-2.0, abs=1e-6))
    assert abs(r["v[1]"][-1]) < 1e-9
    k = abs(r.time - 1.6).argmin()
    assert r["v[2]"][k] == pytest.approx(-1.0, abs=1e-6)


@pytest.mark.slow
def test_pid_and_limpid_outputs():
    r = _run("""
  Modelica.Blocks.Sources.Step st(startTime=0.1);
  Modelica.Blocks.Continuous.PID pid(k=2, Ti=0.5, Td=0.1, initType=Modelica.Blocks.Types.Init.InitialState);
  Modelica.Blocks.Continuous.LimPID lim(k=2, Ti=0.5, Td=0.1, yMax=1.5,
    initType=Modelica.Blocks.Types.Init.InitialState);
  Modelica.Blocks.Continuous.PI pi(k=2, T=0.5, initType=Modelica.Blocks.Types.Init.InitialState);
  Modelica.Blocks.Sources.Constant zero(k=0);
equation
  connect(st.y, pid.u); connect(st.y, lim.u_s); connect(zero.y, lim.u_m); connect(st.y, pi.u);""")
    # after the step the derivative part has decayed: k*(1 + (t - 0.1)/Ti)
    assert r["pid.y"][-1] == pytest.approx(2*(1 + 0.9/0.5), abs=1e-5)
    assert r["pi.y"][-1] == pytest.approx(2*(1 + 0.9/0.5), abs=1e-6)
    assert r["lim.y"][-1] == pytest.approx(1.5, abs=1e-9)  # limited
    assert max(r["lim.y"]) <= 1.5 + 1e-9


@pytest.mark.slow
def test_limiter_dead_zone_and_math():
    r = _run("""
  Modelica.Blocks.Sources.Sine s(amplitude=2, f=1);
  Modelica.Blocks.Nonlinear.Limiter lim(uMax=1);
  Modelica.Blocks.Nonlinear.DeadZone dz(uMax=1);
  Modelica.Blocks.Math.Add add;
  Modelica.Blocks.Math.Abs a(generateEvent=true);
  Modelica.Blocks.Math.Sign sg(generateEvent=true);
  Modelica.Blocks.Math.Product pr;
equation
  connect(s.y, lim.u); connect(s.y, dz.u); connect(lim.y, add.u1); connect(dz.y, add.u2);
  connect(s.y, a.u); connect(s.y, sg.u); connect(sg.y, pr.u1); connect(s.y, pr.u2);""")
    # limiter + dead zone with the same limits add up to the input
    assert max(abs(r["add.y"] - r["s.y"])) < 1e-9
    assert max(r["lim.y"]) == pytest.approx(1.0) and min(r["lim.y"]) == pytest.approx(-1.0)
    assert max(abs(r["a.y"] - abs(r["s.y"]))) < 1e-9
    assert max(abs(r["pr.y"] - r["a.y"])) < 1e-9  # sign(u)*u = |u|


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="back end: an algebraic variable given by a piecewise-"
                   "constant noEvent expression (Sign with generateEvent=false) is solved by "
                   "Newton and fails after the next event (R705), or under error control (R706)")
def test_sign_without_events():
    r = _run("""
  Modelica.Blocks.Sources.Sine s(amplitude=2, f=1);
  Modelica.Blocks.Math.Sign a;
  Real z(start=0, fixed=true);
equation
  connect(s.y, a.u);
  der(z) = a.y;""")
    assert r["z"][-1] == pytest.approx(0.0, abs=1e-6)  # +1 for half a period, -1 for the other


@pytest.mark.slow
def test_hysteresis_and_on_off_controller_switch_with_memory():
    r = _run("""
  Modelica.Blocks.Sources.Sine s(f=1);
  Modelica.Blocks.Logical.Hysteresis h(uLow=-0.5, uHigh=0.5);
  Modelica.Blocks.Logical.OnOffController oc(bandwidth=0.2);
  Modelica.Blocks.Sources.Constant ref(k=0);
  Real on(start=0, fixed=true);
equation
  connect(s.y, h.u); connect(ref.y, oc.reference); connect(s.y, oc.u);
  der(on) = if h.y then 1 else 0;""")
    # on from sin = 0.5 (t = 1/12) until sin = -0.5 (t = 7/12)
    assert r["on"][-1] == pytest.approx(0.5, abs=1e-6)
