"""The few operations that differ between the number types the construction runs
on: exact SymPy expressions (the API's exact values), ``Fraction`` (the fast
rational path) and :class:`~symnurbs._interval.Interval` (certified decimals)."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Callable

import sympy

from .interval import Interval

__all__ = ["Arithmetic", "EXACT", "interval_arithmetic"]


@dataclass(frozen=True)
class Arithmetic:
    """How to make a constant and a square root of a rational in one number type."""

    constant: Callable[[Fraction], Any]
    sqrt: Callable[[Fraction], Any]
    root4: Callable[[Fraction], Any]


def _sympy_constant(q: Fraction) -> sympy.Rational:
    return sympy.Rational(q.numerator, q.denominator)


EXACT = Arithmetic(
    constant=_sympy_constant,
    sqrt=lambda q: sympy.sqrt(_sympy_constant(q)),
    root4=lambda q: sympy.Pow(_sympy_constant(q), sympy.Rational(1, 4)),
)


def interval_arithmetic(prec: int) -> Arithmetic:
    return Arithmetic(
        constant=lambda q: Interval.enclose(q, prec),
        sqrt=lambda q: Interval.enclose(q, prec).sqrt(),
        root4=lambda q: Interval.enclose(q, prec).sqrt().sqrt(),
    )
