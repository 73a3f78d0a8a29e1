"""What the explorer computes, one function per job, run in a worker process
(:mod:`symnurbs.web.workers`).  Each job takes the checked arguments of
:mod:`symnurbs.web.requests` and returns ``(content_type, body_bytes)``, or raises
a :class:`~symnurbs.errors.SymnurbsError`.

The answers reuse the library's writers, byte for byte what the command line
prints: ``curve`` is ``symnurbs interpolate --format json``
(:func:`symnurbs.io.json_contract.curve_to_dict`), ``explain`` is ``symnurbs
explain --format json`` (:meth:`Derivation.render`), ``compare`` is ``symnurbs
compare --format json`` (:func:`symnurbs.quality.methods.comparison_to_dict`), the
downloads are ``symnurbs latex`` (:func:`symnurbs.io.latex.document`) and
``symnurbs export`` (:func:`symnurbs.io.export.formats.export`).
"""

from __future__ import annotations

import json
from collections import OrderedDict
from fractions import Fraction

from ..checking.explain import explain as derive
from ..checking.quantities import Construction
from ..construction import thesis
from ..construction.build import interpolate
from ..errors import EvaluationError, InputError
from ..io import latex, text
from ..io.data_files import parse_table
from ..io.export.formats import FORMATS, export
from ..io.json_contract import curve_to_dict
from ..kernel.real import Real, to_fraction
from ..quality.methods import compare_methods, comparison_to_dict, joined_comparison, measure_methods, method_parts

__all__ = ["JOBS", "run_job", "DIGITS"]

#: Significant digits of the answers' decimals: the command line's defaults.
DIGITS = 15
COMPARE_DIGITS = 6
_AXES = "xyz"
_CACHE: OrderedDict = OrderedDict()


def _key(args: dict) -> str:
    return json.dumps([args[k] for k in ("points", "degree", "parametrization", "knots", "weights")])


def _curve(args: dict):
    """The curve of the arguments (the last few kept: a drag asks for one curve
    several times, the JSON, the panel, the values under the cursor)."""
    key = _key(args)
    if key in _CACHE:
        _CACHE.move_to_end(key)
        return _CACHE[key]
    curve = interpolate(args["points"], args["degree"], parametrization=args["parametrization"], knots=args["knots"],
                        weights=args["weights"])
    _CACHE[key] = curve
    while len(_CACHE) > 8:
        _CACHE.popitem(last=False)
    return curve


def _json(document, *, ensure_ascii: bool = True) -> tuple[str, bytes]:
    return "application/json", (json.dumps(document, indent=1, ensure_ascii=ensure_ascii) + "\n").encode("utf-8")


def curve_job(args: dict):
    """``symnurbs interpolate --format json``, the same bytes."""
    return _json(curve_to_dict(_curve(args), DIGITS))


def preview_job(args: dict):
    """What the page draws before the exact forms are ready: the certified decimals
    (``DIGITS`` significant digits) of the knots, weights and control points, as
    plain strings.  Not the JSON contract (that is ``curve``): no exact text, which
    on irrational paths runs to megabytes (50 points with centroid weights: 5 MB)
    and takes most of the time, and no span coefficients: the page draws the curve
    from these by the Cox–de Boor recursion in floating point (``geometry.js``,
    ``coordinatesOf``), for the picture only."""
    curve = _curve(args)
    d = lambda v: v.decimal(DIGITS)  # noqa: E731
    return _json({
        "degree": curve.degree, "dimension": curve.dimension,
        # the certified values (weight_values from the radicands: the exact SymPy weights
        # r_i^(1/4) cost SymPy's factoring of every radicand, most of a 50-point preview)
        "knots": [d(u) for u in curve.knot_values],
        "weights": [d(w) for w in curve.weight_values],
        "control_points": [[d(c) for c in p] for p in curve.control_points],
    })


def explain_job(args: dict):
    """``symnurbs explain ID --data … --format json``, the same bytes."""
    construction = Construction.of(args["points"], args["degree"], args["parametrization"], args["knots"],
                                   args["weights"])
    return "application/json", (derive(args["id"], construction).render("json") + "\n").encode("utf-8")


def compare_job(args: dict):
    """``symnurbs compare FILE --format json``, the same bytes but for the name of
    the source (``the request body``)."""
    comparison = compare_methods(args["points"], args["degree"], weights=args["weights"])
    out = comparison_to_dict(comparison, COMPARE_DIGITS)
    out["data"]["source"] = "the request body"
    return _json(out, ensure_ascii=False)


def compare_part_job(args: dict):
    """The methods ``args["methods"]`` of the comparison, measured, as plain data
    (:func:`symnurbs.quality.methods.method_parts`): the server measures the nine
    in parts on its workers at once and joins them (``compare_join``)."""
    methods = measure_methods(args["points"], args["degree"], args["weights"], args["methods"])
    return _json(method_parts(methods, COMPARE_DIGITS))


def compare_join_job(args: dict):
    """``compare``'s answer from the parts of ``compare_part``: the same bytes."""
    out = joined_comparison(args["points"], args["degree"], args["weights"], args["parts"])
    out["data"]["source"] = "the request body"
    return _json(out, ensure_ascii=False)


def _exact_u(value) -> Fraction:
    u = to_fraction(value, what="u")
    if not 0 <= u <= 1:
        raise EvaluationError(f"u must lie in [0, 1], got {value}")
    return u


def evaluate_job(args: dict):
    """C(u) certified at an exact u, the span that holds it and the basis functions
    N_{i,p} nonzero there (``{"u", "span", "point", "nonzero"}``)."""
    curve = _curve(args)
    u = _exact_u(args["u"])
    spans = curve.spans
    s = next((k for k, (a, b) in enumerate(spans) if a <= u < b), len(spans) - 1)
    controls = _span_controls(curve, s)
    if u == 1:  # the last span is closed: at u = 1 only N_{n,p} = 1
        nonzero = [len(curve.control_points) - 1]
    else:  # N_{lo-p,p} … N_{lo,p} inside the span [u_lo, u_lo+1); N_{lo,p} starts as (u - u_lo)^p
        nonzero = [i for i in controls if not (i == controls[-1] and u == spans[s][0])]
    point = [{"exact": text.exact(c) if c.is_rational else None, "decimal": c.decimal(DIGITS)} for c in curve(u)]
    return _json({"u": str(u), "span": s, "interval": [str(spans[s][0]), str(spans[s][1])], "point": point,
                  "nonzero": nonzero})


def _ids(curve) -> dict:
    axes = _AXES[:curve.dimension]
    return {
        "H": [f"H[{i}]" for i in range(len(curve.parameters))],
        "U": [f"U[{i}]" for i in range(len(curve.knots))],
        "w": [f"w[{i}]" for i in range(len(curve.weights))],
        "P": [[f"P[{i}].{a}" for a in axes] for i in range(len(curve.control_points))],
    }


def _check_line(qid: str, value) -> str:
    exact = text.exact(value)
    return f"{qid} = {exact}" if exact is not None else f"{qid} ≈ {text.show(value, DIGITS)}"


def _span_controls(curve, s: int) -> range:
    """The indices of the control points P_{lo-p} … P_lo that act on span s."""
    a = curve.spans[s][0]
    lo = next(i for i, knot in enumerate(curve.knots) if knot == a and curve.knots[i + 1] > knot)
    return range(lo - curve.degree, lo + 1)


def panel_job(args: dict):
    """The exact panel: H, U, w, the P_i acting on span ``span`` and x(u), y(u) there, typeset
    by :mod:`symnurbs.io.latex` (``digits`` decimal places for irrational numbers,
    or exact when null; the weights as symbols with ``symbolic``), each with its
    lines in the ``check`` grammar (``ID = VALUE``)."""
    curve = _curve(args)
    digits, s = args["digits"], args["span"]
    pieces = curve.coordinates()
    if not 0 <= s < len(pieces):
        raise EvaluationError(f"span must be from 0 to {len(pieces) - 1}, got {s}")
    piece = pieces[s]
    a, b = piece.span
    ids = _ids(curve)
    where = f"@[{a},{b}]" if a.is_Rational and b.is_Rational else f"@{s}"
    axes = _AXES[:curve.dimension]
    span_check = [_check_line(f"{axes[d]}(u){where}.u^{k}", c) for d, num in enumerate(piece.numerators)
                  for k, c in enumerate(num)]
    span_check += [_check_line(f"x(u){where}.den.u^{k}", c) for k, c in enumerate(piece.denominator)]
    if args["symbolic"]:
        span_latex = latex.coordinate_functions(curve, digits=digits, symbolic_weights=True)
    else:
        span_latex = latex.span_function(piece, digits=digits)
    out = {
        "span": s,
        "interval": [str(a), str(b)],
        "exact_path": curve.is_exact,
        "H": {"latex": latex.parameter_vector(curve, digits=digits),
              "check": [_check_line(q, v) for q, v in zip(ids["H"], curve.parameters)], "ids": ids["H"]},
        "U": {"latex": latex.knot_vector(curve, digits=digits),
              "check": [_check_line(q, v) for q, v in zip(ids["U"], curve.knots)], "ids": ids["U"]},
        "w": {"latex": latex.weights(curve, digits=digits),
              "check": [_check_line(q, v) for q, v in zip(ids["w"], curve.weights)], "ids": ids["w"]},
        "P": [{"index": i, "latex": f"P_{{{i}}} = " + latex.point(curve.control_points[i], digits=digits),
               "check": [_check_line(q, v) for q, v in zip(ids["P"][i], curve.control_points[i])], "ids": ids["P"][i]}
              for i in _span_controls(curve, s)],
        "x": {"latex": span_latex, "check": span_check, "ids": [f"x(u){where}"]},
    }
    return _json(out, ensure_ascii=False)


def download_job(args: dict):
    """A file of what is on screen: ``json`` (the contract), ``latex`` (the
    document of ``symnurbs latex``) or an ``export`` format."""
    curve = _curve(args)
    what = args["format"]
    if what == "json":
        return curve_job(args)
    if what == "latex":
        return "application/x-tex", latex.document(curve, digits=2).encode("utf-8")
    out = export(curve, what)
    return ("application/octet-stream" if FORMATS[what].binary else "text/plain; charset=utf-8",
            out if isinstance(out, bytes) else out.encode("utf-8"))


def parse_job(args: dict):
    """The points of an uploaded CSV or JSON text (``{"points", "columns"}``), read
    by :func:`symnurbs.io.data_files.parse_table` with its messages."""
    table = parse_table(args["text"], name=repr(args["name"]))
    return _json({"points": [[str(c) for c in row] for row in table.rows], "columns": table.columns})


def thesis_job(args: dict):
    """The thesis's data points (chapter 3) as exact strings."""
    return _json({"points": [[str(c) for c in q] for q in thesis.POINTS]})


JOBS = {"curve": curve_job, "preview": preview_job, "explain": explain_job, "compare": compare_job,
        "compare_part": compare_part_job, "compare_join": compare_join_job, "evaluate": evaluate_job,
        "panel": panel_job, "download": download_job, "parse": parse_job, "thesis": thesis_job}


def run_job(name: str, args: dict):
    if name not in JOBS:
        raise InputError(f"unknown job {name!r}")
    return JOBS[name](args)
