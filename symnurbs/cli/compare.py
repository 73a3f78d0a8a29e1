"""``symnurbs compare``: the nine methods of Table 2 × the metrics of chapter 4.

    symnurbs compare [thesis|FILE|-] [--degree P] [--weights centroid|unit]
                     [--format text|markdown|json] [--digits D] [--plot DIR]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..construction import thesis
from ..construction.weights import WEIGHTINGS
from ..errors import InputError, MissingDependencyError
from ..io.data_files import read_points
from ..kernel.real import Real
from ..quality.methods import (
    GROUP_ORDER,
    METRICS,
    THESIS_GROUPS,
    Comparison,
    MethodResult,
    compare_methods,
    comparison_to_dict,
)
from ..quality.metrics import mpf_decimal
from .args import int_in_range

__all__ = ["add_parser", "render_text", "render_markdown"]

#: The estimates carry about 20 correct digits (quality.WORKING_DIGITS).
_DIGITS = int_in_range("digits", 1, 20)


def add_parser(commands) -> None:
    p = commands.add_parser(
        "compare", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=READING,
        help="the nine methods of Table 2 ranked under defined quality metrics (chapter 4)",
        description="Build the nine curves of Table 2 (knot vector x parametrization), measure each "
        "(arc-length excess, distance from the data polygon, bending energy, inflections, "
        "max |P_i - Q_i|, speed ratio), rank them per metric and state how each ranking agrees "
        "with the thesis's grouping (very precise 4, 6, 9; medium 1; imprecise 2, 3, 5, 7, 8).",
    )
    p.add_argument("source", nargs="?", default="thesis",
                   help="'thesis' (the default: the chapter-3 data), a CSV or JSON file of points, or - for stdin")
    p.add_argument("--degree", type=int, default=thesis.DEGREE, help=f"degree p (default {thesis.DEGREE})")
    p.add_argument("--weights", choices=WEIGHTINGS, default="centroid", help="weights (default centroid)")
    p.add_argument("--format", choices=("text", "markdown", "json"), default="text", help="output format")
    p.add_argument("--digits", type=_DIGITS, default=6, help="significant digits shown (default 6)")
    p.add_argument("--plot", metavar="DIR", help="also write PNG figures (1200x800 pixels) into DIR")
    p.set_defaults(run=run)


#: How to read the output (``--help``); the text and Markdown say it in short.
READING = """\
How to read the output:
  value [rank]      the metric's value, and the method's rank among the nine under
                    that metric: 1 is best (lower is better for every metric);
                    equal values share a rank.
  2.64817 @P2       max |P_i - Q_i| and the index i where it is largest.
  0 (3 vs 3)        extra inflections: |c - p|, with c the curve's inflections and p
                    the data polygon's turning-sign changes; '? vs p': c undecided.
  no curve (cause)  the method builds no curve on these data (the message says why).
  best to worst     the method numbers in rank order under one metric.
  ranks taken: very precise 1, 2, 4
                    the ranks that the methods of each thesis group take
                    (very precise 4, 6, 9; medium 1; imprecise 2, 3, 5, 7, 8).
  Kendall tau_b, Spearman rho
                    rank correlations between the metric's ranking and the thesis's
                    grouping: +1 the same order, 0 unrelated, -1 reversed.
  (without ties at best 0.799, 0.894)
                    the largest tau_b and rho a ranking of distinct values can
                    reach, the one in exact group order: the groups tie their
                    members (three methods share 'very precise'), so such a ranking
                    cannot reach 1. Compare tau_b and rho with these.
"""


def run(args) -> int:
    if args.source == "thesis":
        points, name = thesis.POINTS, "the thesis data (chapter 3)"
    else:
        points = read_points(args.source, stdin=sys.stdin)
        name = "standard input" if args.source == "-" else args.source
    directory = _plot_directory(args.plot) if args.plot else None
    comparison = compare_methods(points, args.degree, weights=args.weights)
    if args.format == "json":
        out = comparison_to_dict(comparison, args.digits)
        out["data"]["source"] = name
        json.dump(out, sys.stdout, indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
    elif args.format == "markdown":
        sys.stdout.write(render_markdown(comparison, args.digits, name))
    else:
        sys.stdout.write(render_text(comparison, args.digits, name))
    if directory is not None:
        from ..io.plotting import write_figures

        for path in write_figures(comparison, directory):
            print(f"wrote {path}", file=sys.stderr)
    return 0


def _plot_directory(text: str) -> Path:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise MissingDependencyError("--plot needs matplotlib: pip install 'symnurbs[plot]'") from None
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise InputError(f"--plot needs a directory, {text!r} is a file")
    return path


# -- rendering ----------------------------------------------------------------------


def _cell(m: MethodResult, key: str, digits: int) -> str:
    q = m.quality
    if key == "inflection_excess":
        f = q.inflections
        if f is None:
            return "n/a"
        if f.curve is None:
            return f"? vs {f.polygon}"
        return f"{f.excess} ({f.curve} vs {f.polygon})"
    if key == "max_control_deviation":
        d = q.max_control_deviation
        return f"{d.value.decimal(digits)} @P{d.index}"
    if key == "speed_ratio":
        return mpf_decimal(q.speed.ratio, digits)
    return mpf_decimal(getattr(q, key).value, digits)


def _table(comparison: Comparison, digits: int):
    """The header and one row per method; the row of a method without a curve has
    four cells, the last :func:`failure_note` (it spans the metric columns)."""
    header = ["#", "knots", "parametrization"] + [metric.label for metric in METRICS]
    rows = []
    for m in comparison.methods:
        row = [str(m.number), m.knots, m.parametrization]
        if m.quality is None:
            row.append(failure_note(m))
        else:
            for metric in METRICS:
                rank = comparison.ranks[metric.key].get(m.number)
                row.append(_cell(m, metric.key, digits) + (f" [{rank}]" if rank is not None else ""))
        rows.append(row)
    return header, rows


def failure_note(m: MethodResult) -> str:
    """``no curve (<cause>): <the exception's message>``."""
    return f"no curve ({m.cause or 'error'}): {m.error}"


def _group_text() -> str:
    return "; ".join(
        f"{g} {', '.join(str(n) for n in sorted(THESIS_GROUPS) if THESIS_GROUPS[n] == g)}" for g in GROUP_ORDER
    )


def _agreement_lines(comparison: Comparison) -> list[str]:
    lines = []
    for metric in METRICS:
        ranks = comparison.ranks[metric.key]
        a = comparison.agreement[metric.key]
        order = " ".join(str(n) for n in sorted(ranks, key=lambda n: (ranks[n], n)))
        where = "ranks taken: " + "; ".join(f"{g} {', '.join(map(str, r)) or '-'}" for g, r in a.group_ranks.items())
        show = lambda v: "n/a" if v is None else Real.from_expr(v).decimal(3)  # noqa: E731
        lines.append(
            f"{metric.label}: best to worst {order or '-'}; {where}; Kendall tau_b = {show(a.kendall_tau_b)}, "
            f"Spearman rho = {show(a.spearman_rho)} (without ties at best {show(a.best_tau_b)}, {show(a.best_rho)})"
        )
    return lines


def _intro(comparison: Comparison, name: str) -> list[str]:
    return [
        f"The nine methods of Table 2 on {name}: {len(comparison.points)} points, degree {comparison.degree}, "
        f"{comparison.weights} weights.",
        "Each cell: value [rank]; rank 1 is best (every metric: lower is better; equal values share a rank).",
    ]


def _agreement_intro() -> list[str]:
    return [
        "Per metric: the methods from best to worst; the ranks each group's methods take; Kendall's tau_b and "
        "Spearman's rho of the ranking against the groups (+1 the groups' order, 0 unrelated, -1 reversed); "
        "'without ties at best': what a ranking of distinct values reaches in exact group order, short of 1 "
        "because the groups tie their members. `symnurbs compare --help` explains every phrase.",
    ]


def _legend() -> list[str]:
    return [f"  {m.label}: {m.definition} ({m.kind})" for m in METRICS]


def render_text(comparison: Comparison, digits: int, name: str) -> str:
    header, rows = _table(comparison, digits)
    spans = lambda r, k: len(r) < len(header) and k == len(r) - 1  # noqa: E731  a failure note, not a column
    widths = [max(len(r[k]) for r in [header] + rows if k < len(r) and not spans(r, k)) for k in range(len(header))]
    line = lambda r: "  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip()  # noqa: E731
    out = _intro(comparison, name) + ["", line(header), line(["-" * w for w in widths])]
    out += [line(r) for r in rows]
    out += ["", "Metrics:"] + _legend()
    out += ["", f"Agreement with the thesis's grouping ({_group_text()}):"]
    out += [f"  {x}" for x in _agreement_intro()]
    out += [f"  {x}" for x in _agreement_lines(comparison)]
    return "\n".join(out) + "\n"


def render_markdown(comparison: Comparison, digits: int, name: str) -> str:
    header, rows = _table(comparison, digits)
    esc = lambda c: c.replace("|", "\\|")  # noqa: E731
    out = _intro(comparison, name) + [""]
    out.append("| " + " | ".join(esc(c) for c in header) + " |")
    out.append("|" + "|".join("---" for _ in header) + "|")
    out += ["| " + " | ".join(esc(c) for c in r + [""] * (len(header) - len(r))) + " |" for r in rows]
    out += ["", "Metrics:", ""] + [f"- {x.strip()}" for x in _legend()]
    out += ["", f"Agreement with the thesis's grouping ({_group_text()}):", ""] + _agreement_intro() + [""]
    out += [f"- {x}" for x in _agreement_lines(comparison)]
    return "\n".join(out) + "\n"
