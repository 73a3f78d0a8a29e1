"""Weights of the control points (thesis Def. 4 and Def. 13).

A weight is kept through its fourth power r_i = w_i^4, which is rational for all
supported methods: centroid weights w_i = sqrt(|Q_i T|) have r_i = |Q_i T|^2,
unit weights r_i = 1, explicit rational weights r_i = w_i^4.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Literal, Sequence

import sympy

from ..errors import DegenerateDataError, MethodError, WeightError
from ..kernel.real import to_fraction, to_sympy
from .points import Point, as_sequence, squared_distance

__all__ = ["Weighting", "WEIGHTINGS", "centroid", "weight_radicands", "check_weights"]

Weighting = Literal["centroid", "unit"]
WEIGHTINGS: tuple[str, ...] = ("centroid", "unit")


def centroid(points: Sequence[Point]) -> Point:
    """T = (1/(n+1)) Σ Q_i (eq. (13)).

    >>> centroid([(0, 0), (2, 0), (1, 3)])
    (Fraction(1, 1), Fraction(1, 1))
    """
    return tuple(sum(c, Fraction(0)) / len(points) for c in zip(*points))


def weight_radicands(points: Sequence[Point], method: Weighting | Sequence = "centroid") -> tuple[Fraction, ...]:
    """The fourth powers r_i = w_i^4 of the weights.

    - ``"centroid"``: w_i = sqrt(|Q_i T|) (Def. 13, eq. (14)), r_i = |Q_i T|^2;
    - ``"unit"``: w_i = 1;
    - a sequence of positive rational numbers: the weights themselves.
    """
    if isinstance(method, str):
        if method == "unit":
            return (Fraction(1),) * len(points)
        if method != "centroid":
            raise MethodError(
                f"unknown weighting {method!r}; expected one of {', '.join(WEIGHTINGS)} "
                "or a sequence of positive numbers"
            )
        t = centroid(points)
        radicands = tuple(squared_distance(q, t) for q in points)
        for i, r in enumerate(radicands):
            if r == 0:
                raise DegenerateDataError(
                    f"zero weight: Q_{i} = [{', '.join(map(str, points[i]))}] is the centroid T "
                    "of the data, so its centroid weight sqrt(|Q_i T|) is 0 and the system (5) is singular "
                    "(point-symmetric data with an odd number of points have their middle point there); "
                    "use --weights unit, or give positive weights explicitly (weights=[...] in the API)"
                )
        return radicands
    return tuple(w**4 for w in check_weights(method, len(points)))


def exact_weight(r: Fraction) -> sympy.Expr:
    """w = r^(1/4) as an exact SymPy number."""
    return sympy.Pow(to_sympy(r), sympy.Rational(1, 4))


def check_weights(values: Sequence, count: int) -> tuple[Fraction, ...]:
    """Validate explicit weights: ``count`` positive exact numbers."""
    values = as_sequence(values, what="weights", error=WeightError, methods=WEIGHTINGS)
    try:
        ws = tuple(to_fraction(v, what="weight") for v in values)
    except ValueError as error:
        raise WeightError(str(error)) from None
    if len(ws) != count:
        raise WeightError(f"expected {count} weights (one per point), got {len(ws)}")
    for i, w in enumerate(ws):
        if w <= 0:
            raise WeightError(f"weights must be positive, got w_{i} = {w}")
    return ws
