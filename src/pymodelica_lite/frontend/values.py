"""Values of lowered expressions: scalars are flat IR expressions; arrays, references to
structured components and record values are the small containers below.

Consumes nothing; produces `ArrayVal` (row-major elements with a shape), `InstRef` (a
component with a class type: connector, record or model element) and `RecordVal` (a
record built by its constructor), plus helpers to build, index and map them.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..flat import ir as F

if TYPE_CHECKING:
    from .instance import ClassInstance, InstComponent


@dataclass(frozen=True, slots=True)
class ArrayVal:
    """An array: `shape` and its elements in row-major order (each a scalar value)."""

    shape: tuple[int, ...]
    items: tuple[Any, ...]

    def __post_init__(self) -> None:
        n = 1
        for d in self.shape:
            n *= d
        assert n == len(self.items), (self.shape, len(self.items))

    def at(self, index: tuple[int, ...]) -> Any:
        """The element at a 1-based index tuple of full length."""
        flat = 0
        for i, d in zip(index, self.shape):
            flat = flat * d + (i - 1)
        return self.items[flat]

    def rows(self) -> list[Any]:
        """The sub-arrays (or scalars) along the first dimension."""
        if len(self.shape) == 1:
            return list(self.items)
        step = len(self.items) // self.shape[0]
        return [ArrayVal(self.shape[1:], self.items[i * step:(i + 1) * step])
                for i in range(self.shape[0])]


@dataclass(frozen=True, slots=True, eq=False)
class InstRef:
    """One element of a component whose type is a class (connector, record, model)."""

    comp: InstComponent
    index: tuple[int, ...]

    @property
    def instance(self) -> ClassInstance:
        return self.comp.instance(self.index)

    @property
    def path(self) -> str:
        return self.instance.path


@dataclass(frozen=True, slots=True)
class RecordVal:
    """A record value built by a record constructor call: its fields in order."""

    type_name: str
    fields: tuple[tuple[str, Any], ...]

    def field(self, name: str) -> Any:
        for n, v in self.fields:
            if n == name:
                return v
        raise KeyError(name)


@dataclass(frozen=True, slots=True, eq=False)
class FunctionVal:
    """A function passed as an argument (spec 12.4.2): `function g(p = 1)` is `g` with its
    input `p` bound, by name, to a value."""

    ref: Any  # scope.ClassRef of the function
    bound: tuple[tuple[str, Any], ...] = ()


Value = Any  # F.Expr | ArrayVal | InstRef | RecordVal | FunctionVal


def shape_of(v: Value) -> tuple[int, ...]:
    return v.shape if isinstance(v, ArrayVal) else ()


def from_rows(rows: list[Value]) -> Value:
    """Stack values of one shape along a new first dimension."""
    if not rows:
        return ArrayVal((0,), ())
    inner = shape_of(rows[0])
    items: list[Any] = []
    for r in rows:
        items.extend(r.items if isinstance(r, ArrayVal) else (r,))
    return ArrayVal((len(rows), *inner), tuple(items))


def array_map(fn, *vals: Value) -> Value:
    """Apply a scalar function elementwise; scalars broadcast over arrays."""
    shapes = [shape_of(v) for v in vals if isinstance(v, ArrayVal)]
    if not shapes:
        return fn(*vals)
    shape = shapes[0]
    n = len(vals[[isinstance(v, ArrayVal) for v in vals].index(True)].items)
    cols = [v.items if isinstance(v, ArrayVal) else (v,) * n for v in vals]
    return ArrayVal(shape, tuple(fn(*args) for args in zip(*cols)))


def index_tuples(shape: tuple[int, ...]) -> list[tuple[int, ...]]:
    return list(itertools.product(*(range(1, n + 1) for n in shape)))


def as_python(v: Value):
    """The Python value of a fully literal value (nested lists for arrays), else None."""
    if isinstance(v, F.Lit):
        return v.value
    if isinstance(v, F.EnumLit):
        return v
    if isinstance(v, ArrayVal):
        out = [as_python(x) for x in v.items]
        if any(x is None for x in out):
            return None
        return nest(out, v.shape)
    return None


def nest(items: list, shape: tuple[int, ...]) -> list:
    """Row-major `items` as nested lists of the given shape."""
    if len(shape) <= 1:
        return items
    step = len(items) // shape[0]
    return [nest(items[i * step:(i + 1) * step], shape[1:]) for i in range(shape[0])]


def from_python(x) -> Value:
    """The value of a Python number, bool, string, EnumLit or nested list."""
    if isinstance(x, F.EnumLit):
        return x
    if isinstance(x, (list, tuple)):
        return from_rows([from_python(e) for e in x])
    return F.Lit(x)
