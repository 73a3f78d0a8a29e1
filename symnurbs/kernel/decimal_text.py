"""Correctly rounded decimal text of exact rationals (to nearest, ties to even),
for integers of any length: the text every certified decimal is printed in.
:mod:`symnurbs.kernel.real` re-exports these names."""

from __future__ import annotations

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
# long integers are converted by divide and conquer, in pieces of fewer than 640
# digits, which is correct whatever the limit and on every Python version.
_SAFE_BITS = 2000  # 2^2000 < 10^603: under the lowest limit Python allows (640 digits)
_LOG10_2 = math.log10(2)


def _decimal_digits(n: int) -> int:
    """The number of decimal digits of an integer n > 0, exactly (from its bit
    length, corrected by exact comparisons; no decimal text)."""
    d = max(1, int((n.bit_length() - 1) * _LOG10_2))
    while d > 1 and n < 10 ** (d - 1):
        d -= 1
    while n >= 10**d:
        d += 1
    return d


def int_text(n: int) -> str:
    """``str(n)`` for an int of any length, whatever ``sys.get_int_max_str_digits()``.

    >>> int_text(-12345), int_text(10**700) == "1" + "0" * 700
    ('-12345', True)
    """
    if n < 0:
        return "-" + int_text(-n)
    if n.bit_length() <= _SAFE_BITS:
        return str(n)
    k = _decimal_digits(n) // 2
    high, low = divmod(n, 10**k)
    return int_text(high) + int_text(low).rjust(k, "0")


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
    scientific (``1.25e-9``) otherwise; trailing zeros kept, they are significant."""
    sign, mantissa, e = rounded
    if mantissa == 0:
        return "0"
    text = int_text(mantissa)
    point = len(text) + e  # position of the decimal point from the left
    lead = "-" if sign < 0 else ""
    if -6 < point <= digits:
        if point <= 0:
            return f"{lead}0.{'0' * -point}{text}"
        if point >= len(text):
            return f"{lead}{text}{'0' * (point - len(text))}"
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
