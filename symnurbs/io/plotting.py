"""Figures of the chapter-4 comparison (matplotlib, an optional dependency), and
the float samples and Markdown tables the teaching notebooks draw and show.

Imported only by the CLI and the notebooks, never by the math modules.  matplotlib
is imported inside the functions, through its object-oriented API with the Agg
canvas, so importing this module needs no matplotlib and never changes the
caller's pyplot backend.

Every figure is :data:`WIDTH` × :data:`HEIGHT` pixels (``FIGSIZE`` inches at
``DPI``).  Colours follow the thesis's Figures 7–10: uniform parameters green,
chord-length blue, centripetal red; the data polygon is dotted and the control
polygons dashed, as in its Figure 1.
"""

from __future__ import annotations

import math
import textwrap
from fractions import Fraction
from pathlib import Path

import mpmath

from ..construction.basis import BasisFunction
from ..construction.curve import Curve
from ..construction.knots import KNOT_METHODS
from ..construction.rational_basis import RationalBasisFunction
from ..errors import InputError
from ..kernel.real import decimal_of_fraction, fraction_of, fraction_text, to_fraction
from ..quality.methods import GROUP_ORDER, METRICS, THESIS_GROUPS, Comparison, MethodResult
from ..quality.metrics import curve_samples

__all__ = [
    "WIDTH", "HEIGHT", "DPI", "COLORS", "LOG_SPAN", "CLIP",
    "curves_figure", "combs_figure", "metrics_figure", "write_figures", "display_exponent", "display_origin",
    "span_samples", "markdown_table",
]

DPI = 100
FIGSIZE = (12.0, 8.0)
WIDTH, HEIGHT = int(FIGSIZE[0] * DPI), int(FIGSIZE[1] * DPI)  # 1200 × 800 pixels

#: Parametrization -> colour, as in the thesis's Figures 7–10.
COLORS = {"uniform": "green", "chord": "blue", "centripetal": "red"}
_GROUP_COLORS = {"very precise": "#1b7837", "medium": "#dfc27d", "imprecise": "#b2182b"}
#: A panel of the metrics chart is drawn on a log scale only when its positive values
#: span at least this factor (two decades); its title then says so.  Otherwise the
#: axis is linear from 0, so bar heights compare as the values do.
LOG_SPAN = 100
_KNOT_NAMES = {"uniform": "uniform", "average": "averaging", "centroid": "centroid"}
#: The dimension (a power of length) of each ranked metric, for the unit of its panel.
_DIMENSION = {"max_distance": 1, "mean_distance": 1, "max_control_deviation": 1, "bending_energy": -1}


def display_exponent(comparison: Comparison) -> int:
    """e such that the figures draw lengths in units of 10^e: 0 for data whose
    bounding box's largest extent E is within [10^-3, 10^4), else floor(log10 E)
    (exactly, on the rational data), so that data of 1e300 or 1e-300 are drawn at
    size 1 and labelled ×10^e; floats never hold the data's own magnitudes."""
    columns = list(zip(*[[fraction_of(c) for c in q] for q in comparison.points]))
    extent = max((max(c) - min(c) for c in columns), default=Fraction(0))
    if extent == 0 or Fraction(1, 1000) <= extent < 10**4:
        return 0
    e = math.floor((extent.numerator.bit_length() - extent.denominator.bit_length()) * math.log10(2))
    while Fraction(10) ** (e + 1) <= extent:
        e += 1
    while Fraction(10) ** e > extent:
        e -= 1
    return e


def _unit_text(e: int) -> str:
    return "" if e == 0 else f" (×10^{e})"


def display_origin(comparison: Comparison) -> tuple[Fraction, ...]:
    """The point the figures draw from: 0, unless the data lie more than 10^4 times
    their own size away from it (floats would not tell the points apart); then the
    lower corner of their bounding box, rounded down to a multiple of the
    display unit 10^e (:func:`display_exponent`), exactly."""
    columns = list(zip(*[[fraction_of(c) for c in q] for q in comparison.points]))
    extent = max((max(c) - min(c) for c in columns), default=Fraction(0))
    if extent == 0 or all(max(abs(x) for x in c) <= 10**4 * extent for c in columns):
        return tuple(Fraction(0) for _ in columns)
    unit = Fraction(10) ** display_exponent(comparison)
    return tuple(math.floor(min(c) / unit) * unit for c in columns)


def _number_text(x: Fraction) -> str:
    """A short text of x: exact when it is short, else 12 digits marked ≈."""
    if x < 0:
        return "-" + _number_text(-x)
    exact = fraction_text(x)
    if len(exact) <= 24:
        return exact
    text = decimal_of_fraction(x, 12)
    mantissa, _, exponent = text.partition("e")
    if to_fraction(text) == x:
        mantissa = mantissa.rstrip("0").rstrip(".")
        return mantissa + ("e" + exponent if exponent else "")
    return "≈" + text


def _axis_text(name: str, origin: Fraction, e: int) -> str:
    if origin == 0:
        return name + _unit_text(e)
    sign = "−" if origin > 0 else "+"
    return f"{name} {sign} {_number_text(abs(origin))}" + _unit_text(e)


def _float_in(value, unit: Fraction, origin: Fraction = Fraction(0)) -> float:
    """An exact coordinate or a certified value minus ``origin``, divided by
    ``unit``, as a float."""
    if hasattr(value, "enclosure"):
        box = value.enclosure(64 + max(0, abs(origin).numerator.bit_length()))
        value = (box.lo + box.hi) / 2
    elif not isinstance(value, (int, Fraction)):
        value = fraction_of(value)
    return float((Fraction(value) - origin) / unit)


def _figure():
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=FIGSIZE, dpi=DPI)
    FigureCanvasAgg(figure)
    return figure


def _methods_with(comparison: Comparison, knots: str):
    return [m for m in comparison.methods if m.knots == knots]


def _xy(points, unit: Fraction = Fraction(1), origin=(Fraction(0), Fraction(0))):
    return ([_float_in(p[0], unit, origin[0]) for p in points],
            [_float_in(p[1], unit, origin[1]) for p in points])


def _data_polygon(ax, comparison: Comparison, unit: Fraction, origin) -> None:
    xs, ys = _xy(comparison.points, unit, origin)
    ax.plot(xs, ys, linestyle=":", color="black", linewidth=1.2, label="data polygon Q_i")
    ax.plot(xs, ys, "o", color="black", markersize=4)


def curves_figure(comparison: Comparison, knots: str):
    """The three curves of one knot vector (uniform parameters green, chord blue,
    centripetal red) with the data polygon (dotted) and the control polygons
    (dashed), as the thesis's Figures 7–10.  Planar data; 3-D data is drawn in x–y."""
    figure = _figure()
    ax = figure.add_subplot()
    e, origin = display_exponent(comparison), display_origin(comparison)
    unit = Fraction(10) ** e
    _data_polygon(ax, comparison, unit, origin)
    notes = []
    for m in _methods_with(comparison, knots):
        color = COLORS[m.parametrization]
        if m.curve is None:
            notes.append(f"method {m.number} ({m.parametrization} parameters): {_failure(m)}")
            continue
        samples = curve_samples(m.curve, unit=unit, origin=origin)
        ax.plot([s.point[0] for s in samples], [s.point[1] for s in samples], color=color, linewidth=1.8,
                label=f"{m.number}: {m.parametrization} parameters")
        ax.plot(*_xy(m.curve.control_points, unit, origin), linestyle="--",
                color=color, linewidth=0.8, alpha=0.7, marker="s", markersize=3)
    ax.set_title(f"Degree {comparison.degree} interpolating NURBS curves, {_KNOT_NAMES[knots]} knot vector "
                 "(control polygons dashed)")
    if e or any(origin):
        ax.set_xlabel(_axis_text("x", origin[0], e))
        ax.set_ylabel(_axis_text("y", origin[1], e))
    _finish(figure, ax, notes)
    return figure


def _failure(m: MethodResult) -> str:
    """Why ``m`` has no curve: its cause and the exception's own message."""
    return f"no curve ({m.cause or 'error'}): {m.error}"


def _finish(figure, ax, notes) -> None:
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="best", fontsize=9)
    if notes:  # below the axes, wrapped to the figure's width, never over the curves
        text = "\n".join(textwrap.fill(n, 165, subsequent_indent="    ") for n in notes)
        lines = text.count("\n") + 1
        bottom = min(0.5, 0.06 + 0.022 * lines)
        figure.subplots_adjust(bottom=bottom)
        figure.text(0.01, 0.01, text, fontsize=9, color="dimgray", va="bottom", ha="left")


#: A comb's teeth longer than CLIP × the panel's typical tooth are cut to that length
#: and drawn in :data:`CLIP_COLOR`.
CLIP = 1.5
CLIP_COLOR = "darkorange"


def combs_figure(comparison: Comparison, knots: str, *, length: float = 0.1):
    """Curvature combs of the three curves of one knot vector: at each sample the
    tooth points away from the centre of curvature, of length s·|κ|.  Each panel
    has its own scale s (in its title), chosen so the 90th percentile of |κ| draws
    ``length`` × the diagonal of the curve's own bounding box (a curve that swings
    far from its data gets a comb to its size); teeth longer than :data:`CLIP`
    times that are cut to it and drawn orange (the title says how many), so that
    a few spikes of curvature (the ends of uniform-knot curves) never dominate the
    panel.  Each panel's axes fit its own curve and comb.  Compare magnitudes in
    the bending-energy chart, shapes here."""
    figure = _figure()
    e, origin = display_exponent(comparison), display_origin(comparison)
    unit = Fraction(10) ** e
    xs, ys = _xy(comparison.points, unit, origin)
    methods = _methods_with(comparison, knots)
    for k, m in enumerate(methods):
        ax = figure.add_subplot(2, 2, k + 1)
        ax.plot(xs, ys, linestyle=":", color="black", linewidth=1.0)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, linewidth=0.3)
        if m.curve is None:
            ax.set_title(f"{m.number}: {m.parametrization} parameters: no curve ({m.cause or 'error'})",
                         fontsize=10)
            ax.text(0.5, 0.5, textwrap.fill(m.error or "", 70), transform=ax.transAxes, ha="center",
                    va="center", fontsize=9, color="dimgray",
                    bbox={"facecolor": "white", "edgecolor": "lightgray", "alpha": 0.9})
            continue
        samples = curve_samples(m.curve, 60, unit=unit, origin=origin)
        kappas = sorted(abs(s.curvature) for s in samples if s.curvature is not None)
        typical = kappas[int(0.9 * (len(kappas) - 1))] if kappas else 0.0
        cx, cy = [s.point[0] for s in samples], [s.point[1] for s in samples]
        diagonal = math.hypot(max(cx) - min(cx), max(cy) - min(cy))
        scale = length * diagonal / typical if typical else 0.0
        clipped = _comb(ax, samples, scale, CLIP * length * diagonal, COLORS[m.parametrization])
        extra = f", {clipped} {'tooth' if clipped == 1 else 'teeth'} cut (orange)" if clipped else ""
        ax.set_title(f"{m.number}: {m.parametrization} parameters (tooth = {scale:.3g}·|κ|{extra})", fontsize=10)
    note = figure.add_subplot(2, 2, 4)
    note.axis("off")
    note.text(0.05, 0.5, "Teeth point away from the centre of curvature;\n"
              "an inflection is where the comb changes side.\n"
              "Tooth length = scale·|κ|; each panel has its own scale,\n"
              f"chosen so 90 % of its teeth are at most {100 * length:.0f} % of the\n"
              f"curve's diagonal. Teeth over {CLIP}× that are cut to it\n"
              "and drawn orange, without the envelope: the curvature\n"
              "there is higher still.", fontsize=11, va="center")
    figure.suptitle(f"Curvature combs, {_KNOT_NAMES[knots]} knot vector, degree {comparison.degree}"
                    + ("" if not e else f"; lengths in units of 10^{e}, κ in units of 10^{-e}")
                    + ("" if not any(origin) else
                       f"; drawn from ({_number_text(origin[0])}, {_number_text(origin[1])})"))
    figure.subplots_adjust(hspace=0.3, wspace=0.15, left=0.05, right=0.98)
    return figure


def _comb(ax, samples, scale: float, limit: float, color: str) -> int:
    from matplotlib.collections import LineCollection

    teeth, tips, colors, clipped = [], [], [], 0
    for s in samples:
        if s.curvature is None:
            continue
        size = -scale * s.curvature  # away from the centre of curvature
        cut = abs(size) > limit
        if cut:
            size, clipped = limit if size > 0 else -limit, clipped + 1
        tip = (s.point[0] + size * s.normal[0], s.point[1] + size * s.normal[1])
        teeth.append([s.point[:2], tip])
        tips.append((math.nan, math.nan) if cut else tip)  # the envelope breaks where teeth are cut
        colors.append(CLIP_COLOR if cut else "gray")
    ax.add_collection(LineCollection(teeth, colors=colors, linewidths=[1.0 if c != "gray" else 0.5 for c in colors]))
    ax.plot([t[0] for t in tips], [t[1] for t in tips], color="gray", linewidth=0.8)
    ax.plot([s.point[0] for s in samples], [s.point[1] for s in samples], color=color, linewidth=1.6)
    return clipped


def metrics_figure(comparison: Comparison):
    """One bar chart per metric, methods 1–9 coloured by the thesis's group, the
    rank printed on each bar.  Axes are linear from 0, so bars compare as the values
    do; a panel whose positive values span two decades or more (:data:`LOG_SPAN`)
    is drawn on a log scale and its title says so and how many decades.  A method without a curve is marked × at the foot
    of the panel, a metric it does not define (inflections of 3-D data) "n/a", and
    a value a log-scale panel cannot show (zero) "0" there, an infinite one "∞" at
    the top: in axes coordinates, so that nothing is ever placed at a data y ≤ 0
    of a log axis.  The last panel says why each method without a curve has none."""
    from matplotlib.transforms import blended_transform_factory

    figure = _figure()
    e = display_exponent(comparison)
    columns = 4
    rows = -(-len(METRICS) // columns)
    for k, metric in enumerate(METRICS):
        ax = figure.add_subplot(rows, columns, k + 1)
        foot = blended_transform_factory(ax.transData, ax.transAxes)  # x: method number, y: 0..1 of the panel
        mark = lambda x, y, text, **kw: ax.text(x, y, text, transform=foot, ha="center", clip_on=False,  # noqa: E731
                                                **{"fontsize": 9, "color": "black", **kw})
        ranks = comparison.ranks[metric.key]
        power = e * _DIMENSION.get(metric.key, 0)  # the panel's unit: 10^power
        values = {m.number: _in_unit(m.value(metric.key), power) for m in comparison.methods}
        finite = [float(v) for v in values.values() if v is not None and math.isfinite(float(v))]
        decades = _decades(finite)
        log = decades is not None
        for m in comparison.methods:
            value = values[m.number]
            rank = ranks.get(m.number)
            label = "" if rank is None else str(rank)
            if value is None:
                mark(m.number, 0.02, "×" if m.quality is None else "n/a", va="bottom", fontsize=11 if m.quality is None else 7)
                continue
            y = float(value)
            if math.isnan(y):
                mark(m.number, 0.02, "?", va="bottom")
            elif math.isinf(y):
                mark(m.number, 0.98, "∞" + (f" [{label}]" if label else ""), va="top")
            elif log and y <= 0:
                mark(m.number, 0.02, "0" + (f" [{label}]" if label else ""), va="bottom", fontsize=8)
            else:
                ax.bar(m.number, y, color=_GROUP_COLORS[THESIS_GROUPS[m.number]])
                ax.text(m.number, y, label, ha="center", va="bottom", fontsize=8)
        if log:
            from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

            ax.set_yscale("log")
            ax.yaxis.set_major_locator(LogLocator(base=10))
            ax.yaxis.set_major_formatter(FuncFormatter(lambda y, _: f"{y:g}"))  # 10, 100, 1000: no 10^k
            ax.yaxis.set_minor_formatter(NullFormatter())  # unlabelled minor ticks: no crowded labels
        elif not finite:
            ax.set_ylim(0, 1)
            ax.set_yticks([])  # no values at all: only the marks at the foot
        elif max(finite) == min(finite) == 0:
            ax.set_ylim(-0.05, 1)  # all zero: flat bars on a readable axis
        ax.set_title(metric.label + _unit_text(power)
                     + (f"\n(log scale: the values span {decades:.1f} decades)" if log else ""), fontsize=10)
        ax.set_xlim(0.4, 9.6)
        ax.set_xticks(range(1, 10))
        ax.tick_params(labelsize=8)
    legend = figure.add_subplot(rows, columns, rows * columns)
    legend.axis("off")
    for g in GROUP_ORDER:
        legend.bar(0, 0, color=_GROUP_COLORS[g], label=f"thesis: {g}")
    legend.legend(loc="upper center", fontsize=10, title="method number (bar colour)")
    causes: dict[str, list[int]] = {}
    for m in comparison.methods:
        if m.quality is None:
            causes.setdefault(m.cause or "error", []).append(m.number)
    if causes:
        text = "× no curve:\n" + "\n".join(
            textwrap.fill(f"{', '.join(map(str, numbers))}: {cause}", 40, subsequent_indent="    ")
            for cause, numbers in causes.items())
        legend.text(0.5, 0.0, text, transform=legend.transAxes, ha="center", va="bottom", fontsize=9)
    figure.suptitle("Metrics of the nine methods of Table 2 (lower is better; number on a bar: rank; × no curve)")
    figure.subplots_adjust(hspace=0.35, wspace=0.3)
    return figure


def _decades(values: list[float]) -> float | None:
    """log10(max/min) of the positive ``values`` when it is at least log10(LOG_SPAN)
    (a log axis then shows them best), else None (a linear axis from 0)."""
    positive = [v for v in values if v > 0]
    if len(positive) < 2 or any(v < 0 for v in values) or max(positive) < LOG_SPAN * min(positive):
        return None
    return math.log10(max(positive) / min(positive))


def _in_unit(value, power: int):
    """A metric's value (an mpf or int, or None) in units of 10^power."""
    if value is None or power == 0 or isinstance(value, int):
        return value
    with mpmath.workdps(20):
        return value / mpmath.mpf(10) ** power


def write_figures(comparison: Comparison, directory) -> list[Path]:
    """Write ``curves-<knots>.png`` and ``combs-<knots>.png`` for each knot vector and
    ``metrics.png`` into ``directory`` (created if needed); every file is
    :data:`WIDTH` × :data:`HEIGHT` pixels.  Returns the paths written."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    figures = []
    for knots in KNOT_METHODS:
        figures.append((f"curves-{knots}.png", curves_figure(comparison, knots)))
        figures.append((f"combs-{knots}.png", combs_figure(comparison, knots)))
    figures.append(("metrics.png", metrics_figure(comparison)))
    paths = []
    for name, figure in figures:
        path = directory / name
        figure.savefig(path, dpi=DPI)
        paths.append(path)
    return paths


# -- for the notebooks ---------------------------------------------------------------


def span_samples(obj, per_span: int = 40) -> tuple[tuple[tuple[float, ...], tuple[tuple[float, ...], ...]], ...]:
    """Float samples for drawing, one ``(u, columns)`` pair per nonempty knot span,
    both ends of every span included (``per_span + 1`` samples each), so that a
    span can be drawn as one line of its own (the knot spans of the thesis's
    Figure 1, the pieces of N_{i,k} in Figures 2–6).

    ``columns`` holds one tuple of floats per coordinate of a :class:`Curve` (its
    points C(u), from :func:`symnurbs.quality.curve_samples`), or one tuple, the
    values, of a :class:`~symnurbs.basis.BasisFunction` N_{i,k} or a
    :class:`~symnurbs.rational.RationalBasisFunction` R_{i,p} (eq. (3)), whose
    exact coefficients are rounded to floats once.  For figures only.

    >>> from symnurbs import basis_functions
    >>> [(u, v) for u, (v,) in span_samples(basis_functions([0, 0, 1, 2, 2], 1)[1], 2)]
    [((0.0, 0.5, 1.0), (0.0, 0.5, 1.0)), ((1.0, 1.5, 2.0), (1.0, 0.5, 0.0))]
    """
    if not isinstance(per_span, int) or isinstance(per_span, bool) or per_span < 1:
        raise InputError(f"per_span must be a positive integer, got {per_span!r}")
    if isinstance(obj, Curve):
        samples = curve_samples(obj, per_span)  # per_span per span, one more on the last
        chunks = [samples[s * per_span:(s + 1) * per_span + 1] for s in range(len(obj.spans))]
        return tuple((tuple(x.u for x in chunk), tuple(zip(*(x.point for x in chunk)))) for chunk in chunks)
    if isinstance(obj, BasisFunction):
        pieces = [(span, coefficients, (1,)) for span, coefficients in obj.pieces]
    elif isinstance(obj, RationalBasisFunction):
        pieces = obj.pieces
    else:
        raise InputError(f"expected a Curve, BasisFunction or RationalBasisFunction, got {type(obj).__name__}")
    return tuple(_function_samples(span, numerator, denominator, per_span) for span, numerator, denominator in pieces)


def _function_samples(span, numerator, denominator, per_span: int):
    a, b = (float(x) for x in span)
    us = tuple(a + (b - a) * k / per_span for k in range(per_span)) + (b,)
    num, den = [float(c) for c in numerator], [float(c) for c in denominator]
    return us, (tuple(_horner(num, u) / _horner(den, u) for u in us),)


def _horner(coefficients, u: float) -> float:
    value = 0.0
    for c in reversed(coefficients):
        value = value * u + c
    return value


class _Markdown(str):
    """Markdown text that Jupyter renders (``_repr_markdown_``) and a terminal prints."""

    def _repr_markdown_(self) -> str:
        return str(self)


def markdown_table(header, rows) -> str:
    """A Markdown table of ``header`` and ``rows`` (sequences of cells, shown with
    ``str``) that Jupyter renders as a table; LaTeX between ``$`` signs is left
    as it is, and a ``|`` outside it is escaped.

    >>> print(markdown_table(["$i$", "$|w_i|$"], [[0, "a|b"]]))
    | $i$ | $|w_i|$ |
    |---|---|
    | 0 | a\\|b |
    """
    def line(cells):
        return "| " + " | ".join(_cell(c) for c in cells) + " |"

    return _Markdown("\n".join([line(header), "|" + "---|" * len(header), *(line(r) for r in rows)]))


def _cell(cell) -> str:
    parts = str(cell).replace("\n", "<br>").split("$")
    return "$".join(part if k % 2 else part.replace("|", "\\|") for k, part in enumerate(parts))
