"""The predefined classes and functions of Modelica (spec 4.9 predefined types, 3.7
built-in operators and functions) as the front end sees them.

Consumes nothing; produces the tables that lookup falls back to after the library:
the four predefined scalar types with their attributes, the predefined enumerations
(`StateSelect`, `AssertionLevel`, `Init`-free subset), and the names of the built-in
functions and operators, which stay calls in the flat model.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..flat.ir import BaseType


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
    "StateSelect": EnumerationType("StateSelect", ("never", "avoid", "default", "prefer", "always")),
    "AssertionLevel": EnumerationType("AssertionLevel", ("warning", "error")),
}

# Functions and operators that stay calls (spec 3.7); the values are (min, max) numbers of
# positional arguments, None for any.
BUILTIN_FUNCTIONS: dict[str, tuple[int, int | None]] = {
    # math (3.7.3)
    "sin": (1, 1), "cos": (1, 1), "tan": (1, 1), "asin": (1, 1), "acos": (1, 1),
    "atan": (1, 1), "atan2": (2, 2), "sinh": (1, 1), "cosh": (1, 1), "tanh": (1, 1),
    "exp": (1, 1), "log": (1, 1), "log10": (1, 1), "sqrt": (1, 1),
    # event-generating and other numeric functions (3.7.1, 3.7.2)
    "abs": (1, 1), "sign": (1, 1), "min": (1, 2), "max": (1, 2), "floor": (1, 1),
    "ceil": (1, 1), "integer": (1, 1), "mod": (2, 2), "rem": (2, 2), "div": (2, 2),
    "semiLinear": (3, 3), "homotopy": (2, 2),
    # derivatives and special purpose (3.7.4, 3.7.5)
    "der": (1, 1), "pre": (1, 1), "edge": (1, 1), "change": (1, 1), "initial": (0, 0),
    "terminal": (0, 0), "noEvent": (1, 1), "smooth": (2, 2), "sample": (2, 2),
    "reinit": (2, 2), "assert": (2, 3), "terminate": (1, 1), "delay": (2, 3),
    "cardinality": (1, 1), "String": (1, None), "Integer": (1, 1),
    # arrays (10.3), evaluated while flattening
    "size": (1, 2), "ndims": (1, 1), "sum": (1, 1), "product": (1, 1), "fill": (2, None),
    "zeros": (1, None), "ones": (1, None), "identity": (1, 1), "linspace": (3, 3),
    "cat": (2, None), "transpose": (1, 1), "cross": (2, 2), "scalar": (1, 1),
    "vector": (1, 1), "matrix": (1, 1), "diagonal": (1, 1), "outerProduct": (2, 2),
    "skew": (1, 1), "symmetric": (1, 1), "array": (1, None),
}

# Functions whose result is a continuous function of its arguments (no events).
SMOOTH_MATH = frozenset({"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh",
                         "tanh", "exp", "log", "log10", "sqrt"})
