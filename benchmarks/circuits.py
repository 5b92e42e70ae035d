#!/usr/bin/env python
"""Circuit benchmarks for pml (issue 9, section 1): a script, not a test.

    python benchmarks/circuits.py [--runs 5] [--cases rectifier,chua] [--slow 60]
                                  [--json out.json]

Both circuits are assembled from pml's Modelica.Electrical.Analog classes (connectors,
OnePort, Resistor, Capacitor, ... as the standard library writes them), and each has the
same ODE written by hand in CasADi as its baseline (CVODES, the settings of pml's back
end: benchmarks/simulate.py's ABSTOL_FACTOR and MAX_STEPS, csparse).

- rectifier  A half-wave rectifier: SineVoltage (10 V, 50 Hz) -> Semiconductors.Diode
             (Shockley with the linear continuation above Maxexp, leakage R) -> a
             smoothing Capacitor (100 uF) parallel to a load Resistor (100 Ohm). 0.1 s
             (five periods), 500 intervals, tolerance 1e-6. One state; the diode makes
             the ODE stiff while it conducts. Baseline: C v' = i_d(V sin(2 pi f t) - v)
             - v/R_load.
- chua       Chua's circuit as Modelica.Electrical.Analog.Examples.ChuaCircuit builds it
             (L = 18 H with Ro = 12.5 mOhm, G = 0.565 S, C1 = 10 F, C2 = 100 F, Chua's
             piecewise-linear resistor with Ga, Gb, Ve), its experiment: 5e4 s, interval
             1 s, tolerance 1e-6. pml locates the two kinks of the resistor as state
             events (its if-expression's relations); the hand baseline integrates through
             them with if_else (no events), as a plain CasADi model would. The orbit is
             chaotic, so the two runs are compared over the first 200 s only.

What is measured (medians of --runs, gc.collect() before each call): pml compile =
`pml.flatten(..., cache=False)` + `compile_flat`; pml simulate = a run of the compiled
model after one warm-up run; the baseline = one call of its integrator, built before.
On a shared machine runs of a few milliseconds are often preempted (+4 ms): the minimum
is shown beside the median.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from simulate import ABSTOL_FACTOR, MAX_STEPS  # noqa: E402
import state_selection  # noqa: E402
from state_selection import _git_describe_at, fmt, med, pml_compile, timed  # noqa: E402

TOL = 1e-6
RECT = dict(V=10.0, f=50.0, Ids=1e-6, Vt=0.04, Maxexp=15.0, Rd=1e8, C=1e-4, R=100.0)
CHUA = dict(L=18.0, Ro=12.5e-3, G=0.565, C1=10.0, C2=100.0, Ga=-0.757576, Gb=-0.409091,
            Ve=1.0, v1=4.0, v2=0.0, iL=0.0)

RECTIFIER = f"""model Rectifier
  import Modelica.Electrical.Analog;
  Analog.Sources.SineVoltage source(V = {RECT['V']}, f = {RECT['f']});
  Analog.Semiconductors.Diode diode(Ids = {RECT['Ids']}, Vt = {RECT['Vt']},
    Maxexp = {RECT['Maxexp']}, R = {RECT['Rd']});
  Analog.Basic.Capacitor capacitor(C = {RECT['C']}, v(start = 0, fixed = true));
  Analog.Basic.Resistor load(R = {RECT['R']});
  Analog.Basic.Ground ground;
equation
  connect(source.p, diode.p);
  connect(diode.n, capacitor.p);
  connect(capacitor.p, load.p);
  connect(capacitor.n, ground.p);
  connect(load.n, ground.p);
  connect(source.n, ground.p);
end Rectifier;
"""

CHUA_MODEL = f"""package ChuaBench
  model NonlinearResistor "Chua's resistor: piecewise linear, slopes Ga inside, Gb outside"
    extends Modelica.Electrical.Analog.Interfaces.OnePort;
    parameter Real Ga "Conductance in the inner voltage range";
    parameter Real Gb "Conductance in the outer voltage range";
    parameter Real Ve "Inner voltage range limit";
  equation
    i = if v < -Ve then Gb*(v + Ve) - Ga*Ve else if v > Ve then Gb*(v - Ve) + Ga*Ve
        else Ga*v;
  end NonlinearResistor;
  model ChuaCircuit
    import Modelica.Electrical.Analog.Basic;
    Basic.Inductor L(L = {CHUA['L']}, i(start = {CHUA['iL']}, fixed = true));
    Basic.Resistor Ro(R = {CHUA['Ro']});
    Basic.Conductor G(G = {CHUA['G']});
    Basic.Capacitor C1(C = {CHUA['C1']}, v(start = {CHUA['v1']}, fixed = true));
    Basic.Capacitor C2(C = {CHUA['C2']}, v(start = {CHUA['v2']}, fixed = true));
    NonlinearResistor Nr(Ga = {CHUA['Ga']}, Gb = {CHUA['Gb']}, Ve = {CHUA['Ve']});
    Basic.Ground Gnd;
  equation
    connect(L.n, Ro.p);
    connect(C2.p, G.p);
    connect(L.p, G.p);
    connect(G.n, Nr.p);
    connect(C1.p, G.n);
    connect(Ro.n, Gnd.p);
    connect(C2.n, Gnd.p);
    connect(Gnd.p, C1.n);
    connect(Gnd.p, Nr.n);
  end ChuaCircuit;
end ChuaBench;
"""


def rectifier_baseline():
    """(x, t, rhs, x0, stop, intervals): the capacitor voltage v."""
    import casadi as ca

    r = RECT
    x, t = ca.SX.sym("v"), ca.SX.sym("t")
    vd = r["V"] * ca.sin(2 * np.pi * r["f"] * t) - x
    u = vd / r["Vt"]
    ex = ca.if_else(u > r["Maxexp"], np.exp(r["Maxexp"]) * (1 + u - r["Maxexp"]), ca.exp(u))
    i_d = r["Ids"] * (ex - 1) + vd / r["Rd"]
    return x, t, (i_d - x / r["R"]) / r["C"], [0.0], 0.1, 500, [(0, "capacitor.v")]


def chua_baseline():
    """(x, t, rhs, x0, stop, intervals): x = (C1.v, C2.v, L.i)."""
    import casadi as ca

    c = CHUA
    x, t = ca.SX.sym("x", 3), ca.SX.sym("t")
    v1, v2, il = x[0], x[1], x[2]
    nr = ca.if_else(v1 < -c["Ve"], c["Gb"] * (v1 + c["Ve"]) - c["Ga"] * c["Ve"],
                    ca.if_else(v1 > c["Ve"], c["Gb"] * (v1 - c["Ve"]) + c["Ga"] * c["Ve"],
                               c["Ga"] * v1))
    ig = c["G"] * (v2 - v1)  # from C2's node to C1's
    rhs = ca.vertcat((ig - nr) / c["C1"], (-il - ig) / c["C2"], (v2 - c["Ro"] * il) / c["L"])
    return x, t, rhs, [c["v1"], c["v2"], c["iL"]], 5e4, 50000, \
        [(0, "C1.v"), (1, "C2.v"), (2, "L.i")]


def hand_integrator(x, t, rhs, x0, stop: float, intervals: int):
    """CVODES on the hand-written ODE over the output grid (time as the integrator's t)."""
    import casadi as ca

    grid = list(np.linspace(0.0, stop, intervals + 1)[1:])
    opts = {"reltol": TOL, "abstol": TOL * ABSTOL_FACTOR, "max_num_steps": MAX_STEPS,
            "linear_solver": "csparse"}
    f = ca.integrator("cv", "cvodes", {"x": x, "t": t, "ode": rhs}, 0.0, grid, opts)
    return lambda: np.array(f(x0=x0)["xf"])


def run_case(label: str, name: str, source: str, baseline, args) -> dict:
    x, t, rhs, x0, stop, intervals, probes = baseline()
    with tempfile.TemporaryDirectory(prefix="pml-circuits-") as d:
        f = Path(d) / f"{label}.nmo"
        f.write_text(source)
        print(f"[{time.strftime('%H:%M:%S')}] {label}", flush=True)
        comp, model = timed(lambda: pml_compile(name, f), args.runs, args.slow)
    row = {"case": label, "compile": comp, "intervals": intervals, "stop": stop}
    t0 = state_selection.CLOCK()
    r = model.simulate(stop_time=stop, intervals=intervals, tolerance=TOL)
    row["sim1"] = state_selection.CLOCK() - t0
    row["sim"], r = timed(lambda: model.simulate(stop_time=stop, intervals=intervals,
                                                 tolerance=TOL), args.runs, args.slow)
    st = r.stats
    row.update(solver=st.solver, steps=st.steps, events=st.events)
    base = hand_integrator(x, t, rhs, x0, stop, intervals)
    row["base"], xs = timed(base, args.runs, args.slow)
    # compared over the first 200 s of the chaotic orbit, all of the rectifier's
    upto = int(np.searchsorted(np.linspace(0, stop, intervals + 1)[1:], min(stop, 200.0),
                               side="right"))
    diff = scale = 0.0
    for k, probe in probes:
        ours = np.asarray(r[probe])
        ours = ours[1:] if len(ours) == intervals + 1 else np.interp(
            np.linspace(0, stop, intervals + 1)[1:], r.time, ours)
        diff = max(diff, float(np.max(np.abs(ours[:upto] - xs[k, :upto]))))
        scale = max(scale, float(np.max(np.abs(xs[k, :upto]))))
    row["diff"], row["scale"], row["compared_to"] = diff, scale, min(stop, 200.0)
    print("    " + row_text(row), flush=True)
    return row


def row_text(r: dict) -> str:
    ratio = med(r["sim"]) / med(r["base"])
    best = min(r["sim"]) / min(r["base"])
    return (f"compile {fmt(med(r['compile']))}  sim {fmt(med(r['sim']))} (min "
            f"{fmt(min(r['sim']))}, sim1 {fmt(r['sim1'])}, n={len(r['sim'])})  base "
            f"{fmt(med(r['base']))} (min {fmt(min(r['base']))})  ratio {ratio:.2f}x "
            f"(of minima {best:.2f}x)  {r['solver']} steps {r['steps']}  events "
            f"{r['events']}  |pml - hand| {r['diff']:.1e} over t <= {r['compared_to']:g} "
            f"(scale {r['scale']:.3g})")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--cases", default="rectifier,chua")
    ap.add_argument("--slow", type=float, default=60.0)
    ap.add_argument("--json")
    ap.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                    help="cpu: this process's CPU time (see benchmarks/state_selection.py)")
    args = ap.parse_args()
    state_selection.set_clock(args.clock)
    import os

    import casadi as ca

    import pymodelica_lite as pml

    src = Path(pml.__file__).resolve().parents[1]
    print(f"pml from {src} ({_git_describe_at(src)}), casadi {ca.__version__}, "
          f"{os.cpu_count()} cpus, load {os.getloadavg()[0]:.2f}")
    cases = {"rectifier": ("Rectifier", RECTIFIER, rectifier_baseline),
             "chua": ("ChuaBench.ChuaCircuit", CHUA_MODEL, chua_baseline)}
    rows = [run_case(c, *cases[c], args) for c in (s.strip() for s in args.cases.split(","))]
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
