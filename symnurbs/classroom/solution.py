"""A worked solution checked line by line (``symnurbs check-solution``).

:func:`check_solution` finds the claims (:mod:`~symnurbs.classroom.reading`), maps
each to ``check``'s quantity id, and judges it with the checking layer's own
verdicts -- :func:`symnurbs.checking.verify.check` for a number or a piece on a span,
:func:`symnurbs.checking.pieces.check_function` for a whole function -- and its
diagnoses (:mod:`symnurbs.checking.diagnose`, the typical misprints of
:mod:`~symnurbs.checking.verify`), to which :mod:`~symnurbs.classroom.mistakes` adds
the slips a student makes with numbers: the neighbouring index, another method,
the data point for the control point, the weight without its square root.

Verdicts: ``right`` (exact or correctly rounded to its printed digits), ``wrong``
(a last-digit slip or wrong, with the correct value and the diagnosis) and ``not
understood`` (with the reason).  The data come from the solution itself (``Q_i =
[x; y]``, ``p = 2``, the methods' names), or from the caller.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction

from ..checking.formula import parse
from ..checking.pieces import check_function, split_pieces
from ..checking.quantities import Construction, quantity
from ..checking.verify import EXACT, ROUNDED, check
from ..errors import ClassroomError, SymnurbsError
from .mistakes import number_mistakes
from .reading import Claim, Unreadable, claims_of, latex_fallback, segments, span_in_line

__all__ = ["ClaimResult", "SolutionReport", "check_solution", "data_of", "RIGHT", "WRONG", "NOT_UNDERSTOOD",
           "MAX_BYTES", "judge"]

RIGHT, WRONG, NOT_UNDERSTOOD = "right", "wrong", "not understood"
#: The largest solution read (bytes); a larger file is refused with its size.
MAX_BYTES = 2_000_000


@dataclass(frozen=True)
class ClaimResult:
    """One claim's verdict: the line, the text, the id read, the verdict, the
    correct value and the diagnosis (sentences)."""

    line: int
    text: str
    id: str | None
    verdict: str
    expected: str | None = None
    diagnosis: tuple[str, ...] = ()
    reason: str | None = None

    def to_dict(self) -> dict:
        return {"line": self.line, "text": self.text, "id": self.id, "verdict": self.verdict,
                "expected": self.expected, "diagnosis": "; ".join(self.diagnosis) or None,
                **({"reason": self.reason} if self.reason else {})}


@dataclass(frozen=True)
class SolutionReport:
    """Every claim of a solution with its verdict, the lines not read, the score."""

    lines: tuple[str, ...]
    claims: tuple[ClaimResult, ...]
    data_source: str = ""
    notes: tuple[str, ...] = field(default=())
    data_lines: tuple[int, ...] = ()  # lines whose Q_i and p were read as the data

    def score(self) -> dict:
        count = {RIGHT: 0, WRONG: 0, NOT_UNDERSTOOD: 0}
        for c in self.claims:
            count[c.verdict] += 1
        return {"right": count[RIGHT], "wrong": count[WRONG], "not_understood": count[NOT_UNDERSTOOD]}

    def unreadable(self) -> list[ClaimResult]:
        return [c for c in self.claims if c.verdict == NOT_UNDERSTOOD]

    def to_dict(self) -> dict:
        return {"claims": [c.to_dict() for c in self.claims], "score": self.score(), "data": self.data_source,
                "data_lines": list(self.data_lines), "notes": list(self.notes)}


# -- the data --------------------------------------------------------------------------


def data_of(text: str, claims: list[Claim]) -> Construction | None:
    """The construction a solution states: its points Q_i = [x; y] (every index from
    0), the degree p = k, and the methods named in its words; ``None`` without points."""
    points: dict[int, tuple[Fraction, ...]] = {}
    degree = 3
    for c in claims:
        if c.kind == "Q":
            values = _vector(c.value)
            if values is not None:
                points[c.indices[0]] = tuple(parse(v).expr for v in values)
        elif c.kind == "degree":
            m = re.match(r"^\s*(\d+)\b", c.value)
            if m is None:
                raise ClassroomError(f"line {c.line}: the degree must be an integer, got p = {c.value!r}")
            degree = int(m[1])
    if not points:
        return None
    missing = [i for i in range(max(points) + 1) if i not in points]
    if missing:
        raise ClassroomError(f"the solution states Q_{max(points)} but not Q_{missing[0]}")
    low = text.lower()
    parametrization = "centripetal" if "centripetal" in low else "chord" if re.search(r"chord|tětiv", low) \
        else "uniform"
    knots = "average" if re.search(r"averag|průměr", low) else "centroid" if re.search(
        r"centroid knot|těžišťov\w* uzl|centroid-knot", low) else "uniform"
    weights = "unit" if re.search(r"unit weights|w_i\s*=\s*1\b|jednotkov", low) else "centroid"
    rows = [tuple(str(v) for v in points[i]) for i in range(len(points))]
    return Construction.of(rows, degree, parametrization, knots, weights)


def _vector(value: str) -> list[str] | None:
    r"""The components of ``[a; b]``, ``(a, b)``, ``\begin{pmatrix}a\\b\end{pmatrix}``."""
    t = value.strip()
    m = re.match(r"^\\begin\{[pbv]?matrix\}(?P<b>.*)\\end\{[pbv]?matrix\}$", t, re.S)
    if m:
        parts = [p.strip() for p in re.split(r"\\\\|&", m["b"]) if p.strip()]
        return parts or None
    t = t.replace(r"\left", "").replace(r"\right", "")
    m = re.match(r"^[\[(⟨]\s*(?P<b>.*?)\s*[\])⟩]$", t, re.S)
    if not m:
        return None
    body = m["b"]
    if ";" in body:
        return [p.strip() for p in body.split(";")]
    if ", " in body and body.count(", ") == 1:
        return [p.strip() for p in body.split(", ")]
    candidates = []
    for j in [k for k, ch in enumerate(body) if ch == ","]:
        a, b = body[:j], body[j + 1:]
        try:
            parse(a), parse(b)
            candidates.append([a.strip(), b.strip()])
        except SymnurbsError:
            continue
    return candidates[0] if len(candidates) == 1 else None


# -- claims -> verdicts ----------------------------------------------------------------


def check_solution(text: str, construction: Construction | None = None, *, source: str = "") -> SolutionReport:
    """Every claim of ``text`` judged against ``construction`` (default: the data the
    solution states)."""
    if len(text.encode("utf-8", "surrogateescape")) > MAX_BYTES:
        raise ClassroomError(f"the solution is {len(text.encode('utf-8', 'surrogateescape'))} bytes, over the "
                             f"limit of {MAX_BYTES}: is it a worked solution?")
    found: list[Claim] = []
    unread: list[Unreadable] = []
    for segment in segments(text):
        claims, unreadable = claims_of(segment)
        found += claims
        unread += unreadable
    notes = []
    if construction is None:
        construction = data_of(text, found)
        if construction is None:
            raise ClassroomError("the solution states no data (lines such as 'Q_0 = [0; 0]'), and none were given "
                                 "(--data FILE, or --key KEY.json --variant ID)")
        data_source = f"stated in the solution ({len(construction.points)} points, degree {construction.degree}, " \
                      f"{construction.parametrization} parameters, {construction.knots} knots, " \
                      f"{construction.weights} weights)"
        skip_data = True
    else:
        data_source = source or "given"
        skip_data = False
    results = [ClaimResult(u.line, u.text, None, NOT_UNDERSTOOD, reason=u.reason) for u in unread]
    for claim in found:
        if claim.kind == "degree":
            if not skip_data and not re.match(rf"^\s*{construction.degree}\b", claim.value):
                results.append(ClaimResult(claim.line, claim.source, "p", WRONG, str(construction.degree),
                                           (f"the degree is {construction.degree}",)))
            continue
        if claim.kind == "Q" and skip_data:
            continue
        results += _judge(claim, construction)
    results.sort(key=lambda r: r.line)
    data_lines = tuple(sorted({c.line for c in found if c.kind == "degree" or c.kind == "Q" and skip_data}))
    return SolutionReport(tuple(text.split("\n")), tuple(results), data_source, tuple(notes), data_lines)


def _ids(claim: Claim, construction: Construction) -> list[tuple[str, str]]:
    """(quantity id, claimed text) pairs of a claim; a vector gives one per coordinate."""
    kind, ix = claim.kind, claim.indices
    if kind not in ("N", "R", "x(u)") and re.search(r"(?<![A-Za-z\\])(?:[hwuQPNRT]_\{?\d|\|)", claim.value):
        raise ClassroomError("an intermediate step written in other quantities (h_i, u_i, w_i, |Q_iT|, ...); "
                             "only its value is checked, where a row gives it")
    if kind in ("H", "U", "w"):
        return [(f"{kind}[{ix[0]}]", claim.value)]
    if kind in ("T", "P", "Q"):
        name = f"{kind}[{ix[0]}]" if ix else kind
        if claim.component:
            return [(f"{name}.{claim.component}", claim.value)]
        parts = _vector(claim.value)
        if parts is None:
            raise ClassroomError(f"{kind}{'_' + str(ix[0]) if ix else ''} is a point: write it [x; y]")
        if len(parts) != len(construction.points[0]):
            raise ClassroomError(f"{len(parts)} coordinates given, the data are {len(construction.points[0])}-dimensional")
        return [(f"{name}.{c}", p) for c, p in zip("xyz", parts)]
    if kind == "Rh":
        i, p, r = ix
        return [(f"matrix[{r}][{i}]", claim.value)]
    if kind == "Nh":
        raise ClassroomError("N_{i,k}(h_r) has no quantity id; write the matrix entry R_{i,p}(h_r) or N_{i,k}(u) on a span")
    base = f"N[{ix[0]},{ix[1]}]" if kind == "N" else f"R[{ix[0]},{ix[1]}]" if kind == "R" else f"{claim.component}(u)"
    value = claim.value
    if re.search(r"[NR]_\{?\d|u_\{?\d|w_\{?\d", value):
        raise ClassroomError("an intermediate step written in other quantities (N_{i,k}, u_i, w_i); only its "
                             "value is checked, on the row that gives it")
    if not re.search(r"\bon\b|\bfor\b|&|\\in|∈|\\begin\{cases\}|<=|\\le", value):
        span = span_in_line(claim.context)
        if span is not None:
            value = f"{value} on {span}"
    if not re.search(r"\bon\b|\bfor\b|&|\\in|∈|\\begin\{cases\}|<=|\\le", value):
        raise ClassroomError("a function needs its span: write 'on ⟨a, b)' after the formula "
                             "(or a cases environment for the whole function)")
    pieces = split_pieces(value)
    if len(pieces) == 1 and not pieces[0].otherwise:
        a, b = pieces[0].a, pieces[0].b
        return [(f"{base}@[{a},{b}]", pieces[0].formula)]
    return [(base, value)]


def _judge(claim: Claim, construction: Construction) -> list[ClaimResult]:
    try:
        pairs = _ids(claim, construction)
    except SymnurbsError as error:
        return [ClaimResult(claim.line, claim.source, None, NOT_UNDERSTOOD, reason=str(error))]
    out = []
    for qid, value in pairs:
        out.append(_judge_one(claim, qid, value, construction))
    return out


def _readable(value: str, latex: bool) -> tuple[str, str | None]:
    """The claim text for check, and a note when SymPy's parse_latex read it."""
    try:
        parse(value)
        return value, None
    except SymnurbsError as error:
        if latex:
            other = latex_fallback(value)
            if other is not None:
                return other, f"read by SymPy's parse_latex as {other}"
        raise error


def _judge_one(claim: Claim, qid: str, value: str, construction: Construction) -> ClaimResult:
    return judge(qid, value, construction, line=claim.line, text=claim.source, latex=claim.latex)


def judge(qid: str, value: str, construction: Construction, *, line: int = 0, text: str = "",
          latex: bool = False) -> ClaimResult:
    """The verdict of one claimed ``value`` for the quantity ``qid``, with the
    correct value and the diagnosis of a wrong one."""
    text = text or value
    try:
        if "@" not in qid and re.match(r"^(?:N|R|[xyz]\(u\))", qid):
            result = check_function(qid, value, construction=construction)
            right = result.verdict in (EXACT, ROUNDED)
            diagnosis = tuple(d for p in result.pieces for d in p.differences) + tuple(result.differences)
            return ClaimResult(line, text, qid, RIGHT if right else WRONG,
                               None if right else result.computed, () if right else diagnosis)
        claim_text, note = _readable(value, latex)
        result = check(qid, claim_text, construction=construction, diagnosis=True)
    except SymnurbsError as error:
        return ClaimResult(line, text, qid, NOT_UNDERSTOOD, reason=str(error))
    except (ValueError, ArithmeticError) as error:  # a claim the checking layer fails on: listed, not fatal
        return ClaimResult(line, text, qid, NOT_UNDERSTOOD, reason=f"the check failed on this claim ({error})")
    q = quantity(qid, construction)
    printed = any(n.has_separator for n in parse(claim_text).numbers)
    if result.verdict == EXACT or result.verdict == ROUNDED and (printed or q.kind != "number"):
        return ClaimResult(line, text, qid, RIGHT, result.exact or result.computed, (note,) if note else ())
    diagnosis = list(result.differences) + list(result.explanations)
    diagnosis += [e for c in result.coefficients for e in c.explanations]
    if result.verdict == ROUNDED:  # '1' for 2/3: a hand answer without decimals claims the exact value
        diagnosis.insert(0, "a number without decimals claims the exact value, it is not a rounding")
    if q.kind == "number":
        # check's "the claim's value is 0.333333333333" repeats the claim to a teacher
        diagnosis = [d for d in diagnosis if not d.startswith("the claim's value is")]
        if not printed:  # check's misprint kinds (a sign, a shifted point) are about rounded digits
            diagnosis = [d for d in diagnosis if d != "the sign is wrong" or _negated(qid, claim_text, construction)]
        diagnosis += number_mistakes(qid, claim_text, construction)
        exact = q.text()
        shown = result.correction if printed and result.correction else None
        expected = exact if shown in (None, exact) else f"{exact} (to the printed digits: {shown})"
    else:
        expected = result.correction or result.computed
    return ClaimResult(line, text, qid, WRONG, expected, tuple(dict.fromkeys(diagnosis)))


def _negated(qid: str, claim_text: str, construction: Construction) -> bool:
    """Whether the exact claim is exactly the value with its sign flipped."""
    try:
        return check(qid, f"-({claim_text})", construction=construction, alternatives=()).verdict == EXACT
    except SymnurbsError:
        return False
