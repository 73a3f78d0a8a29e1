"""The fast tanh–sinh of the metrics (symnurbs.quality.quadrature) against
mpmath.quad itself: the same value and the same error estimate, bit for bit, on
the metrics' own integrands (speed, κ²·speed, distance·speed) of curves with
irrational and rational coefficients, over [0, 1] and over pieces of it."""

from __future__ import annotations

import mpmath
import pytest
from mpmath import mp, mpf

from symnurbs.construction import thesis
from symnurbs.construction.build import interpolate
from symnurbs.quality import metrics
from symnurbs.quality.numeric_form import FIX, WORKING_DIGITS, integrate, numeric
from symnurbs.quality.quadrature import tanh_sinh

INTERVALS = [(mpf(0), mpf(1)), (mpf("0.1"), mpf("0.7")), (mpf(1) / 3, mpf(1) / 3 + mpf(10) ** -9), (mpf(0), mpf(0))]


def _curves():
    yield interpolate(thesis.POINTS, 3, parametrization="centripetal", knots="centroid", weights="centroid")
    yield interpolate(thesis.POINTS, 3, parametrization="chord", knots="average", weights="unit")
    yield interpolate([(0, 0), (1, 3), (2, -1), (4, 4), (5, 0)], 2, weights="unit")


@pytest.mark.parametrize("curve", list(_curves()), ids=["centroid-centripetal", "chord-unit", "degree-2"])
def test_same_numbers_as_mpmath_quad(curve):
    data = numeric(curve)
    polyline = metrics._Polyline(data.points)
    checked = 0
    with mp.workdps(WORKING_DIGITS):
        for piece in data.pieces[:3]:
            state = polyline.state(piece.point_fixed(1 << (FIX - 1)))
            pairs = [(piece.speed, piece.speed_raw), (piece.curvature_squared_speed, piece.curvature_raw),
                     (lambda t, p=piece: metrics._distance_speed(p, polyline, state, t),
                      lambda x, p=piece: metrics._distance_speed_raw(p, polyline, state, x))]
            for lo, hi in INTERVALS:
                for slow, fast in pairs:
                    expected = mpmath.quad(slow, [lo, hi], error=True)
                    got = tanh_sinh(fast, lo, hi, FIX)
                    assert got[0]._mpf_ == expected[0]._mpf_ and got[1]._mpf_ == expected[1]._mpf_
                    checked += 1
    assert checked == 3 * len(INTERVALS) * 3


def test_integrate_takes_the_fast_path_to_the_same_result():
    curve = interpolate(thesis.POINTS, 3, parametrization="chord", knots="centroid", weights="centroid")
    piece = numeric(curve).pieces[2]
    with mp.workdps(WORKING_DIGITS):
        slow = integrate(piece.speed, mpf(0), mpf(1))
        fast = integrate(None, mpf(0), mpf(1), fixed=piece.speed_raw)
    assert slow[0]._mpf_ == fast[0]._mpf_ and slow[1]._mpf_ == fast[1]._mpf_
    # and it integrates what it is given: the speed is not the κ²·speed
    with mp.workdps(WORKING_DIGITS):
        other = integrate(None, mpf(0), mpf(1), fixed=piece.curvature_raw)
    assert other[0] != fast[0]


def test_an_infinite_integrand_value_gives_an_infinite_integral():
    with mp.workdps(WORKING_DIGITS):
        value, _ = tanh_sinh(lambda x: None, mpf(0), mpf(1), FIX)
        reference = mpmath.quad(lambda t: mpmath.inf, [0, 1])
    assert mpmath.isinf(value) and value == reference


def test_unit_weight_comparison_writes_its_exact_inflection_counts_as_json():
    """Unit weights on the thesis data: rational coefficients, inflections counted
    exactly by SymPy; their counts are JSON integers (a SymPy Zero made the JSON
    writer fail)."""
    import json

    from symnurbs.quality.inflections import inflections
    from symnurbs.quality.methods import _inflection_dict  # noqa: PLC2701  (this subpackage's own)
    from symnurbs.quality.metrics import Quality  # noqa: F401

    curve = interpolate(thesis.POINTS, 3, weights="unit")
    found = inflections(curve)
    assert found.method.startswith("exact")

    class _Q:
        inflections = found

    out = _inflection_dict(_Q)
    assert json.loads(json.dumps(out))["curve"] == found.curve == 3
    assert type(out["value"]) is int and type(out["curve"]) is int
