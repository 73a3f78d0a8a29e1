"""Diagnosis of a wrong parameter, knot, centroid or weight: which typical slip in a sum
of the thesis's definitions reproduces the claim (issue 25, item 2).

Tried, each alone, and named when it gives the claimed value (exactly, or for a
printed decimal of at least three places, correctly rounded):

* ``H`` (Def. 11–12, h_i = S_i / L): a chord length d_k left out of the total L or
  of the partial sum S_i; the neighbouring parameter h_(i±1); the chord lengths
  where the centripetal parametrization takes their square roots, or the other way
  round; the uniform parameter i/n;
* ``U`` with averaging knots (Def. 8): the window of the average shifted by one,
  p + 1 parameters averaged, the sum divided by p + 1, a parameter left out of it; the parameters of another
  parametrization averaged (a chord for a centripetal root);
* ``U`` with centroid knots (Def. 9, u_(p+j) = (l_1 + … + l_j) / L): a distance l_k
  left out of L (the last one is what the range i = 1..n-p printed in Def. 9 leaves
  out) or of the numerator; one distance too many or too few in the numerator (the
  neighbouring knot); the centroids T_j of the wrong points (p + 1 points, or
  divided by p + 1);
* ``U`` with uniform knots (Def. 7): divided by n - p instead of n - p + 1;
* ``T`` (eq. (13)): a data point left out, or the sum divided by n instead of n + 1;
* ``w`` (Def. 13, w_i = sqrt(|Q_i T|)): the square root missing, |Q_i T|^2, the
  centroid of the wrong points (a point left out of T), the neighbouring weight.

:func:`diagnose_number` returns the sentences (empty when no slip reproduces the claim,
and for curves through more than :data:`MAX_POINTS` points, where trying them would
take longer than a check).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Callable, Iterator

import sympy

from ..construction.knots import centroids
from ..construction.points import as_points
from ..kernel.notation import sub, sum_text
from ..kernel.order import compare
from ..kernel.real import enclose_expr, to_sympy
from .derive_data import groups, points_of, ratio
from .quantities import _AXES, Construction
from .verdicts import EXACT, ROUNDED, classify

__all__ = ["diagnose_number", "slips"]

#: Fewest decimals of a printed claim for a diagnosis (fewer would match several slips).
MIN_DECIMALS = 3
#: Most data points for which the slips are tried (each is a sum over all points, and
#: there are as many as points: the cost grows with the square; 200 points take seconds).
MAX_POINTS = 200


def _distance2(a, b):
    return sum(((x - y) ** 2 for x, y in zip(a, b)), sympy.S.Zero)


def _lengths(qs, root: int) -> list:
    """d_j = |Q_(j-1) Q_j|^(2/root): chord lengths (root 2) or their square roots (4)."""
    return [sympy.root(_distance2(qs[j], qs[j - 1]), root) for j in range(1, len(qs))]


def _parameter(ds, i: int) -> sympy.Expr:
    n = len(ds)
    if i == 0:
        return sympy.S.Zero
    if i == n:
        return sympy.S.One
    return ratio(sum(ds[:i], sympy.S.Zero), sum(ds, sympy.S.Zero))


_ROOTS = {"chord": 2, "centripetal": 4}


def _parameters(qs, name: str) -> list:
    n = len(qs) - 1
    if name == "uniform":
        return [sympy.Rational(i, n) for i in range(n + 1)]
    ds = _lengths(qs, _ROOTS[name])
    return [_parameter(ds, i) for i in range(n + 1)]


def _parameter_slips(qs, name: str, i: int) -> Iterator[tuple[str, sympy.Expr]]:
    n = len(qs) - 1
    if name in _ROOTS and 0 < i < n:
        ds = _lengths(qs, _ROOTS[name])
        total, partial = sum(ds, sympy.S.Zero), sum(ds[:i], sympy.S.Zero)
        for k in range(1, n + 1):
            yield (f"{sub('d', k)} is left out of the total length L = {sum_text('d', 1, n)} "
                   f"(h_i = S_i / L sums every d_j)", ratio(partial, total - ds[k - 1]))
            if k <= i and i > 1:
                yield (f"{sub('d', k)} is left out of the partial sum {sub('S', i)} = {sum_text('d', 1, i)}",
                       ratio(partial - ds[k - 1], total))
        other = "centripetal" if name == "chord" else "chord"
        how = ("the square roots of the chord lengths (the centripetal parametrization, Def. 12) were summed, "
               "not the chord lengths (Def. 11)" if name == "chord" else
               "the chord lengths (Def. 11) were summed, not their square roots (the centripetal "
               "parametrization, Def. 12)")
        yield how, _parameter(_lengths(qs, _ROOTS[other]), i)
        yield f"the claim is the uniform parameter {i}/{n} (Def. 10), not the {name} one", sympy.Rational(i, n)
    hs = _parameters(qs, name)
    for j in (i - 1, i + 1):
        if 0 <= j <= n:
            yield f"the index is shifted: the claim is {sub('h', j)}, not {sub('h', i)}", hs[j]


def _average_slips(qs, p: int, name: str, i: int, names) -> Iterator[tuple[str, sympy.Expr]]:
    n = len(qs) - 1
    hs = _parameters(qs, name)
    window = f"{sum_text('h', i - p, i - 1)}"

    def mean(values, lo, hi, by):
        return sum(values[lo:hi + 1], sympy.S.Zero) / by

    for shift in (-1, 1):
        lo, hi = i - p + shift, i - 1 + shift
        if 0 <= lo and hi <= n:
            yield (f"the window of the average is shifted by one: (1/{p})·({sum_text('h', lo, hi)}) instead of "
                   f"(1/{p})·({window}) (Def. 8)", mean(hs, lo, hi, p))
    for lo, hi in ((i - p - 1, i - 1), (i - p, i)):
        if 0 <= lo and hi <= n:
            yield (f"p + 1 = {p + 1} parameters are averaged, ({sum_text('h', lo, hi)})/{p + 1}, instead of the "
                   f"p = {p} parameters {window}", mean(hs, lo, hi, p + 1))
    yield f"the sum {window} is divided by p + 1 = {p + 1} instead of p = {p}", mean(hs, i - p, i - 1, p + 1)
    for k in range(i - p, i):
        if p > 1:
            yield (f"{sub('h', k)} is left out of the sum of the average (1/{p})·({window})",
                   mean(hs, i - p, i - 1, p) - hs[k] / p)
    for other in names:
        if other != name:
            what = ("a chord for a centripetal root: " if (name, other) == ("centripetal", "chord") else
                    "a centripetal root for a chord: " if (name, other) == ("chord", "centripetal") else "")
            yield (f"{what}the knots average the {other} parameters, not the {name} ones",
                   mean(_parameters(qs, other), i - p, i - 1, p))


def _centroid_knot(ts, j: int) -> sympy.Expr:
    ls = [sympy.sqrt(_distance2(ts[k], ts[k - 1])) for k in range(1, len(ts))]
    return ratio(sum(ls[:j], sympy.S.Zero), sum(ls, sympy.S.Zero))


def _centroid_slips(qs, p: int, i: int) -> Iterator[tuple[str, sympy.Expr]]:
    n = len(qs) - 1
    j = i - p
    if not 1 <= j <= n - p:
        return
    ts = [tuple(to_sympy(c) for c in t) for t in centroids(as_points(qs), p)]
    ls = [sympy.sqrt(_distance2(ts[k], ts[k - 1])) for k in range(1, len(ts))]
    m = len(ls)
    total, partial = sum(ls, sympy.S.Zero), sum(ls[:j], sympy.S.Zero)
    for k in range(1, m + 1):
        note = (f"; the range l_i, i = 1..n-p, printed in Def. 9 leaves out this last one" if k == m else "")
        yield (f"{sub('l', k)} is left out of the sum L = {sum_text('l', 1, m)} (Def. 9 sums all the distances "
               f"of consecutive centroids{note})", ratio(partial, total - ls[k - 1]))
        if k <= j and j > 1:
            yield (f"{sub('l', k)} is left out of the numerator {sum_text('l', 1, j)}",
                   ratio(partial - ls[k - 1], total))
    for other in (j - 1, j + 1):
        if 1 <= other <= m - 1:
            many = "one distance too many" if other > j else "one distance too few"
            yield (f"{many} in the numerator: ({sum_text('l', 1, other)}) / L is {sub('u', p + other)}, "
                   f"not {sub('u', i)}", ratio(sum(ls[:other], sympy.S.Zero), total))

    def wrong(first: int, count: int, by: int):
        inner = [tuple(sum((qs[k][d] for k in range(t + first, t + first + count)), sympy.S.Zero) / by
                       for d in range(len(qs[0]))) for t in range(1, n - p + 1)]
        return _centroid_knot([qs[0], *inner, qs[n]], j)

    right = f"the p + 2 = {p + 2} points Q_{{j-1}} … Q_{{j+p}}"
    yield (f"the centroids T_j are of the wrong points: the p + 1 = {p + 1} points Q_{{j-1}} … Q_{{j+p-1}} "
           f"instead of {right}", wrong(-1, p + 1, p + 1))
    yield (f"the centroids T_j are of the wrong points: the p + 1 = {p + 1} points Q_j … Q_{{j+p}} instead of "
           f"{right}", wrong(0, p + 1, p + 1))
    yield (f"the centroids T_j divide the sum of {right} by p + 1 = {p + 1} instead of p + 2 = {p + 2}",
           wrong(-1, p + 2, p + 1))


def _centroid_point_slips(qs, d: int) -> Iterator[tuple[str, sympy.Expr]]:
    n = len(qs) - 1
    total = sum((q[d] for q in qs), sympy.S.Zero)
    yield f"the sum of the n + 1 = {n + 1} coordinates is divided by n = {n} instead of n + 1 = {n + 1}", total / n
    for k in range(n + 1):
        yield (f"the centroid of the wrong points: {sub('Q', k)} is left out of eq. (13)",
               (total - qs[k][d]) / n)


def _weight_slips(qs, i: int) -> Iterator[tuple[str, sympy.Expr]]:
    n = len(qs) - 1
    t = [sum((q[d] for q in qs), sympy.S.Zero) / (n + 1) for d in range(len(qs[0]))]
    r = _distance2(qs[i], t)
    yield f"the square root of Def. 13 is missing: the claim is |Q_{i}T|, not sqrt(|Q_{i}T|)", sympy.sqrt(r)
    yield f"the claim is |Q_{i}T|^2, not sqrt(|Q_{i}T|) (Def. 13)", r
    for k in range(n + 1):
        wrong = [(sum((q[d] for q in qs), sympy.S.Zero) - qs[k][d]) / n for d in range(len(qs[0]))]
        yield (f"the centroid of the wrong points: {sub('Q', k)} is left out of T (eq. (13))",
               sympy.root(_distance2(qs[i], wrong), 4))
    for j in (i - 1, i + 1):
        if 0 <= j <= n:
            yield f"the index is shifted: the claim is {sub('w', j)}, not {sub('w', i)}", sympy.root(_distance2(qs[j], t), 4)


def slips(qid: str, construction: Construction) -> Iterator[tuple[str, sympy.Expr]]:
    """(description, value) of every slip tried for the number ``qid``."""
    key, param, g = groups(qid)
    qs = points_of(construction)
    p = construction.degree
    given = dict(construction.parameter_values)
    name = param or construction.parametrization
    if key == "H" and name not in given:
        yield from _parameter_slips(qs, name, int(g["i"]))
    elif key == "U" and isinstance(construction.knots, str):
        i = int(g["i"])
        n = len(qs) - 1
        if not p < i <= n:
            return
        if construction.knots == "average" and name not in given:
            yield from _average_slips(qs, p, name, i, [x for x in ("uniform", "chord", "centripetal")
                                                       if x not in given])
        elif construction.knots == "centroid":
            yield from _centroid_slips(qs, p, i)
        elif construction.knots == "uniform" and n > p:
            yield (f"divided by n - p = {n - p} instead of n - p + 1 = {n - p + 1} (Def. 7)",
                   sympy.Rational(i - p, n - p))
    elif key == "T" and construction.centroid is None:
        yield from _centroid_point_slips(qs, _AXES.index(g["c"]))
    elif key == "w" and construction.weights == "centroid" and construction.centroid is None and not g.get("formula"):
        yield from _weight_slips(qs, int(g["i"]))


def _matcher(claim: sympy.Expr | None, printed: tuple[Fraction, int] | None) -> Callable[[sympy.Expr], bool]:
    if printed is not None:
        number, k = printed
        return lambda value: classify(_real(value), number, k) in (EXACT, ROUNDED)
    box = enclose_expr(claim, 128)

    def same(value) -> bool:
        other = enclose_expr(value, 128)
        if other.hi < box.lo or box.hi < other.lo:
            return False
        return compare(claim, value) == 0
    return same


def _real(value):
    from .verdicts import as_real

    return as_real(value, decide_zero=False)


def diagnose_number(qid: str, construction: Construction, *, claim: sympy.Expr | None = None,
                    printed: tuple[Fraction, int] | None = None) -> tuple[str, ...]:
    """The slips that reproduce a wrong number for ``qid`` (H, U or T): an exact
    ``claim`` (a SymPy number), or a ``printed`` decimal (its value and decimals;
    at least :data:`MIN_DECIMALS`)."""
    if printed is not None and printed[1] < MIN_DECIMALS:
        return ()
    if claim is None and printed is None or len(construction.points) > MAX_POINTS:
        return ()
    matches = _matcher(claim, printed)
    found = [description for description, value in slips(qid, construction) if matches(value)]
    return tuple(dict.fromkeys(found))
