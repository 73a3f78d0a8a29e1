"""How a number type makes a constant, a square root and a fourth root of a
rational, the three operations in which the parameter and knot vectors are
generic: :data:`EXACT` for SymPy expressions (the API's exact values);
``root_forms.FORMS`` and ``RadicalField.arithmetic`` give the lazy and the
field forms."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Callable

import sympy

__all__ = ["Arithmetic", "EXACT"]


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

