"""Import paths of modules that moved into the layered subpackages.

Until version 0.1 every module lived directly in ``symnurbs/``; code written then
imports, say, ``symnurbs.latex`` or ``from symnurbs.numbers import Real``.  Those
paths keep working: a finder on ``sys.meta_path`` answers each former name with
the module now at its new place -- the same module object, not a copy, so
``symnurbs.latex is symnurbs.io.latex``.  New code should use the new paths.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys

#: former module path -> where the module is now
MOVED = {
    "symnurbs.numbers": "symnurbs.kernel.real",
    "symnurbs.compare": "symnurbs.kernel.order",
    "symnurbs.points": "symnurbs.construction.points",
    "symnurbs.parametrization": "symnurbs.construction.parameters",
    "symnurbs.knots": "symnurbs.construction.knots",
    "symnurbs.weights": "symnurbs.construction.weights",
    "symnurbs.basis": "symnurbs.construction.basis",
    "symnurbs.rational": "symnurbs.construction.rational_basis",
    "symnurbs.interpolation": "symnurbs.construction.collocation",
    "symnurbs.curve": "symnurbs.construction.curve",
    "symnurbs.thesis": "symnurbs.construction.thesis",
    "symnurbs.formula": "symnurbs.checking.formula",
    "symnurbs.verify": "symnurbs.checking.verify",
    "symnurbs.report": "symnurbs.checking.report",
    "symnurbs.compare_methods": "symnurbs.quality.methods",
    "symnurbs.latex": "symnurbs.io.latex",
    "symnurbs.text": "symnurbs.io.text",
    "symnurbs.serialize": "symnurbs.io.json_contract",
    "symnurbs.plotting": "symnurbs.io.plotting",
    "symnurbs.numeric": "symnurbs.io.numeric",
}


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
