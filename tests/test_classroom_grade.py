"""symnurbs grade: a synthetic class of 30 with known mistakes (the scores and the
shared-mistake counts), malformed cells, unknown variants, missing columns,
non-UTF-8 bytes, tolerances."""

import csv
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from symnurbs.classroom import exercise_json, grade, load_key, make_exercise, render_class
from symnurbs.errors import ClassroomError

HERE = Path(__file__).resolve().parent
ENV = {**os.environ, "PYTHONPATH": str(HERE.parent)}
TASKS = ["parameters", "knots", "weights", "control-points"]


@pytest.fixture(scope="module")
def key():
    """The first set from seed 11 on whose three variants all have w_2 > 1 (so that the
    planted w_2^2 differs from w_2) and P_1.x != Q_1.x."""
    from fractions import Fraction
    for seed in range(11, 60):
        exercise = make_exercise(seed, 3, tasks=TASKS)
        if all(int(v.answers()["w[2]"]) > 1 and Fraction(v.answers()["P[1].x"]) != v.points[1][0]
               for v in exercise.variants):
            return exercise
    raise AssertionError("no such seed")


def _class(key):
    """30 students over 3 variants; students 1-12 give h_1's value for h_2, 13-19 give
    |Q_2T| for w_2, 20-24 give Q_1.x for P_1.x, student 25 writes 'abc' for u_3,
    student 26 leaves w_0 empty; 27-30 are right everywhere."""
    ids = ["H[1]", "H[2]", "U[3]", "w[0]", "w[1]", "w[2]", "w[3]", "P[1].x", "P[1].y"]
    rows = [["student", "variant", *ids]]
    for s in range(1, 31):
        v = key.variants[s % 3]
        answers = dict(v.answers())
        if s <= 12:
            answers["H[2]"] = answers["H[1]"]
        elif s <= 19:
            answers["w[2]"] = str(int(answers["w[2]"]) ** 2)
        elif s <= 24:
            answers["P[1].x"] = str(v.points[1][0])
        elif s == 25:
            answers["U[3]"] = "abc"
        elif s == 26:
            answers["w[0]"] = ""
        rows.append([f"s{s:02d}", v.id, *[answers[i] for i in ids]])
    out = io.StringIO()
    csv.writer(out).writerows(rows)
    return out.getvalue().encode("utf-8")


def test_a_class_of_30(key):
    result = grade(key, _class(key))
    data = result.to_dict()
    students = {s["student"]: s for s in data["students"]}
    assert len(students) == 30
    for s in range(1, 31):
        st = students[f"s{s:02d}"]
        wrong = 1 if s <= 24 else 0
        assert (st["right"], st["wrong"], st["unreadable"]) == (9 - wrong - (s in (25, 26)), wrong, int(s == 25)), st
    questions = {q["id"]: q for q in data["questions"]}
    assert questions["H[2]"]["right"] == 18 and questions["H[2]"]["wrong"] == 12
    assert "12 of 30 took the neighbouring index in h_2" in questions["H[2]"]["shared_mistakes"]
    assert "7 of 30 forgot the square root in w_i in w_2" in questions["w[2]"]["shared_mistakes"]
    assert "5 of 30 took Q_i for P_i in P_1.x" in questions["P[1].x"]["shared_mistakes"]
    assert questions["U[3]"]["unreadable"] == 1 and questions["w[0]"]["missing"] == 1
    bad = [a for a in students["s25"]["answers"] if a["verdict"] == "unreadable"][0]
    assert "row 26, column 5 (U[3])" in bad["diagnosis"]
    for fmt in ("markdown", "csv", "html", "json"):
        text = render_class(result, fmt)
        assert "s30" in text
    rows = list(csv.reader(io.StringIO(render_class(result, "csv"))))
    assert rows[0][:6] == ["student", "variant", "right", "wrong", "unreadable", "missing"] and len(rows) == 31
    assert "12 of 30 took the neighbouring index in h_2" in render_class(result, "markdown")


def test_bad_rows_are_reported_and_the_rest_graded(key):
    v = key.variants[0]
    a = v.answers()
    text = ("student,variant,h[1],H[2],P[9].z\n"
            f"ann,{v.id},{a['H[1]']},{a['H[2]']},1\n"
            f"bob,99-01,{a['H[1]']},{a['H[2]']},1\n").encode() + b"cyd," + v.id.encode() + b",\xff\xfe," + \
        a["H[2]"].encode() + b",1\n"
    result = grade(key, text)
    by = {s.student: s for s in result.students}
    assert by["ann"].count("right") == 2
    assert by["bob"].error and "row 3" in by["bob"].error and "no variant '99-01'" in by["bob"].error
    assert by["cyd"].count("unreadable") == 1 and by["cyd"].count("right") == 1
    assert any("P[9].z" in p and "names no quantity" in p for p in result.problems)


def test_missing_columns_and_tolerances(key, tmp_path):
    with pytest.raises(ClassroomError, match="no 'variant' column"):
        grade(key, b"student,H[1]\nann,1/3\n")
    v = key.variants[0]
    exact = v.answers()["H[1]"]
    from fractions import Fraction
    from symnurbs.classroom.moodle import decimal_of
    shown = decimal_of(Fraction(exact), 3)
    text = f"student,variant,H[1]\nann,{v.id},{shown}\nbob,{v.id},{exact}\n".encode()
    if Fraction(shown) != Fraction(exact):
        by = {s.student: s for s in grade(key, text, {"H[1]": "exact"}).students}
        assert by["ann"].count("wrong") == 1 and by["bob"].count("right") == 1
        by = {s.student: s for s in grade(key, text, {"H[1]": "2"}).students}
        assert by["ann"].count("right") == 1
        by = {s.student: s for s in grade(key, text, {"H[1]": "4"}).students}
        assert by["ann"].count("wrong") == 1


def test_cli(key, tmp_path):
    path = tmp_path / "key.json"
    path.write_text(json.dumps(exercise_json(key)), encoding="utf-8")
    answers = tmp_path / "answers.csv"
    answers.write_bytes(_class(key))
    out = subprocess.run([sys.executable, "-m", "symnurbs", "grade", str(path), str(answers), "--format", "json"],
                         capture_output=True, text=True, env=ENV)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert set(data) >= {"students", "questions"}
    for s in data["students"]:
        assert {"student", "variant", "right", "wrong", "unreadable", "answers"} <= set(s)
        for a in s["answers"]:
            assert {"id", "given", "verdict", "diagnosis"} <= set(a)
    for q in data["questions"]:
        assert {"id", "right", "wrong", "shared_mistakes"} <= set(q)
    missing = tmp_path / "missing.csv"
    missing.write_text("name,H[1]\nann,1\n")
    out = subprocess.run([sys.executable, "-m", "symnurbs", "grade", str(path), str(missing)],
                         capture_output=True, text=True, env=ENV)
    assert out.returncode == 2 and "no 'variant' column" in out.stderr and "Traceback" not in out.stderr
    huge = tmp_path / "huge.csv"
    huge.write_bytes(b"student,variant,H[1]\n" + f"ann,{key.variants[0].id},1/3\n".encode() * 800_000)
    out = subprocess.run([sys.executable, "-m", "symnurbs", "grade", str(path), str(huge)],
                         capture_output=True, text=True, env=ENV)
    assert out.returncode == 2 and "over the limit" in out.stderr and "Traceback" not in out.stderr
    assert load_key(path.read_text()).seed == key.seed


def test_shared_mistakes_in_a_basis_function():
    """4 of 10 students take the 0/0 term as 1 (the recursion variant the checking layer
    names), 2 flip the sign."""
    from symnurbs.checking.diagnose import recursion_variants
    import sympy
    key = make_exercise(1, 1, tasks=["basis"])
    v = key.variants[0]
    qid = "N[1,2]@[0,1/2]"
    assert qid in v.answers()
    knots = v.construction().curve().knots
    zero = [value for text, value in recursion_variants(knots, 1, 2, 2) if "0/0" in text][0]
    planted = sympy.sstr(sympy.expand(zero)).replace("**", "^")
    right = v.answers()[qid]
    rows = ["student,variant," + qid]  # unquoted: the id's commas split it, and it is joined again
    for s in range(10):
        given = planted if s < 4 else f"-({right})" if s < 6 else right
        rows.append(f"s{s},{v.id},{given}")
    result = grade(key, ("\n".join(rows) + "\n").encode())
    q = result.question_stats()[0]
    assert (q["right"], q["wrong"]) == (4, 6)
    assert q["shared_mistakes"] == ["4 of 10 took 0/0 as 1 in N_{1,2}", "2 of 10 got the sign wrong in N_{1,2}"]
    quoted = ["student,variant,\"" + qid + "\""] + rows[1:]
    assert grade(key, ("\n".join(quoted) + "\n").encode()).question_stats() == result.question_stats()
