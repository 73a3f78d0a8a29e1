"""Exact arithmetic in the field of the fourth roots of the radicands, for the
values on an irrational path that interval enclosures cannot separate from zero.

The field is Q(b_1^(1/4), …, b_k^(1/4)) over a *coprime base*: integers b_j > 1,
pairwise coprime, none a perfect square, such that every radicand met so far is
a product of their powers (a gcd-free basis, Bach–Driscoll–Shallit).  Then no
product Π b_j^(e_j) with 0 <= e_j < 4, not all zero, is a fourth power, so by
Mordell's theorem (1953, on real radicals) the monomials Π b_j^(e_j/4) are a
basis of the field over Q: an element Σ c_m·m is canonical and its zero test
exact.  The base is refined by gcds alone as radicands arrive, never by factoring
(which is unbounded on the 60-digit radicands of near-coincident data); a refined
base rewrites the elements made before it on their next use.

The cost is bounded by a budget of word products: a product of two elements
costs (terms × terms) × (1 + the words of their largest coefficients), counted
the same on every machine, so whether a decision is reached never depends on
the machine's speed, and a decision out of reach is given up within seconds.
"""

from __future__ import annotations

from fractions import Fraction
from math import gcd, isqrt

from .rationals import MPQ, fraction

__all__ = ["RadicalField", "RadicalNumber", "FieldTooLarge", "coprime_base"]


class FieldTooLarge(ArithmeticError):
    """The exact arithmetic in a :class:`RadicalField` went beyond its budget of
    term products (the dimension is exponential in the size of the base)."""


def coprime_base(numbers) -> list[int]:
    """Pairwise coprime integers > 1, none a perfect square, of which every one
    of ``numbers`` (positive integers) is a product of powers."""
    base: list[int] = []
    todo = [x for x in numbers if x > 1]
    while todo:
        y = todo.pop()
        if y == 1:
            continue
        root = isqrt(y)
        if root * root == y:
            todo.append(root)
            continue
        for i, b in enumerate(base):
            g = gcd(y, b)
            if g > 1:
                if g == y == b:
                    break
                base.pop(i)
                todo.extend((g, b // g, y // g))
                break
        else:
            base.append(y)
    return base


def _valuations(n: int, base: list[int]) -> dict[int, int] | None:
    """{index: exponent} with n = Π base[index]^exponent, or None if n has a
    factor outside the base."""
    out = {}
    for j, b in enumerate(base):
        e = 0
        while n % b == 0:
            n //= b
            e += 1
        if e:
            out[j] = e
        if n == 1:
            break
    return out if n == 1 else None


class RadicalField:
    """Exact arithmetic over the fourth roots of a coprime base (module docstring):
    every number of the construction (chord and centripetal parameters, centroid
    knots, fourth-root weights, and the field operations on them) lies in it.
    Used only for the values whose enclosures cannot be separated from zero."""

    def __init__(self, budget: int = 20_000_000):
        self.base: list[int] = []  # the base integer of each slot (retired slots keep theirs)
        self._live: dict[int, int] = {}  # base integer -> its slot, for the current base
        self._rules: dict[int, tuple[tuple[int, int], ...]] = {}  # retired slot -> ((slot, multiplicity), ...)
        self.version = 0
        self.budget = budget  # word products left before the arithmetic gives up

    @property
    def primes(self) -> list[int]:
        """The base integers by slot (the name of the former prime base)."""
        return self.base

    def _refine(self, n: int) -> None:
        """Make the base cover n, splitting base elements by gcds where needed."""
        live = list(self._live)
        if _valuations(n, live) is not None:
            return
        refined = coprime_base(live + [n])
        changed = False
        for b in refined:
            if b not in self._live:
                self._live[b] = len(self.base)
                self.base.append(b)
        for b in live:
            if b in refined:
                continue
            slot = self._live.pop(b)
            parts = _valuations(b, refined)
            self._rules[slot] = tuple((self._live[refined[j]], e) for j, e in parts.items())
            changed = True
        if changed:
            self.version += 1

    def rewrite(self, terms: dict, version: int) -> dict:
        """``terms`` of an element made at ``version``, over the current base."""
        if version == self.version:
            return terms
        out: dict = {}
        for key, c in terms.items():
            exponents: dict[int, int] = {}
            stack = list(key)
            while stack:
                slot, e = stack.pop()
                rule = self._rules.get(slot)
                if rule is None:
                    exponents[slot] = exponents.get(slot, 0) + e
                else:
                    stack.extend((s, e * m) for s, m in rule)
            factor, new_key = MPQ(1), []
            for slot, e in exponents.items():
                whole, rest = divmod(e, 4)
                if whole:
                    factor *= MPQ(self.base[slot]) ** whole
                if rest:
                    new_key.append((slot, rest))
            new_key = tuple(sorted(new_key))
            value = out.get(new_key, 0) + c * factor
            if value:
                out[new_key] = value
            else:
                out.pop(new_key, None)
        return out

    def constant(self, q) -> "RadicalNumber":
        q = MPQ(int(q.numerator), int(q.denominator)) if not isinstance(q, int) else MPQ(q, 1)
        return RadicalNumber(self, {(): q} if q else {})

    def root(self, q: Fraction, index: int) -> "RadicalNumber":
        """q^(1/index) for q > 0 and index 1, 2 or 4."""
        q = Fraction(q)
        if q <= 0:
            raise ValueError(f"radicand must be positive, got {q}")
        step = 4 // index  # exponent units of 1/4 per power of a base element
        for n in (q.numerator, q.denominator):
            self._refine(int(n))
        live = list(self._live)
        coefficient = MPQ(1)
        key = []
        for n, sign in ((q.numerator, 1), (q.denominator, -1)):
            for j, e in _valuations(int(n), live).items():
                whole, rest = divmod(sign * e * step, 4)  # b^(total/4)
                coefficient *= MPQ(live[j]) ** whole
                if rest:
                    key.append((self._live[live[j]], rest))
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


def _bits(x: "RadicalNumber") -> int:
    """The bits of the largest coefficient of x (numerator and denominator)."""
    return max((c.numerator.bit_length() + c.denominator.bit_length() for c in x.terms.values()), default=0)


class RadicalNumber:
    """An element of a :class:`RadicalField`: {monomial: rational coefficient}."""

    __slots__ = ("field", "_terms", "_version")

    def __init__(self, field: RadicalField, terms: dict):
        self.field = field
        self._terms = terms
        self._version = field.version

    @property
    def terms(self) -> dict:
        """{monomial: coefficient} over the field's current base."""
        if self._version != self.field.version:
            self._terms = self.field.rewrite(self._terms, self._version)
            self._version = self.field.version
        return self._terms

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
        field.budget -= len(self.terms) * len(other.terms) * (1 + (_bits(self) + _bits(other)) // 64)
        if field.budget < 0:
            raise FieldTooLarge(
                f"exact arithmetic over the fourth roots of {len(field._live)} coprime base numbers "
                "exceeds its budget of word products"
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
