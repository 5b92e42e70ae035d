"""Lowering of algorithm statements (models' algorithm sections and function bodies),
and `Lowering`, the whole lowering: expressions, calls and statements.

Consumes `syntax.ast` statements and their `Env`; produces `flat.ir` statements. Targets
must be scalar variables (array targets are split elementwise); for-loops with ranges
known at compile time are unrolled, so every target has a flat name.
"""

from __future__ import annotations

from ..errors import FlattenError, InstantiationError
from ..flat import ir as F
from ..syntax import ast as A
from .calls import CallLowering, function_signature, with_locals
from .lower import lookup_function
from .scope import Env
from .values import ArrayVal, InstRef, RecordVal, Value, from_python


def _targets(v, span) -> list[F.Expr]:
    if isinstance(v, ArrayVal):
        return [t for x in v.items for t in _targets(x, span)]
    if isinstance(v, F.Var):
        return [v]
    if isinstance(v, (InstRef, RecordVal)):
        raise FlattenError("F409", "assignments to whole records are outside the subset", span)
    raise FlattenError("F404", "the left side of ':=' must be a variable", span)


def _values(v) -> list[F.Expr]:
    if isinstance(v, ArrayVal):
        return [x for item in v.items for x in _values(item)]
    return [v]


def assignments(target: Value, value: Value, span) -> list[F.Statement]:
    """`target := value`, element by element for arrays and field by field for records
    (a function's record variables are records of their fields' variables)."""
    if isinstance(target, RecordVal):
        if not isinstance(value, RecordVal):
            raise FlattenError("F404", f"a record of type '{target.type_name}' can be assigned "
                                       f"only a record", span)
        given = dict(value.fields)
        # a constant field of the target holds its value, not a variable: not assigned
        fields = [(n, t) for n, t in target.fields if not _is_value(t)]
        missing = [n for n, _ in fields if n not in given]
        if missing:
            raise FlattenError("F404", f"the record assigned has no field "
                                       f"{', '.join(repr(n) for n in missing)} of "
                                       f"'{target.type_name}'", span)
        return [st for n, t in fields for st in assignments(t, given[n], span)]
    ts = _targets(target, span)
    vs = _values(value)
    if len(ts) != len(vs):
        raise FlattenError("F401", f"assignment of {len(vs)} value(s) to {len(ts)} "
                                   f"variable(s)", span)
    return [F.FlatAssign(t, v, span) for t, v in zip(ts, vs)]


def _is_value(v: Value) -> bool:
    """A literal (or an array or record of literals): a record constant's value."""
    if isinstance(v, ArrayVal):
        return all(_is_value(x) for x in v.items)
    if isinstance(v, RecordVal):
        return all(_is_value(x) for _, x in v.fields)
    return isinstance(v, (F.Lit, F.EnumLit))


class Lowering(CallLowering):
    """The lowering of expressions, calls and statements, for one flattening."""

    def lower_statements(self, stmts, env: Env) -> tuple[F.Statement, ...]:
        out: list[F.Statement] = []
        for st in stmts:
            out.extend(self._statement(st, env))
        return tuple(out)

    def _statement(self, st, env: Env) -> list[F.Statement]:
        match st:
            case A.Assignment(target=target, value=value):
                return assignments(self.lower(target, env), self.lower(value, env), st.span)
            case A.TupleAssignment(targets=outs, value=call):
                values = self.lower_outputs(call, env, len(outs.targets))
                return [a for t, v in zip(outs.targets, values) if t is not None
                        for a in assignments(self.lower(t, env), v, st.span)]
            case A.CallStatement(call=call):
                name = call.func.dotted
                if name in ("assert", "terminate"):
                    return [F.FlatCallStatement(self.lower_assert_like(call, env), st.span)]
                if name == "reinit":
                    return [F.FlatCallStatement(F.Call("reinit", (self.lower(call.args[0], env),
                                                                  self.lower(call.args[1], env))),
                                                st.span)]
                effect = self._effect(call, env)
                if effect is not None:
                    return effect
                value = self.lower(call, env)
                return [F.FlatCallStatement(value if isinstance(value, F.Call) else
                                            F.Call("noop", ()), st.span)]
            case A.IfStatement(branches=branches, else_body=else_body):
                bs = tuple((self.lower(c, env), self.lower_statements(b, env)) for c, b in branches)
                return [F.FlatIfStatement(bs, self.lower_statements(else_body, env), st.span)]
            case A.ForStatement(indices=indices, body=body):
                return self._for(indices, body, env)
            case A.WhileStatement(condition=cond, body=body):
                return [F.FlatWhileStatement(self.lower(cond, env),
                                             self.lower_statements(body, env), st.span)]
            case A.WhenStatement(branches=branches):
                bs = tuple((self.lower(c, env), self.lower_statements(b, env)) for c, b in branches)
                return [F.FlatWhenStatement(bs, st.span)]
            case A.BreakStatement():
                return [F.FlatBreak(st.span)]
            case A.ReturnStatement():
                return [F.FlatReturn(st.span)]
        raise FlattenError("F409", f"{type(st).__name__} is outside the subset", st.span)


    def _effect(self, call: A.Call, env: Env) -> list[F.Statement] | None:
        """A call statement of a function without outputs: its body inlined, the inputs
        bound to the arguments (its effects are its asserts: `Streams.error(message)` is
        `assert(false, message)`); `Streams.print` (the C function
        `ModelicaInternal_print`) prints nothing in pml. None for any other call."""
        target = lookup_function(call.func, env)
        if isinstance(target, str):
            return None
        d = target.definition
        if not isinstance(d, A.ClassDef) or not isinstance(d.specifier, A.LongClassSpecifier):
            return None
        x = d.specifier.external
        if x is not None:
            return [] if x.function == "ModelicaInternal_print" else None
        ins, outs = function_signature(target)
        if outs:
            return None
        inst = env.scope.package_instance(target)
        args = self.match_arguments(ins, call, env, f"'{target.full_name}'")
        if len(inst.component_elements()) != len(ins):
            return self._run_without_outputs(target, args, call)
        local = inst.env
        for p, a in zip(ins, args):
            local = local.with_iterator(p.name, a)
        out: list[F.Statement] = []
        for section in inst.sections:
            if isinstance(section.node, A.AlgorithmSection):
                out.extend(self.lower_statements(section.node.statements,
                                                 with_locals(section.env, local)))
        return out

    def _run_without_outputs(self, target, args, call: A.Call) -> list[F.Statement]:
        """A function without outputs but with protected variables (the MSL's
        `BooleanTable.isValidTable(table)`): run now, on the arguments' values (parameters
        become structural); it leaves nothing to the model."""
        try:
            known = [from_python(self.fold(a, call.span, "an argument")) for a in args]
        except InstantiationError as e:
            raise FlattenError("F409", f"'{target.full_name}' has no outputs but local "
                                       f"variables: pml runs such a call while translating, "
                                       f"and {e.diagnostics[0].message}", call.span) from None
        if self.ev.interpret(target, known, call.span, 0) is None:
            raise FlattenError("F409", f"pml cannot run '{target.full_name}' (no outputs, "
                                       f"local variables) while translating", call.span)
        return []

    def _for(self, indices, body, env: Env) -> list[F.Statement]:
        it = indices[0]
        out: list[F.Statement] = []
        try:
            values = self.iterator_values(it, env)
        except InstantiationError as e:
            if e.code != "I306" or not isinstance(it.range, A.Range) or len(indices) > 1:
                raise
            return [self._kept_loop(it, body, env)]
        for v in values:
            inner = env.with_iterator(it.name, v)
            if len(indices) > 1:
                out.extend(self._for(indices[1:], body, inner))
            else:
                for st in body:
                    if isinstance(st, (A.BreakStatement,)):
                        raise FlattenError("F409", "'break' in an unrolled for-loop is outside the "
                                                   "subset", st.span)
                    out.extend(self._statement(st, inner))
        return out


    def _kept_loop(self, it: A.ForIndex, body, env: Env) -> F.FlatForStatement:
        """A for-loop whose range is known only at run time (it depends on a function input):
        kept as a loop, `range` as the call ':'(start, [step,] stop)."""
        r = it.range
        bounds = (r.start, r.step, r.stop) if r.step is not None else (r.start, r.stop)
        parts = [self.lower(b, env) for b in bounds]
        inner = env.with_iterator(it.name, F.Var(it.name))
        stmts = self.lower_statements(body, inner)
        return F.FlatForStatement(it.name, F.Call(":", tuple(parts)), stmts, it.span)


    def lower_assert_like(self, call: A.Call, env: Env) -> F.Call:
        name = call.func.dotted
        if name == "terminate":
            if len(call.args) != 1:
                raise FlattenError("F404", "terminate(message) takes one argument", call.span)
            return F.Call("terminate", (self.lower(call.args[0], env),))
        args = list(call.args)
        level = None
        for na in call.named:
            if na.name == "level":
                level = na.value
            elif na.name in ("condition", "message"):
                args.insert(0 if na.name == "condition" else 1, na.value)
            else:
                raise FlattenError("F404", f"assert has no argument '{na.name}'", na.span)
        if len(args) == 3:
            level = args.pop()
        if len(args) != 2:
            raise FlattenError("F404", "assert(condition, message [, level]) takes two or three "
                                       "arguments", call.span)
        cond = self.lower(args[0], env)
        msg = self.lower(args[1], env)
        lv = self.lower(level, env) if level is not None else \
            F.EnumLit("AssertionLevel", "error", 2)
        return F.Call("assert", (cond, msg, lv))
