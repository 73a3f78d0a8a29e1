"""What an export loses: the error of the exported numbers' floating-point
evaluation, measured against the certified curve.

Every exporter rounds the exact curve to doubles, and the evaluation of what it
writes rounds again.  On an ill-conditioned curve (control points far larger than
the data, as uniform knots on chord parameters give) that can lose the curve: the
per-span power coefficients of 35 points at degree 5 reach 5·10²⁶ where the data
are of size 80.  So each export evaluates what it writes, in the arithmetic its
reader uses, at sample parameters u (each span's ends and two inner points), and
compares with C(u) certified (:meth:`symnurbs.Curve.derivative`, order 0):

* ``"power"`` -- the per-span polynomials of :mod:`.code` in Horner form, doubles;
* ``"power32"`` -- the same in single precision (GLSL);
* ``"bspline"`` -- knots, homogeneous control points (w·P, w) and de Boor's
  algorithm in doubles, as CAD systems and geomdl evaluate them (and the B-spline
  form of :mod:`.code`).

:func:`measure` returns an :class:`Accuracy`: the largest error, the data's size
(the largest absolute coordinate of the points Q_i) and whether the error is within
:data:`TOLERANCE` of that size (:data:`TOLERANCE32` in single precision).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from fractions import Fraction

from ...errors import CertificationError
from ...kernel.interval import Interval, at_rising_precision
from ...kernel.real import as_real
from . import numbers

__all__ = ["TOLERANCE", "TOLERANCE32", "Accuracy", "measure", "sample_parameters", "de_boor"]

#: The largest error, relative to the data's size, an export in doubles may have unwarned.
TOLERANCE = 1e-9
#: The same for single precision (GLSL): a float has 24 bits, about 6·10⁻⁸.
TOLERANCE32 = 1e-5

_MAX_SAMPLES = 160


@dataclass(frozen=True)
class Accuracy:
    """The measured error of one form of export."""

    form: str  # "power", "power32" or "bspline"
    error: float  # max over samples and coordinates of |evaluated - certified|
    size: float  # the largest absolute coordinate of the data points
    samples: int

    @property
    def tolerance(self) -> float:
        return TOLERANCE32 if self.form == "power32" else TOLERANCE

    @property
    def relative(self) -> float:
        return self.error / self.size

    @property
    def ok(self) -> bool:
        return self.relative <= self.tolerance

    def describe(self) -> str:
        """One sentence for a file's header or a warning."""
        arithmetic = "single" if self.form == "power32" else "double"
        return (f"measured error {self.error:.2g} ({self.relative:.2g} of the data's size {self.size:.6g}) "
                f"in {arithmetic} precision at {self.samples} sample u against the certified curve")


def sample_parameters(curve) -> list[float]:
    """Doubles u: every nonempty span's ends and two inner points (at most 160)."""
    knots = [numbers.double(u) for u in curve.knots]
    spans = sorted({(a, b) for a, b in zip(knots, knots[1:]) if a < b})
    us = set()
    for a, b in spans:
        us.update((a, b, a + (b - a) / 3, a + 2 * (b - a) / 3))
    us = sorted(us)
    if len(us) > _MAX_SAMPLES:
        step = len(us) / _MAX_SAMPLES
        us = sorted({us[int(k * step)] for k in range(_MAX_SAMPLES)} | {us[0], us[-1]})
    return us


def _certified(curve, us, prec: int = 256) -> list[list[float]]:
    """C(u) at each double u, to far better than a double: de Boor's algorithm in
    interval arithmetic on enclosures of the exact knots and homogeneous control
    points (rigorous; the precision doubles until every value is tight)."""
    def evaluate(prec: int) -> list[list[float]] | None:
        knots = [as_real(u).enclosure(prec) for u in curve.knots]
        points = [[as_real(x).enclosure(prec) for x in p] + [as_real(w).enclosure(prec)]
                  for p, w in zip(curve.homogeneous_control_points, curve.weights)]
        boxes = [de_boor(knots, points, curve.degree, Interval.enclose(Fraction(u), prec),
                         key=lambda x: x.mid()) for u in us]
        if all(_tight(b) for point in boxes for b in point):
            return [[b.mid() for b in point] for point in boxes]
        return None

    values = at_rising_precision(evaluate, start=prec)
    if values is None:
        raise CertificationError("cannot evaluate the curve precisely enough to measure an export's error")
    return values


def _tight(box: Interval) -> bool:
    return (box.hi - box.lo) * 2**60 <= max(abs(box.lo), abs(box.hi), Fraction(1, 2**60))


def _size(curve) -> float:
    return max((abs(float(x)) for q in curve.points for x in q), default=0.0) or 1.0


def _f32(x: float) -> float:
    return struct.unpack("f", struct.pack("f", x))[0]


def _power32(spans: numbers.Spans, u: float) -> list[float]:
    """:meth:`Spans.evaluate` with every number and operation rounded to a float."""
    u = _f32(u)
    starts = [_f32(s) for s in spans.starts]
    lo = max([k for k, s in enumerate(starts) if s <= u], default=0)
    t = _f32(u - starts[lo])
    values = []
    for coefficients in spans.polynomials[lo]:
        acc = 0.0
        for c in reversed(coefficients):
            acc = _f32(_f32(acc * t) + _f32(c))
        values.append(acc)
    return [_f32(v / values[-1]) for v in values[:-1]]


def de_boor(knots, points, degree: int, u, key=float) -> list:
    """C(u) by de Boor's algorithm on homogeneous ``points`` (w·P, w), in doubles
    (or intervals, the span found by ``key``, their midpoints)."""
    n = len(points) - 1
    lo, hi = degree, n
    at = key(u)
    while lo < hi:  # the last k in [p, n] with knots[k] <= u
        mid = (lo + hi + 1) // 2
        if key(knots[mid]) <= at:
            lo = mid
        else:
            hi = mid - 1
    k = lo
    d = [list(points[k - degree + j]) for j in range(degree + 1)]
    for r in range(1, degree + 1):
        for j in range(degree, r - 1, -1):
            i = k - degree + j
            a = (u - knots[i]) / (knots[i + degree + 1 - r] - knots[i])
            d[j] = [(1 - a) * x + a * y for x, y in zip(d[j - 1], d[j])]
    h = d[degree]
    return [x / h[-1] for x in h[:-1]]


def measure(curve, form: str, *, us=None, reference=None) -> Accuracy:
    """The error of ``form`` ("power", "power32", "bspline") on ``curve``."""
    us = sample_parameters(curve) if us is None else us
    reference = _certified(curve, us) if reference is None else reference
    if form == "bspline":
        knots, points = numbers.knots(curve), numbers.homogeneous_points(curve)
        evaluate = lambda u: de_boor(knots, points, curve.degree, u)  # noqa: E731
    else:
        spans = numbers.spans(curve)
        evaluate = spans.evaluate if form == "power" else (lambda u: _power32(spans, u))
    error = 0.0
    for u, exact in zip(us, reference):
        try:
            got = evaluate(u)
        except (ZeroDivisionError, OverflowError):
            return Accuracy(form, float("inf"), _size(curve), len(us))
        error = max(error, max(abs(g - e) for g, e in zip(got, exact)))
    return Accuracy(form, error, _size(curve), len(us))


def best_double_form(curve) -> tuple[Accuracy, Accuracy | None]:
    """(the power form's accuracy, the B-spline form's when the power form is not
    within tolerance): the code exporters write the B-spline form when it is better."""
    us = sample_parameters(curve)
    reference = _certified(curve, us)
    power = measure(curve, "power", us=us, reference=reference)
    if power.ok:
        return power, None
    return power, measure(curve, "bspline", us=us, reference=reference)
