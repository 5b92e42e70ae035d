"""`SimResult` export (backend/results.py): CSV round trip, the MAT v4 file in the
Dymola/OpenModelica result layout read back with scipy.io.loadmat and decoded by the rules
of that format (not by pml), pandas, and atomic writes (a failed write leaves no temporary
file and keeps an older file intact)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import scipy.io

import pymodelica_lite as pml
from pymodelica_lite.backend.results import SimResult
from pymodelica_lite.compare import read_csv

SOURCE = """
model StepRC "RC low-pass driven by a step at t = 0.25"
  parameter Real R = 2 "Resistance";
  parameter Real C = 0.5 "Capacitance";
  parameter Real k = 3 "Step height";
  Real u "Input voltage";
  Real v(start = 1, fixed = true) "Capacitor voltage";
  Real i "Current";
equation
  u = if time >= 0.25 then k else 0;
  C*der(v) = i;
  u - v = R*i;
end StepRC;
"""


@pytest.fixture(scope="module")
def result() -> SimResult:
    m = pml.compile("StepRC", source=SOURCE)
    return m.simulate(stop_time=1, tolerance=1e-8, intervals=20)


def test_fixture_has_an_event_with_duplicated_time(result):
    assert result.stats.event_times == pytest.approx([0.25])
    assert np.sum(result.time == result.stats.event_times[0]) == 2


# ---------------------------------------------------------------- CSV


def test_csv_round_trip(result, tmp_path):
    p = result.to_csv(tmp_path / "r.csv")
    assert Path(p) == tmp_path / "r.csv"
    header, data = read_csv(p)
    assert header == ["time", *result.names]
    assert data.shape == (len(result.time), len(result.names) + 1)
    np.testing.assert_array_equal(data[:, 0], result.time)  # exact: repr round-trips
    for j, n in enumerate(result.names, start=1):
        np.testing.assert_array_equal(data[:, j], result[n], err_msg=n)
    text = Path(p).read_text(encoding="utf-8")
    assert text.splitlines()[0] == ",".join(f'"{n}"' for n in header)
    assert text.endswith("\n") and "\r" not in text


def test_csv_selected_names(result, tmp_path):
    header, data = read_csv(result.to_csv(tmp_path / "r.csv", ["v", "u"]))
    assert header == ["time", "v", "u"]
    np.testing.assert_array_equal(data[:, 1], result["v"])
    np.testing.assert_array_equal(data[:, 2], result["u"])


def test_result_names_are_user_names(result):
    """Every name in the result (trajectories and parameters) is one of the model's, or
    the derivative of its state as the model writes it (`der(v)`, as other tools record)."""
    user = {"R", "C", "k", "u", "v", "i"}
    assert set(result.names) <= user | {"der(v)"} and {"u", "v", "i", "der(v)"} <= set(result.names)
    # der(v) is the derivative: C*der(v) = i
    np.testing.assert_allclose(result["der(v)"], result["i"] / 0.5, rtol=1e-12, atol=1e-12)
    assert set(result.parameters) <= user, sorted(result.parameters)


# ---------------------------------------------------------------- MAT v4


def _strings(matrix: np.ndarray, columnwise: bool) -> list[str]:
    """Rows (or columns) of a char matrix from loadmat(chars_as_strings=False)."""
    m = matrix.T if columnwise else matrix
    return ["".join(row).rstrip(" \x00") for row in m]


def _load(path) -> dict:
    return scipy.io.loadmat(str(path), chars_as_strings=False)


def _decode(mat: dict, wanted=None) -> dict[str, np.ndarray]:
    """Values by name (all, or those in `wanted`), by the rules of the Dymola 'binTrans'
    layout: dataInfo(:, j) = (matrix, index, interpolation, extrapolation); matrix 0 = time
    (the abscissa), 1 = data_1 (its rows: one per parameter, 2 columns for the first and
    last time), 2 = data_2 (its rows: one per variable); a negative index means the negated
    value."""
    names = _strings(mat["name"], columnwise=True)
    info = mat["dataInfo"]
    out = {}
    for j, n in enumerate(names):
        if wanted is not None and n not in wanted:
            continue
        block, idx = int(info[0, j]), int(info[1, j])
        sign = -1.0 if idx < 0 else 1.0
        row = abs(idx) - 1
        if block in (0, 2):
            out[n] = sign*mat["data_2"][row, :]
        else:
            out[n] = sign*mat["data_1"][row, :]
    return out


def test_mat_header_matrices(result, tmp_path):
    mat = _load(result.to_mat(tmp_path / "r.mat"))
    assert {"Aclass", "name", "description", "dataInfo", "data_1", "data_2"} <= set(mat)
    assert _strings(mat["Aclass"], columnwise=False) == ["Atrajectory", "1.1", "", "binTrans"]
    names = _strings(mat["name"], columnwise=True)
    assert names[0] == "time"
    n = len(names)
    assert mat["description"].shape[1] == n  # descriptions column-wise too
    assert mat["dataInfo"].shape == (4, n)
    assert np.issubdtype(mat["dataInfo"].dtype, np.integer)
    assert tuple(mat["dataInfo"][:2, 0]) == (0, 1)  # time: the abscissa, row 1 of data_2


def test_mat_names_and_descriptions(result, tmp_path):
    mat = _load(result.to_mat(tmp_path / "r.mat"))
    names = _strings(mat["name"], columnwise=True)
    desc = dict(zip(names, _strings(mat["description"], columnwise=True)))
    assert {"time", "u", "v", "i", "R", "C", "k"} <= set(names)
    assert desc["v"] == "Capacitor voltage"
    assert desc["R"] == "Resistance"


def test_mat_trajectories_decode_to_the_simulated_values(result, tmp_path):
    mat = _load(result.to_mat(tmp_path / "r.mat"))
    assert mat["data_2"].shape[1] == len(result.time)
    values = _decode(mat, {"time", "u", "v", "i"})
    np.testing.assert_array_equal(values["time"], result.time)
    for n in ("u", "v", "i"):
        np.testing.assert_array_equal(values[n], result[n], err_msg=n)


def test_mat_parameters_decode_to_their_values(result, tmp_path):
    mat = _load(result.to_mat(tmp_path / "r.mat"))
    params = {"R": 2.0, "C": 0.5, "k": 3.0}  # as written in SOURCE
    assert mat["data_1"].shape[1] == 2
    np.testing.assert_array_equal(mat["data_1"][0], [result.time[0], result.time[-1]])
    info = mat["dataInfo"]
    names = _strings(mat["name"], columnwise=True)
    for n, v in params.items():
        (j,) = [j for j, m in enumerate(names) if m == n and info[0, j] == 1]  # in data_1
        row = abs(int(info[1, j])) - 1
        np.testing.assert_array_equal(mat["data_1"][row], [v, v], err_msg=n)


def test_mat_names_are_unique(result, tmp_path):
    names = _strings(_load(result.to_mat(tmp_path / "r.mat"))["name"], columnwise=True)
    assert len(names) == len(set(names)), names


def test_mat_of_a_hand_built_result(tmp_path):
    """A result made by hand (no simulator): every value decodes back exactly."""
    t = np.array([0.0, 0.5, 0.5, 1.0])
    vals = np.array([[1.0, 2.0, 3.0, 4.0], [-1.0, 0.0, 1e-300, 1e300]])
    r = SimResult("Hand", t, ["a.b", "c"], vals, descriptions={"c": "the c"})
    mat = _load(r.to_mat(tmp_path / "h.mat"))
    values = _decode(mat)
    assert _strings(mat["name"], columnwise=True) == ["time", "a.b", "c"]
    np.testing.assert_array_equal(values["time"], t)
    np.testing.assert_array_equal(values["a.b"], vals[0])
    np.testing.assert_array_equal(values["c"], vals[1])


# ---------------------------------------------------------------- pandas


def test_to_pandas(result):
    df = result.to_pandas()
    assert list(df.columns) == ["time", *result.names]
    assert len(df) == len(result.time)
    np.testing.assert_array_equal(df["time"].to_numpy(), result.time)
    for n in result.names:
        np.testing.assert_array_equal(df[n].to_numpy(), result[n], err_msg=n)


# ---------------------------------------------------------------- atomic writes


def _fail_replace(monkeypatch):
    def replace(src, dst):
        raise OSError(28, "No space left on device (simulated)")
    monkeypatch.setattr(os, "replace", replace)


def _fail_write(monkeypatch):
    real_fdopen = os.fdopen

    class Failing:
        def __init__(self, f):
            self.f = f

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()
            return False

        def write(self, data):
            self.f.write(data[: len(data)//2])  # half of it lands on disk, then the disk is full
            raise OSError(28, "No space left on device (simulated)")

    monkeypatch.setattr(os, "fdopen", lambda fd, *a, **k: Failing(real_fdopen(fd, *a, **k)))


@pytest.mark.parametrize("fmt", ["csv", "mat"])
@pytest.mark.parametrize("failure", [_fail_replace, _fail_write], ids=["replace", "write"])
def test_failed_write_leaves_no_partial_file(result, tmp_path, monkeypatch, fmt, failure):
    out = tmp_path / "out"
    out.mkdir()
    target = out / f"r.{fmt}"
    target.write_bytes(b"old result")
    failure(monkeypatch)
    with pytest.raises(OSError):
        (result.to_csv if fmt == "csv" else result.to_mat)(target)
    monkeypatch.undo()
    assert sorted(p.name for p in out.iterdir()) == [f"r.{fmt}"]  # no temporary file left
    assert target.read_bytes() == b"old result"


@pytest.mark.parametrize("fmt", ["csv", "mat"])
def test_failed_write_without_old_file_leaves_nothing(result, tmp_path, monkeypatch, fmt):
    _fail_replace(monkeypatch)
    with pytest.raises(OSError):
        (result.to_csv if fmt == "csv" else result.to_mat)(tmp_path / f"r.{fmt}")
    monkeypatch.undo()
    assert list(tmp_path.iterdir()) == []


def test_successful_write_replaces_old_file(result, tmp_path):
    target = tmp_path / "r.csv"
    target.write_text("old", encoding="utf-8")
    result.to_csv(target)
    assert read_csv(target)[0][0] == "time"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv"]


def test_failed_plot_write_leaves_no_temporary_file(result, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    target = tmp_path / "p.png"
    _fail_replace(monkeypatch)
    with pytest.raises(OSError):
        result.plot("v", path=target)
    monkeypatch.undo()
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(os.name != "posix", reason="POSIX permission bits")
@pytest.mark.parametrize("fmt", ["csv", "mat", "png"])
def test_result_files_get_the_permissions_of_new_files(result, tmp_path, fmt):
    """Written through a private temporary file, but readable like any new file (umask),
    and an existing file keeps its permissions."""
    old = os.umask(0o022)
    try:
        target = tmp_path / f"r.{fmt}"
        write = {"csv": result.to_csv, "mat": result.to_mat,
                 "png": lambda p: result.plot("v", path=p)}[fmt]
        write(target)
        assert target.stat().st_mode & 0o777 == 0o644
        target.chmod(0o640)
        write(target)
        assert target.stat().st_mode & 0o777 == 0o640
    finally:
        os.umask(old)


def test_discrete_variables_are_trajectories_not_parameters(tmp_path):
    """A discrete variable changes at events: it is a trajectory in the result (and in
    data_2 of a MAT file), never a parameter with its final value."""
    src = """
    model Counter
      parameter Real k = 2;
      Real x(start = 0, fixed = true);
      discrete Integer n(start = 0, fixed = true);
    equation
      der(x) = k;
      when x > 1 then
        n = pre(n) + 1;
      end when;
    end Counter;
    """
    r = pml.compile("Counter", source=src).simulate(stop_time=1, intervals=4)
    assert r.parameters == {"k": 2.0}
    assert r["n"][0] == 0 and r["n"][-1] == 1
    mat = _load(r.to_mat(tmp_path / "c.mat"))
    names = _strings(mat["name"], columnwise=True)
    block = {n: int(mat["dataInfo"][0, j]) for j, n in enumerate(names)}
    assert block["n"] == 2 and block["k"] == 1  # n in data_2 (trajectories), k in data_1
    np.testing.assert_array_equal(_decode(mat, {"n"})["n"], r["n"])
