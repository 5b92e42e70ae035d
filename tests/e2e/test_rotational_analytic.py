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
