"""``symnurbs explain``: every id kind gets a derivation whose last value is the value
``symnurbs check ID`` holds (symnurbs.checking.verify.quantity), on the thesis and on
random data; the steps follow the definitions (independent SymPy values here); the
formats; the command line."""

from __future__ import annotations

import json
import random
import subprocess
from fractions import Fraction

import pytest
import sympy

import symnurbs
from test_latex import pdflatex_or_skip
from symnurbs.checking.explain import Derivation, explain, pieces_of
from symnurbs.checking.verify import Construction, quantity, quantity_ids
from symnurbs.cli.program import main
from symnurbs.errors import KnotVectorError, QuantityError, SymnurbsError

u = sympy.Symbol("u")


def _decimal(x, digits=30) -> str:
    if isinstance(x, symnurbs.Real):
        return x.decimal(digits)
    return symnurbs.Real.from_expr(sympy.sympify(x)).decimal(digits)


def same_number(mine, theirs: symnurbs.Real) -> bool:
    """Exactly equal where both are rational; otherwise |mine - theirs| < 10^-40, from
    a rigorous 200-bit enclosure of the difference (irrational paths, where a value
    such as P_0 = Q_0 or a cancelling coefficient is rational but reached through
    radicals or intervals)."""
    if not isinstance(mine, symnurbs.Real):
        mine = sympy.sympify(mine)
        if theirs.fraction is not None and mine.is_Rational:
            return Fraction(int(mine.p), int(mine.q)) == theirs.fraction
        mine = symnurbs.Real.from_expr(mine) if not mine.is_Rational else symnurbs.Real.rational(
            Fraction(int(mine.p), int(mine.q)))
    box = (mine - theirs).enclosure(200)
    return box.contains_zero() and max(abs(box.lo), abs(box.hi)) < Fraction(1, 10**40)


def same_value(derivation: Derivation, qid: str, construction=None) -> bool:
    q = quantity(qid, construction)
    if q.kind != "function":
        return same_number(derivation.value, q.value)
    mine = pieces_of(derivation)
    assert len(mine) == len(q.pieces)
    for p, piece in zip(mine, q.pieces):
        assert sympy.simplify(p.span[0] - piece.span[0]) == 0 and sympy.simplify(p.span[1] - piece.span[1]) == 0
        assert p.closed == piece.closed
        for part, exact in (("num", piece.numerator), ("den", piece.denominator)):
            ours = list(p.coefficients(part)) if not (part == "num" and p.numerator == 0) else [sympy.S.Zero]
            if part == "den" and p.numerator == 0:
                continue  # a zero piece: any denominator
            size = max(len(ours), len(exact))
            ours += [sympy.S.Zero] * (size - len(ours))
            exact = list(exact) + [symnurbs.Real.rational(0)] * (size - len(exact))
            if not all(same_number(a, b) for a, b in zip(ours, exact)):
                return False
    return True


# -- the thesis ------------------------------------------------------------------------


THESIS_IDS = [
    "Q[3].x", "Q[5].y", "H[4]", "H[chord][3]", "H[centripetal][7]", "H[chord][8]", "U[0]", "U[4]", "U[8]", "U[12]",
    "T.x", "T.y", "w[0]", "w[8]", "w[4].formula", "N[0,0]@[0,1/6]", "N[4,2]@[1/3,1/2]", "N[5,2]@[1/3,1/2]",
    "N[0,3]@[0,1/6]", "N[3,3]@[0,1]", "N[8,3]@[5/6,1]", "N[2,1]@[0,1/3]", "R[2,3]@[1/3,1/2]", "R[0,3]@[0,1/6]",
    "R[8,3]@[5/6,1]", "R[4,3]@[1/3,1/2].num.u^2", "R[4,3]@[1/3,1/2].den.u^0", "matrix[4][6]", "matrix[1][1]",
    "matrix[3][4]", "matrix[8][8]", "matrix[chord][4][6]", "matrix[centripetal][2][3]", "P[0].x", "P[1].y",
    "P[4].x", "P[8].y", "P[chord][2].x", "x(u)@[0,1/6]", "y(u)@[1/3,1/2]", "x(u)@[5/6,1].u^3",
    "y(u)@[1/6,1/3].den.u^1",
]


@pytest.mark.parametrize("qid", THESIS_IDS)
def test_thesis_last_step_is_the_checked_value(qid):
    d = explain(qid)
    assert d.steps and d.steps[-1].value is not None
    assert same_value(d, qid)
    assert d.id == qid and d.quantity == quantity(qid).description


def test_every_id_kind_of_the_list_has_a_derivation():
    ids = quantity_ids(Construction.thesis())
    kinds = {}
    for qid in ids:
        kinds.setdefault(qid.split("[")[0].split("@")[0].split(".")[0], qid)
    assert set(kinds) >= {"Q", "H", "U", "T", "w", "N", "R", "matrix", "P", "x(u)", "y(u)"}
    for qid in kinds.values():
        assert same_value(explain(qid), qid), qid


def test_thesis_values_against_the_definitions():
    """Independent values: chord lengths by hand, U by (6), w_8 by Def. 13, N by SymPy."""
    points = symnurbs.thesis.POINTS
    chords = [sympy.sqrt(sum((sympy.Rational(a) - sympy.Rational(b)) ** 2 for a, b in zip(p, q)))
              for p, q in zip(points[1:], points[:-1])]
    h3 = sum(chords[:3]) / sum(chords)
    assert _decimal(explain("H[chord][3]").value, 40) == _decimal(h3, 40)
    assert explain("U[5]").value == sympy.Rational(2, 6)
    assert sympy.simplify(explain("w[8]").value - sympy.Rational(7801, 324) ** sympy.Rational(1, 4)) == 0
    assert explain("T.x").value == sympy.Rational(131, 18)
    piece = pieces_of(explain("N[4,2]@[1/3,1/2]"))[0]
    assert sympy.expand(piece.numerator - (-36 * u**2 + 30 * u - sympy.Rational(11, 2))) == 0


def test_n_against_sympy_bspline_basis_set():
    knots = [sympy.sympify(k) for k in (0, 0, 0, 0, "1/6", "1/3", "1/2", "2/3", "5/6", 1, 1, 1, 1)]
    x = sympy.Symbol("x")
    for k in (1, 2, 3):
        reference = sympy.bspline_basis_set(k, knots, x)
        for i in range(len(knots) - k - 1):
            d = explain(f"N[{i},{k}]@[0,1]")
            for piece in pieces_of(d):
                mid = (piece.span[0] + piece.span[1]) / 2
                assert sympy.expand(piece.numerator.subs(u, mid) - reference[i].subs(x, mid)) == 0


def test_recursion_shows_the_knot_differences_and_0_over_0():
    d = explain("N[0,3]@[0,1/6]")
    texts = [s.text for s in d.steps]
    assert any("0/0 := 0" in t and "u_3 - u_0 = 0 - 0 = 0" in t for t in texts)
    assert any(t.startswith("level 2 (eq. (2))") for t in texts)
    level3 = [s for s in d.steps if s.text.startswith("level 3")]
    assert len(level3) == 1 and sympy.expand(level3[0].value - (1 - 6 * u) ** 3) == 0


def test_matrix_entry_uses_eq_3_on_the_span_of_h():
    d = explain("matrix[1][1]")  # h_1 = 1/8 in <0, 1/6)
    assert any("span ⟨u_3, u_4)" in s.text for s in d.steps)
    ws = [sympy.sympify(w) for w in symnurbs.thesis.curve().weights]
    n = [(1 - 6 * u) ** 3, 18 * u * (1 - 6 * u) ** 2 + 0 * u, None, None]
    h = sympy.Rational(1, 8)
    x = sympy.Symbol("x")
    knots = [sympy.sympify(k) for k in (0, 0, 0, 0, "1/6", "1/3", "1/2", "2/3", "5/6", 1, 1, 1, 1)]
    ref = [f.subs(x, h) for f in sympy.bspline_basis_set(3, knots, x)]
    expected = ws[1] * ref[1] / sum(w * r for w, r in zip(ws, ref))
    assert _decimal(d.value, 40) == _decimal(expected, 40)
    del n


def test_control_points_by_elimination_steps():
    d = explain("P[1].y")
    texts = [s.text for s in d.steps]
    assert any(t.startswith("eliminate A_{1,0}") for t in texts)  # an entry, not the basis function N_{1,0}
    assert not any(t.startswith("eliminate N_") for t in texts)
    assert any(t.startswith("back substitution: Z_1") for t in texts)
    assert texts[-1].startswith("P_1.y = Z_1 / w_1")


# -- random data -----------------------------------------------------------------------


def _random_points(rng, n, dim=2):
    points = set()
    while len(points) < n:
        points.add(tuple(Fraction(rng.randint(-20, 20), rng.choice((1, 2, 4))) for _ in range(dim)))
    return list(points)


@pytest.mark.parametrize("seed", range(6))
def test_random_data_last_step_is_the_checked_value(seed):
    rng = random.Random(seed)
    n = rng.randint(4, 8)
    degree = rng.randint(1, min(3, n - 1))
    weights = rng.choice(("unit", "centroid"))
    knots = rng.choice(("uniform", "average"))
    try:
        c = Construction.of(_random_points(rng, n), degree, "uniform", knots, weights)
    except SymnurbsError:
        pytest.skip("degenerate random data")
    ids = quantity_ids(c)
    picks = rng.sample(ids, 25)
    for qid in picks + [f"P[{n - 2}].x", f"x(u)@{ids[-1].split('@')[1]}"]:
        assert same_value(explain(qid, c), qid, c), qid


def test_random_unit_weights_are_exact_rationals():
    rng = random.Random(11)
    c = Construction.of(_random_points(rng, 6), 2, "uniform", "average", "unit")
    for qid in ("P[2].x", "P[3].y", "matrix[2][3]"):
        d = explain(qid, c)
        assert sympy.sympify(d.value).is_Rational and same_value(d, qid, c)


def test_chord_and_centripetal_on_random_data():
    rng = random.Random(5)
    c = Construction.of(_random_points(rng, 5), 2, "chord", "uniform", "centroid")
    for qid in ("H[chord][2]", "H[centripetal][3]", "U[3]", "matrix[2][2]", "P[2].y", "x(u)@0.u^1",
                "matrix[centripetal][3][2]", "P[centripetal][1].x"):
        assert same_value(explain(qid, c), qid, c), qid
    averaged = Construction.of(_random_points(rng, 5), 2, "chord", "average", "centroid")
    for qid in ("U[3]", "U[4]", "N[1,1]@1"):  # irrational knots: averages of chord parameters
        assert same_value(explain(qid, averaged), qid, averaged), qid


def test_centroid_knots_derivation():
    rng = random.Random(3)
    c = Construction.of(_random_points(rng, 6), 2, "uniform", "centroid", "unit")
    d = explain("U[3]", c)
    assert any(s.text.startswith("l_1 = |T_0T_1|") for s in d.steps)
    assert same_value(d, "U[3]", c)
    assert same_value(explain("N[2,2]@1", c), "N[2,2]@1", c)


def test_thesis_with_centroid_knots():
    c = Construction.thesis().evolve(knots="centroid")
    for qid in ("U[5]", "N[4,3]@2", "matrix[4][4]", "P[1].x"):  # R, x(u) alike (seconds each)
        assert same_value(explain(qid, c), qid, c), qid


SWEEP = {
    "unit": lambda: Construction.of([(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)], 2, weights="unit"),
    "chord-average": lambda: Construction.of([(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)], 2, "chord", "average"),
    "3d-centripetal": lambda: Construction.of([(0, 0, 1), (1, 2, 0), (3, 2, 2), (4, 0, 1), (6, 1, 0)], 1,
                                              "centripetal"),
}


@pytest.mark.parametrize("name", sorted(SWEEP))
def test_sweep_of_listed_ids(name):
    c = SWEEP[name]()
    ids = quantity_ids(c)
    for qid in random.Random(name).sample(ids, 40) + [i for i in ids if i.startswith("P[")][:2]:
        assert same_value(explain(qid, c), qid, c), qid


def test_large_systems_are_summarised():
    points = [(i, (i * i) % 7) for i in range(16)]
    c = Construction.of(points, 3, weights="unit")
    d = explain("P[7].y", c)
    assert any(s.text.startswith("…") for s in d.steps)
    assert same_value(d, "P[7].y", c)
    assert len(d.steps) < 60


def test_given_weights_and_3d():
    c = Construction.of([(0, 0, 0), (1, 2, 1), (3, 2, 0), (4, 0, 2)], 2, weights=[1, 2, 3, 1])
    for qid in ("w[1]", "P[1].z", "z(u)@[0,1/2]", "R[2,2]@[1/2,1]"):
        assert same_value(explain(qid, c), qid, c), qid


# -- formats ---------------------------------------------------------------------------


def test_json_contract():
    d = json.loads(explain("w[8]").render("json"))
    assert set(d) == {"id", "quantity", "value", "steps"}
    assert d["value"]["decimal"] == "2.21514070116207"
    assert sympy.sympify(d["value"]["exact"]) == sympy.sqrt(2) * sympy.Integer(7801) ** sympy.Rational(1, 4) / 6
    assert all(set(s) == {"text", "latex", "value"} for s in d["steps"])
    n = json.loads(explain("N[4,2]@[1/3,1/2]").render("json"))
    assert n["value"]["pieces"][0]["span"] == ["1/3", "1/2"]


def test_markdown_and_jupyter():
    d = explain("U[4]")
    assert d._repr_markdown_() == d.render("markdown")
    assert "uniform knots (Def. 7, eq. (6)):  $\\displaystyle u_i = " in d.markdown()
    assert "$\\displaystyle u_{4} = \\frac{4 - 3}{6} = \\frac{1}{6}$" in d.markdown()
    assert "**value**: $\\displaystyle \\frac{1}{6}$" in d.markdown()


def test_python_api():
    d = symnurbs.explain("T.y")
    assert isinstance(d, symnurbs.Derivation) and d.value == sympy.Rational(10, 3)
    d = symnurbs.explain("P[1].y", data=[(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
    assert d.value == sympy.Rational(9, 4)
    with pytest.raises(QuantityError, match="unknown quantity id"):
        explain("foo")


def test_latex_fragment_compiles(tmp_path):
    pdflatex_or_skip()  # a failure under CI, where .ci/run installs pdflatex
    body = "\n".join(explain(qid).latex() for qid in ("H[chord][3]", "N[0,3]@[0,1/6]", "R[2,3]@[1/3,1/2]",
                                                      "matrix[4][6]", "P[1].y", "x(u)@[0,1/6]", "U[6]", "w[8]"))
    (tmp_path / "d.tex").write_text("\\documentclass{article}\\usepackage{amsmath}\\begin{document}\n"
                                    + body + "\n\\end{document}\n")
    run = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "d.tex"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout[-2000:]


# -- command line ----------------------------------------------------------------------


def test_cli_explain(capsys, tmp_path):
    assert main(["explain", "N[4,2]@[1/3,1/2]"]) == 0
    out = capsys.readouterr().out
    assert "-36u^2 + 30u - 11/2" in out
    data = tmp_path / "p.csv"
    data.write_text("0,0\n1,2\n3,2\n4,0\n")
    assert main(["explain", "P[1].x", "--data", str(data), "--degree", "2", "--weights", "unit", "--format",
                 "json"]) == 0
    assert json.loads(capsys.readouterr().out)["value"]["exact"] == "1/4"
    assert main(["explain", "N[1,2]@[0,1/3]", "--knots", "0,0,0,1/3,2/3,1,1,1", "--degree", "2"]) == 0
    assert "-(27/2)u^2 + 6u" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["explain", "N[99,2]@[0,1]"], "out of range"),
    (["explain", "w[1]", "--knots", "0,0,1,1", "--degree", "1"], "only the basis functions"),
    (["explain", "N[0,1]@[0,1]", "--knots", "0,1/2,1", "--degree", "1"], "clamped"),
    (["explain", "N[0,1]@[0,1]", "--knots", "sideways"], "--knots"),
    (["explain", "U[4]", "--format", "pdf"], None),
])
def test_cli_errors_exit_2_with_one_line(capsys, argv, message):
    with pytest.raises(SystemExit) if message is None else _nothing():
        status = main(argv)
        assert status == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith("symnurbs: error:") and message in err


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def test_knots_only_errors_are_value_errors():
    from symnurbs.checking.pieces import knots_construction

    with pytest.raises(KnotVectorError, match="at least 4 knots, got 3"):
        knots_construction([0, Fraction(1, 2), 1], 1)
    with pytest.raises(KnotVectorError, match="1/2"):
        knots_construction([0, Fraction(1, 2), 1, 1], 1)
    with pytest.raises(KnotVectorError, match="-1"):
        knots_construction([0, 0, 1, 1], -1)
