"""Fixed-place rounding (`round_places`, `Real.decimal_places`): the form in which
the thesis prints its numbers, used to compare a printed value with the computed
one rounded the same way."""

from decimal import ROUND_HALF_EVEN, Decimal
from fractions import Fraction

import mpmath
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from symnurbs import Real
from symnurbs.errors import CertificationError
from symnurbs.kernel.real import round_places


def test_round_places_by_hand():
    assert round_places(Fraction(1, 8), 3) == "0.125"
    assert round_places(Fraction(1, 8), 2) == "0.12"  # a tie goes to the even digit
    assert round_places(Fraction(3, 8), 2) == "0.38"
    assert round_places(Fraction(1, 6), 2) == "0.17"
    assert round_places(Fraction(-19, 8), 1) == "-2.4"
    assert round_places(Fraction(13, 10), 2) == "1.30"  # trailing zeros are kept
    assert round_places(Fraction(7), 2) == "7.00"
    assert round_places(Fraction(-1, 300), 2) == "0.00"  # no "-0.00"
    assert round_places(Fraction(0), 0) == "0"
    assert round_places(Fraction(-5, 2), 0) == "-2"


def test_round_places_rejects_negative_places():
    with pytest.raises(ValueError, match="places must be at least 0, got -1"):
        round_places(Fraction(1, 2), -1)


@given(
    st.fractions(min_value=-10**6, max_value=10**6, max_denominator=10**6),
    st.integers(min_value=0, max_value=8),
)
def test_round_places_is_nearest_with_ties_to_even(x, places):
    text = round_places(x, places)
    value = Fraction(text)
    step = Fraction(1, 10**places)
    assert abs(x - value) <= step / 2
    if abs(x - value) == step / 2:
        assert (value / step).numerator % 2 == 0
    digits = text.lstrip("-").split(".")
    assert len(digits) == (1 if places == 0 else 2)
    assert places == 0 or len(digits[1]) == places


@given(st.fractions(min_value=-1000, max_value=1000, max_denominator=10**4), st.integers(0, 6))
def test_round_places_agrees_with_decimal_module(x, places):
    # Decimal division is exact here: the quotient is computed to 60 digits and
    # then quantized, and no such x is within 10^-50 of a tie without being one.
    quotient = Decimal(x.numerator).__truediv__(Decimal(x.denominator))
    expected = quotient.quantize(Decimal(1).scaleb(-places), rounding=ROUND_HALF_EVEN)
    if Fraction(quotient) != x:  # not a terminating decimal: no tie possible
        assert Fraction(round_places(x, places)) == Fraction(expected)
    elif Fraction(expected) != 0:
        assert round_places(x, places) == str(expected)


def test_decimal_places_of_radicals_against_mpmath():
    # w_0 of the thesis (section 3.4): T = (131/18, 10/3), Q_0 = (1, 2), so
    # |Q_0 T|^2 = (113/18)^2 + (4/3)^2 = 13345/324 and w_0 = (13345/324)^(1/4).
    x = Real.from_expr(sympy.Rational(13345, 324) ** sympy.Rational(1, 4))
    with mpmath.workdps(60):
        reference = Decimal(mpmath.nstr(mpmath.root(mpmath.mpf(13345) / 324, 4), 55))
    for places in (0, 1, 2, 5, 20):
        expected = reference.quantize(Decimal(1).scaleb(-places), rounding=ROUND_HALF_EVEN)
        assert x.decimal_places(places) == str(expected)
    assert x.decimal_places(2) == "2.53"  # 2.5334...


def test_decimal_places_of_zero_and_tiny_values():
    assert Real.rational(0).decimal_places(3) == "0.000"
    tiny = Real.from_expr(sympy.sqrt(2) - sympy.Rational(14142135623731, 10**13))  # -4.95120e-15
    assert tiny.decimal_places(3) == "0.000"
    assert tiny.decimal_places(14) == "0.00000000000000"
    assert tiny.decimal_places(15) == "-0.000000000000005"


class _Enclosure:
    def __init__(self, lo, hi):
        self.lo, self.hi = lo, hi


def test_decimal_places_reports_a_tie_it_cannot_separate():
    # an enclosure that never shrinks below [0.1249, 0.1251] straddles the tie
    # 0.125 between 0.12 and 0.13 at every precision
    stuck = Real.certified(lambda prec: _Enclosure(Fraction(1249, 10000), Fraction(1251, 10000)))
    assert stuck.decimal_places(1) == "0.1"
    with pytest.raises(CertificationError, match="could not certify 2 decimal places"):
        stuck.decimal_places(2)
