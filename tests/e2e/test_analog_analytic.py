"""Modelica.Electrical.Analog classes against closed forms, where the MSL reference results
do not cover them: RC discharge, RL step, the electromechanical converters (speed law and
energy balance), a diode at a fixed voltage, an ideal switch, an inverting amplifier with the
ideal op amp, the power sensor, a variable resistor and a current source. Every model is
written here from library classes; the expected values come from the circuit equations."""

from __future__ import annotations

import numpy as np
import pytest

import pymodelica_lite as pml

A = "Modelica.Electrical.Analog."


def _compile(name: str, body: str) -> pml.Model:
    return pml.compile(name, source=f"model {name}\n{body}\nend {name};\n")


def test_rc_discharge():
    m = _compile("RC", f"""
  {A}Basic.Capacitor c(C=0.5, v(start=4, fixed=true));
  {A}Basic.Resistor r(R=2);
  {A}Basic.Ground g;
equation
  connect(c.p, r.p); connect(c.n, r.n); connect(c.n, g.p);""")
    r = m.simulate(stop_time=3, tolerance=1e-8, intervals=300)
    tau = 2*0.5
    np.testing.assert_allclose(r["c.v"], 4*np.exp(-r.time/tau), rtol=1e-5, atol=1e-8)
    # the capacitor's current leaves through p into the resistor: i_c = -v/R
    np.testing.assert_allclose(r["c.i"], -r["c.v"]/2, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["r.LossPower"], r["c.v"]**2/2, rtol=1e-6, atol=1e-9)


def test_rl_step_response():
    m = _compile("RL", f"""
  {A}Sources.StepVoltage src(V=3, startTime=0.5);
  {A}Basic.Resistor r(R=6);
  {A}Basic.Inductor l(L=0.2, i(fixed=true));
  {A}Basic.Ground g;
equation
  connect(src.p, r.p); connect(r.n, l.p); connect(l.n, src.n); connect(src.n, g.p);""")
    r = m.simulate(stop_time=1.0, tolerance=1e-8, intervals=500)
    t = r.time
    exact = np.where(t < 0.5, 0.0, 3/6*(1 - np.exp(-np.clip(t - 0.5, 0, None)*6/0.2)))
    np.testing.assert_allclose(r["l.i"], exact, atol=2e-6)
    assert r.final("l.v") == pytest.approx(3*np.exp(-0.5*6/0.2), abs=1e-6)


def _energy_check(r, V, R, k, inertia, speed):
    """w = V/k*(1 - exp(-t/T)) with T = inertia*R/k^2, and the energy balance
    integral(V*i) = integral(R*i^2) + inertia*w^2/2."""
    t = r.time
    T = inertia*R/k**2
    np.testing.assert_allclose(r[speed], V/k*(1 - np.exp(-t/T)), rtol=1e-5, atol=1e-7)
    i = r["emf.i"]
    supplied = np.trapezoid(V*i, t)
    lost = np.trapezoid(R*i**2, t)
    kinetic = 0.5*inertia*r.final(speed)**2
    assert supplied == pytest.approx(lost + kinetic, rel=1e-4)
    # electrical power into the converter = mechanical power out of it, at every point
    np.testing.assert_allclose(r["emf.v"]*i, r["emf.tauElectrical" if "emf.tauElectrical" in r
                                                else "emf.fElectrical"]*r[speed],
                               rtol=1e-6, atol=1e-9)


def test_rotational_emf_speed_and_energy_balance():
    m = _compile("DC", f"""
  {A}Sources.ConstantVoltage src(V=12);
  {A}Basic.Resistor r(R=0.5);
  {A}Basic.RotationalEMF emf(k=0.8);
  {A}Basic.Ground g;
  Modelica.Mechanics.Rotational.Components.Inertia J(J=0.02, phi(fixed=true, start=0), w(fixed=true, start=0));
equation
  connect(src.p, r.p); connect(r.n, emf.p); connect(emf.n, src.n); connect(src.n, g.p);
  connect(emf.flange, J.flange_a);""")
    r = m.simulate(stop_time=0.2, tolerance=1e-9, intervals=2000)
    _energy_check(r, 12, 0.5, 0.8, 0.02, "J.w")
    np.testing.assert_allclose(r["emf.w"], r["J.w"], rtol=1e-9, atol=1e-12)


def test_rotational_emf_with_support_reacts_on_the_housing():
    m = _compile("DCSupport", f"""
  {A}Sources.ConstantVoltage src(V=12);
  {A}Basic.Resistor r(R=0.5);
  {A}Basic.RotationalEMF emf(k=0.8, useSupport=true);
  {A}Basic.Ground g;
  Modelica.Mechanics.Rotational.Components.Inertia J(J=0.02, phi(fixed=true, start=0), w(fixed=true, start=0));
  Modelica.Mechanics.Rotational.Components.Fixed housing;
  Modelica.Mechanics.Rotational.Sensors.TorqueSensor ts;
equation
  connect(src.p, r.p); connect(r.n, emf.p); connect(emf.n, src.n); connect(src.n, g.p);
  connect(emf.flange, J.flange_a); connect(emf.support, ts.flange_a); connect(ts.flange_b, housing.flange);""")
    r = m.simulate(stop_time=0.2, tolerance=1e-9, intervals=2000)
    _energy_check(r, 12, 0.5, 0.8, 0.02, "J.w")
    # the housing takes the reaction k*i of the motor torque
    np.testing.assert_allclose(np.abs(r["ts.tau"]), 0.8*np.abs(r["emf.i"]), rtol=1e-6, atol=1e-9)


def test_translational_emf_speed_and_energy_balance():
    m = _compile("Lin", f"""
  {A}Sources.ConstantVoltage src(V=5);
  {A}Basic.Resistor r(R=2);
  {A}Basic.TranslationalEMF emf(k=4);
  {A}Basic.Ground g;
  Modelica.Mechanics.Translational.Components.Mass mass(m=3, s(fixed=true, start=0), v(fixed=true, start=0));
equation
  connect(src.p, r.p); connect(r.n, emf.p); connect(emf.n, src.n); connect(src.n, g.p);
  connect(emf.flange, mass.flange_a);""")
    r = m.simulate(stop_time=2.0, tolerance=1e-9, intervals=2000)
    _energy_check(r, 5, 2, 4, 3, "mass.v")


def test_diode_at_fixed_voltage():
    m = _compile("DiodeV", f"""
  {A}Sources.ConstantVoltage src(V=0.3);
  {A}Semiconductors.Diode d(Ids=1e-9, Vt=0.025, R=1e6);
  {A}Basic.Ground g;
equation
  connect(src.p, d.p); connect(d.n, src.n); connect(src.n, g.p);""")
    r = m.simulate(stop_time=1, intervals=10)
    expected = 1e-9*(np.exp(0.3/0.025) - 1) + 0.3/1e6
    assert r.final("d.i") == pytest.approx(expected, rel=1e-9)
    # above Maxexp (v/Vt = 20 > 15) the exponential continues along its tangent
    m2 = _compile("DiodeLin", f"""
  {A}Sources.ConstantVoltage src(V=0.5);
  {A}Semiconductors.Diode d(Ids=1e-9, Vt=0.025, R=1e6);
  {A}Basic.Ground g;
equation
  connect(src.p, d.p); connect(d.n, src.n); connect(src.n, g.p);""")
    r2 = m2.simulate(stop_time=1, intervals=10)
    expected2 = 1e-9*(np.exp(15)*(1 + 20 - 15) - 1) + 0.5/1e6
    assert r2.final("d.i") == pytest.approx(expected2, rel=1e-9)


def test_ideal_closing_switch_and_loss_power():
    m = _compile("Switch", f"""
  {A}Sources.ConstantVoltage src(V=10);
  {A}Ideal.IdealClosingSwitch sw(Ron=1e-3, Goff=1e-4);
  {A}Basic.Resistor r(R=5);
  {A}Basic.Ground g;
  Modelica.Blocks.Sources.BooleanStep step(startTime=0.5);
equation
  connect(step.y, sw.control);
  connect(src.p, sw.p); connect(sw.n, r.p); connect(r.n, src.n); connect(src.n, g.p);""")
    r = m.simulate(stop_time=1, intervals=100)
    t, i = r.time, r["r.i"]
    open_i = 10/(5 + 1/1e-4)
    closed_i = 10/(5 + 1e-3)
    np.testing.assert_allclose(i[t < 0.49], open_i, rtol=1e-9)
    np.testing.assert_allclose(i[t > 0.51], closed_i, rtol=1e-9)
    assert r.final("sw.LossPower") == pytest.approx(closed_i**2*1e-3, rel=1e-9)


def test_ideal_diode_half_wave_rectifier():
    m = _compile("HalfWave", f"""
  {A}Sources.SineVoltage src(V=10, f=2);
  {A}Ideal.IdealDiode d(Ron=1e-4, Goff=1e-6, Vknee=0.7);
  {A}Basic.Resistor r(R=100);
  {A}Basic.Ground g;
equation
  connect(src.p, d.p); connect(d.n, r.p); connect(r.n, src.n); connect(src.n, g.p);""")
    r = m.simulate(stop_time=1, intervals=400)
    u = 10*np.sin(2*np.pi*2*r.time)
    # the curve parameter s: conducting, v = Vknee + Ron*s and i = s + Goff*Vknee;
    # blocking, v = Vknee + s and i = Goff*(s + Vknee); the knee s = 0 is reached at
    # u = Vknee*(1 + R*Goff)
    Ron, Goff, Vk, R = 1e-4, 1e-6, 0.7, 100
    on = (u - Vk*(1 + R*Goff))/(R + Ron) + Goff*Vk
    off = u/(R + 1/Goff)
    expected = np.where(u > Vk*(1 + R*Goff), on, off)
    np.testing.assert_allclose(r["r.i"], expected, atol=2e-7)


def test_inverting_amplifier_with_ideal_op_amp():
    m = _compile("Inverting", f"""
  {A}Sources.SineVoltage src(V=1, f=5);
  {A}Ideal.IdealOpAmp3Pin op;
  {A}Basic.Resistor r1(R=1e3);
  {A}Basic.Resistor r2(R=4.7e3);
  {A}Basic.Ground g;
  {A}Sensors.VoltageSensor out;
  {A}Sensors.PotentialSensor node;
equation
  connect(src.p, r1.p); connect(r1.n, op.in_n); connect(op.in_n, r2.p); connect(r2.n, op.out);
  connect(op.in_p, g.p); connect(src.n, g.p);
  connect(out.p, op.out); connect(out.n, g.p); connect(node.p, op.in_n);""")
    r = m.simulate(stop_time=0.4, intervals=200, tolerance=1e-10)
    u = np.sin(2*np.pi*5*r.time)
    np.testing.assert_allclose(r["out.v"], -4.7*u, atol=1e-8)
    np.testing.assert_allclose(r["node.phi"], 0, atol=1e-12)


def test_power_sensor_and_current_source():
    m = _compile("Power", f"""
  {A}Sources.SineCurrent src(I=2, f=3, offset=0.5);
  {A}Basic.Conductor cond(G=0.25);
  {A}Basic.Ground g;
  {A}Sensors.PowerSensor ps;
  {A}Sensors.CurrentSensor cs;
equation
  connect(src.n, ps.pc); connect(ps.nc, cs.p); connect(cs.n, cond.p); connect(cond.n, src.p);
  connect(ps.pv, cond.p); connect(ps.nv, cond.n); connect(src.p, g.p);""")
    r = m.simulate(stop_time=1, intervals=300, tolerance=1e-10)
    i = 0.5 + 2*np.sin(2*np.pi*3*r.time)
    np.testing.assert_allclose(r["cs.i"], i, atol=1e-9)
    np.testing.assert_allclose(r["cond.v"], i/0.25, atol=1e-8)
    np.testing.assert_allclose(r["ps.power"], i**2/0.25, atol=1e-8)
    np.testing.assert_allclose(r["cond.LossPower"], r["ps.power"], atol=1e-8)


def test_variable_resistor_with_signal_voltage():
    m = _compile("VarR", f"""
  {A}Sources.SignalVoltage src;
  {A}Basic.VariableResistor vr;
  {A}Basic.Ground g;
  Modelica.Blocks.Sources.Ramp ramp(height=9, duration=1, offset=1);
  Modelica.Blocks.Sources.Constant u(k=6);
equation
  connect(u.y, src.v); connect(ramp.y, vr.R);
  connect(src.p, vr.p); connect(vr.n, src.n); connect(src.n, g.p);""")
    r = m.simulate(stop_time=1, intervals=100, tolerance=1e-10)
    np.testing.assert_allclose(r["vr.i"], 6/(1 + 9*r.time), rtol=1e-8)
    np.testing.assert_allclose(r["src.i"], -r["vr.i"], rtol=1e-12)


def test_resistor_without_heat_port_uses_its_fixed_temperature():
    m = _compile("HotR", f"""
  {A}Sources.ConstantVoltage src(V=2);
  {A}Basic.Resistor r(R=10, T_ref=300, alpha=0.004, T=350);
  {A}Basic.Ground g;
equation
  connect(src.p, r.p); connect(r.n, src.n); connect(src.n, g.p);""")
    r = m.simulate(stop_time=1, intervals=10)
    assert r.final("r.R_actual") == pytest.approx(10*(1 + 0.004*50))
    assert r.final("r.i") == pytest.approx(2/12)
