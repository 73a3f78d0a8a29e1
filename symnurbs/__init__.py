"""symnurbs: exact interpolating NURBS curves with SymPy.

>>> import symnurbs
>>> curve = symnurbs.interpolate(symnurbs.thesis.POINTS, degree=3)
>>> curve.knots
(0, 0, 0, 0, 1/6, 1/3, 1/2, 2/3, 5/6, 1, 1, 1, 1)
"""

from . import errors
from .basis import BasisFunction, basis_functions
from .curve import Curve, SpanFunction, interpolate
from .errors import SymnurbsError
from .knots import knot_vector
from .numbers import Real
from .parametrization import parameter_vector
from .rational import RationalBasisFunction, rational_basis_functions
from . import thesis

__all__ = [
    "interpolate",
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
]

__version__ = "0.1.0"
