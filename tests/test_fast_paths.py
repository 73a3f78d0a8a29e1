"""The fast paths give the same numbers as the generic construction.

- fully rational curves (unit or rational weights) run in ground-type
  rationals with common denominators (symnurbs.construction.exact_solve);
- curves on rational H and U with irrational weights defer their exact values
  and certify decimals from interval solves (Real.deferred).
"""

from fractions import Fraction

import pytest
from hypothesis import given, settings, strategies as st

import symnurbs
from symnurbs.kernel.interval import Interval
from symnurbs.kernel.domain import RootSums
from symnurbs.kernel.radicals import RootBasis
from symnurbs.construction.collocation import construct
from symnurbs.kernel.real import Real

from strategies import curves_data


def build(points, degree, knots, weights):
    try:
        return symnurbs.interpolate(points, degree, knots=knots, weights=weights)
    except symnurbs.SymnurbsError:
        return None


def generic(curve):
    """The construction by the generic routine, over RootSums (the reference)."""
    d = curve._data
    hq = [Fraction(int(v.p), int(v.q)) for v in curve.parameters]
    uq = [Fraction(int(v.p), int(v.q)) for v in curve.knots]
    space = RootBasis()
    ws = [space.root(r) for r in d.radicands]
    return construct(hq, uq, ws, d.points, curve.degree, d.rows, d.spans, RootSums(space))


def exact(values):
    return [v.to_sympy() for v in values]


@settings(max_examples=25, deadline=None)
@given(curves_data(max_degree=4), st.sampled_from(["uniform", "average"]), st.integers(0, 1))
def test_rational_construction_equals_the_generic_one(data, knots, explicit):
    points, degree = data
    weights = [1 + (i % 3) for i in range(len(points))] if explicit else "unit"
    curve = build(points, degree, knots, weights)
    if curve is None:
        return
    ours, reference = curve._data.c, generic(curve)
    assert [exact(row) for row in ours.homogeneous] == [exact(row) for row in reference.homogeneous]
    for (nums, den), (ref_nums, ref_den) in zip(ours.pieces, reference.pieces):
        assert exact(den) == exact(ref_den)
        assert [exact(n) for n in nums] == [exact(n) for n in ref_nums]


def assert_same_construction(curve):
    ours, reference = curve._data.c, generic(curve)
    assert [exact(row) for row in ours.homogeneous] == [exact(row) for row in reference.homogeneous]
    assert exact(ours.denominators_at_h) == exact(reference.denominators_at_h)
    for (nums, den), (ref_nums, ref_den) in zip(ours.pieces, reference.pieces):
        assert exact(den) == exact(ref_den)
        assert [exact(n) for n in nums] == [exact(n) for n in ref_nums]


@settings(max_examples=20, deadline=None)
@given(curves_data(max_degree=4), st.sampled_from(["uniform", "average"]))
def test_root_sum_construction_equals_the_generic_one(data, knots):
    """Centroid weights: the exact form of deferred values, solved per weight class."""
    points, degree = data
    curve = build(points, degree, knots, "centroid")
    if curve is not None:
        assert_same_construction(curve)


def test_root_sum_construction_with_shared_and_rational_classes():
    """T = (0, 0): four weights are 2 (rational), two share the class of 2^(1/4)."""
    curve = symnurbs.interpolate([(-4, 0), (-1, -1), (0, -4), (4, 0), (1, 1), (0, 4)], 3)
    assert [w**4 for w in curve.weights] == [16, 2, 16, 16, 2, 16]
    assert_same_construction(curve)


def test_deferred_decimals_agree_with_the_exact_values():
    points = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1), (7, 3), (9, 2)]
    curve = symnurbs.interpolate(points, 3)  # centroid weights: deferred values
    fresh = symnurbs.interpolate(points, 3)
    values = [c for p in curve.control_points for c in p]
    values += [c for piece in curve.coordinates() for num in piece.numerators for c in num]
    again = [c for p in fresh.control_points for c in p]
    again += [c for piece in fresh.coordinates() for num in piece.numerators for c in num]
    decimals = [v.decimal(30) for v in values]  # from enclosures only
    for value, text in zip(again, decimals):
        materialized = Real.from_expr(value.exact)  # the exact form, enclosed on its own
        assert materialized.decimal(30) == text


def test_deferred_zero_and_tie_fall_back_to_the_exact_value():
    """Enclosures never certify an exact zero or a rounding tie; the deferred
    value then decides from its exact form."""

    def around(x):
        """[x - 2^-prec, x + 2^-prec] (rounded outward): x inside, never a point."""

        def enclose(prec):
            eps = Fraction(1, 2**prec)
            lo, hi = Interval.enclose(x - eps, prec), Interval.enclose(x + eps, prec)
            return Interval((lo._mpi[0], hi._mpi[1]), prec)

        return enclose

    zero = Real.deferred(lambda: Real.rational(0), around(Fraction(0)))
    assert zero.decimal(10) == "0"
    tie = Real.deferred(lambda: Real.rational(Fraction(1, 8)), around(Fraction(1, 8)))
    assert tie.decimal(2) == "0.12"  # ties to even
    assert tie.is_rational and tie.fraction == Fraction(1, 8)


def test_deferred_decimal_raises_the_precision_instead_of_building():
    """A deferred value whose enclosures need many precisions (here 2^-(prec/8)
    wide around 1/3) gets its decimal from them; the exact form, the whole
    curve's on a deferred curve, is never built for precision."""

    def loose(prec):
        eps = Fraction(1, 2 ** (prec // 8))
        lo, hi = Interval.enclose(Fraction(1, 3) - eps, prec), Interval.enclose(Fraction(1, 3) + eps, prec)
        return Interval((lo.mpi[0], hi.mpi[1]), prec)

    def never():
        raise AssertionError("the exact form was built")

    value = Real.deferred(never, loose)
    assert value.decimal(15) == "0.333333333333333"
    assert value.decimal_places(20) == "0.33333333333333333333"


def test_deferred_values_compare_exactly():
    points = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)]
    curve = symnurbs.interpolate(points, 3)
    for h, q in zip(curve.parameters, points):
        assert list(curve(h)) == [Fraction(x) for x in q]


@pytest.mark.parametrize("weights", ["unit", "centroid"])
def test_fast_paths_keep_the_thesis_numbers(weights):
    """Control points of the thesis curve against the generic construction."""
    curve = symnurbs.interpolate(symnurbs.thesis.POINTS, 3, weights=weights)
    reference = generic(curve)
    for i, row in enumerate(reference.homogeneous):
        for d, value in enumerate(row):
            assert curve.homogeneous_control_points[i][d].exact == value.to_sympy()


def test_measured_guard_chooses_one_working_precision():
    """On a long curve the verified interval solve loses tens of bits; the guard
    adds them to the first precision tried, so 15 certified digits come from one
    construction.  Without a first guess the first construction measures the
    loss and is redone once at the precision it asks for; the digits are the
    same, and later precisions start from the measured guard."""
    from symnurbs.construction.values import first_guess

    points = [(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(300)]
    sample = [(i, d) for i in (0, 1, 150, 298, 299) for d in (0, 1)]

    def run(first_guess):
        curve = symnurbs.interpolate(points, 3)
        certified = curve._data._certified
        if first_guess is not None:
            certified._guard_fn = lambda: first_guess
        precisions = []
        compute = certified._compute
        certified._compute = lambda prec: precisions.append(prec) or compute(prec)
        return [curve.control_points[i][d].decimal(15) for i, d in sample], certified, precisions

    digits, guessed, runs = run(None)
    assert len(runs) == 1 and len(guessed._cache) == 1
    unguessed_digits, unguessed, unguessed_runs = run(0)
    assert unguessed_digits == digits
    assert len(unguessed_runs) == 2 and unguessed_runs[1] > unguessed_runs[0] == 89
    assert unguessed._guard == unguessed_runs[1] - 89 > 20
    assert guessed._guard < first_guess(300)  # measured: the first guess was generous
    unguessed.at(178)
    assert unguessed_runs[2] == 178 + unguessed._guard


def test_measured_guard_ignores_exact_zeros():
    """Symmetric data: the middle control point has x = 0 exactly, an enclosure
    containing zero at every precision; the measured loss must not take it for
    a loss of all precision, and the value is decided exactly."""
    points = [(i - 10, (i - 10) ** 2) for i in range(21)]
    curve = symnurbs.interpolate(points, 3)
    assert curve.control_points[10][0] == 0
    assert [c.decimal(15) for row in curve.control_points for c in row]
    assert curve._data._certified._guard < 30  # the measured loss: a few bits, not the zero's "all"
