"""`pml.sweep` on Dask end to end, on SweepDecay (x[i] = x0*exp(-k*t) for n states, so
s(1) = n*x0*exp(-k); y*y = a cannot be initialized for a < 0):

* the rows equal serial `Model.simulate` runs of the same points (and the closed form),
  with the structural parameter n grouping the points (one compile per n);
* a point whose initialization cannot succeed is recorded with its error, the others
  complete;
* an interrupted sweep (its result file holds only part of the points) runs only the
  missing ones; a result file of another study is refused;
* the sweep runs on a separately started `dask scheduler` and `dask worker`, and from
  the command line.

The tests share one local cluster of two worker processes (started once: a second or two)."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time

import numpy as np
import pytest
from e2e_models import model_file

import pymodelica_lite as pml
from pymodelica_lite.errors import SweepError

pd = pytest.importorskip("pandas")
distributed = pytest.importorskip("distributed")

FILE = model_file("SweepDecay")


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=40)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def _sweep(client, **kw):
    kw.setdefault("outputs", {"s": "s", "s_mean": "mean(s, 0.5, 1)"})
    return pml.sweep("SweepDecay", file=FILE, client=client, **kw)


def test_rows_equal_serial_runs(client):
    params = {"k": [0.5, 2.0], "x0": [1.0, 3.0], "n": [1, 3]}
    frame = _sweep(client, parameters=params)
    assert len(frame) == 8 and (frame["status"] == "ok").all(), frame["error"].tolist()
    summary = frame.attrs["sweep"]
    # the model (n = 2 as declared), then one compile per other n: 1 and 3
    assert summary["compiles"] == 3 and summary["workers"] == 2
    assert set(frame["worker"]) <= set(client.nthreads())
    serial = pml.compile("SweepDecay", file=FILE)
    for point, row in frame.iterrows():
        values = {k: frame.at[point, k].item() for k in params}  # typed
        res = serial.simulate(parameters=values)
        assert row["s"] == res.final("s")  # the same runs, bit for bit
        t, s = res.time, res["s"]
        w = (t >= 0.5) & (t <= 1.0)  # the window falls on output points (interval 0.01)
        assert row["s_mean"] == pytest.approx(np.trapezoid(s[w], t[w]) / 0.5, rel=1e-12)
        exact = values["n"] * values["x0"] * math.exp(-values["k"])
        assert row["s"] == pytest.approx(exact, rel=1e-6)
        assert row["wall_time_s"] > 0


def test_a_failing_point_is_recorded_and_the_others_complete(client):
    frame = _sweep(client, parameters={"a": [1.0, -1.0, 4.0]},
                   outputs={"y": "final(y)"}, cache=False)  # (no on-disk caches either)
    assert frame["status"].tolist() == ["ok", "failed", "ok"]
    bad = frame.loc[1]
    assert bad["error"].startswith("R704: initialization failed") and "y * y = a" in \
        bad["error"]
    assert math.isnan(bad["y"])
    assert frame.loc[0, "y"] == pytest.approx(1.0) and frame.loc[2, "y"] == pytest.approx(2.0)
    assert frame.attrs["sweep"]["failed"] == 1


@pytest.mark.parametrize("suffix", [".parquet", ".csv"])
def test_a_resumed_sweep_runs_only_the_missing_points(client, tmp_path, suffix):
    out = tmp_path / f"results{suffix}"
    study = dict(parameters={"k": {"min": 0.2, "max": 2.0}, "a": [1.0, -1.0]},
                 design="lhs", samples=10, seed=2, result=out)
    full = _sweep(client, **study)
    assert full.attrs["sweep"]["ran"] == 10
    # an interruption: the file holds the rows written so far (6 of them)
    kept = full.drop(index=[1, 4, 5, 8])
    kept.to_parquet(out) if suffix == ".parquet" else kept.to_csv(out)
    again = _sweep(client, **study)
    s = again.attrs["sweep"]
    assert (s["ran"], s["resumed"], s["points"]) == (4, 6, 10)
    cols = ["k", "a", "s", "s_mean", "status", "error"]
    pd.testing.assert_frame_equal(again[cols], full[cols])
    assert pd.read_parquet(out).shape[0] == 10 if suffix == ".parquet" else \
        pd.read_csv(out).shape[0] == 10
    # done: nothing runs; with retry_failed the failed points (a = -1) run again
    assert _sweep(client, **study).attrs["sweep"]["ran"] == 0
    n_failed = int((full["status"] == "failed").sum())
    assert _sweep(client, retry_failed=True, **study).attrs["sweep"]["ran"] == n_failed
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporaries
    # another study in the same file is refused, with the way out
    with pytest.raises(SweepError, match="holds another study") as e:
        _sweep(client, **{**study, "seed": 3})
    assert e.value.code == "R732" and "resume=False" in e.value.hint
    with pytest.raises(SweepError, match="has the columns") as e:
        _sweep(client, **study, outputs={"s": "s"})
    assert _sweep(client, resume=False, **{**study, "seed": 3}).attrs["sweep"]["ran"] == 10


def test_bad_names_are_refused_before_running(client):
    with pytest.raises(SweepError, match="has no parameter 'kk'") as e:
        _sweep(client, parameters={"kk": [1.0]})
    assert "'k'" in e.value.hint
    with pytest.raises(SweepError, match="'s' is a variable of SweepDecay"):
        _sweep(client, parameters={"s": [1.0]})
    with pytest.raises(SweepError, match="no variable or parameter 'ss'"):
        _sweep(client, parameters={"k": [1.0]}, outputs={"o": "final(ss)"})


def _env() -> dict:
    src = os.path.join(os.path.dirname(pml.__file__), os.pardir)
    return dict(os.environ, PYTHONPATH=os.path.abspath(src) + os.pathsep +
                os.environ.get("PYTHONPATH", ""))


@pytest.mark.slow
def test_on_a_separately_started_scheduler_and_worker(tmp_path):
    info = tmp_path / "scheduler.json"
    env = _env()
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler",
                               "--scheduler-file", str(info), "--port", "0",
                               "--no-dashboard"], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 60
        while not info.exists() or not info.read_text().strip():
            assert time.monotonic() < deadline, "the scheduler did not start"
            time.sleep(0.2)
        address = json.loads(info.read_text())["address"]
        procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker",
                                       "--scheduler-file", str(info), "--nthreads", "1",
                                       "--no-dashboard"], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        with distributed.Client(address, timeout="30s") as c:
            c.wait_for_workers(1, timeout=60)
            workers = set(c.nthreads())
        frame = pml.sweep("SweepDecay", {"k": [0.5, 1.0, 2.0]}, {"s": "s"}, file=FILE,
                          scheduler=address)
        assert (frame["status"] == "ok").all()
        assert set(frame["worker"]) == workers  # ran there, not on a cluster of its own
        assert frame["s"].tolist() == pytest.approx([2 * math.exp(-k) for k in (0.5, 1, 2)],
                                                    rel=1e-6)
        # the cluster is left as it was: still up, its worker still there
        with distributed.Client(address, timeout="30s") as c:
            assert set(c.nthreads()) == workers
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(timeout=30)


@pytest.mark.slow
def test_command_line(tmp_path, capsys):
    from pymodelica_lite import cli

    out, plot = tmp_path / "r.csv", tmp_path / "r.png"
    code = cli.main(["sweep", "SweepDecay", "-f", str(FILE), "-P", "k=0.5:2:4",
                     "-P", "a=1,-1", "--keep", "s", "--keep", "half=at(s, 0.5)",
                     "-j", "1", "-o", str(out), "--plot", str(plot), "--axes", "s", "half:min"])
    text = capsys.readouterr()
    assert code == 0, text.err
    frame = pd.read_csv(out, index_col="point")
    assert len(frame) == 8 and (frame["status"] == "failed").sum() == 4
    ok = frame[frame["status"] == "ok"]
    assert ok["half"].to_numpy() == pytest.approx(2 * np.exp(-0.5 * ok["k"].to_numpy()),
                                                  rel=1e-6)
    assert plot.stat().st_size > 0
    assert "8 points, 4 ok, 4 failed" in text.out and "4 x R704" in text.out
    # a second run resumes: nothing to do
    assert cli.main(["sweep", "SweepDecay", "-f", str(FILE), "-P", "k=0.5:2:4",
                     "-P", "a=1,-1", "--keep", "s", "--keep", "half=at(s, 0.5)",
                     "-j", "1", "-o", str(out)]) == 0
    assert "(8 from the result file)" in capsys.readouterr().out
    # usage errors name the option
    assert cli.main(["sweep", "SweepDecay", "-f", str(FILE), "-P", "k", "--keep", "s"]) == 2
    assert "--param expects NAME=VALUES" in capsys.readouterr().err
    # a study file: the same sweep kept to rerun (paths relative to the file)
    (tmp_path / "study.toml").write_text(f"""
model = "SweepDecay"
file = "{FILE}"
[design]
kind = "sobol"
samples = 4
[parameters]
k = {{ min = 0.5, max = 2 }}
n = [1, 3]
[outputs]
s = "final(s)"
[simulate]
stop_time = 0.5
[run]
workers = 1
output = "study.parquet"
[plot]
file = "study.png"
axes = ["k:min", "s:max"]
""")
    assert cli.main(["sweep", str(tmp_path / "study.toml")]) == 0, capsys.readouterr().err
    frame = pd.read_parquet(tmp_path / "study.parquet")
    assert len(frame) == 4 and (frame["status"] == "ok").all()
    assert frame["s"].to_numpy() == pytest.approx(
        frame["n"].to_numpy() * np.exp(-0.5 * frame["k"].to_numpy()), rel=1e-6)
    assert (tmp_path / "study.png").stat().st_size > 0
    assert cli.main(["sweep", str(tmp_path / "study.toml"), "-P", "k=1,2"]) == 2
    assert "describe the sweep in the file" in capsys.readouterr().err


def test_a_pickled_model_leaves_its_recompiled_variants_behind():
    import pickle

    m = pml.compile("SweepDecay", file=FILE)
    alone = len(pickle.dumps(m))
    res = m.simulate(parameters={"n": 4})  # compiles a variant with 4 states, kept in m
    assert res.final("s") == pytest.approx(4 * math.exp(-1), rel=1e-6)
    assert len(pickle.dumps(m)) == alone  # what a sweep sends to each worker
    back = pickle.loads(pickle.dumps(m))
    assert back.simulate(parameters={"n": 4}).final("s") == res.final("s")


@pytest.mark.slow
def test_an_interrupted_command_leaves_a_whole_file_and_resumes(tmp_path):
    """Ctrl-C in the middle of `pml sweep -o`: the file holds whole rows (written every
    2 s and once more on the way out), and the same command then runs only the rest."""
    import signal

    out = tmp_path / "r.csv"
    cmd = [sys.executable, "-m", "pymodelica_lite.cli", "sweep", "SweepDecay", "-f", str(FILE),
           "-P", "k=0.1:3:300", "--keep", "s", "-j", "1", "--batch", "1", "-o", str(out),
           "--stop-time", "60"]  # 6000 output points: each run takes a while
    proc = subprocess.Popen(cmd, env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    try:
        deadline = time.monotonic() + 120
        while not out.exists():
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "no rows written in 2 minutes"
            time.sleep(0.1)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    if proc.returncode == 0:
        pytest.skip("the sweep finished before the interruption (a fast machine)")
    assert proc.returncode == 130, err
    first = pd.read_csv(out, index_col="point")
    assert 0 < len(first) < 300 and (first["status"] == "ok").all()
    again = subprocess.run(cmd, env=_env(), capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stderr
    assert f"({len(first)} from the result file)" in again.stdout
    assert f"ran {300 - len(first)} points in" in again.stdout
    full = pd.read_csv(out, index_col="point")
    assert len(full) == 300 and full.index.tolist() == list(range(300))
    k = full["k"].to_numpy()
    # the states' absolute tolerance is 1e-9 (tolerance/10): s decays far below it
    assert full["s"].to_numpy() == pytest.approx(2 * np.exp(-60 * k), rel=1e-5, abs=1e-8)
    pd.testing.assert_series_equal(full.loc[first.index, "s"], first["s"])


def test_a_compiled_model_from_source_is_swept_with_its_structure(client):
    src = FILE.read_text().replace("model SweepDecay", "model Src").replace(
        "end SweepDecay", "end Src")
    m = pml.compile("Src", source=src, parameters={"x0": 2.0})
    frame = pml.sweep(m, {"n": [2, 5]}, {"s": "s"}, client=client)
    assert frame["status"].tolist() == ["ok", "ok"]
    # n = 5 compiled from the same source text; the model's x0 = 2 kept in both
    assert frame["s"].tolist() == pytest.approx([2 * 2 * math.exp(-1), 5 * 2 * math.exp(-1)],
                                                rel=1e-6)
    # and Model.simulate itself, recompiling for n = 5, keeps x0 = 2 too
    assert m.simulate(parameters={"n": 5}).final("s") == pytest.approx(10 * math.exp(-1),
                                                                       rel=1e-6)
