"""The library loader (`frontend/library.py`): Modelica package layout (spec 13.4), the
search path, laziness, and the L2xx diagnostics, on small package trees in `tmp_path`."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from pymodelica_lite.errors import LoadError
from pymodelica_lite.frontend.library import Library, search_path
from pymodelica_lite.frontend.parse_cache import ParseCache
from pymodelica_lite.resources import library_dir
from pymodelica_lite.syntax import ast as A

BROKEN = "model Broken\n  Real x\n  Real y;\nend Broken;\n"  # missing ';' on line 2


def _model(name: str, within: str | None = None, body: str = "  Real x;\n") -> str:
    head = f"within {within};\n" if within is not None else ""
    return f"{head}model {name}\n{body}equation\n  x = 1;\nend {name};\n"


def _package(name: str, within: str | None = None, inner: str = "") -> str:
    head = f"within {within};\n" if within is not None else ""
    return f"{head}package {name}\n{inner}end {name};\n"


def _load_error(lib: Library, name: str) -> LoadError:
    with pytest.raises(LoadError) as info:
        lib.find(name)
    return info.value


# ---------------------------------------------------------------------------------------
# Package layout


@pytest.mark.parametrize("pkg_ext", [".nmo", ".mo"])
@pytest.mark.parametrize("cls_ext", [".nmo", ".mo"])
def test_directory_package_with_one_class_per_file(write_tree, make_library, pkg_ext,
                                                   cls_ext) -> None:
    root = write_tree({f"P/package{pkg_ext}": _package("P"),
                       f"P/M{cls_ext}": _model("M", "P")})
    lib = make_library(root)

    p = lib.find("P")
    assert p.file == root.resolve() / "P" / f"package{pkg_ext}"
    assert p.directory == root.resolve() / "P"
    assert p.definition.name == "P"

    m = lib.find("P.M")
    assert m.full_name == ("P", "M")
    assert m.dotted == "P.M"
    assert m.definition.name == "M"
    assert m.file == root.resolve() / "P" / f"M{cls_ext}"
    assert m.directory is None


def test_package_nmo_wins_over_package_mo(write_tree, make_library) -> None:
    root = write_tree({"P/package.nmo": _package("P"), "P/package.mo": "this is not parsed"})
    assert make_library(root).find("P").file.name == "package.nmo"


def test_nested_directories(write_tree, make_library) -> None:
    root = write_tree({
        "A/package.mo": _package("A"),
        "A/B/package.mo": _package("B", "A"),
        "A/B/C/package.nmo": _package("C", "A.B"),
        "A/B/C/D.nmo": _model("D", "A.B.C"),
    })
    lib = make_library(root)
    d = lib.find("A.B.C.D")
    assert d.full_name == ("A", "B", "C", "D")
    assert d.file == root.resolve() / "A" / "B" / "C" / "D.nmo"
    assert lib.find("A.B.C").directory == root.resolve() / "A" / "B" / "C"
    assert lib.files_loaded == 4


def test_single_file_package_with_nested_classes(write_tree, make_library) -> None:
    inner = ("  model M\n  end M;\n"
             "  package Sub\n    model N\n      Real y;\n    end N;\n  end Sub;\n")
    root = write_tree({"P.mo": _package("P", inner=inner)})
    lib = make_library(root)

    n = lib.find("P.Sub.N")
    assert n.full_name == ("P", "Sub", "N")
    assert n.definition.name == "N"
    assert n.file == root.resolve() / "P.mo"
    assert n.directory is None
    assert lib.children(lib.find("P")) == ["M", "Sub"]
    assert lib.files_loaded == 1


def test_top_level_file_may_say_empty_within(write_tree, make_library) -> None:
    root = write_tree({"T.nmo": "within;\n" + _model("T")})
    assert make_library(root).find("T").definition.name == "T"


def test_subdirectory_without_package_file_is_not_a_package(write_tree, make_library) -> None:
    root = write_tree({"P/package.mo": _package("P"), "P/Data/readme.txt": "not Modelica"})
    lib = make_library(root)
    assert lib.children(lib.find("P")) == []
    assert _load_error(lib, "P.Data").code == "L202"


def test_repeated_lookup_is_served_from_memory(write_tree, make_library) -> None:
    root = write_tree({"P/package.mo": _package("P"), "P/M.mo": _model("M", "P")})
    lib = make_library(root)
    first = lib.find("P.M")
    loaded = lib.files_loaded
    assert lib.find(("P", "M")) is first
    assert lib.files_loaded == loaded == 2


# ---------------------------------------------------------------------------------------
# package.order


def test_package_order_orders_children(write_tree, make_library) -> None:
    root = write_tree({
        "P/package.mo": _package("P", inner="  model N\n  end N;\n"),
        "P/B.mo": _model("B", "P"),
        "P/C.mo": _model("C", "P"),
        "P/Zed.mo": _model("Zed", "P"),
        "P/Sub/package.mo": _package("Sub", "P"),
        # Ghost is listed but does not exist; Zed exists but is not listed
        "P/package.order": "C\nN\n\nSub\nGhost\nB\n",
    })
    lib = make_library(root)
    assert lib.children(lib.find("P")) == ["C", "N", "Sub", "B", "Zed"]


def test_children_without_package_order(write_tree, make_library) -> None:
    root = write_tree({
        "P/package.mo": _package("P", inner="  model N\n  end N;\n"),
        "P/C.mo": _model("C", "P"),
        "P/B.nmo": _model("B", "P"),
    })
    lib = make_library(root)
    # nested classes in source order, then the files, sorted
    assert lib.children(lib.find("P")) == ["N", "B", "C"]
    assert [c.dotted for c in lib.walk(lib.find("P"))] == ["P", "P.N", "P.B", "P.C"]


def test_non_utf8_package_order_is_L206(write_tree, make_library) -> None:
    root = write_tree({"P/package.mo": _package("P"), "P/B.mo": _model("B", "P"),
                       "P/package.order": b"B\n\xff\n"})
    lib = make_library(root)
    with pytest.raises(LoadError) as info:
        lib.children(lib.find("P"))
    assert info.value.code == "L206"
    assert info.value.span is not None
    assert info.value.span.file == str(root.resolve() / "P" / "package.order")
    assert (info.value.span.line, info.value.span.col) == (2, 1)


# ---------------------------------------------------------------------------------------
# Layout errors


def test_within_mismatch_is_L203_at_the_within_clause(write_tree, make_library) -> None:
    root = write_tree({"A/package.mo": _package("A"), "A/B.mo": _model("B", "Wrong.X")})
    err = _load_error(make_library(root), "A.B")
    assert err.code == "L203"
    assert err.span is not None
    assert err.span.file == str(root.resolve() / "A" / "B.mo")
    assert (err.span.line, err.span.col) == (1, 8)  # the name after 'within '
    assert "within Wrong.X" in err.message and "within A;" in err.message
    assert err.hint == "write 'within A;' as the first line"


def test_missing_within_inside_a_package_is_L203(write_tree, make_library) -> None:
    root = write_tree({"A/package.mo": _package("A"), "A/B.mo": _model("B")})
    err = _load_error(make_library(root), "A.B")
    assert err.code == "L203"
    assert err.span is not None and err.span.file == str(root.resolve() / "A" / "B.mo")
    assert "no 'within'" in err.message


def test_within_in_a_top_level_file_is_L203(write_tree, make_library) -> None:
    root = write_tree({"T.mo": _model("T", "Somewhere")})
    err = _load_error(make_library(root), "T")
    assert err.code == "L203"
    assert err.span is not None and err.span.line == 1
    assert "remove the 'within' clause" in (err.hint or "")


def test_file_defining_another_class_is_L204(write_tree, make_library) -> None:
    root = write_tree({"A/package.mo": _package("A"), "A/B.mo": _model("C", "A")})
    err = _load_error(make_library(root), "A.B")
    assert err.code == "L204"
    assert "'B'" in err.message and "'C'" in err.message
    assert err.span is not None
    assert err.span.file == str(root.resolve() / "A" / "B.mo")
    assert (err.span.line, err.span.col) == (2, 7)  # the name in 'model C'


def test_file_defining_two_classes_is_L204(write_tree, make_library) -> None:
    root = write_tree({"A/package.mo": _package("A"),
                       "A/B.mo": _model("B", "A") + _model("Extra")})
    err = _load_error(make_library(root), "A.B")
    assert err.code == "L204"
    assert "'Extra'" in err.message


def test_class_nested_and_in_a_file_is_L205(write_tree, make_library) -> None:
    root = write_tree({"A/package.mo": _package("A", inner="  model B\n  end B;\n"),
                       "A/B.mo": _model("B", "A")})
    err = _load_error(make_library(root), "A.B")
    assert err.code == "L205"
    assert err.span is not None
    assert err.span.file == str(root.resolve() / "A" / "package.mo")
    assert (err.span.line, err.span.col) == (2, 9)
    assert "B.mo" in (err.hint or "")
    assert any("B.mo" in n.message for n in err.diagnostic.notes)


def test_class_not_found_suggests_close_sibling(write_tree, make_library) -> None:
    root = write_tree({
        "A/package.mo": _package("A"),
        "A/Examples/package.mo": _package("Examples", "A"),
        "A/Examples/Accelerate.mo": _model("Accelerate", "A.Examples"),
        "A/Examples/Oscillator.mo": _model("Oscillator", "A.Examples"),
    })
    err = _load_error(make_library(root), "A.Examples.Acclerate")
    assert err.code == "L202"
    assert err.message == "class 'Acclerate' not found in 'A.Examples'"
    assert err.hint == "did you mean 'A.Examples.Accelerate'?"


def test_class_not_found_in_the_middle_names_the_missing_part(write_tree,
                                                              make_library) -> None:
    root = write_tree({"A/package.mo": _package("A"), "A/Sub/package.mo": _package("Sub", "A")})
    err = _load_error(make_library(root), "A.Nope.C")
    assert err.code == "L202"
    assert err.message == "class 'Nope' not found in 'A'"
    assert "Sub" in (err.hint or "")  # nothing close: the hint lists what A contains


def test_missing_top_level_class_names_the_search_path(write_tree, make_library,
                                                       tmp_path) -> None:
    root = write_tree({"A/package.mo": _package("A")})
    other = tmp_path / "other"
    other.mkdir()
    err = _load_error(make_library(root, other), "Qwxyz.M")
    assert err.code == "L202"
    assert err.message == "class 'Qwxyz.M' not found"
    hint = err.hint or ""
    assert str(root.resolve()) in hint and str(other.resolve()) in hint
    assert "--path" in hint and "PML_PATH" in hint


def test_missing_top_level_class_suggests_close_name(write_tree, make_library) -> None:
    root = write_tree({"Mechanics/package.mo": _package("Mechanics")})
    err = _load_error(make_library(root), "Mechanic")
    assert err.code == "L202"
    assert err.hint == "did you mean 'Mechanics'?"


@pytest.mark.parametrize("bad", ["", "A..B", "A."])
def test_malformed_class_name_is_L202(make_library, tmp_path, bad) -> None:
    err = _load_error(make_library(tmp_path), bad)
    assert err.code == "L202"
    assert "is not a class name" in err.message


def test_file_not_found_is_L201(make_library, tmp_path) -> None:
    with pytest.raises(LoadError) as info:
        make_library(tmp_path).load_file(tmp_path / "missing.nmo")
    assert info.value.code == "L201"
    assert "missing.nmo" in info.value.message


def test_non_utf8_file_is_L206_with_position(write_tree, make_library) -> None:
    root = write_tree({"A/package.mo": _package("A"),
                       "A/B.mo": b'within A;\nmodel B\n  Real x "caf\xe9";\nend B;\n'})
    err = _load_error(make_library(root), "A.B")
    assert err.code == "L206"
    assert "0xe9" in err.message
    assert err.span is not None
    assert err.span.file == str(root.resolve() / "A" / "B.mo")
    assert (err.span.line, err.span.col) == (3, 14)


def test_non_utf8_position_counts_characters_not_bytes(write_tree, make_library) -> None:
    # 'é' (two bytes in UTF-8) before the bad byte on the same line: the column is in
    # characters, like every other span and like the caret line of the rendering
    root = write_tree({"U.mo": b'model U\n  Real \xc3\xa9 "\xff";\nend U;\n'})
    err = _load_error(make_library(root), "U")
    assert err.code == "L206"
    assert err.span is not None
    assert (err.span.line, err.span.col) == (2, 11)


# ---------------------------------------------------------------------------------------
# Laziness


def test_loading_a_class_parses_only_the_files_on_its_way(write_tree, tmp_path) -> None:
    root = write_tree({
        "A/package.mo": _package("A"),
        "A/Broken.mo": "within A;\n" + BROKEN,
        "A/B/package.mo": _package("B", "A"),
        "A/B/C.mo": _model("C", "A.B"),
        "A/B/D.mo": "within A.B;\n" + BROKEN,
        "A/B/E/package.mo": "within A.B;\n" + BROKEN,
        "Z.mo": BROKEN,
    })
    cache = ParseCache(tmp_path / "ast-cache")
    lib = Library((root.resolve(),), cache)

    c = lib.find("A.B.C")  # would raise a ParseError if any broken sibling were parsed
    assert c.definition.name == "C"
    assert lib.files_loaded == 3
    assert (cache.hits, cache.misses) == (0, 3)


def test_a_broken_sibling_is_reported_once_it_is_loaded(write_tree, make_library) -> None:
    # the counterpart of the laziness test: the broken file really is broken
    from pymodelica_lite.diagnostics import PmlError

    root = write_tree({"A/package.mo": _package("A"), "A/Broken.mo": "within A;\n" + BROKEN})
    with pytest.raises(PmlError) as info:
        make_library(root).find("A.Broken")
    assert info.value.code.startswith("P1")


# ---------------------------------------------------------------------------------------
# Search path


def _dirs(tmp_path: Path, *names: str) -> list[Path]:
    out = []
    for n in names:
        d = tmp_path / n
        d.mkdir()
        out.append(d.resolve())
    return out


def test_search_path_order(tmp_path) -> None:
    p1, p2, cwd, e1, e2 = _dirs(tmp_path, "p1", "p2", "cwd", "e1", "e2")
    env = {"PML_PATH": os.pathsep.join([str(e1), "", str(e2)])}
    bundled = library_dir().resolve()
    assert search_path([p1, str(p2)], cwd=cwd, env=env) == (p1, p2, cwd, e1, e2, bundled)
    assert search_path([p1], cwd=cwd, env={}, bundled=False) == (p1, cwd)


def test_search_path_drops_duplicates_keeping_the_first(tmp_path) -> None:
    p1, cwd = _dirs(tmp_path, "p1", "cwd")
    env = {"PML_PATH": os.pathsep.join([str(cwd), str(p1), str(library_dir().resolve())])}
    assert search_path([p1, tmp_path / "p1" / ".." / "p1"], cwd=cwd, env=env) == (
        p1, cwd, library_dir().resolve())


def test_search_path_reads_the_environment_by_default(tmp_path, monkeypatch) -> None:
    (e1,) = _dirs(tmp_path, "e1")
    monkeypatch.setenv("PML_PATH", str(e1))
    monkeypatch.chdir(tmp_path)
    assert search_path() == (tmp_path.resolve(), e1, library_dir().resolve())


def _define_p(directory: Path, marker: str) -> None:
    (directory / "P.mo").write_text(_package("P", inner=f"  model {marker}\n  end {marker};\n"),
                                    encoding="utf-8")


def test_first_hit_on_the_search_path_wins(tmp_path) -> None:
    opt, cwd, env_dir = _dirs(tmp_path, "opt", "cwd", "env")
    for d in (opt, cwd, env_dir):
        _define_p(d, f"From_{d.name}")
    env = {"PML_PATH": str(env_dir)}
    cache = ParseCache(tmp_path / "ast-cache")

    def winner(extra: list[Path]) -> str:
        lib = Library(search_path(extra, cwd=cwd, env=env), cache)
        return lib.children(lib.find("P"))[0]

    assert winner([opt]) == "From_opt"  # --path before the current directory
    assert winner([]) == "From_cwd"  # the current directory before PML_PATH
    (cwd / "P.mo").unlink()
    assert winner([]) == "From_env"  # PML_PATH before the bundled library


def test_pml_path_shadows_the_bundled_library(tmp_path) -> None:
    cwd, env_dir = _dirs(tmp_path, "cwd", "env")
    (env_dir / "Modelica").mkdir()
    (env_dir / "Modelica" / "package.mo").write_text(_package("Modelica"), encoding="utf-8")
    cache = ParseCache(tmp_path / "ast-cache")

    shadowed = Library(search_path([], cwd=cwd, env={"PML_PATH": str(env_dir)}), cache)
    assert shadowed.find("Modelica").file == env_dir / "Modelica" / "package.mo"

    bundled = Library(search_path([], cwd=cwd, env={}), cache)
    assert bundled.find("Modelica").file.is_relative_to(library_dir().resolve())


# ---------------------------------------------------------------------------------------
# Through the parse cache: lazy class bodies, directory listings


def _big_package(n_packages: int = 12, n_models: int = 6) -> str:
    body = []
    for i in range(n_packages):
        models = "".join(f"    model M{j}\n      Real x{j};\n    equation\n      x{j} = {j};\n"
                         f"    end M{j};\n" for j in range(n_models))
        body.append(f"  package P{i}\n{models}  end P{i};\n")
    return _package("Big", inner="".join(body))


def test_warm_find_in_a_single_file_package_loads_only_the_bodies_on_the_way(
        write_tree, tmp_path) -> None:
    from pymodelica_lite.frontend.parse_cache import is_lazy

    root = write_tree({"Big.mo": _big_package()})
    cache_dir = tmp_path / "ast-cache"
    Library((root.resolve(),), ParseCache(cache_dir)).find("Big.P7.M3")  # fills the cache

    cache = ParseCache(cache_dir)
    lib = Library((root.resolve(),), cache)
    m3 = lib.find("Big.P7.M3")
    assert (cache.hits, cache.misses) == (1, 0)
    big, p7 = lib.find("Big").definition, lib.find("Big.P7").definition
    assert not is_lazy(big) and not is_lazy(p7)  # their bodies held the classes looked up
    siblings = [e for e in big.specifier.elements if isinstance(e, A.ClassDef)]
    assert [p.name for p in siblings if is_lazy(p)] == [f"P{i}" for i in range(12) if i != 7]
    in_p7 = [e for e in p7.specifier.elements if isinstance(e, A.ClassDef)]
    assert [m.name for m in in_p7 if is_lazy(m)] == [f"M{j}" for j in range(6)]  # M3 too
    assert m3.definition is in_p7[3]

    assert m3.definition.specifier.elements  # used: now loaded, and only it
    assert [m.name for m in in_p7 if is_lazy(m)] == ["M0", "M1", "M2", "M4", "M5"]
    assert sum(is_lazy(p) for p in siblings) == 11

    fresh = Library((root.resolve(),), ParseCache(None)).find("Big.P7.M3")
    assert m3 == fresh
    assert lib.children(lib.find("Big.P7")) == [f"M{j}" for j in range(6)]
    assert sum(is_lazy(m) for m in in_p7) == 5  # listing the names loaded nothing


def test_a_missing_nested_class_loads_no_body(write_tree, tmp_path) -> None:
    from pymodelica_lite.frontend.parse_cache import is_lazy

    root = write_tree({"Big.mo": _big_package(3, 2)})
    cache_dir = tmp_path / "ast-cache"
    Library((root.resolve(),), ParseCache(cache_dir)).find("Big")
    lib = Library((root.resolve(),), ParseCache(cache_dir))
    assert lib.lookup(("Big", "Nope")) is None
    assert is_lazy(lib.find("Big").definition)  # its names told: no 'Nope' in it


def _walk_names(lib: Library, top: str) -> list[str]:
    return [c.dotted for c in lib.walk(lib.find(top))]


def test_walk_over_a_cached_library_gives_the_names_of_an_uncached_one(tmp_path) -> None:
    cold = Library((library_dir(),), ParseCache(None))
    expected = _walk_names(cold, "Modelica")
    assert len(expected) > 200
    cache_dir = tmp_path / "ast-cache"
    first = Library((library_dir(),), ParseCache(cache_dir))
    assert _walk_names(first, "Modelica") == expected
    warm_cache = ParseCache(cache_dir)
    warm = Library((library_dir(),), warm_cache)
    assert _walk_names(warm, "Modelica") == expected
    assert warm_cache.misses == 0 and warm_cache.hits == warm.files_loaded == cold.files_loaded
    for name in ("Modelica.Blocks.Interfaces.RealInput", "Modelica.Mechanics.Rotational"):
        assert warm.find(name) == cold.find(name)


def test_walk_through_the_cache_keeps_package_order_and_nested_classes(write_tree,
                                                                       tmp_path) -> None:
    root = write_tree({
        "P/package.mo": _package("P", inner="  model N\n  end N;\n  package S\n"
                                 "    model T\n    end T;\n  end S;\n"),
        "P/B.mo": _model("B", "P"),
        "P/C.mo": _package("C", "P", inner="  model D\n  end D;\n"),
        "P/package.order": "C\nS\nN\nB\n",
    })
    cache_dir = tmp_path / "ast-cache"
    uncached = _walk_names(Library((root.resolve(),), ParseCache(None)), "P")
    assert uncached == ["P", "P.C", "P.C.D", "P.S", "P.S.T", "P.N", "P.B"]
    assert _walk_names(Library((root.resolve(),), ParseCache(cache_dir)), "P") == uncached
    warm = ParseCache(cache_dir)
    assert _walk_names(Library((root.resolve(),), warm), "P") == uncached
    assert (warm.hits, warm.misses) == (3, 0)


@pytest.mark.parametrize("listed_first", [False, True])
def test_a_directory_without_package_file_does_not_hide_the_class_file(write_tree,
                                                                       make_library,
                                                                       listed_first) -> None:
    # found through os.stat, or through the directory listing that `children` made
    root = write_tree({"P/package.mo": _package("P"), "P/M/readme.txt": "no package here",
                       "P/M.mo": _model("M", "P"), "P/Sub/package.nmo": _package("Sub", "P"),
                       "P/Sub.mo": "model Sub\nend Sub;\n"})
    lib = make_library(root)
    if listed_first:
        assert lib.children(lib.find("P")) == ["M", "Sub"]
    m = lib.find("P.M")
    assert m.file == root.resolve() / "P" / "M.mo" and m.directory is None
    sub = lib.find("P.Sub")  # the package directory wins over the file
    assert sub.file == root.resolve() / "P" / "Sub" / "package.nmo"
    assert sub.directory == root.resolve() / "P" / "Sub"


def test_library_class_is_an_immutable_record_with_paths(write_tree, make_library) -> None:
    from dataclasses import FrozenInstanceError

    from pymodelica_lite.frontend.library import LibraryClass

    root = write_tree({"P/package.mo": _package("P"), "P/M.mo": _model("M", "P")})
    lib = make_library(root)
    p = lib.find("P")
    assert isinstance(p.file, Path) and isinstance(p.directory, Path)
    assert p.file is p.file  # made once
    assert lib.find("P.M").directory is None
    same = LibraryClass(("P",), p.definition, str(p.file), p.directory)
    assert same == p and hash(same) == hash(p)
    assert LibraryClass(("Q",), p.definition, p.file, p.directory) != p
    assert "full_name=('P',)" in repr(p) and "package.mo" in repr(p)
    with pytest.raises(FrozenInstanceError):
        p.full_name = ("X",)  # type: ignore[misc]
    with pytest.raises(FrozenInstanceError):
        p.file = Path("x")  # type: ignore[misc]
