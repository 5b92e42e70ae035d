#!/usr/bin/env python
"""Parse benchmark for pml (issue 2): a script, not a test.

    python benchmarks/parse.py [--runs 5] [--size-mb 1] [--json out.json] [--seed 1]
                               [--pymoca-python PATH | --no-pymoca] [--profile]

What it measures (median, min and max of --runs runs, time.perf_counter):

1. cold parse throughput, AST construction included: `parse(text)` on a generated ~1 MB
   .nmo file of varied models (seeded, written to a temp dir), and on every .mo file of the
   bundled library/ (per-file parses, summed; KB/s over the concatenated size);
2. class loading through `Library`: with the disk cache disabled (`ParseCache(None)`) and
   with it populated (a fresh `Library` and `ParseCache(dir)` each run, so only the disk
   cache helps), for a class in the generated single-file package, for a deep library class
   and for the whole `Modelica` tree (`Library.walk`); the ratio is cold time / warm time.
   The cache loads class bodies lazily, so a loaded class is then forced whole (the body
   of every class definition in its subtree, `materialize`) in both the cold and the warm
   row: warm must not win by doing less. The walk has two rows: names only (what
   `Library.walk` needs; the bodies of classes without nested classes stay in the cache's
   blobs), and every class walked materialized. The same class loads are also timed as a
   first and a second run of pml see them: each in a new interpreter (the clock starts
   after the imports), without and with the AST cache (lark's grammar cache present in
   both), so that per-process costs count where they fall (building the parser is needed
   only when something must be parsed);
3. pymoca's parser (`pymoca.parser.parse(text, bypass_cache=True)`, its AST included) on
   the same files in the same run, when an interpreter with pymoca is found (this one, or
   --pymoca-python, or /tmp/benchvenv/bin/python). It runs in a subprocess that times each
   parse itself; runs alternate, ours then pymoca's, per run (A B A B ...), because the
   machine is shared. Files pymoca rejects are reported and left out of both sides of the
   ratio.

Every parser is warmed up once (grammar/ATN loading, lark and ANTLR caches) before the timed
runs; the first-call cost of building our LALR parser is measured separately, in fresh
interpreters, with lark's grammar cache absent and present. KB = 1000 bytes. The garbage
collector stays on (as in real use); `gc.collect()` runs before each timed call.

The real MSL 4.1.0 (issue 12: lark's parser against the fast driver on the same files, the
whole library cold in one and in several processes, the warm walk of a package) is measured
by benchmarks/msl_parse.py, when the MSL is present.

With --profile, one cold parse of the generated file is profiled (cProfile, top 15 by
tottime) and the time is split into lark, our callbacks and node construction.
"""

from __future__ import annotations

import argparse
import dataclasses
import gc
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

KB = 1000.0
REPO = Path(__file__).resolve().parents[1]
DEEP_CLASS = "Modelica.Mechanics.Translational.Examples.Accelerate"
GEN_PACKAGE = "GenLib"


# =======================================================================================
# The generated file


class Gen:
    """A seeded generator of varied, valid .nmo text (grammars/nmo.lark)."""

    FUNCS1 = ("sin", "cos", "exp", "abs", "sqrt", "tanh", "noEvent")
    FUNCS2 = ("max", "min", "atan2", "smooth")
    WORDS = ("flow", "gain", "loss", "mass", "heat", "rate", "damping", "offset", "level",
             "speed", "torque", "pressure", "voltage", "current", "state", "phase")

    def __init__(self, seed: int) -> None:
        self.r = random.Random(seed)

    # --------------------------------------------------------------- small pieces
    def num(self) -> str:
        r = self.r
        k = r.randrange(7)
        if k == 0:
            return str(r.randrange(100))
        if k == 1:
            return f"{r.uniform(0, 100):.3f}"
        if k == 2:
            return f"{r.randrange(1, 9)}e-{r.randrange(1, 6)}"
        if k == 3:
            return f"{r.randrange(1, 9)}.{r.randrange(10)}E{r.randrange(1, 4)}"
        if k == 4:
            return f"{r.randrange(1, 50)}."
        return f"{r.uniform(0, 10):.2f}"

    def doc(self) -> str:
        r = self.r
        words = " ".join(r.choice(self.WORDS) for _ in range(r.randrange(2, 7)))
        k = r.randrange(6)
        if k == 0:
            return f'"The {words} (a \\"quoted\\" word)"'
        if k == 1:
            return f'"{words.capitalize()}\\n second line"'
        if k == 2:
            return f'"{words}" + " continued"'
        return f'"{words.capitalize()}"'

    def maybe_doc(self, p: float = 0.6) -> str:
        return " " + self.doc() if self.r.random() < p else ""

    def comment(self, ind: str) -> str:
        r = self.r
        words = " ".join(r.choice(self.WORDS) for _ in range(r.randrange(3, 10)))
        if r.random() < 0.7:
            return f"{ind}// {words}\n"
        return f"{ind}/* {words}\n{ind}   {words} */\n"

    def ref(self, scalars: list[str], arrays: list[str]) -> str:
        r = self.r
        if arrays and r.random() < 0.35:
            return f"{r.choice(arrays)}[{r.choice(('1', '2', 'end', 'end - 1'))}]"
        return r.choice(scalars)

    def expr(self, sc: list[str], ar: list[str], depth: int = 0) -> str:
        """An arithmetic expression (no relations), precedence-correct."""
        r = self.r
        n = 1 if depth > 1 else r.randrange(1, 4 - depth)
        out = []
        for i in range(n):
            t = self.term(sc, ar, depth)
            if i == 0:
                out.append(f"(-{t})" if r.random() < 0.1 else t)
            else:
                out.append(r.choice((" + ", " - ", " + ", " .+ ", " .- ")) + t)
        return "".join(out)

    def term(self, sc, ar, depth) -> str:
        r = self.r
        n = 1 if depth > 0 else r.randrange(1, 3)
        out = [self.factor(sc, ar, depth)]
        for _ in range(n - 1):
            out.append(r.choice(("*", "/", " * ", " / ", " .* ", " ./ ")) + self.factor(sc, ar, depth))
        return "".join(out)

    def factor(self, sc, ar, depth) -> str:
        r = self.r
        p = self.primary(sc, ar, depth)
        if r.random() < 0.12:
            return p + r.choice(("^2", "^3", " ^ 0.5", " .^2"))
        return p

    def primary(self, sc, ar, depth) -> str:
        r = self.r
        k = r.randrange(12) if depth < 2 else r.randrange(4)
        if k in (0, 1):
            return self.num()
        if k in (2, 3):
            return self.ref(sc, ar)
        if k in (4, 5, 6):
            return f"{r.choice(self.FUNCS1)}({self.expr(sc, ar, depth + 1)})"
        if k == 7:
            return f"{r.choice(self.FUNCS2)}({self.expr(sc, ar, depth + 1)}, {self.expr(sc, ar, depth + 1)})"
        if k == 8:
            return f"({self.expr(sc, ar, depth + 1)})"
        if k == 9:
            return (f"(if {self.cond(sc, ar, depth + 1)} then {self.expr(sc, ar, depth + 1)} "
                    f"else {self.expr(sc, ar, depth + 1)})")
        if k == 10:
            return "time"
        return f"der({r.choice(sc[:2])})" if r.random() < 0.3 else self.num()

    def cond(self, sc, ar, depth: int = 0) -> str:
        r = self.r
        rel = f"{self.ref(sc, ar)} {r.choice(('>', '<', '>=', '<=', '==', '<>'))} {self.expr(sc, ar, depth + 2)}"
        k = r.randrange(6)
        if k == 0:
            return f"{rel} and {r.choice(sc)} > 0"
        if k == 1:
            return f"not {rel} or time < {self.num()}"
        return rel

    # --------------------------------------------------------------- classes
    def type_defs(self, p: str, ind: str) -> str:
        r = self.r
        units = ("V", "A", "W", "kg", "m/s", "N.m", "Pa", "K")
        u = r.choice(units)
        out = [
            f'{ind}type Quantity{p} = Real(final quantity="Q{p}", unit="{u}", '
            f'displayUnit="{u}", min={self.num()}){self.maybe_doc()};\n',
            f"{ind}type Mode{p} = enumeration(off \"Switched off\", on \"Running\", standby, "
            f"fault {self.doc()}) \"Operating mode\";\n",
            f"{ind}type Vec{p} = Real[3](each unit=\"m\");\n",
        ]
        return "".join(out)

    def connector(self, p: str, ind: str) -> str:
        i2 = ind + "  "
        return (f"{ind}connector Port{p}{self.maybe_doc()}\n"
                f"{i2}Real e \"Effort\";\n"
                f"{i2}flow Real f \"Flow\";\n"
                f"{i2}annotation(Icon(graphics={{Rectangle(extent={{{{-100, -100}}, {{100, 100}}}}, "
                f"lineColor={{0, 0, 255}}, fillPattern=FillPattern.Solid)}}));\n"
                f"{ind}end Port{p};\n"
                f"{ind}expandable connector Bus{p} \"Signal bus\"\n"
                f"{ind}end Bus{p};\n")

    def base_model(self, p: str, ind: str) -> str:
        i2 = ind + "  "
        r = self.r
        return (f"{ind}partial model Base{p}{self.maybe_doc()}\n"
                f"{i2}parameter Real k = {self.num()} \"Gain\";\n"
                f"{i2}parameter Integer n(min=1) = {r.randrange(2, 6)};\n"
                f"{i2}Real x(start={self.num()}, fixed=true) \"State\";\n"
                f"{i2}Port{p} port_a, port_b \"Two ports\";\n"
                f"{i2}replaceable model Law = LinearLaw{p} constrainedby PartialLaw{p}(c=k) "
                f"\"The law\";\n"
                f"{ind}equation\n"
                f"{i2}port_a.f + port_b.f = 0;\n"
                f"{i2}port_a.e - port_b.e = k*x;\n"
                f"{ind}end Base{p};\n"
                f"{ind}partial block PartialLaw{p}\n"
                f"{i2}parameter Real c = 1;\n"
                f"{i2}input Real u;\n"
                f"{i2}output Real y;\n"
                f"{ind}end PartialLaw{p};\n"
                f"{ind}block LinearLaw{p}\n"
                f"{i2}extends PartialLaw{p};\n"
                f"{ind}equation\n"
                f"{i2}y = c*u;\n"
                f"{ind}end LinearLaw{p};\n"
                f"{ind}record Data{p} \"Parameter record\"\n"
                f"{i2}parameter Real m = {self.num()};\n"
                f"{i2}parameter Real table[:, 2] = [0, 0; 1, {self.num()}; 2, {self.num()}];\n"
                f"{i2}constant String label = {self.doc()};\n"
                f"{ind}end Data{p};\n")

    def function(self, p: str, j: int, ind: str) -> str:
        i2, i3, i4 = ind + "  ", ind + "    ", ind + "      "
        r = self.r
        sc = ["y", "acc", "u[1]", "w"]
        body = [
            f"{i2}acc := 0;\n",
            f"{i2}for i in 1:size(u, 1) loop\n",
            f"{i3}acc := acc + w*u[i]^2;\n",
            f"{i3}if acc > {self.num()} then\n{i4}break;\n{i3}end if;\n",
            f"{i2}end for;\n",
            f"{i2}while acc > 100 loop\n{i3}acc := acc / 2;\n{i2}end while;\n",
            f"{i2}if acc < 0 then\n{i3}y := 0;\n{i3}return;\n"
            f"{i2}elseif acc < 1 then\n{i3}y := {self.expr(sc, [])};\n"
            f"{i2}else\n{i3}y := sqrt(acc) + {self.expr(sc, [])};\n{i2}end if;\n",
            f"{i2}(a, b) := helper{p}(acc, w);\n" if r.random() < 0.5 else "",
            f"{i2}assert(y >= -1e10, \"y is out of range\", AssertionLevel.warning);\n",
        ]
        return (f"{ind}function f{p}_{j}{self.maybe_doc()}\n"
                f"{i2}input Real u[:] \"Inputs\";\n"
                f"{i2}input Real w = {self.num()};\n"
                f"{i2}output Real y;\n"
                f"{ind}protected\n"
                f"{i2}Real acc;\n"
                f"{i2}Real a, b;\n"
                f"{ind}algorithm\n" + "".join(body) +
                f"{i2}annotation(Inline=true, derivative=df{p}_{j});\n"
                f"{ind}end f{p}_{j};\n")

    def helper(self, p: str, ind: str) -> str:
        i2 = ind + "  "
        return (f"{ind}impure function helper{p}\n"
                f"{i2}input Real a;\n{i2}input Real b;\n"
                f"{i2}output Real s;\n{i2}output Real d;\n"
                f"{ind}algorithm\n"
                f"{i2}s := a + b;\n{i2}d := a - b;\n"
                f"{ind}end helper{p};\n")

    def model(self, p: str, j: int, ind: str) -> str:
        r = self.r
        i2, i3 = ind + "  ", ind + "    "
        n = r.randrange(2, 6)
        sc = ["x", "v", "k", "gain", "z", "w"]
        ar = ["a", "y"]
        lines: list[str] = []
        add = lines.append
        add(f"{ind}model M{p}_{j}{self.maybe_doc(0.8)}\n")
        if r.random() < 0.5:
            add(f"{i2}import Modelica.Math.{{sin, cos}};\n" if r.random() < 0.3
                else f"{i2}import SI = Modelica.Units.SI;\n")
        ext_mods = [f"k={self.num()}", f"x(start={self.num()}, fixed=true)"]
        if r.random() < 0.5:
            ext_mods.append(f"redeclare model Law = LinearLaw{p}(c={self.num()})")
        if r.random() < 0.3:
            ext_mods.append(f"final n={n}")
        add(f"{i2}extends Base{p}({', '.join(ext_mods)})"
            + (" annotation(IconMap(primitivesVisible=false))" if r.random() < 0.2 else "") + ";\n")
        if r.random() < 0.4:
            add(self.comment(i2))
        add(f"{i2}parameter Real gain(unit=\"1\", min=0) = {self.num()}{self.maybe_doc()};\n")
        add(f"{i2}parameter Integer m = {n};\n")
        add(f"{i2}parameter Real a[m] = {{{', '.join(self.num() for _ in range(n))}}}"
            f"{self.maybe_doc()};\n")
        add(f"{i2}parameter Real A[2, 2] = [{self.num()}, {self.num()}; {self.num()}, {self.num()}];\n")
        add(f"{i2}parameter Real sq[m] = {{a[i]^2 for i in 1:m}};\n")
        add(f"{i2}parameter Boolean useAux = {r.choice(('true', 'false'))} \"Use the auxiliary port\";\n")
        add(f"{i2}parameter Data{p} data(m={self.num()}) annotation(Dialog(group=\"Data\", "
            f"tab=\"General\"));\n")
        add(f"{i2}Real v(start=0, nominal={self.num()}) \"Velocity\", z, w;\n")
        add(f"{i2}Real y[m](each start=0, each fixed=true);\n")
        add(f"{i2}discrete Integer count(start=0);\n")
        add(f"{i2}Boolean on;\n")
        add(f"{i2}Mode{p} mode(start=Mode{p}.off);\n")
        add(f"{i2}Quantity{p} q = {self.expr(sc, ar)};\n")
        add(f"{i2}replaceable Port{p} aux if useAux constrainedby Port{p}(e(start=0)) "
            f"\"Auxiliary port\" annotation(Placement(transformation(extent={{{{-10, -10}}, {{10, 10}}}})));\n")
        add(f"{i2}inner Real env = {self.num()};\n" if r.random() < 0.5 else f"{i2}outer Real env;\n")
        add(f"{i2}Law law(u=x, c=gain);\n")
        add(f"{i2}Bus{p} bus;\n")
        if r.random() < 0.5:
            add(f"{ind}protected\n{i2}Real tmp = {self.expr(sc, ar)} \"Scratch\";\n"
                f"{i2}constant Real c0 = {self.num()};\n")
        add(f"{ind}initial equation\n{i2}v = {self.num()};\n")
        add(f"{ind}equation\n")
        eqs = [
            lambda: f"{i2}der(x) = {self.expr(sc, ar)}{self.maybe_doc(0.2)};\n",
            lambda: f"{i2}der(v) = -gain*v + {self.expr(sc, ar)};\n",
            lambda: (f"{i2}for i in 1:m loop\n{i3}der(y[i]) = a[i]*x - y[i]/(1 + abs(y[i]))"
                     f" + {self.expr(sc, ar)};\n{i2}end for;\n"),
            lambda: (f"{i2}if {self.cond(sc, ar)} then\n{i3}z = {self.expr(sc, ar)};\n"
                     f"{i2}elseif {self.cond(sc, ar)} then\n{i3}z = {self.expr(sc, ar)};\n"
                     f"{i2}else\n{i3}z = 0;\n{i2}end if;\n"),
            lambda: f"{i2}w = if {self.cond(sc, ar)} then {self.expr(sc, ar)} else {self.expr(sc, ar)};\n",
            lambda: (f"{i2}when {{sample(0, {self.num()}), {self.cond(sc, ar)}}} then\n"
                     f"{i3}count = pre(count) + 1;\n{i3}reinit(x, {self.num()});\n"
                     f"{i2}elsewhen initial() then\n{i3}count = 0;\n{i2}end when;\n"),
            lambda: f"{i2}on = {self.cond(sc, ar)};\n",
            lambda: f"{i2}mode = if on then Mode{p}.on else Mode{p}.standby;\n",
            lambda: f"{i2}connect(port_a, aux) {self.doc()} annotation(Line(points={{{{-90, 0}}, {{90, 0}}}}, color={{0, 127, 255}}));\n",
            lambda: f"{i2}connect(law.y, bus.signal{r.randrange(9)});\n",
            lambda: f"{i2}assert(x < {self.num()}, \"x is too \\\"large\\\"\\n\", AssertionLevel.warning);\n",
            lambda: (f"{i2}for i in 1:2, j in 1:2 loop\n{i3}A[i, j]*y[1] = sum(A[i, :]) + "
                     f"{self.expr(sc, ar)};\n{i2}end for;\n"),
            lambda: f"{i2}0 = sum(a[i]*y[i] for i in 1:m) - {self.expr(sc, ar)};\n",
            lambda: f"{i2}port_b.e = f{p}_{r.randrange(2)}(y, w={self.num()}) + .Modelica.Constants.pi;\n",
        ]
        picks = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9] + r.sample(range(10, len(eqs)), 2) \
            + [r.randrange(len(eqs)) for _ in range(r.randrange(0, 3))]
        for k in picks:
            if r.random() < 0.1:
                add(self.comment(i2))
            add(eqs[k]())
        if r.random() < 0.4:
            add(f"{ind}algorithm\n{i2}when x > {self.num()} then\n{i3}terminate(\"done\");\n"
                f"{i2}end when;\n")
        ann = [f"experiment(StopTime={self.num()}, Interval={self.num()}, Tolerance=1e-6)"]
        if r.random() < 0.5:
            ann.append(f'Documentation(info="<html><p>{" ".join(self.WORDS[:r.randrange(4, 16)])}'
                       f'</p>\n<p>Second paragraph with a \\"quote\\".</p></html>", '
                       f'revisions="<html><ul><li>created</li></ul></html>")')
        add(f"{i2}annotation({', '.join(ann)});\n")
        add(f"{ind}end M{p}_{j};\n")
        return "".join(lines)

    def package(self, p: str, models: int, ind: str) -> str:
        i2 = ind + "  "
        parts = [f"{ind}package P{p}{self.maybe_doc(0.9)}\n",
                 f"{i2}import Modelica.Constants.pi;\n",
                 f"{i2}import Modelica.Math.*;\n",
                 self.type_defs(p, i2), self.connector(p, i2), self.base_model(p, i2),
                 self.helper(p, i2), self.function(p, 0, i2), self.function(p, 1, i2),
                 f"{i2}model Short{p} = M{p}_0(gain={self.num()}, y(each nominal=2)) "
                 f"\"A short class\";\n"]
        for j in range(models):
            if self.r.random() < 0.2:
                parts.append(self.comment(i2))
            parts.append(self.model(p, j, i2))
        parts.append(f"{ind}end P{p};\n")
        return "".join(parts)

    def file(self, target_bytes: int) -> str:
        head = (f"/* Generated for benchmarks/parse.py: varied models, seeded. */\n"
                f"package {GEN_PACKAGE} \"Generated benchmark package\"\n"
                f"  import SI = Modelica.Units.SI;\n")
        parts = [head]
        size = len(head)
        k = 0
        tail = f"  annotation(Documentation(info=\"generated\"));\nend {GEN_PACKAGE};\n"
        while size + len(tail) < target_bytes:
            pkg = self.package(str(k), self.r.randrange(4, 12), "  ")
            parts.append(pkg)
            size += len(pkg.encode())
            k += 1
        parts.append(tail)
        return "".join(parts)


def generate(size_mb: float, seed: int) -> str:
    return Gen(seed).file(int(size_mb * 1_000_000))


# =======================================================================================
# pymoca worker (runs in the interpreter that has pymoca; imports nothing of pml)


def pymoca_worker() -> None:
    proto = os.fdopen(os.dup(1), "w", buffering=1)
    sys.stdout = sys.stderr  # keep the protocol channel clean
    import logging
    logging.disable(logging.CRITICAL)
    import pymoca
    import pymoca.parser as pp
    proto.write(json.dumps({"ready": pymoca.__version__}) + "\n")
    texts: dict[str, str] = {}
    for line in sys.stdin:
        req = json.loads(line)
        if req["op"] == "quit":
            break
        times, errors = [], {}
        for f in req["files"]:
            if f not in texts:
                texts[f] = Path(f).read_text(encoding="utf-8")
            text = texts[f]
            gc.collect()
            t0 = time.perf_counter()
            try:
                tree = pp.parse(text, bypass_cache=True)
            except Exception as e:  # noqa: BLE001 - pymoca supports another subset
                errors[f] = f"{type(e).__name__}: {str(e).splitlines()[0][:200] if str(e) else ''}"
                times.append(None)
                continue
            times.append(time.perf_counter() - t0)
            del tree
        proto.write(json.dumps({"times": times, "errors": errors}) + "\n")


class Pymoca:
    def __init__(self, python: str) -> None:
        self.p = subprocess.Popen([python, __file__, "--pymoca-worker"], stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        self.version = json.loads(self.p.stdout.readline())["ready"]

    def parse(self, files: list[str]) -> tuple[list[float | None], dict[str, str]]:
        self.p.stdin.write(json.dumps({"op": "parse", "files": files}) + "\n")
        self.p.stdin.flush()
        ans = json.loads(self.p.stdout.readline())
        return ans["times"], ans["errors"]

    def close(self) -> None:
        try:
            self.p.stdin.write(json.dumps({"op": "quit"}) + "\n")
            self.p.stdin.close()
            self.p.wait(10)
        except Exception:  # noqa: BLE001
            self.p.kill()


def find_pymoca(explicit: str | None) -> str | None:
    cands = [explicit] if explicit else [sys.executable, "/tmp/benchvenv/bin/python"]
    for py in cands:
        if py and Path(py).exists():
            ok = subprocess.run([py, "-c", "import pymoca.parser"], capture_output=True).returncode == 0
            if ok:
                return py
    return None


# =======================================================================================
# Measuring


def _nodes(node):
    """`node` and every syntax node below it (through dataclass fields and tuples)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, tuple):
            stack.extend(n)
        elif dataclasses.is_dataclass(n) and not isinstance(n, type):
            yield n
            stack.extend(getattr(n, f.name) for f in dataclasses.fields(n))


def timed(fn) -> float:
    """Seconds for one call of `fn`; its result is freed after the clock stops (freeing a
    big AST is not part of parsing or loading it)."""
    gc.collect()
    t0 = time.perf_counter()
    result = fn()
    dt = time.perf_counter() - t0
    del result
    return dt


class Row:
    def __init__(self, what: str, nbytes: int | None = None, note: str = "") -> None:
        self.what, self.nbytes, self.note = what, nbytes, note
        self.times: list[float] = []
        self.ratio: float | None = None
        self.ratio_label = ""

    @property
    def median(self) -> float:
        return statistics.median(self.times)

    @property
    def kbps(self) -> float | None:
        return self.nbytes / KB / self.median if self.nbytes else None

    def as_dict(self) -> dict:
        return {"what": self.what, "bytes": self.nbytes, "times_s": self.times,
                "median_s": self.median, "min_s": min(self.times), "max_s": max(self.times),
                "kb_per_s": self.kbps, "ratio": self.ratio, "ratio_means": self.ratio_label,
                "note": self.note}


def parser_build_times(runs: int, tmp: Path) -> tuple[list[float], list[float]]:
    """First-call cost of `_get_parser()` in a fresh interpreter: no lark cache, lark cache."""
    code = ("import time; from pymodelica_lite.syntax import parser as p; "
            "t=time.perf_counter(); p._get_parser(); print(time.perf_counter()-t)")
    cold, warm = [], []
    for i in range(runs):
        d = tmp / f"larkcache{i}"
        env = {**os.environ, "PML_CACHE_DIR": str(d)}
        for lst in (cold, warm):  # the first call writes the cache, the second reads it
            out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                                 text=True, check=True)
            lst.append(float(out.stdout.strip()))
    return cold, warm


_PROCESS_LOAD = """
import sys, time
from pathlib import Path
from pymodelica_lite.frontend.library import Library
from pymodelica_lite.frontend.parse_cache import ParseCache
from pymodelica_lite.syntax import ast as A
root, name, ast_dir = sys.argv[1], sys.argv[2], sys.argv[3]
t = time.perf_counter()
lib = Library([Path(root)], cache=ParseCache(Path(ast_dir) if ast_dir else None))
stack = [lib.find(name).definition]
while stack:  # the whole class, as the in-process rows force it
    spec = stack.pop().specifier
    if isinstance(spec, A.LongClassSpecifier):
        stack.extend(el for el in spec.elements if isinstance(el, A.ClassDef))
print(time.perf_counter() - t)
"""


def process_load_times(root: Path, name: str, ast_dir: Path, tmp: Path,
                       runs: int) -> tuple[list[float], list[float]]:
    """A load of `name` as a first and a second `pml` run see it: each in a new
    interpreter (imports done before the clock starts), without the AST cache, then with
    it populated. Both have lark's grammar cache, so the first run builds the parser from
    it (~9 ms) only because it has to parse; the second does not parse at all."""
    env = {**os.environ, "PML_CACHE_DIR": str(tmp / "process-cache")}
    cold, warm = [], []
    for _ in range(runs + 1):  # the first round writes the lark cache; it is not counted
        c, w = (float(subprocess.run([sys.executable, "-c", _PROCESS_LOAD, str(root), name,
                                      d], env=env, capture_output=True, text=True,
                                     check=True).stdout.strip())
                for d in ("", str(ast_dir)))
        cold.append(c)
        warm.append(w)
    return cold[1:], warm[1:]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--size-mb", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--pymoca-python", help="an interpreter that can import pymoca")
    ap.add_argument("--no-pymoca", action="store_true")
    ap.add_argument("--profile", action="store_true", help="also profile one cold parse")
    ap.add_argument("--keep", action="store_true", help="keep the temp dir (prints its path)")
    ap.add_argument("--pymoca-worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.pymoca_worker:
        pymoca_worker()
        return 0

    tmp = Path(tempfile.mkdtemp(prefix="pml-bench-"))
    os.environ["PML_CACHE_DIR"] = str(tmp / "cache")  # before pml builds anything
    os.environ.pop("PML_NO_CACHE", None)
    sys.path.insert(0, str(REPO / "src"))
    from pymodelica_lite.frontend.library import Library
    from pymodelica_lite.frontend.parse_cache import ParseCache, is_lazy
    from pymodelica_lite.resources import library_dir
    from pymodelica_lite.syntax import ast as A
    from pymodelica_lite.syntax.parser import parse

    # ------------------------------------------------------------- inputs
    gen_dir = tmp / "gen"
    gen_dir.mkdir()
    gen_file = gen_dir / f"{GEN_PACKAGE}.nmo"
    gen_text = generate(args.size_mb, args.seed)
    gen_file.write_text(gen_text, encoding="utf-8")
    gen_bytes = len(gen_text.encode())
    gen_sd = parse(gen_text, str(gen_file))  # validates the generator; also the warm-up
    packages = [c.name for c in gen_sd.classes[0].specifier.sections[0].elements
                if isinstance(c, A.ClassDef) and c.name.startswith("P")]
    n_models = sum(1 for p in gen_sd.classes[0].specifier.sections[0].elements
                   if isinstance(p, A.ClassDef) and p.name.startswith("P")
                   for c in p.specifier.sections[0].elements
                   if isinstance(c, A.ClassDef) and c.name.startswith("M"))
    del gen_sd  # a live AST of 2M objects would slow every later collection (fairness)
    mid = packages[len(packages) // 2]
    gen_class = f"{GEN_PACKAGE}.{mid}.M{mid[1:]}_1"
    lib_root = library_dir()
    lib_files = sorted(str(p) for p in lib_root.rglob("*.mo"))
    lib_texts = {f: Path(f).read_text(encoding="utf-8") for f in lib_files}
    lib_bytes = sum(len(t.encode()) for t in lib_texts.values())
    for f, t in lib_texts.items():
        parse(t, f)
    print(f"generated file: {gen_file} ({gen_bytes / KB:.0f} KB, {gen_text.count(chr(10))} lines, "
          f"{len(packages)} packages, {n_models} models); "
          f"library: {len(lib_files)} .mo files, {lib_bytes / KB:.0f} KB", flush=True)

    pm = None
    if not args.no_pymoca:
        py = find_pymoca(args.pymoca_python)
        if py is None:
            print("pymoca: not found (pip install pymoca into a venv, pass --pymoca-python)")
        else:
            pm = Pymoca(py)
            print(f"pymoca {pm.version} via {py}", flush=True)

    rows: dict[str, Row] = {}

    def row(key, what, nbytes=None, note=""):
        if key not in rows:
            rows[key] = Row(what, nbytes, note)
        return rows[key]

    # pymoca: which files does it accept? (also its warm-up)
    pm_lib_ok: list[str] = lib_files
    pm_errors: dict[str, str] = {}
    pm_gen_ok = False
    if pm is not None:
        t, e = pm.parse([str(gen_file)])
        pm_gen_ok = t[0] is not None
        pm_errors.update(e)
        t, e = pm.parse(lib_files)
        pm_errors.update(e)
        pm_lib_ok = [f for f, x in zip(lib_files, t) if x is not None]
    pm_lib_bytes = sum(len(lib_texts[f].encode()) for f in pm_lib_ok)

    # class loading: populate the disk caches once (also warms the OS file cache)
    cache_dir = tmp / "ast-cache"
    gen_path = [gen_dir]
    lib_path = [lib_root]

    def materialize(cd):
        """Force the body of `cd` and of every class definition inside it to be loaded
        (reading `specifier` loads a lazy body from the cache's blob)."""
        stack = [cd]
        while stack:
            spec = stack.pop().specifier
            if isinstance(spec, A.LongClassSpecifier):
                stack.extend(el for el in spec.elements if isinstance(el, A.ClassDef))

    def load(path, name, cache):
        lib = Library(path, cache=cache)
        found = lib.find(name)
        materialize(found.definition)
        return found, lib

    def walk_all(cache, whole=False):
        lib = Library(path=lib_path, cache=cache)
        n = 0
        for c in lib.walk(lib.find("Modelica")):
            n += 1
            if whole:
                materialize(c.definition)
        return n, lib.files_loaded, lib

    load(gen_path, gen_class, ParseCache(cache_dir))
    load(lib_path, DEEP_CLASS, ParseCache(cache_dir))
    n_classes, n_files, _ = walk_all(ParseCache(cache_dir))
    probe = ParseCache(cache_dir)
    walk_all(probe)
    assert probe.misses == 0 and probe.hits == n_files, (probe.hits, probe.misses)
    # the forcing is complete: nothing lazy is left in a forced tree, and it equals a parse
    for path, name in ((gen_path, gen_class), (lib_path, DEEP_CLASS)):
        warm, _ = load(path, name, ParseCache(cache_dir))
        assert not any(is_lazy(n) for n in _nodes(warm.definition)), name
        assert warm == load(path, name, ParseCache(None))[0], name
    _, _, forced = walk_all(ParseCache(cache_dir), whole=True)
    assert not any(is_lazy(n) for sd in forced._files.values() for n in _nodes(sd))  # noqa: SLF001
    deep_probe = Library(lib_path, cache=ParseCache(None))
    deep_probe.find(DEEP_CLASS)
    deep_files = deep_probe.files_loaded
    deep_bytes = sum(len(Path(f).read_bytes()) for f in deep_probe._files)  # noqa: SLF001
    walk_bytes = lib_bytes

    # ------------------------------------------------------------- timed runs, interleaved
    for run in range(args.runs):
        print(f"run {run + 1}/{args.runs}", flush=True)
        # (a) cold parse, ours then pymoca's
        row("gen_ours", f"parse generated {gen_bytes / KB:.0f} KB (pml)", gen_bytes).times.append(
            timed(lambda: parse(gen_text, str(gen_file))))
        if pm is not None and pm_gen_ok:
            t, _ = pm.parse([str(gen_file)])
            row("gen_pm", "parse generated (pymoca)", gen_bytes).times.append(t[0])
        row("lib_ours", f"parse library/ {len(lib_files)} files (pml)", lib_bytes).times.append(
            sum(timed(lambda f=f: parse(lib_texts[f], f)) for f in lib_files))
        if pm is not None:
            if len(pm_lib_ok) != len(lib_files):
                row("lib_ours_sub", f"parse library/ {len(pm_lib_ok)} files pymoca accepts (pml)",
                    pm_lib_bytes).times.append(
                    sum(timed(lambda f=f: parse(lib_texts[f], f)) for f in pm_lib_ok))
            t, _ = pm.parse(pm_lib_ok)
            row("lib_pm", f"parse library/ {len(pm_lib_ok)} files (pymoca)",
                pm_lib_bytes).times.append(sum(t))
        # (b) class loading, cold (no disk cache) then warm (disk cache), fresh Library each
        row("gen_load_cold", f"load {gen_class} cold (no cache)", gen_bytes).times.append(
            timed(lambda: load(gen_path, gen_class, ParseCache(None))))
        row("gen_load_warm", f"load {gen_class} warm (disk cache)", gen_bytes).times.append(
            timed(lambda: load(gen_path, gen_class, ParseCache(cache_dir))))
        row("deep_cold", f"load {DEEP_CLASS} cold ({deep_files} files)", deep_bytes).times.append(
            timed(lambda: load(lib_path, DEEP_CLASS, ParseCache(None))))
        row("deep_warm", f"load {DEEP_CLASS} warm", deep_bytes).times.append(
            timed(lambda: load(lib_path, DEEP_CLASS, ParseCache(cache_dir))))
        row("walk_cold", f"walk Modelica cold, names ({n_classes} classes, {n_files} files)",
            walk_bytes).times.append(timed(lambda: walk_all(ParseCache(None))))
        row("walk_warm", "walk Modelica warm, names", walk_bytes).times.append(
            timed(lambda: walk_all(ParseCache(cache_dir))))
        row("walkm_cold", "walk Modelica cold, every class materialized",
            walk_bytes).times.append(timed(lambda: walk_all(ParseCache(None), whole=True)))
        row("walkm_warm", "walk Modelica warm, every class materialized",
            walk_bytes).times.append(timed(lambda: walk_all(ParseCache(cache_dir), whole=True)))
    if pm is not None:
        pm.close()

    # a class load as a first and as a second run of pml see it (fresh interpreters)
    for key, root, name in (("gen_proc", gen_dir, gen_class), ("deep_proc", lib_root, DEEP_CLASS)):
        c, w = process_load_times(root, name, cache_dir, tmp, args.runs)
        row(f"{key}_cold", f"load {name.split('.')[-1]}, new process, no AST cache").times.extend(c)
        row(f"{key}_warm", f"load {name.split('.')[-1]}, new process, AST cache").times.extend(w)

    # first-call cost of building our LALR parser (fresh interpreters)
    b_cold, b_warm = parser_build_times(args.runs, tmp)
    row("build_cold", "build LALR parser, no lark cache (new process)").times.extend(b_cold)
    row("build_warm", "build LALR parser, lark cache (new process)").times.extend(b_warm)

    # ------------------------------------------------------------- ratios
    def ratio(key, num_key, den_key, label, by_speed=False):
        if key in rows and num_key in rows and den_key in rows:
            a, b = rows[num_key], rows[den_key]
            rows[key].ratio = (a.kbps / b.kbps) if by_speed else (a.median / b.median)
            rows[key].ratio_label = label

    ratio("gen_ours", "gen_ours", "gen_pm", "pml/pymoca speed", by_speed=True)
    sub = "lib_ours_sub" if "lib_ours_sub" in rows else "lib_ours"
    ratio(sub, sub, "lib_pm", "pml/pymoca speed", by_speed=True)
    for w in ("gen_load", "deep", "walk", "walkm", "gen_proc", "deep_proc"):
        ratio(f"{w}_warm", f"{w}_cold", f"{w}_warm", "cold/warm time")
    ratio("build_warm", "build_cold", "build_warm", "cold/warm time")

    # ------------------------------------------------------------- report
    print()
    hdr = f"{'what':<72} {'median':>9} {'min':>9} {'max':>9} {'KB/s':>8} {'ratio':>7}"
    print(hdr)
    print("-" * len(hdr))
    for r in rows.values():
        kb = f"{r.kbps:8.0f}" if r.kbps else " " * 8
        rt = f"{r.ratio:6.1f}x" if r.ratio is not None else ""
        print(f"{r.what:<72} {r.median * 1e3:7.1f}ms {min(r.times) * 1e3:7.1f}ms "
              f"{max(r.times) * 1e3:7.1f}ms {kb} {rt:>7}")
    print("(ratio: pml/pymoca in KB/s on parse rows; cold/warm time on warm rows; "
          f"median of {args.runs}; KB/s on load rows = bytes of the files on the way / time)")
    if pm is not None:
        if not pm_gen_ok:
            print(f"pymoca could not parse the generated file: {pm_errors.get(str(gen_file))}")
        bad = [f for f in lib_files if f not in pm_lib_ok]
        if bad:
            print(f"pymoca could not parse {len(bad)} of {len(lib_files)} library files "
                  f"(left out of both sides of its ratio):")
            for f in bad:
                print(f"  {Path(f).relative_to(lib_root)}: {pm_errors.get(f)}")

    targets = []
    g = rows["gen_ours"]
    targets.append(("cold parse >= 300 KB/s incl. AST (generated)", g.kbps >= 300, f"{g.kbps:.0f} KB/s"))
    lb = rows["lib_ours"]
    targets.append(("cold parse >= 300 KB/s incl. AST (library)", lb.kbps >= 300, f"{lb.kbps:.0f} KB/s"))
    for w in ("gen_load", "deep", "walk", "walkm", "gen_proc", "deep_proc"):
        r = rows[f"{w}_warm"]
        targets.append((f"warm >= 10x faster than cold: {r.what}", r.ratio >= 10, f"{r.ratio:.1f}x"))
    for k in ("gen_ours", sub):
        r = rows[k]
        if r.ratio is not None:
            targets.append((f">= 3x faster than pymoca: {r.what}", r.ratio >= 3, f"{r.ratio:.1f}x"))
    print("\ntargets (issue 2):")
    for what, ok, val in targets:
        print(f"  [{'ok' if ok else 'MISS'}] {what}: {val}")

    profile = None
    if args.profile:
        profile = run_profile(parse, gen_text, str(gen_file), args.runs)

    if args.json:
        args.json.write_text(json.dumps({
            "runs": args.runs, "seed": args.seed, "generated_bytes": gen_bytes,
            "library_files": len(lib_files), "library_bytes": lib_bytes,
            "python": sys.version.split()[0],
            "pymoca": pm.version if pm is not None else None,
            "pymoca_rejected": {str(Path(f).relative_to(lib_root)) if f in lib_texts else f: m
                                for f, m in pm_errors.items()},
            "rows": {k: r.as_dict() for k, r in rows.items()},
            "targets": [{"what": w, "ok": ok, "value": v} for w, ok, v in targets],
            "profile": profile,
        }, indent=2), encoding="utf-8")
        print(f"wrote {args.json}")
    if args.keep:
        print(f"temp dir kept: {tmp}")
    else:
        import shutil
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


# =======================================================================================
# Profile


def run_profile(parse, text: str, filename: str, runs: int) -> dict:
    """cProfile of one cold parse, then an unprofiled split of the parse time (cProfile's
    own overhead inflates lark's many small calls, and it misses most dataclass __init__
    calls), then what the garbage collector and the cache's unpickling cost."""
    import cProfile
    import dataclasses
    import io
    import pickle
    import pstats

    from lark import Lark

    from pymodelica_lite import diagnostics as D
    from pymodelica_lite.syntax import ast as A
    from pymodelica_lite.syntax import parser as P
    from pymodelica_lite.syntax.grammar import grammar_text

    out: dict = {}
    pr = cProfile.Profile()
    gc.collect()
    pr.enable()
    parse(text, filename)
    pr.disable()
    s = io.StringIO()
    st = pstats.Stats(pr, stream=s)
    st.sort_stats("tottime").print_stats(15)
    top = "\n".join(line for line in s.getvalue().splitlines() if line.strip())
    print("\ncProfile, one cold parse of the generated file, top 15 by tottime:")
    print(top)
    out["top15"] = top
    areas: dict[str, float] = {}
    for (file, _line, _func), (_cc, _nc, tt, _ct, _callers) in st.stats.items():
        if "/lark/" in file:
            key = "lark " + Path(file).stem
        elif "pymodelica_lite" in file:
            key = "pml " + Path(file).stem
        else:
            key = "builtins, dataclass __init__, other"
        areas[key] = areas.get(key, 0.0) + tt
    total = sum(areas.values())
    print("\nprofiled self time by module:")
    for k, v in sorted(areas.items(), key=lambda kv: -kv[1])[:8]:
        print(f"  {k:<40} {v * 1e3:8.0f} ms  {100 * v / total:5.1f}%")
    out["profiled_areas_s"] = areas

    # --- unprofiled split: lexer only / lexer + LALR with do-nothing callbacks / full
    class Null:  # every rule callback returns None: the LALR machinery without our AST
        def __getattr__(self, name):
            if name.startswith("_"):
                raise AttributeError(name)
            return _none

    null_parser = Lark(grammar_text(), parser="lalr", lexer="basic", transformer=Null(),
                       lexer_callbacks=P._LEXER_CALLBACKS, maybe_placeholders=True,  # noqa: SLF001
                       propagate_positions=False)
    full_parser = P._get_parser()  # noqa: SLF001

    def med(fn, gc_off=False):
        xs = []
        for _ in range(runs):
            gc.collect()
            if gc_off:
                gc.disable()
            try:
                t0 = time.perf_counter()
                result = fn()
                xs.append(time.perf_counter() - t0)
                del result
            finally:
                gc.enable()
        return statistics.median(xs)

    ntok = sum(1 for _ in full_parser.lex(text))
    split = {}
    for gc_off in (False, True):
        lex = med(lambda: sum(1 for _ in full_parser.lex(text)), gc_off)
        lalr = med(lambda: null_parser.parse(text), gc_off)
        full = med(lambda: parse(text, filename), gc_off)
        split["gc_off" if gc_off else "gc_on"] = {"lex": lex, "lex_lalr": lalr, "full": full}
    kb = len(text.encode()) / KB
    print(f"\nunprofiled split of one parse ({kb:.0f} KB, {ntok} tokens; median of {runs}):")
    print(f"  {'':<44} {'gc on':>10} {'gc off':>10}")
    on, off = split["gc_on"], split["gc_off"]
    for label, a, b in (
        ("lark lexer (incl. pml's token checks)", on["lex"], off["lex"]),
        ("lark LALR loop + child filters", on["lex_lalr"] - on["lex"], off["lex_lalr"] - off["lex"]),
        ("pml callbacks + AST/Span construction", on["full"] - on["lex_lalr"],
         off["full"] - off["lex_lalr"]),
        ("total", on["full"], off["full"]),
    ):
        print(f"  {label:<44} {a * 1e3:8.0f}ms {b * 1e3:8.0f}ms")
    print(f"  {'total KB/s':<44} {kb / on['full']:10.0f} {kb / off['full']:10.0f}")
    out["split_s"] = split
    out["tokens"] = ntok

    # --- the cache's warm path: unpickling the generated file's AST
    sd = parse(text, filename)
    blob = pickle.dumps(sd, protocol=pickle.HIGHEST_PROTOCOL)
    del sd
    un_on = med(lambda: pickle.loads(blob))
    un_off = med(lambda: pickle.loads(blob), gc_off=True)
    classes = [c for c in vars(A).values() if isinstance(c, type) and dataclasses.is_dataclass(c)]
    classes.append(D.Span)
    saved = {c: c.__dict__.get("__setstate__") for c in classes}
    try:  # what-if: a __setstate__ with the field names precomputed (dataclasses' own one
        # calls dataclasses.fields() for every object)
        for c in classes:
            names = tuple(f.name for f in dataclasses.fields(c))

            def setstate(self, state, _names=names, _set=object.__setattr__):
                for n, v in zip(_names, state):
                    _set(self, n, v)
            c.__setstate__ = setstate
        fast_on = med(lambda: pickle.loads(blob))
        fast_off = med(lambda: pickle.loads(blob), gc_off=True)
    finally:
        for c, f in saved.items():
            if f is None:
                try:
                    del c.__setstate__
                except AttributeError:
                    pass
            else:
                c.__setstate__ = f
    print(f"\nwarm path: unpickling the cached AST of the generated file ({len(blob) / 1e6:.1f} MB "
          f"pickle; median of {runs}):")
    print(f"  {'':<44} {'gc on':>10} {'gc off':>10}")
    print(f"  {'as is (dataclasses._dataclass_setstate)':<44} {un_on * 1e3:8.0f}ms {un_off * 1e3:8.0f}ms")
    print(f"  {'what-if: precomputed-names __setstate__':<44} {fast_on * 1e3:8.0f}ms {fast_off * 1e3:8.0f}ms")
    out["unpickle_s"] = {"as_is_gc_on": un_on, "as_is_gc_off": un_off,
                         "fast_setstate_gc_on": fast_on, "fast_setstate_gc_off": fast_off,
                         "pickle_bytes": len(blob)}
    return out


def _none(children):
    return None


if __name__ == "__main__":
    sys.exit(main())
