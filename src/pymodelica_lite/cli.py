"""`pml`: the command line. Parses arguments, calls `api`, prints diagnostics, sets the
exit code: 0 ok, 1 an error in the user's model, 2 bad command-line usage, 3 an internal
error (a bug in pml: reported in one line with a request to report it; `PML_DEBUG=1`
shows the traceback).
"""

from __future__ import annotations

import argparse
import os
import sys
import traceback
from collections.abc import Sequence

from . import api
from .version import __version__
from .diagnostics import PmlError

EXIT_OK, EXIT_USER, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3


def _add_path_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--path", "-p", action="append", default=[], metavar="DIR",
                   help="add DIR in front of the library search path (repeatable)")
    p.add_argument("--no-cache", action="store_true",
                   help="do not read or write the on-disk parse cache")


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="pml",
        description="pymodelica_lite: compile and check models written in the .nmo subset "
                    "of Modelica. Library search path: --path, the current directory, "
                    "PML_PATH, then the bundled library.",
    )
    ap.add_argument("--version", action="version", version=f"pml {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")

    check = sub.add_parser("check", help="check a file or a class (and all classes inside it)",
                           description="Check a .nmo/.mo file, a package directory, or a class "
                                       "given by its full name (e.g. Modelica.Mechanics).")
    check.add_argument("target", metavar="FILE-or-CLASS")
    _add_path_option(check)
    check.add_argument("--quiet", "-q", action="store_true", help="print nothing when all is well")

    parse = sub.add_parser("parse", help="parse one file; --dump prints its syntax tree",
                           description="Parse one .nmo/.mo file and report syntax errors.")
    parse.add_argument("file", metavar="FILE")
    parse.add_argument("--dump", action="store_true", help="print the syntax tree with spans")
    parse.add_argument("--print", dest="print_source", action="store_true",
                       help="print the file back as canonical Modelica text")
    parse.add_argument("--no-cache", action="store_true",
                       help="do not read or write the on-disk parse cache")
    flat = sub.add_parser("flatten", help="print the flat model of a class",
                          description="Instantiate and flatten a model and print the flat "
                                      "model as canonical text.")
    flat.add_argument("model", metavar="MODEL", help="full name or unique suffix of the model")
    flat.add_argument("--file", "-f", metavar="FILE", help="the file that defines the model")
    flat.add_argument("--no-balance-check", action="store_true",
                      help="print the flat model even if it is not balanced")
    _add_path_option(flat)

    dump = sub.add_parser("dump", help="print an intermediate form of a model",
                          description="Print the flat model, the structural analysis "
                                      "(aliases, incidence, index reduction, states) or the DAE "
                                      "handed to CasADi.")
    dump.add_argument("model", metavar="MODEL")
    dump.add_argument("--stage", choices=("flat", "structure", "dae"), default="flat")
    dump.add_argument("--file", "-f", metavar="FILE")
    _add_path_option(dump)

    sim = sub.add_parser("simulate", help="simulate a model and write or plot its results",
                         description="Compile and simulate a model. Settings: command line > "
                                     "the model's experiment annotation > defaults.")
    sim.add_argument("model", metavar="MODEL", help="full name or unique suffix of the model")
    sim.add_argument("--file", "-f", metavar="FILE", help="the file that defines the model")
    sim.add_argument("--start-time", type=float, metavar="T")
    sim.add_argument("--stop-time", type=float, metavar="T")
    sim.add_argument("--tolerance", type=float, metavar="TOL")
    grid = sim.add_mutually_exclusive_group()
    grid.add_argument("--interval", type=float, metavar="DT", help="output interval")
    grid.add_argument("--intervals", type=int, metavar="N", help="number of output intervals")
    sim.add_argument("--override", action="append", default=[], metavar="P=V[,P=V...]",
                     help="parameter values for this run")
    sim.add_argument("-o", "--output", metavar="FILE", help="write results (.csv or .mat)")
    sim.add_argument("--vars", metavar="REGEX", help="variables to show and write")
    sim.add_argument("--plot", metavar="FILE.png", help="plot the selected variables")
    _add_path_option(sim)

    explain = sub.add_parser("explain", help="explain a diagnostic code (e.g. F411)",
                             description="Print the phase and the meaning of a diagnostic "
                                         "code such as P102 or F411.")
    explain.add_argument("code", metavar="CODE")
    return ap


def _overrides(items: list[str]) -> dict[str, float]:
    out: dict[str, float] = {}
    for item in items:
        for part in item.split(","):
            if not part.strip():
                continue
            name, sep, value = part.partition("=")
            if not sep:
                raise _UsageError(f"--override expects NAME=VALUE, got '{part}'")
            v = value.strip()
            try:
                out[name.strip()] = {"true": 1.0, "false": 0.0}.get(v.lower(), None) \
                    if v.lower() in ("true", "false") else float(v)
            except ValueError:
                raise _UsageError(f"--override: '{v}' is not a number (in '{part}')") from None
    return out


class _UsageError(Exception):
    pass


def _progress_printer(t0: float, t1: float):
    import time as _t

    if not sys.stderr.isatty():
        return None, lambda: None
    start = _t.perf_counter()
    shown = [False]

    def show(t: float) -> None:
        if _t.perf_counter() - start < 1.0 and not shown[0]:
            return
        shown[0] = True
        frac = 0.0 if t1 == t0 else min(max((t - t0) / (t1 - t0), 0.0), 1.0)
        bar = "#" * int(30 * frac)
        sys.stderr.write(f"\r[{bar:<30}] {100 * frac:5.1f}%  t = {t:.4g}")
        sys.stderr.flush()

    def done() -> None:
        if shown[0]:
            sys.stderr.write("\n")

    return show, done


def _cmd_simulate(args: argparse.Namespace) -> int:
    try:
        overrides = _overrides(args.override)
    except _UsageError as e:
        print(f"pml simulate: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        done = None
        try:
            # the overrides also shape the compile (numeric choices, parameters that have
            # no value in the model)
            model = api.compile(args.model, args.path, file=args.file, cache=not args.no_cache,
                                parameters=overrides or None)
            e = model.experiment
            t0 = args.start_time if args.start_time is not None else (e.start_time or 0.0)
            t1 = args.stop_time if args.stop_time is not None else (e.stop_time or 1.0)
            show, done = _progress_printer(t0, t1)
            res = model.simulate(start_time=args.start_time, stop_time=args.stop_time,
                                 tolerance=args.tolerance, interval=args.interval,
                                 intervals=args.intervals, parameters=overrides or None,
                                 progress=show)
        finally:
            if done is not None:
                done()
            for w in caught:
                print(f"warning: {w.message}", file=sys.stderr)
    names = res.select(args.vars)
    if args.output:
        out = args.output
        if out.endswith(".mat"):
            res.to_mat(out, names)
        else:
            res.to_csv(out, names)
    if args.plot:
        res.plot(*names[:12], path=args.plot)
    shown = names if args.vars else model.states
    st = res.stats
    print(f"{model.name}: simulated {res.time[0]:g} .. {res.time[-1]:g} s in "
          f"{st.wall_time:.3g} s ({st.steps} steps, {st.events} events)")
    for n in list(shown)[:30]:
        unit = res.units.get(n)
        print(f"  {n} = {res.final(n):.6g}" + (f" {unit}" if unit else ""))
    if len(shown) > 30:
        print(f"  ... and {len(shown) - 30} more")
    if args.output:
        print(f"results written to {args.output}")
    return EXIT_OK


def _cmd_flatten(args: argparse.Namespace) -> int:
    from .flat.printer import print_flat

    model = api.flatten(args.model, args.path, file=args.file, cache=not args.no_cache,
                        check=not args.no_balance_check)
    sys.stdout.write(print_flat(model))
    return EXIT_OK


def _cmd_dump(args: argparse.Namespace) -> int:
    if args.stage == "flat":
        from .flat.printer import print_flat

        sys.stdout.write(print_flat(api.flatten(args.model, args.path, file=args.file,
                                                cache=not args.no_cache, check=False)))
        return EXIT_OK
    from .backend.dump import dump_dae, dump_structure

    model = api.compile(args.model, args.path, file=args.file, cache=not args.no_cache)
    tr = model.compiled.trace
    sys.stdout.write(dump_structure(tr) if args.stage == "structure" else dump_dae(tr))
    return EXIT_OK


def _cmd_check(args: argparse.Namespace) -> int:
    report = api.check(args.target, args.path, cache=not args.no_cache)
    from .diagnostics import render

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
        from .syntax.dump import dump

        print(dump(sd))
    if args.print_source:
        from .syntax.printer import print_stored_definition

        sys.stdout.write(print_stored_definition(sd))
    if not (args.dump or args.print_source):
        print(f"ok: {args.file} ({len(sd.classes)} top-level class"
              f"{'es' if len(sd.classes) != 1 else ''})")
    return EXIT_OK


def _cmd_explain(args: argparse.Namespace) -> int:
    from .errors import lookup

    entry = lookup(args.code)
    if entry is None:
        print(f"pml explain: error: '{args.code}' is not a pml diagnostic code (codes look "
              f"like P102 or F411; the list is in docs/error-codes.md)", file=sys.stderr)
        return EXIT_USAGE
    kinds = " or ".join(s.value for s in entry.severities)
    print(f"{entry.code}: {entry.meaning}")
    print(f"  phase: {entry.phase.title} ({entry.phase.range}); reported as: {kinds}")
    return EXIT_OK


_COMMANDS = {"check": _cmd_check, "parse": _cmd_parse, "flatten": _cmd_flatten,
             "simulate": _cmd_simulate, "dump": _cmd_dump, "explain": _cmd_explain}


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
    warnings.showwarning = lambda message, *_a, **_k: print(f"warning: {message}",
                                                            file=sys.stderr)
    try:
        return _COMMANDS[args.command](args)
    except PmlError as e:
        print(e.render(), file=sys.stderr)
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
