"""H, U and w as the writers read them (curve.parameter_values, knot_values,
weight_values, span_values): the same numbers as the exact SymPy vectors and as
tests/reference.py, their exact text parsed back by SymPy, their decimals
correctly rounded; and int_text, the decimal text of long integers, against
str() with the int-string limit lifted."""

from __future__ import annotations

import random
import sys
from fractions import Fraction

import mpmath
import pytest
import sympy

import reference
from symnurbs import interpolate, thesis
from symnurbs.kernel.decimal_text import decimal_of_fraction, int_text

DATA = [(0, 0), (1, 2), (3, "5/2"), (4, 0), (6, 1), (7, 3), (9, 3)]
OPTIONS = [(h, u) for h in ("uniform", "chord", "centripetal") for u in ("uniform", "average", "centroid")]


def _rounded(x, digits=20) -> str:
    with mpmath.workdps(60):
        return decimal_of_fraction(Fraction(mpmath.nstr(x, 50, min_fixed=-mpmath.inf, max_fixed=mpmath.inf)), digits)


@pytest.mark.parametrize("parametrization, knots", OPTIONS)
def test_values_are_the_exact_vectors(parametrization, knots):
    curve = interpolate(DATA, 3, parametrization, knots, "centroid")
    ref_h = reference.parameters(DATA, parametrization)
    ref_u = reference.knot_vector(DATA, 3, knots, parametrization)
    ref_w = reference.weights(DATA, "centroid")
    pairs = [(curve.parameter_values, curve.parameters, ref_h), (curve.knot_values, curve.knots, ref_u),
             (curve.weight_values, curve.weights, ref_w)]
    for values, exact, expected in pairs:
        assert len(values) == len(exact) == len(expected)
        for value, sym, ref in zip(values, exact, expected):
            text = value.exact_text()
            parsed = sympy.sympify(text)  # our own output, not user input
            assert abs(sympy.N(parsed - sym, 50)) < sympy.Float(10) ** -45, (text, sym)  # the same number
            assert value.decimal(20) == _rounded(ref)
            assert value.is_rational == sym.is_Rational
            if value.is_rational:
                assert text == str(sym)
    ends = [(a, b) for a, b in curve.span_values]
    assert [(a.exact, b.exact) for a, b in ends] == list(curve.spans)


def test_equal_roots_merge_in_the_text():
    """Equal chords (sqrt 2 each) are one class: the parameters are rational, and
    chord lengths of two classes give two terms however many points there are."""
    zigzag = [(i, i % 2) for i in range(12)]
    curve = interpolate(zigzag, 3, "chord", "average")
    assert all(h.is_rational for h in curve.parameter_values)
    two = [(i, (i % 2) * (1 + i % 4 // 2)) for i in range(40)]  # rises of 1 and 2: sqrt(2), sqrt(5)
    curve = interpolate(two, 3, "chord", "average")
    text = curve.parameter_values[20].exact_text()
    assert text.count("**") <= 4, text  # (a*2**(1/4)... + b*...)/(c*... + d*...): two classes
    h = reference.parameters(two, "chord")[20]
    with mpmath.workdps(50):
        assert abs(mpmath.mpf(sympy.N(sympy.sympify(text), 50)) - h) < mpmath.mpf(10) ** -40


def test_thesis_values_unchanged():
    """The thesis's chapter 3 vectors: rational where printed so (H_u, U), the
    weights as fourth roots."""
    curve = thesis.curve()
    assert [h.exact_text() for h in curve.parameter_values] == [str(h) for h in curve.parameters]
    assert curve.weight_values[0].exact_text() == "(13345/324)**(1/4)"  # r_0 = |Q_0 T|^2, its own class
    assert sympy.sympify(curve.weight_values[0].exact_text()) == curve.weights[0]


def test_int_text_is_str_at_every_length():
    rng = random.Random(20)
    sizes = [1, 63, 1999, 2000, 2001, 2047, 2048, 2049, 4095, 4096, 4097, 9000, 14300, 33000, 70001]
    numbers = [f(b) for b in sizes for f in (rng.getrandbits, lambda b: 2**b - 1, lambda b: 2**b,
                                                  lambda b: 10 ** (b // 3))]
    limit = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        expected = [str(n) for n in numbers]
    finally:
        sys.set_int_max_str_digits(limit)
    assert [int_text(n) for n in numbers] == expected
    assert [int_text(-n) for n in numbers if n] == ["-" + e for n, e in zip(numbers, expected) if n]
