"""Worker processes for the explorer's computations, so that the server stays
responsive: the event loop only waits on a pipe.

:class:`WorkerPool` keeps ``size`` processes started by a ``forkserver`` that has
imported symnurbs once (a replacement starts in milliseconds).  A job is a name of
:data:`symnurbs.web.jobs.JOBS` and its checked arguments, plain data, never code.
A job over its time budget is stopped by ending its process (and a new one takes
its place); :class:`Overtime` reports it.  A job sent under a ``key`` (one tab's
drag) ends the job still running under the same key: that answer is outdated
(:class:`Superseded`).
"""

from __future__ import annotations

import asyncio
import multiprocessing
import traceback

__all__ = ["WorkerPool", "Overtime", "Superseded", "JobError"]


class Overtime(Exception):
    """A job ran past the time budget and was stopped."""


class Superseded(Exception):
    """A newer job under the same key replaced this one."""


class JobError(Exception):
    """A job raised an error of the library: ``kind`` is its class name."""

    def __init__(self, kind: str, message: str):
        super().__init__(message)
        self.kind = kind


def _serve(connection) -> None:  # pragma: no cover - runs in the worker process
    from ..errors import SymnurbsError
    from .jobs import run_job

    while True:
        try:
            name, args = connection.recv()
        except (EOFError, OSError):
            return
        try:
            reply = ("ok", run_job(name, args))
        except SymnurbsError as error:
            reply = ("error", type(error).__name__, str(error))
        except RecursionError:
            reply = ("error", "InputError", "the input is too deeply nested or too large to compute")
        except Exception as error:  # a bug: reported as such, its traceback on the server's stderr only
            traceback.print_exc()
            reply = ("bug", type(error).__name__, str(error))
        connection.send(reply)


class _Worker:
    def __init__(self, context):
        parent, child = context.Pipe()
        self.connection = parent
        self.process = context.Process(target=_serve, args=(child,), daemon=True)
        self.process.start()
        child.close()

    def stop(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5)
        self.connection.close()


class WorkerPool:
    """``size`` worker processes; :meth:`run` awaits one job's result."""

    def __init__(self, size: int = 2, budget: float = 30.0):
        self.size, self.budget = size, budget
        self._context = multiprocessing.get_context("forkserver")
        self._context.set_forkserver_preload(["symnurbs.web.jobs"])
        self._idle: asyncio.Queue | None = None
        self._running: dict = {}
        self._workers: list[_Worker] = []

    async def start(self) -> None:
        loop = asyncio.get_running_loop()
        self._idle = asyncio.Queue()
        for _ in range(self.size):
            worker = await loop.run_in_executor(None, _Worker, self._context)
            self._workers.append(worker)
            self._idle.put_nowait(worker)

    async def stop(self) -> None:
        for worker in self._workers:
            worker.stop()
        self._workers.clear()

    async def _replace(self, worker: _Worker) -> None:
        loop = asyncio.get_running_loop()
        worker.stop()
        self._workers.remove(worker)
        fresh = await loop.run_in_executor(None, _Worker, self._context)
        self._workers.append(fresh)
        self._idle.put_nowait(fresh)

    def cancel(self, key) -> None:
        """End the job running (or waiting) under ``key``, if any: it raises
        :class:`Superseded`."""
        running = self._running.get(key)
        if running is not None and not running.done():
            running.set_result(None)

    async def run(self, name: str, args: dict, key=None, budget: float | None = None):
        """The result of job ``name``; raises :class:`JobError`, :class:`Overtime`
        or :class:`Superseded`."""
        loop = asyncio.get_running_loop()
        cancel = loop.create_future()
        if key is not None:
            older = self._running.get(key)
            if older is not None and not older.done():
                older.set_result(None)  # the older job of this key is outdated
            self._running[key] = cancel
        try:
            return await self._run(loop, name, args, cancel, self.budget if budget is None else budget)
        finally:
            if key is not None and self._running.get(key) is cancel:
                del self._running[key]

    async def _run(self, loop, name: str, args: dict, cancel, budget: float):
        getting = asyncio.ensure_future(self._idle.get())
        await asyncio.wait({getting, cancel}, return_when=asyncio.FIRST_COMPLETED)
        if not getting.done():
            getting.cancel()
            raise Superseded()
        worker = getting.result()
        if cancel.done():
            self._idle.put_nowait(worker)
            raise Superseded()
        done = loop.create_future()
        fd = worker.connection.fileno()
        loop.add_reader(fd, lambda: done.done() or done.set_result(None))
        healthy = False
        try:
            worker.connection.send((name, args))
            finished, _ = await asyncio.wait({done, cancel}, timeout=budget, return_when=asyncio.FIRST_COMPLETED)
            if done in finished:
                try:
                    reply = worker.connection.recv()
                    healthy = True
                except (EOFError, OSError):
                    reply = ("bug", "WorkerLost", "the worker process ended unexpectedly")
            elif cancel in finished:
                raise Superseded()
            else:
                raise Overtime()
        finally:
            loop.remove_reader(fd)
            if not done.done():
                done.cancel()
            if healthy:
                self._idle.put_nowait(worker)
            else:
                await asyncio.shield(self._replace(worker))
        if reply[0] == "ok":
            return reply[1]
        raise JobError(reply[1], reply[2]) if reply[0] == "error" else RuntimeError(f"{reply[1]}: {reply[2]}")
