"""The exceptions symnurbs raises.

Every error a user can cause is a :class:`SymnurbsError`, itself a
:class:`ValueError`, so ``except ValueError`` catches them all.  Messages name
the problem and the offending value.
"""

__all__ = [
    "SymnurbsError",
    "MissingDependencyError",
    "InputError",
    "DegreeError",
    "MethodError",
    "DegenerateDataError",
    "ParameterError",
    "KnotVectorError",
    "WeightError",
    "SingularSystemError",
    "CertificationError",
    "FormulaSyntaxError",
    "QuantityError",
    "LatexError",
    "EvaluationError",
    "UnsupportedCurveError",
    "ClassroomError",
]


class SymnurbsError(ValueError):
    """Base class of every error symnurbs raises on bad input."""


class InputError(SymnurbsError):
    """Data points that cannot be read: empty, ragged, non-numeric, NaN, infinite,
    an unreadable file or broken JSON."""


class DegreeError(SymnurbsError):
    """A degree that is not an integer, below 1, or too high for the number of
    points (degree p needs at least p+1 points)."""


class MethodError(SymnurbsError):
    """An unknown parametrization, knot-vector or weighting method name."""


class DegenerateDataError(SymnurbsError):
    """Data for which a method is undefined: a zero chord (repeated consecutive
    points), all points equal, or a point at the centroid (zero weight)."""


class ParameterError(SymnurbsError):
    """An invalid explicit parameter vector H."""


class KnotVectorError(SymnurbsError):
    """An invalid explicit knot vector U."""


class WeightError(SymnurbsError):
    """Invalid explicit weights."""


class SingularSystemError(SymnurbsError):
    """The collocation system (5) is singular: the Schoenberg–Whitney condition
    u_i < h_i < u_{i+p+1} fails."""


class CertificationError(SymnurbsError):
    """A value could not be certified to the requested digits within the
    precision limit (it cannot be separated from zero or from a rounding tie)."""


class FormulaSyntaxError(SymnurbsError):
    """A user-typed formula that the restricted grammar does not accept."""


class QuantityError(SymnurbsError):
    """A quantity id (such as ``N[4,2]@[1/3,1/2]`` or ``matrix[chord][4][6]``) that
    is malformed or names nothing in the construction."""


class LatexError(SymnurbsError):
    """An invalid LaTeX export option: an unknown interval notation, form or
    matrix kind, or a number of decimal places out of range."""


class EvaluationError(SymnurbsError):
    """A curve evaluated where it is undefined: u outside [0, 1] or not an exact
    number, or a derivative order that is not a non-negative integer."""


class UnsupportedCurveError(SymnurbsError):
    """A curve that a function does not handle: not a :class:`~symnurbs.Curve` at
    all, a non-planar curve given to a planar-only measure (signed curvature,
    inflections), or certified-decimal coefficients where exact ones are needed."""


class MissingDependencyError(SymnurbsError):
    """An optional dependency that a function needs is not installed; the message
    names the package and the extra that installs it (``pip install 'symnurbs[cad]'``)."""


class ClassroomError(SymnurbsError):
    """An exercise that cannot be made within its bound on the answers, or a worked
    solution, an answer key or a class's answers that cannot be read or do not match."""
