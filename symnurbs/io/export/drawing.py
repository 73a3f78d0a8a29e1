"""The curve as a drawing (SVG) and as samples (CSV).

* :func:`svg_drawing` -- the curve as an SVG polyline, finely sampled per span
  from the certified per-span polynomials, in the thesis's colours (uniform
  parameters green, chord-length blue, centripetal red); ``polygons=True`` adds the
  data polygon (dotted) and the control polygon (dashed) with their points.  A
  3-D curve is drawn projected onto its x-y plane.
* :func:`csv_samples` -- ``samples`` rows u, x, y(, z) at u_k = k/(samples - 1)
  (u_0 = 0, u_m = 1); each coordinate is the correctly rounded double of the exact
  C(u_k) (certified, not a floating-point evaluation).
"""

from __future__ import annotations

from fractions import Fraction

from ...errors import InputError
from ...kernel.real import to_sympy
from . import numbers

__all__ = ["svg_drawing", "csv_samples", "MAX_SAMPLES", "COLOURS"]

#: The most rows :func:`csv_samples` writes.
MAX_SAMPLES = 1_000_000

#: The thesis's colours of the three parametrizations.
COLOURS = {"uniform": "#1a9641", "chord": "#2c7bb6", "centripetal": "#d7191c"}

_PER_SPAN = 48
_SIZE = 800.0


def _escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def _axes(dimension: int) -> list[str]:
    return list("xyz"[:dimension]) if dimension <= 3 else [f"x{k + 1}" for k in range(dimension)]


def csv_samples(curve, samples: int = 101) -> str:
    """``samples`` rows ``u,x,y(,z)`` under a header line, u evenly spaced over [0, 1]."""
    curve = numbers.checked_curve(curve)
    if isinstance(samples, bool) or not isinstance(samples, int) or not 2 <= samples <= MAX_SAMPLES:
        raise InputError(f"samples must be an integer from 2 to {MAX_SAMPLES}, got {samples!r}")
    low, high = (Fraction(x) for x in numbers.bounds(curve))
    lines = [",".join(["u", *_axes(curve.dimension)])]
    for k in range(samples):
        u = low + (high - low) * Fraction(k, samples - 1)
        point = curve(to_sympy(u))
        lines.append(",".join([repr(float(u)), *(repr(numbers.double(c)) for c in point)]))
    return "\n".join(lines) + "\n"


def _sampled(data: numbers.Spans, through: list[float]) -> list[list[float]]:
    """Points of the curve at _PER_SPAN parameters per span and at ``through``
    (the h_i: the polyline passes through the data points themselves)."""
    ends = list(data.starts[1:]) + [data.high]
    us = set(through) | {data.high}
    for a, b in zip(data.starts, ends):
        us |= {a + (b - a) * j / _PER_SPAN for j in range(_PER_SPAN)}
    return [data.evaluate(u) for u in sorted(us)]


def svg_drawing(curve, *, polygons: bool = False, name: str = "curve") -> str:
    """An SVG drawing of the curve (and, with ``polygons``, of its data and control polygons)."""
    curve = numbers.checked_curve(curve)
    data = numbers.spans(curve)
    path = [p[:2] for p in _sampled(data, [numbers.double(h) for h in curve.parameter_values])]
    given = [[float(c) for c in q[:2]] for q in curve.points]
    controls = [p[:2] for p in numbers.control_points(curve)] if polygons else []
    every = path + given + controls
    xs, ys = [p[0] for p in every], [p[1] for p in every]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    extent = max(x1 - x0, y1 - y0) or 1.0
    margin = 0.05 * extent
    scale = _SIZE / (extent + 2 * margin)
    width = (x1 - x0 + 2 * margin) * scale
    height = (y1 - y0 + 2 * margin) * scale

    def xy(p) -> str:
        return f"{(p[0] - x0 + margin) * scale:.3f},{(y1 - p[1] + margin) * scale:.3f}"

    def polyline(points, style: str) -> str:
        return f'  <polyline fill="none" {style} points="{" ".join(xy(p) for p in points)}"/>'

    def dots(points, style: str) -> list[str]:
        out = []
        for p in points:
            x, y = xy(p).split(",")
            out.append(f'  <circle cx="{x}" cy="{y}" r="4" {style}/>')
        return out

    colour = COLOURS.get(curve.parametrization, "#000000")
    title = (
        f"{name}: degree {curve.degree}, {len(curve.points)} points, {curve.parametrization} parameters, "
        f"{curve.knot_vector} knots, {curve.weighting} weights"
        + (" (projected onto the x-y plane)" if curve.dimension > 2 else "")
    )
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
        f'viewBox="0 0 {width:.3f} {height:.3f}">',
        f"  <title>{_escape(title)}</title>",
        f'  <rect width="100%" height="100%" fill="white"/>',
    ]
    if polygons:
        out.append(polyline(given, 'stroke="#000000" stroke-width="1.5" stroke-dasharray="2,4" id="data-polygon"'))
        out.append(polyline(controls, 'stroke="#777777" stroke-width="1.5" stroke-dasharray="10,6" id="control-polygon"'))
        out += dots(controls, 'fill="white" stroke="#777777" stroke-width="1.5"')
    out.append(polyline(path, f'stroke="{colour}" stroke-width="2.5" stroke-linejoin="round" id="curve"'))
    out += dots(given, 'fill="#000000"')
    out.append("</svg>")
    return "\n".join(out) + "\n"
