"""Hypothesis strategies shared by the tests: exact rational data."""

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
