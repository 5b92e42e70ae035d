"""Flat definitions of the Modelica functions a model calls (spec 12).

Consumes `GlobalEnv.function_refs` (filled while lowering calls); produces `FlatFunction`s
sorted by name, including the functions those functions call. In a function body the
inputs, outputs and protected variables are plain local names (`Var("u")`); arrays of
known size are split into `u[1]`, `u[2]`, ...
"""

from __future__ import annotations

from ..flat import ir as F
from ..syntax import ast as A
from .builtins import BuiltinType, EnumerationType
from .evaluate import evaluate_scalar
from .lower import FlattenError
from .scope import ClassRef, GlobalEnv, lookup_class, resolve_type
from .statements import lower_statements
from .values import ArrayVal, UnknownArray, index_tuples


def flat_functions(g: GlobalEnv) -> tuple[F.FlatFunction, ...]:
    done: dict[str, F.FlatFunction] = {}
    while len(done) < len(g.function_refs):
        for name in sorted(set(g.function_refs) - set(done)):
            done[name] = _function(g.function_refs[name], g)
    return tuple(done[n] for n in sorted(done))


def _param_type(el, env) -> F.BaseType:
    rt = resolve_type(lookup_class(el.clause.type_name, el.env))
    base = rt.base.definition
    if isinstance(base, BuiltinType):
        return base.base
    if isinstance(base, EnumerationType):
        return F.BaseType.ENUMERATION
    raise FlattenError("F409", f"the function argument '{el.name}' has the class type "
                               f"'{rt.base.full_name}'; record arguments are outside the subset",
                       el.decl.span)


def _dims(el) -> tuple[int | None, ...]:
    out: list[int | None] = []
    for s in (*el.clause.type_subscripts, *el.decl.subscripts):
        if isinstance(s, A.Colon):
            out.append(None)
            continue
        try:
            out.append(int(evaluate_scalar(s, el.env, f"the size of '{el.name}'")))
        except Exception:  # noqa: BLE001 - a size given by an input is known only at run time
            out.append(None)
    return tuple(out)


def _function(ref: ClassRef, g: GlobalEnv) -> F.FlatFunction:
    inst = g.package_instance(ref)
    env = inst.env
    ins, outs, prot = [], [], []
    local_env = env
    for el in inst.component_elements():
        dims = _dims(el)
        if dims and None not in dims:
            value = ArrayVal(dims, tuple(F.Var(el.name + "[" + ",".join(map(str, i)) + "]")
                                         for i in index_tuples(dims)))
        elif dims:
            value = UnknownArray(el.name, len(dims))
        else:
            value = F.Var(el.name)
        local_env = local_env.with_iterator(el.name, value)
    for el in inst.component_elements():
        p = F.FunctionParam(el.name, _param_type(el, env), _dims(el))
        c = el.clause.type_prefix.causality
        (ins if c is A.Causality.INPUT else outs if c is A.Causality.OUTPUT else prot).append(p)
    body: list[F.Statement] = []
    for el in inst.component_elements():
        b = el.mod.binding
        c = el.clause.type_prefix.causality
        if b is not None and c is not A.Causality.INPUT:
            from .lower import lower

            body.append(F.FlatAssign(F.Var(el.name), lower(b.expr, _with(b.env, local_env)),
                                     el.decl.span))
    defaults = {}
    for el in inst.component_elements():
        b = el.mod.binding
        if b is not None and el.clause.type_prefix.causality is A.Causality.INPUT:
            from .lower import lower

            defaults[el.name] = lower(b.expr, _with(b.env, local_env))
    ins = [F.FunctionParam(p.name, p.type, p.dims, defaults.get(p.name)) for p in ins]
    for section in inst.sections:
        if isinstance(section.node, A.AlgorithmSection):
            body.extend(lower_statements(section.node.statements, _with(section.env, local_env)))
    return F.FlatFunction(ref.full_name, tuple(ins), tuple(outs), tuple(prot), tuple(body),
                          ref.definition.span if isinstance(ref.definition, A.ClassDef) else None)


def _with(env, local_env):
    """`env` with the function's local names bound (they shadow everything else)."""
    e = env
    for k, v in local_env.iterators.items():
        e = e.with_iterator(k, v)
    return e
