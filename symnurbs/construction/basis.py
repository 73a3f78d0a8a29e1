"""B-spline basis functions N_{i,k} by Cox–de Boor (thesis Def. 3, eq. (1)–(2)).

Every N_{i,k} is an exact piecewise polynomial: one polynomial per nonempty knot
span.  Spans are half-open [u_j, u_{j+1}), the last nonempty one closed, and the
0/0 terms of (2) that zero-length spans produce are 0 (docs/design.md, known pitfalls).
SymPy's own ``bspline_basis`` uses closed intervals and double-counts at interior
knots; this module does not.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import sympy

from ..errors import DegreeError, EvaluationError, InputError, KnotVectorError
from ..kernel import polynomials as _poly
from ..kernel.display import LatexDisplay
from ..kernel.rationals import MPQ, rational
from ..kernel.real import to_fraction
from .points import as_sequence

__all__ = ["BasisFunction", "basis_functions", "nonempty_spans", "span_polynomials", "basis_values", "u"]

#: The default variable of every function of u that symnurbs returns: a plain
#: ``Symbol('u')`` without assumptions, so that ``expr.subs(sympy.Symbol('u'), v)``
#: and ``lambdify(sympy.Symbol('u'), expr)`` work on it.  Exported as ``symnurbs.u``.
u = sympy.Symbol("u")


def variable(symbol) -> sympy.Symbol:
    """``symbol`` if it is a SymPy ``Symbol``, :data:`u` if it is None."""
    if symbol is None:
        return u
    if not isinstance(symbol, sympy.Symbol):
        raise InputError(f"symbol must be a SymPy Symbol such as sympy.Symbol('t'), got {symbol!r}")
    return symbol


def interval_piecewise(symbol: sympy.Symbol, pieces, rest) -> sympy.Expr:
    """A ``Piecewise`` of simple interval conditions.

    ``pieces`` yields (a, b, closed, expression) for consecutive nonempty spans:
    the piece holds for a <= u < b, or a <= u <= b when ``closed`` (the last span).
    Adjacent spans with the same expression become one interval, and zero
    expressions are left out and covered by one last piece ``(0, rest)`` (``rest``
    is True, or a condition such as the curve's parameter range).  So no two
    equal pieces stand side by side, and SymPy -- which joins equal neighbours'
    conditions with ``Or`` whenever it re-evaluates a ``Piecewise``, as ``diff``
    does -- never produces Ors.  Returns 0 when every piece is zero and
    ``rest`` is True.
    """
    joined: list[list] = []
    for a, b, closed, expr in pieces:
        if joined and joined[-1][3] == expr:
            joined[-1][1:3] = [b, closed]
        else:
            joined.append([a, b, closed, expr])
    branches = [(expr, sympy.And(symbol >= a, symbol <= b if closed else symbol < b))
                for a, b, closed, expr in joined if expr != 0]
    if rest is True:
        if not branches:
            return sympy.S.Zero
        branches.append((sympy.S.Zero, sympy.true))
    elif len(branches) < len(joined):
        branches.append((sympy.S.Zero, rest))
    return sympy.Piecewise(*branches, evaluate=False)


def nonempty_spans(knots: Sequence) -> tuple[int, ...]:
    """Indices j of the nonempty spans [u_j, u_{j+1}) (exact comparison)."""
    return tuple(j for j in range(len(knots) - 1) if _less(knots[j], knots[j + 1]))


def _less(a, b) -> bool:
    if isinstance(a, sympy.Expr) or isinstance(b, sympy.Expr):
        from ..kernel.order import compare

        return compare(a, b) < 0
    return a < b


def span_polynomials(knots: Sequence, j: int, degree: int) -> list[list[tuple]]:
    """The pieces on the nonempty span [u_j, u_{j+1}) of every nonzero N_{i,k}.

    ``result[k][i - (j - k)]`` is the polynomial (ascending coefficients) of
    N_{i,k} on the span, for k = 0..degree and i = j-k..j -- the triangular scheme
    of eq. (2), in which only terms with a nonzero lower-degree function appear, so
    no denominator is zero.
    """
    one = knots[j + 1] - knots[j]
    one = one / one
    zero = one - one
    levels = [[(one,)]]
    for k in range(1, degree + 1):
        lower = levels[-1]
        level = []
        for i in range(j - k, j + 1):
            poly = None
            if i >= j - k + 1:  # N_{i,k-1} is nonzero on this span
                c = one / (knots[i + k] - knots[i])
                poly = _poly.mul_linear(lower[i - (j - k + 1)], -knots[i] * c, c)
            if i + 1 <= j:  # N_{i+1,k-1} is nonzero on this span
                c = one / (knots[i + k + 1] - knots[i + 1])
                term = _poly.mul_linear(lower[i + 1 - (j - k + 1)], knots[i + k + 1] * c, -c)
                poly = term if poly is None else _poly.add(poly, term)
            level.append(poly)
        levels.append(level)
    for level in levels:
        for index, poly in enumerate(level):
            level[index] = tuple(poly) + (zero,) * (len(levels) - len(poly))
    return levels


def basis_values(knots: Sequence, j: int, degree: int, x: Any, *, at_knots: int = 0) -> list:
    """N_{j-p,p}(x), ..., N_{j,p}(x) for x in the nonempty span j, by the
    triangular algorithm of Piegl & Tiller, The NURBS Book, A2.2.

    ``at_knots`` is the number of knots u_j, u_{j-1}, ... known to equal x
    exactly; their differences are set to an exact zero so that the basis
    functions vanishing at a knot come out exactly zero in any number type.
    """
    p = degree
    zero = x * 0
    left = [zero] + [zero if r <= at_knots else x - knots[j + 1 - r] for r in range(1, p + 1)]
    right = [zero] + [knots[j + r] - x for r in range(1, p + 1)]
    values = [zero + 1]
    for r in range(1, p + 1):
        saved = zero
        for s in range(r):
            temp = values[s] / (right[s + 1] + left[r - s])
            values[s] = saved + right[s + 1] * temp
            saved = left[r - s] * temp
        values.append(saved)
    return values


@dataclass(frozen=True)
class BasisFunction(LatexDisplay):
    """N_{index,degree}: one exact polynomial per nonempty span of ``knots``.

    ``pieces`` pairs each span (start, end) with its polynomial's coefficients in
    ascending powers of u; a piece outside the support is the zero polynomial.
    """

    index: int
    degree: int
    knots: tuple[sympy.Expr, ...]
    pieces: tuple[tuple[tuple[sympy.Expr, sympy.Expr], tuple[sympy.Expr, ...]], ...]

    @property
    def spans(self) -> tuple[tuple[sympy.Expr, sympy.Expr], ...]:
        return tuple(span for span, _ in self.pieces)

    def polynomial(self, span_index: int, symbol: sympy.Symbol | None = None) -> sympy.Expr:
        """The piece on the ``span_index``-th nonempty span as an expression in
        ``symbol`` (default :data:`u`)."""
        x = variable(symbol)
        _, coefficients = self.pieces[span_index]
        return sympy.Add(*[c * x**k for k, c in enumerate(coefficients)])

    def as_piecewise(self, symbol: sympy.Symbol | None = None) -> sympy.Expr:
        """A SymPy ``Piecewise`` in ``symbol`` (default :data:`u`): one piece
        ``(polynomial, a <= u < b)`` per nonempty span of the support, the last
        span of the knot vector closed, and ``(0, True)`` last for everything else
        (0 itself for a function that vanishes everywhere)."""
        x = variable(symbol)
        last = len(self.pieces) - 1
        return interval_piecewise(
            x, ((a, b, s == last, self.polynomial(s, x)) for s, ((a, b), _) in enumerate(self.pieces)), True
        )

    def __call__(self, x) -> sympy.Expr:
        """The exact value at a number x in [u_0, u_m]."""
        x = _exact_argument(x)
        last = len(self.pieces) - 1
        for index, ((a, b), coefficients) in enumerate(self.pieces):
            if a <= x < b or (index == last and x == b):
                return sympy.expand(sum(c * x**k for k, c in enumerate(coefficients)))
        raise KnotVectorError(f"u = {x} is outside the knot range [{self.knots[0]}, {self.knots[-1]}]")

    def support(self) -> tuple[sympy.Expr, sympy.Expr]:
        return (self.knots[self.index], self.knots[self.index + self.degree + 1])

    def __repr__(self) -> str:
        return f"N[{self.index},{self.degree}]"



def basis_functions(knots: Sequence, degree: int, *, lower: bool = False):
    """The B-spline basis functions N_{i,degree}, i = 0..m-degree-1, on ``knots``.

    With ``lower=True`` returns a dict ``{k: (N_{0,k}, ..., N_{m-k-1,k})}`` for
    every k = 0..degree, as the thesis lists them in 3.3.  Knots may be numbers,
    strings such as ``"1/6"`` or exact SymPy numbers (also irrational ones).

    >>> N = basis_functions([0, 0, 0, 1, 1, 1], 2)
    >>> [f.polynomial(0) for f in N]
    [u**2 - 2*u + 1, -2*u**2 + 2*u, u**2]
    """
    if not isinstance(degree, int) or isinstance(degree, bool) or degree < 0:
        raise DegreeError(f"degree must be a non-negative integer, got {degree!r}")
    us = _exact_knots(knots)
    if len(us) < degree + 2:
        raise KnotVectorError(f"{len(us)} knots are too few for degree {degree}")
    # Rational knots run through SymPy's ground-type rationals, far cheaper than
    # SymPy numbers; the coefficients become SymPy numbers once, at the end.
    rational = all(u.is_Rational for u in us)
    work = tuple(MPQ(int(u.p), int(u.q)) for u in us) if rational else us
    convert = _converter() if rational else (lambda c: c)
    spans = nonempty_spans(work)
    if not spans:
        raise KnotVectorError("the knot vector has no nonempty span")
    m = len(us) - 1
    wanted = range(degree + 1) if lower else (degree,)
    table = {k: {} for k in wanted}  # k -> i -> {span: piece}
    for j in spans:
        levels = span_polynomials(work, j, degree)
        for k in wanted:
            for offset, poly in enumerate(levels[k]):
                table[k].setdefault(j - k + offset, {})[j] = tuple(convert(c) for c in poly)
    pairs = [(us[j], us[j + 1]) for j in spans]
    result = {}
    for k in wanted:
        zeros = (sympy.S.Zero,) * (k + 1)
        functions = []
        for i in range(m - k):
            by_span = table[k].get(i, {})
            pieces = tuple((pair, by_span.get(j, zeros)) for pair, j in zip(pairs, spans))
            functions.append(BasisFunction(i, k, us, pieces))
        result[k] = tuple(functions)
    return result if lower else result[degree]


def _exact_argument(x) -> sympy.Expr:
    """An argument u of a basis function as an exact SymPy number: SymPy numbers
    as they are, anything else through :func:`to_fraction` (never ``sympify``)."""
    if isinstance(x, sympy.Expr):
        if not x.is_number or not x.is_real:
            raise EvaluationError(f"u must be an exact real number, got {x}")
        return x
    f = to_fraction(x, what="u")
    return sympy.Rational(f.numerator, f.denominator)


def _converter():
    """MPQ -> SymPy Rational, each distinct value converted once."""
    cache: dict = {}

    def convert(c) -> sympy.Rational:
        value = cache.get(c)
        if value is None:
            value = cache[c] = rational(c)
        return value

    return convert


def _exact_knots(knots: Sequence) -> tuple[sympy.Expr, ...]:
    us = []
    for i, u in enumerate(as_sequence(knots, what="knots", error=KnotVectorError)):
        if isinstance(u, sympy.Expr):
            us.append(u)
        else:
            try:
                f = to_fraction(u, what=f"knot u_{i}")
            except ValueError as error:
                raise KnotVectorError(str(error)) from None
            us.append(sympy.Rational(f.numerator, f.denominator))
    for i in range(1, len(us)):
        if _less(us[i], us[i - 1]):
            raise KnotVectorError(f"knots must not decrease: u_{i - 1} = {us[i - 1]} > u_{i} = {us[i]}")
    return tuple(us)
