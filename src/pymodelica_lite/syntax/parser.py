"""`parse(text, filename) -> StoredDefinition`, and the translation of lark's errors into
`ParseError` diagnostics that speak the user's language (P1xx, see `syntax.errors`).

Consumes source text; produces the syntax IR. No lark exception, token name or traceback
ever reaches the user: every failure is a `ParseError` with a span, a message in words
("expected ';' after the declaration of 'x'") and, where one helps, a hint.

The checks on single tokens that a regular expression cannot report (unterminated
strings and comments, malformed numbers, bad escapes) are lexer callbacks here; the
explanation of lark's failures is `syntax.messages`.
"""

from __future__ import annotations

import re
import threading

from lark import Token
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from ..diagnostics import Span, register_source
from ..errors import ParseError
from . import ast as A
from . import fastparse
from .grammar import build_parser
from .messages import KEYWORDS, explain_character, explain_token

__all__ = ["parse", "KEYWORDS", "ParseError"]

_NUMBER = re.compile(r"[0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?")
_CLOSED_STRING = re.compile(r'"(?:[^"\\]|\\[\s\S])*"')
_ESCAPE = re.compile(r"\\([\s\S])")
_VALID_ESCAPES = frozenset("'\"?\\abfnrtv")

_lock = threading.RLock()  # re-entrant: a lazy annotation may be read while parsing
_parser = None
_builder = None
_fast = None  # the fast driver of the same tables (syntax.fastparse), or None


# ---------------------------------------------------------------------------------------
# Lexer callbacks: the checks on single tokens that a regular expression cannot report.


def _tok_span(t: Token, length: int | None = None) -> Span:
    if length is not None:
        return Span(_builder.file, t.line, t.column, t.line, t.column + length)
    return Span(_builder.file, t.line, t.column, t.end_line, t.end_column)


def _check_string(t: Token) -> Token:
    text = str(t)
    if not _CLOSED_STRING.fullmatch(text):
        raise ParseError("P106", "unterminated string literal", _tok_span(t, 1),
                         hint='close the string with \'"\'; write \\" for a quote inside it')
    for m in _ESCAPE.finditer(text):
        if m.group(1) not in _VALID_ESCAPES:
            line = t.line + text.count("\n", 0, m.start())
            col = (m.start() - text.rfind("\n", 0, m.start())) if "\n" in text[: m.start()] \
                else t.column + m.start()
            raise ParseError(
                "P113", f"invalid escape sequence '\\{m.group(1)}' in a string",
                Span(_builder.file, line, col, line, col + 2),
                hint="the escapes are \\' \\\" \\? \\\\ \\a \\b \\f \\n \\r \\t \\v; "
                     "write \\\\ for a backslash",
            )
    return t


def _check_comment(t: Token) -> Token:
    if len(t) < 4 or not t.endswith("*/"):
        raise ParseError("P107", "unterminated comment: this '/*' is never closed",
                         _tok_span(t, 2), hint="close the comment with '*/'")
    return t


def _check_number(t: Token) -> Token:
    if not _NUMBER.fullmatch(t):
        raise ParseError("P105", f"malformed number literal '{t}'", _tok_span(t),
                         hint="numbers look like 12, 3.5, 2., 1e-3 or 6.02E23")
    return t


_LEXER_CALLBACKS = {"STRING": _check_string, "BLOCK_COMMENT": _check_comment,
                    "UNSIGNED_NUMBER": _check_number}


def _get_parser():
    global _parser, _builder, _fast
    if _parser is None:
        parser, builder = build_parser(_LEXER_CALLBACKS)
        try:
            fast = fastparse.FastParser(parser, builder)
        except fastparse.FastPathFailed:
            fast = None
        _parser, _builder, _fast = parser, builder, fast
    return _parser


def fast_parser():
    """The fast driver (syntax.fastparse), building the parser if needed; None if the
    grammar has something it does not drive."""
    with _lock:
        _get_parser()
        return _fast


fastparse.install(fast_parser, _lock)  # lazy annotations are parsed with it


# ---------------------------------------------------------------------------------------
# Entry point


def parse(text: str, filename: str = "<string>") -> A.StoredDefinition:
    """Parse one .nmo/.mo file. Raises `ParseError` on the first syntax error."""
    register_source(filename, text)
    with _lock:
        parser = _get_parser()
        _builder.begin(filename)
        if _fast is not None:
            try:
                return _fast.parse(text)
            except Exception:  # noqa: BLE001 - lark parses again and reports, as before
                _builder.begin(filename)
        try:
            return parser.parse(text)
        except UnexpectedCharacters as e:
            raise explain_character(e, filename, text) from None
        except UnexpectedToken as e:
            raise explain_token(e, filename, _builder.paren_span) from None
        except UnexpectedEOF:  # not raised by LALR in practice; kept for safety
            raise ParseError("P103", "unexpected end of file", _eof_span(text, filename)) from None
        except UnexpectedInput as e:
            raise ParseError("P101", "syntax error",
                             Span.point(filename, e.line, e.column)) from None
        except RecursionError:
            raise ParseError("P101", "the expression is nested too deeply to parse",
                             Span.point(filename, 1, 1)) from None
        finally:
            _builder.end()


def _eof_span(text: str, filename: str) -> Span:
    lines = text.split("\n")
    return Span.point(filename, len(lines), len(lines[-1]) + 1)


