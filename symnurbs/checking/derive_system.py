"""Derivations of the control points by elimination in system (5) and of the
coordinate functions x(u), y(u) by (4), for :func:`symnurbs.checking.explain.explain`.

System (5), R(H)·P = Q with R_{r,c} = w_c N_{c,p}(h_r) / W(h_r), W(h) = Σ_t w_t N_{t,p}(h),
is multiplied row by row by W(h_r): A·Z = b with the B-spline matrix A = [N_{c,p}(h_r)]
(named A so that an entry A_{r,c} is never read as the basis function N_{r,c}),
the homogeneous unknowns Z_c = w_c P_c and b_r = W(h_r)·Q_r.  It is solved by banded
Gaussian elimination without pivoting (A is totally positive), then P_c = Z_c / w_c.

The rows and every step of the elimination are the construction's own
(:mod:`~symnurbs.checking.derive_rows`: :func:`~symnurbs.construction.collocation.collocation`
and the log of :func:`~symnurbs.construction.collocation.solve_banded`); the control
points and the coordinate functions are the curve's.
"""

from __future__ import annotations

import sympy

from .derive_basis import coefficient_step, curve_weights, knot_spans, knots_latex, span_triangle
from .derive_data import curve_parameters, groups
from .derive_rows import number, system_of, tidy
from .steps import PieceValue, Step, poly_latex, poly_text, polynomial_of, relation, show, show_latex
from .quantities import _AXES, Construction

__all__ = ["solve", "control_point", "coordinate", "MAX_FULL"]

#: Systems up to this many points are eliminated step by step in full; larger ones
#: show the steps near the asked row and summarise the rest.
MAX_FULL = 12


def _divisor(x) -> str:
    text = show(x)
    return text if text.lstrip("-").isdigit() or " " not in text and "/" not in text else f"({text})"


def _row_text(row: dict, lo: int, hi: int) -> str:
    """The entries of a row; ``≈ [a, b, c]`` (one mark) when the irrational ones are
    certified decimals only."""
    cells = [show(row.get(c, 0)) for c in range(lo, hi + 1)]
    if any(c.startswith("≈ ") for c in cells) and all(c.startswith("≈ ") or " " not in c for c in cells):
        return "≈ [" + ", ".join(c.removeprefix("≈ ") for c in cells) + "]"
    return "[" + ", ".join(cells) + "]"


def solve(construction: Construction, param: str | None, d: int, steps: list, target: int | None = None):
    """The homogeneous control points Z_c = w_c·P_c (coordinate ``d``, the
    elimination's values) and the curve's weights, with the steps of the
    elimination appended to ``steps``: the construction's rows and its banded
    elimination (:mod:`~symnurbs.checking.derive_rows`), step by step."""
    name = param or construction.parametrization
    curve = construction.curve(param)
    p = curve.degree
    knots = tuple(sympy.sympify(u) for u in curve.knots)
    n = len(curve.points) - 1
    full = n + 1 <= MAX_FULL
    hs = curve_parameters(construction, name)
    steps.append(Step(f"parameters H ({name}, Def. 10–12; explain H[{name}][i]) = ({', '.join(show(h) for h in hs)})",
                      rf"H = {show_latex(hs)}", hs))
    steps.append(Step(f"knot vector U (Def. 7–9; explain U[i]) = ({', '.join(sympy.sstr(u) for u in knots)})",
                      knots_latex(knots), knots))
    ws = curve_weights(construction, steps)
    system = system_of(construction, param)
    band = [(j - p, j) for j in system.spans]
    rows, rhs = system.rows, [b[d] for b in system.rhs]
    log = system.solve(d)
    axis = _AXES[d]
    steps.append(Step(f"system (5): R(H)·P = Q, R_r,c = w_c·N_c,{p}(h_r)/W(h_r), W(h_r) = Σ_t w_t·N_t,{p}(h_r); "
                      f"row r times W(h_r): A·Z = b with A_r,c = N_c,{p}(h_r), Z_c = w_c·P_c.{axis}, "
                      f"b_r = W(h_r)·Q_r.{axis}",
                      rf"\sum_c \frac{{w_c N_{{c,{p}}}(h_r)}}{{W(h_r)}} P_c = Q_r \iff \sum_c N_{{c,{p}}}(h_r)\,(w_c P_c) "
                      rf"= W(h_r)\, Q_r", None))
    for r in range(n + 1):
        if full or target is not None and abs(r - target) <= p + 1:
            lo, hi = band[r]
            lo = max(lo, 0)
            steps.append(Step(f"row {r}: h_{r} = {show(hs[r])}, N_{lo}..{hi},{p}(h_{r}) = {_row_text(rows[r], lo, hi)}, "
                              f"b_{r} = W(h_{r})·Q_{r}.{axis} = {show(rhs[r])}",
                              rf"\text{{row }}{r}:\ ({', '.join(show_latex(rows[r].get(c, 0)) for c in range(lo, hi + 1))})"
                              rf"\ \mid\ b_{{{r}}} = {show_latex(rhs[r])}", (tuple(rows[r].get(c, sympy.S.Zero) for c in range(lo, hi + 1)), rhs[r])))
    if not full:
        steps.append(Step(f"… the other {n + 1 - sum(1 for r in range(n + 1) if target is not None and abs(r - target) <= p + 1)} "
                          f"rows the same way", r"\dots", None))
    if not curve.is_exact:
        steps.append(Step("the parameters or knots are irrational: the elimination below runs in interval "
                          "arithmetic and every value is a certified decimal (each digit proven)",
                          r"\text{certified decimals}", None))
    eliminations = [entry[1:] for entry in log if entry[0] == "eliminate"]
    for r, k, factor, row, b_r in eliminations:
        if full or target is not None and abs(r - target) <= p:
            row = {c: v for c, v in row.items() if not (isinstance(v, sympy.Basic) and v == 0)}  # the band's zeros
            cols = sorted(row)
            shown = _row_text(row, cols[0], cols[-1]) if cols else "[]"
            span = f" (columns {cols[0]}..{cols[-1]})" if cols else ""
            steps.append(Step(
                f"eliminate A_{r},{k}: row {r} ← row {r} − ℓ·row {k}, ℓ = {show(factor)}; "
                f"row {r} = {shown}{span}, b_{r} = {show(b_r)}",
                rf"\ell = {show_latex(factor)},\quad b_{{{r}}} = {show_latex(b_r)}", (factor, b_r)))
    if not full:
        steps.append(Step(f"… {len(eliminations)} eliminations below the diagonal in all (band width {p})",
                          r"\dots", None))
    stop = 0 if target is None else target
    z = [None] * (n + 1)
    for _, r, known, diagonal, z_r in (entry for entry in log if entry[0] == "back"):
        z[r] = z_r
        if r >= stop and (full or target is None or r - target <= p + 1):
            terms = " − ".join([f"b_{r}"] + [f"({show(v)})·Z_{c}" for c, v in known])
            steps.append(Step(f"back substitution: Z_{r} = ({terms}) / {_divisor(diagonal)} = {show(z_r)}",
                              rf"Z_{{{r}}} = w_{{{r}}} P_{{{r}}} = {show_latex(z_r)}", z_r))
    return z, ws, hs, knots


def control_point(qid, construction):
    _, param, g = groups(qid)
    i, d = int(g["i"]), _AXES.index(g["c"])
    steps = []
    solve(construction, param, d, steps, target=i)
    value = tidy(construction.curve(param).control_points[i][d])  # the curve's own P_i
    steps.append(Step(f"P_{i}.{g['c']} = Z_{i} / w_{i} = {show(value)}",
                      rf"P_{{{i}}}.{g['c']} = \frac{{Z_{{{i}}}}}{{w_{{{i}}}}} = {show_latex(value)}", value))
    return steps, value


def coordinate(qid, construction):
    key, param, g = groups(qid)
    name = g["name"]
    d = _AXES.index(name[0])
    curve = construction.curve(param)
    p = curve.degree
    knots, spans = knot_spans(construction, qid, param, g)
    steps = []
    hs = curve_parameters(construction, param or construction.parametrization)
    steps.append(Step(f"parameters H ({param or construction.parametrization}, Def. 10–12; explain "
                      f"H[{param or construction.parametrization}][i]) = ({', '.join(show(h) for h in hs)})",
                      rf"H = {show_latex(hs)}", hs))
    steps.append(Step(f"knot vector U (Def. 7–9; explain U[i]) = ({', '.join(sympy.sstr(u) for u in knots)})",
                      knots_latex(knots), knots))
    curve_weights(construction, steps)
    z = tuple(number(point[d]) for point in curve.homogeneous_control_points)  # the curve's own w_c·P_c
    steps.append(Step(f"system (5) solved by banded elimination (explain P[i].{name[0]}): "
                      f"Z_c = w_c·P_c.{name[0]} = ({', '.join(show(v) for v in z)})",
                      rf"w_c P_c = {show_latex(z)}", z))
    steps.append(Step(f"eq. (4): {name} = Σ_t N_t,{p}(u)·w_t·P_t.{name[0]} / Σ_t N_t,{p}(u)·w_t on each span",
                      rf"{name} = \frac{{\sum_t N_{{t,{p}}}(u)\, w_t P_t}}{{\sum_t N_{{t,{p}}}(u)\, w_t}}", None))
    coordinates = curve.coordinates()
    pieces = []
    for j, s, closed in spans:
        table = span_triangle(knots, j, p)
        where = PieceValue((knots[j], knots[j + 1]), closed, sympy.S.Zero, index=j).span_text()
        for t in range(j - p, j + 1):
            poly = table.get((t, p), sympy.S.Zero)
            steps.append(Step(f"N_{t},{p} = {poly_text(poly)} on {where} (explain N[{t},{p}]@{s})",
                              rf"N_{{{t},{p}}}(u) {relation(poly)} {poly_latex(poly)}", poly))
        numerator = polynomial_of(coordinates[s].numerators[d])  # the curve's own (20)–(21)
        denominator = polynomial_of(coordinates[s].denominator)
        steps.append(Step(f"numerator Σ_t N_t,{p}·w_t·P_t.{name[0]} = {poly_text(numerator)} on {where}",
                          rf"\sum_t N_{{t,{p}}}(u) w_t P_t {relation(numerator)} {poly_latex(numerator)}", numerator))
        steps.append(Step(f"denominator Σ_t N_t,{p}·w_t = {poly_text(denominator)} on {where}",
                          rf"\sum_t N_{{t,{p}}}(u) w_t {relation(denominator)} {poly_latex(denominator)}", denominator))
        piece = PieceValue((knots[j], knots[j + 1]), closed, numerator, denominator, j)
        pieces.append(piece)
        steps.append(Step(f"{name} = {piece.text()} on {where}",
                          rf"{name} {relation(piece)} {piece.latex()},\quad u \in {piece.span_latex()}", piece))
    if "k" in g:
        return coefficient_step(steps, pieces, {"e": g["k"], "part": g.get("part", "num")}, name)
    return steps, tuple(pieces)
