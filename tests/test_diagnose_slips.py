"""Diagnoses of slips in the sums of the parameters, knots and centroid (issue 25,
item 2): each planted slip, computed here independently with the mpmath reference
(and SymPy for the exact claims), is named; correct claims and wrong claims that are
no such slip get no diagnosis."""

from __future__ import annotations

import sympy
from mpmath import mp

import reference
from symnurbs.checking.verify import EXACT, ROUNDED, WRONG, Construction, check
from symnurbs.cli.program import main
from symnurbs.construction import thesis

POINTS = [[sympy.Rational(str(c)) for c in q] for q in thesis.POINTS]
P = 3
DPS = 50


def _q():
    return reference._points(thesis.POINTS)


def _decimal(x, places: int = 12) -> str:
    with mp.workdps(DPS):
        return mp.nstr(x, places + 2, strip_zeros=False) if abs(x) < 1 else mp.nstr(x, places + 2)


def _check(qid, claim, **construction):
    base = Construction.thesis()
    return check(qid, claim, construction=base.evolve(**construction) if construction else base, diagnosis=True)


def _named(result, words: str) -> bool:
    return any(words in d for d in result.differences)


def _slips(result) -> list[str]:
    return [d for d in result.differences if not d.startswith("the claim's value")]


# -- centroid knots (Def. 9) -----------------------------------------------------------------


def _centroid_knot(l, j, leave_out=None):
    with mp.workdps(DPS):
        total = mp.fsum(l[k] for k in range(1, len(l)) if k != leave_out)
        return mp.fsum(l[1:j + 1]) / total


def test_a_distance_left_out_of_L_is_named_printed_and_exact():
    with mp.workdps(DPS):
        _, l = reference._centroid_distances(_q(), P)
        claim = _decimal(_centroid_knot(l, 3, leave_out=4))
    result = _check("U[6]", claim, knots="centroid")
    assert result.verdict == WRONG
    assert _named(result, "l_4 is left out of the sum L = l_1 + … + l_6")
    # the same slip written exactly, with SymPy's own distances
    ts = [POINTS[0]] + [[sum(POINTS[k][d] for k in range(j - 1, j + P + 1)) / (P + 2) for d in (0, 1)]
                        for j in range(1, 6)] + [POINTS[8]]
    ls = [sympy.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) for a, b in zip(ts[1:], ts)]
    exact_claim = sympy.sstr((ls[0] + ls[1] + ls[2]) / (sum(ls) - ls[3])).replace("**", "^")
    result = _check("U[6]", exact_claim, knots="centroid")
    assert result.verdict == WRONG and _named(result, "l_4 is left out of the sum L")


def test_the_last_distance_left_out_is_the_range_printed_in_def_9():
    with mp.workdps(DPS):
        _, l = reference._centroid_distances(_q(), P)
        claim = _decimal(_centroid_knot(l, 2, leave_out=6))
    result = _check("U[5]", claim, knots="centroid")
    assert _named(result, "l_6 is left out of the sum L") and _named(result, "printed in Def. 9")


def test_centroids_of_the_wrong_points_are_named():
    q = _q()
    with mp.workdps(DPS):
        ts = [q[0]] + [[mp.fsum(q[k][d] for k in range(j - 1, j + P)) / (P + 1) for d in (0, 1)]
                       for j in range(1, 6)] + [q[8]]
        l = [None] + [reference._dist(ts[k], ts[k - 1]) for k in range(1, len(ts))]
        claim = _decimal(_centroid_knot(l, 2))
    result = _check("U[5]", claim, knots="centroid")
    assert _named(result, "the centroids T_j are of the wrong points: the p + 1 = 4 points Q_{j-1} … Q_{j+p-1}")


def test_a_numerator_with_one_distance_too_many_is_the_next_knot():
    with mp.workdps(DPS):
        _, l = reference._centroid_distances(_q(), P)
        claim = _decimal(_centroid_knot(l, 3))
    result = _check("U[5]", claim, knots="centroid")
    assert _named(result, "one distance too many in the numerator")


# -- averaging knots (Def. 8) and parameters (Def. 10–12) ------------------------------------


def _average(H, lo, hi, by=P):
    with mp.workdps(DPS):
        return mp.fsum(H[lo:hi + 1]) / by


def test_a_chord_for_a_centripetal_root_in_the_averaging_knots():
    with mp.workdps(DPS):
        chord = reference._parameters(_q(), "chord")
        claim = _decimal(_average(chord, 2, 4))  # u_5 averages h_2, h_3, h_4
    result = _check("U[5]", claim, knots="average", parametrization="centripetal")
    assert result.verdict == WRONG
    assert _named(result, "a chord for a centripetal root: the knots average the chord parameters")


def test_the_wrong_window_of_the_averaging_knot():
    with mp.workdps(DPS):
        chord = reference._parameters(_q(), "chord")
        claim = _decimal(_average(chord, 3, 5))
    result = _check("U[5]", claim, knots="average", parametrization="chord")
    assert _named(result, "the window of the average is shifted by one: (1/3)·(h_3 + h_4 + h_5) instead of "
                          "(1/3)·(h_2 + h_3 + h_4)")


def test_a_parameter_left_out_of_the_average():
    with mp.workdps(DPS):
        chord = reference._parameters(_q(), "chord")
        claim = _decimal((chord[2] + chord[4]) / 3)
    result = _check("U[5]", claim, knots="average", parametrization="chord")
    assert _named(result, "h_3 is left out of the sum of the average (1/3)·(h_2 + h_3 + h_4)")


def test_chord_lengths_for_the_centripetal_roots_of_a_parameter():
    with mp.workdps(DPS):
        claim = _decimal(reference._parameters(_q(), "chord")[3])
    result = _check("H[centripetal][3]", claim)
    assert _named(result, "the chord lengths (Def. 11) were summed, not their square roots")


def test_a_chord_length_left_out_of_the_total():
    q = _q()
    with mp.workdps(DPS):
        d = [reference._dist(q[j], q[j - 1]) for j in range(1, 9)]
        claim = _decimal(mp.fsum(d[:3]) / (mp.fsum(d) - d[1]))
    result = _check("H[chord][3]", claim)
    assert _named(result, "d_2 is left out of the total length L = d_1 + … + d_8")


def test_a_point_left_out_of_the_centroid():
    q = _q()
    with mp.workdps(DPS):
        claim = _decimal(reference._centroid([p for k, p in enumerate(q) if k != 3])[0])
    result = _check("T.x", claim)
    assert _named(result, "Q_3 is left out of eq. (13)")


def test_a_weight_of_the_wrong_centroid_and_one_without_its_root():
    q = _q()
    with mp.workdps(DPS):
        wrong = reference._centroid([p for k, p in enumerate(q) if k != 1])
        claim = _decimal(mp.sqrt(reference._dist(q[4], wrong)))
        no_root = _decimal(reference._dist(q[4], reference._centroid(q)))
    assert _named(_check("w[4]", claim), "the centroid of the wrong points: Q_1 is left out of T")
    assert _named(_check("w[4]", no_root), "the square root of Def. 13 is missing")


# -- no false diagnosis ------------------------------------------------------------------------


CASES = [("U[6]", {"knots": "centroid"}), ("U[5]", {"knots": "average", "parametrization": "centripetal"}),
         ("H[chord][3]", {}), ("H[centripetal][5]", {}), ("T.y", {}), ("U[5]", {}), ("w[3]", {})]


def _reference_value(qid, construction):
    q = _q()
    with mp.workdps(DPS):
        if qid.startswith("H"):
            name = qid[2:qid.index("]")]
            return reference._parameters(q, name)[int(qid.split("[")[-1][:-1])]
        if qid.startswith("T"):
            return reference._centroid(q)["xy".index(qid[-1])]
        if qid.startswith("w"):
            return reference._weights(q, "centroid")[int(qid[2:-1])]
        H = reference._parameters(q, construction.get("parametrization", "uniform"))
        return reference._knots(q, H, P, construction.get("knots", "uniform"))[int(qid[2:-1])]


def test_correct_claims_get_no_diagnosis():
    for qid, construction in CASES:
        value = _reference_value(qid, construction)
        result = _check(qid, _decimal(value), **construction)
        assert result.verdict in (EXACT, ROUNDED) and result.differences == (), (qid, result)


def test_a_wrong_claim_that_is_no_slip_gets_no_diagnosis():
    for qid, construction in CASES:
        with mp.workdps(DPS):
            value = _reference_value(qid, construction) + mp.mpf("0.0123")
        result = _check(qid, _decimal(value), **construction)
        assert result.verdict == WRONG and _slips(result) == [], (qid, result.differences)


def test_two_printed_decimals_are_too_few_to_name_a_slip():
    with mp.workdps(DPS):
        _, l = reference._centroid_distances(_q(), P)
        claim = mp.nstr(_centroid_knot(l, 3, leave_out=4), 2)
    assert _slips(_check("U[6]", claim, knots="centroid")) == []


def test_the_command_line_names_the_slip(capsys):
    with mp.workdps(DPS):
        _, l = reference._centroid_distances(_q(), P)
        claim = _decimal(_centroid_knot(l, 3, leave_out=4))
    assert main(["check", "U[6]", claim, "--knots", "centroid"]) == 1
    out = capsys.readouterr().out
    assert "l_4 is left out of the sum L = l_1 + … + l_6" in out and "≈" in out
