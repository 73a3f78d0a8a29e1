"""The JSON contract of ``symnurbs interpolate … --format json`` (DESIGN.md).

    num = {"exact": "<string sympy.sympify parses to the exact value>" | null,
           "decimal": "<correctly rounded to `digits` significant digits>"}

``exact`` is null only where the value was computed as a certified decimal.
A value proven zero is ``{"exact": "0", "decimal": "0"}`` on every path (the
certified path decides a value its enclosures cannot separate from zero
exactly); a value that cannot be certified is an error, never printed.
"""

from __future__ import annotations

from ..construction.curve import Curve
from ..kernel.real import Real

__all__ = ["number", "curve_to_dict"]


def number(value, digits: int) -> dict:
    """One ``num`` object for a :class:`Real` or an exact SymPy number.

    Raises :class:`~symnurbs.errors.CertificationError` for a value whose digits
    cannot be certified (the CLI reports it and exits with status 2).
    """
    real = value if isinstance(value, Real) else Real.from_expr(value)
    decimal = real.decimal(digits)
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
        "parameters": [num(h) for h in curve.parameter_values],
        "knots": [num(u) for u in curve.knot_values],
        "weights": [num(w) for w in curve.weight_values],
        "control_points": [[num(c) for c in p] for p in curve.control_points],
        "coordinates": [
            {
                "span": [num(a), num(b)],
                "numerators": [[num(c) for c in numerator] for numerator in piece.numerators],
                "denominator": [num(c) for c in piece.denominator],
            }
            for piece, (a, b) in zip(curve.coordinates(), curve.span_values)
        ],
    }
