"""An on-disk cache of parsed files, so that a second run does not parse again.

Consumes a file path; produces its `StoredDefinition`, from the cache when an entry for the
same content, path and pml version exists, else by parsing (and then storing it).

Entries are keyed by a SHA-256 of (format, pml version, grammar text, the source of the
syntax modules, path, content), live in `<user cache dir>/ast/`, and hold a header that is
checked again on load. A corrupt, truncated, stale or foreign entry is ignored and rebuilt,
never trusted; entries are written to a temporary file and renamed, so a crash never
leaves half an entry.
"""

from __future__ import annotations

import gc
import hashlib
import os
import pickle
import tempfile
from functools import cache
from pathlib import Path

from .. import __version__
from .. import syntax as syntax_package
from ..diagnostics import Span
from ..resources import user_cache_dir
from ..syntax import ast as A
from ..syntax.grammar import grammar_text
from ..syntax.parser import parse
from .errors import LoadError

_FORMAT = "pml-ast-1"

__all__ = ["ParseCache", "parse_file", "read_text"]


# The modules whose code decides what AST a text parses to. In a source checkout the version
# stays the same while they change, so their text is part of the key: an edit to the
# transformer must make the old entries stale, not serve ASTs of the old code.
_AST_MODULES = ("ast.py", "transformer.py", "parser.py", "grammar.py")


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
    parse and more than half of a cache load (benchmarks/parse.py)."""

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
    for part in (_FORMAT, __version__, grammar_text()):
        h.update(part.encode("utf-8"))
        h.update(b"\0")
    h.update(_code_digest(Path(syntax_package.__file__).parent))
    return h.digest()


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

    def key(self, path: str, content: bytes) -> str:
        h = hashlib.sha256(_salt())
        h.update(path.encode("utf-8", "surrogateescape"))
        h.update(b"\0")
        h.update(content)
        return h.hexdigest()

    def get(self, key: str, path: str) -> A.StoredDefinition | None:
        if self.directory is None:
            return None
        entry = self.directory / key[:2] / f"{key}.pickle"
        try:
            with open(entry, "rb") as f, no_gc():
                header, sd = pickle.load(f)
        except FileNotFoundError:
            return None
        except Exception:  # noqa: BLE001 - any damage means: rebuild the entry
            return None
        if header != (_FORMAT, key) or not isinstance(sd, A.StoredDefinition) or sd.file != path:
            return None
        return sd

    def put(self, key: str, sd: A.StoredDefinition) -> None:
        if self.directory is None:
            return
        target_dir = self.directory / key[:2]
        try:
            target_dir.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=target_dir, prefix=".tmp-", suffix=".pickle")
            try:
                with os.fdopen(fd, "wb") as f:
                    pickle.dump(((_FORMAT, key), sd), f, protocol=pickle.HIGHEST_PROTOCOL)
                os.replace(tmp, target_dir / f"{key}.pickle")
            except BaseException:
                Path(tmp).unlink(missing_ok=True)
                raise
        except (OSError, pickle.PicklingError, RecursionError):
            pass  # a cache that cannot be written only costs time


def read_text(path: Path) -> str:
    """The text of the UTF-8 file at `path`; `LoadError` L206 if it cannot be read."""
    return _decode(_read_bytes(path), str(path))


def _read_bytes(path: Path) -> bytes:
    try:
        return Path(path).read_bytes()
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


def parse_file(path: Path, cache_: ParseCache | None = None) -> A.StoredDefinition:
    """Parse the file at `path` (UTF-8), through `cache_` when given."""
    name = str(path)
    content = _read_bytes(path)
    key = None
    if cache_ is not None and cache_.directory is not None:
        key = cache_.key(name, content)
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
