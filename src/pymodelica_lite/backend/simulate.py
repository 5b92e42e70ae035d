"""Initialization and integration of a `DaeSystem` with CasADi (R7xx).

Consumes a `DaeSystem`; produces a `SimResult`. One compile builds the CasADi functions
(residual, event indicators, outputs, the explicit solution when the system is an ODE
after block solution); the Newton rootfinders (initialization, algebraics after events)
and the integrators (per output-window length) are made on first use and cached.
Parameters are inputs of every function, so changing a parameter does not rebuild
anything. An ODE whose initial conditions each fix a state is initialized without a
Newton solve.

The integration runs window by window over the output grid, with CVODES on x' = xd(x) for
an ODE after block solution, else IDAS on the semi-explicit form `x' = xd, 0 = F(...)`, in
scaled time `t = t0 + tau*h` so that one integrator serves any window. Events are driven
here, not by CasADi's event support (notes/casadi-3.8.md lists the cases where it fails):
relations are held constant during a window; after each window the indicators are checked
at every output point; at a sign change the crossing is located by an Illinois-type secant
search on re-integrations over the last interval, the state is taken at the left limit,
conditions are updated, when- clauses applied (reinit, discrete assignments), the event
iteration repeated until no condition changes, the algebraic variables re-solved, and the
run continues.
"""

from __future__ import annotations

import math
import time as _time
import warnings
from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np

from ..diagnostics import Note, PmlError
from .dae import INITIAL_FLAG, TERMINAL_FLAG, DaeSystem
from .results import SimResult, SimStats
from .symbolic import relation_value


class SimulationError(PmlError):
    """A failure while initializing or integrating (R7xx).

    R703 initial system not square     R706 integrator failure
    R704 initialization did not converge  R707 event iteration did not converge
    R705 re-initialization after an event failed  R708 assert failed / terminate
    """

    phase = "simulate"

    def __init__(self, code, message, span=None, *, hint=None, notes=(), time=None,
                 variables=()):
        super().__init__(code, message, span, hint=hint, notes=notes)
        self.time = time
        self.variables = tuple(variables)


@dataclass(frozen=True, slots=True)
class SimOptions:
    start_time: float = 0.0
    stop_time: float = 1.0
    intervals: int = 500
    tolerance: float = 1e-6
    max_steps: int = 100000
    # the most output intervals one integrator call covers (None: the whole grid); the
    # progress callback is called after each call, so this sets how often it is called
    max_window: int | None = None


class _Variant:
    """The CasADi functions of one DAE, i.e. of one choice of states."""

    def __init__(self, dae: DaeSystem) -> None:
        self.dae = dae
        d = dae
        self.nx = d.x_sym.shape[0]
        self.nz = d.z_sym.shape[0]
        self.nc = d.c_sym.shape[0]
        args = [d.x_sym, d.xd_sym, d.z_sym, d.p_sym, d.c_sym, d.t]
        names = ["x", "xd", "z", "p", "c", "t"]
        self.f_res = ca.Function("residual", args, [d.residual], names, ["r"])
        ind = ca.vertcat(*[r.indicator for r in d.relations]) if d.relations else ca.SX(0, 1)
        self.f_ind = ca.Function("indicators", args, [ind], names, ["g"])
        self.f_dind = self._indicator_rates(ind, args, names) if d.relations else None
        self.output_names = list(d.output_names)
        self._out_index = self._output_index()
        idx, coef, const = self._out_index
        # every output is sign * variable or a constant: one gather, two vector operations
        every = ca.vertcat(d.x_sym, d.xd_sym, d.z_sym, d.p_sym, d.c_sym, d.t)
        outs = every[[int(i) for i in idx]] * ca.DM(coef) + ca.DM(const) if len(idx) \
            else ca.SX(0, 1)
        self.f_out = ca.Function("outputs", args, [outs], names, ["y"])
        from .explicit import explicit_solution

        self.explicit_w = explicit_solution(d) if self.nx else None
        self._build_initialization()
        self._integrators: dict[tuple, ca.Function] = {}
        self._w_maps: dict[int, ca.Function] = {}
        self._out_maps: dict[int, ca.Function] = {}
        self.solver = "cvodes" if self.explicit_w is not None else "idas"
        if self.explicit_w is not None:
            self.f_w = ca.Function("algebraics", [d.x_sym, d.p_sym, d.c_sym, d.t],
                                   [self.explicit_w])
        self._whens = _compile_whens(d)
        self._asserts = [(ca.Function(f"assert{k}", args, [c]), msg, level, span)
                         for k, (c, msg, level, span) in enumerate(d.asserts)]
        self._initial_index = d.p.index(INITIAL_FLAG) if INITIAL_FLAG in d.p else None
        # terminal(): only for models that use it does the run end with one more point
        self._terminal_index = None
        if TERMINAL_FLAG in d.p:
            k = d.p.index(TERMINAL_FLAG)
            flag = d.p_sym[k]
            if ca.depends_on(d.residual, flag) or any(ca.depends_on(cond, flag)
                                                       for cond, *_ in d.whens):
                self._terminal_index = k

    @property
    def start_guess(self) -> np.ndarray:
        """The start values of (x, xd, z) as the initial guess (xd from 0)."""
        g = self.__dict__.get("_start_guess")
        if g is None:
            d = self.dae
            g = np.array([*(d.start.get(n, 0.0) for n in d.x), *([0.0] * len(d.x)),
                          *(d.start.get(n, 0.0) for n in d.z)], dtype=float)
            self._start_guess = g
        return g.copy()

    def _output_index(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions of the outputs in the concatenation (x, xd, z, p, c, t), with signs
        and constants (every output is a variable, an alias or a constant)."""
        d = self.dae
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

    def _indicator_rates(self, ind, args, names) -> ca.Function:
        """dg/dt of the indicators along the solution: the algebraic unknowns' rates come
        from the implicit function theorem, (dF/dw) w' = -(dF/dx x' + dF/dt)."""
        d = self.dae
        w = ca.vertcat(d.xd_sym, d.z_sym)
        jw = ca.jacobian(d.residual, w)
        rhs = ca.mtimes(ca.jacobian(d.residual, d.x_sym), d.xd_sym) + ca.jacobian(d.residual, d.t)
        wdot = -ca.solve(jw, rhs) if w.shape[0] else ca.SX(0, 1)
        dg = ca.mtimes(ca.jacobian(ind, d.x_sym), d.xd_sym) + ca.jacobian(ind, d.t)
        if w.shape[0]:
            dg = dg + ca.mtimes(ca.jacobian(ind, w), wdot)
        return ca.Function("indicator_rates", args, [dg], names, ["dg"])

    # ------------------------------------------------------------------ solvers
    @cached_property
    def _alg_solver(self) -> ca.Function | None:
        """Solve F(x, xd, z) = 0 for (xd, z) with x known (after events); built on first
        use (a Newton rootfinder over thousands of unknowns costs tens of milliseconds,
        and ODEs after block solution never need it)."""
        d = self.dae
        w = ca.vertcat(d.xd_sym, d.z_sym)
        par = ca.vertcat(d.x_sym, d.p_sym, d.c_sym, d.t)
        if not w.shape[0]:
            return None
        return ca.rootfinder("alg", "newton", {"x": w, "p": par, "g": d.residual},
                             {"abstol": 1e-10, "max_iter": 50, "error_on_fail": False})

    @cached_property
    def _init_solver(self) -> ca.Function | None:
        """The Newton solve of the initial system (built on first use)."""
        if not (self.init_ok and self._init_w.shape[0]):
            return None
        return ca.rootfinder("init", "newton", {"x": self._init_w, "p": self._init_par,
                                                "g": self._init_g},
                             {"abstol": 1e-10, "max_iter": 100, "error_on_fail": False})

    def _build_initialization(self) -> None:
        d = self.dae
        pu_idx = [d.p.index(n) for n in d.initial_unknowns]
        # fixed = false parameters are unknowns here: fresh symbols stand in for them
        pu = ca.vertcat(*[ca.SX.sym(d.p[i]) for i in pu_idx]) if pu_idx else ca.SX(0, 1)
        old = ca.vertcat(*[d.p_sym[i] for i in pu_idx]) if pu_idx else ca.SX(0, 1)
        residual = ca.substitute(d.residual, old, pu) if pu_idx else d.residual
        conds = [ca.substitute(ic.residual, old, pu) if pu_idx else ic.residual
                 for ic in d.initial_conditions]
        self._ic_texts = [ic for ic in d.initial_conditions]
        self._pu_idx = pu_idx
        w = ca.vertcat(d.x_sym, d.xd_sym, d.z_sym, pu)
        n_unknown = w.shape[0]
        n_eq = residual.shape[0] + len(conds)
        self._init_extra = []
        if n_eq < n_unknown:
            # too few conditions: states without one start from their start values (as
            # other tools do), with a warning naming them
            mentioned = set()
            for ic in d.initial_conditions:
                for s in ca.symvar(ic.residual):
                    mentioned.add(s.name())
            for i, name in enumerate(d.x):
                if n_eq >= n_unknown:
                    break
                if name not in mentioned:
                    value = d.start.get(name, 0.0)
                    conds.append(d.x_sym[i] - value)
                    self._init_extra.append(f"{name} = {value} (start value)")
                    n_eq += 1
        self.init_ok = n_eq == n_unknown
        self._init_counts = (n_eq, n_unknown)
        g = ca.vertcat(residual, *conds) if conds else residual
        par = ca.vertcat(d.p_sym, d.c_sym, d.t)
        self._init_w, self._init_par, self._init_g = w, par, g
        self._init_fn = ca.Function("init_residual", [w, par], [g])
        self._direct_init = self._direct_initialization(conds) if self.init_ok else None

    def _direct_initialization(self, conds: list) -> ca.Function | None:
        """x0(p, c, t) when the model is an ODE after block solution and each initial
        condition fixes one state, linearly, by parameters alone (`fixed = true` starts,
        `x = p`): then the initial system needs no Newton solve, only the explicit
        solution for the derivatives and the other unknowns."""
        d = self.dae
        if self.explicit_w is None or self._pu_idx or len(conds) != self.nx or not self.nx:
            return None
        g = ca.vertcat(*conds)
        if ca.depends_on(g, ca.vertcat(d.xd_sym, d.z_sym)):
            return None
        jac = ca.jacobian(g, d.x_sym)
        if ca.depends_on(jac, d.x_sym) or jac.nnz() != self.nx:
            return None
        sp = jac.sparsity()
        rows, cols = sp.get_triplet()
        if len(set(rows)) != self.nx or len(set(cols)) != self.nx:
            return None  # not one state per condition
        x0: list = [None] * self.nx
        zero = ca.DM.zeros(self.nx)
        r0 = ca.substitute(g, d.x_sym, zero)
        for i, j in zip(rows, cols):
            x0[j] = -r0[i] / jac[i, j]
        return ca.Function("direct_init", [ca.vertcat(d.p_sym, d.c_sym, d.t)],
                           [ca.vertcat(*x0)])

    def _integrator(self, m: int, tol: float, max_steps: int,
                    step0: float | None = None) -> ca.Function:
        """The integrator over one window of `m` output intervals (time scaled to [0, 1]);
        `step0`: the first step, in that scaled time (IDAS's own choice can fail)."""
        key = (m, tol, max_steps, step0)
        f = self._integrators.get(key)
        if f is not None:
            return f
        d = self.dae
        tau = ca.SX.sym("tau")
        t0 = ca.SX.sym("t0")
        h = ca.SX.sym("h")
        x = d.x_sym
        extra_state = self.nx == 0
        if extra_state:
            x = ca.SX.sym("_clock")
        grid = [k / m for k in range(1, m + 1)]
        par = ca.vertcat(d.p_sym, d.c_sym, t0, h)
        opts = {"reltol": tol, "abstol": tol * 1e-1, "max_num_steps": max_steps,
                "linear_solver": "csparse",
                # failures are reported by pml with names and times, not by SUNDIALS' prints
                "disable_internal_warnings": True, "show_eval_warnings": False}
        if step0 is not None:
            opts["step0"] = step0
        if self.explicit_w is not None and not extra_state:
            # an ODE after block solution: CVODES on x' = xd(x)
            xd_expr = self.explicit_w[:self.nx]
            ode = h * ca.substitute(xd_expr, d.t, t0 + tau * h)
            dae = {"x": x, "p": par, "t": tau, "ode": ode}
            f = ca.integrator(f"cvodes{m}", "cvodes", dae, 0.0, grid, opts)
        else:
            z = ca.vertcat(d.xd_sym, d.z_sym)
            alg = ca.substitute(d.residual, d.t, t0 + tau * h)
            ode = h * d.xd_sym if not extra_state else h
            dae = {"x": x, "z": z, "p": par, "t": tau, "ode": ode, "alg": alg}
            opts["calc_ic"] = False  # every start is consistent (initialization, events)
            # after index reduction, the algebraic unknowns (dummy derivatives, multipliers)
            # follow the states; leaving them out of the error test keeps IDAS from failing
            # on them (as other DAE codes do); without index reduction they stay in it
            if any(row.differentiated for row in d.rows) and not extra_state:
                opts["suppress_algebraic"] = True
            f = ca.integrator(f"idas{m}", "idas", dae, 0.0, grid, opts)
        self._integrators[key] = f
        return f

class CompiledModel:
    """A model ready to simulate many times (picklable: CasADi functions pickle). It holds
    one `_Variant` per state selection used so far; the default one comes from the
    structural selection, others are built when the numeric selection asks for them."""

    def __init__(self, dae: DaeSystem, parameters: dict[str, float], *, selector=None,
                 builder=None, dummies: tuple[int, ...] = ()) -> None:
        self.parameters = dict(parameters)
        self.default = _Variant(dae)
        self.default_dummies = tuple(dummies)
        self.variants: dict[tuple[int, ...], _Variant] = {self.default_dummies: self.default}
        self.selector = selector
        self._builder = builder  # rebuilds the DAE for another selection (not pickled)

    @property
    def dae(self) -> DaeSystem:
        return self.default.dae

    @property
    def output_names(self) -> list[str]:
        return self.default.output_names

    def variant(self, dummies: tuple[int, ...]) -> _Variant | None:
        v = self.variants.get(dummies)
        if v is None and self._builder is not None and self.selector is not None:
            v = _Variant(self._builder(self.selector.selection(dummies)))
            self.variants[dummies] = v
        return v

    # ------------------------------------------------------------------ simulation
    def simulate(self, options: SimOptions, parameters: dict[str, float] | None = None,
                 progress=None) -> SimResult:
        t_start = _time.perf_counter()
        d = self.dae
        pvals = np.array(d.p_values, dtype=float)
        if parameters:
            pvals = self._apply_overrides(parameters)
        run = _Run(self, options, pvals, progress)
        run.initialize()
        run.integrate()
        run.finish()
        values, compact = run.output_matrix()
        names, rows, index = self._result_layout()
        params = dict(zip(names, run.p[rows].tolist()))
        stats = run.stats
        stats.wall_time = _time.perf_counter() - t_start
        return SimResult(d.name, np.array(run.times), self.output_names, values, units=d.units,
                         descriptions=d.descriptions, parameters=params, stats=stats,
                         index=index, compact=compact)

    def _result_layout(self) -> tuple[list[str], np.ndarray, dict[str, int]]:
        """The user-visible parameters (their names and rows of p) and the name -> row
        index of the outputs: the same for every run, so built once (for models with
        tens of thousands of variables, building them per run cost more than a step)."""
        layout = self.__dict__.get("_layout")
        if layout is None:
            d = self.dae
            # the parameters; discrete variables and inputs (also in p) are trajectories
            rows = [i for i, n in enumerate(d.p[:d.n_parameters]) if not n.startswith("$")]
            layout = ([d.p[i] for i in rows], np.array(rows, dtype=int),
                      {n: i for i, n in enumerate(self.output_names)})
            self._layout = layout
        return layout

    def _apply_overrides(self, overrides: dict[str, float]) -> np.ndarray:
        from .parameters import evaluate_parameters

        values = evaluate_parameters(self.flat, {**self.overrides, **overrides})
        return np.array([values.get(n, v) for n, v in zip(self.dae.p, self.dae.p_values)])

    flat = None
    overrides: dict[str, float] = {}
    trace = None

    # CasADi symbols pickle only inside a CasADi pickling context; wrap the whole state so
    # that a compiled model pickles like any Python object (process pools for sweeps)
    def __getstate__(self):
        import pickle

        state = dict(self.__dict__)
        state.pop("trace", None)  # the compile trace is for inspection only
        state.pop("_layout", None)  # rebuilt on the first run
        state["_builder"] = None  # a closure; after unpickling the known variants remain
        for v in state["variants"].values():
            v._integrators = {}  # rebuilt on demand
            v._w_maps = {}
            v._out_maps = {}
        with ca.global_pickle_context():
            blob = pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL)
        return {"casadi_state": blob}

    def __setstate__(self, state):
        import pickle

        with ca.global_unpickle_context():
            self.__dict__.update(pickle.loads(state["casadi_state"]))


class _Run:
    """The state of one simulation run."""

    def __init__(self, model: CompiledModel, o: SimOptions, p: np.ndarray, progress) -> None:
        self.cm = model
        self.m = model.default
        self.dummies = model.default_dummies
        self.o = o
        self.p = p
        self.progress = progress
        self.times: list[float] = []
        self.stats = SimStats(solver="idas")
        self.warned: set[int] = set()
        self.terminated: str | None = None
        self._short_window = 0
        # IDAS picks its first step from the derivatives it is given, and those of the
        # algebraic unknowns start at zero: at tight tolerances every first step then fails
        # the error test (measured: a 12-state chain at 1e-9). After such a failure the
        # windows start with a step this small (scaled time) instead.
        self._step0: float | None = None
        # recorded points, in blocks sharing a variant, p and c:
        # (variant, x (nx, k), xd (nx, k), z (nz, k), p, c, times (k,))
        self.blocks: list[tuple] = []
        n = max(o.intervals, 1)
        self.grid = np.linspace(o.start_time, o.stop_time, n + 1)

    def output_matrix(self, compact: bool = True) -> tuple[np.ndarray | None, tuple | None]:
        """The outputs of every recorded point: (dense outputs x points, None), or, when
        all points share one variant (every output is a variable, a signed alias or a
        constant), (None, (data, rows, signs, offsets)) with the distinct values only
        (see `SimResult`): gathering tens of thousands of alias rows cost more than the
        integration. Points are recorded in blocks (see `_record_block`)."""
        blocks = self.blocks
        if not blocks:
            return np.zeros((len(self.m.output_names), 0)), None
        if compact and all(b[0] is blocks[0][0] for b in blocks):
            v = blocks[0][0]
            idx, coef, const = v._out_index
            nx, nz = v.nx, v.nz
            npar, nc = len(blocks[0][4]), len(blocks[0][5])
            total = sum(len(b[6]) for b in blocks)
            data = np.empty((2 * nx + nz + npar + nc + 1, total))
            col = 0
            for _, xs, xds, zs, p, c, ts in blocks:  # rows: x, xd, z, p, c, t
                k = len(ts)
                cols = slice(col, col + k)
                data[:nx, cols] = xs
                data[nx:2 * nx, cols] = xds
                data[2 * nx:2 * nx + nz, cols] = zs
                data[2 * nx + nz:2 * nx + nz + npar, cols] = p[:, None]
                data[2 * nx + nz + npar:-1, cols] = c[:, None]
                data[-1, cols] = ts
                col += k
            return None, (data, idx, coef, const)
        cols = []
        i = 0
        while i < len(blocks):  # runs of blocks with the same variant, one mapped call each
            j = i
            while j < len(blocks) and blocks[j][0] is blocks[i][0]:
                j += 1
            v = blocks[i][0]
            run = blocks[i:j]
            n = sum(len(b[6]) for b in run)
            stack = [np.hstack([b[k] for b in run]) for k in (1, 2, 3)]
            stack += [np.hstack([np.repeat(b[k][:, None], len(b[6]), axis=1) for b in run])
                      for k in (4, 5)]
            ts = np.concatenate([b[6] for b in run]).reshape(1, -1)
            fmap = v._out_maps.get(n)
            if fmap is None:
                fmap = v._out_maps[n] = v.f_out.map(n)
            cols.append(_evaluate_into_numpy(fmap, [*stack, ts], len(v.output_names), n))
            i = j
        return np.hstack(cols), None

    # ------------------------------------------------------------------ initialization
    def initialize(self) -> None:
        m, d = self.m, self.m.dae
        if not m.init_ok:
            n_eq, n_unk = m._init_counts
            what = "more" if n_eq > n_unk else "fewer"
            notes = [Note(f"{ic.kind}: {ic.text}", ic.span) for ic in d.initial_conditions]
            raise SimulationError(
                "R703", f"the initial system has {n_eq} equations for {n_unk} unknowns "
                        f"({what} initial conditions than states)", None,
                hint="remove 'fixed = true' or initial equations for variables that are not "
                     "independent" if n_eq > n_unk else
                     "add initial equations or 'fixed = true' start values", notes=notes[:12],
                time=self.o.start_time)
        if m._init_extra:
            shown = ", ".join(m._init_extra[:6])
            more = f" and {len(m._init_extra) - 6} more" if len(m._init_extra) > 6 else ""
            warnings.warn(f"states without initial condition start from their start values: "
                          f"{shown}{more}", stacklevel=4)
        t0 = self.o.start_time
        w = np.concatenate([m.start_guess, self.p[m._pu_idx]])
        c = self._conditions_from(w, t0, None)
        for _ in range(20):
            w = self._solve_init(w, c, t0)
            c_new = self._conditions_from(w, t0, c)
            if np.array_equal(c_new, c):
                break
            c = c_new
        else:
            raise SimulationError("R707", "the event iteration at initialization did not "
                                          "converge", None, time=t0)
        nx, nz = m.nx, m.nz
        self.x = w[:nx]
        self.xd = w[nx:2 * nx]
        self.z = w[2 * nx:2 * nx + nz]
        for k, i in enumerate(m._pu_idx):
            self.p[i] = w[2 * nx + nz + k]
        self.c = c
        self.t = t0
        self._initial_whens()
        self._select_states(initial=True)
        self._record()

    # ------------------------------------------------------------------ state selection
    _SWITCH_BELOW = 0.5  # consider switching when the current choice's pivot quality is below

    def _graph_values(self) -> np.ndarray:
        d = self.m.dae
        vals = dict(zip(d.x, self.x))
        vals.update(zip(d.xd, self.xd))
        vals.update(zip(d.z, self.z))
        return np.array([vals[n] for n in d.graph_names])

    def _select_states(self, *, initial: bool = False, force: bool = False) -> bool:
        """Switch to the best-conditioned choice of states if the current one is poor
        (Mattsson & Söderlind's dummy derivatives chosen numerically); True if switched."""
        sel = self.cm.selector
        if sel is None:
            return False
        vals = self._graph_values()
        current = sel.quality_of(self.dummies, vals, self.p, self.c, self.t)
        if not force and not initial and current >= self._SWITCH_BELOW:
            return False
        best, quality = sel.choose(vals, self.p, self.c, self.t)
        if best == self.dummies or not sel.valid(best):
            return False
        if not force and quality <= 1.5 * current:
            return False  # hysteresis: switch only for a clearly better choice
        v = self.cm.variant(best)
        if v is None:
            return False
        by_name = dict(zip(self.m.dae.graph_names, vals))
        d = v.dae
        self.m, self.dummies = v, best
        self.x = np.array([by_name[n] for n in d.x])
        self.xd = np.array([by_name[n] for n in d.xd])
        self.z = np.array([by_name[n] for n in d.z])
        self.stats.state_switches.append((self.t, d.x))
        return True

    def _initial_whens(self) -> None:
        """`when initial()` clauses act once, at initialization (their condition is true
        with initial() = 1 and false with initial() = 0)."""
        m = self.m
        if m._initial_index is None or not m._whens:
            return
        p1 = self.p.copy()
        p1[m._initial_index] = 1.0
        p0 = self.p
        if self._fire_whens(p0, self.c, p1, self.c):
            self.p[m._initial_index] = 0.0  # initial() holds only during initialization
            self._resolve_algebraics()
            self._apply_event()  # the relations and clauses that depend on what it set

    def finish(self) -> None:
        """terminal() becomes true at the end of the run (the stop time, or terminate()):
        `when terminal()` clauses act, the event iteration settles the relations, and the
        point is recorded again (as an event's right limit), for models that use it."""
        m = self.m
        if m._terminal_index is None:
            return
        p1 = self.p.copy()
        p1[m._terminal_index] = 1.0
        self._fire_whens(self.p, self.c, p1, self.c)
        self.p[m._terminal_index] = 1.0
        self._resolve_algebraics()
        self._apply_event()
        self._record()

    def _conditions_from(self, w, t, c_old) -> np.ndarray:
        m = self.m
        if m.nc == 0:
            return np.zeros(0)
        nx, nz = m.nx, m.nz
        c = c_old if c_old is not None else np.zeros(m.nc)
        g = np.array(m.f_ind(w[:nx], w[nx:2 * nx], w[2 * nx:2 * nx + nz], self.p, c, t)).ravel()
        return np.array([relation_value(r.op, gi) for r, gi in zip(m.dae.relations, g)])

    def _solve_init(self, w, c, t) -> np.ndarray:
        m = self.m
        par = np.concatenate([self.p, c, [t]])
        if not m._init_w.shape[0]:
            return w
        if m._direct_init is not None:
            x0 = _call(m._direct_init, par)
            sol = np.concatenate([x0, _call(m.f_w, x0, self.p, c, np.array([t]))])
        else:
            sol = np.array(m._init_solver(w, par)).ravel()
        res = _call(m._init_fn, sol, par)
        if not np.all(np.isfinite(res)) or np.max(np.abs(res), initial=0.0) > 1e-6:
            sol = self._init_fallback(w, par)
            res = np.array(m._init_fn(sol, par)).ravel()
        if not np.all(np.isfinite(res)) or np.max(np.abs(res), initial=0.0) > 1e-6:
            worst = int(np.argmax(np.abs(np.nan_to_num(res, nan=np.inf))))
            where = m.dae.rows[worst] if worst < len(m.dae.rows) else None
            ics = m._ic_texts
            text = where.text if where else (ics[worst - len(m.dae.rows)].text
                                             if worst - len(m.dae.rows) < len(ics) else "")
            raise SimulationError(
                "R704", f"initialization failed: the equation '{text}' cannot be satisfied "
                        f"(residual {res[worst]:.3g})", where.span if where else None,
                hint="check start values, 'fixed = true' settings and initial equations for "
                     "conflicts", time=t, variables=[text])
        return sol

    def _init_fallback(self, w, par) -> np.ndarray:
        m = self.m
        x = ca.SX.sym("w", w.shape[0])
        pp = ca.DM(par)
        g = m._init_fn(x, pp)
        try:
            solver = ca.nlpsol("init_nlp", "ipopt", {"x": x, "f": 0, "g": g},
                               {"ipopt.print_level": 0, "print_time": False,
                                "ipopt.sb": "yes"})
            sol = solver(x0=w, lbg=0, ubg=0)
            return np.array(sol["x"]).ravel()
        except Exception:  # noqa: BLE001 - the caller reports the failure with names
            return w

    # ------------------------------------------------------------------ output
    def _record(self) -> None:
        """Keep the current point (a block of one, see `_record_block`)."""
        self._record_block(self.x.reshape(-1, 1).copy(), self.xd.reshape(-1, 1).copy(),
                           self.z.reshape(-1, 1).copy(), np.array([self.t], dtype=float))

    def _record_block(self, xs: np.ndarray, xds: np.ndarray, zs: np.ndarray,
                      ts: np.ndarray) -> None:
        """Keep points of the current variant, p and c (one column each); the outputs of
        all of them are evaluated or gathered at the end, not point by point (that cost
        more than the integration). Assertions are checked at every point."""
        m = self.m
        p, c = self.p.copy(), self.c.copy()
        self.times.extend(ts.tolist())
        self.blocks.append((m, xs, xds, zs, p, c, ts))
        for j in range(len(ts)) if m._asserts else ():
            t = float(ts[j])
            args = (xs[:, j], xds[:, j], zs[:, j], p, c, t)
            for k, (fn, msg, level, span) in enumerate(m._asserts):
                if float(fn(*args)) == 0.0:
                    if level == 2:
                        t = self._first_violation(fn, xs, xds, zs, ts, j)
                        raise SimulationError("R708", f"assertion failed at t = {t:.6g}: {msg}",
                                              span, time=t)
                    if k not in self.warned:
                        self.warned.add(k)
                        warnings.warn(f"assertion (warning level) at t = {t:.6g}: {msg}",
                                      stacklevel=4)

    def _first_violation(self, fn, xs, xds, zs, ts, j) -> float:
        """When the assertion `fn` first fails, between the point before column `j` (of
        this block, or the last recorded one) and column j: bisection on the integrated
        solution, to the tolerance of time events (assertions make no events of their
        own, so they are checked at the recorded points and then located)."""
        if j > 0:
            t0, x0, xd0, z0 = float(ts[j - 1]), xs[:, j - 1], xds[:, j - 1], zs[:, j - 1]
        elif len(self.blocks) > 1 and self.blocks[-2][0] is self.m:
            prev = self.blocks[-2]
            t0, x0, xd0, z0 = float(prev[6][-1]), prev[1][:, -1], prev[2][:, -1], prev[3][:, -1]
        else:
            return float(ts[j])
        good, bad = t0, float(ts[j])
        try:
            for _ in range(60):
                if bad - good <= 1e-10 * max(1.0, abs(bad)):
                    break
                mid = 0.5 * (good + bad)
                x, xd, z = self._state_at(t0, x0, xd0, z0, mid)
                if float(fn(x, xd, z, self.p, self.c, mid)) == 0.0:
                    bad = mid
                else:
                    good = mid
        except SimulationError:
            pass  # the integration itself fails there: report what is known
        return bad

    # ------------------------------------------------------------------ integration
    def integrate(self) -> None:
        if self.terminated is not None:  # terminate() in a when initial()
            warnings.warn(f"terminate at t = {self.t:.6g}: {self.terminated}", stacklevel=3)
            return
        grid = self.grid
        k = 0  # index of the last grid point reached
        while k < len(grid) - 1:
            t_a = self.t
            remaining = grid[k + 1:]
            n = len(remaining)
            if self._short_window:
                n = min(n, self._short_window)  # after a failure: shorter windows
            if self.o.max_window:
                n = min(n, self.o.max_window)
            h = remaining[n - 1] - t_a
            if abs(t_a - grid[k]) > 1e-14 * max(1.0, abs(t_a)):
                # after an event inside an interval: finish that interval first
                n, h = 1, grid[k + 1] - t_a
            try:
                xs, zs = self._window(t_a, h, n)
            except SimulationError as err:
                if self._step0 is None and self.m.solver == "idas":
                    self._step0 = min(1e-6, max(1e-12, 10 * self.o.tolerance))
                    continue
                # the current states may have become singular inside the window, or the
                # solution fails somewhere in it: advance in shorter windows (switching
                # states where the choice degrades) down to one output interval
                if n > 1:
                    self._short_window = max(1, n // 8)
                    continue
                if self.cm.selector is not None and self._select_states(force=True):
                    continue
                self._locate_failure(t_a, h, err)
            event_at = self._first_event(xs, zs, t_a, h, n)
            upto = n if event_at is None else event_at
            switched = False
            nx = self.m.nx
            if self.cm.selector is None and upto:  # the whole run of points at once
                ts = t_a + h * np.arange(1, upto + 1) / n
                self._record_block(xs[:, :upto], zs[:nx, :upto], zs[nx:, :upto], ts)
                self.t = float(ts[-1])
                self.x = xs[:, upto - 1].copy()
                self.xd, self.z = zs[:nx, upto - 1].copy(), zs[nx:, upto - 1].copy()
                k += upto
            for i in range(upto) if self.cm.selector is not None else ():
                self.t = t_a + h * (i + 1) / n
                self.x = xs[:, i]
                self.xd, self.z = zs[:nx, i], zs[nx:, i]
                self._record()
                k += 1
                if self._select_states():
                    switched = True
                    break
            if switched:
                event_at = None  # the window is restarted from the switch point
                if self.progress is not None:
                    self.progress(self.t)
                continue
            if self.progress is not None:
                self.progress(self.t)
            if event_at is not None:
                left_t = t_a + h * event_at / n if event_at else t_a
                right_t = t_a + h * (event_at + 1) / n
                self._handle_event(left_t, right_t)
                if self.terminated is not None:
                    warnings.warn(f"terminate at t = {self.t:.6g}: {self.terminated}",
                                  stacklevel=3)
                    return
                if abs(self.t - grid[k + 1] if k + 1 < len(grid) else 0) < 1e-14:
                    k += 1

    def _window(self, t0, h, n):
        m = self.m
        f = m._integrator(n, self.o.tolerance, self.o.max_steps,
                          self._step0 if m.solver == "idas" else None)
        z0 = np.concatenate([self.xd, self.z])
        x0 = self.x if m.nx else np.zeros(1)
        par = np.concatenate([self.p, self.c, [t0, h]])
        # through a CasADi function buffer: the results land in numpy arrays directly
        # (converting the DM results cost as much as the integration itself)
        buf, trigger = f.buffer()
        x0 = np.ascontiguousarray(x0, dtype=float)
        par = np.ascontiguousarray(par, dtype=float)
        z0 = np.ascontiguousarray(z0, dtype=float)
        xf = np.zeros(len(x0) * n)
        buf.set_arg(f.index_in("x0"), memoryview(x0))
        buf.set_arg(f.index_in("p"), memoryview(par))
        buf.set_res(f.index_out("xf"), memoryview(xf))
        zf = None
        if m.explicit_w is None:
            zf = np.zeros(len(z0) * n)
            buf.set_arg(f.index_in("z0"), memoryview(z0))
            buf.set_res(f.index_out("zf"), memoryview(zf))
        try:
            with _quiet():
                trigger()
        except RuntimeError as e:
            self._integration_failed(t0, h, str(e))
        self.stats.integrator_calls += 1
        self.stats.solver = m.solver
        self.stats.steps += int(buf.stats().get("nsteps", 0) or 0)
        xs = xf.reshape(n, -1).T if m.nx else np.zeros((0, n))
        if m.explicit_w is not None:
            ts = t0 + h * np.arange(1, n + 1) / n
            fmap = m._w_maps.get(n)
            if fmap is None:
                fmap = m._w_maps[n] = m.f_w.map(n)
            zs = _evaluate_into_numpy(fmap, [xs, np.tile(self.p, (n, 1)).T,
                                             np.tile(self.c, (n, 1)).T, ts.reshape(1, -1)],
                                      m.nx + m.nz, n)
        else:
            zs = zf.reshape(n, -1).T
        return xs, zs

    def _locate_failure(self, t_a: float, h: float, err: SimulationError) -> None:
        """Narrow the failure down inside one output interval (bisection on how far the
        integration gets), then raise with that time and the state values there."""
        good, bad = t_a, t_a + h
        x, xd, z = self.x, self.xd, self.z
        for _ in range(30):
            mid = 0.5 * (good + bad)
            try:
                x1, xd1, z1 = self._state_at(good, x, xd, z, mid)
            except SimulationError:
                bad = mid
                continue
            if not (np.all(np.isfinite(x1)) and np.all(np.isfinite(z1))):
                bad = mid
                continue
            good, x, xd, z = mid, x1, xd1, z1
            if bad - good <= 1e-9 * max(1.0, abs(bad)):
                break
        d = self.m.dae
        order = np.argsort(-np.abs(x)) if len(x) else []
        shown = [f"{d.x[i]} = {x[i]:.4g}" for i in list(order)[:6]]
        step = max(bad - good, 0.0)
        raise SimulationError(
            "R706", f"the integration failed at t = {good:.6g}: {err.message.split(': ', 1)[-1]} "
                    f"(the step size fell below {step:.2g} s)", None,
            hint="the solution may grow without bound or the equations become singular "
                 "there; the states are " + ", ".join(shown) if shown else
                 "the equations may become singular there",
            time=good, variables=[d.x[i] for i in list(order)[:6]])

    def _integration_failed(self, t0, h, message):
        import re

        m = self.m
        detail = message.splitlines()[-1] if message else ""
        t_fail = t0
        mt = re.search(r"t = ([0-9.eE+-]+)", message)
        if mt:
            try:
                t_fail = t0 + float(mt.group(1)) * h
            except ValueError:
                pass
        names = list(m.dae.x[:8])
        raise SimulationError(
            "R706", f"the integrator failed near t = {t_fail:.6g}: {_solver_words(detail)}",
            None,
            hint="the model may be singular or stiff there (check the equations of "
                 + ", ".join(names) + "); try a smaller tolerance or output interval",
            time=t_fail, variables=names)

    def _first_event(self, xs, zs, t0, h, n):
        m = self.m
        if m.nc == 0:
            return None
        nx = m.nx
        for i in range(n):
            t = t0 + h * (i + 1) / n
            g = np.array(m.f_ind(xs[:, i], zs[:nx, i], zs[nx:, i], self.p, self.c, t)).ravel()
            now = np.array([relation_value(r.op, gi) for r, gi in zip(m.dae.relations, g)])
            if not np.array_equal(now, self.c):
                return i
        return None

    def _state_at(self, t_a, x, xd, z, t):
        """Integrate from (t_a, state) to t with the current conditions."""
        if t <= t_a:
            return x, xd, z
        m = self.m
        f = m._integrator(1, self.o.tolerance, self.o.max_steps,
                          self._step0 if m.solver == "idas" else None)
        par = np.concatenate([self.p, self.c, [t_a, t - t_a]])
        x0 = x if m.nx else np.zeros(1)
        try:
            with _quiet():
                return self._state_at_call(f, m, x0, xd, z, par, t)
        except RuntimeError as e:
            self._integration_failed(t_a, t - t_a, str(e))

    def _state_at_call(self, f, m, x0, xd, z, par, t):
        if m.explicit_w is not None:
            out = f(x0=x0, p=par)
            xf = np.array(out["xf"]).ravel()
            zf = np.array(m.f_w(xf, self.p, self.c, t)).ravel()
        else:
            out = f(x0=x0, z0=np.concatenate([xd, z]), p=par)
            zf = np.array(out["zf"]).ravel()
            xf = np.array(out["xf"]).ravel() if m.nx else np.zeros(0)
        self.stats.integrator_calls += 1
        return xf, zf[:m.nx], zf[m.nx:]

    def _handle_event(self, t_a, t_b) -> None:
        """Locate the first crossing in (t_a, t_b], then apply the event."""
        m = self.m
        x_a, xd_a, z_a = self.x, self.xd, self.z

        def indicator_values(t):
            x, xd, z = self._state_at(t_a, x_a, xd_a, z_a, t)
            g = np.array(m.f_ind(x, xd, z, self.p, self.c, t)).ravel()
            return g, (x, xd, z)

        g_a = np.array(m.f_ind(x_a, xd_a, z_a, self.p, self.c, t_a)).ravel()
        g_b, _ = indicator_values(t_b)
        flipped = [i for i, r in enumerate(m.dae.relations)
                   if relation_value(r.op, g_b[i]) != self.c[i]]
        # locate each flipped indicator's crossing; the earliest one is the event
        best_t = t_b
        for i in flipped:
            t_i = _locate(lambda t, i=i: indicator_values(t)[0][i], t_a, t_b, g_a[i], g_b[i],
                          self.o.tolerance)
            best_t = min(best_t, t_i)
        x, xd, z = self._state_at(t_a, x_a, xd_a, z_a, best_t)
        self.t, self.x, self.xd, self.z = best_t, x, xd, z
        if not (self.times and best_t - self.times[-1] <= 1e-14 * max(1.0, abs(best_t))):
            self._record()  # left limit (an event at an output point has it already)
        self._apply_event()
        self._record()  # right limit
        self.stats.events += 1
        self.stats.event_times.append(best_t)

    def _apply_event(self) -> None:
        m = self.m
        for _ in range(50):
            c_new = self._conditions_at_state()
            changed = not np.array_equal(c_new, self.c)
            c_old, self.c = self.c, c_new
            fired = self._apply_whens(c_old)
            if fired or changed:
                self._resolve_algebraics()
            if not changed and not fired:
                return
            if not fired and np.array_equal(self._conditions_at_state(), self.c):
                return
        raise SimulationError("R707", f"the event iteration at t = {self.t:.6g} did not converge",
                              None, time=self.t)

    def _conditions_at_state(self) -> np.ndarray:
        """The relations just after the current instant: an indicator that is zero up to
        the root-finding accuracy takes the side it is moving to (else a bouncing ball
        would see a second event right after the first, when h leaves zero again)."""
        m = self.m
        if m.nc == 0:
            return np.zeros(0)
        args = (self.x, self.xd, self.z, self.p, self.c, self.t)
        g = np.array(m.f_ind(*args)).ravel()
        dg = np.array(m.f_dind(*args)).ravel()
        out = []
        for r, gi, di in zip(m.dae.relations, g, dg):
            if abs(gi) <= 1e-9 * (1.0 + abs(di)) and di != 0.0 and np.isfinite(di):
                gi = di
            out.append(relation_value(r.op, gi))
        return np.array(out)

    def _apply_whens(self, c_old) -> bool:
        return self._fire_whens(self.p, c_old, self.p, self.c)

    def _fire_whens(self, p_before, c_before, p_after, c_after) -> bool:
        """Act on the when-clauses whose condition rises from (p_before, c_before) to
        (p_after, c_after) at the current state: assignments to discrete variables,
        reinit of states and terminate. The conditions are those of the state before the
        event; the actions are applied clause by clause, so that a clause reads what an
        earlier one assigned (`b = a` after `a = pre(a) + 1`), while pre(v) is v before the
        event (`a = pre(b); b = pre(a)` swaps). Of the branches of one when/elsewhen, the
        first whose condition rises acts. `self.p` becomes `p_after` with the
        assignments. True if a clause acted."""
        x0 = self.x
        fired = False
        acted: set[int] = set()  # when-equations one of whose branches acted
        pre = np.array(p_before, dtype=float)
        new_x, new_p = self.x.copy(), np.array(p_after, dtype=float)
        for clause in self.m._whens:
            if clause.group in acted:
                continue  # an earlier branch of the same when/elsewhen acted
            before = float(clause.condition(x0, self.xd, self.z, p_before, c_before, self.t))
            after = float(clause.condition(x0, self.xd, self.z, p_after, c_after, self.t))
            if after and not before:
                fired = True
                acted.add(clause.group)
                for kind, index, fn in clause.actions:
                    if kind == "terminate":
                        self.terminated = fn
                        continue
                    value = float(fn(new_x, self.xd, self.z, new_p, c_after, self.t, pre))
                    if kind == "reinit":
                        new_x[index] = value
                    else:
                        new_p[index] = value
        if fired:
            self.x, self.p = new_x, new_p
        return fired

    def _resolve_algebraics(self) -> None:
        m = self.m
        if m.explicit_w is not None:  # an ODE after block solution: evaluate, don't solve
            w = _call(m.f_w, self.x, self.p, self.c, np.array([self.t]))
        elif m._alg_solver is None:
            return
        else:
            w0 = np.concatenate([self.xd, self.z])
            par = np.concatenate([self.x, self.p, self.c, [self.t]])
            w = np.array(m._alg_solver(w0, par)).ravel()
        r = np.array(m.f_res(self.x, w[:m.nx], w[m.nx:], self.p, self.c, self.t)).ravel()
        if not np.all(np.isfinite(r)) or np.max(np.abs(r), initial=0.0) > 1e-6:
            worst = int(np.argmax(np.abs(np.nan_to_num(r, nan=np.inf))))
            row = m.dae.rows[worst]
            raise SimulationError(
                "R705", f"after the event at t = {self.t:.6g} the equation '{row.text}' has no "
                        f"solution", row.span, time=self.t, variables=[row.text])
        self.xd, self.z = w[:m.nx], w[m.nx:]


_SOLVER_FLAGS = [
    ("TOO_MUCH_WORK", "too many steps: the solution changes very fast there"),
    ("ERR_FAIL", "the error test failed repeatedly: the solution changes very fast or is not "
                 "smooth there"),
    ("ERR_FAILURE", "the error test failed repeatedly: the solution changes very fast or is "
                    "not smooth there"),
    ("RHSFUNC", "the equations could not be evaluated: a value became infinite or not a number"),
    ("RES_ERR", "the equations could not be evaluated: a value became infinite or not a number"),
    ("LSETUP", "the Jacobian became singular"),
    ("LSOLVE", "the Jacobian became singular"),
    ("CONV_FAIL", "the corrector iteration did not converge"),
    ("CONV_FAILURE", "the corrector iteration did not converge"),
    ("LINESEARCH", "the consistent initial values could not be found"),
]


def _solver_words(message: str) -> str:
    """A SUNDIALS failure in words (the message itself names C++ files)."""
    for flag, words in _SOLVER_FLAGS:
        if flag in message:
            return words
    return "the solver stopped"


def _call(f: ca.Function, *args: np.ndarray) -> np.ndarray:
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


def _evaluate_into_numpy(f: ca.Function, args: list[np.ndarray], rows: int,
                         cols: int) -> np.ndarray:
    """A mapped function's (rows x cols) result, through `_call`: converting a large DM
    result to numpy cost more than evaluating."""
    return _call(f, *args).reshape(cols, rows).T


class _quiet:  # noqa: N801 - a context manager used like a function
    """Silence what SUNDIALS prints on the C level (its messages name scaled window time
    and internal step data; pml reports failures itself, in the model's terms)."""

    def __enter__(self):
        import os
        import sys

        try:
            sys.stdout.flush()
            sys.stderr.flush()
            self.saved = (os.dup(1), os.dup(2))
            self.null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(self.null, 1)
            os.dup2(self.null, 2)
        except (OSError, ValueError, AttributeError):  # no real file descriptors (embedded)
            self.saved = None
        return self

    def __exit__(self, *exc):
        import os

        if self.saved is not None:
            os.dup2(self.saved[0], 1)
            os.dup2(self.saved[1], 2)
            for fd in (*self.saved, self.null):
                os.close(fd)
        return False


def _locate(g, a, b, ga, gb, tol) -> float:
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


@dataclass(frozen=True, slots=True)
class _WhenClause:
    condition: ca.Function
    actions: tuple  # (kind, index, ca.Function of (x, xd, z, p, c, t, pre(p)))
    group: int  # its when-equation: one branch of a when/elsewhen acts per event


def _compile_whens(d: DaeSystem) -> list[_WhenClause]:
    args = [d.x_sym, d.xd_sym, d.z_sym, d.p_sym, d.c_sym, d.t]
    pre = d.pre_p_sym if d.pre_p_sym is not None else ca.SX.sym("pre", d.p_sym.shape[0])
    out = []
    for k, (cond, actions, group) in enumerate(d.whens):
        cf = ca.Function(f"when{k}", args, [cond])
        acts = tuple((kind, index, value if kind == "terminate" else
                      ca.Function(f"when{k}_{i}", [*args, pre], [value]))
                     for i, (kind, index, value) in enumerate(actions))
        out.append(_WhenClause(cf, acts, group))
    return out
