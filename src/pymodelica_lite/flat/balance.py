"""The balance check of a flat model (spec 4.8): as many equations as unknowns. F410.

Consumes a `FlatModel`; raises `BalanceError` naming the model, both counts, the unknowns
that appear in no equation and the equations that mention no unknown. Unknowns are the
continuous and discrete variables that are not top-level inputs. An if-equation counts as
one of its branches, a when-equation as the equations of its first branch, an algorithm
section as the variables it assigns, assert/terminate/reinit as none.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..diagnostics import Note
from ..errors import BalanceError
from . import ir as F
from .printer import expr


@dataclass(frozen=True, slots=True)
class BalanceReport:
    unknowns: int
    equations: int


def _vars_of(e, out: set[str]) -> None:
    out |= F.variable_names(e)


def equation_variables(eq, out: set[str]) -> None:
    """The names of the variables in a flat equation (of any kind), into `out`."""
    _equation_vars(eq, out)


def _equation_vars(eq, out: set[str]) -> None:
    match eq:
        case F.FlatEquation(lhs=l, rhs=r):
            _vars_of(l, out)
            _vars_of(r, out)
        case F.FlatCallEquation(call=c):
            _vars_of(c, out)
        case F.FlatIfEquation(branches=bs, else_body=eb):
            for c, body in bs:
                _vars_of(c, out)
                for e in body:
                    _equation_vars(e, out)
            for e in eb:
                _equation_vars(e, out)
        case F.FlatWhenEquation(branches=bs):
            for c, body in bs:
                _vars_of(c, out)
                for e in body:
                    _equation_vars(e, out)


def count_equations(eqs) -> int:
    n = 0
    for e in eqs:
        match e:
            case F.FlatEquation():
                n += 1
            case F.FlatIfEquation(branches=bs, else_body=eb):
                n += count_equations(bs[0][1]) if bs else count_equations(eb)
            case F.FlatWhenEquation(branches=bs):
                n += count_equations(bs[0][1]) if bs else 0
    return n


def assigned_names(stmts, out: set[str]) -> None:
    """Add to `out` the names that the statements `stmts` assign, at any depth."""
    for s in stmts:
        match s:
            case F.FlatAssign(target=F.Var(name=n)):
                out.add(n)
            case F.FlatIfStatement(branches=bs, else_body=eb):
                for _, body in bs:
                    assigned_names(body, out)
                assigned_names(eb, out)
            case F.FlatForStatement(body=body) | F.FlatWhileStatement(body=body):
                assigned_names(body, out)
            case F.FlatWhenStatement(branches=bs):
                for _, body in bs:
                    assigned_names(body, out)


def unknowns(model: F.FlatModel) -> list[F.FlatVar]:
    return [v for v in model.variables
            if v.variability in (F.Variability.CONTINUOUS, F.Variability.DISCRETE)
            and v.causality is not F.Causality.INPUT]


def check_balance(model: F.FlatModel, diagnose=None) -> BalanceReport:
    """Raise `BalanceError` unless the model has as many equations as unknowns.
    `diagnose(model)`, when given, returns extra notes naming the over- or under-determined
    variables (a structural analysis the caller runs; this module stays before it)."""
    unk = unknowns(model)
    n_eq = count_equations(model.equations)
    used: set[str] = set()
    for eq in model.equations:
        _equation_vars(eq, used)
    for alg in model.algorithms:
        assigned: set[str] = set()
        assigned_names(alg.statements, assigned)
        n_eq += len(assigned)
        used |= assigned
    if n_eq == len(unk):
        return BalanceReport(len(unk), n_eq)
    names = {v.name for v in unk}
    unused = [v for v in unk if v.name not in used]
    no_unknown = []
    for eq in model.equations:
        if isinstance(eq, F.FlatEquation):
            vs: set[str] = set()
            _equation_vars(eq, vs)
            if not vs & names:
                no_unknown.append(eq)
    more = "more" if n_eq > len(unk) else "fewer"
    msg = (f"the model '{model.name}' is not balanced: it has {n_eq} equation"
           f"{'s' if n_eq != 1 else ''} and {len(unk)} unknown{'s' if len(unk) != 1 else ''} "
           f"({abs(n_eq - len(unk))} {more} equation{'s' if abs(n_eq - len(unk)) != 1 else ''} "
           f"than unknowns)")
    notes = [Note(f"'{v.name}' appears in no equation", v.span) for v in unused[:10]]
    notes += [Note(f"this equation mentions no unknown: {expr(e.lhs)} = {expr(e.rhs)}", e.span)
              for e in no_unknown[:10]]
    if model.unbound_inputs and n_eq < len(unk):
        name, owner, span = model.unbound_inputs[0]
        short = name[len(owner) + 1:] if owner and name.startswith(owner + ".") else name
        hint = (f"give the input '{name}' a value: a binding such as "
                f"'{owner.rsplit('.', 1)[-1]}({short} = ...)', or a connection")
        notes = [Note(f"'{n}' is an input of the component '{o}' with neither a binding nor a "
                      f"connection", sp) for n, o, sp in model.unbound_inputs[:10]] + notes
    elif unused and n_eq < len(unk):
        hint = "add equations for " + ", ".join(f"'{v.name}'" for v in unused[:10]) + \
               (" (or declare them parameters with a value)" if unused else "")
    elif n_eq > len(unk):
        hint = ("remove the extra equations, or check for a variable that should be unknown "
                "but is a parameter")
    else:
        hint = "every unknown needs exactly one equation"
    if diagnose is not None and not unused and not model.unbound_inputs:
        extra, extra_hint = diagnose(model)
        notes = notes + extra
        hint = extra_hint or hint
    raise BalanceError("F410", msg, model.span, hint=hint, notes=notes)
