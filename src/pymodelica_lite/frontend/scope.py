"""Scopes and name lookup (spec 5.3): environments, class references, element tables.

Consumes the library (`frontend.library`) and class definitions; produces the answers of
lookup: `ClassRef` (a class with the environment it was declared in and the modification
it carries), `ComponentElement` (a declared component with its merged modification) and
`ResolvedType` (a class reference with its short-class chain followed).

An `Env` is where a piece of code is looked up: the class *instance* whose element table
(local and inherited elements, after redeclarations) answers first-part names, the class
*definition* the code is written in (its imports, `encapsulated`), and the enclosing
environment of that definition. Code inherited from a base class therefore sees the
derived instance's elements (so redeclarations apply) but the base class's own imports
and enclosing packages (spec 5.6: inherited contents keep their lexical scope).

Lookup of a name `A.B.C` (spec 5.3): `A` in iterators, then the instance elements, then
the code's imports (qualified and renaming before unqualified), then the enclosing
environments (stopping at an encapsulated class), then the library's top level and the
predefined classes; `B` and `C` among the elements of what `A` is. L2xx diagnostics.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from ..diagnostics import Note, Span
from ..errors import InstantiationError, LoadError, LookupError_
from ..flat.builtins import BUILTIN_ENUMS, BUILTIN_TYPES, BUILTINS, BuiltinType, EnumerationType
from ..syntax import ast as A
from .modifiers import EMPTY, Mod, from_class_modification, merge

if TYPE_CHECKING:
    from .instance import ClassInstance
    from .library import Library


# ---------------------------------------------------------------------------------------
# Class references and element tables


ClassDefinition = A.ClassDef | BuiltinType | EnumerationType


@dataclass(frozen=True, slots=True)
class ClassRef:
    """A class as found by lookup: its definition, the environment it was declared in
    (its enclosing scope), its full name and the modification it carries (from a
    redeclaration or a constraining clause)."""

    definition: ClassDefinition
    env: Env | LookupScope
    full_name: str
    mod: Mod = EMPTY
    # modifications a redeclaration inherits from the declaration it replaces (spec 7.3.2):
    # applied below the class's own modifications
    inner_mod: Mod = EMPTY

    @property
    def is_builtin(self) -> bool:
        return isinstance(self.definition, (BuiltinType, EnumerationType))

    @property
    def restriction(self) -> A.Restriction:
        d = self.definition
        if isinstance(d, A.ClassDef):
            return d.restriction
        return A.Restriction.TYPE

    @property
    def span(self) -> Span | None:
        return self.definition.name_span if isinstance(self.definition, A.ClassDef) else None


@dataclass(slots=True)
class ClassElement:
    """A class defined inside a class (or a package), as an element of its table."""

    name: str
    load: Callable[[], A.ClassDef]  # lazy for library classes in their own files
    env: Env  # the environment of the enclosing class's code
    full_name: str
    mod: Mod = EMPTY
    replaceable: bool = False
    final: bool = False
    constraining: A.ConstrainingClause | None = None
    constraining_env: Env | None = None
    protected: bool = False
    redeclared: bool = False
    _definition: A.ClassDef | None = None
    inner_mod: Mod = EMPTY

    @property
    def definition(self) -> A.ClassDef:
        if self._definition is None:
            self._definition = self.load()
        return self._definition

    def ref(self) -> ClassRef:
        return ClassRef(self.definition, self.env, self.full_name, self.mod, self.inner_mod)


@dataclass(slots=True)
class ComponentElement:
    """A declared component (one name of a component clause) in an element table."""

    name: str
    clause: A.ComponentClause
    decl: A.ComponentDecl
    env: Env  # where its type name, dimensions, condition and own modification resolve
    mod: Mod  # merged: outer modifications over the declaration's own
    protected: bool = False
    redeclared: bool = False
    constraining: A.ConstrainingClause | None = None  # the constraint for plug compatibility
    constraining_env: Env | None = None
    original: ComponentElement | None = None  # the element a redeclaration replaced

    @property
    def span(self) -> Span:
        return self.decl.span

    @property
    def prefixes(self) -> A.ElementPrefixes:
        return self.clause.prefixes

    def condition(self) -> tuple[A.Expr, Env] | None:
        """The condition of a conditional component and the scope it is evaluated in; a
        redeclaration (which cannot have one) keeps the condition of the element it
        replaces, in that element's scope (spec 7.3)."""
        if self.decl.condition is not None:
            return self.decl.condition, self.env
        return self.original.condition() if self.original is not None else None

    def subscripts(self) -> list[tuple[A.Subscript, Env]]:
        """The array dimensions with the scope each is evaluated in: the declaration's own
        (type subscripts first), or, for a redeclaration without any, those of the
        original declaration in its scope (spec 7.3: array dimensions are inherited)."""
        own = [*self.clause.type_subscripts, *self.decl.subscripts]
        if not own and self.original is not None:
            return self.original.subscripts()
        return [(s, self.env) for s in own]


Element = ClassElement | ComponentElement


# ---------------------------------------------------------------------------------------
# Environments


@dataclass(slots=True, eq=False)
class Env:
    """Where names of one piece of code are looked up (see the module docstring)."""

    instance: ClassInstance
    code: A.ClassDef
    parent: Env | LookupScope
    iterators: dict[str, object] = field(default_factory=dict)

    @property
    def scope(self) -> LookupScope:
        p = self.parent
        while isinstance(p, Env):
            p = p.parent
        return p

    def with_iterator(self, name: str, value: object) -> Env:
        its = dict(self.iterators)
        its[name] = value
        return Env(self.instance, self.code, self.parent, its)

    def describe(self) -> str:
        return self.instance.full_name


class Packages(Protocol):
    """Where lookup gets the element table of a class used as a namespace (a package, or
    any class whose members are named): the instance layer, passed in."""

    def package(self, ref: ClassRef, span: Span | None = None) -> Any:
        """The unmodified instance of `ref` (a `frontend.instance.ClassInstance`); `span`
        is where it is needed."""


class LookupScope:
    """The top of every lookup chain: the library's top-level classes and the predefined
    classes, with the memos of lookup. Element tables of classes used as namespaces come
    from `packages`, which the instance layer provides."""

    def __init__(self, library: Library, packages: Packages | None = None) -> None:
        self.library = library
        self.packages = packages
        # import clauses by id(class definition), holding the definition (see _imports)
        self.imports: dict[int, tuple[A.ClassDef, tuple[A.ImportClause, ...]]] = {}
        # lookup_first in enclosing scopes by (id(env), name), holding the env
        self.enclosing_lookups: dict[tuple[int, str], tuple[Env, Found | None]] = {}
        self.expanding = 0  # instances whose element tables are being built

    def lookup(self, name: str) -> ClassRef | None:
        if name in BUILTIN_TYPES:
            return ClassRef(BUILTIN_TYPES[name], self, name)
        if name in BUILTIN_ENUMS:
            return ClassRef(BUILTIN_ENUMS[name], self, name)
        lc = self.library.lookup((name,))
        if lc is None:
            return None
        return ClassRef(lc.definition, self, name)

    def top_names(self) -> list[str]:
        return [*self.library.top_level_names(), *BUILTIN_TYPES, *BUILTIN_ENUMS]

    def package_instance(self, ref: ClassRef, span: Span | None = None):
        """The (unmodified) instance of a package or other class used as a namespace."""
        return self.packages.package(ref, span)

    def library_children(self, full_name: str) -> list[tuple[str, Callable[[], A.ClassDef]]]:
        """Classes of a directory package that live in their own files (lazily loaded)."""
        lc = self.library.lookup(tuple(full_name.split(".")))
        if lc is None or lc.directory is None:
            return []
        nested = {e.name for e in _long_elements(lc.definition) if isinstance(e, A.ClassDef)}
        out = []
        for n in self.library.children(lc):
            if n in nested:
                continue
            parts = (*lc.full_name, n)
            out.append((n, _loader(self.library, parts)))
        return out


def _loader(library: Library, parts: tuple[str, ...]) -> Callable[[], A.ClassDef]:
    def load() -> A.ClassDef:
        found = library.lookup(parts)
        if found is None:
            raise LoadError("L202", f"class '{'.'.join(parts)}' not found", None)
        return found.definition

    return load


def _long_elements(cd: A.ClassDef) -> tuple[A.Element, ...]:
    spec = cd.specifier
    return spec.elements if isinstance(spec, A.LongClassSpecifier) else ()


# ---------------------------------------------------------------------------------------
# Lookup


@dataclass(frozen=True, slots=True)
class Found:
    """The first part of a name, resolved: a class, a component of an instance, or an
    iterator value."""

    cls: ClassRef | None = None
    component: ComponentElement | None = None
    instance: ClassInstance | None = None  # the instance the component belongs to
    iterator: object = None
    is_iterator: bool = False


def lookup_first(name: str, env: Env | LookupScope, *, skip_instance: bool = False,
                 span: Span | None = None) -> Found | None:
    """Resolve the first part of a name (spec 5.3.1). `skip_instance` looks only at the
    code's own local classes (for the names in extends clauses, spec 7.1.4)."""
    while isinstance(env, Env):
        if name in env.iterators:
            return Found(iterator=env.iterators[name], is_iterator=True)
        if skip_instance:
            local = _local_class(env, name)
            if local is not None:
                return Found(cls=local)
        else:
            el = env.instance.visible_element(name, env.code)
            if isinstance(el, ComponentElement):
                return Found(component=el, instance=env.instance)
            if isinstance(el, ClassElement):
                return Found(cls=el.ref())
        imported = _lookup_import(name, env, span)
        if imported is not None:
            return imported
        if env.code.encapsulated:
            g = env.scope
            builtin = g.lookup(name) if name in BUILTIN_TYPES or name in BUILTIN_ENUMS else None
            return Found(cls=builtin) if builtin else None
        env = env.parent
        skip_instance = False
        if isinstance(env, Env):
            # from here on the answer depends only on (enclosing env, name): the same for
            # every instance of a class, so remembered (every element of an array of
            # components looks up the same type names in the same enclosing scopes). Only
            # answers found while no instance is being expanded are kept: an element table
            # still being filled (a plug-compatibility check, a local base class) may not
            # hold the name yet, and its answer must not outlive the expansion.
            g = env.scope
            key = (id(env), name)
            hit = g.enclosing_lookups.get(key)
            if hit is None or hit[0] is not env:
                found = lookup_first(name, env, span=span)
                if g.expanding:
                    return found
                hit = (env, found)
                g.enclosing_lookups[key] = hit
            return hit[1]
    ref = env.lookup(name)
    return Found(cls=ref) if ref is not None else None


def _local_class(env: Env, name: str) -> ClassRef | None:
    el = env.instance.element(name)
    if isinstance(el, ClassElement) and el.env is env:
        return el.ref()
    for e in _long_elements(env.code):
        if isinstance(e, A.ClassDef) and e.name == name:
            return ClassRef(e, env, f"{env.instance.full_name}.{name}")
    return None


def _imports(code: A.ClassDef, g: LookupScope) -> tuple[A.ImportClause, ...]:
    """The import clauses of a class definition (not inherited, spec 13.2.1), remembered
    per definition: every name looked up in its code passes here."""
    hit = g.imports.get(id(code))
    if hit is None or hit[0] is not code:
        hit = (code, tuple(e for e in _long_elements(code) if isinstance(e, A.ImportClause)))
        g.imports[id(code)] = hit
    return hit[1]


def _lookup_import(name: str, env: Env, span: Span | None = None) -> Found | None:
    g = env.scope
    imports = _imports(env.code, g)
    if not imports:
        return None
    # qualified and renaming imports first, then unqualified ones (spec 13.2.1)
    for imp in imports:
        if imp.kind is A.ImportKind.RENAMING and imp.alias == name:
            return Found(cls=resolve_global(imp.name.parts, g, imp.name.span))
        if imp.kind is A.ImportKind.QUALIFIED and imp.name.parts[-1] == name:
            return _import_target(imp.name.parts, g, imp.name.span)
        if imp.kind is A.ImportKind.MULTIPLE and name in imp.names:
            return _import_target((*imp.name.parts, name), g, imp.span)
    hits: list[tuple[A.ImportClause, ClassRef, Found]] = []
    for imp in imports:
        if imp.kind is A.ImportKind.UNQUALIFIED:
            pkg = resolve_global(imp.name.parts, g, imp.name.span)
            inst = g.package_instance(pkg)
            el = inst.element(name)
            if isinstance(el, ClassElement):
                hits.append((imp, pkg, Found(cls=el.ref())))
            elif isinstance(el, ComponentElement):
                hits.append((imp, pkg, Found(component=el, instance=inst)))
    if len(hits) > 1:
        (i1, p1, _), (i2, p2, _) = hits[0], hits[1]
        raise LookupError_(
            "L210", f"'{name}' is ambiguous: it is found through two unqualified imports", span,
            hint=f"import it by name (import {p1.full_name}.{name}) or write the full name",
            notes=[Note(f"found in '{p1.full_name}' through this import", i1.name.span),
                   Note(f"and in '{p2.full_name}' through this import", i2.name.span)])
    return hits[0][2] if hits else None


def _import_target(parts: tuple[str, ...], g: LookupScope, span: Span) -> Found:
    """An imported name may denote a class or a (constant) component of a package."""
    pkg = resolve_global(parts[:-1], g, span) if len(parts) > 1 else None
    if pkg is not None:
        inst = g.package_instance(pkg)
        el = inst.element(parts[-1])
        if isinstance(el, ComponentElement):
            return Found(component=el, instance=inst)
    return Found(cls=resolve_global(parts, g, span))


def resolve_global(parts: tuple[str, ...], g: LookupScope, span: Span | None) -> ClassRef:
    """A class by its full name, from the top level (imports and `.A.B` names)."""
    ref = g.lookup(parts[0])
    if ref is None:
        raise _unknown(parts[0], g.top_names(), span, "at the top level of the library")
    for i, part in enumerate(parts[1:], 1):
        ref = member_class(ref, part, g, span, shown=".".join(parts[: i + 1]))
    return ref


def member_class(ref: ClassRef, name: str, g: LookupScope, span: Span | None,
                 shown: str | None = None) -> ClassRef:
    """The class `name` inside the class `ref` (among its local and inherited elements)."""
    if ref.is_builtin:
        raise LookupError_("L211", f"'{ref.full_name}' is a predefined type and has no "
                                   f"member '{name}'", span)
    inst = g.package_instance(ref, span)
    el = inst.element(name)
    if isinstance(el, ClassElement):
        return el.ref()
    if isinstance(el, ComponentElement):
        raise LookupError_("L213", f"'{shown or name}' is a component, not a class", span)
    raise _unknown(name, inst.element_names(), span, f"in '{ref.full_name}'")


def _defining_class(el: ClassElement) -> str:
    """The full name of the class whose definition declares the class element `el`."""
    full = el.full_name
    return full.rsplit(".", 1)[0] if "." in full else ""


def _unknown(name: str, candidates: list[str], span: Span | None, where: str) -> LookupError_:
    candidates = list(dict.fromkeys(c for c in candidates if c != name))
    close = difflib.get_close_matches(name, candidates, n=3, cutoff=0.6)
    hint = ("did you mean " + " or ".join(f"'{c}'" for c in close) + "?") if close else None
    return LookupError_("L210", f"unknown name '{name}' {where}", span, hint=hint)


def visible_names(env: Env | LookupScope) -> list[str]:
    """Every name visible from `env` (for did-you-mean lists)."""
    names: list[str] = []
    while isinstance(env, Env):
        names.extend(env.iterators)
        names.extend(env.instance.element_names())
        for e in _long_elements(env.code):
            if isinstance(e, A.ImportClause):
                if e.kind is A.ImportKind.RENAMING:
                    names.append(e.alias)
                elif e.kind is A.ImportKind.QUALIFIED:
                    names.append(e.name.parts[-1])
                elif e.kind is A.ImportKind.MULTIPLE:
                    names.extend(e.names)
        if env.code.encapsulated:
            break
        env = env.parent
    if isinstance(env, LookupScope):
        names.extend(env.top_names())
    names.extend(BUILTINS)
    return names


def lookup_class(name: A.Name, env: Env | LookupScope) -> ClassRef:
    """The class a type name denotes (for declarations, extends and function calls)."""
    g = env.scope if isinstance(env, Env) else env
    if name.is_global:
        return resolve_global(name.parts, g, name.span)
    first = lookup_first(name.parts[0], env, span=name.span)
    if first is None:
        raise _unknown(name.parts[0], visible_names(env), name.span, "here")
    if first.cls is None:
        raise LookupError_("L213", f"'{name}' is not a class", name.span,
                           hint="a type name must denote a class, not a component")
    ref = first.cls
    for i, part in enumerate(name.parts[1:], 1):
        ref = member_class(ref, part, g, name.span, shown=".".join(name.parts[: i + 1]))
    return ref


def lookup_extends_base(name: A.Name, env: Env) -> ClassRef:
    """The base class of an extends clause: looked up without inherited elements."""
    g = env.scope
    if name.is_global:
        return resolve_global(name.parts, g, name.span)
    first = lookup_first(name.parts[0], env, skip_instance=True, span=name.span)
    if first is None or first.cls is None:
        if first is None:
            inherited = env.instance.element(name.parts[0])
            if isinstance(inherited, ClassElement):
                src = _defining_class(inherited)
                raise LookupError_(
                    "L210", f"unknown name '{name.parts[0]}' here", name.span,
                    hint=f"'{name.parts[0]}' is inherited from '{src}', and the name in an "
                         f"extends clause is looked up without inherited elements (spec "
                         f"7.1.1); write 'extends {src.rsplit('.', 1)[-1]}.{name}'" if src
                    else f"'{name.parts[0]}' is inherited; extends names are looked up without "
                         f"inherited elements (spec 7.1.1)")
            raise _unknown(name.parts[0], visible_names(env), name.span, "here")
        raise LookupError_("L213", f"'{name}' is not a class", name.span)
    ref = first.cls
    for i, part in enumerate(name.parts[1:], 1):
        ref = member_class(ref, part, g, name.span, shown=".".join(name.parts[: i + 1]))
    return ref


# ---------------------------------------------------------------------------------------
# Short classes


@dataclass(frozen=True, slots=True)
class ResolvedType:
    """A class reference with its short-class chain followed to a long class, a
    predefined type or an enumeration; `mod` merges the modifications along the chain
    (outermost first wins); `dims` collects the chain's array dimensions."""

    base: ClassRef  # the long class / predefined type / enumeration at the end
    named: ClassRef  # the class as named in the declaration
    mod: Mod
    dims: tuple[tuple[A.Subscript, Env | LookupScope], ...] = ()
    causality: A.Causality = A.Causality.NONE

    @property
    def restriction(self) -> A.Restriction:
        return self.named.restriction


def resolve_type(ref: ClassRef, span: Span | None = None) -> ResolvedType:
    """Follow `type X = Y(mod)` chains to the class that has a body."""
    mod = ref.mod
    dims: list[tuple[A.Subscript, Env | LookupScope]] = []
    causality = A.Causality.NONE
    named = ref
    seen: set[int] = set()
    cur = ref
    while isinstance(cur.definition, A.ClassDef):
        cd = cur.definition
        spec = cd.specifier
        if isinstance(spec, A.EnumerationSpecifier):
            enum = EnumerationType(cur.full_name, tuple(lit.name for lit in spec.literals))
            cur = ClassRef(enum, cur.env, cur.full_name)
            break
        if not isinstance(spec, A.ShortClassSpecifier):
            ext = type_extends(cd)
            if ext is None or id(cd) in seen:
                break
            # `type T extends Real(...); ... end T` is the short `type T = Real(...)`
            # (spec 4.8; the MSL's Icons.TypeReal, overdetermined types, spec 9.4.1)
            seen.add(id(cd))
            base = resolve_type(lookup_class(ext.name, cur.env), ext.name.span)
            if not base.base.is_builtin:
                break
            mod = merge(mod, from_class_modification(ext.modification, cur.env), cd.name)
            mod = merge(mod, base.mod)
            dims.extend(base.dims)
            if base.causality is not A.Causality.NONE and causality is A.Causality.NONE:
                causality = base.causality
            cur = base.base
            break
        if id(cd) in seen:
            raise InstantiationError("I312", f"the short class '{cd.name}' is defined in "
                                             f"terms of itself", cd.name_span)
        seen.add(id(cd))
        # the short class's body is looked up in the scope enclosing it
        own = from_class_modification(spec.modification, cur.env)
        mod = merge(mod, own, cd.name)
        dims.extend((s, cur.env) for s in spec.subscripts)
        if spec.causality is not A.Causality.NONE and causality is A.Causality.NONE:
            causality = spec.causality
        cur = lookup_class(spec.type_name, cur.env)
        mod = merge(mod, cur.mod)
    mod = merge(mod, ref.inner_mod)
    return ResolvedType(base=cur, named=named, mod=mod, dims=tuple(dims), causality=causality)


def type_extends(cd: A.ClassDef) -> A.ExtendsClause | None:
    """The one extends clause of a long `type` class without components, or None."""
    if cd.restriction is not A.Restriction.TYPE:
        return None
    found = None
    for el in _long_elements(cd):
        if isinstance(el, A.ExtendsClause):
            if found is not None:
                return None
            found = el
        elif not isinstance(el, (A.ClassDef, A.ImportClause)):
            return None
    return found


__all__ = [
    "LookupError_", "ClassRef", "ClassElement", "ComponentElement", "Element", "Env",
    "LookupScope", "Found", "lookup_first", "lookup_class", "lookup_extends_base",
    "resolve_global", "member_class", "resolve_type", "ResolvedType", "visible_names",
    "type_extends",
    "Note",
]
