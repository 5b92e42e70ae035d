"""Class instances (frontend/instance.py, spec 7): element tables (order, redeclarations),
modification precedence, conditional components and array dimensions evaluated from
parameters, through `InstanceContext` with a `StructuralEvaluator` (as
`frontend/flatten.py` builds them) and through `flatten`."""

from __future__ import annotations

import pytest
from frontend_setup import FrontEndSetup

from pymodelica_lite.errors import InstantiationError
from pymodelica_lite.flat import ir as F
from pymodelica_lite.frontend.flatten import flatten
from pymodelica_lite.frontend.library import Library
from pymodelica_lite.frontend.parse_cache import ParseCache
from pymodelica_lite.frontend.scope import (
    ClassElement,
    ComponentElement,
)

SOURCE = """
package P
  model Base
    parameter Real k = 1;
    Real a;
    Real b;
  end Base;
  model Derived
    Real c;
    extends Base;
    model Local
    end Local;
    Real d;
  end Derived;
  model Small
    parameter Real r = 1;
  end Small;
  model Large
    extends Small;
    parameter Real extra = 2;
  end Large;
  model Other
    parameter Real z = 0;
  end Other;
  model Holder
    replaceable Small s constrainedby Small;
    Small fixed;
  end Holder;
  model Redeclared
    Holder h(redeclare Large s(extra = 5));
  end Redeclared;
  model Replaced
    extends Holder(redeclare Large s);
  end Replaced;
  model Middle
    Base b(k = 2);
  end Middle;
  model Outer
    Middle m(b(k = 3));
  end Outer;
  model ViaExtends
    extends Base(k = 4);
  end ViaExtends;
  model ViaExtendsAndOuter
    ViaExtends v(k = 6);
  end ViaExtendsAndOuter;
  model FinalK
    Base b(final k = 7);
  end FinalK;
  model Conditional
    parameter Boolean use = false;
    Real x if use;
    Real y if not use;
  end Conditional;
  model Sized
    parameter Integer n = 3;
    parameter Integer m = n + 1;
    Real v[n];
    Real w[n, 2*m];
    Base arr[n - 1](each k = 9);
  end Sized;
end P;
"""


class Setup(FrontEndSetup):
    """A library holding SOURCE and the objects `flatten` builds for one flattening."""

    def __init__(self, source: str = SOURCE) -> None:
        super().__init__(source)


def _flat(name: str, modifiers=None, source: str = SOURCE) -> F.FlatModel:
    lib = Library((), ParseCache(None))
    lib.add_source(source, "P.mo")
    return flatten(lib, name, modifiers).model


def _bindings(flat: F.FlatModel) -> dict[str, F.Expr | None]:
    return {v.name: v.binding for v in flat.variables}


@pytest.fixture
def s() -> Setup:
    return Setup()


# ---------------------------------------------------------------------------------------
# Element tables


def test_inherited_elements_come_first_then_local_components(s):
    """Local classes first (a base-class name may refer to them), then the inherited
    elements, then the local components in their order."""
    inst = s.instance("P.Derived")
    assert inst.element_names() == ["Local", "k", "a", "b", "c", "d"]
    assert isinstance(inst.element("Local"), ClassElement)
    assert all(isinstance(inst.element(n), ComponentElement) for n in "kabcd")
    flat = _flat("P.Derived")
    assert [v.name for v in flat.variables] == ["k", "a", "b", "c", "d"]
    assert {v.name: v.declared_in for v in flat.variables} == {
        "k": "Base", "a": "Base", "b": "Base", "c": "Derived", "d": "Derived"}


def test_an_inherited_element_keeps_the_environment_of_its_base(s):
    inst = s.instance("P.Derived")
    assert inst.element("a").env.code.name == "Base"
    assert inst.element("c").env is inst.env


def test_a_redeclaration_replaces_the_component(s):
    holder = s.instance("P.Redeclared").component("h").instance()
    sub = holder.component("s")
    assert sub.element.redeclared and sub.element.original is not None
    assert sub.type.base.full_name == "P.Large"
    assert holder.component("fixed").type.base.full_name == "P.Small"
    assert sub.instance().element_names() == ["r", "extra"]
    assert _bindings(_flat("P.Redeclared"))["h.s.extra"] == F.Lit(5.0)


def test_a_redeclaration_in_an_extends_clause(s):
    inst = s.instance("P.Replaced")
    assert inst.element_names() == ["s", "fixed"]
    assert inst.component("s").type.base.full_name == "P.Large"
    assert {v.name for v in _flat("P.Replaced").variables} == {
        "s.r", "s.extra", "fixed.r"}


def test_a_class_redeclaration_replaces_the_local_class():
    src = SOURCE.replace("end P;", """
  model WithClass
    replaceable model Part = Small;
    Part part;
  end WithClass;
  model ClassRedeclared
    WithClass w(redeclare model Part = Large(extra = 3));
  end ClassRedeclared;
end P;""")
    s = Setup(src)
    w = s.instance("P.ClassRedeclared").component("w").instance()
    assert w.element("Part").redeclared
    assert w.component("part").type.base.full_name == "P.Large"
    assert _bindings(_flat("P.ClassRedeclared", source=src))["w.part.extra"] == F.Lit(3.0)
    assert {v.name for v in _flat("P.WithClass", source=src).variables} == {"part.r"}


def test_redeclaring_a_non_replaceable_component_is_i310():
    src = SOURCE.replace("end P;", """
  model Bad
    Holder h(redeclare Large fixed);
  end Bad;
end P;""")
    with pytest.raises(InstantiationError) as info:
        _flat("P.Bad", source=src)
    d = info.value.diagnostic
    assert d.code == "I310" and "'fixed' is not replaceable" in d.message


def test_a_replacement_that_is_not_plug_compatible_is_i311():
    src = SOURCE.replace("end P;", """
  model Bad
    Holder h(redeclare Other s);
  end Bad;
end P;""")
    with pytest.raises(InstantiationError) as info:
        _flat("P.Bad", source=src)
    d = info.value.diagnostic
    assert d.code == "I311" and "'r'" in d.hint and "missing" in d.hint


# ---------------------------------------------------------------------------------------
# Modification precedence (spec 7.2.4: the outer modification wins)


def test_the_outermost_modification_wins(s):
    assert _bindings(_flat("P.Middle"))["b.k"] == F.Lit(2.0)
    assert _bindings(_flat("P.Outer"))["m.b.k"] == F.Lit(3.0)
    middle = s.instance("P.Outer").component("m").instance()
    k = middle.component("b").instance().component("k")
    assert k.mod.binding.expr.value == 3  # m(b(k = 3)) over b(k = 2) over k = 1


def test_an_extends_modifier_and_an_outer_one(s):
    assert _bindings(_flat("P.ViaExtends"))["k"] == F.Lit(4.0)
    assert _bindings(_flat("P.ViaExtendsAndOuter"))["v.k"] == F.Lit(6.0)


def test_top_level_modifiers_win_over_the_declarations():
    assert _bindings(_flat("P.Outer", {"m.b.k": 8.5}))["m.b.k"] == F.Lit(8.5)


def test_a_final_modification_cannot_be_changed_again():
    src = SOURCE.replace("end P;", """
  model Again
    FinalK f(b(k = 8));
  end Again;
end P;""")
    assert _bindings(_flat("P.FinalK", source=src))["b.k"] == F.Lit(7.0)
    with pytest.raises(InstantiationError) as info:
        _flat("P.Again", source=src)
    assert info.value.code == "I301" and "final" in info.value.diagnostic.message


def test_modifying_an_unknown_element_is_i303_with_a_suggestion():
    src = SOURCE.replace("end P;", """
  model Typo
    Base b(kk = 2);
  end Typo;
end P;""")
    with pytest.raises(InstantiationError) as info:
        _flat("P.Typo", source=src)
    d = info.value.diagnostic
    assert d.code == "I303" and d.message == "'kk' is not an element of 'P.Base'"
    assert d.hint == "did you mean 'k'?"


# ---------------------------------------------------------------------------------------
# Conditional components (spec 4.4.5) and array dimensions (spec 10.1)


def test_a_conditional_component_is_disabled_by_a_false_condition(s):
    inst = s.instance("P.Conditional")
    assert inst.component("x").enabled is False
    assert inst.component("y").enabled is True
    assert [v.name for v in _flat("P.Conditional").variables] == ["use", "y"]
    assert [v.name for v in _flat("P.Conditional", {"use": True}).variables] == ["use", "x"]


def test_a_condition_that_is_not_boolean_is_i306():
    src = SOURCE.replace("Real x if use;", "Real x if 1;")
    with pytest.raises(InstantiationError) as info:
        _flat("P.Conditional", source=src)
    assert info.value.code == "I306" and "must be a Boolean" in info.value.diagnostic.message


def test_array_dimensions_are_evaluated_from_parameters(s):
    inst = s.instance("P.Sized")
    assert inst.component("v").dims == (3,)
    assert inst.component("w").dims == (3, 8)
    arr = inst.component("arr")
    assert arr.dims == (2,) and arr.indices() == [(1,), (2,)]
    assert arr.instance((2,)).path == "arr[2]"
    flat = _flat("P.Sized")
    names = [v.name for v in flat.variables]
    assert [n for n in names if n.startswith("v[")] == ["v[1]", "v[2]", "v[3]"]
    assert len([n for n in names if n.startswith("w[")]) == 24
    assert _bindings(flat)["arr[2].k"] == F.Lit(9.0)  # each
    # the sizes are structural: changing n flattens another model
    assert {"n", "m"} <= set(flat.structural_parameters)
    smaller = [v.name for v in _flat("P.Sized", {"n": 1}).variables]
    assert [n for n in smaller if n[0] in "vwa" and "[" in n] == ["v[1]", "w[1,1]", "w[1,2]",
                                                                 "w[1,3]", "w[1,4]"]


def test_an_array_size_that_is_not_a_parameter_is_an_error():
    src = SOURCE.replace("Real v[n];", "Real t = time;\n    Real v[t];")
    with pytest.raises(InstantiationError) as info:
        _flat("P.Sized", source=src)
    d = info.value.diagnostic
    assert d.code == "I306" and "'t' is not a parameter" in d.message


def test_a_negative_array_size_is_i308():
    with pytest.raises(InstantiationError) as info:
        _flat("P.Sized", {"n": -1})
    assert info.value.code == "I308"


@pytest.mark.parametrize("last, same", [("x", True), ("2*x", False)])
def test_two_declarations_of_one_name_with_a_5000_term_binding_are_compared(last, same):
    # found by the mutation fuzzer (issue 9 §5): comparing the two declarations recursed
    # through the dataclasses' __eq__ and raised RecursionError
    import pymodelica_lite as pml

    long = " + ".join(["x"] * 5_000)
    src = (f"model Twice\n  Real x = 1;\n  Real y = {long};\n  Real y = {long} + {last};\n"
           "end Twice;\n").replace(f"{long};", f"{long} + x;", 1)
    if same:
        assert {v.name for v in pml.flatten("Twice", source=src).variables} >= {"x", "y"}
    else:
        with pytest.raises(InstantiationError) as e:
            pml.flatten("Twice", source=src)
        assert e.value.diagnostics[0].code == "I313"


@pytest.mark.parametrize("levels", [1000, 12_000])
def test_modifications_nested_past_the_limit_are_refused_at_once(levels):
    # found by the mutation fuzzer (issue 9 §5): `Real abs(abs(...(y)...))` is a
    # modification nested 12,000 levels deep; building its Mod raised RecursionError
    import pymodelica_lite as pml
    from pymodelica_lite.frontend.modifiers import MAX_NESTING

    src = ("model Nested\n  Real " + "a(" * levels + "b" + ")" * levels +
           ";\nequation\n  a = 1;\nend Nested;\n")
    with pytest.raises(InstantiationError) as e:
        pml.flatten("Nested", source=src)
    d = e.value.diagnostics[0]
    if levels > MAX_NESTING:
        assert (d.code, d.message) == ("I307", f"this modification is nested more than "
                                               f"{MAX_NESTING} levels deep, more than pml handles")
        assert d.span.line == 2
    else:  # within the limit: the ordinary diagnostic of the innermost modifier
        assert d.code == "I303" and "'a' is not an attribute of Real" in d.message
