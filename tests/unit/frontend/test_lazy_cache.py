"""Lazy class bodies in the parse cache (`frontend/parse_cache.py`): a cached tree is the
fresh parse, spans included, for every file of library/; class bodies stay stubs until
used and then become plain ClassDefs; a damaged body is detected and comes from a
re-parse; trees with stubs pickle. Counts and compares; measures nothing with timers."""

from __future__ import annotations

import copy
import dataclasses
import io
import pickle
import zlib
from pathlib import Path

import pytest

from pymodelica_lite.errors import LoadError
from pymodelica_lite.frontend import parse_cache as pc
from pymodelica_lite.frontend.parse_cache import ParseCache, is_lazy, nested_class_names, parse_file
from pymodelica_lite.resources import library_dir
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.parser import parse

LIBRARY_FILES = sorted(library_dir().rglob("*.mo"))

PACKAGE = """package P "a single-file package"
  constant Real c = 1;
  model A
    Real x(start = 1, fixed = true);
  equation
    der(x) = -x;
  end A;
  package Q
    model B
      extends A;
      parameter Real k = 2;
    end B;
    model C
      A a;
    end C;
    type T = Real(unit = "m");
  end Q;
  model D
    Q.B b(k = 3);
  end D;
end P;
"""


def _same(a, b, where: str = "") -> None:
    """Assert that `a` and `b` are the same tree: the same classes, and every field equal,
    spans included (`==` on the AST leaves spans out)."""
    for x in (a, b):
        if isinstance(x, A.ClassDef):
            x.specifier  # noqa: B018 - loads a lazy body: it must then be a plain ClassDef
    assert type(a) is type(b), f"{where}: {type(a).__name__} vs {type(b).__name__}"
    if isinstance(a, tuple):  # spans too, field by field
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{i}]")
    elif dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            _same(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    else:
        assert a == b, f"{where}: {a!r} != {b!r}"


def _nodes(node):
    """`node` and every syntax node below it; reading the fields loads lazy bodies, so a
    node is yielded before its fields are read."""
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, tuple):
            stack.extend(n)
        elif dataclasses.is_dataclass(n) and not isinstance(n, type):
            yield n
            stack.extend(getattr(n, f.name) for f in dataclasses.fields(n))


def _nested(cd: A.ClassDef, name: str) -> A.ClassDef:
    (found,) = [e for e in cd.specifier.elements if isinstance(e, A.ClassDef) and e.name == name]
    return found


@pytest.fixture
def package_file(tmp_path: Path) -> Path:
    f = tmp_path / "src" / "P.mo"
    f.parent.mkdir()
    f.write_text(PACKAGE, encoding="utf-8")
    return f


def _warm(file: Path, cache_dir: Path) -> tuple[A.StoredDefinition, ParseCache]:
    """The tree of `file` read from a populated cache, by a new ParseCache (a new run)."""
    parse_file(file, ParseCache(cache_dir))
    cache = ParseCache(cache_dir)
    sd = parse_file(file, cache)
    assert (cache.hits, cache.misses) == (1, 0)
    return sd, cache


# ---------------------------------------------------------------------------------------
# The cached tree is the parsed tree


@pytest.mark.parametrize("file", LIBRARY_FILES, ids=lambda p: str(p.relative_to(library_dir())))
def test_cached_tree_is_the_fresh_parse(file, tmp_path) -> None:
    sd, _ = _warm(file, tmp_path / "ast")
    fresh = parse(file.read_text(encoding="utf-8"), str(file))
    long_classes = [isinstance(c.specifier, A.LongClassSpecifier) for c in fresh.classes]
    assert any(long_classes)
    assert [is_lazy(c) for c in sd.classes] == long_classes  # nothing loaded yet
    assert [nested_class_names(c) for c in sd.classes] == [
        nested_class_names(c) for c in fresh.classes]
    assert [is_lazy(c) for c in sd.classes] == long_classes

    for cached_class, fresh_class in zip(sd.classes, fresh.classes):
        if isinstance(fresh_class.specifier, A.LongClassSpecifier):  # loads this body only
            inner = [e for e in cached_class.specifier.elements if isinstance(e, A.ClassDef)]
            assert [is_lazy(e) for e in inner] == [
                isinstance(e.specifier, A.LongClassSpecifier)
                for e in fresh_class.specifier.elements if isinstance(e, A.ClassDef)]
    assert sd == fresh
    _same(sd, fresh)
    assert all(type(n) is A.ClassDef for n in _nodes(sd) if isinstance(n, A.ClassDef))


def test_a_whole_tree_from_the_cache_has_no_stub_left(package_file, tmp_path) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    stubs_seen = sum(1 for n in _nodes(sd) if is_lazy(n))  # each seen before it loads
    assert stubs_seen == 6  # P, A, Q, B, C, D (the short class T is no stub)
    assert not any(is_lazy(n) for n in _nodes(sd))
    assert not any(isinstance(n, pc._LazyClassDef) for n in _nodes(sd))


def test_nested_classes_are_stubs_until_used(package_file, tmp_path) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    (p,) = sd.classes
    assert is_lazy(p)
    assert nested_class_names(p) == ("A", "Q", "D")  # known without the body
    assert is_lazy(p)
    assert p.name == "P" and p.restriction is A.Restriction.PACKAGE  # fields, no body
    assert is_lazy(p)

    spec = p.specifier  # loads P's body, not the bodies inside it
    assert type(p) is A.ClassDef and p.specifier is spec
    a, q, d = (_nested(p, n) for n in ("A", "Q", "D"))
    assert all(is_lazy(c) for c in (a, q, d))
    assert isinstance(a, A.ClassDef)  # a stub is a ClassDef
    assert nested_class_names(q) == ("B", "C", "T")

    b = _nested(q, "B")  # loads Q's body only
    assert type(q) is A.ClassDef
    assert is_lazy(b) and is_lazy(_nested(q, "C"))
    assert type(_nested(q, "T")) is A.ClassDef  # a short class is stored whole
    assert is_lazy(a) and is_lazy(d)

    fresh = parse(PACKAGE, str(package_file))
    fresh_b = _nested(_nested(fresh.classes[0], "Q"), "B")
    assert b == fresh_b  # comparing loads it, the stub on the left
    assert type(b) is A.ClassDef
    assert is_lazy(a) and is_lazy(d) and is_lazy(_nested(q, "C"))
    assert _nested(fresh.classes[0], "D") == d  # and on the right
    assert type(d) is A.ClassDef
    assert is_lazy(a) and is_lazy(_nested(q, "C"))


def test_a_stub_compares_hashes_and_prints_like_its_class(package_file, tmp_path) -> None:
    fresh = parse(PACKAGE, str(package_file))
    for probe in (lambda c, f: c == f, lambda c, f: f == c, lambda c, f: (c != f) is False,
                  lambda c, f: hash(c) == hash(f), lambda c, f: repr(c) == repr(f)):
        sd, _ = _warm(package_file, tmp_path / "ast")
        (p,) = sd.classes
        assert is_lazy(p)
        assert probe(p, fresh.classes[0])
        assert type(p) is A.ClassDef and not is_lazy(p)
    sd, _ = _warm(package_file, tmp_path / "ast")
    assert sd.classes[0] != parse(PACKAGE.replace("k = 2", "k = 5"), str(package_file)).classes[0]


def test_replace_on_a_stub_gives_a_plain_class(package_file, tmp_path) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    renamed = dataclasses.replace(sd.classes[0], name="R")
    assert type(renamed) is A.ClassDef and renamed.name == "R"
    assert renamed.specifier == parse(PACKAGE, "x").classes[0].specifier


def test_fields_at_their_default_read_the_same(package_file, tmp_path) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    p = sd.classes[0]
    assert "partial" not in p.__dict__  # left out of the pickle, at its class default
    assert p.partial is False and p.prefixes == A.ElementPrefixes()
    assert p.constraining is None and p.purity is A.FunctionPurity.DEFAULT
    d = _nested(p, "D")
    (clause,) = [e for e in d.specifier.elements if isinstance(e, A.ComponentClause)]
    assert clause.prefixes == A.ElementPrefixes() and clause.type_prefix == A.TypePrefix()


# ---------------------------------------------------------------------------------------
# Damaged bodies


def _entry_file(cache_dir: Path) -> Path:
    (entry,) = cache_dir.rglob("*.pickle")
    return entry


def _flip_inside(data: bytes, part: bytes) -> bytes:
    """`data` with one byte changed in the middle of its only copy of `part`."""
    i = data.index(part)
    assert data.find(part, i + 1) == -1
    return _flip_at(data, i + len(part) // 2)


def _flip_at(data: bytes, j: int) -> bytes:
    return data[:j] + bytes([data[j] ^ 0xFF]) + data[j + 1:]


def _counting_parse(monkeypatch) -> list[str]:
    calls: list[str] = []

    def counted(text, filename):
        calls.append(filename)
        return parse(text, filename)

    monkeypatch.setattr(pc, "parse", counted)
    return calls


def test_a_damaged_nested_blob_on_disk_is_detected_and_reparsed(package_file, tmp_path,
                                                                monkeypatch) -> None:
    cache_dir = tmp_path / "ast"
    parse_file(package_file, ParseCache(cache_dir))
    entry = _entry_file(cache_dir)
    data = entry.read_bytes()
    _, _, _, (top_blob,) = pickle.loads(data)
    spec = pickle.loads(top_blob)
    q_stub = next(e for e in spec.elements if isinstance(e, A.ClassDef) and e.name == "Q")
    q_blob = q_stub.__dict__["_blob"]
    entry.write_bytes(_flip_inside(data, q_blob))  # a byte in Q's body, inside P's

    calls = _counting_parse(monkeypatch)
    cache = ParseCache(cache_dir)
    sd = parse_file(package_file, cache)
    assert (cache.hits, cache.misses) == (1, 0)  # the head is intact
    assert calls == []
    fresh = parse(PACKAGE, str(package_file))
    _same(sd, fresh)  # P's CRC fails (Q's blob is part of it): P comes from a re-parse
    assert calls == [str(package_file)]

    # the entry was rewritten from the re-parse: the next run loads it without parsing
    again = parse_file(package_file, ParseCache(cache_dir))
    _same(again, fresh)
    assert calls == [str(package_file)]


def test_a_damaged_blob_of_a_nested_stub_is_replaced_by_its_class_of_a_reparse(
        package_file, tmp_path, monkeypatch) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    q = _nested(sd.classes[0], "Q")  # P loaded, Q still a stub
    d = q.__dict__
    d["_blob"] = _flip_at(d["_blob"], len(d["_blob"]) // 2)
    calls = _counting_parse(monkeypatch)

    fresh_q = _nested(parse(PACKAGE, str(package_file)).classes[0], "Q")
    _same(q, fresh_q)
    assert calls == [str(package_file)]
    assert type(q) is A.ClassDef
    assert is_lazy(_nested(sd.classes[0], "A"))  # only Q was replaced


def test_a_blob_that_unpickles_to_something_else_is_not_used(package_file, tmp_path,
                                                             monkeypatch) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    a = _nested(sd.classes[0], "A")
    blob = pickle.dumps("not a class body")
    a.__dict__.update(_blob=blob, _crc=zlib.crc32(blob))  # a consistent CRC, wrong content
    calls = _counting_parse(monkeypatch)
    assert a.specifier == _nested(parse(PACKAGE, "x").classes[0], "A").specifier
    assert len(calls) == 1


def test_a_damaged_body_of_a_file_changed_meanwhile_is_L207(package_file, tmp_path) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    p = sd.classes[0]
    p.__dict__["_crc"] ^= 1
    package_file.write_text(PACKAGE.replace("k = 2", "k = 4"), encoding="utf-8")
    with pytest.raises(LoadError) as info:
        p.specifier  # noqa: B018 - reading it loads the body
    assert info.value.code == "L207"
    assert "changed while it was being loaded" in info.value.message
    assert str(package_file) in info.value.message


def test_a_damaged_body_whose_file_is_gone_is_L206(package_file, tmp_path) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    p = sd.classes[0]
    p.__dict__["_crc"] ^= 1
    package_file.unlink()
    with pytest.raises(LoadError) as info:
        p.specifier  # noqa: B018
    assert info.value.code == "L206" and "cannot read" in info.value.message


@pytest.mark.parametrize("keep", [0.1, 0.5, 0.99])
def test_a_truncated_entry_is_rebuilt(package_file, tmp_path, monkeypatch, keep) -> None:
    cache_dir = tmp_path / "ast"
    parse_file(package_file, ParseCache(cache_dir))
    entry = _entry_file(cache_dir)
    whole = entry.read_bytes()
    entry.write_bytes(whole[: int(len(whole) * keep)])

    cache = ParseCache(cache_dir)
    sd = parse_file(package_file, cache)
    assert (cache.hits, cache.misses) == (0, 1)
    _same(sd, parse(PACKAGE, str(package_file)))
    assert len(entry.read_bytes()) == len(whole)  # rebuilt

    calls = _counting_parse(monkeypatch)
    again, cache = _warm(package_file, cache_dir)
    _same(again, sd)
    assert calls == []


# ---------------------------------------------------------------------------------------
# Pickling trees that still hold stubs


def _partly_loaded(package_file: Path, cache_dir: Path) -> A.StoredDefinition:
    sd, _ = _warm(package_file, cache_dir)
    _nested(_nested(sd.classes[0], "Q"), "B").specifier  # noqa: B018 - P, Q and B loaded
    assert is_lazy(_nested(sd.classes[0], "A"))
    return sd


@pytest.mark.parametrize("roundtrip", [
    lambda sd: pickle.loads(pickle.dumps(sd)),
    lambda sd: pickle.loads(pickle.dumps(sd, protocol=2)),
    copy.deepcopy,
    lambda sd: pc._entry_tree(pc._entry_bytes("k", sd), "k", sd.file, "/nowhere/"),
], ids=["pickle", "pickle-protocol-2", "deepcopy", "cache-entry"])
def test_a_tree_with_stubs_pickles(package_file, tmp_path, roundtrip) -> None:
    sd = _partly_loaded(package_file, tmp_path / "ast")
    back = roundtrip(sd)
    assert is_lazy(_nested(back.classes[0], "A"))  # still lazy on the other side
    _same(back, parse(PACKAGE, str(package_file)))
    assert is_lazy(_nested(sd.classes[0], "A"))  # the original is untouched


def test_a_tree_whose_classes_are_all_still_stubs_can_be_stored_again(package_file,
                                                                     tmp_path) -> None:
    sd, _ = _warm(package_file, tmp_path / "ast")
    assert is_lazy(sd.classes[0])
    other = ParseCache(tmp_path / "other")
    other.put("k" * 64, sd)
    back = other.get("k" * 64, sd.file)
    assert back is not None and is_lazy(back.classes[0])
    _same(back, parse(PACKAGE, str(package_file)))


def test_a_stub_pickled_outside_the_cache_can_still_be_recovered(package_file, tmp_path,
                                                                 monkeypatch) -> None:
    sd = _partly_loaded(package_file, tmp_path / "ast")
    back = pickle.loads(pickle.dumps(sd))
    a = _nested(back.classes[0], "A")
    a.__dict__["_crc"] ^= 1
    calls = _counting_parse(monkeypatch)
    _same(a, _nested(parse(PACKAGE, str(package_file)).classes[0], "A"))
    assert calls == [str(package_file)]


def _globals(data: bytes) -> list[tuple[str, str]]:
    """The globals the pickle `data` looks up when it loads."""
    seen: list[tuple[str, str]] = []

    class Recording(pickle.Unpickler):
        def find_class(self, module, name):
            seen.append((module, name))
            return super().find_class(module, name)

    Recording(io.BytesIO(data)).load()
    return seen


def test_each_pickle_looks_up_only_the_constants(package_file) -> None:
    # classes and enum members come from one table by index: one global per pickle, not
    # one per class used (each costs an import lookup on load)
    entry = pc._entry_bytes("k", parse(PACKAGE, str(package_file)))
    _, _, head, (blob,) = pickle.loads(entry)
    nested = next(e for e in pickle.loads(blob).elements if isinstance(e, A.ClassDef))
    for part in (head, blob, nested.__dict__["_blob"]):
        assert _globals(part) == [("pymodelica_lite.frontend.parse_cache", "_CONSTANTS")]
    assert len(_globals(pickle.dumps(parse(PACKAGE, "x")))) > 10  # what pickle would do


def test_the_key_covers_the_table_of_constants() -> None:
    assert "pymodelica_lite.syntax.ast.ClassDef" in pc._CONSTANTS_SIGNATURE
    assert "Restriction.MODEL" in pc._CONSTANTS_SIGNATURE
    assert len(set(pc._CONSTANTS_SIGNATURE.split(";"))) == len(pc._CONSTANTS)


def test_another_table_of_constants_makes_other_keys(monkeypatch) -> None:
    before = pc._key("/a/M.mo", b"model M end M;")
    try:
        with monkeypatch.context() as m:
            m.setattr(pc, "_CONSTANTS_SIGNATURE", pc._CONSTANTS_SIGNATURE + ";X")
            pc._salt.cache_clear()
            assert pc._key("/a/M.mo", b"model M end M;") != before
    finally:
        pc._salt.cache_clear()
    assert pc._key("/a/M.mo", b"model M end M;") == before
