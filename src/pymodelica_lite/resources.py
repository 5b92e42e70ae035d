"""Locate the data shipped with pml: `grammars/` and `library/`.

In an installed wheel both sit inside the package (hatch `force-include`); in a source
checkout (editable install, or running from `src/`) they sit at the top of the repository.
"""

from __future__ import annotations

from functools import cache
from importlib import resources
from pathlib import Path

from .diagnostics import InternalError


@cache
def data_dir(name: str) -> Path:
    """The directory `name` ('grammars' or 'library') shipped with this pml."""
    packaged = resources.files(__package__) / name
    if packaged.is_dir():
        return Path(str(packaged))
    checkout = Path(__file__).resolve().parents[2] / name
    if checkout.is_dir():
        return checkout
    raise InternalError(f"pml is installed without its '{name}' directory")


def grammar_path() -> Path:
    return data_dir("grammars") / "nmo.lark"


def library_dir() -> Path:
    return data_dir("library")


def user_cache_dir() -> Path | None:
    """Where pml keeps its caches: `$PML_CACHE_DIR`, else `$XDG_CACHE_HOME/pml`, else
    `~/.cache/pml`. None when caching is switched off with `PML_NO_CACHE=1`."""
    import os

    if os.environ.get("PML_NO_CACHE", "") not in ("", "0"):
        return None
    explicit = os.environ.get("PML_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "pml"
