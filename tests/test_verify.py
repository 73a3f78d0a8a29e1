"""Checking claimed numbers and formulas (symnurbs.verify, symnurbs check).

Every expected value here is derived by hand (the small curve below) or from the
definitions (Fractions, mpmath at 50 digits); verdicts are asserted for the
rules of the issue: exact, correctly rounded (<= 1/2·10^-k), last-digit slip
(<= 10^-k), wrong."""

import json
from fractions import Fraction as F

import pytest
import sympy

from symnurbs import cli
from symnurbs.kernel.interval import Interval
from symnurbs.errors import FormulaSyntaxError, QuantityError
from symnurbs.kernel.real import Real
from symnurbs.checking.verify import (Alternative, Construction, check, judge_number, quantity, quantity_ids,
                             round_decimals, rounded_alternatives)

# The small curve of the hand derivation: Q = (0,0), (1,2), (3,2), (4,0), degree 2,
# unit weights, uniform parameters h = 0, 1/3, 2/3, 1 and knots 0,0,0,1/2,1,1,1.
# Cox–de Boor by hand: on [0,1/2): N_0 = (1-2u)^2, N_1 = 4u - 6u^2, N_2 = 2u^2;
# on [1/2,1]: N_1 = 2(1-u)^2, N_2 = -6u^2 + 8u - 2, N_3 = (2u-1)^2.
# Collocation rows h = 1/3: (1/9, 2/3, 2/9, 0), h = 2/3: (0, 2/9, 2/3, 1/9); solving
# by hand gives P_1 = (1/4, 9/4), P_2 = (15/4, 9/4); so x(u) = u + 6u^2 on [0,1/2).
SMALL = [(0, 0), (1, 2), (3, 2), (4, 0)]


@pytest.fixture(scope="module")
def small():
    return Construction.of(SMALL, degree=2, weights="unit")


# -- number verdicts on constructed cases ---------------------------------------------


@pytest.mark.parametrize(
    "value, printed, decimals, verdict",
    [
        (F(1, 8), "0.125", None, "exact"),
        (F(1, 8), "0,125", None, "exact"),
        (F(1, 8), "0.1250", None, "exact"),
        (F(1, 8), "0.12", None, "correctly rounded"),  # |diff| = 1/2·10^-2 exactly: still correct
        (F(1, 8), "0.13", None, "correctly rounded"),
        (F(1251, 10000), "0.12", None, "last-digit slip"),  # 0.0051 > 0.005
        (F(13, 100), "0.12", None, "last-digit slip"),  # |diff| = 10^-2 exactly: a slip
        (F(1301, 10000), "0.12", None, "wrong"),  # 0.0101 > 0.01
        (F(-1, 8), "-0.12", None, "correctly rounded"),
        (F(-1, 8), "0.12", None, "wrong"),
        (F(2), "2", None, "exact"),
        (F(2), "2.00", None, "exact"),
        (F(5, 2), "2", None, "correctly rounded"),  # k = 0
        (F(5, 2), "2", 1, "wrong"),  # read as 2.0
        (F(0), "0", 3, "exact"),
        (F(3, 10000), "0", 3, "correctly rounded"),  # a tiny entry printed 0 in a 3-decimal table
        (F(6, 10000), "0", 3, "last-digit slip"),
    ],
)
def test_rational_values(value, printed, decimals, verdict):
    assert judge_number(value, printed, decimals) == verdict


@pytest.mark.parametrize(
    "printed, verdict",
    [
        ("1.414", "correctly rounded"),
        ("1.41", "correctly rounded"),
        ("1,41", "correctly rounded"),
        ("1.4142", "correctly rounded"),
        ("1.4143", "last-digit slip"),  # sqrt 2 = 1.41421356...: 0.0000864 > 0.00005
        ("1.42", "last-digit slip"),
        ("1.415", "last-digit slip"),
        ("1.40", "wrong"),
        ("1.4", "correctly rounded"),
        ("-1.41", "wrong"),
    ],
)
def test_irrational_values_are_judged_by_enclosures(printed, verdict):
    assert judge_number(sympy.sqrt(2), printed) == verdict


def test_a_certified_value_without_exact_form():
    root = Real.certified(lambda prec: Interval.enclose(2, prec).sqrt())
    assert root.exact is None
    assert judge_number(root, "1.41") == "correctly rounded"
    assert judge_number(root, "1.42") == "last-digit slip"


def test_context_decimals_read_dropped_trailing_zeros():
    # w = 1.4928...: '1.5' is correct as a 1-decimal number, a slip in a 2-decimal list
    w = sympy.Integer(1609) ** sympy.Rational(1, 4) * sympy.sqrt(2) / 6
    assert judge_number(w, "1.5") == "correctly rounded"
    assert judge_number(w, "1.5", decimals=2) == "last-digit slip"
    assert judge_number(w, "1.49", decimals=1) == "correctly rounded"  # its own decimals count when more


def test_round_decimals_is_correct_rounding():
    assert round_decimals(F(1, 8), 2) == "0.12"  # half to even
    assert round_decimals(F(3, 8), 2) == "0.38"
    assert round_decimals(sympy.sqrt(2), 5) == "1.41421"
    assert round_decimals(-sympy.sqrt(2), 0) == "-1"
    assert round_decimals(F(1, 3), 0) == "0"


# -- quantities of the hand-derived curve -----------------------------------------------


def test_lookup_by_id(small):
    assert quantity("U[3]", small).value == F(1, 2)
    assert quantity("H[1]", small).value == F(1, 3)
    assert quantity("Q[2].y", small).value == 2
    assert quantity("data.Q[2].y", small).value == 2
    assert [c.fraction for c in quantity("N[1,2]@[0,1/2]", small).pieces[0].numerator] == [0, 4, -6]
    assert quantity("matrix[1][1]", small).value == F(2, 3)
    assert quantity("P[1].x", small).value == F(1, 4)
    assert quantity("P[2].y", small).value == F(9, 4)
    assert quantity("x(u)@[0,1/2].u^2", small).value == 6
    assert quantity("x(u)@0.u^1", small).value == 1  # span by index


@pytest.mark.parametrize(
    "qid, claim",
    [
        ("N[1,2]@[0,1/2]", "4u-6u^2"),
        ("N[1,2]@[0,1/2]", "2u(2-3u)"),
        ("N[1,2]@[1/2,1]", r"2\left(1-u\right)^{2}"),
        ("N[2,2]@[1/2,1]", "-6u^2+8u-2"),
        ("N[0,2]@[1/2,1]", "0"),
        ("N[2,1]@[0,1/2]", "2u"),
    ],
)
def test_correct_hand_derivations_are_exact(small, qid, claim):
    assert check(qid, claim, construction=small).verdict == "exact"


def test_a_sign_error_is_located(small):
    result = check("N[1,2]@[0,1/2]", "4u+6u^2", construction=small)
    assert result.verdict == "wrong"
    assert any("coefficient of u^2: claimed 6, exact -6" in d for d in result.differences)
    assert result.computed.startswith("-6u^2 + 4u")


def test_a_piece_on_the_wrong_span_is_found(small):
    result = check("N[2,2]@[0,1]", "2u^2", construction=small)
    assert result.verdict == "wrong"
    assert any(d.startswith("on ⟨1/2, 1⟩") for d in result.differences)
    assert "equal on ⟨0, 1/2)" in result.differences
    twin = check("N[3,2]@[0,1]", "(2u-1)^2", construction=small)
    assert any("N[3,2]@[1/2,1]" in d for d in twin.differences)


def test_numbers_of_the_small_curve(small):
    assert check("P[1].x", "1/4", construction=small).verdict == "exact"
    assert check("P[1].x", "0.25", construction=small).verdict == "exact"
    assert check("P[1].y", "2,25", construction=small).verdict == "exact"
    assert check("P[1].y", "2.2", construction=small).verdict == "correctly rounded"  # a tie: 0.05
    assert check("P[1].y", "2.24", construction=small).verdict == "last-digit slip"
    assert check("P[1].y", "2.27", construction=small).verdict == "wrong"
    slip = check("matrix[1][1]", "0.666", construction=small)  # 2/3 truncated
    assert slip.verdict == "last-digit slip" and slip.correction == "0.667"
    assert any("truncated" in d for d in slip.differences)


def test_polynomial_claims_with_printed_decimals(small):
    assert check("x(u)@[0,1/2]", "6u^2+u", construction=small).verdict == "exact"
    assert check("x(u)@[0,1/2]", "6.00u^2+1.00u", construction=small).verdict == "exact"
    slip = check("x(u)@[0,1/2]", "6.01u^2+u", construction=small)
    assert slip.verdict == "last-digit slip"
    assert [(c.where, c.verdict) for c in slip.coefficients] == [("numerator u^2", "last-digit slip")]
    assert slip.correction == "6.00u^2+u"
    assert check("x(u)@[0,1/2].u^2", "6.0000", construction=small).verdict == "exact"
    assert check("x(u)@[0,1/2].u^2", "6.0001", construction=small).verdict == "last-digit slip"
    assert check("x(u)@[0,1/2].u^2", "6.0002", construction=small).verdict == "wrong"


@pytest.fixture(scope="module")
def weighted():
    # weights 1, 2.001, 2, 1: on [0,1/2) R_1 = 2.001(4u - 6u^2) / den with
    # den = (1-2u)^2 + 2.001(4u - 6u^2) + 2·2u^2 = 1 + 4.004u - 4.006u^2
    return Construction.of(SMALL, degree=2, weights=[1, "2.001", 2, 1])


def test_rational_functions_exact_claims_are_normalisation_free(weighted):
    assert check("R[1,2]@[0,1/2]", "(2.001(4u-6u^2))/(1+4.004u-4.006u^2)", construction=weighted,
                 alternatives=()).verdict == "exact"
    assert check("R[1,2]@[0,1/2]", "(8.004u-12.006u^2)/(1+4.004u-4.006u^2)", construction=weighted).verdict == "exact"
    assert check("R[1,2]@[0,1/2]", "(2001/1000)(4u-6u^2)/(1+(1001/250)u-(2003/500)u^2)",
                 construction=weighted).verdict == "exact"
    # twice the numerator over twice the denominator is still R_{1,2}
    assert check("R[1,2]@[0,1/2]", "((4002/1000)(4u-6u^2))/(2+(2002/250)u-(2003/250)u^2)",
                 construction=weighted).verdict == "exact"
    wrong = check("R[1,2]@[0,1/2]", "(4u-6u^2)/(1+(1001/250)u-(2003/500)u^2)", construction=weighted)
    assert wrong.verdict == "wrong"


def test_a_printed_factor_of_a_whole_polynomial(weighted):
    result = check("R[1,2]@[0,1/2]", "(2.000(4u-6u^2))/(1+4.004u-4.006u^2)", construction=weighted,
                   alternatives=())
    assert result.verdict == "last-digit slip"  # 2.001 printed 2.000: 10^-3 off
    factor = result.coefficients[0]
    assert factor.where.startswith("numerator: the factor 2.000") and factor.computed.fraction == F(2001, 1000)
    assert result.correction == "(2.001(4u-6u^2))/(1+4.004u-4.006u^2)"
    shape = check("R[1,2]@[0,1/2]", "(2.00(4u-5u^2))/(1+4.004u-4.006u^2)", construction=weighted)
    assert shape.verdict == "wrong" and any("not proportional" in d for d in shape.differences)


def test_a_rounded_intermediate_that_reproduces_the_printed_value(weighted):
    alternative = Alternative("the weights 1, 2, 2, 1", weighted.evolve(weights=(1, 2, 2, 1)), frozenset({"R"}))
    result = check("R[1,2]@[0,1/2]", "(2.000(4u-6u^2))/(1+4.004u-4.006u^2)", construction=weighted,
                   alternatives=[alternative])
    assert result.coefficients[0].explanations == ("reproduced (exactly) with the weights 1, 2, 2, 1",)
    # an alternative that does not reproduce it is named as tried
    other = Alternative("the weights 1, 3, 2, 1", weighted.evolve(weights=(1, 3, 2, 1)), frozenset({"R"}))
    result = check("R[1,2]@[0,1/2]", "(2.000(4u-6u^2))/(1+4.004u-4.006u^2)", construction=weighted,
                   alternatives=[other])
    assert result.explanations == ("not reproduced with the weights 1, 3, 2, 1",)


def test_rounded_alternatives_of_user_data():
    construction = Construction.of(SMALL, degree=2)
    alternatives = {a.label: a for a in rounded_alternatives(construction, 2)}
    # T = (2, 1) is exact already, so no rounded T; the chord and centripetal
    # parameters of these points are irrational, so they are rounded too
    assert set(alternatives) == {"the weights rounded to 2 decimals", "the parameters rounded to 2 decimals",
                                 "the weights and the parameters rounded to 2 decimals"}
    # T = (2, 1); w_i = |Q_i T|^(1/2): 5^(1/4) = 1.4953..., 2^(1/4) = 1.1892...
    ws = alternatives["the weights rounded to 2 decimals"].construction.weights
    assert ws == (F(3, 2), F(119, 100), F(119, 100), F(3, 2))


# -- the thesis example: the weight formula and T ----------------------------------------


def test_weight_formula_with_exact_and_rounded_centroid():
    # T = (1/9) Σ Q_i = (131/18, 10/3) by hand
    assert check("T.x", "131/18").verdict == "exact"
    assert check("T.y", "3.33").verdict == "correctly rounded"
    assert check("w[0].formula", "sqrt(sqrt((131/18-1)^2+(10/3-2)^2))").verdict == "exact"
    assert check("w[0].formula", "sqrt(sqrt((7.28-1)^2+(3.33-2)^2))").verdict == "correctly rounded"
    misprint = check("w[8].formula", "sqrt(sqrt((7.28-13)^2+(3.33-3)^2))")
    assert misprint.verdict == "wrong"
    assert any("uses Q_7 = [13; 3] instead of Q_8 = [12; 2]" in d for d in misprint.differences)


# -- errors -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "qid, message",
    [
        ("Z[1]", "unknown quantity id 'Z\\[1\\]'"),
        ("N[1,2]", "malformed quantity id"),
        ("N[9,2]@[0,1/2]", "index of N_{i,2} 9 is out of range 0..3"),
        ("N[1,2]@[0,1/3]", "does not start and end at knots"),
        ("N[1,2]@[1/2,1/2]", "is empty"),
        ("N[1,3]@[0,1/2]", "degree 3 is above the curve's degree 2"),
        ("R[1,3]@[0,1/2]", "the curve's degree p = 2"),
        ("P[4].x", "out of range 0..3"),
        ("P[1].z", "2-dimensional"),
        ("H[bogus][1]", "unknown parametrization 'bogus'"),
        ("x(u)@[0,1].u^2", "needs a single span"),
    ],
)
def test_bad_ids_are_quantity_errors(small, qid, message):
    with pytest.raises(QuantityError, match=message):
        check(qid, "1", construction=small)


def test_a_number_claimed_with_u_and_an_unreadable_claim(small):
    with pytest.raises(QuantityError, match="is a number, but the claim 'u' contains u"):
        check("U[3]", "u", construction=small)
    with pytest.raises(FormulaSyntaxError, match="unknown name 'os'"):
        check("U[3]", "os.system('x')", construction=small)


def test_every_listed_id_resolves(small):
    ids = quantity_ids(small)
    assert "N[3,2]@[1/2,1]" in ids and "matrix[3][3]" in ids and "y(u)@[1/2,1]" in ids
    for qid in ids:
        quantity(qid, small)


# -- the command line -------------------------------------------------------------------


def run(capsys, *argv):
    status = cli.main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


def test_cli_check_verdicts_and_exit_status(capsys):
    status, out, _ = run(capsys, "check", "N[5,2]@[1/3,1/2]", "2(3u-1)^2")
    assert status == 0 and "verdict:  exact" in out
    status, out, _ = run(capsys, "check", "N[4,2]@[1/3,1/2]", "--", "-36u^2-30u-11/2")
    assert status == 1 and "coefficient of u: claimed -30, exact 30" in out
    status, out, _ = run(capsys, "check", "N[4,2]@[1/3,1/2]", "--claim=-36u^2+30u-11/2")
    assert status == 0


def test_cli_check_json_and_lookup(capsys):
    status, out, _ = run(capsys, "check", "w[8]", "2,21", "--format", "json")
    data = json.loads(out)
    assert status == 1 and data["verdict"] == "last-digit slip" and data["correction"] == "2,22"
    status, out, _ = run(capsys, "check", "U[4]")
    assert status == 0 and "1/6" in out


def test_cli_check_with_a_data_file(capsys, tmp_path):
    path = tmp_path / "points.csv"
    path.write_text("0 0\n1 2\n3 2\n4 0\n")
    status, out, _ = run(capsys, "check", "--data", str(path), "--degree", "2", "--weights", "unit", "P[2].x", "15/4")
    assert status == 0
    status, out, _ = run(capsys, "check", "--list", "--data", str(path), "--degree", "2")
    assert "N[3,2]@[1/2,1]" in out.split()


def test_cli_check_bad_input_exits_2_with_one_line(capsys):
    status, out, err = run(capsys, "check", "w[8]", "__import__('os')")
    assert status == 2 and out == "" and err.startswith("symnurbs: error: unknown name '__import__'")
    assert err.count("\n") == 1
    status, _, err = run(capsys, "check", "nonsense", "1")
    assert status == 2 and "unknown quantity id" in err
    status, _, err = run(capsys, "check")
    assert status == 2 and "give a quantity id" in err


def test_a_latex_decimal_comma_claim_is_judged_like_a_plain_one(capsys):
    """``2{,}54`` (LaTeX's decimal comma) is the number 2,54: the same verdict and the
    same misprint notes as the plain claim, never a traceback (it raised ValueError in
    the misprint notes before)."""
    from symnurbs.cli import main

    for latex, plain in (("2{,}54", "2,54"), ("2{,}35", "2,35")):
        assert main(["check", "w[0]", latex]) == 1
        judged_latex = capsys.readouterr().out.replace(latex, plain)
        assert main(["check", "w[0]", plain]) == 1
        assert judged_latex == capsys.readouterr().out
    assert main(["check", "w[0]", "2{,}35"]) == 1
    assert "two adjacent digits swapped (2.35 for 2.53)" in capsys.readouterr().out
