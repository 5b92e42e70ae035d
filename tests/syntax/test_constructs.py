"""One test per construct of the .nmo language (issue 2, "The language"): each parses a
small input and checks the AST node types and key fields against a hand-built expected
tree (spans are left out of equality, so the expected nodes carry a dummy span). The last
part checks inputs the strict subset must reject."""

from __future__ import annotations

import pytest

from pymodelica_lite.diagnostics import PmlError, Span
from pymodelica_lite.errors import ParseError
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.parser import parse

S = Span("t.mo", 1, 1, 1, 1)
B = A.BinaryOperator
U = A.UnaryOperator


# ------------------------------------------------------------------ builders of expected nodes


def ref(dotted: str, *subs: A.Subscript, is_global: bool = False) -> A.ComponentRef:
    """`ref("a.b", i)` is `a.b[i]` (the subscripts go on the last part)."""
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


def boolean(v: bool) -> A.BoolLit:
    return A.BoolLit(value=v, span=S)


def bop(op: str, left: A.Expr, right: A.Expr) -> A.BinaryOp:
    return A.BinaryOp(op=B(op), left=left, right=right, span=S)


def neg(operand: A.Expr) -> A.UnaryOp:
    return A.UnaryOp(op=U.NEG, operand=operand, span=S)


def uop(op: A.UnaryOperator, operand: A.Expr) -> A.UnaryOp:
    return A.UnaryOp(op=op, operand=operand, span=S)


def call(func: str | A.ComponentRef, *args: A.Expr, named: dict[str, A.Expr] | None = None,
         iterators: tuple[A.ForIndex, ...] = ()) -> A.Call:
    f = ref(func) if isinstance(func, str) else func
    nargs = tuple(A.NamedArg(name=k, value=v, span=S) for k, v in (named or {}).items())
    return A.Call(func=f, args=args, named=nargs, iterators=iterators, span=S)


def idx(n: str, rng_: A.Expr | None) -> A.ForIndex:
    return A.ForIndex(name=n, range=rng_, span=S)


def rng(start: A.Expr, stop: A.Expr, step: A.Expr | None = None) -> A.Range:
    return A.Range(start=start, step=step, stop=stop, span=S)


def cmod(*args: A.Argument) -> A.ClassModification:
    return A.ClassModification(arguments=args, span=S)


def mod(binding: A.Expr | None = None, cm: A.ClassModification | None = None, *,
        assign: bool = False) -> A.Modification:
    return A.Modification(class_modification=cm, binding=binding, assign=assign, span=S)


def emod(dotted: str, binding: A.Expr | None = None, *, cm: A.ClassModification | None = None,
         each: bool = False, final: bool = False, description: tuple[str, ...] = ()
         ) -> A.ElementModification:
    m = mod(binding, cm) if binding is not None or cm is not None else None
    return A.ElementModification(name=name(dotted), modification=m, each=each, final=final,
                                 description=tuple(map(s, description)), span=S)


def desc(*strings: str, annotation: A.Annotation | None = None) -> A.Description:
    return A.Description(strings=tuple(map(s, strings)), annotation=annotation, span=S)


def ann(*args: A.Argument) -> A.Annotation:
    return A.Annotation(modification=cmod(*args), span=S)


def decl(n: str, **kw) -> A.ComponentDecl:
    return A.ComponentDecl(name=n, span=S, **kw)


def comp(type_name: str | A.Name, *decls: A.ComponentDecl, **kw) -> A.ComponentClause:
    tn = name(type_name) if isinstance(type_name, str) else type_name
    return A.ComponentClause(type_name=tn, components=decls, span=S, **kw)


a, b, c, d, n, x, y = (ref(v) for v in "abcdnxy")


# ------------------------------------------------------------------ parsing helpers


def parse_text(text: str) -> A.StoredDefinition:
    return parse(text, "t.mo")


def one_class(text: str) -> A.ClassDef:
    sd = parse_text(text)
    assert len(sd.classes) == 1
    return sd.classes[0]


def spec_of(body: str) -> A.LongClassSpecifier:
    cd = one_class(f"model M\n{body}\nend M;\n")
    assert isinstance(cd.specifier, A.LongClassSpecifier)
    return cd.specifier


def elements(body: str) -> tuple[A.Element, ...]:
    return spec_of(body).elements


def element(body: str) -> A.Element:
    (e,) = elements(body)
    return e


def equations(body: str) -> tuple[A.Equation, ...]:
    secs = [s_ for s_ in spec_of("equation\n" + body).sections
            if isinstance(s_, A.EquationSection)]
    assert len(secs) == 1
    return secs[0].equations


def equation(body: str) -> A.Equation:
    (e,) = equations(body)
    return e


def statements(body: str) -> tuple[A.Statement, ...]:
    secs = [s_ for s_ in spec_of("algorithm\n" + body).sections
            if isinstance(s_, A.AlgorithmSection)]
    assert len(secs) == 1
    return secs[0].statements


def statement(body: str) -> A.Statement:
    (st,) = statements(body)
    return st


def expr(text: str) -> A.Expr:
    eq = equation(f"x = {text};")
    assert isinstance(eq, A.SimpleEquation)
    assert eq.lhs == x
    return eq.rhs


def rejects(text: str, code: str) -> ParseError:
    """The ParseError that `text` raises, which must have exactly `code`."""
    with pytest.raises(ParseError) as info:
        parse_text(text)
    err = info.value
    assert isinstance(err, PmlError)
    assert err.code == code, err.render()
    assert err.span is not None and err.span.file == "t.mo"
    return err


# ================================================================== stored definitions


def test_stored_definition_without_within() -> None:
    sd = parse_text("model A end A;")
    assert isinstance(sd, A.StoredDefinition)
    assert sd.within is None
    assert [cd.name for cd in sd.classes] == ["A"]
    assert sd.file == "t.mo"


def test_within_a_package() -> None:
    sd = parse_text("within Lib.Sub;\nmodel A end A;")
    assert sd.within == name("Lib.Sub")
    assert sd.within.is_global is False


def test_within_top_level() -> None:
    sd = parse_text("within;\nmodel A end A;")
    assert sd.within == A.Name(parts=(), span=S)


def test_several_classes_per_file() -> None:
    sd = parse_text("model A end A;\nblock B end B;\nfunction f end f;\n")
    assert [(cd.name, cd.restriction) for cd in sd.classes] == [
        ("A", A.Restriction.MODEL), ("B", A.Restriction.BLOCK), ("f", A.Restriction.FUNCTION)]


def test_empty_file() -> None:
    sd = parse_text("// nothing but a comment\n")
    assert sd.classes == () and sd.within is None


def test_final_stored_class() -> None:
    cd = one_class("final model A end A;")
    assert cd.prefixes == A.ElementPrefixes(final=True)


# ================================================================== class kinds and prefixes

KINDS = [
    ("class", A.Restriction.CLASS, A.FunctionPurity.DEFAULT),
    ("model", A.Restriction.MODEL, A.FunctionPurity.DEFAULT),
    ("block", A.Restriction.BLOCK, A.FunctionPurity.DEFAULT),
    ("connector", A.Restriction.CONNECTOR, A.FunctionPurity.DEFAULT),
    ("expandable connector", A.Restriction.EXPANDABLE_CONNECTOR, A.FunctionPurity.DEFAULT),
    ("record", A.Restriction.RECORD, A.FunctionPurity.DEFAULT),
    ("operator record", A.Restriction.OPERATOR_RECORD, A.FunctionPurity.DEFAULT),
    ("type", A.Restriction.TYPE, A.FunctionPurity.DEFAULT),
    ("package", A.Restriction.PACKAGE, A.FunctionPurity.DEFAULT),
    ("function", A.Restriction.FUNCTION, A.FunctionPurity.DEFAULT),
    ("pure function", A.Restriction.FUNCTION, A.FunctionPurity.PURE),
    ("impure function", A.Restriction.FUNCTION, A.FunctionPurity.IMPURE),
    ("operator function", A.Restriction.OPERATOR_FUNCTION, A.FunctionPurity.DEFAULT),
    ("impure operator function", A.Restriction.OPERATOR_FUNCTION, A.FunctionPurity.IMPURE),
    ("operator", A.Restriction.OPERATOR, A.FunctionPurity.DEFAULT),
]


@pytest.mark.parametrize(("kind", "restriction", "purity"), KINDS, ids=[k[0] for k in KINDS])
def test_class_kind(kind: str, restriction: A.Restriction, purity: A.FunctionPurity) -> None:
    cd = one_class(f"{kind} C \"doc\"\nend C;")
    assert isinstance(cd, A.ClassDef)
    assert cd.name == "C"
    assert cd.restriction is restriction
    assert cd.purity is purity
    assert cd.partial is False and cd.encapsulated is False
    assert isinstance(cd.specifier, A.LongClassSpecifier)
    assert cd.specifier.description == (s("doc"),)
    assert cd.specifier.end_name == "C"


@pytest.mark.parametrize(("prefix", "partial", "encapsulated"), [
    ("partial model", True, False),
    ("encapsulated model", False, True),
    ("encapsulated partial model", True, True),
    ("partial expandable connector", True, False),
    ("encapsulated partial pure function", True, True),
])
def test_class_prefixes(prefix: str, partial: bool, encapsulated: bool) -> None:
    cd = one_class(f"{prefix} C end C;")
    assert (cd.partial, cd.encapsulated) == (partial, encapsulated)


def test_end_name_is_recorded() -> None:
    cd = one_class("package P\n  model Inner\n  end Inner;\nend P;")
    assert cd.specifier.end_name == "P"
    (inner,) = cd.specifier.elements
    assert isinstance(inner, A.ClassDef)
    assert inner.name == inner.specifier.end_name == "Inner"


def test_end_name_must_match() -> None:
    err = rejects("model Foo\n  Real x;\nend Bar;\n", "P110")
    assert "Foo" in err.message and "Bar" in err.message
    assert (err.span.line, err.span.col) == (3, 5)


def test_nested_class_end_name_must_match() -> None:
    err = rejects("package P\n  model A\n  end B;\nend P;\n", "P110")
    assert err.span.line == 3


def test_long_class_extends_form() -> None:
    cd = one_class('model extends Base(k = 2) "doc"\n  Real y;\nend Base;')
    spec = cd.specifier
    assert cd.name == "Base"
    assert spec.is_extends is True
    assert spec.extends_modification == cmod(emod("k", i(2)))
    assert spec.description == (s("doc"),)
    assert spec.elements == (comp("Real", decl("y")),)


def test_nested_class_with_element_prefixes() -> None:
    (cd,) = elements("  encapsulated partial model Inner end Inner;")
    assert isinstance(cd, A.ClassDef)
    assert (cd.name, cd.partial, cd.encapsulated) == ("Inner", True, True)
    assert cd.prefixes == A.ElementPrefixes()


# ================================================================== short classes


def test_short_type_with_modification() -> None:
    cd = one_class('type Voltage = Real(unit="V");')
    assert cd.restriction is A.Restriction.TYPE and cd.name == "Voltage"
    assert cd.specifier == A.ShortClassSpecifier(
        type_name=name("Real"), modification=cmod(emod("unit", s("V"))), span=S)


def test_short_model_with_modification() -> None:
    cd = one_class("model M2 = M(p=2);")
    assert cd.restriction is A.Restriction.MODEL
    assert cd.specifier == A.ShortClassSpecifier(
        type_name=name("M"), modification=cmod(emod("p", i(2))), span=S)


@pytest.mark.parametrize(("text", "causality"), [
    ("connector RealInput = input Real;", A.Causality.INPUT),
    ("connector RealOutput = output Real;", A.Causality.OUTPUT),
    ("connector RealSignal = Real;", A.Causality.NONE),
])
def test_short_connector_with_causality(text: str, causality: A.Causality) -> None:
    cd = one_class(text)
    assert cd.restriction is A.Restriction.CONNECTOR
    assert cd.specifier == A.ShortClassSpecifier(type_name=name("Real"), causality=causality,
                                                 span=S)


def test_short_class_with_subscripts_description_and_annotation() -> None:
    cd = one_class('type Vec = .Modelica.Units.SI.Length[3](each min = 0) "v" annotation(A = 1);')
    assert cd.specifier == A.ShortClassSpecifier(
        type_name=name("Modelica.Units.SI.Length", is_global=True), subscripts=(i(3),),
        modification=cmod(emod("min", i(0), each=True)),
        description=desc("v", annotation=ann(emod("A", i(1)))), span=S)


def test_enumeration_with_descriptions() -> None:
    cd = one_class('type E = enumeration(a "doc a", b, \'c d\' "q") "the enum";')
    assert cd.restriction is A.Restriction.TYPE
    assert cd.specifier == A.EnumerationSpecifier(
        literals=(A.EnumLiteral(name="a", description=desc("doc a"), span=S),
                  A.EnumLiteral(name="b", span=S),
                  A.EnumLiteral(name="'c d'", description=desc("q"), span=S)),
        description=desc("the enum"), span=S)


def test_enumeration_unspecified() -> None:
    cd = one_class("type E = enumeration(:);")
    assert cd.specifier == A.EnumerationSpecifier(unspecified=True, span=S)


def test_enumeration_empty() -> None:
    cd = one_class("type E = enumeration();")
    assert cd.specifier == A.EnumerationSpecifier(span=S)


# ================================================================== extends, import, sections


def test_extends_with_modification_and_annotation() -> None:
    e = element("  extends Base(k = 1, final n = 2)"
                " annotation(IconMap(primitivesVisible = false));")
    assert e == A.ExtendsClause(
        name=name("Base"), modification=cmod(emod("k", i(1)), emod("n", i(2), final=True)),
        annotation=ann(emod("IconMap", cm=cmod(emod("primitivesVisible", boolean(False))))),
        span=S)


def test_extends_global_name() -> None:
    e = element("  extends .Modelica.Icons.Example;")
    assert e == A.ExtendsClause(name=name("Modelica.Icons.Example", is_global=True), span=S)


@pytest.mark.parametrize(("text", "expected"), [
    ("import Modelica.Units.SI;",
     A.ImportClause(kind=A.ImportKind.QUALIFIED, name=name("Modelica.Units.SI"), span=S)),
    ("import SI = Modelica.Units.SI;",
     A.ImportClause(kind=A.ImportKind.RENAMING, name=name("Modelica.Units.SI"), alias="SI",
                    span=S)),
    ("import Modelica.Math.*;",
     A.ImportClause(kind=A.ImportKind.UNQUALIFIED, name=name("Modelica.Math"), span=S)),
    ("import Modelica.Math.{sin, cos};",
     A.ImportClause(kind=A.ImportKind.MULTIPLE, name=name("Modelica.Math"),
                    names=("sin", "cos"), span=S)),
    ('import Modelica "the library";',
     A.ImportClause(kind=A.ImportKind.QUALIFIED, name=name("Modelica"),
                    description=desc("the library"), span=S)),
], ids=["qualified", "renaming", "unqualified", "multiple", "described"])
def test_import(text: str, expected: A.ImportClause) -> None:
    assert element("  " + text) == expected


def test_public_and_protected_sections() -> None:
    spec = spec_of("  Real a;\nprotected\n  Real b;\n  Real c;\npublic\n  Real d;")
    assert [(type(sec), sec.visibility) for sec in spec.sections] == [
        (A.ElementSection, A.Visibility.PUBLIC), (A.ElementSection, A.Visibility.PROTECTED),
        (A.ElementSection, A.Visibility.PUBLIC)]
    assert [[e.components[0].name for e in sec.elements] for sec in spec.sections] == [
        ["a"], ["b", "c"], ["d"]]
    assert [e.components[0].name for e in spec.elements] == ["a", "b", "c", "d"]


def test_implicit_public_section_is_always_first() -> None:
    spec = spec_of("protected\n  Real b;")
    assert spec.sections[0] == A.ElementSection(visibility=A.Visibility.PUBLIC, elements=(), span=S)
    assert spec.sections[1].visibility is A.Visibility.PROTECTED


# ================================================================== component clauses

TP = A.TypePrefix
EP = A.ElementPrefixes
PREFIXES = [
    ("flow", TP(connector=A.Connector.FLOW), EP()),
    ("stream", TP(connector=A.Connector.STREAM), EP()),
    ("discrete", TP(variability=A.Variability.DISCRETE), EP()),
    ("parameter", TP(variability=A.Variability.PARAMETER), EP()),
    ("constant", TP(variability=A.Variability.CONSTANT), EP()),
    ("input", TP(causality=A.Causality.INPUT), EP()),
    ("output", TP(causality=A.Causality.OUTPUT), EP()),
    ("inner", TP(), EP(inner=True)),
    ("outer", TP(), EP(outer=True)),
    ("inner outer", TP(), EP(inner=True, outer=True)),
    ("replaceable", TP(), EP(replaceable=True)),
    ("redeclare", TP(), EP(redeclare=True)),
    ("final", TP(), EP(final=True)),
    ("parameter input", TP(variability=A.Variability.PARAMETER, causality=A.Causality.INPUT), EP()),
    ("flow discrete output",
     TP(connector=A.Connector.FLOW, variability=A.Variability.DISCRETE,
        causality=A.Causality.OUTPUT), EP()),
    ("redeclare final inner outer replaceable constant",
     TP(variability=A.Variability.CONSTANT),
     EP(redeclare=True, final=True, inner=True, outer=True, replaceable=True)),
]


@pytest.mark.parametrize(("prefix", "type_prefix", "prefixes"), PREFIXES,
                         ids=[p[0] for p in PREFIXES])
def test_component_prefixes(prefix: str, type_prefix: A.TypePrefix,
                            prefixes: A.ElementPrefixes) -> None:
    e = element(f"  {prefix} Real v;")
    assert e == comp("Real", decl("v"), type_prefix=type_prefix, prefixes=prefixes)


def test_each_prefix_in_a_modification() -> None:
    e = element("  Real v[3](each start = 0, each final fixed = true);")
    (dc,) = e.components
    assert dc.modification == mod(cm=cmod(emod("start", i(0), each=True),
                                          emod("fixed", boolean(True), each=True, final=True)))


def test_several_declarations_in_one_clause() -> None:
    e = element("  parameter Real a, b = 2, c[3];")
    assert e == comp("Real", decl("a"), decl("b", modification=mod(i(2))),
                     decl("c", subscripts=(i(3),)),
                     type_prefix=TP(variability=A.Variability.PARAMETER))


def test_array_subscripts_on_type_and_name() -> None:
    e = element("  Real[3, n + 1] m[:, 2];")
    assert e.type_subscripts == (i(3), bop("+", n, i(1)))
    (dc,) = e.components
    assert dc.subscripts == (A.Colon(span=S), i(2))


def test_global_type_name() -> None:
    e = element("  .Modelica.Units.SI.Voltage v;")
    assert e.type_name == name("Modelica.Units.SI.Voltage", is_global=True)


def test_nested_modifications_with_each_and_final() -> None:
    e = element('  M m(a(b = 1, each c = 2) = 3, final d(start = 0), x.start = 1 "s");')
    (dc,) = e.components
    assert dc.modification == mod(cm=cmod(
        A.ElementModification(name=name("a"), modification=mod(
            i(3), cmod(emod("b", i(1)), emod("c", i(2), each=True))), span=S),
        emod("d", cm=cmod(emod("start", i(0))), final=True),
        emod("x.start", i(1), description=("s",)),
    ))


def test_modification_forms() -> None:
    e = element("  Real a := 1, b = break, c(start = 1);")
    ma, mb, mc = (dc.modification for dc in e.components)
    assert ma == mod(i(1), assign=True)
    assert mb == A.Modification(is_break=True, span=S)
    assert mc == mod(cm=cmod(emod("start", i(1))))


def test_redeclarations_in_a_modification() -> None:
    e = element("  M m(redeclare Real x = 1, redeclare each final model B = C,"
                " replaceable Real y);")
    (dc,) = e.components
    rx, rb, ry = dc.modification.class_modification.arguments
    assert rx == A.ElementRedeclaration(
        element=comp("Real", decl("x", modification=mod(i(1)))), span=S)
    assert isinstance(rb, A.ElementRedeclaration)
    assert (rb.redeclare, rb.each, rb.final, rb.replaceable) == (True, True, True, False)
    assert isinstance(rb.element, A.ClassDef) and rb.element.name == "B"
    assert rb.element.specifier == A.ShortClassSpecifier(type_name=name("C"), span=S)
    assert ry == A.ElementRedeclaration(element=comp("Real", decl("y")), redeclare=False,
                                        replaceable=True, span=S)


def test_constrainedby_on_a_component() -> None:
    e = element('  replaceable parameter Real k = 1 constrainedby Real(min = 0) "any real";')
    assert e.prefixes == EP(replaceable=True)
    assert e.constraining == A.ConstrainingClause(
        name=name("Real"), modification=cmod(emod("min", i(0))), description=desc("any real"),
        span=S)
    assert e.components == (decl("k", modification=mod(i(1))),)


def test_constrainedby_on_a_class() -> None:
    (cd,) = elements("  replaceable model Inner = Default(n = 2)"
                     ' constrainedby Partial(n = 2) "doc";')
    assert isinstance(cd, A.ClassDef) and cd.name == "Inner"
    assert cd.prefixes == EP(replaceable=True)
    assert cd.specifier == A.ShortClassSpecifier(type_name=name("Default"),
                                                 modification=cmod(emod("n", i(2))), span=S)
    assert cd.constraining == A.ConstrainingClause(
        name=name("Partial"), modification=cmod(emod("n", i(2))), description=desc("doc"),
        span=S)


def test_constrainedby_in_a_redeclaration() -> None:
    e = element("  M m(redeclare replaceable model B = C constrainedby P(k = 1));")
    (r,) = e.components[0].modification.class_modification.arguments
    assert isinstance(r, A.ElementRedeclaration)
    assert (r.redeclare, r.replaceable) == (True, True)
    assert r.constraining == A.ConstrainingClause(
        name=name("P"), modification=cmod(emod("k", i(1))), span=S)


def test_conditional_component() -> None:
    e = element('  Real v if use_v and n > 0 "doc";')
    (dc,) = e.components
    assert dc == decl("v", condition=bop("and", ref("use_v"), bop(">", n, i(0))),
                      description=desc("doc"))


def test_description_string_concatenation() -> None:
    (dc,) = element('  Real v "a" + "b" + "c";').components
    assert dc.description == desc("a", "b", "c")
    assert dc.description.text == "abc"


def test_class_description_concatenation() -> None:
    cd = one_class('model M "one " + "two"\nend M;')
    assert cd.specifier.description == (s("one "), s("two"))


def test_component_annotation() -> None:
    (dc,) = element('  Real v "doc" annotation(Dialog(group = "G"));').components
    assert dc.description == desc("doc", annotation=ann(
        emod("Dialog", cm=cmod(emod("group", s("G"))))))


def test_class_annotation_experiment_and_documentation_are_kept() -> None:
    cd = one_class(
        'model M\n  Real x;\nequation\n  x = 1;\n'
        '  annotation(experiment(StartTime = 0, StopTime = 10, Tolerance = 1e-6),\n'
        '    Documentation(info = "<html><p>M</p></html>", revisions = "r1"));\n'
        'end M;\n')
    assert cd.specifier.annotation == ann(
        emod("experiment", cm=cmod(emod("StartTime", i(0)), emod("StopTime", i(10)),
                                   emod("Tolerance", real("1e-6")))),
        emod("Documentation", cm=cmod(emod("info", s("<html><p>M</p></html>")),
                                      emod("revisions", s("r1")))),
    )


def test_class_annotation_in_a_package_with_elements_only() -> None:
    cd = one_class('package P\n  model A end A;\n  annotation(Documentation(info = "i"));\nend P;')
    assert cd.specifier.annotation == ann(emod("Documentation", cm=cmod(emod("info", s("i")))))
    assert [e.name for e in cd.specifier.elements] == ["A"]


# ================================================================== sections


def test_equation_and_algorithm_sections() -> None:
    spec = spec_of("  Real x;\ninitial equation\n  x = 0;\nequation\n  x = 1;\n"
                   "initial algorithm\n  x := 2;\nalgorithm\n  x := 3;\nequation\n")
    kinds = [(type(sec).__name__, getattr(sec, "initial", None)) for sec in spec.sections]
    assert kinds == [("ElementSection", None), ("EquationSection", True),
                     ("EquationSection", False), ("AlgorithmSection", True),
                     ("AlgorithmSection", False), ("EquationSection", False)]
    assert spec.sections[1].equations == (A.SimpleEquation(lhs=x, rhs=i(0), span=S),)
    assert spec.sections[3].statements == (A.Assignment(target=x, value=i(2), span=S),)
    assert spec.sections[5].equations == ()


def test_element_section_after_equations() -> None:
    spec = spec_of("equation\n  x = 1;\nprotected\n  Real x;")
    assert [type(sec) for sec in spec.sections] == [A.ElementSection, A.EquationSection,
                                                    A.ElementSection]
    assert spec.sections[2].visibility is A.Visibility.PROTECTED


# ================================================================== equations


def test_simple_equation_with_description() -> None:
    assert equation('der(x) = -x "decay";') == A.SimpleEquation(
        lhs=call("der", x), rhs=neg(x), description=desc("decay"), span=S)


def test_connect() -> None:
    eq = equation('connect(a.p, b.n[2]) "wire" annotation(Line(points = {{0, 0}, {1, 1}}));')
    assert isinstance(eq, A.ConnectEquation)
    assert eq.a == ref("a.p")
    assert eq.b == ref("b.n", i(2))
    pts = A.ArrayConstructor(elements=(A.ArrayConstructor(elements=(i(0), i(0)), span=S),
                                       A.ArrayConstructor(elements=(i(1), i(1)), span=S)), span=S)
    assert eq.description == desc("wire", annotation=ann(
        emod("Line", cm=cmod(emod("points", pts)))))


@pytest.mark.parametrize(("head", "indices"), [
    ("i in 1:n", (idx("i", rng(i(1), n)),)),
    ("i in 1:2:n", (idx("i", rng(i(1), n, step=i(2))),)),
    ("i in v", (idx("i", ref("v")),)),
    ("i in {1, 3, 5}", (idx("i", A.ArrayConstructor(elements=(i(1), i(3), i(5)), span=S)),)),
    ("i in 1:n, j in 1:2", (idx("i", rng(i(1), n)), idx("j", rng(i(1), i(2))))),
    ("i", (idx("i", None),)),
], ids=["range", "step-range", "array-variable", "array-literal", "two-indices", "no-range"])
def test_for_equation(head: str, indices: tuple[A.ForIndex, ...]) -> None:
    eq = equation(f"for {head} loop\n  x[i] = i;\n  y[i] = 0;\nend for;")
    assert eq == A.ForEquation(indices=indices, body=(
        A.SimpleEquation(lhs=ref("x", ref("i")), rhs=ref("i"), span=S),
        A.SimpleEquation(lhs=ref("y", ref("i")), rhs=i(0), span=S)), span=S)


def test_nested_for_equations() -> None:
    eq = equation("for i in 1:n loop\n for j in 1:n loop\n  x[i, j] = 0;\n end for;\nend for;")
    (inner,) = eq.body
    assert isinstance(inner, A.ForEquation)
    assert inner.body == (A.SimpleEquation(lhs=ref("x", ref("i"), ref("j")), rhs=i(0), span=S),)


def test_if_equation() -> None:
    eq = equation("if a > 0 then\n  x = 1;\nelseif b then\n  x = 2;\n  y = 2;\n"
                  "elseif c then\nelse\n  x = 3;\nend if;")
    assert eq == A.IfEquation(
        branches=((bop(">", a, i(0)), (A.SimpleEquation(lhs=x, rhs=i(1), span=S),)),
                  (b, (A.SimpleEquation(lhs=x, rhs=i(2), span=S),
                       A.SimpleEquation(lhs=y, rhs=i(2), span=S))),
                  (c, ())),
        else_body=(A.SimpleEquation(lhs=x, rhs=i(3), span=S),), span=S)


def test_if_equation_without_else() -> None:
    eq = equation("if a then\n  x = 1;\nend if;")
    assert isinstance(eq, A.IfEquation)
    assert len(eq.branches) == 1 and eq.else_body == ()


def test_when_equation_with_elsewhen_reinit_terminate() -> None:
    eq = equation('when x > 1 then\n  reinit(v, 0);\nelsewhen {a, b} then\n'
                  '  terminate("done");\nelsewhen initial() then\n  y = pre(y) + 1;\nend when;')
    assert eq == A.WhenEquation(branches=(
        (bop(">", x, i(1)), (A.CallEquation(call=call("reinit", ref("v"), i(0)), span=S),)),
        (A.ArrayConstructor(elements=(a, b), span=S),
         (A.CallEquation(call=call("terminate", s("done")), span=S),)),
        (call("initial"), (A.SimpleEquation(lhs=y, rhs=bop("+", call("pre", y), i(1)), span=S),)),
    ), span=S)


def test_assert_equation_with_named_level() -> None:
    eq = equation('assert(x > 0, "x positive", level = AssertionLevel.warning);')
    assert eq == A.CallEquation(call=call("assert", bop(">", x, i(0)), s("x positive"),
                                          named={"level": ref("AssertionLevel.warning")}), span=S)


def test_equation_with_if_expression_on_the_left() -> None:
    eq = equation("(if a then x else y) = 1;")
    assert eq == A.SimpleEquation(lhs=A.IfExpr(branches=((a, x),), else_value=y, span=S),
                                  rhs=i(1), span=S)


# ================================================================== statements


def test_assignments() -> None:
    sts = statements("x := 1;\nx[i, end] := 2;\na.b[1].c := -x;")
    assert sts == (
        A.Assignment(target=x, value=i(1), span=S),
        A.Assignment(target=ref("x", ref("i"), A.End(span=S)), value=i(2), span=S),
        A.Assignment(target=A.ComponentRef(parts=(
            A.RefPart(name="a", span=S), A.RefPart(name="b", subscripts=(i(1),), span=S),
            A.RefPart(name="c", span=S)), span=S), value=neg(x), span=S),
    )


def test_tuple_assignment_with_empty_slot() -> None:
    st = statement("(a, , b) := f(x);")
    assert st == A.TupleAssignment(
        targets=A.OutputList(targets=(a, None, b), span=S), value=call("f", x), span=S)


def test_tuple_assignment_two_targets() -> None:
    st = statement("(a, b) := Modelica.Math.f(x, n = 2);")
    assert st.targets.targets == (a, b)
    assert st.value == call("Modelica.Math.f", x, named={"n": i(2)})


def test_call_statements() -> None:
    sts = statements('assert(x > 0, "m");\nterminate("t");\nreinit(x, 0);\nf();')
    assert sts == (
        A.CallStatement(call=call("assert", bop(">", x, i(0)), s("m")), span=S),
        A.CallStatement(call=call("terminate", s("t")), span=S),
        A.CallStatement(call=call("reinit", x, i(0)), span=S),
        A.CallStatement(call=call("f"), span=S),
    )


def test_while_break_return() -> None:
    st = statement("while x < 10 loop\n  x := x + 1;\n  if x > n then\n    break;\n  end if;\n"
                   "  return;\nend while;")
    assert st == A.WhileStatement(condition=bop("<", x, i(10)), body=(
        A.Assignment(target=x, value=bop("+", x, i(1)), span=S),
        A.IfStatement(branches=((bop(">", x, n), (A.BreakStatement(span=S),)),), span=S),
        A.ReturnStatement(span=S),
    ), span=S)


def test_if_statement_with_elseif_else() -> None:
    st = statement("if a then\n  x := 1;\nelseif b then\n  x := 2;\n"
                   "else\n  x := 3;\n  y := 3;\nend if;")
    assert st == A.IfStatement(
        branches=((a, (A.Assignment(target=x, value=i(1), span=S),)),
                  (b, (A.Assignment(target=x, value=i(2), span=S),))),
        else_body=(A.Assignment(target=x, value=i(3), span=S),
                   A.Assignment(target=y, value=i(3), span=S)), span=S)


def test_for_statement_several_indices() -> None:
    st = statement("for i in 1:n, j in v loop\n  x := x + i * j;\nend for;")
    assert st == A.ForStatement(
        indices=(idx("i", rng(i(1), n)), idx("j", ref("v"))),
        body=(A.Assignment(target=x, value=bop("+", x, bop("*", ref("i"), ref("j"))), span=S),),
        span=S)


def test_when_statement_with_elsewhen() -> None:
    st = statement("when a then\n  x := 1;\nelsewhen b then\n  x := 2;\nend when;")
    assert st == A.WhenStatement(branches=(
        (a, (A.Assignment(target=x, value=i(1), span=S),)),
        (b, (A.Assignment(target=x, value=i(2), span=S),))), span=S)


def test_statement_description() -> None:
    st = statement('x := 1 "set";')
    assert st.description == desc("set")


def test_function_with_algorithm() -> None:
    cd = one_class("function f\n  input Real u;\n  output Real y;\nprotected\n  Real t;\n"
                   "algorithm\n  t := u * 2;\n  y := t;\nend f;")
    assert cd.restriction is A.Restriction.FUNCTION
    ins = [e for e in cd.specifier.elements if e.type_prefix.causality is A.Causality.INPUT]
    assert [e.components[0].name for e in ins] == ["u"]
    (alg,) = [sec for sec in cd.specifier.sections if isinstance(sec, A.AlgorithmSection)]
    assert len(alg.statements) == 2


# ================================================================== expressions

EXPRESSIONS = [
    # unary minus applies to a whole term and binds weaker than ^
    ("-a^2", neg(bop("^", a, i(2)))),
    ("-a * b", neg(bop("*", a, b))),
    ("-a + b", bop("+", neg(a), b)),
    ("- a - b", bop("-", neg(a), b)),
    ("+a", uop(U.POS, a)),
    (".-a", uop(U.ENEG, a)),
    # left associativity
    ("a - b - c", bop("-", bop("-", a, b), c)),
    ("a / b * c", bop("*", bop("/", a, b), c)),
    ("a - b + c", bop("+", bop("-", a, b), c)),
    # the ladder
    ("a + b * c", bop("+", a, bop("*", b, c))),
    ("a * b ^ c", bop("*", a, bop("^", b, c))),
    ("a * b + c * d", bop("+", bop("*", a, b), bop("*", c, d))),
    ("a + b < c * d", bop("<", bop("+", a, b), bop("*", c, d))),
    ("a or b and c", bop("or", a, bop("and", b, c))),
    ("a and b or c", bop("or", bop("and", a, b), c)),
    ("a or b or c", bop("or", bop("or", a, b), c)),
    ("not a < b", uop(U.NOT, bop("<", a, b))),
    ("not a and b", bop("and", uop(U.NOT, a), b)),
    ("a < b and c >= d", bop("and", bop("<", a, b), bop(">=", c, d))),
    ("(a + b) * c", bop("*", bop("+", a, b), c)),
    ("a ^ (b ^ c)", bop("^", a, bop("^", b, c))),
    ("(a ^ b) ^ c", bop("^", bop("^", a, b), c)),
    ("a * (-b)", bop("*", a, neg(b))),
    # relations
    ("a < b", bop("<", a, b)),
    ("a <= b", bop("<=", a, b)),
    ("a > b", bop(">", a, b)),
    ("a >= b", bop(">=", a, b)),
    ("a == b", bop("==", a, b)),
    ("a <> b", bop("<>", a, b)),
    # element-wise operators
    ("a .* b", bop(".*", a, b)),
    ("a ./ b", bop("./", a, b)),
    ("a .+ b", bop(".+", a, b)),
    ("a .- b", bop(".-", a, b)),
    ("a .^ 2", bop(".^", a, i(2))),
    ("a.*b./c", bop("./", bop(".*", a, b), c)),
    ("2 * a .+ b", bop(".+", bop("*", i(2), a), b)),
    # if-expressions
    ("if a then 1 else 2", A.IfExpr(branches=((a, i(1)),), else_value=i(2), span=S)),
    ("if a then 1 elseif b then 2 else 3",
     A.IfExpr(branches=((a, i(1)), (b, i(2))), else_value=i(3), span=S)),
    ("if a then 1 else 2 + 3",
     A.IfExpr(branches=((a, i(1)),), else_value=bop("+", i(2), i(3)), span=S)),
    ("1 + (if a then b else c)",
     bop("+", i(1), A.IfExpr(branches=((a, b),), else_value=c, span=S))),
    ("if a then if b then 1 else 2 else 3",
     A.IfExpr(branches=((a, A.IfExpr(branches=((b, i(1)),), else_value=i(2), span=S)),),
              else_value=i(3), span=S)),
    # ranges
    ("1:n", rng(i(1), n)),
    ("1:2:n + 1", rng(i(1), bop("+", n, i(1)), step=i(2))),
    ("a + 1:b - 1", rng(bop("+", a, i(1)), bop("-", b, i(1)))),
    # literals
    ("12", i(12)),
    ("1.5", real("1.5")),
    ("2.", real("2.")),
    ("6.02E23", real("6.02E23")),
    ("1e-3", real("1e-3")),
    ("true", boolean(True)),
    ("false", boolean(False)),
    ('"s"', s("s")),
]


@pytest.mark.parametrize(("text", "expected"), EXPRESSIONS, ids=[e[0] for e in EXPRESSIONS])
def test_expression_shape(text: str, expected: A.Expr) -> None:
    assert expr(text) == expected


def test_real_literal_value() -> None:
    lit = expr("1.5e2")
    assert isinstance(lit, A.RealLit) and lit.value == 150.0 and lit.text == "1.5e2"


# ------------------------------------------------------------------ calls


@pytest.mark.parametrize(("text", "expected"), [
    ("f()", call("f")),
    ("f(1, a)", call("f", i(1), a)),
    ("f(k = 1, m = a)", call("f", named={"k": i(1), "m": a})),
    ("f(1, k = 2)", call("f", i(1), named={"k": i(2)})),
    ("Modelica.Math.sin(a)", call("Modelica.Math.sin", a)),
    (".Modelica.Math.sin(a)", call(ref("Modelica.Math.sin", is_global=True), a)),
    ("f(g(a), -b)", call("f", call("g", a), neg(b))),
], ids=["none", "positional", "named", "mixed", "dotted", "global", "nested"])
def test_call(text: str, expected: A.Call) -> None:
    assert expr(text) == expected


def test_reductions() -> None:
    assert expr("sum(x[i] for i in 1:n)") == call(
        "sum", ref("x", ref("i")), iterators=(idx("i", rng(i(1), n)),))
    assert expr("max(a[i] * b[j] for i in 1:n, j in v)") == call(
        "max", bop("*", ref("a", ref("i")), ref("b", ref("j"))),
        iterators=(idx("i", rng(i(1), n)), idx("j", ref("v"))))


@pytest.mark.parametrize(("text", "expected"), [
    ("der(x)", call("der", x)),
    ("der(a.b[2])", call("der", ref("a.b", i(2)))),
    ("pre(x)", call("pre", x)),
    ("initial()", call("initial")),
    ("initial ()", call("initial")),
    ("noEvent(x > 0)", call("noEvent", bop(">", x, i(0)))),
    ("smooth(1, if x > 0 then x else 0)",
     call("smooth", i(1), A.IfExpr(branches=((bop(">", x, i(0)), x),), else_value=i(0), span=S))),
    ("edge(b)", call("edge", b)),
    ("sample(0, 0.1)", call("sample", i(0), real("0.1"))),
    ("pure(f(x))", call("pure", call("f", x))),
], ids=["der", "der-ref", "pre", "initial", "initial-space", "noEvent", "smooth", "edge",
        "sample", "pure"])
def test_builtins_are_ordinary_calls(text: str, expected: A.Call) -> None:
    got = expr(text)
    assert isinstance(got, A.Call)
    assert got == expected


def test_initial_call_in_when_condition_and_initial_section() -> None:
    spec = spec_of("initial equation\n  x = 0;\nequation\n  when initial() then\n  end when;")
    assert spec.sections[1].initial is True
    assert spec.sections[2].equations[0].branches[0][0] == call("initial")


# ------------------------------------------------------------------ arrays


@pytest.mark.parametrize(("text", "expected"), [
    ("{1, 2, 3}", A.ArrayConstructor(elements=(i(1), i(2), i(3)), span=S)),
    ("{a}", A.ArrayConstructor(elements=(a,), span=S)),
    ("{{1, 2}, {3, 4}}", A.ArrayConstructor(elements=(
        A.ArrayConstructor(elements=(i(1), i(2)), span=S),
        A.ArrayConstructor(elements=(i(3), i(4)), span=S)), span=S)),
    ("[1, 2; 3, 4]", A.MatrixConstructor(rows=((i(1), i(2)), (i(3), i(4))), span=S)),
    ("[a]", A.MatrixConstructor(rows=((a,),), span=S)),
    ("[a; b; c]", A.MatrixConstructor(rows=((a,), (b,), (c,)), span=S)),
    ("[a, b]", A.MatrixConstructor(rows=((a, b),), span=S)),
    ("{i ^ 2 for i in 1:n}", A.ArrayConstructor(
        elements=(bop("^", ref("i"), i(2)),), iterators=(idx("i", rng(i(1), n)),), span=S)),
    ("{f(i, j) for i in 1:2, j in v}", A.ArrayConstructor(
        elements=(call("f", ref("i"), ref("j")),),
        iterators=(idx("i", rng(i(1), i(2))), idx("j", ref("v"))), span=S)),
], ids=["vector", "singleton", "nested", "matrix", "matrix-1x1", "column", "row",
        "comprehension", "comprehension-2"])
def test_array_constructors(text: str, expected: A.Expr) -> None:
    assert expr(text) == expected


# ------------------------------------------------------------------ component references

END = A.End(span=S)
COLON = A.Colon(span=S)


@pytest.mark.parametrize(("text", "expected"), [
    ("a.b.c", ref("a.b.c")),
    ("v[1]", ref("v", i(1))),
    ("v[end]", ref("v", END)),
    ("v[end - 1]", ref("v", bop("-", END, i(1)))),
    ("v[end-1]", ref("v", bop("-", END, i(1)))),
    ("v[2:end]", ref("v", rng(i(2), END))),
    ("m[:, 1]", ref("m", COLON, i(1))),
    ("m[i, :]", ref("m", ref("i"), COLON)),
    ("m[end, end]", ref("m", END, END)),
    ("v[n[end]]", ref("v", ref("n", END))),
    ("a[1].b[i + 1]", A.ComponentRef(parts=(
        A.RefPart(name="a", subscripts=(i(1),), span=S),
        A.RefPart(name="b", subscripts=(bop("+", ref("i"), i(1)),), span=S)), span=S)),
    (".Modelica.Constants.pi", ref("Modelica.Constants.pi", is_global=True)),
    ("'quoted name'", ref("'quoted name'")),
], ids=["dotted", "index", "end", "end-minus", "end-minus-tight", "end-range", "colon-first",
        "colon-last", "end-end", "nested-end", "parts-with-subscripts", "global", "quoted"])
def test_component_references(text: str, expected: A.ComponentRef) -> None:
    assert expr(text) == expected


def test_global_reference_dotted_property() -> None:
    r = expr(".Modelica.Constants.pi")
    assert r.is_global and r.dotted == ".Modelica.Constants.pi"


# ------------------------------------------------------------------ strings


@pytest.mark.parametrize(("source", "raw", "value"), [
    (r'"plain"', "plain", "plain"),
    (r'""', "", ""),
    (r'"a\"b"', r"a\"b", 'a"b'),
    (r'"back\\slash"', r"back\\slash", "back\\slash"),
    (r'"n\nt\tq\'?\?"', r"n\nt\tq\'?\?", "n\nt\tq'??"),
    (r'"\a\b\f\r\v"', r"\a\b\f\r\v", "\a\b\f\r\v"),
    ('"two\nlines"', "two\nlines", "two\nlines"),
    ('"caf\u00e9"', "caf\u00e9", "caf\u00e9"),
    ('"// not a comment /* */"', "// not a comment /* */", "// not a comment /* */"),
], ids=["plain", "empty", "quote", "backslash", "mixed", "controls", "multi-line", "unicode",
        "comment-like"])
def test_string_escapes(source: str, raw: str, value: str) -> None:
    lit = expr(source)
    assert isinstance(lit, A.StringLit)
    assert lit.raw == raw
    assert lit.value == value


def test_invalid_escape_is_rejected() -> None:
    rejects('model M equation x = "a\\qb"; end M;', "P113")


def test_unterminated_string_is_rejected_at_its_start() -> None:
    err = rejects('model M\n  Real x = "abc;\nend M;\n', "P106")
    assert (err.span.line, err.span.col) == (2, 12)


# ------------------------------------------------------------------ comments


def test_comments_are_ignored() -> None:
    text = ("// header\nmodel M /* inline */ \"doc\" // tail\n  Real x /* a\n multi-line\n */;\n"
            "equation\n  x = 1 /* c */ + /**/ 2; // x\nend M; // end\n/* trailing */")
    cd = one_class(text)
    assert cd.specifier.description == (s("doc"),)
    assert cd.specifier.elements == (comp("Real", decl("x")),)
    assert cd.specifier.sections[1].equations == (
        A.SimpleEquation(lhs=x, rhs=bop("+", i(1), i(2)), span=S),)


def test_block_comments_do_not_nest() -> None:
    # the first `*/` closes the comment, so the rest is code
    cd = one_class("model M /* a /* b */ Real x; end M;")
    assert cd.specifier.elements == (comp("Real", decl("x")),)


def test_comment_markers_inside_a_block_comment() -> None:
    cd = one_class('model M /* "quote // slash ** */ Real x; end M;')
    assert cd.specifier.elements == (comp("Real", decl("x")),)


def test_unterminated_block_comment_reported_at_its_start() -> None:
    err = rejects("model M\n  Real x; /* never\n closed\nend M;\n", "P107")
    assert (err.span.line, err.span.col) == (2, 11)


# ================================================================== identifiers


@pytest.mark.parametrize("ident", ["modelx", "end_", "initialValue", "der2", "_x", "x_1",
                                   "endTime", "Real2", "'a b'", "'q\\'s'"])
def test_identifier_forms(ident: str) -> None:
    e = element(f"  Real {ident};")
    assert e.components[0].name == ident


# ================================================================== must reject


@pytest.mark.parametrize(("text", "code", "col"), [
    ("a * -b", "P101", 11),       # a sign cannot follow a binary operator
    ("a + -b", "P101", 11),
    ("a ^ -b", "P101", 11),
    ("- -a", "P101", 9),
    ("a^b^c", "P101", 10),        # '^' is not associative
    ("a .^ b ^ c", "P101", 14),
    ("not not a", "P101", 11),
    ("a < b < c", "P101", 13),    # comparisons do not chain
    ("a == b <> c", "P101", 14),
    ("a:b:c:d", "P102", 12),      # a range has at most three parts: the equation ends
    ("f(k = 1, 2)", "P101", 16),  # a positional argument after a named one
    ("f(a)[1]", "P102", 11),      # a call's result cannot be subscripted
    ("a +", "P101", 10),
    ("(a", "P101", 9),
    ("{}", "P101", 8),
    ("[a, b; ]", "P101", 14),
])
def test_rejected_expressions(text: str, code: str, col: int) -> None:
    err = rejects(f"model M\nequation\n  x = {text};\nend M;\n", code)
    assert (err.span.line, err.span.col) == (3, col)


def test_sign_after_operator_message() -> None:
    err = rejects("model M equation x = a * -b; end M;", "P101")
    assert (err.span.line, err.span.col) == (1, 26)


def test_equation_outside_an_equation_section() -> None:
    # `x = 1` among the declarations reads as a declaration of type x that lacks its name
    err = rejects("model M\n  Real x;\n  x = 1;\nend M;\n", "P101")
    assert (err.span.line, err.span.col) == (3, 5)
    assert err.message == "expected a name or '[', found '='"


def test_assignment_in_an_equation_section() -> None:
    err = rejects("model M\nequation\n  x := 1;\nend M;\n", "P101")
    assert (err.span.line, err.span.col) == (3, 5)
    assert "':=' assigns in algorithm sections" in err.hint


def test_equation_in_an_algorithm_section() -> None:
    err = rejects("model M\nalgorithm\n  x = 1;\nend M;\n", "P101")
    assert (err.span.line, err.span.col) == (3, 5)
    assert "algorithm sections assign with ':='" in err.hint


def test_connect_in_an_algorithm_section() -> None:
    err = rejects("model M\nalgorithm\n  connect(a, b);\nend M;\n", "P101")
    assert (err.span.line, err.span.col) == (3, 3)
    assert err.message == "'connect' is allowed only in equation sections"


def test_equation_without_equals() -> None:
    rejects("model M\nequation\n  x + 1;\nend M;\n", "P111")


@pytest.mark.parametrize(("text", "code", "col"), [
    ("partial encapsulated model M end M;", "P101", 9),    # encapsulated comes first
    ("model M final redeclare Real x; end M;", "P101", 15),  # prefixes are ordered
    ("model M replaceable inner Real x; end M;", "P101", 21),
    ("model M parameter flow Real x; end M;", "P101", 19),
    ("model M Real x; end M", "P102", 22),                  # missing final ';'
    ("model M end M; model", "P103", 21),
    ("model M = ;", "P101", 11),
    ("type E = enumeration(a, );", "P101", 25),
    ("model M import A.*.B; end M;", "P102", 19),
    ("model M equation for i in 1:n loop x = 1; end when; end M;", "P101", 47),
    ("model M equation if a then x = 1; end if end M;", "P102", 41),
])
def test_rejected_structures(text: str, code: str, col: int) -> None:
    err = rejects(text, code)
    assert (err.span.line, err.span.col) == (1, col)


def test_misordered_prefix_names_both_prefixes() -> None:
    err = rejects("model M final redeclare Real x; end M;", "P101")
    assert err.message == "the prefix 'redeclare' must come before 'final'"
    assert err.hint is not None and err.hint.startswith("prefixes go in the order redeclare final")
    rejects("model M Real final; end M;", "P108")  # a keyword as a name stays P108


# Modelica 3.6, section 2.3.1: Q-IDENT = "'" (Q-CHAR | S-ESCAPE) {Q-CHAR | S-ESCAPE} "'",
# where Q-CHAR is a printable character (no line break, no tab) and S-ESCAPE one of
# \' \" \? \\ \a \b \f \n \r \t \v.
@pytest.mark.parametrize(("ident", "code"), [
    ("''", "P109"), ("'a\nb'", "P109"), ("'a\tb'", "P104"), ("'a\\qb'", "P113")],
    ids=["empty", "newline", "tab", "bad-escape"])
def test_invalid_quoted_identifier_is_rejected(ident: str, code: str) -> None:
    rejects(f"model M\n  Real {ident};\nend M;\n", code)


@pytest.mark.parametrize(("ident", "code", "col", "message"), [
    ("''", "P109", 8, "empty quoted identifier"),
    ("'a\nb'", "P109", 8, "unterminated quoted identifier"),
    ("'a\\\nb'", "P109", 8, "unterminated quoted identifier"),
    ("'a\tb'", "P104", 10, "unexpected character U+0009 in a quoted identifier"),
    ("'a\x01b'", "P104", 10, "unexpected character U+0001 in a quoted identifier"),
    ("'a\\qb'", "P113", 10, "invalid escape sequence '\\q' in a quoted identifier"),
], ids=["empty", "newline", "backslash-newline", "tab", "control", "bad-escape"])
def test_invalid_quoted_identifier_diagnostic(ident: str, code: str, col: int,
                                              message: str) -> None:
    err = rejects(f"model M\n  Real {ident};\nend M;\n", code)
    assert (err.span.line, err.span.col) == (2, col), err.render()
    assert message in err.message


@pytest.mark.parametrize("ident", ["'x y'", "'a\\'b'", "'\\t'", "'\\\\'", "'\u00e9t\u00e9'",
                                   "'\"'", "'a.b[1]'"])
def test_valid_quoted_identifier(ident: str) -> None:
    (clause,) = one_class(f"model M\n  Real {ident};\nend M;\n").specifier.elements
    assert clause.components[0].name == ident
