"""Throughput of ``symnurbs study``: data set × method per second with 1 and 2 Dask workers.

    python -m benchmarks.study_throughput [--corpus random:8:1] [--rounds 2] [--degree 3] [--json FILE]

The same corpus is studied with a LocalCluster of 1 worker and of 2 workers,
alternately (1, 2, 1, 2, ...), each time into a fresh results file, so that a
load that comes and goes on a shared machine falls on both alike.  Each pass is
timed from the first task submitted to the last row written (the cluster's start
is timed apart).  Printed: rows per second per pass, the ratio 2 workers / 1
worker per round and over all, the mean per-row time inside the workers, the
load average before and after, and what 10^6 data sets would need.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path


def _pass(corpus, options, workers: int) -> dict:
    from symnurbs.study.results import Results
    from symnurbs.study.runner import run_study

    with tempfile.TemporaryDirectory() as folder:
        with Results(Path(folder) / "r.sqlite", create=True) as results:
            started = time.perf_counter()
            summary = run_study(corpus, results, options, workers=workers)
            wall = time.perf_counter() - started
            rows = results.rows()
    inside = sum(r["seconds"] for r in rows)
    return {"workers": workers, "rows": len(rows), "seconds": wall, "rows_per_second": len(rows) / wall,
            "seconds_per_row_in_worker": inside / len(rows), "ok": sum(r["status"] == "ok" for r in rows),
            "tasks": summary["tasks"]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", default="random:8:1")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--degree", type=int, default=3)
    parser.add_argument("--json", help="also write the measurements to FILE")
    args = parser.parse_args(argv)
    from symnurbs.study.corpora import open_corpus
    from symnurbs.study.runner import StudyOptions

    corpus = open_corpus(args.corpus)
    options = StudyOptions(tuple(range(1, 10)), (args.degree,), ("centroid",))
    load_before = os.getloadavg()
    passes = []
    for _ in range(args.rounds):
        for workers in (1, 2):
            started = time.perf_counter()
            result = _pass(corpus, options, workers)
            result["with_cluster_start"] = time.perf_counter() - started
            passes.append(result)
            print(f"{workers} worker(s): {result['rows']} rows in {result['seconds']:.1f} s = "
                  f"{result['rows_per_second']:.3f} data set x method per second "
                  f"(cluster start included: {result['with_cluster_start']:.1f} s; "
                  f"{result['seconds_per_row_in_worker']:.2f} s per row inside a worker); "
                  f"load average now {os.getloadavg()[0]:.1f}", flush=True)
    load_after = os.getloadavg()
    one = [p for p in passes if p["workers"] == 1]
    two = [p for p in passes if p["workers"] == 2]
    ratios = [b["rows_per_second"] / a["rows_per_second"] for a, b in zip(one, two)]
    total = sum(p["rows"] for p in two) / sum(p["seconds"] for p in two) / (
        sum(p["rows"] for p in one) / sum(p["seconds"] for p in one))
    per_row = sum(p["seconds"] for p in one) / sum(p["rows"] for p in one)  # one worker: wall per row
    out = {"corpus": args.corpus, "degree": args.degree, "cpu_count": os.cpu_count(),
           "load_average_before": load_before, "load_average_after": load_after, "passes": passes,
           "ratio_per_round": ratios, "ratio": total, "seconds_per_row_one_worker": per_row,
           "core_hours_for_a_million_data_sets": per_row * 9 * 1e6 / 3600}
    print(f"2 workers / 1 worker: {total:.2f}x (per round: {', '.join(f'{r:.2f}' for r in ratios)}); "
          f"load average {load_before[0]:.1f} before, {load_after[0]:.1f} after, {os.cpu_count()} cores")
    print(f"one worker: {per_row:.2f} s per data set x method under this load; 10^6 data sets x 9 methods "
          f"= {out['core_hours_for_a_million_data_sets']:.0f} worker-hours")
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
