"""Flat IR expressions -> CasADi SX (C6xx).

Consumes `flat.ir` expressions and a symbol table (flat name -> SX); produces SX
expressions, built with `SX.binary`/`SX.unary` (about 10x cheaper than Python operator
overloading, see notes/casadi-3.8.md) and memoized per node, so equal subexpressions are
built once. Relations outside `noEvent` are replaced by event-condition symbols (a
relation is constant between events, spec 8.5); `SymbolContext.relations` collects them
with their zero-crossing functions. Calls of Modelica functions are inlined by symbolic
execution of their algorithm (`inline_call`, at the end of this module).
"""

from __future__ import annotations

import math
from collections import ChainMap
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace

import casadi as ca
import numpy as np

from ..diagnostics import Span
from ..errors import CompileError
from ..flat import ir as F
from ..flat import names as N
from ..flat.builtins import BUILTINS, step_bounds, step_value
from ..flat.printer import expr as show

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
    # once per value of its arguments, not once per statement (inline_call, below)
    versions: dict | None = None


def to_sx(e: F.Expr, ctx: SymbolContext, span: Span | None = None, *, no_event: bool = False):
    if type(e) is F.Var:  # most leaves: a look-up, cheaper than hashing the memo key
        sym = ctx.symbols.get(e.name)
        if sym is None:
            raise CompileError("C603", f"unknown variable '{e.name}' in the compiled model",
                               span)
        return sym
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
        sym = ca.SX.sym(f"rel{len(ctx.relations)}")
        ctx.relations.append(Relation(sym, kind, u, show(e)))
        ctx._rel_memo[key] = sym
        return sym
    return hold


_STEPS = ("floor", "ceil", "trunc")
STEP_OPS = _STEPS  # the held steps, whose indicator is their argument (events.py)


def relation_value(op: str, g: float) -> float:
    """The value of a relation given its indicator g = lhs - rhs, or of a held step
    (floor, ceil, trunc) given its argument g."""
    if op in _STEPS:
        return step_value(op, g)
    return float({"<": g < 0, "<=": g <= 0, ">": g > 0, ">=": g >= 0}[op])


def relation_values(op: str, g: np.ndarray) -> np.ndarray:
    """`relation_value` of each element of the array g (as floats)."""
    match op:
        case "<":
            return (g < 0).astype(float)
        case "<=":
            return (g <= 0).astype(float)
        case ">":
            return (g > 0).astype(float)
        case ">=":
            return (g >= 0).astype(float)
    return np.array([step_value(op, x) for x in g], dtype=float)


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
        if name is not None and isinstance(ctx.symbols, ChainMap):
            # in a model's algorithm section (inlined): pre(n) is the model's n before
            # the event, never the section's local n (which starts at n.start)
            base = ctx.symbols
            while isinstance(base, ChainMap):
                base = base.maps[-1]
            if name in base:
                return base[name]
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
        key = (f, e.args, no_event)
        if ctx.versions is not None:
            names = set().union(*(F.variable_names(a) for a in e.args)) if e.args else set()
            key += tuple(sorted((n, ctx.versions.get(n, 0)) for n in names))
        return inline_call(fn, xs, ctx, span, e.index, e.part, key=key)
    raise CompileError("C601", f"the function '{f}' cannot be simulated yet", span)


# ---------------------------------------------------------------------------------------
# Modelica functions, by symbolic execution of their algorithm: assignments update a table
# of local values; `if` statements merge both branches with `if_else`; for-loops were
# unrolled when flattening. `while` loops and early `return` inside branches need
# run-time control flow and are reported (C602).


def inline_call(fn: F.FlatFunction, args: list, ctx: SymbolContext, span, index: int = 1,
                part: str = "", key=None):
    """The SX of output `index` (its element `part`, for an array output) of `fn` at the
    SX arguments `args` (an array argument as one column, row-major). With `key` (the
    flat call's function and arguments) the body runs once per call in `ctx`: the
    elements of an array output reuse its local values."""
    local = ctx._calls.get(key) if key is not None else None
    if local is None:
        local = _execute(fn, args, ctx, span)
        if key is not None:
            ctx._calls[key] = local
    out = fn.outputs[index - 1].name + part
    return local[out]


def _what(fn: F.FlatFunction) -> str:
    """The function in words: a model's algorithm section is not a function to its user."""
    return "an algorithm section" if fn.kind is F.FunctionKind.ALGORITHM else f"'{fn.name}'"


def _names(p: F.FunctionParam) -> list[str]:
    """The local names of a parameter: itself, or each element of an array."""
    return N.elements(p.name, p.dims) if p.dims else [p.name]


def _execute(fn: F.FlatFunction, args: list, ctx: SymbolContext, span) -> dict[str, ca.SX]:
    if len(args) != len(fn.inputs):
        raise CompileError("C604", f"'{fn.name}' called with {len(args)} arguments, it takes "
                                   f"{len(fn.inputs)}", span)
    local: dict[str, ca.SX] = {}
    for p, a in zip(fn.inputs, args):
        names = _names(p)
        if a.numel() != len(names):
            raise CompileError("C604", f"{_what(fn)}: the argument '{p.name}' has {a.numel()} "
                                       f"elements, the function takes {len(names)}", span)
        if p.dims:
            for k, n in enumerate(names):
                local[n] = a[k]
        else:
            local[p.name] = a
    for p in (*fn.outputs, *fn.protected):
        for n in _names(p):
            local.setdefault(n, ca.SX(float("nan")))
    local[_RETURNED] = ca.SX(0)
    # the body's own context: the calls in it are remembered across its statements (the
    # elements of an array output assigned one by one run the call once), keyed by the
    # versions of the locals they read
    body_ctx = replace(ctx, _memo={}, _rel_memo={}, _calls={}, versions={})
    _run(fn.algorithm, local, body_ctx, fn, span)
    return local


def _local_ctx(local: dict, ctx: SymbolContext, fn: F.FlatFunction | None = None) -> SymbolContext:
    """The context a statement of `fn` is compiled in: its local values over the model's
    symbols. Relations in a function make no events (spec 8.5); those of a model's
    algorithm section (structure/algorithms.py) do, as in its equations."""
    symbols = ChainMap(local, ctx.symbols)  # no copy of a large model's symbol table
    if fn is not None and fn.kind is F.FunctionKind.ALGORITHM:
        return SymbolContext(symbols, ctx.functions, events=ctx.events,
                             relations=ctx.relations, pre=ctx.pre, initial=ctx.initial,
                             terminal=ctx.terminal, _calls=ctx._calls, versions=ctx.versions)
    return SymbolContext(symbols, ctx.functions, events=False, _calls=ctx._calls,
                         versions=ctx.versions)


def _assigned(ctx: SymbolContext, name: str) -> None:
    if ctx.versions is not None:
        ctx.versions[name] = ctx.versions.get(name, 0) + 1


# the local that says whether the body has returned (a `return` statement): 0 or 1, or a
# symbolic condition after a return in an if-statement whose condition is symbolic; an
# assignment after it keeps the old value where it holds, and the body stops where it is 1
_RETURNED = "$returned"


def _has_returned(local: dict) -> bool:
    r = local.get(_RETURNED)
    return r is not None and r.is_constant() and float(r) != 0.0


def _run(stmts, local: dict, ctx: SymbolContext, fn, span) -> None:
    for st in stmts:
        if _has_returned(local):
            return
        match st:
            case F.FlatAssign(target=F.Var(name=n), value=v):
                value = to_sx(v, _local_ctx(local, ctx, fn), span)
                r = local.get(_RETURNED)
                if r is not None and not (r.is_constant() and float(r) == 0.0):
                    value = ca.if_else(r, local[n], value)
                local[n] = value
                _assigned(ctx, n)
            case F.FlatReturn():
                local[_RETURNED] = ca.SX(1)
            case F.FlatIfStatement(branches=branches, else_body=else_body):
                _if(list(branches), else_body, local, ctx, fn, span)
            case F.FlatCallStatement(call=F.Call(func="assert" | "terminate")):
                continue
            case F.FlatForStatement(index=i, range=F.Call(func=":", args=bounds), body=body):
                _loop(i, bounds, body, local, ctx, fn, span)
            case F.FlatWhileStatement(condition=cond, body=body):
                _while(cond, body, local, ctx, fn, span)
            case _:
                raise CompileError("C602", f"{_what(fn)}: {type(st).__name__} in a function "
                                           f"body cannot be simulated yet", span)


def _if(branches, else_body, local, ctx, fn, span) -> None:
    """An if-statement: a condition that is a constant (a function evaluated with
    numbers: parameter values) runs its branch only; otherwise both branches run, each
    on an overlay of the locals that holds what it assigns (no copy of large local
    arrays per branch), and what they assigned is merged with if_else."""
    if not branches:
        _run(else_body, local, ctx, fn, span)
        return
    cond, body = branches[0]
    c = to_sx(cond, _local_ctx(local, ctx, fn), span)
    if c.is_constant():
        if float(c) != 0.0:  # NaN too: as if_else(c, ...) would choose
            _run(body, local, ctx, fn, span)
        else:
            _if(branches[1:], else_body, local, ctx, fn, span)
        return
    then_local = ChainMap({}, local)
    _run(body, then_local, ctx, fn, span)
    else_local = ChainMap({}, local)
    _if(branches[1:], else_body, else_local, ctx, fn, span)
    for k in sorted(set(then_local.maps[0]) | set(else_local.maps[0])):
        a = then_local.get(k, local.get(k))
        b = else_local.get(k, local.get(k))
        merged = a if a is b else ca.if_else(c, a, b)
        if merged is not local.get(k):
            _assigned(ctx, k)  # a new value: calls cached in a branch no longer apply
        local[k] = merged


def _loop(index: str, bounds, body, local: dict, ctx: SymbolContext, fn, span) -> None:
    """A loop kept by flattening: unrolled here, where the call's arguments fix its range
    (the range must be constant once the arguments are substituted)."""
    vals = []
    for b in bounds:
        v = to_sx(b, _local_ctx(local, ctx, fn), span)
        if not v.is_constant():
            raise CompileError("C602", f"{_what(fn)}: the range of 'for {index}' depends on "
                                       f"values known only during simulation", span)
        vals.append(float(v))
    start, stop = vals[0], vals[-1]
    step = vals[1] if len(vals) == 3 else 1.0
    if step == 0:
        raise CompileError("C602", f"{_what(fn)}: the step of 'for {index}' is zero", span)
    k = start
    n = 0
    while (k <= stop + 1e-12) if step > 0 else (k >= stop - 1e-12):
        local[index] = ca.SX(k)
        _assigned(ctx, index)
        _run(body, local, ctx, fn, span)
        if _has_returned(local):
            break
        k += step
        n += 1
        if n > 100000:
            raise CompileError("C602", f"{_what(fn)}: 'for {index}' runs too long to unroll",
                               span)
    local.pop(index, None)


def _while(cond, body, local: dict, ctx: SymbolContext, fn, span) -> None:
    """A while-loop whose condition is constant at every iteration (it depends only on
    constants and the loop's own counters) is executed here; others need run-time control
    flow (C602)."""
    for _ in range(100000):
        c = to_sx(cond, _local_ctx(local, ctx, fn), span)
        if not c.is_constant():
            raise CompileError("C602", f"{_what(fn)}: a while-loop whose condition depends on "
                                       f"values known only during simulation cannot be "
                                       f"simulated yet", span)
        if float(c) == 0.0 or _has_returned(local):
            return
        _run(body, local, ctx, fn, span)
    raise CompileError("C602", f"{_what(fn)}: a while-loop did not end", span)
