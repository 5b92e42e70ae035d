"""pymodelica_lite (`pml`): a compiler and simulator for a strict subset of Modelica 3.6.

The pipeline (see STYLE.md): text -> syntax.ast -> instance tree -> flat model -> structure
-> DAE -> CasADi -> results. This package exposes the public API; the phases live in the
sub-packages `syntax`, `frontend`, ...
"""

from importlib.metadata import PackageNotFoundError, version as _version

try:
    __version__ = _version("pymodelica_lite")
except PackageNotFoundError:  # running from a source checkout without installation
    __version__ = "0.1.0+src"

from .api import (  # noqa: E402
    CheckReport, Library, LibraryClass, Model, check, compile, flatten, library, parse,
    parse_file, simulate,
)
from .diagnostics import PmlError  # noqa: E402

__all__ = ["__version__", "PmlError", "parse", "parse_file", "library", "check", "CheckReport",
           "Library", "LibraryClass", "flatten", "compile", "simulate", "Model"]
