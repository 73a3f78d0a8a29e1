"""Helpers of the explorer's browser tests: a real ``symnurbs serve`` process and
Debian's headless Chromium driven by Selenium through chromedriver."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", "--no-first-run", "--disable-default-apps", "--window-size=1500,1000"]


def browser_or_skip():
    """Selenium's webdriver module; a failure under CI (``.ci/run`` installs chromium and
    chromium-driver), a stated skip elsewhere."""
    missing = [p for p in (CHROMIUM, CHROMEDRIVER) if not shutil.which(p)]
    try:
        from selenium import webdriver
    except ImportError:
        missing.append("selenium (pip install 'symnurbs[test]')")
        webdriver = None
    if missing:
        if os.environ.get("CI") == "true":
            pytest.fail(f"the browser tests need {', '.join(missing)}; under CI .ci/run installs them")
        pytest.skip(f"{', '.join(missing)} not installed (apt-get install chromium chromium-driver); CI never skips this")
    return webdriver


def start_server(*args: str):
    """``symnurbs serve --port 0 ARGS`` and its URL (from the line it prints)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    process = subprocess.Popen([sys.executable, "-m", "symnurbs", "serve", "--port", "0", *args], cwd=ROOT, env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = process.stdout.readline()
    if not line.startswith("symnurbs explorer at "):
        process.kill()
        raise AssertionError(f"serve printed {line!r}; stderr: {process.stderr.read()}")
    return process, line.split()[3]


def stop_server(process) -> tuple[int, str, str]:
    """Ctrl-C, as a user stops it: the exit status and the rest of its output and errors."""
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    return process.returncode, out, err


def start_browser(webdriver):
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    profile = tempfile.mkdtemp(prefix="symnurbs-chromium-")
    for flag in FLAGS + [f"--user-data-dir={profile}"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"performance": "ALL", "browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver._symnurbs_profile = profile
    return driver


def requested_urls(driver) -> list[str]:
    """Every URL the page asked the network for since the last call."""
    urls = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    return urls


def wait_for(driver, script: str, what: str, limit: float = 90.0):
    """Poll ``script`` (a JS expression) until it is truthy; its value."""
    end = time.monotonic() + limit
    while time.monotonic() < end:
        value = driver.execute_script(f"return {script}")
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"the page never reached: {what}")


def settle(driver):
    wait_for(driver, "window.symnurbs && window.symnurbs.settled()", "a settled state (no request pending)")
    return driver.execute_script("return window.symnurbs.state()")


def screenshot(driver, name: str) -> Path:
    directory = Path(os.environ.get("SYMNURBS_SCREENSHOTS") or Path(tempfile.gettempdir()) / "symnurbs-screenshots")
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{name}.png"
    driver.save_screenshot(str(path))
    assert path.stat().st_size > 10_000
    return path
