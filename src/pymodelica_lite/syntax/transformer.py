"""lark callbacks that build `syntax.ast` nodes while the LALR parser reduces.

Consumes the children of one grammar rule (lark `Token`s, `None` placeholders for absent
`[optional]` parts, and nodes built by earlier callbacks); produces one AST node. It is
passed to lark as the inline `transformer=`, so no parse tree is ever built (the parser's
main cost; see benchmarks/parse.py). Only changes shape: no lookup, and the only checks
are the syntactic ones lark cannot express (end names, number and string forms, a call
where an equation has no `=`, an `external` section), raised as `ParseError`.

Spans: lark cannot hand node positions to inline callbacks, so each callback computes its
span from its first and last positioned child (tokens carry line/column; nodes their span).
The AST has no node for parentheses: a parenthesised expression keeps the span of what is
inside them, and the builder remembers the span with the parentheses (`paren`), which the
enclosing constructs use (`_span`, `_outer`), so that `(a + b) / c` starts at the '('.
"""

from __future__ import annotations

import dataclasses
import re

from lark import Token, Transformer

from ..diagnostics import Note, Span
from ..errors import ParseError
from . import ast as A

_NUMBER = re.compile(r"[0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?")

_BINARY_OPS = {op.value: op for op in A.BinaryOperator}
_UNARY_OPS = {"-": A.UnaryOperator.NEG, "+": A.UnaryOperator.POS, ".-": A.UnaryOperator.ENEG,
              ".+": A.UnaryOperator.EPOS, "not": A.UnaryOperator.NOT}


class _Seq(list):
    """A list of children built by a helper rule, with the span it covers (or None)."""

    __slots__ = ("span",)


class _Tagged:
    """A helper-rule result that its parent unpacks (condition, constraining part, ...)."""

    __slots__ = ("kind", "value", "span")

    def __init__(self, kind: str, value, span: Span) -> None:
        self.kind, self.value, self.span = kind, value, span


class AstBuilder(Transformer):
    """The callbacks, one per rule or alias of grammars/nmo.lark. `file` is set by the
    parser before each parse (spans name it)."""

    def __init__(self) -> None:
        super().__init__(visit_tokens=False)
        self.file = "<string>"
        # id(expression) -> (the expression, its span with the parentheses around it). The
        # expression is kept so that its id cannot be reused while the entry lives.
        self._parens: dict[int, tuple[object, Span]] = {}

    def begin(self, file: str) -> None:
        """Prepare for the parse of one file: spans name `file`."""
        self.file = file
        self._parens.clear()

    def end(self) -> None:
        """Drop what the last parse left behind (the parenthesis table)."""
        self._parens.clear()

    # ------------------------------------------------------------------ span helpers
    def _span(self, children) -> Span | None:
        # `_pos` of the first and the last positioned child, written out (a hot path)
        for head in children:
            if head is None:
                continue
            if isinstance(head, Token):
                line, col = head.line, head.column
                break
            sp = getattr(head, "span", None)
            if sp is not None:
                line, col = sp[1], sp[2]
                break
        else:
            return None
        for tail in reversed(children):
            if tail is None:
                continue
            if isinstance(tail, Token):
                end_line, end_col = tail.end_line, tail.end_column
                break
            sp = getattr(tail, "span", None)
            if sp is not None:
                end_line, end_col = sp[3], sp[4]
                break
        if self._parens:  # a first or last child written in parentheses
            if (hit := self._parens.get(id(head))) is not None:
                line, col = hit[1].line, hit[1].col
            if (hit := self._parens.get(id(tail))) is not None:
                end_line, end_col = hit[1].end_line, hit[1].end_col
        return Span(self.file, line, col, end_line, end_col)

    def _outer(self, node) -> Span:
        """The span of `node` with the parentheses written around it, if any."""
        if self._parens and (hit := self._parens.get(id(node))) is not None:
            return hit[1]
        return node.span

    def paren_span(self, node) -> Span | None:
        """The span with its parentheses of an expression of the current parse written in
        parentheses, else None (for the error messages: 'expected ; after ...')."""
        hit = self._parens.get(id(node))
        return hit[1] if hit is not None else None

    def _tok_span(self, t: Token) -> Span:
        return Span(self.file, t.line, t.column, t.end_line, t.end_column)

    def _seq(self, items, children) -> _Seq:
        s = _Seq(items)
        s.span = self._span(children)
        return s

    # ------------------------------------------------------------------ stored definition
    def start(self, c):
        within, *classes = c  # the within clause is tagged with its span, from `within`
        return A.StoredDefinition(
            within=within.value if within is not None else None, classes=tuple(classes),
            file=self.file, span=self._span(c) or Span(self.file, 1, 1, 1, 1),
        )

    def within_clause(self, c):
        kw, name = c
        if name is None:
            name = A.Name(parts=(), span=self._tok_span(kw))
        return _Tagged("within", name, self._span(c))

    def stored_class(self, c):
        final, cd = c
        if final is not None:
            cd = _replace(cd, prefixes=A.ElementPrefixes(final=True), span=self._span(c))
        return cd

    # ------------------------------------------------------------------ classes
    def class_definition(self, c):
        encapsulated, (partial, restriction, purity, kw_span), spec = c
        name, name_span, specifier = spec
        start = self._tok_span(encapsulated) if encapsulated is not None else (
            self._tok_span(partial) if partial is not None else kw_span)
        return A.ClassDef(
            name=name, restriction=restriction, specifier=specifier,
            partial=partial is not None, encapsulated=encapsulated is not None,
            purity=purity, name_span=name_span, span=start.to(specifier.span),
        )

    def class_prefixes(self, c):
        partial, (restriction, purity, kw_span) = c
        return (partial, restriction, purity, kw_span)

    def _kind(restriction):  # noqa: N805 - builds methods
        def f(self, c):
            toks = [t for t in c if isinstance(t, Token)]
            return (restriction, A.FunctionPurity.DEFAULT, self._span(toks))
        return f

    kind_class = _kind(A.Restriction.CLASS)
    kind_model = _kind(A.Restriction.MODEL)
    kind_operator_record = _kind(A.Restriction.OPERATOR_RECORD)
    kind_record = _kind(A.Restriction.RECORD)
    kind_block = _kind(A.Restriction.BLOCK)
    kind_expandable_connector = _kind(A.Restriction.EXPANDABLE_CONNECTOR)
    kind_connector = _kind(A.Restriction.CONNECTOR)
    kind_type = _kind(A.Restriction.TYPE)
    kind_package = _kind(A.Restriction.PACKAGE)
    kind_operator = _kind(A.Restriction.OPERATOR)
    del _kind

    def kind_function(self, c):
        purity, kw = c
        return self._function_kind(purity, [kw], A.Restriction.FUNCTION)

    def kind_operator_function(self, c):
        purity, op, kw = c
        return self._function_kind(purity, [op, kw], A.Restriction.OPERATOR_FUNCTION)

    def _function_kind(self, purity, toks, restriction):
        if purity is None:
            return (restriction, A.FunctionPurity.DEFAULT, self._span(toks))
        return (restriction, A.FunctionPurity(str(purity)), self._tok_span(purity).to(self._span(toks)))

    def purity(self, c):
        return c[0]

    def long_class(self, c):
        name, desc, composition, end_kw, end_name = c
        return self._long(c, name, desc, composition, end_name, False, None)

    def long_extends_class(self, c):
        ext, name, mod, desc, composition, end_kw, end_name = c
        return self._long(c, name, desc, composition, end_name, True, mod)

    def _long(self, c, name, desc, composition, end_name, is_extends, mod):
        if str(end_name) != str(name):
            raise ParseError(
                "P110",
                f"the class '{name}' (line {name.line}) ends with 'end {end_name}'",
                self._tok_span(end_name),
                hint=f"write 'end {name};', or check for a missing 'end' of a nested class",
                notes=[_note(f"'{name}' starts here", self._tok_span(name))],
            )
        first, *sections, external, annotation = composition
        # the implicit public section; when empty it takes the class name's span
        first_span = first.span if first.span is not None else self._tok_span(name)
        sections.insert(0, A.ElementSection(visibility=A.Visibility.PUBLIC,
                                            elements=tuple(first), span=first_span))
        span = self._span(c)
        spec = A.LongClassSpecifier(
            sections=tuple(sections), description=tuple(desc), annotation=annotation,
            is_extends=is_extends, extends_modification=mod, external=external,
            end_name=str(end_name),
            end_span=self._tok_span(end_name), span=span,
        )
        return (str(name), self._tok_span(name), spec)

    def short_class(self, c):
        name, causality, type_name, subs, mod, desc = c
        span = self._span(c[2:]) or type_name.span
        spec = A.ShortClassSpecifier(
            type_name=type_name,
            causality=A.Causality(str(causality)) if causality is not None else A.Causality.NONE,
            subscripts=tuple(subs) if subs is not None else (), modification=mod,
            description=desc, span=self._tok_span(causality).to(span) if causality is not None else span,
        )
        return (str(name), self._tok_span(name), spec)

    def base_prefix(self, c):
        return c[0]

    def enum_class(self, c):
        name, kw, literals, rpar, desc = c
        spec = A.EnumerationSpecifier(
            literals=tuple(literals) if literals is not None else (), description=desc,
            span=self._span(c[1:]),
        )
        return (str(name), self._tok_span(name), spec)

    def enum_open_class(self, c):
        name, kw, colon, rpar, desc = c
        spec = A.EnumerationSpecifier(unspecified=True, description=desc, span=self._span(c[1:]))
        return (str(name), self._tok_span(name), spec)

    def enum_list(self, c):
        return c

    def enumeration_literal(self, c):
        name, desc = c
        return A.EnumLiteral(name=str(name), description=desc, span=self._span(c))

    def composition(self, c):
        return c  # [first element list, sections..., annotation or None]; see _long

    def class_annotation(self, c):
        return c[0]

    def public_section(self, c):
        kw, elements = c
        return A.ElementSection(visibility=A.Visibility.PUBLIC, elements=tuple(elements),
                                span=self._span(c))

    def protected_section(self, c):
        kw, elements = c
        return A.ElementSection(visibility=A.Visibility.PROTECTED, elements=tuple(elements),
                                span=self._span(c))

    def equation_section(self, c):
        initial, kw, eqs = c
        return A.EquationSection(equations=tuple(eqs), initial=initial is not None,
                                 span=self._span(c))

    def algorithm_section(self, c):
        initial, kw, stmts = c
        return A.AlgorithmSection(statements=tuple(stmts), initial=initial is not None,
                                  span=self._span(c))

    def external_clause(self, c):
        kw, language, call, annotation = c
        function, output, args, rpar = call if call is not None else (None, None, None, None)
        return A.ExternalClause(
            language=language.raw if language is not None else None, function=function,
            output=output, args=args, annotation=annotation,
            span=self._span([kw, language, rpar, annotation]))

    def language_specification(self, c):
        return self.string(c)

    def external_function_call(self, c):
        output, name, lpar, args, rpar = c
        return (str(name), output, tuple(args) if args is not None else (), rpar)

    def element_list(self, c):
        return self._seq(c, c)

    equation_list = element_list
    statement_list = element_list

    # ------------------------------------------------------------------ elements
    def element_prefixes(self, c):
        redeclare, final, inner, outer = c
        return _Tagged("prefixes", (redeclare is not None, final is not None, inner is not None,
                                    outer is not None), self._span(c))

    def _prefixed(self, c, prefixes, node, replaceable, constraining):
        redeclare, final, inner, outer = prefixes.value
        p = A.ElementPrefixes(redeclare=redeclare, final=final, inner=inner, outer=outer,
                              replaceable=replaceable)
        cons = None
        if constraining is not None:
            clause, desc = constraining.value
            if desc is not None:  # the clause takes the description and its span
                clause = _replace(clause, description=desc, span=constraining.span)
            cons = clause
        span = self._span(c)
        if isinstance(node, A.ClassDef):
            return _replace(node, prefixes=p, constraining=cons, span=span)
        return _replace(node, prefixes=p, constraining=cons, span=span)

    def class_element(self, c):
        prefixes, cd = c
        return self._prefixed(c, prefixes, cd, False, None)

    def component_element(self, c):
        prefixes, cc = c
        return self._prefixed(c, prefixes, cc, False, None)

    def replaceable_class_element(self, c):
        prefixes, kw, cd, cons = c
        return self._prefixed(c, prefixes, cd, True, cons)

    def replaceable_component_element(self, c):
        prefixes, kw, cc, cons = c
        return self._prefixed(c, prefixes, cc, True, cons)

    def constraining_part(self, c):
        clause, desc = c  # tagged with its span, which the element's span runs to
        return _Tagged("constraining", (clause, desc), self._span(c))

    def import_renaming(self, c):
        kw, alias, name, desc = c
        return A.ImportClause(kind=A.ImportKind.RENAMING, name=name, alias=str(alias),
                              description=desc, span=self._span(c))

    def import_path_clause(self, c):
        kw, (kind, name, names, last), desc = c
        return A.ImportClause(kind=kind, name=name, names=names, description=desc,
                              span=self._span([kw, last, desc]))

    def _import_name(self, toks) -> A.Name:
        idents = [t for t in toks if isinstance(t, Token) and t.type == "IDENT"]
        return A.Name(parts=tuple(str(t) for t in idents), span=self._span(idents))

    # an import path is (kind, name, imported names, its last token): the clause's span
    # ends at that token ('B', '*' or '}')
    def import_qualified(self, c):
        return (A.ImportKind.QUALIFIED, self._import_name(c), (), c[-1])

    def import_unqualified(self, c):
        name = self._import_name(c[:-1] if c[-1].type == "DOTSTAR" else c[:-2])
        return (A.ImportKind.UNQUALIFIED, name, (), c[-1])

    def import_multiple(self, c):
        names = c[-2]
        return (A.ImportKind.MULTIPLE, self._import_name(c[:-3]), tuple(str(n) for n in names),
                c[-1])

    def import_list(self, c):
        return c

    def extends_clause(self, c):
        kw, name, mod, annotation = c
        return A.ExtendsClause(name=name, modification=mod, annotation=annotation,
                               span=self._span(c))

    def constraining_clause(self, c):
        kw, name, mod = c
        return A.ConstrainingClause(name=name, modification=mod, span=self._span(c))

    # ------------------------------------------------------------------ components
    def component_clause(self, c):
        prefix, type_name, subs, components = c
        tp, tp_span = prefix
        start = tp_span if tp_span is not None else type_name.span
        return A.ComponentClause(
            type_name=type_name, components=tuple(components), type_prefix=tp,
            type_subscripts=tuple(subs) if subs is not None else (),
            span=start.to(components[-1].span),
        )

    def type_prefix(self, c):
        conn, var, caus = c
        tp = A.TypePrefix(
            connector=A.Connector(str(conn)) if conn is not None else A.Connector.NONE,
            variability=A.Variability(str(var)) if var is not None else A.Variability.CONTINUOUS,
            causality=A.Causality(str(caus)) if caus is not None else A.Causality.NONE,
        )
        return (tp, self._span(c))

    def connector_prefix(self, c):
        return c[0]

    variability_prefix = connector_prefix
    causality_prefix = connector_prefix

    def component_list(self, c):
        return c

    def component_declaration(self, c):
        (name, name_tok, subs, mod), cond, desc = c
        return A.ComponentDecl(
            name=name, subscripts=tuple(subs), modification=mod,
            condition=cond.value if cond is not None else None, description=desc,
            span=self._span([name_tok, subs, mod, cond, desc]),
        )

    def condition_attribute(self, c):
        kw, expr = c
        return _Tagged("condition", expr, self._span(c))

    def declaration(self, c):
        name, subs, mod = c
        return (str(name), name, subs if subs is not None else (), mod)

    # ------------------------------------------------------------------ modifications
    def mod_class(self, c):
        (cm,) = c
        return A.Modification(class_modification=cm, span=cm.span)

    def mod_class_binding(self, c):
        cm, expr = c
        return self._binding(c, cm, expr, False)

    def mod_binding(self, c):
        eq, expr = c
        return self._binding(c, None, expr, False)

    def mod_assign(self, c):
        eq, expr = c
        return self._binding(c, None, expr, True)

    def _binding(self, c, cm, expr, assign):
        if isinstance(expr, Token):  # `= break`
            return A.Modification(class_modification=cm, is_break=True, assign=assign,
                                  span=self._span(c))
        return A.Modification(class_modification=cm, binding=expr, assign=assign,
                              span=self._span(c))

    def break_expression(self, c):
        return c[0]

    def class_modification(self, c):
        lpar, args, rpar = c
        return A.ClassModification(arguments=tuple(args) if args is not None else (),
                                   span=self._span(c))

    def argument_list(self, c):
        return c

    def modification_argument(self, c):
        each, final, em = c
        if each is None and final is None:
            return em
        return _replace(em, each=each is not None, final=final is not None, span=self._span(c))

    def replaceable_argument(self, c):
        each, final, er = c
        if each is None and final is None:
            return er
        return _replace(er, each=each is not None, final=final is not None, span=self._span(c))

    def element_modification(self, c):
        name, mod, desc = c
        return A.ElementModification(name=name, modification=mod, description=tuple(desc),
                                     span=self._span(c) if desc or mod else name.span)

    def _redeclare(self, c, element, **flags):
        kw, each, final, _ = c
        return A.ElementRedeclaration(element=element, each=each is not None,
                                      final=final is not None, span=self._span(c), **flags)

    def redeclare_class(self, c):
        return self._redeclare(c, c[3])

    def redeclare_component(self, c):
        return self._redeclare(c, c[3])

    def redeclare_replaceable(self, c):
        er = c[3]
        return self._redeclare(c, er.element, replaceable=True, constraining=er.constraining)

    def replaceable_class(self, c):
        kw, cd, cons = c
        return A.ElementRedeclaration(element=cd, redeclare=False, replaceable=True,
                                      constraining=cons, span=self._span(c))

    replaceable_component = replaceable_class

    def component_clause1(self, c):
        (tp, tp_span), type_name, decl = c
        start = tp_span if tp_span is not None else type_name.span
        return A.ComponentClause(type_name=type_name, components=(decl,), type_prefix=tp,
                                 span=start.to(decl.span))

    def component_declaration1(self, c):
        (name, name_tok, subs, mod), desc = c
        return A.ComponentDecl(name=name, subscripts=tuple(subs), modification=mod, description=desc,
                               span=self._span([name_tok, subs, mod, desc]))

    def short_class_definition(self, c):
        (partial, restriction, purity, kw_span), (name, name_span, spec) = c
        start = self._tok_span(partial) if partial is not None else kw_span
        return A.ClassDef(name=name, restriction=restriction, specifier=spec,
                          partial=partial is not None, purity=purity, name_span=name_span,
                          span=start.to(spec.span))

    # ------------------------------------------------------------------ equations
    def simple_equation(self, c):
        lhs, rhs, desc = c
        return A.SimpleEquation(lhs=lhs, rhs=rhs, description=desc, span=self._span(c))

    def tuple_equation(self, c):
        """`(a, , b) = f(x);`: a simple equation whose left side is an OutputList (two or
        more slots; `(a) = f(x)` is a parenthesized expression)."""
        lpar, first, targets, rpar, func, args, desc = c
        outs = A.OutputList(targets=(first, *targets), span=self._span([lpar, rpar]))
        call = self._make_call(func, args)
        return A.SimpleEquation(lhs=outs, rhs=call, description=desc,
                                span=self._span([lpar, call, desc]))

    def call_equation(self, c):
        expr, desc = c
        if not isinstance(expr, A.Call):
            raise ParseError(
                "P111", "expected '=' in this equation", _after(self._outer(expr)),
                hint="an equation is 'expression = expression;' or a call such as "
                     "'assert(...)', 'terminate(...)' or 'reinit(...)'",
            )
        return A.CallEquation(call=expr, description=desc, span=self._span(c))

    def if_equation(self, c):
        kw, cond, then, body, *rest = c
        desc = rest.pop()
        rest = rest[:-2]  # END IF
        else_body = rest.pop()
        branches = [(cond, tuple(body))] + [b for b in rest]
        return A.IfEquation(branches=tuple(branches),
                            else_body=tuple(else_body) if else_body is not None else (),
                            description=desc, span=self._span(c))

    def eq_elseif(self, c):
        cond, body = c[1], c[3]  # c[0] is the 'elseif' keyword
        return (cond, tuple(body))

    def eq_else(self, c):
        return c[1]

    eq_elsewhen = eq_elseif

    def for_equation(self, c):
        kw, indices, loop, body, end, for_, desc = c
        return A.ForEquation(indices=tuple(indices), body=tuple(body), description=desc,
                             span=self._span(c))

    def connect_clause(self, c):
        kw, a, b, rpar, desc = c
        return A.ConnectEquation(a=a, b=b, description=desc, span=self._span(c))

    def when_equation(self, c):
        kw, cond, then, body, *rest = c
        desc = rest.pop()
        branches = [(cond, tuple(body))] + rest[:-2]
        return A.WhenEquation(branches=tuple(branches), description=desc, span=self._span(c))

    # ------------------------------------------------------------------ statements
    def assignment(self, c):
        target, op, value, desc = c
        return A.Assignment(target=target, value=value, description=desc, span=self._span(c))

    def call_statement(self, c):
        func, args, desc = c
        call = self._make_call(func, args)  # `args` has no span: the call's ends at ')'
        return A.CallStatement(call=call, description=desc, span=self._span([call, desc]))

    def tuple_assignment(self, c):
        lpar, targets, rpar, op, func, args, desc = c
        outs = A.OutputList(targets=tuple(targets), span=self._span([lpar, rpar]))
        call = self._make_call(func, args)
        return A.TupleAssignment(targets=outs, value=call, description=desc,
                                 span=self._span([lpar, call, desc]))

    def break_statement(self, c):
        return A.BreakStatement(description=c[1], span=self._span(c))

    def return_statement(self, c):
        return A.ReturnStatement(description=c[1], span=self._span(c))

    def if_statement(self, c):
        kw, cond, then, body, *rest = c
        desc = rest.pop()
        rest = rest[:-2]
        else_body = rest.pop()
        branches = [(cond, tuple(body))] + rest
        return A.IfStatement(branches=tuple(branches),
                             else_body=tuple(else_body) if else_body is not None else (),
                             description=desc, span=self._span(c))

    st_elseif = eq_elseif
    st_else = eq_else
    st_elsewhen = eq_elseif

    def for_statement(self, c):
        kw, indices, loop, body, end, for_, desc = c
        return A.ForStatement(indices=tuple(indices), body=tuple(body), description=desc,
                              span=self._span(c))

    def while_statement(self, c):
        kw, cond, loop, body, end, while_, desc = c
        return A.WhileStatement(condition=cond, body=tuple(body), description=desc,
                                span=self._span(c))

    def when_statement(self, c):
        kw, cond, then, body, *rest = c
        desc = rest.pop()
        branches = [(cond, tuple(body))] + rest[:-2]
        return A.WhenStatement(branches=tuple(branches), description=desc, span=self._span(c))

    def for_indices(self, c):
        return c

    def for_index(self, c):
        name, kw, rng = c
        return A.ForIndex(name=str(name), range=rng, span=self._span(c))

    # ------------------------------------------------------------------ expressions
    def if_expression(self, c):
        kw, cond, then, value, *rest = c
        else_value = rest.pop()
        rest.pop()  # ELSE
        branches = [(cond, value)] + rest
        return A.IfExpr(branches=tuple(branches), else_value=else_value,
                        span=self._tok_span(kw).to(self._outer(else_value)))

    def expr_elseif(self, c):
        return (c[1], c[3])

    def range2(self, c):
        a, b = c
        return A.Range(start=a, step=None, stop=b, span=self._outer(a).to(self._outer(b)))

    def range3(self, c):
        a, b, d = c
        return A.Range(start=a, step=b, stop=d, span=self._outer(a).to(self._outer(d)))

    def binary(self, c):
        left, op, right = c
        if self._parens:
            span = self._outer(left).to(self._outer(right))
        else:
            span = left.span.to(right.span)
        return A.BinaryOp(op=_BINARY_OPS[str(op)], left=left, right=right, span=span)

    def unary(self, c):
        op, operand = c
        return A.UnaryOp(op=_UNARY_OPS[str(op)], operand=operand,
                         span=self._tok_span(op).to(self._outer(operand)))

    def number(self, c):
        (t,) = c
        text = str(t)
        if not _NUMBER.fullmatch(text):
            raise ParseError(
                "P105", f"malformed number literal '{text}'", self._tok_span(t),
                hint="numbers look like 12, 3.5, 2., 1e-3 or 6.02E23",
            )
        if "." in text or "e" in text or "E" in text:
            return A.RealLit(text=text, span=self._tok_span(t))
        return A.IntegerLit(value=int(text), span=self._tok_span(t))

    def string(self, c):
        (t,) = c
        return A.StringLit(raw=str(t)[1:-1], span=self._tok_span(t))

    def false(self, c):
        return A.BoolLit(value=False, span=self._tok_span(c[0]))

    def true(self, c):
        return A.BoolLit(value=True, span=self._tok_span(c[0]))

    def call(self, c):
        func, args = c
        return self._make_call(func, args)

    def builtin_call(self, c):
        kw, args = c
        name = "initial" if kw.type == "INITIAL_CALL" else str(kw)
        sp = self._tok_span(kw)
        func = A.ComponentRef(parts=(A.RefPart(name=name, span=sp),), span=sp)
        return self._make_call(func, args)

    def _make_call(self, func, args):
        positional, named, iterators, end = args
        return A.Call(func=func, args=positional, named=named, iterators=iterators,
                      span=func.span.to(end))

    def paren(self, c):
        lpar, expr, rpar = c
        # no node of its own (the AST compares equal with or without redundant parentheses);
        # the span with the parentheses is for the enclosing constructs (see `_outer`)
        self._parens[id(expr)] = (expr, Span(self.file, lpar.line, lpar.column,
                                             rpar.end_line, rpar.end_column))
        return expr

    def matrix(self, c):
        rows = tuple(tuple(r) for r in c[1:-1])
        return A.MatrixConstructor(rows=rows, span=self._span(c))

    def array(self, c):
        lbrace, (elements, iterators), rbrace = c
        return A.ArrayConstructor(elements=elements, iterators=iterators, span=self._span(c))

    def end_expr(self, c):
        return A.End(span=self._tok_span(c[0]))

    def component_reference(self, c):
        return A.ComponentRef(parts=tuple(c), span=c[0].span.to(c[-1].span))

    def global_component_reference(self, c):
        dot, *parts = c
        return A.ComponentRef(parts=tuple(parts), is_global=True,
                              span=self._tok_span(dot).to(parts[-1].span))

    def ref_part(self, c):
        name, subs = c
        if subs is None:
            return A.RefPart(name=str(name), span=self._tok_span(name))
        return A.RefPart(name=str(name), subscripts=tuple(subs), span=self._span(c))

    # lark keeps the anonymous "." of these rules (it shares the named DOT terminal), so
    # the callbacks select the IDENT tokens
    def name(self, c):
        return A.Name(parts=tuple(str(t) for t in c if t.type == "IDENT"), span=self._span(c))

    def global_name(self, c):
        return A.Name(parts=tuple(str(t) for t in c if t.type == "IDENT"), is_global=True,
                      span=self._span(c))

    def function_call_args(self, c):
        lpar, fargs, rpar = c
        end = self._tok_span(rpar)
        if fargs is None:
            return ((), (), (), end)
        positional, named, iterators = fargs
        return (positional, named, iterators, end)

    def fargs_positional(self, c):
        return (tuple(c[0]), (), ())

    def fargs_mixed(self, c):
        return (tuple(c[0]), tuple(c[1]), ())

    def fargs_named(self, c):
        return ((), tuple(c[0]), ())

    def fargs_reduction(self, c):
        expr, kw, indices = c
        return ((expr,), (), tuple(indices))

    def positional_args(self, c):
        if len(c) == 1:
            return [c[0]]
        return [*c[0], c[1]]  # never mutate a child: error trials share the value stack

    def named_arguments(self, c):
        return c

    def function_partial(self, c):
        kw, func, lpar, named, rpar = c
        return A.FunctionPartial(func=func, named=tuple(named) if named is not None else (),
                                 span=self._tok_span(kw).to(self._tok_span(rpar)))

    def named_argument(self, c):
        name, value = c
        return A.NamedArg(name=str(name), value=value,
                          span=self._tok_span(name).to(self._outer(value)))

    def array_elements(self, c):
        return (tuple(c), ())

    def array_comprehension(self, c):
        expr, kw, indices = c
        return ((expr,), tuple(indices))

    def expression_list(self, c):
        return c

    def output_expression_list(self, c):
        return c

    def output_slot(self, c):
        return c[0]

    def array_subscripts(self, c):
        return self._seq(c[1:-1], c)

    def colon_subscript(self, c):
        return A.Colon(span=self._tok_span(c[0]))

    def description(self, c):
        strings, annotation = c
        if not strings and annotation is None:
            return None
        return A.Description(strings=tuple(strings), annotation=annotation,
                             span=self._span([*strings, annotation]))

    def description_string(self, c):
        return [self.string([t]) for t in c if t.type == "STRING"]

    def annotation_clause(self, c):
        kw, cm = c
        return A.Annotation(modification=cm, span=self._span(c))


_replace = dataclasses.replace


def _note(message: str, span: Span) -> Note:
    return Note(message, span)


def _after(span: Span) -> Span:
    """An empty span just after `span` (where something is missing)."""
    return Span(span.file, span.end_line, span.end_col, span.end_line, span.end_col)
