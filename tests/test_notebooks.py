"""Every teaching notebook runs from top to bottom in a real Jupyter kernel.

The notebooks are kept as jupytext percent-format scripts (notebooks/NN-name.py);
each is converted with jupytext and executed by nbclient in an IPython kernel.
Any cell error fails the test.  The kernel is registered for the test itself and
runs this very interpreter, so the notebooks see the symnurbs under test (a
final cell checks that, rather than trusting the kernel's name).
"""

import json
import sys
from pathlib import Path

import jupytext
import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
EXPECTED = [
    "01-basic-concepts.py",
    "02-forming-tools.py",
    "03-construction.py",
    "04-comparison.py",
    "05-beyond-the-thesis.py",
    "06-classroom.py",
]
KERNEL = "symnurbs-test"
CELL_TIMEOUT = 120  # seconds for one cell; a whole notebook takes a few seconds


def test_the_notebooks_are_all_there():
    # guards the parametrization below against silently running nothing
    assert sorted(p.name for p in NOTEBOOKS.glob("[0-9][0-9]-*.py")) == EXPECTED


@pytest.fixture(scope="module")
def kernel(tmp_path_factory):
    """A kernelspec that starts ipykernel in this interpreter, found first on
    JUPYTER_PATH."""
    root = tmp_path_factory.mktemp("jupyter")
    spec = root / "kernels" / KERNEL
    spec.mkdir(parents=True)
    argv = [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"]
    (spec / "kernel.json").write_text(json.dumps({"argv": argv, "display_name": KERNEL, "language": "python"}))
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("JUPYTER_PATH", str(root))
        patch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
        yield KERNEL


_WHOAMI = "import sys, symnurbs; print(sys.executable); print(symnurbs.__file__)"


@pytest.mark.parametrize("name", EXPECTED)
def test_notebook_runs_without_errors(name, kernel):
    notebook = jupytext.read(NOTEBOOKS / name)
    notebook.cells.append(nbformat.v4.new_code_cell(_WHOAMI))
    client = NotebookClient(
        notebook,
        timeout=CELL_TIMEOUT,
        kernel_name=kernel,
        resources={"metadata": {"path": str(NOTEBOOKS)}},
    )
    client.execute()  # raises CellExecutionError, naming the cell, on any error
    executable, module = notebook.cells[-1].outputs[0]["text"].splitlines()
    assert Path(executable) == Path(sys.executable)
    import symnurbs

    assert Path(module) == Path(symnurbs.__file__)
    figures = sum("image/png" in out.get("data", {}) for cell in notebook.cells for out in cell.get("outputs", []))
    assert figures >= 1, f"{name} drew no figure"
