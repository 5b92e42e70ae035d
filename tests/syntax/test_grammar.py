"""The grammar itself (STYLE.md section 5): it builds as a conflict-free LALR(1) parser with
lark's `strict=True` (shift/reduce conflicts and terminal collisions are errors; needs
`interegular`), keywords are reserved everywhere a name may stand, and names that merely
start with a keyword stay names."""

from __future__ import annotations

import importlib.util
import re

import pytest
from lark import Lark
from lark.exceptions import GrammarError, LexError

from pymodelica_lite.errors import ParseError
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.grammar import build_parser, grammar_text
from pymodelica_lite.syntax.parser import KEYWORDS, parse
from pymodelica_lite.syntax.printer import to_source as print_node

# ------------------------------------------------------------------ building


@pytest.fixture(scope="module")
def strict_parser() -> Lark:
    parser, _builder = build_parser({}, strict=True)
    return parser


def test_interegular_is_installed() -> None:
    # without it lark cannot check terminal collisions, and strict=True is weaker
    assert importlib.util.find_spec("interegular") is not None


def test_grammar_builds_strict_as_lalr(strict_parser: Lark) -> None:
    assert strict_parser.options.parser == "lalr"
    assert strict_parser.options.strict is True
    tree = strict_parser.parse("model M\n  Real x;\nequation\n  der(x) = -x;\nend M;\n")
    assert isinstance(tree, A.StoredDefinition)
    assert [cd.name for cd in tree.classes] == ["M"]


def test_default_parser_is_lalr_too() -> None:
    parser, _builder = build_parser({})
    assert parser.options.parser == "lalr"


AMBIGUOUS = 'start: e\ne: e "+" e | "x"\n'  # shift/reduce on "+"


def test_strict_mode_does_reject_a_conflict() -> None:
    # the check above can fail: lark resolves this shift/reduce conflict silently unless
    # strict, and strict rejects it
    Lark(AMBIGUOUS, parser="lalr", lexer="basic")
    with pytest.raises(GrammarError, match="Shift/Reduce"):
        Lark(AMBIGUOUS, parser="lalr", lexer="basic", strict=True)


def test_strict_mode_does_reject_a_terminal_collision() -> None:
    with pytest.raises(LexError, match="Collision"):
        Lark("start: A | B\nA: /a+/\nB: /a/\n", parser="lalr", lexer="basic", strict=True)


def test_grammar_declares_exactly_the_keywords() -> None:
    declared = {m.group(2) for m in re.finditer(r'^([A-Z_]+): "([a-z]+)"$', grammar_text(), re.M)}
    assert declared == KEYWORDS


KEYWORD_LIST = sorted(KEYWORDS)


@pytest.mark.parametrize("kw", KEYWORD_LIST)
def test_keyword_is_lexed_as_a_keyword(strict_parser: Lark, kw: str) -> None:
    (tok,) = list(strict_parser.lex(kw))
    assert tok.type != "IDENT"
    assert tok.type == kw.upper()


# ------------------------------------------------------------------ keywords are reserved

# (template, keywords that are legal in that place). `{kw}` is where a name would go.
POSITIONS = {
    "component": ("model M Real {kw}; end M;", set()),
    "second-component": ("model M Real x, {kw}; end M;", set()),
    "class": ("model {kw} end {kw};", set()),
    "short-class": ("type {kw} = Real;", set()),
    # `extends x;` and `import x;` are elements in their own right
    "type": ("model M {kw} x; end M;", {"extends", "import"}),
    "modifier": ("model M Real x({kw} = 1); end M;", set()),
    "for-index": ("model M equation for {kw} in 1:3 loop end for; end M;", set()),
    "named-arg": ("model M equation x = f({kw} = 1); end M;", set()),
    "ref-part": ("model M equation x = a.{kw}; end M;", set()),
    "enum-literal": ("type E = enumeration({kw});", set()),
    "import-alias": ("model M import {kw} = A.B; end M;", set()),
    "within": ("within {kw}; model M end M;", set()),
    # `true` and `false` are literals
    "expression": ("model M equation x = {kw}; end M;", {"true", "false"}),
}


# A keyword where only a name can stand is P108 ("keyword used as a name"). Where the
# keyword begins another construct, the error is that construct's: (position, keyword) ->
# code for those cases. In the type position (`model M {kw} x; end M;`) most keywords begin
# something else (a prefix, a nested class, a section), so there P101 is the rule and P108
# the exception.
_BEGINS_A_CONSTRUCT = {
    ("short-class", "extends"): "P101",  # `type extends ...`: the long `extends` class form
    ("type", "end"): "P110",             # `model M end x;` closes M with the wrong name
    ("type", "equation"): "P111",        # `equation x;` is an equation without '='
    ("type", "external"): "P101",        # `external x;`: an external clause needs ';' first
    **{("modifier", kw): "P101" for kw in ("each", "final", "redeclare", "replaceable")},
    **{("named-arg", kw): "P101" for kw in (
        "der", "else", "elseif", "elsewhen", "end", "false", "for", "function", "if", "not",
        "pure", "true")},  # `function` begins a partial application: `f(function g())`
    **{("expression", kw): "P101" for kw in (
        "der", "else", "elseif", "elsewhen", "end", "if", "not", "pure")},
}
_NAME_ONLY_IN_TYPE_POSITION = {
    "and", "break", "connect", "constrainedby", "der", "each", "else", "elseif", "elsewhen",
    "enumeration", "false", "for", "if", "in", "loop", "not", "or", "return", "then", "true",
    "when", "while", "within"}


def _expected_code(position: str, kw: str) -> str:
    if (position, kw) in _BEGINS_A_CONSTRUCT:
        return _BEGINS_A_CONSTRUCT[position, kw]
    if position == "type":
        return "P108" if kw in _NAME_ONLY_IN_TYPE_POSITION else "P101"
    return "P108"


def _cases():
    for pos_name, (template, legal) in POSITIONS.items():
        for kw in KEYWORD_LIST:
            code = None if kw in legal else _expected_code(pos_name, kw)
            yield pytest.param(template.format(kw=kw), code, id=f"{pos_name}-{kw}")


@pytest.mark.parametrize(("text", "code"), list(_cases()))
def test_keyword_as_name(text: str, code: str | None) -> None:
    if code is None:
        assert isinstance(parse(text, "kw.nmo"), A.StoredDefinition)
    else:
        with pytest.raises(ParseError) as info:
            parse(text, "kw.nmo")
        assert info.value.code == code, info.value.render()
        assert info.value.span is not None and info.value.span.line == 1
        info.value.render()


def test_every_exception_of_the_keyword_table_is_a_real_case() -> None:
    # the table names only keywords and positions that exist and are not legal there
    for pos, kw in _BEGINS_A_CONSTRUCT:
        assert kw in KEYWORDS and kw not in POSITIONS[pos][1], (pos, kw)
    assert _NAME_ONLY_IN_TYPE_POSITION <= KEYWORDS - POSITIONS["type"][1]


@pytest.mark.parametrize("kw", KEYWORD_LIST)
def test_keyword_as_component_name_points_at_the_keyword(kw: str) -> None:
    with pytest.raises(ParseError) as info:
        parse(f"model M Real {kw}; end M;", "kw.nmo")
    sp = info.value.span
    assert (sp.line, sp.col, sp.end_line, sp.end_col) == (1, 14, 1, 14 + len(kw))


@pytest.mark.parametrize("kw", KEYWORD_LIST)
def test_keyword_as_component_name_is_p108(kw: str) -> None:
    with pytest.raises(ParseError) as info:
        parse(f"model M Real {kw}; end M;", "kw.nmo")
    assert info.value.code == "P108"
    assert f"'{kw}'" in info.value.message


@pytest.mark.parametrize("clause, language, function, output, args", [
    ('external "C";', "C", None, None, None),
    ('external "C" y = g(u, 2);', "C", "g", "y", 2),
    ("external;", None, None, None, None),
    ('external "builtin";', "builtin", None, None, None),
    ('external "FORTRAN 77" g(u) annotation(Library = "lapack");', "FORTRAN 77", "g", None, 1),
    ("external y[1] = g();", None, "g", "y[1]", 0),
    ("external annotation(x = 1);", None, None, None, None),
])
def test_external_clause_every_form_of_spec_12_9(clause, language, function, output, args):
    text = f"function f\n  input Real u;\n  output Real y;\n{clause}\n  annotation();\nend f;\n"
    spec = parse(text, "ext.nmo").classes[0].specifier
    x = spec.external
    assert (x.language, x.function) == (language, function)
    assert (print_node(x.output) if x.output is not None else None) == output
    assert (len(x.args) if x.args is not None else None) == args
    assert (x.span.line, x.span.col) == (4, 1)
    assert spec.annotation is not None  # the class annotation after the clause stays its own
    assert print_node(x) == clause


@pytest.mark.parametrize("text, code, line, col", [
    ("function f\n  input Real u;\nexternal\nend f;\n", "P102", 3, 9),    # no ';'
    ("function f\n  input Real u;\nexternal;\nalgorithm\nend f;\n", "P101", 4, 1),  # last
    ('function f\n  input Real u;\nexternal "C" y = a.g(u);\nend f;\n', "P101", 3, 19),  # a name
])
def test_external_clause_errors_point_at_what_is_wrong(text, code, line, col) -> None:
    with pytest.raises(ParseError) as info:
        parse(text, "ext.nmo")
    assert info.value.code == code, info.value.render()
    assert (info.value.span.line, info.value.span.col) == (line, col), info.value.render()


def test_function_partial_application_positional_and_named() -> None:
    text = "model M\n  Real y = k(function f(x = 1, z = function g()), t = function h());\nend M;\n"
    call = parse(text, "p.nmo").classes[0].specifier.elements[0].components[0].modification.binding
    (partial,) = call.args
    assert isinstance(partial, A.FunctionPartial) and str(partial.func) == "f"
    assert [n.name for n in partial.named] == ["x", "z"]
    assert isinstance(partial.named[1].value, A.FunctionPartial)
    assert isinstance(call.named[0].value, A.FunctionPartial) and call.named[0].value.named == ()
    assert print_node(call) == "k(function f(x = 1, z = function g()), t = function h())"


# ------------------------------------------------------------------ names that start with a keyword

PREFIXED = ["modelx", "end_", "initialValue", "der2", "endTime", "Model", "END", "If", "inx",
            "or_", "notX", "forward", "format", "types", "within_", "each1", "pureX",
            "initial_", "enda", "_end"]


@pytest.mark.parametrize("ident", PREFIXED)
def test_keyword_prefixed_name_as_component(ident: str) -> None:
    cd = parse(f"model M\n  Real {ident};\nend M;\n", "p.nmo").classes[0]
    (clause,) = cd.specifier.elements
    assert clause.components[0].name == ident


@pytest.mark.parametrize("ident", PREFIXED)
def test_keyword_prefixed_name_as_class(ident: str) -> None:
    cd = parse(f"model {ident}\nend {ident};\n", "p.nmo").classes[0]
    assert cd.name == ident == cd.specifier.end_name


def _rhs(text: str) -> A.Expr:
    cd = parse(f"model M\nequation\n  x = {text};\nend M;\n", "p.nmo").classes[0]
    return cd.specifier.sections[1].equations[0].rhs


@pytest.mark.parametrize(("text", "op", "left"), [
    ("end_ - 1", A.BinaryOperator.SUB, "end_"),
    ("endTime * 2", A.BinaryOperator.MUL, "endTime"),
    ("initialx + 1", A.BinaryOperator.ADD, "initialx"),
])
def test_keyword_prefixed_name_as_operand(text: str, op: A.BinaryOperator, left: str) -> None:
    rhs = _rhs(text)
    assert isinstance(rhs, A.BinaryOp) and rhs.op is op
    assert isinstance(rhs.left, A.ComponentRef) and rhs.left.dotted == left


@pytest.mark.parametrize(("text", "func"), [
    ("initialValue(1)", "initialValue"), ("initial_ (1)", "initial_"), ("der2(y)", "der2"),
    ("pureX(y)", "pureX"), ("Der(y)", "Der"),
])
def test_keyword_prefixed_name_as_function(text: str, func: str) -> None:
    rhs = _rhs(text)
    assert isinstance(rhs, A.Call) and rhs.func.dotted == func


@pytest.mark.parametrize(("text", "name"), [("v[end_]", "end_"), ("v[endx + 1]", "endx")])
def test_keyword_prefixed_name_in_subscript(text: str, name: str) -> None:
    rhs = _rhs(text)
    (sub,) = rhs.parts[0].subscripts
    sub = sub.left if isinstance(sub, A.BinaryOp) else sub
    assert isinstance(sub, A.ComponentRef) and sub.dotted == name


# ------------------------------------------------------------------ look-ahead for `end`, `initial`


@pytest.mark.parametrize("text", [
    "v[end]", "v[end ]", "v[end\n]", "v[end-1]", "v[end - 1]", "v[end*2]", "v[end/2]",
    "v[end^2]", "v[1:end]", "v[end:-1:1]", "v[end, 1]", "v[f(end)]", "v[end>1]",
])
def test_end_as_expression_inside_subscripts(text: str) -> None:
    cd = parse(f"model M\nequation\n  x = {text};\nend M;\n", "e.nmo").classes[0]
    rhs = cd.specifier.sections[1].equations[0].rhs
    assert isinstance(rhs, A.ComponentRef)
    assert "End(" in repr(rhs.parts[0].subscripts)


@pytest.mark.parametrize("text", ["v[end /* last */]", "v[end // last\n]"])
def test_end_followed_by_a_comment(text: str) -> None:
    cd = parse(f"model M\nequation\n  x = {text};\nend M;\n", "e.nmo").classes[0]
    assert cd.specifier.sections[1].equations[0].rhs.parts[0].subscripts == (A.End(span=None),)


def test_initial_followed_by_a_comment() -> None:
    cd = parse("model M\nequation\n  when initial /* c */ () then\n  end when;\nend M;\n",
               "e.nmo").classes[0]
    assert cd.specifier.sections[1].equations[0].branches[0][0].func.dotted == "initial"


@pytest.mark.parametrize("text", [
    "model M\nend /* c */ M;\n",
    "model M\nend // c\n  M;\n",
    "model M\nend // a + b\n  M;\n",      # an operator inside the comment does not count
    "model M\nend /* ) */ M;\n",
    "model M\nequation\n  if c then\n  end /* ] */ if;\nend M;\n",
])
def test_end_keyword_followed_by_a_comment(text: str) -> None:
    (cd,) = parse(text, "e.nmo").classes
    assert cd.name == "M" == cd.specifier.end_name


def test_end_expression_after_a_comment_line() -> None:
    cd = parse("model M\nequation\n  x = v[end // last\n    - 1];\nend M;\n", "e.nmo").classes[0]
    (sub,) = cd.specifier.sections[1].equations[0].rhs.parts[0].subscripts
    assert isinstance(sub, A.BinaryOp) and isinstance(sub.left, A.End)


@pytest.mark.parametrize("text", [
    "model M\n  Real x(else = 1);\nend M;\n",
    "model M\n  Real x, elsewhen;\nend M;\n",
    "model M\nequation\n  for elseif in 1:3 loop\n  end for;\nend M;\n",
    "model M\nequation\n  x = a.end;\nend M;\n",
])
def test_block_keyword_where_only_a_name_may_stand_is_p108(text: str) -> None:
    with pytest.raises(ParseError) as info:
        parse(text, "kw.nmo")
    assert info.value.code == "P108", info.value.render()


@pytest.mark.parametrize(("text", "message"), [
    ("model M\nequation\n  else x = 1;\nend M;\n", "'else' without an open 'if'"),
    ("model M\nalgorithm\n  elsewhen x := 1;\nend M;\n", "'elsewhen' without an open 'when'"),
    ("model M\n  Real x;\nend end;\n", "expected the class name after 'end'"),
])
def test_block_keyword_where_a_construct_may_start_is_not_p108(text: str, message: str) -> None:
    with pytest.raises(ParseError) as info:
        parse(text, "kw.nmo")
    assert info.value.code == "P101"
    assert message in info.value.message


@pytest.mark.parametrize(("text", "message"), [
    ("x = -not b", "'not' cannot follow '-'"),
    ("x = a + not b", "'not' cannot follow '+'"),
    ("x = not not b", "'not' cannot follow 'not'"),
    ("when c then break; end when", "'break' is a statement"),
    ("while c loop end while", "'while' is a statement"),
    ("x = {for i in 1:3}", "expected an expression before 'for'"),
])
def test_misplaced_keyword_in_an_equation(text: str, message: str) -> None:
    with pytest.raises(ParseError) as info:
        parse(f"model M\nequation\n  {text};\nend M;\n", "kw.nmo")
    assert info.value.code == "P101"
    assert message in info.value.message


def test_not_after_and_is_fine() -> None:
    eq = parse("model M\nequation\n  x = a and not b;\nend M;\n", "k.nmo").classes[0] \
        .specifier.sections[1].equations[0]
    assert eq.rhs.op is A.BinaryOperator.AND and eq.rhs.right.op is A.UnaryOperator.NOT


def test_end_keyword_before_operators_of_the_next_line() -> None:
    # `end` then a name is always the keyword, even when an operator follows later
    cd = parse("model M\nequation\n  if a then\n    x = 1;\n  end if;\n  -x = y;\nend M;\n",
               "e.nmo").classes[0]
    first, second = cd.specifier.sections[1].equations
    assert isinstance(first, A.IfEquation)
    assert isinstance(second.lhs, A.UnaryOp)
