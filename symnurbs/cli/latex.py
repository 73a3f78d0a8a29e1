"""``symnurbs latex``: the whole construction as a standalone LaTeX document.

    symnurbs latex thesis [-o FILE.tex] [--digits K | --exact] [--decimal-comma] ...
    symnurbs latex DATA.csv [--degree P] [--param M] [--knots M] [--weights M] [-o FILE.tex] ...
    symnurbs latex ... --symbolic-weights     (the weights as symbols w_i, the thesis's form)
    symnurbs latex SOURCE ... --derivations ID [ID ...]   (a last section: symnurbs explain ID, fitted)

The document's sections mirror the thesis's chapter 3 (see
:func:`symnurbs.latex.document`); it compiles with pdflatex and amsmath.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..construction.build import interpolate
from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..errors import LatexError, QuantityError
from ..io import latex
from ..io.data_files import read_points
from .args import int_in_range

__all__ = ["add_parser"]

_DATA_OPTIONS = ("degree", "param", "knots", "weights")


_PLACES = int_in_range("decimal places", 0, 1000)


def add_parser(commands) -> None:
    p = commands.add_parser(
        "latex",
        help="write the construction as a standalone LaTeX document",
        description="Write the whole construction (sections as in the thesis's chapter 3) as a LaTeX "
        "document that compiles with pdflatex. SOURCE is 'thesis' for the thesis's example (its three "
        "parametrizations), or a CSV or JSON file of points ('-' for standard input; "
        "write ./thesis for a file of that name).",
    )
    p.add_argument("source", metavar="SOURCE", help="'thesis', or a CSV or JSON file of points, or -")
    p.add_argument("-o", "--output", default="-", metavar="FILE.tex", help="output file (default: standard output)")
    p.add_argument("--degree", type=int, default=None, help="degree p (default 3)")
    p.add_argument("--param", choices=PARAMETRIZATIONS, default=None, help="parametrization (default uniform)")
    p.add_argument("--knots", choices=KNOT_METHODS, default=None, help="knot vector (default uniform)")
    p.add_argument("--weights", choices=WEIGHTINGS, default=None, help="weights (default centroid)")
    numbers = p.add_mutually_exclusive_group()
    numbers.add_argument("--digits", type=_PLACES, default=None,
                         help="decimal places of irrational numbers (default 2, as the thesis); rationals stay exact")
    numbers.add_argument("--exact", action="store_true",
                         help="every number exact where it has an exact value (radicals), else 2 decimal places")
    p.add_argument("--matrix-digits", type=_PLACES, default=None,
                   help="decimal places in the collocation matrices (default: 3 for thesis, else as --digits)")
    p.add_argument("--decimal-comma", action="store_true", help="typeset 2{,}53 instead of 2.53")
    p.add_argument("--intervals", choices=latex.INTERVALS, default="half-open",
                   help="knot spans as <a, b) with the last closed (default), <a, b> as the thesis prints, or ISO [a, b)")
    p.add_argument("--form", choices=latex.FORMS, default="factored",
                   help="polynomials factored as in the thesis (default) or expanded")
    p.add_argument("--symbolic-weights", action="store_true",
                   help="write R_{i,p}, the control points (as w_i P_i) and x(u), y(u) with the weights as symbols "
                   "w_0..w_n, each defined once; curves with irrational parameters or knots keep their numbers")
    p.add_argument("--derivations", nargs="+", action="extend", default=[], metavar="ID",
                   help="after SOURCE: append the step-by-step derivations of these ids (any id of 'symnurbs check --list', "
                   "as 'symnurbs explain ID' gives them) as a last section; ids without [param] use the uniform "
                   "parametrization for 'thesis', the --param of a data file")
    p.set_defaults(run=_run)


def _derivations(ids, construction) -> list:
    """The derivations of ``ids``; every id is checked before any is derived."""
    from ..checking.explain import explain
    from ..checking.quantities import quantity

    for qid in ids:
        if not qid.strip():
            raise QuantityError("--derivations: give quantity ids such as 'N[4,2]@[1/3,1/2]' "
                                "(symnurbs check --list shows them all)")
        try:
            quantity(qid, construction)
        except QuantityError as error:
            raise QuantityError(f"--derivations: {error}") from None
    return [explain(qid, construction) for qid in ids]


def _run(args) -> int:
    digits = None if args.exact else (2 if args.digits is None else args.digits)
    options = dict(decimal_comma=args.decimal_comma, intervals=args.intervals, form=args.form,
                   symbolic_weights=args.symbolic_weights)
    if args.source == "thesis":
        given = [f"--{name}" for name in _DATA_OPTIONS if getattr(args, name) is not None]
        if given:
            raise LatexError(
                f"{', '.join(given)} {'does' if len(given) == 1 else 'do'} not apply to 'thesis' (degree 3, uniform knots, centroid weights, "
                "all three parametrizations); give a data file instead"
            )
        matrix_digits = args.matrix_digits if args.matrix_digits is not None else (3 if args.digits is None and not args.exact else digits)
        if args.derivations:
            from ..checking.quantities import Construction

            options["derivations"] = _derivations(args.derivations, Construction.thesis())
        text = latex.thesis_document(digits=digits, matrix_digits=matrix_digits, **options)
    else:
        rows = read_points(args.source, stdin=sys.stdin)
        methods = (3 if args.degree is None else args.degree, args.param or "uniform", args.knots or "uniform",
                   args.weights or "centroid")
        curve = interpolate(rows, methods[0], parametrization=methods[1], knots=methods[2], weights=methods[3])
        if args.derivations:
            from ..checking.quantities import Construction

            options["derivations"] = _derivations(args.derivations, Construction.of(rows, *methods))
        text = latex.document(curve, digits=digits, matrix_digits=args.matrix_digits, **options)
    _write(args.output, text)
    return 0


def _write(output: str, text: str) -> None:
    if output == "-":
        sys.stdout.write(text)
        return
    try:
        Path(output).write_text(text, encoding="utf-8")
    except OSError as error:
        raise LatexError(f"cannot write {output!r}: {error.strerror or error}") from None
