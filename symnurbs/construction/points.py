"""Data points Q_i: validation and exact conversion (DESIGN.md, number policy)."""

from __future__ import annotations

from fractions import Fraction
from typing import Sequence

from ..errors import InputError
from ..kernel.real import to_fraction

__all__ = ["Point", "as_points"]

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
                f"ragged data: Q_{i} has {len(row)} coordinates, Q_0 has {dimension}: {list(row)!r}"
            )
        result.append(
            tuple(to_fraction(c, what=f"coordinate {j} of Q_{i}") for j, c in enumerate(row))
        )
    return tuple(result)


def squared_distance(a: Point, b: Point) -> Fraction:
    return sum(((x - y) ** 2 for x, y in zip(a, b)), Fraction(0))
