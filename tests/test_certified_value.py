"""The construction's certified values (construction.decide.CertifiedValue) on
their own: the zero test tries three precisions before the exact decision, and a
value proven nonzero is refined until its digits separate, asking once whether
it sits exactly on a rounding tie.  Stub enclosures stand in for the curve's."""

from fractions import Fraction
from types import SimpleNamespace

import pytest

from symnurbs.construction.decide import CertifiedValue
from symnurbs.errors import CertificationError
from symnurbs.kernel.interval import MAX_PRECISION, Interval
from symnurbs.kernel.real import precisions

#: a curve without an exact construction or exact inputs: no exact decision to ask
NO_EXACT = SimpleNamespace(exact_inputs=None, exact_construction=None)


def around(x: Fraction, width=lambda prec: Fraction(1, 2**prec)):
    """[x - w, x + w] rounded outward, w = width(prec): x inside, never a point."""

    def enclose(prec):
        eps = width(prec)
        lo, hi = Interval.enclose(x - eps, prec), Interval.enclose(x + eps, prec)
        return Interval((lo._mpi[0], hi._mpi[1]), prec)

    return enclose


class TieAt(CertifiedValue):
    """A value whose own exact test knows it equals ``tie`` (and nothing else)."""

    __slots__ = ()
    tie = Fraction(1, 8)

    def _equals_rational(self, t):
        return t == self.tie


def test_zero_test_separates_within_three_precisions_then_asks_exactly():
    first = precisions(15)
    for tries, expected in ((1, False), (3, False), (4, None)):
        # |x| = 2^-(first[tries-1]-8): the enclosure (width 2^-prec) excludes 0 from the tries-th precision on
        x = Fraction(1, 2 ** (first[tries - 1] - 8))
        value = CertifiedValue(NO_EXACT, around(x), exact_extract=None)
        assert value.is_zero() is expected, tries
    assert CertifiedValue(NO_EXACT, lambda prec: Interval.enclose(0, prec), None).is_zero() is True


def test_a_nonzero_value_on_a_rounding_tie_is_decided_exactly():
    value = TieAt(NO_EXACT, around(Fraction(1, 8)), exact_extract=None)
    value.settle(zero=False)  # proven nonzero: the refinement of a known value
    assert value.decimal(2) == "0.12"  # ties to even
    assert value.fraction == Fraction(1, 8)


def test_a_nonzero_value_on_an_undecidable_tie_is_refused_by_name():
    value = CertifiedValue(NO_EXACT, around(Fraction(1, 8)), exact_extract=None)
    value.settle(zero=False)
    message = f"could not certify 2 significant digits of a nonzero value within {MAX_PRECISION} bits"
    with pytest.raises(CertificationError, match=message):
        value.decimal(2)


def test_a_nonzero_value_is_refined_until_its_digits_separate():
    value = CertifiedValue(NO_EXACT, around(Fraction(1, 3), width=lambda prec: Fraction(1, 2 ** (prec // 8))),
                           exact_extract=None)
    value.settle(zero=False)
    assert value.decimal(20) == "0.33333333333333333333"
