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
        if parts in (("__init__",), ("__main__",), ("_former_paths",)):
            continue  # the facade and the compatibility table may see every layer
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


def test_no_import_cycles():
    """Module-level imports only: a cycle there breaks imports in some order."""
    graph: dict[str, set[str]] = {}
    for path, parts in _modules():
        name = ".".join(("symnurbs", *parts)).removesuffix(".__init__")
        tree = ast.parse(path.read_text())
        top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
        deps = set()
        for module, names, _ in _imports(path, parts):
            deps.add(module)
        # keep only the imports made at module level
        lines = {n.lineno for n in top}
        deps = {m for m, _, line in _imports(path, parts) if line in lines}
        graph[name] = {d for d in deps if d != name}

    def resolve(module: str) -> str | None:
        while module and module not in graph:
            module = module.rpartition(".")[0]
        return module or None

    state: dict[str, int] = {}

    def visit(node: str, stack: list[str]):
        state[node] = 1
        for dep in sorted(graph[node]):
            target = resolve(dep)
            if target is None or target == node or node.startswith(target + "."):
                continue  # a package's own __init__ is loaded first by construction
            if state.get(target) == 1:
                raise AssertionError("import cycle: " + " -> ".join(stack[stack.index(target):] + [target]))
            if target not in state:
                visit(target, stack + [target])
        state[node] = 2

    for name in sorted(graph):
        if name not in state:
            visit(name, [name])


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
                   "symnurbs.interpolation", "symnurbs.basis"):
        with pytest.raises(ModuleNotFoundError):
            importlib.import_module(former)
    assert not hasattr(symnurbs, "latex") and not hasattr(symnurbs, "compare_methods")
