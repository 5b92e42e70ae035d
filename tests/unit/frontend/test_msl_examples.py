"""The bundled MSL examples flatten, are balanced, and have the number of scalar unknowns
Dymola reports for them (shared/reference/msl/README.md: "Dymola: N scalar unknowns")."""

from __future__ import annotations

import pytest

from pymodelica_lite import api
from pymodelica_lite.flat import ir as F
from pymodelica_lite.flat.balance import check_balance, unknowns

DYMOLA_UNKNOWNS = {
    "Modelica.Mechanics.Translational.Examples.WhyArrows": 56,
    "Modelica.Mechanics.Translational.Examples.Accelerate": 15,
    "Modelica.Mechanics.Translational.Examples.SignConvention": 41,
    "Modelica.Mechanics.Rotational.Examples.First": 54,
    "Modelica.Thermal.HeatTransfer.Examples.TwoMasses": 20,
}


@pytest.mark.parametrize("name", sorted(DYMOLA_UNKNOWNS))
def test_example_flattens_balanced_with_dymolas_unknown_count(name):
    model = api.flatten(name, cache=False)
    report = check_balance(model)
    assert report.unknowns == report.equations == DYMOLA_UNKNOWNS[name]
    assert len(unknowns(model)) == DYMOLA_UNKNOWNS[name]


def test_accelerate_connection_equations():
    model = api.flatten("Modelica.Mechanics.Translational.Examples.Accelerate", cache=False)
    conn = [(e.lhs, e.rhs, e.origin.kind) for e in model.equations
            if isinstance(e, F.FlatEquation) and e.origin.kind in (
                F.OriginKind.CONNECT_EQUALITY, F.OriginKind.FLOW_SUM,
                F.OriginKind.UNCONNECTED_FLOW)]
    v = F.Var
    assert (v("accelerate.flange.s"), v("mass.flange_a.s"),
            F.OriginKind.CONNECT_EQUALITY) in conn
    assert (F.Binary("+", v("accelerate.flange.f"), v("mass.flange_a.f")), F.Lit(0.0),
            F.OriginKind.FLOW_SUM) in conn
    # the free flange of the mass is unconnected: its force is zero
    assert (v("mass.flange_b.f"), F.Lit(0.0), F.OriginKind.UNCONNECTED_FLOW) in conn


def test_experiment_annotation_is_read():
    model = api.flatten("Modelica.Mechanics.Rotational.Examples.First", cache=False)
    assert model.experiment.stop_time == 1.0
    assert model.experiment.interval == 0.001
