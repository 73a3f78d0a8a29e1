"""Parameter and knot vectors (thesis Def. 7–12) through the public API: exact
values worked by hand on small data, tests/reference.py at 50 digits on larger
data, and every bad input refused with its own message."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest
import sympy
from sympy import Rational as R, sqrt

import reference
import symnurbs
from symnurbs import errors, knot_vector, parameter_vector

WAVE = [(0, 0), (1, 3), (3, 2), (4, 5), (6, 1), (8, 4), (9, 0)]


def test_parameters_by_hand():
    points = [(0, 0), (3, 4), (3, 5), (3, 7)]  # chords 5, 1, 2
    assert parameter_vector(points) == (0, R(1, 3), R(2, 3), 1)
    assert parameter_vector(points, "chord") == (0, R(5, 8), R(3, 4), 1)
    h = parameter_vector(points, "centripetal")  # sqrt(5), 1, sqrt(2) over their sum
    total = sqrt(5) + 1 + sqrt(2)
    assert [sympy.radsimp(a - b) for a, b in zip(h, (0, sqrt(5) / total, (sqrt(5) + 1) / total, 1))] == [0] * 4
    assert all(type(v) is not float for v in h)


def test_knots_by_hand():
    points = [(0, 0), (1, 1), (2, 0), (4, 2), (5, 0)]
    assert knot_vector(points, 2) == (0, 0, 0, R(1, 3), R(2, 3), 1, 1, 1)
    assert knot_vector(points, 3) == (0, 0, 0, 0, R(1, 2), 1, 1, 1, 1)
    hs = (0, R(1, 10), R(1, 2), R(3, 5), 1)
    assert knot_vector(points, 2, "average", parameters=hs) == (0, 0, 0, R(3, 10), R(11, 20), 1, 1, 1)
    assert knot_vector(points, 3, "average", parameters=hs) == (0, 0, 0, 0, R(2, 5), 1, 1, 1, 1)
    # centroid knots at p = 3: T_0 = Q_0, T_1 = (Q_0 + ... + Q_4) / 5 = (12/5, 3/5), T_2 = Q_4
    l1, l2 = sqrt(R(144, 25) + R(9, 25)), sqrt(R(169, 25) + R(9, 25))
    (u,) = knot_vector(points, 3, "centroid")[4:5]
    assert sympy.radsimp(u - l1 / (l1 + l2)) == 0


@pytest.mark.parametrize("parametrization", ["uniform", "chord", "centripetal"])
@pytest.mark.parametrize("knots, degree", [("uniform", 2), ("uniform", 3), ("average", 2), ("average", 3),
                                           ("centroid", 2), ("centroid", 3), ("centroid", 5)])
def test_vectors_agree_with_the_reference(parametrization, knots, degree):
    hs = parameter_vector(WAVE, parametrization)
    us = knot_vector(WAVE, degree, knots, parameters=hs)
    assert len(us) == len(WAVE) + degree + 1
    expected_h = reference.parameters(WAVE, parametrization, dps=50)
    expected_u = reference.knot_vector(WAVE, degree, knots, parametrization, dps=50)
    with mpmath.workdps(50):
        assert max(abs(mpmath.mpf(sympy.N(a, 60)) - b) for a, b in zip(hs, expected_h)) < mpmath.mpf(10) ** -45
        assert max(abs(mpmath.mpf(sympy.N(a, 60)) - b) for a, b in zip(us, expected_u)) < mpmath.mpf(10) ** -45
    assert us[:degree + 1] == (0,) * (degree + 1) and us[-degree - 1:] == (1,) * (degree + 1)
    assert list(us) == sorted(us, key=lambda v: sympy.N(v, 60))


@pytest.mark.parametrize("call, error, message", [
    (lambda: parameter_vector([(1, 2)]), errors.InputError, "a parameter vector needs at least 2 points, got 1"),
    (lambda: parameter_vector([(0, 0), (1, 1)], "arc"), errors.MethodError,
     "unknown parametrization 'arc'; expected one of uniform, chord, centripetal"),
    (lambda: parameter_vector([(0, 0), (1, 1), (1, 1)], "chord"), errors.DegenerateDataError,
     r"zero chord: Q_1 and Q_2 are the same point \[1, 1\]; "
     "chord-length and centripetal parameters need distinct consecutive points"),
    (lambda: parameter_vector([(2, 3)] * 3, "centripetal"), errors.DegenerateDataError,
     r"all 3 points are equal to \[2, 3\]"),
    (lambda: knot_vector(WAVE, 2, "average"), errors.MethodError, "averaging knots need the parameter vector"),
    (lambda: knot_vector(WAVE, 2, "average", parameters=[0, 1]), errors.ParameterError,
     r"averaging knots need 7 parameter values \(one per point\), got 2"),
    (lambda: knot_vector(WAVE, 2, "average", parameters="chord"), errors.ParameterError,
     "parameters must be a sequence of numbers, got the string 'chord'"),
    (lambda: knot_vector(WAVE, 2, "even"), errors.MethodError,
     "unknown knot vector 'even'; expected one of uniform, average, centroid"),
    (lambda: knot_vector([(0, 0), (1, 0), (0, 0), (-1, 0), (0, 0)], 3, "centroid"), errors.DegenerateDataError,
     "centroid knots are undefined: all centroids T_i coincide, so L = 0"),
])
def test_bad_input_names_the_problem(call, error, message):
    with pytest.raises(error, match=f"^{message}$"):
        call()


@pytest.mark.parametrize("parameters, message", [
    ([0, R(1, 2), 1], "expected 4 parameter values .one per point., got 3"),
    ([R(1, 10), R(1, 3), R(2, 3), 1], "from h_0 = 0 to h_n = 1, got h_0 = 1/10 and h_n = 1"),
    ([0, R(1, 3), R(2, 3), R(9, 10)], "got h_0 = 0 and h_n = 9/10"),
    ([0, R(2, 3), R(2, 3), 1], "increase strictly: h_1 = 2/3 >= h_2 = 2/3"),
    ([0, 0, R(1, 2), 1], "increase strictly: h_0 = 0 >= h_1 = 0"),
    (5, "^parametrization must be one of uniform, chord, centripetal or a sequence of numbers, got 5 of type int$"),
    ([0, "x", R(1, 2), 1], "^parameter must be a decimal or a fraction such as 7/2, got 'x'$"),
])
def test_explicit_parameters_are_checked(parameters, message):
    with pytest.raises(errors.ParameterError, match=message):
        symnurbs.interpolate([(0, 0), (1, 2), (2, 1), (3, 3)], 2, parameters)


@pytest.mark.parametrize("knots, message", [
    ([0, 0, 0, R(1, 2), 1, 1], "expected 7 knots .n.p.2 for 4 points and degree 2., got 6"),
    ([0, 0, R(1, 2), R(1, 3), 1, 1, 1], "must not decrease: u_2 = 1/2 > u_3 = 1/3"),
    ([0, 0, R(1, 10), R(1, 2), 1, 1, 1], "clamped on .0, 1.: the first 3 equal to 0"),
    ([0, 0, 0, R(1, 2), 1, 1, R(11, 10)], "the last 3 equal to 1"),
    ([0, 0, 0, R(1, 2), R(9, 10), 1, 1], "the last 3 equal to 1"),
    ([0, -1, 0, R(1, 2), 1, 1, 1], "must not decrease: u_0 = 0 > u_1 = -1"),
    (5, "^knots must be one of uniform, average, centroid or a sequence of numbers, got 5 of type int$"),
    ([0, 0, 0, "x", 1, 1, 1], "^knot must be a decimal or a fraction such as 7/2, got 'x'$"),
])
def test_explicit_knots_are_checked(knots, message):
    with pytest.raises(errors.KnotVectorError, match=message):
        symnurbs.interpolate([(0, 0), (1, 2), (2, 1), (3, 3)], 2, "uniform", knots)


@pytest.mark.parametrize("knots, message", [
    ([0, 0, 0, 0, R(1, 2), 1, 1, 1], "^interior knot 0 repeats an end knot$"),
    ([0, 0, 0, R(1, 2), 1, 1, 1, 1], "^interior knot 1 repeats an end knot$"),
    ([0, 0, 0, R(1, 4), R(1, 2), R(1, 2), R(1, 2), 1, 1, 1],
     "^interior knot 1/2 has multiplicity 3, more than the degree 2$"),
    ([0, 0, 0, R(1, 2), R(1, 2), R(1, 2), R(3, 4), 1, 1, 1],
     "^interior knot 1/2 has multiplicity 3, more than the degree 2$"),
])
def test_interior_knots_are_checked(knots, message):
    points = [(0, 0), (1, 2), (2, 1), (3, 3), (4, 0), (5, 2), (6, 1)][:len(knots) - 3]
    with pytest.raises(errors.KnotVectorError, match=message):
        symnurbs.interpolate(points, 2, "uniform", knots)


def test_an_interior_knot_of_multiplicity_p_is_allowed():
    curve = symnurbs.interpolate([(0, 0), (1, 2), (2, 1), (3, 3), (4, 0)], 2, "uniform",
                                 [0, 0, 0, R(1, 2), R(1, 2), 1, 1, 1])
    assert curve.knots == (0, 0, 0, R(1, 2), R(1, 2), 1, 1, 1)
    assert tuple(curve.control_points[0]) == (0, 0) and tuple(curve.control_points[-1]) == (4, 0)


def test_explicit_vectors_are_used_as_given():
    curve = symnurbs.interpolate([(0, 0), (1, 2), (2, 1), (3, 3)], 2, [0, R(1, 4), R(1, 2), 1],
                                 [0, 0, 0, Fraction(2, 5), 1, 1, 1])
    assert curve.parameters == (0, R(1, 4), R(1, 2), 1)
    assert curve.knots == (0, 0, 0, R(2, 5), 1, 1, 1)
