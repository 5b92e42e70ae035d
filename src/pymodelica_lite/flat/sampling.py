"""`sample(start, interval)` (spec 3.7.5) as a counter and a time relation.

sample(s, i) is true at the instants s + k*i (k = 0, 1, ...) and false between them and
during initialization. Each distinct call becomes a hidden discrete Integer `$sample<k>`,
the index of the next tick, with

    sample(s, i)  ->  time >= s + $sample<k>*i and not initial()
    when time >= s + $sample<k>*i and not initial() then $sample<k> = pre($sample<k>) + 1;
    initial equation $sample<k> = (the ticks before the start time)

so that the relation rises at each tick (a time event: its indicator depends on time and
parameters only, and the run computes its instant without integrating, backend.events),
the when-clauses that wait for it act, and the counter's own clause moves the tick on, so
that the relation is false again when the event iteration ends. A tick at the start time
itself acts right after initialization, as in Dymola and OpenModelica.
"""

from __future__ import annotations

from dataclasses import replace

from ..diagnostics import Span
from . import ir as F
from .printer import expr as _text
from .rewrite import Rewriter

__all__ = ["expand_samples", "SAMPLE_PREFIX"]

SAMPLE_PREFIX = "$sample"

# a tick within this fraction of the interval of the start time counts as at the start
_AT_START = 1e-9


class _Samples(Rewriter):
    def __init__(self) -> None:
        self.calls: dict[tuple[F.Expr, F.Expr], str] = {}
        self.spans: dict[str, Span | None] = {}
        self.span = None

    def leaf(self, e: F.Expr) -> F.Expr | None:
        if isinstance(e, F.Call) and e.func == "sample" and len(e.args) == 2:
            s, i = self.expr(e.args[0]), self.expr(e.args[1])
            name = self.calls.get((s, i))
            if name is None:
                name = self.calls[(s, i)] = f"{SAMPLE_PREFIX}{len(self.calls) + 1}"
                self.spans[name] = self.span
            return _tick(s, i, name)
        return None


def _tick(s: F.Expr, i: F.Expr, name: str) -> F.Expr:
    due = F.Binary(">=", F.TIME, F.Binary("+", s, F.Binary("*", F.Var(name), i)))
    return F.Binary("and", due, F.Unary("not", F.Call("initial", ())))


class _Probe(Rewriter):
    """Finds whether a model calls sample() at all, without rebuilding anything."""

    def __init__(self) -> None:
        self.found = False

    def leaf(self, e: F.Expr) -> F.Expr:
        stack = [e]
        while stack and not self.found:
            x = stack.pop()
            self.found = isinstance(x, F.Call) and x.func == "sample"
            stack.extend(F.subexpressions(x))
        return e


def _has_sample(flat: F.FlatModel) -> bool:
    probe = _Probe()
    for eq in flat.equations:
        probe.equation(eq)
    for alg in flat.algorithms:
        probe.algorithm(alg)
    return probe.found


def expand_samples(flat: F.FlatModel) -> F.FlatModel:
    """`flat` with every sample(start, interval) of its equations and algorithms replaced
    as the module docstring says (the same model when it has none)."""
    if not _has_sample(flat):
        return flat
    rw = _Samples()
    equations = []
    for eq in flat.equations:
        rw.span = eq.span
        equations.append(rw.equation(eq))
    algorithms = []
    for alg in flat.algorithms:
        rw.span = alg.span
        algorithms.append(rw.algorithm(alg))
    variables, whens, initials = list(flat.variables), [], []
    origin = F.EquationOrigin(F.OriginKind.DECLARED, "sample()")
    for (s, i), name in rw.calls.items():
        span = rw.spans[name] or flat.span
        variables.append(F.FlatVar(name, F.BaseType.INTEGER, F.Variability.DISCRETE, span,
                                   attributes=(("start", F.Lit(0)),),
                                   description=f"the next tick of sample({_text(s)}, "
                                               f"{_text(i)})",
                                   protected=True))
        n = F.Var(name)
        whens.append(F.FlatWhenEquation(
            ((_tick(s, i, name), (F.FlatEquation(
                n, F.Binary("+", F.Call("pre", (n,)), F.Lit(1)), origin, span),)),),
            origin, span))
        # the ticks strictly before the start time: ceil((time - s)/i), less a rounding
        # margin, and 0 before the first tick
        ticks = F.Unary("-", F.Call("integer", (F.Unary("-", F.Binary(
            "-", F.Binary("/", F.Binary("-", F.TIME, s), i), F.Lit(_AT_START))),)))
        initials.append(F.FlatEquation(
            n, F.IfExp(F.Binary("<=", F.TIME, s), F.Lit(0), ticks), origin, span))
    return replace(flat, variables=tuple(variables), equations=(*equations, *whens),
                   algorithms=tuple(algorithms),
                   initial_equations=(*flat.initial_equations, *initials))

