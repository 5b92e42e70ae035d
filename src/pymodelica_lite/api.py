"""The public Python API: load libraries, parse and check models.

`import pymodelica_lite as pml` exposes these. The façade orders the phases and holds no
algorithms of its own; later stages (flatten, compile, simulate) join it as they land.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from .frontend.library import EXTENSIONS, Library, LibraryClass, search_path
from .frontend.parse_cache import ParseCache
from .syntax import ast as A
from .syntax.parser import parse

__all__ = ["parse", "parse_file", "library", "check", "CheckReport", "Library", "LibraryClass",
           "flatten", "find_model", "compile", "simulate", "Model"]


def library(path: Iterable[str | os.PathLike] = (), *, cache: bool = True) -> Library:
    """A lazy view of the classes on the search path (`path` first, then the current
    directory, `PML_PATH` and the bundled library)."""
    pc = ParseCache.default() if cache else ParseCache(None)
    return Library(search_path(path), pc)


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


def check(target: str, path: Iterable[str | os.PathLike] = (), *, cache: bool = True) -> CheckReport:
    """Check a file or a class (with everything inside it). Raises `PmlError` on the first
    problem. For now this is the syntax and the package layout; later the whole front end."""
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
                lib, [n for n, cd in _walk_defs(sd.classes, _prefix(sd)) if _is_model(cd)])
            return CheckReport(str(p), names, lib.files_loaded, models, warnings)
    root = lib.find(target)
    classes = list(lib.walk(root))
    models, warnings = _check_models(lib, [c.dotted for c in classes if _is_model(c.definition)])
    return CheckReport(root.dotted, tuple(c.dotted for c in classes), lib.files_loaded, models,
                       warnings)


def _is_model(cd: A.ClassDef) -> bool:
    return cd.restriction in (A.Restriction.MODEL, A.Restriction.BLOCK) and not cd.partial


def _check_models(lib: Library, names: list[str]) -> tuple[tuple[str, ...], tuple]:
    """Flatten and balance-check each model; all their errors are reported together. A
    component model is checked on its own: its outers without inners act as their own
    inners, with a warning (returned with the names)."""
    from .diagnostics import PmlError
    from .flat.balance import check_balance
    from .frontend.flatten import flatten as _flatten

    import dataclasses

    diagnostics, warnings = [], []
    for name in names:
        found: tuple = ()
        try:
            result = _flatten(lib, name, auto_inner=True)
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
    from .frontend.errors import LoadError

    if file is not None:
        sd = lib.load_file(Path(file))
        prefix = _prefix(sd)
        names = list(_walk_names(sd.classes, prefix))
        if name:
            hits = [n for n in names if n == name or n.endswith("." + name)]
        else:
            hits = [".".join((*prefix, c.name)) for c in sd.classes]
        if len(hits) == 1:
            return hits[0]
        if not hits:
            raise LoadError("L202", f"class '{name}' not found in {file}", None,
                            hint="it defines: " + ", ".join(names[:12]))
        raise LoadError("L202", f"'{name}' is ambiguous in {file}", None,
                        hint="candidates: " + ", ".join(hits[:12]))
    if lib.lookup(tuple(name.split("."))) is not None:
        return name
    hits = [c for c in _all_classes(lib) if c.endswith("." + name)]
    if len(hits) == 1:
        return hits[0]
    if len(hits) > 1:
        raise LoadError("L202", f"'{name}' is ambiguous", None,
                        hint="candidates: " + ", ".join(sorted(hits)[:12]))
    lib.find(name)  # raises the usual not-found error with suggestions
    return name


def flatten(name: str, path: Iterable[str | os.PathLike] = (), *,
            file: str | os.PathLike | None = None, source: str | None = None,
            cache: bool = True, check: bool = True):
    """The `FlatModel` of a model (full name or unique suffix; from the library path,
    `file` or `source`, as in `compile`); with `check`, also verify that it is balanced."""
    from .flat.balance import check_balance
    from .frontend.flatten import flatten as _flatten

    lib, full = _locate(name, path, file, source, cache)
    with _compiling():
        model = _flatten(lib, full).model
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


def _all_classes(lib: Library) -> list[str]:
    """Full names of every class on the path that loads; a file that does not load (for
    example an unrelated broken file in the current directory) only hides its own classes."""
    from .diagnostics import PmlError

    out: list[str] = []

    def visit(cls: LibraryClass) -> None:
        out.append(cls.dotted)
        try:
            children = lib.children(cls)
        except PmlError:
            return
        for n in children:
            try:
                child = lib.lookup((*cls.full_name, n))
            except PmlError:
                continue
            if child is not None:
                visit(child)

    for top in lib.top_level_names():
        try:
            root = lib.lookup((top,))
        except PmlError:
            continue
        if root is not None:
            visit(root)
    return out


class Model:
    """A compiled model: simulate it as often as you like, with other parameters
    (`parameters={...}`) and settings; picklable, so sweeps can use processes."""

    def __init__(self, name: str, flat, compiled, *, lib_path=(), file=None, source=None):
        self.name = name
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
                 interval: float | None = None, parameters: dict[str, float] | None = None,
                 progress=None):
        """Run the model; command-line style precedence: arguments > the model's
        `experiment` annotation > defaults (0 to 1 s, 500 intervals, tolerance 1e-6)."""
        from .backend.run import simulate as run
        from .backend.simulate import SimOptions

        e = self.flat.experiment
        t0 = start_time if start_time is not None else (e.start_time or 0.0)
        t1 = stop_time if stop_time is not None else (e.stop_time if e.stop_time is not None
                                                     else 1.0)
        tol = tolerance if tolerance is not None else (e.tolerance or 1e-6)
        if intervals is None:
            step = interval if interval is not None else e.interval
            intervals = max(1, int(round((t1 - t0) / step))) if step else 500
        options = SimOptions(start_time=t0, stop_time=t1, intervals=intervals, tolerance=tol)
        structural = {k: v for k, v in (parameters or {}).items()
                      if k in self.flat.structural_parameters}
        if structural:
            # a parameter that shapes the model (a size, a condition): flatten again
            other = {k: v for k, v in parameters.items() if k not in structural}
            model = self._recompiled({**self._modifiers, **structural})
            return run(model.compiled, options, other or None, progress)
        return run(self.compiled, options, parameters, progress)

    _modifiers: dict = {}

    def _recompiled(self, modifiers: dict) -> Model:
        key = tuple(sorted(modifiers.items()))
        cache = self.__dict__.setdefault("_variants", {})
        if key not in cache:
            cache[key] = compile(self.name, self._lib_path, file=self._file, source=self._source,
                                 modifiers=modifiers)
        return cache[key]


def compile(name: str, path: Iterable[str | os.PathLike] = (), *,  # noqa: A001 - the API verb
            file: str | os.PathLike | None = None, source: str | None = None,
            parameters: dict[str, float] | None = None, cache: bool = True,
            modifiers: dict[str, float] | None = None) -> Model:
    """Flatten and compile a model for simulation. `name` is a full class name or a unique
    suffix; the class may come from the library path, from `file`, or from `source` (the
    text of a .nmo file)."""
    from .backend.compile import compile_flat
    from .flat.balance import check_balance
    from .frontend.flatten import flatten as _flatten

    lib, full = _locate(name, path, file, source, cache)
    with _compiling():
        flat = _flatten(lib, full, modifiers).model
        check_balance(flat, _diagnose_balance)
        compiled = compile_flat(flat, parameters)
    model = Model(full, flat, compiled, lib_path=tuple(path), file=file, source=source)
    model._modifiers = dict(modifiers or {})
    return model


def _locate(name: str, path, file, source, cache: bool) -> tuple[Library, str]:
    """The library (with `file` or `source` added) and the full name of the model `name`
    (a full name or a unique suffix)."""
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


def simulate(name: str, path: Iterable[str | os.PathLike] = (), **kwargs):
    """Compile and simulate in one call (see `compile` and `Model.simulate`)."""
    compile_keys = {"file", "source", "cache"}
    model = compile(name, path, **{k: v for k, v in kwargs.items() if k in compile_keys})
    return model.simulate(**{k: v for k, v in kwargs.items() if k not in compile_keys})


def _diagnose_balance(model):
    """Notes naming the under- or over-determined variables of an unbalanced model, from
    a maximum matching of its equations to its unknowns (Dulmage-Mendelsohn)."""
    from .diagnostics import Note
    from .structure.graph import lump_derivatives
    from .structure.incidence import build_system
    from .structure.matching import diagnose, match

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
