"""Values that the structure of the data fixes exactly, whatever enclosures say.

Three facts of the construction, each decided once on the data by exact
rational linear algebra (never searched for value by value):

* **Affine relations.**  When every Q_i satisfies a·Q + b = 0, so does every
  control point and the curve itself, with any weights: the rows of R(H) sum to
  1 (Σ_j R_{j,p} = 1), so do those of R(H)⁻¹, and P = R(H)⁻¹·Q makes each P_i
  an affine combination of the data; C(u) = Σ R_i(u)·P_i is one of the P_i.
  In homogeneous form a·(w_i·P_i) + b·w_i = 0 and a·num(u) + b·den(u) = 0.  The
  relations of the data are the null space of [Q | 1]; reduced, each fixes one
  coordinate (the last it involves) as an affine function of the others:
  ``constants`` (a coordinate constant on the data: x_d = c) and ``links``
  (x_d = Σ_f c_f·x_f + c_0: collinear and coplanar points).
* **Polynomial precision.**  With equal weights the curve is a plain B-spline,
  and the spline space of degree p contains every polynomial of degree ≤ p;
  interpolation is unique (Schoenberg–Whitney holds), so a coordinate whose data
  are x_i = f(h_i) for a polynomial f of degree ≤ p (decided exactly: rational
  parameters, Newton's divided differences on p+1 of them, checked on all) *is*
  f.  Its numerator coefficients on every span are w·f's coefficients and its
  control points follow by blossoming (Marsden's identity):
  P_i = Σ_k f_k·e_k(u_{i+1}, …, u_{i+p}) / C(p, k), e_k the elementary
  symmetric polynomials of the knots.
* **Collocation at the knots.**  At degree 1 with the knots at the parameters
  (averaging knots, or explicit ones equal to the parameters), N(H) = I and
  R(H) = I for any weights: P = Q.  A span whose p+1 control points have
  coordinate d equal to one exact c then has num_d = c·den there: the y of a
  horizontal segment.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Callable, Sequence

import sympy

from ..errors import CertificationError
from ..kernel.interval import Interval, at_rising_precision
from ..kernel.order import compare
from ..kernel.real import DeferredReal, Real, UndecidedZero, certified_decimal, precisions
from .symmetry import _gauss_jordan

__all__ = ["Structure", "AffineValue", "find_structure", "affine_relations", "polynomial_fit", "blossom"]


def affine_relations(points: Sequence[Sequence[Fraction]]):
    """(constants, links) of the affine relations every point satisfies:
    ``constants[d] = c`` for x_d = c; ``links[d] = ({f: c_f}, c_0)`` for
    x_d = Σ_f c_f·x_f + c_0 over coordinates f that no relation fixes."""
    D = len(points[0])
    # the relations of a growing set of points that spans the data affinely: a
    # point that satisfies them all lies in the span (integer dot products); one
    # that does not joins the set, at most D times.  Data of full rank stop at the
    # first D+1 affinely independent points.
    spanning = [0]
    relations = _null_space(points, spanning, D)
    for i in range(1, len(points)):
        if not relations:
            return {}, {}
        if not all(_satisfies(points[i], r) for r in relations):
            spanning.append(i)
            relations = _null_space(points, spanning, D)
    if not relations:
        return {}, {}
    # the null space of [Q | 1] on them, columns in reverse order of the
    # coordinates, so that each relation fixes the last coordinate it involves
    order = list(reversed(range(D))) + [D]
    system = [[Fraction(points[i][c]) if c < D else Fraction(1) for c in order] for i in spanning]
    pivots = _gauss_jordan(system, D + 1)
    free = [k for k in range(D + 1) if k not in pivots]
    # basis of the null space: one vector per free column, in the reordered columns
    relations = []
    for f in free:
        v = [Fraction(0)] * (D + 1)
        v[f] = Fraction(1)
        for r, c in enumerate(pivots):
            v[c] = -system[r][f]
        relations.append(v)
    if not relations:
        return {}, {}
    reduced = [row[:] for row in relations]
    rel_pivots = _gauss_jordan(reduced, D + 1)
    constants, links = {}, {}
    for r, c in enumerate(rel_pivots):
        row = reduced[r]
        if c == D:  # 1 = 0: impossible for a relation of points
            continue
        d = order[c]
        terms = {order[k]: -row[k] for k in range(D) if k != c and row[k]}
        const = -row[D]
        if terms:
            links[d] = (terms, const)
        else:
            constants[d] = const
    return constants, links


def _null_space(points, spanning, D) -> list[tuple[int, ...]]:
    """Integer vectors (a_0, …, a_{D-1}, b) spanning the relations Σ a_d·x_d + b = 0
    of the points ``spanning``."""
    system = [[Fraction(points[i][c]) for c in range(D)] + [Fraction(1)] for i in spanning]
    pivots = _gauss_jordan(system, D + 1)
    out = []
    for f in (k for k in range(D + 1) if k not in pivots):
        v = [Fraction(0)] * (D + 1)
        v[f] = Fraction(1)
        for r, c in enumerate(pivots):
            v[c] = -system[r][f]
        scale = math.lcm(*(x.denominator for x in v))
        out.append(tuple(int(x * scale) for x in v))
    return out


def _satisfies(q, relation) -> bool:
    """Σ a_d·q_d + b = 0, in integers (times the lcm of q's denominators)."""
    dens = [x.denominator for x in q]
    scale = math.lcm(*dens) if any(d != 1 for d in dens) else 1
    total = relation[-1] * scale
    for a, x, d in zip(relation, q, dens):
        if a:
            total += a * x.numerator * (scale // d)
    return total == 0


def polynomial_fit(hs: Sequence[Fraction], values: Sequence[Fraction], degree: int) -> tuple[Fraction, ...] | None:
    """The coefficients (ascending) of the polynomial f of degree ≤ ``degree``
    with f(h_i) = values_i for every i, or None: Newton's divided differences on
    the first degree+1 parameters (distinct), checked on every point."""
    k = min(degree, len(hs) - 1)
    xs, table = list(hs[:k + 1]), [Fraction(v) for v in values[:k + 1]]
    if len(set(xs)) < len(xs):
        return None
    newton = [table[0]]
    for level in range(1, k + 1):
        table = [(table[i + 1] - table[i]) / (xs[i + level] - xs[i]) for i in range(len(table) - 1)]
        newton.append(table[0])
    # Horner on the Newton form n_0 + (u - x_0)(n_1 + (u - x_1)(…)), in the monomial basis
    coefficients = [newton[k]]
    for level in range(k - 1, -1, -1):
        shifted = [Fraction(0)] + coefficients  # times u
        coefficients = [s - xs[level] * c for s, c in zip(shifted, coefficients + [Fraction(0)])]
        coefficients[0] += newton[level]
    common = math.lcm(*(c.denominator for c in coefficients))
    scaled = [int(c * common) for c in coefficients]  # f = Σ scaled_e·u^e / common
    for h, v in zip(hs, values):  # common·b^k·f(a/b) = Σ scaled_e·a^e·b^(k-e), by Horner in integers
        a, b = h.numerator, h.denominator
        acc, power = scaled[k], 1
        for e in range(k - 1, -1, -1):
            power *= b
            acc = acc * a + scaled[e] * power
        if acc * v.denominator != common * power * v.numerator:
            return None
    while len(coefficients) > 1 and coefficients[-1] == 0:
        coefficients.pop()
    return tuple(coefficients)


def blossom(coefficients: Sequence, knots: Sequence, one) -> Any:
    """Marsden's identity: the blossom of f = Σ f_k u^k at the p knots,
    Σ_k f_k·e_k(knots)/C(p, k), in the knots' number type (``one`` its 1)."""
    p = len(knots)
    e = [one] + [one * 0] * p  # elementary symmetric polynomials, built knot by knot
    for t in knots:
        for k in range(p, 0, -1):
            e[k] = e[k] + e[k - 1] * t
    total = one * 0
    for k, c in enumerate(coefficients):
        if c:
            total = total + e[k] * (Fraction(c) / math.comb(p, k))
    return total


@dataclass
class Structure:
    """What the data's structure fixes for a curve of ``degree`` through
    ``points`` (see the module docstring)."""

    points: tuple
    degree: int
    equal_weights: bool
    identity: bool
    constants: dict
    links: dict
    polynomials: dict
    rational_knots: tuple | None
    knot_enclosures: Callable[[int], Sequence[Interval]] | None = None
    exact_knots: Callable[[], Sequence[sympy.Expr]] | None = None
    _blossoms: dict = field(default_factory=dict)

    def control_point(self, i: int, d: int):
        """P_{i,d} as a Fraction, a Real (a blossom on irrational knots), or None."""
        if self.identity:
            return self.points[i][d]
        if d in self.constants:
            return self.constants[d]
        if d in self.polynomials:
            return self._blossom(i, d)
        return None

    def control_point_rational(self, i: int, d: int) -> Fraction | None:
        value = self.control_point(i, d)
        if isinstance(value, Real):
            return value.fraction
        return value

    def _blossom(self, i: int, d: int):
        key = (i, d)
        if key not in self._blossoms:
            f, p = self.polynomials[d], self.degree
            if self.rational_knots is not None:
                value = blossom(f, self.rational_knots[i + 1:i + p + 1], Fraction(1))
            else:
                def enclose(prec, i=i):
                    return blossom(f, self.knot_enclosures(prec)[i + 1:i + p + 1], Interval.enclose(1, prec))

                def exact(i=i):
                    return sympy.expand(blossom(f, self.exact_knots()[i + 1:i + p + 1], sympy.Integer(1)))

                value = BlossomValue(exact, enclose) if len(f) > 1 else Real.rational(f[0])
                if value.fraction is not None:
                    value = value.fraction
            self._blossoms[key] = value
        return self._blossoms[key]

    def span_constant(self, span_index: int, d: int) -> Fraction | None:
        """c when coordinate d of the p+1 control points of the span starting at
        knot ``span_index`` is exactly c for each (then num_d = c·den there)."""
        if d in self.constants:
            return self.constants[d]
        values = [self.control_point_rational(i, d) for i in range(span_index - self.degree, span_index + 1)]
        if values[0] is not None and all(v == values[0] for v in values):
            return values[0]
        return None

    def numerator_polynomial(self, d: int) -> tuple[Fraction, ...] | None:
        """f with num_d = w·f on every span (equal weights only)."""
        if d in self.polynomials:
            return self.polynomials[d]
        if self.equal_weights and d in self.constants:
            return (self.constants[d],)
        return None


def find_structure(points, degree: int, radicands, hq, uq, knot_method, *, knot_enclosures=None,
                   exact_knots=None) -> Structure:
    """The structure of the data (:class:`Structure`): ``hq``, ``uq`` the
    parameters and knots as Fractions, or None where irrational; ``knot_method``
    the knot method's name (None for explicit knots)."""
    equal = all(r == radicands[0] for r in radicands)
    constants, links = affine_relations(points)
    identity = False
    if degree == 1:
        if knot_method == "average":
            identity = True  # u_{j+1} = h_j: N(H) = I
        elif hq is not None and uq is not None:
            identity = all(uq[j + 1] == hq[j] for j in range(1, len(hq) - 1))
    polynomials = {}
    if equal and hq is not None:
        for d in range(len(points[0])):
            if d in constants:
                continue
            f = polynomial_fit(hq, [q[d] for q in points], degree)
            if f is not None:
                polynomials[d] = f
    return Structure(tuple(points), degree, equal, identity, constants, links, polynomials,
                     tuple(uq) if uq is not None else None, knot_enclosures, exact_knots)


class BlossomValue(Real):
    """A control point by blossoming on irrational knots: certified decimals from
    the knots' enclosures; the exact SymPy value (``.exact``, from the exact
    knots, Θ(n²) terms on long curves) only on request, so that writers treat
    it as the certified value it was (``exact_text`` None); where enclosures
    cannot separate it from zero, :func:`~symnurbs.kernel.order.compare`
    decides on the exact value."""

    __slots__ = ()

    def __init__(self, exact: Callable[[], sympy.Expr], enclose: Callable[[int], Interval]):
        super().__init__(exact_fn=exact, enclose=enclose)

    @property
    def is_exact(self) -> bool:
        return self.fraction is not None

    def exact_text(self) -> str | None:
        return super().exact_text() if self.fraction is not None else None

    def is_zero(self) -> bool | None:
        if self.known_zero is None:
            self.settle(zero=at_rising_precision(
                lambda prec: None if self.enclosure(prec).contains_zero() else False,
                precisions=precisions(15)[:2], decide=lambda: compare(self.exact, 0) == 0))
        return self.known_zero

    def decimal(self, digits: int = 15) -> str:
        try:
            return Real.decimal(self, digits)
        except UndecidedZero:
            if not self.is_zero():
                raise
            return "0"


class AffineValue(Real):
    """a·base + b for rationals a ≠ 0 and b: a value a relation of the data ties
    to another (``base``), enclosed through it and decided through it: zero
    exactly when base is (b = 0) or when base equals -b/a (its own exact
    equality test, where it has one)."""

    __slots__ = ("_base", "_a", "_b")

    def __init__(self, base: Real, a: Fraction, b: Fraction = Fraction(0)):
        super().__init__(enclose=lambda prec: base.enclosure(prec) * Interval.enclose(a, prec)
                         + Interval.enclose(b, prec))
        self._base, self._a, self._b = base, Fraction(a), Fraction(b)

    def _known(self) -> Fraction | None:
        """The rational value, once the base's is known (without building anything)."""
        if self.fraction is None:
            base = self._base
            if isinstance(base, DeferredReal):  # its exact form, if built
                q = base.fraction if base.is_built else None
            else:
                q = base.fraction
            if q is not None:
                self.settle(rational=self._a * q + self._b)
        return self.fraction

    @property
    def exact(self) -> sympy.Expr | None:
        if self._known() is not None:
            return super().exact
        e = self._base.exact
        if e is None:
            return None
        return sympy.Rational(self._a.numerator, self._a.denominator) * e + sympy.Rational(
            self._b.numerator, self._b.denominator)

    @property
    def is_exact(self) -> bool:
        return self._known() is not None or self._base.is_exact

    def exact_text(self) -> str | None:
        if self._known() is not None:
            return super().exact_text()
        text = self._base.exact_text()
        if text is None:
            return None
        return f"({self._a})*({text})" + (f" + ({self._b})" if self._b else "")

    def is_zero(self) -> bool | None:
        if self.known_zero is None and self._known() is None:
            if self._b == 0:
                zero = self._base.is_zero()
            else:
                zero = self._base._equals_rational(-self._b / self._a)
            self.settle(zero=zero)
        return self.known_zero

    def _equals_rational(self, t: Fraction) -> bool | None:
        return self._base._equals_rational((t - self._b) / self._a)

    def decimal(self, digits: int = 15) -> str:
        if self._known() is not None or self.known_zero:
            return Real.decimal(self, digits)
        try:
            return Real.decimal(self, digits)
        except CertificationError as error:
            if not hasattr(error, "bound") or self.is_zero() is None:
                raise
        if self._known() is not None or self.known_zero:
            return Real.decimal(self, digits)
        return at_rising_precision(  # proven nonzero: refine until the digits separate
            lambda prec: certified_decimal(self.enclosure(prec), digits), precisions=precisions(digits),
            what=f"{digits} significant digits of a nonzero value")

    def decimal_places(self, places: int) -> str:
        self._known()
        return Real.decimal_places(self, places)
