"""Interpolation: exact properties on random data, invariance, and the geomdl peer."""

from fractions import Fraction

import pytest
import sympy
from geomdl import fitting
from hypothesis import assume, given, settings, strategies as st

import symnurbs
from symnurbs.errors import SingularSystemError
from strategies import curves_data, point_sets

RATIONAL_COMBINATIONS = [("uniform", "uniform"), ("uniform", "average")]
ALL_COMBINATIONS = [(h, u) for u in ("uniform", "average", "centroid") for h in ("uniform", "chord", "centripetal")]


def build(points, degree, parametrization, knots, weights="centroid"):
    try:
        return symnurbs.interpolate(points, degree, parametrization=parametrization, knots=knots, weights=weights)
    except SingularSystemError:
        assume(False)
    except symnurbs.errors.DegenerateDataError:
        assume(False)  # e.g. a random point landing on the centroid


@settings(max_examples=30, deadline=None)
@given(curves_data(), st.sampled_from(RATIONAL_COMBINATIONS))
def test_passes_through_the_data_exactly_on_rational_paths(data, combination):
    points, degree = data
    curve = build(points, degree, *combination)
    assert curve.is_exact
    for h, q in zip(curve.parameters, points):
        value = curve(h)
        assert all(v == x for v, x in zip(value, q))  # exact: num(h) == q·den(h) in Q(w)


@settings(max_examples=25, deadline=None)
@given(curves_data(max_degree=4), st.sampled_from(ALL_COMBINATIONS))
def test_passes_through_the_data_to_certified_precision(data, combination):
    points, degree = data
    curve = build(points, degree, *combination)
    for h, q in zip(curve.parameters, points):
        for v, x in zip(curve(h), q):
            box = v.enclosure(300)
            assert box.lo <= x <= box.hi
            assert box.hi - box.lo < Fraction(1, 10**50)


@settings(max_examples=25, deadline=None)
@given(curves_data(), st.sampled_from(ALL_COMBINATIONS))
def test_clamped_ends(data, combination):
    points, degree = data
    curve = build(points, degree, *combination)
    assert [c.exact for c in curve.control_points[0]] == list(points[0])
    assert [c.exact for c in curve.control_points[-1]] == list(points[-1])


def affine(points, matrix, shift):
    return [tuple(sum(a * x for a, x in zip(row, q)) + b for row, b in zip(matrix, shift)) for q in points]


@settings(max_examples=20, deadline=None)
@given(point_sets(dimension=2, min_points=4, max_points=8), st.sampled_from(RATIONAL_COMBINATIONS))
def test_affine_invariance_with_unit_weights(points, combination):
    matrix = [[Fraction(2), Fraction(1, 3)], [Fraction(-1, 2), Fraction(3)]]
    shift = [Fraction(5), Fraction(-7, 4)]
    curve = build(points, 3, *combination, weights="unit")
    image = build(affine(points, matrix, shift), 3, *combination, weights="unit")
    mapped = affine([tuple(c.exact for c in p) for p in curve.control_points], matrix, shift)
    assert [tuple(c.exact for c in p) for p in image.control_points] == mapped


@settings(max_examples=15, deadline=None)
@given(point_sets(dimension=2, min_points=4, max_points=7), st.sampled_from(ALL_COMBINATIONS))
def test_similarity_invariance_with_centroid_weights(points, combination):
    """Chord lengths and |Q_i T| scale alike under a similarity, so parameters,
    knots and the rational basis are unchanged and the control points map."""
    c, s = Fraction(3, 5), Fraction(4, 5)  # a rational rotation, scaled by 2
    matrix = [[2 * c, -2 * s], [2 * s, 2 * c]]
    shift = [Fraction(1, 2), Fraction(-3)]
    curve = build(points, 3, *combination)
    image = build(affine(points, matrix, shift), 3, *combination)
    for p, q in zip(curve.control_points, image.control_points):
        expected = affine([tuple(Fraction(x.decimal(40)) for x in p)], matrix, shift)[0]
        for got, want in zip(q, expected):
            assert abs(Fraction(got.decimal(40)) - want) < Fraction(1, 10**30) * (1 + abs(want))


def test_three_dimensional_data():
    points = [(0, 0, 0), (1, 2, 1), (3, 3, -1), (4, 1, 2), (6, 0, 0)]
    curve = symnurbs.interpolate(points, 3)
    assert curve.dimension == 3
    assert all(len(piece.numerators) == 3 for piece in curve.coordinates())
    for h, q in zip(curve.parameters, points):
        assert all(v == x for v, x in zip(curve(h), q))


def test_coordinate_functions_are_the_rational_basis_combination():
    """x(u) from coordinates() equals Σ R_{i,p}(u) P_i built from the rational
    basis module, exactly, on every span (unit weights keep it rational)."""
    points = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)]
    curve = symnurbs.interpolate(points, 3, weights=[1, 2, 1, 3, 1])
    u = sympy.Symbol("u", real=True)
    basis = curve.rational_basis()
    for s, piece in enumerate(curve.coordinates()):
        for d, expr in enumerate(piece.expressions(u)):
            combination = sum(r.expression(s, u) * p[d].exact for r, p in zip(basis, curve.control_points))
            assert sympy.simplify(expr - combination) == 0


def test_derivative_matches_the_exact_expression():
    points = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)]
    curve = symnurbs.interpolate(points, 3)
    u = sympy.Symbol("u", real=True)
    x = sympy.Rational(1, 3)
    span = next(i for i, (a, b) in enumerate(curve.spans) if a <= x < b)
    expressions = curve.coordinates()[span].expressions(u)
    for order in (1, 2):
        for d, value in enumerate(curve.derivative(x, order)):
            expected = sympy.diff(expressions[d], u, order).subs(u, x)
            assert abs(sympy.N(value.exact - expected, 80)) < sympy.Float("1e-60")
            certified = Fraction(value.decimal(30))
            assert abs(certified - Fraction(str(sympy.N(expected, 60)))) <= abs(certified) * Fraction(1, 10**29)


@pytest.mark.parametrize("centripetal", [False, True])
def test_unit_weights_agree_with_geomdl(centripetal):
    """geomdl.fitting.interpolate_curve: chord or centripetal parameters, averaging
    knots, a B-spline (unit weights), float arithmetic and a dense solve."""
    points = [(0, 0), (1, 2), (3, 2.5), (4, 0), (6, 1), (7, 3), (9, 2)]
    theirs = fitting.interpolate_curve([list(map(float, q)) for q in points], 3, centripetal=centripetal)
    ours = symnurbs.interpolate(points, 3, "centripetal" if centripetal else "chord", "average", "unit")
    assert [float(u.evalf(30)) for u in ours.knots] == pytest.approx(theirs.knotvector, rel=1e-13, abs=1e-13)
    for p, q in zip(ours.control_points, theirs.ctrlpts):
        assert [float(c) for c in p] == pytest.approx(q, rel=1e-10, abs=1e-10)


def test_exact_closed_form_on_an_irrational_path():
    points = [(0, 0), (1, 2), (3, 2), (4, 0)]
    curve = symnurbs.interpolate(points, 2, "chord", "average")
    assert not curve.is_exact
    exact = curve.exact_control_points()
    for p, q in zip(exact, curve.control_points):
        for e, c in zip(p, q):
            assert abs(Fraction(str(sympy.N(e, 40))) - Fraction(c.decimal(35))) < Fraction(1, 10**33) * (1 + abs(Fraction(c.decimal(35))))


# -- H and U as forms: exact order and rationality without SymPy (issue 15, target 1) ----------

FORM_DATA = [
    [(0, 0), (3, 4), (3, 5), (7, 8), (8, 8)],
    [(0, 0), (1, 1), (2, 0), (3, 1), (4, 0), (5, 2), (6, 0)],  # equal chords: averaging knots equal parameters
    [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (5, 1), (6, 0), (7, 0), (8, 0)],  # zero centroid distances
    [(i, Fraction((7 * i * i) % 13, 30)) for i in range(30)],
]


@pytest.mark.parametrize("points", FORM_DATA, ids=range(len(FORM_DATA)))
@pytest.mark.parametrize("parametrization", ["uniform", "chord", "centripetal"])
@pytest.mark.parametrize("knots", ["uniform", "average", "centroid"])
def test_forms_order_parameters_and_knots_as_sympy_does(points, parametrization, knots):
    """FormOrder (the construction's exact comparisons, no SymPy) agrees with
    kernel.order.compare on SymPy's exact values for every pair of H and U, equal
    pairs included; rational_values is exactly SymPy's rationality of the vectors."""
    from symnurbs.construction.knots import knot_vector
    from symnurbs.construction.parameters import parameter_vector
    from symnurbs.kernel.order import compare
    from symnurbs.kernel.root_forms import FORMS, FormOrder, rational_values

    p = 3
    qs = [tuple(map(Fraction, q)) for q in points]
    hs = parameter_vector(qs, parametrization)
    us = knot_vector(qs, p, knots, parameters=hs)
    hf = parameter_vector(qs, parametrization, arithmetic=FORMS)
    uf = knot_vector(qs, p, knots, parameters=hf, arithmetic=FORMS)
    for exact, forms in ((hs, hf), (us, uf)):
        values = rational_values(forms)
        assert (values is not None) == all(v.is_Rational for v in exact)
        if values is not None:
            assert [sympy.Rational(q.numerator, q.denominator) for q in values] == list(exact)
    order = FormOrder()
    values = list(zip(hf + uf, hs + us))
    step = max(1, len(values) // 12)
    equal = 0
    for i, (fa, a) in enumerate(values):
        for fb, b in values[i % step::step]:
            expected = compare(a, b)
            assert order.compare(fa, fb) == expected
            equal += expected == 0 and fa is not fb and not a.is_Rational
    if parametrization != "uniform" and knots == "average" and points is FORM_DATA[1]:
        assert equal > 0  # the case the exact decision exists for: an irrational knot equal to a parameter


def test_parameters_and_knots_are_exact_sympy_built_on_first_use():
    """curve.parameters and curve.knots are SymPy's exact values, the same as
    parameter_vector and knot_vector give; the construction does not build them."""
    from symnurbs.construction.knots import knot_vector
    from symnurbs.construction.parameters import parameter_vector

    points = [(i, Fraction((7 * i * i) % 13, 3)) for i in range(12)]
    curve = symnurbs.interpolate(points, 3, "chord", "average")
    assert "parameters" not in curve._vectors.__dict__ and "knots" not in curve._vectors.__dict__
    [c.decimal(15) for p in curve.control_points for c in p]
    pieces = curve.coordinates()
    [c.decimal(15) for piece in pieces for c in piece.denominator]
    assert "parameters" not in curve._vectors.__dict__ and "knots" not in curve._vectors.__dict__
    qs = [tuple(map(Fraction, q)) for q in points]
    hs = parameter_vector(qs, "chord")
    assert curve.parameters == hs
    assert curve.knots == knot_vector(qs, 3, "average", parameters=hs)
    assert pieces[1].span == (curve.knots[4], curve.knots[5])
    assert curve.spans == tuple(piece.span for piece in pieces)


def test_comparisons_the_forms_cannot_decide_go_to_sympy(monkeypatch):
    """Past the field arithmetic's budget FormOrder raises Undecided and the build
    compares the exact SymPy values instead: the same rows."""
    from symnurbs.kernel import root_forms

    points = [(0, 0), (1, 1), (2, 0), (3, 1), (4, 0), (5, 1), (6, 0), (7, 2), (8, 0)]
    decided = symnurbs.interpolate(points, 3, "chord", "average")

    def undecided(self, a, b):
        raise root_forms.Undecided("test")

    monkeypatch.setattr(root_forms.FormOrder, "compare", undecided)
    curve = symnurbs.interpolate(points, 3, "chord", "average")

    def matrix(c):  # N(H) entry by entry: a proven zero, or 30 proven digits
        return [["0" if v == 0 else v.decimal(30) for v in row] for row in c.basis_matrix]

    assert matrix(curve) == matrix(decided)
    # h_2 = u_4 (equal chords about Q_2): row 2 has p nonzero entries, not p + 1
    assert sympy.radsimp(curve.parameters[2] - curve.knots[4]) == 0
    assert [v != 0 for v in curve.basis_matrix[2]] == [False, True, True, True] + [False] * 5
    assert [[c.decimal(20) for c in q] for q in curve.control_points] == [
        [c.decimal(20) for c in q] for q in decided.control_points]
