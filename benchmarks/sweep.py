#!/usr/bin/env python
"""Speed of `pml.sweep` on Dask (issue 13, "Targets"): a script, not a test.

    python benchmarks/sweep.py [--points 1000] [--runs 3] [--stop-time 30]

Sweeps the solar boat (NavalArchitecture SolarBoat, its experiment: 30 s) over a Latin
hypercube of --points points of three non-structural parameters (gear ratio, propeller
diameter, irradiance) on a local cluster of 1 and of 2 worker processes, in turns (1, 2,
1, 2, ...: the machine's load falls on both alike), and reports medians over --runs:

  * points per second: points / the sweep's run time (from the model sent to the workers
    to the last row back; the cluster's start is not in it, it is printed apart);
  * the speed-up of 2 workers over 1 (target: at least 1.7x);
  * the per-point overhead (scheduling, transfer, result collection):
        (workers x run time - the sum of the points' own simulate times) / points,
    against the median simulate time of a point (target: under 10 %);
and, as the baseline measured in the same run, the median time of one simulate of the
same points in this process, with no Dask at all.

The machine may be shared: the load average is printed with the figures.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

PARAMS = {
    "boat.propulsion.gearbox.data.ratio": {"min": 1.5, "max": 3.5},
    "boat.propulsion.propeller.data.D": {"min": 0.05, "max": 0.08},
    "environment.G": {"min": 400.0, "max": 1000.0},
}
OUTPUTS = {"v": "final(velocity_m_s)", "v_mean": "mean(velocity_m_s, stop - 5, stop)",
           "thrust": "final(thrust_N)"}


def serial_baseline(model, points, simulate) -> float:
    """Median simulate time of the points in this process (after one warm-up run)."""
    model.simulate(**simulate)
    times = []
    for _, row in points.iterrows():
        t0 = time.perf_counter()
        model.simulate(parameters={k: float(row[k]) for k in PARAMS}, **simulate)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def one_sweep(pml, distributed, model, workers: int, n: int, seed: int, simulate) -> dict:
    t0 = time.perf_counter()
    cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1,
                                       processes=True, dashboard_address=None,
                                       silence_logs=40)
    client = distributed.Client(cluster)
    start = time.perf_counter() - t0
    try:
        frame = pml.sweep(model, PARAMS, OUTPUTS, design="lhs", samples=n, seed=seed,
                          simulate=simulate, client=client)
    finally:
        client.close()
        cluster.close()
    s = frame.attrs["sweep"]
    run = s["run_time_s"]
    point = statistics.median(frame["wall_time_s"])
    overhead = (workers * run - frame["wall_time_s"].sum()) / n
    return {"rate": n / run, "run": run, "start": start, "point": point,
            "overhead": overhead, "failed": s["failed"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--stop-time", type=float, default=None,
                    help="stop time of each run (default: the model's experiment, 30 s)")
    args = ap.parse_args()
    import distributed

    import pymodelica_lite as pml
    from pymodelica_lite.sweep_study import make_points, make_study

    simulate = {"stop_time": args.stop_time} if args.stop_time else {}
    model = pml.compile("NavalArchitecture.Simulations.SolarBoat", cache_model=True)
    sample = make_points(make_study(model.name, PARAMS, OUTPUTS, design="lhs", samples=40,
                                    seed=99), {k: "real" for k in PARAMS})
    base = serial_baseline(model, sample, simulate)
    results = {1: [], 2: []}
    for r in range(args.runs):
        for w in (1, 2):
            res = one_sweep(pml, distributed, model, w, args.points, r, simulate)
            results[w].append(res)
            print(f"run {r + 1}, {w} worker(s): {res['rate']:.1f} points/s "
                  f"(run {res['run']:.1f} s, cluster start {res['start']:.1f} s, point "
                  f"{1e3 * res['point']:.1f} ms, overhead {1e3 * res['overhead']:.2f} ms/point, "
                  f"{res['failed']} failed; load {os.getloadavg()[0]:.1f})", flush=True)

    def med(w, key):
        return statistics.median(x[key] for x in results[w])

    print(f"\nSolarBoat sweep, {args.points} points, medians of {args.runs} runs "
          f"(load average now {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores):")
    print(f"  baseline: one simulate in this process            {1e3 * base:8.1f} ms")
    for w in (1, 2):
        print(f"  {w} worker(s): {med(w, 'rate'):7.1f} points/s, point {1e3 * med(w, 'point'):.1f} "
              f"ms, overhead {1e3 * med(w, 'overhead'):.2f} ms/point = "
              f"{100 * med(w, 'overhead') / med(w, 'point'):.1f} % of a point")
    ratios = [b["rate"] / a["rate"] for a, b in zip(results[1], results[2])]
    print(f"  speed-up of 2 workers over 1: {statistics.median(ratios):.2f}x "
          f"(per run: {', '.join(f'{x:.2f}' for x in ratios)}; target >= 1.7x)")


if __name__ == "__main__":
    main()
