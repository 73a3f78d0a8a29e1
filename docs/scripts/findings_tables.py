"""The summary tables of docs/findings.md: the best and worst method per metric on
each data set, and the agreement of each ranking with the thesis's grouping.

Run:  .venv/bin/python docs/scripts/findings_tables.py   (about half a minute)
"""

from __future__ import annotations

from pathlib import Path

from symnurbs import thesis
from symnurbs.quality.methods import METRICS, compare_methods
from symnurbs.io import read_points
from symnurbs.kernel.real import Real

DATA = Path(__file__).resolve().parent.parent / "data"
SETS = {
    "thesis": thesis.POINTS,
    "sharp turns": read_points(str(DATA / "sharp-turns.csv")),
    "uneven spacing": read_points(str(DATA / "uneven-spacing.csv")),
    "circle": read_points(str(DATA / "circle.csv")),
}


def _numbers(ranks, rank):
    return ", ".join(str(n) for n in sorted(n for n, r in ranks.items() if r == rank))


def _best_and_worst(table, key) -> str:
    ranks = table.ranks[key]
    worst = max(ranks.values())
    return "all tied" if worst == 1 else f"{_numbers(ranks, 1)} (worst {_numbers(ranks, worst)})"


def _agreement(table, key) -> str:
    a = table.agreement[key]
    tau = "n/a (all tied)" if a.kendall_tau_b is None else Real.from_expr(a.kendall_tau_b).decimal(2)
    return f"{tau}; {', '.join(map(str, a.group_ranks['very precise']))}"


def _print_table(tables, cell) -> None:
    """One row per metric, one column per data set, ``cell(table, metric key)``."""
    print("| metric | " + " | ".join(SETS) + " |\n|---|" + "---|" * len(SETS))
    for metric in METRICS:
        cells = [cell(t, metric.key) for t in tables.values()]
        print(f"| {metric.label.replace('|', '&#124;')} | " + " | ".join(cells) + " |")


def main() -> None:
    tables = {name: compare_methods(points) for name, points in SETS.items()}
    print("Best method (rank 1) and worst, per metric:\n")
    _print_table(tables, _best_and_worst)
    print("\nKendall tau_b with the thesis's grouping; ranks of its very precise methods 4, 6, 9:\n")
    _print_table(tables, _agreement)


if __name__ == "__main__":
    main()
