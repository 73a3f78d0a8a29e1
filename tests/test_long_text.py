"""The readable text account of a long curve (`symnurbs interpolate FILE`, the
defaults: uniform parameters and knots, centroid weights) costs linear work: it
writes certified decimals and never builds the whole curve's exact form, whose
Θ(n²) terms made 1,000 points take more than ten minutes."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import reference

from observe import forbid
from symnurbs import interpolate
from symnurbs.cli.program import describe
from symnurbs.construction.exact_solve import root_sum_construction


def _points(n):
    return [(i, Fraction((7 * i * i) % 13, 3)) for i in range(n)]


def test_text_of_1000_points_builds_no_exact_form(monkeypatch):
    forbid(monkeypatch, root_sum_construction, "the whole curve's exact form was built for the text")
    curve = interpolate(_points(1000), 3)
    text = describe(curve, 15)
    lines = text.splitlines()
    assert sum(line.startswith("  P_") for line in lines) == 1000
    assert sum(line.startswith("  x(u) ≈ ") for line in lines) == 997  # decimals: ≈
    # the first span's numerators have no constant term: C(0) = Q_0 = (0, 0), exactly
    first_x = next(line for line in lines if line.startswith("  x(u) ≈ "))
    numerator = first_x.split(") / (")[0]
    assert numerator.endswith("u")


def test_text_decimals_agree_with_the_reference():
    """The control points the text shows agree with tests/reference.py (dense
    mpmath solve) to the 15 printed digits."""
    points = _points(40)
    text = describe(interpolate(points, 3), 15)
    ref = reference.reference_curve(points, 3, "uniform", "uniform", "centroid", dps=40)
    shown = [line.strip().split(" ≈ ")[-1].split(" = ")[-1] for line in text.splitlines() if line.startswith("  P_")]
    assert len(shown) == 40
    with mpmath.workdps(40):
        for printed, expected in zip(shown, ref["control_points"]):
            for value, exact in zip(printed.strip("[]").split("; "), expected):
                assert abs(mpmath.mpf(value) - exact) <= abs(exact) * mpmath.mpf(10) ** -14, (value, exact)
