"""``symnurbs explain``: the derivation of a quantity from the thesis's definitions.

    symnurbs explain ID [--data FILE] [--degree P] [--param M] [--knots M|u_0,...,u_m]
                        [--weights M] [--format text|markdown|latex|json]

ID is any id of ``symnurbs check --list``.  ``--format latex`` writes a fragment for any
amsmath document, its formulas broken to fit a 16 cm line as in ``symnurbs latex
--derivations`` (:mod:`symnurbs.io.latex.derivations`).  The construction is the thesis example
unless ``--data`` gives points; ``--knots u_0,…,u_m --degree p`` alone (no data)
explains the basis functions N_{i,k} of that knot vector.  Bad input prints one
line on stderr and exits 2.
"""

from __future__ import annotations

import sys

from ..checking.explain import FORMATS, explain
from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..errors import InputError, KnotVectorError
from ..io.data_files import read_points
from ..kernel.real import to_fraction

__all__ = ["add_parser", "knots_only", "construction_of"]


def add_parser(commands) -> None:
    p = commands.add_parser(
        "explain",
        help="derive a quantity step by step from the thesis's definitions (any id of check --list)",
        description="The derivation of a quantity (H, U, T, w, N_{i,k}, R_{i,p}, a matrix entry, P_i, x(u)) "
        "from the thesis's definitions, each step with its exact value.",
    )
    p.add_argument("id", help="quantity id, e.g. 'N[4,2]@[1/3,1/2]', 'w[8]' or 'P[chord][1].y'")
    add_construction_options(p, "then no data are needed for N[i,k]")
    p.add_argument("--format", choices=FORMATS, default="text", help="output format (default text)")
    p.set_defaults(run=_run)


def add_construction_options(p, knots_only: str) -> None:
    """--data, --degree, --param, --knots and --weights, which :func:`construction_of`
    reads; ``knots_only`` says what knots alone (no data) allow."""
    p.add_argument("--data", metavar="FILE", help="CSV or JSON file of points (default: the thesis example)")
    p.add_argument("--degree", type=int, default=3, help="degree p (default 3)")
    p.add_argument("--param", choices=PARAMETRIZATIONS, default="uniform", help="parametrization (default uniform)")
    p.add_argument("--knots", default="uniform", metavar="M|u_0,...,u_m",
                   help=f"knot vector: {', '.join(KNOT_METHODS)} (default uniform), or the knots themselves "
                   f"({knots_only})")
    p.add_argument("--weights", choices=WEIGHTINGS, default="centroid", help="weights (default centroid)")


def knots_only(text: str, degree: int):
    """The knots u_0,…,u_m of ``--knots`` (exact numbers), or ``None`` for a method name."""
    if text in KNOT_METHODS:
        return None
    parts = [t for t in text.replace(";", ",").split(",") if t.strip()]
    if len(parts) < 2:
        raise KnotVectorError(f"--knots must be one of {', '.join(KNOT_METHODS)} or a list u_0,...,u_m, got {text!r}")
    try:
        return tuple(to_fraction(t.strip(), what="knot") for t in parts)
    except ValueError as error:
        raise KnotVectorError(f"--knots {text!r}: {error}") from None


def construction_of(args):
    """The construction of the options (``--data``, ``--knots`` as a list, or the thesis)."""
    from ..checking.pieces import knots_construction
    from ..checking.quantities import Construction

    knots = knots_only(args.knots, args.degree)
    if args.data is None:
        if knots is not None:
            return knots_construction(knots, args.degree)
        if (args.degree, args.param, args.knots, args.weights) != (3, "uniform", "uniform", "centroid"):
            return Construction.thesis().evolve(degree=args.degree, parametrization=args.param, knots=args.knots,
                                                weights=args.weights)
        return Construction.thesis()
    points = read_points(args.data, stdin=sys.stdin)
    return Construction.of(points, args.degree, args.param, knots if knots is not None else args.knots, args.weights)


def _run(args) -> int:
    if not args.id.strip():
        raise InputError("give a quantity id such as 'N[4,2]@[1/3,1/2]' (symnurbs check --list shows them all)")
    derivation = explain(args.id, construction_of(args))
    if args.format == "latex":  # fitted to the page as in `symnurbs latex --derivations`
        from ..io.latex.derivations import derivation_latex

        sys.stdout.write(derivation_latex(derivation) + "\n")
    else:
        sys.stdout.write(derivation.render(args.format) + "\n")
    return 0
