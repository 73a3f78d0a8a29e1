"""Data points Q_i: validation and exact conversion (docs/design.md, number policy)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from fractions import Fraction
from typing import Sequence

from ..errors import DegreeError, InputError
from ..kernel.real import to_fraction

__all__ = ["Point", "as_points", "check_degree", "as_sequence"]

Point = tuple[Fraction, ...]


def as_points(points: Sequence[Sequence]) -> tuple[Point, ...]:
    """The data points as tuples of exact ``Fraction``s, checked: at least one
    point, every point of one dimension >= 2, every coordinate a finite number."""
    if isinstance(points, (str, bytes)):
        raise InputError(f"points must be a sequence of points, got the string {points!r}")
    try:
        rows = list(points)
    except TypeError:
        raise InputError(f"points must be a sequence of points, got {points!r}") from None
    if not rows:
        raise InputError("no data points were given")
    result = []
    dimension = None
    for i, row in enumerate(rows):
        if isinstance(row, (str, bytes)) or not hasattr(row, "__len__"):
            raise InputError(f"point Q_{i} must be a sequence of coordinates, got {row!r}")
        if dimension is None:
            dimension = len(row)
            if dimension < 2:
                raise InputError(
                    f"points must have at least 2 coordinates, Q_0 has {dimension}: {list(row)!r}"
                )
        elif len(row) != dimension:
            raise InputError(
                f"ragged data: Q_{i} has {len(row)} coordinate{'' if len(row) == 1 else 's'}, "
                f"Q_0 has {dimension}: {list(row)!r}"
            )
        result.append(
            tuple(to_fraction(c, what=f"coordinate {j} of Q_{i}") for j, c in enumerate(row))
        )
    return tuple(result)


def check_degree(degree, count: int) -> int:
    """``degree`` checked as an interpolation degree for ``count`` points: an
    integer (not a bool) p >= 1 with p+1 <= count.  The message of a too-high
    degree says which degrees would work."""
    if isinstance(degree, bool):
        raise DegreeError(f"degree must be an integer, got the boolean {degree!r}")
    if not isinstance(degree, int):
        raise DegreeError(f"degree must be an integer, got {degree!r} of type {type(degree).__name__}")
    if degree < 1:
        raise DegreeError(f"degree must be at least 1, got {degree}")
    if count < degree + 1:
        raise DegreeError(f"degree {degree} needs at least {degree + 1} points (p+1), got {count}; {_degrees_for(count)}")
    return degree


def _degrees_for(count: int) -> str:
    if count < 2:
        return "an interpolating curve needs at least 2 points (and degree 1)"
    if count == 2:
        return "with 2 points use degree 1"
    if count == 3:
        return "with 3 points use degree 1 or 2"
    return f"with {count} points use a degree from 1 to {count - 1}"


def as_sequence(values, *, what: str, error: type[ValueError], methods: Sequence[str] = ()) -> list:
    """``values`` as a list when it is a sequence of values (not a string, not a
    mapping); otherwise ``error`` naming ``what`` and the value."""
    expected = f"one of {', '.join(methods)} or a sequence of numbers" if methods else "a sequence of numbers"
    if isinstance(values, (str, bytes)):
        raise error(f"{what} must be {expected}, got the string {values!r}")
    if isinstance(values, Mapping) or not isinstance(values, Iterable):
        raise error(f"{what} must be {expected}, got {values!r} of type {type(values).__name__}")
    return list(values)


def squared_distance(a: Point, b: Point) -> Fraction:
    return sum(((x - y) ** 2 for x, y in zip(a, b)), Fraction(0))
