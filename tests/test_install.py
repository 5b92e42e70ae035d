"""The wheel ships `grammars/` and `library/`: build it without network, install it into a
fresh venv, and run `pml` from another directory (issue 2, "Package and set-up").

The new venv gets the dependencies (casadi, lark, numpy, networkx) of the running
interpreter through a .pth file, written only after the wheel is installed, so that pip
never sees (or touches) the environment running the tests."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import pymodelica_lite

pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parents[1]
BUNDLED = "Modelica.Mechanics.Translational.Examples.Accelerate"
DEPENDENCIES = ("casadi", "lark", "numpy", "networkx")


def _env(tmp_path: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "PML_PATH", "PML_DEBUG", "PML_NO_CACHE",
                        "VIRTUAL_ENV")}
    env.update(PML_CACHE_DIR=str(tmp_path / "pml-cache"), PIP_NO_INDEX="1",
               PIP_NO_CACHE_DIR="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
               PYTHONNOUSERSITE="1")
    return env


def _run(cmd: list[str | Path], cwd: Path, env: dict[str, str]) -> subprocess.CompletedProcess:
    proc = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, (
        f"{' '.join(map(str, cmd))} exited {proc.returncode}\n"
        f"--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}")
    return proc


def _dependency_dirs() -> list[str]:
    """The site-packages directories of the running interpreter that hold the dependencies."""
    import importlib

    dirs: list[str] = []
    for name in DEPENDENCIES:
        module = importlib.import_module(name)
        d = str(Path(module.__file__).resolve().parents[1])  # site-packages/<name>/__init__.py
        if d not in dirs:
            dirs.append(d)
    return dirs


def test_wheel_installs_and_runs_from_another_directory(tmp_path) -> None:
    env = _env(tmp_path)
    try:
        import hatchling  # noqa: F401
    except ImportError:
        pytest.fail("hatchling is missing: install the project with its 'test' extra")

    # 1. build the wheel from the checkout, offline
    dist = tmp_path / "dist"
    _run([sys.executable, "-m", "pip", "wheel", REPO, "--no-deps", "--no-build-isolation",
          "-w", dist], cwd=tmp_path, env=env)
    (wheel,) = dist.glob("pymodelica_lite-*.whl")
    with zipfile.ZipFile(wheel) as zf:
        names = set(zf.namelist())
    assert "pymodelica_lite/grammars/nmo.lark" in names
    assert "pymodelica_lite/library/Modelica/package.mo" in names
    assert "pymodelica_lite/cli.py" in names

    # 2. a fresh venv, the wheel installed without dependencies and without an index
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", venv], cwd=tmp_path, env=env)
    python = venv / "bin" / "python"
    _run([python, "-m", "pip", "install", "--no-deps", "--no-index", wheel],
         cwd=tmp_path, env=env)

    # 3. the dependencies of this environment, appended to the new venv's sys.path
    purelib = _run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                   cwd=tmp_path, env=env).stdout.strip()
    (Path(purelib) / "_pml_test_dependencies.pth").write_text(
        "\n".join(_dependency_dirs()) + "\n", encoding="utf-8")

    # 4. pml from another directory finds its grammar and library inside the venv
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    pml = venv / "bin" / "pml"
    version = _run([pml, "--version"], cwd=elsewhere, env=env)
    assert version.stdout.strip() == f"pml {pymodelica_lite.__version__}"

    check = _run([pml, "check", BUNDLED], cwd=elsewhere, env=env)
    assert check.stdout.startswith(f"ok: {BUNDLED} (")

    where = _run([python, "-c",
                  "import pymodelica_lite, pymodelica_lite.resources as r\n"
                  "print(pymodelica_lite.__file__)\nprint(r.grammar_path())\n"
                  "print(r.library_dir())"], cwd=elsewhere, env=env).stdout.split("\n")
    venv_root = venv.resolve()
    for line in where[:3]:
        p = Path(line).resolve()
        assert p.is_relative_to(venv_root), f"{p} is not inside the new venv"
        assert not p.is_relative_to(REPO), f"{p} comes from the checkout"

    # 5. the README's main job, on the installed wheel: the naval library is inside it
    out = elsewhere / "solar_boat.csv"
    _run([pml, "simulate", "SolarBoat", "-q", "-o", out], cwd=elsewhere, env=env)
    header, *rows = csv.reader(out.read_text(encoding="utf-8").splitlines())
    final = dict(zip(header, (float(x) for x in rows[-1])))
    assert 3.0 < final["velocity_m_s"] < 4.2  # the paper's Concept 1: 3.56 m/s
