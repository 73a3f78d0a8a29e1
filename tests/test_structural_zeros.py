"""Zeros the data's structure forces (construction/structure.py, issue 20 item 3 and
issue 26 item 4), through the command line against the independent reference
(tests/reference.py), which knows nothing of structure: affine relations (a constant
coordinate, collinear and coplanar 3-D points), polynomial precision (equally spaced
abscissae with unit weights), P = Q at degree 1 with averaging knots (a horizontal
segment), and symmetric data with equal weights.  Every value the reference puts
below 1e-40 must be the exact "0" in JSON, and every other value must agree digit
for digit; a value symnurbs writes as "0" must be below 1e-40 in the reference."""

from __future__ import annotations

import contextlib
import io
import json
import random
from fractions import Fraction as F

import mpmath
import pytest

import reference
from observe import forbid_exact_decisions, replace
from symnurbs import cli, interpolate
from symnurbs.construction.structure import affine_relations, blossom, polynomial_fit
from symnurbs.construction.symmetry import find_reversal
from test_json_vs_reference import DIGITS, ref_decimal

TINY = mpmath.mpf("1e-40")
OPTIONS = [(h, u, w) for h in ("uniform", "chord", "centripetal") for u in ("uniform", "average", "centroid")
           for w in ("unit", "centroid")]


def run_json(points, degree, parametrization, knots, weights, tmp_path, *extra):
    path = tmp_path / "points.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in points]))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(["interpolate", str(path), "--degree", str(degree), "--param", parametrization,
                           "--knots", knots, "--weights", weights, "--format", "json", "--digits", str(DIGITS),
                           *extra])
    assert status == 0, err.getvalue()
    return json.loads(out.getvalue())


def same(ours: dict, theirs) -> int:
    """Whether a JSON number agrees with the reference; 1 for a zero (exact "0")."""
    if abs(theirs) < TINY:
        assert ours == {"exact": "0", "decimal": "0"}, (ours, theirs)
        return 1
    assert ours["exact"] != "0" and ours["decimal"] != "0", (ours, theirs)
    assert F(ours["decimal"]) == F(ref_decimal(theirs)), (ours, theirs)
    return 0


def compare(data, ref) -> int:
    """Every control point and coefficient against the reference; the number of zeros."""
    zeros = 0
    with mpmath.workdps(60):
        for p, q in zip(data["control_points"], ref["control_points"], strict=True):
            zeros += sum(same(a, b) for a, b in zip(p, q, strict=True))
        for piece, theirs in zip(data["coordinates"], ref["coordinates"], strict=True):
            zeros += sum(same(a, b) for a, b in zip(piece["denominator"], theirs["denominator"], strict=True))
            for num, ref_num in zip(piece["numerators"], theirs["numerators"], strict=True):
                zeros += sum(same(a, b) for a, b in zip(num, ref_num, strict=True))
    return zeros


def check(points, degree, parametrization, knots, weights, tmp_path) -> int:
    ref = reference.reference_curve(points, degree, parametrization, knots, weights, dps=50)
    return compare(run_json(points, degree, parametrization, knots, weights, tmp_path), ref)


# -- the pieces, exactly ---------------------------------------------------------------

def test_affine_relations_of_the_data():
    constant = [(F(0), F(1), F(2)), (F(1), F(3), F(2)), (F(2), F(5), F(2))]
    assert affine_relations(constant) == ({2: F(2)}, {1: ({0: F(2)}, F(1))})
    plane = [(F(0), F(0), F(0)), (F(1), F(0), F(1)), (F(0), F(1), F(2)), (F(3), F(3), F(9))]
    assert affine_relations(plane) == ({}, {2: ({0: F(1), 1: F(2)}, F(0))})
    assert affine_relations([(F(0), F(0)), (F(1), F(0)), (F(0), F(1))]) == ({}, {})


def test_polynomial_fit_and_blossom():
    hs = [F(i, 5) for i in range(6)]
    assert polynomial_fit(hs, [F(i * i + 3 * i - 2) for i in range(6)], 3) == (F(-2), F(15), F(25))
    assert polynomial_fit(hs, [F(i**3) for i in range(6)], 2) is None
    assert polynomial_fit(hs, [F(7)] * 6, 2) == (F(7),)
    # the blossom of 11u is 11 times the Greville abscissa; of u² at (a, b) it is a·b
    assert blossom([F(0), F(11)], [F(1, 3), F(1, 2), F(2, 3)], F(1)) == F(11, 2)
    assert blossom([F(0), F(0), F(1)], [F(1, 3), F(3, 4)], F(1)) == F(1, 4)


# -- polynomial precision: equally spaced x, unit weights, every knot vector --------------

WAVE = [(i, F(round(3000 * mpmath.sin(0.7 * i))) / 1000) for i in range(12)]


@pytest.mark.parametrize("knots", ["uniform", "average", "centroid"])
@pytest.mark.parametrize("degree", [1, 2, 3])
def test_equally_spaced_abscissae(knots, degree, tmp_path):
    points = WAVE[:8]
    data = run_json(points, degree, "uniform", knots, "unit", tmp_path)
    ref = reference.reference_curve(points, degree, "uniform", knots, "unit", dps=50)
    compare(data, ref)
    for piece in data["coordinates"]:  # x(u) = 7u on every span
        x = piece["numerators"][0]
        assert x[1] == {"exact": "7", "decimal": "7.00000000000"}
        assert all(c == {"exact": "0", "decimal": "0"} for k, c in enumerate(x) if k != 1)


def test_issue_20_wave_at_12_points(tmp_path):
    """The minimal case of issue 20: 12 points x_i = i, degree 3, uniform parameters,
    centroid knots, unit weights (undecided after 42 s before): x(u) = 11u."""
    data = run_json(WAVE, 3, "uniform", "centroid", "unit", tmp_path)
    ref = reference.reference_curve(WAVE, 3, "uniform", "centroid", "unit", dps=50)
    assert compare(data, ref) >= 3 * len(data["coordinates"])
    assert all(piece["numerators"][0][1]["exact"] == "11" for piece in data["coordinates"])


# -- affine relations in 3-D with every option --------------------------------------------

SHAPES = {
    "constant": [(0, 0, 5), (3, 1, 5), (4, 5, 5), (F(13, 2), 3, 5), (9, 7, 5), (10, 2, 5)],
    "collinear": [(1 + 2 * t, 2 - t, 3 * t) for t in (F(0), F(1, 3), F(3, 2), F(2), F(17, 5), F(5))],
    "coplanar": [(x, y, 2 * x - 3 * y + 1) for x, y in [(0, 0), (3, 1), (4, 5), (F(13, 2), 3), (9, 7), (10, 2)]],
}


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_affine_relations_in_3d_with_every_option(shape, tmp_path):
    points = SHAPES[shape]
    for parametrization, knots, weights in OPTIONS:
        try:
            ref = reference.reference_curve(points, 2, parametrization, knots, weights, dps=50)
        except ValueError:
            continue  # a singular system or a zero weight: refused by both (test_json_vs_reference)
        compare(run_json(points, 2, parametrization, knots, weights, tmp_path), ref)


def test_a_blossom_on_irrational_knots_that_is_zero(tmp_path, monkeypatch):
    """x_i = i - 4 on mirrored data (centroid knots mirrored, irrational): the middle
    control point's x is the blossom of 8u - 4 at knots averaging 1/2, exactly 0 --
    decided on its exact value, not by a bound."""
    ys = [0, 2, F(7, 2), 1, 3, 1, F(7, 2), 2, 0]
    points = [(i - 4, y) for i, y in enumerate(ys)]
    with monkeypatch.context() as patch:
        replace(patch, find_reversal, lambda *args, **kwargs: None)  # the structure alone, not the symmetry
        curve = interpolate(points, 3, "uniform", "centroid", "unit")
        forbid_exact_decisions(patch)
        middle = curve.control_points[4][0]
        assert middle.is_zero() is True and middle.decimal(15) == "0" and middle.exact == 0
        assert curve.control_points[3][0].is_zero() is False
    data = run_json(points, 3, "uniform", "centroid", "unit", tmp_path)
    assert data["control_points"][4][0] == {"exact": "0", "decimal": "0"}
    compare(data, reference.reference_curve(points, 3, "uniform", "centroid", "unit", dps=50))


# -- a seeded fuzz over structured shapes (run larger with STRUCTURE_FUZZ=N) ---------------

def structured_case(rng: random.Random):
    """Random data of a structured family, with random options."""
    count = rng.randint(4, 9)
    family = rng.choice(["constant", "collinear", "coplanar", "polynomial", "segment", "symmetric"])
    dims = 3 if family in ("coplanar",) else rng.choice([2, 3])
    def r():
        return F(rng.randint(-40, 40), rng.choice([1, 1, 2, 4, 5]))
    if family == "constant":
        c, k = r(), rng.randrange(dims)
        points = [tuple(c if d == k else r() for d in range(dims)) for _ in range(count)]
    elif family == "collinear":
        a, b = [r() for _ in range(dims)], [r() or 1 for _ in range(dims)]
        ts = sorted({F(rng.randint(0, 60), rng.choice([1, 3])) for _ in range(count)})
        points = [tuple(a[d] + t * b[d] for d in range(dims)) for t in ts]
    elif family == "coplanar":
        a, b, c = r(), r(), r()
        xy = [(r(), r()) for _ in range(count)]
        points = [(x, y, a * x + b * y + c) for x, y in xy]
    elif family == "polynomial":  # x_i a polynomial of degree <= 2 in i
        a, b, c = r(), r() or 1, F(rng.randint(-2, 2))
        points = [(a + b * i + c * i * i, *[r() for _ in range(dims - 1)]) for i in range(count)]
    elif family == "segment":
        points = [tuple(r() for _ in range(dims)) for _ in range(count)]
        k = rng.randrange(count - 1)
        points[k + 1] = (points[k + 1][0], points[k][1], *points[k + 1][2:])
    else:  # mirrored about x = c
        c = F(rng.randint(-3, 3))
        half = [tuple(r() for _ in range(dims)) for _ in range(count // 2)]
        mid = [(c, *[r() for _ in range(dims - 1)])] if count % 2 else []
        points = half + mid + [(2 * c - q[0], *q[1:]) for q in reversed(half)]
    degree = rng.randint(1, min(3, len(points) - 1))
    options = (rng.choice(["uniform", "chord", "centripetal"]), rng.choice(["uniform", "average", "centroid"]),
               rng.choice(["unit", "unit", "centroid"]))
    return family, points, degree, options


@pytest.mark.parametrize("seed", range(int(__import__("os").environ.get("STRUCTURE_FUZZ", "8"))))
def test_structured_fuzz_against_the_reference(seed, tmp_path):
    family, points, degree, (h, u, w) = structured_case(random.Random(seed))
    try:
        ref = reference.reference_curve(points, degree, h, u, w, dps=50)
    except ValueError:
        return  # refused by the reference (singular, a zero chord or weight): test_json_vs_reference's ground
    compare(run_json(points, degree, h, u, w, tmp_path), ref)
