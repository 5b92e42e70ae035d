"""`SimResult`: trajectories by name, and their export (CSV, MAT v4, pandas, plot).

Consumes the time grid and the output matrix of a simulation; produces an object indexed
by variable name (`result["mass.s"]`). At events the time appears twice (left and right
limits), as in other tools. Files are written to a temporary name in the target
directory and renamed, so an interrupted run never leaves half a file.
"""

from __future__ import annotations

import os
import struct
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import animate as _animate
from ..atomic import publish as _publish
from ..flat.ir import Drawing


@dataclass(slots=True)
class SimStats:
    steps: int = 0
    events: int = 0
    event_times: list[float] = field(default_factory=list)
    # relation crossings that changed nothing (no equation, discrete variable or
    # when-condition reads them at that point): the relation took its new value without
    # an event being located (events.first_event)
    inert_crossings: int = 0
    wall_time: float = 0.0
    integrator_calls: int = 0
    solver: str = ""
    state_switches: list[tuple[float, tuple[str, ...]]] = field(default_factory=list)
    # the numeric state selection's cost: at how many points a selection Jacobian was
    # evaluated, and how many of its entries in all (only the blocks that need it)
    selection_jacobians: int = 0
    selection_entries: int = 0


class SimResult:
    """Trajectories of every variable (unknowns, aliases and parameters).

    The trajectories are kept either as a dense matrix (`values`, one row per name) or,
    when every result variable is a stored variable, a signed alias or a constant, as the
    distinct rows (`compact = (data, rows, signs, offsets)`: name k is
    `signs[k] * data[rows[k]] + offsets[k]`), the way result files store aliases. The
    dense matrix is then built only when asked for (`values`)."""

    def __init__(self, model: str, time: np.ndarray, names: list[str],
                 values: np.ndarray | None = None,
                 *, units: dict[str, str] | None = None,
                 descriptions: dict[str, str] | None = None,
                 parameters: dict[str, float] | None = None, stats: SimStats | None = None,
                 index: dict[str, int] | None = None,
                 compact: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None,
                 drawing: Drawing | None = None):
        self.model = model
        self.time = np.asarray(time, dtype=float)
        self.names = list(names)
        # `index` (name -> row) may be shared between results of one compiled model, so a
        # run does not rebuild a dictionary of tens of thousands of names; never mutated
        self._index = index if index is not None else {n: i for i, n in enumerate(self.names)}
        if (values is None) == (compact is None):
            raise ValueError("SimResult needs exactly one of values and compact")
        self._values = None if values is None else np.asarray(values, dtype=float)
        self._compact = compact
        self.units = units or {}
        self.descriptions = descriptions or {}
        self.parameters = dict(parameters or {})
        self.stats = stats or SimStats()
        # the components' drawings (the __pml_shape annotations), for `animate`
        self.drawing = drawing if drawing is not None else Drawing()

    @property
    def values(self) -> np.ndarray:
        """(n_names, n_times): every trajectory, one row per name."""
        if self._values is None:
            data, rows, signs, offsets = self._compact
            v = data[rows]
            flip = signs != 1.0
            if flip.any():
                v[flip] *= signs[flip, None]
            shift = offsets != 0.0
            if shift.any():
                v[shift] += offsets[shift, None]
            self._values = v
        return self._values

    @values.setter
    def values(self, values: np.ndarray) -> None:
        self._values = np.asarray(values, dtype=float)
        self._compact = None

    def _row(self, i: int) -> np.ndarray:
        if self._values is not None:
            return self._values[i]
        data, rows, signs, offsets = self._compact
        return signs[i] * data[rows[i]] + offsets[i]

    def __contains__(self, name: str) -> bool:
        return name in self._index or name in self.parameters or name == "time"

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        i = self._index.get(name)
        if i is not None:
            return self._row(i)
        if name in self.parameters:
            return np.full(self.time.shape, self.parameters[name])
        import difflib

        close = difflib.get_close_matches(name, self.names, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise KeyError(f"no variable '{name}' in the result of {self.model}{hint}")

    def final(self, name: str) -> float:
        return float(self[name][-1])

    def select(self, pattern: str | None) -> list[str]:
        import re

        if not pattern:
            return list(self.names)
        rx = re.compile(pattern)
        return [n for n in self.names if rx.search(n)]

    # ------------------------------------------------------------------ export
    def to_pandas(self):
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("SimResult.to_pandas needs pandas: pip install "
                              "'pymodelica_lite[pandas]'") from None

        values = self.values
        return pd.DataFrame({"time": self.time, **{n: values[i]
                                                   for i, n in enumerate(self.names)}})

    def to_csv(self, path: str | os.PathLike, names: Iterable[str] | None = None) -> Path:
        names = list(names) if names is not None else self.names
        cols = [self.time] + [self[n] for n in names]
        header = ",".join(f'"{n}"' for n in ["time", *names])
        data = np.column_stack(cols) if cols else np.zeros((0, 0))
        lines = [header] + [",".join(repr(float(x)) for x in row) for row in data]
        return _atomic_write(Path(path), ("\n".join(lines) + "\n").encode("utf-8"))

    def to_mat(self, path: str | os.PathLike, names: Iterable[str] | None = None) -> Path:
        """Dymola/OpenModelica result layout, MAT v4: Aclass, name, description,
        dataInfo, data_1 (parameters: first and last time), data_2 (trajectories)."""
        params = sorted(self.parameters)
        names = [n for n in (list(names) if names is not None else self.names)
                 if n not in self.parameters]  # parameters go to data_1 only
        all_names = ["time", *names, *params]
        desc = ["Time in [s]"] + [self.descriptions.get(n, "") for n in names] + \
               [self.descriptions.get(n, "") for n in params]
        n2 = len(names) + 1
        info = np.zeros((4, len(all_names)), dtype=np.int32)
        info[:, 0] = (0, 1, 0, -1)  # time is column 1 of data_2 ... by convention data 0
        for k in range(len(names)):
            info[:, k + 1] = (2, k + 2, 0, -1)
        for k in range(len(params)):
            info[:, n2 + k] = (1, k + 2, 0, -1)
        t0, t1 = (self.time[0], self.time[-1]) if len(self.time) else (0.0, 0.0)
        # one row per variable, two columns (first and last time), as in data_2
        data_1 = np.array([[t0, t1]] + [[self.parameters[p]] * 2 for p in params])
        data_2 = np.vstack([self.time] + [self[n] for n in names])
        out = bytearray()
        out += _mat_text("Aclass", ["Atrajectory", "1.1", "", "binTrans"])
        out += _mat_text("name", all_names, transpose=True)
        out += _mat_text("description", desc, transpose=True)
        out += _mat_matrix("dataInfo", info.astype(np.float64), int_type=True, ints=info)
        out += _mat_matrix("data_1", np.asarray(data_1, dtype=np.float64))
        out += _mat_matrix("data_2", data_2.astype(np.float64))
        return _atomic_write(Path(path), bytes(out))

    def plot(self, *names: str, path: str | os.PathLike | None = None):
        import matplotlib

        if path is not None:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(8, 4.5))
        for n in names or self.names[:5]:
            unit = self.units.get(n)
            ax.plot(self.time, self[n], label=f"{n} [{unit}]" if unit else n)
        ax.set_xlabel("time [s]")
        ax.grid(True, alpha=0.3)
        ax.legend()
        ax.set_title(self.model)
        if path is not None:
            save_figure(fig, path)
        return fig

    def animate(self, path: str | os.PathLike | None = None, *, others: Iterable[SimResult] = (),
                fps: float = _animate.DEFAULT_FPS, duration: float | None = None,
                titles: Iterable[str] | None = None, size: tuple[float, float] | None = None,
                dpi: int = 80):
        """The model's drawing over time (`pymodelica_lite.animate.animate`): this result
        and `others` side by side on one time axis, `fps` frames per second over
        `duration` seconds (default: real time, at most 10 s); written to `path` (.gif,
        .mp4) when given. Returns an `Animation`, which displays in a notebook."""
        return _animate.animate([self, *others], path, fps=fps, duration=duration,
                                titles=list(titles) if titles is not None else None,
                                size=size, dpi=dpi)


def save_figure(fig, path) -> None:
    """Write a matplotlib figure to `path` whole or not at all (a temporary file beside
    it, renamed over it), then close the figure."""
    import matplotlib.pyplot as plt  # lazy: matplotlib is imported only to plot

    target = Path(path)
    fd, tmp = tempfile.mkstemp(dir=target.parent or ".", prefix=f".{target.name}.",
                               suffix=target.suffix)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=120, bbox_inches="tight")
        _publish(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    finally:
        plt.close(fig)


def _atomic_write(path: Path, data: bytes) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        _publish(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _mat_header(name: str, mtype: int, rows: int, cols: int) -> bytes:
    # MOPT = 1000*M + 100*O + 10*P + T: M=0 (little endian), O=0, P (0 double, 2 int32,
    # 5 uint8 text), T (0 numeric, 1 text)
    return struct.pack("<5i", mtype, rows, cols, 0, len(name) + 1) + name.encode() + b"\0"


def _mat_text(name: str, strings: list[str], *, transpose: bool = False) -> bytes:
    width = max((len(s) for s in strings), default=0)
    arr = np.full((len(strings), width), ord(" "), dtype=np.uint8)
    for i, s in enumerate(strings):
        b = s.encode("latin-1", "replace")
        arr[i, :len(b)] = np.frombuffer(b, dtype=np.uint8)
    if transpose:
        # stored column-major: a (width x n) matrix so that each column is one name
        rows, cols = width, len(strings)
        payload = arr.tobytes(order="C")  # row-major of (n, width) == column-major of (width, n)
    else:
        rows, cols = len(strings), width
        payload = arr.T.tobytes(order="C")
    return _mat_header(name, 51, rows, cols) + payload


def _mat_matrix(name: str, m: np.ndarray, *, int_type: bool = False, ints=None) -> bytes:
    m = np.atleast_2d(m)
    rows, cols = m.shape
    if int_type:
        return _mat_header(name, 20, rows, cols) + np.asarray(ints, dtype="<i4").T.tobytes()
    return _mat_header(name, 0, rows, cols) + np.asarray(m, dtype="<f8").T.tobytes()
