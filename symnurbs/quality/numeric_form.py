"""The numeric form of a curve for the metrics of chapter 4: each span's
polynomials in its local parameter, as ``mpf`` midpoints of certified enclosures,
with fixed-point copies for the integrands and adaptive tanh–sinh quadrature.

This is where the metrics leave exact arithmetic, on purpose and with a stated
accuracy: the coefficients start as :data:`COEFFICIENT_BITS`-bit enclosures of
the exact values and the work runs at :data:`WORKING_DIGITS` digits.

**Unit size.**  The fixed-point integrands resolve 2^-FIX absolutely, so the form
is made unit-sized first: moved to the lower corner of the data's bounding box
(exactly, on enclosures precise enough for what the subtraction cancels: data
1e300 away from the origin but 1 wide), then scaled by exact powers of two: lengths are measured in units
of 2^k with 2^k ≤ (the largest extent of the data's bounding box) < 2^(k+1)
(:func:`length_exponent`), and each span's denominator W is divided by a power
of two near its largest coefficient (x = N/W does not change when N and W are
divided alike).  ``ldexp`` is exact, so nothing inexact enters; a metric of
dimension length^m is the unit-size value times 2^(m·k) (:meth:`NumericForm.unscale`).
Data of 1e-300 or 1e300 then runs exactly as data of size 1 does.
"""

from __future__ import annotations

import math
import weakref
from fractions import Fraction
from typing import Callable, Sequence

import mpmath
import sympy
from mpmath import mp, mpf

from ..construction.curve import Curve
from ..kernel import polynomials
from ..kernel.interval import Interval
from ..kernel.real import Real, enclose_expr, fraction_of
from .quadrature import tanh_sinh

__all__ = ["COEFFICIENT_BITS", "WORKING_DIGITS", "FIX", "NumericForm", "SpanForm", "numeric", "span_form",
           "length_exponent", "exponent2", "enclose",
           "polygon_length", "speed_polynomial", "determinant_polynomial", "integrate", "quadrature_method",
           "to_mpf", "midpoint", "jet", "float_jet", "to_fixed", "from_fixed", "fx_eval", "fx_mul",
           "fx_div", "fx_sqrt", "DISTANCE_RESOLUTION"]

#: Precision, in bits, of the coefficient enclosures the numeric work starts from (≈ 60 digits).
COEFFICIENT_BITS = 200
#: Decimal working precision of quadrature, root finding and searches.
WORKING_DIGITS = 20


def speed_polynomial(numerators, denominator):
    """A = Σ_d G_d² with G_d = N_d'W − N_dW', so that C' = G/W² and |C'|² = A/W⁴."""
    mul, der = polynomials.mul, polynomials.derivative
    g = [polynomials.sub(mul(der(n), denominator), mul(n, der(denominator))) for n in numerators]
    a = polynomials.mul(g[0], g[0])
    for gd in g[1:]:
        a = polynomials.add(a, polynomials.mul(gd, gd))
    return a


def to_mpf(x: Fraction) -> mpf:
    return mpf(x.numerator) / x.denominator


def midpoint(interval: Interval) -> mpf:
    return to_mpf((interval.lo + interval.hi) / 2)


def jet(coefficients: Sequence[mpf], t: mpf) -> tuple[mpf, mpf, mpf]:
    """p(t), p'(t), p''(t) by Horner's rule."""
    f = df = half = coefficients[0] * 0
    for c in reversed(coefficients):
        half = half * t + df
        df = df * t + f
        f = f * t + c
    return f, df, 2 * half


# The integrands run thousands of times per curve, and mpf arithmetic costs
# microseconds per operation in pure Python.  They therefore evaluate the span
# polynomials in fixed point: a value v is the Python integer round(v·2^FIX), and
# each operation errs by at most 2^-FIX absolutely -- about 30 digits more than
# WORKING_DIGITS on these well-scaled polynomials in t ∈ [0, 1].  Five to ten times
# faster than mpf.
FIX = int(WORKING_DIGITS * 3.33) + 100


#: The absolute resolution of a distance in fixed point (a square root of 2^-FIX), at unit size.
DISTANCE_RESOLUTION = mpf(2) ** -(FIX // 2 - 4)


def to_fixed(x: mpf) -> int:
    return int(mpmath.ldexp(x, FIX))


def from_fixed(n: int) -> mpf:
    return mpf((n, -FIX))


def fx_eval(cs, t: int) -> int:
    result = cs[-1]
    for c in reversed(cs[:-1]):
        result = ((result * t) >> FIX) + c
    return result


def fx_mul(a: int, b: int) -> int:
    return (a * b) >> FIX


def fx_div(a: int, b: int) -> int:
    return (a << FIX) // b


def fx_sqrt(a: int) -> int:
    return math.isqrt(a << FIX) if a > 0 else 0


class SpanForm:
    """One span ⟨a, b) of eq. (20)–(21) in its local parameter t = (u − a)/(b − a):
    x_d = N_d(t)/W(t), with the derived polynomials A (|dC/dt|² = A/W⁴) and, for
    each pair of coordinates, D_jk (x_j' x_k'' − x_k' x_j'' = D_jk/W³, in t);
    mpf and fixed-point copies.

    A and D are those of the span with its lengths divided by 2^``length_shift``,
    a power of two near the span's own size |dC/dt| (a span of near-coincident
    data points can be 1e-30 long, below the fixed-point resolution at the data's
    size); :meth:`speed` and :meth:`curvature_squared_speed` scale back exactly.
    The points (``numerators``, :meth:`point_fixed`) keep the data's unit."""

    def __init__(self, a: mpf, b: mpf, numerators, denominator):
        self.a, self.b, self.width = a, b, b - a
        self.numerators = tuple(polynomials.local(n, a, self.width) for n in numerators)
        self.denominator = polynomials.local(denominator, a, self.width)
        mul, der = polynomials.mul, polynomials.derivative
        g = [c for n in self.numerators
             for c in polynomials.sub(mul(der(n), self.denominator), mul(n, der(self.denominator)))]
        top = max((abs(c) for c in g), default=mpf(0))
        self.length_shift = mpmath.frexp(top)[1] if top else 0
        shift = lambda cs, k: tuple(mpmath.ldexp(c, k) for c in cs)  # noqa: E731  exact
        self.a_poly = shift(speed_polynomial(self.numerators, self.denominator), -2 * self.length_shift)
        # x_j'x_k'' − x_k'x_j'' = D_jk/W³ for each pair of coordinates; by Lagrange's
        # identity |C' × C''|² = Σ (D_jk/W³)², so κ²|C'| = Σ D_jk² W⁴ / A^(5/2) in any dimension
        self.d_polys = tuple(
            shift(determinant_polynomial((self.numerators[j], self.numerators[k]), self.denominator),
                  -2 * self.length_shift)
            for j in range(len(numerators)) for k in range(j + 1, len(numerators))
        )
        self.d_poly = self.d_polys[0] if len(numerators) == 2 else None
        fixed = lambda cs: tuple(to_fixed(c) for c in cs)  # noqa: E731
        self._num = tuple(fixed(n) for n in self.numerators)
        self._den, self._a = fixed(self.denominator), fixed(self.a_poly)
        self._d = tuple(fixed(d) for d in self.d_polys)
        self.critical: list[int] | None = None  # extrema of the speed (quality.metrics)
        # W(t) and A(t) at the fixed-point nodes already met: the speed, κ²·speed and
        # the distance integrands (and the speed's extrema) meet the same nodes
        self._w_at: dict[int, int] = {}
        self._a_at: dict[int, int] = {}

    def u(self, t: mpf) -> mpf:
        return self.a + self.width * t

    def w_fixed(self, t: int) -> int:
        """W(t) in fixed point, remembered."""
        w = self._w_at.get(t)
        if w is None:
            w = self._w_at[t] = fx_eval(self._den, t)
        return w

    def a_fixed(self, t: int) -> int:
        """A(t) in fixed point, remembered."""
        a = self._a_at.get(t)
        if a is None:
            a = self._a_at[t] = fx_eval(self._a, t)
        return a

    def point_fixed(self, t: int) -> list[int]:
        w = self.w_fixed(t)
        return [fx_div(fx_eval(n, t), w) for n in self._num]

    def point(self, t: mpf) -> list[mpf]:
        return [from_fixed(x) for x in self.point_fixed(to_fixed(t))]

    def speed_fixed(self, t: int) -> int:
        """|dC/dt|·2^-length_shift in fixed point (see :meth:`unshift_speed`)."""
        w = self.w_fixed(t)
        return fx_div(fx_sqrt(self.a_fixed(t)), fx_mul(w, w))

    def unshift_speed(self, x: mpf) -> mpf:
        """A value of the dimension of :meth:`speed_fixed` in the data's unit (exact)."""
        return mpmath.ldexp(x, self.length_shift)

    def speed_raw(self, t: int) -> tuple[int, int]:
        """:meth:`speed` at the fixed-point t as ``(m, e)``, value m·2^e (exact)."""
        return self.speed_fixed(t), self.length_shift - FIX

    def curvature_raw(self, x: int) -> tuple[int, int] | None:
        """:meth:`curvature_squared_speed` at the fixed-point x as ``(m, e)``, value
        m·2^e (exact), or None for +∞."""
        a, w = self.a_fixed(x), self.w_fixed(x)
        denominator = a * a * fx_sqrt(a)
        if denominator <= 0:
            return None
        w2 = w * w
        d2 = sum(d * d for d in (fx_eval(dp, x) for dp in self._d))
        return (d2 * w2 * w2) // denominator, -3 * FIX - self.length_shift

    def speed(self, t: mpf) -> mpf:
        """|dC/dt| = sqrt(A)/W² (divide by the width for |dC/du|)."""
        return self.unshift_speed(from_fixed(self.speed_fixed(to_fixed(t))))

    def curvature_squared_speed(self, t: mpf) -> mpf:
        """κ²·|dC/dt| = Σ_{j<k} D_jk² W⁴ / A^(5/2) (one D on planar curves)."""
        x = to_fixed(t)
        a, w = fx_eval(self._a, x), fx_eval(self._den, x)
        # whole-integer products, one rounding: near a stop A is far below 1
        # and A^(5/2) below the fixed-point resolution
        denominator = a * a * fx_sqrt(a)  # scale 2^(3·FIX)
        if denominator <= 0:
            return mpmath.inf  # a cusp: the curve stops, κ is unbounded
        w2 = w * w  # scale 2^(2·FIX)
        d2 = sum(d * d for d in (fx_eval(dp, x) for dp in self._d))  # scale 2^(2·FIX)
        value = (d2 * w2 * w2) // denominator  # scale 2^(6·FIX) / 2^(3·FIX)
        # κ²|dC/dt| has dimension 1/length: the shifted form's value times 2^-shift
        return mpmath.ldexp(mpf((value, -3 * FIX)), -self.length_shift)

    def jet(self, t: mpf) -> tuple[list[mpf], list[mpf], list[mpf]]:
        """C, dC/dt, d²C/dt² from N = W·x: x' = (N' − W'x)/W, x'' = (N'' − 2W'x' − W''x)/W."""
        return float_jet(self.numerators, self.denominator, t)


class NumericForm:
    """A curve's spans and data as mpf numbers, converted once from
    :data:`COEFFICIENT_BITS`-bit enclosures, at unit size: the points and the
    pieces' coordinates relative to ``origin`` (the exact lower corner of the data's
    bounding box), every length (those, ``polygon_length``) in units of
    2^``scale`` (:func:`length_exponent`); the parameters as they are."""

    def __init__(self, curve: Curve):
        self.curve = curve
        self.facts: dict = {}  # proven properties the metrics share (quality.metrics)
        data = [tuple(fraction_of(c) for c in q) for q in curve.points]
        self.scale = length_exponent(data)
        self.origin = tuple(min(column) for column in zip(*data))
        unit = Fraction(2) ** self.scale
        with mp.workdps(WORKING_DIGITS + 40):
            self.pieces = tuple(span_form(f, self.scale, self.origin) for f in curve.coordinates())
            self.points = tuple(tuple((to_mpf((c - o) / unit)) for c, o in zip(q, self.origin)) for q in data)
            self.parameters = tuple(midpoint(enclose(h, COEFFICIENT_BITS)) for h in curve.parameters)
            self.polygon_length = mpmath.ldexp(midpoint(polygon_length(curve).enclosure(COEFFICIENT_BITS)),
                                               -self.scale)

    def unscale(self, x: mpf, power: int = 1) -> mpf:
        """A unit-size value of dimension length^power in the data's own units:
        x·2^(power·scale), exactly (lengths 1, bending energy and curvature −1)."""
        return x if x is None or not mpmath.isfinite(x) else mpmath.ldexp(x, power * self.scale)


#: Enclosures of the exact knots, parameters and span ends, shared by the nine
#: methods of a comparison (three share each knot vector and each H) and by the
#: metrics of one curve; enclose_expr is a pure function of (expression, bits).
_ENCLOSURES: dict = {}


def enclose(expr, prec: int) -> Interval:
    """``enclose_expr(expr, prec)``, remembered (the same interval)."""
    expr = sympy.sympify(expr)
    key = (expr, prec)
    box = _ENCLOSURES.get(key)
    if box is None:
        if len(_ENCLOSURES) > 4096:
            _ENCLOSURES.clear()
        box = _ENCLOSURES[key] = enclose_expr(expr, prec)
    return box


def exponent2(x: Fraction) -> int:
    """floor(log2 x) of a positive rational, exactly (bit lengths, no float)."""
    k = x.numerator.bit_length() - x.denominator.bit_length()
    # 2^(k-1) < x < 2^(k+1); settle which side of 2^k
    return k if (x.numerator >= x.denominator << k if k >= 0 else x.numerator << -k >= x.denominator) else k - 1


def length_exponent(points) -> int:
    """k with 2^k ≤ E < 2^(k+1), E the largest extent (max − min of one coordinate)
    of the points' bounding box; 0 when all points are equal."""
    extent = max((max(column) - min(column) for column in zip(*points)), default=Fraction(0))
    return exponent2(Fraction(extent)) if extent > 0 else 0


def span_form(f, scale: int = 0, origin: Sequence[Fraction] | None = None) -> SpanForm:
    """The :class:`SpanForm` of one coordinate function, moved to ``origin`` (an
    exact point; x_d − o_d = (N_d − o_d·W)/W, enclosed at enough bits that the
    difference keeps :data:`COEFFICIENT_BITS`), its lengths in units of 2^scale
    and its denominator divided by the power of two nearest below its largest
    coefficient (both exact)."""
    origin = origin or (Fraction(0),) * len(f.numerators)
    far = max((exponent2(abs(o)) for o in origin if o), default=scale)
    bits = COEFFICIENT_BITS + max(0, far - scale)  # the bits the subtraction cancels
    a, b = (midpoint(enclose(x, COEFFICIENT_BITS)) for x in f.span)
    den = tuple(c.enclosure(bits) for c in f.denominator)
    numerators = tuple(
        tuple(midpoint(c.enclosure(bits) - w * o if o else c.enclosure(bits)) for c, w in zip(num, den))
        for num, o in zip(f.numerators, origin)
    )
    denominator = tuple(midpoint(w) for w in den)
    top = max(abs(c) for c in denominator)
    shift = mpmath.frexp(top)[1] - 1 if top else 0
    shifted = lambda cs, k: tuple(mpmath.ldexp(c, -k) for c in cs)  # noqa: E731
    return SpanForm(a, b, tuple(shifted(n, shift + scale) for n in numerators), shifted(denominator, shift))


#: The numeric form of each live curve, made once (a curve is immutable).
_NUMERIC: "weakref.WeakKeyDictionary[Curve, NumericForm]" = weakref.WeakKeyDictionary()


def numeric(curve) -> NumericForm:
    if isinstance(curve, NumericForm):
        return curve
    if curve not in _NUMERIC:
        _NUMERIC[curve] = NumericForm(curve)
    return _NUMERIC[curve]


def integrate(function: Callable[[mpf], mpf] | None, lo: mpf, hi: mpf, depth: int = 0,
              floor: mpf | None = None, fixed: Callable[[int], tuple[int, int] | None] | None = None
              ) -> tuple[mpf, mpf]:
    """∫_lo^hi by tanh–sinh quadrature with its error estimate, halving the interval
    while the estimate is above 10^-(WORKING_DIGITS − 5) relative, or above
    ``floor`` × (hi − lo) absolutely where the integrand is no better resolved (a
    distance in fixed point, 2^-(FIX/2) after the square root).

    ``fixed``, if given, is the integrand in fixed point (the node t as the integer
    t·2^FIX → ``(m, e)`` of the value m·2^e, None for +∞), integrated by
    :func:`~symnurbs.quality.quadrature.tanh_sinh`: the numbers ``mpmath.quad`` gives
    for the same integrand as an mpf function, several times faster."""
    if hi <= lo:
        return mpf(0), mpf(0)
    if fixed is not None:
        value, error = tanh_sinh(fixed, lo, hi, FIX)
    else:
        value, error = mpmath.quad(function, [lo, hi], error=True)
    tolerance = mpf(10) ** (5 - WORKING_DIGITS) * (abs(value) + mpf(10) ** -WORKING_DIGITS)
    if floor is not None:
        tolerance = max(tolerance, floor * (hi - lo))
    if error <= tolerance or depth >= 12:
        return value, error
    m = (lo + hi) / 2
    v1, e1 = integrate(function, lo, m, depth + 1, floor, fixed)
    v2, e2 = integrate(function, m, hi, depth + 1, floor, fixed)
    return v1 + v2, e1 + e2


def quadrature_method() -> str:
    return f"mpmath.quad (tanh-sinh) per span at {WORKING_DIGITS} digits, adaptive halving"


def polygon_length(curve: Curve) -> Real:
    """L_polygon = Σ |Q_{i+1} − Q_i|, exact (a sum of square roots) with certified decimals."""
    q = curve.points
    total = sympy.Add(*[
        sympy.sqrt(sum((b - a) ** 2 for a, b in zip(q[i], q[i + 1]))) for i in range(len(q) - 1)
    ])
    return Real.from_expr(total)


def determinant_polynomial(numerators, denominator):
    """D = det(P, P', P'') for P = (N_x, N_y, W), whence x'y'' − y'x'' = D / W³
    (generic in the coefficient type)."""
    x, y, w = numerators[0], numerators[1], denominator
    x1, y1, w1 = polynomials.derivative(x), polynomials.derivative(y), polynomials.derivative(w)
    x2, y2, w2 = polynomials.derivative(x1), polynomials.derivative(y1), polynomials.derivative(w1)
    terms = (
        polynomials.mul(x, polynomials.sub(polynomials.mul(y1, w2), polynomials.mul(w1, y2))),
        polynomials.mul(y, polynomials.sub(polynomials.mul(x1, w2), polynomials.mul(w1, x2))),
        polynomials.mul(w, polynomials.sub(polynomials.mul(x1, y2), polynomials.mul(y1, x2))),
    )
    return polynomials.add(polynomials.sub(terms[0], terms[1]), terms[2])


def float_jet(nums, den, t):
    """C, C', C'' at t from the numerator and denominator jets (any number type)."""
    w, w1, w2 = jet(den, t)
    c0, c1, c2 = [], [], []
    for num in nums:
        n0, n1, n2 = jet(num, t)
        x = n0 / w
        x1 = (n1 - w1 * x) / w
        c0.append(x)
        c1.append(x1)
        c2.append((n2 - 2 * w1 * x1 - w2 * x) / w)
    return c0, c1, c2
