"""The collocation system (5) and its solution (thesis Def. 6, section 3.5).

With N = [N_{j,p}(h_i)], D = diag(w) and W(h) = N·w, the rational collocation matrix
is R = diag(W(h))⁻¹·N·D, so R·P = Q is equivalent to

    N · (D·P) = diag(W(h)) · Q,

a banded system with the B-spline matrix N.  The homogeneous control points w_i·P_i
come out linear in the weights, and the weights never enter an inversion
(DESIGN.md, number policy).  N is totally positive, so Gaussian elimination without
pivoting is stable and, once the Schoenberg–Whitney condition holds, never meets a
zero pivot (de Boor, A Practical Guide to Splines, XIII).

The construction below is generic in its number type, named by the
:class:`~symnurbs.kernel.domain.Domain` every function is given: ``Fraction`` with
:class:`~symnurbs.kernel.radicals.RootSum` weights on rational parameter and knot
vectors, :class:`~symnurbs.kernel.interval.Interval` everywhere for certified decimals
(where the solve is not interval elimination, whose widths grow along the band on
long curves, but :func:`~symnurbs.kernel.verified_band.verified_solve`: a point
solve, an interval residual and a bound on |N⁻¹| from the checkerboard sign pattern
of the inverse of the totally positive N, so that the working precision grows only
with the system's componentwise condition), and :class:`~symnurbs.kernel.radical_field.RadicalNumber` (exact arithmetic in the field of the fourth roots of the
primes of the radicands) for the values on an irrational path that intervals
cannot separate from zero.
"""

from __future__ import annotations

from dataclasses import dataclass
from collections.abc import Sequence
from typing import Any, Callable


from ..errors import SingularSystemError
from ..kernel import polynomials as _poly
from ..kernel.domain import Domain
from ..kernel.verified_band import verified_solve
from .basis import basis_values, span_polynomials

__all__ = [
    "Row", "locate_parameters", "check_schoenberg_whitney", "solve_banded", "collocation",
    "construct", "solve_and_combine", "Lazy",
]


@dataclass(frozen=True)
class Row:
    """Where a parameter value h_r falls: its nonempty span j (u_j <= h_r < u_{j+1},
    the last span closed), how many of u_j, u_{j-1}, ... equal h_r, and whether h_r
    is the last knot."""

    span: int
    at_knots: int
    at_end: bool = False

    def nonzero(self, degree: int) -> range:
        """Indices of the basis functions that are nonzero at h_r: N_{j-p}..N_{j-mu},
        or only N_j at the last knot."""
        if self.at_end:
            return range(self.span, self.span + 1)
        return range(self.span - degree, self.span - self.at_knots + 1)


def locate_parameters(
    count: int, knots_count: int, degree: int, spans: Sequence[int], cmp: Callable[[int, int], int]
) -> tuple[Row, ...]:
    """Locate every parameter by bisection; ``cmp(r, j)`` compares h_r with u_j exactly."""
    rows = []
    for r in range(count):
        if cmp(r, knots_count - 1) >= 0:
            rows.append(Row(spans[-1], 0, at_end=True))
            continue
        lo, hi = 0, len(spans) - 1  # the largest span s with u_s <= h_r
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if cmp(r, spans[mid]) >= 0:
                lo = mid
            else:
                hi = mid - 1
        j = spans[lo]
        mu = 0
        while mu < degree and cmp(r, j - mu) == 0:
            mu += 1
        rows.append(Row(j, mu))
    return tuple(rows)


def check_schoenberg_whitney(
    rows: Sequence[Row], degree: int, describe: Callable[[int], tuple[str, str, str]]
) -> None:
    """Raise :class:`SingularSystemError` unless N_{i,p}(h_i) != 0 for every i,
    which (Schoenberg–Whitney) is exactly when the system (5) is regular."""
    p = degree
    for i, row in enumerate(rows):
        if i not in row.nonzero(p):
            h, left, right = describe(i)
            raise SingularSystemError(
                f"the collocation system is singular: the Schoenberg–Whitney condition "
                f"u_{i} < h_{i} < u_{i + p + 1} fails for i = {i}: h_{i} = {h} is not inside "
                f"(u_{i}, u_{i + p + 1}) = ({left}, {right}); choose other parameters or knots "
                "(centroid knots ignore the parameters and do this on unevenly spaced data)"
            )


def solve_banded(rows: list[tuple[int, list]], rhs: list[list], domain: Domain,
                 log: list | None = None) -> list[list]:
    """Solve A·X = B for a banded A given row by row as (first column, values),
    rows sorted by first column, each row's last column non-decreasing, by
    Gaussian elimination without pivoting.  ``rhs`` holds one list per row;
    ``domain`` decides which entries are zero (a zero pivot, a step to skip).

    ``log``, if given, receives every operation, for ``symnurbs explain``:
    ``("eliminate", r, k, factor, {column: entry of row r}, B_r)`` after row r
    lost its entry in column k, and ``("back", k, [(column, entry)], pivot, X_k)``."""
    is_zero = domain.is_zero
    a = [(lo, list(values)) for lo, values in rows]
    b = [list(r) for r in rhs]
    size = len(a)
    for k in range(size):
        lo_k, row_k = a[k]
        pivot = row_k[k - lo_k]
        if is_zero(pivot):
            raise SingularSystemError(f"zero pivot in row {k} of the collocation system")
        r = k + 1
        while r < size and a[r][0] <= k:
            lo_r, row_r = a[r]
            factor = row_r[k - lo_r] / pivot
            if not is_zero(factor):
                for c in range(k + 1, lo_k + len(row_k)):
                    row_r[c - lo_r] = row_r[c - lo_r] - factor * row_k[c - lo_k]
                b[r] = [x - y * factor for x, y in zip(b[r], b[k])]
                if log is not None:
                    log.append(("eliminate", r, k, factor,
                                {c: row_r[c - lo_r] for c in range(k + 1, lo_r + len(row_r))}, tuple(b[r])))
            r += 1
    x: list[list] = [None] * size  # type: ignore[list-item]
    for k in range(size - 1, -1, -1):
        lo_k, row_k = a[k]
        acc = b[k]
        for c in range(k + 1, lo_k + len(row_k)):
            coefficient = row_k[c - lo_k]
            if not is_zero(coefficient):
                acc = [s - t * coefficient for s, t in zip(acc, x[c])]
        pivot = row_k[k - lo_k]
        x[k] = [s / pivot for s in acc]
        if log is not None:
            log.append(("back", k, [(c, row_k[c - lo_k]) for c in range(k + 1, lo_k + len(row_k))
                                    if not is_zero(row_k[c - lo_k])], pivot, tuple(x[k])))
    return x


#: The most extra bits the certified solve ever adds to its working precision
#: (see :class:`~symnurbs.construction.values.CertifiedNumbers`).
MAX_GUARD = 1024


@dataclass(frozen=True)
class SolvedSystem:
    """The system (5) set up and solved in one number type, with the coordinate
    functions formed from its solution: the raw numbers a curve's values read
    (not checking's ``Construction``, which names a curve's inputs)."""

    band: tuple[tuple[int, tuple], ...]  # N(H): (first column, values) per row
    denominators_at_h: tuple  # W(h_r) = Σ_k N_k(h_r) w_k
    homogeneous: tuple[tuple, ...]  # w_i · P_i
    pieces: tuple[tuple[tuple[tuple, ...], tuple], ...]  # per span: (numerators, denominator)


def collocation(hs, us, ws, points, degree: int, rows: Sequence[Row], domain: Domain) -> tuple[list, list, list]:
    """The band of N(H) (first column, values) per row, W(h_r) = Σ_k N_k(h_r) w_k,
    and the right-hand sides W(h_r)·Q_r of N·(D·P) = diag(W(h))·Q, in ``domain``
    (the weights' numbers)."""
    p = degree
    zero = domain.zero
    band, at_h, rhs = [], [], []
    for r, row in enumerate(rows):
        values = basis_values(us, row.span, p, hs[r], at_knots=row.at_knots)
        lo = row.span - p
        band.append((lo, tuple(values)))
        w_h = zero
        for k, v in enumerate(values):
            w_h = w_h + ws[lo + k] * v
        at_h.append(w_h)
        rhs.append([w_h * q for q in points[r]])
    return band, at_h, rhs


def construct(hs, us, ws, points, degree: int, rows: Sequence[Row], spans: Sequence[int], domain: Domain
              ) -> SolvedSystem:
    """Collocation matrix, solution and coordinate functions in ``domain`` (in an
    inexact one, intervals, the coordinate functions are formed span by span on
    first use)."""
    band, at_h, rhs = collocation(hs, us, ws, points, degree, rows, domain)
    if not domain.exact:
        polys: Sequence = Lazy(len(spans), lambda s: span_polynomials(us, spans[s], degree)[degree])
    else:
        polys = [span_polynomials(us, j, degree)[degree] for j in spans]
    return solve_and_combine(band, at_h, rhs, polys, ws, degree, spans, domain)


def solve_and_combine(band, at_h, rhs, polys: Sequence, ws, degree: int, spans: Sequence[int], domain: Domain
                      ) -> SolvedSystem:
    """Solve N·(D·P) = diag(W(h))·Q and form the coordinate functions (20)–(21)
    on each span from its basis polynomials ``polys[s]`` (N_{j-p,p}..N_{j,p} for
    the span j = spans[s]).  In an inexact ``domain`` (intervals) the solve is
    verified (:func:`~symnurbs.kernel.verified_band.verified_solve`: N is totally
    positive) and the coordinate functions are formed span by span on first
    use, since decimals of control points need none of them."""
    p = degree
    zero = domain.zero
    interval = not domain.exact
    homogeneous = verified_solve(band, rhs) if interval else solve_banded(band, rhs, domain)
    dimension = len(rhs[0]) if rhs else 0

    def piece(s: int):
        j, local_polys = spans[s], polys[s]
        local = range(j - p, j + 1)
        denominator = _poly.linear_combination(local_polys, [ws[i] for i in local], zero)
        numerators = tuple(
            _poly.linear_combination(local_polys, [homogeneous[i][d] for i in local], zero)
            for d in range(dimension)
        )
        return numerators, denominator

    pieces = Lazy(len(spans), piece) if interval else tuple(piece(s) for s in range(len(spans)))
    return SolvedSystem(tuple(band), tuple(at_h), tuple(tuple(x) for x in homogeneous), pieces)


class Lazy(Sequence):
    """A read-only sequence of ``count`` items, item s made by ``make(s)`` on first use."""

    def __init__(self, count: int, make: Callable[[int], Any]):
        self._items: list = [_UNMADE] * count
        self._make = make

    def __len__(self) -> int:
        return len(self._items)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return tuple(self[s] for s in range(*index.indices(len(self))))
        item = self._items[index]
        if item is _UNMADE:
            item = self._items[index] = self._make(index if index >= 0 else index + len(self))
        return item


_UNMADE = object()
