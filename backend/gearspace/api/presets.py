"""The example documents and the topology schema the service serves (and shows in its OpenAPI spec)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any


class Presets:
    """The example documents of ``schema_dir/examples`` by file stem, and the topology JSON Schema.

    Parameters
    ----------
    schema_dir
        The directory of ``topology.schema.json`` and ``examples/*.json`` (``GEARSPACE_SCHEMA_DIR``).
    """

    def __init__(self, schema_dir: Path) -> None:
        self.documents: dict[str, dict[str, Any]] = {}
        for path in sorted((schema_dir / "examples").glob("*.json")):
            self.documents[path.stem] = json.loads(path.read_text(encoding="utf-8"))
        self.schema: dict[str, Any] = json.loads((schema_dir / "topology.schema.json").read_text(encoding="utf-8"))
