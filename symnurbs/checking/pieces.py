"""Whole-function claims: a piecewise N_{i,k}, R_{i,p}, x(u) or y(u) checked piece
by piece, and constructions of a knot vector alone.

    check_function("N[1,2]", "6u-27/2u^2 on [0,1/3); 1/2(3u-2)^2 on [1/3,2/3); 0 on [2/3,1]")

A claim is a list of pieces ``FORMULA on INTERVAL`` separated by ``;`` (or LaTeX's
``\\\\`` inside ``\\begin{cases} … \\end{cases}``, where ``&``, ``\\text{for}``,
``u \\in`` introduce the interval).  Intervals are ``[a, b)``, ``⟨a, b⟩``,
``\\langle a, b \\rangle``, ``(a, b]``, ``<a; b)`` or inequalities ``a <= u < b``;
``0 otherwise`` (``else``, ``jinak``, ``\\text{otherwise}``) covers every span no
other piece names.  Every formula and endpoint is read by the restricted grammar
(:func:`symnurbs.checking.formula.parse`); no text reaches ``eval`` or ``sympify``.

Each piece gets a verdict on the spans its interval covers (which must start and end
at knots; the spans are named ``@s``); the whole claim's verdict is the worst of the
pieces', and ``wrong`` where a span the claim leaves out is not 0.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..construction.basis import nonempty_spans
from ..construction.knots import check_knots
from ..errors import FormulaSyntaxError, KnotVectorError, QuantityError
from ..kernel.order import compare
from ..kernel.real import to_sympy
from .claims import printed_numbers
from .formula import parse
from .quantities import Construction, Quantity, quantity, show_span, correct_form
from .verdicts import EXACT, ROUNDED, WRONG, computed_shown, exact_sign, worst_verdict

__all__ = ["KnotsOnly", "knots_construction", "knots_only_ids", "whole_function", "ClaimedPiece", "split_pieces", "PieceCheck", "FunctionCheck",
           "check_function", "is_whole_function_id"]


# -- a knot vector alone ---------------------------------------------------------------


class _KnotCurve:
    """The part of a curve a knot vector alone determines (for N_{i,k})."""

    def __init__(self, knots, degree):
        self.knots = tuple(to_sympy(u) for u in knots)
        self.degree = degree
        self.parametrization = "none"
        self.knot_vector = "explicit"
        self.spans = tuple((self.knots[j], self.knots[j + 1]) for j in nonempty_spans(self.knots))

    def __getattr__(self, name):
        raise QuantityError("with a knot vector alone (--knots u_0,...,u_m without --data) only the basis "
                            "functions N[i,k] are defined; give --data FILE for the other quantities")


@dataclass(frozen=True)
class KnotsOnly:
    """A "construction" of a clamped knot vector and a degree, without data points:
    only its basis functions N_{i,k} are quantities."""

    knots: tuple[Fraction, ...]
    degree: int
    parametrization: str = "none"
    parameter_values: tuple = ()
    centroid: None = None

    def curve(self, parametrization: str | None = None):
        if parametrization not in (None, "none"):
            raise QuantityError(f"with a knot vector alone there is no parametrization {parametrization!r}")
        return _KnotCurve(self.knots, self.degree)

    def names(self) -> tuple[str, ...]:
        return ()

    def evolve(self, **changes):
        raise QuantityError("with a knot vector alone only the basis functions N[i,k] are defined")


def knots_construction(knots, degree: int) -> KnotsOnly:
    """The basis-functions-only construction of ``--knots u_0,…,u_m --degree p``."""
    if isinstance(degree, bool) or not isinstance(degree, int) or degree < 0:
        raise KnotVectorError(f"the degree must be a non-negative integer, got {degree!r}")
    if len(knots) < 2 * degree + 2:
        raise KnotVectorError(f"a clamped knot vector of degree {degree} needs at least {2 * degree + 2} knots, "
                              f"got {len(knots)}")
    us = check_knots(list(knots), len(knots), degree)
    return KnotsOnly(us, degree)


def knots_only_ids(construction: KnotsOnly) -> list[str]:
    """The ids of a knot vector alone: N[i,k]@span for k = 0..p."""
    curve = construction.curve()
    spans = [f"[{sympy.sstr(a)},{sympy.sstr(b)}]" for a, b in curve.spans]
    m = len(curve.knots) - 1
    return [f"N[{i},{k}]@{s}" for k in range(curve.degree + 1) for i in range(m - k) for s in spans]


# -- splitting a claim into pieces -------------------------------------------------------


@dataclass(frozen=True)
class ClaimedPiece:
    """One piece of a whole-function claim: its formula text and interval
    (``a``, ``b`` exact; ``None`` for "otherwise")."""

    formula: str
    a: sympy.Expr | None
    b: sympy.Expr | None
    closed_left: bool = True
    closed_right: bool = False
    interval_text: str = ""

    @property
    def otherwise(self) -> bool:
        return self.a is None


_OPEN = r"(?P<open>\\langle|\\left\s*[\[(]|\\left\s*\\langle|\[|\(|⟨|<)"
_CLOSE = r"(?P<close>\\rangle|\\right\s*[\])]|\\right\s*\\rangle|\]|\)|⟩|>)"
_MARK = re.compile(r"\s+on\s+|\s*&\s*|\\text\s*\{\s*(?:for|pro|on|if|pokud)\s*\}|\s+(?:for|pro|if)\s+|\s*,\s*(?=u\s*(?:\\in|∈|in)\b)")
_IN = re.compile(r"\s*(?:(?:\\text\s*\{\s*(?:for|pro|if)\s*\})?\s*u\s*(?:\\in|∈|in)\s*)?")
_OTHERWISE = re.compile(r"\s*(?:\\text\s*\{\s*)?(?:otherwise|else|elsewhere|jinak|jinde)(?:\s*\})?\s*", re.I)
_BARE_OTHERWISE = re.compile(r"\s+(?=(?:\\text\s*\{\s*)?(?:otherwise|else|elsewhere|jinak|jinde)\b)", re.I)
_INTERVAL = re.compile(_OPEN + r"(?P<body>.*?)" + _CLOSE, re.S)
_LE = r"(?:<=|≤|\\le(?:q)?(?![a-z])|<|\\lt(?![a-z]))"
_INEQUALITY = re.compile(rf"(?P<a>[^<≤\\]*?(?:\\frac\s*\{{[^}}]*\}}\s*\{{[^}}]*\}}|[^<≤\\])*?)\s*(?P<lo>{_LE})\s*u\s*(?P<hi>{_LE})\s*(?P<b>.*?)\s*$")
_SEPARATOR = re.compile(r"\s*(?:;|\\\\|\\cr)\s*")


def _strip_cases(text: str) -> str:
    text = text.strip()
    match = re.search(r"\\begin\s*\{\s*cases\s*\}(?P<body>.*?)\\end\s*\{\s*cases\s*\}", text, re.S)
    if match:
        text = match["body"]
    text = re.sub(r"\\[dt]?frac\s*(\d)\s*(\d)", r"\\frac{\1}{\2}", text)  # \frac13 = \frac{1}{3}
    return text.strip().replace("\\,", " ").replace("\\;", " ").replace("\\quad", " ").replace("\\qquad", " ")


def _endpoint(text: str, whole: str):
    t = text.strip()
    if not t:
        raise FormulaSyntaxError(f"an interval endpoint is missing in {whole!r}")
    f = parse(t)
    if not f.is_constant:
        raise FormulaSyntaxError(f"an interval endpoint must be a number, got {t!r} in {whole!r}")
    return f.expr


def _interval(body: str, whole: str) -> tuple:
    """The two endpoints of an interval's body ``a, b`` or ``a; b``."""
    if ";" in body:
        parts = body.split(";")
        if len(parts) != 2:
            raise FormulaSyntaxError(f"an interval needs two endpoints, got {body!r} in {whole!r}")
        return _endpoint(parts[0], whole), _endpoint(parts[1], whole)
    commas = [m.start() for m in re.finditer(",", body)]
    candidates = []
    for c in commas:
        try:
            candidates.append((_endpoint(body[:c], whole), _endpoint(body[c + 1:], whole)))
        except FormulaSyntaxError:
            continue
    if len(candidates) != 1:
        raise FormulaSyntaxError(f"cannot read the interval {body!r} in {whole!r}: write it [a, b) or ⟨a; b)"
                                 + (" (a decimal comma makes it ambiguous)" if len(candidates) > 1 else ""))
    return candidates[0]


def split_pieces(text: str) -> tuple[ClaimedPiece, ...]:
    """The pieces of a whole-function claim (see the module docstring)."""
    if not isinstance(text, str):
        raise FormulaSyntaxError(f"a claim must be text, got {type(text).__name__}")
    body = _strip_cases(text)
    pieces = []
    rest = body
    while rest.strip():
        mark = _MARK.search(rest)
        bare = _BARE_OTHERWISE.search(rest)
        if bare is not None and (mark is None or bare.start() < mark.start()):
            mark = bare
        if mark is None:
            raise FormulaSyntaxError(f"piece {len(pieces) + 1} of {text!r} has no interval: write "
                                     "'FORMULA on [a, b)' and separate the pieces by ';'")
        formula = rest[:mark.start()].strip()
        if not formula:
            raise FormulaSyntaxError(f"piece {len(pieces) + 1} of {text!r} has no formula before its interval")
        after = rest[mark.end():]
        otherwise = _OTHERWISE.match(after)
        if otherwise:
            pieces.append(ClaimedPiece(formula, None, None, interval_text="otherwise"))
            rest = after[otherwise.end():]
        else:
            after = after[_IN.match(after).end():]
            interval = _INTERVAL.match(after)
            end = _SEPARATOR.search(after)
            if interval is not None and (end is None or interval.end() <= end.end() or ";" in interval["body"]):
                a, b = _interval(interval["body"], text)
                opener, closer = interval["open"], interval["close"]
                pieces.append(ClaimedPiece(formula, a, b, not opener.endswith("("), not closer.endswith(")"),
                                           interval.group(0).strip()))
                rest = after[interval.end():]
            else:  # an inequality a <= u < b, up to the next separator
                stop = end.start() if end else len(after)
                inequality = _INEQUALITY.match(after[:stop].strip())
                if inequality is None:
                    raise FormulaSyntaxError(f"cannot read the interval of piece {len(pieces) + 1} in {text!r}: "
                                             "write [a, b), ⟨a, b⟩ or a <= u < b")
                a, b = _endpoint(inequality["a"], text), _endpoint(inequality["b"], text)
                pieces.append(ClaimedPiece(formula, a, b, inequality["lo"] != "<", inequality["hi"] != "<",
                                           after[:stop].strip()))
                rest = after[stop:]
        separator = _SEPARATOR.match(rest)
        if separator:
            rest = rest[separator.end():]
        elif rest.strip() and not rest.strip().startswith(","):
            raise FormulaSyntaxError(f"expected ';' between the pieces of {text!r}, got {rest.strip()[:20]!r}")
        else:
            rest = rest.strip().lstrip(",")
    if not pieces:
        raise FormulaSyntaxError(f"no pieces in {text!r}")
    for piece in pieces:
        parse(piece.formula)  # a formula outside the grammar is reported here
    return tuple(pieces)


# -- checking --------------------------------------------------------------------------


_WHOLE = re.compile(r"^(?P<base>(?:N|R)(?:\[[A-Za-z_]+\])?\[\d+,\d+\]|[xyz]\(u\)(?:\[[A-Za-z_]+\])?)$")


def is_whole_function_id(qid: str) -> bool:
    """``N[1,2]``, ``R[2,3]``, ``x(u)``, ``y(u)[chord]``: a function without a span."""
    return bool(_WHOLE.match(qid.replace(" ", "")))


@dataclass(frozen=True)
class PieceCheck:
    """The verdict of one claimed piece on the spans it covers."""

    claimed: ClaimedPiece
    spans: tuple[str, ...]  # "@s ⟨a, b)" of each covered span
    verdict: str
    computed: str
    differences: tuple[str, ...] = ()


@dataclass(frozen=True)
class FunctionCheck:
    """A whole-function claim: the verdict per piece and for the whole."""

    id: str
    quantity: str
    claim: str
    verdict: str
    computed: str
    pieces: tuple[PieceCheck, ...]
    differences: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {"id": self.id, "quantity": self.quantity, "claim": self.claim, "verdict": self.verdict,
                "computed": self.computed, "differences": list(self.differences),
                "pieces": [{"formula": p.claimed.formula, "interval": p.claimed.interval_text,
                            "spans": list(p.spans), "verdict": p.verdict, "computed": p.computed,
                            "differences": list(p.differences)} for p in self.pieces]}

    def __str__(self) -> str:
        lines = [f"{self.id}: {self.quantity} (whole function)", f"  claimed:  {self.claim}",
                 f"  exact:    {self.computed}"]
        for j, p in enumerate(self.pieces, start=1):
            where = ", ".join(p.spans) if p.spans else "no span"
            on = p.claimed.interval_text if p.claimed.otherwise else f"on {p.claimed.interval_text}"
            lines.append(f"  piece {j}: {p.claimed.formula} {on}  [{where}]: {p.verdict}")
            if p.verdict not in (EXACT, ROUNDED):
                lines.append(f"      exact there: {p.computed}")
            lines += [f"      - {d}" for d in p.differences]
        lines += [f"  - {d}" for d in self.differences]
        lines.append(f"  verdict:  {self.verdict}")
        return "\n".join(lines)


def whole_function(qid: str, construction=None) -> tuple[str, str]:
    """(description, exact form on every span) of a whole-function id."""
    construction = construction or Construction.thesis()
    if not is_whole_function_id(qid):
        raise QuantityError(f"{qid!r} is not a whole function: use N[i,k], R[i,p], x(u) or y(u) without @span")
    by_span = _span_quantities(qid.replace(" ", ""), construction)
    return by_span[0][1].description, correct_form([q.pieces[0] for _, q in by_span])


def _span_quantities(qid: str, construction) -> list[tuple[int, Quantity]]:
    curve = construction.curve(_param_of(qid))
    return [(s, quantity(f"{qid}@{s}", construction)) for s in range(len(curve.spans))]


def _param_of(qid: str) -> str | None:
    match = re.search(r"^(?:N|R|[xyz]\(u\))\[(?P<p>[A-Za-z_]+)\]", qid.replace(" ", ""))
    return match["p"] if match else None


def _covered(claimed: ClaimedPiece, spans, qid: str) -> list[int]:
    """Indices s of the spans inside [a, b]; a and b must be knots."""
    starts = [s for s, (lo, _) in enumerate(spans) if compare(lo, claimed.a) == 0]
    ends = [s for s, (_, hi) in enumerate(spans) if compare(hi, claimed.b) == 0]
    if compare(claimed.a, claimed.b) >= 0:
        raise QuantityError(f"{qid}: the interval {claimed.interval_text} is empty")
    if not starts or not ends or ends[0] < starts[0]:
        return []
    return list(range(starts[0], ends[0] + 1))


def check_function(qid: str, claim: str, *, construction=None, decimals: int | None = None) -> FunctionCheck:
    """Check a whole-function claim (pieces with intervals) for ``N[i,k]``,
    ``R[i,p]``, ``x(u)``, ``y(u)`` (no ``@span``)."""
    from .verify import _judge  # the verdict of one claim on given spans, as check gives it

    construction = construction or Construction.thesis()
    if not is_whole_function_id(qid):
        raise QuantityError(f"{qid!r} is not a whole function: use N[i,k], R[i,p], x(u) or y(u) without @span")
    qid = qid.replace(" ", "")
    claimed = split_pieces(claim)
    by_span = _span_quantities(qid, construction)
    spans = [q.pieces[0].span for _, q in by_span]
    description = by_span[0][1].description
    knots_text = ", ".join(sympy.sstr(a) for a in dict.fromkeys([a for a, _ in spans] + [spans[-1][1]]))
    results, used = [], set()
    for piece in claimed:
        if piece.otherwise:
            continue
        covered = _covered(piece, spans, qid)
        if not covered:
            results.append(PieceCheck(piece, (), WRONG, "—", (
                f"{piece.interval_text} does not start and end at knots; the knots are {knots_text}",)))
            continue
        used.update(covered)
        results.append(_judge_piece(piece, covered, by_span, decimals, _judge, construction))
    rest = [s for s in range(len(spans)) if s not in used]
    otherwise = [p for p in claimed if p.otherwise]
    differences = []
    if otherwise:
        for piece in otherwise:
            if rest:
                results.append(_judge_piece(piece, rest, by_span, decimals, _judge, construction))
            used.update(rest)
        rest = []
    missing = [s for s in rest if not _is_zero_piece(by_span[s][1])]
    if missing:
        differences.append("the claim says nothing on " + ", ".join(
            f"@{s} {show_span(by_span[s][1].pieces[0])}" for s in missing) + ", where the function is not 0")
    elif rest:
        differences.append("0 (as the claim implies) on " + ", ".join(
            f"@{s} {show_span(by_span[s][1].pieces[0])}" for s in rest))
    overlapping = _overlaps(results)
    differences += overlapping
    verdict = worst_verdict([r.verdict for r in results] + ([WRONG] if missing else []))
    computed = correct_form([q.pieces[0] for _, q in by_span if not _is_zero_piece(q)]) or "0"
    nonzero = [q.pieces[0] for _, q in by_span if not _is_zero_piece(q)]
    if nonzero and len(nonzero) < len(by_span):
        computed += "; 0 elsewhere"
    elif not nonzero:
        computed = "0 on every span"
    return FunctionCheck(qid, description, claim, verdict, computed, tuple(results), tuple(differences))


def _overlaps(results) -> list[str]:
    seen, notes = {}, []
    for j, r in enumerate(results, start=1):
        for s in r.spans:
            if s in seen and seen[s] != j:
                notes.append(f"pieces {seen[s]} and {j} both cover {s}")
            seen.setdefault(s, j)
    return notes


def _is_zero_piece(q: Quantity) -> bool:
    return all(exact_sign(c) == 0 for c in q.pieces[0].numerator)


def _judge_piece(piece: ClaimedPiece, covered, by_span, decimals, judge, construction=None) -> PieceCheck:
    first = by_span[covered[0]][1]
    pieces = tuple(by_span[s][1].pieces[0] for s in covered)
    q = Quantity(first.id, "function", first.description, pieces=pieces)
    result = judge(q, parse(piece.formula), decimals)
    names = tuple(f"@{s} {show_span(by_span[s][1].pieces[0])}" for s in covered)
    differences = list(result.differences)
    if result.verdict == WRONG and len(covered) == 1 and not printed_numbers(parse(piece.formula), decimals):
        from .diagnose import diagnose

        differences += diagnose(f"{first.id}", parse(piece.formula).expr, construction)
    if piece.interval_text != "otherwise" and len(covered) == 1:
        last = by_span[covered[-1]][1].pieces[0].closed
        if piece.closed_right and not last:
            differences.append(f"the interval {piece.interval_text} is closed at {sympy.sstr(piece.b)}, "
                               "where the next span begins (spans are half-open, only the last one closed)")
    bad = [c for c in result.coefficients if c.verdict not in (EXACT, ROUNDED)]
    differences += [f"{c.where}: printed {c.printed}, {computed_shown(c.computed, c.computed_text())}: {c.verdict}"
                    for c in bad]
    return PieceCheck(piece, names, result.verdict, result.computed, tuple(differences))
