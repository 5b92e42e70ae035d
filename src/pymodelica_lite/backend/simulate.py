"""What the phases of a simulation run share: its options, its error and its state (R7xx).

A run of a `CompiledModel` (`backend.model`) is driven by `backend.run.simulate`, in
phases that each consume and update one `RunState`: `initialize` (the initial system and
`when initial()`), `integrate` (windows over the output grid, the state set switched where
it degrades), `events` (crossings located, when-clauses applied, the event iteration) and
`record` (the points kept, assertions checked, the outputs evaluated at the end). The
state is the point the run has reached and what it has recorded; nothing else passes
between the phases. `SimOptions` are the user's settings, `SimulationError` the failures.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ..errors import SimulationError

from .results import SimStats
from .solver_log import SolverLog

if TYPE_CHECKING:  # the compiled model is an input of a run, never built here
    from .model import CompiledModel, Variant


@dataclass(frozen=True, slots=True)
class SimOptions:
    start_time: float = 0.0
    stop_time: float = 1.0
    intervals: int = 500
    tolerance: float = 1e-6
    max_steps: int = 100000
    # the most output intervals one integrator call covers (None: the whole grid); the
    # progress callback is called after each call, so this sets how often it is called
    max_window: int | None = None
    # |value| beyond this at an output point stops the run (R711): a solution that
    # blows up (x' = 5000 x) would otherwise run on until the integrator gives up
    divergence_bound: float = 1e15
    # a when-condition still true right after its reinit (R712): False warns and goes on
    # (as the Modelica semantics say: no new event without a new rising edge), True ends
    # the run there, like terminate()
    stop_on_chattering: bool = False


@dataclass(frozen=True, slots=True, eq=False)
class RecordedBlock:
    """Recorded points that share a variant, p and c: one column per point."""

    variant: Variant
    xs: np.ndarray  # (nx, k)
    xds: np.ndarray  # (nx, k)
    zs: np.ndarray  # (nz, k)
    p: np.ndarray
    c: np.ndarray
    times: np.ndarray  # (k,)


@dataclass(slots=True, eq=False)
class Recording:
    """The points of a run so far, and the warning-level assertions already reported."""

    times: list[float] = field(default_factory=list)
    blocks: list[RecordedBlock] = field(default_factory=list)
    warned: set[int] = field(default_factory=set)


def _empty() -> np.ndarray:
    return np.zeros(0)


@dataclass(slots=True, eq=False)
class RunState:
    """The point a run has reached: the variant in use (its dummy derivatives), the
    values (x, xd, z), parameters and discrete values p, conditions c, time t; what it
    has recorded; its statistics; and the terminate() message once one acted."""

    model: CompiledModel
    options: SimOptions
    variant: Variant
    dummies: tuple[int, ...]
    p: np.ndarray
    progress: Callable[[float], None] | None = None
    x: np.ndarray = field(default_factory=_empty)
    xd: np.ndarray = field(default_factory=_empty)
    z: np.ndarray = field(default_factory=_empty)
    c: np.ndarray = field(default_factory=_empty)
    t: float = 0.0
    recording: Recording = field(default_factory=Recording)
    stats: SimStats = field(default_factory=lambda: SimStats(solver="idas"))
    terminated: str | None = None
    # what CasADi and SUNDIALS printed during the run (attached to its error)
    log: SolverLog = field(default_factory=SolverLog)
    # IDAS picks its first step from the derivatives it is given, and those of the
    # algebraic unknowns start at zero: at tight tolerances every first step then fails
    # the error test (measured: a 12-state chain at 1e-9). After such a failure the
    # windows start with a step this small (scaled time) instead.
    step0: float | None = None
    # accepted steps of the integrator in the last window (how often to check the states)
    window_steps: int = 0

    @property
    def idas_step0(self) -> float | None:
        """The first step for the current variant's integrator (IDAS only)."""
        return self.step0 if self.variant.solver == "idas" else None


def raise_not_finite(st: RunState, name: str, value: float, equation: tuple, t: float,
                     when: str) -> None:
    """R710: `name` is not finite at time t, produced by `equation` = (text, span)."""
    text, span = equation
    what = "not a number" if np.isnan(value) else "infinite"
    src = f" by the equation '{text}'" if text else ""
    hint = "a function was evaluated outside its domain (sqrt or log of a negative " \
           "number, a division by zero); check the equation and the values it uses"
    if "ModelicaStandardTables_" in text:
        hint = "a table with extrapolation = NoExtrapolation was asked for a value outside " \
               "its abscissae (or: " + hint + ")"
    raise SimulationError(
        "R710", f"{name} = {value} ({what}) at t = {t:.6g} {when}: computed{src}", span,
        hint=hint, time=t, variables=[name])
