"""``symnurbs interpolate --symbolic-weights``: the weights as symbols, read back.

The linear forms in w_0 … w_n, with the weights substituted, must be the curve's
exact homogeneous control points w_i·P_i and the exact coefficients of x(u)."""

from __future__ import annotations

import json

import pytest
import sympy

import symnurbs
from symnurbs import cli

DATA = "0,0\n1,2\n3,1\n4,0\n5,3\n"


def run(capsys, tmp_path, *options):
    path = tmp_path / "points.csv"
    path.write_text(DATA)
    status = cli.main(["interpolate", str(path), *options])
    out, err = capsys.readouterr()
    return status, out, err


@pytest.mark.parametrize("degree, knots", [(2, "uniform"), (3, "average")])
def test_json_forms_are_the_exact_values(capsys, tmp_path, degree, knots):
    status, out, _ = run(capsys, tmp_path, "--degree", str(degree), "--knots", knots, "--symbolic-weights",
                         "--format", "json")
    assert status == 0
    form = json.loads(out)["symbolic_weights"]
    curve = symnurbs.interpolate([tuple(map(int, line.split(","))) for line in DATA.split()], degree, knots=knots)
    values = {sympy.Symbol(name, positive=True): sympy.sympify(v["exact"]) for name, v in form["weights"].items()}
    assert [values[sympy.Symbol(f"w_{i}", positive=True)] for i in range(len(curve.weights))] == list(curve.weights)
    names = {str(w): w for w in values}
    for i, row in enumerate(form["homogeneous_control_points"]):
        for d, text in enumerate(row):
            expected = curve.weights[i] * curve.control_points[i][d].exact
            assert sympy.simplify(sympy.sympify(text, locals=names).subs(values) - expected) == 0
    for piece, span in zip(form["coordinates"], curve.coordinates()):
        for text, c in zip(piece["denominator"], span.denominator):
            assert sympy.simplify(sympy.sympify(text, locals=names).subs(values) - c.exact) == 0
        for texts, coefficients in zip(piece["numerators"], span.numerators):
            for text, c in zip(texts, coefficients):
                assert sympy.simplify(sympy.sympify(text, locals=names).subs(values) - c.exact) == 0


def test_text_defines_each_weight_once(capsys, tmp_path):
    status, out, _ = run(capsys, tmp_path, "--degree", "2", "--symbolic-weights")
    assert status == 0
    for i in range(5):
        assert out.count(f"  w_{i} = ") == 1
    assert "w_0·P_0 = [0; 0]" in out  # Q_0 = P_0 = [0; 0]
    assert "w_4·P_4 = [5*w_4; 3*w_4]" in out  # P_n = Q_n: w_4·P_4 = w_4·[5; 3]


@pytest.mark.parametrize("options", [["--param", "chord"], ["--knots", "centroid"]])
def test_irrational_paths_are_refused_clearly(capsys, tmp_path, options):
    status, out, err = run(capsys, tmp_path, "--symbolic-weights", *options)
    assert status == 2 and out == ""
    assert err.startswith("symnurbs: error: symbolic weights need rational parameters and knots")
    assert "Traceback" not in err


def test_exact_and_symbolic_weights_are_exclusive(capsys, tmp_path):
    status, _, err = run(capsys, tmp_path, "--symbolic-weights", "--exact")
    assert status == 2 and "choose one" in err
