"""Adversarial review of the exact decisions of derived values: the values fixed by
the construction (construction/decide.py: C(0) = Q_0 and the reversal symmetry of
construction/symmetry.py) and the per-value exact zero test
(construction/exact_decision.py), against the independent mpmath reference
(tests/reference.py), which knows nothing of symmetry or exact arithmetic.

A value symnurbs declares zero must be below 1e-45 relative in the reference
(computed at 60 digits); a value it declares rational must equal the reference
value to that accuracy; a value the construction fixes (known with no construction run) likewise.
Derivatives come from the reference's span polynomials, differentiated in mpmath
(one-sided from the right, as ``Curve.derivative`` is at an interior knot)."""

from __future__ import annotations

import itertools
from fractions import Fraction as F

import mpmath
import pytest
import reference
import sympy
from hypothesis import event, given, settings
from hypothesis import strategies as st

from observe import fixed_by_construction, forbid_exact_decisions, public_values, same_refusal
from symnurbs import interpolate
from symnurbs.construction.exact_decision import is_zero_exactly
from symnurbs.construction.points import as_points
from symnurbs.construction.symmetry import find_reversal
from symnurbs.errors import SymnurbsError
from symnurbs.kernel.undecided import UndecidedZero
from whole_curve import exact_inputs, whole_curve_zeros

DPS = 60
TINY = mpmath.mpf(10) ** -45
HALF = sympy.Rational(1, 2)

# -- symmetric data: involutive rational isometries M(q) = A·q + t -------------------

REFLECT_X = (((-1, 0), (0, 1)), (0, 0))  # fixed: x = 0
POINT = (((-1, 0), (0, -1)), (0, 0))  # fixed: the origin
TILTED = (((F(3, 5), F(4, 5)), (F(4, 5), F(-3, 5))), (0, 0))  # across y = x/2, fixed (2k, k)
PLANE_3D = (((-1, 0, 0), (0, 1, 0), (0, 0, 1)), (0, 0, 0))  # across x = 0
AXIS_3D = (((-1, 0, 0), (0, -1, 0), (0, 0, 1)), (0, 0, 0))  # half-turn about the z axis
POINT_3D = (((-1, 0, 0), (0, -1, 0), (0, 0, -1)), (0, 0, 0))  # fixed: the origin


def _apply(M, q):
    A, t = M
    return tuple(sum(F(A[r][c]) * q[c] for c in range(len(q))) + t[r] for r in range(len(q)))


def mirrored(half, M, middle=None):
    """half + [middle] + M(half) reversed: Q_{n-i} = M(Q_i)."""
    assert middle is None or _apply(M, middle) == tuple(map(F, middle))
    return [tuple(map(F, q)) for q in half] + ([tuple(map(F, middle))] if middle else []) + \
        [_apply(M, tuple(map(F, q))) for q in reversed(half)]


# (name, points), each mapped onto itself reversed by an isometry
SYMMETRIC = {
    # the fewest points: 2 (degree 1), 3 (degree 2), 4 (degree 3), 5 (degree 4)
    "two": mirrored([(-3, 1)], REFLECT_X),
    "three": mirrored([(-3, 1)], REFLECT_X, (0, 4)),
    "four": mirrored([(-4, 0), (-1, 3)], REFLECT_X),
    "five": mirrored([(-4, 0), (-3, 2)], REFLECT_X, (0, 5)),
    "six-point": mirrored([(-5, 1), (-3, 4), (-1, 2)], POINT),
    "seven-point": mirrored([(-5, 1), (-3, 4), (-1, 2)], POINT, (0, 0)),
    "tilted-even": mirrored([(0, 5), (3, 6), (5, 7)], TILTED),
    "tilted-odd": mirrored([(0, 5), (3, 6), (5, 7)], TILTED, (4, 2)),
    "plane-3d": mirrored([(-4, 0, 1), (-2, 3, 2), (-1, 1, 5)], PLANE_3D, (0, 2, 2)),
    "axis-3d": mirrored([(-4, 1, 0), (-2, 3, 2), (-1, 1, 5)], AXIS_3D),
    # collinear: rank-deficient differences, A completed by the identity
    "collinear": mirrored([(-6, -3), (-4, -2), (-1, -F(1, 2))], POINT),
    "collinear-odd-3d": mirrored([(-6, -3, 3), (-3, -F(3, 2), F(3, 2))], POINT_3D, (0, 0, 0)),
    # a repeated point (zero chord: uniform parameters only)
    "repeated": mirrored([(-4, 0), (-2, 3), (-2, 3)], REFLECT_X),
}

METHODS = [(h, u, w) for h in ("uniform", "chord", "centripetal") for u in ("uniform", "average", "centroid")
           for w in ("centroid", "unit")]


def _reference(points, p, h, u, w):
    return reference.reference_curve(points, p, h, u, w, dps=DPS)


def ref_derivative(ref, x, order):
    """C^(order)(x) from the reference's span polynomials, from the right (the left
    at x = 1): the Taylor coefficients of num/den by power-series division."""
    with mpmath.workdps(DPS + 20):
        x = mpmath.mpf(x)
        entries = ref["coordinates"]
        chosen = next(e for k, e in enumerate(entries)
                      if e["span"][0] <= x < e["span"][1] or (k == len(entries) - 1 and x == e["span"][1]))

        def shifted(poly):  # coefficients of poly(x + t) in powers of t
            out = [mpmath.mpf(0)] * len(poly)
            for k, c in enumerate(poly):
                for j in range(k + 1):
                    out[j] += c * mpmath.binomial(k, j) * x ** (k - j)
            return out + [mpmath.mpf(0)] * (order + 1)

        den = shifted(chosen["denominator"])
        values = []
        for num in chosen["numerators"]:
            a = shifted(num)
            q = []
            for k in range(order + 1):  # (num/den) series: q_k = (a_k - Σ_{j<k} q_j den_{k-j}) / den_0
                q.append((a[k] - sum(q[j] * den[k - j] for j in range(k))) / den[0])
            values.append(q[order] * mpmath.factorial(order))
        return values


def _reference_values(curve, ref):
    """{where: (reference value, scale)} for every value the construction may fix."""
    out = {}
    D = curve.dimension
    cp_scale = max(abs(x) for P in ref["control_points"] for x in P) + 1
    for i, P in enumerate(ref["control_points"]):
        for d in range(D):
            out[("control point", i, d)] = (P[d], cp_scale)
            with mpmath.workdps(DPS):  # the product at the reference's precision, not at 15 digits
                out[("homogeneous", i, d)] = (P[d] * ref["weights"][i], cp_scale * ref["weights"][i])
    for s, R in enumerate(ref["coordinates"]):
        den_scale = max(abs(x) for x in R["denominator"])
        for e, x in enumerate(R["denominator"]):
            out[("denominator", s, None, e)] = (x, den_scale)
        for d, num in enumerate(R["numerators"]):
            scale = max(abs(x) for x in num) + den_scale * cp_scale
            for e, x in enumerate(num):
                out[("numerator", s, d, e)] = (x, scale)
    return out


def _close(value, expected, scale):
    """A value fixed exactly (a Real with an exact form) against the reference."""
    with mpmath.workdps(DPS + 10):
        if value.is_zero() is True:
            return abs(expected) <= TINY * scale
        if value.is_rational:
            return abs(mpmath.mpf(value.fraction.numerator) / value.fraction.denominator - expected) <= TINY * scale
        if value.exact is None:  # tied by an affine relation to a certified value: its 40 digits
            return abs(mpmath.mpf(value.decimal(40)) - expected) <= mpmath.mpf(10) ** -38 * scale
        got = mpmath.mpf(sympy.N(value.exact, DPS + 5))
        return abs(got - expected) <= TINY * scale


def _check_forced(curve, ref):
    """Every value the construction fixes (known with no construction run:
    :func:`observe.fixed_by_construction`) agrees with the reference; returns how
    many there are, the clamped ends P_0 = Q_0, P_n = Q_n aside."""
    values = public_values(curve)
    ends = (0, len(curve.points) - 1)
    values = {where: v for where, v in values.items()
              if not (where[0] in ("control point", "homogeneous") and where[1] in ends)}
    vals = _reference_values(curve, ref)
    fixed = fixed_by_construction(values)
    for where in fixed:
        expected, scale = vals[where]
        assert _close(values[where], expected, scale), (where, values[where].exact, expected)
    if all(u.is_rational for u in curve.knot_values):
        # Σ N_i(u)·w_i depends on U and w only: on rational knots every denominator is exact
        # (RootSums), computed, not fixed; only den_0(0) = w_0 counts (C(0) = Q_0)
        fixed = {where for where in fixed if where[0] != "denominator" or where[1:] == (0, None, 0)}
    return len(fixed)


def _fully_rational(curve) -> bool:
    """Rational H, U and w: every value is an exact rational, fixed or not."""
    return curve.is_exact and all(w.is_Rational for w in curve.weights)


def _check_public(curve, ref, undecided: list | None = None):
    """Every public value (control points, span coefficients) declared zero or
    rational agrees with the reference, and every other value's 15 digits do.
    With a list ``undecided``, a zero out of reach of the exact decisions (the
    documented outcome past their budget, docs/zeros.md) is allowed where the
    reference's value is 0 within the proven bound, and its place is appended;
    without it every value must be decided."""
    vals = _reference_values(curve, ref)
    checked = []
    for i, (P, WP) in enumerate(zip(curve.control_points, curve.homogeneous_control_points)):
        checked += [(v, ("control point", i, d)) for d, v in enumerate(P)]
        checked += [(v, ("homogeneous", i, d)) for d, v in enumerate(WP)]
    for s, piece in enumerate(curve.coordinates()):
        checked += [(v, ("denominator", s, None, e)) for e, v in enumerate(piece.denominator)]
        checked += [(v, ("numerator", s, d, e)) for d, num in enumerate(piece.numerators) for e, v in enumerate(num)]
    for value, where in checked:
        expected, scale = vals[where]
        with mpmath.workdps(DPS + 10):
            if value.is_zero() is True:
                assert abs(expected) <= TINY * scale, (where, "declared zero", expected)
                assert value.decimal(15) == "0" and value.exact == 0
            elif value.is_rational:
                assert _close(value, expected, scale), (where, value.fraction, expected)
            else:
                try:
                    text = value.decimal(15)
                except UndecidedZero as error:
                    if undecided is None:
                        raise
                    assert abs(expected) <= TINY * scale and abs(expected) <= mpmath.mpf(error.bound.numerator) / \
                        error.bound.denominator, (where, "flagged as a zero out of reach", expected)
                    undecided.append(where)
                    continue
                assert abs(mpmath.mpf(text) - expected) <= abs(expected) * mpmath.mpf(10) ** -14, (where, text, expected)


def _cases():
    out = []
    for name, pts in sorted(SYMMETRIC.items()):
        for p in range(1, min(4, len(pts) - 1) + 1):
            for h, u, w in METHODS:
                if name == "repeated" and h != "uniform":
                    continue  # zero chord: a data error for chord and centripetal
                out.append((name, p, h, u, w))
    return out


CASES = _cases()
# the grid is large: a deterministic sample of it, every name and degree represented
SAMPLE = [c for k, c in enumerate(CASES) if k % 7 == 0 or (c[2], c[3], c[4]) == ("chord", "centroid", "centroid")]


def _build(points, p, h, u, w):
    try:
        ref = _reference(points, p, h, u, w)
    except ValueError as error:  # the reference refuses: so must symnurbs, for the same reason
        kind, message = same_refusal(error)
        with pytest.raises(kind, match=message):
            interpolate(points, p, h, u, w)
        return None, None
    return interpolate(points, p, h, u, w), ref


@pytest.mark.parametrize("name", sorted(SYMMETRIC))
def test_reversal_is_found(name):
    qs = as_points(SYMMETRIC[name])
    r = find_reversal(qs, 1)
    assert r is not None
    n = len(qs) - 1
    for i in range(n + 1):
        assert tuple(sum(r.A[x][y] * qs[i][y] for y in range(len(qs[0]))) + r.t[x]
                     for x in range(len(qs[0]))) == qs[n - i]


@pytest.mark.parametrize("name, p, h, u, w", SAMPLE)
def test_forced_and_decided_values_agree_with_reference(name, p, h, u, w):
    curve, ref = _build(SYMMETRIC[name], p, h, u, w)
    if curve is None:
        return
    _check_forced(curve, ref)
    _check_public(curve, ref)


def test_the_sample_forces_values():
    """The grid is not vacuous: the symmetric cases do fix values beyond C(0)."""
    curve, ref = _build(SYMMETRIC["five"], 2, "chord", "centroid", "centroid")
    assert _check_forced(curve, ref) > curve.dimension + 1


# -- explicit parameters, knots and weights: mirrored or not ------------------------

EXPLICIT = [
    # (parameters, knots, weights, mirrored?) for the 5 points of "five", degree 2
    ([0, F(1, 5), F(1, 2), F(4, 5), 1], "average", "centroid", True),
    ([0, F(1, 5), F(1, 2), F(3, 4), 1], "average", "centroid", False),
    ([0, F(1, 5), F(1, 2), F(3, 4), 1], "uniform", "centroid", False),
    ("chord", [0, 0, 0, F(1, 3), F(2, 3), 1, 1, 1], "centroid", True),
    ("chord", [0, 0, 0, F(1, 3), F(3, 4), 1, 1, 1], "centroid", False),
    ("centripetal", "centroid", [1, 2, 3, 2, 1], True),
    ("centripetal", "centroid", [1, 2, 3, 3, 1], False),
    ("uniform", "uniform", [2, F(1, 2), 3, F(1, 2), 2], True),
    ([0, F(1, 5), F(1, 2), F(4, 5), 1], [0, 0, 0, F(2, 5), F(3, 5), 1, 1, 1], [1, 2, 3, 2, 1], True),
    ([0, F(1, 5), F(1, 2), F(4, 5), 1], [0, 0, 0, F(2, 5), F(3, 5), 1, 1, 1], [1, 2, 3, 2, 2], False),
]


@pytest.mark.parametrize("h, u, w, is_mirrored", EXPLICIT)
def test_explicit_vectors(h, u, w, is_mirrored):
    points = SYMMETRIC["five"]
    curve, ref = _build(points, 2, h, u, w)
    assert curve is not None
    forced = _check_forced(curve, ref)
    if not _fully_rational(curve):  # (there every value is exact: fixed or computed, the same)
        if is_mirrored:
            assert forced > curve.dimension + 1  # the reversal fixes values beyond C(0) = Q_0
        else:
            assert forced <= curve.dimension + 1  # only C(0) = Q_0
    _check_public(curve, ref)


@pytest.mark.parametrize("u", [[0, 0, 0, F(2, 5), F(2, 5), 1, 1, 1], [0, 0, 0, F(1, 3), F(1, 3), 1, 1, 1],
                               [0, 0, 0, 0, F(1, 2), 1, 1, 1, 1]])
def test_first_span_constants_with_explicit_knots(u):
    """C(0) = Q_0 on explicit knots (a double knot, a knot at 1/2): num_0(0) =
    w_0·Q_0 and den_0(0) = w_0, on asymmetric data and an irrational path."""
    points = [(2, 1), (3, 5), (6, 4), (7, 7), (9, 2)]
    p = len(u) - len(points) - 1
    curve, ref = _build(points, p, "chord", u, "centroid")
    assert curve is not None
    assert _check_forced(curve, ref) == curve.dimension + 1
    first = curve.coordinates()[0]
    w0 = ref["weights"][0]
    with mpmath.workdps(DPS):
        assert abs(mpmath.mpf(sympy.N(first.denominator[0].exact, DPS)) - w0) < TINY
        for d in range(2):
            assert abs(mpmath.mpf(sympy.N(first.numerators[d][0].exact, DPS)) - w0 * points[0][d]) < TINY


def test_a_non_isometric_involution_forces_nothing():
    """Q_{n-i} = A·Q_i with A = [[1, 0], [1, -1]] (an affine involution that is no
    isometry): no reversal, and the middle span's coefficients are not all zero
    where an isometry would force them."""
    points = [(0, 0), (1, 0), (1, 3), (0, 2)]
    assert find_reversal(as_points(points), 2) is None
    curve, ref = _build(points, 2, "centripetal", "centroid", "centroid")
    assert _check_forced(curve, ref) == curve.dimension + 1  # C(0) = Q_0 only: no reversal
    _check_public(curve, ref)


# -- derivatives at u = 1/2 -----------------------------------------------------------

def _derivative_cases():
    """(name, p, h, u) where u = 1/2 is NOT a knot, or a knot of C^(k) continuity."""
    return [("four", 3, "chord", "uniform"), ("six-point", 3, "centripetal", "average"),
            ("tilted-even", 2, "chord", "centroid"), ("plane-3d", 2, "chord", "centroid"),
            ("five", 2, "chord", "average")]


def _check_derivatives(curve, ref, orders):
    for k in orders:
        got = curve.derivative(HALF, k)
        expected = ref_derivative(ref, mpmath.mpf(1) / 2, k)
        scale = max(abs(x) for x in expected) + 1
        for d, (v, e) in enumerate(zip(got, expected)):
            with mpmath.workdps(DPS + 10):
                if v.is_zero() is True:
                    assert abs(e) <= mpmath.mpf(10) ** -40 * scale, (k, d, "declared zero", e)
                else:
                    text = v.decimal(15)
                    assert abs(mpmath.mpf(text) - e) <= abs(e) * mpmath.mpf(10) ** -13, (k, d, text, e)


@pytest.mark.parametrize("name, p, h, u", _derivative_cases())
def test_derivatives_at_the_middle_without_a_knot(name, p, h, u):
    curve, ref = _build(SYMMETRIC[name], p, h, u, "centroid")
    assert HALF not in curve.knots or p >= 2
    knot = any(sympy.simplify(k - HALF) == 0 for k in curve.knots)
    _check_derivatives(curve, ref, range(1, (p if not knot else p - 1) + 1))


KNOT_AT_HALF = [
    # degree 1, uniform knots on 5 points: 1/2 is a knot; C' jumps there
    pytest.param([(0, 0), (1, 1), (2, 3), (3, 1), (4, 0)], 1, "chord", "uniform", 1, 1),
    # degree 2, uniform knots on 6 points: 1/2 is a simple knot; C'' jumps there
    pytest.param([(0, 0), (1, 2), (2, 3), (4, 3), (5, 2), (6, 0)], 2, "chord", "uniform", 2, 0),
    # degree 3, explicit mirrored knots with 1/2 double: C' is continuous, C'' jumps
    pytest.param([(0, 0), (1, 2), (2, 3), (4, 3), (5, 2), (6, 0)], 3, "chord",
                 [0, 0, 0, 0, F(1, 2), F(1, 2), 1, 1, 1, 1], 2, 0),
]


@pytest.mark.parametrize("points, p, h, u, order, d", KNOT_AT_HALF)
def test_derivative_at_a_knot_at_the_middle(points, p, h, u, order, d):
    curve, ref = _build(points, p, h, u, "centroid")
    assert any(sympy.simplify(k - HALF) == 0 for k in curve.knots)
    expected = ref_derivative(ref, mpmath.mpf(1) / 2, order)[d]
    value = curve.derivative(HALF, order)[d]
    with mpmath.workdps(DPS):
        assert abs(expected) > mpmath.mpf(10) ** -10  # the reference's value is far from 0
        assert value.is_zero() is not True
        assert abs(mpmath.mpf(value.decimal(15)) - expected) <= abs(expected) * mpmath.mpf(10) ** -13


@pytest.mark.parametrize("w, order, d", [
    pytest.param("unit", 2, 0),
    pytest.param("centroid", 1, 1),
    pytest.param("centroid", 2, 0),
])
def test_zero_derivative_on_rational_paths_is_decided(w, order, d):
    """Rational parameters and knots (uniform, 5 symmetric points, degree 3: a
    simple knot at 1/2): a derivative that symmetry makes zero is a proven 0."""
    points = [(0, 0), (1, 2), (3, 3), (5, 2), (6, 0)]
    curve, ref = _build(points, 3, "uniform", "uniform", w)
    assert abs(ref_derivative(ref, mpmath.mpf(1) / 2, order)[d]) < TINY * 100
    value = curve.derivative(HALF, order)[d]
    assert value.is_zero() is True
    assert value.decimal(15) == "0"


# -- the per-value zero test against the whole curve's exact construction ------------

small = st.integers(-4, 4)


@st.composite
def curve_inputs(draw, max_degree=4, max_extra=2):
    """Random small data, symmetric (a random isometry of the list above) or not,
    with a degree, methods and sometimes explicit (mirrored or not) vectors."""
    p = draw(st.integers(1, max_degree))
    dim = draw(st.sampled_from([2, 3]))
    symmetric = draw(st.booleans())
    count = draw(st.integers(p + 1, p + 1 + max_extra))
    if symmetric:
        M = draw(st.sampled_from([REFLECT_X, POINT, TILTED] if dim == 2 else [PLANE_3D, AXIS_3D]))
        half = [tuple(draw(small) - 6 for _ in range(1)) + tuple(draw(small) for _ in range(dim - 1))
                for _ in range(count // 2)]
        middle = None
        if count % 2:
            middle = {id(REFLECT_X): (0, 3), id(POINT): (0, 0), id(TILTED): (2, 1),
                      id(PLANE_3D): (0, 1, 2), id(AXIS_3D): (0, 0, 3)}[id(M)]
        points = mirrored(half, M, middle)
    else:
        points = [tuple(draw(small) for _ in range(dim)) for _ in range(count)]
    h = draw(st.sampled_from(["uniform", "chord", "centripetal", "explicit"]))
    if h == "explicit":  # strictly increasing, mirrored or not
        h = _mirrored_vector(draw, count - 2, strict=True)
        h = [F(0)] + h + [F(1)]
    u = draw(st.sampled_from(["uniform", "average", "centroid", "explicit"]))
    if u == "explicit":  # interior knots of multiplicity <= p (repeated knots: zeros in the band)
        u = [F(0)] * (p + 1) + _mirrored_vector(draw, count - p - 1, strict=False, multiplicity=p) + [F(1)] * (p + 1)
    w = draw(st.sampled_from(["centroid", "unit", "explicit"]))
    if w == "explicit":
        half_w = [draw(st.integers(1, 3)) for _ in range((count + 1) // 2)]
        w = half_w + half_w[::-1][count % 2:]
        if draw(st.booleans()):
            w[0] += 1  # not mirrored
    return points, p, h, u, w


def _mirrored_vector(draw, size, strict, multiplicity=1):
    """``size`` sorted values in (0, 1), mirrored (v + v' = 1) unless drawn otherwise."""
    grid = [F(k, 12) for k in range(1, 12)]
    if draw(st.booleans()):  # mirrored
        left = sorted(draw(st.lists(st.sampled_from(grid[:5]), min_size=size // 2, max_size=size // 2,
                                    unique=strict)))
        values = left + ([F(1, 2)] if size % 2 else []) + [1 - v for v in reversed(left)]
    else:
        values = sorted(draw(st.lists(st.sampled_from(grid), min_size=size, max_size=size, unique=strict)))
    if any(values.count(v) > multiplicity for v in values):
        values = sorted(set(values))
        values += [v for v in grid if v not in values][:size - len(values)]
        values.sort()
    return values


def _try_build(points, p, h, u, w):
    try:
        return interpolate(points, p, h, u, w)
    except SymnurbsError:
        return None


@settings(max_examples=40, deadline=None, derandomize=True)
@given(curve_inputs(max_degree=3, max_extra=2))
def test_per_value_zero_test_matches_the_whole_curve(args):
    points, p, h, u, w = args
    curve = _try_build(points, p, h, u, w)
    if curve is None:
        return
    inputs = exact_inputs(curve, h, u)  # N(H), U, w in exact arithmetic, made by the test
    truth = whole_curve_zeros(curve, h, u)
    event(f"zeros: {sum(truth.values()) > 0}")
    for where, zero in truth.items():
        assert is_zero_exactly(inputs, where) == zero, where


@settings(max_examples=25, deadline=None, derandomize=True)
@given(curve_inputs(max_degree=4, max_extra=1))
def test_random_forced_values_agree_with_reference(args):
    points, p, h, u, w = args
    curve = _try_build(points, p, h, u, w)
    if curve is None:
        return
    try:
        ref = _reference(points, p, h, u, w)
    except ValueError:
        return
    forced = _check_forced(curve, ref)
    event(f"{'exact' if curve.is_exact else 'certified'}, forced beyond C(0): {forced > curve.dimension + 1}")
    undecided = []
    _check_public(curve, ref, undecided)  # past the budget a zero may stay undecided: see the test below
    event(f"zeros out of reach: {len(undecided)}")
    mid = any(sympy.simplify(k - HALF) == 0 for k in curve.knots)
    if not curve.is_exact and not mid:  # irrational H or U
        _check_derivatives(curve, ref, range(1, p + 1))


def test_a_denominator_with_equal_weights_in_its_window_is_constant(monkeypatch):
    """Weights (2, 1, 1, 1, 1, 1) at degree 4: on span 1 the window N_1..N_5 has
    equal weights 1, so the denominator there is Σ N_i = 1 and its u^1..u^4
    coefficients are exactly 0 -- fixed by U and w alone (the partition of
    unity), never by the field arithmetic: centripetal parameters with averaging
    knots put 6 coprime fourth-root bases into the field, past its budget, and
    before the rule this zero stayed undecided after 40 s."""
    points = [(-3, 1), (4, -3), (2, -2), (2, 4), (-4, -1), (1, 1)]
    curve = interpolate(points, 4, "centripetal", "average", [2, 1, 1, 1, 1, 1])
    forbid_exact_decisions(monkeypatch)
    assert [c.exact for c in curve.coordinates()[1].denominator] == [1, 0, 0, 0, 0]


@pytest.mark.parametrize("parametrization, knots", [("chord", "average"), ("centripetal", "centroid"),
                                                    ("uniform", "uniform")])
def test_equal_weights_in_a_window_fix_that_span_s_denominator(monkeypatch, parametrization, knots):
    """On every span whose p + 1 weights are equal the denominator is that weight,
    by the partition of unity; checked against the reference's own basis
    functions: Σ w_i N_{i,p}(u) at a point inside the span is w."""
    points = [(0, 0), (1, 3), (3, 4), (5, 2), (6, 5), (8, 6), (9, 1), (11, 2)]
    weights = [3, 1, 1, 1, 1, 1, 2, 2]
    p = 3
    curve = interpolate(points, p, parametrization, knots, weights)
    knots_ref = reference.knot_vector([tuple(map(F, q)) for q in points], p, knots, parametrization, dps=50)
    spans = [j for j in range(len(knots_ref) - 1) if knots_ref[j] < knots_ref[j + 1]]
    forbid_exact_decisions(monkeypatch)
    checked = 0
    for j, piece in zip(spans, curve.coordinates()):
        window = weights[j - p:j + 1]
        if len(set(window)) != 1:
            assert piece.denominator[p].decimal(15) != "0"  # elsewhere W(u) is not constant
            continue
        assert [c.exact for c in piece.denominator] == [window[0]] + [0] * p
        with mpmath.workdps(50):
            u = (knots_ref[j] + knots_ref[j + 1]) / 2
            total = sum(weights[i] * reference.basis_function(i, p, knots_ref, u) for i in range(len(points)))
            assert abs(total - window[0]) < mpmath.mpf(10) ** -40
        checked += 1
    assert checked == 2  # the spans [u_4, u_5) and [u_5, u_6): their windows w_1..w_4 and w_2..w_5 are all 1


# -- the field arithmetic under base refinement ---------------------------------------

def _field_value(x):
    total = mpmath.mpf(0)
    for key, c in x.terms.items():
        term = mpmath.mpf(int(c.numerator)) / int(c.denominator)
        for slot, e in key:
            term *= mpmath.root(x.field.base[slot], 4) ** e
        total += term
    return total


@settings(max_examples=60, deadline=None, derandomize=True)
@given(st.lists(st.tuples(st.sampled_from([2, 3, 4, 6, 8, 12, 18, 24, 27, 36, 48, 50, 72, 75, 98, 108]),
                          st.sampled_from([1, 2, 3, 4, 9]), st.sampled_from([2, 4]), st.integers(-3, 3)),
                min_size=2, max_size=6))
def test_radical_field_zero_test_survives_base_refinement(terms):
    """Elements made before the base splits (12, then 3; 18, then 2) keep their
    value, and a combination is zero exactly when mpmath says it is (the same
    combination built twice in different orders cancels exactly)."""
    from symnurbs.kernel.radical_field import RadicalField

    field = RadicalField()
    made = [(field.root(F(a, b), k), c) for a, b, k, c in terms]
    total = sum((x * c for x, c in made[1:]), made[0][0] * made[0][1])
    again = sum((x * c for x, c in reversed(made[:-1])), made[-1][0] * made[-1][1])
    with mpmath.workdps(60):
        expected = sum(mpmath.root(mpmath.mpf(a) / b, k) * c for a, b, k, c in terms)
        assert abs(_field_value(total) - expected) < mpmath.mpf(10) ** -50
        assert total.is_zero() == (abs(expected) < mpmath.mpf(10) ** -50)
        assert (total - again).is_zero()
        product = total * again
        assert abs(_field_value(product) - expected ** 2) < mpmath.mpf(10) ** -45
        if not total.is_zero():
            assert (total * total.inverse() - 1).is_zero()
