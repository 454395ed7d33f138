"""One definition of each component: the schema, and the tables generated from it.

* ``backend/gearspace/core/component_table.py`` (engine, written by ``tools/gen_component_table.py``) and
  ``frontend/src/model/components.generated.ts`` (editor) are current and hold the same table;
* a component type added to (a copy of) the schema flows into both tables, and the parser
  reads it with nothing but its class added;
* what does not change the model is the schema's ``x-gearspace-model-neutral`` list.
"""

from __future__ import annotations

import copy
import dataclasses
import json
import shutil
import subprocess
from pathlib import Path
from typing import Any

import pytest

import gearspace
from gearspace.core import component_spec, component_table, parse
from gearspace.core.component_table import COMPONENTS, LIMITS, MODEL_NEUTRAL
from gearspace.core.topology import PORTS, without_model_neutral
from gearspace.transmission import MAX_SHIFT_ELEMENTS_ENUMERATED
from tools import gen_component_table

ROOT = Path(__file__).resolve().parents[1]
SCHEMA_PATH = ROOT / "shared-schema" / "topology.schema.json"
TS_TABLE = ROOT / "frontend" / "src" / "model" / "components.generated.ts"
GEN_TYPES = ROOT / "frontend" / "scripts" / "gen-types.mjs"
EXAMPLES = sorted((ROOT / "shared-schema" / "examples").glob("*.json"))


def schema() -> dict[str, Any]:
    loaded: dict[str, Any] = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    return loaded


def as_json(value: Any) -> Any:
    return json.loads(json.dumps(value))


def ts_table(text: str) -> Any:
    start = text.index("export const COMPONENT_TABLE = ") + len("export const COMPONENT_TABLE = ")
    end = text.rindex(" as const;")
    return json.loads(text[start:end])


def python_module_table() -> Any:
    """The generated Python module's data, as the JSON table."""
    return as_json(
        {
            "limits": dataclasses.asdict(LIMITS),
            "document_fields": component_table.DOCUMENT_FIELDS,
            "model_neutral": dataclasses.asdict(MODEL_NEUTRAL),
            "components": {t: dataclasses.asdict(spec) for t, spec in COMPONENTS.items()},
        }
    )


def run_generated(text: str) -> dict[str, Any]:
    """The namespace of a generated module's text, run as a module of ``gearspace.core`` (whose
    ``component_spec`` it imports its classes from)."""
    namespace: dict[str, Any] = {"__name__": "gearspace.core.generated_for_a_test", "__package__": "gearspace.core"}
    exec(compile(text, "component_table.py", "exec"), namespace)
    return namespace


def node_table(schema_path: Path) -> Any:
    """componentTable() of the editor's generator, run by node on a schema file."""
    script = (
        f"import {{ componentTable }} from {json.dumps(GEN_TYPES.as_uri())};"
        "import { readFileSync } from 'node:fs';"
        "process.stdout.write(JSON.stringify(componentTable(JSON.parse(readFileSync(process.argv[1], 'utf8')))));"
    )
    out = subprocess.run(
        ["node", "--input-type=module", "-e", script, str(schema_path)],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT / "frontend",
    )
    return json.loads(out.stdout)


needs_node = pytest.mark.skipif(
    shutil.which("node") is None or not (ROOT / "frontend" / "node_modules").exists(),
    reason="node and frontend/node_modules are needed to run the editor's generator",
)


# --------------------------------------------------------------------------- drift


def test_the_python_table_is_current() -> None:
    """Fails when the schema changed without `make generate`."""
    assert gen_component_table.OUT_PATH.read_text(encoding="utf-8") == gen_component_table.generate(), (
        "backend/gearspace/core/component_table.py is stale: run `make generate`"
    )


def test_the_generated_module_is_data_only() -> None:
    """Its classes are the hand-written component_spec.py's; the module only imports them and assigns the table."""
    import ast

    tree = ast.parse(Path(component_table.__file__).read_text(encoding="utf-8"))
    docstring, *body = tree.body
    assert isinstance(docstring, ast.Expr) and "GENERATED" in ast.literal_eval(docstring.value)
    assert all(isinstance(node, (ast.ImportFrom, ast.AnnAssign)) for node in body), [type(n).__name__ for n in body]
    imports = {(node.module, node.level) for node in body if isinstance(node, ast.ImportFrom)}
    assert imports == {("__future__", 0), ("typing", 0), ("component_spec", 1)}
    assert type(COMPONENTS["clutch"]) is component_spec.ComponentSpec
    assert [
        node.target.id for node in body if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)
    ] == [
        "LIMITS",
        "DOCUMENT_FIELDS",
        "MODEL_NEUTRAL",
        "COMPONENTS",
    ]


def test_the_generator_is_no_part_of_the_package() -> None:
    import importlib.util

    assert importlib.util.find_spec("gearspace.core._gen_table") is None
    assert Path(gen_component_table.__file__).resolve() == ROOT / "tools" / "gen_component_table.py"


def test_the_python_module_holds_the_schemas_table() -> None:
    assert python_module_table() == as_json(gen_component_table.component_table(schema()))


def test_the_editor_table_is_the_engines() -> None:
    """The committed components.generated.ts holds the same table (its freshness: npm run check:types)."""
    assert ts_table(TS_TABLE.read_text(encoding="utf-8")) == as_json(gen_component_table.component_table(schema()))


@needs_node
def test_both_generators_read_the_schema_alike() -> None:
    assert node_table(SCHEMA_PATH) == as_json(gen_component_table.component_table(schema()))


# --------------------------------------------------------------------------- the table


def test_every_component_type_has_its_row() -> None:
    assert list(COMPONENTS) == schema()["$defs"]["component_type"]["enum"]
    assert set(parse.CLASSES) == set(COMPONENTS)
    for ctype, spec in COMPONENTS.items():
        assert spec.type == ctype
        assert spec.group in {"shaft", "connector", "input", "sensor"}
        assert spec.name and len(spec.summary) > 20 and spec.id_prefix
        for port in spec.ports:
            assert port.target in {"rigid_shaft", "flexible_shaft"}
            assert port.side in {"left", "right", "top", "bottom"}
        for param in spec.parameters:
            assert param.kind in {parse.NONNEGATIVE, parse.POSITIVE, parse.TEETH}
            assert param.unit and param.display_name and param.symbol_hint
        # what the generic reader leaves to the type has its reader
        assert not parse.own_fields(spec) or ctype in parse.FIELD_READERS, ctype


def test_the_table_says_what_the_engine_had_by_hand() -> None:
    assert PORTS == {
        "rigid_shaft": (),
        "flexible_shaft": ("a", "b"),
        "ground": ("shaft",),
        "spur_gear": ("primary", "secondary"),
        "planetary_gear": ("sun", "ring", "carrier", "planets"),
        "clutch": ("a", "b"),
        "torque_input": ("shaft",),
        "speed_sensor": ("shaft",),
        "torsion_sensor": ("flexible_shaft",),
    }
    targets = {t: {p.name: p.target for p in spec.ports} for t, spec in COMPONENTS.items()}
    assert targets["torsion_sensor"] == {"flexible_shaft": "flexible_shaft"}
    assert all(v == "rigid_shaft" for t, ports in targets.items() if t != "torsion_sensor" for v in ports.values())
    kinds = {(t, p.name): p.kind for t, spec in COMPONENTS.items() for p in spec.parameters}
    assert kinds == {
        ("rigid_shaft", "inertia"): "nonnegative",
        ("rigid_shaft", "damping"): "nonnegative",
        ("flexible_shaft", "stiffness"): "positive",
        ("flexible_shaft", "damping"): "nonnegative",
        ("spur_gear", "teeth_primary"): "teeth",
        ("spur_gear", "teeth_secondary"): "teeth",
        ("planetary_gear", "teeth_sun"): "teeth",
        ("planetary_gear", "teeth_ring"): "teeth",
        ("planetary_gear", "teeth_planets"): "teeth",
    }
    planetary = {p.name: p for p in COMPONENTS["planetary_gear"].parameters}
    assert (planetary["teeth_sun"].required_with_port, planetary["teeth_ring"].required_with_port) == ("sun", "ring")
    assert parse.TYPE_NAMES["spur_gear"] == "spur gear"
    assert parse.TYPE_NAMES["planetary_gear"] == "planetary gear set"
    assert {"rigid_shaft", "flexible_shaft"} == parse.STATE_TYPES
    assert (LIMITS.id_max_length, LIMITS.parameter_max, LIMITS.teeth_max) == (64, 1e15, 100_000)
    assert parse.ID_PATTERN.fullmatch("w1.a-b_c") and not parse.ID_PATTERN.fullmatch("1w")


# --------------------------------------------------------------------------- one edit to the schema


def with_belt_drive(schema: dict[str, Any]) -> dict[str, Any]:
    """The schema with a made-up component type: a belt drive between two rigid shafts."""
    out = copy.deepcopy(schema)
    defs = out["$defs"]
    defs["component_type"]["enum"].append("belt_drive")
    defs["component"]["allOf"].append(
        {
            "if": {"properties": {"type": {"const": "belt_drive"}}, "required": ["type"]},
            "then": {"$ref": "#/$defs/belt_drive"},
        }
    )
    defs["belt_drive"] = {
        "title": "Belt drive",
        "description": "Two pulleys on two rigid shafts joined by a belt (made up for a test).",
        "x-gearspace-name": "Belt drive",
        "x-gearspace-group": "connector",
        "x-gearspace-summary": "Two pulleys on two rigid shafts, turning the same way at the ratio of their radii.",
        "x-gearspace-id-prefix": "belt",
        "type": "object",
        "additionalProperties": False,
        "required": ["id", "type", "ports", "radius_driver"],
        "properties": {
            "id": {"description": "Unique id.", "$ref": "#/$defs/id"},
            "type": {"description": "Component kind.", "const": "belt_drive"},
            "label": {"description": "Display name.", "$ref": "#/$defs/label"},
            "ports": {
                "description": "The two pulleys' shafts.",
                "type": "object",
                "additionalProperties": False,
                "required": ["driver", "driven"],
                "properties": {
                    "driver": {
                        "description": "Id of the rigid shaft of the driving pulley.",
                        "x-gearspace-target": "rigid_shaft",
                        "x-gearspace-side": "left",
                        "x-gearspace-short": "in",
                        "$ref": "#/$defs/id",
                    },
                    "driven": {
                        "description": "Id of the rigid shaft of the driven pulley.",
                        "x-gearspace-target": "rigid_shaft",
                        "x-gearspace-side": "right",
                        "x-gearspace-short": "out",
                        "$ref": "#/$defs/id",
                    },
                },
            },
            "radius_driver": {
                "description": "Radius of the driving pulley in m.",
                "x-gearspace-name": "Radius driver",
                "x-gearspace-unit": "m",
                "x-gearspace-default": 0.1,
                "x-gearspace-symbol-hint": "r_d",
                "$ref": "#/$defs/positive_parameter",
            },
        },
    }
    return out


def test_a_new_component_type_flows_into_the_python_table() -> None:
    import jsonschema

    extended = with_belt_drive(schema())
    jsonschema.Draft202012Validator.check_schema(extended)
    table = gen_component_table.component_table(extended)
    belt = table["components"]["belt_drive"]
    assert (belt["name"], belt["group"], belt["id_prefix"], belt["model_neutral"]) == (
        "Belt drive",
        "connector",
        "belt",
        ["label"],
    )
    assert [(p["name"], p["target"], p["side"], p["short"], p["required"]) for p in belt["ports"]] == [
        ("driver", "rigid_shaft", "left", "in", True),
        ("driven", "rigid_shaft", "right", "out", True),
    ]
    assert [(p["name"], p["kind"], p["unit"], p["default"], p["required"]) for p in belt["parameters"]] == [
        ("radius_driver", "positive", "m", 0.1, True)
    ]
    # and into the module's text: it runs and has the new row
    namespace = run_generated(gen_component_table.render(table))
    spec = namespace["COMPONENTS"]["belt_drive"]
    assert [p.name for p in spec.ports] == ["driver", "driven"]
    assert spec.parameters[0].display_name == "Radius driver"


@needs_node
def test_a_new_component_type_flows_into_the_editor_table(tmp_path: Path) -> None:
    extended = with_belt_drive(schema())
    path = tmp_path / "topology.schema.json"
    path.write_text(json.dumps(extended), encoding="utf-8")
    editor = node_table(path)
    assert editor == as_json(gen_component_table.component_table(extended))
    assert editor["components"]["belt_drive"]["ports"][0]["short"] == "in"


@dataclasses.dataclass(frozen=True)
class BeltDrive:
    id: str
    driver: str
    driven: str
    radius_driver: Any
    label: str | None = None
    type = "belt_drive"

    def parameters(self) -> dict[str, Any]:
        return {"radius_driver": self.radius_driver}


def test_the_parser_reads_a_new_type_from_its_row(monkeypatch: pytest.MonkeyPatch) -> None:
    """With the new row and its class, the generic reader does the rest: ports, their targets,
    parameters, unknown fields, and the usual diagnostics."""
    namespace = run_generated(
        gen_component_table.render(gen_component_table.component_table(with_belt_drive(schema())))
    )
    monkeypatch.setitem(COMPONENTS, "belt_drive", namespace["COMPONENTS"]["belt_drive"])
    monkeypatch.setitem(parse.TYPE_NAMES, "belt_drive", "belt drive")
    monkeypatch.setitem(parse.CLASSES, "belt_drive", BeltDrive)
    shafts = [
        {"id": "a", "type": "rigid_shaft", "inertia": 1, "damping": 0},
        {"id": "b", "type": "rigid_shaft", "inertia": 1, "damping": 0},
    ]
    belt = {"id": "belt1", "type": "belt_drive", "ports": {"driver": "a", "driven": "b"}, "radius_driver": 0.1}
    reader = parse.Reader()
    topology = parse.read_document(reader, {"schema_version": 1, "components": [*shafts, belt]})
    assert reader.diagnostics == []
    assert topology is not None
    built = topology.by_id("belt1")
    assert isinstance(built, BeltDrive)
    assert (built.driver, built.driven, built.radius_driver.value) == ("a", "b", parse.exact(0.1))

    broken = {"id": "belt1", "type": "belt_drive", "ports": {"driver": "a", "driven": "belt1"}, "radius_driver": -1}
    reader = parse.Reader()
    assert (
        parse.read_document(
            reader, {"schema_version": 1, "components": [*shafts, broken, {**broken, "id": "x", "color": 1}]}
        )
        is None
    )
    codes = [d.code.value for d in reader.diagnostics]
    assert codes == [
        "nonpositive_stiffness",
        "unknown_field",
        "nonpositive_stiffness",
        "not_a_rigid_shaft",
        "not_a_rigid_shaft",
        "unconnected_component",  # b: the belt's ports named the belt itself
    ], [d.message for d in reader.diagnostics]
    assert "'x' (belt drive) has an unknown field 'color'" in reader.diagnostics[1].message


# --------------------------------------------------------------------------- what does not change the model


def test_model_neutral_fields_are_the_schemas() -> None:
    top = schema()["properties"]
    assert MODEL_NEUTRAL.document == ("name", "description", "shift_table", "layout")
    assert all(top[k]["x-gearspace-model-neutral"] for k in MODEL_NEUTRAL.document)
    assert MODEL_NEUTRAL.component == ("label",)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_the_model_document_drops_the_model_neutral_fields(path: Path) -> None:
    topology = gearspace.load(json.loads(path.read_text(encoding="utf-8")))
    model_document = topology.model_document()
    full = topology.to_document(layout=False, labels=False)
    assert model_document == {k: v for k, v in full.items() if k != "shift_table"}
    assert model_document == without_model_neutral(topology.to_document())
    assert not {"name", "description", "shift_table", "layout"} & set(model_document)
    assert all("label" not in c for c in model_document["components"])


def test_the_parsers_shift_table_limits_are_the_schemas() -> None:
    defs = schema()["$defs"]
    table, mode = defs["shift_table"]["properties"], defs["shift_mode"]["properties"]
    assert table["modes"]["maxItems"] == parse.MAX_SHIFT_MODES == 2**MAX_SHIFT_ELEMENTS_ENUMERATED
    assert table["shafts"]["maxItems"] == parse.MAX_SHIFT_SHAFTS
    assert mode["name"]["maxLength"] == parse.MAX_MODE_NAME_LENGTH
    assert tuple(table) == parse.SHIFT_TABLE_FIELDS
