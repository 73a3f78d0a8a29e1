"""``symnurbs.explore``: the widget's Python side (state in and out).  Its front end
runs in headless Chromium in tests/test_web_browser.py."""

from __future__ import annotations

import os

import pytest

import symnurbs
from symnurbs.construction import thesis
from symnurbs.errors import DegreeError
from symnurbs.io.json_contract import curve_to_dict

try:
    import anywidget  # noqa: F401
except ImportError:  # a failure under CI, a stated skip elsewhere
    if os.environ.get("CI") == "true":
        raise
    pytest.skip("symnurbs.explore needs anywidget (pip install 'symnurbs[notebooks]'); CI never skips this",
                allow_module_level=True)

THESIS = [[str(c) for c in q] for q in thesis.POINTS]


def test_state_in_and_out():
    explorer = symnurbs.explore(thesis.POINTS)
    assert explorer.input == {"points": THESIS, "degree": 3, "parametrization": "uniform", "knots": "uniform",
                              "weights": "centroid"}
    assert explorer.result == curve_to_dict(symnurbs.interpolate(thesis.POINTS, 3), 15)
    moved = [q[:] for q in THESIS]
    moved[4] = ["7.25", "4.5"]
    explorer.input = {**explorer.input, "points": moved}  # what a drag in the front end sends
    expected = symnurbs.interpolate(moved, 3)
    assert explorer.points[4] == (sympy_rational(29, 4), sympy_rational(9, 2))
    assert explorer.curve.control_points == expected.control_points
    assert explorer.result == curve_to_dict(expected, 15) and explorer.error == {}


def test_bad_input_keeps_the_curve_and_says_why():
    explorer = symnurbs.explore([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2)
    before = explorer.curve
    explorer.input = {**explorer.input, "degree": 5}
    assert explorer.error == {"error": "DegreeError", "field": "degree",
                              "message": "degree 5 needs at least 6 points (p+1), got 4; "
                                         + explorer.error["message"].split("; ", 1)[1]}
    assert explorer.curve is before
    with pytest.raises(DegreeError, match=r"^degree 3 needs at least 4 points \(p\+1\), got 2; with 2 points use degree 1$"):
        symnurbs.explore([(0, 0), (1, 1)], degree=3)


def test_a_curve_gives_its_points_and_methods():
    curve = symnurbs.interpolate(thesis.POINTS, 3, parametrization="chord", knots="average", weights="unit")
    explorer = symnurbs.explore(curve)
    assert explorer.input["parametrization"] == "chord" and explorer.input["knots"] == "average"
    decimals = lambda c: [[x.decimal(15) for x in p] for p in c.control_points]  # noqa: E731  (certified values)
    assert decimals(explorer.curve) == decimals(curve)
    knots = [0, 0, 0, "1/3", 1, 1, 1]
    explicit = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], 2, knots=knots)
    again = symnurbs.explore(explicit)
    assert again.input["knots"] == ["0", "0", "0", "1/3", "1", "1", "1"]
    assert again.curve.control_points == explicit.control_points


def sympy_rational(p, q):
    import sympy

    return sympy.Rational(p, q)
