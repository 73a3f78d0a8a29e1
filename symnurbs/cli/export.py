"""``symnurbs export``: the curve for use elsewhere -- CAD files, other libraries'
formats, source code, drawings.

    symnurbs export SOURCE --to FORMAT [-o FILE] [--name NAME]
                    [--degree P] [--param M] [--knots M] [--weights M]
                    [--samples N] [--polygons]

SOURCE is ``thesis`` (the thesis's chapter-3 data points), a CSV or JSON file of
points, or ``-`` for standard input.  Without ``-o`` the output goes to standard
output (the binary ``3dm`` too).
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..construction import thesis
from ..construction.build import interpolate
from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..errors import InputError
from ..io.data_files import read_points
from ..io.export.drawing import MAX_SAMPLES
from ..io.export.formats import FORMATS, export_measured, loss_message
from .args import int_in_range

__all__ = ["add_parser"]

_SAMPLES = int_in_range("samples", 2, MAX_SAMPLES)


def add_parser(commands) -> None:
    formats = "; ".join(f"{f.name}: {f.description}" + (f" [extra {f.extra}]" if f.extra else "") for f in FORMATS.values())
    p = commands.add_parser(
        "export",
        help="write the curve as a CAD file (3dm, dxf), geomdl JSON, code (c, js, glsl, python), svg or csv",
        description="Interpolate the points and write the curve for use elsewhere. SOURCE is 'thesis' "
        "(the thesis's data points), a CSV or JSON file of points, or '-' for standard input "
        f"(write ./thesis for a file of that name). Formats: {formats}.",
    )
    p.add_argument("source", metavar="SOURCE", help="'thesis', a CSV or JSON file of points, or -")
    p.add_argument("--to", required=True, choices=tuple(FORMATS), metavar="FORMAT",
                   help="output format: " + ", ".join(FORMATS))
    p.add_argument("-o", "--output", default="-", metavar="FILE", help="output file (default: standard output)")
    p.add_argument("--name", default="curve",
                   help="name of the generated function (NAME_eval), object or layer (default curve)")
    p.add_argument("--degree", type=int, default=3, help="degree p (default 3)")
    p.add_argument("--param", choices=PARAMETRIZATIONS, default="uniform", help="parametrization (default uniform)")
    p.add_argument("--knots", choices=KNOT_METHODS, default="uniform", help="knot vector (default uniform)")
    p.add_argument("--weights", choices=WEIGHTINGS, default="centroid", help="weights (default centroid)")
    p.add_argument("--samples", type=_SAMPLES, default=101, help="csv: number of rows (default 101)")
    p.add_argument("--polygons", action="store_true", help="svg: draw the data and control polygons too")
    p.add_argument("--strict", action="store_true",
                   help="refuse (exit 2) instead of warning when the export's measured floating-point error exceeds "
                   "1e-9 of the data's size (1e-5 for GLSL's single precision)")
    p.set_defaults(run=_run)


def _run(args) -> int:
    rows = thesis.POINTS if args.source == "thesis" else read_points(args.source, stdin=sys.stdin)
    curve = interpolate(rows, args.degree, parametrization=args.param, knots=args.knots, weights=args.weights)
    out, measured = export_measured(curve, args.to, name=args.name, samples=args.samples, polygons=args.polygons,
                                    strict=args.strict)
    _write(args.output, out)
    if measured is not None and not measured.ok:
        print(f"symnurbs: warning: {loss_message(args.to, measured)}", file=sys.stderr)
    return 0


def _write(output: str, content: str | bytes) -> None:
    data = content.encode("utf-8") if isinstance(content, str) else content
    if output == "-":
        sys.stdout.flush()
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return
    try:
        Path(output).write_bytes(data)
    except OSError as error:
        raise InputError(f"cannot write {output!r}: {error.strerror or error}") from None
