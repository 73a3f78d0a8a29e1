"""The number protocol of :class:`~symnurbs.kernel.real.Real`: arithmetic,
order, equality, hashing, ``repr`` and the conversion to SymPy.

:class:`RealProtocol` is the base of ``Real``, written against two operations
the value class provides (this module does not import it): ``_operand(x)``,
another operand as a Real, and ``_lift(operands, op)``, an operation applied
to Reals.

* Arithmetic (``+ - * /``, ``**`` with an integer exponent, unary ``-``,
  ``abs``) combines Reals, ints, Fractions, Decimals and real radical SymPy
  numbers exactly: rationals as Fractions, exact values as SymPy expressions,
  and, when an operand is certified-only, a certified Real whose enclosures are
  the interval operation on the operands' enclosures.  Division by a value
  proven zero raises ZeroDivisionError.  A float (or a SymPy Float) is refused
  with a TypeError: it would bring binary rounding into exact arithmetic, so
  the caller converts it explicitly (``Fraction(repr(x))``, ``Fraction(x)``).
  With a SymPy number on the left, SymPy computes with the Real's exact value
  (``_sympy_``) and the result is a SymPy expression; a certified-only Real
  makes SymPy step aside, and the result is a certified Real.
* Order (``< <= > >=``) is proven: enclosures at rising precision, an exact
  zero test only when they cannot separate the values.
* ``==`` is proven equality, ``hash`` agrees with it: a rational value hashes
  like the equal ``Fraction`` (and int), every irrational exact value to one
  constant, a certified-only value (equal only to itself) by identity.  A
  SymPy ``Rational`` equal to a Real does not hash alike (SymPy's own
  ``hash(Rational(1, 2)) != hash(Fraction(1, 2))``), nor does an irrational
  SymPy expression (SymPy hashes structure).
"""

from __future__ import annotations

import operator
from fractions import Fraction

import sympy

from ...errors import CertificationError
from ..decimal_text import decimal_of_fraction, fraction_text
from ..interval import MAX_PRECISION, at_rising_precision
from .convert import exact_is_zero, rational_of_expr
from .decimals import patience, precisions

__all__ = ["CertifiedOnlyError", "RealProtocol"]

#: Enclosure precisions tried before an exact value's exact zero test.
_EXACT_ZERO_AFTER = 2
#: The longest exact text ``repr`` shows in full.
_REPR_LIMIT = 2000
#: The hash of every irrational exact Real (see :meth:`RealProtocol.__hash__`).
_IRRATIONAL_HASH = 0x5EED_1EE7
#: :meth:`RealProtocol._rational_value` of a value known only by its enclosures.
CERTIFIED = object()
#: The answer that ends a precision loop without a result.
_GIVE_UP = object()


class CertifiedOnlyError(CertificationError, sympy.SympifyError):
    """The exact form of a value known only as a certified decimal was asked for
    (``sympy.sympify(x)``).  A ``SympifyError`` too, so that SymPy's operators
    return ``NotImplemented`` and the Real's own (certified) ones take over."""

    def __init__(self, value):
        try:
            shown = f"≈{value.decimal(15)}"
        except CertificationError:
            shown = "<uncertified>"
        message = (
            f"the value {shown} has only a certified decimal, no exact SymPy form: "
            "use .decimal(digits) for a correctly rounded decimal with every digit proven, "
            "or .enclosure(bits) for a rigorous interval"
        )
        Exception.__init__(self, message)
        self.expr, self.base_exc, self.value = value, None, value

    def __str__(self) -> str:
        return self.args[0]


def _integer_exponent(value) -> int | None:
    if isinstance(value, bool):
        return None
    if isinstance(value, int):
        return value
    if isinstance(value, sympy.Integer):
        return int(value)
    if isinstance(value, Fraction) and value.denominator == 1:
        return value.numerator
    if isinstance(value, RealProtocol) and value._rational is not None and value._rational.denominator == 1:
        return value._rational.numerator
    return None


def _check_divisor(x: RealProtocol) -> None:
    """ZeroDivisionError for a divisor proven zero.  An exact divisor is decided
    (see :meth:`RealProtocol.sign`); a certified-only one is only checked for a
    proven zero, its enclosures containing zero otherwise fail at each precision."""
    if x.is_zero() or (x.is_exact and x.sign() == 0):
        raise ZeroDivisionError(f"division by {x!r}, which is exactly zero")


def _compare(a: RealProtocol, b: RealProtocol) -> int:
    """The sign of a - b, proven (rationals directly, otherwise :meth:`RealProtocol.sign`)."""
    if a is b:
        return 0
    if a._rational is not None and b._rational is not None:
        return (a._rational > b._rational) - (a._rational < b._rational)
    return (a - b).sign()


class RealProtocol:
    """The number protocol of Real (see the module docstring)."""

    __slots__ = ()

    # -- what the value class provides -------------------------------------------
    @staticmethod
    def _operand(value, *, quiet: bool = False):
        """The other operand of an operation as a Real, exactly; ``None`` for a
        type Real does not combine with (the operator then returns NotImplemented)."""
        raise NotImplementedError

    @staticmethod
    def _lift(operands: tuple, op, *, zero: bool | None = None):
        """``op`` applied to Reals, exactly where they are exact."""
        raise NotImplementedError

    # -- SymPy -----------------------------------------------------------------
    def _sympy_(self) -> sympy.Expr:
        """``sympy.sympify(x)`` (and ``sympy.Matrix`` of Reals) is the exact value.

        A certified-only value has no exact form: that raises
        :class:`CertifiedOnlyError` (a :class:`CertificationError`, and a
        ``SympifyError`` so that SymPy's operators step aside for the Real's own)."""
        exact = self.exact
        if exact is not None:
            return exact
        if self._zero:
            return sympy.Integer(0)
        raise CertifiedOnlyError(self)

    # -- exact rationality, equality and hashing -------------------------------
    def _rational_value(self):
        """The value as a Fraction if it is rational, ``None`` if it is proven (or,
        for a SymPy expression that ``simplify`` does not reduce to a rational,
        taken as) irrational, ``CERTIFIED`` if only enclosures are known.
        Decided once (memoised); ``==`` and ``hash`` both go through it, so they agree."""
        if self._memo_rationality is None:  # decided once: a hash never changes
            self._memo_rationality = (self._decide_rational(),)
        return self._memo_rationality[0]

    def _decide_rational(self):
        if self._rational is not None:
            return self._rational
        if self.is_zero():  # a certified value may prove itself zero (exactly, or as a point interval)
            return Fraction(0)
        if self._ratio is not None:
            # from_root_sum / quotient turned every rational RootSum value into a
            # rational Real; the rest are irrational (the fourth roots of distinct
            # classes are linearly independent over Q)
            return None
        if not self.is_exact:
            return CERTIFIED
        return rational_of_expr(self.exact)

    def __eq__(self, other) -> bool:
        """Proven equality.  A rational compares by value; two irrational exact
        values are equal when their difference is proven zero.  A certified-only
        value (no exact form) equals only itself: enclosures can separate two
        numbers but never prove them equal."""
        if self is other:
            return True
        o = self._operand(other, quiet=True)
        if o is None:
            return NotImplemented
        if self._rational is None or o._rational is None:
            # separated at 64 bits: unequal, without an exact form
            if at_rising_precision(lambda prec: _separated(self.enclosure(prec), o.enclosure(prec)),
                                   precisions=(64,)):
                return False
        a, b = self._rational_value(), o._rational_value()
        if a is CERTIFIED or b is CERTIFIED:
            return False
        if a is not None or b is not None:
            return a == b
        try:
            return _compare(self, o) == 0
        except CertificationError:
            return False

    def __hash__(self) -> int:
        """Consistent with ``==``: a rational value hashes like the ``Fraction``
        (so like an equal int: ``hash(Real(7)) == hash(7)``); every irrational
        exact value hashes to one constant (equality of irrationals is decided
        by value, and no cheap canonical form exists); a certified-only value,
        equal only to itself, hashes by identity."""
        value = self._rational_value()
        if value is CERTIFIED:
            return object.__hash__(self)
        if value is None:
            return _IRRATIONAL_HASH
        return hash(value)

    # -- sign and order --------------------------------------------------------
    def sign(self) -> int:
        """-1, 0 or +1, proven: enclosures at rising precision, the exact zero
        test of an exact value only when they cannot separate it from zero.

        Raises :class:`CertificationError` for a certified-only value that its
        enclosures cannot separate from zero (it may be exactly zero)."""
        if self._rational is not None:
            return (self._rational > 0) - (self._rational < 0)
        if self._zero:
            return 0
        tried = precisions(0)
        last = [None]  # the last enclosure (None where its precision was too low)

        def attempt(prec: int):
            last[0] = None
            box = last[0] = self.enclosure(prec)
            if box.sign() is not None:
                return box.sign()
            if prec >= patience(tried) and not self.is_exact:
                return _GIVE_UP
            return None

        def exact_zero():
            return 0 if self.is_exact and self._exact_is_zero() else None

        s = at_rising_precision(attempt, precisions=tried, decide=exact_zero, decide_after=_EXACT_ZERO_AFTER)
        if s is not None and s is not _GIVE_UP:
            return s
        if self.is_zero():
            return 0
        box = last[0]
        if box is not None and box.contains_zero():
            bound = max(abs(box.lo), abs(box.hi))
            error = CertificationError(
                f"cannot decide the sign of {self!r}: |x| <= {decimal_of_fraction(bound, 3)} "
                f"at {box.prec} bits (it may be exactly zero)"
            )
            error.bound = bound
            raise error
        raise CertificationError(f"cannot decide the sign of {self!r} within {MAX_PRECISION} bits")

    def _exact_is_zero(self) -> bool:
        return exact_is_zero(self.exact)

    def _order(self, other, test):
        o = self._operand(other)
        if o is None:
            return NotImplemented
        return test(_compare(self, o))

    def __lt__(self, other):
        return self._order(other, lambda c: c < 0)

    def __le__(self, other):
        return self._order(other, lambda c: c <= 0)

    def __gt__(self, other):
        return self._order(other, lambda c: c > 0)

    def __ge__(self, other):
        return self._order(other, lambda c: c >= 0)

    # -- arithmetic ------------------------------------------------------------
    # Operands: Reals, ints, Fractions, Decimals and real SymPy numbers, exactly.
    # A float (or a SymPy Float) is refused with a TypeError: it would bring
    # binary rounding into exact arithmetic; convert it explicitly.
    def _binary(self, other, op, reflected=False):
        o = self._operand(other)
        if o is None:
            return NotImplemented
        a, b = (o, self) if reflected else (self, o)
        if a is b and op is operator.sub:
            return self._operand(0)  # x - x is exactly zero, even for a certified-only x
        if op is operator.truediv:
            _check_divisor(b)
        return self._lift((a, b), op)

    def __add__(self, other):
        return self._binary(other, operator.add)

    def __radd__(self, other):
        return self._binary(other, operator.add, True)

    def __sub__(self, other):
        return self._binary(other, operator.sub)

    def __rsub__(self, other):
        return self._binary(other, operator.sub, True)

    def __mul__(self, other):
        return self._binary(other, operator.mul)

    def __rmul__(self, other):
        return self._binary(other, operator.mul, True)

    def __truediv__(self, other):
        return self._binary(other, operator.truediv)

    def __rtruediv__(self, other):
        return self._binary(other, operator.truediv, True)

    def __pow__(self, exponent):
        n = _integer_exponent(exponent)
        if n is None:
            return NotImplemented
        if n == 0:
            return self._operand(1)
        if n < 0:
            _check_divisor(self)
        return self._lift((self,), lambda x: x**n, zero=True if self._zero else None)

    def __rpow__(self, base):
        n = _integer_exponent(self)
        o = self._operand(base)
        if n is None or o is None:
            return NotImplemented
        return o**n

    def __neg__(self):
        return self._lift((self,), operator.neg, zero=self._zero)

    def __pos__(self):
        return self

    def __abs__(self):
        if self._rational is not None:
            return self._operand(abs(self._rational))
        if self._zero:
            return self
        if self.is_exact:
            return self if self.sign() >= 0 else -self
        return self._lift((self,), abs)  # certified-only: the absolute value of its enclosures

    # -- display ---------------------------------------------------------------
    def __repr__(self) -> str:
        """``Real(7)``, ``Real(sqrt(2)/2)``: the exact value where there is one;
        ``Real(≈1.23456789012346)`` (15 certified digits) for a certified-only value."""
        if self._rational is not None:
            return f"Real({fraction_text(self._rational)})"
        if self.is_exact:
            try:
                text = self.exact_text()
            except ValueError:  # SymPy's printer hit the int-string limit
                return f"Real({self._approx()}, exact form beyond the int-string limit: see .exact)"
            if len(text) <= _REPR_LIMIT:
                return f"Real({text})"
            return f"Real({self._approx()}, exact form of {len(text)} characters: see .exact_text())"
        if self._zero:
            return "Real(0)"
        return f"Real({self._approx()})"

    def _approx(self) -> str:
        try:
            return f"≈{self.decimal(15)}"
        except CertificationError:
            return "<uncertified>"


def _separated(x, y) -> bool | None:
    """True where two enclosures do not overlap (None: they may be equal)."""
    return True if (x < y or x > y) else None
