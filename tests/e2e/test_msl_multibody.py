"""The real MSL 4.1.0's MultiBody Elementary examples (issue 12: overdetermined connectors,
spec 9.4), against closed forms and invariants since there are no reference results for
them: the pendulum's small-angle period and its energy without the damper, the free body's
energy (springs, gravity, translation and rotation) and its orientation matrix staying a
rotation, the spring-mass system's two force laws. Skipped, saying why, where the MSL is not
at `../shared/msl-4.1.0` or `$PML_MSL`.

Where each of the 21 Elementary examples stands (branch overdet, measured with
`pml simulate --path ../shared/msl-4.1.0`, animation on):
- simulate (9): Pendulum, FreeBody, ForceAndTorque, PointGravity,
  PointGravityWithPointMasses, UserDefinedGravityField, SpringDamperSystem,
  SpringMassSystem, SpringWithMass;
- R704, the initial system singular (4: DoublePendulum, DoublePendulumInitTip,
  InitSpringConstant, PendulumWithSpringDamper): the static state selection keeps a
  z-velocity of a body as a fifth state of the planar double pendulum. In planar motion
  the z-components are constant, but the incidence sees every argument of the Frames
  functions (resolve1, planarRotation) and the joints' axis n (Evaluate=true in the MSL) is
  not folded, so a structurally valid, numerically singular set of dummy derivatives is
  chosen (structure/, not the connection graph: the same chain with a BodyBox runs);
- S505 (RollingWheel): stateSelect=always leaves too few dummy derivatives;
- F404 (RollingWheelSetPulling): the tableID of an ExternalObject table (the tables work);
- F409 (Surfaces): a function output whose size is an input's value
  (Vectors.relNodePositions(nNodes));
- R710 (ThreeSprings): a spring's e_a = r_rel_a/s is infinite at the initial guess;
- no result within 400 s on the shared machine (4, not diagnosed): HeatLosses,
  LineForceWithTwoMasses, PointGravityWithPointMasses2, RollingWheelSetDriving."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

import pymodelica_lite as pml

ROOT = Path(__file__).resolve().parents[2]
MSL = Path(os.environ.get("PML_MSL", ROOT.parent / "shared" / "msl-4.1.0"))
EX = "Modelica.Mechanics.MultiBody.Examples.Elementary."
G = 9.80665  # Modelica.Constants.g_n, the World's default

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def msl() -> list[str]:
    if not (MSL / "Modelica" / "package.mo").is_file():
        pytest.skip(f"the MSL 4.1.0 sources are not at {MSL} (set PML_MSL to the folder that "
                    "holds Modelica/package.mo)")
    return [str(MSL)]


def _rotation(r, prefix: str) -> np.ndarray:
    """The orientation matrices T (world to frame) of a frame over time: shape (n, 3, 3)."""
    return np.stack([np.stack([r[f"{prefix}.R.T[{i},{j}]"] for j in (1, 2, 3)], axis=-1)
                     for i in (1, 2, 3)], axis=-2)


def test_pendulum_swings_at_the_small_angle_period_and_keeps_its_energy(msl):
    # the body (m = 1, centre of mass 0.5 from the axis, I_33 = 0.001) hangs at
    # phi = -pi/2; 0.05 rad off it without the damper it swings as a physical pendulum
    m = pml.compile(EX + "Pendulum", path=msl)
    phi0 = 0.05
    r = m.simulate(parameters={"damper.d": 0.0, "rev.phi.start": -math.pi/2 + phi0},
                   tolerance=1e-9, intervals=500)
    L, mass, i33 = 0.5, 1.0, 0.001
    inertia = i33 + mass*L**2
    omega = math.sqrt(mass*G*L/inertia)*(1 - phi0**2/16)  # the first amplitude correction
    t = r.time
    assert t[-1] == pytest.approx(5.0)
    np.testing.assert_allclose(r["rev.phi"], -math.pi/2 + phi0*np.cos(omega*t), atol=2e-5)
    energy = 0.5*inertia*r["rev.w"]**2 + mass*G*L*np.sin(r["rev.phi"])
    np.testing.assert_allclose(energy, energy[0], atol=1e-7)
    # the orientation passed along the tree: the body's frame is the joint's, a rotation
    T = _rotation(r, "body.frame_a")
    np.testing.assert_allclose(T[:, 0, 0], np.cos(r["rev.phi"]), atol=1e-9)
    np.testing.assert_allclose(np.einsum("nij,nkj->nik", T, T), np.broadcast_to(np.eye(3),
                               T.shape), atol=1e-9)


def test_pendulum_with_its_damper_loses_energy_at_the_damping_rate(msl):
    r = pml.compile(EX + "Pendulum", path=msl).simulate(tolerance=1e-9, intervals=500)
    inertia, mgl = 0.001 + 0.25, G*0.5
    energy = 0.5*inertia*r["rev.w"]**2 + mgl*np.sin(r["rev.phi"])
    # dE/dt = -d w^2: the energy lost equals the damper's integrated power
    lost = np.concatenate([[0.0], np.cumsum(0.5*(r["rev.w"][1:]**2 + r["rev.w"][:-1]**2)
                                            * np.diff(r.time))])*0.1
    np.testing.assert_allclose(energy[0] - energy, lost, atol=2e-3*abs(energy[0]) + 1e-3)
    assert energy[-1] < energy[0]


def test_free_body_on_two_springs_keeps_its_energy(msl):
    r = pml.compile(EX + "FreeBody", path=msl).simulate(tolerance=1e-9, intervals=500)
    mass, c, r_cm = 1.0, 20.0, np.array([0.2, 0.0, 0.0])
    T = _rotation(r, "body.frame_a")
    np.testing.assert_allclose(np.einsum("nij,nkj->nik", T, T),
                               np.broadcast_to(np.eye(3), T.shape), atol=1e-7)
    r0 = np.stack([r[f"body.frame_a.r_0[{i}]"] for i in (1, 2, 3)], axis=-1)
    v0 = np.stack([r[f"body.body.v_0[{i}]"] for i in (1, 2, 3)], axis=-1)
    w_a = np.stack([r[f"body.body.w_a[{i}]"] for i in (1, 2, 3)], axis=-1)
    # the centre of mass in the world frame, and its velocity v0 + T' (w_a x r_CM)
    r_cm0 = r0 + np.einsum("nji,j->ni", T, r_cm)
    v_cm0 = v0 + np.einsum("nji,nj->ni", T, np.cross(w_a, r_cm))
    kinetic = 0.5*mass*np.sum(v_cm0**2, axis=1) + 0.5*np.sum(w_a**2, axis=1)  # I = 1
    potential = mass*G*r_cm0[:, 1] + 0.5*c*(r["spring1.s"]**2 + r["spring2.s"]**2)
    energy = kinetic + potential
    assert np.ptp(kinetic) > 0.1
    np.testing.assert_allclose(energy, energy[0], atol=1e-5)


def test_spring_mass_system_both_force_laws_give_the_closed_form(msl):
    # a 1 kg body on a c = 30 N/m spring (unstretched 0.1 m) along the world's gravity,
    # released at s = 0.1 from rest: once through the prismatic joint's flanges (p1), once
    # by a line force between the frames (p2)
    r = pml.compile(EX + "SpringMassSystem", path=msl).simulate(tolerance=1e-9,
                                                                intervals=500)
    omega, s_eq = math.sqrt(30.0), 0.1 + G/30.0
    closed = s_eq - (s_eq - 0.1)*np.cos(omega*r.time)
    np.testing.assert_allclose(r["p1.s"], closed, atol=1e-6)
    np.testing.assert_allclose(r["p2.s"], closed, atol=1e-6)
