"""Overdetermined connectors and virtual connection graphs (spec 9.4) on a small library of
our own: a planar orientation record `Orient` (cos and sin of an angle: two variables, one
degree of freedom, so its equalityConstraint has one residue), torsion springs that are
required branches, a fixed frame that is a definite root and inertias that are potential
roots, connected in loops. Results against closed forms: an inertia between two springs
that close a loop through the fixed frame oscillates at sqrt((k1 + k2)/J)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.diagnostics import PmlError
from pymodelica_lite.flat import ir as F

LIB = """
package Od
  record Orient "a planar orientation: cos and sin of the angle (redundant)"
    Real c;
    Real s;
    function equalityConstraint
      input Orient R1;
      input Orient R2;
      output Real residue[1];
    algorithm
      residue := {R1.c*R2.s - R1.s*R2.c};  // the sine of the relative angle
    end equalityConstraint;
  end Orient;

  function rotate "R rotated by the angle phi"
    input Orient R;
    input Real phi;
    output Orient Rb;
  algorithm
    Rb := Orient(c = R.c*cos(phi) - R.s*sin(phi), s = R.s*cos(phi) + R.c*sin(phi));
  end rotate;

  connector Flange
    Orient R;
    flow Real tau;
  end Flange;

  model Fixed
    Flange flange;
  equation
    Connections.root(flange.R);
    flange.R = Orient(1, 0);
  end Fixed;

  model Spring "a torsion spring: its angle phi is the rotation from a to b"
    parameter Real k = 1;
    parameter Real phi_start = 0;
    parameter Boolean fixed_start = false;
    Flange a, b;
    Real phi(start = phi_start, fixed = fixed_start, stateSelect = StateSelect.prefer);
    Real tau;
    Real fromA "1 where the orientation is passed from a to b";
  equation
    Connections.branch(a.R, b.R);
    if Connections.rooted(a.R) then
      b.R = rotate(a.R, phi);
      fromA = 1;
    else
      a.R = rotate(b.R, -phi);
      fromA = 0;
    end if;
    tau = k*phi;
    b.tau = tau;
    a.tau = -tau;
  end Spring;

  model Inertia "a rotor: its own angle only where it is the root"
    parameter Real J = 1;
    parameter Integer priority = 0;
    Flange flange;
    Real phi "the angle where it is the root, else 0";
    Real w(start = 0, fixed = true);
    Real root;
  equation
    Connections.potentialRoot(flange.R, priority = priority);
    if Connections.isRoot(flange.R) then
      flange.R = Orient(cos(phi), sin(phi));
      root = 1;
    else
      phi = 0;
      root = 0;
    end if;
    w = flange.R.c*der(flange.R.s) - flange.R.s*der(flange.R.c);
    J*der(w) = flange.tau;
  end Inertia;

  model Loop "an inertia between two springs that both end at the fixed frame"
    parameter Real k1 = 3, k2 = 1, J = 0.5;
    Fixed f;
    Spring s1(k = k1, phi_start = 0.2, fixed_start = true), s2(k = k2);
    Inertia m(J = J);
  equation
    connect(f.flange, s1.a);
    connect(s1.b, m.flange);
    connect(m.flange, s2.a);
    connect(s2.b, f.flange);
  end Loop;

  model TwoRoots "the loop with two fixed frames (two definite roots in one graph)"
    parameter Real k1 = 3, k2 = 1, J = 0.5;
    Fixed f1, f2;
    Spring s1(k = k1, phi_start = 0.2, fixed_start = true), s2(k = k2);
    Inertia m(J = J);
  equation
    connect(f1.flange, s1.a);
    connect(s1.b, m.flange);
    connect(m.flange, s2.a);
    connect(s2.b, f2.flange);
  end TwoRoots;

  model FreeRotors "two inertias joined by a spring, no fixed frame"
    parameter Integer p1 = 1, p2 = 0;
    Inertia m1(J = 2, priority = p1, w(start = 0.5)), m2(J = 1, priority = p2);
    Spring s(k = 4, phi_start = 0.1, fixed_start = true);
  equation
    connect(m1.flange, s.a);
    connect(s.b, m2.flange);
  end FreeRotors;
end Od;
"""


def _compile(name: str, extra: str = "") -> pml.Model:
    return pml.compile("Od." + name, source=LIB.replace("end Od;", extra + "end Od;"))


def _flatten(name: str, extra: str = "") -> F.FlatModel:
    return pml.flatten("Od." + name, source=LIB.replace("end Od;", extra + "end Od;"))


def _constraints(flat: F.FlatModel) -> list[F.FlatEquation]:
    return [e for e in flat.equations if isinstance(e, F.FlatEquation)
            and "equalityConstraint" in e.origin.detail]


def test_a_loop_is_broken_by_one_equality_constraint():
    flat = _flatten("Loop")
    broken = _constraints(flat)
    # the BFS from the root f reaches m through s1 first: the connect m -- s2.a is broken
    assert [e.origin.detail for e in broken] == ["equalityConstraint(m.flange.R, s2.a.R)"]
    equalities = {e.origin.detail for e in flat.equations
                  if e.origin.kind is F.OriginKind.CONNECT_EQUALITY}
    assert "m.flange.R.c = s2.a.R.c" not in equalities
    assert "s1.b.R.c = m.flange.R.c" in equalities


@pytest.mark.slow
def test_inertia_in_a_loop_of_springs_oscillates_at_the_summed_stiffness():
    r = _compile("Loop").simulate(stop_time=3.0, tolerance=1e-9, intervals=300)
    omega = math.sqrt((3 + 1)/0.5)
    np.testing.assert_allclose(r["s1.phi"], 0.2*np.cos(omega*r.time), atol=2e-6)
    np.testing.assert_allclose(r["s2.phi"], -r["s1.phi"], atol=1e-8)  # the loop closes
    # the orientations passed along the tree are unit vectors, the inertia is no root,
    # s2 passes its orientation from b (nearer the root) to a
    assert np.allclose(r["m.flange.R.c"]**2 + r["m.flange.R.s"]**2, 1.0, atol=1e-8)
    assert np.all(r["m.root"] == 0) and np.all(r["s1.fromA"] == 1) and np.all(r["s2.fromA"] == 0)
    np.testing.assert_allclose(r["m.w"], -0.2*omega*np.sin(omega*r.time), atol=2e-5)


@pytest.mark.slow
def test_two_definite_roots_in_one_graph_are_two_trees():
    flat = _flatten("TwoRoots")
    assert len(_constraints(flat)) == 1
    r = _compile("TwoRoots").simulate(stop_time=2.0, tolerance=1e-9, intervals=200)
    omega = math.sqrt((3 + 1)/0.5)
    np.testing.assert_allclose(r["s1.phi"], 0.2*np.cos(omega*r.time), atol=2e-6)
    # f2 is the root of the tree of s2: s2 passes the orientation from b to a
    assert np.all(r["s2.fromA"] == 0)


@pytest.mark.slow
@pytest.mark.parametrize(("p1", "p2", "root"), [(1, 0, "m2"), (0, 1, "m1"), (0, 0, "m1")])
def test_the_potential_root_of_lowest_priority_is_selected(p1: int, p2: int, root: str):
    source = LIB.replace("parameter Integer p1 = 1, p2 = 0;",
                         f"parameter Integer p1 = {p1}, p2 = {p2};")
    r = pml.compile("Od.FreeRotors", source=source).simulate(stop_time=2.0, tolerance=1e-9,
                                                            intervals=200)
    other = "m1" if root == "m2" else "m2"
    assert np.all(r[f"{root}.root"] == 1) and np.all(r[f"{other}.root"] == 0)
    # free-free rotors: the spring angle (m2's minus m1's) oscillates at
    # sqrt(k (1/J1 + 1/J2)) from 0.1 with the rate w2 - w1 = -0.5; the total angular
    # momentum J1 w1 + J2 w2 = 2*0.5 stays
    omega = math.sqrt(4*(1/2 + 1/1))
    t = r.time
    np.testing.assert_allclose(r["s.phi"], 0.1*np.cos(omega*t) - 0.5/omega*np.sin(omega*t),
                               atol=2e-6)
    np.testing.assert_allclose(2*r["m1.w"] + r["m2.w"], 1.0, atol=1e-6)


# ---------------------------------------------------------------------------------------
# Wrong uses: F420, in the user's names


def _error(name: str, extra: str, lib: str = LIB) -> PmlError:
    with pytest.raises(PmlError) as info:
        pml.flatten("Od." + name, source=lib.replace("end Od;", extra + "end Od;"))
    return info.value


def _line_of(text: str, extra: str) -> int:
    source = LIB.replace("end Od;", extra + "end Od;")
    return next(k for k, line in enumerate(source.splitlines(), 1) if text in line)


def test_a_graph_without_a_root_is_refused():
    lib = LIB.replace("Connections.potentialRoot(flange.R, priority = priority);", "")
    err = _error("Bad", """
  model Bad
    Inertia m1, m2;
    Spring s;
  equation
    connect(m1.flange, s.a);
    connect(s.b, m2.flange);
  end Bad;
""", lib)
    d = err.diagnostic
    assert d.code == "F420"
    assert "has no root" in d.message and "'m1.flange.R'" in d.message


def test_a_loop_of_branches_alone_is_refused():
    extra = """
  model Twisted "a branch back from b to a closes a loop no connect can break"
    Flange a, b;
  equation
    Connections.branch(a.R, b.R);
    Connections.branch(b.R, a.R);
    a.R = b.R;
    a.tau + b.tau = 0;
  end Twisted;
  model Bad
    Fixed f;
    Twisted t;
  equation
    connect(f.flange, t.a);
  end Bad;
"""
    d = _error("Bad", extra).diagnostic
    assert d.code == "F420"
    assert "Connections.branch(t.b.R, t.a.R) closes a loop of branches" in d.message
    assert d.span.line == _line_of("Connections.branch(b.R, a.R)", extra)


def test_two_definite_roots_joined_by_branches_only_are_refused():
    err = _error("Bad", """
  model Bad
    Fixed f1, f2;
    Spring s;
  equation
    Connections.branch(f1.flange.R, f2.flange.R);
    connect(f1.flange, s.a);
  end Bad;
""")
    d = err.diagnostic
    assert d.code == "F420"
    assert "'f1.flange.R' and 'f2.flange.R' are both definite roots" in d.message


def test_rooted_without_its_branch_is_refused():
    err = _error("Bad", """
  model Half
    Flange a;
    Real x;
  equation
    Connections.potentialRoot(a.R);
    x = if Connections.rooted(a.R) then 1 else 0;
    a.R = Orient(1, 0);
  end Half;
  model Bad
    Half h;
  end Bad;
""")
    d = err.diagnostic
    assert d.code == "F420"
    assert "Connections.rooted(h.a.R) needs exactly one Connections.branch(h.a.R, ...)" \
        in d.message


def test_graph_statements_are_refused_in_when_equations():
    err = _error("Bad", """
  model Bad
    Fixed f;
  equation
    when time > 1 then
      Connections.root(f.flange.R);
    end when;
  end Bad;
""")
    assert err.diagnostic.code == "F420"
    assert "when-equation" in err.diagnostic.message


def test_connector_balance_counts_an_overdetermined_record_as_its_residue():
    # Flange has R (two variables, one residue) and one flow: balanced; without the
    # equalityConstraint R counts two and the connector is refused
    lib = LIB.replace("""    function equalityConstraint
      input Orient R1;
      input Orient R2;
      output Real residue[1];
    algorithm
      residue := {R1.c*R2.s - R1.s*R2.c};  // the sine of the relative angle
    end equalityConstraint;
""", "")
    with pytest.raises(PmlError) as info:
        pml.flatten("Od.Loop", source=lib)
    d = info.value.diagnostic
    assert d.code == "F411" and "1 flow variable and 2 potential variables" in d.message


@pytest.mark.slow
def test_graph_queries_are_answered_in_algorithms_and_bindings():
    r = _compile("Probe", """
  model Probe
    extends Loop;
    Real a;
    parameter Real p = if Connections.isRoot(m.flange.R) then 1 else 2;
  algorithm
    a := if Connections.isRoot(f.flange.R) then 1 else 0;
  end Probe;
""").simulate(stop_time=0.1)
    assert np.all(r["a"] == 1) and np.all(r["p"] == 2)
