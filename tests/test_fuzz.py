"""A fuzz of the command line against the independent reference (issue 26).

A seeded generator (:func:`strategies.fuzz_case`) draws data sets as a tester has
them -- 2-D and 3-D, 4 to 40 points, integer, decimal and fraction coordinates;
random walks, smooth curves, mirror and point symmetry, collinear points,
near-coincident pairs, equal chords, magnitudes 10⁶ and 10⁻⁶ -- with a degree from
1 to 5 and every parametrization, knot vector and weighting.  Each case goes
through ``symnurbs`` in every format and is checked against ``tests/reference.py``
(mpmath, 30 digits, no symnurbs code):

* ``interpolate --format json``: every control point to 12 digits; a refusal
  only where the reference's system is singular too, one line, no traceback;
* ``interpolate`` (text): an answer;
* ``export --to csv``: the certified samples C(u_k);
* ``export --to c / js / python``: compiled (cc), run (node), imported, and
  evaluated; within 10 times the error the file's header states it measured, and a
  warning on standard error exactly when that exceeds 10⁻⁹ of the data's size;
* ``export --to 3dm / dxf / geomdl``: read back by rhino3dm, ezdxf, geomdl; a
  warning exactly when de Boor in doubles loses the curve;
* ``export --to glsl``: glslangValidator accepts it; ``svg``: well-formed XML;
* ``latex --exact`` (cases up to 12 points): compiles with no overfull box.

CI runs :data:`CASES` small cases (a few seconds); ``make fuzz`` runs
``SYMNURBS_FUZZ`` (default 60) of any size.  A failure of the kinds issue 26
assigns elsewhere (items 1, 4, 5, 7: rounding ties, undecided zeros) is an
expected failure naming its item, not a pass.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest

import reference
from strategies import fuzz_case
from symnurbs.cli import program

#: Large mode: ``make fuzz`` sets SYMNURBS_FUZZ to the number of cases.
LARGE = int(os.environ.get("SYMNURBS_FUZZ", "0"))
SEED = int(os.environ.get("SYMNURBS_FUZZ_SEED", "26"))
CASES = LARGE or 3
MAX_POINTS = 40 if LARGE else 7
LATEX_POINTS = 12 if LARGE else 5

#: Messages of failures issue 26 assigns to the ``zeros`` work (items 1, 4, 5, 7).
ELSEWHERE = {
    "rounding tie": "issue 26 item 1: a rounding tie is not decided exactly",
    "cannot separate the value from zero": "issue 26 item 4: an undecided zero",
    "not separated from zero": "issue 26 item 4: an undecided zero",
    "weight is 0": "issue 26 item 7: a zero centroid weight",
}


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = program.main(list(argv))
    return status, out.getvalue(), err.getvalue()


def run_bytes(path: Path, *argv: str) -> tuple[int, str]:
    """A command writing to ``path`` (binary formats too)."""
    status, _, err = run(*argv, "-o", str(path))
    return status, err


def elsewhere(message: str) -> str | None:
    return next((reason for key, reason in ELSEWHERE.items() if key in message), None)


def size_of(points) -> float:
    return max(abs(float(c)) for q in points for c in q) or 1.0


def close(got, want, tolerance: float) -> bool:
    return all(abs(float(g) - float(w)) <= tolerance for g, w in zip(got, want))


def header_error(text: str) -> tuple[float, bool]:
    """(the error the header states, whether it says that is too much)."""
    flat = " ".join(text.split())
    match = re.search(r"[Mm]easured error ([0-9.e+-]+|inf)", flat)
    assert match, "the header states no measured error"
    return float(match.group(1)), "MORE THAN" in flat


C_MAIN = r"""
#include <stdio.h>
#include <stdlib.h>
#include "curve.c"
int main(int argc, char **argv)
{
    double point[curve_DIMENSION];
    int i, k;
    for (i = 1; i < argc; i++) {
        if (curve_eval(strtod(argv[i], NULL), point) != 0) { printf("outside\n"); continue; }
        for (k = 0; k < curve_DIMENSION; k++) printf(k ? " %.17g" : "%.17g", point[k]);
        printf("\n");
    }
    return 0;
}
"""

JS_MAIN = """
import { evaluate } from './curve.mjs';
console.log(JSON.stringify(JSON.parse(process.argv[2]).map((u) => evaluate(u))));
"""


def evaluate_code(to: str, path: Path, us: list[float]) -> list[list[float]]:
    """The exported file run by its real client at ``us``."""
    folder = path.parent
    if to == "c":
        (folder / "main.c").write_text(C_MAIN, encoding="utf-8")
        binary = folder / "probe"
        done = subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-o",
                               str(binary), str(folder / "main.c")], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        lines = subprocess.run([str(binary), *map(repr, us)], capture_output=True, text=True, check=True).stdout
        return [[float(x) for x in line.split()] for line in lines.splitlines()]
    if to == "js":
        (folder / "main.mjs").write_text(JS_MAIN, encoding="utf-8")
        done = subprocess.run(["node", str(folder / "main.mjs"), json.dumps(us)], capture_output=True, text=True,
                              cwd=folder)
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)
    import importlib.util

    import numpy

    spec = importlib.util.spec_from_file_location(f"fuzz_{abs(hash(path))}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.evaluate(numpy.array(us)).tolist()


def evaluate_library(to: str, path: Path, us: list[float], dimension: int) -> list[list[float]]:
    if to == "3dm":
        import rhino3dm

        shape = list(rhino3dm.File3dm.Read(str(path)).Objects)[0].Geometry
        return [[c for c in (shape.PointAt(u).X, shape.PointAt(u).Y, shape.PointAt(u).Z)][:dimension] for u in us]
    if to == "dxf":
        import ezdxf
        from ezdxf.math import BSpline

        spline = list(ezdxf.readfile(str(path)).modelspace().query("SPLINE"))[0]
        shape = BSpline(control_points=spline.control_points, order=spline.dxf.degree + 1,
                        knots=list(spline.knots), weights=list(spline.weights) or None)
        return [list(shape.point(u))[:dimension] for u in us]
    from geomdl import exchange

    return [list(exchange.import_json(str(path))[0].evaluate_single(u)) for u in us]


def tools_or_fail(*names: str) -> None:
    missing = [n for n in names if shutil.which(n) is None]
    if missing:
        pytest.fail(f"the fuzz needs {', '.join(missing)} (installed by .ci/run)")


def check_case(case, tmp_path: Path) -> None:
    points, degree, param, knots, weights = case.points, case.degree, case.param, case.knots, case.weights
    data = tmp_path / "points.csv"
    data.write_text("\n".join(",".join(case.texts[i]) for i in range(len(points))) + "\n", encoding="utf-8")
    options = ["--degree", str(degree), "--param", param, "--knots", knots, "--weights", weights]
    try:
        ref = reference.reference_curve(points, degree, param, knots, weights, dps=30)
    except ValueError as error:
        ref = error

    status, out, err = run("interpolate", str(data), *options, "--format", "json", "--digits", "12")
    if isinstance(ref, ValueError):
        assert status == 2 and err.count("\n") == 1 and "Traceback" not in err, (str(ref), err)
        return
    if status != 0 and elsewhere(err):
        pytest.xfail(f"{elsewhere(err)}: {err.strip()[:200]}")
    assert status == 0, err
    size = size_of(points)
    with mpmath.workdps(40):
        for ours, theirs in zip(json.loads(out)["control_points"], ref["control_points"]):
            for a, b in zip(ours, theirs):
                scale = max(abs(b), 1e-300)
                assert abs(mpmath.mpf(a["decimal"]) - b) <= mpmath.mpf("1e-11") * scale, (a, b)

    status, out, err = run("interpolate", str(data), *options)
    assert status == 0 and "P_" in out.replace("P[", "P_"), err

    def at(u: float) -> list[float]:
        with mpmath.workdps(40):
            return [float(x) for x in reference.evaluate(ref, mpmath.mpf(u))]

    status, err = run_bytes(tmp_path / "samples.csv", "export", str(data), *options, "--to", "csv", "--samples", "5")
    assert status == 0, err
    rows = (tmp_path / "samples.csv").read_text().splitlines()[1:]
    for row in rows:
        u, *xyz = map(float, row.split(","))
        assert close(xyz, at(u), 1e-13 * size + 1e-300), (u, xyz, at(u))

    us = sorted({0.0, 1.0, 0.37, 0.5, 0.91, *[float(h) for h in ref["parameters"]][:6]})
    want = [at(u) for u in us]
    tools_or_fail("cc", "node", "glslangValidator")
    for to, suffix in (("c", ".c"), ("js", ".mjs"), ("python", ".py")):
        path = tmp_path / f"curve{suffix}"
        status, err = run_bytes(path, "export", str(data), *options, "--to", to)
        assert status == 0, err
        stated, too_much = header_error(path.read_text(encoding="utf-8"))
        assert ("warning" in err) == too_much, (to, err)
        got = evaluate_code(to, path, us)
        worst = max(max(abs(g - w) for g, w in zip(p, q)) for p, q in zip(got, want))
        assert worst <= max(10 * stated, 1e-15 * size), (to, worst, stated)
        if not too_much:
            assert worst <= 1e-8 * size, (to, worst)
    for to in ("3dm", "dxf", "geomdl"):
        if to != "geomdl" and case.dimension > 3:
            continue
        path = tmp_path / f"curve.{to}"
        status, err = run_bytes(path, "export", str(data), *options, "--to", to)
        assert status == 0, err
        got = evaluate_library(to, path, us, case.dimension)
        worst = max(max(abs(g - w) for g, w in zip(p, q)) for p, q in zip(got, want))
        if "warning" not in err:
            assert worst <= 1e-7 * size, (to, worst, err)
    path = tmp_path / "curve.glsl"
    status, err = run_bytes(path, "export", str(data), *options, "--to", "glsl")
    assert status == 0, err
    header_error(path.read_text(encoding="utf-8"))
    use = {2: "curve_eval(0.25), 0.0", 3: "curve_eval(0.25)"}[case.dimension]
    shader = tmp_path / "probe.vert"
    shader.write_text("#version 330 core\n" + path.read_text(encoding="utf-8")
                      + f"\nvoid main()\n{{\n    gl_Position = vec4({use}, 1.0);\n}}\n", encoding="utf-8")
    done = subprocess.run(["glslangValidator", str(shader)], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout
    status, err = run_bytes(tmp_path / "curve.svg", "export", str(data), *options, "--to", "svg")
    assert status == 0, err
    ElementTree.parse(tmp_path / "curve.svg")

    if len(points) <= LATEX_POINTS:
        tex = tmp_path / "curve.tex"
        status, err = run_bytes(tex, "latex", str(data), *options, "--exact")
        if status != 0 and elsewhere(err):
            pytest.xfail(f"{elsewhere(err)}: {err.strip()[:200]}")
        assert status == 0, err
        assert_compiles_without_overfull(tex)


def assert_compiles_without_overfull(tex: Path) -> None:
    pdflatex = shutil.which("pdflatex")
    if pdflatex is None:
        pytest.fail("pdflatex is missing (.ci/run installs texlive-latex-base)")
    done = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", tex.name], cwd=tex.parent,
                          capture_output=True, text=True, timeout=600)
    log = tex.with_suffix(".log").read_text(errors="replace")
    assert done.returncode == 0, done.stdout[-2000:]
    overfull = re.findall(r"Overfull \\[hv]box \(([\d.]+)pt too wide\)[^\n]*", log)
    assert not overfull, f"{len(overfull)} overfull boxes, widest {max(map(float, overfull))} pt"


@pytest.mark.parametrize("index", range(CASES))
def test_fuzz_case_agrees_with_the_reference_in_every_format(index, tmp_path):
    case = fuzz_case(SEED * 100_003 + index, max_points=MAX_POINTS)
    print(case.describe(), file=sys.stderr)
    check_case(case, tmp_path)


def test_the_generator_covers_the_shape_families():
    families = {fuzz_case(k, max_points=40).family for k in range(200)}
    assert families == {"walk", "smooth", "mirror", "point-symmetric", "collinear", "near-coincident",
                        "equal-chords", "large", "small"}
    kinds = {fuzz_case(k, max_points=40).kind for k in range(200)}
    assert kinds == {"integer", "decimal", "fraction"}
    case = fuzz_case(5, max_points=40)
    assert case.points == [tuple(Fraction(t) for t in row) for row in case.texts]


# -- the minimal cases of issue 26 items 2 and 3, and issue 25 item 4 ----------------

from symnurbs import interpolate  # noqa: E402
from symnurbs.io import latex  # noqa: E402
from symnurbs.io.export import accuracy, code  # noqa: E402
from symnurbs.io.latex.layout import LINE, definition_lines, width  # noqa: E402

#: 7 points of a random walk: chord parameters and centroid knots give basis
#: coefficients of thousands of nodes (the kind of case that ran past 600 s).
WALK = [("1.96", "-2.09"), ("5.39", "-4.66"), ("8.30", "-5.47"), ("9.06", "-5.43"), ("9.73", "-5.83"),
        ("10.54", "-8.29"), ("12.95", "-6.33")]
#: 22 points, degree 5, chord parameters, uniform knots, unit weights: the power form
#: loses 2·10⁻⁹ of the data's size, the B-spline form keeps 4·10⁻¹⁰.
BSPLINE_WINS = ("1.84,2.71;1.98,2.68;5.89,2.22;6.29,4.16;9.73,3.41;11.22,5.43;12.48,7.92;13.12,10.78;15.89,10.47;"
                "17.35,10.72;18.52,10.02;20.78,12.69;24.76,11.85;25.15,12.70;27.09,12.58;28.46,15.02;28.68,14.44;"
                "29.36,13.78;29.58,12.98;33.41,12.08;35.42,12.38;36.17,12.18")
#: 16 points with the same options whose control points are so large that no form in doubles keeps the curve.
LOST = ("0.1,2.95;4.1,3.02;10.1,3.45;14.1,2.67;14.3,5.29;14.4,6.39;14.5,7.32;20.5,7.03;20.6,7.24;26.6,10;"
        "26.7,12.05;26.8,11.67;27,11.7;31,10.74;31.1,10.42;31.2,11.98")


def parse(rows: str):
    return [tuple(Fraction(x) for x in row.split(",")) for row in rows.split(";")]


def test_exact_document_of_centroid_knots_writes_long_expressions_as_decimals(tmp_path):
    curve = interpolate([tuple(map(Fraction, q)) for q in WALK], 3, parametrization="chord", knots="centroid")
    text = latex.document(curve, digits=None)
    assert "more than 150 nodes" in text
    assert r"\doteq" in text and r"\sqrt{7769105}" in text  # radicals where short, decimals where not
    for row in re.findall(r"^\\gamma_\{\d+\} &.*$", text, re.M):
        assert width(row) <= LINE + 60, row[:120]
    tex = tmp_path / "walk.tex"
    tex.write_text(text, encoding="utf-8")
    assert_compiles_without_overfull(tex)


def test_a_long_exact_expression_is_a_certified_decimal():
    import sympy

    from symnurbs.io.latex.typeset import EXACT_NODES, Writer, _size

    big = sum(sympy.sqrt(k) / (k + sympy.sqrt(k + 1)) for k in range(2, 40))
    assert _size(big) > EXACT_NODES
    assert Writer(None, False).number(big) == f"{float(big):.2f}"
    short = sympy.sqrt(2) / (1 + sympy.sqrt(3))
    assert r"\sqrt" in Writer(None, False).number(short)


def test_the_rounded_centroid_of_rational_data_rounds_exactly():
    """T = (7.125, 1): a tie at 2 places, rounded exactly (to even), not refused."""
    curve = interpolate([(0, 0), (7, 1), (10, 3), (Fraction(23, 2), 0)], 1, parametrization="chord",
                        knots="average", weights="unit")
    text = latex.document(curve, digits=None)
    assert r"\left[\frac{57}{8}; 1\right] \doteq \left[7.12; 1.00\right]" in text


def test_a_400_digit_fraction_is_broken_across_rows(tmp_path):
    numerator, denominator = "7" * 400, "3" * 250 + "1"
    rows = definition_lines(r"\gamma_{1}", "=", "", [(True, rf"\frac{{{numerator}}}{{{denominator}}}")])
    assert len(rows) > 4 and all(width(r) <= LINE for r in rows)
    digits = re.sub(r"[^0-9/]", "", "".join(r.replace(r"\big/", "/").split("&=", 1)[-1] for r in rows))
    assert digits == f"1{numerator}/{denominator}" or digits == f"{numerator}/{denominator}"
    body = " \\\\\n".join(rows)
    tex = tmp_path / "long.tex"
    tex.write_text("\\documentclass[a4paper,11pt]{article}\n\\usepackage{amsmath}\n\\setlength{\\textwidth}{16cm}\n"
                   "\\setlength{\\oddsidemargin}{0cm}\n\\begin{document}\n\\begin{align*}\n" + body
                   + "\n\\end{align*}\n\\end{document}\n", encoding="utf-8")
    assert_compiles_without_overfull(tex)


def test_many_small_points_do_not_overflow_the_introduction(tmp_path):
    points = [(Fraction(-7071 + 997 * i, 10**10), Fraction(4377 - 613 * i, 10**10), Fraction(1359 + 77 * i, 2 * 10**9))
              for i in range(12)]
    text = latex.document(interpolate(points, 1, weights="unit"), digits=None)
    tex = tmp_path / "small.tex"
    tex.write_text(text, encoding="utf-8")
    assert_compiles_without_overfull(tex)


def test_each_named_constant_is_defined_once_per_document():
    curve = interpolate([(0, 0), (1, 3), (2, -1), (4, 2), (5, 0), (7, 4)], 3)
    for text in (latex.document(curve, digits=None), latex.document(curve),
                 latex.document(interpolate([tuple(map(Fraction, q)) for q in WALK], 3, parametrization="chord",
                                            knots="centroid"), digits=None)):
        names = re.findall(r"^([a-z\\]+_\{[0-9,]+\}) &[=\\]", text, re.M)
        assert names and len(names) == len(set(names)), sorted(n for n in names if names.count(n) > 1)[:5]


def test_exact_zeros_beside_rounded_zeros_are_explained():
    text = latex.thesis_document()
    assert re.search(r"(?<![\d.])0\.000(?!\d)", text) and "An exact $0$ is zero" in text
    exact = latex.document(interpolate([(0, 0), (1, 2), (3, 2), (4, 0)], 2, weights="unit"), digits=None)
    assert "An exact $0$" not in exact  # no rounded value at all, no note


def test_rows_of_stacked_fractions_are_spaced():
    text = latex.document(interpolate([(0, 0), (1, 2), (3, 2), (4, 0), (6, 1)], 3, weights="unit"), digits=None)
    table = text[text.index(r"\begin{tabular}"):text.index(r"\end{tabular}")]
    assert r"\frac" in table and table.count(r"\\[4pt]") == 5


def _accuracy_of_c(curve, source: str, tmp_path: Path) -> float:
    path = tmp_path / "curve.c"
    path.write_text(source, encoding="utf-8")
    us = accuracy.sample_parameters(curve)
    got = evaluate_code("c", path, us)
    want = accuracy._certified(curve, us)
    return max(max(abs(g - w) for g, w in zip(p, q)) for p, q in zip(got, want))


def test_the_b_spline_form_is_written_where_the_power_form_loses_the_curve(tmp_path):
    tools_or_fail("cc")
    curve = interpolate(parse(BSPLINE_WINS), 5, parametrization="chord", knots="uniform", weights="unit")
    size = 36.17
    power = accuracy.measure(curve, "power")
    assert not power.ok
    chosen = code.choose_form(curve)
    assert chosen.form == "bspline" and chosen.ok
    source = code.c_source(curve)
    assert "B-spline form" in source and "MORE THAN" not in source
    assert _accuracy_of_c(curve, source, tmp_path) <= 1e-9 * size  # cc agrees with what the header says
    lossy = code.c_source(curve, measured=power)
    assert "MORE THAN 1e-09" in lossy
    assert _accuracy_of_c(curve, lossy, tmp_path) > 1e-9 * size  # the power form really loses it


def test_an_export_that_loses_the_curve_warns_and_strict_refuses(tmp_path):
    data = tmp_path / "lost.csv"
    data.write_text(LOST.replace(";", "\n") + "\n", encoding="utf-8")
    options = ["--degree", "5", "--param", "chord", "--knots", "uniform", "--weights", "unit"]
    status, err = run_bytes(tmp_path / "lost.c", "export", str(data), *options, "--to", "c")
    assert status == 0 and err.startswith("symnurbs: warning: the c export loses this curve: measured error")
    stated, too_much = header_error((tmp_path / "lost.c").read_text(encoding="utf-8"))
    assert too_much and stated > 1e-9 * 31.2
    status, out, err = run("export", str(data), *options, "--to", "dxf", "--strict")
    assert status == 2 and out == "" and "loses this curve" in err and err.count("\n") == 1
    status, err = run_bytes(tmp_path / "samples.csv", "export", str(data), *options, "--to", "csv", "--strict")
    assert status == 0 and err == ""  # certified samples lose nothing


#: 8 points in 3-D of size 10⁶, degree 5, centripetal parameters, average knots: the
#: knots are nested radicals, and the exact expansion of the basis took 47 s.
NESTED = ("369373.2,521049.8,-579719.0;612159.5,-148802.1,-957354.7;182685.8,762874.1,857761.3;"
          "162682.0,841232.7,326584.2;-40394.5,-961034.2,921339.9;-762818.0,-267034.3,380789.4;"
          "864894.7,-383451.0,748694.0;-175491.4,-789967.0,-603217.3")


def test_basis_functions_on_irrational_knots_are_certified_and_agree_with_the_exact_ones():
    import sympy

    from symnurbs.construction.basis import basis_functions
    from symnurbs.io.latex.certified import certified_basis_functions

    curve = interpolate([tuple(map(Fraction, q)) for q in WALK], 3, parametrization="chord", knots="centroid")
    exact, certified = basis_functions(curve.knots, 3, lower=True), certified_basis_functions(curve.knots, 3, lower=True)
    for k in range(4):
        for e, c in zip(exact[k], certified[k]):
            assert (e.index, e.degree) == (c.index, c.degree)
            for (span, ours), (span2, theirs) in zip(e.pieces, c.pieces):
                assert span == span2
                for x, y in zip(ours, theirs):
                    box = y.enclosure(200) if hasattr(y, "enclosure") else None
                    value = sympy.N(x, 60)
                    if box is None:
                        assert x == 0 and y == 0
                    else:
                        assert box.lo - Fraction(1, 10**50) <= Fraction(str(value)) <= box.hi + Fraction(1, 10**50)


def test_a_document_on_nested_radical_knots_compiles_without_overfull_boxes(tmp_path):
    curve = interpolate(parse(NESTED), 5, parametrization="centripetal", knots="average")
    text = latex.document(curve, digits=None)
    assert "computed in interval arithmetic" in text
    tex = tmp_path / "nested.tex"
    tex.write_text(text, encoding="utf-8")
    assert_compiles_without_overfull(tex)


def test_a_cases_taller_than_a_page_is_written_a_case_a_row():
    from symnurbs.io.latex.document import _case_rows, _too_tall

    rows = [rf"\dfrac{{{k}u}}{{u + {k}}}, & u \in \langle {k}, {k + 1})" for k in range(30)]
    text = r"x(u) \doteq \begin{cases} " + r" \\ ".join(rows) + r" \end{cases}"
    assert _too_tall(text) and not _too_tall(r"x(u) \doteq \begin{cases} " + r" \\ ".join(rows[:5]) + r" \end{cases}")
    written = _case_rows(text)
    assert written.startswith(r"\begin{align*}") and written.count(r"\\") == 29 and "cases" not in written
    assert r"& x(u) \doteq \dfrac{0u}{u + 0}, \quad u \in \langle 0, 1);" in written


def test_a_definition_whose_prefix_and_first_term_do_not_fit_together_starts_the_sum_below():
    prefix, suffix = r"\frac{1}{14761896812541648000000000000000000}\left(", r"\right)"
    terms = [(False, r"177543812547354162343545\sqrt[4]{1643318603327429}"),
             (True, r"5526341100000\sqrt[4]{2262931889100029}"),
             (False, r"607168212243216000\sqrt[4]{3553937540676229}")]
    rows = definition_lines("a_{7,2}", "=", prefix, terms, suffix)
    assert rows[0] == r"a_{7,2} &= \frac{1}{14761896812541648000000000000000000}\Bigl("
    assert all(width(r) <= LINE for r in rows) and rows[-1].endswith(r"\Bigr)")


def test_a_wide_centroid_is_broken_before_its_decimals(tmp_path):
    points = [(3 * 10**9 + 3 * i + 1, 2 * 10**9 - 11 * i ** 2 + 1, 5 * 10**9 + 13 * i + 3) for i in range(8)]
    text = latex.document(interpolate(points, 1, weights="unit"), digits=None)
    centroid = text[text.index(r"\mathbf{T} ="):]
    assert " \\\\\n" in centroid[:centroid.index(r"\doteq")]  # the decimals on a row of their own
    tex = tmp_path / "wide.tex"
    tex.write_text(text, encoding="utf-8")
    assert_compiles_without_overfull(tex)
