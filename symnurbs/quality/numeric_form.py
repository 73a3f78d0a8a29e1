"""The numeric form of a curve for the metrics of chapter 4: each span's
polynomials in its local parameter, as ``mpf`` midpoints of certified enclosures,
with fixed-point copies for the integrands and adaptive tanh–sinh quadrature.

This is where the metrics leave exact arithmetic, on purpose and with a stated
accuracy: the coefficients start as :data:`COEFFICIENT_BITS`-bit enclosures of
the exact values and the work runs at :data:`WORKING_DIGITS` digits.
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

__all__ = ["COEFFICIENT_BITS", "WORKING_DIGITS", "FIX", "NumericForm", "SpanForm", "numeric", "span_form",
           "polygon_length", "speed_polynomial", "determinant_polynomial", "integrate", "quadrature_method",
           "to_mpf", "midpoint", "jet", "float_jet", "dot", "to_fixed", "from_fixed", "fx_eval", "fx_mul",
           "fx_div", "fx_sqrt"]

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
    x_d = N_d(t)/W(t), with the derived polynomials A (|dC/dt|² = A/W⁴) and, on
    planar curves, D (x_t y_tt − y_t x_tt = D/W³); mpf and fixed-point copies."""

    def __init__(self, a: mpf, b: mpf, numerators, denominator):
        self.a, self.b, self.width = a, b, b - a
        self.numerators = tuple(polynomials.local(n, a, self.width) for n in numerators)
        self.denominator = polynomials.local(denominator, a, self.width)
        self.a_poly = speed_polynomial(self.numerators, self.denominator)
        self.d_poly = (
            determinant_polynomial(self.numerators, self.denominator) if len(numerators) == 2 else None
        )
        fixed = lambda cs: tuple(to_fixed(c) for c in cs)  # noqa: E731
        self._num = tuple(fixed(n) for n in self.numerators)
        self._den, self._a = fixed(self.denominator), fixed(self.a_poly)
        self._d = None if self.d_poly is None else fixed(self.d_poly)

    def u(self, t: mpf) -> mpf:
        return self.a + self.width * t

    def point_fixed(self, t: int) -> list[int]:
        w = fx_eval(self._den, t)
        return [fx_div(fx_eval(n, t), w) for n in self._num]

    def point(self, t: mpf) -> list[mpf]:
        return [from_fixed(x) for x in self.point_fixed(to_fixed(t))]

    def _speed_fixed(self, t: int) -> int:
        w = fx_eval(self._den, t)
        return fx_div(fx_sqrt(fx_eval(self._a, t)), fx_mul(w, w))

    def speed(self, t: mpf) -> mpf:
        """|dC/dt| = sqrt(A)/W² (divide by the width for |dC/du|)."""
        return from_fixed(self._speed_fixed(to_fixed(t)))

    def curvature_squared_speed(self, t: mpf) -> mpf:
        """κ²·|dC/dt|: D²W⁴/A^(5/2) on planar curves, else (|C'|²|C''|² − (C'·C'')²)/|C'|⁵."""
        if self._d is not None:
            x = to_fixed(t)
            a, d, w = fx_eval(self._a, x), fx_eval(self._d, x), fx_eval(self._den, x)
            w2 = fx_mul(w, w)
            denominator = fx_mul(fx_mul(a, a), fx_sqrt(a))
            if denominator <= 0:
                return mpmath.inf  # a cusp: the curve stops, κ is unbounded
            return from_fixed(fx_div(fx_mul(fx_mul(d, d), fx_mul(w2, w2)), denominator))
        _, d1, d2 = self.jet(t)
        s2 = dot(d1, d1)
        return max(s2 * dot(d2, d2) - dot(d1, d2) ** 2, mpf(0)) / (s2 * s2 * mpmath.sqrt(s2))

    def jet(self, t: mpf) -> tuple[list[mpf], list[mpf], list[mpf]]:
        """C, dC/dt, d²C/dt² from N = W·x: x' = (N' − W'x)/W, x'' = (N'' − 2W'x' − W''x)/W."""
        return float_jet(self.numerators, self.denominator, t)


class NumericForm:
    """A curve's spans and data as mpf numbers, converted once from
    :data:`COEFFICIENT_BITS`-bit enclosures."""

    def __init__(self, curve: Curve):
        self.curve = curve
        with mp.workdps(WORKING_DIGITS + 40):
            self.pieces = tuple(span_form(f) for f in curve.coordinates())
            self.points = tuple(tuple(to_mpf(fraction_of(c)) for c in q) for q in curve.points)
            self.parameters = tuple(midpoint(enclose_expr(h, COEFFICIENT_BITS)) for h in curve.parameters)
            self.polygon_length = midpoint(polygon_length(curve).enclosure(COEFFICIENT_BITS))


def span_form(f) -> SpanForm:
    a, b = (midpoint(enclose_expr(sympy.sympify(x), COEFFICIENT_BITS)) for x in f.span)
    convert = lambda cs: tuple(midpoint(c.enclosure(COEFFICIENT_BITS)) for c in cs)  # noqa: E731
    return SpanForm(a, b, tuple(convert(num) for num in f.numerators), convert(f.denominator))


#: The numeric form of each live curve, made once (a curve is immutable).
_NUMERIC: "weakref.WeakKeyDictionary[Curve, NumericForm]" = weakref.WeakKeyDictionary()


def numeric(curve) -> NumericForm:
    if isinstance(curve, NumericForm):
        return curve
    if curve not in _NUMERIC:
        _NUMERIC[curve] = NumericForm(curve)
    return _NUMERIC[curve]


def dot(a, b) -> mpf:
    return mpmath.fsum(x * y for x, y in zip(a, b))


def integrate(function: Callable[[mpf], mpf], lo: mpf, hi: mpf, depth: int = 0) -> tuple[mpf, mpf]:
    """∫_lo^hi by tanh–sinh quadrature with its error estimate, halving the interval
    while the estimate is above 10^-(WORKING_DIGITS − 5) relative."""
    if hi <= lo:
        return mpf(0), mpf(0)
    value, error = mpmath.quad(function, [lo, hi], error=True)
    if error <= mpf(10) ** (5 - WORKING_DIGITS) * (abs(value) + mpf(10) ** -WORKING_DIGITS) or depth >= 12:
        return value, error
    m = (lo + hi) / 2
    v1, e1 = integrate(function, lo, m, depth + 1)
    v2, e2 = integrate(function, m, hi, depth + 1)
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
