"""The sweep's picture (`sweep_plot.plot_sweep`): the scatter shows the points that ran,
the front is ringed (one ring per front point), the parallel-coordinates view has one
line per point plus one per front point, and the file is written."""

from __future__ import annotations

import numpy as np
import pytest

pd = pytest.importorskip("pandas")
pytest.importorskip("matplotlib")

from pymodelica_lite.errors import SweepError  # noqa: E402
from pymodelica_lite.sweep import pareto_front  # noqa: E402
from pymodelica_lite.sweep_plot import parse_axis, plot_sweep  # noqa: E402


def _frame():
    rng = np.random.default_rng(0)
    n = 30
    return pd.DataFrame({"k": rng.uniform(1, 2, n), "panel": ["A", "B"] * (n // 2),
                         "cost": rng.uniform(0, 1, n), "v": rng.uniform(0, 1, n),
                         "status": ["ok"] * (n - 2) + ["failed"] * 2, "error": [""] * n,
                         "wall_time_s": np.ones(n), "worker": ["w"] * n})


def test_plot_marks_the_front_and_writes_the_file(tmp_path):
    frame = _frame()
    front = pareto_front(frame, {"cost": "min", "v": "max"})
    path = tmp_path / "sweep.png"
    fig = plot_sweep(frame, "cost", "v", "k", objectives={"cost": "min", "v": "max"},
                     front=front, path=path)
    assert path.stat().st_size > 1000
    scatter, parallel = fig.axes[0], fig.axes[1]
    points, rings = scatter.collections[:2]
    assert len(points.get_offsets()) == 28  # the two failed points are left out
    assert len(rings.get_offsets()) == int(front.sum())
    assert "lower is better" in scatter.get_xlabel()
    # one line per point that ran, one more per front point (drawn on top, in red)
    assert len(parallel.lines) - 4 == 28 + int(front.sum())  # 4 axis lines (k..v)


def test_parse_axis_and_a_missing_column():
    assert parse_axis("cost:min", "max") == ("cost", "min")
    assert parse_axis("v", "max") == ("v", "max")
    assert parse_axis("a:b", None) == ("a:b", None)
    with pytest.raises(SweepError, match="'mass' is not a column"):
        plot_sweep(_frame(), "cost", "mass")
