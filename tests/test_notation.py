"""One notation in every writer (issue 25, item 1), as properties: every kind of
quantity rendered by every writer -- ``check`` (text and JSON), ``explain`` (text,
Markdown, LaTeX, JSON), ``interpolate --exact`` and the text of ``thesis`` and
``interpolate`` -- with ``^`` for powers, the thesis's subscripts, one ≈ on each
decimal that is not the value, the exact value where one exists and is short, the
same value in every writer, sums whose index advances, and no ``/ (1)``."""

from __future__ import annotations

import json
import re

import mpmath
import pytest
import sympy

import reference
from symnurbs.checking.explain import explain
from symnurbs.cli.program import main
from symnurbs.construction import thesis
from symnurbs.kernel import notation

#: (id, construction options, kind): every kind of quantity the writers show.
KINDS = [
    ("U[4]", [], "rational"),
    ("T.x", [], "rational"),
    ("w[0]", [], "radical"),
    ("H[chord][3]", [], "quotient of radicals"),
    ("U[5]", ["--knots", "centroid"], "quotient of radicals"),
    ("P[1].y", [], "long radical"),
    ("P[1].x", ["--weights", "unit"], "rational"),
    ("P[1].y", ["--param", "chord"], "certified only"),
    ("matrix[4][5]", [], "radical"),
    ("N[4,2]@[1/3,1/2]", [], "polynomial"),
    ("R[2,3]@[1/3,1/2]", [], "decimal function"),
]
NUMBERS = [k for k in KINDS if k[2] not in ("polynomial", "decimal function")]

#: Subscripts the thesis braces, written bare: N_10,0, N_c,3, P_12, h_(i-p).
BARE = re.compile(r"(?<![A-Za-z0-9_{\\])[A-Za-z]_(?:[0-9a-z]+(?:\.\.[0-9a-z]+)?,[0-9a-z]|\d{2,}|\()")
DECIMAL = re.compile(r"(?<![\w.^(/])-?\d+\.\d+(?:e-?\d+)?")


def _run(capsys, *argv) -> str:
    main(list(argv))
    return capsys.readouterr().out


def _texts(capsys, qid, options):
    """Every plain text the writers give for one quantity: name -> text."""
    derivation = explain(qid, **_keywords(options))
    out = {
        "check": _run(capsys, "check", qid, *options),
        "check json": _run(capsys, "check", qid, *options, "--format", "json"),
        "explain": derivation.text(),
        "explain json": derivation.render("json"),
    }
    # Markdown's words (its formulas are LaTeX, checked apart)
    out["markdown words"] = re.sub(r"\*\*([^*]+)\*\*", r"\1", re.sub(r"\$[^$]*\$", "", derivation.markdown()))
    return derivation, out


def _keywords(options):
    names = {"--param": "parametrization", "--knots": "knots", "--weights": "weights"}
    chosen = {names[a]: b for a, b in zip(options[::2], options[1::2])}
    return {"data": thesis.POINTS, **chosen} if chosen else {}


def _json_strings(document) -> list[str]:
    """The strings of a JSON document, without its LaTeX."""
    if isinstance(document, dict):
        return [s for k, v in document.items() if k != "latex" for s in _json_strings(v)]
    if isinstance(document, list):
        return [s for v in document for s in _json_strings(v)]
    return [document] if isinstance(document, str) else []


@pytest.mark.parametrize("qid, options, kind", KINDS, ids=[f"{q}{''.join(o)}" for q, o, _ in KINDS])
def test_every_writer_writes_the_one_notation(capsys, qid, options, kind):
    derivation, texts = _texts(capsys, qid, options)
    for writer, text in texts.items():
        strings = _json_strings(json.loads(text)) if writer.endswith("json") else [text]
        for s in strings:
            assert "**" not in s, (writer, s)  # ^ for powers
            assert "= ≈" not in s and "≈ ≈" not in s, (writer, s)  # one ≈
            assert not BARE.search(s), (writer, s)  # N_{10,0}, P_{12}
            assert "/ (1)" not in s, (writer, s)
    # the value line of check and of explain: ≈ exactly when the value is not written exactly
    check_value = texts["check"].splitlines()[1].strip()
    explain_value = texts["explain"].splitlines()[-1].split("value: ", 1)[1]
    for shown in (check_value, explain_value):
        if kind in ("rational", "polynomial"):
            assert "≈" not in shown, shown
        else:
            assert "≈" in shown, shown
        for number in DECIMAL.findall(shown.split("≈")[0]) if "≈" in shown else ():
            pytest.fail(f"a decimal before ≈: {number} in {shown}")
    # LaTeX: one \approx, never "= \approx"; \approx where the text has ≈
    for step in derivation.steps:
        assert not re.search(r"=\s*\\approx", step.latex), step.latex
    assert "**" not in derivation.latex()
    latex_value = derivation.markdown().rsplit("**value**:", 1)[1]
    assert ("\\approx" in latex_value) == (kind not in ("rational", "polynomial")), latex_value


def _decimal_of(shown: str) -> mpmath.mpf:
    return mpmath.mpf(shown.split("≈")[-1].strip())


@pytest.mark.parametrize("qid, options, kind", NUMBERS, ids=[f"{q}{''.join(o)}" for q, o, _ in NUMBERS])
def test_every_writer_gives_the_same_value_exact_where_short(capsys, qid, options, kind):
    derivation, texts = _texts(capsys, qid, options)
    check_json = json.loads(texts["check json"])
    explain_json = json.loads(texts["explain json"])["value"]
    exact_forms = [check_json["exact"], explain_json["exact"]]
    if kind == "certified only":
        assert exact_forms == [None, None]
    else:
        # the exact value exists and is short: every writer gives it, and they agree
        assert None not in exact_forms, exact_forms
        values = [sympy.sympify(e) for e in exact_forms]  # our own output, ^ included
        assert all(abs(sympy.N(v - values[0], 60)) < sympy.Float(10) ** -50 for v in values), exact_forms
        if kind != "rational":
            assert check_json["value"].startswith(notation.power_text(check_json["exact"]) + " ≈ ")
    if kind == "rational":
        assert check_json["value"] == check_json["exact"] and texts["explain"].endswith(f"value: {check_json['exact']}")
        return
    with mpmath.workdps(30):
        decimals = [_decimal_of(check_json["value"]), _decimal_of(texts["explain"].splitlines()[-1])]
        assert abs(decimals[0] - decimals[1]) <= abs(decimals[0]) * mpmath.mpf(10) ** -13


def test_the_exact_forms_agree_with_interpolate_exact_and_the_reference(capsys):
    lines = dict(line.split(" = ", 1) for line in _run(capsys, "interpolate", "thesis", "--exact").splitlines()
                 if " = " in line and not line.startswith("#"))
    ref = reference.reference_curve(thesis.POINTS, 3, "uniform", "uniform", "centroid", dps=40)
    check_json = json.loads(_run(capsys, "check", "P[1].y", "--format", "json"))
    assert check_json["exact"] == lines["P[1].y"]
    with mpmath.workdps(40):
        value = mpmath.mpf(sympy.N(sympy.sympify(lines["P[1].y"]), 40))
        assert abs(value - ref["control_points"][1][1]) < mpmath.mpf(10) ** -35


def test_a_claimed_exact_radical_shows_the_exact_value(capsys):
    exact = json.loads(_run(capsys, "check", "P[1].y", "--format", "json"))["exact"]
    out = _run(capsys, "check", "P[1].y", exact)
    line = next(l for l in out.splitlines() if l.strip().startswith("exact:"))
    assert line.split("exact:", 1)[1].strip().startswith(exact) and "≈ 1.88514969" in line


def test_a_printed_decimal_verdict_marks_the_decimal(capsys):
    out = _run(capsys, "check", "P[1].y", "1.885")
    assert "≈ 1.885150" in out
    out = _run(capsys, "check", "w[0]", "2.53")
    assert "sqrt(2)*13345^(1/4)/6 ≈ 2.53334" in out or "13345^(1/4)*sqrt(2)/6 ≈ 2.53334" in out


# -- sums whose index advances -----------------------------------------------------------------


@pytest.mark.parametrize("degree", [2, 3])
def test_explain_sums_advance_their_index(degree):
    n = len(thesis.POINTS) - 1
    for i in range(degree + 1, n + 1):
        j = i - degree
        step = explain(f"U[{i}]", degree=degree, data=thesis.POINTS, knots="centroid").steps[-2].text
        head = step.split(" / L", 1)[0].split(" = ", 1)[1].strip("()")
        indices = [int(x) for x in re.findall(r"l_\{?(\d+)\}?", head)]
        assert indices[0] == 1 and indices[-1] == j, step
        assert indices == list(range(1, j + 1)) or (j > 3 and "…" in head and len(indices) == 2), step
        # the value is a simplified quotient: no fraction inside the sums
        value = sympy.sympify(step.split(" = ")[-1].split(" ≈ ")[0])
        numerator, denominator = sympy.fraction(value)
        for part in (numerator, denominator):
            assert all(t.as_coeff_Mul()[0].is_Integer for t in sympy.Add.make_args(sympy.expand(part))), step
    steps = [s.text for s in explain("H[chord][5]").steps if s.text.startswith("partial sum")]
    for k, text in enumerate(steps, start=1):
        indices = [int(x) for x in re.findall(r"d_\{?(\d+)\}?", text.split(" = ")[1])]
        assert indices[-1] == k and (indices == list(range(1, k + 1)) or "…" in text), text


def test_notation_rules():
    assert notation.sub("N", 10, 0) == "N_{10,0}" and notation.sub("P", 1) == "P_1"
    assert notation.subscripts("eliminate N_1,0 and P_10") == "eliminate N_{1,0} and P_{10}"
    assert notation.equation("b_4", None, "-1.678") == "b_4 ≈ -1.678"
    assert notation.value_text("1/8", "0.125") == "1/8"
    assert notation.value_text("x" * (notation.SHORT + 1), "1.5") == "≈ 1.5"
    assert [notation.sum_text("l", 1, j) for j in (1, 2, 4)] == ["l_1", "l_1 + l_2", "l_1 + … + l_4"]


# -- text output -------------------------------------------------------------------------------


def test_no_quotient_by_one_and_no_bare_subscripts_in_the_text(capsys):
    for argv in (["interpolate", "thesis", "--weights", "unit"], ["interpolate", "thesis", "--degree", "2",
                                                                  "--weights", "unit", "--knots", "average"],
                 ["thesis"]):
        out = _run(capsys, *argv)
        assert "/ (1)" not in out and "**" not in out and not BARE.search(out), argv
    unit = _run(capsys, "interpolate", "thesis", "--weights", "unit")
    lines = [l for l in unit.splitlines() if l.startswith(("  x(u)", "  y(u)"))]
    assert lines and all(" / " not in l and l.split("(u) ", 1)[1].startswith("= ") for l in lines)
    centroid = _run(capsys, "interpolate", "thesis")
    lines = [l for l in centroid.splitlines() if l.startswith("  x(u)")]
    assert lines and all(l.startswith("  x(u) ≈ (") and ") / (" in l for l in lines)


def test_thesis_tables_have_fixed_places_and_labels(capsys):
    out = _run(capsys, "thesis")
    table = out.split("Table 1: control points", 1)[1].split("3.6", 1)[0].splitlines()[1:]
    assert table[0].split() == ["uniform", "chord", "centripetal"]
    rows = [l for l in table[1:] if l.strip()]
    assert [r.split()[0] for r in rows] == [f"P_{i}" for i in range(9)]
    numbers = re.findall(r"-?\d+(?:\.\d+)?", " ".join(r.split(None, 1)[1] for r in rows))
    assert all(n.isdigit() or len(n.split(".")[1]) == 4 for n in numbers)  # integers exact, others 4 places
    matrices = out.split("3.5 Collocation matrices", 1)[1].split("Table 1", 1)[0]
    heads = [l.split() for l in matrices.splitlines() if "R_{0,3}" in l]
    assert len(heads) == 3 and all(h[-9:] == [f"R_{{{j},3}}" for j in range(9)] for h in heads)
    labels = [l.split()[0] for l in matrices.splitlines() if l.strip().startswith("h_")]
    assert labels == [f"h_{r}" for r in range(9)] * 3
    header = " ".join(out.split("\n\n", 1)[0].split())
    assert "significant digits" in header and header.count("every digit proven") == 2


def test_the_json_contract_writes_the_notation_and_sympify_reads_it(capsys):
    document = json.loads(_run(capsys, "interpolate", "thesis", "--format", "json"))
    exact_lines = dict(line.split(" = ", 1) for line in _run(capsys, "interpolate", "thesis", "--exact").splitlines()
                       if " = " in line and not line.startswith("#"))
    weights = [w["exact"] for w in document["weights"]]
    assert all("**" not in w and "^" in w for w in weights)
    assert weights == [exact_lines[f"w[{i}]"] for i in range(len(weights))]
    with mpmath.workdps(40):
        ref = reference.weights(thesis.POINTS, "centroid", dps=40)
        for w, r in zip(weights, ref):
            assert abs(mpmath.mpf(sympy.N(sympy.sympify(w), 40)) - r) < mpmath.mpf(10) ** -35


def test_verdicts_and_diagnoses_write_the_notation(capsys):
    for argv in (["check", "N[4,2]@[1/3,1/2]", "-36u^2+30u-11/3"], ["check", "N[4,3]@[1/3,1/2]", "36u^3"],
                 ["check", "R[2,3]@[1/3,1/2]", "(2u-1)^3"], ["check", "w[0]", "2.5"],
                 ["check", "U[6]", "0.637289966764", "--knots", "centroid"]):
        out = _run(capsys, *argv)
        assert "**" not in out and "= ≈" not in out and not BARE.search(out), (argv, out)
