"""The exporters read H, U and w from ``curve.parameter_values``, ``knot_values``
and ``weight_values`` (issue 20): the same doubles as the exact SymPy vectors
give, rounded by mpmath independently of symnurbs's own rounding."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest
import sympy

import symnurbs
from symnurbs.io.export import numbers

POINTS = [(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(12)]


def _double(x: sympy.Expr) -> float:
    """The double nearest to an exact SymPy number, by mpmath at 200 bits (a
    double is correctly rounded from there on these values: none is near a tie)."""
    with mpmath.workprec(200):
        return float(mpmath.mpf(sympy.N(x, 60)))


@pytest.mark.parametrize("param, knots, weights", [("chord", "average", "centroid"), ("centripetal", "centroid", "unit"),
                                                    ("uniform", "uniform", "centroid"), ("chord", "average", "unit")])
def test_export_numbers_are_the_exact_vectors_doubles(param, knots, weights):
    curve = symnurbs.interpolate(POINTS, 3, param, knots, weights)
    assert numbers.knots(curve) == [_double(u) for u in curve.knots]
    assert numbers.weights(curve) == [_double(w) for w in curve.weights]
    assert numbers.bounds(curve) == (_double(curve.knots[0]), _double(curve.knots[-1])) == (0.0, 1.0)
    assert numbers.is_weighted(curve) == any(w != 1 for w in curve.weights) == (weights == "centroid")
