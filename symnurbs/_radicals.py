"""Exact arithmetic in the Q-span of fourth roots of positive rationals.

Centroid weights are w_i = r_i^(1/4) with r_i = |Q_i T|^2 rational (Def. 13).  On
rational parameter and knot vectors every later quantity -- homogeneous control
points w_i·P_i, the coefficients of Σ N_i(u) w_i and of Σ N_i(u) w_i P_i -- is a
Q-linear combination of the weights (DESIGN.md, number policy).  This module keeps
such combinations exactly and canonically.

Canonical form: the radicands are grouped into classes whose members differ by a
rational fourth power (r = t^4·s with t rational), one representative ``s`` per
class.  By Besicovitch's theorem (fourth roots of positive rationals whose pairwise
ratios are not rational fourth powers are linearly independent over Q), a
combination Σ c_s s^(1/4) over distinct classes is zero exactly when every c_s is
zero, so equality and zero tests are exact.
"""

from __future__ import annotations

from fractions import Fraction

import sympy
from sympy import integer_nthroot

from ._interval import Interval

__all__ = ["RootBasis", "RootSum"]

_SMALL_PRIMES = (2, 3, 5, 7, 11, 13, 17, 19, 23, 29)


def _fourth_root(n: int) -> int | None:
    root, exact = integer_nthroot(n, 4)
    return int(root) if exact else None


def _signature(r: Fraction) -> tuple[int, ...]:
    """Exponents mod 4 of small primes: equal for radicands of one class."""
    sig = []
    for p in _SMALL_PRIMES:
        e = 0
        for part, s in ((r.numerator, 1), (r.denominator, -1)):
            while part % p == 0:
                part //= p
                e += s
        sig.append(e % 4)
    return tuple(sig)


class RootBasis:
    """The representatives s_k of the radicand classes met so far."""

    def __init__(self):
        self.representatives: list[Fraction] = []
        self._buckets: dict[tuple[int, ...], list[int]] = {}
        self._roots: dict[int, list[Interval]] = {}

    def classify(self, r: Fraction) -> tuple[int, Fraction]:
        """``(k, t)`` with r = t^4 · s_k, adding a class if r starts a new one."""
        if r <= 0:
            raise ValueError(f"radicand must be positive, got {r}")
        bucket = self._buckets.setdefault(_signature(r), [])
        for k in bucket:
            ratio = r / self.representatives[k]
            num, den = _fourth_root(ratio.numerator), _fourth_root(ratio.denominator)
            if num is not None and den is not None:
                return k, Fraction(num, den)
        self.representatives.append(r)
        bucket.append(len(self.representatives) - 1)
        return len(self.representatives) - 1, Fraction(1)

    def root(self, r: Fraction) -> RootSum:
        """The element r^(1/4)."""
        k, t = self.classify(r)
        return RootSum(self, {k: t})

    def constant(self, q: Fraction) -> RootSum:
        return self.root(Fraction(1)) * q if q else RootSum(self, {})

    def zero(self) -> RootSum:
        return RootSum(self, {})

    def enclose_root(self, k: int, prec: int) -> Interval:
        roots = self._roots.setdefault(prec, [])
        while len(roots) <= k:
            s = self.representatives[len(roots)]
            roots.append(Interval.enclose(s, prec).sqrt().sqrt())
        return roots[k]


class RootSum:
    """Σ_k c_k · s_k^(1/4), rational c_k, over a :class:`RootBasis`."""

    __slots__ = ("basis", "terms")

    def __init__(self, basis: RootBasis, terms: dict[int, Fraction]):
        self.basis = basis
        self.terms = terms  # never mutated after construction; no zero values

    def __add__(self, other: RootSum) -> RootSum:
        if not isinstance(other, RootSum):
            return NotImplemented
        terms = dict(self.terms)
        for k, c in other.terms.items():
            v = terms.get(k, 0) + c
            if v:
                terms[k] = v
            else:
                terms.pop(k, None)
        return RootSum(self.basis, terms)

    def __neg__(self) -> RootSum:
        return RootSum(self.basis, {k: -c for k, c in self.terms.items()})

    def __sub__(self, other: RootSum) -> RootSum:
        if not isinstance(other, RootSum):
            return NotImplemented
        return self + (-other)

    def __mul__(self, q) -> RootSum:
        if not isinstance(q, (int, Fraction)):
            return NotImplemented
        if not q:
            return RootSum(self.basis, {})
        return RootSum(self.basis, {k: c * q for k, c in self.terms.items()})

    __rmul__ = __mul__

    def __truediv__(self, q) -> RootSum:
        if not isinstance(q, (int, Fraction)):
            return NotImplemented
        return RootSum(self.basis, {k: c / q for k, c in self.terms.items()})

    def is_zero(self) -> bool:
        return not self.terms

    def __eq__(self, other) -> bool:
        if isinstance(other, RootSum):
            return self.basis is other.basis and self.terms == other.terms
        return NotImplemented

    __hash__ = None

    def rational_value(self) -> Fraction | None:
        """The value if it is rational (only the class of 1 present), else None."""
        if not self.terms:
            return Fraction(0)
        if len(self.terms) == 1:
            (k, c), = self.terms.items()
            if self.basis.representatives[k] == 1:
                return c
        return None

    def to_sympy(self) -> sympy.Expr:
        reps = self.basis.representatives
        quarter = sympy.Rational(1, 4)
        return sympy.Add(*[
            sympy.Rational(c.numerator, c.denominator)
            * sympy.Pow(sympy.Rational(reps[k].numerator, reps[k].denominator), quarter)
            for k, c in sorted(self.terms.items())
        ])

    def to_text(self) -> str:
        """The exact value as a string that ``sympy.sympify`` parses back, built
        without SymPy (its printer is slow on long radical sums)."""
        if not self.terms:
            return "0"
        reps = self.basis.representatives
        parts = []
        for k, c in sorted(self.terms.items()):
            s = reps[k]
            parts.append(f"({c})" if s == 1 else f"({c})*({s})**(1/4)")
        return " + ".join(parts)

    def enclose(self, prec: int) -> Interval:
        total = Interval.enclose(0, prec)
        for k, c in self.terms.items():
            total = total + self.basis.enclose_root(k, prec) * c
        return total

    def __repr__(self) -> str:
        return f"RootSum({self.to_sympy()})"
