"""Shared test helpers."""

from __future__ import annotations

import copy
import json
from fractions import Fraction
from pathlib import Path
from typing import Any, TypeVar

import sympy as sp

import gearspace

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "shared-schema" / "examples"
T = TypeVar("T")


def load_json(path: Path) -> Any:
    return json.loads(path.read_text(encoding="utf-8"))


def assert_same(actual: sp.MatrixBase, expected: sp.MatrixBase) -> None:
    """Exactly equal as rational functions (whatever the printed form)."""
    assert actual.shape == expected.shape, f"shape {actual.shape} != {expected.shape}"
    difference = (sp.Matrix(actual) - sp.Matrix(expected)).applyfunc(sp.cancel)
    assert difference.is_zero_matrix, f"\nactual   {actual}\nexpected {expected}\ndiff     {difference}"


def in_gear(doc: dict[str, Any], engaged: set[str]) -> dict[str, Any]:
    """A copy of ``doc`` with exactly the clutches in ``engaged`` engaged."""
    doc = copy.deepcopy(doc)
    for c in doc["components"]:
        if c["type"] == "clutch":
            c["engaged"] = c["id"] in engaged
    return doc


def speed_ratio(model: gearspace.Model, inp: str, out: str) -> Fraction:
    """w_in / w_out, exactly, from the engine's J_x: the one kinematic coordinate of a
    transmission in gear (the tests' one ratio helper; checks that must not trust the engine's
    null space compare its J_x with hand-derived constraints instead, tests/test_schema.py)."""
    assert model.dof == 1, model.coordinates
    speeds = motion(model)
    return speeds[inp] / speeds[out]


def present(value: T | None) -> T:
    """``value``, which the test expects there (the matrices of a model with values, the shift table of a preset
    that has one, ...): asserted not None, which also tells the type checker so."""
    assert value is not None
    return value


def motion(model: gearspace.Model, coordinate: int = 0) -> dict[str, Fraction]:
    """Every state's value along one column of J_x (the motion where that coordinate is 1)."""
    jx = present(model.J_x.exact)
    return {s.id: Fraction(str(jx[i, coordinate])) for i, s in enumerate(model.states)}


def shaft(cid: str, inertia: Any = 1, damping: Any = 0) -> dict[str, Any]:
    return {"id": cid, "type": "rigid_shaft", "inertia": inertia, "damping": damping}


def gear(cid: str, primary: str, secondary: str, zp: Any, zs: Any) -> dict[str, Any]:
    return {
        "id": cid,
        "type": "spur_gear",
        "ports": {"primary": primary, "secondary": secondary},
        "teeth_primary": zp,
        "teeth_secondary": zs,
    }


def flex(cid: str, a: str, b: str, stiffness: Any = 100, damping: Any = 1) -> dict[str, Any]:
    return {"id": cid, "type": "flexible_shaft", "ports": {"a": a, "b": b}, "stiffness": stiffness, "damping": damping}


def ground(cid: str, target: str) -> dict[str, Any]:
    return {"id": cid, "type": "ground", "ports": {"shaft": target}}


def clutch(cid: str, a: str, b: str, engaged: bool) -> dict[str, Any]:
    return {"id": cid, "type": "clutch", "ports": {"a": a, "b": b}, "engaged": engaged}


def torque(cid: str, target: str) -> dict[str, Any]:
    return {"id": cid, "type": "torque_input", "ports": {"shaft": target}}


def speed_sensor(cid: str, target: str) -> dict[str, Any]:
    return {"id": cid, "type": "speed_sensor", "ports": {"shaft": target}}


def torsion_sensor(cid: str, target: str) -> dict[str, Any]:
    return {"id": cid, "type": "torsion_sensor", "ports": {"flexible_shaft": target}}


def planetary(
    cid: str,
    *,
    sun: str | None = None,
    ring: str | None = None,
    carrier: str | None = None,
    planets: list[str | None] | None = None,
    z_sun: Any = None,
    z_ring: Any = None,
    z_planets: list[Any],
) -> dict[str, Any]:
    out: dict[str, Any] = {
        "id": cid,
        "type": "planetary_gear",
        "ports": {"sun": sun, "ring": ring, "carrier": carrier, "planets": planets or [None] * len(z_planets)},
        "teeth_planets": z_planets,
    }
    if z_sun is not None:
        out["teeth_sun"] = z_sun
    if z_ring is not None:
        out["teeth_ring"] = z_ring
    return out


def document(*components: dict[str, Any], **extra: Any) -> dict[str, Any]:
    return {"schema_version": 1, "components": [copy.deepcopy(c) for c in components], **extra}


def sym(name: str, value: Any = None) -> dict[str, Any]:
    return {"symbol": name} if value is None else {"symbol": name, "value": value}


def parse_symbolic(text: str, names: set[str] | dict[str, Any]) -> sp.Expr:
    """A ``symbolic`` entry of an answer as sympy reads it, every name a plain symbol (so that
    names such as ``E`` or ``I`` are not sympy's constants)."""
    from sympy.parsing.sympy_parser import parse_expr

    return parse_expr(text, local_dict={name: sp.Symbol(name) for name in names})


def substituted_answer(answer: dict[str, Any], symbols: set[str]) -> dict[str, sp.Matrix]:
    """Every matrix of a model answer as sympy, the definitions (Delta_k) substituted."""
    names = set(symbols) | {d["name"] for d in answer["definitions"]}
    definitions = {sp.Symbol(d["name"]): parse_symbolic(d["symbolic"], names) for d in answer["definitions"]}
    return {
        name: sp.Matrix(
            matrix["symbolic"]
            and [[parse_symbolic(t, names).subs(definitions) for t in row] for row in matrix["symbolic"]]
        )
        if matrix["symbolic"] and matrix["symbolic"][0]
        else sp.zeros(len(matrix["rows"]), len(matrix["cols"]))
        for name, matrix in answer["matrices"].items()
    }


def evaluate_answer(answer: dict[str, Any], values: dict[str, Any]) -> dict[str, list[list[Any]]]:
    """Every symbolic entry of an answer evaluated exactly at ``values`` (name -> Fraction), the
    definitions first. The text is sympy's syntax, which is Python's for these expressions, so
    plain ``eval`` with ``fractions.Fraction`` values computes them exactly, and much faster than
    parsing megabytes with sympy (which the small examples do)."""
    from fractions import Fraction

    scope: dict[str, Any] = {name: Fraction(value) for name, value in values.items()}
    for definition in answer["definitions"]:
        scope[definition["name"]] = _eval(definition["symbolic"], scope)
    return {
        name: [[_eval(t, scope) for t in row] for row in matrix["symbolic"]]
        for name, matrix in answer["matrices"].items()
        if matrix["symbolic"] is not None
    }


def _eval(text: str, scope: dict[str, Any]) -> Any:
    import re
    from fractions import Fraction

    assert "__" not in text and all(c.isalnum() or c in " _+-*/()" for c in text), text
    exact = re.sub(r"\b(\d+)\b", r"_F(\1)", text)  # integer literals as Fractions: 3/50 is not 0.06
    return Fraction(eval(exact, {"__builtins__": {}, "_F": Fraction}, scope))
