"""Growth rows of issue 15, each size measured in a process of its own
(:mod:`benchmarks.worker`) with a timeout: a size that takes too long is
reported as "did not finish in N s" instead of hanging the run.

- case 10: 15 certified digits of every control point, centroid weights:
  uniform parameters t(12,800)/t(3,200) ≤ 4.6, chord-length parameters
  (averaging knots) t(3,200)/t(800) ≤ 4.6, and the peak traced memory (tracemalloc)
  at each size, which should grow linearly;
- case 12: unit weights, the exact objects, and the objects with their text
  (``exact_text()`` of every value), t(800)/t(200) ≤ 1.3 × the growth of the
  written answer (characters of ``exact_text()`` over every control point and
  coefficient).
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from .harness import Result

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Outcome:
    """A measurement, or why there is none."""

    value: float | None
    failure: str = ""


def measure(task: str, n: int, timeout: float, *, memory: bool = False, key: str = "seconds") -> Outcome:
    command = [sys.executable, "-m", "benchmarks.worker", task, str(n)] + (["--memory"] if memory else [])
    try:
        done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return Outcome(None, f"did not finish in {timeout:g} s")
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no message"])[-1]
        return Outcome(None, f"failed: {last}")
    return Outcome(json.loads(done.stdout.strip().splitlines()[-1])["peak_bytes" if memory else key])


def medians(task: str, sizes: tuple[int, ...], repeat: int, timeout: float) -> dict[int, Outcome]:
    """The median time of each size over ``repeat`` rounds, the sizes alternating
    (rotated from round to round); a size that failed once is not run again."""
    times: dict[int, list[float]] = {n: [] for n in sizes}
    failed: dict[int, Outcome] = {}
    for r in range(repeat):
        order = list(sizes[r % len(sizes):] + sizes[:r % len(sizes)])
        for n in order:
            if n in failed:
                continue
            outcome = measure(task, n, timeout)
            if outcome.value is None:
                failed[n] = outcome
            else:
                times[n].append(outcome.value)
    return {n: failed.get(n) or Outcome(statistics.median(times[n])) for n in sizes}


def _megabytes(outcome: Outcome) -> str:
    return "—" if outcome.value is None else f"{outcome.value / 2**20:.1f} MB"


def growth_row(label: str, task: str, small: int, large: int, repeat: int, timeout: float,
               bound: float = 4.6) -> list[Result]:
    """A time row t(large)/t(small) ≤ bound, and a memory row of the same sizes
    (one run per size under tracemalloc, which slows the work, so apart)."""
    t = medians(task, (small, large), repeat, timeout)
    rows = [_ratio_row(f"10 growth {large:,}/{small:,} pts, {label}", t[small], t[large], small, large, bound)]
    peak = {n: measure(task, n, timeout, memory=True) for n in (small, large)}
    memory = _ratio_row(f"10 peak memory {large:,}/{small:,} pts, {label}", peak[small], peak[large],
                        small, large, bound, unit="m")
    rows.append(Result(**{**memory.__dict__, "cells": (_megabytes(peak[large]), _megabytes(peak[small])),
                          "notes": (f"peak traced memory (tracemalloc), one run of its own per size; "
                                    f"linear growth is {large / small:g}×",)}))
    return rows


def _ratio_row(name: str, small: Outcome, large: Outcome, n_small: int, n_large: int, bound: float,
               unit: str = "t") -> Result:
    if small.value is None or large.value is None:
        failure = large.failure or small.failure
        which = n_large if large.value is None else n_small
        return Result(name, large.value, small.value, f"{which:,} pts: {failure}", f"≤ {bound:g}", False)
    growth = large.value / small.value
    return Result(name, large.value, small.value, f"{unit}({n_large})/{unit}({n_small}) = {growth:.3g}",
                  f"≤ {bound:g}", growth <= bound)


def case_10(sizes, repeat: int) -> list[Result]:
    small, large = sizes.uniform_growth
    rows = growth_row("uniform H, centroid w, 15 digits of every control point", "uniform-control",
                      small, large, repeat, sizes.timeout)
    small, large = sizes.chord_growth
    rows += growth_row("chord H, average U, centroid w, 15 digits of every control point", "chord-control",
                       small, large, repeat, sizes.timeout)
    return rows


def case_12(sizes, repeat: int) -> list[Result]:
    """Two rows: the exact objects, and the objects with their written text
    (``exact_text()`` of every value), each against the growth of that text."""
    small, large = sizes.growth
    chars = {n: measure("unit-answer", n, sizes.timeout, key="characters") for n in (small, large)}
    rows = []
    for task, what in (("unit-objects", "exact objects"), ("unit-text", "exact objects + exact_text() of all")):
        name = f"12 unit w growth {large}/{small} pts, {what} vs the written answer's growth"
        t = medians(task, (small, large), repeat, sizes.timeout)
        if any(o.value is None for o in (*t.values(), *chars.values())):
            failed = next(f"{n:,} pts: {o.failure}" for d in (t, chars) for n, o in d.items() if o.value is None)
            rows.append(Result(name, t[large].value, t[small].value, failed, "≤ 1.3 × answer", False))
            continue
        growth = t[large].value / t[small].value
        answer = chars[large].value / chars[small].value
        rows.append(Result(name, t[large].value, t[small].value, f"t({large})/t({small}) = {growth:.3g}",
                           f"≤ 1.3 × {answer:.3g} = {1.3 * answer:.3g}", growth <= 1.3 * answer,
                           (f"the written answer (exact_text() of every control point and coefficient, unit w) "
                            f"has {chars[small].value:,} characters at {small} points and {chars[large].value:,} "
                            f"at {large}: it grows {answer:.3g}×",) if task == "unit-objects" else ()))
    return rows
