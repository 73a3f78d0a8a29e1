r"""The construction with the weights as symbols w_0, …, w_n, the thesis's form.

The system (5) is solved as N·(D·P) = diag(N·w)·Q (docs/design.md): with
N = N(H) the B-spline collocation matrix, D = diag(w).  Its right-hand side is
linear in the weights, Σ_j w_j·(N_{·j} ∘ Q), so the homogeneous control points are

    w_k·P_k = Σ_j c_{kj} w_j,   c_{·j} = N⁻¹ (N_{·j} ∘ Q),

with rational c_{kj} when the parameters H and the knots U are rational (uniform
parameters with uniform or averaging knots).  The numerators Σ_k N_{k,p}(u)·w_k·P_k
and the denominator Σ_k N_{k,p}(u)·w_k of x(u), y(u) are then polynomials in u whose
coefficients are linear forms in the weights with rational coefficients.

Where H or U is irrational (chord-length or centripetal parameters, centroid knots)
the c_{kj} are not rational; :func:`symbolic_weights` refuses those curves with an
:class:`~symnurbs.errors.UnsupportedCurveError` (the rational basis R_{i,p} needs
only rational knots).

>>> import symnurbs
>>> s = symbolic_weights(symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2))
>>> s.homogeneous[1][0]
3*w_0/16 + 3*w_1/4 - 3*w_2/4 + w_3/16
>>> s.control_points[0][0].subs(s.values)
0
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property

import sympy

from ...construction.basis import u as U, basis_functions
from ...construction.collocation import solve_banded
from ...kernel.domain import EX
from ...construction.curve import Curve
from ...errors import UnsupportedCurveError

__all__ = ["weight_symbol", "symbolic_weights", "SymbolicCurve", "SymbolicRational", "symbolic_rational_basis"]


def weight_symbol(i: int) -> sympy.Symbol:
    """w_i as a positive SymPy symbol."""
    return sympy.Symbol(f"w_{i}", positive=True)


def _rational(value) -> sympy.Rational:
    r = sympy.nsimplify(value) if not isinstance(value, sympy.Basic) else value
    if not r.is_Rational:
        raise UnsupportedCurveError(f"expected a rational number, got {value!r}")
    return r


def _q(value) -> Fraction:
    r = _rational(value)
    return Fraction(int(r.p), int(r.q))


@dataclass(frozen=True)
class SymbolicRational:
    """R_{i,p} with symbolic weights: per nonempty span the numerator and the
    denominator as ascending coefficients, linear forms in w_0 … w_n."""

    index: int
    degree: int
    weight: sympy.Symbol
    pieces: tuple  # ((a, b), numerator coefficients, denominator coefficients)


def _rational_pieces(knots, degree: int, symbols) -> list[SymbolicRational]:
    if not all(sympy.sympify(u).is_Rational for u in knots):
        raise UnsupportedCurveError(
            "symbolic weights need rational knots (uniform knots, or averaging knots on uniform parameters); "
            "these knots are irrational, so the coefficients of Σ w_j N_j would not be rational")
    functions = basis_functions(knots, degree)
    spans = functions[0].spans
    denominators = []
    for s in range(len(spans)):
        coefficients = [sum((sympy.sympify(f.pieces[s][1][k]) * w for f, w in zip(functions, symbols)
                             if k < len(f.pieces[s][1])), sympy.Integer(0)) for k in range(degree + 1)]
        denominators.append(tuple(sympy.expand(c) for c in coefficients))
    out = []
    for f, w in zip(functions, symbols):
        pieces = tuple((span, tuple(sympy.expand(sympy.sympify(c) * w) for c in cs), denominators[s])
                       for s, (span, cs) in enumerate(f.pieces))
        out.append(SymbolicRational(f.index, f.degree, w, pieces))
    return out


def symbolic_rational_basis(knots, degree: int) -> list[SymbolicRational]:
    """R_{i,p}(u) = w_i N_{i,p}(u) / Σ_j w_j N_{j,p}(u) on rational ``knots``, the weights symbols."""
    knots = tuple(sympy.sympify(u) for u in knots)
    size = len(knots) - degree - 1
    return _rational_pieces(knots, degree, [weight_symbol(i) for i in range(size)])


class SymbolicCurve:
    """A curve's construction in the symbols w_i, with their values beside them:
    every expression ``e`` here equals the curve's number ``e.subs(values)``."""

    def __init__(self, curve: Curve):
        if not (all(h.is_Rational for h in curve.parameters) and all(u.is_Rational for u in curve.knots)):
            raise UnsupportedCurveError(
                f"symbolic weights need rational parameters and knots; {curve.parametrization} parameters with "
                f"{curve.knot_vector} knots are irrational, so w_i·P_i = Σ c_ij w_j would have irrational c_ij. "
                "Use uniform parameters with uniform or average knots, or write the weights as numbers")
        self.curve = curve
        size = len(curve.points)
        #: w_0 … w_n
        self.symbols = tuple(weight_symbol(i) for i in range(size))
        #: {w_i: its exact value}
        self.values = {w: v for w, v in zip(self.symbols, curve.weights)}

    @cached_property
    def coefficients(self) -> list[list[list[Fraction]]]:
        """c[d][k][j]: w_k·P_{k,d} = Σ_j c[d][k][j]·w_j (solving N·X = N_{·j} ∘ Q_d)."""
        curve = self.curve
        size, dim = len(curve.points), curve.dimension
        matrix = [[_q(e.exact) for e in row] for row in curve.basis_matrix]
        rows = []
        for r in matrix:
            nonzero = [j for j, x in enumerate(r) if x != 0]
            rows.append((nonzero[0], r[nonzero[0]:nonzero[-1] + 1]))
        points = [[_q(c) for c in q] for q in curve.points]
        rhs = [[matrix[i][j] * points[i][d] for d in range(dim) for j in range(size)] for i in range(size)]
        x = solve_banded(rows, rhs, EX)
        return [[[x[k][d * size + j] for j in range(size)] for k in range(size)] for d in range(dim)]

    def _form(self, coefficients) -> sympy.Expr:
        return sympy.Add(*[sympy.Rational(c.numerator, c.denominator) * w
                           for c, w in zip(coefficients, self.symbols) if c])

    @cached_property
    def homogeneous(self) -> tuple[tuple[sympy.Expr, ...], ...]:
        """w_i·P_i, each coordinate Σ_j c_ij w_j."""
        c = self.coefficients
        return tuple(tuple(self._form(c[d][k]) for d in range(len(c))) for k in range(len(self.symbols)))

    @cached_property
    def control_points(self) -> tuple[tuple[sympy.Expr, ...], ...]:
        """P_i = (Σ_j c_ij w_j) / w_i."""
        return tuple(tuple(x / w for x in row) for row, w in zip(self.homogeneous, self.symbols))

    @cached_property
    def rational_basis(self) -> list[SymbolicRational]:
        return _rational_pieces(self.curve.knots, self.curve.degree, self.symbols)

    @cached_property
    def coordinates(self) -> tuple:
        """Per nonempty span: ((a, b), [numerator coefficients per coordinate], denominator
        coefficients), ascending powers of u, linear forms in the weights."""
        out = []
        p = self.curve.degree
        functions = basis_functions(self.curve.knots, p)
        dim = self.curve.dimension
        for s, span in enumerate(functions[0].spans):
            polys = [[sympy.sympify(c) for c in f.pieces[s][1]] + [0] * (p + 1 - len(f.pieces[s][1])) for f in functions]
            den = tuple(sympy.expand(sum((poly[k] * w for poly, w in zip(polys, self.symbols)), sympy.Integer(0)))
                        for k in range(p + 1))
            nums = [tuple(sympy.expand(sum((poly[k] * h[d] for poly, h in zip(polys, self.homogeneous)), sympy.Integer(0)))
                          for k in range(p + 1)) for d in range(dim)]
            out.append((span, nums, den))
        return tuple(out)

    def coordinate_functions(self) -> tuple[list[tuple[tuple, sympy.Expr]], dict]:
        """(per coordinate, the pieces ((a, b), N(u)/D(u)) as SymPy expressions in u
        and the w_i, {w_i: value}) -- the expressions and the substitution beside them."""
        pieces = [[(span, sympy.Add(*[c * U**k for k, c in enumerate(nums[d])])
                    / sympy.Add(*[c * U**k for k, c in enumerate(den)])) for span, nums, den in self.coordinates]
                  for d in range(self.curve.dimension)]
        return pieces, dict(self.values)


def symbolic_weights(curve: Curve) -> SymbolicCurve:
    """The curve's homogeneous control points, control points, rational basis and
    coordinate functions in the symbols w_i, with ``.values`` the substitution
    {w_i: value}; :class:`UnsupportedCurveError` on irrational parameters or knots."""
    return SymbolicCurve(curve)
