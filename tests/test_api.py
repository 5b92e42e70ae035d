"""The Python API's arguments (`api.py`): start values, type checks that name the argument
(ArgumentError, R709), a file's single model, and the progress callback's rate."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite import api

DECAY = """model Decay
  parameter Integer n = 2;
  parameter Boolean flag = false;
  parameter Integer N = 3;
  Real x(start = 1, fixed = true);
  Real y[N](each start = 0, each fixed = true);
equation
  der(x) = -x;
  for i in 1:N loop
    der(y[i]) = if flag then 1 else n;
  end for;
end Decay;
"""

# y is no state: its start value is only the guess that picks the branch of y*y = 4x
BRANCH = """model Branch
  Real x(start = 1, fixed = true);
  Real y(start = -1);
equation
  der(x) = -x;
  y*y = 4*x;
end Branch;
"""


@pytest.fixture(autouse=True)
def _isolated(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "pml-cache"))
    monkeypatch.delenv("PML_PATH", raising=False)
    work = tmp_path / "cwd"
    work.mkdir()
    monkeypatch.chdir(work)


@pytest.fixture(scope="module")
def decay() -> pml.Model:
    return pml.compile("Decay", source=DECAY)


def test_start_value_of_a_fixed_state(decay) -> None:
    """x' = -x with x.start = 3 (fixed): x = 3 exp(-t)."""
    res = decay.simulate(stop_time=2.0, parameters={"x.start": 3.0})
    assert np.allclose(res["x"], 3.0 * np.exp(-res.time), rtol=1e-4, atol=1e-6)
    again = decay.simulate(stop_time=2.0)  # the model itself is unchanged
    assert np.allclose(again["x"], np.exp(-again.time), rtol=1e-4, atol=1e-6)


def test_start_value_as_a_guess_picks_the_branch() -> None:
    """y*y = 4x has two solutions; the start value of y is the guess that chooses one:
    y = -2 exp(-t/2) from the model's start -1, +2 exp(-t/2) from y.start = 1."""
    model = pml.compile("Branch", source=BRANCH)
    below = model.simulate(stop_time=1.0)
    above = model.simulate(stop_time=1.0, parameters={"y.start": 1.0})
    expected = 2.0 * np.exp(-above.time / 2)
    assert np.allclose(above["y"], expected, rtol=1e-4)
    assert np.allclose(below["y"], -2.0 * np.exp(-below.time / 2), rtol=1e-4)


def test_structural_integer_and_boolean_parameters(decay) -> None:
    res = decay.simulate(parameters={"N": 5, "flag": True})
    assert [n for n in res.names if n.startswith("y[")] == [f"y[{i}]" for i in range(1, 6)]
    assert res.final("y[5]") == pytest.approx(1.0)  # flag: der(y) = 1
    assert decay.simulate(parameters={"n": 4.0}).final("y[1]") == pytest.approx(4.0)


@pytest.mark.parametrize("kwargs, argument, message", [
    ({"stop_time": "10"}, "stop_time", "stop_time: expected a number, got '10' (of type str)"),
    ({"start_time": None, "stop_time": -1.0}, "stop_time",
     "stop_time: the stop time -1 is not after the start time 0"),
    ({"start_time": float("nan")}, "start_time", "start_time: expected a finite number, got nan"),
    ({"tolerance": 0}, "tolerance", "tolerance: must be positive, got 0"),
    ({"tolerance": 2.0}, "tolerance", "tolerance: a relative tolerance below 1 is expected, got 2"),
    ({"intervals": 0}, "intervals", "intervals: at least 1 output interval, got 0"),
    ({"intervals": 10.5}, "intervals", "intervals: expected a whole number, got 10.5 (of type float)"),
    ({"interval": -0.1}, "interval", "interval: must be positive, got -0.1"),
    ({"interval": 0.1, "intervals": 10}, "intervals",
     "intervals: give either intervals (their number) or interval (their length), not both"),
    ({"parameters": {"n": "big"}}, "parameters",
     "parameters: 'n' is an Integer: 'big' (of type str) is not a number"),
    ({"parameters": {"n": 2.5}}, "parameters", "parameters: 'n' is an Integer: 2.5 is not a whole number"),
    ({"parameters": {"flag": 1}}, "parameters", "parameters: 'flag' is a Boolean: give true or false, not 1"),
    ({"parameters": {"x": 2.0}}, "parameters", "parameters: 'x' is a variable, not a parameter"),
    ({"parameters": {"x.start": "2"}}, "parameters",
     "parameters: 'x.start' is a Real: '2' (of type str) is not a number"),
    ({"parameters": {"y[1].start": 2.0}}, "parameters",
     "parameters: 'y[1]' is an element of an array: its start value cannot be set on its own"),
    ({"parameters": [("n", 2)]}, "parameters",
     "parameters: expected a dict of names to values, got [('n', 2)] (of type list)"),
    ({"progress": 3}, "progress", "progress: expected a function of the time, got 3 (of type int)"),
])
def test_wrong_arguments_name_the_argument(decay, kwargs, argument, message) -> None:
    with pytest.raises(pml.PmlError) as info:
        decay.simulate(**kwargs)
    err = info.value
    assert isinstance(err, api.ArgumentError)
    assert (err.code, err.argument, err.message) == ("R709", argument, message)


def test_unknown_parameter_is_still_r702(decay) -> None:
    with pytest.raises(pml.PmlError) as info:
        decay.simulate(parameters={"nn": 2})
    assert info.value.code == "R702" and "'nn' is not a parameter" in info.value.message


def test_unknown_keyword_of_simulate() -> None:
    with pytest.raises(api.ArgumentError) as info:
        pml.simulate("Decay", source=DECAY, stop_tme=1.0)
    assert info.value.message == "stop_tme: not an argument of simulate"
    assert info.value.diagnostic.hint == "did you mean 'stop_time'?"


def test_a_file_without_a_name_means_its_only_model(tmp_path) -> None:
    f = tmp_path / "Decay.nmo"
    f.write_text(DECAY, encoding="utf-8")
    assert pml.compile("", file=f).name == "Decay"
    both = tmp_path / "Two.nmo"
    both.write_text(DECAY + BRANCH, encoding="utf-8")
    with pytest.raises(pml.PmlError) as info:
        pml.compile("", file=both)
    assert info.value.code == "L202"
    assert info.value.message == f"{both} defines 2 models: Decay, Branch; which one?"
    with pytest.raises(api.ArgumentError) as info:
        pml.compile("")
    assert info.value.argument == "name"


def test_one_directory_as_the_path(tmp_path) -> None:
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "Decay.nmo").write_text(DECAY, encoding="utf-8")
    assert pml.compile("Decay", str(lib)).name == "Decay"  # not iterated by characters


def test_progress_at_every_twentieth_of_the_grid(decay, monkeypatch) -> None:
    """Without the wall-time limit, the callback is called after every 5 % of the output
    grid, at output points, the last time at the stop time."""
    monkeypatch.setattr(api, "_PROGRESS_PERIOD", 0.0)
    calls: list[float] = []
    res = decay.simulate(stop_time=2.0, intervals=400, progress=calls.append)
    assert calls == pytest.approx(list(np.linspace(0.0, 2.0, 21)[1:]), abs=1e-12)
    assert res.time[-1] == 2.0
    calls.clear()
    decay.simulate(stop_time=1.0, intervals=7, progress=calls.append)  # fewer than 20
    assert calls == pytest.approx([k / 7 for k in range(1, 8)], abs=1e-12)


def test_progress_at_most_every_tenth_of_a_second(decay) -> None:
    calls: list[tuple[float, float]] = []
    start = time.perf_counter()
    decay.simulate(stop_time=5.0, intervals=2000,
                   progress=lambda t: calls.append((time.perf_counter(), t)))
    wall = time.perf_counter() - start
    assert 1 <= len(calls) <= 1 + wall / api._PROGRESS_PERIOD
    assert calls[-1][1] == 5.0
    times = [t for _, t in calls]
    assert times == sorted(times)
    gaps = np.diff([start] + [c for c, _ in calls[:-1]])
    assert np.all(gaps >= api._PROGRESS_PERIOD)  # the last call (at the end) may come sooner


def test_progress_changes_results_less_than_the_tolerance(decay) -> None:
    plain = decay.simulate(stop_time=1.0)
    paused = decay.simulate(stop_time=1.0, progress=lambda t: None)
    exact = math.exp(-1.0)
    assert abs(plain.final("x") - exact) < 1e-5
    assert abs(paused.final("x") - exact) < 1e-5


def test_check_refuses_a_deeply_nested_expression_with_its_limit(tmp_path):
    # found by the mutation fuzzer (issue 9 §5): `pml check` lowered without the room for
    # recursion that flatten and compile give, and hit a RecursionError before the F409 limit
    f = tmp_path / "Deep.mo"
    f.write_text("model Deep\n  Real y = (" + "if time > 1 then 0 else " * 1200 + "1);\nend Deep;\n")
    with pytest.raises(pml.PmlError) as e:
        pml.check(str(f), cache=False)
    assert e.value.diagnostics[0].code == "F409"
    assert "nested more than 1000 levels" in e.value.diagnostics[0].message
