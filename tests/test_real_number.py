"""Real as a number users can trust: hash consistent with ==, exact SymPy
conversion, exact (or certified) arithmetic and order, repr, and decimal text
independent of Python's int-string limit.

Reference values come from SymPy's exact arithmetic, from Fraction arithmetic
on a certified decimal, or from ``str``/``Decimal`` with the int-string limit
lifted: never from what Real prints."""

from __future__ import annotations

import operator
import re
import sys
from contextlib import contextmanager
from decimal import ROUND_HALF_EVEN, Decimal, localcontext
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

import symnurbs
from symnurbs import Real
from symnurbs.errors import CertificationError, InputError
from symnurbs.kernel.real import CertifiedOnlyError, _floor_log10, int_text

SQRT2 = sympy.sqrt(2)

rationals = st.fractions(min_value=-1000, max_value=1000, max_denominator=1000)
nonzero_rationals = rationals.filter(bool)


@st.composite
def radical_values(draw):
    """a + b·√k, exact SymPy, with b = 0 (a rational) now and then."""
    a, b = draw(rationals), draw(st.sampled_from([0, 1]) | rationals)
    k = draw(st.sampled_from([2, 3, 5, 8, 12]))  # √8 = 2√2, √12 = 2√3: equal values in other forms
    return sympy.Rational(a.numerator, a.denominator) + sympy.Rational(b.numerator, b.denominator) * sympy.sqrt(k)


def rewritten(expr):
    """The same value in another SymPy form: 1/(1/x), rationalized by SymPy only
    when asked, so Real sees a structurally different expression."""
    if expr == 0:
        return sympy.Add(expr, 0, evaluate=False)
    return sympy.Pow(sympy.Pow(expr, -1), -1, evaluate=False)


def chord_curve():
    return symnurbs.interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], degree=2, parametrization="chord")


@pytest.fixture(scope="module")
def certified():
    """A certified-only control point (chord-length parameters: no exact form)
    and its value as a Fraction from a 45-digit certified decimal."""
    x = chord_curve().control_points[1][0]
    assert not x.is_exact and x.exact is None
    return x, Fraction(x.decimal(45))


@contextmanager
def int_str_limit(digits):
    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(digits)
    try:
        yield
    finally:
        sys.set_int_max_str_digits(old)


# -- hash consistent with == ------------------------------------------------------


@given(rationals, rationals)
def test_rational_hash_and_equality_are_the_fractions(p, q):
    a, b = Real.rational(p), Real.rational(q)
    assert (a == b) == (p == q)
    assert hash(a) == hash(p)
    if a == b:
        assert hash(a) == hash(b)
    assert a == p and a == sympy.Rational(p.numerator, p.denominator)
    if p.denominator == 1:
        assert a == int(p) and hash(a) == hash(int(p))


def test_hash_of_an_integer_real_is_the_python_numeric_hash():
    assert hash(Real.rational(7)) == hash(7) == hash(Fraction(7))
    assert len({Real.rational(Fraction(1, 2)), Real.rational(Fraction(2, 4)), Fraction(1, 2)}) == 1
    assert len({Real.rational(3), Real.from_expr(sympy.Integer(3)), 3}) == 1


@settings(max_examples=40)
@given(radical_values(), radical_values())
def test_radical_equality_is_by_value_and_hash_agrees(u, v):
    a, b = Real.from_expr(u), Real.from_expr(rewritten(v))
    equal = sympy.simplify(u - v) == 0
    assert (a == b) == equal
    if a == b:
        assert hash(a) == hash(b)
    assert Real.from_expr(rewritten(u)) == a and hash(Real.from_expr(rewritten(u))) == hash(a)


def test_a_rational_in_an_irrational_form_equals_and_hashes_as_the_rational():
    three = Real.from_expr((1 + SQRT2) ** 2 - 2 * SQRT2)  # SymPy keeps this form; its value is 3
    assert not three.is_rational
    assert three == 3 and three == Real.rational(3) and hash(three) == hash(3)
    assert len({three, Real.rational(3), 3}) == 1
    assert Real.from_expr(SQRT2 / 2) == Real.from_expr(1 / SQRT2)
    assert len({Real.from_expr(SQRT2 / 2), Real.from_expr(1 / SQRT2), Real.from_expr(SQRT2)}) == 2


def test_deferred_values_hash_by_value():
    a = symnurbs.interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], degree=2)
    b = symnurbs.interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], degree=2)
    p, q = a.control_points[1][0], b.control_points[1][0]
    assert p is not q and p == q and hash(p) == hash(q)
    assert len({p, q}) == 1


def test_comparing_a_deferred_value_with_a_separated_number_does_not_build_it():
    p = symnurbs.interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], degree=2).control_points[1][0]
    assert p != 0 and p != Fraction(1, 2) and p < 1 and p > Fraction(2, 5)
    assert p._made is None  # enclosures decided; the exact construction was not run


def test_certified_only_values_equal_only_themselves(certified):
    x, _ = certified
    assert x == x and hash(x) == hash(x)
    same_enclosures = Real.certified(x.enclosure)
    assert x != same_enclosures  # enclosures never prove equality
    assert x != Fraction(2, 5) and x != 0
    assert len({x, x}) == 1


# -- SymPy sees the exact value --------------------------------------------------


def test_sympify_is_exact():
    assert sympy.sympify(Real.rational(Fraction(1, 3))) == sympy.Rational(1, 3)
    assert sympy.sympify(Real.from_expr(SQRT2 / 2)) == SQRT2 / 2
    assert sympy.sympify(Real.rational(Fraction(1, 3))) * 3 == 1  # no 15-digit Float
    assert not sympy.sympify(Real.from_expr(SQRT2)).has(sympy.Float)


def test_matrix_of_control_points_is_exact():
    points = [(0, 0), (1, Fraction(1, 3)), (2, 5), (Fraction(7, 2), -1)]
    curve = symnurbs.interpolate(points, degree=1)  # degree 1: the control points are the data
    assert sympy.Matrix(curve.control_points) == sympy.Matrix(
        [[sympy.Rational(x.numerator, x.denominator) for x in map(Fraction, p)] for p in points])
    irrational = symnurbs.interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], degree=2).control_points
    m = sympy.Matrix(irrational)
    assert not m.has(sympy.Float) and m[1, 0].is_rational is not True
    assert Fraction(str(sympy.N(m[1, 0], 40))) - Fraction(irrational[1][0].decimal(35)) < Fraction(1, 10**30)


def test_sympify_of_a_certified_only_value_says_how_to_get_it(certified):
    x, _ = certified
    with pytest.raises(CertifiedOnlyError) as info:
        sympy.sympify(x)
    assert isinstance(info.value, CertificationError) and isinstance(info.value, ValueError)
    message = str(info.value)
    assert "only a certified decimal" in message and ".decimal(" in message and ".enclosure(" in message
    assert x.decimal(15) in message
    with pytest.raises(CertifiedOnlyError, match=rf"^the value ≈{re.escape(x.decimal(15))} has only a certified decimal"):
        sympy.Matrix(chord_curve().control_points)  # P_1.x, the first entry without an exact form


# -- arithmetic ------------------------------------------------------------------

OPS = [operator.add, operator.sub, operator.mul, operator.truediv]


@given(rationals, nonzero_rationals, st.sampled_from(OPS))
def test_rational_arithmetic_is_fraction_arithmetic(p, q, op):
    expected = op(p, q)
    for result in (op(Real.rational(p), q), op(p, Real.rational(q)), op(Real.rational(p), Real.rational(q)),
                   op(Real.rational(p), sympy.Rational(q.numerator, q.denominator))):
        assert isinstance(result, Real) and result.fraction == expected
    n = q.numerator  # an int operand, either side
    assert op(Real.rational(p), n).fraction == op(p, n)
    if p:
        assert op(n, Real.rational(p)).fraction == op(n, p)


def _close(real: Real, exact: sympy.Expr) -> bool:
    reference = sympy.Rational(str(sympy.N(exact, 80)))  # |error| < 1e-75
    box = real.enclosure(300)
    slack = Fraction(1, 2**240)
    return box.lo - slack <= Fraction(int(reference.p), int(reference.q)) <= box.hi + slack


@settings(max_examples=40)
@given(radical_values(), radical_values(), st.sampled_from(OPS))
def test_radical_arithmetic_agrees_with_sympy(u, v, op):
    if op is operator.truediv and sympy.simplify(v) == 0:
        with pytest.raises(ZeroDivisionError):
            Real.from_expr(u) / Real.from_expr(rewritten(v))
        return
    expected = op(u, v)
    result = op(Real.from_expr(u), Real.from_expr(rewritten(v)))
    assert result.is_exact and not result.exact.has(sympy.Float)
    assert sympy.simplify(result.exact - expected) == 0
    assert _close(result, expected)  # the enclosures are of the same number
    mixed = op(Real.from_expr(u), v)  # a SymPy number on the right
    assert sympy.simplify(mixed.exact - expected) == 0


@settings(max_examples=30)
@given(radical_values(), st.integers(-4, 4))
def test_integer_powers_agree_with_sympy(u, n):
    x = Real.from_expr(u)
    if n < 0 and u == 0:
        with pytest.raises(ZeroDivisionError):
            x**n
        return
    assert sympy.simplify((x**n).exact - u**n) == 0
    assert sympy.simplify((-x).exact + u) == 0
    assert sympy.simplify(abs(x).exact - abs(u)) == 0


def test_operators_with_ints_and_reals_return_reals():
    s = Real.from_expr(SQRT2 / 2)
    assert (s + 1).exact == 1 + SQRT2 / 2 and (1 + s).exact == 1 + SQRT2 / 2
    assert (s * s).fraction == Fraction(1, 2) and (2 / s).exact == 2 * SQRT2
    assert (s - s).fraction == 0 and (s**-2).fraction == 2 and (Real.rational(2) ** Real.rational(3)).fraction == 8
    assert (+s) is s and (-Real.rational(3)).fraction == -3 and abs(Real.rational(-3)).fraction == 3


def test_division_by_a_proven_zero():
    with pytest.raises(ZeroDivisionError):
        Real.rational(1) / 0
    with pytest.raises(ZeroDivisionError):
        1 / Real.rational(0)
    hidden_zero = Real.from_expr((1 + SQRT2) ** 2 - 2 * SQRT2) - 3  # exactly 0, not in SymPy's form
    with pytest.raises(ZeroDivisionError):
        Real.from_expr(SQRT2) / hidden_zero
    with pytest.raises(ZeroDivisionError):
        hidden_zero**-1


def test_floats_and_other_types_are_refused():
    x = Real.rational(1)
    with pytest.raises(TypeError, match="float 0.5"):
        x + 0.5
    with pytest.raises(TypeError, match="float"):
        0.5 * x
    with pytest.raises(TypeError, match="float"):
        x < 0.5
    with pytest.raises(TypeError, match="float"):
        x + sympy.Float(0.5)
    with pytest.raises(TypeError, match="boolean"):
        x + True
    with pytest.raises(TypeError):
        x + "1"
    with pytest.raises(TypeError):
        x ** Fraction(1, 2)
    assert x != 1.0 and x != "1"  # == does not raise
    with pytest.raises(InputError, match="pi"):
        x + sympy.pi  # not a radical: no rigorous enclosure
    assert float(Real.from_expr(SQRT2)) == 2**0.5  # the explicit conversion stays


def test_certified_arithmetic_is_certified_and_right(certified):
    x, value = certified
    cases = [
        (x + 1, value + 1), (1 + x, 1 + value), (x - Fraction(1, 3), value - Fraction(1, 3)),
        (Fraction(1, 3) - x, Fraction(1, 3) - value), (x * 2, value * 2), (3 * x, 3 * value),
        (x / 3, value / 3), (3 / x, 3 / value), (x**2, value**2), (x**-1, 1 / value), (-x, -value),
        (abs(-x), value), (x * x, value * value), (sympy.Integer(2) * x, 2 * value),
        (sympy.Rational(1, 2) + x, value + Fraction(1, 2)), (x + Real.from_expr(SQRT2), None),
    ]
    for result, expected in cases:
        assert isinstance(result, Real) and not result.is_exact
        if expected is None:
            expected = value + Fraction(str(sympy.N(SQRT2, 60)))
        assert abs(Fraction(result.decimal(30)) - expected) <= abs(expected) * Fraction(1, 10**28)
    assert (x - x).fraction == 0


# -- order -----------------------------------------------------------------------


def _sympy_sign(d: sympy.Expr) -> int:
    if sympy.simplify(d) == 0:
        return 0
    return 1 if sympy.N(d, 60) > 0 else -1


@settings(max_examples=40)
@given(radical_values(), radical_values())
def test_comparisons_agree_with_sympy(u, v):
    a, b = Real.from_expr(u), Real.from_expr(rewritten(v))
    s = _sympy_sign(u - v)
    assert (a < b, a <= b, a > b, a >= b) == (s < 0, s <= 0, s > 0, s >= 0)
    assert a.sign() == _sympy_sign(u)
    assert (a < v) == (s < 0) and (a >= v) == (s >= 0)


@given(rationals, rationals)
def test_rational_comparisons(p, q):
    a = Real.rational(p)
    assert (a < q, a <= q, a > q, a >= q) == (p < q, p <= q, p > q, p >= q)
    assert (q < a) == (q < p) and (Real.rational(q) <= a) == (q <= p)


def test_certified_comparisons(certified):
    x, value = certified
    assert Fraction(2, 5) < x < Fraction(41, 100) and x > 0 and x <= 1 and x >= x
    assert x < Real.from_expr(SQRT2) and not x > 1
    with pytest.raises(CertificationError, match="sign"):
        (x - Real.certified(x.enclosure)).sign()  # equal values, known only by enclosures


# -- repr ------------------------------------------------------------------------


def test_repr_shows_the_exact_value(certified):
    assert repr(Real.rational(7)) == "Real(7)"
    assert repr(Real.rational(Fraction(-1, 6))) == "Real(-1/6)"
    assert repr(Real.from_expr(SQRT2 / 2)) == "Real(sqrt(2)/2)"
    deferred = symnurbs.interpolate([(0, 0), (1, 2), (3, 1), (4, 0)], degree=2).control_points[1][0]
    text = repr(deferred)
    assert "≈" not in text and sympy.simplify(sympy.sympify(text[5:-1]) - deferred.exact) == 0
    long = Real.from_expr(SQRT2 * 10**3000)  # SymPy's printer needs str() of a 3001-digit int
    with int_str_limit(640):
        assert repr(long).startswith("Real(≈1.41421356237310e3000, exact form")
    x, _ = certified
    assert re.fullmatch(r"Real\(≈0\.\d{15}\)", repr(x)) and repr(x) == f"Real(≈{x.decimal(15)})"


# -- decimal text beyond the int-string limit --------------------------------------


@pytest.fixture
def lowest_limit():
    with int_str_limit(640):
        yield


def _str_unlimited(n) -> str:
    with int_str_limit(0):
        return str(n)


@settings(max_examples=60)
@given(st.integers(-10**3000, 10**3000))
def test_int_text_is_str(n):
    expected = _str_unlimited(n)
    with int_str_limit(640):
        assert int_text(n) == expected


@settings(max_examples=60)
@given(st.integers(1, 10**2500), st.integers(1, 10**2500))
def test_floor_log10_is_exact(n, d):
    x = Fraction(n, d)
    e = len(_str_unlimited(x.numerator)) - len(_str_unlimited(x.denominator))
    e = e - 1 if x < Fraction(10) ** e else e  # floor(log10 x) by exact comparison
    assert Fraction(10) ** e <= x < Fraction(10) ** (e + 1)
    with int_str_limit(640):
        assert _floor_log10(x) == e


def test_a_20000_digit_rational(lowest_limit):
    n, d = 10**20000 // 7 + 1, 3**9001
    q = Fraction(n, d)
    x = Real.rational(q)
    with int_str_limit(0):
        expected_repr = f"Real({q})"
        with localcontext() as context:
            context.prec, context.rounding = 25, ROUND_HALF_EVEN
            expected_decimal = Decimal(q.numerator) / Decimal(q.denominator)  # correctly rounded
        expected_places = str(round(q * 10**3))
    assert repr(x) == expected_repr
    assert x.exact_text() == expected_repr[5:-1]
    assert Decimal(x.decimal(25)) == expected_decimal and len(x.decimal(25).split("e")[0]) == 26
    assert x.decimal_places(3).replace(".", "") == expected_places
    assert sympy.sympify(x) == sympy.Rational(n, d)
    assert Real.rational(Fraction(1, 10**20000)).decimal(3) == "1.00e-20000"
    assert Real.rational(10**5000 - 1).decimal(3) == "1.00e5000"
    assert Real.rational(10**5000 - 1).decimal(5000) == "9" * 5000 + "."  # a decimal shows its point (issue 26)
