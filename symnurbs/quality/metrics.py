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
  rational H and U), by SymPy's exact real-root counting over QQ; the zeros of
  the arc-length excess, the distances and the bending energy of a curve proven
  to run along its data polygon (:func:`traverses_polygon`: then L_curve =
  L_polygon), so that zero metrics tie exactly in a ranking;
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
enclosures of the exact coefficients, at :data:`WORKING_DIGITS` decimal digits,
on the curve scaled to unit size by an exact power of two 2^k
(:class:`~symnurbs.quality.numeric_form.NumericForm`); each result is scaled back
exactly by its dimension: lengths, distances and speeds by 2^k, the bending
energy ∫ κ² ds by 2^-k; the ratios (arc-length excess, speed ratio) are
dimensionless.  So data of 1e-300 or 1e300 are measured as data of size 1 are,
and scaling the data by 2^j scales every metric by exactly 2^(j·dimension).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

import mpmath
import sympy
from mpmath import mp, mpf
from mpmath.libmp import to_rational

from ..construction.curve import Curve
from ..kernel import polynomials
from ..errors import CertificationError
from ..kernel.interval import Interval, PrecisionTooLow, ladder
from ..kernel.real import Real, decimal_of_fraction, fraction_of
from .inflections import (
    Inflections,
    curvature_expressions,
    curvature_numerators,
    inflections,
    polygon_turning_changes,
    require_curve,
    traverses_polygon,
)
from .numeric_form import (
    COEFFICIENT_BITS,
    DISTANCE_RESOLUTION,
    FIX,
    WORKING_DIGITS,
    NumericForm,
    SpanForm,
    from_fixed,
    fx_div,
    fx_eval,
    fx_mul,
    fx_sqrt,
    integrate,
    numeric,
    polygon_length,
    quadrature_method,
    to_fixed,
)
from .samples import curve_samples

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
    "traverses_polygon",
    "mpf_decimal",
    "COEFFICIENT_BITS",
    "WORKING_DIGITS",
    "SAMPLES_PER_SPAN",
]

#: Samples per span for locating kinks and maxima of the distance from the polygon.
SAMPLES_PER_SPAN = 32
#: Grid points per span on which sign changes of the speed's critical polynomial are sought.
_SPEED_GRID = 128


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


# -- lengths and bending ---------------------------------------------------------------


#: The method of a metric that :func:`traverses_polygon` makes exact.
_ALONG = "exact: the curve runs along the data polygon (traverses_polygon)"


def _along_polygon(data: NumericForm) -> bool:
    """Is it proven that the curve runs along its data polygon (computed once per curve)?"""
    if "traverses" not in data.facts:
        data.facts["traverses"] = traverses_polygon(data.curve)
    return data.facts["traverses"] is True


def arc_length(curve) -> Estimate:
    """L_curve = ∫_0^1 |C'(u)| du, span by span (tanh–sinh quadrature, error estimated);
    L_polygon itself where the curve is proven to run along the data polygon."""
    require_curve(curve, "arc_length", also=(NumericForm,))
    data = numeric(curve)
    if _along_polygon(data):
        return Estimate(data.unscale(data.polygon_length), mpf(0), _ALONG + ", so L_curve = L_polygon")
    with mp.workdps(WORKING_DIGITS):
        value, error = _sum(integrate(p.speed, mpf(0), mpf(1), fixed=p.speed_raw) for p in data.pieces)
    return Estimate(data.unscale(value), data.unscale(error), quadrature_method())


def _sum(pairs) -> tuple[mpf, mpf]:
    value, error = mpf(0), mpf(0)
    for v, e in pairs:
        value, error = value + v, error + e
    return value, error


def arc_length_excess(curve, length: Estimate | None = None) -> Estimate:
    """L_curve / L_polygon − 1.  Never negative: a curve through Q_0, …, Q_n in that
    order is at least as long as the polygon (triangle inequality), and exactly 0
    where the curve is proven to run along the polygon (:func:`traverses_polygon`)."""
    require_curve(curve, "arc_length_excess", also=(NumericForm,))
    data = numeric(curve)
    if _along_polygon(data):
        return Estimate(mpf(0), mpf(0), _ALONG)
    length = length or arc_length(data)
    with mp.workdps(WORKING_DIGITS):
        lp = data.unscale(data.polygon_length)
        return Estimate(length.value / lp - 1, length.error / lp, length.method + ", over the certified L_polygon")


def bending_energy(curve) -> Estimate:
    """E = ∫ κ² ds = ∫_0^1 κ(u)²|C'(u)| du (tanh–sinh quadrature, error estimated).

    It scales as 1/length: compare curves through the same data only.  Exactly 0
    where the curve is proven to run along its data polygon (straight on every span)."""
    require_curve(curve, "bending_energy", also=(NumericForm,))
    data = numeric(curve)
    if _along_polygon(data):
        return Estimate(mpf(0), mpf(0), _ALONG + ", straight on every span")
    with mp.workdps(WORKING_DIGITS):
        # split at the extrema of the speed: κ peaks where the curve nearly stops
        # (near-coincident data), and quadrature resolves a peak at an end of its interval
        value, error = _sum(
            integrate(p.curvature_squared_speed, lo, hi, fixed=p.curvature_raw)
            for p in data.pieces
            for cuts in [[mpf(0)] + [from_fixed(t) for t in _speed_critical(p)] + [mpf(1)]]
            for lo, hi in zip(cuts, cuts[1:])
        )
    return Estimate(data.unscale(value, -1), data.unscale(error, -1), quadrature_method())


# -- distance from the data polygon -------------------------------------------------


class _Polyline:
    """Distance of a point to the data polygon Q_0 Q_1 … Q_n (a union of closed
    segments), in fixed point like the integrands."""

    def __init__(self, points):
        self.segments = []
        for a, b in zip(points, points[1:]):
            a, e = [to_fixed(x) for x in a], [to_fixed(y - x) for x, y in zip(a, b)]
            ee = _fx_dot(e, e)
            # a repeated point, or one nearer its neighbour than the fixed-point
            # resolution (|e|² rounds to 0), adds no segment: its neighbours hold the vertex
            if ee > 0:
                self.segments.append((a, e, ee))

    def state(self, p: list[int]) -> tuple[int, int, int]:
        """(segment j, part, side) of the nearest segment: part 0/2 when the nearest
        point is the start/end vertex, 1 inside, and the side of it (planar data).
        The distance is smooth wherever the state stays the same."""
        best, state = None, None
        for j, (a, e, ee) in enumerate(self.segments):
            r = [x - y for x, y in zip(p, a)]
            t = fx_div(_fx_dot(r, e), ee)
            part = 0 if t < 0 else (2 if t > 1 << FIX else 1)
            t = min(max(t, 0), 1 << FIX)
            d = [x - fx_mul(t, y) for x, y in zip(r, e)]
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
            return fx_sqrt(_fx_dot(r, r))
        if part == 2:
            s = [x - y for x, y in zip(r, e)]
            return fx_sqrt(_fx_dot(s, s))
        t = fx_div(_fx_dot(r, e), ee)
        d = [x - fx_mul(t, y) for x, y in zip(r, e)]
        return fx_sqrt(_fx_dot(d, d))


def _fx_dot(a, b) -> int:
    return sum(x * y for x, y in zip(a, b)) >> FIX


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
    require_curve(curve, "polygon_distance", also=(NumericForm,))
    data = numeric(curve)
    if _along_polygon(data):
        return Estimate(mpf(0), None, _ALONG), Estimate(mpf(0), mpf(0), _ALONG)
    length = length or arc_length(data)
    with mp.workdps(WORKING_DIGITS):
        polyline = _Polyline(data.points)
        total, error, best = mpf(0), mpf(0), mpf(0)
        for piece in data.pieces:
            for lo, hi, state in _smooth_pieces(piece, polyline, data.parameters):
                d = lambda t, p=piece, s=state: from_fixed(polyline.distance(p.point_fixed(to_fixed(t)), s))  # noqa: E731
                v, e = integrate(lambda t, p=piece, s=state: _distance_speed(p, polyline, s, t), lo, hi,
                                 floor=piece.unshift_speed(DISTANCE_RESOLUTION),
                                 fixed=lambda x, p=piece, s=state: _distance_speed_raw(p, polyline, s, x))
                total, error = total + v, error + e
                best = max(best, _maximize(d, lo, hi))
        # ∫ d ds has dimension length², L_curve length: the mean is a length
        mean = Estimate(
            data.unscale(total, 2) / length.value, data.unscale(error, 2) / length.value,
            f"{quadrature_method()}, between kinks located by {SAMPLES_PER_SPAN} samples per span",
        )
        maximum = Estimate(data.unscale(best), None, f"{SAMPLES_PER_SPAN} samples per span, golden-section refinement")
    return maximum, mean


def _distance_speed(piece: SpanForm, polyline: _Polyline, state, t: mpf) -> mpf:
    x = to_fixed(t)
    return piece.unshift_speed(from_fixed(fx_mul(polyline.distance(piece.point_fixed(x), state), piece.speed_fixed(x))))


def _distance_speed_raw(piece: SpanForm, polyline: _Polyline, state, x: int) -> tuple[int, int]:
    """:func:`_distance_speed` at the fixed-point x, as ``(m, e)`` of m·2^e (exact)."""
    return fx_mul(polyline.distance(piece.point_fixed(x), state), piece.speed_fixed(x)), piece.length_shift - FIX


def _smooth_pieces(piece: SpanForm, polyline: _Polyline, parameters) -> list:
    """(t_lo, t_hi, state) pieces of one span, split at the data parameters inside
    it and at the located changes of state."""
    inside = sorted((h - piece.a) / piece.width for h in parameters if piece.a < h < piece.b)
    cuts = [mpf(0)] + inside + [mpf(1)]
    state = lambda t: polyline.state(piece.point_fixed(to_fixed(t)))  # noqa: E731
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
        if not t0 < m < t1:  # the bracket is at the working precision (data points 1e-30 apart)
            break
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
    require_curve(curve, "speed_range", also=(NumericForm,))
    data = numeric(curve)
    values = []
    with mp.workdps(WORKING_DIGITS):
        for piece in data.pieces:
            grid = [(1 << FIX) * k // _SPEED_GRID for k in range(_SPEED_GRID + 1)]
            candidates = grid + _speed_critical(piece)
            # |dC/du| = |dC/dt| / width
            values += [piece.unshift_speed(from_fixed(piece.speed_fixed(t))) / piece.width for t in candidates]
        return SpeedRange(
            data.unscale(min(values)), data.unscale(max(values)),
            f"span ends and sign changes of A'W - 4AW' on {_SPEED_GRID} grid points per span, bisected",
        )


def _speed_critical(piece: SpanForm) -> list[int]:
    """The located sign changes of S = A'W − 4AW' (where |C'|² = A/W⁴ has an
    extremum) inside the span, in fixed point, in increasing order; computed once."""
    if piece.critical is None:
        w, a = piece.denominator, piece.a_poly
        der, mul = polynomials.derivative, polynomials.mul
        critical = tuple(to_fixed(c) for c in polynomials.sub(mul(der(a), w), mul(mul(a, der(w)), (mpf(4),))))
        grid = [(1 << FIX) * k // _SPEED_GRID for k in range(_SPEED_GRID + 1)]
        signs = [fx_eval(critical, t) for t in grid]
        piece.critical = [_fx_bisect(critical, grid[k], grid[k + 1])
                          for k in range(_SPEED_GRID) if (signs[k] < 0) != (signs[k + 1] < 0)]
        piece.critical = [t for t in piece.critical if 0 < t < 1 << FIX]
    return piece.critical


def _fx_bisect(poly, lo: int, hi: int) -> int:
    """A sign change of the fixed-point polynomial between lo and hi, to the last bit."""
    negative = fx_eval(poly, lo) < 0
    while hi - lo > 1:
        m = (lo + hi) // 2
        if (fx_eval(poly, m) < 0) == negative:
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
    require_curve(curve, "max_control_deviation")
    distances = [_distance_real(p, q) for p, q in zip(curve.control_points, curve.points)]
    index = _certain_argmax(distances)
    return Deviation(distances[index], index)


def _distance_real(p, q) -> Real:
    def enclose(prec):
        total = Interval.enclose(0, prec)
        for c, x in zip(p, q):
            total = total + (c.enclosure(prec) - fraction_of(x)) ** 2
        if total.is_point_zero():
            return total
        return total.sqrt()

    exact = None
    if all(c.is_exact for c in p):
        exact = lambda: sympy.sqrt(sympy.Add(*[(c.exact - x) ** 2 for c, x in zip(p, q)]))  # noqa: E731
    zero = all(c.is_rational and c.fraction == fraction_of(x) for c, x in zip(p, q))
    return Real(exact_fn=exact, enclose=enclose, zero=True if zero else None)


def _certain_argmax(values: Sequence[Real]) -> int:
    """The index of a maximum, decided by enclosures at rising precision; among
    values that cannot be separated at the highest precision, the first."""
    candidates = list(range(len(values)))
    enclosed = False
    for prec in ladder(64, 4096, factor=4):  # not at_rising_precision: it narrows a set, the survivors answer
        try:  # near-coincident data: the interval solve may need more bits than 64
            boxes = [values[i].enclosure(prec) for i in candidates]
        except PrecisionTooLow:
            continue
        enclosed = True
        top = max(b.lo for b in boxes)
        candidates = [i for i, b in zip(candidates, boxes) if b.hi >= top]
        if len(candidates) == 1:
            break
    if not enclosed:
        raise CertificationError("could not enclose the control-point deviations within 4096 bits")
    return candidates[0]


# -- everything at once --------------------------------------------------------------


def measure(curve: Curve) -> Quality:
    """Every metric of this module for one curve, sharing one numeric conversion."""
    require_curve(curve, "measure")
    data = numeric(curve)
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
