"""The report of a study: its statistics as JSON and Markdown, and its figures.

:func:`study_report` reads a results file's rows and runs
:func:`symnurbs.study.statistics.analyse` for every metric and every (degree,
weights) of the study; :func:`render_markdown` writes the tables (mean rank with
its 95 % interval, win rate, Friedman, the thesis's grouping);
:func:`write_figures` draws, per (degree, weights), the rank distributions (one
panel per metric: the share of blocks in which a method took each rank) and the
critical-difference diagrams (scikit-posthocs), as PNG files.
"""

from __future__ import annotations

import itertools
import json
from collections import Counter
from pathlib import Path

from ..construction import thesis
from ..quality.methods import METRICS, THESIS_GROUPS
from .statistics import ALPHA, analyse, rank_table

__all__ = ["study_report", "render_markdown", "write_figures", "write_report"]


def study_report(rows: list[dict], facts: dict, seed: int = 0) -> dict:
    options = json.loads(facts.get("options", "{}"))
    methods = options.get("methods") or sorted({r["method"] for r in rows})
    configurations = sorted({(r["degree"], r["weights"]) for r in rows})
    status = Counter(r["status"] for r in rows)
    out = {"corpus": facts.get("corpus"), "description": facts.get("description"),
           "command": facts.get("command"), "symnurbs_version": facts.get("symnurbs_version"),
           "rows": len(rows), "datasets": len({r["dataset"] for r in rows}),
           "status": dict(status.most_common()), "methods": methods,
           "method_names": {str(n): f"{k} knots, {p}" for n, (k, p) in thesis.METHODS.items() if n in methods},
           "thesis_groups": {str(m): THESIS_GROUPS[m] for m in methods},
           "seconds_per_method": _mean([r["seconds"] for r in rows if r["status"] == "ok"]),
           "configurations": []}
    for degree, weights in configurations:
        part = [r for r in rows if r["degree"] == degree and r["weights"] == weights]
        entry = {"degree": degree, "weights": weights, "metrics": {}}
        for metric in METRICS:
            names, table, left_out = rank_table(part, metric.key, methods)
            result = analyse(table, methods, seed)
            result["blocks_left_out"] = left_out
            result["rank_counts"] = _rank_counts(table, methods)
            entry["metrics"][metric.key] = result
        out["configurations"].append(entry)
    return out


def _mean(values):
    return sum(values) / len(values) if values else None


def _rank_counts(table, methods) -> dict:
    counts = {str(m): Counter() for m in methods}
    for row in table:
        for m, r in zip(methods, row):
            counts[str(m)][str(r)] += 1
    return {m: dict(sorted(c.items(), key=lambda kv: float(kv[0]))) for m, c in counts.items()}


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def _f(x, digits=2) -> str:
    return "n/a" if x is None else f"{x:.{digits}f}"


def _p(x) -> str:
    return "n/a" if x is None else (f"{x:.1e}" if x < 0.001 else f"{x:.3f}")


def render_markdown(report: dict, heading: str = "##") -> str:
    lines = [f"{heading} A study of the nine methods over {report['corpus']}", ""]
    lines.append(f"Corpus: {report['description']}; {report['datasets']} data sets, {report['rows']} rows "
                 f"(data set × method), symnurbs {report['symnurbs_version']}.")
    if report.get("command"):
        lines += ["", "```sh", report["command"], "```"]
    lines += ["", "Status of the rows: " + "; ".join(f"{s}: {n}" for s, n in report["status"].items()) + "."]
    if report["seconds_per_method"] is not None:
        lines.append(f"Mean time to build and measure one method: {report['seconds_per_method']:.2f} s.")
    for entry in report["configurations"]:
        lines += ["", f"{heading}# Degree {entry['degree']}, {entry['weights']} weights", ""]
        lines += _summary_table(report, entry)
        lines += ["", "Mean rank [95 % bootstrap interval] and win rate (rank 1 is best; ties share the "
                      "average rank and all win):", ""]
        lines += _rank_table(report, entry)
        lines += ["", "Significantly different pairs (Nemenyi, α = 0.05), better first:", ""]
        for metric in METRICS:
            r = entry["metrics"][metric.key]
            pairs = _significant_pairs(r)
            lines.append(f"- {metric.label}: " + (", ".join(pairs) if pairs else "none")
                         + ("" if "nemenyi" in r else " (no test: too few blocks or no differences)"))
    return "\n".join(lines) + "\n"


def _summary_table(report: dict, entry: dict) -> list[str]:
    head = ("| metric | blocks (left out) | best to worst by mean rank | Friedman χ² (p) | CD | "
            "thesis grouping: Page L (p) | Kendall τ (p) | across-group pairs in the thesis's direction | "
            "within-group pairs different |")
    lines = [head, "|" + "---|" * 9]
    for metric in METRICS:
        r = entry["metrics"][metric.key]
        order = " ".join(sorted(r.get("mean_rank", {}), key=lambda m: (r["mean_rank"][m], int(m))))
        fr = r.get("friedman")
        g = r.get("thesis_grouping") or {}
        page, tau = g.get("page_trend"), g.get("kendall_tau")
        across = g.get("pairs_across_groups_significant_in_thesis_direction")
        within = g.get("pairs_within_groups_significantly_different")
        lines.append(
            f"| {_cell(metric.label)} | {r['blocks']} ({r['blocks_left_out']}) | {order or '-'} | "
            f"{_f(fr and fr['statistic'], 1)} ({_p(fr and fr['p_value'])}) | {_f(r.get('critical_difference'))} | "
            f"{_f(page and page['statistic'], 0)} ({_p(page and page['p_value'])}) | "
            f"{_f(tau and tau['statistic'])} ({_p(tau and tau['p_value'])}) | "
            f"{'/'.join(map(str, across)) if across else 'n/a'} | {'/'.join(map(str, within)) if within else 'n/a'} |")
    return lines


def _rank_table(report: dict, entry: dict) -> list[str]:
    methods = report["methods"]
    lines = ["| # | method | group | " + " | ".join(_cell(m.label) for m in METRICS) + " |",
             "|" + "---|" * (3 + len(METRICS))]
    for m in methods:
        cells = []
        for metric in METRICS:
            r = entry["metrics"][metric.key]
            if "mean_rank" not in r:
                cells.append("n/a")
                continue
            ci = (r.get("mean_rank_ci95") or {}).get(str(m))
            interval = f" [{ci[0]:.2f}, {ci[1]:.2f}]" if ci else ""
            cells.append(f"{r['mean_rank'][str(m)]:.2f}{interval}, {100 * r['win_rate'][str(m)]:.0f} %")
        lines.append(f"| {m} | {report['method_names'][str(m)]} | {report['thesis_groups'][str(m)]} | "
                     + " | ".join(cells) + " |")
    return lines


def _significant_pairs(r: dict) -> list[str]:
    if "nemenyi" not in r:
        return []
    mean, p = r["mean_rank"], r["nemenyi"]
    pairs = []
    for a, b in itertools.combinations(sorted(mean, key=int), 2):
        if p[a][b] < ALPHA:
            better, worse = (a, b) if mean[a] < mean[b] else (b, a)
            pairs.append(f"{better}<{worse}")
    return pairs


def write_figures(report: dict, directory: Path) -> list[Path]:
    """rank-distributions-pP-W.png and critical-difference-pP-W.png per configuration."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    directory.mkdir(parents=True, exist_ok=True)
    methods = report["methods"]
    written = []
    for entry in report["configurations"]:
        tag = f"p{entry['degree']}-{entry['weights']}"
        fig, axes = plt.subplots(2, 4, figsize=(16, 8), constrained_layout=True)
        k = len(methods)
        for ax, metric in zip(axes.flat, METRICS):
            r = entry["metrics"][metric.key]
            grid = np.zeros((k, k))
            for i, m in enumerate(methods):
                for rank, count in r["rank_counts"][str(m)].items():
                    grid[i, int(float(rank)) - 1] += count  # a tie's average rank r.5 counted at r
            grid /= max(r["blocks"], 1)
            image = ax.imshow(grid, aspect="auto", cmap="Blues", vmin=0, vmax=1)
            ax.set_title(f"{metric.label} ({r['blocks']} data sets)")
            ax.set_yticks(range(k), [f"{m} ({report['thesis_groups'][str(m)]})" for m in methods], fontsize=8)
            ax.set_xticks(range(k), [str(i + 1) for i in range(k)])
            ax.set_xlabel("rank (a tie at r.5 counted at r)")
        axes.flat[-1].axis("off")
        fig.colorbar(image, ax=axes.flat[-1], label="share of data sets", fraction=0.5)
        fig.suptitle(f"Rank distributions, degree {entry['degree']}, {entry['weights']} weights, {report['corpus']}")
        path = directory / f"rank-distributions-{tag}.png"
        fig.savefig(path, dpi=80)
        plt.close(fig)
        written.append(path)
        path = _cd_figure(entry, report, directory / f"critical-difference-{tag}.png")
        if path is not None:
            written.append(path)
    return written


def _cd_figure(entry: dict, report: dict, path: Path) -> Path | None:
    import matplotlib.pyplot as plt
    import pandas
    import scikit_posthocs

    tested = [m for m in METRICS if "nemenyi" in entry["metrics"][m.key]]
    if not tested:
        return None
    fig, axes = plt.subplots(len(tested), 1, figsize=(10, 2.1 * len(tested)), constrained_layout=True)
    axes = [axes] if len(tested) == 1 else list(axes)
    for ax, metric in zip(axes, tested):
        r = entry["metrics"][metric.key]
        names = [str(m) for m in report["methods"]]
        p = pandas.DataFrame([[1.0 if a == b else r["nemenyi"][a][b] for b in names] for a in names],
                             index=names, columns=names)
        ranks = pandas.Series({a: r["mean_rank"][a] for a in names})
        scikit_posthocs.critical_difference_diagram(ranks, p, ax=ax, alpha=ALPHA,
                                                    label_fmt_left="{label} ({rank:.2f})",
                                                    label_fmt_right="({rank:.2f}) {label}")
        ax.set_title(f"{metric.label}: mean rank, bars join methods Nemenyi does not separate "
                     f"(α = {ALPHA}, {r['blocks']} data sets)", fontsize=9)
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def write_report(report: dict, directory: Path) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "report.json").write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
    (directory / "report.md").write_text(render_markdown(report), encoding="utf-8")
    return [directory / "report.md", directory / "report.json", *write_figures(report, directory)]
