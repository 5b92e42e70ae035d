"""A rewriter of flat equations, statements and expressions: the recursion written once.

A subclass says what becomes of the expressions it cares about in `leaf` (None: not one of
them, go on into its parts); `expr`, `equation`, `statement` and `algorithm` rebuild the
rest around the replacements. Used by the alias and derivative-alias eliminations."""

from __future__ import annotations

from dataclasses import replace

from . import ir as F

__all__ = ["Rewriter"]


class Rewriter:
    """Rebuilds flat IR with `leaf`'s replacements (see the module docstring)."""

    def leaf(self, e: F.Expr) -> F.Expr | None:
        """The replacement of `e`, or None to rewrite inside it."""
        return None

    def expr(self, e: F.Expr) -> F.Expr:
        new = self.leaf(e)
        if new is not None:
            return new
        match e:
            case F.Call(func=f, args=args, index=i, part=part):
                return F.Call(f, tuple(self.expr(x) for x in args), i, part)
            case F.Unary(op=op, operand=a):
                return F.Unary(op, self.expr(a))
            case F.Binary(op=op, left=a, right=b):
                return F.Binary(op, self.expr(a), self.expr(b))
            case F.IfExp(condition=c, then=t, else_=f):
                return F.IfExp(self.expr(c), self.expr(t), self.expr(f))
            case F.ArrayLit(elements=els):
                return F.ArrayLit(tuple(self.expr(x) for x in els))
        return e

    def equation(self, eq: F.AnyEquation) -> F.AnyEquation:
        match eq:
            case F.FlatEquation():
                return replace(eq, lhs=self.expr(eq.lhs), rhs=self.expr(eq.rhs))
            case F.FlatCallEquation():
                return replace(eq, call=self.expr(eq.call))
            case F.FlatIfEquation():
                return replace(eq, branches=tuple((self.expr(c), tuple(self.equation(x) for x in b))
                                                  for c, b in eq.branches),
                               else_body=tuple(self.equation(x) for x in eq.else_body))
            case F.FlatWhenEquation():
                return replace(eq, branches=tuple((self.expr(c), tuple(self.equation(x) for x in b))
                                                  for c, b in eq.branches))
        return eq

    def statement(self, st):
        match st:
            case F.FlatAssign():
                return replace(st, target=self.expr(st.target), value=self.expr(st.value))
            case F.FlatCallStatement():
                return replace(st, call=self.expr(st.call))
            case F.FlatIfStatement():
                return replace(st, branches=tuple((self.expr(c), tuple(self.statement(x) for x in b))
                                                  for c, b in st.branches),
                               else_body=tuple(self.statement(x) for x in st.else_body))
            case F.FlatWhenStatement():
                return replace(st, branches=tuple((self.expr(c), tuple(self.statement(x) for x in b))
                                                  for c, b in st.branches))
            case F.FlatWhileStatement():
                return replace(st, condition=self.expr(st.condition),
                               body=tuple(self.statement(x) for x in st.body))
        return st

    def algorithm(self, alg: F.FlatAlgorithm) -> F.FlatAlgorithm:
        return replace(alg, statements=tuple(self.statement(s) for s in alg.statements))
