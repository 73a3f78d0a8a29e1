"""``symnurbs interpolate --symbolic-weights``: the construction with the weights as
symbols w_0 … w_n, the thesis's own form.

The homogeneous control points w_i·P_i and the numerators and denominators of
x(u), y(u) are linear in the weights (the system is N·(D·P) = diag(N·w)·Q), so
on rational parameters and knots they are exact linear forms Σ_j c_ij w_j with
rational c_ij (:func:`symnurbs.io.latex.symbolic_weights`); each w_i is defined
once, exactly and as a certified decimal.
"""

from __future__ import annotations

import sympy

from ..construction.basis import u
from ..construction.curve import Curve
from ..io import text
from ..io.json_contract import number
from ..io.latex.symbolic import symbolic_weights

__all__ = ["symbolic_text", "symbolic_dict"]


def _plain(expr: sympy.Expr) -> str:
    """Plain math: ``^`` for powers, as the rest of the text output writes them."""
    return sympy.sstr(expr, order="lex").replace("**", "^")


def _piece(numerator, denominator) -> sympy.Expr:
    return sympy.Add(*[c * u**k for k, c in enumerate(numerator)]), sympy.Add(*[c * u**k for k, c in
                                                                                enumerate(denominator)])


def symbolic_text(curve: Curve, digits: int) -> str:
    form = symbolic_weights(curve)
    axes = "xyz"[: curve.dimension] if curve.dimension <= 3 else [f"c{k}" for k in range(curve.dimension)]
    out = [
        f"{curve!r}",
        "",
        "weights as symbols: w_i·P_i and x(u) are linear in w_0 … w_n, each defined once",
        *[f"  {w} = {text.exact(v) or v} ≈ {text.show(v, digits)}" for w, v in form.values.items()],
        "homogeneous control points w_i·P_i:",
        *[f"  w_{i}·P_{i} = [{'; '.join(_plain(x) for x in row)}]" for i, row in enumerate(form.homogeneous)],
        "coordinate functions on each span, N(u)/D(u) with D(u) = Σ N_{i,p}(u)·w_i:",
    ]
    for (a, b), numerators, denominator in form.coordinates:
        out.append(f"  on {text.interval(a, b, closed=b == curve.knots[-1])}:")
        den = _plain(_piece((), denominator)[1])
        out.append(f"    D(u) = {den}")
        for axis, numerator in zip(axes, numerators):
            out.append(f"    {axis}(u) = ({_plain(_piece(numerator, ())[0])}) / D(u)")
    out.append("")
    return "\n".join(out)


def symbolic_dict(curve: Curve, digits: int) -> dict:
    """The JSON form: strings that ``sympy.sympify`` reads, in the symbols w_i."""
    form = symbolic_weights(curve)
    return {
        "weights": {str(w): number(v, digits) for w, v in form.values.items()},
        "homogeneous_control_points": [[sympy.sstr(x) for x in row] for row in form.homogeneous],
        "coordinates": [
            {"span": [number(a, digits), number(b, digits)],
             "numerators": [[sympy.sstr(c) for c in numerator] for numerator in numerators],
             "denominator": [sympy.sstr(c) for c in denominator]}
            for (a, b), numerators, denominator in form.coordinates
        ],
    }
