"""Tests of symnurbs.quality: metrics with known answers, and two independent
computations that agree (quadrature against dense sampling of the independent
reference construction in tests/reference.py)."""

from __future__ import annotations

import math
from fractions import Fraction as F

import mpmath
import numpy as np
import pytest
import sympy

import reference as ref
import symnurbs
from symnurbs import quality, thesis
from symnurbs import u as U

# -- data -----------------------------------------------------------------------------

#: Collinear points on y = 3x/4 with chords 5, 5, 10, 5, 10 (so chord parameters are rational).
LINE = [(0, 0), (4, 3), (8, 6), (16, 12), (20, 15), (28, 21)]

#: Rational points on the unit circle (Pythagorean triples), angles 0° to ≈ 143.13°.
ARC = [(1, 0), (F(12, 13), F(5, 13)), (F(4, 5), F(3, 5)), (F(3, 5), F(4, 5)), (F(5, 13), F(12, 13)),
       (0, 1), (F(-5, 13), F(12, 13)), (F(-3, 5), F(4, 5)), (F(-4, 5), F(3, 5))]
ARC_ANGLE = math.atan2(3 / 5, -4 / 5)  # the arc from Q_0 to Q_8 on a circle of radius 1

#: Point-symmetric S-shaped data: one turning-sign change, at the middle point.
S_CURVE = [(0, 0), (1, 1), (2, 1), (3, 0), (4, -1), (5, -1), (6, 0)]


# -- an independent dense-sampling evaluation of the reference construction ----------


class Dense:
    """The reference curve (tests/reference.py, never symnurbs) sampled densely in
    float64: composite Gauss–Legendre on every span, and a uniform grid."""

    def __init__(self, points, degree, parametrization, knots, weights="centroid", pieces=32, order=24):
        self.points = np.array([[float(c) for c in q] for q in points])
        data = ref.reference_curve([list(q) for q in points], degree, parametrization, knots, weights, dps=30)
        self.spans = [
            (float(e["span"][0]), float(e["span"][1]),
             [np.array([float(c) for c in num]) for num in e["numerators"]],
             np.array([float(c) for c in e["denominator"]]))
            for e in data["coordinates"]
        ]
        self.nodes, self.weights = np.polynomial.legendre.leggauss(order)
        self.pieces = pieces
        self.control_points = data["control_points"]

    def jets(self, a, b, nums, den, u):
        P = np.polynomial.polynomial
        w, w1, w2 = P.polyval(u, den), P.polyval(u, P.polyder(den)), P.polyval(u, P.polyder(den, 2))
        x, x1, x2 = [], [], []
        for num in nums:
            n0, n1, n2 = P.polyval(u, num), P.polyval(u, P.polyder(num)), P.polyval(u, P.polyder(num, 2))
            c = n0 / w
            c1 = (n1 - w1 * c) / w
            x.append(c)
            x1.append(c1)
            x2.append((n2 - 2 * w1 * c1 - w2 * c) / w)
        return np.array(x), np.array(x1), np.array(x2)

    def integrate(self, integrand):
        total = 0.0
        for a, b, nums, den in self.spans:
            edges = np.linspace(a, b, self.pieces + 1)
            for lo, hi in zip(edges, edges[1:]):
                u = (lo + hi) / 2 + (hi - lo) / 2 * self.nodes
                total += (hi - lo) / 2 * np.sum(self.weights * integrand(*self.jets(a, b, nums, den, u)))
        return total

    def grid(self, count=4000):
        for a, b, nums, den in self.spans:
            yield self.jets(a, b, nums, den, np.linspace(a, b, count))

    def distance(self, x):
        """Distance of the points x (2 × N) to the data polygon."""
        best = np.full(x.shape[1], np.inf)
        for a, b in zip(self.points, self.points[1:]):
            e = b - a
            t = np.clip(((x.T - a) @ e) / (e @ e), 0, 1)
            best = np.minimum(best, np.linalg.norm(x.T - a - np.outer(t, e), axis=1))
        return best


def speed(x, x1, x2):
    return np.linalg.norm(x1, axis=0)


def bending(x, x1, x2):
    cross = x1[0] * x2[1] - x1[1] * x2[0]
    return cross**2 / np.linalg.norm(x1, axis=0) ** 5


def relative(a, b):
    return abs(float(a) - float(b)) / abs(float(b))


# -- collinear data: the curve is the straight segment -------------------------------


def test_collinear_chord_unit_weights_is_the_segment_traversed_at_constant_speed():
    # Chord parameters put Q_i = Q_0 + h_i (Q_n − Q_0); the cubic spline space holds the
    # linear function, so interpolation reproduces C(u) = Q_0 + u (Q_n − Q_0), |C'| = 35.
    curve = symnurbs.interpolate(LINE, 3, parametrization="chord", knots="average", weights="unit")
    q = quality.measure(curve)
    assert q.polygon_length.exact == 35
    assert abs(q.arc_length.value - 35) < mpmath.mpf(10) ** -15
    assert abs(q.arc_length_excess.value) < mpmath.mpf(10) ** -15
    assert q.bending_energy.value == 0
    assert q.max_distance.value < mpmath.mpf(10) ** -15 and q.mean_distance.value < mpmath.mpf(10) ** -15
    assert abs(q.speed.minimum - 35) < 1e-15 and abs(q.speed.maximum - 35) < 1e-15
    assert abs(q.speed.ratio - 1) < mpmath.mpf(10) ** -15
    assert (q.inflections.curve, q.inflections.polygon) == (0, 0)


def test_collinear_control_points_are_the_greville_points():
    # For C(u) = Q_0 + u(Q_n − Q_0) the B-spline coefficients are Q_0 + ξ_i (Q_n − Q_0)
    # with the Greville abscissae ξ_i = (u_{i+1} + … + u_{i+p})/p, so |P_i − Q_i| = 35|ξ_i − h_i|.
    p = 3
    lengths = [F(5), F(5), F(10), F(5), F(10)]
    h = [sum(lengths[:i], F(0)) / 35 for i in range(6)]
    inner = [sum(h[j:j + p]) / p for j in range(1, len(h) - p)]  # averaging knots, eq. (7)
    knots = [F(0)] * (p + 1) + inner + [F(1)] * (p + 1)
    xi = [sum(knots[i + 1:i + p + 1]) / p for i in range(6)]
    expected = [35 * abs(x - y) for x, y in zip(xi, h)]
    index = max(range(6), key=lambda i: expected[i])
    curve = symnurbs.interpolate(LINE, 3, parametrization="chord", knots="average", weights="unit")
    d = quality.max_control_deviation(curve)
    assert d.index == index == 4
    assert d.value.exact == sympy.Rational(expected[index].numerator, expected[index].denominator) == sympy.Rational(40, 9)
    assert d.value.decimal(15) == "4.44444444444444"


@pytest.mark.parametrize("parametrization,knots", [("uniform", "uniform"), ("chord", "centroid")])
def test_collinear_centroid_weights_straight_with_zero_bending(parametrization, knots):
    curve = symnurbs.interpolate(LINE, 3, parametrization=parametrization, knots=knots, weights="centroid")
    q = quality.measure(curve)
    # straight (affine invariance) and proven monotone along the line: the curve is the
    # polygon run once, so these are exactly 0, not merely small
    assert quality.traverses_polygon(curve) is True
    assert q.bending_energy.value == 0
    assert q.max_distance.value == 0 and q.mean_distance.value == 0
    assert q.arc_length_excess.value == 0 and q.arc_length_excess.method.startswith("exact")
    assert q.arc_length.value == 35
    assert q.inflections.curve == 0 and q.inflections.method.startswith("exact: collinear")
    assert q.speed.ratio >= 1


# -- points on a circle arc -----------------------------------------------------------


@pytest.mark.parametrize("knots", ["average", "centroid"])
def test_circle_arc_lengths_and_bending_bounds(knots):
    curve = symnurbs.interpolate(ARC, 3, parametrization="chord", knots=knots)
    q = quality.measure(curve)
    polygon = float(q.polygon_length)
    length = float(q.arc_length.value)
    # every chord is shorter than its arc; the curve through the points is at least the polygon
    assert polygon < ARC_ANGLE
    assert polygon <= length
    # the curve approximates the arc's length better than the polygon does
    assert abs(length - ARC_ANGLE) < ARC_ANGLE - polygon
    # convex data, no inflection; then ∫|κ| ds is the turning Θ of the tangent, and by
    # Cauchy–Schwarz ∫κ² ds ≥ Θ²/L (the arc itself has ∫κ² ds = θ, κ = 1)
    assert (q.inflections.curve, q.inflections.polygon) == (0, 0)
    t0 = [float(c) for c in curve.derivative(0)]
    t1 = [float(c) for c in curve.derivative(1)]
    turning = math.atan2(t0[0] * t1[1] - t0[1] * t1[0], t0[0] * t1[0] + t0[1] * t1[1])
    assert 0 < turning < math.pi
    assert float(q.bending_energy.value) >= turning**2 / length
    assert polygon * (1 + float(q.arc_length_excess.value)) == pytest.approx(length, rel=1e-15)


def test_circle_arc_polygon_length_is_the_exact_sum_of_chords():
    curve = symnurbs.interpolate(ARC, 3, parametrization="chord", knots="average")
    chords = [sympy.sqrt(sum((sympy.Rational(b[k]) - sympy.Rational(a[k])) ** 2 for k in range(2)))
              for a, b in zip(ARC, ARC[1:])]
    assert sympy.simplify(quality.polygon_length(curve).exact - sympy.Add(*chords)) == 0
    with mpmath.workdps(40):
        mp = lambda x: mpmath.mpf(F(x).numerator) / F(x).denominator  # noqa: E731
        expected = mpmath.fsum(mpmath.sqrt((mp(b[0]) - mp(a[0])) ** 2 + (mp(b[1]) - mp(a[1])) ** 2)
                               for a, b in zip(ARC, ARC[1:]))
        assert quality.polygon_length(curve).decimal(25) == mpmath.nstr(expected, 25)


# -- two independent computations ---------------------------------------------------------


@pytest.fixture(scope="module", params=[1, 5, 9], ids=lambda n: f"method{n}")
def thesis_pair(request):
    knots, parametrization = thesis.METHODS[request.param]
    curve = thesis.curve(parametrization, knots)
    return curve, quality.measure(curve), Dense(thesis.POINTS, 3, parametrization, knots)


def test_arc_length_and_bending_quadrature_agree_with_dense_sampling(thesis_pair):
    curve, q, dense = thesis_pair
    assert relative(q.arc_length.value, dense.integrate(speed)) < 1e-9
    assert relative(q.bending_energy.value, dense.integrate(bending)) < 1e-8
    assert q.arc_length.error < mpmath.mpf(10) ** -12 * q.arc_length.value
    assert q.bending_energy.error < mpmath.mpf(10) ** -12 * q.bending_energy.value


def test_distances_agree_with_dense_sampling(thesis_pair):
    curve, q, dense = thesis_pair
    mean = dense.integrate(lambda x, x1, x2: dense.distance(x) * speed(x, x1, x2)) / float(q.arc_length.value)
    assert relative(q.mean_distance.value, mean) < 1e-5  # the sampled integrand has kinks
    sampled = max(dense.distance(x).max() for x, _, _ in dense.grid())
    assert sampled <= float(q.max_distance.value) * (1 + 1e-9)
    assert relative(q.max_distance.value, sampled) < 1e-5


def test_speed_range_agrees_with_dense_sampling(thesis_pair):
    curve, q, dense = thesis_pair
    speeds = np.concatenate([speed(x, x1, x2) for x, x1, x2 in dense.grid()])
    assert float(q.speed.minimum) <= speeds.min() * (1 + 1e-9)
    assert float(q.speed.maximum) >= speeds.max() * (1 - 1e-9)
    assert relative(q.speed.ratio, speeds.max() / speeds.min()) < 1e-4


def test_control_deviation_digit_for_digit_against_the_reference(thesis_pair):
    curve, q, dense = thesis_pair
    with mpmath.workdps(40):
        distances = [mpmath.sqrt(sum((c - mpmath.mpf(x.numerator) / x.denominator) ** 2 for c, x in zip(p, qq)))
                     for p, qq in zip(dense.control_points, thesis.POINTS)]
        index = max(range(len(distances)), key=lambda i: distances[i])
        assert q.max_control_deviation.index == index
        assert q.max_control_deviation.value.decimal(15) == mpmath.nstr(distances[index], 15)


def test_inflections_agree_with_sampled_curvature_signs(thesis_pair):
    curve, q, dense = thesis_pair
    signs = np.concatenate([np.sign(x1[0] * x2[1] - x1[1] * x2[0]) for _, x1, x2 in dense.grid()])
    signs = signs[signs != 0]
    assert q.inflections.certified
    assert q.inflections.curve == int(np.sum(signs[1:] != signs[:-1]))


def test_thesis_polygon_turning_signs_by_hand():
    # Q_0..Q_8 = (1,2) (3,2) (5,3.5) (4,5) (7,5) (9.5,3.5) (11,4) (13,3) (12,2):
    # turning at Q_1..Q_7 is left, left, right, right, left, right, right -> 3 changes
    assert quality.polygon_turning_changes(thesis.POINTS) == 3
    assert quality.polygon_turning_changes([(0, 0), (1, 0), (2, 1), (3, 1), (4, 0)]) == 1
    assert quality.polygon_turning_changes([(0, 0), (1, 0), (2, 0), (3, 1)]) == 0


def test_planar_curve_in_3d_has_the_same_bending_energy_by_the_gram_formula():
    # 2-D uses D²W⁴/A^(5/2); 3-D uses (|C'|²|C''|² − (C'·C'')²)/|C'|⁵: two formulas, one value
    points = [(0, 0), (2, 1), (3, 3), (5, 2), (6, 4)]
    flat = symnurbs.interpolate(points, 3)
    lifted = symnurbs.interpolate([(x, y, 0) for x, y in points], 3)
    assert relative(quality.bending_energy(lifted).value, quality.bending_energy(flat).value) < 1e-15
    assert relative(quality.arc_length(lifted).value, quality.arc_length(flat).value) < 1e-18
    assert quality.inflections(lifted) is None


# -- inflections ------------------------------------------------------------------------


@pytest.mark.parametrize("parametrization", ["uniform", "chord", "centripetal"])
@pytest.mark.parametrize("knots", ["uniform", "average", "centroid"])
def test_point_symmetric_data_has_one_inflection_at_the_middle(parametrization, knots):
    # symmetry about Q_3 = (3, 0) maps C(u) to C(1 − u) reflected, so κ(1/2) = 0; here the
    # middle knot is 1/2 as well, the hard case of a zero of κ on a knot
    curve = symnurbs.interpolate(S_CURVE, 3, parametrization=parametrization, knots=knots, weights="unit")
    f = quality.inflections(curve)
    assert (f.curve, f.polygon) == (1, 1)
    ((lo, hi),) = f.locations
    assert lo <= F(1, 2) <= hi
    if curve.is_exact:
        assert f.method.startswith("exact") and (lo, hi) == (F(1, 2), F(1, 2))
    else:
        assert f.method.startswith("certified")


def test_exact_and_certified_counts_agree_on_an_exact_curve():
    curve = thesis.curve("uniform", "average")  # exact, fourth-root coefficients: the certified path
    certified = quality.inflections(curve)
    unit = symnurbs.interpolate(thesis.POINTS, 3, knots="average", weights="unit")  # rational: the exact path
    exact = quality.inflections(unit)
    assert certified.method.startswith("certified") and exact.method.startswith("exact")
    assert certified.curve == exact.curve == 3


def test_degree_one_is_straight_on_every_span():
    curve = symnurbs.interpolate(thesis.POINTS, 1, parametrization="chord", knots="average")  # knots = H: C is the polygon
    q = quality.measure(curve)
    assert q.bending_energy.value == 0
    assert q.inflections.curve == 0  # straight spans are skipped; the polygon's corners are not inflections
    assert abs(q.arc_length_excess.value) < mpmath.mpf(10) ** -15


# -- exact curvature ------------------------------------------------------------------------


def test_exact_curvature_matches_the_textbook_formula_exactly():
    curve = symnurbs.interpolate(S_CURVE, 3, weights="unit")
    pieces = quality.curvature_expressions(curve)
    assert len(pieces) == len(curve.coordinates())
    u0 = sympy.Rational(1, 3)
    (span, kappa), f = pieces[1], curve.coordinates()[1]
    assert span[0] <= u0 < span[1]
    x, y = f.expressions()
    direct = (sympy.diff(x, U) * sympy.diff(y, U, 2) - sympy.diff(y, U) * sympy.diff(x, U, 2)) / (
        sympy.diff(x, U) ** 2 + sympy.diff(y, U) ** 2) ** sympy.Rational(3, 2)
    assert sympy.simplify(kappa.subs(U, u0) - direct.subs(U, u0)) == 0
    assert kappa.subs(U, u0).is_real


def test_exact_curvature_of_the_thesis_curve_agrees_with_the_reference():
    curve = thesis.curve("uniform", "uniform")  # exact, with fourth-root coefficients
    (span, kappa), = [(s, k) for s, k in quality.curvature_expressions(curve) if s[0] <= sympy.Rational(5, 12) < s[1]]
    value = sympy.N(kappa.subs(U, sympy.Rational(5, 12)), 40)
    data = ref.reference_curve([list(q) for q in thesis.POINTS], 3, "uniform", "uniform", dps=45)
    with mpmath.workdps(45):
        u = mpmath.mpf(5) / 12
        (entry,) = [e for e in data["coordinates"] if e["span"][0] <= u < e["span"][1]]
        def jet(cs):  # p(u), p'(u), p''(u)
            value, first = mpmath.polyval(list(reversed(cs)), u, derivative=True)
            return value, first, mpmath.polyval(list(reversed([k * (k - 1) * c for k, c in enumerate(cs)][2:])), u)

        (x, x1, x2), (y, y1, y2), (w, w1, w2) = (jet(cs) for cs in (*entry["numerators"], entry["denominator"]))
        dx, dy = (x1 - w1 * x / w) / w, (y1 - w1 * y / w) / w
        ddx = (x2 - 2 * w1 * dx - w2 * x / w) / w
        ddy = (y2 - 2 * w1 * dy - w2 * y / w) / w
        expected = (dx * ddy - dy * ddx) / (dx**2 + dy**2) ** mpmath.mpf(1.5)
        assert abs(mpmath.mpf(str(value)) - expected) < mpmath.mpf(10) ** -35
    samples = [s for s in quality.curve_samples(curve, 12) if abs(s.u - 5 / 12) < 1e-12]
    assert samples and samples[0].curvature == pytest.approx(float(expected), rel=1e-12)


def test_exact_curvature_needs_an_exact_planar_curve():
    with pytest.raises(ValueError, match="not exact"):
        quality.curvature_expressions(thesis.curve("chord", "uniform"))
    with pytest.raises(ValueError, match="planar"):
        quality.curvature_numerators(symnurbs.interpolate([(0, 0, 0), (1, 2, 1), (3, 2, 0), (4, 0, 1)], 2))


def test_curvature_numerator_sign_is_the_curvature_sign():
    curve = symnurbs.interpolate(S_CURVE, 3, weights="unit")
    for (span, d), (_, kappa) in zip(quality.curvature_numerators(curve), quality.curvature_expressions(curve)):
        mid = (span[0] + span[1]) / 2
        value = sum(c * mid**k for k, c in enumerate(d))
        assert sympy.sign(value) == sympy.sign(kappa.subs(U, mid))
