"""Printer tests on hand-built ASTs (no parser): the exact text for the tricky cases of
precedence, indentation, sections, modifications, redeclarations and imports."""

from __future__ import annotations

import pytest

from pymodelica_lite.diagnostics import Span
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.printer import (
    print_class,
    print_equation,
    print_expr,
    print_statement,
    print_stored_definition,
    to_source,
)

S = Span("t.nmo", 1, 1, 1, 2)
B = A.BinaryOperator
U = A.UnaryOperator


# ------------------------------------------------------------------ builders


def ref(dotted: str, *subs: A.Subscript, is_global: bool = False) -> A.ComponentRef:
    """`ref("a.b", i)` is `a.b[i]` (subscripts go on the last part)."""
    names = dotted.split(".")
    parts = [A.RefPart(name=n, span=S) for n in names[:-1]]
    parts.append(A.RefPart(name=names[-1], subscripts=subs, span=S))
    return A.ComponentRef(parts=tuple(parts), is_global=is_global, span=S)


def name(dotted: str, is_global: bool = False) -> A.Name:
    return A.Name(parts=tuple(dotted.split(".")) if dotted else (), is_global=is_global, span=S)


def i(v: int) -> A.IntegerLit:
    return A.IntegerLit(value=v, span=S)


def real(text: str) -> A.RealLit:
    return A.RealLit(text=text, span=S)


def s(raw: str) -> A.StringLit:
    return A.StringLit(raw=raw, span=S)


def bin_(op: A.BinaryOperator, left: A.Expr, right: A.Expr) -> A.BinaryOp:
    return A.BinaryOp(op=op, left=left, right=right, span=S)


def un(op: A.UnaryOperator, operand: A.Expr) -> A.UnaryOp:
    return A.UnaryOp(op=op, operand=operand, span=S)


def call(func: str, *args: A.Expr, named: tuple[A.NamedArg, ...] = (),
         iterators: tuple[A.ForIndex, ...] = ()) -> A.Call:
    return A.Call(func=ref(func), args=args, named=named, iterators=iterators, span=S)


def idx(n: str, rng: A.Expr | None) -> A.ForIndex:
    return A.ForIndex(name=n, range=rng, span=S)


def rng(start: A.Expr, stop: A.Expr, step: A.Expr | None = None) -> A.Range:
    return A.Range(start=start, step=step, stop=stop, span=S)


def if_(cond: A.Expr, then: A.Expr, else_: A.Expr) -> A.IfExpr:
    return A.IfExpr(branches=((cond, then),), else_value=else_, span=S)


def desc(*strings: str, annotation: A.Annotation | None = None) -> A.Description:
    return A.Description(strings=tuple(map(s, strings)), annotation=annotation, span=S)


def cmod(*args: A.Argument) -> A.ClassModification:
    return A.ClassModification(arguments=args, span=S)


def emod(dotted: str, binding: A.Expr | None = None, *, each: bool = False,
         final: bool = False, cm: A.ClassModification | None = None) -> A.ElementModification:
    mod = None
    if binding is not None or cm is not None:
        mod = A.Modification(class_modification=cm, binding=binding, span=S)
    return A.ElementModification(name=name(dotted), modification=mod, each=each, final=final,
                                 span=S)


def ann(*args: A.Argument) -> A.Annotation:
    return A.Annotation(modification=cmod(*args), span=S)


def comp(type_name: str, *decls: A.ComponentDecl, **kw) -> A.ComponentClause:
    return A.ComponentClause(type_name=name(type_name), components=decls, span=S, **kw)


def decl(n: str, **kw) -> A.ComponentDecl:
    return A.ComponentDecl(name=n, span=S, **kw)


def long_class(n: str, restriction: A.Restriction, *sections: A.Section, **kw) -> A.ClassDef:
    spec_kw = {k: kw.pop(k) for k in ("description", "annotation", "is_extends",
                                      "extends_modification") if k in kw}
    spec = A.LongClassSpecifier(sections=sections, end_name=n, end_span=S, span=S, **spec_kw)
    return A.ClassDef(name=n, restriction=restriction, specifier=spec, name_span=S, span=S,
                      **kw)


def cdef(**kw) -> A.ClassDef:
    return A.ClassDef(name_span=S, **kw)


def public(*elements: A.Element) -> A.ElementSection:
    return A.ElementSection(visibility=A.Visibility.PUBLIC, elements=elements, span=S)


def protected(*elements: A.Element) -> A.ElementSection:
    return A.ElementSection(visibility=A.Visibility.PROTECTED, elements=elements, span=S)


def eq(lhs: A.Expr, rhs: A.Expr, d: A.Description | None = None) -> A.SimpleEquation:
    return A.SimpleEquation(lhs=lhs, rhs=rhs, description=d, span=S)


def assign(target: str, value: A.Expr) -> A.Assignment:
    return A.Assignment(target=ref(target), value=value, span=S)


a, b, c, x = ref("a"), ref("b"), ref("c"), ref("x")


# ------------------------------------------------------------------ expressions

EXPRESSIONS = [
    # unary minus binds like the additive level and applies to the whole first term
    (un(U.NEG, bin_(B.MUL, a, b)), "-a * b"),
    (bin_(B.MUL, un(U.NEG, a), b), "(-a) * b"),
    (un(U.NEG, bin_(B.POW, a, i(2))), "-a ^ 2"),
    (bin_(B.POW, un(U.NEG, a), i(2)), "(-a) ^ 2"),
    # ... and is only allowed at the start of an arithmetic expression
    (bin_(B.MUL, a, un(U.NEG, b)), "a * (-b)"),
    (bin_(B.ADD, a, un(U.NEG, b)), "a + (-b)"),
    (bin_(B.SUB, un(U.NEG, a), b), "-a - b"),
    (bin_(B.LT, a, un(U.NEG, b)), "a < -b"),
    (bin_(B.POW, a, un(U.NEG, b)), "a ^ (-b)"),
    (un(U.NEG, un(U.NEG, a)), "-(-a)"),
    (un(U.ENEG, bin_(B.ADD, a, b)), ".-(a + b)"),
    (un(U.POS, a), "+a"),
    # `^` is not associative
    (bin_(B.POW, bin_(B.POW, a, b), c), "(a ^ b) ^ c"),
    (bin_(B.POW, a, bin_(B.POW, b, c)), "a ^ (b ^ c)"),
    (bin_(B.EPOW, bin_(B.MUL, a, b), c), "(a * b) .^ c"),
    # left associativity
    (bin_(B.SUB, a, bin_(B.SUB, b, c)), "a - (b - c)"),
    (bin_(B.SUB, bin_(B.SUB, a, b), c), "a - b - c"),
    (bin_(B.DIV, a, bin_(B.MUL, b, c)), "a / (b * c)"),
    (bin_(B.DIV, bin_(B.MUL, a, b), c), "a * b / c"),
    (bin_(B.MUL, bin_(B.ADD, a, b), c), "(a + b) * c"),
    (bin_(B.ADD, a, bin_(B.MUL, b, c)), "a + b * c"),
    (bin_(B.EMUL, a, bin_(B.EADD, b, c)), "a .* (b .+ c)"),
    (bin_(B.OR, a, bin_(B.OR, b, c)), "a or (b or c)"),
    (bin_(B.OR, bin_(B.OR, a, b), c), "a or b or c"),
    (bin_(B.AND, bin_(B.OR, a, b), c), "(a or b) and c"),
    (bin_(B.OR, bin_(B.AND, a, b), c), "a and b or c"),
    # relations are not associative; `not` takes a relation
    (bin_(B.EQ, bin_(B.LT, a, b), c), "(a < b) == c"),
    (bin_(B.NE, a, bin_(B.GE, b, c)), "a <> (b >= c)"),
    (bin_(B.LE, bin_(B.ADD, a, i(1)), b), "a + 1 <= b"),
    (un(U.NOT, bin_(B.LT, a, b)), "not a < b"),
    (un(U.NOT, bin_(B.AND, a, b)), "not (a and b)"),
    (bin_(B.AND, un(U.NOT, a), b), "not a and b"),
    (bin_(B.AND, a, un(U.NOT, b)), "a and not b"),
    (un(U.NOT, un(U.NOT, a)), "not (not a)"),
    # if-expressions and ranges as operands
    (bin_(B.ADD, i(1), if_(c, a, b)), "1 + (if c then a else b)"),
    (bin_(B.MUL, if_(c, a, b), i(2)), "(if c then a else b) * 2"),
    (A.IfExpr(branches=((c, i(1)), (ref("d"), i(2))), else_value=if_(a, i(3), i(4)), span=S),
     "if c then 1 elseif d then 2 else if a then 3 else 4"),
    (if_(if_(a, b, c), i(1), i(2)), "if if a then b else c then 1 else 2"),
    (rng(i(1), ref("n")), "1:n"),
    (rng(i(1), ref("n"), i(2)), "1:2:n"),
    (rng(bin_(B.ADD, a, i(1)), un(U.NEG, b)), "a + 1:-b"),
    (rng(rng(i(1), i(2)), i(3)), "(1:2):3"),
    (rng(if_(c, i(1), i(2)), ref("n")), "(if c then 1 else 2):n"),
    (bin_(B.MUL, rng(i(1), i(3)), i(2)), "(1:3) * 2"),
    # primaries
    (real("1.5e-3"), "1.5e-3"),
    (s(r"a \"quoted\"\n"), r'"a \"quoted\"\n"'),
    (A.BoolLit(value=True, span=S), "true"),
    (A.BoolLit(value=False, span=S), "false"),
    (ref("a.b", i(1), A.Colon(span=S), A.End(span=S), is_global=True), ".a.b[1, :, end]"),
    (A.ComponentRef(parts=(A.RefPart(name="x", subscripts=(bin_(B.SUB, A.End(span=S), i(1)),),
                                     span=S), A.RefPart(name="'y z'", span=S)), span=S),
     "x[end - 1].'y z'"),
    (call("f", a, if_(c, a, b), named=(A.NamedArg(name="n", value=rng(i(1), i(2)), span=S),)),
     "f(a, if c then a else b, n = 1:2)"),
    (call("f"), "f()"),
    (call("der", x), "der(x)"),
    (call("sum", ref("x", ref("i")), iterators=(idx("i", rng(i(1), ref("n"))),)),
     "sum(x[i] for i in 1:n)"),
    (call("max", ref("x", ref("i"), ref("j")),
          iterators=(idx("i", None), idx("j", ref("m")))), "max(x[i, j] for i, j in m)"),
    (A.ArrayConstructor(elements=(i(1), i(2), i(3)), span=S), "{1, 2, 3}"),
    (A.ArrayConstructor(elements=(bin_(B.POW, ref("i"), i(2)),),
                        iterators=(idx("i", rng(i(1), ref("n"))),), span=S),
     "{i ^ 2 for i in 1:n}"),
    (A.MatrixConstructor(rows=((a, b), (c, ref("d"))), span=S), "[a, b; c, d]"),
    (bin_(B.MUL, i(2), A.MatrixConstructor(rows=((a,),), span=S)), "2 * [a]"),
]


@pytest.mark.parametrize(("expr", "text"), EXPRESSIONS, ids=[t for _, t in EXPRESSIONS])
def test_expression(expr: A.Expr, text: str) -> None:
    assert print_expr(expr) == text
    assert to_source(expr) == text


def test_reduction_with_two_arguments_is_rejected() -> None:
    bad = call("sum", a, b, iterators=(idx("i", None),))
    with pytest.raises(ValueError, match="exactly one expression"):
        print_expr(bad)


# ------------------------------------------------------------------ equations and statements


def test_simple_equation_with_description_and_annotation() -> None:
    e = eq(call("der", x), un(U.NEG, x), desc("decay", "rate", annotation=ann(emod("k", i(1)))))
    assert print_equation(e) == 'der(x) = -x "decay" + "rate" annotation(k = 1);'


def test_if_expression_on_the_left_of_an_equation_is_parenthesised() -> None:
    assert print_equation(eq(if_(c, a, b), if_(c, b, a))) == \
        "(if c then a else b) = if c then b else a;"


def test_structured_equations() -> None:
    body = (eq(ref("x", ref("i"), ref("j")), i(0)),)
    for_eq = A.ForEquation(indices=(idx("i", rng(i(1), ref("n"))), idx("j", ref("v"))),
                           body=body, span=S)
    if_eq = A.IfEquation(branches=((a, (for_eq,)), (b, ())),
                         else_body=(A.ConnectEquation(a=ref("p.n"), b=ref("q", i(2)), span=S),),
                         span=S)
    when_eq = A.WhenEquation(
        branches=((call("sample", i(0), real("0.1")),
                   (A.CallEquation(call=call("reinit", x, i(0)), span=S),)),
                  (c, (eq(x, i(1)),))),
        description=desc("w"), span=S)
    assert print_equation(if_eq) == "\n".join([
        "if a then",
        "  for i in 1:n, j in v loop",
        "    x[i, j] = 0;",
        "  end for;",
        "elseif b then",
        "else",
        "  connect(p.n, q[2]);",
        "end if;",
    ])
    assert print_equation(when_eq) == "\n".join([
        "when sample(0, 0.1) then",
        "  reinit(x, 0);",
        "elsewhen c then",
        "  x = 1;",
        'end when "w";',
    ])


def test_statements() -> None:
    tup = A.TupleAssignment(
        targets=A.OutputList(targets=(a, None, ref("b.c", i(1))), span=S),
        value=call("f", x), span=S)
    assert print_statement(tup) == "(a, , b.c[1]) := f(x);"
    loop = A.WhileStatement(condition=bin_(B.LT, ref("k"), i(10)), body=(
        assign("k", bin_(B.ADD, ref("k"), i(1))),
        A.IfStatement(branches=((bin_(B.GT, ref("k"), i(5)), (A.BreakStatement(span=S),)),),
                      else_body=(A.CallStatement(call=call("print", s("go")), span=S),),
                      span=S),
    ), span=S)
    for_st = A.ForStatement(indices=(idx("i", rng(i(1), i(3))),), body=(loop,), span=S)
    when_st = A.WhenStatement(branches=((c, (A.ReturnStatement(description=desc("r"),
                                                                span=S),)),), span=S)
    assert print_statement(for_st) == "\n".join([
        "for i in 1:3 loop",
        "  while k < 10 loop",
        "    k := k + 1;",
        "    if k > 5 then",
        "      break;",
        "    else",
        '      print("go");',
        "    end if;",
        "  end while;",
        "end for;",
    ])
    assert print_statement(when_st) == 'when c then\n  return "r";\nend when;'


# ------------------------------------------------------------------ classes


def test_nested_class_with_sections() -> None:
    inner = long_class(
        "M", A.Restriction.MODEL,
        public(comp("Real", decl("x", modification=A.Modification(
            class_modification=cmod(emod("start", i(1)), emod("fixed", A.BoolLit(value=True,
                                                                                   span=S))),
            span=S)))),
        protected(comp("Real", decl("k", modification=A.Modification(binding=real("2.0"),
                                                                     span=S)),
                       type_prefix=A.TypePrefix(variability=A.Variability.PARAMETER))),
        public(comp("Real", decl("y"), type_prefix=A.TypePrefix(causality=A.Causality.OUTPUT))),
        A.EquationSection(equations=(eq(call("der", x), un(U.NEG, bin_(B.MUL, ref("k"), x))),),
                          span=S),
        A.EquationSection(equations=(eq(x, i(1)),), initial=True, span=S),
        A.AlgorithmSection(statements=(assign("y", x),), span=S),
        A.AlgorithmSection(statements=(), initial=True, span=S),
        description=(s("a model"), s(" in P")),
        annotation=ann(emod("experiment", cm=cmod(emod("StopTime", real("10.0"))))),
    )
    pkg = long_class("P", A.Restriction.PACKAGE, public(inner), encapsulated=True)
    assert print_class(pkg) == "\n".join([
        "encapsulated package P",
        '  model M "a model" + " in P"',
        "    Real x(start = 1, fixed = true);",
        "  protected",
        "    parameter Real k = 2.0;",
        "  public",
        "    output Real y;",
        "  equation",
        "    der(x) = -k * x;",
        "  initial equation",
        "    x = 1;",
        "  algorithm",
        "    y := x;",
        "  initial algorithm",
        "    annotation(experiment(StopTime = 10.0));",
        "  end M;",
        "end P",
    ])


def test_stored_definition_with_within_and_prefixes() -> None:
    f = long_class("f", A.Restriction.FUNCTION,
                   public(comp("Real", decl("u"),
                               type_prefix=A.TypePrefix(causality=A.Causality.INPUT))),
                   purity=A.FunctionPurity.PURE, prefixes=A.ElementPrefixes(final=True))
    m = long_class("Base", A.Restriction.MODEL, public(), partial=True)
    sd = A.StoredDefinition(classes=(f, m), within=name("Lib.Sub"), span=S)
    assert print_stored_definition(sd) == (
        "within Lib.Sub;\n\n"
        "final pure function f\n  input Real u;\nend f;\n\n"
        "partial model Base\nend Base;\n"
    )
    top = A.StoredDefinition(classes=(m,), within=name(""), span=S)
    assert print_stored_definition(top) == "within;\n\npartial model Base\nend Base;\n"
    assert print_stored_definition(A.StoredDefinition(classes=(), span=S)) == "\n"


def test_imports() -> None:
    imports = public(
        A.ImportClause(kind=A.ImportKind.QUALIFIED, name=name("A.B.C"), span=S),
        A.ImportClause(kind=A.ImportKind.RENAMING, name=name("A.B.C"), alias="D",
                       description=desc("ren"), span=S),
        A.ImportClause(kind=A.ImportKind.UNQUALIFIED, name=name("A.B"), span=S),
        A.ImportClause(kind=A.ImportKind.MULTIPLE, name=name("A.B"), names=("C", "D"), span=S),
    )
    assert print_class(long_class("P", A.Restriction.PACKAGE, imports)) == "\n".join([
        "package P",
        "  import A.B.C;",
        '  import D = A.B.C "ren";',
        "  import A.B.*;",
        "  import A.B.{C, D};",
        "end P",
    ])


def test_component_clause_in_full() -> None:
    cc = comp(
        "SI.Force",
        decl("f", subscripts=(ref("n"),),
             modification=A.Modification(class_modification=cmod(emod("each start", i(0))),
                                         binding=A.ArrayConstructor(elements=(i(1),), span=S),
                                         span=S),
             condition=ref("use_f"), description=desc("force", annotation=ann(emod("Dialog")))),
        decl("g", modification=A.Modification(binding=i(2), assign=True, span=S)),
        decl("h", modification=A.Modification(is_break=True, span=S)),
        type_prefix=A.TypePrefix(connector=A.Connector.FLOW,
                                 variability=A.Variability.DISCRETE,
                                 causality=A.Causality.INPUT),
        type_subscripts=(i(3), A.Colon(span=S)),
        prefixes=A.ElementPrefixes(redeclare=True, final=True, inner=True, outer=True),
    )
    assert to_source(cc) == (
        "redeclare final inner outer flow discrete input SI.Force[3, :] "
        'f[n](each start = 0) = {1} if use_f "force" annotation(Dialog), g := 2, h = break;'
    )


def test_element_modifications_each_final_dotted() -> None:
    m = cmod(emod("a.b", i(1), each=True, final=True),
             A.ElementModification(name=name("c"), modification=A.Modification(
                 class_modification=cmod(), binding=real("1."), span=S),
                 description=(s("x"), s("y")), span=S),
             emod("d"))
    assert to_source(m) == '(each final a.b = 1, c() = 1. "x" + "y", d)'


def test_extends_clause() -> None:
    ext = A.ExtendsClause(name=name("Modelica.Icons.Example", is_global=True),
                          modification=cmod(emod("k", i(2), final=True)),
                          annotation=ann(emod("IconMap", cm=cmod(emod("primitivesVisible",
                                                                      A.BoolLit(value=False,
                                                                                span=S))))),
                          span=S)
    assert to_source(ext) == ("extends .Modelica.Icons.Example(final k = 2) "
                              "annotation(IconMap(primitivesVisible = false));")


def test_redeclare_with_constrainedby() -> None:
    comp_redecl = A.ElementRedeclaration(
        element=comp("Real", decl("x", modification=A.Modification(binding=i(1), span=S),
                                  description=desc("d"))),
        each=True, replaceable=True,
        constraining=A.ConstrainingClause(name=name("Real"), modification=cmod(emod("min", i(0))),
                                          span=S),
        span=S)
    short = A.ShortClassSpecifier(type_name=name("Lib.Pump"), modification=cmod(emod("k", i(1))),
                                  span=S)
    class_redecl = A.ElementRedeclaration(
        element=cdef(name="P", restriction=A.Restriction.MODEL, specifier=short, span=S),
        final=True, span=S)
    replaceable_only = A.ElementRedeclaration(
        element=comp("Real", decl("z")), redeclare=False, replaceable=True,
        constraining=A.ConstrainingClause(name=name("Real"), span=S), span=S)
    ext = A.ExtendsClause(name=name("Base"),
                          modification=cmod(comp_redecl, class_redecl, replaceable_only), span=S)
    assert to_source(ext) == (
        'extends Base(redeclare each replaceable Real x = 1 "d" constrainedby Real(min = 0), '
        "redeclare final model P = Lib.Pump(k = 1), replaceable Real z constrainedby Real);"
    )


def test_replaceable_elements_with_constrainedby() -> None:
    cons = A.ConstrainingClause(name=name("Lib.PartialPump"), modification=cmod(emod("n", i(1))),
                                description=desc("any pump"), span=S)
    cls = cdef(name="Pump", restriction=A.Restriction.MODEL,
                     specifier=A.ShortClassSpecifier(type_name=name("Lib.Pump"), span=S),
                     prefixes=A.ElementPrefixes(replaceable=True), constraining=cons, span=S)
    cmp = comp("Lib.Pump", decl("pump", description=desc("the pump")),
               prefixes=A.ElementPrefixes(replaceable=True), constraining=cons)
    assert to_source(cls) == ('replaceable model Pump = Lib.Pump '
                              'constrainedby Lib.PartialPump(n = 1) "any pump"')
    assert to_source(cmp) == ('replaceable Lib.Pump pump "the pump" '
                              'constrainedby Lib.PartialPump(n = 1) "any pump";')


def test_invalid_redeclaration_is_rejected() -> None:
    neither = A.ElementRedeclaration(element=comp("Real", decl("z")), redeclare=False, span=S)
    with pytest.raises(ValueError, match="redeclare"):
        to_source(neither)
    two = A.ElementRedeclaration(element=comp("Real", decl("y"), decl("z")), span=S)
    with pytest.raises(ValueError, match="one declaration"):
        to_source(two)


def test_short_and_enumeration_classes() -> None:
    short = cdef(
        name="Vec", restriction=A.Restriction.TYPE,
        specifier=A.ShortClassSpecifier(type_name=name("Real"), causality=A.Causality.INPUT,
                                        subscripts=(i(3),), modification=cmod(emod("unit",
                                                                                   s("m"))),
                                        description=desc("v", annotation=ann()), span=S),
        span=S)
    enum = cdef(
        name="Mode", restriction=A.Restriction.TYPE,
        specifier=A.EnumerationSpecifier(literals=(
            A.EnumLiteral(name="off", description=desc("Off"), span=S),
            A.EnumLiteral(name="on", span=S)), description=desc("mode"), span=S),
        span=S)
    open_enum = cdef(name="E", restriction=A.Restriction.TYPE,
                           specifier=A.EnumerationSpecifier(unspecified=True, span=S), span=S)
    assert print_class(short) == 'type Vec = input Real[3](unit = "m") "v" annotation()'
    assert print_class(enum) == 'type Mode = enumeration(off "Off", on) "mode"'
    assert print_class(open_enum) == "type E = enumeration(:)"


def test_class_extends_form_and_restrictions() -> None:
    ext = long_class("Pump", A.Restriction.MODEL,
                     public(comp("Real", decl("q"))),
                     is_extends=True, extends_modification=cmod(emod("n", i(2))),
                     description=(s("more"),))
    assert print_class(ext) == 'model extends Pump(n = 2) "more"\n  Real q;\nend Pump'
    plain = long_class("Pump", A.Restriction.MODEL, public(), is_extends=True)
    assert print_class(plain) == "model extends Pump\nend Pump"
    for restriction in (A.Restriction.OPERATOR_RECORD, A.Restriction.EXPANDABLE_CONNECTOR):
        cd = long_class("R", restriction, public())
        assert print_class(cd) == f"{restriction.value} R\nend R"
    op_fn = long_class("g", A.Restriction.OPERATOR_FUNCTION, public(),
                       purity=A.FunctionPurity.IMPURE)
    assert print_class(op_fn) == "impure operator function g\nend g"


def test_empty_end_name_falls_back_to_class_name() -> None:
    spec = A.LongClassSpecifier(sections=(public(),), end_span=S, span=S)
    cd = A.ClassDef(name="M", restriction=A.Restriction.BLOCK, specifier=spec, name_span=S,
                    span=S)
    assert print_class(cd) == "block M\nend M"


def test_to_source_rejects_unknown_nodes() -> None:
    with pytest.raises(TypeError):
        to_source(A.ElementPrefixes())
