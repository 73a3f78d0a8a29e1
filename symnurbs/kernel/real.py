"""Exact input numbers, certified decimals, and the :class:`Real` value type.

Number policy (docs/design.md): input becomes exact (ints and fractions as they are,
decimal strings by their decimal meaning, floats by their shortest repr); an
irrational result is either an exact SymPy expression or a *certified decimal*,
computed in interval arithmetic at a precision raised until every printed digit is
proven.  Decimals are correctly rounded (to nearest, ties to even).
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction
from typing import Callable

import sympy

from ..errors import CertificationError, InputError
from .decimal_text import (  # noqa: F401  (re-exported: the decimal text of exact rationals)
    _floor_log10, decimal_of_fraction, format_decimal, fraction_text, int_text, round_places, round_significant,
)
from . import sympy_build
from .display import LatexDisplay
from .interval import MAX_PRECISION, Interval, PrecisionTooLow, ladder
from .real_protocol import _UNDECIDED, CertifiedOnlyError, RealProtocol, register
from .undecided import UndecidedZero, power_above, tie_of, undecided_decimal, undecided_text

__all__ = [
    "fraction_of",
    "as_real",
    "to_fraction",
    "to_sympy",
    "round_significant",
    "format_decimal",
    "round_places",
    "certified_decimal",
    "enclose_expr",
    "int_text",
    "fraction_text",
    "Real",
    "CertifiedOnlyError",
    "UndecidedZero",
    "undecided_decimal",
    "undecided_text",
    "tie_of",
    "power_above",
    "MAX_PRECISION",
]

#: The highest working precision, in bits, that certification tries.
#: Doublings of the precision after which a value whose enclosure still contains
#: zero is reported as indistinguishable from zero, with its proven bound.
_ZERO_PATIENCE = 3


def fraction_of(value: sympy.Rational) -> Fraction:
    """A SymPy rational as a ``Fraction`` (both are in lowest terms: no gcd)."""
    return Fraction(int(value.p), int(value.q))


def to_fraction(value, *, what: str = "coordinate") -> Fraction:
    """Convert one input number to an exact ``Fraction``.

    >>> to_fraction("3.5"), to_fraction("7/2"), to_fraction(0.1), to_fraction(3)
    (Fraction(7, 2), Fraction(7, 2), Fraction(1, 10), Fraction(3, 1))
    """
    if isinstance(value, bool):
        raise InputError(f"{what} must be a number, got the boolean {value!r}")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InputError(f"{what} must be finite, got {value!r}")
        return Fraction(repr(value))
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise InputError(f"{what} must be finite, got {value}")
        return Fraction(value)
    if isinstance(value, sympy.Rational):
        return fraction_of(value)
    if isinstance(value, str):
        text = value.strip()
        if text.lower().lstrip("+-") in {"nan", "inf", "infinity"}:
            raise InputError(f"{what} must be finite, got {value!r}")
        try:
            return Fraction(text)
        except (ValueError, ZeroDivisionError):
            raise InputError(
                f"{what} must be a decimal or a fraction such as 7/2, got {value!r}"
            ) from None
    raise InputError(f"{what} must be a number, got {value!r} of type {type(value).__name__}")


def to_sympy(value: Fraction | int) -> sympy.Rational:
    """The SymPy rational of an exact rational."""
    if isinstance(value, int):
        return sympy.Integer(value)
    return sympy.Rational(value.numerator, value.denominator)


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


# -- enclosing exact SymPy expressions -------------------------------------------


def enclose_expr(expr: sympy.Expr, prec: int) -> Interval:
    """A rigorous enclosure of a real radical expression (rationals, sums,
    products, integer powers and roots of index 2^k) at ``prec`` bits."""
    if expr.is_Rational:
        return Interval.enclose(fraction_of(expr), prec)
    if expr.is_Add:
        total = Interval.enclose(0, prec)
        for term in expr.args:
            total = total + enclose_expr(term, prec)
        return total
    if expr.is_Mul:
        product = Interval.enclose(1, prec)
        for factor in expr.args:
            product = product * enclose_expr(factor, prec)
        return product
    if expr.is_Pow and expr.exp.is_Rational:
        base = enclose_expr(expr.base, prec)
        p, q = int(expr.exp.p), int(expr.exp.q)
        while q % 2 == 0:
            base = base.sqrt()
            q //= 2
        if q != 1:
            raise NotImplementedError(f"cannot enclose a root of index {expr.exp.q}: {expr}")
        return base**p
    raise NotImplementedError(f"cannot enclose {expr!r}")


# -- the value type --------------------------------------------------------------


class Real(RealProtocol, LatexDisplay):
    """A real number known exactly, or as a certified limit of intervals.

    ``exact`` is the SymPy value, or ``None`` where the value is delivered only as
    a certified decimal.  ``decimal(digits)`` is correctly rounded and every digit
    is proven; ``enclosure(prec)`` is a rigorous interval.
    """

    __slots__ = ("_rational", "_exact", "_exact_fn", "_enclose", "_zero", "_ratio", "_text_fn", "_decided")

    def __init__(
        self,
        *,
        rational: Fraction | None = None,
        exact: sympy.Expr | None = None,
        exact_fn: Callable[[], sympy.Expr] | None = None,
        enclose: Callable[[int], Interval] | None = None,
        zero: bool | None = None,
        ratio: tuple | None = None,
        text_fn: Callable[[], str] | None = None,
    ):
        self._ratio = ratio
        self._text_fn = text_fn
        self._rational = rational
        self._exact = exact
        self._exact_fn = exact_fn
        self._enclose = enclose
        self._zero = True if rational == 0 and rational is not None else zero
        self._decided = _UNDECIDED

    # constructors
    @classmethod
    def rational(cls, value: Fraction | int) -> Real:
        return cls(rational=Fraction(value))

    @classmethod
    def from_expr(cls, expr: sympy.Expr) -> Real:
        expr = sympy.sympify(expr)
        if expr.is_Rational:
            return cls(rational=fraction_of(expr))
        return cls(exact=expr, enclose=lambda prec: enclose_expr(expr, prec))

    @classmethod
    def from_root_sum(cls, value) -> Real:
        """The exact value of a :class:`~symnurbs._radicals.RootSum`."""
        q = value.rational_value()
        if q is not None:
            return cls(rational=q)
        return cls(exact_fn=value.to_sympy, enclose=value.enclose, zero=False, ratio=(value, None),
                   text_fn=value.to_text)

    @classmethod
    def quotient(cls, num, den) -> Real:
        """The exact value num/den of two :class:`~symnurbs._radicals.RootSum`s (den != 0)."""
        a, b = num.rational_value(), den.rational_value()
        if a is not None and b is not None:
            return cls(rational=a / b)
        if num.is_zero():
            return cls(rational=Fraction(0))
        proportional = num.ratio_to(den)
        if proportional is not None:
            return cls(rational=proportional)
        return cls(
            exact_fn=lambda: sympy_build.quotient(num.to_sympy(), den.to_sympy()),
            enclose=lambda prec: num.enclose(prec) / den.enclose(prec),
            zero=False,
            ratio=(num, den),
            text_fn=lambda: f"({num.to_text()})/({den.to_text()})",
        )

    @classmethod
    def deferred(cls, make: Callable[[], Real], enclose: Callable[[int], Interval]) -> Real:
        """An exact value whose exact form is built only when first needed.

        ``make()`` returns the exact :class:`Real`; ``enclose(prec)`` gives
        rigorous enclosures of the same number, from which decimals are
        certified without building the exact form.
        """
        return DeferredReal(make, enclose)

    @classmethod
    def certified(cls, enclose: Callable[[int], Interval], *, zero: bool | None = None) -> Real:
        """A value delivered only through its enclosures."""
        return cls(enclose=enclose, zero=zero)

    # views
    @property
    def exact(self) -> sympy.Expr | None:
        if self._rational is not None:
            return to_sympy(self._rational)
        if self._exact is None and self._exact_fn is not None:
            self._exact = self._exact_fn()
        return self._exact

    def exact_text(self) -> str | None:
        """The exact value as a string that ``sympy.sympify`` parses back, or None."""
        if self._rational is not None:
            return fraction_text(self._rational)
        if self._text_fn is not None:
            return self._text_fn()
        exact = self.exact
        return None if exact is None else sympy.sstr(exact, order="none")

    @property
    def is_exact(self) -> bool:
        return self._rational is not None or self._exact is not None or self._exact_fn is not None

    @property
    def is_rational(self) -> bool:
        return self._rational is not None

    @property
    def fraction(self) -> Fraction | None:
        return self._rational

    def is_zero(self) -> bool | None:
        return self._zero

    def enclosure(self, prec: int) -> Interval:
        if self._rational is not None:
            return Interval.enclose(self._rational, prec)
        return self._enclose(prec)

    def decimal(self, digits: int = 15) -> str:
        """Correctly rounded to ``digits`` significant digits, every digit proven.

        Raises :class:`CertificationError` when the value cannot be separated from
        zero (its ``bound`` attribute is then a proven bound on the absolute value).
        """
        if self._rational is not None:
            return decimal_of_fraction(self._rational, digits)
        if self._zero:
            return "0"
        tried = list(precisions(digits))
        asked = False
        for count, prec in enumerate(tried):
            try:
                box = self._enclose(prec)
            except PrecisionTooLow:
                continue
            text = certified_decimal(box, digits)
            if text is not None:
                return text
            if box.contains_zero():
                if count >= _ZERO_PATIENCE:
                    raise UndecidedZero(max(abs(box.lo), abs(box.hi)), box.prec)
            elif not asked and _tight(box, 2 * tried[0]):
                asked = True
                if self._on_tie(tie_of(box, digits=digits)):
                    return decimal_of_fraction(self._rational, digits)
        raise CertificationError(
            f"could not certify {digits} significant digits within {MAX_PRECISION} bits: "
            "the value cannot be separated from a rounding tie"
        )

    def _equals_rational(self, t: Fraction) -> bool | None:
        """Hook: whether this value is exactly the rational t, decided exactly
        (None: no exact test), for a value whose enclosures straddle the
        rounding tie t."""
        return None

    def _on_tie(self, t: Fraction | None) -> bool:
        """Whether the value is exactly the tie t (then it is that rational, and
        rounds by the documented rule: to nearest, ties to even)."""
        if t is None or not self._equals_rational(t):
            return False
        self._rational, self._zero = t, t == 0
        return True

    def decimal_places(self, places: int) -> str:
        """Correctly rounded to ``places`` digits after the decimal point, every
        digit proven (see :func:`round_places`): the endpoints of an enclosure
        round alike, and rounding is monotone, so every point between does too.

        >>> Real.from_expr(sympy.sqrt(2)).decimal_places(3), Real.rational(Fraction(1, 8)).decimal_places(2)
        ('1.414', '0.12')
        """
        if self._rational is not None:
            return round_places(self._rational, places)
        if self._zero:
            return round_places(Fraction(0), places)
        tried, asked = list(precisions(places + 20)), False
        for prec in tried:
            try:
                box = self._enclose(prec)
            except PrecisionTooLow:
                continue
            text = certified_places(box, places)
            if text is not None:
                return text
            if not asked and _tight(box, 2 * tried[0]):
                asked = True
                if self._on_tie(tie_of(box, places=places)):
                    return round_places(self._rational, places)
        raise CertificationError(
            f"could not certify {places} decimal places within {MAX_PRECISION} bits: "
            "the value cannot be separated from a rounding tie"
        )

    def __float__(self) -> float:
        """The nearest float (an explicit, inexact conversion): the float both
        ends of an enclosure round to, so rounded once, correctly."""
        if self._rational is not None:
            return float(self._rational)
        for prec in precisions(17):
            try:
                box = self.enclosure(prec)
            except PrecisionTooLow:
                continue
            if float(box.lo) == float(box.hi):
                return float(box.lo)
        return float(self.decimal(17))


def as_real(value, *, decide_zero: bool = True) -> Real:
    """A number symnurbs holds as a :class:`Real`: a ``Real`` as it is, an int or
    ``Fraction`` as a rational, a SymPy number as exact.  With
    ``decide_zero=False`` an irrational SymPy expression skips
    :meth:`Real.from_expr`'s SymPy zero test (seconds on a long expression), for
    callers that only round it.  Strings are refused: user text goes through
    :mod:`symnurbs.checking.formula`, never ``sympify``."""
    if isinstance(value, Real):
        return value
    if isinstance(value, bool):
        raise TypeError(f"expected a number, got the boolean {value!r}")
    if isinstance(value, (int, Fraction)):
        return Real.rational(value)
    if not isinstance(value, sympy.Basic):
        raise TypeError(f"expected a number (Real, int, Fraction or SymPy number), got {type(value).__name__}")
    if value.is_Rational:
        return Real.rational(fraction_of(value))
    if decide_zero:
        return Real.from_expr(value)
    return Real(exact=value, enclose=lambda prec: enclose_expr(value, prec))


#: Precisions of a deferred value's enclosures tried before its exact zero test.
_DEFERRED_TRIES = 2


def _tight(box: Interval, bits: int) -> bool:
    """Is the enclosure narrower than 2^-bits relative to its magnitude?  A tight
    enclosure that does not certify a rounding sits on (or extremely near) a
    rounding tie: an exact question, which more precision may never answer."""
    lo, hi = box.lo, box.hi
    if lo == 0 and hi == 0:
        return True
    return (hi - lo) * 2**bits <= max(abs(lo), abs(hi))


class DeferredReal(Real):
    """A :class:`Real` known exactly but built lazily (see :meth:`Real.deferred`).

    Everything that needs the exact form (``exact``, ``exact_text``, equality,
    ``is_rational``) builds it once.  Decimals come from the enclosures, with the
    precision raised as for any certified value; the exact form decides only
    the exact questions enclosures cannot: a value whose enclosures keep
    containing zero (it may be zero), or one whose tight enclosure straddles a
    rounding tie (it may be the tie).  Need of precision alone never builds it.
    """

    __slots__ = ("_make", "_made")

    def __init__(self, make: Callable[[], Real] | None, enclose: Callable[[int], Interval] | None):
        super().__init__(enclose=enclose)
        self._make = make
        self._made: Real | None = None

    # Two hooks, so that a subclass can hold the location of its value instead
    # of two callables (fewer objects when a curve has thousands of values).
    def _build(self) -> Real:
        return self._make()

    def _enclose_at(self, prec: int) -> Interval:
        return self._enclose(prec)

    def _value(self) -> Real:
        if self._made is None:
            self._made = self._build()
        return self._made

    @property
    def exact(self) -> sympy.Expr | None:
        return self._value().exact

    @property
    def is_exact(self) -> bool:
        return True

    @property
    def is_rational(self) -> bool:
        return self._value().is_rational

    @property
    def fraction(self) -> Fraction | None:
        return self._value().fraction

    @property
    def is_built(self) -> bool:
        """Whether the exact form exists yet (asking for it builds it)."""
        return self._made is not None

    def _decide_zero(self) -> bool | None:
        """Hook: the exact zero test of this value alone, without the exact form
        (which for a deferred curve is built for all its values at once); None
        where a subclass has none, and then the exact form decides."""
        return None

    def _zero_decided(self) -> bool | None:
        zero = self._decide_zero()
        if zero:
            self._made = Real.rational(0)
        return zero

    def is_zero(self) -> bool | None:
        if self._made is None:
            for prec in list(precisions(15))[:_DEFERRED_TRIES]:
                try:
                    if not self._enclose_at(prec).contains_zero():
                        return False
                except PrecisionTooLow:
                    continue
            zero = self._zero_decided()
            if zero is not None:
                return zero
        return self._value().is_zero()

    def enclosure(self, prec: int) -> Interval:
        return self._enclose_at(prec) if self._made is None else self._made.enclosure(prec)

    def _from_enclosures(self, certify: Callable[[Interval], str | None], digits: int,
                         tie: Callable[[Interval], Fraction | None] | None = None) -> str | None:
        """The certified text from enclosures along the whole precision ladder, or
        None for the exact form to decide: after ``_ZERO_PATIENCE`` enclosures
        containing zero (an exact zero?), or at an enclosure tighter than twice
        the ladder's first precision that still does not certify (a tie?)."""
        if self._made is not None:
            return None
        tried = precisions(digits)
        for count, prec in enumerate(tried):
            try:
                box = self._enclose_at(prec)
            except PrecisionTooLow:
                continue
            text = certify(box)
            if text is not None:
                return text
            if box.contains_zero():
                if count >= _ZERO_PATIENCE:
                    return None
            elif _tight(box, 2 * tried[0]):
                if tie is not None and self._on_tie(tie(box)):
                    return None  # the tie itself, exactly: the caller rounds the rational
                return None
        return None

    def _on_tie(self, t: Fraction | None) -> bool:
        if t is None or self._made is not None or not self._equals_rational(t):
            return False
        self._made = Real.rational(t)
        return True

    def decimal(self, digits: int = 15) -> str:
        return self._certify(lambda box: certified_decimal(box, digits), digits,
                             lambda value: value.decimal(digits), lambda box: tie_of(box, digits=digits))

    def decimal_places(self, places: int) -> str:
        return self._certify(lambda box: certified_places(box, places), places + 20,
                             lambda value: value.decimal_places(places), lambda box: tie_of(box, places=places))

    def _certify(self, certify, digits: int, exact_text, tie=None) -> str:
        """Enclosures first; where they keep containing zero, this value's own
        exact zero test (:meth:`_decide_zero`): a zero is exact, a nonzero value
        is refined along the whole ladder; only a tie, or a value without its own
        test, builds the exact form."""
        text = self._from_enclosures(certify, digits, tie)
        if text is not None:
            return text
        if self._made is None and self._zero_decided() is False:
            for prec in precisions(digits):
                try:
                    text = certify(self._enclose_at(prec))
                except PrecisionTooLow:
                    continue
                if text is not None:
                    return text
        return exact_text(self._value())

    def exact_text(self) -> str | None:
        return self._value().exact_text()

    def _rational_value(self):
        return self._value()._rational_value()

    def sign(self) -> int:
        return super().sign() if self._made is None else self._made.sign()


register(globals())
