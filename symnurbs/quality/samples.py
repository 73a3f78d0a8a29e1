"""Float samples of a curve for figures: points, the speed and the curvature comb.

Figures only: the samples are floats converted from the numeric form of
:mod:`symnurbs.quality.numeric_form`, never used for a metric.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from ..errors import InputError
from ..kernel.real import to_fraction
from .numeric_form import float_jet, numeric

__all__ = ["Sample", "curve_samples"]



@dataclass(frozen=True)
class Sample:
    """A point of the curve as floats, for plotting only: u, C(u), unit normal
    (C' turned left by 90°, planar curves) and the signed curvature κ(u)."""

    u: float
    point: tuple[float, ...]
    normal: tuple[float, float] | None
    curvature: float | None


def curve_samples(curve, per_span: int = 40, unit=1, origin=None) -> tuple[Sample, ...]:
    """Evenly spaced samples of every span, in floats: for figures only, never for
    metrics (the local span polynomials are rounded to floats once).

    Points are C(u) − ``origin`` (an exact point, default 0: data 1e300 away from 0
    but 1 wide are drawn from a point near them) in units of ``unit`` (a positive
    exact number: 10**300 draws data of size 1e300 at size 1), the curvature in 1/unit.  The samples are taken on
    the unit-size numeric form and scaled once, by the float nearest the exact
    ratio of its length unit to ``unit`` and moved back to its origin, so that
    data of 1e300 or 1e-300 neither overflow nor underflow on the way (|C'|³ of
    the form is about 1)."""
    unit = to_fraction(unit, what="unit")
    if unit <= 0:
        raise InputError(f"unit must be a positive number, got {unit}")
    data = numeric(curve)
    factor = float(Fraction(2) ** data.scale / unit)  # exact ratio, rounded once
    origin = [to_fraction(o, what="origin") for o in origin] if origin is not None else [Fraction(0)] * len(data.origin)
    shift = [float((o - p) / unit) for o, p in zip(data.origin, origin)]
    out = []
    pieces = data.pieces
    for s, piece in enumerate(pieces):
        nums = [[float(c) for c in n] for n in piece.numerators]
        den = [float(c) for c in piece.denominator]
        a, width = float(piece.a), float(piece.width)
        for k in range(per_span + (1 if s == len(pieces) - 1 else 0)):
            t = k / per_span
            c0, c1, c2 = float_jet(nums, den, t)  # κ and the normal do not depend on the parametrization
            normal = kappa = None
            if len(c0) == 2:
                speed = math.hypot(*c1)
                if speed:
                    normal = (-c1[1] / speed, c1[0] / speed)
                    kappa = (c1[0] * c2[1] - c1[1] * c2[0]) / speed**3 / factor
            out.append(Sample(a + width * t, tuple(x * factor + o for x, o in zip(c0, shift)), normal, kappa))
    return tuple(out)
