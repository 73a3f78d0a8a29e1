"""Case 13: the commands users run, end to end (issue 20, item 2).

Each command runs as a cold subprocess (``python -m symnurbs interpolate FILE
…``), its wall time against the API time for the same values in a process of
its own (imports and data excluded) plus a cold ``python -c 'import sympy'``:
target ≤ 1.5×.  ``interpolate`` in text and JSON on averaging knots for
uniform, chord-length and centripetal parameters with centroid and unit
weights; JSON from 400 points with ``--irrational decimal`` (the exact strings
of fourth-root values grow as n³: 3.7 GB at 400 points); unit weights up to
2,000 points (their exact answer grows quadratically: 300 MB of text at 2,000).
The growth t(10,000)/t(2,000) of the certified rows is held to ≤ 5.5.  Each
row also gives the same ratio in CPU seconds (the command's user + system time
against the API's ``process_time`` + ``import sympy``'s), which other jobs on a
shared machine inflate much less than wall time.

``python -m benchmarks.commands api FORMAT N PARAM WEIGHTS IRRATIONAL`` is the
API side: it prints ``{"seconds": t}``.
"""

from __future__ import annotations

import json
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .harness import Result

ROOT = Path(__file__).resolve().parents[1]


def _data_file(directory: Path, n: int) -> Path:
    path = directory / f"points{n}.csv"
    if not path.exists():
        path.write_text("".join(f"{i},{(7 * i * i) % 13}/3\n" for i in range(n)))
    return path


def api(fmt: str, n: int, parametrization: str, weights: str, irrational: bool) -> tuple[float, float]:
    """The same values through the API: every value's certified decimal (15
    digits) or exact rational text, and, for JSON with exact strings, every exact
    string; the wall and CPU seconds it takes, from the points on."""
    import symnurbs
    from symnurbs.kernel.real import DeferredReal, fraction_text

    data = [(i, f"{(7 * i * i) % 13}/3") for i in range(n)]
    start, cpu = time.perf_counter(), time.process_time()
    curve = symnurbs.interpolate(data, 3, parametrization, "average", weights)
    values = [c for q in curve.points for c in q]
    values += [*curve.parameter_values, *curve.knot_values, *curve.weight_values]
    values += [c for p in curve.control_points for c in p]
    for piece, ends in zip(curve.coordinates(), curve.span_values):
        values += [*ends, *(c for num in piece.numerators for c in num), *piece.denominator]
    for v in values:
        real = v if isinstance(v, symnurbs.Real) else symnurbs.Real.from_expr(v)
        if fmt == "json":
            real.decimal(15)
            if irrational:
                real.exact_text()
            elif not isinstance(real, DeferredReal) and real.is_rational:
                fraction_text(real.fraction)
        elif not isinstance(real, DeferredReal) and real.is_rational:
            fraction_text(real.fraction)
        else:
            real.decimal(15)
    return time.perf_counter() - start, time.process_time() - cpu


#: CPU seconds (user + system) of the last command :func:`_run` ran to its end
_last_cpu: list[float] = [0.0]


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _run(argv: list[str], timeout: float) -> float | str:
    """Wall seconds of a command (its CPU seconds in ``_last_cpu``)."""
    start, cpu = time.perf_counter(), _children_cpu()
    try:
        done = subprocess.run(argv, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                              timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"did not finish in {timeout:g} s"
    if done.returncode != 0:
        return "failed: " + ((done.stderr.strip().splitlines() or ["no message"])[-1])[:120]
    _last_cpu[0] = _children_cpu() - cpu
    return time.perf_counter() - start


def _cpu_run(argv: list[str], timeout: float) -> tuple[float, float] | str:
    wall = _run(argv, timeout)
    return wall if isinstance(wall, str) else (wall, _last_cpu[0])


def _api_seconds(fmt, n, parametrization, weights, irrational, timeout) -> tuple[float, float] | str:
    argv = [sys.executable, "-m", "benchmarks.commands", "api", fmt, str(n), parametrization, weights,
            "1" if irrational else "0"]
    try:
        done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"did not finish in {timeout:g} s"
    if done.returncode != 0:
        return "failed: " + ((done.stderr.strip().splitlines() or ["no message"])[-1])[:120]
    answer = json.loads(done.stdout.strip().splitlines()[-1])
    return answer["seconds"], answer["cpu"]


def _median(values: list) -> tuple[float, float] | str:
    """(median wall, median CPU seconds) of (wall, CPU) pairs, or the first failure."""
    failed = [v for v in values if isinstance(v, str)]
    if failed:
        return failed[0]
    return statistics.median(v[0] for v in values), statistics.median(v[1] for v in values)


def case_13(sizes, repeat: int) -> list[Result]:
    counts = sizes.command_points
    timeout = sizes.timeout
    rounds = lambda n: repeat if n <= 400 else 1  # noqa: E731
    sympy_cold, sympy_cpu = _median([_cpu_run([sys.executable, "-c", "import sympy"], timeout) for _ in range(3)])
    results, certified = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for fmt in ("text", "json"):
            for weights in ("centroid", "unit"):
                for parametrization in ("uniform", "chord", "centripetal"):
                    for n in counts:
                        if weights == "unit" and n > sizes.unit_limit:
                            continue
                        if not sizes.cold and ((fmt == "text") != (weights == "unit") or parametrization != "chord"):
                            continue  # toy sizes (the smoke test): a few commands only
                        irrational = fmt == "json" and n < 400
                        argv = [sys.executable, "-m", "symnurbs", "interpolate", str(_data_file(Path(tmp), n)),
                                "--param", parametrization, "--knots", "average", "--weights", weights,
                                "--format", fmt, "--quiet"] + ([] if irrational or fmt == "text"
                                                              else ["--irrational", "decimal"])
                        ours = _median([_cpu_run(argv, timeout) for _ in range(rounds(n))])
                        theirs = _median([_api_seconds(fmt, n, parametrization, weights, irrational, timeout)
                                          for _ in range(rounds(n))])
                        name = (f"13 interpolate {n:,} pts {fmt}{'' if irrational or fmt == 'text' else ' (--irrational decimal)'}, "
                                f"{parametrization} H, average U, {weights} w vs API + import sympy")
                        if isinstance(ours, str) or isinstance(theirs, str):
                            results.append(Result(name, None, None, ours if isinstance(ours, str) else theirs,
                                                  "≤ 1.5×", False))
                            continue
                        (ours, ours_cpu), (theirs, theirs_cpu) = ours, theirs
                        peer = theirs + sympy_cold
                        ratio = ours / peer
                        cpu = ours_cpu / (theirs_cpu + sympy_cpu)  # CPU: less inflated by other jobs' load
                        results.append(Result(name, ours, peer, f"{ratio:.3g}× API + import (CPU {cpu:.3g}×)",
                                              "≤ 1.5×", ratio <= 1.5))
                        if weights == "centroid":
                            certified[(fmt, parametrization, n)] = ours
        small, large = sizes.command_growth
        for (fmt, parametrization, n), t in sorted(certified.items()):
            if n == large and (fmt, parametrization, small) in certified:
                growth = t / certified[(fmt, parametrization, small)]
                results.append(Result(f"13 growth {large:,}/{small:,} pts {fmt}, {parametrization} H, centroid w",
                                      t, certified[(fmt, parametrization, small)],
                                      f"t({large})/t({small}) = {growth:.3g}", "≤ 5.5", growth <= 5.5))
    return results


if __name__ == "__main__":
    if sys.argv[1] == "api":
        fmt, n, parametrization, weights, irrational = sys.argv[2:7]
        wall, cpu = api(fmt, int(n), parametrization, weights, irrational == "1")
        print(json.dumps({"seconds": wall, "cpu": cpu}))


# -- 14. the moonshot: 10^5 points against SciPy (issue 20, item 6) ----------------------------


def _scipy_seconds(n: int) -> float:
    """SciPy's float interpolating spline through the same points (cubic, its own
    not-a-knot knots): the physical limit certified values are compared with."""
    import numpy as np
    from scipy.interpolate import make_interp_spline

    data = np.array([(i, ((7 * i * i) % 13) / 3) for i in range(n)], dtype=float)
    u = np.linspace(0.0, 1.0, n)
    times = []
    for _ in range(5):
        start = time.perf_counter()
        make_interp_spline(u, data, k=3)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def case_14(sizes, repeat: int) -> list[Result]:
    """Every control point certified to 15 digits (uniform H and U, centroid
    weights), each size in a process of its own, against SciPy's float solve;
    the targets of 10^5 points: ≤ 60 s and ≤ 1 GB.  The same with averaging
    knots, for information: there the system is well conditioned and verified
    floating point (kernel.verified_float) certifies every value; on uniform
    knots the control points grow to about 10^843 at 12,800 points and the
    solve loses 163 bits (docs/performance.md, case 14), beyond a double-double."""
    from .growth import measure

    rows = []
    peers: dict[int, float] = {}
    last = sizes.moonshot_points[-1]
    for knots, task in (("uniform", "uniform-control"), ("average", "average-control")):
        for n in sizes.moonshot_points:
            ours = measure(task, n, sizes.timeout)
            peer = peers[n] if n in peers else peers.setdefault(n, _scipy_seconds(n))
            name = f"14 {n:,} pts, {knots} U, 15 digits of every control point vs scipy make_interp_spline"
            if ours.value is None:
                rows.append(Result(name, None, peer, ours.failure, "(info)", None))
                continue
            target = knots == "uniform" and n == last
            rows.append(Result(name, ours.value, peer, f"{ours.value / peer:.3g}× slower",
                               "≤ 60 s" if target else "(info)", ours.value <= 60 if target else None))
        peak = measure(task, last, sizes.timeout, memory=True)
        rows.append(Result(f"14 peak memory {last:,} pts, {knots} U, 15 digits of every control point", None, None,
                           peak.failure or "tracemalloc peak", "≤ 1 GB",
                           None if peak.value is None else peak.value <= 2**30,
                           cells=("—" if peak.value is None else f"{peak.value / 2**20:.0f} MB", "—")))
    return rows
