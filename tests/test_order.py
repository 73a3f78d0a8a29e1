"""kernel.order.compare: the exact sign of a − b, on equal, nearly equal,
irrational and huge values.  Each expected sign is known independently of the
enclosures compare uses: rationals by Fraction order, radicals by squaring
integers (a² − b² with a, b > 0 has the sign of a − b)."""

from fractions import Fraction

import pytest
import sympy
from sympy import Rational, sqrt

from symnurbs.kernel.order import compare


@pytest.mark.parametrize("a, b", [(Fraction(1, 3), Fraction(2, 7)), (Fraction(-5, 2), Fraction(7, 3)),
                                  (Fraction(10**40 + 1, 10**40), Fraction(1))])
def test_rationals_compare_as_fractions(a, b):
    expected = (a > b) - (a < b)
    assert compare(Rational(a.numerator, a.denominator), Rational(b.numerator, b.denominator)) == expected
    assert compare(Rational(b.numerator, b.denominator), Rational(a.numerator, a.denominator)) == -expected


def test_equal_values_written_differently_are_equal():
    # Equal chords: (l + l)/(2·l + l) = 2/3 however l is written.
    l = sqrt(5) + sqrt(2)
    assert compare((l + l) / (2 * l + l), Rational(2, 3)) == 0
    assert compare(sqrt(8), 2 * sqrt(2)) == 0
    assert compare(sqrt(2) * sqrt(3), sqrt(6)) == 0
    assert compare((sqrt(2) + 1) ** 2, 3 + 2 * sqrt(2)) == 0


def test_a_rational_just_beside_an_irrational_is_not_equal_to_it():
    # 14142135623730950488/10^19 agrees with √2 to 19 digits; squares decide the sign.
    near = Rational(14142135623730950488, 10**19)
    assert near**2 < 2  # so near < √2
    assert compare(sqrt(2), near) == 1
    assert compare(near, sqrt(2)) == -1
    above = near + Rational(1, 10**19)
    assert above**2 > 2
    assert compare(sqrt(2), above) == -1


def test_values_that_agree_far_beyond_the_first_precision():
    # √(10^60 + 1) − 10^30 ≈ 5·10^-31 > 0: equal in the first 60 digits.
    big = sympy.Integer(10) ** 30
    assert compare(sqrt(big**2 + 1), big) == 1
    assert compare(big, sqrt(big**2 + 1)) == -1
    assert compare(sqrt(big**2 + 1) - big, 0) == 1


def test_huge_and_tiny_magnitudes():
    assert compare(sqrt(2) * 10**300, sqrt(3) * 10**300) == -1
    assert compare(sqrt(2) / 10**300, 0) == 1
    assert compare(-sqrt(7) * 10**200, -sqrt(7) * 10**200 + 1) == -1


def test_nested_radicals_equal_and_unequal():
    # √(3 + 2√2) = 1 + √2 exactly; √(3 + 2√2 + 10^-30) is larger.
    assert compare(sqrt(3 + 2 * sqrt(2)), 1 + sqrt(2)) == 0
    assert compare(sqrt(3 + 2 * sqrt(2) + Rational(1, 10**30)), 1 + sqrt(2)) == 1
    # fourth roots, as the centroid weights are: 809^(1/4)² = √809
    assert compare(sympy.root(809, 4) ** 2, sqrt(809)) == 0


def test_a_knot_just_below_an_irrational_one_keeps_its_own_span():
    # U = (0,0,0, a, √2/2, 1,1,1) with a 10^-19 below √2/2: three nonempty spans,
    # so every quadratic basis function has three pieces, and the partition of
    # unity holds at a point of the thin middle span (proven by radsimp).
    from symnurbs.construction.basis import basis_functions

    a = Rational(14142135623730950488, 2 * 10**19)
    b = sqrt(2) / 2
    N = basis_functions([0, 0, 0, a, b, 1, 1, 1], 2)
    assert [len(f.pieces) for f in N] == [3] * 5
    assert [span for span, _ in N[0].pieces] == [(0, a), (a, b), (b, 1)]
    middle = a + Rational(1, 10**21)
    assert sympy.simplify(sympy.radsimp(sum(f(middle) for f in N) - 1)) == 0
