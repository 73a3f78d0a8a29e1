"""The interpolating curve C(u) = Σ R_{i,p}(u) P_i (thesis Def. 6, eq. (4)) and its
exact coordinate functions (section 3.6, eq. (20)–(21)).

:func:`interpolate` is the entry point.  On rational parameter and knot vectors
every number is exact (rationals and Q-combinations of the fourth-root weights);
otherwise numbers are certified decimals computed in interval arithmetic at a
precision raised until every requested digit is proven (DESIGN.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import Any, Callable, Literal, Sequence

import sympy

from . import _poly
from ._arith import interval_arithmetic
from ._interval import Interval
from ._radicals import RootBasis, RootSum
from ._qq import MPQ, fraction, mpq
from ._rational import rational_construction, root_sum_construction
from .basis import U, basis_functions, nonempty_spans, span_polynomials
from .compare import compare
from .errors import DegreeError, DegenerateDataError, MethodError
from .interpolation import (
    Construction, Row, check_schoenberg_whitney, collocation, construct, forecast_loss, locate_parameters,
    solve_and_combine,
)
from .knots import KNOT_METHODS, check_knots, knot_vector
from .numbers import Real, _Deferred, enclose_expr, to_fraction, to_sympy
from .parametrization import PARAMETRIZATIONS, check_parameters, parameter_vector
from .points import Point, as_points
from .weights import centroid, exact_weight, weight_radicands

__all__ = ["Curve", "SpanFunction", "interpolate"]


@dataclass(frozen=True)
class SpanFunction:
    """The coordinate functions on one nonempty span, in the thesis's form (3)–(4):
    x_d(u) = numerators[d](u) / denominator(u), with denominator Σ N_{i,p}(u)·w_i
    and numerators Σ N_{i,p}(u)·w_i·P_i; coefficients in ascending powers of u."""

    span: tuple[sympy.Expr, sympy.Expr]
    numerators: tuple[tuple[Real, ...], ...]
    denominator: tuple[Real, ...]

    @property
    def is_exact(self) -> bool:
        return all(c.is_exact for c in self.denominator)

    def expressions(self, u: sympy.Symbol = U) -> tuple[sympy.Expr, ...]:
        """The exact rational functions x(u), y(u)(, z(u)) on this span."""
        if not self.is_exact:
            raise ValueError("this span's coefficients are certified decimals, not exact")
        den = _as_polynomial(self.denominator, u)
        return tuple(_as_polynomial(num, u) / den for num in self.numerators)

    def __repr__(self) -> str:
        a, b = self.span
        return f"SpanFunction(span=({a}, {b}), dimension={len(self.numerators)}, degree={len(self.denominator) - 1})"

    def _latex(self, printer) -> str:
        """``sympy.latex(obj)``: see :func:`symnurbs.latex.to_latex`."""
        from .latex import to_latex  # lazy: symnurbs.latex imports this module

        return to_latex(self)

    def _repr_latex_(self) -> str:
        """Jupyter's rendered math."""
        from .latex import display

        return display(self)


def _as_polynomial(coefficients: Sequence[Real], u: sympy.Symbol) -> sympy.Expr:
    return sympy.Add(*[c.exact * u**k for k, c in enumerate(coefficients)])


@dataclass(frozen=True, eq=False)
class Curve:
    """A simple clamped interpolating NURBS curve through ``points`` (immutable).

    Build it with :func:`interpolate`.  ``parameters``, ``knots`` and ``weights``
    are exact SymPy numbers; derived values (``control_points``, the collocation
    matrices, the coefficients of :meth:`coordinates`) are :class:`Real`\\ s, exact
    where the path is rational and certified decimals otherwise.
    """

    points: tuple[tuple[sympy.Rational, ...], ...]
    degree: int
    parametrization: str
    knot_vector: str
    weighting: str
    parameters: tuple[sympy.Expr, ...]
    knots: tuple[sympy.Expr, ...]
    _data: "_Numbers" = field(repr=False)

    @cached_property
    def weights(self) -> tuple[sympy.Expr, ...]:
        """w_i as exact SymPy numbers, r_i^(1/4) (built on first use: SymPy
        factors each radicand to simplify the root, which the construction
        itself never needs)."""
        return tuple(exact_weight(r) for r in self._data.radicands)

    # -- shape -------------------------------------------------------------
    @property
    def dimension(self) -> int:
        return len(self.points[0])

    @property
    def is_exact(self) -> bool:
        """True when every derived number is exact (rational H and U)."""
        return self._data.exact

    @property
    def spans(self) -> tuple[tuple[sympy.Expr, sympy.Expr], ...]:
        return tuple((self.knots[j], self.knots[j + 1]) for j in self._data.spans)

    @property
    def centroid(self) -> tuple[sympy.Rational, ...]:
        """T of eq. (13)."""
        return tuple(to_sympy(c) for c in centroid(self._data.points))

    # -- control points and matrices ---------------------------------------
    @cached_property
    def control_points(self) -> tuple[tuple[Real, ...], ...]:
        n = len(self.points) - 1
        return tuple(
            tuple(self._data.control_point(i, d) for d in range(self.dimension)) for i in range(n + 1)
        )

    @cached_property
    def homogeneous_control_points(self) -> tuple[tuple[Real, ...], ...]:
        """w_i·P_i, linear in the weights."""
        n = len(self.points) - 1
        return tuple(
            tuple(self._data.homogeneous(i, d) for d in range(self.dimension)) for i in range(n + 1)
        )

    @cached_property
    def basis_matrix(self) -> tuple[tuple[Real, ...], ...]:
        """N(H) = [N_{j,p}(h_i)], row i = parameter, column j = basis function."""
        size = len(self.points)
        return tuple(tuple(self._data.basis_entry(r, c) for c in range(size)) for r in range(size))

    @cached_property
    def rational_matrix(self) -> tuple[tuple[Real, ...], ...]:
        """R(H) = [R_{j,p}(h_i)], the matrix of the system (5) as in section 3.5."""
        size = len(self.points)
        return tuple(tuple(self._data.rational_entry(r, c) for c in range(size)) for r in range(size))

    # -- functions ---------------------------------------------------------
    def coordinates(self) -> tuple[SpanFunction, ...]:
        """Per nonempty span, the coordinate functions as numerator and denominator
        polynomials (eq. (20)–(21))."""
        return self._data.coordinates(self.spans)

    def basis(self, degree: int | None = None):
        """The B-spline basis N_{i,k} on this curve's knots (k = the curve's degree
        unless given)."""
        return basis_functions(self.knots, self.degree if degree is None else degree)

    def rational_basis(self):
        """The rational basis functions R_{i,p} (Def. 5, eq. (3))."""
        from .rational import rational_basis_functions

        return rational_basis_functions(self.knots, self.degree, self.weights)

    def __call__(self, u) -> tuple[Real, ...]:
        """C(u) at an exact u in [0, 1]."""
        return self.derivative(u, 0)

    def derivative(self, u, order: int = 1) -> tuple[Real, ...]:
        """The ``order``-th derivative C^(order)(u) at an exact u (one-sided from the
        right at interior knots, from the left at u = 1)."""
        if not isinstance(order, int) or order < 0:
            raise ValueError(f"derivative order must be a non-negative integer, got {order!r}")
        x = u if isinstance(u, sympy.Expr) else to_sympy(to_fraction(u, what="u"))
        if compare(x, 0) < 0 or compare(x, 1) > 0:
            raise ValueError(f"u must lie in [0, 1], got {u}")
        s = self._locate(x)
        return tuple(self._data.derivative_at(s, d, x, order) for d in range(self.dimension))

    def _locate(self, x) -> int:
        spans = self._data.spans
        for s, j in enumerate(spans):
            if compare(x, self.knots[j + 1]) < 0:
                return s
        return len(spans) - 1

    def exact_control_points(self) -> tuple[tuple[sympy.Expr, ...], ...]:
        """The control points as exact SymPy expressions on any path.

        On rational H and U this is ``control_points``' exact values.  Otherwise
        the same banded construction runs on SymPy's radical expressions: exact,
        but the expressions grow quickly with the number of points and are slow to
        simplify -- the certified decimals of ``control_points`` are the fast way.
        """
        if self.is_exact:
            return tuple(tuple(c.exact for c in p) for p in self.control_points)
        data = self._data
        construction = construct(
            self.parameters, self.knots, list(self.weights), data.points, self.degree, data.rows, data.spans
        )
        n = len(self.points) - 1
        return tuple(
            self.points[i] if i in (0, n) else tuple(x / self.weights[i] for x in construction.homogeneous[i])
            for i in range(n + 1)
        )

    def __repr__(self) -> str:
        kind = "exact" if self.is_exact else "certified"
        return (
            f"Curve(degree={self.degree}, points={len(self.points)}, dimension={self.dimension}, "
            f"parametrization={self.parametrization!r}, knot_vector={self.knot_vector!r}, "
            f"weighting={self.weighting!r}, {kind})"
        )

    def _latex(self, printer) -> str:
        """``sympy.latex(obj)``: see :func:`symnurbs.latex.to_latex`."""
        from .latex import to_latex  # lazy: symnurbs.latex imports this module

        return to_latex(self)

    def _repr_latex_(self) -> str:
        """Jupyter's rendered math."""
        from .latex import display

        return display(self)


# -- the numbers behind a curve ---------------------------------------------


class _Numbers:
    """Derived numbers of a curve as :class:`Real` values."""

    def __init__(self, points, degree, rows, spans, radicands, exact: bool):
        self.points: tuple[Point, ...] = points
        self.degree = degree
        self.rows: tuple[Row, ...] = rows
        self.spans: tuple[int, ...] = spans
        self.radicands = radicands
        self.exact = exact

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


class _ExactNumbers(_Numbers):
    def __init__(self, *args, construction: Construction, weights):
        super().__init__(*args, exact=True)
        self.c = construction
        self.w = weights  # RootSum per weight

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
        nums, den = self.c.pieces[s]
        if order == 0 and x.is_Rational:
            q = Fraction(int(x.p), int(x.q))
            return Real.quotient(_poly.evaluate(nums[d], q), _poly.evaluate(den, q))
        u = U
        numerator = sympy.Add(*[c.to_sympy() * u**k for k, c in enumerate(nums[d])])
        denominator = sympy.Add(*[c.to_sympy() * u**k for k, c in enumerate(den)])

        def exact():
            return sympy.diff(numerator / denominator, u, order).subs(u, x)

        return Real(
            exact_fn=exact,
            enclose=lambda prec: _derivative_enclosure(
                [c.enclose(prec) for c in nums[d]], [c.enclose(prec) for c in den], enclose_expr(x, prec), order
            ),
        )


class _DeferredNumbers(_ExactNumbers):
    """Rational H and U with irrational weights.

    Every value is exact, but the canonical form of a homogeneous control point
    or a numerator coefficient is a Q-combination of all n+1 fourth-root weights
    (N⁻¹ is dense), Θ(n²) numbers of Θ(n) bits for a curve.  So those values are
    :meth:`Real.deferred`: the exact construction runs once, on the first use
    that needs an exact form, and decimals are certified from one banded
    interval solve per precision (O(n) work) without it.
    """

    def __init__(self, *args, build, band, weights, certified: _CertifiedNumbers):
        _Numbers.__init__(self, *args, exact=True)
        self.w = weights
        self._build = build
        self._band = band
        self._certified = certified

    @cached_property
    def _at_h(self) -> list:
        """W(h_r) = Σ_k N_k(h_r) w_k, RootSums of p+1 terms."""
        zero = self.w[0] * 0
        return [sum((self.w[lo + k] * v for k, v in enumerate(values)), zero) for lo, values in self._band]

    @cached_property
    def c(self) -> Construction:
        return self._build()

    def _value(self, r, c):
        lo, values = self._band[r]
        return values[c - lo]

    def _rational_entry(self, r, c):
        return Real.quotient(self.w[c] * self._value(r, c), self._at_h[r])

    def homogeneous(self, i, d):
        return _DeferredValue(self, "homogeneous", i, d)

    def _control_point(self, i, d):
        return _DeferredValue(self, "control point", i, d)

    def coordinates(self, spans):
        order, dimension = self.degree + 1, len(self.points[0])
        return tuple(
            SpanFunction(
                span,
                tuple(tuple(_DeferredValue(self, "numerator", s, d, e) for e in range(order)) for d in range(dimension)),
                tuple(_DeferredValue(self, "denominator", s, None, e) for e in range(order)),
            )
            for s, span in enumerate(spans)
        )

    def derivative_at(self, s, d, x, order):
        return Real.deferred(
            lambda: _ExactNumbers.derivative_at(self, s, d, x, order),
            self._certified.derivative_at(s, d, x, order).enclosure,
        )


class _DeferredValue(_Deferred):
    """One deferred value of a :class:`_DeferredNumbers` curve, known by where
    it sits: a homogeneous control point or control point (i, d), or a
    coefficient e of span s's numerator d or denominator (d None).  It holds no
    callables, so a curve's thousands of values stay single objects."""

    __slots__ = ("_numbers", "_kind", "_where")

    def __init__(self, numbers: _DeferredNumbers, kind: str, *where):
        super().__init__(None, None)
        self._numbers, self._kind, self._where = numbers, kind, where

    def _build(self) -> Real:
        numbers, where = self._numbers, self._where
        if self._kind == "homogeneous":
            return _ExactNumbers.homogeneous(numbers, *where)
        if self._kind == "control point":
            return _ExactNumbers._control_point(numbers, *where)
        s, d, e = where
        nums, den = numbers.c.pieces[s]
        return Real.from_root_sum(den[e] if d is None else nums[d][e])

    def _enclose_at(self, prec: int) -> Interval:
        k, w = self._numbers._certified.at(prec)
        if self._kind == "homogeneous":
            i, d = self._where
            return k.homogeneous[i][d]
        if self._kind == "control point":
            i, d = self._where
            return k.homogeneous[i][d] / w[i]
        s, d, e = self._where
        nums, den = k.pieces[s]
        return den[e] if d is None else nums[d][e]


def _over_rationals(c: Construction, space: RootBasis) -> Construction:
    """A construction in ``Fraction`` values with its derived numbers as RootSums of
    the class of 1 (class 0 of ``space``), as :class:`_ExactNumbers` reads them."""

    def root_sum(x: Fraction) -> RootSum:
        return RootSum(space, {0: x} if x else {})

    def poly(coefficients):
        return tuple(root_sum(x) for x in coefficients)

    return Construction(
        c.band,
        tuple(root_sum(x) for x in c.denominators_at_h),
        tuple(poly(row) for row in c.homogeneous),
        tuple((tuple(poly(num) for num in nums), poly(den)) for nums, den in c.pieces),
    )


def _rational_band(hq, uq, count: int, p: int, rows) -> list[tuple[int, tuple[Fraction, ...]]]:
    """N(H) exactly, row by row as (first column, values), for rational H and U."""
    band, _, _ = collocation([mpq(h) for h in hq], [mpq(u) for u in uq], [MPQ(1)] * count, [()] * count, p, rows)
    return [(lo, tuple(fraction(v) for v in values)) for lo, values in band]


def _forecast(band_q, radicands, qs) -> int:
    """:func:`forecast_loss` for the system N·(D·P) = diag(W(h))·Q that
    :func:`_rational_enclosures` solves, with floating weights."""
    try:
        w = [float(r) ** 0.25 for r in radicands]
        rhs = [[sum(float(v) * w[lo + k] for k, v in enumerate(values)) * float(x) for x in q]
               for (lo, values), q in zip(band_q, qs)]
    except (ArithmeticError, ValueError):
        return 0
    return forecast_loss(band_q, rhs)


def _rational_enclosures(band_q, uq, radicands, qs, p, spans):
    """The construction in interval arithmetic for rational H and U: the
    collocation band and the basis polynomials are rational, computed exactly
    once (the polynomials on first use) and only enclosed at each precision;
    the weights and the solve are intervals."""
    polys_q: list = []

    def compute(prec):
        def enclose(values):
            return tuple(Interval.enclose(v, prec) for v in values)

        if not polys_q:
            u = [mpq(x) for x in uq]
            polys_q.extend([tuple(fraction(c) for c in poly) for poly in span_polynomials(u, j, p)[p]] for j in spans)
        w_iv = [Interval.enclose(r, prec).sqrt().sqrt() for r in radicands]
        band = [(lo, enclose(values)) for lo, values in band_q]
        at_h, rhs = [], []
        for (lo, values), q in zip(band, qs):
            w_h = sum((w_iv[lo + k] * v for k, v in enumerate(values[1:], 1)), w_iv[lo] * values[0])
            at_h.append(w_h)
            rhs.append([w_h * x for x in q])
        polys = [[enclose(poly) for poly in local] for local in polys_q]
        return solve_and_combine(band, at_h, rhs, polys, w_iv, p, spans), w_iv

    return compute


class _CertifiedNumbers(_Numbers):
    """Values delivered through enclosures: ``compute(prec)`` runs the
    construction in interval arithmetic.  ``guard()``, if given, forecasts the
    bits the interval solve loses; a request for ``prec`` bits then computes
    at prec + guard, so that the first precision a decimal tries usually
    suffices (the enclosures are rigorous at any precision; the guard only
    saves retries)."""

    def __init__(self, *args, compute, guard: Callable[[], int] | None = None):
        super().__init__(*args, exact=False)
        self._compute = compute
        self._guard_fn = guard
        self._cache: dict[int, Any] = {}

    @cached_property
    def _guard(self) -> int:
        return self._guard_fn() if self._guard_fn is not None else 0

    def at(self, prec: int) -> tuple[Construction, list[Interval]]:
        if prec not in self._cache:
            try:
                self._cache[prec] = self._compute(prec + self._guard)
            except ArithmeticError as error:
                self._cache[prec] = error
        result = self._cache[prec]
        if isinstance(result, ArithmeticError):
            raise result
        return result

    def _real(self, extract) -> Real:
        return Real.certified(lambda prec: extract(prec, *self.at(prec)))

    def _basis_entry(self, r, c):
        if r in (0, len(self.points) - 1):
            return Real.rational(1)  # the only nonzero entry of the first and last rows
        return self._real(lambda prec, k, w: k.band[r][1][c - k.band[r][0]])

    def _rational_entry(self, r, c):
        if r in (0, len(self.points) - 1):
            return Real.rational(1)
        return self._real(lambda prec, k, w: k.band[r][1][c - k.band[r][0]] * w[c] / k.denominators_at_h[r])

    def homogeneous(self, i, d):
        return self._real(lambda prec, k, w: k.homogeneous[i][d])

    def _control_point(self, i, d):
        return self._real(lambda prec, k, w: k.homogeneous[i][d] / w[i])

    def coordinates(self, spans):
        p = self.degree

        def coefficient(s, d, e):
            if d is None:
                return self._real(lambda prec, k, w: k.pieces[s][1][e])
            return self._real(lambda prec, k, w: k.pieces[s][0][d][e])

        return tuple(
            SpanFunction(
                span,
                tuple(tuple(coefficient(s, d, e) for e in range(p + 1)) for d in range(len(self.points[0]))),
                tuple(coefficient(s, None, e) for e in range(p + 1)),
            )
            for s, span in enumerate(spans)
        )

    def derivative_at(self, s, d, x, order):
        return self._real(
            lambda prec, k, w: _derivative_enclosure(k.pieces[s][0][d], k.pieces[s][1], enclose_expr(x, prec), order)
        )


def _derivative_enclosure(num, den, x, order):
    """x^(k) from num = den·x by Leibniz: x^(k) = (num^(k) - Σ_{j=1}^{k} C(k,j) den^(j) x^(k-j)) / den."""
    nums, dens = [tuple(num)], [tuple(den)]
    for _ in range(order):
        nums.append(_poly.derivative(nums[-1]))
        dens.append(_poly.derivative(dens[-1]))
    n_at = [_poly.evaluate(a, x) for a in nums]
    d_at = [_poly.evaluate(a, x) for a in dens]
    values = []
    for k in range(order + 1):
        acc = n_at[k]
        for j in range(1, k + 1):
            acc = acc - d_at[j] * values[k - j] * math.comb(k, j)
        values.append(acc / d_at[0])
    return values[order]


# -- building a curve -------------------------------------------------------


def interpolate(
    points: Sequence[Sequence],
    degree: int = 3,
    parametrization: Literal["uniform", "chord", "centripetal"] | Sequence = "uniform",
    knots: Literal["uniform", "average", "centroid"] | Sequence = "uniform",
    weights: Literal["centroid", "unit"] | Sequence = "centroid",
) -> Curve:
    """The simple clamped interpolating NURBS curve of ``degree`` through ``points``
    (thesis Def. 6, section 1.2): C(h_i) = Q_i with n+1 control points and no end
    conditions.

    ``parametrization``, ``knots`` and ``weights`` name a method of chapter 2 or
    give the values explicitly (exact numbers or strings such as ``"1/3"``).

    >>> c = interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
    >>> c.knots
    (0, 0, 0, 1/2, 1, 1, 1)
    >>> [[p.exact for p in P] for P in c.control_points]
    [[0, 0], [1/4, 9/4], [15/4, 9/4], [4, 0]]
    >>> [v.exact for v in c(sympy.Rational(1, 3))]
    [1, 2]
    """
    qs = as_points(points)
    p = _check_degree(degree, len(qs))
    if all(q == qs[0] for q in qs):
        raise DegenerateDataError(f"all {len(qs)} points are equal to [{', '.join(map(str, qs[0]))}]")
    n = len(qs) - 1

    param_name, hs = _parameters(qs, parametrization)
    knot_name, us = _knots(qs, p, knots, hs)
    weight_name, radicands = _weights(qs, weights)

    spans = nonempty_spans(us)
    rational = all(v.is_Rational for v in hs + us)
    if rational:
        hq = [Fraction(int(v.p), int(v.q)) for v in hs]
        uq = [Fraction(int(v.p), int(v.q)) for v in us]
        rows = locate_parameters(n + 1, len(us), p, spans, lambda r, j: (hq[r] > uq[j]) - (hq[r] < uq[j]))
    else:
        rows = locate_parameters(n + 1, len(us), p, spans, _exact_cmp(qs, p, parametrization, knots, hs, us))
    check_schoenberg_whitney(rows, p, lambda i: (_show(hs[i]), _show(us[i]), _show(us[i + p + 1])))

    common = (qs, p, rows, spans, radicands)
    if rational:
        space = RootBasis()
        space.classify(Fraction(1))  # class 0 is the rationals, with representative 1
        ws = [space.root(r) for r in radicands]
        wq = [w.rational_value() for w in ws]
        if all(x is not None for x in wq):
            construction = _over_rationals(rational_construction(hq, uq, wq, qs, p, rows, spans), space)
            data = _ExactNumbers(*common, construction=construction, weights=ws)
        else:
            band = _rational_band(hq, uq, n + 1, p, rows)
            data = _DeferredNumbers(
                *common,
                build=lambda: root_sum_construction(hq, uq, ws, space, qs, p, rows, spans),
                band=band,
                weights=ws,
                certified=_CertifiedNumbers(
                    *common, compute=_rational_enclosures(band, uq, radicands, qs, p, spans),
                    guard=lambda: _forecast(band, radicands, qs),
                ),
            )
    else:
        def compute(prec):
            h_iv, u_iv = _enclosures(qs, p, parametrization, knots, hs, us, prec)
            w_iv = [Interval.enclose(r, prec).sqrt().sqrt() for r in radicands]
            return construct(h_iv, u_iv, w_iv, qs, p, rows, spans), w_iv

        data = _CertifiedNumbers(*common, compute=compute)
        data.at(128)  # fail early on anything but precision

    return Curve(
        points=tuple(tuple(to_sympy(c) for c in q) for q in qs),
        degree=p,
        parametrization=param_name,
        knot_vector=knot_name,
        weighting=weight_name,
        parameters=hs,
        knots=us,
        _data=data,
    )


def _check_degree(degree, count: int) -> int:
    if not isinstance(degree, int) or isinstance(degree, bool):
        raise DegreeError(f"degree must be an integer, got {degree!r}")
    if degree < 1:
        raise DegreeError(f"degree must be at least 1, got {degree}")
    if count < degree + 1:
        raise DegreeError(f"degree {degree} needs at least {degree + 1} points (p+1), got {count}")
    return degree


def _parameters(qs, method):
    if isinstance(method, str):
        if method not in PARAMETRIZATIONS:
            raise MethodError(
                f"unknown parametrization {method!r}; expected one of {', '.join(PARAMETRIZATIONS)}"
            )
        return method, parameter_vector(qs, method)
    return "explicit", tuple(to_sympy(h) for h in check_parameters(method, len(qs)))


def _knots(qs, p, method, hs):
    n = len(qs) - 1
    if isinstance(method, str):
        if method not in KNOT_METHODS:
            raise MethodError(f"unknown knot vector {method!r}; expected one of {', '.join(KNOT_METHODS)}")
        return method, knot_vector(qs, p, method, parameters=hs)
    return "explicit", tuple(to_sympy(u) for u in check_knots(method, n + p + 2, p))


def _weights(qs, method):
    name = method if isinstance(method, str) else "explicit"
    return name, weight_radicands(qs, method)


def _enclosures(qs, p, parametrization, knots, hs, us, prec):
    """Intervals around H and U at ``prec`` bits, computed by the same formulas as
    the exact values (explicit vectors are rational and enclosed directly)."""
    arithmetic = interval_arithmetic(prec)
    if isinstance(parametrization, str):
        h_iv = parameter_vector(qs, parametrization, arithmetic=arithmetic)
    else:
        h_iv = tuple(Interval.enclose(Fraction(int(h.p), int(h.q)), prec) for h in hs)
    if isinstance(knots, str):
        u_iv = knot_vector(qs, p, knots, parameters=h_iv, arithmetic=arithmetic)
    else:
        u_iv = tuple(Interval.enclose(Fraction(int(u.p), int(u.q)), prec) for u in us)
    return h_iv, u_iv


def _exact_cmp(qs, p, parametrization, knots, hs, us):
    """Compare h_r with u_j exactly: intervals first, SymPy when they overlap."""
    h_iv, u_iv = _enclosures(qs, p, parametrization, knots, hs, us, 128)

    def cmp(r, j):
        a, b = h_iv[r], u_iv[j]
        if a < b:
            return -1
        if a > b:
            return 1
        return compare(hs[r], us[j])

    return cmp


def _show(value: sympy.Expr) -> str:
    if value.is_Rational:
        return str(value)
    return f"≈{Real.from_expr(value).decimal(6)}"
