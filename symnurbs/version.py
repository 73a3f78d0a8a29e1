"""The version of symnurbs (the report states it; keep it equal to ``pyproject.toml``'s)."""

__version__ = "0.1.0"
