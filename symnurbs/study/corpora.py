"""Corpora: many data sets for one study, none of them designed here.

A corpus is named by a string (:func:`open_corpus`):

* ``glyphs`` or ``glyphs:FONT`` -- the outlines of a TrueType font's glyphs, each
  contour's on-curve points (integer font units, in outline order) one data set.
  ``FONT`` is a font file, or the stem of one of the fonts matplotlib ships
  (``DejaVuSans``, the default; ``DejaVuSerif``, ``STIXGeneral``, ``cmr10``, ...).
  Read with fontTools (composite glyphs resolved by fontTools itself).
* ``random:N`` or ``random:N:SEED`` -- N smooth random planar curves (a sum of three
  Fourier harmonics with decaying random amplitudes), each sampled at 5 to 9
  parameters drawn unevenly (sorted uniform draws), coordinates rounded to four
  decimals.  Data set i depends on (SEED, i) only, so ``random:100`` is the first
  hundred of ``random:1000``.
* a folder -- every ``*.csv`` and ``*.json`` file in it (recursively), read with
  :func:`symnurbs.io.data_files.read_points`; a file that cannot be read is a data
  set with its cause, never a crash.
* a single CSV or JSON file -- one data set.

Each data set is a :class:`DataSet`: a name unique in the corpus and the points as
exact number strings (or the reason there are none), small enough to be sent to a
worker as they are.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Iterator

from ..errors import InputError, MissingDependencyError
from ..io.data_files import read_points

__all__ = ["DataSet", "Corpus", "open_corpus", "corpus_info", "matplotlib_fonts"]


@dataclass(frozen=True)
class DataSet:
    """One data set of a corpus: ``points`` as rows of number strings, or ``None``
    with ``error`` saying why the data set has none (an unreadable file)."""

    name: str
    points: tuple[tuple[str, ...], ...] | None
    error: str | None = None


@dataclass(frozen=True)
class Corpus:
    spec: str
    description: str
    datasets: tuple[DataSet, ...]

    def __len__(self) -> int:
        return len(self.datasets)

    def __iter__(self) -> Iterator[DataSet]:
        return iter(self.datasets)


def open_corpus(spec: str) -> Corpus:
    """The corpus named by ``spec`` (see the module docstring); InputError for a
    name that is none of them."""
    if spec == "glyphs" or spec.startswith("glyphs:"):
        return _glyph_corpus(spec, spec.partition(":")[2] or "DejaVuSans")
    if spec.startswith("random:"):
        return _random_corpus(spec)
    path = Path(spec)
    if path.is_dir():
        return _folder_corpus(spec, path)
    if path.is_file():
        return Corpus(spec, f"the file {spec}", (_file_dataset(path, path.name),))
    raise InputError(
        f"no corpus {spec!r}: give a folder of CSV/JSON files, a CSV/JSON file, "
        "'glyphs[:FONT]' or 'random:N[:SEED]'"
    )


# -- glyph outlines ----------------------------------------------------------------


def matplotlib_fonts() -> dict[str, Path]:
    """The TrueType fonts matplotlib ships, by file stem (empty without matplotlib)."""
    try:
        import matplotlib
    except ImportError:
        return {}
    folder = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
    return {p.stem: p for p in sorted(folder.glob("*.ttf"))}


def _glyph_corpus(spec: str, font: str) -> Corpus:
    try:
        from fontTools.ttLib import TTFont
    except ImportError:
        raise MissingDependencyError("glyph corpora need fontTools: pip install 'symnurbs[study]'") from None
    path = Path(font)
    if not path.is_file():
        fonts = matplotlib_fonts()
        if font not in fonts:
            known = ", ".join(fonts) or "none: matplotlib is not installed"
            raise InputError(f"no font {font!r}: give a .ttf file or one of matplotlib's fonts ({known})")
        path = fonts[font]
    try:
        tt = TTFont(str(path))
        glyf = tt["glyf"]
    except Exception as error:  # fontTools raises many types for a file that is no font
        raise InputError(f"cannot read the font {str(path)!r}: {error}") from None
    datasets = []
    for glyph_name in tt.getGlyphOrder():
        coordinates, ends, flags = glyf[glyph_name].getCoordinates(glyf)
        start = 0
        for contour, end in enumerate(ends):
            points = tuple((str(int(x)), str(int(y)))
                           for (x, y), flag in zip(coordinates[start:end + 1], flags[start:end + 1]) if flag & 1)
            datasets.append(DataSet(f"{path.stem}/{glyph_name}/{contour}", points))
            start = end + 1
    description = (f"the on-curve points of each contour of each glyph of {path.name} "
                   f"({len(tt.getGlyphOrder())} glyphs), in font units")
    return Corpus(spec, description, tuple(datasets))


# -- smooth random curves ----------------------------------------------------------


def _random_corpus(spec: str) -> Corpus:
    parts = spec.split(":")[1:]
    try:
        if not 1 <= len(parts) <= 2:
            raise ValueError
        count, seed = int(parts[0]), int(parts[1]) if len(parts) == 2 else 0
    except ValueError:
        raise InputError(f"a random corpus is 'random:N' or 'random:N:SEED' with integers, got {spec!r}") from None
    if count < 1:
        raise InputError(f"a random corpus needs N >= 1 curves, got {count}")
    datasets = tuple(DataSet(f"random-{seed}/{i:07d}", random_curve(seed, i)) for i in range(count))
    description = (f"{count} smooth random planar curves (seed {seed}): three Fourier harmonics, "
                   "5 to 9 points each at uneven parameters, four decimals")
    return Corpus(spec, description, datasets)


def random_curve(seed: int, index: int) -> tuple[tuple[str, ...], ...]:
    """Data set ``index`` of ``random:N:seed``: points of a smooth closed-form curve
    c(t) = sum_h (a_h cos 2πht + b_h sin 2πht) / h^2, h = 1..3, at 5-9 sorted uniform
    parameters in [0, 0.85), as decimal strings of four places."""
    rng = random.Random(f"symnurbs-random-corpus:{seed}:{index}")
    amplitudes = [[(rng.uniform(-1, 1), rng.uniform(-1, 1)) for _ in range(2)] for _ in range(3)]
    n = rng.randint(5, 9)
    ts = sorted(rng.uniform(0, 0.85) for _ in range(n))
    points = []
    for t in ts:
        point = []
        for axis in range(2):
            value = sum((a[axis][0] * math.cos(2 * math.pi * h * t) + a[axis][1] * math.sin(2 * math.pi * h * t))
                        / h**2 for h, a in enumerate(amplitudes, start=1))
            point.append(_decimal(value))
        points.append(tuple(point))
    return tuple(points)


def _decimal(value: float) -> str:
    return str(Fraction(round(value * 10_000), 10_000)) if value else "0"


# -- a user's files ----------------------------------------------------------------


def _folder_corpus(spec: str, folder: Path) -> Corpus:
    files = sorted(p for p in folder.rglob("*") if p.is_file() and p.suffix.lower() in (".csv", ".json"))
    if not files:
        raise InputError(f"the folder {spec!r} holds no .csv or .json file")
    datasets = tuple(_file_dataset(p, p.relative_to(folder).as_posix()) for p in files)
    return Corpus(spec, f"the {len(files)} CSV/JSON files of the folder {spec}", datasets)


def _file_dataset(path: Path, name: str) -> DataSet:
    try:
        rows = read_points(str(path))
    except InputError as error:
        return DataSet(name, None, str(error))
    return DataSet(name, tuple(tuple(str(c) for c in row) for row in rows))


# -- what a corpus holds ------------------------------------------------------------


def corpus_info(corpus: Corpus) -> dict:
    """The size of a corpus: data sets, readable ones, points per data set
    (min, median, max and a histogram), dimensions."""
    sizes = sorted(len(d.points) for d in corpus if d.points is not None)
    dimensions = sorted({len(d.points[0]) for d in corpus if d.points})
    histogram: dict[str, int] = {}
    for n in sizes:
        key = str(n) if n < 10 else ("10-19" if n < 20 else ("20-49" if n < 50 else "50+"))
        histogram[key] = histogram.get(key, 0) + 1
    return {
        "corpus": corpus.spec,
        "description": corpus.description,
        "datasets": len(corpus),
        "unreadable": sum(d.points is None for d in corpus),
        "points": {"min": sizes[0], "median": sizes[len(sizes) // 2], "max": sizes[-1],
                   "histogram": histogram} if sizes else None,
        "dimensions": dimensions,
        "examples": [d.name for d in corpus.datasets[:3]],
    }
