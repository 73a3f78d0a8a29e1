"""Rigorous interval arithmetic with explicit precision.

A thin immutable wrapper over mpmath's interval kernels (``mpmath.libmp.libmpi``),
which round every endpoint outward.  Unlike ``mpmath.iv`` it keeps no global
precision: each :class:`Interval` carries the precision, in bits, that its
operations use.  Operands may be other intervals, ints or ``Fraction``s; exact
operands are enclosed at the interval's precision.

Division by an interval that contains zero raises :class:`PrecisionTooLow`: the
caller raises the precision and tries again (symnurbs divides only by quantities
that are provably nonzero, so this always ends).
"""

from __future__ import annotations

from fractions import Fraction

from typing import Callable, Iterable, TypeVar

from mpmath.libmp import from_int, libmpi, mpf_cmp, mpf_sign, to_rational

from ..errors import CertificationError

__all__ = ["Interval", "PrecisionTooLow", "MAX_PRECISION", "ladder", "at_rising_precision"]

T = TypeVar("T")

#: The highest working precision, in bits, any certification tries.
MAX_PRECISION = 1 << 14


def ladder(start: int, stop: int = MAX_PRECISION, factor: int = 2) -> tuple[int, ...]:
    """Working precisions to try in turn: ``start``, ``start·factor``, … up to ``stop``.

    >>> ladder(64, 4096, factor=4)
    (64, 256, 1024, 4096)
    """
    steps = []
    prec = start
    while prec <= stop:
        steps.append(prec)
        prec *= factor
    return tuple(steps)


def at_rising_precision(
    compute: Callable[[int], T | None],
    *,
    start: int = 64,
    precisions: Iterable[int] | None = None,
    decide: Callable[[], T | None] | None = None,
    decide_after: int | None = None,
    what: str | None = None,
    because: str | None = None,
) -> T | None:
    """The one precision loop of every certification: the first answer of
    ``compute(prec)`` at rising working precisions, then the value's own exact
    decision.

    The precisions are ``ladder(start)`` (or the ``precisions`` given).
    ``compute(prec)`` returns its answer, or ``None`` where that precision does
    not settle it; a computation that loses too much (:class:`PrecisionTooLow`)
    counts as ``None``.  ``decide()`` -- the exact decision (a zero test) that
    enclosures cannot make -- is asked once: after ``decide_after`` precisions,
    or when the ladder ends; an answer that is not ``None`` is returned.
    Without an answer: a :class:`CertificationError` naming ``what`` (and
    ``because``), or ``None`` when ``what`` is None.

    >>> at_rising_precision(lambda prec: prec if prec >= 200 else None)
    256
    >>> at_rising_precision(lambda prec: None, precisions=(64, 128), decide=lambda: "exact")
    'exact'
    """
    tried = ladder(start) if precisions is None else precisions
    if decide is None:  # (the common case, kept lean: every certified decimal passes here)
        for prec in tried:
            try:
                answer = compute(prec)
            except PrecisionTooLow:
                continue
            if answer is not None:
                return answer
        return _without_answer(what, because)
    asked = False
    for count, prec in enumerate(tried, 1):
        try:
            answer = compute(prec)
        except PrecisionTooLow:
            answer = None
        if answer is not None:
            return answer
        if not asked and count == decide_after:
            asked, answer = True, decide()
            if answer is not None:
                return answer
    if not asked:
        answer = decide()
        if answer is not None:
            return answer
    return _without_answer(what, because)


def _without_answer(what: str | None, because: str | None) -> None:
    if what is not None:
        reason = f": {because}" if because else ""
        raise CertificationError(f"could not certify {what} within {MAX_PRECISION} bits{reason}")
    return None


_ZERO = from_int(0)


class PrecisionTooLow(ArithmeticError):
    """An interval computation lost too much precision to go on (for instance a
    divisor interval containing zero)."""


def _exact(value: int | Fraction, prec: int) -> tuple:
    if isinstance(value, int):
        m = from_int(value)
        return (m, m)
    num = from_int(value.numerator)
    den = from_int(value.denominator)
    return libmpi.mpi_div((num, num), (den, den), prec)


def _to_fraction(mpf_value: tuple) -> Fraction:
    p, q = to_rational(mpf_value)
    return Fraction(p, q)


class Interval:
    """A closed real interval [lo, hi] with outward-rounded arithmetic."""

    __slots__ = ("_mpi", "prec")

    def __init__(self, mpi: tuple, prec: int):
        self._mpi = mpi
        self.prec = prec

    @classmethod
    def enclose(cls, value: int | Fraction, prec: int) -> Interval:
        """The tightest interval at ``prec`` bits around an exact rational."""
        return cls(_exact(value, prec), prec)

    # -- arithmetic -------------------------------------------------------
    def _other(self, other) -> tuple | None:
        if isinstance(other, Interval):
            return other._mpi
        if isinstance(other, (int, Fraction)) and not isinstance(other, bool):
            return _exact(other, self.prec)
        return None

    def __add__(self, other):
        o = self._other(other)
        if o is None:
            return NotImplemented
        return Interval(libmpi.mpi_add(self._mpi, o, self.prec), self.prec)

    __radd__ = __add__

    def __sub__(self, other):
        o = self._other(other)
        if o is None:
            return NotImplemented
        return Interval(libmpi.mpi_sub(self._mpi, o, self.prec), self.prec)

    def __rsub__(self, other):
        o = self._other(other)
        if o is None:
            return NotImplemented
        return Interval(libmpi.mpi_sub(o, self._mpi, self.prec), self.prec)

    def __mul__(self, other):
        o = self._other(other)
        if o is None:
            return NotImplemented
        return Interval(libmpi.mpi_mul(self._mpi, o, self.prec), self.prec)

    __rmul__ = __mul__

    def __truediv__(self, other):
        o = self._other(other)
        if o is None:
            return NotImplemented
        _check_divisor(o)
        return Interval(libmpi.mpi_div(self._mpi, o, self.prec), self.prec)

    def __rtruediv__(self, other):
        o = self._other(other)
        if o is None:
            return NotImplemented
        _check_divisor(self._mpi)
        return Interval(libmpi.mpi_div(o, self._mpi, self.prec), self.prec)

    def __neg__(self):
        return Interval(libmpi.mpi_neg(self._mpi), self.prec)

    def __abs__(self):
        return Interval(libmpi.mpi_abs(self._mpi, self.prec), self.prec)

    def __pow__(self, exponent: int):
        if not isinstance(exponent, int):
            return NotImplemented
        if exponent < 0:
            return 1 / (self ** (-exponent))
        return Interval(libmpi.mpi_pow_int(self._mpi, exponent, self.prec), self.prec)

    def sqrt(self) -> Interval:
        lo, _ = self._mpi
        if mpf_sign(lo) < 0:
            raise PrecisionTooLow("square root of an interval reaching below zero")
        return Interval(libmpi.mpi_sqrt(self._mpi, self.prec), self.prec)

    # -- inspection -------------------------------------------------------
    @property
    def mpi(self) -> tuple:
        """The endpoints as mpmath's raw ``(lo, hi)`` pair (for kernels that work on them directly)."""
        return self._mpi

    @property
    def lo(self) -> Fraction:
        return _to_fraction(self._mpi[0])

    @property
    def hi(self) -> Fraction:
        return _to_fraction(self._mpi[1])

    def is_point_zero(self) -> bool:
        lo, hi = self._mpi
        return lo == _ZERO and hi == _ZERO

    def contains_zero(self) -> bool:
        lo, hi = self._mpi
        return mpf_sign(lo) <= 0 <= mpf_sign(hi)

    def sign(self) -> int | None:
        """+1 or -1 if the whole interval is on one side of zero, 0 if it is the
        point zero, ``None`` if undecided."""
        lo, hi = self._mpi
        if mpf_sign(lo) > 0:
            return 1
        if mpf_sign(hi) < 0:
            return -1
        if lo == _ZERO and hi == _ZERO:
            return 0
        return None

    def __lt__(self, other: Interval) -> bool:
        """Certainly less: every point of self is below every point of other."""
        return mpf_cmp(self._mpi[1], other._mpi[0]) < 0

    def __gt__(self, other: Interval) -> bool:
        return mpf_cmp(self._mpi[0], other._mpi[1]) > 0

    def mid(self) -> float:
        return float((self.lo + self.hi) / 2)

    def __float__(self) -> float:
        return self.mid()

    def __repr__(self) -> str:
        return f"Interval({libmpi.mpi_str(self._mpi, 20)}, prec={self.prec})"


def _check_divisor(mpi: tuple) -> None:
    lo, hi = mpi
    if mpf_sign(lo) <= 0 <= mpf_sign(hi):
        raise PrecisionTooLow("division by an interval containing zero")
