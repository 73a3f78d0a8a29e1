"""Exact values forced by a reversal symmetry of the data.

Data are *reversal-symmetric* when an isometry maps the sequence onto itself
reversed: Q_{n-i} = A·Q_i + t for every i, with A orthogonal (AᵀA = I) and
rational.  Every method of chapter 2 depends on the points only through
distances and the order of the points, and treats the sequence and its reverse
alike: h_{n-i} = 1 - h_i, u_{m-j} = 1 - u_j, w_{n-i} = w_i (uniform, chord-length
and centripetal parameters; uniform, averaging and centroid knots, whose centroids
T_j map to A·T_j + t; centroid weights, from |Q_i T| with T ↦ A·T + t).  The
interpolating curve is linear in the data and unique, so

    C(1 - u) = A·C(u) + t    for every u,

and with it, exactly (N_{n-i,p}(1 - u) = N_{i,p}(u) on the mirrored knots):

* P_{n-i} = A·P_i + t, and for n even (I - A)·P_{n/2} = t;
* on span s and its mirror s' (the spans in reverse order), with f*(u) = f(1 - u),
  num_{s'}* = A·num_s + t·den_s and den_{s'}* = den_s;
* C^{(k)}(1/2) satisfies ((-1)^k I - A)·C^{(k)}(1/2) = 0.

On the self-mirrored objects (the middle control point, the middle span, u = 1/2)
these are linear equations with rational coefficients, and a value that every
solution of them fixes is known exactly: a zero coefficient by symmetry, the
middle control point's coordinate on the mirror line.  This decides the zeros
that symmetric data produce at O(1) cost per value, whatever the number of
points, where interval enclosures can only shrink around zero.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from typing import Sequence

from .points import Point

__all__ = ["Reversal", "find_reversal", "symmetric_path"]

Matrix = tuple[tuple[Fraction, ...], ...]


@dataclass(frozen=True)
class Reversal:
    """The isometry Q ↦ A·Q + t that maps Q_i to Q_{n-i}, for a curve of
    ``degree`` through ``count`` points."""

    A: Matrix
    t: tuple[Fraction, ...]
    degree: int
    count: int
    equal_weights: bool = False

    @property
    def dimension(self) -> int:
        return len(self.t)

    def control_point(self, i: int, d: int) -> Fraction | None:
        """P_i's coordinate d where symmetry fixes it: i = n/2 and e_d in the row
        space of (I - A), then P_d = y·t for any y with (I - A)ᵀ·y = e_d."""
        if 2 * i != self.count - 1:
            return None
        D = self.dimension
        rows = [[Fraction(int(r == c)) - self.A[r][c] for c in range(D)] for r in range(D)]
        y = _combination(rows, d)
        return None if y is None else sum((y[r] * self.t[r] for r in range(D)), Fraction(0))

    def coefficient_is_zero(self, s: int, spans: int, d: int | None, e: int) -> bool:
        """Whether symmetry forces coefficient e of span s's numerator d (the
        denominator for d None) to be zero: s must be the middle span."""
        if 2 * s != spans - 1:
            return False
        D, order = self.dimension, self.degree + 1
        column = (D if d is None else d) * order + e
        return _combination(self._span_equations, column) is not None

    def derivative_is_zero(self, d: int, order: int) -> bool:
        """Whether symmetry forces coordinate d of C^(order)(1/2) to be zero."""
        D = self.dimension
        sign = -1 if order % 2 else 1
        rows = [[Fraction(sign * int(r == c)) - self.A[r][c] for c in range(D)] for r in range(D)]
        return _combination(rows, d) is not None

    @cached_property
    def _span_equations(self) -> list[list[Fraction]]:
        """The rows of num* - A·num - t·den = 0 and den* - den = 0 on the middle
        span, over the coefficient vector (num_0, …, num_{D-1}, den), p+1 each;
        with equal weights also den_e = 0 for e ≥ 1 (then 2·a_p = t·den_p = 0
        for point symmetry at even p, say)."""
        D, order = self.dimension, self.degree + 1
        width = (D + 1) * order
        flip = [[Fraction(math.comb(k, e) * (-1) ** e) if k >= e else Fraction(0) for k in range(order)]
                for e in range(order)]  # f(1-u) in powers of u
        rows = []
        for d in range(D + 1):
            for e in range(order):
                row = [Fraction(0)] * width
                for k in range(order):
                    row[d * order + k] += flip[e][k]
                if d < D:
                    for d2 in range(D):
                        row[d2 * order + e] -= self.A[d][d2]
                    row[D * order + e] -= self.t[d]
                else:
                    row[D * order + e] -= 1
                rows.append(row)
        if self.equal_weights:  # den = w·Σ N_{i,p} = w: its coefficients of u^1 … u^p are 0
            for e in range(1, order):
                row = [Fraction(0)] * width
                row[D * order + e] = Fraction(1)
                rows.append(row)
        return rows


def _combination(rows: Sequence[Sequence[Fraction]], column: int) -> list[Fraction] | None:
    """y with Σ_r y_r·rows[r] = e_column, or None when e_column is not in the
    row space (exact Gaussian elimination on the transposed system)."""
    m, width = len(rows), len(rows[0])
    # augmented system rowsᵀ·y = e_column: width equations in m unknowns
    system = [[Fraction(rows[r][c]) for r in range(m)] + [Fraction(int(c == column))] for c in range(width)]
    pivots = _gauss_jordan(system, m)
    r = len(pivots)
    if any(row[m] for row in system[r:]):
        return None  # inconsistent: e_column is not a combination of the rows
    y = [Fraction(0)] * m
    for i, c in enumerate(pivots):
        y[c] = system[i][m]
    return y


def find_reversal(points: Sequence[Point], degree: int, equal_weights: bool = False) -> Reversal | None:
    """The rational isometry with Q_{n-i} = A·Q_i + t for all i, or None.

    On the directions the data span, A is fixed by the differences
    (A·(Q_i - Q_0) = Q_{n-i} - Q_n); on their orthogonal complement (collinear or
    planar data in a higher dimension) it is the identity, which leaves the
    curve alone: the control points are affine combinations of the data."""
    n, D = len(points) - 1, len(points[0])
    if n < 1:
        return None
    ds = [tuple(a - b for a, b in zip(points[i], points[0])) for i in range(1, n + 1)]
    es = [tuple(a - b for a, b in zip(points[n - i], points[n])) for i in range(1, n + 1)]
    basis = _independent(ds)
    if not basis:
        return None
    B = [ds[i] for i in basis]  # r vectors of length D
    E = [es[i] for i in basis]
    r = len(B)
    # A = E·G⁻¹·Bᵀ + (I - B·G⁻¹·Bᵀ) with G = Bᵀ·B (vectors as columns)
    G = [[_dot(B[a], B[b]) for b in range(r)] for a in range(r)]
    Gi = _inverse(G)
    A = []
    for x in range(D):
        row = []
        for y in range(D):
            projected = sum((B[a][x] * Gi[a][b] * B[b][y] for a in range(r) for b in range(r)), Fraction(0))
            mapped = sum((E[a][x] * Gi[a][b] * B[b][y] for a in range(r) for b in range(r)), Fraction(0))
            row.append(mapped + Fraction(int(x == y)) - projected)
        A.append(tuple(row))
    A = tuple(A)
    for d, e in zip(ds, es):
        if tuple(sum((A[x][y] * d[y] for y in range(D)), Fraction(0)) for x in range(D)) != e:
            return None
    for x in range(D):
        for y in range(D):
            if sum((A[k][x] * A[k][y] for k in range(D)), Fraction(0)) != int(x == y):
                return None  # not an isometry: distances, hence H, U and w, are not mirrored
    t = tuple(points[n][x] - sum((A[x][y] * points[0][y] for y in range(D)), Fraction(0)) for x in range(D))
    return Reversal(A, t, degree, n + 1, equal_weights)


def symmetric_path(parameters: Sequence | None, knots: Sequence | None, radicands: Sequence[Fraction]) -> bool:
    """Whether explicit parameters and knots (None for a method of chapter 2, which
    mirrors by construction) and the weight radicands are mirrored exactly:
    h_i + h_{n-i} = 1, u_j + u_{m-j} = 1, r_i = r_{n-i}."""
    for values in (parameters, knots):
        if values is not None and any(a + b != 1 for a, b in zip(values, reversed(values))):
            return False
    return all(a == b for a, b in zip(radicands, reversed(radicands)))


def _dot(a, b) -> Fraction:
    return sum((x * y for x, y in zip(a, b)), Fraction(0))


def _independent(vectors) -> list[int]:
    """Indices of a maximal linearly independent subset, in order."""
    chosen, reduced = [], []
    for i, v in enumerate(vectors):
        w = list(map(Fraction, v))
        for pivot, u in reduced:
            if w[pivot]:
                factor = w[pivot] / u[pivot]
                w = [a - factor * b for a, b in zip(w, u)]
        pivot = next((k for k, x in enumerate(w) if x), None)
        if pivot is not None:
            reduced.append((pivot, w))
            chosen.append(i)
    return chosen


def _gauss_jordan(system: list[list[Fraction]], columns: int) -> list[int]:
    """Reduce the augmented ``system`` in place to reduced row echelon form over
    its first ``columns`` columns; the pivot columns, in order (the pivot rows
    are the first len(pivots) rows)."""
    pivots, r = [], 0
    for c in range(columns):
        k = next((i for i in range(r, len(system)) if system[i][c]), None)
        if k is None:
            continue
        system[r], system[k] = system[k], system[r]
        pivot = system[r][c]
        system[r] = [x / pivot for x in system[r]]
        for i in range(len(system)):
            if i != r and system[i][c]:
                factor = system[i][c]
                system[i] = [a - factor * b for a, b in zip(system[i], system[r])]
        pivots.append(c)
        r += 1
    return pivots


def _inverse(matrix):
    """The inverse of a regular square matrix (a Gram matrix of independent vectors)."""
    size = len(matrix)
    a = [list(map(Fraction, row)) + [Fraction(int(r == c)) for c in range(size)] for r, row in enumerate(matrix)]
    _gauss_jordan(a, size)
    return [row[size:] for row in a]
