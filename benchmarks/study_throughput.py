"""Throughput of ``symnurbs study``: data set × method per second with 1 and 2 Dask workers.

    python -m benchmarks.study_throughput [--corpus random:8:1] [--rounds 2] [--degree 3] [--sessions] [--json FILE]

The same corpus is studied with a LocalCluster of 1 worker and of 2 workers,
alternately (1, 2, 1, 2, ...), each time into a fresh results file, so that a
load that comes and goes on a shared machine falls on both alike.  Each pass is
timed from the first task submitted to the last row written (the cluster is
started, and the workers have imported symnurbs, before the clock starts).
Printed: rows per second per pass, the ratio 2 workers / 1 worker per round and
over all, the CPU seconds the workers spent per row and the share of their cores
they got (a loaded machine gives less than 100 %), the load average before and
after, and the core-hours 10^6 data sets would need at the measured CPU cost.

On a Linux kernel with autogroup scheduling (``/proc/sys/kernel/sched_autogroup_enabled``
is 1) a LocalCluster's workers share the CPU share of the one session they are in,
so on a machine loaded by other sessions a second worker adds no CPU; ``--sessions``
starts each worker with ``dask worker`` in a session of its own, as on a cluster
where each worker is a machine's own process.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def _cpu_seconds() -> float:
    """User + system CPU time of the calling process (run on each worker)."""
    import resource

    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def _pass(corpus, options, workers: int, sessions: bool) -> dict:
    """One pass on a fresh cluster of ``workers`` processes, started before the clock:
    a LocalCluster, or (``sessions``) a scheduler with ``dask worker`` processes each in
    a session of its own."""
    from dask.distributed import Client, LocalCluster

    from symnurbs.study.results import Results
    from symnurbs.study.runner import run_study

    cluster = LocalCluster(n_workers=0 if sessions else workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0", silence_logs=50)
    dask = str(Path(sys.executable).with_name("dask"))
    spawned = [subprocess.Popen([dask, "worker", cluster.scheduler_address, "--nthreads", "1", "--nworkers", "1",
                                 "--dashboard-address", "127.0.0.1:0"], start_new_session=True,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
               for _ in range(workers if sessions else 0)]
    try:
        with Client(cluster) as client:
            client.wait_for_workers(workers, timeout=300)
            client.run(lambda: __import__("symnurbs.study.tasks"))  # imports are not the study's work
            cpu_before = sum(client.run(_cpu_seconds).values())
            with tempfile.TemporaryDirectory() as folder:
                with Results(Path(folder) / "r.sqlite", create=True) as results:
                    started = time.perf_counter()
                    summary = run_study(corpus, results, options, scheduler=cluster.scheduler_address)
                    wall = time.perf_counter() - started
                    rows = results.rows()
            cpu = sum(client.run(_cpu_seconds).values()) - cpu_before
    finally:
        for process in spawned:
            process.terminate()
        for process in spawned:
            process.wait()
        cluster.close()
    inside = sum(r["seconds"] for r in rows)
    return {"workers": workers, "rows": len(rows), "seconds": wall, "rows_per_second": len(rows) / wall,
            "seconds_per_row_in_worker": inside / len(rows), "cpu_seconds_per_row": cpu / len(rows),
            "cpu_share": cpu / (wall * workers), "ok": sum(r["status"] == "ok" for r in rows),
            "tasks": summary["tasks"]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", default="random:8:1")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--degree", type=int, default=3)
    parser.add_argument("--json", help="also write the measurements to FILE")
    parser.add_argument("--sessions", action="store_true",
                        help="each worker a 'dask worker' process in a session of its own (a kernel with "
                        "autogroup scheduling gives one session one share of the CPU, whatever its processes)")
    args = parser.parse_args(argv)
    from symnurbs.study.corpora import open_corpus
    from symnurbs.study.runner import StudyOptions

    corpus = open_corpus(args.corpus)
    options = StudyOptions(tuple(range(1, 10)), (args.degree,), ("centroid",))
    load_before = os.getloadavg()
    passes = []
    for _ in range(args.rounds):
        for workers in (1, 2):
            result = _pass(corpus, options, workers, args.sessions)
            passes.append(result)
            print(f"{workers} worker(s): {result['rows']} rows in {result['seconds']:.1f} s = "
                  f"{result['rows_per_second']:.3f} data set x method per second; "
                  f"{result['cpu_seconds_per_row']:.2f} CPU s per row, the workers got "
                  f"{100 * result['cpu_share']:.0f} % of their cores; load average now {os.getloadavg()[0]:.1f}",
                  flush=True)
    load_after = os.getloadavg()
    one = [p for p in passes if p["workers"] == 1]
    two = [p for p in passes if p["workers"] == 2]
    ratios = [b["rows_per_second"] / a["rows_per_second"] for a, b in zip(one, two)]
    total = sum(p["rows"] for p in two) / sum(p["seconds"] for p in two) / (
        sum(p["rows"] for p in one) / sum(p["seconds"] for p in one))
    per_row = sum(p["cpu_seconds_per_row"] * p["rows"] for p in passes) / sum(p["rows"] for p in passes)
    out = {"corpus": args.corpus, "degree": args.degree, "sessions": args.sessions, "cpu_count": os.cpu_count(),
           "load_average_before": load_before, "load_average_after": load_after, "passes": passes,
           "ratio_per_round": ratios, "ratio": total, "cpu_seconds_per_row": per_row,
           "core_hours_for_a_million_data_sets": per_row * 9 * 1e6 / 3600}
    print(f"2 workers / 1 worker: {total:.2f}x (per round: {', '.join(f'{r:.2f}' for r in ratios)}); "
          f"load average {load_before[0]:.1f} before, {load_after[0]:.1f} after, {os.cpu_count()} cores")
    print(f"{per_row:.2f} CPU s per data set x method; 10^6 data sets x 9 methods "
          f"= {out['core_hours_for_a_million_data_sets']:.0f} core-hours")
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
