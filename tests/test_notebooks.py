"""Every notebook under notebooks/ runs without errors, top to bottom, in a fresh kernel.

The kernel is this interpreter: a kernelspec named "python3" is written into a temporary
directory (`ipykernel.kernelspec.install(prefix=...)`, argv = sys.executable) and put first
on JUPYTER_PATH, so the test needs no kernel installed beforehand (CI, a fresh venv).
Stored outputs would go stale and bloat diffs: the notebooks must be saved without them.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
ipykernel_spec = pytest.importorskip("ipykernel.kernelspec")

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
ALL = sorted(NOTEBOOKS.glob("*.ipynb"))

# executing a notebook (a kernel start and a simulation) takes 3-4 s on an idle machine of
# this project's kind and more when it is loaded: those tests are marked slow


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """Runs each notebook once (on first use) in a fresh kernel; path -> executed notebook."""
    prefix = tmp_path_factory.mktemp("jupyter")
    ipykernel_spec.install(kernel_name="python3", prefix=str(prefix))
    cache: dict[Path, object] = {}

    def run(path: Path):
        if path not in cache:
            nb = nbformat.read(path, as_version=4)
            cwd = tmp_path_factory.mktemp(path.stem)
            with pytest.MonkeyPatch.context() as mp:
                mp.setenv("JUPYTER_PATH", str(prefix / "share" / "jupyter"))
                mp.setenv("PML_SWEEP_POINTS", "16")  # design_space.ipynb: a small sweep
                client = nbclient.NotebookClient(nb, kernel_name="python3", timeout=600,
                                                 startup_timeout=120,
                                                 resources={"metadata": {"path": str(cwd)}})
                client.execute()  # raises CellExecutionError on the first failing cell
            cache[path] = nb
        return cache[path]

    return run


def code_cells(nb):
    return [c for c in nb.cells if c.cell_type == "code"]


def text_of(cell) -> str:
    out = []
    for o in cell.get("outputs", []):
        if o.get("output_type") == "stream":
            out.append(o.get("text", ""))
        elif "data" in o and "text/plain" in o["data"]:
            out.append(o["data"]["text/plain"])
    return "".join(out)


def test_there_are_notebooks():
    assert ALL, "notebooks/ has no notebook"


@pytest.mark.parametrize("path", ALL, ids=[p.name for p in ALL])
def test_saved_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    for c in code_cells(nb):
        assert not c.get("outputs") and c.get("execution_count") is None, \
            f"{path.name}: clear the outputs before saving (a cell has stored output)"


@pytest.mark.slow
@pytest.mark.parametrize("path", ALL, ids=[p.name for p in ALL])
def test_notebook_runs(path, executed):
    nb = executed(path)
    cells = code_cells(nb)
    assert cells
    for c in cells:
        for o in c.get("outputs", []):
            assert o.get("output_type") != "error", f"{path.name}: {o.get('ename')}"
    last = cells[-1]
    kinds = {k for o in last.get("outputs", []) for k in o.get("data", {})}
    assert "image/png" in kinds, f"{path.name}: the last cell shows no plot"


@pytest.mark.slow
def test_pipeline_notebook_values(executed):
    """The pipeline notebook's last cell: a plot, and the index-3 pendulum keeps its rod
    length (|x²+y²-L²| < 1e-6 over 10 s at tolerance 1e-8) and its energy."""
    cells = code_cells(executed(NOTEBOOKS / "pipeline.ipynb"))
    text = text_of(cells[-1])
    drift = re.search(r"constraint drift max\|x\^2\+y\^2-L\^2\| = ([0-9.eE+-]+)", text)
    energy = re.search(r"energy drift = ([0-9.eE+-]+)", text)
    assert drift and energy, text
    assert float(drift.group(1)) < 1e-6
    assert float(energy.group(1)) < 1e-4
    # the structural cells show Pantelides' work: the constraint differentiated twice
    structure = "".join(text_of(c) for c in cells)
    assert "times each equation was differentiated: (1, 1, 0, 0, 2)" in structure
    assert "d^2/dt^2 of 'x ^ 2 + y ^ 2 = L ^ 2'" in structure
    assert "states:" in structure and "BLT:" in structure


@pytest.mark.slow
def test_design_space_notebook_values(executed):
    """The design-space notebook: every point of its (small) sweep ran, and the best three
    designs simulated again outside the sweep give the sweep's mean speeds."""
    cells = code_cells(executed(NOTEBOOKS / "design_space.ipynb"))
    text = "".join(text_of(c) for c in cells)
    assert re.search(r"16 points: 16 ok, 0 failed", text), text[:2000]
    again = re.findall(r"mean speed over the last 5 s ([0-9.]+) m/s \(the sweep: ([0-9.]+)\)",
                       text)
    assert len(again) == 3, text[-2000:]
    for simulated, swept in again:
        assert simulated == swept
        assert 1.0 < float(swept) < 6.0  # a boat that moves, at a speed a solar boat has
