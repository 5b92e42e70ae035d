"""Examples of the real Modelica Standard Library 4.1.0 that the event and initialization
work of issue 12 unblocked: discrete variables solved at initialization (the Pulse,
Trapezoid and SawTooth sources of the OpAmps examples), sample() (digital and sampled
blocks), if-equations in when-clauses and nested ones, Boolean connection sets, held steps
at their switching points (AD_DA_conversion). Each runs with its experiment settings and
reaches the stop time with finite results; OpAmps.Integrator, which has reference results,
passes the tube test against them.

The MSL is found at ../shared/msl-4.1.0 beside the checkout or at $PML_MSL; without it
these tests skip, saying so."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.compare import compare_results

ROOT = Path(__file__).resolve().parents[2]
MSL = Path(os.environ.get("PML_MSL", ROOT.parent / "shared" / "msl-4.1.0"))
needs_msl = pytest.mark.skipif(not (MSL / "Modelica" / "package.mo").is_file(),
                               reason=f"the real MSL 4.1.0 is not at {MSL} (set PML_MSL)")

ANALOG = "Modelica.Electrical.Analog.Examples."
BLOCKS = "Modelica.Blocks.Examples."
# examples that failed before (survey of issue 12) and simulate now, with what stopped them
UNBLOCKED = {
    ANALOG + "OpAmps.Comparator": "R703: discrete initial algorithm (Trapezoid source)",
    ANALOG + "OpAmps.Differentiator": "R703: discrete initial algorithm",
    ANALOG + "OpAmps.HighPass": "R703: discrete initial algorithm",
    ANALOG + "OpAmps.InvertingAmplifier": "R703: discrete initial algorithm",
    ANALOG + "OpAmps.LowPass": "R703: discrete initial algorithm",
    ANALOG + "OpAmps.NonInvertingAmplifier": "R703: discrete initial algorithm",
    ANALOG + "OpAmps.VoltageFollower": "R703: discrete initial algorithm",
    ANALOG + "InvertingAmp": "R703: discrete initial algorithm",
    ANALOG + "NandGate": "R703: discrete initial algorithm",
    BLOCKS + "DemonstrateContinuousSignalExtrema": "R703: discrete initial algorithm",
    BLOCKS + "TotalHarmonicDistortion": "F409: sample()",
    BLOCKS + "DemoSignalCharacteristic": "F409: sample()",
    ANALOG + "IdealTriacCircuit": "F409: sample(); S501: a Boolean connection set",
}


def _run(name: str, **kwargs):
    m = pml.compile(name, path=[MSL])
    return m, m.simulate(**kwargs)


@needs_msl
@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(UNBLOCKED))
def test_msl_example_simulates_to_its_stop_time(name):
    m, r = _run(name)
    e = m.experiment
    assert r.time[-1] == pytest.approx(e.stop_time)
    for n in r.names:
        assert np.all(np.isfinite(np.asarray(r[n], dtype=float))), n


@needs_msl
@pytest.mark.slow
def test_opamps_integrator_of_the_real_msl_passes_its_reference_tube():
    """The Trapezoid source starts from its initial algorithm (count, T_start at t0)."""
    import test_msl_reference as ref  # the reference machinery of the bundled examples

    name = ANALOG + "OpAmps.Integrator"
    signals, header, data = ref._reference(name)
    _, r = _run(name, **ref.EXAMPLES[name].reference_run())
    results = compare_results((header, data), r, signals[1:], tol=ref.TUBE_TOLERANCE)
    assert [c.name for c in results] == signals[1:]
    assert not [c for c in results if not c.passed]


@needs_msl
@pytest.mark.slow
def test_ad_da_conversion_samples_the_sine_every_period():
    """AD_DA_conversion: the converters sample at the pulse's rising edges; the run used
    to find the same event at its left point for ever (a held step just below its
    switching point, t = 5.0136e-4)."""
    m, r = _run("Modelica.Electrical.Analog.Examples.AD_DA_conversion")
    assert r.time[-1] == pytest.approx(m.experiment.stop_time)
    assert r.stats.events > 100
    for n in r.names:
        assert np.all(np.isfinite(np.asarray(r[n], dtype=float))), n
