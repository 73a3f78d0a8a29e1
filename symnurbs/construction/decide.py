"""Exact decisions for derived values: a value whose enclosures cannot be
separated from zero is decided exactly, never left as a bound (the number policy).

The decision costs in proportion to the one value decided wherever the
construction itself fixes the value, without solving anything:

* the first span starts at u = 0, where C(0) = Q_0: the constant coefficients of
  its numerators are w_0·Q_0 and of its denominator w_0;
* data that an isometry maps onto themselves reversed fix the values of the
  self-mirrored objects (:mod:`~symnurbs.construction.symmetry`): the zeros of
  symmetric data, the middle control point on the mirror line.

A value neither fixes is decided by its own exact zero test
(:mod:`~symnurbs.construction.exact_decision`: one banded solve with Nᵀ, in
RootSums on rational paths and in
:class:`~symnurbs.kernel.radical_field.RadicalField` arithmetic on irrational
ones); only a value that has none (a derivative) goes to the exact construction
of the whole curve.
"""

from __future__ import annotations

from fractions import Fraction
from functools import cache
from typing import TYPE_CHECKING, Callable

import sympy

from ..errors import CertificationError
from ..kernel.interval import Interval, PrecisionTooLow
from ..kernel.real import (
    MAX_PRECISION, Real, UndecidedZero, certified_decimal, fraction_of, precisions, tie_of, to_sympy,
)
from ..kernel.radical_field import FieldTooLarge
from .exact_decision import is_zero_exactly
from .structure import AffineValue
from .symmetry import Reversal, find_reversal, symmetric_path
from .weights import exact_weight

if TYPE_CHECKING:
    from .values import Numbers

__all__ = ["CertifiedValue", "describe", "forced_value", "reversal_of"]

_COORDINATES = "xyz"


def describe(where: tuple | None) -> str | None:
    """The value at ``where`` in words, for a message: ``P_3.y``, ``the u^2
    coefficient of x(u)'s numerator on span 4``, …"""
    if where is None:
        return None
    kind = where[0]

    def coordinate(d):
        return _COORDINATES[d] if d < len(_COORDINATES) else f"x_{d}"

    if kind == "control point":
        return f"P_{where[1]}.{coordinate(where[2])}"
    if kind == "homogeneous":
        return f"w_{where[1]}·P_{where[1]}.{coordinate(where[2])}"
    if kind in ("numerator", "denominator"):
        _, s, d, e = where
        which = "the denominator" if d is None else f"the numerator of {coordinate(d)}(u)"
        return f"the u^{e} coefficient of {which} on span {s}"
    if kind == "derivative":
        _, s, d, x, order = where
        return f"{coordinate(d)}^({order})({x}) on span {s}"
    if kind in ("basis", "rational"):
        _, r, c = where
        return f"{'N' if kind == 'basis' else 'R'}_{c},p(h_{r})"
    return str(where)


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


def forced_value(numbers: Numbers, where: tuple) -> Real | None:
    """The exact value at ``where`` when the construction fixes it without a
    solve, else None.  ``where`` is ("homogeneous" | "control point", i, d),
    ("numerator", s, d, e), ("denominator", s, None, e) or ("derivative", s, d, x,
    order), as the number back-ends name their values."""
    kind = where[0]
    if kind in ("numerator", "denominator"):
        _, s, d, e = where
        if s == 0 and e == 0:  # C(0) = Q_0 and the first span starts at u = 0
            return _weight_times(numbers, 0, Fraction(1) if d is None else numbers.points[0][d])
    structural = _structural_value(numbers, where)
    if structural is not None:
        return structural
    reversal = getattr(numbers, "reversal", None)
    symmetry = reversal() if reversal is not None else None
    if symmetry is None:
        return None
    if kind in ("control point", "homogeneous"):
        _, i, d = where
        value = symmetry.control_point(i, d)
        if value is None:
            return None
        if kind == "control point" or value == 0:
            return Real.rational(value)
        return _weight_times(numbers, i, value)
    if kind in ("numerator", "denominator"):
        _, s, d, e = where
        if symmetry.coefficient_is_zero(s, len(numbers.spans), d, e):
            return Real.rational(0)
        return None
    if kind == "derivative":
        _, s, d, x, order = where
        # only on the middle span, which contains 1/2 inside: where 1/2 is a knot,
        # C^(k) may jump there and the symmetry only links its two one-sided values
        if (order >= 1 and x == sympy.Rational(1, 2) and 2 * s == len(numbers.spans) - 1
                and symmetry.derivative_is_zero(d, order)):
            return Real.rational(0)
    return None


def _structural_value(numbers: Numbers, where: tuple) -> Real | None:
    """The value at ``where`` where the data's structure fixes it
    (:mod:`~symnurbs.construction.structure`: affine relations, polynomial
    precision, P = Q at degree 1 with knots at the parameters), else None."""
    find = getattr(numbers, "structure", None)
    structure = find() if find is not None else None
    if structure is None:
        return None
    kind = where[0]
    if kind in ("control point", "homogeneous"):
        _, i, d = where
        value = structure.control_point(i, d)
        if value is None:
            return _linked(numbers, structure, where)
        if isinstance(value, Real):  # a blossom on irrational knots (equal weights)
            return value if kind == "control point" else _weight_real(numbers, i) * value
        if kind == "control point" or value == 0:
            return Real.rational(value)
        return _weight_times(numbers, i, value)
    if kind == "numerator":
        _, s, d, e = where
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
            return AffineValue(numbers.value_at(("denominator", s, None, e)), c)
        return _linked(numbers, structure, where)
    if kind == "derivative":
        _, s, d, x, order = where
        f = structure.numerator_polynomial(d)
        if f is not None and x.is_Rational:
            coefficients = list(f)
            for _ in range(order):
                coefficients = [k * a for k, a in enumerate(coefficients)][1:]
            q = fraction_of(x)
            return Real.rational(sum((a * q**k for k, a in enumerate(coefficients)), Fraction(0)))
        c = structure.span_constant(numbers.spans[s], d)
        if c is not None:
            return Real.rational(c if order == 0 else 0)
        return _linked(numbers, structure, where)
    return None


def _linked(numbers: Numbers, structure, where: tuple) -> Real | None:
    """A value of a coordinate that an affine relation ties to the others
    (x_d = Σ_f c_f·x_f + c_0): exact when every term is, and a·(the one other
    value) + b when one term is not; else None."""
    kind, d = where[0], where[2]
    link = structure.links.get(d)
    if link is None:
        return None
    terms, c0 = link
    if kind == "control point":
        constant = c0
    elif kind == "derivative":
        constant = c0 if where[4] == 0 else Fraction(0)
    elif kind == "numerator":  # + c_0·den_e: zero for c_0 = 0, or den_e = 0 (equal weights, e ≥ 1)
        constant = Fraction(0) if c0 == 0 or (structure.equal_weights and where[3] > 0) else None
    else:  # homogeneous: + c_0·w_i
        constant = Fraction(0) if c0 == 0 else None
    if constant is None:
        return None
    unknown = []
    for f, c in terms.items():
        value = numbers.value_at(where[:2] + (f,) + where[3:])
        q = value._rational
        if q is None:
            unknown.append((c, value))
        else:
            constant += c * q
    if not unknown:
        return Real.rational(constant)
    if len(unknown) == 1:
        return AffineValue(unknown[0][1], unknown[0][0], constant)
    return None


def _weight_real(numbers: Numbers, i: int) -> Real:
    return _weight_times(numbers, i, Fraction(1))


def _weight_times(numbers: Numbers, i: int, q: Fraction) -> Real:
    """w_i·q exactly: from the curve's canonical weight (a RootSum) where it has
    one, so that the value keeps the fast exact text of the others."""
    weights = getattr(numbers, "w", None)
    if weights is not None:
        return Real.from_root_sum(weights[i] * q)
    return Real.from_expr(sympy.sympify(exact_weight(numbers.radicands[i]) * to_sympy(q)))


class CertifiedValue(Real):
    """A certified value that decides exactly when its enclosures cannot: the
    decimals come from the interval construction as for any certified value,
    and only when an enclosure still contains zero after the precision has been
    raised a few times is the curve's exact :class:`RadicalField` construction
    consulted.  A value proven zero becomes the exact rational 0 (``exact``,
    ``is_zero``, ``"0"`` everywhere); a value proven nonzero is refined until
    its digits separate."""

    __slots__ = ("_numbers", "_exact_extract", "_where", "_undecided", "_tried")

    def __init__(self, numbers: Numbers, enclose: Callable[[int], Interval], exact_extract,
                 where: tuple | None = None):
        super().__init__(enclose=enclose)
        self._numbers = numbers
        self._exact_extract = exact_extract
        self._where = where
        self._undecided: UndecidedZero | None = None  # a decision out of reach, tried once
        self._tried = False

    def _decide(self) -> bool | None:
        """Zero exactly?  None when there is no exact construction to ask."""
        if self._zero is not None or self._tried:
            return self._zero
        self._tried = True
        inputs = self._numbers.exact_inputs
        if inputs is not None and self._where is not None:
            try:
                zero = is_zero_exactly(inputs(), self._where)
            except FieldTooLarge:
                zero = None
            if zero is not None:
                if zero:
                    self._rational = Fraction(0)
                self._zero = zero
                return zero
        exact = self._numbers.exact_construction
        if exact is None:
            return None
        value = self._exact_extract(*exact)
        if value is None:
            return None
        if value.is_zero():
            self._rational, self._zero = Fraction(0), True
        else:
            self._zero = False
        return self._zero

    def is_zero(self) -> bool | None:
        if self._zero is not None:
            return self._zero
        for count, prec in enumerate(precisions(15)):
            if count > _ZERO_TRIES:
                break
            try:
                box = self._enclose(prec)
            except PrecisionTooLow:
                continue
            if box.is_point_zero():  # an exact zero of the interval arithmetic
                self._rational, self._zero = Fraction(0), True
                return True
            if not box.contains_zero():
                self._zero = False
                return False
        return self._decide()

    def decimal(self, digits: int = 15) -> str:
        if self._rational is not None or self._zero is not None:
            return self._decimal_known(digits)
        if self._undecided is not None:
            raise self._undecided
        try:
            text = Real.decimal(self, digits)
        except UndecidedZero as error:
            if self._decide() is None:
                self._undecided = error.naming(describe(self._where))
                raise self._undecided from None
            return self._decimal_known(digits)
        if text == "0":  # only a point interval certifies "0": a proven zero
            self._rational, self._zero = Fraction(0), True
        return text

    def _equals_rational(self, t: Fraction) -> bool | None:
        """Whether the value is exactly t: the zero test of value - t."""
        inputs = self._numbers.exact_inputs
        if inputs is None or self._where is None:
            return None
        try:
            return is_zero_exactly(inputs(), self._where, offset=t)
        except FieldTooLarge:
            return None

    def _decimal_known(self, digits: int) -> str:
        if self._rational is not None or self._zero:
            return Real.decimal(self, digits)
        asked = False
        for prec in precisions(digits):  # proven nonzero: refine until the digits separate
            try:
                box = self._enclose(prec)
                text = certified_decimal(box, digits)
            except PrecisionTooLow:
                continue
            if text is not None:
                return text
            if not asked and not box.contains_zero() and box.prec >= 2 * precisions(digits)[0]:
                asked = True
                if self._on_tie(tie_of(box, digits=digits)):
                    return Real.decimal(self, digits)
        raise CertificationError(
            f"could not certify {digits} significant digits of a nonzero value within {MAX_PRECISION} bits"
        )


#: Precisions beyond the first that :meth:`CertifiedValue.is_zero` tries before deciding exactly.
_ZERO_TRIES = 2
