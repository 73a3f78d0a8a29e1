"""symnurbs check-solution: a corpus of worked solutions (Markdown, LaTeX in the
thesis's style) with the expected verdict and diagnosis of every claim and every
unreadable line; generated solutions with a planted mistake of each diagnosis kind;
bad input."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from symnurbs.checking.diagnose import recursion_variants
from symnurbs.checking.formula import parse
from symnurbs.classroom import check_solution, exercise_json, make_exercise, render_solution
from symnurbs.classroom.mistakes import mistake_kind
from symnurbs.classroom.reading import _MARKUP, RELATION
from symnurbs.errors import ClassroomError

HERE = Path(__file__).resolve().parent
CORPUS = HERE / "solutions"
ENV = {**os.environ, "PYTHONPATH": str(HERE.parent)}


def _run(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "symnurbs", *args], capture_output=True, env=ENV, input=stdin)


def _line_of(lines, needle):
    found = [n for n, line in enumerate(lines, start=1) if needle in line]
    assert len(found) == 1, (needle, found)
    return found[0]


CORPUS_FILES = ["student-a.md", "student-b.tex", "thesis-style.tex"]


def _report(name):
    from symnurbs.checking.quantities import Construction
    text = (CORPUS / name).read_text(encoding="utf-8")
    expected = json.loads((CORPUS / name.rsplit(".", 1)[0]).with_suffix(".expected.json").read_text(encoding="utf-8"))
    construction = Construction.thesis() if expected["data"] == "thesis" else None
    return text, expected, check_solution(text, construction)


@pytest.mark.parametrize("name", CORPUS_FILES)
def test_corpus_every_claim_has_its_expected_verdict(name):
    text, expected, report = _report(name)
    lines = text.split("\n")
    got = [(c.line, c.id, c.verdict, c) for c in report.claims]
    want = []
    for needle, qid, verdict, kind in expected["claims"]:
        want.append((_line_of(lines, needle), qid, verdict, kind))
    assert [(line, qid, verdict) for line, qid, verdict, _ in got] == [(line, qid, v) for line, qid, v, _ in want]
    for (_, _, _, claim), (_, _, verdict, kind) in zip(got, want):
        if kind is None:
            continue
        if verdict == "wrong":
            assert kind in {mistake_kind(d) for d in claim.diagnosis}, (claim.text, claim.diagnosis)
            assert claim.expected
        else:
            assert kind in claim.reason, (claim.text, claim.reason)
    assert report.score() == expected["score"]


@pytest.mark.parametrize("name", CORPUS_FILES)
def test_every_line_with_a_relation_is_read_or_reported(name):
    text, _, report = _report(name)
    seen = {c.line for c in report.claims} | set(report.data_lines)
    for n, line in enumerate(text.split("\n"), start=1):
        if RELATION.search(line) and not _MARKUP.match(line):  # LaTeX comments and preamble are markup
            assert n in seen, (n, line)


def test_cli_json_contract_and_formats(tmp_path):
    out = _run("check-solution", str(CORPUS / "student-a.md"), "--format", "json")
    assert out.returncode == 1  # there are wrong claims
    data = json.loads(out.stdout)
    assert set(data["score"]) == {"right", "wrong", "not_understood"}
    for c in data["claims"]:
        assert {"line", "text", "id", "verdict", "expected", "diagnosis"} <= set(c)
        assert c["verdict"] in ("right", "wrong", "not understood")
    report = check_solution((CORPUS / "student-a.md").read_text(encoding="utf-8"))
    for fmt in ("text", "markdown", "html", "latex"):
        rendered = render_solution(report, fmt)
        assert "score" in rendered.lower()
    from test_latex import compile_tex
    compile_tex(tmp_path, "checked", render_solution(report, "latex"))


def _variant_solution(v, claims):
    head = "Data: " + ", ".join(f"Q_{i} = [{p[0]}; {p[1]}]" for i, p in enumerate(v.points))
    head += f", p = {v.degree}, {v.parametrization} parameters, {v.knots} knots, {v.weights} weights.\n"
    return head + "\n".join(claims) + "\n"


def test_generated_planted_mistakes_of_each_kind_are_diagnosed():
    """For several seeds: a mistake planted with the checking layer's own recursion
    variants (0/0 as 1, a wrong knot difference), a sign, a shifted span, a swapped
    index, a neighbouring index, a data point for a control point, w without its root."""
    kinds_seen = set()
    for seed in range(1, 5):
        v = make_exercise(seed, 1).variants[0]
        c = v.construction()
        curve = c.curve()
        knots = curve.knots
        answers = v.answers()
        lines, expect = [], []
        for qid, answer in answers.items():
            if not qid.startswith("N[") or "@" not in qid:
                continue
            i, k = (int(x) for x in qid[2:qid.index("]")].split(","))
            span = qid.split("@")[1]
            a, b = span[1:-1].split(",")
            j = [t for t in range(len(knots) - 1) if knots[t] != knots[t + 1] and str(knots[t]) == a][0]
            for description, value in recursion_variants(knots, i, k, j):
                text = sympy.sstr(sympy.expand(value)).replace("**", "^")
                kind = mistake_kind(description)
                lines.append(f"N_{{{i},{k}}}(u) = {text} on [{a}, {b})")
                expect.append(kind)
            neg = sympy.sstr(sympy.expand(-parse(answer).expr)).replace("**", "^")
            lines.append(f"N_{{{i},{k}}}(u) = {neg} on [{a}, {b})")
            expect.append("got the sign wrong")
        lines.append(f"h_2 = {answers['H[1]']}")
        expect.append("took the neighbouring index")
        q1 = v.points[1]
        lines.append(f"P_1 = [{q1[0]}; {q1[1]}]")
        expect += ["took Q_i for P_i", "took Q_i for P_i"]
        w1 = int(answers["w[1]"])
        if w1 > 1:
            lines.append(f"w_1 = {w1 * w1}")
            expect.append("forgot the square root in w_i")
        report = check_solution(_variant_solution(v, lines))
        claims = [r for r in report.claims if r.line > 1]
        assert len(claims) == len(expect)
        for claim, kind in zip(claims, expect):
            if claim.verdict == "right":  # a planted variant equal to the right function
                continue
            assert claim.verdict == "wrong", claim
            assert kind in {mistake_kind(d) for d in claim.diagnosis}, (claim.text, claim.diagnosis)
            kinds_seen.add(kind)
    assert {"took 0/0 as 1", "divided by a wrong knot difference", "got the sign wrong",
            "took the neighbouring index", "took Q_i for P_i"} <= kinds_seen


def test_data_thesis_on_the_command_line():
    out = _run("check-solution", str(CORPUS / "thesis-style.tex"), "--data", "thesis", "--format", "json")
    data = json.loads(out.stdout)
    assert out.returncode == 1 and data["score"] == {"right": 6, "wrong": 3, "not_understood": 0}


def test_a_solution_without_data_is_refused():
    with pytest.raises(ClassroomError, match="states no data"):
        check_solution("h_1 = 1/3\n")
    out = _run("check-solution", "-", stdin=b"h_1 = 1/3\n")
    assert out.returncode == 2 and b"states no data" in out.stderr and b"Traceback" not in out.stderr


def test_key_and_variant(tmp_path):
    key = tmp_path / "key.json"
    key.write_text(json.dumps(exercise_json(make_exercise(1, 2))), encoding="utf-8")
    other = tmp_path / "other.json"
    other.write_text(json.dumps(exercise_json(make_exercise(2, 2))), encoding="utf-8")
    v = make_exercise(1, 2).variants[0]
    own = tmp_path / "own.md"
    own.write_text(_variant_solution(v, [f"h_1 = {v.answers()['H[1]']}"]), encoding="utf-8")
    good = _run("check-solution", str(own), "--key", str(key), "--variant", "1-01", "--format", "json")
    data = json.loads(good.stdout)
    # with the key's data the stated points are claims too: right for the variant's own data
    assert good.returncode == 0 and data["score"] == {"right": 9, "wrong": 0, "not_understood": 0}
    solution = str(CORPUS / "student-a.md")  # the data of another variant: its points are wrong
    other_variant = json.loads(_run("check-solution", solution, "--key", str(key), "--variant", "1-02",
                                    "--format", "json").stdout)
    assert any(c["id"] == "Q[0].x" and c["verdict"] == "wrong" for c in other_variant["claims"])
    wrong_seed = _run("check-solution", solution, "--key", str(other), "--variant", "1-01")
    assert wrong_seed.returncode == 2 and b"no variant '1-01' in the key of seed 2" in wrong_seed.stderr
    lone = _run("check-solution", solution, "--key", str(key))
    assert lone.returncode == 2 and b"--key and --variant go together" in lone.stderr
    broken = tmp_path / "broken.json"
    broken.write_bytes(b"{\"seed\": 1, \"variants\": [{\"id\": 3}]}")
    bad = _run("check-solution", solution, "--key", str(broken), "--variant", "3")
    assert bad.returncode == 2 and b"malformed" in bad.stderr and b"Traceback" not in bad.stderr


def test_non_utf8_bytes_and_a_huge_file(tmp_path):
    text = (CORPUS / "student-a.md").read_bytes().replace(b"2. h_2 = 1/3", b"2. h_2 = 1/3 \xff\xfe")
    path = tmp_path / "latin.md"
    path.write_bytes(text)
    out = _run("check-solution", str(path), "--format", "json")
    assert out.returncode == 1 and b"Traceback" not in out.stderr
    assert b"not UTF-8" in out.stderr
    data = json.loads(out.stdout)
    assert len(data["claims"]) == 29  # every other claim still read
    huge = tmp_path / "huge.md"
    huge.write_bytes(b"h_1 = 1/3\n" * 1_000_000)
    out = _run("check-solution", str(huge))
    assert out.returncode == 2 and b"over the limit" in out.stderr and b"Traceback" not in out.stderr


def test_parse_latex_cannot_read_the_claims_themselves():
    """Why the claims' left sides are recognised by patterns and their values by
    check's grammar: SymPy's lark LaTeX parser refuses these (docs/classroom.md).
    If SymPy learns them, this test says so."""
    from sympy.parsing.latex import parse_latex
    for text in (r"N_{4,2}(u) = -36u^2 + 30u", r"w_1 \approx 2.54", r"2{,}54",
                 r"h_2 = \frac{|Q_1Q_0|}{d} = \frac{5}{10}"):
        with pytest.raises(Exception):
            parse_latex(text, backend="lark")
    assert parse_latex("2.54", backend="lark").is_Float  # the printed digits are lost


def test_reading_forms():
    """The forms a claim takes: vectors as pmatrix, \\left[ \\right] and (a, b); several
    claims on a line; an align row continuing the one above; display math over lines;
    prose around a plain-text claim; a whole x(u) as cases."""
    v = make_exercise(1, 1).variants[0]
    a = v.answers()
    px, py = a["P[1].x"], a["P[1].y"]
    lines = [
        f"$P_1 = \\begin{{pmatrix}} {px} \\\\ {py} \\end{{pmatrix}}$",
        f"$P_1 = \\left[ {px}; {py} \\right]$",
        f"P_1 = ({px}, {py})",
        f"$h_1 = {a['H[1]']},\\quad h_2 = {a['H[2]']}$",
        "\\begin{align}",
        f"  u_3 &= \\frac{{h_1 + h_2}}{{2}} \\\\",
        f"      &= {a['U[3]']}",
        "\\end{align}",
        "\\[",
        f"  w_0 = {a['w[0]']}",
        "\\]",
        f"So we get h_2 = {a['H[2]']} and the rest follows.",
    ]
    report = check_solution(_variant_solution(v, lines))
    got = [(c.id, c.verdict) for c in report.claims]
    assert got == [("P[1].x", "right"), ("P[1].y", "right")] * 3 + [
        ("H[1]", "right"), ("H[2]", "right"), (None, "not understood"), ("U[3]", "right"), ("w[0]", "right"),
        ("H[2]", "right")], got
    assert "intermediate step" in report.claims[8].reason


def test_a_number_without_decimals_claims_the_exact_value():
    """check reads '1' as printed with 0 decimals (2/3 correctly rounded); a hand answer
    '1' for h_2 = 2/3 is wrong, while '0.67' is right to its digits and '0.66' is not."""
    from symnurbs.classroom.solution import judge
    v = make_exercise(1, 1).variants[0]
    c = v.construction()
    assert v.answers()["H[2]"] == "2/3"
    assert judge("H[2]", "1", c).verdict == "wrong"
    assert "claims the exact value" in judge("H[2]", "1", c).diagnosis[0]
    assert judge("H[2]", "0.67", c).verdict == "right"
    wrong = judge("H[2]", "0.66", c)
    assert wrong.verdict == "wrong" and wrong.expected == "2/3 (to the printed digits: 0.67)"
    assert "truncated instead of rounding" in {mistake_kind(d) for d in wrong.diagnosis}


def test_a_whole_x_of_u_as_cases():
    import re as _re
    from symnurbs.checking.quantities import piece_text, quantity
    v = make_exercise(1, 1).variants[0]
    c = v.construction()
    pieces = [quantity(f"x(u)@{s}", c).pieces[0] for s in range(2)]

    def tex(piece):
        m = _re.match(r"^\((.*)\) / \((.*)\)$", piece_text(piece))
        return rf"\frac{{{m[1]}}}{{{m[2]}}}"

    body = tex(pieces[0]) + r" & u \in \langle 0, \tfrac12) \\ " + tex(pieces[1]) + r" & u \in \langle \tfrac12, 1 \rangle"
    right = check_solution(_variant_solution(v, [rf"\[ x(u) = \begin{{cases}} {body} \end{{cases}} \]"]))
    assert [(r.id, r.verdict) for r in right.claims if r.line > 1] == [("x(u)", "right")]
    second = tex(pieces[1])
    body_wrong = body.replace(second, second.replace("{-6u^2", "{6u^2"))
    assert body_wrong != body
    wrong = check_solution(_variant_solution(v, [rf"\[ x(u) = \begin{{cases}} {body_wrong} \end{{cases}} \]"]))
    assert [(r.id, r.verdict) for r in wrong.claims if r.line > 1] == [("x(u)", "wrong")]
