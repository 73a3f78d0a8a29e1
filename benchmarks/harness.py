"""Timing side by side: alternating runs, medians, and the table."""

from __future__ import annotations

import gc
import os
import platform
import statistics
import time
from dataclasses import dataclass, field
from typing import Callable


@dataclass(frozen=True)
class Result:
    """One row of the table: the median times and how they compare with the target."""

    case: str
    ours: float | None  # None: no measurement (the ratio says why)
    peer: float | None
    ratio: str
    target: str
    met: bool | None  # None: reported for information, no target
    notes: tuple[str, ...] = field(default=())
    cells: tuple[str, str] | None = None  # shown instead of ours and peer as times (e.g. memory)


def _clear_caches() -> None:
    """SymPy memoises expressions (its cache, and an ``lru_cache`` on
    ``bspline_basis`` that ``interpolating_spline`` goes through too); a warm
    cache would turn every run after the first into a look-up, so every run
    starts from empty ones."""
    from sympy.core.cache import clear_cache
    from sympy.functions.special import bsplines

    clear_cache()
    bsplines.bspline_basis.cache_clear()
    gc.collect()


def timed(fn: Callable[[], object]) -> tuple[float, object]:
    _clear_caches()
    start = time.perf_counter()
    value = fn()
    return time.perf_counter() - start, value


#: Fast contenders get more rounds, until each has run for this many seconds in
#: all (or ``MAX_ROUNDS`` rounds), so that their medians are not one noisy sample.
MIN_SECONDS = 1.0
MAX_ROUNDS = 25


def alternate(contenders: dict[str, Callable[[], object]], repeat: int,
              min_seconds: float = MIN_SECONDS) -> dict[str, float]:
    """Median time of each contender over at least ``repeat`` rounds.  Every
    round runs each contender once, in an order rotated from round to round, so
    that none of them always runs first (on a cold machine) or last.  After
    ``repeat`` rounds, the contenders that have run for less than
    ``min_seconds`` in all go on alone, still alternating, up to ``MAX_ROUNDS``."""
    names = list(contenders)
    times: dict[str, list[float]] = {name: [] for name in names}
    for r in range(MAX_ROUNDS):
        active = names if r < repeat else [n for n in names if sum(times[n]) < min_seconds]
        if not active:
            break
        shift = r % len(active)
        for name in active[shift:] + active[:shift]:
            times[name].append(timed(contenders[name])[0])
    return {name: statistics.median(ts) for name, ts in times.items()}


def machine() -> dict[str, str]:
    """What the numbers were measured on."""
    import sympy
    from sympy.external.gmpy import GROUND_TYPES

    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {
        "machine": platform.machine(),
        "cpu": cpu,
        "cores": str(os.cpu_count()),
        "python": platform.python_version(),
        "sympy": f"{sympy.__version__} (ground types: {GROUND_TYPES})",
        # other work on the machine inflates every time; the side-by-side ratios less so
        "load average": f"{os.getloadavg()[0]:.1f}" if hasattr(os, "getloadavg") else "unknown",
    }


def seconds(t: float | None) -> str:
    if t is None:
        return "—"
    if t >= 1:
        return f"{t:.2f} s"
    if t >= 1e-3:
        return f"{t * 1e3:.1f} ms"
    return f"{t * 1e6:.0f} µs"


def table(results: list[Result]) -> str:
    head = ("case", "symnurbs", "peer", "ratio", "target", "met")
    rows = [
        (r.case, *(r.cells or (seconds(r.ours), seconds(r.peer))), r.ratio, r.target,
         "—" if r.met is None else ("yes" if r.met else "NO"))
        for r in results
    ]
    widths = [max(len(str(x[i])) for x in [head, *rows]) for i in range(len(head))]
    line = lambda cells: "| " + " | ".join(str(c).ljust(w) for c, w in zip(cells, widths)) + " |"  # noqa: E731
    out = [line(head), "|" + "|".join("-" * (w + 2) for w in widths) + "|"]
    out += [line(row) for row in rows]
    notes = [f"- {r.case}: {n}" for r in results for n in r.notes]
    return "\n".join(out + ([""] + notes if notes else []))
