"""The predefined classes and the built-in functions and operators of Modelica (spec 4.9
predefined types, 3.7 built-in operators, 10.3 array functions): one table, read by every
stage.

Consumes nothing; produces the predefined scalar types with their attributes, the
predefined enumerations (`StateSelect`, `AssertionLevel`) and `BUILTINS`, one `Builtin`
record per function or operator: its arity, what kind of thing it is, whether it applies
element-wise, whether its value depends on the simulation (and so cannot be evaluated at
translation), whether it makes events, its value on literal arguments and its CasADi
form. The front end lowers calls by the kind, folds literal calls with `fold` and refuses
at flattening what the back end cannot run; the back end builds `casadi` or, for the
operators that need the simulation context (`der`, `pre`, `initial`, ...), its own
form. Adding a built-in is adding one record here (and, for an array function, its
expansion in `frontend/calls.py`); tests/e2e/test_builtins.py simulates every entry.

The CasADi forms take the `casadi` module as their first argument, so that this table
(imported by the front end, which never needs CasADi) does not import it.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass

from .ir import BaseType, Binary, Call, Unary

# ---------------------------------------------------------------------------------------
# Predefined types and enumerations


@dataclass(frozen=True, slots=True)
class BuiltinType:
    """A predefined scalar type: Real, Integer, Boolean or String."""

    name: str
    base: BaseType
    attributes: tuple[str, ...]


_REAL_ATTRS = ("quantity", "unit", "displayUnit", "min", "max", "start", "fixed", "nominal",
               "unbounded", "stateSelect")
_INT_ATTRS = ("quantity", "min", "max", "start", "fixed")
_BOOL_ATTRS = ("quantity", "start", "fixed")
_STRING_ATTRS = ("quantity", "start", "fixed")

BUILTIN_TYPES = {
    "Real": BuiltinType("Real", BaseType.REAL, _REAL_ATTRS),
    "Integer": BuiltinType("Integer", BaseType.INTEGER, _INT_ATTRS),
    "Boolean": BuiltinType("Boolean", BaseType.BOOLEAN, _BOOL_ATTRS),
    "String": BuiltinType("String", BaseType.STRING, _STRING_ATTRS),
}


@dataclass(frozen=True, slots=True)
class EnumerationType:
    """An enumeration type: predefined (StateSelect) or declared with `enumeration(...)`."""

    name: str  # full class name
    literals: tuple[str, ...]

    def index(self, literal: str) -> int | None:
        try:
            return self.literals.index(literal) + 1
        except ValueError:
            return None


ENUM_ATTRS = ("quantity", "min", "max", "start", "fixed")

BUILTIN_ENUMS = {
    "StateSelect": EnumerationType("StateSelect",
                                   ("never", "avoid", "default", "prefer", "always")),
    "AssertionLevel": EnumerationType("AssertionLevel", ("warning", "error")),
}


# ---------------------------------------------------------------------------------------
# Built-in functions and operators


class Kind(enum.Enum):
    """How a built-in is treated while flattening."""

    MATH = "math"            # a scalar function (element-wise on arrays); stays a call
    OPERATOR = "operator"    # der, pre, noEvent, ...: stays a call, built with the context
    EXPANDED = "expanded"    # stays a call; the back end builds its `expand`ed form
    ARRAY = "array"          # an array function, evaluated while flattening (the flat
    #                          model is scalar): size, fill, sum, cat, ...
    CONVERSION = "conversion"  # Integer(enum), String(x)
    STATEMENT = "statement"  # assert, terminate, reinit: equations or statements only


@dataclass(frozen=True, slots=True)
class Builtin:
    """One built-in function or operator (see the module docstring)."""

    name: str
    min_args: int
    max_args: int | None  # None: any number
    kind: Kind
    spec: str  # the section of the Modelica specification that defines it
    elementwise: bool = False  # applied to each element of array arguments (spec 10.6.12)
    dynamic: bool = False  # its value depends on the simulation (time, pre-values, events)
    events: bool = False  # makes events where it is discontinuous, unless in noEvent
    fold: Callable[..., object] | None = None  # the value on literal (Python) arguments
    # (casadi, *SX arguments) -> SX; an event-generating one also takes `hold`, which the
    # back end passes where events are made: hold(kind, u) is the value of floor(u),
    # ceil(u) or trunc(u) (kind "floor", "ceil", "trunc") held constant between events
    casadi: Callable[..., object] | None = None
    expand: Callable[..., object] | None = None  # (*flat arguments) -> an equivalent flat
    #                                              expression of other built-ins
    runs: bool = True  # False: outside the subset; refused when flattening
    params: tuple[str, ...] = ()  # the names of the arguments, for a call with named ones
    defaults: tuple[object, ...] = ()  # their default values (None: required), by position

    def arity_text(self) -> str:
        lo, hi = self.min_args, self.max_args
        return f"{lo}" if lo == hi else (f"{lo} to {hi}" if hi is not None else f"at least {lo}")


def _un(op_name: str):
    """The CasADi form of a unary operation `casadi.OP_<op_name>` (built with SX.unary,
    about 10x cheaper than operator overloading: notes/casadi-3.8.md)."""
    def build(ca, x):
        return ca.SX.unary(getattr(ca, op_name), x)
    return build


def _bin(op_name: str):
    def build(ca, x, y):
        return ca.SX.binary(getattr(ca, op_name), x, y)
    return build


def _float_floor(x):
    return float(math.floor(x)) if isinstance(x, float) else x


def _float_ceil(x):
    return float(math.ceil(x)) if isinstance(x, float) else x


def _integer(x):
    if isinstance(x, float) and not math.isfinite(x):
        raise ValueError("integer() of a non-finite value")
    r = math.floor(x)
    if not -2**63 <= r < 2**63:
        raise OverflowError("integer() out of the range of Integer")
    return r


def _div(x, y):
    r = math.trunc(x / y)
    return r if isinstance(x, int) and isinstance(y, int) else float(r)


def _mod(x, y):
    if y == 0:
        raise ZeroDivisionError("mod(x, 0)")
    return x - math.floor(x / y) * y


def _rem(x, y):
    if y == 0:
        raise ZeroDivisionError("rem(x, 0)")
    return x - math.trunc(x / y) * y


def _step(ca, kind: str, u, hold):
    """floor/ceil/trunc of u: held between events (`hold`), or the continuous operation."""
    if hold is not None:
        return hold(kind, u)
    if kind == "floor":
        return ca.floor(u)
    if kind == "ceil":
        return ca.ceil(u)
    return ca.sign(u) * ca.floor(ca.fabs(u))


def _ca_floor(ca, x, hold=None):
    return _step(ca, "floor", x, hold)


def _ca_ceil(ca, x, hold=None):
    return _step(ca, "ceil", x, hold)


def _ca_log10(ca, x):
    return ca.SX.binary(ca.OP_DIV, ca.SX.unary(ca.OP_LOG, x), ca.SX(math.log(10.0)))


def _ca_mod(ca, x, y, hold=None):
    return x - _step(ca, "floor", x / y, hold) * y


def _ca_rem(ca, x, y, hold=None):
    return x - _step(ca, "trunc", x / y, hold) * y


def _ca_div(ca, x, y, hold=None):
    return _step(ca, "trunc", x / y, hold)


def step_value(kind: str, u: float) -> float:
    """floor, ceil or trunc of a number (the value a held step takes at an event); NaN
    and infinities stay what they are (the run reports them, R710)."""
    if not math.isfinite(u):
        return float(u)
    return float(math.floor(u) if kind == "floor" else math.ceil(u) if kind == "ceil"
                 else math.trunc(u))


def step_bounds(kind: str, k: float) -> tuple[float, float]:
    """The interval of u on which the step `kind` keeps the value k: [lo, hi) for floor,
    (lo, hi] for ceil, and for trunc [k, k+1) above zero, (k-1, k] below, (-1, 1) at 0."""
    if kind == "floor":
        return k, k + 1.0
    if kind == "ceil":
        return k - 1.0, k
    if k > 0:
        return k, k + 1.0
    if k < 0:
        return k - 1.0, k
    return -1.0, 1.0


def _ca_semilinear(ca, x, k_pos, k_neg):
    return ca.if_else(x >= 0, k_pos * x, k_neg * x)


def _semilinear(x, k_pos, k_neg):
    return k_pos * x if x >= 0 else k_neg * x


def _sign(x):
    return (x > 0) - (x < 0)


def _math(name, fold, casadi, spec="3.7.3", *, n=1, events=False):
    return Builtin(name, n, n, Kind.MATH, spec, elementwise=True, events=events, fold=fold,
                   casadi=casadi)


def _operator(name, lo, hi, spec, **kw):
    return Builtin(name, lo, hi, Kind.OPERATOR, spec, **kw)


def _array(name, lo, hi):
    return Builtin(name, lo, hi, Kind.ARRAY, "10.3")


def _edge(b):
    return Binary("and", b, Unary("not", Call("pre", (b,))))


def _change(v):
    return Binary("<>", v, Call("pre", (v,)))


_ENTRIES = (
    # elementary mathematical functions (3.7.3): continuous, no events
    _math("sin", math.sin, _un("OP_SIN")),
    _math("cos", math.cos, _un("OP_COS")),
    _math("tan", math.tan, _un("OP_TAN")),
    _math("asin", math.asin, _un("OP_ASIN")),
    _math("acos", math.acos, _un("OP_ACOS")),
    _math("atan", math.atan, _un("OP_ATAN")),
    _math("atan2", math.atan2, _bin("OP_ATAN2"), n=2),
    _math("sinh", math.sinh, _un("OP_SINH")),
    _math("cosh", math.cosh, _un("OP_COSH")),
    _math("tanh", math.tanh, _un("OP_TANH")),
    _math("exp", math.exp, _un("OP_EXP")),
    _math("log", math.log, _un("OP_LOG")),
    _math("log10", math.log10, _ca_log10),
    # numeric functions (3.7.1): abs and sign are defined through noEvent (no events)
    _math("sqrt", math.sqrt, _un("OP_SQRT"), "3.7.1"),
    _math("abs", abs, _un("OP_FABS"), "3.7.1"),
    _math("sign", _sign, _un("OP_SIGN"), "3.7.1"),
    Builtin("min", 1, 2, Kind.MATH, "3.7.1", elementwise=True, fold=min, casadi=_bin("OP_FMIN")),
    Builtin("max", 1, 2, Kind.MATH, "3.7.1", elementwise=True, fold=max, casadi=_bin("OP_FMAX")),
    # event-triggering functions (3.7.2): piecewise constant or discontinuous
    _math("floor", _float_floor, _ca_floor, "3.7.2", events=True),
    _math("ceil", _float_ceil, _ca_ceil, "3.7.2", events=True),
    _math("integer", _integer, _ca_floor, "3.7.2", events=True),
    _math("div", _div, _ca_div, "3.7.2", n=2, events=True),
    _math("mod", _mod, _ca_mod, "3.7.2", n=2, events=True),
    _math("rem", _rem, _ca_rem, "3.7.2", n=2, events=True),
    Builtin("semiLinear", 3, 3, Kind.MATH, "3.7.4", fold=_semilinear, casadi=_ca_semilinear),
    # derivative and special-purpose operators (3.7.4, 3.7.5)
    _operator("der", 1, 1, "3.7.4", elementwise=True, dynamic=True),
    _operator("pre", 1, 1, "3.7.5", elementwise=True, dynamic=True),
    Builtin("edge", 1, 1, Kind.EXPANDED, "3.7.5", elementwise=True, dynamic=True,
            expand=_edge),
    Builtin("change", 1, 1, Kind.EXPANDED, "3.7.5", elementwise=True, dynamic=True,
            expand=_change),
    _operator("initial", 0, 0, "3.7.5", dynamic=True),
    _operator("terminal", 0, 0, "3.7.5", dynamic=True),
    _operator("noEvent", 1, 1, "3.7.5", elementwise=True),
    _operator("smooth", 2, 2, "3.7.5"),
    _operator("homotopy", 2, 2, "3.7.4", params=("actual", "simplified"),
              defaults=(None, None)),
    Builtin("getInstanceName", 0, 0, Kind.CONVERSION, "3.7.4"),  # a String, while flattening
    _operator("sample", 2, 2, "3.7.5", dynamic=True),  # flat.sampling
    _operator("delay", 2, 3, "3.7.4", dynamic=True, runs=False),
    # answered from the connect equations once they are all known (frontend.connections)
    _operator("cardinality", 1, 1, "3.7.4"),
    _operator("inStream", 1, 1, "15.2", elementwise=True, runs=False),
    _operator("actualStream", 1, 1, "15.3", elementwise=True, runs=False),
    Builtin("reinit", 2, 2, Kind.STATEMENT, "8.3.6"),
    Builtin("assert", 2, 3, Kind.STATEMENT, "8.3.7"),
    Builtin("terminate", 1, 1, Kind.STATEMENT, "8.3.8"),
    # type conversion (3.7.1, 4.9.5)
    Builtin("Integer", 1, 1, Kind.CONVERSION, "3.7.1"),
    Builtin("String", 1, 4, Kind.CONVERSION, "3.7.1", fold=str,
            params=("x", "significantDigits", "minimumLength", "leftJustified"),
            defaults=(None, 6, 0, True)),
    # array functions (10.3), evaluated while flattening
    _array("size", 1, 2), _array("ndims", 1, 1), _array("sum", 1, 1),
    _array("product", 1, 1), _array("fill", 2, None), _array("zeros", 1, None),
    _array("ones", 1, None), _array("identity", 1, 1), _array("linspace", 3, 3),
    _array("cat", 2, None), _array("transpose", 1, 1), _array("cross", 2, 2),
    _array("scalar", 1, 1), _array("vector", 1, 1), _array("matrix", 1, 1),
    _array("diagonal", 1, 1), _array("outerProduct", 2, 2), _array("skew", 1, 1),
    _array("symmetric", 1, 1), _array("array", 1, None),
)

BUILTINS: dict[str, Builtin] = {b.name: b for b in _ENTRIES}

# reductions that take an iterator, `sum(x[i] for i in 1:n)` (spec 10.3.4.1)
REDUCTIONS = frozenset({"sum", "product", "min", "max"})


def fold_builtin(name: str, args: list):
    """The value of the built-in `name` on literal Python arguments, or None when it has
    no such value (not foldable, a dynamic operator, or arguments outside its domain)."""
    b = BUILTINS.get(name)
    if b is None or b.fold is None or b.dynamic:
        return None
    if not b.min_args <= len(args) <= (b.max_args if b.max_args is not None else len(args)):
        return None
    if name in ("min", "max") and len(args) != 2:
        return None  # min(v) of an array is a reduction, folded by the front end
    try:
        value = b.fold(*args)
    except (ValueError, ZeroDivisionError, OverflowError, TypeError):
        return None
    if isinstance(value, float) and not math.isfinite(value):
        return None  # an overflow (exp(1000)) is left to run time, where it is reported
    return value


def is_dynamic(name: str) -> bool:
    """True for a built-in whose value depends on the simulation (time, pre-values)."""
    b = BUILTINS.get(name)
    return b is not None and b.dynamic
