"""The data shipped inside the package: the example documents, the topology JSON Schema, the migration cases.

``gearspace.example(name)`` gives one example document (a preset of the editor) and ``gearspace.examples()``
their names, so that a Gearspace installed anywhere, outside the repository, can load and build them:

>>> import gearspace
>>> gearspace.examples()
['eight_speed_automatic', 'eight_speed_drivetrain', 'paper_fig3', 'ravigneaux', 'simple_planetary', ...]
>>> document = gearspace.example("paper_fig3")
>>> document["name"]
'Paper Fig. 3: conventional drivetrain with differential'
>>> gearspace.build_model(document).coordinates
('w1', 'w4', 'w5', 'fs')

Where the files live: ``shared-schema/`` at the top of the repository stays the one copy, the contract that
the editor (its build, its tests, its generators) and the tests read. ``shared-schema`` here is a relative
symbolic link to it (``../../../shared-schema``), so the package sees the same directory (the layout that
``GEARSPACE_SCHEMA_DIR`` names: ``topology.schema.json``, ``migrations.json``, ``examples/*.json``). A wheel
built from ``backend/`` in the checkout, or in the Dockerfile (which copies ``backend/`` and ``shared-schema/``
side by side), holds those files themselves: setuptools follows the link when it copies the package data
(``backend/pyproject.toml``; ``tests/test_wheel.py`` installs such a wheel outside the checkout). A new
example is a new file in ``shared-schema/examples/``; nothing here changes. (The link's name is no Python
identifier on purpose: a directory ``examples`` here would read to mypy as a namespace package shadowing
:func:`examples`.)
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

__all__ = ["SCHEMA_DIR", "example", "examples"]

SCHEMA_DIR = Path(__file__).resolve().parent / "shared-schema"
"""The directory of ``topology.schema.json``, ``migrations.json`` and ``examples/*.json`` (the service's
default ``GEARSPACE_SCHEMA_DIR``)."""

EXAMPLES_DIR = SCHEMA_DIR / "examples"


def examples() -> list[str]:
    """The names of the example documents, sorted.

    Returns
    -------
    list of str
        One name per file of ``examples/`` (its stem: ``paper_fig3.json`` is ``"paper_fig3"``), each accepted by :func:`example`.

    Examples
    --------
    >>> import gearspace
    >>> "eight_speed_automatic" in gearspace.examples()
    True
    """
    return sorted(path.stem for path in EXAMPLES_DIR.glob("*.json"))


def example(name: str) -> dict[str, Any]:
    """One example document (a topology document, as JSON data), a new copy on every call.

    Parameters
    ----------
    name : str
        The example's name, one of :func:`examples` (e.g. ``"paper_fig3"``).

    Returns
    -------
    dict
        The document, ready for :func:`gearspace.build_model`, :func:`gearspace.load` or the service.

    Raises
    ------
    ValueError
        There is no example of that name; the message names the examples there are.

    Examples
    --------
    >>> import gearspace
    >>> model = gearspace.build_model(gearspace.example("simple_planetary"), symbolic=False)
    >>> gearspace.example("paper_fig4")
    Traceback (most recent call last):
    ...
    ValueError: There is no example 'paper_fig4'. The examples are: eight_speed_automatic, eight_speed_drivetrain, ...
    """
    known = examples()
    if name not in known:  # also keeps the name from reaching outside examples/ ("../x")
        raise ValueError(f"There is no example {name!r}. The examples are: {', '.join(known)}.")
    document: dict[str, Any] = json.loads((EXAMPLES_DIR / f"{name}.json").read_text(encoding="utf-8"))
    return document
