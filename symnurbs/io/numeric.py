"""Fast floating-point evaluation of an exact curve: a compiled path for plotting
and sampling millions of parameter values (NumPy, an optional dependency).

This is *not* an exact path.  The exact per-span coordinate functions of the
thesis's form (20)–(21), x_d(u) = Σ N_{i,p}(u) w_i P_i,d / Σ N_{i,p}(u) w_i, are
converted to floats once, and the callable then evaluates them with NumPy.  The
conversion goes through certified enclosures: every coefficient is first
re-expanded about the start a of its span (x_d in powers of t = u - a, by an
exact Taylor shift in interval arithmetic, with a rounded to a double so that
t = u - a is computed with one rounding) and only then rounded to a double, so the
float coefficients are within an ulp of the exact ones and the evaluation is as
well conditioned as a local B-spline evaluation.

>>> import symnurbs
>>> from symnurbs.io.numeric import evaluator
>>> curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
>>> f = evaluator(curve)
>>> [round(float(v), 12) for v in f(1/3)]  # C(h_1) = Q_1
[1.0, 2.0]
>>> f([0.0, 0.5, 1.0]).shape
(3, 2)
"""

from __future__ import annotations

from fractions import Fraction
from typing import Callable

from ..errors import ParameterError
from ..kernel.interval import Interval
from ..kernel.real import Real

__all__ = ["evaluator", "span_coefficients"]

#: Relative width below which an enclosure is rounded to a double (well below
#: the 2^-53 of a double, so the rounding is the only error that matters).
_TIGHT = Fraction(1, 2**80)


def _shift(coefficients: list[Interval], a: Fraction) -> list[Interval]:
    """Coefficients of P(t + a) from those of P(u), ascending (Horner's scheme
    applied repeatedly: synthetic division by (u - a))."""
    c = list(coefficients)
    n = len(c)
    for k in range(n - 1):
        for j in range(n - 2, k - 1, -1):
            c[j] = c[j] + c[j + 1] * a
    return c


def _tight(box: Interval, scale: Fraction) -> bool:
    return box.hi - box.lo <= _TIGHT * scale


def span_coefficients(curve, *, prec: int = 128) -> tuple[list[float], list[list[list[float]]]]:
    """Per nonempty span: its start a (a double) and, for each numerator and then
    the denominator, the coefficients of the polynomial in t = u - a (ascending),
    as doubles.  Raises the working precision until every coefficient is known to
    far better than double precision."""
    pieces = tuple(zip(curve.coordinates(), curve.span_values))
    while True:
        starts, table, ok = [], [], True
        for piece, (knot, _) in pieces:
            a = _start(knot, prec)
            a_exact = Fraction(a)
            polys = []
            for coefficients in (*piece.numerators, piece.denominator):
                boxes = _shift([c.enclosure(prec) for c in coefficients], a_exact)
                scale = max(max(abs(b.lo), abs(b.hi)) for b in boxes) or Fraction(1)
                ok = ok and all(_tight(b, scale) for b in boxes)
                polys.append([float((b.lo + b.hi) / 2) for b in boxes])
            starts.append(a)
            table.append(polys)
        if ok:
            return starts, table
        prec *= 2


def _start(knot: Real, prec: int) -> float:
    """A double next to the knot (any double would do: the shift is exact)."""
    if knot.is_rational:
        return float(knot.fraction)
    return knot.enclosure(prec).mid()


def evaluator(curve, *, prec: int = 128) -> Callable:
    """A vectorised function u -> C(u) in floating point: an array of parameter
    values in [u_0, u_m] gives an array of shape (len(u), dimension), a scalar
    gives shape (dimension,).  Sorted input (as for plotting) takes a faster
    path that works span by span without gathering coefficients."""
    import numpy as np

    starts_list, table = span_coefficients(curve, prec=prec)
    starts = np.array(starts_list)
    coefficients = np.array(table)  # (spans, dimension + 1, degree + 1)
    spans, rows, order = coefficients.shape
    dimension = rows - 1
    low, high = float(curve.knot_values[0]), float(curve.knot_values[-1])

    def horner(c, t):
        acc = np.broadcast_to(c[order - 1], t.shape).copy()
        for k in range(order - 2, -1, -1):
            acc *= t
            acc += c[k]
        return acc

    def evaluate(u):
        u = np.asarray(u, dtype=float)
        scalar = u.ndim == 0
        u = np.atleast_1d(u).ravel()
        if u.size and (u.min() < low or u.max() > high):
            bad = u[(u < low) | (u > high)][0]
            raise ParameterError(f"u must lie in [{low}, {high}], got {bad!r}")
        index = np.searchsorted(starts, u, side="right") - 1
        np.clip(index, 0, spans - 1, out=index)
        out = np.empty((u.size, dimension))
        if u.size > 1 and np.all(index[1:] >= index[:-1]):
            bounds = np.searchsorted(index, np.arange(spans + 1))
            for s in range(spans):
                lo, hi = bounds[s], bounds[s + 1]
                if lo == hi:
                    continue
                t = u[lo:hi] - starts[s]
                den = horner(coefficients[s, dimension], t)
                for d in range(dimension):
                    out[lo:hi, d] = horner(coefficients[s, d], t) / den
        else:
            t = u - starts[index]
            den = horner([coefficients[index, dimension, k] for k in range(order)], t)
            for d in range(dimension):
                out[:, d] = horner([coefficients[index, d, k] for k in range(order)], t) / den
        return out[0] if scalar else out

    return evaluate
