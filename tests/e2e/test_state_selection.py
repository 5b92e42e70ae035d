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


def test_relative_state_chain_is_N_static_blocks_chosen_once(relchain):
    """Each damper's differentiated constraint is its own block of one constraint with a
    constant Jacobian: one choice after initialization, none along the run, however many
    output points (the old selection: a dense Jacobian at each of them)."""
    sel = relchain.compiled.selector
    assert sel is not None and len(sel.blocks) == N
    assert all(b.static and len(b.levels) == 1 and len(b.levels[0].eqs) == 1
               for b in sel.blocks)
    assert not sel.dynamic
    for intervals in (50, 2000):
        r = relchain.simulate(stop_time=1, intervals=intervals, tolerance=1e-6)
        assert r.stats.selection_jacobians == 1
        assert r.stats.selection_entries <= 3 * N  # the blocks' nonzeros, once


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
