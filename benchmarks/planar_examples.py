#!/usr/bin/env python
"""Timing of the PlanarMechanics examples and of `pml check Modelica PlanarMechanics`
(issue 10's acceptance): a script, not a test.

    python benchmarks/planar_examples.py [--runs 5] [--no-check]

1. For each model of `PlanarMechanics.Examples`: the compile (`pml.compile`, parse cache
   warm), then the median over --runs of `model.simulate()` with the example's experiment
   settings, after one warm-up run (which builds the integrator); also the steps and state
   switches of the last run. Target: every example under 1 s after compile.
2. `pml check Modelica PlanarMechanics` cold: a fresh, empty parse cache (PML_CACHE_DIR in a
   temporary directory), in a subprocess, median over --runs wall-clock times.
   Target: under 30 s.

The machine is shared: the medians, not the minima, are reported.
"""

from __future__ import annotations

import argparse
import gc
import os
import statistics
import subprocess
import sys
import tempfile
import time

import pymodelica_lite as pml

EXAMPLES = ("FreeBody", "Pendulum", "DoublePendulum", "SlidingBody", "RigidlyJoinedBodies",
            "MotorDrivenCart")


def _examples(runs: int) -> None:
    print(f"{'example':<22} {'compile s':>9} {'simulate s':>10} {'steps':>6} {'switches':>8}")
    for name in EXAMPLES:
        t0 = time.perf_counter()
        model = pml.compile(f"PlanarMechanics.Examples.{name}")
        compile_s = time.perf_counter() - t0
        model.simulate()  # warm-up: builds the integrator
        times = []
        for _ in range(runs):
            gc.collect()
            t0 = time.perf_counter()
            res = model.simulate()
            times.append(time.perf_counter() - t0)
        print(f"{name:<22} {compile_s:9.2f} {statistics.median(times):10.3f} "
              f"{res.stats.steps:6d} {len(res.stats.state_switches):8d}")


def _check(runs: int) -> None:
    times = []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, PML_CACHE_DIR=cache)
            t0 = time.perf_counter()
            out = subprocess.run([sys.executable, "-m", "pymodelica_lite.cli", "check", "-q",
                                  "Modelica", "PlanarMechanics"], env=env,
                                 capture_output=True, text=True, check=False)
            times.append(time.perf_counter() - t0)
            if out.returncode != 0:
                print(out.stderr[-2000:])
                raise SystemExit(f"pml check failed with exit code {out.returncode}")
    print(f"pml check Modelica PlanarMechanics, cold cache: median {statistics.median(times):.1f} s "
          f"of {runs} runs (min {min(times):.1f}, max {max(times):.1f})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--no-check", action="store_true", help="skip the cold pml check timing")
    args = ap.parse_args()
    _examples(args.runs)
    if not args.no_check:
        _check(args.runs)


if __name__ == "__main__":
    main()
