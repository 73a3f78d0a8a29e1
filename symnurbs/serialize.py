"""The JSON contract of ``symnurbs interpolate … --format json`` (DESIGN.md).

    num = {"exact": "<string sympy.sympify parses to the exact value>" | null,
           "decimal": "<correctly rounded to `digits` significant digits>"}

``exact`` is null only where the value was computed as a certified decimal.
"""

from __future__ import annotations

import sympy

from .curve import Curve
from .numbers import Real

__all__ = ["number", "curve_to_dict"]


def number(value, digits: int) -> dict:
    """One ``num`` object for a :class:`Real` or an exact SymPy number."""
    real = value if isinstance(value, Real) else Real.from_expr(value)
    exact = real.exact
    return {"exact": None if exact is None else sympy.sstr(exact), "decimal": real.decimal(digits)}


def curve_to_dict(curve: Curve, digits: int = 15) -> dict:
    """The whole construction as the documented JSON object."""
    num = lambda v: number(v, digits)  # noqa: E731
    return {
        "degree": curve.degree,
        "dimension": curve.dimension,
        "parametrization": curve.parametrization,
        "knot_vector": curve.knot_vector,
        "weighting": curve.weighting,
        "points": [[num(c) for c in q] for q in curve.points],
        "parameters": [num(h) for h in curve.parameters],
        "knots": [num(u) for u in curve.knots],
        "weights": [num(w) for w in curve.weights],
        "control_points": [[num(c) for c in p] for p in curve.control_points],
        "coordinates": [
            {
                "span": [num(a), num(b)],
                "numerators": [[num(c) for c in numerator] for numerator in piece.numerators],
                "denominator": [num(c) for c in piece.denominator],
            }
            for piece, (a, b) in zip(curve.coordinates(), curve.spans)
        ],
    }
