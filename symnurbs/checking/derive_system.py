"""Derivations of the control points by elimination in system (5) and of the
coordinate functions x(u), y(u) by (4), for :func:`symnurbs.checking.explain.explain`.

System (5), R(H)·P = Q with R_{r,c} = w_c N_{c,p}(h_r) / W(h_r), W(h) = Σ_t w_t N_{t,p}(h),
is multiplied row by row by W(h_r): N·Z = b with the B-spline matrix N = [N_{c,p}(h_r)],
the homogeneous unknowns Z_c = w_c P_c and b_r = W(h_r)·Q_r.  It is solved by banded
Gaussian elimination without pivoting (N is totally positive), then P_c = Z_c / w_c.
"""

from __future__ import annotations

import sympy

from ..construction.basis import U
from .derive_basis import _clean, coefficient_step, curve_weights, is_zero, knot_spans, span_of, span_triangle
from .derive_data import groups, parameters_of, points_of
from .explain import PieceValue, Step, poly_latex, poly_text, show, show_latex
from .quantities import _AXES, Construction

__all__ = ["solve", "control_point", "coordinate", "MAX_FULL"]

#: Systems up to this many points are eliminated step by step in full; larger ones
#: show the steps near the asked row and summarise the rest.
MAX_FULL = 12


def _row_text(row: dict, lo: int, hi: int) -> str:
    return "[" + ", ".join(show(row.get(c, 0)) for c in range(lo, hi + 1)) + "]"


def solve(construction: Construction, param: str | None, d: int, steps: list, target: int | None = None):
    """The homogeneous control points Z_c = w_c·P_c (coordinate ``d``) and the
    weights, with the elimination's steps appended to ``steps``."""
    name = param or construction.parametrization
    curve = construction.curve(param)
    p = curve.degree
    knots = tuple(sympy.sympify(u) for u in curve.knots)
    qs = points_of(construction)
    n = len(qs) - 1
    full = n + 1 <= MAX_FULL
    hs = parameters_of(construction, name, [])
    steps.append(Step(f"parameters H ({name}, Def. 10–12; explain H[{name}][i]) = ({', '.join(show(h) for h in hs)})",
                      rf"H = {show_latex(hs)}", hs))
    steps.append(Step(f"knot vector U (Def. 7–9; explain U[i]) = ({', '.join(sympy.sstr(u) for u in knots)})",
                      rf"U = \left({', '.join(sympy.latex(u) for u in knots)}\right)", knots))
    ws = curve_weights(construction, steps)
    rows, rhs, band = [], [], []
    for r, h in enumerate(hs):
        j, _, _ = span_of(knots, h)
        table = span_triangle(knots, j, p)
        row = {}
        for t in range(j - p, j + 1):
            poly = table.get((t, p), sympy.S.Zero)
            v = _clean(poly.subs(U, h)) if poly != 0 else sympy.S.Zero
            if v != 0:
                row[t] = v
        total = _clean(sum((ws[t] * v for t, v in row.items()), sympy.S.Zero))
        rows.append(row)
        rhs.append(_clean(total * qs[r][d]))
        band.append((j - p, j))
    axis = _AXES[d]
    steps.append(Step(f"system (5): R(H)·P = Q, R_r,c = w_c·N_c,{p}(h_r)/W(h_r), W(h_r) = Σ_t w_t·N_t,{p}(h_r); "
                      f"row r times W(h_r): N·Z = b with N_r,c = N_c,{p}(h_r), Z_c = w_c·P_c.{axis}, "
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
    # forward elimination, banded, no pivoting
    a = [dict(row) for row in rows]
    b = list(rhs)
    eliminated = 0
    for k in range(n + 1):
        for r in range(k + 1, min(k + p, n) + 1):
            if k not in a[r] or is_zero(a[r][k]):
                a[r].pop(k, None)
                continue
            factor = _clean(a[r][k] / a[k][k])
            for c, v in a[k].items():
                if c == k:
                    continue
                a[r][c] = _clean(a[r].get(c, 0) - factor * v)
            a[r].pop(k)
            b[r] = _clean(b[r] - factor * b[k])
            eliminated += 1
            if full or target is not None and abs(r - target) <= p:
                cols = sorted(a[r])
                steps.append(Step(
                    f"eliminate N_{r},{k}: row {r} ← row {r} − ℓ·row {k}, ℓ = {show(rows[r][k] if False else factor)}; "
                    f"row {r} = {_row_text(a[r], cols[0], cols[-1])} (columns {cols[0]}..{cols[-1]}), b_{r} = {show(b[r])}",
                    rf"\ell = {show_latex(factor)},\quad b_{{{r}}} = {show_latex(b[r])}", (factor, b[r])))
    if not full:
        steps.append(Step(f"… {eliminated} eliminations below the diagonal in all (band width {p})", r"\dots", None))
    # back substitution
    z = [sympy.S.Zero] * (n + 1)
    stop = 0 if target is None else target
    for r in range(n, -1, -1):
        known = [(c, v) for c, v in a[r].items() if c > r]
        z[r] = _clean((b[r] - sum((v * z[c] for c, v in known), sympy.S.Zero)) / a[r][r])
        if r >= stop and (full or target is None or r - target <= p + 1):
            terms = " − ".join([f"b_{r}"] + [f"({show(v)})·Z_{c}" for c, v in known])
            steps.append(Step(f"back substitution: Z_{r} = ({terms}) / {show(a[r][r])} = {show(z[r])}",
                              rf"Z_{{{r}}} = w_{{{r}}} P_{{{r}}} = {show_latex(z[r])}", z[r]))
    return z, ws, hs, knots


def control_point(qid, construction):
    _, param, g = groups(qid)
    i, d = int(g["i"]), _AXES.index(g["c"])
    steps = []
    z, ws, _, _ = solve(construction, param, d, steps, target=i)
    value = _clean(z[i] / ws[i])
    steps.append(Step(f"P_{i}.{g['c']} = Z_{i} / w_{i} = {show(z[i])} / {show(ws[i])} = {show(value)}",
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
    inner: list = []
    z, ws, _, _ = solve(construction, param, d, inner)
    steps += inner[:3]
    steps.append(Step(f"system (5) solved by banded elimination (explain P[i].{name[0]}): "
                      f"Z_c = w_c·P_c.{name[0]} = ({', '.join(show(v) for v in z)})",
                      rf"w_c P_c = {show_latex(tuple(z))}", tuple(z)))
    steps.append(Step(f"eq. (4): {name} = Σ_t N_t,{p}(u)·w_t·P_t.{name[0]} / Σ_t N_t,{p}(u)·w_t on each span",
                      rf"{name} = \frac{{\sum_t N_{{t,{p}}}(u)\, w_t P_t}}{{\sum_t N_{{t,{p}}}(u)\, w_t}}", None))
    pieces = []
    for j, s, closed in spans:
        table = span_triangle(knots, j, p)
        where = PieceValue((knots[j], knots[j + 1]), closed, sympy.S.Zero).span_text()
        for t in range(j - p, j + 1):
            poly = table.get((t, p), sympy.S.Zero)
            steps.append(Step(f"N_{t},{p} = {poly_text(poly)} on {where} (explain N[{t},{p}]@{s})",
                              rf"N_{{{t},{p}}}(u) = {poly_latex(poly)}", poly))
        numerator = _clean(sum((table.get((t, p), 0) * z[t] for t in range(j - p, j + 1)), sympy.S.Zero))
        denominator = _clean(sum((table.get((t, p), 0) * ws[t] for t in range(j - p, j + 1)), sympy.S.Zero))
        steps.append(Step(f"numerator Σ_t N_t,{p}·w_t·P_t.{name[0]} = {poly_text(numerator)} on {where}",
                          rf"\sum_t N_{{t,{p}}}(u) w_t P_t = {poly_latex(numerator)}", numerator))
        steps.append(Step(f"denominator Σ_t N_t,{p}·w_t = {poly_text(denominator)} on {where}",
                          rf"\sum_t N_{{t,{p}}}(u) w_t = {poly_latex(denominator)}", denominator))
        piece = PieceValue((knots[j], knots[j + 1]), closed, numerator, denominator)
        pieces.append(piece)
        steps.append(Step(f"{name} = {piece.text()} on {where}",
                          rf"{name} = {piece.latex()},\quad u \in {piece.span_latex()}", piece))
    if "k" in g:
        return coefficient_step(steps, pieces, {"e": g["k"], "part": g.get("part", "num")}, name)
    return steps, tuple(pieces)
