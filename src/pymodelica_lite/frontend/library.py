"""Find and load classes from Modelica package trees on the search path (L2xx).

Consumes the search path (directories) and .nmo/.mo files; produces `LibraryClass`
records (a class definition with where it came from) on demand. Loading is lazy: finding
`A.B.C` parses `A/package.nmo`, then `A/B/package.nmo` or `A/B.nmo` (or finds B nested in
A's file), then C, and nothing else. Parsed files go through `ParseCache`, whose class
bodies load on first use: a nested class is found by the names its parent knows without its
body, and finding `P.Q.M` in a single-file package `P` loads the bodies of P and Q only.
The hot paths use os and strings, not pathlib (a pathlib operation costs 2-5 us, and a
warm load of a class five files deep takes ~200): a lookup tries the few candidate files
with os.stat, and `children` lists a package directory with one os.scandir, which the
`Library` then remembers and looks names up in.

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
from dataclasses import FrozenInstanceError
from pathlib import Path

from ..diagnostics import Note, PmlError, Span
from ..errors import LoadError
from ..resources import library_dir
from ..syntax import ast as A
from ..syntax.parser import parse
from .parse_cache import ParseCache, _read_all, nested_class_names, parse_file, prime, read_text

EXTENSIONS = (".nmo", ".mo")

__all__ = ["LoadError", "LibraryClass", "Library", "search_path", "EXTENSIONS"]


class LibraryClass:
    """A class found in the library: its definition and where it lives (`file`, and for a
    directory package its `directory`, both `Path`s). Immutable.

    Not a dataclass: the paths are kept as given (the loader gives strings) and made
    `Path`s on first use, since building a Path costs ~2 us and a warm load of a class five
    packages deep makes ten of them in ~150 us."""

    __slots__ = ("_directory", "_file", "definition", "full_name")

    full_name: tuple[str, ...]
    definition: A.ClassDef

    def __init__(self, full_name: tuple[str, ...], definition: A.ClassDef,
                 file: str | os.PathLike, directory: str | os.PathLike | None = None) -> None:
        init = object.__setattr__
        init(self, "full_name", full_name)
        init(self, "definition", definition)
        init(self, "_file", file)
        init(self, "_directory", directory)

    @property
    def file(self) -> Path:
        f = self._file
        if not isinstance(f, Path):
            f = Path(f)
            object.__setattr__(self, "_file", f)
        return f

    @property
    def directory(self) -> Path | None:
        """The package directory, for a directory package."""
        d = self._directory
        if d is not None and not isinstance(d, Path):
            d = Path(d)
            object.__setattr__(self, "_directory", d)
        return d

    @property
    def name(self) -> str:
        return self.full_name[-1]

    @property
    def dotted(self) -> str:
        return ".".join(self.full_name)

    def _record(self) -> tuple:
        return self.full_name, self.definition, self.file, self.directory

    def __eq__(self, other: object) -> bool:
        if type(other) is not LibraryClass:
            return NotImplemented
        return self._record() == other._record()

    def __hash__(self) -> int:
        return hash((self.full_name, self.file, self.directory))  # not the AST

    def __repr__(self) -> str:
        return (f"LibraryClass(full_name={self.full_name!r}, definition={self.definition!r}, "
                f"file={self.file!r}, directory={self.directory!r})")

    def __setattr__(self, name: str, value: object) -> None:
        raise FrozenInstanceError(f"cannot assign to field {name!r}")

    def __delattr__(self, name: str) -> None:
        raise FrozenInstanceError(f"cannot delete field {name!r}")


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


def _nested(cd: A.ClassDef, name: str) -> A.ClassDef | None:
    """The class `name` defined directly in `cd`, or None. The names of a class read from
    the cache are known without its body: a miss loads nothing, a hit loads the body of
    `cd` (with its nested classes still lazy)."""
    if name not in nested_class_names(cd):
        return None
    for el in cd.specifier.elements:
        if isinstance(el, A.ClassDef) and el.name == name:
            return el
    return None


_PACKAGE_FILES = tuple(f"package{ext}" for ext in EXTENSIONS)
_SEPARATORS = tuple(c for c in (os.sep, os.altsep) if c)


def _join(directory: str, name: str) -> str:
    """os.path.join of a directory and one plain file name, at a fifth of its cost."""
    return directory + name if directory.endswith(_SEPARATORS) else directory + os.sep + name


def _package_file(entries: dict[str, bool]) -> str | None:
    """The name of the package file (package.nmo, else package.mo) among `entries` (a
    directory listing, see `Library._listing`), or None: then it is not a package."""
    for fn in _PACKAGE_FILES:
        if entries.get(fn) is False:
            return fn
    return None


class Library:
    """The classes reachable from a search path, loaded on demand."""

    def __init__(self, path: Sequence[Path], cache: ParseCache | None = None) -> None:
        self.path = tuple(path)
        self.cache = cache if cache is not None else ParseCache.default()
        self._files: dict[str, A.StoredDefinition] = {}
        self._classes: dict[tuple[str, ...], LibraryClass | None] = {}
        # directories listed (by `children`), remembered like the classes found: file
        # name -> True for a directory, False for a file
        self._listings: dict[str, dict[str, bool]] = {}
        self._probed: set[str] = set()  # directories a class file was looked for in
        self._names: dict[str, list[str]] = {}  # directory -> `_names_on_disk`
        self._orders: dict[str, list[str]] = {}  # directory -> its package.order

    def dependencies(self) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """(the files read, the directories listed or probed for class files) so far: what
        a result built from this library depends on (the compiled-model cache)."""
        dirs = {*self._listings, *self._probed, *(os.fspath(p) for p in self.path)}
        return tuple(sorted(self._files)), tuple(sorted(dirs))

    def add_source(self, text: str, filename: str = "<source>") -> list[LibraryClass]:
        """Like `add_file`, for source text that is not in a file."""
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
        name = str(Path(file))
        if name not in self._files and not os.path.isfile(name):
            raise LoadError("L201", f"file not found: {name}", None,
                            hint="check the spelling and the current directory")
        return self._load(name)

    def _load(self, name: str) -> A.StoredDefinition:
        """`load_file` for a file name found in a listing (normalized, known to exist)."""
        sd = self._files.get(name)
        if sd is None:
            sd = parse_file(name, self.cache)
            self._files[name] = sd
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
        """Names of the top-level classes: those added as source or file first (they are
        in front of the path), then those on the path (first occurrence wins)."""
        names: list[str] = [full[0] for full, lc in self._classes.items()
                            if len(full) == 1 and lc is not None]
        for entry in self.path:
            for n in self._names_on_disk(os.fspath(entry)):
                if n not in names:
                    names.append(n)
        return names

    def children(self, cls: LibraryClass) -> list[str]:
        """Names of the classes directly inside `cls`, in `package.order` order if given."""
        nested = list(nested_class_names(cls.definition))
        if cls._directory is None:
            return nested
        directory = os.fspath(cls._directory)
        listed = self._orders.get(directory)
        if listed is None:
            listed = []
            if self._listing(directory).get("package.order") is False:
                order_file = _join(directory, "package.order")
                listed = [ln.strip() for ln in read_text(order_file).splitlines() if ln.strip()]
            self._orders[directory] = listed  # read once, like the listing
        on_disk = sorted(n for n in set(self._names_on_disk(directory)) if n != "package")
        # package.order orders the nested classes of package.mo too (spec 13.4.2.2); the
        # classes it does not list follow, nested ones first, in source order.
        names: list[str] = []
        for n in [*listed, *nested, *on_disk]:
            if n not in names and (n in nested or n in on_disk):
                names.append(n)
        return names

    def classes_named(self, last: str) -> list[str]:
        """The full names of the classes named `last` anywhere on the path (for lookup by
        a suffix), in the order of a walk of the path. A file whose text does not contain
        `last` can define no class of that name, nested or not, so it is not parsed:
        finding `SolarBoat` parses the package files on the way and the file that names
        it, not the whole library (278 files and 2.5 s for the naval boat). Classes that
        do not load are left out, as a broken unrelated file must not hide the others."""
        needle = last.encode("utf-8")
        mentioned: dict[str, bool] = {}
        out: list[str] = []

        def mentions(file: str) -> bool:
            hit = mentioned.get(file)
            if hit is None:
                try:
                    hit = needle in _read_all(file)
                except OSError:  # source text added without a file: already parsed
                    hit = True
                mentioned[file] = hit
            return hit

        def worth(parent: LibraryClass | None, name: str) -> bool:
            if parent is None and self._classes.get((name,)) is not None:
                return True  # loaded already (or added with add_file/add_source)
            if parent is not None and _nested(parent.definition, name) is not None:
                return mentions(os.fspath(parent.file))  # in the parent's (parsed) file
            dirs = [os.fspath(p) for p in self.path] if parent is None else (
                [os.fspath(parent._directory)] if parent._directory is not None else [])
            for d in dirs:
                hit = self._class_file(d, name)
                if hit is not None:  # a package directory may hold it deeper down
                    return hit[1] is not None or mentions(hit[0])
            return False

        def visit(parts: tuple[str, ...], parent: LibraryClass | None) -> None:
            if not worth(parent, parts[-1]):
                return
            try:
                cls = self.lookup(parts)
                children = self.children(cls) if cls is not None else []
            except PmlError:  # a file that does not load hides only its own classes
                return
            if cls is None:
                return
            if cls.name == last:
                out.append(cls.dotted)
            for n in children:
                visit((*parts, n), cls)

        added = [p[0] for p, c in self._classes.items() if len(p) == 1 and c is not None]
        for top in dict.fromkeys([*added, *self.top_level_names()]):
            visit((top,), None)
        return out

    def prefetch(self, cls: LibraryClass, jobs: int | None = None) -> int:
        """Before a walk of the directory package `cls`: parse the files of its directory
        tree that the cache does not hold yet, in parallel processes (`parse_cache.prime`),
        so that the walk loads them from the cache; the number of files parsed. Nothing
        for a class in a single file, without a disk cache, or with one job."""
        if cls._directory is None or self.cache.directory is None:
            return 0
        files = []
        for root, dirs, names in os.walk(os.fspath(cls._directory)):
            dirs.sort()
            files.extend(_join(root, n) for n in sorted(names)
                         if os.path.splitext(n)[1] in EXTENSIONS and _join(root, n) not in self._files)
        return prime(files, self.cache, jobs)

    def walk(self, cls: LibraryClass) -> Iterable[LibraryClass]:
        """`cls` and every class inside it, depth first. This loads every file of the
        subtree; of a class read from the cache, the body loads only when it is used (or
        when it holds classes, to reach them)."""
        yield cls
        for n in self.children(cls):
            child = self.lookup((*cls.full_name, n))
            if child is not None:
                yield from self.walk(child)

    # ------------------------------------------------------------------ helpers
    def _listing(self, directory: str) -> dict[str, bool]:
        """The entries of `directory`: name -> True for a directory, False for a file
        (others left out; an unreadable or missing directory lists nothing)."""
        entries = self._listings.get(directory)
        if entries is None:
            entries = {}
            try:
                with os.scandir(directory) as it:
                    for e in it:
                        try:
                            if e.is_dir():
                                entries[e.name] = True
                            elif e.is_file():
                                entries[e.name] = False
                        except OSError:
                            pass  # vanished or unreadable: not a class
            except OSError:
                pass
            self._listings[directory] = entries
        return entries

    def _names_on_disk(self, directory: str) -> list[str]:
        """The classes `directory` holds as files or package directories, in the order of
        the sorted file names."""
        known = self._names.get(directory)
        if known is not None:
            return known
        entries = self._listing(directory)
        names = []
        self._names[directory] = names
        for fn in sorted(entries):
            if entries[fn]:
                if _package_file(self._listing(_join(directory, fn))) is not None:
                    names.append(fn)
            else:
                stem, ext = os.path.splitext(fn)
                if ext in EXTENSIONS:
                    names.append(stem)
        return names

    def _class_file(self, directory: str, name: str) -> tuple[str, str | None] | None:
        """(file, package directory or None) defining class `name` directly in `directory`
        (a sub-directory with a package file wins over a file). From the listing of
        `directory` when there is one (`children` makes it); else a few os.stat calls,
        which cost less than listing a directory to look up one name in it."""
        entries = self._listings.get(directory)
        sub = _join(directory, name)
        self._probed.add(directory)
        if entries is None:
            for fn in _PACKAGE_FILES:  # a file in `sub` only if `sub` is a directory
                pkg = _join(sub, fn)
                if os.path.isfile(pkg):
                    return pkg, sub
            for ext in EXTENSIONS:
                if os.path.isfile(sub + ext):
                    return sub + ext, None
            return None
        if entries.get(name) is True:
            pkg = _package_file(self._listing(sub))
            if pkg is not None:
                return _join(sub, pkg), sub
        for ext in EXTENSIONS:
            if entries.get(name + ext) is False:
                return sub + ext, None
        return None

    def _find_top(self, name: str) -> LibraryClass | None:
        for entry in self.path:
            hit = self._class_file(os.fspath(entry), name)
            if hit is not None:
                file, directory = hit
                return self._from_file(file, directory, (name,), expected_within=())
        return None

    def _find_child(self, parent: LibraryClass, name: str) -> LibraryClass | None:
        nested = _nested(parent.definition, name)
        directory = parent._directory
        hit = self._class_file(os.fspath(directory), name) if directory is not None else None
        if nested is not None and hit is not None:
            raise LoadError(
                "L205", f"the class '{name}' is defined twice in the package '{parent.dotted}'",
                nested.name_span,
                hint=f"keep one: remove it from {parent.file.name} or delete {hit[0]}",
                notes=[Note(f"also defined by the file {hit[0]}")],
            )
        full = (*parent.full_name, name)
        if nested is not None:
            return LibraryClass(full, nested, parent._file, None)
        if hit is not None:
            file, directory = hit
            return self._from_file(file, directory, full, expected_within=parent.full_name)
        return None

    def _from_file(self, file: str, directory: str | None, full: tuple[str, ...],
                   expected_within: tuple[str, ...]) -> LibraryClass:
        sd = self._load(file)
        name = full[-1]
        self._check_within(sd, file, expected_within)
        matching = [c for c in sd.classes if c.name == name]
        if len(sd.classes) != 1 or not matching:
            defined = ", ".join(f"'{c.name}'" for c in sd.classes) or "no class"
            where = sd.classes[0].name_span if sd.classes else sd.span
            raise LoadError(
                "L204", f"{os.path.basename(file)} must define exactly the class '{name}', "
                f"but defines {defined}",
                where,
                hint=f"a file in a package directory holds one class named like the file; "
                     f"rename the class to '{name}' or move the others to files of their own",
            )
        return LibraryClass(full, matching[0], file, directory)

    @staticmethod
    def _check_within(sd: A.StoredDefinition, file: str, expected: tuple[str, ...]) -> None:
        actual = sd.within.parts if sd.within is not None else ()
        if actual == expected:
            return
        want = f"within {'.'.join(expected)};" if expected else "no 'within' (or 'within;')"
        said = f"'within {'.'.join(actual)};'" if sd.within is not None and actual else "no 'within'"
        raise LoadError(
            "L203", f"{os.path.basename(file)} says {said}, but its place in the library "
            f"needs {want}",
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
