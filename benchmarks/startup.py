#!/usr/bin/env python
"""Start-up speed of `pml simulate MODEL` in new processes (issue 11, "Speed"): a script,
not a test.

    python benchmarks/startup.py [MODEL] [--runs 5] [--path DIR] [--compare MODEL2]
                                 [--json out.json]

For MODEL (default Modelica.Mechanics.Rotational.Examples.First) it measures, as medians
of `--runs` new processes each:

- baseline: `python -c "import casadi"` (the floor: pml cannot start faster than CasADi
  imports; measured in the same run, so that the ratios hold on a loaded machine);
- cold: `pml simulate MODEL -q` with an empty `PML_CACHE_DIR` (every file parsed, the
  grammar analysed, the model flattened and compiled);
- warm: the same with the cache filled by the run before (the compiled model unpickled);
- compare (with `--compare MODEL2`): `pml compare MODEL MODEL2 --format json`, warm;
- CPU time (user + system of the child) beside each wall time: less sensitive than the
  wall time to other work on the machine;
- resimulate: in one process, `model.simulate(parameters=...)` of the compiled model with
  a changed parameter (`--parameter NAME`, default its first parameter), the median of
  `--runs` runs after a first one (the design-sweep step: issue 11 asks < 0.2 s).

Wall times include the Python start. The child processes get this environment without
PYTHONDONTWRITEBYTECODE (a user's Python keeps its bytecode caches) and with a private
cache directory. Prints a table and, with --json, writes the figures.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

DEFAULT = "Modelica.Mechanics.Rotational.Examples.First"
PML = [sys.executable, "-m", "pymodelica_lite"]


def _env(cache: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONDONTWRITEBYTECODE", "PML_NO_CACHE")}
    env["PML_CACHE_DIR"] = str(cache)
    return env


def _timed(cmd: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(wall time, CPU time of the child: user + system) of one run of `cmd`."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    done = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    elapsed = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}\n{done.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu


def _median(cmd: list[str], runs: int, cache: Path, *, cold: bool) -> tuple[float, float]:
    """Medians of (wall time, CPU time) over `runs` new processes."""
    walls, cpus = [], []
    for _ in range(runs):
        if cold:
            _clear(cache)
        wall, cpu = _timed(cmd, _env(cache))
        walls.append(wall)
        cpus.append(cpu)
    return statistics.median(walls), statistics.median(cpus)


def _clear(cache: Path) -> None:
    import shutil

    shutil.rmtree(cache, ignore_errors=True)
    cache.mkdir(parents=True)


def _resimulate(model: str, path: list[str], parameter: str | None, runs: int,
                cache: Path) -> tuple[str, float, float]:
    """(parameter, median re-simulation time, first simulation time) in this process."""
    os.environ["PML_CACHE_DIR"] = str(cache)
    import pymodelica_lite as pml

    m = pml.compile(model, path)
    name = parameter or next(iter(m.parameters))
    if name not in m.parameters:
        sys.exit(f"--parameter: '{name}' is not a parameter of {model} (some are: "
                 + ", ".join(list(m.parameters)[:8]) + ")")
    base = m.parameters[name]
    t = time.perf_counter()
    m.simulate()
    first = time.perf_counter() - t
    times = []
    for k in range(runs):
        value = base * (1.1 + 0.05 * k) if base else 0.1 * (k + 1)
        t = time.perf_counter()
        m.simulate(parameters={name: value})
        times.append(time.perf_counter() - t)
    return name, statistics.median(times), first


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("model", nargs="?", default=DEFAULT)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--path", "-p", action="append", default=[])
    ap.add_argument("--compare", metavar="MODEL2")
    ap.add_argument("--parameter", help="the parameter changed by the re-simulations")
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args(argv)
    paths = [x for p in args.path for x in ("--path", p)]
    print(f"{args.model}: medians of {args.runs} runs (wall time, Python start included)",
          flush=True)
    with tempfile.TemporaryDirectory(prefix="pml-startup-") as tmp:
        cache = Path(tmp) / "cache"
        _clear(cache)
        name, resim, first = _resimulate(args.model, args.path, args.parameter, args.runs,
                                         Path(tmp) / "api-cache")
        sim = [*PML, "simulate", args.model, "-q", *paths]
        # one run first, so that Python's bytecode caches exist (as in any installation)
        _timed(sim, _env(cache))
        figures = {"baseline": _median([sys.executable, "-c", "import casadi"], args.runs,
                                       cache, cold=False),
                   "cold": _median(sim, args.runs, cache, cold=True)}
        _timed(sim, _env(cache))  # fills the cache
        figures["warm"] = _median(sim, args.runs, cache, cold=False)
        if args.compare:
            cmp = [*PML, "compare", args.model, args.compare, "--format", "json", *paths]
            _timed(cmp, _env(cache))
            figures["compare"] = _median(cmp, args.runs, cache, cold=False)
    base, base_cpu = figures["baseline"]
    print(f"  {'':<40} {'wall':>7}    {'CPU':>7}")
    for k, (v, cpu) in figures.items():
        ratio = "" if k == "baseline" else (f"  ({v / base:.1f} x import casadi; CPU "
                                            f"{cpu / base_cpu:.1f} x)")
        label = {"baseline": "import casadi", "cold": "simulate, empty cache",
                 "warm": "simulate, warm cache",
                 "compare": f"compare with {args.compare}, warm"}[k]
        print(f"  {label:<40} {v:7.3f} s  {cpu:7.3f} s{ratio}")
    print(f"  {'re-simulation (' + name + ' changed)':<40} {resim:7.3f} s  "
          f"(first run {first:.3f} s)")
    if args.json:
        figures.update(resimulate=resim, first_simulate=first, parameter=name,
                       model=args.model, runs=args.runs)
        Path(args.json).write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
