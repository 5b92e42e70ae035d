"""Constant evaluation: the Python value of a lowered expression, and the protocol through
which the lower layers of the front end ask for what only structural evaluation knows.

Consumes lowered values (flat IR expressions and arrays of them); produces Python values
(numbers, Booleans, strings, enumeration literals, nested lists). Literals, operators,
if-expressions and built-in functions are folded here; a variable is asked of an
`Evaluator` (the value of a parameter through its binding: `frontend.structural`).
I306 diagnostics.
"""

from __future__ import annotations

from typing import Any, Protocol

from ..diagnostics import Span
from ..flat import ir as F
from ..flat.builtins import BUILTINS, fold_builtin
from .errors import InstantiationError
from .operators import fold_binary
from .values import ArrayVal, Value, nest


class Evaluator(Protocol):
    """What lookup, instances and lowering need from structural evaluation (implemented by
    `frontend.structural.StructuralEvaluator`; passed in, never imported)."""

    # flat variable name -> (component, index) of every variable lowered so far
    leaves: dict[str, tuple[Any, tuple[int, ...]]]

    def variable_value(self, name: str, span: Span | None, what: str) -> object:
        """The Python value of the parameter or constant variable `name` (I306 if it has
        none, is not a parameter, or depends on itself)."""

    def constant_value(self, comp: Any, idx: tuple[int, ...], span: Span | None) -> Value:
        """The literal value of a constant (or package constant) element."""

    def dimension(self, sub: Any, env: Any, comp: Any) -> int:
        """One array dimension of a component declaration."""

    def condition(self, expr: Any, env: Any, what: str) -> bool:
        """The value of a structural Boolean (a conditional component's condition)."""

    def interpret(self, ref: Any, args: list[Value], span: Span | None) -> Value | None:
        """A Modelica function on literal arguments, or None when it cannot be run now."""

    def specialize(self, ref: Any, shapes: tuple[tuple[int, ...], ...]) -> Any:
        """The signature of the function `ref` for array arguments of `shapes`
        (`frontend.functions.Signature`)."""


def cannot(what: str, why: str, span: Span | None, hint: str | None = None,
           notes=()) -> InstantiationError:
    """I306: `what` cannot be evaluated at compile time, because `why`."""
    return InstantiationError("I306", f"cannot evaluate {what} at compile time: {why}", span,
                              hint=hint, notes=notes)


_RELATIONS = ("==", "<>", "<", "<=", ">", ">=")


def fold(v: Value, span: Span | None, what: str, ev: Evaluator | None):
    """The Python value of `v`; variables are asked of `ev` (None: only literals)."""
    match v:
        case F.Lit(value=x):
            return x
        case F.EnumLit():
            return v
        case ArrayVal(items=items):
            return nest([fold(x, span, what, ev) for x in items], v.shape)
        case F.Var(name=name):
            if name == "time":
                raise cannot(what, "it depends on time", span)
            if ev is None:
                raise cannot(what, f"'{name}' is a variable", span)
            return ev.variable_value(name, span, what)
        case F.Unary(op=op, operand=a):
            x = fold(a, span, what, ev)
            return (not x) if op == "not" else -x
        case F.Binary(op=op, left=a, right=b):
            x, y = fold(a, span, what, ev), fold(b, span, what, ev)
            r = fold_binary(op, _enum_index(x), _enum_index(y)) if op in _RELATIONS \
                else fold_binary(op, x, y)
            if r is None:
                raise cannot(what, f"'{op}' of {x!r} and {y!r} is undefined", span)
            return r
        case F.IfExp(condition=c, then=t, else_=e):
            return fold(t, span, what, ev) if fold(c, span, what, ev) else fold(e, span, what, ev)
        case F.Call(func=func, args=args):
            return _fold_call(func, args, span, what, ev)
        case F.ArrayLit(elements=els):
            return [fold(x, span, what, ev) for x in els]
    raise cannot(what, "it is not a number, Boolean or string expression", span)


def _fold_call(func: str, args, span, what, ev):
    if func in ("noEvent", "smooth"):
        return fold(args[-1], span, what, ev)
    b = BUILTINS.get(func)
    if b is not None and b.dynamic:
        raise cannot(what, f"it uses {func}(), which changes during simulation", span)
    r = fold_builtin(func, [fold(a, span, what, ev) for a in args])
    if r is None:
        raise cannot(what, f"the call of '{func}' cannot be evaluated", span)
    return r


def _enum_index(x):
    return x.index if isinstance(x, F.EnumLit) else x
