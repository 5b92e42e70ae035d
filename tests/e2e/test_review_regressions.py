"""Regressions found by reviewing this session's changes, each against the value the
Modelica semantics give (the reviewer's reproducers)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import pymodelica_lite as pml

CALL_AFTER_IF = """
package P
  function sq
    input Real u;
    output Real y;
  algorithm
    y := u * u;
  end sq;
  function g
    input Real u;
    input Real s;
    output Real y;
  protected
    Real v;
    Real a;
  algorithm
    v := u;
    if s > 0 then
      v := 2 * u;
      a := sq(v);
    else
      v := 3 * u;
      a := sq(v);
    end if;
    y := sq(v) + 0 * a;
  end g;
  function h
    input Real u;
    input Real s;
    output Real y;
  protected
    Real v;
    Real a;
  algorithm
    v := u;
    a := 0;
    if s > 0 then
      v := 2 * u;
      a := sq(v);
    end if;
    y := sq(v) + 0 * a;
  end h;
  model M
    Real y1 = g(1 + 0*time, 1);
    Real y2 = g(1 + 0*time, -1);
    Real y3 = h(1 + 0*time, 1);
    Real y4 = h(1 + 0*time, -1);
  end M;
end P;
"""

SIMULTANEOUS_WHENS = """
model W
  discrete Integer a(start = 0, fixed = true);
  discrete Integer b(start = 0, fixed = true);
  discrete Real c(start = 0, fixed = true);
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
  when x > 0.5 then
    a = pre(a) + 1;
  end when;
  when x > 0.5 then
    b = a;
  end when;
  when x > 0.25 then
    c = 10 * a + b;
  end when;
end W;
"""


def test_a_call_after_an_if_sees_the_merged_value():
    """v is reassigned in the branches; sq(v) after the if must not reuse the call cached
    inside a branch."""
    r = pml.compile("P.M", source=CALL_AFTER_IF).simulate(stop_time=1, intervals=2)
    assert [r.final(n) for n in ("y1", "y2", "y3", "y4")] == [4.0, 9.0, 4.0, 1.0]


def test_when_clauses_at_one_event_read_what_earlier_ones_assigned():
    r = pml.compile("W", source=SIMULTANEOUS_WHENS).simulate(stop_time=1)
    assert (r.final("a"), r.final("b")) == (1.0, 1.0)
    assert r.final("c") == 0.0  # fired at x = 0.25, before a and b changed


def test_a_relation_only_in_an_initial_equation_makes_no_event():
    src = """
    model IE
      Real x;
    equation
      der(x) = -1;
    initial equation
      x = if time > 0.5 then 2 else 1;
    end IE;
    """
    r = pml.compile("IE", source=src).simulate(stop_time=1, intervals=4)
    assert r.stats.events == 0 and len(r.time) == 5
    np.testing.assert_allclose(r["x"], 1 - r.time, atol=1e-9)


def test_terminate_in_when_initial_ends_the_run_at_the_start():
    src = """
    model T0
      Real x(start = 0, fixed = true);
    equation
      der(x) = 1;
      when initial() then
        terminate("stop at once");
      end when;
    end T0;
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = pml.compile("T0", source=src).simulate(stop_time=1)
    assert r.time[-1] == 0.0
    assert any("stop at once" in str(w.message) for w in caught)


def test_an_extra_variable_field_in_a_record_equation_is_an_error():
    src = """
    package RC
      record R
        Real a;
      end R;
      record R2
        Real a;
        Real b;
      end R2;
      model M
        R r;
      equation
        r = R2(time, 2 * time);
      end M;
    end RC;
    """
    with pytest.raises(pml.PmlError) as info:
        pml.flatten("RC.M", source=src)
    assert info.value.diagnostics[0].code == "F405"


def test_checking_outers_of_different_types_with_one_name():
    src = """
    package IO3
      model EnvA
        parameter Real g = 9.81;
      end EnvA;
      model EnvB
        parameter Real rho = 1025;
      end EnvB;
      model CA
        outer EnvA env;
        Real y = env.g;
      end CA;
      model CB
        outer EnvB env;
        Real z = env.rho;
      end CB;
      model Sys
        CA a;
        CB b;
      end Sys;
    end IO3;
    """
    lib = pml.library(())
    lib.add_source(src, "IO3.mo")
    from pymodelica_lite.frontend.flatten import flatten

    result = flatten(lib, "IO3.Sys", auto_inner=True)
    names = {v.name for v in result.model.variables}
    assert {"a.env.g", "b.env.rho"} <= names and len(result.warnings) == 2


def test_a_record_constant_of_record_type_comes_out_of_a_function():
    src = """
    package RC3
      record Sub
        Real k;
      end Sub;
      record Big
        Real L;
        constant Sub sub = Sub(k = 4);
      end Big;
      function make
        input Real L;
        output Big b;
      algorithm
        b := Big(L = L * b.sub.k);
      end make;
      model M
        Big b;
      equation
        b = make(1 + 0 * time);
      end M;
    end RC3;
    """
    r = pml.compile("RC3.M", source=src).simulate(stop_time=1, intervals=2)
    assert r.final("b.L") == pytest.approx(4.0)


def test_pre_in_when_clauses_is_the_value_before_the_event():
    """Two clauses at one event swap a and b through pre(): each reads the other's value
    from before the event (pre(v) used to be v itself)."""
    src = """
    model Swap
      discrete Integer a(start = 1, fixed = true);
      discrete Integer b(start = 2, fixed = true);
      Real x(start = 0, fixed = true);
    equation
      der(x) = 1;
      when x > 0.5 then
        a = pre(b);
      end when;
      when x > 0.5 then
        b = pre(a);
      end when;
    end Swap;
    """
    r = pml.compile("Swap", source=src).simulate(stop_time=1)
    assert (r.final("a"), r.final("b")) == (2.0, 1.0)


@pytest.mark.parametrize("first,second,expected", [
    ("x > 0.5", "x > 0.5", 1.0),   # both rise at once: the first branch only
    ("x > 2", "x > 0.5", 2.0),     # only the elsewhen rises
])
def test_one_branch_of_a_when_elsewhen_acts(first, second, expected):
    src = f"""
    model W
      discrete Integer a(start = 0, fixed = true);
      Real x(start = 0, fixed = true);
    equation
      der(x) = 1;
      when {first} then
        a = 1;
      elsewhen {second} then
        a = 2;
      end when;
    end W;
    """
    r = pml.compile("W", source=src).simulate(stop_time=1)
    assert r.final("a") == expected
