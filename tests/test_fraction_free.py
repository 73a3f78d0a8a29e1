"""The banded sweep, Bareiss's elimination (tests/bareiss.py, the sweep's
independent check) and the common-denominator form of RootSum, against SymPy's dense exact linear algebra and plain Fraction arithmetic."""

import math
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings, strategies as st

from bareiss import solve_banded_integral, without_content  # tests/bareiss.py: the independent check

from symnurbs.kernel.banded_sweep import solve_banded_sweep
from symnurbs.kernel.fraction_free import integral_rows
from symnurbs.kernel.radicals import RootBasis, RootSum
from symnurbs.errors import SingularSystemError


@st.composite
def banded_systems(draw):
    """(rows, rhs): an integer banded matrix row by row as (first column,
    values), first columns non-decreasing and at most the row index, last
    columns non-decreasing, and integer right-hand sides."""
    size = draw(st.integers(1, 9))
    width = draw(st.integers(0, 4))
    columns = draw(st.integers(1, 3))
    rows, lo, last = [], 0, 0
    for r in range(size):
        lo = draw(st.integers(lo, r))
        last = draw(st.integers(max(last, r), min(size - 1, max(last, r) + width)))
        values = draw(st.lists(st.integers(-9, 9), min_size=last - lo + 1, max_size=last - lo + 1))
        rows.append((lo, values))
    rhs = draw(st.lists(st.lists(st.integers(-50, 50), min_size=columns, max_size=columns),
                        min_size=size, max_size=size))
    return rows, rhs


def dense(rows, size):
    m = sympy.zeros(size, size)
    for r, (lo, values) in enumerate(rows):
        for k, v in enumerate(values):
            m[r, lo + k] = v
    return m


@settings(max_examples=300, deadline=None)
@given(banded_systems())
def test_solution_equals_sympy_dense_solve(system):
    rows, rhs = system
    size = len(rows)
    a, b = dense(rows, size), sympy.Matrix(rhs)
    minors = [a[:k, :k].det() for k in range(1, size + 1)]
    if any(m == 0 for m in minors):
        with pytest.raises(SingularSystemError, match="leading principal minor"):
            solve_banded_integral(rows, rhs)
        return
    det, y = solve_banded_integral(rows, rhs)
    assert det == abs(minors[-1])
    assert sympy.Matrix(y) / det == a.LUsolve(b)


@settings(max_examples=100, deadline=None)
@given(banded_systems())
def test_without_content_keeps_the_solution(system):
    rows, rhs = system
    try:
        det, y = solve_banded_integral(rows, rhs)
    except SingularSystemError:
        return
    d, z = without_content(det, y)
    assert math.gcd(d, *(v for row in z for v in row)) == 1
    assert [[Fraction(v, d) for v in row] for row in z] == [[Fraction(v, det) for v in row] for row in y]


def test_entries_stay_minors_not_powers():
    """The intermediates are minors (Bareiss), so the solution of a long
    tridiagonal system has numerators of the size of det, not exponentially more."""
    size = 200
    rows = [(max(0, r - 1), ([1, 4, 1] if 0 < r < size - 1 else [4, 1] if r == 0 else [1, 4]))
            for r in range(size)]
    det, y = solve_banded_integral(rows, [[1]] * size)
    assert max(abs(v[0]).bit_length() for v in y) <= det.bit_length()
    x = [Fraction(v[0], det) for v in y]
    for r, (lo, values) in enumerate(rows):
        assert sum(c * x[lo + k] for k, c in enumerate(values)) == 1


def test_integral_rows_scale_each_equation():
    band = [(0, [Fraction(1, 6), Fraction(2, 3)]), (0, [Fraction(1, 4), Fraction(3, 5)])]
    rhs = [[Fraction(1, 9)], [Fraction(7, 2)]]
    rows, right = integral_rows(band, rhs)
    assert rows == [(0, [3, 12]), (0, [5, 12])] and right == [[2], [70]]


# -- the sweep (kernel.banded_sweep) --------------------------------------------------


def _sweep_checks(rows, rhs):
    size = len(rows)
    a, b = dense(rows, size), sympy.Matrix(rhs)
    if a.det() == 0:
        with pytest.raises(SingularSystemError, match=r"^(row|column) \d+ of the matrix is zero$|"
                                                      r"^the matrix is singular \(its determinant is zero\)$"):
            solve_banded_sweep(rows, rhs)
        return
    d, y = solve_banded_sweep(rows, rhs)
    x = a.LUsolve(b)
    assert sympy.Matrix(y) / d == x
    # d is the least common denominator of the solution
    assert d == math.lcm(*(int(v.q) for v in x)) and math.gcd(d, *(v for row in y for v in row)) == 1


@settings(max_examples=400, deadline=None)
@given(banded_systems())
def test_sweep_equals_sympy_dense_solve(system):
    """Any nonsingular banded system, also those whose leading minors vanish
    (elimination without pivoting stops there; the sweep does not)."""
    _sweep_checks(*system)


@st.composite
def spline_like_systems(draw):
    """Clamped-spline shapes: first row (1, 0, …), then rows of width p+1 whose
    first column advances by 0 or 1, the last row (…, 0, 1); entries may vanish
    inside a row (a parameter at a knot), which moves the pivot of the sweep."""
    p = draw(st.integers(1, 4))
    size = draw(st.integers(p + 2, 14))
    rows = [(0, [draw(st.integers(1, 9))] + [0] * p)]
    lo = 0
    for r in range(1, size - 1):
        lo = min(draw(st.integers(lo, lo + 1)), size - p - 1, r)
        rows.append((lo, draw(st.lists(st.integers(0, 40), min_size=p + 1, max_size=p + 1))))
    rows.append((size - p - 1, [0] * p + [draw(st.integers(1, 9))]))
    rhs = draw(st.lists(st.lists(st.integers(-10**6, 10**6), min_size=2, max_size=2), min_size=size, max_size=size))
    return rows, rhs


@settings(max_examples=300, deadline=None)
@given(spline_like_systems())
def test_sweep_on_spline_shapes(system):
    _sweep_checks(*system)


def test_sweep_agrees_with_bareiss_on_a_long_system_and_keeps_numbers_small():
    """A long tridiagonal system: the same least-terms solution as Bareiss's,
    and the numerators no longer than the denominator's size allows."""
    size = 300
    rows = [(max(0, r - 1), ([1, 4, 1] if 0 < r < size - 1 else [4, 1] if r == 0 else [1, 4]))
            for r in range(size)]
    rhs = [[r % 7 - 3, 1] for r in range(size)]
    d, y = solve_banded_sweep(rows, rhs)
    assert (d, y) == without_content(*solve_banded_integral(rows, rhs))
    assert max(abs(v).bit_length() for row in y for v in row) <= d.bit_length() + 4


def test_sweep_refuses_zero_rows_and_columns():
    with pytest.raises(SingularSystemError, match="row 1"):
        solve_banded_sweep([(0, [1, 2]), (0, [0, 0])], [[1], [1]])
    with pytest.raises(SingularSystemError, match="column 1"):
        solve_banded_sweep([(0, [1, 0]), (0, [2, 0])], [[1], [1]])
    with pytest.raises(ValueError, match="band's shape"):
        solve_banded_sweep([(0, [1, 1, 1]), (0, [1, 2]), (0, [1, 3, 7])], [[1], [2], [4]])


# -- RootSum ----------------------------------------------------------------------

coefficients = st.builds(Fraction, st.integers(-10**6, 10**6), st.integers(1, 10**4))
RADICANDS = [Fraction(1), Fraction(2), Fraction(3), Fraction(5, 7), Fraction(32), Fraction(48)]


def combination(space, pairs):
    total = space.zero()
    for r, c in pairs:
        total = total + space.root(r) * c
    return total


def expected_terms(space, pairs):
    """The coefficient of each class, summed with Fractions."""
    terms = {}
    for r, c in pairs:
        k, t = space.classify(r)
        terms[k] = terms.get(k, 0) + c * t
    return {k: c for k, c in terms.items() if c}


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(RADICANDS), coefficients), max_size=8), st.randoms())
def test_root_sum_is_canonical(pairs, random):
    space = RootBasis()
    space.classify(Fraction(1))
    value = combination(space, pairs)
    shuffled = list(pairs)
    random.shuffle(shuffled)
    assert combination(space, shuffled) == value  # structural equality of canonical forms
    assert value.terms == expected_terms(space, pairs)
    assert value.denominator > 0
    assert math.gcd(value.denominator, *value.numerators.values()) == 1
    assert value.denominator == math.lcm(*(c.denominator for c in value.terms.values()))
    assert RootSum(space, value.terms) == value
    assert (value - value).is_zero() and (value - value).denominator == 1


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(RADICANDS), coefficients), min_size=1, max_size=6),
       coefficients.filter(bool))
def test_ratio_to(pairs, q):
    space = RootBasis()
    value = combination(space, pairs)
    if value.is_zero():
        return
    assert (value * q).ratio_to(value) == q
    assert (value / q).ratio_to(value) == 1 / q
    other = value + space.root(Fraction(11))
    assert other.ratio_to(value) is None


def test_over_reduces_by_the_content():
    space = RootBasis()
    space.classify(Fraction(1))
    k, _ = space.classify(Fraction(2))
    value = RootSum.over(space, {0: 6, k: -10}, -4)
    assert (value.numerators, value.denominator) == ({0: -3, k: 5}, 2)
    assert value.terms == {0: Fraction(-3, 2), k: Fraction(5, 2)}
    assert RootSum.over(space, {0: 0}, 7) == space.zero()


def test_shape_preconditions_are_checked():
    """A last column that moves left would let elimination write outside the
    stored band; the solver refuses such input instead of answering wrongly."""
    with pytest.raises(ValueError, match="band's shape"):
        solve_banded_integral([(0, [1, 1, 1]), (0, [1, 2]), (0, [1, 3, 7])], [[1], [2], [4]])
