"""`symnurbs interpolate --format json` against the independent 50-digit reference
(tests/reference.py) on random data: every number to 12 significant digits, digit
for digit, for degrees 2 and 3 and all nine knot/parameter combinations; singular
systems are singular for both."""

import contextlib
import io
import json
from fractions import Fraction

import mpmath
import pytest
import sympy
from hypothesis import given, settings

import reference
from symnurbs import cli
from symnurbs.kernel.real import decimal_of_fraction
from strategies import point_sets

DIGITS = 12
COMBINATIONS = [(h, u) for u in ("uniform", "average", "centroid") for h in ("uniform", "chord", "centripetal")]


def ref_decimal(value) -> str:
    """The reference value correctly rounded to DIGITS significant digits (its 50
    digits leave a tie out of reach for random data)."""
    exact_enough = Fraction(mpmath.nstr(value, 50, min_fixed=-mpmath.inf, max_fixed=mpmath.inf))
    return decimal_of_fraction(exact_enough, DIGITS)


def agree(ours: dict, theirs) -> bool:
    assert "abs_bound" not in ours  # every value is decided (issue 11)
    if ours["exact"] == "0" or ours["decimal"] == "0":
        return abs(theirs) < mpmath.mpf("1e-40")
    if ours["exact"] is not None:
        exact = sympy.sympify(ours["exact"])  # our own output, not user input
        assert abs(sympy.N(exact, 60) - sympy.Float(mpmath.nstr(theirs, 55), 60)) < sympy.Float(10) ** -40 * (1 + abs(exact))
    return Fraction(ours["decimal"]) == Fraction(ref_decimal(theirs))


def run_cli(points, degree, parametrization, knots, tmp_path):
    path = tmp_path / "points.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in points]))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main(["interpolate", str(path), "--degree", str(degree), "--param", parametrization,
                           "--knots", knots, "--format", "json", "--digits", str(DIGITS)])
    return status, out.getvalue(), err.getvalue()


def compare_all(data, ref):
    with mpmath.workdps(60):
        checks = [(data["parameters"], ref["parameters"]), (data["knots"], ref["knots"]),
                  (data["weights"], ref["weights"])]
        for ours, theirs in checks:
            assert len(ours) == len(theirs)
            assert all(agree(a, b) for a, b in zip(ours, theirs))
        for p, q in zip(data["control_points"], ref["control_points"]):
            assert all(agree(a, b) for a, b in zip(p, q))
        assert len(data["coordinates"]) == len(ref["coordinates"])
        for piece, ref_piece in zip(data["coordinates"], ref["coordinates"]):
            assert all(agree(a, b) for a, b in zip(piece["span"], ref_piece["span"]))
            assert all(agree(a, b) for a, b in zip(piece["denominator"], ref_piece["denominator"]))
            for num, ref_num in zip(piece["numerators"], ref_piece["numerators"]):
                assert all(agree(a, b) for a, b in zip(num, ref_num))


@pytest.mark.parametrize("degree", [2, 3])
@settings(max_examples=3, deadline=None)
@given(points=point_sets(min_points=5, max_points=9))
def test_json_agrees_with_the_reference(degree, points, tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("json")
    for parametrization, knots in COMBINATIONS:
        try:
            ref = reference.reference_curve(points, degree, parametrization, knots, dps=50)
        except ValueError as error:
            ref = error
        status, out, err = run_cli(points, degree, parametrization, knots, tmp_path)
        if isinstance(ref, ValueError):  # both refuse, for the same reason
            assert status == 2, (parametrization, knots, str(ref))
            if "Schoenberg" in str(ref):
                assert "Schoenberg–Whitney" in err
            continue
        assert status == 0, err
        compare_all(json.loads(out), ref)


def test_singular_centroid_case_agrees_with_reference(tmp_path):
    points = [(0, 0), (10, 0), (10, 1), (11, 1), (11, 2), (12, 2), (12, 3), (13, 3)]
    with pytest.raises(ValueError, match="Schoenberg"):
        reference.reference_curve(points, 3, "uniform", "centroid")
    status, out, err = run_cli(points, 3, "uniform", "centroid", tmp_path)
    assert status == 2 and "Schoenberg–Whitney" in err


def test_proven_zero_on_a_certified_path(tmp_path):
    """Q_0.z = 0 makes the constant numerator coefficient of z on the first span
    w_0·0 exactly: on the certified (chord) path it is a point interval, written
    as exact "0", and the reference agrees to its 50 digits."""
    points = [(112, -135, 0), (-62, Fraction(2, 3), Fraction(57, 4)), (Fraction(-37, 2), Fraction(2, 3), 25),
              (Fraction(-107, 4), Fraction(-129, 5), Fraction(42, 5)), (Fraction(25, 2), -110, Fraction(101, 2)),
              (Fraction(21, 2), Fraction(39, 2), Fraction(47, 10))]
    status, out, err = run_cli(points, 2, "chord", "uniform", tmp_path)
    assert status == 0, err
    data = json.loads(out)
    assert data["coordinates"][0]["numerators"][2][0] == {"exact": "0", "decimal": "0"}
    ref = reference.reference_curve(points, 2, "chord", "uniform", dps=50)
    with mpmath.workdps(60):
        assert abs(ref["coordinates"][0]["numerators"][2][0]) < mpmath.mpf("1e-40")
        compare_all(data, ref)
