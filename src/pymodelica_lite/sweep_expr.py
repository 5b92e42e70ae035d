"""The output expressions of a sweep: a small, safe language over one simulation result.

Consumes the text of an expression (`"mean(velocity_m_s, stop - 5, stop)"`); produces an
`Expression` (parsed once, checked against the model's names) whose `evaluate(result)`
gives one number. Nothing is handed to Python's `eval`: the text is tokenized and parsed
here, and only the operators and functions below exist.

    numbers       2, 0.5, 1e-3          names     velocity_m_s, boat.energy.panel[1].data.m
    operators     + - * / ^ (or **), unary -, parentheses
    constants     start, stop (the result's first and last time), pi, time (the time axis)
    reductions    final(x), initial(x), at(x, t), mean(x[, t0, t1]), integral(x[, t0, t1]),
                  max(x[, t0, t1]), min(x[, t0, t1]), rms(x[, t0, t1]), std(x[, t0, t1])
    element-wise  abs, sqrt, exp, log, log10, sin, cos, tan, tanh, sign

A name stands for the variable's trajectory (a parameter's is constant); arithmetic works
point by point. A reduction makes one number of a trajectory over the whole run or over
the window [t0, t1] (the ends interpolated). An expression that is still a trajectory at
the end gives its final value, so `velocity_m_s` alone means `final(velocity_m_s)`. At an
event the time appears twice (left and right limits): `at` takes the right limit, as the
result's final value is the last one.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from .errors import SweepError

__all__ = ["Expression", "parse_expression", "FUNCTIONS"]


# ----------------------------------------------------------------------- syntax tree
@dataclass(frozen=True, slots=True)
class Num:
    value: float
    col: int


@dataclass(frozen=True, slots=True)
class Name:
    name: str
    col: int


@dataclass(frozen=True, slots=True)
class Call:
    function: str
    args: tuple
    col: int


@dataclass(frozen=True, slots=True)
class BinOp:
    op: str
    left: object
    right: object
    col: int


@dataclass(frozen=True, slots=True)
class Neg:
    operand: object
    col: int


_CONSTANTS = ("start", "stop", "pi", "time")


# ----------------------------------------------------------------------- the functions
def _window(result, x, t0=None, t1=None):
    """(times, values) of `x` over [t0, t1], the ends interpolated (the whole run when
    the window is not given)."""
    t = result.time
    x = np.broadcast_to(np.asarray(x, dtype=float), t.shape)
    lo = t[0] if t0 is None else float(t0)
    hi = t[-1] if t1 is None else float(t1)
    if not (t[0] - 1e-12 * max(1.0, abs(t[0])) <= lo < hi <= t[-1] + 1e-12 * max(1.0, abs(t[-1]))):
        raise _EvalError(f"the window [{lo:g}, {hi:g}] is not inside the result's time "
                         f"[{t[0]:g}, {t[-1]:g}] with a start before its end")
    inside = (t > lo) & (t < hi)
    times = np.concatenate(([lo], t[inside], [hi]))
    values = np.concatenate(([_at(t, x, lo)], x[inside], [_at(t, x, hi, left=True)]))
    return times, values


def _at(t, x, when: float, left: bool = False) -> float:
    """x at time `when`: the sample there (the right limit at an event, the left one with
    `left`), else linear interpolation between the samples around it."""
    i = int(np.searchsorted(t, when, side="left" if left else "right"))
    if left:
        if i < len(t) and t[i] == when:
            return float(x[i])
    elif i > 0 and t[i - 1] == when:
        return float(x[i - 1])
    # t[i-1] < when < t[i]: interpolate
    i = min(max(i, 1), len(t) - 1)
    t_a, t_b = t[i - 1], t[i]
    if t_b == t_a:
        return float(x[i])
    w = (when - t_a) / (t_b - t_a)
    return float(x[i - 1] + w * (x[i] - x[i - 1]))


def _final(result, x):
    return float(np.broadcast_to(x, result.time.shape)[-1])


def _initial(result, x):
    return float(np.broadcast_to(x, result.time.shape)[0])


def _at_time(result, x, when):
    t = result.time
    when = float(when)
    if not (t[0] <= when <= t[-1]):
        raise _EvalError(f"at(): the time {when:g} is outside the result's time "
                         f"[{t[0]:g}, {t[-1]:g}]")
    return _at(t, np.broadcast_to(np.asarray(x, dtype=float), t.shape), when)


def _integral(result, x, t0=None, t1=None):
    times, values = _window(result, x, t0, t1)
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(times)))


def _mean(result, x, t0=None, t1=None):
    times, _ = _window(result, x, t0, t1)
    return _integral(result, x, t0, t1) / (times[-1] - times[0])


def _rms(result, x, t0=None, t1=None):
    return math.sqrt(max(_mean(result, np.square(np.asarray(x, dtype=float)), t0, t1), 0.0))


def _std(result, x, t0=None, t1=None):
    m = _mean(result, x, t0, t1)
    return math.sqrt(max(_mean(result, np.square(np.asarray(x, dtype=float) - m), t0, t1), 0.0))


def _max(result, x, t0=None, t1=None):
    return float(np.max(_window(result, x, t0, t1)[1]))


def _min(result, x, t0=None, t1=None):
    return float(np.min(_window(result, x, t0, t1)[1]))


# name -> (the function of (result, *args), the allowed numbers of arguments, what it does)
_REDUCTIONS: dict[str, tuple[Callable, tuple[int, ...], str]] = {
    "final": (_final, (1,), "the value at the end of the run"),
    "initial": (_initial, (1,), "the value at the start of the run"),
    "at": (_at_time, (2,), "at(x, t): the value at time t (interpolated)"),
    "mean": (_mean, (1, 3), "the time average, over the run or over [t0, t1]"),
    "integral": (_integral, (1, 3), "the time integral (trapezoidal)"),
    "max": (_max, (1, 3), "the largest value"),
    "min": (_min, (1, 3), "the smallest value"),
    "rms": (_rms, (1, 3), "the root mean square"),
    "std": (_std, (1, 3), "the standard deviation over time"),
}
_ELEMENTWISE: dict[str, Callable] = {
    "abs": np.abs, "sqrt": np.sqrt, "exp": np.exp, "log": np.log, "log10": np.log10,
    "sin": np.sin, "cos": np.cos, "tan": np.tan, "tanh": np.tanh, "sign": np.sign,
}
FUNCTIONS: tuple[str, ...] = tuple(sorted((*_REDUCTIONS, *_ELEMENTWISE)))


class _EvalError(Exception):
    """A value an expression cannot be evaluated at (a window outside the run): the
    point's output fails with this message."""


# ----------------------------------------------------------------------- tokens
_OPERATORS = ("**", "+", "-", "*", "/", "^", "(", ")", ",")


def _tokens(text: str, where: str) -> list[tuple[str, str, int]]:
    """(kind, text, column) tokens: 'num', 'name', 'op', then 'end'."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
            continue
        if c.isdigit() or (c == "." and i + 1 < n and text[i + 1].isdigit()):
            j = i
            while j < n and (text[j].isdigit() or text[j] == "."):
                j += 1
            if j < n and text[j] in "eE":
                k = j + 1
                if k < n and text[k] in "+-":
                    k += 1
                if k < n and text[k].isdigit():
                    j = k
                    while j < n and text[j].isdigit():
                        j += 1
            try:
                float(text[i:j])
            except ValueError:
                raise _syntax(where, text, i, f"'{text[i:j]}' is not a number") from None
            out.append(("num", text[i:j], i))
            i = j
            continue
        if c.isalpha() or c == "_":
            j = _name_end(text, i, where)
            out.append(("name", text[i:j], i))
            i = j
            continue
        op = next((o for o in _OPERATORS if text.startswith(o, i)), None)
        if op is None:
            raise _syntax(where, text, i, f"unexpected character '{c}'")
        out.append(("op", op, i))
        i += len(op)
    out.append(("end", "", n))
    return out


def _name_end(text: str, i: int, where: str) -> int:
    """The end of a dotted name with subscripts (`a.b[1].c`, `x[1,2]`) starting at i."""
    n = len(text)
    while True:
        while i < n and (text[i].isalnum() or text[i] == "_"):
            i += 1
        if i < n and text[i] == "[":
            j = text.find("]", i)
            if j < 0 or not all(p.strip().isdigit() for p in text[i + 1:j].split(",")):
                raise _syntax(where, text, i, "a subscript is whole numbers in brackets, "
                                              "like x[2] or x[1,3]")
            i = j + 1
        if i + 1 < n and text[i] == "." and (text[i + 1].isalpha() or text[i + 1] == "_"):
            i += 1
            continue
        return i


def _syntax(where: str, text: str, col: int, message: str, hint: str | None = None):
    pointer = f"    {text}\n    {' ' * col}^"
    return SweepError("R731", f"{where}: {message} (column {col + 1})\n{pointer}", hint=hint)


# ----------------------------------------------------------------------- parser
class _Parser:
    """Recursive descent, precedence from low to high: + -, * /, unary -, ^ (right)."""

    def __init__(self, text: str, where: str) -> None:
        self.text, self.where = text, where
        self.toks = _tokens(text, where)
        self.i = 0

    def peek(self):
        return self.toks[self.i]

    def take(self):
        tok = self.toks[self.i]
        self.i += 1
        return tok

    def error(self, tok, message, hint=None):
        return _syntax(self.where, self.text, tok[2], message, hint)

    def expect(self, op: str):
        tok = self.take()
        if tok[:2] != ("op", op):
            got = "the end" if tok[0] == "end" else f"'{tok[1]}'"
            raise self.error(tok, f"expected '{op}', found {got}")
        return tok

    def parse(self):
        if self.peek()[0] == "end":
            raise self.error(self.peek(), "the expression is empty",
                             hint="for example final(x) or mean(x, stop - 5, stop)")
        e = self.sum()
        tok = self.peek()
        if tok[0] != "end":
            raise self.error(tok, f"unexpected '{tok[1]}' after a complete expression")
        return e

    def sum(self):
        e = self.product()
        while self.peek()[:2] in (("op", "+"), ("op", "-")):
            tok = self.take()
            e = BinOp(tok[1], e, self.product(), tok[2])
        return e

    def product(self):
        e = self.unary()
        while self.peek()[:2] in (("op", "*"), ("op", "/")):
            tok = self.take()
            e = BinOp(tok[1], e, self.unary(), tok[2])
        return e

    def unary(self):
        tok = self.peek()
        if tok[:2] == ("op", "-"):
            self.take()
            return Neg(self.unary(), tok[2])
        if tok[:2] == ("op", "+"):
            self.take()
            return self.unary()
        return self.power()

    def power(self):
        base = self.atom()
        tok = self.peek()
        if tok[:2] in (("op", "^"), ("op", "**")):
            self.take()
            return BinOp("^", base, self.unary(), tok[2])
        return base

    def atom(self):
        tok = self.take()
        kind, text, col = tok
        if kind == "num":
            return Num(float(text), col)
        if kind == "name":
            if self.peek()[:2] == ("op", "("):
                return self.call(tok)
            return Name(text, col)
        if (kind, text) == ("op", "("):
            e = self.sum()
            self.expect(")")
            return e
        got = "the end of the expression" if kind == "end" else f"'{text}'"
        raise self.error(tok, f"expected a number, a name or '(', found {got}")

    def call(self, tok):
        name, col = tok[1], tok[2]
        if name not in _REDUCTIONS and name not in _ELEMENTWISE:
            close = difflib.get_close_matches(name, FUNCTIONS, n=1)
            raise self.error(tok, f"unknown function '{name}'",
                             hint=f"did you mean '{close[0]}'?" if close else
                             "the functions are: " + ", ".join(FUNCTIONS))
        self.expect("(")
        args = []
        if self.peek()[:2] != ("op", ")"):
            args.append(self.sum())
            while self.peek()[:2] == ("op", ","):
                self.take()
                args.append(self.sum())
        self.expect(")")
        allowed = _REDUCTIONS[name][1] if name in _REDUCTIONS else (1,)
        if len(args) not in allowed:
            usage = _REDUCTIONS[name][2] if name in _REDUCTIONS else f"{name}(x)"
            counts = " or ".join(str(k) for k in allowed)
            raise self.error(tok, f"{name}() takes {counts} argument(s), got {len(args)}",
                             hint=usage)
        return Call(name, tuple(args), col)


# ----------------------------------------------------------------------- expressions
@dataclass(frozen=True, slots=True)
class Expression:
    """A parsed output expression (picklable: it travels to the workers)."""

    label: str
    text: str
    tree: object

    def names(self) -> tuple[str, ...]:
        """The variable and parameter names the expression reads (not the constants)."""
        out: list[str] = []
        _walk_names(self.tree, out)
        return tuple(dict.fromkeys(n for n in out if n not in _CONSTANTS))

    def check(self, known: Iterable[str]) -> None:
        """Raise `SweepError` R731 naming the first name that is not in `known`."""
        known = set(known)
        nodes: list[Name] = []
        _walk_nodes(self.tree, nodes)
        for node in nodes:
            if node.name in _CONSTANTS or node.name in known:
                continue
            close = difflib.get_close_matches(node.name, sorted(known), n=3)
            hint = ("did you mean " + ", ".join(f"'{c}'" for c in close) + "?") if close else \
                "names are the model's flat names, as in 'pml simulate --vars'"
            raise _syntax(f"output '{self.label}'", self.text, node.col,
                          f"the model has no variable or parameter '{node.name}'", hint)

    def evaluate(self, result) -> float:
        """The expression's value for one `SimResult` (a trajectory gives its final
        value). Raises `ValueError` with a message for a window outside the run."""
        with np.errstate(all="ignore"):
            try:
                value = _eval(self.tree, result)
            except _EvalError as e:
                raise ValueError(f"output '{self.label}': {e}") from None
        arr = np.asarray(value, dtype=float)
        return float(arr.reshape(-1)[-1]) if arr.ndim else float(arr)


def _walk_nodes(node, out: list) -> None:
    match node:
        case Name():
            out.append(node)
        case Call(args=args):
            for a in args:
                _walk_nodes(a, out)
        case BinOp(left=left, right=right):
            _walk_nodes(left, out)
            _walk_nodes(right, out)
        case Neg(operand=operand):
            _walk_nodes(operand, out)


def _walk_names(node, out: list[str]) -> None:
    nodes: list[Name] = []
    _walk_nodes(node, nodes)
    out.extend(n.name for n in nodes)


def _eval(node, result):
    match node:
        case Num(value=v):
            return v
        case Name(name="start"):
            return float(result.time[0])
        case Name(name="stop"):
            return float(result.time[-1])
        case Name(name="pi"):
            return math.pi
        case Name(name=name):
            return result[name]
        case Neg(operand=operand):
            return -_eval(operand, result)
        case BinOp(op=op, left=left, right=right):
            a, b = _eval(left, result), _eval(right, result)
            if op == "+":
                return a + b
            if op == "-":
                return a - b
            if op == "*":
                return a * b
            if op == "/":
                return np.divide(a, b)
            return np.power(np.asarray(a, dtype=float), b)
        case Call(function=f, args=args):
            values = [_eval(a, result) for a in args]
            if f in _ELEMENTWISE:
                return _ELEMENTWISE[f](np.asarray(values[0], dtype=float))
            for v in values[1:]:
                if np.ndim(v):
                    raise _EvalError(f"{f}(): a time must be a number, not a trajectory")
            return _REDUCTIONS[f][0](result, *values)
    raise TypeError(f"not an expression node: {node!r}")  # pragma: no cover - parser bug


def parse_expression(label: str, text: str) -> Expression:
    """Parse the output expression `text` named `label`; raises `SweepError` (R731) with
    the column of the first problem."""
    if not isinstance(text, str):
        raise SweepError("R731", f"output '{label}': expected the text of an expression, got "
                                 f"{text!r}", hint="for example \"final(x)\"")
    return Expression(label, text, _Parser(text, f"output '{label}'").parse())
