"""The statistics of a study: ranks per data set, and what they say over a corpus.

Per data set (a *block*: one data set at one degree and weighting) and metric the
methods are ranked as ``symnurbs compare`` ranks them (:func:`competition_ranks`:
lower is better, values within a relative 10^-12 tie).  Over the blocks in which
every chosen method has a value for the metric (the others are counted, not
used), with ties given their average rank:

* each method's **mean rank**, with a 95 % bootstrap interval over the blocks
  (``scipy.stats.bootstrap``, percentile method, a fixed seed);
* **win rates**: the share of blocks in which a method is best (ties all win), and
  for each pair the share in which one is strictly better than the other;
* the **Friedman test** (``scipy.stats.friedmanchisquare``) that all methods rank
  alike, and the **Nemenyi post-hoc test** (``scikit_posthocs.posthoc_nemenyi_friedman``)
  for each pair, with the critical difference q_α √(k(k+1)/(6n)), q_α from
  ``scipy.stats.studentized_range``;
* the **thesis's grouping** (very precise 4, 6, 9; medium 1; imprecise the rest)
  tested against it: Page's trend test (``scipy.stats.page_trend_test``) on each
  block's mean rank per group, predicted order very precise < medium < imprecise;
  Kendall's τ (``scipy.stats.kendalltau``) between the group order and the mean
  ranks; and, of the pairs of methods, how many Nemenyi finds different across
  groups in the thesis's direction, and alike within a group.

None of these tests is written here: the formulas are SciPy's and scikit-posthocs'.
"""

from __future__ import annotations

import math
from typing import Iterable, Sequence

from ..quality.methods import GROUP_ORDER, THESIS_GROUPS

__all__ = ["TIE", "competition_ranks", "average_ranks", "rank_table", "analyse", "ALPHA"]

TIE = 1e-12
ALPHA = 0.05
_BOOTSTRAP = 2000


def _tied(a, b) -> bool:
    if a == b:
        return True
    if isinstance(a, int) and isinstance(b, int):
        return False
    if not (math.isfinite(a) and math.isfinite(b)) or a == 0 or b == 0:
        return False
    return abs(a - b) <= TIE * max(abs(a), abs(b))


def competition_ranks(values: dict[int, float]) -> dict[int, int]:
    """Ranks 1, 2, 2, 4, ... of the methods by value, lower first; a value ties the
    one before it within a relative 10^-12 (the rule of ``symnurbs compare``)."""
    order = sorted(values, key=lambda n: (values[n], n))
    ranks: dict[int, int] = {}
    for position, number in enumerate(order):
        if position and _tied(values[order[position - 1]], values[number]):
            ranks[number] = ranks[order[position - 1]]
        else:
            ranks[number] = position + 1
    return ranks


def average_ranks(ranks: dict[int, int]) -> dict[int, float]:
    """Competition ranks turned into average ranks (a tie of k at rank r: r + (k-1)/2)."""
    sizes: dict[int, int] = {}
    for r in ranks.values():
        sizes[r] = sizes.get(r, 0) + 1
    return {n: r + (sizes[r] - 1) / 2 for n, r in ranks.items()}


def rank_table(rows: Iterable[dict], metric: str, methods: Sequence[int]):
    """(block names, matrix of average ranks, blocks left out): one row of the
    matrix per block in which every method of ``methods`` has a value of
    ``metric``, one column per method."""
    blocks: dict[tuple, dict[int, float]] = {}
    for row in rows:
        key = (row["dataset"], row["degree"], row["weights"])
        values = blocks.setdefault(key, {})
        if row["method"] in methods and row["status"] == "ok" and row[metric] is not None:
            values[row["method"]] = row[metric]
    names, table = [], []
    for key, values in blocks.items():
        if len(values) == len(methods):
            ranks = average_ranks(competition_ranks(values))
            names.append(key)
            table.append([ranks[m] for m in methods])
    return names, table, len(blocks) - len(names)


def analyse(table: Sequence[Sequence[float]], methods: Sequence[int], seed: int = 0) -> dict:
    """The statistics of one metric's rank table (blocks × methods), as a JSON-ready dict."""
    import numpy as np
    from scipy import stats

    ranks = np.asarray(table, dtype=float)
    n, k = ranks.shape if ranks.size else (0, len(methods))
    out: dict = {"blocks": n, "methods": list(methods)}
    if n == 0:
        return out
    mean = ranks.mean(axis=0)
    out["mean_rank"] = {str(m): float(v) for m, v in zip(methods, mean)}
    out["mean_rank_ci95"] = _bootstrap(ranks, methods, seed)
    best = ranks == ranks.min(axis=1, keepdims=True)
    out["win_rate"] = {str(m): float(v) for m, v in zip(methods, best.mean(axis=0))}
    out["pairwise_better"] = {
        str(a): {str(b): float((ranks[:, i] < ranks[:, j]).mean()) for j, b in enumerate(methods) if j != i}
        for i, a in enumerate(methods)}
    if n >= 2 and k >= 3 and np.ptp(ranks, axis=1).any():
        statistic, p = stats.friedmanchisquare(*ranks.T)
        out["friedman"] = {"statistic": float(statistic), "p_value": float(p), "k": k, "n": n}
        out["nemenyi"] = _nemenyi(ranks, methods)
        q = float(stats.studentized_range.ppf(1 - ALPHA, k, np.inf)) / math.sqrt(2)
        out["critical_difference"] = q * math.sqrt(k * (k + 1) / (6 * n))
        out["thesis_grouping"] = _grouping(ranks, methods, out["nemenyi"])
    return out


def _bootstrap(ranks, methods, seed: int) -> dict | None:
    import numpy as np
    from scipy import stats

    if ranks.shape[0] < 2:
        return None
    if not np.ptp(ranks, axis=0).any():  # every block ranks alike: no spread to resample
        return {str(m): [float(v), float(v)] for m, v in zip(methods, ranks[0])}
    result = stats.bootstrap((ranks,), lambda x, axis: np.mean(x, axis=axis), axis=0, vectorized=True,
                             n_resamples=_BOOTSTRAP, method="percentile", rng=np.random.default_rng(seed))
    low, high = result.confidence_interval
    return {str(m): [float(a), float(b)] for m, a, b in zip(methods, low, high)}


def _nemenyi(ranks, methods) -> dict:
    import scikit_posthocs

    p = scikit_posthocs.posthoc_nemenyi_friedman(ranks).to_numpy()
    return {str(a): {str(b): float(p[i, j]) for j, b in enumerate(methods) if j != i} for i, a in enumerate(methods)}


def _grouping(ranks, methods, nemenyi: dict) -> dict | None:
    import numpy as np
    from scipy import stats

    present = [g for g in GROUP_ORDER if any(THESIS_GROUPS[m] == g for m in methods)]
    if len(present) < 2:
        return None
    columns = [[i for i, m in enumerate(methods) if THESIS_GROUPS[m] == g] for g in present]
    group_means = np.column_stack([ranks[:, c].mean(axis=1) for c in columns])
    out: dict = {"groups": {g: [m for m in methods if THESIS_GROUPS[m] == g] for g in present}}
    out["group_mean_rank"] = {g: float(v) for g, v in zip(present, group_means.mean(axis=0))}
    if len(present) >= 3 and ranks.shape[0] >= 2:
        page = stats.page_trend_test(group_means, predicted_ranks=list(range(1, len(present) + 1)))
        out["page_trend"] = {"statistic": float(page.statistic), "p_value": float(page.pvalue),
                             "method": page.method, "predicted": " < ".join(present)}
    order = [GROUP_ORDER.index(THESIS_GROUPS[m]) for m in methods]
    tau = stats.kendalltau(order, ranks.mean(axis=0))
    out["kendall_tau"] = {"statistic": float(tau.statistic), "p_value": float(tau.pvalue)}
    mean = ranks.mean(axis=0)
    agree = disagree = 0
    total_across = total_within = 0
    for i, a in enumerate(methods):
        for j, b in enumerate(methods):
            if j <= i:
                continue
            different = nemenyi[str(a)][str(b)] < ALPHA
            ga, gb = GROUP_ORDER.index(THESIS_GROUPS[a]), GROUP_ORDER.index(THESIS_GROUPS[b])
            if ga == gb:
                total_within += 1
                disagree += different
            else:
                total_across += 1
                agree += bool(different and (mean[i] < mean[j]) == (ga < gb))
    out["pairs_across_groups_significant_in_thesis_direction"] = [agree, total_across]
    out["pairs_within_groups_significantly_different"] = [disagree, total_within]
    return out
