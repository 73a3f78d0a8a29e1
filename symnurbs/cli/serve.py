"""``symnurbs serve``: the interactive explorer in the browser; ``symnurbs page``: the
explorer of one fixed data set as one self-contained HTML file.

    symnurbs serve [thesis|FILE] [--port N] [--host H] [--open] [--budget S]
    symnurbs page [thesis|FILE] -o PAGE.html [--degree P] [--param M] [--knots M] [--weights M]

By default at http://127.0.0.1:8765/ (printed on start); Ctrl-C stops it.  A port
in use, or a bad starting file, prints one line on stderr and exits 2.
"""

from __future__ import annotations

import sys

from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..web.server import DEFAULT_HOST, DEFAULT_PORT, serve
from ..web.sources import Source
from .args import int_in_range

__all__ = ["add_parser"]

_PORT = int_in_range("port", 0, 65535)
_BUDGET = int_in_range("budget", 1, 3600)


def add_parser(commands) -> None:
    p = commands.add_parser(
        "serve",
        help="the interactive explorer in the browser: drag points, watch the curve, basis and formulas",
        description="Serve the explorer, a local web app: drag, add, remove and type data points; choose degree, "
        "parametrization, knots and weights; see the curve, control polygon, basis functions, curvature comb, the "
        "nine methods with their metrics, and the exact formulas typeset (KaTeX, shipped with symnurbs). "
        "Needs the extra 'web' (Starlette, uvicorn).",
    )
    p.add_argument("source", nargs="?", default="thesis", metavar="SOURCE",
                   help="starting data: 'thesis' (default) or a CSV or JSON file of points")
    p.add_argument("--port", type=_PORT, default=DEFAULT_PORT, help=f"port (default {DEFAULT_PORT}; 0: any free port)")
    p.add_argument("--host", default=DEFAULT_HOST,
                   help=f"address to listen on (default {DEFAULT_HOST}, this machine only; another one warns)")
    p.add_argument("--open", action="store_true", help="open the page in the default browser")
    p.add_argument("--budget", type=_BUDGET, default=30, help="seconds one computation may take (default 30)")
    p.set_defaults(run=_run)

    p = commands.add_parser(
        "page",
        help="write the explorer of one data set as one self-contained HTML file (no server, no network)",
        description="Write one HTML file with the curve, control polygon, basis functions, the exact panel of "
        "every span and the derivation of every quantity it names, KaTeX inlined: for a course website or a "
        "learning-management system. Hovering evaluates C(u) by the module of 'symnurbs export --to js'.",
    )
    p.add_argument("source", nargs="?", default="thesis", metavar="SOURCE",
                   help="'thesis' (default) or a CSV or JSON file of points")
    p.add_argument("-o", "--output", required=True, metavar="PAGE.html", help="the HTML file to write")
    p.add_argument("--degree", type=int, default=3, help="degree p (default 3)")
    p.add_argument("--param", choices=PARAMETRIZATIONS, default="uniform", help="parametrization (default uniform)")
    p.add_argument("--knots", choices=KNOT_METHODS, default="uniform", help="knot vector (default uniform)")
    p.add_argument("--weights", choices=WEIGHTINGS, default="centroid", help="weights (default centroid)")
    p.set_defaults(run=_run_page)


def _run_page(args) -> int:
    from ..web.page import write_page

    source = Source.thesis() if args.source == "thesis" else Source.from_file(args.source)
    size = write_page(args.output, source, degree=args.degree, parametrization=args.param, knots=args.knots,
                      weights=args.weights)
    print(f"wrote {args.output} ({size:,} bytes)", file=sys.stderr)
    return 0


def _run(args) -> int:
    source = None if args.source == "thesis" else Source.from_file(args.source)
    return serve(source, host=args.host, port=args.port, open_browser=args.open, budget=args.budget)
