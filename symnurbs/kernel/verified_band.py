"""Verified solution of banded totally nonnegative linear systems.

:func:`verified_solve` encloses the solution x of A·x = b for a banded,
nonsingular, *totally nonnegative* (TN) matrix A (every minor ≥ 0), given
interval enclosures [A] ∋ A and [b] ∋ b.  It costs O(n·p²) operations at one
working precision, and the bits it loses are those of the problem's
componentwise condition, not those of interval Gaussian elimination, whose
widths grow along the band on ill-conditioned systems (it cannot cancel).

The method: a point solve, an interval residual, and a rigorous bound on
|A⁻¹|·|r| from the sign structure of the inverse of a TN matrix.

1. x̃ ≈ A⁻¹b: Gaussian elimination without pivoting on the midpoint matrix, in
   floating point at the working precision (for TN matrices it needs no
   pivoting and is backward stable, |b − A·x̃| ≲ u·A·|x̃|: de Boor & Pinkus,
   "Backward error analysis for totally positive linear systems", Numer. Math.
   27 (1977) 485–490; this only makes the bound small, never valid).
2. [r] ⊇ {b − A·x̃ : A ∈ [A], b ∈ [b]} in outward-rounded interval
   arithmetic (x̃ is a vector of exact binary numbers); m = |[r]| (the
   componentwise magnitudes, exact).
3. The inverse of a nonsingular TN matrix has the checkerboard sign pattern
   (A⁻¹)_ij = (−1)^(i+j)·|(A⁻¹)_ij| (its entries are signed ratios of minors of
   A: Gantmacher & Krein; for the spline collocation matrix de Boor, "Total
   positivity of the spline collocation matrix", Indiana Univ. Math. J. 25
   (1976) 541–551).  With D = diag((−1)^i):

       |A⁻¹| = D·A⁻¹·D = M⁻¹,   M = D·A·D,   so M⁻¹ ≥ 0 entrywise.

   Hence for any ẑ with M·ẑ ≥ m componentwise,

       ẑ − |A⁻¹|·m = M⁻¹·(M·ẑ − m) ≥ 0,   i.e.  |A⁻¹|·m ≤ ẑ.

   The inequality M·ẑ ≥ m is checked in interval arithmetic over [A] (so
   it holds for the true A, whatever else [A] contains): the lower end of
   D·([A]·(D·ẑ)) must be ≥ m in every row.  The candidate is ẑ = |ỹ| for
   ỹ ≈ A⁻¹·D·(2m) from the same factorisation (A⁻¹·D·v has the sign pattern D
   for v ≥ 0, so |ỹ| ≈ M⁻¹·2m; the factor 2 leaves room for the rounding of
   ỹ and of the check, at the price of one bit).  Rows where the check fails
   by δ_i get a correction |A⁻¹·D·(2δ)| added, and are checked again.
4. x − x̃ = A⁻¹·(b − A·x̃), so |x − x̃| ≤ |A⁻¹|·m ≤ ẑ, and

       x ∈ [x̃ − ẑ, x̃ + ẑ]   (rounded outward).

This is the residual-based verification of Rump, "Verification methods:
rigorous results using floating-point arithmetic", Acta Numerica 19 (2010)
287–449, with the bound on |A⁻¹| obtained from the inverse-nonnegative matrix
M instead of an approximate inverse.  The enclosure's radius is about
2·|A⁻¹|·(u·(|b| + A·|x̃|)), Skeel's componentwise condition times the unit
roundoff u, so the working precision need only exceed the bits that condition
costs.  When the check cannot be passed (the precision is too low for the
problem), :class:`~symnurbs.kernel.interval.PrecisionTooLow` is raised and the
caller raises the precision.

The precondition is the caller's: the true A is nonsingular and TN (a B-spline
collocation matrix at increasing sites satisfying the Schoenberg–Whitney
condition is: Karlin, *Total Positivity*, Stanford 1968; de Boor 1976), and
the rows are sorted by first column with non-decreasing last columns (the
fill-in of the elimination stays inside each row).
"""

from __future__ import annotations

import math
from typing import Sequence

from mpmath.libmp import (
    fzero,
    mpf_abs,
    mpf_add,
    mpf_cmp,
    mpf_div,
    mpf_mul,
    mpf_neg,
    mpf_shift,
    mpf_sub,
    round_ceiling,
    round_floor,
    round_nearest,
)

from .interval import Interval, PrecisionTooLow

__all__ = ["verified_solve", "relative_bits"]

#: Rounds of corrections to the bound on |A⁻¹|·m before giving up at a precision.
_CORRECTIONS = 3


def verified_solve(rows: Sequence[tuple[int, Sequence]], rhs: Sequence[Sequence[Interval]]) -> list[list[Interval]]:
    """Enclosures of the solution X of A·X = B (one list per row, one entry per
    column of B), for a banded nonsingular totally nonnegative A given row by
    row as (first column, interval values), at the precision of the intervals.

    Raises :class:`PrecisionTooLow` when the bound cannot be verified at that
    precision."""
    size = len(rows)
    if size == 0:
        return []
    prec = max(v.prec for row in rhs for v in row) if rhs and rhs[0] else 64
    a = [(lo, [_as_mpi(v, prec) for v in values]) for lo, values in rows]
    b = [[_as_mpi(v, prec) for v in row] for row in rhs]
    columns = len(b[0])
    factors = _factor(a, prec)
    out: list[list[Interval]] = [[] for _ in range(size)]
    for d in range(columns):
        column = [row[d] for row in b]
        x = _solve(factors, [_mid(v, prec) for v in column], prec)
        m = _residual_magnitude(a, column, x, prec)
        z = _bound(a, factors, m, prec)
        for i in range(size):
            lo = mpf_sub(x[i], z[i], prec, round_floor)
            hi = mpf_add(x[i], z[i], prec, round_ceiling)
            out[i].append(Interval((lo, hi), prec))
    return out


def relative_bits(values) -> float | None:
    """The fewest correct bits among intervals that exclude zero: the minimum of
    log2(|midpoint| / width); None when every interval contains zero, or all
    are points.  (Intervals containing zero are left to their own precision
    ladder: they may be exact zeros.)"""
    worst = None
    for v in values:
        lo, hi = v.mpi
        if mpf_cmp(lo, fzero) <= 0 <= mpf_cmp(hi, fzero):
            continue
        width = mpf_sub(hi, lo, 53, round_ceiling)
        if width == fzero:
            continue
        bits = min(_log2(mpf_abs(lo)), _log2(mpf_abs(hi))) - _log2(width)
        worst = bits if worst is None else min(worst, bits)
    return worst


# -- point arithmetic at the working precision ----------------------------------


def _as_mpi(value, prec: int) -> tuple:
    if isinstance(value, Interval):
        return value.mpi
    return Interval.enclose(value, prec).mpi


def _mid(mpi: tuple, prec: int) -> tuple:
    lo, hi = mpi
    if lo is hi or lo == hi:
        return lo
    return mpf_shift(mpf_add(lo, hi, prec, round_nearest), -1)


def _factor(a, prec: int):
    """LU of the midpoint matrix without pivoting: per row (first column, the
    row of U, the multipliers (k, l_rk) of L)."""
    size = len(a)
    u = [(lo, [_mid(v, prec) for v in values]) for lo, values in a]
    multipliers: list[list[tuple[int, tuple]]] = [[] for _ in range(size)]
    for k in range(size):
        lo_k, row_k = u[k]
        pivot = row_k[k - lo_k]
        if pivot == fzero:
            raise PrecisionTooLow(f"zero pivot in row {k} of a banded solve")
        end_k = lo_k + len(row_k)
        r = k + 1
        while r < size and u[r][0] <= k:
            lo_r, row_r = u[r]
            entry = row_r[k - lo_r]
            if entry != fzero:
                factor = mpf_div(entry, pivot, prec, round_nearest)
                multipliers[r].append((k, factor))
                for c in range(k + 1, end_k):
                    row_r[c - lo_r] = mpf_sub(row_r[c - lo_r], mpf_mul(factor, row_k[c - lo_k], prec, round_nearest),
                                              prec, round_nearest)
            r += 1
    return u, multipliers


def _solve(factors, b: list, prec: int) -> list:
    u, multipliers = factors
    size = len(u)
    y = list(b)
    for r in range(size):
        acc = y[r]
        for k, factor in multipliers[r]:
            acc = mpf_sub(acc, mpf_mul(factor, y[k], prec, round_nearest), prec, round_nearest)
        y[r] = acc
    x = [fzero] * size
    for k in range(size - 1, -1, -1):
        lo_k, row_k = u[k]
        acc = y[k]
        for c in range(k + 1, lo_k + len(row_k)):
            coefficient = row_k[c - lo_k]
            if coefficient != fzero:
                acc = mpf_sub(acc, mpf_mul(coefficient, x[c], prec, round_nearest), prec, round_nearest)
        x[k] = mpf_div(acc, row_k[k - lo_k], prec, round_nearest)
    return x


# -- the verification ------------------------------------------------------------


def _product_row(values, lo: int, x: list, prec: int) -> tuple:
    """Σ_c [A_rc]·x_c in interval arithmetic (x exact binary numbers): the lower
    end summed rounding down, the upper end rounding up."""
    low = high = fzero
    for k, (a, b) in enumerate(values):
        xc = x[lo + k]
        if xc == fzero:
            continue
        if xc[0]:  # negative: [a, b]·x = [b·x, a·x]
            a, b = b, a
        low = mpf_add(low, mpf_mul(a, xc, prec, round_floor), prec, round_floor)
        high = mpf_add(high, mpf_mul(b, xc, prec, round_ceiling), prec, round_ceiling)
    return low, high


def _magnitude(mpi: tuple) -> tuple:
    lo, hi = mpi
    a, b = mpf_abs(lo), mpf_abs(hi)
    return a if mpf_cmp(a, b) >= 0 else b


def _residual_magnitude(a, b: list, x: list, prec: int) -> list:
    """m_i = |[b_i] − Σ_c [A_ic]·x̃_c|, the magnitude of an interval enclosing every residual."""
    out = []
    for i, (lo, values) in enumerate(a):
        low, high = _product_row(values, lo, x, prec)
        b_lo, b_hi = b[i]
        out.append(_magnitude((mpf_sub(b_lo, high, prec, round_floor), mpf_sub(b_hi, low, prec, round_ceiling))))
    return out


def _alternate(v: list) -> list:
    """D·v, D = diag((−1)^i) (exact)."""
    return [x if i % 2 == 0 or x == fzero else mpf_neg(x) for i, x in enumerate(v)]


def _deficits(a, z: list, m: list, prec: int) -> list:
    """max(0, m_i − lower end of (D·[A]·D·z)_i) per row: zero everywhere proves M·z ≥ m."""
    dz = _alternate(z)
    out = []
    for i, (lo, values) in enumerate(a):
        s_lo, s_hi = _product_row(values, lo, dz, prec)
        lower = s_lo if i % 2 == 0 else mpf_neg(s_hi)  # (D·t)_i for the interval t_i
        gap = mpf_sub(m[i], lower, prec, round_ceiling)
        out.append(gap if mpf_cmp(gap, fzero) > 0 else fzero)
    return out


def _bound(a, factors, m: list, prec: int) -> list:
    """A vector ẑ ≥ |A⁻¹|·m, proven by M·ẑ ≥ m (module docstring, step 3)."""
    if all(x == fzero for x in m):
        return [fzero] * len(m)
    target = m
    z = [fzero] * len(m)
    for _ in range(_CORRECTIONS + 1):
        y = _solve(factors, _alternate([mpf_shift(t, 1) for t in target]), prec)
        z = [mpf_add(zi, mpf_abs(yi), prec, round_ceiling) for zi, yi in zip(z, y)]
        target = _deficits(a, z, m, prec)
        if all(t == fzero for t in target):
            return z
    raise PrecisionTooLow("could not verify the error bound of a banded solve at this precision")


def _log2(mpf: tuple) -> float:
    """log2 of a positive mpf, to float accuracy (from its mantissa and exponent)."""
    sign, man, exp, bc = mpf
    if not man:
        return float("-inf")
    top = man >> max(bc - 53, 0)
    return math.log2(top) + exp + max(bc - 53, 0)
