"""Exact input conversion, correct rounding and certified decimals."""

from decimal import Decimal
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, strategies as st

from symnurbs.kernel.interval import Interval
from symnurbs.errors import InputError
from symnurbs.kernel.real import Real, certified_decimal, decimal_of_fraction, enclose_expr, to_fraction


@pytest.mark.parametrize(
    "value, expected",
    [
        (3, Fraction(3)),
        ("3.5", Fraction(7, 2)),
        ("7/2", Fraction(7, 2)),
        (" -0.125 ", Fraction(-1, 8)),
        ("1e-3", Fraction(1, 1000)),
        (0.1, Fraction(1, 10)),  # shortest repr, not the binary value
        (Decimal("2.50"), Fraction(5, 2)),
        (sympy.Rational(2, 3), Fraction(2, 3)),
        (Fraction(5, 7), Fraction(5, 7)),
    ],
)
def test_to_fraction_is_exact(value, expected):
    assert to_fraction(value) == expected


@pytest.mark.parametrize(
    "value, message",
    [
        ("nan", "must be finite"),
        ("-inf", "must be finite"),
        (float("nan"), "must be finite"),
        (float("inf"), "must be finite"),
        ("abc", "must be a decimal or a fraction"),
        ("1/0", "must be a decimal or a fraction"),
        (True, "boolean"),
        (None, "must be a number"),
        ([1], "must be a number"),
    ],
)
def test_to_fraction_rejects(value, message):
    with pytest.raises(InputError, match=message):
        to_fraction(value)


@pytest.mark.parametrize(
    "x, digits, expected",
    [
        (Fraction(1, 8), 2, "0.12"),  # tie: to even
        (Fraction(3, 8), 2, "0.38"),  # tie: to even
        (Fraction(2, 3), 3, "0.667"),
        (Fraction(-2, 3), 3, "-0.667"),
        (Fraction(999, 1000), 2, "1.0"),
        (Fraction(1), 3, "1.00"),
        (Fraction(12345), 3, "1.23e4"),
        (Fraction(1, 10**9), 2, "1.0e-9"),
        (Fraction(0), 5, "0"),
        (Fraction(131, 18), 3, "7.28"),
    ],
)
def test_decimal_of_fraction(x, digits, expected):
    assert decimal_of_fraction(x, digits) == expected


@given(st.fractions(min_value=-10**6, max_value=10**6).filter(lambda x: x != 0), st.integers(1, 30))
def test_rounding_is_within_half_an_ulp(x, digits):
    text = decimal_of_fraction(x, digits)
    value = Fraction(Decimal(text))
    exponent = Decimal(text).adjusted() - digits + 1
    assert abs(value - x) <= Fraction(1, 2) * Fraction(10) ** exponent


def test_certified_decimal_needs_agreement_of_endpoints():
    assert certified_decimal(Interval.enclose(Fraction(1, 3), 200), 20) == "0.33333333333333333333"
    assert certified_decimal(Interval.enclose(Fraction(1, 3), 20), 20) is None
    straddle = Interval.enclose(Fraction(1, 3), 100) - Interval.enclose(Fraction(1, 3), 100)
    assert certified_decimal(straddle, 5) is None


def test_enclosure_of_radicals_contains_the_value():
    expr = sympy.sqrt(2) + sympy.Rational(1, 3) * sympy.Pow(5, sympy.Rational(3, 4))
    box = enclose_expr(expr, 300)
    reference = sympy.N(expr, 120)
    assert box.lo < sympy.Rational(str(reference)) + sympy.Rational(1, 10**100)
    assert box.lo <= box.hi
    assert box.hi - box.lo < Fraction(1, 10**80)


def test_real_decimal_of_sqrt2_digit_for_digit():
    # sqrt(2) = 1.41421356237309504880168872420969807856967187537694...
    assert Real.from_expr(sympy.sqrt(2)).decimal(50) == "1.4142135623730950488016887242096980785696718753769"
    assert Real.from_expr(sympy.sqrt(2)).decimal(3) == "1.41"
