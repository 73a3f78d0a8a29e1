"""The compiled numeric path: floats from the exact coordinate functions."""

from fractions import Fraction

import numpy as np
import pytest
import sympy

import symnurbs
from symnurbs.errors import ParameterError
from symnurbs.io.numeric import evaluator


@pytest.fixture(scope="module")
def thesis_curve():
    return symnurbs.thesis.curve("uniform", "uniform")


def test_passes_through_the_data(thesis_curve):
    f = evaluator(thesis_curve)
    for h, q in zip(thesis_curve.parameters, thesis_curve.points):
        assert f(float(h)) == pytest.approx([float(c) for c in q], rel=1e-14, abs=1e-14)


@pytest.mark.parametrize("parametrization, knots", [("uniform", "uniform"), ("chord", "centroid")])
def test_agrees_with_the_exact_curve(parametrization, knots):
    """C(u) at exact dyadic u (exactly representable as doubles), against the
    exact evaluation rounded from a 30-digit certified decimal."""
    curve = symnurbs.thesis.curve(parametrization, knots)
    f = evaluator(curve)
    us = [Fraction(k, 64) for k in range(65)]
    got = f(np.array([float(u) for u in us]))
    for row, u in zip(got, us):
        exact = [float(Fraction(c.decimal(30))) for c in curve(sympy.Rational(u.numerator, u.denominator))]
        assert list(row) == pytest.approx(exact, rel=1e-14, abs=1e-14)


def test_sorted_and_unsorted_input_agree(thesis_curve):
    f = evaluator(thesis_curve)
    u = np.linspace(0, 1, 1001)
    order = np.random.default_rng(3).permutation(u.size)
    np.testing.assert_allclose(f(u)[order], f(u[order]), rtol=1e-15, atol=0)


def test_shapes_and_range(thesis_curve):
    f = evaluator(thesis_curve)
    assert f(0.5).shape == (2,)
    assert f([0.0, 1.0]).shape == (2, 2)
    with pytest.raises(ParameterError, match="1.5"):
        f([0.5, 1.5])
