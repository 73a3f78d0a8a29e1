# ---
# jupyter:
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 4 · Comparing the nine methods
#
# Chapter 4 of the thesis, *Porovnání metod interpolace* (comparison of the
# interpolation methods): the nine combinations of a knot vector (Def. 7–9) and a
# parametrization (Def. 10–12) on the data of chapter 3, all with centroid weights,
# drawn in Figures 8–10 and sorted into three groups by an "error" (*chyba*) that the
# thesis never defines. Here the nine curves are measured instead, under seven defined
# metrics (`symnurbs.quality`, `symnurbs.quality.methods`), and each ranking is set
# against the thesis's grouping. The figures come from `symnurbs.io.plotting`.

# %%
# %matplotlib inline
from IPython.display import Markdown, Math, display

from symnurbs import thesis
from symnurbs.io import latex, plotting
from symnurbs.quality.methods import GROUP_ORDER, METRICS, THESIS_GROUPS, compare_methods, comparison_to_dict
from symnurbs.io.plotting import markdown_table
from symnurbs.checking.report import thesis_report
from symnurbs.checking.verify import load_transcription

printed = {item["id"]: item for item in load_transcription()["items"]}
CZECH = {
    "uniform": "uniformní", "average": "průměrový", "centroid": "těžišťový",
    "chord": "tětivový", "centripetal": "dostředivý",
}

# %% [markdown]
# ## Table 2 — the curves compared (*tabulka vytvořených NURBS křivek*)
#
# The thesis numbers the methods 1–9; `symnurbs.thesis.METHODS` keeps that numbering.
# The last column checks it against the transcription of Table 2.

# %%
markdown_table(
    ["no.", "knot vector (*uzlový vektor*)", "parametrization (*vektor parametrizace*)", "as printed"],
    [
        (number, f"{knots} ({CZECH[knots]})", f"{parametrization} ({CZECH[parametrization]})",
         "✓" if printed["error[chapter4]"]["methods"][str(number)] == [knots, parametrization] else "⚠")
        for number, (knots, parametrization) in thesis.METHODS.items()
    ],
)

# %% [markdown]
# `compare_methods` builds the nine curves and measures each of them (a few seconds).
# On this data all nine collocation systems are regular; a method whose system is
# singular (centroid knots can break the Schoenberg–Whitney condition, notebook 2)
# would be reported with its error, never dropped.
#
# Only methods 1 and 4 have rational parameters and knots, so only they are exact;
# the others are certified decimals (every digit shown is proven). Uniform and
# centroid knots ignore the parameters, so methods 1–3 share one knot vector and 7–9
# another; only the averaging knots of 4–6 follow the parametrization.

# %%
comparison = compare_methods(thesis.POINTS)
markdown_table(
    ["no.", "interior knots $u_4, \\dots, u_8$", "numbers"],
    [(m.number, f"${latex.vector(m.curve.knots[4:9], digits=4)}$", "exact" if m.curve.is_exact else "certified")
     for m in comparison.methods],
)

# %% [markdown]
# ## Figures 8–10
#
# One figure per knot vector, as in the thesis: the uniform parametrization green, the
# chord-length one blue, the centripetal one red. The data polygon is dotted, each
# control polygon dashed in the colour of its curve.
#
# ### Figure 8 — uniform knot vector (*uzlový vektor uniformní*): methods 1, 2, 3
#
# The curves of chapter 3 (Figure 7) again.

# %%
plotting.curves_figure(comparison, "uniform")

# %% [markdown]
# ### Figure 9 — centroid knot vector (*uzlový vektor těžišťový*): methods 7, 8, 9

# %%
plotting.curves_figure(comparison, "centroid")

# %% [markdown]
# ### Figure 10 — averaging knot vector (*uzlový vektor průměrový*): methods 4, 5, 6

# %%
plotting.curves_figure(comparison, "average")

# %% [markdown]
# ## The thesis's verdict
#
# The thesis sorts the nine methods into three groups by their "error":

# %%
verdict = printed["error[chapter4]"]
markdown_table(
    ["group", "error", "methods"],
    [(group, verdict["thresholds"][group], ", ".join(map(str, methods))) for group, methods in verdict["groups"].items()],
)

# %% [markdown]
# It calls method 4 (averaging knots, uniform parameters) the most reliable, and 6
# and 9 also very precise; method 1 of chapter 3 depends on the shape of the data
# polygon; the rest it calls unreliable. The reproduction report of notebook 3 gives
# this item its own verdict:

# %%
item = thesis_report().item("error[chapter4]")
Markdown(f"**{item.verdict}** — {item.why}")

# %% [markdown]
# So the grouping cannot be recomputed: there is no number to reproduce. What can be
# done is to measure the curves by stated, reproducible criteria and see which of
# them, if any, orders the methods as the thesis's groups do.
#
# ## Seven defined metrics (`symnurbs.quality`)
#
# Every metric is *lower is better*, and every one is computed from the exact
# per-span polynomials of eq. (20)–(21). Which numbers are proven and which are
# numerical estimates is stated per metric (the module docstring of
# `symnurbs.quality` gives the methods):

# %%
markdown_table(["metric", "definition", "status"], [(m.label, m.definition, m.kind) for m in METRICS])

# %% [markdown]
# ### The thesis data
#
# Each cell: the value (four significant digits) and its rank among the nine methods
# in brackets, rank 1 best. "extra inflections" shows the curve's inflections against
# the sign changes of the data polygon's turning; "@P2" is the control point
# farthest from its data point.

# %%
table = comparison_to_dict(comparison, digits=4)


def cell(key, value):
    """One metric of one method as `value [rank]` (display only)."""
    shown = value["value"]
    if key == "inflection_excess":
        shown = f"{shown} ({value['curve']} vs {value['polygon']})"
    elif key == "max_control_deviation":
        shown = f"{shown} @P{value['index']}"
    return f"{shown} [{value['rank']}]"


markdown_table(
    ["no.", "knots", "parametrization", "thesis group"] + [m.label for m in METRICS],
    [[m["number"], m["knots"], m["parametrization"], THESIS_GROUPS[m["number"]]]
     + [cell(metric.key, m["metrics"][metric.key]) for metric in METRICS]
     for m in table["methods"]],
)

# %% [markdown]
# The same as a chart, one panel per metric; the bar colour is the thesis's group
# (green very precise, sand medium, red imprecise), the number on a bar its rank.

# %%
plotting.metrics_figure(comparison)

# %% [markdown]
# ### The rankings against the thesis's grouping
#
# For each metric: the methods from best to worst, the ranks that the thesis's groups
# take, and two rank correlations between the group order (very precise < medium <
# imprecise) and the metric — Kendall's $\tau_b$ and Spearman's $\rho$, exact numbers
# computed by `compare_methods` (+1: the metric orders the methods as the groups do,
# 0: unrelated, −1: reversed).

# %%
markdown_table(
    ["metric", "best → worst"] + [f"ranks of the {g}" for g in GROUP_ORDER] + ["$\\tau_b$", "$\\rho$"],
    [
        [metric.label, " ".join(map(str, table["rankings"][metric.key]))]
        + [", ".join(map(str, a.group_ranks[g])) for g in GROUP_ORDER]
        + [f"${latex.number(x)} \\doteq {latex.number(x, digits=3)}$" for x in (a.kendall_tau_b, a.spearman_rho)]
        for metric in METRICS
        for a in [comparison.agreement[metric.key]]
    ],
)

# %% [markdown]
# The groups tie their members, so even a ranking of the nine methods in exact group
# order, without ties, cannot reach 1:

# %%
best = comparison.agreement[METRICS[0].key]
Math(rf"\tau_b \le {latex.number(best.best_tau_b)} \doteq {latex.number(best.best_tau_b, digits=3)},\qquad "
     rf"\rho \le {latex.number(best.best_rho)} \doteq {latex.number(best.best_rho, digits=3)}")

# %% [markdown]
# Every correlation is positive, so the grouping is never contradicted outright — but
# none of the seven rankings puts the three groups in order (the very precise
# methods 4, 6, 9 first, then method 1, then the rest). Method 1, "medium", comes
# last by arc-length excess and by both distances from the data polygon.
#
# ## Curvature combs
#
# At each point the tooth of the comb is proportional to the curvature $|\kappa|$ and
# points away from the centre of curvature; an inflection is where the comb changes
# side. Each panel has its own scale (in its title), so compare shapes here and
# magnitudes in the bending-energy column above.

# %%
plotting.combs_figure(comparison, "uniform")

# %%
plotting.combs_figure(comparison, "centroid")

# %%
plotting.combs_figure(comparison, "average")

# %% [markdown]
# The three uniform-knot curves overshoot behind $\mathbf{Q}_0$ and turn back sharply
# near the start, hence their large bending energies and speed ratios.
#
# ## The findings (`docs/findings.md`)
#
# The repository's findings repeat this comparison on three more data sets (a
# switchback with hairpin turns, unevenly spaced clusters, and ten exact points on a
# circle; `symnurbs compare FILE` runs any data). In short:
#
# - **Closeness to the data polygon** (arc-length excess, both distances,
#   max $|\mathbf{P}_i - \mathbf{Q}_i|$) is won by averaging knots every time
#   (methods 6 or 4), once by method 9.
# - **Smoothness** (bending energy, speed ratio) is won by chord-length or centripetal
#   parameters with averaging or centroid knots (methods 5, 6, 8, 9). Method 4, the
#   thesis's best, is poor there on uneven data, with near-cusps at the clusters.
# - **Uniform knots with chord-length parameters** (method 2) are the worst by every
#   closeness metric on the three other data sets: uniform knots ignore the chords
#   the parameters follow. **Centroid knots with uniform parameters** (method 7) are
#   the worst by bending energy on the uneven data and the circle.
# - The thesis's grouping agrees best with the closeness metrics on the other data
#   ($\tau_b$ 0.52–0.80) and least with smoothness ($\tau_b$ 0.035–0.45): read as
#   staying near the data polygon, its undefined "error" is plausible; read as a
#   fair curve, it is not. On the thesis's own data the agreement is weakest
#   (closeness $\tau_b$ 0.31–0.38), and of all 28 rankings only one puts the three
#   groups in order.
# - **Schoenberg–Whitney**: centroid knots ignore the parameters and make the
#   system (5) singular on irregular data (up to a third of random point sets at
#   degree 2); averaging knots cannot fail, and uniform knots cannot with uniform
#   parameters.
#
# Four data sets, one degree and one weighting are evidence, not a law; the findings
# state the limits (the maximum distance and the speed ratio are numerical extrema
# without error bounds, the quadratures carry estimates, not bounds).
