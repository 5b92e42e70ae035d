"""Table files of ModelicaStandardTables, written from the MSL 4.1.0 documentation of
CombiTimeTable: the text format and CSV. MATLAB MAT-files are refused, naming the format.

Text format: the file starts with `#1`; a matrix is declared `double name(rows, cols)`
(or `float`), followed by its rows*cols numbers row-wise, in C syntax, separated by blanks,
tabs, commas or semicolons, a row possibly spanning several lines; `#` starts a comment
to the end of the line; several matrices may follow one another; a UTF-8 BOM is skipped.
CSV: numbers separated by `delimiter`, after `header_lines` lines of header (the table's
name is "Values"). A relative file name is relative to the working directory, as in the C
library.
"""

from __future__ import annotations

import os
import re

import numpy as np

from . import ExternalError

_DECL = re.compile(r"(double|float)\s+([^\s(),;#]+)\s*\(\s*(\d+)\s*,\s*(\d+)\s*\)")
_SEP = re.compile(r"[\s,;]+")


def read_table(file_name: str, table_name: str, delimiter: str = ",",
               header_lines: int = 0) -> np.ndarray:
    """The matrix `table_name` of the file `file_name` (ExternalError if it has none)."""
    low = file_name.lower()
    if low.endswith(".mat"):
        raise ExternalError(f"'{file_name}' is a MATLAB MAT-file, which pml cannot read",
                            hint="save the table in the text format (#1, double "
                                 "tab(rows,cols)) or as CSV")
    if file_name.startswith("modelica://"):
        raise ExternalError(f"'{file_name}' is a modelica:// URI; pml reads table files "
                            f"by path", hint="give the file's path")
    try:
        with open(file_name, encoding="utf-8-sig") as f:
            text = f.read()
    except OSError as e:
        raise ExternalError(f"cannot read the table file '{file_name}': {e.strerror} "
                            f"(working directory {os.getcwd()})",
                            hint="give an absolute path, or run pml from the file's "
                                 "directory") from None
    except UnicodeDecodeError:
        raise ExternalError(f"the table file '{file_name}' is not ASCII or UTF-8 text") \
            from None
    if low.endswith(".csv"):
        return _csv(text, file_name, delimiter, header_lines)
    return _text(text, file_name, table_name)


def _csv(text: str, file_name: str, delimiter: str, header_lines: int) -> np.ndarray:
    rows = []
    for k, line in enumerate(text.splitlines()[header_lines:], header_lines + 1):
        if not line.strip():
            continue
        try:
            rows.append([float(v) for v in line.split(delimiter or ",")])
        except ValueError:
            raise ExternalError(f"{file_name}:{k}: a value that is not a number "
                                f"(delimiter '{delimiter}', {header_lines} header lines)",
                                hint="set nHeaderLines to skip the header") from None
        if len(rows[-1]) != len(rows[0]):
            raise ExternalError(f"{file_name}:{k}: {len(rows[-1])} values, the first row "
                                f"has {len(rows[0])}")
    if not rows:
        raise ExternalError(f"the CSV file '{file_name}' has no rows of values")
    return np.array(rows)


def _text(text: str, file_name: str, table_name: str) -> np.ndarray:
    lines = text.splitlines()
    if not text.startswith("#1"):
        raise ExternalError(f"{file_name}:1: a table file in the text format starts with "
                            f"'#1'", hint="add the line '#1' at the top of the file")
    found: list[str] = []
    k = 1
    while k < len(lines):
        line = lines[k].split("#", 1)[0]
        k += 1
        if not line.strip():
            continue
        m = _DECL.match(line.strip())
        if m is None:
            raise ExternalError(f"{file_name}:{k}: expected a matrix declaration such as "
                                f"'double {table_name}(rows, cols)', found '{line.strip()}'")
        name, rows, cols = m.group(2), int(m.group(3)), int(m.group(4))
        found.append(name)
        values: list[str] = []
        rest = line.strip()[m.end():]
        start = k
        while len(values) < rows * cols:
            values.extend(v for v in _SEP.split(rest) if v)
            if len(values) >= rows * cols:
                break
            if k >= len(lines):
                raise ExternalError(f"{file_name}:{start}: the matrix '{name}' declares "
                                    f"{rows}x{cols} = {rows * cols} numbers, the file ends "
                                    f"after {len(values)}")
            rest = lines[k].split("#", 1)[0]
            k += 1
        if len(values) > rows * cols:
            raise ExternalError(f"{file_name}:{k}: the matrix '{name}' declares {rows * cols} "
                                f"numbers, more follow")
        if name != table_name:
            continue
        try:
            return np.array([float(v) for v in values]).reshape(rows, cols)
        except ValueError:
            bad = next(v for v in values if not _is_number(v))
            raise ExternalError(f"{file_name}: the matrix '{name}' has '{bad}', which is "
                                f"not a number") from None
    raise ExternalError(f"the table file '{file_name}' has no matrix '{table_name}'",
                        hint=("its matrices are: " + ", ".join(found)) if found else
                        "it declares no matrix ('double name(rows, cols)')")


def _is_number(v: str) -> bool:
    try:
        float(v)
    except ValueError:
        return False
    return True
