"""The verified banded solve (symnurbs.kernel.verified_band) and the decimals it
certifies on long curves.

- On banded totally nonnegative systems (products of nonnegative bidiagonal
  factors, and B-spline collocation matrices), the exact solution, computed with
  Fractions by dense Gaussian elimination here, lies inside every enclosure, at
  every precision, with point and with widened interval inputs.
- On long curves the certified decimals of every control point equal an
  independent high-precision solve built from tests/reference.py's definitions
  (its Cox–de Boor basis, parameters, knots and weights), digit for digit.
"""

from fractions import Fraction

import mpmath
import pytest
from hypothesis import assume, given, settings, strategies as st

import reference
import symnurbs
from symnurbs.kernel.interval import Interval, PrecisionTooLow
from symnurbs.kernel.verified_band import relative_bits, verified_solve

# -- exact reference solves ---------------------------------------------------------


def dense(rows, size):
    matrix = [[Fraction(0)] * size for _ in range(size)]
    for r, (lo, values) in enumerate(rows):
        for k, v in enumerate(values):
            matrix[r][lo + k] = Fraction(v)
    return matrix


def exact_solve(matrix, rhs):
    """Gaussian elimination with row exchanges, in Fractions."""
    size = len(matrix)
    a = [row[:] + list(b) for row, b in zip(matrix, rhs)]
    for k in range(size):
        pivot = next(r for r in range(k, size) if a[r][k] != 0)
        a[k], a[pivot] = a[pivot], a[k]
        for r in range(k + 1, size):
            f = a[r][k] / a[k][k]
            if f:
                a[r] = [x - f * y for x, y in zip(a[r], a[k])]
    columns = len(rhs[0])
    x = [[Fraction(0)] * columns for _ in range(size)]
    for k in range(size - 1, -1, -1):
        for d in range(columns):
            acc = a[k][size + d] - sum(a[k][c] * x[c][d] for c in range(k + 1, size))
            x[k][d] = acc / a[k][k]
    return x


def band_rows(matrix, lower, upper):
    size = len(matrix)
    rows = []
    for r in range(size):
        lo, hi = max(0, r - lower), min(size - 1, r + upper)
        rows.append((lo, [matrix[r][c] for c in range(lo, hi + 1)]))
    return rows


def matmul(a, b):
    size = len(a)
    return [[sum(a[i][k] * b[k][j] for k in range(size)) for j in range(size)] for i in range(size)]


# -- strategies ------------------------------------------------------------------------

small = st.builds(Fraction, st.integers(0, 40), st.sampled_from([1, 2, 3, 7, 10]))
positive = st.builds(Fraction, st.integers(1, 40), st.sampled_from([1, 2, 3, 7, 10]))


@st.composite
def tn_band_systems(draw):
    """(rows, rhs, exact solution) with A = L_1···L_p · diag(d) · U_1···U_p, every
    factor bidiagonal with nonnegative entries: A is totally nonnegative (a product
    of TN matrices, Cauchy–Binet), banded, and nonsingular."""
    size = draw(st.integers(1, 10))
    band = draw(st.integers(1, 3))
    identity = [[Fraction(int(i == j)) for j in range(size)] for i in range(size)]
    a = identity
    for _ in range(band):
        factor = [row[:] for row in identity]
        for i in range(1, size):
            factor[i][i - 1] = draw(small)
        a = matmul(a, factor)
    a = matmul(a, [[draw(positive) if i == j else Fraction(0) for j in range(size)] for i in range(size)])
    for _ in range(band):
        factor = [row[:] for row in identity]
        for i in range(1, size):
            factor[i - 1][i] = draw(small)
        a = matmul(a, factor)
    columns = draw(st.integers(1, 2))
    rhs = [[draw(st.builds(Fraction, st.integers(-50, 50), st.sampled_from([1, 3, 7]))) for _ in range(columns)]
           for _ in range(size)]
    return band_rows(a, band, band), rhs, exact_solve(a, rhs)


@st.composite
def collocation_systems(draw):
    """A B-spline collocation matrix [N_{j,p}(h_i)] (reference.py's Cox–de Boor, in
    Fractions) at increasing sites with N_{i,p}(h_i) != 0 (Schoenberg–Whitney):
    totally nonnegative (Karlin) and nonsingular."""
    p = draw(st.integers(1, 3))
    count = draw(st.integers(p + 1, p + 8))
    interior = sorted(draw(st.lists(st.integers(1, 99), min_size=count - p - 1, max_size=count - p - 1)))
    knots = [Fraction(0)] * (p + 1) + [Fraction(k, 100) for k in interior] + [Fraction(1)] * (p + 1)
    sites = sorted(draw(st.lists(st.integers(0, 1000), min_size=count, max_size=count, unique=True)))
    sites = [Fraction(s, 1000) for s in sites]
    matrix = [[Fraction(reference.basis_function(j, p, knots, h)) for j in range(count)] for h in sites]
    assume(all(matrix[i][i] != 0 for i in range(count)))
    rhs = [[draw(st.builds(Fraction, st.integers(-50, 50), st.sampled_from([1, 3])))] for _ in range(count)]
    return band_rows(matrix, p, p), rhs, exact_solve(matrix, rhs)


def enclosed(rows, rhs, prec, widen=0):
    """Point enclosures of the exact entries, or intervals widened by ``widen``
    relative to each entry (around the true value, so still containing it)."""

    def box(v):
        if not widen:
            return Interval.enclose(v, prec)
        eps = abs(v) * widen
        lo, hi = Interval.enclose(v - eps, prec), Interval.enclose(v + eps, prec)
        return Interval((lo.mpi[0], hi.mpi[1]), prec)

    return [(lo, [box(v) for v in values]) for lo, values in rows], [[box(v) for v in row] for row in rhs]


def assert_contains(boxes, exact):
    for row, true_row in zip(boxes, exact):
        for b, x in zip(row, true_row):
            assert b.lo <= x <= b.hi, (b, x)


# -- the enclosures --------------------------------------------------------------------


@settings(max_examples=150, deadline=None)
@given(tn_band_systems(), st.sampled_from([24, 53, 113, 400]), st.sampled_from([0, Fraction(1, 10**12)]))
def test_the_exact_solution_of_a_tn_band_system_is_enclosed(system, prec, widen):
    rows, rhs, exact = system
    a, b = enclosed(rows, rhs, prec, widen)
    try:
        boxes = verified_solve(a, b)
    except PrecisionTooLow:
        assert prec < 400 or widen, "a 400-bit solve of these small systems verifies"
        return
    assert_contains(boxes, exact)


@settings(max_examples=100, deadline=None)
@given(collocation_systems(), st.sampled_from([20, 53, 200]), st.sampled_from([0, Fraction(1, 10**9)]))
def test_the_exact_solution_of_a_collocation_system_is_enclosed(system, prec, widen):
    rows, rhs, exact = system
    a, b = enclosed(rows, rhs, prec, widen)
    try:
        boxes = verified_solve(a, b)
    except PrecisionTooLow:
        assert prec < 200 or widen
        return
    assert_contains(boxes, exact)


def test_enclosures_are_tight_on_a_well_conditioned_system():
    """N of cubic B-splines at the Greville sites: the enclosures lose a few bits only."""
    p, count = 3, 40
    knots = [Fraction(0)] * (p + 1) + [Fraction(k, count - p) for k in range(1, count - p)] + [Fraction(1)] * (p + 1)
    sites = [sum(knots[i + 1:i + p + 1]) / p for i in range(count)]
    matrix = [[Fraction(reference.basis_function(j, p, knots, h)) for j in range(count)] for h in sites]
    rhs = [[Fraction(i * i, 7), Fraction(1)] for i in range(count)]
    exact = exact_solve(matrix, rhs)
    a, b = enclosed(band_rows(matrix, p, p), rhs, 100)
    boxes = verified_solve(a, b)
    assert_contains(boxes, exact)
    assert relative_bits(v for row in boxes for v in row) > 85


def test_an_exact_point_system_gives_point_enclosures():
    """Unit rows and zero right-hand sides: the residual is exactly zero, so the
    enclosures are the points themselves (a proven exact zero stays a point)."""
    rows = [(0, [Fraction(1), Fraction(0)]), (0, [Fraction(1, 4), Fraction(1, 2), Fraction(1, 4)]),
            (1, [Fraction(0), Fraction(1)])]
    a, b = enclosed(rows, [[0], [0], [0]], 64)
    boxes = verified_solve(a, b)
    assert all(box.is_point_zero() for row in boxes for box in row)


def test_relative_bits_skips_intervals_containing_zero():
    one = Interval.enclose(Fraction(1, 3), 60)
    around_zero = Interval((Interval.enclose(-1, 60).mpi[0], Interval.enclose(1, 60).mpi[1]), 60)
    assert 58 <= relative_bits([one, around_zero]) <= 61
    assert relative_bits([around_zero]) is None


# -- long curves against tests/reference.py --------------------------------------------


def reference_control_points(points, degree, parametrization, knots, dps):
    """The control points from reference.py's parameters, knots, weights and
    pointwise Cox–de Boor basis, with the banded system R·P = Q solved in mpmath
    at ``dps`` digits by elimination without pivoting (N is totally positive)."""
    h = reference.parameters(points, parametrization, dps=dps)
    u = reference.knot_vector(points, degree, knots, parametrization=parametrization, dps=dps)
    w = reference.weights(points, dps=dps)
    n = len(points)
    with mpmath.workdps(dps):
        rows, rhs = [], []
        span = degree
        for i, hi in enumerate(h):
            while span < n - 1 and u[span + 1] <= hi:
                span += 1
            lo = span - degree
            values = [reference.basis_function(j, degree, u, hi) for j in range(lo, span + 1)]
            at_h = sum(v * w[j] for j, v in zip(range(lo, span + 1), values))
            rows.append((lo, [v * w[j] for j, v in zip(range(lo, span + 1), values)]))
            rhs.append([at_h * mpmath.mpf(q.numerator) / q.denominator for q in points[i]])
        x = _band_solve(rows, rhs)
        return [[+c for c in row] for row in x]


def _band_solve(rows, rhs):
    a = [(lo, list(values)) for lo, values in rows]
    b = [list(r) for r in rhs]
    size = len(a)
    for k in range(size):
        lo_k, row_k = a[k]
        r = k + 1
        while r < size and a[r][0] <= k:
            lo_r, row_r = a[r]
            f = row_r[k - lo_r] / row_k[k - lo_k]
            for c in range(k, lo_k + len(row_k)):
                row_r[c - lo_r] -= f * row_k[c - lo_k]
            b[r] = [x - f * y for x, y in zip(b[r], b[k])]
            r += 1
    x = [None] * size
    for k in range(size - 1, -1, -1):
        lo_k, row_k = a[k]
        acc = b[k]
        for c in range(k + 1, lo_k + len(row_k)):
            acc = [s - row_k[c - lo_k] * t for s, t in zip(acc, x[c])]
        x[k] = [s / row_k[k - lo_k] for s in acc]
    return x


def long_points(n):
    return [(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(n)]


@pytest.mark.parametrize("n, parametrization, knots", [(1000, "uniform", "uniform"), (400, "chord", "average")])
def test_certified_control_points_of_a_long_curve_against_the_reference(n, parametrization, knots):
    """Uniform H and U on 1000 points: the control points reach 1e63 at the ends
    and interval elimination loses hundreds of bits; the verified solve certifies
    every coordinate from one construction, and each equals the reference's."""
    points = long_points(n)
    curve = symnurbs.interpolate(points, 3, parametrization, knots, "centroid")
    ours = [[c.decimal(15) for c in row] for row in curve.control_points]
    coarse = reference_control_points(points, 3, parametrization, knots, dps=200)
    fine = reference_control_points(points, 3, parametrization, knots, dps=400)
    with mpmath.workdps(200):
        for row, ref_row, fine_row in zip(ours, coarse, fine):
            for text, x, y in zip(row, ref_row, fine_row):
                assert abs(x - y) <= abs(y) * mpmath.mpf(10) ** -40  # the reference is settled
                assert text == _decimal(y, 15)


def _decimal(x, digits):
    """x correctly rounded to ``digits`` significant digits in symnurbs's format, via
    mpmath's own decimal conversion at 60 digits (the reference is exact to 40)."""
    from decimal import ROUND_HALF_EVEN, Decimal

    d = Decimal(mpmath.nstr(x, 60, strip_zeros=False))
    if d == 0:
        return "0"
    exponent = d.adjusted() - digits + 1
    rounded = d.quantize(Decimal(1).scaleb(exponent), rounding=ROUND_HALF_EVEN)
    if rounded.adjusted() != d.adjusted():  # 9.99… rounded up to the next power of ten
        rounded = rounded.quantize(Decimal(1).scaleb(exponent + 1), rounding=ROUND_HALF_EVEN)
    if not -6 < rounded.adjusted() + 1 <= digits:
        return _scientific(rounded, digits)
    text = format(rounded, "f")
    return text if "." in text else text + "."  # a decimal always shows its point (never reads as an integer)


def _scientific(d, digits):
    sign, ds, _ = d.as_tuple()
    text = "".join(map(str, ds))[:digits]
    body = text[0] + ("." + text[1:] if len(text) > 1 else "")
    return f"{'-' if sign else ''}{body}e{d.adjusted()}"
