"""Banded rational systems scaled to integers, for the exact banded solve of the
rational paths (:mod:`.banded_sweep`)."""

from __future__ import annotations

import math
from typing import Sequence

__all__ = ["integral_rows"]


def integral_rows(band: Sequence[tuple[int, Sequence]], rhs: Sequence[Sequence]) -> tuple[list, list]:
    """Scale each equation of a rational banded system (values with
    ``numerator``/``denominator``) to integers: row r of A and of B times the
    least common multiple of all denominators in that row.  The solution is
    unchanged."""
    rows, right = [], []
    for (lo, values), b in zip(band, rhs):
        scale = math.lcm(*(int(v.denominator) for v in values), *(int(x.denominator) for x in b))
        rows.append((lo, [int(v.numerator) * (scale // int(v.denominator)) for v in values]))
        right.append([int(x.numerator) * (scale // int(x.denominator)) for x in b])
    return rows, right
