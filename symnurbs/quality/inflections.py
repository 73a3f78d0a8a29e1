"""Inflections of a planar curve, counted with certainty (a metric of chapter 4).

An inflection is a sign change of the curvature numerator D = x'y'' − y'x'' (per
span, D/W³ with W the denominator).  Signs are decided exactly where the path is
rational and otherwise on certified enclosures, by Bernstein subdivision at rising
precision; across knots the one-sided signs are combined, respecting curvature
continuity.  The data polygon's own turning changes are the reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..construction.basis import u as U
from ..construction.curve import Curve
from ..construction.points import as_points
from ..errors import InputError, UnsupportedCurveError
from ..kernel import polynomials
from ..kernel.interval import Interval, PrecisionTooLow, at_rising_precision, ladder
from ..kernel.order import compare
from ..kernel.real import enclose_expr, fraction_of
from .numeric_form import determinant_polynomial, enclose, exponent2, length_exponent, speed_polynomial

__all__ = ["Inflections", "inflections", "polygon_turning_changes", "curvature_numerators", "curvature_expressions",
           "traverses_polygon"]



#: Working precisions, in bits, that the certified inflection count tries in turn.
_INFLECTION_BITS = ladder(128, 1024)


_MAX_DEPTH = 48


@dataclass(frozen=True)
class Inflections:
    """Sign changes of the signed curvature of a planar curve, against the
    turning-sign changes of its data polygon.

    ``curve`` is ``None`` when the count could not be proven (``reason`` says
    why).  ``locations`` are isolating intervals ``(lo, hi)`` of the parameter u,
    one per sign change (a sign change across a knot is the point interval there).
    """

    curve: int | None
    polygon: int
    method: str
    locations: tuple[tuple[Fraction, Fraction], ...] = ()
    reason: str | None = None

    @property
    def excess(self) -> int | None:
        """|curve − polygon|: how far the curve's count is from the polygon's."""
        return None if self.curve is None else abs(self.curve - self.polygon)

    @property
    def certified(self) -> bool:
        return self.curve is not None


def polygon_turning_changes(points) -> int:
    """The sign changes of the turning of the data polygon: the sign of
    (Q_i − Q_{i−1}) × (Q_{i+1} − Q_i) at each interior vertex, zeros skipped.  Exact."""
    points = as_points(points)
    if len(points[0]) != 2:
        raise InputError(
            f"the turning of a polygon is defined for planar points, these have {len(points[0])} coordinates"
        )
    signs = []
    for a, b, c in zip(points, points[1:], points[2:]):
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if cross != 0:
            signs.append(1 if cross > 0 else -1)
    return sum(1 for s, t in zip(signs, signs[1:]) if s != t)


def _exact_pieces(curve: Curve):
    """Per span: (span, numerators, denominator) with exact coefficients -- ``Fraction``s
    when all are rational (fast exact arithmetic), else SymPy numbers."""
    out = []
    for f in curve.coordinates():
        values = f.denominator + tuple(c for n in f.numerators for c in n)
        convert = (lambda c: c.fraction) if all(c.is_rational for c in values) else (lambda c: c.exact)
        out.append((f.span, [tuple(convert(c) for c in n) for n in f.numerators], tuple(convert(c) for c in f.denominator)))
    return out


def _to_sympy(c):
    return sympy.Rational(c.numerator, c.denominator) if isinstance(c, Fraction) else c


def curvature_numerators(curve: Curve) -> tuple[tuple[tuple, tuple], ...]:
    """Per span, ``(span, D)``: the coefficients (ascending, exact SymPy) of
    D(u) = det(P, P', P'') with P = (N_x, N_y, W) from eq. (20)–(21).  Since
    x'y'' − y'x'' = D/W³ and W = Σ N_{i,p} w_i > 0, the signed curvature has the
    sign of D.  Exact planar curves only.

    With rational coefficients (unit weights) these are rationals; with centroid
    weights they are left as unexpanded sums of products of fourth roots
    (``sympy.expand`` makes them canonical, slowly: products of fourth roots of
    different radicands multiply the terms)."""
    _check_planar_exact(curve, "curvature_numerators")
    return tuple(
        (span, tuple(_to_sympy(c) for c in determinant_polynomial(nums, den)))
        for span, nums, den in _exact_pieces(curve)
    )


def curvature_expressions(curve: Curve, u: sympy.Symbol = U) -> tuple[tuple[tuple, sympy.Expr], ...]:
    """Per span, ``(span, κ(u))``: the exact signed curvature of a planar exact curve,

        κ = (x'y'' − y'x'') / (x'² + y'²)^(3/2) = D·W³ / A^(3/2),

    with D = det(P, P', P''), A = (N_x'W − N_xW')² + (N_y'W − N_yW')², all
    polynomials in u with the exact coefficients of eq. (20)–(21) (see
    :func:`curvature_numerators` on their form)."""
    _check_planar_exact(curve, "curvature_expressions")
    out = []
    for span, nums, den in _exact_pieces(curve):
        if all(isinstance(c, Fraction) for c in den):
            poly = lambda cs: sympy.Add(*[_to_sympy(c) * u**k for k, c in enumerate(cs)])  # noqa: E731
            a = speed_polynomial(nums, den)
            d = determinant_polynomial(nums, den)
            kappa = poly(d) * poly(den) ** 3 / poly(a) ** sympy.Rational(3, 2)
        else:
            # fourth-root coefficients: keep N_x, N_y, W whole, products of their
            # coefficients would multiply the radicals out
            poly = lambda cs: sympy.Add(*[c * u**k for k, c in enumerate(cs)])  # noqa: E731
            x, y, w = (poly(cs) for cs in (*nums, den))
            dx, dy, dw = (poly(polynomials.derivative(cs)) for cs in (*nums, den))
            ddx, ddy, ddw = (poly(polynomials.derivative(polynomials.derivative(cs))) for cs in (*nums, den))
            # unevaluated: SymPy's automatic simplification would query assumptions of
            # the large coefficients at every step (seconds per span)
            mul = lambda *f: sympy.Mul(*f, evaluate=False)  # noqa: E731
            add = lambda *t: sympy.Add(*t, evaluate=False)  # noqa: E731
            neg = lambda e: mul(-1, e)  # noqa: E731
            minor = lambda a, b, c, e: add(mul(a, b), neg(mul(c, e)))  # noqa: E731
            d = add(mul(x, minor(dy, ddw, dw, ddy)), neg(mul(y, minor(dx, ddw, dw, ddx))),
                    mul(w, minor(dx, ddy, dy, ddx)))
            a = add(sympy.Pow(minor(dx, w, x, dw), 2, evaluate=False), sympy.Pow(minor(dy, w, y, dw), 2, evaluate=False))
            kappa = mul(d, sympy.Pow(w, 3, evaluate=False), sympy.Pow(a, sympy.Rational(-3, 2), evaluate=False))
        out.append((span, kappa))
    return tuple(out)


def require_curve(curve, what: str, *, also: tuple[type, ...] = ()) -> None:
    """:class:`UnsupportedCurveError` unless ``curve`` is a :class:`Curve` (or one of
    the types ``also``); ``what`` names the function."""
    if not isinstance(curve, (Curve, *also)):
        shown = repr(curve)
        shown = shown if len(shown) <= 60 else shown[:57] + "..."
        raise UnsupportedCurveError(
            f"{what} needs a Curve (from symnurbs.interpolate), got {shown} of type {type(curve).__name__}"
        )


def _check_planar_exact(curve: Curve, what: str) -> None:
    require_curve(curve, what)
    if curve.dimension != 2:
        raise UnsupportedCurveError(
            f"{what}: signed curvature is defined for planar curves, this one has dimension {curve.dimension}"
        )
    if not curve.is_exact:
        raise UnsupportedCurveError(
            f"{what}: this curve's coefficients are certified decimals, not exact (irrational H or U)"
        )


class _Undecided(ArithmeticError):
    pass


def inflections(curve: Curve) -> Inflections | None:
    """The number of inflections of a planar curve: sign changes of its signed
    curvature along u ∈ [0, 1] (spans where the curve is straight skipped), against
    :func:`polygon_turning_changes` of the data.  ``None`` for non-planar curves.

    Per span the sign of κ is that of the polynomial D (:func:`curvature_numerators`).
    With rational coefficients its real roots are counted exactly by SymPy
    (``Poly.sqf_list`` and ``count_roots`` over QQ); otherwise a Bernstein
    subdivision in interval arithmetic proves each sign change, at rising precision.
    Where D vanishes at a knot (symmetric data puts inflections there), the count
    uses the monotony of D on both sides and, when κ is continuous there (degree
    minus knot multiplicity ≥ 2), that D takes one value at the knot.
    """
    require_curve(curve, "inflections")
    if curve.dimension != 2:
        return None
    data = [tuple(fraction_of(c) for c in q) for q in curve.points]
    polygon = polygon_turning_changes(data)
    if _collinear(data):
        # the rows of R(H) sum to 1, so the unique solution P lies on the data's line,
        # and so does C(u) = Σ R_i(u) P_i: κ ≡ 0
        return Inflections(0, polygon, "exact: collinear data, so the curve is straight (affine invariance of (4))")
    functions = curve.coordinates()
    smooth = _curvature_continuity(curve)
    coefficients = [c for f in functions for c in f.denominator + tuple(x for n in f.numerators for x in n)]
    if all(c.is_rational for c in coefficients):
        spans = [_exact_signs(f) for f in functions]
        return _combine(spans, smooth, polygon, "exact: SymPy real-root counting over QQ")
    # D is invariant under translation, det(N − oW, W) = det(N, W): move to the data's
    # lower corner first, at the extra bits the subtraction cancels (data far from 0)
    origin, extra = _origin(data)
    reason = None
    for prec in _INFLECTION_BITS:  # not at_rising_precision: an undecided count reports the last failure's reason
        try:
            spans = [_certified_signs(f, prec + extra, origin) for f in functions]
            return _combine(spans, smooth, polygon, f"certified: interval Bernstein subdivision at {prec} bits")
        except (_Undecided, PrecisionTooLow) as error:
            reason = str(error)
    return Inflections(None, polygon, "undecided", reason=f"{reason} (up to {_INFLECTION_BITS[-1]} bits)")


def _origin(data) -> tuple[tuple[Fraction, ...], int]:
    """The lower corner of the data's bounding box, and the bits that moving there
    cancels (how many times farther from 0 than wide the data lie, in bits)."""
    origin = tuple(min(column) for column in zip(*data))
    far = max((exponent2(abs(o)) for o in origin if o), default=None)
    return origin, 0 if far is None else max(0, far - length_exponent(data))


def _collinear(points) -> bool:
    a, b = points[0], next((q for q in points if q != points[0]), points[0])
    return all((b[0] - a[0]) * (q[1] - a[1]) == (b[1] - a[1]) * (q[0] - a[0]) for q in points)


def _curvature_continuity(curve: Curve) -> list[bool]:
    """For each knot between two nonempty spans: is κ continuous there (C², that is
    degree − multiplicity ≥ 2)?"""
    out, knots = [], curve.knots
    for _, b in curve.spans[:-1]:
        at = next((i for i, u in enumerate(knots) if u is b), None)
        if at is None:
            multiplicity = sum(1 for u in knots if compare(u, b) == 0)
        else:  # the knots are sorted: the ones equal to b are the run around b itself
            lo = hi = at
            while lo > 0 and compare(knots[lo - 1], b) == 0:
                lo -= 1
            while hi + 1 < len(knots) and compare(knots[hi + 1], b) == 0:
                hi += 1
            multiplicity = hi - lo + 1
        out.append(curve.degree - multiplicity >= 2)
    return out


@dataclass(frozen=True)
class _End:
    """The sign of D at one end of a span: ``sign`` at the knot itself, or, where D
    cannot be told from zero at the knot, ``sign`` at ``point`` with D monotone
    (``slope``) between the knot and ``point``."""

    sign: int
    slope: int | None = None
    point: Fraction | None = None


@dataclass(frozen=True)
class _SpanSigns:
    start: _End
    end: _End
    changes: int
    where: list
    knots: tuple[Fraction, Fraction]


def _combine(spans, smooth, polygon: int, method: str) -> Inflections:
    """Chain the per-span results along u; a change of sign across a knot is an
    inflection at the knot."""
    count, locations, last = 0, [], None
    for k, result in enumerate(spans):
        if result is None:  # straight span
            continue
        if last is not None:
            changes = _across(last.end, result.start, smooth[k - 1])
            if changes:
                lo = last.end.point if last.end.point is not None else result.knots[0]
                hi = result.start.point if result.start.point is not None else result.knots[0]
                locations.append((lo, hi))
            count += changes
        count += result.changes
        locations += result.where
        last = result
    return Inflections(count, polygon, method, tuple(locations))


def _across(left: _End, right: _End, continuous: bool) -> int:
    """Sign changes of D across a knot, from the left span's end and the right span's start.

    A monotone end runs from D(knot) to its certain sign.  If κ is continuous, D
    has one value at the knot; a certain end fixes its sign.  Otherwise only an
    odd/even argument is left, which settles just the cases below."""
    if left.slope is None and right.slope is None:
        return int(left.sign != right.sign)
    one_sided = left.slope is None or right.slope is None
    if one_sided and continuous:
        return int(left.sign != right.sign)  # monotone from the certain sign at the knot
    if one_sided and left.sign != right.sign:
        return 1  # whatever D(knot) on the monotone side, exactly one change
    if continuous and left.sign != right.sign:
        return 1  # two monotone pieces through one value: one change
    if continuous and left.slope == right.slope:
        return 0  # monotone through the knot, equal signs at both ends
    raise _Undecided(
        "the signed curvature vanishes at a knot or too close to it, and the sides do not settle the count"
    )


def _exact_signs(f):
    a, b = (fraction_of(x) for x in f.span)
    nums = [tuple(c.fraction for c in num) for num in f.numerators]
    d = determinant_polynomial(nums, tuple(c.fraction for c in f.denominator))
    poly = sympy.Poly([sympy.Rational(c.numerator, c.denominator) for c in reversed(d)], U, domain="QQ")
    if poly.is_zero:
        return None
    qa, qb = sympy.Rational(a.numerator, a.denominator), sympy.Rational(b.numerator, b.denominator)
    changes, where = 0, []
    for factor, multiplicity in poly.sqf_list()[1]:
        if multiplicity % 2 == 0:
            continue  # an even root touches zero without a change of sign
        inside = factor.count_roots(qa, qb) - int(factor.eval(qa) == 0) - int(factor.eval(qb) == 0)
        changes += inside
        where += [
            (fraction_of(lo), fraction_of(hi))
            for lo, hi in factor.intervals(inf=qa, sup=qb, sqf=True)
            if not (lo == hi and lo in (qa, qb))
        ]
    return _SpanSigns(_End(_side_sign(poly, qa, +1)), _End(_side_sign(poly, qb, -1)), changes, sorted(where), (a, b))


def _side_sign(poly: sympy.Poly, x, direction: int) -> int:
    """The sign of poly just right (+1) or left (−1) of x: the first nonzero
    derivative there, with (−1)^k on the left."""
    k, p = 0, poly
    while p.eval(x) == 0:
        p, k = p.diff(), k + 1
    sign = 1 if p.eval(x) > 0 else -1
    return sign * (direction**k)


def _certified_signs(f, prec: int, origin):
    den = tuple(c.enclosure(prec) for c in f.denominator)
    nums = [tuple(c.enclosure(prec) - w * o for c, w in zip(num, den)) for num, o in zip(f.numerators, origin)]
    d = determinant_polynomial(nums, den)
    if all(c.is_point_zero() for c in d):
        return None
    if all(c.contains_zero() for c in d):
        raise _Undecided("the signed curvature cannot be separated from zero on a span (straight there?)")
    a_iv, b_iv = (enclose(x, prec) for x in f.span)
    start, c = _end_sign(d, a_iv, b_iv, +1)
    end, e = _end_sign(d, b_iv, a_iv, -1)
    first, last, changes, where = _subdivide(d, c, e, prec, 0)
    return _SpanSigns(start, end, changes, where, (a_iv.lo, b_iv.hi))


def _end_sign(d, at: Interval, other: Interval, direction: int) -> tuple[_End, Fraction]:
    """The sign of D at a span end and the rational point where the interior
    subdivision starts.  If D(knot) cannot be told from zero, look for a short
    stretch next to the knot on which D is monotone, with a certain sign at its
    inner end."""
    inner = at.hi if direction > 0 else at.lo
    sign = polynomials.evaluate(d, at).sign()
    if sign:
        return _End(sign), inner
    outer = at.lo if direction > 0 else at.hi
    width = (other.lo - at.hi) if direction > 0 else (at.lo - other.hi)
    for k in range(3, 40):
        point = inner + direction * width / 2**k
        lo, hi = (outer, point) if direction > 0 else (point, outer)
        slope = {x.sign() for x in _bernstein(polynomials.derivative(d), lo, hi)}
        value = polynomials.evaluate(d, Interval.enclose(point, at.prec)).sign()
        if slope in ({1}, {-1}) and value:
            return _End(value, slope.pop(), point), point
    raise _Undecided("the signed curvature vanishes at a knot and is not monotone next to it")


def _bernstein(d, c: Fraction, e: Fraction):
    """Bernstein coefficients of the polynomial d on [c, e] (interval arithmetic)."""
    a = list(d)
    n = len(a) - 1
    for i in range(n):  # Taylor shift: a(u) -> a(c + s)
        for j in range(n - 1, i - 1, -1):
            a[j] = a[j] + a[j + 1] * c
    h = e - c
    q = [a[k] * h**k for k in range(n + 1)]
    return [sum((q[k] * Fraction(math.comb(j, k), math.comb(n, k)) for k in range(1, j + 1)), q[0]) for j in range(n + 1)]


def _subdivide(d, c: Fraction, e: Fraction, prec: int, depth: int):
    """(sign at c, sign at e, sign changes in [c, e], isolating intervals), proven:
    a constant sign of all Bernstein coefficients excludes roots; a constant sign of
    the derivative's makes d monotone, so one change exactly when the ends differ."""
    b = _bernstein(d, c, e)
    signs = {x.sign() for x in b}
    if signs in ({1}, {-1}):
        s = signs.pop()
        return s, s, 0, []
    ends = b[0].sign(), b[-1].sign()
    if None not in ends and 0 not in ends:
        slope = {x.sign() for x in _bernstein(polynomials.derivative(d), c, e)}
        if slope in ({1}, {-1}):
            change = int(ends[0] != ends[1])
            return ends[0], ends[1], change, [(c, e)] if change else []
    if depth >= _MAX_DEPTH:
        raise _Undecided("a multiple root or a root too close to a subdivision point of the signed curvature")
    m = c + (e - c) * Fraction(63, 122)  # off-centre, so split points rarely hit a root
    left = _subdivide(d, c, m, prec, depth + 1)
    right = _subdivide(d, m, e, prec, depth + 1)
    return left[0], right[1], left[2] + right[2], left[3] + right[3]


# -- does the curve run along its data polygon? ------------------------------------------

#: Subdivision depth of the certified proof that the speed along the line keeps its sign.
_TRAVERSE_DEPTH = 16


def traverses_polygon(curve: Curve) -> bool | None:
    """Whether the curve runs along its data polygon: on every [h_i, h_{i+1}] the
    straight segment Q_i Q_{i+1}, traversed monotonically.  Then, and only then,
    L_curve = L_polygon (a path from Q_i to Q_{i+1} is at least as long as the
    segment, equally long only when it is the segment run once), so the arc-length
    excess and the distance from the polygon are exactly 0, and so is the bending
    energy (D ≡ 0 on every span).  ``True`` or ``False`` proven, ``None`` undecided.

    With rational coefficients and parameters this is exact: on each piece of a span
    between two data parameters, (N − Q_i W) × e ≡ 0 (e = Q_{i+1} − Q_i) and
    M = Σ_d (N_d'W − N_dW') e_d, the speed along e times W², has no root of odd
    multiplicity inside and is positive (SymPy's real-root counting over QQ).
    Degree 1 with the knots at the parameters is the polygon itself, whatever the
    number type.  Otherwise only collinear data whose polygon runs one way are decided (the curve
    is straight by affine invariance): M > 0 on every span is proven by Bernstein
    coefficients in interval arithmetic, a certainly negative value of M inside a
    span disproves it."""
    require_curve(curve, "traverses_polygon")
    if _polygon_itself(curve):
        return True
    data = [tuple(fraction_of(c) for c in q) for q in curve.points]
    functions = curve.coordinates()
    values = [c for f in functions for c in f.denominator + tuple(x for n in f.numerators for x in n)]
    if all(c.is_rational for c in values) and all(h.is_Rational for h in curve.parameters):
        return _traverses_exactly(data, [fraction_of(h) for h in curve.parameters], functions)
    chords = [tuple(y - x for x, y in zip(a, b)) for a, b in zip(data, data[1:])]
    if not _collinear(data) or any(_dot(e, chords[0]) <= 0 for e in chords):
        return None  # zero chords or a polygon turning back: not decided here
    origin, extra = _origin(data)

    def decided(prec: int) -> bool | None:
        results = [_positive_along(f, chords[0], prec + extra, origin) for f in functions]
        return False if False in results else True if all(results) else None

    return at_rising_precision(decided, precisions=_INFLECTION_BITS)


def _polygon_itself(curve: Curve) -> bool:
    """Degree 1 with the interior knots at the interior parameters and positive
    weights: N_{i,1}(h_j) = δ_ij, so P_i = Q_i and each span [h_i, h_{i+1}] is
    (w_i(1 − t)Q_i + w_{i+1}t Q_{i+1}) / (w_i(1 − t) + w_{i+1}t), the segment run
    once.  Decided exactly (kernel.order.compare), whatever the number type."""
    if curve.degree != 1 or any(enclose_expr(sympy.sympify(w), 64).sign() != 1 for w in curve.weights):
        return False
    return all(compare(u, h) == 0 for u, h in zip(curve.knots[2:-2], curve.parameters[1:-1]))


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _along(nums, den, e):
    """M = Σ_d (N_d'W − N_dW') e_d (any coefficient type)."""
    mul, der = polynomials.mul, polynomials.derivative
    total = None
    for n, ed in zip(nums, e):
        g = polynomials.sub(mul(der(n), den), mul(n, der(den)))
        term = tuple(c * ed for c in g)
        total = term if total is None else polynomials.add(total, term)
    return total


def _traverses_exactly(data, h, functions) -> bool:
    for f in functions:
        a, b = (fraction_of(x) for x in f.span)
        nums = [tuple(c.fraction for c in num) for num in f.numerators]
        den = tuple(c.fraction for c in f.denominator)
        for i in range(len(h) - 1):
            lo, hi = max(a, h[i]), min(b, h[i + 1])
            if lo >= hi:
                continue
            q, e = data[i], tuple(y - x for x, y in zip(data[i], data[i + 1]))
            rel = [polynomials.sub(n, tuple(c * qd for c in den)) for n, qd in zip(nums, q)]  # W·(C − Q_i)
            if not any(e):  # a repeated point: the curve must stay at it
                if any(any(c) for c in rel):
                    return False
                continue
            for j in range(len(e)):
                for k in range(j + 1, len(e)):
                    cross = polynomials.sub(tuple(c * e[k] for c in rel[j]), tuple(c * e[j] for c in rel[k]))
                    if any(cross):
                        return False  # not on the segment's line: longer than the chord
            m = _along(nums, den, e)
            if not any(m):
                continue  # standing still
            poly = sympy.Poly([sympy.Rational(c.numerator, c.denominator) for c in reversed(m)], U, domain="QQ")
            qlo, qhi = sympy.Rational(lo.numerator, lo.denominator), sympy.Rational(hi.numerator, hi.denominator)
            if _side_sign(poly, qlo, +1) < 0:
                return False  # moving backwards along e
            for factor, multiplicity in poly.sqf_list()[1]:
                if multiplicity % 2:
                    inside = factor.count_roots(qlo, qhi) - int(factor.eval(qlo) == 0) - int(factor.eval(qhi) == 0)
                    if inside:
                        return False  # turns back inside
    return True


def _positive_along(f, e, prec: int, origin) -> bool | None:
    """M > 0 on the whole span of ``f`` (True), certainly negative somewhere inside
    it (False), or undecided (None).  M does not change when N becomes N − oW."""
    den = tuple(c.enclosure(prec) for c in f.denominator)
    nums = [tuple(c.enclosure(prec) - w * o for c, w in zip(num, den)) for num, o in zip(f.numerators, origin)]
    m = _along(nums, den, e)
    a_iv, b_iv = (enclose(x, prec) for x in f.span)
    return _positive_on(m, a_iv.lo, b_iv.hi, (a_iv.hi, b_iv.lo), 0)


def _positive_on(m, c: Fraction, e: Fraction, inside, depth: int) -> bool | None:
    if all(x.sign() == 1 for x in _bernstein(m, c, e)):
        return True
    mid = (c + e) / 2
    if inside[0] < mid < inside[1] and polynomials.evaluate(m, Interval.enclose(mid, m[0].prec)).sign() == -1:
        return False
    if depth >= _TRAVERSE_DEPTH:
        return None
    left = _positive_on(m, c, mid, inside, depth + 1)
    if left is False:
        return False
    right = _positive_on(m, mid, e, inside, depth + 1)
    if right is False:
        return False
    return True if left and right else None
