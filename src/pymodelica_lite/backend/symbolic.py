"""Flat IR expressions -> CasADi SX (C6xx).

Consumes `flat.ir` expressions and a symbol table (flat name -> SX); produces SX
expressions, built with `SX.binary`/`SX.unary` (about 10x cheaper than Python operator
overloading, see notes/casadi-3.8.md) and memoized per node, so equal subexpressions are
built once. Relations outside `noEvent` are replaced by event-condition symbols (a
relation is constant between events, spec 8.5); `SymbolContext.relations` collects them
with their zero-crossing functions. Calls of Modelica functions are inlined by symbolic
execution of their algorithm (`functions`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import casadi as ca

from ..diagnostics import PmlError, Span
from ..flat import ir as F
from ..flat.builtins import BUILTINS, step_bounds, step_value


class CompileError(PmlError):
    """Errors while building the CasADi model (C6xx).

    C601 unsupported operator or function   C603 unknown variable
    C602 unsupported function body          C604 type error
    """

    phase = "compile"


_BIN = {"+": ca.OP_ADD, "-": ca.OP_SUB, "*": ca.OP_MUL, "/": ca.OP_DIV, "^": ca.OP_POW,
        "<": ca.OP_LT, "<=": ca.OP_LE, "==": ca.OP_EQ, "<>": ca.OP_NE, "and": ca.OP_AND,
        "or": ca.OP_OR}
_RELATIONS = {"<", "<=", ">", ">="}


def _bin(op, a, b):
    return ca.SX.binary(op, a, b)


def _un(op, a):
    return ca.SX.unary(op, a)


@dataclass(slots=True, eq=False)
class Relation:
    """A relation `lhs op rhs` that switches at events: its condition symbol and the
    zero-crossing function `lhs - rhs` (the relation changes where it crosses zero)."""

    symbol: ca.SX
    op: str
    indicator: ca.SX
    text: str


@dataclass(slots=True, eq=False)
class SymbolContext:
    """What expressions are built against."""

    symbols: Mapping[str, ca.SX]  # flat variable name (and "time") -> SX
    functions: dict[str, F.FlatFunction] = field(default_factory=dict)
    events: bool = True  # replace relations by condition symbols
    relations: list[Relation] = field(default_factory=list)
    pre: Callable[[str], ca.SX] | None = None  # pre(x) of a discrete variable
    initial: ca.SX | None = None  # the value of initial(): 1 during initialization
    terminal: ca.SX | None = None  # the value of terminal(): 1 at the end of the run
    _memo: dict = field(default_factory=dict)
    _rel_memo: dict = field(default_factory=dict)
    _calls: dict = field(default_factory=dict)  # a function's local values per call site
    # inside a function body: how often each local was assigned, so that a call is run
    # once per value of its arguments, not once per statement (backend/functions.py)
    versions: dict | None = None


def to_sx(e: F.Expr, ctx: SymbolContext, span: Span | None = None, *, no_event: bool = False):
    key = (e, no_event)
    hit = ctx._memo.get(key)
    if hit is not None:
        return hit
    value = _build(e, ctx, span, no_event)
    ctx._memo[key] = value
    return value


def _build(e: F.Expr, ctx: SymbolContext, span, no_event: bool):
    match e:
        case F.Lit(value=v):
            if isinstance(v, str):
                raise CompileError("C604", "a String cannot be part of a numeric equation", span)
            return ca.SX(float(v))
        case F.EnumLit(index=i):
            return ca.SX(float(i))
        case F.Var(name=n):
            sym = ctx.symbols.get(n)
            if sym is None:
                raise CompileError("C603", f"unknown variable '{n}' in the compiled model", span)
            return sym
        case F.Unary(op=op, operand=a):
            x = to_sx(a, ctx, span, no_event=no_event)
            return _un(ca.OP_NOT, x) if op == "not" else _un(ca.OP_NEG, x)
        case F.Binary(op=op, left=a, right=b):
            if op in _RELATIONS and ctx.events and not no_event:
                return _relation(e, ctx, span)
            x = to_sx(a, ctx, span, no_event=no_event)
            y = to_sx(b, ctx, span, no_event=no_event)
            if op == ">":
                return _bin(ca.OP_LT, y, x)
            if op == ">=":
                return _bin(ca.OP_LE, y, x)
            if op == "^" and isinstance(b, F.Lit) and isinstance(b.value, int):
                return _bin(ca.OP_CONSTPOW, x, y)
            return _bin(_BIN[op], x, y)
        case F.IfExp(condition=c, then=t, else_=f):
            return ca.if_else(to_sx(c, ctx, span, no_event=no_event),
                              to_sx(t, ctx, span, no_event=no_event),
                              to_sx(f, ctx, span, no_event=no_event))
        case F.Call():
            return _call(e, ctx, span, no_event)
        case F.ArrayLit(elements=els):
            return ca.vertcat(*[to_sx(x, ctx, span, no_event=no_event) for x in els]) \
                if els else ca.SX(0, 1)
    raise CompileError("C601", f"cannot compile {e!r}", span)


def _relation(e: F.Binary, ctx: SymbolContext, span):
    hit = ctx._rel_memo.get(e)
    if hit is not None:
        return hit
    from ..flat.printer import expr as show

    a = to_sx(e.left, ctx, span, no_event=True)
    b = to_sx(e.right, ctx, span, no_event=True)
    sym = ca.SX.sym(f"rel{len(ctx.relations)}")
    ctx.relations.append(Relation(sym, e.op, _bin(ca.OP_SUB, a, b), show(e)))
    ctx._rel_memo[e] = sym
    return sym


def _hold(e: F.Call, ctx: SymbolContext, span):
    """The `hold` of an event-generating built-in: floor(u), ceil(u) or trunc(u) as a
    condition symbol, constant between events (spec 3.7.2), with u as its indicator."""
    def hold(kind: str, u):
        key = (kind, e)
        hit = ctx._rel_memo.get(key)
        if hit is not None:
            return hit
        from ..flat.printer import expr as show

        sym = ca.SX.sym(f"rel{len(ctx.relations)}")
        ctx.relations.append(Relation(sym, kind, u, show(e)))
        ctx._rel_memo[key] = sym
        return sym
    return hold


_STEPS = ("floor", "ceil", "trunc")


def relation_value(op: str, g: float) -> float:
    """The value of a relation given its indicator g = lhs - rhs, or of a held step
    (floor, ceil, trunc) given its argument g."""
    if op in _STEPS:
        return step_value(op, g)
    return float({"<": g < 0, "<=": g <= 0, ">": g > 0, ">=": g >= 0}[op])


def value_after(op: str, g: float, dg: float) -> float:
    """The value just after the current instant, where g is at a switching point up to
    the root-finding accuracy: the side g is moving to (dg its rate)."""
    if dg == 0.0 or not math.isfinite(dg):
        return relation_value(op, g)
    if op in _STEPS:
        k = round(g)
        if abs(g - k) <= 1e-9 * (1.0 + abs(dg) + abs(k)):
            return step_value(op, k + math.copysign(0.5, dg))
        return step_value(op, g)
    if abs(g) <= 1e-9 * (1.0 + abs(dg)):
        g = dg
    return relation_value(op, g)


def crossing_offset(op: str, held: float, g: float) -> float:
    """What g crosses on its way from the held value to the value at g: 0 for a
    relation; for a step, the bound of the held value's interval on g's side."""
    if op not in _STEPS:
        return 0.0
    lo, hi = step_bounds(op, held)
    return hi if g >= hi else lo


def _call(e: F.Call, ctx: SymbolContext, span, no_event: bool):
    f, args = e.func, e.args
    if f in ("noEvent", "smooth"):
        return to_sx(args[-1], ctx, span, no_event=True)
    if f == "homotopy":
        return to_sx(args[0], ctx, span, no_event=no_event)
    if f == "der":
        name = args[0].name if isinstance(args[0], F.Var) else None
        sym = ctx.symbols.get(f"der({name})")
        if sym is None:
            raise CompileError("C603", f"der({name}) is not a variable of the compiled model",
                               span)
        return sym
    if f == "pre":
        name = args[0].name if isinstance(args[0], F.Var) else None
        if ctx.pre is not None and name is not None:
            return ctx.pre(name)
        return to_sx(args[0], ctx, span, no_event=no_event)
    if f == "initial":
        return ctx.initial if ctx.initial is not None else ca.SX(0.0)
    if f == "terminal":
        return ctx.terminal if ctx.terminal is not None else ca.SX(0.0)
    builtin = BUILTINS.get(f)
    if builtin is not None and builtin.expand is not None:
        return to_sx(builtin.expand(*args), ctx, span, no_event=no_event)
    xs = [to_sx(a, ctx, span, no_event=no_event) for a in args]
    if builtin is not None and builtin.casadi is not None:
        if builtin.events and ctx.events and not no_event:
            return builtin.casadi(ca, *xs, hold=_hold(e, ctx, span))
        return builtin.casadi(ca, *xs)
    fn = ctx.functions.get(f)
    if fn is not None:
        from .functions import inline_call

        key = (f, e.args, no_event)
        if ctx.versions is not None:
            names = set().union(*(F.variable_names(a) for a in e.args)) if e.args else set()
            key += tuple(sorted((n, ctx.versions.get(n, 0)) for n in names))
        return inline_call(fn, xs, ctx, span, e.index, e.part, key=key)
    raise CompileError("C601", f"the function '{f}' cannot be simulated yet", span)
