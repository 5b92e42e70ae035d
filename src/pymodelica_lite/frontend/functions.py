"""Flat definitions of the Modelica functions a model calls (spec 12).

Consumes the function classes called (while their calls are lowered, frontend/calls.py);
produces `FlatFunction`s in `GlobalEnv.built_functions`, including the functions those
functions call. A function is specialized
to the sizes of its array arguments at each call (`P.f<u[3]>`): then every array in its
body has a known size, is split into scalars (`u[1]`, `u[2]`, ...) and every loop over one
is unrolled. Inputs, outputs and protected variables are plain local names (`Var("y")`).
"""

from __future__ import annotations

from ..flat import ir as F
from ..syntax import ast as A
from .builtins import BuiltinType, EnumerationType
from .evaluate import evaluate_scalar
from .lower import FlattenError
from .scope import ClassRef, GlobalEnv, lookup_class, resolve_type
from .statements import lower_statements
from .values import ArrayVal, RecordVal, index_tuples


def flat_functions(g: GlobalEnv) -> tuple[F.FlatFunction, ...]:
    """Every function called (each specialized when its call was lowered), by name."""
    return tuple(g.built_functions[n] for n in sorted(g.built_functions))


def specialized_name(full_name: str, input_names: list[str],
                     shapes: tuple[tuple[int, ...], ...]) -> str:
    """The name of a function specialized to the sizes of its array arguments, e.g.
    `P.poly<c[3]>`; a function without array arguments keeps its name."""
    sized = [f"{n}[{','.join(map(str, sh))}]" for n, sh in zip(input_names, shapes) if sh]
    return f"{full_name}<{','.join(sized)}>" if sized else full_name


def specialize(name: str, ref: ClassRef, shapes: tuple[tuple[int, ...], ...],
               g: GlobalEnv) -> F.FlatFunction:
    """The flat function `name`: `ref` with its array inputs of the sizes `shapes`, so
    that every array in its body (outputs and protected variables sized from the inputs,
    `size(v, 1)`) has a known size and every loop over one is unrolled (built once)."""
    fn = g.built_functions.get(name)
    if fn is not None:
        return fn
    if name in g.building_functions:
        raise FlattenError("F409", f"the function '{ref.full_name}' calls itself; recursive "
                                   f"functions are outside the subset",
                           ref.definition.span if isinstance(ref.definition, A.ClassDef)
                           else None)
    g.building_functions.add(name)
    try:
        fn = _function(name, ref, shapes, g)
    finally:
        g.building_functions.discard(name)
    g.built_functions[name] = fn
    return fn


def _param_type(el, env) -> F.BaseType:
    rt = resolve_type(lookup_class(el.clause.type_name, el.env))
    base = rt.base.definition
    if isinstance(base, BuiltinType):
        return base.base
    if isinstance(base, EnumerationType):
        return F.BaseType.ENUMERATION
    raise FlattenError("F409", f"the function variable '{el.name}' has the class type "
                               f"'{rt.base.full_name}'; only records (and predefined types) "
                               f"can be passed to functions", el.decl.span)


def record_type(el) -> ClassRef | None:
    """The record class of a function variable or record field, or None."""
    rt = resolve_type(lookup_class(el.clause.type_name, el.env))
    if rt.base.restriction in (A.Restriction.RECORD, A.Restriction.OPERATOR_RECORD):
        return rt.base
    return None


def record_fields(ref: ClassRef, g: GlobalEnv) -> list:
    """The public fields of a record class that travel with a record into and out of a
    function, in declaration order: parameters too, not constants (a constant has its
    value everywhere, and a record constructor leaves it out, spec 12.6)."""
    return [el for el in g.package_instance(ref).component_elements() if not el.protected
            and el.clause.type_prefix.variability is not A.Variability.CONSTANT]


def _record_constants(ref: ClassRef, g: GlobalEnv) -> list[tuple[str, object]]:
    """(name, value) of the public constants of a record class."""
    from .lower import lower

    out = []
    for el in g.package_instance(ref).component_elements():
        if not el.protected and el.clause.type_prefix.variability is A.Variability.CONSTANT \
                and el.mod.binding is not None:
            out.append((el.name, lower(el.mod.binding.expr, el.mod.binding.env)))
    return out


def _dims(el, env, fname: str, what: str | None = None) -> tuple[int, ...]:
    """The sizes of a function's output or protected variable (or of the field `what` of
    a record variable), in `env` (the inputs bound, so that `size(u, 1)` is known)."""
    out = _sizes(el, env, strict=True)
    if None in out:
        raise FlattenError("F409", f"the size of '{what or el.name}' in the function '{fname}' "
                                   f"is not known from the sizes of the arguments", el.decl.span,
                           hint="sizes may depend on the sizes of array inputs (size(u, 1)), "
                                "not on input values")
    return out  # type: ignore[return-value]


def _sizes(el, env, *, strict: bool = False) -> tuple[int | None, ...]:
    """The declared sizes of a function variable (None for ':' or a size that cannot be
    evaluated here, such as one given by an input's value); `strict`: an error in the size
    expression itself (an unknown name, say) is reported, not taken as unknown."""
    out: list[int | None] = []
    for s in (*el.clause.type_subscripts, *el.decl.subscripts):
        if isinstance(s, A.Colon):
            out.append(None)
            continue
        try:
            out.append(int(evaluate_scalar(s, _with(el.env, env), f"the size of '{el.name}'")))
        except FlattenError:
            if strict:
                raise
            out.append(None)
        except Exception:  # noqa: BLE001 - known only from the arguments
            out.append(None)
    return tuple(out)


def check_argument_shapes(ref: ClassRef, ins, args, span) -> None:
    """Each argument has as many dimensions as its input, of the declared sizes."""
    from .values import shape_of

    g = ref.env.global_env if hasattr(ref.env, "global_env") else ref.env
    env = g.package_instance(ref).env
    for el, a in zip(ins, args):
        want = _sizes(el, env)
        got = shape_of(a)
        if len(want) != len(got) or any(w is not None and w != n for w, n in zip(want, got)):
            def text(dims):
                return "a scalar" if not dims else "size [" + ", ".join(
                    ":" if d is None else str(d) for d in dims) + "]"
            raise FlattenError("F401", f"the argument '{el.name}' of '{ref.full_name}' has "
                                       f"{text(got)}, the function takes {text(want)}", span)


def _local(name: str, el, dims: tuple[int, ...], env, g: GlobalEnv, fname: str):
    """The value a function variable has in the body (scalars `Var("y")`, arrays split
    into `Var("y[2]")`, records into their fields `Var("h.L")`), and its flat parameters
    (one per scalar, array or record leaf) as (name, element, dims)."""
    rec = record_type(el)
    if rec is None:
        if dims:
            value = ArrayVal(dims, tuple(F.Var(name + "[" + ",".join(map(str, i)) + "]")
                                         for i in index_tuples(dims)))
        else:
            value = F.Var(name)
        return value, [(name, el, dims)]
    if dims:
        raise FlattenError("F409", f"'{el.name}' of the function '{fname}' is an array of "
                                   f"records; arrays of records in functions are outside the "
                                   f"subset", el.decl.span)
    rec_env = g.package_instance(rec).env
    fields, leaves = [], []
    for f in record_fields(rec, g):
        v, ls = _local(f"{name}.{f.name}", f, _dims(f, rec_env, fname, f"{name}.{f.name}"),
                       env, g, fname)
        fields.append((f.name, v))
        leaves.extend(ls)
    # constants are read (h.rho) but neither passed nor assigned: their values
    return RecordVal(rec.full_name, (*fields, *_record_constants(rec, g))), leaves


def _function(name: str, ref: ClassRef, shapes, g: GlobalEnv) -> F.FlatFunction:
    from .calls import function_signature

    inst = g.package_instance(ref)
    env = inst.env
    public_ins, _ = function_signature(ref)
    shape_of_input = {el.name: sh for el, sh in zip(public_ins, shapes)}
    ins, outs, prot = [], [], []
    local_env = env
    leaves_of: dict[str, list] = {}
    for el in inst.component_elements():
        c = el.clause.type_prefix.causality
        if c is A.Causality.INPUT and el.name in shape_of_input:
            dims = shape_of_input[el.name]
        elif c is A.Causality.INPUT:
            dims = tuple(d or 0 for d in _sizes(el, local_env))
        else:
            dims = _dims(el, local_env, ref.full_name)
        value, leaves_of[el.name] = _local(el.name, el, dims, local_env, g, ref.full_name)
        local_env = local_env.with_iterator(el.name, value)
    for el in inst.component_elements():
        c = el.clause.type_prefix.causality
        group = ins if c is A.Causality.INPUT else outs if c is A.Causality.OUTPUT else prot
        for leaf_name, leaf_el, dims in leaves_of[el.name]:
            group.append(F.FunctionParam(leaf_name, _param_type(leaf_el, env), dims))
    body: list[F.Statement] = []
    from .lower import lower
    from .statements import assignments

    for el in inst.component_elements():
        b = el.mod.binding
        c = el.clause.type_prefix.causality
        if b is not None and c is not A.Causality.INPUT:
            target = local_env.iterators[el.name]
            body.extend(assignments(target, lower(b.expr, _with(b.env, local_env)), el.decl.span))
    defaults = {}
    for el in inst.component_elements():
        b = el.mod.binding
        if b is not None and el.clause.type_prefix.causality is A.Causality.INPUT \
                and leaves_of[el.name] == [(el.name, el, ())]:
            defaults[el.name] = lower(b.expr, _with(b.env, local_env))
    ins = [F.FunctionParam(p.name, p.type, p.dims, defaults.get(p.name)) for p in ins]
    for section in inst.sections:
        if isinstance(section.node, A.AlgorithmSection):
            body.extend(lower_statements(section.node.statements, _with(section.env, local_env)))
    g.function_results[name] = [local_env.iterators[el.name] for el in inst.component_elements()
                                if el.clause.type_prefix.causality is A.Causality.OUTPUT
                                and not el.protected]
    return F.FlatFunction(name, tuple(ins), tuple(outs), tuple(prot), tuple(body),
                          ref.definition.span if isinstance(ref.definition, A.ClassDef) else None)


def _with(env, local_env):
    """`env` with the function's local names bound (they shadow everything else)."""
    e = env
    for k, v in local_env.iterators.items():
        e = e.with_iterator(k, v)
    return e
