"""Parsing grammars shipped with smtbt (LALR grammars and search grammars)."""
