"""The JSON contract of ``symnurbs interpolate … --format json`` (DESIGN.md).

    num = {"exact": "<string sympy.sympify parses to the exact value>" | null,
           "decimal": "<correctly rounded to `digits` significant digits>"}

``exact`` is null only where the value was computed as a certified decimal.
A certified value that cannot be separated from zero carries ``abs_bound``
instead of digits (see :func:`number`).
"""

from __future__ import annotations

from ..construction.curve import Curve
from ..errors import CertificationError
from ..kernel.real import Real, decimal_of_fraction

__all__ = ["number", "curve_to_dict"]


def number(value, digits: int) -> dict:
    """One ``num`` object for a :class:`Real` or an exact SymPy number.

    A certified value that cannot be separated from zero (for instance a
    coordinate that vanishes by symmetry on an irrational path) is written as
    ``{"exact": null, "decimal": "0", "abs_bound": "<proven bound on |x|>"}``.
    """
    real = value if isinstance(value, Real) else Real.from_expr(value)
    try:
        decimal = real.decimal(digits)
    except CertificationError as error:
        if not hasattr(error, "bound"):
            raise
        return {"exact": None, "decimal": "0", "abs_bound": decimal_of_fraction(error.bound, 3)}
    exact = real.exact_text()
    if exact is None and decimal == "0":
        exact = "0"  # a certified "0" comes only from a proven zero (a point interval)
    return {"exact": exact, "decimal": decimal}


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
