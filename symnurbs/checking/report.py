"""The thesis reproduced line by line: every printed item with its verdict, the
printed and the exact (or certified) value, totals and an errata list.

The items are the transcription ``symnurbs/data/thesis_printed.json`` (chapters
2-3 and the chapter-4 "error"); each number and formula is judged by
:func:`symnurbs.verify.check` against the exact construction, the index ranges of
Def. 3-13 are evaluated for the thesis example (n = 8, p = 3, m = 12) and compared
with what the construction uses, and chapter 4's "chyba" is ``undefined``.
Totals are counted from the items. The statements beyond numbers and formulas
(:mod:`symnurbs.checking.prose_claims`: a tridiagonal matrix, the terms listed in a
sum, clamped ends, ...) are the report's ``claims``, with verdicts of their own.

    symnurbs thesis --report [--format markdown|json]

>>> report = thesis_report()
>>> sum(report.totals().values()) == len(report.items) == len(load_transcription()["items"])
True
>>> report.item("w[8]").verdict
'last-digit slip'
>>> report.claim("claim[1.2].tridiagonal").verdict
'erratum'
"""

from __future__ import annotations

import json
import re
import sys
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache
from typing import Callable

import sympy

from ..construction import thesis
from ..construction.basis import basis_functions
from ..construction.knots import centroids, knot_vector
from ..construction.parameters import parameter_vector
from ..construction.points import squared_distance
from ..construction.weights import centroid
from ..errors import SymnurbsError
from ..kernel.order import compare
from ..kernel.real import to_sympy
from ..version import __version__
from .prose_claims import (
    CLAIM_VERDICTS,
    ERRATUM,
    ProseClaim,
    claim_totals,
    markdown_claims,
    markdown_errata,
    prose_claims,
)
from .verify import (
    EXACT,
    ROUNDED,
    SLIP,
    UNDEFINED,
    VERDICTS,
    WRONG,
    Check,
    Construction,
    check,
    load_transcription,
)

__all__ = ["Item", "Report", "thesis_report", "COMMAND", "run"]

#: The command that regenerates docs/errata.md.
COMMAND = "symnurbs thesis --report --format markdown > docs/errata.md"


@dataclass(frozen=True)
class Item:
    """One printed item of the thesis and its verdict."""

    id: str
    place: str
    quantity: str
    printed: str
    kind: str  # number | formula | index_range | undefined
    verdict: str
    computed: str
    correction: str | None = None
    exact: str | None = None
    decimals: int | None = None
    notes: tuple[str, ...] = ()
    coefficients: tuple[dict, ...] = ()
    transcription_note: str | None = None

    @property
    def section(self) -> str:
        return _section(self.place)

    @property
    def why(self) -> str:
        """The reasons, in words, as the errata list gives them: each incorrect
        printed number inside a formula (printed for exact, with its explanation),
        then the item's own notes."""
        return _why(self)

    def to_dict(self) -> dict:
        out = {
            "id": self.id, "place": self.place, "quantity": self.quantity, "printed": self.printed,
            "computed": self.computed, "verdict": self.verdict, "kind": self.kind, "correction": self.correction,
            "exact": self.exact, "decimals": self.decimals, "notes": list(self.notes),
        }
        if self.coefficients:
            out["coefficients"] = list(self.coefficients)
        if self.transcription_note:
            out["transcription_note"] = self.transcription_note
        return out


def _section(place: str) -> str:
    head = place.split(",")[0].strip()
    return re.sub(r"\s*\(.*\)$", "", head)


@dataclass(frozen=True)
class Report:
    """The reproduction report: items in the order the thesis prints them, and the
    claims of chapters 1-3 beyond numbers and formulas."""

    source: str
    items: tuple[Item, ...]
    claims: tuple[ProseClaim, ...] = ()
    _by_id: dict = field(default_factory=dict, repr=False, compare=False)

    def item(self, item_id: str) -> Item:
        if not self._by_id:
            self._by_id.update({i.id: i for i in self.items})
        return self._by_id[item_id]

    def claim(self, claim_id: str) -> ProseClaim:
        return next(c for c in self.claims if c.id == claim_id)

    def claim_totals(self) -> dict[str, int]:
        """How many claims have each verdict (holds, holds with a qualification, erratum)."""
        return claim_totals(self.claims)

    def claim_errata(self) -> tuple[ProseClaim, ...]:
        return tuple(c for c in self.claims if c.verdict == ERRATUM)

    def totals(self) -> dict[str, int]:
        """How many items have each verdict (counted from the items)."""
        return {v: sum(1 for i in self.items if i.verdict == v) for v in VERDICTS}

    def coefficient_totals(self) -> dict[str, int]:
        """Verdicts of the printed numbers inside formulas (R_{i,3}, x(u), y(u))."""
        counts = {v: 0 for v in VERDICTS}
        for item in self.items:
            if item.kind == "formula":
                for c in item.coefficients:
                    counts[c["verdict"]] += 1
        return counts

    def sections(self) -> dict[str, dict[str, int]]:
        out: dict[str, dict[str, int]] = {}
        for item in self.items:
            counts = out.setdefault(item.section, {v: 0 for v in VERDICTS})
            counts[item.verdict] += 1
        return out

    def errata(self) -> tuple[Item, ...]:
        """Items that are not exact or correctly rounded: slips, errors and the undefined."""
        return tuple(i for i in self.items if i.verdict in (SLIP, WRONG, UNDEFINED))

    def to_dict(self) -> dict:
        return {
            "source": self.source,
            "generated_by": f"symnurbs {__version__}: symnurbs thesis --report --format json",
            "verdicts": list(VERDICTS),
            "totals": self.totals(),
            "coefficient_totals": self.coefficient_totals(),
            "sections": self.sections(),
            "errata": [i.id for i in self.errata()],
            "items": [i.to_dict() for i in self.items],
            "claim_verdicts": list(CLAIM_VERDICTS),
            "claim_totals": self.claim_totals(),
            "claim_errata": [c.id for c in self.claim_errata()],
            "claims": [c.to_dict() for c in self.claims],
        }

    def to_markdown(self) -> str:
        return _markdown(self)


# -- building the report ----------------------------------------------------------


@lru_cache(maxsize=1)
def thesis_report() -> Report:
    """Every transcribed item of the thesis, judged (cached: about a few seconds)."""
    data = load_transcription()
    items = tuple(_item(raw) for raw in data["items"])
    return Report(data["source"], items, prose_claims())


def _item(raw: dict) -> Item:
    base = dict(id=raw["id"], place=raw["place"], quantity=raw["quantity"], printed=raw["printed"],
                kind=raw["kind"], decimals=raw.get("decimals"), transcription_note=raw.get("note"))
    if raw["kind"] == "undefined":
        return Item(**base, verdict=UNDEFINED, computed="not computable: the thesis defines no formula for it",
                    notes=_undefined_notes(raw))
    if raw["kind"] == "index_range":
        verdict, computed, correction, notes = _RANGE_CHECKS[raw["id"]](raw["bounds"], _environment())
        return Item(**base, verdict=verdict, computed=computed, correction=correction, notes=tuple(notes))
    result = check(raw["id"], raw["printed"], decimals=raw.get("decimals"))
    return _from_check(base, result)


def _from_check(base: dict, result: Check) -> Item:
    coefficients = ()
    if base["kind"] == "formula":
        coefficients = tuple(
            {"where": c.where, "printed": c.printed, "computed": c.computed_text(), "verdict": c.verdict,
             "correction": c.correction, "explanations": list(c.explanations)}
            for c in result.coefficients
        )
    notes = result.differences + result.explanations
    if result.verdict in (EXACT, ROUNDED):
        notes = tuple(n for n in notes if not n.startswith("not reproduced"))
    return Item(**base, verdict=result.verdict, computed=result.computed, correction=result.correction,
                exact=result.exact, notes=tuple(notes), coefficients=coefficients)


def _undefined_notes(raw: dict) -> tuple[str, ...]:
    groups = raw.get("groups", {})
    shown = "; ".join(f"{name}: methods {', '.join(map(str, methods))}" for name, methods in groups.items())
    thresholds = "; ".join(f"{name} {limit}" for name, limit in raw.get("thresholds", {}).items())
    return (
        "chapter 4 groups the nine methods of Table 2 by a percentage 'chyba' (error) that is never defined: "
        "no formula, no reference curve, no measured value is printed, so neither the percentages nor the "
        "grouping can be reproduced",
        f"printed thresholds: {thresholds}",
        f"printed grouping: {shown}",
    )


# -- index ranges of Def. 3-13 ------------------------------------------------------


@lru_cache(maxsize=1)
def _environment() -> dict:
    """n, p, m of the thesis example, taken from the construction itself."""
    curve = Construction.thesis().curve()
    n, p = len(curve.points) - 1, curve.degree
    return {"n": n, "p": p, "m": len(curve.knots) - 1}


_TERM = re.compile(r"([+-]?)(\d+|[nmpi])")


def _bound(text: str, env: dict, i: int | None = None) -> int:
    """The value of a printed bound such as ``m-p-1`` or ``i+p`` (affine in n, p,
    m, i; the transcription is data, but it is read without eval all the same)."""
    compact = text.replace(" ", "")
    if not re.fullmatch(r"[+-]?(\d+|[nmpi])([+-](\d+|[nmpi]))*", compact):
        raise SymnurbsError(f"unreadable bound {text!r} in the transcription")
    values = dict(env, i=i)
    total = 0
    for sign, term in _TERM.findall(compact):
        value = int(term) if term.isdigit() else values[term]
        if value is None:
            raise SymnurbsError(f"the bound {text!r} uses i outside a sum")
        total += -value if sign == "-" else value
    return total


_CANDIDATES = ("0", "1", "p", "p+1", "n-p", "n-p+1", "n-p+2", "n", "n+1", "m-p", "m-1", "m")


def _name_bound(value: int, env: dict) -> str:
    """A bound expression in n, p, m with this value for the thesis example."""
    for text in _CANDIDATES:
        if _bound(text, env) == value:
            return text
    return str(value)


def _range_text(symbol: str, lo: int, hi: int, env: dict) -> str:
    return f"{symbol}, i = {_name_bound(lo, env)}..{_name_bound(hi, env)} ({lo}..{hi})"


def _compare_range(name: str, printed: list[str], actual: tuple[int, int], env: dict, problems: list, fixes: list):
    lo, hi = (_bound(b, env) for b in printed)
    if (lo, hi) != actual:
        problems.append(f"{name}: printed i = {printed[0]}..{printed[1]} ({lo}..{hi}), the construction uses "
                        f"{actual[0]}..{actual[1]}")
        fixes.append(f"{name}: i = {_name_bound(actual[0], env)}..{_name_bound(actual[1], env)}")


def _verdict(problems: list, computed: str, fixes: list, notes: list):
    if problems:
        return WRONG, computed, "; ".join(fixes), problems + notes
    return EXACT, computed, None, notes


def _knot_blocks(knots) -> tuple[tuple[int, int], tuple[int, int], tuple[int, int]]:
    """Index ranges of the leading zeros, the interior knots and the trailing ones."""
    zeros = max(i for i, u in enumerate(knots) if u == 0)
    ones = min(i for i, u in enumerate(knots) if u == 1)
    return (0, zeros), (zeros + 1, ones - 1), (ones, len(knots) - 1)


def _check_blocks(bounds, env, knots, formula: Callable[[int], sympy.Expr] | None, problems, fixes):
    blocks = dict(zip(("zeros", "ones"), (_knot_blocks(knots)[0], _knot_blocks(knots)[2])))
    blocks["interior"] = _knot_blocks(knots)[1]
    for name in ("zeros", "interior", "ones"):
        if name in bounds:
            _compare_range(name, bounds[name], blocks[name], env, problems, fixes)
    if "m" in bounds and _bound(bounds["m"], env) != env["m"]:
        problems.append(f"m = {bounds['m']} = {_bound(bounds['m'], env)}, but the knot vector ends at u_{env['m']}")
    if formula is not None and "interior" in bounds:
        lo, hi = (_bound(b, env) for b in bounds["interior"])
        for i in range(lo, hi + 1):
            if i >= len(knots) or compare(formula(i), knots[i]) != 0:
                problems.append(f"the interior formula gives u_{i} = {formula(i)}, the knot is "
                                f"{knots[i] if i < len(knots) else 'missing'}")
                break


def _points():
    return tuple(thesis.POINTS)


def _range_def3(bounds, env):
    knots = Construction.thesis().curve().knots
    problems, fixes = [], []
    count = len(basis_functions(knots, env["p"]))
    _compare_range("N_{i,p}", bounds["N_{i,p}"], (0, count - 1), env, problems, fixes)
    lower = [f"N_{{i,{k}}}, i = 0..{_name_bound(len(basis_functions(knots, k)) - 1, env)}"
             if k else "N_{i,0}, i = 0..m-1"
             for k in range(env["p"])]
    notes = ["the recursion (2) also uses the lower-degree functions " + ", ".join(lower)
             + f" (3.3 lists N_{{0,0}}..N_{{{len(knots) - 2},0}}), whose range Def. 3 does not state"]
    return _verdict(problems, f"N_{{i,p}}, i = 0..n (0..{count - 1})", fixes, notes)


def _range_def6(bounds, env):
    knots = Construction.thesis().curve().knots
    problems, fixes = [], []
    _compare_range("U = (u_i)", bounds["u_i"], (0, len(knots) - 1), env, problems, fixes)
    notes = [f"the curve has {len(knots)} knots u_0..u_{len(knots) - 1} (m+1 with m = n+p+1, Def. 2); "
             "eq. (4) itself uses the domain ⟨u_0, u_m⟩"] if problems else []
    return _verdict(problems, _range_text("u_i", 0, len(knots) - 1, env), fixes, notes)


def _range_def7(bounds, env):
    knots = knot_vector(_points(), env["p"], "uniform")
    p, m = env["p"], env["m"]
    problems, fixes = [], []
    _check_blocks(bounds, env, knots, lambda i: sympy.Rational(i - p, m - 2 * p), problems, fixes)
    return _verdict(problems, "zeros i = 0..p, interior i = p+1..m-p-1, ones i = m-p..m", fixes, [])


def _range_def8(bounds, env):
    hs = parameter_vector(_points(), "uniform")
    knots = knot_vector(_points(), env["p"], "average", parameters=hs)
    p = env["p"]
    lo, hi = bounds["sum_j"]

    def average(i):
        return sum((hs[j] for j in range(_bound(lo, env, i), _bound(hi, env, i) + 1)), sympy.S.Zero) / p

    problems, fixes = [], []
    _check_blocks(bounds, env, knots, average, problems, fixes)
    return _verdict(problems, "interior i = p+1..m-p-1, u_i the mean of h_{i-p}..h_{i-1} "
                    "(checked on the uniform parameters)", fixes, [])


def _distances(ts):
    return [sympy.sqrt(to_sympy(squared_distance(ts[j - 1], ts[j]))) for j in range(1, len(ts))]


def _range_def9_t(bounds, env):
    qs = _points()
    ts = centroids(qs, env["p"])
    p = env["p"]
    lo, hi = (_bound(b, env) for b in bounds["T_i"])
    problems, fixes = [], []
    _compare_range("T_i", bounds["T_i"], (1, len(ts) - 2), env, problems, fixes)
    if _bound(bounds["last"], env) != len(ts) - 1:
        problems.append(f"the last centroid is T_{len(ts) - 1}, printed T_{bounds['last']}")
    for i in range(lo, hi + 1):
        js = range(_bound(bounds["sum_j"][0], env, i), _bound(bounds["sum_j"][1], env, i) + 1)
        value = tuple(sum((q[d] for q in (qs[j] for j in js)), Fraction(0)) / (p + 2) for d in range(len(qs[0])))
        if len(js) != p + 2 or i >= len(ts) or value != ts[i]:
            problems.append(f"T_{i} sums Q_{js.start}..Q_{js.stop - 1}, {len(js)} points for a divisor p+2 = {p + 2}")
            break
    computed = f"T_0 = Q_0, T_i for i = 1..n-p (1..{len(ts) - 2}) over Q_{{i-1}}..Q_{{i+p}}, T_{{n-p+1}} = Q_n"
    return _verdict(problems, computed, fixes, [])


def _range_def9_l(bounds, env):
    ts = centroids(_points(), env["p"])
    ls = _distances(ts)
    problems, fixes = [], []
    _compare_range("l_i", bounds["l_i"], (1, len(ls)), env, problems, fixes)
    notes = []
    if problems:
        lo, hi = (_bound(b, env) for b in bounds["l_i"])
        declared = sum(ls[lo - 1:hi], sympy.S.Zero)
        last = env["m"] - env["p"] - 1
        u_last = sum(ls[:last - env["p"]], sympy.S.Zero) / declared
        notes.append(f"eq. (8) defines {len(ts)} centroids T_0..T_{len(ts) - 1}, so there are {len(ls)} "
                     f"consecutive distances l_1..l_{len(ls)}")
        if sympy.simplify(u_last - 1) == 0:
            notes.append(f"with L the sum of the declared l_{lo}..l_{hi} only, eq. (9) would give "
                         f"u_{last} = 1: the knot 1 would repeat p+2 times and the system (5) be singular")
    return _verdict(problems, _range_text("l_i", 1, len(ls), env), fixes, notes)


def _range_def9_u(bounds, env):
    qs = _points()
    ls = _distances(centroids(qs, env["p"]))
    total = sum(ls, sympy.S.Zero)
    knots = knot_vector(qs, env["p"], "centroid")
    lo, hi = bounds["sum_j"]

    def knot(i):
        return sum((ls[j - 1] for j in range(_bound(lo, env, i), _bound(hi, env, i) + 1)), sympy.S.Zero) / total

    problems, fixes = [], []
    _check_blocks(bounds, env, knots, knot, problems, fixes)
    return _verdict(problems, "interior i = p+1..m-p-1, u_i = (l_1 + ... + l_{i-p})/L with L the sum of "
                    f"all {len(ls)} distances", fixes, [])


def _range_def10(bounds, env):
    hs = parameter_vector(_points(), "uniform")
    problems, fixes = [], []
    _compare_range("h_i", bounds["h_i"], (0, len(hs) - 1), env, problems, fixes)
    if not problems and any(sympy.Rational(i, env["n"]) != h for i, h in enumerate(hs)):
        problems.append("h_i = i/n does not give the uniform parameters")
    return _verdict(problems, _range_text("h_i", 0, len(hs) - 1, env), fixes, [])


def _parameter_range(method: str, root: Callable[[sympy.Expr], sympy.Expr]):
    def run(bounds, env):
        qs = _points()
        hs = parameter_vector(qs, method)
        chords = [root(sympy.sqrt(to_sympy(squared_distance(qs[j - 1], qs[j])))) for j in range(1, len(qs))]
        problems, fixes = [], []
        _compare_range("h_i", bounds["h_i"], (1, len(hs) - 1), env, problems, fixes)
        total = sum(chords[_bound(bounds["total_j"][0], env) - 1:_bound(bounds["total_j"][1], env)], sympy.S.Zero)
        lo, hi = (_bound(b, env) for b in bounds["h_i"])
        for i in range(lo, hi + 1):
            js = range(_bound(bounds["sum_j"][0], env, i), _bound(bounds["sum_j"][1], env, i) + 1)
            value = sum((chords[j - 1] for j in js), sympy.S.Zero) / total
            if i >= len(hs) or compare(value, hs[i]) != 0:
                problems.append(f"the printed sums give h_{i} ≠ the {method} parameter")
                break
        return _verdict(problems, _range_text("h_i", 1, len(hs) - 1, env) + ", h_0 = 0", fixes, [])

    return run


def _range_def13(bounds, env):
    qs = _points()
    problems, fixes = [], []
    lo, hi = (_bound(b, env) for b in bounds["T_sum"])
    divisor = _bound(bounds["T_divisor"], env)
    t = tuple(sum((q[d] for q in qs[lo:hi + 1]), Fraction(0)) / divisor for d in range(len(qs[0])))
    if t != centroid(qs):
        problems.append(f"T over Q_{lo}..Q_{hi} divided by {divisor} is not the centroid")
    _compare_range("w_i", bounds["w_i"], (0, len(Construction.thesis().curve().weights) - 1), env, problems, fixes)
    return _verdict(problems, "T over Q_0..Q_n divided by n+1; w_i, i = 0..n (0..8)", fixes, [])


_RANGE_CHECKS = {
    "range[Def.3].N": _range_def3,
    "range[Def.6].U": _range_def6,
    "range[Def.7].u": _range_def7,
    "range[Def.8].u": _range_def8,
    "range[Def.9].T": _range_def9_t,
    "range[Def.9].u": _range_def9_u,
    "range[Def.9].l": _range_def9_l,
    "range[Def.10].h": _range_def10,
    "range[Def.11].h": _parameter_range("chord", lambda d: d),
    "range[Def.12].h": _parameter_range("centripetal", sympy.sqrt),
    "range[Def.13].w": _range_def13,
}


# -- Markdown ----------------------------------------------------------------------


def _cell(text) -> str:
    if text is None:
        return ""
    return str(text).replace("|", "\\|").replace("\n", " ")


def _markdown(report: Report) -> str:
    totals, coefficients = report.totals(), report.coefficient_totals()
    errata = report.errata()
    out = [
        "# The thesis reproduced: verdicts and errata",
        "",
        f"Generated by symnurbs {__version__} with `{COMMAND}`; do not edit by hand.",
        "",
        f"Source: {report.source}",
        "",
        "Every number and formula the thesis prints in chapters 2–3 (transcribed in "
        "`symnurbs/data/thesis_printed.json`), the index ranges of Def. 3–13 and chapter 4's \"error\", "
        "compared with the exact construction. A number printed with k decimals is *exact*, *correctly rounded* "
        "(|exact − printed| ≤ ½·10⁻ᵏ), a *last-digit slip* (within 10⁻ᵏ) or *wrong*, decided from exact values "
        "or interval enclosures. Where a list drops trailing zeros (1,3 for 1,30) a number is read with the "
        "list's decimals. Formulas with printed decimals are judged number by number. The statements beyond "
        "numbers and formulas (the structure of a matrix, the terms listed in a sum, what a definition says a "
        "vector contains) are claims, each *holds*, *holds with a qualification* or an *erratum*.",
        "",
        "## Totals",
        "",
        "| verdict | items | printed numbers inside formulas |",
        "|---|---:|---:|",
        *[f"| {v} | {totals[v]} | {coefficients[v]} |" for v in VERDICTS],
        f"| **all** | **{len(report.items)}** | **{sum(coefficients.values())}** |",
        "",
        "| section | " + " | ".join(VERDICTS) + " |",
        "|---|" + "---:|" * len(VERDICTS),
        *[f"| {name} | " + " | ".join(str(counts[v]) for v in VERDICTS) + " |"
          for name, counts in report.sections().items()],
        "",
        "| claims | " + " | ".join(CLAIM_VERDICTS) + " | all |",
        "|---|" + "---:|" * (len(CLAIM_VERDICTS) + 1),
        "| statements of chapters 1–3 | " + " | ".join(str(n) for n in report.claim_totals().values())
        + f" | {len(report.claims)} |",
        "",
        f"## Errata ({len(errata)} items)",
        "",
        "| # | place | id | printed | correct | verdict | why |",
        "|---:|---|---|---|---|---|---|",
    ]
    for k, item in enumerate(errata, 1):
        out.append(f"| {k} | {_cell(item.place)} | `{_cell(item.id)}` | `{_cell(item.printed)}` | "
                   f"{_cell(item.correction or item.computed)} | {item.verdict} | {_cell(item.why)} |")
    out += ["", *markdown_errata(report.claims), "", "## All items", ""]
    current = None
    for item in report.items:
        if item.section != current:
            current = item.section
            out += ["", f"### {current}", "", "| id | printed | computed | verdict |", "|---|---|---|---|"]
        out.append(f"| `{_cell(item.id)}` | `{_cell(item.printed)}` | {_cell(item.computed)} | {item.verdict} |")
    out += ["", *markdown_claims(report.claims), ""]
    return "\n".join(out)


def _why(item: Item) -> str:
    """The reasons of one erratum: each incorrect printed number inside a formula,
    then the item's own notes."""
    reasons = []
    for c in item.coefficients:
        if c["verdict"] in (SLIP, WRONG):
            reason = f"{c['where']}: {c['printed']} for {c['computed']}, {c['verdict']}"
            if c["explanations"]:
                reason += " (" + "; ".join(c["explanations"]) + ")"
            reasons.append(reason)
    reasons += [n for n in item.notes if not n.startswith("every incorrect printed number")]
    return "; ".join(reasons)


# -- command line -------------------------------------------------------------------


def run(args) -> int:
    """``symnurbs thesis --report [--format markdown|json]``."""
    report = thesis_report()
    if getattr(args, "format", None) == "json":
        json.dump(report.to_dict(), sys.stdout, indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(report.to_markdown())
    return 0
