"""The explorer's speed, measured in headless Chromium with the Performance API.

    PYTHONPATH=. python docs/scripts/explorer_bench.py [--drags 15]

For each data set it drags one point with real pointer events (Selenium), each drag
a short move, and reads the page's own timings: performance.now() from the moment
the moved input is sent to the moment the curve, the polygon and the basis plots
are redrawn from the certified decimals (``window.symnurbs.timings()``), and to the
moment the exact forms (the JSON contract) are in (``exactTimings()``).  Beside each median it prints the time
the library alone takes in this process for the worker's job behind the redraw
(``/api/preview``) and for the exact forms (interpolate and the JSON writer), so that
the ratios say what the web layer adds on a loaded machine; ``preview answered`` is
the drag → the preview's answer in, before drawing.  The nine-method overlay is
timed from the toggle to its table, beside ``compare_methods`` alone (wall and CPU
time: the machine is shared).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

from web_browser import settle, start_browser, start_server, stop_server, wait_for  # noqa: E402

import symnurbs  # noqa: E402
from symnurbs.construction import thesis  # noqa: E402
from symnurbs.io.json_contract import curve_to_dict  # noqa: E402


def library_ms(points) -> float:
    times = []
    for _ in range(5):
        t = time.perf_counter()
        curve_to_dict(symnurbs.interpolate(points, 3), 15)
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times)


def preview_ms(points) -> float | None:
    """The worker's job behind the redraw (/api/preview), in this process, fresh each time."""
    try:
        from symnurbs.web import jobs
    except ImportError:
        return None
    times = []
    for k in range(5):
        moved = [list(q) for q in points]  # a new curve each time, as in a drag
        moved[len(points) // 2][1] = f"{moved[len(points) // 2][1]}.{k + 1}1"
        t = time.perf_counter()
        jobs.preview_job({"points": moved, "degree": 3, "parametrization": "uniform", "knots": "uniform",
                          "weights": "centroid"})
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times)


def drags(driver, points, count: int) -> list[float]:
    from selenium.webdriver import ActionChains

    driver.execute_script("window.symnurbs.setInput(arguments[0])", {"points": points, "degree": 3,
                          "parametrization": "uniform", "knots": "uniform", "weights": "centroid"})
    settle(driver)
    before = len(driver.execute_script("return window.symnurbs.timings()"))
    exact_before = len(driver.execute_script("return window.symnurbs.exactTimings()"))
    index = len(points) // 2
    for j in range(count):
        point = driver.find_element("css selector", f'svg.view [data-point-index="{index}"]')
        dx = 6 if j % 2 == 0 else -6
        ActionChains(driver).move_to_element(point).click_and_hold().move_by_offset(dx, dx).release().perform()
        settle(driver)
    answered = driver.execute_script("return window.symnurbs.previewTimings ? window.symnurbs.previewTimings() : []")
    return (driver.execute_script("return window.symnurbs.timings()")[before:],
            driver.execute_script("return window.symnurbs.exactTimings()")[exact_before:], answered[before:])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drags", type=int, default=15)
    parser.add_argument("--no-methods", action="store_true", help="skip the nine-method overlay")
    parser.add_argument("--method-runs", type=int, default=3, help="toggles of the nine-method overlay")
    args = parser.parse_args()
    from selenium import webdriver

    process, url = start_server()
    driver = start_browser(webdriver)
    try:
        driver.get(url)
        settle(driver)
        sets = {"thesis, 9 points": [[str(c) for c in q] for q in thesis.POINTS],
                "50 points": [[str(i), str((i * 7) % 11)] for i in range(50)]}
        print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
        print("| data | drags | drag → redrawn, median (ms) | min | preview answered (ms) | → exact forms, "
              "median (ms) | preview job alone (ms) | interpolate + JSON alone (ms) |")
        print("|---|---|---|---|---|---|---|---|")
        for name, points in sets.items():
            ms, exact, answered = drags(driver, points, args.drags)
            lib, job = library_ms(points), preview_ms(points)
            med = statistics.median(ms)
            print(f"| {name} | {len(ms)} | {med:.0f} | {min(ms):.0f} | "
                  f"{statistics.median(answered) if answered else float('nan'):.0f} | "
                  f"{statistics.median(exact):.0f} | {job if job is not None else float('nan'):.0f} | {lib:.0f} |")
        if args.no_methods:
            return 0
        runs = []
        for r in range(args.method_runs):  # the thesis data, then Q_4 moved by r/1000: nothing cached
            points = [list(q) for q in sets["thesis, 9 points"]]
            if r:
                points[4][1] = f"{5 + r / 1000:g}"
            driver.execute_script("window.symnurbs.setInput(arguments[0])", {"points": points, "degree": 3,
                                  "parametrization": "uniform", "knots": "uniform", "weights": "centroid"})
            settle(driver)
            driver.find_element("id", "show-methods").click()
            wait_for(driver, "window.symnurbs.methods()", "the nine methods", limit=600)
            runs.append(driver.execute_script("return window.symnurbs.methods().ms"))
            driver.find_element("id", "show-methods").click()
            settle(driver)
        ms = statistics.median(runs)
        t = time.perf_counter()
        symnurbs.io.json_contract  # noqa: B018
        from symnurbs.quality.methods import compare_methods

        compare_methods(thesis.POINTS, 3)
        lib = (time.perf_counter() - t) * 1000
        cpu = time.process_time()
        compare_methods(thesis.POINTS, 3)
        cpu = (time.process_time() - cpu) * 1000
        print(f"| nine methods + metrics, thesis | {len(runs)} | {ms:.0f} | {min(runs):.0f} | – | – | "
              f"compare_methods {lib:.0f} wall, {cpu:.0f} CPU | |")
        print(f"load average after: {os.getloadavg()[0]:.1f}")
    finally:
        driver.quit()
        stop_server(process)
    return 0


if __name__ == "__main__":
    sys.exit(main())
