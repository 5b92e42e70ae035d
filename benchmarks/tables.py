#!/usr/bin/env python
"""Table benchmarks for pml (issue 12): a script, not a test.

    python benchmarks/tables.py [--runs 3] [--rows 10,100,1000]

A model integrates a CombiTable1Ds of n rows (the bundled library's block: the same
ModelicaStandardTables code as the real MSL's), `der(x) = t.y[1]` with `t.u = time`, over
the table's range (0..10, 200 intervals, tolerance 1e-6), for LinearSegments and
ContinuousDerivative (Akima). Every 1-D table is a piecewise cubic whose piece is found by
n comparisons and whose coefficients are picked by chains of n constants
(externals/tables.py), so the cost of one evaluation grows with n; this script measures how
much of a run that is. Baseline: the same ODE with the same data as a CasADi 'linear'
interpolant (binary search), integrated by a hand-built CVODES integrator in the same
process; for Akima the baseline is the same interpolant (a cost reference, not the same
curve).

What is measured (medians of --runs): pml compile = `pml.compile(source=..., cache_model=
False)`; pml simulate = a run of the compiled model after one warm-up run; baseline = one
call of its integrator, built before. The machine is shared: compare the ratios within one
run of the script, not absolute times across runs.
"""

from __future__ import annotations

import argparse
import gc
import statistics
import time

import casadi as ca
import numpy as np

import pymodelica_lite as pml

STOP, INTERVALS, TOL = 10.0, 200, 1e-6


def _source(n: int, smoothness: str) -> str:
    x = np.linspace(0.0, STOP, n)
    y = np.sin(x) + 0.1 * x
    rows = "; ".join(f"{a:.17g}, {b:.17g}" for a, b in zip(x, y))
    return f"""
model T{n}
  Modelica.Blocks.Tables.CombiTable1Ds t(table=[{rows}],
    smoothness=Modelica.Blocks.Types.Smoothness.{smoothness});
  Real x(start=0, fixed=true);
equation
  t.u = time;
  der(x) = t.y[1];
end T{n};
"""


def _median(fn, runs: int) -> float:
    times = []
    for _ in range(runs):
        gc.collect()
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _baseline(n: int):
    x = np.linspace(0.0, STOP, n)
    f = ca.interpolant("f", "linear", [x], np.sin(x) + 0.1 * x)
    s, t = ca.MX.sym("s"), ca.MX.sym("t")
    grid = np.linspace(0, STOP, INTERVALS + 1)
    integ = ca.integrator("I", "cvodes", {"x": s, "t": t, "ode": f(t)}, 0.0, grid,
                          {"reltol": TOL, "abstol": TOL / 10})
    return lambda: integ(x0=0.0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--rows", default="10,100,1000")
    args = ap.parse_args()
    print(f"{'rows':>6} {'smoothness':<22} {'compile s':>10} {'simulate s':>11} "
          f"{'baseline s':>11} {'sim/base':>9}")
    for n in [int(r) for r in args.rows.split(",")]:
        base = _median(_baseline(n), args.runs)
        for smoothness in ("LinearSegments", "ContinuousDerivative"):
            src = _source(n, smoothness)
            compile_s = _median(lambda: pml.compile(f"T{n}", source=src), args.runs)
            m = pml.compile(f"T{n}", source=src)
            m.simulate(stop_time=STOP, intervals=INTERVALS, tolerance=TOL)
            sim = _median(lambda: m.simulate(stop_time=STOP, intervals=INTERVALS,
                                             tolerance=TOL), args.runs)
            print(f"{n:>6} {smoothness:<22} {compile_s:>10.3f} {sim:>11.4f} {base:>11.4f} "
                  f"{sim / base:>9.1f}", flush=True)


if __name__ == "__main__":
    main()
