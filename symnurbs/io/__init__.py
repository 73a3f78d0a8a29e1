"""Reading data files and writing every output format.

* :mod:`~symnurbs.io.data_files` -- points from CSV or JSON text;
* :mod:`~symnurbs.io.text` -- plain text in the thesis's notation;
* :mod:`~symnurbs.io.describe` -- ``interpolate``'s accounts of a curve (readable, and ``--exact``'s ID = VALUE lines);
* :mod:`~symnurbs.io.json_contract` -- the JSON contract of ``--format json``;
* :mod:`~symnurbs.io.latex` -- LaTeX formulas and documents (it registers the
  LaTeX display of :mod:`symnurbs.kernel.display`);
* :mod:`~symnurbs.io.plotting` -- matplotlib figures (optional dependency);
* :mod:`~symnurbs.io.numeric` -- a NumPy evaluator of an exact curve (optional);
* :mod:`~symnurbs.io.advice` -- warnings on a construction (control points far beyond the data);
* :mod:`~symnurbs.io.progress` -- progress of long work on standard error, at a terminal only.

It builds on every layer below it and is used by the CLI; the optional
dependencies are imported only inside the functions that need them.
"""

from .data_files import parse_points, read_points

__all__ = ["read_points", "parse_points"]
