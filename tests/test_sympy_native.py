"""SymPy-native results (issue 12, items 3 and 4): the plain symbol u, Piecewise
objects of simple intervals that work with subs, lambdify, latex, diff and
integrate, curves as Piecewise, and SymPy values built from canonical parts that
equal SymPy's own construction.

Expected values come from SymPy's own ``bspline_basis_set`` (away from the knots,
where its closed intervals agree with half-open spans) and from facts of the
construction (interpolation C(h_i) = Q_i, ∫ N_{i,p} = (u_{i+p+1} - u_i)/(p+1)).
"""

from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
import pytest
import sympy

import symnurbs
from symnurbs import thesis
from symnurbs.errors import CertificationError, InputError
from symnurbs.kernel.radicals import RootBasis, RootSum

PLAIN = sympy.Symbol("u")
T = sympy.Symbol("t")

KNOT_VECTORS = [
    ([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2),  # the issue's example: a double interior knot
    ([0, 0, 0, 0, *[sympy.Rational(i, 6) for i in range(1, 6)], 1, 1, 1, 1], 3),  # the thesis's U
    ([0, 0, 1, 3, 3, 3, 6, 7, 7], 1),
    ([0, 0, 0, 0, sympy.Rational(1, 3), sympy.Rational(1, 3), sympy.Rational(3, 4), 1, 1, 1, 1], 3),
]


def _theirs(knots, degree):
    return sympy.bspline_basis_set(degree, [sympy.nsimplify(k) for k in knots], PLAIN)


def _their_piece(pw, x):
    """SymPy's piece at a point x inside a span (not a knot); 0 outside the support."""
    if not isinstance(pw, sympy.Piecewise):
        return pw
    return next((expr for expr, cond in pw.args if cond.subs(PLAIN, x) == sympy.true), sympy.S.Zero)


def _spans(knots):
    ks = [sympy.nsimplify(k) for k in knots]
    return [(ks[j], ks[j + 1]) for j in range(len(ks) - 1) if ks[j] < ks[j + 1]]


# -- the symbol ------------------------------------------------------------------


def test_u_is_the_plain_symbol():
    assert symnurbs.u == PLAIN and symnurbs.u.assumptions0 == PLAIN.assumptions0
    from symnurbs.construction.basis import u

    assert u is symnurbs.u


def test_subs_with_a_plain_symbol_acts():
    f = symnurbs.basis_functions([0, 0, 0, 1, 1, 1], 2)[1]
    assert f.polynomial(0).subs(PLAIN, sympy.Rational(1, 2)) == sympy.Rational(1, 2)
    assert f.as_piecewise().subs(PLAIN, sympy.Rational(1, 2)) == sympy.Rational(1, 2)
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
    x, y = curve.as_piecewise()
    assert (x.subs(PLAIN, 0), y.subs(PLAIN, 0)) == (0, 0)


def test_symbol_argument_everywhere():
    knots = [0, 0, 0, 1, 2, 2, 2]
    for f in symnurbs.basis_functions(knots, 2):
        assert f.as_piecewise(T).free_symbols <= {T} and f.polynomial(0, T).free_symbols <= {T}
    for r in symnurbs.rational_basis_functions(knots, 2, [1, 2, 3, 1]):
        assert r.as_piecewise(T).free_symbols <= {T} and r.expression(1, T).free_symbols <= {T}
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
    assert all(e.free_symbols == {T} for piece in curve.coordinates() for e in piece.expressions(T))
    assert all(p.free_symbols == {T} for p in curve.as_piecewise(T))
    assert curve(T) == curve.as_piecewise(T)


@pytest.mark.parametrize("bad", ["u", 3, sympy.Symbol("u") + 1])
def test_a_symbol_that_is_not_a_symbol_is_refused(bad):
    f = symnurbs.basis_functions([0, 0, 1, 1], 1)[0]
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2)], degree=2, weights="unit")
    for call in (lambda: f.as_piecewise(bad), lambda: f.polynomial(0, bad), lambda: curve.as_piecewise(bad)):
        with pytest.raises(InputError, match="symbol must be a SymPy Symbol") as info:
            call()
        assert repr(bad) in str(info.value) and isinstance(info.value, ValueError)


# -- Piecewise shape -----------------------------------------------------------------


def test_the_issue_example_is_one_simple_piece_and_zero():
    pw = symnurbs.basis_functions([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2)[6].as_piecewise()
    assert pw.args == (
        (-2 * PLAIN**2 + 18 * PLAIN - 40, sympy.And(PLAIN >= 4, PLAIN <= 5)),
        (0, sympy.true),
    )


@pytest.mark.parametrize("knots, degree", KNOT_VECTORS)
def test_pieces_are_simple_intervals_one_per_span_of_the_support(knots, degree):
    spans = _spans(knots)
    for f, theirs in zip(symnurbs.basis_functions(knots, degree), _theirs(knots, degree)):
        pw = f.as_piecewise()
        assert not pw.atoms(sympy.Or)
        a, b = f.support()
        inside = [s for s in spans if a <= s[0] and s[1] <= b]
        if not inside:  # a zero-length support: N is 0 everywhere
            assert pw == 0 and theirs == 0
            continue
        assert len(pw.args) == len(inside) + 1 and pw.args[-1] == (0, sympy.true)
        for (expr, cond), (lo, hi) in zip(pw.args, inside):
            closed = hi == spans[-1][1]
            assert cond == sympy.And(PLAIN >= lo, PLAIN <= hi if closed else PLAIN < hi)
            mid = (lo + hi) / 2
            assert sympy.expand(expr - _their_piece(theirs, mid)) == 0
        # half-open: at an interior knot the right-hand span's piece holds
        for lo, hi in spans[1:]:
            assert pw.subs(PLAIN, lo) == _their_piece(theirs, (lo + hi) / 2).subs(PLAIN, lo)
        assert pw.subs(PLAIN, spans[-1][1]) == _their_piece(theirs, (spans[-1][0] + spans[-1][1]) / 2).subs(
            PLAIN, spans[-1][1])


@pytest.mark.parametrize("knots, degree", KNOT_VECTORS)
def test_lambdify_latex_diff_integrate(knots, degree):
    spans = _spans(knots)
    exact_xs = [(a + b) / 2 for a, b in spans] + [a + (b - a) / 3 for a, b in spans]
    xs = np.array([float(x) for x in exact_xs])
    for f, theirs in zip(symnurbs.basis_functions(knots, degree), _theirs(knots, degree)):
        pw = f.as_piecewise()
        expected = [float(_their_piece(theirs, x).subs(PLAIN, x)) for x in exact_xs]
        # floats in the monomial form cancel: agreement to 1e-12 of the maximum 1
        assert np.allclose(np.broadcast_to(sympy.lambdify(PLAIN, pw, "numpy")(xs), xs.shape), expected,
                           rtol=0, atol=1e-12)
        assert [sympy.lambdify(PLAIN, pw, "math")(x) for x in xs] == pytest.approx(expected, rel=0, abs=1e-12)
        if pw != 0:
            text = sympy.latex(pw)
            assert text.startswith(r"\begin{cases}") and r"\text{otherwise}" in text
        d = sympy.diff(pw, PLAIN)
        assert not d.atoms(sympy.Or)
        for a, b in spans:
            mid = (a + b) / 2
            assert d.subs(PLAIN, mid) == sympy.diff(_their_piece(theirs, mid), PLAIN).subs(PLAIN, mid)
            assert sympy.integrate(pw, (PLAIN, a, b)) == sympy.integrate(_their_piece(theirs, mid), (PLAIN, a, b))
        lo, hi = f.support()
        assert sympy.integrate(pw, (PLAIN, sympy.nsimplify(knots[0]), sympy.nsimplify(knots[-1]))) == \
            (hi - lo) / (degree + 1)


def test_rational_basis_piecewise_against_sympy():
    knots, degree = KNOT_VECTORS[1]
    weights = [1, 2, sympy.Rational(1, 2), 3, 1, 2, 5, 1, 1]
    ours = symnurbs.rational_basis_functions(knots, degree, weights)
    theirs = _theirs(knots, degree)
    for a, b in _spans(knots):
        x = (2 * a + b) / 3
        n = [_their_piece(g, x).subs(PLAIN, x) for g in theirs]
        total = sum(w * v for w, v in zip(weights, n))
        for r, w, v in zip(ours, weights, n):
            pw = r.as_piecewise()
            assert not pw.atoms(sympy.Or)
            assert pw.subs(PLAIN, x) == w * v / total
    for r in ours:  # lambdify, latex, diff on the rational pieces
        pw = r.as_piecewise()
        f = sympy.lambdify(PLAIN, pw, "math")
        d = sympy.diff(pw, PLAIN)
        assert not d.atoms(sympy.Or) and sympy.latex(pw).startswith(r"\begin{cases}")
        for a, b in _spans(knots):
            x = (a + 2 * b) / 3
            assert f(float(x)) == pytest.approx(float(pw.subs(PLAIN, x)), rel=1e-12, abs=1e-15)
            assert d.subs(PLAIN, x) == sympy.diff(r.expression(_spans(knots).index((a, b)), T), T).subs(T, x)
    unity = sympy.Add(*[r.as_piecewise() for r in ours])
    assert all(unity.subs(PLAIN, sympy.Rational(k, 7)) == 1 for k in range(8))
    assert sympy.integrate(ours[0].as_piecewise(), (PLAIN, 0, sympy.Rational(1, 6))) == sympy.integrate(
        ours[0].expression(0), (PLAIN, 0, sympy.Rational(1, 6)))


# -- curves ---------------------------------------------------------------------------


POINTS = [(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)]


def test_curve_piecewise_interpolates_and_matches_evaluation():
    curve = symnurbs.interpolate(POINTS, 3, weights="unit")
    pieces = curve.as_piecewise()
    assert len(pieces) == 2 and not any(p.atoms(sympy.Or) for p in pieces)
    for h, q in zip(curve.parameters, POINTS):
        assert tuple(p.subs(PLAIN, h) for p in pieces) == tuple(sympy.Integer(c) for c in q)
    for k in range(13):
        x = sympy.Rational(k, 12)
        assert tuple(p.subs(PLAIN, x) for p in pieces) == tuple(v.exact for v in curve(x))
    assert all(p.subs(PLAIN, 2) is sympy.nan for p in pieces)  # undefined outside [0, 1]
    f = sympy.lambdify(PLAIN, pieces[0], "numpy")
    xs = np.linspace(0, 1, 11)
    assert np.allclose(f(xs), [float(curve(Fraction(x).limit_denominator(100))[0]) for x in xs], rtol=1e-14)
    assert sympy.latex(pieces[1]).startswith(r"\begin{cases}")


def test_curve_diff_and_integrate():
    curve = symnurbs.interpolate(POINTS, 3, weights="unit")
    x = sympy.Rational(1, 3)
    for order in (1, 2):
        ours = curve.derivative(T, order)
        assert not any(p.atoms(sympy.Or) for p in ours)
        assert tuple(p.subs(T, x) for p in ours) == tuple(v.exact for v in curve.derivative(x, order))
        assert tuple(sympy.diff(p, T, order).subs(T, x) for p in curve(T)) == tuple(
            v.exact for v in curve.derivative(x, order))
    # unit weights: x(u) = Σ N_i(u) P_i, integrated with SymPy's own basis
    theirs = _theirs(curve.knots, 3)
    for a, b in curve.spans:
        mid = (a + b) / 2
        expected = sum(sympy.integrate(_their_piece(g, mid), (PLAIN, a, b)) * p[0].exact
                       for g, p in zip(theirs, curve.control_points))
        assert sympy.integrate(curve.as_piecewise()[0], (PLAIN, a, b)) == expected


def test_a_coordinate_zero_on_some_spans_is_one_last_piece():
    curve = symnurbs.interpolate([(0, 0), (1, 0), (2, 0), (3, 0), (4, 1), (5, 3)], 1, weights="unit")
    y = curve.as_piecewise()[1]
    assert not y.atoms(sympy.Or)
    assert y.args[-1] == (0, sympy.And(PLAIN >= 0, PLAIN <= 1))
    assert len(y.args) == 3  # two nonzero spans and the zero piece
    assert [y.subs(PLAIN, h) for h in curve.parameters] == [0, 0, 0, 0, 1, 3]


def test_deferred_curve_piecewise_is_exact():
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2)  # centroid weights, rational H, U
    pieces = curve.as_piecewise()
    for h, q in zip(curve.parameters, [(0, 0), (1, 2), (3, 2), (4, 0)]):
        for p, c in zip(pieces, q):
            assert sympy.radsimp(sympy.nsimplify(p.subs(PLAIN, h)) - c) == 0 or \
                sympy.simplify(p.subs(PLAIN, h) - c) == 0


def test_certified_only_curves_point_to_the_exact_control_points():
    chord = thesis.curve("chord", "uniform")
    with pytest.raises(CertificationError, match=r"exact_control_points\(\)"):
        chord.as_piecewise()
    with pytest.raises(CertificationError, match="certified decimals only"):
        chord(T)


# -- item 4: SymPy values from canonical parts ---------------------------------------------


def _normal(value: RootSum) -> sympy.Expr:
    """The same value by SymPy's ordinary construction."""
    reps = value.basis.representatives
    return sympy.Add(*[
        sympy.Rational(c.numerator, c.denominator) * sympy.Pow(sympy.Rational(reps[k].numerator, reps[k].denominator),
                                                               sympy.Rational(1, 4))
        for k, c in value.terms.items()
    ])


def _same(ours, theirs):
    assert ours == theirs and hash(ours) == hash(theirs) and sympy.srepr(ours) == sympy.srepr(theirs)


def test_fast_root_sums_equal_sympys_construction_on_random_values():
    rng = random.Random(12)
    basis = RootBasis()
    radicands = [Fraction(rng.randint(1, 400), rng.randint(1, 60)) for _ in range(60)]
    radicands += [Fraction(16), Fraction(1, 81), Fraction(2), Fraction(8), Fraction(1, 2), Fraction(12, 5)]
    roots = [basis.root(r) for r in radicands]
    for _ in range(400):
        value = basis.zero()
        for _ in range(rng.randint(1, 12)):
            value = value + rng.choice(roots) * Fraction(rng.randint(-10**6, 10**6), rng.randint(1, 10**4))
        _same(value.to_sympy(), _normal(value))
    for r in roots:
        _same(r.to_sympy(), _normal(r))


def test_fast_root_sums_equal_sympys_construction_on_a_curve():
    curve = symnurbs.interpolate([(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(14)], 3)
    values = [c for p in curve.control_points for c in p]
    for piece in curve.coordinates():
        values += [c for num in piece.numerators for c in num] + list(piece.denominator)
    checked = 0
    for value in values:
        made = value._value() if hasattr(value, "_value") else value
        if made.is_rational:
            continue
        num, den = made._ratio
        theirs = _normal(num) if den is None else _normal(num) / _normal(den)
        _same(value.exact, theirs)
        checked += 1
    assert checked > 100


def test_fast_root_sums_with_unit_integer_and_half_coefficients():
    """Coefficients 1, -1, 1/2, integers and their products with the radicals'
    own rational factors (12/5 → sqrt(2)·3^(1/4)·5^(3/4)/5) in every order."""
    rng = random.Random(7)
    basis = RootBasis()
    radicands = [Fraction(r) for r in ("2", "3", "12/5", "1/2", "45", "5/8", "3/4", "7/3", "1/3", "6", "16", "81/16",
                                       "2/9", "50", "1/12")]
    roots = [basis.root(r) for r in radicands]
    picks = [Fraction(1), Fraction(-1), Fraction(1, 2), Fraction(-1, 2), Fraction(2), Fraction(-3), Fraction(5, 12),
             Fraction(12, 5), Fraction(4), Fraction(-5, 2)]
    for _ in range(600):
        value = basis.zero()
        for _ in range(rng.randint(1, 8)):
            value = value + rng.choice(roots) * rng.choice(picks)
        _same(value.to_sympy(), _normal(value))


def test_fast_quotients_equal_sympys_division():
    """A sum over one term (the shape of the coordinate functions' values) is
    assembled directly; every other shape goes through SymPy's division."""
    from symnurbs.kernel import sympy_build

    rng = random.Random(3)
    basis = RootBasis()
    radicands = [Fraction(rng.randint(1, 300), rng.randint(1, 40)) for _ in range(30)]
    radicands += [Fraction(r) for r in ("2", "12/5", "1/2", "5/8", "16", "45", "1/81")]
    roots = [basis.root(r) for r in radicands]
    coefficients = [Fraction(1), Fraction(-1), Fraction(1, 2), Fraction(7, 3), Fraction(-10**30 - 1, 17)]
    fast = 0
    for _ in range(300):
        num = basis.zero()
        for _ in range(rng.randint(1, 9)):
            num = num + rng.choice(roots) * Fraction(rng.randint(-10**9, 10**9), rng.randint(1, 10**5))
        den = rng.choice(roots) * rng.choice(coefficients)
        if rng.random() < 0.2:  # a sum in the denominator too
            den = den + rng.choice(roots) * Fraction(rng.randint(1, 99), 7)
        if den.is_zero() or num.is_zero():
            continue
        a, b = num.to_sympy(), den.to_sympy()
        fast += a.is_Add and not b.is_Add and not b.is_Rational
        _same(sympy_build.quotient(a, b), _normal(num) / _normal(den))
    assert fast > 150


def test_fast_root_sums_without_the_raw_constructor(monkeypatch):
    """The fallback (SymPy's own constructors, where its objects' slots differ
    from what the raw construction sets) gives the same values."""
    from symnurbs.kernel import sympy_build

    assert sympy_build._term.__name__ == "raw"  # the fast path is the one in use with this SymPy
    monkeypatch.setattr(sympy_build, "_term", lambda p, q, rest: sympy.Mul(sympy.Rational(p, q), *rest))
    test_fast_root_sums_with_unit_integer_and_half_coefficients()
    test_fast_root_sums_equal_sympys_construction_on_a_curve()
