"""Source spans, diagnostics and the `PmlError` family, shared by every phase.

Consumes nothing from the rest of the package. Produces `Span` (a source range),
`Diagnostic` (one message with code, span, hint and notes) and `PmlError` (an exception
carrying one or more diagnostics), plus `render`, which formats a diagnostic as

    file.nmo:12:5: error[P101]: expected ';' after the component declaration
       12 |   Real x
          |         ^
      hint: ...

Each phase owns a range of codes (P1xx parse, L2xx library and lookup, I3xx instantiate,
F4xx flatten, S5xx structure, C6xx compile, R7xx simulate) and defines its own subclass of
`PmlError` in its own module.
"""

from __future__ import annotations

import enum
from collections import OrderedDict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

__all__ = [
    "Span",
    "Severity",
    "Note",
    "Diagnostic",
    "PmlError",
    "InternalError",
    "register_source",
    "source_text",
    "render",
]


class Span(NamedTuple):
    """A range of source text. Lines and columns are 1-based; `end_col` is exclusive
    (the column just after the last character), as lark reports it.

    A named tuple rather than a dataclass: the parser makes one per syntax node, and
    tuples are the cheapest immutable objects to build and to pickle (the parse cache
    holds hundreds of thousands of them; see benchmarks/parse.py)."""

    file: str
    line: int
    col: int
    end_line: int
    end_col: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"

    def to(self, other: Span) -> Span:
        """The span from the start of `self` to the end of `other`."""
        return Span(self.file, self.line, self.col, other.end_line, other.end_col)

    @staticmethod
    def point(file: str, line: int, col: int) -> Span:
        """An empty span at one position (for 'expected ... here')."""
        return Span(file, line, col, line, col)


class Severity(enum.Enum):
    ERROR = "error"
    WARNING = "warning"
    NOTE = "note"


@dataclass(frozen=True, slots=True)
class Note:
    """A secondary message attached to a diagnostic, usually pointing elsewhere."""

    message: str
    span: Span | None = None


@dataclass(frozen=True, slots=True)
class Diagnostic:
    """One message for the user: what is wrong, where, and how to fix it."""

    code: str
    message: str
    span: Span | None
    severity: Severity = Severity.ERROR
    hint: str | None = None
    notes: tuple[Note, ...] = ()


class PmlError(Exception):
    """Base of every error a user can cause. Carries one or more diagnostics.

    Subclasses live in the module of the phase that raises them and fix `phase`.
    """

    phase = "pml"

    def __init__(
        self,
        code: str,
        message: str,
        span: Span | None = None,
        *,
        hint: str | None = None,
        notes: Iterable[Note] = (),
    ) -> None:
        diag = Diagnostic(code=code, message=message, span=span, hint=hint, notes=tuple(notes))
        self.diagnostics: tuple[Diagnostic, ...] = (diag,)
        super().__init__(message)

    @classmethod
    def collect(cls, diagnostics: Iterable[Diagnostic]) -> PmlError:
        """One exception for several independent diagnostics (the front end reports them all)."""
        diags = tuple(diagnostics)
        if not diags:
            raise InternalError("PmlError.collect called with no diagnostics")
        err = cls.__new__(cls)
        Exception.__init__(err, diags[0].message)
        err.diagnostics = diags
        return err

    @property
    def diagnostic(self) -> Diagnostic:
        return self.diagnostics[0]

    @property
    def code(self) -> str:
        return self.diagnostics[0].code

    @property
    def span(self) -> Span | None:
        return self.diagnostics[0].span

    @property
    def message(self) -> str:
        return self.diagnostics[0].message

    @property
    def hint(self) -> str | None:
        return self.diagnostics[0].hint

    def render(self, sources: Mapping[str, str] | None = None) -> str:
        return "\n".join(render(d, sources) for d in self.diagnostics)

    def __str__(self) -> str:
        d = self.diagnostics[0]
        where = f"{d.span}: " if d.span else ""
        return f"{where}{d.severity.value}[{d.code}]: {d.message}"


class InternalError(Exception):
    """A bug in pml itself (never caused by user input)."""


# ---------------------------------------------------------------------------------------
# Source registry: the renderer needs the text of a span's file. Files on disk are read on
# demand; text parsed from strings (`<string>`, notebooks, tests) is registered by the
# parser. Bounded so that a long-running process does not keep every text alive.

_SOURCES: OrderedDict[str, str] = OrderedDict()
_MAX_SOURCES = 256


def register_source(file: str, text: str) -> None:
    """Remember `text` as the content of `file` for rendering diagnostics."""
    _SOURCES[file] = text
    _SOURCES.move_to_end(file)
    while len(_SOURCES) > _MAX_SOURCES:
        _SOURCES.popitem(last=False)


def source_text(file: str, sources: Mapping[str, str] | None = None) -> str | None:
    """The text of `file`: from `sources`, the registry, or the disk; None if unknown."""
    if sources is not None and file in sources:
        return sources[file]
    if file in _SOURCES:
        return _SOURCES[file]
    try:
        return Path(file).read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None


def _excerpt(span: Span, sources: Mapping[str, str] | None) -> list[str]:
    text = source_text(span.file, sources)
    if text is None:
        return []
    # lines as the lexer counts them: split at '\n' only (str.splitlines also splits at
    # '\r', '\f', '\x85', '\u2028', ..., which would show the wrong line); a text that
    # ends with '\n' has an empty last line, where an error at the end of input points
    lines = text.split("\n")
    if not 1 <= span.line <= len(lines):
        return []
    line = lines[span.line - 1].removesuffix("\r").expandtabs(1)
    gutter = str(span.line)
    width = len(gutter)
    start = max(span.col - 1, 0)
    if span.end_line == span.line:
        stop = max(span.end_col - 1, start + 1)
    else:
        stop = max(len(line), start + 1)
    stop = min(stop, max(len(line), start + 1))
    marker = " " * start + "^" * (stop - start)
    return [f" {gutter} | {line}", f" {' ' * width} | {marker}"]


def render(diag: Diagnostic, sources: Mapping[str, str] | None = None) -> str:
    """Format one diagnostic with its source line, caret, hint and notes."""
    head = f"{diag.severity.value}[{diag.code}]: {diag.message}"
    out = [f"{diag.span}: {head}" if diag.span else head]
    if diag.span is not None:
        out.extend(_excerpt(diag.span, sources))
    if diag.hint:
        out.append(f"  hint: {diag.hint}")
    for note in diag.notes:
        if note.span is not None:
            out.append(f"  note: {note.span}: {note.message}")
            out.extend("  " + s for s in _excerpt(note.span, sources))
        else:
            out.append(f"  note: {note.message}")
    return "\n".join(out)

