"""The explicit solution of an ODE after block solution (backend/explicit.py).

Two constructions must agree: the vectorized one for residuals affine in the unknowns
(one substitution, one sparse product, one chain resolution) and the general one (one
symbolic solve per BLT block). Both are checked against the residual itself: the solved
unknowns must make F(x, w) = 0 at random points."""

from __future__ import annotations

import dataclasses

import casadi as ca
import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.backend import explicit as E
from pymodelica_lite.backend import run
from pymodelica_lite.backend.simulate import SimOptions

CHAIN = """
model Chain
  parameter Integer n = 6;
  parameter Real m[n] = {1 + 0.1*i for i in 1:n};
  parameter Real c = 30, d = 0.7;
  Real s[n](each start = 0, each fixed = true), v[n](each start = 0, each fixed = true);
  Real f[n + 1] "force in link k";
  Real a[n];
equation
  f[n + 1] = 0;
  for k in 1:n loop
    f[k] = c*(s[k] - (if k == 1 then 0 else s[k - 1])) + d*(v[k] - (if k == 1 then 0 else v[k - 1]));
    der(s[k]) = v[k];
    der(v[k]) = a[k];
    m[k]*a[k] = f[k + 1] - f[k] - 9.81*m[k];
  end for;
end Chain;
"""

LOOP = """
model SmallLoop "a 2x2 linear algebraic loop between the derivatives"
  Real x(start = 1, fixed = true), y(start = 0, fixed = true);
  Real u, w;
equation
  u + 2*w = x;
  3*u - w = y + time;
  der(x) = -u;
  der(y) = w - y;
end SmallLoop;
"""

NONLINEAR = """
model Nonlinear "z appears nonlinearly in its own equation: no explicit solution"
  Real x(start = 1, fixed = true);
  Real z(start = 1);
equation
  z^3 + z = x;
  der(x) = -z;
end Nonlinear;
"""


def _dae(name: str, source: str):
    return pml.compile(name, source=source).compiled.default.dae


def _residual_at(d, w_expr, rng) -> float:
    w = ca.vertcat(d.xd_sym, d.z_sym)
    f = ca.Function("chk", [d.x_sym, d.p_sym, d.c_sym, d.t],
                    [ca.substitute(d.residual, w, w_expr)])
    x = rng.normal(size=d.x_sym.shape[0])
    p = np.array(d.p_values) * (1 + 0.1 * rng.random(len(d.p_values)))
    return float(np.max(np.abs(np.array(f(x, p, np.zeros(d.c_sym.shape[0]), 0.3)))))


def test_affine_and_general_constructions_agree_and_solve_the_residual(monkeypatch):
    d = _dae("Chain", CHAIN)
    fast = E.explicit_solution(d)
    assert fast is not None
    calls = []
    monkeypatch.setattr(E, "_affine_triangular", lambda *a: calls.append(1))  # -> None
    general = E.explicit_solution(d)
    assert calls and general is not None
    rng = np.random.default_rng(7)
    both = ca.Function("both", [d.x_sym, d.p_sym, d.c_sym, d.t], [fast, general])
    for _ in range(5):
        x = rng.normal(size=d.x_sym.shape[0])
        p = np.array(d.p_values) * (1 + rng.random(len(d.p_values)))
        a, b = both(x, p, np.zeros(d.c_sym.shape[0]), rng.random())
        np.testing.assert_allclose(np.array(a), np.array(b), rtol=1e-12, atol=1e-12)
    assert _residual_at(d, fast, rng) < 1e-9


def test_a_small_linear_loop_takes_the_general_path_and_is_solved():
    d = _dae("SmallLoop", LOOP)
    sol = E.explicit_solution(d)
    assert sol is not None
    assert _residual_at(d, sol, np.random.default_rng(3)) < 1e-9


def test_nonlinear_in_its_own_variable_has_no_explicit_solution():
    assert E.explicit_solution(_dae("Nonlinear", NONLINEAR)) is None


@pytest.mark.parametrize("name,source", [("Chain", CHAIN), ("SmallLoop", LOOP)])
def test_simulation_with_explicit_solution_matches_idas(name, source):
    """The same model through CVODES (explicit) and IDAS (explicit solution disabled), at a
    tight tolerance: IDAS's own first step fails the error test there (the derivatives of
    the algebraic unknowns start at zero), so this also checks the small-first-step retry."""
    model = pml.compile(name, source=source)
    v = model.compiled.default
    assert v.solver == "cvodes"
    cv = model.simulate(stop_time=1, intervals=20, tolerance=1e-10)
    # the same compiled model with the explicit solution disabled (fresh integrators)
    idas = dataclasses.replace(v, explicit_w=None, solver="idas")
    ida = run.simulate(dataclasses.replace(model.compiled, default=idas),
                       SimOptions(stop_time=1, intervals=20, tolerance=1e-9))
    first_steps = {key[3] for key in idas.built.integrators}  # (windows, tol, steps, step0)
    assert ida.stats.solver == "idas" and cv.stats.solver == "cvodes"
    if name == "Chain":  # IDAS's own first step failed here: the retry's step was used
        assert first_steps - {None}, first_steps
    for n in cv.names:
        # two integrators, each within its tolerance of the solution
        np.testing.assert_allclose(cv[n], ida[n], rtol=1e-6, atol=1e-6, err_msg=n)
