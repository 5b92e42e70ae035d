"""The on-disk parse cache (`frontend/parse_cache.py`): hits and misses, equality with a
fresh parse, and that a damaged, stale, foreign or unwritable cache is never trusted and
only costs time. Counts hits and misses; measures nothing with timers."""

from __future__ import annotations

import pickle
import subprocess
import sys
import zlib
from pathlib import Path

import pytest

from pymodelica_lite.frontend import parse_cache as pc
from pymodelica_lite.frontend.library import Library
from pymodelica_lite.frontend.parse_cache import ParseCache, parse_file
from pymodelica_lite.syntax.parser import parse

SOURCE = """model M "a small model"
  parameter Real k = 2;
  Real x(start = 1);
equation
  der(x) = -k * x;
end M;
"""


@pytest.fixture
def model_file(tmp_path: Path) -> Path:
    f = tmp_path / "src" / "M.mo"
    f.parent.mkdir()
    f.write_text(SOURCE, encoding="utf-8")
    return f


@pytest.fixture
def cache_dir(tmp_path: Path) -> Path:
    return tmp_path / "ast"


def _entries(cache_dir: Path) -> list[Path]:
    return sorted(cache_dir.rglob("*.pickle"))


def test_second_load_is_a_hit(model_file, cache_dir) -> None:
    first = ParseCache(cache_dir)
    parse_file(model_file, first)
    assert (first.hits, first.misses) == (0, 1)
    assert len(_entries(cache_dir)) == 1

    parse_file(model_file, first)
    assert (first.hits, first.misses) == (1, 1)

    second_run = ParseCache(cache_dir)  # a new process: nothing in memory
    parse_file(model_file, second_run)
    assert (second_run.hits, second_run.misses) == (1, 0)


def test_an_entry_written_by_one_process_is_a_hit_in_the_next(model_file, cache_dir) -> None:
    """The key must not depend on anything that changes between processes (addresses,
    hash seeds): a real second run, in a new interpreter, finds the entry of the first."""
    code = ("import sys; from pathlib import Path; "
            "from pymodelica_lite.frontend.parse_cache import ParseCache, parse_file; "
            "c = ParseCache(Path(sys.argv[2])); parse_file(sys.argv[1], c); "
            "print(c.hits, c.misses)")
    runs = [subprocess.run([sys.executable, "-c", code, str(model_file), str(cache_dir)],
                           capture_output=True, text=True, check=True,
                           env={"PYTHONHASHSEED": seed, **_env()}).stdout.split()
            for seed in ("1", "2")]
    assert runs == [["0", "1"], ["1", "0"]]
    assert len(_entries(cache_dir)) == 1


def _env() -> dict[str, str]:
    import os

    return {k: v for k, v in os.environ.items() if k != "PYTHONHASHSEED"}


def test_cached_ast_equals_a_fresh_parse(model_file, cache_dir) -> None:
    parse_file(model_file, ParseCache(cache_dir))
    cache = ParseCache(cache_dir)
    cached = parse_file(model_file, cache)
    assert cache.hits == 1
    fresh = parse(SOURCE, str(model_file))
    assert cached == fresh  # spans: see test_lazy_cache.py, which compares them too
    assert cached == parse_file(model_file, None)
    assert cached.file == str(model_file)
    assert cached.classes[0].name == "M"


def test_changed_content_misses(model_file, cache_dir) -> None:
    cache = ParseCache(cache_dir)
    parse_file(model_file, cache)
    model_file.write_text(SOURCE.replace("k = 2", "k = 3"), encoding="utf-8")
    sd = parse_file(model_file, cache)
    assert (cache.hits, cache.misses) == (0, 2)
    assert sd == parse(model_file.read_text(encoding="utf-8"), str(model_file))
    assert len(_entries(cache_dir)) == 2


def _truncate(p: Path) -> None:
    p.write_bytes(p.read_bytes()[: p.stat().st_size // 2])


def _garbage(p: Path) -> None:
    p.write_bytes(b"\x80\x05this is not a pickle\x00\xff" * 10)


def _empty(p: Path) -> None:
    p.write_bytes(b"")


def _wrong_object(p: Path) -> None:
    p.write_bytes(pickle.dumps({"not": "an entry"}))


def _wrong_payload(p: Path) -> None:
    # a well-formed header and checksum around something that is not a StoredDefinition
    header, _, _, blobs = pickle.loads(p.read_bytes())
    head = pickle.dumps("model M end M;")
    p.write_bytes(pickle.dumps((header, zlib.crc32(head), head, blobs)))


def _flipped_head(p: Path) -> None:
    # one byte of the head (outside every class body) changed: the head's CRC fails
    header, crc, head, blobs = pickle.loads(p.read_bytes())
    i = head.index(b"M\x94")  # the class name 'M', memoized
    head = head[:i] + b"N" + head[i + 1:]
    p.write_bytes(pickle.dumps((header, crc, head, blobs)))


@pytest.mark.parametrize("damage", [_truncate, _garbage, _empty, _wrong_object, _wrong_payload,
                                    _flipped_head])
def test_corrupt_entry_is_ignored_and_rebuilt(model_file, cache_dir, damage) -> None:
    parse_file(model_file, ParseCache(cache_dir))
    entries = _entries(cache_dir)
    assert entries
    for e in entries:
        damage(e)

    cache = ParseCache(cache_dir)
    sd = parse_file(model_file, cache)  # no exception
    assert (cache.hits, cache.misses) == (0, 1)
    assert sd == parse(SOURCE, str(model_file))

    again = ParseCache(cache_dir)
    assert parse_file(model_file, again) == sd
    assert (again.hits, again.misses) == (1, 0)  # the entry was rebuilt


def test_same_content_under_another_path_is_parsed_for_that_path(model_file, cache_dir,
                                                                 tmp_path) -> None:
    other = tmp_path / "elsewhere" / "M.mo"
    other.parent.mkdir()
    other.write_bytes(model_file.read_bytes())
    cache = ParseCache(cache_dir)
    parse_file(model_file, cache)

    sd = parse_file(other, cache)
    assert (cache.hits, cache.misses) == (0, 2)
    assert sd.file == str(other)
    assert sd.classes[0].span.file == str(other)  # spans name the file that was read


def test_entry_moved_to_another_paths_key_is_not_used(model_file, cache_dir, tmp_path) -> None:
    other = tmp_path / "elsewhere" / "M.mo"
    other.parent.mkdir()
    other.write_bytes(model_file.read_bytes())
    cache = ParseCache(cache_dir)
    parse_file(model_file, cache)
    (entry,) = _entries(cache_dir)

    key = cache.key(str(other), other.read_bytes())
    slot = cache_dir / key[:2] / f"{key}.pickle"
    slot.parent.mkdir(parents=True, exist_ok=True)
    slot.write_bytes(entry.read_bytes())  # header names the other key: rejected
    assert cache.get(key, str(other)) is None

    sd_of_model_file = parse(SOURCE, str(model_file))
    slot.write_bytes(pc._entry_bytes(key, sd_of_model_file))  # right key, wrong file
    assert cache.get(key, str(other)) is None

    sd = parse_file(other, cache)
    assert sd.file == str(other)
    assert cache.hits == 0


def test_entry_from_another_pml_version_is_stale(model_file, cache_dir, monkeypatch) -> None:
    parse_file(model_file, ParseCache(cache_dir))
    try:
        with monkeypatch.context() as m:
            m.setattr(pc, "__version__", "999.0")
            pc._salt.cache_clear()
            cache = ParseCache(cache_dir)
            assert parse_file(model_file, cache) == parse(SOURCE, str(model_file))
            assert (cache.hits, cache.misses) == (0, 1)
    finally:
        pc._salt.cache_clear()
    back = ParseCache(cache_dir)
    parse_file(model_file, back)
    assert back.hits == 1


def test_key_depends_on_path_content_and_the_parser_code(tmp_path) -> None:
    cache = ParseCache(tmp_path)
    k = cache.key("/a/M.mo", b"model M end M;")
    assert k == cache.key("/a/M.mo", b"model M end M;")
    assert k != cache.key("/b/M.mo", b"model M end M;")
    assert k != cache.key("/a/M.mo", b"model M  end M;")

    code = tmp_path / "code"
    code.mkdir()
    (code / "transformer.py").write_text("x = 1\n", encoding="utf-8")
    before = pc._code_digest(code)
    (code / "transformer.py").write_text("x = 2\n", encoding="utf-8")
    assert pc._code_digest(code) != before  # an edit to the transformer makes entries stale
    assert set(pc._AST_MODULES) >= {"ast.py", "transformer.py", "parser.py"}


def test_unwritable_cache_directory_only_costs_time(model_file, tmp_path) -> None:
    blocker = tmp_path / "not-a-directory"
    blocker.write_text("a file where the cache directory should be", encoding="utf-8")
    cache = ParseCache(blocker / "ast")  # mkdir fails even for root
    first = parse_file(model_file, cache)
    second = parse_file(model_file, cache)
    assert first == second == parse(SOURCE, str(model_file))
    assert (cache.hits, cache.misses) == (0, 2)
    assert blocker.read_text(encoding="utf-8").startswith("a file")


def test_disabled_cache_parses_and_counts_nothing(model_file) -> None:
    cache = ParseCache(None)
    assert parse_file(model_file, cache) == parse(SOURCE, str(model_file))
    assert (cache.hits, cache.misses) == (0, 0)


def test_no_temporary_files_are_left_behind(model_file, cache_dir) -> None:
    parse_file(model_file, ParseCache(cache_dir))
    leftovers = [p for p in cache_dir.rglob("*") if p.is_file() and p.name.startswith(".tmp-")]
    assert leftovers == []


def test_default_cache_follows_the_environment(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "here"))
    assert ParseCache.default().directory == tmp_path / "here" / "ast"
    monkeypatch.setenv("PML_NO_CACHE", "1")
    assert ParseCache.default().directory is None


def test_library_uses_the_cache_of_the_environment(model_file, tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "env-cache"))
    Library((model_file.parent,)).find("M")
    assert len(_entries(tmp_path / "env-cache" / "ast")) == 1

    lib = Library((model_file.parent,))
    lib.find("M")
    assert (lib.cache.hits, lib.cache.misses) == (1, 0)
