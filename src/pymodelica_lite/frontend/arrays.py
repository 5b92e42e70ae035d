"""Array operations on lowered values (spec 10.3–10.6): products, concatenation and the
array built-in functions. The flat model is scalar, so these run while flattening.

Consumes `Value`s; produces `Value`s. Raises `FlattenError` F401/F404 on size errors.
"""

from __future__ import annotations

from ..diagnostics import Span
from ..errors import FlattenError
from ..flat import ir as F
from .operators import binary, product_tree, sum_tree, unary
from .values import ArrayVal, Value, array_map, from_rows, shape_of


def _err(code: str, message: str, span: Span | None) -> FlattenError:
    return FlattenError(code, message, span)


_b = binary
_sum = sum_tree
_product = product_tree


def multiply(a: Value, b: Value, span: Span | None) -> Value:
    """`a * b` (spec 10.6.4): scalar times array, vector·vector, matrix products."""
    sa, sb = shape_of(a), shape_of(b)
    if not sa or not sb:
        return array_map(lambda x, y: _b("*", x, y), a, b)
    if len(sa) == 1 and len(sb) == 1:
        if sa != sb:
            raise _err("F401", f"scalar product of vectors of sizes {sa[0]} and {sb[0]}", span)
        return _sum([_b("*", x, y) for x, y in zip(a.items, b.items)])
    if len(sa) == 2 and len(sb) == 1:
        if sa[1] != sb[0]:
            raise _err("F401", f"matrix [{sa[0]}, {sa[1]}] times vector [{sb[0]}]", span)
        rows = a.rows()
        return ArrayVal((sa[0],), tuple(_sum([_b("*", x, y) for x, y in zip(r.items, b.items)])
                                        for r in rows))
    if len(sa) == 1 and len(sb) == 2:
        if sa[0] != sb[0]:
            raise _err("F401", f"vector [{sa[0]}] times matrix [{sb[0]}, {sb[1]}]", span)
        cols = transpose(b, span).rows()
        return ArrayVal((sb[1],), tuple(_sum([_b("*", x, y) for x, y in zip(a.items, c.items)])
                                        for c in cols))
    if len(sa) == 2 and len(sb) == 2:
        if sa[1] != sb[0]:
            raise _err("F401", f"matrix [{sa[0]}, {sa[1]}] times matrix [{sb[0]}, {sb[1]}]",
                       span)
        cols = transpose(b, span).rows()
        items = []
        for r in a.rows():
            for c in cols:
                items.append(_sum([_b("*", x, y) for x, y in zip(r.items, c.items)]))
        return ArrayVal((sa[0], sb[1]), tuple(items))
    raise _err("F401", f"'*' is not defined for arrays of {len(sa)} and {len(sb)} dimensions",
               span)


def matrix_power(a: Value, k: Value, span: Span | None) -> Value:
    if not isinstance(k, F.Lit) or not isinstance(k.value, int) or k.value < 0:
        raise _err("F404", "a matrix power needs a constant non-negative Integer exponent", span)
    n = a.shape[0]
    result = identity(n)
    for _ in range(k.value):
        result = multiply(result, a, span)
    return result


def identity(n: int) -> ArrayVal:
    return ArrayVal((n, n), tuple(F.Lit(1 if i == j else 0) for i in range(n) for j in range(n)))


def transpose(a: Value, span: Span | None) -> ArrayVal:
    if not isinstance(a, ArrayVal) or len(a.shape) < 2:
        raise _err("F404", "transpose needs a matrix", span)
    r, c = a.shape[0], a.shape[1]
    rest = a.shape[2:]
    rows = a.rows()
    out = []
    for j in range(c):
        for i in range(r):
            x = rows[i].rows()[j] if len(a.shape) > 2 else rows[i].items[j]
            out.append(x)
    if rest:
        return from_rows([from_rows(out[j * r:(j + 1) * r]) for j in range(c)])
    return ArrayVal((c, r), tuple(out))


def cat(k: int, values: list[Value], span: Span | None) -> Value:
    """Concatenate along dimension k (1-based)."""
    shapes = [shape_of(v) for v in values]
    nd = len(shapes[0])
    if nd == 0 or any(len(s) != nd for s in shapes) or not 1 <= k <= nd:
        raise _err("F404", f"cat({k}, ...) needs arrays with the same number of dimensions "
                           f"(at least {k})", span)
    for s in shapes:
        if s[:k - 1] != shapes[0][:k - 1] or s[k:] != shapes[0][k:]:
            raise _err("F401", "cat: the arrays differ in a dimension other than the "
                               f"concatenated one ({', '.join(map(str, shapes))})", span)
    if k == 1:
        rows = []
        for v in values:
            rows.extend(v.rows())
        return from_rows(rows)
    parts = [v.rows() for v in values]
    return from_rows([cat(k - 1, [p[i] for p in parts], span) for i in range(shapes[0][0])])


def promote(v: Value, n: int) -> Value:
    """Add trailing dimensions of size 1 up to n dimensions (spec 10.3.4)."""
    s = shape_of(v)
    items = v.items if isinstance(v, ArrayVal) else (v,)
    return ArrayVal((*s, *([1] * (n - len(s)))), items)


def matrix_rows(rows: list[list[Value]], span: Span | None) -> Value:
    """`[a, b; c, d]`: each row concatenated along dimension 2, rows along dimension 1."""
    nd = max(2, max(len(shape_of(v)) for row in rows for v in row))
    built = [cat(2, [promote(v, nd) for v in row], span) for row in rows]
    return cat(1, built, span)


def fill(value: Value, dims: list[int]) -> Value:
    if not dims:
        return value
    if 0 in dims:  # an empty array keeps every dimension: fill(0.0, 0, 2) is 0x2
        return ArrayVal((*dims, *shape_of(value)), ())
    return from_rows([fill(value, dims[1:]) for _ in range(dims[0])])


def linspace(a: F.Expr, b: F.Expr, n: int, span: Span | None) -> ArrayVal:
    if n < 2:
        raise _err("F404", f"linspace needs n >= 2, found {n}", span)
    items = []
    for i in range(n):
        frac = F.Lit(i / (n - 1))
        items.append(_b("+", a, _b("*", _b("-", b, a), frac)))
    return ArrayVal((n,), tuple(items))


def cross(x: Value, y: Value, span: Span | None) -> ArrayVal:
    if shape_of(x) != (3,) or shape_of(y) != (3,):
        raise _err("F404", "cross needs two vectors of size 3", span)
    a, b = x.items, y.items
    return ArrayVal((3,), (
        _b("-", _b("*", a[1], b[2]), _b("*", a[2], b[1])),
        _b("-", _b("*", a[2], b[0]), _b("*", a[0], b[2])),
        _b("-", _b("*", a[0], b[1]), _b("*", a[1], b[0])),
    ))


def skew(x: Value, span: Span | None) -> ArrayVal:
    if shape_of(x) != (3,):
        raise _err("F404", "skew needs a vector of size 3", span)
    a = x.items
    z = F.Lit(0)
    return ArrayVal((3, 3), (z, unary("-", a[2]), a[1], a[2], z, unary("-", a[0]),
                             unary("-", a[1]), a[0], z))


def reduce(op: str, v: Value, span: Span | None) -> F.Expr:
    """sum, product, min, max over all elements."""
    items = list(v.items) if isinstance(v, ArrayVal) else [v]
    if op == "sum":
        return _sum(items)
    if op == "product":
        return _product(items)
    if not items:
        raise _err("F404", f"{op} of an empty array", span)
    acc = items[0]
    for x in items[1:]:
        if isinstance(acc, F.Lit) and isinstance(x, F.Lit):
            acc = F.Lit(min(acc.value, x.value) if op == "min" else max(acc.value, x.value))
        else:
            acc = F.Call(op, (acc, x))
    return acc
