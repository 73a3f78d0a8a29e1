"""The thesis reproduction report (symnurbs.report, symnurbs thesis --report).

Expected verdicts are computed here, independently of symnurbs: exact values
from the definitions (Fractions) or from the naive 50-digit mpmath reference
tests/reference.py, classified by the rules of the issue.  Nothing of what the
report prints is copied into the expectations."""

import json
import os
import re
import sys
from fractions import Fraction as F
from pathlib import Path

import pytest
from mpmath import mp, mpf

from symnurbs import cli
from symnurbs import u
from symnurbs.checking.formula import parse
from symnurbs.checking.report import COMMAND, Report, thesis_report
from symnurbs.checking.verify import load_transcription

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference as ref  # noqa: E402

POINTS = [[F(1), F(2)], [F(3), F(2)], [F(5), F(7, 2)], [F(4), F(5)], [F(7), F(5)],
          [F(19, 2), F(7, 2)], [F(11), F(4)], [F(13), F(3)], [F(12), F(2)]]
N, P = 8, 3
KNOTS = [F(0)] * 4 + [F(k, 6) for k in range(1, 6)] + [F(1)] * 4
ORDER = ["exact", "correctly rounded", "last-digit slip", "wrong", "undefined"]


@pytest.fixture(scope="module")
def report():
    return thesis_report()


@pytest.fixture(scope="module")
def items():
    return {item["id"]: item for item in load_transcription()["items"]}


@pytest.fixture(scope="module")
def curves():
    return {m: ref.reference_curve(POINTS, P, m, "uniform") for m in ("uniform", "chord", "centripetal")}


# -- an independent classifier ---------------------------------------------------------


def decimals(printed: str, context) -> int:
    shown = printed.split(".")[1] if "." in printed else ""
    return max(len(shown), context or 0)


def classify(printed: str, exact, k: int) -> str:
    """The rules of the issue, on an exact Fraction or a 50-digit mpf."""
    p = F(printed)
    step, half = F(1, 10**k), F(1, 2 * 10**k)
    if isinstance(exact, F):
        d = abs(exact - p)
        return "exact" if d == 0 else "correctly rounded" if d <= half else "last-digit slip" if d <= step else "wrong"
    with mp.workdps(60):
        d = abs(exact - mpf(p.numerator) / p.denominator)
        margin = mpf(10) ** -35
        # an irrational value never sits on a boundary; make sure 50 digits decide
        assert abs(d - mpf(half.numerator) / half.denominator) > margin
        assert abs(d - mpf(step.numerator) / step.denominator) > margin
        if d <= mpf(half.numerator) / half.denominator:
            return "correctly rounded"
        return "last-digit slip" if d <= mpf(step.numerator) / step.denominator else "wrong"


def as_exact(value):
    """mpf results that are exactly 0 or 1 (structural zeros, rows of the identity)."""
    if isinstance(value, F):
        return value
    return F(int(value)) if value in (0, 1) else value


def reference_number(item_id, curves):
    """The exact value of a numeric item, from the definitions or the reference."""
    m = re.fullmatch(r"data\.Q\[(\d)\]\.([xy])", item_id)
    if m:
        return POINTS[int(m[1])]["xy".index(m[2])]
    m = re.fullmatch(r"H\[(\w+)\]\[(\d)\]", item_id)
    if m:
        return F(int(m[2]), N) if m[1] == "uniform" else as_exact(curves[m[1]]["parameters"][int(m[2])])
    m = re.fullmatch(r"U\[(\d+)\]", item_id)
    if m:
        return KNOTS[int(m[1])]
    m = re.fullmatch(r"T\.([xy])", item_id)
    if m:
        d = "xy".index(m[1])
        return sum(q[d] for q in POINTS) / len(POINTS)
    m = re.fullmatch(r"w\[(\d)\]", item_id)
    if m:
        return curves["uniform"]["weights"][int(m[1])]
    m = re.fullmatch(r"matrix\[(\w+)\]\[(\d)\]\[(\d)\]", item_id)
    if m:
        c = curves[m[1]]
        with mp.workdps(60):
            return as_exact(ref.rational_basis_function(int(m[3]), P, c["knots"], c["weights"], c["parameters"][int(m[2])]))
    m = re.fullmatch(r"P\[(\w+)\]\[(\d)\]\.([xy])", item_id)
    if m:
        i, d = int(m[2]), "xy".index(m[3])
        return POINTS[i][d] if i in (0, N) else curves[m[1]]["control_points"][i][d]
    return None


# -- the report as a whole -------------------------------------------------------------


def test_every_transcribed_item_appears_once_as_printed(report, items):
    assert [i.id for i in report.items] == list(items)
    for item in report.items:
        assert item.printed == items[item.id]["printed"]  # never "fixed"
        assert item.place == items[item.id]["place"]
        assert item.verdict in ORDER


def test_totals_are_counted_from_the_items(report):
    counted = {v: 0 for v in ORDER}
    for item in report.items:
        counted[item.verdict] += 1
    assert report.totals() == counted
    assert sum(report.totals().values()) == len(report.items)
    inside = {v: 0 for v in ORDER}
    for item in report.items:
        for c in item.coefficients:
            inside[c["verdict"]] += 1
    assert report.coefficient_totals() == inside
    # a report of fewer items has its own totals: nothing is typed in
    first = Report(report.source, report.items[:40])
    assert first.totals() == {v: sum(1 for i in report.items[:40] if i.verdict == v) for v in ORDER}
    assert sum(first.totals().values()) == 40


def test_errata_are_exactly_the_incorrect_items(report):
    assert report.errata() == tuple(i for i in report.items if i.verdict in ORDER[2:])
    for item in report.errata():
        assert item.correction or item.verdict == "undefined"


# -- numbers -----------------------------------------------------------------------------


def test_every_printed_number_has_the_verdict_of_its_exact_value(report, items, curves):
    checked, mismatches = 0, []
    for item in report.items:
        exact = reference_number(item.id, curves)
        if exact is None:
            continue
        expected = classify(item.printed, exact, decimals(item.printed, items[item.id].get("decimals")))
        checked += 1
        if item.verdict != expected:
            mismatches.append((item.id, item.printed, item.verdict, expected))
    assert checked == 18 + 27 + 13 + 2 + 9 + 243 + 54
    assert mismatches == []


def test_known_misprinted_numbers_are_in_the_errata(report, items, curves):
    errata = {i.id for i in report.errata()}
    for item_id in ["w[5]", "w[8]", "matrix[uniform][2][4]", "matrix[uniform][7][5]", "matrix[centripetal][7][8]",
                    "matrix[chord][4][6]", "P[uniform][1].y"]:
        exact = reference_number(item_id, curves)
        printed = items[item_id]["printed"]
        expected = classify(printed, exact, decimals(printed, items[item_id].get("decimals")))
        assert expected in ("last-digit slip", "wrong")
        assert item_id in errata


def test_a_shifted_decimal_point_is_named(report, items, curves):
    for item_id in ["matrix[uniform][2][4]", "matrix[uniform][7][5]", "matrix[centripetal][7][8]"]:
        exact, printed = reference_number(item_id, curves), items[item_id]["printed"]
        # the printed digits, one place further right, round the exact value correctly
        assert classify(str(F(printed) / 10), exact, 4) in ("exact", "correctly rounded")
        assert any("decimal point shifted" in n for n in report.item(item_id).notes)
    assert not any("decimal point shifted" in n for n in report.item("matrix[chord][4][6]").notes)


def test_w8_is_explained_by_the_rounded_centroid_and_w5_is_not(report, items):
    t = (F(items["T.x"]["printed"]), F(items["T.y"]["printed"]))
    with mp.workdps(60):
        def weight(i):
            x, y = POINTS[i]
            return mp.sqrt(mp.sqrt((mpf(x.numerator) / x.denominator - mpf(t[0].numerator) / t[0].denominator) ** 2
                                   + (mpf(y.numerator) / y.denominator - mpf(t[1].numerator) / t[1].denominator) ** 2))
        w8, w5 = weight(8), weight(5)
    assert classify(items["w[8]"]["printed"], w8, 2) in ("exact", "correctly rounded")
    assert classify(items["w[5]"]["printed"], w5, 2) not in ("exact", "correctly rounded")
    assert any(n.startswith("the printed value is reproduced") for n in report.item("w[8]").notes)
    assert not any(n.startswith("the printed value is reproduced") for n in report.item("w[5]").notes)


# -- basis functions ---------------------------------------------------------------------


def _samples(a: F, b: F):
    """Four rational points inside each nonempty knot span of [a, b]."""
    knots = sorted(set(KNOTS))
    out = []
    for lo, hi in zip(knots, knots[1:]):
        if a <= lo and hi <= b:
            out += [lo + (hi - lo) * F(k, 5) for k in range(1, 5)]
    return out


def _printed_at(printed: str, x: F) -> F:
    value = parse(printed).expr.subs(u, x)
    return F(int(value.p), int(value.q))


def test_every_basis_piece_has_the_verdict_of_exact_cox_de_boor(report, items):
    mismatches = []
    for item_id, item in items.items():
        m = re.fullmatch(r"N\[(\d+),(\d)\]@\[([\d/]+),([\d/]+)\]", item_id)
        if not m:
            continue
        i, k, a, b = int(m[1]), int(m[2]), F(m[3]), F(m[4])
        equal = all(_printed_at(item["printed"], x) == ref.basis_function(i, k, KNOTS, x) for x in _samples(a, b))
        expected = "exact" if equal else "wrong"
        if report.item(item_id).verdict != expected:
            mismatches.append((item_id, report.item(item_id).verdict, expected))
    assert mismatches == []
    assert {"N[4,2]@[1/3,1/2]", "N[5,2]@[1/3,1/2]", "N[7,1]@[0,2/3]"} <= {i.id for i in report.errata()}


def test_misplaced_pieces_name_the_piece_they_are(report, items):
    """N_{7,1}'s printed pieces are shifted one span, and N_{5,2} on <1/3,1/2)
    repeats N_{4,2} on <1/2,2/3): the report names the exact piece each one is."""
    cases = {"N[7,1]@[0,2/3]": (7, 1, F(2, 3), F(5, 6)), "N[7,1]@[2/3,5/6]": (7, 1, F(5, 6), F(1)),
             "N[5,2]@[1/3,1/2]": (4, 2, F(1, 2), F(2, 3))}
    for item_id, (i, k, a, b) in cases.items():
        printed = items[item_id]["printed"]
        assert all(_printed_at(printed, x) == ref.basis_function(i, k, KNOTS, x) for x in _samples(a, b))
        twin = f"N[{i},{k}]@[{a},{b}]"
        assert any(twin in n for n in report.item(item_id).notes), report.item(item_id).notes


# -- formulas with printed decimals -------------------------------------------------------

_TERM = re.compile(r"([+-]?[\d.]+)(?:\*u(?:\^(\d))?)?")


def _expanded(text: str) -> dict[int, str]:
    """{power: printed coefficient} of an expanded polynomial such as -4126.69*u^3+...+2.53."""
    out = {}
    for m in _TERM.finditer(text):
        power = 0 if "*u" not in m[0] else int(m[2] or 1)
        out[power] = m[1].lstrip("+")
    return out


def _span_index(item_id: str) -> int:
    return int(F(re.search(r"@\[([\d/]+),", item_id)[1]) * 6)


def _label(part: str, power: int) -> str:
    return f"{part} {'1' if power == 0 else 'u' if power == 1 else f'u^{power}'}"


def test_coordinate_functions_coefficient_by_coefficient(report, items, curves):
    coords = curves["uniform"]["coordinates"]
    checked = 0
    for item_id, item in items.items():
        m = re.fullmatch(r"([xy])\(u\)@.*", item_id)
        if not m:
            continue
        d = "xy".index(m[1])
        piece = coords[_span_index(item_id)]
        numerator, denominator = item["printed"][1:-1].split(")/(")
        expected = {}
        for part, text, exact in (("numerator", numerator, piece["numerators"][d]),
                                  ("denominator", denominator, piece["denominator"])):
            for power, printed in _expanded(text).items():
                expected[_label(part, power)] = classify(printed, exact[power], decimals(printed, 2))
        got = {c["where"]: c["verdict"] for c in report.item(item_id).coefficients}
        assert got == expected, item_id
        assert report.item(item_id).verdict == max(expected.values(), key=ORDER.index)
        checked += 1
    assert checked == 12
    u2 = next(c for c in report.item("y(u)@[1/3,1/2]").coefficients if c["where"] == "numerator u^2")
    assert u2["verdict"] == "wrong"


def test_rational_basis_denominators_coefficient_by_coefficient(report, items, curves):
    coords = curves["uniform"]["coordinates"]
    for item_id, item in items.items():
        if not item_id.startswith("R[") or item["printed"] == "0":
            continue
        denominator = item["printed"].rsplit(")/(", 1)[1][:-1]
        exact = coords[_span_index(item_id)]["denominator"]
        got = {c["where"]: c["verdict"] for c in report.item(item_id).coefficients}
        for power, printed in _expanded(denominator).items():
            assert got[_label("denominator", power)] == classify(printed, exact[power], decimals(printed, 2)), item_id


def test_a_printed_weight_factor_and_its_rounded_weight(report, items, curves):
    """R_{2,3} on <1/3,1/2) is w_2·N_{2,3}/Σ w_j N_j with N_{2,3} = -(9/2)(2u-1)^3
    (3.3), so the printed -(13,59/2)(2u-1)^3 means 13,59 for 9·w_2; and 9 times
    the printed w_2 = 1,51 is 13,59 exactly."""
    w2 = curves["uniform"]["weights"][2]
    with mp.workdps(60):
        expected = classify("13.59", 9 * w2, 2)
    factor = report.item("R[2,3]@[1/3,1/2]").coefficients[0]
    assert factor["where"].startswith("numerator: the factor 13.59") and factor["verdict"] == expected
    assert 9 * F(items["w[2]"]["printed"]) == F("13.59")
    assert any(e.startswith("reproduced (exactly) with the weights as printed") for e in factor["explanations"])


# -- index ranges, the undefined error ----------------------------------------------------


def _count(bounds, env):
    def value(text):
        return sum((1 if s != "-" else -1) * (int(t) if t.isdigit() else env[t])
                   for s, t in re.findall(r"([+-]?)(\d+|[nmp])", text.replace(" ", "")))
    lo, hi = bounds
    return value(hi) - value(lo) + 1


def test_index_ranges_against_the_reference(report, items):
    knots = ref.knot_vector(POINTS, P, "uniform")
    centroids, distances = ref._centroid_distances(ref._points(POINTS), P)
    env = {"n": N, "p": P, "m": len(knots) - 1}
    uses = {  # how many indices the construction uses
        "range[Def.6].U": {"u_i": len(knots)},
        "range[Def.9].l": {"l_i": len(distances)},
        "range[Def.9].T": {"T_i": len(centroids) - 2},
        "range[Def.10].h": {"h_i": len(ref.parameters(POINTS, "uniform"))},
        "range[Def.13].w": {"w_i": len(ref.weights(POINTS))},
        "range[Def.7].u": {"zeros": P + 1, "interior": len(knots) - 2 * (P + 1), "ones": P + 1},
    }
    for item_id, counts in uses.items():
        bounds = items[item_id]["bounds"]
        right = all(_count(bounds[name], env) == count for name, count in counts.items())
        assert report.item(item_id).verdict == ("exact" if right else "wrong"), item_id
    assert report.item("range[Def.6].U").verdict == "wrong"
    assert report.item("range[Def.9].l").verdict == "wrong"
    assert "i = 1..n-p+1" in report.item("range[Def.9].l").correction
    assert "i = 0..m" in report.item("range[Def.6].U").correction


def test_chapter_4_error_is_undefined(report):
    item = report.item("error[chapter4]")
    assert item.verdict == "undefined" and item in report.errata()
    assert report.totals()["undefined"] == 1


# -- output ----------------------------------------------------------------------------


def test_json_report_from_the_command_line(capsys, report):
    assert cli.main(["thesis", "--report", "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["items"]) == len(report.items)
    for entry in data["items"]:
        assert {"id", "place", "quantity", "printed", "computed", "verdict"} <= set(entry)
    counted = {v: sum(1 for e in data["items"] if e["verdict"] == v) for v in ORDER}
    assert data["totals"] == counted
    assert data["errata"] == [i.id for i in report.errata()]


def test_markdown_report_lists_every_erratum(capsys, report):
    assert cli.main(["thesis", "--report"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("# The thesis reproduced")
    assert COMMAND in text
    errata = text.split("## Errata", 1)[1].split("## All items", 1)[0]
    for item in report.errata():
        assert f"`{item.id}`" in errata


def test_the_committed_errata_are_current(report):
    committed = Path(__file__).resolve().parent.parent / "docs" / "errata.md"
    assert committed.read_text(encoding="utf-8") == report.to_markdown(), f"regenerate with: {COMMAND}"


def test_why_names_every_incorrect_printed_number_and_the_notes(report):
    for item in report.errata():
        for c in item.coefficients:
            if c["verdict"] in ("last-digit slip", "wrong"):
                assert f"{c['where']}: {c['printed']} for {c['computed']}, {c['verdict']}" in item.why
        for note in item.notes:
            if not note.startswith("every incorrect printed number"):
                assert note in item.why
    # the incorrect printed numbers come first, then the notes
    slip = report.item("R[0,3]@[0,1/6]")
    assert slip.why.startswith("denominator u^3: 22.74 for ") and slip.why.endswith(slip.notes[-1])


# -- statements beyond numbers and formulas (symnurbs.checking.prose_claims) -------------


def _claim(report, claim_id):
    return report.claim(claim_id)


def _reference_matrix(curve):
    with mp.workdps(60):
        return [[ref.rational_basis_function(j, P, curve["knots"], curve["weights"], h) for j in range(N + 1)]
                for h in curve["parameters"]]


def test_the_matrix_of_the_system_is_not_tridiagonal(report, curves):
    """1.2: 'vznikne třídiagonální matice'. The reference matrices have nonzeros two
    places off the diagonal (p+1 = 4 in a row), so the claim is an erratum."""
    for name, curve in curves.items():
        matrix = _reference_matrix(curve)
        nonzero = [(i, j) for i in range(N + 1) for j in range(N + 1) if matrix[i][j] != 0]
        lower, upper = max(i - j for i, j in nonzero), max(j - i for i, j in nonzero)
        assert (lower, upper) == (2, 2)
        assert max(sum(1 for i, _ in nonzero if i == r) for r in range(N + 1)) == P + 1
        claim = _claim(report, "claim[1.2].tridiagonal")
        assert f"{name} H: nonzeros at -{lower} <= j - i <= {upper}, up to {P + 1} in a row" in claim.holds
    assert claim.verdict == "erratum" and claim in report.claim_errata()
    assert "třídiagonální" in claim.quote and "tridiagonal" in claim.claim


def test_equation_5_sums_over_its_own_row_index(report, curves):
    """Def. 6, (5): Σ_{i=0}^n R_{i,p}(h_i) P_i = Q_i. Read as printed the sum is one
    point for every row (the diagonal times P_i) and equals no Q_i."""
    curve = curves["uniform"]
    matrix = _reference_matrix(curve)
    with mp.workdps(60):
        literal = [mp.fsum(matrix[i][i] * curve["control_points"][i][d] for i in range(N + 1)) for d in range(2)]
        for q in POINTS:
            assert max(abs(literal[d] - mpf(q[d].numerator) / q[d].denominator) for d in range(2)) > 1
        # row i with a second index j is what holds
        for i, q in enumerate(POINTS):
            for d in range(2):
                row = mp.fsum(matrix[i][j] * curve["control_points"][j][d] for j in range(N + 1))
                assert abs(row - mpf(q[d].numerator) / q[d].denominator) < mpf(10) ** -40
    claim = _claim(report, "claim[Def.6].eq5-index")
    assert claim.verdict == "erratum"
    assert f"[{mp.nstr(literal[0], 6)}; {mp.nstr(literal[1], 6)}]" in claim.holds
    assert "none of the 9 points Q_i" in claim.holds and "Σ_{j=0}^n R_{j,p}(h_i)·P_j = Q_i" in claim.holds


def test_the_sum_of_the_centroid_lists_q5_misprinted(report):
    """3.4: T = 1/9([1; 2] + ... + [9; 5, 3, 5] + ...): the sixth listed term is not
    Q_5 = [9,5; 3,5], though the printed T is the centroid of the true points."""
    claim = _claim(report, "claim[3.4].T-sum")
    terms = re.findall(r"\[([^\]]*)\]", claim.quote.split("1/9 (", 1)[1].split(")", 1)[0])
    assert len(terms) == 9

    def read(term):
        x, y = term.split(";")
        return F(x.strip().replace(", ", ".")), F(y.strip().replace(", ", "."))

    wrong = []
    for k, term in enumerate(terms):
        try:
            if read(term) != tuple(POINTS[k]):
                wrong.append(k)
        except ValueError:
            wrong.append(k)
    assert wrong == [5] and terms[5] == "9; 5, 3, 5"
    t = [sum(q[d] for q in POINTS) / 9 for d in range(2)]
    assert [round(float(c), 2) for c in t] == [7.28, 3.33]  # the printed ≐ [7, 28; 3, 33]
    assert claim.verdict == "erratum"
    assert any("printed [9; 5, 3, 5]" in n and "Q_5 = [9,5; 3,5]" in n for n in claim.notes)
    assert "[7.28; 3.33]" in claim.holds


def test_the_rows_do_not_hold_functions_of_segments(report):
    """3.5: the rows hold 'R_{0,3} až po R_{8,3}' of 'the individual segments': 9
    functions for the 6 segments (nonempty spans) of the curve."""
    segments = len({(a, b) for a, b in zip(KNOTS, KNOTS[1:]) if a < b})
    assert segments == 6 != N + 1
    claim = _claim(report, "claim[3.5].rows")
    assert claim.verdict == "erratum" and f"the curve has {segments} segments" in claim.holds
    # each R_{j,3} is nonzero on the spans of its support ⟨u_j, u_{j+4})
    on = [sum(1 for a, b in zip(KNOTS, KNOTS[1:]) if a < b and KNOTS[j] <= a and b <= KNOTS[j + P + 1])
          for j in range(N + 1)]
    assert ", ".join(map(str, on)) in claim.holds


def test_claims_that_hold_against_the_reference(report, curves):
    with mp.workdps(60):
        for curve in curves.values():  # 3.5: P_0 = Q_0, P_8 = Q_8
            for k in (0, N):
                assert all(abs(curve["control_points"][k][d] - POINTS[k][d]) < mpf(10) ** -40 for d in range(2))
        samples = [F(k, 60) for k in range(61)]  # Note 1: Σ N_{i,3} = 1 on ⟨0, 1⟩
        assert all(abs(mp.fsum(ref.basis_function(i, P, KNOTS, x) for i in range(N + 1)) - 1) < mpf(10) ** -40
                   for x in samples)
        for name in ("uniform", "chord", "centripetal"):  # Def. 1: n+1 increasing values in ⟨0, 1⟩
            hs = ref.parameters(POINTS, name)
            assert len(hs) == N + 1 and hs[0] == 0 and hs[-1] == 1 and all(a < b for a, b in zip(hs, hs[1:]))
    for claim_id in ("claim[3.5].P0-P8", "claim[Note 1].partition", "claim[Def.1].H", "claim[Def.2].U",
                     "claim[Def.7-9].clamped", "claim[Def.7-9].m", "claim[3.3].lists", "claim[3.6].eq19",
                     "claim[3.5].right-hand-side", "claim[1].clamped", "claim[2.2].steps"):
        assert _claim(report, claim_id).verdict == "holds", claim_id


def test_qualified_claims(report):
    """2.1.1: 'all knot spans have the same length' holds for the 6 nonempty spans,
    not for the 6 zero-length ones at the clamped ends (Def. 2 counts them)."""
    lengths = [b - a for a, b in zip(KNOTS, KNOTS[1:])]
    assert sorted(set(lengths)) == [0, F(1, 6)] and lengths.count(0) == 2 * P
    spans = _claim(report, "claim[2.1.1].spans")
    assert spans.verdict == "holds with a qualification" and f"the other {2 * P} spans" in spans.holds
    # Def. 6 needs positive weights; Def. 13 gives 0 for a point at the centroid
    witness = [(0, 0), (1, 1), (4, 0), (-1, 3)]
    assert tuple(F(sum(q[d] for q in witness), 4) for d in range(2)) == (1, 1)
    weights = _claim(report, "claim[Def.4,6,13].weights")
    assert weights.verdict == "holds with a qualification" and "Q_1 = [1, 1] is the centroid" in weights.holds
    assert all(w > 0 for w in ref.weights(POINTS))


def test_a_growing_weight_moves_the_control_point_to_a_limit_not_to_q(report):
    """2.3: 'Se zvyšováním váhy w_i se … P_i přibližuje k … Q_i'. With w_i a
    million times larger (reference, mpmath) P_i is at the limit the report gives,
    which is not Q_i."""
    claim = _claim(report, "claim[2.3].weight")
    assert claim.verdict == "holds with a qualification"
    base = ref.weights(POINTS)
    for i in (1, 4, 7):
        m = re.search(rf"P_{i} -> \[([\d/]+); ([\d/]+)\]", claim.holds)
        limit = (F(m[1]), F(m[2]))
        with mp.workdps(60):
            ws = list(base)
            ws[i] = base[i] * 10**12
            big = ref.reference_curve(POINTS, P, "uniform", "uniform", weights=ws)["control_points"][i]
            assert all(abs(big[d] - mpf(limit[d].numerator) / limit[d].denominator) < mpf(10) ** -9 for d in range(2))
            assert (limit[0] - POINTS[i][0]) ** 2 + (limit[1] - POINTS[i][1]) ** 2 > F(1, 100)


def test_verdicts_are_computed_from_what_is_printed(monkeypatch):
    """Corrected printing turns an erratum into 'holds' (and a broken list into one):
    the verdicts come from the checks, not from the text."""
    from symnurbs.checking import prose_checks

    corrected = prose_checks.T_SUM.replace("[9; 5, 3, 5]", "[9, 5; 3, 5]")
    monkeypatch.setattr(prose_checks, "T_SUM", corrected)
    assert prose_checks.check_t_sum()[0] == "holds"
    monkeypatch.setattr(prose_checks, "EQ19_TERMS", prose_checks.EQ19_TERMS.replace("R_{8,3}(u)P_8", "R_{8,3}(u)P_7"))
    assert prose_checks.check_eq19()[0] == "erratum"
    assert prose_checks.parse_listed_points("[9, 5; 3, 5] [9; 5, 3, 5]") == [(F(19, 2), F(7, 2)), None]


def test_claims_in_every_format(capsys, report):
    verdicts = ["holds", "holds with a qualification", "erratum"]
    assert report.claims and all(c.verdict in verdicts for c in report.claims)
    assert report.claim_totals() == {v: sum(1 for c in report.claims if c.verdict == v) for v in verdicts}
    assert {"claim[1.2].tridiagonal", "claim[Def.6].eq5-index", "claim[3.4].T-sum"} <= {
        c.id for c in report.claim_errata()}
    assert cli.main(["thesis", "--report", "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [c["id"] for c in data["claims"]] == [c.id for c in report.claims]
    assert data["claim_errata"] == [c.id for c in report.claim_errata()]
    for entry in data["claims"]:
        assert {"id", "place", "quote", "gloss", "claim", "verdict", "holds"} <= set(entry)
    text = report.to_markdown()
    errata = text.split("## Errata in the statements", 1)[1].split("## All items", 1)[0]
    for claim in report.claim_errata():
        assert f"`{claim.id}`" in errata and claim.claim.replace("|", "\\|") in errata
    assert all(f"`{c.id}`" in text.split("## Statements of chapters 1–3", 1)[1] for c in report.claims)


def test_the_knot_span_notation_is_closed_in_the_list_of_symbols(report):
    """Def. 2 calls ⟨u_i, u_{i+1}⟩ half-open, the list of symbols calls ⟨a, b⟩ closed.
    Half-open, one N_{i,0} is 1 at an interior knot (the reference); closed, two are."""
    for knot in sorted(set(KNOTS[P + 1:-P - 1])):
        assert sum(ref.basis_function(i, 0, KNOTS, knot) for i in range(len(KNOTS) - 1)) == 1
        closed = [i for i in range(len(KNOTS) - 1) if KNOTS[i] < KNOTS[i + 1] and KNOTS[i] <= knot <= KNOTS[i + 1]]
        assert len(closed) == 2
    claim = _claim(report, "claim[Def.2].span")
    assert claim.verdict == "erratum" and "Σ_i N_{i,0}(u_k) = 2" in claim.holds
    assert "polootevřený" in claim.quote and "uzavřený interval" in claim.quote
    assert "N_{3,0}(1/6) = 1 and 0" in claim.holds  # 3.3: 1 on ⟨0, 1/6⟩ and 0 on ⟨1/6, 1⟩


def test_coordinates_are_rational_of_degree_p(report, curves):
    """Introduction: 'racionálními funkcemi p-tého stupně'; the reference pieces have
    cubic numerators and denominators (leading coefficients far from 0)."""
    for piece in curves["uniform"]["coordinates"]:
        assert len(piece["denominator"]) == P + 1 and abs(piece["denominator"][P]) > 1
        assert all(len(num) == P + 1 and abs(num[P]) > 1 for num in piece["numerators"])
    assert _claim(report, "claim[intro].rational").verdict == "holds"
