"""Execute the teaching notebooks headless and keep their outputs (``make notebooks-run``).

    python docs/scripts/run_notebooks.py notebooks/01-basic-concepts.py [...]

Each jupytext script ``notebooks/NN-name.py`` is read with jupytext, run top to
bottom by nbclient in an IPython kernel of this interpreter (no Jupyter server and
no nbconvert: ``jupytext --execute`` needs nbconvert, which only JupyterLab brings
along), and written with its outputs to ``notebooks/NN-name.ipynb``, the file
jupytext pairs with the script.  A cell error stops with the cell's traceback and
exit status 1.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError


def run(script: Path) -> Path:
    notebook = jupytext.read(script)
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    client = NotebookClient(notebook, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(script.parent)}})
    client.execute()
    target = script.with_suffix(".ipynb")
    nbformat.write(notebook, target)
    return target


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    for name in argv:
        start = time.perf_counter()
        try:
            target = run(Path(name))
        except CellExecutionError as error:
            print(f"{name}: a cell failed:\n{error}", file=sys.stderr)
            return 1
        print(f"{target}: executed in {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
