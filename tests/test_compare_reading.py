"""`symnurbs compare` explains what it prints, and its figures show what matters
(issue 25): linear axes unless the values span decades (then said so), curvature
combs scaled per panel with the few cut teeth marked."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from scipy import stats

from symnurbs.cli import compare as compare_cli
from symnurbs.cli import main
from symnurbs.construction import thesis
from symnurbs.io import plotting
from symnurbs.quality.methods import METRICS, THESIS_GROUPS, compare_methods

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def comparison():
    return compare_methods(thesis.POINTS)


def test_every_phrase_of_the_text_is_explained_in_the_help(comparison, capsys):
    text = compare_cli.render_text(comparison, 6, "the thesis data")
    with pytest.raises(SystemExit):
        main(["compare", "--help"])
    help_text = " ".join(capsys.readouterr().out.split())
    phrases = {
        r"\[\d\]": "value [rank]",
        r"@P\d": "@P2",
        r"\(\d vs \d\)": "(3 vs 3)",
        "best to worst": "best to worst",
        "ranks taken": "ranks taken",
        "Kendall tau_b": "Kendall tau_b",
        "Spearman rho": "Spearman rho",
        "without ties at best": "without ties at best",
    }
    for pattern, explained in phrases.items():
        assert re.search(pattern, text), pattern
        assert explained in help_text, explained
    assert "tie-free ranking in group order" not in text  # the phrase nobody could read
    assert "compare --help" in text  # the output says where every phrase is explained
    assert "without ties at best" in compare_cli.render_markdown(comparison, 6, "the thesis data")


def test_the_best_possible_values_are_those_of_a_ranking_in_group_order(comparison):
    # independently: SciPy's tau_b and rho of the nine methods ranked 1..9 in group order
    # (very precise 4, 6, 9, then 1, then the imprecise) against the tied groups
    level = {"very precise": 0, "medium": 1, "imprecise": 2}
    numbers = sorted(THESIS_GROUPS, key=lambda n: (level[THESIS_GROUPS[n]], n))
    groups = [level[THESIS_GROUPS[n]] for n in numbers]
    tau = stats.kendalltau(range(9), groups).statistic
    rho = stats.spearmanr(range(9), groups).statistic
    assert (tau, rho) == pytest.approx((math.sqrt(23) / 6, 2 * math.sqrt(5) / 5))
    text = compare_cli.render_text(comparison, 6, "the thesis data")
    assert text.count(f"(without ties at best {tau:.3f}, {rho:.3f})") == len(METRICS)


def test_metric_axes_are_linear_unless_the_values_span_decades(comparison):
    figure = plotting.metrics_figure(comparison)
    figure.canvas.draw()
    scales = {}
    for metric, ax in zip(METRICS, figure.axes):
        values = [float(v) for m in comparison.methods if (v := m.value(metric.key)) is not None]
        positive = [v for v in values if v > 0]
        span = max(positive) / min(positive)
        scales[metric.key] = ax.get_yscale()
        if ax.get_yscale() == "log":
            assert span >= 100
            assert f"log scale: the values span {math.log10(span):.1f} decades" in ax.get_title()
        else:
            assert span < 100 or len(positive) < len(values)
            assert ax.get_ylim()[0] == 0 and "log" not in ax.get_title()  # bars from 0 compare as values do
    # on the thesis data: bending energy 14.1 … 15395 (3 decades), speed ratio 4.2 … 169 (1.6)
    assert scales["bending_energy"] == "log" and scales["speed_ratio"] == "linear"
    assert list(scales.values()).count("log") == 1


@pytest.fixture(scope="module")
def sharp_turns():
    from symnurbs.io.data_files import read_points

    return compare_methods(read_points(str(ROOT / "docs" / "data" / "sharp-turns.csv")))


@pytest.mark.parametrize("data, knots", [("thesis", "uniform"), ("thesis", "average"), ("sharp", "uniform")])
def test_combs_are_scaled_per_panel_and_cut_teeth_are_marked(comparison, sharp_turns, data, knots):
    comparison = comparison if data == "thesis" else sharp_turns  # chord parameters there swing far: 25 × 5 data
    from matplotlib.collections import LineCollection

    figure = plotting.combs_figure(comparison, knots)
    panels = [ax for ax in figure.axes if ax.collections]
    assert len(panels) == 3
    for ax in panels:
        curve = [line for line in ax.lines if line.get_linewidth() == 1.6][0]
        cx, cy = curve.get_xdata(), curve.get_ydata()
        limit = plotting.CLIP * 0.1 * math.hypot(max(cx) - min(cx), max(cy) - min(cy))  # the curve's own size
        (teeth,) = [c for c in ax.collections if isinstance(c, LineCollection)]
        lengths = [math.dist(*segment) for segment in teeth.get_segments()]
        colors = [tuple(c) for c in teeth.get_colors()]
        orange = (1.0, 140 / 255, 0.0, 1.0)
        cut = [length for length, color in zip(lengths, colors) if color == pytest.approx(orange)]
        assert max(lengths) <= limit * (1 + 1e-9)
        assert all(length == pytest.approx(limit) for length in cut)
        # most teeth are drawn to scale; the title counts the cut ones
        assert len(cut) < 0.1 * len(lengths)
        title = ax.get_title()
        assert (f"{len(cut)} teeth cut (orange)" in title) if cut else ("cut" not in title)
        # the panel is the curve's and its comb's, not a few spikes': it reaches at most
        # `limit` beyond the curve's own bounding box
        x0, x1 = ax.dataLim.intervalx
        y0, y1 = ax.dataLim.intervaly
        assert x0 >= min(cx) - limit - 1e-9 and x1 <= max(cx) + limit + 1e-9
        assert y0 >= min(cy) - limit - 1e-9 and y1 <= max(cy) + limit + 1e-9
