"""Syntax phase: grammar, parser, AST and printer (P1xx diagnostics)."""
