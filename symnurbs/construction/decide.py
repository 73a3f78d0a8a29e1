"""A certified value that decides exactly where its enclosures cannot
(:class:`CertifiedValue`): the values of the interval construction on
irrational paths (:class:`~symnurbs.construction.values.CertifiedNumbers`).

Its decimals come from the enclosures; a value whose enclosures keep containing
zero after the precision has been raised asks the zero decision
(:func:`~symnurbs.construction.zeros.own_test`: its own exact test), and only a
value without one (a derivative at a point) the curve's exact construction in
:class:`~symnurbs.kernel.radical_field.RadicalField` arithmetic.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Callable, Protocol

from ..kernel.interval import Interval, at_rising_precision
from ..kernel.real import Real, UndecidedZero, certified_decimal, precisions, tie_of
from .refs import ValueRef
from .zeros import CurveValues, own_test

__all__ = ["CertifiedValue"]


class CertifiedSource(CurveValues, Protocol):
    """What a :class:`CertifiedValue` reads of its back-end: the zero decision's
    inputs and the curve's exact construction, (construction, weights) or None."""

    exact_construction: Any


class CertifiedValue(Real):
    """A certified value that decides exactly when its enclosures cannot: the
    decimals come from the interval construction as for any certified value,
    and only when an enclosure still contains zero after the precision has been
    raised a few times is the curve's exact :class:`RadicalField` construction
    consulted.  A value proven zero becomes the exact rational 0 (``exact``,
    ``is_zero``, ``"0"`` everywhere); a value proven nonzero is refined until
    its digits separate."""

    __slots__ = ("_numbers", "_exact_extract", "_where", "_undecided", "_tried")

    def __init__(self, numbers: CertifiedSource, enclose: Callable[[int], Interval], exact_extract,
                 where: ValueRef | None = None):
        super().__init__(enclose=enclose)
        self._numbers = numbers
        self._exact_extract = exact_extract
        self._where = where
        self._undecided: UndecidedZero | None = None  # a decision out of reach, tried once
        self._tried = False

    def _decide(self) -> bool | None:
        """Zero exactly?  None when there is no exact construction to ask."""
        known = self.known_zero
        if known is not None or self._tried:
            return known
        self._tried = True
        zero = own_test(self._numbers, self._where)
        if zero is None:
            exact = self._numbers.exact_construction
            value = None if exact is None else self._exact_extract(*exact)
            if value is None:
                return None
            zero = bool(value.is_zero())
        self.settle(zero=zero)
        return zero

    def is_zero(self) -> bool | None:
        known = self.known_zero
        if known is not None:
            return known

        def separated(prec: int) -> bool | None:
            box = self.enclosure(prec)
            if box.is_point_zero():  # an exact zero of the interval arithmetic
                self.settle(zero=True)
                return True
            if not box.contains_zero():
                self.settle(zero=False)
                return False
            return None

        return at_rising_precision(separated, precisions=precisions(15)[:_ZERO_TRIES + 1], decide=self._decide)

    def decimal(self, digits: int = 15) -> str:
        if self.fraction is not None or self.known_zero is not None:
            return self._decimal_known(digits)
        if self._undecided is not None:
            raise self._undecided
        try:
            text = Real.decimal(self, digits)
        except UndecidedZero as error:
            if self._decide() is None:
                self._undecided = error.naming(None if self._where is None else self._where.describe())
                raise self._undecided from None
            return self._decimal_known(digits)
        if text == "0":  # only a point interval certifies "0": a proven zero
            self.settle(zero=True)
        return text

    def _equals_rational(self, t: Fraction) -> bool | None:
        """Whether the value is exactly t: the zero test of value - t."""
        return own_test(self._numbers, self._where, offset=t)

    def _decimal_known(self, digits: int) -> str:
        if self.fraction is not None or self.known_zero:
            return Real.decimal(self, digits)
        # proven nonzero: refine until the digits separate.  Not Real._certified: the tie
        # is asked of the first enclosure at twice the first precision that excludes zero
        # (there, of the first tight one), so the two may ask at different precisions.
        tried = precisions(digits)
        asked = False

        def attempt(prec: int) -> str | None:
            nonlocal asked
            box = self.enclosure(prec)
            text = certified_decimal(box, digits)
            if text is not None:
                return text
            if not asked and not box.contains_zero() and box.prec >= 2 * tried[0]:
                asked = True
                if self._on_tie(tie_of(box, digits=digits)):
                    return Real.decimal(self, digits)
            return None

        return at_rising_precision(attempt, precisions=tried, what=f"{digits} significant digits of a nonzero value")


#: Precisions beyond the first that :meth:`CertifiedValue.is_zero` tries before deciding exactly.
_ZERO_TRIES = 2
