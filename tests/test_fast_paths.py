"""The fast paths give the same numbers as the generic construction.

- fully rational curves (unit or rational weights) run in ground-type
  rationals with common denominators (symnurbs.construction.exact_solve);
- curves on rational H and U with irrational weights defer their exact values
  and certify decimals from interval solves (Real.deferred).
"""

from fractions import Fraction
from typing import Callable

import pytest
import sympy
from hypothesis import given, settings, strategies as st

import symnurbs
from symnurbs.kernel.interval import Interval
from symnurbs.kernel.domain import RootSums
from symnurbs.kernel.radicals import RootBasis
from symnurbs.construction.collocation import Row, construct, solve_and_combine
from symnurbs.kernel.real import Real

from observe import record, replace
from strategies import curves_data


def build(points, degree, knots, weights):
    try:
        return symnurbs.interpolate(points, degree, knots=knots, weights=weights)
    except symnurbs.SymnurbsError:
        return None


def rows_by_search(hs, us, degree):
    """Where each h_r falls, by a linear search over the knots (not the package's
    bisection): its nonempty span j (u_j <= h_r < u_{j+1}, the last one closed),
    how many of u_j, u_{j-1}, ... (at most ``degree``) equal h_r, and h_r = u_m."""
    spans = [j for j in range(len(us) - 1) if us[j] < us[j + 1]]
    rows = []
    for h in hs:
        if h >= us[-1]:
            rows.append(Row(spans[-1], 0, at_end=True))
            continue
        j = max(j for j in spans if us[j] <= h)
        mu = 0
        while mu < degree and us[j - mu] == h:
            mu += 1
        rows.append(Row(j, mu))
    return spans, rows


def generic(curve):
    """The construction by the generic routine, over RootSums (the reference),
    from the curve's public H, U, w and points only."""
    hq = [v.fraction for v in curve.parameter_values]
    uq = [v.fraction for v in curve.knot_values]
    assert None not in hq and None not in uq  # a rational path
    radicands = [Fraction(str(w**4)) for w in curve.weights]
    points = [tuple(Fraction(str(c)) for c in q) for q in curve.points]
    spans, rows = rows_by_search(hq, uq, curve.degree)
    space = RootBasis()
    ws = [space.root(r) for r in radicands]
    return construct(hq, uq, ws, points, curve.degree, rows, spans, RootSums(space))


def exact(values):
    return [v.to_sympy() for v in values]


def public(values):
    return [v.exact for v in values]


def same(ours, reference):
    """Exact equality of SymPy values: equal, or a difference that expands to 0."""
    return len(ours) == len(reference) and all(
        a == b or sympy.expand(a - b) == 0 for a, b in zip(ours, reference))


def assert_same_construction(curve):
    """The curve's public exact values -- w_i·P_i, each span's numerator and
    denominator coefficients, and R(H) -- equal the generic construction's."""
    reference = generic(curve)
    for row, ref_row in zip(curve.homogeneous_control_points, reference.homogeneous, strict=True):
        assert same(public(row), exact(ref_row))
    for piece, (ref_nums, ref_den) in zip(curve.coordinates(), reference.pieces, strict=True):
        assert same(public(piece.denominator), exact(ref_den))
        for num, ref_num in zip(piece.numerators, ref_nums, strict=True):
            assert same(public(num), exact(ref_num))
    radicands = [Fraction(str(w**4)) for w in curve.weights]
    space = RootBasis()
    ws = [space.root(r) for r in radicands]
    for r, (lo, values) in enumerate(reference.band):  # R_{c,p}(h_r) = N_{c,p}(h_r)·w_c / W(h_r)
        row = curve.rational_matrix[r]
        for c in range(len(row)):
            if lo <= c < lo + len(values) and values[c - lo]:
                expected = (ws[c] * values[c - lo]).to_sympy() / reference.denominators_at_h[r].to_sympy()
                assert row[c].exact == expected or sympy.radsimp(row[c].exact - expected) == 0, (r, c)
            else:
                assert row[c].is_zero() is True, (r, c)


@settings(max_examples=25, deadline=None)
@given(curves_data(max_degree=4), st.sampled_from(["uniform", "average"]), st.integers(0, 1))
def test_rational_construction_equals_the_generic_one(data, knots, explicit):
    points, degree = data
    weights = [1 + (i % 3) for i in range(len(points))] if explicit else "unit"
    curve = build(points, degree, knots, weights)
    if curve is None:
        return
    assert_same_construction(curve)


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


def _watch_constructions(monkeypatch) -> Callable[[], list[int]]:
    """From now on, the working precision of every interval construction (that of
    the weights' enclosures handed to the banded solve), as a function to ask."""
    calls = record(monkeypatch, solve_and_combine)  # (band, at_h, rhs, polys, ws, degree, spans)
    return lambda: [args[4][0].prec for args, _ in calls]


def test_measured_guard_chooses_one_working_precision(monkeypatch):
    """On a long curve the verified interval solve loses tens of bits; the guard
    adds them to the first precision tried, so 15 certified digits come from one
    construction.  Without a first guess the first construction measures the
    loss and is redone once at the precision it asks for; the digits are the
    same, and later precisions start from the measured guard."""
    from symnurbs.construction.values import first_guess
    from symnurbs.kernel import verified_float

    # the interval path's guard is measured here, not the float path that certifies first
    monkeypatch.setattr(verified_float, "MIN_ROWS", 10**9)
    points = [(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(300)]
    sample = [(i, d) for i in (0, 1, 150, 298, 299) for d in (0, 1)]

    def run(guess):
        with monkeypatch.context() as patch:
            if guess is not None:
                replace(patch, first_guess, lambda size: guess)
            curve = symnurbs.interpolate(points, 3)
            runs = _watch_constructions(patch)
            digits = [curve.control_points[i][d].decimal(15) for i, d in sample]
            curve.control_points[1][0].enclosure(400)  # a later precision: 400 + the measured guard
            return digits, runs()

    digits, runs = run(None)
    assert len(runs) == 2  # one construction for the 15 digits, one for the 400 bits
    assert runs[1] - 400 < first_guess(300)  # measured: the first guess was generous
    unguessed_digits, unguessed_runs = run(0)
    assert unguessed_digits == digits
    assert len(unguessed_runs) == 3 and unguessed_runs[1] > unguessed_runs[0] == 89
    guard = unguessed_runs[1] - 89
    assert guard > 20
    assert unguessed_runs[2] == 400 + guard


def test_measured_guard_ignores_exact_zeros(monkeypatch):
    """Symmetric data: the middle control point has x = 0 exactly, an enclosure
    containing zero at every precision; the measured loss must not take it for
    a loss of all precision, and the value is decided exactly."""
    points = [(i - 10, (i - 10) ** 2) for i in range(21)]
    curve = symnurbs.interpolate(points, 3)
    assert curve.control_points[10][0] == 0
    assert [c.decimal(15) for row in curve.control_points for c in row]
    runs = _watch_constructions(monkeypatch)
    curve.control_points[9][0].enclosure(400)
    assert len(runs()) == 1 and runs()[0] - 400 < 30  # the measured loss: a few bits, not the zero's "all"
