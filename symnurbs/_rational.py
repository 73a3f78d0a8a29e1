"""The construction on a fully rational path: rational parameters, knots and
weights (uniform or averaging knots on uniform parameters, unit or rational
weights), where every number of the thesis's section 3.5–3.6 is rational.

The numbers are the same as :func:`symnurbs.interpolation.construct` gives; only
the arithmetic differs.  The exact solution of the banded system (5) has
Θ(n)-bit entries (the denominators grow with det N), and with ``Fraction`` values
every addition of two of them costs greatest common divisors of that size.  So
the work runs in SymPy's ground-type rationals (:mod:`symnurbs._qq`), and the
coordinate functions Σ N_{i,p}(u)·w_i·P_i (eq. (20)–(21)) are formed over one
common denominator per coordinate, with a single normalisation per coefficient.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Sequence

from . import _poly
from ._qq import MPQ, fraction, mpq
from .basis import span_polynomials
from .interpolation import Construction, Row, collocation, solve_banded

__all__ = ["rational_construction"]


def _over_common_denominator(values: Sequence) -> tuple[int, list[int]]:
    """(D, [y_i]) with values[i] = y_i / D, D the lcm of the denominators."""
    denominators = [int(v.denominator) for v in values]
    common = math.lcm(*denominators)
    return common, [int(v.numerator) * (common // d) for v, d in zip(values, denominators)]


def rational_construction(
    hs: Sequence[Fraction], us: Sequence[Fraction], ws: Sequence[Fraction],
    points: Sequence[Sequence[Fraction]], degree: int, rows: Sequence[Row], spans: Sequence[int],
) -> Construction:
    """:func:`~symnurbs.interpolation.construct` for rational H, U and w; every
    number of the result is a ``Fraction``."""
    p = degree
    h, u, w = [mpq(x) for x in hs], [mpq(x) for x in us], [mpq(x) for x in ws]
    q = [tuple(mpq(c) for c in point) for point in points]
    band, at_h, rhs = collocation(h, u, w, q, p, rows)
    homogeneous = solve_banded(band, rhs)
    dimension = len(points[0])
    columns = [_over_common_denominator([x[d] for x in homogeneous]) for d in range(dimension)]
    zero = MPQ(0)
    pieces = []
    for j in spans:
        polys = span_polynomials(u, j, p)[p]
        local = range(j - p, j + 1)
        denominator = _poly.linear_combination(polys, [w[i] for i in local], zero)
        scale = math.lcm(*(int(c.denominator) for poly in polys for c in poly))
        integral = [[int(c.numerator) * (scale // int(c.denominator)) for c in poly] for poly in polys]
        numerators = []
        for common, ys in columns:
            numerators.append(tuple(
                fraction(MPQ(sum(poly[e] * ys[i] for poly, i in zip(integral, local)), scale * common))
                for e in range(p + 1)
            ))
        pieces.append((tuple(numerators), tuple(fraction(c) for c in denominator)))
    return Construction(
        tuple((lo, tuple(fraction(v) for v in values)) for lo, values in band),
        tuple(fraction(x) for x in at_h),
        tuple(tuple(fraction(x) for x in row) for row in homogeneous),
        tuple(pieces),
    )
