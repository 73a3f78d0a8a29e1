"""The documentation site builds with Sphinx, every warning an error (`make docs`),
and holds what it promises: every docs/*.md page, the command-line reference
generated from the parsers, the API reference from the docstrings, and one page per
notebook.  The notebooks are not executed here (SYMNURBS_DOCS_EXECUTE=off; their
own test runs them), which keeps the build to a few seconds of CPU."""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path


ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"


def build(out: Path) -> Path:
    env = {**os.environ, "SYMNURBS_DOCS_EXECUTE": "off", "PYTHONPATH": str(ROOT)}
    result = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", "-d", str(out / ".doctrees"),
         str(DOCS), str(out)], capture_output=True, text=True, env=env, cwd=ROOT)
    assert result.returncode == 0, f"sphinx failed (warnings are errors):\n{result.stderr[-4000:]}"
    return out


def test_the_site_builds_and_holds_what_it_promises(tmp_path):
    # one build, one test: the build writes docs/notebooks and docs/_generated, so two
    # test processes must not build at once
    site = build(tmp_path / "site")
    check_pages(site)
    check_command_reference(site)
    check_api_reference(site)
    check_notebook_pages(site)


def _text(path: Path) -> str:
    html = path.read_text(encoding="utf-8")
    return " ".join(re.sub(r"<[^>]+>", " ", html).replace("&#39;", "'").replace("&quot;", '"').split())


def check_pages(site):
    pages = sorted(p.stem for p in DOCS.glob("*.md"))
    assert {"index", "guide", "cli", "api", "design", "errata", "findings", "performance", "notebooks"} <= set(pages)
    index = (site / "index.html").read_text(encoding="utf-8")
    for page in pages:
        assert (site / f"{page}.html").is_file(), page
        if page != "index":
            assert f'href="{page}.html"' in index, f"{page} is not in the table of contents"


def check_command_reference(site):
    from symnurbs.cli.program import _parser

    text = _text(site / "cli.html")
    (commands,) = [a for a in _parser()._actions if a.dest == "command"]
    assert len(commands.choices) >= 7
    for name, parser in commands.choices.items():
        assert f"usage: symnurbs {name}" in text, name
        for action in parser._actions:
            if action.help == argparse.SUPPRESS:
                continue
            for option in action.option_strings:
                assert option in text, (name, option)
    assert "without ties at best" in text  # compare's reading guide


def check_api_reference(site):
    import symnurbs
    from symnurbs.io import data_files

    text = _text(site / "api.html")
    for obj in (symnurbs.interpolate, symnurbs.Curve, symnurbs.Real, data_files.parse_table):
        first = " ".join(obj.__doc__.strip().split("\n\n")[0].split()).split("`")[0].split(":")[0]
        assert len(first) > 15 and first in text, obj.__name__
    assert "|P_i" in text and "\\|P_i" not in text  # absolute values shown as bars, not as escapes


def check_notebook_pages(site):
    notebooks = sorted(p.stem for p in (ROOT / "notebooks").glob("[0-9][0-9]-*.py"))
    assert len(notebooks) >= 5
    for name in notebooks:
        page = site / "notebooks" / f"{name}.html"
        assert page.is_file(), name
    assert "Basic concepts" in _text(site / "notebooks" / "01-basic-concepts.html")
