"""`pml dump --stage=structure` and `--stage=dae`, end to end through the command line: a
Cartesian pendulum (index 3: the constraint differentiated twice) and a plain ODE with
aliases (nothing differentiated). The key content is checked line by line; the timings
line, which changes from run to run, only for its presence."""

from __future__ import annotations

from pathlib import Path

import pytest

from pymodelica_lite import cli

PENDULUM = """model Pendulum
  parameter Real L = 1;
  parameter Real g = 9.81;
  Real x(start = 1, fixed = true);
  Real y(start = 0);
  Real vx(start = 0, fixed = true);
  Real vy;
  Real lam;
  Real xa;
equation
  der(x) = vx;
  der(y) = vy;
  der(vx) = -lam*x;
  der(vy) = -lam*y - g;
  x^2 + y^2 = L^2;
  xa = -x;
end Pendulum;
"""

DECAY = """model Decay
  parameter Real k = 2;
  Real x(start = 3, fixed = true);
  Real y;
  Real z;
  Real w;
equation
  der(x) = -k*x;
  y = x;
  z + y = 1;
  w + y = 0;
end Decay;
"""


@pytest.fixture(autouse=True)
def _isolated(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "pml-cache"))
    for var in ("PML_PATH", "PML_DEBUG", "PML_NO_CACHE"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.chdir(tmp_path)


def _dump(tmp_path: Path, capsys, text: str, name: str, stage: str) -> list[str]:
    f = tmp_path / f"{name}.nmo"
    f.write_text(text, encoding="utf-8")
    assert cli.main(["dump", f"--stage={stage}", name, "--file", str(f)]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    return captured.out.splitlines()


def test_structure_of_the_pendulum(tmp_path, capsys):
    lines = _dump(tmp_path, capsys, PENDULUM, "Pendulum", "structure")
    assert lines[:3] == [
        "structure of Pendulum",
        "  8 flat variables, 1 eliminated as aliases, 5 continuous unknowns, 5 equations",
        "aliases:"]
    timings = [ln for ln in lines if ln.startswith("timings: ")]
    assert len(timings) == 1 and "index reduction" in timings[0]
    assert [ln for ln in lines if not ln.startswith("timings: ")][3:] == [
        "  xa = -x",
        "equations (index: variables):",
        "  [0] der(x) = vx    {vx, der(x)}",
        "  [1] der(y) = vy    {vy, der(y)}",
        "  [2] der(vx) = -lam * x    {x, lam, der(vx)}",
        "  [3] der(vy) = (-lam * y) - g    {y, lam, der(vy)}",
        "  [4] x ^ 2 + y ^ 2 = L ^ 2    {x, y}",
        "  [5] d/dt of equation 4    {x, y, der(x), der(y)}",
        "  [6] d/dt of equation 0    {vx, der(x), der(vx), der(der(x))}",
        "  [7] d/dt of equation 1    {vy, der(y), der(vy), der(der(y))}",
        "  [8] d/dt of equation 5    {x, y, der(x), der(y), der(der(x)), der(der(y))}",
        "index reduction (Pantelides): 4 equation(s) differentiated",
        "  equation 0 -> 6",
        "  equation 1 -> 7",
        "  equation 4 -> 5",
        "  equation 5 -> 8",
        # among equal priorities the variables with fixed start values (x, vx) stay states
        "states: x, vx",
        "dummy derivatives: der(y), der(vy), der(der(x)), der(der(y))",
    ]


def test_dae_of_the_pendulum(tmp_path, capsys):
    lines = _dump(tmp_path, capsys, PENDULUM, "Pendulum", "dae")
    assert lines[:6] == [
        "DAE of Pendulum: x' = xd, 0 = F(x, xd, z, p, c, t)",
        "states x (2): x, vx",
        "algebraic z (7): y, vy, lam, der(y), der(vy), der(der(x)), der(der(y))",
        "parameters p (4)",
        "event conditions c (0): ",
        "residuals F:"]
    residuals = [ln for ln in lines if ln.startswith("  [")]
    assert len(residuals) == 9
    # each residual says where it comes from and how often that equation was differentiated
    sources = [ln.split("    from: ")[1] for ln in residuals]
    assert sources == [
        "der(x) = vx", "der(y) = vy", "der(vx) = -lam * x", "der(vy) = (-lam * y) - g",
        "x ^ 2 + y ^ 2 = L ^ 2", "x ^ 2 + y ^ 2 = L ^ 2  (differentiated 1x)",
        "der(x) = vx  (differentiated 1x)", "der(y) = vy  (differentiated 1x)",
        "x ^ 2 + y ^ 2 = L ^ 2  (differentiated 2x)"]
    # the first derivative of the constraint, as CasADi prints it
    assert residuals[5].startswith("  [5] 0 = (((2.*x)*der(x))+((2.*y)*der(y)))")
    assert "der(der(x))" in residuals[8] and "der(der(y))" in residuals[8]
    assert lines[-3:] == ["initial conditions:", "  fixed start: x = 1 (fixed start)",
                          "  fixed start: vx = 0 (fixed start)"]


def test_structure_of_a_plain_ode_with_aliases(tmp_path, capsys):
    lines = _dump(tmp_path, capsys, DECAY, "Decay", "structure")
    lines = [ln for ln in lines if not ln.startswith("timings: ")]
    assert lines == [
        "structure of Decay",
        "  5 flat variables, 2 eliminated as aliases, 2 continuous unknowns, 2 equations",
        "aliases:",
        "  w = -x",
        "  y = x",
        "equations (index: variables):",
        "  [0] der(x) = -k * x    {x, der(x)}",
        "  [1] z + x = 1    {x, z}",
        "index reduction (Pantelides): 0 equation(s) differentiated",
        "states: x",
        "dummy derivatives: none",
    ]


def test_dae_of_a_plain_ode(tmp_path, capsys):
    lines = _dump(tmp_path, capsys, DECAY, "Decay", "dae")
    assert lines == [
        "DAE of Decay: x' = xd, 0 = F(x, xd, z, p, c, t)",
        "states x (1): x",
        "algebraic z (1): z",
        "parameters p (3)",
        "event conditions c (0): ",
        "residuals F:",
        "  [0] 0 = (der(x)+(k*x))    from: der(x) = -k * x",
        "  [1] 0 = ((z+x)-1)    from: z + x = 1",
        "initial conditions:",
        "  fixed start: x = 3 (fixed start)",
    ]


def test_dump_of_a_model_with_an_error_exits_1(tmp_path, capsys):
    f = tmp_path / "Bad.nmo"
    f.write_text("model Bad\n  Real x;\nequation\n  der(x) = y;\nend Bad;\n", encoding="utf-8")
    assert cli.main(["dump", "--stage=structure", "Bad", "--file", str(f)]) == 1
    captured = capsys.readouterr()
    assert "error[L210]: unknown name 'y'" in captured.err and captured.out == ""
