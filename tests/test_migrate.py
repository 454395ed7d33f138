"""schema_version: documents brought forward by gearspace.migrate, the same way as in the editor."""

from __future__ import annotations

import copy
import json
from typing import Any

import pytest

import gearspace
from gearspace import Code
from gearspace.core.migrate import MIGRATIONS, migrate_document
from gearspace.core.topology import SCHEMA_VERSION
from tests.helpers import EXAMPLES, ROOT

SHARED = json.loads((ROOT / "shared-schema" / "migrations.json").read_text(encoding="utf-8"))


def test_the_shared_cases_are_for_this_version() -> None:
    assert SHARED["current_version"] == SCHEMA_VERSION
    # every step from the first version up to this one exists
    assert sorted(MIGRATIONS) == list(range(1, SCHEMA_VERSION))


@pytest.mark.parametrize("case", SHARED["cases"], ids=lambda c: c["name"])
def test_shared_case(case: dict[str, Any]) -> None:
    original = copy.deepcopy(case["document"])
    if "error" in case:
        with pytest.raises(gearspace.TopologyError) as info:
            gearspace.migrate(case["document"])
        assert [d.code.value for d in info.value.errors] == [case["error"]]
        assert info.value.errors[0].path == "/schema_version"
        # the service reports the same error (and only that, the documents being valid otherwise)
        assert [d.code.value for d in gearspace.validate(case["document"]) if d.is_error] == [case["error"]]
    else:
        assert gearspace.migrate(case["document"]) == case["migrated"]
        assert [d for d in gearspace.validate(case["document"]) if d.is_error] == []
    assert case["document"] == original  # never changed in place


def test_a_newer_document_says_to_update() -> None:
    with pytest.raises(gearspace.TopologyError, match="newer version of Gearspace") as info:
        gearspace.migrate({"schema_version": SCHEMA_VERSION + 1, "components": []})
    (d,) = info.value.diagnostics
    assert (d.code.value, d.path) == ("unsupported_schema_version", "/schema_version")


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.json")), ids=lambda p: p.stem)
def test_shipped_examples_are_current(path: Any) -> None:
    doc = json.loads(path.read_text(encoding="utf-8"))
    assert gearspace.migrate(doc) is doc


# -- the chain, with steps made up for the test (version 1 is the first format: none ship yet) --


def _rename_inertia(doc: dict[str, Any]) -> dict[str, Any]:
    for c in doc["components"]:
        if "J" in c:
            c["inertia"] = c.pop("J")
    return doc


def _add_name(doc: dict[str, Any]) -> dict[str, Any]:
    doc.setdefault("name", "migrated")
    return doc


CHAIN = {1: _rename_inertia, 2: _add_name}


def test_steps_run_in_order_from_the_document_version() -> None:
    old = {"schema_version": 1, "components": [{"id": "s", "type": "rigid_shaft", "J": 2, "damping": 0}]}
    kept = copy.deepcopy(old)
    out, errors = migrate_document(old, migrations=CHAIN, current=3)
    assert errors == []
    assert out == {
        "schema_version": 3,
        "components": [{"id": "s", "type": "rigid_shaft", "damping": 0, "inertia": 2}],
        "name": "migrated",
    }
    assert old == kept  # the steps work on a copy

    from_two, _ = migrate_document({"schema_version": 2, "components": [], "name": "x"}, migrations=CHAIN, current=3)
    assert from_two == {"schema_version": 3, "components": [], "name": "x"}


def test_non_documents_are_left_to_the_parser() -> None:
    assert migrate_document([1, 2]) == ([1, 2], [])
    assert [d.code for d in gearspace.validate([1, 2])] == [Code.INVALID_DOCUMENT]  # type: ignore[arg-type]
