#!/usr/bin/env python
"""State-selection benchmark for pml (issue 9, section 1): a script, not a test.

    python benchmarks/state_selection.py [--runs 5] [--sizes 10,100,1000] [--slow 30]
                                         [--cases relchain,pendulum,gear] [--json out.json]
                                         [--clock cpu] [--compile-only]

Run it against another tree with PYTHONPATH=<tree>/src to measure "before" in the same
session (the table says which commit it measured).

Cases:

- relchain  N masses, each joined to its neighbour (the first to a fixed flange) by a
            Spring and, in parallel, a Damper written the way the standard library writes
            it (`s_rel = flange_b.s - flange_a.s; v_rel = der(s_rel); f = d*v_rel`), no
            stateSelect anywhere; gravity pulls the chain. 10 s, 500 intervals, tolerance
            1e-6. Baseline: the same ODE by hand in CasADi (`benchmarks/simulate.py`'s
            chain baseline, CVODES and IDAS, same settings as pml's back end). Targets at
            N = 1000: simulate <= 1.5x the baseline with pml's integrator, compile < 2 s,
            positions equal to the baseline's to 1e-6.
- pendulum  The Cartesian pendulum (index 3, its good states change along a swing), 10 s
            at 500 and at 10,000 output intervals, tolerance 1e-6. Target: 10,000 <= 3x 500.
- gear      Two inertias on an ideal gear (`phi1 = ratio*phi2`, a constant Jacobian: its
            state set never switches) with a spring, 10 s, 500 intervals, against the
            2-state ODE by hand. Target: <= 2x the hand ODE.

What is measured (medians of --runs, time.perf_counter or with --clock cpu this process's
CPU time, gc.collect() before each call):
pml compile = `pml.flatten(..., cache=False)` + `compile_flat`; pml simulate = a run on
the compiled model after one warm-up run (the warm-up, which builds the integrator, is
shown as `sim1`); the baseline's simulate is one call of its integrator (built beforehand).
A measurement slower than --slow seconds is not repeated (marked `(1)`). The cost of the
selection itself is shown from the run statistics where the tree has them
(`selection_jacobians`: points at which a selection Jacobian was evaluated).
"""

from __future__ import annotations

import argparse
import gc
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from simulate import ABSTOL_FACTOR, CHAIN, MAX_STEPS, _git_describe  # noqa: E402

STOP, INTERVALS, TOL = 10.0, 500, 1e-6
GEAR = dict(J1=0.2, J2=1.5, ratio=3.0, c=60.0, tau=4.0)


def relchain(n: int) -> str:
    return f"""package RelChain
  connector Flange
    Real s;
    flow Real f;
  end Flange;
  model Mass
    parameter Real m = {CHAIN['m']};
    parameter Real g = {CHAIN['g']};
    Flange flange_a, flange_b;
    Real s(start = 0, fixed = true);
    Real v(start = 0, fixed = true);
    Real a;
  equation
    flange_a.s = s;
    flange_b.s = s;
    v = der(s);
    a = der(v);
    m * a = flange_a.f + flange_b.f + m * g;
  end Mass;
  model Spring
    parameter Real c = {CHAIN['c']};
    Flange flange_a, flange_b;
    Real s_rel;
    Real f;
  equation
    s_rel = flange_b.s - flange_a.s;
    f = c * s_rel;
    flange_b.f = f;
    flange_a.f = -f;
  end Spring;
  model Damper
    parameter Real d = {CHAIN['d']};
    Flange flange_a, flange_b;
    Real s_rel;
    Real v_rel;
    Real f;
  equation
    s_rel = flange_b.s - flange_a.s;
    v_rel = der(s_rel);
    f = d * v_rel;
    flange_b.f = f;
    flange_a.f = -f;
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
    connect(fixed.flange, spring[1].flange_a);
    connect(fixed.flange, damper[1].flange_a);
    for k in 1:N loop
      connect(spring[k].flange_b, mass[k].flange_a);
      connect(damper[k].flange_b, mass[k].flange_a);
    end for;
    for k in 1:N - 1 loop
      connect(mass[k].flange_b, spring[k + 1].flange_a);
      connect(mass[k].flange_b, damper[k + 1].flange_a);
    end for;
  end Test;
end RelChain;
"""


PENDULUM = """model Pendulum
  parameter Real L = 1.5;
  parameter Real m = 2;
  parameter Real g = 9.81;
  Real x(start = 1.0, fixed = true);
  Real y(start = -1.0);
  Real vx(start = 0, fixed = true);
  Real vy;
  Real lambda;
equation
  der(x) = vx;
  der(y) = vy;
  m*der(vx) = -lambda*x;
  m*der(vy) = -lambda*y - m*g;
  x^2 + y^2 = L^2;
end Pendulum;
"""

GEAR_MODEL = f"""model Gear
  parameter Real J1 = {GEAR['J1']};
  parameter Real J2 = {GEAR['J2']};
  parameter Real ratio = {GEAR['ratio']};
  parameter Real c = {GEAR['c']};
  parameter Real tau = {GEAR['tau']};
  Real phi1, w1, phi2(start = 0.1, fixed = true), w2(start = 0.5, fixed = true);
  Real t1 "torque of the gear on inertia 1";
  Real t2 "torque of the gear on inertia 2";
equation
  der(phi1) = w1;
  der(phi2) = w2;
  J1*der(w1) = tau + t1;
  J2*der(w2) = t2 - c*phi2;
  phi1 = ratio*phi2;
  t2 = -ratio*t1;
end Gear;
"""


def med(xs):
    return statistics.median(xs) if xs else None


CLOCK = time.perf_counter  # --clock cpu: time.process_time (this process's CPU time)


def timed(fn, runs: int, slow: float):
    out, value = [], None
    for _ in range(runs):
        gc.collect()
        t0 = CLOCK()
        value = fn()
        out.append(CLOCK() - t0)
        if out[-1] > slow:
            break
    return out, value


def pml_compile(name: str, file: Path):
    import pymodelica_lite as pml
    from pymodelica_lite.api import Model
    from pymodelica_lite.backend.compile import compile_flat

    flat = pml.flatten(name, file=file, cache=False)
    return Model(name, flat, compile_flat(flat), file=file)


def hand_integrators(x, rhs, x0, intervals: int):
    """CVODES and IDAS on the hand-written ODE, as benchmarks/simulate.py builds them."""
    import casadi as ca

    grid = list(np.linspace(0.0, STOP, intervals + 1)[1:])
    opts = {"reltol": TOL, "abstol": TOL * ABSTOL_FACTOR, "max_num_steps": MAX_STEPS,
            "linear_solver": "csparse"}
    cv = ca.integrator("cv", "cvodes", {"x": x, "ode": rhs}, 0.0, grid, opts)
    xd = ca.SX.sym("xd", x.shape[0])
    idas = ca.integrator("id", "idas", {"x": x, "z": xd, "ode": xd, "alg": xd - rhs},
                         0.0, grid, {**opts, "calc_ic": False})
    f = ca.Function("f", [x], [rhs])
    z0 = f(ca.DM(x0))
    return {"cvodes": lambda: np.array(cv(x0=x0)["xf"]),
            "idas": lambda: np.array(idas(x0=x0, z0=z0)["xf"])}


def chain_baseline(n: int):
    import casadi as ca

    x = ca.SX.sym("x", 2 * n)
    s, v = x[:n], x[n:]
    zero = ca.SX.zeros(1, 1)
    force = CHAIN["c"] * (s - ca.vertcat(zero, s[:n - 1])) + \
        CHAIN["d"] * (v - ca.vertcat(zero, v[:n - 1]))
    rhs = ca.vertcat(v, (ca.vertcat(force[1:], zero) - force) / CHAIN["m"] + CHAIN["g"])
    return x, rhs, [0.0] * (2 * n)


def gear_baseline():
    import casadi as ca

    g = GEAR
    x = ca.SX.sym("x", 2)
    rhs = ca.vertcat(x[1], (g["ratio"] * g["tau"] - g["c"] * x[0]) /
                     (g["J1"] * g["ratio"] ** 2 + g["J2"]))
    return x, rhs, [0.1, 0.5]


def measure(label: str, model, intervals: int, args, baseline=None, probes=()):
    """One row: compile is measured by the caller; simulate here (warm-up first)."""
    row = {"case": label, "intervals": intervals}
    t0 = CLOCK()
    r = model.simulate(stop_time=STOP, intervals=intervals, tolerance=TOL)
    row["sim1"] = CLOCK() - t0
    if row["sim1"] > args.slow:
        row["sim"] = [row["sim1"]]
    else:
        row["sim"], r = timed(lambda: model.simulate(stop_time=STOP, intervals=intervals,
                                                     tolerance=TOL), args.runs, args.slow)
    st = r.stats
    row["solver"] = st.solver
    row["steps"] = st.steps
    row["switches"] = len(st.state_switches)
    row["sel_points"] = getattr(st, "selection_jacobians", None)
    if baseline is not None:
        fns = hand_integrators(*baseline, intervals)
        for which, fn in fns.items():
            row[f"base_{which}"], xs = timed(fn, args.runs, args.slow)
            if which == "cvodes":
                diff, scale = 0.0, 0.0
                for k, name in probes:
                    diff = max(diff, float(np.max(np.abs(np.asarray(r[name])[1:] - xs[k]))))
                    scale = max(scale, float(np.max(np.abs(xs[k]))))
                row["diff"], row["scale"] = diff, scale
    return row, r


def run(args) -> list[dict]:
    rows = []
    cases = [c.strip() for c in args.cases.split(",")]
    with tempfile.TemporaryDirectory(prefix="pml-selbench-") as d:
        tmp = Path(d)
        if "relchain" in cases:
            for n in [int(s) for s in args.sizes.split(",")]:
                f = tmp / f"RelChain{n}.nmo"
                f.write_text(relchain(n))
                print(f"[{time.strftime('%H:%M:%S')}] relchain N={n}", flush=True)
                comp, model = timed(lambda f=f: pml_compile("RelChain.Test", f), args.runs,
                                    args.slow)
                if args.compile_only:
                    rows.append({"case": f"relchain N={n}", "compile": comp})
                    print(f"    compile {fmt(med(comp))} (min {fmt(min(comp))}, n={len(comp)})",
                          flush=True)
                    continue
                probes = [(k - 1, f"mass[{k}].s") for k in sorted({1, max(1, n // 2), n})]
                row, _ = measure(f"relchain N={n}", model, INTERVALS, args,
                                 chain_baseline(n), probes)
                row["compile"] = comp
                rows.append(row)
                print(f"    {row_text(row)}", flush=True)
        if "pendulum" in cases:
            f = tmp / "Pendulum.nmo"
            f.write_text(PENDULUM)
            comp, model = timed(lambda: pml_compile("Pendulum", f), args.runs, args.slow)
            for iv in (500, 10000):
                print(f"[{time.strftime('%H:%M:%S')}] pendulum {iv} intervals", flush=True)
                row, r = measure(f"pendulum {iv}", model, iv, args)
                energy = 0.5 * 2 * (r["vx"] ** 2 + r["vy"] ** 2) + 2 * 9.81 * r["y"]
                row["diff"] = float(np.max(np.abs(energy - energy[0])))  # energy drift
                row["compile"] = comp
                rows.append(row)
                print(f"    {row_text(row)}", flush=True)
        if "gear" in cases:
            f = tmp / "Gear.nmo"
            f.write_text(GEAR_MODEL)
            comp, model = timed(lambda: pml_compile("Gear", f), args.runs, args.slow)
            print(f"[{time.strftime('%H:%M:%S')}] gear", flush=True)
            row, _ = measure("gear", model, INTERVALS, args, gear_baseline(), [(0, "phi2")])
            row["compile"] = comp
            rows.append(row)
            print(f"    {row_text(row)}", flush=True)
    return rows


def fmt(x):
    return "-" if x is None else (f"{x * 1e3:.1f}ms" if x < 1 else f"{x:.2f}s")


def row_text(r: dict) -> str:
    same = med(r.get(f"base_{r['solver']}", []))
    ratio = f"{med(r['sim']) / same:.2f}x" if same else "-"
    return (f"compile {fmt(med(r['compile']))}  sim {fmt(med(r['sim']))} (sim1 "
            f"{fmt(r['sim1'])}, n={len(r['sim'])})  base {r['solver']} {fmt(same)}  "
            f"ratio {ratio}  steps {r['steps']}  switches {r['switches']}  selection "
            f"points {r['sel_points']}  |diff| {r.get('diff', float('nan')):.1e}"
            + (f" (scale {r['scale']:.3g}, rel {r['diff'] / r['scale']:.1e})"
               if r.get("scale") else ""))


def targets(rows: list[dict]) -> None:
    print("\nTargets (issue 9, section 1):")
    by = {r["case"]: r for r in rows}
    r = by.get("relchain N=1000")
    if r and "sim" not in r:  # --compile-only
        c = med(r["compile"])
        print(f"  relchain N=1000 compile {c:.2f} s  {'PASS' if c < 2 else 'FAIL'} (< 2 s)")
    elif r:
        same = med(r.get(f"base_{r['solver']}", []))
        ratio = med(r["sim"]) / same
        print(f"  relchain N=1000 simulate {ratio:.2f}x the hand ODE ({r['solver']}; "
              f"{_min_ratio(r):.2f}x of the minima)  "
              f"{'PASS' if ratio <= 1.5 else 'FAIL'} (<= 1.5x)")
        c = med(r["compile"])
        print(f"  relchain N=1000 compile {c:.2f} s  {'PASS' if c < 2 else 'FAIL'} (< 2 s)")
        rel = r["diff"] / r["scale"]
        print(f"  relchain N=1000 |pml - hand| {r['diff']:.1e} absolute, {rel:.1e} relative "
              f"to the largest position {r['scale']:.3g}  "
              f"{'PASS' if r['diff'] <= 1e-6 else 'FAIL'} (<= 1e-6 absolute; both runs "
              f"carry their own error of about tolerance x value here, so the relative "
              f"figure is the one that says they are equal; the absolute 1e-6 is tested "
              f"at tolerance 1e-10 in tests/e2e/test_state_selection.py)")
    a, b = by.get("pendulum 500"), by.get("pendulum 10000")
    if a and b:
        q = med(b["sim"]) / med(a["sim"])
        print(f"  pendulum 10000 / 500 intervals {q:.2f}x ({min(b['sim']) / min(a['sim']):.2f}x "
              f"of the minima)  {'PASS' if q <= 3 else 'FAIL'} (<= 3x)")
    g = by.get("gear")
    if g:
        same = med(g.get(f"base_{g['solver']}", []))
        q = med(g["sim"]) / same
        print(f"  gear (never switches) {q:.2f}x the hand ODE ({_min_ratio(g):.2f}x of the "
              f"minima)  {'PASS' if q <= 2 else 'FAIL'} (<= 2x)")


def set_clock(which: str) -> None:
    global CLOCK
    CLOCK = time.process_time if which == "cpu" else time.perf_counter


def _min_ratio(r: dict) -> float:
    """pml's fastest run over the baseline's fastest: on a shared machine a run of a few
    milliseconds is often preempted for one time slice (+4 ms), which moves a median of 5
    by 2x; the minima are what the code costs."""
    return min(r["sim"]) / min(r[f"base_{r['solver']}"])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--sizes", default="10,100,1000")
    ap.add_argument("--cases", default="relchain,pendulum,gear")
    ap.add_argument("--slow", type=float, default=30.0)
    ap.add_argument("--json")
    ap.add_argument("--compile-only", action="store_true",
                    help="relchain: measure the compile only (issue 9's < 2 s at N = 1000)")
    ap.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                    help="cpu: this process's CPU time (time.process_time), which time "
                         "slices given to other processes do not inflate; pml and the "
                         "baselines are single-threaded in this process")
    args = ap.parse_args()
    set_clock(args.clock)
    import os

    import casadi as ca

    import pymodelica_lite as pml

    src = Path(pml.__file__).resolve().parents[1]
    print(f"pml from {src} ({_git_describe_at(src)}), casadi {ca.__version__}, "
          f"{os.cpu_count()} cpus, load {os.getloadavg()[0]:.2f}")
    rows = run(args)
    targets(rows)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1, default=str))
    return 0


def _git_describe_at(src: Path) -> str:
    import subprocess

    try:
        head = subprocess.run(["git", "-C", str(src), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(src), "status", "--porcelain", "--", "."],
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except OSError:
        return _git_describe()
    return (head or "?") + ("+dirty" if dirty else "")


if __name__ == "__main__":
    sys.exit(main())
