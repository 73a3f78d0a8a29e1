"""Smoke test: the benchmark harness runs end to end at toy sizes.  No timing is
asserted (speed is measured by ``make bench``, never in tests)."""

import os
import re
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from benchmarks import readme  # noqa: E402
from benchmarks.__main__ import main  # noqa: E402
from benchmarks.growth import measure  # noqa: E402


def test_harness_runs_every_case_at_a_tiny_size(capsys):
    assert main(["--tiny", "--repeat", "1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("machine: ")
    for case in ("1a ", "1b ", "2 ", "3 ", "4 ", "5 ", "7 ", "8 ", "9 ", "10 growth", "10 peak memory", "11 ", "12 ",
                 "13 interpolate", "13 growth"):
        assert f"| {case}" in out
    # the exactness checks inside the harness hold even at toy sizes
    assert "equal to bspline_basis_set on every interior span: yes" in out
    errors = [float(x) for x in re.findall(r"max relative difference (\S+) ", out)]
    assert errors and all(e <= 1e-12 for e in errors)
    # the rows measured in processes of their own got numbers, not failures
    assert "did not finish" not in out and "failed:" not in out
    assert re.search(r"\| 10 peak memory [^|]*\| \d+\.\d MB", out)


def test_a_size_that_takes_too_long_is_reported_not_waited_for():
    outcome = measure("uniform-control", 100_000, timeout=1)
    assert outcome.value is None and outcome.failure == "did not finish in 1 s"


def test_the_readme_table_is_rewritten_between_its_markers(tmp_path):
    text = readme.README.read_text(encoding="utf-8")
    assert text.count(readme.BEGIN) == 1 and text.count(readme.END) == 1
    assert text.index("# Performance") < text.index(readme.BEGIN) < text.index(readme.END)
    copy = tmp_path / "performance.md"
    copy.write_text(text, encoding="utf-8")
    content = readme.block({"machine": "x86_64", "cores": "2"}, "| case |\n|---|", "footer", "2026-01-01", 7.2)
    readme.write(content, copy)
    written = copy.read_text(encoding="utf-8")
    assert written.count(readme.BEGIN) == 1 and written.count(readme.END) == 1
    between = written[written.index(readme.BEGIN) + len(readme.BEGIN):written.index(readme.END)]
    assert between == "\n" + content
    assert "Machine: machine x86_64; cores 2." in between and "7 min" in between
    # everything outside the markers is kept
    assert written[:written.index(readme.BEGIN)] == text[:text.index(readme.BEGIN)]
    assert written[written.index(readme.END):] == text[text.index(readme.END):]
    readme.write(content, copy)
    assert copy.read_text(encoding="utf-8") == written  # idempotent
    copy.write_text("no markers", encoding="utf-8")
    with pytest.raises(readme.MarkersMissing):
        readme.write(content, copy)


def test_write_readme_only_after_a_full_run(capsys):
    with pytest.raises(SystemExit):
        main(["--tiny", "--write-readme"])
    assert "--write-readme needs the full run" in capsys.readouterr().err
