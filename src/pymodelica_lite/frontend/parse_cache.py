"""An on-disk cache of parsed files, so that a second run does not parse again.

Consumes a file path; produces its `StoredDefinition`, from the cache when an entry for the
same content, path and pml version exists, else by parsing (and then storing it).

Entries are keyed by a SHA-256 of (format, pml version, grammar text, the table of
constants the pickles refer to, the source of the syntax modules, path, content), live in
`<user cache dir>/ast/`, and hold a header that is checked again on load, and CRC-32s that
cover every byte. A corrupt, truncated, stale or foreign entry is ignored and rebuilt,
never trusted; entries are written to a temporary file and renamed, so a crash never
leaves half an entry.

Class bodies load lazily. In an entry every class definition with a long specifier
(`model M ... end M;`), at the top of the file or an element of another such class, is a
`_LazyClassDef`: a `ClassDef` without its `specifier`, which is a pickled blob of its own
with a CRC-32 (the nested classes in it are blobs again), and with the names of its
nested classes. Reading `specifier` unpickles the blob and turns the node into a plain
`ClassDef` in place, so a cache hit costs only the classes that are used: unpickling every
node of a 1 MB file was most of a warm load of one class in it (benchmarks/parse.py). A
blob that fails its check is not used: the class body comes from a fresh parse of the file.
"""

from __future__ import annotations

import copyreg
import dataclasses
import enum
import gc
import hashlib
import io
import os
import pickle
import tempfile
import zlib
from collections.abc import Iterable
from functools import cache
from pathlib import Path

import lark

from .. import syntax as syntax_package
from ..diagnostics import Span
from ..errors import LoadError
from ..resources import user_cache_dir
from ..syntax import ast as A
from ..syntax.fastparse import LazyAnnotation, LazyModification, lazy_node
from ..syntax.grammar import grammar_text
from ..syntax.parser import parse
from ..version import __version__

_FORMAT = "pml-ast-3"  # 2: lazy class bodies, CRC-checked head and blobs; 3: annotations as text

__all__ = ["ParseCache", "is_lazy", "nested_class_names", "parse_file", "prime", "read_text"]


# The modules whose code decides what AST a text parses to. In a source checkout the version
# stays the same while they change, so their text is part of the key: an edit to the
# transformer must make the old entries stale, not serve ASTs of the old code.
_AST_MODULES = ("ast.py", "transformer.py", "parser.py", "grammar.py", "fastparse.py")


def _code_digest(directory: Path, names: tuple[str, ...] = _AST_MODULES) -> bytes:
    """A digest of the files `names` in `directory` (a missing file counts as empty)."""
    h = hashlib.sha256()
    for n in names:
        try:
            h.update((directory / n).read_bytes())
        except OSError:
            pass  # e.g. a bytecode-only install; the version still tells releases apart
        h.update(b"\0")
    return h.digest()


class no_gc:  # noqa: N801 - a context manager used like a function
    """Pause the cyclic garbage collector while building or unpickling an AST: the tree
    has no reference cycles, and the collector scanning it as it grows cost ~20% of a
    parse and more than half of a cache load (benchmarks/parse.py). Small pickles (see
    `_loads`) are unpickled without it: there the pause costs more than it saves."""

    def __enter__(self):
        self.was_enabled = gc.isenabled()
        gc.disable()

    def __exit__(self, *exc):
        if self.was_enabled:
            gc.enable()
        return False


@cache
def _salt() -> bytes:
    h = hashlib.sha256()
    # lark's version too: a lazy annotation is parsed later from lark's tables
    for part in (_FORMAT, __version__, lark.__version__, grammar_text(), _CONSTANTS_SIGNATURE):
        h.update(part.encode("utf-8"))
        h.update(b"\0")
    h.update(_code_digest(Path(syntax_package.__file__).parent))
    return h.digest()


# (salt, a SHA-256 fed with it): copying it costs half of starting a new one (OpenSSL's
# setup), which shows on a warm load of a small file with a cold CPU cache
_salted: list = [None, None]


def _key(path: str, content: bytes) -> str:
    salt = _salt()
    if _salted[0] is not salt:
        _salted[:] = [salt, hashlib.sha256(salt)]
    h = _salted[1].copy()
    h.update(path.encode("utf-8", "surrogateescape"))
    h.update(b"\0")
    h.update(content)
    return h.hexdigest()


# ---------------------------------------------------------------------------------------
# Lazy class bodies

# What a stub holds besides the fields of a ClassDef (all but `specifier`, and those at
# their default, see `_DEFAULTS`):
#   _blob    the pickled specifier          _names   the names of the nested classes
#   _crc     zlib.crc32 of _blob            _origin  ((file, key, cache dir), path), where
#            path is the index of the class in `classes`, then in `elements` at each level;
#            set on load (the cache's pickler leaves it out), so that a damaged blob can be
#            replaced by the class of a re-parse
_STUB_STATE = ("_blob", "_crc", "_names", "_origin")


class _LazyBody:
    """`_LazyClassDef.specifier`: a non-data descriptor, so it is consulted only while the
    instance's `__dict__` has no `specifier`, that is, until the body is loaded."""

    def __get__(self, node, owner=None):
        if node is None:
            return self
        return _materialize(node)


@lazy_node(lambda node: _materialize(node))
class _LazyClassDef(A.ClassDef):
    """A `ClassDef` read from the cache whose body is not unpickled yet. The first read of
    `specifier` (or a comparison, hash or repr) loads it; the node then becomes an
    `A.ClassDef` (`lazy_node`), so nothing downstream can tell a loaded stub from a parsed
    node."""

    __slots__ = ()
    specifier = _LazyBody()


def is_lazy(cd: A.ClassDef) -> bool:
    """True while the body of `cd` is still in the cache's blob (not yet unpickled)."""
    return type(cd) is _LazyClassDef and "specifier" not in cd.__dict__


def nested_class_names(cd: A.ClassDef) -> tuple[str, ...]:
    """The names of the classes defined directly in `cd`, in source order, without
    loading the body of a lazy `cd`."""
    if type(cd) is _LazyClassDef:
        names = cd.__dict__.get("_names")
        if type(names) is tuple:
            return names
    spec = cd.specifier
    if not isinstance(spec, A.LongClassSpecifier):
        return ()
    return tuple(el.name for el in spec.elements if isinstance(el, A.ClassDef))


def _materialize(node: _LazyClassDef) -> A.ClassSpecifier:
    """Load the body of `node` into it and make it a plain ClassDef; its specifier."""
    d = node.__dict__
    spec = d.get("specifier")
    if spec is None:
        spec = _load_body(d)
        if spec is None:
            spec = _recover_body(node)
        spec = d.setdefault("specifier", spec)
    for k in _STUB_STATE:
        d.pop(k, None)
    object.__setattr__(node, "__class__", A.ClassDef)
    return spec


def _load_body(d: dict) -> A.LongClassSpecifier | None:
    """The specifier in the stub state `d`, or None when the blob fails a check."""
    blob = d.get("_blob")
    if type(blob) is not bytes or zlib.crc32(blob) != d.get("_crc"):
        return None
    try:
        spec = _loads(blob)
    except Exception:  # noqa: BLE001 - any damage means: do not use the blob
        return None
    if not isinstance(spec, A.LongClassSpecifier):
        return None
    origin = d.get("_origin")
    if origin is not None:
        _adopt(spec.elements, origin[0], origin[1])
    return spec


def _adopt(elements: Iterable, base: tuple, path: tuple[int, ...]) -> None:
    """Tell the stubs among `elements` where they come from (for `_recover_body`)."""
    for i, el in enumerate(elements):
        if type(el) is _LazyClassDef:
            el.__dict__["_origin"] = (base, (*path, i))


def _recover_body(node: _LazyClassDef) -> A.ClassSpecifier:
    """The specifier of `node` from a fresh parse of its file, used when its blob is
    damaged; the entry is then rewritten from that parse. The file must still have the
    content the entry was made from: a body from another version of the file would not
    fit the rest of the tree, which is in use."""
    d = node.__dict__
    name = d.get("name", "?")
    origin = d.get("_origin")
    if origin is None:  # a stub pickled and unpickled outside the cache, then damaged
        raise LoadError("L207", f"the cached body of the class '{name}' is damaged, and the "
                        "file it came from is not known", None,
                        hint="delete the cache directory, or load with --no-cache")
    (file, key, cache_root), path = origin
    content = _read_bytes(file)
    if _key(file, content) != key:
        raise _changed_while_loading(file, name)
    with no_gc():
        fresh = parse(_decode(content, file), file)
    found = _class_at(fresh, path)
    if found is None or found.name != name or not isinstance(found.specifier,
                                                             A.LongClassSpecifier):
        raise _changed_while_loading(file, name)  # cannot happen while the key matches
    ParseCache(Path(cache_root)).put(key, fresh)
    return found.specifier


def _changed_while_loading(file: str, name: str) -> LoadError:
    return LoadError("L207", f"{file} changed while it was being loaded (the class '{name}' "
                     "could not be read again)", None,
                     hint="run again once the file is no longer being changed")


def _class_at(sd: A.StoredDefinition, path: tuple[int, ...]) -> A.ClassDef | None:
    """The class at `path` (see `_STUB_STATE`) in `sd`, or None."""
    found: object = sd.classes[path[0]] if path and path[0] < len(sd.classes) else None
    for i in path[1:]:
        spec = getattr(found, "specifier", None)
        if not isinstance(spec, A.LongClassSpecifier) or i >= len(spec.elements):
            return None
        found = spec.elements[i]
    return found if isinstance(found, A.ClassDef) else None


# ---------------------------------------------------------------------------------------
# Pickling: fewer globals, fewer fields
#
# Most blobs are small (a class of a few KB), so what a pickle costs per blob matters as
# much as what it costs per node: every distinct class or enum member in a pickle is a
# global, imported and looked up on load (~0.5-0.8 us each; an enum member is also a
# Python-level call of its class), about 12 of the 45 us a 5 KB class body took. These
# pickles name one global instead, `_CONSTANTS` (the AST classes, their enum members and a
# few builtins), and call it with the index of each constant (in C). Fields that hold
# their class default (False, None, (), an enum default, a default ElementPrefixes) are left
# out: reading one finds the class attribute, so the node behaves the same (==, getattr,
# dataclasses.fields and replace, match), and the pickle loads ~20% faster.


class _Constants(tuple):
    """The table of constants; calling it with an index gives the constant (in C)."""

    __call__ = tuple.__getitem__

    def __reduce__(self):
        return "_CONSTANTS"  # pickled by name, as a global of this module


def _constant_list() -> list:
    out: list = []
    for name in sorted(vars(A)):
        obj = getattr(A, name)
        if isinstance(obj, type) and obj.__module__ == A.__name__:
            out.append(obj)
            if issubclass(obj, enum.Enum):
                out.extend(obj)
    out += [Span, _LazyClassDef, LazyAnnotation, LazyModification, object.__new__,
            tuple.__new__]
    return out


_CONSTANTS = _Constants(_constant_list())
_CONSTANT_INDEX = {id(c): i for i, c in enumerate(_CONSTANTS)}  # constants live forever
# which constants there are, in which order, is part of the key: entries index them
# (names only: a repr of a built-in such as object.__new__ holds its address, which
# changes from one process to the next, and every entry would be a miss in the next run)
_CONSTANTS_SIGNATURE = ";".join(
    f"{c.__module__}.{c.__qualname__}" if isinstance(c, type)
    else f"{type(c).__qualname__}.{c.name}" if isinstance(c, enum.Enum) else c.__qualname__
    for c in _CONSTANTS)
_ATOMIC = (bool, int, str, type(None), enum.Enum)


def _droppable_defaults(cls: type) -> dict[str, object] | None:
    """The fields of the AST class `cls` whose default can stand for the value: atomic
    defaults, and dataclasses whose fields are all atomic and compared (a default node
    with a span, say, could not stand for a parsed node with another span)."""
    out = {}
    for f in dataclasses.fields(cls):
        d = f.default
        if isinstance(d, _ATOMIC) or d == () or (dataclasses.is_dataclass(d) and all(
                g.compare and isinstance(getattr(d, g.name), _ATOMIC)
                for g in dataclasses.fields(d))):
            out[f.name] = d
    return out or None


_DEFAULTS = {c: d for c in _CONSTANTS if isinstance(c, type) and dataclasses.is_dataclass(c)
             and (d := _droppable_defaults(c)) is not None}
# pickle's NEWOBJ only makes objects of the pickled object's own class: a stub of a ClassDef
# is made by calling object.__new__ (REDUCE), then BUILD puts the state into its __dict__
_new_object = object.__new__
_tuple_new = tuple.__new__


def _state(obj, defaults: dict[str, object] | None, skip: str = "") -> dict:
    """The __dict__ of `obj` without the fields at a droppable default (nor `skip`)."""
    if defaults is None:
        return {k: v for k, v in obj.__dict__.items() if k != skip}
    return {k: v for k, v in obj.__dict__.items()
            if k != skip and not (k in defaults and type(v) is type(d := defaults[k])
                                  and v == d)}


class _Pickler(pickle.Pickler):
    """Pickles an AST with the classes whose ids are `lazy` (and, inside their blobs,
    their nested classes) as `_LazyClassDef` stubs, constants by index and default fields
    left out. With `blobs`, the blobs of the `lazy` stubs go there, not into the pickle
    (the stub holds the index), so the head of an entry can be checked on its own."""

    def __init__(self, file, lazy: set[int], blobs: list[bytes] | None = None) -> None:
        super().__init__(file, protocol=pickle.HIGHEST_PROTOCOL)
        self.lazy = lazy
        self.blobs = blobs

    def reducer_override(self, obj):
        t = type(obj)
        if t is Span:
            # a NamedTuple unpickles through its Python-level __new__; tuple.__new__ is C
            return _tuple_new, (Span, tuple(obj))
        i = _CONSTANT_INDEX.get(id(obj))
        if i is not None:
            return _CONSTANTS, (i,)
        if t is A.ClassDef and id(obj) in self.lazy:
            return self._stub(obj)
        if t is _LazyClassDef:  # a stub not loaded yet: stored as it is, without origin
            return _new_object, (_LazyClassDef,), _state(obj, None, "_origin")
        if t is LazyAnnotation or t is LazyModification:  # not parsed yet: text, position
            return _new_object, (t,), dict(obj.__dict__)
        defaults = _DEFAULTS.get(t)
        if defaults is not None:
            return copyreg.__newobj__, (t,), _state(obj, defaults)
        return NotImplemented

    def _stub(self, cd: A.ClassDef):
        """The reduction of the parsed class `cd` to a `_LazyClassDef`."""
        elements = cd.specifier.elements
        blob = _dumps(cd.specifier, _lazy_candidates(elements))
        state = _state(cd, _DEFAULTS.get(A.ClassDef), "specifier")
        state["_names"] = tuple(el.name for el in elements if isinstance(el, A.ClassDef))
        state["_crc"] = zlib.crc32(blob)
        if self.blobs is None:
            state["_blob"] = blob
        else:
            state["_blob"] = len(self.blobs)
            self.blobs.append(blob)
        return _new_object, (_LazyClassDef,), state


def _lazy_candidates(elements: Iterable) -> set[int]:
    """ids of the parsed classes in `elements` to store as stubs."""
    return {id(el) for el in elements
            if type(el) is A.ClassDef and isinstance(el.specifier, A.LongClassSpecifier)}


def _dumps(obj, lazy: set[int], blobs: list[bytes] | None = None) -> bytes:
    buf = io.BytesIO()
    _Pickler(buf, lazy, blobs).dump(obj)
    return buf.getvalue()


def _loads(data: bytes):
    """pickle.loads, with the collector paused for a pickle big enough to make it run."""
    if len(data) < _SMALL_PICKLE:
        return pickle.loads(data)
    with no_gc():
        return pickle.loads(data)


_SMALL_PICKLE = 16384  # ~300 objects; the collector's youngest generation holds 700


# ---------------------------------------------------------------------------------------
# The cache


def _entry_bytes(key: str, sd: A.StoredDefinition) -> bytes:
    """An entry: a pickle of (header, CRC-32 of the head, head, blobs), where the head is
    the pickle of `sd` and the blobs are the bodies of its top-level classes. Every byte
    is checked before it is used: the head on load, each blob by the stub that owns it."""
    blobs: list[bytes] = []
    head = _dumps(sd, _lazy_candidates(sd.classes), blobs)
    return pickle.dumps(((_FORMAT, key), zlib.crc32(head), head, tuple(blobs)),
                        protocol=pickle.HIGHEST_PROTOCOL)


def _entry_tree(data: bytes, key: str, path: str, root: str) -> A.StoredDefinition | None:
    """The tree in the entry `data` for `key` and the file `path`, or None if the entry is
    not one (any damage raises or fails a check)."""
    header, crc, head, blobs = pickle.loads(data)  # str, int, bytes, tuples: nothing runs
    if header != (_FORMAT, key) or type(head) is not bytes or zlib.crc32(head) != crc:
        return None
    sd = _loads(head)
    if not isinstance(sd, A.StoredDefinition) or sd.file != path:
        return None
    base = (path, key, root)
    for i, cd in enumerate(sd.classes):
        if type(cd) is _LazyClassDef:
            d = cd.__dict__
            if type(d["_blob"]) is int:  # else a stub stored as it was (see _Pickler)
                d["_blob"] = blobs[d["_blob"]]
            d["_origin"] = (base, (i,))
    return sd


class ParseCache:
    """A directory of pickled ASTs; `directory=None` disables caching."""

    def __init__(self, directory: Path | None) -> None:
        self.directory = directory
        self.hits = 0
        self.misses = 0

    @classmethod
    def default(cls) -> ParseCache:
        base = user_cache_dir()
        return cls(base / "ast" if base is not None else None)

    @property
    def directory(self) -> Path | None:
        return self._directory

    @directory.setter
    def directory(self, directory: Path | None) -> None:
        self._directory = directory
        self._root = os.path.join(directory, "") if directory is not None else None

    def key(self, path: str, content: bytes) -> str:
        return _key(path, content)

    def _entry(self, key: str) -> str:
        return f"{self._root}{key[:2]}{os.sep}{key}.pickle"

    def get(self, key: str, path: str) -> A.StoredDefinition | None:
        if self._root is None:
            return None
        try:
            data = _read_all(self._entry(key))
        except OSError:
            return None
        try:
            return _entry_tree(data, key, path, self._root)
        except Exception:  # noqa: BLE001 - any damage means: rebuild the entry
            return None

    def put(self, key: str, sd: A.StoredDefinition) -> None:
        if self._root is None:
            return
        target_dir = os.path.join(self._root, key[:2])
        try:
            with no_gc():  # the pickler's tuples would make the collector scan the tree
                data = _entry_bytes(key, sd)
            os.makedirs(target_dir, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=target_dir, prefix=".tmp-", suffix=".pickle")
            try:
                with os.fdopen(fd, "wb") as f:
                    f.write(data)
                os.replace(tmp, self._entry(key))
            except BaseException:
                try:
                    os.unlink(tmp)
                except OSError:
                    pass
                raise
        except (OSError, pickle.PicklingError, RecursionError):
            pass  # a cache that cannot be written only costs time


# ---------------------------------------------------------------------------------------
# Files

_READ_FLAGS = os.O_RDONLY | getattr(os, "O_BINARY", 0)


def _read_all(path: str | os.PathLike) -> bytes:
    """The bytes of the file at `path`, through os-level calls: less than half the time of
    `open().read()` on the small files that most library classes are."""
    fd = os.open(path, _READ_FLAGS)
    try:
        size = os.fstat(fd).st_size
        data = os.read(fd, size + 1)
        if len(data) != size:  # a short read, a file that grew, or no size (/proc)
            parts = [data]
            while chunk := os.read(fd, 1 << 16):
                parts.append(chunk)
            data = b"".join(parts)
        return data
    finally:
        os.close(fd)


def read_text(path: str | os.PathLike) -> str:
    """The text of the UTF-8 file at `path`; `LoadError` L206 if it cannot be read."""
    return _decode(_read_bytes(path), os.fspath(path))


def _read_bytes(path: str | os.PathLike) -> bytes:
    try:
        return _read_all(path)
    except OSError as e:
        raise LoadError("L206", f"cannot read {path}: {e.strerror}", None) from None


def _decode(content: bytes, name: str) -> str:
    try:
        return content.decode("utf-8")
    except UnicodeDecodeError as e:
        line = content.count(b"\n", 0, e.start) + 1
        line_start = content.rfind(b"\n", 0, e.start) + 1
        # columns count characters, as in every other span; the bytes before the bad one
        # are valid UTF-8 (decoding stops at the first error)
        col = len(content[line_start:e.start].decode("utf-8")) + 1
        raise LoadError("L206", f"{name} is not valid UTF-8 (byte 0x{content[e.start]:02x})",
                        Span(name, line, col, line, col + 1),
                        hint="Modelica files are UTF-8; re-save the file in that encoding",
                        ) from None


def parse_file(path: str | os.PathLike, cache_: ParseCache | None = None) -> A.StoredDefinition:
    """Parse the file at `path` (UTF-8), through `cache_` when given."""
    name = os.fspath(path)
    content = _read_bytes(name)
    key = None
    if cache_ is not None and cache_.directory is not None:
        key = _key(name, content)
        sd = cache_.get(key, name)
        if sd is not None:
            cache_.hits += 1
            return sd
        cache_.misses += 1
    with no_gc():
        sd = parse(_decode(content, name), name)
    if key is not None:
        cache_.put(key, sd)
    return sd


# ---------------------------------------------------------------------------------------
# Parsing many files in parallel, into the cache

_PRIME_MIN_BYTES = 256_000  # below this, starting processes costs more than it saves


def jobs_default() -> int:
    """How many processes parse in parallel: `PML_JOBS` if set (1 turns it off), else the
    number of CPUs this process may use."""
    env = os.environ.get("PML_JOBS", "").strip()
    if env:
        try:
            return max(1, int(env))
        except ValueError:
            pass
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def prime(files: Iterable[str], cache_: ParseCache, jobs: int | None = None) -> int:
    """Parse the files among `files` that have no entry in `cache_` yet in `jobs` worker
    processes, which store their ASTs in the cache (so that the loads that follow are
    warm); the number of files parsed. Nothing is reported here: a file that does not
    parse (or cannot be read) is left out, and its load in this process reports it as
    before. Too little to parse, one job, or no cache directory: nothing is done."""
    if cache_.directory is None:
        return 0
    jobs = jobs_default() if jobs is None else jobs
    if jobs < 2:
        return 0
    todo: list[tuple[int, str]] = []
    for f in files:
        try:
            content = _read_all(f)
        except OSError:
            continue
        if not os.path.exists(cache_._entry(_key(f, content))):  # noqa: SLF001
            todo.append((len(content), f))
    if not todo or sum(n for n, _ in todo) < _PRIME_MIN_BYTES:
        return 0
    todo.sort(reverse=True)  # the largest first: the workers finish together
    import concurrent.futures
    import multiprocessing

    try:
        context = multiprocessing.get_context("fork")  # the parser's tables come along
    except ValueError:
        context = multiprocessing.get_context("spawn")
    directory = os.fspath(cache_.directory)
    # one task per group of files, about jobs * 8 tasks of about equal size
    groups: list[list[str]] = [[] for _ in range(min(len(todo), jobs * 8))]
    sizes = [0] * len(groups)
    for n, f in todo:
        i = sizes.index(min(sizes))
        groups[i].append(f)
        sizes[i] += n
    done = 0
    try:
        with concurrent.futures.ProcessPoolExecutor(max_workers=min(jobs, len(groups)),
                                                    mp_context=context) as pool:
            for n in pool.map(_prime_worker, [(directory, g) for g in groups if g]):
                done += n
    except (OSError, RuntimeError, concurrent.futures.process.BrokenProcessPool):
        pass  # no processes here: the files are parsed one by one as they are loaded
    return done


def _prime_worker(task: tuple[str, list[str]]) -> int:
    """In a worker: parse the files into the cache at `directory`; how many parsed."""
    directory, files = task
    cache_ = ParseCache(Path(directory))
    n = 0
    for f in files:
        try:
            parse_file(f, cache_)
            n += 1
        except Exception:  # noqa: BLE001 - reported by the load in the main process
            pass
    return n
