"""Generates ``backend/gearspace/core/component_table.py`` from ``shared-schema/topology.schema.json``
(the contract).

::

    .venv/bin/python tools/gen_component_table.py           write component_table.py (make generate)
    .venv/bin/python tools/gen_component_table.py --check   exit 1 when the committed file is stale

The component table (types, ports and the shaft kind each takes, parameters with their kinds,
units and defaults, display names, the limits of ids, symbols and numbers, and the fields that do
not change the model) is read from the schema: its standard keywords (``properties``,
``required``, ``pattern``, ``maxLength``, ``maximum``, the planetary set's ``if``/``then``) and
its ``x-gearspace-*`` annotations (docs/engine.md, "The component table"). The editor's
``frontend/src/model/components.generated.ts`` is generated from the same schema by
``frontend/scripts/gen-types.mjs`` with the same rules; ``tests/test_component_table.py`` checks
that both files are current and hold the same table.

The generated module is data only: its dataclasses (``Limits``, ``ComponentSpec``, ...) are
written by hand in ``backend/gearspace/core/component_spec.py``. This is a development tool, kept
out of the installed package, which only needs the generated module.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
SCHEMA_PATH = ROOT / "shared-schema" / "topology.schema.json"
OUT_PATH = ROOT / "backend" / "gearspace" / "core" / "component_table.py"
PREFIX = "x-gearspace-"


def _resolve(schema: dict[str, Any], node: dict[str, Any]) -> dict[str, Any]:
    """A subschema with its local ``$ref`` (one level) merged in: the node's own keywords win."""
    ref = node.get("$ref")
    if not isinstance(ref, str):
        return node
    assert ref.startswith("#/$defs/"), ref
    target: dict[str, Any] = schema["$defs"][ref.removeprefix("#/$defs/")]
    return {**target, **{k: v for k, v in node.items() if k != "$ref"}}


def _types(node: dict[str, Any]) -> list[str]:
    t = node.get("type", [])
    return [t] if isinstance(t, str) else list(t)


def _required_with_port(definition: dict[str, Any]) -> dict[str, str]:
    """parameter -> port, from ``if ports.<port> is connected then required: [<parameter>]``."""
    out: dict[str, str] = {}
    for branch in definition.get("allOf", []):
        ports = branch.get("if", {}).get("properties", {}).get("ports", {})
        for port in ports.get("required", []):
            for name in branch.get("then", {}).get("required", []):
                out[name] = port
    return out


def _port(schema: dict[str, Any], name: str, node: dict[str, Any], required: bool) -> dict[str, Any]:
    resolved = _resolve(schema, node)
    many = "array" in _types(resolved)
    entry = _resolve(schema, resolved["items"]) if many else resolved
    return {
        "name": name,
        "label": node.get(PREFIX + "label", name.replace("_", " ")),
        "target": node[PREFIX + "target"],
        "side": node[PREFIX + "side"],
        "short": node[PREFIX + "short"],
        "required": required,
        "nullable": "null" in _types(entry),
        "many": many,
    }


def _parameter_kind(schema: dict[str, Any], node: dict[str, Any]) -> str | None:
    resolved = _resolve(schema, node)
    if "array" in _types(resolved):
        resolved = _resolve(schema, resolved["items"])
    kind = resolved.get(PREFIX + "parameter-kind")
    return kind if isinstance(kind, str) else None


def _component(schema: dict[str, Any], ctype: str) -> dict[str, Any]:
    definition = schema["$defs"][ctype]
    properties: dict[str, Any] = definition["properties"]
    required = set(definition.get("required", []))
    with_port = _required_with_port(definition)
    ports: list[dict[str, Any]] = []
    if "ports" in properties:
        ports_node = _resolve(schema, properties["ports"])
        ports_required = set(ports_node.get("required", []))
        ports = [_port(schema, n, p, n in ports_required) for n, p in ports_node["properties"].items()]
    parameters: list[dict[str, Any]] = []
    field_defaults: dict[str, Any] = {}
    neutral: list[str] = []
    for name, node in properties.items():
        if _resolve(schema, node).get(PREFIX + "model-neutral"):
            neutral.append(name)
        kind = _parameter_kind(schema, node)
        if kind is None:
            if PREFIX + "default" in node:
                field_defaults[name] = node[PREFIX + "default"]
            continue
        parameters.append(
            {
                "name": name,
                "display_name": node[PREFIX + "name"],
                "kind": kind,
                "unit": node[PREFIX + "unit"],
                "default": node[PREFIX + "default"],
                "symbol_hint": node[PREFIX + "symbol-hint"],
                "required": name in required,
                "many": "array" in _types(_resolve(schema, node)),
                "required_with_port": with_port.get(name),
            }
        )
    return {
        "type": ctype,
        "name": definition[PREFIX + "name"],
        "group": definition[PREFIX + "group"],
        "summary": definition[PREFIX + "summary"],
        "id_prefix": definition[PREFIX + "id-prefix"],
        "state": bool(definition.get(PREFIX + "state", False)),
        "fields": list(properties),
        "model_neutral": neutral,
        "ports": ports,
        "parameters": parameters,
        "field_defaults": field_defaults,
    }


def component_table(schema: dict[str, Any]) -> dict[str, Any]:
    """The table as JSON data (the same on both sides: see the module docstring)."""
    defs = schema["$defs"]
    top = schema["properties"]
    maximum = {defs[k]["maximum"] for k in ("nonnegative_number", "positive_number")}
    assert len(maximum) == 1, "nonnegative_number and positive_number must share their maximum"
    components = {t: _component(schema, t) for t in defs["component_type"]["enum"]}
    component_neutral = sorted({n for c in components.values() for n in c["model_neutral"]})
    return {
        "limits": {
            "id_pattern": defs["id"]["pattern"],
            "id_max_length": defs["id"]["maxLength"],
            "symbol_pattern": defs["symbol"]["pattern"],
            "symbol_max_length": defs["symbol"]["maxLength"],
            "label_max_length": defs["label"]["maxLength"],
            "name_max_length": top["name"]["maxLength"],
            "description_max_length": top["description"]["maxLength"],
            "parameter_max": maximum.pop(),
            "teeth_min": defs["teeth_number"]["minimum"],
            "teeth_max": defs["teeth_number"]["maximum"],
        },
        "document_fields": list(top),
        "model_neutral": {
            "document": [k for k, v in top.items() if v.get(PREFIX + "model-neutral")],
            "component": component_neutral,
        },
        "components": components,
    }


HEADER = '''"""GENERATED by tools/gen_component_table.py from shared-schema/topology.schema.json: do not edit.

Regenerate with ``make generate`` (``python tools/gen_component_table.py``);
``tests/test_component_table.py`` fails when this file is stale. Its classes are in
``component_spec.py``; what each entry means: docs/engine.md, "The component table".
"""

from __future__ import annotations

from typing import Final

from .component_spec import ComponentSpec, Limits, ModelNeutral, ParameterSpec, PortSpec
'''


def _py(value: Any) -> str:
    if isinstance(value, list):
        return _tuple([_py(v) for v in value])
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_py(k)}: {_py(v)}" for k, v in value.items()) + "}"
    return repr(value)


def _tuple(items: list[str]) -> str:
    return f"({items[0]},)" if len(items) == 1 else "(" + ", ".join(items) + ")"


def _call(cls: str, data: dict[str, Any], nested: dict[str, str]) -> str:
    args = []
    for key, value in data.items():
        if key in nested:
            args.append(f"{key}=" + _tuple([_call(nested[key], v, {}) for v in value]))
        else:
            args.append(f"{key}={_py(value)}")
    return f"{cls}(" + ", ".join(args) + ")"


def render(table: dict[str, Any]) -> str:
    """The Python module's text (formatted with ruff, as the repository is)."""
    lines = [HEADER]
    lines.append(f"LIMITS: Final = {_call('Limits', table['limits'], {})}\n")
    lines.append(f"DOCUMENT_FIELDS: Final = {_py(table['document_fields'])}\n")
    lines.append(f"MODEL_NEUTRAL: Final = {_call('ModelNeutral', table['model_neutral'], {})}\n")
    lines.append("COMPONENTS: Final[dict[str, ComponentSpec]] = {")
    for ctype, spec in table["components"].items():
        call = _call("ComponentSpec", spec, {"ports": "PortSpec", "parameters": "ParameterSpec"})
        lines.append(f"    {ctype!r}: {call},")
    lines.append("}\n")
    text = "\n".join(lines)
    formatted = subprocess.run(
        [sys.executable, "-m", "ruff", "format", "--stdin-filename", str(OUT_PATH), "-"],
        input=text,
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    return formatted.stdout


def generate(schema_path: Path = SCHEMA_PATH) -> str:
    """The text of ``component_table.py`` for the schema at ``schema_path``."""
    return render(component_table(json.loads(schema_path.read_text(encoding="utf-8"))))


def main(argv: list[str]) -> int:
    """Write the module, or with ``--check`` only say whether the committed one is current (exit status 1 if not)."""
    text = generate()
    if "--check" in argv:
        current = OUT_PATH.read_text(encoding="utf-8") if OUT_PATH.exists() else ""
        if current != text:
            print(
                "backend/gearspace/core/component_table.py is out of date with shared-schema/topology.schema.json.\n"
                "Run `make generate` and commit the result.",
                file=sys.stderr,
            )
            return 1
        print("backend/gearspace/core/component_table.py is up to date.")
        return 0
    OUT_PATH.write_text(text, encoding="utf-8")
    print("wrote backend/gearspace/core/component_table.py")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
