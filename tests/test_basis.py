"""Basis functions: exact identities, half-open spans, and peers (SciPy, SymPy)."""

from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings, strategies as st
from scipy.interpolate import BSpline

import symnurbs
from symnurbs.errors import DegreeError, KnotVectorError
from strategies import clamped_knot_vectors

U = sympy.Symbol("u")  # plain, as symnurbs.u


def _values(functions, x):
    return [f(x) for f in functions]


@settings(max_examples=40, deadline=None)
@given(clamped_knot_vectors())
def test_partition_of_unity_exactly_on_every_span(data):
    knots, p = data
    functions = symnurbs.basis_functions(knots, p)
    for s in range(len(functions[0].pieces)):
        total = [sum((f.pieces[s][1][k] for f in functions), sympy.S.Zero) for k in range(p + 1)]
        assert total == [1] + [0] * p


@settings(max_examples=40, deadline=None)
@given(clamped_knot_vectors(), st.lists(st.fractions(0, 1, max_denominator=50), min_size=1, max_size=5))
def test_nonnegative_and_locally_supported(data, xs):
    knots, p = data
    for f in symnurbs.basis_functions(knots, p):
        lo, hi = knots[f.index], knots[f.index + p + 1]
        for x in xs:
            value = f(sympy.Rational(x.numerator, x.denominator))
            assert value >= 0
            inside = lo <= x < hi or (x == 1 and hi == 1 and lo < 1)
            if not inside:
                assert value == 0


def test_half_open_spans_at_an_interior_knot():
    """At u = 1/2 only the span starting there counts (SymPy's own closed
    intervals double-count here, its issue #15677)."""
    n0 = symnurbs.basis_functions([0, sympy.Rational(1, 2), 1], 0)
    assert [f(sympy.Rational(1, 2)) for f in n0] == [0, 1]
    assert [f(1) for f in n0] == [0, 1]  # the last span is closed
    assert [f(0) for f in n0] == [1, 0]


def test_zero_length_span_terms_are_zero():
    third = sympy.Rational(1, 3)
    functions = symnurbs.basis_functions([0, 0, 0, third, third, 1, 1, 1], 2)
    assert len(functions[0].pieces) == 2  # the zero-length span [1/3, 1/3) is skipped
    assert [f(third) for f in functions] == [0, 0, 1, 0, 0]
    assert functions[2].polynomial(0) == 9 * U**2
    assert sympy.expand(functions[2].polynomial(1) - sympy.Rational(9, 4) * (1 - U) ** 2) == 0


def test_lower_degrees_as_in_section_3_3():
    levels = symnurbs.basis_functions([0, 0, 0, 0, sympy.Rational(1, 2), 1, 1, 1, 1], 3, lower=True)
    assert [len(levels[k]) for k in range(4)] == [8, 7, 6, 5]


def test_piecewise_conversion():
    f = symnurbs.basis_functions([0, 0, sympy.Rational(1, 2), 1, 1], 1)[1]
    pw = f.as_piecewise(U)
    assert pw.subs(U, sympy.Rational(1, 4)) == sympy.Rational(1, 2)
    assert pw.subs(U, sympy.Rational(1, 2)) == 1
    assert pw.subs(U, 1) == 0


def test_irrational_knots_stay_exact():
    r = sympy.sqrt(2) / 2
    functions = symnurbs.basis_functions([0, 0, r, 1, 1], 1)
    assert sympy.simplify(functions[1].polynomial(0) - U / r) == 0
    assert sympy.simplify(sum(f.polynomial(1) for f in functions) - 1) == 0


@pytest.mark.parametrize(
    "knots, degree, error, message",
    [
        ([0, 0, 1, 1], -1, DegreeError, "non-negative integer, got -1"),
        ([0, 1], 1, KnotVectorError, "too few for degree 1"),
        ([0, 0, 0, 0], 1, KnotVectorError, "no nonempty span"),
        ([0, 1, "1/2", 1], 1, KnotVectorError, "must not decrease"),
    ],
)
def test_basis_errors(knots, degree, error, message):
    with pytest.raises(error, match=message):
        symnurbs.basis_functions(knots, degree)


# -- peers -----------------------------------------------------------------------


@settings(max_examples=30, deadline=None)
@given(clamped_knot_vectors(), st.lists(st.fractions(0, Fraction(49, 50), max_denominator=100), min_size=1, max_size=6))
def test_values_match_scipy_design_matrix(data, xs):
    knots, p = data
    functions = symnurbs.basis_functions(knots, p)
    t = np.array([float(u) for u in knots])
    x = np.array([float(v) for v in xs])
    matrix = BSpline.design_matrix(x, t, p).toarray()
    ours = np.array([[float(f(sympy.Rational(v.numerator, v.denominator))) for f in functions] for v in xs])
    # floats of exact rationals vs SciPy's float recursion: agreement to rounding
    assert np.allclose(ours, matrix, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize(
    "knots",
    [
        [0, 0, 0, 0, *[sympy.Rational(i, 6) for i in range(1, 6)], 1, 1, 1, 1],  # the thesis's U
        [0, 0, 0, 0, sympy.Rational(1, 5), sympy.Rational(1, 2), sympy.Rational(1, 2), sympy.Rational(7, 9), 1, 1, 1, 1],
    ],
)
def test_pieces_match_sympy_bspline_basis_set_inside_spans(knots):
    p = 3
    ours = symnurbs.basis_functions(knots, p)
    theirs = sympy.bspline_basis_set(p, knots, U)
    for f, g in zip(ours, theirs):
        for s, ((a, b), _) in enumerate(f.pieces):
            mid = (a + b) / 2
            branch = next(expr for expr, cond in g.args if cond.subs(U, mid) == sympy.true)
            assert sympy.expand(branch - f.polynomial(s, U)) == 0
