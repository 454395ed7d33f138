"""Every public name of the library is documented, the way python-control's ``docstrings_test.py`` checks its own.

For each public package, every name of its ``__all__`` exists, and every function and class in it has a
docstring whose summary is one sentence on the first line. Every parameter of a function, of a class's
constructor and of a class's public methods is documented in a numpydoc ``Parameters`` (or ``Other Parameters``)
section. A class may document its fields (a dataclass's, a named tuple's) as ``Attributes``. An entry
``gears (or modes) : ...`` documents an alias too, and ``**kwargs`` the keyword arguments. A documented
parameter the signature does not have is stale. An old name kept working says that it is one.

ruff's pydocstyle rules (``D``, numpy convention) check the form of every docstring of the library; this test
checks what they cannot: the public surface, and that the parameters match the signatures.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import inspect
import re
from collections.abc import Callable, Iterator
from types import ModuleType
from typing import Any

import pytest

PACKAGES = [
    "gearspace",
    "gearspace.core",
    "gearspace.transmission",
    "gearspace.analysis",
    "gearspace.export",
    "gearspace.study",
    "gearspace.data",
    "gearspace.api",
]
SWEEP_IN_PROGRESS = pytest.mark.xfail(strict=False, reason="docstring sweep in progress")


def packages(*in_progress: str) -> list[Any]:
    """The packages as test parameters, those whose docstrings are being swept (issue 17) marked xfail."""
    return [pytest.param(name, marks=SWEEP_IN_PROGRESS) if name in in_progress else name for name in PACKAGES]


# Old names kept working (issue 17), and the name each now has.
OLD_NAMES = {
    "analyze_modes": "analyze_shift_table",
    "ModeAnalysis": "ShiftTableAnalysis",
    "ModeResult": "GearResult",
    "Mode": "VibrationMode",
}
SAYS_OLD_NAME = re.compile(r"\b(old|first|former) name\b|\bname before\b|\bdeprecated\b", re.IGNORECASE)

SECTION = re.compile(r"^(?P<title>[A-Z][A-Za-z ]*)\n-{3,}\n", re.MULTILINE)
PARAMETER_SECTIONS = ("Parameters", "Other Parameters")
NAME = re.compile(r"\*{0,2}[A-Za-z_][A-Za-z0-9_]*")


def module_of(package: str) -> ModuleType:
    return importlib.import_module(package)


def public_names(package: str) -> list[str]:
    names: list[str] = module_of(package).__all__
    return names


def own_docstring(obj: Any) -> str | None:
    """The object's own docstring, cleaned; None without one (a dataclass's generated ``Name(field, ...)`` too)."""
    raw = vars(obj).get("__doc__") if inspect.isclass(obj) else getattr(obj, "__doc__", None)
    if not isinstance(raw, str) or not raw.strip():
        return None
    if inspect.isclass(obj) and raw.startswith(f"{obj.__name__}("):
        return None
    return inspect.cleandoc(raw)


def sections(doc: str) -> dict[str, str]:
    """The numpydoc sections of a docstring by title (``Parameters``, ``Returns``, ...), each one's body."""
    found = list(SECTION.finditer(doc))
    return {
        m.group("title"): doc[m.end() : found[k + 1].start() if k + 1 < len(found) else len(doc)]
        for k, m in enumerate(found)
    }


def entries(body: str) -> Iterator[tuple[list[str], list[str]]]:
    """The names of each entry of a section, and the parameters' among them (not the aliases in parentheses).

    ``a, b : int`` documents ``a`` and ``b``; ``gears (or modes) : ...`` documents ``gears`` and its alias.
    """
    for line in body.splitlines():
        if line and not line[0].isspace():
            head = line.split(" : ", 1)[0]
            names = [name.lstrip("*") for name in NAME.findall(head) if name != "or"]
            parameters = [name.lstrip("*") for name in NAME.findall(head.split("(", 1)[0])]
            yield names, parameters


def documented(doc: str, titles: tuple[str, ...]) -> tuple[set[str], set[str]]:
    """Every name the sections document (aliases too), and the names given as parameters (not as attributes)."""
    names: set[str] = set()
    primary: set[str] = set()
    for title, body in sections(doc).items():
        if title in titles:
            for entry, parameters in entries(body):
                names.update(entry)
                if title in PARAMETER_SECTIONS:
                    primary.update(parameters)
    return names, primary


def summary_problem(doc: str) -> str | None:
    """What is wrong with the docstring's summary, or None: one sentence on the first line."""
    first = doc.split("\n\n", 1)[0]
    if "\n" in first:
        return "its summary is more than one line"
    if not first.endswith("."):
        return "its summary does not end with a period"
    if first[:1].islower():
        return "its summary starts with a lower case letter"
    return None


def parameters(function: Callable[..., Any]) -> list[inspect.Parameter]:
    """The parameters to document: all but ``self``/``cls`` and private ones (a leading ``_``)."""
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):  # a builtin without a signature
        return []
    return [p for p in signature.parameters.values() if p.name not in ("self", "cls") and not p.name.startswith("_")]


def parameter_problems(where: str, params: list[inspect.Parameter], doc: str, titles: tuple[str, ...]) -> list[str]:
    names, primary = documented(doc, titles)
    problems = [
        f"{where}: parameter {p.name!r} is not documented in {titles[0]}" for p in params if p.name not in names
    ]
    if not any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params):
        given = {p.name for p in params}
        problems += [f"{where}: documents {name!r}, which is no parameter" for name in sorted(primary - given)]
    return problems


def has_own_constructor(cls: type) -> bool:
    """Whether the class's constructor is the library's (not ``Exception``'s, ``Enum``'s or pydantic's)."""
    if dataclasses.is_dataclass(cls) or (issubclass(cls, tuple) and hasattr(cls, "_fields")):
        return True
    for klass in cls.__mro__:
        init = vars(klass).get("__init__")
        if init is not None:
            return inspect.isfunction(init) and init.__module__.startswith("gearspace")
    return False


def function_problems(where: str, function: Callable[..., Any]) -> list[str]:
    doc = own_docstring(function)
    if doc is None:
        return [f"{where}: no docstring"]
    problem = summary_problem(doc)
    return ([f"{where}: {problem}"] if problem else []) + parameter_problems(
        where, parameters(function), doc, PARAMETER_SECTIONS
    )


def class_problems(where: str, cls: type) -> list[str]:
    doc = own_docstring(cls)
    if doc is None:
        return [f"{where}: no docstring"]
    problems = [f"{where}: {problem}"] if (problem := summary_problem(doc)) else []
    if has_own_constructor(cls):
        init_doc = own_docstring(vars(cls)["__init__"]) if "__init__" in vars(cls) else None
        problems += parameter_problems(
            where,
            parameters(cls),
            doc + "\n\n" + (init_doc or ""),
            (*PARAMETER_SECTIONS, "Attributes"),
        )
    for name, member in vars(cls).items():
        if name.startswith("_"):
            continue
        getter = member.fget if isinstance(member, property) else getattr(member, "func", None)
        if isinstance(member, (property, functools.cached_property)) and getter is not None:
            getter_doc = own_docstring(getter)
            if getter_doc is None:
                problems.append(f"{where}.{name}: no docstring")
            elif problem := summary_problem(getter_doc):
                problems.append(f"{where}.{name}: {problem}")
            continue
        function = member.__func__ if isinstance(member, (staticmethod, classmethod)) else member
        if inspect.isfunction(function):
            problems += function_problems(f"{where}.{name}", function)
    return problems


def problems_of(package: str) -> list[str]:
    """Every problem of the docstrings of the package's public functions and classes (not of its data)."""
    module = module_of(package)
    problems: list[str] = []
    for name in public_names(package):
        obj = getattr(module, name)
        if name in OLD_NAMES:
            continue  # documented under its new name (test_old_names_say_so)
        if inspect.isclass(obj):
            problems += class_problems(f"{package}.{name}", obj)
        elif inspect.isfunction(obj):
            problems += function_problems(f"{package}.{name}", obj)
    return problems


@pytest.mark.parametrize("package", PACKAGES)
def test_every_name_in_all_exists(package: str) -> None:
    module = module_of(package)
    assert isinstance(getattr(module, "__all__", None), list), f"{package} has no __all__"
    names = public_names(package)
    assert len(set(names)) == len(names), f"{package}.__all__ names a name twice"
    assert [name for name in names if not hasattr(module, name)] == []


@pytest.mark.parametrize("package", packages())
def test_public_functions_and_classes_are_documented(package: str) -> None:
    problems = problems_of(package)
    assert problems == [], f"{len(problems)} problems:\n" + "\n".join(problems)


@pytest.mark.parametrize("package", PACKAGES)
def test_old_names_say_so(package: str) -> None:
    module = module_of(package)
    for old, new in OLD_NAMES.items():
        if old not in public_names(package):
            continue
        obj = getattr(module, old)
        doc = own_docstring(obj) or ""
        # An alias (the new object under the old name) names the old name in the new one's docstring.
        names_it = obj.__name__ == old or re.search(rf"\b{old}\b", doc)
        assert names_it and SAYS_OLD_NAME.search(doc), f"{package}.{old} (now {new}) does not say it is the old name"


def test_the_checks_find_what_they_should() -> None:
    """The checks themselves: an undocumented, a stale and an aliased parameter, and a two-line summary."""

    def documented_well(gears: int, *, models: bool = False, **options: Any) -> None:
        """Analyze the gears.

        Parameters
        ----------
        gears (or modes) : int
            The gears.
        models : bool
            Whether to build models.
        **options
            Passed on.
        """

    def documented_badly(gears: int, models: bool = False) -> None:
        """Analyze the gears
        of a shift table.

        Parameters
        ----------
        gears : int
            The gears.
        enumerate : bool
            A parameter that was removed.
        """

    assert function_problems("well", documented_well) == []
    assert function_problems("badly", documented_badly) == [
        "badly: its summary is more than one line",
        "badly: parameter 'models' is not documented in Parameters",
        "badly: documents 'enumerate', which is no parameter",
    ]
