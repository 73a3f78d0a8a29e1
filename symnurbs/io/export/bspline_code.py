"""The curve as source code in B-spline form: the full knot vector, the homogeneous
control points (w_i·P_i, w_i) as doubles and de Boor's algorithm -- the form CAD
systems evaluate.  :mod:`.code` writes it instead of the per-span power form when
that form loses the curve in double precision (:mod:`.accuracy`): de Boor's
algorithm only forms convex combinations of control points, so its error is of the
control points' size, where power coefficients of an ill-conditioned curve can be
millions of times larger.

Each function returns the body after the file's header: C99 (``NAME_eval``), an ES
module (``evaluate``) and a NumPy module (``evaluate``, vectorised), with the same
signatures and domain checks as the power form.
"""

from __future__ import annotations

import sympy

from . import numbers

__all__ = ["c_body", "js_body", "python_body", "js_constants", "JS_EVALUATE_OPENING", "PYTHON_EVALUATE_OPENING"]


def _number(x: float) -> sympy.Float:
    return sympy.Float(x, 17)


def _rows(values, printer, per_line: int = 4, indent: str = "    ") -> str:
    items = [printer(_number(v)) for v in values]
    return (",\n" + indent).join(", ".join(items[i:i + per_line]) for i in range(0, len(items), per_line))


def _data(curve):
    return numbers.knots(curve), numbers.homogeneous_points(curve), numbers.bounds(curve)


def c_body(curve, name: str) -> list[str]:
    from sympy.printing.c import ccode

    knots, points, (low, high) = _data(curve)
    p, d, n = curve.degree, curve.dimension, len(points)
    rows = ["    {" + ", ".join(ccode(_number(x)) for x in point) + "}," for point in points]
    return [
        f"#define {name}_DIMENSION {d}",
        "",
        f"static const double {name}_knots[{len(knots)}] = {{",
        "    " + _rows(knots, ccode),
        "};",
        "",
        f"/* {name}_points[i] = (w_i P_i, w_i) */",
        f"static const double {name}_points[{n}][{d + 1}] = {{",
        *rows,
        "};",
        "",
        f"int {name}_eval(double u, double *point)",
        "{",
        f"    int lo = {p}, hi = {n - 1}, i, j, k, r;",
        f"    double a, v[{p + 1}][{d + 1}];",
        f"    if (!(u >= {ccode(_number(low))} && u <= {ccode(_number(high))})) {{",
        "        return 1;",
        "    }",
        "    while (lo < hi) {",
        "        int mid = (lo + hi + 1) / 2;",
        f"        if ({name}_knots[mid] <= u) {{",
        "            lo = mid;",
        "        } else {",
        "            hi = mid - 1;",
        "        }",
        "    }",
        f"    for (j = 0; j <= {p}; j++) {{",
        f"        for (k = 0; k <= {d}; k++) {{",
        f"            v[j][k] = {name}_points[lo - {p} + j][k];",
        "        }",
        "    }",
        f"    for (r = 1; r <= {p}; r++) {{",
        f"        for (j = {p}; j >= r; j--) {{",
        f"            i = lo - {p} + j;",
        f"            a = (u - {name}_knots[i]) / ({name}_knots[i + {p} + 1 - r] - {name}_knots[i]);",
        f"            for (k = 0; k <= {d}; k++) {{",
        "                v[j][k] = (1.0 - a) * v[j - 1][k] + a * v[j][k];",
        "            }",
        "        }",
        "    }",
        f"    for (k = 0; k < {d}; k++) {{",
        f"        point[k] = v[{p}][k] / v[{p}][{d}];",
        "    }",
        "    return 0;",
        "}",
        "",
    ]


def js_constants(dimension: int, low: float, high: float) -> list[str]:
    """The generated ES module's exported ``dimension``, ``low`` and ``high``, of
    both forms (power and B-spline)."""
    from sympy.printing.jscode import jscode

    return [f"export const dimension = {dimension};",
            f"export const low = {jscode(_number(low))};",
            f"export const high = {jscode(_number(high))};"]


#: The opening of the generated ES module's ``evaluate(u)`` of both forms: a u
#: that is not a number in [low, high] refused with a RangeError.
JS_EVALUATE_OPENING = [
    "export function evaluate(u) {",
    "  if (typeof u !== 'number' || !(u >= low && u <= high)) {",
    "    throw new RangeError(`u must lie in [${low}, ${high}], got ${u}`);",
    "  }",
]


def js_body(curve) -> list[str]:
    from sympy.printing.jscode import jscode

    knots, points, (low, high) = _data(curve)
    p, d, n = curve.degree, curve.dimension, len(points)
    return [
        *js_constants(d, low, high),
        "const knots = [",
        "  " + _rows(knots, jscode, indent="  "),
        "];",
        "// points[i] = [w_i P_i, w_i]",
        "const points = [",
        *["  [" + ", ".join(jscode(_number(x)) for x in point) + "]," for point in points],
        "];",
        "",
        *JS_EVALUATE_OPENING,
        f"  let lo = {p};",
        f"  let hi = {n - 1};",
        "  while (lo < hi) {",
        "    const mid = (lo + hi + 1) >> 1;",
        "    if (knots[mid] <= u) {",
        "      lo = mid;",
        "    } else {",
        "      hi = mid - 1;",
        "    }",
        "  }",
        f"  const v = [];",
        f"  for (let j = 0; j <= {p}; j++) {{",
        f"    v.push(points[lo - {p} + j].slice());",
        "  }",
        f"  for (let r = 1; r <= {p}; r++) {{",
        f"    for (let j = {p}; j >= r; j--) {{",
        f"      const i = lo - {p} + j;",
        f"      const a = (u - knots[i]) / (knots[i + {p} + 1 - r] - knots[i]);",
        f"      for (let k = 0; k <= {d}; k++) {{",
        "        v[j][k] = (1.0 - a) * v[j - 1][k] + a * v[j][k];",
        "      }",
        "    }",
        "  }",
        f"  return v[{p}].slice(0, {d}).map((x) => x / v[{p}][{d}]);",
        "}",
        "",
    ]


#: The opening of the generated Python ``evaluate(u)`` of both forms (power and
#: B-spline): u as a float array, and a u outside [LOW, HIGH] refused.
PYTHON_EVALUATE_OPENING = [
    "def evaluate(u):",
    "    u = numpy.asarray(u, dtype=float)",
    "    scalar = u.ndim == 0",
    "    flat = numpy.atleast_1d(u).ravel()",
    "    outside = ~((flat >= LOW) & (flat <= HIGH))",
    "    if outside.any():",
    '        raise ValueError(f"u must lie in [{LOW}, {HIGH}], got {flat[outside][0]!r}")',
]


def python_body(curve) -> list[str]:
    from sympy.printing.pycode import pycode

    knots, points, (low, high) = _data(curve)
    p, d, n = curve.degree, curve.dimension, len(points)
    return [
        "import numpy",
        "",
        '__all__ = ["evaluate", "DIMENSION", "LOW", "HIGH"]',
        "",
        f"DIMENSION = {d}",
        f"DEGREE = {p}",
        f"LOW = {pycode(_number(low))}",
        f"HIGH = {pycode(_number(high))}",
        "KNOTS = numpy.array([",
        "    " + _rows(knots, pycode),
        "])",
        "# POINTS[i] = (w_i P_i, w_i)",
        "POINTS = numpy.array([",
        *["    [" + ", ".join(pycode(_number(x)) for x in point) + "]," for point in points],
        "])",
        "",
        "",
        *PYTHON_EVALUATE_OPENING,
        f"    k = numpy.clip(numpy.searchsorted(KNOTS, flat, side='right') - 1, DEGREE, {n - 1})",
        "    v = [POINTS[k - DEGREE + j] for j in range(DEGREE + 1)]",
        "    for r in range(1, DEGREE + 1):",
        "        for j in range(DEGREE, r - 1, -1):",
        "            i = k - DEGREE + j",
        "            a = ((flat - KNOTS[i]) / (KNOTS[i + DEGREE + 1 - r] - KNOTS[i]))[:, None]",
        "            v[j] = (1.0 - a) * v[j - 1] + a * v[j]",
        "    out = v[DEGREE][:, :DIMENSION] / v[DEGREE][:, DIMENSION:]",
        "    return out[0] if scalar else out",
        "",
    ]
