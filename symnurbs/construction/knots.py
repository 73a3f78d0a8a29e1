"""Clamped knot vectors U = (u_i), i = 0..m, m = n+p+1 (thesis Def. 2, 7–9).

The first p+1 knots are 0 and the last p+1 are 1, so the curve passes through
P_0 = Q_0 and P_n = Q_n.  Uniform knots are rational, averaging knots are as
rational as the parameters, centroid knots are sums of square roots.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Literal, Sequence

from ..errors import DegenerateDataError, KnotVectorError, MethodError, ParameterError
from ..kernel.arithmetic import EXACT, Arithmetic
from ..kernel.real import fraction_text, to_fraction
from .points import Point, as_points, as_sequence, check_degree, squared_distance

__all__ = ["KnotMethod", "KNOT_METHODS", "knot_vector", "centroids", "check_knots"]

KnotMethod = Literal["uniform", "average", "centroid"]
KNOT_METHODS: tuple[str, ...] = ("uniform", "average", "centroid")


def knot_vector(
    points: Sequence[Point],
    degree: int,
    method: KnotMethod = "uniform",
    *,
    parameters: Sequence | None = None,
    arithmetic: Arithmetic = EXACT,
) -> tuple:
    """The clamped knot vector for ``points`` and ``degree`` by ``method``.

    - ``"uniform"``: u_i = (i-p)/(m-2p) inside (Def. 7, eq. (6));
    - ``"average"``: u_i = (1/p) Σ_{j=i-p}^{i-1} h_j inside (Def. 8, eq. (7));
      needs ``parameters``;
    - ``"centroid"``: u_i = (1/L) Σ_{j=1}^{i-p} l_j inside (Def. 9, eq. (8)–(9)),
      l_j = |T_{j-1} T_j| the distances of consecutive centroids of p+2
      consecutive points, L their sum.

    >>> knot_vector([(i, i * i) for i in range(5)], 2)
    (0, 0, 0, 1/3, 2/3, 1, 1, 1)
    """
    points = as_points(points)
    p = check_degree(degree, len(points))
    n = len(points) - 1
    zero, one = arithmetic.constant(Fraction(0)), arithmetic.constant(Fraction(1))
    if method == "uniform":
        inner = [arithmetic.constant(Fraction(i, n - p + 1)) for i in range(1, n - p + 1)]
    elif method == "average":
        if parameters is None:
            raise MethodError("averaging knots need the parameter vector")
        hs = as_sequence(parameters, what="parameters", error=ParameterError)
        if len(hs) != n + 1:
            raise ParameterError(f"averaging knots need {n + 1} parameter values (one per point), got {len(hs)}")
        inner = [sum(hs[i - p:i][1:], hs[i - p]) / p for i in range(p + 1, n + 1)]
    elif method == "centroid":
        inner = _centroid_knots(points, p, arithmetic)
    else:
        raise MethodError(
            f"unknown knot vector {method!r}; expected one of {', '.join(KNOT_METHODS)}"
        )
    return (zero,) * (p + 1) + tuple(inner) + (one,) * (p + 1)


def centroids(points: Sequence[Point], degree: int) -> tuple[Point, ...]:
    """T_0 = Q_0, T_i = (1/(p+2)) Σ_{j=i-1}^{i+p} Q_j for i = 1..n-p, T_{n-p+1} = Q_n
    (Def. 9, eq. (8))."""
    n, p = len(points) - 1, degree
    inner = []
    for i in range(1, n - p + 1):
        group = points[i - 1:i + p + 1]
        inner.append(tuple(sum(c, Fraction(0)) / (p + 2) for c in zip(*group)))
    return (points[0],) + tuple(inner) + (points[n],)


def _centroid_knots(points: Sequence[Point], p: int, arithmetic: Arithmetic) -> list:
    ts = centroids(points, p)
    squared = [squared_distance(ts[j - 1], ts[j]) for j in range(1, len(ts))]
    if all(d2 == 0 for d2 in squared):
        raise DegenerateDataError(
            "centroid knots are undefined: all centroids T_i coincide, so L = 0"
        )
    lengths = [arithmetic.sqrt(d2) for d2 in squared]
    partial, inner = lengths[0], []
    total = sum(lengths[1:], lengths[0])
    for j in range(1, len(lengths)):
        inner.append(partial / total)
        partial = partial + lengths[j]
    return inner


def check_knots(values: Sequence, count: int, degree: int) -> tuple[Fraction, ...]:
    """Validate an explicit knot vector: ``count`` = n+p+2 exact numbers,
    non-decreasing, clamped on [0, 1] (p+1 zeros, p+1 ones), and no interior knot
    of multiplicity above p."""
    values = as_sequence(values, what="knots", error=KnotVectorError, methods=KNOT_METHODS)
    try:
        us = tuple(to_fraction(v, what="knot") for v in values)
    except ValueError as error:
        raise KnotVectorError(str(error)) from None
    p = degree
    if len(us) != count:
        raise KnotVectorError(
            f"expected {count} knots (n+p+2 for {count - p - 1} points and degree {p}), got {len(us)}"
        )
    for i in range(1, len(us)):
        if us[i] < us[i - 1]:
            raise KnotVectorError(f"knots must not decrease: u_{i - 1} = {fraction_text(us[i - 1])} > u_{i} = {fraction_text(us[i])}")
    if any(u != 0 for u in us[:p + 1]) or any(u != 1 for u in us[-p - 1:]):
        raise KnotVectorError(
            f"knots must be clamped on [0, 1]: the first {p + 1} equal to 0 and the last "
            f"{p + 1} equal to 1, got {[fraction_text(u) for u in us]}"
        )
    for u in set(us[p + 1:-p - 1]):
        if u in (0, 1):
            raise KnotVectorError(f"interior knot {u} repeats an end knot")
        if us.count(u) > p:
            raise KnotVectorError(
                f"interior knot {u} has multiplicity {us.count(u)}, more than the degree {p}"
            )
    return us
