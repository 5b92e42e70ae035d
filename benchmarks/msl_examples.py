"""Which examples of the real MSL 4.1.0 flatten and simulate (issue 12).

    python benchmarks/msl_examples.py [--msl DIR] [--timeout S] [--jobs N] [--out F.jsonl]
                                      [PACKAGE ...]

Each example (a non-partial model or block inside an `Examples` package that extends
`Modelica.Icons.Example` or has an `experiment` annotation; `Clocked` left out) is
simulated by `pml simulate --path MSL NAME -q` in its own process with its experiment
settings. The outcome comes from the exit code and the diagnostic code: P/L/I/F codes stop
in the front end (not flattened), S/C/R codes after flattening (flattened, not simulated),
TIMEOUT after flattening or not (counted as not flattened: unknown). Prints per package:
examples tried / flattened / simulated, then the causes with counts, most frequent first;
one JSON line per example goes to --out.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGETS = ("Modelica.Mechanics.Rotational", "Modelica.Mechanics.Translational",
           "Modelica.Electrical.Analog", "Modelica.Blocks", "Modelica.Thermal.HeatTransfer",
           "Modelica.Electrical.Machines.Examples.DCMachines",
           "Modelica.Mechanics.MultiBody.Examples.Elementary")
_DIAGNOSTIC = re.compile(r"error\[(\w+)\]: (.*)")


def examples(msl: Path, packages) -> list[str]:
    from pymodelica_lite import api
    from pymodelica_lite.syntax import ast as A

    def is_example(c) -> bool:
        d = c.definition
        if d.restriction not in (A.Restriction.MODEL, A.Restriction.BLOCK) or d.partial:
            return False
        if ".Examples." not in c.dotted + "." or ".Clocked" in c.dotted:
            return False
        spec = d.specifier
        if not isinstance(spec, A.LongClassSpecifier):
            return False
        if any(isinstance(e, A.ExtendsClause) and str(e.name).endswith("Icons.Example")
               for e in spec.elements):
            return True
        return spec.annotation is not None and ".Utilities." not in c.dotted and any(
            str(getattr(a, "name", "")) == "experiment"
            for a in spec.annotation.modification.arguments)

    lib = api.library([msl])
    return sorted({c.dotted for p in packages for c in lib.walk(lib.find(p)) if is_example(c)})


def run(name: str, msl: Path, timeout: float) -> dict:
    t0 = time.perf_counter()
    try:
        r = subprocess.run([sys.executable, "-m", "pymodelica_lite", "simulate", "--path",
                            str(msl), name, "-q"], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return dict(name=name, outcome="timeout", code="TIMEOUT", message=f"over {timeout:g} s",
                    seconds=round(time.perf_counter() - t0, 1))
    out = r.stderr + r.stdout
    m = _DIAGNOSTIC.search(out)
    if r.returncode == 0:
        outcome, code, message = "simulated", "", ""
    elif m is None:
        outcome, code, message = "not flattened", "INTERNAL", out.strip().splitlines()[-1:]
        message = message[0][:200] if message else ""
    else:
        code, message = m.group(1), m.group(2)[:200]
        outcome = "flattened" if code[0] in "SCR" else "not flattened"
    return dict(name=name, outcome=outcome, code=code, message=message,
                seconds=round(time.perf_counter() - t0, 1))


def package_of(name: str, packages) -> str:
    return max((p for p in packages if name.startswith(p + ".")), key=len, default="?")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("packages", nargs="*", default=list(TARGETS))
    ap.add_argument("--msl", type=Path,
                    default=Path(os.environ.get("PML_MSL", ROOT.parent / "shared" / "msl-4.1.0")))
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args(argv)
    names = examples(a.msl, a.packages)
    print(f"{len(names)} examples in {', '.join(a.packages)}", file=sys.stderr)
    rows = []
    out = a.out.open("w", encoding="utf-8") if a.out else None
    with ThreadPoolExecutor(a.jobs) as ex:
        for row in ex.map(lambda n: run(n, a.msl, a.timeout), names):
            rows.append(row)
            print(f"{row['outcome']:>14} {row['seconds']:6.1f}s {row['name']} {row['code']} "
                  f"{row['message'][:100]}", file=sys.stderr, flush=True)
            if out:
                out.write(json.dumps(row) + "\n")
                out.flush()
    by_pkg = collections.defaultdict(list)
    for row in rows:
        by_pkg[package_of(row["name"], a.packages)].append(row)
    print("\n| package | tried | flattened | simulated |\n|---|---|---|---|")
    for p in a.packages:
        rs = by_pkg.get(p, [])
        flat = sum(r["outcome"] in ("flattened", "simulated") for r in rs)
        sim = sum(r["outcome"] == "simulated" for r in rs)
        print(f"| {p} | {len(rs)} | {flat} | {sim} |")
    total = len(rows)
    print(f"| all | {total} | {sum(r['outcome'] in ('flattened', 'simulated') for r in rows)} "
          f"| {sum(r['outcome'] == 'simulated' for r in rows)} |")
    causes = collections.Counter((r["code"], re.sub(r"'[^']*'", "'…'", r["message"])[:90])
                                 for r in rows if r["outcome"] != "simulated")
    print("\n| count | code | cause |\n|---|---|---|")
    for (code, msg), k in causes.most_common():
        print(f"| {k} | {code} | {msg} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
