"""The package's architecture, as docs/design.md states it: layered subpackages,
imports only downwards (lazy imports included), no private names across
subpackages, no import cycles, no module over 600 lines, and the documented
import paths."""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

import symnurbs

PACKAGE = Path(symnurbs.__file__).parent

#: Layer of each subpackage: a module may import from its own layer's package
#: and from lower layers only.  The root's own modules (``errors``, ``version``)
#: are beneath everything; the root ``__init__`` is the facade above everything.
LAYERS = {"errors": 0, "version": 0, "kernel": 1, "construction": 2, "checking": 3, "quality": 3, "io": 4,
          "classroom": 5, "study": 5, "web": 5, "cli": 6}


def _modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        yield path, parts


def _imports(path: Path, parts: tuple[str, ...]):
    """(absolute module name, imported names, line) of every symnurbs import in the
    file, at any depth of the syntax tree (lazy imports inside functions count)."""
    package = ["symnurbs", *parts[:-1]] if parts[-1] != "__init__" else ["symnurbs", *parts[:-1]]
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            if module.split(".")[0] == "symnurbs":
                names = [a.name for a in node.names]
                if not node.module:  # from . import x: x is a module
                    for name in names:
                        yield f"{module}.{name}", [], node.lineno
                else:
                    yield module, names, node.lineno
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "symnurbs":
                    yield alias.name, [], node.lineno
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "import_module":
            if node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
                yield node.args[0].value, [], node.lineno


def _layer_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None


def _internal_modules():
    for path, parts in _modules():
        if parts in (("__init__",), ("__main__",)):
            continue  # the facade may see every layer
        yield path, parts


def test_every_module_lives_in_a_layer():
    for path, parts in _internal_modules():
        assert parts[0].removesuffix(".py") in LAYERS, f"{path} is outside the layers {sorted(LAYERS)}"


def test_imports_go_downwards_only():
    upward = []
    for path, parts in _internal_modules():
        own = LAYERS[parts[0]]
        for module, _, line in _imports(path, parts):
            target = _layer_of(module)
            if target is None or target not in LAYERS:
                continue
            if LAYERS[target] > own or (LAYERS[target] == own and target != parts[0]):
                upward.append(f"{path.relative_to(PACKAGE)}:{line} imports {module}")
    assert not upward, "\n".join(upward)


def test_no_private_name_crosses_a_subpackage():
    crossing = []
    for path, parts in _internal_modules():
        for module, names, line in _imports(path, parts):
            target = _layer_of(module)
            if target == parts[0]:
                continue
            private = [n for n in names if n.startswith("_") and not n.endswith("__")]
            private += [m for m in module.split(".")[1:] if m.startswith("_")]
            if private:
                crossing.append(f"{path.relative_to(PACKAGE)}:{line} imports {private} from {module}")
    assert not crossing, "\n".join(crossing)


def _import_graph(module_level_only: bool) -> dict[str, set[str]]:
    """Module -> the symnurbs modules it imports: every import (at module level,
    in a function, under ``if TYPE_CHECKING``), or the module-level ones only.
    ``from .pkg import name`` counts as an import of ``pkg.name`` when that is a
    module, else of ``pkg``; a package's own ``__init__`` (loaded before any of its
    modules) is no dependency of them."""
    modules = {".".join(("symnurbs", *parts)).removesuffix(".__init__"): (path, parts) for path, parts in _modules()}

    def resolve(module: str) -> str | None:
        while module and module not in modules:
            module = module.rpartition(".")[0]
        return module or None

    graph: dict[str, set[str]] = {}
    for name, (path, parts) in modules.items():
        top = {n.lineno for n in ast.parse(path.read_text()).body if isinstance(n, (ast.Import, ast.ImportFrom))}
        deps = set()
        for module, names, line in _imports(path, parts):
            if module_level_only and line not in top:
                continue
            submodules = [f"{module}.{n}" for n in names if f"{module}.{n}" in modules]
            for target in submodules or [resolve(module)]:
                if target and target != name and not name.startswith(target + "."):
                    deps.add(target)
        graph[name] = deps
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), each
    sorted: every import cycle lies inside one."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        for dep in sorted(graph[node]):
            if dep not in index:
                visit(dep)
                low[node] = min(low[node], low[dep])
            elif dep in stack:
                low[node] = min(low[node], index[dep])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return sorted(found)


def test_the_cycle_finder_sees_a_cycle():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}, "e": set()}
    assert _cycles(graph) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_cycles_at_module_level():
    """A cycle of module-level imports breaks imports in some order."""
    assert not _cycles(_import_graph(module_level_only=True))


def test_no_import_cycles():
    """Every import counts (in functions and under TYPE_CHECKING too): a cycle
    there ties the modules together however late one of them imports."""
    cycles = _cycles(_import_graph(module_level_only=False))
    assert not cycles, "import cycles: " + "; ".join(" <-> ".join(c) for c in cycles)


@pytest.mark.parametrize("path", [p for p, _ in _modules()], ids=lambda p: str(p.relative_to(PACKAGE)))
def test_module_size(path):
    lines = len(path.read_text().splitlines())
    assert lines <= 600, f"{lines} lines"


def test_subpackages_state_their_purpose_and_names():
    for layer in LAYERS:
        if (PACKAGE / f"{layer}.py").exists() or not (PACKAGE / layer).is_dir():
            continue  # a root module, or a layer whose package is not written yet
        module = importlib.import_module(f"symnurbs.{layer}")
        assert module.__doc__ and len(module.__doc__) > 80, layer
        assert module.__all__, layer
        for name in module.__all__:
            assert hasattr(module, name), f"symnurbs.{layer}.{name}"


def test_documented_imports():
    from symnurbs.cli import main
    from symnurbs.io import read_points  # noqa: F401
    from symnurbs.kernel.real import Real
    from symnurbs.quality import measure  # noqa: F401

    assert Real is symnurbs.Real and callable(main)


def test_the_0_1_module_paths_are_gone():
    for former in ("symnurbs.latex", "symnurbs.numbers", "symnurbs.verify", "symnurbs.compare_methods",
                   "symnurbs.interpolation", "symnurbs.basis", "symnurbs.numeric"):
        with pytest.raises(ModuleNotFoundError):
            importlib.import_module(former)
    assert not hasattr(symnurbs, "latex") and not hasattr(symnurbs, "compare_methods")
