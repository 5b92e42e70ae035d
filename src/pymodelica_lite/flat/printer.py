"""Canonical text of a `FlatModel` (the format of `pml flatten` and of the golden files).

Consumes a FlatModel; produces Modelica-like text that is the same on every run: the
functions (by name), then the class with its variables in declaration order and its
equations in the order flattening produced them. Equations that do not come from an
equation section carry their origin as a trailing comment (`// connect`, `// binding`).
Numbers print as the shortest text that reads back to the same double.
"""

from __future__ import annotations

from . import ir as F

_PREC = {"or": 1, "and": 2, "not": 3, "<": 4, "<=": 4, ">": 4, ">=": 4, "==": 4, "<>": 4,
         "+": 5, "-": 5, "*": 6, "/": 6, "^": 8}
_ORIGIN = {
    F.OriginKind.BINDING: "binding",
    F.OriginKind.CONNECT_EQUALITY: "connect",
    F.OriginKind.FLOW_SUM: "flow sum",
    F.OriginKind.UNCONNECTED_FLOW: "unconnected flow",
    F.OriginKind.RECORD: "record",
}


def _num(x) -> str:
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if x != x:
        return "NaN"
    if x in (float("inf"), float("-inf")):
        return "1e309" if x > 0 else "-1e309"
    return repr(float(x))


def _string(s: str) -> str:
    out = s.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "\\t")
    return f'"{out}"'


def expr(e: F.Expr, prec: int = 0) -> str:
    """The text of a flat expression (parenthesised as needed inside precedence `prec`)."""
    match e:
        case F.Lit(value=v):
            if isinstance(v, str):
                return _string(v)
            text = _num(v)
            return f"({text})" if text.startswith("-") and prec > 0 else text
        case F.EnumLit(type_name=t, name=n):
            return f"{t}.{n}"
        case F.Var(name=n):
            return n
        case F.Unary(op=op, operand=a):
            if op == "not":
                s = f"not {expr(a, 3)}"
                return f"({s})" if prec > 3 else s
            s = f"-{expr(a, 6)}"
            return f"({s})" if prec > 0 else s
        case F.Binary(op=op, left=a, right=b):
            p = _PREC[op]
            if op == "^":
                s = f"{expr(a, p + 1)} ^ {expr(b, p + 1)}"
            elif p == 4:
                s = f"{expr(a, p + 1)} {op} {expr(b, p + 1)}"
            else:
                s = f"{expr(a, p)} {op} {expr(b, p + 1)}"
            return f"({s})" if prec > p else s
        case F.IfExp(condition=c, then=t, else_=f):
            s = f"if {expr(c)} then {expr(t)} else {expr(f)}"
            return f"({s})" if prec > 0 else s
        case F.Call(func=":", args=args):
            s = ":".join(expr(a, 5) for a in args)
            return f"({s})" if prec > 0 else s
        case F.Call(func=f, args=args, index=i, part=part):
            s = f"{f}({', '.join(expr(a) for a in args)})"
            return (s if i == 1 else f"{s}[{i}]") + part
        case F.ArrayLit(elements=els):
            return "{" + ", ".join(expr(x) for x in els) + "}"
    raise TypeError(f"not a flat expression: {e!r}")


def _type_name(v: F.FlatVar) -> str:
    return v.enum_type if v.type is F.BaseType.ENUMERATION else v.type.value


def variable(v: F.FlatVar) -> str:
    words = []
    if v.protected:
        words.append("protected")
    if v.flow:
        words.append("flow")
    if v.stream:
        words.append("stream")
    if v.variability is not F.Variability.CONTINUOUS:
        words.append(v.variability.value)
    if v.causality is not F.Causality.NONE:
        words.append(v.causality.value)
    words.append(_type_name(v))
    text = " ".join(words) + " " + v.name
    if v.attributes:
        text += "(" + ", ".join(f"{k} = {expr(x)}" for k, x in v.attributes) + ")"
    if v.binding is not None:
        text += f" = {expr(v.binding)}"
    if v.description:
        text += " " + _string(v.description)
    return text + ";"


def _branches(first: str, other: str, branches, else_body, item, indent: str) -> list[str]:
    """if/elseif/else or when/elsewhen blocks of equations or statements."""
    out = []
    for i, (c, body) in enumerate(branches):
        out.append(f"{indent}{first if i == 0 else other} {expr(c)} then")
        for x in body:
            out.extend(item(x, indent + "  "))
    if else_body:
        out.append(f"{indent}else")
        for x in else_body:
            out.extend(item(x, indent + "  "))
    out.append(f"{indent}end {first};")
    return out


def equation(eq: F.AnyEquation, indent: str) -> list[str]:
    match eq:
        case F.FlatEquation(lhs=l, rhs=r, origin=o):
            note = _ORIGIN.get(o.kind)
            return [f"{indent}{expr(l)} = {expr(r)};" + (f"  // {note}" if note else "")]
        case F.FlatCallEquation(call=c):
            return [f"{indent}{expr(c)};"]
        case F.FlatIfEquation(branches=branches, else_body=else_body):
            return _branches("if", "elseif", branches, else_body, equation, indent)
        case F.FlatWhenEquation(branches=branches):
            return _branches("when", "elsewhen", branches, (), equation, indent)
    raise TypeError(f"not a flat equation: {eq!r}")


def statement(st: F.Statement, indent: str) -> list[str]:
    match st:
        case F.FlatAssign(target=t, value=v):
            return [f"{indent}{expr(t)} := {expr(v)};"]
        case F.FlatCallStatement(call=c):
            return [f"{indent}{expr(c)};"]
        case F.FlatIfStatement(branches=branches, else_body=else_body):
            return _branches("if", "elseif", branches, else_body, statement, indent)
        case F.FlatForStatement(index=i, range=r, body=body):
            out = [f"{indent}for {i} in {expr(r)} loop"]
            for s in body:
                out.extend(statement(s, indent + "  "))
            return [*out, f"{indent}end for;"]
        case F.FlatWhileStatement(condition=c, body=body):
            out = [f"{indent}while {expr(c)} loop"]
            for s in body:
                out.extend(statement(s, indent + "  "))
            return [*out, f"{indent}end while;"]
        case F.FlatWhenStatement(branches=branches):
            return _branches("when", "elsewhen", branches, (), statement, indent)
        case F.FlatBreak():
            return [f"{indent}break;"]
        case F.FlatReturn():
            return [f"{indent}return;"]
    raise TypeError(f"not a flat statement: {st!r}")


def _param(kind: str, p: F.FunctionParam) -> str:
    dims = "[" + ", ".join(":" if d is None else str(d) for d in p.dims) + "]" if p.dims else ""
    default = f" = {expr(p.default)}" if p.default is not None else ""
    return f"  {kind}{p.type.value}{dims} {p.name}{default};"


def function(f: F.FlatFunction) -> list[str]:
    out = [f"function {f.name}"]
    out += [_param("input ", p) for p in f.inputs]
    out += [_param("output ", p) for p in f.outputs]
    if f.protected:
        out.append("protected")
        out += [_param("", p) for p in f.protected]
    out.append("algorithm")
    for st in f.algorithm:
        out.extend(statement(st, "  "))
    out.append(f"end {f.name};")
    return out


def print_flat(model: F.FlatModel) -> str:
    """The canonical text of `model`."""
    out: list[str] = []
    for f in model.functions:
        out.extend(function(f))
        out.append("")
    out.append(f"class {model.name}")
    out += ["  " + variable(v) for v in model.variables]
    if model.initial_equations:
        out.append("initial equation")
        for eq in model.initial_equations:
            out.extend(equation(eq, "  "))
    if model.initial_algorithms:
        for alg in model.initial_algorithms:
            out.append("initial algorithm")
            for st in alg.statements:
                out.extend(statement(st, "  "))
    if model.equations:
        out.append("equation")
        for eq in model.equations:
            out.extend(equation(eq, "  "))
    for alg in model.algorithms:
        out.append("algorithm")
        for st in alg.statements:
            out.extend(statement(st, "  "))
    out.append(f"end {model.name};")
    return "\n".join(out) + "\n"


def _shape_attribute(a: F.ShapeAttribute) -> str:
    """`name = value`, an array attribute written as nested braces."""
    def nest(items, shape):
        if not shape:
            return expr(items[0])
        step = len(items) // shape[0] if shape[0] else 0
        return "{" + ", ".join(nest(items[k * step:(k + 1) * step], shape[1:])
                               for k in range(shape[0])) + "}"

    return f"{a.name} = {nest(a.items, a.shape)}"


def print_drawing(drawing: F.Drawing) -> str:
    """The drawing of a flat model (`pml dump --stage=drawing`): each drawn component
    with its class, its frame and its primitives, the names resolved to flat names; then
    the animation settings and the drawings that were ignored."""
    out: list[str] = []
    for s in drawing.shapes:
        out.append(f"{s.component} ({s.class_name}): x = {expr(s.x)}, y = {expr(s.y)}, "
                   f"phi = {expr(s.phi)}, visible = {expr(s.visible)}")
        for p in s.primitives:
            args = ", ".join(_shape_attribute(a) for a in p.attributes)
            repeat = (f" for {p.repeat[0]} in 1:{expr(p.repeat[1])}"
                      if p.repeat is not None else "")
            out.append(f"  {p.kind.value}({args}){repeat}")
    if drawing.follow_x is not None or drawing.follow_y is not None:
        fx = expr(drawing.follow_x) if drawing.follow_x is not None else "-"
        fy = expr(drawing.follow_y) if drawing.follow_y is not None else "-"
        out.append(f"follow: x = {fx}, y = {fy}")
    for label in drawing.trace_labels:
        out.append(f"trace: {label}")
    for message in drawing.ignored:
        out.append(f"ignored: {message}")
    return "\n".join(out) + "\n" if out else "(nothing is drawn)\n"
