"""Tests of the figures (symnurbs.plotting, ``symnurbs compare --plot DIR``)."""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys

import matplotlib.image
import numpy as np
import pytest

from symnurbs.io import plotting
from symnurbs.quality.methods import METRICS, compare_methods
from symnurbs.cli import main
from symnurbs.construction.knots import KNOT_METHODS

from test_compare import SINGULAR

EXPECTED = sorted([f"curves-{k}.png" for k in KNOT_METHODS] + [f"combs-{k}.png" for k in KNOT_METHODS] + ["metrics.png"])


@pytest.fixture(scope="module")
def figures(tmp_path_factory):
    """``symnurbs compare FILE --plot DIR`` on data where methods 7 and 9 are singular."""
    root = tmp_path_factory.mktemp("plot")
    data = root / "singular.csv"
    data.write_text("\n".join(f"{x} {y}" for x, y in SINGULAR))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(["compare", str(data), "--degree", "2", "--plot", str(root / "figures")])
    assert status == 0, err.getvalue()
    return root / "figures", err.getvalue()


def test_stated_size():
    assert (plotting.WIDTH, plotting.HEIGHT) == (1200, 800)
    assert plotting.COLORS == {"uniform": "green", "chord": "blue", "centripetal": "red"}


def test_every_figure_is_written_and_reported(figures):
    directory, log = figures
    assert sorted(p.name for p in directory.iterdir()) == EXPECTED
    for name in EXPECTED:
        assert f"wrote {directory / name}" in log


@pytest.mark.parametrize("name", EXPECTED)
def test_figures_are_nonempty_pngs_of_the_stated_size(figures, name):
    path = figures[0] / name
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    image = matplotlib.image.imread(path)
    assert image.shape[:2] == (plotting.HEIGHT, plotting.WIDTH)
    # something is drawn: many distinct colours, and not only the white background
    rgb = image[..., :3].reshape(-1, 3)
    packed = np.round(rgb * 255).astype(np.int64) @ np.array([1 << 16, 1 << 8, 1])
    assert len(np.unique(packed)) > 50
    assert (rgb < 0.9).any(axis=1).mean() > 0.005


def test_parametrization_colours_are_drawn(figures):
    # the average-knot curves all exist here: pure green, blue and red pixels appear
    image = matplotlib.image.imread(figures[0] / "curves-average.png")[..., :3]
    for colour in [(0, 0.5, 0), (0, 0, 1), (1, 0, 0)]:
        assert (np.abs(image - np.array(colour)).max(axis=2) < 0.02).sum() > 200, colour


def test_math_modules_never_import_matplotlib():
    code = (
        "import sys, symnurbs, symnurbs.quality, symnurbs.quality.methods, symnurbs.io.plotting, symnurbs.cli;"
        "symnurbs.cli.program._parser();"
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'matplotlib'))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


# -- span_samples and markdown_table (the notebooks' drawing and tables) ---------------

from fractions import Fraction  # noqa: E402

import sympy  # noqa: E402

import symnurbs  # noqa: E402
from symnurbs import thesis  # noqa: E402
from symnurbs.errors import InputError  # noqa: E402

U = sympy.Symbol("u")  # plain, as symnurbs.u


def _close(a: float, b, scale: float = 1.0) -> bool:
    return abs(a - float(b)) <= 1e-12 * max(scale, abs(float(b)))


@pytest.mark.parametrize("curve", [
    thesis.curve("uniform", "uniform"),                      # exact, 6 spans
    thesis.curve("centripetal", "centroid"),                 # irrational knots: certified coefficients
    symnurbs.interpolate([(0, 0, 0), (2, 1, 0), (3, 3, 1), (2, 5, 2), (0, 6, 4)], degree=2),  # 3-D
], ids=["uniform", "centroid-centripetal", "3d"])
def test_curve_samples_span_by_span_lie_on_the_curve(curve):
    pieces = plotting.span_samples(curve, 8)
    assert len(pieces) == len(curve.spans)
    for (a, b), (us, columns) in zip(curve.spans, pieces):
        assert len(us) == 9 and len(columns) == curve.dimension
        assert all(len(column) == 9 for column in columns)
        assert us[0] == float(a) and us[-1] == float(b)  # both ends of the span
        for k in (0, 3, 8):  # C(u) evaluated independently, exactly, at the sample's own u
            exact = curve(Fraction(us[k]))
            assert all(_close(column[k], c, 10.0) for column, c in zip(columns, exact))


def test_basis_function_samples_are_the_pieces_own_values():
    N = symnurbs.basis_functions(thesis.curve().knots, 3, lower=True)
    for k in (0, 3):
        for f in N[k]:
            for s, (us, (values,)) in enumerate(plotting.span_samples(f, 5)):
                piece = f.polynomial(s)  # the span's own polynomial, also at its right end
                assert all(_close(v, piece.subs(U, Fraction(u))) for u, v in zip(us, values))


def test_basis_samples_sum_to_one_and_rational_ones_too():
    curve = thesis.curve()
    for functions in (symnurbs.basis_functions(curve.knots, 3), curve.rational_basis()):
        sampled = [plotting.span_samples(f, 7) for f in functions]
        for s in range(len(curve.spans)):
            for k in range(8):
                assert _close(sum(pieces[s][1][0][k] for pieces in sampled), 1)


def test_rational_basis_samples_match_the_exact_quotient():
    R = thesis.curve().rational_basis()[2]
    for s, (us, (values,)) in enumerate(plotting.span_samples(R, 4)):
        expression = R.expression(s)
        for u, v in zip(us, values):
            assert _close(v, expression.subs(U, Fraction(u)).evalf(30))


@pytest.mark.parametrize("per_span", [0, -3, 2.5, True])
def test_span_samples_refuse_a_bad_count(per_span):
    with pytest.raises(InputError, match="per_span must be a positive integer"):
        plotting.span_samples(thesis.curve(), per_span)


def test_span_samples_refuse_other_objects():
    with pytest.raises(InputError, match="got list"):
        plotting.span_samples([(0, 0), (1, 1)])


def test_markdown_table_escapes_bars_outside_math_only():
    table = plotting.markdown_table(["$i$", "note"], [[0, "$|\\mathbf{Q}_0\\mathbf{T}|$ a|b"], [1, "two\nlines"]])
    assert table.splitlines() == [
        "| $i$ | note |",
        "|---|---|",
        "| 0 | $|\\mathbf{Q}_0\\mathbf{T}|$ a\\|b |",
        "| 1 | two<br>lines |",
    ]
    assert table._repr_markdown_() == table  # what Jupyter renders


# -- every figure whatever fails (issue 11) ------------------------------------------------

from test_compare import AT_CENTROID, REPEATED, ZERO_CHORD  # noqa: E402

#: name -> (points, degree, the cause every failing method reports or None)
CASES = {
    "repeated-point": (REPEATED, 3),          # 6 of 9 without a curve: zero chord length
    "all-fail-centroid": (AT_CENTROID, 3),    # every method: a point at the centroid
    "all-equal": ([(1, 1)] * 5, 3),           # every method: all points equal
    "too-few": ([(0, 0), (1, 2), (3, 2)], 3),  # every method: too few points
    "collinear": ([(0, 0), (1, 1), (2, 2), (4, 4), (6, 6)], 3),  # bending energy 0 on a log panel
    "3d": ([(0, 0, 0), (2, 1, 0), (3, 3, 1), (2, 5, 2), (0, 6, 4)], 2),  # inflections n/a
    "fewest": ([(0, 0), (1, 2), (3, 2), (4, 0)], 3),  # p + 1 points
}


def _plot(tmp_path, points, degree, *extra):
    data = tmp_path / "data.csv"
    data.write_text("".join(",".join(map(str, q)) + "\n" for q in points))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(["compare", str(data), "--degree", str(degree), "--plot", str(tmp_path / "figs"), *extra])
    return status, out.getvalue(), err.getvalue()


def _valid_pngs(directory):
    assert sorted(p.name for p in directory.iterdir()) == EXPECTED
    for name in EXPECTED:
        path = directory / name
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
        assert matplotlib.image.imread(path).shape[:2] == (plotting.HEIGHT, plotting.WIDTH), name


@pytest.mark.parametrize("case", CASES)
def test_all_seven_figures_whatever_fails(tmp_path, case):
    points, degree = CASES[case]
    status, out, err = _plot(tmp_path, points, degree)
    assert status == 0, err
    assert "Traceback" not in err and err.count("wrote ") == 7
    _valid_pngs(tmp_path / "figs")


def test_repeated_point_issue_11(tmp_path):
    # the data of issue 11: all seven PNGs, metrics.png included, and the cause in the output
    status, out, err = _plot(tmp_path, REPEATED, 3, "--format", "markdown")
    assert status == 0, err
    _valid_pngs(tmp_path / "figs")
    assert out.count(f"no curve (zero chord length): {ZERO_CHORD}") == 6


def _texts(figure):
    figure.canvas.draw()
    return [t.get_text() for t in figure.findobj(lambda a: hasattr(a, "get_text"))]


def test_panels_say_the_real_cause():
    c = compare_methods(REPEATED)
    combs = " ".join(_texts(plotting.combs_figure(c, "average")))
    assert "5: chord parameters: no curve (zero chord length)" in combs
    assert "singular" not in combs
    assert "zero chord: Q_1 and Q_2 are the same point [1, 2]" in combs.replace("\n", " ")
    curves = " ".join(_texts(plotting.curves_figure(c, "centroid"))).replace("\n", " ")
    assert "method 8 (chord parameters): no curve (zero chord length): zero chord: Q_1 and Q_2" in curves
    metrics = " ".join(_texts(plotting.metrics_figure(c)))
    assert "2, 3, 5, 6, 8, 9: zero chord length" in metrics
    singular = compare_methods(SINGULAR, 2)
    combs = " ".join(_texts(plotting.combs_figure(singular, "centroid"))).replace("\n", " ")
    assert "9: centripetal parameters: no curve (singular system)" in combs
    assert "Schoenberg–Whitney" in combs


def test_missing_values_on_log_panels_are_drawn_in_axes_coordinates():
    # the × of a method without a curve sits at the foot of the panel (y in axes
    # coordinates), never at data y = 0 of a log axis
    c = compare_methods(REPEATED)
    figure = plotting.metrics_figure(c)
    figure.canvas.draw()
    for ax in figure.axes[:len(METRICS)]:
        marks = [t for t in ax.texts if t.get_text() == "×"]
        assert len(marks) == 6
        for t in marks:
            shown = t.get_transform().transform(t.get_position())  # display pixels
            assert ax.transAxes.inverted().transform(shown)[1] == pytest.approx(0.02)  # the panel's foot
            assert ax.transData.inverted().transform(shown)[0] == pytest.approx(t.get_position()[0])
    for ax in figure.axes[:len(METRICS)]:  # log only where the values span two decades, and said so
        heights = [b.get_height() for b in ax.patches if b.get_height() > 0]
        spans = len(heights) > 1 and max(heights) >= plotting.LOG_SPAN * min(heights)
        assert (ax.get_yscale() == "log") == spans == ("log scale" in ax.get_title())


def test_zero_on_a_log_panel_is_a_mark_not_a_bar():
    c = compare_methods(CASES["collinear"][0])
    figure = plotting.metrics_figure(c)
    figure.canvas.draw()  # bending energy is 0 for every method: no log axis, no crash
    energy = figure.axes[[m.key for m in METRICS].index("bending_energy")]
    assert energy.get_yscale() == "linear"
