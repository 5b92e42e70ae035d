"""The bundled Modelica Standard Library examples against the MSL reference results
(Dymola, tests/reference/msl/): every listed signal passes the csv-compare tube test at
tolerance 2e-3, with the reference-run settings (Interval = half the model's, Tolerance =
1e-6), and the states chosen are the ones Dymola chose (shared/reference/msl/README.md)."""

from __future__ import annotations

from pathlib import Path

import pytest

import pymodelica_lite as pml
from pymodelica_lite.compare import compare_results, read_csv

REFERENCE = Path(__file__).resolve().parent.parent / "reference" / "msl"

# from shared/reference/msl/README.md: "Dymola: ... states (...)" and the experiment table
DYMOLA_STATES = {
    "Modelica.Mechanics.Translational.Examples.WhyArrows":
        {"inertia2.s", "inertia2.v", "mass1.s", "mass1.v"},
    "Modelica.Mechanics.Translational.Examples.Accelerate": {"accelerate.s", "accelerate.v"},
    "Modelica.Mechanics.Translational.Examples.SignConvention":
        {"mass1.s", "mass1.v", "mass2.s", "mass2.v", "mass3.s", "mass3.v"},
    "Modelica.Mechanics.Rotational.Examples.First":
        {"damper.phi_rel", "damper.w_rel", "inertia3.phi", "inertia3.w"},
    "Modelica.Thermal.HeatTransfer.Examples.TwoMasses": {"mass1.T", "mass2.T"},
}
MODEL_EXPERIMENT = (1.0, 0.001)  # all five: experiment(StopTime=1.0, Interval=0.001)
REFERENCE_RUN = dict(start_time=0.0, stop_time=1.0, interval=0.0005, tolerance=1e-6)
TUBE_TOLERANCE = 2e-3

_models: dict[str, pml.Model] = {}


def _model(name: str) -> pml.Model:
    if name not in _models:
        _models[name] = pml.compile(name)
    return _models[name]


def _reference(name: str):
    folder = REFERENCE / name
    signals = (folder / "comparisonSignals.txt").read_text(encoding="utf-8").split()
    header, data = read_csv(folder / f"{name.rsplit('.', 1)[1]}.csv")
    return signals, header, data


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(DYMOLA_STATES))
def test_msl_example_passes_tube_test(name):
    signals, header, data = _reference(name)
    assert signals[0] == "time" and header == signals  # the files agree with each other
    m = _model(name)
    e = m.experiment
    assert (e.stop_time, e.interval) == MODEL_EXPERIMENT
    assert e.interval/2 == REFERENCE_RUN["interval"]  # the reference-run rule
    r = m.simulate(**REFERENCE_RUN)
    assert r.time[0] == data[0, 0] == 0.0
    assert r.time[-1] == pytest.approx(data[-1, 0])
    assert len(r.time) >= 2001  # at least the reference grid
    results = compare_results((header, data), r, signals[1:], tol=TUBE_TOLERANCE)
    assert [c.name for c in results] == signals[1:]
    failed = [c for c in results if not c.passed]
    assert not failed, failed
    assert all(c.checked >= 2001 for c in results)


@pytest.mark.parametrize("name", sorted(DYMOLA_STATES))
def test_msl_example_states_are_dymolas(name):
    assert set(_model(name).states) == DYMOLA_STATES[name]
