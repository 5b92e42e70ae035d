"""`pml.sweep`: many simulations of one model with other parameters, on Dask.

Consumes a `Study` (`sweep_study`: the model, what varies, the design, the outputs) or the
same as keyword arguments; produces a pandas DataFrame with one row per point (its
parameters, its outputs, `status` "ok" or "failed", the `error` of a failed point, its
`wall_time_s` and the `worker` that ran it), indexed by `point`, written to Parquet or CSV.

How it runs (the scheduling is Dask's, none is written here):
  * the points are grouped by structure: the redeclarations and the structural parameters
    (array sizes such as the number of panels, start values) they set. Each group is
    compiled once, here, through the on-disk model cache (a rerun compiles nothing);
  * each group's compiled model is sent once to every worker (`Client.scatter(...,
    broadcast=True)`) and its points are simulated in batches (tasks of several points,
    so that Dask's per-task cost is small beside the simulations);
  * a point that fails (its initialization, its integration, an output outside the run)
    is a row with status "failed" and the message; a worker that dies fails its batch;
    the others go on;
  * with a result file, the rows done so far are written to it (to a temporary file,
    then renamed: never half a file) every couple of seconds and at the end, also when
    interrupted; run the same sweep again and it skips the points in the file.

The cluster: `client=` (a `distributed.Client`) or `scheduler=` (an address) is used as
it is; otherwise a `LocalCluster` of `workers` processes, one thread each, is started for
the sweep and closed after it.
"""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from . import api
from .diagnostics import PmlError
from .errors import SweepError
from .flat import ir as F
from .sweep_results import (
    META_COLUMNS,
    RESTART,
    STATUS_FAILED,
    STATUS_OK,
    frame_of,
    pareto_front,
    read,
    same_point,
    write,
)
from .sweep_study import Study, load_study, make_points, make_study

__all__ = ["sweep", "pareto_front", "Study", "make_study", "load_study"]

_FORMATS = (".parquet", ".csv")
_FLUSH_PERIOD = 2.0  # s between writes of the result file


def _need(*modules: str) -> None:
    """Import `modules`, or raise SweepError R733 with the command that installs them."""
    import importlib

    missing = []
    for m in modules:
        try:
            importlib.import_module(m)
        except ImportError:
            missing.append(m)
    if missing:
        raise SweepError("R733", f"pml sweep needs {', '.join(missing)}, which "
                                 f"{'is' if len(missing) == 1 else 'are'} not installed",
                         hint="pip install 'pymodelica_lite[sweep]' (dask, distributed, "
                              "pandas, pyarrow)")


def sweep(model, parameters: Mapping | None = None, outputs=None, *,
          redeclare: Mapping | None = None, design: str | None = None,
          samples: int | None = None, seed: int | None = 0, points=None,
          file: str | os.PathLike | None = None, path=(),
          simulate: Mapping | None = None, workers: int | None = None, client=None,
          scheduler: str | None = None, result: str | os.PathLike | None = None,
          resume: bool = True, retry_failed: bool = False, batch_size: int | None = None,
          progress: bool | None = None, cache: bool = True):
    """Simulate `model` at many points and return a DataFrame of their outputs.

    `model`: a model name (with `file` and `path` as in `compile`), a compiled `Model`, a
    `Study`, or a TOML study file (`.toml`: its [run] settings are defaults for the
    keywords here).

    `parameters` maps flat names to values (a list: `[4, 5, 6]`) or ranges (a dict
    `{"min": 1.5, "max": 3.5}`, with `"steps"` for a grid and `"log": True`). A
    structural parameter (an array size) or a start value (`x.start`) is fine: the
    points are grouped and each group compiled once. `redeclare` maps replaceable
    components to a class name (fixed) or a list of class names (swept).

    `outputs`: a dict name -> expression (see `sweep_expr`: `"final(v)"`,
    `"mean(v, stop - 5, stop)"`, `"max(thrust_N) / panels_mass_kg"`), or a list of
    variable names (their final values).

    `design`: "grid" (every combination; the default), "lhs" or "sobol" (`samples`
    points from `scipy.stats.qmc`, `seed` for repeatability), or "points" (`points`: a
    CSV file or a DataFrame, one column per parameter). `simulate`: settings of each run
    (`stop_time`, `intervals`, `interval`, `tolerance`, `start_time`).

    Cluster: `client` (a `distributed.Client`) or `scheduler` (its address) is used
    unchanged; else a local cluster of `workers` processes (default: the number of
    cores, at most 8) is started and closed. `result` (`.parquet` or `.csv`) receives
    the rows as they come; when it exists, its points are skipped (`resume=False` starts
    again; `retry_failed=True` runs its failed points again). `batch_size`: points per
    task (default: enough tasks for every worker to get several). `progress`: a progress
    bar on stderr (default: when stderr is a terminal). `cache=False` compiles without
    the on-disk parse and model caches.

    The DataFrame's `attrs["sweep"]` holds the summary (points, ok, failed, wall time,
    rate, compiles). Raises `SweepError` (R730-R733) for a sweep that cannot run.
    """
    run: dict = {}
    if isinstance(model, Study):
        study = model
    elif isinstance(model, (str, os.PathLike)) and str(model).endswith(".toml"):
        study, run, _ = load_study(model)
    elif isinstance(model, api.Model):  # its groups compile as it was compiled
        study = make_study(model.name, parameters, outputs,
                           redeclare={**model.redeclare, **(redeclare or {})}, design=design,
                           samples=samples, seed=seed, points=points, file=model._file,
                           path=model._lib_path, simulate=simulate)
    else:
        study = make_study(model, parameters, outputs, redeclare=redeclare, design=design,
                           samples=samples, seed=seed, points=points, file=file, path=path,
                           simulate=simulate)
    compiled = model if isinstance(model, api.Model) else None
    settings = {"workers": workers, "scheduler": scheduler, "result": result,
                "batch_size": batch_size}
    for key, value in settings.items():  # a keyword given wins over the file's [run]
        if value is None:
            settings[key] = run.get({"result": "output", "batch_size": "batch"}.get(key, key))
    return _Sweep(study, compiled, settings, client=client, resume=resume,
                  retry_failed=retry_failed, progress=progress, cache=cache).run()


class _Sweep:
    """One sweep from its study to its DataFrame: the steps of `run`, in order."""

    def __init__(self, study: Study, model, settings: dict, *, client, resume: bool,
                 retry_failed: bool, progress: bool | None, cache: bool = True) -> None:
        self.study = study
        self.base = model
        self.given = model  # a compiled model given: its source and modifiers
        self.settings = settings
        self.client = client
        self.resume = resume
        self.retry_failed = retry_failed
        self.progress = progress
        self.cache = bool(cache)
        self.compile_time = 0.0
        self.compiles = 0
        self._labels = [e.label for e in study.outputs]

    def run(self):
        _need("pandas", "dask", "distributed")
        t_start = time.perf_counter()
        out = self._result_path()
        base = self._base_model()
        table = make_points(self.study, _kinds(base.flat))
        redeclared = self._redeclared_columns(table)
        self._check_names(base, table, redeclared)
        done = self._resumed(out, table)
        todo = [i for i in table.index if i not in done]
        groups = self._groups(base, table, todo, redeclared)
        rows = dict(done)
        ran = {"ok": 0, "failed": 0}
        if todo:
            self._execute(groups, table, rows, ran, out, redeclared)
        frame = frame_of(table, rows, self._labels)
        if out is not None:
            write(frame, out)
        wall = time.perf_counter() - t_start
        frame.attrs["sweep"] = _summary(frame, len(done), ran, wall, self.compiles,
                                        self.compile_time, self.workers_used)
        frame.attrs["sweep"]["parameters"] = list(table.columns)
        frame.attrs["sweep"]["run_time_s"] = self.run_time
        return frame

    workers_used = 0
    run_time = 0.0  # s from the first model sent to the last result

    # ------------------------------------------------------------------ preparation
    def _result_path(self) -> Path | None:
        r = self.settings.get("result")
        if r is None:
            return None
        p = Path(r)
        if p.suffix.lower() not in _FORMATS:
            raise SweepError("R730", f"cannot write the results to '{p}': the formats are "
                                     + ", ".join(_FORMATS))
        if not p.parent.is_dir():
            raise SweepError("R730", f"cannot write the results to '{p}': the directory "
                                     f"'{p.parent}' does not exist")
        if p.suffix.lower() == ".parquet":
            _need("pyarrow")
        return p

    def _compile(self, parameters: Mapping | None = None, redeclare: Mapping | None = None):
        s = self.study
        t0 = time.perf_counter()
        given = self.given
        try:
            return api.compile(s.model, s.path, file=s.file,
                               source=given._source if given is not None else None,
                               parameters={**(dict(given.compiled.overrides)
                                              if given is not None else {}),
                                           **(given._modifiers if given is not None else {}),
                                           **(parameters or {})},
                               redeclare={**s.redeclare, **(redeclare or {})},
                               cache=self.cache, cache_model=self.cache)
        finally:
            self.compile_time += time.perf_counter() - t0
            self.compiles += 1

    def _base_model(self):
        if self.base is None:
            self.base = self._compile()
        return self.base

    def _redeclared_columns(self, table) -> tuple[str, ...]:
        """The columns that name classes: the swept redeclarations, and the text columns
        of a table of points."""
        names = [d.name for d in self.study.dimensions if d.redeclare]
        for c in table.columns:
            if c not in names and table[c].map(lambda v: isinstance(v, str)).all():
                names.append(c)
        return tuple(names)

    def _check_names(self, model, table, redeclared) -> None:
        """Every swept name is a parameter or a start value of the model, every output
        reads names the model has; a redeclaration names a component path."""
        import difflib

        by_name = {v.name: v for v in model.flat.variables}
        params = sorted(n for n, v in by_name.items()
                        if v.variability in (F.Variability.PARAMETER, F.Variability.CONSTANT))
        for name in table.columns:
            if name in redeclared:
                if not api._PATH.fullmatch(name):
                    raise SweepError("R730", f"redeclare: '{name}' is not a component path")
                continue
            var = by_name.get(name)
            base, dot, attr = name.rpartition(".")
            if var is not None and var.variability not in (F.Variability.PARAMETER,
                                                           F.Variability.CONSTANT):
                raise SweepError("R730", f"'{name}' is a variable of {model.name}, not a "
                                         f"parameter", hint=f"to sweep its start value, name "
                                                            f"'{name}.start'")
            if var is None and not (dot and attr == "start" and base in by_name):
                if redeclared:
                    continue  # perhaps a parameter of a redeclared class: checked per group
                close = difflib.get_close_matches(name, params, n=3)
                raise SweepError("R730", f"{model.name} has no parameter '{name}'", hint=(
                    "did you mean " + ", ".join(f"'{c}'" for c in close) + "?") if close
                    else "list them with 'pml dump MODEL' (the flat model)")
        known = set(by_name) | set(model.parameters)
        for e in self.study.outputs:
            e.check(known)

    def _resumed(self, out: Path | None, table) -> dict:
        """point -> row of the points already in the result file (its failed points too,
        unless retry_failed); R732 if the file holds another study."""
        if out is None or not out.exists() or not self.resume:
            return {}
        old = read(out)
        labels = [e.label for e in self.study.outputs]
        expected = [*table.columns, *labels, *META_COLUMNS]
        if list(old.columns) != expected:
            raise SweepError("R732", f"the result file '{out}' has the columns "
                                     f"{', '.join(map(str, old.columns))}; this sweep writes "
                                     f"{', '.join(expected)}", hint=RESTART)
        rows = {}
        for point, row in old.iterrows():
            if point not in table.index or not same_point(row, table.loc[point]):
                raise SweepError("R732", f"the result file '{out}' holds another study: its "
                                         f"point {point} is not this sweep's point {point}",
                                 hint=RESTART)
            if row["status"] == STATUS_FAILED and self.retry_failed:
                continue
            rows[int(point)] = {k: row[k] for k in (*labels, *META_COLUMNS)}
        return rows

    def _groups(self, base, table, todo: list[int], redeclared) -> list:
        """[(model or the compile error's message, [point, ...])]: one compiled model per
        structure (the redeclarations and the structural parameters of the points)."""
        by_choice: dict[tuple, list[int]] = {}
        for i in todo:
            key = tuple((c, table.at[i, c]) for c in redeclared)
            by_choice.setdefault(key, []).append(i)
        groups = []
        for choice, pts in by_choice.items():
            # the structural values classified on the base model's flat names (a swapped
            # class has the same structural parameters as a rule; a run that finds one
            # more compiles it on its worker, which is slower but right)
            by_mods: dict[tuple, list[int]] = {}
            for i in pts:
                _, mods = api._split_values(base.flat, _parameters(table, i, redeclared),
                                            "parameters")
                by_mods.setdefault(tuple(sorted(mods.items())), []).append(i)
            for mods, members in by_mods.items():
                if not choice and _built_with(base, dict(mods)):
                    model = base
                else:
                    model = self._try_compile(dict(mods), dict(choice))
                if choice and not isinstance(model, str):
                    self._check_names_in(model, table, redeclared, dict(choice))
                groups.append((model, members))
        return groups

    def _check_names_in(self, variant, table, redeclared, choice) -> None:
        by_name = {v.name for v in variant.flat.variables}
        for name in table.columns:
            if name in redeclared:
                continue
            base, dot, attr = name.rpartition(".")
            if name not in by_name and not (dot and attr == "start" and base in by_name):
                shown = ", ".join(f"{k} = {v}" for k, v in choice.items())
                raise SweepError("R730", f"{variant.name} ({shown}) has no parameter '{name}'")

    def _try_compile(self, parameters, redeclare):
        """The compiled model, or the message of its compile error (its points fail)."""
        try:
            return self._compile(parameters, redeclare)
        except PmlError as e:
            return f"compile failed: {e}"

    # ------------------------------------------------------------------ running
    def _execute(self, groups, table, rows: dict, ran: dict, out, redeclared) -> None:
        client, close = self._connect()
        bar = _Progress(len(table), len(rows), self.progress)
        last_flush = time.perf_counter()
        futures = {}
        self.shared = []
        try:
            self.workers_used = max(1, len(client.nthreads()))
            t_run = time.perf_counter()
            futures = self._submit(client, groups, table, rows, ran, bar, redeclared)
            from distributed import as_completed

            for future in as_completed(list(futures)):
                batch = futures.pop(future)
                try:
                    results = future.result()
                except Exception as e:  # noqa: BLE001 - a dead worker fails its batch only
                    results = [_failed(i, f"the batch was lost: {type(e).__name__}: {e}")
                               for i in batch]
                for r in results:
                    rows[r.pop("point")] = r
                    ran["ok" if r["status"] == STATUS_OK else "failed"] += 1
                bar.update(ran)
                if out is not None and time.perf_counter() - last_flush > _FLUSH_PERIOD:
                    write(frame_of(table, rows, self._labels), out)
                    last_flush = time.perf_counter()
            self.run_time = time.perf_counter() - t_run
        finally:
            bar.close()
            pending = [*futures, *self.shared]
            if pending:  # release the models too: a closing cluster then loses no data
                client.cancel(pending)
            if out is not None and rows:
                write(frame_of(table, rows, self._labels), out)
            if close is not None:
                close()

    def _connect(self):
        """(the client, a function that closes what was started here, or None)."""
        from distributed import Client, LocalCluster

        if self.client is not None:
            return self.client, None
        address = self.settings.get("scheduler")
        if address:
            try:
                c = Client(address, timeout="10s")
            except (OSError, TimeoutError) as e:
                raise SweepError("R730", f"cannot connect to the Dask scheduler at '{address}':"
                                         f" {e}", hint="start one with 'dask scheduler' and "
                                                       "workers with 'dask worker ADDRESS'") \
                    from None
            return c, c.close
        n = self.settings.get("workers") or min(os.cpu_count() or 1, 8)
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise SweepError("R730", f"workers: a whole number of at least 1, got {n!r}")
        # one thread per process: CasADi and SUNDIALS hold the GIL while they integrate
        try:
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=40)
        except RuntimeError as e:  # "Nanny failed to start": usually the script's guard
            raise SweepError("R730", f"the local Dask cluster did not start: {e}", hint=(
                "the workers are new processes that import the main script: in a script, "
                "call pml.sweep under 'if __name__ == \"__main__\":'")) from None
        c = Client(cluster)

        def close():
            import logging

            # closing after Ctrl-C, the scheduler logs the comms it finds closed: noise
            log = logging.getLogger("distributed")
            level = log.level
            log.setLevel(logging.CRITICAL)
            try:
                c.close()
                cluster.close()
            finally:
                log.setLevel(level)

        return c, close

    def _submit(self, client, groups, table, rows, ran, bar, redeclared) -> dict:
        """Send each group's model to every worker once, then its points in batches;
        the points of a group that did not compile fail at once."""
        options = dict(self.study.simulate)
        outputs = self.study.outputs
        n_todo = sum(len(m) for _, m in groups)
        size = self.settings.get("batch_size") or max(1, min(
            16, math.ceil(n_todo / (4 * self.workers_used))))
        futures = {}
        for model, members in groups:
            if isinstance(model, str):
                for i in members:
                    rows[i] = _failed(i, model)
                    rows[i].pop("point")
                    ran["failed"] += 1
                bar.update(ran)
                continue
            shared = client.scatter(model, broadcast=True, hash=False)
            self.shared.append(shared)
            for k in range(0, len(members), size):
                batch = members[k:k + size]
                work = [(i, _structural(model, _parameters(table, i, redeclared)))
                        for i in batch]
                futures[client.submit(_run_batch, shared, work, outputs, options,
                                      pure=False)] = batch
        return futures


def _built_with(model, mods: dict) -> bool:
    """Whether `model` already has the structure `mods` asks for: the same modifiers, or
    structural parameters at the values it was compiled with (no start values)."""
    if not mods or mods == model._modifiers:
        return True
    known = model.parameters
    return all(not k.endswith(".start") and k in known and known[k] == v
               and model._modifiers.get(k, v) == v for k, v in mods.items())


def _structural(model, params: dict) -> dict:
    """`params` without the structural parameters and start values the compiled `model`
    already has (a run with them would compile again)."""
    _, mods = api._split_values(model.flat, params, "parameters")
    return {k: v for k, v in params.items() if k not in mods}


def _kinds(flat) -> dict[str, str]:
    """name -> 'real', 'integer' or 'boolean' for every variable of the flat model (and
    its `.start`)."""
    kinds = {}
    for v in flat.variables:
        kind = {F.BaseType.INTEGER: "integer", F.BaseType.ENUMERATION: "integer",
                F.BaseType.BOOLEAN: "boolean"}.get(v.type, "real")
        kinds[v.name] = kinds[v.name + ".start"] = kind
    return kinds


def _parameters(table, i: int, redeclared) -> dict:
    """The parameter values of point i, as Python numbers (not numpy scalars)."""
    out = {}
    for c in table.columns:
        if c in redeclared:
            continue
        v = table.at[i, c]
        out[c] = v.item() if isinstance(v, np.generic) else v
    return out


def _failed(point: int, message: str) -> dict:
    return {"point": point, "status": STATUS_FAILED, "error": message, "wall_time_s": 0.0,
            "worker": ""}


def _run_batch(model, work: list, outputs, options: dict) -> list[dict]:
    """On a worker: simulate each (point, parameters) of the batch and evaluate the
    outputs; a failure is the point's row, never the batch's."""
    try:
        from distributed import get_worker

        worker = get_worker().address
    except (ImportError, ValueError):
        worker = ""
    rows = []
    for point, params in work:
        t0 = time.perf_counter()
        row = {"point": point}
        try:
            res = model.simulate(parameters=params, **options)
            for e in outputs:
                row[e.label] = e.evaluate(res)
            row.update(status=STATUS_OK, error="")
        except PmlError as e:
            row.update(status=STATUS_FAILED, error=_message(e))
        except ValueError as e:  # an output that cannot be evaluated (a window outside)
            row.update(status=STATUS_FAILED, error=str(e))
        except Exception as e:  # noqa: BLE001 - a bug in pml fails this point, not the sweep
            row.update(status=STATUS_FAILED, error=f"internal error: {type(e).__name__}: {e}")
        row.update(wall_time_s=time.perf_counter() - t0, worker=worker)
        rows.append(row)
    return rows


def _message(e: PmlError) -> str:
    d = e.diagnostic
    text = f"{d.code}: {d.message}"
    return text + (f" (hint: {d.hint})" if d.hint else "")


def _summary(frame, resumed: int, ran: dict, wall: float, compiles: int,
             compile_time: float, workers: int) -> dict:
    n_ran = ran["ok"] + ran["failed"]
    ok = int((frame["status"] == STATUS_OK).sum()) if len(frame) else 0
    return {"points": len(frame), "ok": ok, "failed": len(frame) - ok, "resumed": resumed,
            "ran": n_ran, "failed_now": ran["failed"], "wall_time_s": wall,
            "points_per_s": n_ran / wall if wall > 0 else math.nan,
            "compiles": compiles, "compile_time_s": compile_time, "workers": workers}


# ---------------------------------------------------------------------- progress
class _Progress:
    """Points done, failed, and the rate, as a bar on stderr (rich)."""

    def __init__(self, total: int, already: int, enabled: bool | None) -> None:
        if enabled is None:
            enabled = sys.stderr.isatty()
        self.bar = None
        self.t0 = time.perf_counter()
        if not enabled:
            return
        from rich.console import Console
        from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                                   TimeRemainingColumn)

        self.bar = Progress(TextColumn("sweep"), BarColumn(), MofNCompleteColumn(),
                            TextColumn("failed {task.fields[failed]}"),
                            TextColumn("{task.fields[rate]} points/s"), TimeRemainingColumn(),
                            console=Console(file=sys.stderr), transient=True)
        self.bar.start()
        self.task = self.bar.add_task("sweep", total=total, completed=already, failed=0,
                                      rate="-")
        self.already = already

    def update(self, ran: dict) -> None:
        if self.bar is None:
            return
        n = ran["ok"] + ran["failed"]
        dt = time.perf_counter() - self.t0
        self.bar.update(self.task, completed=self.already + n, failed=ran["failed"],
                        rate=f"{n / dt:.1f}" if dt > 0 else "-")

    def close(self) -> None:
        if self.bar is not None:
            self.bar.stop()
            self.bar = None
