"""Exact input numbers, certified decimals, and the :class:`Real` value type.

Number policy (docs/design.md): input becomes exact (ints and fractions as they are,
decimal strings by their decimal meaning, floats by their shortest repr); an
irrational result is either an exact SymPy expression or a *certified decimal*,
computed in interval arithmetic at a precision raised until every printed digit is
proven.  Decimals are correctly rounded (to nearest, ties to even).

The parts import in one direction, each only from the ones before it:

* :mod:`~symnurbs.kernel.real.convert` -- input made exact (``to_fraction``), SymPy
  rationals and Fractions, enclosures of exact SymPy values (``enclose_expr``);
* :mod:`~symnurbs.kernel.real.decimals` -- the decimals every point of an enclosure
  rounds to, and the working precisions certification climbs;
* :mod:`~symnurbs.kernel.real.protocol` -- what makes a Real a number: arithmetic,
  proven order, ``hash`` consistent with ``==``, ``_sympy_``;
* :mod:`~symnurbs.kernel.real.value` -- :class:`Real` and :class:`DeferredReal`
  (exact, built on first use), ``as_real``.
"""

from ..decimal_text import (  # noqa: F401  (the decimal text of exact rationals; _floor_log10 for the tests)
    _floor_log10, decimal_of_fraction, format_decimal, fraction_text, int_text, round_places, round_significant,
)
from ..interval import MAX_PRECISION
from ..undecided import UndecidedZero, power_above, tie_of, undecided_decimal, undecided_text
from .convert import enclose_expr, fraction_of, to_fraction, to_sympy
from .decimals import certified_decimal, certified_places, precisions
from .protocol import CertifiedOnlyError
from .value import DeferredReal, Real, as_real

__all__ = [
    "fraction_of",
    "as_real",
    "to_fraction",
    "to_sympy",
    "round_significant",
    "format_decimal",
    "round_places",
    "certified_decimal",
    "certified_places",
    "precisions",
    "enclose_expr",
    "int_text",
    "fraction_text",
    "decimal_of_fraction",
    "Real",
    "DeferredReal",
    "CertifiedOnlyError",
    "UndecidedZero",
    "undecided_decimal",
    "undecided_text",
    "tie_of",
    "power_above",
    "MAX_PRECISION",
]
