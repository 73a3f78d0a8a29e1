"""symnurbs exercise: hand-friendly data, every key value against the independent
mpmath reference (tests/reference.py) and against check, the bound on the answers,
the JSON contract, the LaTeX sheet compiling, the Moodle XML structure.

SYMNURBS_CLASSROOM_SEEDS=50 runs the key test over 50 seeds (default 10)."""

import base64
import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from fractions import Fraction

import mpmath
import pytest

from reference import reference_curve
from symnurbs.checking.verify import check
from symnurbs.classroom import exercise_json, load_key, make_exercise, moodle_xml, sheet_latex, sheet_markdown
from symnurbs.errors import ClassroomError

SEEDS = range(1, int(os.environ.get("SYMNURBS_CLASSROOM_SEEDS", "10")) + 1)
SETUPS = [("uniform", "uniform", "centroid", 2, 4), ("chord", "uniform", "unit", 2, 4),
          ("centripetal", "average", "unit", 2, 4), ("uniform", "average", "centroid", 3, 5),
          ("chord", "uniform", "centroid", 2, 4)]
NUMBER_TASKS = ("parameters", "knots", "weights", "value", "matrix", "control-points")


def _basis(i, p, knots, u):  # plain Cox-de Boor at a point, for matrix entries
    from reference import basis_function
    return basis_function(i, p, knots, u)


def _mpf(x):
    return mpmath.mpf(x.numerator) / x.denominator if isinstance(x, Fraction) else mpmath.mpf(x)


def _close(a, b, digits=25):
    a, b = _mpf(a), _mpf(b)
    return abs(a - b) <= mpmath.mpf(10) ** -digits * max(1, abs(b))


@pytest.mark.parametrize("seed", SEEDS)
def test_every_key_value_against_the_reference_and_check(seed):
    param, knots, weights, degree, count = SETUPS[seed % len(SETUPS)]
    ex = make_exercise(seed, 1, points=count, degree=degree, parametrization=param, knots=knots, weights=weights)
    v = ex.variants[0]
    points = [[mpmath.mpf(c.numerator) / c.denominator for c in p] for p in v.points]
    ref = reference_curve(points, degree, param, knots, weights, dps=40)
    construction = v.construction()
    n = len(v.points) - 1
    with mpmath.workdps(40):
        for qid, answer in v.answers().items():
            if "@" not in qid and qid.startswith("N["):
                from symnurbs.checking.pieces import check_function
                assert check_function(qid, answer, construction=construction).verdict == "exact", (qid, answer)
                continue
            assert check(qid, answer, construction=construction, alternatives=()).verdict == "exact", (qid, answer)
            if qid.startswith("N["):  # the polynomial at the span's midpoint against Cox-de Boor at the point
                from symnurbs.checking.formula import parse
                i, k = (int(x) for x in qid[2:qid.index("]")].split(","))
                a, b = (Fraction(x) for x in qid.split("@[")[1][:-1].split(","))
                mid = (a + b) / 2
                import sympy
                value = sympy.sympify(parse(answer).expr).subs(sympy.Symbol("u"), sympy.Rational(mid.numerator, mid.denominator))
                assert _close(Fraction(int(value.p), int(value.q)), _basis(i, k, ref["knots"], _mpf(mid)))
                continue
            value = None if "u" in answer else Fraction(answer)
            if qid.startswith("H["):
                assert _close(value, ref["parameters"][int(qid[2:-1])])
            elif qid.startswith("U["):
                assert _close(value, ref["knots"][int(qid[2:-1])])
            elif qid.startswith("w["):
                assert _close(value, ref["weights"][int(qid[2:-1])])
            elif qid.startswith("P["):
                i, c = int(qid[2:qid.index("]")]), "xy".index(qid[-1])
                assert _close(value, ref["control_points"][i][c])
            elif qid.startswith("matrix"):
                r, c = (int(x) for x in qid[7:-1].split("]["))
                h = ref["parameters"][r]
                num = _basis(c, degree, ref["knots"], h) * ref["weights"][c]
                den = sum(_basis(j, degree, ref["knots"], h) * ref["weights"][j] for j in range(n + 1))
                assert _close(value, num / den)
            elif qid.startswith(("x(u)", "y(u)")):
                from symnurbs.checking.quantities import quantity
                start = Fraction(qid.split("[")[1].split(",")[0])
                span = [s for s in ref["coordinates"] if _close(s["span"][0], start)]
                piece = quantity(qid, construction).pieces[0]
                d = "xy".index(qid[0])
                assert len(span) == 1
                for mine, theirs in zip(piece.numerator, span[0]["numerators"][d]):
                    assert _close(mine.fraction, theirs)
                for mine, theirs in zip(piece.denominator, span[0]["denominator"]):
                    assert _close(mine.fraction, theirs)
    # the bound: every rational in every answer within the digits, as the key says
    assert v.largest <= ex.digits == 4


def _integer_length(dx, dy):
    s = int(dx) ** 2 + int(dy) ** 2
    return math.isqrt(s) if math.isqrt(s) ** 2 == s else None


@pytest.mark.parametrize("seed", range(1, 6))
def test_chord_data_have_integer_chords_and_centripetal_square_chords(seed):
    for param in ("chord", "centripetal"):
        v = make_exercise(seed, 1, parametrization=param, weights="unit").variants[0]
        chords = [_integer_length(b[0] - a[0], b[1] - a[1]) for a, b in zip(v.points, v.points[1:])]
        assert all(c for c in chords), chords
        if param == "centripetal":
            assert all(math.isqrt(c) ** 2 == c for c in chords), chords
        for c in v.points:
            assert all(x.denominator == 1 for x in c)


@pytest.mark.parametrize("seed", range(1, 6))
def test_centroid_data_have_integer_weights(seed):
    for param in ("uniform", "chord"):
        v = make_exercise(seed, 1, parametrization=param, weights="centroid").variants[0]
        n = len(v.points)
        t = [sum(p[d] for p in v.points) / n for d in range(2)]
        for p in v.points:
            distance = _integer_length(p[0] - t[0], p[1] - t[1])
            assert distance and math.isqrt(distance) ** 2 == distance
        assert all(Fraction(v.answers()[f"w[{i}]"]).denominator == 1 for i in range(n))


def test_a_bound_that_cannot_be_met_is_refused_with_the_reason():
    with pytest.raises(ClassroomError, match=r"no data within 1-digit answers .*has \d-digit numbers"):
        make_exercise(1, 1, digits=1, tries=5)
    with pytest.raises(ClassroomError, match="unknown task 'splines'"):
        make_exercise(1, 1, tasks=["splines"])


def test_same_seed_same_set_and_json_contract():
    a, b = make_exercise(7, 3), make_exercise(7, 3)
    assert exercise_json(a) == exercise_json(b)
    data = exercise_json(a)
    assert data["seed"] == 7 and len(data["variants"]) == 3
    for v in data["variants"]:
        assert {"id", "points", "degree", "parametrization", "knots", "weights", "answers"} <= set(v)
        assert all(isinstance(c, str) for p in v["points"] for c in p)
        assert "H[1]" in v["answers"] and "P[1].x" in v["answers"] and "w[1]" in v["answers"]
    again = load_key(json.dumps(data))
    assert again.variant("7-02").answers() == a.variant("7-02").answers()
    with pytest.raises(ClassroomError, match="no variant '8-01' in the key of seed 7"):
        again.variant("8-01")


def test_cli_json_contract_and_bad_options():
    env = {**os.environ, "PYTHONPATH": os.path.dirname(os.path.dirname(os.path.abspath(__file__)))}
    out = subprocess.run([sys.executable, "-m", "symnurbs", "exercise", "--seed", "5", "--variants", "2",
                          "--format", "json"], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["seed"] == 5 and [v["id"] for v in data["variants"]] == ["5-01", "5-02"]
    bad = subprocess.run([sys.executable, "-m", "symnurbs", "exercise", "--tasks", "knots,foo"],
                         capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and "unknown task 'foo'" in bad.stderr and "Traceback" not in bad.stderr


def test_markdown_sheet_and_key():
    ex = make_exercise(2, 1)
    sheet, key = sheet_markdown(ex), sheet_markdown(ex, key=True)
    v = ex.variants[0]
    assert "at most 4 digits" in sheet and f"Variant {v.id}" in sheet
    assert v.answers()["H[1]"] not in sheet.split("Compute:")[1].split("\n")[1]  # no answers on the sheet
    assert "### Derivations" in key and "u_3" in key


def test_latex_sheet_and_key_compile(tmp_path):
    from test_latex import compile_tex
    ex = make_exercise(3, 2)
    for name, text in (("sheet", sheet_latex(ex)), ("key", sheet_latex(ex, key=True))):
        assert r"\begin{picture}" in text and r"\qbezier" in text
        compile_tex(tmp_path, name, text)


def test_moodle_xml_structure():
    ex = make_exercise(4, 2)
    root = ET.fromstring(moodle_xml(ex, 3))
    assert root.tag == "quiz"
    questions = root.findall("question")
    kinds = [q.get("type") for q in questions]
    assert kinds.count("category") == 2
    asked = sum(len({q.task for q in v.questions}) for v in ex.variants)  # one question per task and variant
    assert kinds.count("numerical") + kinds.count("cloze") == asked
    for q in questions:
        if q.get("type") == "category":
            assert q.find("category/text").text.startswith("$course$/symnurbs/seed 4/variant ")
            continue
        assert q.find("name/text").text
        text = q.find("questiontext")
        assert text.get("format") == "html" and "@@PLUGINFILE@@/curve-" in text.find("text").text
        f = text.find("file")
        assert f.get("encoding") == "base64" and f.get("name").endswith(".svg")
        assert ET.fromstring(base64.b64decode(f.text)).tag.endswith("svg")
        if q.get("type") == "numerical":
            answer = q.find("answer")
            assert answer.get("fraction") == "100"
            value, tolerance = Fraction(answer.find("text").text), Fraction(answer.find("tolerance").text)
            vid, task = q.find("name/text").text.split(" ", 1)
            (qid,) = [x.id for x in ex.variant(vid).questions if x.task == task]
            exact = Fraction(ex.variant(vid).answers()[qid])
            assert abs(value - exact) <= Fraction(1, 2 * 10**5)
            assert tolerance == Fraction(1, 2000) + Fraction(1, 200000)
        else:
            import re
            blanks = re.findall(r"\{1:NUMERICAL:=(-?[\d.]+):([\d.]+)\}", q.find("questiontext/text").text)
            vid, task = q.find("name/text").text.split(" ", 1)
            numbers = [Fraction(x.answer) for x in ex.variant(vid).questions if x.task == task and not x.is_function]
            assert blanks and len(blanks) >= len(numbers)
            if numbers and len(numbers) == len(blanks):  # a task of numbers: each blank is its value
                for (value, tolerance), exact in zip(blanks, numbers):
                    assert abs(Fraction(value) - exact) <= Fraction(1, 2 * 10**5)
