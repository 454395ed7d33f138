"""Scenario 1: draw the paper's Fig. 3 drivetrain from an empty canvas and compute it.

Every component comes from the palette by an HTML5 drag onto the canvas, every port is wired by
a mouse drag, every parameter is typed into the inspector, the state priority is set with the
move buttons. The numbers the editor shows must be the service's (and the engine's) model of
the document it saves, which must be the paper example's drivetrain.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import httpx
from playwright.sync_api import Page, expect

from gearspace import build_model
from tests.e2e import editor as ed
from tests.live import Server

# Where each component is dropped, in canvas pixels from its top left corner (the canvas is
# about 1076 x 860 at the fixture's 1600 x 1000 viewport). The first drop lands in the middle,
# on the empty canvas' hint card (which must let it through).
PLACES: list[tuple[str, str, tuple[int, int]]] = [
    ("flexible_shaft", "fs", (540, 430)),
    ("rigid_shaft", "w1", (170, 430)),
    ("rigid_shaft", "w2", (420, 430)),
    ("rigid_shaft", "w3", (670, 430)),
    ("rigid_shaft", "w4", (930, 300)),
    ("rigid_shaft", "w5", (930, 560)),
    ("spur_gear", "gear", (295, 430)),
    ("planetary_gear", "diff", (800, 430)),
    ("torque_input", "T_engine", (60, 430)),
    ("torque_input", "T_wheel_L", (1030, 300)),
    ("torque_input", "T_wheel_R", (1030, 560)),
    ("speed_sensor", "n_engine", (170, 550)),
    ("speed_sensor", "n_wheel_L", (930, 200)),
    ("speed_sensor", "n_wheel_R", (930, 680)),
]

WIRES: list[tuple[str, str, str]] = [
    ("gear", "primary", "w1"),
    ("gear", "secondary", "w2"),
    ("fs", "a", "w2"),
    ("fs", "b", "w3"),
    ("diff", "carrier", "w3"),
    ("diff", "ring", "w4"),
    ("diff", "sun", "w5"),
    ("T_engine", "shaft", "w1"),
    ("T_wheel_L", "shaft", "w4"),
    ("T_wheel_R", "shaft", "w5"),
    ("n_engine", "shaft", "w1"),
    ("n_wheel_L", "shaft", "w4"),
    ("n_wheel_R", "shaft", "w5"),
]


def fill_in(page: Page, cid: str, spec: dict[str, Any]) -> None:
    """The paper example's parameters of one component, typed into the inspector."""
    if spec["type"] == "rigid_shaft":
        if cid == "w1":  # one symbol with a value (the others are fixed numbers)
            ed.set_symbol(page, "Inertia", "J_1", spec["inertia"]["value"])
        else:
            ed.set_value(page, "Inertia", spec["inertia"]["value"])
        ed.set_value(page, "Damping", spec["damping"]["value"])
    elif spec["type"] == "flexible_shaft":
        ed.set_value(page, "Stiffness", spec["stiffness"]["value"])
        ed.set_value(page, "Damping", spec["damping"]["value"])
    elif spec["type"] == "spur_gear":
        ed.set_symbol(page, "Teeth primary", "z_ip", spec["teeth_primary"]["value"])
        ed.set_value(page, "Teeth secondary", spec["teeth_secondary"]["value"])
    elif spec["type"] == "planetary_gear":
        ed.inspector(page).get_by_role("checkbox", name="Planet ports present").check()
        ed.set_value(page, "Teeth sun", spec["teeth_sun"]["value"])
        ed.set_value(page, "Teeth ring", spec["teeth_ring"]["value"])
        ed.set_value(page, "Teeth planet 1", spec["teeth_planets"][0])


def test_build_paper_fig3_from_scratch(page: Page, server: Server, tmp_path: Path) -> None:
    paper = ed.example("paper_fig3")
    specs = {c["id"]: c for c in paper["components"]}
    expect(page.get_by_role("button", name="Load the paper example (Fig. 3)")).to_be_visible()
    assert ed.node_ids(page) == []

    # Components: HTML5 drag from the palette, then id, label and parameters in the inspector.
    for component_type, cid, (x, y) in PLACES:
        ed.drop(page, component_type, x, y)
        ed.rename(page, cid, specs[cid]["label"])
        fill_in(page, cid, specs[cid])
    assert ed.node_ids(page) == sorted(specs)
    canvas = page.get_by_test_id("canvas").bounding_box()
    assert canvas is not None
    for _, cid, (x, y) in PLACES:  # each where it was dropped (up to the 10-unit snap grid)
        cx, cy = ed.centre(page.get_by_test_id(f"node-{cid}"))
        assert abs(cx - canvas["x"] - x) <= 8 and abs(cy - canvas["y"] - y) <= 8, (cid, cx, cy)
    expect(page.get_by_role("group", name="Rigid shaft w1: Engine and flywheel", exact=True)).to_be_visible()

    # Wires: a mouse drag from every port onto its shaft.
    for node, port, shaft in WIRES:
        ed.connect(page, node, port, shaft)
    assert ed.edge_ids(page) == sorted(f"{n}:{p}" for n, p, _ in WIRES)

    # State priority w1, w4, w5: w4 and w5 move up past w2 and w3.
    states = page.get_by_role("list", name="States in priority order").locator("li[data-state]")
    expect(states).to_have_count(6)
    assert states.evaluate_all("els => els.map(e => e.dataset.state)") == ["w1", "w2", "w3", "w4", "w5", "fs"]
    priority = page.get_by_role("region", name="State priority")
    for shaft in ("w4", "w5"):
        for _ in range(2):
            priority.get_by_role("button", name=f"Move {shaft} up").click()
    assert states.evaluate_all("els => els.map(e => e.dataset.state)") == ["w1", "w4", "w5", "w2", "w3", "fs"]

    assert ed.wait_checked(page) == "No problems found: ready to compute."
    expect(page.locator(".gs-node--error, .gs-node--warning")).to_have_count(0)

    saved = ed.save(page, tmp_path / "drawn.json")
    ed.assert_same_topology(saved, paper)

    ed.compute(page)
    expect(page.get_by_test_id("coordinates-summary")).to_contain_text("q = (w1, w4, w5, fs), 4 degrees of freedom")
    expect(page.get_by_test_id("results-summary")).to_contain_text("q = (w1, w4, w5, fs)")
    page.get_by_role("radio", name="Numeric").check()

    answer = httpx.post(server.base_url + "/api/v1/model", json=saved, timeout=30).json()
    engine = build_model(saved).to_dict()
    reference = build_model(paper).to_dict()  # the paper example's own numbers
    assert answer["coordinates"] == engine["coordinates"] == ["w1", "w4", "w5", "fs"]
    for name in ("A", "B", "C"):
        ed.assert_table_shows(page, name, answer["matrices"][name])
        for want in (engine, reference):
            for row, want_row in zip(answer["matrices"][name]["numeric"], want["matrices"][name]["numeric"]):
                assert all(math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) for a, b in zip(row, want_row))
    # A's first row is omega_1' = ...; spot-check a known entry: d(omega_1')/d(dphi) = k z_is/(z_ip J') != 0.
    _, _, cells = ed.numeric_table(page, "A")
    assert ed.shown_number(cells[0][3]) > 1000
