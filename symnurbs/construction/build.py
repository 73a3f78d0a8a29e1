"""Building a curve: :func:`interpolate`, the entry point of the construction.

It validates the input, computes H, U and the weights (chapter 2), locates every
parameter in its knot span, checks the Schoenberg–Whitney condition and picks the
number back-end of :mod:`symnurbs.construction.values` that the path allows.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import cache, cached_property
from typing import Literal, Sequence

import sympy

from ..errors import DegenerateDataError, MethodError
from ..kernel.domain import FRACTIONS, Intervals, RadicalNumbers, RootSums
from ..kernel.root_forms import FORMS, Const, FormOrder, Undecided, enclose_forms, rational_values
from ..kernel.interval import Interval, at_rising_precision
from ..kernel.order import compare
from ..kernel.radicals import RootBasis
from ..kernel.real import Real, fraction_of, fraction_text, precisions, to_sympy
from ..kernel.rationals import fraction, mpq
from .basis import nonempty_spans, span_polynomials
from .collocation import check_schoenberg_whitney, collocation, construct, locate_parameters
from .curve import Curve
from .structure import find_structure
from .exact_decision import ExactInputs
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
from .vector_values import vector_values, weight_values
from .weights import weight_radicands
from .zeros import reversal_of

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

    param_name, h_forms = _parameters(qs, parametrization)
    knot_name, u_forms = _knots(qs, p, knots, h_forms)
    weight_name, radicands = _weights(qs, weights)
    # the exact values as Fractions where a vector is rational (all its roots in one class)
    hq, uq = rational_values(h_forms), rational_values(u_forms)
    exact = _ExactVectors(qs, p, parametrization, knots, hq, uq, h_forms, u_forms, radicands)

    rational = hq is not None and uq is not None
    if rational:
        spans = nonempty_spans(uq)
        rows = locate_parameters(n + 1, len(uq), p, spans, lambda r, j: (hq[r] > uq[j]) - (hq[r] < uq[j]))
        show = lambda i: (fraction_text(hq[i]), fraction_text(uq[i]), fraction_text(uq[i + p + 1]))  # noqa: E731
    else:
        cmp = _FormCompare(h_forms, u_forms, exact)
        spans = tuple(j for j in range(len(u_forms) - 1) if cmp.knots(j, j + 1) < 0)
        rows = locate_parameters(n + 1, len(u_forms), p, spans, cmp)
        show = lambda i: (cmp.show(cmp.h_iv[i], h_forms[i]), cmp.show(cmp.u_iv[i], u_forms[i]),  # noqa: E731
                          cmp.show(cmp.u_iv[i + p + 1], u_forms[i + p + 1]))
    check_schoenberg_whitney(rows, p, show)

    common = (qs, p, rows, spans, radicands)
    # what the zero decision reads (construction.zeros), each made on first use
    decisions = dict(
        reversal=reversal_of(qs, p, radicands, parameters=None if isinstance(parametrization, str) else hq,
                             knots=None if isinstance(knots, str) else uq),
        structure=cache(lambda: find_structure(
            qs, p, radicands, hq, uq, knots if isinstance(knots, str) else None,
            knot_enclosures=cache(lambda prec: enclose_forms(u_forms, prec)), exact_knots=lambda: exact.knots)),
    )
    if rational:
        space = RootBasis()
        space.classify(Fraction(1))  # class 0 is the rationals, with representative 1
        ws = [space.root(r) for r in radicands]
        wq = [w.rational_value() for w in ws]
        if all(x is not None for x in wq):
            construction = over_rationals(rational_construction(hq, uq, wq, qs, p, rows, spans), space)
            data = ExactNumbers(*common, construction=construction, weights=ws, **decisions)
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
                exact_inputs=cache(lambda: ExactInputs(band, uq, ws, qs, p, spans, RootSums(space), FRACTIONS)),
                **decisions,
            )
    else:
        equal = radicands[0] if all(r == radicands[0] for r in radicands) else None

        def compute(prec):
            h_iv, u_iv = _enclosures(h_forms, u_forms, prec)
            w_iv = [Interval.enclose(r, prec).sqrt().sqrt() for r in radicands]
            domain = Intervals(prec)
            if equal is None:
                return construct(h_iv, u_iv, w_iv, qs, p, rows, spans, domain), w_iv
            return construct(h_iv, u_iv, [domain.one] * len(w_iv), qs, p, rows, spans, domain), w_iv

        def exact_compute():
            hs = None if isinstance(parametrization, str) else tuple(to_sympy(h) for h in hq)
            us = None if isinstance(knots, str) else tuple(to_sympy(u) for u in uq)
            return _field_construction(qs, p, parametrization, knots, hs, us, radicands, rows, spans, equal)

        exact_denominators = None
        if equal is None and uq is not None:
            exact_denominators = lambda: _root_sum_denominators(uq, radicands, p, spans)  # noqa: E731
        data = CertifiedNumbers(
            *common, compute=compute, exact_compute=exact_compute, equal_weight=equal,
            exact_denominators=exact_denominators,
            exact_inputs=cache(lambda: _field_inputs(qs, p, parametrization, knots, hq, uq, radicands, rows, spans)),
            **decisions,
        )
        # fail early on anything but precision, at the precision 15 digits try first (kept for
        # them); a precision too low passes: the decimals raise the precision themselves
        at_rising_precision(data.at, precisions=precisions(15)[:1])

    return Curve(
        points=tuple(tuple(to_sympy(c) for c in q) for q in qs),
        degree=p,
        parametrization=param_name,
        knot_vector=knot_name,
        weighting=weight_name,
        _vectors=exact,
        _data=data,
    )


def _check_degree(degree, count: int) -> int:
    return check_degree(degree, count)


def _parameters(qs, method):
    """H as forms (:mod:`symnurbs.kernel.root_forms`): O(n) nodes, expanded
    only where an exact question needs it."""
    if isinstance(method, str):
        if method not in PARAMETRIZATIONS:
            raise MethodError(
                f"unknown parametrization {method!r}; expected one of {', '.join(PARAMETRIZATIONS)}"
            )
        return method, parameter_vector(qs, method, arithmetic=FORMS)
    return "explicit", tuple(Const(h) for h in check_parameters(method, len(qs)))


def _knots(qs, p, method, hs):
    n = len(qs) - 1
    if isinstance(method, str):
        if method not in KNOT_METHODS:
            raise MethodError(f"unknown knot vector {method!r}; expected one of {', '.join(KNOT_METHODS)}")
        return method, knot_vector(qs, p, method, parameters=hs, arithmetic=FORMS)
    return "explicit", tuple(Const(u) for u in check_knots(method, n + p + 2, p))


def _weights(qs, method):
    name = method if isinstance(method, str) else "explicit"
    return name, weight_radicands(qs, method)


def _enclosures(h_forms, u_forms, prec):
    """Intervals around H and U at ``prec`` bits, from their forms (the formulas
    of the exact values, each partial sum and total evaluated once)."""
    values = enclose_forms(tuple(h_forms) + tuple(u_forms), prec)
    return tuple(values[:len(h_forms)]), tuple(values[len(h_forms):])


def _field_vectors(qs, p, parametrization, knots, hs, us, radicands):
    """H, U and w in exact :class:`RadicalField` arithmetic, by the same formulas
    as the enclosures (explicit vectors ``hs``, ``us`` are rational)."""
    field = RadicalField()
    arithmetic = field.arithmetic()
    if isinstance(parametrization, str):
        h = parameter_vector(qs, parametrization, arithmetic=arithmetic)
    else:
        h = tuple(field.constant(x if isinstance(x, Fraction) else fraction_of(x)) for x in hs)
    if isinstance(knots, str):
        u = knot_vector(qs, p, knots, parameters=h, arithmetic=arithmetic)
    else:
        u = tuple(field.constant(x if isinstance(x, Fraction) else fraction_of(x)) for x in us)
    return field, h, u, [field.root(r, 4) for r in radicands]


def _field_construction(qs, p, parametrization, knots, hs, us, radicands, rows, spans, equal):
    """The construction once in exact :class:`RadicalField` arithmetic, for the
    values that have no zero test of their own (with unit weights when all
    weights are equal, as the enclosures run)."""
    field, h, u, w = _field_vectors(qs, p, parametrization, knots, hs, us, radicands)
    unit = w if equal is None else [field.constant(Fraction(1))] * len(w)
    return construct(h, u, unit, qs, p, rows, spans, RadicalNumbers(field)), w


def _field_inputs(qs, p, parametrization, knots, hq, uq, radicands, rows, spans) -> ExactInputs:
    """The exact inputs of one value's zero test on an irrational path: N(H), U
    and w in :class:`RadicalField` arithmetic (no solve)."""
    field, h, u, w = _field_vectors(qs, p, parametrization, knots, hq, uq, radicands)
    domain = RadicalNumbers(field)
    band, _, _ = collocation(h, u, [domain.one] * len(w), [()] * len(w), p, rows, domain)
    return ExactInputs(band, u, w, qs, p, spans, domain, domain)


class _ExactVectors:
    """H and U as exact SymPy values, built on first use (``curve.parameters``,
    ``curve.knots``): on irrational paths they have Θ(n²) terms, which the
    construction itself never needs."""

    def __init__(self, qs, p, parametrization, knots, hq, uq, h_forms, u_forms, radicands):
        self._args = (qs, p, parametrization, knots)
        self._hq, self._uq = hq, uq
        self._forms = (h_forms, u_forms, radicands)

    @cached_property
    def parameter_values(self) -> tuple[Real, ...]:
        return vector_values(self._forms[0], self._hq, lambda: self.parameters)

    @cached_property
    def knot_values(self) -> tuple[Real, ...]:
        return vector_values(self._forms[1], self._uq, lambda: self.knots)

    def weight_values(self, exact) -> tuple[Real, ...]:
        return weight_values(self._forms[2], exact)

    @cached_property
    def parameters(self) -> tuple[sympy.Expr, ...]:
        qs, _, method, _ = self._args
        if self._hq is not None:
            return tuple(to_sympy(h) for h in self._hq)
        return parameter_vector(qs, method)

    @cached_property
    def knots(self) -> tuple[sympy.Expr, ...]:
        qs, p, _, method = self._args
        if self._uq is not None:
            return tuple(to_sympy(u) for u in self._uq)
        return knot_vector(qs, p, method, parameters=self.parameters)


class _FormCompare:
    """Compare h_r with u_j (a call) or u_i with u_j (:meth:`knots`) exactly:
    128-bit enclosures, computed once, decide nearly every pair; only pairs whose
    enclosures overlap (equal values, mostly) go to the exact comparison of the
    forms (:class:`FormOrder`, no SymPy), and only what that cannot decide to
    SymPy on the exact vectors."""

    def __init__(self, h_forms, u_forms, exact: _ExactVectors):
        self.h, self.u = h_forms, u_forms
        self.exact = exact
        self.order = FormOrder()
        self.h_iv, self.u_iv = _enclosures(h_forms, u_forms, 128)
        self.h_f, self.u_f = _float_bounds(self.h_iv), _float_bounds(self.u_iv)

    def _decide(self, a: Interval, b: Interval, form_a, form_b, exact_a, exact_b, fa, fb) -> int:
        if fa[1] < fb[0]:  # floats bounding the enclosures decide the bisection's many easy pairs
            return -1
        if fa[0] > fb[1]:
            return 1
        if a < b:
            return -1
        if a > b:
            return 1
        try:
            return self.order.compare(form_a, form_b)
        except Undecided:
            return compare(exact_a(), exact_b())

    def __call__(self, r: int, j: int) -> int:
        return self._decide(self.h_iv[r], self.u_iv[j], self.h[r], self.u[j],
                            lambda: self.exact.parameters[r], lambda: self.exact.knots[j], self.h_f[r], self.u_f[j])

    def knots(self, i: int, j: int) -> int:
        return self._decide(self.u_iv[i], self.u_iv[j], self.u[i], self.u[j],
                            lambda: self.exact.knots[i], lambda: self.exact.knots[j], self.u_f[i], self.u_f[j])

    def show(self, enclosure: Interval, form) -> str:
        """A value for a message: exact when rational, else 6 certified digits."""
        q = form.rational()
        if q is not None:
            return fraction_text(q)
        low = enclosure.prec
        return "≈" + Real.certified(lambda prec: enclose_forms([form], max(prec, low))[0]).decimal(6)


def _float_bounds(intervals) -> list[tuple[float, float]]:
    """Floats below and above each interval: its rational ends rounded to
    nearest, then moved one unit outward."""
    return [(math.nextafter(float(iv.lo), -math.inf), math.nextafter(float(iv.hi), math.inf)) for iv in intervals]


def _root_sum_denominators(us, radicands, p, spans):
    """Σ N_{i,p}(u)·w_i per span, exactly, for rational knots: Q-combinations of
    the fourth-root weights (RootSums), whatever the parameters."""
    space = RootBasis()
    space.classify(Fraction(1))
    ws = [space.root(r) for r in radicands]
    u = [mpq(x) for x in us]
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
