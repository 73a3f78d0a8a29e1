"""symnurbs: exact interpolating NURBS curves with SymPy.

>>> import symnurbs
>>> curve = symnurbs.interpolate(symnurbs.thesis.POINTS, degree=3)
>>> curve.knots
(0, 0, 0, 0, 1/6, 1/3, 1/2, 2/3, 5/6, 1, 1, 1, 1)

The package is layered; each layer imports only the ones before it:

1. :mod:`symnurbs.kernel` -- exact rationals, radicals, intervals, polynomials,
   banded solvers and :class:`Real`;
2. :mod:`symnurbs.construction` -- chapters 1–3, from points to x(u), y(u);
3. :mod:`symnurbs.checking` (hand derivations, the errata report) and
   :mod:`symnurbs.quality` (chapter 4);
4. :mod:`symnurbs.io` -- data files, text, JSON, LaTeX, figures, the numeric evaluator;
5. :mod:`symnurbs.cli` -- the command line.

:mod:`symnurbs.errors` sits beneath them all.  ``docs/design.md`` describes the
layers, the data flow and the number policy.
"""

from . import errors
from .checking.explain import Derivation, explain
from .construction import thesis
from .construction.basis import BasisFunction, basis_functions, u
from .construction.build import interpolate
from .construction.curve import Curve, SpanFunction
from .construction.knots import knot_vector
from .construction.parameters import parameter_vector
from .construction.rational_basis import RationalBasisFunction, rational_basis_functions
from .errors import SymnurbsError
from .io import export as _export  # noqa: F401  (registers curve.to_geomdl(), to_scipy(), to_rhino(), to_dxf())
from .io import latex as _latex_writer  # noqa: F401  (registers the LaTeX display hooks)
from .kernel.real import Real
from .web.widget import explore
from .version import __version__ as __version__


__all__ = [
    "u",
    "interpolate",
    "explain",
    "Derivation",
    "basis_functions",
    "rational_basis_functions",
    "parameter_vector",
    "knot_vector",
    "Curve",
    "SpanFunction",
    "BasisFunction",
    "RationalBasisFunction",
    "Real",
    "SymnurbsError",
    "errors",
    "thesis",
    "explore",
]

