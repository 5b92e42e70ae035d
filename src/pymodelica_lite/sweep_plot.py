"""The picture of a sweep: a scatter of two outputs coloured by a third with the Pareto
front marked, beside a parallel-coordinates view of every point.

Consumes the DataFrame of `pml.sweep` (and the front from `sweep.pareto_front`, computed by
the caller); produces a matplotlib Figure, optionally saved to a file (written whole or
not at all, as `SimResult.plot` does).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence

import numpy as np

from .backend.results import save_figure
from .errors import SweepError

__all__ = ["plot_sweep", "parse_axis"]


def parse_axis(text: str, default: str | None) -> tuple[str, str | None]:
    """'cost:min' -> ('cost', 'min'); 'cost' -> ('cost', default)."""
    name, sep, sense = text.rpartition(":")
    if sep and sense in ("min", "max"):
        return name, sense
    return text, default


def plot_sweep(frame, x: str, y: str, color: str | None = None, *,
               objectives: Mapping[str, str] | None = None, front=None,
               columns: Sequence[str] | None = None, path: str | os.PathLike | None = None,
               title: str | None = None):
    """A figure: left, `y` against `x` for the points that ran (coloured by `color`, the
    failed ones left out), the Pareto `front` (a boolean Series) ringed and joined;
    right, parallel coordinates of `columns` (default: every numeric column but the
    status ones), each scaled to its range, the front drawn on top. `objectives` only
    labels the axes with their directions. Saved to `path` when given."""
    import matplotlib

    if path is not None and matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    for col in (x, y, *([color] if color else [])):
        if col not in frame.columns:
            raise SweepError("R730", f"plot: '{col}' is not a column of the results",
                             hint="the columns are: " + ", ".join(map(str, frame.columns)))
    ok = frame[frame["status"] == "ok"] if "status" in frame.columns else frame
    if front is None:
        front = np.zeros(len(frame), dtype=bool)
    front = np.asarray(front, dtype=bool)
    on_front = frame[front]
    fig, (ax, par) = plt.subplots(1, 2, figsize=(13, 5.2),
                                  gridspec_kw={"width_ratios": [1, 1.35]})
    senses = dict(objectives or {})
    cvalues = _numeric(ok[color]) if color else None
    sc = ax.scatter(ok[x], ok[y], c=cvalues, cmap="viridis", s=18, alpha=0.85,
                    edgecolors="none")
    if color:
        bar = fig.colorbar(sc, ax=ax)
        bar.set_label(_label(color, senses))
    if len(on_front):
        ax.scatter(on_front[x], on_front[y], s=80, facecolors="none", edgecolors="crimson",
                   linewidths=1.5, label=f"Pareto front ({len(on_front)})")
        line = on_front.sort_values(x)
        ax.plot(line[x], line[y], color="crimson", lw=1, alpha=0.6)
        ax.legend(loc="best")
    ax.set_xlabel(_label(x, senses))
    ax.set_ylabel(_label(y, senses))
    failed = len(frame) - len(ok)
    ax.set_title(f"{len(ok)} points" + (f" ({failed} failed, not shown)" if failed else ""))
    ax.grid(alpha=0.3)
    _parallel(par, frame, ok, front, columns, color)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    if path is not None:
        save_figure(fig, path)
    return fig


def _label(col: str, senses: Mapping[str, str]) -> str:
    sense = senses.get(col)
    return f"{col} ({'lower' if sense == 'min' else 'higher'} is better)" if sense else col


def _numeric(values) -> np.ndarray:
    """A column as numbers: text (class names) by their order of first appearance."""
    from pandas.api.types import is_bool_dtype, is_numeric_dtype

    if not (is_numeric_dtype(values) or is_bool_dtype(values)):
        codes = {v: k for k, v in enumerate(dict.fromkeys(values))}
        return np.array([codes[v] for v in values], dtype=float)
    return values.to_numpy(dtype=float)


def _parallel(ax, frame, ok, front, columns, color) -> None:
    skip = {"status", "error", "wall_time_s", "worker"}
    cols = list(columns) if columns else [c for c in frame.columns if c not in skip]
    if not cols or not len(ok):
        ax.set_axis_off()
        return
    data = np.column_stack([_numeric(ok[c]) for c in cols])
    lo, hi = np.nanmin(data, axis=0), np.nanmax(data, axis=0)
    span = np.where(hi > lo, hi - lo, 1.0)
    scaled = (data - lo) / span
    xs = np.arange(len(cols))
    import matplotlib.pyplot as plt

    cmap = plt.get_cmap("viridis")
    cvals = _numeric(ok[color]) if color else None
    if cvals is not None:
        c_lo, c_hi = np.nanmin(cvals), np.nanmax(cvals)
        shade = (cvals - c_lo) / (c_hi - c_lo if c_hi > c_lo else 1.0)
    for k, row in enumerate(scaled):
        ax.plot(xs, row, color=cmap(shade[k]) if cvals is not None else "steelblue",
                alpha=0.35, lw=0.7)
    ok_front = np.asarray(front)[(frame["status"] == "ok").to_numpy()] \
        if "status" in frame.columns else np.asarray(front)
    for row in scaled[ok_front]:
        ax.plot(xs, row, color="crimson", lw=1.8, alpha=0.9)
    ax.set_xticks(xs)
    ax.set_xticklabels([_short(c) for c in cols], rotation=30, ha="right", fontsize=8)
    for k in xs:
        ax.axvline(k, color="0.6", lw=0.6)
        ax.annotate(f"{lo[k]:.3g}", (k, 0), xytext=(2, -10), textcoords="offset points",
                    fontsize=7, color="0.3")
        ax.annotate(f"{hi[k]:.3g}", (k, 1), xytext=(2, 4), textcoords="offset points",
                    fontsize=7, color="0.3")
    ax.set_ylim(-0.08, 1.08)
    ax.set_yticks([])
    ax.set_title("parallel coordinates (each axis scaled to its range; front in red)")


def _short(name: str) -> str:
    """A long flat name by its last two parts (`boat.propulsion.gearbox.data.ratio` ->
    `data.ratio`... the last parts that tell it apart)."""
    parts = name.split(".")
    return ".".join(parts[-2:]) if len(parts) > 2 else name
