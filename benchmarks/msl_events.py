#!/usr/bin/env python
"""Event-heavy MSL reference examples (issue 10): a script, not a test.

    python benchmarks/msl_events.py [--runs 5] [--clock cpu]
                                    [--examples CoupledClutches,CharacteristicIdealDiodes]

Each example of the bundled library is compiled (`pml.compile`), run once to build its
integrators, then simulated --runs times with the settings of its reference run
(tests/e2e/test_msl_reference.py: half the model's interval, or StopTime/5000 without
one; a tenth of its tolerance, or 1e-6). Shown: the median and minimum simulate time,
the events located, the relation crossings that were no events (`inert_crossings`, where
the tree has them), the integrator calls in all and those spent locating events
(`search_calls`). A run that fails shows its error code. Target (issue 10):
CoupledClutches under 1 s.

Run it against another tree with PYTHONPATH=<tree>/src to measure "before" in the same
session; the baseline of a ratio is that run, measured beside it.
"""

from __future__ import annotations

import argparse
import gc
import os
import statistics
import sys
import time

import pymodelica_lite as pml

EXAMPLES = {
    "CoupledClutches": "Modelica.Mechanics.Rotational.Examples.CoupledClutches",
    "CharacteristicIdealDiodes": "Modelica.Electrical.Analog.Examples.CharacteristicIdealDiodes",
    "Rectifier": "Modelica.Electrical.Analog.Examples.Rectifier",
}


def reference_run(model) -> dict:
    e = model.experiment
    stop = e.stop_time if e.stop_time is not None else 1.0
    interval = e.interval / 2 if e.interval is not None else stop / 5000
    tolerance = e.tolerance / 10 if e.tolerance is not None else 1e-6
    return dict(start_time=0.0, stop_time=stop, interval=interval, tolerance=tolerance)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--clock", choices=("wall", "cpu"), default="wall")
    ap.add_argument("--examples", default=",".join(EXAMPLES))
    args = ap.parse_args()
    clock = time.process_time if args.clock == "cpu" else time.perf_counter
    print(f"pml from {os.path.dirname(pml.__file__)}, load {os.getloadavg()[0]:.2f}, "
          f"clock {args.clock}")
    print(f"{'example':<27} {'median s':>9} {'min s':>7} {'events':>6} {'inert':>6} "
          f"{'calls':>6} {'search':>6}")
    for short in args.examples.split(","):
        model = pml.compile(EXAMPLES[short.strip()])
        run = reference_run(model)
        try:
            model.simulate(**run)
        except pml.PmlError as e:
            print(f"{short:<27} {getattr(e, 'code', type(e).__name__)}")
            continue
        times = []
        for _ in range(args.runs):
            gc.collect()
            t0 = clock()
            res = model.simulate(**run)
            times.append(clock() - t0)
        st = res.stats
        print(f"{short:<27} {statistics.median(times):9.3f} {min(times):7.3f} "
              f"{st.events:6d} {getattr(st, 'inert_crossings', '-'):>6} "
              f"{st.integrator_calls:6d} {getattr(st, 'search_calls', '-'):>6}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
