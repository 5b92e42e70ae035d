"""Parse errors (P1xx). Shared by the transformer and the parser.

Codes
  P101 unexpected token          P108 keyword used as a name
  P102 missing ';'               P109 unterminated quoted identifier
  P103 unexpected end of file    P110 mismatched end name
  P104 unexpected character      P111 equation without '='
  P105 malformed number literal  P112 construct outside the .nmo subset
  P106 unterminated string       P113 invalid escape sequence in a string
  P107 unterminated comment      P120 file cannot be read (encoding)
"""

from __future__ import annotations

from ..diagnostics import PmlError, Span


class ParseError(PmlError):
    """A syntax error in a .nmo/.mo file."""

    phase = "parse"


def external_error(span: Span) -> ParseError:
    """P112 for an `external` clause at `span` (the keyword). Raised by the transformer
    and by `syntax.messages`, whichever sees the clause first."""
    return ParseError("P112", "'external' functions are outside the .nmo subset", span,
                      hint="write the function body as an algorithm section")
