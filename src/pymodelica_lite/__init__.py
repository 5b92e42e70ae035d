"""pymodelica_lite (`pml`): a compiler and simulator for a strict subset of Modelica 3.6.

The pipeline (see STYLE.md): text -> syntax.ast -> instance tree -> flat model -> structure
-> DAE -> CasADi -> results. This package exposes the public API; the phases live in the
sub-packages `syntax`, `frontend`, ...
"""

from .api import (
    CheckReport,
    Library,
    LibraryClass,
    Model,
    check,
    compile,
    flatten,
    library,
    parse,
    parse_file,
    simulate,
)
from .diagnostics import PmlError
from .sweep import pareto_front, sweep
from .version import __version__

__all__ = ["__version__", "PmlError", "parse", "parse_file", "library", "check", "CheckReport",
           "Library", "LibraryClass", "flatten", "compile", "simulate", "Model", "sweep",
           "pareto_front"]
