"""Progress of long work on standard error, for people at a terminal.

:class:`Progress` shows nothing during the first ``delay`` seconds (2 s: short
work stays silent), then one line, rewritten in place about five times a
second by a background thread: what is being done, the values written so far
out of how many, and the time elapsed::

    symnurbs: certifying and writing values: 1,234 of 5,564 (22 %), 7 s

``SYMNURBS_PROGRESS_DELAY`` (seconds) overrides the delay.  It is silent when the stream is not a terminal (a pipe, a file, a test) or when
asked to be (``--quiet``), and it erases its line when the work ends, so that
the output written to standard output is never mixed with it.  This is the
behaviour of tqdm's ``delay`` and ``disable=None`` (written here rather than
imported: it is 80 lines, and tqdm would be one more dependency for them).
"""

from __future__ import annotations

import os
import sys
import threading
import time
from typing import Iterable, Iterator, TextIO, TypeVar

__all__ = ["Progress", "ticking"]

T = TypeVar("T")


class Progress:
    """A context manager; ``phase(label, total)`` names the current step,
    ``tick(k)`` counts k values of it done."""

    def __init__(self, stream: TextIO | None = None, *, quiet: bool = False, delay: float = 2.0,
                 interval: float = 0.2):
        self.stream = sys.stderr if stream is None else stream
        try:
            terminal = self.stream.isatty()
        except (AttributeError, ValueError):
            terminal = False
        self.enabled = terminal and not quiet
        # SYMNURBS_PROGRESS_DELAY overrides the delay (the tests show the line at once)
        self.delay = float(os.environ.get("SYMNURBS_PROGRESS_DELAY", delay))
        self.interval = interval
        self.label, self.total, self.done = "working", None, 0
        self._start = time.monotonic()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._shown = 0  # length of the line on screen
        self._lock = threading.Lock()

    def __enter__(self) -> Progress:
        if self.enabled:
            self._thread = threading.Thread(target=self._run, name="symnurbs-progress", daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        if self._shown:
            self.stream.write("\r" + " " * self._shown + "\r")
            self.stream.flush()
            self._shown = 0

    def message(self, text: str) -> None:
        """Write a line of its own (a warning) on the stream, above the progress line."""
        with self._lock:
            if self._shown:
                self.stream.write("\r" + " " * self._shown + "\r")
                self._shown = 0
            self.stream.write(text + "\n")
            self.stream.flush()

    def phase(self, label: str, total: int | None = None) -> None:
        self.label, self.total, self.done = label, total, 0

    def tick(self, count: int = 1) -> None:
        self.done += count

    def line(self) -> str:
        """The line shown now."""
        seconds = time.monotonic() - self._start
        text = f"symnurbs: {self.label}"
        if self.total:
            text += f": {self.done:,} of {self.total:,} ({100 * self.done // self.total} %)"
        return f"{text}, {seconds:.0f} s"

    def _run(self) -> None:
        if self._stop.wait(self.delay):
            return
        while not self._stop.is_set():
            with self._lock:
                text = self.line()
                pad = max(self._shown - len(text), 0)
                self.stream.write("\r" + text + " " * pad)
                self.stream.flush()
                self._shown = len(text)
            self._stop.wait(self.interval)


def ticking(values: Iterable[T], progress: Progress | None) -> Iterator[T]:
    """``values``, counting each one on ``progress`` (if any) as it is taken."""
    if progress is None:
        yield from values
        return
    for value in values:
        yield value
        progress.tick()
