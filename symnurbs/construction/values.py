"""The derived numbers of a curve, held in one of three ways (the number policy):

* :class:`ExactNumbers` -- rational parameters, knots and weights: every value an
  exact rational, from :func:`~symnurbs.construction.exact_solve.rational_construction`;
* :class:`DeferredNumbers` -- rational parameters and knots with fourth-root
  weights: exact values built on first use (Q-combinations of the roots), and
  certified decimals from one interval solve of the rational band meanwhile;
* :class:`CertifiedNumbers` -- irrational parameters or knots: certified decimals
  from the interval construction, at a precision raised until the digits asked for
  are proven.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import cached_property
from typing import Any, Callable

import sympy

from ..kernel import polynomials as _poly
from ..kernel.domain import QQ, Intervals
from ..kernel.interval import MAX_PRECISION, Interval, PrecisionTooLow, at_rising_precision
from ..kernel.verified_band import relative_bits
from ..kernel.verified_float import VerifiedControlPoints
from ..kernel.radicals import RootBasis, RootSum
from ..kernel.rationals import MPQ, fraction, mpq
from ..kernel.real import (
    DeferredReal, Real, enclose_expr, fraction_of, precisions,
)
from ..kernel.radical_field import FieldTooLarge
from .basis import span_polynomials, variable
from .collocation import MAX_GUARD, Lazy, Row, SolvedSystem, collocation, solve_and_combine
from .decide import CertifiedValue
from .points import Point
from .refs import ValueRef
from .span_function import SpanFunction
from .zeros import derivative_is_zero, forced_value, own_test

__all__ = ["Numbers", "ExactNumbers", "DeferredNumbers", "CertifiedNumbers", "DeferredValue",
           "over_rationals", "rational_band", "forecast_guard", "rational_enclosures"]


class Numbers:
    """Derived numbers of a curve as :class:`Real` values.

    What the zero decision (:mod:`~symnurbs.construction.zeros`) reads is given
    whole to the constructor, as functions answering on first call: ``reversal``
    the curve's reversal symmetry (:func:`~symnurbs.construction.zeros.reversal_of`),
    ``structure`` the data's structure
    (:func:`~symnurbs.construction.structure.find_structure`), ``exact_inputs``
    the inputs of one value's own exact test
    (:class:`~symnurbs.construction.exact_decision.ExactInputs`); each may be None.
    """

    def __init__(self, points, degree, rows, spans, radicands, exact: bool, *,
                 reversal: Callable[[], Any] | None = None, structure: Callable[[], Any] | None = None,
                 exact_inputs: Callable[[], Any] | None = None):
        self.points: tuple[Point, ...] = points
        self.degree = degree
        self.rows: tuple[Row, ...] = rows
        self.spans: tuple[int, ...] = spans
        self.radicands = radicands
        self.exact = exact
        self.reversal = reversal
        self.structure = structure
        self.exact_inputs = exact_inputs

    def basis_entry(self, r: int, c: int) -> Real:
        if c not in self.rows[r].nonzero(self.degree):
            return Real.rational(0)
        return self._basis_entry(r, c)

    def rational_entry(self, r: int, c: int) -> Real:
        if c not in self.rows[r].nonzero(self.degree):
            return Real.rational(0)
        return self._rational_entry(r, c)

    def control_point(self, i: int, d: int) -> Real:
        if i in (0, len(self.points) - 1):  # clamped: P_0 = Q_0, P_n = Q_n
            return Real.rational(self.points[i][d])
        return self._control_point(i, d)

    def value_at(self, ref: ValueRef) -> Real:
        """The value at ``ref`` (a control point, a coefficient or a derivative)."""
        kind = ref.kind
        if kind == "control point":
            return self.control_point(ref.index, ref.coordinate)
        if kind == "homogeneous":
            return self.homogeneous(ref.index, ref.coordinate)
        if kind == "derivative":
            return self.derivative_at(ref.index, ref.coordinate, ref.at, ref.order)
        return self._coefficient(ref.index, ref.coordinate, ref.power)

    def _forced(self, ref: ValueRef, make: Callable[[], Real]) -> Real:
        """The value at ``ref`` exactly where the construction fixes it
        (:func:`~symnurbs.construction.zeros.forced_value`), else ``make()``."""
        forced = forced_value(self, ref)
        return forced if forced is not None else make()


class ExactNumbers(Numbers):
    """Rational H and U: every value exact, read from the system solved in RootSums
    (``construction``; :class:`DeferredNumbers` solves it on first use instead)."""

    def __init__(self, *args, construction: SolvedSystem | None, weights, **decisions):
        super().__init__(*args, exact=True, **decisions)
        self._construction = construction
        self.w = weights  # RootSum per weight

    @property
    def c(self) -> SolvedSystem:
        return self._construction

    def _value(self, r, c):
        lo, values = self.c.band[r]
        return values[c - lo]

    def _basis_entry(self, r, c):
        return Real.rational(self._value(r, c))

    def _rational_entry(self, r, c):
        return Real.quotient(self.w[c] * self._value(r, c), self.c.denominators_at_h[r])

    def homogeneous(self, i, d):
        return Real.from_root_sum(self.c.homogeneous[i][d])

    def _control_point(self, i, d):
        return Real.quotient(self.c.homogeneous[i][d], self.w[i])

    def _coefficient(self, s, d, e):
        nums, den = self.c.pieces[s]
        return Real.from_root_sum(den[e] if d is None else nums[d][e])

    def coordinates(self, spans):
        return tuple(
            SpanFunction(
                span,
                tuple(tuple(Real.from_root_sum(x) for x in num) for num in nums),
                tuple(Real.from_root_sum(x) for x in den),
            )
            for span, (nums, den) in zip(spans, self.c.pieces)
        )

    def derivative_at(self, s, d, x, order):
        return self._forced(ValueRef.derivative(s, d, x, order), lambda: self._derivative_at(s, d, x, order))

    def _derivative_at(self, s, d, x, order):
        nums, den = self.c.pieces[s]
        if order == 0 and x.is_Rational:
            q = fraction_of(x)
            return Real.quotient(_poly.evaluate(nums[d], q), _poly.evaluate(den, q))
        if x.is_Rational:
            rational = [c.rational_value() for c in nums[d]] + [c.rational_value() for c in den]
            if all(c is not None for c in rational):  # rational weights: the derivative is rational
                split = len(nums[d])
                return Real.rational(_poly.quotient_derivative(rational[:split], rational[split:], fraction_of(x),
                                                               order))
        u = variable(None)
        numerator = sympy.Add(*[c.to_sympy() * u**k for k, c in enumerate(nums[d])])
        denominator = sympy.Add(*[c.to_sympy() * u**k for k, c in enumerate(den)])

        def exact():
            return sympy.diff(numerator / denominator, u, order).subs(u, x)

        def enclose(prec):
            return _poly.quotient_derivative(
                [c.enclose(prec) for c in nums[d]], [c.enclose(prec) for c in den], enclose_expr(x, prec), order)

        zero = None
        if x.is_Rational:  # decided only if the enclosures cannot separate the value from zero
            separated = at_rising_precision(
                lambda prec: not enclose(prec).contains_zero(), precisions=precisions(15)[:1]) is True
            zero = False if separated else derivative_is_zero(nums[d], den, fraction_of(x), order)
        if zero:
            return Real.rational(0)
        return Real(exact_fn=exact, enclose=enclose, zero=zero)


class DeferredNumbers(ExactNumbers):
    """Rational H and U with irrational weights.

    Every value is exact, but the canonical form of a homogeneous control point
    or a numerator coefficient is a Q-combination of all n+1 fourth-root weights
    (N⁻¹ is dense), Θ(n²) numbers of Θ(n) bits for a curve.  So those values are
    :meth:`Real.deferred`: the exact construction runs once, on the first use
    that needs an exact form, and decimals are certified from one banded
    interval solve per precision (O(n) work) without it.
    """

    def __init__(self, *args, build, band, weights, certified: CertifiedNumbers, **decisions):
        super().__init__(*args, construction=None, weights=weights, **decisions)
        self._build = build
        self._band = band
        self._certified = certified

    @cached_property
    def _at_h(self) -> list:
        """W(h_r) = Σ_k N_k(h_r) w_k, RootSums of p+1 terms."""
        zero = self.w[0] * 0
        return [sum((self.w[lo + k] * v for k, v in enumerate(values)), zero) for lo, values in self._band]

    @cached_property
    def c(self) -> SolvedSystem:  # the exact construction, Θ(n²) terms: built on first use
        return self._build()

    @cached_property
    def verified(self) -> VerifiedControlPoints:
        return VerifiedControlPoints(self._band, self.radicands, self.points)

    def _value(self, r, c):
        lo, values = self._band[r]
        return values[c - lo]

    def _rational_entry(self, r, c):
        return Real.quotient(self.w[c] * self._value(r, c), self._at_h[r])

    def homogeneous(self, i, d):
        ref = ValueRef.homogeneous(i, d)
        return self._forced(ref, lambda: DeferredValue(self, ref))

    def _control_point(self, i, d):
        ref = ValueRef.control_point(i, d)
        return self._forced(ref, lambda: DeferredValue(self, ref))

    def _coefficient(self, s, d, e):
        ref = ValueRef.coefficient(s, d, e)
        return self._forced(ref, lambda: DeferredValue(self, ref))

    def coordinates(self, spans):
        order, dimension = self.degree + 1, len(self.points[0])
        return tuple(
            SpanFunction(
                span,
                tuple(tuple(self._coefficient(s, d, e) for e in range(order)) for d in range(dimension)),
                tuple(self._coefficient(s, None, e) for e in range(order)),
            )
            for s, span in enumerate(spans)
        )

    def derivative_at(self, s, d, x, order):
        return self._forced(ValueRef.derivative(s, d, x, order), lambda: Real.deferred(
            lambda: ExactNumbers._derivative_at(self, s, d, x, order),
            self._certified.derivative_at(s, d, x, order).enclosure,
        ))


class DeferredValue(DeferredReal):
    """One deferred value of a :class:`DeferredNumbers` curve, known by where
    it sits (its :class:`~symnurbs.construction.refs.ValueRef`: a homogeneous
    control point or control point, or a coefficient of a span's numerator or
    denominator).  It holds no callables, so a curve's thousands of values stay
    single objects."""

    __slots__ = ("_numbers", "_ref")

    def __init__(self, numbers: DeferredNumbers, ref: ValueRef):
        super().__init__(None, None)
        self._numbers, self._ref = numbers, ref

    def decimal(self, digits: int = 15) -> str:
        ref = self._ref
        if ref.kind == "control point":  # verified floating point first (kernel.verified_float, NumPy)
            text = self._numbers.verified.decimal(ref.index, ref.coordinate, digits)
            if text is not None:
                return text
        return super().decimal(digits)

    def _build(self) -> Real:
        numbers, ref = self._numbers, self._ref
        if ref.kind == "homogeneous":
            return ExactNumbers.homogeneous(numbers, ref.index, ref.coordinate)
        if ref.kind == "control point":
            return ExactNumbers._control_point(numbers, ref.index, ref.coordinate)
        nums, den = numbers.c.pieces[ref.index]
        return Real.from_root_sum(den[ref.power] if ref.coordinate is None else nums[ref.coordinate][ref.power])

    def _decide_zero(self) -> bool | None:
        return own_test(self._numbers, self._ref)

    def _equals_rational(self, t: Fraction) -> bool | None:
        """Whether the value is exactly t (a rounding tie): the zero test of value - t."""
        return own_test(self._numbers, self._ref, offset=t)

    def _enclose_at(self, prec: int) -> Interval:
        ref = self._ref
        if ref.kind == "control point":  # the verified float enclosure, where it is that tight
            box = self._numbers.verified.interval(ref.index, ref.coordinate, prec)
            if box is not None:
                return box
        k, w = self._numbers._certified.at(prec)
        if ref.kind == "homogeneous":
            return k.homogeneous[ref.index][ref.coordinate]
        if ref.kind == "control point":
            return k.homogeneous[ref.index][ref.coordinate] / w[ref.index]
        nums, den = k.pieces[ref.index]
        return den[ref.power] if ref.coordinate is None else nums[ref.coordinate][ref.power]


def over_rationals(c: SolvedSystem, space: RootBasis) -> SolvedSystem:
    """A construction in ``Fraction`` values with its derived numbers as RootSums of
    the class of 1 (class 0 of ``space``), as :class:`ExactNumbers` reads them."""

    def root_sum(x: Fraction) -> RootSum:
        return RootSum(space, {0: x} if x else {})

    def poly(coefficients):
        return tuple(root_sum(x) for x in coefficients)

    return SolvedSystem(
        c.band,
        tuple(root_sum(x) for x in c.denominators_at_h),
        tuple(poly(row) for row in c.homogeneous),
        tuple((tuple(poly(num) for num in nums), poly(den)) for nums, den in c.pieces),
    )


def rational_band(hq, uq, count: int, p: int, rows) -> list[tuple[int, tuple[Fraction, ...]]]:
    """N(H) exactly, row by row as (first column, values), for rational H and U."""
    band, _, _ = collocation([mpq(h) for h in hq], [mpq(u) for u in uq], [MPQ(1)] * count, [()] * count, p, rows, QQ)
    return [(lo, tuple(fraction(v) for v in values)) for lo, values in band]


def forecast_guard(band_q, radicands, qs) -> int:
    """A first guess of the bits the verified interval solve of N·(D·P) =
    diag(W(h))·Q loses on a rational band of this size (its componentwise
    condition, which grows slowly with the length of the curve).
    :meth:`CertifiedNumbers.at` measures the loss on the first construction
    and corrects the guess; a good guess only saves that construction a retry."""
    return first_guess(len(band_q))


def first_guess(size: int) -> int:
    """The guard :class:`CertifiedNumbers` starts from on a system of ``size``
    rows when none is given: a little more than the long benchmark curves
    lose (points (i, (7i² mod 13)/3), uniform H and U: 52, 74 and 163 bits at
    800, 3200 and 12,800 points), so that they need one construction."""
    return min(_FIRST_GUESS + _GUESS_PER_BIT * size.bit_length(), MAX_GUARD)


#: The first guess of :func:`first_guess`: bits, and bits per bit of the size.
_FIRST_GUESS, _GUESS_PER_BIT = 32, 10


def rational_enclosures(band_q, uq, radicands, qs, p, spans):
    """The construction in interval arithmetic for rational H and U: the
    collocation band and the basis polynomials are rational, computed exactly
    once (each span's polynomials on first use) and only enclosed at each
    precision; the weights and the solve are intervals."""
    u = [mpq(x) for x in uq]
    polys_q = Lazy(len(spans), lambda s: [tuple(fraction(c) for c in poly) for poly in span_polynomials(u, spans[s], p)[p]])

    def compute(prec):
        def enclose(values):
            return tuple(Interval.enclose(v, prec) for v in values)

        w_iv = [Interval.enclose(r, prec).sqrt().sqrt() for r in radicands]
        band = [(lo, enclose(values)) for lo, values in band_q]
        at_h, rhs = [], []
        for (lo, values), q in zip(band, qs):
            w_h = sum((w_iv[lo + k] * v for k, v in enumerate(values[1:], 1)), w_iv[lo] * values[0])
            at_h.append(w_h)
            rhs.append([w_h * x for x in q])
        polys = Lazy(len(spans), lambda s: [enclose(poly) for poly in polys_q[s]])
        return solve_and_combine(band, at_h, rhs, polys, w_iv, p, spans, Intervals(prec)), w_iv

    return compute


class CertifiedNumbers(Numbers):
    """Values delivered through enclosures: ``compute(prec)`` runs the
    construction in interval arithmetic at ``prec`` bits.  ``at(prec)`` gives a
    construction whose homogeneous control points carry about ``prec`` correct
    bits: it computes at prec + guard, where the guard is the loss of the
    verified solve (:mod:`symnurbs.kernel.verified_band`) measured on the last
    construction (``guard()``, if given, is the first guess; else
    :func:`first_guess`), and recomputes once at prec + the measured loss when
    that leaves fewer than ``prec`` bits.
    The enclosures are rigorous at any precision; the guard only makes the
    first precision a decimal tries usually suffice.

    ``exact_compute()``, if given, runs the same construction once in exact
    :class:`RadicalField` arithmetic; a value whose enclosures cannot be
    separated from zero is then decided exactly (:class:`CertifiedValue`).

    ``equal_weight`` is the common radicand r when all weights are equal (w =
    r^(1/4)): the curve is then a B-spline, R_{i,p} = N_{i,p}, the denominator
    of every span is the constant w (Σ N_{i,p} = 1), and both computations run
    with unit weights (giving P directly) while returning the true weights."""

    def __init__(self, *args, compute, guard: Callable[[], int] | None = None,
                 exact_compute: Callable[[], Any] | None = None, equal_weight: Fraction | None = None,
                 exact_denominators: Callable[[], Any] | None = None, **decisions):
        super().__init__(*args, exact=False, **decisions)
        self._compute = compute
        self._exact_denominators_fn = exact_denominators
        self._guard_fn = guard
        self._exact_compute = exact_compute
        self._cache: dict[int, Any] = {}
        self._measured: int | None = None
        self.equal_weight = equal_weight

    @property
    def _guard(self) -> int:
        """The extra bits a construction is computed with (measured, or the first guess)."""
        if self._measured is None:
            self._measured = self._guard_fn() if self._guard_fn is not None else first_guess(len(self.points))
        return self._measured

    def at(self, prec: int) -> tuple[SolvedSystem, list[Interval]]:
        if prec not in self._cache:
            finer = [q for q, r in self._cache.items() if q > prec and not isinstance(r, ArithmeticError)]
            self._cache[prec] = self._cache[min(finer)] if finer else self._construct(prec)
        result = self._cache[prec]
        if isinstance(result, ArithmeticError):
            raise result
        return result

    def _construct(self, prec: int):
        """``compute`` at prec + guard, with the precision raised while the
        verified solve cannot bound its error (``PrecisionTooLow``) or the
        measured loss leaves fewer than ``prec`` bits."""
        # Not the certification loop (at_rising_precision): it raises the working precision
        # above the one asked for by a measured guard, and a failure is its result (cached).
        working = prec + self._guard
        result: Any = None
        for _ in range(_RAISES):
            try:
                result = self._compute(working)
            except PrecisionTooLow as error:
                result, working = error, 2 * working
                if working > MAX_PRECISION + MAX_GUARD:
                    break
                continue
            except ArithmeticError as error:
                return error
            bits = relative_bits(v for row in result[0].homogeneous for v in row)
            if bits is None:
                break
            self._measured = min(math.ceil(working - bits) + _SLACK, MAX_GUARD)  # the loss, measured
            if bits >= prec - _SLACK or working >= prec + MAX_GUARD:
                break
            working = prec + self._measured
        return result

    @cached_property
    def exact_construction(self):
        """(construction, weights) in exact :class:`RadicalField` numbers, or None
        (none given, or beyond the field arithmetic's budget)."""
        if self._exact_compute is None:
            return None
        try:
            return self._exact_compute()
        except FieldTooLarge:
            return None

    @cached_property
    def _exact_denominators(self):
        """Per span the denominator Σ N_{i,p}(u)·w_i as RootSums: it depends only on
        U and w, so on rational knots it is exact even where H is irrational."""
        return self._exact_denominators_fn()

    @cached_property
    def _weight(self) -> Real:
        r = self.equal_weight
        from .weights import exact_weight

        return Real.from_expr(exact_weight(r))

    def _real(self, extract, exact_extract=None, where: ValueRef | None = None) -> Real:
        """A value from ``extract(k, w)`` (or ``extract(prec, k, w)`` with
        ``exact_extract(k, w)`` given), on interval and on exact constructions."""
        if where is not None:
            forced = forced_value(self, where)
            if forced is not None:
                return forced
        if exact_extract is None:
            return CertifiedValue(self, lambda prec: extract(*self.at(prec)), extract, where)
        return CertifiedValue(self, lambda prec: extract(prec, *self.at(prec)), exact_extract, where)

    def _basis_entry(self, r, c):
        if r in (0, len(self.points) - 1):
            return Real.rational(1)  # the only nonzero entry of the first and last rows
        return self._real(lambda k, w: k.band[r][1][c - k.band[r][0]], where=ValueRef.entry("basis", r, c))

    def _rational_entry(self, r, c):
        if self.equal_weight is not None:
            return self._basis_entry(r, c)  # R_{c,p} = N_{c,p} w / (w Σ N) = N_{c,p}
        if r in (0, len(self.points) - 1):
            return Real.rational(1)
        return self._real(lambda k, w: k.band[r][1][c - k.band[r][0]] * w[c] / k.denominators_at_h[r],
                          where=ValueRef.entry("rational", r, c))

    def homogeneous(self, i, d):
        if self.equal_weight is not None:
            return self._real(lambda k, w: k.homogeneous[i][d] * w[i], where=ValueRef.homogeneous(i, d))
        return self._real(lambda k, w: k.homogeneous[i][d], where=ValueRef.homogeneous(i, d))

    def _control_point(self, i, d):
        if self.equal_weight is not None:
            return self._real(lambda k, w: k.homogeneous[i][d], where=ValueRef.control_point(i, d))
        return self._real(lambda k, w: k.homogeneous[i][d] / w[i], where=ValueRef.control_point(i, d))

    def _coefficient(self, s, d, e):
        if d is None:
            if self.equal_weight is not None:
                return self._weight if e == 0 else Real.rational(0)
            if self._exact_denominators_fn is not None:
                return Real.from_root_sum(self._exact_denominators[s][e])
            return self._real(lambda k, w: k.pieces[s][1][e], where=ValueRef.denominator(s, e))
        if self.equal_weight is not None:
            return self._real(lambda k, w: k.pieces[s][0][d][e] * w[0], where=ValueRef.numerator(s, d, e))
        return self._real(lambda k, w: k.pieces[s][0][d][e], where=ValueRef.numerator(s, d, e))

    def coordinates(self, spans):
        p = self.degree
        return tuple(
            SpanFunction(
                span,
                tuple(tuple(self._coefficient(s, d, e) for e in range(p + 1)) for d in range(len(self.points[0]))),
                tuple(self._coefficient(s, None, e) for e in range(p + 1)),
            )
            for s, span in enumerate(spans)
        )

    def _denominator(self, k, s):
        if self.equal_weight is None:
            return k.pieces[s][1]
        zero = k.pieces[s][0][0][0] * 0
        return (zero + 1,) + (zero,) * self.degree  # x(u) = Σ N_i P_i: the denominator is 1

    def derivative_at(self, s, d, x, order):
        def exact(k, w):
            if not x.is_Rational:
                return None
            return _poly.quotient_derivative(k.pieces[s][0][d], self._denominator(k, s), fraction_of(x), order)

        return self._real(
            lambda prec, k, w: _poly.quotient_derivative(
                k.pieces[s][0][d], self._denominator(k, s), enclose_expr(x, prec), order),
            exact,
            where=ValueRef.derivative(s, d, x, order),
        )


#: Constructions :meth:`CertifiedNumbers.at` runs at most for one precision, and
#: the bits below the target it accepts (the next precision of a decimal's ladder
#: covers them).
_RAISES, _SLACK = 4, 8

