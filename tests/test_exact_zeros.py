"""Values that vanish exactly on irrational paths (issue 11, item 1).

With equal weights the curve is a plain B-spline: the denominator of every span
is the constant w (Σ N_{i,p} = 1), R_{i,p} = N_{i,p}, and the homogeneous points
are w·P.  On chord-length or centripetal parameters and centroid knots the
values are certified decimals, and a value that is exactly zero (by partition of
unity, by symmetry of the data, on collinear data) can never be separated from
zero by intervals: it is decided exactly and is then the exact 0 everywhere.

The grid runs every data set × degree × parametrization × knots × weights
through the CLI (text and JSON, exit 0, no ``abs_bound``) and through the API
against the independent 50-digit reference (tests/reference.py)."""

import contextlib
import io
import itertools
import json
from fractions import Fraction

import mpmath
import pytest
import sympy

import reference
from symnurbs import cli, interpolate
from symnurbs.errors import SingularSystemError
from symnurbs.kernel.real import decimal_of_fraction

DIGITS = 12
DATA = {
    "general": [(0, 0), (1, 2), (3, 1), (4, 0), (5, 3)],
    "symmetric": [(0, 0), (1, 1), (3, 1), (4, 0)],
    "collinear": [(0, 0), (1, 2), (3, 6), (4, 8), (6, 12)],
    "3d": [(0, 0, 0), (1, 2, 1), (3, 1, 2), (4, 0, 0), (5, 3, 1)],
}
PARAMETRIZATIONS = ("uniform", "chord", "centripetal")
KNOTS = ("uniform", "average", "centroid")
CASES = [(name, p) for name, points in DATA.items() for p in range(1, min(3, len(points) - 1) + 1)]


def _weights(kind, count):
    return [3] * count if kind == "explicit" else kind


def _cli(path, degree, h, u, w, fmt):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(["interpolate", str(path), "--degree", str(degree), "--param", h, "--knots", u,
                           "--weights", w, "--format", fmt, "--digits", str(DIGITS)])
    return status, out.getvalue(), err.getvalue()


def _numbers(tree):
    if isinstance(tree, dict) and "decimal" in tree:
        yield tree
    elif isinstance(tree, dict):
        for value in tree.values():
            yield from _numbers(value)
    elif isinstance(tree, list):
        for value in tree:
            yield from _numbers(value)


def _reference(points, degree, h, u, w):
    try:
        return reference.reference_curve(points, degree, h, u, weights=w, dps=40)
    except ValueError as error:
        return error


def _ref_decimal(value) -> str:
    return decimal_of_fraction(Fraction(mpmath.nstr(value, 40, min_fixed=-mpmath.inf, max_fixed=mpmath.inf)),
                               DIGITS)


def _agree(ours, theirs, where):
    """Our value and the reference's agree to DIGITS digits; an exact zero is
    zero in the reference, and a reference zero is an exact zero of ours."""
    if abs(theirs) < mpmath.mpf("1e-30"):
        assert ours.is_zero() and ours.exact == 0 and ours.decimal(DIGITS) == "0", where
        return
    assert ours.is_zero() is not True, where
    assert Fraction(ours.decimal(DIGITS)) == Fraction(_ref_decimal(theirs)), (where, ours.decimal(DIGITS), theirs)


@pytest.mark.parametrize("name, degree", CASES)
def test_cli_grid_prints_every_value(name, degree, tmp_path):
    path = tmp_path / "points.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in DATA[name]]))
    for h, u, w in itertools.product(PARAMETRIZATIONS, KNOTS, ("centroid", "unit")):
        status, out, err = _cli(path, degree, h, u, w, "json")
        if status != 0:  # only a singular system may refuse, and the reference agrees
            assert "Schoenberg–Whitney" in err, (h, u, w, err)
            assert isinstance(_reference(DATA[name], degree, h, u, w), ValueError)
            continue
        assert "abs_bound" not in out
        data = json.loads(out)
        for num in _numbers(data):
            assert num["decimal"], num
            if num["decimal"] == "0":
                assert num["exact"] == "0", num
        if w == "unit":
            for piece in data["coordinates"]:
                assert [c["exact"] for c in piece["denominator"]] == ["1"] + ["0"] * degree
        status, text, err = _cli(path, degree, h, u, w, "text")
        assert status == 0 and "cannot separate" not in err, (h, u, w, err)


@pytest.mark.parametrize("name, degree", CASES)
def test_api_grid_agrees_with_the_reference(name, degree):
    points = DATA[name]
    n = len(points)
    for h, u, w in itertools.product(PARAMETRIZATIONS, KNOTS, ("centroid", "unit", "explicit")):
        ref = _reference(points, degree, h, u, [3] * n if w == "explicit" else w)
        try:
            curve = interpolate(points, degree, h, u, _weights(w, n))
        except SingularSystemError:
            assert isinstance(ref, ValueError), (h, u, w)
            continue
        assert not isinstance(ref, ValueError), (h, u, w, ref)
        case = (name, degree, h, u, w)
        with mpmath.workdps(50):
            for i, (ours, theirs) in enumerate(zip(curve.control_points, ref["control_points"])):
                for d, (a, b) in enumerate(zip(ours, theirs)):
                    _agree(a, b, (case, "P", i, d))
                for d, (a, b) in enumerate(zip(curve.homogeneous_control_points[i], theirs)):
                    _agree(a, b * ref["weights"][i], (case, "wP", i, d))
            pieces = curve.coordinates()
            assert len(pieces) == len(ref["coordinates"])
            for s, (piece, theirs) in enumerate(zip(pieces, ref["coordinates"])):
                for e, (a, b) in enumerate(zip(piece.denominator, theirs["denominator"])):
                    _agree(a, b, (case, "den", s, e))
                for d, (num, ref_num) in enumerate(zip(piece.numerators, theirs["numerators"])):
                    for e, (a, b) in enumerate(zip(num, ref_num)):
                        _agree(a, b, (case, "num", s, d, e))
        if w != "centroid":
            _check_equal_weights(curve, 3 if w == "explicit" else 1)


def _check_equal_weights(curve, w):
    """A B-spline: denominators (w, 0, ..., 0) exactly, R(H) = N(H), w·P."""
    for piece in curve.coordinates():
        assert piece.denominator[0].exact == w
        assert all(c.is_zero() and c.exact == 0 for c in piece.denominator[1:])
    for r_row, n_row in zip(curve.rational_matrix, curve.basis_matrix):
        for r, b in zip(r_row, n_row):
            assert r.decimal(DIGITS) == b.decimal(DIGITS)
            assert (r.is_zero() is True) == (b.is_zero() is True)
    for hp, p in zip(curve.homogeneous_control_points, curve.control_points):
        for a, b in zip(hp, p):  # the values themselves are checked against the reference
            assert (a.is_zero() is True) == (b.is_zero() is True)


def test_equal_irrational_weights_are_a_b_spline():
    """A rectangle: every centroid weight is 5^(1/4); on centripetal parameters
    the path is certified, and the denominators are exactly (5^(1/4), 0, 0)."""
    points = [(0, 0), (4, 0), (4, 2), (0, 2)]
    curve = interpolate(points, 2, "centripetal", "uniform", "centroid")
    assert not curve.is_exact
    w = sympy.Pow(5, sympy.Rational(1, 4))
    for piece in curve.coordinates():
        assert sympy.simplify(piece.denominator[0].exact - w) == 0
        assert all(c.exact == 0 for c in piece.denominator[1:])
    ref = reference.reference_curve(points, 2, "centripetal", "uniform", dps=40)
    with mpmath.workdps(50):
        for ours, theirs in zip(curve.control_points, ref["control_points"]):
            for a, b in zip(ours, theirs):
                _agree(a, b, "rectangle")
        for piece, theirs in zip(curve.coordinates(), ref["coordinates"]):
            for num, ref_num in zip(piece.numerators, theirs["numerators"]):
                for a, b in zip(num, ref_num):
                    _agree(a, b, "rectangle")


def test_the_issue_command(tmp_path):
    path = tmp_path / "points.csv"
    path.write_text("0,0\n1,2\n3,1\n4,0\n5,3\n")
    for fmt in ("text", "json"):
        status, out, err = _cli(path, 3, "chord", "average", "unit", fmt)
        assert status == 0, err
    data = json.loads(_cli(path, 3, "chord", "average", "unit", "json")[1])
    assert data["coordinates"][0]["denominator"][1] == {"exact": "0", "decimal": "0"}


def test_symmetric_zero_is_decided_exactly():
    """Data symmetric about x = 2: a numerator coefficient vanishes by symmetry
    on the chord path with centroid weights, which intervals cannot see."""
    curve = interpolate(DATA["symmetric"], 3, "chord", "uniform", "centroid")
    zeros = [c for piece in curve.coordinates() for num in piece.numerators for c in num if c.is_zero()]
    assert zeros and all(c.exact == 0 and c.decimal(15) == "0" and c.exact_text() == "0" for c in zeros)
