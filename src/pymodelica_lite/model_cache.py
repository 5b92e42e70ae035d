"""The on-disk cache of compiled models: a new process that compiles a model it compiled
before (`pml simulate SolarBoat`, a second time) unpickles it instead of parsing,
flattening and compiling again.

An entry is stored under a key made of the request (model name, search path, file,
source text, parameter values, modifiers, redeclarations) and of pml itself (the format,
the version and the size and time of every module of the package). Beside the pickled
model it records what the compile read: every file, with a digest of its content, and
every directory it listed or looked for class files in, with a digest of the names in
it that can be classes (sub-directories, .nmo/.mo files, package.order). A hit needs all
of them unchanged, so that editing a model, adding a file that shadows a class, or
editing pml itself compiles again. The warnings the compile gave are stored too and
given again on a hit.

Consumes and produces opaque values (the api's `Model`); lives in `$PML_CACHE_DIR/models`
(see `resources.user_cache_dir`; `PML_NO_CACHE=1` switches it off). Unreadable or damaged
entries are misses; an entry that cannot be written only costs time.
"""

from __future__ import annotations

import hashlib
import os
import pickle
import tempfile
from collections.abc import Iterable
from functools import cache
from pathlib import Path

from .resources import user_cache_dir
from .version import __version__

_FORMAT = "pml-model-cache-1"
_CLASS_FILES = (".nmo", ".mo")


@cache
def _code_stamp() -> str:
    """pml's own modules as (path, size, mtime): a changed compiler is another key."""
    h = hashlib.sha256()
    root = Path(__file__).parent
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames.sort()
        for fn in sorted(filenames):
            if fn.endswith((".py", ".lark")):
                st = os.stat(os.path.join(dirpath, fn))
                h.update(f"{dirpath}/{fn}:{st.st_size}:{st.st_mtime_ns}\n".encode())
    return h.hexdigest()


def key(request: tuple) -> str:
    """The key of a compile request (a tuple of strings, numbers and tuples of them)."""
    h = hashlib.sha256()
    for part in (_FORMAT, __version__, _code_stamp(), repr(request)):
        h.update(part.encode("utf-8", "surrogatepass"))
        h.update(b"\0")
    return h.hexdigest()


def _directory() -> Path | None:
    base = user_cache_dir()
    return base / "models" if base is not None else None


def _file_digest(path: str) -> str | None:
    try:
        with open(path, "rb") as f:
            return hashlib.blake2b(f.read(), digest_size=16).hexdigest()
    except OSError:
        return None


def _listing_digest(path: str) -> str | None:
    """The names in directory `path` that can be classes; None if it cannot be listed."""
    names = []
    try:
        with os.scandir(path) as it:
            for e in it:
                try:
                    if e.is_dir() or (e.is_file() and (e.name.endswith(_CLASS_FILES)
                                                       or e.name == "package.order")):
                        names.append(e.name)
                except OSError:
                    continue
    except OSError:
        return None
    return hashlib.blake2b("\0".join(sorted(names)).encode("utf-8", "surrogatepass"),
                           digest_size=16).hexdigest()


def _stamps(files: Iterable[str], dirs: Iterable[str]) -> tuple:
    return (tuple((f, _file_digest(f)) for f in files),
            tuple((d, _listing_digest(d)) for d in dirs))


def _unchanged(stamps: tuple) -> bool:
    files, dirs = stamps
    return all(_file_digest(f) == d for f, d in files) and \
        all(_listing_digest(p) == d for p, d in dirs)


def _entry(k: str) -> Path | None:
    d = _directory()
    return d / k[:2] / f"{k}.pickle" if d is not None else None


def load(k: str) -> tuple[object, tuple] | None:
    """(the model, the warnings of its compile) stored under `k`, if what it was compiled
    from is unchanged; else None."""
    path = _entry(k)
    if path is None:
        return None
    try:
        with open(path, "rb") as f:
            stamps, payload, warned = pickle.load(f)
        if not _unchanged(stamps):
            return None
        return pickle.loads(payload), warned
    except Exception:  # noqa: BLE001 - any damage (or an old format) means: compile again
        return None


def store(k: str, model: object, files: Iterable[str], dirs: Iterable[str],
          warned: tuple = ()) -> None:
    """Store `model` under `k` with the stamps of the files and directories it was
    compiled from and the warnings of its compile."""
    path = _entry(k)
    if path is None:
        return
    try:
        data = pickle.dumps((_stamps(files, dirs), pickle.dumps(model, protocol=5), warned),
                            protocol=5)
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".pickle")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except Exception:  # noqa: BLE001 - unpicklable or unwritable: only costs time
        return
