"""Exact arithmetic in the field of the fourth roots of the radicands, for the
values on an irrational path that interval enclosures cannot separate from zero."""

from __future__ import annotations

import time
from fractions import Fraction

import sympy

from .rationals import MPQ, fraction

__all__ = ["RadicalField", "RadicalNumber", "FieldTooLarge"]



class FieldTooLarge(ArithmeticError):
    """The exact construction in a :class:`RadicalField` would take too long (its
    dimension is exponential in the number of primes of the radicands)."""


class RadicalField:
    """Exact arithmetic in Q(p_1^(1/4), ..., p_m^(1/4)) for the primes p_j met so
    far: every number of the construction (chord and centripetal parameters,
    centroid knots, fourth-root weights, and the field operations on them) lies
    in it.  An element is Σ c_k · Π p_j^(e_kj/4) with 0 <= e_kj < 4; these
    monomials are linearly independent over Q (Besicovitch), so the form is
    canonical and the zero test exact.  Used only for the values whose
    enclosures cannot be separated from zero."""

    def __init__(self, budget: int = 4_000_000, seconds: float = 5.0):
        self.primes: list[int] = []
        self._index: dict[int, int] = {}
        # term products left, and the time, before the arithmetic gives up
        self.budget, self.deadline = budget, time.monotonic() + seconds

    def _slot(self, p: int) -> int:
        if p not in self._index:
            self._index[p] = len(self.primes)
            self.primes.append(p)
        return self._index[p]

    def constant(self, q) -> "RadicalNumber":
        q = MPQ(int(q.numerator), int(q.denominator)) if not isinstance(q, int) else MPQ(q, 1)
        return RadicalNumber(self, {(): q} if q else {})

    def root(self, q: Fraction, index: int) -> "RadicalNumber":
        """q^(1/index) for q > 0 and index 1, 2 or 4."""
        if q <= 0:
            raise ValueError(f"radicand must be positive, got {q}")
        step = 4 // index  # exponent units of 1/4 per prime power
        coefficient = MPQ(1)
        key = []
        for n, sign in ((q.numerator, 1), (q.denominator, -1)):
            for p, e in sympy.factorint(int(n)).items():
                total = sign * e * step  # p^(total/4)
                whole, rest = divmod(total, 4)
                coefficient *= MPQ(p) ** whole
                if rest:
                    key.append((self._slot(p), rest))
        return RadicalNumber(self, {tuple(sorted(key)): coefficient})

    def arithmetic(self):
        from .arithmetic import Arithmetic

        return Arithmetic(
            constant=self.constant,
            sqrt=lambda q: self.root(Fraction(q), 2),
            root4=lambda q: self.root(Fraction(q), 4),
        )


def _merge(field: RadicalField, a: tuple, b: tuple):
    """The product of two monomials: (rational factor, monomial)."""
    if not a:
        return 1, b
    if not b:
        return 1, a
    exponents = dict(a)
    factor = 1
    for j, e in b:
        e += exponents.get(j, 0)
        if e >= 4:
            factor *= field.primes[j]
            e -= 4
        if e:
            exponents[j] = e
        else:
            exponents.pop(j, None)
    return factor, tuple(sorted(exponents.items()))


class RadicalNumber:
    """An element of a :class:`RadicalField`: {monomial: rational coefficient}."""

    __slots__ = ("field", "terms")

    def __init__(self, field: RadicalField, terms: dict):
        self.field = field
        self.terms = terms

    def _lift(self, other) -> "RadicalNumber":
        if isinstance(other, RadicalNumber):
            return other
        if isinstance(other, (int, Fraction)) or type(other) is MPQ:
            return self.field.constant(other)
        raise TypeError(f"cannot combine a RadicalNumber with {type(other).__name__}")

    def __add__(self, other):
        other = self._lift(other)
        terms = dict(self.terms)
        for k, c in other.terms.items():
            s = terms.get(k, 0) + c
            if s:
                terms[k] = s
            else:
                terms.pop(k, None)
        return RadicalNumber(self.field, terms)

    __radd__ = __add__

    def __neg__(self):
        return RadicalNumber(self.field, {k: -c for k, c in self.terms.items()})

    def __sub__(self, other):
        return self + (-self._lift(other))

    def __rsub__(self, other):
        return self._lift(other) - self

    def __mul__(self, other):
        if isinstance(other, int) or type(other) is MPQ or isinstance(other, Fraction):
            q = other if type(other) is MPQ else (MPQ(other, 1) if isinstance(other, int)
                                                  else MPQ(other.numerator, other.denominator))
            return RadicalNumber(self.field, {k: c * q for k, c in self.terms.items()} if q else {})
        other = self._lift(other)
        field, terms = self.field, {}
        field.budget -= len(self.terms) * len(other.terms)
        if field.budget < 0 or time.monotonic() > field.deadline:
            raise FieldTooLarge(
                f"exact arithmetic over the fourth roots of {len(field.primes)} primes exceeds its budget"
            )
        for ka, ca in self.terms.items():
            for kb, cb in other.terms.items():
                factor, k = _merge(field, ka, kb)
                s = terms.get(k, 0) + ca * cb * factor
                if s:
                    terms[k] = s
                else:
                    terms.pop(k, None)
        return RadicalNumber(field, terms)

    __rmul__ = __mul__

    def inverse(self) -> "RadicalNumber":
        terms = self.terms
        if not terms:
            raise ZeroDivisionError("RadicalNumber divided by zero")
        if len(terms) == 1:
            (key, c), = terms.items()
            factor = MPQ(1)
            inverse_key = []
            for j, e in key:
                factor /= self.field.primes[j]  # p^(-e/4) = p^((4-e)/4) / p
                inverse_key.append((j, 4 - e))
            return RadicalNumber(self.field, {tuple(inverse_key): factor / c})
        j = next(j for key in terms for j, _ in key)  # a prime present
        exponents = [dict(key).get(j, 0) for key in terms]
        if any(e % 2 for e in exponents):  # α -> -α: the product is even in α
            conjugate = {k: (-c if e % 2 else c) for (k, c), e in zip(terms.items(), exponents)}
        else:  # α² -> -α²: the product is free of α
            conjugate = {k: (-c if e == 2 else c) for (k, c), e in zip(terms.items(), exponents)}
        conjugate = RadicalNumber(self.field, conjugate)
        return conjugate * (self * conjugate).inverse()

    def __truediv__(self, other):
        if isinstance(other, int) or type(other) is MPQ or isinstance(other, Fraction):
            return self * (1 / MPQ(other) if not isinstance(other, Fraction)
                           else MPQ(other.denominator, other.numerator))
        return self * self._lift(other).inverse()

    def __rtruediv__(self, other):
        return self._lift(other) * self.inverse()

    def is_zero(self) -> bool:
        return not self.terms

    def is_point_zero(self) -> bool:  # collocation._is_zero
        return not self.terms

    def __eq__(self, other):
        if isinstance(other, (int, Fraction)) and other == 0:
            return not self.terms
        return NotImplemented

    __hash__ = None

    def rational_value(self) -> Fraction | None:
        if not self.terms:
            return Fraction(0)
        if len(self.terms) == 1 and () in self.terms:
            return fraction(self.terms[()])
        return None
