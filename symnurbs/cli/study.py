"""``symnurbs study``: the nine methods compared over a corpus of data sets (chapter 4 at scale).

    symnurbs study CORPUS [--out RESULTS] [--methods 1,4,6,9] [--degrees 2,3] [--weights centroid,unit]
                          [--resume] [--workers N | --scheduler tcp://HOST:8786] [--report DIR]
                          [--limit N | --sample N [--seed S]] [--max-points M] [--corpus-info]

See docs/study.md.
"""

from __future__ import annotations

import json
import random
import shlex
import sys
from pathlib import Path

from ..construction.weights import WEIGHTINGS
from ..errors import InputError
from ..study.corpora import Corpus, corpus_info, open_corpus
from ..study.report import render_markdown, study_report, write_report
from ..study.results import Results
from ..study.runner import StudyOptions, progress_bar, run_study
from ..study.tasks import ALL_METHODS
from ..version import __version__
from .args import int_in_range

__all__ = ["add_parser", "run"]


def add_parser(commands) -> None:
    p = commands.add_parser(
        "study",
        help="the nine methods of Table 2 over a corpus of data sets: ranks, tests, figures (Dask, resumable)",
        description="Run the methods over every data set of CORPUS (a folder of CSV/JSON files, a file, "
        "'glyphs[:FONT]' for a font's glyph outlines, or 'random:N[:SEED]'), measure each as "
        "'symnurbs compare' does, write one row per (data set, method, degree, weights) to an SQLite "
        "file as tasks finish, and report mean ranks, win rates, Friedman and Nemenyi tests and the "
        "thesis's grouping tested. See docs/study.md.",
    )
    p.add_argument("corpus", metavar="CORPUS", help="folder, file, glyphs[:FONT] or random:N[:SEED]")
    p.add_argument("--out", default="study.sqlite", help="the results file (SQLite; default study.sqlite)")
    p.add_argument("--methods", type=_methods, default=ALL_METHODS, help="methods of Table 2, e.g. 1,4,6,9 (default all)")
    p.add_argument("--degrees", type=_degrees, default=(3,), help="degrees, e.g. 2,3 (default 3)")
    p.add_argument("--weights", type=_weights, default=("centroid",), help="weightings, e.g. centroid,unit (default centroid)")
    p.add_argument("--resume", action="store_true", help="go on with an existing results file: only missing rows are computed")
    p.add_argument("--workers", type=int_in_range("--workers", 0, 4096), default=None,
                   help="worker processes of the local Dask cluster (default one per core; 0: no Dask, this process)")
    p.add_argument("--scheduler", metavar="URL", help="an existing Dask scheduler, e.g. tcp://HOST:8786")
    p.add_argument("--report", metavar="DIR", help="also write report.md, report.json and PNG figures into DIR")
    p.add_argument("--limit", type=int_in_range("--limit", 1, 10**9), help="only the first N data sets")
    p.add_argument("--sample", type=int_in_range("--sample", 1, 10**9), help="only N data sets drawn at random (--seed)")
    p.add_argument("--seed", type=int, default=0, help="seed of --sample and of the bootstrap (default 0)")
    p.add_argument("--max-points", type=int_in_range("--max-points", 1, 10**9),
                   help="only data sets of at most M points (applied before --limit/--sample)")
    p.add_argument("--corpus-info", action="store_true", help="say what the corpus holds (as JSON) and stop")
    p.add_argument("--progress", action=BooleanOptional, default=None,
                   help="a progress bar (default: on a terminal, where tqdm is installed)")
    p.set_defaults(run=run)


def BooleanOptional(*args, **kwargs):  # argparse's, under a name that reads well above
    import argparse

    return argparse.BooleanOptionalAction(*args, **kwargs)


def _numbers(what: str, text: str, allowed) -> tuple[int, ...]:
    import argparse

    try:
        values = tuple(int(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"{what} must be integers separated by commas, got {text!r}") from None
    bad = [v for v in values if v not in allowed]
    if not values or bad:
        raise argparse.ArgumentTypeError(f"{what} must be among {allowed.start}..{allowed.stop - 1}, got {text!r}")
    return tuple(dict.fromkeys(values))


def _methods(text: str) -> tuple[int, ...]:
    return ALL_METHODS if text == "all" else _numbers("--methods", text, range(1, 10))


def _degrees(text: str) -> tuple[int, ...]:
    return _numbers("--degrees", text, range(1, 100))


def _weights(text: str) -> tuple[str, ...]:
    import argparse

    values = tuple(dict.fromkeys(w.strip() for w in text.split(",") if w.strip()))
    if not values or any(w not in WEIGHTINGS for w in values):
        raise argparse.ArgumentTypeError(f"--weights must be among {', '.join(WEIGHTINGS)}, got {text!r}")
    return values


def selected(corpus: Corpus, args) -> Corpus:
    """The corpus cut by --max-points, then --limit or --sample (stated in its description)."""
    datasets, notes = list(corpus.datasets), []
    if args.max_points is not None:
        datasets = [d for d in datasets if d.points is None or len(d.points) <= args.max_points]
        notes.append(f"those of at most {args.max_points} points ({len(datasets)})")
    if args.limit is not None and args.sample is not None:
        raise InputError("--limit and --sample both choose data sets; give one")
    if args.limit is not None:
        datasets = datasets[:args.limit]
        notes.append(f"the first {len(datasets)}")
    if args.sample is not None and args.sample < len(datasets):
        keep = set(random.Random(args.seed).sample(range(len(datasets)), args.sample))
        datasets = [d for i, d in enumerate(datasets) if i in keep]
        notes.append(f"{args.sample} drawn at random (seed {args.seed})")
    if not notes:
        return corpus
    return Corpus(corpus.spec, f"{corpus.description}; of them " + ", then ".join(notes), tuple(datasets))


def _workers(n: int) -> str:
    return "no Dask workers" if not n else f"{n} Dask worker{'s' if n > 1 else ''}"


def run(args) -> int:
    if args.scheduler is not None and args.workers is not None:
        raise InputError("--workers sizes a local cluster; with --scheduler the cluster's own workers run the study")
    corpus = selected(open_corpus(args.corpus), args)
    if args.corpus_info:
        json.dump(corpus_info(corpus), sys.stdout, indent=1)
        sys.stdout.write("\n")
        return 0
    options = StudyOptions(args.methods, args.degrees, args.weights)
    with Results(args.out, create=True, resume=args.resume) as results:
        for key, value in (("corpus", corpus.spec), ("description", corpus.description),
                           ("command", "symnurbs study " + shlex.join(sys.argv[2:]) if sys.argv[1:2] == ["study"]
                            else None), ("options", options.to_json(corpus.spec)),
                           ("symnurbs_version", __version__)):
            if value is not None:
                results.set_fact(key, value, replace=True)
        total = len(corpus) * len(options.methods) * len(options.degrees) * len(options.weights)
        before = results.count()
        update, close = progress_bar(total, before, args.progress)
        try:
            summary = run_study(corpus, results, options, workers=args.workers, scheduler=args.scheduler,
                                progress=update)
        except KeyboardInterrupt:
            close()
            print(f"symnurbs: interrupted; {results.count()} rows are in {args.out}: "
                  "run the same command with --resume to go on", file=sys.stderr)
            return 130
        close()
        print(f"symnurbs: {summary['rows']} new rows from {summary['tasks']} tasks "
              f"({_workers(summary['workers'])}); {results.count()} rows in {args.out}", file=sys.stderr)
        names = {d.name for d in corpus}
        rows = [r for r in results.rows() if r["dataset"] in names and r["method"] in options.methods
                and r["degree"] in options.degrees and r["weights"] in options.weights]
        report = study_report(rows, results.facts(), seed=args.seed)
    sys.stdout.write(render_markdown(report))
    if args.report:
        for path in write_report(report, Path(args.report)):
            print(f"wrote {path}", file=sys.stderr)
    return 0
