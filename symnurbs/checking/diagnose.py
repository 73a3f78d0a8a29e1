"""Diagnosis of a wrong formula for N_{i,k} or R_{i,p} on a span: which typical
mistake reproduces the claim exactly (issue 13, item 2).

Tried, each alone: a wrong sign; the piece of a neighbouring span (a shifted span) or
of a neighbouring basis function (a swapped index); in the recursion (2), one term
divided by a wrong knot difference; a 0/0 term taken as 1 instead of 0; in (3), the
weight w_i forgotten in the numerator, the weights forgotten in the denominator, or
both.  :func:`diagnose` returns the sentences naming the mistakes that reproduce the
claim exactly (empty when none does).  :func:`diagnoses` is what ``check`` asks:
these for a function, :func:`~symnurbs.checking.diagnose_slips.diagnose_number` (the
slips in the sums of H, U and T) for a number.
"""

from __future__ import annotations

import sympy

from ..construction.basis import u as U, nonempty_spans
from ..kernel.notation import tidy
from .derive_basis import span_triangle
from .derive_data import groups
from .quantities import Construction

__all__ = ["diagnose", "diagnoses", "recursion_variants"]


def _same(claim: sympy.Expr, candidate: sympy.Expr) -> bool:
    if candidate is None:
        return False
    num, den = sympy.fraction(sympy.together(claim - candidate))
    return sympy.expand(num) == 0


def _span(knots, j) -> str:
    last = j == nonempty_spans(knots)[-1]
    return f"⟨{sympy.sstr(knots[j])}, {sympy.sstr(knots[j + 1])}{'⟩' if last else ')'}"


def _triangle(knots, j: int, k: int, change=None) -> dict:
    """N_{t,l} on span j by (2), with ``change(t, l, side, d)`` -> a replacement
    factor denominator, the string "one" (the term is 1), or None (as it is)."""
    table = {(j, 0): sympy.S.One}
    for level in range(1, k + 1):
        for t in range(j - level, j + 1):
            value = sympy.S.Zero
            for side, (lo, hi, lower) in enumerate(((t, t + level, (t, level - 1)),
                                                    (t + 1, t + level + 1, (t + 1, level - 1)))):
                d = knots[hi] - knots[lo]
                new = change(t, level, side, d) if change else None
                if new == "one":
                    value += 1
                    continue
                if new is not None:
                    d = new
                if d == 0:
                    continue
                top = (U - knots[t]) if side == 0 else (knots[t + level + 1] - U)
                value += top / d * table.get(lower, sympy.S.Zero)
            table[(t, level)] = sympy.expand(value)
    return table


def recursion_variants(knots, i: int, k: int, j: int):
    """(description, N_{i,k} on span j) with one planted mistake in the recursion."""
    knots = tuple(sympy.sympify(x) for x in knots)
    needed = [(t, l) for l in range(1, k + 1) for t in range(max(j - l, i), min(j, i + k - l) + 1)]
    for t, l in needed:
        for side in (0, 1):
            lo, hi = (t, t + l) if side == 0 else (t + 1, t + l + 1)
            right = knots[hi] - knots[lo]
            term = f"(u - u_{t})/(u_{hi} - u_{lo})" if side == 0 else f"(u_{hi} - u)/(u_{hi} - u_{lo})"
            if right == 0:
                yield (f"in N_{t},{l} the 0/0 term {term} was taken as 1 instead of 0 (0/0 := 0)",
                       _triangle(knots, j, k, lambda a, b, c, d, t=t, l=l, side=side:
                                 "one" if (a, b, c) == (t, l, side) else None).get((i, k), sympy.S.Zero))
                continue
            nearest: dict = {}  # each wrong value once, named by the knot pair nearest the right one
            for x in range(max(t - 1, 0), min(t + l + 2, len(knots) - 1) + 1):
                for y in range(max(t - 1, 0), x):
                    wrong = knots[x] - knots[y]
                    if (x, y) == (hi, lo) or wrong == 0 or wrong == right:
                        continue
                    distance = abs(x - hi) + abs(y - lo)
                    if wrong not in nearest or distance < nearest[wrong][0]:
                        nearest[wrong] = (distance, x, y)
            for wrong, (_, x, y) in nearest.items():
                value = _triangle(knots, j, k, lambda a, b, c, d, t=t, l=l, side=side, w=wrong:
                                  w if (a, b, c) == (t, l, side) else None).get((i, k), sympy.S.Zero)
                yield (f"in N_{t},{l} the term {term} was divided by u_{x} - u_{y} = {sympy.sstr(wrong)} "
                       f"instead of u_{hi} - u_{lo} = {sympy.sstr(right)}", value)


def diagnose(qid: str, claim: sympy.Expr, construction: Construction | None = None) -> tuple[str, ...]:
    """The typical mistakes that reproduce ``claim`` (a SymPy expression in u) for the
    function id ``qid`` (``N[i,k]@span`` or ``R[i,p]@span`` on one span)."""
    construction = construction or Construction.thesis()
    key, param, g = groups(qid)
    if key not in ("N", "R"):
        return ()
    curve = construction.curve(param)
    knots = tuple(sympy.sympify(x) for x in curve.knots)
    if not all(x.is_Rational for x in knots):
        return ()  # irrational knots: exact claims are out of reach by hand anyway
    nonempty = nonempty_spans(knots)
    from .quantities import _spans

    spans = _spans(curve, g, qid)
    if len(spans) != 1:
        return ()
    s = spans[0]
    j = nonempty[s]
    i, k = int(g["i"]), int(g.get("k") or g.get("p"))
    notes = []
    table = span_triangle(knots, j, k)
    exact_n = table.get((i, k), sympy.S.Zero)
    if key == "N":
        exact = exact_n
    else:
        ws = [sympy.sympify(w) for w in curve.weights]
        ns = {t: table.get((t, k), sympy.S.Zero) for t in range(j - k, j + 1)}
        denominator = sum((ws[t] * n for t, n in ns.items()), sympy.S.Zero)
        exact = ws[i] * exact_n / denominator
        if _same(claim, exact_n / denominator):
            notes.append(f"the weight w_{i} is missing in the numerator of (3)")
        if _same(claim, ws[i] * exact_n / sum(ns.values(), sympy.S.Zero)):
            notes.append("the weights are missing in the denominator of (3) (Σ N_j instead of Σ w_j N_j)")
        if _same(claim, exact_n) and not _same(exact_n, exact):
            notes.append(f"both weights are missing: the claim is N_{i},{k}, not R_{i},{k}")
    if exact != 0 and _same(claim, -exact):
        notes.append("the sign is wrong")
    for other_s, other_j in enumerate(nonempty):
        if other_s != s and abs(other_s - s) <= 2:
            other = span_triangle(knots, other_j, k).get((i, k), sympy.S.Zero)
            if key == "N" and other != 0 and _same(claim, other):
                notes.append(f"the span is shifted: the claim is N_{i},{k} on {_span(knots, other_j)} (@{other_s}), "
                             f"not on {_span(knots, j)} (@{s})")
    if key == "N":
        for other_i in (i - 1, i + 1):
            other = table.get((other_i, k), sympy.S.Zero)
            if other != 0 and _same(claim, other):
                notes.append(f"the index is swapped: the claim is N_{other_i},{k} on this span, not N_{i},{k}")
        if not notes:
            for description, value in recursion_variants(knots, i, k, j):
                if _same(claim, value):
                    notes.append(description)
    return tuple(dict.fromkeys(tidy(note) for note in notes))  # the notation: N_{4,2}


def diagnoses(q, formula, decimals: int | None, construction: Construction) -> tuple[str, ...]:
    """The typical mistakes that reproduce the wrong claim ``formula`` (parsed) for the
    quantity ``q``: of a basis function on a span (an exact formula), or of a
    parameter, knot or centroid (:mod:`~symnurbs.checking.diagnose_slips`)."""
    from .claims import printed_numbers, single_number
    from .diagnose_slips import diagnose_number

    if q.kind == "function":
        return () if printed_numbers(formula, decimals) else diagnose(q.id, formula.expr, construction)
    if q.kind != "number":
        return ()
    single = single_number(formula)
    if single is not None:
        number, own = single
        return diagnose_number(q.id, construction, printed=(number, max(own, decimals or 0)))
    return diagnose_number(q.id, construction, claim=formula.expr)
