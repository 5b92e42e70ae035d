"""What a sweep explores: its parameters (values or ranges), redeclarations, design and
outputs, from Python arguments or from a TOML study file; and the table of its points.

Consumes plain values (dicts, lists, numbers, strings; the tables of a TOML file read with
`tomllib`); produces a frozen `Study` and, given the types of the model's parameters, the
points (`make_points`: a pandas DataFrame, one row per point, indexed by `point`).

Designs: `grid` (full factorial: every combination of the values; a range needs `steps`,
an Integer range without them takes every whole number in it), `lhs` (Latin hypercube)
and `sobol` (scrambled Sobol' sequence) from `scipy.stats.qmc` with `samples` and `seed`
(a range is sampled uniformly, or in log scale with `log = true`; an Integer range gives
whole numbers, each equally likely; a list of values is a choice among them), and
`points` (the rows of a CSV file or a DataFrame: its columns are the parameters; a column
of text is a redeclaration).
"""

from __future__ import annotations

import math
import numbers
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .diagnostics import Span
from .errors import SweepError
from .sweep_expr import Expression, parse_expression

__all__ = ["Dimension", "Study", "make_study", "load_study", "make_points", "DESIGNS"]

DESIGNS = ("grid", "lhs", "sobol", "points")
_SIMULATE_KEYS = ("start_time", "stop_time", "tolerance", "intervals", "interval")


@dataclass(frozen=True, slots=True, kw_only=True)
class Dimension:
    """One swept parameter (or, with `redeclare`, one replaceable component): a list of
    `values`, or a range [`low`, `high`] (with `steps` for a grid, `log` for log scale)."""

    name: str
    values: tuple = ()
    low: float | None = None
    high: float | None = None
    steps: int | None = None
    log: bool = False
    redeclare: bool = False

    @property
    def is_range(self) -> bool:
        return self.low is not None


@dataclass(frozen=True, slots=True, kw_only=True)
class Study:
    """A sweep as described: the model, what varies, the design and the outputs."""

    model: str
    file: str | None = None
    path: tuple[str, ...] = ()
    redeclare: Mapping[str, str] = field(default_factory=dict)  # fixed, for every point
    dimensions: tuple[Dimension, ...] = ()
    design: str = "grid"
    samples: int | None = None
    seed: int | None = 0
    points: object = None  # a DataFrame or a CSV path (design "points")
    outputs: tuple[Expression, ...] = ()
    simulate: Mapping[str, float] = field(default_factory=dict)
    source: str | None = None  # the study file, for messages

    def describe(self) -> dict:
        """What identifies the study's points (for a result file to resume): its model,
        dimensions, design and outputs, as plain values."""
        return {"model": self.model, "redeclare": dict(sorted(self.redeclare.items())),
                "dimensions": [d.name for d in self.dimensions], "design": self.design,
                "samples": self.samples, "seed": self.seed,
                "outputs": {e.label: e.text for e in self.outputs},
                "simulate": dict(sorted(self.simulate.items()))}


# ----------------------------------------------------------------------- building
def _error(message: str, *, hint: str | None = None, where: Span | None = None):
    return SweepError("R730", message, where, hint=hint)


def _is_number(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _dimension(name: str, spec, redeclare: bool, where) -> Dimension:
    """A `Dimension` from the user's spec: a list of values, a table/dict with min and max
    (steps, log) or with values, or one value."""
    what = f"redeclare '{name}'" if redeclare else f"parameter '{name}'"
    if not isinstance(name, str) or not name:
        raise _error(f"a swept name must be a non-empty string, got {name!r}")
    if isinstance(spec, np.ndarray):
        spec = spec.tolist()
    if isinstance(spec, range):
        spec = list(spec)
    if isinstance(spec, Mapping):
        unknown = sorted(set(spec) - {"min", "max", "steps", "log", "values"})
        if unknown:
            raise _error(f"{what}: unknown key '{unknown[0]}'", where=where(name),
                         hint="a range is {min = ..., max = ...} with optional steps (for a "
                              "grid) and log = true; or give values = [...]")
        if "values" in spec:
            if set(spec) != {"values"}:
                raise _error(f"{what}: give either values or a range (min, max)",
                             where=where(name))
            return _dimension(name, list(spec["values"]), redeclare, where)
        if redeclare:
            raise _error(f"{what}: a redeclaration takes a list of class names, not a range",
                         where=where(name))
        if "min" not in spec or "max" not in spec:
            raise _error(f"{what}: a range needs both min and max", where=where(name))
        low, high = spec["min"], spec["max"]
        if not (_is_number(low) and _is_number(high)) or not (
                math.isfinite(low) and math.isfinite(high)) or not low < high:
            raise _error(f"{what}: a range needs finite numbers with min < max, got min = "
                         f"{low!r}, max = {high!r}", where=where(name))
        steps = spec.get("steps")
        if steps is not None and (isinstance(steps, bool) or not isinstance(steps, int)
                                  or steps < 2):
            raise _error(f"{what}: steps is a whole number of at least 2, got {steps!r}",
                         where=where(name))
        log = spec.get("log", False)
        if not isinstance(log, bool):
            raise _error(f"{what}: log is true or false, got {log!r}", where=where(name))
        if log and low <= 0:
            raise _error(f"{what}: a log-scale range needs min > 0, got {low!r}",
                         where=where(name))
        return Dimension(name=name, low=float(low), high=float(high), steps=steps, log=log)
    values = list(spec) if isinstance(spec, (list, tuple)) else [spec]
    if not values:
        raise _error(f"{what}: the list of values is empty", where=where(name))
    for v in values:
        if redeclare:
            if not isinstance(v, str):
                raise _error(f"{what}: expected class names, got {v!r}", where=where(name))
        elif not (_is_number(v) or isinstance(v, (bool, np.bool_))):
            raise _error(f"{what}: expected numbers or true/false, got {v!r}",
                         where=where(name),
                         hint="to swap a component, list class names under redeclare")
    if len(set(values)) != len(values):
        raise _error(f"{what}: a value is listed twice", where=where(name))
    return Dimension(name=name, values=tuple(v.item() if isinstance(v, np.generic) else v
                                             for v in values), redeclare=redeclare)


def make_study(model: str, parameters: Mapping | None = None, outputs=None, *,
               redeclare: Mapping | None = None, design: str | None = None,
               samples: int | None = None, seed: int | None = 0, points=None,
               file: str | os.PathLike | None = None, path=(), simulate: Mapping | None = None,
               source: str | None = None, where=None) -> Study:
    """A checked `Study` (see `sweep` for the arguments). `redeclare` values that are
    lists are swept; a single class name is fixed for every point. `where(name)` gives
    the span of a name in a study file (for messages)."""
    where = where or (lambda name: None)
    if not isinstance(model, str) or not (model or file):
        raise _error("give the model to sweep (its name, or a file with `file`)")
    dims: list[Dimension] = []
    fixed: dict[str, str] = {}
    for name, spec in (redeclare or {}).items():
        if isinstance(spec, str):
            fixed[name] = spec
        else:
            dims.append(_dimension(name, spec, True, where))
    for name, spec in (parameters or {}).items():
        dims.append(_dimension(name, spec, False, where))
    if design is None:
        design = "points" if points is not None else "grid"
    if design not in DESIGNS:
        raise _error(f"unknown design '{design}'", where=where("design"),
                     hint="the designs are: " + ", ".join(DESIGNS))
    if design == "points":
        if points is None:
            raise _error("the design 'points' needs the points (a CSV file or a DataFrame)")
        if dims and any(not d.redeclare for d in dims):
            raise _error("with a CSV of points, the parameters are its columns: give no "
                         "parameters besides it")
    elif points is not None:
        raise _error(f"points are given, but the design is '{design}'",
                     hint="use design = \"points\" (the default when points are given)")
    if design in ("lhs", "sobol"):
        if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
            raise _error(f"the design '{design}' needs samples, a whole number of at least 1"
                         f"{'' if samples is None else f', got {samples!r}'}",
                         where=where("samples"))
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)):
            raise _error(f"seed is a whole number, got {seed!r}", where=where("seed"))
    elif design == "grid":
        if not dims:
            raise _error("nothing to sweep: give parameters with values or ranges",
                         hint="for example parameters={'k': [1, 2, 3]}")
    outs = _outputs(outputs)
    sim = dict(simulate or {})
    for k in sim:
        if k not in _SIMULATE_KEYS:
            raise _error(f"unknown simulation setting '{k}'", where=where(k),
                         hint="the settings are: " + ", ".join(_SIMULATE_KEYS))
    names = [d.name for d in dims]
    if len(set(names)) != len(names):
        raise _error("a parameter is swept twice: " + ", ".join(
            sorted({n for n in names if names.count(n) > 1})))
    return Study(model=model, file=str(file) if file is not None else None,
                 path=tuple(str(p) for p in ([path] if isinstance(path, (str, os.PathLike))
                                             else path)),
                 redeclare=fixed, dimensions=tuple(dims), design=design,
                 samples=samples if design in ("lhs", "sobol") else None,
                 seed=seed if design in ("lhs", "sobol") else None, points=points,
                 outputs=outs, simulate=sim, source=source)


def _outputs(outputs) -> tuple[Expression, ...]:
    """The outputs as parsed expressions: a dict label -> expression, or a list of
    names/expressions (each its own label)."""
    if outputs is None or (not isinstance(outputs, str) and len(outputs) == 0):
        raise _error("give the outputs to keep, e.g. {'v': 'final(velocity_m_s)'}",
                     hint="an output is a variable name (its final value) or an expression "
                          "such as mean(x, stop - 5, stop)")
    if isinstance(outputs, str):
        outputs = [outputs]
    items = outputs.items() if isinstance(outputs, Mapping) else ((o, o) for o in outputs)
    out = []
    for label, text in items:
        if not isinstance(label, str) or not label:
            raise _error(f"an output's name must be a non-empty string, got {label!r}")
        out.append(parse_expression(label, text))
    return tuple(out)


# ----------------------------------------------------------------------- TOML files
_TOP_KEYS = ("model", "file", "path", "design", "parameters", "redeclare", "outputs",
             "simulate", "run", "plot")
_DESIGN_KEYS = ("kind", "samples", "seed", "points")


def load_study(path: str | os.PathLike) -> tuple[Study, dict, dict]:
    """(the study, the [run] settings, the [plot] settings) of a TOML study file; paths in
    it are relative to the file's directory."""
    import tomllib

    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as e:
        raise _error(f"cannot read the study file '{p}': {e.strerror or e}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        m = re.search(r"at line (\d+), column (\d+)", str(e))
        if m:
            span = Span.point(str(p), int(m.group(1)), int(m.group(2)))
        else:  # "(at end of document)": the last line
            lines = text.splitlines() or [""]
            span = Span.point(str(p), len(lines), len(lines[-1]) + 1)
        raise _error(f"the study file is not valid TOML: {e}", where=span) from None
    base = p.resolve().parent

    def where(key: str) -> Span | None:
        return _key_span(str(p), text, key)

    for k in data:
        if k not in _TOP_KEYS:
            raise _error(f"unknown key '{k}' in the study file", where=where(k),
                         hint="the keys are: " + ", ".join(_TOP_KEYS))
    design = data.get("design", {})
    if isinstance(design, str):
        design = {"kind": design}
    for k in design:
        if k not in _DESIGN_KEYS:
            raise _error(f"unknown key '{k}' in [design]", where=where(k),
                         hint="the keys are: " + ", ".join(_DESIGN_KEYS))

    def local(value):
        return str(base / value) if isinstance(value, str) else value

    dirs = data.get("path", [])
    dirs = [dirs] if isinstance(dirs, str) else list(dirs)
    study = make_study(
        data.get("model", ""), data.get("parameters", {}), data.get("outputs"),
        redeclare=data.get("redeclare"), design=design.get("kind"),
        samples=design.get("samples"), seed=design.get("seed", 0),
        points=local(design.get("points")), file=local(data.get("file")),
        path=[local(d) for d in dirs], simulate=data.get("simulate"), source=str(p),
        where=where)
    run = dict(data.get("run", {}))
    if "output" in run:
        run["output"] = local(run["output"])
    plot = dict(data.get("plot", {}))
    if "file" in plot:
        plot["file"] = local(plot["file"])
    return study, run, plot


def _key_span(file: str, text: str, key: str) -> Span | None:
    """The span of `key` where the study file assigns it (the first such line)."""
    rx = re.compile(r'^\s*(?:"' + re.escape(key) + r'"|' + re.escape(key) + r")\s*=")
    for n, line in enumerate(text.splitlines(), 1):
        if rx.match(line):
            quoted = line.lstrip().startswith('"')
            col = len(line) - len(line.lstrip()) + 1
            return Span(file, n, col, n, col + len(key) + (2 if quoted else 0))
    return None


# ----------------------------------------------------------------------- the points
def make_points(study: Study, kinds: Mapping[str, str]):
    """The points of `study` as a DataFrame indexed by `point` (0, 1, ...), one column per
    dimension; `kinds` maps parameter names to 'real', 'integer' or 'boolean' (from the
    model), which shapes how ranges are sampled and the columns' types."""
    import pandas as pd

    if study.design == "points":
        table = _read_points(study)
    elif study.design == "grid":
        table = _grid(study, kinds)
    else:
        table = _sampled(study, kinds)
    for d in study.dimensions:
        if d.redeclare or d.name not in table:
            continue
        if kinds.get(d.name) == "boolean" and d.is_range:
            raise _error(f"parameter '{d.name}' is a Boolean: list its values (true, false), "
                         f"not a range")
    table = pd.DataFrame(table)
    for name in table.columns:
        kind = kinds.get(name)
        if kind == "integer":
            col = table[name].astype(float)
            if not np.all(np.isfinite(col)) or not np.all(col == np.round(col)):
                raise _error(f"parameter '{name}' is an Integer: its values must be whole "
                             f"numbers")
            table[name] = col.astype("int64")
        elif kind == "real":
            table[name] = table[name].astype(float)
    table.index = pd.RangeIndex(len(table), name="point")
    return table


def _values_of(d: Dimension, kind: str | None) -> list:
    """A dimension's grid values."""
    if not d.is_range:
        return list(d.values)
    if d.steps is None:
        if kind == "integer":
            lo, hi = math.ceil(d.low), math.floor(d.high)
            return list(range(lo, hi + 1))
        raise _error(f"parameter '{d.name}': a range in a grid needs steps (how many values "
                     f"from min to max)", hint="or use design lhs or sobol with samples")
    grid = (np.geomspace if d.log else np.linspace)(d.low, d.high, d.steps)
    return [int(round(v)) for v in grid] if kind == "integer" else [float(v) for v in grid]


def _grid(study: Study, kinds) -> dict:
    import itertools

    axes = [_values_of(d, kinds.get(d.name)) for d in study.dimensions]
    combos = list(itertools.product(*axes))
    return {d.name: [c[k] for c in combos] for k, d in enumerate(study.dimensions)}


def _sampled(study: Study, kinds) -> dict:
    import inspect

    from scipy.stats import qmc

    dims = study.dimensions
    if not dims:
        raise _error(f"nothing to sample: the design '{study.design}' needs parameters "
                     f"with ranges or values")
    engine = qmc.LatinHypercube if study.design == "lhs" else qmc.Sobol
    # scipy 1.15 renamed the generator's argument `seed` to `rng`
    key = "rng" if "rng" in inspect.signature(engine).parameters else "seed"
    u = engine(len(dims), **{key: study.seed}).random(study.samples)
    out = {}
    for k, d in enumerate(dims):
        col = u[:, k]
        kind = kinds.get(d.name)
        if not d.is_range:
            idx = np.minimum((col * len(d.values)).astype(int), len(d.values) - 1)
            out[d.name] = [d.values[i] for i in idx]
        elif kind == "integer":
            lo, hi = math.ceil(d.low), math.floor(d.high)
            if hi < lo:
                raise _error(f"parameter '{d.name}' is an Integer and [{d.low:g}, {d.high:g}] "
                             f"holds no whole number")
            out[d.name] = [int(v) for v in np.minimum(lo + (col * (hi - lo + 1)).astype(int),
                                                       hi)]
        elif d.log:
            out[d.name] = list(np.exp(np.log(d.low) + col * (np.log(d.high) - np.log(d.low))))
        else:
            out[d.name] = list(d.low + col * (d.high - d.low))
    return out


def _read_points(study: Study) -> dict:
    import pandas as pd

    pts = study.points
    if isinstance(pts, (str, os.PathLike)):
        try:
            pts = pd.read_csv(pts)
        except (OSError, ValueError) as e:
            raise _error(f"cannot read the points '{pts}': {e}") from None
    if not isinstance(pts, pd.DataFrame):
        try:
            pts = pd.DataFrame(pts)
        except (TypeError, ValueError) as e:
            raise _error(f"points: expected a CSV file, a DataFrame or a list of dicts: {e}") \
                from None
    if pts.empty:
        raise _error("the points table is empty")
    pts = pts.reset_index(drop=True)
    swept = {d.name for d in study.dimensions}
    out = {}
    for name in pts.columns:
        col = pts[name]
        if col.isna().any():
            raise _error(f"points: the column '{name}' has empty cells (row "
                         f"{int(col.isna().to_numpy().argmax()) + 1})")
        out[str(name)] = col.tolist()
    for d in study.dimensions:  # redeclarations swept beside the CSV: every combination
        if d.name in out:
            raise _error(f"'{d.name}' is both a column of the points and swept")
    if swept:
        import itertools

        n = len(pts)
        combos = list(itertools.product(*(d.values for d in study.dimensions)))
        out = {k: [v for v in vals for _ in combos] for k, vals in out.items()}
        for k, d in enumerate(study.dimensions):
            out[d.name] = [c[k] for _ in range(n) for c in combos]
    return out
