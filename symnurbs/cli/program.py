"""The ``symnurbs`` command line.

    symnurbs thesis [--digits D]
    symnurbs interpolate FILE|- [--degree P] [--param M] [--knots M] [--weights M]
                                [--format text|json] [--digits D] [--exact]

Errors in the input print one line on stderr and exit with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from typing import Sequence

from ..construction import thesis
from ..construction.basis import basis_functions
from ..construction.build import interpolate
from ..construction.curve import Curve
from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..errors import InputError, SymnurbsError
from ..io import text
from ..io.data_files import read_points
from ..io.advice import construction_warnings
from ..io.json_contract import curve_to_dict
from ..io.progress import Progress, ticking
from .args import int_in_range
from .symbolic import symbolic_dict, symbolic_text

__all__ = ["main"]

_DIGITS = int_in_range("digits", 1, 1000)


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(_prepared(sys.argv[1:] if argv is None else list(argv)))
    try:
        return args.run(args)
    except SymnurbsError as error:
        print(f"symnurbs: error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0


def _prepared(argv: list[str]) -> list[str]:
    """``argv`` with the ``check`` subcommand's claim made safe for argparse (a claim
    such as ``-36u^2+30u-11/2`` starts like an option; see
    :func:`symnurbs.cli.check.claim_arguments`)."""
    command = next((i for i, token in enumerate(argv) if not token.startswith("-")), None)
    if command is None or argv[command] != "check":
        return argv
    from .check import claim_arguments

    return [*argv[:command + 1], *claim_arguments(argv[command + 1:])]


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="symnurbs", description="Exact interpolating NURBS curves (simple, clamped)."
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = commands.add_parser("thesis", help="the chapter-3 construction of the thesis, step by step")
    p.add_argument("--digits", type=_DIGITS, default=6, help="significant digits of decimals (default 6)")
    p.add_argument("--report", action="store_true",
                   help="instead, the reproduction report: every printed item with its verdict, and the errata")
    p.add_argument("--format", choices=("markdown", "json"), default=None, help="format of --report (default markdown)")
    p.set_defaults(run=_run_thesis)

    p = commands.add_parser("interpolate", help="interpolate the points of a CSV or JSON file")
    p.add_argument("file", metavar="SOURCE",
                   help="'thesis' (the thesis's data points), a CSV or JSON file of points, or - for standard input")
    p.add_argument("--degree", type=int, default=3, help="degree p (default 3)")
    p.add_argument("--param", choices=PARAMETRIZATIONS, default="uniform", help="parametrization (default uniform)")
    p.add_argument("--knots", choices=KNOT_METHODS, default="uniform", help="knot vector (default uniform)")
    p.add_argument("--weights", choices=WEIGHTINGS, default="centroid", help="weights (default centroid)")
    p.add_argument("--format", choices=("text", "json"), default="text", help="output format (default text)")
    p.add_argument("--digits", type=_DIGITS, default=15, help="significant digits of certified decimals (default 15)")
    p.add_argument("--exact", action="store_true",
                   help="text format: every value on a line 'ID = VALUE', exact, in the notation `symnurbs check ID "
                        "VALUE` reads (a certified-only value 'ID ≈ DECIMAL')")
    p.add_argument("--symbolic-weights", action="store_true",
                   help="write w_i·P_i and x(u), y(u) with the weights as symbols w_0 … w_n, each defined once "
                        "(rational parameters and knots only)")
    p.add_argument("--irrational", choices=("exact", "decimal"), default="exact",
                   help="JSON: irrational values with their exact string (default) or as certified decimals only "
                        "('exact': null; for long curves, whose exact strings grow as n^2 or n^3)")
    p.add_argument("--quiet", action="store_true", help="no progress on standard error (shown at a terminal "
                                                        "for work over 2 s)")
    p.set_defaults(run=_run_interpolate)

    for name in _COMMAND_MODULES:
        importlib.import_module(name).add_parser(commands)
    return parser


#: Modules that add further subcommands: each has ``add_parser(commands)``, which
#: adds one subparser with ``set_defaults(run=...)``; ``run(args)`` returns the exit
#: status and raises :class:`SymnurbsError` on bad input.
_COMMAND_MODULES: tuple[str, ...] = ("symnurbs.cli.check", "symnurbs.cli.latex", "symnurbs.cli.compare",
                                     "symnurbs.cli.explain", "symnurbs.cli.export")


def _run_interpolate(args) -> int:
    if args.symbolic_weights and args.exact:
        raise InputError("--symbolic-weights and --exact are two different text forms; choose one")
    rows = thesis.POINTS if args.file == "thesis" else read_points(args.file, stdin=sys.stdin)
    progress = Progress(quiet=args.quiet)
    progress.phase(f"interpolating {len(rows):,} points")
    with progress:
        curve = interpolate(rows, args.degree, parametrization=args.param, knots=args.knots, weights=args.weights)
        progress.phase("measuring the control points")
        json_exact = args.format == "json" and args.irrational == "exact"
        warnings = construction_warnings(curve, args.digits, exact_strings=json_exact)
        for warning in warnings:
            progress.message(f"symnurbs: warning: {warning}")
        if args.format == "json":
            document = curve_to_dict(curve, args.digits, irrational=args.irrational == "exact", warnings=warnings,
                                     progress=progress)
            if args.symbolic_weights:
                document["symbolic_weights"] = symbolic_dict(curve, args.digits)
        elif args.symbolic_weights:
            output = symbolic_text(curve, args.digits)
        else:
            output = exact_values(curve, args.digits, progress) if args.exact else describe(curve, args.digits,
                                                                                              progress)
    if args.format == "json":  # after the progress line is gone
        json.dump(document, sys.stdout, indent=1)
        output = "\n"
    sys.stdout.write(output)
    return 0


def describe(curve: Curve, digits: int, progress: Progress | None = None) -> str:
    """A readable account of one construction (``progress`` counts its values)."""
    if progress is not None:
        progress.phase("certifying and writing values", _value_count(curve))
    d = digits
    out = [
        f"{curve!r}",
        "",
        "data points Q_i:",
        *[f"  Q_{i} = {text.point(q, d)}" for i, q in enumerate(ticking(curve.points, progress))],
        f"parameter vector H ({curve.parametrization}) = {text.vector(curve.parameter_values, d)}",
        f"knot vector U ({curve.knot_vector}) = {text.vector(curve.knot_values, d)}",
        f"weights w ({curve.weighting}) = {text.vector(curve.weight_values, d)}",
        "control points P_i:",
        *[f"  P_{i} = {text.point(p, d)}" for i, p in enumerate(ticking(curve.control_points, progress))],
        "coordinate functions on each span:",
        *_coordinate_lines(curve, d, progress),
        "",
    ]
    return "\n".join(out)


_AXES = "xyzw"


def exact_values(curve: Curve, digits: int, progress: Progress | None = None) -> str:
    """Every value of one construction on a line ``ID = VALUE``: the ids of
    ``symnurbs check``, the exact value in its plain-math notation, so that
    ``symnurbs check --data FILE [the same options] ID VALUE`` says ``exact``.  A
    value that exists only as a certified decimal is ``ID ≈ DECIMAL``."""
    axes = "xyz" if curve.dimension <= 3 else [f"c{k}" for k in range(curve.dimension)]
    out = [
        f"# {curve!r}",
        "# ID = VALUE: exact, in the notation of `symnurbs check ID VALUE` (with --data FILE and the same options)",
    ]
    if not curve.is_exact:
        out.append(
            f"# H or U is irrational: control points and coordinate coefficients exist only as certified decimals, "
            f"written ID ≈ DECIMAL ({digits} significant digits, every one proven); the library's "
            "curve.exact_control_points() builds exact control points"
        )

    if progress is not None:
        n, dim, order = len(curve.points), curve.dimension, curve.degree + 1
        progress.phase("writing exact values", n * dim + n + len(curve.knot_values) + dim + n + n * dim
                       + len(curve.span_values) * (dim + 1) * order)

    def line(name: str, value) -> str:
        if progress is not None:
            progress.tick()
        exact = text.exact(value)
        return f"{name} = {exact}" if exact is not None else f"{name} ≈ {text.show(value, digits)}"

    out += [line(f"Q[{i}].{axes[d]}", c) for i, q in enumerate(curve.points) for d, c in enumerate(q)]
    out += [line(f"H[{i}]", h) for i, h in enumerate(curve.parameter_values)]
    out += [line(f"U[{i}]", u) for i, u in enumerate(curve.knot_values)]
    out += [line(f"T.{axes[d]}", c) for d, c in enumerate(curve.centroid)]
    out += [line(f"w[{i}]", w) for i, w in enumerate(curve.weight_values)]
    out += [line(f"P[{i}].{axes[d]}", c) for i, p in enumerate(curve.control_points) for d, c in enumerate(p)]
    for s, (piece, (a, b)) in enumerate(zip(curve.coordinates(), curve.span_values)):
        where = f"@[{text.exact(a)},{text.exact(b)}]" if a.is_rational and b.is_rational else f"@{s}"
        for d, numerator in enumerate(piece.numerators):
            out += [line(f"{axes[d]}(u){where}.u^{k}", c) for k, c in enumerate(numerator)]
        out += [line(f"x(u){where}.den.u^{k}", c) for k, c in enumerate(piece.denominator)]
    out.append("")
    return "\n".join(out)


def _value_count(curve: Curve) -> int:
    """Points, control points and spans: the units a long account is counted in."""
    return 2 * len(curve.points) + len(curve.span_values)


def _coordinate_lines(curve: Curve, digits: int, progress: Progress | None = None) -> list[str]:
    lines = []
    spans = curve.coordinates()
    for s, (piece, (a, b)) in enumerate(ticking(zip(spans, curve.span_values), progress)):
        where = text.interval(a, b, closed=s == len(spans) - 1)
        den = text.polynomial(piece.denominator, digits)
        for axis, num in zip(_AXES if curve.dimension <= 4 else [f"x{k}" for k in range(curve.dimension)], piece.numerators):
            lines.append(f"  {axis}(u) = ({text.polynomial(num, digits)}) / ({den}),  u ∈ {where}")
    return lines


def _run_thesis(args) -> int:
    if args.report or args.format:
        from ..checking.report import run

        return run(args)
    d = args.digits
    matrix_digits, table_digits = min(d, 3), min(d, 4)  # as the thesis prints its matrices and Table 1
    curves = thesis.curves()
    uniform = curves["uniform"]
    out = [
        "The thesis example (chapter 3): a simple clamped interpolating NURBS curve of degree 3",
        "through 9 points, uniform knot vector, centroid weights.  Exact values where rational, and",
        "the weights exactly too, in the plain-math notation of `symnurbs check` (^ for powers);",
        f"otherwise certified decimals, correctly rounded: {d} significant digits, the collocation",
        f"matrices (3.5) {matrix_digits} and Table 1 {table_digits}.",
        "",
        "Data points:",
        "  " + ", ".join(f"Q_{i} = {text.point(q, d)}" for i, q in enumerate(uniform.points)),
        "",
        "3.1 Parameter vectors (eq. (15)–(17))",
    ]
    labels = {"uniform": "H_u", "chord": "H_t", "centripetal": "H_d"}
    for name, curve in curves.items():
        out.append(f"  {labels[name]} ({name}) = {text.vector(curve.parameters, d)}")
    out += ["", "3.2 Uniform knot vector (eq. (18))", f"  U = {text.vector(uniform.knots, d)}", ""]
    out.append("3.3 B-spline basis functions N_{i,k} (eq. (1)–(2)), per nonempty span")
    levels = basis_functions(uniform.knots, uniform.degree, lower=True)
    for k, functions in levels.items():
        for f in functions:
            pieces = [
                f"{text.polynomial(coefficients, d)} on {text.interval(a, b, closed=s == len(f.pieces) - 1)}"
                for s, ((a, b), coefficients) in enumerate(f.pieces)
                if any(c != 0 for c in coefficients)
            ]
            out.append(f"  N_{f.index},{k}(u) = " + ("; ".join(pieces) if pieces else "0 on ⟨0, 1⟩"))
    out += [
        "",
        "3.4 Centroid and centroid weights (eq. (13)–(14))",
        f"  T = {text.point(uniform.centroid, d)}",
    ]
    for i, w in enumerate(uniform.weights):
        out.append(f"  w_{i} = {text.exact(w)} ≈ {text.show(w, d)}")
    out += ["", "3.5 Collocation matrices R_{j,3}(h_i) (row i = parameter, column j = basis function; "
                f"{matrix_digits} significant digits)"]
    for name, curve in curves.items():
        out += [f"  {name} parametrization:", _indent(text.matrix(curve.rational_matrix, matrix_digits), 4)]
    out += ["", f"Table 1: control points P_i ({table_digits} significant digits)",
            f"  {'':4} " + "".join(f"{n:>28}" for n in curves)]
    for i in range(len(uniform.points)):
        cells = "".join(f"{text.point(c.control_points[i], table_digits):>28}" for c in curves.values())
        out.append(f"  P_{i}  {cells}")
    out += ["", "3.6 Coordinate functions x(u), y(u) of the uniform-parameter curve (eq. (20)–(21))"]
    out += _coordinate_lines(uniform, d)
    out.append("")
    sys.stdout.write("\n".join(out))
    return 0


def _indent(block: str, spaces: int) -> str:
    return "\n".join(" " * spaces + line for line in block.splitlines())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
