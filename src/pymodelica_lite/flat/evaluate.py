"""The value of a flat expression on Python values: the one evaluator of translation-time
values, used by the front end (structural parameters, constants) and the back end
(parameter values).

Consumes a flat IR expression and a function giving the value of each variable; produces
a Python value (number, Boolean, string, `EnumLit`, nested lists for `ArrayLit`).
Operators follow Modelica on numbers (relations compare enumerations by index); built-ins
are applied through their entry in `flat.builtins`. Whatever has no value here raises
`Undefined` with the reason (a division by zero, a function that is not a built-in, a
dynamic operator): the caller words the error in its own terms.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from . import ir as F
from .builtins import BUILTINS, fold_builtin


class Undefined(Exception):
    """The expression has no value here; `args[0]` says why, in words."""


_RELATIONS = ("==", "<>", "<", "<=", ">", ">=")


def evaluate(e: F.Expr, value_of: Callable[[str], object]):
    """The Python value of `e`; `value_of(name)` gives the value of a variable (it may
    raise its own error, which passes through)."""
    match e:
        case F.Lit(value=x):
            return x
        case F.EnumLit():
            return e
        case F.Var(name=name):
            return value_of(name)
        case F.Unary(op=op, operand=a):
            x = evaluate(a, value_of)
            return (not x) if op == "not" else -x
        case F.Binary(op=op, left=a, right=b):
            x, y = evaluate(a, value_of), evaluate(b, value_of)
            r = binary_value(op, _index(x), _index(y)) if op in _RELATIONS \
                else binary_value(op, x, y)
            if r is None:
                raise Undefined(f"'{op}' of {x!r} and {y!r} is undefined")
            return r
        case F.IfExp(condition=c, then=t, else_=f):
            return evaluate(t, value_of) if evaluate(c, value_of) else evaluate(f, value_of)
        case F.Call(func=func, args=args):
            return _call(func, args, value_of)
        case F.ArrayLit(elements=els):
            return [evaluate(x, value_of) for x in els]
    raise Undefined("it is not a number, Boolean or string expression")


def _call(func: str, args, value_of):
    if func in ("noEvent", "smooth"):
        return evaluate(args[-1], value_of)
    b = BUILTINS.get(func)
    if b is None:
        raise Undefined(f"'{func}' is not a built-in function")
    if b.dynamic:
        raise Undefined(f"it uses {func}(), which changes during simulation")
    r = fold_builtin(func, [evaluate(a, value_of) for a in args])
    if r is None:
        raise Undefined(f"the call of '{func}' cannot be evaluated")
    return r


def _index(x):
    return x.index if isinstance(x, F.EnumLit) else x


def binary_value(op: str, x, y):
    """`x op y` on Python values, or None where it is undefined (division by zero, a
    complex power, an overflow, or operands that are not numbers)."""
    if isinstance(x, str) or isinstance(y, str):
        if not (isinstance(x, str) and isinstance(y, str)):
            return None
        if op in _RELATIONS:  # Strings compare lexicographically (spec 3.5)
            return {"==": x == y, "<>": x != y, "<": x < y, "<=": x <= y, ">": x > y,
                    ">=": x >= y}[op]
        return x + y if op == "+" else None
    try:
        match op:
            case "+":
                r = x + y
            case "-":
                r = x - y
            case "*":
                r = x * y
            case "/":
                return None if y == 0 else x / y
            case "^":
                r = x ** y
                if isinstance(r, complex):
                    return None
            case "<":
                return x < y
            case "<=":
                return x <= y
            case ">":
                return x > y
            case ">=":
                return x >= y
            case "==":
                return x == y
            case "<>":
                return x != y
            case "and":
                return bool(x) and bool(y)
            case "or":
                return bool(x) or bool(y)
            case _:
                return None
    except (TypeError, OverflowError, ValueError, ZeroDivisionError):
        return None
    if isinstance(r, float) and not math.isfinite(r):
        return None
    return r
