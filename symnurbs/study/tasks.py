"""One task of a study: one data set × the chosen methods, at one degree and weighting.

:func:`run_task` is what a worker runs.  It builds each method's curve with
:func:`symnurbs.construction.build.interpolate` and measures it with
:func:`symnurbs.quality.metrics.measure`, the very calls of ``symnurbs compare``
(:func:`symnurbs.quality.methods.compare_methods`), and reads the ranked values
through :meth:`symnurbs.quality.methods.MethodResult.value`, so that a study's
numbers are ``compare``'s.  It never raises for the data: a method without a curve,
or with a metric out of reach, is a row whose ``status`` is the cause.
"""

from __future__ import annotations

import time
from typing import Sequence

from ..construction import thesis
from ..construction.build import interpolate
from ..construction.points import as_points
from ..errors import (
    CertificationError,
    DegenerateDataError,
    DegreeError,
    SingularSystemError,
    SymnurbsError,
)
from ..quality.methods import METRICS, MethodResult, failure_cause
from ..quality.metrics import measure
from ..version import __version__

__all__ = ["METRIC_KEYS", "ALL_METHODS", "run_task", "row_key"]

#: The metric columns of a results row, in ``compare``'s order.
METRIC_KEYS: tuple[str, ...] = tuple(m.key for m in METRICS)
ALL_METHODS: tuple[int, ...] = tuple(thesis.METHODS)


def row_key(row: dict) -> tuple:
    return row["dataset"], row["method"], row["degree"], row["weights"]


def run_task(dataset: str, points: Sequence[Sequence[str]] | None, error: str | None, degree: int,
             weights: str, methods: Sequence[int], options: str) -> list[dict]:
    """The rows of one data set × ``methods`` (one per method): the keys of the
    results table (:data:`symnurbs.study.results.COLUMNS`)."""
    base = {"dataset": dataset, "degree": degree, "weights": weights,
            "points": None if points is None else len(points), "symnurbs_version": __version__,
            "options": options}
    if points is None:
        return [_row(base, number, f"unreadable: {error}", error, {}, 0.0) for number in methods]
    try:
        exact = as_points(points)
    except SymnurbsError as bad:
        return [_row(base, number, f"bad data: {bad}", str(bad), {}, 0.0) for number in methods]
    return [_method_row(base, number, exact, degree, weights) for number in methods]


def _method_row(base: dict, number: int, points, degree: int, weights: str) -> dict:
    knots, parametrization = thesis.METHODS[number]
    start = time.perf_counter()
    try:
        curve = interpolate(points, degree, parametrization=parametrization, knots=knots, weights=weights)
    except (SingularSystemError, DegenerateDataError, DegreeError) as error:
        cause = failure_cause(error) or f"{type(error).__name__}"
        return _row(base, number, cause, str(error), {}, time.perf_counter() - start)
    except Exception as error:  # noqa: BLE001  a study goes on past any one data set
        return _row(base, number, f"error: {type(error).__name__}", str(error), {}, time.perf_counter() - start)
    try:
        result = MethodResult(number, knots, parametrization, curve, measure(curve))
        values = {key: result.value(key) for key in METRIC_KEYS}
    except CertificationError as error:
        return _row(base, number, "metric out of reach", str(error), {}, time.perf_counter() - start)
    except Exception as error:  # noqa: BLE001
        return _row(base, number, f"error: {type(error).__name__}", str(error), {}, time.perf_counter() - start)
    return _row(base, number, "ok", None, values, time.perf_counter() - start)


def _row(base: dict, number: int, status: str, error: str | None, values: dict, seconds: float) -> dict:
    knots, parametrization = thesis.METHODS[number]
    row = {**base, "method": number, "knots": knots, "parametrization": parametrization,
           "status": status, "error": error}
    for key in METRIC_KEYS:
        value = values.get(key)
        row[key] = None if value is None else (value if isinstance(value, int) else float(value))
    row["seconds"] = seconds
    return row
