"""Bareiss's fraction-free elimination of banded integer systems, kept inside
the band: the tests' independent check of :mod:`symnurbs.kernel.banded_sweep`,
which solves the rational paths (every intermediate here is a Θ(n)-bit minor
multiplied and divided by others, Θ(n³) in CPython; the sweep multiplies big
numbers by small ones only).

The exact solution of the collocation system (5) has Θ(n)-bit entries.  Solving
it over the rationals normalises every intermediate (greatest common divisors,
quadratic in the size); Bareiss's fraction-free elimination instead keeps every
intermediate an integer minor of [A | B] and divides only exactly:

    a_ij^(k+1) = (a_kk^(k) · a_ij^(k) − a_ik^(k) · a_kj^(k)) / a_(k−1)(k−1)^(k−1),

with a_ij^(k) = det A[{0..k−1, i}, {0..k−1, j}] (Sylvester's identity), so
a_kk^(k) = d_(k+1), the leading principal minor of order k+1.  In a banded
matrix a row i whose first nonzero column is lo_i is untouched by the steps
k < lo_i except for the scalar d_k, so it enters the elimination as d_(lo_i)·a_i
and meets only the at most p rows above it that reach into its band: O(n·p)
integer operations per column, no fill-in outside the band.  Back substitution
stays in integers too: Y = d_n · X = adj(A)·B (Cramer), and

    Y_k = (d_n · b_k − Σ_(j>k) a_kj · Y_j) / a_kk

divides exactly.  The result is (|d_n|, ±Y) with X = Y / d_n: one common
denominator, and one normalisation per value when a caller needs lowest terms.
"""

from __future__ import annotations

import math
from typing import Sequence

from symnurbs.errors import SingularSystemError

__all__ = ["solve_banded_integral", "without_content"]


def solve_banded_integral(
    rows: Sequence[tuple[int, Sequence[int]]], rhs: Sequence[Sequence[int]]
) -> tuple[int, list[list[int]]]:
    """Solve A·X = B for an integer banded A and integer B exactly.

    ``rows`` gives A row by row as (first column, values), as
    :func:`~symnurbs.construction.collocation.solve_banded` takes it: rows sorted by first
    column, first column at most the row index, each row's last column
    non-decreasing.  Returns (det, Y) with det = |det A| > 0 and X = Y / det
    (not reduced).  Raises :class:`SingularSystemError` when a leading principal
    minor vanishes (elimination without pivoting cannot go on)."""
    size = len(rows)
    last = -1
    for r, (lo, values) in enumerate(rows):
        end = lo + len(values) - 1
        if not (0 <= lo <= r and end >= last and (r == 0 or lo >= rows[r - 1][0])):
            raise ValueError(f"row {r} (first column {lo}, last {end}) breaks the band's shape")
        last = end
    minors = [1]  # minors[k]: the leading principal minor of order k
    final: list[tuple[list[int], list[int]]] = []  # row k after elimination: columns k.., rhs
    for r in range(size):
        lo, values = rows[r]
        scalar = minors[lo]
        a = [scalar * v for v in values] if scalar != 1 else list(values)
        b = [scalar * x for x in rhs[r]] if scalar != 1 else list(rhs[r])
        for k in range(lo, r):  # a[0] sits in column k
            pivot_row, pivot_b = final[k]
            pivot, previous = minors[k + 1], minors[k]
            f = a[0]
            tail = a[1:]
            if f:
                reach = len(pivot_row) - 1  # columns k+1 .. k+reach of row k
                a = [(pivot * x - f * pivot_row[c]) // previous if c <= reach else (pivot * x) // previous
                     for c, x in enumerate(tail, start=1)]
                b = [(pivot * x - f * y) // previous for x, y in zip(b, pivot_b)]
            else:
                a = [(pivot * x) // previous for x in tail]
                b = [(pivot * x) // previous for x in b]
        if not a or not a[0]:
            raise SingularSystemError(
                f"the leading principal minor of order {r + 1} of the matrix is zero "
                f"(elimination without pivoting stops at row {r})"
            )
        minors.append(a[0])
        final.append((a, b))
    det = minors[size]
    y: list[list[int]] = [None] * size  # type: ignore[list-item]
    for k in range(size - 1, -1, -1):
        a, b = final[k]
        acc = [det * x for x in b]
        for c in range(1, len(a)):
            coefficient = a[c]
            if coefficient:
                acc = [s - coefficient * t for s, t in zip(acc, y[k + c])]
        pivot = a[0]
        y[k] = [s // pivot for s in acc]
    if det < 0:
        return -det, [[-v for v in row] for row in y]
    return det, y


def without_content(det: int, y: list[list[int]]) -> tuple[int, list[list[int]]]:
    """(det/g, Y/g) with g = gcd(det, every entry of Y): the same solution over
    the least common denominator of all its entries.  The content g divides
    every later combination of the Y_i too, so removing it once here spares
    each value's normalisation a division of every term by it."""
    g = math.gcd(det, *(v for row in y for v in row))
    if g == 1:
        return det, y
    return det // g, [[v // g for v in row] for row in y]
