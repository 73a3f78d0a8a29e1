r"""``symnurbs latex … --derivations ID …``: the derivations of ``symnurbs explain``
as the document's last section, fitted to the page (issue 13, item 5).

Every document is compiled by pdflatex and its log read for ``Overfull \hbox``
(as tests/test_latex_fit.py does); a control compiles the same formulas unbroken
and sees them overflow, so the check has teeth.  The breaking keeps the
mathematics: a broken formula, read back by SymPy's LaTeX parser, is the same
number.  The value a derivation ends with is the value ``check ID`` holds.
"""

from __future__ import annotations

import re

import pytest
import sympy

import symnurbs
from symnurbs.io import latex
from symnurbs.checking.explain import explain
from symnurbs.checking.quantities import Construction, quantity
from symnurbs.cli import main
from symnurbs.io.latex.breaking import INDENT, break_formula, display
from symnurbs.io.latex.derivations import ROOM, prose
from symnurbs.io.latex.formulas import escape
from symnurbs.io.latex.layout import width

from test_explain import same_value
from test_latex import parse
from test_latex_fit import TOLERANCE, overfull

THESIS = Construction.thesis()
POINTS_6 = [(0, 0), (1, 2), (3, 2), (4, 0), (5, 3), (7, 1)]
POINTS_3D = [(0, 0, 0), (1, 2, 1), (3, 2, -1), (4, 0, 2), (5, 3, 0), (7, 1, 1)]

#: one id of every kind of ``check --list``, on the thesis example
THESIS_IDS = ["Q[2].x", "H[chord][3]", "H[centripetal][5]", "U[4]", "T.x", "w[2]", "N[4,2]@[1/3,1/2]",
              "N[3,3]@1", "R[2,3]@1", "R[4,3]@[1/3,1/2].den.u^0", "matrix[4][5]", "matrix[chord][2][3]",
              "P[1].y", "P[chord][4].x", "x(u)@[1/3,1/2]", "y(u)@1.u^2"]


def _csv(tmp_path, points, name="points.csv"):
    path = tmp_path / name
    header = "x,y,z" if len(points[0]) == 3 else "x,y"
    path.write_text(header + "\n" + "\n".join(",".join(str(c) for c in p) for p in points) + "\n")
    return str(path)


def _cli_document(tmp_path, capsys, argv) -> str:
    out = tmp_path / "doc.tex"
    assert main(["latex", *argv, "-o", str(out)]) == 0, capsys.readouterr().err
    return out.read_text(encoding="utf-8")


def _fits(tmp_path, name, text):
    widths = overfull(tmp_path, name, text)
    assert all(w <= TOLERANCE for w in widths), widths


# -- the document ----------------------------------------------------------------------


def test_thesis_document_with_every_kind_of_id(tmp_path, capsys):
    text = _cli_document(tmp_path, capsys, ["thesis", "--derivations", *THESIS_IDS])
    assert text.count(r"\section{Derivations}") == 1
    assert text.index(r"\section{Derivations}") > text.index(r"\section{Analytic expression}")
    for qid in THESIS_IDS:
        assert rf"\subsection*{{\texttt{{{escape(qid)}}}}}" in text
    _fits(tmp_path, "thesis", text)


@pytest.mark.parametrize("options", [
    ["--exact", "--decimal-comma", "--intervals", "iso", "--form", "expanded"],
    ["--digits", "4", "--matrix-digits", "2", "--symbolic-weights", "--intervals", "thesis"],
])
def test_every_number_option(tmp_path, capsys, options):
    ids = ["H[chord][3]", "w[8]", "P[1].y", "x(u)@[1/3,1/2]"]
    text = _cli_document(tmp_path, capsys, ["thesis", *options, "--derivations", *ids])
    section = text[text.index(r"\section{Derivations}"):]
    if "--decimal-comma" in options:
        assert "1{,}80277563773199" in section and not re.search(r"\d\.\d", section)
    else:
        assert "1.80277563773199" in section
    # the section says what it writes otherwise than the sections above
    if "--intervals" in options:
        assert "The sections above write the spans" in section
    if "--symbolic-weights" in options:
        assert "not the symbols $w_i$" in section
    _fits(tmp_path, "options", text)


def test_data_file_with_centroid_knots_and_chord(tmp_path, capsys):
    """Irrational knots: their long exact forms are named u_t in the formulas,
    defined once in the knot vector's step, and broken over rows."""
    data = _csv(tmp_path, POINTS_6)
    ids = ["U[4]", "N[3,3]@1", "R[2,3]@1", "P[1].y", "x(u)@1", "matrix[5][4]"]
    text = _cli_document(tmp_path, capsys, [data, "--param", "chord", "--knots", "centroid", "--derivations", *ids])
    section = text[text.index(r"\section{Derivations}"):]
    assert r"u_{4} =" in section and r"\begin{align*}" in section
    _fits(tmp_path, "centroid", text)


def test_degree_2_unit_weights_and_3d(tmp_path, capsys):
    text = _cli_document(tmp_path, capsys, [_csv(tmp_path, POINTS_6), "--degree", "2", "--weights", "unit",
                                            "--param", "centripetal", "--derivations", "P[2].y", "N[1,2]@1", "w[3]"])
    _fits(tmp_path, "degree2", text)
    text = _cli_document(tmp_path, capsys, [_csv(tmp_path, POINTS_3D, "p3.csv"), "--derivations", "P[2].z", "z(u)@1",
                                            "T.z"])
    assert r"\texttt{z(u)@1}" in text
    _fits(tmp_path, "3d", text)


def test_the_check_has_teeth(tmp_path):
    """The same formulas as single displays, unbroken, overflow the page."""
    curve = symnurbs.interpolate(POINTS_6, 3, knots="centroid")
    construction = Construction.of(POINTS_6, 3, "uniform", "centroid", "centroid")
    steps = explain("P[1].y", construction).steps + explain("N[3,3]@1", construction).steps
    wide = [s.latex for s in steps if width(s.latex) > ROOM]
    assert wide
    body = "\n".join(rf"\[ {tex} \]" for tex in wide)
    plain = latex.document(curve).replace(r"\end{document}", body + "\n" + r"\end{document}")
    assert max(overfull(tmp_path, "unbroken", plain)) > 50


def test_python_api_and_values_are_the_checked_values():
    """``document(…, derivations=[explain(…)])``; each derivation ends with the
    value ``check ID`` holds, and the document writes it."""
    derivations = [explain(qid, THESIS) for qid in ("U[4]", "w[2]", "P[1].y", "R[2,3]@1")]
    for d in derivations:
        assert same_value(d, d.id, THESIS)
    text = latex.thesis_document(derivations=derivations)
    assert r"\noindent Value of \texttt{U[4]}:" + "\n" + r"\[ \frac{1}{6} \]" in text
    w2 = quantity("w[2]", THESIS).value
    assert w2.decimal(15) == "1.51124690206812" and r"\approx 1.51124690206812 \]" in text
    assert latex.document(symnurbs.thesis.curves()["uniform"]).count("Derivations") == 0


# -- errors ----------------------------------------------------------------------------


@pytest.mark.parametrize("argv, words", [
    (["thesis", "--derivations", "U[4]", "foo"], ["'foo'", "ids look like", "N[4,2]@[1/3,1/2]"]),
    (["thesis", "--derivations", "P[1]"], ["'P[1]'", "[i].x"]),
    (["thesis", "--derivations", "N[99,3]@1"], ["N[99,3]@1", "out of range"]),
    (["thesis", "--derivations", "H[bogus][1]"], ["'bogus'", "uniform, chord, centripetal"]),
    (["thesis", "--derivations", " "], ["quantity ids such as"]),
    (["DATA", "--derivations", "z(u)@1"], ["z(u)"]),
])
def test_bad_ids_exit_2_naming_the_id(tmp_path, capsys, argv, words):
    argv = [_csv(tmp_path, POINTS_6) if a == "DATA" else a for a in argv]
    assert main(["latex", *argv, "-o", str(tmp_path / "never.tex")]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "Traceback" not in captured.err
    assert captured.err.startswith("symnurbs: error: --derivations: ") and captured.err.count("\n") == 1
    for word in words:
        assert word in captured.err
    assert not (tmp_path / "never.tex").exists()


# -- breaking formulas -----------------------------------------------------------------


def _plain(rows) -> str:
    text = " ".join(rows)
    for sized, plain in ((r"\Bigl(", "("), (r"\Bigr)", ")"), (r"\bigl(", "("), (r"\bigr)", ")"), (r"\Big/", "/")):
        text = text.replace(sized, plain)
    return text


@pytest.mark.parametrize("tex", [
    " + ".join(rf"\frac{{\sqrt{{{k}}}}}{{{k + 1}}}" for k in range(2, 40)),
    r"\frac{" + " + ".join(rf"\sqrt{{{k}}}" for k in range(2, 30)) + "}{" + " + ".join(str(k) for k in range(1, 60)) + "}",
    r"\frac{1}{3} \cdot \left(" + " + ".join(rf"\frac{{{k}}}{{{k + 2}}}" for k in range(1, 40)) + r"\right)",
])
def test_broken_rows_fit_and_keep_the_value(tex):
    rows = break_formula(tex, 300.0)
    assert len(rows) > 1
    assert width(rows[0]) <= 300.0 and all(width(r) <= 300.0 - INDENT for r in rows[1:])
    assert sympy.expand(parse(_plain(rows)) - parse(tex)) == 0


def test_lists_break_after_a_separator_not_inside_an_item():
    items = [rf"\frac{{\sqrt{{{k}}}}}{{6}} \approx 1.{k:014d}" for k in range(2, 14)]
    rows = break_formula(r"w = \left(" + r",\ ".join(items) + r"\right)", ROOM)
    assert len(rows) > 2
    for row in rows[:-1]:
        assert row.rstrip().endswith(",")
    assert display(r"x = 1", ROOM) == r"\[ x = 1 \]"
    assert display(r"w = \left(" + r",\ ".join(items) + r"\right)", ROOM).startswith(r"\begin{align*}")


def test_prose_puts_names_in_math():
    assert prose("level 0 (eq. (1)) on ⟨1/3, 1/2)") == r"level 0 (eq. (1)) on $\langle$1/\allowbreak{}3, 1/\allowbreak{}2)"
    assert prose("chord lengths d_j = |Q_{j-1}Q_j|") == r"chord lengths $d_{j}$ = $|$$Q_{j-1}$$Q_{j}$$|$"
    assert prose("coefficient of u^2 in N_4,2") == r"coefficient of $u^{2}$ in $N_{4,2}$"


def test_cases_stay_cases_while_they_fit_and_go_one_a_row_when_not():
    narrow = " \\\\ ".join(rf"{k}u^3 - \frac{{{k}}}{{7}}u^2 & u \in \langle \frac{{{k}}}{{9}}, \frac{{{k + 1}}}{{9}} )"
                            for k in range(1, 9))
    tex = rf"N_{{2,3}}(u) = \begin{{cases}} {narrow} \end{{cases}}"
    assert width(tex) > ROOM and break_formula(tex, ROOM) == [tex]  # the estimate adds up the rows; a case fits
    wide = " + ".join(rf"\frac{{{j}}}{{{j + 7}}}u^{{{j}}}" for j in range(1, 16))
    pieces = " \\\\ ".join(rf"{k} + {wide} & u \in \langle \frac{{{k}}}{{9}}, \frac{{{k + 1}}}{{9}} )" for k in range(1, 9))
    tex = rf"N_{{2,3}}(u) = \begin{{cases}} {pieces} \end{{cases}}"
    rows = break_formula(tex, ROOM)
    assert not any(r"\begin{cases}" in r for r in rows)
    assert width(rows[0]) <= ROOM and all(width(r) <= ROOM - INDENT for r in rows[1:])
    assert sum(r.count(r"u\in") + r.count(r"u \in") for r in rows) == 8


def test_standard_input(tmp_path, capsys, monkeypatch):
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO("x,y\n" + "\n".join(f"{x},{y}" for x, y in POINTS_6) + "\n"))
    text = _cli_document(tmp_path, capsys, ["-", "--degree", "2", "--derivations", "P[1].x"])
    construction = Construction.of(POINTS_6, 2, "uniform", "uniform", "centroid")
    value = quantity("P[1].x", construction).value
    assert same_value(explain("P[1].x", construction), "P[1].x", construction)
    assert value.decimal(15) in text


def test_explain_latex_is_the_fitted_fragment(tmp_path, capsys):
    """``symnurbs explain ID --format latex`` writes the same fitted steps, a
    fragment that fits a 16 cm line (here in the document's own preamble)."""
    data = _csv(tmp_path, POINTS_6)
    fragments = []
    for qid in ("U[4]", "P[1].y", "x(u)@1"):
        assert main(["explain", qid, "--data", data, "--knots", "centroid", "--format", "latex"]) == 0
        fragments.append(capsys.readouterr().out)
    assert all(f.startswith(r"\begin{sloppypar}") for f in fragments)
    assert r"\begin{align*}" in "".join(fragments)
    curve = symnurbs.interpolate(POINTS_6, 3, knots="centroid")
    text = latex.document(curve).replace(r"\end{document}", "\n".join(fragments) + r"\end{document}")
    _fits(tmp_path, "fragments", text)
