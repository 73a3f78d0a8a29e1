"""Parameter vectors H = (h_i), i = 0..n (thesis Def. 1 and Def. 10–12).

The curve passes through Q_i at u = h_i.  Uniform parameters are rational;
chord-length and centripetal ones are sums of square (fourth) roots.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Literal, Sequence

from ..errors import DegenerateDataError, InputError, MethodError, ParameterError
from ..kernel.arithmetic import EXACT, Arithmetic
from ..kernel.real import fraction_text, to_fraction
from .points import Point, as_points, as_sequence, squared_distance

__all__ = ["Parametrization", "PARAMETRIZATIONS", "parameter_vector", "check_parameters"]

Parametrization = Literal["uniform", "chord", "centripetal"]
PARAMETRIZATIONS: tuple[str, ...] = ("uniform", "chord", "centripetal")


def parameter_vector(
    points: Sequence[Point],
    method: Parametrization = "uniform",
    *,
    arithmetic: Arithmetic = EXACT,
) -> tuple:
    """The parameter vector H of ``points`` by ``method``.

    - ``"uniform"``: h_i = i/n (Def. 10, eq. (10));
    - ``"chord"``: h_i = Σ_{j<=i} |Q_{j-1}Q_j| / Σ_j |Q_{j-1}Q_j| (Def. 11, eq. (11));
    - ``"centripetal"``: the same with square roots of the chord lengths
      (Def. 12, eq. (12)).

    Values are exact SymPy numbers unless another ``arithmetic`` is given.

    >>> parameter_vector([(0, 0), (3, 4), (3, 5)], "chord")
    (0, 5/6, 1)
    """
    points = as_points(points)
    if len(points) < 2:
        raise InputError(f"a parameter vector needs at least 2 points, got {len(points)}")
    n = len(points) - 1
    if method == "uniform":
        return tuple(arithmetic.constant(Fraction(i, n)) for i in range(n + 1))
    if method not in PARAMETRIZATIONS:
        raise MethodError(
            f"unknown parametrization {method!r}; expected one of {', '.join(PARAMETRIZATIONS)}"
        )
    squared = [squared_distance(points[j - 1], points[j]) for j in range(1, n + 1)]
    _check_chords(points, squared)
    root = arithmetic.sqrt if method == "chord" else arithmetic.root4
    lengths = [root(d2) for d2 in squared]
    partial = [arithmetic.constant(Fraction(0))]
    for length in lengths:
        partial.append(partial[-1] + length)
    total = partial[-1]
    one = arithmetic.constant(Fraction(1))
    return (partial[0],) + tuple(s / total for s in partial[1:-1]) + (one,)


def _check_chords(points: Sequence[Point], squared: Sequence[Fraction]) -> None:
    if all(d2 == 0 for d2 in squared):
        raise DegenerateDataError(f"all {len(points)} points are equal to {_show(points[0])}")
    for j, d2 in enumerate(squared, start=1):
        if d2 == 0:
            raise DegenerateDataError(
                f"zero chord: Q_{j - 1} and Q_{j} are the same point {_show(points[j])}; "
                "chord-length and centripetal parameters need distinct consecutive points"
            )


def check_parameters(values: Sequence, count: int) -> tuple[Fraction, ...]:
    """Validate an explicit parameter vector: ``count`` exact numbers, strictly
    increasing from h_0 = 0 to h_n = 1."""
    values = as_sequence(values, what="parametrization", error=ParameterError, methods=PARAMETRIZATIONS)
    try:
        hs = tuple(to_fraction(v, what="parameter") for v in values)
    except ValueError as error:
        raise ParameterError(str(error)) from None
    if len(hs) != count:
        raise ParameterError(f"expected {count} parameter values (one per point), got {len(hs)}")
    if hs[0] != 0 or hs[-1] != 1:
        raise ParameterError(
            f"parameters must run from h_0 = 0 to h_n = 1, got h_0 = {fraction_text(hs[0])} "
            f"and h_n = {fraction_text(hs[-1])}"
        )
    for i in range(1, count):
        if hs[i] <= hs[i - 1]:
            raise ParameterError(
                f"parameters must increase strictly: h_{i - 1} = {fraction_text(hs[i - 1])} "
                f">= h_{i} = {fraction_text(hs[i])}"
            )
    return hs


def _show(point: Point) -> str:
    return "[" + ", ".join(fraction_text(c) for c in point) + "]"
