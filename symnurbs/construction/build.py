"""Building a curve: :func:`interpolate`, the entry point of the construction.

It validates the input, computes H, U and the weights (chapter 2), locates every
parameter in its knot span, checks the Schoenberg–Whitney condition and picks the
number back-end of :mod:`symnurbs.construction.values` that the path allows.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Literal, Sequence

import sympy

from ..errors import DegenerateDataError, MethodError
from ..kernel.arithmetic import interval_arithmetic
from ..kernel.interval import Interval
from ..kernel.order import compare
from ..kernel.radicals import RootBasis
from ..kernel.real import Real, fraction_of, fraction_text, to_sympy
from ..kernel.rationals import fraction, mpq
from .basis import nonempty_spans, span_polynomials
from .collocation import check_schoenberg_whitney, construct, locate_parameters
from .curve import Curve
from .decide import reversal_of
from .exact_solve import rational_construction, root_sum_construction
from .knots import KNOT_METHODS, check_knots, knot_vector
from .parameters import PARAMETRIZATIONS, check_parameters, parameter_vector
from .points import as_points, check_degree
from ..kernel.radical_field import RadicalField
from .values import (
    CertifiedNumbers,
    DeferredNumbers,
    ExactNumbers,
    forecast_guard,
    over_rationals,
    rational_band,
    rational_enclosures,
)
from .weights import weight_radicands

__all__ = ["interpolate"]





def interpolate(
    points: Sequence[Sequence],
    degree: int = 3,
    parametrization: Literal["uniform", "chord", "centripetal"] | Sequence = "uniform",
    knots: Literal["uniform", "average", "centroid"] | Sequence = "uniform",
    weights: Literal["centroid", "unit"] | Sequence = "centroid",
) -> Curve:
    """The simple clamped interpolating NURBS curve of ``degree`` through ``points``
    (thesis Def. 6, section 1.2): C(h_i) = Q_i with n+1 control points and no end
    conditions.

    ``parametrization``, ``knots`` and ``weights`` name a method of chapter 2 or
    give the values explicitly (exact numbers or strings such as ``"1/3"``).

    >>> c = interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
    >>> c.knots
    (0, 0, 0, 1/2, 1, 1, 1)
    >>> [[p.exact for p in P] for P in c.control_points]
    [[0, 0], [1/4, 9/4], [15/4, 9/4], [4, 0]]
    >>> [v.exact for v in c(sympy.Rational(1, 3))]
    [1, 2]
    """
    qs = as_points(points)
    p = _check_degree(degree, len(qs))
    if all(q == qs[0] for q in qs):
        raise DegenerateDataError(f"all {len(qs)} points are equal to [{', '.join(map(fraction_text, qs[0]))}]")
    n = len(qs) - 1

    param_name, hs = _parameters(qs, parametrization)
    knot_name, us = _knots(qs, p, knots, hs)
    weight_name, radicands = _weights(qs, weights)

    rational = all(v.is_Rational for v in hs + us)
    if rational:
        spans = nonempty_spans(us)
        hq = [fraction_of(v) for v in hs]
        uq = [fraction_of(v) for v in us]
        rows = locate_parameters(n + 1, len(us), p, spans, lambda r, j: (hq[r] > uq[j]) - (hq[r] < uq[j]))
    else:
        cmp = _exact_cmp(qs, p, parametrization, knots, hs, us)
        spans = tuple(j for j in range(len(us) - 1) if cmp.knots(j, j + 1) < 0)
        rows = locate_parameters(n + 1, len(us), p, spans, cmp)
    check_schoenberg_whitney(rows, p, lambda i: (_show(hs[i]), _show(us[i]), _show(us[i + p + 1])))

    common = (qs, p, rows, spans, radicands)
    if rational:
        space = RootBasis()
        space.classify(Fraction(1))  # class 0 is the rationals, with representative 1
        ws = [space.root(r) for r in radicands]
        wq = [w.rational_value() for w in ws]
        if all(x is not None for x in wq):
            construction = over_rationals(rational_construction(hq, uq, wq, qs, p, rows, spans), space)
            data = ExactNumbers(*common, construction=construction, weights=ws)
        else:
            band = rational_band(hq, uq, n + 1, p, rows)
            data = DeferredNumbers(
                *common,
                build=lambda: root_sum_construction(hq, uq, ws, space, qs, p, rows, spans),
                band=band,
                weights=ws,
                certified=CertifiedNumbers(
                    *common, compute=rational_enclosures(band, uq, radicands, qs, p, spans),
                    guard=lambda: forecast_guard(band, radicands, qs),
                ),
            )
    else:
        equal = radicands[0] if all(r == radicands[0] for r in radicands) else None

        def compute(prec):
            h_iv, u_iv = _enclosures(qs, p, parametrization, knots, hs, us, prec)
            w_iv = [Interval.enclose(r, prec).sqrt().sqrt() for r in radicands]
            if equal is None:
                return construct(h_iv, u_iv, w_iv, qs, p, rows, spans), w_iv
            one = Interval.enclose(1, prec)
            return construct(h_iv, u_iv, [one] * len(w_iv), qs, p, rows, spans), w_iv

        def exact_compute():
            return _field_construction(qs, p, parametrization, knots, hs, us, radicands, rows, spans, equal)

        exact_denominators = None
        if equal is None and all(v.is_Rational for v in us):
            exact_denominators = lambda: _root_sum_denominators(us, radicands, p, spans)  # noqa: E731
        data = CertifiedNumbers(*common, compute=compute, exact_compute=exact_compute, equal_weight=equal,
                                exact_denominators=exact_denominators)
        data.at(128)  # fail early on anything but precision
    data.reversal = reversal_of(
        qs, p, radicands,
        parameters=None if isinstance(parametrization, str) else hs,
        knots=None if isinstance(knots, str) else us,
    )

    return Curve(
        points=tuple(tuple(to_sympy(c) for c in q) for q in qs),
        degree=p,
        parametrization=param_name,
        knot_vector=knot_name,
        weighting=weight_name,
        parameters=hs,
        knots=us,
        _data=data,
    )


def _check_degree(degree, count: int) -> int:
    return check_degree(degree, count)


def _parameters(qs, method):
    if isinstance(method, str):
        if method not in PARAMETRIZATIONS:
            raise MethodError(
                f"unknown parametrization {method!r}; expected one of {', '.join(PARAMETRIZATIONS)}"
            )
        return method, parameter_vector(qs, method)
    return "explicit", tuple(to_sympy(h) for h in check_parameters(method, len(qs)))


def _knots(qs, p, method, hs):
    n = len(qs) - 1
    if isinstance(method, str):
        if method not in KNOT_METHODS:
            raise MethodError(f"unknown knot vector {method!r}; expected one of {', '.join(KNOT_METHODS)}")
        return method, knot_vector(qs, p, method, parameters=hs)
    return "explicit", tuple(to_sympy(u) for u in check_knots(method, n + p + 2, p))


def _weights(qs, method):
    name = method if isinstance(method, str) else "explicit"
    return name, weight_radicands(qs, method)


def _enclosures(qs, p, parametrization, knots, hs, us, prec):
    """Intervals around H and U at ``prec`` bits, computed by the same formulas as
    the exact values (explicit vectors are rational and enclosed directly)."""
    arithmetic = interval_arithmetic(prec)
    if isinstance(parametrization, str):
        h_iv = parameter_vector(qs, parametrization, arithmetic=arithmetic)
    else:
        h_iv = tuple(Interval.enclose(fraction_of(h), prec) for h in hs)
    if isinstance(knots, str):
        u_iv = knot_vector(qs, p, knots, parameters=h_iv, arithmetic=arithmetic)
    else:
        u_iv = tuple(Interval.enclose(fraction_of(u), prec) for u in us)
    return h_iv, u_iv


def _field_construction(qs, p, parametrization, knots, hs, us, radicands, rows, spans, equal):
    """The construction once in exact :class:`RadicalField` arithmetic, by the
    same formulas as the enclosures, for the values intervals cannot decide
    (with unit weights when all weights are equal, as the enclosures run)."""
    field = RadicalField()
    arithmetic = field.arithmetic()
    if isinstance(parametrization, str):
        h = parameter_vector(qs, parametrization, arithmetic=arithmetic)
    else:
        h = tuple(field.constant(fraction_of(x)) for x in hs)
    if isinstance(knots, str):
        u = knot_vector(qs, p, knots, parameters=h, arithmetic=arithmetic)
    else:
        u = tuple(field.constant(fraction_of(x)) for x in us)
    w = [field.root(r, 4) for r in radicands]
    unit = w if equal is None else [field.constant(Fraction(1))] * len(w)
    return construct(h, u, unit, qs, p, rows, spans), w


class _exact_cmp:
    """Compare h_r with u_j (a call) or u_i with u_j (:meth:`knots`) exactly:
    128-bit enclosures, computed once, decide nearly every pair; only pairs whose
    enclosures overlap (equal values, mostly) go to the exact comparison."""

    def __init__(self, qs, p, parametrization, knots, hs, us):
        self.hs, self.us = hs, us
        self.h_iv, self.u_iv = _enclosures(qs, p, parametrization, knots, hs, us, 128)

    @staticmethod
    def _decide(a: Interval, b: Interval, exact_a, exact_b) -> int:
        if a < b:
            return -1
        if a > b:
            return 1
        return compare(exact_a, exact_b)

    def __call__(self, r: int, j: int) -> int:
        return self._decide(self.h_iv[r], self.u_iv[j], self.hs[r], self.us[j])

    def knots(self, i: int, j: int) -> int:
        return self._decide(self.u_iv[i], self.u_iv[j], self.us[i], self.us[j])


def _root_sum_denominators(us, radicands, p, spans):
    """Σ N_{i,p}(u)·w_i per span, exactly, for rational knots: Q-combinations of
    the fourth-root weights (RootSums), whatever the parameters."""
    space = RootBasis()
    space.classify(Fraction(1))
    ws = [space.root(r) for r in radicands]
    u = [mpq(fraction_of(x)) for x in us]
    out = []
    for j in spans:
        polys = [[fraction(c) for c in poly] for poly in span_polynomials(u, j, p)[p]]
        terms = []
        for e in range(p + 1):
            acc = ws[0] * 0
            for poly, i in zip(polys, range(j - p, j + 1)):
                if e < len(poly) and poly[e]:
                    acc = acc + ws[i] * poly[e]
            terms.append(acc)
        out.append(tuple(terms))
    return out


def _show(value: sympy.Expr) -> str:
    if value.is_Rational:
        return fraction_text(fraction_of(value))
    return f"≈{Real.from_expr(value).decimal(6)}"
