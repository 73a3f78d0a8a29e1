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
# drawn in Figures 8–10.

# %%
import json
from importlib import resources

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from symnurbs import Real, thesis

printed = {
    item["id"]: item
    for item in json.loads(resources.files("symnurbs").joinpath("data/thesis_printed.json").read_text())["items"]
}

# %% jupyter={"source_hidden": true}
# Display helpers (Markdown tables, points of the curves for matplotlib): they
# compute nothing about NURBS; every number comes from symnurbs.
def table(header, rows):
    """A Markdown table (display only)."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return Markdown("\n".join(lines + ["| " + " | ".join(map(str, row)) + " |" for row in rows]))


def sample(curve, count=60):
    """Points of C(u) for drawing, one array per knot span: the library's exact
    coefficients of the coordinate functions, evaluated in floating point."""
    pieces = []
    for piece in curve.coordinates():
        u = np.linspace(float(piece.span[0]), float(piece.span[1]), count)
        den = np.polynomial.polynomial.polyval(u, [float(c) for c in piece.denominator])
        pieces.append([np.polynomial.polynomial.polyval(u, [float(c) for c in num]) / den for num in piece.numerators])
    return pieces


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
table(
    ["no.", "knot vector (*uzlový vektor*)", "parametrization (*vektor parametrizace*)", "as printed"],
    [
        (number, f"{knots} ({CZECH[knots]})", f"{parametrization} ({CZECH[parametrization]})",
         "✓" if printed["error[chapter4]"]["methods"][str(number)] == [knots, parametrization] else "⚠")
        for number, (knots, parametrization) in thesis.METHODS.items()
    ],
)

# %% [markdown]
# All nine curves. Only methods 1 and 4 have rational parameters and knots, so only
# they are exact; the others are certified decimals (every digit shown is proven).
# Uniform and centroid knots ignore the parameters, so methods 1–3 share one knot
# vector and 7–9 another; only the averaging knots of 4–6 follow the parametrization.

# %%
curves = {number: thesis.curve(parametrization, knots) for number, (knots, parametrization) in thesis.METHODS.items()}
table(
    ["no.", "interior knots $u_4, \\dots, u_8$", "numbers"],
    [(number, "; ".join(Real.from_expr(u).decimal_places(4) for u in c.knots[4:9]), "exact" if c.is_exact else "certified")
     for number, c in curves.items()],
)

# %% [markdown]
# ## Figures 8–10
#
# One figure per knot vector, as in the thesis: the uniform parametrization green, the
# chord-length one blue, the centripetal one red. The data polygon is dotted, each
# control polygon dashed in the colour of its curve.

# %% jupyter={"source_hidden": true}
COLOURS = {"uniform": "green", "chord": "blue", "centripetal": "red"}


def figure(knots, title):
    fig, ax = plt.subplots(figsize=(9, 5))
    for number, (k, parametrization) in thesis.METHODS.items():
        if k != knots:
            continue
        c = curves[number]
        for s, (x, y) in enumerate(sample(c)):
            ax.plot(x, y, color=COLOURS[parametrization], linewidth=1.6,
                    label=f"{number}: {parametrization} ({CZECH[parametrization]})" if s == 0 else None)
        px, py = zip(*[[float(v) for v in P] for P in c.control_points])
        ax.plot(px, py, "--", color=COLOURS[parametrization], linewidth=0.8, alpha=0.6)
    qx, qy = zip(*[[float(v) for v in q] for q in thesis.POINTS])
    ax.plot(qx, qy, ":", color="black", marker="o", markersize=4, label="data polygon")
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    ax.set_title(title)
    plt.show()


# %% [markdown]
# ### Figure 8 — uniform knot vector (*uzlový vektor uniformní*): methods 1, 2, 3
#
# The curves of chapter 3 (Figure 7) again.

# %%
figure("uniform", "Figure 8: degree 3, uniform knot vector")

# %% [markdown]
# ### Figure 9 — centroid knot vector (*uzlový vektor těžišťový*): methods 7, 8, 9

# %%
figure("centroid", "Figure 9: degree 3, centroid knot vector")

# %% [markdown]
# ### Figure 10 — averaging knot vector (*uzlový vektor průměrový*): methods 4, 5, 6

# %%
figure("average", "Figure 10: degree 3, averaging knot vector")

# %% [markdown]
# ## The thesis's verdict
#
# The thesis sorts the nine methods into three groups by an "error" (*chyba*):

# %%
verdict = printed["error[chapter4]"]
table(
    ["group", "error", "methods"],
    [(group, verdict["thresholds"][group], ", ".join(map(str, methods))) for group, methods in verdict["groups"].items()],
)

# %% [markdown]
# It calls method 4 (averaging knots, uniform parameters) the most reliable, and 6
# and 9 also very precise; method 1 of chapter 3 depends on the shape of the data
# polygon; the rest it calls unreliable. But:

# %%
verdict["note"]

# %% [markdown]
# So the grouping cannot be reproduced from the thesis alone: there is no number to
# recompute. What can be done is to measure the curves by stated, reproducible
# criteria and see which of them, if any, gives the thesis's groups.
#
# *Coming later:* the Chapter 4 metrics of `symnurbs.quality` (candidate definitions of
# the error and other shape measures, each computed for the nine methods) will appear
# here as a table beside the thesis's groups, with the findings; `symnurbs.plotting`
# will then draw Figures 8–10 in place of the plotting cell above.
