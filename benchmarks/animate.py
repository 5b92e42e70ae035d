#!/usr/bin/env python
"""Cost of `pml animate`: a script, not a test.

    python benchmarks/animate.py [MODEL] [--runs 3] [--frames 40] [--json out.json]

For MODEL (default NavalArchitecture.Simulations.SolarBoat), compiled once, it measures as
medians of `--runs` runs:

- baseline: `model.simulate()` over its experiment (measured in the same run, so that the
  ratios hold on a loaded machine);
- scene: the world geometry of every drawn primitive at `--frames` frames
  (`animate.scene`: the drawing's expressions evaluated with numpy);
- gif: `result.animate(path)` with `--frames` frames, one result and two side by side
  (matplotlib draws each frame, Pillow encodes the GIF);

and prints seconds per frame and each figure's ratio to the simulation.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

import pymodelica_lite as pml  # noqa: E402
from pymodelica_lite import animate  # noqa: E402


def _median(fn, runs: int) -> float:
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model", nargs="?", default="NavalArchitecture.Simulations.SolarBoat")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args()
    model = pml.compile(args.model)
    res = model.simulate()
    sim = _median(model.simulate, args.runs)
    n = args.frames
    times = animate.frame_times([res], fps=n - 1, duration=1.0)
    geometry = _median(lambda: animate.scene(res, times), args.runs)
    with tempfile.TemporaryDirectory() as tmp:
        gif = Path(tmp) / "a.gif"
        one = _median(lambda: res.animate(gif, fps=n - 1, duration=1.0), args.runs)
        two = _median(lambda: res.animate(gif, others=[res], fps=n - 1, duration=1.0),
                      args.runs)
    rows = {"simulate": sim, "scene": geometry, "gif_one": one, "gif_two": two}
    print(f"{args.model}: {n} frames, medians of {args.runs} runs")
    for name, t in rows.items():
        per = f"{t / n * 1e3:8.1f} ms/frame" if name != "simulate" else " " * 17
        print(f"  {name:9s} {t:8.3f} s {per}  {t / sim:6.2f} x simulate")
    if args.json:
        Path(args.json).write_text(json.dumps({"model": args.model, "frames": n, **rows},
                                              indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
