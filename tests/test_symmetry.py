"""Exact values forced by a reversal symmetry of the data (construction/symmetry.py)
and by C(0) = Q_0 (construction/decide.py), against the independent reference.

The reference (tests/reference.py) knows nothing of symmetry: it solves the dense
system in mpmath.  A value symnurbs fixes exactly must agree with it: a forced zero
is below the reference's rounding, a forced rational equals the reference value."""

from __future__ import annotations

import itertools
from fractions import Fraction

import mpmath
import pytest
import reference
from hypothesis import given, settings
from hypothesis import strategies as st

from observe import assert_zeros_decided_per_value, forbid_exact_decisions, same_refusal
from symnurbs import interpolate
from symnurbs.construction.points import as_points
from symnurbs.construction.symmetry import find_reversal
from whole_curve import exact_inputs, whole_curve_zeros

DPS = 60

# (name, points): each maps onto itself reversed by an isometry
SYMMETRIC = {
    "mirror": [(0, 0), (1, 2), (2, 3), (3, 4), (5, 4), (6, 3), (7, 2), (8, 0)],  # about x = 4
    "mirror-odd": [(0, 0), (1, 1), (3, 1), (4, 0)],  # the reliability issue's data, about x = 2
    "point": [(0, 0), (1, 2), (3, 1), (4, -1), (6, -2), (7, 0)],  # about (7/2, 0): Q_{n-i} = -Q_i + t
    "space": [(0, 0, 0), (1, 2, 1), (2, 2, 3), (3, 0, 4)],  # 3-D, x ↦ 3 - x, z ↦ 4 - z
}


def _tilted():
    """Points mirrored across the line y = x/2 + 1 by the rational reflection
    A = [[3/5, 4/5], [4/5, -3/5]]: Q_{n-i} = A·Q_i + t."""
    A = ((Fraction(3, 5), Fraction(4, 5)), (Fraction(4, 5), Fraction(-3, 5)))
    t = (Fraction(-4, 5), Fraction(8, 5))
    half = [(Fraction(0), Fraction(0)), (Fraction(1), Fraction(3)), (Fraction(2), Fraction(-1))]
    mirrored = [tuple(sum(A[r][c] * q[c] for c in range(2)) + t[r] for r in range(2)) for q in half]
    return half + mirrored[::-1]


SYMMETRIC["tilted"] = _tilted()


@pytest.mark.parametrize("name", sorted(SYMMETRIC))
def test_reversal_is_found_and_is_an_isometry(name):
    qs = as_points(SYMMETRIC[name])
    r = find_reversal(qs, 2)
    assert r is not None
    n, D = len(qs) - 1, len(qs[0])
    for i in range(n + 1):
        assert tuple(sum(r.A[x][y] * qs[i][y] for y in range(D)) + r.t[x] for x in range(D)) == qs[n - i]
    for x, y in itertools.product(range(D), repeat=2):
        assert sum(r.A[k][x] * r.A[k][y] for k in range(D)) == int(x == y)


@pytest.mark.parametrize("points", [
    [(0, 0), (1, 2), (3, 3), (4, 0)],  # not symmetric
    [(0, 0), (1, 1), (3, 2), (4, 0)],
    [(0, 0), (2, 2), (6, 2), (8, 0), (9, 9)],
    [(0, 0), (1, 2), (2, 4), (4, 2), (5, 0)][:4],
])
def test_no_reversal_on_asymmetric_data(points):
    assert find_reversal(as_points(points), 2) is None


def test_an_affine_involution_is_not_enough():
    """Q_{n-i} = A·Q_i + t with the non-orthogonal involution A = [[1, 0], [1, -1]]:
    the data map onto themselves reversed, but distances change (|Q_0 Q_1| = 1,
    |Q_2 Q_3| = √2), so H, U and w are not mirrored and nothing is forced."""
    assert find_reversal(as_points([(0, 0), (1, 0), (1, 3), (0, 2)]), 2) is None


def _reference(points, p, h, u, w):
    return reference.reference_curve(points, p, h, u, w, dps=DPS)


def _agree(value, expected, scale):
    """The certified 15 digits of ``value`` are those of the reference, and a
    forced exact zero is a reference value below its rounding."""
    with mpmath.workdps(DPS + 10):
        if value.is_zero() is True:
            assert abs(expected) <= scale * mpmath.mpf(10) ** (15 - DPS), (value, expected)
            return
        text = value.decimal(15)
        assert abs(mpmath.mpf(text) - expected) <= abs(expected) * mpmath.mpf(10) ** -14, (text, expected)


CASES = [(name, p, h, u, w)
         for name in sorted(SYMMETRIC) for p in (2, 3) if p < len(SYMMETRIC[name])
         for h in ("uniform", "chord", "centripetal") for u in ("uniform", "average", "centroid")
         for w in ("centroid", "unit")]


@pytest.mark.parametrize("name, p, h, u, w", CASES)
def test_symmetric_values_agree_with_reference(name, p, h, u, w):
    points = SYMMETRIC[name]
    try:
        ref = _reference(points, p, h, u, w)
    except ValueError as error:  # the reference refuses (a zero weight, a singular system): so must symnurbs
        kind, message = same_refusal(error)
        with pytest.raises(kind, match=message):
            interpolate(points, p, h, u, w)
        return
    curve = interpolate(points, p, h, u, w)
    scale = max(abs(mpmath.mpf(x)) for P in ref["control_points"] for x in P) + 1
    for P, R in zip(curve.control_points, ref["control_points"]):
        for a, b in zip(P, R):
            _agree(a, b, scale)
    for piece, R in zip(curve.coordinates(), ref["coordinates"]):
        den_scale = max(abs(x) for x in R["denominator"])
        for a, b in zip(piece.denominator, R["denominator"]):
            _agree(a, b, den_scale)
        for num, rnum in zip(piece.numerators, R["numerators"]):
            s = max(abs(x) for x in rnum) + den_scale
            for a, b in zip(num, rnum):
                _agree(a, b, s)


def test_middle_control_point_on_the_mirror_line_is_exact():
    """Data symmetric about x = 4 with an odd count: P_{n/2}.x = 4 exactly, on an
    irrational path (chord parameters, centroid knots and weights)."""
    points = [(0, 0), (1, 2), (3, 3), (4, 5), (5, 3), (7, 2), (8, 0)]
    curve = interpolate(points, 3, "chord", "centroid", "centroid")
    middle = curve.control_points[3]
    assert middle[0].is_rational and middle[0].exact == 4
    assert middle[1].fraction is None  # y is not fixed by the symmetry
    ref = _reference(points, 3, "chord", "centroid", "centroid")
    with mpmath.workdps(DPS):
        assert abs(ref["control_points"][3][0] - 4) < mpmath.mpf(10) ** (5 - DPS)


def test_middle_span_zeros_are_exact_and_cheap(monkeypatch):
    """The reliability issue's symmetric case (centripetal parameters, centroid knots
    and weights): the u³ coefficients of y's numerator and of the denominator on
    the middle span are exact zeros, found without any exact construction."""
    points = SYMMETRIC["mirror"]
    curve = interpolate(points, 3, "centripetal", "centroid", "centroid")
    forbid_exact_decisions(monkeypatch)  # no RadicalField build, no per-value exact test
    pieces = curve.coordinates()
    middle = pieces[len(pieces) // 2]
    assert len(pieces) % 2 == 1
    assert middle.numerators[1][3].fraction == 0  # fixed before any question is asked of it
    assert middle.numerators[1][3].exact == 0 and middle.numerators[1][3].is_zero()
    assert middle.denominator[3].exact == 0
    assert middle.numerators[0][3].is_zero() is False  # x's is not fixed, and enclosures tell it


def test_first_span_constants_are_exact():
    """C(0) = Q_0: the constant coefficients of the first span are w_0·Q_0 and w_0."""
    points = [(2, 1), (3, 5), (6, 4), (7, 7), (9, 2)]
    curve = interpolate(points, 3, "chord", "centroid", "centroid")
    first = curve.coordinates()[0]
    w0 = curve.weights[0]
    assert (first.denominator[0].exact - w0).equals(0)
    assert (first.numerators[0][0].exact - 2 * w0).equals(0)
    assert (first.numerators[1][0].exact - w0).equals(0)


def test_derivative_at_the_middle():
    """y'(1/2) = 0 for data mirrored about a vertical line, x''(1/2) = 0 too."""
    points = SYMMETRIC["mirror"]
    curve = interpolate(points, 3, "chord", "average", "centroid")
    half = Fraction(1, 2)
    import sympy

    first = curve.derivative(sympy.Rational(half.numerator, half.denominator), 1)
    second = curve.derivative(sympy.Rational(1, 2), 2)
    assert first[1].exact == 0 and second[0].exact == 0
    assert first[0].decimal(6) != "0"


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6)), min_size=2, max_size=4, unique=True),
       st.sampled_from(["uniform", "chord", "centripetal"]), st.sampled_from(["uniform", "average", "centroid"]))
def test_mirrored_random_data(half, h, u):
    """Random data mirrored about x = 0 (odd counts get a middle point on the
    mirror line): every forced value agrees with the reference."""
    half = sorted(set(half), key=lambda q: (q[0], q[1]))
    left = [(x - 20, y) for x, y in half]  # all left of the mirror line
    points = left + [(0, 7)] + [(-x, y) for x, y in reversed(left)]
    p = min(3, len(points) - 1)
    try:
        ref = _reference(points, p, h, u, "centroid")
    except ValueError:
        return
    curve = interpolate(points, p, h, u, "centroid")
    middle = curve.control_points[len(points) // 2]
    assert middle[0].exact == 0
    scale = max(abs(mpmath.mpf(x)) for P in ref["control_points"] for x in P) + 1
    for piece, R in zip(curve.coordinates(), ref["coordinates"]):
        s = max(abs(x) for x in R["denominator"]) + max(abs(x) for n in R["numerators"] for x in n)
        for a, b in zip(piece.denominator, R["denominator"]):
            _agree(a, b, s)
        for num, rnum in zip(piece.numerators, R["numerators"]):
            for a, b in zip(num, rnum):
                _agree(a, b, s + scale)


# -- the per-value exact zero test (construction/exact_decision.py) -----------------

@pytest.mark.parametrize("name, h, u", [
    ("mirror-odd", "chord", "uniform"), ("mirror-odd", "uniform", "uniform"), ("point", "centripetal", "average"),
    ("tilted", "chord", "centroid"), ("mirror", "uniform", "average"), ("space", "chord", "average"),
])
def test_per_value_zero_test_agrees_with_the_whole_construction(name, h, u, monkeypatch):
    """The zero test of one value (one transposed banded solve) against the exact
    construction of the whole curve, on every value, zeros by symmetry included:
    with nothing forced, every public value's is_zero() is its own test's answer
    (or its enclosures'), and must be the whole curve's."""
    from symnurbs.construction.exact_decision import is_zero_exactly

    points = SYMMETRIC[name]
    degree = 3 if len(points) > 3 else 2
    curve = interpolate(points, degree, h, u, "centroid")
    expected = whole_curve_zeros(curve, h, u)
    assert any(expected.values())  # the data have zeros to find
    inputs = exact_inputs(curve, h, u)  # N(H), U, w in exact arithmetic, made by the test
    for where, zero in expected.items():
        assert is_zero_exactly(inputs, where) == zero, where
    assert_zeros_decided_per_value(monkeypatch, lambda: interpolate(points, degree, h, u, "centroid"), expected)
