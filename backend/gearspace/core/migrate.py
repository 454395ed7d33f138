"""Documents of older schema versions brought forward, one version at a time.

Like tldraw's store migrations: ``MIGRATIONS[n]`` takes a document of ``schema_version`` n to
n + 1, and :func:`migrate` applies the steps from the document's version up to
``SCHEMA_VERSION``. The editor has the same chain (``frontend/src/model/migrate.ts``), and
``shared-schema/migrations.json`` holds the cases both sides are tested on, so that a file the
editor opens and the service reads is the same document.

Version 1 is the first format, so the chain is empty today. When the format changes: raise
``SCHEMA_VERSION`` and the schema's ``const``, add the step here and in the editor, and add a
case with an old document and its migrated form to ``shared-schema/migrations.json``.
A document of a newer version than this one is refused with a clear message, never guessed at.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Mapping
from typing import Any

from .diagnostics import Code, Diagnostic, TopologyError, error
from .topology import SCHEMA_VERSION

Document = dict[str, Any]
Migration = Callable[[Document], Document]

FIRST_SCHEMA_VERSION = 1
# From version n to n + 1 (each step gets a copy it may change, and returns the document).
MIGRATIONS: Mapping[int, Migration] = {}


def migrate_document(
    doc: object,
    *,
    migrations: Mapping[int, Migration] = MIGRATIONS,
    current: int = SCHEMA_VERSION,
    first: int = FIRST_SCHEMA_VERSION,
) -> tuple[object, list[Diagnostic]]:
    """``doc`` at version ``current``, and the errors that keep it from getting there.

    Anything that is not an object comes back unchanged without errors (the parser says what
    is wrong with it). A document already at ``current`` comes back as it is (not copied).
    """
    if not isinstance(doc, dict):
        return doc, []
    if "schema_version" not in doc:
        return doc, [
            error(
                Code.MISSING_FIELD,
                f"The document has no 'schema_version'; this version of Gearspace reads schema_version {current}"
                + (f" (and older ones from {first})." if first < current else "."),
                path="/schema_version",
            )
        ]
    raw = doc["schema_version"]
    # a float such as 1.0 is a version; inf, nan and 1.5 are not (is_integer is False for them)
    whole = isinstance(raw, int) and not isinstance(raw, bool)
    if not whole and not (isinstance(raw, float) and raw.is_integer()):
        return doc, [
            error(
                Code.UNSUPPORTED_SCHEMA_VERSION,
                f"schema_version {_short(raw)} is not a version number; this version of Gearspace reads "
                f"schema_version {current}.",
                path="/schema_version",
            )
        ]
    version = int(raw)
    if version > current:
        return doc, [
            error(
                Code.UNSUPPORTED_SCHEMA_VERSION,
                f"The document was written by a newer version of Gearspace (schema_version {_short(version)}); "
                f"this version reads schema_version {current} and older. Update Gearspace to read it.",
                path="/schema_version",
            )
        ]
    if version < first:
        return doc, [
            error(
                Code.UNSUPPORTED_SCHEMA_VERSION,
                f"schema_version {_short(version)} does not exist; the first version is {first} and this version "
                f"of Gearspace reads schema_version {current}.",
                path="/schema_version",
            )
        ]
    if version == current:
        return doc, []
    out: Document = copy.deepcopy(doc)
    for step in range(version, current):
        out = migrations[step](out)
        out["schema_version"] = step + 1
    return out, []


def _short(value: object) -> str:
    """A value for a message: a 4000-digit number is not repeated in full."""
    text = repr(value)
    return text if len(text) <= 40 else f"{text[:20]}...({len(text)} characters)"


def migrate(doc: Mapping[str, Any]) -> Document:
    """The topology document ``doc`` at the current ``schema_version``.

    Parameters
    ----------
    doc : mapping
        A topology document of this or an older ``schema_version``.

    Returns
    -------
    dict
        A new document at ``SCHEMA_VERSION`` when ``doc`` is older; ``doc`` itself (as a dict)
        when it is current.

    Raises
    ------
    TopologyError
        When the version is missing, not a number, unknown, or newer than this Gearspace reads.

    Examples
    --------
    >>> migrate({"schema_version": 1, "components": []})
    {'schema_version': 1, 'components': []}
    """
    out, errors = migrate_document(dict(doc) if not isinstance(doc, dict) else doc)
    if errors:
        raise TopologyError(tuple(errors))
    assert isinstance(out, dict)
    return out
