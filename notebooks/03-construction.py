# ---
# jupyter:
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 3 · The construction of chapter 3, step by step
#
# Chapter 3 of the thesis, *Konstrukce prosté interpolační NURBS křivky* (construction
# of a simple interpolating NURBS curve): nine data points, degree 3, a uniform knot
# vector, centroid weights, and the three parametrizations of chapter 2. Every value
# the thesis prints is shown beside the value `symnurbs` computes.
#
# **How values are compared.** The printed numbers come from the transcription of the
# thesis shipped with the library (`symnurbs/data/thesis_printed.json`, misprints
# included). A printed decimal is compared with the computed value *correctly rounded
# to the same number of places* (`Real.decimal_places`, every digit proven):
#
# - ⚠ — the printed value is not the correct rounding of the true value;
# - ◐ — it is the correct rounding to the places printed, but not to the precision
#   of its table (three places in the matrices, two elsewhere): a $0$ printed where
#   three places give $0{,}001$, or $1{,}5$ where two places give $1{,}49$. The thesis
#   drops trailing zeros ($1{,}3$ for $1{,}30$), so a shorter value alone is no error;
# - no mark — the printed value is the correct rounding at the table's precision.
#
# The computed column shows the value at the table's precision. Printed fractions are
# compared exactly. The *note* column repeats what the transcription
# records about a value (suspected misprints, typesetting glitches).
#
# *Coming later:* the errata report of `symnurbs.verify` will classify each
# difference (misprint, rounding of a rounded intermediate, …) and compare the printed
# formulas term by term; it will replace the ⚠ flags and the note column below. The
# LaTeX display of `symnurbs.latex` will replace the hand-made formula strings.

# %%
import json
from fractions import Fraction
from importlib import resources

import matplotlib.pyplot as plt
import numpy as np
import sympy
from IPython.display import Markdown, Math, display

import symnurbs
from symnurbs import Real, thesis

sympy.init_printing(use_latex="mathjax")  # formulas render as LaTeX in the notebook

printed = {
    item["id"]: item
    for item in json.loads(resources.files("symnurbs").joinpath("data/thesis_printed.json").read_text())["items"]
}

# %% jupyter={"source_hidden": true}
# Display helpers (Markdown tables, points of the curves for matplotlib): they
# compute nothing about NURBS; every number comes from symnurbs.
def compare(value, item_id, places):
    """(printed, computed, status) for one printed number from a table of `places`
    decimals; status is "agrees", "fewer places" or "differs" (see above)."""
    text = printed[item_id]["printed"]
    if "/" in text:  # printed as a fraction: compare exactly
        return text, str(value.exact), "agrees" if value == Fraction(text) else "differs"
    own = len(text.partition(".")[2])
    computed = value.decimal_places(max(places, own))
    if Fraction(computed) == Fraction(text):
        return text, computed, "agrees"
    if Fraction(value.decimal_places(own)) == Fraction(text):
        return text, computed, "fewer places"
    return text, computed, "differs"


def row(value, item_id, places):
    """printed, computed and flag as three table cells."""
    text, computed, status = compare(value, item_id, places)
    return text, computed, flag(status)


def flag(status):
    return {"agrees": "", "fewer places": "◐", "differs": "⚠"}[status]


def simplest(expr):
    """The shorter of the expanded and the factored form of a polynomial (display only)."""
    return min(sympy.expand(expr), sympy.factor(expr), key=sympy.count_ops)


def merged(pieces):
    """(a, b, piece) triples with equal neighbours merged, as the thesis prints them."""
    out = []
    for a, b, piece in pieces:
        if out and out[-1][2] == piece:
            out[-1] = (out[-1][0], b, piece)
        else:
            out.append((a, b, piece))
    return out


def note(item_id):
    return printed[item_id].get("note", "")


def table(header, rows):
    """A Markdown table (display only)."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return Markdown("\n".join(lines + ["| " + " | ".join(map(str, row)) + " |" for row in rows]))


def polynomial(coefficients, places=2):
    """c_k u^k + ... + c_0 as the thesis prints it, each coefficient correctly
    rounded to `places` decimals (display only)."""
    powers = {0: "", 1: "*u"}
    terms = [
        c.decimal_places(places) + powers.get(k, f"*u^{k}")
        for k, c in reversed(list(enumerate(coefficients)))
        if not c.is_zero()
    ]
    return " + ".join(terms).replace("+ -", "- ") or "0"


def sample(curve, count=60):
    """Points of C(u) for drawing, one array per knot span: the library's exact
    coefficients of the coordinate functions, evaluated in floating point."""
    pieces = []
    for piece in curve.coordinates():
        u = np.linspace(float(piece.span[0]), float(piece.span[1]), count)
        den = np.polynomial.polynomial.polyval(u, [float(c) for c in piece.denominator])
        pieces.append([np.polynomial.polynomial.polyval(u, [float(c) for c in num]) / den for num in piece.numerators])
    return pieces


def span(a, b):
    return f"⟨{a}, {b})"


# %% [markdown]
# ## The data
#
# $\mathbf{Q}_0 = [1; 2]$, $\mathbf{Q}_1 = [3; 2]$, $\mathbf{Q}_2 = [5; 3{,}5]$, …,
# $\mathbf{Q}_8 = [12; 2]$ (the thesis writes decimal commas and separates the
# coordinates by semicolons). The library holds them exactly:

# %%
table(
    ["$i$", "printed $\\mathbf{Q}_i$", "`thesis.POINTS`", ""],
    [
        (
            i,
            f"[{printed[f'data.Q[{i}].x']['printed']}; {printed[f'data.Q[{i}].y']['printed']}]",
            f"[{q[0]}; {q[1]}]",
            "".join(flag(compare(Real.rational(c), f"data.Q[{i}].{a}", 0)[2]) for a, c in zip("xy", q)),
        )
        for i, q in enumerate(thesis.POINTS)
    ],
)

# %% [markdown]
# The three curves of the chapter: uniform knots, centroid weights, and the uniform
# (*uniformní*), chord-length (*tětivový*) and centripetal (*dostředivý*)
# parametrizations.

# %%
curves = thesis.curves()
curves

# %% [markdown]
# ## 3.1 Parameter vectors (*vektory parametrizace*) — equations (15)–(17)
#
# The thesis prints $H_u$ to three places and $H_t$, $H_d$ to two.

# %%
places = {"uniform": 3, "chord": 2, "centripetal": 2}
symbols = {"uniform": "$H_u$", "chord": "$H_t$", "centripetal": "$H_d$"}
table(
    ["$i$"] + [f"{symbols[name]} {column}" for name in curves for column in ("printed", "computed", "")],
    [
        [i] + [cell for name, c in curves.items() for cell in row(Real.from_expr(c.parameters[i]), f"H[{name}][{i}]", places[name])]
        for i in range(len(thesis.POINTS))
    ],
)

# %% [markdown]
# The chord-length and centripetal values are sums of square and fourth roots; the
# library keeps them exactly. For instance the chord-length $h_1$:

# %%
curves["chord"].parameters[1]

# %% [markdown]
# ## 3.2 The knot vector (*uzlový vektor*) — equation (18)

# %%
U = curves["uniform"].knots
table(
    ["$i$", "printed $u_i$", "computed", "", "note"],
    [(i, *row(Real.from_expr(u), f"U[{i}]", 0), note(f"U[{i}]")) for i, u in enumerate(U)],
)

# %% [markdown]
# ## 3.3 Basis functions (*bázové funkce*) — Figures 2–5
#
# The B-spline basis functions $N_{i,k}$, $k = 0, 1, 2, 3$, by the recursion (1)–(2),
# as exact piecewise polynomials. The thesis prints each function piece by piece on
# the knot spans; consecutive zero pieces are merged into one, as the thesis does.

# %%
N = symnurbs.basis_functions(U, 3, lower=True)

# %% jupyter={"source_hidden": true}
def computed_pieces(f):
    """The library's pieces of one basis function, equal neighbours merged."""
    pieces = merged((a, b, simplest(f.polynomial(s))) for s, (a, b) in enumerate(f.spans))
    return "<br>".join(f"${sympy.latex(e)}$ on {span(a, b)}" for a, b, e in pieces)


def printed_pieces(name):
    """The printed pieces of one function, e.g. name = "N[4,2]", and their notes."""
    pieces, notes = [], []
    for item_id, item in printed.items():
        if item_id.startswith(name + "@"):
            a, b = item_id.split("@")[1].strip("[]").split(",")
            pieces.append(f"`{item['printed']}` on {span(a, b)}")
            notes.append(item.get("note", ""))
    return "<br>".join(pieces), "<br>".join(dict.fromkeys(n for n in notes if n))


def plot_basis(functions, title):
    fig, ax = plt.subplots(figsize=(8, 3))
    colours = plt.cm.tab10.colors
    for f in functions:
        nonzero = [((a, b), cs) for (a, b), cs in f.pieces if any(c != 0 for c in cs)]
        for s, ((a, b), coefficients) in enumerate(nonzero):  # zero pieces would hide the axis
            u = np.linspace(float(a), float(b), 40)
            ax.plot(u, np.polynomial.polynomial.polyval(u, [float(c) for c in coefficients]),
                    color=colours[f.index % 10], label=f"$N_{{{f.index},{f.degree}}}$" if s == 0 else None)
    for u in sorted(set(U)):
        ax.axvline(float(u), color="0.85", linewidth=0.8, zorder=0)
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("$u$")
    ax.legend(ncol=6, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.25))
    ax.set_title(title)
    plt.show()


def basis_table(k):
    return table(
        ["function", "printed", "computed", "note"],
        [(f"$N_{{{f.index},{k}}}$", *printed_pieces(f"N[{f.index},{k}]")[:1], computed_pieces(f),
          printed_pieces(f"N[{f.index},{k}]")[1]) for f in N[k]],
    )


# %% [markdown]
# ### Degree 0 — Figure 2
#
# $N_{i,0}$ is 1 on its knot span and 0 elsewhere; on the zero-length spans
# $\langle 0, 0)$ and $\langle 1, 1)$ it is 0. The figures draw only the nonzero
# pieces, so the functions that vanish everywhere ($N_{0,0}$, $N_{1,0}$, $N_{2,0}$,
# $N_{9,0}$, … on this clamped knot vector) do not appear.

# %%
plot_basis(N[0], "Figure 2: basis functions of degree 0")
basis_table(0)

# %% [markdown]
# ### Degree 1 — Figure 3

# %%
plot_basis(N[1], "Figure 3: basis functions of degree 1")
basis_table(1)

# %% [markdown]
# ### Degree 2 — Figure 4

# %%
plot_basis(N[2], "Figure 4: basis functions of degree 2")
basis_table(2)

# %% [markdown]
# ### Degree 3 — Figure 5

# %%
plot_basis(N[3], "Figure 5: basis functions of degree 3")
basis_table(3)

# %% [markdown]
# ## 3.4 Centroid weights (*těžišťové váhy*) and rational basis functions
#
# The centroid of the data, equation (13): the thesis prints $\mathbf{T} \doteq
# [7{,}28; 3{,}33]$.

# %%
T = curves["uniform"].centroid
table(
    ["", "printed", "computed", "", "exact"],
    [(a, *row(Real.from_expr(t), f"T.{a}", 2), f"${sympy.latex(t)}$") for a, t in zip("xy", T)],
)

# %% [markdown]
# The weights, equation (14), $w_i = \sqrt{|\mathbf{Q}_i\mathbf{T}|}$. The last column
# evaluates the thesis's own intermediate formula, with the *rounded* centroid
# $[7{,}28; 3{,}33]$ and the correct $\mathbf{Q}_i$.

# %%
T_printed = (sympy.Rational(728, 100), sympy.Rational(333, 100))
weights = curves["uniform"].weights
table(
    ["$i$", "printed $w_i$", "computed", "", "exact", "from the rounded $\\mathbf{T}$", "note"],
    [
        (
            i,
            *row(Real.from_expr(w), f"w[{i}]", 2),
            f"${sympy.latex(w)}$",
            Real.from_expr(((T_printed[0] - q[0]) ** 2 + (T_printed[1] - q[1]) ** 2) ** sympy.Rational(1, 4)).decimal_places(2),
            note(f"w[{i}]") or note(f"w[{i}].formula"),
        )
        for i, (w, q) in enumerate(zip(weights, curves["uniform"].points))
    ],
)

# %% [markdown]
# The printed $w_8 \doteq 2{,}21$ is the weight of the rounded centroid; the exact
# centroid gives $2{,}22$.
#
# The rational basis functions (3) of degree 3, $R_{i,3} = w_i N_{i,3} / \sum_j w_j
# N_{j,3}$. The thesis prints them with two-place coefficients; the computed column
# rounds the library's exact coefficients the same way.

# %%
R = curves["uniform"].rational_basis()

# %% jupyter={"source_hidden": true}
def rational_pieces(i):
    """Computed R_{i,3}: w_i * N_{i,3} over the common denominator, per span."""
    w = Real.from_expr(R[i].weight).decimal_places(2)
    shown = []
    for s, ((a, b), _, den) in enumerate(R[i].pieces):
        n_piece = simplest(N[3][i].polynomial(s))
        text = "0" if n_piece == 0 else f"{w}*({n_piece})/({polynomial([Real.from_expr(c) for c in den])})"
        shown.append((a, b, text.replace("**", "^")))
    return "<br>".join(f"`{text}` on {span(a, b)}" for a, b, text in merged(shown))


# %%
table(
    ["function", "printed", "computed", "note"],
    [(f"$R_{{{i},3}}$", printed_pieces(f"R[{i},3]")[0], rational_pieces(i), printed_pieces(f"R[{i},3]")[1]) for i in range(9)],
)

# %% [markdown]
# ### Figure 6 — rational basis functions of degree 3

# %%
fig, ax = plt.subplots(figsize=(8, 3))
for f in R:
    for s, ((a, b), num, den) in enumerate(f.pieces):
        u = np.linspace(float(a), float(b), 40)
        values = np.polynomial.polynomial.polyval(u, [float(c) for c in num]) / np.polynomial.polynomial.polyval(u, [float(c) for c in den])
        ax.plot(u, values, color=plt.cm.tab10.colors[f.index % 10], label=f"$R_{{{f.index},3}}$" if s == 0 else None)
ax.set_xlabel("$u$")
ax.legend(ncol=9, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.25))
ax.set_title("Figure 6: rational basis functions of degree 3")
plt.show()

# %% [markdown]
# ## 3.5 The control points (*řídicí body*) — the three systems (5)
#
# The matrix of the system (5) has the entries $R_{j,3}(h_i)$. For each
# parametrization: the computed matrix to three places; where the printed entry
# differs, the cell shows **computed**, the mark and the printed value.

# %% jupyter={"source_hidden": true}
def matrix_table(name):
    rows = []
    for i, entries in enumerate(curves[name].rational_matrix):
        cells = []
        for j, value in enumerate(entries):
            shown, computed, status = compare(value, f"matrix[{name}][{i}][{j}]", 3)
            if value.fraction in (0, 1):  # exact zeros and ones, outside the band or at the ends
                computed = str(value.fraction)
            cells.append(computed if status == "agrees" else f"**{computed}** {flag(status)} {shown}")
        rows.append([f"$h_{i}$"] + cells)
    return table([""] + [f"$R_{{{j},3}}$" for j in range(9)], rows)


def matrix_notes(name):
    found = {note(f"matrix[{name}][{i}][{j}]") for i in range(9) for j in range(9)} - {""}
    return Markdown("\n".join(f"- {n}" for n in sorted(found)) or "(no notes)")


# %% [markdown]
# ### Uniform parametrization $H_u$

# %%
display(matrix_table("uniform"), matrix_notes("uniform"))

# %% [markdown]
# ### Chord-length parametrization $H_t$

# %%
display(matrix_table("chord"), matrix_notes("chord"))

# %% [markdown]
# ### Centripetal parametrization $H_d$

# %%
display(matrix_table("centripetal"), matrix_notes("centripetal"))

# %% [markdown]
# The rows of these matrices sum to 1 (the $R_{j,3}$ are a partition of unity), so a
# printed row that sums to 1.141 contains a misprint. Solving the systems gives the
# control points.
#
# ### Table 1 — the computed control points (*vypočtené řídicí body*)

# %% jupyter={"source_hidden": true}
def point_cell(name, i):
    cells = []
    for a, c in zip("xy", curves[name].control_points[i]):
        shown, computed, status = compare(c, f"P[{name}][{i}].{a}", 2)
        cells.append(computed if status == "agrees" else f"**{computed}** {flag(status)} {shown}")
    return "[" + "; ".join(cells) + "]"


# %%
table(
    ["", "uniform", "chord", "centripetal", "note"],
    [
        (f"$\\mathbf{{P}}_{i}$", *(point_cell(name, i) for name in curves),
         " ".join(note(f"P[{name}][{i}].{a}") for name in curves for a in "xy").strip())
        for i in range(9)
    ],
)

# %% [markdown]
# $\mathbf{P}_0 = \mathbf{Q}_0$ and $\mathbf{P}_8 = \mathbf{Q}_8$ exactly: the curves
# are clamped. With uniform parameters the control points are exact (combinations of
# the fourth-root weights), with the other two they are certified decimals:

# %%
{name: (c.is_exact, [x.decimal(10) for x in c.control_points[1]]) for name, c in curves.items()}

# %% [markdown]
# ## 3.6 The curve in closed form — equations (20)–(21) and Figure 7
#
# On each knot span the coordinate functions are quotients of cubics,
# $x(u) = \sum_i N_{i,3}(u)\, w_i x(\mathbf{P}_i) / \sum_i N_{i,3}(u)\, w_i$, and the same
# for $y(u)$. For the uniform parametrization the thesis prints them with two-place
# coefficients:

# %%
pieces = curves["uniform"].coordinates()
for axis, d in (("x", 0), ("y", 1)):
    display(table(
        ["span", f"printed ${axis}(u)$", "computed", "note"],
        [
            (span(*piece.span), f"`{printed[f'{axis}(u)@[{piece.span[0]},{piece.span[1]}]']['printed']}`",
             f"`({polynomial(piece.numerators[d])})/({polynomial(piece.denominator)})`",
             note(f"{axis}(u)@[{piece.span[0]},{piece.span[1]}]"))
            for piece in pieces
        ],
    ))

# %% [markdown]
# Exactly, the coefficients are combinations of the fourth-root weights. The
# denominator on the first span, $\sum_{i=0}^{3} N_{i,3}(u)\, w_i$:

# %%
u = sympy.Symbol("u")
sympy.Add(*[c.exact * u**k for k, c in enumerate(pieces[0].denominator)])

# %% [markdown]
# The curve interpolates: $\mathbf{C}(h_i) = \mathbf{Q}_i$ exactly for all nine data
# points.

# %%
uniform = curves["uniform"]
all(c == q for h, point in zip(uniform.parameters, uniform.points) for c, q in zip(uniform(h), point))

# %% [markdown]
# ### Figure 7
#
# The three curves of the chapter, as in the thesis: uniform parametrization green,
# chord-length blue, centripetal red; the data polygon dotted and each control polygon
# dashed in its curve's colour.

# %%
colours = {"uniform": "green", "chord": "blue", "centripetal": "red"}
fig, ax = plt.subplots(figsize=(9, 5))
for name, c in curves.items():
    for s, (x, y) in enumerate(sample(c)):
        ax.plot(x, y, color=colours[name], linewidth=1.6, label=f"{name} parametrization" if s == 0 else None)
    px, py = zip(*[[float(v) for v in P] for P in c.control_points])
    ax.plot(px, py, "--", color=colours[name], linewidth=0.8, alpha=0.6)
qx, qy = zip(*[[float(v) for v in q] for q in thesis.POINTS])
ax.plot(qx, qy, ":", color="black", marker="o", markersize=4, label="data polygon")
ax.set_aspect("equal")
ax.legend(fontsize=8)
ax.set_title("Figure 7: degree 3, uniform knots; parametrizations uniform, chord-length, centripetal")
plt.show()
