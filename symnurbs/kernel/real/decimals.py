"""Certified decimals from enclosures: the digits every point of an interval
rounds to, and the working precisions that certification climbs.

Decimals are correctly rounded (to nearest, ties to even): rounding is
monotone, so when both ends of an enclosure round alike, every point between
does too.  The second part of :mod:`symnurbs.kernel.real`: it knows no
:class:`~symnurbs.kernel.real.Real`.
"""

from __future__ import annotations

from ..decimal_text import format_decimal, round_places, round_significant
from ..interval import Interval, ladder

__all__ = ["certified_decimal", "certified_places", "precisions", "tight", "ZERO_PATIENCE"]

#: Doublings of the precision after which a value whose enclosure still contains
#: zero is reported as indistinguishable from zero, with its proven bound.
ZERO_PATIENCE = 3


def certified_places(interval: Interval, places: int) -> str | None:
    """The ``places``-decimal rounding shared by every point of ``interval``, or
    ``None`` if the interval is too wide to tell."""
    lo, hi = round_places(interval.lo, places), round_places(interval.hi, places)
    if lo != hi:
        return None
    return lo


def certified_decimal(interval: Interval, digits: int) -> str | None:
    """The decimal every point of ``interval`` rounds to, or ``None`` if the
    interval is too wide to tell (rounding to nearest is monotone, so agreement
    of the endpoints proves every digit)."""
    if interval.is_point_zero():
        return "0"
    if interval.contains_zero():
        return None
    lo = round_significant(interval.lo, digits)
    hi = round_significant(interval.hi, digits)
    if lo != hi:
        return None
    return format_decimal(lo, digits)


def precisions(digits: int):
    """The working precisions, in bits, that certification tries in turn."""
    return ladder(int(digits * 3.33) + 40)


def tight(box: Interval, bits: int) -> bool:
    """Is the enclosure narrower than 2^-bits relative to its magnitude?  A tight
    enclosure that does not certify a rounding sits on (or extremely near) a
    rounding tie: an exact question, which more precision may never answer."""
    lo, hi = box.lo, box.hi
    if lo == 0 and hi == 0:
        return True
    return (hi - lo) * 2**bits <= max(abs(lo), abs(hi))


def patience(tried) -> int | float:
    """The precision from which an enclosure that still contains zero ends the
    certification (the ``ZERO_PATIENCE``-th doubling of ``tried``)."""
    return tried[ZERO_PATIENCE] if len(tried) > ZERO_PATIENCE else float("inf")
