"""Exact arithmetic in the Q-span of fourth roots of positive rationals.

Centroid weights are w_i = r_i^(1/4) with r_i = |Q_i T|^2 rational (Def. 13).  On
rational parameter and knot vectors every later quantity -- homogeneous control
points w_i·P_i, the coefficients of Σ N_i(u) w_i and of Σ N_i(u) w_i P_i -- is a
Q-linear combination of the weights (docs/design.md, number policy).  This module keeps
such combinations exactly and canonically.

Canonical form: the radicands are grouped into classes whose members differ by a
rational fourth power (r = t^4·s with t rational), one representative ``s`` per
class.  By Besicovitch's theorem (fourth roots of positive rationals whose pairwise
ratios are not rational fourth powers are linearly independent over Q), a
combination Σ c_s s^(1/4) over distinct classes is zero exactly when every c_s is
zero, so equality and zero tests are exact.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Sequence

import sympy
from sympy import integer_nthroot

from . import sympy_build
from .interval import Interval
from .rationals import coprime
from .real import fraction_text, int_text

__all__ = ["RootBasis", "RootSum"]

_SMALL_PRIMES = (2, 3, 5, 7, 11, 13, 17, 19, 23, 29)
#: Primes l = 1 (mod 4): the quartic residue symbol mod l of a radicand's l-free
#: part is the same for all members of a class, and splits the others 4 ways.
_QUARTIC_PRIMES = (1009, 1013, 1021, 1033, 1049, 1061, 1069, 1093)


def _fourth_root(n: int) -> int | None:
    root, exact = integer_nthroot(n, 4)
    return int(root) if exact else None


def _valuation(n: int, p: int) -> tuple[int, int]:
    """(e, n / p^e) with p^e the largest power of p dividing n."""
    e = 0
    while n % p == 0:
        n //= p
        e += 1
    return e, n


def _signature(r: Fraction) -> tuple[int, ...]:
    """Equal for radicands of one class (r1 = t^4 r2): the exponents mod 4 of
    small primes, and for a few primes l = 1 (mod 4) the exponent of l mod 4 and
    the quartic residue symbol of the l-free part (t^4 contributes 4·v_l(t) and
    a fourth power, which the symbol ignores).  Different classes mostly get
    different signatures, so :meth:`RootBasis.classify` compares with few
    representatives instead of all of them."""
    sig = []
    for p in _SMALL_PRIMES:
        e_num, _ = _valuation(r.numerator, p)
        e_den, _ = _valuation(r.denominator, p)
        sig.append((e_num - e_den) % 4)
    for p in _QUARTIC_PRIMES:
        e_num, num = _valuation(r.numerator, p)
        e_den, den = _valuation(r.denominator, p)
        unit = num * pow(den, -1, p) % p
        sig.append((e_num - e_den) % 4)
        sig.append(pow(unit, (p - 1) // 4, p))
    return tuple(sig)


class RootBasis:
    """The representatives s_k of the radicand classes met so far."""

    def __init__(self):
        self.representatives: list[Fraction] = []
        self._buckets: dict[tuple[int, ...], list[int]] = {}
        self._roots: dict[int, list[Interval]] = {}
        self._sympy_roots: dict[int, tuple] = {}
        self._plain: list[str] = []
        self._times: list[str] = []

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

    def sympy_root(self, k: int) -> tuple[sympy.Rational, sympy.Expr, tuple]:
        """s_k^(1/4) as SymPy writes it, split as (rational coefficient, radical
        part, its sort key) by :func:`.sympy_build.radical`; built once per class."""
        value = self._sympy_roots.get(k)
        if value is None:
            value = self._sympy_roots[k] = sympy_build.radical(self.representatives[k])
        return value

    def root_texts(self) -> tuple[list[str], list[str]]:
        """Per class k, s_k^(1/4) as text alone (``5**(1/4)``, ``(5/3)**(1/4)``, ``1``)
        and as a factor after a coefficient (``*5**(1/4)``, empty for the class of 1)."""
        plain, times = self._plain, self._times
        while len(plain) < len(self.representatives):
            s = self.representatives[len(plain)]
            if s == 1:
                plain.append("1")
                times.append("")
            else:
                root = f"{fraction_text(s)}**(1/4)" if s.denominator == 1 else f"({fraction_text(s)})**(1/4)"
                plain.append(root)
                times.append("*" + root)
        return plain, times

    def enclose_root(self, k: int, prec: int) -> Interval:
        roots = self._roots.setdefault(prec, [])
        while len(roots) <= k:
            s = self.representatives[len(roots)]
            roots.append(Interval.enclose(s, prec).sqrt().sqrt())
        return roots[k]


class RootSum:
    """Σ_k n_k · s_k^(1/4) / d over a :class:`RootBasis`, integers n_k and d.

    Canonical form: d > 0, no n_k is zero, and gcd(d, n_1, n_2, ...) = 1, so d is
    the least common denominator of the rational coefficients c_k = n_k / d (zero
    is {} over 1).  Equal values have equal forms (Besicovitch), and bringing a
    combination to this form costs one greatest common divisor of full size per
    value rather than one per coefficient.  ``terms`` gives the coefficients c_k
    as ``Fraction``s in lowest terms.
    """

    __slots__ = ("basis", "numerators", "denominator", "_terms")

    def __init__(self, basis: RootBasis, terms: dict[int, Fraction | int]):
        """The combination Σ terms[k] · s_k^(1/4) of rational coefficients."""
        terms = {k: c for k, c in terms.items() if c}
        d = math.lcm(*(c.denominator for c in terms.values())) if terms else 1
        # with every c_k in lowest terms, gcd(d, n_1, ...) = 1 already
        self.basis = basis
        self.numerators = {k: c.numerator * (d // c.denominator) for k, c in terms.items()}
        self.denominator = d
        self._terms = None

    @classmethod
    def over(cls, basis: RootBasis, numerators: dict[int, int], denominator: int) -> RootSum:
        """Σ numerators[k] · s_k^(1/4) / denominator (integers, denominator != 0),
        brought to canonical form."""
        nums = {k: n for k, n in numerators.items() if n}
        if not nums:
            return cls._canonical(basis, {}, 1)
        if denominator < 0:
            nums, denominator = {k: -n for k, n in nums.items()}, -denominator
        g = math.gcd(denominator, *nums.values())
        if g != 1:
            nums, denominator = {k: n // g for k, n in nums.items()}, denominator // g
        return cls._canonical(basis, nums, denominator)

    @classmethod
    def over_columns(cls, basis: RootBasis, keys: Sequence[int], values: Sequence[int], denominator: int) -> RootSum:
        """Σ values[c] · s_(keys[c])^(1/4) / denominator for distinct class keys
        (integers, denominator != 0; zeros allowed), brought to canonical form
        in one pass: one gcd call over all of them, one division by it."""
        g = math.gcd(denominator, *values)
        if g == abs(denominator) and not any(values):
            return cls._canonical(basis, {}, 1)
        if denominator < 0:
            g = -g
        if g == 1:
            nums = {k: v for k, v in zip(keys, values) if v}
        else:
            nums = {k: v // g for k, v in zip(keys, values) if v}
        return cls._canonical(basis, nums, denominator // g)

    @classmethod
    def _canonical(cls, basis: RootBasis, numerators: dict[int, int], denominator: int) -> RootSum:
        value = object.__new__(cls)
        value.basis, value.numerators, value.denominator, value._terms = basis, numerators, denominator, None
        return value

    @property
    def terms(self) -> dict[int, Fraction]:
        """{k: c_k}, the rational coefficient of each class present."""
        if self._terms is None:
            d = self.denominator
            if len(self.numerators) == 1:  # canonical: gcd(n, d) = 1
                self._terms = {k: coprime(n, d) for k, n in self.numerators.items()}
            else:
                self._terms = {k: Fraction(n, d) for k, n in self.numerators.items()}
        return self._terms

    def __add__(self, other: RootSum) -> RootSum:
        if not isinstance(other, RootSum):
            return NotImplemented
        if not other.numerators:
            return self
        if not self.numerators:
            return other
        d1, d2 = self.denominator, other.denominator
        g = math.gcd(d1, d2)
        a, b = d2 // g, d1 // g  # d = d1·a = d2·b
        nums = {k: n * a for k, n in self.numerators.items()}
        for k, n in other.numerators.items():
            nums[k] = nums.get(k, 0) + n * b
        return RootSum.over(self.basis, nums, d1 * a)

    def __neg__(self) -> RootSum:
        return RootSum._canonical(self.basis, {k: -n for k, n in self.numerators.items()}, self.denominator)

    def __sub__(self, other: RootSum) -> RootSum:
        if not isinstance(other, RootSum):
            return NotImplemented
        return self + (-other)

    def __mul__(self, q) -> RootSum:
        if not isinstance(q, (int, Fraction)):
            return NotImplemented
        num, den = q.numerator, q.denominator
        return RootSum.over(self.basis, {k: n * num for k, n in self.numerators.items()}, self.denominator * den)

    __rmul__ = __mul__

    def __truediv__(self, q) -> RootSum:
        if not isinstance(q, (int, Fraction)):
            return NotImplemented
        if not q:
            raise ZeroDivisionError("RootSum divided by zero")
        num, den = q.numerator, q.denominator
        return RootSum.over(self.basis, {k: n * den for k, n in self.numerators.items()}, self.denominator * num)

    def is_zero(self) -> bool:
        return not self.numerators

    def __eq__(self, other) -> bool:
        if isinstance(other, RootSum):
            return (self.basis is other.basis and self.denominator == other.denominator
                    and self.numerators == other.numerators)
        return NotImplemented

    __hash__ = None

    def rational_value(self) -> Fraction | None:
        """The value if it is rational (only the class of 1 present), else None."""
        if not self.numerators:
            return Fraction(0)
        if len(self.numerators) == 1:
            (k, n), = self.numerators.items()
            if self.basis.representatives[k] == 1:
                return coprime(n, self.denominator)  # canonical: gcd(n, d) = 1
        return None

    def ratio_to(self, other: RootSum) -> Fraction | None:
        """q if self = q · other (other nonzero), else None: over independent
        radicals the two coefficient vectors must be proportional."""
        a, b = self.numerators, other.numerators
        if a.keys() != b.keys() or not a:
            return None
        k0 = next(iter(a))
        a0, b0 = a[k0], b[k0]
        if any(a[k] * b0 != a0 * b[k] for k in a):
            return None
        return Fraction(a0 * other.denominator, b0 * self.denominator)

    def to_sympy(self) -> sympy.Expr:
        """The exact value as a SymPy expression, equal (``==``) to what SymPy's
        own arithmetic gives for Σ c_k · s_k^(1/4) (see :mod:`.sympy_build`)."""
        return sympy_build.root_sum(self.basis.sympy_root, self.terms)

    def to_text(self) -> str:
        """The exact value as a string that ``sympy.sympify`` parses back to it,
        written straight from the canonical integers, without SymPy (its printer
        is slow on long radical sums) and without a gcd: the common denominator
        is written once, ``(7 + 3*(1234/7)**(1/4) - 10*5**(1/4))/5``, a single term
        as ``3/5*(1234/7)**(1/4)`` (canonical: coprime already).  With ``**``
        written ``^`` it is also a claim the grammar of ``symnurbs check`` reads."""
        numerators = self.numerators
        if not numerators:
            return "0"
        d = self.denominator
        try:
            return _text(self.basis, numerators, d, str)
        except ValueError:  # an int beyond sys.get_int_max_str_digits(): in pieces
            return _text(self.basis, numerators, d, int_text)

    def enclose(self, prec: int) -> Interval:
        total = Interval.enclose(0, prec)
        for k, n in self.numerators.items():
            total = total + self.basis.enclose_root(k, prec) * n
        return total / self.denominator if self.denominator != 1 else total

    def __repr__(self) -> str:
        return f"RootSum({self.to_sympy()})"


def _text(basis: RootBasis, numerators: dict[int, int], d: int, digits) -> str:
    """:meth:`RootSum.to_text`, with ``digits`` writing an int."""
    plain, times = basis.root_texts()
    if len(numerators) == 1:
        (k, n), = numerators.items()
        if d == 1:
            if n == 1 or n == -1:
                return ("" if n == 1 else "-") + plain[k]
            return digits(n) + times[k]
        return f"{digits(n)}/{digits(d)}{times[k]}"
    terms = [plain[k] if n == 1 else "-" + plain[k] if n == -1 else digits(n) + times[k]
             for k, n in sorted(numerators.items())]
    body = " + ".join(terms).replace(" + -", " - ")
    return body if d == 1 else f"({body})/{digits(d)}"
