"""Files written whole or not at all: a temporary file beside the target, renamed over
it once complete (results, figures, animations).

Consumes nothing from the rest of the package; produces `write_via` (the temporary file
for a writer that takes a path) and `publish` (the rename, with the permissions of the
file replaced).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def write_via(path: str | os.PathLike, write: Callable[[str], None]) -> Path:
    """Call `write(tmp)` with a temporary path beside `path` (same suffix, so writers
    that choose the format by it work), then rename it to `path`; on any failure or
    interrupt the temporary file is removed and `path` is left as it was."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.",
                               suffix=target.suffix)
    os.close(fd)
    try:
        write(tmp)
        publish(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def publish(tmp: str, path: Path) -> None:
    """Rename the finished temporary file `tmp` to `path`. mkstemp made it private
    (0600); it gets the permissions of the file it replaces, or those any new file gets
    (0666 less the umask)."""
    try:
        mode = Path(path).stat().st_mode & 0o7777
    except OSError:
        mode = 0o666 & ~_umask()
    os.chmod(tmp, mode)
    os.replace(tmp, path)


def _umask() -> int:
    mask = os.umask(0)  # the only way to read it is to set it
    os.umask(mask)
    return mask
