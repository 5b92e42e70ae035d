"""A small boat built the way the naval library will be (partial-complete method): records
-> components -> subsystems -> systems -> simulations, with a redeclaration at every level
(four levels deep), an inner environment, a conditional component and bodies rigidly
attached to one frame (a high-index DAE, reduced by Pantelides and dummy derivatives).

Truth: in steady state the boat floats where the buoyancy rho g Awp draft carries the
total mass, and sails where the thrust equals the drag c v^2."""

from __future__ import annotations

import math

import numpy as np
import pytest
from e2e_models import model_file

import pymodelica_lite as pml

RHO, G, AWP, C, THRUST = 1025.0, 9.81, 0.8, 15.0, 60.0
HULL, CARGO = 20.0, 5.0


def _run(name: str):
    m = pml.compile(f"MiniBoat.Simulations.{name}", file=model_file("MiniBoat"))
    return m, m.simulate(stop_time=30, intervals=60, tolerance=1e-8)


@pytest.mark.parametrize("name,panel_mass,cargo,panel_cost", [
    ("Trial1", 0.54, CARGO, 100.0),
    ("Trial2", 0.9, CARGO, 150.0),
    ("Trial2NoCargo", 0.9, 0.0, 150.0),
])
def test_draft_speed_and_data_follow_the_redeclared_records(name, panel_mass, cargo, panel_cost):
    m, res = _run(name)
    total = HULL + cargo + 6 * panel_mass
    assert res["boat.frame.r[2]"][-1] == pytest.approx(-total / (RHO * AWP), rel=1e-6)
    assert res["boat.hull.v[1]"][-1] == pytest.approx(math.sqrt(THRUST / C), rel=1e-6)
    # the record chosen four levels up reaches every panel, and the subsystem's cost
    assert res["boat.power.panel[6].data.m"][-1] == panel_mass
    assert res["boat.power.cost"][-1] == 6 * panel_cost
    assert ("boat.cargo.data.m" in res) == (cargo > 0)


def test_rigidly_joined_bodies_keep_one_set_of_states():
    m, res = _run("Trial1")
    # 9 bodies (hull, cargo, six panels) share the frame: one body's position and velocity
    # in x and z are the states, the others are constrained to them
    assert len(m.compiled.dae.x) == 4, m.compiled.dae.x
    for body in ("boat.hull", "boat.cargo", *(f"boat.power.panel[{i}]" for i in range(1, 7))):
        for k in (1, 2):
            np.testing.assert_array_equal(res[f"{body}.frame.r[{k}]"], res[f"boat.frame.r[{k}]"])
            np.testing.assert_allclose(res[f"{body}.v[{k}]"], res["boat.hull.v[1]"] if k == 1
                                       else res["boat.hull.v[2]"], rtol=1e-9, atol=1e-12)
    # Newton's law for the whole boat: the frame forces cancel, so the total momentum
    # changes only by the hull's own force and the weights
    total = HULL + CARGO + 6 * 0.54
    a_z = res["boat.hull.a[2]"]
    f_z = res["boat.hull.F[2]"] - total * G
    np.testing.assert_allclose(total * a_z, f_z, rtol=1e-6, atol=1e-6)


def test_checking_the_library_file_checks_component_models_on_their_own():
    report = pml.check(str(model_file("MiniBoat")))
    assert "MiniBoat.Components.Panel" in report.models
    # Panel's `outer env` has no inner when it is checked alone: a warning, not an error
    assert any(w.code == "I314" and "MiniBoat.Components.Panel" in w.message
               for w in report.warnings)
