"""Modelica.Mechanics.Rotational classes against closed forms, where the MSL reference results
do not cover them: the ideal rolling wheel (rolling constraint, power balance, reaction on the
optional supports) and the elasto-backlash elements (no torque inside the band, the contact
torque of the spring outside it). Every model is written here from library classes."""

from __future__ import annotations

import numpy as np

import pymodelica_lite as pml

R = "Modelica.Mechanics.Rotational."
T = "Modelica.Mechanics.Translational."


def _compile(name: str, body: str) -> pml.Model:
    return pml.compile(name, source=f"model {name}\n{body}\nend {name};\n")


def test_rolling_wheel_moves_the_mass_by_radius_times_angle():
    m = _compile("Wheel", f"""
  {R}Sources.ConstantTorque torque(tau_constant=2);
  {R}Components.Inertia inertia(J=0.5, phi(fixed=true, start=0), w(fixed=true, start=0));
  {R}Components.IdealRollingWheel wheel(radius=0.25);
  {T}Components.Mass mass(m=8);
equation
  connect(torque.flange, inertia.flange_a);
  connect(inertia.flange_b, wheel.flangeR);
  connect(wheel.flangeT, mass.flange_a);""")
    r = m.simulate(stop_time=2, tolerance=1e-8, intervals=200)
    # the mass seen at the shaft is m*radius^2: (J + m*r^2)*der(w) = tau
    alpha = 2/(0.5 + 8*0.25**2)
    np.testing.assert_allclose(r["inertia.phi"], alpha*r.time**2/2, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["mass.s"], 0.25*r["inertia.phi"], rtol=1e-6, atol=1e-9)
    # the wheel transmits the power unchanged: tau_R*w = -f_T*v
    np.testing.assert_allclose(r["wheel.flangeR.tau"]*r["inertia.w"],
                               -r["wheel.flangeT.f"]*r["mass.v"], rtol=1e-6, atol=1e-9)


def test_rolling_wheel_reactions_go_to_the_supports():
    m = _compile("WheelSupports", f"""
  {R}Components.Fixed fixedR;
  {T}Components.Fixed fixedT(s0=1);
  {R}Sources.ConstantTorque torque(tau_constant=3, useSupport=true);
  {R}Components.IdealRollingWheel wheel(radius=0.5, useSupportR=true, useSupportT=true);
  {T}Components.Mass mass(m=2, s(fixed=true, start=1), v(fixed=true, start=0));
equation
  connect(torque.support, fixedR.flange);
  connect(torque.flange, wheel.flangeR);
  connect(wheel.supportR, fixedR.flange);
  connect(wheel.supportT, fixedT.flange);
  connect(wheel.flangeT, mass.flange_a);""")
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=100)
    # a massless wheel: force on the mass tau/radius = 6 N; s measured from the support at 1 m
    np.testing.assert_allclose(r["mass.s"], 1 + 6/2*r.time**2/2, rtol=1e-6, atol=1e-9)
    # each support takes the reaction that balances its flange: tau into flangeR is +3 N.m,
    # the force into flangeT is -6 N (the mass's inertia)
    np.testing.assert_allclose(r["wheel.flangeR.tau"], 3, rtol=1e-9)
    np.testing.assert_allclose(r["wheel.supportR.tau"], -3, rtol=1e-9)
    np.testing.assert_allclose(r["wheel.supportT.f"], 6, rtol=1e-9)


def test_elasto_backlash_coasts_in_the_band_and_bounces_off_the_spring():
    for cls in ("ElastoBacklash", "ElastoBacklash2"):
        m = _compile(f"Bounce{cls}", f"""
  {R}Components.Fixed fixed;
  {R}Components.{cls} backlash(c=100, d=0, b=0.2, phi_rel0=0.05);
  {R}Components.Inertia inertia(J=1, phi(fixed=true, start=0.05), w(fixed=true, start=1));
equation
  connect(fixed.flange, backlash.flange_a);
  connect(backlash.flange_b, inertia.flange_a);""")
        r = m.simulate(stop_time=1, tolerance=1e-8, intervals=1000)
        t, w, phi = r.time, r["inertia.w"], r["inertia.phi"]
        # free inside the band (no torque) until contact at t = 0.1 s
        free = t < 0.099
        np.testing.assert_allclose(w[free], 1, rtol=1e-7)
        np.testing.assert_allclose(r["backlash.tau"][free], 0, atol=1e-9)
        # then half a period pi*sqrt(J/c) on the undamped spring, reaching 1/omega beyond the
        # band, and leaving it with the speed reversed
        omega, t_out = 10.0, 0.1 + np.pi/10
        assert abs(phi.max() - (0.15 + 1/omega)) < 1e-5, cls
        back = (t > t_out + 0.001) & (t < t_out + 0.199)
        np.testing.assert_allclose(w[back], -1, rtol=1e-5)


def _clutch_pair(fn_normalized: str) -> pml.Model:
    return _compile("ClutchPair", f"""
  {R}Components.Inertia J1(J=1, phi(fixed=true, start=0), w(fixed=true, start=10));
  {R}Components.Clutch clutch(fn_max=20, peak=1.1);
  {R}Components.Inertia J2(J=2, phi(fixed=true, start=0), w(fixed=true, start=0));
  Modelica.Blocks.Sources.Constant force(k={fn_normalized});
equation
  connect(J1.flange_b, clutch.flange_a);
  connect(clutch.flange_b, J2.flange_a);
  connect(force.y, clutch.f_normalized);""")


def test_clutch_slides_with_coulomb_friction_then_locks_at_the_common_speed():
    r = _clutch_pair("1").simulate(stop_time=1, tolerance=1e-8, intervals=1000)
    # sliding backward (w_rel = w2 - w1 < 0): the friction torque mu*fn = 0.5*20 = 10 N.m
    # brakes J1 and drives J2, so w_rel = -10 + 10*(1/1 + 1/2)*t reaches 0 at t = 2/3; then
    # the clutch is stuck and both turn at the momentum-conserving speed 10*1/(1 + 2)
    t_lock = 10/(10*1.5)
    slide, stuck = r.time < t_lock - 1e-6, r.time > t_lock + 1e-6
    np.testing.assert_allclose(r["J1.w"][slide], 10 - 10*r.time[slide], atol=1e-6)
    np.testing.assert_allclose(r["J2.w"][slide], 5*r.time[slide], atol=1e-6)
    np.testing.assert_allclose(r["J1.w"][stuck], 10/3, atol=1e-6)
    np.testing.assert_allclose(r["J2.w"][stuck], 10/3, atol=1e-6)
    assert set(r["clutch.mode"][slide]) == {-1.0}  # Backward
    assert set(r["clutch.mode"][stuck]) == {0.0}  # Stuck
    assert not r["clutch.locked"][slide].any() and r["clutch.locked"][stuck].all()
    assert not r["clutch.startForward"].any() and not r["clutch.startBackward"][1:].any()
    # stuck, nothing is transmitted any more (both turn freely together)
    np.testing.assert_allclose(r["clutch.tau"][stuck], 0, atol=1e-6)
    assert r.stats.events == 1  # the lock-in, nothing else


def test_open_clutches_at_rest_make_no_events():
    # J1 drags J2 through an engaged clutch until they lock; J3 and J4 hang on two open
    # clutches and stay at rest. The relations of the open clutches sit at zero up to
    # rounding (sa = 1e-38 and the like): flipping on that noise they made an event at
    # nearly every output point (this run did not finish in 120 s; CoupledClutches: R707)
    m = _compile("Chain", f"""
  {R}Components.Inertia J1(J=1, phi(fixed=true, start=0), w(fixed=true, start=10));
  {R}Components.Clutch c1(fn_max=20, peak=1.1);
  {R}Components.Inertia J2(J=2, phi(fixed=true, start=0), w(fixed=true, start=0));
  {R}Components.Clutch c2(fn_max=20, peak=1.1);
  {R}Components.Inertia J3(J=1, phi(fixed=true, start=0), w(fixed=true, start=0));
  {R}Components.Clutch c3(fn_max=20, peak=1.1);
  {R}Components.Inertia J4(J=1, phi(fixed=true, start=0), w(fixed=true, start=0));
  Modelica.Blocks.Sources.Constant on(k=1);
  Modelica.Blocks.Sources.Constant off(k=0);
equation
  connect(J1.flange_b, c1.flange_a);
  connect(c1.flange_b, J2.flange_a);
  connect(J2.flange_b, c2.flange_a);
  connect(c2.flange_b, J3.flange_a);
  connect(J3.flange_b, c3.flange_a);
  connect(c3.flange_b, J4.flange_a);
  connect(on.y, c1.f_normalized);
  connect(off.y, c2.f_normalized);
  connect(off.y, c3.f_normalized);""")
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=100)
    assert r.stats.events == 1  # the lock-in of c1 at t = 2/3
    np.testing.assert_allclose(r["J1.w"][-1], 10/3, atol=1e-6)
    np.testing.assert_allclose(r["J2.w"][-1], 10/3, atol=1e-6)
    np.testing.assert_allclose(r["J3.w"], 0, atol=1e-12)
    np.testing.assert_allclose(r["J4.w"], 0, atol=1e-12)
    assert set(r["c2.mode"]) == set(r["c3.mode"]) == {2.0}  # Free
