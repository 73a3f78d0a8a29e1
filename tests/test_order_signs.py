"""kernel.order.compare on each of its paths: two rationals (equal ones too), a
rational difference of irrationals, a difference whose first enclosure cannot
even be formed, and equal irrationals proven by expansion."""

from __future__ import annotations

import pytest
from sympy import Rational as R, sqrt

from symnurbs.kernel.order import compare


@pytest.mark.parametrize("a, b, sign", [
    (R(1, 3), R(1, 3), 0), (R(1, 3), R(1, 2), -1), (R(1, 2), R(1, 3), 1), (0, 0, 0), (-5, 7, -1),
    (R(10**40 + 1, 10**40), 1, 1),
])
def test_rationals(a, b, sign):
    assert compare(a, b) == sign and compare(b, a) == -sign


@pytest.mark.parametrize("a, b, sign", [
    (sqrt(2) + 1, sqrt(2), 1), (sqrt(2) + R(1, 2), sqrt(2), 1), (sqrt(2) + R(1, 10**30), sqrt(2), 1),
    (sqrt(3) - R(1, 2), sqrt(3), -1), (sqrt(5) + 2, sqrt(5) + 2, 0),
])
def test_irrationals_with_a_rational_difference(a, b, sign):
    assert compare(a, b) == sign and compare(b, a) == -sign


def test_a_difference_the_first_precision_cannot_enclose():
    """1 / (sqrt(10^40 + 1) - 10^20) ≈ 2·10^20: at 64 bits the denominator's
    enclosure holds 0, so the division needs a higher precision."""
    big = 10**20
    x = 1 / (sqrt(big**2 + 1) - big)
    assert compare(x, 0) == 1 and compare(0, x) == -1
    assert compare(x, 2 * big) == 1 and compare(x, 2 * big + R(1, 10**19)) == -1  # x = 2·10^20 + 0.5·10^-20 + …


def test_equal_sums_of_roots():
    total = 3 * sqrt(2) + sqrt(5)
    h = (2 * sqrt(2)) / total
    average = (sqrt(2) / total + 2 * sqrt(2) / total + 3 * sqrt(2) / total) / 3
    assert compare(h, average) == 0 and compare(average, h) == 0
