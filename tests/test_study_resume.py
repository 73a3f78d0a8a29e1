"""symnurbs study killed with SIGKILL to its whole process group (the command and its
Dask workers) after some rows, then resumed: every row exactly once, equal to an
uninterrupted run's (docs/study.md, "Nothing lost")."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from symnurbs.study.corpora import open_corpus
from symnurbs.study.results import Results
from symnurbs.study.runner import StudyOptions, run_study

pytest.importorskip("dask.distributed", reason="symnurbs study needs the 'study' extra")

METHODS = (1, 6)
TASKS = 8


def _rows_written(path) -> int:
    if not path.exists():
        return 0
    try:
        with sqlite3.connect(str(path), timeout=5) as connection:
            return connection.execute("SELECT COUNT(*) FROM results").fetchone()[0]
    except sqlite3.OperationalError:  # the table is not made yet
        return 0


def _alive_in_group(group: int) -> list[int]:
    """The processes of a process group that are not zombies (Linux /proc)."""
    alive = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[2]) == group and fields[0] != "Z":
                alive.append(int(entry))
    return alive


def _comparable(rows):
    return [{k: v for k, v in r.items() if k != "seconds"} for r in rows]


def test_killed_with_sigkill_and_resumed_every_row_once_as_an_uninterrupted_run(tmp_path):
    folder = tmp_path / "corpus"
    folder.mkdir()
    for k in range(TASKS):
        (folder / f"shape{k}.csv").write_text(f"0,0\n1,{k + 1}\n3,3\n4,{k % 3}\n")
    reference = tmp_path / "reference.sqlite"
    with Results(reference, create=True) as results:
        run_study(open_corpus(str(folder)), results, StudyOptions(METHODS, (2,), ("unit",)), workers=0)
        expected = results.rows()
    assert len(expected) == TASKS * len(METHODS)

    out = tmp_path / "killed.sqlite"
    command = [sys.executable, "-m", "symnurbs", "study", str(folder), "--out", str(out), "--methods", "1,6",
               "--degrees", "2", "--weights", "unit", "--workers", "2"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    while process.poll() is None and _rows_written(out) < len(METHODS):
        time.sleep(0.02)
    assert process.poll() is None, process.stderr.read().decode()  # still running: some rows, not all
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    for _ in range(100):  # SIGKILLed processes take a moment to go on a loaded machine
        if not _alive_in_group(process.pid):
            break
        time.sleep(0.05)
    assert _alive_in_group(process.pid) == []  # the Dask workers went with it
    partial = _rows_written(out)
    assert 0 < partial < len(expected) and partial % len(METHODS) == 0  # whole tasks only

    again = subprocess.run(command, capture_output=True, text=True)
    assert again.returncode == 2 and "add --resume" in again.stderr
    resumed = subprocess.run(command + ["--resume"], capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    assert f"{len(expected) - partial} new rows" in resumed.stderr
    with Results(out) as results:
        rows = results.rows()
    keys = [(r["dataset"], r["method"], r["degree"], r["weights"]) for r in rows]
    assert len(keys) == len(set(keys)) == len(expected)
    assert _comparable(rows) == _comparable(expected)
    nothing = subprocess.run(command + ["--resume", "--workers", "0"], capture_output=True, text=True)
    assert nothing.returncode == 0 and "0 new rows from 0 tasks" in nothing.stderr
