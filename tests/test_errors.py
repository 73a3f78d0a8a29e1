"""Every input error: a specific ValueError subclass whose message names the
problem and the value, and the CLI's exit status 2 with that message on stderr."""

import json
import subprocess
import sys

import pytest

import symnurbs
from symnurbs import cli
from symnurbs.errors import (
    DegenerateDataError,
    DegreeError,
    InputError,
    KnotVectorError,
    MethodError,
    ParameterError,
    SingularSystemError,
    SymnurbsError,
    WeightError,
)

SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 2)]
UNEVEN = [(0, 0), (10, 0), (10, 1), (11, 1), (11, 2), (12, 2), (12, 3), (13, 3)]

API_CASES = [
    ("empty", dict(points=[]), InputError, "no data points"),
    ("too few", dict(points=[(0, 0), (1, 1)], degree=3), DegreeError, r"needs at least 4 points \(p\+1\), got 2"),
    ("degree 0", dict(points=SQUARE, degree=0), DegreeError, "at least 1, got 0"),
    ("degree float", dict(points=SQUARE, degree=2.5), DegreeError, "integer, got 2.5"),
    ("ragged", dict(points=[(0, 0), (1, 2, 3), (2, 0)], degree=1), InputError, r"ragged data: Q_1 has 3 coordinates"),
    ("1-D", dict(points=[(0,), (1,)], degree=1), InputError, "at least 2 coordinates"),
    ("non-numeric", dict(points=[(0, 0), ("x", 1), (2, 0)], degree=1), InputError, r"coordinate 0 of Q_1 .*'x'"),
    ("nan", dict(points=[(0, 0), (float("nan"), 1), (2, 0)], degree=1), InputError, "must be finite, got nan"),
    ("inf", dict(points=[(0, 0), ("inf", 1), (2, 0)], degree=1), InputError, "must be finite, got 'inf'"),
    ("method", dict(points=SQUARE, parametrization="arc"), MethodError, "unknown parametrization 'arc'"),
    ("knots method", dict(points=SQUARE, knots="random"), MethodError, "unknown knot vector 'random'"),
    ("weights method", dict(points=SQUARE, weights="heavy"), MethodError, "unknown weighting 'heavy'"),
    ("zero chord", dict(points=[(0, 0), (1, 1), (1, 1), (2, 0), (3, 1)], parametrization="chord"),
     DegenerateDataError, r"zero chord: Q_1 and Q_2 are the same point \[1, 1\]"),
    ("zero chord centripetal", dict(points=[(0, 0), (0, 0), (1, 1), (2, 0), (3, 1)], parametrization="centripetal"),
     DegenerateDataError, "zero chord: Q_0 and Q_1"),
    ("all equal", dict(points=[(2, 3)] * 5), DegenerateDataError, r"all 5 points are equal to \[2, 3\]"),
    ("centroid point", dict(points=[(0, 0), (2, 0), (1, 0), (1, 1), (1, -1)]), DegenerateDataError,
     r"zero weight: Q_2 = \[1, 0\] is the centroid"),
    ("knots length", dict(points=SQUARE, degree=1, knots=[0, 0, 1, 1]), KnotVectorError, "expected 7 knots"),
    ("knots decreasing", dict(points=SQUARE, degree=1, knots=[0, 0, "1/2", "1/3", "2/3", 1, 1]),
     KnotVectorError, "must not decrease: u_2 = 1/2 > u_3 = 1/3"),
    ("knots unclamped", dict(points=SQUARE, degree=1, knots=[0, "1/4", "1/2", "1/2", "3/4", 1, 1]),
     KnotVectorError, "clamped on"),
    ("knots multiplicity", dict(points=SQUARE, degree=1, knots=[0, 0, "1/2", "1/2", "1/2", 1, 1]),
     KnotVectorError, "multiplicity 3, more than the degree 1"),
    ("knots text", dict(points=SQUARE, degree=1, knots=[0, 0, "a", "1/2", "3/4", 1, 1]), KnotVectorError, "'a'"),
    ("parameters length", dict(points=SQUARE, parametrization=[0, 1]), ParameterError, "expected 5 parameter values"),
    ("parameters range", dict(points=SQUARE, parametrization=[0, "1/4", "1/2", "3/4", 2]), ParameterError,
     "from h_0 = 0 to h_n = 1, got h_0 = 0 and h_n = 2"),
    ("parameters order", dict(points=SQUARE, parametrization=[0, "1/2", "1/4", "3/4", 1]), ParameterError,
     "increase strictly: h_1 = 1/2 >= h_2 = 1/4"),
    ("weights negative", dict(points=SQUARE, weights=[1, 1, -1, 1, 1]), WeightError, "positive, got w_2 = -1"),
    ("weights length", dict(points=SQUARE, weights=[1, 1]), WeightError, "expected 5 weights"),
    ("singular", dict(points=UNEVEN, degree=3, knots="centroid"), SingularSystemError,
     r"Schoenberg–Whitney condition u_4 < h_4 < u_8 fails for i = 4: h_4 = 4/7 is not inside \(u_4, u_8\) = \(≈0.613426, 1\)"),
    ("singular explicit", dict(points=SQUARE, degree=2, parametrization=[0, "1/10", "1/5", "3/10", 1]),
     SingularSystemError, "Schoenberg–Whitney"),
]


@pytest.mark.parametrize("name, kwargs, error, message", API_CASES, ids=[c[0] for c in API_CASES])
def test_api_errors(name, kwargs, error, message):
    with pytest.raises(error, match=message) as info:
        symnurbs.interpolate(**kwargs)
    assert isinstance(info.value, SymnurbsError) and isinstance(info.value, ValueError)


def _csv(points):
    return "\n".join(" ".join(str(c) for c in q) for q in points) + "\n"


CLI_CASES = [
    ("empty file", "", [], "no data points"),
    ("comments only", "# nothing\n\n", [], "only comments"),
    ("broken json", "[[1, 2], [3,", [], "broken JSON"),
    ("json not array", "[1, 2, 3]", [], "array of arrays"),
    ("json nan", "[[1, 2], [NaN, 3], [4, 5], [6, 7]]", [], "must be finite numbers, got NaN"),
    ("non-numeric", "1 2\n3 x\n5 6\n7 8\n", [], r"coordinate 1 of Q_1 .*'x'"),
    ("ragged", "1 2\n3 4 5\n5 6\n7 8\n", [], r"line 2 of .* has 3 coordinates, but the first point \(line 1\) has 2"),
    ("too few", "1 2\n3 4\n", [], r"degree 3 needs at least 4 points"),
    ("degree", _csv(SQUARE), ["--degree", "0"], "degree must be at least 1, got 0"),
    ("zero chord", "0 0\n1 1\n1 1\n2 0\n3 1\n", ["--param", "chord"], "zero chord: Q_1 and Q_2"),
    ("all equal", "2 3\n2 3\n2 3\n2 3\n", [], "all 4 points are equal"),
    ("centroid point", "0 0\n2 0\n1 0\n1 1\n1 -1\n", [], "zero weight: Q_2"),
    ("singular", _csv(UNEVEN), ["--knots", "centroid"], "Schoenberg–Whitney"),
]


@pytest.mark.parametrize("name, text, options, message", CLI_CASES, ids=[c[0] for c in CLI_CASES])
def test_cli_errors(name, text, options, message, tmp_path, capsys):
    path = tmp_path / "points.txt"
    path.write_text(text)
    status = cli.main(["interpolate", str(path), *options])
    captured = capsys.readouterr()
    assert status == 2
    assert captured.out == ""
    assert captured.err.startswith("symnurbs: error: ")
    assert len(captured.err.strip().splitlines()) == 1
    import re

    assert re.search(message, captured.err)


def test_cli_missing_file(capsys):
    assert cli.main(["interpolate", "/nonexistent/points.csv"]) == 2
    assert "cannot read '/nonexistent/points.csv': no such file" in capsys.readouterr().err


@pytest.mark.parametrize(
    "options, message",
    [(["--param", "arc"], "invalid choice: 'arc'"), (["--knots", "x"], "invalid choice: 'x'"),
     (["--weights", "w"], "invalid choice: 'w'"), (["--digits", "0"], "between 1 and 1000, got 0")],
)
def test_cli_unknown_options_exit_2(options, message, tmp_path, capsys):
    path = tmp_path / "p.csv"
    path.write_text(_csv(SQUARE))
    with pytest.raises(SystemExit) as info:
        cli.main(["interpolate", str(path), *options])
    assert info.value.code == 2
    assert message in capsys.readouterr().err


def test_real_process_prints_no_traceback(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("0 0\n1 1\n1 1\n2 0\n3 1\n")
    result = subprocess.run(
        [sys.executable, "-m", "symnurbs.cli", "interpolate", str(path), "--param", "chord"],
        capture_output=True, text=True,
    )
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert result.stderr.startswith("symnurbs: error: zero chord")


def test_stdin_and_json_input(capsys, monkeypatch):
    import io

    monkeypatch.setattr(sys, "stdin", io.StringIO(json.dumps([[0, 0], [1, "7/2"], [3, 2.5], [4, 0]])))
    assert cli.main(["interpolate", "-", "--format", "json", "--weights", "unit"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["points"][1][1] == {"exact": "7/2", "decimal": "3.50000000000000"}
    assert data["points"][2][1]["exact"] == "5/2"
