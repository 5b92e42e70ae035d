"""What the numerical libraries print during a run, kept instead of shown (R7xx notes).

Consumes nothing; produces `SolverLog`, one per run (`RunState.log`): `capture()` is a
context manager around each call into CasADi or SUNDIALS. Their messages reach the user
by two routes, and both are taken: CasADi's warnings ("NaN detected for output g", one per
Newton iteration: a failed initialization printed 1,079 of them) are written through
Python's `sys.stdout`/`sys.stderr`, SUNDIALS' messages by C code to the process's file
descriptors 1 and 2. pml reports failures itself, in the model's terms; the captured text
is attached to its error (`SimulationError.solver_output`), counted in a note, and shown
whole by `pml simulate -v`.
"""

from __future__ import annotations

import io
import os
import sys
import tempfile


class SolverLog:
    """The text the solvers printed during one run (see the module docstring)."""

    __slots__ = ("_file", "_text", "_depth")

    def __init__(self) -> None:
        self._file = None  # a temporary file for the file-descriptor level, made on first use
        self._text: list[str] = []
        self._depth = 0

    def capture(self) -> _Capture:
        """A context manager: what is printed inside it goes to this log."""
        return _Capture(self)

    @property
    def lines(self) -> list[str]:
        """The captured lines so far, in order."""
        return "".join(self._text).splitlines()

    def note(self) -> str | None:
        """'the solvers printed N lines ...' for an error message, or None if silent."""
        n = len(self.lines)
        if not n:
            return None
        s = "" if n == 1 else "s"
        return (f"the numerical solvers printed {n:,} line{s} of messages "
                f"(`pml simulate -v` shows them; in Python: the error's solver_output)")

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None


class _Capture:
    """Swap Python's streams for a buffer and fds 1 and 2 for a temporary file; nested
    uses capture into the outermost one."""

    def __init__(self, log: SolverLog) -> None:
        self.log = log

    def __enter__(self):
        log = self.log
        log._depth += 1
        if log._depth > 1:
            return self
        self.streams = (sys.stdout, sys.stderr)
        self.buffer = io.StringIO()
        self.saved = None
        try:
            sys.stdout.flush()
            sys.stderr.flush()
            if log._file is None:
                log._file = tempfile.TemporaryFile()
            self.offset = log._file.seek(0, os.SEEK_END)
            self.saved = (os.dup(1), os.dup(2))
            os.dup2(log._file.fileno(), 1)
            os.dup2(log._file.fileno(), 2)
        except (OSError, ValueError, AttributeError):  # no real file descriptors (embedded)
            self.saved = None
        sys.stdout = sys.stderr = self.buffer
        return self

    def __exit__(self, *exc):
        log = self.log
        log._depth -= 1
        if log._depth > 0:
            return False
        sys.stdout, sys.stderr = self.streams
        text = self.buffer.getvalue()
        if self.saved is not None:
            os.dup2(self.saved[0], 1)
            os.dup2(self.saved[1], 2)
            for fd in self.saved:
                os.close(fd)
            log._file.seek(self.offset)
            text += log._file.read().decode("utf-8", "replace")
        if text:
            log._text.append(text if text.endswith("\n") else text + "\n")
        return False
