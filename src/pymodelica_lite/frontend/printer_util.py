"""Short source text of syntax expressions, for messages."""

from __future__ import annotations

from ..syntax.printer import print_expr


def show_ast(expr) -> str:
    """The expression as Modelica text (the syntax printer's form)."""
    try:
        return print_expr(expr)
    except Exception:  # noqa: BLE001 - a message must never fail because of its example
        return "..."
