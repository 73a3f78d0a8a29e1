"""Sphinx configuration of the symnurbs documentation (``make docs``).

Pages are MyST Markdown (myst-parser, through myst-nb); every ``docs/*.md`` page
joins the site by the glob of the index's table of contents.  The notebooks are
the jupytext scripts ``notebooks/NN-name.py``: at the start of a build each is
copied to ``docs/notebooks/NN-name.ipynb`` (untracked) -- the executed notebook
``make notebooks-run`` left beside the script when it is newer than the script,
else the bare conversion, which myst-nb then executes (``nb_execution_mode =
"auto"``: only notebooks without outputs).  ``SYMNURBS_DOCS_EXECUTE=off`` builds
without executing (the CI check of the site; the notebooks' own test runs them).
The command-line reference is generated from the argparse parsers (each
command's ``--help``, as printed, into ``docs/_generated/commands.md``), the API
reference from the docstrings (autodoc).  ``make docs`` runs with ``-W``:
every warning is an error.
"""

from __future__ import annotations

import os
import re
import shutil
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT))

import jupytext  # noqa: E402

import symnurbs  # noqa: E402

project = "symnurbs"
author = "the symnurbs authors"
copyright = "the symnurbs authors, MIT licence"
release = version = symnurbs.__version__

extensions = ["myst_nb", "sphinx.ext.autodoc"]
source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"
exclude_patterns = ["_build", "_generated", "jupyter_execute", "data", "scripts", "**.ipynb_checkpoints"]

myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
nb_execution_mode = os.environ.get("SYMNURBS_DOCS_EXECUTE", "auto")
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_execution_show_tb = True

autodoc_member_order = "bysource"
autodoc_typehints = "none"  # the docstrings say what the arguments are
# Docstrings are reStructuredText written for readers of the code; the few that
# autodoc cannot resolve as cross-references stay text.
nitpicky = False

# MathJax from the jupyter-server-mathjax package (MathJax 2.7, copied into
# _static/mathjax by _mathjax below): nothing loads from a CDN, and the pages'
# formulas render offline.
mathjax_path = "mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full"
mathjax2_config = {
    "tex2jax": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]], "processEscapes": True,
                "ignoreClass": "document", "processClass": "math|output_area"},
    "HTML-CSS": {"availableFonts": ["TeX"], "imageFont": None},
}

html_theme = "alabaster"
html_title = f"symnurbs {release}"
html_static_path: list[str] = []
html_theme_options = {"description": "Exact interpolating NURBS curves with SymPy", "fixed_sidebar": True,
                      "page_width": "1240px", "body_max_width": "none"}


def _notebooks(app) -> None:
    """docs/notebooks/NN-name.ipynb from notebooks/NN-name.py (see the module docstring)."""
    target = DOCS / "notebooks"
    target.mkdir(exist_ok=True)
    scripts = sorted((ROOT / "notebooks").glob("[0-9][0-9]-*.py"))
    names = {s.with_suffix(".ipynb").name for s in scripts}
    for stale in target.glob("*.ipynb"):
        if stale.name not in names:
            stale.unlink()
    for script in scripts:
        executed = script.with_suffix(".ipynb")
        out = target / executed.name
        if executed.exists() and executed.stat().st_mtime >= script.stat().st_mtime and _has_outputs(executed):
            if not out.exists() or out.read_bytes() != executed.read_bytes():
                shutil.copyfile(executed, out)
        else:
            text = jupytext.writes(jupytext.read(script), fmt="ipynb")
            if not out.exists() or out.read_text(encoding="utf-8") != text:
                out.write_text(text, encoding="utf-8")


def _has_outputs(path: Path) -> bool:
    notebook = jupytext.read(path)
    return any(cell.get("outputs") for cell in notebook.cells if cell.cell_type == "code")


def _plain_bars(app, what, name, obj, options, lines) -> None:
    """Docstrings write |x| for absolute values and norms (|P_i - Q_i|), which
    reStructuredText would read as substitutions: escape every ``|`` outside
    inline literals, doctest examples and literal blocks; and let a role end
    before a plural s (:class:`Real`s)."""
    literal_indent = None  # the indentation of the line ending in '::' while in its block
    doctest = False
    inside = False  # within an inline literal that spans lines
    for i, line in enumerate(lines):
        stripped = line.strip()
        indent = len(line) - len(line.lstrip())
        if literal_indent is not None:
            if not stripped or indent > literal_indent:
                continue
            literal_indent = None
        if stripped.startswith(">>>"):
            doctest = True
        elif not stripped:
            doctest = False
        if doctest:
            continue
        parts = line.split("``")
        for k in range(len(parts)):
            if (k % 2 == 1) == inside:
                parts[k] = re.sub(r"(:`[^`]+`)(?=[A-Za-z])", r"\1\\ ", parts[k].replace("|", "\\|"))
        inside = inside != (len(parts) % 2 == 0)
        lines[i] = "``".join(parts)
        if stripped.endswith("::"):
            literal_indent = indent


def _command_reference(app) -> None:
    """docs/_generated/commands.md: ``symnurbs --help`` and every ``symnurbs COMMAND
    --help``, as the parsers print them (80 columns)."""
    from symnurbs.cli.program import _parser

    os.environ["COLUMNS"] = "80"
    parser = _parser()
    (commands,) = [a for a in parser._actions if a.dest == "command"]
    out = ["## `symnurbs`", "", "```text", parser.format_help().rstrip(), "```", ""]
    for name, sub in commands.choices.items():
        out += [f"## `symnurbs {name}`", "", "```text", sub.format_help().rstrip(), "```", ""]
    target = DOCS / "_generated"
    target.mkdir(exist_ok=True)
    text = "\n".join(out)
    path = target / "commands.md"
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _mathjax_files() -> Path:
    import importlib.util

    spec = importlib.util.find_spec("jupyter_server_mathjax")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("the documentation needs MathJax from jupyter-server-mathjax: pip install -e '.[docs]'")
    return Path(next(iter(spec.submodule_search_locations))) / "static"


def _mathjax(app, exception) -> None:
    """Copy MathJax (without its translations of the menus) into _static/mathjax."""
    if exception is not None or app.builder.format != "html":
        return
    shutil.copytree(_mathjax_files(), Path(app.outdir) / "_static" / "mathjax", dirs_exist_ok=True,
                    ignore=lambda folder, names: [n for n in names if folder.endswith("localization") and n != "en"])


def setup(app):
    _mathjax_files()  # fail at once, not after the build, when MathJax is missing
    app.connect("build-finished", _mathjax)
    app.connect("builder-inited", _notebooks)
    app.connect("builder-inited", _command_reference)
    app.connect("autodoc-process-docstring", _plain_bars)
