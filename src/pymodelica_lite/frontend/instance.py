"""Class instances: a class expanded with its modification in one place of the model.

Consumes `ClassRef`s and `Mod`s; produces `ClassInstance` (the element table of a class —
its own and its inherited elements, after redeclarations — and its equation and algorithm
sections, each with the environment its names resolve in) and `InstComponent` (a
component of an instance: its type, evaluated dimensions and condition, prefixes, and the
instances of its elements). I3xx diagnostics.

The instance graph is built lazily and memoized: a component's sub-instance is created on
first use, because structural parameters (array sizes, conditions) must be evaluated on
demand, in any order, with cycle detection. It is a working structure of the front end;
the frozen IR it leads to is `flat.ir.FlatModel`. (STYLE.md asks for a frozen instance
tree; on-demand evaluation is why this stage is lazy instead — see the closing note.)
Over 600 lines: a class instance, its components and their redeclarations are one
mutually recursive structure; plug compatibility is apart, in `frontend.compatibility`.
"""

from __future__ import annotations

import difflib
import functools
import itertools
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, fields, replace

from ..diagnostics import Diagnostic, Note, PmlError, Severity, Span
from ..errors import InstantiationError
from ..flat import names as N
from ..flat.builtins import BuiltinType, EnumerationType
from ..syntax import ast as A
from .compatibility import check_class_plug_compatible, check_plug_compatible, interface_problems
from .constant import Evaluator
from .modifiers import (
    EMPTY,
    Mod,
    from_class_modification,
    from_modification,
    mark_final,
    merge,
    split_mod,
)
from .scope import (
    ClassElement,
    ClassRef,
    ComponentElement,
    Env,
    LookupScope,
    ResolvedType,
    lookup_class,
    lookup_extends_base,
    resolve_type,
    type_extends,
)

_MAX_NESTING = 64  # the same declaration nested deeper than this is a cycle
_COMPUTING: tuple = (-1,)  # the dimensions of a component while they are evaluated (sentinel)

_KINDS_WITH_INSTANCES = {
    A.Restriction.MODEL, A.Restriction.BLOCK, A.Restriction.CONNECTOR,
    A.Restriction.EXPANDABLE_CONNECTOR, A.Restriction.RECORD, A.Restriction.OPERATOR_RECORD,
    A.Restriction.CLASS, A.Restriction.TYPE,
}


class InstanceContext:
    """What every instance of one flattening shares: the lookup scope, the evaluator of
    structural values (array sizes, conditions: passed in by the layer above), the
    registry of package instances (it serves lookup as its `Packages`), and the
    instantiation options with the warnings they produce."""

    def __init__(self, scope: LookupScope, evaluator: Evaluator, *,
                 auto_inner: bool = False) -> None:
        self.scope = scope
        self.evaluator = evaluator
        # checking a component model on its own: an outer without an inner serves as its
        # own inner (one per name and type, with a warning), as other tools do in a check
        self.auto_inner = auto_inner
        self.auto_inners: dict[tuple[str, str], InstComponent] = {}
        self.warnings: list[Diagnostic] = []
        self._packages: dict[str, ClassInstance] = {}
        self._creating: dict[str, ClassInstance] = {}  # package instances being built
        scope.packages = self

    def package(self, ref: ClassRef, span: Span | None = None) -> ClassInstance:
        """The (unmodified) instance of a package or other class used as a namespace.
        While it is being built, the instance as built so far: a name in its own extends
        clause may go through it (the MSL's `package Modelica extends
        Modelica.Icons.Package`); its local classes and library children are in its
        table before its extends clauses are expanded (spec 5.6.1, 7.1.4)."""
        inst = self._packages.get(ref.full_name)
        if inst is None:
            inst = self._creating.get(ref.full_name)
            if inst is not None:
                return inst
            try:
                if type_extends(ref.definition) is not None:
                    inst = ClassInstance.type_namespace(ref, self)
                else:
                    inst = ClassInstance.create(
                        ref, EMPTY, path=None, owner=None, ctx=self,
                        created=lambda i: self._creating.__setitem__(ref.full_name, i))
            finally:
                self._creating.pop(ref.full_name, None)
            self._packages[ref.full_name] = inst
        return inst


@dataclass(slots=True, eq=False)
class Section:
    """An equation or algorithm section with the environment of the class it is in."""

    node: A.EquationSection | A.AlgorithmSection
    env: Env


class ClassInstance:
    """A long class expanded in one context (see the module docstring)."""

    def __init__(self, ref: ClassRef, rtype: ResolvedType, mod: Mod, path: str | None,
                 owner: InstComponent | None, ctx: InstanceContext) -> None:
        self.ref = ref
        self.rtype = rtype
        self.definition: A.ClassDef = rtype.base.definition
        self.full_name = rtype.base.full_name
        self.mod = mod
        self.path = path  # the flat name prefix ("a.b[2]"); None outside a model
        self.owner = owner  # the component this instance is the type of
        self.ctx = ctx
        self._elements: dict[str, ClassElement | ComponentElement] = {}
        self._order: list[str] = []
        self.sections: list[Section] = []
        self.annotations: list[tuple[A.Annotation, Env]] = []
        self._components: dict[str, InstComponent] = {}
        # the element names each (base) class definition introduced, by id(ClassDef): code
        # inherited from a base looks its names up among those only (spec 5.6.1.4)
        self._visible: dict[int, set[str]] = {}
        self._expanding: list[A.ClassDef] = []
        self.env = Env(self, self.definition, rtype.base.env)

    # ------------------------------------------------------------------ construction
    @classmethod
    def create(cls, ref: ClassRef, mod: Mod, *, path: str | None, owner: InstComponent | None,
               ctx: InstanceContext, span: Span | None = None,
               created: Callable[[ClassInstance], None] | None = None) -> ClassInstance:
        """The instance of `ref` with `mod`; `created` is told of the instance before its
        elements are expanded."""
        rtype = resolve_type(ref, span)
        base = rtype.base
        if not isinstance(base.definition, A.ClassDef):
            raise InstantiationError("I305", f"'{ref.full_name}' is a predefined type, not a "
                                             f"class with elements", span)
        _check_final_class(ref, mod)
        inst = cls(ref, rtype, merge(mod, rtype.mod), path, owner, ctx)
        if created is not None:
            created(inst)
        inst._expand(base.definition, base.env, inst.mod, chain=(base.full_name,))
        inst._check_modified_names(inst.mod, span)
        return inst

    @classmethod
    def type_namespace(cls, ref: ClassRef, ctx: InstanceContext) -> ClassInstance:
        """A `type T extends Real; function equalityConstraint ... end T` class as a
        namespace: its local classes, without the predefined type it extends (spec 9.4.1:
        `Quaternions.Orientation.equalityConstraint`)."""
        inst = cls(ref, ResolvedType(base=ref, named=ref, mod=EMPTY), EMPTY, None, None, ctx)
        inst._expand(ref.definition, ref.env, EMPTY, chain=(ref.full_name,))
        return inst

    def _expand(self, cd: A.ClassDef, parent_env, mod: Mod, chain: tuple[str, ...]) -> None:
        spec = cd.specifier
        if not isinstance(spec, A.LongClassSpecifier):
            raise InstantiationError("I305", f"'{cd.name}' cannot be expanded here", cd.name_span)
        if spec.is_extends:
            raise InstantiationError("I315", "'model extends' classes are outside the subset",
                                     cd.name_span)
        env = self.env if cd is self.definition else Env(self, cd, parent_env)
        self._expanding.append(cd)
        self._visible.setdefault(id(cd), set())
        self.ctx.scope.expanding += 1  # element tables incomplete: see scope.lookup_first
        try:
            self._expand_body(cd, spec, env, mod, chain)
        finally:
            self._expanding.pop()
            self.ctx.scope.expanding -= 1

    def _expand_body(self, cd, spec, env, mod, chain) -> None:
        elements = [(el, s.visibility) for s in spec.sections if isinstance(s, A.ElementSection)
                    for el in s.elements]
        # local classes first (base-class names may refer to them, spec 7.1.4), then the
        # inherited elements, then the local components: inherited elements come first in
        # the instance, as in other tools, and a local `redeclare` finds what it replaces
        for el, vis in elements:
            if isinstance(el, A.ClassDef):
                self._add_class(el, env, mod, vis, chain[-1])
        if cd is self.definition:
            self._add_library_children(env, mod)
        # an element this class redeclares itself (`redeclare ... p` as an element) takes
        # the modifications of p from outside; the inherited p it replaces does not
        local = {d.name for el, _ in elements if isinstance(el, A.ComponentClause)
                 and el.prefixes.redeclare for d in el.components}
        base_mod = mod.without(*local) if local and any(n in local for n in mod.names()) \
            else mod
        for el, _ in elements:
            if isinstance(el, A.ExtendsClause):
                self._extends(el, env, base_mod, chain)
        for el, vis in elements:
            if isinstance(el, A.ComponentClause):
                for decl in el.components:
                    self._add_component(el, decl, env, mod, vis)
        for section in spec.sections:
            if not isinstance(section, A.ElementSection):
                self.sections.append(Section(section, env))
        if spec.annotation is not None:
            self.annotations.append((spec.annotation, env))

    def _extends(self, ext: A.ExtendsClause, env: Env, mod: Mod, chain: tuple[str, ...]) -> None:
        base = lookup_extends_base(ext.name, env)
        rtype = resolve_type(base, ext.name.span)
        b = rtype.base
        if not isinstance(b.definition, A.ClassDef) and self.path is None \
                and type_extends(self.definition) is not None:
            return  # a type's namespace (type_namespace): only its local classes
        if not isinstance(b.definition, A.ClassDef):
            raise InstantiationError("I305", f"extending the predefined type '{b.full_name}' "
                                             f"is outside the subset", ext.name.span)
        if b.full_name in chain:
            cycle = " -> ".join((*chain, b.full_name))
            raise InstantiationError("I312", f"extends cycle: {cycle}", ext.name.span,
                                     hint="a class cannot inherit from itself")
        own = from_class_modification(ext.modification, env)
        base_mod = merge(mod, merge(own, rtype.mod))
        before = set(self._elements)
        self._expand(b.definition, b.env, base_mod, (*chain, b.full_name))
        added = set(self._elements) - before
        for name, sub in own.subs:
            if name not in added and name not in before:
                raise InstantiationError(
                    "I303", f"'{name}' is not an element of '{b.full_name}'",
                    sub.span or ext.span, hint=self._element_hint(name))

    def _add_library_children(self, env: Env, mod: Mod) -> None:
        for name, load in self.ctx.scope.library_children(self.full_name):
            if name not in self._elements:
                el = ClassElement(name, load, env, f"{self.full_name}.{name}")
                self._put(name, el, None)

    def _add_class(self, cd: A.ClassDef, env: Env, mod: Mod, vis: A.Visibility,
                   owner: str) -> None:
        name = cd.name
        el = ClassElement(
            name, (lambda cd=cd: cd), env, f"{owner}.{name}",
            replaceable=cd.prefixes.replaceable, final=cd.prefixes.final,
            constraining=cd.constraining, constraining_env=env,
            protected=vis is A.Visibility.PROTECTED, _definition=cd,
        )
        if cd.constraining is not None and cd.constraining.modification is not None:
            el.mod = from_class_modification(cd.constraining.modification, env)
        outer = mod.sub(name)
        if outer is not None and outer.redeclare is not None:
            el = self._redeclare_class(el, outer)
        if cd.prefixes.redeclare:
            el = self._local_class_redeclare(el)
        self._put(name, el, cd.name_span)

    def _add_component(self, clause: A.ComponentClause, decl: A.ComponentDecl, env: Env,
                       mod: Mod, vis: A.Visibility) -> None:
        name = decl.name
        own = from_modification(decl.modification, env, span=decl.span)
        if clause.prefixes.final:
            own = mark_final(own)
        if clause.constraining is not None and clause.constraining.modification is not None:
            own = merge(own, from_class_modification(clause.constraining.modification, env))
        outer = mod.sub(name)
        el = ComponentElement(
            name, clause, decl, env, EMPTY, protected=vis is A.Visibility.PROTECTED,
            constraining=clause.constraining, constraining_env=env,
        )
        if clause.prefixes.replaceable and clause.constraining is not None and \
                (outer is None or outer.redeclare is None):
            self._check_default_compatible(el)
        if clause.prefixes.redeclare:  # first it replaces the inherited element, ...
            el = self._local_component_redeclare(el)
        if outer is not None and outer.redeclare is not None:  # ... then a redeclaration
            el = self._redeclare_component(el, outer, own)     # from outside replaces it
        else:
            el.mod = merge(outer, own, name)
        self._put(name, el, decl.span)

    def _put(self, name: str, el, span: Span | None) -> None:
        existing = self._elements.get(name)
        if existing is not None and not getattr(el, "redeclared", False):
            if _same_declaration(existing, el):
                for d in self._expanding:  # the same element inherited twice (spec 7.1.3)
                    self._visible[id(d)].add(name)
                return
            raise InstantiationError(
                "I313", f"'{name}' is declared twice in '{self.full_name}' with different "
                        f"declarations", span,
                hint="inherited elements with the same name must be identical",
                notes=[Note("other declaration", _element_span(existing))],
            )
        if existing is None:
            self._order.append(name)
        self._elements[name] = el
        for d in self._expanding:
            self._visible[id(d)].add(name)

    # ------------------------------------------------------------------ redeclaration
    def _redeclare_component(self, el: ComponentElement, outer: Mod, own: Mod) -> ComponentElement:
        red = outer.redeclare
        if el.clause.type_prefix.variability is A.Variability.CONSTANT:
            raise InstantiationError("I315", f"'{el.name}' is a constant and cannot be "
                                             f"redeclared", red.span,
                                     notes=[Note("declared here", _name_span(el.decl))])
        if not el.prefixes.replaceable:
            raise InstantiationError(
                "I310", f"'{el.name}' is not replaceable and cannot be redeclared", red.span,
                hint=f"declare it 'replaceable' in '{el.env.instance.full_name}'",
                notes=[Note("declared here", el.decl.span)],
            )
        if not isinstance(red.element, A.ComponentClause):
            raise InstantiationError("I315", f"'{el.name}' is a component; redeclare it with a "
                                             f"component declaration", red.span)
        new_clause = _inherit_prefixes(red.element, el.clause)
        new_decl = new_clause.components[0]
        new_own = from_modification(new_decl.modification, red.env, span=new_decl.span)
        # what the original declaration passes on (7.3.2): its constraining clause's
        # modifiers, or without constrainedby, the modifiers of the declaration itself
        if el.constraining is not None:
            cons_mod = EMPTY
            if el.constraining.modification is not None:
                cons_mod = from_class_modification(el.constraining.modification,
                                                   el.constraining_env)
        else:
            cons_mod = own
        # other modifications of the element (from other levels) still apply on top
        merged = merge(_strip_redeclare(outer), merge(new_own, cons_mod), el.name)
        new = ComponentElement(
            el.name, new_clause, new_decl, red.env, merged, protected=el.protected, redeclared=True,
            constraining=red.constraining or el.constraining or _implied_constraint(el),
            constraining_env=red.env if red.constraining else el.constraining_env, original=el,
        )
        check_plug_compatible(new, el, self.ctx.scope)
        return new

    def _redeclare_class(self, el: ClassElement, outer: Mod) -> ClassElement:
        red = outer.redeclare
        if not el.replaceable:
            raise InstantiationError(
                "I310", f"the class '{el.name}' is not replaceable and cannot be redeclared",
                red.span, hint="declare it 'replaceable'",
                notes=[Note("declared here", el.definition.name_span)],
            )
        if not isinstance(red.element, A.ClassDef):
            raise InstantiationError("I315", f"'{el.name}' is a class; redeclare it with a "
                                             f"class definition", red.span)
        # what the replaced declaration passes on (7.3.2): its constraining clause's
        # modifiers, or without constrainedby, the modifiers of its own short class
        carried = el.inner_mod
        if el.constraining is not None:
            if el.constraining.modification is not None:
                carried = merge(from_class_modification(el.constraining.modification,
                                                        el.constraining_env), carried)
        elif isinstance(el.definition.specifier, A.ShortClassSpecifier):
            carried = merge(from_class_modification(el.definition.specifier.modification,
                                                    el.env), carried)
        new = ClassElement(
            el.name, (lambda cd=red.element: cd), red.env, el.full_name, mod=EMPTY,
            replaceable=red.replaceable, constraining=red.constraining or el.constraining,
            constraining_env=red.env if red.constraining else el.constraining_env,
            protected=el.protected, redeclared=True, _definition=red.element,
            inner_mod=carried,
        )
        check_class_plug_compatible(new, el, self.ctx.scope, red.span)
        return new

    def _check_default_compatible(self, el: ComponentElement) -> None:
        """The declared (default) type must satisfy its own constrainedby (spec 7.3.2)."""
        try:
            cons = lookup_class(el.constraining.name, el.env)
            own = lookup_class(el.clause.type_name, el.env)
        except Exception:  # noqa: BLE001 - unknown names are reported when instantiating
            return
        problems = interface_problems(own, cons, self.ctx.scope)
        if problems:
            raise InstantiationError(
                "I311", f"the default class '{resolve_type(own).base.full_name}' of the "
                        f"replaceable component '{el.name}' is not compatible with its "
                        f"constraining class '{resolve_type(cons).base.full_name}'",
                _name_span(el.decl), hint="; ".join(problems))

    def _local_component_redeclare(self, el: ComponentElement) -> ComponentElement:
        """`redeclare Foo x;` as an element of a derived class replaces the inherited x."""
        old = self._elements.get(el.name)
        if not isinstance(old, ComponentElement):
            raise InstantiationError("I315", f"'redeclare {el.name}': no inherited component "
                                             f"'{el.name}' to redeclare", el.decl.span)
        if not old.prefixes.replaceable:
            raise InstantiationError("I310", f"'{el.name}' is not replaceable and cannot be "
                                             f"redeclared", el.decl.span,
                                     notes=[Note("declared here", old.decl.span)])
        el.redeclared, el.original = True, old
        el.clause = _inherit_prefixes(el.clause, old.clause)
        el.constraining = el.constraining or old.constraining or _implied_constraint(old)
        check_plug_compatible(el, old, self.ctx.scope)
        return el

    def _local_class_redeclare(self, el: ClassElement) -> ClassElement:
        old = self._elements.get(el.name)
        if not isinstance(old, ClassElement):
            raise InstantiationError("I315", f"'redeclare {el.name}': no inherited class "
                                             f"'{el.name}' to redeclare", el.definition.name_span)
        if not old.replaceable:
            raise InstantiationError("I310", f"the class '{el.name}' is not replaceable and "
                                             f"cannot be redeclared", el.definition.name_span)
        el.redeclared = True
        return el

    # ------------------------------------------------------------------ queries
    def element(self, name: str) -> ClassElement | ComponentElement | None:
        return self._elements.get(name)

    def visible_element(self, name: str, code: A.ClassDef):
        """The element `name` as seen from the code of `code` (this class or one of its
        bases): a base class's code sees only what the base itself has."""
        if code is self.definition:
            return self._elements.get(name)
        names = self._visible.get(id(code))
        if names is not None and name not in names:
            return None
        return self._elements.get(name)

    def element_names(self) -> list[str]:
        return list(self._order)

    def elements(self) -> Iterable[ClassElement | ComponentElement]:
        return (self._elements[n] for n in self._order)

    def component_elements(self) -> list[ComponentElement]:
        return [e for e in self.elements() if isinstance(e, ComponentElement)]

    def component(self, name: str) -> InstComponent:
        """The instantiated component `name` (created on first use)."""
        c = self._components.get(name)
        if c is None:
            el = self._elements.get(name)
            if not isinstance(el, ComponentElement):
                raise KeyError(name)
            c = InstComponent(self, el)
            self._components[name] = c
        return c

    @property
    def restriction(self) -> A.Restriction:
        return self.definition.restriction

    def qualified(self, name: str) -> str:
        return f"{self.path}.{name}" if self.path else name

    def _check_modified_names(self, mod: Mod, span: Span | None) -> None:
        for name, sub in mod.subs:
            el = self._elements.get(name)
            if el is None:
                raise InstantiationError(
                    "I303", f"'{name}' is not an element of '{self.full_name}'",
                    sub.span or span, hint=self._element_hint(name))
            if el.protected and self.owner is not None and not sub.is_empty:
                raise InstantiationError(
                    "I307", f"'{name}' is protected in '{self.full_name}' and cannot be "
                            f"modified from a component modifier", sub.span or span,
                    hint="protected elements can only be modified in an extends clause",
                    notes=[Note("declared protected here", _name_span(el.decl)
                                if isinstance(el, ComponentElement) else _element_span(el))])

    def _element_hint(self, name: str) -> str | None:
        close = difflib.get_close_matches(name, self._order, n=3, cutoff=0.6)
        if close:
            return "did you mean " + " or ".join(f"'{c}'" for c in close) + "?"
        return None


def _check_final_class(ref: ClassRef, mod: Mod) -> None:
    """Every element of a final class is final (spec 7.2.6)."""
    cd = ref.definition
    if isinstance(cd, A.ClassDef) and cd.prefixes.final:
        for name, sub in mod.subs:
            if not sub.is_empty:
                raise InstantiationError(
                    "I301", f"'{name}' is final and cannot be modified", sub.span,
                    hint="every element of a final class is final",
                    notes=[Note(f"'{ref.full_name}' is declared final here", cd.name_span)])


def _inherit_prefixes(new: A.ComponentClause, old: A.ComponentClause) -> A.ComponentClause:
    """`new` with each group of prefixes it does not give taken from `old` (spec 7.3): flow
    or stream, discrete/parameter/constant, input or output, and inner/outer (array
    dimensions: `ComponentElement.subscripts`)."""
    tp, otp = new.type_prefix, old.type_prefix
    merged = A.TypePrefix(
        connector=tp.connector if tp.connector is not A.Connector.NONE else otp.connector,
        variability=tp.variability if tp.variability is not A.Variability.CONTINUOUS
        else otp.variability,
        causality=tp.causality if tp.causality is not A.Causality.NONE else otp.causality)
    pre = new.prefixes
    if not (pre.inner or pre.outer):
        pre = replace(pre, inner=old.prefixes.inner, outer=old.prefixes.outer)
    if merged == tp and pre == new.prefixes:
        return new
    return replace(new, type_prefix=merged, prefixes=pre)


def _strip_redeclare(mod: Mod) -> Mod:
    return replace(mod, redeclare=None)


def _implied_constraint(el: ComponentElement) -> A.ConstrainingClause:
    """Without constrainedby, the declared type is the constraint (spec 7.3.2)."""
    return A.ConstrainingClause(name=el.clause.type_name, span=el.clause.type_name.span)


def _same_declaration(a, b) -> bool:
    if isinstance(a, ComponentElement) and isinstance(b, ComponentElement):
        return a.decl is b.decl or _equal((a.decl, a.clause.type_name, a.clause.type_prefix),
                                          (b.decl, b.clause.type_name, b.clause.type_prefix))
    if isinstance(a, ClassElement) and isinstance(b, ClassElement):
        return a.definition is b.definition or _equal(a.definition, b.definition)
    return False


def _equal(a, b) -> bool:
    """`a == b` for syntax trees of any depth. The dataclasses' `__eq__` recurses, and two
    declarations of one name with a 20,000-term sum or 5,000 nested if-expressions in
    their bindings exceeded the recursion limit; this walks with a stack, comparing the
    fields that `__eq__` compares (not the spans)."""
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        if x is y:
            continue
        if hasattr(type(x), "__dataclass_fields__"):
            if type(x) is not type(y):
                return False
            stack.extend((getattr(x, f), getattr(y, f)) for f in _compared_fields(type(x)))
        elif isinstance(x, tuple) and isinstance(y, tuple):
            if len(x) != len(y):
                return False
            stack.extend(zip(x, y))
        elif x != y:
            return False
    return True


@functools.cache
def _compared_fields(cls) -> tuple[str, ...]:
    return tuple(f.name for f in fields(cls) if f.compare)


def _name_span(decl: A.ComponentDecl) -> Span:
    """Just the declared name (for notes that point at a declaration)."""
    sp = decl.span
    return Span(sp.file, sp.line, sp.col, sp.line, sp.col + len(decl.name))


def _element_span(el) -> Span | None:
    if isinstance(el, ComponentElement):
        return el.decl.span
    try:
        return el.definition.name_span
    except Exception:  # noqa: BLE001 - a library class that fails to load has no span
        return None


# ---------------------------------------------------------------------------------------
# Components


@dataclass(slots=True, eq=False)
class InstComponent:
    """A component of a class instance (see the module docstring). Its properties are
    computed on first use."""

    owner: ClassInstance
    element: ComponentElement
    _type: ResolvedType | None = None
    _dims: tuple[int, ...] | None = None
    _enabled: bool | None = None
    _instances: dict[tuple[int, ...], ClassInstance] = field(default_factory=dict)
    _outer_target: InstComponent | None = None
    _builtin: bool | None = None
    _connector: bool | None = None

    @property
    def name(self) -> str:
        return self.element.name

    @property
    def path(self) -> str:
        return self.owner.qualified(self.name)

    @property
    def span(self) -> Span:
        return self.element.decl.span

    @property
    def env(self) -> Env:
        return self.element.env

    @property
    def type(self) -> ResolvedType:
        if self._type is None:
            ref = lookup_class(self.element.clause.type_name, self.element.env)
            self._type = resolve_type(ref, self.element.clause.type_name.span)
        return self._type

    @property
    def mod(self) -> Mod:
        """The component's merged modification, over its type's short-class modifiers."""
        return merge(self.element.mod, self.type.mod, self.name)

    @property
    def is_builtin(self) -> bool:
        b = self._builtin
        if b is None:
            b = self._builtin = isinstance(self.type.base.definition,
                                           (BuiltinType, EnumerationType))
        return b

    @property
    def prefix(self) -> A.TypePrefix:
        return self.element.clause.type_prefix

    @property
    def causality(self) -> A.Causality:
        c = self.prefix.causality
        return c if c is not A.Causality.NONE else self.type.causality

    @property
    def is_connector(self) -> bool:
        c = self._connector
        if c is None:  # asked of every component several times while flattening
            connectors = (A.Restriction.CONNECTOR, A.Restriction.EXPANDABLE_CONNECTOR)
            c = self._connector = self.type.restriction in connectors \
                or (not self.is_builtin and self.type.base.restriction in connectors)
        return c

    @property
    def dims(self) -> tuple[int, ...]:
        if self._dims is None:
            subs = self.element.subscripts()
            subs += list(self.type.dims)
            ev = self.owner.ctx.evaluator
            self._dims = _COMPUTING
            try:
                self._dims = tuple(ev.dimension(s, env, self) for s, env in subs)
            except BaseException:
                self._dims = None
                raise
        elif self._dims is _COMPUTING:
            raise InstantiationError("I308", f"the size of '{self.path}' depends on itself",
                                     self.span)
        return self._dims

    @property
    def enabled(self) -> bool:
        """False for a conditional component whose condition is false (spec 4.4.5)."""
        if self._enabled is None:
            cond = self.element.condition()
            if cond is None:
                self._enabled = True
            else:
                self._enabled = self.owner.ctx.evaluator.condition(
                    cond[0], cond[1], f"the condition of '{self.path}'")
        return self._enabled

    def indices(self) -> list[tuple[int, ...]]:
        return list(itertools.product(*(range(1, n + 1) for n in self.dims)))

    def instance(self, index: tuple[int, ...] = ()) -> ClassInstance:
        """The class instance of one element of this (array of) component(s)."""
        inst = self._instances.get(index)
        if inst is None:
            if self.is_builtin:
                raise InstantiationError("I305", f"'{self.path}' has a predefined type", self.span)
            self._check_not_recursive()
            mod = split_mod(self.element.mod, index)
            path = N.element(self.path, index)
            inst = ClassInstance.create(self.type.named, mod, path=path, owner=self,
                                        ctx=self.owner.ctx,
                                        span=self.element.clause.type_name.span)
            self._instances[index] = inst
        return inst

    def _check_not_recursive(self) -> None:
        """A class cannot contain an instance of itself (it would be infinite): the same
        declaration met again among the enclosing components is a cycle at once when it
        is neither conditional nor an array (nothing can end it), and else after
        _MAX_NESTING repetitions (a condition or size on a parameter that decreases)."""
        decl, seen = self.element.decl, 0
        bounded = self.element.condition() is not None or bool(self.element.subscripts())
        comp = self.owner.owner
        while comp is not None:
            if comp.element.decl is decl:
                seen += 1
                if not bounded or seen >= _MAX_NESTING:
                    raise InstantiationError(
                        "I317", f"'{self.type.base.full_name}' contains an instance of itself "
                                f"(at '{self.path}'), without end", self.span,
                        hint="a class cannot contain a component of its own type (directly or "
                             "through other components)")
            comp = comp.owner.owner

    @property
    def outer_target(self) -> InstComponent | None:
        """For an `outer` component, the `inner` component it denotes (spec 5.4)."""
        if not self.element.prefixes.outer:
            return None
        if self._outer_target is None:
            self._outer_target = _find_inner(self)
        return self._outer_target


def _check_inner_type(inner: InstComponent, outer: InstComponent) -> None:
    """The inner must be a subtype of the outer declaration (spec 5.4)."""
    ib, ob = inner.type.base, outer.type.base
    if ib.is_builtin or ob.is_builtin:
        ok = ib.full_name == ob.full_name
        problems = []
    else:
        problems = interface_problems(inner.type.named, outer.type.named,
                                       inner.owner.ctx.scope)
        ok = not problems
    if not ok:
        raise InstantiationError(
            "I314", f"the inner component '{inner.path}' ({ib.full_name}) is not a subtype of "
                    f"the outer component '{outer.path}' ({ob.full_name})",
            _name_span(inner.element.decl),
            hint="; ".join(problems) if problems else
            "declare the inner with a type compatible with the outer one",
            notes=[Note("the outer declaration", _name_span(outer.element.decl))])


def _missing_inner_message(comp: InstComponent) -> str | None:
    """The `missingInnerMessage` annotation of the outer component's class, if any: what
    the library says to do when its inner is missing (spec 5.4). Read from the syntax
    tree; an annotation that is not a string literal is ignored (annotations must not make
    a model invalid, spec 18)."""
    try:
        spec = comp.type.base.definition.specifier
    except (AttributeError, PmlError):
        return None
    ann = getattr(spec, "annotation", None)
    if ann is None or ann.modification is None:
        return None
    for arg in ann.modification.arguments:
        if isinstance(arg, A.ElementModification) and arg.name.parts == ("missingInnerMessage",) \
                and arg.modification is not None \
                and isinstance(arg.modification.binding, A.StringLit):
            return arg.modification.binding.value
    return None


def _find_inner(comp: InstComponent) -> InstComponent:
    """The nearest enclosing instance's `inner` component of the same name."""
    inst = comp.owner
    while inst.owner is not None:
        inst = inst.owner.owner
        el = inst.element(comp.name)
        if isinstance(el, ComponentElement) and el.prefixes.inner:
            inner = inst.component(comp.name)
            _check_inner_type(inner, comp)
            return inner
    hint = (f"declare 'inner {comp.element.clause.type_name} {comp.name}' in a model that "
            f"contains this one (usually the top-level model)")
    # the class's own words where it has them (annotation missingInnerMessage, spec 5.4)
    hint = _missing_inner_message(comp) or hint
    ctx = comp.owner.ctx
    if ctx.auto_inner:
        # one per name and type: outers of different types stay apart
        first = ctx.auto_inners.setdefault((comp.name, comp.type.base.full_name), comp)
        if first is comp:
            ctx.warnings.append(Diagnostic(
                "I314", f"the outer component '{comp.path}' has no matching inner "
                        f"declaration; checked as if it were its own inner", comp.span,
                Severity.WARNING, hint))
        else:
            _check_inner_type(first, comp)
        return first
    raise InstantiationError(
        "I314", f"the outer component '{comp.path}' has no matching inner declaration",
        comp.span, hint=hint)
