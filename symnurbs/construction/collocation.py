"""The collocation system (5) and its solution (thesis Def. 6, section 3.5).

With N = [N_{j,p}(h_i)], D = diag(w) and W(h) = N·w, the rational collocation matrix
is R = diag(W(h))⁻¹·N·D, so R·P = Q is equivalent to

    N · (D·P) = diag(W(h)) · Q,

a banded system with the B-spline matrix N.  The homogeneous control points w_i·P_i
come out linear in the weights, and the weights never enter an inversion
(DESIGN.md, number policy).  N is totally positive, so Gaussian elimination without
pivoting is stable and, once the Schoenberg–Whitney condition holds, never meets a
zero pivot (de Boor, A Practical Guide to Splines, XIII).

The construction below is generic in its number type: ``Fraction`` with
:class:`~symnurbs._radicals.RootSum` weights on rational parameter and knot
vectors, :class:`~symnurbs._interval.Interval` everywhere for certified decimals,
and :class:`RadicalNumber` (exact arithmetic in the field of the fourth roots of the
primes of the radicands) for the values on an irrational path that intervals
cannot separate from zero.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Callable, Sequence

import sympy

from ..errors import SingularSystemError
from ..kernel import polynomials as _poly
from ..kernel.rationals import MPQ, fraction
from .basis import basis_values, span_polynomials

__all__ = [
    "Row", "locate_parameters", "check_schoenberg_whitney", "solve_banded", "forecast_loss", "collocation",
    "construct", "solve_and_combine", "RadicalField", "RadicalNumber", "FieldTooLarge",
]


@dataclass(frozen=True)
class Row:
    """Where a parameter value h_r falls: its nonempty span j (u_j <= h_r < u_{j+1},
    the last span closed), how many of u_j, u_{j-1}, ... equal h_r, and whether h_r
    is the last knot."""

    span: int
    at_knots: int
    at_end: bool = False

    def nonzero(self, degree: int) -> range:
        """Indices of the basis functions that are nonzero at h_r: N_{j-p}..N_{j-mu},
        or only N_j at the last knot."""
        if self.at_end:
            return range(self.span, self.span + 1)
        return range(self.span - degree, self.span - self.at_knots + 1)


def locate_parameters(
    count: int, knots_count: int, degree: int, spans: Sequence[int], cmp: Callable[[int, int], int]
) -> tuple[Row, ...]:
    """Locate every parameter by bisection; ``cmp(r, j)`` compares h_r with u_j exactly."""
    rows = []
    for r in range(count):
        if cmp(r, knots_count - 1) >= 0:
            rows.append(Row(spans[-1], 0, at_end=True))
            continue
        lo, hi = 0, len(spans) - 1  # the largest span s with u_s <= h_r
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if cmp(r, spans[mid]) >= 0:
                lo = mid
            else:
                hi = mid - 1
        j = spans[lo]
        mu = 0
        while mu < degree and cmp(r, j - mu) == 0:
            mu += 1
        rows.append(Row(j, mu))
    return tuple(rows)


def check_schoenberg_whitney(
    rows: Sequence[Row], degree: int, describe: Callable[[int], tuple[str, str, str]]
) -> None:
    """Raise :class:`SingularSystemError` unless N_{i,p}(h_i) != 0 for every i,
    which (Schoenberg–Whitney) is exactly when the system (5) is regular."""
    p = degree
    for i, row in enumerate(rows):
        if i not in row.nonzero(p):
            h, left, right = describe(i)
            raise SingularSystemError(
                f"the collocation system is singular: the Schoenberg–Whitney condition "
                f"u_{i} < h_{i} < u_{i + p + 1} fails for i = {i}: h_{i} = {h} is not inside "
                f"(u_{i}, u_{i + p + 1}) = ({left}, {right}); choose other parameters or knots "
                "(centroid knots ignore the parameters and do this on unevenly spaced data)"
            )


def solve_banded(rows: list[tuple[int, list]], rhs: list[list]) -> list[list]:
    """Solve A·X = B for a banded A given row by row as (first column, values),
    rows sorted by first column, each row's last column non-decreasing, by
    Gaussian elimination without pivoting.  ``rhs`` holds one list per row."""
    a = [(lo, list(values)) for lo, values in rows]
    b = [list(r) for r in rhs]
    size = len(a)
    for k in range(size):
        lo_k, row_k = a[k]
        pivot = row_k[k - lo_k]
        if _is_zero(pivot):
            raise SingularSystemError(f"zero pivot in row {k} of the collocation system")
        r = k + 1
        while r < size and a[r][0] <= k:
            lo_r, row_r = a[r]
            factor = row_r[k - lo_r] / pivot
            if not _is_zero(factor):
                for c in range(k + 1, lo_k + len(row_k)):
                    row_r[c - lo_r] = row_r[c - lo_r] - factor * row_k[c - lo_k]
                b[r] = [x - y * factor for x, y in zip(b[r], b[k])]
            r += 1
    x: list[list] = [None] * size  # type: ignore[list-item]
    for k in range(size - 1, -1, -1):
        lo_k, row_k = a[k]
        acc = b[k]
        for c in range(k + 1, lo_k + len(row_k)):
            coefficient = row_k[c - lo_k]
            if not _is_zero(coefficient):
                acc = [s - t * coefficient for s, t in zip(acc, x[c])]
        pivot = row_k[k - lo_k]
        x[k] = [s / pivot for s in acc]
    return x


#: The forecast ignores solution entries this much smaller than their
#: column's largest (floating point cannot tell them from an exact zero), and
#: never asks for more than this many extra bits.
_NEGLIGIBLE, MAX_GUARD = 1e-9, 1024


class _Forecast:
    """A floating midpoint with a radius in units of the last place, for
    :func:`forecast_loss`: values with radius 0 are exact (the matrix, the
    multipliers); a sum, difference or quotient involving an inexact value
    adds one unit of its result, a product only carries the operands' radii."""

    __slots__ = ("m", "r")

    def __init__(self, m: float, r: float = 0.0):
        self.m, self.r = m, r

    def _rounded(self, m: float, r: float, *operands: _Forecast) -> _Forecast:
        return _Forecast(m, r + abs(m) if any(o.r for o in operands) else 0.0)

    def __add__(self, other: _Forecast) -> _Forecast:
        return self._rounded(self.m + other.m, self.r + other.r, self, other)

    def __sub__(self, other: _Forecast) -> _Forecast:
        return self._rounded(self.m - other.m, self.r + other.r, self, other)

    def __mul__(self, other: _Forecast) -> _Forecast:
        return _Forecast(self.m * other.m, abs(self.m) * other.r + abs(other.m) * self.r)

    def __truediv__(self, other: _Forecast) -> _Forecast:
        m = self.m / other.m
        return self._rounded(m, self.r / abs(other.m) + abs(m) * other.r / abs(other.m), self, other)

    def is_point_zero(self) -> bool:
        return self.m == 0 and self.r == 0


def forecast_loss(rows: Sequence[tuple[int, Sequence]], rhs: Sequence[Sequence]) -> int:
    """A floating-point forecast of how many bits :func:`solve_banded` loses in
    interval arithmetic, for choosing its working precision (never for a result).

    Interval elimination cannot cancel: every update b_r − f·b_k adds |f| times
    the width of b_k, and on the long collocation systems of unevenly placed
    knots those widths grow along the band.  This runs :func:`solve_banded`
    itself on :class:`_Forecast` values (the right-hand sides one unit in the
    last place wide) and returns log2(radius / |value|) at the worst solution
    entry, rounded up.  Entries below ``_NEGLIGIBLE`` times their column's
    largest are left out (an exact zero comes out of floating point as rounding
    noise, and one tiny entry should not raise the precision of all the others;
    its decimals simply try the next precision), and the result is at most
    ``MAX_GUARD``; 0 when floating point cannot tell (overflow, a zero pivot).
    """
    try:
        band = [(lo, [_Forecast(float(v)) for v in values]) for lo, values in rows]
        right = [[_Forecast(float(x), abs(float(x))) for x in r] for r in rhs]
        x = solve_banded(band, right)
        scales = [max(abs(row[d].m) for row in x) for d in range(len(x[0]) if x else 0)]
        worst = max((v.r / abs(v.m) for row in x for v, s in zip(row, scales)
                     if abs(v.m) > _NEGLIGIBLE * s), default=1.0)
    except (ArithmeticError, ValueError, IndexError):
        return 0
    if not math.isfinite(worst) or worst <= 1:
        return 0
    return min(math.ceil(math.log2(worst)), MAX_GUARD)


def _is_zero(value: Any) -> bool:
    check = getattr(value, "is_point_zero", None)
    return check() if check is not None else value == 0


@dataclass(frozen=True)
class Construction:
    """The raw results of one run of the construction in one number type."""

    band: tuple[tuple[int, tuple], ...]  # N(H): (first column, values) per row
    denominators_at_h: tuple  # W(h_r) = Σ_k N_k(h_r) w_k
    homogeneous: tuple[tuple, ...]  # w_i · P_i
    pieces: tuple[tuple[tuple[tuple, ...], tuple], ...]  # per span: (numerators, denominator)


def collocation(hs, us, ws, points, degree: int, rows: Sequence[Row]) -> tuple[list, list, list]:
    """The band of N(H) (first column, values) per row, W(h_r) = Σ_k N_k(h_r) w_k,
    and the right-hand sides W(h_r)·Q_r of N·(D·P) = diag(W(h))·Q."""
    p = degree
    zero = ws[0] * 0
    band, at_h, rhs = [], [], []
    for r, row in enumerate(rows):
        values = basis_values(us, row.span, p, hs[r], at_knots=row.at_knots)
        lo = row.span - p
        band.append((lo, tuple(values)))
        w_h = zero
        for k, v in enumerate(values):
            w_h = w_h + ws[lo + k] * v
        at_h.append(w_h)
        rhs.append([w_h * q for q in points[r]])
    return band, at_h, rhs


def construct(hs, us, ws, points, degree: int, rows: Sequence[Row], spans: Sequence[int]) -> Construction:
    """Collocation matrix, solution and coordinate functions for one number type."""
    band, at_h, rhs = collocation(hs, us, ws, points, degree, rows)
    polys = [span_polynomials(us, j, degree)[degree] for j in spans]
    return solve_and_combine(band, at_h, rhs, polys, ws, degree, spans)


def solve_and_combine(band, at_h, rhs, polys, ws, degree: int, spans: Sequence[int]) -> Construction:
    """Solve N·(D·P) = diag(W(h))·Q and form the coordinate functions (20)–(21)
    on each span from its basis polynomials ``polys`` (N_{j-p,p}..N_{j,p})."""
    p = degree
    zero = ws[0] * 0
    homogeneous = solve_banded(band, rhs)
    dimension = len(rhs[0])
    pieces = []
    for j, local_polys in zip(spans, polys):
        local = range(j - p, j + 1)
        denominator = _poly.linear_combination(local_polys, [ws[i] for i in local], zero)
        numerators = tuple(
            _poly.linear_combination(local_polys, [homogeneous[i][d] for i in local], zero)
            for d in range(dimension)
        )
        pieces.append((numerators, denominator))
    return Construction(tuple(band), tuple(at_h), tuple(tuple(x) for x in homogeneous), tuple(pieces))


# -- exact arithmetic for the zero decisions of the certified path ----------------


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
        from ..kernel.arithmetic import Arithmetic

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
