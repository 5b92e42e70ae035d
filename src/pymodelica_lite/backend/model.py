"""The compiled model: the CasADi functions of a `DaeSystem`, ready to run many times.

Consumes `DaeSystem`s (from `backend.reassemble`) and what the compile driver found on the
way (parameter values, the state selector, the flat model, the trace); produces
`CompiledModel`, the output of `backend.compile.compile_flat`, built whole there. It holds
one `Variant` per state selection used so far: the structural one, and others built when
the numeric selection asks for them. A `Variant` holds every CasADi function of one DAE
(residual, event indicators and their rates, outputs, the explicit solution when the system
is an ODE after block solution, the initial system, when-clauses, assertions); the Newton
rootfinders and the integrators (per output-window length) are made on first use and kept.
Parameters are inputs of every function, so changing a parameter rebuilds nothing.

Both types are frozen, compared by identity (they hold CasADi functions and numpy arrays),
and pickle like any Python object (process pools for sweeps): CasADi
symbols pickle only inside a CasADi pickling context, so `CompiledModel` wraps its state in
one. `call` and `call_mapped` evaluate a function at numpy arguments for the run modules.
"""

from __future__ import annotations

import pickle
from collections.abc import Callable
from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING

import casadi as ca
import numpy as np

from ..diagnostics import Span
from ..errors import SimulationError
from ..flat import ir as F
from ..flat.sampling import SAMPLE_PREFIX
from .dae import INITIAL_FLAG, TERMINAL_FLAG, DaeSystem, InitialCondition
from .dynamic_states import StateSelector
from .explicit import blt_blocks, explicit_solution
from .parameters import evaluate_parameters

if TYPE_CHECKING:  # the trace type lives with the driver that builds it
    from .compile import CompileTrace

__all__ = ["CompiledModel", "Variant", "InitialSystem", "BltPlan", "blt_plan", "WhenClause", "AssertCheck",
           "build_variant", "call", "call_mapped", "call_padded"]


@dataclass(frozen=True, slots=True, kw_only=True)
class WhenClause:
    """One branch of a when-equation: its condition, a function of (x, xd, z, p, c, t,
    pre(p)), and its actions; an action is (kind, index, function of (x, xd, z, p, c, t, pre(p)))
    with kind "reinit" (index into x) or "assign" (into p), or ("terminate", -1, message)."""

    condition: ca.Function
    actions: tuple
    group: int  # its when-equation: one branch of a when/elsewhen acts per event
    # the counter of a sample() (flat.sampling): it moves the tick on when the event
    # iteration at the tick has ended, so that sample() is true all through it
    tick: bool = False


@dataclass(frozen=True, slots=True, kw_only=True)
class AssertCheck:
    """`assert(condition, message, level)`: the condition as a function of (x, xd, z, p, c,
    t); level 1 warns, level 2 stops the run."""

    condition: ca.Function
    message: object  # reassemble.MessageTemplate: .text(values)
    values: ca.Function | None  # the values of the message's String(...) parts
    level: int
    span: Span | None

    def text(self, *args) -> str:
        """The message at the point (x, xd, z, p, c, t)."""
        if self.values is None:
            return self.message.text()
        return self.message.text(np.array(self.values(*args), dtype=float).ravel())


@dataclass(frozen=True, slots=True, kw_only=True)
class InitialSystem:
    """The initial system: F = 0 plus the initial conditions, in the unknowns
    w = (x, xd, z, the fixed = false parameters) with (p, c, t) as parameters."""

    ok: bool  # as many equations as unknowns
    counts: tuple[int, int]  # (equations, unknowns)
    param_unknowns: tuple[int, ...]  # the rows of p computed at initialization
    conditions: tuple[InitialCondition, ...]
    # states that had no condition and start from their start value (for the warning)
    start_value_states: tuple[str, ...]
    w: ca.SX
    par: ca.SX
    g: ca.SX
    residual: ca.Function  # g(w, par)
    # x0(p, c, t) when each condition fixes one state linearly by parameters (no Newton)
    direct: ca.Function | None


class _Built:
    """What a `Variant` makes on first use. The integrators and mapped functions are
    rebuilt after unpickling; the rootfinders are kept."""

    __slots__ = ("integrators", "w_maps", "out_maps", "maps", "solvers", "linear_solver",
                 "relation_use")

    def __init__(self) -> None:
        self.integrators: dict[tuple, ca.Function] = {}  # (windows, tol, steps, step0)
        self.w_maps: dict[int, ca.Function] = {}
        self.out_maps: dict[int, ca.Function] = {}
        self.maps: dict[tuple, ca.Function] = {}  # (what, points) -> `Variant.mapped`
        self.solvers: dict[str, ca.Function | None] = {}
        self.linear_solver: str | None = None  # the integrators' (`_linear_solver`)
        self.relation_use = None  # `events.relation_use`: computed on first use

    def __getstate__(self):
        return {"solvers": self.solvers, "linear_solver": self.linear_solver}

    def __setstate__(self, state) -> None:
        self.__init__()
        self.solvers = state["solvers"]
        self.linear_solver = state.get("linear_solver")


@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class Variant:
    """The CasADi functions of one DAE, i.e. of one choice of states (see `build_variant`).

    Every function takes (x, xd, z, p, c, t) unless noted: `f_res` the residual F,
    `f_ind` the event indicators g, `f_dind` their time derivatives along the solution
    (None without relations), `f_out` the outputs, `f_w` the explicit solution
    w = (xd, z) of (x, p, c, t) for an ODE after block solution (else None). `solver` is
    "cvodes" with an explicit solution, else "idas". `out_index` gives each output as
    sign * entry of (x, xd, z, p, c, t) + constant, for the compact result layout."""

    dae: DaeSystem
    nx: int
    nz: int
    nc: int
    f_res: ca.Function
    f_ind: ca.Function
    f_dind: ca.Function | None
    f_out: ca.Function
    out_index: tuple[np.ndarray, np.ndarray, np.ndarray]  # (positions, signs, constants)
    output_names: tuple[str, ...]
    explicit_w: ca.SX | None
    f_w: ca.Function | None
    solver: str
    whens: tuple[WhenClause, ...]
    # the discrete variables defined outside when: their rows of p, and their values as
    # a function of (x, xd, z, p, c, t, pre(p)) (None without any)
    def_rows: np.ndarray
    f_defs: ca.Function | None
    asserts: tuple[AssertCheck, ...]
    initial_index: int | None  # the row of p holding initial()
    terminal_index: int | None  # ... terminal(), only for models that use it
    # (x, xd, z) from their start values (xd from 0): a function of p, or the numbers when
    # no start depends on a parameter
    start_guess: ca.Function | np.ndarray
    init: InitialSystem
    # the states' nominal values when some differ from 1: the integrators work on
    # x / x_scale (None: unscaled), see `_integrator`
    x_scale: np.ndarray | None = None
    # per relation: its indicator depends on time and the discrete values only (`time >=
    # T_start`, a sample() tick): a time event, located without integrating
    time_events: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    built: _Built = field(default_factory=_Built, init=False, repr=False, compare=False)

    def alg_solver(self) -> ca.Function | None:
        """Solve F(x, xd, z) = 0 for (xd, z) with x known (after events); built on first
        use (a Newton rootfinder over thousands of unknowns costs tens of milliseconds,
        and ODEs after block solution never need it)."""
        if "alg" not in self.built.solvers:
            self.built.solvers["alg"] = _alg_solver(self.dae)
        return self.built.solvers["alg"]

    def init_solver(self) -> ca.Function | None:
        """The Newton solve of the initial system (built on first use)."""
        if "init" not in self.built.solvers:
            s = self.init
            solver = None
            if s.ok and s.w.shape[0]:
                try:
                    solver = ca.rootfinder("init", "newton", {"x": s.w, "p": s.par, "g": s.g},
                                           {"abstol": 1e-10, "max_iter": 100,
                                            "error_on_fail": False})
                except RuntimeError:  # structurally singular: the run names the equation
                    solver = None
            self.built.solvers["init"] = solver
        return self.built.solvers["init"]

    def init_plan(self) -> BltPlan | None:
        """The BLT of the initial system (built on first use; see `blt_plan`)."""
        if "plan" not in self.built.solvers:
            s = self.init
            self.built.solvers["plan"] = blt_plan(s.g, s.w, s.par) if s.ok else None
        return self.built.solvers["plan"]

    def dae_plan(self) -> BltPlan | None:
        """The BLT of F = 0 in (xd, z) with x known, for naming the equation that made a
        value not finite (built on the first such failure)."""
        if "dae_plan" not in self.built.solvers:
            d = self.dae
            w = ca.vertcat(d.xd_sym, d.z_sym)
            par = ca.vertcat(d.x_sym, d.p_sym, d.c_sym, d.t)
            self.built.solvers["dae_plan"] = blt_plan(d.residual, w, par)
        return self.built.solvers["dae_plan"]

    def integrator(self, m: int, tol: float, max_steps: int,
                   step0: float | None = None) -> ca.Function:
        """The integrator over one window of `m` output intervals (time scaled to [0, 1]);
        `step0`: the first step, in that scaled time (IDAS's own choice can fail)."""
        key = (m, tol, max_steps, step0)
        f = self.built.integrators.get(key)
        if f is None:
            try:
                f = _integrator(self, m, tol, max_steps, step0)
            except RuntimeError as e:  # SUNDIALS refuses the problem itself (not a step)
                words = str(e).strip().splitlines()[-1] if str(e).strip() else ""
                raise SimulationError(
                    "R706", "the integrator cannot be set up for this model", None,
                    hint="a parameter may have a value out of range (the solver says: "
                         f"{words[:160]})",
                    reason="the integrator cannot be set up for this model") from None
            self.built.integrators[key] = f
        return f

    def w_map(self, n: int) -> ca.Function:
        """`f_w` mapped over n points."""
        f = self.built.w_maps.get(n)
        if f is None:
            f = self.built.w_maps[n] = self.f_w.map(n)
        return f

    def mapped(self, what: object, f: ca.Function, n: int) -> ca.Function:
        """`f` (one of this variant's functions, named by `what`) mapped over n points;
        at most 64 kept (windows between events have many lengths)."""
        maps = self.built.maps
        g = maps.get((what, n))
        if g is None:
            if len(maps) >= 64:
                maps.clear()
            g = maps[(what, n)] = f.map(n)
        return g

    def out_map(self, n: int) -> ca.Function:
        """`f_out` mapped over n points."""
        f = self.built.out_maps.get(n)
        if f is None:
            f = self.built.out_maps[n] = self.f_out.map(n)
        return f


def build_variant(d: DaeSystem) -> Variant:
    """Every CasADi function of the DAE `d` (the solvers come on first use)."""
    args = [d.x_sym, d.xd_sym, d.z_sym, d.p_sym, d.c_sym, d.t]
    names = ["x", "xd", "z", "p", "c", "t"]
    nx = d.x_sym.shape[0]
    ind = ca.vertcat(*[r.indicator for r in d.relations]) if d.relations else ca.SX(0, 1)
    if d.pre_p_sym is not None and ca.depends_on(ind, d.pre_p_sym):
        # a relation that reads pre(v) of a discrete v (`time >= (pre(count) + 1)*period`):
        # between events, where crossings are looked for, pre(v) is v
        ind = ca.substitute(ind, d.pre_p_sym, d.p_sym)
    out_index = _output_index(d)
    # without states too: then the "integration" only carries time, and the algebraic
    # variables come from their explicit solution at each point (IDAS on a model without
    # states iterated on them from its predictor: 0 for sin(x)/x's x at t > 0, a NaN)
    explicit_w = explicit_solution(d)
    f_w = None if explicit_w is None else \
        ca.Function("algebraics", [d.x_sym, d.p_sym, d.c_sym, d.t], [explicit_w])
    return Variant(
        dae=d, nx=nx, nz=d.z_sym.shape[0], nc=d.c_sym.shape[0],
        f_res=ca.Function("residual", args, [d.residual], names, ["r"]),
        f_ind=ca.Function("indicators", args, [ind], names, ["g"]),
        f_dind=_indicator_rates(d, ind, args, names) if d.relations else None,
        f_out=_output_function(d, out_index, args, names), out_index=out_index,
        output_names=tuple(d.output_names), explicit_w=explicit_w, f_w=f_w,
        solver="cvodes" if explicit_w is not None else "idas",
        whens=_compile_whens(d),
        def_rows=np.array([k for k, _ in d.definitions], dtype=int),
        f_defs=ca.Function("definitions", [*args, _pre_symbol(d)],
                           [ca.vertcat(*[v for _, v in d.definitions])])
        if d.definitions else None,
        asserts=tuple(AssertCheck(
            condition=ca.Function(f"assert{k}", args, [c]), message=msg, level=level, span=span,
            values=ca.Function(f"assert{k}_values", args, [msg.values])
            if msg.values is not None else None)
            for k, (c, msg, level, span) in enumerate(d.asserts)),
        initial_index=d.p.index(INITIAL_FLAG) if INITIAL_FLAG in d.p else None,
        terminal_index=_terminal_index(d), start_guess=_start_guess(d),
        init=_initial_system(d, explicit_w), x_scale=_state_scale(d),
        time_events=_time_events(d))


def _time_events(d: DaeSystem) -> np.ndarray:
    """Which relations are time events (see `Variant.time_events`)."""
    w = ca.vertcat(d.x_sym, d.xd_sym, d.z_sym)
    return np.array([not ca.depends_on(r.indicator, w) for r in d.relations], dtype=bool)


def _state_scale(d: DaeSystem) -> np.ndarray | None:
    """The states' nominal values, or None when they are all 1 (nothing to scale)."""
    scale = np.array(d.x_nominal, dtype=float)
    if len(scale) != d.x_sym.shape[0] or np.all(scale == 1.0):
        return None
    return scale


def _pre_symbol(d: DaeSystem) -> ca.SX:
    return d.pre_p_sym if d.pre_p_sym is not None else ca.SX.sym("pre", d.p_sym.shape[0])


def _start_guess(d: DaeSystem) -> ca.Function | np.ndarray:
    """(x, xd, z) from their start values as a function of p: a start given by
    parameters (`y(start = -L*cos(theta0))`) follows the run's parameter values. Without
    such a start, the numbers themselves (no function call per run)."""
    if not any(n in d.start_sym for n in (*d.x, *d.z)):
        return np.array([*(d.start.get(n, 0.0) for n in d.x), *([0.0] * len(d.x)),
                         *(d.start.get(n, 0.0) for n in d.z)], dtype=float)

    def start(n: str) -> ca.SX:
        return d.start_sym.get(n, ca.SX(d.start.get(n, 0.0)))

    guess = [start(n) for n in d.x] + [ca.SX(0.0)] * len(d.x) + [start(n) for n in d.z]
    return ca.Function("start_guess", [d.p_sym],
                       [ca.vertcat(*guess) if guess else ca.SX(0, 1)])


@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class BltPlan:
    """A square system g(w, par) = 0 in BLT order (Duff & Reid's block triangular form):
    `explicit(w, par)` recomputes, in that order, every unknown whose block is one
    equation affine in it from the values before it (the other unknowns keep the values
    given: they are the iteration variables, `iteration`); `order` lists the unknowns in
    BLT order and `row_of[j]` the equation matched to unknown j."""

    explicit: ca.Function
    iteration: tuple[int, ...]
    order: tuple[int, ...]
    row_of: tuple[int, ...]


def blt_plan(g: ca.SX, w: ca.SX, par: ca.SX) -> BltPlan | None:
    """The BLT of g = 0 in w (see `BltPlan`); None when g is structurally singular in w.
    The definitions are chained by `substitute_inplace` (linear, as in `explicit.py`)."""
    n = w.shape[0]
    if g.shape[0] != n:
        return None
    jac = ca.jacobian(g, w)
    blocks = blt_blocks(jac)
    if blocks is None:
        return None
    solved, defs, iteration, order = [], [], [], []
    row_of = [0] * n
    for b in blocks:
        for i, j in zip(b.eqs, b.vars):
            row_of[j] = i
        order.extend(b.vars)
        if len(b.eqs) == 1:
            i, j = b.eqs[0], b.vars[0]
            a = jac[i, j]
            if not ca.depends_on(a, w[j]):  # affine in its own unknown: one exact step
                solved.append(j)
                defs.append(-ca.substitute(g[i], w[j], ca.SX(0)) / a)
                continue
        iteration.extend(b.vars)
    out = [w[j] for j in range(n)]
    if solved:
        vdef, _ = ca.substitute_inplace([w[j] for j in solved], defs, [], False)
        for j, e in zip(solved, vdef):
            out[j] = e
    return BltPlan(explicit=ca.Function("blt_explicit", [w, par],
                                        [ca.vertcat(*out) if out else ca.SX(0, 1)]),
                   iteration=tuple(iteration), order=tuple(order), row_of=tuple(row_of))


def _terminal_index(d: DaeSystem) -> int | None:
    """The row of terminal() in p, only for models that use it (their run ends with one
    more point)."""
    if TERMINAL_FLAG not in d.p:
        return None
    k = d.p.index(TERMINAL_FLAG)
    flag = d.p_sym[k]
    if ca.depends_on(d.residual, flag) or any(ca.depends_on(cond, flag) for cond, *_ in d.whens):
        return k
    return None


def _output_index(d: DaeSystem) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions of the outputs in the concatenation (x, xd, z, p, c, t), with signs
    and constants (every output is a variable, an alias or a constant)."""
    pos: dict[str, int] = {}
    for k, n in enumerate((*d.x, *d.xd, *d.z, *d.p)):
        pos.setdefault(n, k)
    pos.setdefault("time", len(d.x) + len(d.xd) + len(d.z) + len(d.p) + len(d.relations))
    idx, coef, const = [], [], []
    for name, sign, c in d.output_sources:
        if name is None:  # a constant: 0 * time (always finite) + c
            idx.append(pos["time"])
            coef.append(0.0)
            const.append(c)
        else:
            idx.append(pos[name])
            coef.append(sign)
            const.append(0.0)
    return np.array(idx, dtype=int), np.array(coef), np.array(const)


def _output_function(d: DaeSystem, out_index, args, names) -> ca.Function:
    """Every output is sign * variable or a constant: one gather, two vector operations."""
    idx, coef, const = out_index
    every = ca.vertcat(d.x_sym, d.xd_sym, d.z_sym, d.p_sym, d.c_sym, d.t)
    outs = every[[int(i) for i in idx]] * ca.DM(coef) + ca.DM(const) if len(idx) \
        else ca.SX(0, 1)
    return ca.Function("outputs", args, [outs], names, ["y"])


def _indicator_rates(d: DaeSystem, ind, args, names) -> ca.Function:
    """dg/dt of the indicators along the solution: the algebraic unknowns' rates come
    from the implicit function theorem, (dF/dw) w' = -(dF/dx x' + dF/dt)."""
    w = ca.vertcat(d.xd_sym, d.z_sym)
    jw = ca.jacobian(d.residual, w)
    rhs = ca.mtimes(ca.jacobian(d.residual, d.x_sym), d.xd_sym) + ca.jacobian(d.residual, d.t)
    wdot = -ca.solve(jw, rhs) if w.shape[0] else ca.SX(0, 1)
    dg = ca.mtimes(ca.jacobian(ind, d.x_sym), d.xd_sym) + ca.jacobian(ind, d.t)
    if w.shape[0]:
        dg = dg + ca.mtimes(ca.jacobian(ind, w), wdot)
    return ca.Function("indicator_rates", args, [dg], names, ["dg"])


def _alg_solver(d: DaeSystem) -> ca.Function | None:
    w = ca.vertcat(d.xd_sym, d.z_sym)
    if not w.shape[0]:
        return None
    par = ca.vertcat(d.x_sym, d.p_sym, d.c_sym, d.t)
    return ca.rootfinder("alg", "newton", {"x": w, "p": par, "g": d.residual},
                         {"abstol": 1e-10, "max_iter": 50, "error_on_fail": False})


def _initial_system(d: DaeSystem, explicit_w: ca.SX | None) -> InitialSystem:
    """F = 0 and the initial conditions; with too few conditions, states that no
    condition mentions start from their start values (as other tools do; the run warns)."""
    pu_idx = [d.p.index(n) for n in d.initial_unknowns]
    # fixed = false parameters are unknowns here: fresh symbols stand in for them
    pu = ca.vertcat(*[ca.SX.sym(d.p[i]) for i in pu_idx]) if pu_idx else ca.SX(0, 1)
    old = ca.vertcat(*[d.p_sym[i] for i in pu_idx]) if pu_idx else ca.SX(0, 1)
    residual = ca.substitute(d.residual, old, pu) if pu_idx else d.residual
    conds = [ca.substitute(ic.residual, old, pu) if pu_idx else ic.residual
             for ic in d.initial_conditions]
    w = ca.vertcat(d.x_sym, d.xd_sym, d.z_sym, pu)
    n_eq = residual.shape[0] + len(conds)
    extra = _start_value_conditions(d, w.shape[0] - n_eq, ca.vertcat(residual, *conds), w) \
        if n_eq < w.shape[0] else []
    conds += [c for c, _ in extra]
    n_eq += len(extra)
    ok = n_eq == w.shape[0]
    g = ca.vertcat(residual, *conds) if conds else residual
    par = ca.vertcat(d.p_sym, d.c_sym, d.t)
    direct = _direct_initialization(d, conds, explicit_w) if ok and not pu_idx else None
    return InitialSystem(ok=ok, counts=(n_eq, w.shape[0]), param_unknowns=tuple(pu_idx),
                         conditions=tuple(d.initial_conditions),
                         start_value_states=tuple(text for _, text in extra), w=w, par=par,
                         g=g, residual=ca.Function("init_residual", [w, par], [g]),
                         direct=direct)


def _start_value_conditions(d: DaeSystem, missing: int, g: ca.SX,
                            w: ca.SX) -> list[tuple[ca.SX, str]]:
    """`x = start` for up to `missing` states that no initial condition mentions; when
    those leave the initial system g(w) = 0 structurally singular, the states whose
    start each raises its structural rank instead (in the order of the states). A
    fixed start of a variable that is not a state fixes a state through the equations
    (GenerationOfFMUs: directInertia's inertia.phi is fixed, inverseInertia's
    inertia.phi, joined to it, was chosen as the state: its start value as well made
    the sine's equation determine nothing, R704)."""
    mentioned = set()
    for ic in d.initial_conditions:
        for s in ca.symvar(ic.residual):
            mentioned.add(s.name())
    order = [i for i, n in enumerate(d.x) if n not in mentioned]
    chosen = order[:missing]
    if len(chosen) < missing or _structural_rank(g, w, chosen) < w.shape[0]:
        rest = [i for i in range(len(d.x)) if d.x[i] in mentioned]
        better, rank = [], _structural_rank(g, w, [])
        for i in order + rest:
            if len(better) >= missing:
                break
            r = _structural_rank(g, w, [*better, i])
            if r > rank:
                better, rank = [*better, i], r
        if len(better) == missing:  # else singular whatever is chosen: as it was
            chosen = better
    out = []
    for i in sorted(chosen):
        name = d.x[i]
        value = d.start_sym.get(name, ca.SX(d.start.get(name, 0.0)))
        out.append((d.x_sym[i] - value, f"{name} = {d.start.get(name, 0.0)} (start value)"))
    return out


def _structural_rank(g: ca.SX, w: ca.SX, states: list[int]) -> int:
    """The structural rank of the rows of g and one row `x_i` per state in `states`,
    in the unknowns w (a maximum matching of their incidence)."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import maximum_bipartite_matching

    rows, cols = ca.jacobian(g, w).sparsity().get_triplet()
    n = g.shape[0]
    rows = [*rows, *range(n, n + len(states))]
    cols = [*cols, *states]
    if not rows:
        return 0
    inc = csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n + len(states), w.shape[0]))
    return int(np.count_nonzero(maximum_bipartite_matching(inc, perm_type="column") >= 0))


def _direct_initialization(d: DaeSystem, conds: list, explicit_w) -> ca.Function | None:
    """x0(p, c, t) when the model is an ODE after block solution and each initial
    condition fixes one state, linearly, by parameters alone (`fixed = true` starts,
    `x = p`): then the initial system needs no Newton solve, only the explicit
    solution for the derivatives and the other unknowns."""
    nx = d.x_sym.shape[0]
    if explicit_w is None or len(conds) != nx or not nx:
        return None
    g = ca.vertcat(*conds)
    if ca.depends_on(g, ca.vertcat(d.xd_sym, d.z_sym)):
        return None
    jac = ca.jacobian(g, d.x_sym)
    if ca.depends_on(jac, d.x_sym) or jac.nnz() != nx:
        return None
    rows, cols = jac.sparsity().get_triplet()
    if len(set(rows)) != nx or len(set(cols)) != nx:
        return None  # not one state per condition
    x0: list = [None] * nx
    r0 = ca.substitute(g, d.x_sym, ca.DM.zeros(nx))
    for i, j in zip(rows, cols):
        x0[j] = -r0[i] / jac[i, j]
    return ca.Function("direct_init", [ca.vertcat(d.p_sym, d.c_sym, d.t)], [ca.vertcat(*x0)])


def _integrator(v: Variant, m: int, tol: float, max_steps: int,
                step0: float | None) -> ca.Function:
    """CVODES on x' = xd(x) for an ODE after block solution, else IDAS on the
    semi-explicit form, in scaled time t = t0 + tau*h over the output grid of m points.

    With nominal values (`Variant.x_scale`) the integrator's states are x / nominal, as
    Dymola and OpenModelica scale them: SUNDIALS' error test weighs state k by
    1 / (reltol*|x_k| + abstol), so the absolute tolerance of x_k becomes
    abstol * nominal_k (a bearing angle of nominal 1e-4 is resolved to 1e-4 of the
    tolerance, not to the 1e-7 of a unit-sized state). Its x0 and xf are the scaled
    values (`integrate.window` and `state_at` convert)."""
    d = v.dae
    tau, t0, h = ca.SX.sym("tau"), ca.SX.sym("t0"), ca.SX.sym("h")
    extra_state = v.nx == 0
    x = ca.SX.sym("_clock") if extra_state else d.x_sym
    scale = v.x_scale if not extra_state else None
    grid = [k / m for k in range(1, m + 1)]
    par = ca.vertcat(d.p_sym, d.c_sym, t0, h)
    if v.built.linear_solver is None:
        v.built.linear_solver = _linear_solver(v)
    opts = {"reltol": tol, "abstol": tol * 1e-1, "max_num_steps": max_steps,
            "linear_solver": v.built.linear_solver,
            # failures are reported by pml with names and times, not by SUNDIALS' prints
            "disable_internal_warnings": True, "show_eval_warnings": False}
    if step0 is not None:
        opts["step0"] = step0

    def scaled(e):  # e(x) as a function of the scaled states
        return e if scale is None else ca.substitute(e, d.x_sym, ca.DM(scale) * x)

    if scale is not None:
        x = ca.SX.sym("x_scaled", v.nx)
    if v.explicit_w is not None:
        ode = h * ca.substitute(scaled(v.explicit_w[:v.nx]), d.t, t0 + tau * h) \
            if not extra_state else h * ca.SX.ones(1)  # the clock: only time goes on
        if scale is not None:
            ode = ode / ca.DM(scale)
        return ca.integrator(f"cvodes{m}", "cvodes", {"x": x, "p": par, "t": tau, "ode": ode},
                             0.0, grid, opts)
    z = ca.vertcat(d.xd_sym, d.z_sym)
    alg = ca.substitute(scaled(d.residual), d.t, t0 + tau * h)
    ode = h * d.xd_sym if not extra_state else h
    if scale is not None:
        ode = ode / ca.DM(scale)
    opts["calc_ic"] = False  # every start is consistent (initialization, events)
    # after index reduction, the algebraic unknowns (dummy derivatives, multipliers)
    # follow the states; leaving them out of the error test keeps IDAS from failing
    # on them (as other DAE codes do); without index reduction they stay in it
    if any(row.differentiated for row in d.rows) and not extra_state:
        opts["suppress_algebraic"] = True
    return ca.integrator(f"idas{m}", "idas",
                         {"x": x, "z": z, "p": par, "t": tau, "ode": ode, "alg": alg},
                         0.0, grid, opts)


# natural-order factor fill, in multiples of the pattern, that csparse bears: measured on
# the relative-state chain, fill 5.3 (40 masses) made csparse 1.9x slower than qr, 12.8
# (100 masses) 5x; with the former limit of 20 those stayed with csparse
_FILL_LIMIT = 3


def _linear_solver(v: Variant) -> str:
    """csparse (the fastest on chains in their natural order, notes/casadi-3.8.md), unless
    the state order makes its factorization fill in: csparse's LU keeps the natural order,
    and a chain whose states are velocities first, then relative positions (what the
    selection of relative states gives) fills the Schur complement of the velocity block
    completely (measured: 1000 masses, 28 s against 30 ms with 'qr', whose sparse QR
    orders the columns by AMD). The fill is estimated by the symbolic Cholesky factor of
    the symmetrized pattern in natural order, an upper bound of LU's without pivoting."""
    d = v.dae
    if v.explicit_w is not None and v.nx:
        sp = ca.jacobian(v.explicit_w[:v.nx], d.x_sym).sparsity()
    else:
        w = ca.vertcat(d.x_sym, d.xd_sym, d.z_sym)
        sp = ca.jacobian(ca.vertcat(d.xd_sym, d.residual), w).sparsity() \
            if w.shape[0] == d.residual.shape[0] + d.x_sym.shape[0] else None
    # (above some 10^4 unknowns the symbolic factor of a bad order would itself take
    # gigabytes: those stay with csparse, as before)
    if sp is None or not 64 <= sp.size1() <= 12000 or sp.size1() != sp.size2():
        return "csparse"
    sym = sp + sp.T + ca.Sparsity.diag(sp.size1())
    factor, _ = sym.ldl(False)
    return "qr" if factor.nnz() > _FILL_LIMIT * sym.nnz() else "csparse"


def _compile_whens(d: DaeSystem) -> tuple[WhenClause, ...]:
    args = [d.x_sym, d.xd_sym, d.z_sym, d.p_sym, d.c_sym, d.t]
    pre = d.pre_p_sym if d.pre_p_sym is not None else ca.SX.sym("pre", d.p_sym.shape[0])
    out = []
    for k, (cond, actions, group) in enumerate(d.whens):
        acts = tuple((kind, index, value if kind == "terminate" else
                      ca.Function(f"when{k}_{i}", [*args, pre], [value]))
                     for i, (kind, index, value) in enumerate(actions))
        tick = any(kind == "assign" and d.p[index].startswith(SAMPLE_PREFIX)
                   for kind, index, _ in actions)
        out.append(WhenClause(condition=ca.Function(f"when{k}", [*args, pre], [cond]),
                              actions=acts,
                              group=group, tick=tick))
    return tuple(out)


@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class CompiledModel:
    """A model ready to simulate many times (`backend.run.simulate`), as `compile_flat`
    builds it: the variant of the structural state selection (`default`, with its dummy
    derivatives `default_dummies`), the parameter values it was compiled with and the
    overrides given then, the flat model (parameters are re-evaluated from it for a run
    with other values), the run-time state `selector` (None when the states are fixed)
    and the compile `trace` (not pickled). `builder` rebuilds the DAE for another state
    selection; it is a closure and not pickled, so an unpickled model keeps the variants
    built so far and no others."""

    default: Variant
    default_dummies: tuple[int, ...]
    parameters: dict[str, float]
    overrides: dict[str, float]
    flat: F.FlatModel
    selector: StateSelector | None = None
    builder: Callable[[object], DaeSystem] | None = None
    trace: CompileTrace | None = None
    variants: dict[tuple[int, ...], Variant] = field(default_factory=dict, init=False,
                                                      repr=False, compare=False)
    _memo: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.variants[self.default_dummies] = self.default

    @property
    def dae(self) -> DaeSystem:
        return self.default.dae

    @property
    def output_names(self) -> tuple[str, ...]:
        return self.default.output_names

    def variant(self, dummies: tuple[int, ...]) -> Variant | None:
        """The variant with these dummy derivatives, built on first use (None when it
        cannot be built: no selector, or unpickled without it)."""
        v = self.variants.get(dummies)
        if v is None and self.builder is not None and self.selector is not None:
            v = self.variants[dummies] = build_variant(
                self.builder(self.selector.selection(dummies)))
        return v

    def parameter_values(self, overrides: dict[str, float] | None = None) -> np.ndarray:
        """The values of the DAE's p for one run: as compiled, or with `overrides` (the
        parameters bound to expressions of overridden ones follow them)."""
        d = self.dae
        if not overrides:
            return np.array(d.p_values, dtype=float)
        values = evaluate_parameters(self.flat, {**self.overrides, **overrides})
        return np.array([values.get(n, v) for n, v in zip(d.p, d.p_values)])

    def result_layout(self) -> tuple[list[str], np.ndarray, dict[str, int]]:
        """The user-visible parameters (their names and rows of p) and the name -> row
        index of the outputs: the same for every run, so built once (for models with
        tens of thousands of variables, building them per run cost more than a step)."""
        layout = self._memo.get("layout")
        if layout is None:
            d = self.dae
            # the parameters; discrete variables and inputs (also in p) are trajectories
            rows = [i for i, n in enumerate(d.p[:d.n_parameters])
                    if n not in (INITIAL_FLAG, TERMINAL_FLAG)]
            layout = self._memo["layout"] = (
                [d.p[i] for i in rows], np.array(rows, dtype=int),
                {n: i for i, n in enumerate(self.output_names)})
        return layout

    def __getstate__(self):
        state = {f.name: getattr(self, f.name) for f in fields(self)}
        state["trace"] = None  # the compile trace is for inspection only
        # the builder is data (compile._Rebuild), so the unpickled model can still build
        # the state selections it has not used; one given as a closure is left out (the
        # variants built so far remain)
        if not hasattr(self.builder, "__dataclass_fields__"):
            state["builder"] = None
        state["_memo"] = {}  # the layout is rebuilt on the first run
        with ca.global_pickle_context():
            blob = pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL)
        return {"casadi_state": blob}

    def __setstate__(self, state) -> None:
        with ca.global_unpickle_context():
            values = pickle.loads(state["casadi_state"])
        for name, value in values.items():
            object.__setattr__(self, name, value)


def call(f: ca.Function, *args: np.ndarray) -> np.ndarray:
    """The first output of `f` (dense, flattened) at numpy arguments, through a function
    buffer: no DM conversion on the way in or out."""
    buf, trigger = f.buffer()
    keep = [np.ascontiguousarray(a, dtype=float).ravel(order="F") for a in args]
    for i, a in enumerate(keep):
        buf.set_arg(i, memoryview(a))
    sp = f.sparsity_out(0)
    out = np.zeros(sp.nnz())
    buf.set_res(0, memoryview(out))
    trigger()
    if sp.is_dense():
        return out
    dense = np.zeros(sp.numel())  # the buffer holds the structural nonzeros only
    dense[np.array(sp.find(), dtype=int)] = out
    return dense


def call_padded(v: Variant, what: object, f: ca.Function, args: list[np.ndarray], rows: int,
                n: int) -> np.ndarray:
    """`call_mapped` of the variant's function `f` (named by `what`) at the n columns of
    `args`, through its map over the next power of two points (the extra columns repeat
    the last point and are dropped): windows between events have many lengths, and
    building a map for each cost 1.4 ms, more than evaluating it."""
    m = 1 << max(0, (n - 1).bit_length())
    if m != n:
        args = [np.concatenate([a, np.repeat(a[:, -1:], m - n, axis=1)], axis=1)
                for a in args]
    return call_mapped(v.mapped(what, f, m), args, rows, m)[:, :n]


def call_mapped(f: ca.Function, args: list[np.ndarray], rows: int, cols: int) -> np.ndarray:
    """A mapped function's (rows x cols) result, through `call`: converting a large DM
    result to numpy cost more than evaluating."""
    return call(f, *args).reshape(cols, rows).T
