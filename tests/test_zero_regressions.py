"""The minimal cases of issue 26 (items 1, 4, 5, 7) and the out-of-reach decision of
issue 20 item 3, through the command line against the independent reference
(tests/reference.py).

* Undecided zeros of three more kinds, each now fixed by the data's structure
  (construction/structure.py, construction/symmetry.py), not by a search: a
  horizontal segment at degree 1, equal chords in 3-D at degree 1 (centripetal,
  centroid knots), point symmetry about C != 0 at degree 4 and mirrored data about
  x = 1 at degree 2 with 15 and 21 points (unit weights: den_e = 0 for e >= 1).
* Rounding ties: a value exactly on a rounding boundary is the exact question
  x - t = 0, then ties to even.
* A decision out of reach (forced here by switching every exact decision off)
  still gives the whole output, that value flagged and named.
* The zero centroid weight of point-symmetric data with an odd number of points:
  a refusal that says what to do."""

from __future__ import annotations

import contextlib
import io
import json
from fractions import Fraction as F

import mpmath
import pytest

import reference
import symnurbs.construction.values as values
import symnurbs.construction.zeros as zeros
from symnurbs import cli, interpolate
from symnurbs.kernel.real import UndecidedZero
from observe import forbid, forbid_exact_decisions, public_value
from symnurbs.construction.exact_solve import root_sum_construction
from test_structural_zeros import check, compare, run_json

ZERO = {"exact": "0", "decimal": "0"}


def run(args, tmp_path, points):
    path = tmp_path / "points.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in points]))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli.main([args[0], str(path), *args[1:]])
    return status, out.getvalue(), err.getvalue()


def forced_zero(points, degree, h, u, w, where, monkeypatch) -> bool:
    """Whether the structure (not a search) fixes the public value at ``where`` to 0:
    it is the rational 0 before any question is asked of it, and stays so with
    every exact zero decision forbidden."""
    curve = interpolate(points, degree, h, u, w)
    forbid_exact_decisions(monkeypatch)
    value = public_value(curve, where)
    return value.fraction == 0 and value.is_zero() is True and value.decimal(15) == "0"


# -- issue 26 item 4 ---------------------------------------------------------------------

SEGMENT = [(0, 0), (6, 2), (9, 1), (12, 1), (13, 5), (19, 6), (22, 2), (25, 5)]  # Q_2, Q_3: y = 1


@pytest.mark.parametrize("h", ["chord", "centripetal"])
def test_horizontal_segment_at_degree_1(h, tmp_path, monkeypatch):
    status, out, err = run(["interpolate", "--degree", "1", "--param", h, "--knots", "average", "--weights", "unit",
                            "--format", "json", "--digits", "12"], tmp_path, SEGMENT)
    assert status == 0 and err == ""  # every value decided: no warning
    data = json.loads(out)
    compare(data, reference.reference_curve(SEGMENT, 1, h, "average", "unit", dps=50))
    assert data["coordinates"][2]["numerators"][1][1] == ZERO  # y is constant on the span from Q_2 to Q_3
    assert forced_zero(SEGMENT, 1, h, "average", "unit", ("numerator", 2, 1, 1), monkeypatch)
    # with centroid weights the span's y is 1·den there: tied to the denominator
    check(SEGMENT, 1, h, "average", "centroid", tmp_path)


EQUAL_CHORDS = [(2 * i, *((0, 0), (2, 1))[i % 2]) for i in range(10)]  # every chord (2, ±2, ±1): length 3


def test_equal_chords_in_3d_at_degree_1(tmp_path, monkeypatch):
    data = run_json(EQUAL_CHORDS, 1, "centripetal", "centroid", "unit", tmp_path)
    compare(data, reference.reference_curve(EQUAL_CHORDS, 1, "centripetal", "centroid", "unit", dps=50))
    # x_i = 2i in uniform parameters: x(u) = 18u, its constant coefficients 0 on every span
    assert all(piece["numerators"][0][0] == ZERO for piece in data["coordinates"])
    assert forced_zero(EQUAL_CHORDS, 1, "centripetal", "centroid", "unit", ("numerator", 3, 0, 0), monkeypatch)


HALF = [(0, 0), (1, 3), (3, 1), (2, 5)]
POINT_SYMMETRIC = HALF + [(1, 2)] + [(2 - x, 4 - y) for x, y in reversed(HALF)]  # about C = (1, 2)


def test_point_symmetry_about_a_centre_at_degree_4(tmp_path, monkeypatch):
    data = run_json(POINT_SYMMETRIC, 4, "chord", "average", "unit", tmp_path)
    compare(data, reference.reference_curve(POINT_SYMMETRIC, 4, "chord", "average", "unit", dps=50))
    middle = len(data["coordinates"]) // 2  # 2·a_4 = t·den_4 and den_4 = 0 with equal weights
    assert data["coordinates"][middle]["numerators"][0][4] == ZERO
    assert data["coordinates"][middle]["numerators"][1][4] == ZERO
    assert forced_zero(POINT_SYMMETRIC, 4, "chord", "average", "unit", ("numerator", middle, 1, 4), monkeypatch)


def mirrored_about_x_1(count):
    half = [(-k - (k * 7) % 5, (k * k * 3) % 10) for k in range(count // 2)]
    middle = [(1, 4)] if count % 2 else []
    return half + middle + [(2 - x, y) for x, y in reversed(half)]


@pytest.mark.parametrize("count", [15, 21])
def test_mirrored_about_x_1_at_degree_2(count, tmp_path, monkeypatch):
    points = mirrored_about_x_1(count)
    data = run_json(points, 2, "chord", "average", "unit", tmp_path)
    compare(data, reference.reference_curve(points, 2, "chord", "average", "unit", dps=50))
    middle = len(data["coordinates"]) // 2  # x(1-u) + x(u) = 2: the u² coefficient of x is 0
    assert data["coordinates"][middle]["numerators"][0][2] == ZERO
    assert forced_zero(points, 2, "chord", "average", "unit", ("numerator", middle, 0, 2), monkeypatch)


# decimal data mirrored about x = 1 (random, seeds 100 and 101): before the equal-weight
# rows of the symmetry, both ended in "cannot separate the value from zero" after 65 and 53 s
MIRRORED_15 = [("-19.02", "8.66"), ("-18.36", "-0.88"), ("-17.01", "-0.9"), ("-4.99", "-1.33"), ("-4.2", "4.11"), ("-3.6", "0.66"), ("-0.58", "-3.29"), ("1", "-3.81"), ("2.58", "-3.29"), ("5.6", "0.66"), ("6.2", "4.11"), ("6.99", "-1.33"), ("19.01", "-0.9"), ("20.36", "-0.88"), ("21.02", "8.66")]
MIRRORED_21 = [("-18.56", "-6.13"), ("-18.18", "5.4"), ("-15.65", "9.42"), ("-15.6", "-5.57"), ("-14.09", "3.85"), ("-13.32", "2.75"), ("-12.49", "-0.57"), ("-10.42", "3.27"), ("-8.09", "-6.1"), ("-0.21", "8.48"), ("1", "-1.92"), ("2.21", "8.48"), ("10.09", "-6.1"), ("12.42", "3.27"), ("14.49", "-0.57"), ("15.32", "2.75"), ("16.09", "3.85"), ("17.6", "-5.57"), ("17.65", "9.42"), ("20.18", "5.4"), ("20.56", "-6.13")]


@pytest.mark.parametrize("points", [MIRRORED_15, MIRRORED_21], ids=["15", "21"])
def test_mirrored_decimal_data_about_x_1(points, tmp_path):
    points = [(F(x), F(y)) for x, y in points]
    assert len(points) in (15, 21) and all(F(2) - x == y[0] for (x, _), y in zip(points, reversed(points)))
    data = run_json(points, 2, "chord", "average", "unit", tmp_path)
    compare(data, reference.reference_curve(points, 2, "chord", "average", "unit", dps=50))
    middle = len(data["coordinates"]) // 2
    assert data["coordinates"][middle]["numerators"][0][2] == ZERO


# -- issue 26 item 1: rounding ties ------------------------------------------------------

TIE = [(0, "2.125"), (1, 3), (3, "2.125"), (4, 5)]
TIE_POINTS = [(F(x), F(y)) for x, y in TIE]


def test_tie_in_interpolate_and_latex(tmp_path):
    status, out, err = run(["interpolate", "--degree", "1", "--param", "chord", "--knots", "average",
                            "--weights", "unit", "--digits", "3"], tmp_path, TIE_POINTS)
    assert status == 0, err
    assert "P_2 = [3; 17/8]" in out  # P = Q at degree 1 with averaging knots
    status, out, err = run(["latex", "--degree", "1", "--param", "chord", "--knots", "average",
                            "--weights", "unit"], tmp_path, TIE_POINTS)
    assert status == 0, err


def test_tie_decided_exactly_without_the_structure(tmp_path, monkeypatch):
    """With the structure switched off, P_2.y = 17/8 arrives as a certified value
    whose enclosures straddle the tie 2.125: decided as the exact question
    P_2.y - 2.125 = 0 (one transposed solve), then rounded to even: 2.12."""
    monkeypatch.setattr(zeros, "_by_structure", lambda numbers, ref, kind: None)
    status, out, err = run(["interpolate", "--degree", "1", "--param", "chord", "--knots", "average",
                            "--weights", "unit", "--digits", "3"], tmp_path, TIE_POINTS)
    assert status == 0, err
    assert "P_1 ≈ [1.00; 3.00]" in out and "P_2 ≈ [3.00; 2.12]" in out  # certified decimals, marked ≈
    status, out, err = run(["latex", "--degree", "1", "--param", "chord", "--knots", "average",
                            "--weights", "unit"], tmp_path, TIE_POINTS)
    assert status == 0, err
    assert r"\left[3.00; 2.12\right]" in out
    curve = interpolate(TIE_POINTS, 1, "chord", "average", "unit")
    assert curve.control_points[2][1].decimal_places(2) == "2.12"
    assert curve.control_points[2][1].fraction == F(17, 8)  # the tie, proven
    assert curve.control_points[1][1].decimal(1) == "3."  # a certified decimal, marked by its point


# -- issue 20 item 3: a decision out of reach ---------------------------------------------

@pytest.fixture
def out_of_reach(monkeypatch):
    """Every exact decision switched off: the structure, symmetry, the value's own
    test and the whole curve's exact construction."""
    monkeypatch.setattr(zeros, "_by_structure", lambda numbers, ref, kind: None)
    monkeypatch.setattr(zeros, "_by_symmetry", lambda numbers, ref, kind: None)
    monkeypatch.setattr(zeros, "is_zero_exactly", lambda inputs, ref, offset=None: None)
    monkeypatch.setattr(values.CertifiedNumbers, "exact_construction", property(lambda self: None))


def test_out_of_reach_still_prints_everything(out_of_reach, tmp_path):
    args = ["--degree", "1", "--param", "chord", "--knots", "average", "--weights", "unit"]
    status, out, err = run(["interpolate", *args, "--format", "json", "--digits", "12"], tmp_path, SEGMENT)
    assert status == 0, err
    assert "symnurbs: warning:" in err and "zero not proven" in err  # said on stderr too
    data = json.loads(out)
    flagged = data["coordinates"][2]["numerators"][1][1]
    assert flagged["zero_not_proven"] is True and flagged["exact"] is None
    assert flagged["decimal"] == "0.000000000000" and F(flagged["decimal"]) == 0
    assert F(flagged["abs_bound"]) <= F(1, 10**150)
    ref = reference.reference_curve(SEGMENT, 1, "chord", "average", "unit", dps=50)
    flags = 0
    with mpmath.workdps(60):  # each flagged value within its bound; then compared as the zero it is
        for piece, theirs in zip(data["coordinates"], ref["coordinates"], strict=True):
            for num, ref_num in zip(piece["numerators"], theirs["numerators"], strict=True):
                for e, (ours, value) in enumerate(zip(num, ref_num, strict=True)):
                    if ours.get("zero_not_proven"):
                        assert abs(value) < max(mpmath.mpf(ours["abs_bound"]), mpmath.mpf("1e-40"))  # the reference: 50 digits
                        num[e], flags = ZERO, flags + 1
    assert flags >= 1
    compare(data, ref)  # every other value is there and right
    status, out, err = run(["interpolate", *args, "--digits", "12"], tmp_path, SEGMENT)
    assert status == 0, err
    assert "0.000000000000 (|x| < 1e-" in out and "zero not proven)" in out
    assert "symnurbs: warning:" in err


def test_out_of_reach_names_the_value(out_of_reach):
    curve = interpolate(SEGMENT, 1, "chord", "average", "unit")
    value = curve.coordinates()[2].numerators[1][1]
    with pytest.raises(UndecidedZero, match=r"the u\^1 coefficient of the numerator of y\(u\) on span 2: "
                                            "cannot separate the value from zero"):
        value.decimal(15)


# -- issue 26 item 7: zero centroid weights ----------------------------------------------

def test_zero_centroid_weight_says_what_to_do(tmp_path):
    points = [(0, 0), (1, 3), (2, 1), (3, -1), (4, 2)]  # point-symmetric about Q_2 = T
    status, out, err = run(["interpolate"], tmp_path, points)
    assert status == 2 and "Traceback" not in err
    assert "zero weight: Q_2 = [2, 1] is the centroid T" in err
    assert "--weights unit" in err and "explicit" in err
    status, out, err = run(["interpolate", "--weights", "unit", "--format", "json"], tmp_path, points)
    assert status == 0, err


# -- issue 26 item 5: explain never writes an undecided value as a number it is not ------

EXPLAIN = ["y(u)@2", "--degree", "1", "--param", "chord", "--knots", "average", "--weights", "unit"]


def explain(tmp_path, fmt):
    path = tmp_path / "points.json"
    path.write_text(json.dumps([[str(c) for c in q] for q in SEGMENT]))
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
        status = cli.main(["explain", EXPLAIN[0], "--data", str(path), *EXPLAIN[1:], "--format", fmt])
    assert status == 0
    return out.getvalue()


def _numbers(node):
    if isinstance(node, dict):
        if isinstance(node.get("decimal"), str):
            yield node
        for v in node.values():
            yield from _numbers(v)
    elif isinstance(node, list):
        for v in node:
            yield from _numbers(v)


def test_explain_flags_an_undecided_value(out_of_reach, tmp_path):
    data = json.loads(explain(tmp_path, "json"))
    numbers = list(_numbers(data))
    assert not any("not" in n["decimal"] for n in numbers)  # no "decimal" is prose
    flagged = [n for n in numbers if n.get("zero_not_proven")]
    assert flagged and all(F(n["decimal"]) == 0 and n["exact"] is None and n["abs_bound"] for n in flagged)
    text = explain(tmp_path, "text")
    assert "zero not proven)]u + 1.00000" in text.split("value:")[-1]  # the term is kept, flagged
    latex = explain(tmp_path, "latex")
    assert r"\text{0.000000 ($|x| < 10^{-" in latex


def test_tie_of_a_deferred_value_without_the_structure(monkeypatch):
    """Rational parameters and knots with centroid weights (fourth roots): P_2.y =
    17/8 is a deferred value whose enclosures straddle 2.125; its own exact test of
    P_2.y - 17/8 = 0 decides it without the whole curve's exact form."""
    monkeypatch.setattr(zeros, "_by_structure", lambda numbers, ref, kind: None)
    forbid(monkeypatch, root_sum_construction, "the whole curve's exact form was built for a tie")
    curve = interpolate(TIE_POINTS, 1, "uniform", "uniform", "centroid")
    value = curve.control_points[2][1]
    assert value.decimal(3) == "2.12" and value.decimal_places(2) == "2.12"
    assert value.fraction == F(17, 8)
    ref = reference.reference_curve(TIE_POINTS, 1, "uniform", "uniform", "centroid", dps=50)
    with mpmath.workdps(60):
        assert abs(ref["control_points"][2][1] - mpmath.mpf(17) / 8) < mpmath.mpf("1e-40")
