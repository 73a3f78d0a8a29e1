"""The construction on rational parameters and knots (uniform or averaging knots
on uniform parameters): :func:`rational_construction` when the weights are
rational too (unit or rational weights), so that every number of the thesis's
sections 3.5–3.6 is rational, and :func:`root_sum_construction` for fourth-root
weights (the exact form of a curve's deferred values).

The numbers are the same as :func:`symnurbs.interpolation.construct` gives; only
the arithmetic differs.  The exact solution of the banded system (5) has
Θ(n)-bit entries (the denominators grow with det N), so the cost is in the size
of the numbers.  Both paths scale the rows to integers and solve by the sweep of
:mod:`symnurbs.kernel.banded_sweep`, which multiplies Θ(n)-bit numbers only by
small ones and returns the solution over its least common denominator d;
elimination (rational, or fraction-free Bareiss) instead multiplies and divides
Θ(n)-bit numbers by one another, Θ(n) times, quadratic each in CPython:

- rational weights: two or three right-hand sides; each control point and each
  coefficient of the coordinate functions, an integer combination over s·d (s
  the span's polynomial denominator, less its common factor with the
  coefficients), is brought to lowest terms with one gcd;
- fourth-root weights: one right-hand side per coordinate and weight class
  (about 2n of them); each value, a Q-combination of the weights, is brought to
  the canonical form of a :class:`~symnurbs._radicals.RootSum` (one common
  denominator for all its radical terms) with one gcd.

Measured on the benchmark data (points (i, (7i² mod 13)/3), degree 3, uniform
H and U): the sweep solves the 96 right-hand sides of 50 points about 4× faster
than Bareiss's elimination (and its least common denominator spares the
content's removal); with unit weights at 800 points it takes 0.18 s where the
ground-type rationals took 6.7 s and Bareiss 11 s, and the one gcd per value
is then most of the cost.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Sequence

from ..kernel import polynomials as _poly
from ..kernel.banded_sweep import solve_banded_sweep
from ..kernel.domain import QQ
from ..kernel.fraction_free import integral_rows
from ..kernel.rationals import MPQ, coprime, fraction, gcd, mpq
from .basis import span_polynomials
from .collocation import SolvedSystem, Row, collocation

__all__ = ["rational_construction", "root_sum_construction"]


def _integral_polynomials(polys) -> tuple[int, list[list[int]]]:
    """(s, [s·N_i coefficients]) for a span's basis polynomials, s the lcm of
    their denominators."""
    scale = math.lcm(*(int(c.denominator) for poly in polys for c in poly))
    return scale, [[int(c.numerator) * (scale // int(c.denominator)) for c in poly] for poly in polys]


def _combinations(scale: int, integral, solution, local, degree: int) -> list[tuple[int, list[int]]]:
    """For each power e: (s_e, [Σ_i c_i · Y_i per solution column]) with
    c_i / s_e = N_i[e] / scale in the span's rows ``local``, s_e = scale less its
    common factor with the c_i (a small gcd that spares dividing every big
    combination by it)."""
    out = []
    for e in range(degree + 1):
        column = [poly[e] for poly in integral]
        g = math.gcd(scale, *column)
        acc = None
        for c, i in zip(column, local):
            if not c:
                continue
            if g != 1:
                c //= g
            row = solution[i]
            acc = [c * x for x in row] if acc is None else [a + c * x for a, x in zip(acc, row)]
        out.append((scale // g, acc if acc is not None else [0] * len(solution[local[0]])))
    return out


def _lowest(n: int, d: int) -> Fraction:
    """n/d in lowest terms (d > 0): one gcd."""
    g = gcd(n, d)
    return coprime(n // g, d // g) if g != 1 else coprime(n, d)


def rational_construction(
    hs: Sequence[Fraction], us: Sequence[Fraction], ws: Sequence[Fraction],
    points: Sequence[Sequence[Fraction]], degree: int, rows: Sequence[Row], spans: Sequence[int],
) -> SolvedSystem:
    """:func:`~symnurbs.interpolation.construct` for rational H, U and w; every
    number of the result is a ``Fraction``."""
    p = degree
    h, u, w = [mpq(x) for x in hs], [mpq(x) for x in us], [mpq(x) for x in ws]
    q = [tuple(mpq(c) for c in point) for point in points]
    band, at_h, rhs = collocation(h, u, w, q, p, rows, QQ)
    d, solution = solve_banded_sweep(*integral_rows(band, rhs))
    zero = MPQ(0)
    pieces = []
    for j in spans:
        polys = span_polynomials(u, j, p)[p]
        local = range(j - p, j + 1)
        denominator = _poly.linear_combination(polys, [w[i] for i in local], zero)
        scale, integral = _integral_polynomials(polys)
        by_power = [(s_e * d, values) for s_e, values in _combinations(scale, integral, solution, local, p)]
        numerators = tuple(
            tuple(_lowest(values[k], common) for common, values in by_power) for k in range(len(points[0]))
        )
        pieces.append((numerators, tuple(fraction(c) for c in denominator)))
    return SolvedSystem(
        tuple((lo, tuple(fraction(v) for v in values)) for lo, values in band),
        tuple(fraction(x) for x in at_h),
        tuple(tuple(_lowest(y, d) for y in row) for row in solution),
        tuple(pieces),
    )


def root_sum_construction(
    hs: Sequence[Fraction], us: Sequence[Fraction], weights: Sequence, space,
    points: Sequence[Sequence[Fraction]], degree: int, rows: Sequence[Row], spans: Sequence[int],
) -> SolvedSystem:
    """:func:`~symnurbs.interpolation.construct` for rational H and U with
    weights in the Q-span of fourth roots (``weights`` are RootSums of one term
    each, over ``space``).

    By linearity the system is solved for every coordinate and weight class at
    once, with rational right-hand sides: column (d, c) holds the coefficient of
    the class representative s_c^(1/4) in W(h_r)·Q_r,d.  The coordinate
    functions are formed in integers over the common denominator, for all
    columns at once.
    """
    from ..kernel.radicals import RootSum

    p = degree
    classes = sorted({k for w in weights for k in w.terms})
    column = {k: index for index, k in enumerate(classes)}
    factor = [mpq(next(iter(w.terms.values()))) for w in weights]  # w_i = t_i · s_{c_i}^(1/4)
    cls = [column[next(iter(w.terms))] for w in weights]
    h, u = [mpq(x) for x in hs], [mpq(x) for x in us]
    count, width, dimension = len(points), len(classes), len(points[0])
    band, _, _ = collocation(h, u, [MPQ(1)] * count, [()] * count, p, rows, QQ)
    at_h, rows_int, rhs_int = [], [], []
    for (lo, values), point in zip(band, points):
        # the row scaled to integers, its right-hand side sparse: at most p+1 classes per coordinate
        at = _class_sums(values, lo, cls, factor)
        at_h.append(at)
        entries = {d * width + c: a * x for d, x in enumerate(map(mpq, point)) if x for c, a in at.items()}
        scale = math.lcm(*(int(v.denominator) for v in values), *(int(e.denominator) for e in entries.values()))
        rows_int.append((lo, [int(v.numerator) * (scale // int(v.denominator)) for v in values]))
        b = [0] * (dimension * width)
        for i, e in entries.items():
            b[i] = int(e.numerator) * (scale // int(e.denominator))
        rhs_int.append(b)
    det, solution = solve_banded_sweep(rows_int, rhs_int)

    def over(values, denominator: int) -> RootSum:
        return RootSum.over_columns(space, classes, values, denominator)

    def root_sum(sums: dict) -> RootSum:
        return RootSum(space, {classes[c]: fraction(x) for c, x in sums.items()})

    homogeneous = tuple(
        tuple(over(row[d * width:(d + 1) * width], det) for d in range(dimension)) for row in solution
    )
    at_h = tuple(root_sum(at) for at in at_h)
    pieces = []
    for j in spans:
        polys = span_polynomials(u, j, p)[p]
        local = range(j - p, j + 1)
        scale, integral = _integral_polynomials(polys)
        by_power = [(s_e * det, values) for s_e, values in _combinations(scale, integral, solution, local, p)]
        numerators = tuple(
            tuple(over(values[d * width:(d + 1) * width], common) for common, values in by_power)
            for d in range(dimension)
        )
        denominator = tuple(
            root_sum(_class_sums([poly[e] for poly in polys], j - p, cls, factor))
            for e in range(p + 1)
        )
        pieces.append((numerators, denominator))
    return SolvedSystem(
        tuple((lo, tuple(fraction(v) for v in values)) for lo, values in band),
        at_h, homogeneous, tuple(pieces),
    )


def _class_sums(values, lo: int, cls, factor) -> dict:
    """Σ_k values[k]·w_{lo+k} as {class: coefficient}, the nonzero ones."""
    sums: dict = {}
    for k, v in enumerate(values):
        if v:
            c = cls[lo + k]
            term = v * factor[lo + k]
            sums[c] = sums[c] + term if c in sums else term
    return {c: x for c, x in sums.items() if x}
