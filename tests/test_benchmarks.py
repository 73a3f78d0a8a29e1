"""Smoke test: the benchmark harness runs end to end at toy sizes.  No timing is
asserted (speed is measured by ``make bench``, never in tests)."""

import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from benchmarks.__main__ import main  # noqa: E402


def test_harness_runs_every_case_at_a_tiny_size(capsys):
    assert main(["--tiny", "--repeat", "1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("machine: ")
    for case in ("1a ", "1b ", "2 ", "3 ", "4 ", "5 ", "7 "):
        assert f"| {case}" in out
    # the exactness checks inside the harness hold even at toy sizes
    assert "equal to bspline_basis_set on every interior span: yes" in out
    errors = [float(x) for x in re.findall(r"max relative difference (\S+) ", out)]
    assert errors and all(e <= 1e-12 for e in errors)
