"""High-index models after index reduction and state selection: the Cartesian pendulum
(index 3), two inertias joined by an ideal gear (bundled Rotational components and plain
equations) and three point masses rigidly attached to one frame. Truth: the constraint
itself, conserved energy, the pendulum's equation in its angle (integrated by scipy), and
closed-form solutions written from the physics."""

from __future__ import annotations

import numpy as np
import pytest
from e2e_models import compile_model
from scipy.integrate import solve_ivp

L, MASS, G = 1.5, 2.0, 9.81


def _angle_solution(t: np.ndarray) -> np.ndarray:
    """theta(t) (from the downward vertical) of the same pendulum: theta'' = -(g/L) sin(theta),
    theta(0) = asin(x0/L) with x0 = 1 (mass on the lower half), theta'(0) = 0."""
    th0 = np.arcsin(1.0/L)
    sol = solve_ivp(lambda _, z: [z[1], -G/L*np.sin(z[0])], (t[0], t[-1]), [th0, 0.0],
                    t_eval=t, rtol=1e-12, atol=1e-12, method="DOP853")
    assert sol.success
    return sol.y[0]


def _check_pendulum(r) -> None:
    x, y, vx, vy = r["x"], r["y"], r["vx"], r["vy"]
    assert r.time[-1] == pytest.approx(10.0)
    assert np.max(np.abs(x**2 + y**2 - L**2)) < 1e-6
    energy = 0.5*MASS*(vx**2 + vy**2) + MASS*G*y
    e0 = MASS*G*(-np.sqrt(L**2 - 1.0))  # at rest, x = 1 on the lower half
    assert energy[0] == pytest.approx(e0, abs=1e-9)
    assert np.max(np.abs(energy - e0)) < 1e-5*MASS*G*L
    th = _angle_solution(r.time)
    np.testing.assert_allclose(x, L*np.sin(th), atol=1e-5)
    np.testing.assert_allclose(y, -L*np.cos(th), atol=1e-5)
    # the rod force: x*x'' + y*y'' = -(vx^2 + vy^2) on the constraint, so the equations of
    # motion give lambda*L^2 = m*(vx^2 + vy^2 - g*y)
    np.testing.assert_allclose(r["lambda"], MASS*(vx**2 + vy**2 - G*y)/L**2, rtol=1e-5,
                               atol=1e-5)


def test_cartesian_pendulum_constraint_and_energy():
    """No stateSelect: (y, vy) as states would be singular at the bottom of the swing
    (x = 0); whatever pml selects, the run must stay on the constraint."""
    m = compile_model("CartesianPendulum")
    r = m.simulate(stop_time=10, tolerance=1e-8, intervals=1000)
    _check_pendulum(r)


def test_cartesian_pendulum_with_prefer_constraint_and_energy():
    m = compile_model("CartesianPendulumPrefer")
    assert set(m.states) == {"x", "vx"}  # stateSelect = prefer honoured, 2 states of 4
    r = m.simulate(stop_time=10, tolerance=1e-8, intervals=1000)
    _check_pendulum(r)


def test_looping_pendulum_stays_on_the_constraint():
    """Started at the bottom (x = 0) with vx = 8 m/s > sqrt(4*g*L), the mass loops: x = 0
    and y = 0 both occur, so no static pair of states serves the run. pml must either
    switch states or stop with a clear error, never drift; here it has to follow
    theta'' = -(g/L)*sin(theta), theta(0) = 0, theta'(0) = 8/L."""
    m = compile_model("LoopingPendulum")
    r = m.simulate(stop_time=5, tolerance=1e-8, intervals=500)
    x, y, vx, vy = r["x"], r["y"], r["vx"], r["vy"]
    assert np.max(np.abs(x**2 + y**2 - 1.0)) < 1e-6
    energy = 0.5*(vx**2 + vy**2) + G*y  # per unit mass
    assert np.max(np.abs(energy - (0.5*64 - G))) < 1e-5*0.5*64  # relative to the initial KE
    sol = solve_ivp(lambda _, z: [z[1], -G*np.sin(z[0])], (0, 5), [0.0, 8.0], t_eval=r.time,
                    rtol=1e-12, atol=1e-12, method="DOP853")
    np.testing.assert_allclose(x, np.sin(sol.y[0]), atol=1e-4)
    np.testing.assert_allclose(y, -np.cos(sol.y[0]), atol=1e-4)
    assert np.ptp(np.unwrap(np.arctan2(x, -y))) > 4*np.pi  # it really loops, twice or more


def _gear_solution(t: np.ndarray):
    """(J1*ratio^2 + J2)*phi2'' = ratio*tau - c*phi2 with phi2(0) = 0.1, w2(0) = 0.5."""
    ratio, J1, J2, c, tau = 3.0, 0.2, 1.5, 60.0, 4.0
    om = np.sqrt(c/(J1*ratio**2 + J2))
    p_inf = ratio*tau/c
    phi2 = p_inf + (0.1 - p_inf)*np.cos(om*t) + 0.5/om*np.sin(om*t)
    w2 = -(0.1 - p_inf)*om*np.sin(om*t) + 0.5*np.cos(om*t)
    return ratio, phi2, w2


@pytest.mark.parametrize("name, phi1, w1, phi2, w2", [
    ("GearInertiasMsl", "inertia1.phi", "inertia1.w", "inertia2.phi", "inertia2.w"),
    ("GearInertiasPlain", "phi1", "w1", "phi2", "w2"),
])
def test_two_inertias_with_ideal_gear(name, phi1, w1, phi2, w2):
    m = compile_model(name)
    assert len(m.states) == 2  # four differentiated variables, two states after reduction
    r = m.simulate(stop_time=3, tolerance=1e-8, intervals=300)
    ratio, p2, v2 = _gear_solution(r.time)
    np.testing.assert_allclose(r[phi2], p2, atol=1e-6)
    np.testing.assert_allclose(r[w2], v2, atol=1e-5)
    np.testing.assert_allclose(r[phi1], ratio*p2, atol=3e-6)
    np.testing.assert_allclose(r[w1], ratio*v2, atol=3e-5)


def test_gear_torques_msl():
    """The gear passes ratio times the torque: flange_b.tau = -ratio*flange_a.tau, and the
    motor inertia's balance J1*a1 = tau + (torque of the gear on it)."""
    m = compile_model("GearInertiasMsl")
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=100)
    np.testing.assert_allclose(r["gear.flange_b.tau"], -3.0*r["gear.flange_a.tau"], rtol=1e-9)
    np.testing.assert_allclose(0.2*r["inertia1.a"], 4.0 - r["gear.flange_a.tau"], atol=1e-6)


def test_rigidly_attached_masses_accelerate_by_total_force_over_total_mass():
    masses = np.array([1.0, 2.5, 0.5])
    M = masses.sum()
    Fx, Fy = 12.0, 60.0
    ax, ay = Fx/M, Fy/M - G  # m_total * a = F + m_total * g
    offsets = [(0.0, 0.0), (0.4, -0.2), (-0.3, 0.5)]
    m = compile_model("RigidMasses")
    assert len(m.states) == 4  # one rigid body in the plane: 2 positions, 2 velocities
    r = m.simulate(stop_time=2, tolerance=1e-8, intervals=200)
    t = r.time
    for i, (dx, dy) in enumerate(offsets, start=1):
        np.testing.assert_allclose(r[f"vx{i}"], 1.0 + ax*t, atol=1e-7)
        np.testing.assert_allclose(r[f"vy{i}"], -0.5 + ay*t, atol=1e-7)
        np.testing.assert_allclose(r[f"x{i}"], dx + 1.0*t + 0.5*ax*t**2, atol=1e-7)
        np.testing.assert_allclose(r[f"y{i}"], dy - 0.5*t + 0.5*ay*t**2, atol=1e-7)
        # the frame pushes each mass with its share of the applied force
        np.testing.assert_allclose(r[f"fx{i}"], masses[i - 1]*Fx/M, rtol=1e-7)
        np.testing.assert_allclose(r[f"fy{i}"], masses[i - 1]*Fy/M, rtol=1e-7)
    np.testing.assert_allclose(r["xf"], t + 0.5*ax*t**2, atol=1e-7)
