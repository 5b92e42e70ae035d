"""Modelica functions as CasADi expressions, by symbolic execution of their algorithm.

Consumes a `FlatFunction` and SX arguments; produces the SX of the requested output.
Assignments update a table of local values; `if` statements merge both branches with
`if_else`; for-loops were unrolled when flattening. `while` loops and early `return`
inside branches need run-time control flow and are reported (C602).
"""

from __future__ import annotations

from collections import ChainMap
from dataclasses import replace

import casadi as ca

from ..flat import ir as F
from ..flat import names as N
from .symbolic import CompileError, SymbolContext, to_sx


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


def _run(stmts, local: dict, ctx: SymbolContext, fn, span) -> None:
    for st in stmts:
        match st:
            case F.FlatAssign(target=F.Var(name=n), value=v):
                local[n] = to_sx(v, _local_ctx(local, ctx, fn), span)
                _assigned(ctx, n)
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
    if not branches:
        _run(else_body, local, ctx, fn, span)
        return
    cond, body = branches[0]
    c = to_sx(cond, _local_ctx(local, ctx, fn), span)
    then_local = dict(local)
    _run(body, then_local, ctx, fn, span)
    else_local = dict(local)
    _if(branches[1:], else_body, else_local, ctx, fn, span)
    for k in set(then_local) | set(else_local):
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
        if float(c) == 0.0:
            return
        _run(body, local, ctx, fn, span)
    raise CompileError("C602", f"{_what(fn)}: a while-loop did not end", span)
