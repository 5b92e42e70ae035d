"""Rebuild the equations after index reduction as CasADi expressions -> `DaeSystem`.

Consumes the continuous system (`structure.incidence`), Pantelides' result and the
dummy-derivative state selection (integer graphs), and the flat model's parameters;
produces the `DaeSystem`. This is the only place where structural results turn into
symbolic equations: a differentiated equation is `d/dt r = (dr/dv) v' + dr/dt`, built with
`jtimes` (notes/casadi-3.8.md: CasADi has no der() operator); it keeps the origin of the
equation it was differentiated from.
"""

from __future__ import annotations

from dataclasses import dataclass
from graphlib import CycleError, TopologicalSorter

import casadi as ca
import numpy as np

from ..errors import CompileError
from ..flat import ir as F
from ..flat import names as N
from ..flat.evaluate import Undefined, evaluate
from ..flat.printer import expr as show
from ..structure.graph import IndexReduction, StateSelection
from ..structure.incidence import ContinuousSystem, _if_residuals, _residual
from .dae import INITIAL_FLAG, TERMINAL_FLAG, DaeSystem, InitialCondition, Row
from .symbolic import SymbolContext, to_sx


def reassemble(system: ContinuousSystem, red: IndexReduction, sel: StateSelection,
               aliases: dict, original: F.FlatModel, params: dict[str, float],
               derivatives: dict[str, str] | None = None,
               derivative_equations: dict | None = None) -> DaeSystem:
    """The DAE of the reduced system with the states of `sel` (see the module docstring);
    `derivatives` (x -> v) and `derivative_equations` (x -> the removed v = der(x)) are
    the derivative aliases (`structure.derivative_alias`)."""
    derivatives = derivatives or {}
    derivative_equations = derivative_equations or {}
    g = red.graph
    names = system.graph_names(g)
    syms = [ca.SX.sym(n) for n in names]
    t = ca.SX.sym("time")
    model = system.model
    pvars = [v for v in model.variables if v.variability in (F.Variability.PARAMETER,
                                                             F.Variability.CONSTANT)]
    discrete = [v for v in model.variables if v.variability is F.Variability.DISCRETE]
    inputs = [v for v in model.variables if v.causality is F.Causality.INPUT
              and v.variability is F.Variability.CONTINUOUS]
    p_names = [v.name for v in pvars] + [v.name for v in discrete] + [v.name for v in inputs]
    p_names.append(INITIAL_FLAG)  # the value of initial(): 1 only at initialization
    p_names.append(TERMINAL_FLAG)  # the value of terminal(): 1 only at the end
    p_syms = [ca.SX.sym(n) for n in p_names]
    symbols: dict[str, ca.SX] = {"time": t}
    symbols.update(zip(p_names, p_syms))
    symbols.update(zip(names, syms))
    ctx = SymbolContext(symbols, {f.name: f for f in model.functions}, initial=p_syms[-2],
                        terminal=p_syms[-1], objects=dict(model.external_objects))

    residuals: list[ca.SX] = []
    rows: list[Row] = []
    for i, eq in enumerate(system.equations):
        residuals.append(to_sx(eq.residual, ctx, eq.span))
        rows.append(Row(eq.text, eq.origin, eq.span, 0))
    # differentiated equations, appended by Pantelides in order (their source comes first)
    # the time derivative of a residual through the variables in it only (jtimes over
    # all of them cost O(variables) per equation: 0.5 s for a chain of 1000 dampers)
    der_sym = {syms[j].name(): (syms[j], syms[k]) for j, k in enumerate(g.var_to_der)
               if k is not None}
    for i in range(g.n_eqs):
        k = g.eq_to_diff[i] if i < len(g.eq_to_diff) else None
        if k is None:
            continue
        while len(residuals) <= k:
            residuals.append(None)
            rows.append(None)
        r = residuals[i]
        pairs = [der_sym[v.name()] for v in ca.symvar(r) if v.name() in der_sym]
        d = ca.jacobian(r, t)
        if pairs:
            d = ca.jtimes(r, ca.vertcat(*[a for a, _ in pairs]),
                          ca.vertcat(*[b for _, b in pairs])) + d
        residuals[k] = ca.simplify(d)
        src = rows[i]
        rows[k] = Row(src.text, src.origin, src.span, src.differentiated + 1)
    if any(r is None for r in residuals):
        raise CompileError("C601", "index reduction left an equation without a definition", None)

    states = list(sel.states)
    state_ders = [g.var_to_der[j] for j in states]
    taken = set(states) | set(state_ders)
    z_idx = [j for j in range(g.n_vars) if j not in taken]
    if len(residuals) + len(set(states) & set(state_ders)) != len(state_ders) + len(z_idx):
        raise CompileError(
            "C601", f"after index reduction there are {len(residuals)} equations for "
                    f"{len(state_ders) + len(z_idx)} unknowns", None)
    xd_syms, xd_names = _state_derivatives(states, state_ders, names, syms, residuals, rows,
                                           derivative_equations)
    x_sym = ca.vertcat(*[syms[j] for j in states]) if states else ca.SX(0, 1)
    xd_sym = ca.vertcat(*xd_syms) if states else ca.SX(0, 1)
    z_sym = ca.vertcat(*[syms[j] for j in z_idx]) if z_idx else ca.SX(0, 1)
    pre_p = ca.SX.sym("pre", len(p_names))
    index_of = {n: i for i, n in enumerate(p_names)}
    # the actions of when-clauses read pre(v) of a discrete variable as its value before
    # the event; elsewhere pre(v) is v (they are equal between events)
    action_ctx = SymbolContext(symbols, ctx.functions, relations=ctx.relations,
                               initial=ctx.initial, terminal=ctx.terminal, objects=ctx.objects,
                               pre=lambda n: pre_p[index_of[n]] if n in index_of
                               else symbols[n])
    # when-conditions read pre(v) too (edge(b) = b and not pre(b)); their relations are
    # the model's (one condition symbol per relation)
    cond_ctx = SymbolContext(symbols, ctx.functions, relations=ctx.relations,
                             initial=ctx.initial, terminal=ctx.terminal, pre=action_ctx.pre,
                             objects=ctx.objects,
                             _rel_memo=ctx._rel_memo)
    whens = _compile_whens(system.when_equations, cond_ctx, action_ctx,
                           [names[j] for j in states], p_names)
    definitions = _solved_together(
        tuple((index_of[d.name], to_sx(d.value, cond_ctx, d.span)) for d in system.definitions),
        p_syms)
    asserts = _compile_asserts(system.assertions, ctx)
    if ctx.relations and p_syms:
        # a when-condition's relation on pre(v) (`time >= pre(nextTimeEvent)`, the MSL's
        # CombiTimeTable) crosses zero between events, where pre(v) is v
        for r in ctx.relations:
            if ca.depends_on(r.indicator, pre_p):
                r.indicator = ca.substitute(r.indicator, pre_p, ca.vertcat(*p_syms))
    pre_starts: dict[str, F.Expr] = {}
    discrete_inits: list[str] = []
    inits = _initial_conditions(model, ctx, names, pre_starts, discrete_inits)
    c_sym = ca.vertcat(*[r.symbol for r in ctx.relations]) if ctx.relations else ca.SX(0, 1)

    start, start_sym = _start_values(model, params, ctx)
    bounds = _bounds(original, ctx)
    p_values = []
    for n in p_names:
        p_values.append(float(params.get(n, 0.0)))
    for i, n in enumerate(p_names):  # discrete variables start from their start values
        if n in start and n not in params:
            p_values[i] = start[n]
        if n in pre_starts:  # or from `initial equation pre(v) = e`
            try:
                p_values[i] = float(evaluate(pre_starts[n], lambda m: params[m]))
            except (Undefined, KeyError, TypeError, ValueError):
                pass  # not a parameter expression: the start value stays
    fixed_false = [v.name for v in pvars if v.binding is None and isinstance(
        v.attribute("fixed"), F.Lit) and v.attribute("fixed").value is False]
    # a discrete variable an initial equation gives (`initial equation c = integer(time)`,
    # or an `initial algorithm` that assigns it) is an unknown of the initial system, as a
    # fixed = false parameter is: solved at t0 with the continuous unknowns (spec 8.6)
    fixed_false += [n for n in discrete_inits if n not in fixed_false]
    outputs = _outputs(original, aliases, symbols)
    # the derivatives the model writes (der(x) of its states), as other tools record them
    outputs += [(names[j], (names[j], 1.0, 0.0)) for j in system.derivative_vars()]
    # and der(x) of a derivative alias v = der(x): v
    outputs += [(N.derivative(x), (v, 1.0, 0.0)) for x, v in derivatives.items()
                if v in symbols]
    units = {v.name: _unit(v) for v in original.variables if _unit(v)}
    descriptions = {v.name: v.description for v in original.variables if v.description}
    return DaeSystem(
        name=model.name, t=t, x=tuple(names[j] for j in states),
        xd=tuple(xd_names), x_sym=x_sym, xd_sym=xd_sym,
        z=tuple(names[j] for j in z_idx), z_sym=z_sym, p=tuple(p_names),
        p_sym=ca.vertcat(*p_syms) if p_syms else ca.SX(0, 1), p_values=tuple(p_values),
        residual=ca.vertcat(*residuals) if residuals else ca.SX(0, 1), rows=tuple(rows),
        relations=tuple(ctx.relations), c_sym=c_sym, initial_unknowns=tuple(fixed_false),
        initial_conditions=tuple(inits), start=start, start_sym=start_sym, bounds=bounds,
        output_names=tuple(n for n, _ in outputs),
        when_equations=system.when_equations, whens=tuple(whens), pre_p_sym=pre_p,
        definitions=definitions,
        asserts=tuple(asserts),
        experiment=model.experiment, units=units,
        descriptions=descriptions, graph_names=tuple(names), graph_syms=ca.vertcat(*syms),
        output_sources=tuple(src for _, src in outputs), n_parameters=len(pvars),
        x_nominal=_nominals(original, aliases, [names[j] for j in states], params),
    )


def _nominals(original: F.FlatModel, aliases: dict, states: list[str],
              params: dict[str, float]) -> tuple[float, ...]:
    """|nominal| of each state at the compiled parameter values, from the state or, when
    it has none, from a variable eliminated as its alias (a nominal is a magnitude, so
    the alias's sign does not matter); 1 where none is given or it is not a positive
    finite number (the tools' default, spec 4.9.3)."""
    by_name = {v.name: v for v in original.variables}
    members: dict[str, list[str]] = {}
    for n, a in aliases.items():
        if a.target is not None:
            members.setdefault(a.target, []).append(n)
    out = []
    for n in states:
        value = 1.0
        for m in (n, *sorted(members.get(n, ()))):
            v = by_name.get(m)
            e = v.attribute("nominal") if v is not None else None
            if e is None:
                continue
            try:
                x = abs(float(evaluate(e, lambda q: params[q])))
            except (Undefined, KeyError, TypeError, ValueError, ZeroDivisionError):
                continue
            if np.isfinite(x) and x > 0.0:
                value = x
                break
        out.append(value)
    return tuple(out)


def _state_derivatives(states, state_ders, names, syms, residuals, rows,
                       derivative_equations):
    """The symbols and names of the states' derivatives. A state whose derivative is
    itself a state (s and v of a derivative alias v = der(s)) gets its own symbol
    `der(s)` and the residual `der(s) - v` back (the DAE's x and xd are distinct
    unknowns; appended to `residuals` and `rows`)."""
    is_state = set(states)
    out_syms, out_names = [], []
    for j, k in zip(states, state_ders):
        if k not in is_state:
            out_syms.append(syms[k])
            out_names.append(names[k])
            continue
        name = N.derivative(names[j])
        d = ca.SX.sym(name)
        out_syms.append(d)
        out_names.append(name)
        residuals.append(d - syms[k])
        eq = derivative_equations.get(names[j])
        origin = eq.origin if eq is not None else F.EquationOrigin(F.OriginKind.DECLARED)
        rows.append(Row(f"{names[k]} = {name}", origin, eq.span if eq is not None else None, 0))
    return out_syms, out_names


def _unit(v: F.FlatVar) -> str:
    u = v.attribute("unit")
    return u.value if isinstance(u, F.Lit) and isinstance(u.value, str) else ""


def _solved_together(definitions: tuple, p_syms: list) -> tuple:
    """The discrete definitions with the defined variables they read replaced by their
    definitions, in dependency order: at an event they are one system, solved with the
    pre-values fixed (spec 8.6), so `n = if b and not pre(b) then pre(n) + 1 else pre(n)`
    sees the new b of `b = x > 0.5`. Evaluated side by side, n read the old b, and at the
    next step of the event iteration pre(b) was the new b: the edge was never seen. A
    cycle among them (no order exists) is left to the event iteration."""
    if len(definitions) < 2:
        return definitions
    row_of = {p_syms[k].name(): k for k, _ in definitions}
    expr = dict(definitions)
    reads = {k: {row_of[s.name()] for s in ca.symvar(e) if s.name() in row_of} - {k}
             for k, e in definitions}
    if not any(reads.values()):
        return definitions
    try:
        order = list(TopologicalSorter(reads).static_order())
    except CycleError:
        return definitions
    done: dict[int, ca.SX] = {}
    for k in order:
        e, ds = expr[k], sorted(reads[k])
        done[k] = ca.substitute([e], [p_syms[j] for j in ds], [done[j] for j in ds])[0] \
            if ds else e
    return tuple((k, done[k]) for k, _ in definitions)


def _start_values(model: F.FlatModel, params: dict[str, float],
                  ctx) -> tuple[dict[str, float], dict[str, ca.SX]]:
    """Start values (a) as numbers at the compiled parameter values, evaluated all at once
    (one CasADi function for all of them), and (b) as expressions of the parameters, so
    that a run with other parameter values guesses from them (`y(start = -L*cos(theta0))`).
    A start value that depends on unknowns or time is skipped: it is only a guess."""
    usable = [n for n in params if n in ctx.symbols]
    psyms = [ctx.symbols[n] for n in usable]
    # symbols are compared by name: ca.symvar returns new Python objects for them
    pnames = {s.name() for s in psyms}
    nctx = SymbolContext(ctx.symbols, ctx.functions, events=False, objects=ctx.objects)
    names, exprs = [], []
    for v in model.variables:
        s = v.attribute("start")
        if s is None:
            continue
        if isinstance(s, F.Lit) and isinstance(s.value, (int, float)):
            names.append(v.name)
            exprs.append(ca.SX(float(s.value)))
            continue
        try:
            sx = to_sx(s, nctx)
        except Exception:  # noqa: BLE001 - an odd start value is only a guess
            continue
        if all(x.name() in pnames for x in ca.symvar(sx)):
            names.append(v.name)
            exprs.append(sx)
    if not exprs:
        return {}, {}
    f = ca.Function("starts", [ca.vertcat(*psyms) if psyms else ca.SX(0, 1)],
                    [ca.vertcat(*exprs)])
    values = np.array(f(ca.DM([params[n] for n in usable]))).ravel()
    ok = [k for k, x in enumerate(values) if np.isfinite(x)]
    return ({names[k]: float(values[k]) for k in ok}, {names[k]: exprs[k] for k in ok})


def _bounds(original: F.FlatModel, ctx) -> tuple:
    """(name, min, max) of the continuous and discrete variables that have min or max
    attributes, each an SX of the parameters or None (checked at output points)."""
    out = []
    nctx = SymbolContext(ctx.symbols, ctx.functions, events=False, objects=ctx.objects)
    for v in original.variables:
        if v.variability in (F.Variability.PARAMETER, F.Variability.CONSTANT) \
                or v.type is F.BaseType.STRING:
            continue
        lo, hi = v.attribute("min"), v.attribute("max")
        if lo is None and hi is None:
            continue
        try:
            pair = [None if b is None else to_sx(b, nctx) for b in (lo, hi)]
        except Exception:  # noqa: BLE001 - a bound that cannot be built is not checked
            continue
        out.append((v.name, *pair))
    return tuple(out)


def _initial_conditions(model: F.FlatModel, ctx: SymbolContext, names,
                        pre_starts: dict[str, F.Expr],
                        discrete_inits: list[str]) -> list[InitialCondition]:
    """The initial equations and fixed starts of the continuous unknowns; `pre(v) = e` of
    a discrete variable v is not one of them: it gives v's value before the start
    (`pre_starts`), from which the discrete definitions and when-clauses go on. A
    discrete variable on the left of an initial equation `v = e` (an `initial algorithm`
    that assigns v gives one) is listed in `discrete_inits`: the equation determines it."""
    out = []
    discrete = {v.name for v in model.variables if v.variability is F.Variability.DISCRETE}
    for eq in model.initial_equations:
        match eq:
            case F.FlatEquation(lhs=F.Call(func="pre", args=(F.Var(name=n),)), rhs=r) \
                    if n in discrete:
                pre_starts[n] = r
            case F.FlatEquation(lhs=F.Var(name=n), rhs=r) if n in discrete \
                    and n not in discrete_inits and n in ctx.symbols:
                discrete_inits.append(n)
                out.append(InitialCondition(to_sx(_residual(eq.lhs, r), ctx, eq.span,
                                                  no_event=True),
                                            f"{n} = {show(r)}", eq.span, "initial equation"))
            # solved once, at the start: their relations make no events (no_event)
            case F.FlatEquation(lhs=l, rhs=r):
                out.append(InitialCondition(to_sx(_residual(l, r), ctx, eq.span, no_event=True),
                                            f"{show(l)} = {show(r)}", eq.span, "initial equation"))
            case F.FlatIfEquation():
                for res, text in _if_residuals(eq):
                    out.append(InitialCondition(to_sx(res, ctx, eq.span, no_event=True), text,
                                                eq.span, "initial equation"))
            case _:
                continue
    known = set(names)
    for v in model.variables:
        if v.variability is not F.Variability.CONTINUOUS or v.name not in known:
            continue
        fixed = v.attribute("fixed")
        start = v.attribute("start")
        if isinstance(fixed, F.Lit) and fixed.value is True:
            value = to_sx(start, ctx, v.span) if start is not None else ca.SX(0.0)
            out.append(InitialCondition(ctx.symbols[v.name] - value,
                                        f"{v.name} = {show(start) if start else '0'} (fixed start)",
                                        v.span, "fixed start"))
    return out


def _outputs(original: F.FlatModel, aliases: dict, symbols: dict[str, ca.SX]):
    """(name, source) of every result variable; `source` is (variable name, sign,
    constant): the value is sign * variable, or the constant when the name is None (so
    results are filled in by indexing, and their expressions built as one gather)."""
    out = []
    for v in original.variables:
        if v.type is F.BaseType.STRING or v.name.startswith("$"):
            continue  # (`$sample1`: the hidden counters of flat.sampling)
        if v.name in symbols:
            out.append((v.name, (v.name, 1.0, 0.0)))
        elif v.name in aliases:
            a = aliases[v.name]
            if a.target is None:
                out.append((v.name, (None, 0.0, a.constant)))
            else:
                out.append((v.name, (a.target, a.sign, 0.0)))
    return out


def _compile_whens(whens, ctx: SymbolContext, action_ctx: SymbolContext,
                   state_names: list[str], p_names: list[str]):
    """Each branch of each when-equation as (condition, actions, when index); the actions
    are compiled in `action_ctx` (pre() is the value before the event)."""
    out = []
    for group, w in enumerate(whens):
        for cond, body in w.branches:
            c = to_sx(cond, ctx, w.span)
            actions = []
            for eq in _without_ifs(body, p_names):
                match eq:
                    case F.FlatCallEquation(call=F.Call(func="reinit", args=(F.Var(name=n), e))):
                        if n not in state_names:
                            raise CompileError(
                                "C605", f"reinit({n}, ...): '{n}' is not a state of the "
                                        f"simulated model", eq.span,
                                hint="reinit applies to variables that appear differentiated "
                                     "and were selected as states")
                        actions.append(("reinit", state_names.index(n),
                                        to_sx(e, action_ctx, eq.span)))
                    case F.FlatEquation(lhs=F.Var(name=n), rhs=e) if n in p_names:
                        actions.append(("assign", p_names.index(n),
                                        to_sx(e, action_ctx, eq.span)))
                    case F.FlatCallEquation(call=F.Call(func="terminate", args=args)):
                        actions.append(("terminate", -1, _message(args[0])))
                    case F.FlatCallEquation():
                        continue  # assert inside when: not checked yet
                    case _:
                        raise CompileError(
                            "C605", "inside a when-equation only 'discrete = expression' and "
                                    "reinit(...) can be simulated yet", eq.span)
            out.append((c, tuple(actions), group))
    return out


def _without_ifs(body, p_names: list[str]) -> list:
    """The equations of a when-clause with its if-equations as assignments of
    if-expressions: `if c then a = e1; else a = e2; end if;` is `a = if c then e1 else
    e2`; a variable that a branch does not assign keeps its value there (pre(a), spec
    8.3.5: a when-clause assigns only what it names). Other equations pass unchanged."""
    out = []
    for eq in body:
        if not isinstance(eq, F.FlatIfEquation):
            out.append(eq)
            continue
        branches = [(c, _assigned(_without_ifs(b, p_names), p_names)) for c, b in eq.branches]
        else_ = _assigned(_without_ifs(eq.else_body, p_names), p_names)
        if branches and all(b is not None for _, b in branches) and else_ is not None:
            names = list(dict.fromkeys(n for _, b in [*branches, (None, else_)] for n in b))
            for n in names:
                keep = F.Call("pre", (F.Var(n),))
                value = else_.get(n, keep)
                for c, b in reversed(branches):
                    value = F.IfExp(c, b.get(n, keep), value)
                out.append(F.FlatEquation(F.Var(n), value, eq.origin, eq.span))
        else:
            out.append(eq)  # not assignments only: refused below, with its span
    return out


def _assigned(body, p_names: list[str]) -> dict[str, F.Expr] | None:
    """{name: value} of equations `v = e` of discrete variables, or None if the body
    has anything else."""
    out = {}
    for eq in body:
        match eq:
            case F.FlatEquation(lhs=F.Var(name=n), rhs=e) if n in p_names:
                out[n] = e
            case _:
                return None
    return out


def _message(e: F.Expr) -> str:
    return e.value if isinstance(e, F.Lit) and isinstance(e.value, str) else show(e)


@dataclass(frozen=True, slots=True)
class MessageTemplate:
    """An assert's message: text pieces and (value index, significant digits, Boolean)
    places; `values` the SX of the places (None without any)."""

    pieces: tuple
    values: ca.SX | None

    def text(self, numbers=()) -> str:
        out = []
        for p in self.pieces:
            if isinstance(p, str):
                out.append(p)
            else:
                k, digits, boolean = p
                x = float(numbers[k]) if len(numbers) > k else float("nan")
                out.append(("true" if x else "false") if boolean else f"{x:.{digits}g}")
        return "".join(out)


def _compile_asserts(asserts, ctx: SymbolContext):
    """assert(condition, message, level) equations: (condition, message, level, span),
    the message as a `MessageTemplate` (its String(...) parts evaluated when it fails)."""
    out = []
    for eq in asserts:
        call = eq.call
        if call.func != "assert":
            continue
        cond, msg, level = call.args
        c = to_sx(cond, ctx, eq.span, no_event=True)
        lv = level.index if isinstance(level, F.EnumLit) else 2
        out.append((c, _message_template(msg, ctx, eq.span), lv, eq.span))
    return out


def _message_template(e: F.Expr, ctx: SymbolContext, span) -> MessageTemplate:
    """A message `"x = " + String(x) + ...` as text with one place per String(...) part,
    and the values of those parts as SX (spec 3.7.1: String(r, significantDigits = 6))."""
    pieces: list[str | tuple[int, int, bool]] = []
    values: list[ca.SX] = []
    stack = [e]
    while stack:
        x = stack.pop()
        match x:
            case F.Binary(op="+", left=a, right=b):
                stack.extend((b, a))
            case F.Lit(value=str() as text):
                pieces.append(text)
            case F.Call(func="String", args=(v, *rest)):
                digits = 6
                if rest and isinstance(rest[0], F.Lit) and isinstance(rest[0].value, int):
                    digits = rest[0].value
                boolean = isinstance(v, (F.Unary, F.Binary)) and v.op in (
                    "<", "<=", ">", ">=", "==", "<>", "and", "or", "not")
                pieces.append((len(values), digits, boolean))
                values.append(to_sx(v, ctx, span, no_event=True))
            case _:
                pieces.append(show(x))
    return MessageTemplate(tuple(pieces), ca.vertcat(*values) if values else None)
