"""The repository's text files: no control characters (a BEL once stood in a
notebook where `\\approx` was meant), notebooks on the current module paths, and
documents citing only source files that exist."""

from __future__ import annotations

import ast
import importlib
import re
import subprocess
from pathlib import Path

import pytest


ROOT = Path(__file__).resolve().parent.parent
#: Tab and newline are the only control characters a text file here may hold.
CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")


def tracked_files() -> list[Path]:
    try:
        listing = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        pytest.fail(f"git ls-files is needed to list the tracked files: {error}")
    files = [ROOT / name for name in listing.decode().split("\0") if name]
    assert len(files) > 50, "the listing found the repository"
    return [f for f in files if f.is_file()]


def text_of(path: Path) -> str | None:
    """The file's text, or None for a binary file (a NUL byte, or not UTF-8)."""
    data = path.read_bytes()
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def test_no_tracked_text_file_holds_a_control_character():
    bad = []
    checked = 0
    for path in tracked_files():
        text = text_of(path)
        if text is None:
            continue
        checked += 1
        for number, line in enumerate(text.split("\n"), start=1):
            for match in CONTROL.finditer(line):
                bad.append(f"{path.relative_to(ROOT)}:{number}: U+{ord(match.group()):04X} in {line.strip()[:60]!r}")
    assert checked > 50
    assert not bad, "control characters:\n" + "\n".join(bad)


def test_the_check_finds_a_bel(tmp_path):
    assert CONTROL.search("whose every digit is proven ($\x07pprox$)")
    assert not CONTROL.search("tabs\tand text ($\\approx$)")


def _is_module(name: str) -> bool:
    """Whether ``symnurbs.a.b`` is a module file of the package (no import, no finder)."""
    path = ROOT.joinpath(*name.split("."))
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def _former_imports(source: str) -> list[str]:
    """The symnurbs modules the source imports that are no module of the package
    (the flat paths of 0.1, say ``symnurbs.latex``)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [a.name for a in node.names if a.name.startswith("symnurbs.") and not _is_module(a.name)]
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "symnurbs":
            if not _is_module(node.module):
                found.append(node.module)
            else:
                # `from symnurbs.io import latex`: a name the package neither exports nor holds as a module
                package = importlib.import_module(node.module)
                found += [f"{node.module}.{a.name}" for a in node.names
                          if not hasattr(package, a.name) and not _is_module(f"{node.module}.{a.name}")]
    return found


def test_notebooks_import_the_current_module_paths():
    notebooks = sorted((ROOT / "notebooks").glob("[0-9][0-9]-*.py"))
    assert len(notebooks) >= 5
    sources = notebooks + sorted((ROOT / "tests").glob("*.py")) + sorted((ROOT / "docs" / "scripts").glob("*.py"))
    bad = {p.name: _former_imports(p.read_text(encoding="utf-8")) for p in sources}
    assert not any(bad.values()), bad
    assert _former_imports("from symnurbs import latex\nimport symnurbs.plotting\n") == [
        "symnurbs.latex", "symnurbs.plotting"]
    assert _former_imports("from symnurbs import thesis, Real\nfrom symnurbs.io import latex\n") == []


def test_documents_cite_source_files_that_exist():
    missing = []
    for path in tracked_files():
        if path.suffix != ".md":
            continue
        for cited in set(re.findall(r"\bsymnurbs/[\w/]+\.py\b", path.read_text(encoding="utf-8"))):
            if not (ROOT / cited).is_file():
                missing.append(f"{path.relative_to(ROOT)} cites {cited}")
    assert not missing, missing
