"""Properties of the stress grid (issue 11, item 2; tests/test_stress_grid.py):
hypothesis on every axis with random small data at three scales, and affine
weights, whose denominators vanish exactly in places, on the certified paths."""

import itertools
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import reference
from strategies import point_sets
from symnurbs import interpolate
from symnurbs.errors import SymnurbsError
from test_stress_grid import ALL, KNOTS, PARAMETRIZATIONS, REF_DPS, WEIGHTS, _check_api, _expect_refusal, _weights


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.large_base_example])
@given(points=point_sets(min_points=2, max_points=6), data=st.data())
def test_random_data_on_every_axis(points, data):
    """Random rational data, scaled by 10^-300, 1 or 10^300, on a random
    combination of every axis: our values against the reference, or both refuse."""
    scale = data.draw(st.sampled_from([Fraction(1, 10**300), Fraction(1), Fraction(10**300)]))
    points = [tuple(c * scale for c in q) for q in points]
    degree = data.draw(st.integers(1, min(4, len(points) - 1)))
    h, u, w = (data.draw(st.sampled_from(axis)) for axis in (PARAMETRIZATIONS, KNOTS, WEIGHTS))
    case = ("random", degree, h, u, w)
    try:
        ref = reference.reference_curve(points, degree, h, u, weights=_weights(w, len(points)), dps=REF_DPS)
    except ValueError as error:
        ref = error
    try:
        curve = interpolate(points, degree, h, u, _weights(w, len(points)))
    except SymnurbsError as error:
        _expect_refusal(error, ref, case)
        return
    assert not isinstance(ref, ValueError), (case, ref)
    _check_api(curve, ref, case)


@pytest.mark.parametrize("name", ["decimals30", "3d"])
def test_affine_weights_make_exact_zeros_in_denominators(name):
    """Weights affine in i make Σ N_{i,p}(u)·w_i of lower degree on interior spans
    of uniform knots: coefficients exactly zero on the certified (chord,
    centripetal) paths too.  The denominator depends only on U and w, so it is
    exact there (no zero decision in the radical field, whose factorization of
    60-digit radicands of 30-decimal data took ~10 s per value)."""
    points = ALL[name]
    weights = [Fraction(k + 1, 3) for k in range(len(points))]
    for degree, h, u in itertools.product((2, 3, 4), PARAMETRIZATIONS, ("uniform", "average")):
        case = (name, degree, h, u, "affine")
        ref = reference.reference_curve(points, degree, h, u, weights=weights, dps=REF_DPS)
        _check_api(interpolate(points, degree, h, u, weights), ref, case)
