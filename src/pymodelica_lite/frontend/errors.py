"""Errors of the library loader (L2xx); lookup errors of later front-end passes join them.

L201 file not found       L204 file does not define the class it is named after
L202 class not found      L205 class defined twice in one package
L203 'within' mismatch    L206 file cannot be read (I/O or encoding)
L207 a cached class body cannot be used (damaged, and its file changed since or unknown)
"""

from __future__ import annotations

from ..diagnostics import PmlError


class LoadError(PmlError):
    """A file or class cannot be found or does not fit the package layout."""

    phase = "load"
