"""Bad input at every public entry point: a specific SymnurbsError (a ValueError)
whose message names the problem and the offending value; CSV headers; a claim
that starts with a minus sign on the command line."""

import io
import re

import pytest
import sympy

import symnurbs
from symnurbs import (
    basis_functions,
    cli,
    interpolate,
    knot_vector,
    parameter_vector,
    quality,
    rational_basis_functions,
)
from symnurbs.errors import (
    DegreeError,
    EvaluationError,
    InputError,
    KnotVectorError,
    ParameterError,
    SymnurbsError,
    UnsupportedCurveError,
    WeightError,
)
from symnurbs.io.data_files import parse_points, read_points, read_table

SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 2)]
SPACE = [(0, 0, 0), (1, 2, 1), (3, 2, 0), (4, 0, 1)]


@pytest.fixture(scope="module")
def curve():
    return interpolate(SQUARE, degree=2, weights="unit")


@pytest.fixture(scope="module")
def space_curve():
    return interpolate(SPACE, degree=2)


CASES = [
    # interpolate
    ("degree 0", lambda: interpolate(SQUARE, degree=0), DegreeError, "at least 1, got 0"),
    ("bool degree", lambda: interpolate(SQUARE, degree=True), DegreeError, "boolean True"),
    ("string degree", lambda: interpolate(SQUARE, degree="3"), DegreeError, r"integer, got '3' of type str"),
    ("too few points", lambda: interpolate(SQUARE[:3], degree=3), DegreeError,
     r"degree 3 needs at least 4 points \(p\+1\), got 3; with 3 points use degree 1 or 2$"),
    ("two points", lambda: interpolate(SQUARE[:2], degree=2), DegreeError, "got 2; with 2 points use degree 1$"),
    ("four points", lambda: interpolate(SQUARE[:4], degree=5), DegreeError, "with 4 points use a degree from 1 to 3$"),
    ("one point", lambda: interpolate(SQUARE[:1], degree=3), DegreeError,
     "got 1; an interpolating curve needs at least 2 points"),
    ("points not a sequence", lambda: interpolate(5), InputError, "sequence of points, got 5"),
    ("weights length", lambda: interpolate(SQUARE, weights=[1, 1]), WeightError, "expected 5 weights .*got 2"),
    ("weights not a sequence", lambda: interpolate(SQUARE, weights=5), WeightError,
     "one of centroid, unit or a sequence of numbers, got 5 of type int"),
    ("weights None", lambda: interpolate(SQUARE, weights=None), WeightError, "got None"),
    ("weights dict", lambda: interpolate(SQUARE, weights={"a": 1}), WeightError, r"got \{'a': 1\} of type dict"),
    ("knots not a sequence", lambda: interpolate(SQUARE, knots=7), KnotVectorError, "got 7 of type int"),
    ("knots non-monotone", lambda: interpolate(SQUARE, degree=2, knots=[0, 0, 0, "2/3", "1/3", 1, 1, 1]),
     KnotVectorError, "must not decrease: u_3 = 2/3 > u_4 = 1/3"),
    ("parameters None", lambda: interpolate(SQUARE, parametrization=None), ParameterError,
     "one of uniform, chord, centripetal or a sequence of numbers, got None"),
    # basis_functions
    ("basis degree -1", lambda: basis_functions([0, 0, 1, 1], -1), DegreeError, "got -1"),
    ("basis bool degree", lambda: basis_functions([0, 0, 1, 1], True), DegreeError, "got True"),
    ("basis knots int", lambda: basis_functions(5, 1), KnotVectorError, "sequence of numbers, got 5 of type int"),
    ("basis knots string", lambda: basis_functions("0011", 1), KnotVectorError, "got the string '0011'"),
    ("basis knot text", lambda: basis_functions([0, 0, "x", 1], 1), KnotVectorError, "knot u_2 .*'x'"),
    ("basis knots non-monotone", lambda: basis_functions([0, 1, "1/2", 1], 1), KnotVectorError,
     "u_1 = 1 > u_2 = 1/2"),
    ("basis u outside", lambda: basis_functions([0, 0, 1, 1], 1)[0](2), KnotVectorError, "u = 2 is outside"),
    ("basis u text", lambda: basis_functions([0, 0, 1, 1], 1)[0]("abc"), InputError, "u must be .*'abc'"),
    ("basis u symbol", lambda: basis_functions([0, 0, 1, 1], 1)[0](sympy.Symbol("t")), EvaluationError,
     "exact real number, got t"),
    # rational_basis_functions
    ("rational weights length", lambda: rational_basis_functions([0, 0, 1, 1], 1, [1]), WeightError,
     "expected 2 weights .*got 1"),
    ("rational weights negative", lambda: rational_basis_functions([0, 0, 1, 1], 1, [1, -1]), WeightError,
     "positive, got w_1 = -1"),
    ("rational weights zero", lambda: rational_basis_functions([0, 0, 1, 1], 1, [0, 1]), WeightError,
     "positive, got w_0 = 0"),
    ("rational weight text", lambda: rational_basis_functions([0, 0, 1, 1], 1, ["x", 1]), WeightError,
     "weight w_0 .*'x'"),
    ("rational weight bool", lambda: rational_basis_functions([0, 0, 1, 1], 1, [True, 1]), WeightError,
     "boolean True"),
    ("rational weights int", lambda: rational_basis_functions([0, 0, 1, 1], 1, 5), WeightError, "got 5"),
    ("rational weight symbol", lambda: rational_basis_functions([0, 0, 1, 1], 1, [sympy.Symbol("a"), 1]),
     WeightError, "exact real number, got a"),
    # parameter_vector, knot_vector
    ("parameters of one point", lambda: parameter_vector([(0, 0)]), InputError, "at least 2 points, got 1"),
    ("parameters of text", lambda: parameter_vector([("a", 0), (1, 1)], "chord"), InputError, "Q_0 .*'a'"),
    ("parameters of None", lambda: parameter_vector(None), InputError, "got None"),
    ("knot vector degree 0", lambda: knot_vector(SQUARE, 0), DegreeError, "at least 1, got 0"),
    ("knot vector bool degree", lambda: knot_vector(SQUARE, True), DegreeError, "boolean True"),
    ("knot vector degree text", lambda: knot_vector(SQUARE, "2"), DegreeError, "got '2'"),
    ("knot vector degree too high", lambda: knot_vector(SQUARE, 9), DegreeError,
     "degree 9 needs at least 10 points .*got 5; with 5 points use a degree from 1 to 4"),
    ("averaging knots, parameters length", lambda: knot_vector(SQUARE, 2, "average", parameters=[0, 1]),
     ParameterError, "need 5 parameter values .*got 2"),
    ("polygon turning in 3-D", lambda: quality.polygon_turning_changes(SPACE), InputError, "3 coordinates"),
]


@pytest.mark.parametrize("name, call, error, message", CASES, ids=[c[0] for c in CASES])
def test_entry_point_errors(name, call, error, message):
    with pytest.raises(error, match=message) as info:
        call()
    assert isinstance(info.value, SymnurbsError) and isinstance(info.value, ValueError)


CURVE_CASES = [
    ("u above 1", lambda c: c(2), EvaluationError, r"u must lie in \[0, 1\], got 2"),
    ("u below 0", lambda c: c(sympy.Rational(-1, 3)), EvaluationError, "got -1/3"),
    ("u irrational outside", lambda c: c(sympy.sqrt(2)), EvaluationError, "got sqrt\\(2\\)"),
    ("u text", lambda c: c("abc"), InputError, "u must be .*'abc'"),
    ("u None", lambda c: c(None), InputError, "u must be a number, got None"),
    ("u bool", lambda c: c(True), InputError, "boolean True"),
    ("u nan", lambda c: c(float("nan")), InputError, "finite, got nan"),
    ("negative order", lambda c: c.derivative(0, -1), EvaluationError, "non-negative integer, got -1"),
    ("float order", lambda c: c.derivative(0, 1.0), EvaluationError, "got 1.0"),
    ("basis degree", lambda c: c.basis(-1), DegreeError, "got -1"),
]


@pytest.mark.parametrize("name, call, error, message", CURVE_CASES, ids=[c[0] for c in CURVE_CASES])
def test_curve_method_errors(name, call, error, message, curve):
    with pytest.raises(error, match=message):
        call(curve)


def test_curve_evaluates_good_input(curve):
    assert [v.exact for v in curve(0)] == [0, 0]
    assert [v.exact for v in curve("1")] == [0, 2]


def test_planar_only_metrics_refuse_3d_curves(space_curve):
    for function in (quality.curvature_numerators, quality.curvature_expressions):
        with pytest.raises(UnsupportedCurveError, match=f"{function.__name__}: .*planar .*dimension 3"):
            function(space_curve)
    assert quality.inflections(space_curve) is None  # documented: no inflection count off the plane


def test_exact_only_metrics_refuse_certified_curves():
    chord = symnurbs.thesis.curve("chord", "uniform")
    with pytest.raises(UnsupportedCurveError, match="certified decimals, not exact"):
        quality.curvature_expressions(chord)
    with pytest.raises(UnsupportedCurveError, match="certified decimals, not exact"):
        chord.coordinates()[0].expressions()


@pytest.mark.parametrize("function", ["measure", "arc_length", "bending_energy", "polygon_distance", "speed_range",
                                      "max_control_deviation", "inflections", "curvature_numerators"])
def test_metrics_refuse_what_is_not_a_curve(function):
    with pytest.raises(UnsupportedCurveError, match=f"{function} needs a Curve .*got None of type NoneType"):
        getattr(quality, function)(None)
    with pytest.raises(UnsupportedCurveError, match=r"got \[\(0, 0\), \(1, 0\).* of type list"):
        getattr(quality, function)(SQUARE)


# -- CSV headers -------------------------------------------------------------------------


@pytest.mark.parametrize("text, columns", [
    ("x,y\n0,0\n1,0\n1,1\n", ("x", "y")),
    ("x y z\n0 0 0\n1 0 2\n", ("x", "y", "z")),
    ("# measured points\n\n x ; y \n0;0\n1;0\n", ("x", "y")),
    ('"x","y"\n0,0\n1,0\n', ("x", "y")),
    ("0,0\n1,0\n", None),
])
def test_csv_header_is_recognised_and_skipped(text, columns, tmp_path):
    path = tmp_path / "points.csv"
    path.write_text(text)
    table = read_table(str(path))
    assert table.columns == columns
    assert read_points(str(path)) == table.rows
    assert all(len(row) == (len(columns) if columns else 2) for row in table.rows)
    assert table.rows[:2] == [["0"] * len(table.rows[0]), ["1", "0"] + ["2"] * (len(table.rows[0]) - 2)]


def test_numbers_only_files_are_unchanged():
    assert parse_points("0 0\n7/2, 1.5\n") == [["0", "0"], ["7/2", "1.5"]]
    assert read_table("-", stdin=io.StringIO("[[0, 1], [2, 3]]")) == (None, [["0", "1"], ["2", "3"]], ())


@pytest.mark.parametrize("text, message", [
    ("x,y\n0,0\nx,y\n1,1\n", r"line 3 of 'p.csv': coordinate 0 of Q_1 .*'x'"),
    ("0,0\nx,y\n1,1\n", r"line 2 of 'p.csv': coordinate 0 of Q_1 .*'x'"),
    ("x,1\n0,0\n", r"line 1 of 'p.csv': coordinate 0 of Q_0 .*'x'"),
    ("x,y\n0,0\n1,a\n", r"line 3 of 'p.csv': coordinate 1 of Q_1 .*'a'"),
    ("x,y\n0,0\n1,nan\n", r"line 3 of 'p.csv': .*finite, got 'nan'"),
    ("x,y\n0,0,0\n", r"line 2 of 'p.csv' has 3 coordinates, but the header on line 1 names 2 columns \(x, y\)"),
    ("# names\nx,y\n", "no data points in 'p.csv': only a header line"),
])
def test_csv_errors_name_the_line(text, message, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.csv").write_text(text)
    with pytest.raises(InputError, match=message):
        read_points("p.csv")


def test_cli_reads_a_header_from_a_file_and_from_stdin(tmp_path, capsys, monkeypatch):
    body = "0 0\n1 0\n1 1\n0 1\n0 2\n"
    path = tmp_path / "p.csv"
    path.write_text("# square\nx y\n" + body)
    assert cli.main(["interpolate", str(path), "--degree", "2"]) == 0
    with_header = capsys.readouterr().out
    monkeypatch.setattr("sys.stdin", io.StringIO("x,y\n" + body))
    assert cli.main(["interpolate", "-", "--degree", "2"]) == 0
    from_stdin = capsys.readouterr().out
    path.write_text(body)
    assert cli.main(["interpolate", str(path), "--degree", "2"]) == 0
    assert with_header == from_stdin == capsys.readouterr().out
    assert "Q_0 = " in with_header


def test_cli_non_numeric_line_after_header(tmp_path, capsys):
    path = tmp_path / "p.csv"
    path.write_text("x,y\n0,0\n1,0\nx,y\n")
    assert cli.main(["interpolate", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("symnurbs: error: line 4 of ") and "'x'" in err and "Traceback" not in err


@pytest.mark.parametrize("degree, hint", [("3", "with 3 points use degree 1 or 2"), ("2", None)])
def test_cli_too_few_points_says_which_degree_works(degree, hint, tmp_path, capsys):
    path = tmp_path / "p.csv"
    path.write_text("0 0\n1 1\n2 0\n")
    status = cli.main(["interpolate", str(path), "--degree", degree])
    captured = capsys.readouterr()
    if hint is None:
        assert status == 0
    else:
        assert status == 2 and captured.out == ""
        assert captured.err.strip() == (
            f"symnurbs: error: degree 3 needs at least 4 points (p+1), got 3; {hint}")


# -- check: a claim that starts with a minus sign ---------------------------------------

ID = "N[4,2]@[1/3,1/2]"
CLAIM = "-36u^2+30u-11/2"


@pytest.mark.parametrize("argv", [
    ["check", ID, CLAIM],
    ["check", ID, "--", CLAIM],
    ["check", ID, f"--claim={CLAIM}"],
    ["check", ID, "--claim", CLAIM],
    ["check", "--format", "text", ID, CLAIM, "--no-explain"],
    ["check", ID, CLAIM, "--decimals", "2"],
    ["check", "--deg", "3", ID, CLAIM],
])
def test_check_claim_with_a_leading_minus(argv, capsys):
    assert cli.main(argv) == 0
    out = capsys.readouterr().out
    assert f"claimed:  {CLAIM}" in out and "verdict:  exact" in out


def test_check_wrong_negative_claim_and_json(capsys):
    assert cli.main(["check", ID, "-36u^2+30u-5", "--format", "json", "--no-explain"]) == 1
    out = capsys.readouterr().out
    assert '"claim": "-36u^2+30u-5"' in out and '"verdict": "wrong"' in out


def test_check_negative_decimal_claim(capsys):
    assert cli.main(["check", "P[chord][4].x", "-7,01", "--decimals", "2"]) == 1
    assert "claimed:  -7,01" in capsys.readouterr().out


def test_check_two_claims_are_refused(capsys):
    assert cli.main(["check", ID, CLAIM, "--claim=3"]) == 2
    assert capsys.readouterr().err.strip() == f"symnurbs: error: two claims given: '{CLAIM}' and --claim='3'"


def test_check_options_still_work(capsys):
    assert cli.main(["check", "--list"]) == 0
    ids = capsys.readouterr().out.split()
    assert ID in ids and "w[8]" in ids
    assert cli.main(["check", "w[8]"]) == 0
    assert "sqrt(2)*7801^(1/4)/6 ≈ 2.21514" in capsys.readouterr().out  # the notation: ^, the decimal beside
    with pytest.raises(SystemExit) as info:
        cli.main(["check", ID, CLAIM, "--bogus"])
    assert info.value.code == 2
    assert re.search(r"unrecognized arguments: --bogus", capsys.readouterr().err)
    with pytest.raises(SystemExit) as info:
        cli.main(["check", ID, "-h"])
    assert info.value.code == 0
    assert "usage: symnurbs check" in capsys.readouterr().out
