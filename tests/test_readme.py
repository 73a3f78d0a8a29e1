"""The Python examples of the README and of the documentation pages run as written:
each ```python block of README.md and docs/*.md is a doctest (its own namespace)."""

import doctest
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
PAGES = sorted((ROOT / "docs").glob("*.md"))


def _blocks(path: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S)


def _failures(path: Path) -> int:
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for number, block in enumerate(_blocks(path)):
        test = parser.get_doctest(block, {}, f"{path.name} block {number}", str(path), 0)
        runner.run(test)
    return runner.failures


def test_readme_python_examples():
    assert _blocks(README), "the README has Python examples"
    assert _failures(README) == 0, "README example(s) failed (see the captured output)"


def test_the_pages_with_examples_are_found():
    assert {"library.md", "checking.md", "latex.md", "comparison.md", "export.md"} <= {
        p.name for p in PAGES if _blocks(p)}


@pytest.mark.parametrize("page", PAGES, ids=[p.name for p in PAGES])
def test_documentation_python_examples(page):
    assert _failures(page) == 0, f"{page.name}: example(s) failed (see the captured output)"
