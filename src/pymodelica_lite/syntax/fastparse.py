"""A faster driver of the same LALR tables: one master regular expression and one loop.

Consumes the `Lark` object of `syntax.grammar` (its terminals, its parse table and the rule
callbacks that wrap `AstBuilder`); produces the same AST as `Lark.parse`, or raises
`FastPathFailed`, after which `syntax.parser` parses the text again with lark itself, so
every diagnostic is lark's own (P1xx; syntax.messages needs lark's interactive parser).

Why: lark's basic lexer and LALR loop are general Python code (a `Token` built through a
Python `__new__`, a `LineCounter`, a rule hashed per reduction); the MSL's 14.8 MB parsed
at ~250 KB/s. This driver walks lark's own tables (so the grammar and the order of the
callbacks are the same, and the tests compare the ASTs span by span), with the lexer
inlined in the loop.

Lazy annotations: annotations are most of the MSL's tokens (Icon and Diagram graphics,
Documentation). Inside `annotation(...)` the loop still lexes every token and makes every
LALR move (a syntax error there is found at parse time and reported by lark exactly as
before), but it builds no tokens and calls no callbacks; the annotation becomes a
`LazyAnnotation` that holds its source text and position, and its `modification` is built
on first use by running the same loop over that text from the same LALR state, which gives
the nodes and spans an eager parse gives (they were checked then).
"""

from __future__ import annotations

import functools
import re
import sys
import threading

from lark import Token
from lark.lexer import PatternRE, PatternStr
from lark.parse_tree_builder import (
    ChildFilterLALR,
    ChildFilterLALR_NoPlaceholders,
    ExpandSingleChild,
    maybe_create_child_filter,
)

from ..diagnostics import Span
from ..errors import LoadError
from . import ast as A

__all__ = ["FastParser", "FastPathFailed", "LazyAnnotation", "LazyModification",
           "is_lazy_annotation", "is_lazy_modification"]


class FastPathFailed(Exception):
    """The fast driver met something it does not explain (any error): parse with lark."""


_NUMBER = re.compile(r"[0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?")
# a closed string whose escapes are all valid (syntax.parser's two checks in one)
_GOOD_STRING = re.compile('"(?:[^"\\\\]|\\\\[\'"?\\\\abfnrtv])*"')
_new_token = str.__new__


def _numeric_array() -> re.Pattern:
    """`{...}` nested up to three deep, of signed number literals only, without comments:
    most tokens of Icon and Diagram annotations (`extent={{-100,-100},{100,100}}`). Every
    such text is an array constructor, and a valid one, wherever an expression may start;
    the skipping loop moves the LALR state over it as over one number (both are
    `primary`). A number must be a whole lexer token (the lexer scans a number greedily
    and the parser checks its form), so none is followed by a letter, digit, '_' or '.'."""
    num = r"[0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?(?![0-9A-Za-z_.])"
    ws = r"[ \t\r\n]*"
    scalar = rf"[+-]?{ws}{num}"

    def level(inner: str) -> str:
        return rf"\{{{ws}{inner}{ws}(?:,{ws}{inner}{ws})*\}}"

    one = level(scalar)
    two = level(rf"(?:{one}|{scalar})")
    three = level(rf"(?:{two}|{one}|{scalar})")
    return re.compile(rf"{three}|{two}|{one}")


_NUMERIC_ARRAY = _numeric_array()

# what can hold a parenthesis that does not count: strings, quoted names, comments
_PAREN_SCAN = re.compile(r'"(?:[^"\\]|\\[\s\S])*"' r"|'(?:[^'\\]|\\[\s\S])*'"
                         r"|//[^\n]*|/\*(?:[^*]|\*(?!/))*\*/|[()]")


def _closing_paren(text: str, pos: int) -> int:
    """The position after the ')' that closes the '(' at `pos`, in text that lexes."""
    depth = 0
    for m in _PAREN_SCAN.finditer(text, pos):
        c = m.group()
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                return m.end()
    raise FastPathFailed("no closing parenthesis")


class FastParser:
    """The tables of one lark LALR parser (basic lexer), rearranged for one tight loop."""

    def __init__(self, lark_obj, builder) -> None:
        self.builder = builder
        frontend = lark_obj.parser
        lexer = frontend.lexer
        lalr = frontend.parser.parser
        table = lalr.parse_table
        self._build_lexer(lexer)
        callbacks = lalr.callbacks
        if any(isinstance(k, str) for k in callbacks):  # token callbacks: not supported
            raise FastPathFailed("token callbacks")
        compiled = _compile_callbacks(lark_obj.rules, builder)
        if compiled is not None:
            callbacks = compiled
        # actions[state][terminal] = target state (int: shift) or a reduction tuple
        # (size, callback, rule name); gotos[state][rule name] = target state
        self.actions: dict[int, dict[str, object]] = {}
        self.gotos: dict[int, dict[str, int]] = {}
        reductions: dict[object, tuple] = {}
        for state, acts in table.states.items():
            a, g = {}, {}
            for sym, (action, arg) in acts.items():
                sym = _plain(sym)  # lark's symbol names may be Tokens (a Python __eq__)
                if action.name == "Shift":
                    if sym.isupper():
                        a[sym] = arg
                    else:
                        g[sym] = arg
                else:
                    r = reductions.get(arg)
                    if r is None:
                        cb = callbacks[arg]
                        size = len(arg.expansion)
                        # a one-symbol expansion of an inlined rule (`?rule`): lark's
                        # ExpandSingleChild hands the child on; the loop does it inline
                        unit = size == 1 and (cb is _UNIT or isinstance(cb, ExpandSingleChild))
                        r = reductions[arg] = (size, None if unit else cb,
                                               _plain(arg.origin.name))
                    a[sym] = r
            self.actions[state] = a
            self.gotos[state] = g
        (self.start_state,) = table.start_states.values()
        (self.end_state,) = table.end_states.values()
        # the one state after `annotation` (its LR(0) core is `annotation_clause: ANNOTATION
        # . class_modification`); without a single one, annotations are built eagerly
        targets = {a["ANNOTATION"] for a in self.actions.values()
                   if type(a.get("ANNOTATION")) is int}
        self.annotation_state = targets.pop() if len(targets) == 1 else None
        # the states after the ')' of a class modification: every action is its reduction
        self.final = {}
        for state, a in self.actions.items():
            acts = set(map(id, a.values()))
            if len(acts) == 1:
                red = next(iter(a.values()))
                if type(red) is tuple and red[2] == "class_modification":
                    self.final[state] = (red[0], red[1])
        if not self.final:
            self.annotation_state = None
        # the state after the '(' of a class modification (the same after `annotation`):
        # on ')' it moves to a final state. With more than one, nested modifications of an
        # annotation are built with it
        opening = set()
        for a in self.actions.values():
            t = a.get("LPAR")
            if type(t) is int and self.final.get(self.actions[t].get("RPAR")) is not None:
                opening.add(t)
        self.open_state = opening.pop() if len(opening) == 1 else None
        if self.annotation_state is not None and self.open_state is not None and \
                self.actions[self.annotation_state].get("LPAR") != self.open_state:
            self.open_state = None

    def _build_lexer(self, lexer) -> None:
        """The master regex of lark's basic lexer: its terminals in its order, the string
        terminals that a regex terminal also matches (keywords) found through a dict."""
        terminals = list(lexer.terminals)
        retoks = [t for t in terminals if isinstance(t.pattern, PatternRE)]
        strtoks = [t for t in terminals if isinstance(t.pattern, PatternStr)]
        embedded = set()
        self.retype: dict[str, dict[str, str]] = {}
        for rt in retoks:
            rx = re.compile(rt.pattern.to_regexp(), lexer.g_regex_flags)
            for st in strtoks:
                if st.priority != rt.priority:
                    continue
                s = st.pattern.value
                m = rx.match(s)
                if m and m.group(0) == s:
                    self.retype.setdefault(_plain(rt.name), {})[_plain(s)] = _plain(st.name)
                    if not (st.pattern.flags <= rt.pattern.flags):
                        raise FastPathFailed("flags")  # lark would keep both: unsupported
                    embedded.add(st.name)
        kept = [t for t in terminals if t.name not in embedded]
        alternatives = "|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in kept)
        # the ignored whitespace terminal is taken in front of every token (possessively:
        # no terminal but WS starts with a blank), so that blanks cost no turn of the loop
        ws = lexer.terminals_by_name.get("WS")
        if ws is None or "WS" not in lexer.ignore_types:
            raise FastPathFailed("no ignored WS terminal")
        ws_re = ws.pattern.to_regexp()
        self.master = re.compile(f"(?:{ws_re})?+(?:{alternatives})", lexer.g_regex_flags)
        self.blank = re.compile(ws_re, lexer.g_regex_flags)
        self.ignore = frozenset(map(_plain, lexer.ignore_types))
        self.newline = frozenset(map(_plain, lexer.newline_types))
        # the checks of syntax.parser's lexer callbacks (failures go to lark, which reports)
        known = {"STRING", "BLOCK_COMMENT", "UNSIGNED_NUMBER"}
        if set(lexer.user_callbacks) - known:
            raise FastPathFailed("lexer callbacks")

    # -----------------------------------------------------------------------------------
    def parse(self, text: str):
        """The AST of `text` (the builder's `begin` has been called)."""
        return self._run(text, 1, 0, [self.start_state], [], None)

    def parse_annotation(self, src: str, line: int, col: int):
        """The ClassModification of a lazy annotation whose '(' is at line:col."""
        if self.annotation_state is None:
            raise FastPathFailed("no annotation state")
        return self._run(src, line, 1 - col, [self.annotation_state], [None], 1)

    def _run(self, text, line, line_start, stack, values, stop):  # noqa: C901, PLR0912, PLR0915
        """The loop. With `stop` (a stack depth), parse one class_modification from the
        state on the stack and return it; else parse a whole file."""
        actions = self.actions
        gotos = self.gotos
        retype = self.retype
        ignore = self.ignore
        newline = self.newline
        ann_state = self.annotation_state if stop is None else None
        nested_open = self.open_state if stop is not None else None
        skipped = False
        file = self.builder.file
        end_state = self.end_state
        append_s = stack.append
        append_v = values.append
        pos = 0
        n = len(text)
        scan = self.master.match
        tok = None
        while True:
            # ------------------------------------------------------------- next token
            if pos < n:
                m = scan(text, pos)
                if m is None:
                    if self._blank_to_end(text, pos):
                        pos = n
                        continue
                    raise FastPathFailed("lex")
                tt = m.lastgroup
                end = m.end()
                tstart = m.start(tt)
                if tstart != pos:  # the blanks in front
                    k = text.count("\n", pos, tstart)
                    if k:
                        line += k
                        line_start = text.rindex("\n", pos, tstart) + 1
                value = text[tstart:end]
                if tt in ignore:
                    if tt == "BLOCK_COMMENT" and (len(value) < 4 or not value.endswith("*/")):
                        raise FastPathFailed("comment")
                    if tt in newline:
                        k = value.count("\n")
                        if k:
                            line += k
                            line_start = tstart + value.rindex("\n") + 1
                    pos = end
                    continue
                if tt in newline and "\n" in value:
                    eline = line + value.count("\n")
                    estart = tstart + value.rindex("\n") + 1
                else:
                    eline = line
                    estart = line_start
                if tt in retype:
                    tt = retype[tt].get(value, tt)
                elif tt == "STRING":
                    if not _GOOD_STRING.fullmatch(value):
                        raise FastPathFailed("string")
                elif tt == "UNSIGNED_NUMBER":
                    if not _NUMBER.fullmatch(value):
                        raise FastPathFailed("number")
                tok = _new_token(Token, value)
                tok.type = tt
                tok.value = value
                tok.start_pos = tstart
                tok.line = line
                tok.column = tstart - line_start + 1
                tok.end_line = eline
                tok.end_column = end - estart + 1
                tok.end_pos = end
            elif stop is not None:  # the end of an annotation's text: its last reduction
                red = self.final.get(stack[-1])
                if red is None or len(stack) - red[0] != stop:
                    raise FastPathFailed("annotation text")
                return red[1](values[-red[0]:])
            else:
                tt = "$END"
                tok = None
            # ------------------------------------------------------------- LALR moves
            while True:
                act = actions[stack[-1]].get(tt)
                if act is None:
                    raise FastPathFailed("syntax")
                if type(act) is int:
                    if act == nested_open and tt == "LPAR" and len(stack) > 1:
                        # inside an annotation being read: a nested class modification
                        # (`Icon(...)`) is kept as text too, until its arguments are read.
                        # The text passed the LALR moves when its file was parsed: here
                        # only its ')' is looked for
                        lpar = (tstart, line, tstart - line_start + 1)
                        pos = _closing_paren(text, tstart)
                        k = text.count("\n", tstart, pos)
                        if k:
                            line += k
                            line_start = text.rindex("\n", tstart, pos) + 1
                        rend = (pos, line, pos - line_start + 1)
                        append_s(gotos[stack[-1]]["class_modification"])
                        append_v(_lazy_modification(
                            text[lpar[0]:rend[0]], lpar[1], lpar[2],
                            Span(file, lpar[1], lpar[2], rend[1], rend[2])))
                        skipped = True
                        break
                    append_s(act)
                    append_v(tok)
                    break
                size, callback, origin = act
                if callback is None:  # a unit reduction: the value stays, the state moves
                    stack[-1] = gotos[stack[-2]][origin]
                    continue
                if size:
                    s = values[-size:]
                    del stack[-size:]
                    del values[-size:]
                else:
                    s = []
                if origin == "annotation_clause" and type(s[1]) is _LazyMod:
                    mod = s[1]
                    value_ = _lazy_annotation(mod, Span(file, s[0].line, s[0].column,
                                                        mod.span.end_line, mod.span.end_col))
                else:
                    value_ = callback(s)
                append_s(gotos[stack[-1]][origin])
                append_v(value_)
                if tt == "$END" and stack[-1] == end_state:
                    return values[-1]
            if tt == "$END":
                raise FastPathFailed("end")
            if skipped:
                skipped = False
                continue
            pos = end
            if eline != line:
                line = eline
                line_start = estart
            if tt == "ANNOTATION" and act == ann_state:
                # the class modification: LALR moves only, then a value that holds its text
                pos, line, line_start, lpar, rend = self._skip(text, pos, line, line_start,
                                                               stack)
                append_s(gotos[stack[-1]]["class_modification"])
                append_v(_LazyMod(text[lpar[0]:rend[0]], lpar[1], lpar[2],
                                  Span(file, lpar[1], lpar[2], rend[1], rend[2])))

    def _blank_to_end(self, text: str, pos: int) -> bool:
        """Whether only blanks are left from `pos` (the master regex needs a token)."""
        b = self.blank.match(text, pos)
        return b is not None and b.end() == len(text)

    def _skip(self, text, pos, line, line_start, stack):  # noqa: C901, PLR0912
        """The tokens of a class modification from its '(' at `pos` (after `annotation`, or
        nested in an annotation being read), with the LALR moves on `stack` (a syntax error
        there is found as in an eager parse) and no values. Returns the position after it
        and where its '(' and ')' are."""
        actions = self.actions
        gotos = self.gotos
        retype = self.retype
        ignore = self.ignore
        newline = self.newline
        final = self.final
        array = _NUMERIC_ARRAY.match
        depth = len(stack)
        append_s = stack.append
        scan = self.master.match
        lpar = None
        while True:
            m = scan(text, pos)
            if m is None:
                raise FastPathFailed("lex, or the end of the file in an annotation")
            tt = m.lastgroup
            end = m.end()
            tstart = m.start(tt)
            if tstart != pos:  # the blanks in front
                k = text.count("\n", pos, tstart)
                if k:
                    line += k
                    line_start = text.rindex("\n", pos, tstart) + 1
            if tt in newline:
                value = text[tstart:end]
                k = value.count("\n")
                if k:
                    line += k
                    line_start = tstart + value.rindex("\n") + 1
                if tt in ignore:
                    if tt == "BLOCK_COMMENT" and (len(value) < 4 or not value.endswith("*/")):
                        raise FastPathFailed("comment")
                    pos = end
                    continue
            elif tt in ignore:
                pos = end
                continue
            else:
                value = None
            if tt in retype:
                tt = retype[tt].get(value, tt)
            elif tt == "STRING":
                if not _GOOD_STRING.fullmatch(value):
                    raise FastPathFailed("string")
            elif tt == "UNSIGNED_NUMBER":
                if not _NUMBER.fullmatch(text, tstart, end):
                    raise FastPathFailed("number")
            elif tt == "LBRACE" and (arr := array(text, tstart)) is not None:
                tt = "UNSIGNED_NUMBER"  # a whole numeric array, as one primary
                end = arr.end()
                value = arr.group()
                k = value.count("\n")
                if k:
                    line += k
                    line_start = tstart + value.rindex("\n") + 1
            while True:
                act = actions[stack[-1]].get(tt)
                if act is None:
                    raise FastPathFailed("syntax")
                if type(act) is int:
                    append_s(act)
                    break
                size, callback, origin = act
                if callback is None:
                    stack[-1] = gotos[stack[-2]][origin]
                    continue
                if size:
                    del stack[-size:]
                append_s(gotos[stack[-1]][origin])
            if lpar is None:  # the first token is the '(' (no line break in it)
                lpar = (tstart, line, tstart - line_start + 1)
            pos = end
            if tt == "RPAR":
                red = final.get(stack[-1])
                if red is not None and len(stack) - red[0] == depth:
                    # the class modification is complete: its reduction (made here, before
                    # the next token is seen: a wrong next token is still an error after it)
                    del stack[-red[0]:]
                    return pos, line, line_start, lpar, (end, line, end - line_start + 1)


_UNIT = object()  # a compiled callback that hands its one child on


def _default_callback(builder, name, children):
    return builder.__default__(name, children, None)


def _compile_callbacks(rules, builder) -> dict | None:
    """The rule callbacks of lark's tree builder (syntax.grammar's options: LALR, inline
    transformer, maybe_placeholders) written out per rule as one small function each:
    lark's chain (child filter, then ExpandSingleChild, then the builder's method) is three
    Python calls and a loop per reduction, and a helper rule (`_rule`, `x*`) builds a Tree
    that its parent unpacks; here the filter is one list display and a helper's value is
    the list itself. The same children reach the same methods, in the same order (the
    tests compare the ASTs). None when a rule falls outside what is written out here."""
    out: dict = {}
    factories: dict[str, object] = {}
    for rule in rules:
        opts = rule.options
        name = rule.alias or opts.template_source or rule.origin.name
        user = getattr(builder, name, None)
        helper = rule.origin.name.startswith("_")
        if opts.keep_all_tokens or (helper and user is not None):
            return None
        if user is None and not helper:  # lark's default: a Tree (for `?rule`s, never built
            # in this grammar: their unaliased expansions have one child, handed on)
            user = functools.partial(_default_callback, builder, name)
        expand1 = bool(opts.expand1 and not rule.alias)
        filt = maybe_create_child_filter(rule.expansion, False, False, opts.empty_indices)
        if filt is None:
            include, append_none = [(i, False, 0) for i in range(len(rule.expansion))], 0
        elif filt.func is ChildFilterLALR:
            include, append_none = filt.args
        elif filt.func is ChildFilterLALR_NoPlaceholders:
            include, append_none = [(i, x, 0) for i, x in filt.args[0]], 0
        else:
            return None
        if filt is None and expand1 and len(rule.expansion) == 1:
            out[rule] = _UNIT
            continue
        parts: list[str] = []
        for i, to_expand, add_none in include:
            parts += ["None"] * add_none
            parts.append(f"*c[{i}]" if to_expand else f"c[{i}]")
        parts += ["None"] * append_none
        body = []
        if parts and parts[0].startswith("*"):  # left recursion: extend the child's list
            first = parts[0][1:]
            body.append(f"    f = {first}")
            if len(parts) > 1:
                body.append(f"    f += ({', '.join(p[1:] if p.startswith('*') else p for p in parts[1:])},)"
                            if not any(p.startswith("*") for p in parts[1:])
                            else f"    f = [*f, {', '.join(parts[1:])}]")
        elif filt is None:
            body.append("    f = c")
        else:
            body.append(f"    f = [{', '.join(parts)}]")
        if expand1:
            body.append("    if len(f) == 1:\n        return f[0]")
        body.append("    return f" if helper else "    return u(f)")
        src = "def make(u):\n  def cb(c):\n" + "\n".join("  " + b for b in body) + \
            "\n  return cb\n"
        make = factories.get(src)
        if make is None:
            ns: dict = {}
            exec(compile(src, "<pml rule callback>", "exec"), ns)  # noqa: S102 - our own text
            make = factories[src] = ns["make"]
        out[rule] = make(user)
    return out


def _plain(name) -> str:
    """`name` as an interned plain str."""
    return sys.intern(str.__str__(name))


class _LazyMod:
    """While parsing: the text of a skipped class modification (its '(' at line:col)."""

    __slots__ = ("src", "line", "col", "span")

    def __init__(self, src: str, line: int, col: int, span: Span) -> None:
        self.src, self.line, self.col, self.span = src, line, col, span


# ---------------------------------------------------------------------------------------
# Lazy annotations

_lock = threading.RLock()
# how to get the FastParser: set by syntax.parser when it is imported (it builds the
# parser on first use); with its lock
_provider: list = [lambda: None]


def install(provider, lock) -> None:
    """Called by syntax.parser: `provider()` gives the FastParser (or None)."""
    global _lock
    _provider[0] = provider
    _lock = lock


class _LazyModification:
    """`LazyAnnotation.modification`: a non-data descriptor, consulted only while the
    instance's `__dict__` has no `modification`, that is, until it is built."""

    def __get__(self, node, owner=None):
        if node is None:
            return self
        return _materialize(node)


def lazy_node(build):
    """A class decorator for a stand-in of a frozen AST node whose content is not built yet
    (source text here, a pickled body in the parse cache): `build(node)` builds it and
    reassigns the node's `__class__` to the real one (the layouts are the same). The
    decorated class's comparison, hash and repr build the node first, so nothing
    downstream can tell it from a node built eagerly."""

    def decorate(cls):
        def __eq__(self, other):  # noqa: N807 - the special method itself
            build(self)
            if type(other) is cls:
                build(other)
            return self == other  # now between real nodes, whichever side came first

        def __hash__(self):  # noqa: N807
            build(self)
            return hash(self)

        def __repr__(self):  # noqa: N807
            build(self)
            return repr(self)

        cls.__eq__, cls.__hash__, cls.__repr__ = __eq__, __hash__, __repr__
        return cls

    return decorate


@lazy_node(lambda node: _materialize(node))
class LazyAnnotation(A.Annotation):
    """An `Annotation` whose class modification is still source text (`_src`, with the
    position of its '(' in `_at`). The first read of `modification` (or a comparison, hash
    or repr) parses it; the node then becomes an `A.Annotation` (`lazy_node`)."""

    __slots__ = ()
    modification = _LazyModification()


class _LazyArguments:
    """`LazyModification.arguments`, as `_LazyModification` is for annotations."""

    def __get__(self, node, owner=None):
        if node is None:
            return self
        return _materialize_arguments(node)


@lazy_node(lambda node: _materialize_arguments(node))
class LazyModification(A.ClassModification):
    """A `ClassModification` nested in an annotation (`Icon(...)` in `annotation(Icon(...),
    experiment(...))`) whose arguments are still source text (`_src`, `_at` as in
    `LazyAnnotation`): reading an annotation builds its top-level arguments only. The first
    read of `arguments` (or a comparison, hash or repr) parses it and makes it an
    `A.ClassModification`."""

    __slots__ = ()
    arguments = _LazyArguments()


def _lazy_modification(src: str, line: int, col: int, span: Span) -> LazyModification:
    node = object.__new__(LazyModification)
    d = node.__dict__
    d["span"] = span
    d["_src"] = src
    d["_at"] = (line, col)
    return node


def is_lazy_modification(node) -> bool:
    """True while the arguments of `node` are still source text."""
    return type(node) is LazyModification and "arguments" not in node.__dict__


def _materialize_arguments(node: LazyModification) -> tuple:
    d = node.__dict__
    args = d.get("arguments")
    if args is None:
        args = _parse_lazy(d.get("_src"), d.get("_at"), d.get("span")).arguments
        args = d.setdefault("arguments", args)
    d.pop("_src", None)
    d.pop("_at", None)
    object.__setattr__(node, "__class__", A.ClassModification)
    return args


def _lazy_annotation(mod: _LazyMod, span: Span) -> LazyAnnotation:
    node = object.__new__(LazyAnnotation)
    d = node.__dict__
    d["span"] = span
    d["_src"] = mod.src
    d["_at"] = (mod.line, mod.col)
    return node


def is_lazy_annotation(node) -> bool:
    """True while the class modification of `node` is still source text."""
    return type(node) is LazyAnnotation and "modification" not in node.__dict__


def _materialize(node: LazyAnnotation) -> A.ClassModification:
    d = node.__dict__
    mod = d.get("modification")
    if mod is None:
        mod = _parse_lazy(d.get("_src"), d.get("_at"), d.get("span"))
        mod = d.setdefault("modification", mod)
    d.pop("_src", None)
    d.pop("_at", None)
    object.__setattr__(node, "__class__", A.Annotation)
    return mod


def _parse_lazy(src, at, span) -> A.ClassModification:
    fast = _provider[0]()
    file = span.file if isinstance(span, Span) else "<string>"
    if fast is None:
        raise LoadError("L207", "this annotation was stored as text, and this pml cannot parse "
                        "it lazily", span,
                        hint="delete the cache directory, or load with --no-cache")
    with _lock:
        b = fast.builder
        saved = (b.file, b._parens)  # noqa: SLF001 - a parse in progress is left as it was
        b.file, b._parens = file, {}  # noqa: SLF001
        try:
            mod = fast.parse_annotation(src, at[0], at[1])
        except (FastPathFailed, TypeError, IndexError, KeyError, AttributeError) as e:
            raise LoadError("L207", "the stored text of this annotation is damaged", span,
                            hint="delete the cache directory, or load with --no-cache") from e
        finally:
            b.file, b._parens = saved  # noqa: SLF001
    if not isinstance(mod, A.ClassModification):
        raise LoadError("L207", "the stored text of this annotation is damaged", span,
                        hint="delete the cache directory, or load with --no-cache")
    return mod
