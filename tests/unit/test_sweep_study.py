"""A sweep's description (`sweep_study`): the designs' points (grid combinations, the
Latin hypercube's one-sample-per-stratum property, Sobol' within its ranges, whole
numbers for Integer ranges, log scale), the TOML study file with the line of a wrong key,
and the Pareto front against a brute-force dominance check."""

from __future__ import annotations

import itertools
import textwrap

import numpy as np
import pytest

pd = pytest.importorskip("pandas")

from pymodelica_lite.errors import SweepError  # noqa: E402
from pymodelica_lite.sweep import pareto_front  # noqa: E402
from pymodelica_lite.sweep_study import load_study, make_points, make_study  # noqa: E402

KINDS = {"a": "real", "b": "real", "n": "integer", "flag": "boolean"}


def _points(**kw):
    kw.setdefault("outputs", ["x"])
    study = make_study("M", kw.pop("parameters"), kw.pop("outputs"), **kw)
    return make_points(study, KINDS)


def test_grid_is_every_combination_in_order():
    pts = _points(parameters={"a": [1.0, 2.0], "n": {"min": 1, "max": 3},
                              "flag": [True, False]})
    assert len(pts) == 12 and pts.index.name == "point"
    assert list(pts.itertuples(index=False, name=None)) == list(
        itertools.product([1.0, 2.0], [1, 2, 3], [True, False]))
    assert pts["n"].dtype == np.int64 and pts["a"].dtype == np.float64


def test_grid_range_with_steps_and_log():
    pts = _points(parameters={"a": {"min": 1, "max": 100, "steps": 3, "log": True},
                              "b": {"min": 0, "max": 1, "steps": 5}})
    assert sorted(set(pts["a"])) == pytest.approx([1.0, 10.0, 100.0])
    assert sorted(set(pts["b"])) == pytest.approx([0, 0.25, 0.5, 0.75, 1.0])


def test_grid_real_range_needs_steps():
    with pytest.raises(SweepError, match="a range in a grid needs steps"):
        _points(parameters={"a": {"min": 0, "max": 1}})


def test_latin_hypercube_has_one_sample_per_stratum():
    n = 40
    pts = _points(parameters={"a": {"min": 2, "max": 4}, "b": {"min": -1, "max": 1}},
                  design="lhs", samples=n, seed=3)
    for col, lo, hi in (("a", 2, 4), ("b", -1, 1)):
        strata = np.floor((pts[col] - lo) / (hi - lo) * n).astype(int)
        assert sorted(strata) == list(range(n))
    # the seed makes it repeatable, another seed gives other points
    again = _points(parameters={"a": {"min": 2, "max": 4}, "b": {"min": -1, "max": 1}},
                    design="lhs", samples=n, seed=3)
    other = _points(parameters={"a": {"min": 2, "max": 4}, "b": {"min": -1, "max": 1}},
                    design="lhs", samples=n, seed=4)
    pd.testing.assert_frame_equal(pts, again)
    assert not np.allclose(pts["a"], other["a"])


def test_sobol_integer_and_choice_dimensions():
    pts = _points(parameters={"a": {"min": 0.5, "max": 1.5}, "n": {"min": 4, "max": 7},
                              "b": [10.0, 20.0, 30.0]}, design="sobol", samples=64)
    assert pts["a"].between(0.5, 1.5).all()
    assert set(pts["n"]) == {4, 5, 6, 7} and pts["n"].dtype == np.int64
    # a balanced Sobol' set (64 points) puts 16 in each quarter of [0, 1): each whole
    # number of 4..7 and... each third of the choice gets about a third
    assert pts["n"].value_counts().tolist() == [16, 16, 16, 16]
    assert set(pts["b"]) == {10.0, 20.0, 30.0}
    assert all(abs(c - 64 / 3) <= 2 for c in pts["b"].value_counts())


def test_log_range_sampled_in_log_scale():
    pts = _points(parameters={"a": {"min": 1e-3, "max": 1e1, "log": True}}, design="lhs",
                  samples=400, seed=1)
    decades = np.floor(np.log10(pts["a"])).astype(int).value_counts()
    assert sorted(decades.index) == [-3, -2, -1, 0]
    assert all(c == 100 for c in decades)


def test_points_from_csv_with_a_swept_redeclaration(tmp_path):
    csv = tmp_path / "p.csv"
    csv.write_text("a,n\n1.5,2\n2.5,3\n")
    study = make_study("M", None, ["x"], points=str(csv), redeclare={"c": ["P.A", "P.B"]})
    pts = make_points(study, KINDS)
    assert list(pts.itertuples(index=False, name=None)) == [
        (1.5, 2, "P.A"), (1.5, 2, "P.B"), (2.5, 3, "P.A"), (2.5, 3, "P.B")]


@pytest.mark.parametrize("kw,words", [
    ({"parameters": {"a": [1]}, "design": "random"}, "unknown design 'random'"),
    ({"parameters": {"a": {"min": 0, "max": 1}}, "design": "lhs"}, "needs samples"),
    ({"parameters": {"a": {"min": 1, "max": 0}}}, "min < max"),
    ({"parameters": {"a": {"min": 0, "max": 1, "step": 3}}}, "unknown key 'step'"),
    ({"parameters": {"a": []}}, "the list of values is empty"),
    ({"parameters": {"a": ["x"]}}, "expected numbers or true/false"),
    ({"parameters": {"a": [1, 1]}}, "a value is listed twice"),
    ({"parameters": {}}, "nothing to sweep"),
    ({"parameters": {"a": [1]}, "outputs": []}, "give the outputs"),
    ({"parameters": {"a": [1]}, "simulate": {"stop": 3}}, "unknown simulation setting"),
])
def test_bad_descriptions(kw, words):
    kw.setdefault("outputs", ["x"])
    with pytest.raises(SweepError, match=words) as e:
        make_study("M", kw.pop("parameters"), kw.pop("outputs"), **kw)
    assert e.value.code == "R730"


def test_integer_values_must_be_whole():
    with pytest.raises(SweepError, match="'n' is an Integer"):
        _points(parameters={"n": [1, 2.5]})


def test_toml_study(tmp_path):
    (tmp_path / "study.toml").write_text(textwrap.dedent("""
        model = "NavalArchitecture.Simulations.SolarBoat"
        [design]
        kind = "sobol"
        samples = 8
        seed = 7
        [parameters]
        "boat.propulsion.gearbox.data.ratio" = { min = 1.5, max = 3.5 }
        "boat.energy.nPanels" = [4, 6]
        [redeclare]
        "boat.energy.panel" = ["A.P1", "A.P2"]
        [outputs]
        v = "mean(velocity_m_s, stop - 5, stop)"
        [simulate]
        stop_time = 10
        [run]
        workers = 2
        output = "out/results.parquet"
    """))
    study, run, plot = load_study(tmp_path / "study.toml")
    assert study.design == "sobol" and study.samples == 8 and study.seed == 7
    assert [d.name for d in study.dimensions] == [
        "boat.energy.panel", "boat.propulsion.gearbox.data.ratio", "boat.energy.nPanels"]
    assert study.dimensions[0].redeclare and study.dimensions[0].values == ("A.P1", "A.P2")
    assert study.outputs[0].text == "mean(velocity_m_s, stop - 5, stop)"
    assert study.simulate == {"stop_time": 10}
    assert run == {"workers": 2, "output": str(tmp_path / "out" / "results.parquet")}
    assert plot == {}


def test_toml_errors_point_at_the_line(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('model = "M"\n[parameters]\nk = [1, 2]\n[outputs]\nv = "x"\n'
                 '[simulate]\nstoptime = 3\n')
    with pytest.raises(SweepError, match="unknown simulation setting 'stoptime'") as e:
        load_study(f)
    assert (e.value.span.file, e.value.span.line) == (str(f), 7)
    f.write_text('model = "M"\n[parameters]\nk = [1, 2\n')
    with pytest.raises(SweepError, match="not valid TOML") as e:
        load_study(f)
    assert e.value.span.line == 3
    f.write_text('model = "M"\n[parameters]\nk = [1, 2]\n[outputs]\nv = "mean(x,"\n')
    with pytest.raises(SweepError, match="output 'v'") as e:
        load_study(f)
    assert e.value.code == "R731"


def _dominated_brute(values: np.ndarray) -> np.ndarray:
    """Row i is dominated when some row is <= in every column and < in one (minimize)."""
    n = len(values)
    return np.array([any(all(values[j] <= values[i]) and any(values[j] < values[i])
                         for j in range(n) if j != i) for i in range(n)])


def test_pareto_front_against_brute_force():
    rng = np.random.default_rng(5)
    frame = pd.DataFrame({"cost": rng.uniform(0, 1, 200), "speed": rng.uniform(0, 1, 200),
                          "mass": rng.integers(0, 4, 200).astype(float),
                          "status": ["ok"] * 199 + ["failed"]})
    front = pareto_front(frame, {"cost": "min", "speed": "max", "mass": "min"})
    ok = frame["status"] == "ok"
    values = frame.loc[ok, ["cost", "speed", "mass"]].to_numpy() * [1, -1, 1]
    expected = ~_dominated_brute(values)
    assert front[ok].tolist() == expected.tolist()
    assert not front.iloc[-1]  # a failed point is never on the front
    assert 0 < front.sum() < 200


def test_pareto_front_small_case():
    frame = pd.DataFrame({"x": [1, 2, 3, 2, 1], "y": [1, 3, 4, 2, 1]})
    # maximize y, minimize x: (1,1) twice (equal, neither dominates), (2,3), (3,4)
    front = pareto_front(frame, {"x": "min", "y": "max"})
    assert front.tolist() == [True, True, True, False, True]
    with pytest.raises(SweepError, match="'min' or 'max'"):
        pareto_front(frame, {"x": "least"})
