"""sample(start, interval) (spec 3.7.5, issue 12 item 2): true at the instants start +
k*interval, false between them and during initialization; the instants are time events
(exact: located on the relation as a function of time, no integration), with pre, edge and
change at them. A tick at the start time acts right after initialization."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml

SAMPLER = """
model Sampler
  parameter Real T = 0.1;
  parameter Real t0 = 0.05;
  discrete Integer n(start = 0, fixed = true);
  discrete Real xs(start = 0, fixed = true);
  discrete Integer rises(start = 0, fixed = true);
  discrete Integer changes(start = 0, fixed = true);
  Real x(start = 1, fixed = true);
  Boolean trig;
equation
  der(x) = -x;
  trig = sample(t0, T);
  when sample(t0, T) then
    n = pre(n) + 1;
    xs = x;
  end when;
  when edge(trig) then
    rises = pre(rises) + 1;
  end when;
  when change(n) then
    changes = pre(changes) + 1;
  end when;
end Sampler;
"""


@pytest.fixture(scope="module")
def sampler():
    return pml.compile("Sampler", source=SAMPLER)


def test_sample_ticks_at_exact_instants_and_samples_the_state(sampler):
    r = sampler.simulate(stop_time=1.0, tolerance=1e-9)
    ticks = [0.05 + 0.1 * k for k in range(10)]
    assert r.stats.event_times == pytest.approx(ticks, abs=1e-12)
    assert r["n"][-1] == 10 and r["rises"][-1] == 10 and r["changes"][-1] == 10
    # xs holds x at the last tick: exp(-t_k) between ticks
    t = r.time
    last = np.floor((t - 0.05) / 0.1 + 1e-9)
    ok = (np.abs(t[:, None] - np.array(ticks)[None, :]).min(axis=1) > 1e-6) & (last >= 0)
    assert r["xs"][ok] == pytest.approx(np.exp(-(0.05 + 0.1 * last[ok])), rel=1e-7)
    # trig is true only at the instants: false at every output point away from them
    assert not r["trig"][ok].any()


def test_a_tick_at_the_start_time_acts_after_initialization(sampler):
    r = sampler.simulate(parameters={"t0": 0.0, "T": 0.25}, stop_time=1.0, tolerance=1e-9)
    assert r["n"][-1] == 5  # 0, 0.25, 0.5, 0.75, 1.0
    # (the tick at 0 is part of the start, not counted among the events)
    assert r.stats.event_times == pytest.approx([0.25, 0.5, 0.75, 1.0], abs=1e-12)
    assert r["xs"][-1] == pytest.approx(math.exp(-1.0), rel=1e-7)


def test_ticks_before_the_start_time_are_not_counted(sampler):
    """From start time 0.3 the ticks are 0.35, 0.45, ...: the first one acts at 0.35 and
    xs = x(0.35) = exp(-(0.35 - 0.3)) (x starts at 1 at t = 0.3)."""
    r = sampler.simulate(start_time=0.3, stop_time=0.5, tolerance=1e-9)
    assert r.stats.event_times == pytest.approx([0.35, 0.45], abs=1e-12)
    assert r["n"][-1] == 2
    assert r["xs"][-1] == pytest.approx(math.exp(-0.15), rel=1e-7)
