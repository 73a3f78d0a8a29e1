"""The curve as source code: C99, an ES module, GLSL and a NumPy module.

The code is printed by SymPy's code printers (``ccode``, ``jscode``,
``glsl_code``, ``pycode``) from the exact per-span rational functions of
:meth:`symnurbs.Curve.coordinates`: each numerator and the denominator in Horner
form in the local parameter t = u - u_s of its span, with coefficients re-expanded
about the span start from certified enclosures and rounded once to doubles
(:func:`symnurbs.io.export.numbers.spans`).  Every constant is printed with 17
significant digits, so it reads back as the same double.  The span of u is found by
binary search over the span starts.

* C99: ``int NAME_eval(double u, double *point)`` writes ``NAME_DIMENSION`` doubles
  and returns 0 for u in [u_0, u_m], nonzero (and writes nothing) otherwise.
* ES module: ``evaluate(u)`` returns an array of coordinates; ``RangeError``
  outside the domain; ``dimension``, ``low``, ``high`` exported too.
* GLSL (3.30 / ES 3.00): ``vecD NAME_eval(float u)``, u clamped to the domain; its
  arithmetic is single precision.
* Python: a module of NumPy code, ``evaluate(u)`` vectorised (an array of u gives
  shape (len(u), DIMENSION)); ``ValueError`` outside the domain.
"""

from __future__ import annotations

import re

import sympy

from ...errors import InputError, UnsupportedCurveError
from ...version import __version__
import textwrap

from . import accuracy, bspline_code, numbers
from .accuracy import Accuracy

__all__ = ["c_source", "js_source", "glsl_source", "python_source", "check_name", "horner", "choose_form"]

_T = sympy.Symbol("t")

_RESERVED = {
    # C99 keywords, and words GLSL or JavaScript reserve that are valid identifiers elsewhere
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum",
    "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return",
    "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void",
    "volatile", "while", "main", "in", "out", "inout", "uniform", "vec2", "vec3", "vec4", "bool",
    "true", "false", "function", "let", "var", "class", "new", "this", "export", "import",
}


def _span_search(name: str) -> list[str]:
    """The binary search for the span of u, the same in C and GLSL: the last
    ``lo`` with ``NAME_starts[lo] <= u``."""
    return [
        "    while (lo < hi) {",
        "        int mid = (lo + hi + 1) / 2;",
        f"        if ({name}_starts[mid] <= u) {{",
        "            lo = mid;",
        "        } else {",
        "            hi = mid - 1;",
        "        }",
        "    }",
    ]


def check_name(name: str) -> str:
    """``name`` if it can prefix identifiers in C, GLSL and JavaScript."""
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,62}", name) or "__" in name:
        raise InputError(
            f"name must be a letter followed by up to 62 letters, digits or single underscores, got {name!r}"
        )
    if name in _RESERVED or name.startswith("gl_"):
        raise InputError(f"name must not be a reserved word of C, GLSL or JavaScript, got {name!r}")
    return name


def _number(x: float) -> sympy.Float:
    return sympy.Float(x, 17)  # 17 significant digits: the printed text reads back as x


def horner(coefficients, t: sympy.Symbol = _T) -> sympy.Expr:
    """c_0 + t·(c_1 + t·(c_2 + ...)) as an unevaluated SymPy expression of doubles
    (zero leading coefficients dropped, and zero terms: adding 0.0 changes nothing)."""
    coefficients = list(coefficients)
    while len(coefficients) > 1 and coefficients[-1] == 0:
        coefficients.pop()
    expr = _number(coefficients[-1])
    for c in reversed(coefficients[:-1]):
        product = sympy.Mul(t, expr, evaluate=False)
        expr = product if c == 0 else sympy.Add(_number(c), product, evaluate=False)
    return expr


def _header(curve, comment: str, name: str, measured: Accuracy | None = None) -> str:
    if measured is not None and measured.form == "bspline":
        form = (f"{comment}   B-spline form: the knots, the control points (w_i P_i, w_i) rounded once to doubles,\n"
                f"{comment}   de Boor's algorithm (the per-span power form loses this curve in doubles).\n")
    else:
        form = (f"{comment}   Per span s: C(u) = N(t) / D(t), t = u - u_s, Horner form; coefficients are the\n"
                f"{comment}   exact ones, re-expanded about u_s and rounded once to doubles.\n")
    error = ""
    if measured is not None:
        words = measured.describe() + ("" if measured.ok else f"; MORE THAN {measured.tolerance:g} OF THE DATA'S SIZE")
        error = "".join(f"{comment}   {line}\n" for line in textwrap.wrap(words[0].upper() + words[1:] + ".", 88))
    return (
        f"{comment} {name}: a simple clamped interpolating NURBS curve (symnurbs {__version__}):\n"
        f"{comment}   degree {curve.degree}, {len(curve.points)} points, dimension {curve.dimension}, "
        f"{curve.parametrization} parameters, {curve.knot_vector} knots, {curve.weighting} weights.\n"
        + form + error
    )


def choose_form(curve) -> Accuracy:
    """The measured accuracy of the form the code exporters write: the per-span
    power form, or the B-spline form where that is more accurate and the power form
    is not within tolerance (:func:`.accuracy.best_double_form`)."""
    power, bspline = accuracy.best_double_form(curve)
    return bspline if bspline is not None and bspline.error < power.error else power


def _list(values, printer, per_line: int = 4, indent: str = "    ") -> str:
    items = [printer(_number(v)) for v in values]
    lines = [", ".join(items[i:i + per_line]) for i in range(0, len(items), per_line)]
    return (",\n" + indent).join(lines)


def c_source(curve, name: str = "curve", measured: Accuracy | None = None) -> str:
    """One self-contained C99 file defining ``NAME_DIMENSION`` and ``NAME_eval``;
    ``measured`` (default: :func:`choose_form`) picks the form and is stated in the header."""
    from sympy.printing.c import ccode  # the printers load on first use (import symnurbs stays quick)

    name = check_name(name)
    measured = choose_form(numbers.checked_curve(curve)) if measured is None else measured
    low, high = numbers.bounds(curve)
    opening = [
        "/*",
        *[" *" + line[2:] for line in _header(curve, "//", name, measured).splitlines()],
        f" * int {name}_eval(double u, double *point): writes {name}_DIMENSION doubles to point",
        f" * and returns 0 for u in [{low!r}, {high!r}]; outside (or NaN) it returns 1.",
        " */",
    ]
    if measured.form == "bspline":
        return "\n".join(opening + bspline_code.c_body(curve, name))
    data = numbers.spans(curve)
    d, count = data.dimension, len(data.starts)
    out = [
        *opening,
        f"#define {name}_DIMENSION {d}",
        "",
        f"static const double {name}_starts[{count}] = {{",
        "    " + _list(data.starts, ccode),
        "};",
        "",
        f"int {name}_eval(double u, double *point)",
        "{",
        f"    int lo = 0, hi = {count - 1};",
        "    double t, den;",
        f"    if (!(u >= {ccode(_number(data.low))} && u <= {ccode(_number(data.high))})) {{",
        "        return 1;",
        "    }",
        *_span_search(name),
        f"    t = u - {name}_starts[lo];",
        "    switch (lo) {",
    ]
    for s, polys in enumerate(data.polynomials):
        out.append(f"    case {s}:")
        out.append(f"        den = {ccode(horner(polys[d]))};")
        for k in range(d):
            out.append(f"        point[{k}] = ({ccode(horner(polys[k]))}) / den;")
        out.append("        return 0;")
    out += ["    default:", "        return 1;", "    }", "}", ""]
    return "\n".join(out)


def js_source(curve, name: str = "curve", measured: Accuracy | None = None) -> str:
    """An ES module exporting ``evaluate(u)`` (an array of coordinates)."""
    from sympy.printing.jscode import jscode

    name = check_name(name)
    measured = choose_form(numbers.checked_curve(curve)) if measured is None else measured
    opening = [
        _header(curve, "//", name, measured).rstrip("\n"),
        "// evaluate(u) returns [x, y(, z)] for u in [low, high] and throws a RangeError outside.",
        "",
    ]
    if measured.form == "bspline":
        return "\n".join(opening + bspline_code.js_body(curve))
    data = numbers.spans(curve)
    d = data.dimension
    out = [
        *opening,
        *bspline_code.js_constants(d, data.low, data.high),
        "const starts = [",
        "  " + _list(data.starts, jscode, indent="  "),
        "];",
        "",
        *bspline_code.JS_EVALUATE_OPENING,
        "  let lo = 0;",
        "  let hi = starts.length - 1;",
        "  while (lo < hi) {",
        "    const mid = (lo + hi + 1) >> 1;",
        "    if (starts[mid] <= u) {",
        "      lo = mid;",
        "    } else {",
        "      hi = mid - 1;",
        "    }",
        "  }",
        "  const t = u - starts[lo];",
        "  let den;",
        "  switch (lo) {",
    ]
    for s, polys in enumerate(data.polynomials):
        coordinates = ", ".join(f"({jscode(horner(polys[k]))}) / den" for k in range(d))
        out += [f"    case {s}:", f"      den = {jscode(horner(polys[d]))};", f"      return [{coordinates}];"]
    out += ["    default:", "      throw new RangeError(`no span for u = ${u}`);", "  }", "}", ""]
    return "\n".join(out)


def glsl_source(curve, name: str = "curve", measured: Accuracy | None = None) -> str:
    """GLSL (3.30 core / ES 3.00): ``const float NAME_starts[]`` and ``vecD NAME_eval(float u)``;
    ``measured`` (default: the power form in single precision) is stated in the header."""
    from sympy.printing.glsl import glsl_code

    name = check_name(name)
    curve = numbers.checked_curve(curve, max_dimension=4, target="GLSL")
    if curve.dimension < 2:
        raise UnsupportedCurveError(f"GLSL has vectors of 2 to 4 components, got a {curve.dimension}-D curve")
    measured = accuracy.measure(curve, "power32") if measured is None else measured
    data = numbers.spans(curve)
    d, count = data.dimension, len(data.starts)
    vec = f"vec{d}"
    out = [
        _header(curve, "//", name, measured).rstrip("\n"),
        f"// {vec} {name}_eval(float u): u is clamped to [{data.low!r}, {data.high!r}]; single precision.",
        "",
        f"const float {name}_starts[{count}] = float[{count}](",
        "    " + _list(data.starts, glsl_code),
        ");",
        "",
        f"{vec} {name}_eval(float u)",
        "{",
        f"    u = clamp(u, {glsl_code(_number(data.low))}, {glsl_code(_number(data.high))});",
        f"    int lo = 0;",
        f"    int hi = {count - 1};",
        *_span_search(name),
        f"    float t = u - {name}_starts[lo];",
        "    float den;",
        "    switch (lo) {",
    ]
    for s, polys in enumerate(data.polynomials):
        coordinates = ", ".join(f"({glsl_code(horner(polys[k]))}) / den" for k in range(d))
        out += [f"    case {s}:", f"        den = {glsl_code(horner(polys[d]))};", f"        return {vec}({coordinates});"]
    out += ["    }", f"    return {vec}(0.0);", "}", ""]
    return "\n".join(out)


def python_source(curve, name: str = "curve", measured: Accuracy | None = None) -> str:
    """A Python module (it needs NumPy) with a vectorised ``evaluate(u)``."""
    from sympy.printing.pycode import pycode

    name = check_name(name)
    measured = choose_form(numbers.checked_curve(curve)) if measured is None else measured
    opening = [
        '"""' + f"{name}: generated by symnurbs {__version__}; evaluate(u) needs NumPy.",
        "",
        _header(curve, "", name, measured).replace("\n ", "\n").strip(),
        "",
        "evaluate(u): an array of u in [LOW, HIGH] gives shape (len(u), DIMENSION), a scalar",
        "(DIMENSION,); a value outside raises ValueError.",
        '"""',
        "",
    ]
    if measured.form == "bspline":
        return "\n".join(opening + bspline_code.python_body(curve))
    data = numbers.spans(curve)
    d, order = data.dimension, data.degree + 1
    c = [sympy.Symbol(f"c{k}") for k in range(order)]
    rows = []
    for polys in data.polynomials:
        rows.append("    [" + ", ".join("[" + ", ".join(pycode(_number(x)) for x in poly) + "]" for poly in polys) + "],")
    out = [
        *opening,
        "import numpy",
        "",
        '__all__ = ["evaluate", "DIMENSION", "LOW", "HIGH"]',
        "",
        f"DIMENSION = {d}",
        f"LOW = {pycode(_number(data.low))}",
        f"HIGH = {pycode(_number(data.high))}",
        "STARTS = numpy.array([",
        "    " + _list(data.starts, pycode),
        "])",
        "# COEFFICIENTS[s, k, j]: coefficient of t**j (t = u - STARTS[s]) of numerator k, or of the",
        "# denominator for k = DIMENSION, on span s",
        "COEFFICIENTS = numpy.array([",
        *rows,
        "])",
        "",
        "",
        *bspline_code.PYTHON_EVALUATE_OPENING,
        "    s = numpy.clip(numpy.searchsorted(STARTS, flat, side='right') - 1, 0, len(STARTS) - 1)",
        "    t = (flat - STARTS[s])[:, None]",
        "    " + ", ".join(f"c{k}" for k in range(order)) + " = numpy.moveaxis(COEFFICIENTS[s], 2, 0)",
        f"    values = {pycode(horner_symbols(c))}",
        "    out = values[:, :DIMENSION] / values[:, DIMENSION:]",
        "    return out[0] if scalar else out",
        "",
    ]
    return "\n".join(out)


def horner_symbols(c) -> sympy.Expr:
    expr = c[-1]
    for ck in reversed(c[:-1]):
        expr = sympy.Add(ck, sympy.Mul(_T, expr, evaluate=False), evaluate=False)
    return expr
