"""Hypothesis strategies: random valid drivetrain documents, and broken ones."""

from __future__ import annotations

import copy
from typing import Any

from hypothesis import strategies as st

from tests.helpers import clutch, flex, gear, ground, planetary, shaft, speed_sensor, torque

json_scalars = (
    st.none() | st.booleans() | st.integers(-(10**6), 10**6) | st.floats(allow_nan=True) | st.text(max_size=8)
)
json_values = st.recursive(
    json_scalars,
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4),
    max_leaves=12,
)


def _param(draw: st.DrawFn, symbolic: bool, name: str, value: Any) -> Any:
    return {"symbol": name, "value": value} if symbolic else value


@st.composite
def topologies(draw: st.DrawFn, *, symbolic: bool = False, max_shafts: int = 6, damping: bool = True) -> dict[str, Any]:
    """A valid document: every shaft has positive inertia, so every model exists."""
    n = draw(st.integers(1, max_shafts))
    shafts = [f"s{i}" for i in range(n)]
    components: list[dict[str, Any]] = []
    for i, s in enumerate(shafts):
        inertia = draw(st.integers(1, 20)) / 4
        d = draw(st.sampled_from([0, 0, 0.5, 1, 2])) if damping else 0
        components.append(shaft(s, _param(draw, symbolic, f"J_{i}", inertia), _param(draw, symbolic, f"d_{i}", d)))
    teeth = st.integers(8, 60)
    n_connectors = draw(st.integers(0, n + 2)) if n > 1 else draw(st.integers(0, 1))
    flexes: list[str] = []
    for c in range(n_connectors):
        kind = draw(st.sampled_from(["flex", "gear", "gear", "ground", "clutch", "planetary"] if n > 1 else ["ground"]))
        cid = f"{kind}{c}"
        if kind == "ground":
            components.append(ground(cid, draw(st.sampled_from(shafts))))
            continue
        a, b = draw(st.lists(st.sampled_from(shafts), min_size=2, max_size=2, unique=True))
        if kind == "flex":
            stiffness = draw(st.integers(1, 1000))
            fd = draw(st.sampled_from([0, 0.1, 3])) if damping else 0
            components.append(
                flex(cid, a, b, _param(draw, symbolic, f"k_{c}", stiffness), _param(draw, symbolic, f"c_{c}", fd))
            )
            flexes.append(cid)
        elif kind == "gear":
            components.append(
                gear(
                    cid,
                    a,
                    b,
                    _param(draw, symbolic, f"z_{c}p", draw(teeth)),
                    _param(draw, symbolic, f"z_{c}s", draw(teeth)),
                )
            )
        elif kind == "clutch":
            components.append(clutch(cid, a, b, draw(st.booleans())))
        else:
            n_p = draw(st.integers(1, 3))
            members = ["sun", "ring", "carrier"] + [f"p{i}" for i in range(n_p)]
            chosen = draw(st.lists(st.sampled_from(members), min_size=1, max_size=min(len(members), 4), unique=True))
            ports: dict[str, Any] = {m: None for m in ("sun", "ring", "carrier")}
            planet_ports: list[str | None] = [None] * n_p
            for m in chosen:
                target = draw(st.sampled_from(shafts))
                if m.startswith("p"):
                    planet_ports[int(m[1:])] = target
                else:
                    ports[m] = target
            components.append(
                planetary(
                    cid,
                    sun=ports["sun"],
                    ring=ports["ring"],
                    carrier=ports["carrier"],
                    planets=planet_ports,
                    z_sun=_param(draw, symbolic, f"zS_{c}", draw(teeth)),
                    z_ring=_param(draw, symbolic, f"zR_{c}", draw(st.integers(61, 120))),
                    z_planets=[_param(draw, symbolic, f"zP_{c}_{i}", draw(teeth)) for i in range(n_p)],
                )
            )
    for i in range(draw(st.integers(0, 2))):
        components.append(torque(f"T{i}", draw(st.sampled_from(shafts))))
    for i in range(draw(st.integers(0, 2))):
        components.append(speed_sensor(f"n{i}", draw(st.sampled_from(shafts))))
    if len(flexes) > 0 and draw(st.booleans()):  # (not `flexes and`: mypy would read the draw as a list)
        components.append(
            {"id": "tq", "type": "torsion_sensor", "ports": {"flexible_shaft": draw(st.sampled_from(flexes))}}
        )
    referenced = {
        v
        for c in components
        for v in (c.get("ports", {}).values())
        for v in (v if isinstance(v, list) else [v])
        if isinstance(v, str)
    }
    for s in shafts:
        if s not in referenced and len(components) > 1:
            components.append(speed_sensor(f"n_{s}", s))
    states = shafts + flexes
    priority = draw(st.lists(st.sampled_from(states), unique=True, max_size=len(states))) if states else []
    doc: dict[str, Any] = {"schema_version": 1, "components": components}
    if priority:
        doc["state_priority"] = priority
    return doc


@st.composite
def broken_documents(draw: st.DrawFn) -> Any:
    """Valid documents with a random mutation, or arbitrary JSON."""
    if draw(st.integers(0, 5)) == 0:
        return draw(json_values)
    doc = copy.deepcopy(draw(topologies(max_shafts=4)))
    for _ in range(draw(st.integers(1, 3))):
        _mutate(draw, doc)
    return doc


def _mutate(draw: st.DrawFn, doc: dict[str, Any]) -> None:
    components = doc["components"]
    how = draw(st.sampled_from(["delete_key", "set_value", "duplicate", "drop_component", "retarget", "top"]))
    if how == "top":
        key = draw(st.sampled_from(["schema_version", "components", "state_priority", "layout", "name", "extra"]))
        doc[key] = draw(json_values)
        return
    if not isinstance(components, list) or not components:
        return
    index = draw(st.integers(0, len(components) - 1))
    target = components[index]
    if not isinstance(target, dict):
        components[index] = draw(json_values)
        return
    if how == "duplicate":
        components.append(copy.deepcopy(target))
    elif how == "drop_component":
        components.pop(index)
    elif how == "retarget" and isinstance(target.get("ports"), dict) and target["ports"]:
        port = draw(st.sampled_from(sorted(target["ports"])))
        others = [c.get("id") for c in components if isinstance(c, dict)] + ["nowhere", ""]
        target["ports"][port] = draw(st.sampled_from(others) | json_values)
    elif target:
        key = draw(st.sampled_from(sorted(target)))
        if how == "delete_key":
            del target[key]
        else:
            target[key] = draw(json_values)
