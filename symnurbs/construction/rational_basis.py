"""Rational basis functions R_{i,p}(u) = w_i N_{i,p}(u) / Σ_j w_j N_{j,p}(u)
(thesis Def. 5, eq. (3)), exact, piece by piece as in section 3.4."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import sympy

from ..errors import WeightError
from ..kernel.display import LatexDisplay
from ..kernel.order import compare
from ..kernel.real import to_fraction, to_sympy
from .basis import basis_functions, interval_piecewise, variable
from .points import as_sequence

__all__ = ["RationalBasisFunction", "rational_basis_functions"]


@dataclass(frozen=True)
class RationalBasisFunction(LatexDisplay):
    """R_{index,degree}: per nonempty span, numerator w_i·N_{i,p} and the common
    denominator Σ_j w_j N_{j,p}, both as ascending coefficient tuples."""

    index: int
    degree: int
    weight: sympy.Expr
    pieces: tuple[tuple[tuple[sympy.Expr, sympy.Expr], tuple[sympy.Expr, ...], tuple[sympy.Expr, ...]], ...]

    def expression(self, span_index: int, symbol: sympy.Symbol | None = None) -> sympy.Expr:
        """w_i·N_{i,p} / Σ_j w_j N_{j,p} on the ``span_index``-th nonempty span, in
        ``symbol`` (default :data:`symnurbs.u`)."""
        x = variable(symbol)
        _, num, den = self.pieces[span_index]
        numerator = sympy.Add(*[c * x**k for k, c in enumerate(num)])
        if numerator == 0:
            return sympy.S.Zero
        return numerator / sympy.Add(*[c * x**k for k, c in enumerate(den)])

    def as_piecewise(self, symbol: sympy.Symbol | None = None) -> sympy.Expr:
        """A SymPy ``Piecewise`` in ``symbol``, shaped as
        :meth:`BasisFunction.as_piecewise`: one piece per nonempty span of the
        support (half-open, the last span closed), ``(0, True)`` last."""
        x = variable(symbol)
        last = len(self.pieces) - 1
        return interval_piecewise(
            x, ((a, b, s == last, self.expression(s, x)) for s, ((a, b), _, _) in enumerate(self.pieces)), True
        )

    def __repr__(self) -> str:
        return f"R[{self.index},{self.degree}]"



def rational_basis_functions(knots: Sequence, degree: int, weights: Sequence) -> tuple[RationalBasisFunction, ...]:
    """R_{i,degree} for i = 0..n on ``knots`` with exact ``weights``.

    >>> R = rational_basis_functions([0, 0, 1, 1], 1, [1, 2])
    >>> R[1].expression(0)
    2*u/(u + 1)
    """
    ns = basis_functions(knots, degree)
    ws = _exact_weights(weights)
    if len(ws) != len(ns):
        raise WeightError(
            f"expected {len(ns)} weights (one per basis function N_{{i,{degree}}} on {len(ns) + degree + 1} knots), "
            f"got {len(ws)}"
        )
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


def _exact_weights(weights) -> list[sympy.Expr]:
    """The weights as exact positive SymPy numbers: SymPy numbers as they are
    (also irrational ones such as ``sqrt(2)``), anything else through
    :func:`to_fraction` (strings such as ``"1/3"``, never ``sympify``)."""
    ws = []
    for i, w in enumerate(as_sequence(weights, what="weights", error=WeightError)):
        if isinstance(w, sympy.Expr):
            if not w.is_number or not w.is_real:
                raise WeightError(f"weight w_{i} must be an exact real number, got {w}")
            value = w
        else:
            try:
                value = to_sympy(to_fraction(w, what=f"weight w_{i}"))
            except ValueError as error:
                raise WeightError(str(error)) from None
        if compare(value, 0) <= 0:
            raise WeightError(f"weights must be positive, got w_{i} = {w}")
        ws.append(value)
    return ws
