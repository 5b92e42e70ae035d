"""Fixtures for the front-end tests: package trees written into `tmp_path`, and a parse
cache that never touches the user's cache directory."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path

import pytest

from pymodelica_lite.frontend.library import Library
from pymodelica_lite.frontend.parse_cache import ParseCache


@pytest.fixture(autouse=True)
def _private_cache_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Every front-end test caches into its own temporary directory (lark's grammar cache
    and `ParseCache.default()` both follow PML_CACHE_DIR)."""
    d = tmp_path / "pml-cache"
    monkeypatch.setenv("PML_CACHE_DIR", str(d))
    monkeypatch.delenv("PML_NO_CACHE", raising=False)
    return d


WriteTree = Callable[[Mapping[str, str | bytes]], Path]


@pytest.fixture
def write_tree(tmp_path: Path) -> WriteTree:
    """`write_tree({"A/package.mo": "...", ...})` writes the files under one root directory
    (text as UTF-8, bytes as they are) and returns that root."""
    root = tmp_path / "lib"

    def write(files: Mapping[str, str | bytes]) -> Path:
        for rel, content in files.items():
            f = root / rel
            f.parent.mkdir(parents=True, exist_ok=True)
            if isinstance(content, bytes):
                f.write_bytes(content)
            else:
                f.write_text(content, encoding="utf-8")
        root.mkdir(exist_ok=True)
        return root

    return write


@pytest.fixture
def make_library(tmp_path: Path) -> Callable[..., Library]:
    """`make_library(dir, ...)`: a `Library` over exactly these directories (no cwd, no
    PML_PATH, no bundled library), with a parse cache in `tmp_path`."""

    def make(*dirs: Path) -> Library:
        return Library(tuple(d.resolve() for d in dirs), ParseCache(tmp_path / "ast-cache"))

    return make
