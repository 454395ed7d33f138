"""Scenario: the editor without a mouse (issue 8, item 3).

The paper's Fig. 3 is drawn with the keyboard only: no mouse event at all, only key presses and
``focus()`` where a user would Tab to a control. Components come from the palette (Enter or
Space), ids, labels and parameters are typed into the inspector, nodes are selected with Enter,
wires are made with the inspector's port comboboxes and with Enter + arrow keys / Tab + Enter on
a focused port handle, the state priority with its buttons, Compute and the numeric display with
their controls. Besides: a port handle shows a focus ring and wires by Enter, Arrow, Enter (one
undo step, Escape cancels); the picked shaft is brought into view; Tab walks toolbar -> palette
-> canvas -> inspector -> results, and on an empty canvas the hint's button comes before the zoom
controls.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import httpx
from playwright.sync_api import FloatRect, Locator, Page, expect

from gearspace import build_model
from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS
from tests.live import Server

# Palette button, id, and the key that adds it (both Enter and Space must work).
ADD: list[tuple[str, str, str]] = [
    ("Add flexible shaft", "fs", "Enter"),
    ("Add rigid shaft", "w1", "Enter"),
    ("Add rigid shaft", "w2", "Space"),
    ("Add rigid shaft", "w3", "Enter"),
    ("Add rigid shaft", "w4", "Enter"),
    ("Add rigid shaft", "w5", "Space"),
    ("Add spur gear", "gear", "Enter"),
    ("Add planetary gear set", "diff", "Enter"),
    ("Add torque input", "T_engine", "Enter"),
    ("Add torque input", "T_wheel_L", "Space"),
    ("Add torque input", "T_wheel_R", "Enter"),
    ("Add speed sensor", "n_engine", "Enter"),
    ("Add speed sensor", "n_wheel_L", "Enter"),
    ("Add speed sensor", "n_wheel_R", "Space"),
]

# Wired in the inspector: the node is selected with Enter, each port chosen in its combobox.
BY_COMBOBOX: list[tuple[str, str, str, str]] = [
    ("gear", "primary", "primary", "w1"),
    ("gear", "secondary", "secondary", "w2"),
    ("fs", "a", "a", "w2"),
    ("fs", "b", "b", "w3"),
]

# Wired on the canvas: Tab to the port handle, Enter, arrow keys (or Tab) to the shaft, Enter.
BY_HANDLE: list[tuple[str, str, str, str]] = [
    ("diff", "carrier", "ArrowRight", "w3"),
    ("diff", "ring", "Tab", "w4"),
    ("diff", "sun", "ArrowLeft", "w5"),
    ("T_engine", "shaft", "ArrowDown", "w1"),
    ("T_wheel_L", "shaft", "ArrowRight", "w4"),
    ("T_wheel_R", "shaft", "Tab", "w5"),
    ("n_engine", "shaft", "ArrowUp", "w1"),
    ("n_wheel_L", "shaft", "ArrowRight", "w4"),
    ("n_wheel_R", "shaft", "ArrowRight", "w5"),
]


# -- keyboard helpers -----------------------------------------------------------------------------


def focused_testid(page: Page) -> str | None:
    testid = page.evaluate("() => document.activeElement?.getAttribute('data-testid') ?? null")
    return testid if isinstance(testid, str) else None


def type_into(page: Page, box: Locator, text: str) -> None:
    """Go to a text field (as by Tab), select what it holds and type over it."""
    box.focus()
    page.keyboard.press("Control+a")
    page.keyboard.type(text)
    expect(box).to_have_value(text)


def key_value(page: Page, param: str, value: float | int) -> None:
    type_into(page, ed.inspector(page).get_by_role("textbox", name=f"{param} value", exact=True), str(value))


def key_symbol(page: Page, param: str, symbol: str, value: float | int) -> None:
    panel = ed.inspector(page)
    switch = panel.get_by_role("switch", name=f"{param} is symbolic", exact=True)
    switch.focus()
    page.keyboard.press("Space")
    expect(switch).to_be_checked()
    type_into(page, panel.get_by_role("textbox", name=f"{param} symbol", exact=True), symbol)
    key_value(page, param, value)


def press_button(page: Page, button: Locator, key: str = "Enter") -> None:
    button.focus()
    page.keyboard.press(key)


def node_group(page: Page, cid: str) -> Locator:
    """The canvas node (xyflow's focusable wrapper, role group, named after the component)."""
    return page.get_by_role("group", name=re.compile(rf"^[A-Z][a-z]+(?: [a-z]+){{0,2}} {re.escape(cid)}(: .*)?$"))


def select_by_keyboard(page: Page, cid: str) -> None:
    """Focus the node on the canvas (as by Tab) and press Enter: the inspector shows it."""
    node_group(page, cid).focus()
    page.keyboard.press("Enter")
    expect(ed.inspector(page).get_by_role("textbox", name="Id", exact=True)).to_have_value(cid)


def choose(page: Page, select: Locator, value: str) -> None:
    """Pick an option of a native select with the arrow keys (no popup, no mouse)."""
    values: list[str] = select.evaluate("s => [...s.options].map(o => o.value)")
    now, want = values.index(select.input_value()), values.index(value)
    select.focus()
    for _ in range(abs(want - now)):
        page.keyboard.press("ArrowDown" if want > now else "ArrowUp")
    expect(select).to_have_value(value)


def tab_to_port(page: Page, node: str, port: str) -> Locator:
    """From the node, Tab to one of its port handles."""
    handle = page.get_by_test_id(f"handle-{node}-{port}")
    node_group(page, node).focus()
    for _ in range(8):
        page.keyboard.press("Tab")
        if focused_testid(page) == f"handle-{node}-{port}":
            break
    expect(handle).to_be_focused()
    return handle


def picked(page: Page) -> str | None:
    testid = page.locator('[data-key-target="picked"]').get_attribute("data-testid")
    return testid.removeprefix("node-") if testid else None


def wire_by_keys(page: Page, node: str, port: str, step_key: str, shaft: str) -> None:
    """Enter on the focused handle, step_key until ``shaft`` is picked, Enter: the wire is drawn."""
    tab_to_port(page, node, port)
    page.keyboard.press("Enter")
    expect(page.locator('[data-key-target="picked"]')).to_have_count(1)
    candidates = page.locator("[data-key-target]").count()
    for _ in range(candidates):
        current = picked(page)
        if current == shaft:
            break
        page.keyboard.press(step_key)
        if candidates > 1:
            expect(page.locator('[data-key-target="picked"]')).not_to_have_attribute("data-testid", f"node-{current}")
    assert picked(page) == shaft
    page.keyboard.press("Enter")
    expect(page.locator("[data-key-target]")).to_have_count(0)
    wire = page.locator(f'.react-flow__edge[data-id="{node}:{port}"]')
    expect(wire).to_have_count(1)
    expect(wire).to_have_attribute("aria-label", re.compile(rf" to {re.escape(shaft)}$"))


def fill_in(page: Page, cid: str, spec: dict[str, Any]) -> None:
    """The paper example's parameters, typed (as test_build_paper_example's fill_in)."""
    if spec["type"] == "rigid_shaft":
        if cid == "w1":
            key_symbol(page, "Inertia", "J_1", spec["inertia"]["value"])
        else:
            key_value(page, "Inertia", spec["inertia"]["value"])
        key_value(page, "Damping", spec["damping"]["value"])
    elif spec["type"] == "flexible_shaft":
        key_value(page, "Stiffness", spec["stiffness"]["value"])
        key_value(page, "Damping", spec["damping"]["value"])
    elif spec["type"] == "spur_gear":
        key_symbol(page, "Teeth primary", "z_ip", spec["teeth_primary"]["value"])
        key_value(page, "Teeth secondary", spec["teeth_secondary"]["value"])
    elif spec["type"] == "planetary_gear":
        box = ed.inspector(page).get_by_role("checkbox", name="Planet ports present")
        box.focus()
        page.keyboard.press("Space")
        expect(box).to_be_checked()
        key_value(page, "Teeth sun", spec["teeth_sun"]["value"])
        key_value(page, "Teeth ring", spec["teeth_ring"]["value"])
        key_value(page, "Teeth planet 1", spec["teeth_planets"][0])


def no_mouse(page: Page) -> None:
    """Count every mouse and pointer event the page sees (there must be none)."""
    page.evaluate(
        """() => {
            window.__mouseEvents = [];
            for (const type of ['mousedown', 'mouseup', 'click', 'pointerdown', 'pointerup', 'dblclick', 'contextmenu']) {
                window.addEventListener(type, (e) => {
                    // a click fired by Enter/Space on a button has detail 0 and no pointer
                    if (type === 'click' && e.detail === 0) return;
                    window.__mouseEvents.push(type);
                }, true);
            }
        }"""
    )


# -- the scenarios --------------------------------------------------------------------------------


def test_build_paper_fig3_with_the_keyboard(page: Page, server: Server, tmp_path: Path) -> None:
    paper = ed.example("paper_fig3")
    specs = {c["id"]: c for c in paper["components"]}
    expect(page.get_by_role("button", name="Load the paper example (Fig. 3)")).to_be_visible()
    no_mouse(page)
    panel = ed.inspector(page)

    # Components: Enter or Space on a palette item adds it, selected; then id, label, parameters.
    for n, (button, cid, key) in enumerate(ADD):
        press_button(page, page.get_by_role("button", name=button, exact=True), key)
        expect(ed.nodes(page)).to_have_count(n + 1)
        id_box = panel.get_by_role("textbox", name="Id", exact=True)
        type_into(page, id_box, cid)
        page.keyboard.press("Enter")
        expect(page.get_by_test_id(f"node-{cid}")).to_be_attached()
        expect(panel.get_by_role("textbox", name="Id", exact=True)).to_have_value(cid)
        type_into(page, panel.get_by_role("textbox", name="Label", exact=True), specs[cid]["label"])
        fill_in(page, cid, specs[cid])
    assert ed.node_ids(page) == sorted(specs)

    # Wires in the inspector: select the node with Enter, choose each port's shaft.
    for node, port, label, shaft in BY_COMBOBOX:
        select_by_keyboard(page, node)
        combo = panel.get_by_role("combobox", name=f"Port {label}", exact=True)
        options = combo.locator("option").all_inner_texts()
        assert options == ["not connected", "w1", "w2", "w3", "w4", "w5"], options
        choose(page, combo, shaft)
        expect(page.locator(f'.react-flow__edge[data-id="{node}:{port}"]')).to_have_attribute(
            "aria-label", re.compile(rf" to {shaft}$")
        )
    # Wires on the canvas: Tab to the port handle, Enter, arrows or Tab, Enter.
    for node, port, key, shaft in BY_HANDLE:
        wire_by_keys(page, node, port, key, shaft)
    expected_wires = sorted(f"{n}:{p}" for n, p, _, _ in BY_COMBOBOX + BY_HANDLE)
    assert ed.edge_ids(page) == expected_wires

    # State priority w1, w4, w5: Enter on "Move w4 up" / "Move w5 up", twice each.
    states = page.get_by_role("list", name="States in priority order").locator("li[data-state]")
    priority = page.get_by_role("region", name="State priority")
    for shaft in ("w4", "w5"):
        for _ in range(2):
            press_button(page, priority.get_by_role("button", name=f"Move {shaft} up"))
    assert states.evaluate_all("els => els.map(e => e.dataset.state)") == ["w1", "w4", "w5", "w2", "w3", "fs"]

    assert ed.wait_checked(page) == "No problems found: ready to compute."
    with page.expect_download() as info:
        press_button(page, page.get_by_role("button", name="Save", exact=True))
    saved_path = tmp_path / "keyed.json"
    info.value.save_as(saved_path)
    saved = json.loads(saved_path.read_text(encoding="utf-8"))
    ed.assert_same_topology(saved, paper)

    press_button(page, page.get_by_role("button", name="Compute", exact=True))
    expect(page.get_by_test_id("results-summary")).to_be_visible(timeout=30_000)
    expect(page.get_by_test_id("coordinates-summary")).to_contain_text("q = (w1, w4, w5, fs), 4 degrees of freedom")
    numeric = page.get_by_role("radio", name="Numeric")
    numeric.focus()
    page.keyboard.press("Space")
    expect(numeric).to_be_checked()

    answer = httpx.post(server.base_url + "/api/v1/model", json=paper, timeout=30).json()
    mine = httpx.post(server.base_url + "/api/v1/model", json=saved, timeout=30).json()
    engine = build_model(saved).to_dict()
    assert answer["coordinates"] == mine["coordinates"] == engine["coordinates"] == ["w1", "w4", "w5", "fs"]
    for name in ("A", "B", "C", "D"):
        if name != "D":
            ed.assert_table_shows(page, name, answer["matrices"][name])
        for row, want_row in zip(mine["matrices"][name]["numeric"], answer["matrices"][name]["numeric"]):
            assert all(math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) for a, b in zip(row, want_row))
    assert page.evaluate("window.__mouseEvents") == []


def test_port_handle_focus_ring_and_enter_arrow_enter(page: Page) -> None:
    no_mouse(page)
    for button in ("Add rigid shaft", "Add rigid shaft", "Add spur gear"):
        press_button(page, page.get_by_role("button", name=button, exact=True))
    expect(ed.nodes(page)).to_have_count(3)
    ed.settle(page)

    handle = tab_to_port(page, "gear1", "primary")
    ring = handle.evaluate(
        "h => { const s = getComputedStyle(h); return {style: s.outlineStyle, width: s.outlineWidth, shadow: s.boxShadow}; }"
    )
    assert ring["style"] == "solid" and ring["width"] == "2px", ring
    assert ring["shadow"] != "none", ring
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    gear = page.get_by_test_id("node-gear1").bounding_box()
    assert gear is not None
    clip: FloatRect = {
        "x": gear["x"] - 60,
        "y": gear["y"] - 50,
        "width": gear["width"] + 120,
        "height": gear["height"] + 100,
    }
    page.screenshot(path=str(ARTIFACTS / "keyboard-port-focus-ring.png"), clip=clip)

    # Enter starts: both shafts are candidates, the nearest one picked; Escape cancels.
    page.keyboard.press("Enter")
    expect(page.locator("[data-key-target]")).to_have_count(2)
    expect(page.locator('[data-key-target="picked"]')).to_have_count(1)
    expect(page.get_by_test_id("message")).to_contain_text("Wiring the port primary of gear1")
    page.screenshot(path=str(ARTIFACTS / "keyboard-wiring-picked.png"), full_page=True)
    first = picked(page)
    page.keyboard.press("Escape")
    expect(page.locator("[data-key-target]")).to_have_count(0)
    assert ed.edge_ids(page) == []
    expect(handle).to_be_focused()

    # Enter, Arrow, Enter: the wire goes to the other shaft.
    page.keyboard.press("Enter")
    assert picked(page) == first
    page.keyboard.press("ArrowRight")
    expect(page.locator('[data-key-target="picked"]')).not_to_have_attribute("data-testid", f"node-{first}")
    other = picked(page)
    assert other in {"shaft1", "shaft2"} and other != first
    page.keyboard.press("Enter")
    expect(page.locator('.react-flow__edge[data-id="gear1:primary"]')).to_have_attribute(
        "aria-label", re.compile(rf" to {other}$")
    )
    assert ed.component(ed.autosaved(page), "gear1")["ports"] == {"primary": other}
    expect(handle).to_be_focused()

    # One undo step: Ctrl+Z removes the wire, Ctrl+Shift+Z brings it back.
    page.keyboard.press("Control+z")
    expect(page.locator(".react-flow__edge")).to_have_count(0)
    page.keyboard.press("Control+Shift+z")
    expect(page.locator('.react-flow__edge[data-id="gear1:primary"]')).to_have_count(1)

    # The inspector's port comboboxes (gear1 is still selected): move the wire, remove it, undo.
    panel = ed.inspector(page)
    primary = panel.get_by_role("combobox", name="Port primary", exact=True)
    secondary = panel.get_by_role("combobox", name="Port secondary", exact=True)
    expect(primary).to_have_value(other)
    expect(secondary).to_have_value("")
    assert secondary.locator("option").all_inner_texts() == ["not connected", "shaft1", "shaft2"]
    choose(page, secondary, first or "")
    expect(page.locator('.react-flow__edge[data-id="gear1:secondary"]')).to_have_count(1)
    secondary.locator("xpath=ancestor::fieldset[1]").screenshot(path=str(ARTIFACTS / "keyboard-inspector-ports.png"))
    page.wait_for_timeout(1100)  # quick changes of one combobox merge into one undo step: let it pass
    choose(page, secondary, "")
    expect(page.locator('.react-flow__edge[data-id="gear1:secondary"]')).to_have_count(0)
    page.keyboard.press("Control+z")
    expect(secondary).to_have_value(first or "")
    assert page.evaluate("window.__mouseEvents") == []


AREA_JS = """() => {
    const el = document.activeElement;
    if (!el || el === document.body) return 'none';
    // the palette's splitter sits on the canvas' edge but belongs to the palette (it resizes it)
    const areas = [['.gs-toolbar', 'toolbar'], ['.gs-palette', 'palette'], ['.gs-splitter--palette', 'palette'],
        ['.gs-canvas', 'canvas'],
        ['.gs-inspector', 'inspector'], ['section[aria-label="Results"]', 'results'], ['.gs-side', 'side'],
        ['.gs-message', 'message']];
    for (const [sel, name] of areas) if (el.closest(sel)) return name;
    return 'other:' + el.tagName;
}"""


def test_tab_order_toolbar_palette_canvas_inspector_results(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    ed.settle(page)
    page.get_by_role("combobox", name="Load preset").focus()
    seen: list[str] = []
    for _ in range(400):
        area = page.evaluate(AREA_JS)
        if not seen or seen[-1] != area:
            seen.append(area)
        if area == "results":
            break
        page.keyboard.press("Tab")
    order = [a for a in seen if a != "side" and a != "message"]
    assert order == ["toolbar", "palette", "canvas", "inspector", "results"], seen


def test_empty_canvas_hint_before_controls(page: Page) -> None:
    last = page.get_by_role("button", name="Add torsion sensor", exact=True)
    last.focus()
    page.keyboard.press("Tab")
    expect(page.get_by_role("separator", name="Resize the component palette")).to_be_focused()
    page.keyboard.press("Tab")
    expect(page.get_by_role("button", name="Load the paper example (Fig. 3)")).to_be_focused()
    page.keyboard.press("Tab")
    assert page.evaluate("() => !!document.activeElement.closest('.react-flow__controls')")
    # Enter on the hint's button loads the example; Enter on a node selects it.
    page.get_by_role("button", name="Load the paper example (Fig. 3)").focus()
    page.keyboard.press("Enter")
    expect(ed.nodes(page)).to_have_count(14)
    select_by_keyboard(page, "w1")


def test_picked_shaft_is_brought_into_view(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    ed.assert_all_in_view(page)
    zoom_in = page.get_by_role("button", name="Zoom In", exact=True)
    for _ in range(4):
        press_button(page, zoom_in)
    ed.settle(page)
    canvas = page.get_by_test_id("canvas").bounding_box()
    assert canvas is not None
    outside = set(page.evaluate(ed.OUTSIDE_JS))
    assert outside & {"w1", "w2", "w3", "w4", "w5"}, outside  # some shafts are out of view
    tab_to_port(page, "T_engine", "shaft")
    page.keyboard.press("Enter")
    seen = set()
    for _ in range(5):  # the five rigid shafts, each in view when picked
        page.keyboard.press("ArrowRight")
        ed.settle(page)
        shaft = picked(page)
        seen.add(shaft)
        x, y = ed.centre(page.get_by_test_id(f"node-{shaft}"))
        assert canvas["x"] < x < canvas["x"] + canvas["width"], (shaft, x)
        assert canvas["y"] < y < canvas["y"] + canvas["height"], (shaft, y)
    assert seen == {"w1", "w2", "w3", "w4", "w5"}
    page.keyboard.press("Escape")
    assert ed.component(ed.autosaved(page), "T_engine")["ports"] == {"shaft": "w1"}
