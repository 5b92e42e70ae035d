"""Derivative aliases (`structure.derivative_alias`, `structure.preferred`): `v = der(x)`
makes v the derivative of x (the equation removed, der(x) replaced by v everywhere, the
graph links x to v), a preferred v becomes a state candidate, and the models simulate
to their closed forms, with initial equations, start values, events and pre()."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.backend.compile import _reduce_preferring
from pymodelica_lite.flat import ir as F
from pymodelica_lite.flat.printer import expr as show
from pymodelica_lite.structure.alias import Alias, eliminate_aliases
from pymodelica_lite.structure.derivative_alias import eliminate_derivative_aliases
from pymodelica_lite.structure.graph import StateSelect
from pymodelica_lite.structure.incidence import build_system, state_priorities
from pymodelica_lite.structure.preferred import preferred_derivatives, with_derivatives


def _source(declarations: str, equations: str, initial: str = "") -> str:
    init = f"initial equation\n{initial}\n" if initial else ""
    return f"model M\n{declarations}\n{init}equation\n{equations}\nend M;\n"


def _eliminate(declarations: str, equations: str, initial: str = ""):
    flat = pml.flatten("M", source=_source(declarations, equations, initial), cache=False)
    return eliminate_derivative_aliases(eliminate_aliases(flat))


def _texts(eqs) -> list[str]:
    out = []
    for e in eqs:
        match e:
            case F.FlatEquation():
                out.append(f"{show(e.lhs)} = {show(e.rhs)}")
            case F.FlatWhenEquation():
                out.append("when " + "; ".join(f"{show(c)}: " + ", ".join(_texts(b))
                                               for c, b in e.branches))
            case F.FlatCallEquation():
                out.append(show(e.call))
    return out


MASS = "  parameter Real m = 2;\n  Real s;\n  Real v;\n  Real a;\n  Real f;"


@pytest.mark.parametrize("written", ["v = der(s)", "der(s) = v"])
def test_v_equals_der_x_is_removed_and_der_x_becomes_v(written):
    r = _eliminate(MASS, f"  {written};\n  a = der(v);\n  m*a = f;\n  f = -s - der(s);")
    assert r.derivatives == {"s": "v", "v": "a"}
    assert _texts(r.model.equations) == ["m * a = f", "f = (-s) - v"]
    assert sorted(v.name for v in r.model.variables if v.name in "svaf") == \
        ["a", "f", "s", "v"]  # v and a stay variables (in the results too)
    assert _texts(r.derivative_equations.values()) == [written, "a = der(v)"]


def test_initial_equations_when_clauses_and_pre_are_rewritten():
    r = _eliminate("  Real h(start = 1, fixed = true);\n  Real v;\n  Integer n(start = 0);",
                   "  v = der(h);\n  der(v) = -9.81;\n"
                   "  when h < 0 and der(h) < 0 then\n    reinit(v, -0.5*pre(v));\n"
                   "    n = pre(n) + 1;\n  end when;",
                   "  der(h) = 0;")
    assert r.derivatives == {"h": "v"}
    assert _texts(r.model.initial_equations) == ["v = 0"]
    assert _texts(r.model.equations) == [
        "der(v) = -9.81", "when h < 0 and v < 0: reinit(v, -0.5 * pre(v)), n = pre(n) + 1"]


def test_a_second_derivative_alias_of_the_same_variable_is_an_alias_of_the_first():
    r = _eliminate("  Real s(start = 0, fixed = true);\n  Real v;\n  Real w;",
                   "  v = der(s);\n  w = der(s);\n  der(v) = -s;")
    # w = der(s) became w = v, eliminated by the second alias pass
    assert r.aliases == {"w": Alias(1.0, "v")}
    assert r.derivatives == {"s": "v"}
    assert _texts(r.model.equations) == ["der(v) = -s"]


def test_a_cycle_of_derivative_aliases_keeps_one_equation():
    r = _eliminate("  Real x(start = 1, fixed = true);\n  Real v(start = 0, fixed = true);",
                   "  v = der(x);\n  x = der(v);")
    assert r.derivatives == {"x": "v"}  # x = der(v) would link v back to x
    assert _texts(r.model.equations) == ["x = der(v)"]


@pytest.mark.parametrize(("declarations", "equation"), [
    ("  input Real u;\n  Real x(start = 0, fixed = true);", "u = der(x)"),
    ("  parameter Real k = 1;\n  Real x(start = 0, fixed = true);", "k = der(x)"),
    ("  Real v;\n  Real x(start = 0, fixed = true);", "v = 2*der(x)"),
])
def test_inputs_parameters_and_scaled_derivatives_are_no_derivative_aliases(declarations,
                                                                            equation):
    extra = "\n  v = time;" if "Real v" in declarations else ""
    r = _eliminate(declarations, f"  {equation};{extra}")
    assert r.derivatives == {}


def test_the_graph_links_x_to_v_and_has_no_der_x_variable():
    r = _eliminate(MASS, "  v = der(s);\n  a = der(v);\n  m*a = f;\n  f = -s - v;")
    sysm = build_system(r.model, derivatives=r.derivatives)
    g = sysm.graph
    assert sysm.derivatives == ()  # no der(...) graph variable
    s, v, a = (sysm.unknowns.index(n) for n in "sva")
    assert g.var_to_der[s] == v and g.var_to_der[v] == a and g.var_to_der[a] is None
    assert g.declared == len(sysm.unknowns)


# ------------------------------------------------------------- preferred derivative aliases

RELATIVE = """  parameter Real m = 1;
  parameter Real d = 25;
  Real s(start = 3, fixed = true);
  Real v(start = 10, fixed = true);
  Real a;
  Real s_rel(stateSelect = StateSelect.prefer);
  Real v_rel(stateSelect = StateSelect.prefer);
  Real f;"""
RELATIVE_EQS = """  v = der(s);
  a = der(v);
  m*a = -f;
  s_rel = 4.5 - s;
  v_rel = der(s_rel);
  f = -d*v_rel;"""


def _system(declarations: str, equations: str):
    r = _eliminate(declarations, equations)
    return build_system(r.model, state_priorities(r.model, {}), r.derivatives)


def _state_names(sysm, red, sel) -> set[str]:
    names = sysm.graph_names(red.graph)
    return {names[j] for j in sel.states}


def test_a_preferred_relative_velocity_becomes_a_state_with_its_position():
    sysm = _system(RELATIVE, RELATIVE_EQS)
    v_rel = sysm.unknowns.index("v_rel")
    assert preferred_derivatives(sysm.graph) == [v_rel]
    red, _, sel = _reduce_preferring(sysm)
    assert _state_names(sysm, red, sel) == {"s_rel", "v_rel"}  # Dymola's choice
    # the position constraint was differentiated twice: der(v_rel) = a joins the system
    assert red.times_differentiated()[[e.text for e in sysm.equations].index(
        "s_rel = 4.5 - s")] == 2


def test_without_prefer_the_mass_keeps_its_states():
    sysm = _system(RELATIVE.replace("(stateSelect = StateSelect.prefer)", ""), RELATIVE_EQS)
    assert preferred_derivatives(sysm.graph) == []
    red, _, sel = _reduce_preferring(sysm)
    assert _state_names(sysm, red, sel) == {"s", "v"}


def test_an_extension_that_does_not_make_a_state_is_dropped():
    # a spring-damper to a massless node, then a spring to a mass: the node equation
    # determines v_rel1, so der(v_rel1) would only add differentiations; three states
    # (s_rel1 and the mass's s, v) either way
    decl = """  Real n;
  Real s_rel1(stateSelect = StateSelect.prefer);
  Real v_rel1(stateSelect = StateSelect.prefer);
  Real s_rel2;
  Real s(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Real a;"""
    eqs = """  s_rel1 = n;
  v_rel1 = der(s_rel1);
  s_rel2 = s - n;
  10*s_rel1 + 2*v_rel1 = 5*s_rel2;
  v = der(s);
  a = der(v);
  a = -5*s_rel2;"""
    sysm = _system(decl, eqs)
    assert preferred_derivatives(sysm.graph) == [sysm.unknowns.index("v_rel1")]
    extended = with_derivatives(sysm.graph, preferred_derivatives(sysm.graph))
    assert extended.n_vars == sysm.graph.n_vars + 1
    red, _, sel = _reduce_preferring(sysm)
    assert _state_names(sysm, red, sel) == {"s_rel1", "s", "v"}
    assert red.graph.n_vars == red.n_original_vars  # nothing was differentiated
    assert sysm.graph.priority(sysm.unknowns.index("v_rel1")) == StateSelect.PREFER


# ------------------------------------------------------------------ simulated closed forms


def test_relative_states_simulate_to_the_damped_mass_closed_form():
    model = pml.compile("M", source=_source(RELATIVE, RELATIVE_EQS))
    assert set(model.states) == {"s_rel", "v_rel"}
    r = model.simulate(stop_time=0.5, intervals=100, tolerance=1e-8)
    k = 25.0  # d/m: v = 10 exp(-k t), s = 3 + 10/k (1 - exp(-k t))
    e = np.exp(-k * r.time)
    np.testing.assert_allclose(r["v"], 10*e, rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(r["s"], 3 + 10/k*(1 - e), rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(r["v_rel"], -10*e, rtol=1e-6, atol=1e-7)
    # der(x) of every derivative alias is in the results, as v
    np.testing.assert_allclose(r["der(s_rel)"], r["v_rel"], rtol=0, atol=0)
    np.testing.assert_allclose(r["der(s)"], r["v"], rtol=0, atol=0)
    np.testing.assert_allclose(r["a"], -250*e, rtol=1e-5, atol=1e-5)


def test_fixed_start_of_a_relative_velocity_and_an_initial_equation_on_der():
    # the start values given on the relative variables instead of the mass (as
    # Translational.Examples.InitialConditions does): v_rel = -10 means v = 10
    decl = RELATIVE.replace("Real s(start = 3, fixed = true)", "Real s") \
        .replace("Real v(start = 10, fixed = true)", "Real v") \
        .replace("Real v_rel(stateSelect", "Real v_rel(start = -10, fixed = true, stateSelect")
    model = pml.compile("M", source=_source(decl, RELATIVE_EQS, "  der(s) + s_rel = 11.5;"))
    r = model.simulate(stop_time=0.2, intervals=20, tolerance=1e-8)
    # der(s) = v = 10 at t = 0, so s_rel(0) = 1.5 and s(0) = 3: the same motion
    e = np.exp(-25.0 * r.time)
    np.testing.assert_allclose(r["s"], 3 + 0.4*(1 - e), rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(r["v"], 10*e, rtol=1e-6, atol=1e-7)


def test_bouncing_ball_with_a_derivative_alias_velocity():
    src = _source("  Real h(start = 1, fixed = true);\n  Real v(start = 0, fixed = true);\n"
                  "  Integer n(start = 0, fixed = true);",
                  "  v = der(h);\n  der(v) = -9.81;\n"
                  "  when h < 0 then\n    reinit(v, -0.5*pre(v));\n    n = pre(n) + 1;\n"
                  "  end when;")
    model = pml.compile("M", source=src)
    assert set(model.states) == {"h", "v"}
    r = model.simulate(stop_time=1.0, intervals=200, tolerance=1e-8)
    t1 = math.sqrt(2/9.81)  # first impact; then up at 0.5*g*t1 and back after 2*0.5*t1
    t2 = t1 + 2*0.5*t1
    assert r["n"][-1] == 2
    hit = r.time[np.argmax(r["n"] >= 1)]
    assert abs(hit - t1) < 1e-4
    k = np.searchsorted(r.time, 0.5*(t1 + t2))
    assert r["h"][k] == pytest.approx(
        0.5*9.81*t1*(r.time[k] - t1) - 0.5*9.81*(r.time[k] - t1)**2, abs=1e-5)


def test_the_structure_dump_lists_the_derivative_aliases():
    from pymodelica_lite.backend.dump import dump_structure

    text = dump_structure(pml.compile("M", source=_source(RELATIVE, RELATIVE_EQS)).compiled.trace)
    # only the preferred v_rel is aliased by the compiler; the mass's v = der(s) stays
    assert "derivative aliases:\n  v_rel = der(s_rel)\nequations" in text
    assert "v = der(s)" in text.split("equations (index: variables):")[1]


def _msl_chain(n: int) -> str:
    return f"""model MslChain
  Modelica.Mechanics.Translational.Components.Fixed fixed;
  Modelica.Mechanics.Translational.Components.Mass mass[{n}](each m = 1, each L = 0,
    each s(fixed = true, start = 0), each v(fixed = true, start = 0));
  Modelica.Mechanics.Translational.Components.SpringDamper sd[{n}](each c = 1e3, each d = 5);
  Modelica.Mechanics.Translational.Sources.ConstantForce force(f_constant = 10);
equation
  connect(fixed.flange, sd[1].flange_a);
  for k in 1:{n} loop
    connect(sd[k].flange_b, mass[k].flange_a);
  end for;
  for k in 1:{n} - 1 loop
    connect(mass[k].flange_b, sd[k + 1].flange_a);
  end for;
  connect(force.flange, mass[{n}].flange_b);
end MslChain;"""


def test_a_long_chain_of_relative_elements_keeps_the_cheap_selection():
    # two masses on SpringDampers: the relative pairs are the states (as in Dymola); at
    # twelve the extensions would join one part of 84 level equations, whose run-time
    # choice is cubic in its size: the chain keeps the choice without them (the
    # masses' velocities and the relative positions); the final position is the same
    short = pml.compile("MslChain", source=_msl_chain(2))
    assert set(short.states) == {"sd[1].s_rel", "sd[1].v_rel", "sd[2].s_rel", "sd[2].v_rel"}
    long = pml.compile("MslChain", source=_msl_chain(12))
    assert set(long.states) == {f"mass[{k}].v" for k in range(1, 13)} | \
        {f"sd[{k}].s_rel" for k in range(1, 13)}
    # a constant force of 10 N on springs of c = 1e3: at rest each stretches by f/c =
    # 0.01 m; the damped two-mass chain has settled there after 20 s
    r = short.simulate(stop_time=20.0, intervals=200, tolerance=1e-8)
    assert r["sd[1].s_rel"][-1] == pytest.approx(0.01, abs=1e-5)
    assert r["sd[2].s_rel"][-1] == pytest.approx(0.01, abs=1e-5)
