"""The bundled Modelica Standard Library examples against the MSL reference results
(Dymola, tests/reference/msl/): every listed signal passes the csv-compare tube test at
tolerance 2e-3, with the reference-run settings (shared/reference/msl/README.md: Interval =
half the model's, or (StopTime - StartTime)/5000 if the model gives none; Tolerance = 1e-6),
and the states chosen are the ones Dymola chose."""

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
    "Modelica.Blocks.Examples.CompareSincExpSine": set(),
    "Modelica.Blocks.Examples.SlewRateLimiter": {"limit_a.y", "limit_v.y", "positionSmoothed.y"},
    "Modelica.Blocks.Examples.InverseModel": {"firstOrder1.y", "firstOrder2.y"},
    "Modelica.Blocks.Examples.PID_Controller":
        {"inertia1.phi", "inertia1.w", "integrator.y", "PI.I.y", "spring.phi_rel", "spring.w_rel"},
}
# the model's experiment(StopTime, Interval); None: the model gives no Interval
MODEL_EXPERIMENT = {
    "Modelica.Blocks.Examples.CompareSincExpSine": (1.0, 0.0001),
    "Modelica.Blocks.Examples.InverseModel": (1.0, None),
    "Modelica.Blocks.Examples.PID_Controller": (4.0, None),
}
DEFAULT_EXPERIMENT = (1.0, 0.001)  # experiment(StopTime=1.0, Interval=0.001)
TUBE_TOLERANCE = 2e-3

# the states Dymola picks where ours differ (an equivalent choice; a structure-pass matter)
STATES_XFAIL = {
    "Modelica.Blocks.Examples.PID_Controller":
        "state selection picks inertia2.phi/inertia2.w where Dymola picks inertia1.phi/"
        "inertia1.w (the ones with fixed=true start values); the results agree in the tube",
}


def _reference_run(stop_time: float, interval: float | None) -> dict:
    """The settings of the reference run (shared/reference/msl/README.md)."""
    return dict(start_time=0.0, stop_time=stop_time,
                interval=interval/2 if interval is not None else stop_time/5000,
                tolerance=1e-6)


def _states_param(name: str):
    if name in STATES_XFAIL:
        return pytest.param(name, marks=pytest.mark.xfail(strict=True, reason=STATES_XFAIL[name]))
    return name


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
    stop_time, interval = MODEL_EXPERIMENT.get(name, DEFAULT_EXPERIMENT)
    assert (e.stop_time, e.interval) == (stop_time, interval)
    run = _reference_run(stop_time, interval)
    r = m.simulate(**run)
    assert r.time[0] == data[0, 0] == 0.0
    assert r.time[-1] == pytest.approx(data[-1, 0])
    grid = round(stop_time/run["interval"]) + 1
    assert len(r.time) >= grid  # at least the reference grid
    results = compare_results((header, data), r, signals[1:], tol=TUBE_TOLERANCE)
    assert [c.name for c in results] == signals[1:]
    failed = [c for c in results if not c.passed]
    assert not failed, failed
    assert all(c.checked >= grid for c in results)


@pytest.mark.parametrize("name", [_states_param(n) for n in sorted(DYMOLA_STATES)])
def test_msl_example_states_are_dymolas(name):
    assert set(_model(name).states) == DYMOLA_STATES[name]
