"""Checking a claimed number or formula against the exact construction.

A student who derived N_{4,2} by hand, a teacher grading a worksheet, an author
checking a printed table: each names a quantity of a construction by an id and
gives a claim; :func:`check` returns a :class:`Check` with a verdict, the exact
value or form, where the claim differs, and -- when a wrong printed value is
reproduced by a rounded intermediate -- which one.

**Ids** (the scheme of the thesis transcription ``symnurbs/data/thesis_printed.json``;
indices are 0-based as in the thesis; ``[param]`` is optional and names the
parametrization, ``uniform``, ``chord`` or ``centripetal``, default: the
construction's own)::

    Q[i].x   data.Q[i].x     data point coordinate (.x .y .z)
    H[param][i]              parameter h_i (Def. 10-12)
    U[param][i]              knot u_i (Def. 7-9)
    T.x                      centroid coordinate (eq. (13))
    w[i]                     weight w_i (Def. 13)
    w[i].formula             the weight's formula sqrt(sqrt((T.x-x_i)^2+(T.y-y_i)^2)) written out
    N[i,k]@[a,b]             basis function N_{i,k} on the spans covering [a,b] (eq. (1)-(2))
    R[i,p]@[a,b]             rational basis function R_{i,p} there (eq. (3)), p = degree
    R[i,p]@[a,b].num.u^k     one coefficient of its numerator w_i N_{i,p} (.den.u^k: denominator)
    matrix[param][r][c]      collocation matrix entry R_{c,p}(h_r) (row r = parameter index,
                             column c = basis index), as in section 3.5
    P[param][i].x            control point coordinate (Table 1)
    x(u)@[a,b]               coordinate function x(u) (y(u), z(u)) on a span (eq. (20)-(21))
    x(u)@[a,b].u^k           coefficient of u^k of its numerator Σ N_i w_i P_i (.den.u^k:
                             of its denominator Σ N_i w_i, the thesis's normalisation)

A span ``[a,b]`` must start and end at knots (``@2`` names the third nonempty
span by index instead, for irrational knots).

**Verdicts.**  A number printed with k decimals is ``exact``, ``correctly
rounded`` (|exact - printed| <= 1/2·10^-k), a ``last-digit slip`` (within
10^-k, e.g. truncated) or ``wrong``, decided from exact values or rigorous
interval enclosures, never from floats.  ``decimals`` gives the precision of the
context when trailing zeros were dropped (the thesis prints 1,3 for 1.30): a
number is then read with max(its own decimals, decimals).  A claimed number
that is an expression rather than one printed number (``1/6``,
``sqrt(2)*7801^(1/4)/6``) is ``exact`` or ``wrong``.  A formula without
printed decimals is ``exact`` (equal to the exact one) or ``wrong``, with the
spans and coefficients where it differs and the correct form.  A formula with
printed decimals (the R_{i,3} of section 3.4, x(u) of (20)) is compared
coefficient by coefficient in the thesis's normalisation, with a verdict per
printed number; its verdict is the worst of them.

>>> c = check("N[4,2]@[1/3,1/2]", "-36u^2-30u-11/2")
>>> c.verdict, c.computed
('wrong', '-36u^2 + 30u - 11/2')
>>> check("w[8]", "2,21").verdict
'last-digit slip'
>>> check("U[4]", "1/6").verdict
'exact'
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from fractions import Fraction
from functools import lru_cache
from importlib import resources
from typing import Sequence

import sympy

from ..errors import FormulaSyntaxError, QuantityError, SymnurbsError
from ..kernel.order import compare
from ..kernel.real import Real, round_places
from .claims import (
    claim_constants, cross, match_part, over_constant, claimed_poly, printed_numbers, single_number, Slot,
)
from .formula import Formula, Number, parse
from .quantities import (
    Construction, Piece, Quantity, correct_form, name_of, number_text, piece_text, power_text, show_span,
    weight_expr, quantity, quantity_ids,
)
from ..kernel.notation import is_rational_text
from .verdicts import (
    computed_lines, computed_shown,
    EXACT, ROUNDED, SLIP, UNDEFINED, VERDICTS, WRONG, as_real, classify, decimal_text, difference, exact_text_of,
    is_rational, round_fraction, exact_sign, styled, sympy_constant, truncate, worst_verdict, round_decimals,
)

__all__ = [
    "VERDICTS", "EXACT", "ROUNDED", "SLIP", "WRONG", "UNDEFINED", "Construction", "Alternative", "Quantity",
    "Coefficient", "Check", "quantity", "quantity_ids", "check", "judge_number", "round_decimals",
    "thesis_alternatives", "rounded_alternatives", "printed_values",
]


# -- rounded intermediates -------------------------------------------------------------


@dataclass(frozen=True)
class Alternative:
    """A construction with a rounded intermediate, what it means in words, and
    the quantities it can explain: their names (``"w"``, ``"R"``, ``"matrix"``,
    ``"P"``, ``"x(u)"``, ...) and, if not all, their parametrizations.  An
    alternative never explains the intermediate it replaces (the rounded
    weights do not "explain" a printed weight)."""

    label: str
    construction: Construction
    affects: frozenset[str]
    parametrizations: frozenset[str] | None = None

    def applies(self, name: str, parametrization: str) -> bool:
        return name in self.affects and (self.parametrizations is None or parametrization in self.parametrizations)


_DOWNSTREAM_OF_WEIGHTS = frozenset({"R", "matrix", "P", "x(u)"})


_DOWNSTREAM_OF_PARAMETERS = frozenset({"matrix", "P", "x(u)", "U", "N", "R"})


def _decimal_tuple(values: Sequence[str]) -> tuple[Fraction, ...]:
    return tuple(Fraction(v) for v in values)


@lru_cache(maxsize=1)
def printed_values() -> dict[str, str]:
    """The printed value of every item of the thesis transcription, by id."""
    return {item["id"]: item["printed"] for item in load_transcription()["items"]}


@lru_cache(maxsize=1)
def load_transcription() -> dict:
    """``symnurbs/data/thesis_printed.json``: every number and formula the thesis prints."""
    text = resources.files("symnurbs").joinpath("data/thesis_printed.json").read_text(encoding="utf-8")
    return json.loads(text)


def thesis_alternatives() -> tuple[Alternative, ...]:
    """The thesis's own rounded intermediates, as printed: T of 3.4, the weights of
    3.4, the parameters (16)-(17), and weights and parameters together."""
    printed = printed_values()
    base = Construction.thesis()
    t = (Fraction(printed["T.x"]), Fraction(printed["T.y"]))
    ws = _decimal_tuple([printed[f"w[{i}]"] for i in range(len(base.points))])
    hs = tuple(
        (name, _decimal_tuple([printed[f"H[{name}][{i}]"] for i in range(len(base.points))]))
        for name in ("chord", "centripetal")
    )
    shown_t = f"[{printed['T.x']}; {printed['T.y']}]"
    rounded_h = frozenset(name for name, _ in hs)
    return (
        Alternative(f"T as printed in 3.4 ({shown_t})", base.evolve(centroid=t), frozenset({"w"})),
        Alternative("the weights as printed in 3.4", base.evolve(weights=ws), _DOWNSTREAM_OF_WEIGHTS),
        Alternative("the parameters as printed in (16)–(17)", base.evolve(parameter_values=hs),
                    _DOWNSTREAM_OF_PARAMETERS, rounded_h),
        Alternative("the weights of 3.4 and the parameters of (16)–(17) as printed",
                    base.evolve(weights=ws, parameter_values=hs), _DOWNSTREAM_OF_WEIGHTS, rounded_h),
    )


def rounded_alternatives(construction: Construction, decimals: int) -> tuple[Alternative, ...]:
    """Intermediates rounded to ``decimals`` decimals: T, the weights, the
    parameters, and weights with parameters."""
    curve = construction.curve()
    k = decimals
    t = tuple(round_fraction(Fraction(c.p, c.q), k) for c in curve.centroid)
    ws = tuple(Fraction(round_decimals(Real.from_expr(w), k)) for w in curve.weights)
    hs = []
    for name in construction.names():
        try:
            params = construction.curve(name).parameters
        except SymnurbsError:
            continue
        if not all(h.is_Rational for h in params):
            hs.append((name, tuple(Fraction(round_decimals(Real.from_expr(h), k)) for h in params)))
    hs = tuple(hs)
    out = []
    if curve.weighting == "centroid" and t != tuple(Fraction(c.p, c.q) for c in curve.centroid):
        out.append(Alternative(f"T rounded to {k} decimals", construction.evolve(centroid=t), frozenset({"w"})))
    if not all(w.is_Rational for w in curve.weights):
        out.append(Alternative(f"the weights rounded to {k} decimals", construction.evolve(weights=ws),
                               _DOWNSTREAM_OF_WEIGHTS))
    if hs:
        names = frozenset(name for name, _ in hs)
        out.append(Alternative(f"the parameters rounded to {k} decimals", construction.evolve(parameter_values=hs),
                               _DOWNSTREAM_OF_PARAMETERS, names))
        out.append(Alternative(f"the weights and the parameters rounded to {k} decimals",
                               construction.evolve(weights=ws, parameter_values=hs), _DOWNSTREAM_OF_WEIGHTS, names))
    return tuple(out)


def judge_number(value, printed: str | Fraction, decimals: int | None = None) -> str:
    """The verdict of a printed number for an exact ``value`` (a :class:`Real`, a
    SymPy number or a Fraction).  ``printed`` is text such as ``"2,53"``; its
    decimals count, or ``decimals`` if that is larger.

    >>> judge_number(sympy.Rational(1, 8), "0.125"), judge_number(sympy.sqrt(2), "1.41")
    ('exact', 'correctly rounded')
    >>> judge_number(sympy.sqrt(2), "1.42"), judge_number(sympy.sqrt(2), "1,40")
    ('last-digit slip', 'wrong')
    """
    if isinstance(printed, Fraction):
        number, k = printed, 0
    else:
        literal = single_number(parse(printed))
        if literal is None:
            raise FormulaSyntaxError(f"expected one printed number, got {printed!r}")
        number, k = literal
    return classify(as_real(value), number, max(k, decimals or 0))


# -- checks ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Coefficient:
    """One printed number inside a formula (or the number itself), judged."""

    where: str  # "numerator u^2 on ⟨1/3, 1/2)", "value", ...
    printed: str
    computed: Real | None
    decimals: int
    verdict: str
    correction: str | None = None
    explanations: tuple[str, ...] = ()
    position: int | None = None  # where the number stands in the claim

    def computed_text(self) -> str:
        if self.computed is None:
            return "—"
        return decimal_text(self.computed, self.decimals + 3)


@dataclass(frozen=True)
class Check:
    """The outcome of checking one claim against one quantity."""

    id: str
    quantity: str
    claim: str
    verdict: str
    computed: str  # the exact value or form (certified decimals where irrational)
    correction: str | None = None  # what should have been printed
    exact: str | None = None
    differences: tuple[str, ...] = ()
    coefficients: tuple[Coefficient, ...] = ()
    explanations: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {
            "id": self.id, "quantity": self.quantity, "claim": self.claim, "verdict": self.verdict,
            "computed": self.computed, "correction": self.correction, "exact": self.exact,
            "differences": list(self.differences),
            "coefficients": [
                {"where": c.where, "printed": c.printed, "computed": c.computed_text(), "decimals": c.decimals,
                 "verdict": c.verdict, "correction": c.correction, "explanations": list(c.explanations)}
                for c in self.coefficients
            ],
            "explanations": list(self.explanations),
        }

    def __str__(self) -> str:
        lines = [f"{self.id}: {self.quantity}", f"  claimed:  {self.claim}", *computed_lines(self.computed, self.exact)]
        lines.append(f"  verdict:  {self.verdict}")
        if self.correction and self.verdict not in (EXACT, ROUNDED):
            lines.append(f"  correct:  {self.correction}")
        lines += [f"  - {d}" for d in self.differences]
        for c in self.coefficients:
            if c.where == "value":
                continue
            if c.verdict not in (EXACT, ROUNDED) or len(self.coefficients) > 1:
                lines.append(f"  · {c.where}: printed {c.printed}, {computed_shown(c.computed, c.computed_text())}: {c.verdict}")
                lines += [f"      {e}" for e in c.explanations]
        lines += [f"  ! {e}" for e in self.explanations]
        return "\n".join(lines)


def check(
    qid: str,
    claim: str,
    *,
    construction: Construction | None = None,
    decimals: int | None = None,
    alternatives: Sequence[Alternative] | None = None,
    diagnosis: bool = False,
) -> Check:
    """Check ``claim`` (plain math or LaTeX) for the quantity ``qid``.

    ``decimals``: the precision of the context when trailing zeros were dropped
    (the thesis prints its weights to 2 decimals, 1,3 meaning 1.30); integers
    standing alone as coefficients are then read as rounded too.
    ``alternatives``: constructions with rounded intermediates tried when a
    printed number is not correct; default: the thesis's own printed
    intermediates for the thesis, otherwise intermediates rounded to the claim's
    decimals; ``()`` tries none.  ``diagnosis``: name the typical mistake
    (:mod:`~symnurbs.checking.diagnose`) that reproduces a wrong formula.
    """
    construction = construction or Construction.thesis()
    q = quantity(qid, construction)
    formula = parse(claim)
    result = _judge(q, formula, decimals)
    if diagnosis and result.verdict in (SLIP, WRONG):
        from .diagnose import diagnoses  # the typical mistake that reproduces the claim
        result = replace(result, differences=result.differences + diagnoses(q, formula, decimals, construction))
    if result.verdict in (SLIP, WRONG) and q.kind != "weight formula":
        result = _with_slip_kinds(result)
        if alternatives is None:
            alternatives = _default_alternatives(construction, formula, decimals)
        name, param = name_of(qid)
        tried = [a for a in alternatives if a.applies(name, param or construction.parametrization)]
        result = _explain(result, qid, formula, decimals, tried)
    return result


def _with_slip_kinds(result: Check) -> Check:
    """Name the typical misprint behind each incorrect printed number: in the
    differences of a number, in the explanations of a number inside a formula."""
    if len(result.coefficients) == 1 and result.coefficients[0].where == "value":
        return replace(result, differences=result.differences + _slip_kinds(result.coefficients[0]))
    coefficients = tuple(replace(c, explanations=c.explanations + _slip_kinds(c)) for c in result.coefficients)
    return replace(result, coefficients=coefficients)


def _point_decimal(printed: str) -> str:
    """A printed decimal with a point: ``2,54`` and LaTeX's ``2{,}54`` are 2.54."""
    return printed.replace("{,}", ".").replace(",", ".")


def _slip_kinds(c: Coefficient) -> tuple[str, ...]:
    """Typical misprints of one printed number: truncation instead of rounding,
    a shifted decimal point, two swapped digits, a lost minus sign."""
    if c.verdict not in (SLIP, WRONG) or c.computed is None:
        return ()
    notes = []
    shown = _point_decimal(c.printed)
    printed = Fraction(shown)
    if c.verdict == SLIP and printed == truncate(c.computed, c.decimals):
        notes.append(f"the exact value truncated, not rounded, to {c.decimals} decimals")
    for factor, places in ((Fraction(1, 10), 1), (Fraction(10), -1)):
        k = c.decimals + places
        if printed != 0 and k >= 0 and classify(c.computed, printed * factor, k) in (EXACT, ROUNDED):
            notes.append(f"the digits of {round_decimals(c.computed, k)} with the decimal point shifted by one place")
    if printed != 0 and classify(c.computed, -printed, c.decimals) in (EXACT, ROUNDED):
        notes.append("the sign is wrong")
    correct = round_decimals(c.computed, c.decimals)
    if len(correct) == len(shown) and correct != shown:
        where = [j for j, (x, y) in enumerate(zip(correct, shown)) if x != y]
        if len(where) == 2 and where[1] == where[0] + 1 and correct[where[0]] == shown[where[1]] \
                and correct[where[1]] == shown[where[0]]:
            notes.append(f"two adjacent digits swapped ({shown} for {correct})")
    return tuple(notes)


def _default_alternatives(construction, formula, decimals) -> tuple[Alternative, ...]:
    if construction == Construction.thesis():
        return thesis_alternatives()
    k = max([n.decimals for n in formula.numbers] + [decimals or 0])
    return rounded_alternatives(construction, k) if k else ()


def _judge(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    if q.kind == "number":
        return _judge_number(q, formula, decimals)
    if q.kind == "weight formula":
        return _judge_weight_formula(q, formula, decimals)
    return _judge_function(q, formula, decimals)


def _explain(result: Check, qid, formula, decimals, alternatives) -> Check:
    """Recompute with each rounded intermediate; report those that reproduce
    the printed value (and, if none does, which were tried)."""
    notes = list(result.explanations)
    coefficients = list(result.coefficients)
    single = len(coefficients) == 1 and coefficients[0].where == "value"
    for alternative in alternatives:
        try:
            other = _judge(quantity(qid, alternative.construction), formula, decimals)
        except SymnurbsError:
            continue
        if len(other.coefficients) != len(coefficients):
            continue
        for j, (mine, theirs) in enumerate(zip(coefficients, other.coefficients)):
            if single:
                break
            if mine.verdict in (SLIP, WRONG) and theirs.verdict in (EXACT, ROUNDED):
                how = "exactly" if theirs.verdict == EXACT else f"correctly rounded from {theirs.computed_text()}"
                note = f"reproduced ({how}) with {alternative.label}"
                coefficients[j] = replace(mine, explanations=mine.explanations + (note,))
        if result.verdict in (SLIP, WRONG) and other.verdict in (EXACT, ROUNDED):
            how = "exactly" if other.verdict == EXACT else "correctly rounded"
            notes.append(f"the printed value is reproduced ({how}) with {alternative.label}")
    if result.coefficients and not single:
        bad = [c for c in coefficients if c.verdict in (SLIP, WRONG)]
        unexplained = [c for c in bad if not any(e.startswith("reproduced") for e in c.explanations)]
        if not unexplained and not any("the printed value is reproduced" in n for n in notes):
            notes.append("every incorrect printed number is reproduced by a rounded intermediate (see the numbers)")
    explained = any("reproduced" in n for n in notes) or any(
        e.startswith("reproduced") for c in coefficients for e in c.explanations)
    if alternatives and not explained:
        notes.append("not reproduced with " + ", nor with ".join(a.label for a in alternatives))
    return replace(result, coefficients=tuple(coefficients), explanations=tuple(dict.fromkeys(notes)))


# -- numbers ---------------------------------------------------------------------------


def _judge_number(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    if not formula.is_constant:
        raise QuantityError(f"{q.id} is a number, but the claim {formula.text!r} contains u")
    x = q.value
    single = single_number(formula)
    exact = exact_text_of(x, q.show_exact)
    if single is not None:
        number, own = single
        k = max(own, decimals or 0)
        verdict = classify(x, number, k)
        correction = styled(round_decimals(x, k), formula.text) if verdict != EXACT else None
        computed = decimal_text(x, k + 3)
        coefficient = Coefficient("value", formula.text, x, k, verdict, correction, position=1)
        differences = ()
        if own and k > own and verdict in (SLIP, WRONG) and classify(x, number, own) in (EXACT, ROUNDED):
            differences = (f"read with its own {own} decimal{'s' if own != 1 else ''} it would be correctly "
                           f"rounded; the context prints {k} decimals, dropping trailing zeros",)
        shown = q.short_exact(points=1 << 30) or exact  # simplified where short; never builds a curve's form
        return Check(q.id, q.description, formula.text, verdict, computed, correction, shown,
                     differences=differences, coefficients=(coefficient,))
    claimed = as_real(formula.expr)
    equal = exact_sign(difference(x, claimed)) == 0
    verdict = EXACT if equal else WRONG
    differences = () if equal else (f"the claim's value is ≈ {decimal_text(claimed, 12)}",)
    exact = exact or q.short_exact()
    computed = exact if is_rational_text(exact) else decimal_text(x, 15)
    return Check(q.id, q.description, formula.text, verdict, computed, None if equal else computed, exact,
                 differences=differences)


# -- the weight formula of Def. 13 -----------------------------------------------------


def _judge_weight_formula(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    """Is the claim sqrt(|Q_i T|) -- with the exact T (exact), with T rounded to
    the claim's decimals (correctly rounded), or something else (wrong)?"""
    if not formula.is_constant:
        raise QuantityError(f"{q.id} is a number formula, but the claim {formula.text!r} contains u")
    i, points, t = q.context["index"], q.context["points"], q.context["centroid"]
    k = max([n.decimals for n in formula.numbers] + [decimals or 0])
    t_rounded = tuple(round_fraction(c, k) for c in t)
    claimed = formula.expr
    exact_formula = weight_expr(points[i], t)
    computed = f"sqrt(sqrt({_squares(points[i], t, None)})) = {decimal_text(q.value, 6)}"
    if compare(claimed, exact_formula) == 0:
        return Check(q.id, q.description, formula.text, EXACT, computed, exact=sympy.sstr(exact_formula))
    if compare(claimed, weight_expr(points[i], t_rounded)) == 0:
        note = f"the formula of Def. 13 with T rounded to {k} decimals, T ≐ [{'; '.join(round_places(c, k) for c in t_rounded)}]"
        return Check(q.id, q.description, formula.text, ROUNDED, computed, exact=sympy.sstr(exact_formula),
                     differences=(note,))
    differences = []
    for j, other in enumerate(points):
        if j != i and compare(claimed, weight_expr(other, t_rounded)) == 0:
            shown = "; ".join(str(c) for c in other)
            mine = "; ".join(str(c) for c in points[i])
            differences.append(f"it is the formula of w_{j}: it uses Q_{j} = [{shown}] instead of Q_{i} = [{mine}]")
    correction = f"sqrt(sqrt({_squares(points[i], t_rounded, k)}))"
    differences.append(f"the value of the claim is {decimal_text(as_real(claimed), 6)}")
    return Check(q.id, q.description, formula.text, WRONG, computed, correction, sympy.sstr(exact_formula),
                 differences=tuple(differences))


def _squares(point, t, k) -> str:
    show = (lambda c: str(c)) if k is None else (lambda c: round_places(c, k))  # noqa: E731
    return " + ".join(f"({show(s)} - {c})^2" for c, s in zip(point, t))


# -- piecewise functions ---------------------------------------------------------------


def _judge_function(q: Quantity, formula: Formula, decimals: int | None) -> Check:
    printed = printed_numbers(formula, decimals)
    if not printed:
        return _judge_exact_function(q, formula)
    return _judge_printed_function(q, formula, printed, decimals)


def _judge_exact_function(q: Quantity, formula: Formula) -> Check:
    """A claim without printed decimals: equal as a function on every span?"""
    num_node, den_node = formula.parts()
    cn = claim_constants(num_node)
    cd = [Fraction(1)] if den_node is None else claim_constants(den_node)
    if cn is None or cd is None:
        num, den = sympy.fraction(sympy.together(formula.expr))
        cn, cd = claimed_poly(num), claimed_poly(den)
    if cn is None or cd is None:
        raise FormulaSyntaxError(f"the claim {formula.text!r} is not a rational function of u")
    by_message: dict[str, list[str]] = {}
    spans_wrong = []
    for piece in q.pieces:
        diff = cross(cn, cd, piece)
        if all(exact_sign(d) == 0 for d in diff):
            continue
        spans_wrong.append(piece)
        by_message.setdefault(_where_differs(cn, cd, piece), []).append(show_span(piece))
    differences = [f"on {', '.join(spans)}: {message}" for message, spans in by_message.items()]
    verdict = WRONG if spans_wrong else EXACT
    computed = correct_form(q.pieces)
    if spans_wrong and len(spans_wrong) < len(q.pieces):
        good = [show_span(p) for p in q.pieces if p not in spans_wrong]
        differences.append(f"equal on {', '.join(good)}")
    if spans_wrong and q.family is not None and any(c != 0 for c in cn):
        twins = [name for name, piece in q.family() if all(exact_sign(d) == 0 for d in cross(cn, cd, piece))]
        if twins:
            differences.append("the claim is exactly " + ", ".join(twins))
    return Check(q.id, q.description, formula.text, verdict, computed, None if verdict == EXACT else computed,
                 differences=tuple(differences))


def _where_differs(cn, cd, piece: Piece) -> str:
    polynomial = len(piece.denominator) == 1 and len(cd) == 1
    if not polynomial:
        return f"the rational functions differ; exact: {piece_text(piece)}"
    parts = []
    for k in range(max(len(cn), len(piece.numerator)) - 1, -1, -1):
        claimed = cn[k] if k < len(cn) else 0
        exact = piece.numerator[k] if k < len(piece.numerator) else Real.rational(0)
        c = as_real(claimed / cd[0] if is_rational(cd[0]) else sympy_constant(claimed) / cd[0])
        if exact_sign(difference(c, exact)) != 0:
            parts.append(f"coefficient of {power_text(k)}: claimed {number_text(c)}, exact {number_text(exact)}")
    return "; ".join(parts)


# -- claims with printed decimals: number by number ------------------------------------


def _judge_printed_function(q: Quantity, formula: Formula, printed: list[Number], decimals: int | None) -> Check:
    num_node, den_node = formula.parts()
    coefficients, differences = [], []
    for piece in q.pieces:
        numerator, scale = piece.numerator, piece.scale
        if den_node is None:  # a polynomial claim: the quantity must be one (a constant denominator)
            numerator, scale = over_constant(piece, formula)
        where = show_span(piece) if len(q.pieces) > 1 else ""
        slots, notes = match_part(formula, num_node, numerator, printed, "numerator", where, scale, piece.shape)
        if den_node is not None:
            more, more_notes = match_part(formula, den_node, piece.denominator, printed, "denominator", where)
            slots, notes = slots + more, notes + more_notes
        differences += notes
        coefficients += [_judge_slot(slot, decimals) for slot in slots]
    verdict = worst_verdict([c.verdict for c in coefficients] + ([WRONG] if differences else []))
    correction = _corrected_text(formula, coefficients) if verdict not in (EXACT, ROUNDED) else None
    return Check(q.id, q.description, formula.text, verdict, correct_form(q.pieces), correction,
                 differences=tuple(differences), coefficients=tuple(coefficients))


def _judge_slot(slot: Slot, decimals: int | None) -> Coefficient:
    n = slot.number
    k = max(n.decimals, decimals or 0)
    shown = ("-" if slot.sign < 0 else "") + n.text
    if slot.target is None:
        return Coefficient(slot.where, shown, None, k, WRONG, position=n.position)
    verdict = classify(slot.target, slot.sign * n.value, k)
    correction = None
    if verdict in (SLIP, WRONG):  # the coefficient as it should be printed
        correction = styled(round_decimals(slot.target, k), n.text)
    return Coefficient(slot.where, shown, slot.target, k, verdict, correction, position=n.position)


def _corrected_text(formula: Formula, coefficients: Sequence[Coefficient]) -> str | None:
    """The claim with each incorrectly printed number replaced by its correct
    rounding (numbers that are right stay as printed)."""
    fixes = {c.position: _literal(c) for c in coefficients
             if c.correction is not None and c.verdict in (SLIP, WRONG) and c.position is not None}
    if not fixes:
        return None
    out, last = [], 0
    for number in formula.numbers:
        if number.position not in fixes:
            continue
        start = number.position - 1
        end = start + _source_length(formula.text, start, number)
        fix = fixes[number.position]
        if "{,}" in formula.text[start:end]:  # keep LaTeX's decimal comma
            fix = fix.replace(",", "{,}")
        out += [formula.text[last:start], fix]
        last = end
    out.append(formula.text[last:])
    return "".join(out)


def _literal(c: Coefficient) -> str:
    """The text that replaces the printed number so that the coefficient reads
    ``c.correction`` (the number may stand after a minus sign)."""
    signed = c.correction
    if c.printed.startswith("-"):
        return signed[1:] if signed.startswith("-") else f"(-{signed})"
    return f"({signed})" if signed.startswith("-") else signed


def _source_length(text: str, start: int, number: Number) -> int:
    """Length of the number in the source text ({,} counts three characters)."""
    if text.startswith(number.text, start):
        return len(number.text)
    return len(number.text.replace(",", "{,}"))
