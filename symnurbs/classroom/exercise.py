"""Exercise sets: one variant of hand-friendly data per student, the quantities
asked of it, and the exact answer of each (the key).

:func:`make_exercise` draws each variant's points with
:func:`~symnurbs.classroom.datasets.hand_points` from a generator seeded by the
set's seed and the variant's number, builds the construction (chapter 2 methods as
for ``symnurbs interpolate``), and asks the quantities of the chosen tasks by
``check``'s ids (``H[1]``, ``U[3]``, ``w[2]``, ``N[1,2]@[0,1/2]``,
``matrix[1][2]``, ``P[1].x``, ``x(u)@[0,1/2]``, ``N[1,2]``).  A variant whose
answers are not all rational with numerators and denominators of at most
``digits`` digits is drawn again; after ``tries`` draws the set is refused with the
quantity that was too large.  The same seed gives the same set on every machine.
"""

from __future__ import annotations

import json
import random
import re
from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from ..checking.pieces import whole_function
from ..checking.quantities import Construction, piece_text, quantity, show_span
from ..errors import ClassroomError, SymnurbsError
from ..kernel.real import fraction_text
from .datasets import hand_points

__all__ = ["TASKS", "Question", "Variant", "Exercise", "make_exercise", "exercise_json", "load_key", "canonical_id", "is_function_id"]

#: The tasks, in the order of the construction.
TASKS = ("parameters", "knots", "weights", "basis", "value", "matrix", "control-points", "coordinates", "function")

_TASK_TITLES = {
    "parameters": "the parameters h_i (Def. 10-12)",
    "knots": "the interior knots u_i (Def. 7-9)",
    "weights": "the centroid T and the weights w_i (Def. 13)",
    "basis": "basis functions N_{i,p} on single spans (recursion (1)-(2))",
    "value": "one value R_{i,p}(h_r) of a rational basis function (3)",
    "matrix": "the matrix of the system (5)",
    "control-points": "the control points P_i (solution of (5))",
    "coordinates": "the coordinate functions x(u), y(u) on one span ((20)-(21))",
    "function": "a whole basis function N_{i,p}: verify or correct the claim",
}


@dataclass(frozen=True)
class Question:
    """One asked quantity: ``check``'s id, its task, its exact answer text, the claim
    shown for a ``function`` task (right or planted wrong) and whether it is a function."""

    id: str
    task: str
    answer: str
    is_function: bool = False
    claim: str | None = None


@dataclass(frozen=True)
class Variant:
    """One student's data and questions."""

    id: str
    points: tuple[tuple[Fraction, ...], ...]
    degree: int
    parametrization: str
    knots: str
    weights: str
    questions: tuple[Question, ...]
    largest: int = 0  # digits of the largest numerator or denominator among the answers

    def construction(self) -> Construction:
        return Construction.of(self.points, self.degree, self.parametrization, self.knots, self.weights)

    def answers(self) -> dict[str, str]:
        return {q.id: q.answer for q in self.questions}

    def to_dict(self) -> dict:
        return {"id": self.id, "points": [[fraction_text(c) for c in p] for p in self.points], "degree": self.degree,
                "parametrization": self.parametrization, "knots": self.knots, "weights": self.weights,
                "answers": self.answers(), "tasks": {q.id: q.task for q in self.questions},
                "claims": {q.id: q.claim for q in self.questions if q.claim is not None}, "largest_digits": self.largest}


@dataclass(frozen=True)
class Exercise:
    """An exercise set: the seed, the bound and the variants."""

    seed: int
    digits: int
    tasks: tuple[str, ...]
    variants: tuple[Variant, ...]

    def variant(self, vid: str) -> Variant:
        for v in self.variants:
            if v.id == vid:
                return v
        known = ", ".join(v.id for v in self.variants[:5]) + (", ..." if len(self.variants) > 5 else "")
        raise ClassroomError(f"no variant {vid!r} in the key of seed {self.seed} (its variants: {known})")

    @property
    def largest(self) -> int:
        return max((v.largest for v in self.variants), default=0)


def is_function_id(qid: str) -> bool:
    """Whether the id names a function (N, R, x(u), ... on spans or whole), not a number."""
    return bool(re.match(r"^(?:N|R|[xyz]\(u\))", qid)) and ".u^" not in qid


def canonical_id(text: str) -> str:
    """``check``'s id for an id as a teacher may type it: ``h[2]`` -> ``H[2]``,
    ``u[4]`` -> ``U[4]``, spaces dropped."""
    t = text.strip().replace(" ", "")
    if t[:2] in ("h[", "u["):
        t = t[0].upper() + t[1:]
    return t


def make_exercise(seed: int, variants: int = 1, *, tasks: Sequence[str] = TASKS, points: int = 4, degree: int = 2,
                  parametrization: str = "uniform", knots: str = "uniform", weights: str = "centroid",
                  digits: int = 4, tries: int = 200) -> Exercise:
    """An exercise set of ``variants`` variants (see the module docstring)."""
    unknown = [t for t in tasks if t not in TASKS]
    if unknown:
        raise ClassroomError(f"unknown task {unknown[0]!r}; expected any of {', '.join(TASKS)}")
    if not 1 <= variants <= 500:
        raise ClassroomError(f"--variants must be between 1 and 500, got {variants}")
    if not degree + 1 <= points <= 12:
        raise ClassroomError(f"degree {degree} needs between {degree + 1} and 12 points, got {points}")
    if not 1 <= digits <= 12:
        raise ClassroomError(f"the bound on answer digits must be between 1 and 12, got {digits}")
    tasks = tuple(t for t in TASKS if t in tasks)
    if weights != "centroid":
        tasks = tuple(t for t in tasks if t != "weights")
    out = []
    for k in range(1, variants + 1):
        rng = random.Random(f"symnurbs-exercise:{seed}:{k}")
        out.append(_variant(rng, f"{seed}-{k:02d}", tasks, points, degree, parametrization, knots, weights,
                            digits, tries))
    return Exercise(seed, digits, tasks, tuple(out))


def _variant(rng, vid, tasks, count, degree, parametrization, knots, weights, digits, tries) -> Variant:
    reason = "no draw"
    for _ in range(tries):
        pts = hand_points(rng, count, parametrization, weights)
        try:
            construction = Construction.of(pts, degree, parametrization, knots, weights)
            questions = _questions(rng, construction, tasks)
        except SymnurbsError as error:  # Schoenberg-Whitney, a degenerate draw: draw again
            reason = str(error)
            continue
        size, why = _size(construction, questions)
        if size <= digits:
            return Variant(vid, pts, degree, parametrization, knots, weights, questions, size)
        reason = why
    raise ClassroomError(f"variant {vid}: no data within {digits}-digit answers in {tries} draws (last: {reason}); "
                         f"allow more digits, fewer points or a lower degree")


def _spans(construction: Construction) -> list[str]:
    return [f"[{fraction_text(_fraction(a))},{fraction_text(_fraction(b))}]" for a, b in construction.curve().spans]


def _fraction(x) -> Fraction:
    if not x.is_Rational:
        raise ClassroomError(f"the knot {x} is irrational: not a hand exercise")
    return Fraction(int(x.p), int(x.q))


def _questions(rng, construction: Construction, tasks) -> tuple[Question, ...]:
    curve = construction.curve()
    n, p = len(curve.points) - 1, curve.degree
    spans = _spans(construction)
    knots = curve.knots
    out: list[Question] = []

    def ask(qid, task, claim=None):
        if any(q.id == qid for q in out):
            return
        q = quantity(qid, construction)
        if q.kind == "number":
            if q.value.fraction is None:
                raise ClassroomError(f"{qid} is irrational ({q.text()}): not a hand exercise")
            out.append(Question(qid, task, fraction_text(q.value.fraction)))
        else:
            out.append(Question(qid, task, "; ".join(_piece(piece) for piece in q.pieces), True, claim))

    for task in tasks:
        if task == "parameters":
            for i in range(1, n):
                ask(f"H[{i}]", task)
        elif task == "knots":
            for i in range(p + 1, n + 1):
                ask(f"U[{i}]", task)
        elif task == "weights":
            ask("T.x", task)
            ask("T.y", task)
            for i in range(n + 1):
                ask(f"w[{i}]", task)
        elif task == "basis":
            for s, span in enumerate(spans):
                j = _knot_index(knots, s)
                ask(f"N[{rng.randint(j - p, j)},{p}]@{span}", task)
        elif task == "value":
            r = rng.randint(1, n - 1) if n > 1 else 0
            cs = [c for c in range(n + 1) if curve.rational_matrix[r][c] != 0 and c not in (0, n)] or [r]
            ask(f"matrix[{r}][{rng.choice(cs)}]", task)
        elif task == "matrix":
            for r in range(n + 1):
                for c in range(n + 1):
                    ask(f"matrix[{r}][{c}]", task)
        elif task == "control-points":
            for i in range(n + 1):
                ask(f"P[{i}].x", task)
                ask(f"P[{i}].y", task)
        elif task == "coordinates":
            span = rng.choice(spans)
            ask(f"x(u)@{span}", task)
            ask(f"y(u)@{span}", task)
        elif task == "function":
            i = rng.randint(1, n - 1) if n > 1 else 0
            qid = f"N[{i},{p}]"
            _, form = whole_function(qid, construction)
            pieces = [quantity(f"{qid}@{s}", construction).pieces[0] for s in range(len(spans))]
            claim = _whole_claim(pieces, rng)
            out.append(Question(qid, task, "; ".join(f"{_piece(x)} on {show_span(x)}" for x in pieces), True, claim))
    return tuple(out)


def _knot_index(knots, s: int) -> int:
    """The index j of the first knot of the s-th nonempty span."""
    nonempty = [j for j in range(len(knots) - 1) if knots[j] != knots[j + 1]]
    return nonempty[s]


def _piece(piece) -> str:
    """An exact piece as check reads it back (no factored form)."""
    return piece_text(piece)


def _whole_claim(pieces, rng) -> str:
    """The claim shown for a whole function: right, or with one piece's sign
    flipped (a mistake the check must find)."""
    texts = [_piece(x) for x in pieces]
    if rng.random() < 0.5:
        nonzero = [k for k, t in enumerate(texts) if t != "0"]
        k = rng.choice(nonzero)
        texts[k] = f"-({texts[k]})"
    return "; ".join(f"{t} on {show_span(x)}" for t, x in zip(texts, pieces))


def _size(construction: Construction, questions) -> tuple[int, str]:
    """Digits of the largest numerator or denominator among the answers, and which."""
    largest, why = 0, ""
    for question in questions:
        for value in _rationals(construction, question):
            d = max(len(str(abs(value.numerator))), len(str(value.denominator)))
            if d > largest:
                largest, why = d, f"{question.id} = {question.answer} has {d}-digit numbers"
    return largest, why


def _rationals(construction: Construction, question: Question):
    if not question.is_function:
        yield Fraction(question.answer)
        return
    base = question.id if "@" in question.id else None
    ids = [base] if base else [f"{question.id}@{s}" for s in range(len(construction.curve().spans))]
    for qid in ids:
        for piece in quantity(qid, construction).pieces:
            for c in (*piece.numerator, *piece.denominator):
                if c.fraction is None:
                    raise ClassroomError(f"{qid} has an irrational coefficient: not a hand exercise")
                yield c.fraction


# -- the machine-readable key ----------------------------------------------------------


def exercise_json(exercise: Exercise) -> dict:
    """``{"seed", "digits", "tasks", "variants": [{"id", "points", "degree",
    "parametrization", "knots", "weights", "answers": {id: exact text}, ...}]}``."""
    return {"seed": exercise.seed, "digits": exercise.digits, "largest_digits": exercise.largest,
            "tasks": list(exercise.tasks), "variants": [v.to_dict() for v in exercise.variants]}


def load_key(text: str, *, source: str = "the key") -> Exercise:
    """An exercise set back from its JSON key (``symnurbs exercise --format json``);
    a malformed field is an error naming the variant.  Grading judges every answer
    against the variant's data (the construction), not against the key's answer
    texts, so a key whose answers were edited by hand still grades exactly."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise ClassroomError(f"{source} is not JSON: {error.msg} at line {error.lineno}") from None
    if not isinstance(data, dict) or not isinstance(data.get("variants"), list) or "seed" not in data:
        raise ClassroomError(f"{source} is not an exercise key: expected {{\"seed\": S, \"variants\": [...]}}")
    variants = []
    for j, v in enumerate(data["variants"]):
        try:
            points = tuple(tuple(Fraction(str(c)) for c in p) for p in v["points"])
            questions = tuple(
                Question(qid, v.get("tasks", {}).get(qid, ""), str(answer), is_function_id(qid),
                         v.get("claims", {}).get(qid))
                for qid, answer in v["answers"].items())
            variants.append(Variant(str(v["id"]), points, int(v["degree"]), str(v["parametrization"]),
                                    str(v["knots"]), str(v["weights"]), questions, int(v.get("largest_digits", 0))))
        except (KeyError, TypeError, ValueError, AttributeError) as error:
            raise ClassroomError(f"{source}: variant {j + 1} is malformed ({type(error).__name__}: {error})") from None
    return Exercise(int(data["seed"]), int(data.get("digits", 4)), tuple(data.get("tasks", TASKS)), tuple(variants))
