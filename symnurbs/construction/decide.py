"""Exact decisions for certified values: a value whose enclosures cannot be
separated from zero is decided exactly, never left as a bound (the number policy)."""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING, Callable

from ..errors import CertificationError
from ..kernel.interval import Interval, PrecisionTooLow
from ..kernel.real import MAX_PRECISION, Real, certified_decimal, precisions

if TYPE_CHECKING:
    from .values import CertifiedNumbers

__all__ = ["CertifiedValue"]


class CertifiedValue(Real):
    """A certified value that decides exactly when its enclosures cannot: the
    decimals come from the interval construction as for any certified value,
    and only when an enclosure still contains zero after the precision has been
    raised a few times is the curve's exact :class:`RadicalField` construction
    consulted.  A value proven zero becomes the exact rational 0 (``exact``,
    ``is_zero``, ``"0"`` everywhere); a value proven nonzero is refined until
    its digits separate."""

    __slots__ = ("_numbers", "_exact_extract")

    def __init__(self, numbers: CertifiedNumbers, enclose: Callable[[int], Interval], exact_extract):
        super().__init__(enclose=enclose)
        self._numbers = numbers
        self._exact_extract = exact_extract

    def _decide(self) -> bool | None:
        """Zero exactly?  None when there is no exact construction to ask."""
        if self._zero is not None:
            return self._zero
        exact = self._numbers.exact_construction
        if exact is None:
            return None
        value = self._exact_extract(*exact)
        if value is None:
            return None
        if value.is_zero():
            self._rational, self._zero = Fraction(0), True
        else:
            self._zero = False
        return self._zero

    def is_zero(self) -> bool | None:
        if self._zero is not None:
            return self._zero
        for count, prec in enumerate(precisions(15)):
            if count > _ZERO_TRIES:
                break
            try:
                box = self._enclose(prec)
            except PrecisionTooLow:
                continue
            if box.is_point_zero():  # an exact zero of the interval arithmetic
                self._rational, self._zero = Fraction(0), True
                return True
            if not box.contains_zero():
                self._zero = False
                return False
        return self._decide()

    def decimal(self, digits: int = 15) -> str:
        if self._rational is not None or self._zero is not None:
            return self._decimal_known(digits)
        try:
            text = Real.decimal(self, digits)
        except CertificationError as error:
            if not hasattr(error, "bound") or self._decide() is None:
                raise
            return self._decimal_known(digits)
        if text == "0":  # only a point interval certifies "0": a proven zero
            self._rational, self._zero = Fraction(0), True
        return text

    def _decimal_known(self, digits: int) -> str:
        if self._rational is not None or self._zero:
            return Real.decimal(self, digits)
        for prec in precisions(digits):  # proven nonzero: refine until the digits separate
            try:
                text = certified_decimal(self._enclose(prec), digits)
            except PrecisionTooLow:
                continue
            if text is not None:
                return text
        raise CertificationError(
            f"could not certify {digits} significant digits of a nonzero value within {MAX_PRECISION} bits"
        )


#: Precisions beyond the first that :meth:`CertifiedValue.is_zero` tries before deciding exactly.
_ZERO_TRIES = 2
