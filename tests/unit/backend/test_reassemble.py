"""`backend.reassemble.reassemble`: the structural results (Pantelides, dummy derivatives)
turned back into CasADi residuals. Checked: which residual comes from which equation and
how often it was differentiated, the residual values at a point (a differentiated equation
is the total time derivative of its source, time included), the split into states and
algebraic unknowns, the parameter vector, result sources of aliases, initial conditions,
event relations and when-clauses. The inputs are made by each pass's entry point from a
model given as source text."""

from __future__ import annotations

import math

import casadi as ca
import pytest

import pymodelica_lite as pml
from pymodelica_lite.backend.dae import INITIAL_FLAG, TERMINAL_FLAG, DaeSystem
from pymodelica_lite.backend.parameters import evaluate_parameters
from pymodelica_lite.backend.reassemble import reassemble
from pymodelica_lite.structure.algorithms import algorithms_as_equations
from pymodelica_lite.structure.alias import eliminate_aliases
from pymodelica_lite.structure.dummy_derivatives import select_states
from pymodelica_lite.structure.incidence import build_system
from pymodelica_lite.structure.pantelides import reduce_index


def _dae(declarations: str, equations: str) -> DaeSystem:
    src = f"model M\n{declarations}\nequation\n{equations}\nend M;\n"
    flat = pml.flatten("M", source=src, cache=False)
    aliases = eliminate_aliases(algorithms_as_equations(flat))
    system = build_system(aliases.model)
    red, matching = reduce_index(system.graph)
    sel = select_states(red, matching)
    return reassemble(system, red, sel, aliases.aliases, flat, evaluate_parameters(flat))


def _residuals(dae: DaeSystem, t: float = 0.0, relations=(), **values: float) -> list[float]:
    """The residual rows at the graph variables `values` (by name; `der(x)` as `der_x`,
    `der(der(x))` as `der2_x`), the model's parameter values and time `t`."""
    def key(name: str) -> str:
        return name.replace("der(der(", "der2_").replace("der(", "der_").rstrip(")")

    point = [values[key(n)] for n in dae.graph_names]
    f = ca.Function("F", [dae.graph_syms, dae.p_sym, dae.t, dae.c_sym], [dae.residual])
    out = f(ca.DM(point), ca.DM(dae.p_values), t, ca.DM(list(relations)))
    return [float(v) for v in ca.vertsplit(out)]


PENDULUM = ("  parameter Real L = 1.5;\n  parameter Real g = 9.81;\n"
            "  Real x(start = 1, fixed = true);\n  Real y(start = -1);\n"
            "  Real vx(start = 0, fixed = true);\n  Real vy;\n  Real lam;\n  Real xa;",
            "  der(x) = vx;\n  der(y) = vy;\n  der(vx) = -lam*x;\n  der(vy) = -lam*y - g;\n"
            "  x^2 + y^2 = L^2;\n  xa = -x;")


@pytest.fixture(scope="module")
def pendulum() -> DaeSystem:
    return _dae(*PENDULUM)


def test_pendulum_rows_name_their_source_and_differentiation(pendulum):
    rows = [(r.text, r.differentiated) for r in pendulum.rows]
    assert rows == [
        ("der(x) = vx", 0), ("der(y) = vy", 0), ("der(vx) = -lam * x", 0),
        ("der(vy) = (-lam * y) - g", 0), ("x ^ 2 + y ^ 2 = L ^ 2", 0),
        ("x ^ 2 + y ^ 2 = L ^ 2", 1), ("der(x) = vx", 1), ("der(y) = vy", 1),
        ("x ^ 2 + y ^ 2 = L ^ 2", 2)]
    assert pendulum.rows[5].origin == pendulum.rows[4].origin  # the source's origin
    assert pendulum.rows[5].span == pendulum.rows[4].span


def test_pendulum_is_square_with_states_and_their_derivatives(pendulum):
    d = pendulum
    assert d.residual.shape == (len(d.xd) + len(d.z), 1) == (9, 1)
    assert len(d.x) == 2 and d.xd == tuple(f"der({n})" for n in d.x)
    unknowns = set(d.x) | set(d.xd) | set(d.z)
    assert unknowns == set(d.graph_names) and len(d.graph_names) == 11
    assert "xa" not in d.graph_names  # an alias is no unknown
    assert d.x_sym.shape == (2, 1) and d.z_sym.shape == (7, 1)


def test_pendulum_residual_values_are_the_equations_and_their_time_derivatives(pendulum):
    v = dict(x=0.9, y=-1.2, vx=0.4, vy=0.3, lam=2.0, der_x=0.7, der_y=-0.2, der_vx=1.1,
             der_vy=-0.6, der2_x=0.05, der2_y=0.35)
    L, g = 1.5, 9.81
    want = [
        v["der_x"] - v["vx"],
        v["der_y"] - v["vy"],
        v["der_vx"] + v["lam"] * v["x"],
        v["der_vy"] - (-v["lam"] * v["y"] - g),
        v["x"] ** 2 + v["y"] ** 2 - L ** 2,
        2 * v["x"] * v["der_x"] + 2 * v["y"] * v["der_y"],                    # d/dt
        v["der2_x"] - v["der_vx"],
        v["der2_y"] - v["der_vy"],
        2 * v["der_x"] ** 2 + 2 * v["x"] * v["der2_x"]                          # d²/dt²
        + 2 * v["der_y"] ** 2 + 2 * v["y"] * v["der2_y"],
    ]
    assert _residuals(pendulum, **v) == pytest.approx(want, rel=1e-13, abs=1e-13)


def test_a_differentiated_equation_includes_the_explicit_time_derivative():
    # x = sin(time) fixes a variable whose derivative occurs: it is differentiated once,
    # and d/dt (x - sin(time)) = der(x) - cos(time)
    d = _dae("  Real x;\n  Real v;", "  x = sin(2*time);\n  der(x) = v;")
    assert [(r.text, r.differentiated) for r in d.rows] == [
        ("x = sin(2 * time)", 0), ("der(x) = v", 0), ("x = sin(2 * time)", 1)]
    assert d.x == ()  # der(x) became a dummy derivative
    t = 0.3
    got = _residuals(d, t, x=0.5, v=0.25, der_x=0.125)
    assert got == pytest.approx([0.5 - math.sin(2 * t), 0.125 - 0.25,
                                 0.125 - 2 * math.cos(2 * t)], rel=1e-14)


def test_the_parameter_vector_layout_and_values():
    d = _dae("  parameter Real k = 2;\n  constant Real c = 3;\n  parameter Real kk = 2*k;\n"
             "  discrete Real n(start = 5);\n  Real x(start = 1, fixed = true);",
             "  der(x) = -k*kk*x + c + n;\n  when x < 0.5 then\n    n = pre(n) + 1;\n"
             "  end when;")
    assert d.p == ("k", "c", "kk", "n", INITIAL_FLAG, TERMINAL_FLAG)
    assert d.n_parameters == 3
    # parameters at their values, discrete variables at their start values, flags off
    assert d.p_values == (2.0, 3.0, 4.0, 5.0, 0.0, 0.0)
    assert d.p_sym.shape == (6, 1)


def test_result_sources_of_aliases_and_derivatives(pendulum):
    sources = dict(zip(pendulum.output_names, pendulum.output_sources))
    assert sources["xa"] == ("x", -1.0, 0.0)          # xa = -x
    assert sources["x"] == ("x", 1.0, 0.0)
    assert sources["L"] == ("L", 1.0, 0.0)            # parameters are results too
    assert sources["der(vx)"] == ("der(vx)", 1.0, 0.0)
    d = _dae("  Real x;\n  Real y;", "  der(x) = -x;\n  y = 2.5;")
    assert dict(zip(d.output_names, d.output_sources))["y"] == (None, 0.0, 2.5)


def test_initial_conditions_from_fixed_starts_and_initial_equations():
    d = _dae("  parameter Real x0 = 2;\n  Real x(start = x0, fixed = true);\n  Real y;",
             "  der(x) = -x;\n  der(y) = x;\ninitial equation\n  y = 3*x0;")
    kinds = [(ic.kind, ic.text) for ic in d.initial_conditions]
    assert kinds == [("initial equation", "y = 3 * x0"), ("fixed start", "x = x0 (fixed start)")]
    syms = ca.vertcat(d.graph_syms, d.p_sym)
    f = ca.Function("ic", [syms], [ca.vertcat(*[ic.residual for ic in d.initial_conditions])])
    values = {"x": 1.5, "y": 4.0, "der(x)": 0.0, "der(y)": 0.0}
    point = [values[n] for n in d.graph_names] + list(d.p_values)
    assert [float(r) for r in ca.vertsplit(f(ca.DM(point)))] == pytest.approx(
        [4.0 - 6.0, 1.5 - 2.0])


def test_relations_are_collected_once_with_their_text():
    d = _dae("  Real x(start = 1, fixed = true);\n  Real y;",
             "  der(x) = if x > 0.5 then -1 else -2;\n  y = if x > 0.5 then x else 0;")
    assert [r.text for r in d.relations] == ["x > 0.5"]
    assert d.c_sym.shape == (1, 1)
    above = _residuals(d, relations=[1.0], x=0.8, y=0.8, der_x=-1.0)
    below = _residuals(d, relations=[0.0], x=0.8, y=0.8, der_x=-1.0)
    assert above == pytest.approx([0.0, 0.0]) and below == pytest.approx([1.0, 0.8])


def test_when_clauses_assign_discrete_variables_and_reinit_states():
    d = _dae("  Real h(start = 1, fixed = true);\n  Real v(start = 0, fixed = true);\n"
             "  discrete Integer n(start = 0);",
             "  der(h) = v;\n  der(v) = -9.81;\n  when h < 0 then\n    reinit(v, -0.5*pre(v));\n"
             "    n = pre(n) + 1;\n  end when;")
    (cond, actions, group), = d.whens
    assert group == 0 and [r.text for r in d.relations] == ["h < 0"]
    assert [(kind, index) for kind, index, _ in actions] == [
        ("reinit", d.x.index("v")), ("assign", d.p.index("n"))]
    assert d.x == ("h", "v")


def test_reinit_of_a_variable_that_is_not_a_state_is_c605():
    with pytest.raises(pml.PmlError) as info:
        _dae("  Real x(start = 1, fixed = true);\n  Real y;",
             "  der(x) = -x;\n  y = 2*x;\n  when x < 0.5 then\n    reinit(y, 1);\n  end when;")
    assert info.value.code == "C605"
    assert info.value.span is not None and info.value.span.line == 8
