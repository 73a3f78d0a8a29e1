"""Derivations of the control points by elimination in system (5) and of the
coordinate functions x(u), y(u) by (4), for :func:`symnurbs.checking.explain.explain`.

System (5), R(H)·P = Q with R_{r,c} = w_c N_{c,p}(h_r) / W(h_r), W(h) = Σ_t w_t N_{t,p}(h),
is multiplied row by row by W(h_r): A·Z = b with the B-spline matrix A = [N_{c,p}(h_r)]
(named A so that an entry A_{r,c} is never read as the basis function N_{r,c}),
the homogeneous unknowns Z_c = w_c P_c and b_r = W(h_r)·Q_r.  It is solved by banded
Gaussian elimination without pivoting (A is totally positive), then P_c = Z_c / w_c.
"""

from __future__ import annotations

from functools import lru_cache

import sympy

from ..construction.basis import u as U
from ..kernel.interval import Interval
from ..kernel.order import compare
from ..kernel.real import Real, enclose_expr
from .derive_basis import (_clean, coefficient_step, combination, curve_weights, is_zero, knot_spans, knots_latex, span_of,
                           span_triangle)
from .derive_data import groups, parameters_of, points_of
from .verdicts import as_real
from .explain import PieceValue, Step, poly_latex, poly_text, relation, show, show_latex, u_terms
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
                      knots_latex(knots), knots))
    ws = curve_weights(construction, steps)
    exact = all(sympy.sympify(h).is_Rational for h in hs) and all(k.is_Rational for k in knots)
    spans = [span_of(knots, h)[0] for h in hs]
    band = [(j - p, j) for j in spans]
    if exact:
        polys = []
        for j in spans:
            table = span_triangle(knots, j, p)
            polys.append({t: table[(t, p)] for t in range(j - p, j + 1) if table.get((t, p), 0) != 0})
        rows, rhs = [], []
        for r, h in enumerate(hs):
            row = {t: v for t, poly in polys[r].items() if (v := _clean(poly.subs(U, h))) != 0}
            total = _clean(sum((ws[t] * v for t, v in row.items()), sympy.S.Zero))
            rows.append(row)
            rhs.append(_clean(total * qs[r][d]))
        result = _eliminate(rows, rhs, n, p, _EXACT)
    else:
        result, rows, rhs = _certified_run(knots, spans, hs, ws, [q[d] for q in qs], n, p)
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
    if not exact:
        steps.append(Step("the parameters or knots are irrational: the elimination below runs in interval "
                          "arithmetic and every value is a certified decimal (each digit proven)",
                          r"\text{certified decimals}", None))
    for idx, (r, k, factor, row, b_r) in enumerate(result["elim"]):
        if full or target is not None and abs(r - target) <= p:
            cols = sorted(row)
            shown = _row_text(row, cols[0], cols[-1]) if cols else "[]"
            span = f" (columns {cols[0]}..{cols[-1]})" if cols else ""
            steps.append(Step(
                f"eliminate A_{r},{k}: row {r} ← row {r} − ℓ·row {k}, ℓ = {show(factor)}; "
                f"row {r} = {shown}{span}, b_{r} = {show(b_r)}",
                rf"\ell = {show_latex(factor)},\quad b_{{{r}}} = {show_latex(b_r)}", (factor, b_r)))
    if not full:
        steps.append(Step(f"… {len(result['elim'])} eliminations below the diagonal in all (band width {p})",
                          r"\dots", None))
    stop = 0 if target is None else target
    for r, known, diagonal, z_r in result["back"]:
        if r >= stop and (full or target is None or r - target <= p + 1):
            terms = " − ".join([f"b_{r}"] + [f"({show(v)})·Z_{c}" for c, v in known])
            steps.append(Step(f"back substitution: Z_{r} = ({terms}) / {_divisor(diagonal)} = {show(z_r)}",
                              rf"Z_{{{r}}} = w_{{{r}}} P_{{{r}}} = {show_latex(z_r)}", z_r))
    z = result["z"]
    return z, ws, hs, knots


class _Ops:
    def __init__(self, clean, zero):
        self.clean, self.zero = clean, zero


_EXACT = _Ops(_clean, lambda: sympy.S.Zero)


def _eliminate(rows, rhs, n: int, p: int, ops) -> dict:
    """Banded Gaussian elimination without pivoting of N·Z = b (rows as dicts
    column -> entry), in any number domain; the log of every operation."""
    a = [dict(row) for row in rows]
    b = list(rhs)
    elim = []
    for k in range(n + 1):
        for r in range(k + 1, min(k + p, n) + 1):
            if k not in a[r]:
                continue
            factor = ops.clean(a[r][k] / a[k][k])
            for c, v in a[k].items():
                if c != k:
                    a[r][c] = ops.clean(a[r].get(c, ops.zero()) - factor * v)
            a[r].pop(k)
            b[r] = ops.clean(b[r] - factor * b[k])
            elim.append((r, k, factor, dict(a[r]), b[r]))
    z = [ops.zero()] * (n + 1)
    back = []
    for r in range(n, -1, -1):
        known = [(c, v) for c, v in sorted(a[r].items()) if c > r]
        total = b[r]
        for c, v in known:
            total = total - v * z[c]
        z[r] = ops.clean(total / a[r][r])
        back.append((r, known, a[r][r], z[r]))
    return {"elim": elim, "back": back, "z": z}


def enclosure(expr, prec: int, memo: dict) -> Interval:
    """:func:`~symnurbs.kernel.real.enclose_expr` of ``expr``, each distinct
    subexpression enclosed once per ``memo`` (the coefficients of N_{t,p} on
    irrational knots repeat their knots' radicals many times over)."""
    hit = memo.get(expr)
    if hit is not None:
        return hit
    if expr.is_Add:
        value = Interval.enclose(0, prec)
        for term in expr.args:
            value = value + enclosure(term, prec, memo)
    elif expr.is_Mul:
        value = Interval.enclose(1, prec)
        for factor in expr.args:
            value = value * enclosure(factor, prec, memo)
    elif expr.is_Pow and expr.exp.is_Rational and expr.exp.q & (expr.exp.q - 1) == 0:  # a root of index 2^k
        value = enclosure(expr.base, prec, memo)
        q = int(expr.exp.q)
        while q > 1:
            value = value.sqrt()
            q //= 2
        value = value ** int(expr.exp.p)
    else:
        value = enclose_expr(expr, prec)
    memo[expr] = value
    return value


def _certified_run(knots, spans, hs, ws, coordinates, n: int, p: int):
    """The system and its elimination on enclosures (one interval run per
    precision, shared by all values), its values certified :class:`Real`\\ s.

    N_{t,p}(h_r) is evaluated at the point by the recursion (2) with every
    difference h_r - u_t that encloses 0 decided exactly (:func:`~symnurbs.kernel.order.compare`),
    so that an entry which is zero (N_{t,p}(1) = 0 for t < n) is exactly 0, not a
    decimal that cannot be told from 0."""
    ops = _Ops(lambda x: x, None)
    decided: dict = {}

    def vanishes(a, b, interval) -> bool:
        """Whether a - b = 0 (decided once, exactly, where ``interval`` encloses 0)."""
        if not interval.contains_zero():
            return False
        if (a, b) not in decided:
            decided[(a, b)] = compare(a, b) == 0
        return decided[(a, b)]

    def difference(a, b, prec, memo):
        """The enclosure of a - b, or ``None`` when it is exactly 0."""
        value = enclosure(a, prec, memo) - enclosure(b, prec, memo)
        return None if value.is_point_zero() or vanishes(a, b, value) else value

    def row_at(j: int, h, prec: int, memo: dict) -> dict:
        """{t: N_{t,p}(h)} for the t whose value is not exactly 0 (h in the span j)."""
        values = {j: Interval.enclose(1, prec)}
        for level in range(1, p + 1):
            new = {}
            for t in range(j - level, j + 1):
                total = None
                for lower, a, b, lo, hi in ((values.get(t), h, knots[t], t, t + level),
                                            (values.get(t + 1), knots[t + level + 1], h, t + 1, t + level + 1)):
                    if lower is None:
                        continue
                    width_ = difference(knots[hi], knots[lo], prec, memo)
                    factor = difference(a, b, prec, memo) if width_ is not None else None
                    if factor is None:  # 0/0 := 0, or the factor vanishes at h
                        continue
                    term = factor / width_ * lower
                    total = term if total is None else total + term
                if total is not None:
                    new[t] = total
            values = new
        return values

    @lru_cache(maxsize=16)
    def run(prec: int) -> dict:
        ops.zero = lambda: Interval.enclose(0, prec)
        memo: dict = {}
        w_iv = [enclosure(sympy.sympify(w), prec, memo) for w in ws]
        rows, rhs = [], []
        for r, h in enumerate(hs):
            row = row_at(spans[r], sympy.sympify(h), prec, memo)
            total = Interval.enclose(0, prec)
            for t, v in row.items():
                total = total + w_iv[t] * v
            rows.append(row)
            rhs.append(total * enclosure(sympy.sympify(coordinates[r]), prec, memo))
        return {"rows": rows, "rhs": rhs, **_eliminate(rows, rhs, n, p, ops)}

    def real(path):
        return Real.certified(lambda prec: path(run(prec)))

    shape = run(128)
    rows = [{c: real(lambda x, r=r, c=c: x["rows"][r][c]) for c in row} for r, row in enumerate(shape["rows"])]
    rhs = [real(lambda x, r=r: x["rhs"][r]) for r in range(n + 1)]
    elim = [(r, k, real(lambda x, j=j: x["elim"][j][2]),
             {c: real(lambda x, j=j, c=c: x["elim"][j][3][c]) for c in row},
             real(lambda x, j=j: x["elim"][j][4]))
            for j, (r, k, _, row, _) in enumerate(shape["elim"])]
    back = [(r, [(c, real(lambda x, j=j, i=i: x["back"][j][1][i][1])) for i, (c, _) in enumerate(known)],
             real(lambda x, j=j: x["back"][j][2]), real(lambda x, j=j: x["back"][j][3]))
            for j, (r, known, _, _) in enumerate(shape["back"])]
    z = [None] * (n + 1)
    for r, _, _, z_r in back:
        z[r] = z_r
    return {"elim": elim, "back": back, "z": z}, rows, rhs


def control_point(qid, construction):
    _, param, g = groups(qid)
    i, d = int(g["i"]), _AXES.index(g["c"])
    steps = []
    z, ws, _, _ = solve(construction, param, d, steps, target=i)
    value = _clean(z[i] / ws[i]) if not isinstance(z[i], Real) else z[i] / as_real(ws[i])
    steps.append(Step(f"P_{i}.{g['c']} = Z_{i} / w_{i} = {show(value)}",
                      rf"P_{{{i}}}.{g['c']} = \frac{{Z_{{{i}}}}}{{w_{{{i}}}}} = {show_latex(value)}", value))
    return steps, value


def _real_polynomial(table, z, j: int, p: int) -> tuple:
    """Ascending coefficients of Σ_t N_{t,p}·z_t with certified z_t."""
    coefficients = [Real.rational(0)] * (p + 1)
    for t in range(j - p, j + 1):
        poly = table.get((t, p), sympy.S.Zero)
        if poly == 0:
            continue
        for k, c in u_terms(poly).items():
            coefficients[k] = coefficients[k] + as_real(c, decide_zero=False) * z[t]
    return tuple(coefficients)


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
        where = PieceValue((knots[j], knots[j + 1]), closed, sympy.S.Zero, index=j).span_text()
        for t in range(j - p, j + 1):
            poly = table.get((t, p), sympy.S.Zero)
            steps.append(Step(f"N_{t},{p} = {poly_text(poly)} on {where} (explain N[{t},{p}]@{s})",
                              rf"N_{{{t},{p}}}(u) {relation(poly)} {poly_latex(poly)}", poly))
        if isinstance(z[0], Real):
            numerator = _real_polynomial(table, z, j, p)
        else:
            numerator = combination((z[t], table.get((t, p), 0)) for t in range(j - p, j + 1))
        denominator = combination((ws[t], table.get((t, p), 0)) for t in range(j - p, j + 1))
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
