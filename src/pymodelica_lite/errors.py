"""The registry of diagnostic codes: every code pml can emit, its phase and its meaning.

Consumes nothing from the rest of the package but `diagnostics`. Produces `CODES`
(code -> `ErrorCode`, read-only), `lookup` (one code, for `pml explain`), `markdown`
(the text of `docs/error-codes.md`, one table per phase), and the error classes, one per
phase (`ParseError` ... `SimulationError`): the one module of error classes. This table is the single list of
codes: the test `tests/unit/test_error_codes.py` checks that every code literal in the
source is here, that every code here is raised somewhere, and that the generated reference
is up to date. Regenerate the reference with

    python -m pymodelica_lite.errors --markdown > docs/error-codes.md

Each phase owns one range of codes (STYLE.md section 4): P1xx parse, L2xx library and
lookup, I3xx instantiation and modification, F4xx flattening and connections, S5xx
structure, C6xx compilation, R7xx simulation.
"""

from __future__ import annotations

import enum
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

from .diagnostics import PmlError, Severity

__all__ = ["CODES", "ErrorCode", "SimulationWarning", "Phase", "lookup", "main", "markdown", "ParseError", "LoadError",
           "LookupError_", "InstantiationError", "FlattenError", "BalanceError",
           "StructureError", "CompileError", "SimulationError", "ParameterError",
           "ArgumentError", "AnimationError", "SweepError"]


class Phase(enum.Enum):
    """A phase of the pipeline and the code range it owns: its letter and hundreds digit."""

    PARSE = ("P", 1, "parse")
    LOOKUP = ("L", 2, "library and lookup")
    INSTANTIATE = ("I", 3, "instantiation and modification")
    FLATTEN = ("F", 4, "flattening and connections")
    STRUCTURE = ("S", 5, "structure")
    COMPILE = ("C", 6, "compilation")
    SIMULATE = ("R", 7, "simulation")

    def __init__(self, letter: str, hundreds: int, title: str) -> None:
        self.letter = letter
        self.hundreds = hundreds
        self.title = title

    @property
    def range(self) -> str:
        """The code range as written in the documentation, e.g. `P1xx`."""
        return f"{self.letter}{self.hundreds}xx"


@dataclass(frozen=True, slots=True)
class ErrorCode:
    """One diagnostic code: the phase that raises it and what it means, in one line.
    `severities` lists how it can be reported (most codes are errors only)."""

    code: str
    phase: Phase
    meaning: str
    severities: tuple[Severity, ...] = (Severity.ERROR,)


_ERROR = (Severity.ERROR,)
_ERROR_OR_WARNING = (Severity.ERROR, Severity.WARNING)

# (code, meaning[, severities]); the phase follows from the code's letter
_TABLE: tuple[tuple, ...] = (
    ("P101", "unexpected token: the text does not fit the grammar here"),
    ("P102", "missing ';' after an element, equation or statement"),
    ("P103", "unexpected end of file: a construct is not closed"),
    ("P104", "unexpected character (not part of any token of the language)"),
    ("P105", "malformed number literal"),
    ("P106", "unterminated string literal"),
    ("P107", "unterminated block comment"),
    ("P108", "reserved keyword used as a name"),
    ("P109", "empty or unterminated quoted identifier"),
    ("P110", "the name after 'end' is not the name of the class"),
    ("P111", "equation without '='"),
    ("P113", "invalid escape sequence in a string or quoted identifier"),
    ("L201", "file not found"),
    ("L202", "class not found, or a class name that is ambiguous"),
    ("L203", "the 'within' clause does not match the file's place in the library"),
    ("L204", "a file does not define exactly the class it is named after"),
    ("L205", "class defined twice in one package"),
    ("L206", "file cannot be read (I/O error, or not UTF-8)"),
    ("L207", "a cached class body cannot be used (damaged, or its file changed meanwhile)"),
    ("L210", "unknown name, or a name made ambiguous by two unqualified imports"),
    ("L211", "unknown member of a class, package, enumeration or component"),
    ("L213", "not a class: a component where a class or function is expected"),
    ("L215", "a class used where a value is expected"),
    ("L216", "a protected element used from outside its class"),
    ("I301", "a final element is modified"),
    ("I302", "an element is modified twice in one modification"),
    ("I303", "a modification names an element or attribute that does not exist"),
    ("I304", "array modifier of the wrong size, or 'each' where there is no array"),
    ("I305", "a class of the wrong kind here (a predefined type has no elements)"),
    ("I306", "a value needed while instantiating cannot be evaluated at compile time"),
    ("I307", "invalid modifier (of a protected element, or a non-scalar attribute value)"),
    ("I308", "dimension or subscript error in a declaration or its binding"),
    ("I309", "partial class instantiated"),
    ("I310", "redeclared element is not replaceable"),
    ("I311", "redeclaration not plug-compatible with the constraining class"),
    ("I312", "extends cycle: a class defined in terms of itself"),
    ("I313", "conflicting inherited elements: one name with two different declarations"),
    ("I314", ("outer component without a matching inner (a warning when a component model "
              "is checked on its own)"), _ERROR_OR_WARNING),
    ("I315", "invalid redeclaration, or a class form outside the subset ('model extends')"),
    ("I317", "a class that contains an instance of itself (without end)"),
    ("F401", "array size mismatch"),
    ("F402", "wrong use of an array or record (a scalar expected, a field of a non-record)"),
    ("F403", "subscript out of range, not an Integer, or one too many"),
    ("F404", "wrong arguments of a function, operator, range or statement"),
    ("F405", "type error: the two sides of a record equation do not match"),
    ("F406", "a disabled conditional component used outside connect equations"),
    ("F407", "invalid connect equation"),
    ("F408", "the branches of an if-equation have different numbers of equations"),
    ("F409", "construct outside the supported subset (for example a recursive function)"),
    ("F410", "the model is not balanced: more or fewer equations than unknowns"),
    ("F411", "connector not balanced: flow and potential variables differ in number"),
    ("F412", "an input of a function assigned in its body"),
    ("F413", "a __pml_shape or __pml_animation annotation that cannot be drawn (it is ignored)",
     (Severity.WARNING,)),
    ("F420", ("invalid use of overdetermined connectors: a connection graph without a root, "
              "a loop of branches")),
    ("S501", "structurally singular: the over- and under-determined parts are named"),
    ("S504", "index reduction failed"),
    ("S505", "state selection impossible: stateSelect attributes cannot be honoured"),
    ("S509", ("an algorithm section the simulator cannot run yet (discrete variables, "
              "when-statements, reinit, assert)")),
    ("C601", "unsupported operator or function: the expression cannot be compiled"),
    ("C602", "unsupported function body: a statement or loop that cannot be compiled"),
    ("C603", "unknown variable in the compiled model"),
    ("C604", "type error: a String in a numeric equation, or wrong function arguments"),
    ("C605", ("unsupported when-equation: reinit of a non-state, or an equation other than "
              "'discrete = expression'")),
    ("R701", ("a parameter's value cannot be evaluated (depends on itself, on a "
              "non-parameter, or is not a number)")),
    ("R702", "an override names something that is not a parameter"),
    ("R703", "the initial system is not square"),
    ("R704", "initialization did not converge"),
    ("R705", "re-initialization after an event failed"),
    ("R706", "the integrator failed"),
    ("R707", "event iteration did not converge"),
    ("R708", "an assertion (level error) failed"),
    ("R709", ("a simulation argument of the wrong type or out of range (a time, tolerance, "
              "interval or value)")),
    ("R710", "a variable became not-a-number or infinite (named with its equation and the time)"),
    ("R711", "the solution diverges: values beyond the divergence bound (1e15 by default)"),
    ("R712", ("a when-condition still true right after its reinit (a ball at rest): it will "
              "not act again"), (Severity.WARNING,)),
    ("R713", "a value outside its min/max attributes at an output point", (Severity.WARNING,)),
    ("R714", "initialization converged far from the start values (perhaps another solution)",
     (Severity.WARNING,)),
    ("R720", "nothing to animate (no component has a __pml_shape), or a drawing not evaluable"),
    ("R721", "an animation that cannot be written: unknown file type, or no writer (ffmpeg)"),
    ("R730", ("a sweep that cannot be run as described: its study file, parameters, values, "
              "design or settings")),
    ("R731", "an output expression of a sweep that cannot be parsed or names an unknown variable"),
    ("R732", "a sweep's result file holds another study: it cannot be resumed"),
    ("R733", "pml sweep needs packages that are not installed (dask, distributed, pandas, pyarrow)"),
)

_BY_LETTER = {p.letter: p for p in Phase}


def _entry(code: str, meaning: str, severities: tuple[Severity, ...] = _ERROR) -> ErrorCode:
    return ErrorCode(code=code, phase=_BY_LETTER[code[0]], meaning=meaning,
                     severities=severities)


CODES: Mapping[str, ErrorCode] = MappingProxyType({row[0]: _entry(*row) for row in _TABLE})


def lookup(code: str) -> ErrorCode | None:
    """The registry entry of `code` (case-insensitive, surrounding blanks ignored), or None."""
    return CODES.get(code.strip().upper())


def markdown() -> str:
    """The reference `docs/error-codes.md`: one table per phase, codes in order."""
    note = ("Generated from `src/pymodelica_lite/errors.py` by "
            "`python -m pymodelica_lite.errors --markdown`; do not edit by hand. "
            "`pml explain CODE` prints one entry.")
    out = ["# Error codes", "", note, ""]
    for phase in Phase:
        entries = sorted((e for e in CODES.values() if e.phase is phase), key=lambda e: e.code)
        out += [f"## {phase.range}: {phase.title}", "", "| code | meaning |", "| --- | --- |"]
        for e in entries:
            out.append(f"| {e.code} | {e.meaning} |")
        out.append("")
    return "\n".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    """`python -m pymodelica_lite.errors --markdown` prints the reference."""
    args = list(sys.argv[1:] if argv is None else argv)
    if args != ["--markdown"]:
        print("usage: python -m pymodelica_lite.errors --markdown", file=sys.stderr)
        return 2
    sys.stdout.write(markdown())
    return 0


# ---------------------------------------------------------------------------------------
# The error classes: one per phase (a user's mistake is always one of these; a bug in pml
# is `diagnostics.InternalError`). Their codes and meanings are the table above.


class ParseError(PmlError):
    """A syntax error in a .nmo/.mo file (P1xx)."""

    phase = "parse"


class LoadError(PmlError):
    """A file or class cannot be found or does not fit the package layout (L201-L209)."""

    phase = "load"


class LookupError_(PmlError):
    # the trailing underscore: Python's own LookupError keeps its name
    """A name that cannot be found or is the wrong kind of thing (L210-L219)."""

    phase = "lookup"


class InstantiationError(PmlError):
    """Instantiation and modification, and compile-time evaluation (I3xx)."""

    phase = "instantiate"


class FlattenError(PmlError):
    """Flattening expressions, equations and connections (F4xx)."""

    phase = "flatten"


class BalanceError(PmlError):
    """F410: the flat model has more or fewer equations than unknowns."""

    phase = "flatten"


class StructureError(PmlError):
    """Structural analysis (S5xx): singular systems, index reduction, state selection."""

    phase = "structure"


class CompileError(PmlError):
    """Building the CasADi model (C6xx)."""

    phase = "compile"


class SimulationError(PmlError):
    """A failure while initializing or integrating (R7xx), at `time` (None before the
    run starts), with the `variables` involved; `reason` is the solver's failure in words
    without the time (R706)."""

    phase = "simulate"

    def __init__(self, code, message, span=None, *, hint=None, notes=(), time=None,
                 variables=(), reason=None):
        super().__init__(code, message, span, hint=hint, notes=notes)
        self.time = time
        self.variables = tuple(variables)
        self.reason = reason
        # what CasADi and SUNDIALS printed during the run, one string per line (the
        # message only counts them; `pml simulate -v` prints them)
        self.solver_output: tuple[str, ...] = ()


class SimulationWarning(UserWarning):
    """A warning of a run (R712-R714) with its code: `warnings.warn(SimulationWarning(
    code, message))`; str() is the message, the command line prints the code with it."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code = code
        self.message = message


class ParameterError(PmlError):
    """A parameter without a value or that cannot be evaluated, an unknown override (R701,
    R702)."""

    phase = "simulate"


class ArgumentError(PmlError):
    """A wrong argument of the Python API (R709): a value of the wrong type or out of range.

    `argument` is the keyword (`stop_time`, `parameters`), `name` the parameter or
    variable concerned (if any), and `detail` what is wrong, without the keyword (so the
    command line can word it with its own option names)."""

    phase = "simulate"

    def __init__(self, argument: str, detail: str, *, name: str | None = None,
                 hint: str | None = None) -> None:
        super().__init__("R709", f"{argument}: {detail}", None, hint=hint)
        self.argument = argument
        self.name = name
        self.detail = detail


class AnimationError(PmlError):
    """An animation of a result that cannot be drawn or written (R720, R721)."""

    phase = "simulate"


class SweepError(PmlError):
    """A sweep that cannot be run (R730-R733): its description, an output expression, a
    result file of another study, or the missing packages it needs."""

    phase = "simulate"


if __name__ == "__main__":
    sys.exit(main())
