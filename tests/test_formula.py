"""The restricted grammar of claimed formulas (symnurbs.formula).

Expected values are SymPy expressions written out by hand here; refusals must be
FormulaSyntaxErrors that name the problem and its position."""

import builtins
import re
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from symnurbs import u
from symnurbs.errors import FormulaSyntaxError, SymnurbsError
from symnurbs.checking.formula import MAX_LENGTH, parse

R = sympy.Rational


@pytest.mark.parametrize(
    "text, expected",
    [
        ("-36u^2+30u-11/2", -36 * u**2 + 30 * u - R(11, 2)),
        ("2(3u-1)^2", 2 * (3 * u - 1) ** 2),
        ("(9/2)(2u-1)^2", R(9, 2) * (2 * u - 1) ** 2),
        ("-(6*u-1)^3", -(6 * u - 1) ** 3),
        ("378u^3 - 162u^2 + 18u", 378 * u**3 - 162 * u**2 + 18 * u),
        ("2,53", R(253, 100)),
        ("-7,5u", -R(15, 2) * u),
        ("2{,}53u", R(253, 100) * u),
        ("0.125", R(1, 8)),
        ("u²−u³", u**2 - u**3),  # superscripts and the Unicode minus
        ("2·u×3⋅u", 6 * u**2),
        ("2**3", 8),
        ("2^3^2", 512),  # right-associative
        ("2^-1", R(1, 2)),
        ("-u^2", -(u**2)),
        ("1/2u", u / 2),  # left to right: (1/2)·u
        ("sqrt(2)/2", sympy.sqrt(2) / 2),
        ("sqrt(sqrt((7.28-1)^2+(3.33-2)^2))", ((R(628, 100)) ** 2 + R(133, 100) ** 2) ** R(1, 4)),
        ("13345^(1/4)", sympy.Integer(13345) ** R(1, 4)),
        (r"\frac{1}{2}\left(6u-1\right)^{2}", R(1, 2) * (6 * u - 1) ** 2),
        (r"\dfrac{-2{,}53(6u-1)^{3}}{22{,}74u^3+12{,}29u^2-7{,}5u+2{,}53}",
         -R(253, 100) * (6 * u - 1) ** 3 / (R(2274, 100) * u**3 + R(1229, 100) * u**2 - R(15, 2) * u + R(253, 100))),
        (r"-\frac{9}{2}\cdot(2u - 1)^3", -R(9, 2) * (2 * u - 1) ** 3),
        (r"\sqrt[4]{13345}\cdot\sqrt{2}/6", sympy.Integer(13345) ** R(1, 4) * sympy.sqrt(2) / 6),
        (r"[2u + 1] \times 3", 3 * (2 * u + 1)),
        (r"2\,u", 2 * u),
    ],
)
def test_parses_plain_math_and_latex_exactly(text, expected):
    assert sympy.simplify(parse(text).expr - expected) == 0


def test_numbers_remember_how_they_were_printed():
    f = parse("2,53u^3 - 7.50u + 25")
    assert [(n.text, n.value, n.decimals) for n in f.numbers] == [
        ("2,53", Fraction(253, 100), 2), ("3", Fraction(3), 0), ("7.50", Fraction(15, 2), 2), ("25", Fraction(25), 0)
    ]


def test_top_level_quotient_gives_numerator_and_denominator():
    num, den = parse("(2u+1)/(u-3)").parts()
    assert den is not None
    assert parse("2u+1/(u-3)").parts()[1] is None


def _refuses(text, problem, position=None):
    with pytest.raises(FormulaSyntaxError) as caught:
        parse(text)
    message = str(caught.value)
    assert re.search(problem, message), message
    if position is not None:
        assert f"at position {position}" in message, message
    return message


@pytest.mark.parametrize(
    "text, problem, position",
    [
        ("__import__('os')", r"unknown name '__import__'", 1),
        ("__import__('os').system('ls')", r"unknown name '__import__'", 1),
        ("lambda u: u", r"unknown name 'lambda'", 1),
        ("u.real", r"stray '\.'.*no attribute access", 2),
        ("(1).__class__", r"stray '\.'", 4),
        ("u.__class__.__mro__", r"stray '\.'", 2),
        ("eval('1')", r"unknown name 'eval'", 1),
        ("open('x')", r"unknown name 'open'", 1),
        ("x^2", r"unknown name 'x'", 1),
        ("2e5", r"unknown name 'e5'", 2),
        ("u'", r"unexpected character \"'\"", 2),
        ("u; 1", r"unexpected character ';'", 2),
        ("f(u, 1)", r"unknown name 'f'", 1),
        ("2, 53", r"stray ','", 2),
        ("1,234.5", r"ambiguous number '1,234.5'", 1),
        ("1/0", r"division by zero", 2),
        ("1/(u-u)", r"division by zero", 2),
        ("sqrt(-2)", r"root of a negative number", 1),
        ("sqrt(u)", r"root of an expression in u", 1),
        ("u^100", r"whole exponent from 0 to 64", 2),
        ("9^9^9", r"exponent is too large", 2),
        ("2^9^9^9", r"exponent is too large", 4),
        ("(u+1)^(1/2)", r"whole exponent", 6),
        ("2^(1/3)", r"denominator", 2),
        ("(u", r"expected '\)' to close '\('", 3),
        ("u)", r"unexpected '\)'", 2),
        ("\\foo{1}", r"unknown LaTeX command \\foo", 1),
        ("\\frac{1}", r"two arguments in braces", 9),
        ("2**", r"expected a number", 4),
    ],
)
def test_refuses_code_and_malformed_input_with_problem_and_position(text, problem, position):
    _refuses(text, problem, position)


def test_refuses_empty_and_non_text():
    _refuses("", "empty")
    _refuses("   ", "empty")
    with pytest.raises(FormulaSyntaxError, match="must be text"):
        parse(12)


def test_refuses_very_long_input_before_reading_it():
    text = "u+" * 1000 + "1"
    assert len(text) > MAX_LENGTH
    message = _refuses(text, "too long")
    assert f"{len(text)} characters" in message and str(MAX_LENGTH) in message
    parse("u+" * 999 + "1")  # just under the limit is fine


def test_refuses_deep_nesting_without_a_recursion_error():
    _refuses("(" * 150 + "u" + ")" * 150, "nested more than")


def test_errors_are_symnurbs_errors():
    with pytest.raises(SymnurbsError, match=r"^unknown name 'import' at position 1: only the variable u and sqrt"):
        parse("import os")
    with pytest.raises(ValueError, match=r"^unknown name 'os' at position 1: only the variable u and sqrt"):
        parse("os.system")


def test_user_text_never_reaches_eval_or_sympify(monkeypatch):
    """With eval, exec and SymPy's string parser disabled, parsing and checking
    still work: the grammar builds SymPy objects itself."""
    import sympy.parsing.sympy_parser as sympy_parser

    from symnurbs.checking import verify

    def forbidden(*args, **kwargs):
        raise AssertionError(f"user text reached an evaluator: {args!r}")

    monkeypatch.setattr(builtins, "eval", forbidden)
    monkeypatch.setattr(builtins, "exec", forbidden)
    monkeypatch.setattr(sympy_parser, "parse_expr", forbidden)
    assert parse("2(3u-1)^2").expr.expand() == 18 * u**2 - 12 * u + 2
    assert verify.check("N[5,2]@[1/3,1/2]", "2(3u-1)^2").verdict == "exact"
    assert verify.check("w[8]", r"\sqrt[4]{7801}\cdot\sqrt{2}/6").verdict == "exact"


# -- properties --------------------------------------------------------------------

_leaf = st.one_of(
    st.integers(0, 99).map(lambda k: (str(k), sympy.Integer(k))),
    st.tuples(st.integers(0, 99), st.integers(0, 99), st.booleans()).map(
        lambda t: (f"{t[0]}{',' if t[2] else '.'}{t[1]:02d}", R(t[0] * 100 + t[1], 100))
    ),
    st.just(("u", u)),
)


def _combine(children):
    def binary(pair, op):
        (a, x), (b, y) = pair
        if op == "+":
            return f"({a})+({b})", x + y
        if op == "-":
            return f"({a})-({b})", x - y
        if op == "*":
            return f"({a})({b})", x * y  # implicit multiplication
        return f"({a})^{{{2}}}", x**2

    return st.one_of(
        st.tuples(st.tuples(children, children), st.sampled_from("+-*^")).map(lambda t: binary(*t)),
        children.map(lambda c: (f"-({c[0]})", -c[1])),
    )


_formulas = st.recursive(_leaf, _combine, max_leaves=12)


@settings(max_examples=150, deadline=None)
@given(_formulas)
def test_random_formulas_parse_to_the_expression_they_spell(pair):
    text, expected = pair
    assert sympy.expand(parse(text).expr - expected) == 0


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=40))
def test_arbitrary_text_is_parsed_or_refused_cleanly(text):
    try:
        parse(text)
    except FormulaSyntaxError as error:
        assert "position" in str(error) or "empty" in str(error) or "too long" in str(error)
