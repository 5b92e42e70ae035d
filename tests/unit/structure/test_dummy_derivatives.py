"""`structure.dummy_derivatives`: static state selection with `stateSelect`, on the
pendulum, the ideal gear, rigidly attached masses and small edge cases."""

from __future__ import annotations

import pytest
import structure_examples as ex

from pymodelica_lite.diagnostics import InternalError
from pymodelica_lite.structure import (
    Block,
    DummyLevel,
    Matching,
    SelectionFailure,
    StateSelect,
    StateSelection,
    StateSelectionError,
    Subsystem,
)
from pymodelica_lite.structure.blt import sort_blt
from pymodelica_lite.structure.dummy_derivatives import select_states
from pymodelica_lite.structure.matching import diagnose, match
from pymodelica_lite.structure.pantelides import reduce_index

P = StateSelect.PREFER


def _select(b: ex.GraphBuilder):
    red, m = reduce_index(b.graph())
    return red, select_states(red, m)


def _names(b: ex.GraphBuilder, vars) -> set[str]:
    return {b.names[j] for j in vars}


def _index1_blocks(red, sel) -> tuple[Block, ...]:
    """The reduced system in the non-state unknowns: balanced, so it sorts into blocks."""
    g = red.graph
    unknowns = sel.unknowns(g.n_vars)
    assert len(unknowns) == g.n_eqs
    m = match(g, allowed_vars=unknowns)
    assert diagnose(g, m, allowed_vars=unknowns) == (Subsystem(), Subsystem())
    assert all(j is not None for j in m.var_of_eq)
    return sort_blt(g, m, unknowns=unknowns)


def test_index_zero_system_keeps_every_state():
    red, m = reduce_index(ex.ode_chain(4))
    assert select_states(red, m) == StateSelection(states=(0, 1, 2, 3), dummies=(), levels=())


def test_pendulum_default_keeps_two_states():
    b = ex.pendulum()
    red, sel = _select(b)
    x, y, u, v, lam, dx, dy, du, dv = range(9)
    assert len(sel.states) == 2 and set(sel.states) <= {x, y, u, v}
    assert sel.states == (y, v)
    # one dummy per differentiated equation: der(x), der(u), der(der(x)), der(der(y))
    assert sel.dummies == (dx, du, 9, 10)
    assert len(sel.dummies) == len(red.differentiated)
    blocks = _index1_blocks(red, sel)
    assert blocks == (
        Block(eqs=(1,), vars=(dy,)),  # der(y) = v
        Block(eqs=(4,), vars=(x,)),  # x^2 + y^2 = L^2
        Block(eqs=(5,), vars=(dx,)),  # its derivative gives der(x)
        Block(eqs=(0,), vars=(u,)),  # der(x) = u gives u
        Block(eqs=(2, 3, 6, 7, 8), vars=(lam, dv, du, 10, 9)),  # the linear loop in lam
    )


def test_pendulum_levels_record_equations_candidates_and_choice():
    red, sel = _select(ex.pendulum())
    dx, dy, du, dv, ddx, ddy = 5, 6, 7, 8, 9, 10
    assert sel.levels == (
        # d/dt (der(x) = u), d/dt (der(y) = v), d²/dt² constraint: three of four candidates
        DummyLevel(eqs=(6, 7, 8), candidates=(du, dv, ddx, ddy), dummies=(du, ddx, ddy)),
        # d/dt constraint: one of der(x), der(y) (those one derivative below the dummies)
        DummyLevel(eqs=(5,), candidates=(dx, dy), dummies=(dx,)),
    )


def test_pendulum_prefer_x_and_u_keeps_x_and_u():
    b = ex.pendulum(x=P, u=P)
    red, sel = _select(b)
    assert _names(b, sel.states) == {"x", "u"}
    assert _names(b, [d for d in sel.dummies if d < 9]) == {"der(y)", "der(v)"}
    _index1_blocks(red, sel)


@pytest.mark.parametrize(
    ("select", "states"),
    [
        ({"y": P, "v": P}, {"y", "v"}),
        ({"x": StateSelect.ALWAYS}, {"x", "v"}),
        ({"y": StateSelect.AVOID}, {"x", "v"}),
        ({"x": StateSelect.PREFER}, {"x", "v"}),
        ({"v": StateSelect.NEVER}, {"y", "u"}),
        # one position must stay a state (one equation, x x' + y y' = 0, for one dummy
        # among der(x), der(y)); with u, v excluded the velocity state is der(y) itself
        ({"x": StateSelect.AVOID, "y": StateSelect.AVOID}, {"y", "v"}),
        ({"u": StateSelect.NEVER, "v": StateSelect.NEVER}, {"y", "der(y)"}),
    ],
)
def test_pendulum_honours_state_select(select, states):
    b = ex.pendulum(**select)
    red, sel = _select(b)
    assert _names(b, sel.states) == states
    _index1_blocks(red, sel)


def test_pendulum_with_two_always_positions_cannot_be_selected():
    b = ex.pendulum(x=StateSelect.ALWAYS, y=StateSelect.ALWAYS)
    with pytest.raises(StateSelectionError) as err:
        _select(b)
    assert err.value.reason is SelectionFailure.ALWAYS_CONFLICT
    assert err.value.vars == (0, 1)  # x and y
    assert err.value.eqs == (5,)  # d/dt (x^2 + y^2 = L^2) is short of a dummy
    assert err.value.code == "S505"


def test_pendulum_with_two_never_positions_cannot_be_selected():
    b = ex.pendulum(x=StateSelect.NEVER, y=StateSelect.NEVER)
    with pytest.raises(StateSelectionError) as err:
        _select(b)
    assert err.value.reason is SelectionFailure.NEVER_IS_STATE
    assert len(err.value.vars) == 1 and set(err.value.vars) <= {0, 1}


def test_never_on_an_ode_state_is_an_error():
    b = ex.GraphBuilder()
    x = b.var("x", StateSelect.NEVER)
    b.eq("der(x) = -x", b.der(x), x)
    with pytest.raises(StateSelectionError) as err:
        _select(b)
    assert err.value.vars == (x,) and err.value.reason is SelectionFailure.NEVER_IS_STATE


def test_ideal_gear_leaves_one_state_pair():
    b = ex.ideal_gear()
    red, sel = _select(b)
    assert _names(b, sel.states) == {"phi2", "w2"}
    assert len(sel.dummies) == len(red.differentiated) == 4
    blocks = _index1_blocks(red, sel)
    # the torques and accelerations form one linear block
    assert {b.names[j] for j in blocks[-1].vars if j < 10} >= {"tau_a", "tau_b"}


def test_ideal_gear_prefer_on_the_first_inertia():
    b = ex.ideal_gear()
    b.prio = {b.index["phi1"]: P, b.index["w1"]: P}
    red, sel = _select(b)
    assert _names(b, sel.states) == {"phi1", "w1"}


def test_rigid_masses_leave_one_position_velocity_pair():
    b = ex.rigid_masses(3)
    red, sel = _select(b)
    assert len(sel.states) == 2
    names = _names(b, sel.states)
    positions = {"s0", "s1", "s2", "s_frame"}
    assert len(names & positions) == 1 and len(names & {"v0", "v1", "v2"}) == 1
    # s_frame is never differentiated in the model (a massless frame): a mass keeps the state
    assert names == {"s2", "v2"}
    _index1_blocks(red, sel)


def test_rigid_masses_prefer_one_body():
    b = ex.rigid_masses(3)
    b.prio = {b.index["s0"]: P, b.index["v0"]: P}
    assert _names(b, _select(b)[1].states) == {"s0", "v0"}
    b = ex.rigid_masses(3)
    b.prio = {b.index["s_frame"]: StateSelect.AVOID}
    assert _names(b, _select(b)[1].states) == {"s2", "v2"}


def test_a_variable_differentiated_only_by_the_reduction_does_not_become_the_state():
    # a body's angle phi with w = der(phi), and a rod's c = cos(phi) that only the index
    # reduction differentiates: phi stays the state (c as a state loses phi's sign and is
    # singular at phi = 0), and so do the hub's position and angle
    b = ex.planar_rigid(2)
    red, sel = _select(b)
    names = _names(b, sel.states)
    assert {"x0", "phi"} <= names
    assert not any(n.startswith(("c", "sn")) for n in names)
    assert len(sel.states) == 4  # x0, phi and their velocities (or another body's)
    _index1_blocks(red, sel)


def test_the_hub_of_rigid_constraints_keeps_its_position():
    # every part's position refers to the hub's: the parts' positions become the dummies
    b = ex.planar_rigid(5)
    names = _names(b, _select(b)[1].states)
    assert {"x0", "phi"} <= names and not names & {f"x{k}" for k in range(1, 6)}


def test_many_rigid_masses_still_leave_one_pair():
    b = ex.rigid_masses(50)
    red, sel = _select(b)
    assert len(sel.states) == 2
    assert len(sel.dummies) == len(red.differentiated)


def test_a_matching_that_is_not_from_reduce_index_is_an_internal_error():
    red, m = reduce_index(ex.pendulum().graph())
    broken = Matching(var_of_eq=(None,) * len(m.var_of_eq), eq_of_var=m.eq_of_var)
    with pytest.raises(InternalError):
        select_states(red, broken)


def test_unknowns_are_all_but_the_states():
    assert StateSelection(states=(1, 3), dummies=(0,)).unknowns(5) == (0, 2, 4)
