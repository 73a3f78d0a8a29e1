"""Whole-function claims (issue 13, item 3): N, R, x(u), y(u) claimed piece by piece,
a verdict per piece and for the whole; the claims are built here from SymPy's own
bspline_basis_set and an independent Bézier solve, never from symnurbs's output."""

from __future__ import annotations

import json

import pytest
import sympy

from symnurbs.checking.pieces import check_function, knots_construction, split_pieces
from symnurbs.checking.verify import Construction
from symnurbs.cli.program import main
from symnurbs.errors import FormulaSyntaxError, QuantityError

x = sympy.Symbol("x")
KNOTS = ["0", "0", "0", "1/3", "2/3", "1", "1", "1"]
ISSUE = "6u-27/2u^2 on [0,1/3); 1/2(3u-2)^2 on [1/3,2/3); 0 on [2/3,1]"


def _plain(expr) -> str:
    return sympy.sstr(sympy.expand(expr)).replace("**", "^").replace("x", "u").replace("*", "")


def _reference_claim(knots, degree, i) -> str:
    """N_{i,degree} from SymPy's bspline_basis_set, written as a claim, span by span."""
    ks = [sympy.sympify(k) for k in knots]
    f = sympy.bspline_basis_set(degree, ks, x)[i]
    spans = [(a, b) for a, b in zip(ks, ks[1:]) if a < b]
    parts = []
    for s, (a, b) in enumerate(spans):
        mid = (a + b) / 2
        expr = next(e for e, c in f.args if c.subs(x, mid) == sympy.true) if f != 0 else 0
        close = "]" if s == len(spans) - 1 else ")"
        parts.append(f"{_plain(expr)} on [{a},{b}{close}")
    return "; ".join(parts)


def test_the_issue_example_with_knots_alone():
    c = knots_construction(KNOTS, 2)
    result = check_function("N[1,2]", ISSUE, construction=c)
    assert result.verdict == "exact"
    assert [p.verdict for p in result.pieces] == ["exact"] * 3
    assert [p.spans for p in result.pieces] == [("@0 ⟨0, 1/3)",), ("@1 ⟨1/3, 2/3)",), ("@2 ⟨2/3, 1⟩",)]


@pytest.mark.parametrize("i", range(5))
@pytest.mark.parametrize("degree", [1, 2])
def test_every_basis_function_against_sympy(i, degree):
    knots = ["0"] * (degree + 1) + ["1/4", "1/2", "3/4"] + ["1"] * (degree + 1)
    claim = _reference_claim(knots, degree, i)
    assert check_function(f"N[{i},{degree}]", claim, construction=knots_construction(knots, degree)).verdict == "exact"


def test_thesis_n_whole_against_sympy():
    knots = ["0", "0", "0", "0", "1/6", "1/3", "1/2", "2/3", "5/6", "1", "1", "1", "1"]
    for i in (0, 3, 4, 8):
        claim = _reference_claim(knots, 3, i)
        assert check_function(f"N[{i},3]", claim).verdict == "exact", i


def test_a_wrong_piece_is_named_and_the_rest_stay_exact():
    c = knots_construction(KNOTS, 2)
    claim = "6u-27/2u^2 on [0,1/3); -1/2(3u-2)^2 on [1/3,2/3); 0 on [2/3,1]"
    result = check_function("N[1,2]", claim, construction=c)
    assert result.verdict == "wrong"
    assert [p.verdict for p in result.pieces] == ["exact", "wrong", "exact"]
    assert "coefficient of u^2: claimed -9/2, exact 9/2" in " ".join(result.pieces[1].differences)


def test_brackets_cases_and_otherwise():
    c = knots_construction(KNOTS, 2)
    for claim in (
        "6u-27/2u^2 on ⟨0, 1/3); 1/2(3u-2)^2 on ⟨1/3, 2/3); 0 on ⟨2/3, 1⟩",
        "6u-27/2u^2 on ⟨0; 1/3); 1/2(3u-2)^2 on ⟨1/3; 2/3); 0 jinak",
        r"\begin{cases} 6u-\frac{27}{2}u^2 & u \in \langle 0, \frac{1}{3}) \\ \frac{1}{2}(3u-2)^2 & "
        r"\text{for } u \in \langle \frac13, \frac23) \\ 0 & \text{otherwise} \end{cases}",
        r"N_{1,2}(u) = \begin{cases} 6u-\frac{27}{2}u^2 & 0 \le u < \frac{1}{3} \\ \frac{1}{2}(3u-2)^2 & "
        r"\frac{1}{3} \le u < \frac{2}{3} \\ 0 & \text{otherwise} \end{cases}",
        "6u-27/2u^2 for 0 <= u < 1/3; 1/2(3u-2)^2 for 1/3 <= u < 2/3",
    ):
        assert check_function("N[1,2]", claim, construction=c).verdict == "exact", claim


def test_a_left_out_nonzero_span_is_wrong():
    c = knots_construction(KNOTS, 2)
    result = check_function("N[1,2]", "6u-27/2u^2 on [0,1/3)", construction=c)
    assert result.verdict == "wrong"
    assert "says nothing on @1 ⟨1/3, 2/3)" in result.differences[0]


def test_interval_not_at_knots():
    c = knots_construction(KNOTS, 2)
    result = check_function("N[1,2]", "6u-27/2u^2 on [0,1/4); 0 otherwise", construction=c)
    assert result.pieces[0].verdict == "wrong"
    assert "does not start and end at knots" in result.pieces[0].differences[0]


def test_rational_basis_with_unit_weights_is_the_b_spline():
    points = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)]
    c = Construction.of(points, 2, weights="unit")
    knots = ["0", "0", "0", "1/3", "2/3", "1", "1", "1"]
    claim = _reference_claim(knots, 2, 2)
    assert check_function("R[2,2]", claim, construction=c).verdict == "exact"


def test_x_of_u_against_an_independent_bezier_solve():
    points = [(0, 0), (1, 2), (3, 2), (4, 0)]
    t = sympy.Symbol("t")
    bern = [sympy.binomial(3, k) * t**k * (1 - t) ** (3 - k) for k in range(4)]
    hs = [sympy.Rational(k, 3) for k in range(4)]
    m = sympy.Matrix([[b.subs(t, h) for b in bern] for h in hs])
    px = m.solve(sympy.Matrix([p[0] for p in points]))
    py = m.solve(sympy.Matrix([p[1] for p in points]))
    xs = sympy.expand(sum(b * c for b, c in zip(bern, px)))
    ys = sympy.expand(sum(b * c for b, c in zip(bern, py)))
    c = Construction.of(points, 3, weights="unit")
    text = lambda e: sympy.sstr(e).replace("**", "^").replace("t", "u").replace("*", "")  # noqa: E731
    assert check_function("x(u)", f"{text(xs)} on [0,1]", construction=c).verdict == "exact"
    assert check_function("y(u)", f"{text(ys)} on ⟨0, 1⟩", construction=c).verdict == "exact"
    assert check_function("y(u)", f"{text(ys + t)} on ⟨0, 1⟩", construction=c).verdict == "wrong"


def test_printed_decimals_in_r():
    # R[2,3] of the thesis on <1/3,1/2) as section 3.4 prints it (a known printed formula)
    claim = (r"\frac{-\frac{13{,}59}{2}(2u-1)^3}{66{,}05u^3-84{,}48u^2+33{,}67u-2{,}54} on [1/3,1/2); "
             "0 on [1/2,1]")
    result = check_function("R[2,3]", claim, decimals=2)
    assert result.pieces[1].verdict == "exact"
    assert result.pieces[0].spans == ("@2 ⟨1/3, 1/2)",)
    assert result.verdict == "wrong"  # the other nonzero spans are left out
    assert any("says nothing on" in d for d in result.differences)


def test_split_is_grammar_only():
    with pytest.raises(FormulaSyntaxError, match=r"^unknown name '__import__' at position 1: only the variable u "):
        split_pieces("__import__('os') on [0,1]")
    with pytest.raises(FormulaSyntaxError, match="no interval"):
        split_pieces("6u")
    with pytest.raises(FormulaSyntaxError, match="cannot read the interval"):
        split_pieces("6u on [u, 1)")
    with pytest.raises(QuantityError, match=r"^'N\[1,2\]@\[0,1/3\]' is not a whole function: use N\[i,k\], "):
        check_function("N[1,2]@[0,1/3]", "6u on [0,1/3)")


def test_cli_whole_function(capsys):
    argv = ["check", "N[1,2]", ISSUE, "--knots", ",".join(KNOTS), "--degree", "2"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "piece 2: 1/2(3u-2)^2 on [1/3,2/3)  [@1 ⟨1/3, 2/3)]: exact" in out
    assert main(["check", "N[1,2]", ISSUE.replace("6u-", "6u+"), "--knots", ",".join(KNOTS), "--degree", "2",
                 "--format", "json"]) == 1
    d = json.loads(capsys.readouterr().out)
    assert d["verdict"] == "wrong" and [p["verdict"] for p in d["pieces"]] == ["wrong", "exact", "exact"]
    assert main(["check", "N[1,2]", "6u on [0,1/3", "--knots", ",".join(KNOTS), "--degree", "2"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("symnurbs: error:")
    assert main(["check", "N[1,2]", "--knots", ",".join(KNOTS), "--degree", "2"]) == 0
    assert "(3u - 2)^2/2 on ⟨1/3, 2/3)" in capsys.readouterr().out
    assert main(["check", "--list", "--knots", ",".join(KNOTS), "--degree", "2"]) == 0
    assert "N[1,2]@[1/3,2/3]" in capsys.readouterr().out.split()


# -- diagnosis of planted mistakes (issue 13, item 2) ------------------------------------


THESIS_KNOTS = [sympy.sympify(k) for k in (0, 0, 0, 0, "1/6", "1/3", "1/2", "2/3", "5/6", 1, 1, 1, 1)]


def _piece(knots, degree, i, a, b):
    """N_{i,degree} on [a, b) from SymPy's bspline_basis_set (as a polynomial in u)."""
    f = sympy.bspline_basis_set(degree, knots, x)[i]
    mid = (sympy.sympify(a) + sympy.sympify(b)) / 2
    expr = next((e for e, c in f.args if c.subs(x, mid) == sympy.true), 0) if f != 0 else 0
    return sympy.sympify(expr).subs(x, sympy.Symbol("u"))


def _claim(expr) -> str:
    return sympy.sstr(sympy.expand(expr)).replace("**", "^").replace("*", "")


def _diagnosis(qid, expr, construction=None):
    from symnurbs.checking.verify import check

    result = check(qid, _claim(expr), construction=construction, diagnosis=True)
    assert result.verdict == "wrong"
    return " | ".join(result.differences)


def test_diagnosis_sign():
    exact = _piece(THESIS_KNOTS, 2, 4, "1/3", "1/2")
    assert "the sign is wrong" in _diagnosis("N[4,2]@[1/3,1/2]", -exact)


def test_diagnosis_shifted_span():
    neighbour = _piece(THESIS_KNOTS, 3, 4, "1/2", "2/3")
    assert "the span is shifted: the claim is N_{4,3} on ⟨1/2, 2/3) (@3)" in _diagnosis("N[4,3]@[1/3,1/2]", neighbour)


def test_diagnosis_swapped_index():
    other = _piece(THESIS_KNOTS, 2, 5, "1/3", "1/2")
    assert "the index is swapped: the claim is N_{5,2}" in _diagnosis("N[4,2]@[1/3,1/2]", other)


def test_diagnosis_wrong_knot_difference():
    u = sympy.Symbol("u")
    n41, n51 = (_piece(THESIS_KNOTS, 1, i, "1/3", "1/2") for i in (4, 5))
    planted = (u - sympy.Rational(1, 6)) / sympy.Rational(1, 6) * n41 + (sympy.Rational(2, 3) - u) / sympy.Rational(1, 3) * n51
    text = _diagnosis("N[4,2]@[1/3,1/2]", planted)  # u_6 - u_4 = 1/3 replaced by 1/6
    assert "in N_{4,2} the term (u - u_4)/(u_6 - u_4) was divided by u_5 - u_4 = 1/6 instead of u_6 - u_4 = 1/3" in text


def test_diagnosis_zero_over_zero():
    planted = _piece(THESIS_KNOTS, 3, 0, 0, "1/6") + 1  # the 0/0 term of N_0,3 taken as 1
    assert "the 0/0 term (u - u_0)/(u_3 - u_0) was taken as 1 instead of 0" in _diagnosis("N[0,3]@[0,1/6]", planted)


def test_diagnosis_forgotten_weights_in_r():
    points = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)]
    weights = [1, 2, 3, 1, 1]
    c = Construction.of(points, 2, weights=weights)
    knots = [sympy.sympify(k) for k in ("0", "0", "0", "1/3", "2/3", "1", "1", "1")]
    ns = {t: _piece(knots, 2, t, "1/3", "2/3") for t in (1, 2, 3)}
    den = sum(weights[t] * ns[t] for t in ns)
    no_weight = f"({_claim(ns[2])})/({_claim(den)})"
    from symnurbs.checking.verify import check

    result = check("R[2,2]@[1/3,2/3]", no_weight, construction=c, diagnosis=True)
    assert result.verdict == "wrong" and "the weight w_2 is missing in the numerator of (3)" in result.differences
    assert "the weights are missing in the denominator" in _diagnosis("R[2,2]@[1/3,2/3]", 3 * ns[2], c)


def test_diagnosis_in_whole_function_claims():
    c = knots_construction(KNOTS, 2)
    result = check_function("N[1,2]", "6u-27/2u^2 on [0,1/3); -1/2(3u-2)^2 on [1/3,2/3); 0 on [2/3,1]",
                            construction=c)
    assert "the sign is wrong" in result.pieces[1].differences
    assert "the sign is wrong" not in check_plain("N[4,2]@[1/3,1/2]", "36u^2-30u+11/2").differences


def check_plain(qid, claim):
    from symnurbs.checking.verify import check

    return check(qid, claim)


def test_cli_check_diagnoses(capsys):
    assert main(["check", "N[4,2]@[1/3,1/2]", "36u^2-30u+11/2"]) == 1
    assert "- the sign is wrong" in capsys.readouterr().out
