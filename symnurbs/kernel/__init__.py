"""The number kernel: exact and certified arithmetic, with no knowledge of curves.

* :mod:`~symnurbs.kernel.interval` -- rigorous intervals at explicit precision
  (:class:`Interval`, over mpmath's outward-rounded kernels) and the one precision
  loop of certification (:func:`at_rising_precision`);
* :mod:`~symnurbs.kernel.rationals` -- the fastest exact rational type at hand
  (SymPy's ground type: gmpy2 or pure Python);
* :mod:`~symnurbs.kernel.radicals` -- exact Q-combinations of fourth roots
  (:class:`RootBasis`, :class:`RootSum`), the field of the centroid weights;
* :mod:`~symnurbs.kernel.radical_field` -- exact arithmetic in the field of the fourth
  roots of the radicands' primes, for zero decisions on irrational paths;
* :mod:`~symnurbs.kernel.sympy_build` -- SymPy values of canonical fourth-root sums,
  assembled from their parts (equal to SymPy's own construction, several times faster);
* :mod:`~symnurbs.kernel.polynomials` -- dense univariate polynomials over any ring;
* :mod:`~symnurbs.kernel.fraction_free` -- Bareiss elimination of banded integer systems;
* :mod:`~symnurbs.kernel.verified_band` -- verified enclosures of the solution of banded
  totally nonnegative systems (point solve, interval residual, bound on |A⁻¹|);
* :mod:`~symnurbs.kernel.arithmetic` -- the operations that differ between number types;
* :mod:`~symnurbs.kernel.domain` -- the number domains the construction's generic solve runs in;
* :mod:`~symnurbs.kernel.real` -- exact input numbers, certified decimals and
  :class:`Real`, the value type of every derived number (a package: ``convert`` →
  ``decimals`` → ``protocol``, what makes a Real a number → ``value``);
* :mod:`~symnurbs.kernel.decimal_text` -- correctly rounded decimal text of exact rationals;
* :mod:`~symnurbs.kernel.undecided` -- a zero out of reach (:class:`UndecidedZero`, written
  flagged) and the rounding tie inside a tight enclosure;
* :mod:`~symnurbs.kernel.form_text` -- exact text and shared enclosures of the lazy root forms;
* :mod:`~symnurbs.kernel.order` -- the exact sign of a − b for radical expressions;
* :mod:`~symnurbs.kernel.display` -- the LaTeX display protocol the output layer fills;
* :mod:`~symnurbs.kernel.notation` -- the one plain-text notation of every writer (``^``,
  the thesis's subscripts, ≈ on decimals that are not exact, fixed decimal places).

Nothing here imports from the other subpackages of symnurbs except
:mod:`symnurbs.errors`.
"""

from .interval import Interval, PrecisionTooLow
from .order import compare
from .radicals import RootBasis, RootSum
from .real import (
           Real,
           certified_decimal,
           enclose_expr,
           round_places,
           to_fraction,
           to_sympy,
)

__all__ = ["Interval", "PrecisionTooLow", "RootBasis", "RootSum", "Real", "certified_decimal", "enclose_expr",
           "round_places", "to_fraction", "to_sympy", "compare"]
