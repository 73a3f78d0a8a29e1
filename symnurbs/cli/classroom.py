"""``symnurbs exercise``, ``symnurbs check-solution`` and ``symnurbs grade``: the classroom loop.

    symnurbs exercise [--seed S] [--variants N] [--tasks T,T,...] [--points K] [--degree P]
                      [--param M] [--knots M] [--weights M] [--digits D] [--key]
                      [--format latex|markdown|json|moodle-xml] [--decimals D]
    symnurbs check-solution FILE [--format text|markdown|latex|html|json]
                      [--data FILE --degree P --param M --knots M --weights M | --key KEY.json --variant ID]
    symnurbs grade KEY.json ANSWERS.csv [--format markdown|csv|html|json] [--tolerance ID=exact|printed|d]

Bad input prints one line on stderr and exits 2.  ``check-solution`` exits 0 when every
claim is right, 1 otherwise; ``grade`` exits 0.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..checking.quantities import Construction
from ..classroom import (
    TASKS, check_solution, exercise_json, grade, load_key, make_exercise, moodle_xml, render_class, render_solution,
    sheet_latex, sheet_markdown,
)
from ..classroom.annotate import FORMATS as SOLUTION_FORMATS
from ..classroom.reports import FORMATS as CLASS_FORMATS
from ..construction import thesis
from ..construction.knots import KNOT_METHODS
from ..construction.parameters import PARAMETRIZATIONS
from ..construction.weights import WEIGHTINGS
from ..errors import ClassroomError, InputError
from ..io.data_files import read_points
from .args import int_in_range

__all__ = ["add_parser"]


def add_parser(commands) -> None:
    p = commands.add_parser("exercise", help="an exercise set with hand-friendly numbers (sheet, key, JSON, Moodle)",
                            description="Variants of hand-friendly data (integer chords, square-root chords or "
                            "centroid weights where the methods need them), the quantities asked, and the key.")
    p.add_argument("--seed", type=int, default=1, help="the set's seed (default 1)")
    p.add_argument("--variants", type=int_in_range("variants", 1, 500), default=1, help="variants, one per student")
    p.add_argument("--tasks", default=",".join(TASKS), help=f"comma-separated tasks among {', '.join(TASKS)} (default all)")
    p.add_argument("--points", type=int_in_range("points", 2, 12), default=4, help="data points per variant (default 4)")
    p.add_argument("--degree", type=int_in_range("degree", 1, 6), default=2, help="degree p (default 2)")
    p.add_argument("--param", choices=PARAMETRIZATIONS, default="uniform", help="parametrization (default uniform)")
    p.add_argument("--knots", choices=KNOT_METHODS, default="uniform", help="knot vector (default uniform)")
    p.add_argument("--weights", choices=WEIGHTINGS, default="centroid", help="weights (default centroid)")
    p.add_argument("--digits", type=int_in_range("digits", 1, 12), default=4,
                   help="largest number of digits of any numerator or denominator in the answers (default 4)")
    p.add_argument("--format", choices=("latex", "markdown", "json", "moodle-xml"), default="markdown")
    p.add_argument("--key", action="store_true", help="the solution key (with derivations) instead of the sheet")
    p.add_argument("--decimals", type=int_in_range("decimals", 0, 10), default=4,
                   help="decimals a Moodle answer must be correct to (default 4)")
    p.set_defaults(run=_run_exercise)

    p = commands.add_parser("check-solution", help="check every claim of a worked solution (Markdown, LaTeX, text)",
                            description="Read a worked solution, judge each claim with check's verdicts and "
                            "diagnoses, and write it back annotated with a score.")
    p.add_argument("file", help="the solution (Markdown, LaTeX or plain text), or - for standard input")
    p.add_argument("--format", choices=SOLUTION_FORMATS, default="text")
    p.add_argument("--data", metavar="FILE", help="CSV or JSON file of points, or 'thesis' (default: the data the solution states)")
    p.add_argument("--degree", type=int, default=None, help="degree p with --data (default 3)")
    p.add_argument("--param", choices=PARAMETRIZATIONS, default="uniform")
    p.add_argument("--knots", choices=KNOT_METHODS, default="uniform")
    p.add_argument("--weights", choices=WEIGHTINGS, default="centroid")
    p.add_argument("--key", metavar="KEY.json", help="an exercise key (symnurbs exercise --format json)")
    p.add_argument("--variant", metavar="ID", help="the variant of --key the solution answers")
    p.set_defaults(run=_run_check_solution)

    p = commands.add_parser("grade", help="grade a class's answers (CSV) against an exercise key",
                            description="Per student the score and the diagnosis of each wrong answer; per "
                            "question the right count and the mistakes the class shares.")
    p.add_argument("key", metavar="KEY.json")
    p.add_argument("answers", metavar="ANSWERS.csv")
    p.add_argument("--format", choices=CLASS_FORMATS, default="markdown")
    p.add_argument("--tolerance", action="append", default=[], metavar="ID=exact|printed|d",
                   help="tolerance of one question: exact, printed (default) or d decimals")
    p.set_defaults(run=_run_grade)


def _read_bytes(path: str, what: str) -> bytes:
    if path == "-":
        return sys.stdin.buffer.read()
    try:
        return Path(path).read_bytes()
    except OSError as error:
        raise InputError(f"cannot read {what} {path!r}: {error.strerror}") from None


def _run_exercise(args) -> int:
    tasks = [t.strip() for t in args.tasks.split(",") if t.strip()]
    exercise = make_exercise(args.seed, args.variants, tasks=tasks, points=args.points, degree=args.degree,
                             parametrization=args.param, knots=args.knots, weights=args.weights, digits=args.digits)
    if args.format == "json":
        out = json.dumps(exercise_json(exercise), indent=1, ensure_ascii=False)
    elif args.format == "latex":
        out = sheet_latex(exercise, key=args.key)
    elif args.format == "moodle-xml":
        out = moodle_xml(exercise, args.decimals)
    else:
        out = sheet_markdown(exercise, key=args.key)
    sys.stdout.write(out.rstrip("\n") + "\n")
    return 0


def _key(path: str):
    data = _read_bytes(path, "the key")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ClassroomError(f"the key {path!r} is not UTF-8 text (byte {error.start})") from None
    return load_key(text, source=f"the key {path!r}")


def _run_check_solution(args) -> int:
    data = _read_bytes(args.file, "the solution")
    text = data.decode("utf-8", errors="replace")
    bad_lines = sorted({text.count("\n", 0, k) + 1 for k, ch in enumerate(text) if ch == "\ufffd"})
    construction, source = None, ""
    if args.key is not None or args.variant is not None:
        if args.key is None or args.variant is None:
            raise ClassroomError("--key and --variant go together: the key and the variant the solution answers")
        if args.data is not None:
            raise ClassroomError("give the data by --data or by --key, not both")
        variant = _key(args.key).variant(args.variant)
        construction, source = variant.construction(), f"variant {variant.id} of the key {args.key}"
    elif args.data == "thesis" and (args.degree or 3, args.param, args.knots, args.weights) == (
            3, "uniform", "uniform", "centroid"):
        construction, source = Construction.thesis(), "the thesis's chapter-3 example"
    elif args.data is not None:
        points = thesis.POINTS if args.data == "thesis" else read_points(args.data, stdin=sys.stdin)
        construction = Construction.of(points, args.degree or 3, args.param, args.knots, args.weights)
        source = f"{args.data} (degree {args.degree or 3}, {args.param}, {args.knots} knots, {args.weights} weights)"
    report = check_solution(text, construction, source=source)
    out = render_solution(report, args.format)
    sys.stdout.write(out.rstrip("\n") + "\n")
    if bad_lines:
        print(f"symnurbs: note: bytes that are not UTF-8 on line(s) {', '.join(map(str, bad_lines))} "
              "were read as U+FFFD", file=sys.stderr)
    return 0 if report.score()["wrong"] == 0 and report.score()["not_understood"] == 0 else 1


def _run_grade(args) -> int:
    key = _key(args.key)
    tolerances = {}
    for item in args.tolerance:
        qid, sep, value = item.partition("=")
        if not sep or not qid.strip():
            raise ClassroomError(f"--tolerance takes ID=exact|printed|d, got {item!r}")
        tolerances[qid.strip()] = value.strip()
    result = grade(key, _read_bytes(args.answers, "the answers"), tolerances)
    sys.stdout.write(render_class(result, args.format).rstrip("\n") + "\n")
    for problem in result.problems:
        print(f"symnurbs: note: {problem}", file=sys.stderr)
    return 0
