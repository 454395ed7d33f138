"""The layer contract of backend/gearspace, read from the source with ``ast`` (no import is run).

Every ``import`` counts: at the top of a module, inside a function, under ``if TYPE_CHECKING:``. An import of
a package is an edge to its ``__init__``; ``from package import name`` is an edge to the submodule
``package.name`` if there is one, else to the package's ``__init__`` (the name is defined there). The parent
packages that Python runs first (``import gearspace.core.model`` runs ``gearspace/__init__`` before) are not
edges: they are how packages load, not what a module uses.

So a package ``__init__`` that re-exports its submodules has edges to them, and a submodule that imports a name
from its own package's ``__init__`` (``from . import helper``, ``from gearspace.core import Model`` inside
``gearspace.core``) closes a circle with it; it must import from the submodule that defines the name
(``from .model import Model``). ``from . import sibling`` (a module) is an edge to the sibling only.

The layers, bottom to top (see CONTRIBUTING.md / TEAM.md): ``gearspace.core`` (the engine) <-
``gearspace.transmission``, ``gearspace.analysis``, ``gearspace.export`` <- ``gearspace.api`` and
``gearspace.__main__``; ``gearspace.version`` and ``gearspace.data`` are leaves that any layer above the
engine may use; ``gearspace`` (the package's ``__init__``) is the facade over the library.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE_DIR = ROOT / "backend" / "gearspace"
PACKAGE = "gearspace"

# The parts of the package (a module or a subpackage under gearspace) and the parts each may import,
# besides itself. A new part fails test_every_module_has_a_layer until it is placed here.
LIBRARY_BELOW_THE_SERVICE = frozenset({"core", "transmission", "analysis", "export", "study", "version", "data"})
ALLOWED_IMPORTS: dict[str, frozenset[str]] = {
    "core": frozenset(),  # the engine imports nothing of the package above it, not even inside functions
    "version": frozenset(),
    "data": frozenset(),
    "transmission": frozenset({"core", "analysis", "export", "version", "data"}),
    "analysis": frozenset({"core", "transmission", "export", "version", "data"}),
    "export": frozenset({"core", "transmission", "analysis", "version", "data"}),
    "study": frozenset({"core", "transmission", "analysis", "version", "data"}),  # parameter studies, above them
    "": LIBRARY_BELOW_THE_SERVICE,  # gearspace/__init__.py, the facade: the library, not the service
    "api": LIBRARY_BELOW_THE_SERVICE | {""},
    "__main__": LIBRARY_BELOW_THE_SERVICE | {"", "api"},
}


@dataclass(frozen=True)
class Import:
    """One imported module (or one name imported from a module), where it is written."""

    importer: str  # the module that imports
    target: str  # the module imported (dotted), resolved
    names: tuple[str, ...]  # the names taken from it (``from target import a, b``), empty for ``import target``
    line: int
    in_function: bool

    def where(self) -> str:
        place = "inside a function" if self.in_function else "at module level"
        return f"{self.importer} (line {self.line}, {place})"


def module_name(path: Path, top: Path, package: str) -> str:
    """The dotted name of the module at ``path`` in the tree rooted at ``top`` (the directory of ``package``)."""
    parts = [package, *path.relative_to(top).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules_of(top: Path, package: str) -> dict[str, Path]:
    """Every module of the tree rooted at ``top`` by dotted name."""
    return {module_name(p, top, package): p for p in sorted(top.rglob("*.py")) if "__pycache__" not in p.parts}


def resolve(importer: str, is_package: bool, module: str | None, level: int) -> str:
    """The absolute module of ``from <level dots><module> import ...`` written in ``importer``."""
    if level == 0:
        return module or ""
    base = importer.split(".") if is_package else importer.split(".")[:-1]
    base = base[: len(base) - (level - 1)]
    return ".".join([*base, module] if module else base)


def function_spans(tree: ast.AST) -> list[tuple[int, int]]:
    """The line spans of every function (its body runs later, when it is called)."""
    return [
        (node.lineno, node.end_lineno or node.lineno)
        for node in ast.walk(tree)
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda)
    ]


def imports_of(name: str, path: Path) -> Iterator[Import]:
    """Every import statement of one module, wherever it is written (``ast.walk`` visits every block)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    is_package = path.name == "__init__.py"
    spans = function_spans(tree)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import | ast.ImportFrom):
            inside = any(start < node.lineno <= end for start, end in spans)
            if isinstance(node, ast.Import):
                for alias in node.names:
                    yield Import(name, alias.name, (), node.lineno, inside)
            else:
                target = resolve(name, is_package, node.module, node.level)
                yield Import(name, target, tuple(a.name for a in node.names), node.lineno, inside)


def module_edges(imp: Import, modules: dict[str, Path]) -> set[str]:
    """The modules of ``modules`` that one import uses (see the module docstring for packages)."""
    edges: set[str] = set()
    if imp.names:
        for name in imp.names:
            submodule = f"{imp.target}.{name}"
            edges.add(submodule if submodule in modules else imp.target)
    else:
        edges.add(imp.target)
    # a dotted name that is no module of ours: its longest prefix that is one (or nothing, outside the package)
    found = set()
    for edge in edges:
        while edge and edge not in modules:
            edge = edge.rpartition(".")[0]
        if edge:
            found.add(edge)
    return found


@dataclass(frozen=True)
class Package:
    """A package's modules (dotted name -> file) and every import written in them."""

    modules: dict[str, Path]
    imports: list[Import]

    @classmethod
    def read(cls, top: Path, package: str) -> Package:
        modules = modules_of(top, package)
        return cls(modules, [imp for name, path in modules.items() for imp in imports_of(name, path)])

    def edges(self, imp: Import) -> set[str]:
        """The package's modules one import uses."""
        return module_edges(imp, self.modules)

    def graph(self) -> dict[str, set[str]]:
        """Module -> the package's modules it imports (edges to itself left out)."""
        edges: dict[str, set[str]] = {name: set() for name in self.modules}
        for imp in self.imports:
            edges[imp.importer] |= self.edges(imp) - {imp.importer}
        return edges


def part_of(module: str) -> str:
    """The part of the package a module belongs to: ``gearspace.core.model`` -> ``core``; the facade -> ``""``."""
    return module.split(".")[1] if "." in module else ""


def strongly_connected(edges: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's strongly connected components of the graph, each sorted (iterative: no recursion limit)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []
    for root in sorted(edges):
        if root in index:
            continue
        work: list[tuple[str, Iterator[str]]] = [(root, iter(sorted(edges[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, successors = work[-1]
            advanced = False
            for successor in successors:
                if successor not in index:
                    index[successor] = low[successor] = len(index)
                    stack.append(successor)
                    on_stack.add(successor)
                    work.append((successor, iter(sorted(edges[successor]))))
                    advanced = True
                    break
                if successor in on_stack:
                    low[node] = min(low[node], index[successor])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                components.append(sorted(component))
    return components


def engine_violations(package: Package) -> list[str]:
    """(a) Imports of the engine (``core``) of anything of the package outside it."""
    return [
        f"{imp.where()} imports {edge}"
        for imp in package.imports
        if part_of(imp.importer) == "core"
        for edge in sorted(package.edges(imp))
        if part_of(edge) != "core"
    ]


def layer_violations(package: Package) -> list[str]:
    """(b) Imports of a part that ALLOWED_IMPORTS does not allow it."""
    violations = []
    for imp in package.imports:
        source = part_of(imp.importer)
        for edge in sorted(package.edges(imp)):
            target = part_of(edge)
            if target != source and target not in ALLOWED_IMPORTS.get(source, frozenset()):
                violations.append(f"{imp.where()} imports {edge} ({source or 'gearspace'} -> {target or 'gearspace'})")
    return violations


def circles(package: Package) -> list[str]:
    """(c) The circles of the import graph, each with the imports that close it."""
    described = []
    for component in strongly_connected(package.graph()):
        if len(component) < 2:
            continue
        members = set(component)
        closing = [
            f"\n      {imp.where()} imports {edge}"
            for imp in package.imports
            if imp.importer in members
            for edge in sorted(package.edges(imp) & members - {imp.importer})
        ]
        described.append(" <-> ".join(component) + "".join(closing))
    return described


def private_imports(package: Package) -> list[str]:
    """(d) ``from m import _name``: a private name taken out of its module (dunder names are not private)."""
    return [
        f"{imp.where()} imports {name} from {imp.target}"
        for imp in package.imports
        for name in imp.names
        if name.startswith("_") and not (name.startswith("__") and name.endswith("__"))
    ]


GEARSPACE = Package.read(PACKAGE_DIR, PACKAGE)
FIRST_PARTY_TREES = {
    "gearspace": PACKAGE_DIR,
    "tests": ROOT / "tests",
    "benchmarks": ROOT / "benchmarks",
    "tools": ROOT / "tools",
}


def test_the_graph_is_read() -> None:
    """The reading itself: the modules are found and relative imports resolve (a guard for the tests below)."""
    expected = {"gearspace", "gearspace.core", "gearspace.core.model", "gearspace.api", "gearspace.__main__"}
    assert expected <= set(GEARSPACE.modules)
    assert "gearspace.core" in GEARSPACE.graph()["gearspace"]  # from .core import (...)
    assert resolve("gearspace.core.model", False, "topology", 1) == "gearspace.core.topology"
    assert resolve("gearspace.core.parse", True, None, 2) == resolve("gearspace.core.parse.numbers", False, None, 2)
    assert resolve("gearspace.core.parse.numbers", False, "model", 2) == "gearspace.core.model"
    assert strongly_connected({"a": {"b"}, "b": {"a", "c"}, "c": set()}) == [["c"], ["a", "b"]]


def test_the_checks_find_what_they_look_for(tmp_path: Path) -> None:
    """Each check on a small package written to break it: so a passing check below means something."""
    files = {
        "__init__.py": "from .core import model\n",
        "core/__init__.py": "from .model import Model\nfrom .topology import Shaft\n",
        # an import inside a function, and one for the type checker only: both count
        "core/model.py": (
            "from typing import TYPE_CHECKING\n"
            "if TYPE_CHECKING:\n    from ..analysis import linear\n"
            "class Model:\n    def export(self):\n        from gearspace.export import fmu\n"
        ),
        # a submodule taking a name from its own package's __init__: a circle with it
        "core/topology.py": "from . import Model\nfrom .model import _private\n",
        "export/__init__.py": "",
        "export/fmu.py": "import gearspace.api.settings\n",
        "analysis/__init__.py": "",
        "analysis/linear.py": "",
        "api/__init__.py": "",
        "api/settings.py": "",
    }
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    package = Package.read(tmp_path, "gearspace")
    assert engine_violations(package) == [
        "gearspace.core.model (line 3, at module level) imports gearspace.analysis.linear",
        "gearspace.core.model (line 6, inside a function) imports gearspace.export.fmu",
    ]
    assert layer_violations(package) == [
        "gearspace.core.model (line 3, at module level) imports gearspace.analysis.linear (core -> analysis)",
        "gearspace.core.model (line 6, inside a function) imports gearspace.export.fmu (core -> export)",
        "gearspace.export.fmu (line 1, at module level) imports gearspace.api.settings (export -> api)",
    ]
    assert [c.splitlines()[0] for c in circles(package)] == ["gearspace.core <-> gearspace.core.topology"]
    assert private_imports(package) == [
        "gearspace.core.topology (line 2, at module level) imports _private from gearspace.core.model"
    ]


def test_the_engine_imports_nothing_above_it() -> None:
    """(a) gearspace.core imports nothing of gearspace outside gearspace.core, not even inside functions."""
    violations = engine_violations(GEARSPACE)
    assert not violations, "the engine imports from above it:\n  " + "\n  ".join(violations)


def test_every_part_has_a_layer() -> None:
    """Each part of the package is placed in the layers (ALLOWED_IMPORTS), so a new one is placed on purpose."""
    unplaced = sorted({part_of(m) for m in GEARSPACE.modules} - set(ALLOWED_IMPORTS))
    assert not unplaced, f"place these parts of gearspace in ALLOWED_IMPORTS of {__name__}: {unplaced}"


def test_the_layers_hold() -> None:
    """(b) Each part imports only the parts below it: no library module imports the service, none the CLI."""
    violations = layer_violations(GEARSPACE)
    assert not violations, "imports against the layers:\n  " + "\n  ".join(violations)


def test_no_circle_among_modules() -> None:
    """(c) The import graph of the modules has no circle (strongly connected component of more than one)."""
    found = circles(GEARSPACE)
    assert not found, "circles among the modules:\n  " + "\n  ".join(found)


@pytest.mark.parametrize("tree", sorted(FIRST_PARTY_TREES))
def test_no_private_name_is_imported_from_another_module(tree: str) -> None:
    """(d) ``from m import _name`` takes a private name out of its module: a shared helper gets a public name."""
    violations = private_imports(Package.read(FIRST_PARTY_TREES[tree], tree))
    assert not violations, "private names imported from another module:\n  " + "\n  ".join(violations)
