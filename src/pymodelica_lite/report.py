"""Tables of model outputs: the summary of `pml simulate` and the comparison of
`pml compare` (values at one time, beside the published values of each model's
`__pml_reference` annotation, with their relative difference).

Consumes flat models (`flat.ir.FlatModel`: the top-level outputs, their descriptions and
references) and their results (`backend.results.SimResult`, used through `time`, `[]`,
`names`, `units`, `descriptions`); produces `Comparison` values and their text, JSON and
CSV forms. Nothing here simulates: the command line and the API run the models.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .backend.results import save_figure  # results.py imports no CasADi
from .flat import ir as F

__all__ = ["top_outputs", "value_at", "intervals_through", "Comparison", "Column", "compare",
           "summary_rows", "format_summary", "format_table", "format_json", "format_csv",
           "headline", "plot_histories"]


def top_outputs(flat: F.FlatModel) -> list[str]:
    """The model's top-level outputs (`output Real v = ...` in the simulated class or its
    bases), in declaration order."""
    return [v.name for v in flat.variables if v.causality is F.Causality.OUTPUT]


def value_at(res, name: str, t: float) -> float:
    """The value of `name` at time `t`: at an output point (within 1e-9 of the interval),
    that point's value (after an event there: the value right after it), else linear
    interpolation between the two points around `t`."""
    time = res.time
    y = res[name]
    span = max(abs(time[-1] - time[0]), 1e-300)
    i = int(np.searchsorted(time, t, side="right")) - 1  # the last point at or before t
    if i >= 0 and abs(time[i] - t) <= 1e-9 * span:
        return float(y[i])
    if i + 1 < len(time) and abs(time[i + 1] - t) <= 1e-9 * span:
        return float(y[i + 1])
    if t < time[0] or t > time[-1]:
        raise ValueError(f"t = {t:g} is outside the results ({time[0]:g} .. {time[-1]:g})")
    return float(np.interp(t, time[i:i + 2], y[i:i + 2]))


def intervals_through(t0: float, t1: float, at: float, n: int) -> int:
    """A number of output intervals, from n up to 2n, whose grid on (t0, t1) has a point
    at `at` (so that the value there is computed, not interpolated); n when none has."""
    if not t0 < at < t1:
        return n
    frac = (at - t0) / (t1 - t0)
    for m in range(n, 2 * n + 1):
        k = frac * m
        if abs(k - round(k)) <= 1e-9 * m:
            return m
    return n


@dataclass(frozen=True, slots=True)
class Column:
    """One model of a comparison: its values at the time, its references (name -> value)
    and their source."""

    model: str
    at: float
    values: dict[str, float]
    references: dict[str, float]
    source: str = ""


@dataclass(frozen=True, slots=True)
class Comparison:
    """Rows (variable names, with their units and descriptions) by columns (models)."""

    names: tuple[str, ...]
    units: dict[str, str]
    descriptions: dict[str, str]
    columns: tuple[Column, ...]


def compare(flats: Sequence[F.FlatModel], results: Sequence, names: Sequence[str],
            at: Sequence[float]) -> Comparison:
    """The comparison of the models' `names` at the times `at` (one per model); a name a
    model lacks is left out of its column. ValueError when a time is outside a model's
    results (naming the model)."""
    columns = []
    units: dict[str, str] = {}
    descriptions: dict[str, str] = {}
    for flat, res, t in zip(flats, results, at, strict=True):
        try:
            values = {n: value_at(res, n, t) for n in names if n in res}
        except ValueError as e:  # a run that ended early (terminate())
            raise ValueError(f"{flat.name}: {e}") from None
        for n in names:
            if n in res and res.units.get(n):
                units.setdefault(n, res.units[n])
            if n in res and res.descriptions.get(n):
                descriptions.setdefault(n, res.descriptions[n])
        ref = flat.reference
        refs = dict(ref.values) if ref is not None else {}
        columns.append(Column(flat.name, t, values, refs, ref.source if ref else ""))
    return Comparison(tuple(names), units, descriptions, tuple(columns))


def relative_difference(value: float, reference: float) -> float | None:
    """(value - reference) / |reference|; None for a zero reference."""
    if reference == 0 or not math.isfinite(reference):
        return None
    return (value - reference) / abs(reference)


def _short_names(models: Sequence[str]) -> list[str]:
    """Each model by its last name part, or by its full name where the last parts clash."""
    last = [m.rsplit(".", 1)[-1] for m in models]
    return [s if last.count(s) == 1 else m for s, m in zip(last, models)]


def _number(x: float | None) -> str:
    return "" if x is None else f"{x:.6g}"


def _percent(x: float | None) -> str:
    return "" if x is None else f"{100 * x:+.1f} %"


def _table(header: list[str], rows: list[list[str]], numeric_from: int) -> list[str]:
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    out = []
    for r in [header, *rows]:
        cells = [c.ljust(w) if i < numeric_from else c.rjust(w)
                 for i, (c, w) in enumerate(zip(r, widths))]
        out.append("  ".join(cells).rstrip())
    return out


def format_table(c: Comparison) -> str:
    """The comparison as a text table: one row per variable, per model its value and,
    where it has a reference, the reference and the relative difference."""
    short = _short_names([col.model for col in c.columns])
    with_refs = [any(n in col.references for n in c.names) for col in c.columns]
    header = ["variable", "unit"]
    for name, refs in zip(short, with_refs):
        header += [name, "reference", "difference"] if refs else [name]
    rows = []
    for n in c.names:
        row = [n, c.units.get(n, "")]
        for col, refs in zip(c.columns, with_refs):
            v = col.values.get(n)
            row.append(_number(v) if v is not None else "-")
            if refs:
                r = col.references.get(n)
                row += [_number(r), _percent(relative_difference(v, r))
                        if v is not None and r is not None else ""]
        rows.append(row)
    times = {col.at for col in c.columns}
    when = (f"at t = {times.pop():g} s" if len(times) == 1 else
            "at t = " + ", ".join(f"{col.at:g} s" for col in c.columns))
    lines = [f"{' vs '.join(short)} {when}", *_table(header, rows, 2)]
    sources = [f"{s}: {col.source}" for s, col, refs in zip(short, c.columns, with_refs)
               if refs and col.source]
    if sources:
        lines.append("references: " + "; ".join(sources))
    return "\n".join(lines) + "\n"


def format_json(c: Comparison) -> str:
    """`{"<model>": {"<variable>": value, ...}, ...}` (non-finite values as null)."""
    data = {col.model: {n: (col.values[n] if math.isfinite(col.values[n]) else None)
                        for n in c.names if n in col.values} for col in c.columns}
    return json.dumps(data, indent=2) + "\n"


def format_csv(c: Comparison) -> str:
    """One row per variable: its unit, then per model the value, the reference and the
    relative difference (empty where there is none)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    header = ["variable", "unit"]
    for col in c.columns:
        header += [col.model, f"{col.model} reference", f"{col.model} relative difference"]
    w.writerow(header)
    for n in c.names:
        row = [n, c.units.get(n, "")]
        for col in c.columns:
            v, r = col.values.get(n), col.references.get(n)
            d = relative_difference(v, r) if v is not None and r is not None else None
            row += [repr(v) if v is not None else "", repr(r) if r is not None else "",
                    repr(d) if d is not None else ""]
        w.writerow(row)
    return buf.getvalue()


def summary_rows(flat: F.FlatModel, res) -> list[tuple[str, float, str, str]]:
    """(name, final value, unit, description) of each top-level output."""
    return [(n, float(res.final(n)), res.units.get(n, ""), res.descriptions.get(n, ""))
            for n in top_outputs(flat) if n in res]


def format_summary(rows: list[tuple[str, float, str, str]]) -> str:
    """The outputs as a small table (name, value, unit, description)."""
    lines = _table(["output", "value", "unit", "description"],
                   [[n, f"{v:.6g}", u, d] for n, v, u, d in rows], 99)
    return "\n".join("  " + line for line in lines) + "\n"


def headline(flat: F.FlatModel, results: Sequence, names: Sequence[str]) -> str:
    """The variable to plot when none is asked for: the first of `flat`'s reference (the
    order its author published them in) that changes in time in some result, else the
    first of `names` that does, else the first of `names`."""
    def varies(n: str) -> bool:
        return any(n in r and np.ptp(r[n]) > 0 for r in results)

    ordered = [n for n, _ in flat.reference.values] if flat.reference else []
    for n in [*(n for n in ordered if n in names), *names]:
        if varies(n):
            return n
    return names[0]


def plot_histories(results: Sequence, names: Sequence[str], path: str | os.PathLike) -> None:
    """Each of `names` on its own axis, every result's history of it on that axis (the
    models told apart by the legend); written to `path` whole or not at all."""
    import matplotlib  # only when a plot is asked for (about 0.3 s)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    short = _short_names([r.model for r in results])
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 3.2 * len(names)), squeeze=False,
                             sharex=True)
    for ax, n in zip(axes[:, 0], names):
        for label, res in zip(short, results):
            if n in res:
                ax.plot(res.time, res[n], label=label)
        unit = next((r.units[n] for r in results if r.units.get(n)), "")
        ax.set_ylabel(f"{n} [{unit}]" if unit else n)
        ax.grid(True, alpha=0.3)
        ax.legend()
    axes[-1, 0].set_xlabel("time [s]")
    save_figure(fig, path)
