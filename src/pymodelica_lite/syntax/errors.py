"""The parse error both the transformer and the parser raise for an `external` clause.
`ParseError` itself and the meaning of every P1xx code are in `pymodelica_lite.errors`."""

from __future__ import annotations

from ..diagnostics import Span
from ..errors import ParseError


def external_error(span: Span) -> ParseError:
    """P112 for an `external` clause at `span` (the keyword). Raised by the transformer
    and by `syntax.messages`, whichever sees the clause first."""
    return ParseError("P112", "'external' functions are outside the .nmo subset", span,
                      hint="write the function body as an algorithm section")
