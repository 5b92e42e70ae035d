#!/usr/bin/env python
"""Loading the real MSL 4.1.0 (issue 12): a script, not a test.

    python benchmarks/msl_parse.py [--msl PATH] [--runs 3] [--every 4] [--jobs N]
                                   [--target Modelica.Mechanics] [--json out.json]

The MSL is found at --msl, $PML_MSL or ../shared/msl-4.1.0 (the script stops, saying so,
when it is absent). Rows (median, min and max of --runs, time.perf_counter; KB = 1000
bytes; the garbage collector paused around each parse as `parse_file` does):

1. parse every --every'th file of the MSL (sorted paths; all with --every 1): with lark's
   own LALR parser as main had it before the fast driver (the baseline), with the fast
   driver (syntax.fastparse: annotations left as text), and with the fast driver building
   every annotation (what a load that reads every annotation costs). Runs alternate
   A B C A B C ... so that the machine's load falls on all alike; ratios are to lark's time
   in the same runs;
2. the whole library cold: every file parsed into an empty cache directory, one process
   (`parse_file` per file, as a walk without prefetch does) and --jobs processes
   (`parse_cache.prime`, as `pml check` of a package does), wall time;
3. `pml check TARGET`'s loading part, warm: a new `Library` on the populated cache, find
   and walk TARGET (every class; the bodies of the classes with nested classes load), in
   this process, and in a new interpreter (imports excluded, clock from before the first
   lookup).
"""

from __future__ import annotations

import argparse
import dataclasses
import gc
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
KB = 1000.0


@dataclasses.dataclass
class Row:
    what: str
    nbytes: int = 0
    times: list[float] = dataclasses.field(default_factory=list)
    cpu: list[float] = dataclasses.field(default_factory=list)  # CPU seconds, all processes

    @property
    def median(self) -> float:
        return statistics.median(self.times)

    @property
    def cpu_median(self) -> float | None:
        return statistics.median(self.cpu) if self.cpu else None

    def line(self, base: Row | None = None) -> str:
        kbs = f"{self.nbytes / KB / self.median:8.0f}" if self.nbytes else " " * 8
        ratio = f"{base.median / self.median:6.2f}x" if base is not None else ""
        cpu = f"{self.cpu_median:8.2f}s" if self.cpu else " " * 9
        cratio = (f"{base.cpu_median / self.cpu_median:6.2f}x"
                  if base is not None and self.cpu and base.cpu else "")
        return (f"{self.what:<64} {self.median:8.2f}s {min(self.times):8.2f}s "
                f"{max(self.times):8.2f}s {kbs} {ratio:>7} {cpu} {cratio:>7}")


def _annotations(sd):
    """The class annotations of the top-level classes of `sd` (a probe, not a walk)."""
    for cd in sd.classes:
        spec = cd.specifier
        if getattr(spec, "annotation", None) is not None:
            yield spec.annotation


def find_msl(arg: str | None) -> Path | None:
    for p in (arg, os.environ.get("PML_MSL"), REPO.parent / "shared" / "msl-4.1.0"):
        if p and (Path(p) / "Modelica" / "package.mo").is_file():
            return Path(p).resolve()
    return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--msl")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--every", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--target", default="Modelica.Mechanics")
    ap.add_argument("--skip-cold", action="store_true", help="leave out rows 2")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    msl = find_msl(args.msl)
    if msl is None:
        print("the MSL 4.1.0 is not found: give --msl or set PML_MSL", file=sys.stderr)
        return 2

    from pymodelica_lite.frontend.parse_cache import ParseCache, jobs_default, parse_file, prime
    from pymodelica_lite.syntax import fastparse as F
    from pymodelica_lite.syntax import parser as P

    jobs = args.jobs or jobs_default()
    files = sorted(str(p) for p in msl.rglob("*.mo"))
    texts = {f: Path(f).read_text(encoding="utf-8") for f in files}
    total = sum(len(t.encode()) for t in texts.values())
    sample = files[:: args.every]
    sample_bytes = sum(len(texts[f].encode()) for f in sample)
    print(f"MSL {msl}: {len(files)} files, {total / 1e6:.1f} MB; sample every {args.every}th: "
          f"{len(sample)} files, {sample_bytes / 1e6:.2f} MB; {jobs} jobs; "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}", flush=True)

    P.parse("model M end M;", "<warm-up>")
    fast = P.fast_parser()
    lark = P._parser  # noqa: SLF001

    def run_lark():
        for f in sample:
            P._builder.begin(f)  # noqa: SLF001
            lark.parse(texts[f])

    def run_fast():
        out = []
        for f in sample:
            P._builder.begin(f)  # noqa: SLF001
            out.append(fast.parse(texts[f]))
        return out

    def run_eager():
        state = fast.annotation_state
        fast.annotation_state = None  # no annotation state: every annotation built
        try:
            for f in sample:
                P._builder.begin(f)  # noqa: SLF001
                sd = fast.parse(texts[f])
                assert not any(F.is_lazy_annotation(a) for a in _annotations(sd))
        finally:
            fast.annotation_state = state

    def cpu_now() -> float:
        """CPU seconds of this process and of its finished children (the workers)."""
        me = resource.getrusage(resource.RUSAGE_SELF)
        kids = resource.getrusage(resource.RUSAGE_CHILDREN)
        return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime

    def timed(fn, row: Row) -> None:
        gc.collect()
        gc.disable()
        try:
            c0 = cpu_now()
            t0 = time.perf_counter()
            fn()
            row.times.append(time.perf_counter() - t0)
            row.cpu.append(cpu_now() - c0)
        finally:
            gc.enable()

    rows: dict[str, Row] = {
        "lark": Row("parse sample, lark LALR (before: main b6e9bb1's parser)", sample_bytes),
        "fast": Row("parse sample, fast driver, annotations as text", sample_bytes),
        "eager": Row("parse sample, fast driver, annotations built", sample_bytes),
    }
    for r in range(args.runs):
        print(f"run {r + 1}/{args.runs}", flush=True)
        timed(run_lark, rows["lark"])
        timed(run_fast, rows["fast"])
        timed(run_eager, rows["eager"])

    tmp = Path(tempfile.mkdtemp(prefix="pml-msl-bench-"))
    try:
        if not args.skip_cold:
            rows["cold1"] = Row("whole MSL cold into an empty cache, 1 process", total)
            rows["coldN"] = Row(f"whole MSL cold into an empty cache, {jobs} processes (prime)",
                                total)
            for r in range(args.runs):
                d1, dn = tmp / f"c1-{r}", tmp / f"cn-{r}"
                cache1 = ParseCache(d1)

                def one(cache1=cache1):
                    for f in files:
                        parse_file(f, cache1)
                timed(one, rows["cold1"])
                n = 0

                def many(dn=dn):
                    nonlocal n
                    n = prime(files, ParseCache(dn), jobs)
                timed(many, rows["coldN"])
                assert n == len(files) or jobs < 2, (n, len(files))
                shutil.rmtree(d1, ignore_errors=True)
                if r < args.runs - 1:
                    shutil.rmtree(dn, ignore_errors=True)
                print(f"  cold: 1 process {rows['cold1'].times[-1]:.1f}s, {jobs} processes "
                      f"{rows['coldN'].times[-1]:.1f}s", flush=True)
            cache_dir = dn
        else:
            cache_dir = tmp / "warm"
            prime(files, ParseCache(cache_dir), jobs)
            for f in files:
                parse_file(f, ParseCache(cache_dir))

        # ----------------------------------------------------------------- warm walk
        from pymodelica_lite.frontend.library import Library

        def walk():
            lib = Library((msl,), cache=ParseCache(cache_dir))
            root = lib.find(args.target)
            n = sum(1 for _ in lib.walk(root))
            return n, lib
        n_classes, lib = walk()
        rows["warm"] = Row(f"find and walk {args.target} warm ({n_classes} classes, "
                           f"{lib.files_loaded} files)")
        for _ in range(args.runs):
            timed(walk, rows["warm"])
        code = ("import sys, time\n"
                "from pathlib import Path\n"
                "from pymodelica_lite.frontend.library import Library\n"
                "from pymodelica_lite.frontend.parse_cache import ParseCache\n"
                "t0 = time.perf_counter()\n"
                f"lib = Library((Path({str(msl)!r}),), cache=ParseCache(Path({str(cache_dir)!r})))\n"
                f"n = sum(1 for _ in lib.walk(lib.find({args.target!r})))\n"
                "print(time.perf_counter() - t0, n)\n")
        rows["warm_proc"] = Row(f"find and walk {args.target} warm, new process")
        for _ in range(args.runs):
            out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                 check=True).stdout.split()
            rows["warm_proc"].times.append(float(out[0]))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    hdr = (f"{'what':<64} {'median':>9} {'min':>9} {'max':>9} {'KB/s':>8} {'ratio':>7} "
           f"{'CPU':>9} {'ratio':>7}")
    print()
    print(hdr)
    print("-" * len(hdr))
    for k, r in rows.items():
        base = rows["lark"] if k in ("fast", "eager") else (
            rows.get("cold1") if k == "coldN" else None)
        print(r.line(base))
    print(f"(median of {args.runs}; ratio: time of lark's parse / this one on the sample rows, "
          "1 process / N processes on the cold rows; CPU: seconds of CPU of every process, "
          "which the load of a shared machine changes less than the wall time)")
    targets = []
    if "coldN" in rows:
        targets.append(("whole library parses cold in under 20 s", rows["coldN"].median < 20,
                        f"{rows['coldN'].median:.1f} s"))
    targets.append((f"loading of 'pml check {args.target}' warm under 3 s",
                    rows["warm_proc"].median < 3, f"{rows['warm_proc'].median:.2f} s"))
    print("\ntargets (issue 12):")
    for what, ok, val in targets:
        print(f"  [{'ok' if ok else 'MISS'}] {what}: {val}")
    if args.json:
        args.json.write_text(json.dumps({
            "files": len(files), "bytes": total, "sample_files": len(sample),
            "sample_bytes": sample_bytes, "jobs": jobs, "runs": args.runs,
            "rows": {k: {"what": r.what, "times": r.times, "median": r.median}
                     for k, r in rows.items()},
            "targets": [{"what": w, "ok": ok, "value": v} for w, ok, v in targets],
        }, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
