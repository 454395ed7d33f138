"""The README's examples work as written, and so do the Examples of the package's docstrings."""

from __future__ import annotations

import doctest
import importlib
import json
import pkgutil
import re
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

import gearspace
import gearspace.analysis
import gearspace.core
import gearspace.export
import gearspace.study
from tests.helpers import ROOT, present

DOCTEST_FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
# The engine's modules and the package; the service's modules (gearspace.api) have no examples. The examples load
# the presets with gearspace.example(...), never a path into the checkout: they run from an empty directory.
DOCUMENTED_MODULES = (
    ["gearspace", "gearspace.analysis", "gearspace.export", "gearspace.data"]
    + [m.name for m in pkgutil.walk_packages(gearspace.core.__path__, "gearspace.core.")]  # and gearspace.core.parse.*
    + [f"gearspace.export.{m.name}" for m in pkgutil.iter_modules(gearspace.export.__path__)]
    + [f"gearspace.analysis.{m.name}" for m in pkgutil.iter_modules(gearspace.analysis.__path__)]
    + ["gearspace.transmission"]
    + [f"gearspace.transmission.{m.name}" for m in pkgutil.iter_modules(gearspace.transmission.__path__)]
    + ["gearspace.study"]
    + [f"gearspace.study.{m.name}" for m in pkgutil.iter_modules(gearspace.study.__path__)]
)


def python_section() -> str:
    text = (ROOT / "README.md").read_text()
    start = text.index("## Use it from Python")
    return text[start : text.index("\n## ", start + 1)]


def run_doctest(test: doctest.DocTest) -> None:
    runner = doctest.DocTestRunner(optionflags=DOCTEST_FLAGS)
    report: list[str] = []
    runner.run(test, out=report.append)
    assert runner.failures == 0, "".join(report)


@pytest.mark.parametrize("title", ["## Analyze a transmission", "## Dynamics"])
def test_readme_sessions_of_the_analyses(monkeypatch: pytest.MonkeyPatch, title: str) -> None:
    """The sessions of "Analyze a transmission" and "Dynamics" print what the README shows (each by itself)."""
    monkeypatch.chdir(ROOT)
    text = (ROOT / "README.md").read_text()
    start = text.index(title)
    section = text[start : text.index("\n## ", start + 1)]
    sessions = re.findall(r"```pycon\n(.*?)```", section, re.S)
    assert sessions
    parser = doctest.DocTestParser()
    for i, session in enumerate(sessions):
        run_doctest(parser.get_doctest(session, {}, f"README {title} ({i + 1})", "README.md", 0))


def test_readme_document_example_is_valid() -> None:
    text = (ROOT / "README.md").read_text()
    block = re.search(r"```json\n(.*?)```", text, re.S)
    assert block is not None
    model = gearspace.build_model(json.loads(block.group(1)))
    assert model.coordinates == ("out",)
    assert model.warnings == []


def test_readme_python_example() -> None:
    model = gearspace.build_model(ROOT / "shared-schema" / "examples" / "paper_fig3.json")
    assert model.coordinates == ("w1", "w4", "w5", "fs")
    assert present(model["J_x"].latex).startswith(r"\left[")
    assert set(model.to_dict()["matrices"]) == set(gearspace.MATRIX_NAMES)


def test_readme_python_blocks_run(monkeypatch: pytest.MonkeyPatch) -> None:
    """The Python block runs as it is, and the session after it prints what the README shows."""
    monkeypatch.chdir(ROOT)
    section = python_section()
    code = re.search(r"```python\n(.*?)```", section, re.S)
    session = re.search(r"```pycon\n(.*?)```", section, re.S)
    assert code is not None and session is not None
    namespace: dict[str, Any] = {}
    exec(compile(code.group(1), "README.md", "exec"), namespace)
    assert namespace["model"].coordinates == ("w1", "w4", "w5", "fs")
    assert isinstance(namespace["doc"], dict)
    test = doctest.DocTestParser().get_doctest(session.group(1), namespace, "README.md (pycon)", "README.md", 0)
    assert len(test.examples) >= 10
    run_doctest(test)


@pytest.mark.parametrize("name", DOCUMENTED_MODULES)
def test_docstring_examples(name: str, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.chdir(tmp_path)  # outside the checkout: a path like "shared-schema/..." would not be found
    module: ModuleType = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    for test in finder.find(module, name):
        run_doctest(test)


def test_public_api_has_examples() -> None:
    """The public entry points carry Examples that the test above runs."""
    finder = doctest.DocTestFinder(exclude_empty=True)
    tested = {t.name for name in DOCUMENTED_MODULES for t in finder.find(importlib.import_module(name), name)}
    for expected in (
        "gearspace",
        "gearspace.core.build.build_model",
        "gearspace.core.build.validate",
        "gearspace.core.build.load",
        "gearspace.core.migrate.migrate",
        "gearspace.core.model.Model",
        "gearspace.core.matrix.LabeledMatrix",
        "gearspace.core.matrix.LabeledMatrix.entry",
        "gearspace.core.diagnostics.TopologyError",
    ):
        assert expected in tested, expected
