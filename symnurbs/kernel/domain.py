"""Number domains: the kinds of numbers the construction's generic algorithms
run on, named and passed explicitly (in the style of SymPy's polys domains), so
that an algorithm never asks what kind of number it holds.

A :class:`Domain` gives its ``zero`` and ``one``, ``convert`` (a rational into
the domain), ``is_zero`` (an element that is zero for certain) and the
arithmetic ``add``, ``sub``, ``mul``, ``quo`` (the elements' own operators),
and says whether it is ``exact``: an exact domain decides ``is_zero`` exactly;
an inexact one (:class:`Intervals`) holds enclosures, where ``is_zero`` is true
only for the point 0, a system is solved by the verified solve rather than by
elimination, and results are formed on first use.

* :data:`QQ` -- the rationals, in the fastest rational type
  (:data:`~symnurbs.kernel.rationals.MPQ`), and :data:`FRACTIONS`, as ``Fraction``;
* :data:`EX` -- exact SymPy numbers (radical expressions);
* :class:`RootSums` -- Q-combinations of fourth roots over one
  :class:`~symnurbs.kernel.radicals.RootBasis` (rationals are elements too);
* :class:`RadicalNumbers` -- one :class:`~symnurbs.kernel.radical_field.RadicalField`;
* :class:`Intervals` -- outward-rounded intervals at one precision.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import sympy

from .interval import Interval
from .radical_field import RadicalField, RadicalNumber
from .radicals import RootBasis, RootSum
from .rationals import MPQ, mpq

__all__ = ["Domain", "QQ", "FRACTIONS", "EX", "RootSums", "RadicalNumbers", "Intervals"]


class Domain:
    """A number domain: ``zero``, ``one``, ``convert``, ``is_zero``, the arithmetic."""

    name = "domain"
    #: whether ``is_zero`` is exact (False: enclosures, solved by the verified solve)
    exact = True
    zero: Any
    one: Any

    def convert(self, q: Fraction | int) -> Any:
        """The rational q as an element."""
        raise NotImplementedError

    def is_zero(self, x) -> bool:
        """Whether the element x is zero for certain (exact domains: exactly)."""
        return x == 0

    @staticmethod
    def add(a, b):
        return a + b

    @staticmethod
    def sub(a, b):
        return a - b

    @staticmethod
    def mul(a, b):
        return a * b

    @staticmethod
    def quo(a, b):
        return a / b

    def __repr__(self) -> str:
        return self.name


class _Rationals(Domain):
    name = "QQ"

    def __init__(self):
        self.zero, self.one = MPQ(0), MPQ(1)

    def convert(self, q):
        return mpq(q)


class _Fractions(Domain):
    name = "QQ[Fraction]"

    def __init__(self):
        self.zero, self.one = Fraction(0), Fraction(1)

    def convert(self, q):
        return Fraction(q)


class _SymPyNumbers(Domain):
    name = "EX"

    def __init__(self):
        self.zero, self.one = sympy.S.Zero, sympy.S.One

    def convert(self, q):
        q = Fraction(q)
        return sympy.Rational(q.numerator, q.denominator)


#: The rationals (MPQ, with Fractions and ints as elements too).
QQ = _Rationals()
#: The rationals as ``fractions.Fraction`` (the exact inputs of the zero tests).
FRACTIONS = _Fractions()
#: Exact SymPy numbers; ``is_zero`` is SymPy's structural ``== 0`` (canonical rationals).
EX = _SymPyNumbers()


class RootSums(Domain):
    """Q-combinations of the fourth roots of one :class:`RootBasis` (its rationals included)."""

    name = "QQ<root4>"

    def __init__(self, basis: RootBasis):
        self.basis = basis
        self.zero, self.one = basis.zero(), basis.constant(Fraction(1))

    def convert(self, q):
        return self.basis.constant(Fraction(q))

    def is_zero(self, x) -> bool:
        return x.is_zero() if isinstance(x, RootSum) else x == 0


class RadicalNumbers(Domain):
    """The numbers of one :class:`RadicalField` (exact, for zero decisions on irrational paths)."""

    name = "QQ<radicals>"

    def __init__(self, field: RadicalField):
        self.field = field
        self.zero, self.one = field.constant(Fraction(0)), field.constant(Fraction(1))

    def convert(self, q):
        return self.field.constant(Fraction(q))

    def is_zero(self, x) -> bool:
        return x.is_zero() if isinstance(x, RadicalNumber) else x == 0


class Intervals(Domain):
    """Intervals at ``prec`` bits: ``is_zero`` is the point 0 only."""

    exact = False

    def __init__(self, prec: int):
        self.prec = prec
        self.name = f"RR_{prec}"
        self.zero, self.one = Interval.enclose(0, prec), Interval.enclose(1, prec)

    def convert(self, q):
        return Interval.enclose(q, self.prec)

    def is_zero(self, x) -> bool:
        return x.is_point_zero()
