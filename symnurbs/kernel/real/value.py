"""The value type :class:`Real` and its lazily built kind :class:`DeferredReal`.

A Real is known exactly (a rational, or a SymPy value) or as a certified limit
of intervals; its decimals are correctly rounded and every digit is proven,
through the one precision loop :func:`~symnurbs.kernel.interval.at_rising_precision`.
The top part of :mod:`symnurbs.kernel.real`: it builds on
:mod:`~symnurbs.kernel.real.convert`, :mod:`~symnurbs.kernel.real.decimals` and
:mod:`~symnurbs.kernel.real.protocol`, and none of them imports it.
"""

from __future__ import annotations

from decimal import Decimal
from fractions import Fraction
from typing import Callable

import sympy

from ...errors import InputError
from ..decimal_text import decimal_of_fraction, fraction_text, round_places
from .. import sympy_build
from ..display import LatexDisplay
from ..interval import Interval, PrecisionTooLow, at_rising_precision
from ..undecided import UndecidedZero, tie_of
from .convert import enclose_expr, fraction_of, to_sympy
from .decimals import certified_decimal, certified_places, patience, precisions, tight
from .protocol import RealProtocol

__all__ = ["Real", "DeferredReal", "as_real"]

#: Precisions of a deferred value's enclosures tried before its exact zero test.
_DEFERRED_TRIES = 2
#: The answer that ends a precision loop without a result.
_GIVE_UP = object()


def _operand(value, *, quiet: bool = False) -> Real | None:
    """The other operand of an operation as a Real, exactly; ``None`` for a type
    Real does not combine with (the operator then returns NotImplemented).  A
    float, a boolean or an inexact SymPy number raises TypeError, or gives
    ``None`` when ``quiet`` (for ``==``, which must not raise)."""
    if isinstance(value, Real):
        return value
    if isinstance(value, (bool, float)) or (isinstance(value, sympy.Basic) and value.has(sympy.Float)):
        if quiet:
            return None
        kind = "boolean" if isinstance(value, bool) else "float"
        raise TypeError(
            f"a Real does not combine with the {kind} {value!r}: "
            + ("a boolean is not a number" if kind == "boolean" else
               "a float would bring binary rounding into exact arithmetic; convert it "
               "explicitly, e.g. Fraction(repr(x)) for its shortest decimal or Fraction(x) "
               "for its exact binary value")
        )
    if isinstance(value, (int, Fraction)):
        return Real.rational(value)
    if isinstance(value, Decimal):
        if not value.is_finite():
            if quiet:
                return None
            raise InputError(f"a Real does not combine with the non-finite Decimal {value}")
        return Real.rational(Fraction(value))
    if isinstance(value, sympy.Basic) and value.is_number:
        if value.is_Rational:
            return Real.rational(fraction_of(value))
        try:
            enclose_expr(value, 32)
        except (NotImplementedError, PrecisionTooLow):
            if quiet:
                return None
            raise InputError(
                f"a Real combines with real radical SymPy numbers only, got {value!r} "
                "(symnurbs cannot enclose it rigorously)"
            ) from None
        return Real.from_expr(value)
    return None


def _built(x: Real) -> Real:
    return x._value() if isinstance(x, DeferredReal) else x


def _lift(operands: tuple, op, *, zero: bool | None = None) -> Real:
    """``op`` applied to Reals: exactly on rationals, on the exact SymPy forms
    when every operand has one (lazily while a deferred operand is not built),
    and on enclosures otherwise; the enclosures of the result are ``op`` of the
    operands' enclosures (Interval arithmetic) in every case."""
    operands = tuple(x._made if isinstance(x, DeferredReal) and x._made is not None else x for x in operands)
    if all(x._rational is not None for x in operands):
        return Real.rational(op(*[x._rational for x in operands]))

    def enclose(prec: int) -> Interval:
        return op(*[x.enclosure(prec) for x in operands])

    if all(x.is_exact for x in operands):
        if any(isinstance(x, DeferredReal) for x in operands):
            return DeferredReal(lambda: _lift(tuple(_built(x) for x in operands), op), enclose)
        expr = op(*[x.exact for x in operands])
        if expr.is_Rational:
            return Real.rational(fraction_of(expr))
        return Real(exact=expr, enclose=enclose, zero=zero)
    return Real.certified(enclose, zero=zero)


class Real(RealProtocol, LatexDisplay):
    """A real number known exactly, or as a certified limit of intervals.

    ``exact`` is the SymPy value, or ``None`` where the value is delivered only as
    a certified decimal.  ``decimal(digits)`` is correctly rounded and every digit
    is proven; ``enclosure(prec)`` is a rigorous interval.

    A value, not a container: what it is given (``_exact``, ``_exact_fn``,
    ``_enclose``, ``_ratio``, ``_text_fn``) never changes after ``__init__``.
    ``_rational`` and ``_zero`` are what is known of it -- given, or decided
    once later by an exact question (:meth:`settle`: a rounding tie, a zero
    test), unknown → known, never revised.  The ``_memo_`` fields are caches
    of what the value already determines.
    """

    __slots__ = ("_rational", "_exact", "_exact_fn", "_enclose", "_zero", "_ratio", "_text_fn",
                 "_memo_exact", "_memo_rationality")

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
        self._zero = (rational == 0) if rational is not None else zero  # a rational knows whether it is 0
        self._memo_exact: sympy.Expr | None = None  # exact_fn's value, once asked
        self._memo_rationality: tuple | None = None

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
        """The exact value of a :class:`~symnurbs.kernel.radicals.RootSum`."""
        q = value.rational_value()
        if q is not None:
            return cls(rational=q)
        return cls(exact_fn=value.to_sympy, enclose=value.enclose, zero=False, ratio=(value, None),
                   text_fn=value.to_text)

    @classmethod
    def quotient(cls, num, den) -> Real:
        """The exact value num/den of two :class:`~symnurbs.kernel.radicals.RootSum`s (den != 0)."""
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

    # what the number protocol is written against
    _operand = staticmethod(_operand)
    _lift = staticmethod(_lift)

    # views
    @property
    def exact(self) -> sympy.Expr | None:
        if self._rational is not None:
            return to_sympy(self._rational)
        if self._exact is not None:
            return self._exact
        if self._memo_exact is None and self._exact_fn is not None:
            self._memo_exact = self._exact_fn()
        return self._memo_exact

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
        return self._certified(digits=digits)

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
        return self._certified(places=places)

    def _certified(self, *, digits: int | None = None, places: int | None = None) -> str:
        """``digits`` significant digits (or ``places`` decimal places) certified
        from enclosures at rising precision.  For digits, an enclosure that keeps
        containing zero ends in :class:`UndecidedZero`; the first tight enclosure
        that does not certify asks whether the value is exactly the rounding tie
        (then it is that rational, rounded by the documented rule)."""
        tried = precisions(digits) if places is None else precisions(places + 20)
        asked = False

        def attempt(prec: int) -> str | None:
            nonlocal asked
            box = self._enclose(prec)
            if places is None:
                text = certified_decimal(box, digits)
                if text is not None:
                    return text
                if box.contains_zero():
                    if prec >= patience(tried):
                        raise UndecidedZero(max(abs(box.lo), abs(box.hi)), box.prec)
                    return None
            else:
                text = certified_places(box, places)
                if text is not None:
                    return text
            if not asked and tight(box, 2 * tried[0]):
                asked = True
                if self._on_tie(tie_of(box, digits=digits, places=places)):
                    q = self._rational
                    return decimal_of_fraction(q, digits) if places is None else round_places(q, places)
            return None

        return at_rising_precision(
            attempt, precisions=tried, what=f"{digits} significant digits" if places is None else f"{places} decimal places",
            because="the value cannot be separated from a rounding tie")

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
        self.settle(rational=t)
        return True

    # -- the hook for subclasses that decide exactly by their own means ----------
    def settle(self, *, rational: Fraction | None = None, zero: bool | None = None) -> None:
        """Record what an exact decision proved about this value: that it is the
        rational ``rational``, or (``zero``) whether it is zero -- a proven zero
        is the rational 0.  Nothing given records nothing.  The one place where
        what is known of a Real grows after ``__init__`` (a rounding tie, a zero
        test); for the subclasses whose values decide themselves (the
        construction's certified values)."""
        if rational is not None:
            self._rational, self._zero = Fraction(rational), rational == 0
        elif zero is not None:
            if zero:
                self._rational = Fraction(0)
            self._zero = zero

    @property
    def known_zero(self) -> bool | None:
        """Whether the value is zero as far as proven so far (None: undecided); computes nothing."""
        return self._zero

    def __float__(self) -> float:
        """The nearest float (an explicit, inexact conversion): the float both
        ends of an enclosure round to, so rounded once, correctly."""
        if self._rational is not None:
            return float(self._rational)

        def rounded(prec: int) -> float | None:
            box = self.enclosure(prec)
            return float(box.lo) if float(box.lo) == float(box.hi) else None

        nearest = at_rising_precision(rounded, precisions=precisions(17))
        return float(self.decimal(17)) if nearest is None else nearest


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


class DeferredReal(Real):
    """A :class:`Real` known exactly but built lazily (see :meth:`Real.deferred`).

    Everything that needs the exact form (``exact``, ``exact_text``, equality,
    ``is_rational``) builds it once.  Decimals come from the enclosures, with the
    precision raised as for any certified value; the exact form decides only
    the exact questions enclosures cannot: a value whose enclosures keep
    containing zero (it may be zero), or one whose tight enclosure straddles a
    rounding tie (it may be the tie).  Need of precision alone never builds it.
    """

    __slots__ = ("_make", "_made")  # _made: the exact form, once built or decided (a memo)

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
            self.settle(zero=True)
        return zero

    def is_zero(self) -> bool | None:
        if self._made is None:
            separated = at_rising_precision(lambda prec: False if not self._enclose_at(prec).contains_zero() else None,
                                            precisions=precisions(15)[:_DEFERRED_TRIES], decide=self._zero_decided)
            if separated is not None:
                return separated
        return self._value().is_zero()

    def enclosure(self, prec: int) -> Interval:
        return self._enclose_at(prec) if self._made is None else self._made.enclosure(prec)

    def _from_enclosures(self, read: Callable[[Interval], str | None], digits: int,
                         tie: Callable[[Interval], Fraction | None]) -> str | None:
        """The certified text from enclosures along the whole precision ladder, or
        None for the exact form to decide: after ``ZERO_PATIENCE`` enclosures
        containing zero (an exact zero?), or at an enclosure tighter than twice
        the ladder's first precision that still does not certify (a tie?: when
        the value is the tie, it is built as that rational)."""
        if self._made is not None:
            return None
        tried = precisions(digits)

        def attempt(prec: int):
            box = self._enclose_at(prec)
            text = read(box)
            if text is not None:
                return text
            if box.contains_zero():
                if prec >= patience(tried):
                    return _GIVE_UP
            elif tight(box, 2 * tried[0]):
                self._on_tie(tie(box))
                return _GIVE_UP
            return None

        text = at_rising_precision(attempt, precisions=tried)
        return None if text is _GIVE_UP else text

    def _on_tie(self, t: Fraction | None) -> bool:
        if t is None or self._made is not None or not self._equals_rational(t):
            return False
        self.settle(rational=t)
        return True

    def settle(self, *, rational: Fraction | None = None, zero: bool | None = None) -> None:
        """A deferred value proven rational (a zero, a tie) is built as that rational."""
        if zero:
            rational = Fraction(0)
        if rational is not None:
            self._made = Real.rational(rational)

    def decimal(self, digits: int = 15) -> str:
        return self._certify(lambda box: certified_decimal(box, digits), digits,
                             lambda value: value.decimal(digits), lambda box: tie_of(box, digits=digits))

    def decimal_places(self, places: int) -> str:
        return self._certify(lambda box: certified_places(box, places), places + 20,
                             lambda value: value.decimal_places(places), lambda box: tie_of(box, places=places))

    def _certify(self, read, digits: int, exact_text, tie) -> str:
        """Enclosures first; where they keep containing zero, this value's own
        exact zero test (:meth:`_decide_zero`): a zero is exact, a nonzero value
        is refined along the whole ladder; only a tie, or a value without its own
        test, builds the exact form."""
        text = self._from_enclosures(read, digits, tie)
        if text is not None:
            return text
        if self._made is None and self._zero_decided() is False:
            text = at_rising_precision(lambda prec: read(self._enclose_at(prec)), precisions=precisions(digits))
            if text is not None:
                return text
        return exact_text(self._value())

    def exact_text(self) -> str | None:
        return self._value().exact_text()

    def _rational_value(self):
        return self._value()._rational_value()

    def sign(self) -> int:
        return super().sign() if self._made is None else self._made.sign()

