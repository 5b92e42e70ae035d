"""`pml`: the command line. Parses arguments, calls `api`, prints diagnostics, sets the
exit code: 0 ok, 1 an error in the user's model, 2 bad command-line usage, 3 an internal
error (a bug in pml: reported in one line with a request to report it; `PML_DEBUG=1`
shows the traceback).
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path

from . import animate, api, report
from .backend.results import SimResult, save_figure
from .compare import read_csv
from .diagnostics import PmlError, render
from .errors import lookup
from .flat.printer import print_drawing, print_flat
from .syntax.dump import dump
from .syntax.printer import print_stored_definition
from .version import __version__

EXIT_OK, EXIT_USER, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3


_MODEL_HELP = ("full name or unique suffix of the model, or a .nmo/.mo file that defines "
               "one model")
_OUTPUT_FORMATS = (".csv", ".mat")


def _add_path_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--path", "-p", action="append", default=[], metavar="DIR",
                   help="add DIR in front of the library search path (repeatable)")
    p.add_argument("--no-cache", action="store_true",
                   help="do not read or write the on-disk parse cache")


def _add_redeclare_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--redeclare", action="append", default=[], metavar="NAME=CLASS[,...]",
                   help="replace a replaceable component (repeatable): "
                        "'boat.propulsion=Pkg.Jet' is the model extended with "
                        "'boat(redeclare Pkg.Jet propulsion)'; checked against the "
                        "component's constrainedby class")


def _add_override_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--override", action="append", default=[], metavar="P=V[,P=V...]",
                   help="values for this run (repeatable): parameters (p=2.5, n=3, "
                        "flag=true) and start values (x.start=1)")


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="pml",
        description="pymodelica_lite: compile and check models written in the .nmo subset "
                    "of Modelica. Library search path: --path, the current directory, "
                    "PML_PATH, then the bundled library.",
    )
    ap.add_argument("--version", action="version", version=f"pml {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND",
                            help="what to do ('pml COMMAND --help' describes each)")

    check = sub.add_parser("check", help="check files or classes (and all classes inside them)",
                           description="Check .nmo/.mo files, package directories, or classes "
                                       "given by their full names (e.g. Modelica.Mechanics "
                                       "PlanarMechanics), one after the other.")
    check.add_argument("targets", metavar="FILE-or-CLASS", nargs="+",
                       help="a .nmo/.mo file, a package directory or a full class name")
    _add_path_option(check)
    check.add_argument("--quiet", "-q", action="store_true", help="print nothing when all is well")
    _add_redeclare_option(check)

    parse = sub.add_parser("parse", help="parse one file; --dump prints its syntax tree",
                           description="Parse one .nmo/.mo file and report syntax errors.")
    parse.add_argument("file", metavar="FILE", help="the .nmo/.mo file to parse")
    parse.add_argument("--dump", action="store_true", help="print the syntax tree with spans")
    parse.add_argument("--print", dest="print_source", action="store_true",
                       help="print the file back as canonical Modelica text")
    parse.add_argument("--no-cache", action="store_true",
                       help="do not read or write the on-disk parse cache")
    flat = sub.add_parser("flatten", help="print the flat model of a class",
                          description="Instantiate and flatten a model and print the flat "
                                      "model as canonical text.")
    flat.add_argument("model", metavar="MODEL", help=_MODEL_HELP)
    flat.add_argument("--file", "-f", metavar="FILE", help="the file that defines the model")
    flat.add_argument("--no-balance-check", action="store_true",
                      help="print the flat model even if it is not balanced")
    _add_redeclare_option(flat)
    _add_path_option(flat)

    dump = sub.add_parser("dump", help="print an intermediate form of a model",
                          description="Print the flat model, the structural analysis "
                                      "(aliases, incidence, index reduction, states) or the DAE "
                                      "handed to CasADi.")
    dump.add_argument("model", metavar="MODEL", help=_MODEL_HELP)
    dump.add_argument("--stage", choices=("flat", "structure", "dae", "drawing"), default="flat",
                      help="which form: the flat model (default), the structural analysis "
                           "(aliases, incidence, differentiated equations, states), the "
                           "DAE given to CasADi, or the drawing pml animate draws")
    dump.add_argument("--file", "-f", metavar="FILE", help="the file that defines the model")
    _add_redeclare_option(dump)
    _add_path_option(dump)

    sim = sub.add_parser("simulate", help="simulate a model and write or plot its results",
                         description="Compile and simulate a model. Settings: command line > "
                                     "the model's experiment annotation > defaults.")
    sim.add_argument("model", metavar="MODEL", help=_MODEL_HELP)
    sim.add_argument("--file", "-f", metavar="FILE", help="the file that defines the model")
    sim.add_argument("--start-time", type=float, metavar="T",
                     help="start time in s (default: the experiment annotation, else 0)")
    sim.add_argument("--stop-time", type=float, metavar="T",
                     help="stop time in s (default: the experiment annotation, else 1)")
    sim.add_argument("--tolerance", type=float, metavar="TOL",
                     help="relative tolerance of the integrator (default: the experiment "
                          "annotation, else 1e-6)")
    grid = sim.add_mutually_exclusive_group()
    grid.add_argument("--interval", type=float, metavar="DT",
                      help="length of the output intervals in s")
    grid.add_argument("--intervals", type=int, metavar="N",
                      help="number of output intervals (default 500)")
    _add_override_option(sim)
    _add_redeclare_option(sim)
    sim.add_argument("-o", "--output", metavar="FILE",
                     help="write the results to FILE: " + " or ".join(_OUTPUT_FORMATS))
    sim.add_argument("--vars", metavar="REGEX",
                     help="the variables to show and write: those whose name matches REGEX "
                          "(a Python regular expression, searched anywhere in the name)")
    sim.add_argument("--plot", metavar="FILE.png",
                     help="plot the selected variables (the first 12) to an image file")
    sim.add_argument("--quiet", "-q", action="store_true",
                     help="print only errors and warnings (no progress bar, no summary)")
    sim.add_argument("--verbose", "-v", action="store_true",
                     help="after an error, also print what the numerical solvers (CasADi, "
                          "SUNDIALS) printed, whole")
    _add_path_option(sim)

    cmp = sub.add_parser(
        "compare", help="simulate two or more models and tabulate their outputs side by side",
        description="Compile and simulate each model once (over its experiment, or "
                    "--stop-time) and print one row per variable, one column per model, "
                    "with the model's __pml_reference values and the relative difference "
                    "where it gives them.")
    cmp.add_argument("models", nargs="+", metavar="MODEL",
                     help="two or more models (full names or unique suffixes)")
    cmp.add_argument("--at", type=float, metavar="T",
                     help="the time of the values in s (default: each model's stop time)")
    cmp.add_argument("--vars", metavar="REGEX",
                     help="the variables: those whose name matches REGEX (default: the "
                          "models' top-level outputs)")
    cmp.add_argument("--format", choices=("table", "json", "csv"), default="table",
                     help="a text table (default), JSON {model: {variable: value}} or CSV")
    cmp.add_argument("--plot", metavar="FILE.png",
                     help="plot the histories of --plot-vars of every model, one axis per "
                          "variable")
    cmp.add_argument("--plot-vars", metavar="V1,V2,...",
                     help="the variables to plot (default: the first variable of the first "
                          "model's __pml_reference that changes in time, else the first "
                          "of the table that does)")
    cmp.add_argument("--stop-time", type=float, metavar="T",
                     help="stop time in s of every model (default: its experiment "
                          "annotation, extended to --at if that is later)")
    cmp.add_argument("--tolerance", type=float, metavar="TOL",
                     help="relative tolerance (default: each model's experiment annotation)")
    _add_override_option(cmp)
    _add_redeclare_option(cmp)
    _add_path_option(cmp)

    _add_animate_parser(sub)
    _add_sweep_parser(sub)

    explain = sub.add_parser("explain", help="explain a diagnostic code (e.g. F411)",
                             description="Print the phase and the meaning of a diagnostic "
                                         "code such as P102 or F411.")
    explain.add_argument("code", metavar="CODE", help="a diagnostic code, e.g. F411")
    return ap


def _add_sweep_parser(sub) -> None:
    sw = sub.add_parser(
        "sweep", help="simulate a model at many parameter points (on Dask) and tabulate outputs",
        description="Simulate a model at many points (a grid, Latin hypercube or Sobol "
                    "samples, or a CSV of points) on a local Dask cluster or an existing "
                    "one, and write one row per point (parameters, outputs, status, error, "
                    "wall time). TARGET is a model, or a TOML study file that describes the "
                    "sweep (then only the run, simulation and plot options apply).")
    sw.add_argument("target", metavar="MODEL-or-STUDY.toml",
                    help=_MODEL_HELP + "; or a .toml study file")
    sw.add_argument("--file", "-f", metavar="FILE", help="the file that defines the model")
    sw.add_argument("--param", "-P", action="append", default=[], metavar="NAME=VALUES",
                    help="a swept parameter (repeatable): values 'k=1,2,3', a range "
                         "'k=1.5:3.5' (sampled by lhs/sobol), 'k=1.5:3.5:5' (5 grid values), "
                         "'k=1e-3:1e-1:log' or 'k=1e-3:1e-1:5:log' (log scale)")
    sw.add_argument("--choose", action="append", default=[], metavar="COMPONENT=CLASS,...",
                    help="a swept redeclaration (repeatable): the classes to try for a "
                         "replaceable component, e.g. 'boat.energy.panel=Pkg.A,Pkg.B'")
    _add_redeclare_option(sw)
    sw.add_argument("--keep", action="append", default=[], metavar="NAME=EXPR",
                    help="an output (repeatable): a variable name (its final value) or "
                         "NAME=EXPRESSION, e.g. 'v=mean(velocity_m_s, stop - 5, stop)'; "
                         "functions: final initial at mean integral max min rms std, abs "
                         "sqrt exp log log10 sin cos tan tanh sign")
    sw.add_argument("--design", choices=("grid", "lhs", "sobol", "points"),
                    help="grid: every combination (default); lhs, sobol: --samples points; "
                         "points: the rows of --points")
    sw.add_argument("--samples", type=int, metavar="N", help="number of lhs/sobol samples")
    sw.add_argument("--seed", type=int, metavar="S", help="seed of the lhs/sobol samples "
                                                          "(default 0)")
    sw.add_argument("--points", metavar="FILE.csv",
                    help="a CSV of points: one column per parameter (a column of class "
                         "names is a redeclaration)")
    sw.add_argument("--start-time", type=float, metavar="T", help="start time of each run")
    sw.add_argument("--stop-time", type=float, metavar="T", help="stop time of each run")
    sw.add_argument("--tolerance", type=float, metavar="TOL", help="relative tolerance")
    grid = sw.add_mutually_exclusive_group()
    grid.add_argument("--interval", type=float, metavar="DT", help="output interval in s")
    grid.add_argument("--intervals", type=int, metavar="N", help="number of output intervals")
    sw.add_argument("--workers", "-j", type=int, metavar="N",
                    help="processes of the local cluster (default: the number of cores, "
                         "at most 8)")
    sw.add_argument("--scheduler", metavar="ADDRESS",
                    help="use a running Dask cluster (e.g. tcp://host:8786) instead of a "
                         "local one")
    sw.add_argument("--batch", type=int, metavar="N", help="points per task (default: "
                                                           "several tasks per worker)")
    sw.add_argument("-o", "--output", metavar="FILE",
                    help="write the results to FILE (.parquet or .csv); if it exists, the "
                         "points in it are skipped (the sweep resumes)")
    sw.add_argument("--restart", action="store_true",
                    help="ignore the points already in --output and run them all again")
    sw.add_argument("--retry-failed", action="store_true",
                    help="run the failed points of --output again")
    sw.add_argument("--plot", metavar="FILE.png",
                    help="scatter of two outputs (--axes) with the Pareto front, beside "
                         "parallel coordinates of all columns")
    sw.add_argument("--axes", nargs="+", metavar="COLUMN[:min|:max]",
                    help="X Y [COLOR] of the plot; ':min'/':max' are the directions of the "
                         "Pareto front (default: X min, Y max; COLOR counts when marked)")
    sw.add_argument("--quiet", "-q", action="store_true",
                    help="print only errors (no progress bar, no summary)")
    _add_path_option(sw)


_INTEGER = re.compile(r"[+-]?[0-9]+")


def _overrides(items: list[str]) -> dict[str, float | int | bool]:
    """`--override` values as Python values: true/false are Booleans, whole numbers are
    ints, others floats; the API checks them against the types of the model's variables."""
    out: dict[str, float | int | bool] = {}
    for item in items:
        for part in item.split(","):
            if not part.strip():
                continue
            name, sep, value = part.partition("=")
            if not sep or not name.strip():
                raise _UsageError(f"--override expects NAME=VALUE, got '{part}'")
            v = value.strip()
            if v.lower() in ("true", "false"):
                out[name.strip()] = v.lower() == "true"
            elif _INTEGER.fullmatch(v):
                out[name.strip()] = int(v)
            else:
                try:
                    out[name.strip()] = float(v)
                except ValueError:
                    raise _UsageError(f"--override: '{v}' is not a number, true or false "
                                      f"(in '{part}')") from None
    return out


def _redeclarations(items: list[str]) -> dict[str, str]:
    """`--redeclare a.b=Pkg.C,d=E` as {path: class name}; the API checks the names."""
    out: dict[str, str] = {}
    for item in items:
        for part in item.split(","):
            if not part.strip():
                continue
            name, sep, cls = (x.strip() for x in part.partition("="))
            if not sep or not name or not cls:
                raise _UsageError(f"--redeclare expects COMPONENT=CLASS (like "
                                  f"'boat.propulsion=Pkg.Jet'), got '{part}'")
            if name in out and out[name] != cls:
                raise _UsageError(f"--redeclare: '{name}' is redeclared twice "
                                  f"({out[name]}, {cls})")
            out[name] = cls
    return out


class _UsageError(Exception):
    """A command-line argument that cannot be used: exit 2, with the message."""


def _pattern(text: str | None) -> re.Pattern | None:
    if text is None:
        return None
    try:
        return re.compile(text)
    except re.error as e:
        raise _UsageError(f"--vars: '{text}' is not a valid regular expression: {e}") from None


def _writable(option: str, path: str, formats: Sequence[str]) -> None:
    """Refuse, before any work, an output file whose format is unknown or whose directory
    does not exist or cannot be written."""
    p = Path(path)
    if p.suffix.lower() not in formats:
        raise _UsageError(f"{option}: cannot write '{path}': the supported formats are "
                          + ", ".join(formats))
    folder = p.parent
    if not folder.is_dir():
        raise _UsageError(f"{option}: cannot write '{path}': the directory '{folder}' does "
                          f"not exist")
    if not os.access(folder, os.W_OK):
        raise _UsageError(f"{option}: cannot write '{path}': the directory '{folder}' is not "
                          f"writable")


def _plot_formats() -> tuple[str, ...]:
    # matplotlib is imported only when --plot is given (it takes about 0.3 s)
    from matplotlib.backend_bases import FigureCanvasBase

    return tuple(sorted("." + ext for ext in FigureCanvasBase.get_supported_filetypes()))


def _model_and_file(args: argparse.Namespace) -> tuple[str, str | None]:
    """MODEL may be a file (`pml simulate M.nmo`): then its single model is meant."""
    if api.looks_like_file(args.model):
        if args.file is not None:
            raise _UsageError(f"MODEL '{args.model}' is a file, and --file is given too: "
                              f"give the model's name with --file")
        return "", args.model
    return args.model, args.file


# the command line's names of the API's arguments, for its messages
_OPTION_OF = {"start_time": "--start-time", "stop_time": "--stop-time",
              "tolerance": "--tolerance", "intervals": "--intervals", "interval": "--interval",
              "parameters": "--override", "redeclare": "--redeclare"}

_BAR_DELAY = 1.0  # s: no progress bar on shorter runs


def _terminal() -> bool:
    return sys.stdout.isatty() and sys.stderr.isatty()


class _ProgressBar:
    """The simulated time reached, as a bar on stderr (rich), for runs longer than
    `_BAR_DELAY`, and only when stdout and stderr are terminals (not in pipes or tests);
    `enabled=False` keeps it hidden (--quiet)."""

    def __init__(self, t0: float, t1: float, enabled: bool) -> None:
        import time

        self.t0, self.t1 = t0, t1
        self.enabled = enabled and _terminal()
        self.clock = time.perf_counter
        self.started = self.clock()
        self.bar = None
        self.task = None

    def __call__(self, t: float) -> None:
        if not self.enabled:
            return
        if self.bar is None:
            if self.clock() - self.started < _BAR_DELAY:
                return
            self._open()
        self.bar.update(self.task, completed=t - self.t0, t=f"{t:.4g}")

    def _open(self) -> None:
        # rich is imported only when a bar is shown (about 40 ms)
        from rich.console import Console
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

        self.bar = Progress(TextColumn("simulating"), BarColumn(),
                            TextColumn("t = {task.fields[t]} of " + f"{self.t1:.4g} s"),
                            TimeElapsedColumn(),
                            console=Console(file=sys.stderr, force_terminal=True),
                            transient=True)
        self.bar.start()
        self.task = self.bar.add_task("simulate", total=max(self.t1 - self.t0, 1e-300),
                                      t=f"{self.t0:.4g}")

    def close(self) -> None:
        if self.bar is not None:
            self.bar.stop()
            self.bar = None


def _cmd_simulate(args: argparse.Namespace) -> int:
    overrides = _overrides(args.override)
    select = _pattern(args.vars)
    if args.output:
        _writable("-o/--output", args.output, _OUTPUT_FORMATS)
    if args.plot:
        _writable("--plot", args.plot, _plot_formats())
    name, file = _model_and_file(args)
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        bar = None
        try:
            # the overrides also shape the compile (numeric choices, parameters that have
            # no value in the model, structural parameters and start values)
            model = api.compile(name, args.path, file=file, cache=not args.no_cache,
                                parameters=overrides or None,
                                redeclare=_redeclarations(args.redeclare),
                                cache_model=not args.no_cache)
            e = model.experiment
            t0 = args.start_time if args.start_time is not None else (e.start_time or 0.0)
            t1 = args.stop_time if args.stop_time is not None else (
                e.stop_time if e.stop_time is not None else 1.0)
            # the callback is passed even when no bar is shown: the integration then pauses
            # at the same points in a terminal, a pipe or with --quiet (same results)
            bar = _ProgressBar(t0, t1, enabled=not args.quiet)
            res = model.simulate(start_time=args.start_time, stop_time=args.stop_time,
                                 tolerance=args.tolerance, interval=args.interval,
                                 intervals=args.intervals, parameters=overrides or None,
                                 progress=bar)
        finally:
            if bar is not None:
                bar.close()
            for w in caught:
                print(_warning_text(w.message), file=sys.stderr)
    names = [n for n in res.names if select.search(n)] if select else list(res.names)
    _write_results(res, names, args)
    if args.quiet:
        return EXIT_OK
    st = res.stats
    print(f"{model.name}: simulated {res.time[0]:g} .. {res.time[-1]:g} s in "
          f"{st.wall_time:.3g} s ({st.steps} steps, {st.events} events)")
    outputs = report.summary_rows(model.flat, res) if not args.vars else []
    if outputs:  # what the model says it computes, rather than its states
        print(f"outputs at t = {res.time[-1]:g} s:")
        sys.stdout.write(report.format_summary(outputs))
        if args.output:
            print(f"results written to {args.output}")
        return EXIT_OK
    shown = names if args.vars else model.states
    for n in list(shown)[:30]:
        unit = res.units.get(n)
        print(f"  {n} = {res.final(n):.6g}" + (f" {unit}" if unit else ""))
    if len(shown) > 30:
        print(f"  ... and {len(shown) - 30} more")
    if args.output:
        print(f"results written to {args.output}")
    return EXIT_OK


def _write_results(res, names: list[str], args: argparse.Namespace) -> None:
    """-o and --plot (each written whole or not at all: the results module writes to a
    temporary file and renames it)."""
    try:
        if args.output:
            if args.output.lower().endswith(".mat"):
                res.to_mat(args.output, names)
            else:
                res.to_csv(args.output, names)
        if args.plot:
            res.plot(*names[:12], path=args.plot)
    except OSError as e:
        raise _UsageError(f"cannot write '{e.filename or args.output}': {e.strerror or e}") \
            from None


def _cmd_flatten(args: argparse.Namespace) -> int:

    name, file = _model_and_file(args)
    model = api.flatten(name, args.path, file=file, cache=not args.no_cache,
                        check=not args.no_balance_check,
                        redeclare=_redeclarations(args.redeclare))
    sys.stdout.write(print_flat(model))
    return EXIT_OK


def _cmd_dump(args: argparse.Namespace) -> int:
    name, file = _model_and_file(args)
    if args.stage == "flat":

        sys.stdout.write(print_flat(api.flatten(name, args.path, file=file,
                                                cache=not args.no_cache, check=False,
                                                redeclare=_redeclarations(args.redeclare))))
        return EXIT_OK
    if args.stage == "drawing":  # what pml animate draws, the names resolved
        sys.stdout.write(print_drawing(api.flatten(
            name, args.path, file=file, cache=not args.no_cache, check=False,
            redeclare=_redeclarations(args.redeclare)).drawing))
        return EXIT_OK
    from .backend.dump import dump_dae, dump_structure  # lazy: CasADi (see api._LAZY)

    model = api.compile(name, args.path, file=file, cache=not args.no_cache,
                        redeclare=_redeclarations(args.redeclare))
    tr = model.compiled.trace
    sys.stdout.write(dump_structure(tr) if args.stage == "structure" else dump_dae(tr))
    return EXIT_OK


def _cmd_check(args: argparse.Namespace) -> int:
    redeclare = _redeclarations(args.redeclare)
    for target in args.targets:  # the first target with an error ends the command
        report = api.check(target, args.path, cache=not args.no_cache, redeclare=redeclare)
        for w in report.warnings:
            print(render(w), file=sys.stderr)
        if not args.quiet:
            n = len(report.classes)
            m = len(report.models)
            print(f"ok: {report.target} ({n} class{'es' if n != 1 else ''}, "
                  f"{report.files} file{'s' if report.files != 1 else ''} parsed, "
                  f"{m} model{'s' if m != 1 else ''} flattened and balanced)")
    return EXIT_OK


def _cmd_parse(args: argparse.Namespace) -> int:
    sd = api.parse_file(args.file, cache=not args.no_cache)
    if args.dump:

        print(dump(sd))
    if args.print_source:

        sys.stdout.write(print_stored_definition(sd))
    if not (args.dump or args.print_source):
        print(f"ok: {args.file} ({len(sd.classes)} top-level class"
              f"{'es' if len(sd.classes) != 1 else ''})")
    return EXIT_OK


def _cmd_explain(args: argparse.Namespace) -> int:

    entry = lookup(args.code)
    if entry is None:
        print(f"pml explain: error: '{args.code}' is not a pml diagnostic code (codes look "
              f"like P102 or F411; the list is in docs/error-codes.md)", file=sys.stderr)
        return EXIT_USAGE
    kinds = " or ".join(s.value for s in entry.severities)
    print(f"{entry.code}: {entry.meaning}")
    print(f"  phase: {entry.phase.title} ({entry.phase.range}); reported as: {kinds}")
    return EXIT_OK


def _cmd_compare(args: argparse.Namespace) -> int:
    if len(args.models) < 2:
        raise _UsageError("give two or more models to compare")
    select = _pattern(args.vars)
    plot_vars = [v.strip() for v in (args.plot_vars or "").split(",") if v.strip()]
    if args.plot_vars is not None and not args.plot:
        raise _UsageError("--plot-vars needs --plot FILE")
    if args.plot:
        _writable("--plot", args.plot, _plot_formats())
    if args.at is not None and args.stop_time is not None and args.at > args.stop_time:
        raise _UsageError(f"--at {args.at:g} is after --stop-time {args.stop_time:g}")
    overrides = _overrides(args.override)
    redeclare = _redeclarations(args.redeclare)
    models, results, times = [], [], []
    for name in args.models:
        model = api.compile(name, args.path, cache=not args.no_cache,
                            parameters=overrides or None, redeclare=redeclare,
                            cache_model=not args.no_cache)
        res, at = _run_for_comparison(model, args, overrides)
        models.append(model)
        results.append(res)
        times.append(at)
    if select is not None:
        names = [n for n in dict.fromkeys(n for r in results for n in r.names)
                 if select.search(n)]
        if not names:
            raise _UsageError(f"--vars: no variable of the models matches '{args.vars}'")
    else:
        names = list(dict.fromkeys(n for m in models for n in report.top_outputs(m.flat)))
        if not names:
            raise _UsageError("the models have no top-level outputs ('output Real v = ...'); "
                              "choose variables with --vars REGEX")
    try:
        table = report.compare([m.flat for m in models], results, names, times)
    except ValueError as e:
        where = "--at: " if args.at is not None else "the stop time: "
        raise _UsageError(f"{where}{e}; give --at inside every model's results") from None
    sys.stdout.write({"table": report.format_table, "json": report.format_json,
                      "csv": report.format_csv}[args.format](table))
    if args.plot:
        shown = plot_vars or [report.headline(models[0].flat, results, names)]
        unknown = [v for v in shown if not any(v in r for r in results)]
        if unknown:
            raise _UsageError(f"--plot-vars: no model has '{unknown[0]}'")
        try:
            report.plot_histories(results, shown, args.plot)
        except OSError as e:
            raise _UsageError(f"cannot write '{args.plot}': {e.strerror or e}") from None
    return EXIT_OK


def _run_for_comparison(model, args: argparse.Namespace, overrides: dict):
    """Simulate `model` for `pml compare`: over its experiment (or --stop-time, or on to
    --at if that is later), with an output point at --at; returns (result, time)."""
    e = model.experiment
    t0 = e.start_time or 0.0
    t1 = args.stop_time if args.stop_time is not None else (
        e.stop_time if e.stop_time is not None else 1.0)
    if args.at is not None and args.stop_time is None:
        t1 = max(t1, args.at)
    at = args.at if args.at is not None else t1
    if at < t0:
        raise _UsageError(f"--at {at:g} is before the start time {t0:g} of {model.name}")
    n = max(1, int(round((t1 - t0) / e.interval))) if e.interval and t1 == e.stop_time \
        else 500
    # a callback, as `pml simulate` always passes one: the integration pauses at the same
    # points, so both give the same numbers on the same grid
    res = model.simulate(stop_time=t1, tolerance=args.tolerance,
                         intervals=report.intervals_through(t0, t1, at, n),
                         parameters=overrides or None, progress=_no_progress)
    return res, at


def _cmd_sweep(args: argparse.Namespace) -> int:
    from . import sweep_cli  # the sweep's options and summary live beside the sweep

    return sweep_cli.run(args)


def _no_progress(t: float) -> None:
    """The progress callback of `pml compare` (no bar: several models run in turn)."""


def _add_animate_parser(sub) -> None:
    ani = sub.add_parser(
        "animate", help="simulate one or more models and animate their drawings side by side",
        description="Simulate each model (its experiment, or --stop-time) and write the "
                    "animation of its drawing (the components' __pml_shape annotations): "
                    "several models side by side on one time axis. .gif needs Pillow "
                    "(installed with matplotlib), .mp4 needs ffmpeg; .png writes the one "
                    "frame at --at.")
    ani.add_argument("models", metavar="MODEL", nargs="+", help=_MODEL_HELP)
    ani.add_argument("--file", "-f", metavar="FILE", help="the file that defines the models")
    ani.add_argument("-o", "--output", metavar="FILE", required=True,
                     help="the animation: .gif, .mp4 (ffmpeg), or .png for one frame")
    ani.add_argument("--fps", type=float, default=animate.DEFAULT_FPS, metavar="N",
                     help=f"frames per second of playback (default {animate.DEFAULT_FPS:g})")
    ani.add_argument("--duration", type=float, metavar="S",
                     help=f"length of the animation in s (default: the simulated time, at "
                          f"most {animate.MAX_DURATION:g} s: a longer run plays faster)")
    ani.add_argument("--result", action="append", default=[], metavar="RES.csv",
                     help="animate a result written before (pml simulate -o RES.csv, all "
                          "variables) instead of simulating: one per MODEL, in order; the "
                          "model gives the drawing")
    ani.add_argument("--at", type=float, metavar="T",
                     help="the time of the frame a .png shows (default: the stop time)")
    ani.add_argument("--stop-time", type=float, metavar="T",
                     help="stop time in s (default: the experiment annotation, else 1)")
    ani.add_argument("--tolerance", type=float, metavar="TOL",
                     help="relative tolerance of the integrator")
    _add_override_option(ani)
    _add_redeclare_option(ani)
    ani.add_argument("--quiet", "-q", action="store_true", help="print only errors")
    _add_path_option(ani)


_ANIMATION_FORMATS = (*sorted(animate.WRITERS), ".png")


def _saved_result(path: str, model) -> SimResult:
    """A result CSV written by `pml simulate -o` as a result of `model` (which gives the
    units and the drawing)."""
    try:
        header, data = read_csv(path)
    except OSError as e:
        raise _UsageError(f"--result: cannot read '{path}': {e.strerror or e}") from None
    except (ValueError, StopIteration):
        raise _UsageError(f"--result: '{path}' is not a result CSV (a header of quoted "
                          f"names, then rows of numbers)") from None
    if not header or header[0] != "time" or data.ndim != 2 or len(data) < 2:
        raise _UsageError(f"--result: '{path}' is not a result CSV with a time column and "
                          f"two or more rows")
    return SimResult(model.name, data[:, 0], header[1:], data[:, 1:].T,
                     units=model.compiled.dae.units, drawing=model.flat.drawing)


def _cmd_animate(args: argparse.Namespace) -> int:
    _writable("-o/--output", args.output, _ANIMATION_FORMATS)
    for option, value in (("--fps", args.fps), ("--duration", args.duration)):
        if value is not None and not value > 0:
            raise _UsageError(f"{option} must be positive, not {value:g}")
    if not args.output.lower().endswith(".png"):
        animate.check_writable(args.output)  # ffmpeg for .mp4: before any simulation
    if args.result and len(args.result) != len(args.models):
        n, k = len(args.models), len(args.result)
        raise _UsageError(f"--result: give one result file per MODEL ({n} model"
                          f"{'s' if n != 1 else ''}, {k} file{'s' if k != 1 else ''})")
    overrides = _overrides(args.override)
    redeclare = _redeclarations(args.redeclare)
    results = []
    for k, name in enumerate(args.models):
        file = args.file
        if api.looks_like_file(name):
            name, file = "", name
        model = api.compile(name, args.path, file=file, cache=not args.no_cache,
                            parameters=overrides or None, redeclare=redeclare,
                            cache_model=not args.no_cache)
        animate.check_drawn(model.name, model.flat.drawing)  # before the run, not after
        if args.result:
            results.append(_saved_result(args.result[k], model))
            continue
        results.append(model.simulate(stop_time=args.stop_time, tolerance=args.tolerance,
                                      parameters=overrides or None, progress=_no_progress))
    path = Path(args.output)
    if path.suffix.lower() == ".png":
        t = args.at if args.at is not None else max(r.time[-1] for r in results)
        anim = animate.animate(results, fps=args.fps, duration=args.duration)
        frame = int(abs(anim.times - t).argmin())
        save_figure(anim.draw_frame(frame), path)
        what = f"the frame at t = {anim.times[frame]:g} s"
    else:
        anim = animate.animate(results, fps=args.fps, duration=args.duration)
        if not args.quiet:
            print(f"drawing {anim.frames} frames ...", file=sys.stderr, flush=True)
        anim.save(path)
        what = f"{anim.frames} frames, {args.fps:g} fps"
    if not args.quiet:
        print(f"animation written to {path} ({what})")
    return EXIT_OK


_COMMANDS = {"check": _cmd_check, "parse": _cmd_parse, "flatten": _cmd_flatten,
             "simulate": _cmd_simulate, "dump": _cmd_dump, "explain": _cmd_explain,
             "compare": _cmd_compare, "animate": _cmd_animate, "sweep": _cmd_sweep}


def _warning_text(message) -> str:
    """'warning[R713]: ...' for a warning with a code (`SimulationWarning`), else
    'warning: ...'."""
    code = getattr(message, "code", None)
    return f"warning[{code}]: {message}" if code else f"warning: {message}"


def main(argv: Sequence[str] | None = None) -> int:
    """Run `pml` with `argv` (default: sys.argv[1:]) and return the exit code."""
    ap = _parser()
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:  # argparse exits 0 for --help/--version, 2 for bad usage
        return int(e.code or 0)
    if args.command is None:
        ap.print_help(sys.stderr)
        return EXIT_USAGE
    import warnings

    shown = warnings.showwarning
    # warnings (e.g. a parameter without a value) in words, not with pml's source lines
    warnings.showwarning = lambda message, *_a, **_k: print(_warning_text(message),
                                                            file=sys.stderr)
    try:
        return _COMMANDS[args.command](args)
    except _UsageError as e:
        print(f"pml {args.command}: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except api.ArgumentError as e:  # a value from the command line that the model refuses
        option = _OPTION_OF.get(e.argument, e.argument)
        print(f"pml {args.command}: error: {option}: {e.detail}", file=sys.stderr)
        if e.diagnostic.hint:
            print(f"  hint: {e.diagnostic.hint}", file=sys.stderr)
        return EXIT_USAGE
    except PmlError as e:
        print(e.render(), file=sys.stderr)
        output = getattr(e, "solver_output", ())
        if output and getattr(args, "verbose", False):
            print(f"--- what the numerical solvers printed ({len(output):,} lines) ---",
                  file=sys.stderr)
            print("\n".join(output), file=sys.stderr)
        n = len(e.diagnostics)
        if n > 1:
            print(f"{n} errors", file=sys.stderr)
        return EXIT_USER
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as e:  # noqa: BLE001 - every other exception is a bug in pml
        if os.environ.get("PML_DEBUG"):
            traceback.print_exc()
        print(f"internal error: {type(e).__name__}: {e}\n"
              f"This is a bug in pml {__version__}, not in your model; please report it with "
              f"the command you ran and the files it used (PML_DEBUG=1 shows the traceback).",
              file=sys.stderr)
        return EXIT_INTERNAL
    finally:
        warnings.showwarning = shown


if __name__ == "__main__":
    sys.exit(main())
