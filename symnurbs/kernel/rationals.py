"""The fastest exact rational type at hand, for the inner loops of the rational
paths.

It is SymPy's ground type for the domain QQ: ``gmpy2.mpq`` when gmpy2 is
installed (``pip install symnurbs[fast]``), else
SymPy's pure-Python ``PythonMPQ``, which is leaner than ``fractions.Fraction``.
Values cross back to ``Fraction`` and SymPy numbers only at the edges, without a
second normalisation (every type here keeps its values in lowest terms).
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy
from sympy.polys.domains import QQ as _QQ

__all__ = ["MPQ", "mpq", "coprime", "fraction", "rational", "gcd"]

MPQ = _QQ.dtype


def _integer_gcd():
    """The gcd of two Python ints by GMP when SymPy's ground types are gmpy2's
    (about 2× CPython's at 20,000 bits), as a Python int; CPython's own otherwise."""
    if _QQ.dtype.__module__.startswith("gmpy2"):
        import gmpy2

        return lambda a, b: int(gmpy2.gcd(a, b))
    return math.gcd


#: gcd(a, b) of two ints, an int (see :func:`_integer_gcd`).
gcd = _integer_gcd()


def mpq(value: Fraction | int) -> MPQ:
    if isinstance(value, int):
        return MPQ(value, 1)
    return MPQ(value.numerator, value.denominator)


if hasattr(Fraction, "_from_coprime_ints"):  # Python >= 3.12
    def coprime(n: int, d: int) -> Fraction:
        """n/d as a Fraction, for coprime n and d > 0 (no normalisation)."""
        return Fraction._from_coprime_ints(n, d)
else:
    def coprime(n: int, d: int) -> Fraction:
        """n/d as a Fraction, for coprime n and d > 0 (no normalisation)."""
        return Fraction(n, d, _normalize=False)


def fraction(value) -> Fraction:
    """The ``Fraction`` of an MPQ (already in lowest terms, positive denominator)."""
    return coprime(int(value.numerator), int(value.denominator))


def rational(value) -> sympy.Rational:
    """The SymPy ``Rational`` of an MPQ."""
    return sympy.Rational(int(value.numerator), int(value.denominator))
