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
from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..errors import InputError, SymnurbsError
from ..io import text
from ..kernel import notation
from ..kernel.notation import sub
from ..io.data_files import decimal_commas, read_points
from ..io.describe import coordinate_lines, describe, exact_values, vector_relation
from ..io.advice import construction_warnings
from ..io.json_contract import curve_to_dict, dumps as json_text
from ..io.progress import Progress, ticking
from .args import int_in_range
from .symbolic import symbolic_dict, symbolic_text

__all__ = ["main"]

_DIGITS = int_in_range("digits", 1, 1000)


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(_prepared(sys.argv[1:] if argv is None else list(argv)))
    try:
        with decimal_commas(getattr(args, "data_decimal_comma", None)) as notes:
            status = args.run(args)
        for note in notes:  # the data files' notes, once the command did not fail
            print(note, file=sys.stderr)
        return status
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
    for p in commands.choices.values():  # every command that reads a data file (latex's option is its output's)
        if {a.dest for a in p._actions} & {"file", "source", "data"} and "--decimal-comma" not in p._option_string_actions:
            p.add_argument("--decimal-comma", action="store_true", default=None, dest="data_decimal_comma",
                           help="read the data file with decimal commas, ';' separating coordinates "
                                "(1,5;2); detected without it when a data line has a ';'")
    return parser


#: Modules that add further subcommands: each has ``add_parser(commands)``, which
#: adds one subparser with ``set_defaults(run=...)``; ``run(args)`` returns the exit
#: status and raises :class:`SymnurbsError` on bad input.
_COMMAND_MODULES: tuple[str, ...] = ("symnurbs.cli.check", "symnurbs.cli.latex", "symnurbs.cli.compare",
                                     "symnurbs.cli.explain", "symnurbs.cli.export", "symnurbs.cli.classroom",
                                     "symnurbs.cli.study", "symnurbs.cli.serve")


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
        sys.stdout.write(json_text(document))  # json.dump(document, indent=1), character for character
        output = "\n"
        flagged = _flagged(document)
    else:
        flagged = output.count("zero not proven)")
    sys.stdout.write(output)
    if flagged:  # docs/zeros.md: a decision out of reach is printed flagged, never as a proven 0
        print(f"symnurbs: warning: {flagged} value(s) could not be proven zero or nonzero; they are written "
              "with the digits their proven bound allows, flagged 'zero not proven'", file=sys.stderr)
    return 0


def _run_thesis(args) -> int:
    if args.report or args.format:
        from ..checking.report import run

        return run(args)
    d = args.digits
    matrix_places, table_places = min(d, 3), min(d, 4)  # fixed decimal places, as the thesis prints (3.5) and Table 1
    curves = thesis.curves()
    uniform = curves["uniform"]
    out = [
        "The thesis example (chapter 3): a simple clamped interpolating NURBS curve of degree 3",
        "through 9 points, uniform knot vector, centroid weights.",
        "Notation: exact values as `symnurbs check` reads them (^ for powers).  A value that is not",
        f"rational is marked ≈ and given as a certified decimal ({d} significant digits, correctly",
        "rounded, every digit proven); the weights have their exact form beside it.",
        f"Tables: the collocation matrices (3.5) at {matrix_places} decimal places, Table 1 at {table_places}, every digit proven;",
        f"an integer there is exact: 0 is an exact zero, 0.{'0' * matrix_places} a nonzero entry that rounds to it.",
        "",
        "Data points:",
        "  " + ", ".join(f"{sub('Q', i)} = {text.point(q, d)}" for i, q in enumerate(uniform.points)),
        "",
        "3.1 Parameter vectors (eq. (15)–(17))",
    ]
    labels = {"uniform": "H_u", "chord": "H_t", "centripetal": "H_d"}
    for name, curve in curves.items():
        out.append(f"  {labels[name]} ({name}) {vector_relation(curve.parameters, d)}")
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
            out.append(f"  {sub('N', f.index, k)}(u) = " + ("; ".join(pieces) if pieces else "0 on ⟨0, 1⟩"))
    out += [
        "",
        "3.4 Centroid and centroid weights (eq. (13)–(14))",
        f"  T = {text.point(uniform.centroid, d)}",
    ]
    for i, w in enumerate(uniform.weights):
        out.append(f"  {sub('w', i)} = {text.exact(w)} ≈ {text.show(w, d)}")
    p = uniform.degree
    out += ["", f"3.5 Collocation matrices: row i holds R_{{j,{p}}}(h_i) for the basis functions j = 0..{len(uniform.points) - 1}"]
    for name, curve in curves.items():
        n = len(curve.points)
        out += [f"  {name} parametrization:",
                text.labelled_matrix(curve.rational_matrix, matrix_places, [sub("h", r) for r in range(n)],
                                     [sub("R", j, p) for j in range(n)], corner="i \\ j")]
    out += ["", f"Table 1: control points P_i = [x; y] ({table_places} decimal places; the exact values of the "
                "uniform column: symnurbs interpolate thesis --exact)"]
    cells = [[text.fixed_point(c.control_points[i], table_places) for c in curves.values()]
             for i in range(len(uniform.points))]
    out.append(notation.matrix(cells, [sub("P", i) for i in range(len(uniform.points))], list(curves), indent=2))
    out += ["", "3.6 Coordinate functions x(u), y(u) of the uniform-parameter curve (eq. (20)–(21))"]
    out += coordinate_lines(uniform, d)
    out.append("")
    sys.stdout.write("\n".join(out))
    return 0


def _flagged(document) -> int:
    """How many numbers of a JSON document are flagged ``zero_not_proven``."""
    if isinstance(document, dict):
        return int(document.get("zero_not_proven") is True) + sum(_flagged(v) for v in document.values())
    if isinstance(document, list):
        return sum(_flagged(v) for v in document)
    return 0


def _indent(block: str, spaces: int) -> str:
    return "\n".join(" " * spaces + line for line in block.splitlines())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
