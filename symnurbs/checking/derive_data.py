"""Derivations of the data-side quantities: Q_i, H (Def. 10–12), U (Def. 7–9),
T (eq. (13)) and the weights w_i (Def. 13), for :func:`symnurbs.checking.explain.explain`."""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import sympy

from ..construction.knots import centroids
from ..construction.points import as_points
from ..construction.weights import centroid as centroid_of
from ..kernel.notation import ratio, simplified, sum_text
from ..kernel.real import to_sympy
from .steps import Step, show, show_latex
from .quantities import _AXES, _FORMS, _NAME, Construction

__all__ = ["groups", "point", "parameter", "curve_parameters", "knot", "centroid", "weight", "parameters_of", "points_of",
           "centroid_point", "weight_values", "MAX_LISTED"]

#: Longest list shown element by element (longer ones show their ends).
MAX_LISTED = 12


def groups(qid: str) -> tuple[str, str | None, dict]:
    """(name, [param] or None, the id's fields) of a valid id."""
    match = _NAME.match(qid.replace(" ", ""))
    name = match["name"]
    key = "Q" if name == "data.Q" else "x(u)" if name.endswith("(u)") else name
    form = _FORMS[key].match(match["rest"])
    g = {k: v for k, v in form.groupdict().items() if v is not None}
    g["name"] = name
    return key, match["param"], g


def points_of(construction: Construction) -> tuple[tuple[sympy.Rational, ...], ...]:
    return tuple(tuple(to_sympy(Fraction(c)) for c in q) for q in as_points(construction.points))


def _vec(values) -> str:
    return "(" + ", ".join(sympy.sstr(v) for v in values) + ")"


def _listed(items, limit: int = MAX_LISTED):
    """Items of a long list: all up to ``limit``, else the first and last few."""
    items = list(items)
    if len(items) <= limit:
        return items, 0
    half = limit // 2
    return items[:half] + items[-half:], len(items) - 2 * half


def _exact_latex(x) -> str:
    text = show_latex(x)
    return text.split(r" \approx")[0] if not text.startswith(r"\approx") else text


def _distance2(a, b):
    return sum(((x - y) ** 2 for x, y in zip(a, b)), sympy.S.Zero)


def _sq_text(a, b) -> str:
    return " + ".join(f"({sympy.sstr(x)} - {sympy.sstr(y)})^2" for x, y in zip(a, b))


def _sq_latex(a, b) -> str:
    return " + ".join(rf"\left({sympy.latex(x)} - {sympy.latex(y)}\right)^2" for x, y in zip(a, b))


# -- Q ---------------------------------------------------------------------------------


def point(qid, construction):
    _, _, g = groups(qid)
    i, d = int(g["i"]), _AXES.index(g["c"])
    q = points_of(construction)[i]
    value = q[d]
    return [
        Step(f"Q_{i} = [{', '.join(sympy.sstr(c) for c in q)}] (the data)", rf"Q_{{{i}}} = \left[{', '.join(sympy.latex(c) for c in q)}\right]", q),
        Step(f"Q_{i}.{g['c']} = {show(value)}", rf"Q_{{{i}}}.{g['c']} = {sympy.latex(value)}", value),
    ], value


# -- H (Def. 10–12) --------------------------------------------------------------------


def parameters_of(construction: Construction, name: str, steps: list | None = None):
    """The exact parameter vector of the parametrization ``name``; appends its
    derivation to ``steps``."""
    qs = points_of(construction)
    n = len(qs) - 1
    steps = [] if steps is None else steps
    given = dict(construction.parameter_values)
    if name in given:
        hs = tuple(to_sympy(h) for h in given[name])
        steps.append(Step(f"H ({name}) is given: H = {_vec(hs)}", rf"H = {show_latex(hs)}", hs))
        return hs
    if name == "uniform":
        hs = tuple(sympy.Rational(i, n) for i in range(n + 1))
        steps.append(Step(f"uniform parametrization (Def. 10, eq. (10)): h_i = i/n, n = {n}: H = {_vec(hs)}",
                          rf"h_i = \frac{{i}}{{n}} = \frac{{i}}{{{n}}},\quad H = {show_latex(hs)}", hs))
        return hs
    chord = name == "chord"
    lengths = []
    for j in range(1, n + 1):
        d2 = _distance2(qs[j], qs[j - 1])
        length = sympy.sqrt(d2) if chord else sympy.root(d2, 4)
        lengths.append((j, d2, length))
    what = "chord lengths d_j = |Q_{j-1}Q_j|" if chord else "square roots of the chord lengths d_j = |Q_{j-1}Q_j|^(1/2)"
    rule = "Def. 11, eq. (11)" if chord else "Def. 12, eq. (12)"
    shown, hidden = _listed(lengths)
    for j, d2, length in shown:
        root = "sqrt({})" if chord else "({})^(1/4)"
        steps.append(Step(f"{what} ({rule}): d_{j} = {root.format(_sq_text(qs[j], qs[j - 1]))} = "
                          f"{root.format(d2)} = {show(length)}",
                          rf"d_{{{j}}} = \{'sqrt' if chord else 'sqrt[4]'}{{{_sq_latex(qs[j], qs[j - 1])}}} = {show_latex(length)}",
                          length))
    if hidden:
        steps.append(Step(f"… {hidden} further lengths d_j the same way", r"\dots", None))
    partial = [sympy.S.Zero]
    for _, _, length in lengths:
        partial.append(partial[-1] + length)
    total = partial[-1]
    sums = [(i, partial[i]) for i in range(1, n + 1)]
    shown, hidden = _listed(sums)
    for i, s in shown:
        steps.append(Step(f"partial sum S_{i} = {sum_text('d', 1, i)} = {show(s)}", rf"S_{{{i}}} = \sum_{{j=1}}^{{{i}}} d_j = {show_latex(s)}", s))
    if hidden:
        steps.append(Step(f"… {hidden} further partial sums", r"\dots", None))
    steps.append(Step(f"total length L = S_{n} = {show(total)}", rf"L = S_{{{n}}} = {show_latex(total)}", total))
    hs = (sympy.S.Zero,) + tuple(ratio(partial[i], total) for i in range(1, n)) + (sympy.S.One,)
    steps.append(Step(f"h_0 = 0, h_i = S_i / L, h_n = 1", r"h_0 = 0,\quad h_i = \frac{S_i}{L},\quad h_n = 1", None))
    return hs


@lru_cache(maxsize=32)
def curve_parameters(construction: Construction, name: str) -> tuple:
    """H of the curve of the parametrization ``name``: the construction's own exact
    values, each quotient written as a reader would (:func:`~symnurbs.kernel.notation.simplified`)."""
    return tuple(simplified(h) for h in construction.curve(name).parameters)


def parameter(qid, construction):
    _, param, g = groups(qid)
    name = param or construction.parametrization
    i = int(g["i"])
    steps = []
    hs = parameters_of(construction, name, steps)
    value = curve_parameters(construction, name)[i]
    n = len(hs) - 1
    if name in ("chord", "centripetal") and 0 < i < n and name not in dict(construction.parameter_values):
        steps.append(Step(f"h_{i} = S_{i} / L = {show(value)}", rf"h_{{{i}}} = \frac{{S_{{{i}}}}}{{L}} = {show_latex(value)}", value))
    else:
        steps.append(Step(f"h_{i} = {show(value)}", rf"h_{{{i}}} = {show_latex(value)}", value))
    return steps, value


# -- U (Def. 7–9) ----------------------------------------------------------------------


def knots_of(construction: Construction, name: str, steps: list):
    """The exact knot vector of the construction (parametrization ``name``), with
    the steps of its inner knots appended; returns (knots, per-knot step builder)."""
    qs = points_of(construction)
    n, p = len(qs) - 1, construction.degree
    m = n + p + 1
    method = construction.knots
    steps.append(Step(f"clamped knot vector (Def. 2): m = n + p + 1 = {n} + {p} + 1 = {m}; u_0 = … = u_{p} = 0, "
                      f"u_{m - p} = … = u_{m} = 1",
                      rf"m = n + p + 1 = {m},\quad u_0 = \dots = u_{{{p}}} = 0,\quad u_{{{m - p}}} = \dots = u_{{{m}}} = 1",
                      None))
    if not isinstance(method, str):
        us = tuple(to_sympy(Fraction(u)) for u in method)
        steps.append(Step(f"the knots are given: U = {_vec(us)}", rf"U = {show_latex(us)}", us))
        return us, {}
    inner: dict[int, tuple[str, str]] = {}
    if method == "uniform":
        values = [sympy.Rational(i - p, n - p + 1) for i in range(p + 1, n + 1)]
        steps.append(Step(f"uniform knots (Def. 7, eq. (6)): u_i = (i - p)/(n - p + 1) = (i - {p})/{n - p + 1} "
                          f"for i = {p + 1}..{n}",
                          rf"u_i = \frac{{i - p}}{{n - p + 1}} = \frac{{i - {p}}}{{{n - p + 1}}},\quad i = {p + 1},\dots,{n}",
                          None))
        for i, v in zip(range(p + 1, n + 1), values):
            inner[i] = (f"u_{i} = ({i} - {p})/{n - p + 1} = {show(v)}", rf"u_{{{i}}} = \frac{{{i} - {p}}}{{{n - p + 1}}} = {show_latex(v)}")
    elif method == "average":
        hs = parameters_of(construction, name, steps)
        values = []
        steps.append(Step(f"averaging knots (Def. 8, eq. (7)): u_i = (1/p)·(h_(i-p) + … + h_(i-1)), p = {p}, "
                          f"for i = {p + 1}..{n}",
                          rf"u_i = \frac{{1}}{{p}} \sum_{{j=i-p}}^{{i-1}} h_j,\quad i = {p + 1},\dots,{n}", None))
        for i in range(p + 1, n + 1):
            terms = hs[i - p:i]
            v = simplified(sum(terms, sympy.S.Zero) / p)
            values.append(v)
            summands = " + ".join(_exact_latex(h) for h in terms)
            written = (" + ".join(show(h) for h in terms) if all(sympy.sympify(h).is_Rational for h in terms)
                       else sum_text("h", i - p, i - 1))  # irrational h_j: by name (explain H[i] gives each)
            inner[i] = (f"u_{i} = (1/{p})·({written}) = {show(v)}",
                        rf"u_{{{i}}} = \frac{{1}}{{{p}}}\left({summands}\right) = {show_latex(v)}")
    else:  # centroid knots
        ts = centroids(as_points(construction.points), p)
        ts = tuple(tuple(to_sympy(c) for c in t) for t in ts)
        steps.append(Step(f"centroid knots (Def. 9, eq. (8)–(9)): T_0 = Q_0, T_j = (1/(p+2))·(Q_(j-1) + … + Q_(j+p)) "
                          f"for j = 1..{n - p}, T_{n - p + 1} = Q_{n}",
                          rf"T_0 = Q_0,\quad T_j = \frac{{1}}{{p+2}} \sum_{{k=j-1}}^{{j+p}} Q_k,\quad T_{{{n - p + 1}}} = Q_{{{n}}}",
                          None))
        shown, hidden = _listed(list(enumerate(ts)))
        for j, t in shown:
            steps.append(Step(f"T_{j} = [{', '.join(sympy.sstr(c) for c in t)}]",
                              rf"T_{{{j}}} = \left[{', '.join(sympy.latex(c) for c in t)}\right]", t))
        if hidden:
            steps.append(Step(f"… {hidden} further centroids", r"\dots", None))
        ls = [sympy.sqrt(_distance2(ts[j], ts[j - 1])) for j in range(1, len(ts))]
        shown, hidden = _listed(list(enumerate(ls, start=1)))
        for j, length in shown:
            steps.append(Step(f"l_{j} = |T_{j - 1}T_{j}| = sqrt({_sq_text(ts[j], ts[j - 1])}) = {show(length)}",
                              rf"l_{{{j}}} = \sqrt{{{_sq_latex(ts[j], ts[j - 1])}}} = {show_latex(length)}", length))
        if hidden:
            steps.append(Step(f"… {hidden} further distances l_j", r"\dots", None))
        total = sum(ls, sympy.S.Zero)
        steps.append(Step(f"L = {sum_text('l', 1, len(ls))} = {show(total)}", rf"L = \sum_j l_j = {show_latex(total)}", total))
        values = []
        for j in range(1, n - p + 1):
            v = ratio(sum(ls[:j], sympy.S.Zero), total)
            values.append(v)
            numerator = sum_text("l", 1, j)
            inner[p + j] = (f"u_{p + j} = {numerator if j == 1 else f'({numerator})'} / L = {show(v)}",
                            rf"u_{{{p + j}}} = \frac{{1}}{{L}}\sum_{{k=1}}^{{{j}}} l_k = {show_latex(v)}")
    us = (sympy.S.Zero,) * (p + 1) + tuple(values) + (sympy.S.One,) * (p + 1)
    return us, inner


def knot(qid, construction):
    _, param, g = groups(qid)
    name = param or construction.parametrization
    i = int(g["i"])
    steps = []
    us, inner = knots_of(construction, name, steps)
    value = simplified(construction.curve(name).knots[i])  # the curve's own
    p = construction.degree
    if i in inner:
        steps.append(Step(inner[i][0], inner[i][1], value))
    elif i <= p:
        steps.append(Step(f"u_{i} = 0 (one of the first p + 1 = {p + 1} knots)", rf"u_{{{i}}} = 0", value))
    elif i >= len(us) - p - 1 and isinstance(construction.knots, str):
        steps.append(Step(f"u_{i} = 1 (one of the last p + 1 = {p + 1} knots)", rf"u_{{{i}}} = 1", value))
    steps.append(Step(f"u_{i} = {show(value)}", rf"u_{{{i}}} = {show_latex(value)}", value))
    return steps, value


# -- T (eq. (13)) and the weights (Def. 13) ---------------------------------------------


def centroid_point(construction: Construction, steps: list):
    qs = points_of(construction)
    if construction.centroid is not None:
        t = tuple(to_sympy(Fraction(c)) for c in construction.centroid)
        steps.append(Step(f"T is given: T = [{', '.join(sympy.sstr(c) for c in t)}]",
                          rf"T = \left[{', '.join(sympy.latex(c) for c in t)}\right]", t))
        return t
    count = len(qs)
    t = tuple(to_sympy(c) for c in centroid_of(as_points(construction.points)))
    for d, c in enumerate(_AXES[:len(t)]):
        column = [q[d] for q in qs]
        total = sum(column, sympy.S.Zero)
        steps.append(Step(f"T.{c} = (1/{count})·({' + '.join(sympy.sstr(x) for x in column)}) = ({total})/{count} = {t[d]}",
                          rf"T_{c} = \frac{{1}}{{{count}}}\left({' + '.join(sympy.latex(x) for x in column)}\right) = "
                          rf"\frac{{{sympy.latex(total)}}}{{{count}}} = {sympy.latex(t[d])}", t[d]))
    return t


def centroid(qid, construction):
    _, _, g = groups(qid)
    d = _AXES.index(g["c"])
    steps = []
    t = centroid_point(construction, steps)
    if construction.centroid is None:
        steps = [steps[d]]
    c = g["c"]
    steps.append(Step(f"T.{c} = {show(t[d])} (eq. (13), the centroid of the data points)",
                      rf"T_{c} = {sympy.latex(t[d])}", t[d]))
    return steps, t[d]


def weight_values(construction: Construction, steps: list | None = None, index: int | None = None):
    """The exact weights; appends the derivation of w_index (or a summary) to ``steps``."""
    qs = points_of(construction)
    curve = construction.curve()
    steps = [] if steps is None else steps
    if construction.centroid is None and not (curve.weighting == "centroid" or construction.weights == "centroid"):
        ws = tuple(sympy.sympify(w) for w in curve.weights)
        if construction.weights == "unit":
            steps.append(Step("unit weights: w_i = 1 (a B-spline)", r"w_i = 1", None))
        else:
            steps.append(Step(f"the weights are given: w = {_vec(ws)}", rf"w = {show_latex(ws)}", ws))
        return ws
    t = centroid_point(construction, steps)
    steps.append(Step("centroid weights (Def. 13, eq. (14)): w_i = sqrt(|Q_i T|)", r"w_i = \sqrt{|Q_i T|}", None))
    ws = []
    for i, q in enumerate(qs):
        r = _distance2(q, t)
        ws.append(sympy.root(r, 4) if construction.centroid is not None else curve.weights[i])  # the curve's own
        if i == index:
            steps.append(Step(f"|Q_{i}T|^2 = {_sq_text(q, t)} = {r}", rf"|Q_{{{i}}}T|^2 = {_sq_latex(q, t)} = {sympy.latex(r)}", r))
            steps.append(Step(f"|Q_{i}T| = sqrt({r}) = {show(sympy.sqrt(r))}", rf"|Q_{{{i}}}T| = \sqrt{{{sympy.latex(r)}}} = {show_latex(sympy.sqrt(r))}", sympy.sqrt(r)))
            steps.append(Step(f"w_{i} = sqrt(|Q_{i}T|) = ({r})^(1/4) = {show(ws[-1])}",
                              rf"w_{{{i}}} = \sqrt{{|Q_{{{i}}}T|}} = \sqrt[4]{{{sympy.latex(r)}}} = {show_latex(ws[-1])}", ws[-1]))
    if index is None:
        shown, hidden = _listed(list(enumerate(ws)))
        for i, w in shown:
            steps.append(Step(f"w_{i} = ({_distance2(qs[i], t)})^(1/4) = {show(w)}", rf"w_{{{i}}} = {show_latex(w)}", w))
        if hidden:
            steps.append(Step(f"… {hidden} further weights", r"\dots", None))
    return tuple(ws)


def weight(qid, construction):
    _, _, g = groups(qid)
    i = int(g["i"])
    steps = []
    ws = weight_values(construction, steps, index=i)
    value = ws[i]
    if g.get("formula"):
        steps.append(Step(f"the formula sqrt(|Q_{i}T|) written out has the value {show(value)}",
                          rf"\sqrt{{|Q_{{{i}}}T|}} = {show_latex(value)}", value))
    elif not steps or steps[-1].value is not value:
        steps.append(Step(f"w_{i} = {show(value)}", rf"w_{{{i}}} = {show_latex(value)}", value))
    return steps, value
