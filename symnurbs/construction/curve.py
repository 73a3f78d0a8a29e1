"""The interpolating curve C(u) = Σ R_{i,p}(u) P_i (thesis Def. 6, eq. (4)) and its
exact coordinate functions (section 3.6, eq. (20)–(21)), one
:class:`~symnurbs.construction.span_function.SpanFunction` per nonempty span.

A :class:`Curve` is immutable and holds the construction's inputs as exact SymPy
numbers; its derived numbers come from one of the back-ends of
:mod:`symnurbs.construction.values`.  :func:`symnurbs.interpolate`
(:mod:`symnurbs.construction.build`) makes one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

import sympy

from ..errors import CertificationError, EvaluationError, UnsupportedCurveError
from ..kernel.display import LatexDisplay
from ..kernel.domain import EX
from ..kernel.order import compare
from ..kernel.real import Real, to_fraction, to_sympy
from .basis import basis_functions, interval_piecewise, variable
from .collocation import construct
from .span_function import SpanFunction
from .weights import centroid, exact_weight

if TYPE_CHECKING:
    from .values import Numbers

__all__ = ["Curve", "SpanFunction", "register_export"]


#: Curve methods a higher layer provides: symnurbs.io.export registers to_geomdl,
#: to_scipy, to_rhino and to_dxf when it is imported (``import symnurbs`` imports it).
_EXPORTS: dict = {}


def register_export(name: str, function) -> None:
    """Make ``curve.<name>(*args)`` call ``function(curve, *args)``."""
    _EXPORTS[name] = function


def _export(curve, name: str, *args):
    if name not in _EXPORTS:
        raise UnsupportedCurveError(f"curve.{name}() is provided by symnurbs.io.export: import it first")
    return _EXPORTS[name](curve, *args)


@dataclass(frozen=True, eq=False)
class Curve(LatexDisplay):
    """A simple clamped interpolating NURBS curve through ``points`` (immutable).

    Build it with :func:`interpolate`.  ``parameters``, ``knots`` and ``weights``
    are exact SymPy numbers, built on first use (the construction decides orders
    and spans without them); derived values (``control_points``, the collocation
    matrices, the coefficients of :meth:`coordinates`) are :class:`Real`\\ s, exact
    where the path is rational and certified decimals otherwise.
    """

    points: tuple[tuple[sympy.Rational, ...], ...]
    degree: int
    parametrization: str
    knot_vector: str
    weighting: str
    #: gives ``parameters`` and ``knots`` (attributes computed on first use)
    _vectors: Any = field(repr=False)
    _data: "Numbers" = field(repr=False)

    @property
    def parameters(self) -> tuple[sympy.Expr, ...]:
        """H as exact SymPy numbers."""
        return self._vectors.parameters

    @property
    def knots(self) -> tuple[sympy.Expr, ...]:
        """U as exact SymPy numbers."""
        return self._vectors.knots

    @property
    def parameter_values(self) -> tuple[Real, ...]:
        """H as :class:`Real`\\ s (:mod:`~symnurbs.construction.vector_values`): certified
        decimals from shared enclosures and exact text without SymPy, the values
        every writer reads; ``.exact`` is ``parameters[i]``."""
        return self._vectors.parameter_values

    @property
    def knot_values(self) -> tuple[Real, ...]:
        """U as :class:`Real`\\ s, as :attr:`parameter_values`."""
        return self._vectors.knot_values

    @cached_property
    def weight_values(self) -> tuple[Real, ...]:
        """w as :class:`Real`\\ s, as :attr:`parameter_values`."""
        return self._vectors.weight_values(lambda: self.weights)

    @property
    def span_values(self) -> tuple[tuple[Real, Real], ...]:
        """The ends of each nonempty span (those of :meth:`coordinates`) as :class:`Real`\\ s."""
        u = self.knot_values
        return tuple((u[j], u[j + 1]) for j in self._data.spans)

    @cached_property
    def weights(self) -> tuple[sympy.Expr, ...]:
        """w_i as exact SymPy numbers, r_i^(1/4) (built on first use: SymPy
        factors each radicand to simplify the root, which the construction
        itself never needs)."""
        return tuple(exact_weight(r) for r in self._data.radicands)

    # -- shape -------------------------------------------------------------
    @property
    def dimension(self) -> int:
        return len(self.points[0])

    @property
    def is_exact(self) -> bool:
        """True when every derived number is exact (rational H and U)."""
        return self._data.exact

    @property
    def spans(self) -> tuple[tuple[sympy.Expr, sympy.Expr], ...]:
        return tuple((self.knots[j], self.knots[j + 1]) for j in self._data.spans)

    @property
    def centroid(self) -> tuple[sympy.Rational, ...]:
        """T of eq. (13)."""
        return tuple(to_sympy(c) for c in centroid(self._data.points))

    # -- control points and matrices ---------------------------------------
    @cached_property
    def control_points(self) -> tuple[tuple[Real, ...], ...]:
        n = len(self.points) - 1
        return tuple(
            tuple(self._data.control_point(i, d) for d in range(self.dimension)) for i in range(n + 1)
        )

    @cached_property
    def homogeneous_control_points(self) -> tuple[tuple[Real, ...], ...]:
        """w_i·P_i, linear in the weights."""
        n = len(self.points) - 1
        return tuple(
            tuple(self._data.homogeneous(i, d) for d in range(self.dimension)) for i in range(n + 1)
        )

    @cached_property
    def basis_matrix(self) -> tuple[tuple[Real, ...], ...]:
        """N(H) = [N_{j,p}(h_i)], row i = parameter, column j = basis function."""
        size = len(self.points)
        return tuple(tuple(self._data.basis_entry(r, c) for c in range(size)) for r in range(size))

    @cached_property
    def rational_matrix(self) -> tuple[tuple[Real, ...], ...]:
        """R(H) = [R_{j,p}(h_i)], the matrix of the system (5) as in section 3.5."""
        size = len(self.points)
        return tuple(tuple(self._data.rational_entry(r, c) for c in range(size)) for r in range(size))

    # -- functions ---------------------------------------------------------
    def coordinates(self) -> tuple[SpanFunction, ...]:
        """Per nonempty span, the coordinate functions as numerator and denominator
        polynomials (eq. (20)–(21))."""
        knots = lambda j: (self.knots[j], self.knots[j + 1])  # noqa: E731
        return self._data.coordinates(tuple((lambda j=j: knots(j)) for j in self._data.spans))

    def basis(self, degree: int | None = None):
        """The B-spline basis N_{i,k} on this curve's knots (k = the curve's degree
        unless given)."""
        return basis_functions(self.knots, self.degree if degree is None else degree)

    def rational_basis(self):
        """The rational basis functions R_{i,p} (Def. 5, eq. (3))."""
        from .rational_basis import rational_basis_functions

        return rational_basis_functions(self.knots, self.degree, self.weights)

    def as_piecewise(self, symbol: sympy.Symbol | None = None) -> tuple[sympy.Expr, ...]:
        """x(u), y(u)(, z(u)) as SymPy ``Piecewise`` functions of ``symbol``
        (default :data:`symnurbs.u`), one per coordinate.

        Each has one piece ``(numerator/denominator, a <= u < b)`` per nonempty
        span (the last one closed, b = 1); a coordinate that is identically zero on
        some spans has instead one last piece ``(0, (u >= 0) & (u <= 1))``.  Outside
        [0, 1] the curve is undefined (SymPy gives ``nan``).  The pieces are exact:
        on rational H and U rationals and fourth-root sums.  Where H or U is
        irrational the coefficients are certified decimals only and this raises
        :class:`CertificationError`; ``exact_control_points()`` gives exact control
        points there, ``coordinates()`` the certified coefficients.
        """
        x = variable(symbol)
        if not self.is_exact:
            raise CertificationError(
                f"{self!r}: the coefficients of x(u) are certified decimals only (irrational H or U), so there is "
                "no exact Piecewise; use coordinates() for the certified coefficients or exact_control_points() "
                "for exact control points"
            )
        return self._piecewise(x, [piece.expressions(x) for piece in self.coordinates()])

    def _piecewise(self, x: sympy.Symbol, pieces: list) -> tuple[sympy.Expr, ...]:
        """One ``Piecewise`` per coordinate from the expressions on each span."""
        spans = self.spans
        last = len(spans) - 1
        rest = sympy.And(x >= self.knots[0], x <= self.knots[-1])
        return tuple(
            interval_piecewise(x, ((a, b, s == last, pieces[s][d]) for s, (a, b) in enumerate(spans)), rest)
            for d in range(self.dimension)
        )

    def __call__(self, u) -> tuple:
        """C(u) at an exact u in [0, 1] (a tuple of :class:`Real`), or, for a SymPy
        ``Symbol`` u, :meth:`as_piecewise` in it."""
        if isinstance(u, sympy.Symbol):
            return self.as_piecewise(u)
        return self.derivative(u, 0)

    def derivative(self, u, order: int = 1) -> tuple[Real, ...]:
        """The ``order``-th derivative C^(order)(u) at an exact u (one-sided from the
        right at interior knots, from the left at u = 1); for a SymPy ``Symbol`` u the
        derivatives of :meth:`as_piecewise`."""
        if not isinstance(order, int) or order < 0:
            raise EvaluationError(f"derivative order must be a non-negative integer, got {order!r}")
        if isinstance(u, sympy.Symbol):
            self.as_piecewise(u)  # the error on certified-only curves
            return self._piecewise(u, [tuple(sympy.diff(e, u, order) for e in piece.expressions(u))
                                       for piece in self.coordinates()])
        if isinstance(u, sympy.Expr) and not u.is_number:
            raise EvaluationError(f"u must be an exact number or a SymPy Symbol, got {u}")
        x = u if isinstance(u, sympy.Expr) else to_sympy(to_fraction(u, what="u"))
        if compare(x, 0) < 0 or compare(x, 1) > 0:
            raise EvaluationError(f"u must lie in [0, 1], got {u}")
        s = self._locate(x)
        return tuple(self._data.derivative_at(s, d, x, order) for d in range(self.dimension))

    def _locate(self, x) -> int:
        spans = self._data.spans
        for s, j in enumerate(spans):
            if compare(x, self.knots[j + 1]) < 0:
                return s
        return len(spans) - 1

    def to_geomdl(self):
        """A geomdl ``NURBS.Curve`` (extra ``interop``): :func:`symnurbs.io.export.to_geomdl`."""
        return _export(self, "to_geomdl")

    def to_scipy(self):
        """A SciPy ``BSpline`` of (w·P, w) and the division (extra ``interop``):
        :func:`symnurbs.io.export.to_scipy`."""
        return _export(self, "to_scipy")

    def to_rhino(self):
        """A ``rhino3dm.NurbsCurve`` (extra ``cad``): :func:`symnurbs.io.export.to_rhino`."""
        return _export(self, "to_rhino")

    def to_dxf(self, name: str = "curve"):
        """An ezdxf document with one SPLINE entity on layer ``name`` (extra ``cad``):
        :func:`symnurbs.io.export.to_dxf`."""
        return _export(self, "to_dxf", name)

    def exact_control_points(self) -> tuple[tuple[sympy.Expr, ...], ...]:
        """The control points as exact SymPy expressions on any path.

        On rational H and U this is ``control_points``' exact values.  Otherwise
        the same banded construction runs on SymPy's radical expressions: exact,
        but the expressions grow quickly with the number of points and are slow to
        simplify -- the certified decimals of ``control_points`` are the fast way.
        """
        if self.is_exact:
            return tuple(tuple(c.exact for c in p) for p in self.control_points)
        data = self._data
        construction = construct(
            self.parameters, self.knots, list(self.weights), data.points, self.degree, data.rows, data.spans, EX
        )
        n = len(self.points) - 1
        return tuple(
            self.points[i] if i in (0, n) else tuple(x / self.weights[i] for x in construction.homogeneous[i])
            for i in range(n + 1)
        )

    def __repr__(self) -> str:
        kind = "exact" if self.is_exact else "certified"
        return (
            f"Curve(degree={self.degree}, points={len(self.points)}, dimension={self.dimension}, "
            f"parametrization={self.parametrization!r}, knot_vector={self.knot_vector!r}, "
            f"weighting={self.weighting!r}, {kind})"
        )
