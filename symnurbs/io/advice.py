"""Warnings about a construction that the numbers alone would not tell: control
points far larger than the data (an ill-conditioned system (5)), and exact
strings too long to be useful.  ``symnurbs interpolate`` prints them on
standard error and lists them in JSON (``"warnings"``).

The size test is exact: the control points' distance from the centre of the
data's bounding box, from enclosures at the precision the decimals start with
(so the enclosures are the ones the output needs anyway), against the largest
extent of that box.  With the thesis's uniform knots the parameters drift
away from the knots' averages (the Greville abscissae) along a long curve, even
uniform ones, and the control points grow exponentially with the number of
points (points (i, (7i² mod 13)/3): 2.5·10⁵ times the data's size at 100 points,
6·10¹¹ at 200, 10³⁵ at 500); averaging knots follow the parameters and keep
them near the data.
"""

from __future__ import annotations

from fractions import Fraction

from ..construction.curve import Curve
from ..kernel.decimal_text import decimal_of_fraction
from ..kernel.interval import at_rising_precision
from ..kernel.real import DeferredReal, fraction_of, precisions

__all__ = ["LARGE_FACTOR", "construction_warnings", "size_ratio"]

#: Control points this many times the data's size (or more) get a warning.
LARGE_FACTOR = 10**6

#: Points from which a JSON document with the exact strings of deferred values
#: (rational H and U, fourth-root weights) gets a warning: each string has Θ(n)
#: terms of Θ(n) digits (5 MB in all at 50 points, 3.7 GB at 400).
LONG_EXACT_POINTS = 150


def size_ratio(curve: Curve, digits: int = 15) -> tuple[Fraction, Fraction, Fraction] | None:
    """(largest |P_i,d − c_d|, the data's size, their ratio), with c the centre of the
    data's bounding box and the size its largest extent; upper bounds, proven.
    None where the data have no extent (all points equal is an error before)."""
    columns = [[fraction_of(c) for c in column] for column in zip(*curve.points)]
    lows, highs = [min(c) for c in columns], [max(c) for c in columns]
    size = max(h - lo for h, lo in zip(highs, lows))
    if not size:
        return None
    centre = [(h + lo) / 2 for h, lo in zip(highs, lows)]
    largest = Fraction(0)  # (a bound from a precision that ran out still bounds)

    def bound(prec: int) -> Fraction:
        nonlocal largest
        for point in curve.control_points:
            for c, m in zip(point, centre):
                if not isinstance(c, DeferredReal) and c.is_rational:  # (a deferred one would build)
                    largest = max(largest, abs(c.fraction - m))
                    continue
                box = c.enclosure(prec)
                largest = max(largest, abs(box.lo - m), abs(box.hi - m))
        return largest

    if at_rising_precision(bound, precisions=precisions(digits)) is None:
        return None
    return largest, size, largest / size


def construction_warnings(curve: Curve, digits: int = 15, *, exact_strings: bool = False) -> list[str]:
    """The warnings for one construction (none on the thesis's data).
    ``exact_strings``: the output will write the exact strings of irrational values."""
    out = []
    ratio = size_ratio(curve, digits)
    if ratio is not None and ratio[2] >= LARGE_FACTOR:
        largest, size, factor = ratio
        out.append(
            f"the control points reach {decimal_of_fraction(largest, 3)} from the centre of the data, "
            f"{decimal_of_fraction(factor, 2)} times the data's size {_size_text(size)}: "
            f"the system (5) is ill-conditioned{_cause(curve)}"
        )
    if exact_strings and len(curve.points) >= LONG_EXACT_POINTS and _deferred(curve):
        out.append(
            f"the exact strings of this curve's irrational values grow as n³ (each control point and coefficient "
            f"is a sum over all {len(curve.points)} fourth-root weights: about 5 MB in all at 50 points, 3.7 GB at "
            "400); --irrational decimal writes them as certified decimals only"
        )
    return out


def _size_text(size: Fraction) -> str:
    """The data's size in a sentence: an integer as it is, else 3 digits."""
    if size.denominator == 1 and size < 10**6:
        return str(size.numerator)
    return decimal_of_fraction(size, 3)


def _cause(curve: Curve) -> str:
    if curve.knot_vector == "uniform":
        return ("; cause: the uniform knots do not follow the parameters (uniform knots on uneven parameters: "
                "the knots' averages drift away from the h_i along the curve); --knots average (each knot the "
                "average of p parameters) keeps the control points near the data")
    if curve.knot_vector == "centroid":
        return ("; cause: centroid knots ignore the parameters; --knots average (each knot the average of p "
                "parameters) keeps the control points near the data")
    return ""


def _deferred(curve: Curve) -> bool:
    """Whether the control points are deferred exact values (fourth-root sums not built yet)."""
    return any(isinstance(c, DeferredReal) and not c.is_built for p in curve.control_points for c in p)
