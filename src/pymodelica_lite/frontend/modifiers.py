"""Modifications as values: build them from the syntax, merge them (outer wins), split
them over arrays, and enforce `final` (spec 7.2). I3xx diagnostics.

Consumes `syntax.ast` modifications and the environment they are written in; produces
`Mod` trees. A `Mod` is what one element receives: an optional binding (with the
environment in which its names are resolved — the scope of the modifier's author, not of
the modified element), sub-modifications by element name, `each`/`final` flags and an
optional redeclaration.

Precedence (spec 7.2.4): a modification written further out wins over one further in:
component modifier > extends modifier > the element's own declaration > the modifiers of
its type's short class definitions.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from ..diagnostics import Note, Span
from ..errors import InstantiationError
from ..syntax import ast as A


@dataclass(frozen=True, slots=True)
class Binding:
    """`= expr` of a modification, with the environment its names resolve in."""

    expr: A.Expr
    env: Any  # scope.Env (typed loosely to keep this module free of the scope module)
    span: Span
    each: bool = False
    index: tuple[int, ...] = ()  # the element of an array binding this one stands for


@dataclass(frozen=True, slots=True)
class Redeclaration:
    """`redeclare [replaceable] <element> [constrainedby ...]` carried by a modification."""

    element: A.ComponentClause | A.ClassDef
    env: Any
    span: Span
    replaceable: bool = False
    constraining: A.ConstrainingClause | None = None


@dataclass(frozen=True, slots=True)
class Mod:
    """The modification an element receives (possibly empty)."""

    binding: Binding | None = None
    subs: tuple[tuple[str, Mod], ...] = ()
    each: bool = False
    final: bool = False
    redeclare: Redeclaration | None = None
    span: Span | None = None
    is_break: bool = False

    def sub(self, name: str) -> Mod | None:
        for n, m in self.subs:
            if n == name:
                return m
        return None

    def without(self, *names: str) -> Mod:
        return replace(self, subs=tuple((n, m) for n, m in self.subs if n not in names))

    @property
    def is_empty(self) -> bool:
        return self.binding is None and not self.subs and self.redeclare is None

    def names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.subs)


EMPTY = Mod()


# ---------------------------------------------------------------------------------------
# From syntax


MAX_NESTING = 1000  # levels of modification in modification, as for expressions (lower.py)


def from_class_modification(cm: A.ClassModification | None, env, *, final: bool = False,
                            each: bool = False, depth: int = 0) -> Mod:
    """The Mod of `( ... )`; `final`/`each` apply to every argument (element prefixes).
    `depth` counts the enclosing modifications: deeper than MAX_NESTING is refused (the
    later walks of a Mod recurse)."""
    if cm is None or not cm.arguments:
        return EMPTY
    if depth > MAX_NESTING:
        raise InstantiationError("I307", f"this modification is nested more than {MAX_NESTING} "
                                         "levels deep, more than pml handles", cm.span)
    subs: list[tuple[str, Mod]] = []
    for arg in cm.arguments:
        name, mod = _argument(arg, env, depth)
        mod = replace(mod, final=mod.final or final, each=mod.each or each)
        _add_sub(subs, name, mod)
    return Mod(subs=tuple(subs), span=cm.span)


def from_modification(m: A.Modification | None, env, *, final: bool = False,
                      each: bool = False, span: Span | None = None, depth: int = 0) -> Mod:
    """The Mod of a declaration's `(...) = expr` (`depth` as in from_class_modification)."""
    if m is None:
        return Mod(final=final, each=each, span=span) if final else EMPTY
    inner = from_class_modification(m.class_modification, env, depth=depth + 1)
    binding = None
    if m.binding is not None:
        binding = Binding(m.binding, env, m.binding.span, each)
    return Mod(binding=binding, subs=inner.subs, final=final, each=each, span=m.span,
               is_break=m.is_break)


def _argument(arg, env, depth: int) -> tuple[str, Mod]:
    match arg:
        case A.ElementModification(name=name, modification=m, each=each, final=final):
            mod = from_modification(m, env, final=final, each=each, span=arg.span, depth=depth)
            mod = replace(mod, span=arg.span)
            # `a.b.c = 1` is `a(b(c = 1))`
            for part in reversed(name.parts[1:]):
                mod = Mod(subs=((part, mod),), span=arg.span)
            return name.parts[0], mod
        case A.ElementRedeclaration(element=el, each=each, final=final):
            if isinstance(el, A.ComponentClause):
                target = el.components[0].name
            else:
                target = el.name
            red = Redeclaration(element=el, env=env, span=arg.span, replaceable=arg.replaceable,
                                constraining=arg.constraining)
            return target, Mod(redeclare=red, each=each, final=final, span=arg.span)
    raise AssertionError(f"unknown modification argument {arg!r}")


def _add_sub(subs: list[tuple[str, Mod]], name: str, mod: Mod) -> None:
    for i, (n, existing) in enumerate(subs):
        if n == name:
            # `x(start = 1), x(fixed = true)` is fine when the parts do not overlap
            subs[i] = (n, _combine_same_level(existing, mod, name))
            return
    subs.append((name, mod))


def _combine_same_level(a: Mod, b: Mod, name: str) -> Mod:
    if (a.binding is not None and b.binding is not None) or (a.redeclare and b.redeclare):
        raise InstantiationError(
            "I302", f"'{name}' is modified twice in the same modification", b.span,
            hint="give each element one modification", notes=[Note("first modified here", a.span)],
        )
    subs = list(a.subs)
    for n, m in b.subs:
        _add_sub(subs, f"{n}", m)
    return Mod(binding=a.binding or b.binding, subs=tuple(subs), each=a.each or b.each,
               final=a.final or b.final, redeclare=a.redeclare or b.redeclare, span=a.span)


# ---------------------------------------------------------------------------------------
# Merging


def merge(outer: Mod | None, inner: Mod | None, name: str = "") -> Mod:
    """`outer` applied on top of `inner` (outer wins). Raises I301 when `outer` changes
    something `inner` declared `final`."""
    if outer is None or outer.is_empty and not outer.final:
        return inner if inner is not None else EMPTY
    if inner is None or inner.is_empty and not inner.final:
        return outer
    if inner.final and (outer.binding is not None or outer.redeclare is not None):
        _final_error(name, outer, inner)
    if outer.redeclare is not None and inner.redeclare is not None \
            and not _keeps_replaceable(inner.redeclare):
        _no_longer_replaceable(name, outer.redeclare, inner.redeclare)
    subs: list[tuple[str, Mod]] = []
    for n, im in inner.subs:
        om = outer.sub(n)
        if om is not None and inner.final and not om.is_empty:
            _final_error(f"{name}.{n}" if name else n, om, inner)
        subs.append((n, merge(om, im, f"{name}.{n}" if name else n)))
    inner_names = set(inner.names())
    for n, om in outer.subs:
        if n not in inner_names:
            if inner.final:
                _final_error(f"{name}.{n}" if name else n, om, inner)
            subs.append((n, om))
    binding = outer.binding if outer.binding is not None else inner.binding
    return Mod(
        binding=binding, subs=tuple(subs),
        each=outer.each if outer.binding is not None else inner.each,
        final=outer.final or inner.final,
        redeclare=outer.redeclare if outer.redeclare is not None else inner.redeclare,
        span=outer.span if outer.binding is not None or outer.redeclare else inner.span,
        is_break=outer.is_break if outer.binding is not None else inner.is_break,
    )


def _keeps_replaceable(red: Redeclaration) -> bool:
    el = red.element
    return red.replaceable or el.prefixes.replaceable


def _no_longer_replaceable(name: str, outer: Redeclaration, inner: Redeclaration) -> None:
    el = inner.element
    where = getattr(inner.env, "instance", None)
    owner = where.full_name if where is not None else "the enclosing class"
    if isinstance(el, A.ComponentClause):
        decl_span = el.components[0].span
        again = f"redeclare replaceable {el.type_name} {el.components[0].name}"
    else:
        decl_span = el.name_span
        again = f"redeclare replaceable {el.restriction.value} {el.name} = ..."
    raise InstantiationError(
        "I310", f"'{name}' is not replaceable and cannot be redeclared", outer.span,
        hint=f"the redeclaration in '{owner}' is not replaceable; write '{again}' there to "
             f"allow further redeclarations",
        notes=[Note("redeclared without 'replaceable' here", decl_span)])


def _final_error(name: str, outer: Mod, inner: Mod) -> None:
    shown = name or "this element"
    raise InstantiationError(
        "I301", f"'{shown}' is final and cannot be modified", outer.span,
        hint="remove this modification, or remove 'final' where the value is set",
        notes=[Note("declared final here", inner.span)] if inner.span else [],
    )


def mark_final(mod: Mod) -> Mod:
    """The whole modification final (the `final` element prefix)."""
    return replace(mod, final=True, subs=tuple((n, mark_final(m)) for n, m in mod.subs))


def split_mod(mod: Mod, index: tuple[int, ...]) -> Mod:
    """The modification of one element of an array of components (spec 7.2.5): parts
    marked `each` apply unchanged, the others take their element of the array value."""
    if not index or mod.each:
        return mod
    b = mod.binding
    if b is not None and not b.each:
        b = replace(b, index=b.index + index)
    subs = tuple((n, split_mod(m, index)) for n, m in mod.subs)
    return replace(mod, binding=b, subs=subs)
