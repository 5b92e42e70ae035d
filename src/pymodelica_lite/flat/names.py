"""How flat variable names are spelled: array elements and derivatives.

Consumes a name and subscripts (or a name whose derivative is meant); produces the flat
name as text, `x[1,3]` (comma-separated, no spaces, as flattening writes them) and
`der(x)` (the name of the derivative variable in the compiled model and its results).
The one place that spells them, so that a producer and a consumer of such a name cannot
disagree.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence

__all__ = ["element", "elements", "derivative"]


def element(name: str, index: Sequence[int]) -> str:
    """`name[i,j]`, or `name` itself for an empty index (a scalar)."""
    return f"{name}[{','.join(map(str, index))}]" if index else name


def elements(name: str, dims: Iterable[int]) -> list[str]:
    """Every element of the array `name` of size `dims`, in row-major order."""
    return [element(name, i) for i in itertools.product(*(range(1, n + 1) for n in dims))]


def derivative(name: str) -> str:
    """The name of the derivative of `name`: `der(name)`."""
    return f"der({name})"
