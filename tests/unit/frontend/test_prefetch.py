"""Parallel cold parsing of a directory package into the parse cache (`Library.prefetch`,
`parse_cache.prime`): the workers' entries are the trees a parse in this process gives,
the walk that follows reads every file from the cache, a file that does not parse is
left to the walk (which reports it as before), and nothing happens without a cache
directory, with one job, or with everything cached. Counts and compares; no timers."""

from __future__ import annotations

from pathlib import Path

import pytest

from pymodelica_lite.errors import ParseError
from pymodelica_lite.frontend import parse_cache as pc
from pymodelica_lite.frontend.library import Library
from pymodelica_lite.frontend.parse_cache import ParseCache
from pymodelica_lite.syntax.parser import parse


def _package(root: Path, broken: bool = False) -> Path:
    """A directory package P with sub-package Q and 12 models (a broken one if asked)."""
    p = root / "P"
    (p / "Q").mkdir(parents=True)
    (p / "package.mo").write_text('package P "p"\nend P;\n', encoding="utf-8")
    (p / "Q" / "package.mo").write_text("within P;\npackage Q\nend Q;\n", encoding="utf-8")
    for i in range(12):
        d = p if i % 2 else p / "Q"
        within = "P" if i % 2 else "P.Q"
        body = f"  Real x{i}(start = {i}) annotation(Dialog(group = \"g{i}\"));\n"
        if broken and i == 5:
            body = "  Real x = ;\n"
        (d / f"M{i}.mo").write_text(
            f"within {within};\nmodel M{i} \"model {i}\"\n{body}equation\n  der(x{i}) = -x{i};\n"
            f"  annotation(Icon(graphics = {{Line(points = {{{{0, 0}}, {{{i}, 1}}}})}}));\n"
            f"end M{i};\n", encoding="utf-8")
    return p


@pytest.fixture
def no_minimum(monkeypatch):
    monkeypatch.setattr(pc, "_PRIME_MIN_BYTES", 0)


def test_prefetch_fills_the_cache_with_the_same_trees(tmp_path, no_minimum):
    _package(tmp_path)
    lib = Library((tmp_path,), cache=ParseCache(tmp_path / "cache"))
    root = lib.find("P")
    assert lib.prefetch(root, jobs=2) == 13  # Q/package.mo and the 12 models (P's is loaded)
    assert lib.prefetch(root, jobs=2) == 0  # all cached now
    walker = Library((tmp_path,), cache=ParseCache(tmp_path / "cache"))
    names = [c.dotted for c in walker.walk(walker.find("P"))]
    assert len(names) == 14 and "P.Q.M4" in names and "P.M5" in names
    assert walker.cache.misses == 0 and walker.cache.hits == 14
    for file, sd in walker._files.items():  # noqa: SLF001
        assert sd == parse(Path(file).read_text(encoding="utf-8"), file)


def test_prefetch_leaves_a_broken_file_to_the_walk(tmp_path, no_minimum):
    _package(tmp_path, broken=True)
    lib = Library((tmp_path,), cache=ParseCache(tmp_path / "cache"))
    assert lib.prefetch(lib.find("P"), jobs=2) == 12  # all but the broken one
    with pytest.raises(ParseError) as prefetched:
        list(lib.walk(lib.find("P")))
    plain = Library((tmp_path,), cache=ParseCache(None))
    with pytest.raises(ParseError) as direct:
        list(plain.walk(plain.find("P")))
    assert prefetched.value.diagnostics == direct.value.diagnostics
    assert prefetched.value.code == "P101"


def test_prefetch_does_nothing_without_a_reason(tmp_path, monkeypatch):
    _package(tmp_path)
    nocache = Library((tmp_path,), cache=ParseCache(None))
    monkeypatch.setattr(pc, "_PRIME_MIN_BYTES", 0)
    assert nocache.prefetch(nocache.find("P"), jobs=2) == 0
    fresh = Library((tmp_path,), cache=ParseCache(tmp_path / "other"))
    assert fresh.prefetch(fresh.find("P"), jobs=1) == 0
    monkeypatch.setenv("PML_JOBS", "1")
    assert fresh.prefetch(fresh.find("P")) == 0
    monkeypatch.undo()
    small = Library((tmp_path,), cache=ParseCache(tmp_path / "small"))
    assert small.prefetch(small.find("P"), jobs=2) == 0  # a few KB: not worth processes
    assert small.find("P.M1").definition.name == "M1"


def test_jobs_default(monkeypatch):
    monkeypatch.setenv("PML_JOBS", "3")
    assert pc.jobs_default() == 3
    monkeypatch.setenv("PML_JOBS", "0")
    assert pc.jobs_default() == 1
    monkeypatch.setenv("PML_JOBS", "many")
    assert pc.jobs_default() >= 1
