"""Initialization of a run: the consistent initial point (R703, R704, R707).

Consumes a `RunState` whose p holds the run's parameter values, and the variant's
`InitialSystem`; sets the state's x, xd, z, c and t (and the rows of p computed at
initialization, the `fixed = false` parameters), applies `when initial()` clauses, lets
the numeric state selection choose the states, and records the first point. The initial
system is solved by Newton (IPOPT as a fallback), or without a solve when each initial
condition fixes one state by parameters (`InitialSystem.direct`); the relations are
iterated until they agree with the solution.
"""

from __future__ import annotations

import warnings

import casadi as ca
import numpy as np

from ..diagnostics import Note
from ..errors import SimulationError, SimulationWarning
from .events import (apply_event, conditions_from, define_discrete, initial_whens,
                     resolve_algebraics)
from .integrate import switch_states
from .model import call
from .record import record_point
from .simulate import RunState, raise_not_finite


def initialize(st: RunState) -> None:
    """Find the initial point and record it (see the module docstring)."""
    v, t0 = st.variant, st.options.start_time
    _check_square(st)
    extra = v.init.start_value_states
    if extra:
        shown = ", ".join(extra[:6])
        more = f" and {len(extra) - 6} more" if len(extra) > 6 else ""
        warnings.warn(f"states without initial condition start from their start values: "
                      f"{shown}{more}", stacklevel=4)
    g = v.start_guess
    guess = np.concatenate([g if isinstance(g, np.ndarray) else call(g, st.p),
                            st.p[list(v.init.param_unknowns)]])
    w = guess
    # initial() is true while the initial system is solved (spec 3.7.5), and pre(v) of a
    # discrete variable is its start value there (spec 8.6), not the value of the last
    # sweep (PartialFriction's `pre(mode) == Backward ... or initial() and w < 0`)
    pre = st.p.copy()
    if v.initial_index is not None:
        st.p[v.initial_index] = 1.0
    c = conditions_from(st, w, t0, None)
    nx, nz = v.nx, v.nz
    pu = list(v.init.param_unknowns)
    for _ in range(20):
        w = _solve(st, w, c, t0)
        if pu:  # the relations and definitions read them (a counter set from time)
            st.p = st.p.copy()
            st.p[pu] = w[2 * nx + nz:]
        c_new = conditions_from(st, w, t0, c)
        # discrete variables defined outside when follow the relations (and may change
        # what the continuous equations give: solve again until both settle)
        st.c, st.t = c_new, t0
        defined = define_discrete(st, w[:nx], w[nx:2 * nx], w[2 * nx:2 * nx + nz], pre)
        if np.array_equal(c_new, c) and not defined:
            break
        c = c_new
    else:
        raise SimulationError("R707", "the event iteration at initialization did not "
                                      "converge", None, time=t0)
    if v.init.direct is None:
        _warn_far_from_guess(st, guess, w)
    st.x, st.xd, st.z = w[:nx], w[nx:2 * nx], w[2 * nx:2 * nx + nz]
    for k, i in enumerate(v.init.param_unknowns):
        st.p[i] = w[2 * nx + nz + k]
    st.c, st.t = c, t0
    # a sample() tick at the start time acts right after initialization (sample() is
    # false during it): an event iteration that rises from the initialization's values
    ticks = v.initial_index is not None and any(c.tick for c in v.whens)
    was = st.p.copy() if ticks else None
    if v.initial_index is not None:
        st.p[v.initial_index] = 0.0
        if v.f_defs is not None:
            # the discrete variables defined with initial() take their values after the
            # initialization, with pre(v) the initialized values (a clutch that starts
            # sliding backward: startBackward is true at initialization, then false in
            # mode Backward)
            resolve_algebraics(st)
            apply_event(st, before_p=was)
    initial_whens(st)
    if ticks and v.f_defs is None:
        apply_event(st, before_p=was)
    switch_states(st, initial=True)
    record_point(st)


# a guess is "far" from the solution when they differ by more than this fraction of the
# larger of the two (a change of sign always is): the pendulum given y(start = -0.5) for
# an angle of 2.5 rad (y = +0.80) converged to y = -0.80, the other branch (0.375)
FAR_FROM_GUESS = 0.25


def _init_names(st: RunState) -> list[str]:
    d, init = st.variant.dae, st.variant.init
    return [*d.x, *d.xd, *d.z, *(d.p[i] for i in init.param_unknowns)]


def _warn_far_from_guess(st: RunState, guess: np.ndarray, w: np.ndarray) -> None:
    """R714: the iteration variables of the initial system (the unknowns of its nonlinear
    blocks, whose start values are guesses) that ended far from a nonzero start value
    the model gives (a zero start says 'no idea'); the ones that moved most first.

    A literal start is written for the model's own parameter values: when this run
    overrides parameters, the solution it meant moves with them (a longer pendulum, a
    heavier boat) while the literal stays, so then only a change of sign (another
    branch) warns. A start given by an expression of parameters follows the run's
    values and is held to the full rule."""
    plan = st.variant.init_plan()
    if plan is None:
        return
    d, names = st.variant.dae, _init_names(st)
    n_par = d.n_parameters
    overridden = not np.array_equal(st.p[:n_par], np.asarray(d.p_values[:n_par], dtype=float),
                                    equal_nan=True)
    far = []
    for j in plan.iteration:
        s, x = guess[j], w[j]
        if names[j] not in d.start or s == 0.0 or abs(x - s) <= 1e-8:
            continue
        moved = abs(x - s) / max(abs(s), abs(x))
        sym = d.start_sym.get(names[j])
        literal = sym is None or sym.is_constant()
        if overridden and literal and np.sign(x) == np.sign(s):
            continue
        if moved > FAR_FROM_GUESS:
            far.append((moved, names[j], s, x))
    if not far:
        return
    far.sort(key=lambda f: (-f[0], f[1]))
    shown = ", ".join(f"{n} from {s:.4g} to {x:.4g}" for _, n, s, x in far[:6])
    more = f" and {len(far) - 6} more" if len(far) > 6 else ""
    warnings.warn(SimulationWarning(
        "R714", f"initialization converged far from the start values (guesses): {shown}"
                f"{more}; this may be another solution than the one meant (give start "
                f"values closer to it)"), stacklevel=4)


def _check_square(st: RunState) -> None:
    """R703 when the initial system has more or fewer equations than unknowns."""
    init = st.variant.init
    if init.ok:
        return
    n_eq, n_unk = init.counts
    what = "more" if n_eq > n_unk else "fewer"
    notes = [Note(f"{ic.kind}: {ic.text}", ic.span) for ic in init.conditions]
    raise SimulationError(
        "R703", f"the initial system has {n_eq} equations for {n_unk} unknowns "
                f"({what} initial conditions than states)", None,
        hint="remove 'fixed = true' or initial equations for variables that are not "
             "independent" if n_eq > n_unk else
             "add initial equations or 'fixed = true' start values", notes=notes[:12],
        time=st.options.start_time)


def _solve(st: RunState, w: np.ndarray, c: np.ndarray, t: float) -> np.ndarray:
    """The solution of the initial system from the guess w, with conditions c: the
    explicit equations evaluated in BLT order first (an equation affine in its unknown
    needs no iteration, and a Newton step from zero guesses can leave the domain of the
    next one: `u = 1 - time; y = sqrt(u)`), then Newton on the whole system from there."""
    v = st.variant
    init = v.init
    par = np.concatenate([st.p, c, [t]])
    if not init.w.shape[0]:
        return w
    if init.direct is not None:
        # the states from their conditions, then the explicit solution: exact by
        # construction (no solver, nothing printed), so only its values are checked
        x0 = call(init.direct, par)
        sol = np.concatenate([x0, call(v.f_w, x0, st.p, c, np.array([t]))])
        if np.all(np.isfinite(sol)):
            return sol
        w = sol
    with st.log.capture():
        if init.direct is None:
            w = _explicit_guess(st, w, par)
            solver = v.init_solver()
            if solver is None:
                _singular(st, t)
            sol = np.array(solver(w, par)).ravel()
        res = call(init.residual, sol, par)
        if not np.all(np.isfinite(res)) or np.max(np.abs(res), initial=0.0) > 1e-6:
            sol = _fallback(init.residual, w, par)
            res = np.array(init.residual(sol, par)).ravel()
    if not np.all(np.isfinite(res)) or np.max(np.abs(res), initial=0.0) > 1e-6 \
            or not np.all(np.isfinite(sol)):
        _not_finite(st, w, par, t)
        _failed(st, res, t)
    return sol


def _explicit_guess(st: RunState, w: np.ndarray, par: np.ndarray) -> np.ndarray:
    """w with its explicit unknowns computed in BLT order; where that gives a value that
    is not finite (from the guess of an iteration variable), the guess is kept."""
    plan = st.variant.init_plan()
    if plan is None:
        return w
    better = call(plan.explicit, w, par)
    return np.where(np.isfinite(better), better, w)


def _not_finite(st: RunState, w: np.ndarray, par: np.ndarray, t: float) -> None:
    """R710 when the explicit equations, evaluated in BLT order from w, give a value that
    is not finite: the first one in that order (the others follow from it)."""
    plan = st.variant.init_plan()
    if plan is None:
        return
    values = call(plan.explicit, w, par)
    bad = [j for j in plan.order if not np.isfinite(values[j])]
    if bad:
        raise_not_finite(st, _init_names(st)[bad[0]], values[bad[0]],
                         _equation(st, plan.row_of[bad[0]]), t, "at initialization")


def _equation(st: RunState, row: int) -> tuple[str, object]:
    """(text, span) of row `row` of the initial system: F, then the initial conditions."""
    rows, ics = st.variant.dae.rows, st.variant.init.conditions
    if row < len(rows):
        return rows[row].text, rows[row].span
    k = row - len(rows)
    if k < len(ics):
        return ics[k].text, ics[k].span
    extra = st.variant.init.start_value_states
    return (extra[k - len(ics)], None) if k - len(ics) < len(extra) else ("", None)


def _singular(st: RunState, t: float) -> None:
    """R704 for a structurally singular initial system: the first equation that does
    not depend on any unknown (`y = y + 1`), else the first one."""
    init = st.variant.init
    sp = ca.jacobian(init.g, init.w).sparsity()
    counts = np.bincount(np.array(sp.row(), dtype=int), minlength=init.g.shape[0])
    empty = [i for i in range(init.g.shape[0]) if counts[i] == 0]
    text, span = _equation(st, empty[0] if empty else 0)
    raise SimulationError(
        "R704", f"initialization failed: the initial system is singular; the equation "
                f"'{text}' determines no unknown", span,
        hint="an equation that cancels to a constant, or two equations for the same "
             "unknowns", time=t, variables=[text])


def _failed(st: RunState, res: np.ndarray, t: float) -> None:
    """R704, naming the equation or initial condition with the largest residual."""
    worst = int(np.argmax(np.abs(np.nan_to_num(res, nan=np.inf))))
    text, span = _equation(st, worst)
    raise SimulationError(
        "R704", f"initialization failed: the equation '{text}' cannot be satisfied "
                f"(residual {res[worst]:.3g})", span,
        hint="check start values, 'fixed = true' settings and initial equations for "
             "conflicts", time=t, variables=[text])


def _fallback(residual: ca.Function, w: np.ndarray, par: np.ndarray) -> np.ndarray:
    """The initial system as a feasibility problem for IPOPT (when Newton fails)."""
    x = ca.SX.sym("w", w.shape[0])
    g = residual(x, ca.DM(par))
    try:
        solver = ca.nlpsol("init_nlp", "ipopt", {"x": x, "f": 0, "g": g},
                           {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes"})
        sol = solver(x0=w, lbg=0, ubg=0)
        return np.array(sol["x"]).ravel()
    except Exception:  # noqa: BLE001 - the caller reports the failure with names
        return w
