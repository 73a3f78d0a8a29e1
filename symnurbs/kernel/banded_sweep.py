"""Exact solution of banded integer systems with small entries by a sweep
(shooting), in which no large number is multiplied by, or divided by, another.

The exact solution of the collocation system (5) has Θ(n)-bit entries, while the
matrix entries are small (the rows scaled to integers have tens of bits).
Elimination -- rational or fraction-free (Bareiss, :mod:`.fraction_free`) --
multiplies and divides Θ(n)-bit intermediates by one another, Θ(n) times, and
CPython's integer division is quadratic: Θ(n³) in all.  A sweep does Θ(n)
products of a Θ(n)-bit number by a small one, each linear in the size:

1. *Shooting.*  Row by row, the row's last not yet determined column is
   expressed by the row's equation through the columns before it (its
   coefficient is a small pivot), so every unknown is an affine function of a
   few free parameters (the other new columns of a row that brings several, as
   the first row after a clamped end does: p − 1 of them for degree p); a row
   that brings no new column is a linear condition on the parameters.  Each
   unknown is kept as an integer vector over the product G of the pivots so far;
   a step multiplies vectors by small numbers only.
2. *The parameters* solve the small system of those conditions (fraction-free,
   with pivoting), and are brought over the least common denominator d of
   their values (one gcd over all of them).
3. *The sweep.*  Y = d·X is then run through the same recurrence on the values
   themselves,

       Y_c* = (d·b_r − Σ_c a_rc · Y_c) / a_rc*,

   dividing by the small pivot; where that division is not exact, d is raised
   by the least factor h that makes it so (h = |a*| / gcd(a*, numerators)) and
   the columns still in reach are multiplied by h (those left behind once, at
   the end).  So d ends as the least common denominator of the whole solution,
   and every step is linear in the size of the numbers.

The result is (d, Y) with X = Y / d and gcd(d, every entry of Y) = 1, for the
banded shapes of the collocation system (rows sorted by first column, each
row's last column non-decreasing); unlike Bareiss's elimination without pivoting
(tests/bareiss.py, the tests' check of this sweep) it needs only det A != 0.
"""

from __future__ import annotations

import math
from typing import Sequence

from ..errors import SingularSystemError

__all__ = ["solve_banded_sweep"]


def _check_shape(rows: Sequence[tuple[int, Sequence[int]]]) -> None:
    last = -1
    for r, (lo, values) in enumerate(rows):
        end = lo + len(values) - 1
        if not (0 <= lo and end < len(rows) and end >= last and (r == 0 or lo >= rows[r - 1][0])):
            raise ValueError(f"row {r} (first column {lo}, last {end}) breaks the band's shape")
        last = end


def _plan(rows) -> tuple[list, int]:
    """Per row ("define", c*, a*, params, others) or ("condition", terms), with
    terms [(column, coefficient)] of its nonzero entries; and the number of
    parameters."""
    size = len(rows)
    known = [False] * size
    plan, count = [], 0
    for r, (lo, values) in enumerate(rows):
        terms = [(lo + k, v) for k, v in enumerate(values) if v]
        if not terms:
            raise SingularSystemError(f"row {r} of the matrix is zero")
        new = [c for c, _ in terms if not known[c]]
        if not new:
            plan.append(("condition", terms))
            continue
        star, params = new[-1], new[:-1]
        for c in new:
            known[c] = True
        params_at = []
        for c in params:
            params_at.append((c, count))
            count += 1
        a_star = next(v for c, v in terms if c == star)
        plan.append(("define", star, a_star, params_at, [(c, v) for c, v in terms if c != star]))
    missing = [c for c in range(size) if not known[c]]
    if missing:
        raise SingularSystemError(f"column {missing[0]} of the matrix is zero")
    return plan, count


def _dense_solve(a: list[list[int]], b: list[list[int]]) -> tuple[int, list[list[int]]]:
    """(δ, Y) with A·(Y / δ) = B and δ = ±det A, for a small dense integer A
    (Bareiss with row exchanges; δ is the determinant of A with its rows
    exchanged).  Raises SingularSystemError when det A = 0."""
    size = len(a)
    if size == 0:
        return 1, []
    a = [row[:] for row in a]
    b = [row[:] for row in b]
    previous = 1
    for k in range(size):
        pivot_row = next((i for i in range(k, size) if a[i][k]), None)
        if pivot_row is None:
            raise SingularSystemError("the matrix is singular (its determinant is zero)")
        if pivot_row != k:
            a[k], a[pivot_row] = a[pivot_row], a[k]
            b[k], b[pivot_row] = b[pivot_row], b[k]
        pivot = a[k][k]
        for i in range(k + 1, size):
            f = a[i][k]
            a[i] = [(pivot * x - f * y) // previous for x, y in zip(a[i], a[k])]
            b[i] = [(pivot * x - f * y) // previous for x, y in zip(b[i], b[k])]
        previous = pivot
    det = a[size - 1][size - 1]  # of the permuted matrix
    y: list[list[int]] = [None] * size  # type: ignore[list-item]
    for k in range(size - 1, -1, -1):
        acc = [det * x for x in b[k]]
        for j in range(k + 1, size):
            if a[k][j]:
                acc = [s - a[k][j] * t for s, t in zip(acc, y[j])]
        y[k] = [s // a[k][k] for s in acc]
    return det, y


def solve_banded_sweep(
    rows: Sequence[tuple[int, Sequence[int]]], rhs: Sequence[Sequence[int]]
) -> tuple[int, list[list[int]]]:
    """Solve A·X = B for an integer banded A (row by row as (first column,
    values): first columns and last columns non-decreasing) and integer B.
    Returns (d, Y) with X = Y / d, d > 0 the least common denominator of the
    entries of X (so gcd(d, every entry of Y) = 1).  Raises
    :class:`SingularSystemError` when det A = 0."""
    _check_shape(rows)
    plan, count = _plan(rows)
    size = len(rows)
    width = len(rhs[0]) if size else 0
    length = count + width  # a vector: parameter part, then right-hand-side part

    # 1. shooting: v_c = G_c · x_c as a vector over (parameters, columns of B)
    pivots: list[int] = []  # a* of each defining row, in order
    vectors: dict[int, tuple[list[int], int]] = {}  # column -> (vector, number of pivots before its G)
    g = 1  # the product of the pivots so far
    conditions = []  # the rows of [C | E], each over the G of its time

    def ratio(level: int) -> int:  # G / G_c for a column whose G_c is the product of pivots[:level]
        q = 1
        for a in pivots[level:]:
            q *= a
        return q

    def combination(terms, b_row) -> list[int]:
        acc = [0] * count + [-x * g for x in b_row] if g != 1 else [0] * count + [-x for x in b_row]
        for c, a in terms:
            v, level = vectors[c]
            f = a * ratio(level) if level < len(pivots) else a
            acc = [s + f * t for s, t in zip(acc, v)]
        return acc

    for r, (step, (lo, _)) in enumerate(zip(plan, rows)):
        for c in [c for c in vectors if c < lo]:
            del vectors[c]  # no later row reaches back to it
        if step[0] == "condition":
            acc = combination(step[1], rhs[r])
            conditions.append(acc)
            continue
        _, star, a_star, params, others = step
        for c, t in params:
            unit = [0] * length
            unit[t] = g
            vectors[c] = (unit, len(pivots))
        acc = combination(others, rhs[r])
        vectors[star] = ([-s for s in acc], len(pivots) + 1)  # v* = G·b − Σ a·(G/G_c)·v_c
        pivots.append(a_star)
        g *= a_star

    # 2. the parameters: C·z = −E, over the least common denominator of their values
    c_matrix = [row[:count] for row in conditions]
    e_matrix = [[-x for x in row[count:]] for row in conditions]
    det_c, z = _dense_solve(c_matrix, e_matrix)
    content = math.gcd(det_c, *(v for row in z for v in row))
    sign = 1 if det_c > 0 else -1
    z = [[sign * (v // content) for v in row] for row in z]
    d = abs(det_c) // content

    # 3. the sweep on Y = d · X, d raised to the least common denominator as it goes
    y: list[list[int]] = [None] * size  # type: ignore[list-item]
    raised: list[int] = []  # the factor h by which each defining row raised d
    since = [0] * size  # y[c] is over d as it was after raised[:since[c]]
    scale = 1  # d over the denominator of the parameters
    live: list[int] = []
    for r, (step, (lo, _)) in enumerate(zip(plan, rows)):
        if step[0] == "condition":
            continue
        _, star, a_star, params, others = step
        live = [c for c in live if c >= lo]  # no later row reaches back further
        for c, t in params:
            y[c] = [v * scale for v in z[t]] if scale != 1 else z[t]
            since[c] = len(raised)
            live.append(c)
        acc = [d * x for x in rhs[r]]
        for c, a in others:
            acc = [s - a * t for s, t in zip(acc, y[c])]
        # d·x* = acc / a*: exact over d·h, h the least factor making it integral
        h = abs(a_star) // math.gcd(a_star, *acc)
        if h != 1:
            for c in live:
                y[c] = [v * h for v in y[c]]
                since[c] = len(raised) + 1
            d *= h
            scale *= h
        divisor = a_star // h
        y[star] = [s // divisor for s in acc] if divisor != 1 else acc
        since[star] = len(raised) + 1
        raised.append(h)
        live.append(star)
    # bring the columns left behind to the final d
    after = [1] * (len(raised) + 1)
    for k in range(len(raised) - 1, -1, -1):
        after[k] = after[k + 1] * raised[k] if raised[k] != 1 else after[k + 1]
    for c in range(size):
        f = after[since[c]]
        if f != 1:
            y[c] = [v * f for v in y[c]]
    return d, y
