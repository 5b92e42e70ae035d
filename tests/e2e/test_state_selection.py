"""Run-time state selection (issue 9, section 1): static blocks chosen once, dynamic ones
checked cheaply, the results those of the hand-written equations.

Truth: the relative-state chain's ODE in absolute coordinates (integrated by scipy), the
pendulum's conserved energy, and the number of selection-Jacobian evaluations a run makes
(`SimStats.selection_jacobians`, `selection_entries`): the old selection evaluated the dense
Jacobian of the whole residual at every output point."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import pymodelica_lite as pml

N, M, C, D, G = 5, 1.0, 100.0, 2.0, 9.81


def _relchain(n: int) -> str:
    """Masses joined by a Spring and a Damper written as the standard library writes them
    (`s_rel = flange_b.s - flange_a.s; v_rel = der(s_rel); f = d*v_rel`), no stateSelect."""
    return f"""package RelChain
  connector Flange
    Real s;
    flow Real f;
  end Flange;
  model Mass
    Flange flange_a, flange_b;
    Real s(start = 0, fixed = true);
    Real v(start = 0, fixed = true);
  equation
    flange_a.s = s;
    flange_b.s = s;
    v = der(s);
    {M} * der(v) = flange_a.f + flange_b.f + {M} * {G};
  end Mass;
  model Spring
    Flange flange_a, flange_b;
    Real s_rel;
    Real f;
  equation
    s_rel = flange_b.s - flange_a.s;
    f = {C} * s_rel;
    flange_b.f = f;
    flange_a.f = -f;
  end Spring;
  model Damper
    Flange flange_a, flange_b;
    Real s_rel;
    Real v_rel;
    Real f;
  equation
    s_rel = flange_b.s - flange_a.s;
    v_rel = der(s_rel);
    f = {D} * v_rel;
    flange_b.f = f;
    flange_a.f = -f;
  end Damper;
  model Fixed
    Flange flange;
  equation
    flange.s = 0;
  end Fixed;
  model Test
    Fixed fixed;
    Mass mass[{n}];
    Spring spring[{n}];
    Damper damper[{n}];
  equation
    connect(fixed.flange, spring[1].flange_a);
    connect(fixed.flange, damper[1].flange_a);
    for k in 1:{n} loop
      connect(spring[k].flange_b, mass[k].flange_a);
      connect(damper[k].flange_b, mass[k].flange_a);
    end for;
    for k in 1:{n} - 1 loop
      connect(mass[k].flange_b, spring[k + 1].flange_a);
      connect(mass[k].flange_b, damper[k + 1].flange_a);
    end for;
  end Test;
end RelChain;
"""


@pytest.fixture(scope="module")
def relchain():
    return pml.compile("RelChain.Test", source=_relchain(N))


def _hand_ode(t: np.ndarray) -> np.ndarray:
    """The same chain in absolute coordinates: s_k'' = (f_{k+1} - f_k)/m + g with
    f_k = c*(s_k - s_{k-1}) + d*(v_k - v_{k-1}), s_0 = v_0 = 0, f_{N+1} = 0."""
    def rhs(_, y):
        s, v = y[:N], y[N:]
        f = C * np.diff(s, prepend=0.0) + D * np.diff(v, prepend=0.0)
        return np.concatenate([v, (np.append(f[1:], 0.0) - f) / M + G])

    sol = solve_ivp(rhs, (t[0], t[-1]), np.zeros(2 * N), t_eval=t, rtol=1e-12, atol=1e-12,
                    method="DOP853")
    assert sol.success
    return sol.y[:N]


def test_relative_state_chain_equals_its_hand_written_ode(relchain):
    r = relchain.simulate(stop_time=3, intervals=300, tolerance=1e-10)
    s = _hand_ode(r.time)
    for k in range(N):
        np.testing.assert_allclose(r[f"mass[{k + 1}].s"], s[k], atol=1e-6)
        # the relative states, whatever pml chose, are the differences of the absolute ones
        prev = s[k - 1] if k else 0.0
        np.testing.assert_allclose(r[f"damper[{k + 1}].s_rel"], s[k] - prev, atol=1e-6)


def test_relative_state_chain_is_N_static_blocks_chosen_once():
    """Each damper's differentiated constraint is its own block of one constraint with a
    constant Jacobian: one choice after initialization, none along the run, however many
    output points (the old selection: a dense Jacobian at each of them). The choice
    depends on the parameters only, so a later run with the same values reuses it and
    one with other values chooses again, once."""
    relchain = pml.compile("RelChain.Test", source=_relchain(N))  # a fresh selector
    sel = relchain.compiled.selector
    assert sel is not None and len(sel.blocks) == N
    assert all(b.static and len(b.levels) == 1 and len(b.levels[0].eqs) == 1
               for b in sel.blocks)
    assert not sel.dynamic
    for intervals, evaluated in ((50, 1), (2000, 0)):
        r = relchain.simulate(stop_time=1, intervals=intervals, tolerance=1e-6)
        assert r.stats.selection_jacobians == evaluated
        assert r.stats.selection_entries <= 3 * N * evaluated  # the blocks' nonzeros, once


GEAR = """model Gear
  parameter Real J1 = 0.2, J2 = 1.5, ratio = 3.0, c = 60.0, tau = 4.0;
  Real phi1, w1, phi2(start = 0.1, fixed = true), w2(start = 0.5, fixed = true);
  Real t1, t2;
equation
  der(phi1) = w1;
  der(phi2) = w2;
  J1*der(w1) = tau + t1;
  J2*der(w2) = t2 - c*phi2;
  phi1 = ratio*phi2;
  t2 = -ratio*t1;
end Gear;
"""


def test_static_choice_is_remembered_per_parameter_values():
    """An ideal gear's constraint phi1 = ratio*phi2 has a Jacobian of parameters only: its
    choice is made at the first run, reused by a run with the same parameter values and
    made again when a parameter changes; each run equals the closed form
    phi2 = phi_eq + (phi2(0) - phi_eq) cos(wt) + w2(0)/w sin(wt),
    w^2 = c/(J1 ratio^2 + J2), phi_eq = ratio tau/c."""
    m = pml.compile("Gear", source=GEAR)
    for ratio, evaluated in ((3.0, 1), (3.0, 0), (2.0, 1), (3.0, 0)):
        r = m.simulate(stop_time=2, intervals=200, tolerance=1e-9,
                       parameters={"ratio": ratio})
        assert r.stats.selection_jacobians == evaluated
        w = np.sqrt(60.0 / (0.2 * ratio ** 2 + 1.5))
        eq = ratio * 4.0 / 60.0
        want = eq + (0.1 - eq) * np.cos(w * r.time) + 0.5 / w * np.sin(w * r.time)
        np.testing.assert_allclose(r["phi2"], want, atol=1e-6)
        np.testing.assert_allclose(r["phi1"], ratio * want, atol=1e-6)


def _energy(r, mass=1.0, g=9.81):
    return 0.5 * mass * (r["vx"] ** 2 + r["vy"] ** 2) + mass * g * r["y"]


def test_pendulum_energy_is_conserved_across_state_switches():
    """The looping pendulum (L = 1, m = 1) needs (x, vx) near y = 0 and (y, vy) near x = 0:
    the states switch several times, and the energy is the same before and after each
    switch and over the whole run."""
    m = pml.compile("LoopingPendulum", file=_model("LoopingPendulum"))
    r = m.simulate(stop_time=5, tolerance=1e-8, intervals=500)
    switches = r.stats.state_switches
    assert len(switches) >= 4
    assert {s for _, s in switches} == {("x", "vx"), ("y", "vy")}
    e = _energy(r)
    e0 = 0.5 * 64 - 9.81
    assert np.max(np.abs(e - e0)) < 1e-5 * 32
    for t_switch, _ in switches:
        k = int(np.searchsorted(r.time, t_switch))
        window = e[max(k - 3, 0):k + 4]
        # measured: up to 3.5e-5 near the switches to (y, vy) at the top of the loop, the
        # same before and after the block-wise selection (the local error there)
        assert np.ptp(window) < 2e-6 * 32, f"energy jumps at the switch at t = {t_switch}"


def test_pendulum_selection_evaluates_its_own_block_only():
    """Along the run only the dynamic block's few Jacobian entries are evaluated at each
    output point, never the dense Jacobian of the whole residual (the old cost: equations x
    variables entries at every point)."""
    m = pml.compile("CartesianPendulum", file=_model("CartesianPendulum"))
    r = m.simulate(stop_time=10, tolerance=1e-6, intervals=2000)
    st = r.stats
    sel = m.compiled.selector
    n_eqs = m.compiled.dae.residual.shape[0]
    n_vars = len(m.compiled.dae.graph_names)
    assert sel.dynamic and len(sel.nz_dynamic) <= 10
    assert st.selection_jacobians <= 2001 + 2 * len(st.state_switches) + 2
    assert st.selection_entries <= st.selection_jacobians * len(sel.nz_dynamic) + 3 * n_eqs
    assert st.selection_entries < st.selection_jacobians * n_eqs * n_vars / 5


def _model(name: str):
    from e2e_models import model_file

    return model_file(name)


_RIGID_PLANAR = """model RigidPlanar
  // a hub body with two parts fixed to it by rods that turn with it (the rods' rotation
  // matrices as variables, as PlanarMechanics.Parts.FixedTranslation writes them)
  parameter Real l1[2] = {1, 0.5}, l2[2] = {-0.5, 0.2};
  Real x0[2](each start = 0, each fixed = true), v0[2](start = {1, 0}, each fixed = true);
  Real phi(start = 0, fixed = true), w(start = 0.3, fixed = true);
  Real x1[2], v1[2], x2[2], v2[2], f1[2], f2[2], f0[2];
  Real R1[2, 2], R2[2, 2], r1[2], r2[2];
equation
  v0 = der(x0); v1 = der(x1); v2 = der(x2); w = der(phi);
  R1 = {{cos(phi), -sin(phi)}, {sin(phi), cos(phi)}};
  R2 = {{cos(phi), -sin(phi)}, {sin(phi), cos(phi)}};
  r1 = R1*l1;
  r2 = R2*l2;
  x1 = x0 + r1;
  x2 = x0 + r2;
  2*der(v1) = f1 + 2*{0, -9.81};
  3*der(v2) = f2 + 3*{0, -9.81};
  10*der(v0) = f0 + 10*{0, -9.81} + {1, 2};
  f0 + f1 + f2 = zeros(2);
  // about the hub: its own inertia and the parts' forces with their levers
  2.3*der(w) = 0.5 - (r1[1]*f1[2] - r1[2]*f1[1]) - (r2[1]*f2[2] - r2[2]*f2[1]);
end RigidPlanar;
"""


def test_a_fresh_choice_of_states_is_not_switched_away_at_once():
    """Rigidly joined bodies in the plane: after the choice made at the start, the run keeps
    it. The quality of the current choice is measured as the choice itself is made (same
    pivot order and comparison set); with two different measures a fresh best choice rated
    below the switching threshold and the states flipped at nearly every step (4,000 steps
    and 250 switches for 0.2 s)."""
    m = pml.compile("RigidPlanar", source=_RIGID_PLANAR)
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=100)
    assert len(r.stats.state_switches) <= 2
    assert r.stats.steps < 300  # measured: 55 steps, one switch at t = 0
    # the centre of mass of the three bodies falls with g and the applied force {1, 2}
    com = (10*np.vstack([r["x0[1]"], r["x0[2]"]]) + 2*np.vstack([r["x1[1]"], r["x1[2]"]])
           + 3*np.vstack([r["x2[1]"], r["x2[2]"]]))/15
    t = r.time
    c0 = (2*np.array([1, 0.5]) + 3*np.array([-0.5, 0.2]))/15
    # the parts start with the hub's velocity plus w x r_k
    vc0 = np.array([1, 0]) + 0.3*(2*np.array([-0.5, 1]) + 3*np.array([-0.2, -0.5]))/15
    acc = np.array([1, 2])/15 + np.array([0, -9.81])
    expect = c0[:, None] + vc0[:, None]*t + acc[:, None]*t**2/2
    np.testing.assert_allclose(com, expect, atol=1e-7)  # measured: 2.7e-8


def test_dense_output_checks_the_states_about_once_per_step():
    """At many output points per integrator step the choice is checked at about one point
    per accepted step (and the points since the previous check only where it degraded):
    the switches are found at the same places as on a coarse grid (within its interval,
    never later), with a fraction of the checks a per-output-point check makes."""
    m = pml.compile("LoopingPendulum", file=_model("LoopingPendulum"))
    coarse = m.simulate(stop_time=5, tolerance=1e-8, intervals=500)
    fine = m.simulate(stop_time=5, tolerance=1e-8, intervals=20000)
    a, b = coarse.stats.state_switches, fine.stats.state_switches
    assert [s for _, s in a] == [s for _, s in b] and len(a) >= 4
    for (ta, _), (tb, _) in zip(a, b):
        assert ta - 0.01 - 1e-9 <= tb <= ta + 1e-9
    st = fine.stats
    assert st.selection_jacobians < 20000 / 3  # measured: 4,758 (24,048 checking every point)
    assert st.selection_jacobians <= 2 * st.steps + 2 * 40 * len(b)
    e = _energy(fine)
    assert np.max(np.abs(e - (0.5 * 64 - 9.81))) < 1e-5 * 32


# A bearing as in MSL's Rotational.Examples.ElasticBearing: a housing inertia held to a fixed
# flange by a spring-damper whose relative angle and speed are preferred states
# (w_rel = der(phi_rel) is a derivative alias). The run-time selection's block is
# der(housing.w), der(der(housing.phi)), der(der(fixed_phi)), der(w_rel) in the three
# differentiated constraints; any three of the first three are nonsingular, so `prefer` must
# keep w_rel. (It weighed w_rel's derivative as that of a der(x) variable, 10 times, which
# cancelled prefer's 0.1: a tie with housing.w's, and w replaced w_rel at t = 0.)
_BEARING = """model Bearing
  parameter Real J = 1, c = 1e4, d = 10, phi0 = 0;
  Real fixed_phi, fixed_tau;
  Real phi, w, a;
  Real phi_rel(stateSelect = StateSelect.prefer, start = 1e-3, fixed = true, nominal = 1e-4);
  Real w_rel(stateSelect = StateSelect.prefer, start = 0, fixed = true, nominal = 1e-4);
  Real tau;
equation
  fixed_phi = phi0;
  phi_rel = phi - fixed_phi;
  w_rel = der(phi_rel);
  tau = c*phi_rel + d*w_rel;
  fixed_tau = tau;
  w = der(phi);
  a = der(w);
  J*a = -tau;
end Bearing;"""


def test_a_preferred_derivative_alias_stays_a_state_at_run_time():
    m = pml.compile("Bearing", source=_BEARING)
    assert set(m.states) == {"phi_rel", "w_rel"}
    r = m.simulate(stop_time=0.2, intervals=400, tolerance=1e-8)
    assert r.stats.state_switches == []
    # the damped oscillator J phi'' + d phi' + c phi = 0, phi(0) = 1e-3, phi'(0) = 0
    w0 = np.sqrt(1e4)
    zeta = 10.0 / (2.0 * w0)
    wd = w0 * np.sqrt(1.0 - zeta**2)
    t = r.time
    x = 1e-3 * np.exp(-zeta * w0 * t) * (np.cos(wd * t) + zeta * w0 / wd * np.sin(wd * t))
    np.testing.assert_allclose(r["phi_rel"], x, atol=1e-8)
    np.testing.assert_allclose(r["phi"], x, atol=1e-8)
