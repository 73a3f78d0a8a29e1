"""When do centroid knots (thesis Def. 9) break the Schoenberg–Whitney condition?

Centroid knots depend on the points only, never on the parameter vector H, so the
condition u_i < h_i < u_{i+p+1} of the collocation system (5) can fail.  This
script counts failures, by parametrization and degree, on two families of data:

1. a zigzag whose k-th chord is stretched by a factor r (all other chords equal);
2. random point sets (integer coordinates in [0, 20]^2, a fixed seed), with the
   uniform and averaging knot vectors of Def. 7 and 8 for comparison.

A failure is symnurbs.interpolate raising SingularSystemError (decided exactly).
Run:  .venv/bin/python docs/scripts/schoenberg_whitney.py   (about a minute on one core)
"""

from __future__ import annotations

import random
from fractions import Fraction

import symnurbs
from symnurbs.errors import DegenerateDataError, SingularSystemError

PARAMETRIZATIONS = ("uniform", "chord", "centripetal")


def singular(points, degree, parametrization, knots="centroid") -> bool | None:
    try:
        symnurbs.interpolate(points, degree, parametrization=parametrization, knots=knots, weights="unit")
    except SingularSystemError:
        return True
    except DegenerateDataError:
        return None
    return False


def stretched_zigzag(count: int, chord: int, factor: Fraction):
    """Points 0..count-1 on a zigzag of unit steps; chord ``chord`` is ``factor`` long."""
    points, x = [], Fraction(0)
    for i in range(count):
        points.append((x, Fraction(i % 2)))
        x += factor if i == chord else 1
    return points


def family_table():
    print("1. Zigzag of 8 points, one chord stretched by r (first, middle or last chord)")
    print()
    factors = [1, 2, 4, 8, 16, 32]
    print("| degree | stretched chord | parametrization | " + " | ".join(f"r = {r}" for r in factors) + " |")
    print("|---|---|---|" + "---|" * len(factors))
    for degree in (2, 3):
        for chord, where in ((0, "first"), (3, "middle"), (6, "last")):
            for name in PARAMETRIZATIONS:
                cells = []
                for r in factors:
                    result = singular(stretched_zigzag(8, chord, Fraction(r)), degree, name)
                    cells.append("singular" if result else ("ok" if result is False else "undefined"))
                print(f"| {degree} | {where} | {name} | " + " | ".join(cells) + " |")
    print()


def random_table(samples: int = 150, seed: int = 2015):
    print(f"2. Random data: {samples} sets of 8 points with integer coordinates in [0, 20]^2 (seed {seed})")
    print()
    rng = random.Random(seed)
    sets = []
    while len(sets) < samples:
        pts = [(rng.randint(0, 20), rng.randint(0, 20)) for _ in range(8)]
        if all(a != b for a, b in zip(pts, pts[1:])):
            sets.append(pts)
    print("Singular systems (of the sets where the knots are defined), by knot vector:")
    print()
    print("| degree | parametrization | centroid knots | uniform knots | averaging knots |")
    print("|---|---|---|---|---|")
    for degree in (2, 3):
        for name in PARAMETRIZATIONS:
            cells = []
            for knots in ("centroid", "uniform", "average"):
                results = [singular(pts, degree, name, knots) for pts in sets]
                counted = [r for r in results if r is not None]
                cells.append(f"{sum(counted)} of {len(counted)}")
            print(f"| {degree} | {name} | " + " | ".join(cells) + " |")
    print()


if __name__ == "__main__":
    family_table()
    random_table()
