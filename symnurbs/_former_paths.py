"""The last former module path: ``symnurbs.numeric``, the 0.1 name of
:mod:`symnurbs.io.numeric`, which that module's own doctest still imports.

Every other 0.1 path (``symnurbs.latex``, ``symnurbs.numbers``, ...) is gone; code
imports the layered paths.  Once the doctest reads ``from symnurbs.io.numeric
import evaluator``, this module and its two lines in ``symnurbs/__init__.py`` go
too.  A finder on ``sys.meta_path`` answers the name with the module itself.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys

#: former module path -> where the module is now
MOVED = {"symnurbs.numeric": "symnurbs.io.numeric"}


class _Alias(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds a former path and loads it as the module at its new place."""

    def find_spec(self, name, path=None, target=None):
        if name not in MOVED:
            return None
        return importlib.machinery.ModuleSpec(name, self)

    def create_module(self, spec):
        return None  # the default empty module; exec_module replaces it

    def exec_module(self, module) -> None:
        # The import system returns whatever sys.modules holds for the name once
        # exec_module is done ("sys.modules replacement"), here the real module.
        sys.modules[module.__name__] = importlib.import_module(MOVED[module.__name__])


def install() -> None:
    """Put the finder on ``sys.meta_path`` (once)."""
    if not any(isinstance(f, _Alias) for f in sys.meta_path):
        sys.meta_path.append(_Alias())
