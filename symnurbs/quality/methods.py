"""The nine methods of the thesis's Table 2 under the metrics of :mod:`symnurbs.quality`.

Chapter 4 ranks its methods into three groups by an undefined "error":
very precise (≤ 6 %) 4, 6, 9; medium 1; imprecise 2, 3, 5, 7, 8.
:func:`compare_methods` builds the nine curves (knot vector × parametrization, one
set of weights), measures each, ranks the methods per metric and states how well
each ranking agrees with that grouping: Kendall's τ_b and Spearman's ρ between
the group order and the metric, and the ranks the thesis's top group occupies.
Nothing is tuned to agree.

A method without a curve is reported, never dropped, with the exception's own
message and a short :func:`failure_cause`: a singular collocation system (centroid
knots can break the Schoenberg–Whitney condition), a zero chord length (a repeated
point: chord-length and centripetal parameters undefined), all points equal, a point
at the centroid (its centroid weight is 0), coinciding centroids (centroid knots
undefined), or too few points for the degree.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

import mpmath
import sympy

from ..construction import thesis
from ..construction.build import interpolate
from ..construction.curve import Curve
from ..errors import (
    CertificationError,
    DegenerateDataError,
    DegreeError,
    SingularSystemError,
    SymnurbsError,
)
from ..kernel.interval import MAX_PRECISION, PrecisionTooLow, ladder
from ..kernel.real import Real, decimal_of_fraction, fraction_of, fraction_text
from .metrics import COEFFICIENT_BITS, Quality, measure, mpf_decimal

__all__ = [
    "Metric",
    "METRICS",
    "THESIS_GROUPS",
    "GROUP_ORDER",
    "MethodResult",
    "Agreement",
    "Comparison",
    "compare_methods",
    "measure_methods",
    "method_parts",
    "joined_comparison",
    "failure_cause",
    "comparison_to_dict",
]

#: The grouping of chapter 4, best group first.
GROUP_ORDER: tuple[str, ...] = ("very precise", "medium", "imprecise")
THESIS_GROUPS: dict[int, str] = {
    4: "very precise", 6: "very precise", 9: "very precise",
    1: "medium",
    2: "imprecise", 3: "imprecise", 5: "imprecise", 7: "imprecise", 8: "imprecise",
}


@dataclass(frozen=True)
class Metric:
    """One ranked metric: lower is better for all of them."""

    key: str
    label: str
    definition: str
    kind: str


METRICS: tuple[Metric, ...] = (
    Metric("arc_length_excess", "arc-length excess", "L_curve / L_polygon - 1", "quadrature estimate"),
    Metric("max_distance", "max distance", "max over u of the distance from C(u) to the data polygon",
           "numerical maximum"),
    Metric("mean_distance", "mean distance", "(1/L_curve) * integral of the distance to the data polygon ds",
           "quadrature estimate"),
    Metric("bending_energy", "bending energy", "integral of kappa^2 ds", "quadrature estimate"),
    Metric("inflection_excess", "extra inflections",
           "|inflections of the curve - turning-sign changes of the data polygon|", "exact or certified"),
    Metric("max_control_deviation", "max |P_i - Q_i|", "max over i of |P_i - Q_i|", "certified"),
    Metric("speed_ratio", "speed ratio", "max |C'(u)| / min |C'(u)|", "numerical extrema"),
)

#: Values closer than this, relatively, share a rank (the estimates are good to
#: far more digits; certified and integer metrics tie only when equal to this).
_TIE = mpmath.mpf(10) ** -12


@dataclass(frozen=True)
class MethodResult:
    """One method of Table 2 and its measurements (or why it has none)."""

    number: int
    knots: str
    parametrization: str
    curve: Curve | None
    quality: Quality | None
    error: str | None = None
    error_type: str | None = None
    #: why there is no curve, in short (:func:`failure_cause`); None with a curve
    cause: str | None = None

    def value(self, key: str):
        """The value ranked for metric ``key`` (an mpf or int), or None."""
        q = self.quality
        if q is None:
            return None
        if key == "inflection_excess":
            return None if q.inflections is None else _count(q.inflections.excess)
        if key == "max_control_deviation":
            return _mid(q.max_control_deviation.value)
        if key == "speed_ratio":
            return q.speed.ratio
        return getattr(q, key).value


def _mid(x: Real) -> mpmath.mpf:
    """The midpoint of an enclosure of x whose width is at most 2^-100 of |x|, at
    rising precision (x = |P_i − Q_i| of data far from 0 cancels many bits)."""
    box = None
    for prec in ladder(COEFFICIENT_BITS, MAX_PRECISION):  # not at_rising_precision: the last box answers too
        try:
            box = x.enclosure(prec)
        except PrecisionTooLow:
            continue
        if box.hi - box.lo <= max(abs(box.lo), abs(box.hi)) / 2**100:
            break
    if box is None:
        raise CertificationError(f"could not enclose a control-point deviation within {MAX_PRECISION} bits")
    mid = (box.lo + box.hi) / 2
    return mpmath.mpf(mid.numerator) / mid.denominator


@dataclass(frozen=True)
class Agreement:
    """How one metric's ranking agrees with the thesis's three groups, over the
    ``count`` methods that have a value.  τ_b and ρ are exact SymPy numbers
    (+1: the metric orders the methods as the groups do, 0: unrelated, −1: reversed);
    ``group_ranks`` gives the ranks each group's methods take.  Because the groups
    tie their members, a ranking without ties in exact group order reaches only
    ``best_tau_b`` and ``best_rho`` (√23/6 ≈ 0.799 and 2√5/5 ≈ 0.894 for all nine)."""

    count: int
    kendall_tau_b: sympy.Expr | None
    spearman_rho: sympy.Expr | None
    group_ranks: dict[str, tuple[int, ...]]
    best_tau_b: sympy.Expr | None = None
    best_rho: sympy.Expr | None = None


@dataclass(frozen=True)
class Comparison:
    points: tuple[tuple[sympy.Rational, ...], ...]
    degree: int
    weights: str
    methods: tuple[MethodResult, ...]
    ranks: dict[str, dict[int, int]]
    agreement: dict[str, Agreement]

    def method(self, number: int) -> MethodResult:
        return next(m for m in self.methods if m.number == number)


def compare_methods(points: Sequence[Sequence], degree: int = thesis.DEGREE, weights: str = "centroid") -> Comparison:
    """Build, measure and rank the nine methods of Table 2 (``thesis.METHODS``) on
    ``points`` (the thesis uses degree 3 and centroid weights)."""
    methods = measure_methods(points, degree, weights)
    curve = next((m.curve for m in methods if m.curve is not None), None)
    exact_points = curve.points if curve is not None else _exact_points(points)
    ranks = {metric.key: _ranks({m.number: m.value(metric.key) for m in methods}) for metric in METRICS}
    agreement = {key: _agreement(r) for key, r in ranks.items()}
    return Comparison(exact_points, degree, weights, methods, ranks, agreement)


def measure_methods(points: Sequence[Sequence], degree: int = thesis.DEGREE, weights: str = "centroid",
                    numbers: Sequence[int] | None = None) -> tuple[MethodResult, ...]:
    """The methods ``numbers`` of Table 2 (default all nine, in table order) built
    and measured, unranked: a part of :func:`compare_methods`, which processes can
    share (:func:`method_parts`, :func:`joined_comparison`)."""
    chosen = thesis.METHODS if numbers is None else {n: thesis.METHODS[n] for n in sorted(numbers)}
    return tuple(_build(number, knots, param, points, degree, weights) for number, (knots, param) in chosen.items())


def method_parts(methods: Sequence[MethodResult], digits: int = 6) -> list[dict]:
    """Measured methods as plain data (JSON): each one's entry of
    :func:`comparison_to_dict` without its ranks, and the exact binary values it is
    ranked by, so that :func:`joined_comparison` gives the same document."""
    return [{"entry": _method_dict(m, {}, digits),
             "values": {metric.key: _plain_value(m.value(metric.key)) for metric in METRICS}} for m in methods]


def joined_comparison(points: Sequence[Sequence], degree: int, weights: str, parts: Sequence[dict]) -> dict:
    """:func:`comparison_to_dict` of the comparison whose methods are ``parts``
    (:func:`method_parts` of :func:`measure_methods`, in any grouping): the same
    ranks, agreement and numbers, byte for byte."""
    parts = sorted(parts, key=lambda p: p["entry"]["number"])
    ranks = {metric.key: _ranks({p["entry"]["number"]: _value_of(p["values"][metric.key]) for p in parts})
             for metric in METRICS}
    agreement = {key: _agreement(r) for key, r in ranks.items()}
    return _document(_exact_points(points), degree, weights, [p["entry"] for p in parts], ranks, agreement)


def _plain_value(v):
    """A ranked value as JSON: an int, null, or an mpf's exact (sign, mantissa, exponent, bits) as strings."""
    if v is None or isinstance(v, int):
        return v
    return [str(x) for x in v._mpf_]


def _value_of(v):
    if v is None or isinstance(v, int):
        return v
    return mpmath.mp.make_mpf(tuple(int(x) for x in v))


def _exact_points(points):
    from ..construction.points import as_points

    return tuple(tuple(sympy.Rational(c.numerator, c.denominator) for c in q) for q in as_points(points))


#: failure_cause -> the JSON ``status`` of a method without a curve.
_STATUS = {"singular system": "singular", "too few points": "too_few_points"}


def failure_cause(error: SymnurbsError) -> str | None:
    """Why a method has no curve, in short, read from the error raised building it:
    ``"singular system"``, ``"zero chord length"``, ``"all points equal"``,
    ``"point at the centroid"``, ``"centroids coincide"``, ``"degenerate data"`` (any
    other :class:`DegenerateDataError`) or ``"too few points"``; None for an error
    that is not about the data (a bad degree)."""
    text = str(error)
    if isinstance(error, SingularSystemError):
        return "singular system"
    if isinstance(error, DegreeError):
        return "too few points" if "points (p+1)" in text else None
    if isinstance(error, DegenerateDataError):
        if text.startswith("zero chord"):
            return "zero chord length"
        if text.startswith("all ") and " points are equal" in text:
            return "all points equal"
        if text.startswith("zero weight"):
            return "point at the centroid"
        if "centroids T_i coincide" in text:
            return "centroids coincide"
        return "degenerate data"
    return None


def _build(number, knots, param, points, degree, weights) -> MethodResult:
    try:
        curve = interpolate(points, degree, parametrization=param, knots=knots, weights=weights)
    except (SingularSystemError, DegenerateDataError, DegreeError) as error:
        cause = failure_cause(error)
        if cause is None:  # a bad degree, not a property of the data
            raise
        return MethodResult(number, knots, param, None, None, str(error), type(error).__name__, cause)
    return MethodResult(number, knots, param, curve, measure(curve))


def _ranks(values: dict) -> dict[int, int]:
    """Competition ranks (1, 2, 2, 4, …) of {method number: value}, lower value
    first; methods without a value (None) unranked."""
    values = {n: v for n, v in values.items() if v is not None}
    order = sorted(values, key=lambda n: values[n])
    ranks: dict[int, int] = {}
    for position, number in enumerate(order):
        previous = order[position - 1] if position else None
        if previous is not None and _tied(values[previous], values[number]):
            ranks[number] = ranks[previous]
        else:
            ranks[number] = position + 1
    return ranks


def _tied(a, b) -> bool:
    """Equal integers; equal values (proven zeros are exact 0, infinities equal only
    to themselves); otherwise nonzero finite values within the relative _TIE.  The
    rule is relative, so it does not change when the data are scaled; an estimate
    that is truly 0 is made exact 0 where that is proven (traverses_polygon)."""
    if isinstance(a, int) and isinstance(b, int):
        return a == b
    if a == b:
        return True
    if not (mpmath.isfinite(a) and mpmath.isfinite(b)) or a == 0 or b == 0:
        return False
    return abs(a - b) <= _TIE * max(abs(a), abs(b))


def _agreement(ranks: dict[int, int]) -> Agreement:
    numbers = sorted(ranks)
    groups = {g: tuple(sorted(ranks[n] for n in numbers if THESIS_GROUPS[n] == g)) for g in GROUP_ORDER}
    if len(numbers) < 2:
        return Agreement(len(numbers), None, None, groups)
    x = [GROUP_ORDER.index(THESIS_GROUPS[n]) for n in numbers]
    y = [ranks[n] for n in numbers]
    ideal = [sorted(x).index(g) + x[:k].count(g) + 1 for k, g in enumerate(x)]  # group order, no ties
    return Agreement(len(numbers), _kendall_tau_b(x, y), _spearman_rho(x, y), groups,
                     _kendall_tau_b(x, ideal), _spearman_rho(x, ideal))


def _kendall_tau_b(x: Sequence[int], y: Sequence[int]) -> sympy.Expr | None:
    """τ_b = (n_c − n_d) / sqrt((n_0 − n_x)(n_0 − n_y)), exact; None if either side is all ties."""
    concordant = discordant = tied_x = tied_y = pairs = 0
    for i in range(len(x)):
        for j in range(i + 1, len(x)):
            pairs += 1
            dx, dy = x[i] - x[j], y[i] - y[j]
            tied_x += dx == 0
            tied_y += dy == 0
            if dx * dy > 0:
                concordant += 1
            elif dx * dy < 0:
                discordant += 1
    if pairs == tied_x or pairs == tied_y:
        return None
    return sympy.Integer(concordant - discordant) / sympy.sqrt((pairs - tied_x) * (pairs - tied_y))


def _average_ranks(values: Sequence[int]) -> list[Fraction]:
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [Fraction(0)] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = Fraction(i + j + 2, 2)
        i = j + 1
    return ranks


def _spearman_rho(x: Sequence[int], y: Sequence[int]) -> sympy.Expr | None:
    """ρ = Pearson correlation of the average ranks (ties share their mean rank), exact."""
    rx, ry = _average_ranks(x), _average_ranks(y)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    if sxx == 0 or syy == 0:
        return None
    q = lambda f: sympy.Rational(f.numerator, f.denominator)  # noqa: E731
    return q(sxy) / sympy.sqrt(q(sxx) * q(syy))


# -- the JSON form ---------------------------------------------------------------------


def comparison_to_dict(comparison: Comparison, digits: int = 6) -> dict:
    """The comparison as the JSON object of ``symnurbs compare --format json``:
    ``{data, metrics, thesis_groups, methods: [{number, knots, parametrization, status,
    cause, error, metrics: {...}}], rankings, agreement}``; numbers as decimal strings.
    A method without a curve has ``status`` ``"singular"``, ``"degenerate"`` or
    ``"too_few_points"``, ``cause`` (:func:`failure_cause`), the exception's message
    as ``error`` and ``metrics`` null; a method with one has status ``"ok"``."""
    return _document(comparison.points, comparison.degree, comparison.weights,
                     [_method_dict(m, {}, digits) for m in comparison.methods], comparison.ranks, comparison.agreement)


def _document(points, degree: int, weights: str, entries: list[dict], ranks, agreement) -> dict:
    """The JSON of :func:`comparison_to_dict` from the methods' entries (without
    ranks: they are put in here, last in each metric, as ``_method_dict`` would)."""
    for entry in entries:
        for key, metric in (entry["metrics"] or {}).items():
            if key in ranks:
                metric["rank"] = ranks[key].get(entry["number"])
    return {
        "data": {
            "points": [[_coordinate_text(c) for c in q] for q in points],
            "degree": degree,
            "weights": weights,
        },
        "metrics": [
            {"key": m.key, "label": m.label, "definition": m.definition, "kind": m.kind, "better": "lower"}
            for m in METRICS
        ],
        "thesis_groups": {g: [n for n in thesis.METHODS if THESIS_GROUPS[n] == g] for g in GROUP_ORDER},
        "methods": entries,
        "rankings": {key: sorted(r, key=lambda n: (r[n], n)) for key, r in ranks.items()},
        "agreement": {key: _agreement_dict(a) for key, a in agreement.items()},
    }


def _method_dict(m: MethodResult, ranks, digits: int) -> dict:
    out = {"number": m.number, "knots": m.knots, "parametrization": m.parametrization}
    if m.quality is None:
        status = _STATUS.get(m.cause, "degenerate")
        return {**out, "status": status, "cause": m.cause, "error": m.error, "metrics": None}
    q = m.quality
    estimate = lambda e: {"value": mpf_decimal(e.value, digits),  # noqa: E731
                          "error_estimate": None if e.error is None else mpf_decimal(e.error, 2),
                          "method": e.method}
    metrics = {
        "arc_length_excess": estimate(q.arc_length_excess),
        "max_distance": estimate(q.max_distance),
        "mean_distance": estimate(q.mean_distance),
        "bending_energy": estimate(q.bending_energy),
        "inflection_excess": _inflection_dict(q),
        "max_control_deviation": {
            "value": q.max_control_deviation.value.decimal(digits),
            "index": q.max_control_deviation.index,
            "certified": True,
        },
        "speed_ratio": {
            "value": mpf_decimal(q.speed.ratio, digits),
            "min_speed": mpf_decimal(q.speed.minimum, digits),
            "max_speed": mpf_decimal(q.speed.maximum, digits),
            "method": q.speed.method,
        },
        "arc_length": estimate(q.arc_length),
        "polygon_length": {"value": q.polygon_length.decimal(digits), "certified": True},
    }
    for key in metrics:
        if key in ranks:
            metrics[key]["rank"] = ranks[key].get(m.number)
    return {**out, "status": "ok", "cause": None, "error": None, "metrics": metrics}


def _inflection_dict(q: Quality) -> dict:
    f = q.inflections
    if f is None:
        return {"value": None, "curve": None, "polygon": None, "method": "not planar"}
    return {
        "value": _count(f.excess), "curve": _count(f.curve), "polygon": _count(f.polygon), "method": f.method,
        "certified": f.certified, "reason": f.reason,
        "locations": [[decimal_of_fraction(lo, 6), decimal_of_fraction(hi, 6)] for lo, hi in f.locations],
    }


def _count(n):
    """A count as a Python int (SymPy's exact root counting gives SymPy integers,
    which JSON cannot write), None as None."""
    return None if n is None else int(n)


def _agreement_dict(a: Agreement) -> dict:
    show = lambda v: None if v is None else Real.from_expr(v).decimal(3)  # noqa: E731
    return {
        "methods_ranked": a.count,
        "kendall_tau_b": show(a.kendall_tau_b),
        "kendall_tau_b_exact": None if a.kendall_tau_b is None else sympy.sstr(a.kendall_tau_b),
        "spearman_rho": show(a.spearman_rho),
        "spearman_rho_exact": None if a.spearman_rho is None else sympy.sstr(a.spearman_rho),
        "best_possible_kendall_tau_b": show(a.best_tau_b),
        "best_possible_spearman_rho": show(a.best_rho),
        "group_ranks": {g: list(r) for g, r in a.group_ranks.items()},
    }


def _coordinate_text(c) -> str:
    """An exact coordinate as text of any length (no str() of a long int)."""
    if isinstance(c, sympy.Rational):
        c = fraction_of(c)
    return fraction_text(Fraction(c))
