"""Golden tests of flattening: every `tests/golden/flatten/*.nmo` holds a model and the
expected canonical flat text (status: correct) or the expected diagnostics (status:
incorrect) between `// Result:` and `// endResult`. Run with `--update-golden` to rewrite
the expected parts after reviewing the differences.

Header lines at the top of each file:
    // name: <short title>
    // status: correct | incorrect
    // model: <the class to flatten, e.g. Pkg.Test>
    // description: <what the case checks> (optional)
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from pymodelica_lite.diagnostics import PmlError
from pymodelica_lite.flat.balance import check_balance
from pymodelica_lite.flat.printer import print_flat
from pymodelica_lite.frontend.flatten import flatten
from pymodelica_lite.frontend.library import Library, search_path
from pymodelica_lite.frontend.parse_cache import ParseCache

GOLDEN = Path(__file__).parent / "flatten"
CASES = sorted(GOLDEN.glob("*.nmo"))
_RESULT = re.compile(r"^// Result:\n(.*?)^// endResult\n?", re.S | re.M)


def _header(text: str, key: str) -> str | None:
    m = re.search(rf"^// {key}:[ \t]*(.*)$", text, re.M)
    return m.group(1).strip() if m else None


def run_case(path: Path) -> str:
    """The actual output for a golden file: flat text, or rendered diagnostics."""
    text = path.read_text(encoding="utf-8")
    model = _header(text, "model")
    assert model, f"{path.name}: missing '// model:' header"
    lib = Library(search_path([GOLDEN], cwd=GOLDEN), ParseCache(None))
    try:
        flat = flatten(lib, model).model
        check_balance(flat)
        out = print_flat(flat)
    except PmlError as e:
        out = e.render()
    return out.replace(str(GOLDEN) + "/", "").rstrip("\n") + "\n"


def _expected(text: str) -> str | None:
    m = _RESULT.search(text)
    if m is None:
        return None
    lines = m.group(1).splitlines()
    return "\n".join(ln[3:] if ln.startswith("// ") else ln[2:] for ln in lines) + "\n"


def _with_result(text: str, actual: str) -> str:
    block = "// Result:\n" + "".join(f"// {ln}\n" if ln else "//\n"
                                     for ln in actual.rstrip("\n").split("\n")) + "// endResult\n"
    if _RESULT.search(text):
        return _RESULT.sub(lambda _: block, text, count=1)
    return text.rstrip("\n") + "\n" + block


def test_corpus_is_large_enough():
    assert len(CASES) >= 80, f"only {len(CASES)} golden cases"
    statuses = [_header(p.read_text(encoding="utf-8"), "status") for p in CASES]
    assert statuses.count("incorrect") >= 20 and statuses.count("correct") >= 40


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_golden(path: Path, request):
    text = path.read_text(encoding="utf-8")
    status = _header(text, "status")
    assert status in ("correct", "incorrect"), f"{path.name}: bad '// status:' header"
    actual = run_case(path)
    if request.config.getoption("--update-golden"):
        path.write_text(_with_result(text, actual), encoding="utf-8")
        return
    expected = _expected(text)
    assert expected is not None, f"{path.name}: no '// Result:' block (run --update-golden)"
    is_error = bool(re.search(r"error\[[A-Z]\d{3}\]", actual.split("\n", 1)[0]))
    assert is_error == (status == "incorrect"), actual
    assert actual == expected


def test_flattening_is_deterministic():
    for path in CASES[:20]:
        assert run_case(path) == run_case(path)
