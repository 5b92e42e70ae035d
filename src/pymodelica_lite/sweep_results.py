"""The result table of a sweep: its rows as a DataFrame, written whole or not at all to
Parquet or CSV and read back to resume; and the Pareto front of its points.

Consumes the points (a DataFrame indexed by `point`) and the rows the workers returned
(point -> outputs, status, error, wall time, worker); produces the DataFrame that
`pml.sweep` returns and writes.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .errors import SweepError

__all__ = ["STATUS_OK", "STATUS_FAILED", "META_COLUMNS", "frame_of", "write", "read",
           "same_point", "pareto_front"]

STATUS_OK, STATUS_FAILED = "ok", "failed"
META_COLUMNS = ("status", "error", "wall_time_s", "worker")
RESTART = ("give another result file, or start again (pml sweep --restart; in Python "
           "resume=False)")


def frame_of(table, rows: dict, labels: list[str]):
    """The result table of the points done: parameters, outputs, status, error, wall time,
    worker; indexed by point, in point order."""
    import pandas as pd

    done = sorted(rows)
    frame = table.loc[done].copy()
    for label in labels:
        frame[label] = [float(rows[i].get(label, np.nan)) for i in done]
    frame["status"] = [rows[i]["status"] for i in done]
    frame["error"] = [str(rows[i]["error"] or "") for i in done]
    frame["wall_time_s"] = [float(rows[i]["wall_time_s"]) for i in done]
    frame["worker"] = [str(rows[i]["worker"] or "") for i in done]
    frame.index = pd.Index(done, name="point", dtype="int64")
    return frame


def write(frame, path: Path) -> None:
    """Write the table whole or not at all (to a temporary file beside `path`, renamed
    over it)."""
    import io

    from .backend.results import _atomic_write  # lazy: the back end imports CasADi

    if path.suffix.lower() == ".parquet":
        buf = io.BytesIO()
        frame.to_parquet(buf, index=True)
        data = buf.getvalue()
    else:
        data = frame.to_csv(index=True).encode("utf-8")
    _atomic_write(path, data)


def read(path: Path):
    import pandas as pd

    try:
        if path.suffix.lower() == ".parquet":
            frame = pd.read_parquet(path)
        else:
            frame = pd.read_csv(path, index_col="point", keep_default_na=False,
                                na_values=[""])
            frame["error"] = frame["error"].fillna("").astype(str)
            frame["worker"] = frame["worker"].fillna("").astype(str)
    except Exception as e:  # noqa: BLE001 - any unreadable file: say which and why
        raise SweepError("R732", f"cannot read the result file '{path}' to resume: {e}",
                         hint=RESTART) from None
    if frame.index.name != "point":
        raise SweepError("R732", f"the result file '{path}' has no 'point' column",
                         hint=RESTART)
    return frame


def same_point(row, point) -> bool:
    for name, v in point.items():
        w = row[name]
        if isinstance(v, str) or isinstance(w, str):
            if str(v) != str(w):
                return False
        elif not np.isclose(float(v), float(w), rtol=1e-12, atol=0.0):
            return False
    return True


# ---------------------------------------------------------------------- Pareto front
def pareto_front(frame, objectives: Mapping[str, str]):
    """A boolean Series: True for the rows (status ok, finite objectives) that no other
    row dominates. `objectives` maps columns to "min" or "max": `{"cost": "min",
    "v": "max"}`. A row dominates another when it is at least as good in every objective
    and better in one."""
    import pandas as pd

    for col, sense in objectives.items():
        if sense not in ("min", "max"):
            raise SweepError("R730", f"objective '{col}': 'min' or 'max', got {sense!r}")
        if col not in frame.columns:
            raise SweepError("R730", f"objective '{col}' is not a column of the results",
                             hint="the columns are: " + ", ".join(map(str, frame.columns)))
    cols = list(objectives)
    values = frame[cols].to_numpy(dtype=float) * np.array(
        [1.0 if objectives[c] == "min" else -1.0 for c in cols])  # all minimized
    ok = np.isfinite(values).all(axis=1)
    if "status" in frame.columns:
        ok &= (frame["status"] == STATUS_OK).to_numpy()
    front = np.zeros(len(frame), dtype=bool)
    idx = np.flatnonzero(ok)
    v = values[idx]
    for k, row in enumerate(v):
        better_eq = (v <= row).all(axis=1)
        strictly = (v < row).any(axis=1)
        front[idx[k]] = not (better_eq & strictly).any()
    return pd.Series(front, index=frame.index, name="pareto")
