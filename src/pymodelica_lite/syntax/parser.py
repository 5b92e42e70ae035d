"""`parse(text, filename) -> StoredDefinition`, and the translation of lark's errors into
`ParseError` diagnostics that speak the user's language (P1xx, see `syntax.errors`).

Consumes source text; produces the syntax IR. No lark exception, token name or traceback
ever reaches the user: every failure is a `ParseError` with a span, a message in words
("expected ';' after the declaration of 'x'") and, where one helps, a hint.

How the messages are found: on an unexpected token, lark gives the set of acceptable
terminals and the interactive parser at the point of failure. If ';' is acceptable, a
copy of the parser is fed a ';' and the construct it completes (the node just below the
';' on the value stack) names what the ';' would end. For an early end of file, the value
stack tells which classes are still open.
"""

from __future__ import annotations

import difflib
import re
import threading
from collections.abc import Iterable

from lark import Token
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from ..diagnostics import Note, Span, register_source
from . import ast as A
from .errors import ParseError
from .grammar import build_parser

__all__ = ["parse", "KEYWORDS", "ParseError"]

KEYWORDS = frozenset("""
algorithm and annotation block break class connect connector constant constrainedby der
discrete each else elseif elsewhen encapsulated end enumeration equation expandable extends
external false final flow for function if import impure in initial inner input loop model
not operator or outer output package parameter partial protected public pure record
redeclare replaceable return stream then true type when while within
""".split())

_NUMBER = re.compile(r"[0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?")
_CLOSED_STRING = re.compile(r'"(?:[^"\\]|\\[\s\S])*"')
_ESCAPE = re.compile(r"\\([\s\S])")
_VALID_ESCAPES = frozenset("'\"?\\abfnrtv")

_lock = threading.Lock()
_parser = None
_builder = None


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
    global _parser, _builder
    if _parser is None:
        _parser, _builder = build_parser(_LEXER_CALLBACKS)
    return _parser


# ---------------------------------------------------------------------------------------
# Entry point


def parse(text: str, filename: str = "<string>") -> A.StoredDefinition:
    """Parse one .nmo/.mo file. Raises `ParseError` on the first syntax error."""
    register_source(filename, text)
    with _lock:
        parser = _get_parser()
        _builder.file = filename
        try:
            return parser.parse(text)
        except UnexpectedCharacters as e:
            raise _unexpected_character(e, text, filename) from None
        except UnexpectedToken as e:
            raise _unexpected_token(e, filename) from None
        except UnexpectedEOF as e:  # not raised by LALR in practice; kept for safety
            raise ParseError("P103", "unexpected end of file", _eof_span(text, filename)) from None
        except UnexpectedInput as e:
            raise ParseError("P101", "syntax error",
                             Span.point(filename, e.line, e.column)) from None
        except RecursionError:
            raise ParseError("P101", "the expression is nested too deeply to parse",
                             Span.point(filename, 1, 1)) from None


def _eof_span(text: str, filename: str) -> Span:
    lines = text.split("\n")
    return Span.point(filename, len(lines), len(lines[-1]) + 1)


# ---------------------------------------------------------------------------------------
# Unexpected characters

_CHAR_HINTS = {
    "&": "Modelica writes logical and as 'and'",
    "|": "Modelica writes logical or as 'or'",
    "!": "Modelica writes 'not' for negation and '<>' for 'not equal'",
    "%": "Modelica has no '%' operator; use mod(a, b) or rem(a, b)",
    "#": "Modelica comments start with '//' or '/*'",
    "$": "names consist of letters, digits and '_'",
    "@": "names consist of letters, digits and '_'",
    "?": "Modelica has no '?:' operator; use 'if c then a else b'",
    "`": "quoted names use single quotes: 'my name'",
}


def _unexpected_character(e: UnexpectedCharacters, text: str, filename: str) -> ParseError:
    ch = e.char
    span = Span(filename, e.line, e.column, e.line, e.column + 1)
    if ch == "'":
        return ParseError("P109", "unterminated quoted identifier", span,
                          hint="a quoted identifier ends with a second single quote: 'x y'")
    shown = repr(ch) if ch.isprintable() else f"U+{ord(ch):04X}"
    return ParseError("P104", f"unexpected character {shown}", span, hint=_CHAR_HINTS.get(ch))


# ---------------------------------------------------------------------------------------
# Unexpected tokens

_PUNCT_WORDS = {
    "SEMICOLON": "';'", "COMMA": "','", "EQUALS": "'='", "LPAR": "'('", "RPAR": "')'",
    "LBRACKET": "'['", "RBRACKET": "']'", "LBRACE": "'{'", "RBRACE": "'}'", "DOT": "'.'",
    "COLON": "':'", "ASSIGN": "':='", "PLUS": "'+'", "MINUS": "'-'", "STAR": "'*'",
    "SLASH": "'/'", "CARET": "'^'", "LT": "'<'", "LE": "'<='", "GT": "'>'", "GE": "'>='",
    "EQEQ": "'=='", "NE": "'<>'", "DOTPLUS": "'.+'", "DOTMINUS": "'.-'", "DOTSTAR": "'.*'",
    "DOTSLASH": "'./'", "CARET": "'^'", "DOTCARET": "'.^'", "IDENT": "a name",
    "UNSIGNED_NUMBER": "a number", "STRING": "a string", "$END": "the end of the file",
    "END_EXPR": "'end'", "INITIAL_CALL": "'initial'",
}
_EXPRESSION_START = {"IDENT", "UNSIGNED_NUMBER", "STRING", "LPAR", "LBRACE", "TRUE", "FALSE"}
_OPERATORS = {"PLUS", "MINUS", "STAR", "SLASH", "CARET", "DOTPLUS", "DOTMINUS", "DOTSTAR",
              "DOTSLASH", "DOTCARET", "LT", "LE", "GT", "GE", "EQEQ", "NE", "AND", "OR", "COLON"}
_CLASS_KINDS = {"MODEL", "BLOCK", "CONNECTOR", "RECORD", "TYPE", "PACKAGE", "FUNCTION", "CLASS"}
_ORDER = ["SEMICOLON", "COMMA", "RPAR", "RBRACKET", "RBRACE", "EQUALS", "ASSIGN", "LPAR",
          "IDENT", "END", "EQUATION", "ALGORITHM", "PUBLIC", "PROTECTED", "THEN", "LOOP",
          "ELSE", "ELSEIF", "ELSEWHEN"]


def _word(term: str) -> str:
    if term in _PUNCT_WORDS:
        return _PUNCT_WORDS[term]
    if term.lower() in KEYWORDS:
        return f"'{term.lower()}'"
    return term.lower()


def _found(tok: Token) -> str:
    if tok.type == "$END":
        return "the end of the file"
    if tok.type == "IDENT":
        return f"the name '{tok}'"
    if tok.type == "UNSIGNED_NUMBER":
        return f"the number {tok}"
    if tok.type == "STRING":
        return "a string"
    if str(tok).lower() in KEYWORDS:
        return f"the keyword '{tok}'"
    return f"'{tok}'"


def _describe_expected(expected: Iterable[str]) -> str:
    exp = set(expected)
    parts: list[str] = []
    if _EXPRESSION_START <= exp:
        parts.append("an expression")
        exp -= _EXPRESSION_START | {"NOT", "PLUS", "MINUS", "DOTPLUS", "DOTMINUS", "LBRACKET",
                                    "DOT", "DER", "INITIAL_CALL", "PURE", "END_EXPR", "IF"}
    if _CLASS_KINDS <= exp:
        parts.append("a class definition (model, block, connector, record, package, ...)")
        exp -= _CLASS_KINDS | {"PARTIAL", "ENCAPSULATED", "EXPANDABLE", "OPERATOR", "PURE",
                               "IMPURE", "FINAL", "WITHIN"}
    if {"FLOW", "PARAMETER", "IDENT"} <= exp:
        parts.append("a declaration")
        exp -= {"FLOW", "STREAM", "DISCRETE", "PARAMETER", "CONSTANT", "INPUT", "OUTPUT",
                "IDENT", "DOT", "INNER", "OUTER", "REDECLARE", "REPLACEABLE", "FINAL",
                "IMPORT", "EXTENDS"}
    has_operator = bool(exp & _OPERATORS)
    exp -= _OPERATORS
    ordered = sorted(exp, key=lambda t: (_ORDER.index(t) if t in _ORDER else len(_ORDER), t))
    words = [_word(t) for t in ordered]
    parts.extend(words)
    if has_operator:
        parts.append("an operator")
    if not parts:
        return "something else"
    if len(parts) == 1:
        return parts[0]
    if len(parts) > 7:
        return "one of " + ", ".join(parts[:7]) + ", ..."
    return ", ".join(parts[:-1]) + " or " + parts[-1]


def _positioned_end(v) -> tuple[int, int] | None:
    """(line, col) just after the last character of a value-stack entry, if it has one."""
    if isinstance(v, Token):
        return (v.end_line, v.end_column)
    sp = getattr(v, "span", None)
    if isinstance(sp, Span):
        return (sp.end_line, sp.end_col)
    if isinstance(v, (list, tuple)):
        for item in reversed(v):
            p = _positioned_end(item)
            if p is not None:
                return p
    return None


def _previous_end(stack: list) -> tuple[int, int] | None:
    for v in reversed(stack):
        p = _positioned_end(v)
        if p is not None:
            return p
    return None


def _what_semicolon_ends(ip) -> str | None:
    """Feed ';' to a copy of the parser and name the construct it completes."""
    try:
        trial = ip.copy(deepcopy_values=False)  # the callbacks never mutate their inputs
        trial.feed_token(Token("SEMICOLON", ";"))
        node = trial.parser_state.value_stack[-2]
    except Exception:  # noqa: BLE001 - a trial parse of a broken input may fail anywhere
        return None
    match node:
        case A.ComponentClause(components=comps):
            return f"the declaration of '{comps[-1].name}'"
        case A.ExtendsClause():
            return "the extends clause"
        case A.ImportClause():
            return "the import clause"
        case A.ClassDef(name=name):
            return f"'end {name}'" if isinstance(node.specifier, A.LongClassSpecifier) \
                else f"the definition of '{name}'"
        case A.ConnectEquation():
            return "the connect equation"
        case A.SimpleEquation() | A.CallEquation() | A.IfEquation() | A.ForEquation() \
                | A.WhenEquation():
            return "the equation"
        case A.Assignment() | A.TupleAssignment() | A.CallStatement() | A.IfStatement() \
                | A.ForStatement() | A.WhileStatement() | A.WhenStatement() \
                | A.BreakStatement() | A.ReturnStatement():
            return "the statement"
        case A.Annotation():
            return "the annotation"
        case A.Name() | Token(type="WITHIN"):
            return "the within clause"
    return None


def _open_classes(stack: list) -> list[tuple[str, str, Token]]:
    """Classes whose `end` has not been seen: (restriction, name, name token), outermost first.

    On the value stack an open long class shows as the class-prefix tuple built by
    `AstBuilder.class_prefixes` followed by its name token."""
    out = []
    for i, v in enumerate(stack[:-1]):
        if isinstance(v, tuple) and len(v) == 4 and isinstance(v[1], A.Restriction):
            nxt = stack[i + 1]
            if isinstance(nxt, Token) and nxt.type == "IDENT":
                out.append((v[1].value, str(nxt), nxt))
    return out


def _keyword_hint(candidates: Iterable[Token]) -> str | None:
    for tok in candidates:
        if isinstance(tok, Token) and tok.type == "IDENT" and tok.lower() not in KEYWORDS:
            close = difflib.get_close_matches(str(tok), KEYWORDS, n=1, cutoff=0.75)
            if close:
                return f"'{tok}' is not a keyword; did you mean '{close[0]}'?"
    return None


def _recent_idents(stack: list, tok: Token) -> list[Token]:
    recent = [tok]
    for v in reversed(stack[-4:]):
        if isinstance(v, Token):
            recent.append(v)
    return recent


def _unexpected_token(e: UnexpectedToken, filename: str) -> ParseError:
    tok = e.token
    ip = e.interactive_parser
    stack = list(ip.parser_state.value_stack) if ip is not None else []
    try:  # the exact set: LALR's merged states over-approximate `e.expected`
        expected = set(ip.accepts()) if ip is not None else set(e.expected or ())
    except Exception:  # noqa: BLE001 - fall back to lark's approximation
        expected = set(e.expected or ())
    at_eof = tok.type == "$END"
    if at_eof:
        here = _previous_end(stack) or (1, 1)
        span = Span.point(filename, *here)
    else:
        span = Span(filename, tok.line, tok.column, tok.end_line, tok.end_column)
    kw_hint = _keyword_hint(_recent_idents(stack, tok))

    # a keyword where a name is expected
    if not at_eof and "IDENT" in expected and str(tok) in KEYWORDS and tok.type != "IDENT":
        return ParseError(
            "P108", f"'{tok}' is a reserved keyword and cannot be used as a name", span,
            hint=f"choose another name, for example '{tok}_'",
        )

    # a missing ';'
    if "SEMICOLON" in expected and ip is not None:
        what = _what_semicolon_ends(ip)
        if what is not None:
            prev = _previous_end(stack)
            where = Span.point(filename, *prev) if prev else span
            return ParseError(
                "P102", f"expected ';' after {what}, found {_found(tok)}", where,
                hint=kw_hint or "every element, equation and statement ends with ';'",
            )

    # the end of the file inside a class
    if at_eof:
        open_ = _open_classes(stack)
        if open_:
            kind, name, name_tok = open_[-1]
            return ParseError(
                "P103",
                f"unexpected end of file: the {kind} '{name}' (line {name_tok.line}) is not closed",
                span, hint=f"add 'end {name};'",
                notes=[Note(f"'{name}' starts here",
                            Span(filename, name_tok.line, name_tok.column,
                                 name_tok.end_line, name_tok.end_column))],
            )
        return ParseError("P103", f"expected {_describe_expected(expected)}, found the end of the file",
                          span, hint=kw_hint)

    if tok.type == "SEMICOLON":
        return ParseError("P101", "unexpected ';'", span,
                          hint="remove the extra ';'" if stack and isinstance(stack[-1], Token)
                          and stack[-1].type == "SEMICOLON" else kw_hint)
    if tok.type in ("MINUS", "PLUS") and stack and isinstance(stack[-1], Token) \
            and stack[-1].type in _OPERATORS:
        return ParseError(
            "P101", f"a sign cannot follow the operator '{stack[-1]}'", span,
            hint=f"Modelica needs parentheses here: write '{stack[-1]} ({tok}...)'",
        )
    if tok.type == "EXTERNAL":
        return ParseError("P112", "'external' functions are outside the .nmo subset", span,
                          hint="write the function body as an algorithm section")
    return ParseError(
        "P101", f"expected {_describe_expected(expected)}, found {_found(tok)}", span,
        hint=kw_hint,
    )
