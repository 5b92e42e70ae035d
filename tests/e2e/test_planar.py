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


# --------------------------------------------------------------------- pendulums

def _pendulum_energy(r, m=1.0, inertia=0.01, prefix="body"):
    v2 = r[f"{prefix}.v[1]"]**2 + r[f"{prefix}.v[2]"]**2
    return 0.5*m*v2 + 0.5*inertia*r[f"{prefix}.w"]**2 - m*G[1]*r[f"{prefix}.r[2]"]


@pytest.fixture(scope="module")
def pendulum():
    return pml.compile(PM + "Examples.Pendulum")


def test_pendulum_small_swings_have_the_small_angle_period(pendulum):
    # phi = -pi/2 hangs down; a swing of 0.01 rad about it
    r = pendulum.simulate(stop_time=10, intervals=10000, tolerance=1e-10,
                          parameters={"revolute.phi.start": -np.pi/2 + 0.01})
    theta = r["revolute.phi"] + np.pi/2
    t = r.time
    # upward zero crossings, linearly interpolated
    k = np.flatnonzero((theta[:-1] < 0) & (theta[1:] >= 0))
    crossings = t[k] - theta[k]*(t[k + 1] - t[k])/(theta[k + 1] - theta[k])
    period = np.mean(np.diff(crossings))
    L, m, inertia = 1.0, 1.0, 0.01
    small = 2*np.pi*np.sqrt((inertia + m*L**2)/(m*9.81*L))
    # the finite amplitude lengthens the period by theta0^2/16 (2.5e-6 here)
    assert len(crossings) >= 4
    assert period == pytest.approx(small*(1 + 0.01**2/16), rel=2e-6)
    assert np.max(np.abs(theta)) == pytest.approx(0.01, rel=1e-4)


def test_pendulum_released_horizontally_conserves_energy(pendulum):
    # released at phi = 0 (rod horizontal): it swings through half a circle
    for tol, bound in ((1e-6, 3e-3), (1e-8, 4e-5)):
        r = pendulum.simulate(tolerance=tol)
        e = _pendulum_energy(r)
        assert e[0] == pytest.approx(0, abs=1e-12)
        # measured drift over 5 s: 3.4e-3 J at tolerance 1e-6, 3.5e-5 J at 1e-8, of a
        # swing with m g L = 9.81 J
        assert np.max(np.abs(e - e[0])) < bound
    assert np.min(r["body.r[2]"]) == pytest.approx(-1.0, abs=1e-3)  # through the bottom
    # the angle stays the state (the rod's rotation matrix and the body's position are
    # solved from it with fixed pivots): no switching along the swing
    assert r.stats.state_switches == []
    assert np.max(r["revolute.phi"]) < 1e-6  # never above the start


def test_pendulum_hinge_carries_the_weight_at_rest(pendulum):
    r = pendulum.simulate(stop_time=1, parameters={"revolute.phi.start": -np.pi/2})
    np.testing.assert_allclose(r["body.r[1]"], 0, atol=1e-9)
    np.testing.assert_allclose(r["fixed.frame.fy"], -9.81, rtol=1e-9)  # the ground's cut force
    np.testing.assert_allclose(r["revolute.t"], 0, atol=1e-12)


def test_double_pendulum_conserves_energy():
    m = pml.compile(PM + "Examples.DoublePendulum")
    r = m.simulate(tolerance=1e-8)
    e = (_pendulum_energy(r, 1.0, 0.1, "body1") + _pendulum_energy(r, 0.5, 0.05, "body2"))
    # chaotic, so a test of the invariant only; measured drift 1.6e-5 J over 3 s
    assert np.max(np.abs(e - e[0])) < 1e-4
    assert np.ptp(r["revolute2.phi"]) > 0.5  # the lower arm really swings
    # the lower body stays at its rod's length from the hinge
    dx = r["body2.r[1]"] - r["body1.r[1]"]
    dy = r["body2.r[2]"] - r["body1.r[2]"]
    np.testing.assert_allclose(np.hypot(dx, dy), 0.8, atol=1e-9)


# --------------------------------------------------------------------- prismatic joint

def test_body_on_an_inclined_prismatic_joint_pushed_through_the_flange():
    m = pml.compile(PM + "Examples.SlidingBody")
    r = m.simulate(tolerance=1e-8)
    a = 15/2 - 9.81*np.sin(0.3)
    t = r.time
    np.testing.assert_allclose(r["prismatic.s"], t + a*t**2/2, atol=1e-7)
    np.testing.assert_allclose(r["prismatic.a"], a, atol=1e-7)
    # the body moves along the inclined axis
    np.testing.assert_allclose(r["body.r[1]"], np.cos(0.3)*r["prismatic.s"], atol=1e-9)
    np.testing.assert_allclose(r["body.r[2]"], np.sin(0.3)*r["prismatic.s"], atol=1e-9)
    np.testing.assert_allclose(r["prismatic.f"], 15, rtol=1e-9)
    # the normal force of the guide carries the rest of the weight, and the joint carries
    # the torque of the weight about the ground frame's origin
    np.testing.assert_allclose(r["fixed.frame.fx"]*-np.sin(0.3) + r["fixed.frame.fy"]*np.cos(0.3),
                               -2*9.81*np.cos(0.3), rtol=1e-7)


def test_prismatic_joint_without_flange_slides_freely():
    m = _compile("FreeSlide", f"""
  inner {PM}PlanarWorld planarWorld;
  {PM}Parts.Fixed fixed;
  {PM}Joints.Prismatic prismatic(r={{0, 2}}, s(fixed=true, start=1), v(fixed=true, start=0));
  {PM}Parts.Body body(m=2, I=0.1);
equation
  connect(fixed.frame, prismatic.frame_a);
  connect(prismatic.frame_b, body.frame_a);""")
    r = m.simulate(stop_time=1, tolerance=1e-8)
    # a vertical guide: free fall along it; r = {0, 2} only gives the direction
    np.testing.assert_allclose(r["prismatic.s"], 1 - 9.81*r.time**2/2, atol=1e-8)
    np.testing.assert_allclose(r["body.r[2]"], r["prismatic.s"], atol=1e-9)


def test_revolute_joint_driven_through_its_flange():
    m = _compile("Spin", f"""
  inner {PM}PlanarWorld planarWorld(g={{0, 0}});
  {PM}Parts.Fixed fixed(r={{1, 2}}, phi=0.2);
  {PM}Joints.Revolute revolute(useFlange=true, phi(fixed=true, start=0), w(fixed=true, start=0));
  {PM}Parts.Body body(m=3, I=0.5);
  Modelica.Mechanics.Rotational.Sources.ConstantTorque torque(tau_constant=2, useSupport=true);
equation
  connect(fixed.frame, revolute.frame_a);
  connect(revolute.frame_b, body.frame_a);
  connect(torque.flange, revolute.flange_a);
  connect(torque.support, revolute.support);""")
    r = m.simulate(stop_time=1, tolerance=1e-8)
    # the body sits on the axis: I der(w) = tau; its angle adds the ground's 0.2 rad
    np.testing.assert_allclose(r["revolute.phi"], 2/0.5*r.time**2/2, atol=1e-8)
    np.testing.assert_allclose(r["body.phi"], 0.2 + r["revolute.phi"], atol=1e-12)
    np.testing.assert_allclose(r["body.r[1]"], 1, atol=1e-12)
    np.testing.assert_allclose(r["fixed.frame.t"], -2, rtol=1e-9)  # the reaction on the ground


# --------------------------------------------------------------------- sensors and sources

def test_absolute_and_relative_sensors_on_a_spinning_thrown_body():
    W = "Modelica.Mechanics.MultiBody.Types."
    m = _compile("Measured", f"""
  inner {PM}PlanarWorld planarWorld;
  {PM}Parts.Body body(m=1, I=0.1, r(each fixed=true, start={{1, 2}}),
    v(each fixed=true, start={{3, 4}}), phi(fixed=true, start=0.5), w(fixed=true, start=2));
  {PM}Parts.Fixed fixed(r={{-1, 0}}, phi=0.4);
  {PM}Sensors.AbsolutePosition posWorld(resolveInFrame={W}ResolveInFrameA.world);
  {PM}Sensors.AbsolutePosition posA;
  {PM}Sensors.AbsoluteVelocity velWorld(resolveInFrame={W}ResolveInFrameA.world);
  {PM}Sensors.AbsoluteVelocity velA;
  {PM}Sensors.AbsoluteAcceleration accWorld(resolveInFrame={W}ResolveInFrameA.world);
  {PM}Sensors.AbsoluteAcceleration accA;
  {PM}Sensors.AbsoluteVelocity velResolved(resolveInFrame={W}ResolveInFrameA.frame_resolve);
  {PM}Sensors.RelativePosition relPos;
  {PM}Sensors.RelativeVelocity relVel;
  {PM}Sensors.RelativeVelocity relVelWorld(resolveInFrame={W}ResolveInFrameAB.world);
equation
  connect(body.frame_a, posWorld.frame_a);
  connect(body.frame_a, posA.frame_a);
  connect(body.frame_a, velWorld.frame_a);
  connect(body.frame_a, velA.frame_a);
  connect(body.frame_a, accWorld.frame_a);
  connect(body.frame_a, accA.frame_a);
  connect(body.frame_a, velResolved.frame_a);
  connect(fixed.frame, velResolved.frame_resolve);
  connect(fixed.frame, relPos.frame_a);
  connect(body.frame_a, relPos.frame_b);
  connect(fixed.frame, relVel.frame_a);
  connect(body.frame_a, relVel.frame_b);
  connect(fixed.frame, relVelWorld.frame_a);
  connect(body.frame_a, relVelWorld.frame_b);""")
    r = m.simulate(stop_time=1, tolerance=1e-10)
    t = r.time
    x, y, phi = 1 + 3*t, 2 + 4*t - 9.81*t**2/2, 0.5 + 2*t
    vx, vy = 3 + 0*t, 4 - 9.81*t
    c, s = np.cos(phi), np.sin(phi)
    np.testing.assert_allclose(r["posWorld.r[1]"], x, atol=1e-7)
    np.testing.assert_allclose(r["posWorld.r[2]"], y, atol=1e-7)
    np.testing.assert_allclose(r["posWorld.r[3]"], phi, atol=1e-7)
    np.testing.assert_allclose(r["posA.r[1]"], c*x + s*y, atol=1e-7)
    np.testing.assert_allclose(r["posA.r[2]"], -s*x + c*y, atol=1e-7)
    np.testing.assert_allclose(r["posA.r[3]"], 0, atol=1e-12)
    np.testing.assert_allclose(r["velWorld.v[1]"], vx, atol=1e-7)
    np.testing.assert_allclose(r["velWorld.v[2]"], vy, atol=1e-7)
    np.testing.assert_allclose(r["velA.v[1]"], c*vx + s*vy, atol=1e-7)
    np.testing.assert_allclose(r["velA.v[2]"], -s*vx + c*vy, atol=1e-7)
    np.testing.assert_allclose(r["velA.v[3]"], 2, atol=1e-7)
    np.testing.assert_allclose(r["accWorld.a[1]"], 0, atol=1e-6)
    np.testing.assert_allclose(r["accWorld.a[2]"], -9.81, atol=1e-6)
    np.testing.assert_allclose(r["accA.a[1]"], -9.81*s, atol=1e-6)
    np.testing.assert_allclose(r["accA.a[2]"], -9.81*c, atol=1e-6)
    np.testing.assert_allclose(r["accA.a[3]"], 0, atol=1e-6)
    # resolved in the fixed frame, turned by 0.4 rad
    np.testing.assert_allclose(r["velResolved.v[1]"], np.cos(0.4)*vx + np.sin(0.4)*vy, atol=1e-7)
    np.testing.assert_allclose(r["velResolved.v[2]"], -np.sin(0.4)*vx + np.cos(0.4)*vy, atol=1e-7)
    # relative to the fixed frame at (-1, 0), turned by 0.4 rad
    ca, sa = np.cos(0.4), np.sin(0.4)
    np.testing.assert_allclose(r["relPos.r_rel[1]"], ca*(x + 1) + sa*y, atol=1e-7)
    np.testing.assert_allclose(r["relPos.r_rel[2]"], -sa*(x + 1) + ca*y, atol=1e-7)
    np.testing.assert_allclose(r["relPos.r_rel[3]"], phi - 0.4, atol=1e-7)
    np.testing.assert_allclose(r["relVel.v_rel[1]"], ca*vx + sa*vy, atol=1e-7)
    np.testing.assert_allclose(r["relVel.v_rel[3]"], 2, atol=1e-7)
    np.testing.assert_allclose(r["relVelWorld.v_rel[2]"], vy, atol=1e-7)
    # the sensors take no force: the body flies freely
    np.testing.assert_allclose(r["body.frame_a.fy"], 0, atol=1e-9)


def test_relative_velocity_seen_from_a_turning_frame():
    # a body fixed to a turning rod: at rest as seen from the rod's frame
    m = _compile("Turning", f"""
  inner {PM}PlanarWorld planarWorld(g={{0, 0}});
  {PM}Parts.Body hub(m=1, I=1, r(each fixed=true, start={{0, 0}}),
    v(each fixed=true, start={{0, 0}}), phi(fixed=true, start=0), w(fixed=true, start=3));
  {PM}Parts.FixedTranslation rod(r={{2, 0}});
  {PM}Parts.Body tip(m=1, I=0.1);
  {PM}Sensors.RelativeVelocity relVel;
  {PM}Sensors.RelativeVelocity relVelWorld(
    resolveInFrame=Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.world);
equation
  connect(hub.frame_a, rod.frame_a);
  connect(rod.frame_b, tip.frame_a);
  connect(hub.frame_a, relVel.frame_a);
  connect(tip.frame_a, relVel.frame_b);
  connect(hub.frame_a, relVelWorld.frame_a);
  connect(tip.frame_a, relVelWorld.frame_b);""")
    r = m.simulate(stop_time=1, tolerance=1e-10)
    np.testing.assert_allclose(r["relVel.v_rel[1]"], 0, atol=1e-7)
    np.testing.assert_allclose(r["relVel.v_rel[2]"], 0, atol=1e-7)
    np.testing.assert_allclose(r["relVel.v_rel[3]"], 0, atol=1e-7)
    # the free system spins uniformly about its centre of mass (1, 0): w = 3 for ever
    np.testing.assert_allclose(r["hub.w"], 3, atol=1e-6)


def test_world_torque_and_relative_force_between_two_bodies():
    m = _compile("Pushing", f"""
  inner {PM}PlanarWorld planarWorld(g={{0, 0}});
  {PM}Parts.Body a(m=2, I=1, r(each fixed=true, start={{0, 0}}),
    v(each fixed=true, start={{0, 0}}), phi(fixed=true, start=0), w(fixed=true, start=0));
  {PM}Parts.Body b(m=1, I=0.5, r(each fixed=true, start={{1, 1}}),
    v(each fixed=true, start={{0, 0}}), phi(fixed=true, start=0), w(fixed=true, start=0));
  {PM}Sources.RelativeForce push(
    resolveInFrame=Modelica.Mechanics.MultiBody.Types.ResolveInFrameAB.world);
  {PM}Sources.WorldTorque spin;
  Modelica.Blocks.Sources.Constant fx(k=4), fy(k=0), tz(k=0), tau(k=1.5);
equation
  connect(a.frame_a, push.frame_a);
  connect(b.frame_a, push.frame_b);
  connect(fx.y, push.force[1]);
  connect(fy.y, push.force[2]);
  connect(tz.y, push.force[3]);
  connect(tau.y, spin.tau);
  connect(spin.frame_b, b.frame_a);""")
    r = m.simulate(stop_time=1, tolerance=1e-10)
    t = r.time
    # 4 N along x on b, its reaction on a; the moment of the pair r_ab x f acts on a
    np.testing.assert_allclose(r["b.r[1]"], 1 + 4/1*t**2/2, atol=1e-7)
    np.testing.assert_allclose(r["a.r[1]"], -4/2*t**2/2, atol=1e-7)
    np.testing.assert_allclose(r["b.phi"], 1.5/0.5*t**2/2, atol=1e-7)
    # r_ab = (1 + 3 t^2, 1): the reaction -f at a with the couple's moment r_ab x f = -4
    np.testing.assert_allclose(r["a.w"], 4/1*t, atol=1e-6)
    # momentum is conserved by the pair
    np.testing.assert_allclose(2*r["a.v[1]"] + r["b.v[1]"], 0, atol=1e-7)


# --------------------------------------------------------------------- across packages

def test_motor_driven_cart_balances_its_energy():
    # the example with the supplied energy and the resistor's heat integrated by the solver
    m = _compile("CartEnergy", f"""
  extends {PM}Examples.MotorDrivenCart;
  Real supplied(start=0, fixed=true) "Energy from the battery";
  Real heat(start=0, fixed=true) "Energy turned into heat by the resistor";
equation
  der(supplied) = source.v*source.i;
  der(heat) = resistor.v*resistor.i;""")
    r = m.simulate(tolerance=1e-8)
    i, w_rotor = r["inductor.i"], r["rotor.w"]
    stored = (0.5*0.01*i**2 + 0.5*1e-3*w_rotor**2 + 0.5*2e-3*r["axle.w"]**2
              + 0.5*20*(r["cart.v[1]"]**2 + r["cart.v[2]"]**2)
              + 20*9.81*r["cart.r[2]"])
    assert stored[-1] > 100  # the cart really climbs
    # source.i flows from p to n inside the source: the battery delivers -v*i
    np.testing.assert_allclose(-r["supplied"] - r["heat"], stored, atol=1e-6*stored[-1])
    # kinematics through gear and wheel: v = radius*w_rotor/ratio
    np.testing.assert_allclose(r["guide.v"], 0.1*w_rotor/10, atol=1e-9)
    np.testing.assert_allclose(r["cart.r[2]"], np.sin(0.1)*r["guide.s"], atol=1e-9)


def test_spring_damper_oscillates_along_x_and_rings_down_in_angle():
    m = _compile("Bounce", f"""
  inner {PM}PlanarWorld planarWorld(g={{0, 0}});
  {PM}Parts.Fixed fixed;
  {PM}Parts.SpringDamper spring(c_x=100, c_y=400, c_phi=10, d_x=0, d_y=0, d_phi=2,
    s_relx0=1, s_rely0=0);
  {PM}Parts.Body body(m=4, I=0.5, r(each fixed=true, start={{1.1, 0}}),
    v(each fixed=true, start={{0, 0}}), phi(fixed=true, start=0.2), w(fixed=true, start=0));
equation
  connect(fixed.frame, spring.frame_a);
  connect(spring.frame_b, body.frame_a);""")
    r = m.simulate(stop_time=3, tolerance=1e-10, intervals=300)
    t = r.time
    # undamped along x about the unstretched length 1: omega = sqrt(c/m) = 5
    np.testing.assert_allclose(r["body.r[1]"], 1 + 0.1*np.cos(5*t), atol=1e-7)
    np.testing.assert_allclose(r["body.r[2]"], 0, atol=1e-9)
    # the angle: I phi'' + d phi' + c phi = 0 (underdamped: zeta = 2/(2 sqrt(10*0.5)))
    wn, zeta = np.sqrt(10/0.5), 2/(2*np.sqrt(10*0.5))
    wd = wn*np.sqrt(1 - zeta**2)
    phi = 0.2*np.exp(-zeta*wn*t)*(np.cos(wd*t) + zeta/np.sqrt(1 - zeta**2)*np.sin(wd*t))
    np.testing.assert_allclose(r["body.phi"], phi, atol=1e-7)
