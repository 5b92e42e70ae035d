"""PlanarMechanics (issue 10) against closed forms and invariants: a free body, several
bodies rigidly joined to one (the boat's components on its hull: index reduction), compared
with the single body of the summed mass and inertia and with the closed-form motion of the
centre of mass."""

from __future__ import annotations

import numpy as np
import pytest

import pymodelica_lite as pml

G = np.array([0.0, -9.81])
PM = "PlanarMechanics."

pytestmark = pytest.mark.slow


def _compile(name: str, body: str) -> pml.Model:
    return pml.compile(name, source=f"model {name}\n{body}\nend {name};\n")


def test_free_body_flies_on_a_parabola_and_spins_uniformly():
    m = pml.compile(PM + "Examples.FreeBody")
    r = m.simulate(tolerance=1e-8)
    t = r.time
    assert t[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(r["body.r[1]"], 1.0*t, atol=1e-8)
    np.testing.assert_allclose(r["body.r[2]"], 5.0*t + G[1]*t**2/2, atol=1e-8)
    np.testing.assert_allclose(r["body.v[2]"], 5.0 + G[1]*t, atol=1e-8)
    np.testing.assert_allclose(r["body.a[2]"], G[1], atol=1e-8)
    np.testing.assert_allclose(r["body.phi"], 10.0*t, atol=1e-8)
    np.testing.assert_allclose(r["body.frame_a.fx"], 0, atol=1e-12)


def test_gravity_comes_from_the_world():
    m = _compile("MoonFall", f"""
  inner {PM}PlanarWorld planarWorld(g={{0.5, -1.62}});
  {PM}Parts.Body body(m=3, I=1, r(each fixed=true, start={{0, 10}}),
    v(each fixed=true, start={{0, 0}}), phi(fixed=true), w(fixed=true));""")
    r = m.simulate(stop_time=2, tolerance=1e-8)
    np.testing.assert_allclose(r["body.r[1]"], 0.5*r.time**2/2, atol=1e-8)
    np.testing.assert_allclose(r["body.r[2]"], 10 - 1.62*r.time**2/2, atol=1e-8)


# --------------------------------------------------------------------- rigidly joined bodies

PARTS = {"hull": (10.0, 2.0, (0.0, 0.0)), "motor": (3.0, 0.05, (1.0, 0.2)),
         "battery": (5.0, 0.1, (-0.4, -0.3)), "panel": (2.0, 0.3, (0.0, 0.6))}
F, TAU = np.array([20.0, 150.0]), 3.0
V0, W0 = np.array([1.0, 0.0]), 0.5


def _summed():
    mass = sum(m for m, _, _ in PARTS.values())
    com = sum(m*np.array(p) for m, _, p in PARTS.values())/mass
    inertia = sum(i + m*np.sum((np.array(p) - com)**2) for m, i, p in PARTS.values())
    return mass, com, inertia


@pytest.fixture(scope="module")
def joined():
    m = pml.compile(PM + "Examples.RigidlyJoinedBodies")
    return m.simulate(tolerance=1e-10)


def test_rigidly_joined_bodies_keep_their_places_on_the_hull(joined):
    r = joined
    c, s = np.cos(r["hull.phi"]), np.sin(r["hull.phi"])
    for name, (_, _, (px, py)) in PARTS.items():
        np.testing.assert_allclose(r[f"{name}.r[1]"], r["hull.r[1]"] + c*px - s*py, atol=1e-9)
        np.testing.assert_allclose(r[f"{name}.r[2]"], r["hull.r[2]"] + s*px + c*py, atol=1e-9)
        np.testing.assert_allclose(r[f"{name}.phi"], r["hull.phi"], atol=1e-12)


def test_the_centre_of_mass_of_joined_bodies_moves_in_closed_form(joined):
    r = joined
    mass, com0, _ = _summed()
    com = sum(m*np.vstack([r[f"{n}.r[1]"], r[f"{n}.r[2]"]]) for n, (m, _, _) in PARTS.items())
    com = com/mass
    vcom0 = V0 + W0*np.array([-com0[1], com0[0]])  # v0 + w0 x c0 at phi = 0
    t = r.time
    expect = com0[:, None] + vcom0[:, None]*t + (F/mass + G)[:, None]*t**2/2
    np.testing.assert_allclose(com, expect, atol=1e-6)


def test_joined_bodies_move_as_one_body_with_the_summed_mass_and_inertia(joined):
    mass, com0, inertia = _summed()
    # the single body sits at the centre of mass; the hull's frame is a point fixed to it
    vcom0 = V0 + W0*np.array([-com0[1], com0[0]])
    ref = _compile("OneBody", f"""
  inner {PM}PlanarWorld planarWorld;
  {PM}Parts.Body body(m={mass}, I={inertia},
    r(each fixed=true, start={{{com0[0]}, {com0[1]}}}),
    v(each fixed=true, start={{{vcom0[0]}, {vcom0[1]}}}),
    phi(fixed=true, start=0), w(fixed=true, start={W0}));
  {PM}Parts.FixedTranslation toHull(r={{{-com0[0]}, {-com0[1]}}});
  {PM}Sources.WorldForce thrust(
    resolveInFrame=Modelica.Mechanics.MultiBody.Types.ResolveInFrameB.world);
  Modelica.Blocks.Sources.Constant fx(k={F[0]}), fy(k={F[1]}), tz(k={TAU});
equation
  connect(body.frame_a, toHull.frame_a);
  connect(toHull.frame_b, thrust.frame_b);
  connect(fx.y, thrust.force[1]);
  connect(fy.y, thrust.force[2]);
  connect(tz.y, thrust.force[3]);""").simulate(stop_time=2, intervals=200, tolerance=1e-10)
    r = joined
    np.testing.assert_allclose(r.time, ref.time)
    np.testing.assert_allclose(r["hull.phi"], ref["body.phi"], atol=1e-6)
    np.testing.assert_allclose(r["hull.w"], ref["body.w"], atol=1e-6)
    np.testing.assert_allclose(r["hull.r[1]"], ref["toHull.frame_b.x"], atol=1e-6)
    np.testing.assert_allclose(r["hull.r[2]"], ref["toHull.frame_b.y"], atol=1e-6)
    # the force and torque really turn the body: not a trivial rotation
    assert np.ptp(ref["body.w"]) > 0.1
