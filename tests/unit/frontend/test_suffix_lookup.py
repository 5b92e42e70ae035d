"""Lookup of a model by a suffix of its name (`pml simulate SolarBoat`): every class of
that name on the path is found, but only the files that contain the name (and the package
files on the way) are parsed."""

from __future__ import annotations

import pytest

from pymodelica_lite import api
from pymodelica_lite.frontend.library import Library
from pymodelica_lite.frontend.parse_cache import ParseCache


def _write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")


@pytest.fixture()
def lib(tmp_path):
    root = tmp_path / "lib"
    _write(root / "Boats" / "package.mo", "package Boats\nend Boats;\n")
    _write(root / "Boats" / "package.order", "Sims\nParts\n")
    _write(root / "Boats" / "Sims.mo",
           "within Boats;\npackage Sims\n  model SolarBoat\n    Real x = 1;\n"
           "  end SolarBoat;\n  model Other\n    Real y = 2;\n  end Other;\nend Sims;\n")
    _write(root / "Boats" / "Parts" / "package.mo", "within Boats;\npackage Parts\nend Parts;\n")
    _write(root / "Boats" / "Parts" / "Hull.mo",
           "within Boats.Parts;\nmodel Hull\n  Real z = 3;\nend Hull;\n")
    # broken, and does not name SolarBoat: never parsed, so never in the way
    _write(root / "Boats" / "Parts" / "Broken.mo", "within Boats.Parts;\nmodel Broken\n  Real\n")
    _write(root / "Other" / "package.mo",
           "package Other\n  package Deep\n    model SolarBoat\n      Real w = 4;\n"
           "    end SolarBoat;\n  end Deep;\nend Other;\n")
    return Library((root,), ParseCache(None))


def test_every_class_of_the_name_is_found(lib):
    assert lib.classes_named("SolarBoat") == ["Boats.Sims.SolarBoat", "Other.Deep.SolarBoat"]
    # package files on the way, and the file that names it; not Hull.mo or Broken.mo
    assert lib.files_loaded == 4
    assert lib.classes_named("Hull") == ["Boats.Parts.Hull"]


def test_suffix_lookup_by_the_api(lib):
    assert api.find_model("Sims.SolarBoat", lib) == "Boats.Sims.SolarBoat"
    assert api.find_model("Deep.SolarBoat", lib) == "Other.Deep.SolarBoat"
    with pytest.raises(api.PmlError) as info:
        api.find_model("SolarBoat", lib)
    assert "ambiguous" in info.value.diagnostics[0].message
    assert "Boats.Sims.SolarBoat, Other.Deep.SolarBoat" in info.value.diagnostics[0].hint


def test_a_broken_file_that_names_the_class_hides_only_itself(lib, tmp_path):
    _write(tmp_path / "lib" / "Boats" / "Parts" / "Broken.mo",
           "within Boats.Parts;\nmodel Broken \"mentions SolarBoat\"\n  Real\n")
    assert lib.classes_named("SolarBoat") == ["Boats.Sims.SolarBoat", "Other.Deep.SolarBoat"]
