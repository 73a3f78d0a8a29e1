"""Rational basis functions R_{i,p}(u) = w_i N_{i,p}(u) / Σ_j w_j N_{j,p}(u)
(thesis Def. 5, eq. (3)), exact, piece by piece as in section 3.4."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import sympy

from ..kernel.display import LatexDisplay
from .basis import U, basis_functions

__all__ = ["RationalBasisFunction", "rational_basis_functions"]


@dataclass(frozen=True)
class RationalBasisFunction(LatexDisplay):
    """R_{index,degree}: per nonempty span, numerator w_i·N_{i,p} and the common
    denominator Σ_j w_j N_{j,p}, both as ascending coefficient tuples."""

    index: int
    degree: int
    weight: sympy.Expr
    pieces: tuple[tuple[tuple[sympy.Expr, sympy.Expr], tuple[sympy.Expr, ...], tuple[sympy.Expr, ...]], ...]

    def expression(self, span_index: int, u: sympy.Symbol = U) -> sympy.Expr:
        _, num, den = self.pieces[span_index]
        numerator = sympy.Add(*[c * u**k for k, c in enumerate(num)])
        if numerator == 0:
            return sympy.S.Zero
        return numerator / sympy.Add(*[c * u**k for k, c in enumerate(den)])

    def as_piecewise(self, u: sympy.Symbol = U) -> sympy.Piecewise:
        last = len(self.pieces) - 1
        branches = [
            (self.expression(s, u), (u >= a) & ((u <= b) if s == last else (u < b)))
            for s, ((a, b), _, _) in enumerate(self.pieces)
        ]
        return sympy.Piecewise(*branches, (sympy.S.Zero, True))

    def __repr__(self) -> str:
        return f"R[{self.index},{self.degree}]"



def rational_basis_functions(knots: Sequence, degree: int, weights: Sequence) -> tuple[RationalBasisFunction, ...]:
    """R_{i,degree} for i = 0..n on ``knots`` with exact ``weights``.

    >>> R = rational_basis_functions([0, 0, 1, 1], 1, [1, 2])
    >>> R[1].expression(0)
    2*u/(u + 1)
    """
    ns = basis_functions(knots, degree)
    ws = [sympy.sympify(w) for w in weights]
    if len(ws) != len(ns):
        raise ValueError(f"expected {len(ns)} weights, got {len(ws)}")
    spans = ns[0].spans
    denominators = [
        tuple(sympy.expand(sum((w * f.pieces[s][1][k] for f, w in zip(ns, ws)), sympy.S.Zero))
              for k in range(degree + 1))
        for s in range(len(spans))
    ]
    return tuple(
        RationalBasisFunction(
            f.index, degree, w,
            tuple((spans[s], tuple(w * c for c in f.pieces[s][1]), denominators[s]) for s in range(len(spans))),
        )
        for f, w in zip(ns, ws)
    )
