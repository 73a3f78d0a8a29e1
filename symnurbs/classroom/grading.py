"""A class graded at once (``symnurbs grade KEY.json ANSWERS.csv``).

ANSWERS is a CSV with a header: a student column (``student``, ``student id``,
``username``, ``email address`` or ``id``), a ``variant`` column, then one column
per quantity id of the key (``H[2]``, ``h[2]``, ``P[1].x``, ``N[1,2]@[0,1/2]``, ...).
Each cell is judged by :func:`symnurbs.classroom.solution.judge` -- ``check``'s
verdicts and diagnoses -- against the student's variant.  A cell that cannot be
read (bad syntax, bytes that are not UTF-8) is reported with its row and column
and counts as unreadable; a row with an unknown variant is reported and the other
rows are graded; a column that names no quantity of the key is reported once.

Tolerance per question: ``printed`` (default: exact, or correctly rounded to the
digits the answer prints), ``exact`` (only the exact value), or ``d`` (correctly
rounded with at least d decimals, or exact).
"""

from __future__ import annotations

import csv
import io
from collections import Counter
from dataclasses import dataclass, field

from ..checking.formula import parse
from ..errors import ClassroomError, SymnurbsError
from .exercise import Exercise, canonical_id
from .mistakes import display_name, mistake_kind
from .solution import NOT_UNDERSTOOD, RIGHT, judge

__all__ = ["Answer", "StudentResult", "ClassResult", "grade", "read_answers", "MAX_CSV_BYTES"]

#: The largest answers file read (bytes).
MAX_CSV_BYTES = 5_000_000
_STUDENT = ("student", "student id", "studentid", "username", "email address", "email", "id", "name")


@dataclass(frozen=True)
class Answer:
    id: str
    given: str
    verdict: str  # right | wrong | unreadable | missing
    diagnosis: tuple[str, ...] = ()
    expected: str | None = None
    where: str = ""  # "row 3, column P[1].x"


@dataclass(frozen=True)
class StudentResult:
    student: str
    variant: str
    row: int
    answers: tuple[Answer, ...]
    error: str | None = None

    def count(self, verdict: str) -> int:
        return sum(1 for a in self.answers if a.verdict == verdict)

    def to_dict(self) -> dict:
        out = {"student": self.student, "variant": self.variant, "right": self.count("right"),
               "wrong": self.count("wrong"), "unreadable": self.count("unreadable"),
               "answers": [{"id": a.id, "given": a.given, "verdict": a.verdict,
                            "diagnosis": "; ".join(a.diagnosis) or None} for a in self.answers]}
        if self.error:
            out["error"] = self.error
        return out


@dataclass(frozen=True)
class ClassResult:
    students: tuple[StudentResult, ...]
    questions: tuple[str, ...]
    problems: tuple[str, ...] = field(default=())

    def question_stats(self) -> list[dict]:
        out = []
        graded = [s for s in self.students if s.error is None]
        for qid in self.questions:
            answers = [a for s in graded for a in s.answers if a.id == qid]
            kinds = Counter()
            for a in answers:
                if a.verdict == "wrong":
                    for kind in dict.fromkeys(k for k in map(mistake_kind, a.diagnosis) if k):
                        kinds[kind] += 1
            shared = [f"{n} of {len(answers)} {kind} in {display_name(qid)}"
                      for kind, n in kinds.most_common() if n >= 2]
            out.append({"id": qid, "right": sum(a.verdict == "right" for a in answers),
                        "wrong": sum(a.verdict == "wrong" for a in answers),
                        "unreadable": sum(a.verdict == "unreadable" for a in answers),
                        "missing": sum(a.verdict == "missing" for a in answers), "shared_mistakes": shared})
        return out

    def to_dict(self) -> dict:
        return {"students": [s.to_dict() for s in self.students], "questions": self.question_stats(),
                "problems": list(self.problems)}


def read_answers(data: bytes) -> tuple[list[str], list[list[str]]]:
    """The header and rows of an answers CSV; bytes that are not UTF-8 stay in
    their cells (as surrogates) and make only those cells unreadable."""
    if len(data) > MAX_CSV_BYTES:
        raise ClassroomError(f"the answers file is {len(data)} bytes, over the limit of {MAX_CSV_BYTES}")
    text = data.decode("utf-8-sig", errors="surrogateescape")
    dialect = csv.excel
    try:
        dialect = csv.Sniffer().sniff(text[:4096], delimiters=",;\t")
    except csv.Error:
        pass
    rows = [r for r in csv.reader(io.StringIO(text), dialect) if any(c.strip() for c in r)]
    if not rows:
        raise ClassroomError("the answers file is empty: expected a header 'student,variant,<ids>...'")
    return _joined_ids(rows[0], dialect.delimiter), rows[1:]


def _joined_ids(header: list[str], delimiter: str) -> list[str]:
    """The header with ids such as N[1,2]@[0,1/2], split at their commas when written
    unquoted, joined again (brackets must balance)."""
    out: list[str] = []
    for cell in header:
        if out and out[-1].count("[") > out[-1].count("]"):
            out[-1] += delimiter + cell
        else:
            out.append(cell)
    return out


def _column(header: list[str], names) -> int | None:
    low = [h.strip().lower() for h in header]
    for name in names:
        if name in low:
            return low.index(name)
    return None


def _tolerance_ok(verdict, given: str, tolerance: str) -> bool:
    if tolerance == "printed":
        return True
    try:
        numbers = parse(given).numbers
    except SymnurbsError:
        return False
    decimals = max((n.decimals for n in numbers), default=0)
    if tolerance == "exact":
        return decimals == 0 or verdict.expected in (None, given)
    return decimals == 0 or decimals >= int(tolerance)


def grade(key: Exercise, data: bytes, tolerances: dict[str, str] | None = None) -> ClassResult:
    """Grade every row of the answers CSV ``data`` against ``key``."""
    tolerances = {canonical_id(k): v for k, v in (tolerances or {}).items()}
    header, rows = read_answers(data)
    student_col = _column(header, _STUDENT)
    variant_col = _column(header, ("variant", "variant id", "version"))
    missing = [name for name, col in (("student", student_col), ("variant", variant_col)) if col is None]
    if missing:
        raise ClassroomError(f"the answers file has no {' and no '.join(repr(m) for m in missing)} column; its "
                             f"header is {', '.join(header)}")
    known = {q.id for v in key.variants for q in v.questions}
    problems, columns = [], []
    for j, name in enumerate(header):
        if j in (student_col, variant_col):
            continue
        qid = canonical_id(name)
        if qid in known:
            columns.append((j, qid))
        elif name.strip():
            problems.append(f"column {j + 1} {name!r} names no quantity of the key; it was not graded")
    for qid, tol in tolerances.items():
        if qid not in known:
            problems.append(f"tolerance for {qid!r}: no such question in the key")
        elif tol not in ("printed", "exact") and not tol.isdigit():
            raise ClassroomError(f"tolerance of {qid} must be 'printed', 'exact' or a number of decimals, got {tol!r}")
    constructions = {}
    students = []
    for r, row in enumerate(rows, start=2):
        cells = row + [""] * (len(header) - len(row))
        student = cells[student_col].strip()
        vid = cells[variant_col].strip()
        try:
            variant = key.variant(vid)
        except ClassroomError as error:
            students.append(StudentResult(student, vid, r, (), f"row {r}: {error}"))
            continue
        if vid not in constructions:
            constructions[vid] = variant.construction()
        construction = constructions[vid]
        asked = variant.answers()
        answers = []
        for j, qid in columns:
            if qid not in asked:
                continue
            given = cells[j].strip()
            where = f"row {r}, column {j + 1} ({header[j].strip()})"
            answers.append(_grade_cell(qid, given, construction, where, tolerances.get(qid, "printed"),
                                       asked[qid]))
        students.append(StudentResult(student, vid, r, tuple(answers)))
    ordered = [q.id for v in key.variants for q in v.questions]
    asked_columns = {qid for _, qid in columns}
    questions = tuple(q for q in dict.fromkeys(ordered) if q in asked_columns)
    return ClassResult(tuple(students), questions, tuple(problems))


def _grade_cell(qid, given, construction, where, tolerance, expected) -> Answer:
    if not given:
        return Answer(qid, given, "missing", (), expected, where)
    try:
        given.encode("utf-8")
    except UnicodeEncodeError:
        shown = given.encode("utf-8", "surrogateescape").decode("utf-8", "replace")
        return Answer(qid, shown, "unreadable", (f"{where}: the cell holds bytes that are not UTF-8 text",),
                      expected, where)
    result = judge(qid, given, construction)
    if result.verdict == NOT_UNDERSTOOD:
        return Answer(qid, given, "unreadable", (f"{where}: {result.reason}",), expected, where)
    if result.verdict == RIGHT and not _tolerance_ok(result, given, tolerance):
        return Answer(qid, given, "wrong", (f"the question asks for {'the exact value' if tolerance == 'exact' else tolerance + ' decimals'}",),
                      expected, where)
    return Answer(qid, given, "right" if result.verdict == RIGHT else "wrong", result.diagnosis, expected, where)
