"""The bundled Modelica Standard Library examples against the MSL reference results
(Dymola, tests/reference/msl/): every listed signal passes the csv-compare tube test at
tolerance 2e-3, with the reference-run settings (Interval = half the model's, or
(StopTime - StartTime)/5000 without one; Tolerance = a tenth of the model's, or 1e-6), and
the states chosen are the ones Dymola chose (shared/reference/msl/README.md). The same
examples of the real, unmodified MSL 4.1.0 (`../shared/msl-4.1.0` or `$PML_MSL`; skipped
without it) pass the same tube (issue 12)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pytest

import pymodelica_lite as pml
from pymodelica_lite.compare import compare_results, read_csv

REFERENCE = Path(__file__).resolve().parent.parent / "reference" / "msl"
MSL = Path(os.environ.get("PML_MSL", Path(__file__).resolve().parents[3] / "shared" / "msl-4.1.0"))
TUBE_TOLERANCE = 2e-3


@dataclass(frozen=True)
class Example:
    """One example: Dymola's states and the model's experiment annotation (None: absent),
    both from shared/reference/msl/README.md."""

    states: frozenset[str]
    stop_time: float
    interval: float | None = None
    tolerance: float | None = None

    def reference_run(self) -> dict:
        """The settings of the reference run, by the rule of the README's creation.txt."""
        interval = self.interval/2 if self.interval is not None else self.stop_time/5000
        tolerance = self.tolerance/10 if self.tolerance is not None else 1e-6
        return dict(start_time=0.0, stop_time=self.stop_time, interval=interval,
                    tolerance=tolerance)


def _ex(states: set[str], stop_time: float, interval: float | None = None,
        tolerance: float | None = None) -> Example:
    return Example(frozenset(states), stop_time, interval, tolerance)


ANALOG = "Modelica.Electrical.Analog.Examples."
BLOCKS = "Modelica.Blocks.Examples."
TRANSL = "Modelica.Mechanics.Translational.Examples."
ROTATIONAL = "Modelica.Mechanics.Rotational.Examples."
EXAMPLES = {
    "Modelica.Mechanics.Translational.Examples.WhyArrows":
        _ex({"inertia2.s", "inertia2.v", "mass1.s", "mass1.v"}, 1.0, 0.001),
    "Modelica.Mechanics.Translational.Examples.Accelerate":
        _ex({"accelerate.s", "accelerate.v"}, 1.0, 0.001),
    "Modelica.Mechanics.Translational.Examples.SignConvention":
        _ex({"mass1.s", "mass1.v", "mass2.s", "mass2.v", "mass3.s", "mass3.v"}, 1.0, 0.001),
    TRANSL + "Damper": _ex({"damper1.s_rel", "damper1.v_rel", "damper2.s_rel", "damper2.v_rel",
                            "springDamper3.s_rel", "springDamper3.v_rel"}, 1.0, 0.001),
    TRANSL + "Oscillator": _ex({"damper1.s_rel", "damper1.v_rel", "mass1.s", "mass1.v"}, 1.0,
                               0.001),
    TRANSL + "InitialConditions": _ex({"m1.s", "m1.v", "m3.s", "m3.v", "sd1.s_rel", "sd1.v_rel",
                                       "sd2.s_rel", "sd2.v_rel"}, 5.0, 0.001),
    TRANSL + "Sensors": _ex({"mass.s", "mass.v"}, 1.0, 0.001),
    TRANSL + "ElastoGap": _ex({"elastoGap1.v_rel", "elastoGap2.s_rel", "springDamper1.v_rel",
                               "springDamper2.s_rel"}, 5.0, 0.01),
    "Modelica.Mechanics.Rotational.Examples.First":
        _ex({"damper.phi_rel", "damper.w_rel", "inertia3.phi", "inertia3.w"}, 1.0, 0.001),
    ROTATIONAL + "ElasticBearing":
        _ex({"load.phi", "load.w", "shaft.phi", "shaft.w", "springDamper.phi_rel",
             "springDamper.w_rel"}, 10.0, 0.01),
    ROTATIONAL + "Backlash":
        _ex({"elastoBacklash.phi_rel", "elastoBacklash.w_rel", "elastoBacklash2.phi_rel",
             "elastoBacklash2.w_rel", "springDamper.phi_rel", "springDamper.w_rel"}, 1.0, 0.001),
    ROTATIONAL + "RollingWheel": _ex({"inertia.phi", "inertia.w"}, 5.0, 0.001),
    ROTATIONAL + "CoupledClutches":
        _ex({"clutch1.phi_rel", "clutch1.w_rel", "clutch2.phi_rel", "clutch2.w_rel",
             "clutch3.phi_rel", "clutch3.w_rel", "J1.phi", "J1.w"}, 1.5, 0.001),
    "Modelica.Thermal.HeatTransfer.Examples.TwoMasses": _ex({"mass1.T", "mass2.T"}, 1.0, 0.001),
    "Modelica.Thermal.HeatTransfer.Examples.ControlledTemperature":
        _ex({"heatCapacitor.T"}, 10.0, 0.001),
    ANALOG + "CauerLowPassAnalog": _ex({"C1.v", "C3.v", "C5.v", "L1.i", "L2.i"}, 60.0),
    ANALOG + "Resistor": _ex(set(), 5.0),
    ANALOG + "SeriesResonance": _ex({"capacitor1.v", "capacitor2.v", "cosineVoltage.phi",
                                     "inductor1.i", "inductor2.i", "sineVoltage.phi"}, 1.0, 0.0001),
    ANALOG + "CharacteristicIdealDiodes": _ex(set(), 1.0),
    ANALOG + "Rectifier": _ex({"Capacitor1.v", "Capacitor2.v", "Inductor2.i", "Inductor3.i"},
                              0.1, 1e-5),
    ANALOG + "OpAmps.Integrator": _ex({"integrator.c.v"}, 1.0, 0.001, 1e-6),
    BLOCKS + "CompareSincExpSine": _ex(set(), 1.0, 0.0001),
    BLOCKS + "SlewRateLimiter": _ex({"limit_a.y", "limit_v.y", "positionSmoothed.y"}, 1.0,
                                    0.001),
    BLOCKS + "InverseModel": _ex({"firstOrder1.y", "firstOrder2.y"}, 1.0),
    BLOCKS + "PID_Controller": _ex({"inertia1.phi", "inertia1.w", "integrator.y", "PI.I.y",
                                    "spring.phi_rel", "spring.w_rel"}, 4.0),
}

# Examples that cannot pass yet, with the reason (strict: they must fail until it is fixed).
TUBE_XFAIL: dict[str, str] = {}
STATES_XFAIL = {
    TRANSL + "ElastoGap": (
        "state selection: pml keeps springDamper2.s_rel/v_rel and elastoGap2.s_rel/v_rel (one "
        "relative pair per mass, the dummy-derivative choice of Mattsson & Soederlind: a "
        "state's derivative is a state or a dummy); Dymola keeps springDamper1.v_rel with "
        "springDamper2.s_rel (and likewise for the gaps), a velocity from one element and a "
        "position from the other, which that rule cannot give; the results agree in the "
        "tube"),
    TRANSL + "InitialConditions": (
        "state selection: among equal priorities and equally fixed starts (m3 and m4 both "
        "fix s and v) pml's tie-break (the earlier-indexed derivative becomes the dummy) "
        "keeps m4.s/m4.v where Dymola keeps m3.s/m3.v; system 2 (m1, sd1) agrees; the "
        "results agree in the tube"),
    ROTATIONAL + "CoupledClutches": (
        "state selection keeps J4.phi/J4.w where Dymola keeps J1.phi/J1.w (the ones with "
        "fixed=true start values at the driven end); the results agree in the tube"),
}

# The real MSL's examples that cannot pass yet (strict), with the reason.
REAL_TUBE_XFAIL: dict[str, str] = {}

_models: dict[tuple[str, bool], pml.Model] = {}


def _model(name: str, real_msl: bool = False) -> pml.Model:
    if (name, real_msl) not in _models:
        _models[name, real_msl] = pml.compile(name, path=[MSL] if real_msl else ())
    return _models[name, real_msl]


def _reference(name: str):
    folder = REFERENCE / name
    signals = (folder / "comparisonSignals.txt").read_text(encoding="utf-8").split()
    header, data = read_csv(folder / f"{name.rsplit('.', 1)[1]}.csv")
    return signals, header, data


def _params(names, xfails):
    return [pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=xfails[n]))
            if n in xfails else n for n in sorted(names)]


@pytest.mark.slow
@pytest.mark.parametrize("name", _params(EXAMPLES, TUBE_XFAIL))
def test_msl_example_passes_tube_test(name):
    _tube_test(name, _model(name))


@pytest.mark.slow
@pytest.mark.skipif(not (MSL / "Modelica" / "package.mo").is_file(),
                    reason=f"the real MSL 4.1.0 is not at {MSL} (set PML_MSL)")
@pytest.mark.parametrize("name", _params(EXAMPLES, REAL_TUBE_XFAIL))
def test_real_msl_example_passes_tube_test(name):
    m = _model(name, real_msl=True)
    assert Path(m.flat.span.file).resolve().is_relative_to(MSL.resolve())  # the real one
    _tube_test(name, m)


def _tube_test(name: str, m: pml.Model) -> None:
    signals, header, data = _reference(name)
    assert signals[0] == "time" and header == signals  # the files agree with each other
    example = EXAMPLES[name]
    e = m.experiment
    assert (e.stop_time, e.interval, e.tolerance) == (
        example.stop_time, example.interval, example.tolerance)
    assert e.start_time in (None, 0.0)
    run = example.reference_run()
    r = m.simulate(**run)
    grid = round((run["stop_time"] - run["start_time"])/run["interval"]) + 1
    assert r.time[0] == data[0, 0] == 0.0
    assert r.time[-1] == pytest.approx(data[-1, 0])
    assert len(r.time) >= grid  # at least the reference grid
    results = compare_results((header, data), r, signals[1:], tol=TUBE_TOLERANCE)
    assert [c.name for c in results] == signals[1:]
    failed = [c for c in results if not c.passed]
    assert not failed, failed
    assert all(c.checked >= grid for c in results)


@pytest.mark.parametrize("name", _params(EXAMPLES, STATES_XFAIL))
def test_msl_example_states_are_dymolas(name):
    assert set(_model(name).states) == EXAMPLES[name].states
