"""Input numbers made exact, and exact SymPy values enclosed.

Number policy (docs/design.md): input becomes exact -- ints and fractions as
they are, decimal strings by their decimal meaning, floats by their shortest
repr (``0.1`` is 1/10); no float enters an exact computation.  The first part
of :mod:`symnurbs.kernel.real`: it knows no :class:`~symnurbs.kernel.real.Real`.
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction
from typing import Callable

import sympy

from ...errors import InputError
from ..interval import Interval

__all__ = ["fraction_of", "to_fraction", "to_sympy", "enclose_expr"]


def fraction_of(value: sympy.Rational) -> Fraction:
    """A SymPy rational as a ``Fraction`` (both are in lowest terms: no gcd)."""
    return Fraction(int(value.p), int(value.q))


def to_fraction(value, *, what: str = "coordinate") -> Fraction:
    """Convert one input number to an exact ``Fraction``.

    >>> to_fraction("3.5"), to_fraction("7/2"), to_fraction(0.1), to_fraction(3)
    (Fraction(7, 2), Fraction(7, 2), Fraction(1, 10), Fraction(3, 1))
    """
    if isinstance(value, bool):
        raise InputError(f"{what} must be a number, got the boolean {value!r}")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InputError(f"{what} must be finite, got {value!r}")
        return Fraction(repr(value))
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise InputError(f"{what} must be finite, got {value}")
        return Fraction(value)
    if isinstance(value, sympy.Rational):
        return fraction_of(value)
    if isinstance(value, str):
        text = value.strip()
        if text.lower().lstrip("+-") in {"nan", "inf", "infinity"}:
            raise InputError(f"{what} must be finite, got {value!r}")
        try:
            return Fraction(text)
        except (ValueError, ZeroDivisionError):
            raise InputError(
                f"{what} must be a decimal or a fraction such as 7/2, got {value!r}"
            ) from None
    raise InputError(f"{what} must be a number, got {value!r} of type {type(value).__name__}")


def to_sympy(value: Fraction | int) -> sympy.Rational:
    """The SymPy rational of an exact rational."""
    if isinstance(value, int):
        return sympy.Integer(value)
    return sympy.Rational(value.numerator, value.denominator)


def enclose_expr(expr: sympy.Expr, prec: int, part: Callable[[sympy.Expr, int], Interval] | None = None) -> Interval:
    """A rigorous enclosure of a real radical expression (rationals, sums,
    products, integer powers and roots of index 2^k) at ``prec`` bits.  The
    parts of a sum, product or power are enclosed by ``part`` (this function
    itself by default; a memoised caller passes its own, so that shared
    subexpressions are enclosed once)."""
    sub = enclose_expr if part is None else part
    if expr.is_Rational:
        return Interval.enclose(fraction_of(expr), prec)
    if expr.is_Add:
        total = Interval.enclose(0, prec)
        for term in expr.args:
            total = total + sub(term, prec)
        return total
    if expr.is_Mul:
        product = Interval.enclose(1, prec)
        for factor in expr.args:
            product = product * sub(factor, prec)
        return product
    if expr.is_Pow and expr.exp.is_Rational:
        base = sub(expr.base, prec)
        p, q = int(expr.exp.p), int(expr.exp.q)
        while q % 2 == 0:
            base = base.sqrt()
            q //= 2
        if q != 1:
            raise NotImplementedError(f"cannot enclose a root of index {expr.exp.q}: {expr}")
        return base**p
    raise NotImplementedError(f"cannot enclose {expr!r}")


def exact_is_zero(expr: sympy.Expr) -> bool:
    """Whether an exact SymPy value is zero: its own assumption where SymPy
    knows it, else ``simplify``."""
    if expr.is_Rational:
        return expr == 0
    if expr.is_zero is not None:
        return bool(expr.is_zero)
    return sympy.simplify(expr) == 0


def rational_of_expr(expr: sympy.Expr) -> Fraction | None:
    """The value of an exact SymPy expression as a Fraction if it is rational;
    None if SymPy knows it is irrational, or ``simplify`` does not reduce it to
    a rational (taken as irrational)."""
    if expr.is_Rational:
        return fraction_of(expr)
    if expr.is_rational is False:
        return None
    simple = sympy.simplify(expr)
    return fraction_of(simple) if simple.is_Rational else None
