"""The layers of DESIGN.md section 1, read from the imports of the code with ``ast``.

A module imports only modules of its own layer or of the layers above it; there is no
import cycle; nothing imports the command line or the package's own ``__init__``; and no
module takes another module's underscore names (the tests, scripts and benchmarks
included: a name used elsewhere is public).
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "stabkit"

#: The layers from the top (imported by all below) down, each with the modules in it
#: (dotted names under ``stabkit``; ``name.*`` stands for a package and its modules).
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("shared helpers", ("lazy", "errors", "units", "progress", "files", "threads", "roots",
                        "limits", "version", "textout", "parallel", "tomlfile")),
    ("hardware", ("fluids", "film.geometry", "film.mesh", "film.coefficients", "film.impedance",
                  "rotor", "fe")),
    ("design", ("schema", "design", "sampling")),
    ("film", ("film", "film.*", "bearing", "support")),
    ("models", ("models", "models.*")),
    ("analysis", ("stability", "maps", "campbell", "speed", "threshold", "rules",
                  "optimize", "support_advice", "rigid_modes", "fe_modes", "fe_films",
                  "flexible", "transient", "spectrum", "nonlinear_check", "tolerance_stats")),
    ("study", ("study",)),
    ("sampled studies", ("tolerance", "sweep")),
    ("examples and validation", ("examples", "examples.*", "validation", "validation.*")),
    ("outputs", ("report", "commands", "cli")),
)


def module_name(path: Path) -> str:
    """``stabkit/film/mesh.py`` -> ``film.mesh``; a package's ``__init__`` is the package."""
    parts = list(path.relative_to(PACKAGE).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def layer_of(module: str) -> int | None:
    """Index of the layer of ``module`` in :data:`LAYERS`, or None when it is in none
    (the package's own ``__init__``, the curated public API, is "")."""
    for i, (_, members) in enumerate(LAYERS):
        for m in members:
            if module == m or (m.endswith(".*") and module.startswith(m[:-1])):
                return i
    return None


@cache
def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _target(node: ast.ImportFrom, module: str, is_package: bool) -> str | None:
    """The stabkit module an ``ImportFrom`` names (dotted under stabkit), or None."""
    if node.level == 0:
        name = node.module or ""
        if name != "stabkit" and not name.startswith("stabkit."):
            return None
        return name.removeprefix("stabkit").removeprefix(".")
    base = module.split(".") if module else []
    if not is_package:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)] if node.level > 1 else base
    return ".".join(base + ([node.module] if node.module else []))


def imports(path: Path, module: str | None = None) -> list[tuple[int, str, str | None]]:
    """(line, stabkit module, imported name or None) of every import of a stabkit module in
    ``path``, at any depth of the file (lazy imports in functions included).

    A ``from . import x`` whose ``x`` is a module is the import of that module."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    is_package = path.name == "__init__.py"
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name == "stabkit" or alias.name.startswith("stabkit."):
                    found.append((node.lineno, alias.name.removeprefix("stabkit")
                                  .removeprefix("."), None))
        elif isinstance(node, ast.ImportFrom):
            if module is None and node.level:
                continue
            target = _target(node, module or "", is_package)
            if target is None:
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}" if target else alias.name
                if sub in modules():
                    found.append((node.lineno, sub, None))
                else:
                    found.append((node.lineno, target, alias.name))
    return found


def package_edges() -> dict[str, set[str]]:
    """Module -> the stabkit modules it imports."""
    edges: dict[str, set[str]] = {}
    for name, path in modules().items():
        edges[name] = {t for _, t, _ in imports(path, name) if t != name}
    return edges


def test_every_module_has_a_layer():
    missing = [m for m in modules() if m and layer_of(m) is None]
    assert not missing, (f"modules in no layer of LAYERS (tests/test_architecture.py): "
                         f"{missing}; place each in its layer")


def test_imports_run_only_down_the_layers():
    wrong = []
    for name, path in modules().items():
        if not name:
            continue
        own = layer_of(name)
        for line, target, _ in imports(path, name):
            if target == "":
                wrong.append(f"stabkit/{path.relative_to(PACKAGE)}:{line} imports the "
                             f"package's __init__ (import from the module instead)")
                continue
            there = layer_of(target)
            if there is not None and own is not None and there > own:
                wrong.append(f"stabkit/{path.relative_to(PACKAGE)}:{line} ({LAYERS[own][0]}) "
                             f"imports {target} ({LAYERS[there][0]}), a layer below")
    assert not wrong, "\n".join(wrong)


def test_no_import_cycle():
    edges = package_edges()
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []

    def visit(v: str) -> None:               # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in edges:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    # a package's __init__ re-exports its modules; the modules importing their siblings
    # through the package would close a circle only through the __init__, which is
    # checked by the layer test
    assert not cycles, f"import cycles: {cycles}"


def test_nothing_imports_the_command_line():
    users = sorted({f"{p.relative_to(ROOT)}:{line}" for p in _all_python_files()
                    for line, target, _ in imports(p, _module_or_none(p)) if target == "cli"
                    and p.name != "cli.py" and "tests" not in p.parts})
    assert not users, f"imports of stabkit.cli: {users}"


def _module_or_none(path: Path) -> str | None:
    return module_name(path) if path.is_relative_to(PACKAGE) else None


def _all_python_files() -> list[Path]:
    files = []
    for folder in ("stabkit", "tests", "scripts", "benchmarks"):
        files += sorted((ROOT / folder).rglob("*.py"))
    return files


def test_no_module_takes_another_modules_underscore_names():
    taken = []
    for path in _all_python_files():
        module = _module_or_none(path)
        tree = ast.parse(path.read_text(encoding="utf-8"))
        aliases = {}                          # local name -> stabkit module it stands for
        for line, target, name in imports(path, module):
            if name is not None and name.startswith("_") and not name.startswith("__") \
                    and target != module:
                taken.append(f"{path.relative_to(ROOT)}:{line} takes {name} from "
                             f"stabkit.{target}")
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.startswith("stabkit"):
                        aliases[alias.asname or alias.name] = alias.name
            elif isinstance(node, ast.ImportFrom) and node.module and \
                    (node.module.startswith("stabkit") or node.level):
                target = _target(node, module or "", path.name == "__init__.py") \
                    if node.level else node.module.removeprefix("stabkit").removeprefix(".")
                for alias in node.names:
                    sub = f"{target}.{alias.name}" if target else alias.name
                    if sub in modules():
                        aliases[alias.asname or alias.name] = sub
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") \
                    and not node.attr.startswith("__"):
                base = node.value
                dotted = []
                while isinstance(base, ast.Attribute):
                    dotted.append(base.attr)
                    base = base.value
                if isinstance(base, ast.Name) and base.id in aliases:
                    taken.append(f"{path.relative_to(ROOT)}:{node.lineno} uses "
                                 f"{'.'.join([base.id, *reversed(dotted), node.attr])}")
    assert not taken, "\n".join(taken)


@pytest.mark.parametrize("source, module, wrong", [
    ("from .cli import main\n", "fluids", "imports cli"),
    ("from .film.incompressible import ReynoldsProblem\n", "design", "imports a solver"),
])
def test_the_checks_catch_an_upward_import(tmp_path, source, module, wrong):
    """The layer check itself: an upward import planted in a copy of a module is found."""
    path = tmp_path / "planted.py"
    path.write_text(source)
    found = [t for _, t, _ in imports(path, module)]
    assert found and all(layer_of(t) > layer_of(module) for t in found), wrong
