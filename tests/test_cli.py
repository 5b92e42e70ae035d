"""The `pml` command line (`cli.py`), run in-process: output, diagnostics and exit codes
(0 ok, 1 user error, 2 bad usage, 3 internal error)."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np
import pytest

import pymodelica_lite
from pymodelica_lite import api, cli

GOOD = "model M\n  Real x(start = 1);\nequation\n  der(x) = -x;\nend M;\n"
BAD = "model M\n  Real x\n  Real y;\nend M;\n"  # missing ';' after 'Real x'
BUNDLED = "Modelica.Mechanics.Translational.Examples.Accelerate"


@pytest.fixture(autouse=True)
def _isolated(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A private cache, no user search path, no debug tracebacks, and a current directory
    (which is on the search path) that holds nothing."""
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "pml-cache"))
    for var in ("PML_PATH", "PML_DEBUG", "PML_NO_CACHE"):
        monkeypatch.delenv(var, raising=False)
    work = tmp_path / "cwd"
    work.mkdir()
    monkeypatch.chdir(work)


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def _subcommands() -> list[str]:
    (sub,) = [a for a in cli._parser()._actions if isinstance(a, argparse._SubParsersAction)]
    return sorted(sub.choices)


def test_version(capsys) -> None:
    assert cli.main(["--version"]) == 0
    out = capsys.readouterr().out
    assert out.strip() == f"pml {pymodelica_lite.__version__}"


def test_check_good_file(tmp_path, capsys) -> None:
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["check", str(f)]) == 0
    captured = capsys.readouterr()
    assert captured.out.startswith(f"ok: {f}")
    assert "1 class," in captured.out
    assert captured.err == ""


def test_check_quiet_prints_nothing(tmp_path, capsys) -> None:
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["check", "--quiet", str(f)]) == 0
    assert capsys.readouterr().out == ""


def test_check_syntax_error(tmp_path, capsys) -> None:
    f = _write(tmp_path / "bad.mo", BAD)
    assert cli.main(["check", str(f)]) == 1
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert lines[0].startswith(f"{f}:2:9: error[P102]: expected ';'"), lines[0]
    assert " 2 |   Real x" in lines
    caret = lines[lines.index(" 2 |   Real x") + 1]
    assert re.fullmatch(r" +\| {9}\^+", caret), caret  # the caret under column 9
    assert "Traceback" not in captured.err + captured.out
    assert captured.out == ""


def test_check_missing_file_is_a_user_error(tmp_path, capsys) -> None:
    assert cli.main(["check", str(tmp_path / "nowhere.mo")]) == 1
    err = capsys.readouterr().err
    assert "error[L201]" in err and "nowhere.mo" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("argv", [
    ["bogus"],
    ["check"],
    ["parse"],
    ["check", "--no-such-option", "x.mo"],
    [],
])
def test_bad_usage_exits_2(argv, capsys) -> None:
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert "usage: pml" in err
    assert "Traceback" not in err


def test_every_subcommand_has_help(capsys) -> None:
    commands = _subcommands()
    assert {"check", "parse"} <= set(commands)
    for cmd in commands:
        assert cli.main([cmd, "--help"]) == 0, cmd
        assert capsys.readouterr().out.startswith(f"usage: pml {cmd}"), cmd
    assert cli.main(["--help"]) == 0
    out = capsys.readouterr().out
    assert all(cmd in out for cmd in commands)


def test_parse_dump_prints_the_tree(tmp_path, capsys) -> None:
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["parse", str(f), "--dump"]) == 0
    out = capsys.readouterr().out
    first, *rest = out.splitlines()
    assert first.startswith("StoredDefinition @1:1-")
    assert any(re.match(r"\s+classes\[0\]: ClassDef @1:1-5:\d+ name='M'", ln) for ln in rest)
    assert any("name='x'" in ln for ln in rest)


def test_parse_without_dump_reports_ok(tmp_path, capsys) -> None:
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["parse", str(f)]) == 0
    assert capsys.readouterr().out.strip() == f"ok: {f} (1 top-level class)"


def test_parse_syntax_error_exits_1(tmp_path, capsys) -> None:
    f = _write(tmp_path / "bad.mo", BAD)
    assert cli.main(["parse", str(f), "--dump"]) == 1
    captured = capsys.readouterr()
    assert f"{f}:2:9: error[P102]: " in captured.err
    assert captured.out == ""


def _boom(*args, **kwargs):
    raise RuntimeError("kaboom")


def test_internal_error_exits_3_without_traceback(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setattr(api, "check", _boom)
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["check", str(f)]) == 3
    captured = capsys.readouterr()
    err = captured.err
    assert err.startswith("internal error: RuntimeError: kaboom")
    assert err.count("please report") == 1
    assert "Traceback" not in err + captured.out


def test_internal_error_in_parse_exits_3(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setattr(api, "parse_file", _boom)
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["parse", str(f)]) == 3
    assert "internal error" in capsys.readouterr().err


def test_pml_debug_shows_the_traceback(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setattr(api, "check", _boom)
    monkeypatch.setenv("PML_DEBUG", "1")
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["check", str(f)]) == 3
    err = capsys.readouterr().err
    assert "Traceback" in err and "internal error" in err


def test_check_bundled_example(capsys) -> None:
    assert cli.main(["check", BUNDLED]) == 0
    assert capsys.readouterr().out.startswith(f"ok: {BUNDLED} (")


def test_check_several_targets_one_after_the_other(capsys) -> None:
    planar = "PlanarMechanics.Examples.FreeBody"
    assert cli.main(["check", BUNDLED, planar]) == 0
    out = capsys.readouterr().out.splitlines()
    assert [line.split(" (")[0] for line in out] == [f"ok: {BUNDLED}", f"ok: {planar}"]
    # an error in a later target is the command's error
    assert cli.main(["check", BUNDLED, BUNDLED[:-1]]) == 1


def test_check_misspelled_class_suggests_the_right_one(capsys) -> None:
    assert cli.main(["check", BUNDLED[:-1]]) == 1
    err = capsys.readouterr().err
    assert "error[L202]" in err
    assert f"did you mean '{BUNDLED}'?" in err
    assert "Traceback" not in err


def _user_package(root: Path) -> Path:
    _write(root / "P" / "package.mo", "package P\nend P;\n")
    _write(root / "P" / "M.mo", "within P;\n" + GOOD)
    return root


def test_check_class_on_path_option(tmp_path, capsys) -> None:
    root = _user_package(tmp_path / "lib")
    assert cli.main(["check", "P.M"]) == 1  # not on the search path
    assert "error[L202]" in capsys.readouterr().err
    assert cli.main(["check", "P.M", "--path", str(root)]) == 0
    assert capsys.readouterr().out.startswith("ok: P.M (1 class,")


def test_check_package_directory(tmp_path, capsys) -> None:
    root = _user_package(tmp_path / "lib")
    assert cli.main(["check", str(root / "P") + "/"]) == 0
    assert capsys.readouterr().out.startswith("ok: P (2 classes, 2 files parsed, 1 model flattened and balanced)")


def test_no_cache_option_writes_no_cache_entries(tmp_path) -> None:
    f = _write(tmp_path / "good.mo", GOOD)
    assert cli.main(["check", "--no-cache", str(f)]) == 0
    assert list((tmp_path / "pml-cache").rglob("*.pickle")) == []
    assert cli.main(["check", str(f)]) == 0
    assert list((tmp_path / "pml-cache").rglob("*.pickle"))


def test_unreadable_package_order_is_a_user_error(tmp_path, capsys) -> None:
    root = _user_package(tmp_path / "lib")
    (root / "P" / "package.order").write_bytes(b"M\n\xff\n")
    assert cli.main(["check", "P", "--path", str(root)]) == 1
    err = capsys.readouterr().err
    assert "package.order:2:1: error[L206]" in err
    assert "internal error" not in err


def test_warnings_are_printed_in_words(tmp_path, capsys):
    """A compile-time warning (a parameter without a value) is one 'warning:' line, not a
    Python warning with pml's own source line."""
    f = _write(tmp_path / "NoValue.mo", """
model NoValue
  parameter Real k(start = 2);
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end NoValue;
""")
    assert cli.main(["simulate", "NoValue", "--file", str(f), "--stop-time", "0.1"]) == 0
    err = capsys.readouterr().err
    assert "warning: parameter 'k' has no value; using its start value 2" in err
    assert "UserWarning" not in err and ".py:" not in err


def test_explain_prints_phase_and_meaning(capsys) -> None:
    from pymodelica_lite.errors import CODES

    assert cli.main(["explain", "F411"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == [f"F411: {CODES['F411'].meaning}",
                   "  phase: flattening and connections (F4xx); reported as: error"]
    assert cli.main(["explain", "i314"]) == 0  # any case
    out = capsys.readouterr().out
    assert out.startswith("I314: outer component without a matching inner")
    assert "reported as: error or warning" in out


@pytest.mark.parametrize("code", ["F499", "X101", "P1", "help"])
def test_explain_unknown_code_exits_2(code, capsys) -> None:
    assert cli.main(["explain", code]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith(f"pml explain: error: '{code}' is not a pml diagnostic code")
    assert "docs/error-codes.md" in captured.err


def test_explain_without_a_code_is_bad_usage(capsys) -> None:
    assert cli.main(["explain"]) == 2
    assert "usage: pml explain" in capsys.readouterr().err


# ---------------------------------------------------------------- ordinary mistakes (issue 9, §6)
DECAY = """model Decay
  parameter Integer n = 2;
  parameter Boolean flag = false;
  parameter Integer N = 3;
  Real x(start = 1, fixed = true);
  Real y[N](each start = 0, each fixed = true);
equation
  der(x) = -x;
  for i in 1:N loop
    der(y[i]) = if flag then 1 else n;
  end for;
end Decay;
"""


def _decay(tmp_path: Path) -> list[str]:
    f = _write(tmp_path / "Decay.nmo", DECAY)
    return ["simulate", "Decay", "--file", str(f)]


def _usage_error(argv, capsys) -> str:
    """Run `argv`, expect exit 2 with nothing on stdout; the first line of stderr."""
    assert cli.main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "internal error" not in captured.err and "Traceback" not in captured.err
    return captured.err


def test_bad_vars_regex_is_a_usage_error(tmp_path, capsys) -> None:
    err = _usage_error(_decay(tmp_path) + ["--vars", "("], capsys)
    assert err == ("pml simulate: error: --vars: '(' is not a valid regular expression: "
                   "missing ), unterminated subpattern at position 0\n")


def test_plot_into_a_missing_directory_writes_nothing(tmp_path, capsys) -> None:
    out = tmp_path / "res.csv"
    missing = tmp_path / "missing" / "x.png"
    err = _usage_error(_decay(tmp_path) + ["-o", str(out), "--plot", str(missing)], capsys)
    assert err == (f"pml simulate: error: --plot: cannot write '{missing}': the directory "
                   f"'{missing.parent}' does not exist\n")
    assert not out.exists() and not missing.parent.exists()


def test_plot_format_must_be_known(tmp_path, capsys) -> None:
    err = _usage_error(_decay(tmp_path) + ["--plot", str(tmp_path / "x.docx")], capsys)
    assert err.startswith(f"pml simulate: error: --plot: cannot write '{tmp_path / 'x.docx'}': "
                          f"the supported formats are ")
    assert ".png" in err and ".svg" in err


def test_unknown_output_extension_is_refused_before_simulating(tmp_path, monkeypatch,
                                                               capsys) -> None:
    monkeypatch.setattr(api, "compile", _boom)  # refused before any compile
    out = tmp_path / "out.xlsx"
    err = _usage_error(_decay(tmp_path) + ["-o", str(out)], capsys)
    assert err == (f"pml simulate: error: -o/--output: cannot write '{out}': the supported "
                   f"formats are .csv, .mat\n")
    assert not out.exists()


def test_override_of_an_integer_with_a_fraction_is_refused(tmp_path, capsys) -> None:
    err = _usage_error(_decay(tmp_path) + ["--override", "n=2.5"], capsys)
    assert err == "pml simulate: error: --override: 'n' is an Integer: 2.5 is not a whole number\n"


def test_override_of_a_boolean_takes_true_or_false(tmp_path, capsys) -> None:
    err = _usage_error(_decay(tmp_path) + ["--override", "flag=1"], capsys)
    assert err == ("pml simulate: error: --override: 'flag' is a Boolean: give true or false, "
                   "not 1\n")
    assert cli.main(_decay(tmp_path) + ["--override", "flag=true", "--vars", r"y\[1\]"]) == 0
    assert "  y[1] = 1\n" in capsys.readouterr().out  # der(y) = 1 with flag


def test_override_of_a_structural_integer(tmp_path, capsys) -> None:
    """An array size from the command line is an Integer (it was 50.0 and failed, I308)."""
    assert cli.main(_decay(tmp_path) + ["--override", "N=50", "--vars", r"^y\[50\]$"]) == 0
    captured = capsys.readouterr()
    assert "  y[50] = 2\n" in captured.out
    assert captured.err == ""


def test_override_of_a_start_value(tmp_path, capsys) -> None:
    """--override x.start=2 on x' = -x (x fixed): x = 2 exp(-t) in the written results."""
    out = tmp_path / "res.csv"
    assert cli.main(_decay(tmp_path) + ["--override", "x.start=2", "-o", str(out),
                                        "--vars", "^x$", "--stop-time", "2"]) == 0
    data = np.loadtxt(out, delimiter=",", skiprows=1)
    assert np.allclose(data[:, 1], 2.0 * np.exp(-data[:, 0]), rtol=1e-4, atol=1e-6)
    assert "  x = 0.2706" in capsys.readouterr().out  # 2 exp(-2) = 0.270671


def test_override_of_a_variable_hints_at_start(tmp_path, capsys) -> None:
    err = _usage_error(_decay(tmp_path) + ["--override", "x=2"], capsys)
    assert err == ("pml simulate: error: --override: 'x' is a variable, not a parameter\n"
                   "  hint: to set its start value, give 'x.start'\n")


def test_stop_time_before_start_time_is_a_usage_error(tmp_path, capsys) -> None:
    err = _usage_error(_decay(tmp_path) + ["--stop-time", "-1"], capsys)
    assert err == "pml simulate: error: --stop-time: the stop time -1 is not after the start time 0\n"


def test_a_file_as_model(tmp_path, capsys) -> None:
    f = _write(tmp_path / "Decay.nmo", DECAY)
    assert cli.main(["simulate", str(f), "--vars", "^x$"]) == 0
    assert capsys.readouterr().out.startswith("Decay: simulated 0 .. 1 s")
    assert cli.main(["flatten", str(f)]) == 0
    assert capsys.readouterr().out.startswith("class Decay\n")


def test_a_file_with_several_models_asks_which(tmp_path, capsys) -> None:
    f = _write(tmp_path / "Two.nmo", DECAY + GOOD)
    assert cli.main(["simulate", str(f)]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"error[L202]: {f} defines 2 models: Decay, M; which one?\n")
    assert f"hint: name it and give the file: 'pml simulate Decay --file {f}'" in err
    err = _usage_error(["simulate", str(f), "--file", str(f)], capsys)
    assert err.startswith(f"pml simulate: error: MODEL '{f}' is a file, and --file is given too")


def test_quiet_prints_nothing(tmp_path, capsys) -> None:
    assert cli.main(_decay(tmp_path) + ["-q"]) == 0
    assert capsys.readouterr() == ("", "")


def _every_action():
    """(command, action) for every argument of every subcommand, and of `pml` itself."""
    top = cli._parser()
    (sub,) = [a for a in top._actions if isinstance(a, argparse._SubParsersAction)]
    yield "pml", top._actions
    for name, parser in sorted(sub.choices.items()):
        yield name, parser._actions


def test_every_option_has_help() -> None:
    missing = [f"{cmd} {'/'.join(a.option_strings) or a.dest}"
               for cmd, actions in _every_action() for a in actions
               if not isinstance(a, argparse._HelpAction)
               and (not a.help or a.help == argparse.SUPPRESS)]
    assert missing == []
    assert len(list(_every_action())) == len(_subcommands()) + 1


def test_no_progress_bar_when_not_a_terminal(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setattr(cli, "_BAR_DELAY", 0.0)
    assert cli.main(_decay(tmp_path)) == 0
    assert "simulating" not in capsys.readouterr().err


def test_progress_bar_in_a_terminal(tmp_path, monkeypatch, capsys) -> None:
    """In a terminal (stdout and stderr), a run longer than the delay shows the bar with
    the simulated time; -q hides it."""
    monkeypatch.setattr(cli, "_BAR_DELAY", 0.0)
    monkeypatch.setattr(cli, "_terminal", lambda: True)
    assert cli.main(_decay(tmp_path) + ["--stop-time", "2"]) == 0
    err = capsys.readouterr().err
    assert "simulating" in err and "t = 2 of 2 s" in err
    assert cli.main(_decay(tmp_path) + ["-q"]) == 0
    assert capsys.readouterr() == ("", "")
