# ---
# jupyter:
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 6 · The classroom loop
#
# For teachers: make a problem sheet whose numbers a student can compute by hand, solve
# it (with some mistakes planted, as students make them), check the worked solution line
# by line, and grade a small class at once. Everything below is what the commands
# `symnurbs exercise`, `symnurbs check-solution` and `symnurbs grade` do
# (see docs/classroom.md).

# %%
# %matplotlib inline
import csv
import io

import matplotlib.pyplot as plt
from IPython.display import Markdown, display

from symnurbs.io.plotting import span_samples

from symnurbs.classroom import check_solution, grade, make_exercise, render_class, render_solution, sheet_markdown

# %% [markdown]
# ## 1. A sheet with hand-friendly numbers
#
# Three variants, one per student, of four integer points each; degree 2, uniform
# parameters and knots, centroid weights. The points are *chosen* so that every
# distance |Q_i T| is a perfect square: the weights $w_i = \sqrt{|Q_iT|}$ are integers,
# and so every answer is a small fraction. The sheet says how large they get.

# %%
exercise = make_exercise(2026, 3, tasks=["parameters", "knots", "weights", "basis", "control-points"])
display(Markdown(sheet_markdown(exercise).split("## Variant")[0]))
display(Markdown("## Variant" + sheet_markdown(exercise).split("## Variant")[1]))

# %% [markdown]
# The three variants' data and curves, as the LaTeX sheet draws them.

# %%
fig, axes = plt.subplots(1, 3, figsize=(12, 4))
for ax, variant in zip(axes, exercise.variants):
    for _, (xs, ys) in span_samples(variant.construction().curve(), 40):
        ax.plot(xs, ys, color="green")
    ax.plot([float(p[0]) for p in variant.points], [float(p[1]) for p in variant.points], "k:o")
    ax.set_title(f"variant {variant.id}")
    ax.set_aspect("equal")
plt.show()

# %% [markdown]
# Chord-length parameters need whole chords: the steps between the points are then
# Pythagorean vectors such as (3, 4) or (5, 12).

# %%
chord = make_exercise(2026, 1, tasks=["parameters"], parametrization="chord", weights="unit").variants[0]
chord.points, chord.answers()

# %% [markdown]
# ## 2. A worked solution, with mistakes
#
# A student's solution of the first variant, written as students write it: Markdown
# with LaTeX. Two lines are wrong on purpose: $h_2$ is given the value of $h_1$, and one
# basis function takes a 0/0 term of the recursion (2) as 1 -- the planted formula is
# one of the checking layer's own `recursion_variants`.

# %%
import sympy

from symnurbs.checking.diagnose import recursion_variants

v = exercise.variants[0]
answers = v.answers()
knots = v.construction().curve().knots
planted = None
for basis in [q for q in v.questions if q.task == "basis"]:
    i, k = (int(x) for x in basis.id[2:basis.id.index("]")].split(","))
    a, b = basis.id.split("@[")[1][:-1].split(",")
    j = max(t for t in range(len(knots) - 1) if str(knots[t]) == a and knots[t] != knots[t + 1])
    zero = [value for text, value in recursion_variants(knots, i, k, j) if "0/0" in text]
    if zero:
        planted = sympy.sstr(sympy.expand(zero[0])).replace("**", "^").replace("*", "")
        break
assert planted is not None, "no basis question of this variant has a 0/0 term"
data = ", ".join(f"$Q_{j} = [{p[0]}; {p[1]}]$" for j, p in enumerate(v.points))
solution = f"""Data: {data}, degree $p = 2$, uniform parameters, uniform knots, centroid weights.

1. $h_1 = {answers['H[1]']}$ and $h_2 = {answers['H[1]']}$
2. $u_3 = {answers['U[3]']}$
3. $w_0 = {answers['w[0]']}$, $w_1 = {answers['w[1]']}$
4. $N_{{{i},{k}}}(u) = {planted}$ on $\\langle {a}, {b})$
5. $P_1 = [{answers['P[1].x']}; {answers['P[1].y']}]$
6. the rest = obvious
"""
display(Markdown(solution))

# %% [markdown]
# Checked: every claim with its verdict, the correct value and the diagnosis of the
# wrong ones; the line that holds `=` but names no quantity is listed, not dropped.

# %%
report = check_solution(solution)
print(render_solution(report, "text"))
assert any("0/0" in d for c in report.claims for d in c.diagnosis)

# %% [markdown]
# ## 3. A small class
#
# Six students, two per variant, their final answers in a CSV as a spreadsheet exports
# it. Three of them took $h_1$ for $h_2$; one cell is not a number.

# %%
ids = ["H[1]", "H[2]", "U[3]", "w[0]", "P[1].x"]
rows = [["student", "variant", *ids]]
for s in range(6):
    variant = exercise.variants[s % 3]
    given = dict(variant.answers())
    if s < 3:
        given["H[2]"] = given["H[1]"]
    if s == 5:
        given["P[1].x"] = "about -2"
    rows.append([f"student {s + 1}", variant.id, *[given[q] for q in ids]])
buffer = io.StringIO()
csv.writer(buffer).writerows(rows)
result = grade(exercise, buffer.getvalue().encode())
display(Markdown(render_class(result, "markdown")))

# %%
assert result.question_stats()[1]["shared_mistakes"] == ["3 of 6 took the neighbouring index in h_2"]
