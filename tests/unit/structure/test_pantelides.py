"""`structure.pantelides`: which equations Pantelides' algorithm differentiates, on
hand-built graphs (pendulum, ideal gear, rigidly attached masses, singular systems)."""

from __future__ import annotations

import pytest
import structure_examples as ex

from pymodelica_lite.structure import IncidenceGraph, StateSelect, StructurallySingular, pantelides
from pymodelica_lite.structure.pantelides import reduce_index


def _graph(eq_vars, n_vars, var_to_der=None) -> IncidenceGraph:
    return IncidenceGraph(eq_vars=tuple(map(tuple, eq_vars)), n_vars=n_vars,
                          var_to_der=var_to_der or (None,) * n_vars)


def test_index_zero_ode_is_left_alone():
    g = ex.ode_chain(3)  # x_k' = x_{k-1} - x_k
    red, m = reduce_index(g)
    assert red.graph.eq_vars == g.eq_vars and red.graph.var_to_der == g.var_to_der
    assert red.graph.eq_to_diff == (None, None, None)
    assert red.differentiated == () and red.times_differentiated() == (0, 0, 0)
    assert (red.n_original_eqs, red.n_original_vars) == (3, 6)
    assert m.var_of_eq == (3, 4, 5)  # each equation solves its derivative


def test_algebraic_chain_is_left_alone():
    red, m = reduce_index(ex.chain(3))
    assert red.differentiated == () and m.var_of_eq == (0, 1, 2)


def test_pendulum_differentiates_constraint_twice_and_kinematics_once():
    b = ex.pendulum()
    x, y, u, v, lam, dx, dy, du, dv = range(9)
    red, m = reduce_index(b.graph())
    g = red.graph
    # constraint (eq 4) twice, der(x) = u and der(y) = v once, the dynamics not at all
    assert red.times_differentiated() == (1, 1, 0, 0, 2)
    assert red.differentiated == (0, 1, 4, 5)
    # new variables: der(der(x)) = 9 and der(der(y)) = 10
    assert g.n_vars == 11
    assert g.var_to_der == (dx, dy, du, dv, None, 9, 10, None, None, None, None)
    # d/dt constraint = eq 5; then d/dt (der(x) = u) = 6, d/dt (der(y) = v) = 7,
    # d²/dt² constraint = 8; each contains the old variables and their derivatives
    assert g.eq_to_diff == (6, 7, None, None, 5, 8, None, None, None)
    assert g.eq_vars[5:] == (
        (x, y, dx, dy),
        (u, dx, du, 9),
        (v, dy, dv, 10),
        (x, y, dx, dy, 9, 10),
    )
    assert g.eq_vars[:5] == tuple(tuple(sorted(e)) for e in b.graph().eq_vars)
    # the highest-level equations 2, 3, 6, 7, 8 solve lam, der(v), der(u), y'', x''
    assert m.var_of_eq == (None, None, lam, dv, None, None, du, 10, 9)
    assert m.eq_of_var == (None, None, None, None, 2, None, None, 6, 3, 8, 7)


def test_ideal_gear_differentiates_the_gear_constraint_twice():
    b = ex.ideal_gear()
    red, m = reduce_index(b.graph())
    names = ("der(phi1) = w1", "J1*der(w1)", "der(phi2) = w2", "J2*der(w2)",
             "phi1 = r*phi2", "0 = r*tau_a")
    counts = dict(zip(names, red.times_differentiated()))
    assert counts == {"der(phi1) = w1": 1, "J1*der(w1)": 0, "der(phi2) = w2": 1,
                      "J2*der(w2)": 0, "phi1 = r*phi2": 2, "0 = r*tau_a": 0}
    # two new variables: der(der(phi1)), der(der(phi2))
    new = {b.names[j] for j, k in enumerate(red.graph.var_to_der[:10]) if k is not None and k >= 10}
    assert new == {"der(phi1)", "der(phi2)"}
    assert all(j is not None for i, j in enumerate(m.var_of_eq) if red.graph.eq_to_diff[i] is None)


def test_rigidly_attached_masses_differentiate_every_attachment_twice():
    b = ex.rigid_masses(3)
    red, _ = reduce_index(b.graph())
    per_mass = [red.times_differentiated()[3 * k:3 * k + 3] for k in range(3)]
    assert per_mass == [(1, 0, 2)] * 3  # der(s)=v once, m*der(v)=f+F never, s=s_frame+r twice
    assert red.times_differentiated()[9] == 0  # the frame's force balance
    # s_frame gets a first and a second derivative
    frame = b.index["s_frame"]
    d1 = red.graph.var_to_der[frame]
    assert d1 is not None and red.graph.var_to_der[d1] is not None


def test_new_derivatives_get_default_priority():
    b = ex.pendulum(x=StateSelect.PREFER)
    red, _ = reduce_index(b.graph())
    assert red.graph.state_priority == (3,) + (2,) * 10


def test_equations_of_the_input_order_do_not_matter():
    g = ex.pendulum().graph()
    shuffled = IncidenceGraph(eq_vars=tuple(tuple(reversed(e)) for e in g.eq_vars),
                              n_vars=g.n_vars, var_to_der=g.var_to_der)
    assert reduce_index(shuffled) == reduce_index(g)


# --- structurally singular -------------------------------------------------------------


def test_two_equations_in_one_variable_are_structurally_singular():
    with pytest.raises(StructurallySingular) as err:
        reduce_index(_graph([[0], [0]], 1))
    assert (err.value.eqs, err.value.vars) == ((0, 1), (0,))
    assert err.value.code == "S501"


def test_a_variable_and_its_derivative_count_as_one_unknown():
    # e0: der(x) = 1, e1: x = sin(time) -- x is over-determined, however often one
    # differentiates; vars x=0, der(x)=1; plus an innocent e2: y = x
    g = _graph([[1], [0], [0, 2]], 3, var_to_der=(1, None, None))
    with pytest.raises(StructurallySingular) as err:
        reduce_index(g)
    assert (err.value.eqs, err.value.vars) == ((0, 1), (0,))


def test_singular_part_inside_a_larger_system():
    # the pendulum plus w = 1, der(w) = 2: only {w = 1, der(w) = 2} and w are reported
    b = ex.pendulum()
    w = b.var("w")
    dw = b.der(w)
    b.eq("w = 1", w)
    b.eq("der(w) = 2", dw)
    with pytest.raises(StructurallySingular) as err:
        reduce_index(b.graph())
    assert (err.value.eqs, err.value.vars) == ((5, 6), (w,))  # base variable, not der(w)


def test_whole_system_over_determined():
    b = ex.pendulum()
    b.eq("x = 1", b.index["x"])
    b.eq("y = 0", b.index["y"])
    with pytest.raises(StructurallySingular) as err:
        reduce_index(b.graph())
    assert (err.value.eqs, err.value.vars) == (tuple(range(7)), tuple(range(5)))


def test_an_equation_without_variables_is_singular():
    with pytest.raises(StructurallySingular) as err:
        reduce_index(_graph([[0], []], 1))
    assert (err.value.eqs, err.value.vars) == ((1,), ())


def test_differentiation_bound_backs_up_the_check(monkeypatch):
    monkeypatch.setattr(pantelides, "_check_solvable", lambda graph, st: None)
    with pytest.raises(StructurallySingular) as err:
        reduce_index(_graph([[0], [0]], 1))
    assert (err.value.eqs, err.value.vars) == ((0, 1), (0,))
    assert "differentiations" in str(err.value)


def test_structurally_singular_is_exported_by_the_package():
    import pymodelica_lite.structure as structure
    from pymodelica_lite.structure.errors import StructuralError

    assert structure.StructurallySingular is StructurallySingular
    assert issubclass(StructurallySingular, StructuralError)
