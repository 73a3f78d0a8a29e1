"""Exact order comparison of real radical expressions.

Rationals compare directly.  Otherwise rigorous enclosures are compared at rising
precision; two values whose enclosures still overlap at the highest precision are
equal exactly when SymPy proves their difference zero.  Equal parameters and
knots are common (consecutive equal chords make an averaging knot equal to a
parameter), so once the first enclosure fails to separate them, the numerator of
the difference is expanded: 0 there is a proof in milliseconds; ``simplify``
stays the last resort.
"""

from __future__ import annotations

import sympy

from .interval import at_rising_precision, ladder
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
    # equal values are common (equal chords): after the first precision, prove it before raising it
    sign = at_rising_precision(lambda prec: enclose_expr(difference, prec).sign(), precisions=_PRECISIONS,
                               decide=lambda: 0 if _vanishes_expanded(difference) else None, decide_after=1)
    if sign is not None:
        return sign
    if sympy.simplify(difference) == 0:
        return 0
    raise ArithmeticError(f"cannot decide the sign of {difference}")


def _vanishes_expanded(difference: sympy.Expr) -> bool:
    """True when the numerator of ``difference`` expands to 0: a proof of zero
    (expansion is an identity) that costs milliseconds where ``simplify`` takes
    seconds.  Parameters and knots are quotients of sums of roots over one
    common denominator (the chord-length total L), so equal ones -- averaging
    knots equal to a parameter when consecutive chords are equal -- cancel term
    by term in the numerator.  False proves nothing; the caller goes on."""
    numerator, _ = difference.as_numer_denom()
    return sympy.expand(numerator) == 0
