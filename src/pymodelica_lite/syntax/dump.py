"""`dump(node) -> str`: the AST as an indented tree with spans, for `pml parse --dump`.

Consumes any syntax node; produces text, one node or field per line:

    ClassDef @3:1-31:8 name='Bar' restriction=model partial
      specifier: LongClassSpecifier @3:15-31:8 end_name='Bar'
        sections[0]: ElementSection @4:3-11:35 visibility=public
"""

from __future__ import annotations

import dataclasses
import enum

from ..diagnostics import Span


def _is_node(v) -> bool:
    return dataclasses.is_dataclass(v) and not isinstance(v, type) and not isinstance(v, Span)


def _scalar(v) -> str:
    if isinstance(v, enum.Enum):
        return v.value or "none"
    return repr(v)


def _is_default(node) -> bool:
    """True for a prefix record with every field at its default (not worth a line)."""
    try:
        return node == type(node)()
    except TypeError:  # a node with required fields
        return False


def _where(node) -> str:
    sp = getattr(node, "span", None)
    if isinstance(sp, Span):
        return f" @{sp.line}:{sp.col}-{sp.end_line}:{sp.end_col}"
    return ""


def _lines(label: str, v, indent: int, out: list[str]) -> None:
    pad = "  " * indent
    head = f"{pad}{label}: " if label else pad
    if _is_node(v):
        scalars, children = [], []
        for f in dataclasses.fields(v):
            if f.name in ("span", "end_span", "name_span"):
                continue
            val = getattr(v, f.name)
            if _is_node(val) and _is_default(val):
                continue
            if _is_node(val) or (isinstance(val, tuple) and any(
                    _is_node(x) or isinstance(x, tuple) for x in val)):
                children.append((f.name, val))
            elif val in (None, (), False, "") or (isinstance(val, enum.Enum) and not val.value):
                continue
            elif val is True:
                scalars.append(f.name)
            else:
                scalars.append(f"{f.name}={_scalar(val)}")
        out.append(f"{head}{type(v).__name__}{_where(v)}" + (" " + " ".join(scalars) if scalars else ""))
        for name, val in children:
            _lines(name, val, indent + 1, out)
    elif isinstance(v, tuple):
        for i, item in enumerate(v):
            _lines(f"{label}[{i}]", item, indent, out)
    else:
        out.append(f"{head}{_scalar(v)}")


def dump(node) -> str:
    """The indented tree of `node` and everything below it."""
    out: list[str] = []
    _lines("", node, 0, out)
    return "\n".join(out)
