"""Plug compatibility (spec 7.3.2, 6.4): a redeclaration, a default class against its own
constrainedby, and an inner against its outer must offer every public element of the
constraint, with the same kind, variability, causality and flow/stream prefix.

Consumes class references and declarations; produces nothing but I311 errors (or the list
of problems, for the caller's message).
"""

from __future__ import annotations

from ..diagnostics import Note, Span
from ..errors import InstantiationError
from ..flat.builtins import BuiltinType, EnumerationType
from ..syntax import ast as A
from .scope import ClassElement, ClassRef, ComponentElement, LookupScope, lookup_class, resolve_type


def _component_signature(el: ComponentElement) -> tuple:
    tp = el.clause.type_prefix
    return (tp.variability, tp.causality, tp.connector)


def _interface(ref: ClassRef, g: LookupScope, depth: int = 0) -> dict[str, tuple]:
    rt = resolve_type(ref)
    if not isinstance(rt.base.definition, A.ClassDef):
        return {}
    inst = g.package_instance(rt.base)
    out: dict[str, tuple] = {}
    for el in inst.elements():
        if isinstance(el, ComponentElement) and not el.protected:
            try:
                tref = lookup_class(el.clause.type_name, el.env)
                trt = resolve_type(tref)
                base = trt.base.definition
                kind = base.base.value if isinstance(base, BuiltinType) else (
                    "enumeration" if isinstance(base, EnumerationType) else
                    "class " + trt.base.full_name)
            except Exception:  # noqa: BLE001 - an unresolvable type is reported elsewhere
                kind = "?"
            out[el.name] = ("component", kind, *_component_signature(el))
    return out


def _describe(sig: tuple) -> str:
    _, kind, var, caus, conn = sig
    words = [w.value for w in (conn, var, caus) if w.value]
    return " ".join([*words, kind.removeprefix("class ")])


def _compatible(have: tuple, want: tuple) -> bool:
    # two class-typed components are compared by their prefixes here, not recursively
    if have[1].startswith("class ") and want[1].startswith("class "):
        return have[2:] == want[2:]
    return have == want


def interface_problems(new_ref: ClassRef, cons_ref: ClassRef, g: LookupScope) -> list[str]:
    want = _interface(cons_ref, g)
    have = _interface(new_ref, g)
    problems = []
    for name, sig in want.items():
        if name not in have:
            problems.append(f"'{name}' ({_describe(sig)}) is missing")
        elif not _compatible(have[name], sig):
            problems.append(f"'{name}' is {_describe(have[name])} but must be {_describe(sig)}")
    return problems


def check_plug_compatible(new: ComponentElement, old: ComponentElement, g: LookupScope) -> None:
    cons = new.constraining
    cons_env = new.constraining_env or old.env
    try:
        cons_ref = lookup_class(cons.name, cons_env)
        new_ref = lookup_class(new.clause.type_name, new.env)
    except Exception:  # noqa: BLE001 - unknown names are reported when instantiating
        return
    _compare_interfaces(new_ref, cons_ref, g, new.decl.span, f"component '{new.name}'",
                        old.decl.span)


def check_class_plug_compatible(new: ClassElement, old: ClassElement, g: LookupScope,
                                 span: Span) -> None:
    cons_env = new.constraining_env or old.env
    try:
        cons_ref = lookup_class(new.constraining.name, cons_env) if new.constraining else old.ref()
        new_ref = new.ref()
    except Exception:  # noqa: BLE001
        return
    _compare_interfaces(new_ref, cons_ref, g, span, f"class '{new.name}'",
                        old.definition.name_span)


def _compare_interfaces(new_ref: ClassRef, cons_ref: ClassRef, g: LookupScope, span: Span,
                        what: str, decl_span: Span | None) -> None:
    if new_ref.is_builtin or cons_ref.is_builtin:
        nb, cb = resolve_type(new_ref).base, resolve_type(cons_ref).base
        if nb.full_name != cb.full_name and (nb.is_builtin or cb.is_builtin):
            raise InstantiationError(
                "I311", f"the redeclared {what} of type '{new_ref.full_name}' is not "
                        f"compatible with '{cons_ref.full_name}'", span)
        return
    problems = interface_problems(new_ref, cons_ref, g)
    if problems:
        new_name = resolve_type(new_ref).base.full_name
        cons_name = resolve_type(cons_ref).base.full_name
        raise InstantiationError(
            "I311", f"'{new_name}' cannot replace the {what}: it is not "
                    f"plug-compatible with '{cons_name}'", span,
            hint="; ".join(problems),
            notes=[Note("the constraint comes from this declaration", decl_span)]
            if decl_span else [],
        )
