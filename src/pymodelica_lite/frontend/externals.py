"""External objects and calls of implemented external C functions (spec 12.9).

Consumes calls of functions whose `external "C"` clause names a function of the registry
(`pymodelica_lite.externals`), constructor calls of classes that extend ExternalObject
(spec 12.9.7), and components of those classes; produces values:
- a constructor call is run while flattening: its arguments must be known then (they
  become structural parameters: a new table needs a new flattening), and its value is an
  `ObjectVal` holding the object's data;
- a component of an external-object class is one object, built once from its binding
  (`object_of`); the flat model lists the objects by flat name
  (`FlatModel.external_objects`) and passes one to a C function as the String literal of
  its name;
- a call whose arguments are all known is folded to its value (`getTable1DAbscissaUmin`,
  `Strings.length`); any other becomes a flat call of the C function by its C name,
  `ModelicaStandardTables_CombiTable1D_getValue("t.tableID", 1, t.u[1])`, compiled by the
  back end through the registry's CasADi form.
The call binds the Modelica function's inputs to the arguments and lowers the external
clause's own argument list (`size(table, 1)`, ...) with them. A C function the registry
does not have is left to `functions.py` (refused when its body is built: F409).
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import externals as X
from ..diagnostics import Note
from ..errors import FlattenError, InstantiationError
from ..flat import ir as F
from ..flat import names as N
from ..flat.builtins import BuiltinType, EnumerationType
from ..syntax import ast as A
from .constant import fold
from .scope import EXTERNAL_OBJECT, ClassElement, ClassRef, Env, lookup_class, resolve_type
from .values import ArrayVal, InstRef, Value, from_python


@dataclass(frozen=True, slots=True, eq=False)
class ObjectVal:
    """The value of an external object's constructor call: the object's data."""

    data: object
    class_name: str


def is_external_object(ref: ClassRef) -> bool:
    """Whether `ref` is a class that extends the predefined ExternalObject."""
    d = ref.definition
    if not isinstance(d, A.ClassDef) or not isinstance(d.specifier, A.LongClassSpecifier):
        return False
    ext = _EXTENDS_NAMED.get(id(d))
    if ext is None or ext[0] is not d:  # asked for every component: remembered per class
        found = next((el for el in d.specifier.elements if isinstance(el, A.ExtendsClause)
                      and el.name.parts[-1] == "ExternalObject"), None)
        if len(_EXTENDS_NAMED) > 65536:
            _EXTENDS_NAMED.clear()
        ext = _EXTENDS_NAMED[id(d)] = (d, found)
    if ext[1] is None:
        return False
    try:
        return lookup_class(ext[1].name, ref.env).definition is EXTERNAL_OBJECT
    except Exception:  # noqa: BLE001 - a base that does not resolve is no ExternalObject
        return False


# id(ClassDef) -> (the ClassDef, its `extends ExternalObject` clause or None)
_EXTENDS_NAMED: dict[int, tuple[A.ClassDef, A.ExtendsClause | None]] = {}


def external_entry(ref: ClassRef) -> tuple[A.ExternalClause, str, X.ExternalFunction | None] | None:
    """The external clause of a C function, its C name and its implementation (None if
    the registry has none); None for any other function."""
    d = ref.definition
    if not isinstance(d, A.ClassDef) or not isinstance(d.specifier, A.LongClassSpecifier):
        return None
    clause = d.specifier.external
    if clause is None or clause.language not in (None, "C"):
        return None
    if any(isinstance(s, A.AlgorithmSection) for s in d.specifier.sections):
        return None
    name = clause.function or ref.full_name.rsplit(".", 1)[-1]
    return clause, name, X.lookup(name)


def constructor_of(cls: ClassRef, env: Env, span) -> tuple[ClassRef, tuple]:
    """The constructor function of an external object class (spec 12.9.7) and its
    implementation (`ExternalCombiTable1D(...)` calls it)."""
    inst = env.scope.package_instance(cls)
    el = inst.element("constructor")
    if not isinstance(el, ClassElement):
        raise FlattenError("F414", f"the external object class '{cls.full_name}' has no "
                                   f"function 'constructor' (spec 12.9.7)", span)
    ctor = el.ref()
    entry = external_entry(ctor)
    if entry is None or entry[2] is None or not entry[2].constructor:
        what = f"the external C function '{entry[1]}'" if entry else "a Modelica function"
        raise FlattenError("F409", f"the constructor of '{cls.full_name}' is {what}, which "
                                   f"pml does not implement", span,
                           hint="pml builds the external objects of its registry only "
                                "(pymodelica_lite/externals: ModelicaStandardTables)")
    return ctor, entry


def lower_external(lw, ref: ClassRef, entry, call: A.Call, env: Env, signature) -> Value:
    """The value of a call of an implemented external C function (module docstring);
    `signature` is the function's (inputs, outputs)."""
    clause, c_name, impl = entry
    ins, outs = signature
    args = lw.match_arguments(ins, call, env, f"'{ref.full_name}'")
    fenv = env.scope.package_instance(ref).env
    for p, a in zip(ins, args):
        fenv = fenv.with_iterator(p.name, a)
    out_names = [o.name for o in outs]
    target = clause.output.parts[0].name if clause.output is not None else None
    exprs = clause.args if clause.args is not None else tuple(
        A.ComponentRef(parts=(A.RefPart(name=p.name, span=clause.span),), span=clause.span)
        for p in ins)
    c_args: list[Value] = []
    for x in exprs:
        if isinstance(x, A.ComponentRef) and len(x.parts) == 1 and \
                x.parts[0].name in out_names and not x.parts[0].subscripts:
            target = x.parts[0].name  # an output the C function fills in (an array)
            continue
        c_args.append(lw.lower(x, fenv))
    if target is None and len(outs) == 1:
        target = outs[0].name
    output = next((o for o in outs if o.name == target), None)
    if output is None:
        raise FlattenError("F409", f"the external function '{c_name}' returns nothing that "
                                   f"pml can use in an expression", call.span)
    what = f"the call of '{ref.full_name}' (the external function '{c_name}')"
    objects = {i: _object(lw, c_args[i], call, what) for i in impl.objects
               if i < len(c_args)}
    try:
        if impl.constructor:
            py = [_known(lw, v, call, what, structural=True) for v in c_args]
            return ObjectVal(impl.evaluate(*py), ref.full_name)
        literal = _literal_args(c_args, objects, call, what)
        if literal is None and impl.symbolic is None and impl.evaluate is not None and \
                not _has_locals(lw, c_args):
            # a function of values only (strings): its parameters are evaluated now
            literal = [None if i in objects else _known(lw, v, call, what, structural=True)
                       for i, v in enumerate(c_args)]
        if literal is not None and impl.evaluate is not None:
            values = [objects[i][1] if i in objects else v for i, v in enumerate(literal)]
            return _result(impl.evaluate(*values), output)
    except X.ExternalError as e:
        raise FlattenError("F414", f"{what}: {e.message}", call.span, hint=e.hint) from None
    if impl.symbolic is None and not _has_locals(lw, c_args):
        raise FlattenError("F409", f"{what} is computed by pml only from values known before "
                                   f"the run; here an argument is a variable", call.span)
    if output.clause.type_subscripts or output.decl.subscripts:
        raise FlattenError("F409", f"{what}: an external function with an array output "
                                   f"cannot be called on variables", call.span)
    flat = tuple(F.Lit(objects[i][0]) if i in objects else _as_arg(v)
                 for i, v in enumerate(c_args))
    return F.Call(c_name, flat)


def object_of(lw, comp, idx: tuple[int, ...], span) -> tuple[str, object]:
    """The flat name and data of the external object `comp[idx]`, built on first use
    from the component's binding (its constructor call)."""
    name = N.element(comp.path, idx)
    store = lw.ev.external_objects
    hit = store.get(name)
    if hit is not None:
        return name, hit
    if comp.dims:
        raise FlattenError("F409", f"'{comp.path}' is an array of external objects, which is "
                                   f"outside the subset", comp.span)
    b = comp.mod.binding
    if b is None:
        raise FlattenError("F414", f"the external object '{comp.path}' has no binding: it is "
                                   f"built by a call of its class's constructor (spec 12.9.7)",
                           comp.span, hint=f"write '{comp.name} = "
                                           f"{comp.type.base.full_name.rsplit('.', 1)[-1]}"
                                           f"(...)'")
    try:
        value = lw.ev.binding_value(b)
    except (FlattenError, InstantiationError) as e:
        raise _with_components(e, comp) from None
    if not isinstance(value, ObjectVal):
        raise FlattenError("F414", f"the external object '{comp.path}' must be bound to a call "
                                   f"of its constructor", b.span)
    store[name] = value.data
    return name, value.data


def _with_components(e, comp):
    """The error `e` with notes naming the components the object belongs to (the user's
    component, when the object is a library block's protected `tableID`)."""
    notes, c = [], comp
    while c is not None:
        notes.append(Note(f"while building the external object '{comp.path}' of "
                          f"'{c.path}', declared here", c.span))
        c = c.owner.owner if c.owner is not None else None
    d = e.diagnostics[0]
    return type(e)(d.code, d.message, d.span, hint=d.hint, notes=(*d.notes, *notes[1:]))


def _object(lw, v: Value, call: A.Call, what: str) -> tuple[str, object]:
    if isinstance(v, InstRef) and is_external_object(v.comp.type.base):
        return object_of(lw, v.comp, v.index, call.span)
    if isinstance(v, ObjectVal):
        return "", v.data
    raise FlattenError("F404", f"{what}: an external object is expected here", call.span)


def _known(lw, v: Value, call: A.Call, what: str, *, structural: bool):
    """The Python value of an argument known while flattening (parameters included, which
    become structural, with `structural`)."""
    if isinstance(v, ObjectVal):
        return v.data
    if isinstance(v, InstRef):
        return _object(lw, v, call, what)[1]
    if isinstance(v, ArrayVal) and not v.items:
        return []  # an empty table (its sizes are arguments of their own)
    try:
        if structural:
            return fold(_substitute(lw, v, call.span, what), call.span, what, None)
        return fold(v, call.span, what, None)
    except InstantiationError as e:
        if structural:
            d = e.diagnostics[0]
            raise InstantiationError(
                "I306", f"{d.message}; an external object is built before the run, so its "
                        f"arguments must be parameters or constants", call.span,
                hint=d.hint) from None
        raise


def _substitute(lw, v: Value, span, what: str) -> Value:
    """`v` with its parameters replaced by their values and the Modelica functions in it
    run (`Strings.isEmpty(fileName)`), only the taken branch of an if-expression
    evaluated: the literal value of a constructor argument."""
    sub = lambda x: _substitute(lw, x, span, what)  # noqa: E731
    match v:
        case ArrayVal(shape=shape, items=items):
            return ArrayVal(shape, tuple(sub(x) for x in items))
        case F.Var(name=n) if n != "time":
            return from_python(lw.ev.variable_value(n, span, what))
        case F.IfExp(condition=c, then=t, else_=f):
            return sub(t) if fold(sub(c), span, what, None) else sub(f)
        case F.Binary(op=op, left=a, right=b):
            return F.Binary(op, sub(a), sub(b))
        case F.Unary(op=op, operand=a):
            return F.Unary(op, sub(a))
        case F.ArrayLit(elements=els):
            return F.ArrayLit(tuple(sub(x) for x in els))
        case F.Call(func=f, args=args, index=index, part=part):
            ref = lw.ev.functions.function_of(f)
            args = tuple(sub(a) for a in args)
            if ref is None:
                return F.Call(f, args, index, part)
            result = lw.ev.interpret(ref, list(args), span) if index == 1 and not part \
                and not any(isinstance(a, F.ArrayLit) for a in args) else None
            if result is None:
                raise InstantiationError("I306", f"cannot evaluate {what} at compile time: "
                                                 f"the call of '{ref.full_name}' cannot be "
                                                 f"run before the run", span)
            return result
    return v


def _has_locals(lw, c_args: list[Value]) -> bool:
    """Whether an argument reads a function's local variable (in a body being built: the
    call is then left to run time)."""
    names: set[str] = set()
    for v in c_args:
        for x in (v.items if isinstance(v, ArrayVal) else (v,)):
            if isinstance(x, (F.Var, F.Call, F.Binary, F.Unary, F.IfExp, F.ArrayLit)):
                names |= F.variable_names(x)
    return any(n not in lw.ev.leaves and n != "time" for n in names)


def _literal_args(c_args: list[Value], objects: dict, call, what) -> list | None:
    """The Python values of the arguments other than objects, or None if one is not a
    literal."""
    out = []
    for i, v in enumerate(c_args):
        if i in objects:
            out.append(None)
            continue
        try:
            out.append(fold(v, call.span, what, None))
        except InstantiationError:
            return None
    return out


def _result(py, output) -> Value:
    """A Python result as a value of the output's declared type."""
    base = resolve_type(lookup_class(output.clause.type_name, output.env)).base.definition
    if isinstance(base, EnumerationType):
        i = int(py)
        return F.EnumLit(base.name, base.literals[i - 1], i)
    if isinstance(base, BuiltinType):
        if base.base is F.BaseType.INTEGER:
            return F.Lit(int(py))
        if base.base is F.BaseType.BOOLEAN:
            return F.Lit(bool(py))
        if base.base is F.BaseType.REAL and not isinstance(py, (list, tuple)):
            return F.Lit(float(py))
    return from_python(py)


def _as_arg(v: Value) -> F.Expr:
    if isinstance(v, ArrayVal):
        return F.ArrayLit(tuple(_as_arg(x) for x in v.items))
    return v
