r"""LaTeX of the whole construction, in the notation of the thesis's chapter 3.

Every function returns a LaTeX string ready to paste into a math environment
(:func:`control_point_table` a ``tabular``, :func:`document` a whole document):

* :func:`parameter_vector`, :func:`knot_vector`, :func:`weights` -- vectors as
  ``H = \left(0; \frac{1}{8}; \dots\right)`` (eq. (15)–(18));
* :func:`basis_function`, :func:`rational_basis_function` -- N_{i,k} and R_{i,p}
  as ``cases`` (sections 3.3 and 3.4);
* :func:`matrix`, :func:`collocation_matrix`, :func:`collocation_system` --
  ``pmatrix`` (section 3.5); :func:`control_point_table` -- Table 1 as ``tabular``;
* :func:`coordinate_function`, :func:`coordinate_functions` -- x(u), y(u) as
  ``cases`` (eq. (20)–(21));
* :func:`document`, :func:`thesis_document` -- a standalone document whose
  sections mirror chapter 3 (it compiles with pdflatex, needing only amsmath);
* :func:`symbolic_weights` -- the construction in the symbols w_i
  (:mod:`.symbolic`), behind the option ``symbolic_weights=True``.

Fitting the page (:mod:`.layout`, :mod:`.fit`, :mod:`.matrices`): a formula is
written out while a conservative estimate of its width fits the 16 cm text;
otherwise its numbers are named and defined below it, sums broken across lines,
matrices and tables split into blocks of columns.

The core objects (``Curve``, ``SpanFunction``, ``BasisFunction``,
``RationalBasisFunction``, ``Real``) delegate their ``_latex`` printer hook and
Jupyter's ``_repr_latex_`` to :func:`to_latex`, so ``sympy.latex(obj)`` works.

Numbers.  With ``digits=None`` (the default) every number that has an exact value
is typeset exactly: rationals as ``\frac``, the fourth-root weights and their
Q-linear combinations as ``\sqrt[4]{\cdot}`` radicals.  Numbers known only as
certified decimals (downstream of chord-length or centripetal parameters, or of
centroid knots) are typeset with :data:`FALLBACK_DIGITS` decimal places.  With
``digits=k`` rationals stay exact (the thesis too writes ``\frac{2}{3}`` among its
decimals) and every irrational number is a decimal with ``k`` **decimal places**
(not significant digits: the thesis rounds to 2 places, ``2,53`` and ``69,12``),
correctly rounded (to nearest, ties to even) and certified: the value's interval
enclosure is narrowed until both of its ends round to the same decimal.  Trailing
zeros are kept, since each shown digit is proven.  A formula containing a
rounded number is written with ``\doteq`` instead of ``=``, as the thesis does.
``decimal_comma=True`` typesets ``2{,}53`` (Czech and European style) and then
separates interval ends by ``;``, as the thesis's eq. (20) does.

Forms.  ``form="factored"`` writes the thesis's form: a rational polynomial that is
a constant times a power of one linear factor as ``\frac{1}{6}(6u - 1)^3``, other
polynomials expanded in descending powers (``-108u^3 + 72u^2 - 12u + \frac{2}{3}``),
a linear one with a negative slope as ``2 - 6u``, and R_{i,p} as w_i·N_{i,p} over
the common denominator Σ_j w_j N_{j,p} (section 3.4).  ``form="expanded"`` expands
everything.

Intervals.  ``intervals="half-open"`` (default) writes the knot spans ⟨a, b) with the
last one closed ⟨a, b⟩ -- the convention the computation uses; ``"thesis"``
writes every span ⟨a, b⟩ as the thesis prints it; ``"iso"`` writes [a, b) and
[a, b].

>>> import sympy
>>> from symnurbs import basis_functions
>>> N = basis_functions([0, 0, 0, 0, 1, 1, 1, 1], 3)
>>> print(basis_function(N[0]))
N_{0,3}(u) = -(u - 1)^3, \quad u \in \langle 0, 1 \rangle
>>> number(sympy.sqrt(2), digits=3, decimal_comma=True)
'1{,}414'
"""

from __future__ import annotations

from ...kernel.display import register_latex_writer
from .document import document, thesis_document
from .formulas import *  # noqa: F401,F403
from .matrices import collocation_matrix, collocation_system, control_point_table, matrix
from .symbolic import symbolic_weights
from .typeset import FALLBACK_DIGITS, FORMS, INTERVALS

__all__ = [
    "FALLBACK_DIGITS",
    "INTERVALS",
    "FORMS",
    "number",
    "point",
    "vector",
    "interval",
    "polynomial",
    "parameter_vector",
    "knot_vector",
    "weights",
    "basis_function",
    "rational_basis_function",
    "matrix",
    "collocation_matrix",
    "collocation_system",
    "control_point_table",
    "coordinate_function",
    "coordinate_functions",
    "span_function",
    "to_latex",
    "display",
    "document",
    "thesis_document",
    "symbolic_weights",
]

#: Decimal places of numbers that have no exact value when ``digits=None``

register_latex_writer(to_latex)
