#!/usr/bin/env python
"""Structure-pass benchmark for pml (issue 4): a script, not a test.

    python benchmarks/structure.py [--runs 5] [--sizes 1000,10000,100000] [--json out.json]

Times each integer-graph pass — `match`, `reduce_index` (Pantelides), `select_states`
(dummy derivatives), `sort_blt` — with time.perf_counter, median (and min, max) of --runs
runs, on generated graphs with about N original equations each:

- chain      x0 = 1, x_k = x_{k-1} + 1 (index 0, algebraic; N blocks of one equation);
- ode        x_k' = x_{k-1} - x_k (index 0: nothing to differentiate, N states);
- index2     Hessenberg index 2: x_k' = f(x_k, z_{k-1}, z_k), 0 = x_k + x_{k+1} - c
             (every constraint differentiated once, one state left);
- pendulums  N/5 independent Cartesian pendulums (index 3);
- rigid      N/3 point masses rigidly attached to one massless frame (index 3, the frame's
             variables shared by every attachment equation).

For the index-reduction families the passes run as the driver will run them: reduce_index,
select_states, then match and sort_blt on the index-1 system in the non-state unknowns.
Graph generation is not timed. `gc.collect()` runs before each timed call; the collector
stays on. The machine is shared and noisy: compare medians, and re-run before relying on
a figure.
"""

from __future__ import annotations

import argparse
import gc
import json
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from pymodelica_lite.structure import IncidenceGraph  # noqa: E402
from pymodelica_lite.structure.blt import sort_blt  # noqa: E402
from pymodelica_lite.structure.dummy_derivatives import select_states  # noqa: E402
from pymodelica_lite.structure.matching import match  # noqa: E402
from pymodelica_lite.structure.pantelides import reduce_index  # noqa: E402

# =======================================================================================
# Generated graphs


def _graph(eqs: list[tuple[int, ...]], n_vars: int, to_der: dict[int, int]) -> IncidenceGraph:
    return IncidenceGraph(eq_vars=tuple(eqs), n_vars=n_vars,
                          var_to_der=tuple(to_der.get(j) for j in range(n_vars)))


def chain(n: int) -> IncidenceGraph:
    return _graph([(0,)] + [(k - 1, k) for k in range(1, n)], n, {})


def ode(n: int) -> IncidenceGraph:
    eqs = [(k, n + k) if k == 0 else (k - 1, k, n + k) for k in range(n)]
    return _graph(eqs, 2 * n, {k: n + k for k in range(n)})


def index2(n: int) -> IncidenceGraph:
    m = (n + 1) // 2  # m states, m - 1 constraints and multipliers
    x, z, dx = range(m), range(m, 2 * m - 1), range(2 * m - 1, 3 * m - 1)
    eqs = []
    for k in range(m):
        vs = [x[k], dx[k]] + ([z[k - 1]] if k else []) + ([z[k]] if k < m - 1 else [])
        eqs.append(tuple(vs))
    eqs += [(x[k], x[k + 1]) for k in range(m - 1)]
    return _graph(eqs, 3 * m - 1, {x[k]: dx[k] for k in range(m)})


def pendulums(n: int) -> IncidenceGraph:
    eqs, to_der = [], {}
    for p in range(max(1, n // 5)):
        x, y, u, v, lam, dx, dy, du, dv = range(9 * p, 9 * p + 9)
        to_der.update({x: dx, y: dy, u: du, v: dv})
        eqs += [(dx, u), (dy, v), (du, lam, x), (dv, lam, y), (x, y)]
    return _graph(eqs, 9 * max(1, n // 5), to_der)


def rigid(n: int) -> IncidenceGraph:
    k_n = max(2, n // 3)
    s, v, f = range(k_n), range(k_n, 2 * k_n), range(2 * k_n, 3 * k_n)
    frame = 3 * k_n
    ds, dv = range(3 * k_n + 1, 4 * k_n + 1), range(4 * k_n + 1, 5 * k_n + 1)
    eqs = []
    for k in range(k_n):
        eqs += [(v[k], ds[k]), (f[k], dv[k]), (s[k], frame)]
    eqs.append(tuple(f))
    to_der = {s[k]: ds[k] for k in range(k_n)} | {v[k]: dv[k] for k in range(k_n)}
    return _graph(eqs, 5 * k_n + 1, to_der)


FAMILIES: dict[str, Callable[[int], IncidenceGraph]] = {
    "chain": chain, "ode": ode, "index2": index2, "pendulums": pendulums, "rigid": rigid,
}


# =======================================================================================
# Timing


def _time(f: Callable[[], object]) -> tuple[float, object]:
    gc.collect()
    t0 = time.perf_counter()
    out = f()
    return time.perf_counter() - t0, out


def run_once(g: IncidenceGraph) -> dict[str, float]:
    """One pass of the pipeline; seconds per stage."""
    t = {}
    t["reduce_index"], (red, m) = _time(lambda: reduce_index(g))
    t["select_states"], sel = _time(lambda: select_states(red, m))
    unknowns = sel.unknowns(red.graph.n_vars)
    t["match"], mm = _time(lambda: match(red.graph, allowed_vars=unknowns))
    t["sort_blt"], _ = _time(lambda: sort_blt(red.graph, mm, unknowns=unknowns))
    t["total"] = sum(t.values())
    return t


def bench(family: str, n: int, runs: int) -> dict:
    g = FAMILIES[family](n)
    red, m = reduce_index(g)
    sel = select_states(red, m)
    samples = [run_once(g) for _ in range(runs)]
    stats = {
        stage: {"median": statistics.median(s[stage] for s in samples),
                "min": min(s[stage] for s in samples), "max": max(s[stage] for s in samples)}
        for stage in samples[0]
    }
    return {"family": family, "n": n, "eqs": g.n_eqs, "reduced_eqs": red.graph.n_eqs,
            "states": len(sel.states), "dummies": len(sel.dummies), "stats": stats}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--sizes", default="1000,10000,100000")
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    sizes = [int(float(s)) for s in args.sizes.split(",")]
    stages = ("reduce_index", "select_states", "match", "sort_blt", "total")
    print(f"median of {args.runs} runs, milliseconds (Python {sys.version.split()[0]})")
    print(f"{'family':<10} {'N':>7} {'eqs':>7} {'reduced':>8} {'states':>7} "
          + " ".join(f"{s:>13}" for s in stages))
    results = []
    for family in args.families.split(","):
        for n in sizes:
            r = bench(family, n, args.runs)
            results.append(r)
            cells = " ".join(f"{1e3 * r['stats'][s]['median']:>13.1f}" for s in stages)
            print(f"{family:<10} {n:>7} {r['eqs']:>7} {r['reduced_eqs']:>8} "
                  f"{r['states']:>7} {cells}", flush=True)
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
