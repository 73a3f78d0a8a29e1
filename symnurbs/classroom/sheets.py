r"""Problem sheets and solution keys (LaTeX and Markdown).

The sheet states each variant's data, the methods of chapter 2 and the bound on the
answers, draws the data and the curve (LaTeX: base ``picture`` mode, the curve as
``\qbezier`` chords of float samples -- a drawing, never a value), and asks each
quantity in the thesis's notation (h_i, u_i, T, w_i, N_{i,p}(u) on a span,
R_{i,p}(h_r), P_i, x(u), y(u)).  The key gives every exact answer and, for each,
the derivation of :func:`symnurbs.checking.explain.explain` (LaTeX fitted to the
page by :mod:`symnurbs.io.latex.derivations`).
"""

from __future__ import annotations

import math
import re

from ..checking.explain import explain
from ..io.latex.derivations import derivation_latex
from ..io.plotting import span_samples
from ..kernel.real import fraction_text
from .exercise import Exercise, Question, Variant

__all__ = ["sheet_markdown", "sheet_latex", "prompt", "prompt_latex", "figure_latex", "bound_sentence"]

_METHOD = {"uniform": "uniform", "chord": "chord-length (Def. 11)", "centripetal": "centripetal (Def. 12)",
           "average": "averaging (Def. 8)", "centroid": "centroid", "unit": "unit"}


def bound_sentence(exercise: Exercise) -> str:
    return (f"Every answer is an integer or a fraction whose numerator and denominator have at most "
            f"{exercise.digits} digits (in this set: at most {exercise.largest}).")


def _span_words(qid: str) -> tuple[str, str]:
    m = re.search(r"@\[([^,]+),([^\]]+)\]", qid)
    return (m[1], m[2]) if m else ("", "")


def prompt(q: Question, v: Variant) -> str:
    """The question in plain text (Markdown)."""
    a, b = _span_words(q.id)
    m = re.match(r"^(H|U|w)\[(\d+)\]$", q.id)
    if m:
        return {"H": "the parameter", "U": "the knot", "w": "the weight"}[m[1]] + f" {m[1].lower() if m[1] != 'w' else 'w'}_{m[2]}"
    if q.id.startswith("T."):
        return f"the {q.id[2]}-coordinate of the centroid T"
    m = re.match(r"^N\[(\d+),(\d+)\]@", q.id)
    if m:
        return f"N_{{{m[1]},{m[2]}}}(u) on ⟨{a}, {b}{_close(b)}"
    m = re.match(r"^matrix\[(\d+)\]\[(\d+)\]$", q.id)
    if m:
        return f"R_{{{m[2]},{v.degree}}}(h_{m[1]}), the entry in row {m[1]}, column {m[2]} of the matrix of (5)"
    m = re.match(r"^P\[(\d+)\]\.([xy])$", q.id)
    if m:
        return f"the {m[2]}-coordinate of the control point P_{m[1]}"
    m = re.match(r"^([xy])\(u\)@", q.id)
    if m:
        return f"{m[1]}(u) on ⟨{a}, {b}{_close(b)} as N(u)/D(u), D(u) = Σ N_{{i,{v.degree}}}(u) w_i"
    m = re.match(r"^N\[(\d+),(\d+)\]$", q.id)
    if m:
        return f"is N_{{{m[1]},{m[2]}}}(u) = {q.claim}? Verify, or write the correct function"
    return q.id


def prompt_latex(q: Question, v: Variant) -> str:
    a, b = _span_words(q.id)
    span = rf"\langle {_frac(a)}, {_frac(b)}" + (r"\rangle" if b == "1" else ")") if a else ""
    m = re.match(r"^(H|U|w)\[(\d+)\]$", q.id)
    if m:
        return {"H": "the parameter", "U": "the knot", "w": "the weight"}[m[1]] + \
            f" ${ {'H': 'h', 'U': 'u', 'w': 'w'}[m[1]] }_{{{m[2]}}}$"
    if q.id.startswith("T."):
        return f"the ${q.id[2]}$-coordinate of the centroid $T$"
    m = re.match(r"^N\[(\d+),(\d+)\]@", q.id)
    if m:
        return rf"$N_{{{m[1]},{m[2]}}}(u)$ on ${span}$"
    m = re.match(r"^matrix\[(\d+)\]\[(\d+)\]$", q.id)
    if m:
        return rf"$R_{{{m[2]},{v.degree}}}(h_{{{m[1]}}})$ (row {m[1]}, column {m[2]} of the matrix of (5))"
    m = re.match(r"^P\[(\d+)\]\.([xy])$", q.id)
    if m:
        return rf"the ${m[2]}$-coordinate of the control point $P_{{{m[1]}}}$"
    m = re.match(r"^([xy])\(u\)@", q.id)
    if m:
        return rf"${m[1]}(u)$ on ${span}$ in the form of (20)--(21)"
    m = re.match(r"^N\[(\d+),(\d+)\]$", q.id)
    if m:
        claim = _answer_latex(q.claim)
        return rf"verify or correct: $N_{{{m[1]},{m[2]}}}(u) = {claim}$"
    return q.id.replace("_", r"\_")


def _close(b: str) -> str:
    """The last span, ending at 1, is closed (⟩); every other is half-open."""
    return "⟩" if b == "1" else ")"


def _frac(text: str) -> str:
    m = re.match(r"^(-?)(\d+)/(\d+)$", text.strip())
    return rf"{m[1]}\tfrac{{{m[2]}}}{{{m[3]}}}" if m else text


def _points_text(v: Variant) -> str:
    return ", ".join(f"Q_{i} = [{'; '.join(fraction_text(c) for c in p)}]" for i, p in enumerate(v.points))


def _methods(v: Variant) -> str:
    weights = "centroid weights w_i = |Q_i T|^(1/2) (Def. 13)" if v.weights == "centroid" else "unit weights"
    return (f"degree p = {v.degree}, {_METHOD[v.parametrization]} parameters, {_METHOD[v.knots]} knots, "
            f"{weights}")


def sheet_markdown(exercise: Exercise, key: bool = False) -> str:
    title = "Solution key" if key else "Problem sheet"
    out = [f"# {title}: interpolating NURBS curves (seed {exercise.seed})", "", bound_sentence(exercise), ""]
    for v in exercise.variants:
        out += [f"## Variant {v.id}", "", f"Data points: {_points_text(v)}.", "", f"Construction: {_methods(v)}.",
                "", "Compute:", ""]
        j = 0
        for q in _items(v):
            j += 1
            if isinstance(q, tuple):
                out.append(f"{j}. the matrix of (5), entries R_{{c,{v.degree}}}(h_r) (row r, column c):")
                out += ["", _matrix_markdown(v, key), ""]
                continue
            line = f"{j}. {prompt(q, v)}"
            if key:
                line += f" — **{q.answer}** (`{q.id}`)"
            out.append(line)
        if key:
            out += ["", "### Derivations", ""]
            for q in v.questions:
                if q.task == "matrix":
                    continue
                out += [explain(_explained_id(q), v.construction()).markdown(), ""]
        out.append("")
    return "\n".join(out)


def _items(v: Variant) -> list:
    """The questions in order, the whole matrix of (5) as one item (a tuple) where
    every entry is asked; a single value R_{i,p}(h_r) stays a question of its own."""
    matrix = [q for q in v.questions if q.task == "matrix"]
    out, placed = [], False
    for q in v.questions:
        if q.task == "matrix":
            if not placed:
                out.append(tuple(matrix))
                placed = True
            continue
        out.append(q)
    return out


def _entries(v: Variant) -> list[list[str]]:
    n = len(v.points)
    answers = v.answers()
    return [[answers.get(f"matrix[{r}][{c}]", "") for c in range(n)] for r in range(n)]


def _matrix_markdown(v: Variant, key: bool) -> str:
    rows = _entries(v)
    head = "| r \\ c | " + " | ".join(str(c) for c in range(len(rows))) + " |"
    lines = [head, "|---" * (len(rows) + 1) + "|"]
    for r, row in enumerate(rows):
        lines.append(f"| {r} | " + " | ".join(x if key else " " for x in row) + " |")
    return "\n".join(lines)


def _matrix_latex(v: Variant, key: bool) -> str:
    rows = _entries(v)
    body = r" \\ ".join(" & ".join(_answer_latex(x) if key else r"\phantom{00}\cdot\phantom{00}" for x in row)
                          for row in rows)
    return rf"\begin{{pmatrix}} {body} \end{{pmatrix}}"


def _explained_id(q: Question) -> str:
    """The id explain derives for a question (a whole function: its first span)."""
    return q.id if "@" in q.id or not re.match(r"^N\[", q.id) else f"{q.id}@0"


def figure_latex(v: Variant, size: float = 60.0) -> str:
    """The data points, their polygon (dotted) and the curve, in base LaTeX's
    ``picture`` mode (unit 1 mm); floats only place the drawing."""
    curve = v.construction().curve()
    samples = [pt for _, columns in span_samples(curve, 24) for pt in zip(*columns)]
    data = [(float(p[0]), float(p[1])) for p in v.points]
    xs = [p[0] for p in samples + data]
    ys = [p[1] for p in samples + data]
    x0, y0 = min(xs), min(ys)
    scale = size / max(max(xs) - x0, max(ys) - y0, 1e-9)

    def at(p):
        return f"({(p[0] - x0) * scale:.2f},{(p[1] - y0) * scale:.2f})"

    width, height = (max(xs) - x0) * scale, (max(ys) - y0) * scale
    out = [r"\begin{center}\setlength{\unitlength}{1mm}",
           rf"\begin{{picture}}({width + 12:.1f},{height + 8:.1f})(-6,-4)", r"\linethickness{0.6pt}"]
    last = samples[0]
    for b in samples[1:]:
        length = math.hypot(b[0] - last[0], b[1] - last[1]) * scale
        if length < 0.6 and b is not samples[-1]:
            continue  # chords of under 0.6 mm are merged into the next one
        if length > 0:
            mid = ((last[0] + b[0]) / 2, (last[1] + b[1]) / 2)
            # the explicit dot count keeps \qbezier from computing it (a short chord overflows TeX)
            out.append(rf"\qbezier[{max(2, int(length * 6))}]{at(last)}{at(mid)}{at(b)}")
        last = b
    for a, b in zip(data, data[1:]):
        for t in range(1, 20):
            f = t / 20
            out.append(rf"\put{at((a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])))}{{\circle*{{0.3}}}}")
    for i, p in enumerate(data):
        out.append(rf"\put{at(p)}{{\circle*{{1.4}}}}\put{at((p[0], p[1]))}{{\makebox(0,0)[lb]{{\ \small$Q_{{{i}}}$}}}}")
    out += [r"\end{picture}\end{center}"]
    return "\n".join(out)


def sheet_latex(exercise: Exercise, key: bool = False) -> str:
    title = "Solution key" if key else "Problem sheet"
    out = [r"\documentclass[11pt]{article}", r"\usepackage[margin=2cm]{geometry}", r"\usepackage{amsmath,amssymb}",
           r"\setlength{\parindent}{0pt}", r"\begin{document}",
           rf"\section*{{{title}: interpolating NURBS curves (seed {exercise.seed})}}", bound_sentence(exercise)]
    for v in exercise.variants:
        points = ",\\ ".join(rf"Q_{{{i}}} = [{'; '.join(_frac(fraction_text(c)) for c in p)}]"
                             for i, p in enumerate(v.points))
        weights = r"centroid weights $w_i = \sqrt{|Q_iT|}$ (Def.~13)" if v.weights == "centroid" else "unit weights"
        out += [rf"\subsection*{{Variant {v.id}}}", rf"Data points: ${points}$.\par",
                rf"Degree $p = {v.degree}$, {_METHOD[v.parametrization]} parameters, {_METHOD[v.knots]} knots, "
                rf"{weights}.", figure_latex(v), r"Compute:", r"\begin{enumerate}"]
        for q in _items(v):
            if isinstance(q, tuple):
                out.append(rf"\item the matrix of (5), $R_{{c,{v.degree}}}(h_r)$ in row $r$, column $c$: "
                           rf"\[ {_matrix_latex(v, key)} \]")
                continue
            item = rf"\item {prompt_latex(q, v)}"
            if key:
                item += rf" \hfill $= {_answer_latex(q.answer)}$" if not q.is_function else \
                    rf"\\ $= {_answer_latex(q.answer)}$"
            out.append(item)
        out.append(r"\end{enumerate}")
        if key:
            out.append(r"\subsubsection*{Derivations}")
            for q in v.questions:
                if q.task != "matrix":
                    out.append(derivation_latex(explain(_explained_id(q), v.construction())))
        out.append(r"\clearpage" if key else r"\bigskip")
    out.append(r"\end{document}")
    return "\n".join(out)


def _answer_latex(answer: str) -> str:
    t = answer.replace("⟨", r"\langle ").replace("⟩", r"\rangle ").replace(";", r";\ ")
    t = re.sub(r"\((-?\d+)/(\d+)\)", r"\\tfrac{\1}{\2}", t)
    t = re.sub(r"(?<![\w^])(\d+)/(\d+)", r"\\tfrac{\1}{\2}", t)
    t = re.sub(r"\^(\d+)", r"^{\1}", t)
    t = t.replace(" on ", r"\text{ on }")
    m = re.match(r"^\((.*)\) / \((.*)\)$", t)
    if m:
        t = rf"\dfrac{{{m[1]}}}{{{m[2]}}}"
    return t
