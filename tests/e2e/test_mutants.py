"""Mutated input (issue 9 §5): 200 seeded mutants of the library's and the tests' models,
each compiled and simulated for 0.2 s by `benchmarks/fuzz_mutants.py` (the large run is
that script: `python benchmarks/fuzz_mutants.py --count 10000`). Every failure must be a
`PmlError` and no mutant may run for 20 s.

The fuzzer's own pieces are checked too: a mutant depends only on its seed and index, and
the outcome of a mutant is classified as the script reports it."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

_SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "fuzz_mutants.py"
COUNT = 200
SEED = 9

# Internal errors found by the large run whose causes lie in the back end, where others are
# working for issue 9 (initialization, events, integration), each with a reproducer: the
# exception type and the file of the innermost pml frame. Remove an entry when its fix
# lands: the test then holds the fix.
_KNOWN_ELSEWHERE: set[tuple[str, str]] = set()  # all four causes found are fixed


@pytest.fixture(scope="module")
def fuzz():
    spec = importlib.util.spec_from_file_location("fuzz_mutants", _SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules["fuzz_mutants"] = module  # dataclasses look their module up by name
    spec.loader.exec_module(module)
    return module


def _file_of(key: str) -> str:
    """'RuntimeError at backend/events.py:141 in fire_whens' -> 'backend/events.py'."""
    return key.split(" at ", 1)[1].split(":", 1)[0]


def test_no_mutant_raises_an_internal_error_or_hangs(fuzz):
    report = fuzz.fuzz(COUNT, seed=SEED, jobs=2, timeout=20.0)
    assert report.count == COUNT
    internal = {key: o.message for key, (_, _, o) in report.internal.items()
                if (key.split()[0], _file_of(key)) not in _KNOWN_ELSEWHERE}
    assert internal == {}
    assert [m.index for m in report.timeouts] == []
    assert [m.index for m, _ in report.crashes] == []
    # the mutants reach every phase: some run, some fail in the parser, some later
    assert report.kinds["ok"] > COUNT // 20
    assert any(c.startswith("P") for c in report.codes)
    assert any(c[0] in "IFLS" for c in report.codes)


def test_a_mutant_depends_only_on_its_seed_and_index(fuzz):
    corpus = fuzz.load_corpus()
    a = [fuzz.make_mutant(corpus, 3, i) for i in (0, 17, 4242)]
    b = [fuzz.make_mutant(corpus, 3, i) for i in (4242, 17, 0)][::-1]
    assert a == b
    assert a[0].text != a[1].text
    assert all(m.what for m in a)


def test_outcomes_are_classified(fuzz):
    ok = "model M\n  Real x(start = 1, fixed = true);\nequation\n  der(x) = -x;\nend M;\n"
    assert fuzz.run_mutant(ok, "M", 0.2).kind == "ok"
    bad = fuzz.run_mutant(ok.replace("der(x)", "der(y)"), "M", 0.2)
    assert (bad.kind, bad.code) == ("pml", "L210")
    missing = fuzz.run_mutant(ok, "NoSuchModel", 0.2)
    assert missing.kind == "pml" and missing.code.startswith("L")


def test_a_hang_is_a_timeout_and_the_run_goes_on(fuzz, monkeypatch):
    hang = fuzz.Mutant(index=0, file="f", target="M", text="hang", what=())
    after = fuzz.Mutant(index=1, file="f", target="M", text="fine", what=())
    monkeypatch.setattr(fuzz, "run_mutant", _hang_on_request)  # the workers are forked
    done = {m.index: o.kind for m, o in fuzz.run_all([hang, after], 1, 1.0, 0.2)}
    assert done == {0: "timeout", 1: "ok"}


def _hang_on_request(text, target, stop_time):
    import time

    from fuzz_mutants import Outcome

    if text == "hang":
        time.sleep(60)
    return Outcome("ok")
