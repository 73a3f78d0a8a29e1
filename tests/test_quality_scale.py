"""The metrics at every size: data of 1e300 and 1e-300, near-coincident points.

The numeric form works at unit size (an exact power of two) and scales each metric
back by its dimension.  The checks here are independent of that code:

* scale invariance: on data scaled by 2^k (k = ±1000, and ±1), every metric is
  the unscaled one times 2^(k·dimension), to the printed digits -- an identity
  of the geometry, not of the implementation (the unscaled metrics are checked
  against dense sampling of the independent reference in tests/test_quality.py);
* near-coincident data: the bending energy against an mpmath quadrature of the
  independent 60-digit reference curve (tests/reference.py);
* ``symnurbs compare`` on 1e300, 1e-300 and 1e-30-apart data: text, JSON and all
  seven figures.
"""

from __future__ import annotations

import contextlib
import io
import json
from fractions import Fraction as F

import matplotlib.image
import mpmath
import pytest

import reference as ref
import symnurbs
from symnurbs import quality
from symnurbs.cli import main
from symnurbs.quality import mpf_decimal

BASE = [(0, 0), (1, 2), (3, 1), (4, 0), (5, 3)]
E30 = F(1, 10**30)
NEAR = [(0, 0), (1, 1), (1 + E30, 1 + E30), (2, 0), (3, 1)]
DATA = {
    "huge": [(F(a) * 10**300, F(b) * 10**300) for a, b in BASE],
    "tiny": [(F(a, 10**300), F(b, 10**300)) for a, b in BASE],
    "near": NEAR,
    "far": [(a + 10**300, b - 10**300) for a, b in BASE],
}
#: metric -> (how to read it from a Quality, its dimension as a power of length)
DIMENSIONS = {
    "arc_length": (lambda q: q.arc_length.value, 1),
    "arc_length_excess": (lambda q: q.arc_length_excess.value, 0),
    "max_distance": (lambda q: q.max_distance.value, 1),
    "mean_distance": (lambda q: q.mean_distance.value, 1),
    "bending_energy": (lambda q: q.bending_energy.value, -1),
    "min_speed": (lambda q: q.speed.minimum, 1),
    "max_speed": (lambda q: q.speed.maximum, 1),
    "speed_ratio": (lambda q: q.speed.ratio, 0),
}
METHODS = [("uniform", "uniform", "centroid"), ("chord", "average", "centroid"),
           ("centripetal", "centroid", "unit"), ("chord", "uniform", "unit")]


def _scaled(points, k):
    return [tuple(F(c) * F(2) ** k for c in q) for q in points]


@pytest.fixture(scope="module", params=METHODS, ids=lambda m: "-".join(m))
def unscaled(request):
    parametrization, knots, weights = request.param
    curve = symnurbs.interpolate(BASE, 3, parametrization=parametrization, knots=knots, weights=weights)
    return request.param, quality.measure(curve)


@pytest.mark.parametrize("k,digits", [(1000, 15), (-1000, 15), (1, 12), (-1, 12)])
def test_metrics_scale_with_their_dimension(unscaled, k, digits):
    (parametrization, knots, weights), q0 = unscaled
    curve = symnurbs.interpolate(_scaled(BASE, k), 3, parametrization=parametrization, knots=knots, weights=weights)
    q = quality.measure(curve)
    for name, (read, dimension) in DIMENSIONS.items():
        expected = mpmath.ldexp(read(q0), k * dimension)
        assert mpf_decimal(read(q), digits) == mpf_decimal(expected, digits), (name, k)
    # the certified metrics: enclosures of the scaled value and 2^k times the unscaled one overlap
    bits = 200
    for a, b in [(q.polygon_length, q0.polygon_length),
                 (q.max_control_deviation.value, q0.max_control_deviation.value)]:
        box, box0 = a.enclosure(bits), b.enclosure(bits)
        lo0, hi0 = box0.lo * F(2) ** k, box0.hi * F(2) ** k
        assert box.lo <= hi0 and lo0 <= box.hi
        assert a.decimal(digits) != "0"
    assert q.max_control_deviation.index == q0.max_control_deviation.index
    assert (q.inflections.curve, q.inflections.polygon) == (q0.inflections.curve, q0.inflections.polygon)


def test_huge_and_tiny_data_scale_by_the_decimal_factor():
    # 1e300 and 1e-300 data differ by 10^600 exactly: every length metric by that factor
    tiny = quality.measure(symnurbs.interpolate(DATA["tiny"], 3, parametrization="chord"))
    huge = quality.measure(symnurbs.interpolate(DATA["huge"], 3, parametrization="chord"))
    with mpmath.workdps(40):
        for name, (read, dimension) in DIMENSIONS.items():
            assert mpf_decimal(read(huge), 12) == mpf_decimal(read(tiny) * mpmath.mpf(10) ** (600 * dimension), 12), name


@pytest.mark.parametrize("offset", [10**300, F(-1, 3) * 10**40])
def test_metrics_do_not_change_under_translation(unscaled, offset):
    # data 1e300 away from 0 but 5 wide: every metric as at the origin (translation
    # invariance), and the certified ones too
    (parametrization, knots, weights), q0 = unscaled
    moved = [(x + offset, y - 2 * offset) for x, y in BASE]
    curve = symnurbs.interpolate(moved, 3, parametrization=parametrization, knots=knots, weights=weights)
    q = quality.measure(curve)
    for name, (read, _) in DIMENSIONS.items():
        assert mpf_decimal(read(q), 15) == mpf_decimal(read(q0), 15), name
    assert q.polygon_length.decimal(15) == q0.polygon_length.decimal(15)
    assert q.max_control_deviation.value.decimal(15) == q0.max_control_deviation.value.decimal(15)
    assert q.max_control_deviation.index == q0.max_control_deviation.index
    assert (q.inflections.curve, q.inflections.polygon) == (q0.inflections.curve, q0.inflections.polygon)


def test_far_data_rank_as_at_the_origin():
    moved = [(x + 10**300, y + 10**300) for x, y in BASE]
    assert quality.compare_methods(moved).ranks == quality.compare_methods(BASE).ranks


# -- near-coincident points ------------------------------------------------------------


def _der(cs):
    return [k * c for k, c in enumerate(cs)][1:] or [mpmath.mpf(0)]


def _reference_bending(points, parametrization, knots):
    """∫ κ² ds of the reference curve by mpmath.quad at 60 digits, each span split
    at the data parameters inside it (the curve nearly stops between the two
    near-coincident points)."""
    with mpmath.workdps(60):
        data = ref.reference_curve([list(q) for q in points], 3, parametrization, knots, "centroid", dps=60)
        h = [mpmath.mpf(x) for x in data["parameters"]]
        total = mpmath.mpf(0)
        for entry in data["coordinates"]:
            a, b = (mpmath.mpf(x) for x in entry["span"])
            nums = [[mpmath.mpf(c) for c in n] for n in entry["numerators"]]
            den = [mpmath.mpf(c) for c in entry["denominator"]]

            def jet(cs, u):
                return tuple(mpmath.polyval(list(reversed(d)), u) for d in (cs, _der(cs), _der(_der(cs))))

            def integrand(u, nums=nums, den=den):
                w = jet(den, u)
                jets = []
                for n in nums:
                    f = jet(n, u)
                    x = f[0] / w[0]
                    x1 = (f[1] - w[1] * x) / w[0]
                    x2 = (f[2] - 2 * w[1] * x1 - w[2] * x) / w[0]
                    jets.append((x1, x2))
                (x1, x2), (y1, y2) = jets
                speed2 = x1 * x1 + y1 * y1
                return (x1 * y2 - y1 * x2) ** 2 / (speed2 * speed2 * mpmath.sqrt(speed2))

            cuts = [a] + [x for x in h if a < x < b] + [b]
            total += mpmath.quad(integrand, cuts)
        return total


@pytest.mark.parametrize("parametrization,knots", [("centripetal", "uniform"), ("centripetal", "average"),
                                                   ("chord", "centroid")])
def test_near_coincident_bending_energy_against_the_reference(parametrization, knots):
    # centripetal parameters put the two points 1e-30 apart only ~1e-15 apart in u:
    # the curve nearly stops there and its bending energy is about 1e30
    curve = symnurbs.interpolate(NEAR, 3, parametrization=parametrization, knots=knots)
    value = quality.bending_energy(curve).value
    expected = _reference_bending(NEAR, parametrization, knots)
    assert mpmath.isfinite(value)
    assert mpf_decimal(value, 6) == mpf_decimal(expected, 6), (value, expected)


# -- collinear data: the arc-length excess is exactly 0 or certainly positive ------------


def test_collinear_data_excess_is_exact_zero_or_proven_positive():
    # on a line the excess is 0 exactly when the curve runs one way; degree 2 makes
    # some methods overshoot and come back (positive), the others tie at exact 0
    line = [(0, 0), (1, 2), (3, 6), (4, 8), (6, 12)]
    for degree in (1, 2, 3):
        comparison = quality.compare_methods(line, degree)
        zero = set()
        for m in comparison.methods:
            q = m.quality
            along = quality.traverses_polygon(m.curve)
            assert along is not None
            assert q.bending_energy.value == 0 or not along
            if along:
                zero.add(m.number)
                assert q.arc_length_excess.value == 0 and q.arc_length_excess.method.startswith("exact")
                assert q.max_distance.value == q.mean_distance.value == q.bending_energy.value == 0
            else:
                assert q.arc_length_excess.value > 0
        ranks = comparison.ranks["arc_length_excess"]
        assert {ranks[n] for n in zero} <= {1} and all(ranks[n] > len(zero) for n in ranks if n not in zero)
        if degree in (1, 3):
            assert len(zero) == 9, degree


def test_degree_one_through_the_parameters_is_the_polygon_itself():
    # uniform/averaging knots at the parameters: P = Q, excess exactly 0 (methods 1, 4, 5, 6);
    # uniform knots off chord/centripetal parameters cut corners: positive, ranked after them
    comparison = quality.compare_methods(BASE, 1)
    ranks = comparison.ranks["arc_length_excess"]
    zero = {m.number for m in comparison.methods if m.quality.arc_length_excess.value == 0}
    assert zero == {1, 4, 5, 6}
    assert {ranks[n] for n in zero} == {1} and min(ranks[n] for n in ranks if n not in zero) == 5


@pytest.mark.parametrize("weights", ["unit", "centroid"])  # exact, certified
@pytest.mark.parametrize("parametrization", ["uniform", "chord"])
def test_traverses_polygon_is_decided_both_ways(parametrization, weights):
    # uneven collinear data: uniform parameters make the cubic run back and forth,
    # chord-length parameters make it run straight; checked on the reference curve
    back = [(0, 0), (1, 0), (F(11, 10), 0), (5, 0), (6, 0)]
    curve = symnurbs.interpolate(back, 3, parametrization=parametrization, knots="uniform", weights=weights)
    r = ref.reference_curve([list(q) for q in back], 3, parametrization, "uniform", weights, dps=30)
    xs = [ref.evaluate(r, mpmath.mpf(k) / 2000)[0] for k in range(2001)]
    monotone = all(b >= a for a, b in zip(xs, xs[1:]))
    assert monotone == (parametrization == "chord")
    assert quality.traverses_polygon(curve) is monotone
    excess = quality.arc_length_excess(curve).value
    assert excess == 0 if monotone else excess > mpmath.mpf(1) / 10


def test_traverses_polygon_undecided_is_none():
    assert quality.traverses_polygon(symnurbs.interpolate(BASE, 3)) is None  # neither collinear nor exact
    assert quality.traverses_polygon(symnurbs.interpolate(BASE, 3, weights="unit")) is False  # exact: curved


# -- the command line ---------------------------------------------------------------------


def _run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(argv)
    return status, out.getvalue(), err.getvalue()


def _write(tmp_path, name):
    path = tmp_path / f"{name}.csv"
    path.write_text("\n".join(f"{F(x)}, {F(y)}" for x, y in DATA[name]) + "\n")
    return str(path)


@pytest.mark.parametrize("name", sorted(DATA))
def test_cli_compare_at_every_size(tmp_path, name):
    path = _write(tmp_path, name)
    status, out, err = _run(["compare", path, "--format", "json", "--digits", "12"])
    assert status == 0, err
    data = json.loads(out)
    assert [m["status"] for m in data["methods"]] == ["ok"] * 9
    for m in data["methods"]:
        curve = symnurbs.interpolate(DATA[name], 3, parametrization=m["parametrization"], knots=m["knots"])
        q = quality.measure(curve)
        assert m["metrics"]["bending_energy"]["value"] == mpf_decimal(q.bending_energy.value, 12)
        for key in ("arc_length_excess", "max_distance", "mean_distance", "bending_energy", "speed_ratio"):
            value = m["metrics"][key]["value"]
            assert value not in ("inf", "+inf", "nan") and not value.startswith("-"), (key, value)
    if name in ("huge", "tiny"):  # the two differ by 10^600 exactly, so every length by that factor
        other = "tiny" if name == "huge" else "huge"
        status, out2, _ = _run(["compare", _write(tmp_path, other), "--format", "json", "--digits", "12"])
        mantissa = lambda v: v.split("e")[0]  # noqa: E731
        for m, m2 in zip(data["methods"], json.loads(out2)["methods"]):
            for key in ("max_distance", "mean_distance", "bending_energy", "arc_length_excess", "speed_ratio"):
                assert mantissa(m["metrics"][key]["value"]) == mantissa(m2["metrics"][key]["value"]), key
            assert data["rankings"] == json.loads(out2)["rankings"]
    status, text, err = _run(["compare", path])
    assert status == 0 and "Agreement with the thesis's grouping" in text, err
    if name == "tiny":
        assert "e-301" in text  # the distances, in the data's own unit
    if name == "huge":
        assert "e299" in text


@pytest.mark.parametrize("name", sorted(DATA))
def test_cli_plot_at_every_size(tmp_path, name):
    figures = tmp_path / "figures"
    status, _, err = _run(["compare", _write(tmp_path, name), "--plot", str(figures)])
    assert status == 0, err
    written = sorted(p.name for p in figures.iterdir())
    assert len(written) == 7 and err.count("wrote ") == 7
    for png in written:
        image = matplotlib.image.imread(figures / png)
        assert image.shape[:2] == (800, 1200)
        # something is drawn: far from one flat colour
        assert image[..., :3].std() > 0.05, png


@pytest.mark.parametrize("degree", [1, 3])
def test_3d_metrics_scale_with_their_dimension(degree):
    # 3-D: κ from the pairwise determinants; degree 1 has straight spans (κ = 0 there)
    points = [(0, 0, 0), (1, 2, 1), (3, 1, 2), (4, 0, 0), (5, 3, 1)]
    for k in (-1000, 1000):
        for parametrization, knots in [("uniform", "centroid"), ("chord", "uniform")]:
            q0 = quality.measure(symnurbs.interpolate(points, degree, parametrization=parametrization, knots=knots))
            q = quality.measure(symnurbs.interpolate(_scaled(points, k), degree, parametrization=parametrization,
                                                     knots=knots))
            for name, (read, dimension) in DIMENSIONS.items():
                assert mpf_decimal(read(q), 15) == mpf_decimal(mpmath.ldexp(read(q0), k * dimension), 15), name
            if degree == 1:
                assert q.bending_energy.value == q0.bending_energy.value == 0
