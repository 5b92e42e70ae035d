"""Events of a run: crossings, when-clauses, the event iteration (R705, R707).

Consumes a `RunState` and its variant's indicator, when-clause and residual functions;
updates the state. Events are driven here, not by CasADi's event support
(notes/casadi-3.8.md lists the cases where it fails): relations are held constant during
a window; after each window the indicators are checked at every output point
(`first_event`); at a sign change the crossing is located by an Illinois-type secant
search on re-integrations over the last interval (`handle_event`), the state is taken at
the left limit, conditions are updated, when-clauses applied (reinit, discrete
assignments, terminate), the event iteration repeated until no condition changes, the
algebraic variables re-solved, and the run continues. `when initial()` clauses act at
initialization (`initial_whens`), `when terminal()` ones at the end (`finish`).
"""

from __future__ import annotations

import math
import warnings

import casadi as ca
import numpy as np

from ..errors import SimulationError, SimulationWarning
from .integrate import state_at
from .model import call, call_padded
from .record import record_point
from .simulate import RunState
from .symbolic import STEP_OPS, crossing_offset, relation_value, relation_values, value_after


# an indicator within this of zero has not crossed it: rounding noise of a quantity that
# is exactly zero in exact arithmetic (first_event, handle_event, _conditions_at_state)
NUMERICAL_ZERO = 1e-12


def _near_zero(v, g: np.ndarray) -> np.ndarray:
    """Which indicators are within NUMERICAL_ZERO of zero (a crossing is detected only
    beyond it); never a held step (floor, ceil, trunc: its indicator is its argument)."""
    steps = np.array([r.op in STEP_OPS for r in v.dae.relations], dtype=bool)
    if len(v.time_events):  # nor a time event: time - T is exactly zero at its instant
        steps = steps | v.time_events
    steps = steps.reshape(-1, *([1] * (np.ndim(g) - 1)))  # g: one value or a column per point
    return (np.abs(g) <= NUMERICAL_ZERO) & ~steps


def conditions_from(st: RunState, w: np.ndarray, t: float, c_old: np.ndarray | None) -> np.ndarray:
    """The relations at w = (x, xd, z, ...) and t, evaluated with conditions `c_old`."""
    v = st.variant
    if v.nc == 0:
        return np.zeros(0)
    nx, nz = v.nx, v.nz
    c = c_old if c_old is not None else np.zeros(v.nc)
    g = np.array(v.f_ind(w[:nx], w[nx:2 * nx], w[2 * nx:2 * nx + nz], st.p, c, t)).ravel()
    return np.array([relation_value(r.op, gi) for r, gi in zip(v.dae.relations, g)])


def first_event(st: RunState, xs, zs, t0: float, h: float, n: int) -> int | None:
    """The first of the window's n output points where a relation differs from c (the
    indicators at all points in one mapped call) in a way that matters. A crossing that
    changes nothing at that point (`_inert`: the relation is read by no equation,
    indicator, output or assertion, and the discrete definitions and when-conditions
    keep their values with it: a break-away test `sa > tau0_max` of a clutch that is
    sliding) is no event: the relation takes its new value there and the search goes
    on. Locating it and running an event iteration that changes nothing cost about half
    of CoupledClutches' run (27 of its 53 events)."""
    v = st.variant
    if v.nc == 0:
        return None
    nx = v.nx
    # all the points in one mapped call (point by point, 500 points of a rectifier cost
    # 20 times its integration)
    ts = t0 + h * np.arange(1, n + 1) / n
    g = call_padded(v, "indicators", v.f_ind,
                    [xs, zs[:nx], zs[nx:], np.tile(st.p, (n, 1)).T, np.tile(st.c, (n, 1)).T,
                     ts.reshape(1, -1)], v.nc, n)
    noise = _near_zero(v, g)
    values = np.array([relation_values(r.op, g[k]) for k, r in enumerate(v.dae.relations)])
    start = 0
    while True:
        changed = ((values[:, start:] != st.c[:, None]) & ~noise[:, start:]).any(axis=0)
        hit = np.flatnonzero(changed)
        if not len(hit):
            return None
        k = start + int(hit[0])
        flipped = (values[:, k] != st.c) & ~noise[:, k]
        if not _inert(st, flipped, values[:, k], xs[:, k], zs[:nx, k], zs[nx:, k], ts[k]):
            return k
        st.c = st.c.copy()
        st.c[flipped] = values[flipped, k]
        st.stats.inert_crossings += int(np.count_nonzero(flipped))
        start = k + 1


def relation_use(v) -> tuple[np.ndarray, bool]:
    """(which relations the residual, the indicators, the outputs or the assertions read
    by their condition symbols; whether the discrete definitions or the when-conditions
    read the continuous unknowns or time other than through relations), once per
    variant."""
    use = v.built.relation_use
    if use is None:
        d = v.dae
        args = [d.x_sym, d.xd_sym, d.z_sym, d.p_sym, d.c_sym, d.t]
        exprs = [v.f_res(*args), v.f_ind(*args), v.f_out(*args),
                 *(a.condition(*args) for a in v.asserts)]
        names = {s.name() for e in exprs for s in ca.symvar(e)}
        read = np.array([r.symbol.name() in names for r in d.relations], dtype=bool)
        continuous = {s.name() for s in ca.symvar(ca.vertcat(d.x_sym, d.xd_sym, d.z_sym,
                                                               d.t))}
        pre = ca.SX.sym("pre", d.p_sym.shape[0])
        discrete = [w.condition(*args, pre) for w in v.whens]
        if v.f_defs is not None:
            discrete.append(v.f_defs(*args, pre))
        direct = any(s.name() in continuous for e in discrete for s in ca.symvar(e))
        use = v.built.relation_use = (read, direct)
    return use


def _inert(st: RunState, flipped: np.ndarray, c_new: np.ndarray, x, xd, z, t: float) -> bool:
    """Whether the relations `flipped` taking the values `c_new` (the others as they are)
    at the point (x, xd, z, t) change nothing: no equation, indicator, output or
    assertion reads them, the discrete definitions keep their values, and no
    when-condition rises (the event iteration there would end at once)."""
    read, direct = relation_use(st.variant)
    if direct or np.any(read & flipped):
        return False
    v = st.variant
    c = np.where(flipped, c_new, st.c)
    if v.f_defs is not None:
        values = np.array(v.f_defs(x, xd, z, st.p, c, t, st.p)).ravel()
        if not np.array_equal(values, st.p[v.def_rows]):
            return False
    for clause in v.whens:
        was = _condition(clause, x, xd, z, st.p, st.c, t, st.p)
        now = _condition(clause, x, xd, z, st.p, c, t, st.p)
        if np.any(now != was):
            return False
    return True


def handle_event(st: RunState, t_a: float, t_b: float) -> None:
    """Locate the first crossing in (t_a, t_b], then apply the event. The search starts
    from (xd, z) solved again at t_a: an output point of IDAS is interpolated, its
    algebraic values consistent only to about the tolerance times their scale, and a
    restart from there can fail its first error test for ever (CharacteristicIdealDiodes
    at t = 0.5: the residual 6.5e-7, in a current of amplitude 1e4 passing zero)."""
    v = st.variant
    if v.explicit_w is None:
        resolve_algebraics(st)
    x_a, xd_a, z_a = st.x, st.xd, st.z

    def indicator_values(t):
        x, xd, z = state_at(st, t_a, x_a, xd_a, z_a, t)
        return np.array(v.f_ind(x, xd, z, st.p, st.c, t)).ravel()

    g_a = np.array(v.f_ind(x_a, xd_a, z_a, st.p, st.c, t_a)).ravel()
    g_b = indicator_values(t_b)
    near = _near_zero(v, g_b)
    flipped = [i for i, r in enumerate(v.dae.relations)
               if relation_value(r.op, g_b[i]) != st.c[i] and not near[i]]
    # locate each flipped indicator's crossing; the earliest one is the event
    best_t = t_b
    for i in flipped:
        best_t = min(best_t, _crossing(st, i, indicator_values, t_a, t_b, g_a[i], g_b[i]))
    st.x, st.xd, st.z = state_at(st, t_a, x_a, xd_a, z_a, best_t)
    st.t = best_t
    times = st.recording.times
    if not (times and best_t - times[-1] <= 1e-14 * max(1.0, abs(best_t))):
        record_point(st)  # left limit (an event at an output point has it already)
    # a flipped relation whose indicator is at zero with zero rate (a ball dropped from
    # h = 0 at rest) takes the side it was seen on at t_b: else nothing would change at
    # this instant and the run would find the same event again, for ever
    # (at the left point itself, whatever its rate: it did not leave the switching point)
    ahead = ({i: relation_value(v.dae.relations[i].op, g_b[i]) for i in flipped},
             best_t <= t_a)
    left = (st.p.copy(), st.c.copy())
    apply_event(st, ahead)
    _check_chattering(st, left)
    record_point(st)  # right limit
    st.stats.events += 1
    st.stats.event_times.append(best_t)


def _crossing(st: RunState, i: int, indicator_values, t_a: float, t_b: float,
              g_a: float, g_b: float) -> float:
    """The crossing of relation i in (t_a, t_b]. When the left point already lies on the
    far side up to rounding (an event's restart just below a switching point: the ball
    leaves h = -1e-13 upwards), the interval is sampled for a point on the held side
    first, else the secant would 'find' the crossing at t_b (0.02 s late, measured)."""
    v = st.variant
    op, held = v.dae.relations[i].op, st.c[i]
    k = crossing_offset(op, held, g_b)
    if len(v.time_events) and v.time_events[i]:
        # a time event (`time >= T_start`, a sample() tick): its indicator is a function
        # of time alone here, so its instant is found on it, with no integration
        x, xd, z = st.x, st.xd, st.z

        def g(t):
            return float(np.array(v.f_ind(x, xd, z, st.p, st.c, t)).ravel()[i]) - k

        g_a = g(t_a)
        if g_a != 0 and math.copysign(1, g_a) == math.copysign(1, g_b - k):
            return t_a  # already due at the left point (a restart just past the tick)
        return _locate(g, t_a, t_b, g_a, g_b - k)
    if relation_value(op, g_a) != held:
        # from just after t_a (where g has moved twice its distance from zero at its
        # rate) in doubling steps, to a point on the held side, then on to the far side
        dg = float(np.array(v.f_dind(st.x, st.xd, st.z, st.p, st.c, t_a)).ravel()[i])
        # its distance from the switching point: from the bound of the held interval
        # for a step (integer(u) just below 66 after the event that made it 66: its
        # argument, 66 away from zero, asked for a step past t_b, and the event was
        # found at t_a again and again, for ever: AD_DA_conversion)
        gap = abs(g_a - crossing_offset(op, held, g_a))
        step = 2 * gap / abs(dg) if dg else 0.0
        step = max(step, 1e-12 * max(1.0, abs(t_a)))
        prev, g_prev, seen_held = t_a, g_a, False
        while True:
            t = min(t_a + step, t_b)
            g = indicator_values(t)[i] if t < t_b else g_b
            if relation_value(op, g) == held:
                seen_held = True
            elif seen_held:
                return _locate(lambda s: indicator_values(s)[i] - k, prev, t,
                               g_prev - k, g - k)
            else:
                return t_a  # it never left the switching point: the event is now
            if t >= t_b:
                return t_b
            prev, g_prev, step = t, g, 2 * step
    return _locate(lambda t: indicator_values(t)[i] - k, t_a, t_b, g_a - k, g_b - k)


def _check_chattering(st: RunState, left: tuple) -> None:
    """R712: a when-clause that acted at this event with a reinit of a state its
    condition reacts to, and whose condition is still true right after (the ball at
    rest: h < 0 stays true, so no new edge, and the ball falls through the floor). By
    the Modelica semantics the run goes on (a warning); `stop_on_chattering` ends it
    here instead, like terminate()."""
    v = st.variant
    for k, clause in enumerate(v.whens):
        reinits = [index for kind, index, _ in clause.actions if kind == "reinit"]
        if not reinits:
            continue
        args = (st.xd, st.z)
        was = _condition(clause, st.x, *args, left[0], left[1], st.t, left[0]).any()
        now = _condition(clause, st.x, *args, st.p, st.c, st.t, st.p).any()
        if was or not now or not _reacts_to(v, k, reinits):
            continue
        text = v.dae.when_equations[clause.group]
        where = f" ({text.span})" if text.span else ""
        message = (f"the when-condition{where} is still true right after its reinit at "
                   f"t = {st.t:.6g}: it cannot become true again, so it will not act again "
                   f"(a bouncing ball at rest falls through the floor from here)")
        if st.options.stop_on_chattering:
            st.terminated = message + "; the run stops here (stop_on_chattering)"
        warnings.warn(SimulationWarning("R712", message), stacklevel=5)


def _condition(clause, *args) -> np.ndarray:
    """The values of a when-condition (one for a scalar, one per element of a vector
    condition `when {c1, c2}`) as Booleans."""
    return np.array(clause.condition(*args), dtype=float).ravel() != 0.0


def _reacts_to(v, k: int, states: list[int]) -> bool:
    """Whether clause k's condition depends on one of `states` through the indicators
    of its relations or their rates (h < 0 reacts to v: der(h) = v): a condition like
    `time > 1` that stays true after its reinit is not chattering."""
    d = v.dae
    cond = d.whens[k][0]
    rels = [i for i in range(d.c_sym.shape[0]) if ca.depends_on(cond, d.c_sym[i])]
    names = set()
    for i in rels:
        names |= {s.name() for s in ca.symvar(d.relations[i].indicator)}
    # one step through the equations: the derivatives of the states named, and what
    # the equations that contain those derivatives use
    ders = {d.xd[j] for j, n in enumerate(d.x) if n in names}
    for row in range(d.residual.shape[0]):
        used = {s.name() for s in ca.symvar(d.residual[row])}
        if used & ders:
            names |= used
    return any(d.x[j] in names for j in states)


def apply_event(st: RunState, ahead: tuple[dict[int, float], bool] | None = None,
                before_p: np.ndarray | None = None) -> None:
    """The event iteration at the current instant (spec 8.6): each step evaluates the
    when-conditions on the discrete values and relations at its start, with pre(v) the
    values at the start of the step before (so that edge(b), and a condition on a
    variable assigned at this event, are seen), acts on those that rose since the step
    before, and goes on until nothing fires and no relation changes (R707 after 50).
    `ahead`: (values of relations, whatever their rate) for relations at zero that take
    the side they were seen on (see handle_event). `before_p`: the discrete values the
    first step rises from, when not the current ones (the initialization's, for a
    sample() tick at the start time)."""
    before = (st.p.copy(), st.c, st.p.copy())  # (values, relations, pre-values)
    if before_p is not None:
        before = (before_p, st.c, before_p)
    for _ in range(50):
        c_new = _conditions_at_state(st, ahead)
        changed = not np.array_equal(c_new, st.c)
        st.c = c_new
        now = (st.p.copy(), st.c, before[0])
        fired = fire_whens(st, before, now)
        defined = define_discrete(st, st.x, st.xd, st.z, now[0])
        fired = defined or fired
        before = now
        if fired or changed:
            resolve_algebraics(st)
        if defined:
            _settle_mixed(st, now[0], ahead)
        if not changed and not fired:
            break
        if not fired and np.array_equal(_conditions_at_state(st, ahead), st.c):
            break
    else:
        raise SimulationError("R707", f"the event iteration at t = {st.t:.6g} did not "
                                      f"converge", None, time=st.t)
    _advance_ticks(st, ahead)


def _advance_ticks(st: RunState, ahead) -> None:
    """After the event iteration at a sample() tick (flat.sampling): the counters of
    the ticks that are due move on, so that sample() is false again from this instant
    on; the relations, the discrete definitions and the continuous unknowns follow
    (without acting on when-clauses: the instant is over for them)."""
    v = st.variant
    due = [c for c in v.whens if c.tick]
    if not due:
        return
    args = (st.x, st.xd, st.z, st.p, st.c, st.t, st.p)
    acting = [c for c in due if _condition(c, *args).any()]
    if not acting:
        return
    new_p = st.p.copy()
    for clause in acting:
        for kind, index, fn in clause.actions:
            new_p[index] = float(fn(*args))
    st.p = new_p
    st.c = _conditions_at_state(st, ahead)
    define_discrete(st, st.x, st.xd, st.z, st.p)
    resolve_algebraics(st)


def _settle_mixed(st: RunState, pre: np.ndarray,
                  ahead: tuple[dict[int, float], bool] | None) -> None:
    """The mixed system of one step of the event iteration: with pre(v) held at `pre`,
    the discrete variables defined by equations, the relations and the continuous
    unknowns are solved together, by sweeps until the discrete values and relations
    agree with the continuous solution. Without it pre(v) would advance between a
    discrete sweep and the continuous solve that answers it, and a friction element that
    comes to rest would cycle between `locked` and `startForward` for ever (R707 in
    CoupledClutches): its break-away test `sa > tau0_max` read the sa of the sliding
    mode of the step before."""
    v = st.variant
    for _ in range(20):
        c_new = _conditions_at_state(st, ahead)
        if v.nc:
            # a relation at its switching point keeps the side chosen at the start of the
            # step: its side after the instant follows the rate, and the rate follows the
            # discrete values (a thermostat at its threshold: heating, the temperature
            # rises; off, it falls), so re-deciding it here would never settle
            g = np.array(v.f_ind(st.x, st.xd, st.z, st.p, st.c, st.t)).ravel()
            dg = np.array(v.f_dind(st.x, st.xd, st.z, st.p, st.c, st.t)).ravel()
            steps = np.array([r.op in STEP_OPS for r in v.dae.relations], dtype=bool)
            at_switch = (np.abs(g) <= 1e-9 * (1.0 + np.abs(dg))) & ~steps
            c_new[at_switch] = st.c[at_switch]
        relations_moved = not np.array_equal(c_new, st.c)
        st.c = c_new
        if not define_discrete(st, st.x, st.xd, st.z, pre) and not relations_moved:
            return
        resolve_algebraics(st)
    raise SimulationError("R707", f"the event iteration at t = {st.t:.6g} did not converge "
                                  f"(the discrete equations and the continuous ones do not "
                                  f"settle together)", None, time=st.t)


def _conditions_at_state(st: RunState,
                         ahead: tuple[dict[int, float], bool] | None = None) -> np.ndarray:
    """The relations just after the current instant: an indicator that is zero up to
    the root-finding accuracy takes the side it is moving to (else a bouncing ball
    would see a second event right after the first, when h leaves zero again); one of
    `ahead` = (values, any rate) that is at zero with zero rate (or any rate) takes the
    value given there."""
    v = st.variant
    if v.nc == 0:
        return np.zeros(0)
    args = (st.x, st.xd, st.z, st.p, st.c, st.t)
    g = np.array(v.f_ind(*args)).ravel()
    dg = np.array(v.f_dind(*args)).ravel()
    out = np.array([value_after(r.op, gi, di) for r, gi, di in zip(v.dae.relations, g, dg)])
    # an indicator that is zero up to rounding and does not move (the relations of an
    # idle clutch: sa = 1e-38, w_rel = 1e-27) keeps its value: else it flips on noise at
    # every event and every output point (hundreds of empty events in CoupledClutches)
    # (an exact zero is a value, not noise: a counter at its limit, `count >= nperiod` in
    # Pulse, switches its relation as it always did)
    still = _near_zero(v, g) & (g != 0.0) & (np.abs(dg) <= NUMERICAL_ZERO)
    out[still] = st.c[still]
    values, any_rate = ahead if ahead is not None else ({}, False)
    for i, value in values.items():
        # (a step's switching points are the integers its argument crosses)
        gap = g[i] - round(g[i]) if v.dae.relations[i].op in STEP_OPS else g[i]
        if abs(gap) <= 1e-9 * (1.0 + abs(dg[i])) and (any_rate or abs(dg[i]) <= 1e-9):
            out[i] = value
    return out


def define_discrete(st: RunState, x, xd, z, pre) -> bool:
    """The discrete variables defined by equations outside when take their values at the
    state (x, xd, z) and the current relations (they change only at events, spec 8.6);
    `pre` are the pre-values. True if one changed."""
    v = st.variant
    if v.f_defs is None:
        return False
    values = np.array(v.f_defs(x, xd, z, st.p, st.c, st.t, pre)).ravel()
    if np.array_equal(values, st.p[v.def_rows]):
        return False
    st.p = st.p.copy()
    st.p[v.def_rows] = values
    return True


def fire_whens(st: RunState, before, after) -> bool:
    """Act on the when-clauses whose condition rises from `before` to `after`, each a
    (discrete values, relations, pre-values) at the current state: assignments to
    discrete variables, reinit of states and terminate. The actions are applied clause
    by clause, so that a clause reads what an earlier one assigned (`b = a` after `a =
    pre(a) + 1`), while pre(v) is v before this step (`a = pre(b); b = pre(a)` swaps).
    Of the branches of one when/elsewhen, the first whose condition rises acts. `st.p`
    becomes the values of `after` with the assignments. True if a clause acted."""
    x0, t = st.x, st.t
    fired = False
    acted: set[int] = set()  # when-equations one of whose branches acted
    pre = np.array(after[0], dtype=float)
    new_x, new_p = st.x.copy(), np.array(after[0], dtype=float)
    for clause in st.variant.whens:
        if clause.group in acted or clause.tick:
            continue  # an earlier branch of the same when/elsewhen acted (ticks: below)
        was = _condition(clause, x0, st.xd, st.z, before[0], before[1], t, before[2])
        now = _condition(clause, x0, st.xd, st.z, after[0], after[1], t, after[2])
        if np.any(now & ~was):  # a vector condition {c1, c2}: any element that rises
            fired = True
            acted.add(clause.group)
            for kind, index, fn in clause.actions:
                if kind == "terminate":
                    st.terminated = fn
                    continue
                value = float(fn(new_x, st.xd, st.z, new_p, after[1], t, pre))
                if kind == "reinit":
                    new_x[index] = value
                else:
                    new_p[index] = value
    if fired:
        st.x, st.p = new_x, new_p
    return fired


def resolve_algebraics(st: RunState) -> None:
    """(xd, z) consistent with the current x, p, c and t: evaluated for an ODE after
    block solution, else solved by Newton (R705 when F = 0 has no solution)."""
    v = st.variant
    if v.explicit_w is not None:  # an ODE after block solution: evaluate, don't solve
        w = call(v.f_w, st.x, st.p, st.c, np.array([st.t]))
    elif v.alg_solver() is None:
        return
    else:
        w0 = np.concatenate([st.xd, st.z])
        par = np.concatenate([st.x, st.p, st.c, [st.t]])
        w = np.array(v.alg_solver()(w0, par)).ravel()
    r = np.array(v.f_res(st.x, w[:v.nx], w[v.nx:], st.p, st.c, st.t)).ravel()
    if not np.all(np.isfinite(r)) or np.max(np.abs(r), initial=0.0) > 1e-6:
        worst = int(np.argmax(np.abs(np.nan_to_num(r, nan=np.inf))))
        row = v.dae.rows[worst]
        raise SimulationError(
            "R705", f"after the event at t = {st.t:.6g} the equation '{row.text}' has no "
                    f"solution", row.span, time=st.t, variables=[row.text])
    st.xd, st.z = w[:v.nx], w[v.nx:]


def initial_whens(st: RunState) -> None:
    """`when initial()` clauses act once, at initialization (their condition is true
    with initial() = 1 and false with initial() = 0)."""
    v = st.variant
    if v.initial_index is None or not v.whens:
        return
    p0, p1 = st.p, st.p.copy()
    p1[v.initial_index] = 1.0
    if fire_whens(st, (p0, st.c, p0), (p1, st.c, p0)):
        st.p[v.initial_index] = 0.0  # initial() holds only during initialization
        resolve_algebraics(st)
        apply_event(st)  # the relations and clauses that depend on what it set


def finish(st: RunState) -> None:
    """terminal() becomes true at the end of the run (the stop time, or terminate()):
    `when terminal()` clauses act, the event iteration settles the relations, and the
    point is recorded again (as an event's right limit), for models that use it."""
    v = st.variant
    if v.terminal_index is None:
        return
    p0, p1 = st.p, st.p.copy()
    p1[v.terminal_index] = 1.0
    fire_whens(st, (p0, st.c, p0), (p1, st.c, p0))
    st.p[v.terminal_index] = 1.0
    resolve_algebraics(st)
    apply_event(st)
    record_point(st)


def _locate(g, a, b, ga, gb) -> float:
    """The crossing of g in (a, b]: Illinois variant of regula falsi, to ~1e-12 in time."""
    fa, fb = ga, gb
    if fa == 0:
        return a
    if fb == 0 or math.copysign(1, fa) == math.copysign(1, fb):
        return b
    side = 0
    for _ in range(100):
        if abs(b - a) <= 1e-12 * max(1.0, abs(b)):
            break
        c = b - fb * (b - a) / (fb - fa)
        if not (a < c < b):
            c = 0.5 * (a + b)
        fc = g(c)
        if fc == 0:
            return c
        if math.copysign(1, fc) == math.copysign(1, fb):
            b, fb = c, fc
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            a, fa = c, fc
            if side == 1:
                fb *= 0.5
            side = 1
    return b
