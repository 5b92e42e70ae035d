"""Compiled models are picklable and reusable (issue 4: sweeps run them in processes):
a model unpickled in this or another process simulates exactly as the original, with
parameter changes, events and run-time state switching (whose extra state selections are
built on demand and must survive pickling)."""

from __future__ import annotations

import multiprocessing as mp
import pickle

import numpy as np
import pytest
from e2e_models import model_file

import pymodelica_lite as pml


def _same(a, b) -> None:
    assert a.names == b.names
    np.testing.assert_array_equal(a.time, b.time)
    np.testing.assert_array_equal(a.values, b.values)


@pytest.mark.parametrize("name,params", [("BouncingBall", {"e": 0.6}),
                                         ("CartesianPendulum", {"L": 1.2}),
                                         ("PVCell", {})])
def test_unpickled_model_gives_the_same_result(name, params):
    m = pml.compile(name, file=model_file(name))
    ref = m.simulate(stop_time=2, intervals=50, parameters=params)
    back = pickle.loads(pickle.dumps(m))
    _same(back.simulate(stop_time=2, intervals=50, parameters=params), ref)
    # and after a run (integrators built, layouts cached), again
    again = pickle.loads(pickle.dumps(back))
    _same(again.simulate(stop_time=2, intervals=50, parameters=params), ref)


def test_state_switching_model_pickles_with_its_extra_selections():
    m = pml.compile("LoopingPendulum", file=model_file("LoopingPendulum"))
    ref = m.simulate(stop_time=3, intervals=60)
    assert ref.stats.state_switches, "the looping pendulum must change its states"
    back = pickle.loads(pickle.dumps(m))
    res = back.simulate(stop_time=3, intervals=60)
    _same(res, ref)
    assert res.stats.state_switches == ref.stats.state_switches


def _final_height(args):
    blob, e = args
    m = pickle.loads(blob)
    return m.simulate(stop_time=2, intervals=20, parameters={"e": e}).final("h")


@pytest.mark.slow
def test_sweep_in_fresh_processes_matches_in_process_runs():
    m = pml.compile("BouncingBall", file=model_file("BouncingBall"))
    es = [0.5, 0.7, 0.9]
    local = [m.simulate(stop_time=2, intervals=20, parameters={"e": e}).final("h") for e in es]
    blob = pickle.dumps(m)
    with mp.get_context("spawn").Pool(2) as pool:  # new interpreters, as Dask workers are
        remote = pool.map(_final_height, [(blob, e) for e in es])
    assert remote == local
