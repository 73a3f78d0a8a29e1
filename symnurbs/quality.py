"""Quality metrics of an interpolating curve against its data (thesis chapter 4).

Chapter 4 of the thesis sorts its nine methods (Table 2) into "very precise",
"medium" and "imprecise" by an "error" it never defines.  This module defines the
measures instead; :mod:`symnurbs.compare_methods` applies them to the nine methods.
Every metric is *lower is better*, and every one is computed from the per-span
polynomials of eq. (20)–(21) (``Curve.coordinates()``), never by evaluating SymPy
expressions in a loop.

The metrics (each function's docstring gives the details)
---------------------------------------------------------
- arc-length excess (:func:`arc_length_excess`): L_curve / L_polygon − 1, with
  L_curve = ∫_0^1 |C'(u)| du and L_polygon = Σ |Q_{i+1} − Q_i|;
- maximum and mean distance from the data polygon (:func:`polygon_distance`):
  d(u) = distance from C(u) to the union of the segments Q_i Q_{i+1};
  max_u d(u), and (1/L_curve) ∫ d ds, the mean with respect to arc length;
- bending energy (:func:`bending_energy`): ∫ κ² ds;
- inflections (:func:`inflections`): sign changes of the signed curvature
  x'y'' − y'x'' of a planar curve, against the turning-sign changes of the data
  polygon (:func:`polygon_turning_changes`);
- max |P_i − Q_i| (:func:`max_control_deviation`);
- parametric speed ratio (:func:`speed_range`): max |C'| / min |C'|.

What is proven and what is estimated
------------------------------------
- **exact**: the turning-sign changes of the data polygon; the inflection count
  of a curve whose span polynomials have rational coefficients (unit weights on
  rational H and U), by SymPy's exact real-root counting over QQ;
- **certified** (every digit proven by interval arithmetic): ``max |P_i − Q_i|``;
  the inflection count of every other curve (a Bernstein subdivision in interval
  arithmetic that proves each sign change; if it cannot, the count is ``None``
  with the reason, never a guess); the polygon length;
- **quadrature estimates** (mpmath tanh–sinh with its own error estimate, which
  is an estimate and not a bound): arc length and its excess, bending energy, the
  mean distance from the data polygon;
- **numerical extrema** (no error bound): the maximum distance from the data
  polygon (dense sampling refined by golden-section search) and the parametric
  speed ratio (sign changes of the critical-point polynomial on a grid, bisected).

The numeric work runs on ``mpf`` midpoints of :data:`COEFFICIENT_BITS`-bit
enclosures of the exact coefficients, at :data:`WORKING_DIGITS` decimal digits.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from fractions import Fraction
from typing import Callable, Sequence

import mpmath
import sympy
from mpmath import mp, mpf
from mpmath.libmp import to_rational

from ._interval import Interval, PrecisionTooLow
from .basis import U
from .compare import compare
from .curve import Curve
from .numbers import Real, decimal_of_fraction, enclose_expr

__all__ = [
    "Estimate",
    "Inflections",
    "Deviation",
    "SpeedRange",
    "Quality",
    "measure",
    "polygon_length",
    "arc_length",
    "arc_length_excess",
    "bending_energy",
    "polygon_distance",
    "inflections",
    "polygon_turning_changes",
    "max_control_deviation",
    "speed_range",
    "curvature_numerators",
    "curvature_expressions",
    "curve_samples",
    "mpf_decimal",
    "COEFFICIENT_BITS",
    "WORKING_DIGITS",
    "SAMPLES_PER_SPAN",
]

#: Precision, in bits, of the coefficient enclosures the numeric work starts from (≈ 60 digits).
COEFFICIENT_BITS = 200
#: Decimal working precision of quadrature, root finding and searches.
WORKING_DIGITS = 20
#: Samples per span for locating kinks and maxima of the distance from the polygon.
SAMPLES_PER_SPAN = 32
#: Grid points per span on which sign changes of the speed's critical polynomial are sought.
_SPEED_GRID = 128
#: Working precisions, in bits, that the certified inflection count tries in turn.
_INFLECTION_BITS = (128, 256, 512, 1024)
_MAX_DEPTH = 48


def mpf_decimal(x: mpf, digits: int) -> str:
    """An mpf as a decimal string in the format of certified decimals, correctly
    rounded from its exact binary value ("inf" for an infinite value)."""
    if mpmath.isinf(x) or mpmath.isnan(x):
        return str(x)
    p, q = to_rational(x._mpf_)
    return decimal_of_fraction(Fraction(p, q), digits)


# -- result types ------------------------------------------------------------------


@dataclass(frozen=True)
class Estimate:
    """A numerically computed value with the error estimate of its method
    (``error`` is ``None`` where the method gives none)."""

    value: mpf
    error: mpf | None
    method: str

    def decimal(self, digits: int = 6) -> str:
        """The value correctly rounded to ``digits`` significant digits (the
        rounding is exact; the value itself is an estimate, see ``error``)."""
        return mpf_decimal(self.value, digits)

    def __float__(self) -> float:
        return float(self.value)


@dataclass(frozen=True)
class Inflections:
    """Sign changes of the signed curvature of a planar curve, against the
    turning-sign changes of its data polygon.

    ``curve`` is ``None`` when the count could not be proven (``reason`` says
    why).  ``locations`` are isolating intervals ``(lo, hi)`` of the parameter u,
    one per sign change (a sign change across a knot is the point interval there).
    """

    curve: int | None
    polygon: int
    method: str
    locations: tuple[tuple[Fraction, Fraction], ...] = ()
    reason: str | None = None

    @property
    def excess(self) -> int | None:
        """|curve − polygon|: how far the curve's count is from the polygon's."""
        return None if self.curve is None else abs(self.curve - self.polygon)

    @property
    def certified(self) -> bool:
        return self.curve is not None


@dataclass(frozen=True)
class Deviation:
    """max_i |P_i − Q_i| (a certified :class:`Real`) and the index where it occurs."""

    value: Real
    index: int


@dataclass(frozen=True)
class SpeedRange:
    """min and max of |C'(u)| over [0, 1] and the ratio max/min (≥ 1)."""

    minimum: mpf
    maximum: mpf
    method: str

    @property
    def ratio(self) -> mpf:
        return self.maximum / self.minimum if self.minimum else mpmath.inf


@dataclass(frozen=True)
class Quality:
    """All metrics of one curve (see :func:`measure`)."""

    polygon_length: Real
    arc_length: Estimate
    arc_length_excess: Estimate
    max_distance: Estimate
    mean_distance: Estimate
    bending_energy: Estimate
    inflections: Inflections | None
    max_control_deviation: Deviation
    speed: SpeedRange


# -- polynomials (ascending coefficients, any ring) -------------------------------------


def _pmul(a, b):
    out = [a[0] * 0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] = out[i + j] + x * y
    return tuple(out)


def _padd(a, b):
    if len(a) < len(b):
        a, b = b, a
    return tuple(x + y for x, y in zip(a, b)) + tuple(a[len(b):])


def _psub(a, b):
    return _padd(a, tuple(-y for y in b))


def _pder(a):
    return tuple(a[k] * k for k in range(1, len(a))) or (a[0] * 0,)


def _peval(a, u):
    result = a[-1]
    for x in reversed(a[:-1]):
        result = result * u + x
    return result


def _local(a, start, width):
    """q(t) = a(start + width·t): the span's polynomial in its local parameter t ∈ [0, 1]
    (better conditioned than the global powers of u on short spans)."""
    c = list(a)
    n = len(c) - 1
    for i in range(n):  # Taylor shift: c(u) -> c(start + s)
        for j in range(n - 1, i - 1, -1):
            c[j] = c[j] + c[j + 1] * start
    return tuple(c[k] * width**k for k in range(n + 1))


def _speed_polynomial(numerators, denominator):
    """A = Σ_d G_d² with G_d = N_d'W − N_dW', so that C' = G/W² and |C'|² = A/W⁴."""
    g = [_psub(_pmul(_pder(n), denominator), _pmul(n, _pder(denominator))) for n in numerators]
    a = _pmul(g[0], g[0])
    for gd in g[1:]:
        a = _padd(a, _pmul(gd, gd))
    return a


# -- the numeric form of a curve -----------------------------------------------------


def _mpf(x: Fraction) -> mpf:
    return mpf(x.numerator) / x.denominator


def _midpoint(interval: Interval) -> mpf:
    return _mpf((interval.lo + interval.hi) / 2)


def _jet(coefficients: Sequence[mpf], t: mpf) -> tuple[mpf, mpf, mpf]:
    """p(t), p'(t), p''(t) by Horner's rule."""
    f = df = half = coefficients[0] * 0
    for c in reversed(coefficients):
        half = half * t + df
        df = df * t + f
        f = f * t + c
    return f, df, 2 * half


# The integrands run thousands of times per curve, and mpf arithmetic costs
# microseconds per operation in pure Python.  They therefore evaluate the span
# polynomials in fixed point: a value v is the Python integer round(v·2^_FIX), and
# each operation errs by at most 2^-_FIX absolutely -- about 30 digits more than
# WORKING_DIGITS on these well-scaled polynomials in t ∈ [0, 1].  Five to ten times
# faster than mpf.
_FIX = int(WORKING_DIGITS * 3.33) + 100


def _to_fixed(x: mpf) -> int:
    return int(mpmath.ldexp(x, _FIX))


def _from_fixed(n: int) -> mpf:
    return mpf((n, -_FIX))


def _fx_eval(cs, t: int) -> int:
    result = cs[-1]
    for c in reversed(cs[:-1]):
        result = ((result * t) >> _FIX) + c
    return result


def _fx_mul(a: int, b: int) -> int:
    return (a * b) >> _FIX


def _fx_div(a: int, b: int) -> int:
    return (a << _FIX) // b


def _fx_sqrt(a: int) -> int:
    return math.isqrt(a << _FIX) if a > 0 else 0


class _Piece:
    """One span ⟨a, b) of eq. (20)–(21) in its local parameter t = (u − a)/(b − a):
    x_d = N_d(t)/W(t), with the derived polynomials A (|dC/dt|² = A/W⁴) and, on
    planar curves, D (x_t y_tt − y_t x_tt = D/W³); mpf and fixed-point copies."""

    def __init__(self, a: mpf, b: mpf, numerators, denominator):
        self.a, self.b, self.width = a, b, b - a
        self.numerators = tuple(_local(n, a, self.width) for n in numerators)
        self.denominator = _local(denominator, a, self.width)
        self.a_poly = _speed_polynomial(self.numerators, self.denominator)
        self.d_poly = (
            _determinant_polynomial(self.numerators, self.denominator) if len(numerators) == 2 else None
        )
        fixed = lambda cs: tuple(_to_fixed(c) for c in cs)  # noqa: E731
        self._num = tuple(fixed(n) for n in self.numerators)
        self._den, self._a = fixed(self.denominator), fixed(self.a_poly)
        self._d = None if self.d_poly is None else fixed(self.d_poly)

    def u(self, t: mpf) -> mpf:
        return self.a + self.width * t

    def point_fixed(self, t: int) -> list[int]:
        w = _fx_eval(self._den, t)
        return [_fx_div(_fx_eval(n, t), w) for n in self._num]

    def point(self, t: mpf) -> list[mpf]:
        return [_from_fixed(x) for x in self.point_fixed(_to_fixed(t))]

    def _speed_fixed(self, t: int) -> int:
        w = _fx_eval(self._den, t)
        return _fx_div(_fx_sqrt(_fx_eval(self._a, t)), _fx_mul(w, w))

    def speed(self, t: mpf) -> mpf:
        """|dC/dt| = sqrt(A)/W² (divide by the width for |dC/du|)."""
        return _from_fixed(self._speed_fixed(_to_fixed(t)))

    def curvature_squared_speed(self, t: mpf) -> mpf:
        """κ²·|dC/dt|: D²W⁴/A^(5/2) on planar curves, else (|C'|²|C''|² − (C'·C'')²)/|C'|⁵."""
        if self._d is not None:
            x = _to_fixed(t)
            a, d, w = _fx_eval(self._a, x), _fx_eval(self._d, x), _fx_eval(self._den, x)
            w2 = _fx_mul(w, w)
            denominator = _fx_mul(_fx_mul(a, a), _fx_sqrt(a))
            if denominator <= 0:
                return mpmath.inf  # a cusp: the curve stops, κ is unbounded
            return _from_fixed(_fx_div(_fx_mul(_fx_mul(d, d), _fx_mul(w2, w2)), denominator))
        _, d1, d2 = self.jet(t)
        s2 = _dot(d1, d1)
        return max(s2 * _dot(d2, d2) - _dot(d1, d2) ** 2, mpf(0)) / (s2 * s2 * mpmath.sqrt(s2))

    def jet(self, t: mpf) -> tuple[list[mpf], list[mpf], list[mpf]]:
        """C, dC/dt, d²C/dt² from N = W·x: x' = (N' − W'x)/W, x'' = (N'' − 2W'x' − W''x)/W."""
        return _float_jet(self.numerators, self.denominator, t)


class _Numeric:
    """A curve's spans and data as mpf numbers, converted once from
    :data:`COEFFICIENT_BITS`-bit enclosures."""

    def __init__(self, curve: Curve):
        self.curve = curve
        with mp.workdps(WORKING_DIGITS + 40):
            self.pieces = tuple(_piece(f) for f in curve.coordinates())
            self.points = tuple(tuple(_mpf(Fraction(int(c.p), int(c.q))) for c in q) for q in curve.points)
            self.parameters = tuple(_midpoint(enclose_expr(h, COEFFICIENT_BITS)) for h in curve.parameters)
            self.polygon_length = _midpoint(polygon_length(curve).enclosure(COEFFICIENT_BITS))


def _piece(f) -> _Piece:
    a, b = (_midpoint(enclose_expr(sympy.sympify(x), COEFFICIENT_BITS)) for x in f.span)
    convert = lambda cs: tuple(_midpoint(c.enclosure(COEFFICIENT_BITS)) for c in cs)  # noqa: E731
    return _Piece(a, b, tuple(convert(num) for num in f.numerators), convert(f.denominator))


#: The numeric form of each live curve, made once (a curve is immutable).
_NUMERIC: "weakref.WeakKeyDictionary[Curve, _Numeric]" = weakref.WeakKeyDictionary()


def _numeric(curve) -> _Numeric:
    if isinstance(curve, _Numeric):
        return curve
    if curve not in _NUMERIC:
        _NUMERIC[curve] = _Numeric(curve)
    return _NUMERIC[curve]


def _dot(a, b) -> mpf:
    return mpmath.fsum(x * y for x, y in zip(a, b))


def _integrate(function: Callable[[mpf], mpf], lo: mpf, hi: mpf, depth: int = 0) -> tuple[mpf, mpf]:
    """∫_lo^hi by tanh–sinh quadrature with its error estimate, halving the interval
    while the estimate is above 10^-(WORKING_DIGITS − 5) relative."""
    if hi <= lo:
        return mpf(0), mpf(0)
    value, error = mpmath.quad(function, [lo, hi], error=True)
    if error <= mpf(10) ** (5 - WORKING_DIGITS) * (abs(value) + mpf(10) ** -WORKING_DIGITS) or depth >= 12:
        return value, error
    m = (lo + hi) / 2
    v1, e1 = _integrate(function, lo, m, depth + 1)
    v2, e2 = _integrate(function, m, hi, depth + 1)
    return v1 + v2, e1 + e2


def _quadrature_method() -> str:
    return f"mpmath.quad (tanh-sinh) per span at {WORKING_DIGITS} digits, adaptive halving"


# -- lengths and bending ---------------------------------------------------------------


def polygon_length(curve: Curve) -> Real:
    """L_polygon = Σ |Q_{i+1} − Q_i|, exact (a sum of square roots) with certified decimals."""
    q = curve.points
    total = sympy.Add(*[
        sympy.sqrt(sum((b - a) ** 2 for a, b in zip(q[i], q[i + 1]))) for i in range(len(q) - 1)
    ])
    return Real.from_expr(total)


def arc_length(curve) -> Estimate:
    """L_curve = ∫_0^1 |C'(u)| du, span by span (tanh–sinh quadrature, error estimated)."""
    data = _numeric(curve)
    with mp.workdps(WORKING_DIGITS):
        value, error = _sum(_integrate(p.speed, mpf(0), mpf(1)) for p in data.pieces)
    return Estimate(value, error, _quadrature_method())


def _sum(pairs) -> tuple[mpf, mpf]:
    value, error = mpf(0), mpf(0)
    for v, e in pairs:
        value, error = value + v, error + e
    return value, error


def arc_length_excess(curve, length: Estimate | None = None) -> Estimate:
    """L_curve / L_polygon − 1.  Never negative: a curve through Q_0, …, Q_n in that
    order is at least as long as the polygon (triangle inequality)."""
    data = _numeric(curve)
    length = length or arc_length(data)
    with mp.workdps(WORKING_DIGITS):
        lp = data.polygon_length
        return Estimate(length.value / lp - 1, length.error / lp, length.method + ", over the certified L_polygon")


def bending_energy(curve) -> Estimate:
    """E = ∫ κ² ds = ∫_0^1 κ(u)²|C'(u)| du (tanh–sinh quadrature, error estimated).

    It scales as 1/length: compare curves through the same data only."""
    data = _numeric(curve)
    with mp.workdps(WORKING_DIGITS):
        value, error = _sum(_integrate(p.curvature_squared_speed, mpf(0), mpf(1)) for p in data.pieces)
    return Estimate(value, error, _quadrature_method())


# -- distance from the data polygon -------------------------------------------------


class _Polyline:
    """Distance of a point to the data polygon Q_0 Q_1 … Q_n (a union of closed
    segments), in fixed point like the integrands."""

    def __init__(self, points):
        self.segments = []
        for a, b in zip(points, points[1:]):
            a, e = [_to_fixed(x) for x in a], [_to_fixed(y - x) for x, y in zip(a, b)]
            if any(e):  # a repeated point adds no segment; its neighbours hold the vertex
                self.segments.append((a, e, _fx_dot(e, e)))

    def state(self, p: list[int]) -> tuple[int, int, int]:
        """(segment j, part, side) of the nearest segment: part 0/2 when the nearest
        point is the start/end vertex, 1 inside, and the side of it (planar data).
        The distance is smooth wherever the state stays the same."""
        best, state = None, None
        for j, (a, e, ee) in enumerate(self.segments):
            r = [x - y for x, y in zip(p, a)]
            t = _fx_div(_fx_dot(r, e), ee)
            part = 0 if t < 0 else (2 if t > 1 << _FIX else 1)
            t = min(max(t, 0), 1 << _FIX)
            d = [x - _fx_mul(t, y) for x, y in zip(r, e)]
            d2 = _fx_dot(d, d)
            if best is None or d2 < best:
                cross = e[0] * r[1] - e[1] * r[0]
                side = (cross > 0) - (cross < 0) if len(p) == 2 and part == 1 else 0
                best, state = d2, (j, part, side)
        return state

    def distance(self, p: list[int], state) -> int:
        """The distance from p to the part ``state`` names (the nearest one when
        ``state`` is p's own state)."""
        j, part, _ = state
        a, e, ee = self.segments[j]
        r = [x - y for x, y in zip(p, a)]
        if part == 0:
            return _fx_sqrt(_fx_dot(r, r))
        if part == 2:
            s = [x - y for x, y in zip(r, e)]
            return _fx_sqrt(_fx_dot(s, s))
        t = _fx_div(_fx_dot(r, e), ee)
        d = [x - _fx_mul(t, y) for x, y in zip(r, e)]
        return _fx_sqrt(_fx_dot(d, d))


def _fx_dot(a, b) -> int:
    return sum(x * y for x, y in zip(a, b)) >> _FIX


def polygon_distance(curve, length: Estimate | None = None) -> tuple[Estimate, Estimate]:
    """(maximum, mean) distance of the curve from the data polygon.

    d(u) = min over the segments [Q_j, Q_{j+1}] of the distance from C(u) to the
    segment.  maximum = max_{u ∈ [0,1]} d(u); mean = (1/L_curve) ∫ d ds
    = (1/L) ∫_0^1 d(u)|C'(u)| du, the mean with respect to arc length.

    d is smooth except where the nearest segment, the part of it (an end or the
    inside) or the side of it changes, and at the data points (d(h_i) = 0).  Those
    kinks are located by :data:`SAMPLES_PER_SPAN` samples per span and bisection;
    between them d is one smooth formula, integrated by quadrature and maximized by
    golden-section search from the best of a few samples (kinks are candidates too).
    """
    data = _numeric(curve)
    length = length or arc_length(data)
    with mp.workdps(WORKING_DIGITS):
        polyline = _Polyline(data.points)
        total, error, best = mpf(0), mpf(0), mpf(0)
        for piece in data.pieces:
            for lo, hi, state in _smooth_pieces(piece, polyline, data.parameters):
                d = lambda t, p=piece, s=state: _from_fixed(polyline.distance(p.point_fixed(_to_fixed(t)), s))  # noqa: E731
                v, e = _integrate(lambda t, p=piece, s=state: _distance_speed(p, polyline, s, t), lo, hi)
                total, error = total + v, error + e
                best = max(best, _maximize(d, lo, hi))
        mean = Estimate(
            total / length.value, error / length.value,
            f"{_quadrature_method()}, between kinks located by {SAMPLES_PER_SPAN} samples per span",
        )
        maximum = Estimate(best, None, f"{SAMPLES_PER_SPAN} samples per span, golden-section refinement")
    return maximum, mean


def _distance_speed(piece: _Piece, polyline: _Polyline, state, t: mpf) -> mpf:
    x = _to_fixed(t)
    return _from_fixed(_fx_mul(polyline.distance(piece.point_fixed(x), state), piece._speed_fixed(x)))


def _smooth_pieces(piece: _Piece, polyline: _Polyline, parameters) -> list:
    """(t_lo, t_hi, state) pieces of one span, split at the data parameters inside
    it and at the located changes of state."""
    inside = sorted((h - piece.a) / piece.width for h in parameters if piece.a < h < piece.b)
    cuts = [mpf(0)] + inside + [mpf(1)]
    state = lambda t: polyline.state(piece.point_fixed(_to_fixed(t)))  # noqa: E731
    per = max(2, SAMPLES_PER_SPAN // (len(cuts) - 1))
    out = []
    for lo, hi in zip(cuts, cuts[1:]):
        nudge = (hi - lo) * mpf(10) ** -8  # at a data point itself the state is ambiguous (d = 0)
        grid = [lo + nudge] + [lo + (hi - lo) * k / per for k in range(1, per)] + [hi - nudge]
        states = [state(t) for t in grid]
        edges = [lo]
        for k in range(len(grid) - 1):
            if states[k] != states[k + 1]:
                edges.append(_bisect_state(state, grid[k], grid[k + 1], states[k]))
        edges.append(hi)
        kept = [states[0]] + [states[k + 1] for k in range(len(grid) - 1) if states[k] != states[k + 1]]
        out += [(x, y, s) for x, y, s in zip(edges, edges[1:], kept)]
    return out


def _bisect_state(state, t0, t1, s0) -> mpf:
    """Where the state changes between t0 and t1, to half the working digits (an
    error δ in a kink's place changes the integral by O(δ²))."""
    tolerance = (t1 - t0) * mpf(10) ** (-(WORKING_DIGITS // 2))
    while t1 - t0 > tolerance:
        m = (t0 + t1) / 2
        if state(m) == s0:
            t0 = m
        else:
            t1 = m
    return (t0 + t1) / 2


def _maximize(f, lo, hi) -> mpf:
    """max of f on [lo, hi]: the best of a few samples (ends included), refined by
    golden-section search between its neighbours."""
    count = 6
    grid = [lo + (hi - lo) * k / count for k in range(count + 1)]
    values = [f(t) for t in grid]
    k = max(range(len(grid)), key=lambda i: values[i])
    best = values[k]
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, count)]
    ratio = (mpmath.sqrt(5) - 1) / 2
    x1, x2 = b - ratio * (b - a), a + ratio * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(int(WORKING_DIGITS * 2.4)):  # 0.618^n below 10^-(digits/2)
        if f1 > f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - ratio * (b - a)
            f1 = f(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + ratio * (b - a)
            f2 = f(x2)
    return max(best, f1, f2)


# -- parametric speed ----------------------------------------------------------------


def speed_range(curve) -> SpeedRange:
    """min and max over u of the parametric speed |C'(u)|.

    On a span, |C'|² = A/W⁴ with A = Σ_d (N_d'W − N_dW')², so its extrema lie at the
    span ends or where S = A'W − 4AW' changes sign.  Those are located on a grid of
    :data:`_SPEED_GRID` points per span and bisected (a pair of sign changes closer
    than the grid spacing could be missed; no error bound is claimed).
    The ratio max/min is 1 exactly for a curve traversed at constant speed.
    """
    data = _numeric(curve)
    values = []
    with mp.workdps(WORKING_DIGITS):
        for piece in data.pieces:
            w, a = piece.denominator, piece.a_poly
            critical = tuple(_to_fixed(c) for c in _psub(_pmul(_pder(a), w), _pmul(_pmul(a, _pder(w)), (mpf(4),))))
            grid = [(1 << _FIX) * k // _SPEED_GRID for k in range(_SPEED_GRID + 1)]
            signs = [_fx_eval(critical, t) for t in grid]
            candidates = list(grid)
            for k in range(_SPEED_GRID):
                if (signs[k] < 0) != (signs[k + 1] < 0):
                    candidates.append(_fx_bisect(critical, grid[k], grid[k + 1]))
            # |dC/du| = |dC/dt| / width
            values += [_from_fixed(piece._speed_fixed(t)) / piece.width for t in candidates]
        return SpeedRange(
            min(values), max(values),
            f"span ends and sign changes of A'W - 4AW' on {_SPEED_GRID} grid points per span, bisected",
        )



def _fx_bisect(poly, lo: int, hi: int) -> int:
    """A sign change of the fixed-point polynomial between lo and hi, to the last bit."""
    negative = _fx_eval(poly, lo) < 0
    while hi - lo > 1:
        m = (lo + hi) // 2
        if (_fx_eval(poly, m) < 0) == negative:
            lo = m
        else:
            hi = m
    return lo


# -- control points ------------------------------------------------------------------


def max_control_deviation(curve: Curve) -> Deviation:
    """max_i |P_i − Q_i|, the distance of each control point from its data point,
    certified (every printed digit proven); exact on exact curves.

    The index is that of a control point whose distance is certainly maximal (the
    first of them where several are equal)."""
    distances = [_distance_real(p, q) for p, q in zip(curve.control_points, curve.points)]
    index = _certain_argmax(distances)
    return Deviation(distances[index], index)


def _distance_real(p, q) -> Real:
    def enclose(prec):
        total = Interval.enclose(0, prec)
        for c, x in zip(p, q):
            total = total + (c.enclosure(prec) - Fraction(int(x.p), int(x.q))) ** 2
        if total.is_point_zero():
            return total
        return total.sqrt()

    exact = None
    if all(c.is_exact for c in p):
        exact = lambda: sympy.sqrt(sympy.Add(*[(c.exact - x) ** 2 for c, x in zip(p, q)]))  # noqa: E731
    zero = all(c.is_rational and c.fraction == Fraction(int(x.p), int(x.q)) for c, x in zip(p, q))
    return Real(exact_fn=exact, enclose=enclose, zero=True if zero else None)


def _certain_argmax(values: Sequence[Real]) -> int:
    """The index of a maximum, decided by enclosures at rising precision; among
    values that cannot be separated at the highest precision, the first."""
    candidates = list(range(len(values)))
    for prec in (64, 256, 1024, 4096):
        boxes = [values[i].enclosure(prec) for i in candidates]
        top = max(b.lo for b in boxes)
        candidates = [i for i, b in zip(candidates, boxes) if b.hi >= top]
        if len(candidates) == 1:
            break
    return candidates[0]


# -- inflections ---------------------------------------------------------------------


def polygon_turning_changes(points) -> int:
    """The sign changes of the turning of the data polygon: the sign of
    (Q_i − Q_{i−1}) × (Q_{i+1} − Q_i) at each interior vertex, zeros skipped.  Exact."""
    signs = []
    for a, b, c in zip(points, points[1:], points[2:]):
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if cross != 0:
            signs.append(1 if cross > 0 else -1)
    return sum(1 for s, t in zip(signs, signs[1:]) if s != t)


def _determinant_polynomial(numerators, denominator):
    """D = det(P, P', P'') for P = (N_x, N_y, W), whence x'y'' − y'x'' = D / W³
    (generic in the coefficient type)."""
    x, y, w = numerators[0], numerators[1], denominator
    x1, y1, w1 = _pder(x), _pder(y), _pder(w)
    x2, y2, w2 = _pder(x1), _pder(y1), _pder(w1)
    terms = (
        _pmul(x, _psub(_pmul(y1, w2), _pmul(w1, y2))),
        _pmul(y, _psub(_pmul(x1, w2), _pmul(w1, x2))),
        _pmul(w, _psub(_pmul(x1, y2), _pmul(y1, x2))),
    )
    return _padd(_psub(terms[0], terms[1]), terms[2])


def _exact_pieces(curve: Curve):
    """Per span: (span, numerators, denominator) with exact coefficients -- ``Fraction``s
    when all are rational (fast exact arithmetic), else SymPy numbers."""
    out = []
    for f in curve.coordinates():
        values = f.denominator + tuple(c for n in f.numerators for c in n)
        convert = (lambda c: c.fraction) if all(c.is_rational for c in values) else (lambda c: c.exact)
        out.append((f.span, [tuple(convert(c) for c in n) for n in f.numerators], tuple(convert(c) for c in f.denominator)))
    return out


def _to_sympy(c):
    return sympy.Rational(c.numerator, c.denominator) if isinstance(c, Fraction) else c


def curvature_numerators(curve: Curve) -> tuple[tuple[tuple, tuple], ...]:
    """Per span, ``(span, D)``: the coefficients (ascending, exact SymPy) of
    D(u) = det(P, P', P'') with P = (N_x, N_y, W) from eq. (20)–(21).  Since
    x'y'' − y'x'' = D/W³ and W = Σ N_{i,p} w_i > 0, the signed curvature has the
    sign of D.  Exact planar curves only.

    With rational coefficients (unit weights) these are rationals; with centroid
    weights they are left as unexpanded sums of products of fourth roots
    (``sympy.expand`` makes them canonical, slowly: products of fourth roots of
    different radicands multiply the terms)."""
    _check_planar_exact(curve)
    return tuple(
        (span, tuple(_to_sympy(c) for c in _determinant_polynomial(nums, den)))
        for span, nums, den in _exact_pieces(curve)
    )


def curvature_expressions(curve: Curve, u: sympy.Symbol = U) -> tuple[tuple[tuple, sympy.Expr], ...]:
    """Per span, ``(span, κ(u))``: the exact signed curvature of a planar exact curve,

        κ = (x'y'' − y'x'') / (x'² + y'²)^(3/2) = D·W³ / A^(3/2),

    with D = det(P, P', P''), A = (N_x'W − N_xW')² + (N_y'W − N_yW')², all
    polynomials in u with the exact coefficients of eq. (20)–(21) (see
    :func:`curvature_numerators` on their form)."""
    _check_planar_exact(curve)
    out = []
    for span, nums, den in _exact_pieces(curve):
        if all(isinstance(c, Fraction) for c in den):
            poly = lambda cs: sympy.Add(*[_to_sympy(c) * u**k for k, c in enumerate(cs)])  # noqa: E731
            a = _speed_polynomial(nums, den)
            d = _determinant_polynomial(nums, den)
            kappa = poly(d) * poly(den) ** 3 / poly(a) ** sympy.Rational(3, 2)
        else:
            # fourth-root coefficients: keep N_x, N_y, W whole, products of their
            # coefficients would multiply the radicals out
            poly = lambda cs: sympy.Add(*[c * u**k for k, c in enumerate(cs)])  # noqa: E731
            x, y, w = (poly(cs) for cs in (*nums, den))
            dx, dy, dw = (poly(_pder(cs)) for cs in (*nums, den))
            ddx, ddy, ddw = (poly(_pder(_pder(cs))) for cs in (*nums, den))
            # unevaluated: SymPy's automatic simplification would query assumptions of
            # the large coefficients at every step (seconds per span)
            mul = lambda *f: sympy.Mul(*f, evaluate=False)  # noqa: E731
            add = lambda *t: sympy.Add(*t, evaluate=False)  # noqa: E731
            neg = lambda e: mul(-1, e)  # noqa: E731
            minor = lambda a, b, c, e: add(mul(a, b), neg(mul(c, e)))  # noqa: E731
            d = add(mul(x, minor(dy, ddw, dw, ddy)), neg(mul(y, minor(dx, ddw, dw, ddx))),
                    mul(w, minor(dx, ddy, dy, ddx)))
            a = add(sympy.Pow(minor(dx, w, x, dw), 2, evaluate=False), sympy.Pow(minor(dy, w, y, dw), 2, evaluate=False))
            kappa = mul(d, sympy.Pow(w, 3, evaluate=False), sympy.Pow(a, sympy.Rational(-3, 2), evaluate=False))
        out.append((span, kappa))
    return tuple(out)


def _check_planar_exact(curve: Curve) -> None:
    if curve.dimension != 2:
        raise ValueError(f"signed curvature is defined for planar curves, this one has dimension {curve.dimension}")
    if not curve.is_exact:
        raise ValueError("this curve's coefficients are certified decimals, not exact (irrational H or U)")


class _Undecided(ArithmeticError):
    pass


def inflections(curve: Curve) -> Inflections | None:
    """The number of inflections of a planar curve: sign changes of its signed
    curvature along u ∈ [0, 1] (spans where the curve is straight skipped), against
    :func:`polygon_turning_changes` of the data.  ``None`` for non-planar curves.

    Per span the sign of κ is that of the polynomial D (:func:`curvature_numerators`).
    With rational coefficients its real roots are counted exactly by SymPy
    (``Poly.sqf_list`` and ``count_roots`` over QQ); otherwise a Bernstein
    subdivision in interval arithmetic proves each sign change, at rising precision.
    Where D vanishes at a knot (symmetric data puts inflections there), the count
    uses the monotony of D on both sides and, when κ is continuous there (degree
    minus knot multiplicity ≥ 2), that D takes one value at the knot.
    """
    if curve.dimension != 2:
        return None
    data = [tuple(Fraction(int(c.p), int(c.q)) for c in q) for q in curve.points]
    polygon = polygon_turning_changes(data)
    if _collinear(data):
        # the rows of R(H) sum to 1, so the unique solution P lies on the data's line,
        # and so does C(u) = Σ R_i(u) P_i: κ ≡ 0
        return Inflections(0, polygon, "exact: collinear data, so the curve is straight (affine invariance of (4))")
    functions = curve.coordinates()
    smooth = _curvature_continuity(curve)
    coefficients = [c for f in functions for c in f.denominator + tuple(x for n in f.numerators for x in n)]
    if all(c.is_rational for c in coefficients):
        spans = [_exact_signs(f) for f in functions]
        return _combine(spans, smooth, polygon, "exact: SymPy real-root counting over QQ")
    reason = None
    for prec in _INFLECTION_BITS:
        try:
            spans = [_certified_signs(f, prec) for f in functions]
            return _combine(spans, smooth, polygon, f"certified: interval Bernstein subdivision at {prec} bits")
        except (_Undecided, PrecisionTooLow) as error:
            reason = str(error)
    return Inflections(None, polygon, "undecided", reason=f"{reason} (up to {_INFLECTION_BITS[-1]} bits)")


def _collinear(points) -> bool:
    a, b = points[0], next((q for q in points if q != points[0]), points[0])
    return all((b[0] - a[0]) * (q[1] - a[1]) == (b[1] - a[1]) * (q[0] - a[0]) for q in points)


def _curvature_continuity(curve: Curve) -> list[bool]:
    """For each knot between two nonempty spans: is κ continuous there (C², that is
    degree − multiplicity ≥ 2)?"""
    out = []
    for _, b in curve.spans[:-1]:
        multiplicity = sum(1 for u in curve.knots if compare(u, b) == 0)
        out.append(curve.degree - multiplicity >= 2)
    return out


@dataclass(frozen=True)
class _End:
    """The sign of D at one end of a span: ``sign`` at the knot itself, or, where D
    cannot be told from zero at the knot, ``sign`` at ``point`` with D monotone
    (``slope``) between the knot and ``point``."""

    sign: int
    slope: int | None = None
    point: Fraction | None = None


@dataclass(frozen=True)
class _SpanSigns:
    start: _End
    end: _End
    changes: int
    where: list
    knots: tuple[Fraction, Fraction]


def _combine(spans, smooth, polygon: int, method: str) -> Inflections:
    """Chain the per-span results along u; a change of sign across a knot is an
    inflection at the knot."""
    count, locations, last = 0, [], None
    for k, result in enumerate(spans):
        if result is None:  # straight span
            continue
        if last is not None:
            changes = _across(last.end, result.start, smooth[k - 1])
            if changes:
                lo = last.end.point if last.end.point is not None else result.knots[0]
                hi = result.start.point if result.start.point is not None else result.knots[0]
                locations.append((lo, hi))
            count += changes
        count += result.changes
        locations += result.where
        last = result
    return Inflections(count, polygon, method, tuple(locations))


def _across(left: _End, right: _End, continuous: bool) -> int:
    """Sign changes of D across a knot, from the left span's end and the right span's start.

    A monotone end runs from D(knot) to its certain sign.  If κ is continuous, D
    has one value at the knot; a certain end fixes its sign.  Otherwise only an
    odd/even argument is left, which settles just the cases below."""
    if left.slope is None and right.slope is None:
        return int(left.sign != right.sign)
    one_sided = left.slope is None or right.slope is None
    if one_sided and continuous:
        return int(left.sign != right.sign)  # monotone from the certain sign at the knot
    if one_sided and left.sign != right.sign:
        return 1  # whatever D(knot) on the monotone side, exactly one change
    if continuous and left.sign != right.sign:
        return 1  # two monotone pieces through one value: one change
    if continuous and left.slope == right.slope:
        return 0  # monotone through the knot, equal signs at both ends
    raise _Undecided(
        "the signed curvature vanishes at a knot or too close to it, and the sides do not settle the count"
    )


def _exact_signs(f):
    a, b = (Fraction(int(x.p), int(x.q)) for x in f.span)
    nums = [tuple(c.fraction for c in num) for num in f.numerators]
    d = _determinant_polynomial(nums, tuple(c.fraction for c in f.denominator))
    poly = sympy.Poly([sympy.Rational(c.numerator, c.denominator) for c in reversed(d)], U, domain="QQ")
    if poly.is_zero:
        return None
    qa, qb = sympy.Rational(a.numerator, a.denominator), sympy.Rational(b.numerator, b.denominator)
    changes, where = 0, []
    for factor, multiplicity in poly.sqf_list()[1]:
        if multiplicity % 2 == 0:
            continue  # an even root touches zero without a change of sign
        inside = factor.count_roots(qa, qb) - int(factor.eval(qa) == 0) - int(factor.eval(qb) == 0)
        changes += inside
        where += [
            (Fraction(int(lo.p), int(lo.q)), Fraction(int(hi.p), int(hi.q)))
            for lo, hi in factor.intervals(inf=qa, sup=qb, sqf=True)
            if not (lo == hi and lo in (qa, qb))
        ]
    return _SpanSigns(_End(_side_sign(poly, qa, +1)), _End(_side_sign(poly, qb, -1)), changes, sorted(where), (a, b))


def _side_sign(poly: sympy.Poly, x, direction: int) -> int:
    """The sign of poly just right (+1) or left (−1) of x: the first nonzero
    derivative there, with (−1)^k on the left."""
    k, p = 0, poly
    while p.eval(x) == 0:
        p, k = p.diff(), k + 1
    sign = 1 if p.eval(x) > 0 else -1
    return sign * (direction**k)


def _certified_signs(f, prec: int):
    nums = [tuple(c.enclosure(prec) for c in num) for num in f.numerators]
    d = _determinant_polynomial(nums, tuple(c.enclosure(prec) for c in f.denominator))
    if all(c.is_point_zero() for c in d):
        return None
    if all(c.contains_zero() for c in d):
        raise _Undecided("the signed curvature cannot be separated from zero on a span (straight there?)")
    a_iv, b_iv = (enclose_expr(sympy.sympify(x), prec) for x in f.span)
    start, c = _end_sign(d, a_iv, b_iv, +1)
    end, e = _end_sign(d, b_iv, a_iv, -1)
    first, last, changes, where = _subdivide(d, c, e, prec, 0)
    return _SpanSigns(start, end, changes, where, (a_iv.lo, b_iv.hi))


def _end_sign(d, at: Interval, other: Interval, direction: int) -> tuple[_End, Fraction]:
    """The sign of D at a span end and the rational point where the interior
    subdivision starts.  If D(knot) cannot be told from zero, look for a short
    stretch next to the knot on which D is monotone, with a certain sign at its
    inner end."""
    inner = at.hi if direction > 0 else at.lo
    sign = _peval(d, at).sign()
    if sign:
        return _End(sign), inner
    outer = at.lo if direction > 0 else at.hi
    width = (other.lo - at.hi) if direction > 0 else (at.lo - other.hi)
    for k in range(3, 40):
        point = inner + direction * width / 2**k
        lo, hi = (outer, point) if direction > 0 else (point, outer)
        slope = {x.sign() for x in _bernstein(_pder(d), lo, hi)}
        value = _peval(d, Interval.enclose(point, at.prec)).sign()
        if slope in ({1}, {-1}) and value:
            return _End(value, slope.pop(), point), point
    raise _Undecided("the signed curvature vanishes at a knot and is not monotone next to it")


def _bernstein(d, c: Fraction, e: Fraction):
    """Bernstein coefficients of the polynomial d on [c, e] (interval arithmetic)."""
    a = list(d)
    n = len(a) - 1
    for i in range(n):  # Taylor shift: a(u) -> a(c + s)
        for j in range(n - 1, i - 1, -1):
            a[j] = a[j] + a[j + 1] * c
    h = e - c
    q = [a[k] * h**k for k in range(n + 1)]
    return [sum((q[k] * Fraction(math.comb(j, k), math.comb(n, k)) for k in range(1, j + 1)), q[0]) for j in range(n + 1)]


def _subdivide(d, c: Fraction, e: Fraction, prec: int, depth: int):
    """(sign at c, sign at e, sign changes in [c, e], isolating intervals), proven:
    a constant sign of all Bernstein coefficients excludes roots; a constant sign of
    the derivative's makes d monotone, so one change exactly when the ends differ."""
    b = _bernstein(d, c, e)
    signs = {x.sign() for x in b}
    if signs in ({1}, {-1}):
        s = signs.pop()
        return s, s, 0, []
    ends = b[0].sign(), b[-1].sign()
    if None not in ends and 0 not in ends:
        slope = {x.sign() for x in _bernstein(_pder(d), c, e)}
        if slope in ({1}, {-1}):
            change = int(ends[0] != ends[1])
            return ends[0], ends[1], change, [(c, e)] if change else []
    if depth >= _MAX_DEPTH:
        raise _Undecided("a multiple root or a root too close to a subdivision point of the signed curvature")
    m = c + (e - c) * Fraction(63, 122)  # off-centre, so split points rarely hit a root
    left = _subdivide(d, c, m, prec, depth + 1)
    right = _subdivide(d, m, e, prec, depth + 1)
    return left[0], right[1], left[2] + right[2], left[3] + right[3]


# -- everything at once --------------------------------------------------------------


def measure(curve: Curve) -> Quality:
    """Every metric of this module for one curve, sharing one numeric conversion."""
    data = _numeric(curve)
    length = arc_length(data)
    maximum, mean = polygon_distance(data, length)
    return Quality(
        polygon_length=polygon_length(curve),
        arc_length=length,
        arc_length_excess=arc_length_excess(data, length),
        max_distance=maximum,
        mean_distance=mean,
        bending_energy=bending_energy(data),
        inflections=inflections(curve),
        max_control_deviation=max_control_deviation(curve),
        speed=speed_range(data),
    )


# -- samples for figures --------------------------------------------------------------


@dataclass(frozen=True)
class Sample:
    """A point of the curve as floats, for plotting only: u, C(u), unit normal
    (C' turned left by 90°, planar curves) and the signed curvature κ(u)."""

    u: float
    point: tuple[float, ...]
    normal: tuple[float, float] | None
    curvature: float | None


def curve_samples(curve, per_span: int = 40) -> tuple[Sample, ...]:
    """Evenly spaced samples of every span, in floats: for figures only, never for
    metrics (the local span polynomials are rounded to floats once)."""
    out = []
    pieces = _numeric(curve).pieces
    for s, piece in enumerate(pieces):
        nums = [[float(c) for c in n] for n in piece.numerators]
        den = [float(c) for c in piece.denominator]
        a, width = float(piece.a), float(piece.width)
        for k in range(per_span + (1 if s == len(pieces) - 1 else 0)):
            t = k / per_span
            c0, c1, c2 = _float_jet(nums, den, t)  # κ and the normal do not depend on the parametrization
            normal = kappa = None
            if len(c0) == 2:
                speed = math.hypot(*c1)
                if speed:
                    normal = (-c1[1] / speed, c1[0] / speed)
                    kappa = (c1[0] * c2[1] - c1[1] * c2[0]) / speed**3
            out.append(Sample(a + width * t, tuple(c0), normal, kappa))
    return tuple(out)


def _float_jet(nums, den, t):
    """C, C', C'' at t from the numerator and denominator jets (any number type)."""
    w, w1, w2 = _jet(den, t)
    c0, c1, c2 = [], [], []
    for num in nums:
        n0, n1, n2 = _jet(num, t)
        x = n0 / w
        x1 = (n1 - w1 * x) / w
        c0.append(x)
        c1.append(x1)
        c2.append((n2 - 2 * w1 * x1 - w2 * x) / w)
    return c0, c1, c2
