"""Front-end rules the real MSL's examples need (issue 12), each on a small model with an
analytic result: if-expressions whose branches differ in size under a parameter condition,
parameters computed by initialization (`fixed = false`) in the condition of an if-equation,
nested if-equations."""

from __future__ import annotations

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.errors import PmlError

IF_SIZES = """
model IfSizes
  parameter Integer n = 0;
  parameter Real table[:] = if n > 0 then {1.0, 2.0, 3.0} else {5.0};
  Real x(start = 1, fixed = true);
equation
  der(x) = -table[size(table, 1)]*x;
end IfSizes;
"""


@pytest.mark.parametrize("n, rate", [(0, 5.0), (2, 3.0)])
def test_if_expression_branches_of_different_sizes_take_the_parameter_branch(n, rate):
    res = pml.compile("IfSizes", source=IF_SIZES, parameters={"n": n}).simulate(
        stop_time=1, tolerance=1e-8)
    np.testing.assert_allclose(res["x"], np.exp(-rate * res["time"]), rtol=1e-5)


def test_if_expression_branches_of_different_sizes_need_a_parameter_condition():
    src = """
model Bad
  Real y[:] = if time > 0.5 then {1.0, 2.0} else {3.0};
end Bad;
"""
    with pytest.raises(PmlError) as info:
        pml.compile("Bad", source=src)
    d = info.value.diagnostics[0]
    assert d.code == "F401"
    assert "not known at translation" in d.message and "time" in d.message
    assert d.span.line == 3


COMPUTED = """
model Computed
  parameter Real P0 = 2;
  Real v;
protected
  parameter Boolean big(fixed = false);
  parameter Real lim(fixed = false);
initial algorithm
  lim := 2*P0;
  big := false;
  if lim > 3 then
    big := true;
  end if;
equation
  if big then
    v = lim*time;
  else
    v = -time;
  end if;
end Computed;
"""


@pytest.mark.parametrize("p0, slope", [(2.0, 4.0), (1.0, -1.0)])
def test_fixed_false_parameters_of_an_initial_algorithm_decide_an_if_equation(p0, slope):
    res = pml.compile("Computed", source=COMPUTED, parameters={"P0": p0}).simulate(
        stop_time=1)
    np.testing.assert_allclose(res["v"], slope * res["time"], rtol=1e-9, atol=1e-12)


NESTED = """
model Nested
  Real v;
  Real w;
  Boolean a = time > 0.5;
  Boolean b = time > 0.2;
equation
  if a then
    w = 10;
    if b then
      v = 1;
    else
      v = 2;
    end if;
  else
    if b then
      v = 3;
    else
      v = 4;
    end if;
    w = 20;
  end if;
end Nested;
"""


def test_nested_if_equations():
    res = pml.compile("Nested", source=NESTED).simulate(stop_time=1, intervals=100)
    t = res["time"]
    inner = (t > 0.21) & (t < 0.49)
    np.testing.assert_array_equal(res["v"][t < 0.19], 4)
    np.testing.assert_array_equal(res["v"][inner], 3)
    np.testing.assert_array_equal(res["v"][t > 0.51], 1)
    np.testing.assert_array_equal(res["w"][t < 0.49], 20)
    np.testing.assert_array_equal(res["w"][t > 0.51], 10)


VALUE_SIZES = """
package V
  function ramp "{1, 2, ..., n}, built by calling itself"
    input Integer n;
    output Real y[n];
  algorithm
    if n == 1 then
      y[1] := 1;
    else
      y[1:n - 1] := ramp(n - 1);
      y[n] := n;
    end if;
  end ramp;
  function two
    input Integer n;
    output Real a[n];
    output Real b[2*n];
  algorithm
    for i in 1:n loop
      a[i] := i^2;
      b[2*i - 1] := i;
      b[2*i] := -i;
    end for;
  end two;
  model M
    parameter Integer m = 3;
    Real x[m](each start = 0, each fixed = true);
    Real a[m];
    Real b[2*m];
  equation
    der(x) = ramp(m);
    (a, b) = two(m);
  end M;
  model Bad
    Real y[2] = ramp(integer(1 + time));
  end Bad;
  model SameName "the model's n is not the functions' input n"
    parameter Integer n = 2;
    Real x[3] = ramp(3);
    Real z[n] = ramp(n);
  end SameName;
end V;
"""


def test_output_sizes_from_input_values_are_run_at_translation():
    res = pml.compile("V.M", source=VALUE_SIZES).simulate(stop_time=1, intervals=10)
    t = res["time"]
    for k in (1, 2, 3):
        np.testing.assert_allclose(res[f"x[{k}]"], k * t, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(res[f"a[{k}]"], k * k)
        np.testing.assert_allclose(res[f"b[{2 * k - 1}]"], k)
        np.testing.assert_allclose(res[f"b[{2 * k}]"], -k)


def test_function_sizes_read_the_functions_inputs_not_model_variables_of_their_name():
    res = pml.compile("V.SameName", source=VALUE_SIZES).simulate(stop_time=1, intervals=2)
    for k in (1, 2, 3):
        np.testing.assert_array_equal(res[f"x[{k}]"], k)
    for k in (1, 2):
        np.testing.assert_array_equal(res[f"z[{k}]"], k)


def test_output_sizes_from_a_variable_input_are_refused_naming_it():
    with pytest.raises(PmlError) as info:
        pml.compile("V.Bad", source=VALUE_SIZES)
    d = info.value.diagnostics[0]
    assert d.code == "F409"
    assert "the size of 'y'" in d.message and "argument 'n'" in d.message
    assert d.span.line == 35


RETURNS = """
package R
  function clip "2 x up to x = 0.5; 1 beyond, by an early return"
    input Real x;
    output Real y;
  algorithm
    y := x;
    if x > 0.5 then
      y := 1;
      return;
    end if;
    y := 2*y;
  end clip;
  function firstAbove "the first index of v above lim (0 if none), returned from a loop"
    input Real v[4];
    input Real lim;
    output Real k;
  algorithm
    k := 0;
    for i in 1:4 loop
      if v[i] > lim then
        k := i;
        return;
      end if;
    end for;
    k := -1;
  end firstAbove;
  function constantReturn
    input Real x;
    output Real y;
  algorithm
    y := x;
    return;
    y := 0;
  end constantReturn;
  model M
    parameter Real lim = 0.5;
    Real y = clip(time);
    Real k = firstAbove({0.1, 0.3, 0.6, 0.9}, lim);
    Real c = constantReturn(time);
  end M;
end R;
"""


@pytest.mark.parametrize("lim, first", [(0.5, 3), (0.0, 1), (0.95, -1)])
def test_return_in_function_bodies(lim, first):
    """The back end runs a body past a return only where it has not returned: a return
    under a condition of run-time values, in a loop, and unconditional."""
    res = pml.compile("R.M", source=RETURNS, parameters={"lim": lim}).simulate(
        stop_time=1, intervals=100)
    t = res["time"]
    np.testing.assert_allclose(res["y"], np.where(t > 0.5, 1.0, 2 * t), atol=1e-6)
    np.testing.assert_array_equal(res["k"], first)
    np.testing.assert_allclose(res["c"], t, rtol=1e-12)


NO_OUTPUT = """
package W
  function check "a function without outputs: its effect is its assert"
    input Real x;
    input Real limit = 0.5;
  algorithm
    assert(x <= limit, "x is above its limit");
  end check;
  model M
    Real y;
  algorithm
    check(time);
    y := 2*time;
  end M;
end W;
"""


def test_a_call_statement_of_a_function_without_outputs_runs_its_asserts():
    model = pml.compile("W.M", source=NO_OUTPUT)
    res = model.simulate(stop_time=0.4, intervals=4)
    np.testing.assert_allclose(res["y"], 2 * res["time"])
    with pytest.raises(PmlError) as info:
        model.simulate(stop_time=1)
    assert "x is above its limit" in str(info.value)


INSTANCE_NAMES = """
package G
  block B
    parameter String name = getInstanceName();
    Real y = if name == "G.M.b" then 1 else if name == "G.M.c.b" then 2 else -1;
  end B;
  model C
    B b;
  end C;
  model M
    B b;
    C c;
    parameter String top = getInstanceName();
    Real t = if top == "G.M" then 3 else -1;
  end M;
end G;
"""


def test_get_instance_name_is_the_model_and_the_instance_path_where_it_is_written():
    res = pml.compile("G.M", source=INSTANCE_NAMES).simulate(stop_time=1, intervals=2)
    np.testing.assert_array_equal(res["b.y"], 1)
    np.testing.assert_array_equal(res["c.b.y"], 2)
    np.testing.assert_array_equal(res["t"], 3)


BUS = """
package Bus
  expandable connector B
    Real used "connected: present";
    Real unused "declared, connected nowhere: only potentially present";
    Integer alsoUnused;
  end B;
  block Source
    B bus;
    Modelica.Blocks.Interfaces.RealOutput y = 2*time;
  equation
    connect(y, bus.used);
  end Source;
  model M
    Source s;
    B bus;
    Real z;
  equation
    connect(s.bus, bus);
    z = bus.used + 1;
  end M;
end Bus;
"""


def test_unconnected_signals_of_an_expandable_connector_are_not_present():
    flat = pml.flatten("Bus.M", source=BUS)
    names = {v.name for v in flat.variables}
    assert {"bus.used", "s.bus.used"} <= names
    assert not names & {"bus.unused", "s.bus.unused", "bus.alsoUnused", "s.bus.alsoUnused"}
    res = pml.compile("Bus.M", source=BUS).simulate(stop_time=1, intervals=10)
    np.testing.assert_allclose(res["z"], 2 * res["time"] + 1, rtol=1e-12)


FUNCTION_ARGUMENTS = """
package FP
  partial function Integrand
    input Real u;
    output Real y;
  end Integrand;
  function trapezoid "the trapezoid rule for f over [a, b] in n steps"
    input Integrand f;
    input Real a;
    input Real b;
    input Integer n = 1000;
    output Real s = 0;
  protected
    Real h = (b - a)/n;
  algorithm
    for i in 0:n loop
      s := s + (if i == 0 or i == n then 0.5 else 1.0)*h*f(a + i*h);
    end for;
  end trapezoid;
  function twice "passes its function argument on"
    input Integrand g;
    input Real a;
    input Real b;
    output Real s;
  algorithm
    s := 2*trapezoid(g, a, b);
  end twice;
  function power
    extends Integrand;
    input Real k = 1;
    input Real c = 1;
  algorithm
    y := c*u^k;
  end power;
  model M
    parameter Real k = 2;
    parameter Real area = trapezoid(function power(k = k, c = 3), 0, 1);
    parameter Real area2 = twice(function power(), 0, 2);
    Real x(start = 0, fixed = true);
  equation
    der(x) = area;
  end M;
  model Bad
    Real v = trapezoid(function power(k = time), 0, 1);
  end Bad;
end FP;
"""


@pytest.mark.parametrize("k, area", [(2, 1.0), (3, 0.75)])
def test_function_arguments_partial_application_and_passing_on(k, area):
    """`trapezoid(function power(k = k, c = 3), 0, 1)` (spec 12.4.2): 3 * integral of
    u^k over [0, 1]; `twice(function power(), 0, 2)` passes its functional input on."""
    res = pml.compile("FP.M", source=FUNCTION_ARGUMENTS, parameters={"k": k}).simulate(
        stop_time=1, intervals=2)
    np.testing.assert_allclose(res["area"], area, rtol=2e-6)  # 3/(k + 1)
    np.testing.assert_allclose(res["area2"], 4.0, rtol=1e-12)
    np.testing.assert_allclose(res["x"][-1], res["area"][-1], rtol=1e-9)


def test_function_arguments_bound_to_variables_are_refused():
    with pytest.raises(PmlError) as info:
        pml.compile("FP.Bad", source=FUNCTION_ARGUMENTS)
    d = info.value.diagnostics[0]
    assert d.code == "F409"
    assert "takes a function argument" in d.message and "'k'" in d.message


REDECLARED_CONDITION = """
package RC
  model Heater
    parameter Real q = 1;
    Real p;
  equation
    p = q;
  end Heater;
  model StrongHeater
    extends Heater(q = 5);
  end StrongHeater;
  model Base
    parameter Boolean internal = true;
    replaceable Heater heater if internal;
    Real total(start = 0, fixed = true);
  equation
    der(total) = if internal then 1 else 2;
  end Base;
  model M
    extends Base(internal = false, redeclare StrongHeater heater);
  end M;
  model On
    extends Base(redeclare StrongHeater heater);
  end On;
end RC;
"""


def test_a_redeclared_conditional_component_keeps_its_condition():
    """`redeclare StrongHeater heater` keeps `if internal` of the declaration it replaces
    (spec 7.3): with internal = false there is no heater (the MSL's DC machines'
    thermalAmbient with useThermalPort = true)."""
    names = {v.name for v in pml.flatten("RC.M", source=REDECLARED_CONDITION).variables}
    assert "heater.p" not in names and "total" in names
    on = {v.name: v for v in pml.flatten("RC.On", source=REDECLARED_CONDITION).variables}
    assert on["heater.q"].binding.value == 5


SIZES_FROM_CALLS = """
package SC
  function points "the smallest power of 2 at or above n"
    input Real n;
    output Integer m = 1;
  algorithm
    while m < n loop
      m := 2*m;
    end while;
  end points;
  function check "no outputs, a local variable: run while translating"
    input Real t[:];
  protected
    Integer k = size(t, 1);
  algorithm
    for i in 2:k loop
      assert(t[i] >= t[i - 1], "not increasing");
    end for;
  end check;
  model M
    parameter Real f = 5;
    parameter Real t[3] = {0, 1, 2};
    final parameter Integer ns = points(f);
    Real buf[ns](each start = 1, each fixed = true);
  initial algorithm
    check(t);
  equation
    der(buf) = -buf;
  end M;
end SC;
"""


@pytest.mark.parametrize("f, n", [(5, 8), (9, 16)])
def test_an_array_size_from_a_parameter_bound_to_a_function_call(f, n):
    """`ns = points(f)` of a parameter f, used as a size: the call is run when the size is
    needed (MSL's RealFFT: ns = realFFTsamplePoints(f_max, f_res)); `check(t)`, without
    outputs but with a local variable, is run while translating."""
    res = pml.compile("SC.M", source=SIZES_FROM_CALLS, parameters={"f": f}).simulate(
        stop_time=1, intervals=2)
    assert f"buf[{n}]" in res.names and f"buf[{n + 1}]" not in res.names
    np.testing.assert_allclose(res[f"buf[{n}]"], np.exp(-res["time"]), rtol=1e-4)
