"""Correctly rounded decimal text of exact rationals (to nearest, ties to even),
for integers of any length: the text every certified decimal is printed in.
:mod:`symnurbs.kernel.real` re-exports these names."""

from __future__ import annotations

import decimal
import math
from fractions import Fraction

__all__ = ["int_text", "fraction_text", "round_significant", "format_decimal", "decimal_of_fraction",
           "round_places"]


# -- correct rounding ------------------------------------------------------------


# Decimal text of integers never goes through one ``str(int)`` of more than
# _SAFE_BITS bits: Python >= 3.11 refuses int <-> str conversions longer than
# ``sys.get_int_max_str_digits()`` digits (at least 640, by default 4300).  Rather
# than lift that process-wide limit (``sys.set_int_max_str_digits`` is global:
# lifting and restoring it races with other threads, and could leave it lifted),
# a long integer is converted to a ``decimal.Decimal`` by divide and conquer on its
# bits, n = hi·2^k + lo with k a power of two (the powers 2^k are kept, exact, in
# the decimal module's number-theoretic-transform arithmetic), and the Decimal is
# written out, which is linear.  This is the method of CPython 3.12's
# ``_pylong.int_to_decimal_string``; it is correct whatever the limit, on every
# Python version, and several times faster than repeated division on the long
# exact numbers of long curves (18,000 digits: 6 ms against 26 ms).
_SAFE_BITS = 2000  # 2^2000 < 10^603: under the lowest limit Python allows (640 digits)
_LEAF_BITS = 2048  # pieces converted by Decimal(int) directly
_LOG10_2 = math.log10(2)
_EXACT = decimal.Context(prec=decimal.MAX_PREC, Emax=decimal.MAX_EMAX, Emin=decimal.MIN_EMIN,
                         traps=[decimal.Inexact, decimal.Rounded])
_POWERS_OF_TWO: dict[int, decimal.Decimal] = {}


def _power_of_two(k: int) -> decimal.Decimal:
    """2^k exactly, for k a power of two (kept: every long integer reuses them)."""
    power = _POWERS_OF_TWO.get(k)
    if power is None:
        if k <= _LEAF_BITS:
            power = _EXACT.power(decimal.Decimal(2), k)
        else:
            half = _power_of_two(k >> 1)
            power = _EXACT.multiply(half, half)
        _POWERS_OF_TWO[k] = power
    return power


def _as_decimal(n: int, bits: int) -> decimal.Decimal:
    """The exact Decimal of 0 <= n < 2^bits."""
    if bits <= _LEAF_BITS:
        return decimal.Decimal(n)
    k = 1 << ((bits - 1).bit_length() - 1)  # the largest power of two below bits
    high, low = n >> k, n & ((1 << k) - 1)
    return _EXACT.add(_EXACT.multiply(_as_decimal(high, bits - k), _power_of_two(k)), _as_decimal(low, k))


def int_text(n: int) -> str:
    """``str(n)`` for an int of any length, whatever ``sys.get_int_max_str_digits()``.

    >>> int_text(-12345), int_text(10**700) == "1" + "0" * 700
    ('-12345', True)
    """
    if n < 0:
        return "-" + int_text(-n)
    if n.bit_length() <= _SAFE_BITS:
        return str(n)
    return str(_as_decimal(n, n.bit_length()))


def fraction_text(q: Fraction) -> str:
    """``str(q)`` (``"7"``, ``"-1/6"``) for a Fraction of any length, whatever the
    int-string limit."""
    if q.denominator == 1:
        return int_text(q.numerator)
    return f"{int_text(q.numerator)}/{int_text(q.denominator)}"


def _floor_log10(x: Fraction) -> int:
    """floor(log10(x)) for x > 0, exactly (from bit lengths, corrected by integer
    comparisons; no decimal text, no gcd)."""
    p, q = x.numerator, x.denominator
    e = int((p.bit_length() - q.bit_length()) * _LOG10_2)
    while not _at_least(p, q, e):  # x < 10^e
        e -= 1
    while _at_least(p, q, e + 1):  # x >= 10^(e+1)
        e += 1
    return e


def _at_least(p: int, q: int, e: int) -> bool:
    """p/q >= 10^e, in integers."""
    return p >= q * 10**e if e >= 0 else p * 10**-e >= q


def round_significant(x: Fraction, digits: int) -> tuple[int, int, int]:
    """Round ``x`` to ``digits`` significant digits, to nearest, ties to even.

    Returns ``(sign, mantissa, exponent)`` with ``x ≈ sign·mantissa·10^exponent``
    and ``10^(digits-1) <= mantissa < 10^digits`` (mantissa 0 for x = 0).
    Integer arithmetic throughout (the long exact values of long curves would
    make Fraction's normalising gcds the cost).
    """
    if digits < 1:
        raise ValueError(f"digits must be at least 1, got {digits}")
    if x == 0:
        return (1, 0, 0)
    sign = -1 if x < 0 else 1
    a = abs(x)
    e = _floor_log10(a) - digits + 1
    p, q = a.numerator, a.denominator
    if e >= 0:
        q *= 10**e
    else:
        p *= 10**-e
    mantissa, remainder = divmod(p, q)  # a / 10^e = mantissa + remainder / q
    twice = 2 * remainder
    if twice > q or (twice == q and mantissa % 2 == 1):  # to nearest, ties to even
        mantissa += 1
    if mantissa == 10**digits:
        mantissa //= 10
        e += 1
    return (sign, mantissa, e)


def format_decimal(rounded: tuple[int, int, int], digits: int) -> str:
    """Format ``round_significant``'s result: positional for moderate exponents,
    scientific (``1.25e-9``) otherwise; trailing zeros kept, they are significant.

    A rounded decimal always shows a decimal point or an exponent, so it never
    reads as an exact integer: where its last significant digit is the units
    digit it ends in a point, as C's ``%#g`` writes it (15 digits of
    -349062710776895.47 are ``-349062710776895.``; 3 digits of 123.4 ``123.``).

    >>> format_decimal(round_significant(Fraction(-34906271077689547, 100), 15), 15)
    '-349062710776895.'
    >>> format_decimal(round_significant(Fraction(1234, 10), 3), 3), format_decimal((1, 125, -11), 3)
    ('123.', '1.25e-9')
    """
    sign, mantissa, e = rounded
    if mantissa == 0:
        return "0"
    text = int_text(mantissa)
    point = len(text) + e  # position of the decimal point from the left
    lead = "-" if sign < 0 else ""
    if -6 < point <= digits:
        if point <= 0:
            return f"{lead}0.{'0' * -point}{text}"
        if point >= len(text):  # the units digit is the last significant one (len(text) == digits)
            return f"{lead}{text}{'0' * (point - len(text))}."
        return f"{lead}{text[:point]}.{text[point:]}"
    body = text[0] + ("." + text[1:] if len(text) > 1 else "")
    return f"{lead}{body}e{point - 1}"


def decimal_of_fraction(x: Fraction, digits: int) -> str:
    """The correctly rounded decimal of an exact rational."""
    return format_decimal(round_significant(x, digits), digits)


def round_places(x: Fraction, places: int) -> str:
    """``x`` correctly rounded to ``places`` digits after the decimal point (to
    nearest, ties to even), as a positional decimal keeping trailing zeros; a
    value that rounds to zero is ``"0"`` followed by its places, without sign.

    This is how the thesis prints its numbers ("0,125", "2,53"), so a printed
    value can be compared with the same rounding of the computed one.

    >>> round_places(Fraction(1, 8), 2), round_places(Fraction(-7, 3), 3), round_places(Fraction(-1, 1000), 2)
    ('0.12', '-2.333', '0.00')
    >>> round_places(Fraction(5, 2), 0)
    '2'
    """
    if places < 0:
        raise ValueError(f"places must be at least 0, got {places}")
    scaled = round(x * 10**places)  # Fraction.__round__ is exact, half-even
    sign = "-" if scaled < 0 else ""
    text = int_text(abs(scaled)).rjust(places + 1, "0")
    if places == 0:
        return sign + text
    return f"{sign}{text[:-places]}.{text[-places:]}"
