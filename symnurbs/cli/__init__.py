"""The ``symnurbs`` command line, the top layer: one module per subcommand group.

* :mod:`~symnurbs.cli.program` -- the parser, ``thesis`` and ``interpolate``, and
  :func:`main` (the console script);
* :mod:`~symnurbs.cli.check` -- ``check``; :mod:`~symnurbs.cli.latex` -- ``latex``;
  :mod:`~symnurbs.cli.compare` -- ``compare``; :mod:`~symnurbs.cli.args` -- shared
  argument types.
"""

from .program import main

__all__ = ["main"]
