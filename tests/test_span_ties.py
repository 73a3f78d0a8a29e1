"""Span ties seen in the output: where a parameter h_r equals a knot exactly (equal
chords with averaging knots: (h_{i-1} + h_i + h_{i+1}) / 3 = h_i), the collocation
matrix N(H) that ``curve.basis_matrix`` gives is the textbook one, entry by entry,
against tests/reference.py's recursive Cox–de Boor at 50 digits, and its zeros are
proven zeros.  Through the public API only."""

from __future__ import annotations

import mpmath
import pytest
import sympy

import reference
import symnurbs

#: Equal chords (√2) but for two of √5: chord and centripetal parameters are
#: irrational, and averaging knots meet parameters exactly between equal chords.
EQUAL_CHORDS = [(0, 0), (1, 1), (2, 0), (3, 1), (4, 0), (5, 1), (6, 0), (7, 2), (8, 0), (9, 1), (10, 0)]

CASES = [("chord", "average", 3), ("chord", "average", 2), ("centripetal", "average", 3),
         ("uniform", "average", 3), ("chord", "centroid", 3), ("uniform", "uniform", 3)]


def exact_ties(curve) -> list[tuple[int, int]]:
    """(r, j) with h_r = u_j for an interior parameter, decided by SymPy (radsimp
    of the difference), not by symnurbs."""
    hs, us = curve.parameters, curve.knots
    return [(r, j) for r in range(1, len(hs) - 1) for j, u in enumerate(us)
            if abs(float(hs[r] - u)) < 1e-9 and sympy.radsimp(hs[r] - u) == 0]


@pytest.mark.parametrize("parametrization, knots, degree", CASES, ids=lambda v: str(v))
def test_the_matrix_at_span_ties_is_cox_de_boor(parametrization, knots, degree):
    curve = symnurbs.interpolate(EQUAL_CHORDS, degree, parametrization, knots)
    ties = exact_ties(curve)
    if knots == "average" and degree % 2:
        assert len(ties) >= 4, ties  # the ties this test is about are there
    with mpmath.workdps(60):
        hs = reference.parameters(EQUAL_CHORDS, parametrization, dps=55)
        us = reference.knot_vector(EQUAL_CHORDS, degree, knots, parametrization, dps=55)
        for r, row in enumerate(curve.basis_matrix):
            for i, value in enumerate(row):
                expected = reference.basis_function(i, degree, us, hs[r])
                if abs(expected) < mpmath.mpf(10) ** -40:
                    assert value == 0, f"N_{i},{degree}(h_{r}) = {value.decimal(5)}, a zero not proven"
                else:
                    assert value != 0
                    got = mpmath.mpf(value.decimal(45))
                    assert abs(got - expected) < mpmath.mpf(10) ** -40, (r, i, got, expected)
    # At h_r = u_j (a simple knot) N_{j-p}(h_r) = 0: each such row has p nonzero entries, not p + 1.
    for r, j in ties:
        assert sum(1 for value in curve.basis_matrix[r] if value != 0) == degree, (r, j)


@pytest.mark.parametrize("parametrization, knots, degree", CASES[:3], ids=lambda v: str(v))
def test_the_ends_interpolate_exactly(parametrization, knots, degree):
    """h_0 = u_0 = … = u_p and h_n = u_m: the first and last rows are unit rows, exactly."""
    curve = symnurbs.interpolate(EQUAL_CHORDS, degree, parametrization, knots)
    first, last = curve.basis_matrix[0], curve.basis_matrix[-1]
    assert first[0] == 1 and all(v == 0 for v in first[1:])
    assert last[-1] == 1 and all(v == 0 for v in last[:-1])
    assert tuple(curve.control_points[0]) == tuple(EQUAL_CHORDS[0])
    assert tuple(curve.control_points[-1]) == tuple(EQUAL_CHORDS[-1])


def test_a_parameter_on_the_first_knot_of_its_support_is_singular():
    """Explicit knots with u_3 = h_3 = 3/4 at degree 2: N_3(h_3) = 0, so the
    Schoenberg–Whitney condition fails for i = 3 exactly at the tie (and holds a
    hair away from it)."""
    points = [(0, 0), (1, 2), (2, 1), (3, 3), (4, 0)]
    knots = [0, 0, 0, sympy.Rational(3, 4), sympy.Rational(7, 8), 1, 1, 1]
    with pytest.raises(symnurbs.errors.SingularSystemError, match=r"fails for i = 3: h_3 = 3/4"):
        symnurbs.interpolate(points, 2, "uniform", knots)
    nearby = [0, 0, 0, sympy.Rational(3, 4) - sympy.Rational(1, 10**30), sympy.Rational(7, 8), 1, 1, 1]
    curve = symnurbs.interpolate(points, 2, "uniform", nearby)
    assert curve.basis_matrix[3][3] != 0 and curve.basis_matrix[3][3] > 0
