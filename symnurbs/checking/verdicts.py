"""Exact comparisons behind the verdicts of :mod:`symnurbs.verify`.

The verdict of a printed number is decided from its exact value (a Fraction) or
from rigorous interval enclosures at rising precision, never from floats; the
helpers here combine exact values (Fractions, SymPy numbers and
:class:`~symnurbs.numbers.Real`) without leaving exact arithmetic.
"""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Callable, Iterable, Sequence, TypeVar

import sympy

from ..errors import CertificationError
from ..kernel.interval import MAX_PRECISION, Interval, at_rising_precision, ladder
from ..kernel.notation import SHORT, is_rational_text, plain, value_text
from ..kernel.real import (
    Real,
    as_real,
    enclose_expr,
    fraction_of,
    round_places,
    to_sympy,
)

EXACT, ROUNDED, SLIP, WRONG, UNDEFINED = "exact", "correctly rounded", "last-digit slip", "wrong", "undefined"


#: The verdicts, from best to worst (``undefined``: the thesis never defines the quantity).
VERDICTS = (EXACT, ROUNDED, SLIP, WRONG, UNDEFINED)


_RANK = {v: i for i, v in enumerate(VERDICTS)}


def worst_verdict(verdicts: Iterable[str]) -> str:
    return max(verdicts, key=_RANK.__getitem__, default=EXACT)


# -- exact values ----------------------------------------------------------------------


#: Working precisions, in bits, for every enclosure: one fixed sequence, so that a
#: certified curve computes its construction once per precision for all checks.
_PRECISIONS = ladder(128, MAX_PRECISION)
#: The answer of an exact value's third enclosure that does not settle its sign.
_UNSETTLED = object()
T = TypeVar("T")


def _first(x: Real, read: Callable[[Interval], T | None]) -> T | None:
    """The first answer ``read`` gives on x's enclosures at the rising precisions."""
    return at_rising_precision(lambda prec: read(x.enclosure(prec)), precisions=_PRECISIONS)


def exact_sign(x: Real) -> int:
    """-1, 0 or +1, decided rigorously (intervals, then the exact value)."""
    if x.fraction is not None:
        return (x.fraction > 0) - (x.fraction < 0)
    if x.is_zero():
        return 0
    enclosed = 0  # an exact value gets three enclosures before its exact test

    def read(interval: Interval):
        nonlocal enclosed
        enclosed += 1
        sign = interval.sign()
        return sign if sign is not None or enclosed < 3 or not x.is_exact else _UNSETTLED

    sign = _first(x, read)
    if sign is not None and sign is not _UNSETTLED:
        return sign
    exact = x.exact
    if exact is not None and (sympy.expand(exact) == 0 or exact.equals(0)):
        return 0
    raise CertificationError(f"cannot decide the sign of {x!r}")


def is_rational(c) -> bool:
    return isinstance(c, (int, Fraction)) or getattr(c, "is_Rational", False)


def _as_fraction(c) -> Fraction:
    return Fraction(c) if isinstance(c, (int, Fraction)) else fraction_of(c)


def _enclose_constant(c, prec: int) -> Interval:
    if is_rational(c):
        return Interval.enclose(_as_fraction(c), prec)
    return enclose_expr(c, prec)


def sympy_constant(c) -> sympy.Expr:
    return to_sympy(c) if isinstance(c, (int, Fraction)) else c


def affine_form(e: Real, a, b) -> Real:
    """(e - b) / a for exact constants a != 0 and b (Fractions or SymPy numbers)."""
    if e.fraction is not None and is_rational(a) and is_rational(b):
        return Real.rational((e.fraction - _as_fraction(b)) / _as_fraction(a))
    exact = (lambda: (e.exact - sympy_constant(b)) / sympy_constant(a)) if e.is_exact else None

    def enclose(prec):
        return (e.enclosure(prec) - _enclose_constant(b, prec)) / _enclose_constant(a, prec)

    return Real(exact_fn=exact, enclose=enclose)


def combination(terms: Sequence[tuple]) -> Real:
    """Σ c·x for exact constants c (Fractions or SymPy numbers) and Reals x."""
    if all(is_rational(c) and x.fraction is not None for c, x in terms):
        return Real.rational(sum((_as_fraction(c) * x.fraction for c, x in terms), Fraction(0)))
    exact = None
    if all(x.is_exact for _, x in terms):
        exact = lambda: sympy.Add(*[sympy_constant(c) * x.exact for c, x in terms])  # noqa: E731

    def enclose(prec):
        total = Interval.enclose(0, prec)
        for c, x in terms:
            if c:
                total = total + _enclose_constant(c, prec) * x.enclosure(prec)
        return total

    return Real(exact_fn=exact, enclose=enclose)


def difference(a: Real, b) -> Real:
    return combination([(1, a), (-1, as_real(b))])


def exact_quotient(x: Real, c: Real) -> Real:
    """x / c for a nonzero c."""
    if x.fraction is not None and c.fraction is not None:
        return Real.rational(x.fraction / c.fraction)
    exact = (lambda: x.exact / c.exact) if x.is_exact and c.is_exact else None
    return Real(exact_fn=exact, enclose=lambda prec: x.enclosure(prec) / c.enclosure(prec))


# -- rounding and verdicts -------------------------------------------------------------


def round_fraction(x: Fraction, k: int) -> Fraction:
    return Fraction(round(x * 10**k), 10**k)  # half to even, exactly


def round_decimals(value, decimals: int) -> str:
    """``value`` correctly rounded to ``decimals`` decimals (half to even), every
    digit proven.

    >>> round_decimals(sympy.sqrt(2), 3), round_decimals(Fraction(1, 8), 2)
    ('1.414', '0.12')
    """
    return as_real(value).decimal_places(decimals)


def truncate(x: Real, k: int) -> Fraction | None:
    """x cut (towards zero) to k decimals, or None if that cannot be decided."""
    scale = 10**k
    cut = lambda q: Fraction(int(q * scale), scale)  # noqa: E731  int() truncates towards zero
    if x.fraction is not None:
        return cut(x.fraction)
    return _first(x, lambda interval: cut(interval.lo) if cut(interval.lo) == cut(interval.hi) else None)


def classify(x: Real, printed: Fraction, k: int) -> str:
    """The verdict of ``printed`` (k decimals) for the exact value x."""
    step = Fraction(1, 10**k)
    half = step / 2
    if x.fraction is not None:
        diff = abs(x.fraction - printed)
        return EXACT if diff == 0 else ROUNDED if diff <= half else SLIP if diff <= step else WRONG
    def verdict(interval: Interval) -> str | None:
        lo, hi = interval.lo - printed, interval.hi - printed
        low = lo if lo > 0 else -hi if hi < 0 else Fraction(0)
        high = max(abs(lo), abs(hi))
        if high <= half:
            return ROUNDED
        if low > half and high <= step:
            return SLIP
        if low > step:
            return WRONG
        return None

    found = _first(x, verdict)
    if found is None:
        raise CertificationError(f"cannot decide how {printed} compares with {x!r}: it is too close to a boundary")
    return found


def exact_text_of(x: Real, show: bool = True) -> str | None:
    """The exact value in the notation (``^``; rationals always; irrational values
    only where ``show``: a control point's exact form runs to a page)."""
    if x.fraction is not None:
        return str(x.fraction)
    if not show or not x.is_exact:
        return None
    return plain(x.exact)


def decimal_text(x: Real, k: int) -> str:
    if x.fraction is not None and (x.fraction * 10**k).denominator == 1:
        text = round_places(x.fraction, k)
        return text.rstrip("0").rstrip(".") if "." in text else text
    return round_decimals(x, k)


def styled(text: str, like: str) -> str:
    """Write ``text`` with a decimal comma if the claim used one."""
    return text.replace(".", ",") if "," in like and "." not in like else text



_DECIMAL_TEXT = re.compile(r"^-?\d+\.\d+(?:e[-+]?\d+)?$")


def computed_lines(computed: str, exact: str | None) -> list[str]:
    """The lines of a verdict that give the computed value in the notation: a
    decimal that is not the value itself marked ≈, the exact value (where short)
    first; a rational or a formula as it is."""
    if _DECIMAL_TEXT.match(computed):
        if is_rational_text(exact) and Fraction(computed) == Fraction(exact):
            return [f"  exact:    {computed}"]
        return [f"  exact:    {value_text(exact, computed)}" if exact and len(exact) <= SHORT
                else f"  value:    {value_text(None, computed)}"]
    if re.search(r"\d\.\d", computed):  # a function written with decimal coefficients
        return [f"  value:    ≈ {computed}"]
    lines = [f"  exact:    {computed}"]
    if exact and exact != computed and len(exact) <= 120:
        lines.append(f"            = {exact}")
    return lines


def computed_shown(x: Real | None, text: str) -> str:
    """A printed number's computed value in a verdict: ``exact 0.125`` where the
    decimal ``text`` is the value, else ``exact value ≈ 13.60122``."""
    if x is None:
        return "exact —"
    if x.fraction is not None and _DECIMAL_TEXT.match(text) and Fraction(text) == x.fraction:
        return f"exact {text}"
    if x.fraction is not None and not _DECIMAL_TEXT.match(text):
        return f"exact {text}"
    return f"exact value ≈ {text}"
