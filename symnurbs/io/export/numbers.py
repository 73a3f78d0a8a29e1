"""The numbers every exporter writes, as doubles: knots, weights, control points
(Euclidean and homogeneous) and the per-span polynomials in a local parameter.

Each double is the correctly rounded value of the exact (or certified) number:
:meth:`symnurbs.Real.__float__` returns the double both ends of an enclosure round
to.  The span polynomials come from :func:`symnurbs.io.numeric.span_coefficients`:
re-expanded about each span's start from enclosures narrower than 2^-80 of the
polynomial's size, then rounded once.
"""

from __future__ import annotations

import importlib
from fractions import Fraction
from dataclasses import dataclass

from ...construction.curve import Curve
from ...errors import CertificationError, MissingDependencyError, UnsupportedCurveError
from ...kernel.interval import MAX_PRECISION
from ...kernel.real import as_real
from ..numeric import span_coefficients

__all__ = ["double", "knots", "weights", "control_points", "homogeneous_points", "is_weighted",
           "Spans", "spans", "require", "checked_curve", "bounds"]


def double(value) -> float:
    """The double nearest to an exact SymPy number, ``Fraction``, int or :class:`Real`
    (zero as +0.0).  A value that cannot be separated from zero but is proven
    smaller than 2^-1075 in magnitude rounds to 0.0, correctly."""
    real = as_real(value, decide_zero=False)
    try:
        return float(real) + 0.0
    except CertificationError:
        box = real.enclosure(MAX_PRECISION)
        if max(abs(box.lo), abs(box.hi)) <= _BELOW_HALF_SUBNORMAL:
            return 0.0
        raise


_BELOW_HALF_SUBNORMAL = Fraction(1, 2**1075)


def checked_curve(curve, *, max_dimension: int | None = None, target: str = "this format") -> Curve:
    """``curve`` itself, if it is a :class:`Curve` of at most ``max_dimension`` coordinates."""
    if not isinstance(curve, Curve):
        raise UnsupportedCurveError(f"expected a symnurbs Curve, got {type(curve).__name__} {curve!r:.60}")
    if max_dimension is not None and curve.dimension > max_dimension:
        raise UnsupportedCurveError(
            f"{target} holds curves of at most {max_dimension} coordinates, got a {curve.dimension}-D curve"
        )
    return curve


def knots(curve: Curve) -> list[float]:
    """The full clamped knot vector u_0, ..., u_m (m = n + p + 1), read from
    ``curve.knot_values`` (certified from the construction's forms; the SymPy
    ``curve.knots`` of chord-length parameters have Θ(n²) terms)."""
    return [double(u) for u in curve.knot_values]


def weights(curve: Curve) -> list[float]:
    return [double(w) for w in curve.weight_values]


def is_weighted(curve: Curve) -> bool:
    """False when every weight is exactly 1 (a plain B-spline)."""
    return any(not w.is_rational or w.fraction != 1 for w in curve.weight_values)


def control_points(curve: Curve) -> list[list[float]]:
    """The Euclidean control points P_i."""
    return [[double(c) for c in p] for p in curve.control_points]


def homogeneous_points(curve: Curve) -> list[list[float]]:
    """(w_i·P_i, w_i): each coordinate of w_i·P_i rounded once from its exact value."""
    return [[double(c) for c in p] + [w] for p, w in zip(curve.homogeneous_control_points, weights(curve))]


def bounds(curve: Curve) -> tuple[float, float]:
    """The domain [u_0, u_m] as doubles."""
    u = curve.knot_values
    return double(u[0]), double(u[-1])


@dataclass(frozen=True)
class Spans:
    """Per nonempty span s: its start ``starts[s]`` (a double) and the coefficients,
    ascending in t = u - starts[s], of each numerator and then the denominator:
    ``polynomials[s][d]`` for d < dimension, ``polynomials[s][dimension]``."""

    dimension: int
    degree: int
    low: float
    high: float
    starts: tuple[float, ...]
    polynomials: tuple[tuple[tuple[float, ...], ...], ...]

    def evaluate(self, u: float) -> list[float]:
        """C(u) in floating point (pure Python; for drawing)."""
        lo, hi = 0, len(self.starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if self.starts[mid] <= u:
                lo = mid
            else:
                hi = mid - 1
        t = u - self.starts[lo]
        values = []
        for coefficients in self.polynomials[lo]:
            acc = 0.0
            for c in reversed(coefficients):
                acc = acc * t + c
            values.append(acc)
        den = values[-1]
        return [v / den for v in values[:-1]]


def spans(curve: Curve) -> Spans:
    starts, table = span_coefficients(curve)
    low, high = bounds(curve)
    return Spans(
        dimension=curve.dimension,
        degree=curve.degree,
        low=low,
        high=high,
        starts=tuple(starts),
        polynomials=tuple(tuple(tuple(poly) for poly in piece) for piece in table),
    )


def require(module: str, extra: str, what: str):
    """Import an optional dependency, or say which extra installs it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        top = module.split(".")[0]
        raise MissingDependencyError(
            f"{what} needs the package {top!r}, which is not installed: pip install 'symnurbs[{extra}]'"
        ) from None
