#!/usr/bin/env python
"""Compile and simulate benchmark for pml (issue 4): a script, not a test.

    python benchmarks/simulate.py [--runs 5] [--sizes 10,100,1000,10000] [--skip-large]
                                  [--models chain_comp,chain_eq,rc_comp,rc_eq]
                                  [--slow 60] [--budget 300] [--ext-python PATH | --no-external]
                                  [--tools pymoca,rumoca] [--shared-ground-probe]
                                  [--profile] [--json out.json]

Models (generated .nmo text, N substituted into `parameter Integer N`):

- chain_comp  `ChainComp.Test`: a hanging chain of N masses (gravity), each joined to the
              previous one (or the fixed wall) by a Spring and a Damper in parallel, arrays of
              components connected with `connect` in for loops (3-member connection sets).
- chain_eq    `ChainEq.Test`: the same ODE with plain arrays of Real and for-equations.
- rc_comp     `RCComp.Test`: an RC ladder, constant source -> N x (resistor, capacitor to a
              local ground), arrays of components connected in for loops.
- rc_eq       `RCEq.Test`: the same ODE with plain arrays and for-equations.

Each model is run with stop time 1 s, 100 output intervals, tolerance 1e-6.

What is measured (median of --runs, time.perf_counter, gc.collect() before each call):

1. pml compile = `pml.flatten(name, file=..., cache=False)` (parse, instantiate, flatten,
   balance check) + `compile_flat(flat)`; the compile phases come from
   `compiled.trace.timings`.
2. pml simulate = `model.simulate(stop_time, intervals, tolerance)` on a compiled model whose
   integrator was already built by one warm-up run (the warm-up is reported as `sim1`).
3. The hand-written CasADi baseline of the same ODE, built directly with SX vector operations
   (slices and vertcat, numeric parameters), integrated with the same settings as pml's back
   end (reltol = tol, abstol = tol * ABSTOL_FACTOR, linear solver csparse, same output grid):
   IDAS on the semi-explicit form x' = xd, 0 = xd - f(x) (what pml does for DAEs), and
   CVODES on x' = f(x) (what pml does when the model is an ODE after block solution). Its
   "compile" is building the expressions, the Function and both integrators.
4. pymoca and rumoca, where an interpreter that has them is found (--ext-python, default
   /tmp/benchvenv/bin/python; never install them into the project's venv), in a worker
   subprocess that times each call itself: pymoca = `transfer_model` + an IDAS integrator
   on its `dae_residual_function` (MX, same settings); rumoca = `Session().loads` and
   `Model.simulate` (its own BDF solver, rtol = tol, atol = tol * ABSTOL_FACTOR).

The runs interleave (pml, baseline, pymoca, rumoca, pml, baseline, ...) because the machine
is shared. The results are checked against each other: max |difference| of the first,
middle and last state (position, or capacitor voltage) over the whole output grid, pml and
each tool against the CVODES baseline. A tool that fails prints why; a measurement slower than
--slow seconds is not repeated (the table marks it `(1)`); an external call that gives no
answer within --budget seconds is stopped (the worker is killed and restarted) and that tool
is not tried on that model at larger N; and an external tool whose
projected time for one call at the next size exceeds --budget seconds (linear extrapolation
of its slowest compile or simulate call) is skipped there, with a message. --skip-large skips N >= 10000.

Targets (issue 4): simulate <= 1.5x the hand-written baseline at N = 1000 (compared with the
baseline that uses the same integrator as pml); compile at N = 1000 < 2 s; compile time
roughly linear up to N = 10000 (the exponent of a least-squares log-log fit over N >= 100).

With --profile, the compile of each model at N = 1000 is profiled (cProfile of the whole
compile, its slowest phase named, top 15 by tottime), and one simulate run likewise.
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import os
import select
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

STOP_TIME = 1.0
INTERVALS = 100
TOLERANCE = 1e-6
ABSTOL_FACTOR = 0.1  # pml's back end: abstol = tol * 0.1 (backend/model.py, _integrator)
MAX_STEPS = 100000
DEFAULT_EXT_PYTHON = "/tmp/benchvenv/bin/python"

# physical parameters, shared by the .nmo text and the baselines
CHAIN = dict(m=1.0, c=100.0, d=2.0, g=9.81)
RC = dict(R=1.0, C=0.01, V=1.0)


# =======================================================================================
# Models


def chain_comp(n: int) -> str:
    return f"""package ChainComp
  connector Flange
    Real s;
    flow Real f;
  end Flange;
  model Mass
    parameter Real m = {CHAIN['m']};
    parameter Real g = {CHAIN['g']};
    Flange a, b;
    Real s(start = 0, fixed = true);
    Real v(start = 0, fixed = true);
  equation
    a.s = s;
    b.s = s;
    der(s) = v;
    m * der(v) = a.f + b.f + m * g;
  end Mass;
  model Spring
    parameter Real c = {CHAIN['c']};
    Flange a, b;
    Real f;
  equation
    f = c * (b.s - a.s);
    b.f = f;
    a.f = -f;
  end Spring;
  model Damper
    parameter Real d = {CHAIN['d']};
    Flange a, b;
    Real f;
  equation
    f = d * (der(b.s) - der(a.s));
    b.f = f;
    a.f = -f;
  end Damper;
  model Fixed
    Flange flange;
  equation
    flange.s = 0;
  end Fixed;
  model Test
    parameter Integer N = {n};
    Fixed fixed;
    Mass mass[N];
    Spring spring[N];
    Damper damper[N];
  equation
    connect(fixed.flange, spring[1].a);
    connect(fixed.flange, damper[1].a);
    for k in 1:N loop
      connect(spring[k].b, mass[k].a);
      connect(damper[k].b, mass[k].a);
    end for;
    for k in 1:N - 1 loop
      connect(mass[k].b, spring[k + 1].a);
      connect(mass[k].b, damper[k + 1].a);
    end for;
  end Test;
end ChainComp;
"""


def chain_eq(n: int) -> str:
    return f"""package ChainEq
  model Test
    parameter Integer N = {n};
    parameter Real m = {CHAIN['m']};
    parameter Real c = {CHAIN['c']};
    parameter Real d = {CHAIN['d']};
    parameter Real g = {CHAIN['g']};
    Real s[N](each start = 0, each fixed = true);
    Real v[N](each start = 0, each fixed = true);
    Real f[N + 1];
  equation
    f[1] = c * s[1] + d * v[1];
    for k in 2:N loop
      f[k] = c * (s[k] - s[k - 1]) + d * (v[k] - v[k - 1]);
    end for;
    f[N + 1] = 0;
    der(s) = v;
    for k in 1:N loop
      m * der(v[k]) = f[k + 1] - f[k] + m * g;
    end for;
  end Test;
end ChainEq;
"""


def rc_comp(n: int, *, shared_ground: bool = False) -> str:
    ground = "ground.p" if shared_ground else "gnd[k].p"
    gnd_decl = "" if shared_ground else "\n    Ground gnd[N];"
    return f"""package RCComp
  connector Pin
    Real v;
    flow Real i;
  end Pin;
  model Resistor
    parameter Real R = {RC['R']};
    Pin p, n;
    Real v;
    Real i;
  equation
    v = p.v - n.v;
    v = R * i;
    i = p.i;
    p.i + n.i = 0;
  end Resistor;
  model Capacitor
    parameter Real C = {RC['C']};
    Pin p, n;
    Real v(start = 0, fixed = true);
    Real i;
  equation
    v = p.v - n.v;
    C * der(v) = i;
    i = p.i;
    p.i + n.i = 0;
  end Capacitor;
  model ConstantVoltage
    parameter Real V = {RC['V']};
    Pin p, n;
    Real i;
  equation
    p.v - n.v = V;
    i = p.i;
    p.i + n.i = 0;
  end ConstantVoltage;
  model Ground
    Pin p;
  equation
    p.v = 0;
  end Ground;
  model Test
    parameter Integer N = {n};
    ConstantVoltage source;
    Ground ground;{gnd_decl}
    Resistor resistor[N];
    Capacitor capacitor[N];
  equation
    connect(source.n, ground.p);
    connect(source.p, resistor[1].p);
    for k in 1:N loop
      connect(resistor[k].n, capacitor[k].p);
      connect(capacitor[k].n, {ground});
    end for;
    for k in 1:N - 1 loop
      connect(resistor[k].n, resistor[k + 1].p);
    end for;
  end Test;
end RCComp;
"""


def rc_eq(n: int) -> str:
    return f"""package RCEq
  model Test
    parameter Integer N = {n};
    parameter Real R = {RC['R']};
    parameter Real C = {RC['C']};
    parameter Real V = {RC['V']};
    Real u[N](each start = 0, each fixed = true);
    Real i[N + 1];
  equation
    i[1] = (V - u[1]) / R;
    for k in 2:N loop
      i[k] = (u[k - 1] - u[k]) / R;
    end for;
    i[N + 1] = 0;
    for k in 1:N loop
      C * der(u[k]) = i[k] - i[k + 1];
    end for;
  end Test;
end RCEq;
"""


@dataclass(frozen=True)
class ModelSpec:
    key: str
    package: str
    generate: object  # n -> .nmo text
    physics: str  # "chain" or "rc": which baseline
    probe: str  # result name of state k, with {k}

    @property
    def name(self) -> str:
        return f"{self.package}.Test"


MODELS = {
    "chain_comp": ModelSpec("chain_comp", "ChainComp", chain_comp, "chain", "mass[{k}].s"),
    "chain_eq": ModelSpec("chain_eq", "ChainEq", chain_eq, "chain", "s[{k}]"),
    "rc_comp": ModelSpec("rc_comp", "RCComp", rc_comp, "rc", "capacitor[{k}].v"),
    "rc_eq": ModelSpec("rc_eq", "RCEq", rc_eq, "rc", "u[{k}]"),
}


def probe_indices(n: int) -> list[int]:
    return sorted({1, max(1, n // 2), n})


# =======================================================================================
# The hand-written CasADi baseline


def baseline_rhs(physics: str, n: int):
    """(x, f(x), x0) of the ODE, built with SX vector operations. The first n entries of x
    are the probed states (positions, capacitor voltages), in order."""
    import casadi as ca

    zero = ca.SX.zeros(1, 1)
    if physics == "chain":
        p = CHAIN
        x = ca.SX.sym("x", 2 * n)
        s, v = x[:n], x[n:]
        s_prev = ca.vertcat(zero, s[:n - 1])
        v_prev = ca.vertcat(zero, v[:n - 1])
        force = p["c"] * (s - s_prev) + p["d"] * (v - v_prev)  # spring + damper k
        force_next = ca.vertcat(force[1:], zero)
        rhs = ca.vertcat(v, (force_next - force) / p["m"] + p["g"])
        return x, rhs, [0.0] * (2 * n)
    p = RC
    u = ca.SX.sym("u", n)
    u_prev = ca.vertcat(ca.SX(p["V"]), u[:n - 1])
    i = (u_prev - u) / p["R"]
    i_next = ca.vertcat(i[1:], zero)
    return u, (i - i_next) / p["C"], [0.0] * n


class Baseline:
    """Both integrators of the hand-written ODE, built in __init__ (its compile time)."""

    def __init__(self, physics: str, n: int, tol: float, grid: list[float]) -> None:
        import casadi as ca

        x, rhs, x0 = baseline_rhs(physics, n)
        self.n = n
        self.f = ca.Function("f", [x], [rhs])
        opts = {"reltol": tol, "abstol": tol * ABSTOL_FACTOR, "max_num_steps": MAX_STEPS,
                "linear_solver": "csparse"}
        self.cvodes = ca.integrator("cvodes_ode", "cvodes", {"x": x, "ode": rhs}, 0.0, grid,
                                    opts)
        xd = ca.SX.sym("xd", x.shape[0])
        self.idas = ca.integrator("idas_dae", "idas",
                                  {"x": x, "z": xd, "ode": xd, "alg": xd - rhs}, 0.0, grid,
                                  {**opts, "calc_ic": False})
        self.x0 = ca.DM(x0)
        self.z0 = self.f(self.x0)  # consistent, as pml's initialization provides

    def run(self, which: str):
        import numpy as np

        if which == "cvodes":
            out = self.cvodes(x0=self.x0)
            f = self.cvodes
        else:
            out = self.idas(x0=self.x0, z0=self.z0)
            f = self.idas
        xs = np.hstack([np.array(self.x0), np.array(out["xf"])])
        return xs, int(f.stats().get("nsteps", 0))


# =======================================================================================
# pml


def pml_compile(spec: ModelSpec, file: Path):
    import pymodelica_lite as pml
    from pymodelica_lite.api import Model
    from pymodelica_lite.backend.compile import compile_flat

    t0 = time.perf_counter()
    flat = pml.flatten(spec.name, file=file, cache=False)
    t1 = time.perf_counter()
    compiled = compile_flat(flat)
    t2 = time.perf_counter()
    phases = {"flatten": t1 - t0, **compiled.trace.timings}
    phases["(compile_flat other)"] = max(0.0, (t2 - t1) - sum(compiled.trace.timings.values()))
    return Model(spec.name, flat, compiled, file=file), t2 - t0, phases


def pml_simulate(model, tol: float):
    return model.simulate(stop_time=STOP_TIME, intervals=INTERVALS, tolerance=tol)


def pml_probes(result, spec: ModelSpec, n: int):
    import numpy as np

    return np.array([np.asarray(result[spec.probe.format(k=k)], dtype=float)
                     for k in probe_indices(n)])


# =======================================================================================
# External tools: a worker process in an interpreter that has them

WORKER_TOOLS = ("pymoca", "rumoca")


def worker_main() -> int:
    """Runs in the external interpreter: JSON requests on stdin, one JSON reply per line."""
    import traceback

    state: dict = {}
    for line in sys.stdin:
        req = json.loads(line)
        try:
            reply = _worker_op(req, state)
        except BaseException as e:  # noqa: BLE001 - reported to the parent
            reply = {"ok": False, "error": f"{type(e).__name__}: {str(e).strip()[:300]}",
                     "trace": traceback.format_exc(limit=2)[-600:]}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()
    return 0


def _worker_op(req: dict, state: dict) -> dict:
    op, tool = req["op"], req.get("tool")
    if op == "probe":
        out = {}
        for t in WORKER_TOOLS:
            try:
                mod = __import__(t)
                out[t] = getattr(mod, "__version__", None) or (
                    mod.version() if hasattr(mod, "version") else "?")
            except Exception as e:  # noqa: BLE001
                out[t] = None
                out[t + "_error"] = f"{type(e).__name__}: {e}"
        return {"ok": True, "tools": out}
    if op == "forget":
        state.clear()
        gc.collect()
        return {"ok": True}
    if op == "compile":
        gc.collect()
        if tool == "pymoca":
            return _pymoca_compile(req, state)
        return _rumoca_compile(req, state)
    if op == "simulate":
        gc.collect()
        if tool not in state:
            raise RuntimeError("the model is not compiled in this worker (it was restarted)")
        if tool == "pymoca":
            return _pymoca_simulate(req, state)
        return _rumoca_simulate(req, state)
    raise ValueError(f"unknown op {op}")


def _pymoca_compile(req, state):
    import casadi as ca
    from pymoca.backends.casadi.api import transfer_model

    t0 = time.perf_counter()
    m = transfer_model(req["folder"], req["model"], {"cache": False})
    t1 = time.perf_counter()
    x = ca.vertcat(*[s.symbol for s in m.states])
    xd = ca.vertcat(*[s.symbol for s in m.der_states])
    z = ca.vertcat(*[s.symbol for s in m.alg_states])
    p = ca.vertcat(*[s.symbol for s in m.parameters])
    t = m.time
    consts = ca.vertcat(*[s.symbol for s in m.constants]) if m.constants else ca.MX(0, 1)
    inputs = ca.vertcat(*[s.symbol for s in m.inputs]) if m.inputs else ca.MX(0, 1)
    res = m.dae_residual_function(t, x, xd, z, inputs, consts, p)
    pvals = [float(s.value) for s in m.parameters]
    cvals = [float(s.value) for s in m.constants]
    res = ca.substitute([res], [consts], [ca.DM(cvals)])[0] if m.constants else res
    tol = req["tol"]
    grid = req["grid"]
    w = ca.vertcat(xd, z)
    opts = {"reltol": tol, "abstol": tol * req["abstol_factor"], "max_num_steps": MAX_STEPS,
            "linear_solver": "csparse", "calc_ic": True}
    f = ca.integrator("pymoca_idas", "idas", {"x": x, "z": w, "p": p, "t": t, "ode": xd,
                                              "alg": res}, 0.0, grid, opts)
    t2 = time.perf_counter()
    x0 = []
    for s in m.states:
        k = s.symbol.numel()
        try:
            vals = [float(v) for v in ca.DM(s.start).full().ravel()]
        except Exception:  # noqa: BLE001 - a symbolic start: use 0, as the models do
            vals = [0.0]
        x0.extend(vals if len(vals) == k else [vals[0]] * k)  # `each start` is one value
    names = []
    for s in m.states:
        k = s.symbol.numel()
        base = s.symbol.name()
        names.extend([base] if k == 1 else [f"{base}[{i + 1}]" for i in range(k)])
    state["pymoca"] = (f, x0, w.shape[0], pvals, names)
    return {"ok": True, "seconds": t2 - t0, "transfer": t1 - t0, "nx": len(x0),
            "nz": w.shape[0]}


def _pymoca_simulate(req, state):
    import numpy as np

    f, x0, nw, pvals, names = state["pymoca"]
    t0 = time.perf_counter()
    out = f(x0=x0, z0=[0.0] * nw, p=pvals)
    sec = time.perf_counter() - t0
    xs = np.hstack([np.array(x0).reshape(-1, 1), np.array(out["xf"])])
    probes = [xs[names.index(p)].tolist() if p in names else None for p in req["probes"]]
    return {"ok": True, "seconds": sec, "probes": probes, "steps": int(f.stats()["nsteps"])}


def _rumoca_compile(req, state):
    import rumoca as rm

    src = Path(req["file"]).read_text()
    t0 = time.perf_counter()
    m = rm.Session().loads(src, model=req["model"], filename=Path(req["file"]).name)
    sec = time.perf_counter() - t0
    state["rumoca"] = m
    return {"ok": True, "seconds": sec}


def _rumoca_simulate(req, state):
    import numpy as np
    import rumoca as rm

    m = state["rumoca"]
    tol = req["tol"]
    cfg = rm.SimConfig(solver="bdf", rtol=tol, atol=tol * req["abstol_factor"])
    t0 = time.perf_counter()
    r = m.simulate(t=(0.0, req["stop"]), dt=req["stop"] / req["intervals"], config=cfg)
    sec = time.perf_counter() - t0
    time_ = np.asarray(r.time, dtype=float)
    probes = []
    for p in req["probes"]:
        try:
            probes.append(np.asarray(r[p], dtype=float).tolist())
        except Exception:  # noqa: BLE001
            probes.append(None)
    return {"ok": True, "seconds": sec, "probes": probes, "time": time_.tolist()}


class Worker:
    """The parent's handle on the worker process (started and stopped by us)."""

    def __init__(self, python: str) -> None:
        self.python = python
        self.proc: subprocess.Popen | None = None
        self.start()

    def start(self) -> None:
        self.proc = subprocess.Popen(
            [self.python, str(Path(__file__).resolve()), "--worker"], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, bufsize=1,
            env={**os.environ, "PYTHONWARNINGS": "ignore"})

    def call(self, req: dict, timeout: float) -> dict:
        if self.proc is None or self.proc.poll() is not None:
            self.start()
        assert self.proc and self.proc.stdin and self.proc.stdout
        self.proc.stdin.write(json.dumps(req) + "\n")
        self.proc.stdin.flush()
        ready, _, _ = select.select([self.proc.stdout], [], [], timeout)
        if not ready:
            self.stop()
            return {"ok": False, "error": f"no answer within {timeout:.0f} s (worker stopped)"}
        line = self.proc.stdout.readline()
        if not line:
            self.stop()
            return {"ok": False, "error": "the worker died (crash or out of memory)"}
        return json.loads(line)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.proc = None


# =======================================================================================
# The benchmark


@dataclass
class Row:
    model: str
    n: int
    pml_compile: list[float] = field(default_factory=list)
    pml_phases: list[dict] = field(default_factory=list)
    pml_sim: list[float] = field(default_factory=list)
    pml_sim1: float | None = None
    pml_solver: str = ""
    pml_steps: int = 0
    pml_nx: int = 0
    pml_nz: int = 0
    base_compile: list[float] = field(default_factory=list)
    base_idas: list[float] = field(default_factory=list)
    base_cvodes: list[float] = field(default_factory=list)
    base_steps: dict = field(default_factory=dict)
    ext_compile: dict = field(default_factory=dict)  # tool -> [s]
    ext_sim: dict = field(default_factory=dict)
    ext_error: dict = field(default_factory=dict)
    diff: dict = field(default_factory=dict)  # who -> max |difference| vs cvodes baseline
    scale: float = 0.0
    error: str = ""


def med(xs):
    return statistics.median(xs) if xs else None


def timed(fn, *a):
    gc.collect()
    t = time.perf_counter()
    out = fn(*a)
    return out, time.perf_counter() - t


def max_diff(a, b) -> float:
    import numpy as np

    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return float("nan")
    return float(np.max(np.abs(a - b)))


def run_model(spec: ModelSpec, n: int, args, tmp: Path, worker: Worker | None,
              ext_tools: list[str], ext_skip: dict) -> Row:
    row = Row(spec.key, n)
    text = spec.generate(n)
    file = tmp / f"{spec.package}_{n}.nmo"
    file.write_text(text)
    folder = tmp / f"{spec.package}_{n}_mo"  # pymoca reads a folder of .mo files
    folder.mkdir(exist_ok=True)
    (folder / f"{spec.package}.mo").write_text(text)
    grid = [STOP_TIME * k / INTERVALS for k in range(1, INTERVALS + 1)]
    probes = [spec.probe.format(k=k) for k in probe_indices(n)]
    tools = [t for t in ext_tools if worker is not None and not _skipped(t, spec, n, ext_skip)]
    runs = args.runs
    compile_req = {"op": "compile", "file": str(file), "folder": str(folder),
                   "model": spec.name, "tol": args.tol, "grid": grid,
                   "abstol_factor": ABSTOL_FACTOR}

    # ---------------------------------------------------------------- compile (A B A B)
    model = base = None
    pml_alive = True
    live_tools = list(tools)
    for r in range(runs):
        if pml_alive:
            model = None
            gc.collect()
            try:
                (model, total, phases), _ = timed(pml_compile, spec, file)
            except Exception as e:  # noqa: BLE001 - reported in the table
                row.error = f"pml compile failed: {type(e).__name__}: {str(e).strip()[:300]}"
                pml_alive = False
                model = None
            else:
                row.pml_compile.append(total)
                row.pml_phases.append(phases)
                if total > args.slow:
                    pml_alive = False  # not repeated
        if r == 0 or row.base_compile and row.base_compile[-1] <= args.slow:
            base = None
            gc.collect()
            base, sec = timed(Baseline, spec.physics, n, args.tol, grid)
            row.base_compile.append(sec)
        for tool in list(live_tools):
            reply = worker.call({**compile_req, "tool": tool}, timeout=args.budget)
            if not reply.get("ok"):
                row.ext_error[tool] = "compile: " + reply.get("error", "?")
                live_tools.remove(tool)
                continue
            row.ext_compile.setdefault(tool, []).append(reply["seconds"])
            if reply["seconds"] > args.slow:
                live_tools.remove(tool)
    if model is None and not row.pml_compile:
        _external_sims(row, worker, [t for t in tools if t in row.ext_compile], spec, n,
                       probes, args, base)
        _remember_ext(row, spec, n, ext_skip)
        return row

    # ---------------------------------------------------------------- simulate
    import numpy as np

    last: dict = {}  # the baselines' trajectories
    try:
        res, row.pml_sim1 = timed(pml_simulate, model, args.tol)
        row.pml_solver = res.stats.solver
        row.pml_steps = res.stats.steps
        row.pml_nx, row.pml_nz = model.compiled.default.nx, model.compiled.default.nz
        pml_traj = pml_probes(res, spec, n)
    except Exception as e:  # noqa: BLE001
        row.error = f"pml simulate failed: {type(e).__name__}: {str(e).strip()[:300]}"
        pml_traj = None
    base.run("cvodes"), base.run("idas")  # warm-up (memory allocation), like pml's sim1
    sim_tools = [t for t in tools if t in row.ext_compile]
    sim_live = {"pml": pml_traj is not None, "idas": True, "cvodes": True,
                **{t: True for t in sim_tools}}
    ext_results = {}
    if sim_tools:
        for tool in sim_tools:  # warm-up, and their trajectories
            reply = _ext_sim(worker, tool, spec, probes, args, compile_req)
            if reply.get("ok"):
                ext_results[tool] = reply
                if reply["seconds"] > args.slow:  # too slow to repeat: this is the one run
                    row.ext_sim.setdefault(tool, []).append(reply["seconds"])
                    sim_live[tool] = False
            else:
                row.ext_error[tool] = "simulate: " + reply.get("error", "?")
                sim_live[tool] = False
    for _ in range(runs):
        if sim_live["pml"]:
            _, sec = timed(pml_simulate, model, args.tol)
            row.pml_sim.append(sec)
            sim_live["pml"] = sec <= args.slow
        for which, store in (("idas", row.base_idas), ("cvodes", row.base_cvodes)):
            if sim_live[which]:
                (xs, steps), sec = timed(base.run, which)
                store.append(sec)
                row.base_steps[which] = steps
                sim_live[which] = sec <= args.slow
                last[which] = xs
        for tool in sim_tools:
            if sim_live[tool]:
                reply = _ext_sim(worker, tool, spec, probes, args, compile_req)
                if not reply.get("ok"):
                    row.ext_error[tool] = "simulate: " + reply.get("error", "?")
                    sim_live[tool] = False
                    continue
                row.ext_sim.setdefault(tool, []).append(reply["seconds"])
                sim_live[tool] = reply["seconds"] <= args.slow
    # ---------------------------------------------------------------- agreement
    idx = [k - 1 for k in probe_indices(n)]
    ref = last["cvodes"] if "cvodes" in last else base.run("cvodes")[0]
    ref_p = ref[idx]
    row.scale = float(np.max(np.abs(ref_p)))
    if pml_traj is not None:
        row.diff["pml"] = max_diff(pml_traj, ref_p)
    if "idas" in last:
        row.diff["idas"] = max_diff(last["idas"][idx], ref_p)
    for tool, reply in ext_results.items():
        got = reply.get("probes") or []
        if got and all(g is not None for g in got):
            row.diff[tool] = max_diff(np.array(got), ref_p)
    if worker is not None and tools:
        worker.call({"op": "forget"}, timeout=60)
    _remember_ext(row, spec, n, ext_skip)
    return row


def _remember_ext(row: Row, spec: ModelSpec, n: int, ext_skip: dict) -> None:
    """The slowest single call of each tool at this size, to project the next size."""
    for tool, xs in row.ext_compile.items():
        worst = max(xs + row.ext_sim.get(tool, []))
        ext_skip.setdefault((tool, spec.key), []).append((n, worst))


def _ext_sim(worker, tool, spec, probes, args, compile_req=None) -> dict:
    req = {"op": "simulate", "tool": tool, "probes": probes, "tol": args.tol, "stop": STOP_TIME,
           "intervals": INTERVALS, "abstol_factor": ABSTOL_FACTOR}
    reply = worker.call(req, timeout=args.budget)
    if compile_req and "not compiled in this worker" in reply.get("error", ""):
        # another tool's timeout restarted the worker: compile again (untimed), then retry
        again = worker.call({**compile_req, "tool": tool}, timeout=args.budget)
        if again.get("ok"):
            reply = worker.call(req, timeout=args.budget)
    return reply


def _external_sims(row, worker, tools, spec, n, probes, args, base) -> None:
    """When pml failed to compile, still time the others' simulations."""
    for tool in tools:
        for _ in range(args.runs):
            reply = _ext_sim(worker, tool, spec, probes, args)
            if not reply.get("ok"):
                row.ext_error[tool] = "simulate: " + reply.get("error", "?")
                break
            row.ext_sim.setdefault(tool, []).append(reply["seconds"])
            if reply["seconds"] > args.slow:
                break
    if base is not None:
        for _ in range(args.runs):
            row.base_cvodes.append(timed(base.run, "cvodes")[1])
            row.base_idas.append(timed(base.run, "idas")[1])


def _skipped(tool: str, spec: ModelSpec, n: int, ext_skip: dict) -> bool:
    hist = ext_skip.get((tool, spec.key), [])
    if ("failed", tool, spec.key) in ext_skip:
        print(f"  skip {tool} on {spec.key} N={n}: it failed or timed out at a smaller N")
        return True
    if not hist:
        return False
    n_prev, sec = hist[-1]
    projected = sec * n / n_prev
    budget = ext_skip["budget"]
    if projected > budget:
        print(f"  skip {tool} on {spec.key} N={n}: projected time of one call {projected:.0f} s "
              f"> --budget {budget:.0f} s (linear from {sec:.1f} s at N={n_prev})")
        return True
    return False


# =======================================================================================
# Reporting


def fmt_s(x: float | None) -> str:
    if x is None:
        return "-"
    if x >= 100:
        return f"{x:.0f}"
    if x >= 10:
        return f"{x:.1f}"
    if x >= 1:
        return f"{x:.2f}"
    if x >= 0.01:
        return f"{x * 1e3:.0f}m"
    return f"{x * 1e3:.1f}m"


def fmt_r(a, b) -> str:
    if a is None or b is None or b <= 0:
        return "-"
    r = a / b
    return f"{r:.0f}x" if r >= 100 else f"{r:.1f}x" if r >= 10 else f"{r:.2f}x"


def runs_mark(xs, runs) -> str:
    return "" if len(xs) >= runs or not xs else f"({len(xs)})"


def print_tables(rows: list[Row], args, ext_tools) -> None:
    print("\nTimes: medians in seconds ('m' = milliseconds); (k) = only k runs (slower than "
          f"--slow {args.slow:g} s, not repeated).")
    print("compile: pml = flatten + compile_flat; base = hand-written SX + Function + both "
          "integrators.")
    print("sim: pml = model.simulate (integrator already built; sim1 = first run with the "
          "build); base idas/cvodes = one integrator call.")
    print("ratio = pml / baseline with the same integrator as pml (solver column). |diff| = max "
          "|pml - cvodes baseline| over the output grid of the first, middle and last state; "
          "idas = the same for the idas baseline; scale = max |state|.\n")
    hdr = (f"{'model':<11}{'N':>6} | {'pml comp':>9}{'base':>8}{'ratio':>8} | {'pml sim':>9}"
           f"{'sim1':>8}{'b idas':>8}{'b cvodes':>9}{'solver':>8}{'ratio':>8}{'vs best':>8}"
           f" | {'nx':>6}{'nz':>7}{'steps':>7}{'b st':>6} | {'|diff|':>8}{'idas':>8}{'scale':>7}")
    print(hdr)
    print("-" * len(hdr))
    for r in rows:
        pc, bc = med(r.pml_compile), med(r.base_compile)
        ps, bi, bcv = med(r.pml_sim), med(r.base_idas), med(r.base_cvodes)
        same = bcv if r.pml_solver == "cvodes" else bi
        best = min(x for x in (bi, bcv) if x is not None) if (bi or bcv) else None
        d = r.diff.get("pml")
        print(f"{r.model:<11}{r.n:>6} | {fmt_s(pc) + runs_mark(r.pml_compile, args.runs):>9}"
              f"{fmt_s(bc):>8}{fmt_r(pc, bc):>8} | "
              f"{fmt_s(ps) + runs_mark(r.pml_sim, args.runs):>9}{fmt_s(r.pml_sim1):>8}"
              f"{fmt_s(bi):>8}{fmt_s(bcv):>9}{r.pml_solver or '-':>8}{fmt_r(ps, same):>8}"
              f"{fmt_r(ps, best):>8} | {r.pml_nx:>6}{r.pml_nz:>7}{r.pml_steps:>7}"
              f"{r.base_steps.get(r.pml_solver, r.base_steps.get('cvodes', 0)):>6} | "
              f"{(f'{d:.1e}' if d is not None else '-'):>8}"
              f"{(f'{di:.1e}' if (di := r.diff.get('idas')) is not None else '-'):>8}"
              f"{r.scale:>7.3g}")
        if r.error:
            print(f"{'':17}! {r.error}")
    # phases
    phase_names: list[str] = []
    for r in rows:
        for ph in r.pml_phases:
            for k in ph:
                if k not in phase_names:
                    phase_names.append(k)
    if phase_names:
        print("\npml compile phases (median s over the runs):")
        abbrev = {"parameters": "params", "alias elimination": "aliases",
                  "index reduction": "pantelides", "state selection": "states",
                  "reassembly": "reassembly", "casadi functions": "functions",
                  "(compile_flat other)": "other"}
        short = {p: abbrev.get(p, p[:12]) for p in phase_names}
        print(f"{'model':<11}{'N':>6} " + "".join(f"{short[p]:>13}" for p in phase_names))
        for r in rows:
            if not r.pml_phases:
                continue
            cells = []
            for p in phase_names:
                vals = [ph.get(p, 0.0) for ph in r.pml_phases]
                cells.append(f"{fmt_s(med(vals)):>13}")
            print(f"{r.model:<11}{r.n:>6} " + "".join(cells))
    # external tools
    if ext_tools:
        print("\nexternal tools (medians; ratio = tool / hand-written baseline: compile vs base "
              "compile, sim vs cvodes baseline):")
        print(f"{'model':<11}{'N':>6} {'tool':<8}{'compile':>9}{'ratio':>9}{'sim':>9}"
              f"{'ratio':>9}{'|diff|':>9}  note")
        for r in rows:
            for tool in ext_tools:
                c, s = med(r.ext_compile.get(tool, [])), med(r.ext_sim.get(tool, []))
                note = r.ext_error.get(tool, "")
                if c is None and s is None and not note:
                    note = "skipped"
                d = r.diff.get(tool)
                print(f"{r.model:<11}{r.n:>6} {tool:<8}"
                      f"{fmt_s(c) + runs_mark(r.ext_compile.get(tool, []), args.runs):>9}"
                      f"{fmt_r(c, med(r.base_compile)):>9}"
                      f"{fmt_s(s) + runs_mark(r.ext_sim.get(tool, []), args.runs):>9}"
                      f"{fmt_r(s, med(r.base_cvodes)):>9}"
                      f"{(f'{d:.1e}' if d is not None else '-'):>9}  {note[:110]}")


def loglog_exponent(points: list[tuple[int, float]]) -> float | None:
    pts = [(math.log(n), math.log(t)) for n, t in points if t and t > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    return sxy / sxx if sxx else None


def check_targets(rows: list[Row]) -> None:
    print("\nTargets (issue 4):")
    by_model: dict[str, list[Row]] = {}
    for r in rows:
        by_model.setdefault(r.model, []).append(r)
    for key, rs in by_model.items():
        at = {r.n: r for r in rs}
        r = at.get(1000)
        if r is not None:
            ps = med(r.pml_sim)
            same = med(r.base_cvodes) if r.pml_solver == "cvodes" else med(r.base_idas)
            if ps is not None and same:
                ratio = ps / same
                print(f"  {key:<11} simulate N=1000: {ps * 1e3:.0f} ms = {ratio:.2f}x the "
                      f"{r.pml_solver} baseline ({same * 1e3:.0f} ms)  "
                      f"{'PASS' if ratio <= 1.5 else 'FAIL'} (<= 1.5x)")
            else:
                print(f"  {key:<11} simulate N=1000: not measured ({r.error or 'failed'})")
            pc = med(r.pml_compile)
            if pc is not None:
                print(f"  {key:<11} compile  N=1000: {pc:.2f} s  "
                      f"{'PASS' if pc < 2.0 else 'FAIL'} (< 2 s)")
            else:
                print(f"  {key:<11} compile  N=1000: not measured ({r.error or 'failed'})")
        pts = [(r.n, med(r.pml_compile)) for r in rs if r.n >= 100 and r.pml_compile]
        e = loglog_exponent(pts)
        if e is not None:
            local = []
            for (n0, t0), (n1, t1) in zip(pts, pts[1:]):
                local.append(f"{n0}->{n1}: {math.log(t1 / t0) / math.log(n1 / n0):.2f}")
            verdict = "PASS" if e <= 1.2 else "FAIL"
            print(f"  {key:<11} compile exponent (log-log fit, N = "
                  f"{', '.join(str(p[0]) for p in pts)}): {e:.2f}  {verdict} (<= 1.2 counts as "
                  f"roughly linear; local {'; '.join(local)})")


def profile_compile(spec: ModelSpec, n: int, tmp: Path, top: int = 15) -> None:
    import cProfile
    import pstats

    file = tmp / f"{spec.package}_{n}_profile.nmo"
    file.write_text(spec.generate(n))
    _, _, phases = pml_compile(spec, file)  # which phase is slowest (and a warm-up)
    slowest = max(phases, key=phases.get)
    print(f"\n--- profile {spec.key} N={n}: slowest phase '{slowest}' "
          f"({phases[slowest]:.2f} s of {sum(phases.values()):.2f} s); cProfile of the whole "
          f"compile, top {top} by tottime:")
    pr = cProfile.Profile()
    pr.enable()
    pml_compile(spec, file)
    pr.disable()
    st = pstats.Stats(pr)
    st.sort_stats("tottime").print_stats(top)


def profile_simulate(spec: ModelSpec, n: int, tmp: Path, tol: float, top: int = 15) -> None:
    import cProfile
    import pstats

    file = tmp / f"{spec.package}_{n}_profile.nmo"
    file.write_text(spec.generate(n))
    model, _, _ = pml_compile(spec, file)
    pml_simulate(model, tol)  # builds the integrator
    print(f"\n--- profile {spec.key} N={n}: model.simulate (integrator built), top {top} by "
          f"tottime:")
    pr = cProfile.Profile()
    pr.enable()
    pml_simulate(model, tol)
    pr.disable()
    pstats.Stats(pr).sort_stats("tottime").print_stats(top)


# =======================================================================================


def find_ext_python(args) -> str | None:
    if args.no_external:
        return None
    if args.ext_python:
        return args.ext_python
    if Path(DEFAULT_EXT_PYTHON).exists():
        return DEFAULT_EXT_PYTHON
    return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--sizes", default="10,100,1000,10000")
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--skip-large", action="store_true", help="skip N >= 10000")
    ap.add_argument("--tol", type=float, default=TOLERANCE)
    ap.add_argument("--slow", type=float, default=60.0,
                    help="a measurement slower than this is not repeated (seconds)")
    ap.add_argument("--budget", type=float, default=300.0,
                    help="skip an external tool where its projected compile exceeds this (s)")
    ap.add_argument("--ext-python", help="an interpreter with pymoca and/or rumoca")
    ap.add_argument("--no-external", action="store_true")
    ap.add_argument("--tools", default=",".join(WORKER_TOOLS),
                    help="which external tools to run (default: pymoca,rumoca)")
    ap.add_argument("--profile", action="store_true",
                    help="profile the compile (slowest phase named) and one simulate at N = 1000")
    ap.add_argument("--profile-size", type=int, default=1000)
    ap.add_argument("--shared-ground-probe", action="store_true",
                    help="also try the RC ladder with one shared ground (one N+2-member "
                         "connection set) at N = 1000, once")
    ap.add_argument("--json", help="write the raw measurements here")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        return worker_main()

    sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
    if args.skip_large:
        skipped = [n for n in sizes if n >= 10000]
        sizes = [n for n in sizes if n < 10000]
        if skipped:
            print(f"--skip-large: skipping N = {', '.join(map(str, skipped))} for every model")
    keys = [k.strip() for k in args.models.split(",") if k.strip()]
    specs = [MODELS[k] for k in keys]

    import casadi as ca

    import pymodelica_lite as pml

    print(f"pml {getattr(pml, '__version__', '?')} ({_git_describe()}), casadi {ca.__version__}, python "
          f"{sys.version.split()[0]}, {os.cpu_count()} cpus, load {os.getloadavg()[0]:.2f}")
    print(f"settings: stop {STOP_TIME} s, {INTERVALS} intervals, tolerance {args.tol:g} "
          f"(abstol {args.tol * ABSTOL_FACTOR:g}), runs {args.runs}, sizes {sizes}")

    worker = None
    ext_tools: list[str] = []
    py = find_ext_python(args)
    if py is None:
        print("external tools: none (no interpreter with pymoca/rumoca; pass --ext-python; "
              "install them in a separate venv, never in the project's)")
    else:
        worker = Worker(py)
        reply = worker.call({"op": "probe"}, timeout=120)
        tools = reply.get("tools", {}) if reply.get("ok") else {}
        wanted = [t.strip() for t in args.tools.split(",") if t.strip()]
        for t in WORKER_TOOLS:
            if t not in wanted:
                print(f"external tool: {t} not selected (--tools)")
            elif tools.get(t):
                ext_tools.append(t)
                print(f"external tool: {t} {tools[t]} ({py})")
            else:
                print(f"external tool: {t} not available in {py}: "
                      f"{tools.get(t + '_error', reply.get('error', '?'))}")
        if not ext_tools:
            worker.stop()
            worker = None

    rows: list[Row] = []
    ext_skip: dict = {"budget": args.budget}
    with tempfile.TemporaryDirectory(prefix="pml-simbench-") as d:
        tmp = Path(d)
        for n in sizes:
            for spec in specs:
                t0 = time.perf_counter()
                print(f"[{time.strftime('%H:%M:%S')}] {spec.key} N={n} ...", flush=True)
                row = run_model(spec, n, args, tmp, worker, ext_tools, ext_skip)
                rows.append(row)
                pc, ps = med(row.pml_compile), med(row.pml_sim)
                print(f"    pml compile {fmt_s(pc)}, sim {fmt_s(ps)}; base compile "
                      f"{fmt_s(med(row.base_compile))}, idas {fmt_s(med(row.base_idas))}, "
                      f"cvodes {fmt_s(med(row.base_cvodes))}"
                      + "".join(f"; {t} {fmt_s(med(row.ext_compile.get(t, [])))}/"
                                f"{fmt_s(med(row.ext_sim.get(t, [])))}" for t in ext_tools)
                      + f"  ({time.perf_counter() - t0:.0f} s)"
                      + (f"\n    ! {row.error}" if row.error else ""), flush=True)
                for t, e in row.ext_error.items():
                    print(f"    ! {t}: {e}")
                    if e.startswith("compile:") or "no answer within" in e:
                        ext_skip[("failed", t, spec.key)] = True  # not tried at larger N
        if worker is not None:
            worker.stop()
        print_tables(rows, args, ext_tools)
        check_targets(rows)
        if args.shared_ground_probe:
            shared_ground_probe(tmp)
        if args.profile:
            for spec in specs:
                for fn, extra in ((profile_compile, ()), (profile_simulate, (args.tol,))):
                    try:
                        fn(spec, args.profile_size, tmp, *extra)
                    except Exception as e:  # noqa: BLE001
                        print(f"\n--- profile {spec.key}: failed: {type(e).__name__}: {e}")
    if args.json:
        Path(args.json).write_text(json.dumps([r.__dict__ for r in rows], indent=1,
                                              default=str))
        print(f"\nraw measurements: {args.json}")
    return 0


def _git_describe() -> str:
    """The commit measured (read-only git calls), '+dirty' with uncommitted changes in src/."""
    repo = Path(__file__).resolve().parents[1]
    try:
        head = subprocess.run(["git", "-C", str(repo), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(repo), "status", "--porcelain", "--", "src"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "commit unknown"
    return (head or "commit unknown") + ("+dirty" if dirty else "")


def shared_ground_probe(tmp: Path, n: int = 1000) -> None:
    """The RC ladder with one ground shared by all capacitors: one connection set with N+2
    members, whose flow sum is one long equation."""
    spec = MODELS["rc_comp"]
    file = tmp / f"RCShared_{n}.nmo"
    file.write_text(rc_comp(n, shared_ground=True))
    print(f"\nshared-ground probe: RCComp with one ground for all capacitors, N={n}: ", end="")
    try:
        _, sec, _ = pml_compile(spec, file)
        print(f"compiled in {sec:.2f} s")
    except BaseException as e:  # noqa: BLE001 - RecursionError included
        print(f"FAILED: {type(e).__name__}: {str(e).strip()[:200]}")


if __name__ == "__main__":
    sys.exit(main())
