"""Tests of the independent reference implementation tests/reference.py.

Only mpmath and the standard library are used (scipy optionally, as an extra
float cross-check).  Nothing from the symnurbs package is imported.
"""

import os
import random
import re
import sys
from fractions import Fraction as F

import mpmath

import pytest
from mpmath import mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference as ref  # noqa: E402

THESIS_POINTS = [[1, 2], [3, 2], [5, F(7, 2)], [4, 5], [7, 5],
                 [F(19, 2), F(7, 2)], [11, 4], [13, 3], [12, 2]]
PARAMETRIZATIONS = ["uniform", "chord", "centripetal"]
KNOT_VECTORS = ["uniform", "average", "centroid"]


def mpf(x):
    return ref.to_mpf(x)


def close(a, b, digits):
    """|a - b| <= 10^-digits * max(1, |b|), computed at 80 digits."""
    with mp.workdps(80):
        a, b = mpf(a), mpf(b)
        return abs(a - b) <= mpf(10) ** (-digits) * max(1, abs(b))


_cache = {}


def thesis_curve(parametrization="uniform", knots="uniform", weights="centroid"):
    key = (parametrization, knots, weights)
    if key not in _cache:
        _cache[key] = ref.reference_curve(THESIS_POINTS, 3, parametrization, knots, weights)
    return _cache[key]


# --------------------------------------------------------------------------
# basis
# --------------------------------------------------------------------------

def _clamped(interior, p):
    return [0] * (p + 1) + list(interior) + [1] * (p + 1)


@pytest.mark.parametrize("p", [1, 2, 3, 4, 5])
def test_partition_of_unity_and_nonnegativity(p):
    rng = random.Random(1000 + p)
    with mp.workdps(50):
        vectors = [
            [mpf(x) for x in _clamped([F(k, 7) for k in range(1, 7)], p)],
            # random interior knots, one of them repeated p times
            [mpf(x) for x in _clamped(sorted([F(rng.randint(1, 99), 100) for _ in range(5)]
                                             + [F(1, 2)] * p), p)],
            # no interior knots (Bezier)
            [mpf(x) for x in _clamped([], p)],
        ]
        for U in vectors:
            n = len(U) - p - 2
            samples = [mp.rand() for _ in range(25)] + list(U) + [mp.zero, mp.one]
            for u in samples:
                values = [ref.basis_function(i, p, U, u) for i in range(n + 1)]
                assert abs(mp.fsum(values) - 1) < mpf(10) ** -45
                assert all(v >= -mpf(10) ** -45 for v in values)
                # local support: at most p+1 nonzero functions
                assert sum(1 for v in values if v != 0) <= p + 1


def test_degree_zero_half_open_and_last_span_closed():
    U = [F(0), F(0), F(1, 3), F(1, 3), F(2, 3), F(1), F(1)]
    # interior knot belongs to the span on its right
    assert [ref.basis_function(i, 0, U, F(1, 3)) for i in range(6)] == [0, 0, 0, 1, 0, 0]
    # zero-length spans [0,0), [1/3,1/3) and [1,1) are never 1
    assert [ref.basis_function(i, 0, U, F(0)) for i in range(6)] == [0, 1, 0, 0, 0, 0]
    # u = 1: the last nonempty span [2/3, 1] is closed
    assert [ref.basis_function(i, 0, U, F(1)) for i in range(6)] == [0, 0, 0, 0, 1, 0]
    assert ref.span_index(U, F(1)) == 4
    assert ref.span_index(U, F(1, 3)) == 3
    assert ref.span_index(U, F(3, 2)) is None


def test_thesis_cubic_basis_pieces_exactly():
    """Pieces of N_{i,3} printed in the thesis (section 3.3), checked exactly with
    Fraction arithmetic through the generic pointwise recursion."""
    U = [F(0)] * 4 + [F(k, 6) for k in range(1, 6)] + [F(1)] * 4
    pieces = {
        (0, 0): lambda u: -(6 * u - 1) ** 3,
        (1, 0): lambda u: 378 * u ** 3 - 162 * u ** 2 + 18 * u,
        (1, 1): lambda u: -2 * (3 * u - 1) ** 3,
        (2, 0): lambda u: -198 * u ** 3 + 54 * u ** 2,
        (3, 0): lambda u: 36 * u ** 3,
        (3, 2): lambda u: 108 * u ** 3 - 144 * u ** 2 + 60 * u - F(22, 3),
        (4, 1): lambda u: F(1, 6) * (6 * u - 1) ** 3,
        (4, 3): lambda u: 108 * u ** 3 - 198 * u ** 2 + 117 * u - F(131, 6),
        (5, 5): lambda u: -36 * (u - 1) ** 3,
        (6, 4): lambda u: -126 * u ** 3 + 270 * u ** 2 - 189 * u + F(87, 2),
        (7, 5): lambda u: -378 * u ** 3 + 972 * u ** 2 - 828 * u + 234,
        (8, 5): lambda u: (6 * u - 5) ** 3,
    }
    for (i, span), f in pieces.items():
        for k in range(10):
            u = F(span, 6) + F(k, 60)
            assert ref.basis_function(i, 3, U, u) == f(u), (i, span, u)
    # closed last span: N_{8,3}(1) = 1
    assert ref.basis_function(8, 3, U, F(1)) == 1


def test_rational_basis_partition_of_unity():
    r = thesis_curve()
    with mp.workdps(50):
        U, W = r["knots"], r["weights"]
        for u in [mp.rand() for _ in range(10)] + [mp.one]:
            s = mp.fsum(ref.rational_basis_function(i, 3, U, W, u) for i in range(9))
            assert abs(s - 1) < mpf(10) ** -45


# --------------------------------------------------------------------------
# parametrization, knots, weights
# --------------------------------------------------------------------------

def test_thesis_parameters_knots_centroid():
    r = thesis_curve()
    assert len(r["parameters"]) == 9
    for i, h in enumerate(r["parameters"]):
        assert isinstance(h, mpmath.mpf)
        assert close(h, F(i, 8), 49)
    expected = [0, 0, 0, 0, F(1, 6), F(1, 3), F(1, 2), F(2, 3), F(5, 6), 1, 1, 1, 1]
    assert len(r["knots"]) == 13
    for u, e in zip(r["knots"], expected):
        assert close(u, e, 49)
    T = ref.centroid(THESIS_POINTS)
    assert close(T[0], F(131, 18), 49) and close(T[1], F(10, 3), 49)


def test_thesis_centroid_weights():
    r = thesis_curve()
    with mp.workdps(80):
        tx, ty = mpf(131) / 18, mpf(10) / 3
        for w, (x, y) in zip(r["weights"], THESIS_POINTS):
            d2 = (mpf(x) - tx) ** 2 + (mpf(y) - ty) ** 2
            assert abs(w - mp.root(d2, 4)) < mpf(10) ** -48
    # the values printed in section 3.4 (to about two decimals)
    printed = [2.53, 2.12, 1.51, 1.92, 1.3, 1.5, 1.94, 2.39, 2.21]
    for w, v in zip(r["weights"], printed):
        assert abs(float(w) - v) < 0.01


def test_chord_and_centripetal_by_hand():
    pts = [[0, 0], [1, 0], [1, 4], [4, 8]]  # legs 1, 4, 5
    chord = ref.parameters(pts, "chord")
    for h, e in zip(chord, [0, F(1, 10), F(5, 10), 1]):
        assert close(h, e, 49)
    centripetal = ref.parameters(pts, "centripetal")
    with mp.workdps(60):
        s5 = mp.sqrt(5)
        total = 1 + 2 + s5
        for h, e in zip(centripetal, [0, 1 / total, 3 / total, 1]):
            assert abs(h - e) < mpf(10) ** -48
    uniform = ref.parameters(pts, "uniform")
    for h, e in zip(uniform, [0, F(1, 3), F(2, 3), 1]):
        assert close(h, e, 49)


def test_uniform_and_average_knots_by_hand():
    pts = [[0, 0], [4, 0], [4, 4], [0, 4], [0, 8]]  # n = 4
    U = ref.knot_vector(pts, 2, "uniform")
    for u, e in zip(U, [0, 0, 0, F(1, 3), F(2, 3), 1, 1, 1]):
        assert close(u, e, 49)
    U = ref.knot_vector(pts, 2, "average", parametrization="uniform")
    # u_3 = (h_1 + h_2)/2, u_4 = (h_2 + h_3)/2 with h = i/4
    for u, e in zip(U, [0, 0, 0, F(3, 8), F(5, 8), 1, 1, 1]):
        assert close(u, e, 49)
    U = ref.knot_vector(pts, 3, "average", parametrization="uniform")
    # p = 3: one interior knot u_4 = (h_1 + h_2 + h_3)/3 = 1/2
    for u, e in zip(U, [0, 0, 0, 0, F(1, 2), 1, 1, 1, 1]):
        assert close(u, e, 49)


def test_centroid_knots_by_hand():
    pts = [[0, 0], [4, 0], [4, 4], [0, 4], [0, 8]]  # n = 4, p = 2
    # T_0 = Q_0, T_1 = (Q_0+..+Q_3)/4 = (2,2), T_2 = (Q_1+..+Q_4)/4 = (2,4), T_3 = Q_4
    # l = 2*sqrt(2), 2, 2*sqrt(5); L = sum of all three
    U = ref.knot_vector(pts, 2, "centroid")
    with mp.workdps(60):
        l1, l2, l3 = 2 * mp.sqrt(2), mpf(2), 2 * mp.sqrt(5)
        L = l1 + l2 + l3
        expected = [0, 0, 0, l1 / L, (l1 + l2) / L, 1, 1, 1]
        for u, e in zip(U, expected):
            assert abs(u - e) < mpf(10) ** -48


def test_bezier_case_has_no_interior_knots():
    pts = [[0, 0], [1, 2], [3, 3], [4, 0]]
    for kv in KNOT_VECTORS:
        r = ref.reference_curve(pts, 3, "chord", kv)
        assert [float(u) for u in r["knots"]] == [0, 0, 0, 0, 1, 1, 1, 1]
        assert len(r["coordinates"]) == 1


# --------------------------------------------------------------------------
# the curve
# --------------------------------------------------------------------------

def test_thesis_curve_interpolates_and_is_clamped():
    r = thesis_curve()
    P = r["control_points"]
    assert len(P) == 9 and all(len(q) == 2 for q in P)
    for d in range(2):
        assert close(P[0][d], THESIS_POINTS[0][d], 45)
        assert close(P[8][d], THESIS_POINTS[8][d], 45)
    with mp.workdps(60):
        for h, q in zip(r["parameters"], THESIS_POINTS):
            c = ref.evaluate(r, h)          # span polynomials
            c2 = ref.evaluate_pointwise(r["knots"], 3, r["weights"], P, h)  # pointwise
            for d in range(2):
                assert abs(c[d] - mpf(q[d])) < mpf(10) ** -40
                assert abs(c2[d] - mpf(q[d])) < mpf(10) ** -40


def test_thesis_coordinates_structure_and_printed_denominators():
    r = thesis_curve()
    coords = r["coordinates"]
    assert len(coords) == 6
    for k, e in enumerate(coords):
        a, b = e["span"]
        assert close(a, F(k, 6), 49) and close(b, F(k + 1, 6), 49)
        assert len(e["numerators"]) == 2
        assert all(len(c) == 4 for c in e["numerators"])
        assert len(e["denominator"]) == 4
        assert all(isinstance(c, mpmath.mpf) for c in e["denominator"])
    # denominators printed in section 3.4 (descending powers, two decimals)
    printed = [
        [22.74, 12.29, -7.5, 2.53],
        [-84.19, 65.76, -16.4, 3.03],
        [66.05, -84.48, 33.67, -2.54],
        [-19.87, 44.39, -30.77, 8.2],
        [-1.3, 7.27, -6.02, 2.7],
        [-95.23, 242.07, -201.69, 57.06],
    ]
    for e, pr in zip(coords, printed):
        for c, v in zip(e["denominator"], reversed(pr)):
            assert abs(float(c) - v) < 0.02


@pytest.mark.parametrize("knots", KNOT_VECTORS)
@pytest.mark.parametrize("parametrization", PARAMETRIZATIONS)
def test_all_nine_methods(parametrization, knots):
    r = thesis_curve(parametrization, knots)
    P = r["control_points"]
    for d in range(2):
        assert close(P[0][d], THESIS_POINTS[0][d], 45)
        assert close(P[8][d], THESIS_POINTS[8][d], 45)
    rng = random.Random(7)
    with mp.workdps(60):
        U, W = r["knots"], r["weights"]
        for h, q in zip(r["parameters"], THESIS_POINTS):
            c = ref.evaluate(r, h)
            for d in range(2):
                assert abs(c[d] - mpf(q[d])) < mpf(10) ** -40
        # span polynomials agree with the pointwise formula
        for _ in range(5):
            u = mpf(F(rng.randint(0, 10 ** 6), 10 ** 6))
            c = ref.evaluate(r, u)
            c2 = ref.evaluate_pointwise(U, 3, W, P, u)
            for d in range(2):
                assert abs(c[d] - c2[d]) < mpf(10) ** -40
        # polynomials of neighbouring spans meet continuously at inner knots
        coords = r["coordinates"]
        for left, right in zip(coords, coords[1:]):
            b = left["span"][1]
            lv = mpmath.polyval(list(reversed(left["denominator"])), b)
            rv = mpmath.polyval(list(reversed(right["denominator"])), b)
            assert abs(lv - rv) < mpf(10) ** -40


def test_unit_weights_against_exact_fraction_solve():
    """Uniform / uniform / unit weights: everything is rational.  Solve the
    collocation system exactly with Fractions (naive Gauss-Jordan) and compare."""
    Q = [[F(x), F(y)] for x, y in THESIS_POINTS]
    n, p = 8, 3
    H = [F(i, n) for i in range(n + 1)]
    U = [F(0)] * 4 + [F(k, 6) for k in range(1, 6)] + [F(1)] * 4
    A = [[ref.basis_function(j, p, U, h) for j in range(n + 1)] + Q[i]
         for i, h in enumerate(H)]
    for c in range(n + 1):
        piv = next(r for r in range(c, n + 1) if A[r][c] != 0)
        A[c], A[piv] = A[piv], A[c]
        A[c] = [v / A[c][c] for v in A[c]]
        for r in range(n + 1):
            if r != c and A[r][c] != 0:
                f = A[r][c]
                A[r] = [a - f * b for a, b in zip(A[r], A[c])]
    exact_P = [row[n + 1:] for row in A]
    r = ref.reference_curve(THESIS_POINTS, 3, "uniform", "uniform", "unit")
    for got, want in zip(r["control_points"], exact_P):
        for g, w in zip(got, want):
            assert close(g, w, 47)
    for e in r["coordinates"]:  # sum_i N_i = 1
        for k, c in enumerate(e["denominator"]):
            assert close(c, 1 if k == 0 else 0, 45)


def test_three_dimensional_unit_weights_against_scipy():
    interpolate = pytest.importorskip("scipy.interpolate")
    np = pytest.importorskip("numpy")
    pts = [[0, 0, 0], [1, 2, 1], [3, 3, -1], [4, 1, 2], [6, 0, 0], [7, 2, 3]]
    for p in (2, 3):
        r = ref.reference_curve(pts, p, "chord", "average", "unit")
        t = np.array([float(u) for u in r["knots"]])
        x = np.array([float(h) for h in r["parameters"]])
        spl = interpolate.make_interp_spline(x, np.array(pts, dtype=float), k=p, t=t)
        for got, want in zip(r["control_points"], spl.c):
            for g, w in zip(got, want):
                assert abs(float(g) - w) < 1e-9


def test_three_dimensional_centroid_weights_interpolate():
    pts = [[0, 0, 0], [1, 2, 1], [3, 3, -1], [4, 1, 2], [6, 0, 0], [7, 2, 3], [8, 5, 1]]
    for p in (2, 3, 4):
        r = ref.reference_curve(pts, p, "centripetal", "centroid")
        with mp.workdps(60):
            for h, q in zip(r["parameters"], pts):
                c = ref.evaluate(r, h)
                assert len(c) == 3
                for d in range(3):
                    assert abs(c[d] - q[d]) < mpf(10) ** -40


def test_dps_and_input_number_forms():
    low = ref.reference_curve(THESIS_POINTS, 3, "chord", "centroid", dps=20)
    high = ref.reference_curve(THESIS_POINTS, 3, "chord", "centroid", dps=70)
    for a, b in zip(low["control_points"], high["control_points"]):
        for x, y in zip(a, b):
            assert close(x, y, 18)
    # rounded to 20 digits: mantissa of at most ~67 bits
    assert all(x.man.bit_length() <= 70 for pt in low["control_points"] for x in pt)
    # strings, floats, Decimals mean the same exact numbers
    from decimal import Decimal
    forms = [
        [[str(x) for x in q] for q in THESIS_POINTS],
        [[float(x) for x in q] for q in THESIS_POINTS],
        [[Decimal(str(float(x))) for x in q] for q in THESIS_POINTS],
    ]
    base = thesis_curve("chord", "centroid")
    for pts in forms:
        r = ref.reference_curve(pts, 3, "chord", "centroid")
        for a, b in zip(r["control_points"], base["control_points"]):
            for x, y in zip(a, b):
                assert x == y


def test_global_precision_untouched():
    before = mp.prec
    ref.reference_curve(THESIS_POINTS, 3, "uniform", "average", dps=40)
    assert mp.prec == before


def test_explicit_sequences():
    r = thesis_curve()
    again = ref.reference_curve(THESIS_POINTS, 3, [F(i, 8) for i in range(9)],
                                r["knots"], r["weights"])
    for a, b in zip(again["control_points"], r["control_points"]):
        for x, y in zip(a, b):
            assert close(x, y, 45)


# --------------------------------------------------------------------------
# errors
# --------------------------------------------------------------------------

def test_schoenberg_whitney_failure_raises():
    pts = [[12, 10], [13, 6], [8, 3], [8, 16], [6, 19], [13, 0], [7, 0]]
    with pytest.raises(ValueError, match="Schoenberg-Whitney.*h_3"):
        ref.reference_curve(pts, 2, "uniform", "centroid")


def test_repeated_consecutive_points_with_chord_raise():
    pts = [[0, 0], [1, 1], [1, 1], [2, 0], [3, 1]]
    with pytest.raises(ValueError, match="^collocation system is numerically singular$"):
        ref.reference_curve(pts, 2, "chord", "uniform")


def test_point_at_centroid_gives_zero_weight_error():
    pts = [[0, 0], [1, 2], [2, 1], [3, 0], [4, 2]]  # T = (2, 1) = Q_2
    with pytest.raises(ValueError, match="centroid"):
        ref.reference_curve(pts, 2, "uniform", "uniform", "centroid")


@pytest.mark.parametrize("args, message", [
    ((THESIS_POINTS[:3], 3, "uniform", "uniform"), "degree 3 needs at least 4 points, got 3"),
    ((THESIS_POINTS, 0, "uniform", "uniform"), "degree must be an integer >= 1, got 0"),
    ((THESIS_POINTS, 3, "arc", "uniform"), "unknown parametrization 'arc'"),
    ((THESIS_POINTS, 3, "uniform", "knotty"), "unknown knot vector 'knotty'"),
    ((THESIS_POINTS, 3, "uniform", "uniform", "heavy"), "unknown weighting 'heavy'"),
    (([[1], [2], [3], [4]], 3, "uniform", "uniform"), "points must have dimension >= 2"),
    (([[0, 0], [1, 1, 1], [2, 0], [3, 3]], 3, "uniform", "uniform"), "all points must have the same dimension"),
    (([[0, 0]] * 5, 2, "chord", "uniform"), "zero total chord length: all points coincide"),
])
def test_bad_input_raises(args, message):
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        ref.reference_curve(*args)
