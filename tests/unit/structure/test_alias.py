"""`structure.alias.eliminate_aliases`: which equations are aliases (`a = b`, `a = -b`,
`a + b = 0`, `a - b = 0`, `a = constant`), which member of a set represents it, the sign
or constant of every eliminated variable, and the remaining equations rewritten in terms
of the representatives. Models come through the front door (`pml.flatten(source=...)`)."""

from __future__ import annotations

import pytest

import pymodelica_lite as pml
from pymodelica_lite.flat import ir as F
from pymodelica_lite.flat.printer import expr as show
from pymodelica_lite.structure.alias import Alias, eliminate_aliases


def _flat(declarations: str, equations: str, *, check: bool = True) -> F.FlatModel:
    src = f"model M\n{declarations}\nequation\n{equations}\nend M;\n"
    return pml.flatten("M", source=src, cache=False, check=check)


def _eliminate(declarations: str, equations: str, *, check: bool = True):
    return eliminate_aliases(_flat(declarations, equations, check=check))


def _equations(model: F.FlatModel) -> list[str]:
    return [f"{show(e.lhs)} = {show(e.rhs)}" for e in model.equations
            if isinstance(e, F.FlatEquation)]


def _names(model: F.FlatModel) -> list[str]:
    return [v.name for v in model.variables]


# ------------------------------------------------------------------ the four alias forms


@pytest.mark.parametrize(("equation", "sign"), [
    ("y = x", 1.0),
    ("y = -x", -1.0),
    ("-y = x", -1.0),
    ("-y = -x", 1.0),
    ("y + x = 0", -1.0),
    ("y - x = 0", 1.0),
    ("x + y = 0", -1.0),
    ("x - y = 0", 1.0),
])
def test_an_alias_equation_eliminates_the_variable_that_is_not_a_state(equation, sign):
    r = _eliminate("  Real x(start = 1, fixed = true);\n  Real y;",
                   f"  der(x) = -x;\n  {equation};")
    assert r.aliases == {"y": Alias(sign, "x")}
    assert _names(r.model) == ["x"]
    assert _equations(r.model) == ["der(x) = -x"]


@pytest.mark.parametrize(("equation", "value", "rewritten"), [
    ("y = 3", 3.0, "der(x) = -3.0 * x"),
    ("y = -3", -3.0, "der(x) = -(-3.0) * x"),
    ("-y = 3", -3.0, "der(x) = -(-3.0) * x"),
    ("3 = y", 3.0, "der(x) = -3.0 * x"),
    ("2.5 = -y", -2.5, "der(x) = -(-2.5) * x"),
])
def test_a_variable_equal_to_a_constant_is_eliminated(equation, value, rewritten):
    r = _eliminate("  Real x(start = 1, fixed = true);\n  Real y;",
                   f"  der(x) = -y*x;\n  {equation};")
    assert r.aliases == {"y": Alias(1.0, None, value)}
    assert _equations(r.model) == [rewritten]
    assert _names(r.model) == ["x"]


# ------------------------------------------------------------------ sets and substitution


def test_a_chain_of_aliases_collapses_onto_the_state_with_signs_multiplied():
    r = _eliminate("  Real a(start = 2, fixed = true);\n  Real b;\n  Real c;\n  Real d;\n"
                   "  Real e;\n  Real z;",
                   "  der(b) = -b;\n  a = -b;\n  c + b = 0;\n  d - c = 0;\n  e = 3;\n"
                   "  z = 2*d + e;")
    assert r.aliases == {"a": Alias(-1.0, "b"), "c": Alias(-1.0, "b"), "d": Alias(-1.0, "b"),
                         "e": Alias(1.0, None, 3.0)}
    assert _names(r.model) == ["b", "z"]
    # the remaining equation reads the representative (with its sign) and the constant
    assert _equations(r.model) == ["der(b) = -b", "z = 2 * (-b) + 3.0"]


def test_a_fixed_start_value_moves_to_the_representative_with_its_sign():
    r = _eliminate("  Real a(start = 2, fixed = true);\n  Real b;", "  der(b) = -b;\n  a = -b;")
    (b,) = r.model.variables
    assert b.name == "b"
    assert show(b.attribute("start")) == "-2"
    assert b.attribute("fixed") == F.Lit(True)


def test_a_plain_start_value_moves_when_the_representative_has_none():
    r = _eliminate("  Real a(start = 4);\n  Real b;", "  der(b) = -b;\n  b = a;")
    (b,) = r.model.variables
    assert show(b.attribute("start")) == "4" and b.attribute("fixed") is None
    assert r.aliases == {"a": Alias(1.0, "b")}


def test_the_derivative_of_an_eliminated_variable_becomes_that_of_its_representative():
    r = _eliminate("  Real x(start = 1, fixed = true);\n  Real y;\n  Real z;",
                   "  der(x) = -x;\n  y = -x;\n  z = der(y);")
    assert r.aliases == {"y": Alias(-1.0, "x")}
    assert _equations(r.model) == ["der(x) = -x", "z = -der(x)"]


def test_the_derivative_of_a_constant_alias_is_zero():
    r = _eliminate("  Real y;\n  Real z;", "  y = 2;\n  z = der(y) + y;")
    assert r.aliases == {"y": Alias(1.0, None, 2.0)}
    assert _equations(r.model) == ["z = 0.0 + 2.0"]


def test_aliases_are_substituted_in_initial_equations_and_inside_if_expressions():
    r = _eliminate("  Real x;\n  Real y;\n  Real z;",
                   "  der(x) = -x;\n  y = x;\n  z = if y > 0 then y else -y;\n"
                   "initial equation\n  y = 1;")
    assert r.aliases == {"y": Alias(1.0, "x")}
    assert _equations(r.model)[1] == "z = if x > 0 then x else -x"
    (init,) = r.model.initial_equations
    assert f"{show(init.lhs)} = {show(init.rhs)}" == "x = 1"


# ------------------------------------------------------------------ choosing the representative


@pytest.mark.parametrize(("declarations", "representative"), [
    # nothing to prefer: the earlier declaration
    ("  Real p;\n  Real q;", "p"),
    ("  Real q;\n  Real p;", "q"),
    # a fixed start value
    ("  Real p;\n  Real q(start = 1, fixed = true);", "q"),
    # a higher stateSelect
    ("  Real p;\n  Real q(stateSelect = StateSelect.prefer);", "q"),
    ("  Real p(stateSelect = StateSelect.avoid);\n  Real q;", "q"),
    # a public variable over a protected one
    ("protected\n  Real p;\npublic\n  Real q;", "q"),
])
def test_the_representative_follows_the_documented_preferences(declarations, representative):
    r = _eliminate(declarations + "\n  Real w;", "  p = q;\n  w = p + q;\n  w = 2*time;")
    other = ({"p", "q"} - {representative}).pop()
    assert r.aliases == {other: Alias(1.0, representative)}
    assert _equations(r.model) == [f"w = {representative} + {representative}", "w = 2 * time"]


def test_a_differentiated_variable_wins_over_every_other_preference():
    r = _eliminate("  Real p(start = 1, fixed = true, stateSelect = StateSelect.always);\n"
                   "  Real q;", "  p = -q;\n  der(q) = 1;")
    assert r.aliases == {"p": Alias(-1.0, "q")}


def test_a_shorter_name_wins_over_a_component_member():
    r = _eliminate("  model C\n    Real v;\n  end C;\n  C c;\n  Real v;",
                   "  c.v = v;\n  v = sin(time);")
    assert r.aliases == {"c.v": Alias(1.0, "v")}
    assert _equations(r.model) == ["v = sin(time)"]


CIRCUIT = (
    "  connector Pin\n    Real v;\n    flow Real i;\n  end Pin;\n"
    "  model R\n    Pin p;\n    Pin n;\n  equation\n    p.v - n.v = p.i;\n    p.i + n.i = 0;\n"
    "  end R;\n"
    "  model S\n    Pin p;\n    Pin n;\n  equation\n    p.v - n.v = sin(time);\n"
    "    p.i + n.i = 0;\n  end S;\n"
    "  model G\n    Pin p;\n  equation\n    p.v = 0;\n  end G;\n"
    "  S s;\n  R r1;\n  R r2;\n  G g;")


def test_a_series_circuit_keeps_one_current_and_the_node_voltages():
    """A source and two unit resistors in series, grounded: every two-pin connection set's
    potential equality and two-term flow sum, and each component's `p.i + n.i = 0`, are
    aliases; the grounded node is the constant 0; the three-pin ground node keeps its sum."""
    r = _eliminate(CIRCUIT, "  connect(s.p, r1.p);\n  connect(r1.n, r2.p);\n"
                            "  connect(r2.n, s.n);\n  connect(s.n, g.p);")
    i = "s.p.i"  # the current into the source at its positive pin
    assert r.aliases == {
        "s.n.i": Alias(-1.0, i), "r1.p.i": Alias(-1.0, i), "r1.n.i": Alias(1.0, i),
        "r2.p.i": Alias(-1.0, i), "r2.n.i": Alias(1.0, i),
        "r1.p.v": Alias(1.0, "s.p.v"), "r2.p.v": Alias(1.0, "r1.n.v"),
        "g.p.v": Alias(1.0, None, 0.0), "s.n.v": Alias(1.0, None, 0.0),
        "r2.n.v": Alias(1.0, None, 0.0),
    }
    assert _names(r.model) == ["s.p.v", "s.p.i", "r1.n.v", "g.p.i"]
    assert _equations(r.model) == [
        "s.p.v - 0.0 = sin(time)", "s.p.v - r1.n.v = -s.p.i", "r1.n.v - 0.0 = -s.p.i",
        "(-s.p.i) + s.p.i + g.p.i = 0.0"]
    assert [e.origin.kind for e in r.model.equations] == [F.OriginKind.DECLARED] * 3 + [
        F.OriginKind.FLOW_SUM]


# ------------------------------------------------------------------ what is not an alias


@pytest.mark.parametrize(("declarations", "equation"), [
    ("  parameter Real k = 2;", "y = k"),          # a parameter is known, not an unknown
    ("  input Real u;", "y = u"),                  # so is a top-level input
    ("  discrete Real u(start = 0);", "y = u"),    # a discrete variable changes at events
    ("  Real u;", "y = 2*u"),                      # a factor other than -1
    ("  Real u;", "y = u + 1"),                    # an offset
])
def test_equations_that_are_not_aliases_are_kept(declarations, equation):
    flat = _flat(declarations + "\n  Real y;", f"  {equation};" + (
        "\n  der(u) = 1;" if "Real u;" in declarations else ""), check=False)
    r = eliminate_aliases(flat)
    assert r.aliases == {}
    assert r.model.equations == flat.equations and r.model.variables == flat.variables


def test_an_alias_with_an_inconsistent_sign_is_kept_as_an_equation():
    r = _eliminate("  Real a;\n  Real b;", "  a = b;\n  a = -b;", check=False)
    assert r.aliases == {"b": Alias(1.0, "a")}
    assert _equations(r.model) == ["a = -a"]


def test_a_second_constant_for_the_same_set_is_kept_for_the_structure_check():
    r = _eliminate("  Real a;\n  Real b;", "  a = 1;\n  a = 2;\n  b = a;", check=False)
    assert r.aliases == {"a": Alias(1.0, None, 1.0), "b": Alias(1.0, None, 1.0)}
    assert _equations(r.model) == ["1.0 = 2"]


# ------------------------------------------------------------------ known defects (reported)


@pytest.mark.xfail(strict=True, reason="alias.py: two constants that meet through a later "
                   "alias are not compared; one is dropped with its equation")
def test_constants_that_meet_through_a_later_alias_keep_the_contradiction():
    r = _eliminate("  Real a;\n  Real b;\n  Real c;\n  Real d;",
                   "  a = 1;\n  b = 2;\n  a = b;\n  c*d = 1;")
    assert {r.aliases["a"].constant, r.aliases["b"].constant} == {1.0, 2.0} or \
        len(_equations(r.model)) == 2


@pytest.mark.xfail(strict=True, reason="alias.py's docstring promises S506 for different fixed "
                   "start values in one alias set; the first one is taken silently")
def test_conflicting_fixed_start_values_in_one_set_are_an_error():
    with pytest.raises(pml.PmlError) as info:
        _eliminate("  Real a(start = 1, fixed = true);\n  Real b(start = 2, fixed = true);",
                   "  a = b;\n  der(a) = -a;")
    assert info.value.code == "S506"
