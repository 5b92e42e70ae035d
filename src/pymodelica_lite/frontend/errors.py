"""The error classes of the front end: library loading and lookup (L2xx), instantiation
and modification (I3xx), flattening and connections (F4xx). The meaning of every code is
in the code registry (`pymodelica_lite.errors`)."""

from __future__ import annotations

from ..diagnostics import PmlError


class LoadError(PmlError):
    """A file or class cannot be found or does not fit the package layout (L201-L209)."""

    phase = "load"


class LookupError_(PmlError):
    # the trailing underscore: Python's own LookupError keeps its name
    """A name that cannot be found or is the wrong kind of thing (L210-L219)."""

    phase = "lookup"


class InstantiationError(PmlError):
    """Errors of instantiation and modification, and of compile-time evaluation (I3xx)."""

    phase = "instantiate"


class FlattenError(PmlError):
    """Errors while flattening expressions, equations and connections (F4xx)."""

    phase = "flatten"
