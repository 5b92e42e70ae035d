"""The compile driver: FlatModel -> CompiledModel, as a list of phases.

alias elimination -> continuous system and incidence -> matching / balance diagnosis ->
Pantelides index reduction -> dummy-derivative state selection -> symbolic reassembly
(CasADi) -> CasADi functions. Each phase is a pure function of the previous result;
`CompileTrace` keeps them all for `pml dump --stage=...` and the notebook. The result, a
`CompiledModel` (`backend.model`), is built whole at the end, trace included.
"""

from __future__ import annotations

import gc
import time
from dataclasses import dataclass, field

import casadi as ca

from ..diagnostics import InternalError, Note
from ..errors import StructureError
from ..flat import ir as F
from ..flat.builtins import BUILTIN_ENUMS
from ..flat.sampling import expand_samples
from ..structure.algorithms import algorithms_as_equations
from ..structure.alias import AliasResult, eliminate_aliases
from ..structure.derivative_alias import eliminate_derivative_aliases
from ..structure.dummy_derivatives import select_states
from ..structure.errors import StateSelectionError, StructuralError
from ..structure.graph import (
    IndexReduction,
    Matching,
    StateSelect,
    StateSelection,
    lump_derivatives,
)
from ..structure.incidence import ContinuousSystem, build_system, state_priorities
from ..structure.matching import diagnose, match
from ..structure.pantelides import reduce_index
from ..structure.preferred import coupled_sizes, preferred_derivatives, with_derivatives
from .dae import DaeSystem
from .dynamic_states import StateSelector
from .model import CompiledModel, build_variant
from .parameters import evaluate_parameters
from .reassemble import reassemble


@dataclass(slots=True)
class CompileTrace:
    """Every intermediate result of one compile, and the time each phase took."""

    flat: F.FlatModel
    aliases: AliasResult | None = None
    system: ContinuousSystem | None = None
    matching: Matching | None = None
    reduction: IndexReduction | None = None
    selection: StateSelection | None = None
    dae: DaeSystem | None = None
    timings: dict[str, float] = field(default_factory=dict)


def compile_flat(flat: F.FlatModel, parameters: dict[str, float] | None = None) -> CompiledModel:
    """Compile a flat model for simulation (parameters stay inputs of the functions).

    The cyclic garbage collector is paused meanwhile, as `api.compile` pauses it around
    flattening and compiling: the phases build hundreds of thousands of acyclic objects,
    and its full scans of them were a third of the compile of the relative-state chain
    at N = 1000 (benchmarks/state_selection.py, 1.0 of 3.0 s CPU)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        return _compile_flat(flat, parameters)
    finally:
        if enabled:
            gc.enable()


def _compile_flat(flat: F.FlatModel, parameters: dict[str, float] | None) -> CompiledModel:
    flat = expand_samples(flat)  # sample(start, interval): a counter and a time relation
    tr = CompileTrace(flat)
    t = time.perf_counter()

    def lap(name):
        nonlocal t
        now = time.perf_counter()
        tr.timings[name] = now - t
        t = now

    values = evaluate_parameters(flat, parameters)
    lap("parameters")
    # algorithm sections first become equations, so that alias elimination never rewrites
    # the targets of their assignments (structure/algorithms.py)
    aliases = eliminate_aliases(algorithms_as_equations(flat))
    enums = _enum_values(flat, values)
    # derivative aliases v = der(x) for the v that stateSelect prefers as states
    preferred = {n for n, p in state_priorities(aliases.model, enums).items()
                 if p >= StateSelect.PREFER}
    tr.aliases = eliminate_derivative_aliases(aliases, preferred)
    lap("alias elimination")
    model = tr.aliases.model
    tr.system = build_system(model, state_priorities(model, enums), tr.aliases.derivatives)
    lap("incidence")
    _reduce(tr, flat, values, lap)
    al = tr.aliases
    tr.dae = reassemble(tr.system, tr.reduction, tr.selection, al.aliases, flat, values,
                        al.derivatives, al.derivative_equations)
    lap("reassembly")
    selector = _selector(tr)
    rebuild = _Rebuild(tr.system, tr.reduction, al.aliases, flat, values, al.derivatives,
                       al.derivative_equations)
    default = build_variant(tr.dae)
    lap("casadi functions")
    return CompiledModel(default=default, default_dummies=tuple(tr.selection.dummies),
                         parameters=dict(values), overrides=dict(parameters or {}), flat=flat,
                         selector=selector, builder=rebuild, trace=tr)


@dataclass(frozen=True, slots=True, eq=False, repr=False)
class _Rebuild:
    """The DAE for another choice of states (`CompiledModel.builder`): data, not a
    closure, so that a pickled model (a sweep's worker, the model cache) can still build
    the state selections it has not used yet."""

    system: object
    reduction: object
    aliases: object
    flat: F.FlatModel
    values: dict
    derivatives: dict
    derivative_equations: dict

    def __call__(self, selection):
        return reassemble(self.system, self.reduction, selection, self.aliases, self.flat,
                          self.values, self.derivatives, self.derivative_equations)


def _reduce(tr: CompileTrace, flat: F.FlatModel, values: dict[str, float], lap) -> None:
    """Index reduction and state selection into `tr`; their failures named (S504, S505),
    a structurally singular system with the user's equations as written (S501)."""
    try:
        spent: list[float] = [0.0]  # of it, in select_states
        tr.reduction, tr.matching, tr.selection = _reduce_preferring(tr.system, spent)
        lap("index reduction")
        tr.timings["index reduction"] -= spent[0]
        tr.timings["state selection"] = spent[0]
    except StateSelectionError as e:
        raise _named(e, tr.system, "S505", "the states cannot be selected") from None
    except StructuralError as e:
        # name the over- and under-determined parts in the user's equations, as written
        # (before alias elimination rewrote them)
        _check_structure(build_system(flat, state_priorities(flat, _enum_values(flat, values))))
        raise _named(e, tr.system, "S504", "index reduction failed") from None


# The largest part of the dummy-derivative levels (in equations) that a preferred
# derivative's extension may join: the run-time selection chooses in each part once after
# initialization, by dense pivoting (backend/dynamic_states.py), cubic in its size; a chain
# of 100 MSL masses on SpringDampers joins one part of 400 equations (1.9 s against 2 ms
# for the masses' own states), so such a chain keeps the masses' states.
_COUPLED_LIMIT = 64


def _reduce_preferring(system: ContinuousSystem, spent: list[float] | None = None):
    """Pantelides and the dummy derivatives, with each preferred derivative alias (v =
    der(x), stateSelect prefer or always, der(v) nowhere) given a derivative of its own
    (`structure.preferred`) so that it can be a state, as Dymola makes the standard
    library's relative velocities states; those that still end up no state, or whose
    extension joins a part of the levels larger than `_COUPLED_LIMIT`, lose it again
    and the reduction is repeated without them (at most once per such variable; in
    practice once). Failures of the reduction are those of the plain graph. `spent[0]`
    accumulates the time of the state selections."""
    spent = spent if spent is not None else [0.0]

    def select(red, m):
        t0 = time.perf_counter()
        try:
            return select_states(red, m)
        finally:
            spent[0] += time.perf_counter() - t0

    graph = system.graph
    tentative = preferred_derivatives(graph)
    while tentative:
        try:
            red, m = reduce_index(with_derivatives(graph, tentative))
            sel = select(red, m)
        except (StructuralError, InternalError):
            break  # the plain graph's reduction decides (and says what is wrong)
        states = set(sel.states)
        sizes = coupled_sizes(red.graph, sel.levels, tentative)
        kept = [v for v in tentative if v in states and sizes[v] <= _COUPLED_LIMIT]
        if kept == tentative:
            return red, m, sel
        tentative = kept
    red, m = reduce_index(graph)
    return red, m, select(red, m)


def _selector(tr: CompileTrace) -> StateSelector | None:
    """The run-time state selection, where some level has a choice of dummies."""
    if not any(len(lv.candidates) > len(lv.dummies) for lv in tr.selection.levels):
        return None
    d = tr.dae
    selector = StateSelector(tr.reduction.graph, tr.selection, d.residual,
                             ca.vertsplit(d.graph_syms),
                             d.p_sym, d.c_sym, d.t, d.n_parameters)
    return selector if selector.switchable else None


def _enum_values(flat: F.FlatModel, values: dict[str, float]) -> dict[str, object]:
    """Parameter values with enumerations as literals (for stateSelect parameters)."""
    out: dict[str, object] = {}
    for v in flat.variables:
        if v.type is F.BaseType.ENUMERATION and v.name in values and v.enum_type in BUILTIN_ENUMS:
            lits = BUILTIN_ENUMS[v.enum_type].literals
            i = int(values[v.name])
            if 1 <= i <= len(lits):
                out[v.name] = F.EnumLit(v.enum_type, lits[i - 1], i)
    return out


def _check_structure(system: ContinuousSystem) -> None:
    """A structurally singular system is reported with the user's names (S501)."""
    # a variable and its derivatives are one unknown for this check
    lumped = lump_derivatives(system.graph)
    g, allowed = lumped.graph, lumped.allowed
    m = match(g, allowed_vars=allowed)
    unmatched_eqs = [i for i, v in enumerate(m.var_of_eq) if v is None]
    unmatched_vars = [j for j in allowed if m.eq_of_var[j] is None]
    if not unmatched_eqs and not unmatched_vars:
        return
    over, under = diagnose(g, m, allowed_vars=allowed)
    notes = []
    if over.vars:
        names = ", ".join(f"'{system.var_name(j)}'" for j in over.vars[:8])
        notes.append(Note(f"over-determined: the equations below all determine {names}", None))
    for i in (over.eqs or unmatched_eqs)[:8]:
        eq = system.equations[i]
        notes.append(Note(f"over-determined: {eq.text}", eq.span))
    for j in (under.vars or unmatched_vars)[:8]:
        notes.append(Note(f"under-determined: nothing determines '{system.var_name(j)}'", None))
    if unmatched_eqs and not unmatched_vars:
        msg = "too many equations: the model is structurally singular"
    elif unmatched_vars and not unmatched_eqs:
        msg = "too few equations: the model is structurally singular"
    else:
        msg = "the model is structurally singular: some equations determine the same " \
              "variables while others are determined by none"
    raise StructureError(
        "S501", msg, system.equations[unmatched_eqs[0]].span if unmatched_eqs else None,
        hint=_singular_hint(system, over.eqs or unmatched_eqs), notes=notes)


def _singular_hint(system: ContinuousSystem, eqs) -> str:
    """What to do about an S501 whose over-determined part is the equations `eqs`."""
    # the usual cause for a newcomer: a component model simulated on its own, whose
    # unconnected connectors get zero flows (spec 9.2)
    loose = sorted({system.equations[i].origin.connector for i in eqs
                    if system.equations[i].origin.kind is F.OriginKind.UNCONNECTED_FLOW})
    if loose:
        return (f"the connectors {', '.join(repr(c) for c in loose[:6])} are not connected, so "
                f"their flow variables are zero; a component model is simulated inside a model "
                f"that connects it (or connect them to sources and a fixed support)")
    return ("the equations named 'over-determined' constrain variables that other equations "
            "already determine; the 'under-determined' variables need an equation")


def _named(e: StructuralError, system: ContinuousSystem, code: str, what: str) -> StructureError:
    """The index-level error `e` as a user diagnostic: its summary, and its equations and
    variables by name."""
    notes = []
    for i in e.eqs[:8]:
        if i < len(system.equations):
            eq = system.equations[i]
            notes.append(Note(f"equation: {eq.text}", eq.span))
    for j in e.vars[:8]:
        if j < system.graph.n_vars:
            notes.append(Note(f"variable: {system.var_name(j)}", None))
    return StructureError(code, f"{what}: {e.summary()}", None, notes=notes)
