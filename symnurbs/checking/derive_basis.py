"""Derivations of N_{i,k} by the recursion (1)–(2), of R_{i,p} by (3) and of the
collocation matrix entries R_{c,p}(h_r), for :func:`symnurbs.checking.explain.explain`."""

from __future__ import annotations

import sympy

from ..construction.basis import nonempty_spans, span_polynomials, u as U
from ..kernel.rationals import MPQ, rational as to_rational
from ..kernel.real import Real
from .derive_data import curve_parameters, groups, weight_values
from .derive_rows import system_of, tidy
from .steps import (PieceValue, Step, from_terms, poly_latex, poly_text, polynomial_of, relation, show, show_latex,
                    u_terms)
from .quantities import Construction, _spans
from .verdicts import as_real, exact_sign

__all__ = ["span_triangle", "recursion_steps", "basis", "rational", "matrix", "knot_spans",
           "curve_weights", "is_zero", "coefficient_step"]


def is_zero(x) -> bool:
    x = sympy.sympify(x)
    if x.is_Rational:
        return x == 0
    if x.free_symbols:
        return sympy.expand(x) == 0
    return exact_sign(as_real(x, decide_zero=False)) == 0


def _clean(x):
    """x, with an exact zero written 0 and polynomials expanded (irrational
    constants are left as they are: expanding them costs more than it shows)."""
    x = sympy.sympify(x)
    if x.free_symbols:
        terms = u_terms(x)
        if all(c.is_Rational for c in terms.values()):
            return sympy.expand(x)
        return from_terms({k: _clean(c) for k, c in terms.items()})
    if x.is_Rational:
        return x
    if _radical_sum(x):
        x = sympy.expand(x)
        return sympy.S.Zero if x == 0 else x
    return sympy.S.Zero if is_zero(x) else x


def _radical_sum(x) -> bool:
    """A Q-combination of products of roots of rationals (no quotient of sums)."""
    return not any(isinstance(a, sympy.Pow) and a.exp.is_negative and a.base.is_Add
                   for a in sympy.preorder_traversal(x))


def knot_spans(construction: Construction, qid: str, param: str | None, g: dict):
    """(knots, [(knot index j, s, closed)]) of the spans the id covers."""
    curve = construction.curve(param)
    knots = tuple(sympy.sympify(u) for u in curve.knots)
    nonempty = nonempty_spans(knots)
    last = len(nonempty) - 1
    return knots, [(nonempty[s], s, s == last) for s in _spans(curve, g, qid)]


def span_triangle(knots, j: int, k: int) -> dict:
    """{(t, l): N_{t,l} on the span [u_j, u_{j+1})} for l = 0..k and the t with
    N_{t,l} possibly nonzero there (t = j-l..j); every other N_{t,l} is 0 there.
    The construction's own triangular scheme of eq. (2)
    (:func:`~symnurbs.construction.basis.span_polynomials`, in the ground-type
    rationals on rational knots as :func:`~symnurbs.construction.basis.basis_functions`
    runs it), written as polynomials in u."""
    rational = all(sympy.sympify(x).is_Rational for x in knots)
    work = [MPQ(int(x.p), int(x.q)) for x in map(sympy.sympify, knots)] if rational else knots
    table = {}
    for l, level in enumerate(span_polynomials(work, j, k)):
        for offset, poly in enumerate(level):
            terms = {e: (to_rational(c) if rational else sympy.sympify(c)) for e, c in enumerate(poly)}
            table[(j - l + offset, l)] = from_terms(terms)
    return table


def combination(pairs) -> sympy.Expr:
    """Σ c·P for constants c and polynomials P in u, coefficient by coefficient."""
    out: dict[int, sympy.Expr] = {}
    for c, poly in pairs:
        if poly == 0 or c == 0:
            continue
        for k, a in u_terms(poly).items():
            out[k] = out.get(k, sympy.S.Zero) + c * a
    return _clean(from_terms(out))


def _term(knots, t: int, l: int, table: dict):
    """(left, right, N_{t,l}) on the span of ``table`` by eq. (2): left and right
    are (factor or None when 0/0, the lower function on the span)."""
    lower_left = table.get((t, l - 1), sympy.S.Zero)
    lower_right = table.get((t + 1, l - 1), sympy.S.Zero)
    d1 = knots[t + l] - knots[t]
    d2 = knots[t + l + 1] - knots[t + 1]
    f1 = None if is_zero(d1) else (U - knots[t]) / d1
    f2 = None if is_zero(d2) else (knots[t + l + 1] - U) / d2
    value = (0 if f1 is None else f1 * lower_left) + (0 if f2 is None else f2 * lower_right)
    return (f1, lower_left, d1), (f2, lower_right, d2), value


def _is_rational(x) -> bool:
    return getattr(x, "is_Rational", False) is True


def _s(x) -> str:
    return sympy.sstr(x)


def _p(x) -> str:
    """x as a divisor: parenthesised unless an integer or a symbol."""
    text = sympy.sstr(x)
    return text if text.lstrip("-").isdigit() else f"({text})"


def _lat(x) -> str:
    return sympy.latex(x)


def _value(x) -> str:
    """``= x`` in LaTeX, or ``\\approx`` its decimal when the exact form is long."""
    if len(_s(x)) <= KNOT_LIMIT:
        return f"= {_lat(x)}"
    return r"\approx " + show(x).split("≈ ")[-1]


#: Longest exact knot written in a formula; longer ones (centroid knots) are written
#: by name, u_t, and defined once in the knot vector's step.
KNOT_LIMIT = 24


def _long(u) -> bool:
    return len(_s(u)) > KNOT_LIMIT


def knots_latex(knots) -> str:
    """``U = (…)`` in LaTeX; a long knot as u_t in the vector, then defined."""
    entries = [rf"u_{{{t}}}" if _long(u) else _lat(u) for t, u in enumerate(knots)]
    text = rf"U = \left({', '.join(entries)}\right)"
    for t, u in enumerate(knots):
        if _long(u):
            text += rf",\quad u_{{{t}}} = {show_latex(u)}"
    return text


def _knot(knots, t: int) -> str:
    """The knot u_t in a formula: its exact value, or its name when that is long."""
    return rf"u_{{{t}}}" if _long(knots[t]) else _lat(knots[t])


def _width_latex(knots, hi: int, lo: int, d) -> str:
    """u_hi - u_lo in a formula: its exact value, or by names when long."""
    return rf"(u_{{{hi}}} - u_{{{lo}}})" if _long(knots[hi]) or _long(knots[lo]) or _long(d) else _lat(d)


def span_words(knots, j: int, closed: bool) -> str:
    """The span ⟨u_j, u_(j+1)) in words: by its ends, or by name and decimals
    where an end's exact form is long (centroid knots)."""
    a, b = knots[j], knots[j + 1]
    close = "⟩" if closed else ")"
    if len(_s(a)) + len(_s(b)) <= 40:
        return f"⟨{_s(a)}, {_s(b)}{close}"
    return f"⟨u_{j}, u_{j + 1}{close} ≈ ⟨{show(a).split('≈ ')[-1]}, {show(b).split('≈ ')[-1]}{close}"


def recursion_steps(knots, i: int, k: int, j: int, closed: bool) -> tuple[list[Step], sympy.Expr]:
    """The steps of N_{i,k} on the span [u_j, u_{j+1}) by eq. (1)–(2), level by level."""
    table = span_triangle(knots, j, k)
    where = span_words(knots, j, closed)
    steps = []
    needed = {(t, l) for l in range(k + 1) for t in range(i, i + k - l + 1)}
    zero_note = []
    for t in sorted(t for t, l in needed if l == 0):
        one = t == j
        steps.append(Step(
            f"level 0 (eq. (1)) on {where}: N_{t},0 = {1 if one else 0} "
            f"(u_{t} = {_s(knots[t])}, u_{t + 1} = {_s(knots[t + 1])}: the span {'is' if one else 'is not'} "
            f"⟨u_{t}, u_{t + 1}))",
            rf"N_{{{t},0}}(u) = {1 if one else 0}\quad (u_{{{t}}} {_value(knots[t])},\ u_{{{t + 1}}} {_value(knots[t + 1])})",
            sympy.S.One if one else sympy.S.Zero))
    for l in range(1, k + 1):
        for t in range(i, i + k - l + 1):
            (f1, n1, d1), (f2, n2, d2), _ = _term(knots, t, l, table)
            value = table.get((t, l), sympy.S.Zero)
            parts, latex_parts = [], []
            for side, (f, lower, d, lo, hi, below) in enumerate((
                    (f1, n1, d1, t, t + l, t), (f2, n2, d2, t + 1, t + l + 1, t + 1))):
                diff = f"u_{hi} - u_{lo} = {_s(knots[hi])} - {_s(knots[lo])} = {_s(d)}"
                diff_latex = rf"u_{{{hi}}} - u_{{{lo}}} {_value(d)}"
                if f is None:
                    parts.append(f"[{diff}: 0/0 := 0]")
                    latex_parts.append(rf"\underbrace{{0}}_{{{diff_latex}:\ 0/0 := 0}}")
                    zero_note.append((t, l))
                    continue
                num = f"(u - {_s(knots[t])})" if side == 0 else f"({_s(knots[t + l + 1])} - u)"
                num_latex = rf"(u - {_knot(knots, t)})" if side == 0 else rf"({_knot(knots, t + l + 1)} - u)"
                d_latex = _width_latex(knots, hi, lo, d)
                if is_zero(lower):
                    parts.append(f"{num}/{_p(d)}·0 [{diff}, N_{below},{l - 1} = 0 here]")
                    latex_parts.append(rf"\frac{{{num_latex}}}{{{d_latex}}}\cdot 0")
                else:
                    parts.append(f"{num}/{_p(d)}·({poly_text(lower)}) [{diff}]")
                    latex_parts.append(rf"\frac{{{num_latex}}}{{{d_latex}}}\left({poly_latex(lower)}\right)")
            steps.append(Step(
                f"level {l} (eq. (2)) on {where}: N_{t},{l} = (u - u_{t})/(u_{t + l} - u_{t})·N_{t},{l - 1} "
                f"+ (u_{t + l + 1} - u)/(u_{t + l + 1} - u_{t + 1})·N_{t + 1},{l - 1} = "
                f"{' + '.join(parts)} = {poly_text(value)}",
                rf"N_{{{t},{l}}}(u) = {' + '.join(latex_parts)} {relation(value)} {poly_latex(value)}",
                value))
    return steps, table.get((i, k), sympy.S.Zero)


def _opening(qid, construction, degree: str):
    """(the id's groups, i, the degree named ``degree`` in them, U, its spans, the first step: U)."""
    _, param, g = groups(qid)
    knots, spans = knot_spans(construction, qid, param, g)
    steps = [Step(f"knot vector U = ({', '.join(_s(u) for u in knots)})", knots_latex(knots), knots)]
    return g, int(g["i"]), int(g[degree]), knots, spans, steps


def basis(qid, construction):
    _, i, k, knots, spans, steps = _opening(qid, construction, "k")
    pieces = []
    for j, s, closed in spans:
        more, value = recursion_steps(knots, i, k, j, closed)
        steps += more
        piece = PieceValue((knots[j], knots[j + 1]), closed, value, index=j)
        pieces.append(piece)
        steps.append(Step(f"N_{i},{k} = {poly_text(value)} on {piece.span_text()}",
                          rf"N_{{{i},{k}}}(u) {relation(value)} {poly_latex(value)},\quad u \in {piece.span_latex()}", piece))
    value = tuple(pieces)
    if len(pieces) > 1:
        steps.append(Step(f"N_{i},{k}: " + "; ".join(f"{p.text()} on {p.span_text()}" for p in pieces),
                          rf"N_{{{i},{k}}}(u) = " + _cases(pieces), value))
    else:
        steps[-1] = Step(steps[-1].text, steps[-1].latex, value)
    return steps, value


def _cases(pieces) -> str:
    if len(pieces) == 1:
        return rf"{pieces[0].latex()},\quad u \in {pieces[0].span_latex()}"
    rows = r" \\[8pt] ".join(rf"\displaystyle {p.latex()} & u \in {p.span_latex()}" for p in pieces)
    return rf"\begin{{cases}} {rows} \end{{cases}}"


def curve_weights(construction: Construction, steps: list, summary: bool = True):
    """The curve's exact weights (Def. 13 for centroid weights), with one summary step."""
    inner: list = []
    ws = weight_values(construction.evolve(centroid=None), inner)
    if summary:
        steps.append(Step(f"weights (Def. 13): w = ({', '.join(show(w) for w in ws)})",
                          rf"w = {show_latex(ws)}", ws))
    else:
        steps += inner
    return ws


def rational(qid, construction):
    g, i, p, knots, spans, steps = _opening(qid, construction, "p")
    ws = curve_weights(construction, steps)
    curve = construction.curve(groups(qid)[1])
    coordinates = curve.coordinates()
    steps.append(Step(f"eq. (3): R_{i},{p}(u) = w_{i}·N_{i},{p}(u) / Σ_j w_j·N_j,{p}(u); on the span ⟨u_s, u_(s+1)) "
                      f"only N_(s-{p}),{p} … N_s,{p} are nonzero",
                      rf"R_{{{i},{p}}}(u) = \frac{{w_{{{i}}} N_{{{i},{p}}}(u)}}{{\sum_j w_j N_{{j,{p}}}(u)}}", None))
    pieces = []
    for j, s, closed in spans:
        table = span_triangle(knots, j, p)
        piece_span = PieceValue((knots[j], knots[j + 1]), closed, sympy.S.Zero, index=j)
        where = piece_span.span_text()
        for t in range(j - p, j + 1):
            n_t = table.get((t, p), sympy.S.Zero)
            steps.append(Step(f"N_{t},{p} = {poly_text(n_t)} on {where} (recursion (2); explain N[{t},{p}]@{s})",
                              rf"N_{{{t},{p}}}(u) {relation(n_t)} {poly_latex(n_t)}", n_t))
        n_i = table.get((i, p), sympy.S.Zero) if j - p <= i <= j else sympy.S.Zero
        numerator = combination([(ws[i], n_i)])
        denominator = polynomial_of(coordinates[s].denominator)  # the curve's own Σ_t w_t·N_t,p
        steps.append(Step(f"numerator w_{i}·N_{i},{p} = {show(ws[i])}·({poly_text(n_i)}) = "
                          f"{poly_text(numerator)}",
                          rf"w_{{{i}}} N_{{{i},{p}}}(u) {relation(numerator)} {poly_latex(numerator)}", numerator))
        steps.append(Step(f"denominator Σ_(t={j - p}..{j}) w_t·N_t,{p} = {poly_text(denominator)}",
                          rf"\sum_{{t={j - p}}}^{{{j}}} w_t N_{{t,{p}}}(u) {relation(denominator)} {poly_latex(denominator)}", denominator))
        piece = PieceValue(piece_span.span, closed, numerator, sympy.S.One if numerator == 0 else denominator, j)
        pieces.append(piece)
        steps.append(Step(f"R_{i},{p} = {piece.text()} on {where}",
                          rf"R_{{{i},{p}}}(u) {relation(piece)} {piece.latex()},\quad u \in {piece.span_latex()}", piece))
    value = tuple(pieces)
    if "e" in g:
        return coefficient_step(steps, pieces, g, f"R_{i},{p}")
    return steps, value


def coefficient_step(steps, pieces, g: dict, name: str):
    """The last step of a coefficient id (``.num.u^k``, ``.den.u^k``)."""
    piece, e = pieces[0], int(g["e"])
    part = g.get("part", "num")
    if part == "num" and piece.numerator == 0 or part == "den" and piece.denominator == 1 and piece.numerator == 0:
        coefficients = (sympy.S.Zero,) if part == "num" else (sympy.S.One,)
    else:
        coefficients = piece.coefficients(part)
    value = coefficients[e] if e < len(coefficients) else sympy.S.Zero
    words = "numerator" if part == "num" else "denominator"
    steps.append(Step(f"coefficient of u^{e} in the {words} of {name} on {piece.span_text()} = {show(value)}",
                      rf"[u^{{{e}}}]\ \text{{{words}}} = {show_latex(value)}", value))
    return steps, value


def matrix(qid, construction):
    _, param, g = groups(qid)
    r, c = int(g["r"]), int(g["c"])
    name = param or construction.parametrization
    curve = construction.curve(param)
    p = curve.degree
    knots = tuple(sympy.sympify(u) for u in curve.knots)
    steps = []
    h = curve_parameters(construction, name)[r]
    steps.append(Step(f"h_{r} = {show(h)} ({name} parametrization, explain H[{name}][{r}])",
                      rf"h_{{{r}}} = {show_latex(h)}", h))
    steps.append(Step(f"knot vector U = ({', '.join(_s(u) for u in knots)})",
                      knots_latex(knots), knots))
    curve_weights(construction, steps)
    system = system_of(construction, param)
    j = system.spans[r]
    nonempty = nonempty_spans(knots)
    s, last = nonempty.index(j), j == nonempty[-1]
    steps.append(Step(f"h_{r} lies in the span ⟨u_{j}, u_{j + 1}{'⟩' if last else ')'} = ⟨{_s(knots[j])}, "
                      f"{_s(knots[j + 1])}{'⟩' if last else ')'} (span @{s}): only N_{j - p},{p} … N_{j},{p} are nonzero",
                      rf"h_{{{r}}} \in \langle u_{{{j}}}, u_{{{j + 1}}})", None))
    table = span_triangle(knots, j, p)
    values = system.rows[r]  # N_{t,p}(h_r): the construction's values
    for t in range(j - p, j + 1):
        poly = table.get((t, p), sympy.S.Zero)
        steps.append(Step(f"N_{t},{p}(h_{r}) = [{poly_text(poly)}] at u = {show(h)} = {show(values[t])}",
                          rf"N_{{{t},{p}}}(h_{{{r}}}) = {show_latex(values[t])}", values[t]))
    total = system.at_h[r]
    steps.append(Step(f"W(h_{r}) = Σ_(t={j - p}..{j}) w_t·N_t,{p}(h_{r}) = {show(total)}",
                      rf"W(h_{{{r}}}) = \sum_{{t={j - p}}}^{{{j}}} w_t N_{{t,{p}}}(h_{{{r}}}) = {show_latex(total)}",
                      total))
    value = tidy(curve.rational_matrix[r][c])  # the curve's own R_{c,p}(h_r)
    if c in values and not _zero(values[c]):
        middle = f" = w_{c}·({_s(values[c])}) / W(h_{r})" if _is_rational(values[c]) else ""
        steps.append(Step(f"eq. (3): R_{c},{p}(h_{r}) = w_{c}·N_{c},{p}(h_{r}) / W(h_{r}){middle} = {show(value)}",
                          rf"R_{{{c},{p}}}(h_{{{r}}}) = \frac{{w_{{{c}}} N_{{{c},{p}}}(h_{{{r}}})}}{{W(h_{{{r}}})}} = "
                          rf"{show_latex(value)}", value))
    else:
        steps.append(Step(f"N_{c},{p}(h_{r}) = 0, so R_{c},{p}(h_{r}) = 0 (eq. (3))",
                          rf"R_{{{c},{p}}}(h_{{{r}}}) = 0", value))
    return steps, value


def _zero(x) -> bool:
    """Whether an entry of the construction is exactly 0 (rational zero; a certified entry is nonzero
    unless the construction made it exact)."""
    if isinstance(x, Real):
        return x.fraction == 0
    return x == 0
