"""Chapter 4: quality metrics of an interpolating curve, and the nine methods compared.

* :mod:`~symnurbs.quality.metrics` -- the measures (lengths, bending energy, distance
  to the polygon, speed, inflections), certified, lower is better;
* :mod:`~symnurbs.quality.methods` -- the nine knot × parameter methods of Table 2
  under those measures, ranked against the thesis's grouping.

The metrics' names are re-exported here, so ``symnurbs.quality.measure`` is the
same as ``symnurbs.quality.metrics.measure``.  It builds on
:mod:`symnurbs.construction` and :mod:`symnurbs.kernel`.
"""

from .methods import Comparison, compare_methods, comparison_to_dict
from .metrics import *  # noqa: F401,F403  (the documented names of symnurbs.quality)
from .metrics import __all__ as _metrics_all

__all__ = [*_metrics_all, "compare_methods", "Comparison", "comparison_to_dict"]
