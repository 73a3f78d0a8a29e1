"""ValueRef, the place of a derived value, and the zero decision that reads it
(symnurbs/construction/refs.py, zeros.py): the tuple form is read to the same
place, every kind names itself in words, and the decision fixes what the
construction fixes, checked against the independent reference."""

from __future__ import annotations

from fractions import Fraction as F

import mpmath
import pytest

import reference
from symnurbs import interpolate
from symnurbs.construction.exact_decision import is_zero_exactly
from symnurbs.construction.refs import ValueRef, as_ref
from symnurbs.construction.zeros import forced_value

REFS = [
    (("control point", 3, 1), ValueRef.control_point(3, 1), "P_3.y"),
    (("homogeneous", 2, 0), ValueRef.homogeneous(2, 0), "w_2·P_2.x"),
    (("numerator", 4, 0, 2), ValueRef.numerator(4, 0, 2), "the u^2 coefficient of the numerator of x(u) on span 4"),
    (("denominator", 1, None, 3), ValueRef.denominator(1, 3), "the u^3 coefficient of the denominator on span 1"),
    (("derivative", 0, 1, F(1, 2), 2), ValueRef.derivative(0, 1, F(1, 2), 2), "y^(2)(1/2) on span 0"),
    (("basis", 5, 4), ValueRef.entry("basis", 5, 4), "N_4,p(h_5)"),
    (("rational", 5, 4), ValueRef.entry("rational", 5, 4), "R_4,p(h_5)"),
    (("control point", 0, 3), ValueRef.control_point(0, 3), "P_0.x_3"),
]


@pytest.mark.parametrize("where, ref, words", REFS, ids=[w for _, _, w in REFS])
def test_the_tuple_form_names_the_same_place(where, ref, words):
    assert as_ref(where) == ref and as_ref(ref) is ref
    assert hash(as_ref(where)) == hash(ref)
    assert ref.describe() == words


def test_a_place_of_no_kind_is_refused():
    with pytest.raises(ValueError, match="no value of kind 'knot'"):
        as_ref(("knot", 3))


def test_kinds_and_coordinates():
    ref = ValueRef.numerator(2, 0, 1)
    assert ref.is_coefficient and not ref.is_point
    assert ref.with_coordinate(1) == ValueRef.numerator(2, 1, 1)
    assert ValueRef.coefficient(2, None, 1) == ValueRef.denominator(2, 1)
    assert ValueRef.control_point(1, 0).is_point and not ValueRef.control_point(1, 0).is_coefficient


MIRRORED = [(0, 0), (1, 2), (3, 3), (5, 2), (6, 0)]  # mirrored about x = 3


def test_the_decision_fixes_the_mirror_line_exactly():
    """P_2.x of data mirrored about x = 3 lies on the mirror line: 3 exactly, by
    symmetry, on an irrational path (chord parameters); P_2.y is fixed by nothing
    but its solve, and the reference agrees with both."""
    curve = interpolate(MIRRORED, 3, "chord", "average", "centroid")
    data = curve._data
    middle = forced_value(data, ValueRef.control_point(2, 0))
    assert middle is not None and middle.fraction == 3
    assert forced_value(data, ("control point", 2, 0)).fraction == 3
    assert forced_value(data, ValueRef.control_point(2, 1)) is None
    ref = reference.reference_curve(MIRRORED, 3, "chord", "average", "centroid", dps=40)
    with mpmath.workdps(40):
        assert abs(ref["control_points"][2][0] - 3) < mpmath.mpf("1e-30")
        assert abs(mpmath.mpf(curve.control_points[2][1].decimal(20)) - ref["control_points"][2][1]) < 1e-18


def test_the_first_span_starts_at_q0():
    """C(0) = Q_0: the constant coefficients of the first span are w_0·Q_0 and w_0."""
    curve = interpolate([(2, 5), (1, 7), (4, 4), (6, 9)], 2, "centripetal", "centroid", "centroid")
    data = curve._data
    w0 = curve.weights[0]
    assert forced_value(data, ValueRef.denominator(0, 0)).exact == w0
    assert forced_value(data, ValueRef.numerator(0, 1, 0)).exact == 5 * w0
    assert forced_value(data, ValueRef.numerator(1, 1, 0)) is None  # not on the other spans


def test_own_test_reads_the_place():
    """One value's exact test of a zero coefficient of symmetric data, and of a
    nonzero one, named either way."""
    points = [(0, 0), (1, 2), (2, 3), (3, 2), (4, 0)]
    curve = interpolate(points, 2, "uniform", "uniform", "centroid")  # deferred: fourth-root weights
    inputs = curve._data.exact_inputs()
    for piece_index, piece in enumerate(curve.coordinates()):
        for e, value in enumerate(piece.numerators[0]):
            zero = value.exact == 0
            assert is_zero_exactly(inputs, ValueRef.numerator(piece_index, 0, e)) is zero
            assert is_zero_exactly(inputs, ("numerator", piece_index, 0, e)) is zero
