"""The coordinate functions of a curve on one nonempty span (thesis section 3.6,
eq. (20)–(21)): :class:`SpanFunction`, what :meth:`Curve.coordinates
<symnurbs.construction.curve.Curve.coordinates>` returns and the number
back-ends (:mod:`~symnurbs.construction.values`) make.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Callable, Sequence

import sympy

from ..errors import UnsupportedCurveError
from ..kernel.display import LatexDisplay
from ..kernel.real import Real
from .basis import variable

__all__ = ["SpanFunction"]


@dataclass(frozen=True, eq=False)
class SpanFunction(LatexDisplay):
    """The coordinate functions on one nonempty span, in the thesis's form (3)–(4):
    x_d(u) = numerators[d](u) / denominator(u), with denominator Σ N_{i,p}(u)·w_i
    and numerators Σ N_{i,p}(u)·w_i·P_i; coefficients in ascending powers of u.

    ``span`` is the pair of knots (exact SymPy numbers); it may be given as a
    function that returns it, called on first use (irrational knots are long
    SymPy expressions that certified coefficients never need)."""

    _span: tuple[sympy.Expr, sympy.Expr] | Callable[[], tuple[sympy.Expr, sympy.Expr]]
    numerators: tuple[tuple[Real, ...], ...]
    denominator: tuple[Real, ...]

    @cached_property
    def span(self) -> tuple[sympy.Expr, sympy.Expr]:
        """The pair of knots, made on first use (a cached property writes the
        instance's own dictionary, so the dataclass stays frozen)."""
        span = self._span
        return tuple(span()) if callable(span) else span

    def __eq__(self, other) -> bool:
        if not isinstance(other, SpanFunction):
            return NotImplemented
        return (self.span, self.numerators, self.denominator) == (other.span, other.numerators, other.denominator)

    def __hash__(self) -> int:
        return hash((self.span, self.numerators, self.denominator))

    @property
    def is_exact(self) -> bool:
        """True when every coefficient, numerators and denominator, is exact."""
        return all(c.is_exact for c in self.denominator) and all(c.is_exact for n in self.numerators for c in n)

    def expressions(self, symbol: sympy.Symbol | None = None) -> tuple[sympy.Expr, ...]:
        """The exact rational functions x(u), y(u)(, z(u)) on this span, in
        ``symbol`` (default :data:`symnurbs.u`)."""
        x = variable(symbol)
        if not self.is_exact:
            raise UnsupportedCurveError("this span's coefficients are certified decimals, not exact (irrational H or U)")
        den = _as_polynomial(self.denominator, x)
        return tuple(_as_polynomial(num, x) / den for num in self.numerators)

    def __repr__(self) -> str:
        a, b = self.span
        return f"SpanFunction(span=({a}, {b}), dimension={len(self.numerators)}, degree={len(self.denominator) - 1})"


def _as_polynomial(coefficients: Sequence[Real], u: sympy.Symbol) -> sympy.Expr:
    return sympy.Add(*[c.exact * u**k for k, c in enumerate(coefficients)])
