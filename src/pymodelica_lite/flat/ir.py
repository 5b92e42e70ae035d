"""Flat IR: the `FlatModel` produced by flattening, consumed by structural analysis.

Data only. A flat model is a list of scalar variables with dotted instance names
(`mass.flange_a.s`, `m[2].v`), their attributes and bindings, and equations in residual
form `lhs - rhs = 0`, each with a typed origin and the span of the source construct that
produced it. Parameters keep their bindings as expressions (so they can be changed at
simulation time); only structural parameters (array sizes, for ranges, conditions of
conditional components and of parameter if-equations) were evaluated while flattening.

Expressions (`Expr`) are small frozen nodes with resolved names: `Var("mass.s")`,
`Call("der", (Var("mass.s"),))`, `Call("Modelica.Math.sin", ...)`. Arrays appear only as
`ArrayLit` arguments of function calls; equations are scalar. Expression nodes carry no
span (the equation they belong to does).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from ..diagnostics import Span


def _node(cls):
    return dataclass(frozen=True, slots=True)(cls)


# ---------------------------------------------------------------------------------------
# Expressions


@_node
class Lit:
    """A literal: float, int, bool or str."""

    value: float | int | bool | str


@_node
class EnumLit:
    """An enumeration literal, e.g. `StateSelect.prefer` (index is 1-based)."""

    type_name: str
    name: str
    index: int


@_node
class Var:
    """A reference to a flat variable, or to `time`."""

    name: str


@_node
class Unary:
    op: str  # '-', 'not'
    operand: Expr


@_node
class Binary:
    op: str  # + - * / ^ < <= > >= == <> and or
    left: Expr
    right: Expr


@_node
class IfExp:
    condition: Expr
    then: Expr
    else_: Expr


@_node
class Call:
    """A call of a built-in (`der`, `pre`, `sin`, `noEvent`, ...) or of a Modelica function
    by its full name (`Modelica.Math.sin`); `index` selects one output of a function with
    several outputs (1-based; 1 for the first) and `part` one element of an array output.
    A function with array arguments is called by the name of its specialization to the
    argument sizes, `P.f<v[3]>` (see frontend/functions.py)."""

    func: str
    args: tuple[Expr, ...]
    index: int = 1
    part: str = ""  # an element of an array output: "[2]", "[1,3]" ("" for a scalar)


@_node
class ArrayLit:
    """An array value passed to a function: `{1, 2, 3}`; nested for matrices."""

    elements: tuple[Expr, ...]


Expr = Lit | EnumLit | Var | Unary | Binary | IfExp | Call | ArrayLit

TIME = Var("time")


# ---------------------------------------------------------------------------------------
# Variables


class BaseType(enum.Enum):
    REAL = "Real"
    INTEGER = "Integer"
    BOOLEAN = "Boolean"
    STRING = "String"
    ENUMERATION = "enumeration"


class Variability(enum.Enum):
    CONSTANT = "constant"
    PARAMETER = "parameter"
    DISCRETE = "discrete"
    CONTINUOUS = "continuous"


class Causality(enum.Enum):
    NONE = ""
    INPUT = "input"
    OUTPUT = "output"


@_node
class FlatVar:
    """One scalar variable of the flat model."""

    name: str
    type: BaseType
    variability: Variability
    span: Span = field(compare=False, hash=False, repr=False)
    causality: Causality = Causality.NONE
    flow: bool = False
    stream: bool = False
    enum_type: str | None = None  # the enumeration's class name when type is ENUMERATION
    binding: Expr | None = None  # parameters and constants (other bindings become equations)
    attributes: tuple[tuple[str, Expr], ...] = ()  # start, fixed, min, max, nominal, unit, ...
    description: str = ""
    protected: bool = False
    declared_in: str = ""  # the class whose declaration produced this variable

    def attribute(self, name: str) -> Expr | None:
        for k, v in self.attributes:
            if k == name:
                return v
        return None


# ---------------------------------------------------------------------------------------
# Equations


class OriginKind(enum.Enum):
    DECLARED = "declared"  # written in an equation section
    BINDING = "binding"  # `Real x = e` of a non-parameter variable
    CONNECT_EQUALITY = "connect equality"  # potential variables of one connection set
    FLOW_SUM = "flow sum"  # the flow variables of one connection set sum to zero
    UNCONNECTED_FLOW = "unconnected flow"  # an unconnected flow variable is zero
    RECORD = "record equation"  # one field of an equation between records


@_node
class EquationOrigin:
    """Why an equation exists: its kind and a few words of detail (for messages)."""

    kind: OriginKind
    detail: str = ""  # e.g. the class it was declared in, or the bound variable
    connector: str = ""  # an unconnected flow's connector (its flat name)


@_node
class FlatEquation:
    """`lhs = rhs`, that is the residual `lhs - rhs = 0`."""

    lhs: Expr
    rhs: Expr
    origin: EquationOrigin
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatCallEquation:
    """`assert(...)`, `terminate(...)`, `reinit(x, e)` as an equation (no unknown)."""

    call: Call
    origin: EquationOrigin
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatIfEquation:
    """An if-equation whose conditions are not parameter expressions; every branch has
    the same number of equations (checked when flattening)."""

    branches: tuple[tuple[Expr, tuple[AnyEquation, ...]], ...]
    else_body: tuple[AnyEquation, ...]
    origin: EquationOrigin
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatWhenEquation:
    branches: tuple[tuple[Expr, tuple[AnyEquation, ...]], ...]
    origin: EquationOrigin
    span: Span = field(compare=False, hash=False, repr=False)


AnyEquation = FlatEquation | FlatCallEquation | FlatIfEquation | FlatWhenEquation


# ---------------------------------------------------------------------------------------
# Algorithms and functions


@_node
class FlatAssign:
    target: Expr  # Var, or Call("[]", ...) is never produced: targets are scalar names
    value: Expr
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatCallStatement:
    call: Call
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatIfStatement:
    branches: tuple[tuple[Expr, tuple[Statement, ...]], ...]
    else_body: tuple[Statement, ...]
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatForStatement:
    """A for-loop kept as a loop (function bodies are not unrolled)."""

    index: str
    range: Expr
    body: tuple[Statement, ...]
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatWhileStatement:
    condition: Expr
    body: tuple[Statement, ...]
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatWhenStatement:
    branches: tuple[tuple[Expr, tuple[Statement, ...]], ...]
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatBreak:
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FlatReturn:
    span: Span = field(compare=False, hash=False, repr=False)


Statement = (
    FlatAssign | FlatCallStatement | FlatIfStatement | FlatForStatement
    | FlatWhileStatement | FlatWhenStatement | FlatBreak | FlatReturn
)


@_node
class FlatAlgorithm:
    statements: tuple[Statement, ...]
    span: Span = field(compare=False, hash=False, repr=False)


@_node
class FunctionParam:
    """An input, output or protected variable of a function (possibly an array: `dims`)."""

    name: str
    type: BaseType
    dims: tuple[int | None, ...] = ()  # None for `:`
    default: Expr | None = None


class FunctionKind(enum.Enum):
    FUNCTION = "function"  # a Modelica function
    ALGORITHM = "algorithm"  # a model's algorithm section as a function (structure/algorithms.py)


@_node
class FlatFunction:
    """A Modelica function, by full name, kept as a call target (not inlined); or, with
    `kind` ALGORITHM, an algorithm section of the model made into one (its relations make
    events, and messages call it an algorithm section)."""

    name: str
    inputs: tuple[FunctionParam, ...]
    outputs: tuple[FunctionParam, ...]
    protected: tuple[FunctionParam, ...]
    algorithm: tuple[Statement, ...]
    span: Span = field(compare=False, hash=False, repr=False)
    kind: FunctionKind = FunctionKind.FUNCTION


# ---------------------------------------------------------------------------------------
# The model


@_node
class Experiment:
    """The `experiment` annotation of the top class (None where not given)."""

    start_time: float | None = None
    stop_time: float | None = None
    interval: float | None = None
    tolerance: float | None = None


@_node
class Reference:
    """The vendor annotation `__pml_reference(source = "...", name = value, ...)` of the
    top class: published values of its outputs to compare with (`pml compare`)."""

    source: str = ""
    values: tuple[tuple[str, float], ...] = ()


class PrimitiveKind(enum.Enum):
    """The graphical primitives of a `__pml_shape` annotation (coordinates in metres in
    the shape's frame). Line, Polygon, Rectangle and Ellipse are named and given as in
    Modelica's graphical annotations (spec 18.6); Water and Text are pml's."""

    LINE = "Line"
    POLYGON = "Polygon"
    RECTANGLE = "Rectangle"
    ELLIPSE = "Ellipse"
    WATER = "Water"  # a free surface at y = level across the whole view, filled below
    TEXT = "Text"


@_node
class ShapeAttribute:
    """One argument of a primitive: `points = {{0, 0}, {r[1], r[2]}}` is the shape (2, 2)
    and its four elements (row-major); a scalar has the shape ()."""

    name: str
    shape: tuple[int, ...]
    items: tuple[Expr, ...]


@_node
class ShapePrimitive:
    """One primitive; `repeat` = (iterator, count) for `{Line(...) for k in 1:n}`: the
    primitive is drawn for k = 1..count, the count evaluated from the result (so a drawing
    never makes a parameter structural); attributes then contain `Var(iterator)`."""

    kind: PrimitiveKind
    attributes: tuple[ShapeAttribute, ...]
    span: Span = field(compare=False, hash=False, repr=False, default=None)
    repeat: tuple[str, Expr] | None = None

    def attribute(self, name: str) -> ShapeAttribute | None:
        for a in self.attributes:
            if a.name == name:
                return a
        return None


@_node
class FlatShape:
    """The drawing of one component (the vendor annotation `__pml_shape(x = .., y = ..,
    phi = .., visible = .., graphics = {...})` of its class): the primitives, in the
    frame at (x, y) turned by phi (expressions of the component's variables, 0 where not
    given), drawn while `visible`; `class_name` is the component's class."""

    component: str
    class_name: str
    x: Expr
    y: Expr
    phi: Expr
    visible: Expr
    primitives: tuple[ShapePrimitive, ...]
    span: Span = field(compare=False, hash=False, repr=False, default=None)


@_node
class Drawing:
    """What `pml animate` draws: the shapes of the components, and the top class's
    `__pml_animation(followX = .., followY = .., trace = {...})` annotation: the view
    follows the point (followX, followY) where given, and the expressions of `trace` are
    plotted under the drawing against time (`trace_labels`: how each was written).
    `ignored`: the messages of the drawings that could not be used (F413), with their
    file:line:col, so that the animation can say why a component is missing."""

    shapes: tuple[FlatShape, ...] = ()
    follow_x: Expr | None = None
    follow_y: Expr | None = None
    traces: tuple[Expr, ...] = ()
    trace_labels: tuple[str, ...] = ()
    ignored: tuple[str, ...] = ()


@_node
class FlatModel:
    name: str
    variables: tuple[FlatVar, ...]
    equations: tuple[AnyEquation, ...]
    initial_equations: tuple[AnyEquation, ...] = ()
    algorithms: tuple[FlatAlgorithm, ...] = ()
    initial_algorithms: tuple[FlatAlgorithm, ...] = ()
    functions: tuple[FlatFunction, ...] = ()
    experiment: Experiment = Experiment()
    span: Span = field(compare=False, hash=False, repr=False, default=None)
    # inputs of components that have no binding (variable name, span of the component):
    # the balance check names them when equations are missing (spec 4.8)
    unbound_inputs: tuple[tuple[str, str, Span], ...] = field(compare=False, default=())
    # parameters evaluated while flattening (array sizes, ranges, conditions): a new value
    # for one of them needs a new flattening
    structural_parameters: tuple[str, ...] = ()
    reference: Reference | None = field(compare=False, default=None)
    drawing: Drawing = field(compare=False, default=Drawing())

    def variable(self, name: str) -> FlatVar | None:
        for v in self.variables:
            if v.name == name:
                return v
        return None


# ---------------------------------------------------------------------------------------
# Walking expressions


def subexpressions(e: Expr):
    """The direct operands of an expression node."""
    match e:
        case Unary(operand=a):
            return (a,)
        case Binary(left=a, right=b):
            return (a, b)
        case IfExp(condition=c, then=t, else_=f):
            return (c, t, f)
        case Call(args=args):
            return args
        case ArrayLit(elements=els):
            return els
    return ()


def variable_names(e: Expr) -> set[str]:
    """The names of every `Var` in `e` (iteratively: expressions can be deep)."""
    out: set[str] = set()
    stack = [e]
    while stack:
        x = stack.pop()
        if isinstance(x, Var):
            out.add(x.name)
        else:
            stack.extend(subexpressions(x))
    return out
