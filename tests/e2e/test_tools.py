"""The user-facing tools of issue 11 on the small `Rig` package (tests/e2e/models/Rig.nmo):
`--redeclare` (API and command line), `pml compare` and the run summary of `pml simulate`.

Rig is a cart of mass m with linear drag c pushed by a drive whose force falls linearly
with speed, F = k F_max (1 - v / v0) (k = 1 for LineDrive, 2 for TwinDrive). So
m v' = F - c v: v(t) = v_inf (1 - exp(-t / tau)) with v_inf = k F_max / (c + k F_max / v0)
and tau = m / (c + k F_max / v0); m = 4 kg, c = 5 N s/m; Weak: F_max = 10 N, v0 = 2 m/s;
Strong: 30 N, 3 m/s.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite import cli, report

MODELS = str(Path(__file__).parent / "models")
WEAK, STRONG = "Rig.Simulations.WeakCart", "Rig.Simulations.StrongCart"
M, C = 4.0, 5.0
DRIVES = {"Weak": (10.0, 2.0), "Strong": (30.0, 3.0)}


def _speed(t: float, record: str, k: float = 1.0) -> float:
    f_max, v0 = DRIVES[record]
    slope = C + k * f_max / v0
    return k * f_max / slope * (1 - math.exp(-t * slope / M))


@pytest.fixture(autouse=True)
def _isolated(tmp_path, monkeypatch):
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("PML_PATH", raising=False)
    monkeypatch.chdir(tmp_path)


@pytest.mark.parametrize(("redeclare", "record", "k"), [
    ({}, "Weak", 1),
    ({"propulsion.drive": "Rig.Components.TwinDrive"}, "Weak", 2),  # a component, 2 levels
    ({"propulsion.drive.data": "Rig.Records.Strong"}, "Strong", 1),  # a record, 3 levels
    # both at once; names resolve as in a class beside the model (Rig.Simulations)
    ({"propulsion.drive": "Components.TwinDrive", "propulsion.drive.data": "Records.Strong"},
     "Strong", 2),
])
def test_redeclare_in_the_api_follows_the_closed_form(redeclare, record, k):
    model = pml.compile(WEAK, [MODELS], redeclare=redeclare)
    res = model.simulate(stop_time=1.0)
    for t in (0.2, 1.0):
        assert report.value_at(res, "velocity_m_s", t) == pytest.approx(
            _speed(t, record, k), rel=1e-4)
    assert model.redeclare == redeclare


def test_redeclare_keeps_parameter_modifications_of_the_new_component():
    # an override of the redeclared component's parameter applies on top of it
    res = pml.simulate(WEAK, [MODELS], redeclare={"propulsion.drive": "Rig.Components.TwinDrive"},
                       parameters={"cart.c": 10.0}, stop_time=20.0)
    # 20 (1 - v/2) = 10 v: v = 1
    assert res.final("velocity_m_s") == pytest.approx(1.0, rel=1e-4)


def test_a_redeclared_model_recompiles_with_its_redeclarations():
    # a start value flattens again: the redeclaration must still be there
    model = pml.compile(WEAK, [MODELS], redeclare={"propulsion.drive.data": "Rig.Records.Strong"})
    res = model.simulate(stop_time=20.0, parameters={"cart.v.start": 0.5})
    assert res["velocity_m_s"][0] == pytest.approx(0.5)
    assert res.final("velocity_m_s") == pytest.approx(2.0, rel=1e-4)


@pytest.mark.parametrize(("redeclare", "code", "words"), [
    ({"propulsion.drive": "Rig.Components.Sail"}, "I311", "'port' (Rig.Port) is missing"),
    ({"propulsion.drive": "Rig.Records.Strong"}, "I311", "'port' (Rig.Port) is missing"),
    ({"cart": "Rig.Components.Cart"}, "I310", "'cart' is not replaceable"),
    ({"propulsion.drive": "Rig.Components.Nope"}, "L210", "unknown name 'Nope'"),
    ({"propulsion.motor": "Rig.Components.TwinDrive"}, "I303", "'motor' is not an element"),
])
def test_bad_redeclarations_are_clear_errors(redeclare, code, words):
    with pytest.raises(pml.PmlError) as info:
        pml.compile(WEAK, [MODELS], redeclare=redeclare)
    d = info.value.diagnostics[0]
    assert d.code == code
    assert words in info.value.render()
    assert d.span is not None and d.span.file == "<redeclare>"


@pytest.mark.parametrize("redeclare", [{"a b": "X"}, {"drive": 3}, ["drive"], {"x": "1A"}])
def test_malformed_redeclare_arguments_are_argument_errors(redeclare):
    with pytest.raises(pml.api.ArgumentError) as info:
        pml.compile(WEAK, [MODELS], redeclare=redeclare)
    assert info.value.argument == "redeclare"


def test_redeclare_on_the_command_line(capsys):
    rc = cli.main(["simulate", WEAK, "-p", MODELS, "--stop-time", "20",
                   "--redeclare", "propulsion.drive=Rig.Components.TwinDrive,"
                                  "propulsion.drive.data=Rig.Records.Strong"])
    out = capsys.readouterr().out
    assert rc == 0
    (line,) = [x for x in out.splitlines() if x.strip().startswith("velocity_m_s")]
    assert float(line.split()[1]) == pytest.approx(2.4, rel=1e-4)


def test_redeclare_errors_on_the_command_line(capsys):
    rc = cli.main(["simulate", WEAK, "-p", MODELS, "--redeclare",
                   "propulsion.drive=Rig.Components.Sail"])
    err = capsys.readouterr().err
    assert rc == 1
    assert err.startswith("<redeclare>:1:1: error[I311]")
    assert "propulsion.drive=Rig.Components.Sail" in err  # the excerpt
    assert "'port' (Rig.Port) is missing" in err
    assert "Traceback" not in err
    assert cli.main(["simulate", WEAK, "-p", MODELS, "--redeclare", "propulsion.drive"]) == 2
    assert "COMPONENT=CLASS" in capsys.readouterr().err


def test_flatten_with_redeclare(capsys):
    assert cli.main(["flatten", WEAK, "-p", MODELS, "--redeclare",
                     "propulsion.drive.data=Rig.Records.Strong"]) == 0
    out = capsys.readouterr().out
    assert "propulsion.drive.data.F_max = 30" in out


def test_the_reference_annotation_is_read():
    flat = pml.flatten(STRONG, [MODELS])
    assert flat.reference.source == "closed form"
    assert dict(flat.reference.values) == {"velocity_m_s": 2.0, "force_N": 10.0,
                                           "power_W": 20.0}
    assert report.top_outputs(flat) == ["velocity_m_s", "force_N", "power_W"]


def test_compare_json_at_a_time(capsys):
    assert cli.main(["compare", WEAK, STRONG, "-p", MODELS, "--at", "0.4",
                     "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert list(data) == [WEAK, STRONG]
    for model, record in ((WEAK, "Weak"), (STRONG, "Strong")):
        assert list(data[model]) == ["velocity_m_s", "force_N", "power_W"]
        v = _speed(0.4, record)
        f_max, v0 = DRIVES[record]
        assert data[model]["velocity_m_s"] == pytest.approx(v, rel=1e-5)
        assert data[model]["force_N"] == pytest.approx(f_max * (1 - v / v0), rel=1e-5)
        assert data[model]["power_W"] == pytest.approx(f_max * (1 - v / v0) * v, rel=1e-5)


def test_compare_table_shows_references_and_differences(capsys):
    assert cli.main(["compare", WEAK, STRONG, "-p", MODELS, "--at", "0.4"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0] == "WeakCart vs StrongCart at t = 0.4 s"
    assert lines[1].split() == ["variable", "unit", "WeakCart", "reference", "difference",
                                "StrongCart", "reference", "difference"]
    row = lines[2].split()
    assert row[0] == "velocity_m_s"
    # v(tau) = 1 - 1/e of the steady 1 m/s: 36.8 % below the (steady-state) reference
    assert float(row[1]) == pytest.approx(_speed(0.4, "Weak"), rel=1e-5)
    assert row[2:4] == ["1", "-36.8"]
    assert lines[-1] == "references: WeakCart: closed form; StrongCart: closed form"


def test_compare_csv_and_plot(capsys, tmp_path):
    plot = tmp_path / "v.png"
    assert cli.main(["compare", WEAK, STRONG, "-p", MODELS, "--format", "csv",
                     "--plot", str(plot), "--plot-vars", "velocity_m_s,force_N"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    by_name = {r["variable"]: r for r in rows}
    assert set(by_name) == {"velocity_m_s", "force_N", "power_W"}
    strong = by_name["velocity_m_s"]
    # at the stop time (4 s = 15 time constants) the speed is the steady 2 m/s
    assert float(strong[STRONG]) == pytest.approx(2.0, rel=1e-5)
    assert float(strong[f"{STRONG} reference"]) == 2.0
    assert abs(float(strong[f"{STRONG} relative difference"])) < 1e-5
    assert by_name["force_N"]["unit"] == "N"
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_compare_with_vars_and_redeclare(capsys):
    assert cli.main(["compare", WEAK, STRONG, "-p", MODELS, "--format", "json", "--vars",
                     r"^cart\.v$", "--redeclare", "propulsion.drive=Rig.Components.TwinDrive",
                     "--stop-time", "20"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data[WEAK]["cart.v"] == pytest.approx(4 / 3, rel=1e-4)
    assert data[STRONG]["cart.v"] == pytest.approx(2.4, rel=1e-4)


@pytest.mark.parametrize("argv", [
    ["compare", WEAK],  # one model
    ["compare", WEAK, STRONG, "--vars", "nothing_matches"],
    ["compare", WEAK, STRONG, "--plot-vars", "force_N"],  # without --plot
    ["compare", WEAK, STRONG, "--at", "5", "--stop-time", "4"],
])
def test_compare_usage_errors(argv, capsys):
    assert cli.main([*argv, "-p", MODELS]) == 2
    assert "Traceback" not in capsys.readouterr().err


def test_compare_a_run_that_ended_early(tmp_path, capsys):
    src = ("package Term\n  model Stop\n    Real x(start = 0, fixed = true);\n"
           "    output Real y = x;\n  equation\n    der(x) = 1;\n    when x > 0.5 then\n"
           "      terminate(\"done\");\n    end when;\n"
           "    annotation(experiment(StopTime = 1));\n  end Stop;\nend Term;\n")
    (tmp_path / "Term.nmo").write_text(src, encoding="utf-8")
    assert cli.main(["compare", "Term.Stop", WEAK, "-p", MODELS, "--vars", "^y$|^cart.v$"]) == 2
    err = capsys.readouterr().err
    assert "Term.Stop: t = 1 is outside the results (0 .. 0.5)" in err
    # before the terminate() the values are there: y = t
    assert cli.main(["compare", "Term.Stop", WEAK, "-p", MODELS, "--vars", "^y$",
                     "--at", "0.25", "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out)["Term.Stop"]["y"] == pytest.approx(0.25)


def test_simulate_summary_lists_the_outputs(capsys):
    assert cli.main(["simulate", STRONG, "-p", MODELS]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1] == "outputs at t = 4 s:"
    assert out[2].split() == ["output", "value", "unit", "description"]
    assert out[3].split()[:2] == ["velocity_m_s", "2"]
    assert out[4].split() == ["force_N", "10", "N", "drive", "force", "on", "the", "cart"]
    assert cli.main(["simulate", STRONG, "-p", MODELS, "-q"]) == 0
    assert capsys.readouterr().out == ""


def test_value_at_and_the_grid_through_a_time():
    class Res:
        time = np.array([0.0, 1.0, 2.0, 2.0, 3.0])  # an event at t = 2
        values = np.array([0.0, 10.0, 20.0, 5.0, 8.0])

        def __getitem__(self, name):
            return self.values

    assert report.value_at(Res(), "y", 0.25) == pytest.approx(2.5)
    assert report.value_at(Res(), "y", 2.0) == 5.0  # the right limit at an event
    assert report.value_at(Res(), "y", 3.0) == 8.0
    with pytest.raises(ValueError):
        report.value_at(Res(), "y", 3.5)
    assert report.intervals_through(0.0, 30.0, 25.0, 500) == 504
    assert report.intervals_through(0.0, 30.0, 30.0, 500) == 500
    assert report.intervals_through(0.0, 1.0, 1 / math.pi, 10) == 10  # no such grid


def test_the_default_plot_variable_is_the_first_reference_that_changes():
    import types

    from pymodelica_lite.flat import ir as F

    class Res:
        def __init__(self, columns):
            self.columns = columns

        def __contains__(self, name):
            return name in self.columns

        def __getitem__(self, name):
            return np.asarray(self.columns[name], dtype=float)

    runs = [Res({"eta": [0.1, 0.1], "area": [2, 2], "speed": [0, 3], "rpm": [0, 9]}),
            Res({"eta": [0.2, 0.2], "area": [2, 2], "speed": [0, 4], "rpm": [0, 8]})]
    names = ["eta", "area", "rpm", "speed"]
    with_ref = types.SimpleNamespace(reference=F.Reference(
        source="s", values=(("area", 2.0), ("speed", 3.5), ("rpm", 9.0))))
    assert report.headline(with_ref, runs, names) == "speed"  # area is constant
    assert report.headline(types.SimpleNamespace(reference=None), runs, names) == "rpm"
    flat = [Res({"eta": [0.1, 0.1]})]
    assert report.headline(types.SimpleNamespace(reference=None), flat, ["eta"]) == "eta"


def test_check_with_redeclare(capsys):
    assert cli.main(["check", WEAK, "-p", MODELS, "--redeclare",
                     "propulsion.drive=Rig.Components.TwinDrive"]) == 0
    assert "1 model flattened and balanced" in capsys.readouterr().out
    assert cli.main(["check", WEAK, "-p", MODELS, "--redeclare",
                     "propulsion.drive=Rig.Components.Sail"]) == 1
    assert "'port' (Rig.Port) is missing" in capsys.readouterr().err
    # a package holds several models: a redeclaration names the components of one
    assert cli.main(["check", "Rig", "-p", MODELS, "--redeclare",
                     "propulsion.drive=Rig.Components.TwinDrive"]) == 2
    assert "apply to one model" in capsys.readouterr().err
