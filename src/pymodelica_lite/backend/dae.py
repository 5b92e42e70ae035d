"""The `DaeSystem` IR: the index-1 DAE that is integrated, as CasADi symbols.

Produced by `backend.reassemble` from the flat model and the structural results; consumed
by `backend.compile` (CasADi functions) and `backend.integrate`. Semi-explicit form, as
IDAS needs it (notes/casadi-3.8.md): `x' = xd`, `0 = F(x, xd, z, p, c, t)`, where `x` are
the selected states, `xd` their derivatives (algebraic unknowns of IDAS), `z` the other
unknowns (including dummy derivatives), `p` the parameters, `c` the event conditions
(relations held constant between events) and `t` time.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca

from ..diagnostics import Span
from ..flat import ir as F
from .symbolic import Relation

INITIAL_FLAG = "$initial"  # the parameter that holds the value of initial()
TERMINAL_FLAG = "$terminal"  # ... of terminal(): 1 only at the end of the run


@dataclass(frozen=True, slots=True)
class Row:
    """Where one residual comes from (for messages): text, origin, times differentiated."""

    text: str
    origin: F.EquationOrigin
    span: Span | None
    differentiated: int = 0


@dataclass(frozen=True, slots=True)
class InitialCondition:
    residual: ca.SX
    text: str
    span: Span | None
    kind: str  # "initial equation", "fixed start", "default start"


@dataclass(frozen=True, slots=True)
class DaeSystem:
    name: str
    t: ca.SX
    x: tuple[str, ...]
    xd: tuple[str, ...]  # der(x) names, as graph variables
    x_sym: ca.SX
    xd_sym: ca.SX
    z: tuple[str, ...]
    z_sym: ca.SX
    p: tuple[str, ...]
    p_sym: ca.SX
    p_values: tuple[float, ...]
    residual: ca.SX  # n_x + n_z rows
    rows: tuple[Row, ...]
    relations: tuple[Relation, ...]
    c_sym: ca.SX
    initial_unknowns: tuple[str, ...]  # fixed = false parameters (solved at initialization)
    initial_conditions: tuple[InitialCondition, ...]
    start: dict[str, float] = field(default_factory=dict)  # start values (guesses)
    # the same as expressions of p_sym (a start given by parameters follows their values)
    start_sym: dict[str, ca.SX] = field(default_factory=dict)
    # (name, min, max) of the variables with min/max attributes (SX of p, or None)
    bounds: tuple[tuple[str, ca.SX | None, ca.SX | None], ...] = ()
    # every result variable, in result order; its value is given by `output_sources`
    output_names: tuple[str, ...] = ()
    when_equations: tuple[F.FlatWhenEquation, ...] = ()
    # compiled when-clauses: (condition SX, ((kind, index, value SX), ...), when index)
    # where kind is "reinit" (index into x) or "assign" (index into p: a discrete variable)
    whens: tuple[tuple[ca.SX, tuple[tuple[str, int, ca.SX], ...], int], ...] = ()
    # pre(v) of a discrete variable inside a when-clause's actions: one symbol per entry of
    # p, bound to p as it was before the event (the actions also read p as it is after the
    # clauses before them acted); the last element of a `whens` entry is the index of its
    # when-equation (an elsewhen branch acts only if no earlier branch of it did)
    pre_p_sym: ca.SX | None = None
    # discrete variables defined by equations outside when, (index into p, value SX): they
    # are evaluated at every step of the event iteration and at initialization
    definitions: tuple[tuple[int, ca.SX], ...] = ()
    # assert(condition, message, level) equations: level 1 warning, 2 error
    asserts: tuple[tuple[ca.SX, str, int, Span | None], ...] = ()
    # every variable of the reduced graph, in graph order (names and symbols), for the
    # numeric state selection
    graph_names: tuple[str, ...] = ()
    graph_syms: ca.SX | None = None
    # for each output: (variable name or None, sign, constant): sign * variable (a name of
    # x, xd, z, p or "time") or the constant
    output_sources: tuple[tuple[str | None, float, float], ...] = ()
    experiment: F.Experiment = F.Experiment()
    units: dict[str, str] = field(default_factory=dict)
    descriptions: dict[str, str] = field(default_factory=dict)
    # p holds the parameters and constants first, then discrete variables, inputs and
    # the initial()/terminal() flags: how many of its entries are parameters
    n_parameters: int = 0
    # |nominal| of each state (spec 4.9.3; 1 where none is given): the integrators scale
    # the states by it, so that the absolute tolerance of state k is abstol * nominal[k]
    x_nominal: tuple[float, ...] = ()
