"""The on-disk cache of compiled models (`model_cache`, used by `pml simulate` and
`pml compare`, and by `pml.compile(..., cache_model=True)`): a hit skips the compile, and
any change to what the model was read from compiles again. Also: a model pickled before
its first run (as the cache stores it) still builds the state selections it switches to.
"""

from __future__ import annotations

import pickle
import random
import warnings

import networkx as nx
import numpy as np
import pytest
from e2e_models import model_file

import pymodelica_lite as pml
from pymodelica_lite import api, cli
from pymodelica_lite.structure.blt import _strong_components

DECAY = "model Decay\n  parameter Real k = {k};\n  Real x(start = 1, fixed = true);\nequation\n" \
        "  der(x) = -k * x;\nend Decay;\n"


@pytest.fixture(autouse=True)
def _private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("PML_NO_CACHE", raising=False)
    monkeypatch.delenv("PML_PATH", raising=False)
    monkeypatch.chdir(tmp_path)


def _count_compiles(monkeypatch) -> list[str]:
    seen: list[str] = []
    real = api._compile

    def counting(name, *args):
        seen.append(name)
        return real(name, *args)

    monkeypatch.setattr(api, "_compile", counting)
    return seen


def test_a_second_compile_is_a_hit_and_an_edit_is_a_miss(tmp_path, monkeypatch):
    (tmp_path / "Decay.nmo").write_text(DECAY.format(k=2), encoding="utf-8")
    seen = _count_compiles(monkeypatch)
    first = pml.compile("Decay", cache_model=True)
    again = pml.compile("Decay", cache_model=True)
    assert seen == ["Decay"]  # the second came from the cache
    r = again.simulate(stop_time=1.0, tolerance=1e-9)
    assert r.final("x") == pytest.approx(np.exp(-2.0), rel=1e-5)
    assert first.compiled.trace is not None and again.compiled.trace is None
    # another value of k in the file: compiled again, with the new value
    (tmp_path / "Decay.nmo").write_text(DECAY.format(k=3), encoding="utf-8")
    r = pml.compile("Decay", cache_model=True).simulate(stop_time=1.0, tolerance=1e-9)
    assert seen == ["Decay", "Decay"]
    assert r.final("x") == pytest.approx(np.exp(-3.0), rel=1e-5)
    # other parameter values or redeclarations are other entries
    pml.compile("Decay", cache_model=True, parameters={"k": 4.0})
    assert len(seen) == 3
    # without cache_model (the API's default) nothing is reused
    pml.compile("Decay")
    assert len(seen) == 4


def test_a_new_file_that_shadows_a_class_is_a_miss(tmp_path, monkeypatch):
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "Decay.nmo").write_text(DECAY.format(k=2), encoding="utf-8")
    seen = _count_compiles(monkeypatch)
    pml.compile("Decay", [lib], cache_model=True)
    pml.compile("Decay", [lib], cache_model=True)
    assert len(seen) == 1
    # the current directory comes after --path: a Decay there does not shadow ...
    (tmp_path / "Decay.nmo").write_text(DECAY.format(k=5), encoding="utf-8")
    r = pml.compile("Decay", [lib], cache_model=True).simulate(stop_time=1.0, tolerance=1e-9)
    assert r.final("x") == pytest.approx(np.exp(-2.0), rel=1e-5)
    # ... but a package directory added in front of it does (its listing changed)
    (lib / "Decay.nmo").unlink()
    r = pml.compile("Decay", [lib], cache_model=True).simulate(stop_time=1.0, tolerance=1e-9)
    assert r.final("x") == pytest.approx(np.exp(-5.0), rel=1e-5)


def test_the_warnings_of_the_compile_are_given_on_a_hit_too(tmp_path):
    text = "model W\n  parameter Real k(start = 2);\n  Real x(start = 1, fixed = true);\nequation\n" \
           "  der(x) = -k * x;\nend W;\n"
    (tmp_path / "W.nmo").write_text(text, encoding="utf-8")
    for _ in range(2):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            pml.compile("W", cache_model=True)
        assert [str(w.message) for w in caught], "the missing value of k is a warning"
        assert any("'k'" in str(w.message) for w in caught)


def test_the_command_line_reuses_the_compiled_model(tmp_path, monkeypatch, capsys):
    (tmp_path / "Decay.nmo").write_text(DECAY.format(k=2), encoding="utf-8")
    seen = _count_compiles(monkeypatch)
    for _ in range(2):
        assert cli.main(["simulate", "Decay", "--vars", "^x$", "--tolerance", "1e-9"]) == 0
        assert "x = 0.135335" in capsys.readouterr().out
    assert cli.main(["simulate", "Decay", "--no-cache", "-q"]) == 0
    assert len(seen) == 2  # the second run was a hit; --no-cache compiles


def test_a_model_pickled_before_its_first_run_still_switches_states():
    # what the cache stores: the model right after compiling, before any run built the
    # other state selections the run switches to
    m = pml.compile("LoopingPendulum", file=model_file("LoopingPendulum"))
    blob = pickle.dumps(m)
    ref = m.simulate(stop_time=3, intervals=60)
    assert ref.stats.state_switches, "the looping pendulum must change its states"
    res = pickle.loads(blob).simulate(stop_time=3, intervals=60)
    assert res.stats.state_switches == ref.stats.state_switches
    np.testing.assert_array_equal(res.values, ref.values)


@pytest.mark.parametrize("seed", range(5))
def test_strong_components_agree_with_networkx(seed):
    rng = random.Random(seed)
    n = rng.randint(1, 60)
    succ = [[rng.randrange(n) for _ in range(rng.randint(0, 3))] for _ in range(n)]
    g = nx.DiGraph()
    g.add_nodes_from(range(n))
    g.add_edges_from((a, b) for a, bs in enumerate(succ) for b in bs)
    ours = sorted(sorted(c) for c in _strong_components(succ))
    theirs = sorted(sorted(c) for c in nx.strongly_connected_components(g))
    assert ours == theirs


def test_strong_components_of_a_long_cycle_do_not_recurse():
    n = 100_000
    succ = [[(i + 1) % n] for i in range(n)]
    (comp,) = _strong_components(succ)
    assert sorted(comp) == list(range(n))
