#!/usr/bin/env python
"""Mutation fuzzer for pml (issue 9, section 5): a script, not a test.

    python benchmarks/fuzz_mutants.py [--count 10000] [--seed 1] [--jobs 2] [--timeout 20]
                                      [--stop-time 0.2] [--out benchmarks/out/fuzz]
                                      [--json summary.json] [--files REGEX]
    python benchmarks/fuzz_mutants.py --replay benchmarks/out/fuzz/internal-01-X.mo

Consumes the .mo/.nmo files of `library/` and `tests/`; produces a summary table on stdout
and, under --out (git-ignored), one reproducer per distinct internal error and per timeout.

Each mutant is one source file with 1-3 token-level mutations (see `MUTATIONS`: delete,
duplicate or swap tokens, numbers replaced by 0, -1, 1e300 or NaN-producing expressions,
operators and keywords replaced, names replaced by other names of the file, operands
wrapped in deep nesting, statements duplicated or dropped, classes made to contain or
extend themselves). It is compiled and simulated with the public API, as a user would:
`pml.compile(target, source=text)` puts the mutated file's classes in front of the library
(so a mutated library component is used by the examples that use it), then
`model.simulate(stop_time=0.2)`. The target is one model of the file, or for a file that
defines no model (a connector, a partial class, a package) an example of the library
that names one of its classes.

Outcomes: `ok`; `PmlError` (by the code of its first diagnostic, which must also render);
`internal` (any other exception: the contract is that every failure a user can cause is
a `pymodelica_lite.PmlError`), deduplicated by exception type and innermost pml frame;
`timeout` (no answer within --timeout seconds of wall time: the worker is killed); and
`crash` (the worker died: a segfault or the memory limit). Timeouts are run again once,
alone, at the end, so that load from other processes on the machine does not count as a
hang; those that then finish are counted by their outcome.

Mutant i of seed s depends only on (s, i) and the corpus, not on the order of the runs or
on the number of workers: `--first I --count 1` makes mutant I again. Workers are forked
processes (after importing pml and CasADi, so a fork is cheap), each with a 4 GB address
space limit, replaced every `_JOBS_PER_WORKER` mutants so that caches do not grow.
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import json
import multiprocessing
import os
import random
import re
import sys
import time
import traceback
from multiprocessing.connection import wait
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SRC = REPO / "src" / "pymodelica_lite"
CORPUS_DIRS = ("library", "tests")
DEFAULT_OUT = REPO / "benchmarks" / "out" / "fuzz"
_JOBS_PER_WORKER = 250
_MEMORY_LIMIT = 4 << 30  # bytes of address space per worker

# --------------------------------------------------------------------------- tokens

_TOKEN = re.compile(r"""
      "(?:[^"\\]|\\.)*"                # string
    | '(?:[^'\\]|\\.)*'                # quoted identifier
    | //[^\n]*                         # line comment
    | /\*.*?\*/                        # block comment
    | [A-Za-z_][A-Za-z_0-9]*           # identifier or keyword
    | [0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?   # number
    | :=|==|<=|>=|<>|\.\+|\.-|\.\*|\./|\.\^     # two-character operators
    | [-+*/^<>=.,;:()\[\]{}]           # one-character operators and punctuation
    | \s+                              # whitespace
    | .                                # anything else
""", re.VERBOSE | re.DOTALL)
_IDENT = re.compile(r"[A-Za-z_][A-Za-z_0-9]*\Z")
_NUMBER = re.compile(r"[0-9]")

KEYWORDS = frozenset("""
    algorithm and annotation block break class connect connector constant constrainedby der
    discrete each else elseif elsewhen encapsulated end enumeration equation expandable
    extends external false final flow for function if import impure in initial inner input
    loop model not operator or outer output package parameter partial protected public pure
    record redeclare replaceable return stream then true type when while within
""".split())

# groups of words that fit the same place in the grammar
KEYWORD_GROUPS = (
    ("Real", "Integer", "Boolean", "String"),
    ("parameter", "constant", "discrete", "input", "output", "flow", ""),
    ("true", "false"),
    ("model", "block", "class", "record", "connector", "package", "function"),
    ("equation", "algorithm", "initial equation", "protected", "public"),
    ("and", "or"),
    ("sin", "cos", "exp", "log", "sqrt", "abs", "sign", "floor", "integer", "der", "pre"),
    ("time", "0", "1e300"),
)
NUMBERS = ("0", "(-1)", "1", "1e300", "(-1e300)", "1e-300", "(0/0)", "(1e300*1e300)",
           "sqrt(-1)", "log(0)", "(1/0)", "1000", "2.5")
# operators, in groups that fit the same place (one in ten replacements crosses a group)
OPERATOR_GROUPS = (("+", "-", "*", "/", "^", ".*", "./", ".+", ".-", ".^"),
                   ("<", ">", "<=", ">=", "==", "<>"), ("and", "or"))
_OPERATORS = {o: g for g in OPERATOR_GROUPS for o in g}
INSERTS = (";", "(", ")", "end", "der(", "[", "]", "{", "}", ",", ".", "=", "'", '"',
           "/*", "annotation(", "each", "final", "inner", "outer", "redeclare", "if", "when")
DEPTHS = (100, 1_000, 5_000, 12_000)
_CLASS_WORDS = frozenset(("model", "block", "class", "record", "connector", "package"))


@dataclasses.dataclass(frozen=True)
class Source:
    """One corpus file, cut into tokens, with the models a mutant of it is simulated as."""

    path: str                     # relative to the repository
    tokens: tuple[str, ...]
    code: tuple[int, ...]         # indices of the tokens that are not blanks or comments
    names: tuple[str, ...]        # the identifiers of the file, sorted
    targets: tuple[str, ...]      # full names of models to compile


def tokenize(text: str) -> list[str]:
    """The tokens of `text`, blanks and comments included: `"".join` gives it back."""
    return _TOKEN.findall(text)


def _is_code(tok: str) -> bool:
    return not (tok.isspace() or tok.startswith("//") or tok.startswith("/*"))


# --------------------------------------------------------------------------- corpus

def _models(sd) -> list[str]:
    """Full names of the non-partial models and blocks defined in a parsed file."""
    from pymodelica_lite.syntax import ast as A

    out = []

    def walk(classes, prefix):
        for cd in classes:
            full = (*prefix, cd.name)
            if cd.restriction in (A.Restriction.MODEL, A.Restriction.BLOCK) and not cd.partial:
                out.append(".".join(full))
            if isinstance(cd.specifier, A.LongClassSpecifier):
                walk([e for e in cd.specifier.elements if isinstance(e, A.ClassDef)], full)

    walk(sd.classes, sd.within.parts if sd.within is not None else ())
    return out


def load_corpus(pattern: str | None = None) -> list[Source]:
    """Every .mo/.nmo file under `CORPUS_DIRS` (whose path matches `pattern`), sorted, with
    its targets; files with no target (nothing uses them) are left out."""
    from pymodelica_lite.diagnostics import PmlError
    from pymodelica_lite.syntax.parser import parse

    files = sorted(p for d in CORPUS_DIRS for p in (REPO / d).rglob("*")
                   if p.suffix in (".mo", ".nmo") and p.is_file())
    parsed = {}
    for p in files:
        text = p.read_text(encoding="utf-8")
        try:
            parsed[p] = (text, parse(text, str(p)))
        except PmlError:
            parsed[p] = (text, None)  # a test of parse errors: mutate it, target nothing
    examples = sorted(m for p, (_, sd) in parsed.items() if sd is not None
                      and p.is_relative_to(REPO / "library") for m in _models(sd)
                      if ".Examples." in m)
    example_text = {m: _text_of(m, parsed) for m in examples}
    out = []
    for p, (text, sd) in parsed.items():
        if pattern and not re.search(pattern, str(p.relative_to(REPO))):
            continue
        targets = _models(sd) if sd is not None else []
        if sd is not None and p.is_relative_to(REPO / "library"):
            targets += _users(sd, example_text)
        if not targets:
            continue
        tokens = tokenize(text)
        code = tuple(i for i, t in enumerate(tokens) if _is_code(t))
        names = sorted({t for t in tokens if _IDENT.match(t) and t not in KEYWORDS})
        out.append(Source(str(p.relative_to(REPO)), tuple(tokens), code, tuple(names),
                          tuple(dict.fromkeys(targets))))
    return out


def _text_of(model: str, parsed) -> str:
    for text, sd in parsed.values():
        if sd is not None and model in _models(sd):
            return text
    return ""


def _users(sd, example_text: dict[str, str], limit: int = 4) -> list[str]:
    """Examples of the library whose text names a class defined in `sd` (the shortest
    names first: the small examples)."""
    names = [cd.name for cd in sd.classes]
    hits = [m for m, text in example_text.items()
            if any(re.search(rf"\b{re.escape(n)}\b", text) for n in names)]
    return sorted(hits, key=lambda m: (len(example_text[m]), m))[:limit]


# --------------------------------------------------------------------------- mutations
# Each mutation takes (rng, source, tokens) and edits `tokens` (a list, same length as the
# source's, one entry per original token: an entry may become "" or several tokens), or
# returns None when the file has no place for it. It returns a short description.

def _pick(rng: random.Random, src: Source, tokens: list[str], test) -> int | None:
    found = [i for i in src.code if tokens[i] and test(tokens[i])]
    return rng.choice(found) if found else None


def _where(src: Source, i: int) -> str:
    return f"line {''.join(src.tokens[:i]).count(chr(10)) + 1}"


def m_delete(rng, src, tokens):
    i = _pick(rng, src, tokens, lambda t: True)
    if i is None:
        return None
    old, tokens[i] = tokens[i], ""
    return f"{_where(src, i)}: deleted {old!r}"


def m_duplicate(rng, src, tokens):
    i = _pick(rng, src, tokens, lambda t: True)
    if i is None:
        return None
    tokens[i] = f"{tokens[i]} {tokens[i]}"
    return f"{_where(src, i)}: duplicated {src.tokens[i]!r}"


def m_swap(rng, src, tokens):
    i = _pick(rng, src, tokens, lambda t: True)
    later = [j for j in src.code if j > i] if i is not None else []
    if not later:
        return None
    j = later[0]
    tokens[i], tokens[j] = tokens[j], tokens[i]
    return f"{_where(src, i)}: swapped {tokens[j]!r} and {tokens[i]!r}"


def m_number(rng, src, tokens):
    i = _pick(rng, src, tokens, lambda t: bool(_NUMBER.match(t)))
    if i is None:
        return None
    new = rng.choice(NUMBERS)
    old, tokens[i] = tokens[i], new
    return f"{_where(src, i)}: number {old!r} -> {new!r}"


def m_operator(rng, src, tokens):
    i = _pick(rng, src, tokens, lambda t: t in _OPERATORS)
    if i is None:
        return None
    group = _OPERATORS[tokens[i]] if rng.random() < 0.9 else rng.choice(OPERATOR_GROUPS)
    new = rng.choice(group)
    old, tokens[i] = tokens[i], f" {new} "
    return f"{_where(src, i)}: operator {old!r} -> {new!r}"


def _names(src: Source, tokens: list[str]) -> list[int]:
    """Indices of the names of the file, except those after 'end' (which only make the
    parser's P110) and the class's own names after a class keyword."""
    out, prev = [], ""
    for i in src.code:
        t = tokens[i]
        if not t:
            continue
        if _IDENT.match(t) and t not in KEYWORDS and prev != "end" and prev not in _CLASS_WORDS:
            out.append(i)
        prev = t
    return out


def m_name(rng, src, tokens):
    found = _names(src, tokens)
    if not found:
        return None
    i = rng.choice(found)
    new = rng.choice(src.names)
    old, tokens[i] = tokens[i], new
    return f"{_where(src, i)}: name {old!r} -> {new!r}"


def m_keyword(rng, src, tokens):
    words = {w: g for g in KEYWORD_GROUPS for w in g if w}
    i = _pick(rng, src, tokens, lambda t: t in words)
    if i is None:
        return None
    new = rng.choice([w for w in words[tokens[i]] if w != tokens[i]])
    old, tokens[i] = tokens[i], new
    return f"{_where(src, i)}: word {old!r} -> {new!r}"


_BEFORE_OPERAND = frozenset(("=", ":=", "(", ",", "+", "-", "*", "/", "^", "<", ">", "<=", ">=",
                             "==", "<>", "and", "or", "not", "then", "else", "[", "{"))


def _operands(src: Source, tokens: list[str]) -> list[int]:
    """Indices of the numbers and simple names that stand as operands in expressions (a
    crude test: what comes before and after them), excluding modifier names (`start` in
    `x(start = 1)`), function names and the first part of dotted names."""
    code = [i for i in src.code if tokens[i]]
    out = []
    for k in range(1, len(code) - 1):
        t, before, after = tokens[code[k]], tokens[code[k - 1]], tokens[code[k + 1]]
        if (_NUMBER.match(t) or (_IDENT.match(t) and t not in KEYWORDS)) \
                and before in _BEFORE_OPERAND and after not in (".", "(", "=", "["):
            out.append(code[k])
    return out


def m_der(rng, src, tokens):
    found = [i for i in _operands(src, tokens) if _IDENT.match(tokens[i])]
    if not found:
        return None
    i = rng.choice(found)
    tokens[i] = f"der({tokens[i]})"
    return f"{_where(src, i)}: {src.tokens[i]!r} -> der({src.tokens[i]})"


def _nest(rng: random.Random, operand: str) -> tuple[str, str]:
    depth = rng.choice(DEPTHS)
    style = rng.randrange(5)
    if style == 0:
        return "abs(" * depth + operand + ")" * depth, f"{depth} nested abs("
    if style == 1:
        return "(" * depth + operand + ")" * depth, f"{depth} nested parentheses"
    if style == 2:
        return operand + " + 0" * depth, f"a sum of {depth} terms"
    if style == 3:
        cond = "if time > 1e300 then 0 else "
        return "(" + cond * depth + operand + ")", f"{depth} nested if-expressions"
    return "(" + "-(" * depth + operand + ")" * depth + ")", f"{depth} nested minus signs"


def m_nest(rng, src, tokens):
    found = _operands(src, tokens)
    if not found:
        return None
    i = rng.choice(found)
    tokens[i], what = _nest(rng, tokens[i])
    return f"{_where(src, i)}: {src.tokens[i]!r} wrapped in {what}"


def _class_heads(src: Source, tokens: list[str]) -> list[tuple[int, str]]:
    """(index of the last token of the header, class name) of each long class definition
    of the file: the header ends with the name or with the description string after it."""
    out, prev = [], ""
    code = [i for i in src.code if tokens[i]]
    for k, i in enumerate(code[:-2]):
        j, after = code[k + 1], code[k + 2]
        if tokens[i] in _CLASS_WORDS and prev != "end" and _IDENT.match(tokens[j]) \
                and tokens[j] not in KEYWORDS and tokens[after] not in ("=", "("):
            out.append((after if tokens[after].startswith('"') else j, tokens[j]))
        prev = tokens[i]
    return out


def m_self(rng, src, tokens):
    """A class that contains a component of its own type, or extends itself, or two
    classes of the file that extend or contain each other."""
    heads = _class_heads(src, tokens)
    if not heads:
        return None
    i, name = rng.choice(heads)
    other = rng.choice(heads)[1]
    kind = rng.randrange(4)
    element = (f" {name} self_;", f" extends {name};", f" extends {other};",
               f" {other} other_;")[kind]
    tokens[i] = tokens[i] + element
    return f"{_where(src, i)}: class {name} gets '{element.strip()}'"


def _statement(src: Source, tokens: list[str], rng: random.Random) -> tuple[int, int] | None:
    """The token range (start, end inclusive of ';') of a random statement or element."""
    semis = [i for i in src.code if tokens[i] == ";"]
    if len(semis) < 2:
        return None
    k = rng.randrange(1, len(semis))
    return semis[k - 1] + 1, semis[k]


def m_repeat_statement(rng, src, tokens):
    r = _statement(src, tokens, rng)
    if r is None:
        return None
    a, b = r
    tokens[b] = tokens[b] + "".join(tokens[a:b + 1])
    return f"{_where(src, a)}: statement repeated"


def m_drop_statement(rng, src, tokens):
    r = _statement(src, tokens, rng)
    if r is None:
        return None
    a, b = r
    for k in range(a, b + 1):
        tokens[k] = ""
    return f"{_where(src, a)}: statement dropped"


def m_insert(rng, src, tokens):
    i = _pick(rng, src, tokens, lambda t: True)
    if i is None:
        return None
    new = rng.choice(INSERTS + tuple(src.names[:50]))
    tokens[i] = f"{tokens[i]} {new}"
    return f"{_where(src, i)}: inserted {new!r}"


# (mutation, weight): the ones that keep the text parseable weigh more, since the parser
# has its own fuzz test (tests/syntax/test_fuzz.py)
MUTATIONS = (
    (m_delete, 1), (m_duplicate, 0.5), (m_swap, 0.5), (m_number, 4), (m_operator, 3),
    (m_name, 3), (m_keyword, 2), (m_der, 1), (m_nest, 1), (m_self, 1),
    (m_repeat_statement, 2), (m_drop_statement, 2), (m_insert, 0.5),
)


@dataclasses.dataclass(frozen=True)
class Mutant:
    index: int
    file: str
    target: str
    text: str
    what: tuple[str, ...]


def make_mutant(corpus: list[Source], seed: int, index: int) -> Mutant:
    """Mutant `index` of `seed`: a function of the two and of the corpus only."""
    rng = random.Random(f"pml-fuzz/{seed}/{index}")
    src = rng.choice(corpus)
    tokens = list(src.tokens)
    ops, weights = zip(*MUTATIONS)
    what = []
    for _ in range(rng.choice((1, 1, 1, 2, 2, 3))):
        done = rng.choices(ops, weights)[0](rng, src, tokens)
        if done is not None:
            what.append(done)
    return Mutant(index, src.path, rng.choice(src.targets), "".join(tokens), tuple(what))


# --------------------------------------------------------------------------- one run

@dataclasses.dataclass(frozen=True)
class Outcome:
    kind: str                 # ok | pml | internal | timeout | crash
    code: str = ""            # the PmlError's code, or the internal error's key
    message: str = ""
    detail: str = ""          # the traceback of an internal error
    seconds: float = 0.0


def _innermost_pml_frame(tb) -> str:
    frames = [f for f in traceback.extract_tb(tb) if f.filename.startswith(str(SRC))]
    if not frames:
        return "(no pml frame)"
    f = frames[-1]
    return f"{Path(f.filename).relative_to(SRC)}:{f.lineno} in {f.name}"


def run_mutant(text: str, target: str, stop_time: float) -> Outcome:
    """Compile `target` with `text` in front of the library and simulate it briefly."""
    import pymodelica_lite as pml

    t0 = time.perf_counter()
    try:
        model = pml.compile(target, source=text)
        model.simulate(stop_time=stop_time, intervals=20)
    except pml.PmlError as e:
        try:
            e.render()
            return Outcome("pml", e.diagnostics[0].code, str(e)[:300],
                           seconds=time.perf_counter() - t0)
        except Exception as r:  # rendering a diagnostic must not fail either
            e = r
            tb = r.__traceback__
        return _internal(e, tb, t0)
    except Exception as e:  # noqa: BLE001 - the point: anything that is not a PmlError
        return _internal(e, e.__traceback__, t0)
    return Outcome("ok", seconds=time.perf_counter() - t0)


def _internal(e: BaseException, tb, t0: float) -> Outcome:
    key = f"{type(e).__name__} at {_innermost_pml_frame(tb)}"
    detail = "".join(traceback.format_exception(type(e), e, tb))
    if len(detail) > 20_000:  # a RecursionError's traceback
        detail = detail[:8_000] + "\n[...]\n" + detail[-8_000:]
    return Outcome("internal", key, f"{type(e).__name__}: {e}"[:300], detail,
                   time.perf_counter() - t0)


# --------------------------------------------------------------------------- workers

def _worker(conn, stop_time: float) -> None:
    import resource
    import warnings

    resource.setrlimit(resource.RLIMIT_AS, (_MEMORY_LIMIT, _MEMORY_LIMIT))
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)  # CasADi and SUNDIALS print to the C streams
    os.dup2(devnull, 2)
    warnings.simplefilter("ignore")
    while True:
        job = conn.recv()
        if job is None:
            return
        index, text, target = job
        conn.send((index, run_mutant(text, target, stop_time)))


class _Worker:
    def __init__(self, ctx, stop_time: float) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker, args=(child, stop_time), daemon=True)
        self.proc.start()
        child.close()
        self.job: int | None = None
        self.started = 0.0
        self.done = 0

    def send(self, mutant: Mutant) -> None:
        self.job, self.started = mutant.index, time.perf_counter()
        self.conn.send((mutant.index, mutant.text, mutant.target))

    def kill(self) -> None:
        self.proc.kill()
        self.proc.join()
        self.conn.close()

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except OSError:
            pass
        self.proc.join(5)
        if self.proc.is_alive():
            self.kill()


def run_all(mutants, jobs: int, timeout: float, stop_time: float, progress=None):
    """Run the mutants (an iterable) on `jobs` worker processes; yield (mutant, Outcome)
    in the order they finish."""
    ctx = multiprocessing.get_context("fork")
    todo = iter(mutants)
    workers = [_Worker(ctx, stop_time) for _ in range(jobs)]
    pending: dict[int, Mutant] = {}
    try:
        for w in workers:
            _feed(w, todo, pending)
        while any(w.job is not None for w in workers):
            ready = wait([w.conn for w in workers if w.job is not None], timeout=0.2)
            for k, w in enumerate(workers):
                outcome = _collect(w, w.conn in ready, timeout)
                if outcome is None:
                    continue
                yield pending.pop(w.job), outcome
                w.job = None
                w.done += 1
                if outcome.kind in ("timeout", "crash") or w.done >= _JOBS_PER_WORKER:
                    w.stop()  # a killed or dead worker: stop only reaps it
                    w = workers[k] = _Worker(ctx, stop_time)
                _feed(w, todo, pending)
    finally:
        for w in workers:
            w.kill() if w.job is not None else w.stop()


def _feed(w: _Worker, todo, pending: dict) -> None:
    m = next(todo, None)
    if m is not None:
        pending[m.index] = m
        w.send(m)


def _collect(w: _Worker, ready: bool, timeout: float) -> Outcome | None:
    """The outcome of `w`'s job if there is one now (an answer, a death or a timeout)."""
    if w.job is None:
        return None
    elapsed = time.perf_counter() - w.started
    if ready:
        try:
            _, outcome = w.conn.recv()
            return outcome
        except (EOFError, OSError):
            w.proc.join()
            return Outcome("crash", f"worker died (exit code {w.proc.exitcode})",
                           seconds=elapsed)
    if elapsed > timeout:
        w.kill()
        return Outcome("timeout", seconds=elapsed)
    return None


# --------------------------------------------------------------------------- report

@dataclasses.dataclass
class Report:
    seed: int
    count: int = 0
    seconds: float = 0.0
    kinds: collections.Counter = dataclasses.field(default_factory=collections.Counter)
    codes: collections.Counter = dataclasses.field(default_factory=collections.Counter)
    internal: dict = dataclasses.field(default_factory=dict)  # key -> [count, first mutant]
    timeouts: list = dataclasses.field(default_factory=list)  # mutants
    crashes: list = dataclasses.field(default_factory=list)
    slow: list = dataclasses.field(default_factory=list)      # (mutant, seconds)

    def add(self, m: Mutant, o: Outcome) -> None:
        self.count += 1
        self.kinds[o.kind] += 1
        if o.kind == "pml":
            self.codes[o.code] += 1
        elif o.kind == "internal":
            entry = self.internal.setdefault(o.code, [0, m, o])
            entry[0] += 1
        elif o.kind == "timeout":
            self.timeouts.append(m)
        elif o.kind == "crash":
            self.crashes.append((m, o))

    def summary(self) -> dict:
        return {"seed": self.seed, "mutants": self.count, "seconds": round(self.seconds, 1),
                "per_second": round(self.count / self.seconds, 2) if self.seconds else None,
                "outcomes": dict(sorted(self.kinds.items())),
                "pml_codes": dict(sorted(self.codes.items())),
                "internal": {k: v[0] for k, v in sorted(self.internal.items())},
                "timeouts": [m.index for m in self.timeouts],
                "crashes": [m.index for m, _ in self.crashes]}


def write_reproducers(report: Report, seed: int, out: Path) -> dict[str, Path]:
    """One reproducer (`.mo`, the mutant's exact text, and `.txt`, how to run it and what
    happened) per distinct internal error, timeout and crash; their paths by internal error
    key, `timeout-<index>` and `crash-<index>`."""
    out.mkdir(parents=True, exist_ok=True)
    written = {}
    cases = [(key, f"internal-{k:02d}-{key.split()[0]}", m, o)
             for k, (key, (_, m, o)) in enumerate(sorted(report.internal.items()), 1)]
    cases += [(f"timeout-{m.index}",) * 2 + (m, Outcome("timeout")) for m in report.timeouts]
    cases += [(f"crash-{m.index}",) * 2 + (m, o) for m, o in report.crashes]
    for key, stem, m, o in cases:
        mo = out / f"{stem}.mo"
        mo.write_text(m.text, encoding="utf-8")
        mo.with_suffix(".txt").write_text(
            f"model: {m.target}\nmutant: seed {seed}, index {m.index}, of {m.file}\n"
            f"mutations: {'; '.join(m.what)}\noutcome: {o.kind} {o.code}\n"
            f"replay: python benchmarks/fuzz_mutants.py --replay {mo}\n"
            f"   or: pml simulate {m.target} --file {mo} --stop-time 0.2\n\n{o.detail}",
            encoding="utf-8")
        written[key] = mo
    return written


def print_report(report: Report, written: dict[str, Path], jobs: int) -> None:
    n = report.count or 1
    print(f"\n{report.count} mutants (seed {report.seed}) in {report.seconds:.0f} s on {jobs} "
          f"workers: {report.count / max(report.seconds, 1e-9):.2f} mutants/s")
    print(f"\n{'outcome':<16}{'count':>7}{'%':>8}")
    for kind in ("ok", "pml", "internal", "timeout", "crash"):
        label = "PmlError" if kind == "pml" else kind
        print(f"{label:<16}{report.kinds[kind]:>7}{100 * report.kinds[kind] / n:>7.1f}%")
    print("\nPmlError by code: " + ", ".join(f"{c} {k}" for c, k in sorted(report.codes.items())))
    print(f"\ndistinct internal errors: {len(report.internal)}")
    for key, (count, m, o) in sorted(report.internal.items(), key=lambda kv: -kv[1][0]):
        print(f"  {count:>5}  {key}\n         {o.message[:160]}\n         "
              f"reproducer: {written.get(key, '')}")
    for m in report.timeouts:
        print(f"  timeout: mutant {m.index} of {m.file} ({m.target}): "
              f"{written.get(f'timeout-{m.index}')}")
    for m, o in report.crashes:
        print(f"  crash: mutant {m.index} of {m.file}: {o.code}: {written.get(f'crash-{m.index}')}")
    if report.slow:
        print("  slow only under load (finished when run again alone): " +
              ", ".join(f"{m.index} ({s:.1f} s)" for m, s in report.slow))


# --------------------------------------------------------------------------- driver

def fuzz(count: int, seed: int = 1, jobs: int = 2, timeout: float = 20.0,
         stop_time: float = 0.2, first: int = 0, pattern: str | None = None,
         progress: bool = False) -> Report:
    """Make and run mutants `first` .. `first + count - 1` of `seed`; the `Report`."""
    import pymodelica_lite  # noqa: F401 - imported before forking: workers start warm
    import casadi  # noqa: F401

    corpus = load_corpus(pattern)
    report = Report(seed)
    t0 = time.perf_counter()
    mutants = (make_mutant(corpus, seed, i) for i in range(first, first + count))
    for m, o in run_all(mutants, jobs, timeout, stop_time):
        report.add(m, o)
        if progress and report.count % 100 == 0:
            k = report.kinds
            print(f"  {report.count}/{count}  {time.perf_counter() - t0:.0f} s  ok {k['ok']} "
                  f"pml {k['pml']} internal {k['internal']} timeout {k['timeout']}",
                  flush=True)
    report.seconds = time.perf_counter() - t0
    _recheck_timeouts(report, timeout, stop_time)
    return report


def _recheck_timeouts(report: Report, timeout: float, stop_time: float) -> None:
    """Run each timeout again, alone: one that finishes was slowed down by the load."""
    again = list(report.timeouts)
    report.timeouts = []
    report.kinds["timeout"] -= len(again)
    report.count -= len(again)
    for m, o in run_all(again, 1, timeout, stop_time):
        report.add(m, o)
        if o.kind != "timeout":
            report.slow.append((m, o.seconds))


def replay(mo: Path) -> int:
    """Run one reproducer in this process, with the traceback of any error."""
    import pymodelica_lite as pml

    meta = mo.with_suffix(".txt").read_text(encoding="utf-8")
    target = re.search(r"^model: (\S+)", meta, re.M).group(1)
    print(f"compiling {target} with {mo} in front of the library")
    t0 = time.perf_counter()
    try:
        model = pml.compile(target, source=mo.read_text(encoding="utf-8"))
        res = model.simulate(stop_time=0.2, intervals=20)
    except pml.PmlError as e:
        print(e.render())
        print(f"PmlError after {time.perf_counter() - t0:.2f} s: fine")
        return 0
    print(f"ok after {time.perf_counter() - t0:.2f} s: {len(res.time)} points")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=10_000, help="number of mutants")
    ap.add_argument("--first", type=int, default=0, help="index of the first mutant")
    ap.add_argument("--seed", type=int, default=1, help="seed of the mutations")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes")
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds per mutant")
    ap.add_argument("--stop-time", type=float, default=0.2, help="simulated seconds")
    ap.add_argument("--files", help="only the corpus files whose path matches this regex")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help="directory of reproducers")
    ap.add_argument("--json", type=Path, help="write the summary as JSON here")
    ap.add_argument("--replay", type=Path, help="run one reproducer (.mo) and show its error")
    args = ap.parse_args(argv)
    if args.replay:
        return replay(args.replay)
    report = fuzz(args.count, args.seed, args.jobs, args.timeout, args.stop_time, args.first,
                  args.files, progress=True)
    written = write_reproducers(report, args.seed, args.out)
    print_report(report, written, args.jobs)
    if args.json:
        args.json.write_text(json.dumps(report.summary(), indent=1), encoding="utf-8")
    return 1 if report.internal or report.timeouts or report.crashes else 0


if __name__ == "__main__":
    sys.exit(main())
