"""Syntax IR printer: `ast` nodes -> Modelica (.nmo) source text.

Consumes the frozen nodes of `syntax.ast`; produces text that is valid Modelica 3.6 and
that `syntax.parser.parse` reads back to an equal AST (spans aside). Used by the
round-trip tests and by `pml dump --stage=ast`.

Entry points: `print_stored_definition`, `print_class`, `print_expr`, `print_equation`,
`print_statement`, and `to_source`, which dispatches on the node type.

Formatting conventions (the output is deterministic; line width is not limited)
- Two spaces per nesting level; one element, equation or statement per line.
- `public`, `protected`, `equation`, `initial equation`, `algorithm`, `initial algorithm`
  sit on their own line at the class's indentation; their contents one level deeper.
  The first element section of a long class is the implicit public one and prints no
  keyword (if it is `protected`, which the parser never produces, the keyword is printed).
- The class annotation is the last line inside the class, `annotation(...);`, one level
  deeper than `end Name;`. `end` repeats `end_name` (the class name when it is empty).
- Top-level classes are separated by one blank line; the text ends with a newline.
- Binary operators have one space on each side (`a + b`, `a ^ 2`, `a and b`); unary
  operators have none, except `not` (`-a`, `.-a`, `not a`). Ranges have no spaces
  (`1:n`, `1:2:n`). Commas are followed by one space. `=` and `:=` in modifications,
  named arguments and equations have spaces around them (`x(start = 1) = 2`, `f(n = 3)`).
- Parentheses are the minimal ones that make the text re-parse to the same tree under
  the precedence of Modelica 3.6, section 3.2 / Appendix A.2.7 (see `_Prec`).
- Literals are kept as written: `RealLit.text`, `StringLit.raw` between double quotes,
  `str(IntegerLit.value)`. Several description strings are joined with ` + `.

The module is a little over the 600 lines STYLE.md aims at: it is the one printer module
STYLE.md lays out, and it covers every node family of `ast`; each family is a section.

A node shape that no Modelica text can express (a redeclaration that is neither
`redeclare` nor `replaceable`, a reduction with two arguments, ...) raises `ValueError`.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Sequence
from typing import TypeVar

from . import ast

__all__ = [
    "print_stored_definition",
    "print_class",
    "print_expr",
    "print_equation",
    "print_statement",
    "to_source",
]

_INDENT = "  "
_T = TypeVar("_T")  # an equation or a statement


# ---------------------------------------------------------------------------------------
# Public entry points


def print_stored_definition(sd: ast.StoredDefinition) -> str:
    """The source text of a whole file: `within` line, then the classes, each ending `;`."""
    chunks: list[str] = []
    if sd.within is not None:
        chunks.append(f"within {sd.within};" if sd.within.parts else "within;")
    chunks.extend("\n".join(_class_lines(cd, 0)) + ";" for cd in sd.classes)
    return "\n\n".join(chunks) + "\n"


def print_class(cd: ast.ClassDef) -> str:
    """The source text of one class definition, without the trailing `;`."""
    return "\n".join(_class_lines(cd, 0))


def print_expr(e: ast.Expr) -> str:
    """An expression in a context that accepts any `expression` (if-expressions too)."""
    return _expr(e, _Prec.IF)


def print_equation(eq: ast.Equation) -> str:
    """One equation with its `;` (several lines for if/for/when), at indentation 0."""
    return "\n".join(_equation_lines(eq, 0))


def print_statement(st: ast.Statement) -> str:
    """One statement with its `;` (several lines for if/for/while/when), at indentation 0."""
    return "\n".join(_statement_lines(st, 0))


def to_source(node: object) -> str:
    """The source text of any printable syntax node, chosen by its type."""
    match node:
        case ast.StoredDefinition():
            return print_stored_definition(node)
        case ast.ClassDef():
            return print_class(node)
        case ast.ImportClause() | ast.ExtendsClause() | ast.ComponentClause():
            return "\n".join(_element_lines(node, 0))
        case ast.ElementSection() | ast.EquationSection() | ast.AlgorithmSection():
            return "\n".join(_section_lines(node, 0, first=False))
        case (ast.SimpleEquation() | ast.CallEquation() | ast.ConnectEquation()
              | ast.IfEquation() | ast.ForEquation() | ast.WhenEquation()):
            return print_equation(node)
        case (ast.Assignment() | ast.TupleAssignment() | ast.CallStatement()
              | ast.IfStatement() | ast.ForStatement() | ast.WhileStatement()
              | ast.WhenStatement() | ast.BreakStatement() | ast.ReturnStatement()):
            return print_statement(node)
        case (ast.IntegerLit() | ast.RealLit() | ast.StringLit() | ast.BoolLit() | ast.End()
              | ast.ComponentRef() | ast.UnaryOp() | ast.BinaryOp() | ast.IfExpr()
              | ast.Range() | ast.Call() | ast.ArrayConstructor() | ast.MatrixConstructor()):
            return print_expr(node)
        case ast.Colon():
            return ":"
        case ast.Name():
            return str(node)
        case ast.ForIndex():
            return _for_index(node)
        case ast.NamedArg():
            return f"{node.name} = {_argument_expr(node.value)}"
        case ast.FunctionPartial():
            return _argument_expr(node)
        case ast.ExternalClause():
            return _external(node)
        case ast.OutputList():
            return _output_list(node)
        case ast.ClassModification():
            return _class_modification(node)
        case ast.Modification():
            return _modification(node)
        case ast.ElementModification() | ast.ElementRedeclaration():
            return _argument(node)
        case ast.Annotation():
            return _annotation(node)
        case ast.Description():
            return _description(node).lstrip(" ")
        case ast.ConstrainingClause():
            return _constraining(node).lstrip(" ")
        case ast.ComponentDecl():
            return _component_decl(node)
        case ast.EnumLiteral():
            return _enum_literal(node)
    raise TypeError(f"to_source: cannot print a {type(node).__name__} on its own")


# ---------------------------------------------------------------------------------------
# Expressions


class _Prec(enum.IntEnum):
    """Binding strength of the expression levels of Modelica 3.6, Appendix A.2.7, from
    `expression` (loosest) to `primary` (tightest). A subexpression is parenthesised when
    its own level is looser than the level its position in the grammar requires."""

    IF = 0  # expression: if-expression | simple_expression
    RANGE = 1  # simple_expression: logical_expression [":" ... [":" ...]]
    OR = 2  # logical_expression
    AND = 3  # logical_term
    NOT = 4  # logical_factor: [not] relation
    RELATION = 5  # relation: arithmetic_expression [rel_op arithmetic_expression]
    ARITH = 6  # arithmetic_expression: [add_op] term {add_op term}
    TERM = 7  # term: factor {mul_op factor}
    FACTOR = 8  # factor: primary [("^" | ".^") primary]
    PRIMARY = 9


_B = ast.BinaryOperator
_BINARY_LEVEL = {
    _B.OR: _Prec.OR, _B.AND: _Prec.AND,
    _B.LT: _Prec.RELATION, _B.LE: _Prec.RELATION, _B.GT: _Prec.RELATION,
    _B.GE: _Prec.RELATION, _B.EQ: _Prec.RELATION, _B.NE: _Prec.RELATION,
    _B.ADD: _Prec.ARITH, _B.SUB: _Prec.ARITH, _B.EADD: _Prec.ARITH, _B.ESUB: _Prec.ARITH,
    _B.MUL: _Prec.TERM, _B.DIV: _Prec.TERM, _B.EMUL: _Prec.TERM, _B.EDIV: _Prec.TERM,
    _B.POW: _Prec.FACTOR, _B.EPOW: _Prec.FACTOR,
}
# Levels whose grammar rule repeats (`x {op y}`) are left-associative; the relation and
# `^` rules take at most one operator, so both of their operands must be tighter.
_LEFT_ASSOCIATIVE = frozenset({_Prec.OR, _Prec.AND, _Prec.ARITH, _Prec.TERM})


def _expr(e: ast.Expr, need: _Prec) -> str:
    """`e` printed where the grammar requires level `need`, parenthesised if looser."""
    text, level = _expr_text(e)
    return f"({text})" if level < need else text


def _expr_text(e: ast.Expr) -> tuple[str, _Prec]:
    """The unparenthesised text of `e` and the level it binds at."""
    match e:
        case ast.BinaryOp(op=op, left=left, right=right):
            level = _BINARY_LEVEL[op]
            left_need = level if level in _LEFT_ASSOCIATIVE else _Prec(level + 1)
            text = f"{_expr(left, left_need)} {op.value} {_expr(right, _Prec(level + 1))}"
            return text, level
        case ast.UnaryOp(op=ast.UnaryOperator.NOT, operand=operand):
            return f"not {_expr(operand, _Prec.RELATION)}", _Prec.NOT
        case ast.UnaryOp(op=op, operand=operand):
            # A unary +/- starts an arithmetic expression and applies to the whole first
            # term (`-a*b` is `-(a*b)`), so its operand is a term and it binds at ARITH.
            return f"{op.value}{_expr(operand, _Prec.TERM)}", _Prec.ARITH
        case ast.IfExpr(branches=branches, else_value=else_value):
            if not branches:
                raise ValueError("an if-expression needs at least one branch")
            parts = [
                f"{'if' if i == 0 else 'elseif'} {print_expr(c)} then {print_expr(v)}"
                for i, (c, v) in enumerate(branches)
            ]
            return " ".join(parts) + f" else {print_expr(else_value)}", _Prec.IF
        case ast.Range(start=start, step=step, stop=stop):
            bounds = (start, stop) if step is None else (start, step, stop)
            return ":".join(_expr(b, _Prec.OR) for b in bounds), _Prec.RANGE
    return _primary(e), _Prec.PRIMARY


def _primary(e: ast.Expr) -> str:
    match e:
        case ast.IntegerLit(value=value):
            return str(value)
        case ast.RealLit(text=text):
            return text
        case ast.StringLit():
            return _string(e)
        case ast.BoolLit(value=value):
            return "true" if value else "false"
        case ast.End():
            return "end"
        case ast.ComponentRef():
            return _ref(e)
        case ast.Call(func=func):
            return _ref(func) + _call_args(e)
        case ast.ArrayConstructor(elements=elements, iterators=iterators):
            return "{" + _with_iterators(elements, iterators, "array comprehension") + "}"
        case ast.MatrixConstructor(rows=rows):
            return "[" + "; ".join(", ".join(map(print_expr, row)) for row in rows) + "]"
    raise TypeError(f"not an expression: {type(e).__name__}")


def _call_args(call: ast.Call) -> str:
    if call.iterators:
        if call.named:
            raise ValueError("a reduction call cannot have named arguments")
        return "(" + _with_iterators(call.args, call.iterators, "reduction") + ")"
    args = [_argument_expr(a) for a in call.args]
    args += [f"{n.name} = {_argument_expr(n.value)}" for n in call.named]
    return "(" + ", ".join(args) + ")"


def _argument_expr(e) -> str:
    """An argument of a call: an expression or a function partial application."""
    if isinstance(e, ast.FunctionPartial):
        named = ", ".join(f"{n.name} = {_argument_expr(n.value)}" for n in e.named)
        return f"function {e.func}({named})"
    return print_expr(e)


def _external(x: ast.ExternalClause) -> str:
    """`external "C" y = f(u)annotation(...);` with only the parts written."""
    words = ["external"]
    if x.language is not None:
        words.append(f'"{x.language}"')
    if x.function is not None:
        call = f"{x.function}({', '.join(map(print_expr, x.args or ()))})"
        words.append(call if x.output is None else f"{print_expr(x.output)} = {call}")
    if x.annotation is not None:
        words.append(_annotation(x.annotation))
    return " ".join(words) + ";"


def _with_iterators(
    elements: Sequence[ast.Expr], iterators: Sequence[ast.ForIndex], what: str
) -> str:
    """`a, b, c`, or `e for i in r, j in s` when there are iterators."""
    if not iterators:
        return ", ".join(map(print_expr, elements))
    if len(elements) != 1:
        raise ValueError(f"a {what} has exactly one expression, not {len(elements)}")
    return f"{print_expr(elements[0])} for {_for_indices(iterators)}"


def _for_indices(indices: Sequence[ast.ForIndex]) -> str:
    return ", ".join(map(_for_index, indices))


def _for_index(index: ast.ForIndex) -> str:
    return index.name if index.range is None else f"{index.name} in {print_expr(index.range)}"


def _subscripts(subs: Sequence[ast.Subscript]) -> str:
    if not subs:
        return ""
    return "[" + ", ".join(":" if isinstance(s, ast.Colon) else print_expr(s) for s in subs) + "]"


def _ref(ref: ast.ComponentRef) -> str:
    body = ".".join(p.name + _subscripts(p.subscripts) for p in ref.parts)
    return ("." if ref.is_global else "") + body


def _string(s: ast.StringLit) -> str:
    return f'"{s.raw}"'


def _output_list(targets: ast.OutputList) -> str:
    return "(" + ", ".join("" if t is None else _ref(t) for t in targets.targets) + ")"


# ---------------------------------------------------------------------------------------
# Descriptions, annotations, modifications. Helpers named `_..._suffix` return text that
# starts with a space, or the empty string.


def _strings_suffix(strings: Sequence[ast.StringLit]) -> str:
    return " " + " + ".join(map(_string, strings)) if strings else ""


def _description(d: ast.Description | None) -> str:
    """` "doc" + "more" annotation(...)`, or the empty string."""
    if d is None:
        return ""
    text = _strings_suffix(d.strings)
    if d.annotation is not None:
        text += " " + _annotation(d.annotation)
    return text


def _annotation(a: ast.Annotation) -> str:
    return "annotation" + _class_modification(a.modification)


def _class_modification(cm: ast.ClassModification | None) -> str:
    """`(arg, ...)`, or the empty string for None."""
    if cm is None:
        return ""
    return "(" + ", ".join(map(_argument, cm.arguments)) + ")"


def _modification(m: ast.Modification | None) -> str:
    """`(args) = expr`, `= expr`, `:= expr`, `= break`: the text right after a name."""
    if m is None:
        return ""
    text = _class_modification(m.class_modification)
    if m.is_break:
        value = "break"
    elif m.binding is not None:
        value = print_expr(m.binding)
    else:
        return text
    return text + (" := " if m.assign else " = ") + value


def _argument(arg: ast.Argument) -> str:
    match arg:
        case ast.ElementModification():
            words = _flags(each=arg.each, final=arg.final)
            body = str(arg.name) + _modification(arg.modification)
            return " ".join([*words, body]) + _strings_suffix(arg.description)
        case ast.ElementRedeclaration():
            return _redeclaration(arg)
    raise TypeError(f"not a modification argument: {type(arg).__name__}")


def _redeclaration(r: ast.ElementRedeclaration) -> str:
    """`redeclare each final replaceable <element> constrainedby ...` (Modelica 3.6,
    A.2.5: element_redeclaration and element_replaceable)."""
    if not (r.redeclare or r.replaceable):
        raise ValueError("an element redeclaration must be `redeclare` or `replaceable`")
    if r.constraining is not None and not r.replaceable:
        raise ValueError("a constraining clause needs `replaceable`")
    words = _flags(redeclare=r.redeclare, each=r.each, final=r.final, replaceable=r.replaceable)
    match r.element:
        case ast.ComponentClause() as cc:
            if len(cc.components) != 1 or cc.type_subscripts:
                raise ValueError("a redeclared component has one declaration, no type subscripts")
            if cc.prefixes != ast.ElementPrefixes() or cc.constraining is not None:
                raise ValueError("prefixes of a redeclaration belong on ElementRedeclaration")
            body = _component_clause(cc)
        case ast.ClassDef() as cd:
            if isinstance(cd.specifier, ast.LongClassSpecifier):
                raise ValueError("a redeclared class must have a short class specifier")
            if cd.prefixes != ast.ElementPrefixes() or cd.constraining is not None:
                raise ValueError("prefixes of a redeclaration belong on ElementRedeclaration")
            body = _class_lines(cd, 0, outer_prefixes=False)[0]
        case other:
            raise TypeError(f"cannot redeclare a {type(other).__name__}")
    return " ".join([*words, body]) + _constraining(r.constraining)


def _constraining(c: ast.ConstrainingClause | None) -> str:
    """` constrainedby Name(mod) "doc"`, or the empty string."""
    if c is None:
        return ""
    mod = _class_modification(c.modification)
    return f" constrainedby {c.name}{mod}{_description(c.description)}"


def _flags(**flags: bool) -> list[str]:
    """The keywords whose flag is set, in the order given."""
    return [word for word, on in flags.items() if on]


def _element_prefix_words(p: ast.ElementPrefixes) -> list[str]:
    return _flags(redeclare=p.redeclare, final=p.final, inner=p.inner, outer=p.outer,
                  replaceable=p.replaceable)


# ---------------------------------------------------------------------------------------
# Elements and classes. Helpers named `_..._lines` return lines already indented.


def _element_lines(el: ast.Element, indent: int) -> list[str]:
    pad = _INDENT * indent
    match el:
        case ast.ImportClause():
            return [f"{pad}import {_import_body(el)}{_description(el.description)};"]
        case ast.ExtendsClause(name=name, modification=mod, annotation=ann):
            text = f"extends {name}{_class_modification(mod)}"
            text += "" if ann is None else " " + _annotation(ann)
            return [f"{pad}{text};"]
        case ast.ComponentClause():
            words = _element_prefix_words(el.prefixes)
            text = " ".join([*words, _component_clause(el)]) + _constraining(el.constraining)
            return [f"{pad}{text};"]
        case ast.ClassDef():
            lines = _class_lines(el, indent)
            lines[-1] += ";"
            return lines
    raise TypeError(f"not an element: {type(el).__name__}")


def _import_body(imp: ast.ImportClause) -> str:
    name = str(imp.name)
    match imp.kind:
        case ast.ImportKind.QUALIFIED:
            return name
        case ast.ImportKind.RENAMING:
            if imp.alias is None:
                raise ValueError("a renaming import needs an alias")
            return f"{imp.alias} = {name}"
        case ast.ImportKind.UNQUALIFIED:
            return name + ".*"
        case ast.ImportKind.MULTIPLE:
            return name + ".{" + ", ".join(imp.names) + "}"
    raise TypeError(f"unknown import kind {imp.kind!r}")


def _component_clause(cc: ast.ComponentClause) -> str:
    """`flow parameter input Type[3] a, b = 1` (no element prefixes, no `;`)."""
    tp = cc.type_prefix
    words = [w.value for w in (tp.connector, tp.variability, tp.causality) if w.value]
    words.append(str(cc.type_name) + _subscripts(cc.type_subscripts))
    return " ".join(words) + " " + ", ".join(map(_component_decl, cc.components))


def _component_decl(decl: ast.ComponentDecl) -> str:
    text = decl.name + _subscripts(decl.subscripts) + _modification(decl.modification)
    if decl.condition is not None:
        text += " if " + print_expr(decl.condition)
    return text + _description(decl.description)


def _class_lines(cd: ast.ClassDef, indent: int, *, outer_prefixes: bool = True) -> list[str]:
    """The lines of a class definition, without the final `;`. `outer_prefixes` False
    leaves out the element prefixes and `encapsulated` (for a short class definition
    inside a redeclaration)."""
    pad = _INDENT * indent
    words = _element_prefix_words(cd.prefixes) if outer_prefixes else []
    words += _flags(encapsulated=cd.encapsulated and outer_prefixes, partial=cd.partial)
    if cd.purity is not ast.FunctionPurity.DEFAULT:
        words.append(cd.purity.value)
    words.append(cd.restriction.value)
    head = pad + " ".join(words) + " "
    spec = cd.specifier
    match spec:
        case ast.LongClassSpecifier():
            lines = _long_class_lines(cd.name, spec, head, indent)
        case ast.ShortClassSpecifier():
            lines = [head + _short_class_body(cd.name, spec)]
        case ast.EnumerationSpecifier():
            lines = [head + _enumeration_body(cd.name, spec)]
        case other:
            raise TypeError(f"not a class specifier: {type(other).__name__}")
    lines[-1] += _constraining(cd.constraining)
    return lines


def _long_class_lines(
    name: str, spec: ast.LongClassSpecifier, head: str, indent: int
) -> list[str]:
    mod = _class_modification(spec.extends_modification)
    head += f"extends {name}{mod}" if spec.is_extends else name
    lines = [head + _strings_suffix(spec.description)]
    for i, section in enumerate(spec.sections):
        lines += _section_lines(section, indent, first=i == 0)
    if spec.external is not None:
        lines.append(f"{_INDENT * indent}{_external(spec.external)}")
    if spec.annotation is not None:
        lines.append(f"{_INDENT * (indent + 1)}{_annotation(spec.annotation)};")
    lines.append(f"{_INDENT * indent}end {spec.end_name or name}")
    return lines


def _short_class_body(name: str, spec: ast.ShortClassSpecifier) -> str:
    """`Name = input Type[3](mod) "doc"` (Modelica 3.6, A.2.2 short_class_specifier)."""
    words = [spec.causality.value] if spec.causality.value else []
    words.append(str(spec.type_name) + _subscripts(spec.subscripts))
    words[-1] += _class_modification(spec.modification)
    return f"{name} = " + " ".join(words) + _description(spec.description)


def _enumeration_body(name: str, spec: ast.EnumerationSpecifier) -> str:
    if spec.unspecified:
        if spec.literals:
            raise ValueError("an `enumeration(:)` has no literals")
        inner = ":"
    else:
        inner = ", ".join(map(_enum_literal, spec.literals))
    return f"{name} = enumeration({inner}){_description(spec.description)}"


def _enum_literal(lit: ast.EnumLiteral) -> str:
    return lit.name + _description(lit.description)


def _section_lines(section: ast.Section, indent: int, *, first: bool) -> list[str]:
    """A section: its keyword line at `indent` (none for the implicit public section that
    opens a composition), then its contents one level deeper."""
    pad = _INDENT * indent
    match section:
        case ast.ElementSection(visibility=visibility, elements=elements):
            implicit = first and visibility is ast.Visibility.PUBLIC
            lines = [] if implicit else [pad + visibility.value]
            for el in elements:
                lines += _element_lines(el, indent + 1)
            return lines
        case ast.EquationSection(equations=equations, initial=initial):
            lines = [pad + ("initial equation" if initial else "equation")]
            for eq in equations:
                lines += _equation_lines(eq, indent + 1)
            return lines
        case ast.AlgorithmSection(statements=statements, initial=initial):
            lines = [pad + ("initial algorithm" if initial else "algorithm")]
            for st in statements:
                lines += _statement_lines(st, indent + 1)
            return lines
    raise TypeError(f"not a section: {type(section).__name__}")


# ---------------------------------------------------------------------------------------
# Equations and statements


def _equation_lines(eq: ast.Equation, indent: int) -> list[str]:
    pad = _INDENT * indent
    match eq:
        case ast.SimpleEquation(lhs=ast.OutputList() as outs, rhs=rhs, description=d):
            return [f"{pad}{_output_list(outs)} = {print_expr(rhs)}{_description(d)};"]
        case ast.SimpleEquation(lhs=lhs, rhs=rhs, description=d):
            # The left side is a simple_expression: an if-expression there needs parentheses.
            return [f"{pad}{_expr(lhs, _Prec.RANGE)} = {print_expr(rhs)}{_description(d)};"]
        case ast.CallEquation(call=call, description=d):
            return [f"{pad}{print_expr(call)}{_description(d)};"]
        case ast.ConnectEquation(a=a, b=b, description=d):
            return [f"{pad}connect({_ref(a)}, {_ref(b)}){_description(d)};"]
        case ast.IfEquation(branches=branches, else_body=else_body, description=d):
            return _conditional_lines("if", "elseif", branches, else_body, d, indent,
                                      _equation_lines)
        case ast.WhenEquation(branches=branches, description=d):
            return _conditional_lines("when", "elsewhen", branches, (), d, indent,
                                      _equation_lines)
        case ast.ForEquation(indices=indices, body=body, description=d):
            return _loop_lines(f"for {_for_indices(indices)}", "for", body, d, indent,
                               _equation_lines)
    raise TypeError(f"not an equation: {type(eq).__name__}")


def _statement_lines(st: ast.Statement, indent: int) -> list[str]:
    pad = _INDENT * indent
    match st:
        case ast.Assignment(target=target, value=value, description=d):
            return [f"{pad}{_ref(target)} := {print_expr(value)}{_description(d)};"]
        case ast.TupleAssignment(targets=targets, value=value, description=d):
            return [f"{pad}{_output_list(targets)} := {print_expr(value)}{_description(d)};"]
        case ast.CallStatement(call=call, description=d):
            return [f"{pad}{print_expr(call)}{_description(d)};"]
        case ast.BreakStatement(description=d):
            return [f"{pad}break{_description(d)};"]
        case ast.ReturnStatement(description=d):
            return [f"{pad}return{_description(d)};"]
        case ast.IfStatement(branches=branches, else_body=else_body, description=d):
            return _conditional_lines("if", "elseif", branches, else_body, d, indent,
                                      _statement_lines)
        case ast.WhenStatement(branches=branches, description=d):
            return _conditional_lines("when", "elsewhen", branches, (), d, indent,
                                      _statement_lines)
        case ast.ForStatement(indices=indices, body=body, description=d):
            return _loop_lines(f"for {_for_indices(indices)}", "for", body, d, indent,
                               _statement_lines)
        case ast.WhileStatement(condition=condition, body=body, description=d):
            return _loop_lines(f"while {print_expr(condition)}", "while", body, d, indent,
                               _statement_lines)
    raise TypeError(f"not a statement: {type(st).__name__}")


def _conditional_lines(
    keyword: str,
    next_keyword: str,
    branches: Sequence[tuple[ast.Expr, Sequence[_T]]],
    else_body: Sequence[_T],
    description: ast.Description | None,
    indent: int,
    item_lines: Callable[[_T, int], list[str]],
) -> list[str]:
    """`if c then ... elseif c2 then ... else ... end if "doc";` and the `when` form."""
    if not branches:
        raise ValueError(f"an {keyword} clause needs at least one branch")
    pad = _INDENT * indent
    lines: list[str] = []
    for i, (condition, body) in enumerate(branches):
        lines.append(f"{pad}{keyword if i == 0 else next_keyword} {print_expr(condition)} then")
        for item in body:
            lines += item_lines(item, indent + 1)
    if else_body:
        lines.append(pad + "else")
        for item in else_body:
            lines += item_lines(item, indent + 1)
    lines.append(f"{pad}end {keyword}{_description(description)};")
    return lines


def _loop_lines(
    head: str,
    keyword: str,
    body: Sequence[_T],
    description: ast.Description | None,
    indent: int,
    item_lines: Callable[[_T, int], list[str]],
) -> list[str]:
    """`for i in 1:n loop ... end for;` and `while c loop ... end while;`."""
    pad = _INDENT * indent
    lines = [f"{pad}{head} loop"]
    for item in body:
        lines += item_lines(item, indent + 1)
    lines.append(f"{pad}end {keyword}{_description(description)};")
    return lines
