"""kernel.polynomials, the dense polynomial routines of every number type, against
SymPy's own polynomial arithmetic on exact rationals."""

from __future__ import annotations

from fractions import Fraction

import sympy
from hypothesis import given, settings, strategies as st

from symnurbs.kernel import polynomials as poly

u = sympy.Symbol("u")
coefficients = st.lists(st.fractions(max_denominator=9, min_value=-9, max_value=9), min_size=1, max_size=5)


def as_sympy(a) -> sympy.Expr:
    return sum((sympy.Rational(c.numerator, c.denominator) * u**k for k, c in enumerate(a)), sympy.Integer(0))


def same(a, expr) -> bool:
    return sympy.expand(as_sympy(a) - expr) == 0


@settings(max_examples=60, deadline=None)
@given(coefficients, coefficients, st.fractions(max_denominator=7, min_value=-3, max_value=3))
def test_ring_operations_are_sympys(a, b, x):
    pa, pb = as_sympy(a), as_sympy(b)
    assert same(poly.add(a, b), pa + pb) and same(poly.add(b, a), pa + pb)
    assert len(poly.add(a, b)) == max(len(a), len(b))
    assert same(poly.sub(a, b), pa - pb) and same(poly.sub(b, a), pb - pa)
    assert same(poly.mul(a, b), pa * pb) and len(poly.mul(a, b)) == len(a) + len(b) - 1
    assert same(poly.mul_linear(a, x, 2), pa * (x + 2 * u))
    assert same(poly.linear_combination([a, b], [x, 3], Fraction(0)), x * pa + 3 * pb)
    assert poly.evaluate(a, x) == pa.subs(u, sympy.Rational(x.numerator, x.denominator))
    assert same(poly.derivative(a), sympy.diff(pa, u))
    assert same(poly.taylor_shift(a, x), pa.subs(u, u + sympy.Rational(x.numerator, x.denominator)))
    assert same(poly.local(a, x, Fraction(1, 2)), pa.subs(u, sympy.Rational(x.numerator, x.denominator) + u / 2))


def test_small_cases_by_hand():
    one, two, three = Fraction(1), Fraction(2), Fraction(3)
    assert poly.add((one,), (one, two, three)) == (2, 2, 3)
    assert poly.add((one, two, three), (one,)) == (2, 2, 3)
    assert poly.sub((one,), (one, two)) == (0, -2)
    assert poly.mul((one, one), (one, -one)) == (1, 0, -1)  # (1 + u)(1 - u)
    assert poly.derivative((three,)) == (0,) and poly.derivative((one, two, three)) == (2, 6)
    assert poly.evaluate((one, two, three), two) == 17
    assert poly.taylor_shift((0, 0, one), one) == (1, 2, 1)  # (1 + t)^2
    assert poly.local((0, 0, one), one, two) == (1, 4, 4)  # (1 + 2t)^2
    assert poly.linear_combination([(one,), (0, one, one)], [two, three], Fraction(0)) == (2, 3, 3)


@settings(max_examples=40, deadline=None)
@given(coefficients, coefficients, st.fractions(max_denominator=7, min_value=-3, max_value=3),
       st.integers(min_value=0, max_value=4))
def test_quotient_derivative_is_sympys(num, den, x, order):
    """The order-th derivative of num/den at x, by Leibniz's rule in exact
    rationals, against SymPy's differentiation of the quotient."""
    pn, pd = as_sympy(num), as_sympy(den)
    at = sympy.Rational(x.numerator, x.denominator)
    if pd.subs(u, at) == 0:
        return
    expected = sympy.diff(pn / pd, u, order).subs(u, at)
    assert poly.quotient_derivative(num, den, x, order) == expected


def test_quotient_derivative_by_hand():
    one = Fraction(1)
    # 1/(1 + u) at 1: 1/2, -1/4, 2/8, -6/16
    assert [poly.quotient_derivative((one,), (one, one), one, k) for k in range(4)] == \
        [Fraction(1, 2), Fraction(-1, 4), Fraction(1, 4), Fraction(-3, 8)]
    # u²/1 at 3: 9, 6, 2, 0
    assert [poly.quotient_derivative((0, 0, one), (one,), Fraction(3), k) for k in range(4)] == [9, 6, 2, 0]
