"""Is this value zero?  The construction's one answer (the number policy: a
zero is proven, never bounded), at the cost of the one value asked about.

A value is named by its :class:`~symnurbs.construction.refs.ValueRef`.  In the
order they are tried:

1. **Fixed by the construction** (:func:`forced_value`, no solve): the first
   span starts at u = 0, where C(0) = Q_0, so the constant coefficients of its
   numerators are w_0·Q_0 and of its denominator w_0; on a span whose p + 1
   weights are equal the denominator is that weight (the partition of unity);
2. **fixed by the data's structure** (:mod:`~symnurbs.construction.structure`,
   decided once per curve): affine relations of the data, polynomial precision,
   P = Q at degree 1 with the knots at the parameters;
3. **fixed by symmetry** (:mod:`~symnurbs.construction.symmetry`): data that an
   isometry maps onto themselves reversed fix the self-mirrored values (the
   zeros of symmetric data, the middle control point on the mirror line);
4. **the value's own exact test** (:func:`own_test`, by
   :mod:`~symnurbs.construction.exact_decision`: one banded solve with Nᵀ, in
   RootSums on rational paths and in
   :class:`~symnurbs.kernel.radical_field.RadicalField` arithmetic on irrational
   ones), asked only where enclosures keep containing zero; a derivative's test
   (:func:`derivative_is_zero`) reads its span's exact coefficients.

Nothing here builds the whole curve's exact form; a value none of these decides
is left to its back-end (:mod:`~symnurbs.construction.values`).
"""

from __future__ import annotations

from fractions import Fraction
from functools import cache
from typing import Any, Callable, Protocol, Sequence

import sympy

from ..kernel.radical_field import FieldTooLarge
from ..kernel.real import DeferredReal, Real, fraction_of, to_sympy
from .exact_decision import ExactInputs, derivative_is_zero, is_zero_exactly
from .refs import ValueRef, as_ref
from .structure import AffineValue, Structure
from .symmetry import Reversal, find_reversal, symmetric_path
from .weights import exact_weight

_POINTS, _COEFFICIENTS = ("control point", "homogeneous"), ("numerator", "denominator")

__all__ = ["CurveValues", "forced_value", "own_test", "derivative_is_zero", "reversal_of"]


class CurveValues(Protocol):
    """What the zero decision reads of a curve's number back-end."""

    points: Sequence[Sequence[Fraction]]
    degree: int
    spans: Sequence[int]
    radicands: Sequence[Fraction]
    #: the curve's reversal symmetry on first call, or None (:func:`reversal_of`)
    reversal: Callable[[], Reversal | None] | None
    #: the data's structure on first call (:func:`~symnurbs.construction.structure.find_structure`)
    structure: Callable[[], Structure | None] | None
    #: the exact inputs of one value's own test on first call, or None
    exact_inputs: Callable[[], ExactInputs] | None

    def value_at(self, ref: ValueRef) -> Real: ...


def reversal_of(points, degree: int, radicands, parameters=None, knots=None) -> Callable[[], Reversal | None]:
    """A function giving the curve's reversal symmetry once asked (then cached),
    or None: the data mirrored by an isometry, explicit ``parameters`` and
    ``knots`` (None for a method of chapter 2) and the weights mirrored exactly."""
    @cache
    def reversal() -> Reversal | None:
        if not symmetric_path(parameters, knots, radicands):
            return None
        return find_reversal(points, degree, equal_weights=all(r == radicands[0] for r in radicands))

    return reversal


def forced_value(numbers: CurveValues, where: ValueRef | tuple) -> Real | None:
    """The exact value at ``where`` when the construction, the data's structure
    or symmetry fixes it without a solve (steps 1–3 of the module docstring), else None."""
    ref = where if type(where) is ValueRef else as_ref(where)
    kind = ref.kind
    if ref.index == 0 and ref.power == 0 and kind in _COEFFICIENTS:  # C(0) = Q_0, the first span starts at 0
        d = ref.coordinate
        return _weight_times(numbers, 0, Fraction(1) if d is None else numbers.points[0][d])
    if kind == "denominator":
        constant = _constant_denominator(numbers, ref)
        if constant is not None:
            return constant
    structural = _by_structure(numbers, ref, kind)
    if structural is not None:
        return structural
    return _by_symmetry(numbers, ref, kind)


def _constant_denominator(numbers: CurveValues, ref: ValueRef) -> Real | None:
    """A denominator coefficient on a span whose p + 1 weights are equal: there
    W(u) = Σ_{i=j-p}^{j} w_i·N_{i,p}(u) = w·Σ N_{i,p}(u) = w, by the partition of
    unity, so its constant coefficient is w and every other one is 0 -- whatever the
    other spans' weights (equal weights everywhere are the special case R = N)."""
    j, p = numbers.spans[ref.index], numbers.degree
    window = numbers.radicands[j - p:j + 1]
    if any(r != window[0] for r in window):
        return None
    return _weight_times(numbers, j, Fraction(1)) if ref.power == 0 else Real.rational(0)


def own_test(numbers: CurveValues, where: ValueRef, offset: Fraction | None = None) -> bool | None:
    """Whether the value at ``where`` is zero (with ``offset`` t: equal to t), by
    its own exact test; None where it has none (no exact inputs, a derivative)
    or the field arithmetic's budget is spent."""
    inputs = numbers.exact_inputs
    if inputs is None or where is None:
        return None
    try:
        return is_zero_exactly(inputs(), where, offset)
    except FieldTooLarge:
        return None


def _by_symmetry(numbers: CurveValues, ref: ValueRef, kind: str) -> Real | None:
    reversal = numbers.reversal
    symmetry = reversal() if reversal is not None else None
    if symmetry is None:
        return None
    if kind in _POINTS:
        i = ref.index
        value = symmetry.control_point(i, ref.coordinate)
        if value is None:
            return None
        if kind == "control point" or value == 0:
            return Real.rational(value)
        return _weight_times(numbers, i, value)
    if kind in _COEFFICIENTS:
        if symmetry.coefficient_is_zero(ref.index, len(numbers.spans), ref.coordinate, ref.power):
            return Real.rational(0)
        return None
    if kind == "derivative":
        # only on the middle span, which contains 1/2 inside: where 1/2 is a knot,
        # C^(k) may jump there and the symmetry only links its two one-sided values
        if (ref.order >= 1 and ref.at == sympy.Rational(1, 2) and 2 * ref.index == len(numbers.spans) - 1
                and symmetry.derivative_is_zero(ref.coordinate, ref.order)):
            return Real.rational(0)
    return None


def _by_structure(numbers: CurveValues, ref: ValueRef, kind: str) -> Real | None:
    """The value at ``ref`` where the data's structure fixes it
    (:mod:`~symnurbs.construction.structure`: affine relations, polynomial
    precision, P = Q at degree 1 with knots at the parameters), else None."""
    find = numbers.structure
    structure = find() if find is not None else None
    if structure is None:
        return None
    d = ref.coordinate
    if kind in _POINTS:
        i = ref.index
        value = structure.control_point(i, d)
        if value is None:
            return _linked(numbers, structure, ref)
        if isinstance(value, Real):  # a blossom on irrational knots (equal weights)
            return value if kind == "control point" else _weight_real(numbers, i) * value
        if kind == "control point" or value == 0:
            return Real.rational(value)
        return _weight_times(numbers, i, value)
    if kind == "numerator":
        s, e = ref.index, ref.power
        f = structure.numerator_polynomial(d)
        if f is not None:  # equal weights: num_d = w·f on every span
            c = f[e] if e < len(f) else Fraction(0)
            return _weight_times(numbers, 0, c) if c else Real.rational(0)
        c = structure.span_constant(numbers.spans[s], d)
        if c is not None:  # num_d = c·den on this span
            if c == 0 or (structure.equal_weights and e > 0):
                return Real.rational(0)
            if structure.equal_weights:
                return _weight_times(numbers, 0, c)
            return AffineValue(numbers.value_at(ValueRef.denominator(s, e)), c)
        return _linked(numbers, structure, ref)
    if kind == "derivative":
        f = structure.numerator_polynomial(d)
        x, order = ref.at, ref.order
        if f is not None and x.is_Rational:
            coefficients = list(f)
            for _ in range(order):
                coefficients = [k * a for k, a in enumerate(coefficients)][1:]
            q = fraction_of(x)
            return Real.rational(sum((a * q**k for k, a in enumerate(coefficients)), Fraction(0)))
        c = structure.span_constant(numbers.spans[ref.index], d)
        if c is not None:
            return Real.rational(c if order == 0 else 0)
        return _linked(numbers, structure, ref)
    return None


def _linked(numbers: CurveValues, structure: Structure, ref: ValueRef) -> Real | None:
    """A value of a coordinate that an affine relation ties to the others
    (x_d = Σ_f c_f·x_f + c_0): exact when every term is, and a·(the one other
    value) + b when one term is not; else None."""
    kind = ref.kind
    link = structure.links.get(ref.coordinate)
    if link is None:
        return None
    terms, c0 = link
    constant: Fraction | None
    if kind == "control point":
        constant = c0
    elif kind == "derivative":
        constant = c0 if ref.order == 0 else Fraction(0)
    elif kind == "numerator":  # + c_0·den_e: zero for c_0 = 0, or den_e = 0 (equal weights, e ≥ 1)
        constant = Fraction(0) if c0 == 0 or (structure.equal_weights and ref.power > 0) else None
    else:  # homogeneous: + c_0·w_i
        constant = Fraction(0) if c0 == 0 else None
    if constant is None:
        return None
    unknown = []
    for f, c in terms.items():
        value = numbers.value_at(ref.with_coordinate(f))
        q = None if isinstance(value, DeferredReal) else value.fraction  # known without building anything
        if q is None:
            unknown.append((c, value))
        else:
            constant += c * q
    if not unknown:
        return Real.rational(constant)
    if len(unknown) == 1:
        return AffineValue(unknown[0][1], unknown[0][0], constant)
    return None


def _weight_real(numbers: CurveValues, i: int) -> Real:
    return _weight_times(numbers, i, Fraction(1))


def _weight_times(numbers: Any, i: int, q: Fraction) -> Real:
    """w_i·q exactly: from the curve's canonical weight (a RootSum) where it has
    one, so that the value keeps the fast exact text of the others."""
    weights = getattr(numbers, "w", None)
    if weights is not None:
        return Real.from_root_sum(weights[i] * q)
    return Real.from_expr(sympy.sympify(exact_weight(numbers.radicands[i]) * to_sympy(q)))
