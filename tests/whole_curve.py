"""The whole curve's exact construction, made by the tests from public pieces.

Which of a curve's values are zero, decided once for all of them: H and U by the
public ``parameter_vector`` / ``knot_vector`` in exact
:class:`~symnurbs.kernel.radical_field.RadicalField` arithmetic, the spans of
the parameters by a linear search (equalities decided in the field, the order of
unequal values by the mpmath reference, tests/reference.py), and the generic
banded routine ``collocation.construct`` over the same field.  The package's own
zero decisions (forced by the construction, or one value's own exact test) are
checked against it through the public values (:func:`observe.public_value`).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Callable, Sequence

import mpmath

import reference
from symnurbs.construction.collocation import Row, collocation, construct
from symnurbs.construction.exact_decision import ExactInputs
from symnurbs.construction.knots import knot_vector
from symnurbs.construction.parameters import parameter_vector
from symnurbs.kernel.domain import RadicalNumbers
from symnurbs.kernel.radical_field import RadicalField


def rows_by_search(count: int, knots_count: int, degree: int, cmp: Callable[[int, int], int]):
    """The nonempty spans and, for each h_r, where it falls, by a linear search
    over the knots (not the package's bisection): its span j (u_j <= h_r <
    u_{j+1}, the last one closed), how many of u_j, u_{j-1}, ... (at most
    ``degree``) equal h_r, and whether h_r is the last knot.  ``cmp(r, j)``
    compares h_r with u_j; ``cmp(None, (i, j))`` compares u_i with u_j."""
    spans = [j for j in range(knots_count - 1) if cmp(None, (j, j + 1)) < 0]
    rows = []
    for r in range(count):
        if cmp(r, knots_count - 1) >= 0:
            rows.append(Row(spans[-1], 0, at_end=True))
            continue
        j = max(j for j in spans if cmp(r, j) >= 0)
        mu = 0
        while mu < degree and cmp(r, j - mu) == 0:
            mu += 1
        rows.append(Row(j, mu))
    return spans, rows


def rational_rows(hs: Sequence[Fraction], us: Sequence[Fraction], degree: int):
    """:func:`rows_by_search` for rational H and U."""

    def cmp(r, j):
        a, b = (us[j[0]], us[j[1]]) if r is None else (hs[r], us[j])
        return (a > b) - (a < b)

    return rows_by_search(len(hs), len(us), degree, cmp)


def _vector(field, values):
    return tuple(field.constant(Fraction(str(v))) for v in values)


def field_inputs(curve, parametrization, knots):
    """H, U, w, the points, the degree, the rows and the spans of ``curve`` (built
    with ``parametrization`` and ``knots``, method names or explicit vectors) in
    exact RadicalField arithmetic, from public functions."""
    field = RadicalField()
    arithmetic = field.arithmetic()
    qs = [tuple(Fraction(str(c)) for c in q) for q in curve.points]
    p = curve.degree
    if isinstance(parametrization, str):
        hs = parameter_vector(qs, parametrization, arithmetic=arithmetic)
    else:
        hs = _vector(field, parametrization)
    if isinstance(knots, str):
        us = knot_vector(qs, p, knots, parameters=hs, arithmetic=arithmetic)
    else:
        us = _vector(field, knots)
    radicands = [Fraction(str(w**4)) for w in curve.weights]
    ws = [field.root(r, 4) for r in radicands]
    explicit = lambda v: v if isinstance(v, str) else [Fraction(str(x)) for x in v]  # noqa: E731
    h_ref = reference.parameters(qs, explicit(parametrization), dps=50)
    u_ref = reference.knot_vector(qs, p, explicit(knots), explicit(parametrization), dps=50)

    def cmp(r, j):
        (a, b), (x, y) = ((us[j[0]], us[j[1]]), (u_ref[j[0]], u_ref[j[1]])) if r is None else \
            ((hs[r], us[j]), (h_ref[r], u_ref[j]))
        if (a - b).is_zero():
            return 0
        with mpmath.workdps(60):
            assert abs(x - y) > mpmath.mpf(10) ** -40  # the reference sees them apart
            return 1 if x > y else -1

    spans, rows = rows_by_search(len(hs), len(us), p, cmp)
    return field, hs, us, ws, qs, p, rows, spans


def exact_inputs(curve, parametrization, knots) -> ExactInputs:
    """The inputs of one value's exact zero test
    (:func:`~symnurbs.construction.exact_decision.is_zero_exactly`) made by the
    test: N(H) by the generic ``collocation`` routine, U, w, the points and the
    spans, all in RadicalField arithmetic."""
    field, hs, us, ws, qs, p, rows, spans = field_inputs(curve, parametrization, knots)
    one = field.constant(Fraction(1))
    band, _, _ = collocation(hs, us, [one] * len(ws), [()] * len(ws), p, rows, RadicalNumbers(field))
    return ExactInputs(band, us, ws, qs, p, spans, RadicalNumbers(field), RadicalNumbers(field))


def whole_curve_zeros(curve, parametrization, knots) -> dict[tuple, bool]:
    """{where: zero?} for every homogeneous control point, control point and
    span coefficient of ``curve`` (built with ``parametrization`` and ``knots``,
    method names or explicit vectors), from the exact construction of the whole
    curve.  ``where`` as :func:`observe.public_value` reads it."""
    field, hs, us, ws, qs, p, rows, spans = field_inputs(curve, parametrization, knots)
    k = construct(hs, us, ws, qs, p, rows, spans, RadicalNumbers(field))
    out = {}
    for i, row in enumerate(k.homogeneous):
        for d, x in enumerate(row):
            out[("homogeneous", i, d)] = out[("control point", i, d)] = x.is_zero()
    for s, (nums, den) in enumerate(k.pieces):
        for d, num in enumerate(nums):
            for e, x in enumerate(num):
                out[("numerator", s, d, e)] = x.is_zero()
        for e, x in enumerate(den):
            out[("denominator", s, None, e)] = x.is_zero()
    return out
