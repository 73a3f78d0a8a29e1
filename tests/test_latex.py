r"""Tests of symnurbs.latex: golden snippets transcribed by hand from the thesis
(chapter 3), round trips through SymPy's LaTeX parser (lark backend) compared
exactly with the objects, the number options, the Jupyter/SymPy hooks, the CLI,
and a real pdflatex compile of the standalone document.

The golden strings are copied from the thesis's own LaTeX (seed text, sections
3.2–3.6); LaTeX ignores spaces in math mode, so they are compared with spaces
removed.  Where the thesis drops a trailing zero that symnurbs keeps (every shown
digit is certified), the expected string says so.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from fractions import Fraction as F

import mpmath
import pytest
import sympy
from lark import Tree
from sympy.parsing.latex import parse_latex

import symnurbs
from symnurbs.io import latex
from symnurbs import u as U
from symnurbs.cli import main
from symnurbs.errors import LatexError

u = U


@pytest.fixture(scope="module")
def thesis_curve():
    return symnurbs.thesis.curve()


@pytest.fixture(scope="module")
def thesis_bases(thesis_curve):
    return symnurbs.basis_functions(thesis_curve.knots, 3, lower=True)


def squash(text: str) -> str:
    return re.sub(r"\s+", "", text)


# -- helpers that read the exported LaTeX back ------------------------------------


def parse(text: str) -> sympy.Expr:
    """parse_latex with the lark backend.  Where the grammar is ambiguous lark
    returns every reading; they are accepted only if all are the same number."""
    result = parse_latex(text, backend="lark")
    if isinstance(result, Tree):
        readings = [parse_reading(child) for child in result.children]
        assert all(sympy.expand(r - readings[0]) == 0 for r in readings), (text, readings)
        result = readings[0]
    return result.subs(sympy.Symbol("u"), u)  # the parser's u carries no assumptions; symnurbs's is real


def parse_reading(node):
    assert not isinstance(node, Tree) or node.data == "_ambig", node
    return node if not isinstance(node, Tree) else parse_reading(node.children[0])


def cases_rows(text: str) -> list[tuple[str, str]]:
    """(expression, interval) of each row of the \begin{cases} in ``text``."""
    body = text.split(r"\begin{cases}", 1)[1].rsplit(r"\end{cases}", 1)[0]
    rows = []
    for row in body.split(r" \\ "):
        expression, where = row.split(", & u \\in ")
        rows.append((expression.strip(), where.strip()))
    return rows


def braced(text: str, start: int) -> tuple[str, int]:
    """The group {...} opening at text[start], and the index after it."""
    assert text[start] == "{"
    depth = 0
    for i in range(start, len(text)):
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        if depth == 0:
            return text[start + 1:i], i + 1
    raise AssertionError(f"unbalanced braces in {text!r}")


def resolve(text: str, only_row: int | None = None) -> tuple[str, dict]:
    r"""A fitted formula read back: (its main formula with every named constant
    replaced by a symbol the parser reads, {that symbol: the constant's value parsed
    from its definition below the formula}).  Definitions broken across rows
    (``&\qquad …``) are joined first.  With ``only_row``, only the definitions that row
    of the ``cases`` needs are parsed (each parse takes a while)."""
    if r"\text{where}" not in text:
        return text, {}
    body = text.removeprefix(r"\begin{gathered} ").removesuffix(r" \end{gathered}")
    main, defs = body.split(r" \\ \text{where} \\ \begin{aligned} ")
    rows: list[str] = []
    for row in defs.removesuffix(r" \end{aligned}").split(r" \\ "):
        if row.startswith(r"&\qquad"):
            rows[-1] += " " + row.removeprefix(r"&\qquad")
        else:
            rows.append(row)
    named = [row.split(" &", 1) for row in rows]
    # the parser reads a Greek letter with a one-character subscript (and a \cdot before u)
    letters = [(g, c) for g in ("alpha", "beta", "delta", "eta", "theta", "kappa", "mu", "nu", "xi", "rho",
                                "sigma", "tau", "phi", "chi", "psi", "omega")
               for c in "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"]
    assert len(named) <= len(letters)
    tex = {name: rf"\{g}_{{{c}}}" for (name, _), (g, c) in zip(named, letters)}
    placeholders = {name: sympy.Symbol(f"{g}_{{{c}}}") for (name, _), (g, c) in zip(named, letters)}

    def rename(t: str) -> str:
        for name in sorted(placeholders, key=len, reverse=True):
            t = t.replace(f"{name} u", rf"{tex[name]} \cdot u").replace(name, tex[name])
        return t

    renamed_main = rename(main)
    needed = set(placeholders)
    if only_row is not None:
        bodies = {name: rename(definition) for name, definition in named}
        wanted = cases_rows(renamed_main)[only_row][0]
        needed, grew = set(), True
        while grew:
            grew = False
            for name in placeholders:
                if name not in needed and (tex[name] in wanted or any(tex[name] in bodies[m] for m in needed)):
                    needed.add(name)
                    grew = True
    values = {}
    for name, definition in named:
        if name not in needed:
            continue
        relation, _, value = definition.partition(" ")
        assert relation in ("=", r"\doteq"), definition
        scaled = re.fullmatch(r"\\frac\{1\}\{(\d+)\}\\(?:Bigl|left)\((.*)\\(?:Bigr|right)\)", value.strip(), re.S)
        if scaled:  # \frac{1}{q}(…), which the parser misreads, as \frac{…}{q}
            value = rf"\frac{{{scaled[2]}}}{{{scaled[1]}}}"
        values[placeholders[name]] = parse(rename(value))
    for _ in range(len(values)):  # definitions may use other constants
        values = {k: v.subs(values) for k, v in values.items()}
    return renamed_main, values


def split_dfrac(text: str) -> tuple[str, str]:
    assert text.startswith(r"\dfrac{"), text
    numerator, after = braced(text, len(r"\dfrac"))
    denominator, end = braced(text, after)
    assert end == len(text), text
    return numerator, denominator


def canonical(expr: sympy.Expr) -> dict:
    """A Q-combination of products of rational powers of integers in a canonical
    form: {frozenset of (prime, exponent in (0, 1)): rational coefficient}.  SymPy
    writes one radical several ways (sqrt(13)*40**(1/4) and
    sqrt(13)*2**(3/4)*5**(1/4)); by unique factorisation and Besicovitch's theorem
    two such combinations are equal exactly when their canonical forms are."""
    total: dict = {}
    for term in sympy.Add.make_args(sympy.expand(expr)):
        c, rest = term.as_coeff_Mul()
        assert c.is_Rational, term
        coefficient, exponents = F(int(c.p), int(c.q)), {}
        for factor in sympy.Mul.make_args(rest):
            if factor == 1:
                continue
            base, exp = factor.as_base_exp()
            assert base.is_Integer and base > 0 and exp.is_Rational, factor
            for prime, multiplicity in sympy.factorint(int(base)).items():
                exponents[prime] = exponents.get(prime, F(0)) + F(int(exp.p), int(exp.q)) * multiplicity
        key = []
        for prime, e in exponents.items():
            whole = e.numerator // e.denominator
            coefficient *= F(prime) ** whole
            if e - whole:
                key.append((prime, e - whole))
        key = frozenset(key)
        total[key] = total.get(key, F(0)) + coefficient
    return {k: v for k, v in total.items() if v}


def same_polynomial(expr: sympy.Expr, coefficients) -> bool:
    """expr, a polynomial in u, has exactly these ascending coefficients."""
    expanded = sympy.expand(expr)
    degree = max(len(coefficients) - 1, sympy.degree(expanded, u) if expanded.has(u) else 0)
    padded = list(coefficients) + [0] * (degree + 1 - len(coefficients))
    return all(canonical(expanded.coeff(u, k)) == canonical(sympy.sympify(padded[k])) for k in range(degree + 1))


# -- golden snippets from the thesis -------------------------------------------------


def test_knot_vector_as_eq_18(thesis_curve):
    # eq. (18) prints a stray "1. \right)"; without that misprint:
    thesis = r"U = \left(0; 0; 0; 0; \frac{1}{6}; \frac{1}{3}; \frac{1}{2}; \frac{2}{3}; \frac{5}{6}; 1; 1; 1; 1 \right)"
    assert squash(latex.knot_vector(thesis_curve)) == squash(thesis)


THESIS_N = {
    (3, 3): r"N_{3,3}(u) = \begin{cases} 36u^3, & u \in \langle 0, \frac{1}{6} \rangle \\ -108u^3 + 72u^2 - 12u + \frac{2}{3}, & u \in \langle \frac{1}{6}, \frac{1}{3} \rangle \\ 108u^3 - 144u^2 + 60u - \frac{22}{3}, & u \in \langle \frac{1}{3}, \frac{1}{2} \rangle \\ -\frac{4}{3}(3u-2)^3, & u \in \langle \frac{1}{2}, \frac{2}{3} \rangle \\ 0, & u \in \langle \frac{2}{3}, 1 \rangle \end{cases}",
    (4, 3): r"N_{4,3}(u) = \begin{cases} 0, & u \in \langle 0, \frac{1}{6} \rangle \\ \frac{1}{6}(6u-1)^3, & u \in \langle \frac{1}{6}, \frac{1}{3} \rangle \\ -108u^3 + 126u^2 - 45u + \frac{31}{6}, & u \in \langle \frac{1}{3}, \frac{1}{2} \rangle \\ 108u^3 - 198u^2 + 117u - \frac{131}{6}, & u \in \langle \frac{1}{2}, \frac{2}{3} \rangle \\ -\frac{1}{6}(6u-5)^3, & u \in \langle \frac{2}{3}, \frac{5}{6} \rangle \\ 0, & u \in \langle \frac{5}{6}, 1 \rangle \end{cases}",
    (5, 3): r"N_{5,3}(u) = \begin{cases} 0, & u \in \langle 0, \frac{1}{3} \rangle \\ \frac{4}{3}(3u-1)^3, & u \in \langle \frac{1}{3}, \frac{1}{2} \rangle \\ -108u^3 + 180u^2 - 96u + \frac{50}{3}, & u \in \langle \frac{1}{2}, \frac{2}{3} \rangle \\ 108u^3 - 252u^2 + 192u - \frac{142}{3}, & u \in \langle \frac{2}{3}, \frac{5}{6} \rangle \\ -36(u-1)^3, & u \in \langle \frac{5}{6}, 1 \rangle \end{cases}",
    (0, 3): r"N_{0,3}(u) = \begin{cases} -(6u - 1)^3, & u \in \langle 0, \frac{1}{6} \rangle \\ 0, & u \in \langle \frac{1}{6}, 1 \rangle \end{cases}",
    (2, 2): r"N_{2,2}(u) = \begin{cases} -54u^2 + 12u, & u \in \langle 0, \frac{1}{6} \rangle \\ 2(3u - 1)^2, & u \in \langle \frac{1}{6}, \frac{1}{3} \rangle \\ 0, & u \in \langle \frac{1}{3}, 1 \rangle \end{cases}",
    (3, 1): r"N_{3,1}(u) = \begin{cases} 6u, & u \in \langle 0, \frac{1}{6} \rangle \\ 2 - 6u, & u \in \langle \frac{1}{6}, \frac{1}{3} \rangle \\ 0, & u \in \langle \frac{1}{3}, 1 \rangle \end{cases}",
    (4, 0): r"N_{4,0}(u) = \begin{cases} 0, & u \in \langle 0, \frac{1}{6} \rangle \\ 1, & u \in \langle \frac{1}{6}, \frac{1}{3} \rangle \\ 0, & u \in \langle \frac{1}{3}, 1 \rangle \end{cases}",
}


@pytest.mark.parametrize("index, degree", sorted(THESIS_N))
def test_basis_functions_as_the_thesis_prints_them(thesis_bases, index, degree):
    text = latex.basis_function(thesis_bases[degree][index], intervals="thesis")
    assert squash(text) == squash(THESIS_N[index, degree])


def test_the_golden_piece_of_n33(thesis_bases):
    rows = cases_rows(latex.basis_function(thesis_bases[3][3]))
    assert rows[1] == (r"-108u^3 + 72u^2 - 12u + \frac{2}{3}", r"\langle \frac{1}{6}, \frac{1}{3})")


def test_weights_as_the_thesis_prints_them(thesis_curve):
    # section 3.4: w_0 = 2,53, w_1 = 2,12, w_2 = 1,51, w_3 = 1,92, w_4 = 1,3 (1,30),
    # w_6 = 1,94, w_7 = 2,39.  (w_5 and w_8 are printed 1,5 and 2,21; their
    # correctly rounded values are 1,49 and 2,22, checked against mpmath below.)
    shown = [latex.number(w, digits=2, decimal_comma=True) for w in thesis_curve.weights]
    assert [shown[i] for i in (0, 1, 2, 3, 4, 6, 7)] == ["2{,}53", "2{,}12", "1{,}51", "1{,}92", "1{,}30", "1{,}94", "2{,}39"]


def test_parameter_vectors_as_eq_16_and_17():
    # eq. (16): (0; 0,11; 0,26; 0,36; 0,53; 0,7; 0,79; 0,92; 1) -- 0,7 is 0,70 here
    chord = symnurbs.thesis.curve("chord")
    assert squash(latex.parameter_vector(chord, name="H_t", digits=2, decimal_comma=True)) == squash(
        r"H_t \doteq \left(0; 0{,}11; 0{,}26; 0{,}36; 0{,}53; 0{,}70; 0{,}79; 0{,}92; 1\right)")
    centripetal = symnurbs.thesis.curve("centripetal")
    assert squash(latex.parameter_vector(centripetal, name="H_d", digits=2, decimal_comma=True)) == squash(
        r"H_d \doteq \left(0; 0{,}12; 0{,}26; 0{,}37; 0{,}52; 0{,}66; 0{,}77; 0{,}90; 1\right)")


def test_coordinate_functions_as_eq_20_and_21(thesis_curve):
    # eq. (20)-(21), spans 1, 3 and 4 (the others carry the thesis's rounding
    # of intermediate values); trailing zeros kept: 7,5 -> 7{,}50, 38,2 -> 38{,}20.
    x = cases_rows(latex.coordinate_function(thesis_curve, 0, digits=2, decimal_comma=True))
    y = cases_rows(latex.coordinate_function(thesis_curve, 1, digits=2, decimal_comma=True))
    expected_x = {
        0: r"\dfrac{-4126{,}69u^3+1441{,}84u^2-92{,}04u+2{,}53}{22{,}75u^3+12{,}29u^2-7{,}50u+2{,}53}",
        2: r"\dfrac{-645{,}42u^3+935{,}03u^2-418{,}84u+66{,}39}{66{,}05u^3-84{,}48u^2+33{,}67u-2{,}54}",
        3: r"\dfrac{191{,}28u^3-320{,}02u^2+208{,}68u-38{,}20}{-19{,}87u^3+44{,}39u^2-30{,}77u+8{,}20}",
    }
    for s, text in expected_x.items():
        assert squash(x[s][0]) == squash(text)
    assert squash(y[0][0]) == squash(r"\dfrac{292{,}62u^3+28{,}70u^2-19{,}37u+5{,}07}{22{,}75u^3+12{,}29u^2-7{,}50u+2{,}53}")
    assert [where for _, where in x] == [
        r"\langle 0; \frac{1}{6})", r"\langle \frac{1}{6}; \frac{1}{3})", r"\langle \frac{1}{3}; \frac{1}{2})",
        r"\langle \frac{1}{2}; \frac{2}{3})", r"\langle \frac{2}{3}; \frac{5}{6})", r"\langle \frac{5}{6}; 1 \rangle",
    ]


def test_rational_basis_as_section_3_4(thesis_curve):
    # R_{0,3} on <0, 1/6>: \frac{-2,53(6u-1)^3}{22,74u^3+12,29u^2-7,5u+2,53}; the
    # thesis's 22,74 is 22,75 in its own eq. (20) and here.
    R = thesis_curve.rational_basis()
    rows = cases_rows(latex.rational_basis_function(R[0], digits=2, decimal_comma=True))
    assert squash(rows[0][0]) == squash(r"\dfrac{-2{,}53(6u-1)^3}{22{,}75u^3+12{,}29u^2-7{,}50u+2{,}53}")
    assert rows[1][0] == "0"
    # R_{1,3} on <0, 1/6>: w_1 times the expanded N_{1,3}, as the thesis writes it
    rows = cases_rows(latex.rational_basis_function(R[1], digits=2, decimal_comma=True))
    assert squash(rows[0][0]) == squash(r"\dfrac{2{,}12(378u^3-162u^2+18u)}{22{,}75u^3+12{,}29u^2-7{,}50u+2{,}53}")


def test_collocation_matrix_rows_as_section_3_5(thesis_curve):
    text = latex.collocation_matrix(thesis_curve, digits=3, decimal_comma=True)
    body = text.removeprefix(r"\begin{pmatrix} ").removesuffix(r" \end{pmatrix}")
    rows = [squash(r) for r in body.split(r" \\ ")]
    assert rows[0] == squash("1 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0")
    assert rows[3] == squash("0 & 0 & 0{,}063 & 0{,}693 & 0{,}242 & 0{,}002 & 0 & 0 & 0")
    assert rows[4] == squash("0 & 0 & 0 & 0{,}223 & 0{,}604 & 0{,}173 & 0 & 0 & 0")


def test_control_point_table_as_table_1():
    table = latex.control_point_table(symnurbs.thesis.curves(), digits=2, decimal_comma=True)
    lines = table.splitlines()
    assert lines[0] == r"\begin{tabular}{c|ccc}" and lines[-1] == r"\end{tabular}"
    assert lines[1] == r" & uniform & chord & centripetal \\ \hline"
    # Table 1, rows P_0, P_3 and P_8 (the thesis writes [a; b] without \left \right)
    expected = {
        0: r"$\mathbf{P}_{0}$ & $[1; 2]$ & $[1; 2]$ & $[1; 2]$ \\",
        3: r"$\mathbf{P}_{3}$ & $[2{,}13; 5{,}04]$ & $[2{,}60; 5{,}07]$ & $[2{,}44; 5{,}05]$ \\",
        8: r"$\mathbf{P}_{8}$ & $[12; 2]$ & $[12; 2]$ & $[12; 2]$ \\",
    }
    for i, line in expected.items():
        assert squash(lines[2 + i].replace(r"\left[", "[").replace(r"\right]", "]")) == squash(line)


# -- round trips -------------------------------------------------------------------


@pytest.mark.parametrize("index, degree, forms", [(3, 3, ("factored",)), (4, 3, ("factored", "expanded")), (2, 2, ("factored",))])
def test_basis_pieces_parse_back_exactly(thesis_bases, index, degree, forms):
    f = thesis_bases[degree][index]
    for form in forms:
        rows = cases_rows(latex.basis_function(f, form=form))
        nonzero = [coefficients for _, coefficients in f.pieces if any(c != 0 for c in coefficients)]
        texts = [text for text, _ in rows if text != "0"]
        assert len(texts) == len(nonzero)
        for text, coefficients in zip(texts, nonzero):
            assert same_polynomial(parse(text), coefficients), text


def test_weights_parse_back_exactly(thesis_curve):
    for w in thesis_curve.weights[:3]:
        text = latex.number(w)
        assert r"\sqrt[4]" in text
        assert canonical(parse(text)) == canonical(w)


def test_rational_basis_pieces_parse_back_exactly(thesis_curve):
    R = thesis_curve.rational_basis()
    f = R[0]
    main, values = resolve(latex.rational_basis_function(f))
    rows = cases_rows(main)
    (a, b), num, den = f.pieces[0]
    numerator, denominator = split_dfrac(rows[0][0])
    assert numerator.startswith(r"-\frac{\sqrt[4]{53380}}{6}(6u - 1)^3")  # w_0·N_{0,3}, factored
    assert same_polynomial(parse(numerator).subs(values), num)
    assert same_polynomial(parse(denominator).subs(values), den)


def test_coordinate_functions_parse_back_exactly(thesis_curve):
    # the first span of x(u) on the exact uniform path: every coefficient is a
    # Q-combination of the nine fourth-root weights (each parse takes seconds)
    piece = thesis_curve.coordinates()[0]
    main, values = resolve(latex.coordinate_function(thesis_curve, 0), only_row=0)
    assert values  # too wide for the page written out: its coefficients are named
    text = cases_rows(main)[0][0]
    numerator, denominator = split_dfrac(text)
    assert same_polynomial(parse(numerator).subs(values), [c.exact for c in piece.numerators[0]])
    assert same_polynomial(parse(denominator).subs(values), [c.exact for c in piece.denominator])


def test_small_curve_parses_back_exactly():
    # every span and coordinate of a small exact curve with centroid weights
    # (two radical classes: |Q_i T| is sqrt(5) or sqrt(2), T = [2; 1])
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2)
    assert {w**4 for w in curve.weights} == {5, 2}
    pieces = curve.coordinates()
    for axis in range(2):
        rows = cases_rows(latex.coordinate_function(curve, axis))
        assert len(rows) == len(pieces)
        for (text, _), piece in zip(rows, pieces):
            numerator, denominator = split_dfrac(text)
            assert same_polynomial(parse(numerator), [c.exact for c in piece.numerators[axis]])
            assert same_polynomial(parse(denominator), [c.exact for c in piece.denominator])


def test_unit_weights_give_polynomials_that_parse_back():
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], degree=2, weights="unit")
    rows = cases_rows(latex.coordinate_function(curve, 0))
    # Σ N_i·1 = 1: no denominator; x(u) = 6u^2 + u on <0, 1/2) by hand from
    # P = (0,0), (1/4, 9/4), (15/4, 9/4), (4, 0) and the knots (0,0,0,1/2,1,1,1)
    assert rows[0] == ("6u^2 + u", r"\langle 0, \frac{1}{2})")
    assert sympy.expand(parse(rows[1][0]) - (-6 * u**2 + 13 * u - 3)) == 0


# -- numbers -----------------------------------------------------------------------


def test_exact_numbers():
    assert latex.number(F(-3, 2)) == r"-\frac{3}{2}"
    assert latex.number(7) == "7"
    assert latex.number(sympy.sqrt(8)) == r"2\sqrt{2}"
    assert latex.number(sympy.Rational(1, 2) * 2 ** sympy.Rational(1, 4) * sympy.sqrt(3)) == r"\frac{\sqrt[4]{18}}{2}"
    assert latex.number(1 - sympy.sqrt(2)) == r"-\left(\sqrt{2} - 1\right)"


def test_rationals_stay_exact_among_decimals():
    assert latex.number(F(2, 3), digits=2) == r"\frac{2}{3}"
    assert latex.polynomial([F(2, 3), -12, 72, -108], digits=2, decimal_comma=True) == r"-108u^3 + 72u^2 - 12u + \frac{2}{3}"


@pytest.mark.parametrize("value", [sympy.sqrt(2), -sympy.sqrt(3) * 100, sympy.root(26020, 4) / 6,
                                   sympy.sqrt(2) - sympy.Rational(141421, 100000)])
@pytest.mark.parametrize("places", [0, 2, 3, 7])
def test_decimals_are_correctly_rounded(value, places):
    with mpmath.workdps(60):
        x = mpmath.mpf(sympy.N(value, 60))
        expected = mpmath.nint(x * 10**places)
    m = int(expected)
    sign = "-" if m < 0 else ""
    digits = str(abs(m)).rjust(places + 1, "0")
    text = digits if places == 0 else f"{digits[:-places]}.{digits[-places:]}"
    assert latex.number(value, digits=places) == sign + text


def test_decimal_comma():
    assert latex.number(sympy.sqrt(2), digits=2, decimal_comma=True) == "1{,}41"
    assert latex.number(-sympy.sqrt(2), digits=1, decimal_comma=True) == "-1{,}4"
    assert latex.interval(F(1, 6), sympy.sqrt(2) / 2, decimal_comma=True, digits=2) == r"\langle \frac{1}{6}; 0{,}71)"
    assert latex.point([F(7, 2), sympy.sqrt(2)], digits=2, decimal_comma=True) == r"\left[\frac{7}{2}; 1{,}41\right]"


def test_rounded_formulas_say_doteq(thesis_curve):
    assert latex.weights(thesis_curve, digits=2).startswith(r"w \doteq \left(2.53; ")
    assert latex.knot_vector(thesis_curve, digits=2).startswith(r"U = \left(0; ")


def test_certified_only_values_fall_back_to_two_places():
    chord = symnurbs.thesis.curve("chord")
    assert chord.control_points[1][0].exact is None
    assert latex.number(chord.control_points[1][0]) == latex.number(chord.control_points[1][0], digits=latex.FALLBACK_DIGITS)


# -- interval notations and forms --------------------------------------------------


@pytest.mark.parametrize("intervals, spans", [
    ("half-open", [r"\langle 0, \frac{1}{6})", r"\langle \frac{1}{6}, \frac{1}{3})", r"\langle \frac{1}{3}, 1 \rangle"]),
    ("thesis", [r"\langle 0, \frac{1}{6} \rangle", r"\langle \frac{1}{6}, \frac{1}{3} \rangle", r"\langle \frac{1}{3}, 1 \rangle"]),
    ("iso", [r"[0, \frac{1}{6})", r"[\frac{1}{6}, \frac{1}{3})", r"[\frac{1}{3}, 1]"]),
])
def test_interval_notations(thesis_bases, intervals, spans):
    rows = cases_rows(latex.basis_function(thesis_bases[1][3], intervals=intervals))
    assert [where for _, where in rows] == spans


def test_expanded_form(thesis_bases):
    # (6u - 1)^3 / 6 = 36u^3 - 18u^2 + 3u - 1/6, by hand
    rows = cases_rows(latex.basis_function(thesis_bases[3][4], form="expanded"))
    assert rows[1][0] == r"36u^3 - 18u^2 + 3u - \frac{1}{6}"
    # the thesis's 2 - 6u is -6u + 2 when expanded
    assert cases_rows(latex.basis_function(thesis_bases[1][3], form="expanded"))[1][0] == "-6u + 2"


def test_rational_basis_expanded_is_w_times_n(thesis_curve):
    R = thesis_curve.rational_basis()
    numerator, _ = split_dfrac(cases_rows(latex.rational_basis_function(R[4], form="expanded"))[1][0])
    (_, num, _) = R[4].pieces[1]
    assert same_polynomial(parse(numerator), num)


@pytest.mark.parametrize("call, message", [
    (lambda c: latex.knot_vector(c, digits=-1), "digits must be None or a number of decimal places from 0 to 1000, got -1"),
    (lambda c: latex.basis_function(c.basis()[0], intervals="open"), "unknown interval notation 'open'"),
    (lambda c: latex.basis_function(c.basis()[0], form="nested"), "unknown form 'nested'"),
    (lambda c: latex.coordinate_function(c, 2), "axis must be from 0 to 1, got 2"),
    (lambda c: latex.collocation_matrix(c, kind="inverse"), "unknown collocation matrix 'inverse'"),
])
def test_bad_options(thesis_curve, call, message):
    with pytest.raises(LatexError, match=re.escape(message)):
        call(thesis_curve)


# -- SymPy and Jupyter hooks -------------------------------------------------------


def test_sympy_latex_and_jupyter_hooks(thesis_curve, thesis_bases):
    f = thesis_bases[3][3]
    r = thesis_curve.rational_basis()[0]
    piece = thesis_curve.coordinates()[0]
    for obj in (f, r, piece, thesis_curve, thesis_curve.control_points[1][0]):
        assert sympy.latex(obj) == latex.to_latex(obj)
        assert obj._repr_latex_() == f"$${latex.to_latex(obj)}$$"
    assert sympy.latex(f) == latex.basis_function(f)
    assert sympy.latex(thesis_curve) == latex.coordinate_functions(thesis_curve, digits=2)
    assert sympy.latex(thesis_curve.control_points[0][1]) == "2"


def test_terminals_keep_a_concise_repr(thesis_curve, thesis_bases):
    assert repr(thesis_bases[3][3]) == "N[3,3]"
    assert repr(thesis_curve.rational_basis()[0]) == "R[0,3]"
    assert repr(thesis_curve.coordinates()[0]) == "SpanFunction(span=(0, 1/6), dimension=2, degree=3)"
    assert "\\" not in repr(thesis_curve) and "\n" not in repr(thesis_curve)


# -- the document and the command line ---------------------------------------------

SECTIONS = ["Parameter vectors", "Knot vector", "Basis functions", "Weights and rational basis functions",
            "Collocation matrices", "Control points", "Analytic expression"]


def test_thesis_document_mirrors_chapter_3():
    text = latex.thesis_document(decimal_comma=True)
    assert text.startswith(r"\documentclass") and text.rstrip().endswith(r"\end{document}")
    assert re.findall(r"\\section\{([^}]*)\}", text) == SECTIONS
    for label in ("H_{u}", "H_{t}", "H_{d}"):
        assert label in text
    # all 9 + 10 + 11 + 12 basis functions of degrees 3..0, and the 9 R_{i,3}
    assert len(re.findall(r"N_\{\d+,\d\}\(u\)", text)) == 12 + 11 + 10 + 9
    assert len(re.findall(r"R_\{\d,3\}\(u\)", text)) == 9


def pdflatex_or_skip() -> str:
    found = shutil.which("pdflatex")
    if found:
        return found
    if os.environ.get("CI") == "true":
        pytest.fail("pdflatex is missing under CI: .ci/run installs texlive-latex-base")
    pytest.skip("pdflatex is not installed (apt-get install texlive-latex-base); CI never skips this")


def compile_tex(tmp_path, name: str, text: str) -> None:
    pdflatex = pdflatex_or_skip()
    (tmp_path / f"{name}.tex").write_text(text, encoding="utf-8")
    run = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", f"{name}.tex"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=120)
    log = (tmp_path / f"{name}.log").read_text(errors="replace") if (tmp_path / f"{name}.log").exists() else ""
    assert run.returncode == 0, run.stdout[-3000:]
    assert (tmp_path / f"{name}.pdf").stat().st_size > 0
    assert "! " not in log  # no TeX error, even a recovered one


def test_cli_thesis_document_compiles(tmp_path):
    out = tmp_path / "thesis.tex"
    assert main(["latex", "thesis", "--decimal-comma", "-o", str(out)]) == 0
    text = out.read_text(encoding="utf-8")
    assert text == latex.thesis_document(decimal_comma=True)
    compile_tex(tmp_path, "thesis", text)


def test_cli_data_document_compiles(tmp_path):
    data = tmp_path / "points.csv"
    data.write_text("# x y\n0 0\n1 2\n3 2\n4 0\n5 3\n", encoding="utf-8")
    out = tmp_path / "points.tex"
    assert main(["latex", str(data), "--degree", "2", "--exact", "--intervals", "iso", "-o", str(out)]) == 0
    text = out.read_text(encoding="utf-8")
    curve = symnurbs.interpolate([(0, 0), (1, 2), (3, 2), (4, 0), (5, 3)], degree=2)
    assert text == latex.document(curve, digits=None, intervals="iso")
    assert r"\sqrt[4]" in text  # exact weights
    compile_tex(tmp_path, "points", text)


def test_cli_errors(tmp_path, capsys):
    assert main(["latex", "thesis", "--degree", "2"]) == 2
    assert "--degree does not apply to 'thesis'" in capsys.readouterr().err
    assert main(["latex", str(tmp_path / "missing.csv")]) == 2
    assert "no such file" in capsys.readouterr().err
    assert main(["latex", "thesis", "-o", str(tmp_path / "no" / "such" / "dir.tex")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("symnurbs: error: cannot write") and "Traceback" not in err
