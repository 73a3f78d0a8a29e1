"""kernel/radical_field.py: exact arithmetic over the fourth roots of a coprime base.

Checked against mpmath at 80 digits (an independent evaluation of the same
expressions) and on identities whose truth is known."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import mpmath
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symnurbs.kernel.radical_field import FieldTooLarge, RadicalField, coprime_base


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(1, 10**6), min_size=1, max_size=8))
def test_coprime_base(numbers):
    base = coprime_base(numbers)
    for a, b in itertools.combinations(base, 2):
        assert math.gcd(a, b) == 1
    for b in base:
        assert b > 1 and math.isqrt(b) ** 2 != b
    for n in numbers:  # every number is a product of powers of the base
        for b in base:
            while n % b == 0:
                n //= b
        assert n == 1


def _value(x, field):
    """The real value of a field element, by mpmath."""
    total = mpmath.mpf(0)
    for key, c in x.terms.items():
        term = mpmath.mpf(c.numerator) / mpmath.mpf(c.denominator)
        for slot, e in key:
            term *= mpmath.root(field.base[slot], 4) ** e
        total += term
    return total


def test_identities():
    f = RadicalField()
    r = lambda q, k: f.root(Fraction(q), k)  # noqa: E731
    assert (r(6, 4) - r(2, 4) * r(3, 4)).is_zero()
    assert (r(4, 4) * r(4, 4) - 2).is_zero()  # 4^(1/4) = √2
    assert (r(10, 2) * r(15, 2) - 5 * r(6, 2)).is_zero()  # 10 and 15 split the base into 2, 3, 5
    assert (r(Fraction(9, 8), 4) * r(Fraction(9, 8), 4) - r(Fraction(9, 8), 2)).is_zero()
    assert not (r(2, 2) + r(3, 2) - r(5, 2)).is_zero()
    z = r(2, 4) + r(3, 2) + 1
    assert (z * z.inverse() - 1).is_zero()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(1, 400), st.integers(1, 30), st.sampled_from([2, 4]),
                          st.integers(-5, 5)), min_size=1, max_size=5),
       st.lists(st.tuples(st.integers(1, 400), st.integers(1, 30), st.sampled_from([2, 4])), min_size=1, max_size=3))
def test_arithmetic_agrees_with_mpmath(terms, divisor):
    """Σ c·(a/b)^(1/k) / Σ (a/b)^(1/k), built in the field after the base has been
    refined several times, has the value mpmath gives."""
    f = RadicalField()
    with mpmath.workdps(80):
        x, expected = f.constant(Fraction(0)), mpmath.mpf(0)
        for a, b, k, c in terms:
            x = x + f.root(Fraction(a, b), k) * c
            expected += c * mpmath.root(mpmath.mpf(a) / b, k)
        d, d_expected = f.constant(Fraction(0)), mpmath.mpf(0)
        for a, b, k in divisor:
            d = d + f.root(Fraction(a, b), k)
            d_expected += mpmath.root(mpmath.mpf(a) / b, k)
        q = x / d
        assert abs(_value(q, f) - expected / d_expected) <= mpmath.mpf(10) ** -70 * (1 + abs(expected))
        assert (q * d - x).is_zero()


def test_large_radicands_are_not_factored():
    """Two 60-digit radicands sharing a 30-digit prime factor: the base splits by a
    gcd, with no factoring (which on such numbers is unbounded)."""
    p, q, s = 10**29 + 319, 10**29 + 511, 10**29 + 801  # arbitrary large integers, not factored anywhere
    f = RadicalField()
    a = f.root(Fraction(p * q), 2)
    b = f.root(Fraction(p * s), 2)
    assert (a * b - p * f.root(Fraction(q * s), 2)).is_zero()


def test_budget_is_counted_in_term_products():
    f = RadicalField(budget=50)
    x = sum((f.root(Fraction(k), 4) for k in (2, 3, 5, 7)), f.constant(Fraction(0)))
    with pytest.raises(FieldTooLarge):
        for _ in range(4):
            x = x * x
