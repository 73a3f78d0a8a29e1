r"""The LaTeX fits the page, and the weights can be symbols (issue 12, items 1–2).

Every document below is compiled by pdflatex and its log read: no line may be an
``Overfull \hbox`` wider than 2 pt (A4, the document's own margins).  Each document
holds several curves (a mapping of names to curves through the same points), so a
few compiles cover 2-D and 3-D data of 5, 8, 12 and 15 points, exact and rounded,
the nine methods of chapter 4 and both weightings.

The symbolic weights are checked as mathematics: w_i·P_i and the coefficients of
x(u) are linear forms in w_0 … w_n that give the curve's exact numbers under the
substitution beside them, and the LaTeX, read back by SymPy's parser with its
definitions substituted, is the same function.
"""

from __future__ import annotations

import itertools
import re
import subprocess

import pytest
import sympy

import symnurbs
from symnurbs.io import latex
from symnurbs.cli import main
from symnurbs.errors import UnsupportedCurveError
from symnurbs.io.latex.layout import width
from symnurbs.io.latex.symbolic import symbolic_weights, weight_symbol

from test_latex import canonical, cases_rows, parse, pdflatex_or_skip, resolve, same_polynomial, split_dfrac

TOLERANCE = 2.0  # pt

POINTS_5 = [(0, 0), (1, 2), (3, 2), (4, 0), (5, 3)]
POINTS_12 = [(2 * i + i % 2, (7 * i * i) % 13 - 5) for i in range(12)]
POINTS_15 = [(3 * i - (i % 3), (5 * i * i + 3) % 17 - 8) for i in range(15)]
POINTS_3D = [(i, (7 * i * i) % 11 - 4, (3 * i) % 5 - 2) for i in range(8)]

METHODS = list(itertools.product(("uniform", "chord", "centripetal"), ("uniform", "average", "centroid")))


def curves(points, methods, weights="centroid", degree=3):
    return {f"{param}, {knots} knots, {weights} weights": symnurbs.interpolate(
        points, degree, parametrization=param, knots=knots, weights=weights) for param, knots in methods}


def overfull(tmp_path, name: str, text: str) -> list[float]:
    """Compile ``text`` with pdflatex; the widths of its overfull lines, from the log."""
    pdflatex = pdflatex_or_skip()
    (tmp_path / f"{name}.tex").write_text(text, encoding="utf-8")
    run = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", f"{name}.tex"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=300)
    log = (tmp_path / f"{name}.log").read_text(errors="replace")
    assert run.returncode == 0, log[-3000:]
    assert "! " not in log
    assert (tmp_path / f"{name}.pdf").stat().st_size > 0
    return [float(x) for x in re.findall(r"Overfull \\hbox \(([0-9.]+)pt too wide\)", log)]


DOCUMENTS = {
    "thesis-exact": lambda: latex.thesis_document(digits=None, matrix_digits=None),
    "thesis-rounded": lambda: latex.thesis_document(decimal_comma=True),
    "thesis-symbolic": lambda: latex.thesis_document(digits=None, symbolic_weights=True),
    "5-points-exact-nine-methods": lambda: latex.document(curves(POINTS_5, METHODS, degree=2), digits=None,
                                                          intervals="iso"),
    "12-points-exact": lambda: latex.document(curves(POINTS_12, [("uniform", "uniform"), ("uniform", "average"),
                                                                 ("chord", "uniform"), ("centripetal", "uniform")]),
                                              digits=None),
    "12-points-rounded-nine-methods": lambda: latex.document(curves(POINTS_12, METHODS, "unit"), digits=2),
    "15-points-exact": lambda: latex.document(curves(POINTS_15, [("uniform", "uniform"), ("chord", "uniform")]),
                                              digits=None),
    "15-points-exact-unit": lambda: latex.document(curves(POINTS_15, [("uniform", "average")], "unit"), digits=None),
    # centroid knots (slow to write: their basis is irrational) in the 12-point document only
    "15-points-rounded-six-methods": lambda: latex.document(
        curves(POINTS_15, [m for m in METHODS if m[1] != "centroid"]), digits=2),
    "15-points-symbolic": lambda: latex.document(curves(POINTS_15, [("uniform", "uniform"), ("centripetal", "uniform")]),
                                                 digits=None, symbolic_weights=True),
    "3d-exact": lambda: latex.document(curves(POINTS_3D, [("uniform", "uniform"), ("uniform", "average"),
                                                          ("centripetal", "average")]), digits=None),
    "3d-rounded-nine-methods": lambda: latex.document(curves(POINTS_3D, METHODS), digits=3, decimal_comma=True),
    "3d-symbolic-rounded": lambda: latex.document(curves(POINTS_3D, [("uniform", "average")], "unit"), digits=2,
                                                  symbolic_weights=True),
}


@pytest.mark.parametrize("name", sorted(DOCUMENTS))
def test_documents_fit_the_page(tmp_path, name):
    widths = overfull(tmp_path, name, DOCUMENTS[name]())
    assert not [w for w in widths if w > TOLERANCE], f"{name}: overfull lines {sorted(widths)[-5:]} pt"


def test_formula_functions_fit_the_page(tmp_path):
    # every formula function, exact, in a display of its own (they carry their "where")
    curve = symnurbs.thesis.curve()
    chord = symnurbs.thesis.curve("chord")
    big = symnurbs.interpolate(POINTS_15, 3)
    formulas = [
        latex.parameter_vector(chord), latex.knot_vector(big), latex.weights(big),
        latex.collocation_matrix(big), latex.collocation_matrix(curve), latex.collocation_system(curve),
        latex.collocation_system(big, digits=2), latex.coordinate_functions(curve),
        latex.coordinate_function(big, 1), latex.coordinate_function(big, 1, symbolic_weights=True),
        latex.rational_basis_function(curve.rational_basis()[4]),
        latex.rational_basis_function(big.rational_basis()[7], symbolic_weights=True),
        latex.span_function(curve.coordinates()[2]), latex.matrix(big.basis_matrix),
    ]
    body = "\n".join(rf"\[ {f} \]" for f in formulas)
    tables = latex.control_point_table(big) + "\n\n" + latex.control_point_table(curve, symbolic_weights=True)
    text = ("\\documentclass[a4paper,11pt]{article}\n\\usepackage{amsmath}\n\\setlength{\\textwidth}{16cm}\n"
            "\\setlength{\\oddsidemargin}{0cm}\n\\setcounter{MaxMatrixCols}{20}\n\\allowdisplaybreaks\n"
            f"\\begin{{document}}\n{body}\n\n{tables}\n\\end{{document}}\n")
    widths = overfull(tmp_path, "formulas", text)
    assert not [w for w in widths if w > TOLERANCE], sorted(widths)[-5:]


def test_width_estimate_is_an_upper_bound(tmp_path):
    # one formula per line at its natural width: pdflatex's measure (\wd of an
    # \hbox) never exceeds the estimate
    samples = [r"x(u) = \dfrac{-4126.69u^3 + 1441.84u^2 - 92.04u + 2.53}{22.75u^3 + 12.29u^2 - 7.50u + 2.53}",
               latex.number(symnurbs.thesis.curve().weights[3]),
               r"\frac{1}{102465}\left(17747942\sqrt[4]{3700} - 4108006\sqrt[4]{6436} + 33053859\sqrt[4]{6760}\right)",
               latex.parameter_vector(symnurbs.thesis.curve("centripetal"), digits=2),
               r"\left[\frac{26w_{0} + 210w_{1} - 225w_{2} + 21w_{3} - 2w_{4}}{252}; 5w_{4}\right]"]
    body = "\n".join(rf"\setbox0\hbox{{$\displaystyle {s}$}}\typeout{{WIDTH {k} \the\wd0}}" for k, s in enumerate(samples))
    pdflatex = pdflatex_or_skip()
    (tmp_path / "w.tex").write_text("\\documentclass[11pt]{article}\n\\usepackage{amsmath}\n\\begin{document}\n"
                                    f"{body}\n\\end{{document}}\n", encoding="utf-8")
    run = subprocess.run([pdflatex, "-interaction=nonstopmode", "w.tex"], cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    measured = {int(k): float(v) for k, v in re.findall(r"WIDTH (\d+) ([0-9.]+)pt", run.stdout)}
    assert len(measured) == len(samples), run.stdout[-2000:]
    for k, s in enumerate(samples):
        assert measured[k] <= width(s), (s, measured[k], width(s))


def test_control_point_table_of_one_curve_has_no_empty_heading():
    table = latex.control_point_table(symnurbs.interpolate(POINTS_5, 2))
    assert r"& \\ \hline" not in table and r"\hline" not in table
    assert table.splitlines()[1].startswith(r"$\mathbf{P}_{0}$")


def test_thesis_look_is_kept_where_it_fits():
    # the 2-decimal document writes every number out, as the thesis does
    text = latex.thesis_document(decimal_comma=True)
    assert "where" not in text and r"\gamma" not in text
    assert r"\begin{pmatrix} 1 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 \\ 0{,}022 & 0{,}528" in text


def test_named_constants_are_defined_once_and_read_back_exactly():
    # the exact thesis x(u), y(u): coefficients named a_{s,k}, b_{s,k}, d_{s,k}, each defined once
    names = re.findall(r"([a-z]_\{\d+,\d+\}) &=", latex.coordinate_functions(symnurbs.thesis.curve()))
    assert names and len(names) == len(set(names))
    assert {n[0] for n in names} == {"a", "b", "d"}
    curve = symnurbs.interpolate(POINTS_5, 2)
    main_text, values = resolve(latex.coordinate_function(curve, 1))
    assert values
    for (row, _), piece in zip(cases_rows(main_text), curve.coordinates()):
        numerator, denominator = split_dfrac(row)
        assert same_polynomial(parse(numerator).subs(values), [c.exact for c in piece.numerators[1]])
        assert same_polynomial(parse(denominator).subs(values), [c.exact for c in piece.denominator])


# -- symbolic weights ------------------------------------------------------------------


SYMBOLIC_CURVES = {
    "thesis": lambda: symnurbs.thesis.curve(),
    "3d-average-knots": lambda: symnurbs.interpolate(POINTS_3D, 3, knots="average"),
    "5-points-degree-2": lambda: symnurbs.interpolate(POINTS_5, 2),
    "12-points-unit": lambda: symnurbs.interpolate(POINTS_12, 3, weights="unit"),
}


@pytest.mark.parametrize("name", sorted(SYMBOLIC_CURVES))
def test_symbolic_forms_give_the_exact_numbers(name):
    curve = SYMBOLIC_CURVES[name]()
    s = symbolic_weights(curve)
    assert s.symbols == tuple(weight_symbol(i) for i in range(len(curve.points)))
    assert all(w.is_positive for w in s.symbols)
    for i, row in enumerate(s.homogeneous):
        for d, form in enumerate(row):
            assert sympy.Poly(form, *s.symbols).is_linear or form == 0
            assert all(c.is_Rational for c in sympy.Poly(form, *s.symbols).coeffs()) if form != 0 else True
            assert canonical(form.subs(s.values)) == canonical(curve.homogeneous_control_points[i][d].exact)
            assert canonical(sympy.expand(s.control_points[i][d].subs(s.values) * curve.weights[i])) == \
                canonical(curve.homogeneous_control_points[i][d].exact)
    for (span, nums, den), piece in zip(s.coordinates, curve.coordinates()):
        assert span == piece.span
        for k, c in enumerate(den):
            assert canonical(c.subs(s.values)) == canonical(piece.denominator[k].exact)
        for d in range(curve.dimension):
            for k, c in enumerate(nums[d]):
                assert canonical(c.subs(s.values)) == canonical(piece.numerators[d][k].exact)


def test_symbolic_interpolation_conditions():
    # the ends: P_0 = Q_0, P_n = Q_n whatever the weights
    curve = symnurbs.interpolate(POINTS_3D, 3)
    s = symbolic_weights(curve)
    assert [sympy.simplify(x) for x in s.control_points[0]] == list(curve.points[0])
    assert [sympy.simplify(x) for x in s.control_points[-1]] == list(curve.points[-1])


def test_symbolic_latex_reads_back_exactly():
    curve = symnurbs.interpolate(POINTS_5, 2)
    text = latex.coordinate_function(curve, 0, symbolic_weights=True)
    # each weight defined once, exactly and to 2 places
    for i, w in enumerate(curve.weights):
        assert text.count(rf"w_{{{i}}} &= {latex.number(w)} \doteq {latex.number(w, digits=2)}") == 1
    cleaned = re.sub(r" \\doteq [0-9.]+", "", text)
    main_text, values = resolve(cleaned)
    for (row, _), piece in zip(cases_rows(main_text), curve.coordinates()):
        numerator, denominator = split_dfrac(row)
        assert same_polynomial(parse(numerator).subs(values), [c.exact for c in piece.numerators[0]])
        assert same_polynomial(parse(denominator).subs(values), [c.exact for c in piece.denominator])


def test_symbolic_rational_basis_is_the_thesis_form():
    curve = symnurbs.thesis.curve()
    main_text, values = resolve(latex.rational_basis_function(curve.rational_basis()[0], symbolic_weights=True))
    numerator, denominator = split_dfrac(cases_rows(main_text)[0][0])
    assert numerator == r"-w_{0}(6u - 1)^3"  # w_0·N_{0,3}, as section 3.4 writes it
    # the denominator is Σ_j w_j N_{j,3}(u) on the first span, the w_j symbols
    expected = sum(sympy.Symbol(f"w_{{{j}}}") * f.polynomial(0, symnurbs.u) for j, f in enumerate(curve.basis()))
    assert sympy.expand(parse(denominator).subs(values) - expected) == 0


def test_symbolic_weights_refuse_irrational_paths(tmp_path, capsys):
    chord = symnurbs.thesis.curve("chord")
    with pytest.raises(UnsupportedCurveError, match="rational parameters and knots"):
        symbolic_weights(chord)
    with pytest.raises(UnsupportedCurveError, match="chord parameters"):
        latex.coordinate_function(chord, 0, symbolic_weights=True)
    # a document keeps such a curve's numbers, and says so
    data = tmp_path / "p.csv"
    data.write_text("0 0\n1 2\n3 2\n4 0\n5 3\n", encoding="utf-8")
    out = tmp_path / "p.tex"
    assert main(["latex", str(data), "--degree", "2", "--param", "chord", "--symbolic-weights", "-o", str(out)]) == 0
    text = out.read_text(encoding="utf-8")
    assert "keep their numbers" in text and r"w_{1}\mathbf{P}_{1}" not in text
    assert not [w for w in overfull(tmp_path, "p", text) if w > TOLERANCE]


def test_cli_symbolic_weights(tmp_path):
    out = tmp_path / "t.tex"
    assert main(["latex", "thesis", "--symbolic-weights", "-o", str(out)]) == 0
    text = out.read_text(encoding="utf-8")
    assert text == latex.thesis_document(symbolic_weights=True)
    assert r"$w_{3}\mathbf{P}_{3}$" in text and r"-w_{0}(6u - 1)^3" in text
    assert text.count(r"w_{0} &= ") == 1  # defined once, in the weights section
