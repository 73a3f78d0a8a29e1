"""Running a study: the missing tasks of a corpus, on Dask or in this process.

A task is one data set × all chosen methods at one (degree, weights)
(:func:`symnurbs.study.tasks.run_task`), so a slow data set holds back no other.
By default the tasks run on a ``dask.distributed.LocalCluster`` of one worker
process per core (one thread each: the work is pure Python); ``scheduler`` sends
them to an existing Dask cluster instead, unchanged.  ``workers=0`` runs them in
this process, without Dask.

At most :data:`WINDOW` tasks per worker are in flight, so a corpus of 10^6 data
sets is never submitted at once.  Each finished task's rows are written at once
(:meth:`symnurbs.study.results.Results.write`); a resumed study submits only the
tasks whose rows are not all there.  A task whose worker died every time Dask
retried it is written with the status ``worker died`` and the study goes on.
"""

from __future__ import annotations

import itertools
import json
import os
import signal
import sys
from dataclasses import dataclass
from typing import Callable, Iterator, Sequence

from ..errors import InputError, MissingDependencyError
from .corpora import Corpus
from .results import Results
from .tasks import run_task

__all__ = ["StudyOptions", "run_study", "pending_tasks", "WINDOW"]

#: Tasks in flight per worker.
WINDOW = 4


@dataclass(frozen=True)
class StudyOptions:
    methods: tuple[int, ...]
    degrees: tuple[int, ...]
    weights: tuple[str, ...]

    def to_json(self, corpus: str) -> str:
        return json.dumps({"corpus": corpus, "methods": list(self.methods), "degrees": list(self.degrees),
                           "weights": list(self.weights)}, sort_keys=True)


def pending_tasks(corpus: Corpus, options: StudyOptions, done: set[tuple]) -> list[tuple]:
    """The (data set, degree, weights) triples of ``corpus`` with a row missing."""
    todo = []
    for degree, weights in itertools.product(options.degrees, options.weights):
        for dataset in corpus:
            if any((dataset.name, m, degree, weights) not in done for m in options.methods):
                todo.append((dataset, degree, weights))
    return todo


def run_study(corpus: Corpus, results: Results, options: StudyOptions, *, workers: int | None = None,
              scheduler: str | None = None, progress: Callable[[int], None] | None = None) -> dict:
    """Run the missing tasks of ``corpus`` into ``results``; ``progress(n)`` is called
    with the rows of each finished task.  Returns {tasks, rows, workers}."""
    done = results.done()
    todo = pending_tasks(corpus, options, done)
    payload = options.to_json(corpus.spec)

    def arguments(task):
        dataset, degree, weights = task
        methods = tuple(m for m in options.methods if (dataset.name, m, degree, weights) not in done)
        return dataset.name, dataset.points, dataset.error, degree, weights, methods, payload

    written = 0

    def finish(rows):
        nonlocal written
        written += results.write(rows)
        if progress is not None:
            progress(len(rows))

    if not todo:
        return {"tasks": 0, "rows": 0, "workers": 0}
    if workers == 0 and scheduler is None:
        for task in todo:
            finish(run_task(*arguments(task)))
        return {"tasks": len(todo), "rows": written, "workers": 0}
    with _client(workers, scheduler) as client:
        count = len(client.scheduler_info(n_workers=-1)["workers"]) or 1
        for task, outcome in _dask_map(client, (arguments(t) for t in todo), WINDOW * count):
            finish(outcome if isinstance(outcome, list) else _died(task, outcome))
    return {"tasks": len(todo), "rows": written, "workers": count}


def _died(arguments: tuple, error: BaseException) -> list[dict]:
    """The rows of a task whose worker died (or that Dask could not run)."""
    name, points, _, degree, weights, methods, payload = arguments
    rows = run_task(name, None, f"{type(error).__name__}: {error}", degree, weights, methods, payload)
    for row in rows:
        row["status"] = "worker died" if type(error).__name__ == "KilledWorker" else f"error: {type(error).__name__}"
        row["points"] = None if points is None else len(points)
    return rows


def _dask_map(client, tasks: Iterator[tuple], window: int):
    """(arguments, rows or the exception) for each task, as they finish, with at
    most ``window`` in flight."""
    from dask.distributed import as_completed

    pending = {}
    queue = iter(tasks)

    def submit():
        for arguments in queue:
            future = client.submit(run_task, *arguments, pure=False)
            pending[future] = arguments
            return future
        return None

    first = [f for f in (submit() for _ in range(window)) if f is not None]
    finished = as_completed(first)
    for future in finished:
        arguments = pending.pop(future)
        try:
            outcome = future.result()
        except Exception as error:  # noqa: BLE001  KilledWorker and the like: a row, not a crash
            outcome = error
        future.release()
        yield arguments, outcome
        following = submit()
        if following is not None:
            finished.add(following)


class _client:
    """A dask.distributed Client on a new LocalCluster, or on ``scheduler``."""

    def __init__(self, workers: int | None, scheduler: str | None):
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise MissingDependencyError("a study on Dask needs dask.distributed: pip install 'symnurbs[study]' "
                                         "(or run it in this process with --workers 0)") from None
        self.cluster = None
        if scheduler is not None:
            try:
                self.client = Client(scheduler, timeout="20s")
            except (OSError, TimeoutError) as error:
                raise InputError(f"cannot reach the Dask scheduler {scheduler!r}: {error}") from None
        else:
            n = workers if workers is not None else (os.cpu_count() or 1)
            # The worker processes inherit an ignored SIGINT: Ctrl-C on a terminal reaches
            # the whole process group, and only this process should answer it (by closing
            # the cluster), not every worker with a traceback.
            handler = signal.signal(signal.SIGINT, signal.SIG_IGN)
            try:
                self.cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                            dashboard_address=":0", silence_logs=50)
            finally:
                signal.signal(signal.SIGINT, handler)
            self.client = Client(self.cluster)

    def __enter__(self):
        return self.client

    def __exit__(self, *exc):
        try:
            self.client.close()
            if self.cluster is not None:
                self.cluster.close()
        except Exception:  # noqa: BLE001  closing after Ctrl-C may find the cluster half gone
            print("symnurbs: the Dask cluster did not close cleanly", file=sys.stderr)


def progress_bar(total: int, initial: int = 0, enabled: bool | None = None):
    """A tqdm bar of rows (data set × method) with the rate and the time left, on a
    terminal and where tqdm is installed; otherwise a function doing nothing."""
    if enabled is None:
        enabled = sys.stderr.isatty()
    if not enabled:
        return None, lambda: None
    try:
        from tqdm import tqdm
    except ImportError:
        return None, lambda: None
    bar = tqdm(total=total, initial=initial, unit="fit", desc="data set x method", smoothing=0.05)
    return bar.update, bar.close


def describe(options: StudyOptions) -> Sequence[str]:
    return [f"methods {','.join(map(str, options.methods))}", f"degrees {','.join(map(str, options.degrees))}",
            f"weights {','.join(options.weights)}"]
