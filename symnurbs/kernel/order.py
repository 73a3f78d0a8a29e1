"""Exact order comparison of real radical expressions.

Rationals compare directly.  Otherwise rigorous enclosures are compared at rising
precision; two values whose enclosures still overlap at the highest precision are
equal exactly when SymPy proves their difference zero (for the sums of roots that
parameters and knots are made of, automatic simplification already merges equal
terms, so this last step is rare).
"""

from __future__ import annotations

import sympy

from .interval import PrecisionTooLow, ladder
from .real import enclose_expr

__all__ = ["compare"]

_PRECISIONS = ladder(64, 4096, factor=4)


def compare(a, b) -> int:
    """-1, 0 or +1 as a < b, a = b or a > b, decided exactly."""
    a, b = sympy.sympify(a), sympy.sympify(b)
    if a.is_Rational and b.is_Rational:
        return int(bool(a > b)) - int(bool(a < b))
    difference = a - b
    if difference.is_Rational:
        return int(bool(difference > 0)) - int(bool(difference < 0))
    for prec in _PRECISIONS:
        try:
            sign = enclose_expr(difference, prec).sign()
        except PrecisionTooLow:
            continue
        if sign is not None:
            return sign
    if sympy.simplify(difference) == 0:
        return 0
    raise ArithmeticError(f"cannot decide the sign of {difference}")
