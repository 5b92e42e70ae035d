"""Name lookup (frontend/scope.py, spec 5.3 and 7.1, 13.2): small packages as source text,
looked up from the environments of their class instances the way `frontend/flatten.py`
sets them up (a `LookupScope`, a `StructuralEvaluator`, an `InstanceContext`)."""

from __future__ import annotations

import pytest
from frontend_setup import FrontEndSetup

from pymodelica_lite.diagnostics import Span
from pymodelica_lite.errors import InstantiationError, LookupError_
from pymodelica_lite.flat import ir as F
from pymodelica_lite.flat.builtins import BuiltinType
from pymodelica_lite.frontend.flatten import flatten
from pymodelica_lite.frontend.scope import (
    Env,
    LookupScope,
    lookup_class,
    lookup_extends_base,
    lookup_first,
    resolve_global,
    resolve_type,
)
from pymodelica_lite.syntax import ast as A

SOURCE = """
package P
  constant Real k = 1;
  model Resistor
    Real v;
  end Resistor;
  package Q
    constant Real c = 10;
    model T
      Real q;
    end T;
    model Only
    end Only;
  end Q;
  package R
    constant Real c = 20;
    model T
      Real r;
    end T;
  end R;
  model Base
    Real v;
    model Inner
      Real w;
    end Inner;
  end Base;
  model Derived
    extends Base;
    Real k;
  end Derived;
  model Enclosed
    Real x;
  end Enclosed;
  encapsulated model Sealed
    Real x;
  end Sealed;
  model Unqualified
    import P.Q.*;
    import P.R.*;
  end Unqualified;
  model Renaming
    import P.Q.*;
    import T = P.R.T;
  end Renaming;
  model Qualified
    import P.Q.*;
    import P.R.T;
  end Qualified;
  model Shadowed
    import P.Q.*;
    model T
      Real own;
    end T;
  end Shadowed;
  model ExtendsInherited
    extends Base;
    extends Inner;
  end ExtendsInherited;
end P;
"""


class Setup(FrontEndSetup):
    """A library holding SOURCE and the objects `flatten` builds for one flattening."""

    def __init__(self, source: str = SOURCE) -> None:
        super().__init__(source)

    def env(self, name: str) -> Env:
        return self.instance(name).env


SPAN = Span("<test>", 1, 1, 1, 2)


def _name(dotted: str) -> A.Name:
    return A.Name(parts=tuple(dotted.lstrip(".").split(".")), is_global=dotted.startswith("."),
                  span=SPAN)


def _line(source: str, text: str, nth: int = 0) -> int:
    """The line number of the nth line of `source` that contains `text`."""
    return [k for k, ln in enumerate(source.splitlines(), 1) if text in ln][nth]


@pytest.fixture
def s() -> Setup:
    return Setup()


# ---------------------------------------------------------------------------------------
# The order of lookup (spec 5.3.1)


def test_an_iterator_comes_before_every_element(s):
    env = s.env("P.Derived").with_iterator("k", 7)
    found = lookup_first("k", env)
    assert found.is_iterator and found.iterator == 7


def test_a_local_element_hides_the_enclosing_package_constant(s):
    found = lookup_first("k", s.env("P.Derived"))
    assert found.component is not None and found.instance.full_name == "P.Derived"
    assert found.component.clause.type_prefix.variability is A.Variability.CONTINUOUS


def test_inherited_elements_are_found_in_the_derived_class(s):
    found = lookup_first("v", s.env("P.Derived"))
    assert found.component is not None and found.component.name == "v"
    assert lookup_class(_name("Inner"), s.env("P.Derived")).full_name == "P.Base.Inner"


def test_a_name_not_in_the_class_is_found_in_the_enclosing_package(s):
    found = lookup_first("k", s.env("P.Enclosed"))
    assert found.component is not None and found.instance.full_name == "P"
    assert found.component.clause.type_prefix.variability is A.Variability.CONSTANT
    assert lookup_class(_name("Resistor"), s.env("P.Enclosed")).full_name == "P.Resistor"
    # and further out, the library's top level
    assert lookup_class(_name("P.Q.T"), s.env("P.Enclosed")).full_name == "P.Q.T"


def test_encapsulated_stops_lookup_except_for_predefined_types(s):
    env = s.env("P.Sealed")
    assert lookup_first("k", env) is None  # P.k is not visible
    assert lookup_first("Resistor", env) is None
    assert lookup_first("P", env) is None  # not even the top level
    real = lookup_class(_name("Real"), env)
    assert isinstance(real.definition, BuiltinType) and real.full_name == "Real"
    with pytest.raises(LookupError_) as info:
        lookup_class(_name("Resistor"), env)
    assert info.value.code == "L210"
    assert "unknown name 'Resistor'" in info.value.diagnostic.message
    # a global name (leading dot) still starts at the top
    assert lookup_class(_name(".P.Resistor"), env).full_name == "P.Resistor"


# ---------------------------------------------------------------------------------------
# Imports (spec 13.2.1): qualified and renaming before unqualified


def test_unqualified_import_finds_classes_and_constants(s):
    env = s.env("P.Renaming")
    assert lookup_class(_name("Only"), env).full_name == "P.Q.Only"
    found = lookup_first("c", env)
    assert found.component is not None and found.instance.full_name == "P.Q"


def test_renaming_import_comes_before_unqualified(s):
    assert lookup_class(_name("T"), s.env("P.Renaming")).full_name == "P.R.T"


def test_qualified_import_comes_before_unqualified(s):
    assert lookup_class(_name("T"), s.env("P.Qualified")).full_name == "P.R.T"


def test_a_local_class_comes_before_imports(s):
    assert lookup_class(_name("T"), s.env("P.Shadowed")).full_name == "P.Shadowed.T"


def test_a_name_in_two_unqualified_imports_is_ambiguous(s):
    env = s.env("P.Unqualified")
    assert lookup_class(_name("Only"), env).full_name == "P.Q.Only"  # only in one: fine
    with pytest.raises(LookupError_) as info:
        lookup_class(_name("T"), env)
    d = info.value.diagnostic
    assert d.code == "L210" and "'T' is ambiguous" in d.message
    assert "import P.Q.T" in d.hint
    assert [n.message for n in d.notes] == [
        "found in 'P.Q' through this import", "and in 'P.R' through this import"]
    lines = [_line(SOURCE, "import P.Q.*;", 0), _line(SOURCE, "import P.R.*;")]
    assert [n.span.line for n in d.notes] == lines


def test_imports_are_not_inherited():
    src = SOURCE.replace("end P;", """
  model ImportsHere
    import P.Q.Only;
  end ImportsHere;
  model InheritsImport
    extends ImportsHere;
  end InheritsImport;
end P;""")
    s = Setup(src)
    assert lookup_class(_name("Only"), s.env("P.ImportsHere")).full_name == "P.Q.Only"
    with pytest.raises(LookupError_):
        lookup_class(_name("Only"), s.env("P.InheritsImport"))


# ---------------------------------------------------------------------------------------
# Extends clauses (spec 7.1.4) and inherited code (spec 5.6)


def test_extends_names_are_looked_up_without_inherited_elements(s):
    inst = s.instance("P.Derived")  # Inner is inherited from Base ...
    assert lookup_class(_name("Inner"), inst.env).full_name == "P.Base.Inner"
    with pytest.raises(LookupError_) as info:  # ... but not visible to an extends clause
        lookup_extends_base(_name("Inner"), inst.env)
    d = info.value.diagnostic
    assert d.code == "L210" and "unknown name 'Inner'" in d.message
    assert "inherited from 'P.Base'" in d.hint and "extends Base.Inner" in d.hint
    assert lookup_extends_base(_name("Base"), inst.env).full_name == "P.Base"


def test_flattening_a_class_that_extends_an_inherited_class_fails_with_l210(s):
    with pytest.raises(LookupError_) as info:
        flatten(s.library, "P.ExtendsInherited")
    d = info.value.diagnostic
    assert d.code == "L210" and d.span.line == _line(SOURCE, "extends Inner;")


INHERITED_SCOPE = """
package P1
  constant Real k = 1;
  model B
    parameter Real y = k;
    Real z = sin(k*time);
  end B;
end P1;
package P2
  constant Real k = 2;
  model D
    extends P1.B;
    parameter Real own = k;
  end D;
end P2;
"""


def test_inherited_code_keeps_the_scope_of_its_base_class():
    s = Setup(INHERITED_SCOPE)
    flat = flatten(s.library, "P2.D").model
    binding = {v.name: v.binding for v in flat.variables}
    assert binding["y"] == F.Lit(1.0)  # P1.k, where B is written
    assert binding["own"] == F.Lit(2.0)  # P2.k, where D is written
    (eq,) = [e for e in flat.equations if "z" in F.variable_names(e.lhs)]
    assert eq.rhs == F.Call("sin", (F.Binary("*", F.Lit(1.0), F.Var("time")),))


# ---------------------------------------------------------------------------------------
# Short classes (spec 4.5.1): chains followed, modifiers merged outermost first

SHORT = """
package S
  type Length = Real(unit = "m", min = 0, max = 100);
  type Short = Length(max = 5, min = 1);
  type Shorter = Short(max = 3);
  type Vec = Shorter[3];
  connector In = input Real;
  model M
    Shorter a;
    Vec v;
  end M;
end S;
"""


def _value(mod, name):
    expr = mod.sub(name).binding.expr
    match expr:
        case A.IntegerLit(value=v) | A.BoolLit(value=v):
            return v
        case A.RealLit():
            return float(expr.text)
        case A.StringLit(raw=raw):
            return raw
    raise AssertionError(f"not a literal: {expr!r}")


def test_resolve_type_follows_a_chain_and_the_outermost_modifier_wins():
    s = Setup(SHORT)
    ref = lookup_class(_name("Shorter"), s.env("S.M"))
    assert ref.full_name == "S.Shorter"
    rt = resolve_type(ref)
    assert rt.base.full_name == "Real" and rt.named is ref
    assert {n: _value(rt.mod, n) for n in rt.mod.names()} == {
        "max": 3, "min": 1, "unit": "m"}


def test_resolve_type_collects_dimensions_and_causality():
    s = Setup(SHORT)
    env = s.env("S.M")
    vec = resolve_type(lookup_class(_name("Vec"), env))
    assert vec.base.full_name == "Real" and len(vec.dims) == 1
    assert _value(vec.mod, "max") == 3
    inp = resolve_type(lookup_class(_name("In"), env))
    assert inp.causality is A.Causality.INPUT and inp.base.full_name == "Real"


def test_short_class_attributes_reach_the_flat_variables():
    s = Setup(SHORT)
    flat = flatten(s.library, "S.M").model
    a = next(v for v in flat.variables if v.name == "a")
    assert a.attribute("max") == F.Lit(3) and a.attribute("min") == F.Lit(1)
    assert a.attribute("unit") == F.Lit("m")
    assert [v.name for v in flat.variables if v.name.startswith("v[")] == [
        "v[1]", "v[2]", "v[3]"]


def test_a_short_class_defined_by_itself_is_an_error():
    s = Setup("package C\n  type X = X(min = 1);\n  model M\n    X x;\n  end M;\nend C;\n")
    with pytest.raises(InstantiationError) as info:
        flatten(s.library, "C.M")
    d = info.value.diagnostic
    assert d.code == "I312" and "defined in terms of itself" in d.message


# ---------------------------------------------------------------------------------------
# Unknown names and wrong kinds: codes and did-you-mean hints


def test_an_unknown_name_suggests_a_close_one(s):
    with pytest.raises(LookupError_) as info:
        lookup_class(_name("Resistr"), s.env("P.Enclosed"))
    d = info.value.diagnostic
    assert d.code == "L210" and d.message == "unknown name 'Resistr' here"
    assert d.hint == "did you mean 'Resistor'?"


def test_an_unknown_member_names_the_class_and_suggests(s):
    with pytest.raises(LookupError_) as info:
        lookup_class(_name("P.Q.Tt"), s.env("P.Enclosed"))
    d = info.value.diagnostic
    assert d.code == "L210" and d.message == "unknown name 'Tt' in 'P.Q'"
    assert d.hint is not None and "'T'" in d.hint


def test_an_unknown_top_level_name(write_tree, make_library):
    lib = make_library(write_tree({"P.mo": SOURCE}))
    with pytest.raises(LookupError_) as info:
        resolve_global(("Pp", "Resistor"), LookupScope(lib), None)
    d = info.value.diagnostic
    assert d.code == "L210" and d.message == "unknown name 'Pp' at the top level of the library"
    assert d.hint == "did you mean 'P'?"


def test_an_unknown_top_level_name_suggests_a_class_added_as_source():
    s = Setup()
    with pytest.raises(LookupError_) as info:
        resolve_global(("Pp", "Resistor"), s.scope, None)
    assert info.value.diagnostic.hint == "did you mean 'P'?"


def test_a_component_used_as_a_class_is_l213(s):
    with pytest.raises(LookupError_) as info:
        lookup_class(_name("k"), s.env("P.Enclosed"))
    assert info.value.code == "L213" and "is not a class" in info.value.diagnostic.message
    with pytest.raises(LookupError_) as info:
        lookup_class(_name("P.Q.c"), s.env("P.Enclosed"))
    assert info.value.code == "L213" and "'P.Q.c' is a component" in info.value.diagnostic.message


def test_a_member_of_a_predefined_type_is_l211(s):
    with pytest.raises(LookupError_) as info:
        lookup_class(_name("Real.x"), s.env("P.Enclosed"))
    assert info.value.code == "L211"


def test_an_unknown_type_in_a_declaration_fails_flattening_with_its_span():
    s = Setup("package U\n  model Res\n  end Res;\n  model M\n    Rse r;\n  end M;\nend U;\n")
    with pytest.raises(LookupError_) as info:
        flatten(s.library, "U.M")
    d = info.value.diagnostic
    assert d.code == "L210" and d.hint == "did you mean 'Res'?"
    assert (d.span.line, d.span.col) == (5, 5)
