"""Values the certified decimals cannot settle by enclosures alone.

* :class:`UndecidedZero` -- a value whose enclosures keep containing zero and
  whose exact zero decision is out of reach.  It is never written as a proven
  0: the writers print the fixed-point zeros its proven bound allows, flagged
  (:func:`undecided_text`: ``0.000000000000 (|x| < 1e-200, zero not proven)``;
  JSON: ``"zero_not_proven": true`` with ``"abs_bound"``).
* :func:`tie_of` -- the rounding boundary t inside a tight enclosure that does
  not certify.  Whether the value *is* t is an exact question, decided like a
  zero (the zero test of value - t); a value equal to t is then the rational t
  and rounds by the documented rule: to nearest, ties to even (2.125 to three
  significant digits or two places is 2.12; 2.135 is 2.14).
"""

from __future__ import annotations

import math
from fractions import Fraction

from ..errors import CertificationError
from .decimal_text import _floor_log10, decimal_of_fraction
from .interval import MAX_PRECISION, Interval

__all__ = ["UndecidedZero", "power_above", "undecided_decimal", "undecided_text", "tie_of"]


class UndecidedZero(CertificationError):
    """A value that enclosures cannot separate from zero and whose exact zero
    decision is out of reach: ``bound`` is a proven bound on its absolute
    value, ``what`` names the value where the caller knows it (``None``
    otherwise).  The writers print it as the fixed-point zeros its bound proves,
    flagged (:func:`undecided_text`); it is never written as a proven 0."""

    def __init__(self, bound: Fraction, prec: int, what: str | None = None):
        self.bound, self.prec, self.what = Fraction(bound), prec, what
        name = f"{what}: " if what else ""
        super().__init__(f"{name}cannot separate the value from zero: |x| <= {decimal_of_fraction(self.bound, 3)} "
                         f"at {prec} bits (it may be exactly zero)")

    def naming(self, what: str) -> UndecidedZero:
        """The same error, naming the value."""
        return UndecidedZero(self.bound, self.prec, what)


def power_above(bound: Fraction) -> int:
    """The least k with |x| <= bound < 10^k."""
    if bound <= 0:
        return -MAX_PRECISION
    k = _floor_log10(bound) + 1
    while Fraction(10) ** (k - 1) > bound:
        k -= 1
    while Fraction(10) ** k <= bound:
        k += 1
    return k


def undecided_decimal(bound: Fraction, digits: int) -> str:
    """The fixed-point text that every x with |x| <= bound rounds to: 0 to at
    most ``digits`` places, all of them proven (0.5·10^-places > bound)."""
    places = 0
    while places < digits and Fraction(1, 2 * 10**(places + 1)) > bound:
        places += 1
    return "0" if places == 0 else "0." + "0" * places


def undecided_text(error: UndecidedZero, digits: int) -> str:
    """An undecided value as text: ``0.000000000000 (|x| < 1e-200, zero not proven)``."""
    return f"{undecided_decimal(error.bound, digits)} (|x| < 1e{power_above(error.bound)}, zero not proven)"


def tie_of(box: Interval, *, digits: int | None = None, places: int | None = None) -> Fraction | None:
    """The rounding boundary inside ``box`` (a tight enclosure that does not
    certify): the midpoint of two neighbouring decimals of ``digits``
    significant digits or of ``places`` places, or None."""
    lo, hi = Fraction(box.lo), Fraction(box.hi)
    if places is not None:
        exponents = [-places]
    else:
        mid = abs(lo + hi) / 2
        if mid == 0:
            return None
        e = _floor_log10(mid) - digits + 1
        exponents = [e - 1, e, e + 1]
    for e in exponents:
        q = Fraction(10) ** e
        t = (math.floor(hi / q - Fraction(1, 2)) + Fraction(1, 2)) * q
        if lo <= t <= hi:
            return t
    return None
