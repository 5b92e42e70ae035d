"""ModelicaStrings: the string functions of `Modelica.Utilities.Strings` that the MSL's
tables need while flattening (`Strings.isEmpty`, `Strings.findLast`, `Strings.length` in
the `tableID` and `isCsvExt` bindings), written from their documentation (MSL 4.1.0,
`Modelica.Utilities.Strings`). Indices are 1-based, as in Modelica. Values only: strings
never reach the compiled model.
"""

from __future__ import annotations

from . import ExternalError, register


@register("ModelicaStrings_length", evaluate=True)
def _length(string: str) -> int:
    """The number of characters of `string`."""
    return len(string)


@register("ModelicaStrings_substring", evaluate=True)
def _substring(string: str, start: int, end: int) -> str:
    """Characters `start` to `end` (1-based, inclusive); an empty string when end < start."""
    if start < 1 or start > max(len(string), 1) and string:
        raise ExternalError(f"Strings.substring: startIndex = {start} is outside 1..{len(string)}")
    if end < start:
        return ""
    if end > len(string):
        raise ExternalError(f"Strings.substring: endIndex = {end} is beyond the string's "
                            f"length {len(string)}")
    return string[start - 1:end]


@register("ModelicaStrings_compare", evaluate=True)
def _compare(a: str, b: str, case_sensitive: bool) -> int:
    """`Modelica.Utilities.Types.Compare` as its index: Less 1, Equal 2, Greater 3."""
    if not case_sensitive:
        a, b = a.lower(), b.lower()
    return 1 if a < b else 2 if a == b else 3


@register("ModelicaStrings_skipWhiteSpace", evaluate=True)
def _skip_white_space(string: str, start: int) -> int:
    """The index of the first character at or after `start` that is not white space
    (length + 1 when there is none)."""
    i = max(start, 1)
    while i <= len(string) and string[i - 1] in " \t\n\r\f\v":
        i += 1
    return i
