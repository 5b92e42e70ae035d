"""The public Python API: load libraries, parse and check models.

`import pymodelica_lite as pml` exposes these. The façade orders the phases and holds no
algorithms of its own; later stages (flatten, compile, simulate) join it as they land.

Longer than 600 lines because the checks of the arguments (`ArgumentError`, `_settings`,
`_split_values`, `_typed`) live here with the functions they guard; they are the first
candidates for a module of their own.
"""

from __future__ import annotations

import math
import numbers
import os
import re
import warnings
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import model_cache
from .diagnostics import Note, PmlError
from .errors import ArgumentError, LoadError
from .flat import ir as F
from .flat.balance import check_balance
from .frontend.library import EXTENSIONS, Library, LibraryClass, search_path
from .frontend.parse_cache import ParseCache
from .syntax import ast as A
from .syntax.parser import parse

# _LAZY: flattening (its connections use networkx), the structure passes (networkx) and
# the back end (CasADi) are imported where first used, so that `import pymodelica_lite`,
# `pml parse` and `pml --help` start without them (measured: the package imports in
# 0.18 s, frontend.flatten adds 0.08 s, backend.compile 0.15 s more). The function-local
# imports marked "lazy: see _LAZY" are these, and no others.

__all__ = ["parse", "parse_file", "library", "check", "CheckReport", "Library", "LibraryClass",
           "flatten", "find_model", "compile", "simulate", "Model", "ArgumentError"]


def library(path: Iterable[str | os.PathLike] = (), *, cache: bool = True) -> Library:
    """A lazy view of the classes on the search path (`path` first, then the current
    directory, `PML_PATH` and the bundled library)."""
    pc = ParseCache.default() if cache else ParseCache(None)
    return Library(search_path(_search_dirs(path)), pc)


def parse_file(file: str | os.PathLike, *, cache: bool = True) -> A.StoredDefinition:
    """Parse one file (through the on-disk cache unless `cache=False`)."""
    return library((), cache=cache).load_file(Path(file))


@dataclass(frozen=True, slots=True)
class CheckReport:
    """What `check` looked at: the classes found, how many files it parsed, and the
    models (non-partial models and blocks) it flattened and found balanced."""

    target: str
    classes: tuple[str, ...]
    files: int
    models: tuple[str, ...] = ()
    warnings: tuple = ()  # Diagnostics (e.g. an outer checked without its inner)


def looks_like_file(target: str) -> bool:
    return target.endswith(EXTENSIONS) or os.sep in target or Path(target).is_file()


def check(target: str, path: Iterable[str | os.PathLike] = (), *, cache: bool = True,
          redeclare: Mapping[str, str] | None = None) -> CheckReport:
    """Check a file or a class (with everything inside it): parse, then flatten and
    balance-check every model in it; raises `PmlError` with every problem found.
    `redeclare` (as in `compile`) applies to a target that holds one model."""
    redeclare = _redeclarations(redeclare)
    lib = library(path, cache=cache)
    if looks_like_file(target):
        p = Path(target)
        if p.is_dir():
            # a directory package: load it as a class from its parent directory
            lib = Library((p.resolve().parent, *lib.path), lib.cache)
            target = p.resolve().name
        else:
            sd = lib.load_file(p)
            lib.add_file(p)
            names = tuple(_walk_names(sd.classes, _prefix(sd)))
            models, warnings = _check_models(
                lib, [n for n, cd in _walk_defs(sd.classes, _prefix(sd)) if _is_model(cd)],
                redeclare)
            return CheckReport(str(p), names, lib.files_loaded, models, warnings)
    root = lib.find(target)
    classes = list(lib.walk(root))
    models, warnings = _check_models(lib, [c.dotted for c in classes if _is_model(c.definition)],
                                     redeclare)
    return CheckReport(root.dotted, tuple(c.dotted for c in classes), lib.files_loaded, models,
                       warnings)


def _is_model(cd: A.ClassDef) -> bool:
    return cd.restriction in (A.Restriction.MODEL, A.Restriction.BLOCK) and not cd.partial


def _check_models(lib: Library, names: list[str],
                  redeclare: dict[str, str] | None = None) -> tuple[tuple[str, ...], tuple]:
    """Flatten and balance-check each model; all their errors are reported together. A
    component model is checked on its own: its outers without inners act as their own
    inners, with a warning (returned with the names). Redeclarations name components of
    one model: with them, there must be one model."""
    import dataclasses

    from .frontend.flatten import flatten as _flatten  # lazy: see _LAZY

    if redeclare and len(names) != 1:
        shown = ", ".join(names[:5]) + (", ..." if len(names) > 5 else "")
        raise ArgumentError("redeclare", f"redeclarations apply to one model, and this target "
                                         f"holds {len(names)}" + (f": {shown}" if names else ""),
                            hint="check the model itself (its full name)")
    diagnostics, warnings = [], []
    for name in names:
        found: tuple = ()
        try:
            with _compiling():  # as in flatten and compile: room for deep expressions
                result = _flatten(lib, name, auto_inner=True, redeclare=redeclare)
                found = result.warnings
                check_balance(result.model, _diagnose_balance)
        except PmlError as e:
            diagnostics.extend(e.diagnostics)
        warnings.extend(dataclasses.replace(w, message=f"checking '{name}' on its own: "
                                                       f"{w.message}") for w in found)
    if diagnostics:
        raise PmlError.collect(diagnostics)
    return tuple(names), tuple(warnings)


def _walk_defs(classes: Iterable[A.ClassDef], prefix: tuple[str, ...]):
    for cd in classes:
        full = (*prefix, cd.name)
        yield ".".join(full), cd
        spec = cd.specifier
        if isinstance(spec, A.LongClassSpecifier):
            yield from _walk_defs((e for e in spec.elements if isinstance(e, A.ClassDef)), full)


def _prefix(sd: A.StoredDefinition) -> tuple[str, ...]:
    return sd.within.parts if sd.within is not None else ()


def _walk_names(classes: Iterable[A.ClassDef], prefix: tuple[str, ...]) -> Iterable[str]:
    for cd in classes:
        full = (*prefix, cd.name)
        yield ".".join(full)
        spec = cd.specifier
        if isinstance(spec, A.LongClassSpecifier):
            yield from _walk_names((e for e in spec.elements if isinstance(e, A.ClassDef)), full)





def find_model(name: str, lib: Library, *, file: str | os.PathLike | None = None) -> str:
    """The full name of a model given by full name, by a unique suffix (`Accelerate`), or
    as the only/named class of `file`. Raises `LoadError` L202 listing candidates."""

    if file is not None:
        sd = lib.load_file(Path(file))
        prefix = _prefix(sd)
        names = list(_walk_names(sd.classes, prefix))
        if not name:
            return _only_model(sd, file)
        hits = [n for n in names if n == name or n.endswith("." + name)]
        if len(hits) == 1:
            return hits[0]
        if not hits:
            raise LoadError("L202", f"class '{name}' not found in {file}", None,
                            hint="it defines: " + ", ".join(names[:12]))
        raise LoadError("L202", f"'{name}' is ambiguous in {file}", None,
                        hint="candidates: " + ", ".join(hits[:12]))
    if lib.lookup(tuple(name.split("."))) is not None:
        return name
    hits = [c for c in lib.classes_named(name.rsplit(".", 1)[-1])
            if c.endswith("." + name)]
    if len(hits) == 1:
        return hits[0]
    if len(hits) > 1:
        raise LoadError("L202", f"'{name}' is ambiguous", None,
                        hint="candidates: " + ", ".join(sorted(hits)[:12]))
    lib.find(name)  # raises the usual not-found error with suggestions
    return name


def _only_model(sd: A.StoredDefinition, file) -> str:
    """The model of a file given without a class name: its one top-level class if that is
    a model, else its only model (non-partial model or block) at any depth; L202 lists
    them when there are several."""

    prefix = _prefix(sd)
    if len(sd.classes) == 1 and _is_model(sd.classes[0]):
        return ".".join((*prefix, sd.classes[0].name))
    models = [n for n, cd in _walk_defs(sd.classes, prefix) if _is_model(cd)]
    if len(models) == 1:
        return models[0]
    if not models:
        raise LoadError("L202", f"{file} defines no model to simulate", None,
                        hint="it defines: " + ", ".join(list(_walk_names(sd.classes,
                                                                         prefix))[:12]))
    shown = ", ".join(models[:12]) + (f" and {len(models) - 12} more" if len(models) > 12
                                       else "")
    raise LoadError("L202", f"{file} defines {len(models)} models: {shown}; which one?", None,
                    hint=f"name it and give the file: 'pml simulate {models[0]} --file "
                         f"{file}' (in Python: compile('{models[0]}', file=...))")


def flatten(name: str, path: Iterable[str | os.PathLike] = (), *,
            file: str | os.PathLike | None = None, source: str | None = None,
            cache: bool = True, check: bool = True,
            redeclare: Mapping[str, str] | None = None):
    """The `FlatModel` of a model (full name or unique suffix; from the library path,
    `file` or `source`, as in `compile`, with `redeclare` as there); with `check`, also
    verify that it is balanced."""
    from .frontend.flatten import flatten as _flatten  # lazy: see _LAZY

    redeclare = _redeclarations(redeclare)
    lib, full = _locate(name, path, file, source, cache)
    with _compiling():
        model = _flatten(lib, full, redeclare=redeclare).model
        if check:
            check_balance(model, _diagnose_balance)
    return model


class _compiling:  # noqa: N801 - a context manager used like a function
    """While compiling: the cyclic garbage collector paused (the compiler's data has no
    cycles to collect, and the collector's scans were 30-40% of a large compile,
    benchmarks/simulate.py), and room for deep recursion in expression walkers."""

    def __enter__(self):
        import gc
        import sys

        self.gc = gc.isenabled()
        gc.disable()
        self.limit = sys.getrecursionlimit()
        sys.setrecursionlimit(max(self.limit, 8000))

    def __exit__(self, *exc):
        import gc
        import sys

        sys.setrecursionlimit(self.limit)
        if self.gc:
            gc.enable()
        return False


class Model:
    """A compiled model: simulate it as often as you like, with other parameters
    (`parameters={...}`) and settings; picklable, so sweeps can use processes."""

    def __init__(self, name: str, flat, compiled, *, lib_path=(), file=None, source=None,
                 redeclare: Mapping[str, str] | None = None):
        self.name = name
        self.redeclare = dict(redeclare or {})
        self.flat = flat
        self.compiled = compiled
        self._lib_path = tuple(str(p) for p in lib_path)
        self._file = str(file) if file is not None else None
        self._source = source

    @property
    def experiment(self):
        return self.flat.experiment

    @property
    def parameters(self) -> dict[str, float]:
        """The parameter values the model was compiled with (by flat name)."""
        return dict(self.compiled.parameters)

    @property
    def states(self) -> tuple[str, ...]:
        return self.compiled.dae.x

    def simulate(self, *, start_time: float | None = None, stop_time: float | None = None,
                 tolerance: float | None = None, intervals: int | None = None,
                 interval: float | None = None, parameters: Mapping[str, object] | None = None,
                 progress: Callable[[float], object] | None = None,
                 stop_on_chattering: bool = False):
        """Run the model and return its `SimResult`.

        Settings take command-line style precedence: arguments > the model's `experiment`
        annotation > defaults (0 to 1 s, 500 intervals, tolerance 1e-6). `intervals` (the
        number of output intervals) and `interval` (their length) exclude each other.

        `parameters` maps flat names to values for this run: numbers for Real
        parameters, whole numbers for Integer ones, True/False for Boolean ones. A name
        `x.start` sets the start value of the variable `x` (a guess for initialization,
        or its initial value if it is `fixed`). Parameters are inputs of the compiled
        functions; a start value or a structural parameter (an array size, a condition)
        flattens and compiles again (once per distinct set of values, then cached).

        `progress(t)` is called with the simulated time reached (non-decreasing): the
        integration pauses at every 5 % of the output grid (or at every output point if
        there are fewer than 20) and then calls it, but at most once every 0.1 s of wall
        time; it is always called once at the end with the time the run ended at. With a
        callback the integrator restarts at those points, which can change results
        within the tolerance. Every wrong argument raises `ArgumentError` (a `PmlError`,
        code R709) naming it.

        A when-condition still true right after its reinit (a bouncing ball at rest) is
        a warning (R712) and the run goes on, as the Modelica semantics say;
        `stop_on_chattering=True` ends the run there instead (like terminate()).
        """
        from .backend.run import simulate as run  # lazy: see _LAZY
        from .backend.simulate import SimOptions  # lazy: see _LAZY

        params, mods = _split_values(self.flat, _mapping("parameters", parameters),
                                     "parameters")
        if progress is not None and not callable(progress):
            raise ArgumentError("progress", f"expected a function of the time, got "
                                            f"{_shown(progress)}")
        t0, t1, tol, n = _settings(self.flat.experiment, start_time, stop_time, tolerance,
                                   intervals, interval)
        options = SimOptions(start_time=t0, stop_time=t1, intervals=n, tolerance=tol,
                             max_window=-(-n // _PROGRESS_STEPS) if progress else None,
                             stop_on_chattering=bool(stop_on_chattering))
        model = self
        if mods and {**self._modifiers, **mods} != self._modifiers:
            model = self._recompiled({**self._modifiers, **mods})
        report = _Progress(progress) if progress is not None else None
        result = run(model.compiled, options, params or None, report)
        if report is not None:
            report.finish(float(result.time[-1]))
        return result

    _modifiers: dict = {}

    def __getstate__(self) -> dict:
        # the models recompiled for other structural values are a cache: a pickle (a
        # sweep sends one to every worker) carries this model alone
        state = dict(self.__dict__)
        state.pop("_variants", None)
        return state

    def _recompiled(self, modifiers: dict) -> Model:
        key = tuple(sorted(modifiers.items()))
        cache = self.__dict__.setdefault("_variants", {})
        if key not in cache:
            # with the parameter values it was compiled with (they are not modifiers)
            cache[key] = compile(self.name, self._lib_path, file=self._file, source=self._source,
                                 parameters=dict(self.compiled.overrides),
                                 modifiers=modifiers, redeclare=self.redeclare)
        return cache[key]


# the progress callback: after every 1/_PROGRESS_STEPS of the output grid, at most once per
# _PROGRESS_PERIOD s of wall time. Each pause restarts the integrator; 20 restarts changed
# results by less than the tolerance (x' = -x at 1e-6: 2.8e-6 against 3.4e-6 without), 100
# made the error 20 times larger.
_PROGRESS_STEPS = 20
_PROGRESS_PERIOD = 0.1


class _Progress:
    """The user's progress callback, called at most every `_PROGRESS_PERIOD` s of wall time,
    and once more at the end if the last call was not there."""

    def __init__(self, callback: Callable[[float], object]) -> None:
        import time

        self.callback = callback
        self.clock = time.perf_counter
        self.last = self.clock()
        self.reported: float | None = None

    def __call__(self, t: float) -> None:
        now = self.clock()
        if now - self.last >= _PROGRESS_PERIOD:
            self.last = now
            self.reported = t
            self.callback(t)

    def finish(self, t: float) -> None:
        if self.reported != t:
            self.reported = t
            self.callback(t)


def _shown(value: object) -> str:
    """A value as a message shows it: its repr (shortened) and its type."""
    text = repr(value)
    if len(text) > 40:
        text = text[:37] + "..."
    return f"{text} (of type {type(value).__name__})"


def _number(argument: str, value: object) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ArgumentError(argument, f"expected a number, got {_shown(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise ArgumentError(argument, f"expected a finite number, got {x}")
    return x


def _positive(argument: str, value: object) -> float:
    x = _number(argument, value)
    if x <= 0:
        raise ArgumentError(argument, f"must be positive, got {x:g}")
    return x


def _settings(e, start_time, stop_time, tolerance, intervals, interval):
    """(start, stop, tolerance, intervals) from the arguments (checked), the experiment
    annotation `e` and the defaults."""
    if intervals is not None and interval is not None:
        raise ArgumentError("intervals", "give either intervals (their number) or interval "
                                         "(their length), not both")
    t0 = _number("start_time", start_time) if start_time is not None else (e.start_time or 0.0)
    t1 = _number("stop_time", stop_time) if stop_time is not None else (
        e.stop_time if e.stop_time is not None else 1.0)
    if t1 <= t0:
        where = "" if stop_time is not None else " (from the experiment annotation)"
        raise ArgumentError("stop_time", f"the stop time {t1:g}{where} is not after the start "
                                         f"time {t0:g}")
    tol = _positive("tolerance", tolerance) if tolerance is not None else (e.tolerance or 1e-6)
    if tol >= 1:
        raise ArgumentError("tolerance", f"a relative tolerance below 1 is expected, got {tol:g}")
    if intervals is not None:
        if isinstance(intervals, (bool, np.bool_)) or not isinstance(intervals, numbers.Integral):
            raise ArgumentError("intervals", f"expected a whole number, got {_shown(intervals)}")
        if intervals < 1:
            raise ArgumentError("intervals", f"at least 1 output interval, got {intervals}")
        return t0, t1, tol, int(intervals)
    step = _positive("interval", interval) if interval is not None else e.interval
    return t0, t1, tol, max(1, int(round((t1 - t0) / step))) if step else 500


def _mapping(argument: str, values: object) -> Mapping:
    if values is None:
        return {}
    if not isinstance(values, Mapping):
        raise ArgumentError(argument, f"expected a dict of names to values, got {_shown(values)}")
    for key in values:
        if not isinstance(key, str):
            raise ArgumentError(argument, f"names are strings, got {_shown(key)}")
    return values


_BY_NAME: dict[int, tuple[object, dict]] = {}


def _variables_by_name(flat) -> dict:
    """name -> FlatVar of a flat model, built once per model (a sweep simulates one model
    many times: building it per run cost more than the run of a small model)."""
    hit = _BY_NAME.get(id(flat))
    if hit is None or hit[0] is not flat:
        if len(_BY_NAME) > 64:
            _BY_NAME.clear()
        hit = _BY_NAME[id(flat)] = (flat, {v.name: v for v in flat.variables})
    return hit[1]


def _split_values(flat, values: Mapping, argument: str) -> tuple[dict, dict]:
    """`values` (names to values, from the user) as (parameter values for a run,
    modifiers that need another flattening: start values and structural parameters),
    each converted to its variable's type. Unknown names are left in the parameter
    values, for the parameter evaluation to report with suggestions (R702)."""

    if not values:
        return {}, {}
    by_name = _variables_by_name(flat)
    fixed_kinds = (F.Variability.PARAMETER, F.Variability.CONSTANT)
    params: dict = {}
    mods: dict = {}
    for key, value in values.items():
        var = by_name.get(key)
        if var is not None and var.variability in fixed_kinds:
            typed = _typed(var, key, value, argument)
            (mods if key in flat.structural_parameters else params)[key] = typed
            continue
        if var is not None:
            raise ArgumentError(argument, f"'{key}' is a variable, not a parameter", name=key,
                                hint=f"to set its start value, give '{key}.start'")
        base, dot, attr = key.rpartition(".")
        if dot and attr == "start" and base in by_name:
            if "[" in base:
                raise ArgumentError(
                    argument, f"'{base}' is an element of an array: its start value cannot "
                              f"be set on its own", name=key,
                    hint="set the start values of the whole array in the model (with 'each' "
                         "for one value for all)")
            mods[key] = _typed(by_name[base], key, value, argument)
            continue
        params[key] = value
    return params, mods


def _typed(var, key: str, value: object, argument: str) -> float | int | bool:
    """`value` as a value of `var`'s type: a Boolean takes True/False only, an Integer a
    whole number, a Real any finite number (spec 4.9: no implicit conversion to
    Boolean or from Real to Integer)."""

    kind = var.type
    if kind is F.BaseType.BOOLEAN:
        if isinstance(value, (bool, np.bool_)):
            return bool(value)
        raise ArgumentError(argument, f"'{key}' is a Boolean: give true or false, not "
                                      f"{value!r}", name=key)
    if kind is F.BaseType.STRING:
        raise ArgumentError(argument, f"'{key}' is a String; it cannot be set for a run",
                            name=key)
    noun = {F.BaseType.INTEGER: "an Integer", F.BaseType.ENUMERATION: "an enumeration"}.get(
        kind, "a Real")
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ArgumentError(argument, f"'{key}' is {noun}: {_shown(value)} is not a number",
                            name=key)
    x = float(value)
    if not math.isfinite(x):
        raise ArgumentError(argument, f"'{key}' is {noun}: {x} is not a finite number",
                            name=key)
    if kind in (F.BaseType.INTEGER, F.BaseType.ENUMERATION):
        if not x.is_integer():
            raise ArgumentError(argument, f"'{key}' is {noun}: {value!r} is not a whole number",
                                name=key)
        return int(value) if isinstance(value, numbers.Integral) else int(x)
    return x


def compile(name: str, path: Iterable[str | os.PathLike] = (), *,  # noqa: A001 - the API verb
            file: str | os.PathLike | None = None, source: str | None = None,
            parameters: dict[str, float] | None = None, cache: bool = True,
            modifiers: dict[str, float] | None = None,
            redeclare: Mapping[str, str] | None = None, cache_model: bool = False) -> Model:
    """Flatten and compile a model for simulation. `name` is a full class name or a unique
    suffix; the class may come from the library path, from `file`, or from `source` (the
    text of a .nmo file).

    `redeclare` replaces replaceable components: `{"boat.propulsion": "Pkg.Jet"}` is
    exactly the model extended with the modification `boat(redeclare Pkg.Jet
    propulsion)` (checked for plug compatibility against the element's constrainedby
    class; the class name is looked up as from a class beside the model).

    With `cache`, parsed files are kept on disk; with `cache_model` too (what `pml
    simulate` and `pml compare` do), the compiled model is kept there (`model_cache`),
    and compiling the same model again, in any process, unpickles it while none of the
    files and directories it was compiled from has changed (without the compile trace,
    `model.compiled.trace`, which only a fresh compile has)."""
    path = _search_dirs(path)
    parameters = _mapping("parameters", parameters)
    redeclare = _redeclarations(redeclare)
    request = None
    if cache and cache_model:
        request = model_cache.key(_cache_request(name, path, file, source, parameters,
                                                 modifiers, redeclare))
        hit = model_cache.load(request)
        if hit is not None:
            model, warned = hit
            for category, message in warned:  # what the compile said, said again
                warnings.warn(message, category, stacklevel=2)
            return model
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model, lib = _compile(name, path, file, source, parameters, cache, modifiers,
                              redeclare)
    warned = tuple((w.category, w.message) for w in caught)
    for w in caught:
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    if request is not None:
        _prepare_for_runs(model)
        model_cache.store(request, model, *lib.dependencies(), warned=warned)
    return model


def _prepare_for_runs(model: Model) -> None:
    """Build what every run builds first and a pickle keeps (the BLT plan of the initial
    system: a third of a warm `pml simulate` of the naval boat), before the model is
    stored; a failure here is left for the run to report."""
    try:
        model.compiled.default.init_plan()
    except Exception:  # noqa: BLE001 - the run builds it again and reports what fails
        pass


def _cache_request(name, path, file, source, parameters, modifiers, redeclare) -> tuple:
    """What a compile depends on besides the files it reads, for the model cache's key:
    the search path as absolute directories (the current one and PML_PATH included)."""
    dirs = tuple(os.path.abspath(p) for p in search_path(path))
    return (name, dirs, os.path.abspath(file) if file is not None else None, source,
            tuple(sorted((k, repr(v)) for k, v in parameters.items())),
            tuple(sorted((k, repr(v)) for k, v in (modifiers or {}).items())),
            tuple(sorted(redeclare.items())))


def _compile(name, path, file, source, parameters, cache, modifiers, redeclare):
    """`compile` without the model cache: (the model, the library it was read from)."""
    from .backend.compile import compile_flat  # lazy: see _LAZY
    from .frontend.flatten import flatten as _flatten  # lazy: see _LAZY

    lib, full = _locate(name, path, file, source, cache)
    mods = dict(modifiers or {})
    with _compiling():
        flat = _flatten(lib, full, mods, redeclare=redeclare).model
        values, more = _split_values(flat, parameters, "parameters")
        if more and {**mods, **more} != mods:
            # start values and structural parameters are modifiers: flatten with them
            mods = {**mods, **more}
            flat = _flatten(lib, full, mods, redeclare=redeclare).model
        check_balance(flat, _diagnose_balance)
        compiled = compile_flat(flat, values or None)
    model = Model(full, flat, compiled, lib_path=path, file=file, source=source,
                  redeclare=redeclare)
    model._modifiers = mods
    return model, lib


_PATH = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")


def _redeclarations(values: object) -> dict[str, str]:
    """The `redeclare` argument checked: component paths (`a.b.c`) to class names."""
    out: dict[str, str] = {}
    for path, cls in _mapping("redeclare", values).items():
        if not _PATH.fullmatch(path):
            raise ArgumentError("redeclare", f"'{path}' is not a component path (names "
                                             f"joined by dots, like 'boat.propulsion')",
                                name=path)
        if not isinstance(cls, str) or not _PATH.fullmatch(cls):
            raise ArgumentError("redeclare", f"'{path}': expected a class name (like "
                                             f"'Pkg.Sub.Class'), got {_shown(cls)}", name=path)
        out[path] = cls
    return out


def _search_dirs(path) -> tuple:
    """The `path` argument as a tuple of directories: one directory may be given alone."""
    if isinstance(path, (str, os.PathLike)):
        return (path,)
    try:
        dirs = tuple(path)
    except TypeError:
        raise ArgumentError("path", f"expected directories, got {_shown(path)}") from None
    for d in dirs:
        if not isinstance(d, (str, os.PathLike)):
            raise ArgumentError("path", f"expected directory names, got {_shown(d)}")
    return dirs


def _locate(name: str, path, file, source, cache: bool) -> tuple[Library, str]:
    """The library (with `file` or `source` added) and the full name of the model `name`
    (a full name or a unique suffix)."""
    if not isinstance(name, str):
        raise ArgumentError("name", f"expected a class name, got {_shown(name)}")
    if not name and file is None:
        raise ArgumentError("name", "give the model's name (or a file that defines one model)")
    lib = library(path, cache=cache)
    if file is not None:
        lib.add_file(Path(file))
    if source is not None:
        lib.add_source(source, "<source>")
    full = find_model(name, lib, file=file) if source is None else _source_model(name, lib)
    return lib, full


def _source_model(name: str, lib: Library) -> str:
    found = lib.lookup(tuple(name.split(".")))
    if found is not None:
        return name
    return find_model(name, lib)


_COMPILE_KEYS = ("file", "source", "cache", "redeclare")
_SIMULATE_KEYS = ("start_time", "stop_time", "tolerance", "intervals", "interval",
                  "parameters", "progress")


def simulate(name: str, path: Iterable[str | os.PathLike] = (), **kwargs):
    """Compile and simulate in one call: the keywords of `compile` (`file`, `source`,
    `cache`) and of `Model.simulate`; an unknown keyword is an `ArgumentError`. The
    parameters are given to the compile too (they shape it: numeric choices, structural
    parameters, start values)."""
    import difflib

    known = (*_COMPILE_KEYS, *_SIMULATE_KEYS)
    for k in kwargs:
        if k not in known:
            close = difflib.get_close_matches(k, known, n=1)
            raise ArgumentError(k, "not an argument of simulate", hint=(
                f"did you mean '{close[0]}'?" if close else "the arguments are: " +
                ", ".join(known)))
    model = compile(name, path, parameters=kwargs.get("parameters"),
                    **{k: v for k, v in kwargs.items() if k in _COMPILE_KEYS})
    return model.simulate(**{k: v for k, v in kwargs.items() if k in _SIMULATE_KEYS})


def _diagnose_balance(model):
    """Notes naming the under- or over-determined variables of an unbalanced model, from
    a maximum matching of its equations to its unknowns (Dulmage-Mendelsohn)."""
    from .structure.graph import lump_derivatives  # lazy: see _LAZY
    from .structure.incidence import build_system  # lazy: see _LAZY
    from .structure.matching import diagnose, match  # lazy: see _LAZY

    try:
        system = build_system(model)
    except Exception:  # noqa: BLE001 - the balance message stands without the details
        return [], None
    lumped = lump_derivatives(system.graph)  # a variable and its derivatives: one unknown
    merged, allowed = lumped.graph, lumped.allowed
    m = match(merged, allowed_vars=allowed)
    over, under = diagnose(merged, m, allowed_vars=allowed)
    notes = []
    if under.vars:
        names = [system.var_name(j) for j in under.vars]
        notes.append(Note("these unknowns are not all determined (the equations that mention "
                          "them are too few): " + ", ".join(names[:10]), None))
        for i in under.eqs[:6]:
            notes.append(Note(f"equation: {system.equations[i].text}",
                              system.equations[i].span))
        return notes, "add an equation for one of " + ", ".join(f"'{n}'" for n in names[:5])
    if over.eqs:
        for i in over.eqs[:8]:
            notes.append(Note(f"over-determined: {system.equations[i].text}",
                              system.equations[i].span))
        return notes, "these equations determine the same unknowns; remove one of them"
    return [], None
