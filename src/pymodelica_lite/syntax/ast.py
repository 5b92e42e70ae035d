"""Syntax IR: one frozen dataclass per construct of the .nmo language (Modelica 3.6 subset).

Produced by `syntax.transformer` (through `syntax.parser.parse`), consumed by the printer
and by the front end. Data only: no lookup, no checks, no behaviour beyond small helpers.

Conventions
- Every node has `span: Span`. Spans are excluded from equality and hashing, so two ASTs
  compare equal when they have the same structure (the round-trip property
  `parse(print(parse(t))) == parse(t)` relies on this).
- Sequences are tuples. Optional parts are `None`; an absent list is `()`.
- Identifiers are kept as written (a quoted identifier keeps its quotes: `'x y'`).
- Literal text is kept as written where the value alone would lose information: real
  numbers keep their text (`1e-3`), strings keep their raw text between the quotes (escapes
  not decoded; `StringLit.value` decodes).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from ..diagnostics import Span


def _span():
    """A span field: required, but left out of equality, hashing and repr."""
    return field(compare=False, hash=False, repr=False)


def _node(cls):
    # no __slots__: unpickling slotted frozen dataclasses goes through a Python-level
    # __setstate__ per object, which made the parse cache slower than parsing
    return dataclass(frozen=True, kw_only=True)(cls)


# ---------------------------------------------------------------------------------------
# Names


@_node
class Name:
    """A class or package name as written: `Modelica.Units.SI`, `.Modelica.Constants.pi`."""

    parts: tuple[str, ...]
    is_global: bool = False
    span: Span = _span()

    def __str__(self) -> str:
        return ("." if self.is_global else "") + ".".join(self.parts)


@_node
class RefPart:
    """One dotted part of a component reference, with its subscripts: `x[i, 2:end]`."""

    name: str
    subscripts: tuple[Subscript, ...] = ()
    span: Span = _span()


@_node
class ComponentRef:
    """A component reference `a.b[1].c`; `is_global` for a leading dot (`.sin`)."""

    parts: tuple[RefPart, ...]
    is_global: bool = False
    span: Span = _span()

    @property
    def dotted(self) -> str:
        """The reference without subscripts, as a dotted string (for messages only)."""
        return ("." if self.is_global else "") + ".".join(p.name for p in self.parts)


# ---------------------------------------------------------------------------------------
# Expressions


@_node
class IntegerLit:
    value: int
    span: Span = _span()


@_node
class RealLit:
    """An unsigned real literal; `text` is the literal as written (`1.5e-3`)."""

    text: str
    span: Span = _span()

    @property
    def value(self) -> float:
        return float(self.text)


_ESCAPES = {
    "'": "'", '"': '"', "?": "?", "\\": "\\",
    "a": "\a", "b": "\b", "f": "\f", "n": "\n", "r": "\r", "t": "\t", "v": "\v",
}


@_node
class StringLit:
    """A string literal; `raw` is the text between the quotes, escapes not decoded."""

    raw: str
    span: Span = _span()

    @property
    def value(self) -> str:
        out: list[str] = []
        it = iter(self.raw)
        for ch in it:
            if ch == "\\":
                nxt = next(it, "")
                out.append(_ESCAPES.get(nxt, nxt))
            else:
                out.append(ch)
        return "".join(out)


@_node
class BoolLit:
    value: bool
    span: Span = _span()


@_node
class End:
    """`end` used as an expression inside subscripts: `x[end]`."""

    span: Span = _span()


@_node
class Colon:
    """`:` used as a subscript: `x[:, 1]`."""

    span: Span = _span()


class UnaryOperator(enum.Enum):
    NEG = "-"
    POS = "+"
    ENEG = ".-"
    EPOS = ".+"
    NOT = "not"


class BinaryOperator(enum.Enum):
    POW = "^"
    EPOW = ".^"
    MUL = "*"
    DIV = "/"
    EMUL = ".*"
    EDIV = "./"
    ADD = "+"
    SUB = "-"
    EADD = ".+"
    ESUB = ".-"
    LT = "<"
    LE = "<="
    GT = ">"
    GE = ">="
    EQ = "=="
    NE = "<>"
    AND = "and"
    OR = "or"


@_node
class UnaryOp:
    op: UnaryOperator
    operand: Expr
    span: Span = _span()


@_node
class BinaryOp:
    op: BinaryOperator
    left: Expr
    right: Expr
    span: Span = _span()


@_node
class IfExpr:
    """`if c1 then e1 elseif c2 then e2 else e3`; `branches` holds (condition, value) pairs."""

    branches: tuple[tuple[Expr, Expr], ...]
    else_value: Expr
    span: Span = _span()


@_node
class Range:
    """`start:stop` or `start:step:stop`."""

    start: Expr
    step: Expr | None
    stop: Expr
    span: Span = _span()


@_node
class ForIndex:
    """One iterator `i in 1:n` of a for-loop or comprehension; `range` None for `for i loop`."""

    name: str
    range: Expr | None
    span: Span = _span()


@_node
class NamedArg:
    name: str
    value: Expr
    span: Span = _span()


@_node
class Call:
    """A function call `f(a, b, n=c)`, or a reduction `sum(x[i] for i in 1:n)` (then
    `args` holds the one expression and `iterators` its indices). `der`, `initial`, `pure`
    and the other built-ins are ordinary calls whose `func` is a one-part reference."""

    func: ComponentRef
    args: tuple[Expr, ...] = ()
    named: tuple[NamedArg, ...] = ()
    iterators: tuple[ForIndex, ...] = ()
    span: Span = _span()


@_node
class FunctionPartial:
    """A function partial application `function f(p = 1)` (spec 12.4.2.1), only as an
    argument of a call: the function `f` with some of its inputs bound by name."""

    func: Name
    named: tuple[NamedArg, ...] = ()
    span: Span = _span()


@_node
class ArrayConstructor:
    """`{a, b, c}`, or a comprehension `{f(i) for i in 1:n}` (one element and iterators)."""

    elements: tuple[Expr, ...]
    iterators: tuple[ForIndex, ...] = ()
    span: Span = _span()


@_node
class MatrixConstructor:
    """`[a, b; c, d]`: rows of expressions."""

    rows: tuple[tuple[Expr, ...], ...]
    span: Span = _span()


@_node
class OutputList:
    """`(a, , b)` on the left of a tuple assignment; an empty slot is None."""

    targets: tuple[ComponentRef | None, ...]
    span: Span = _span()


Expr = (
    IntegerLit | RealLit | StringLit | BoolLit | End | ComponentRef | UnaryOp | BinaryOp
    | IfExpr | Range | Call | ArrayConstructor | MatrixConstructor
)
Subscript = Expr | Colon


# ---------------------------------------------------------------------------------------
# Descriptions, annotations, modifications


@_node
class Annotation:
    """`annotation(...)`: kept as a class modification (experiment, Documentation, ...)."""

    modification: ClassModification
    span: Span = _span()


@_node
class Description:
    """A description string (possibly `"a" + "b"`) and an optional annotation."""

    strings: tuple[StringLit, ...] = ()
    annotation: Annotation | None = None
    span: Span = _span()

    @property
    def text(self) -> str:
        return "".join(s.value for s in self.strings)


@_node
class ClassModification:
    """`( argument, ... )`."""

    arguments: tuple[Argument, ...]
    span: Span = _span()


@_node
class Modification:
    """What follows a declared name or a modified element: `(start=1) = 2`, `= 2`, `:= 2`.

    `binding` is the expression after `=`/`:=` (None if absent); `is_break` marks the
    `= break` form of modification expressions."""

    class_modification: ClassModification | None = None
    binding: Expr | None = None
    assign: bool = False
    is_break: bool = False
    span: Span = _span()


@_node
class ElementModification:
    """`each final x.start(fixed=true) = 1 "doc"` inside a class modification."""

    name: Name
    modification: Modification | None = None
    each: bool = False
    final: bool = False
    description: tuple[StringLit, ...] = ()
    span: Span = _span()


@_node
class ElementRedeclaration:
    """`redeclare each final replaceable Foo x constrainedby Bar(...)` (or a short class
    definition) inside a class modification. `redeclare` is False for a plain
    `replaceable` element inside a modification."""

    element: ComponentClause | ClassDef
    redeclare: bool = True
    each: bool = False
    final: bool = False
    replaceable: bool = False
    constraining: ConstrainingClause | None = None
    span: Span = _span()


Argument = ElementModification | ElementRedeclaration


@_node
class ConstrainingClause:
    """`constrainedby Name(mod)`."""

    name: Name
    modification: ClassModification | None = None
    description: Description | None = None
    span: Span = _span()


# ---------------------------------------------------------------------------------------
# Elements


class ImportKind(enum.Enum):
    QUALIFIED = "qualified"  # import A.B.C;
    RENAMING = "renaming"  # import D = A.B.C;
    UNQUALIFIED = "unqualified"  # import A.B.*;
    MULTIPLE = "multiple"  # import A.B.{C, D};


@_node
class ImportClause:
    kind: ImportKind
    name: Name
    alias: str | None = None
    names: tuple[str, ...] = ()
    description: Description | None = None
    span: Span = _span()


@_node
class ExtendsClause:
    name: Name
    modification: ClassModification | None = None
    annotation: Annotation | None = None
    span: Span = _span()


@_node
class ElementPrefixes:
    """The prefixes in front of an element: `redeclare final inner outer replaceable`."""

    redeclare: bool = False
    final: bool = False
    inner: bool = False
    outer: bool = False
    replaceable: bool = False


class Connector(enum.Enum):
    """The connector prefix of a component: flow, stream or neither."""

    NONE = ""
    FLOW = "flow"
    STREAM = "stream"


class Variability(enum.Enum):
    CONTINUOUS = ""
    DISCRETE = "discrete"
    PARAMETER = "parameter"
    CONSTANT = "constant"


class Causality(enum.Enum):
    NONE = ""
    INPUT = "input"
    OUTPUT = "output"


@_node
class TypePrefix:
    connector: Connector = Connector.NONE
    variability: Variability = Variability.CONTINUOUS
    causality: Causality = Causality.NONE


@_node
class ComponentDecl:
    """One declared name of a component clause: `x[3](start=1) = 2 if cond "doc" annotation(...)`."""

    name: str
    subscripts: tuple[Subscript, ...] = ()
    modification: Modification | None = None
    condition: Expr | None = None
    description: Description | None = None
    span: Span = _span()


@_node
class ComponentClause:
    """`parameter Real x = 1, y;`: prefixes, type, type subscripts, declarations."""

    type_name: Name
    components: tuple[ComponentDecl, ...]
    type_prefix: TypePrefix = TypePrefix()
    type_subscripts: tuple[Subscript, ...] = ()
    prefixes: ElementPrefixes = ElementPrefixes()
    constraining: ConstrainingClause | None = None
    span: Span = _span()


class Restriction(enum.Enum):
    CLASS = "class"
    MODEL = "model"
    RECORD = "record"
    OPERATOR_RECORD = "operator record"
    BLOCK = "block"
    CONNECTOR = "connector"
    EXPANDABLE_CONNECTOR = "expandable connector"
    TYPE = "type"
    PACKAGE = "package"
    FUNCTION = "function"
    OPERATOR_FUNCTION = "operator function"
    OPERATOR = "operator"


class FunctionPurity(enum.Enum):
    DEFAULT = ""
    PURE = "pure"
    IMPURE = "impure"


class Visibility(enum.Enum):
    PUBLIC = "public"
    PROTECTED = "protected"


@_node
class ElementSection:
    """A run of elements under one visibility. The first section of a composition is the
    implicit public one (possibly empty); later ones come from `public`/`protected`."""

    visibility: Visibility
    elements: tuple[Element, ...]
    span: Span = _span()


# ---------------------------------------------------------------------------------------
# Equations and statements


@_node
class SimpleEquation:
    """`lhs = rhs;`, or `(a, , b) = f(x);` with an OutputList on the left."""

    lhs: Expr | OutputList
    rhs: Expr
    description: Description | None = None
    span: Span = _span()


@_node
class CallEquation:
    """An equation that is a call: `assert(...)`, `terminate(...)`, `reinit(x, 0)`."""

    call: Call
    description: Description | None = None
    span: Span = _span()


@_node
class ConnectEquation:
    a: ComponentRef
    b: ComponentRef
    description: Description | None = None
    span: Span = _span()


@_node
class IfEquation:
    """`if c then ... elseif c2 then ... else ... end if;`: (condition, body) branches."""

    branches: tuple[tuple[Expr, tuple[Equation, ...]], ...]
    else_body: tuple[Equation, ...] = ()
    description: Description | None = None
    span: Span = _span()


@_node
class ForEquation:
    indices: tuple[ForIndex, ...]
    body: tuple[Equation, ...]
    description: Description | None = None
    span: Span = _span()


@_node
class WhenEquation:
    """`when c then ... elsewhen c2 then ... end when;`: (condition, body) branches."""

    branches: tuple[tuple[Expr, tuple[Equation, ...]], ...]
    description: Description | None = None
    span: Span = _span()


Equation = SimpleEquation | CallEquation | ConnectEquation | IfEquation | ForEquation | WhenEquation


@_node
class Assignment:
    target: ComponentRef
    value: Expr
    description: Description | None = None
    span: Span = _span()


@_node
class TupleAssignment:
    """`(a, , b) := f(x);`"""

    targets: OutputList
    value: Call
    description: Description | None = None
    span: Span = _span()


@_node
class CallStatement:
    call: Call
    description: Description | None = None
    span: Span = _span()


@_node
class IfStatement:
    branches: tuple[tuple[Expr, tuple[Statement, ...]], ...]
    else_body: tuple[Statement, ...] = ()
    description: Description | None = None
    span: Span = _span()


@_node
class ForStatement:
    indices: tuple[ForIndex, ...]
    body: tuple[Statement, ...]
    description: Description | None = None
    span: Span = _span()


@_node
class WhileStatement:
    condition: Expr
    body: tuple[Statement, ...]
    description: Description | None = None
    span: Span = _span()


@_node
class WhenStatement:
    branches: tuple[tuple[Expr, tuple[Statement, ...]], ...]
    description: Description | None = None
    span: Span = _span()


@_node
class BreakStatement:
    description: Description | None = None
    span: Span = _span()


@_node
class ReturnStatement:
    description: Description | None = None
    span: Span = _span()


Statement = (
    Assignment | TupleAssignment | CallStatement | IfStatement | ForStatement
    | WhileStatement | WhenStatement | BreakStatement | ReturnStatement
)


@_node
class EquationSection:
    equations: tuple[Equation, ...]
    initial: bool = False
    span: Span = _span()


@_node
class AlgorithmSection:
    statements: tuple[Statement, ...]
    initial: bool = False
    span: Span = _span()


Section = ElementSection | EquationSection | AlgorithmSection


# ---------------------------------------------------------------------------------------
# Classes


@_node
class ExternalClause:
    """A function's `external "C" y = f(u1, u2) annotation(...);` (spec 12.9). Every part
    is optional: `language` None means the spec's default "C"; `function` None means the
    external function has the Modelica function's name and arguments (spec 12.9.2)."""

    language: str | None = None
    function: str | None = None
    output: ComponentRef | None = None
    args: tuple[Expr, ...] | None = None
    annotation: Annotation | None = None
    span: Span = _span()


@_node
class LongClassSpecifier:
    """`Name "doc" <sections> annotation(...); end Name`; with `extends_modification` set
    (possibly empty) for the `model extends Name(mod) ... end Name` form."""

    sections: tuple[Section, ...]
    description: tuple[StringLit, ...] = ()
    annotation: Annotation | None = None
    is_extends: bool = False
    extends_modification: ClassModification | None = None
    external: ExternalClause | None = None
    end_name: str = ""
    end_span: Span = _span()
    span: Span = _span()

    @property
    def elements(self) -> tuple[Element, ...]:
        """Every element of every element section, in order."""
        return tuple(e for s in self.sections if isinstance(s, ElementSection) for e in s.elements)


@_node
class ShortClassSpecifier:
    """`= input Name[3](mod) "doc" annotation(...)`."""

    type_name: Name
    causality: Causality = Causality.NONE
    subscripts: tuple[Subscript, ...] = ()
    modification: ClassModification | None = None
    description: Description | None = None
    span: Span = _span()


@_node
class EnumLiteral:
    name: str
    description: Description | None = None
    span: Span = _span()


@_node
class EnumerationSpecifier:
    """`= enumeration(a "doc", b)`, or `enumeration(:)` (`unspecified` True)."""

    literals: tuple[EnumLiteral, ...] = ()
    unspecified: bool = False
    description: Description | None = None
    span: Span = _span()


ClassSpecifier = LongClassSpecifier | ShortClassSpecifier | EnumerationSpecifier


@_node
class ClassDef:
    """A class definition, at top level of a file or as an element of another class."""

    name: str
    restriction: Restriction
    specifier: ClassSpecifier
    partial: bool = False
    encapsulated: bool = False
    purity: FunctionPurity = FunctionPurity.DEFAULT
    prefixes: ElementPrefixes = ElementPrefixes()
    constraining: ConstrainingClause | None = None
    name_span: Span = _span()
    span: Span = _span()


Element = ImportClause | ExtendsClause | ComponentClause | ClassDef


@_node
class StoredDefinition:
    """One source file: an optional `within` (Name(parts=()) for `within;`) and classes."""

    classes: tuple[ClassDef, ...]
    within: Name | None = None
    file: str = ""
    span: Span = _span()
