"""The thesis example (chapter 3) against exact values and against what it prints.

Exact values are asserted exactly.  Printed values are compared at the thesis's own
printed precision; where the thesis disagrees with the exact computation the item is
a misprint: it is listed in MISPRINTS (the errata report uses the same list) and the
test asserts that it really differs, so the list can neither miss nor invent one.
"""

import json
import re
from fractions import Fraction
from functools import lru_cache
from importlib import resources

import pytest
import sympy
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

import reference
import symnurbs
from symnurbs import thesis

U = sympy.Symbol("u", real=True)

#: id -> what is wrong, for every printed value that disagrees with the exact one.
MISPRINTS = {
    "N[4,2]@[1/3,1/2]": "sign of the linear term: the piece is -36u^2 + 30u - 11/2",
    "N[5,2]@[1/3,1/2]": "the piece is 2(3u - 1)^2, not 2(3u - 2)^2",
    "N[7,1]@[0,2/3]": "N_{7,1} is 0 on <0, 2/3): its pieces are printed one span early",
    "N[7,1]@[2/3,5/6]": "the piece is 6u - 4 (printed one span early: 6 - 6u)",
    "N[7,1]@[5/6,1]": "the piece is 6 - 6u, not 0",
    "w[8]": "w_8 = 2.2151…, which rounds to 2.22",
    "P[uniform][1].y": "P_1.y = 1.8847…, which rounds to 1.88",
    "y(u)@[1/3,1/2]": "the u^2 coefficient is -426.3144…, printed -426.13",
    "x(u)@[2/3,5/6]": "the u^2 coefficient is -392.6252…, which rounds to -392.63 (printed -392.62)",
    "x(u)@[5/6,1]": "the u^2 and u coefficients are 8518.7647… and -7169.0722… (printed 8518.75, -7169.06)",
}


@lru_cache(maxsize=None)
def printed():
    text = resources.files("symnurbs").joinpath("data/thesis_printed.json").read_text(encoding="utf-8")
    return {item["id"]: item for item in json.loads(text)["items"]}


def parse_printed(text):
    """Parse the transcription (package data, never user input)."""
    return parse_expr(text.replace("^", "**"), local_dict={"u": U}, transformations=standard_transformations)


def decimals_of(text):
    match = re.search(r"\.(\d+)", text)
    return len(match.group(1)) if match else 0


@lru_cache(maxsize=None)
def curve(parametrization="uniform"):
    return thesis.curve(parametrization)


# -- exact values ----------------------------------------------------------------


def test_uniform_parameters_eq_15():
    assert curve().parameters == tuple(sympy.Rational(i, 8) for i in range(9))


def test_uniform_knots_eq_18():
    sixths = [sympy.Rational(i, 6) for i in range(1, 6)]
    assert curve().knots == (0, 0, 0, 0, *sixths, 1, 1, 1, 1)


def test_centroid_is_131_18_and_10_3():
    assert curve().centroid == (sympy.Rational(131, 18), sympy.Rational(10, 3))


def test_weights_to_the_fourth_are_squared_distances_to_the_centroid():
    t = (Fraction(131, 18), Fraction(10, 3))
    for q, w in zip(thesis.POINTS, curve().weights):
        expected = (q[0] - t[0]) ** 2 + (q[1] - t[1]) ** 2
        assert sympy.simplify(w**4) == sympy.Rational(expected.numerator, expected.denominator)


def lagrange_coefficients(nodes, values):
    """Exact ascending coefficients of the interpolating polynomial (Fractions)."""
    x = sympy.Symbol("x")
    poly = sympy.interpolate(list(zip(nodes, values)), x)
    return sympy.Poly(poly, x).all_coeffs()[::-1]


@pytest.mark.parametrize("k", [0, 1, 2, 3])
def test_every_basis_piece_is_exact(k):
    """N_{i,k} on every span equals the pointwise Cox–de Boor recursion of the
    independent reference (Fractions), interpolated exactly from k+1 points."""
    knots = [Fraction(0)] * 4 + [Fraction(i, 6) for i in range(1, 6)] + [Fraction(1)] * 4
    functions = symnurbs.basis_functions(curve().knots, 3, lower=True)[k]
    assert len(functions) == 12 - k
    for f in functions:
        for (a, b), coefficients in f.pieces:
            a, b = Fraction(str(a)), Fraction(str(b))
            nodes = [a + (b - a) * Fraction(j + 1, k + 2) for j in range(k + 1)]
            values = [reference.basis_function(f.index, k, knots, x) for x in nodes]
            expected = lagrange_coefficients(nodes, values)
            got = list(coefficients)
            while len(expected) < len(got):
                expected.append(0)
            assert got == expected, (f.index, k, a, b)


def basis_items():
    return [item for key, item in printed().items() if key.startswith("N[")]


def test_transcription_covers_every_basis_function():
    names = {re.match(r"N\[(\d+),(\d+)\]", key).groups() for key in printed() if key.startswith("N[")}
    expected = {(str(i), str(k)) for k in range(4) for i in range(12 - k)}
    assert names == expected


@pytest.mark.parametrize("item", basis_items(), ids=lambda item: item["id"])
def test_printed_basis_pieces(item):
    i, k, a, b = re.match(r"N\[(\d+),(\d+)\]@\[([^,]+),([^\]]+)\]", item["id"]).groups()
    f = symnurbs.basis_functions(curve().knots, 3, lower=True)[int(k)][int(i)]
    a, b = sympy.Rational(a), sympy.Rational(b)
    claimed = sympy.expand(parse_printed(item["printed"]))
    inside = [s for s, ((lo, hi), _) in enumerate(f.pieces) if a <= lo and hi <= b]
    assert inside, "the printed interval covers at least one span"
    agrees = all(sympy.expand(f.polynomial(s, U) - claimed) == 0 for s in inside)
    assert agrees is (item["id"] not in MISPRINTS)


# -- printed decimals --------------------------------------------------------------


def computed_number(key):
    """The computed Real for a number item of chapter 3."""
    if m := re.fullmatch(r"H\[(\w+)\]\[(\d)\]", key):
        return symnurbs.Real.from_expr(curve(m[1]).parameters[int(m[2])])
    if m := re.fullmatch(r"w\[(\d)\]", key):
        return symnurbs.Real.from_expr(curve().weights[int(m[1])])
    if m := re.fullmatch(r"T\.([xy])", key):
        return symnurbs.Real.from_expr(curve().centroid["xy".index(m[1])])
    if m := re.fullmatch(r"P\[(\w+)\]\[(\d)\]\.([xy])", key):
        return curve(m[1]).control_points[int(m[2])]["xy".index(m[3])]
    raise KeyError(key)


NUMBER_PREFIXES = ("H[", "w[", "T.", "P[")


def number_items():
    return [
        item for key, item in printed().items()
        if key.startswith(NUMBER_PREFIXES) and item["kind"] == "number"
    ]


@pytest.mark.parametrize("item", number_items(), ids=lambda item: item["id"])
def test_printed_numbers_at_printed_precision(item):
    places = decimals_of(item["printed"])
    value = computed_number(item["id"])
    agrees = Fraction(value.decimal_places(places)) == Fraction(item["printed"])
    assert agrees is (item["id"] not in MISPRINTS)


def coordinate_items():
    return [item for key, item in printed().items() if re.fullmatch(r"[xy]\(u\)@\[.*\]", key)]


def coefficients_of(text):
    numerator, denominator = sympy.fraction(sympy.together(parse_printed(text)))
    return [sympy.Poly(part, U).all_coeffs()[::-1] for part in (numerator, denominator)]


@pytest.mark.parametrize("item", coordinate_items(), ids=lambda item: item["id"])
def test_coordinate_functions_eq_20_21(item):
    axis = "xy".index(item["id"][0])
    a, b = re.search(r"@\[([^,]+),([^\]]+)\]", item["id"]).groups()
    pieces = {piece.span: piece for piece in curve().coordinates()}
    piece = pieces[(sympy.Rational(a), sympy.Rational(b))]
    numerator, denominator = item["printed"].split(")/(")
    agree = True
    for text, reals in ((numerator + ")", piece.numerators[axis]), ("(" + denominator, piece.denominator)):
        terms = re.findall(r"[+-]?[\d.]+(?:\*u(?:\^\d)?)?", text.replace("(", "").replace(")", ""))
        for term in terms:
            number, _, power = term.partition("*u")
            degree = 0 if not _ else (int(power[1:]) if power else 1)
            places = decimals_of(number)
            agree &= Fraction(reals[degree].decimal_places(places)) == Fraction(number)
    assert agree is (item["id"] not in MISPRINTS)


def test_exact_uniform_curve_passes_through_the_data():
    c = curve()
    for h, q in zip(c.parameters, c.points):
        assert all(v == Fraction(str(x)) for v, x in zip(c(h), q))


def test_control_point_p1_uniform_is_exact():
    """P_1 of Table 1 (uniform) as an exact expression, checked against the
    independent 50-digit reference."""
    import mpmath

    p1x = curve().control_points[1][0]
    assert p1x.exact is not None
    ref = reference.reference_curve(list(thesis.POINTS), 3, "uniform", "uniform", dps=50)
    reference_value = Fraction(mpmath.nstr(ref["control_points"][1][0], 50, min_fixed=-1, max_fixed=1))
    exact_value = Fraction(str(sympy.N(p1x.exact, 50)))
    assert abs(exact_value - reference_value) < Fraction(1, 10**45)
    assert abs(Fraction(p1x.decimal(40)) - reference_value) < Fraction(1, 10**38)


# -- statements of the thesis (the report's claims), against SymPy's B-splines -------------


def test_tridiagonal_claim_of_1_2_against_sympy_bsplines():
    """1.2 says the matrix of (5) is tridiagonal. SymPy's bspline_basis_set at
    h_1 = 1/8 (inside a span, where SymPy's closed intervals do not matter) has four
    nonzero B-splines, N_{0..3,3}: R_{3,3}(h_1) ≠ 0 sits two places off the
    diagonal, so the report must call the claim an erratum; and Σ N_{i,3} = 1."""
    knots = [0, 0, 0, 0] + [sympy.Rational(k, 6) for k in range(1, 6)] + [1, 1, 1, 1]
    basis = sympy.bspline_basis_set(3, knots, U)
    for h in (sympy.Rational(1, 8), sympy.Rational(3, 8), sympy.Rational(5, 8), sympy.Rational(7, 8)):
        values = [b.subs(U, h) for b in basis]
        assert sum(values) == 1
        row = int(h * 8)
        nonzero = [j for j, v in enumerate(values) if v != 0]
        assert len(nonzero) == 4 and max(abs(j - row) for j in nonzero) == 2
    from symnurbs.checking import prose_claims

    claims = {c.id: c for c in prose_claims()}
    assert claims["claim[1.2].tridiagonal"].verdict == "erratum"
    assert claims["claim[Note 1].partition"].verdict == "holds"
