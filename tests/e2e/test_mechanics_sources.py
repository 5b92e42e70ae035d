"""Rotational and Translational sources, the rotation-to-translation gear and the relative
acceleration sensors against closed forms (issue 10's class list; the MSL reference
results do not cover them). Every model is written here from library classes."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml

R = "Modelica.Mechanics.Rotational."
T = "Modelica.Mechanics.Translational."
B = "Modelica.Blocks.Sources."


def _compile(name: str, body: str) -> pml.Model:
    return pml.compile(name, source=f"model {name}\n{body}\nend {name};\n")


def _bessel_step(t: np.ndarray, w_crit: float) -> np.ndarray:
    """Unit step response of 1/(1 + af/w_crit*s + bf/w_crit^2*s^2) (the Position filter)."""
    af, bf = 1.3617, 0.6180
    p1, p2 = np.roots([bf/w_crit**2, af/w_crit, 1.0])
    y = 1 + (p2*np.exp(p1*t) - p1*np.exp(p2*t))/(p1 - p2)
    return np.real(y)


def test_rotational_speed_filters_a_step_of_the_demanded_speed():
    m = _compile("SpeedStep", f"""
  {R}Sources.Speed speed(f_crit=5);
  {R}Components.Inertia inertia(J=2);
  {B}Step step(height=3, startTime=0.1);
equation
  connect(step.y, speed.w_ref);
  connect(speed.flange, inertia.flange_a);""")
    r = m.simulate(stop_time=1, tolerance=1e-9, intervals=1000)
    t, wc = r.time, 2*math.pi*5
    after = np.clip(t - 0.1, 0, None)
    # first-order lag from rest: w = 3*(1 - exp(-w_crit*(t - 0.1))), phi its integral
    w = 3*(1 - np.exp(-wc*after))
    np.testing.assert_allclose(r["speed.w"], w, atol=1e-6)
    np.testing.assert_allclose(r["speed.phi"], 3*(after - (1 - np.exp(-wc*after))/wc), atol=1e-6)
    # the source drives the inertia: the torque it needs is J*der(w)
    late = r.time > 0.1 + 1e-9  # at t = 0.1 the torque jumps from 0 to J*3*w_crit
    np.testing.assert_allclose(-r["speed.flange.tau"][late], 2*3*wc*np.exp(-wc*after[late]),
                               atol=1e-4)


def test_rotational_speed_exact_imposes_the_signal_and_its_rate():
    m = _compile("SpeedExact", f"""
  {R}Sources.Speed speed(exact=true);
  {R}Components.Inertia inertia(J=0.5);
  {B}Sine sine(amplitude=2, f=1);
equation
  connect(sine.y, speed.w_ref);
  connect(speed.flange, inertia.flange_a);""")
    r = m.simulate(stop_time=1, tolerance=1e-9, intervals=200)
    t, om = r.time, 2*math.pi
    np.testing.assert_allclose(r["inertia.w"], 2*np.sin(om*t), atol=1e-6)
    np.testing.assert_allclose(r["inertia.phi"], 2/om*(1 - np.cos(om*t)), atol=1e-6)
    np.testing.assert_allclose(r["inertia.flange_a.tau"], 0.5*2*om*np.cos(om*t), atol=1e-5)


def test_rotational_position_follows_a_step_through_the_bessel_filter():
    m = _compile("PositionStep", f"""
  {R}Sources.Position position(f_crit=2);
  {R}Components.Inertia inertia(J=1, w(fixed=true, start=0));
  {B}Step step(height=0.5, startTime=0.2);
equation
  connect(step.y, position.phi_ref);
  connect(position.flange, inertia.flange_a);""")
    r = m.simulate(stop_time=1.5, tolerance=1e-9, intervals=1500)
    after = np.clip(r.time - 0.2, 0, None)
    np.testing.assert_allclose(r["inertia.phi"], 0.5*_bessel_step(after, 2*math.pi*2), atol=1e-6)


def test_quadratic_speed_dependent_torque_limits_the_speed():
    m = _compile("Fan", f"""
  {R}Sources.ConstantTorque drive(tau_constant=4);
  {R}Components.Inertia inertia(J=2, phi(fixed=true, start=0), w(fixed=true, start=0));
  {R}Sources.QuadraticSpeedDependentTorque fan(tau_nominal=-4, w_nominal=10, TorqueDirection=false);
equation
  connect(drive.flange, inertia.flange_a);
  connect(inertia.flange_b, fan.flange);""")
    r = m.simulate(stop_time=10, tolerance=1e-9, intervals=500)
    # J*der(w) = 4 - 4*(w/10)^2 from rest: w = 10*tanh(4*t/(J*10)), towards 10 rad/s
    np.testing.assert_allclose(r["inertia.w"], 10*np.tanh(0.2*r.time), atol=1e-6)
    np.testing.assert_allclose(r["fan.tau"], -4*(r["fan.w"]/10)**2, atol=1e-9)


@pytest.mark.parametrize("direction", [True, False])
def test_quadratic_speed_dependent_force_on_a_mass_moving_backward(direction):
    m = _compile("Drag", f"""
  {T}Components.Mass mass(m=1, s(fixed=true, start=0), v(fixed=true, start=-2));
  {T}Sources.QuadraticSpeedDependentForce drag(f_nominal=-1, v_nominal=1,
    ForceDirection={str(direction).lower()});
equation
  connect(mass.flange_b, drag.flange);""")
    r = m.simulate(stop_time=0.4, tolerance=1e-9, intervals=200)
    t = r.time
    if direction:
        # the force pushes against the axis whatever the motion: der(v) = -v^2 from -2,
        # v = -2/(1 - 2 t) (it would run away at t = 1/2)
        np.testing.assert_allclose(r["mass.v"], -2/(1 - 2*t), rtol=1e-6)
    else:
        # a drag against the motion: der(v) = v^2 for v < 0, v = -2/(1 + 2 t)
        np.testing.assert_allclose(r["mass.v"], -2/(1 + 2*t), rtol=1e-6)
    # MSL's sign: f is the flange's flow variable, the reaction of the force on the mass
    np.testing.assert_allclose(r["drag.f"], r["drag.flange.f"], atol=1e-12)


def test_translational_speed_and_position_sources():
    m = _compile("Tracks", f"""
  {T}Sources.Speed speed(f_crit=5);
  {T}Components.Mass m1(m=2);
  {T}Sources.Position position(exact=true);
  {T}Components.Mass m2(m=3);
  {B}Step step(height=1.5, startTime=0.1);
  {B}Sine sine(amplitude=0.2, f=2);
equation
  connect(step.y, speed.v_ref);
  connect(speed.flange, m1.flange_a);
  connect(sine.y, position.s_ref);
  connect(position.flange, m2.flange_a);""")
    r = m.simulate(stop_time=1, tolerance=1e-9, intervals=1000)
    t, wc, om = r.time, 2*math.pi*5, 2*math.pi*2
    after = np.clip(t - 0.1, 0, None)
    np.testing.assert_allclose(r["m1.v"], 1.5*(1 - np.exp(-wc*after)), atol=1e-6)
    np.testing.assert_allclose(r["m1.s"], 1.5*(after - (1 - np.exp(-wc*after))/wc), atol=1e-6)
    # exact: the mass is moved along the signal, and the source pushes it with m*der(v)
    np.testing.assert_allclose(r["m2.s"], 0.2*np.sin(om*t), atol=1e-7)
    np.testing.assert_allclose(r["m2.v"], 0.2*om*np.cos(om*t), atol=1e-5)
    np.testing.assert_allclose(r["m2.flange_a.f"], -3*0.2*om**2*np.sin(om*t), atol=1e-3)


def test_translational_position_filter_step():
    m = _compile("PositionStepT", f"""
  {T}Sources.Position position(f_crit=2);
  {T}Components.Mass mass(m=1, v(fixed=true, start=0));
  {B}Step step(height=-0.3, startTime=0.2);
equation
  connect(step.y, position.s_ref);
  connect(position.flange, mass.flange_a);""")
    r = m.simulate(stop_time=1.5, tolerance=1e-9, intervals=1500)
    after = np.clip(r.time - 0.2, 0, None)
    np.testing.assert_allclose(r["mass.s"], -0.3*_bessel_step(after, 2*math.pi*2), atol=1e-6)


def test_ideal_gear_r2t_couples_an_inertia_and_a_mass():
    m = _compile("Rack", f"""
  {R}Sources.ConstantTorque torque(tau_constant=3);
  {R}Components.Inertia inertia(J=0.2, phi(fixed=true, start=0), w(fixed=true, start=0));
  {R}Components.IdealGearR2T gear(ratio=20);
  {T}Components.Mass mass(m=40);
equation
  connect(torque.flange, inertia.flange_a);
  connect(inertia.flange_b, gear.flangeR);
  connect(gear.flangeT, mass.flange_a);""")
    r = m.simulate(stop_time=1, tolerance=1e-9, intervals=100)
    # the mass seen at the shaft is m/ratio^2: (J + m/ratio^2)*der(w) = tau
    alpha = 3/(0.2 + 40/20**2)
    np.testing.assert_allclose(r["inertia.phi"], alpha*r.time**2/2, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["mass.s"], r["inertia.phi"]/20, rtol=1e-6, atol=1e-9)
    # lossless: the power entering at flangeR leaves at flangeT
    np.testing.assert_allclose(r["gear.flangeR.tau"]*r["inertia.w"],
                               -r["gear.flangeT.f"]*r["mass.v"], rtol=1e-6, atol=1e-9)


def test_relative_acceleration_sensors():
    m = _compile("RelAcc", f"""
  {T}Components.Fixed fixed(s0=0.5);
  {T}Sources.Accelerate accelerate;
  {T}Components.Mass mass(m=1);
  {T}Sensors.RelAccSensor sensorT;
  {R}Components.Fixed fixedR;
  {R}Sources.Accelerate accelerateR;
  {R}Components.Inertia inertia(J=1);
  {R}Sensors.RelAccSensor sensorR;
  {B}Sine sine(amplitude=2, f=1);
equation
  connect(sine.y, accelerate.a_ref);
  connect(accelerate.flange, mass.flange_a);
  connect(fixed.flange, sensorT.flange_a);
  connect(mass.flange_b, sensorT.flange_b);
  connect(sine.y, accelerateR.a_ref);
  connect(accelerateR.flange, inertia.flange_a);
  connect(fixedR.flange, sensorR.flange_a);
  connect(inertia.flange_b, sensorR.flange_b);""")
    r = m.simulate(stop_time=1, tolerance=1e-9, intervals=100)
    a = 2*np.sin(2*math.pi*r.time)
    np.testing.assert_allclose(r["sensorT.a_rel"], a, atol=1e-6)
    np.testing.assert_allclose(r["sensorT.s_rel"], r["mass.s"] - 0.5, atol=1e-9)
    np.testing.assert_allclose(r["sensorR.a_rel"], a, atol=1e-6)
    np.testing.assert_allclose(r["sensorR.w_rel"], r["inertia.w"], atol=1e-9)
