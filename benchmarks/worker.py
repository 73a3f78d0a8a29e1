"""One measurement in a process of its own, for the rows that must not hang the
run: ``python -m benchmarks.worker TASK N [--memory]`` prints one JSON line,
``{"seconds": t}`` (the task alone, imports and data excluded) or, with
``--memory``, ``{"peak_bytes": b}`` (tracemalloc's peak over the task, in a run
of its own because tracing slows the work down).  :mod:`benchmarks.growth`
starts it with a timeout."""

from __future__ import annotations

import json
import sys
import time
import tracemalloc

import symnurbs

from .cases import every_value, exact_objects, points


def _control_points(parametrization: str, knots: str):
    """Every control point of a centroid-weight curve certified to 15 digits."""
    def task(data):
        curve = symnurbs.interpolate(data, 3, parametrization, knots, "centroid")
        return [c.decimal(15) for p in curve.control_points for c in p]
    return task


def _unit_objects(data):
    return exact_objects(symnurbs.interpolate(data, 3, weights="unit"))


def _unit_text(data):
    """The exact objects and their written text: ``exact_text()`` of every
    control point and coefficient (what ``interpolate --exact`` writes)."""
    return [v.exact_text() for v in every_value(symnurbs.interpolate(data, 3, weights="unit"))]


def answer_characters(data) -> int:
    """The size of the written exact answer of a unit-weight curve: characters of
    ``exact_text()`` over every control point and coefficient."""
    return sum(len(v.exact_text()) for v in every_value(symnurbs.interpolate(data, 3, weights="unit")))


#: name -> task(data); "unit-answer" is counted, the others timed
TASKS = {
    "uniform-control": _control_points("uniform", "uniform"),
    "average-control": _control_points("uniform", "average"),
    "chord-control": _control_points("chord", "average"),
    "unit-objects": _unit_objects,
    "unit-text": _unit_text,
    "unit-answer": answer_characters,
}


def main(argv: list[str]) -> int:
    name, n = argv[0], int(argv[1])
    task = TASKS[name]
    data = points(n)
    if name == "unit-answer":
        print(json.dumps({"characters": task(data)}))
    elif "--memory" in argv:
        tracemalloc.start()
        task(data)
        print(json.dumps({"peak_bytes": tracemalloc.get_traced_memory()[1]}))
    else:
        start = time.perf_counter()
        task(data)
        print(json.dumps({"seconds": time.perf_counter() - start}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
