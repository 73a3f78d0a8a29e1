"""Hypothesis strategies shared by the tests: exact rational data; and the seeded
generator of realistic data sets of tests/test_fuzz.py (:func:`fuzz_case`)."""

from fractions import Fraction

from hypothesis import strategies as st

# numerator/denominator drawn directly: st.fractions with bounds generates slowly
coordinates = st.builds(
    Fraction, st.integers(-240, 240), st.sampled_from([1, 2, 3, 4, 5, 6, 8, 10, 12])
)


@st.composite
def point_sets(draw, *, dimension=None, min_points=2, max_points=9, distinct_consecutive=True):
    """Rational points, with distinct consecutive points (zero chords are a data error)."""
    dim = draw(st.sampled_from([2, 3])) if dimension is None else dimension
    count = draw(st.integers(min_points, max_points))
    points = []
    while len(points) < count:
        q = tuple(draw(coordinates) for _ in range(dim))
        if distinct_consecutive and points and q == points[-1]:
            continue
        points.append(q)
    if all(q == points[0] for q in points):
        points[-1] = tuple(c + 1 for c in points[-1])
    return points


@st.composite
def curves_data(draw, *, max_degree=5):
    """(points, degree) with at least degree+1 points."""
    degree = draw(st.integers(1, max_degree))
    points = draw(point_sets(min_points=degree + 1, max_points=degree + 6))
    return points, degree


@st.composite
def clamped_knot_vectors(draw, *, max_degree=5, max_interior=8):
    """(knots, degree): clamped on [0, 1], rational interior knots of multiplicity <= degree."""
    degree = draw(st.integers(0, max_degree))
    interior = sorted(draw(st.lists(
        st.builds(Fraction, st.integers(1, 19), st.just(20)), max_size=max_interior,
    )))
    trimmed = [u for u in interior if interior.count(u) <= max(degree, 1)]
    return [Fraction(0)] * (degree + 1) + trimmed + [Fraction(1)] * (degree + 1), degree


# -- the seeded generator of tests/test_fuzz.py (issue 26) ---------------------------

FAMILIES = ("walk", "smooth", "mirror", "point-symmetric", "collinear", "near-coincident", "equal-chords",
            "large", "small")
KINDS = ("integer", "decimal", "fraction")


class FuzzCase:
    """One data set and its options: ``texts`` as written to the CSV file,
    ``points`` their exact values (Fractions)."""

    def __init__(self, family, kind, texts, degree, param, knots, weights):
        self.family, self.kind, self.texts = family, kind, texts
        self.points = [tuple(Fraction(t) for t in row) for row in texts]
        self.dimension = len(texts[0])
        self.degree, self.param, self.knots, self.weights = degree, param, knots, weights

    def describe(self) -> str:
        return (f"{self.family} {self.kind} {len(self.points)} points {self.dimension}-D, degree {self.degree}, "
                f"--param {self.param} --knots {self.knots} --weights {self.weights}: {self.texts}")


def _text(x: float, kind: str, rng, scale: float = 1.0) -> str:
    if kind == "integer" and scale == 1.0:
        return str(round(x))
    if kind == "fraction" and scale == 1.0:
        q = rng.choice([3, 7, 9])
        return str(Fraction(round(x * q), q))
    if scale >= 1e6:
        return f"{x:.2f}"
    if scale <= 1e-6:
        return f"{x:.4e}"
    return f"{x:.2f}"


def _reflected(text: str, twice: int) -> str:
    """``twice - x`` written as ``text`` is (an integer, a decimal or a fraction)."""
    from decimal import Decimal

    if "/" in text:
        return str(twice - Fraction(text))
    return str(Decimal(twice) - Decimal(text))


def fuzz_case(seed: int, *, max_points: int = 40) -> FuzzCase:
    """A data set of one of :data:`FAMILIES`, coordinates of one of :data:`KINDS`,
    4 to ``max_points`` points, 2-D or 3-D, a degree from 1 to 5 and random options;
    consecutive points distinct (a zero chord is a data error)."""
    import math
    import random

    rng = random.Random(seed)
    family, kind = rng.choice(FAMILIES), rng.choice(KINDS)
    n, dim = rng.randint(4, max(4, max_points)), rng.choice([2, 3])
    raw = []
    if family in ("walk", "near-coincident", "large", "small"):
        x = [0.0] * dim
        for _ in range(n):
            x = [a + rng.uniform(-4, 6) for a in x]
            raw.append(x)
        if family == "near-coincident":
            k = rng.randrange(n - 1)
            raw[k + 1] = [a + 1e-3 * (j + 1) for j, a in enumerate(raw[k])]
    elif family == "smooth":
        for i in range(n):
            t = 5.0 * i / (n - 1)
            raw.append([10 * math.cos(t), 7 * math.sin(t), 3 * t][:dim])
    elif family == "mirror":
        half = [[rng.uniform(-8, -1) + 2 * i, rng.uniform(0, 9), rng.uniform(-3, 3)][:dim] for i in range((n + 1) // 2)]
        c = 1.0
        raw = half + [[2 * c - q[0], *q[1:]] for q in reversed(half[: n // 2])]
        if n % 2 == 0:
            raw[n // 2][0] += 0.5
    elif family == "point-symmetric":
        centre = [2.0, -1.0, 0.5][:dim]
        half = [[rng.uniform(-9, 9) for _ in range(dim)] for _ in range((n + 1) // 2)]
        raw = half + [[2 * c - a for c, a in zip(centre, q)] for q in reversed(half[: n // 2])]
    elif family == "collinear":
        a, b = [rng.uniform(-5, 5) for _ in range(dim)], [rng.uniform(0.5, 3) for _ in range(dim)]
        t = 0.0
        for _ in range(n):
            t += rng.uniform(0.5, 3)
            raw.append([p + t * q for p, q in zip(a, b)])
    else:  # equal chords: steps of length 5 (3-4-5 triangles)
        x = [0.0] * dim
        for i in range(n):
            raw.append(list(x))
            step = [3, 4 if i % 2 else -4, 0][:dim] if dim == 2 or i % 3 else [0, 3, 4]
            x = [a + s for a, s in zip(x, step)]
        kind = "integer"
    scale = 1e6 if family == "large" else 1e-6 if family == "small" else 1.0
    if family == "large":
        raw = [[1e6 + 1e5 * a for a in q] for q in raw]
    elif family == "small":
        raw = [[1e-6 * a for a in q] for q in raw]
    texts = []
    for q in raw:
        row = [_text(a, kind, rng, scale) for a in q]
        while texts and [Fraction(t) for t in row] == [Fraction(t) for t in texts[-1]]:
            row[0] = str(Fraction(row[0]) + 1)
        texts.append(row)
    if family in ("mirror", "point-symmetric"):  # the second half mirrored exactly, not rounded anew
        twice = [2, None, None] if family == "mirror" else [4, -2, 1]
        for i in range(n // 2):
            texts[n - 1 - i] = [t if c is None else _reflected(t, c) for t, c in zip(texts[i], twice)]
        if n % 2 and family == "point-symmetric":
            texts[n // 2] = ["2", "-1", "1/2" if kind == "fraction" else "0.5"][:dim]  # the centre itself
    if all([Fraction(t) for t in row] == [Fraction(t) for t in texts[0]] for row in texts):
        texts[-1][0] = str(Fraction(texts[-1][0]) + 1)
    degree = rng.randint(1, min(5, n - 1))
    return FuzzCase(family, kind, texts, degree, rng.choice(["uniform", "chord", "centripetal"]),
                    rng.choice(["uniform", "average", "centroid"]), rng.choice(["centroid", "unit"]))
