"""The explorer (layer 5): a local web app in which data points are dragged and the
curve, its basis functions and its exact formulas follow, and the JSON hooks that
drive it (``/api/curve`` answers as ``symnurbs interpolate --format json``).

* :mod:`~symnurbs.web.requests` -- the request bodies, read strictly, and the limits;
* :mod:`~symnurbs.web.jobs` -- the computations, reusing the library's writers;
* :mod:`~symnurbs.web.workers` -- worker processes with a time budget;
* :mod:`~symnurbs.web.app` -- the Starlette app (needs the extra ``web``);
* :mod:`~symnurbs.web.server` -- :func:`serve`, uvicorn on a socket of its own;
* :mod:`~symnurbs.web.sources` -- starting data: the thesis, ``docs/data``, a file;
* :mod:`~symnurbs.web.page` -- ``symnurbs page``: one fixed data set as one HTML file;
* :mod:`~symnurbs.web.widget` -- :func:`explore`, the Jupyter widget (anywidget).

The page (``static/``) is plain JavaScript and SVG with KaTeX shipped inside the
package: it loads nothing from any other origin.  docs/explorer.md describes it.
"""

from .requests import MAX_BODY_BYTES, MAX_DEGREE, MAX_POINTS
from .server import DEFAULT_HOST, DEFAULT_PORT, serve
from .sources import Source
from .widget import explore

__all__ = ["serve", "explore", "Source", "DEFAULT_HOST", "DEFAULT_PORT", "MAX_POINTS", "MAX_DEGREE", "MAX_BODY_BYTES"]
