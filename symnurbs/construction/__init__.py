"""The construction of the thesis's chapters 1–3, from data points to x(u), y(u).

In the order of the data flow:

* :mod:`~symnurbs.construction.points` -- the data points Q_i, exact;
* :mod:`~symnurbs.construction.parameters` -- the parameter vector H (Def. 1, 10–12);
* :mod:`~symnurbs.construction.knots` -- the knot vector U (Def. 2, 7–9);
* :mod:`~symnurbs.construction.weights` -- the centroid weights w_i (Def. 13);
* :mod:`~symnurbs.construction.basis` -- N_{i,k} by Cox–de Boor (Def. 3);
* :mod:`~symnurbs.construction.rational_basis` -- R_{i,p} (Def. 5);
* :mod:`~symnurbs.construction.collocation` -- the system (5) and its generic solution, in a
  number domain it is given (:mod:`symnurbs.kernel.domain`);
* :mod:`~symnurbs.construction.exact_solve` -- its fast exact solution on rational paths;
* :mod:`~symnurbs.construction.refs` -- :class:`~symnurbs.construction.refs.ValueRef`, where a derived value sits;
* :mod:`~symnurbs.construction.zeros` -- the one zero decision: what the construction, the data's
  structure or symmetry fixes, else the value's own exact test;
* :mod:`~symnurbs.construction.values` -- the three back-ends of a curve's numbers;
* :mod:`~symnurbs.construction.decide` -- certified values that ask the zero decision where
  enclosures cannot separate a value from zero;
* :mod:`~symnurbs.construction.symmetry` -- reversal symmetries of the data and the values they fix;
* :mod:`~symnurbs.construction.structure` -- what the data's structure fixes: affine relations,
  polynomial precision, P = Q at degree 1 with the knots at the parameters;
* :mod:`~symnurbs.construction.exact_decision` -- one value's exact zero test (a transposed banded solve);
* :mod:`~symnurbs.construction.span_function` -- :class:`SpanFunction`, the coordinate functions on a span;
* :mod:`~symnurbs.construction.curve` -- :class:`Curve` and its coordinate functions;
* :mod:`~symnurbs.construction.vector_values` -- H, U and w as :class:`Real` values for the writers;
* :mod:`~symnurbs.construction.build` -- :func:`interpolate`, the entry point;
* :mod:`~symnurbs.construction.thesis` -- the worked example of chapter 3.

It builds on :mod:`symnurbs.kernel` only.
"""

from . import thesis
from .basis import BasisFunction, basis_functions
from .build import interpolate
from .curve import Curve, SpanFunction
from .knots import KNOT_METHODS, knot_vector
from .parameters import PARAMETRIZATIONS, parameter_vector
from .rational_basis import RationalBasisFunction, rational_basis_functions
from .weights import WEIGHTINGS

__all__ = ["interpolate", "Curve", "SpanFunction", "basis_functions", "BasisFunction", "rational_basis_functions",
           "RationalBasisFunction", "parameter_vector", "knot_vector", "PARAMETRIZATIONS", "KNOT_METHODS",
           "WEIGHTINGS", "thesis"]
