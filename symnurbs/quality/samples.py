"""Float samples of a curve for figures: points, the speed and the curvature comb.

Figures only: the samples are floats converted from the numeric form of
:mod:`symnurbs.quality.numeric_form`, never used for a metric.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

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


def curve_samples(curve, per_span: int = 40) -> tuple[Sample, ...]:
    """Evenly spaced samples of every span, in floats: for figures only, never for
    metrics (the local span polynomials are rounded to floats once)."""
    out = []
    pieces = numeric(curve).pieces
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
                    kappa = (c1[0] * c2[1] - c1[1] * c2[0]) / speed**3
            out.append(Sample(a + width * t, tuple(c0), normal, kappa))
    return tuple(out)
