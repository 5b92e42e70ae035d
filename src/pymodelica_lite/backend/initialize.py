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
from ..errors import SimulationError
from .events import conditions_from, define_discrete, initial_whens
from .integrate import switch_states
from .model import call
from .record import record_point
from .simulate import RunState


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
    w = np.concatenate([v.start_guess, st.p[list(v.init.param_unknowns)]])
    c = conditions_from(st, w, t0, None)
    nx, nz = v.nx, v.nz
    for _ in range(20):
        w = _solve(st, w, c, t0)
        c_new = conditions_from(st, w, t0, c)
        # discrete variables defined outside when follow the relations (and may change
        # what the continuous equations give: solve again until both settle)
        st.c, st.t = c_new, t0
        defined = define_discrete(st, w[:nx], w[nx:2 * nx], w[2 * nx:2 * nx + nz], st.p)
        if np.array_equal(c_new, c) and not defined:
            break
        c = c_new
    else:
        raise SimulationError("R707", "the event iteration at initialization did not "
                                      "converge", None, time=t0)
    st.x, st.xd, st.z = w[:nx], w[nx:2 * nx], w[2 * nx:2 * nx + nz]
    for k, i in enumerate(v.init.param_unknowns):
        st.p[i] = w[2 * nx + nz + k]
    st.c, st.t = c, t0
    initial_whens(st)
    switch_states(st, initial=True)
    record_point(st)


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
    """The solution of the initial system from the guess w, with conditions c."""
    v = st.variant
    init = v.init
    par = np.concatenate([st.p, c, [t]])
    if not init.w.shape[0]:
        return w
    if init.direct is not None:
        x0 = call(init.direct, par)
        sol = np.concatenate([x0, call(v.f_w, x0, st.p, c, np.array([t]))])
    else:
        sol = np.array(v.init_solver()(w, par)).ravel()
    res = call(init.residual, sol, par)
    if not np.all(np.isfinite(res)) or np.max(np.abs(res), initial=0.0) > 1e-6:
        sol = _fallback(init.residual, w, par)
        res = np.array(init.residual(sol, par)).ravel()
    if not np.all(np.isfinite(res)) or np.max(np.abs(res), initial=0.0) > 1e-6:
        _failed(st, res, t)
    return sol


def _failed(st: RunState, res: np.ndarray, t: float) -> None:
    """R704, naming the equation or initial condition with the largest residual."""
    rows, ics = st.variant.dae.rows, st.variant.init.conditions
    worst = int(np.argmax(np.abs(np.nan_to_num(res, nan=np.inf))))
    where = rows[worst] if worst < len(rows) else None
    text = where.text if where else (ics[worst - len(rows)].text
                                     if worst - len(rows) < len(ics) else "")
    raise SimulationError(
        "R704", f"initialization failed: the equation '{text}' cannot be satisfied "
                f"(residual {res[worst]:.3g})", where.span if where else None,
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
