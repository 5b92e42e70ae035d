"""`pml sweep`: the command line of `pml.sweep` (the parser's options are in `cli`).

Consumes the parsed arguments; turns `--param`, `--choose`, `--keep` and the run options
into a `Study` (or reads a TOML study file), runs the sweep, prints its summary (points,
failures grouped by message, the outputs' ranges) and writes the plot.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from .cli import (
    EXIT_OK,
    EXIT_USER,
    _model_and_file,
    _plot_formats,
    _redeclarations,
    _UsageError,
    _writable,
)
from .sweep import pareto_front, sweep
from .sweep_study import load_study, make_study

_STUDY_ONLY = ("param", "choose", "keep", "design", "samples", "seed", "points", "file")


def _value(text: str, option: str):
    t = text.strip()
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        raise _UsageError(f"{option}: '{t}' is not a number, true or false") from None


def _params(items: list[str]) -> dict:
    """`--param` values: 'k=1,2,3' (values), 'k=lo:hi[:steps][:log]' (a range)."""
    out = {}
    for item in items:
        name, sep, spec = (x.strip() for x in item.partition("="))
        if not sep or not name or not spec:
            raise _UsageError(f"--param expects NAME=VALUES (like 'k=1,2,3' or 'k=1.5:3.5'), "
                              f"got '{item}'")
        if name in out:
            raise _UsageError(f"--param: '{name}' is given twice")
        if ":" in spec:
            parts = [p.strip() for p in spec.split(":")]
            log = parts[-1].lower() == "log"
            if log:
                parts = parts[:-1]
            if len(parts) not in (2, 3):
                raise _UsageError(f"--param {name}: a range is LO:HI, LO:HI:STEPS or with "
                                  f":log at the end, got '{spec}'")
            rng = {"min": _value(parts[0], f"--param {name}"),
                   "max": _value(parts[1], f"--param {name}")}
            if len(parts) == 3:
                steps = _value(parts[2], f"--param {name}")
                if not isinstance(steps, int) or isinstance(steps, bool):
                    raise _UsageError(f"--param {name}: STEPS is a whole number, got "
                                      f"'{parts[2]}'")
                rng["steps"] = steps
            if log:
                rng["log"] = True
            out[name] = rng
        else:
            out[name] = [_value(v, f"--param {name}") for v in spec.split(",") if v.strip()]
    return out


def _choices(items: list[str]) -> dict:
    out = {}
    for item in items:
        name, sep, spec = (x.strip() for x in item.partition("="))
        classes = [c.strip() for c in spec.split(",") if c.strip()]
        if not sep or not name or not classes:
            raise _UsageError(f"--choose expects COMPONENT=CLASS,CLASS (like "
                              f"'boat.energy.panel=Pkg.A,Pkg.B'), got '{item}'")
        out[name] = classes
    return out


def _keeps(items: list[str]) -> dict:
    out = {}
    for item in items:
        label, sep, expr = (x.strip() for x in item.partition("="))
        if not label:
            raise _UsageError(f"--keep expects NAME or NAME=EXPRESSION, got '{item}'")
        if label in out:
            raise _UsageError(f"--keep: the output '{label}' is given twice")
        out[label] = expr if sep else label
    return out


def _simulate_options(args) -> dict:
    return {k: getattr(args, k) for k in ("start_time", "stop_time", "tolerance", "interval",
                                          "intervals") if getattr(args, k) is not None}


def run(args) -> int:
    """Run `pml sweep` with the parsed `args`; returns the exit code."""
    run_opts, plot_opts = {}, {}
    if str(args.target).endswith(".toml"):
        given = [f"--{k.replace('_', '-')}" for k in _STUDY_ONLY if getattr(args, k)]
        if given:
            raise _UsageError(f"{', '.join(given)}: with a study file, describe the sweep in "
                              f"the file (only run, simulation and plot options apply here)")
        study, run_opts, plot_opts = load_study(args.target)
        study = dataclasses.replace(study, simulate={**study.simulate,
                                                     **_simulate_options(args)})
        if args.redeclare:
            study = dataclasses.replace(study, redeclare={
                **study.redeclare, **_redeclarations(args.redeclare)})
    else:
        name, file = _model_and_file(argparse_like(args))
        if not args.keep:
            raise _UsageError("give the outputs to keep: --keep NAME or --keep NAME=EXPR "
                              "(e.g. --keep 'v=final(velocity_m_s)')")
        study = make_study(name or "", _params(args.param), _keeps(args.keep),
                           redeclare={**_redeclarations(args.redeclare),
                                      **_choices(args.choose)},
                           design=args.design, samples=args.samples,
                           seed=args.seed if args.seed is not None else 0,
                           points=args.points, file=file, path=args.path,
                           simulate=_simulate_options(args))
    output = args.output or run_opts.get("output")
    if output:
        _writable("-o/--output", str(output), (".parquet", ".csv"))
    plot = args.plot or plot_opts.get("file")
    if plot:
        _writable("--plot", str(plot), _plot_formats())
    axes = _axes(args.axes or plot_opts.get("axes"), study, plot)
    frame = sweep(study, workers=args.workers or run_opts.get("workers"),
                  scheduler=args.scheduler or run_opts.get("scheduler"),
                  result=output, resume=not args.restart, retry_failed=args.retry_failed,
                  batch_size=args.batch or run_opts.get("batch"),
                  progress=None if not args.quiet else False, cache=not args.no_cache)
    summary = frame.attrs["sweep"]
    if plot and axes:
        _plot(frame, axes, plot, study.model)
    if not args.quiet:
        print(format_summary(frame, study.model or str(args.target)))
        if output:
            print(f"results written to {output}")
        else:
            print("the rows were not written anywhere: give -o results.parquet (or .csv) "
                  "to keep them (and to resume)")
        if plot:
            print(f"plot written to {plot}")
    return EXIT_USER if summary["points"] and summary["ok"] == 0 else EXIT_OK


class argparse_like:  # noqa: N801 - a view of the sweep's args as `_model_and_file` reads them
    def __init__(self, args) -> None:
        self.model = args.target
        self.file = args.file


def _axes(spec, study, plot) -> list[tuple[str, str | None]] | None:
    from .sweep_plot import parse_axis

    if spec is None:
        if not plot:
            return None
        labels = [e.label for e in study.outputs]
        if len(labels) < 2:
            raise _UsageError("--plot needs two outputs for its axes (--axes X Y [COLOR])")
        spec = labels[:3]
    if isinstance(spec, str):
        spec = spec.split()
    if not 2 <= len(spec) <= 3:
        raise _UsageError(f"--axes takes X Y [COLOR], got {len(spec)} names")
    defaults = ["min", "max", None]
    return [parse_axis(s, defaults[k]) for k, s in enumerate(spec)]


def _plot(frame, axes, path, model: str) -> None:
    from .sweep_plot import plot_sweep

    objectives = {name: sense for name, sense in axes if sense}
    front = pareto_front(frame, objectives)
    plot_sweep(frame, axes[0][0], axes[1][0], axes[2][0] if len(axes) > 2 else None,
               objectives=objectives, front=front, path=Path(path), title=model)


def format_summary(frame, model: str) -> str:
    """The summary printed after a sweep: counts, rate, failures by message, outputs."""
    s = frame.attrs["sweep"]
    lines = [f"{model}: {s['points']} points, {s['ok']} ok, {s['failed']} failed"
             + (f" ({s['resumed']} from the result file)" if s["resumed"] else "")]
    if s["ran"]:
        run = s.get("run_time_s") or s["wall_time_s"]
        lines.append(f"  ran {s['ran']} points in {s['wall_time_s']:.1f} s: {s['compiles']} "
                     f"compiles in {s['compile_time_s']:.1f} s, then {s['ran'] / run:.2f} "
                     f"points/s on {s['workers']} workers")
    failed = frame[frame["status"] != "ok"]
    if len(failed):
        lines.append("  failures:")
        counts = failed.groupby("error").size().sort_values(ascending=False)
        for message, n in list(counts.items())[:5]:
            first = failed.index[failed["error"] == message][:5].tolist()
            lines.append(f"    {n} x {message}  (points {', '.join(map(str, first))}"
                         f"{', ...' if n > 5 else ''})")
        if len(counts) > 5:
            lines.append(f"    ... and {len(counts) - 5} other messages")
    ok = frame[frame["status"] == "ok"]
    labels = [c for c in frame.columns if c not in ("status", "error", "wall_time_s",
                                                     "worker")]
    outs = [c for c in labels if c in ok.columns and c not in _param_columns(frame)]
    if len(ok) and outs:
        width = max(len(c) for c in outs)
        lines.append(f"  {'output':<{width}}  {'min':>11} {'median':>11} {'max':>11}")
        for c in outs:
            col = ok[c].astype(float)
            lines.append(f"  {c:<{width}}  {col.min():>11.5g} {col.median():>11.5g} "
                         f"{col.max():>11.5g}")
    return "\n".join(lines)


def _param_columns(frame) -> set:
    return set(frame.attrs.get("sweep", {}).get("parameters", ()))
