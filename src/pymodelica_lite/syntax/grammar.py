"""Build the one LALR parser for grammars/nmo.lark (cached per process and on disk).

Consumes the grammar file (found through `resources`) and the callbacks of
`syntax.transformer`; produces `(Lark, AstBuilder)`. lark's own analysis cache is kept in
the pml user cache directory, keyed by lark on the grammar text and options.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

from lark import Lark, Token
from lark import lexer as lark_lexer

from ..resources import grammar_path, user_cache_dir
from .transformer import AstBuilder


@cache
def grammar_text() -> str:
    return grammar_path().read_text(encoding="utf-8")


def build_parser(lexer_callbacks: dict[str, Callable[[Token], Token]], *,
                 strict: bool = False) -> tuple[Lark, AstBuilder]:
    """A new LALR parser whose callbacks build the AST. `strict=True` makes lark reject
    any shift/reduce conflict or terminal collision (used by the grammar's own test)."""
    builder = AstBuilder()
    cache_file: str | bool = False
    cdir = user_cache_dir()
    if cdir is not None and not strict:
        try:
            cdir.mkdir(parents=True, exist_ok=True)
            cache_file = str(cdir / "lark-nmo.cache")
        except OSError:
            cache_file = False
    # lark checks every pair of terminals for collisions with interegular when that is
    # installed (the test extras); without strict it only logs them, and the check was
    # 0.9 s of a 1.9 s build: it runs for strict=True (the grammar's own test) only
    checks = lark_lexer.has_interegular
    lark_lexer.has_interegular = checks and strict
    try:
        parser = _lark(lexer_callbacks, builder, strict, cache_file)
    finally:
        lark_lexer.has_interegular = checks
    return parser, builder


def _lark(lexer_callbacks, builder: AstBuilder, strict: bool, cache_file: str | bool) -> Lark:
    return Lark(
        grammar_text(),
        parser="lalr",
        lexer="basic",
        transformer=builder,
        lexer_callbacks=lexer_callbacks,
        maybe_placeholders=True,
        propagate_positions=False,  # spans are computed by the callbacks from tokens
        strict=strict,
        cache=cache_file,
    )
