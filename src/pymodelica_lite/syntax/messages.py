"""Explain lark's parse failures as `ParseError`s in the user's words (P1xx).

Consumes lark's `UnexpectedCharacters` / `UnexpectedToken` (with the interactive parser at
the point of failure); produces one `ParseError`. Never shows a lark terminal name.

How: the exact set of acceptable terminals comes from `InteractiveParser.accepts()` (LALR
merges states, so lark's `expected` over-approximates). The value stack tells what is open:
unclosed brackets are bracket tokens still on it, open classes are the class-prefix tuple
built by `AstBuilder.class_prefixes` followed by the name token, open `if`/`for`/`when`
are their keyword tokens. A missing ';' is named by feeding ';' to a copy of the parser
and looking at the construct it completes. Each rule below returns an error or None; the
first that applies wins, the generic "expected X, found Y" comes last.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from lark import Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedToken

from ..diagnostics import Note, Span
from ..errors import ParseError
from . import ast as A

KEYWORDS = frozenset("""
algorithm and annotation block break class connect connector constant constrainedby der
discrete each else elseif elsewhen encapsulated end enumeration equation expandable extends
external false final flow for function if import impure in initial inner input loop model
not operator or outer output package parameter partial protected public pure record
redeclare replaceable return stream then true type when while within
""".split())

# ---------------------------------------------------------------------------------------
# Unexpected characters

_CHAR_HINTS = {
    "&": "Modelica writes logical and as 'and'",
    "|": "Modelica writes logical or as 'or'",
    "!": "Modelica writes 'not' for negation and '<>' for 'not equal'",
    "%": "Modelica has no '%' operator; use mod(a, b) or rem(a, b)",
    "#": "Modelica comments start with '//' or '/*'",
    "$": "names consist of ASCII letters, digits and '_'",
    "@": "names consist of ASCII letters, digits and '_'",
    "?": "Modelica has no '?:' operator; use 'if c then a else b'",
    "`": "quoted names use single quotes: 'my name'",
}


def explain_character(e: UnexpectedCharacters, filename: str,
                      text: str | None = None) -> ParseError:
    """The character at which lexing failed; `text` (the source) tells what is wrong with a
    quoted identifier that starts there."""
    ch = e.char
    span = Span(filename, e.line, e.column, e.line, e.column + 1)
    if ch == "'":
        if text is not None:
            return _explain_quoted(text, e.pos_in_stream, e.line, e.column, filename)
        return ParseError("P109", "unterminated quoted identifier", span,
                          hint="a quoted identifier ends with a second single quote: 'x y'")
    shown = repr(ch) if ch.isprintable() else f"U+{ord(ch):04X}"
    hint = _CHAR_HINTS.get(ch)
    if hint is None and ch.isalpha():
        hint = "names consist of ASCII letters, digits and '_'; quote other names: 'été'"
    return ParseError("P104", f"unexpected character {shown}", span, hint=hint)


_ESCAPES = frozenset("'\"?\\abfnrtv")
_CONTROL_ESCAPES = {"\a": "a", "\b": "b", "\f": "f", "\t": "t", "\v": "v"}
_ESCAPES_HINT = ("the escapes are \\' \\\" \\? \\\\ \\a \\b \\f \\n \\r \\t \\v; "
                 "write \\\\ for a backslash")


def _explain_quoted(text: str, pos: int, line: int, col: int, filename: str) -> ParseError:
    """Why the quoted identifier whose quote is `text[pos]` does not lex. Modelica 3.6,
    section 2.3.1: Q-IDENT = "'" (Q-CHAR | S-ESCAPE) {Q-CHAR | S-ESCAPE} "'", where Q-CHAR
    is neither a quote nor a backslash (nor, here, a control character such as a line
    break or a tab) and S-ESCAPE is one of the string escapes."""
    def at(i: int, n: int = 1) -> Span:  # the scan stops at a line break: same line
        return Span(filename, line, col + i - pos, line, col + i - pos + n)

    unterminated = ParseError("P109", "unterminated quoted identifier", at(pos),
                              hint="a quoted identifier ends with a second single quote on "
                                   "the same line: 'x y'")
    i = pos + 1
    while i < len(text):
        ch = text[i]
        if ch == "'":
            if i == pos + 1:
                return ParseError("P109", "empty quoted identifier ''", at(pos, 2),
                                  hint="a quoted identifier has at least one character: 'x y'")
            break  # not reached: a well-formed quoted identifier lexes
        if ch in "\r\n":
            return unterminated
        if ch == "\\":
            esc = text[i + 1:i + 2]
            if esc in ("", "\r", "\n"):
                return unterminated
            if esc not in _ESCAPES:
                shown = f"'\\{esc}'" if esc.isprintable() else f"'\\' + U+{ord(esc):04X}"
                return ParseError("P113", f"invalid escape sequence {shown} in a quoted "
                                          f"identifier", at(i, 2), hint=_ESCAPES_HINT)
            i += 2
            continue
        if ord(ch) < 0x20 or ch == "\x7f":
            esc = _CONTROL_ESCAPES.get(ch)
            hint = f"write the escape \\{esc} instead" if esc else \
                "a quoted identifier cannot contain control characters"
            return ParseError("P104", f"unexpected character U+{ord(ch):04X} in a quoted "
                                      f"identifier", at(i), hint=hint)
        i += 1
    return unterminated


# ---------------------------------------------------------------------------------------
# Words for terminals and tokens

_WORDS = {
    "SEMICOLON": "';'", "COMMA": "','", "EQUALS": "'='", "LPAR": "'('", "RPAR": "')'",
    "LBRACKET": "'['", "RBRACKET": "']'", "LBRACE": "'{'", "RBRACE": "'}'", "DOT": "'.'",
    "COLON": "':'", "ASSIGN": "':='", "PLUS": "'+'", "MINUS": "'-'", "STAR": "'*'",
    "SLASH": "'/'", "CARET": "'^'", "LT": "'<'", "LE": "'<='", "GT": "'>'", "GE": "'>='",
    "EQEQ": "'=='", "NE": "'<>'", "DOTPLUS": "'.+'", "DOTMINUS": "'.-'", "DOTSTAR": "'.*'",
    "DOTSLASH": "'./'", "DOTCARET": "'.^'", "IDENT": "a name", "UNSIGNED_NUMBER": "a number",
    "STRING": "a string", "$END": "the end of the file", "END_EXPR": "'end'",
    "INITIAL_CALL": "'initial'",
}
_EXPRESSION_START = {"IDENT", "UNSIGNED_NUMBER", "STRING", "LPAR", "LBRACE", "TRUE", "FALSE"}
_EXPRESSION_OTHER = {"NOT", "PLUS", "MINUS", "DOTPLUS", "DOTMINUS", "LBRACKET", "DOT", "DER",
                     "INITIAL_CALL", "PURE", "END_EXPR", "IF"}
_OPERATORS = {"PLUS", "MINUS", "STAR", "SLASH", "CARET", "DOTPLUS", "DOTMINUS", "DOTSTAR",
              "DOTSLASH", "DOTCARET", "LT", "LE", "GT", "GE", "EQEQ", "NE", "AND", "OR"}
_BINARY_BY_TEXT = {op.value: op for op in A.BinaryOperator}
_RELATIONS = {"LT", "LE", "GT", "GE", "EQEQ", "NE"}
_CLASS_KINDS = {"MODEL", "BLOCK", "CONNECTOR", "RECORD", "TYPE", "PACKAGE", "FUNCTION", "CLASS"}
_CLASS_OTHER = {"PARTIAL", "ENCAPSULATED", "EXPANDABLE", "OPERATOR", "PURE", "IMPURE", "FINAL",
                "WITHIN"}
_DECLARATION = {"FLOW", "STREAM", "DISCRETE", "PARAMETER", "CONSTANT", "INPUT", "OUTPUT",
                "IDENT", "DOT", "INNER", "OUTER", "REDECLARE", "REPLACEABLE", "FINAL", "IMPORT",
                "EXTENDS"}
_ORDER = ["SEMICOLON", "COMMA", "RPAR", "RBRACKET", "RBRACE", "EQUALS", "ASSIGN", "LPAR",
          "IDENT", "END", "EQUATION", "ALGORITHM", "PUBLIC", "PROTECTED", "THEN", "LOOP",
          "ELSE", "ELSEIF", "ELSEWHEN"]
_CLOSERS = {"LPAR": "RPAR", "LBRACKET": "RBRACKET", "LBRACE": "RBRACE"}
_BLOCKS = {"IF": "if", "FOR": "for", "WHEN": "when", "WHILE": "while"}


def _word(term: str) -> str:
    if term in _WORDS:
        return _WORDS[term]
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
    if str(tok) in KEYWORDS:
        return f"the keyword '{tok}'"
    return f"'{tok}'"


def describe_expected(expected: Iterable[str]) -> str:
    """Words for a set of acceptable terminals: 'an expression', "';' or ','", ..."""
    exp = set(expected)
    parts: list[str] = []
    if _EXPRESSION_START <= exp:
        parts.append("an expression")
        # where a call's argument may also be `function f(...)` (a partial application),
        # 'an expression' still says what is missing
        exp -= _EXPRESSION_START | _EXPRESSION_OTHER | {"FUNCTION"}
    if _CLASS_KINDS <= exp:
        parts.append("a class definition (model, block, connector, record, package, ...)")
        exp -= _CLASS_KINDS | _CLASS_OTHER
    if {"FLOW", "PARAMETER", "IDENT"} <= exp:
        parts.append("a declaration")
        exp -= _DECLARATION
    has_operator = bool(exp & _OPERATORS)
    exp -= _OPERATORS
    ordered = sorted(exp, key=lambda t: (_ORDER.index(t) if t in _ORDER else len(_ORDER), t))
    parts.extend(_word(t) for t in ordered)
    if has_operator:
        parts.append("an operator")
    if not parts:
        return "something else"
    if len(parts) == 1:
        return parts[0]
    if len(parts) > 7:
        return "one of " + ", ".join(parts[:7]) + ", ..."
    return ", ".join(parts[:-1]) + " or " + parts[-1]


# ---------------------------------------------------------------------------------------
# The state at the point of failure


@dataclass(frozen=True, slots=True)
class _Failure:
    tok: Token
    stack: list
    expected: frozenset[str]
    span: Span  # where the offending token is (or the end of input)
    filename: str
    parser: object  # lark InteractiveParser or None
    paren_span: Callable[[object], Span | None]  # an expression's span with its parentheses

    @property
    def at_eof(self) -> bool:
        return self.tok.type == "$END"

    def top(self, i: int = 1):
        return self.stack[-i] if len(self.stack) >= i else None

    def top_token(self, i: int = 1) -> Token | None:
        v = self.top(i)
        if isinstance(v, Tree) and len(v.children) == 1:  # an inlined `_add_op` etc.
            v = v.children[0]
        return v if isinstance(v, Token) else None

    def after_previous(self) -> Span:
        p = _previous_end(self.stack, self.paren_span)
        return Span.point(self.filename, *p) if p else self.span

    def tok_span(self, t: Token) -> Span:
        return Span(self.filename, t.line, t.column, t.end_line, t.end_column)


def _positioned_end(v, paren_span) -> tuple[int, int] | None:
    """(line, col) just after the last character of a value-stack entry, if it has one
    (after the ')' of a parenthesised expression)."""
    if isinstance(v, Token):
        return (v.end_line, v.end_column)
    sp = paren_span(v) or getattr(v, "span", None)
    if isinstance(sp, Span):
        return (sp.end_line, sp.end_col)
    if isinstance(v, Tree):  # lark's helper trees for `x*` repetitions, inlined later
        v = v.children
    if isinstance(v, (list, tuple)):
        for item in reversed(v):
            p = _positioned_end(item, paren_span)
            if p is not None:
                return p
    return None


def _previous_end(stack: list, paren_span) -> tuple[int, int] | None:
    for v in reversed(stack):
        p = _positioned_end(v, paren_span)
        if p is not None:
            return p
    return None


def _open_classes(stack: list) -> list[tuple[str, Token]]:
    """(restriction word, name token) of the classes whose `end` has not come yet."""
    out = []
    for i, v in enumerate(stack[:-1]):
        if isinstance(v, tuple) and len(v) == 4 and isinstance(v[1], A.Restriction):
            nxt = stack[i + 1]
            if isinstance(nxt, Token) and nxt.type == "IDENT":
                out.append((v[1].value, nxt))
    return out


def _last_token(stack: list, types: Iterable[str]) -> Token | None:
    types = set(types)
    for v in reversed(stack):
        if isinstance(v, Token) and v.type in types:
            return v
    return None


def _keyword_hint(candidates: Iterable[object]) -> str | None:
    for tok in candidates:
        if isinstance(tok, A.Name) and len(tok.parts) == 1:  # a word already taken as a type
            tok = Token("IDENT", tok.parts[0])
        if isinstance(tok, Token) and tok.type == "IDENT" and tok.lower() not in KEYWORDS:
            close = difflib.get_close_matches(str(tok), KEYWORDS, n=1, cutoff=0.75)
            if close:
                return f"'{tok}' is not a keyword; did you mean '{close[0]}'?"
    return None


def _what_semicolon_ends(f: _Failure) -> str | None:
    """Feed ';' to a copy of the parser and name the construct it completes."""
    try:
        trial = f.parser.copy(deepcopy_values=False)  # callbacks never mutate their inputs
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
        case A.ClassDef(name=name, specifier=A.LongClassSpecifier()):
            return f"'end {name}'"
        case A.ClassDef(name=name):
            return f"the definition of '{name}'"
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


# ---------------------------------------------------------------------------------------
# The rules, most specific first


def _rule_keyword_as_name(f: _Failure) -> ParseError | None:
    if f.at_eof or "IDENT" not in f.expected or str(f.tok) not in KEYWORDS:
        return None
    if f.tok.type in ("ELSE", "ELSEIF", "ELSEWHEN", "END"):
        # where an `if` or `when` may start (an equation, statement or expression) this is
        # a misplaced block keyword ('else' without an open 'if'), and after 'end' a missing
        # class name: both for _rule_block_keyword. Where only a name may stand
        # (`Real else;`, `x(else = 1)`) it is a keyword used as a name.
        prev = f.top_token()
        if "IF" in f.expected or "WHEN" in f.expected or (prev is not None and prev.type == "END"):
            return None
    order = _prefix_order_error(f)
    if order is not None:
        return order
    hint = _keyword_hint(reversed(f.stack[-3:]))
    if hint is not None:  # `equaton der(x) = ...`: the misspelt word was taken for a type
        return ParseError("P101", f"expected a name, found the keyword '{f.tok}'", f.span,
                          hint=hint)
    return ParseError("P108", f"'{f.tok}' is a reserved keyword and cannot be used as a name",
                      f.span, hint=f"choose another name, for example '{f.tok}_'")


# Modelica 3.6, section 4.4.2 (and 18 for class prefixes): the element prefixes come in
# one order, `redeclare final inner outer replaceable`, then the type prefixes
# `flow|stream`, `discrete|parameter|constant`, `input|output`.
_PREFIX_ORDER = ("redeclare", "final", "inner", "outer", "replaceable", "flow", "stream",
                 "discrete", "parameter", "constant", "input", "output")


def _prefix_order_error(f: _Failure) -> ParseError | None:
    """`final redeclare Real x`: a prefix keyword after one that must follow it is
    misplaced, not a keyword used as a name."""
    word, prev = str(f.tok), f.top_token()
    if prev is None or word not in _PREFIX_ORDER or str(prev) not in _PREFIX_ORDER:
        return None
    if _PREFIX_ORDER.index(word) >= _PREFIX_ORDER.index(str(prev)):
        return None
    return ParseError("P101", f"the prefix '{word}' must come before '{prev}'", f.span,
                      hint="prefixes go in the order " + " ".join(
                          w for w in _PREFIX_ORDER if w in ("redeclare", "final", "inner",
                                                            "outer", "replaceable"))
                      + ", then flow/stream, discrete/parameter/constant, input/output")


def _rule_misplaced_keyword(f: _Failure) -> ParseError | None:
    """Keywords that are not names but are in the wrong place: a statement in an equation
    section, `connect` in an algorithm, `not` after an operator, `for` with no expression."""
    kind = f.tok.type
    if kind in ("RETURN", "BREAK", "WHILE") and "CONNECT" in f.expected:  # an equation starts
        return ParseError("P101", f"'{f.tok}' is a statement, allowed only in an algorithm "
                                  f"section", f.span,
                          hint="equation sections hold equations; put statements in an "
                               "'algorithm' section")
    if kind == "CONNECT" and "RETURN" in f.expected:  # a statement starts
        return ParseError("P101", "'connect' is allowed only in equation sections", f.span,
                          hint="connect(a, b) is an equation; move it into an 'equation' "
                               "section")
    if kind == "NOT" and kind not in f.expected and (op := f.top_token()) is not None \
            and (op.type in _OPERATORS or op.type == "NOT"):
        # `not` binds more loosely than the arithmetic and comparison operators (spec 3.2)
        prefix = isinstance(f.top(2), Token)  # `- not b`, `not not b`
        return ParseError("P101", f"'not' cannot follow '{op}'", f.span,
                          hint="Modelica needs parentheses here: write "
                               + (f"'{op} (not b)'" if prefix else f"'a {op} (not b)'"))
    if kind == "FOR" and "UNSIGNED_NUMBER" in f.expected and (t := f.top_token()) is not None \
            and t.type in ("LPAR", "LBRACE"):
        return ParseError("P101", "expected an expression before 'for'", f.span,
                          hint="the expression comes first: sum(x[i] for i in 1:n), "
                               "{x[i] for i in 1:n}")
    return None


def _rule_operator_chain(f: _Failure) -> ParseError | None:
    prev = f.top()
    prev_op = prev.op if isinstance(prev, A.BinaryOp) else None
    if (op_tok := f.top_token(2)) is not None and str(op_tok) in _BINARY_BY_TEXT:
        prev_op = _BINARY_BY_TEXT[str(op_tok)]  # `a ^ b` not yet reduced
    if f.tok.type in ("CARET", "DOTCARET") and prev_op in (A.BinaryOperator.POW,
                                                           A.BinaryOperator.EPOW):
        return ParseError("P101", f"'{f.tok}' cannot follow another power operator", f.span,
                          hint="exponentiation is not associative in Modelica: write "
                               "(a^b)^c or a^(b^c)")
    rel_ops = {A.BinaryOperator(op) for op in ("<", "<=", ">", ">=", "==", "<>")}
    if f.tok.type in _RELATIONS and prev_op in rel_ops:
        return ParseError("P101", f"'{f.tok}' cannot follow another comparison", f.span,
                          hint="comparisons do not chain in Modelica: write "
                               "a < b and b < c")
    if f.tok.type in ("MINUS", "PLUS") and (t := f.top_token()) is not None \
            and t.type in _OPERATORS:
        return ParseError("P101", f"a sign cannot follow the operator '{t}'", f.span,
                          hint=f"Modelica needs parentheses here: write '{t} ({f.tok}...)'")
    return None


def _rule_assignment_kind(f: _Failure) -> ParseError | None:
    if f.tok.type == "ASSIGN" and "EQUALS" in f.expected:
        return ParseError("P101", "expected '=' in an equation, found ':='", f.span,
                          hint="':=' assigns in algorithm sections; equations use '='")
    if f.tok.type == "EQUALS" and "ASSIGN" in f.expected:
        return ParseError("P101", "expected ':=' in an algorithm statement, found '='", f.span,
                          hint="algorithm sections assign with ':='; '=' is for equations")
    return None


def _rule_missing_semicolon(f: _Failure) -> ParseError | None:
    if "SEMICOLON" not in f.expected or f.parser is None:
        return None
    what = _what_semicolon_ends(f)
    if what is None:
        return None
    hint = _keyword_hint([f.tok, *reversed(f.stack[-4:])])
    if hint is None and f.tok.type == "EQUALS":
        hint = "an equation has one '='; compare with '=='"
    return ParseError("P102", f"expected ';' after {what}, found {_found(f.tok)}",
                      f.after_previous(),
                      hint=hint or "every element, equation and statement ends with ';'")


def _rule_unclosed_bracket(f: _Failure) -> ParseError | None:
    opener = _last_token(f.stack, _CLOSERS)
    if opener is None or _CLOSERS[opener.type] not in f.expected:
        return None
    closer = _WORDS[_CLOSERS[opener.type]]
    where = f"{opener.line}:{opener.column}"
    idx = max(i for i, v in enumerate(f.stack) if v is opener)
    hint = None
    if idx > 0 and isinstance(f.stack[idx - 1], Token) and f.stack[idx - 1].type == "CONNECT":
        hint = "connect takes exactly two connectors: connect(a, b)"
    return ParseError(
        "P101", f"expected {closer} to close the '{opener}' at {where}, found {_found(f.tok)}",
        f.after_previous() if f.tok.type in ("SEMICOLON", "$END") else f.span, hint=hint,
        notes=[Note(f"'{opener}' opened here", f.tok_span(opener))],
    )


def _rule_block_keyword(f: _Failure) -> ParseError | None:
    end = f.top_token()
    block_expected = [t for t in _BLOCKS if t in f.expected]
    if end is not None and end.type == "END" and block_expected:
        kind = _BLOCKS[block_expected[0]]
        opener = _last_token(f.stack[:-1], [block_expected[0]])
        at = f" at line {opener.line}" if opener is not None else ""
        return ParseError("P101", f"expected 'end {kind}' to close the '{kind}'{at}, "
                                  f"found 'end {f.tok}'", f.span,
                          hint=f"write 'end {kind};'")
    if end is not None and end.type == "END" and "IDENT" in f.expected:
        open_ = _open_classes(f.stack)
        name = str(open_[-1][1]) if open_ else "Name"
        return ParseError("P101", f"expected the class name after 'end', found {_found(f.tok)}",
                          f.span, hint=f"write 'end {name};'")
    for kw, after in (("THEN", "condition"), ("LOOP", "for-range")):
        if kw in f.expected and kw.lower() not in str(f.tok):
            opener = _last_token(f.stack, ["IF", "ELSEIF", "WHEN", "ELSEWHEN", "FOR", "WHILE"])
            what = f"'{opener}' at line {opener.line}" if opener is not None else "the clause"
            return ParseError("P101", f"expected '{kw.lower()}' after the {after} of {what}, "
                                      f"found {_found(f.tok)}", f.after_previous())
    if f.tok.type in ("ELSE", "ELSEIF", "ELSEWHEN") and f.tok.type not in f.expected:
        return ParseError("P101", f"'{f.tok}' without an open "
                                  f"'{'when' if f.tok.type == 'ELSEWHEN' else 'if'}'", f.span)
    return None


def _rule_end_of_file(f: _Failure) -> ParseError | None:
    if not f.at_eof:
        return None
    open_ = _open_classes(f.stack)
    if open_:
        kind, name_tok = open_[-1]
        return ParseError(
            "P103", f"unexpected end of file: the {kind} '{name_tok}' (line {name_tok.line}) "
                    f"is not closed", f.after_previous(), hint=f"add 'end {name_tok};'",
            notes=[Note(f"'{name_tok}' starts here", f.tok_span(name_tok))],
        )
    return ParseError("P103", f"expected {describe_expected(f.expected)}, found the end of "
                              f"the file", f.after_previous())


def _rule_semicolon(f: _Failure) -> ParseError | None:
    if f.tok.type != "SEMICOLON":
        return None
    prev = f.top_token()
    if prev is not None and prev.type == "SEMICOLON":
        return ParseError("P101", "unexpected ';'", f.span, hint="remove the extra ';'")
    return None


def _rule_external_unfinished(f: _Failure) -> ParseError | None:
    # inside `external ...` (its keyword still on the stack) where ';' may come: a keyword
    # here is the clause left unfinished, not a keyword used as a name
    if "SEMICOLON" not in f.expected or _last_token(f.stack, {"EXTERNAL"}) is None:
        return None
    return ParseError("P102", f"expected ';' after the external clause, found {_found(f.tok)}",
                      f.after_previous(),
                      hint='the clause is one statement: external "C" y = f(u) annotation(...);')


_RULES = (_rule_external_unfinished, _rule_misplaced_keyword, _rule_keyword_as_name, _rule_operator_chain,
          _rule_assignment_kind, _rule_unclosed_bracket, _rule_missing_semicolon,
          _rule_block_keyword, _rule_end_of_file, _rule_semicolon)


def _no_parens(v) -> None:
    return None


def explain_token(e: UnexpectedToken, filename: str,
                  paren_span: Callable[[object], Span | None] = _no_parens) -> ParseError:
    """The most specific explanation of an unexpected token. `paren_span` gives the span
    with its parentheses of an expression written in them (`AstBuilder.paren_span`)."""
    ip = e.interactive_parser
    stack = list(ip.parser_state.value_stack) if ip is not None else []
    try:
        expected = frozenset(ip.accepts()) if ip is not None else frozenset(e.expected or ())
    except Exception:  # noqa: BLE001 - fall back to lark's over-approximation
        expected = frozenset(e.expected or ())
    tok = e.token
    if tok.type == "$END":
        span = Span.point(filename, *(_previous_end(stack, paren_span) or (1, 1)))
    else:
        span = Span(filename, tok.line, tok.column, tok.end_line, tok.end_column)
    f = _Failure(tok=tok, stack=stack, expected=expected, span=span, filename=filename, parser=ip,
                 paren_span=paren_span)
    for rule in _RULES:
        err = rule(f)
        if err is not None:
            return err
    hint = _keyword_hint([tok, *reversed(stack[-4:])])
    return ParseError("P101", f"expected {describe_expected(expected)}, found {_found(tok)}",
                      span, hint=hint)
