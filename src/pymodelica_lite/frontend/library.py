"""Find and load classes from Modelica package trees on the search path (L2xx).

Consumes the search path (directories) and .nmo/.mo files; produces `LibraryClass`
records (a class definition with where it came from) on demand. Loading is lazy: finding
`A.B.C` parses `A/package.nmo`, then `A/B/package.nmo` or `A/B.nmo` (or finds B nested in
A's file), then C, and nothing else. Parsed files go through `ParseCache`.

The layout is Modelica's (spec 13.4): a directory package `P/` holds `package.nmo` or
`package.mo` (the class `P` itself), an optional `package.order`, one file per class
(`C.nmo` defining class `C`) and sub-directories for sub-packages; a single-file package
`P.nmo` holds the whole package. Every file but a top-level one starts with
`within <enclosing package>;`.

Search path, in order: `--path` options, the current directory, `PML_PATH`
(os.pathsep-separated, like MODELICAPATH), then the bundled `library/`.
"""

from __future__ import annotations

import difflib
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from ..diagnostics import Note, Span
from ..resources import library_dir
from ..syntax import ast as A
from .errors import LoadError
from .parse_cache import ParseCache, parse_file, read_text

EXTENSIONS = (".nmo", ".mo")

__all__ = ["LoadError", "LibraryClass", "Library", "search_path", "EXTENSIONS"]


@dataclass(frozen=True, slots=True)
class LibraryClass:
    """A class found in the library: its definition and where it lives."""

    full_name: tuple[str, ...]
    definition: A.ClassDef
    file: Path
    directory: Path | None = None  # the package directory, for a directory package

    @property
    def name(self) -> str:
        return self.full_name[-1]

    @property
    def dotted(self) -> str:
        return ".".join(self.full_name)


def search_path(extra: Iterable[str | os.PathLike] = (), *, cwd: str | os.PathLike | None = None,
                env: dict[str, str] | None = None, bundled: bool = True) -> tuple[Path, ...]:
    """The directories searched for top-level classes, in order, without duplicates."""
    env = os.environ if env is None else env
    entries: list[Path] = [Path(p) for p in extra]
    entries.append(Path(cwd) if cwd is not None else Path.cwd())
    entries.extend(Path(p) for p in env.get("PML_PATH", "").split(os.pathsep) if p)
    if bundled:
        entries.append(library_dir())
    seen: set[Path] = set()
    out = []
    for p in entries:
        r = p.resolve()
        if r not in seen:
            seen.add(r)
            out.append(r)
    return tuple(out)


def _class_file(directory: Path, name: str) -> tuple[Path, Path | None] | None:
    """(file, package directory or None) defining class `name` directly in `directory`."""
    sub = directory / name
    if sub.is_dir():
        for ext in EXTENSIONS:
            pkg = sub / f"package{ext}"
            if pkg.is_file():
                return pkg, sub
    for ext in EXTENSIONS:
        f = directory / f"{name}{ext}"
        if f.is_file():
            return f, None
    return None


def _nested(cd: A.ClassDef, name: str) -> A.ClassDef | None:
    spec = cd.specifier
    if not isinstance(spec, A.LongClassSpecifier):
        return None
    for el in spec.elements:
        if isinstance(el, A.ClassDef) and el.name == name:
            return el
    return None


def _nested_names(cd: A.ClassDef) -> list[str]:
    spec = cd.specifier
    if not isinstance(spec, A.LongClassSpecifier):
        return []
    return [el.name for el in spec.elements if isinstance(el, A.ClassDef)]


class Library:
    """The classes reachable from a search path, loaded on demand."""

    def __init__(self, path: Sequence[Path], cache: ParseCache | None = None) -> None:
        self.path = tuple(path)
        self.cache = cache if cache is not None else ParseCache.default()
        self._files: dict[Path, A.StoredDefinition] = {}
        self._classes: dict[tuple[str, ...], LibraryClass | None] = {}

    def add_source(self, text: str, filename: str = "<source>") -> list[LibraryClass]:
        """Like `add_file`, for source text that is not in a file."""
        from ..syntax.parser import parse

        sd = parse(text, filename)
        prefix = sd.within.parts if sd.within is not None else ()
        out = []
        for cd in sd.classes:
            full = (*prefix, cd.name)
            lc = LibraryClass(full, cd, Path(filename), None)
            self._classes[full] = lc
            out.append(lc)
        return out

    def add_file(self, file: Path) -> list[LibraryClass]:
        """Make the classes of one file loadable by their full names (its `within` plus
        their names), in front of the search path, wherever the file lies: so that a
        single file can be checked or simulated outside any package directory."""
        file = Path(file)
        sd = self.load_file(file)
        prefix = sd.within.parts if sd.within is not None else ()
        out = []
        for cd in sd.classes:
            full = (*prefix, cd.name)
            lc = LibraryClass(full, cd, file, None)
            self._classes[full] = lc
            out.append(lc)
        return out

    # ------------------------------------------------------------------ files
    def load_file(self, file: Path) -> A.StoredDefinition:
        """Parse one file (through the caches)."""
        file = Path(file)
        sd = self._files.get(file)
        if sd is None:
            if not file.is_file():
                raise LoadError("L201", f"file not found: {file}", None,
                                hint="check the spelling and the current directory")
            sd = parse_file(file, self.cache)
            self._files[file] = sd
        return sd

    @property
    def files_loaded(self) -> int:
        return len(self._files)

    # ------------------------------------------------------------------ classes
    def find(self, name: str | Sequence[str], *, span: Span | None = None) -> LibraryClass:
        """The class with this full name; `LoadError` L202 (with suggestions) if none."""
        parts = tuple(name.split(".")) if isinstance(name, str) else tuple(name)
        if not parts or not all(parts):
            raise LoadError("L202", f"'{'.'.join(parts)}' is not a class name", span)
        found = self.lookup(parts)
        if found is None:
            raise self._not_found(parts, span)
        return found

    def lookup(self, parts: tuple[str, ...]) -> LibraryClass | None:
        """The class with this full name, or None."""
        if parts in self._classes:
            return self._classes[parts]
        if len(parts) == 1:
            result = self._find_top(parts[0])
        else:
            parent = self.lookup(parts[:-1])
            result = self._find_child(parent, parts[-1]) if parent is not None else None
        self._classes[parts] = result
        return result

    def top_level_names(self) -> list[str]:
        """Names of the top-level classes on the path (first occurrence wins)."""
        names: list[str] = []
        for entry in self.path:
            if not entry.is_dir():
                continue
            for child in sorted(entry.iterdir()):
                n = self._entry_name(child)
                if n and n not in names:
                    names.append(n)
        return names

    def children(self, cls: LibraryClass) -> list[str]:
        """Names of the classes directly inside `cls`, in `package.order` order if given."""
        nested = _nested_names(cls.definition)
        if cls.directory is None:
            return nested
        order_file = cls.directory / "package.order"
        listed = []
        if order_file.is_file():
            listed = [ln.strip() for ln in read_text(order_file).splitlines() if ln.strip()]
        on_disk = sorted(n for n in (self._entry_name(c) for c in cls.directory.iterdir())
                         if n and n != "package")
        # package.order orders the nested classes of package.mo too (spec 13.4.2.2); the
        # classes it does not list follow, nested ones first, in source order.
        names: list[str] = []
        for n in [*listed, *nested, *on_disk]:
            if n not in names and (n in nested or n in on_disk):
                names.append(n)
        return names

    def walk(self, cls: LibraryClass) -> Iterable[LibraryClass]:
        """`cls` and every class inside it, depth first (this loads the whole subtree)."""
        yield cls
        for n in self.children(cls):
            child = self.lookup((*cls.full_name, n))
            if child is not None:
                yield from self.walk(child)

    # ------------------------------------------------------------------ helpers
    @staticmethod
    def _entry_name(p: Path) -> str | None:
        if p.is_dir():
            if any((p / f"package{e}").is_file() for e in EXTENSIONS):
                return p.name
            return None
        if p.suffix in EXTENSIONS:
            return p.stem
        return None

    def _find_top(self, name: str) -> LibraryClass | None:
        for entry in self.path:
            hit = _class_file(entry, name)
            if hit is not None:
                file, directory = hit
                return self._from_file(file, directory, (name,), expected_within=())
        return None

    def _find_child(self, parent: LibraryClass, name: str) -> LibraryClass | None:
        nested = _nested(parent.definition, name)
        hit = _class_file(parent.directory, name) if parent.directory is not None else None
        if nested is not None and hit is not None:
            raise LoadError(
                "L205", f"the class '{name}' is defined twice in the package '{parent.dotted}'",
                nested.name_span,
                hint=f"keep one: remove it from {parent.file.name} or delete {hit[0]}",
                notes=[Note(f"also defined by the file {hit[0]}")],
            )
        full = (*parent.full_name, name)
        if nested is not None:
            return LibraryClass(full, nested, parent.file, None)
        if hit is not None:
            file, directory = hit
            return self._from_file(file, directory, full, expected_within=parent.full_name)
        return None

    def _from_file(self, file: Path, directory: Path | None, full: tuple[str, ...],
                   expected_within: tuple[str, ...]) -> LibraryClass:
        sd = self.load_file(file)
        name = full[-1]
        self._check_within(sd, file, expected_within)
        matching = [c for c in sd.classes if c.name == name]
        if len(sd.classes) != 1 or not matching:
            defined = ", ".join(f"'{c.name}'" for c in sd.classes) or "no class"
            where = sd.classes[0].name_span if sd.classes else sd.span
            raise LoadError(
                "L204", f"{file.name} must define exactly the class '{name}', but defines {defined}",
                where,
                hint=f"a file in a package directory holds one class named like the file; "
                     f"rename the class to '{name}' or move the others to files of their own",
            )
        return LibraryClass(full, matching[0], file, directory)

    @staticmethod
    def _check_within(sd: A.StoredDefinition, file: Path, expected: tuple[str, ...]) -> None:
        actual = sd.within.parts if sd.within is not None else ()
        if actual == expected:
            return
        want = f"within {'.'.join(expected)};" if expected else "no 'within' (or 'within;')"
        said = f"'within {'.'.join(actual)};'" if sd.within is not None and actual else "no 'within'"
        raise LoadError(
            "L203", f"{file.name} says {said}, but its place in the library needs {want}",
            sd.within.span if sd.within is not None else sd.span,
            hint=f"write 'within {'.'.join(expected)};' as the first line" if expected
            else "remove the 'within' clause, or put the file inside its package directory",
        )

    def _not_found(self, parts: tuple[str, ...], span: Span | None) -> LoadError:
        # find the longest existing prefix to say exactly which part is missing
        for i in range(len(parts) - 1, 0, -1):
            parent = self.lookup(parts[:i])
            if parent is not None:
                siblings = self.children(parent)
                missing = parts[i]
                close = difflib.get_close_matches(missing, siblings, n=3, cutoff=0.6)
                hint = ("did you mean " + " or ".join(f"'{parent.dotted}.{c}'" for c in close) + "?"
                        if close else f"'{parent.dotted}' contains: {', '.join(siblings[:12])}"
                        + (", ..." if len(siblings) > 12 else ""))
                return LoadError("L202", f"class '{missing}' not found in '{parent.dotted}'",
                                 span, hint=hint)
        tops = self.top_level_names()
        close = difflib.get_close_matches(parts[0], tops, n=3, cutoff=0.6)
        hint = ("did you mean " + " or ".join(f"'{c}'" for c in close) + "?" if close
                else "the search path is: " + os.pathsep.join(str(p) for p in self.path)
                + " (add directories with --path or PML_PATH)")
        return LoadError("L202", f"class '{'.'.join(parts)}' not found", span, hint=hint)
