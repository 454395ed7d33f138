"""Issue 8, item 6: three small things users notice.

A sensor, torque input or ground dropped from the palette onto a shaft is placed next to it and
wired to it (one undo step); dropped onto something that cannot take it, it is placed next to it
unwired, with the reason. Port dots catch the pointer a few pixels off their drawing. The state
priority list reorders by dragging a row's handle, with the mouse or with the keyboard alone.
"""

from __future__ import annotations

import re

from playwright.sync_api import Locator, Page, expect

from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS


def drop_onto(page: Page, component_type: str, node_id: str) -> None:
    """HTML5 drag of a palette item onto a node on the canvas (a little off its centre)."""
    before = ed.nodes(page).count()
    target = page.get_by_test_id(f"node-{node_id}")
    box = target.bounding_box()
    assert box is not None
    page.get_by_test_id(f"palette-{component_type}").drag_to(
        target, target_position={"x": box["width"] / 2 + 6, "y": box["height"] / 2 - 3}
    )
    expect(ed.nodes(page)).to_have_count(before + 1)


def boxes_apart(page: Page, a: str, b: str) -> bool:
    ba = page.get_by_test_id(f"node-{a}").bounding_box()
    bb = page.get_by_test_id(f"node-{b}").bounding_box()
    assert ba is not None and bb is not None
    return (
        ba["x"] + ba["width"] <= bb["x"]
        or bb["x"] + bb["width"] <= ba["x"]
        or ba["y"] + ba["height"] <= bb["y"]
        or bb["y"] + bb["height"] <= ba["y"]
    )


def wire(page: Page, node: str, port: str) -> Locator:
    return page.locator(f'.react-flow__edge[data-id="{node}:{port}"]')


def message(page: Page) -> Locator:
    return page.get_by_test_id("message")


def test_sensor_dropped_onto_a_shaft_is_wired_in_one_step(page: Page) -> None:
    page.get_by_role("button", name="Add rigid shaft", exact=True).click()
    page.get_by_role("button", name="Add flexible shaft", exact=True).click()
    assert ed.node_ids(page) == ["flex1", "shaft1"]
    ed.settle(page)

    drop_onto(page, "speed_sensor", "shaft1")
    expect(wire(page, "speed1", "shaft")).to_have_count(1)
    expect(wire(page, "speed1", "shaft")).to_have_attribute("aria-label", re.compile(r" to shaft1$"))
    expect(message(page)).to_contain_text("speed1 placed next to shaft1 and connected to it")
    doc = ed.autosaved(page)
    assert ed.component(doc, "speed1")["ports"] == {"shaft": "shaft1"}
    assert boxes_apart(page, "speed1", "shaft1"), "the sensor is placed next to the shaft, not on it"
    expect(page.get_by_test_id("handle-speed1-shaft")).to_have_class(re.compile(r"\bgs-port--connected\b"))
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.get_by_test_id("canvas").screenshot(path=str(ARTIFACTS / "drop_connected_sensor.png"))

    # One undo step takes the sensor and its wire away together, redo brings both back.
    page.get_by_role("button", name="Undo", exact=True).click()
    expect(page.get_by_test_id("node-speed1")).to_have_count(0)
    expect(page.locator(".react-flow__edge")).to_have_count(0)
    assert [c["id"] for c in ed.autosaved(page)["components"]] == ["shaft1", "flex1"]
    page.get_by_role("button", name="Redo", exact=True).click()
    expect(wire(page, "speed1", "shaft")).to_have_count(1)
    assert ed.component(ed.autosaved(page), "speed1")["ports"] == {"shaft": "shaft1"}


def test_ground_torque_input_and_torsion_sensor_dropped_onto_shafts(page: Page) -> None:
    page.get_by_role("button", name="Add rigid shaft", exact=True).click()
    page.get_by_role("button", name="Add flexible shaft", exact=True).click()
    ed.settle(page)

    drop_onto(page, "ground", "shaft1")
    expect(wire(page, "ground1", "shaft")).to_have_count(1)
    drop_onto(page, "torque_input", "shaft1")
    expect(wire(page, "torque1", "shaft")).to_have_count(1)
    expect(message(page)).to_contain_text("torque1 placed next to shaft1 and connected to it")
    drop_onto(page, "torsion_sensor", "flex1")
    expect(wire(page, "torsion1", "flexible_shaft")).to_have_count(1)
    doc = ed.autosaved(page)
    assert ed.component(doc, "ground1")["ports"] == {"shaft": "shaft1"}
    assert ed.component(doc, "torque1")["ports"] == {"shaft": "shaft1"}
    assert ed.component(doc, "torsion1")["ports"] == {"flexible_shaft": "flex1"}
    for a, b in (("ground1", "shaft1"), ("torque1", "shaft1"), ("torque1", "ground1"), ("torsion1", "flex1")):
        assert boxes_apart(page, a, b), f"{a} overlaps {b}"

    # Onto a node that cannot take it: placed next to it, not wired, and the message says why.
    drop_onto(page, "speed_sensor", "flex1")
    expect(message(page)).to_have_text(
        re.compile(
            r"A speed sensor measures a rigid shaft, and flex1 is a flexible shaft: dropped speed1 next to flex1, not connected\."
        )
    )
    expect(page.locator('.react-flow__edge[data-id^="speed1:"]')).to_have_count(0)
    assert ed.component(ed.autosaved(page), "speed1").get("ports", {}) == {}
    assert boxes_apart(page, "speed1", "flex1")
    drop_onto(page, "ground", "torque1")
    expect(message(page)).to_contain_text("A ground holds a rigid shaft, and torque1 is a torque input")
    assert ed.component(ed.autosaved(page), "ground2").get("ports", {}) == {}
    assert ed.edge_ids(page) == ["ground1:shaft", "torque1:shaft", "torsion1:flexible_shaft"]


def test_port_dot_catches_the_pointer_a_few_pixels_off(page: Page) -> None:
    page.get_by_role("button", name="Add rigid shaft", exact=True).click()
    page.get_by_role("button", name="Add spur gear", exact=True).click()
    ed.settle(page)
    port = page.get_by_test_id("handle-gear1-primary")
    box = port.bounding_box()
    assert box is not None
    assert box["width"] <= 14 and box["height"] <= 14, f"the dot is drawn as before, {box}"
    x0, y0 = ed.centre(port)
    # 8 px outside the drawn dot (to its left and up a little) is still the port.
    hit = page.evaluate(
        "([x, y]) => document.elementFromPoint(x, y)?.closest('.react-flow__handle')?.dataset.testid ?? null",
        [x0 - 7, y0 - 4],
    )
    assert hit == "handle-gear1-primary"
    gear_before = page.get_by_test_id("node-gear1").bounding_box()
    x1, y1 = ed.centre(page.get_by_test_id("handle-shaft1-target"))
    page.mouse.move(x0 - 7, y0 - 4)
    page.mouse.down()
    page.mouse.move(x1 + 8, y1 + 3, steps=12)
    page.mouse.up()
    expect(wire(page, "gear1", "primary")).to_have_count(1)
    assert ed.component(ed.autosaved(page), "gear1")["ports"] == {"primary": "shaft1"}
    assert page.get_by_test_id("node-gear1").bounding_box() == gear_before, "a wire was drawn, the gear did not move"


def order(page: Page) -> list[str]:
    states = page.get_by_role("list", name="States in priority order").locator("li[data-state]")
    ids: list[str] = states.evaluate_all("els => els.map(e => e.dataset.state)")
    return ids


def test_priority_reorders_by_mouse_drag(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    panel = page.get_by_role("region", name="State priority")
    panel.scroll_into_view_if_needed()
    assert order(page) == ["w1", "w4", "w5", "w2", "w3", "fs"]
    handle = panel.get_by_role("button", name="Drag fs", exact=True)
    x0, y0 = ed.centre(handle)
    top = panel.locator('li[data-state="w1"]').bounding_box()
    assert top is not None
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(x0, y0 - 10, steps=3)
    page.mouse.move(x0, top["y"] + 4, steps=15)
    expect(panel.locator('li[data-state="fs"]')).to_have_class(re.compile(r"gs-priority__item--dragging"))
    page.wait_for_timeout(300)  # the other rows make room (their transition)
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    panel.screenshot(path=str(ARTIFACTS / "priority_mid_drag.png"))
    assert order(page) == ["w1", "w4", "w5", "w2", "w3", "fs"], "nothing is committed before the drop"
    page.mouse.up()
    expect(panel.locator("li[data-state]").first).to_have_attribute("data-state", "fs")
    assert order(page) == ["fs", "w1", "w4", "w5", "w2", "w3"]
    assert ed.autosaved(page)["state_priority"] == ["fs", "w1", "w4", "w5"]

    # One undo step; the buttons still work. (dnd-kit swallows clicks for 50 ms after a drop, so
    # that the drop is not also a click on what lies under the pointer; a person is never faster.)
    page.wait_for_timeout(100)
    page.get_by_role("button", name="Undo", exact=True).click()
    expect(panel.locator("li[data-state]").first).to_have_attribute("data-state", "w1")
    assert ed.autosaved(page)["state_priority"] == ["w1", "w4", "w5"]
    panel.get_by_role("button", name="Move w2 up", exact=True).click()
    expect(panel.locator("li[data-state]").nth(2)).to_have_attribute("data-state", "w2")
    assert ed.autosaved(page)["state_priority"] == ["w1", "w4", "w2", "w5"]


def picked_up(page: Page, live: Locator, text: str) -> None:
    """Wait for the pick-up announcement, then for dnd-kit's keyboard listeners: its KeyboardSensor
    attaches them in a setTimeout(0) after the pick-up, so a key pressed in that tick is lost (a person
    is never that fast). A timer set now fires after that one."""
    expect(live).to_contain_text(text)
    page.evaluate("() => new Promise((resolve) => setTimeout(resolve, 0))")


def test_priority_reorders_by_keyboard_only(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    panel = page.get_by_role("region", name="State priority")
    live = page.locator('[id^="DndLiveRegion"]')

    # Space picks w2 up, two arrows up, Space drops it at place 2.
    handle = panel.get_by_role("button", name="Drag w2", exact=True)
    handle.focus()
    page.keyboard.press("Space")
    picked_up(page, live, "Picked up w2, at place 4 of 6.")
    page.keyboard.press("ArrowUp")
    expect(live).to_contain_text("w2 is over place 3 of 6.")
    page.keyboard.press("ArrowUp")
    expect(live).to_contain_text("w2 is over place 2 of 6.")
    page.keyboard.press("Space")
    expect(live).to_contain_text("Dropped w2 at place 2 of 6.")
    expect(panel.locator("li[data-state]").nth(1)).to_have_attribute("data-state", "w2")
    assert order(page) == ["w1", "w2", "w4", "w5", "w3", "fs"]
    assert ed.autosaved(page)["state_priority"] == ["w1", "w2", "w4", "w5"]
    expect(handle).to_be_focused()

    # Escape cancels: fs goes up two places and comes back.
    fs = panel.get_by_role("button", name="Drag fs", exact=True)
    fs.focus()
    page.keyboard.press("Space")
    picked_up(page, live, "Picked up fs, at place 6 of 6.")
    page.keyboard.press("ArrowUp")
    expect(live).to_contain_text("fs is over place 5 of 6.")
    page.keyboard.press("ArrowUp")
    expect(live).to_contain_text("fs is over place 4 of 6.")
    page.keyboard.press("Escape")
    expect(live).to_contain_text("Moving fs cancelled; it stays at place 6 of 6.")
    assert order(page) == ["w1", "w2", "w4", "w5", "w3", "fs"]
    assert ed.autosaved(page)["state_priority"] == ["w1", "w2", "w4", "w5"]

    # And down again, to the bottom: w2 back after w3 is the default order from there on.
    handle.focus()
    page.keyboard.press("Space")
    picked_up(page, live, "Picked up w2, at place 2 of 6.")
    for place in (3, 4, 5):  # a key at a time, as a person presses them
        page.keyboard.press("ArrowDown")
        expect(live).to_contain_text(f"w2 is over place {place} of 6.")
    page.keyboard.press("Space")
    expect(panel.locator("li[data-state]").nth(4)).to_have_attribute("data-state", "w2")
    assert order(page) == ["w1", "w4", "w5", "w3", "w2", "fs"]
    assert ed.autosaved(page)["state_priority"] == ["w1", "w4", "w5", "w3"]
