"""Linear models against their closed-form solutions: RC discharge, an undamped harmonic
oscillator (with its energy), and a damped three-mass chain against the eigen-solution of the
system matrix written down by hand from the physics (not read back from pml)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from e2e_models import compile_model, model_file

from pymodelica_lite import cli
from pymodelica_lite.compare import read_csv


def test_rc_discharge_matches_exponential():
    m = compile_model("RCDischarge")
    r = m.simulate(stop_time=2, tolerance=1e-8, intervals=200)
    R, C, v0 = 2.0, 0.25, 5.0
    exact = v0*np.exp(-r.time/(R*C))
    assert r.time[0] == 0 and r.time[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(r["v"], exact, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["i"], exact/R, rtol=1e-6, atol=1e-9)


def test_rc_discharge_with_changed_parameters():
    """Parameters are inputs of the compiled model: a new R and v0 give the new solution."""
    m = compile_model("RCDischarge")
    r = m.simulate(stop_time=2, tolerance=1e-8, intervals=100, parameters={"R": 4.0, "v0": 1.5})
    np.testing.assert_allclose(r["v"], 1.5*np.exp(-r.time/(4.0*0.25)), rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["i"], r["v"]/4.0, rtol=1e-9)


def test_harmonic_oscillator_matches_cos_sin_and_conserves_energy():
    m = compile_model("HarmonicOscillator")
    mass, c, x0, v0 = 0.5, 8.0, 0.1, 0.3
    w = np.sqrt(c/mass)
    r = m.simulate(stop_time=10, tolerance=1e-8, intervals=1000)  # about 6.4 periods
    t = r.time
    np.testing.assert_allclose(r["x"], x0*np.cos(w*t) + v0/w*np.sin(w*t), atol=2e-6)
    np.testing.assert_allclose(r["v"], -x0*w*np.sin(w*t) + v0*np.cos(w*t), atol=1e-5)
    e0 = 0.5*mass*v0**2 + 0.5*c*x0**2
    energy = 0.5*mass*r["v"]**2 + 0.5*c*r["x"]**2  # computed here, not taken from r["E"]
    assert np.max(np.abs(energy - e0)) < 1e-5*e0
    # E is an algebraic unknown of the DAE, consistent with x and v to the tolerance
    np.testing.assert_allclose(r["E"], energy, rtol=1e-6)


def _chain_matrix() -> tuple[np.ndarray, np.ndarray]:
    """dz/dt = A z for z = (s1, s2, s3, v1, v2, v3), from Newton's law of each mass:
    wall -(c1, d1)- m1 -(c2, d2)- m2 -(c3, d3)- m3; and z(0)."""
    m = np.diag([1.0, 2.0, 0.5])
    c1, c2, c3 = 40.0, 25.0, 10.0
    d1, d2, d3 = 0.8, 0.5, 0.3
    K = np.array([[c1 + c2, -c2, 0], [-c2, c2 + c3, -c3], [0, -c3, c3]])
    D = np.array([[d1 + d2, -d2, 0], [-d2, d2 + d3, -d3], [0, -d3, d3]])
    Minv = np.linalg.inv(m)
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Minv @ K, -Minv @ D]])
    z0 = np.array([0.1, -0.05, 0.2, 0.0, 0.4, -0.1])
    return A, z0


def test_damped_chain_matches_eigen_solution():
    A, z0 = _chain_matrix()
    lam, V = np.linalg.eig(A)
    coef = np.linalg.solve(V, z0)
    m = compile_model("DampedChain")
    r = m.simulate(stop_time=5, tolerance=1e-8, intervals=500)
    t = r.time
    z = (V @ (coef[:, None]*np.exp(lam[:, None]*t[None, :]))).real  # (6, n)
    # the matrix exponential gives the same truth a second way
    np.testing.assert_allclose(scipy.linalg.expm(A*t[-1]) @ z0, z[:, -1], atol=1e-12)
    assert np.all(lam.real < 0)  # damped: every mode decays
    for k, name in enumerate(("s1", "s2", "s3", "v1", "v2", "v3")):
        np.testing.assert_allclose(r[name], z[k], atol=2e-6, err_msg=name)
    # the link forces follow from the same states
    np.testing.assert_allclose(r["f1"], -40*z[0] - 0.8*z[3], atol=1e-4)
    assert set(m.states) == {"s1", "s2", "s3", "v1", "v2", "v3"}


def test_rc_discharge_through_the_cli(tmp_path, capsys):
    """`pml simulate` with the model's experiment annotation (StopTime = 2, Interval =
    0.01), then with --stop-time overriding it; the CSV it writes holds the exponential."""
    out = tmp_path / "rc.csv"
    assert cli.main(["simulate", "RCDischarge", "--file", str(model_file("RCDischarge")),
                     "-o", str(out), "--no-cache"]) == 0
    assert "RCDischarge" in capsys.readouterr().out
    header, data = read_csv(out)
    assert header[0] == "time" and {"v", "i"} <= set(header)
    t, v = data[:, 0], data[:, header.index("v")]
    assert len(t) == 201 and t[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(v, 5.0*np.exp(-t/0.5), rtol=1e-6, atol=1e-9)
    assert cli.main(["simulate", "RCDischarge", "--file", str(model_file("RCDischarge")),
                     "-o", str(out), "--stop-time", "1", "--no-cache"]) == 0
    header, data = read_csv(out)
    assert data[-1, 0] == pytest.approx(1.0) and len(data) == 101
