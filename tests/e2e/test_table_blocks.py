"""The table blocks (issue 12) simulate through pml's ExternalObject and ModelicaStandardTables:
models of our own that use `Modelica.Blocks.Sources.CombiTimeTable`,
`Modelica.Blocks.Tables.CombiTable1Ds` and `CombiTable2Ds`, from the real, unmodified MSL
4.1.0 (`--path`) and from the bundled library (the same names and parameters), against
closed forms and scipy; HeatTransfer.Motor's periodic loss table (the real MSL's
Rotational.CoupledClutches, whose clutches use tables, is in Dymola's tube in
test_msl_reference.py). The real-MSL cases are skipped, saying why, without the MSL at
../shared/msl-4.1.0 (relative to the repository) or $PML_MSL."""

from __future__ import annotations

import os
import pickle
from pathlib import Path

import numpy as np
import pytest
from scipy.interpolate import Akima1DInterpolator, RegularGridInterpolator

import pymodelica_lite as pml
from pymodelica_lite.errors import PmlError

ROOT = Path(__file__).resolve().parents[2]
MSL = Path(os.environ.get("PML_MSL", ROOT.parent / "shared" / "msl-4.1.0"))

NEEDS_MSL = pytest.mark.skipif(
    not (MSL / "Modelica" / "package.mo").is_file(),
    reason=f"the MSL 4.1.0 sources are not at {MSL} (set PML_MSL to the folder that holds "
           f"Modelica/)")
# the library the blocks come from: the real MSL on the path, or the bundled subset
LIBRARIES = pytest.mark.parametrize("library", [pytest.param("msl", marks=NEEDS_MSL),
                                                "bundled"])

SOURCE = """
package Tabs
  model Doc "the CombiTimeTable documentation's example, integrated"
    Modelica.Blocks.Sources.CombiTimeTable src(
      table=[0, 0; 1, 0; 1, 1; 2, 4; 3, 9; 4, 16],
      timeEvents=Modelica.Blocks.Types.TimeEvents.AtDiscontinuities);
    Real x(start=0, fixed=true);
  equation
    der(x) = src.y[1];
  end Doc;
  model Shifted
    Modelica.Blocks.Sources.CombiTimeTable src(table=[0, 0; 1, 2; 3, 3], timeScale=2,
      offset={1}, startTime=1, shiftTime=1);
  end Shifted;
  model Akima
    Modelica.Blocks.Tables.CombiTable1Ds t(
      table=[0, 0, 1; 1, 0.5, 2; 2.5, 2, 0; 3, 2.2, 1; 4.2, 1, 1; 6, 1.5, 0; 7, 3, 2],
      columns={2, 3}, smoothness=Modelica.Blocks.Types.Smoothness.ContinuousDerivative);
    Real x(start=0, fixed=true);
  equation
    t.u = time;
    der(x) = t.y[2];
  end Akima;
  model Bilinear
    Modelica.Blocks.Tables.CombiTable2Ds t(
      table=[0, -1, 0, 2, 5; 0, 1, 2, 0, 4; 1, 3, -1, 2, 2; 3, 0, 5, 1, 1]);
  equation
    t.u1 = time;
    t.u2 = 2*time - 1;
  end Bilinear;
  model FromFile
    parameter String file = "tables.txt";
    Modelica.Blocks.Sources.CombiTimeTable src(tableOnFile=true, fileName=file,
      tableName="tab1");
  end FromFile;
  model OutsideTable
    Modelica.Blocks.Tables.CombiTable1Ds t(table=[0, 0; 1, 1],
      extrapolation=Modelica.Blocks.Types.Extrapolation.NoExtrapolation);
  equation
    t.u = time;
  end OutsideTable;
end Tabs;
"""
DOC = [[0, 0], [1, 0], [1, 1], [2, 4], [3, 9], [4, 16]]
AKIMA_X = np.array([0, 1, 2.5, 3, 4.2, 6, 7])
AKIMA_Y = np.array([[0, 1], [0.5, 2], [2, 0], [2.2, 1], [1, 1], [1.5, 0], [3, 2]])


def _compile(name: str, library: str, source: str = SOURCE) -> pml.Model:
    return pml.compile(name, path=[MSL] if library == "msl" else [], source=source)


def _doc_value(t):
    """The documentation's table: 0 until the jump at 1, then the segments, extrapolated
    through the last two points."""
    x, y = np.array([1, 2, 3, 4.0]), np.array([1, 4, 9, 16.0])
    return np.where(t < 1, 0.0, np.interp(t, x, y) + np.where(t > 4, 7 * (t - 4), 0.0))


def _limits(f, t):
    """f at the result's times, an event's first point (a time given twice) taken as the
    left limit."""
    t = np.asarray(t, float)
    left = np.zeros(len(t), bool)
    left[:-1] = t[:-1] == t[1:]
    return np.where(left, f(t - 1e-12), f(t))


def _doc_integral(t):
    return np.array([np.trapezoid(_doc_value(np.linspace(1, s, 20001)),
                                  np.linspace(1, s, 20001)) if s > 1 else 0.0 for s in t])


@LIBRARIES
def test_combitimetable_documentation_example_integrates_exactly(library):
    m = _compile("Tabs.Doc", library)
    r = m.simulate(stop_time=5, intervals=50, tolerance=1e-9)
    t = r["time"]
    assert list(t).count(1.0) == 2  # the jump at t = 1 is a time event: both limits
    np.testing.assert_allclose(r["src.y[1]"], _limits(_doc_value, t), atol=1e-9)
    # the integral of the pieces: 2.5 + 6.5 + 12.5 + 19.5 = 41 at t = 5
    assert r["x"][-1] == pytest.approx(41.0, abs=1e-6)
    np.testing.assert_allclose(r["x"], _doc_integral(t), atol=1e-6)
    assert r.stats.events >= 1  # the jump at t = 1 is a time event


@LIBRARIES
def test_timescale_offset_starttime_shifttime(library):
    r = _compile("Tabs.Shifted", library).simulate(stop_time=8, intervals=80, tolerance=1e-9)
    t = r["time"]
    table_time = (t - 1) / 2  # shiftTime/timeScale = 0.5 in table time
    expected = 1 + np.where(t < 1, 0.0, np.interp(table_time, [0, 1, 3], [0, 2, 3])
                            + np.where(table_time > 3, 0.5 * (table_time - 3), 0.0))
    np.testing.assert_allclose(r["src.y[1]"], expected, atol=1e-12)


@LIBRARIES
def test_combitable1ds_akima_agrees_with_scipy_and_pickles(library):
    m = _compile("Tabs.Akima", library)
    r = m.simulate(stop_time=7, intervals=70, tolerance=1e-10)
    t = r["time"]
    for k in (0, 1):
        ref = Akima1DInterpolator(AKIMA_X, AKIMA_Y[:, k])
        np.testing.assert_allclose(r[f"t.y[{k + 1}]"], ref(t), atol=1e-12)
    integral = Akima1DInterpolator(AKIMA_X, AKIMA_Y[:, 1]).antiderivative()
    np.testing.assert_allclose(r["x"], integral(t), atol=1e-7)
    # the compiled model travels pickled (model cache, Dask sweeps) with its tables
    again = pickle.loads(pickle.dumps(m)).simulate(stop_time=7, intervals=70, tolerance=1e-10)
    np.testing.assert_allclose(again["t.y[1]"], r["t.y[1]"], rtol=0, atol=0)


@LIBRARIES
def test_combitable2ds_bilinear_agrees_with_scipy(library):
    r = _compile("Tabs.Bilinear", library).simulate(stop_time=3, intervals=30, tolerance=1e-10)
    u1, u2 = np.array([0, 1, 3.0]), np.array([-1, 0, 2, 5.0])
    v = np.array([[1, 2, 0, 4], [3, -1, 2, 2], [0, 5, 1, 1.0]])
    ref = RegularGridInterpolator((u1, u2), v, bounds_error=False, fill_value=None)
    t = r["time"]
    # the algebraic y between the integrator's steps is its interpolation (kinks at the
    # grid lines): within the tolerance
    np.testing.assert_allclose(r["t.y"], ref(np.column_stack([t, 2 * t - 1])), atol=1e-8)


@LIBRARIES
def test_table_from_a_text_file(tmp_path, library):
    path = tmp_path / "tables.txt"
    rows = "\n".join(f"{a} {b}" for a, b in DOC)
    path.write_text(f"#1\n# the documentation's table\ndouble tab1(6,2)\n{rows}\n",
                    encoding="utf-8")
    source = SOURCE.replace('"tables.txt"', f'"{path}"')
    r = _compile("Tabs.FromFile", library, source).simulate(stop_time=5, intervals=50)
    np.testing.assert_allclose(r["src.y[1]"], _limits(_doc_value, r["time"]), atol=1e-9)


@LIBRARIES
def test_a_missing_table_file_names_the_file_and_the_users_component(tmp_path, library):
    source = SOURCE.replace('"tables.txt"', f'"{tmp_path / "nothere.txt"}"')
    with pytest.raises(PmlError) as info:
        _compile("Tabs.FromFile", library, source)
    d = info.value.diagnostics[0]
    assert d.code == "F414"
    assert "cannot read the table file" in d.message and "nothere.txt" in d.message
    assert any("'src'" in n.message for n in d.notes)


@LIBRARIES
def test_no_extrapolation_stops_the_run_outside_the_table(library):
    m = _compile("Tabs.OutsideTable", library)
    with pytest.raises(PmlError) as info:
        m.simulate(stop_time=2)
    d = info.value.diagnostics[0]
    assert d.code == "R710" and "t.y[1]" in d.message and "nan" in d.message
    assert "NoExtrapolation" in d.hint and info.value.time == pytest.approx(1.0, abs=1e-3)


@NEEDS_MSL
@pytest.mark.slow
def test_heat_transfer_motor_periodic_constant_loss_table():
    # lossTable: ConstantSegments, Periodic, [0, 100; 360, 1000; 600, 100] (W) over 2 h
    m = pml.compile("Modelica.Thermal.HeatTransfer.Examples.Motor", path=[MSL])
    r = m.simulate(intervals=720)
    t = r["time"]
    phase = np.mod(t, 600.0)
    expected = np.where(phase < 360.0, 100.0, 1000.0)
    off_jumps = np.abs(phase - np.round(phase / 360.0) * 360.0) > 1e-6
    off_jumps &= np.abs(phase) > 1e-6
    np.testing.assert_allclose(r["lossTable.y[1]"][off_jumps], expected[off_jumps], rtol=0,
                               atol=0)
    assert r.stats.events >= 2 * 12 - 1  # each period's two jumps are time events


BAD = """
package Bad
  model PassObject "an external object passed to a function with an algorithm"
    function f
      input Modelica.Blocks.Types.ExternalCombiTable1D tab;
      input Real u;
      output Real y;
    algorithm
      y := 2*Modelica.Blocks.Tables.Internal.getTable1DValue(tab, 1, u);
    end f;
    parameter Modelica.Blocks.Types.ExternalCombiTable1D tab =
      Modelica.Blocks.Types.ExternalCombiTable1D("NoName", "NoName", [0, 0; 1, 1], {2},
        Modelica.Blocks.Types.Smoothness.LinearSegments);
    Real y = f(tab, time);
  end PassObject;
  model VariableTable "a table built from a variable"
    Real x = time;
    Modelica.Blocks.Tables.CombiTable1Ds t(table=[0, 0; 1, x]);
  equation
    t.u = time;
  end VariableTable;
  model Decreasing
    Modelica.Blocks.Sources.CombiTimeTable s(table=[0, 0; 2, 1; 1, 2]);
  end Decreasing;
end Bad;
"""


@pytest.mark.parametrize("name, code, words", [
    ("Bad.PassObject", "F409", "is the external object 'tab'"),
    ("Bad.VariableTable", "I306", "its arguments must be parameters or constants"),
    ("Bad.Decreasing", "F414", "must be increasing (rows 2 and 3: 2, 1)"),
])
def test_bad_tables_are_clear_errors(name, code, words):
    with pytest.raises(PmlError) as info:
        pml.compile(name, source=BAD)
    d = info.value.diagnostics[0]
    assert d.code == code and words in d.message, d.message
    assert d.span is not None
