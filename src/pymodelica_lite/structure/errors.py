"""Failures of the structure passes, on indices (S5xx once named; codes as in
`structure.alias.StructureError`: S501 structurally singular, S504 index reduction failed,
S505 state selection impossible).

Raised by `pantelides.reduce_index` and `dummy_derivatives.select_states`. They carry sorted
equation and variable *indices* and the kind of failure as data (an enum, a count), never
text for the caller to take apart: the passes know no names and no spans. The caller that
holds the name tables (`structure.incidence` / the driver) turns each one into a `PmlError`
with the suggested `code`, the user's variable and equation names and their source spans —
these exceptions are deliberately not `PmlError`s, so that one cannot reach the user with
generated indices alone.
"""

from __future__ import annotations

import enum

__all__ = ["StructuralError", "StructurallySingular", "SingularityTest", "StateSelectionError",
           "SelectionFailure"]


class StructuralError(Exception):
    """Base of the index-level structure errors: the equations and variables involved, and
    (in the subclasses) what kind of failure it is, as data. `summary()` says it in words;
    the driver adds the names of the equations and variables."""

    code = "S504"

    def __init__(self, eqs: tuple[int, ...], vars: tuple[int, ...]) -> None:
        self.eqs = tuple(sorted(eqs))
        self.vars = tuple(sorted(vars))
        super().__init__(f"{self.summary()} (equations {list(self.eqs)}, variables "
                         f"{list(self.vars)})")

    def summary(self) -> str:
        """The failure in words, without indices."""
        return "index reduction failed"


class SingularityTest(enum.Enum):
    """Which test of `pantelides.reduce_index` found the system singular."""

    LUMPED_MATCHING = "lumped matching"  # each variable and its derivatives as one unknown
    DIFFERENTIATION_BOUND = "differentiation bound"  # the bound on differentiations reached


class StructurallySingular(StructuralError):
    """S501: no assignment of equations to variables exists even when every variable and its
    derivatives count as one unknown, so no number of differentiations can make the system
    solvable (Pantelides 1988; Pryce 2001): `eqs` outnumber the variables `vars` they contain.
    `found_by` is the test that found it; `differentiations` the bound reached, for
    `DIFFERENTIATION_BOUND`."""

    code = "S501"

    def __init__(self, eqs: tuple[int, ...], vars: tuple[int, ...],
                 found_by: SingularityTest = SingularityTest.LUMPED_MATCHING,
                 differentiations: int | None = None) -> None:
        self.found_by = found_by
        self.differentiations = differentiations
        super().__init__(eqs, vars)

    def summary(self) -> str:
        if self.found_by is SingularityTest.DIFFERENTIATION_BOUND:
            return f"no consistent assignment after {self.differentiations} differentiations"
        return ("more equations than unknowns in this part, counting each variable with its "
                "derivatives once")


class SelectionFailure(enum.Enum):
    """Why the static dummy-derivative selection could not honour `stateSelect`."""

    ALWAYS_CONFLICT = "variables with stateSelect=always leave too few dummy derivatives"
    NEVER_IS_STATE = "variables with stateSelect=never must be states"


class StateSelectionError(StructuralError):
    """S505: the static state selection cannot honour `stateSelect` (Mattsson & Söderlind
    1993 with priorities): `vars` are the variables whose attribute cannot be met, `eqs` the
    differentiated equations that are short of dummy derivatives (empty for NEVER_IS_STATE)."""

    code = "S505"

    def __init__(self, eqs: tuple[int, ...], vars: tuple[int, ...],
                 reason: SelectionFailure) -> None:
        self.reason = reason
        super().__init__(eqs, vars)

    def summary(self) -> str:
        return self.reason.value
