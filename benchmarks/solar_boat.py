#!/usr/bin/env python
"""Speed of the naval library's main job (issue 11, "Speed"): a script, not a test.

    python benchmarks/solar_boat.py [--runs 5]

Measures, as medians of --runs runs:
  * `pml simulate SolarBoat -q` in a new process with an empty cache (a fresh PML_CACHE_DIR),
    Python start included (target: under 3 s);
  * the same with a warm cache (target: under 1.5 s);
  * a re-simulation of the compiled Concept 1 with another gear ratio (target: under 0.2 s);
and, as the baseline measured in the same run, `python -c "import pymodelica_lite"` in a new
process (the part of the wall time that is not the model's).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def timed_process(args, env):
    t0 = time.perf_counter()
    subprocess.run(args, env=env, check=True, capture_output=True)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=5)
    runs = ap.parse_args().runs
    sim = [sys.executable, "-m", "pymodelica_lite.cli", "simulate", "SolarBoat", "-q"]
    base, cold, warm = [], [], []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, PML_CACHE_DIR=cache)
            base.append(timed_process([sys.executable, "-c", "import pymodelica_lite"], env))
            cold.append(timed_process(sim, env))
            warm.append(timed_process(sim, env))

    import numpy as np

    import pymodelica_lite as pml

    m = pml.compile("NavalArchitecture.Simulations.Concept1")
    m.simulate()
    resim = []
    for k in range(runs):
        ratio = 2.0 + 0.1 * k
        t0 = time.perf_counter()
        res = m.simulate(parameters={"boat.propulsion.gearbox.data.ratio": ratio})
        resim.append(time.perf_counter() - t0)
        assert np.isfinite(res["velocity_m_s"][-1])

    def line(name, xs, target):
        med = statistics.median(xs)
        mark = "ok" if target is None or med < target else "OVER"
        tgt = "" if target is None else f" (target < {target} s: {mark})"
        print(f"{name:46s} median {med:6.3f} s  [{min(xs):.3f} .. {max(xs):.3f}]{tgt}")

    line("import pymodelica_lite (baseline)", base, None)
    line("pml simulate SolarBoat, empty cache", cold, 3.0)
    line("pml simulate SolarBoat, warm cache", warm, 1.5)
    line("re-simulate compiled Concept1, other ratio", resim, 0.2)


if __name__ == "__main__":
    main()
