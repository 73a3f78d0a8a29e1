"""How symnurbs objects show themselves as LaTeX, without importing the writer.

Numbers (this kernel) and basis functions and curves (the construction) are
displayed by the LaTeX writer of :mod:`symnurbs.io.latex`, a higher layer.  Rather
than import it, they inherit :class:`LatexDisplay`, whose hooks -- SymPy's
``_latex`` (``sympy.latex(obj)``) and Jupyter's ``_repr_latex_`` -- call whatever
writer has been registered with :func:`register_latex_writer`.  The LaTeX layer
registers itself when it is imported, and ``import symnurbs`` imports it.
"""

from __future__ import annotations

from typing import Callable

__all__ = ["LatexDisplay", "register_latex_writer"]

_writer: Callable[[object], str] | None = None


def register_latex_writer(writer: Callable[[object], str]) -> None:
    """Make ``writer(obj) -> str`` (math-mode LaTeX) the target of the hooks."""
    global _writer
    _writer = writer


class LatexDisplay:
    """Mixin: ``sympy.latex(obj)`` and Jupyter's rendered math through the
    registered writer (plain text when none is registered)."""

    __slots__ = ()

    def _latex(self, printer) -> str:
        if _writer is None:
            return printer._print(str(self))
        return _writer(self)

    def _repr_latex_(self) -> str | None:
        if _writer is None:
            return None
        return f"$${_writer(self)}$$"
