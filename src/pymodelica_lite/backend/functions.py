"""Modelica functions as CasADi expressions, by symbolic execution of their algorithm.

Consumes a `FlatFunction` and SX arguments; produces the SX of the requested output.
Assignments update a table of local values; `if` statements merge both branches with
`if_else`; for-loops were unrolled when flattening. `while` loops and early `return`
inside branches need run-time control flow and are reported (C602).
"""

from __future__ import annotations

import casadi as ca

from ..flat import ir as F
from .symbolic import CompileError, SymbolContext, to_sx


def inline_call(fn: F.FlatFunction, args: list, ctx: SymbolContext, span, index: int = 1):
    if len(args) != len(fn.inputs):
        raise CompileError("C604", f"'{fn.name}' called with {len(args)} arguments, it takes "
                                   f"{len(fn.inputs)}", span)
    local: dict[str, ca.SX] = {p.name: a for p, a in zip(fn.inputs, args)}
    for p in (*fn.outputs, *fn.protected):
        if p.dims:
            raise CompileError("C602", f"'{fn.name}': array variables in functions cannot be "
                                       f"simulated yet", span)
        local.setdefault(p.name, ca.SX(float("nan")))
    _run(fn.algorithm, local, ctx, fn, span)
    out = fn.outputs[index - 1].name
    return local[out]


def _local_ctx(local: dict, ctx: SymbolContext) -> SymbolContext:
    symbols = dict(ctx.symbols)
    symbols.update(local)
    return SymbolContext(symbols, ctx.functions, events=False)


def _run(stmts, local: dict, ctx: SymbolContext, fn, span) -> None:
    for st in stmts:
        match st:
            case F.FlatAssign(target=F.Var(name=n), value=v):
                local[n] = to_sx(v, _local_ctx(local, ctx), span)
            case F.FlatIfStatement(branches=branches, else_body=else_body):
                _if(list(branches), else_body, local, ctx, fn, span)
            case F.FlatCallStatement(call=F.Call(func="assert" | "terminate")):
                continue
            case _:
                raise CompileError("C602", f"'{fn.name}': {type(st).__name__} in a function "
                                           f"body cannot be simulated yet", span)


def _if(branches, else_body, local, ctx, fn, span) -> None:
    if not branches:
        _run(else_body, local, ctx, fn, span)
        return
    cond, body = branches[0]
    c = to_sx(cond, _local_ctx(local, ctx), span)
    then_local = dict(local)
    _run(body, then_local, ctx, fn, span)
    else_local = dict(local)
    _if(branches[1:], else_body, else_local, ctx, fn, span)
    for k in set(then_local) | set(else_local):
        a = then_local.get(k, local.get(k))
        b = else_local.get(k, local.get(k))
        local[k] = a if a is b else ca.if_else(c, a, b)
