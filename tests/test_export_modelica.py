"""The ``modelica`` export (issue 12): every preset's package parses with a Modelica grammar parser (pymoca's,
ANTLR), and its structure is the document's: every component its Modelica Standard Library element with its
parameters, every wire a ``connect``, the parameters with their values, the linear model's matrices.

Not verified here: no Modelica tool (OpenModelica, Dymola) runs on this machine, so the packages are not
translated against the MSL nor simulated.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from pymoca import ast
from pymoca.parser import parse

import gearspace
from gearspace import __version__
from gearspace.export import ExportError, NotRepresentable, stem
from gearspace.export.modelica import KEYWORDS, modelica_identifier
from tests.helpers import (
    EXAMPLES,
    clutch,
    document,
    flex,
    gear,
    ground,
    load_json,
    planetary,
    shaft,
    speed_sensor,
    sym,
    torque,
    torsion_sensor,
)

PRESETS = sorted(p.stem for p in EXAMPLES.glob("*.json"))
ROT = "Modelica.Mechanics.Rotational."


def package_of(text: str) -> ast.Class:
    tree = parse(text)
    assert tree is not None
    (name,) = [n for n in tree.classes if n not in ("Real", "Integer", "Boolean", "String", "StateSelect", "Clock")]
    return tree.classes[name]


class Scope:
    """Evaluates the parsed modifiers: numbers, the model's parameters, + - * /, matrices and fill()."""

    def __init__(self, cls: ast.Class) -> None:
        self.cls = cls
        self.values: dict[str, float] = {}
        for name, s in cls.symbols.items():
            if "parameter" in s.prefixes:  # pymoca keeps the binding as the modifier "value"
                self.values[name] = self.component(name)[1]["value"]

    def eval(self, node: Any) -> Any:
        if isinstance(node, ast.Primary):
            return node.value
        if isinstance(node, ast.ComponentRef):
            assert not node.child, node
            return self.values[node.name]
        if isinstance(node, ast.Array):
            values = [self.eval(v) for v in node.values]
            if values and all(isinstance(v, np.ndarray) for v in values):
                return np.vstack(values)
            return np.array([values], dtype=float)
        if isinstance(node, ast.Expression):
            op = node.operator
            if isinstance(op, ast.ComponentRef) and op.name == "fill":
                value, *dims = (self.eval(o) for o in node.operands)
                return np.full(tuple(int(d) for d in dims), value)
            args = [self.eval(o) for o in node.operands]
            if op == "-" and len(args) == 1:
                return -args[0]
            return {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b, "/": lambda a, b: a / b}[
                op
            ](*args)
        raise AssertionError(f"unexpected {node!r}")

    def component(self, name: str) -> tuple[str, dict[str, Any]]:
        """A component's type and its evaluated modifiers."""
        s = self.cls.symbols[name]
        mods: dict[str, Any] = {}
        if s.class_modification is not None:
            for argument in s.class_modification.arguments:
                mods[argument.value.component.name] = self.eval(argument.value.modifications[0])
        return str(s.type), mods


def connects(cls: ast.Class) -> set[frozenset[str]]:
    def ref(r: ast.ComponentRef) -> str:
        name: str = r.name
        text = name + (f"[{r.indices[0][0].value}]" if r.indices and r.indices[0] and r.indices[0][0] else "")
        return text + "".join(f".{ref(c)}" for c in r.child)

    out = [frozenset({ref(e.left), ref(e.right)}) for e in cls.equations if isinstance(e, ast.ConnectClause)]
    assert len(out) == len(set(out)), "a connect written twice"
    return set(out)


def value(p: gearspace.core.topology.Parameter | None) -> float:
    assert p is not None and p.value is not None
    return float(p.value)


def mo(cid: str) -> str:
    """A preset id's Modelica name: itself, or with ``_`` appended when a keyword (``input``, ``output``)."""
    return cid + "_" if cid in KEYWORDS else cid


def speeds(pg: gearspace.PlanetaryGear, member: str) -> list[float]:
    """A member's angle per (carrier angle, tooth angle of the first planet set), from the paper's meshing equations
    (planets relative to the carrier, sets numbered from the sun)."""
    if member == "carrier":
        return [1.0, 0.0]
    if member == "sun":
        return [1.0, -1 / value(pg.teeth_sun)]
    if member == "ring":
        return [1.0, (-1) ** (pg.n_planets - 1) / value(pg.teeth_ring)]
    i = int(member.split("/")[1])
    return [0.0, (-1) ** i / value(pg.teeth_planets[i])]


def expected(model: gearspace.Model) -> tuple[dict[str, tuple[str, dict[str, Any]]], set[frozenset[str]]]:
    """The components (type, modifiers) and connects the topology calls for, derived from the document here."""
    comps: dict[str, tuple[str, dict[str, Any]]] = {}
    wires: set[frozenset[str]] = set()
    topology = model.topology

    def at(shaft_id: str) -> str:
        return f"{mo(shaft_id)}.flange_a"

    for c in topology:
        if isinstance(c, gearspace.RigidShaft):
            comps[mo(c.id)] = (ROT + "Components.Inertia", {"J": value(c.inertia)})
            if value(c.damping) != 0 or c.damping.symbol is not None:
                comps[mo(c.id) + "_damping"] = (ROT + "Components.Damper", {"d": value(c.damping)})
                wires |= {
                    frozenset({at(c.id), f"{mo(c.id)}_damping.flange_a"}),
                    frozenset({f"{mo(c.id)}_damping.flange_b", "fixed.flange"}),
                }
        elif isinstance(c, gearspace.FlexibleShaft):
            comps[mo(c.id)] = (ROT + "Components.SpringDamper", {"c": value(c.stiffness), "d": value(c.damping)})
            wires |= {
                frozenset({f"{mo(c.a)}.flange_b", f"{mo(c.id)}.flange_a"}),
                frozenset({f"{mo(c.id)}.flange_b", at(c.b)}),
            }
        elif isinstance(c, gearspace.Ground):
            comps[mo(c.id)] = (ROT + "Components.Fixed", {})
            wires.add(frozenset({f"{mo(c.id)}.flange", at(c.shaft)}))
        elif isinstance(c, gearspace.SpurGear):
            # IdealGear: flange_a.phi = ratio * flange_b.phi; Gearspace: z_p w_p + z_s w_s = 0
            comps[mo(c.id)] = (
                ROT + "Components.IdealGear",
                {"ratio": -value(c.teeth_secondary) / value(c.teeth_primary)},
            )
            wires |= {
                frozenset({at(c.primary), f"{mo(c.id)}.flange_a"}),
                frozenset({f"{mo(c.id)}.flange_b", at(c.secondary)}),
            }
        elif isinstance(c, gearspace.PlanetaryGear):
            members = c.members()
            if c.n_planets == 1 and {m for m, _ in members} == {"sun", "ring", "carrier"}:
                comps[mo(c.id)] = (
                    ROT + "Components.IdealPlanetary",
                    {"ratio": value(c.teeth_ring) / value(c.teeth_sun)},
                )
                wires |= {frozenset({f"{mo(c.id)}.{m}", at(s)}) for m, s in members}
            elif len(members) >= 2:
                G = np.array([speeds(c, m) for m, _ in members])
                if not G[:, 0].any():
                    G = G[:, 1:]
                comps[mo(c.id)] = ("GearConstraint", {"n": len(members), "r": G.shape[1], "G": G})
                wires |= {frozenset({f"{mo(c.id)}.flange[{k + 1}]", at(s)}) for k, (_, s) in enumerate(members)}
        elif isinstance(c, gearspace.Clutch):
            if c.engaged:
                wires.add(frozenset({at(c.a), at(c.b)}))
            else:
                comps[mo(c.id)] = (ROT + "Sources.Torque", {"useSupport": True})
                comps["u_" + c.id] = ("Modelica.Blocks.Interfaces.RealInput", {})
                wires |= {
                    frozenset({f"u_{c.id}", f"{mo(c.id)}.tau"}),
                    frozenset({f"{mo(c.id)}.flange", at(c.a)}),
                    frozenset({f"{mo(c.id)}.support", at(c.b)}),
                }
        elif isinstance(c, gearspace.TorqueInput):
            comps[mo(c.id)] = (ROT + "Sources.Torque", {"useSupport": False})
            comps["u_" + c.id] = ("Modelica.Blocks.Interfaces.RealInput", {})
            wires |= {frozenset({f"u_{c.id}", f"{mo(c.id)}.tau"}), frozenset({f"{mo(c.id)}.flange", at(c.shaft)})}
        elif isinstance(c, gearspace.SpeedSensor):
            comps[mo(c.id)] = (ROT + "Sensors.SpeedSensor", {})
            comps["y_" + c.id] = ("Modelica.Blocks.Interfaces.RealOutput", {})
            wires |= {frozenset({f"{mo(c.id)}.flange", at(c.shaft)}), frozenset({f"{mo(c.id)}.w", f"y_{c.id}"})}
        elif isinstance(c, gearspace.TorsionSensor):
            f = topology.by_id(c.flexible_shaft)
            assert isinstance(f, gearspace.FlexibleShaft)
            comps[mo(c.id)] = (
                ROT + "Sensors.RelAngleSensor",
                {},
            )  # phi_rel = flange_b.phi - flange_a.phi = phi_a - phi_b
            comps["y_" + c.id] = ("Modelica.Blocks.Interfaces.RealOutput", {})
            wires |= {
                frozenset({f"{mo(c.id)}.flange_a", at(f.b)}),
                frozenset({f"{mo(c.id)}.flange_b", at(f.a)}),
                frozenset({f"{mo(c.id)}.phi_rel", f"y_{c.id}"}),
            }
    if any(name.endswith("_damping") for name in comps):
        comps["fixed"] = (ROT + "Components.Fixed", {})
    return comps, wires


def assert_structure(model: gearspace.Model) -> ast.Class:
    text = model.export("modelica").text
    package = package_of(text)
    drivetrain = package.classes["Drivetrain"]
    scope = Scope(drivetrain)
    # the parameters: every symbol, with its value
    assert scope.values == pytest.approx({s: float(v) for s, v in model.symbols.items() if v is not None})
    assert set(scope.values) == set(model.symbols)
    comps, wires = expected(model)
    actual = {name for name, s in drivetrain.symbols.items() if "parameter" not in s.prefixes}
    assert actual == set(comps)
    for name, (kind, mods) in comps.items():
        got_kind, got = scope.component(name)
        assert got_kind == kind, name
        assert set(got) == set(mods), name
        for key, v in mods.items():
            np.testing.assert_allclose(np.asarray(got[key], dtype=float), np.asarray(v, dtype=float), rtol=1e-12)
    assert connects(drivetrain) == wires
    # the inputs and outputs in the order of u and y
    ins = [n for n, s in drivetrain.symbols.items() if str(s.type).endswith("RealInput")]
    outs = [n for n, s in drivetrain.symbols.items() if str(s.type).endswith("RealOutput")]
    assert ins == [f"u_{u.id}" for u in model.inputs] and outs == [f"y_{y.id}" for y in model.outputs]
    return package


@pytest.mark.parametrize("preset", PRESETS)
def test_every_preset_parses(preset: str) -> None:
    model = gearspace.build_model(EXAMPLES / f"{preset}.json")
    out = model.export("modelica")
    assert out.media_type == "text/x-modelica" and out.file_name == stem(model.topology.name) + ".mo"
    package = package_of(out.text)
    assert set(package.classes) == {"Drivetrain", "LinearModel", "GearConstraint"}
    assert f"exported by Gearspace {__version__}" in out.text
    assert f"// Modelica package of {model.topology.name}" in out.text
    assert 'annotation(uses(Modelica(version = "4.0.0")));' in out.text


@pytest.mark.parametrize("preset", PRESETS)
def test_the_structure_is_the_document_s(preset: str) -> None:
    assert_structure(gearspace.build_model(EXAMPLES / f"{preset}.json"))


@pytest.mark.parametrize("preset", ["paper_fig3", "eight_speed_automatic", "ravigneaux"])
def test_the_linear_model(preset: str) -> None:
    model = gearspace.build_model(EXAMPLES / f"{preset}.json")
    linear = package_of(model.export("modelica").text).classes["LinearModel"]
    scope = Scope(linear)
    kind, mods = scope.component("stateSpace")
    assert kind == "Modelica.Blocks.Continuous.StateSpace"
    for name in "ABCD":
        expected_matrix = model[name].numeric
        assert expected_matrix is not None
        got = np.asarray(mods[name], dtype=float).reshape(expected_matrix.shape)
        np.testing.assert_array_equal(got, expected_matrix)  # repr: float64 round-trips exactly
    ins = [f"u_{u.id}" for u in model.inputs]
    outs = [f"y_{y.id}" for y in model.outputs]
    assert connects(linear) == {frozenset({n, f"stateSpace.u[{k + 1}]"}) for k, n in enumerate(ins)} | {
        frozenset({f"stateSpace.y[{k + 1}]", n}) for k, n in enumerate(outs)
    }


def every_kind() -> dict[str, Any]:
    """Every component type: a flexible shaft with a torsion sensor, a spur gear, grounds, an engaged and a slipping
    clutch, a planetary set with a planet port, one with two planet sets, one with only planets, one member alone."""
    return document(
        shaft("a", sym("J_a", 0.5), sym("d_a", 0.01)),
        shaft("b", 2, 0),
        shaft("c", 1, 0.1),
        shaft("d", 0.3, 0),
        shaft("e", 0.2, 0),
        shaft("f", 0.1, 0),
        shaft("h", 1, 0),
        flex("fx", "a", "b", sym("k", 1000), sym("d_fx", 2)),
        gear("g", "b", "c", sym("z_1", 20), 60),
        planetary("p1", sun="c", carrier="d", planets=["e"], z_sun=30, z_planets=[15]),
        planetary("p2", sun="d", ring="e", carrier="f", z_sun=30, z_ring=90, z_planets=[15, 17]),
        planetary("p3", planets=["e", "f"], z_planets=[15, 17]),
        planetary("p4", ring="h", z_ring=80, z_planets=[20]),
        ground("gnd", "h"),
        clutch("cl_on", "f", "h", True),
        clutch("cl_slip", "e", "h", False),
        torque("T", "a"),
        speed_sensor("n_a", "a"),
        torsion_sensor("tor", "fx"),
        name="Every kind",
    )


def test_every_kind_of_component() -> None:
    model = gearspace.build_model(every_kind())
    text = model.export("modelica").text
    assert_structure(model)
    assert "// planetary set p4: 1 member connected, no constraint (left out)" in text
    assert "// clutch cl_on: engaged, a rigid connection" in text


def test_identifiers() -> None:
    """Ids that are not Modelica identifiers, or are keywords or reserved names, get valid unique names (listed)."""
    assert modelica_identifier("shaft.1-a") == "shaft_1_a" and modelica_identifier("9x") == "_9x"
    assert {"model", "end", "equation", "der", "connect"} <= KEYWORDS
    doc = document(
        shaft("end", sym("der", 1), 0),
        shaft("in.put", 1, 0),
        shaft("in_put", sym("time", 2), 0),
        shaft("Modelica", 1, 0),
        gear("model", "end", "in.put", 10, 20),
        gear("g-2", "in_put", "Modelica", 10, 20),
        torque("u.1", "end"),
        speed_sensor("y-1", "Modelica"),
        name="model",
    )
    text = gearspace.build_model(doc).export("modelica").text
    package = package_of(text)
    assert "package model_ " in text
    names = set(package.classes["Drivetrain"].symbols)
    assert {"der_", "time_", "end_", "in_put", "in_put_", "Modelica_", "model__", "g_2", "u_u_1", "y_y_1"} <= names
    assert not names & (KEYWORDS | {"Modelica", "time"})
    assert "// Renamed (not valid or reserved Modelica names): der as der_, time as time_, end as end_" in text
    assert connects(package.classes["Drivetrain"]) >= {frozenset({"end_.flange_a", "model__.flange_a"})}


def test_symbols_without_values_are_refused() -> None:
    doc = load_json(EXAMPLES / "paper_fig3.json")
    del doc["components"][0]["inertia"]["value"]
    with pytest.raises(ValueError, match="1 parameter has no value: J_1"):
        gearspace.build_model(doc).export("modelica")


def test_an_entry_that_is_not_finite_is_refused() -> None:
    """A numeric entry past float64 (an inertia of 1e-300 against a damping of 1e15: A = -1e315) has no Modelica
    literal: NotRepresentable, a ValueError (the document's values make it so), where the script writes -inf."""
    model = gearspace.build_model(document(shaft("a", 1e-300, 1e15), torque("T", "a"), speed_sensor("n", "a")))
    with pytest.raises(NotRepresentable, match="not finite; Modelica has no literal for it") as raised:
        model.export("modelica")
    assert isinstance(raised.value, ValueError) and isinstance(raised.value, ExportError)
    assert "[-float('inf')]," in model.export("python-control").text


def test_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from gearspace.__main__ import main

    paper = str(EXAMPLES / "paper_fig3.json")
    out = tmp_path / "paper.mo"
    assert main(["export", paper, "--format", "modelica", "-o", str(out)]) == 0
    assert out.read_text(encoding="utf-8") == gearspace.build_model(paper).export("modelica").text
    capsys.readouterr()
    assert main(["export", paper, "--format", "modelica"]) == 0  # printed without -o
    package_of(capsys.readouterr().out)


def test_the_gear_constraints_move_as_the_engine_s() -> None:
    """Every motion a GearConstraint allows (a column of G on its members' shafts) satisfies the engine's
    constraint rows of that set (J_f): the Modelica equations are the engine's kinematics, planets relative to the
    carrier."""
    model = gearspace.build_model(every_kind())
    drivetrain = package_of(model.export("modelica").text).classes["Drivetrain"]
    scope = Scope(drivetrain)
    jf = model["J_f"].numeric
    assert jf is not None
    checked = 0
    for pg in model.topology.of_type(gearspace.PlanetaryGear):
        if pg.id not in drivetrain.symbols or scope.component(pg.id)[0] != "GearConstraint":
            continue
        G = np.asarray(scope.component(pg.id)[1]["G"], dtype=float)
        motion = np.zeros((len(model.states), G.shape[1]))
        for k, (_, shaft_id) in enumerate(pg.members()):
            motion[[s.id for s in model.states].index(shaft_id)] += G[k]
        rows = [i for i, label in enumerate(model.constraints) if label == pg.id or label.startswith(pg.id + ":")]
        assert rows, pg.id
        np.testing.assert_allclose(jf[rows] @ motion, 0, atol=1e-12)
        checked += 1
    assert checked == 3  # p1 (a planet port), p2 (two planet sets), p3 (only planets)
