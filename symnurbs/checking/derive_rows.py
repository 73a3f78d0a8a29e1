"""The rows of system (5) as the construction builds them, for the derivations of
matrix entries and control points (:mod:`~symnurbs.checking.derive_basis`,
:mod:`~symnurbs.checking.derive_system`).

Nothing here computes a value the construction computes itself: on rational H
and U the rows come from :func:`symnurbs.construction.collocation.collocation`
(N_{c,p}(h_r) by the construction's triangular algorithm, W(h_r) and W(h_r)·Q_r,
in ``Fraction``\\ s and the fourth-root :class:`~symnurbs.kernel.radicals.RootSum`
weights) and are solved by :func:`symnurbs.construction.collocation.solve_banded`,
whose log gives the steps; on irrational H or U the entries are the curve's own
certified :class:`Real`\\ s (``curve.basis_matrix``, ``curve.weight_values``) and
the same elimination runs on their enclosures, one interval run per precision,
every logged value a certified :class:`Real` (one that is a point interval, exactly that rational).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import Any

import sympy

from ..construction.basis import nonempty_spans
from ..construction.collocation import collocation, locate_parameters, solve_banded
from ..construction.points import as_points
from ..construction.weights import weight_radicands
from ..kernel.notation import simplified
from ..kernel.domain import FRACTIONS, Intervals, RootSums
from ..kernel.radicals import RootBasis
from ..kernel.real import DeferredReal, Real
from .quantities import Construction

__all__ = ["System", "system_of", "number", "tidy"]


def number(x) -> Any:
    """A value of the construction for the steps: a ``Fraction`` as a SymPy
    rational, a RootSum as its exact :class:`Real`, a Real as it is."""
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    if isinstance(x, Real):
        if not isinstance(x, DeferredReal) and x.fraction is not None:  # exact where the construction made it so
            return sympy.Rational(x.fraction.numerator, x.fraction.denominator)
        return x
    return Real.from_root_sum(x)


def tidy(x) -> Any:
    """A value of the curve as the steps write it: rational as a SymPy rational, an
    irrational exact value as a reader would write it (a quotient of sums by
    :func:`~symnurbs.kernel.notation.simplified`, a sum of roots expanded), a
    certified-only value as it is."""
    x = number(x)
    if isinstance(x, Real) and x.is_exact:
        expr = sympy.sympify(x.exact)
        if expr.is_Rational:
            return expr
        if any(isinstance(a, sympy.Pow) and a.exp.is_negative and a.base.is_Add for a in sympy.preorder_traversal(expr)):
            return simplified(expr)  # a quotient of sums: over its coefficients' common denominator
        return sympy.expand(expr)  # a Q-combination of products of roots: term by term
    return x


@dataclass(frozen=True)
class System:
    """System (5) of one curve, row r times W(h_r): ``spans[r]`` the knot index j
    of the span of h_r, ``rows[r]`` {c: N_{c,p}(h_r)} for c = j-p..j,
    ``at_h[r]`` W(h_r), ``rhs[r]`` W(h_r)·Q_r (per coordinate); values as
    :func:`number` gives them.  ``solve(d)`` is the elimination's log for the
    coordinate d (:func:`~symnurbs.construction.collocation.solve_banded`)."""

    spans: tuple[int, ...]
    rows: tuple[dict, ...]
    at_h: tuple
    rhs: tuple
    solve: Any


def system_of(construction: Construction, param: str | None) -> System:
    return _system(construction, param or construction.parametrization)


@lru_cache(maxsize=32)
def _system(construction: Construction, name: str) -> System:
    curve = construction.curve(name)
    p, n = curve.degree, len(curve.points) - 1
    if curve.is_exact:
        return _exact_system(construction, curve, p, n)
    return _certified_system(curve, p, n)


def _exact_system(construction: Construction, curve, p: int, n: int) -> System:
    hq = [h.fraction for h in curve.parameter_values]
    uq = [u.fraction for u in curve.knot_values]
    qs = as_points(construction.points)
    method = construction.weights if isinstance(construction.weights, str) else list(construction.weights)
    space = RootBasis()
    space.classify(Fraction(1))  # class 0: the rationals, as the construction's
    ws = [space.root(r) for r in weight_radicands(qs, method)]
    rational = [w.rational_value() for w in ws]
    domain = RootSums(space)
    if all(w is not None for w in rational):
        ws, domain = rational, FRACTIONS
    spans = nonempty_spans(uq)
    located = locate_parameters(n + 1, len(uq), p, spans, lambda r, j: (hq[r] > uq[j]) - (hq[r] < uq[j]))
    band, at_h, rhs = collocation(hq, uq, ws, qs, p, located, domain)

    @lru_cache(maxsize=4)
    def solve(d: int) -> tuple:
        log: list = []
        solve_banded([(lo, list(values)) for lo, values in band], [[row[d]] for row in rhs], domain, log)
        return tuple(_numbers(entry) for entry in log)

    rows = tuple({lo + k: number(v) for k, v in enumerate(values)} for lo, values in band)
    return System(tuple(row.span for row in located), rows, tuple(number(x) for x in at_h),
                  tuple(tuple(number(x) for x in row) for row in rhs), solve)


def _numbers(entry: tuple) -> tuple:
    """A log entry of the elimination with its values as :func:`number` gives them."""
    if entry[0] == "eliminate":
        kind, r, k, factor, row, b = entry
        return kind, r, k, number(factor), {c: number(v) for c, v in row.items()}, number(b[0])
    kind, k, known, pivot, x = entry
    return kind, k, [(c, number(v)) for c, v in known], number(pivot), number(x[0])


def _certified_system(curve, p: int, n: int) -> System:
    matrix, ws = curve.basis_matrix, curve.weight_values
    hs, us = curve.parameter_values, curve.knot_values
    spans = nonempty_spans(curve.knots)
    located = locate_parameters(n + 1, len(us), p, spans, lambda r, j: (hs[r] > us[j]) - (hs[r] < us[j]))
    entries = tuple({c: matrix[r][c] for c in range(row.span - p, row.span + 1)} for r, row in enumerate(located))
    at_h = tuple(_sum(ws[c] * v for c, v in row.items() if v.fraction != 0) for row in entries)
    rhs = tuple(tuple(w * Real.rational(Fraction(int(x.p), int(x.q))) for x in q) for w, q in zip(at_h, curve.points))
    starts = [row.span - p for row in located]

    @lru_cache(maxsize=4)
    def solve(d: int) -> tuple:
        @lru_cache(maxsize=16)
        def run(prec: int) -> list:
            band = [(lo, [entries[r][c].enclosure(prec) for c in range(lo, lo + p + 1)]) for r, lo in enumerate(starts)]
            log: list = []
            solve_banded(band, [[b[d].enclosure(prec)] for b in rhs], Intervals(prec), log)
            return log

        shape = run(128)

        def real(where, value):
            lo = value.lo
            if lo == value.hi:  # a point interval encloses one number: the value is exactly it
                return sympy.Rational(lo.numerator, lo.denominator)
            return Real.certified(lambda prec: where(run(prec)))

        out = []
        for i, entry in enumerate(shape):
            if entry[0] == "eliminate":
                kind, r, k, factor, row, b = entry
                out.append((kind, r, k, real(lambda x, i=i: x[i][3], factor),
                            {c: real(lambda x, i=i, c=c: x[i][4][c], v) for c, v in row.items()},
                            real(lambda x, i=i: x[i][5][0], b[0])))
            else:
                kind, k, known, pivot, z = entry
                out.append((kind, k, [(c, real(lambda x, i=i, m=m: x[i][2][m][1], v)) for m, (c, v) in enumerate(known)],
                            real(lambda x, i=i: x[i][3], pivot), real(lambda x, i=i: x[i][4][0], z[0])))
        return tuple(out)

    rows = tuple({c: number(v) for c, v in row.items()} for row in entries)
    return System(tuple(row.span for row in located), rows, tuple(map(number, at_h)),
                  tuple(tuple(map(number, b)) for b in rhs), solve)


def _sum(terms) -> Real:
    total = None
    for term in terms:
        total = term if total is None else total + term
    return total
