"""Constant evaluation: the Python value of a lowered expression, and the protocol through
which the lower layers of the front end ask for what only structural evaluation knows.

Consumes lowered values (flat IR expressions and arrays of them); produces Python values
(numbers, Booleans, strings, enumeration literals, nested lists) through the evaluator of
flat expressions (`flat.evaluate`); a variable is asked of an `Evaluator` (the value of
a parameter through its binding: `frontend.structural`). I306 diagnostics.
"""

from __future__ import annotations

from typing import Any, Protocol

from ..diagnostics import Span
from ..errors import InstantiationError
from ..flat.evaluate import Undefined, evaluate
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

    def interpret(self, ref: Any, args: list[Value], span: Span | None,
                  outputs: int | None = None) -> Value | list[Value] | None:
        """A Modelica function on literal arguments (its first output, or with `outputs`
        a list of that many), or None when it cannot be run now."""

    def specialize(self, ref: Any, shapes: tuple[tuple[int, ...], ...]) -> Any:
        """The signature of the function `ref` for array arguments of `shapes`
        (`frontend.functions.Signature`)."""


def cannot(what: str, why: str, span: Span | None, hint: str | None = None,
           notes=()) -> InstantiationError:
    """I306: `what` cannot be evaluated at compile time, because `why`."""
    return InstantiationError("I306", f"cannot evaluate {what} at compile time: {why}", span,
                              hint=hint, notes=notes)


def fold(v: Value, span: Span | None, what: str, ev: Evaluator | None):
    """The Python value of `v`; variables are asked of `ev` (None: only literals)."""
    if isinstance(v, ArrayVal):
        return nest([fold(x, span, what, ev) for x in v.items], v.shape)

    def variable(name: str):
        if name == "time":
            raise cannot(what, "it depends on time", span)
        if ev is None:
            raise cannot(what, f"'{name}' is a variable", span)
        return ev.variable_value(name, span, what)

    try:
        return evaluate(v, variable)
    except Undefined as e:
        raise cannot(what, str(e), span) from None
