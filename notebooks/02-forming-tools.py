# ---
# jupyter:
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 2 · Forming tools: parameters, knots and weights
#
# Chapter 2 of the thesis, *Tvarovací nástroje* (forming tools): the methods that
# choose the **parameter vector** $H$ (*vektor parametrizace*, Def. 10–12), the
# **knot vector** $U$ (*uzlový vektor*, Def. 7–9) and the **weights** of the control
# points (*váhy řídicích bodů*, Def. 13). Each method is computed here, exactly, on a
# small example, next to its formula.
#
# Notation as in the thesis: data points $\mathbf{Q}_0, \dots, \mathbf{Q}_n$, degree
# $p$, knots $u_0, \dots, u_m$ with $m = n + p + 1$, and $|\mathbf{AB}|$ the distance
# of two points.
#
#
# Every vector is typeset by `symnurbs.io.latex`: exactly, and where it is irrational
# also with six decimal places, correctly rounded and proven ($\doteq$).

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
from IPython.display import Math, display

import symnurbs
from symnurbs.io import latex
from symnurbs.construction.knots import centroids, knot_vector
from symnurbs.construction.parameters import parameter_vector
from symnurbs.io.plotting import markdown_table
from symnurbs.checking.report import thesis_report
from symnurbs.construction.weights import centroid


# %% [markdown]
# ## The example
#
# Five points, chosen so that the sides of the data polygon have the lengths 5, 5,
# 13 and 8: chord-length parameters come out rational, centripetal ones do not.
# Degree $p = 2$, so $n = 4$ and $m = 7$.

# %%
Q = [(0, 0), (3, 4), (3, 9), (15, 14), (15, 22)]
p = 2
n, m = len(Q) - 1, len(Q) + p

# %% [markdown]
# ## 2.2 Parameter vector (*vektor parametrizace*)
#
# ### Definition 10 — uniform (*uniformní*)
#
# The parameter values are evenly spaced, whatever the data:
#
# $$h_i = \frac{i}{n}, \quad i = 0, \dots, n. \tag{10}$$

# %%
H_uniform = parameter_vector(Q, "uniform")
Math(latex.vector(H_uniform, name="H_u"))

# %% [markdown]
# ### Definition 11 — chord length (*tětivový*)
#
# The parameter values follow the lengths of the sides of the data polygon, an
# approximation of the arc length:
#
# $$h_0 = 0, \qquad h_i = \frac{\sum_{j=1}^{i} |\mathbf{Q}_{j-1}\mathbf{Q}_j|}{\sum_{j=1}^{n} |\mathbf{Q}_{j-1}\mathbf{Q}_j|},
#   \quad i = 1, \dots, n. \tag{11}$$
#
# With sides 5, 5, 13, 8 (total 31):

# %%
H_chord = parameter_vector(Q, "chord")
Math(latex.vector(H_chord, name="H_t"))

# %% [markdown]
# How one of these values comes about: `symnurbs.explain` takes the name of any
# quantity (the ids of `symnurbs check --list`, here `H[chord][2]`, the parameter
# $h_2$ of the chord-length parametrization) and derives it from the definition, one
# step at a time, each step with its exact value. Follow it with pencil and paper:
# the chord lengths, their partial sums, the quotient.

# %%
symnurbs.explain("H[chord][2]", data=Q, degree=p)

# %% [markdown]
# ### Definition 12 — centripetal (*dostředivý*)
#
# The square roots of the side lengths, which damp the overshoots at sharp corners of
# the data polygon:
#
# $$h_0 = 0, \qquad h_i = \frac{\sum_{j=1}^{i} \sqrt{|\mathbf{Q}_{j-1}\mathbf{Q}_j|}}{\sum_{j=1}^{n} \sqrt{|\mathbf{Q}_{j-1}\mathbf{Q}_j|}},
#   \quad i = 1, \dots, n. \tag{12}$$
#
# Now the values are irrational; the library keeps them exactly, as sums of roots.

# %%
H_centripetal = parameter_vector(Q, "centripetal")
display(Math(latex.vector(H_centripetal, name="H_d")))
Math(latex.vector(H_centripetal, name="H_d", digits=6))

# %% [markdown]
# The same steps with square roots of the side lengths: $\sqrt{5}$ and $\sqrt{13}$
# stay exact, and the quotient is a sum of roots, written exactly and as a decimal
# whose every digit is proven ($\approx$).

# %%
symnurbs.explain("H[centripetal][2]", data=Q, degree=p)

# %% [markdown]
# The three side by side:

# %%
parameters = {"uniform": H_uniform, "chord": H_chord, "centripetal": H_centripetal}
markdown_table(
    ["$i$"] + [f"{name} $h_i$" for name in parameters],
    [[i] + [f"${latex.number(H[i], digits=4)}$" for H in parameters.values()] for i in range(n + 1)],
)

# %% [markdown]
# **Move the points yourself.** `symnurbs.explore` shows the curve with its control
# polygon; drag a data point and the curve is rebuilt, exactly, in this kernel. Switch
# the parametrization (`"uniform"`, `"chord"`, `"centripetal"`) and drag again: with
# chord lengths, moving $\mathbf{Q}_2$ far away changes every $h_i$, with uniform
# parameters none. (`symnurbs serve` is the same explorer in the browser, with the
# basis functions and the formulas.)

# %%
explorer = symnurbs.explore(Q, degree=p, parametrization="chord")
explorer

# %% [markdown]
# After dragging, the widget's state is exact Python again: the points as they are now
# and the curve built from them (run this cell again after a drag).

# %%
display(Math(r"\mathbf{Q} = " + ", ".join(latex.point(q) for q in explorer.points)))
Math(latex.vector(explorer.curve.parameters, name="H_t", digits=4))

# %% [markdown]
# ## 2.1 Knot vector (*uzlový vektor*)
#
# All three methods give a clamped vector: $u_0 = \dots = u_p = 0$ and
# $u_{m-p} = \dots = u_m = 1$. They differ in the $n - p$ interior knots.
#
# ### Definition 7 — uniform (*uniformní*)
#
# $$u_i = \frac{i - p}{m - 2p}, \quad i = p + 1, \dots, m - p - 1. \tag{6}$$

# %%
Math(latex.vector(knot_vector(Q, p, "uniform"), name="U"))

# %% [markdown]
# ### Definition 8 — averaging (*průměrový*)
#
# Each interior knot is the mean of $p$ consecutive parameter values, so this vector
# depends on the parametrization:
#
# $$u_i = \frac{1}{p} \sum_{j=i-p}^{i-1} h_j, \quad i = p + 1, \dots, m - p - 1. \tag{7}$$

# %%
for name, H in parameters.items():
    U, symbol = knot_vector(Q, p, "average", parameters=H), rf"U_{{\text{{average}}}}(H_{{\text{{{name}}}}})"
    display(Math(latex.vector(U, name=symbol)))
    if not all(u.is_Rational for u in U):  # irrational: with six places too
        display(Math(latex.vector(U, name=symbol, digits=6)))

# %% [markdown]
# The knot $u_3$ of the averaging vector over the chord-length parameters, derived:
# first the clamped ends ($m = n + p + 1$), then the mean (7) of $h_1$ and $h_2$.

# %%
symnurbs.explain("U[3]", data=Q, degree=p, parametrization="chord", knots="average")

# %% [markdown]
# ### Definition 9 — centroid (*těžišťový*)
#
# The knots follow the distances between the centroids $\mathbf{T}_i$ (*těžiště*) of
# $p + 2$ consecutive data points; the parameter vector plays no part:
#
# $$\mathbf{T}_0 = \mathbf{Q}_0, \qquad \mathbf{T}_i = \frac{1}{p+2} \sum_{j=i-1}^{i+p} \mathbf{Q}_j, \quad i = 1, \dots, n-p,
#   \qquad \mathbf{T}_{n-p+1} = \mathbf{Q}_n, \tag{8}$$
#
# $$u_i = \frac{1}{L} \sum_{j=1}^{i-p} l_j, \quad i = p + 1, \dots, m - p - 1, \tag{9}$$
#
# with $l_j = |\mathbf{T}_{j-1}\mathbf{T}_j|$ and $L$ the sum of all these distances.

# %%
T = centroids(Q, p)
markdown_table(["$i$", "$\\mathbf{T}_i$"], [(i, f"${latex.point(t)}$") for i, t in enumerate(T)])

# %%
U_centroid = knot_vector(Q, p, "centroid")
display(Math(latex.vector(U_centroid, name=r"U_{\text{centroid}}")))
Math(latex.vector(U_centroid, name=r"U_{\text{centroid}}", digits=6))

# %% [markdown]
# The derivation of $u_4$ goes through all of (8) and (9): the centroids
# $\mathbf{T}_i$, the distances $l_j$ between them, their sum $L$ and the partial sum
# over $L$.

# %%
symnurbs.explain("U[4]", data=Q, degree=p, knots="centroid")

# %% [markdown]
# Equation (8) defines $n - p + 2 = 4$ centroids, hence $n - p + 1 = 3$ distances
# $l_1, l_2, l_3$, and $L$ is their sum; the thesis declares only
# $l_1, \dots, l_{n-p}$. The library uses all of them: with $L = l_1 + \dots + l_{n-p}$
# the last interior knot $u_{m-p-1}$ would equal 1, a knot of multiplicity $p + 2$.
# The reproduction report of the thesis (`symnurbs.checking.report`, see notebook 3) checks the
# index ranges the thesis prints against the construction and records the point:

# %%
item = thesis_report().item("range[Def.9].l")
markdown_table(["printed", "verdict", "correct", "why"], [(f"`{item.printed}`", item.verdict, item.correction, item.why)])

# %% [markdown]
# ### When the knots do not fit the parameters
#
# Centroid knots ignore $H$, so on unevenly spaced data the **Schoenberg–Whitney
# condition** $u_i < h_i < u_{i+p+1}$ can fail, and the system (5) has no solution.
# The library says so, naming the offending values:

# %%
uneven = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (50, 1), (51, 1)]
try:
    symnurbs.interpolate(uneven, degree=2, parametrization="uniform", knots="centroid")
except symnurbs.SymnurbsError as error:
    print(type(error).__name__ + ":", error)

# %% [markdown]
# ## 2.3 Weights of the control points (*váhy řídicích bodů*)
#
# ### Definition 13 — centroid weights (*těžišťové váhy*)
#
# With $\mathbf{T}$ the centroid of the whole data polygon,
#
# $$\mathbf{T} = \frac{1}{n+1} \sum_{i=0}^{n} \mathbf{Q}_i, \tag{13}$$
#
# $$w_i = \sqrt{|\mathbf{Q}_i \mathbf{T}|}, \quad i = 0, \dots, n. \tag{14}$$
#
# Each weight is a fourth root of a rational number: the points far from the centroid
# weigh more.

# %%
Math(r"\mathbf{T} = " + latex.point(centroid(Q)))

# %%
curve = symnurbs.interpolate(Q, degree=p, weights="centroid")
display(Math(latex.weights(curve)))
Math(latex.weights(curve, digits=6))

# %% [markdown]
# Where the fourth roots come from, for $w_1$: the centroid (13), the squared
# distance $|\mathbf{Q}_1\mathbf{T}|^2$ (rational, since the data are), its square
# root, and the square root of that.

# %%
symnurbs.explain("w[1]", data=Q, degree=p)

# %% [markdown]
# ### Other weights
#
# Equal weights give a B-spline curve (Remark 1 of the thesis); the library calls them
# `"unit"`. Any positive numbers can also be given, one per point; notebook 5 moves
# them one at a time to show what a weight does.

# %%
for weights in ("unit", [1, 2, 3, 2, 1]):
    display(Math(latex.weights(symnurbs.interpolate(Q, degree=p, weights=weights)) + rf"\qquad \texttt{{weights={weights!r}}}"))

# %% [markdown]
# ## Where the values fall
#
# Each row marks on $\langle 0, 1\rangle$ the parameter values (dots) or the interior
# knots (bars) of one method, in the thesis's colours: uniform green, chord-length
# blue, centripetal red; the knot vectors that ignore the parameters in black.

# %%
COLOURS = {"uniform": "green", "chord": "blue", "centripetal": "red"}
rows = [(f"$H$ {name}", H, "o", COLOURS[name]) for name, H in parameters.items()]
rows += [("$U$ uniform", knot_vector(Q, p, "uniform")[p + 1:-p - 1], "|", "black")]
rows += [(f"$U$ average of $H$ {name}", knot_vector(Q, p, "average", parameters=H)[p + 1:-p - 1], "|", COLOURS[name])
         for name, H in parameters.items()]
rows += [("$U$ centroid", knot_vector(Q, p, "centroid")[p + 1:-p - 1], "|", "black")]
fig, ax = plt.subplots(figsize=(8, 3.2))
for y, (label, values, marker, colour) in enumerate(reversed(rows)):
    ax.hlines(y, 0, 1, color="0.85")
    ax.plot([float(v) for v in values], [y] * len(values), marker, color=colour, markersize=7 if marker == "o" else 12, markeredgewidth=2)
ax.set_yticks(range(len(rows)), [label for label, *_ in reversed(rows)])
ax.set_xlim(-0.02, 1.02)
ax.set_xlabel("$u$")
ax.set_title("Parameter values and interior knots of the example")
plt.show()

# %% [markdown]
# ## Putting it together
#
# `symnurbs.interpolate(points, degree, parametrization=…, knots=…, weights=…)` takes
# the name of each method (or explicit values). The curve keeps all three vectors; the
# later notebooks use them on the thesis's data.

# %%
curve = symnurbs.interpolate(Q, degree=p, parametrization="centripetal", knots="average")
print("exact:", curve.is_exact)
curve

# %% [markdown]
# Irrational parameters make every derived number irrational. The library then gives
# **certified decimals**, computed in interval arithmetic with every digit proven
# (`is_exact` is `False`; the coordinate functions above carry two places). The
# control points of this curve to 12 places, one row per point:

# %%
Math(r"\mathbf{P} \doteq " + latex.matrix(curve.control_points, digits=12))
