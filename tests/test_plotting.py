"""Tests of the figures (symnurbs.plotting, ``symnurbs compare --plot DIR``)."""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys

import matplotlib.image
import numpy as np
import pytest

from symnurbs import plotting
from symnurbs.cli import main
from symnurbs.knots import KNOT_METHODS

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
        "import sys, symnurbs, symnurbs.quality, symnurbs.compare_methods, symnurbs.plotting, symnurbs.cli;"
        "symnurbs.cli._parser();"
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'matplotlib'))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
