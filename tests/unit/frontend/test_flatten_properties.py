"""Properties of flattening: deterministic text, and independence of class names
(renaming classes consistently changes nothing but the names)."""

from __future__ import annotations

import keyword
import re

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pymodelica_lite.flat.printer import print_flat
from pymodelica_lite.frontend.flatten import flatten
from pymodelica_lite.frontend.library import Library, search_path
from pymodelica_lite.frontend.parse_cache import ParseCache
from pymodelica_lite.syntax.parser import KEYWORDS

TEMPLATE = """
package {Pkg}
  connector {Pin}
    Real v;
    flow Real i;
  end {Pin};
  partial model {TwoPin}
    {Pin} p, n;
    Real u;
  equation
    u = p.v - n.v;
    p.i + n.i = 0;
  end {TwoPin};
  model {Res}
    extends {TwoPin};
    parameter Real R = 2;
  equation
    u = R * p.i;
  end {Res};
  model {Cap}
    extends {TwoPin};
    parameter Real C = 1e-3;
  equation
    C * der(u) = p.i;
  end {Cap};
  function {Half}
    input Real x;
    output Real y;
  algorithm
    y := x / 2;
  end {Half};
  model {Top}
    replaceable {Res} r constrainedby {TwoPin};
    {Cap} c[2](each C = 2e-3);
    {Pin} ground;
    Real w = {Half}(c[1].u);
  equation
    connect(r.n, c[1].p);
    connect(c[1].n, c[2].p);
    connect(c[2].n, r.p);
    connect(ground, r.p);
    ground.v = 0;
  end {Top};
end {Pkg};
"""
ROLES = ("Pkg", "Pin", "TwoPin", "Res", "Cap", "Half", "Top")
BASE = {r: r for r in ROLES}


def _flat_text(tmp_path, names: dict[str, str]) -> str:
    d = tmp_path / "_".join(names.values())
    d.mkdir(parents=True, exist_ok=True)
    (d / f"{names['Pkg']}.nmo").write_text(TEMPLATE.format(**names), encoding="utf-8")
    lib = Library(search_path([d], cwd=d), ParseCache(None))
    return print_flat(flatten(lib, f"{names['Pkg']}.{names['Top']}").model)


def _back(text: str, names: dict[str, str]) -> str:
    inverse = {v: k for k, v in names.items()}
    return re.sub(r"\b(" + "|".join(map(re.escape, inverse)) + r")\b",
                  lambda m: inverse[m.group(1)], text)


_ident = st.from_regex(r"[A-Z][A-Za-z0-9_]{0,8}", fullmatch=True).filter(
    lambda s: s not in KEYWORDS and not keyword.iskeyword(s)
    and s not in ("Real", "Integer", "Boolean", "String", "StateSelect", "R", "C"))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(_ident, min_size=len(ROLES), max_size=len(ROLES), unique=True))
def test_renaming_classes_changes_only_names(tmp_path, new_names):
    names = dict(zip(ROLES, new_names))
    baseline = _flat_text(tmp_path, BASE)
    renamed = _flat_text(tmp_path, names)
    assert _back(renamed, names) == baseline


def test_flattening_twice_gives_identical_text(tmp_path):
    first = _flat_text(tmp_path, BASE)
    assert _flat_text(tmp_path, BASE) == first
    # and the text holds what the template promises
    assert "r.u = r.R * r.p.i;" in first
    assert "c[2].C = 0.002" in first
    assert "  Real w;" in first and "w = Pkg.Half(c[1].u);  // binding" in first
    assert "ground.i = 0.0;  // unconnected flow" in first  # top-level connector (spec 9.2)
