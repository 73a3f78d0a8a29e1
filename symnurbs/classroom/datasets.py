"""Data points chosen so that a student can compute a construction by hand.

The methods of chapter 2 bring roots into the numbers: chord-length parameters
(Def. 11) add distances |Q_i Q_(i-1)|, centripetal ones (Def. 12) their square
roots, centroid weights (Def. 13) are w_i = |Q_i T|^(1/2).  The data here are
*constructed* so that these roots come out whole:

* chord-length: every step Q_i - Q_(i-1) is a Pythagorean vector (3, 4), (5, 12),
  (6, 8), (8, 15), ... or an axis step, so each chord is an integer;
* centripetal: every chord is a perfect square (axis steps of 1, 4, 9 and the
  vectors (7, 24), (15, 20) of length 25), so each square root is an integer;
* centroid weights: the points are T + v_i with Σ v_i = 0 and |v_i| a perfect
  square (1, 4, 9, 16, 25), so T is the integer point T and each w_i = sqrt|v_i|
  is an integer.

:func:`hand_points` draws such points from a seeded :class:`random.Random`, by
rejection: a candidate that fails a condition is thrown away, never adjusted.
Every point is an integer point, so the data are exact.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction

from ..errors import ClassroomError, SymnurbsError

__all__ = ["PYTHAGOREAN", "SQUARE_CHORDS", "SQUARE_RADII", "hand_points", "is_square", "integer_length"]


def _signed(vectors):
    """Every sign and the swap of each (a, b), without repeats, sorted."""
    out = set()
    for a, b in vectors:
        for x, y in ((a, b), (b, a)):
            for sx in (1, -1):
                for sy in (1, -1):
                    out.add((sx * x, sy * y))
    return tuple(sorted(out))


#: Lattice steps with an integer length (axis steps 1..5 and Pythagorean triples).
PYTHAGOREAN = _signed([(k, 0) for k in range(1, 6)] + [(3, 4), (6, 8), (5, 12), (8, 6), (8, 15)])
#: Lattice steps whose length is a perfect square (1, 4, 9, 25).
SQUARE_CHORDS = _signed([(1, 0), (4, 0), (9, 0), (7, 24), (15, 20)])
#: Offsets from the centroid whose length is a perfect square: weights 1, 2, 3, 4, 5.
SQUARE_RADII = _signed([(1, 0), (4, 0), (9, 0), (16, 0), (7, 24), (15, 20), (25, 0)])
#: Further offsets of perfect-square length (36, 49, 64, 81 on the axes; 100) for data
#: that must also have whole chords: weights up to 10.
_MORE_RADII = SQUARE_RADII + _signed([(36, 0), (49, 0), (64, 0), (81, 0), (100, 0), (28, 96), (60, 80)])
#: Small steps for the uniform parametrization (no root is taken).
_SMALL = tuple((a, b) for a in range(-3, 4) for b in range(-3, 4) if (a, b) != (0, 0))


def is_square(n: int) -> bool:
    return n >= 0 and math.isqrt(n) ** 2 == n


def integer_length(v) -> int | None:
    """|v| when it is an integer (v an integer vector), else ``None``."""
    squared = sum(int(c) * int(c) for c in v)
    return math.isqrt(squared) if is_square(squared) else None


def _steps_of(parametrization: str):
    return {"uniform": _SMALL, "chord": PYTHAGOREAN, "centripetal": SQUARE_CHORDS}[parametrization]


def _chords_ok(points, parametrization: str) -> bool:
    for a, b in zip(points, points[1:]):
        d = (b[0] - a[0], b[1] - a[1])
        if d == (0, 0):
            return False
        if parametrization == "uniform":
            continue
        length = integer_length(d)
        if length is None or (parametrization == "centripetal" and not is_square(length)):
            return False
    return True


def _turning(points) -> bool:
    """No three consecutive points on a line (a curve worth drawing), no point twice."""
    if len(set(points)) != len(points):
        return False
    for a, b, c in zip(points, points[1:], points[2:]):
        if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) == 0:
            return False
    return True


def _drawable(points) -> bool:
    """A shape worth drawing and computing: the bounding box no flatter than 1:4, and
    no two points closer than an eighth of its larger side."""
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    wide, high = max(xs) - min(xs), max(ys) - min(ys)
    big = max(wide, high)
    if big == 0 or 4 * min(wide, high) < big:
        return False
    return all(64 * ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) >= big * big
               for j, a in enumerate(points) for b in points[j + 1:])


def _walk(rng: random.Random, count: int, parametrization: str):
    """A walk whose steps have the chords the parametrization needs, heading
    mostly one way (so that the curve does not fold back on itself)."""
    steps = [s for s in _steps_of(parametrization) if s[0] > 0 or (s[0] == 0 and s[1] != 0)]
    start = (rng.randint(0, 3), rng.randint(0, 3))
    points = [start]
    for _ in range(count - 1):
        dx, dy = rng.choice(steps)
        points.append((points[-1][0] + dx, points[-1][1] + dy))
    return points


def _around_centroid(rng: random.Random, count: int):
    """Offsets v_i from T of perfect-square length with Σ v_i = 0, in the order of
    their angle (the points then go round T as the thesis's do), T a small integer
    point; ``None`` when this draw does not close."""
    radii = [v for v in SQUARE_RADII if abs(v[0]) + abs(v[1]) <= 25]
    chosen = [rng.choice(radii) for _ in range(count - 1)]
    last = (-sum(v[0] for v in chosen), -sum(v[1] for v in chosen))
    if last not in SQUARE_RADII:
        return None
    offsets = sorted(chosen + [last], key=lambda v: math.atan2(v[1], v[0]))
    turn = rng.randrange(count)
    offsets = offsets[turn:] + offsets[:turn]
    t = (rng.randint(0, 5), rng.randint(0, 5))
    return [(t[0] + v[0], t[1] + v[1]) for v in offsets]


def _closed_path(rng: random.Random, count: int, parametrization: str, budget: int = 30000):
    """Offsets v_0..v_(count-1) from SQUARE_RADII with Σ v_i = 0 whose consecutive
    differences have the chords ``parametrization`` needs: a depth-first search in
    a random order (``None`` when the budget of visited paths runs out)."""
    radii = list(_MORE_RADII)
    rng.shuffle(radii)
    good = {(a, b) for a in radii for b in radii if a != b and _chords_ok([a, b], parametrization)}
    seen = 0

    def extend(path, total):
        nonlocal seen
        seen += 1
        if seen > budget:
            return None
        if len(path) == count - 1:
            last = (-total[0], -total[1])
            if last in _MORE_RADII and (path[-1], last) in good and last not in path:
                return path + [last]
            return None
        for v in radii:
            if v not in path and (path[-1], v) in good:
                found = extend(path + [v], (total[0] + v[0], total[1] + v[1]))
                if found:
                    return found
        return None

    for first in radii[:8]:
        found = extend([first], first)
        if found and _turning(found):
            return found
    return None


def hand_points(rng: random.Random, count: int, parametrization: str, weights: str,
                tries: int = 2000) -> tuple[tuple[Fraction, Fraction], ...]:
    """``count`` integer points in the plane whose chords (for ``chord``), square
    roots of chords (``centripetal``) and centroid weights (``weights ==
    "centroid"``) are integers, drawn from ``rng``.

    >>> pts = hand_points(random.Random(1), 4, "chord", "unit")
    >>> all(integer_length((b[0] - a[0], b[1] - a[1])) for a, b in zip(pts, pts[1:]))
    True
    """
    if parametrization not in ("uniform", "chord", "centripetal"):
        raise SymnurbsError(f"no hand-friendly data for the parametrization {parametrization!r}")
    searches = 0
    for _ in range(tries):
        if weights == "centroid" and parametrization != "uniform":
            searches += 1
            if searches > 12:  # each search is exhaustive up to its budget: more rarely help
                break
            offsets = _closed_path(rng, count, parametrization)
            if offsets is None:
                continue
            t = (rng.randint(0, 5), rng.randint(0, 5))
            points = [(t[0] + v[0], t[1] + v[1]) for v in offsets]
        elif weights == "centroid":
            points = _around_centroid(rng, count)
            if points is None:
                continue
        else:
            points = _walk(rng, count, parametrization)
        if _turning(points) and _chords_ok(points, parametrization) and _drawable(points):
            return tuple((Fraction(x), Fraction(y)) for x, y in points)
    if weights == "centroid" and parametrization != "uniform":
        raise ClassroomError(
            f"found no {count} integer points around an integer centroid at perfect-square distances (whole "
            f"weights) whose consecutive chords are {'perfect squares' if parametrization == 'centripetal' else 'whole'} "
            f"({parametrization} parameters) within the search's budget; such point sets are rare (none found for "
            f"odd counts with chords, none for centripetal): use --weights unit, or 4 or 6 points")
    raise ClassroomError(
        f"found no {count} integer points with whole {parametrization} chords in {tries} draws; "
        "try another --seed or fewer points")
