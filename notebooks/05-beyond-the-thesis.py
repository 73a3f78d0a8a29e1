# ---
# jupyter:
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 5 · Beyond the thesis
#
# Four experiments that the thesis mentions but does not carry out, each checked
# exactly:
#
# 1. what one weight does to the curve (section 2.3 of the thesis);
# 2. a circle arc drawn *exactly* by a rational quadratic — the property of NURBS the
#    conclusion (*Závěr*) of the thesis puts first;
# 3. invariance under projective maps, which the conclusion also names (B-splines are
#    only affinely invariant);
# 4. data in space.

# %%
# %matplotlib inline
from fractions import Fraction

import matplotlib.pyplot as plt
import numpy as np
import sympy
from IPython.display import Math, display

import symnurbs
from symnurbs import Real, thesis
from symnurbs.io import latex
from symnurbs.io.plotting import COLORS, markdown_table, span_samples

sympy.init_printing(use_latex="mathjax")  # exact SymPy results render as LaTeX


def exact_point(values):
    """A point of exact Reals as SymPy numbers (display only)."""
    return tuple(v.exact for v in values)


# %% [markdown]
# ## 1. What a weight does
#
# Section 2.3 of the thesis says that raising the weight $w_i$ brings the control
# point $\mathbf{P}_i$ closer to the data point $\mathbf{Q}_i$, and that raising
# weights damps overshoots and oscillations. Here every weight is 1 except one,
# $w_k$, which takes the values $1/4, \dots, 64$ in turn; the data, parameters and
# knots are those of chapter 3 with the uniform parametrization, so every number is
# rational and exact.

# %%
Q = thesis.POINTS
steps = [Fraction(1, 4), Fraction(1, 2), 1, 2, 4, 16, 64]


def with_weight(k, w):
    weights = [1] * len(Q)
    weights[k] = w
    return symnurbs.interpolate(Q, 3, weights=weights)


def distance(a, b):
    """|AB| of two exact points, correctly rounded to two places."""
    return Real.from_expr(sympy.sqrt(sum((x - sympy.Rational(y)) ** 2 for x, y in zip(a, b)))).decimal_places(2)


markdown_table(
    ["$k$"] + [f"$w_k = {latex.number(w)}$" for w in steps],
    [[k] + [distance(exact_point(with_weight(k, w).control_points[k]), Q[k]) for w in steps] for k in (2, 4, 6)],
)

# %% [markdown]
# The table gives $|\mathbf{P}_k\mathbf{Q}_k|$: for each of the three points it falls
# as $w_k$ grows, as the thesis says. But the other control points do not stay put.
# For $k = 4$, the distance $|\mathbf{P}_i\mathbf{Q}_i|$ of every control point:

# %%
markdown_table(
    ["$w_4$"] + [f"$i = {i}$" for i in range(len(Q))],
    [[f"${latex.number(w)}$"] + [distance(exact_point(P), q) for P, q in zip(with_weight(4, w).control_points, Q)] for w in steps],
)

# %% [markdown]
# Raised alone, one weight pulls its own control point in and pushes all the others
# out, and the curve swings further from the data polygon: the damping the thesis
# mentions does not come from one large weight. Whatever the weights, the curve still
# passes through every data point (checked exactly):

# %%
all(
    exact_point(c(h)) == q
    for c in (with_weight(4, w) for w in steps)
    for h, q in zip(c.parameters, Q)
)

# %% [markdown]
# **Try a weight yourself.** The explorer below starts with $w_4 = 4$ and all other
# weights 1; drag $\mathbf{Q}_4$ and watch $\mathbf{P}_4$ follow it closely, then set
# another weight (the next cell) and drag again.

# %%
explorer = symnurbs.explore(Q, weights=[1, 1, 1, 1, 4, 1, 1, 1, 1])
explorer

# %%
explorer.input = {**explorer.input, "weights": ["1", "1", "1", "1", "1/4", "1", "1", "1", "1"]}
exact_point(explorer.curve.control_points[4]), explorer.points[4]

# %% [markdown]
# Multiplying *all* the weights by one factor changes nothing at all (Remark 1 of the
# thesis: only the ratios of the weights matter):

# %%
[exact_point(P) for P in symnurbs.interpolate(Q, 3, weights=[5] * 9).control_points] == [
    exact_point(P) for P in symnurbs.interpolate(Q, 3, weights="unit").control_points
]

# %% [markdown]
# The curves for $k = 4$ and $w_4 = 1/4, 1, 4$, darker for a larger weight; the
# squares are the control points $\mathbf{P}_4$. (With $w_4 = 16$ or $64$ the curve
# leaves this window: see the second table.)

# %%
fig, ax = plt.subplots(figsize=(9, 5))
shown = [Fraction(1, 4), 1, 4]
for shade, w in zip(np.linspace(0.35, 1.0, len(shown)), shown):
    c = with_weight(4, w)
    for s, (_, (x, y)) in enumerate(span_samples(c)):
        ax.plot(x, y, color=plt.cm.Greens(shade), linewidth=1.5, label=f"$w_4 = {latex.number(w)}$" if s == 0 else None)
    ax.plot(*[float(v) for v in c.control_points[4]], "s", color=plt.cm.Greens(shade))
qx, qy = zip(*[[float(v) for v in q] for q in Q])
ax.plot(qx, qy, ":", color="black", marker="o", markersize=4, label="data polygon")
ax.annotate("$\\mathbf{Q}_4$", (float(Q[4][0]), float(Q[4][1])), textcoords="offset points", xytext=(-6, -16))
ax.set_aspect("equal")
ax.legend(fontsize=8)
ax.set_title("One weight at a time: $w_4$ varies, all other weights are 1")
plt.show()

# %% [markdown]
# ## 2. A circle arc, exactly
#
# A polynomial curve cannot follow a circle; a rational one can. A circular arc of
# angle $2\beta$ is a rational quadratic with end weights 1 and middle weight
# $\cos\beta$, its middle control point where the end tangents meet. Take
# $\cos\beta = 4/5$, $\sin\beta = 3/5$: the points at the angles $0, \beta, 2\beta,
# 3\beta, 4\beta$ on the unit circle then have rational coordinates.

# %%
F = Fraction
arc_points = [(1, 0), (F(4, 5), F(3, 5)), (F(7, 25), F(24, 25)), (F(-44, 125), F(117, 125)), (F(-527, 625), F(336, 625))]
{x**2 + y**2 for x, y in arc_points}  # the set of the values: all are 1

# %% [markdown]
# Interpolate them with degree 2, uniform parameters, the knot vector
# $(0, 0, 0, \tfrac12, \tfrac12, 1, 1, 1)$ — a double knot where the two arcs of angle
# $2\beta$ meet — and weights $(1, \tfrac45, 1, \tfrac45, 1)$:

# %%
arc_knots = [0, 0, 0, F(1, 2), F(1, 2), 1, 1, 1]
arc = symnurbs.interpolate(arc_points, degree=2, knots=arc_knots, weights=[1, F(4, 5), 1, F(4, 5), 1])
Math(r",\ ".join(rf"\mathbf{{P}}_{{{i}}} = {latex.point(P)}" for i, P in enumerate(arc.control_points)))

# %% [markdown]
# The control points are the expected ones: $\mathbf{P}_1 = (1, \tfrac34)$ is where
# the tangents at $(1, 0)$ and $(\tfrac{7}{25}, \tfrac{24}{25})$ meet. Now the exact
# check: on each knot span, with the library's exact coordinate functions,
# $x(u)^2 + y(u)^2 - 1$ simplifies to zero.

# %%
for piece in arc.coordinates():
    x, y = piece.expressions()
    display(Math(latex.span_function(piece) + rf",\qquad x^2 + y^2 - 1 = {sympy.latex(sympy.cancel(x**2 + y**2 - 1))}"))

# %% [markdown]
# The same at rational parameter values, point by point, with the library's exact
# evaluation $\mathbf{C}(u)$:

# %%
{sum(c**2 for c in exact_point(arc(F(k, 16)))) for k in range(17)}  # u = 0, 1/16, ..., 1

# %% [markdown]
# With unit weights (a B-spline, polynomial on each span) the same construction
# interpolates the same five points but leaves the circle between them:

# %%
bspline_arc = symnurbs.interpolate(arc_points, degree=2, knots=arc_knots, weights="unit")
[sum(c**2 for c in exact_point(bspline_arc(F(k, 16)))) - 1 for k in range(17)]

# %%
fig, ax = plt.subplots(figsize=(6, 5))
t = np.linspace(0, np.pi, 200)
ax.plot(np.cos(t), np.sin(t), color="0.8", linewidth=6, label="unit circle")
for curve, colour, label in ((arc, "red", "rational quadratic (NURBS)"), (bspline_arc, "blue", "unit weights (B-spline)")):
    for s, (_, (x, y)) in enumerate(span_samples(curve)):
        ax.plot(x, y, color=colour, linewidth=1.3, label=label if s == 0 else None)
px, py = zip(*[[float(v) for v in P] for P in arc.control_points])
ax.plot(px, py, "--", color="red", linewidth=0.8, marker="s", markerfacecolor="white", label="control polygon (NURBS)")
ax.plot(*zip(*[[float(v) for v in q] for q in arc_points]), "o", color="black", label="data points")
ax.set_aspect("equal")
ax.legend(fontsize=8, loc="lower left")
ax.set_title("A circle arc of 147.5°")
plt.show()

# %% [markdown]
# ## 3. Projective invariance
#
# A projective map of the plane sends $(x, y)$ to
# $\left(\frac{a_{11}x + a_{12}y + a_{13}}{a_{31}x + a_{32}y + a_{33}},\ \frac{a_{21}x + a_{22}y + a_{23}}{a_{31}x + a_{32}y + a_{33}}\right)$.
# Applied to a NURBS curve it gives again a NURBS curve: the control points are mapped,
# and each weight is multiplied by the denominator $d_i = a_{31}x_i + a_{32}y_i + a_{33}$
# at its control point. An interpolating curve is unique once $H$, $U$ and the
# weights are fixed, so interpolating the mapped data with the same $H$, $U$ and the
# weights $w_i d_i$ must give exactly the mapped curve. Checked exactly:

# %%
data = [(0, 0), (1, 2), (3, 3), (5, 2), (6, 0)]
weights = [1, 2, 1, 3, 1]
M = [[2, 1, 1], [0, 3, 2], [F(1, 10), F(1, 20), 1]]


def project(M, point):
    """The image of a point under M, and the denominator d."""
    v = [sum(sympy.Rational(a) * c for a, c in zip(row, (*point, 1))) for row in M]
    return (v[0] / v[2], v[1] / v[2]), v[2]


curve = symnurbs.interpolate(data, degree=3, weights=weights)
P = [exact_point(p) for p in curve.control_points]
mapped = symnurbs.interpolate(
    [project(M, q)[0] for q in data],
    degree=3,
    parametrization=list(curve.parameters),
    knots=list(curve.knots),
    weights=[w * project(M, p)[1] for w, p in zip(weights, P)],
)
[exact_point(p) for p in mapped.control_points] == [project(M, p)[0] for p in P]

# %% [markdown]
# The control points of the interpolant of the mapped data are the mapped control
# points. And the coordinate functions agree identically, span by span:
# $x'(u) = \frac{a_{11}x(u) + a_{12}y(u) + a_{13}}{a_{31}x(u) + a_{32}y(u) + a_{33}}$,
# and the same for $y'(u)$.

# %%
def project_expressions(M, x, y):
    d = M[2][0] * x + M[2][1] * y + M[2][2]
    return ((M[0][0] * x + M[0][1] * y + M[0][2]) / d, (M[1][0] * x + M[1][1] * y + M[1][2]) / d)


M_exact = [[sympy.Rational(a) for a in row] for row in M]
[
    [sympy.cancel(a - b) for a, b in zip(after.expressions(), project_expressions(M_exact, *before.expressions()))]
    for before, after in zip(curve.coordinates(), mapped.coordinates())
]

# %% [markdown]
# A B-spline (unit weights) has no weights to absorb the denominators $d_i$, so the
# interpolant of mapped data is *not* the mapped interpolant. At $u = 1/3$:

# %%
bspline = symnurbs.interpolate(data, degree=3, weights="unit")
bspline_of_mapped = symnurbs.interpolate([project(M, q)[0] for q in data], degree=3, weights="unit")
exact_point(bspline_of_mapped(F(1, 3))), project(M, exact_point(bspline(F(1, 3))))[0]

# %% [markdown]
# An affine map (last row $(0, 0, 1)$, so every $d_i = 1$) keeps the weights, and the
# B-spline is invariant under it, identically:

# %%
A = [[2, 1, 1], [0, 3, 2], [0, 0, 1]]
A_exact = [[sympy.Rational(a) for a in row] for row in A]
bspline_of_affine = symnurbs.interpolate([project(A, q)[0] for q in data], degree=3, weights="unit")
all(
    sympy.cancel(a - b) == 0
    for before, after in zip(bspline.coordinates(), bspline_of_affine.coordinates())
    for a, b in zip(after.expressions(), project_expressions(A_exact, *before.expressions()))
)

# %%
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
for ax, c, points, title in ((left, curve, data, "data and its NURBS interpolant"),
                             (right, mapped, [project(M, q)[0] for q in data], "the mapped data and its interpolant")):
    for _, (x, y) in span_samples(c):
        ax.plot(x, y, color=COLORS["uniform"], linewidth=1.6)
    ax.plot(*zip(*[[float(v) for v in q] for q in points]), ":", color="black", marker="o", markersize=4)
    ax.plot(*zip(*[[float(v) for v in p] for p in c.control_points]), "--", color=COLORS["uniform"], linewidth=0.8, alpha=0.6)
    ax.set_title(title)
    ax.set_aspect("equal")
plt.show()

# %% [markdown]
# ## 4. Data in space
#
# Nothing in chapters 1–3 is planar: the same construction runs coordinate by
# coordinate. Seven points in space, degree 3, centroid weights:

# %%
space = [(0, 0, 0), (2, 1, 0), (3, 3, 1), (2, 5, 2), (0, 6, 4), (-1, 5, 6), (0, 3, 7)]
helix = symnurbs.interpolate(space, degree=3)
helix_chord = symnurbs.interpolate(space, degree=3, parametrization="chord")
display(helix)
all(c == q for h, point in zip(helix.parameters, helix.points) for c, q in zip(helix(h), point))

# %% [markdown]
# The uniform curve, its coordinate functions $x(u)$, $y(u)$, $z(u)$ shown with two
# places, is exact and passes through all seven points exactly. Its control
# points, and those of the chord-length curve (certified decimals), to four places:

# %%
markdown_table(
    ["$i$", "$\\mathbf{Q}_i$", "$\\mathbf{P}_i$ uniform", "$\\mathbf{P}_i$ chord-length"],
    [(i, f"${latex.point(q)}$", *(f"${latex.point(c.control_points[i], digits=4)}$" for c in (helix, helix_chord)))
     for i, q in enumerate(space)],
)

# %%
fig = plt.figure(figsize=(7, 6))
ax = fig.add_subplot(projection="3d")
for c, name in ((helix, "uniform"), (helix_chord, "chord")):
    colour, label = COLORS[name], f"{name} parametrization"
    for s, (_, (x, y, z)) in enumerate(span_samples(c)):
        ax.plot(x, y, z, color=colour, linewidth=1.6, label=label if s == 0 else None)
    ax.plot(*zip(*[[float(v) for v in p] for p in c.control_points]), "--", color=colour, linewidth=0.8, alpha=0.6)
ax.plot(*zip(*[[float(v) for v in q] for q in space]), ":", color="black", marker="o", markersize=4, label="data polygon")
ax.legend(fontsize=8)
ax.set_title("Degree 3 through seven points in space")
plt.show()
