"""Scalar operators on flat expressions, with constant folding.

Consumes flat IR expressions; produces flat IR expressions. `binary`/`unary` build one
operation and fold it when its operands are literals (by `flat.evaluate.binary_value`,
the operation on Python values); `sum_tree`/`product_tree` join many terms into one
expression that stays shallow.
"""

from __future__ import annotations

from ..flat import ir as F
from ..flat.evaluate import binary_value


def binary(op: str, a: F.Expr, b: F.Expr) -> F.Expr:
    if isinstance(a, F.Lit) and isinstance(b, F.Lit):
        folded = binary_value(op, a.value, b.value)
        if folded is not None:
            return F.Lit(folded)
    if isinstance(a, F.EnumLit) and isinstance(b, F.EnumLit) and a.type_name == b.type_name \
            and op in ("==", "<>", "<", "<=", ">", ">="):
        return F.Lit(binary_value(op, a.index, b.index))  # literals of one enumeration
    return F.Binary(op, a, b)


def unary(op: str, a: F.Expr) -> F.Expr:
    if isinstance(a, F.Lit) and not isinstance(a.value, str):
        if op == "-":
            return F.Lit(-a.value)
        if op == "not":
            return F.Lit(not a.value)
    return F.Unary(op, a)


_LINEAR = 32  # up to this many terms are joined left to right, as written


def _tree(op: str, items: list[F.Expr], empty: int, join) -> F.Expr:
    """items joined by `op`: left to right up to a few dozen terms (as written), else as a
    balanced tree (depth log n, so that no walker of the expression recurses deeply)."""
    if not items:
        return F.Lit(empty)
    if len(items) <= _LINEAR:
        acc = items[0]
        for x in items[1:]:
            acc = join(op, acc, x)
        return acc
    mid = len(items) // 2
    return join(op, _tree(op, items[:mid], empty, join), _tree(op, items[mid:], empty, join))


def sum_tree(items: list[F.Expr]) -> F.Expr:
    """The sum of `items` (0 if there are none), folded where terms are literals."""
    return _tree("+", items, 0, binary)


def product_tree(items: list[F.Expr]) -> F.Expr:
    return _tree("*", items, 1, binary)


def _add_signed(op: str, a: F.Expr, b: F.Expr) -> F.Expr:
    if isinstance(b, F.Unary) and b.op == "-":
        return F.Binary("-", a, b.operand)
    return F.Binary("+", a, b)


def signed_sum(terms: list[F.Expr]) -> F.Expr:
    """a + b - c + ... of terms that are variables or negated variables, without folding:
    `a + (-c)` is written `a - c` (a connection set's flow sum)."""
    return _tree("+", terms, 0, _add_signed)
