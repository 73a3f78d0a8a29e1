"""The exact zero test of one derived value, at the cost of that value.

A homogeneous control point is X_i = Σ_r (N⁻¹)_{ir}·W(h_r)·Q_r with W(h) = Σ_k
N_k(h)·w_k (the system N·(D·P) = diag(W(h))·Q, section 3.5), so it needs one row
of N⁻¹, not all of the solution: y with Nᵀ·y = e_i, one banded solve (Nᵀ is
totally positive like N, so elimination without pivoting never meets a zero
pivot), and then

    X_i = Σ_k w_k · (Σ_r y_r·N_k(h_r)·Q_r),

a combination of the weights whose zero test is exact in their canonical form
(:class:`~symnurbs.kernel.radicals.RootSum` on rational paths,
:class:`~symnurbs.kernel.radical_field.RadicalNumber` on irrational ones).  A
numerator coefficient of span s is Σ_i c_i·X_i with c_i the coefficients of
N_{i,p} on the span: one solve with right-hand side c.  A control point P_i =
X_i / w_i vanishes with X_i, a denominator coefficient is Σ_i c_i·w_i (no solve),
and a matrix entry is zero exactly when N_c(h_r) is.

The number of operations is that of one banded solve, O(n·p²), whatever the
value; the whole curve's exact form (Θ(n²) terms with fourth-root weights) is
never built for a zero test.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Sequence

from ..kernel.domain import Domain
from ..kernel.polynomials import quotient_derivative
from ..kernel.radical_field import FieldTooLarge, RadicalField
from .basis import span_polynomials
from .collocation import solve_banded
from .refs import ValueRef, as_ref

__all__ = ["ExactInputs", "transposed_solve", "is_zero_exactly", "derivative_is_zero"]


@dataclass(frozen=True)
class ExactInputs:
    """The exact inputs of the value formulas: the band of N(H) as (first
    column, values) per row, the knots, the weights, the data points and the
    spans; the band and the knots in ``band_domain``, the weights in ``domain``
    (Fractions and RootSums, or RadicalNumbers for both)."""

    band: Sequence[tuple[int, Sequence[Any]]]
    knots: Sequence[Any]
    weights: Sequence[Any]
    points: Sequence[Sequence]
    degree: int
    spans: Sequence[int]
    domain: Domain
    band_domain: Domain


def transposed_solve(band: Sequence[tuple[int, Sequence[Any]]], rhs: dict[int, Any], domain: Domain) -> list:
    """y with Nᵀ·y = g for N given by its band rows and g by its nonzero entries, in ``domain``."""
    zero = domain.zero
    size = len(band)
    columns: list[list] = [[] for _ in range(size)]
    firsts = [size] * size
    for r, (lo, values) in enumerate(band):
        for k, v in enumerate(values):
            c = lo + k
            if not columns[c]:
                firsts[c] = r
            while firsts[c] + len(columns[c]) < r:  # a zero inside the column (at a repeated knot)
                columns[c].append(zero)
            columns[c].append(v)
    rows = [(firsts[c], tuple(columns[c])) for c in range(size)]
    solution = solve_banded(rows, [[rhs.get(c, zero)] for c in range(size)], domain)
    return [row[0] for row in solution]


def _span_coefficients(inputs: ExactInputs, s: int, e: int) -> dict[int, Any]:
    """{i: coefficient of u^e of N_{i,p} on span s}."""
    p, j = inputs.degree, inputs.spans[s]
    polys = span_polynomials(inputs.knots, j, p)[p]
    out = {}
    for i, poly in zip(range(j - p, j + 1), polys):
        if e < len(poly):
            out[i] = poly[e]
    return out


def is_zero_exactly(inputs: ExactInputs, where: ValueRef | tuple, offset: Fraction | None = None) -> bool | None:
    """Whether the value at ``where`` (a :class:`~symnurbs.construction.refs.ValueRef`)
    is zero, exactly; None for a kind this cannot decide (a derivative).  With
    ``offset`` t: whether the value equals the rational t (a rounding tie, say),
    by the zero test of value - t (of X_i - t·w_i for a control point P_i = X_i/w_i)."""
    ref = as_ref(where)
    kind = ref.kind
    band, w = inputs.band, inputs.weights
    domain, band_domain = inputs.domain, inputs.band_domain
    zero = domain.zero
    if kind in ("basis", "rational"):
        if offset is not None:
            return None
        r, c = ref.index, ref.power
        lo, values = band[r]
        return not (lo <= c < lo + len(values)) or band_domain.is_zero(values[c - lo])
    d = ref.coordinate
    if kind == "denominator":
        total = zero
        for i, c in _span_coefficients(inputs, ref.index, ref.power).items():
            total = total + w[i] * c
        return domain.is_zero(_minus(domain, total, offset))
    if ref.is_point:
        g = {ref.index: band_domain.one}
    elif kind == "numerator":
        g = _span_coefficients(inputs, ref.index, ref.power)
    else:
        return None
    y = transposed_solve(band, g, band_domain)
    total = zero
    for r, (lo, values) in enumerate(band):
        if band_domain.is_zero(y[r]):
            continue
        q = inputs.points[r][d]
        if not q:
            continue
        at_h = zero
        for k, v in enumerate(values):
            if not band_domain.is_zero(v):
                at_h = at_h + w[lo + k] * v
        total = total + at_h * (y[r] * q)
    if offset is not None and kind == "control point":
        return domain.is_zero(total - w[ref.index] * offset)
    return domain.is_zero(_minus(domain, total, offset))


def _minus(domain: Domain, value, t: Fraction | None):
    """value - t in ``domain``."""
    return value - domain.convert(t) if t else value


def derivative_is_zero(numerator, denominator, x, order: int) -> bool | None:
    """Whether d^k/du^k (numerator/denominator) vanishes at the rational x, for
    coefficients that are :class:`~symnurbs.kernel.radicals.RootSum` values: by
    Leibniz's rule in :class:`~symnurbs.kernel.radical_field.RadicalField`
    arithmetic (None past its budget)."""
    field = RadicalField()

    def lift(value):
        total = field.constant(Fraction(0))
        reps = value.basis.representatives
        for k, n in value.numerators.items():
            total = total + field.root(reps[k], 4) * n
        return total * Fraction(1, value.denominator)

    try:
        value = quotient_derivative([lift(c) for c in numerator], [lift(c) for c in denominator],
                                    field.constant(Fraction(x)), order)
    except FieldTooLarge:
        return None
    return value.is_zero()
