"""Issue 8, item 1: documents without a layout are laid out automatically (ELK), and Tidy layout
lays out the current drawing as one undo step."""

from __future__ import annotations

import json
from typing import Any

from playwright.sync_api import FilePayload, Page, expect

from tests.cases import chain
from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS

# Per node: the symbol (the xyflow node) and the texts of its caption, in screen pixels.
BOXES_JS = """() => Object.fromEntries(
    [...document.querySelectorAll('[data-testid="canvas"] .react-flow__node')].map((n) => {
        const rects = [n, ...n.querySelectorAll('.gs-node__id, .gs-node__label')]
            .map((e) => e.getBoundingClientRect())
            .filter((r) => r.width > 0 && r.height > 0);
        const symbol = rects[0];
        return [n.dataset.id, {
            symbol: { x: symbol.x, y: symbol.y, w: symbol.width, h: symbol.height },
            parts: rects.map((r) => ({ x: r.x, y: r.y, w: r.width, h: r.height })),
        }];
    }))"""

Box = dict[str, float]


def boxes(page: Page) -> dict[str, dict[str, Any]]:
    ed.settle(page)
    return page.evaluate(BOXES_JS)  # type: ignore[no-any-return]


def overlap(a: Box, b: Box) -> bool:
    return (
        a["x"] < b["x"] + b["w"] and b["x"] < a["x"] + a["w"] and a["y"] < b["y"] + b["h"] and b["y"] < a["y"] + a["h"]
    )


def overlapping(found: dict[str, dict[str, Any]]) -> list[str]:
    """Pairs of nodes whose symbols or caption texts overlap."""
    ids = sorted(found)
    pairs = []
    for i, a in enumerate(ids):
        for b in ids[i + 1 :]:
            if any(overlap(p, q) for p in found[a]["parts"] for q in found[b]["parts"]):
                pairs.append(f"{a} / {b}")
    return pairs


def cx(found: dict[str, dict[str, Any]], node: str) -> float:
    s = found[node]["symbol"]
    return float(s["x"] + s["w"] / 2)


def open_doc(page: Page, doc: dict[str, Any], name: str) -> None:
    payload: FilePayload = {"name": name, "mimeType": "application/json", "buffer": json.dumps(doc).encode()}
    page.get_by_test_id("open-file").set_input_files(files=[payload])
    # laid out first (ELK; a long chain twice, the second time wrapped): seconds on a busy machine
    expect(page.get_by_test_id("message")).to_contain_text(f"Opened {name}.", timeout=30_000)
    expect(ed.nodes(page)).to_have_count(len(doc["components"]))
    ed.assert_all_in_view(page)


def assert_laid_out(page: Page, doc: dict[str, Any]) -> dict[str, dict[str, Any]]:
    found = boxes(page)
    assert sorted(found) == sorted(c["id"] for c in doc["components"])
    assert overlapping(found) == []
    saved = ed.autosaved(page)
    assert saved["components"] == doc["components"]  # the topology itself is untouched
    assert sorted(saved["layout"]) == sorted(found)  # every component got a position
    return found


SIDES = {
    "a": "left",
    "primary": "left",
    "carrier": "left",
    "b": "right",
    "secondary": "right",
    "sun": "right",
    "ring": "right",
}


def assert_connectors_between(found: dict[str, dict[str, Any]], doc: dict[str, Any]) -> None:
    """Each connector lies between the shafts it joins: left-hand ports' shafts to its left."""
    for c in doc["components"]:
        if c["type"] not in ("flexible_shaft", "spur_gear", "clutch", "planetary_gear"):
            continue
        for port, shaft in c["ports"].items():
            if port == "planets" or shaft is None:
                continue
            if SIDES[port] == "left":
                assert cx(found, shaft) < cx(found, c["id"]), f"{shaft} left of {c['id']} ({port})"
            else:
                assert cx(found, shaft) > cx(found, c["id"]), f"{shaft} right of {c['id']} ({port})"


def test_a_layout_less_chain_is_laid_out_along_the_power_flow(page: Page) -> None:
    doc = chain(8, symbolic=False)
    assert "layout" not in doc
    open_doc(page, doc, "chain8.json")
    found = assert_laid_out(page, doc)
    xs = [cx(found, f"s{i}") for i in range(1, 9)]
    assert xs == sorted(xs) and len(set(xs)) == 8, f"shafts out of chain order: {xs}"
    for i in range(1, 8):
        connector = f"f{i}" if i % 2 == 1 else f"g{i}"
        assert xs[i - 1] < cx(found, connector) < xs[i], f"{connector} between s{i} and s{i + 1}"
    assert_connectors_between(found, doc)
    # the torque input above the first shaft, the sensor below the last
    assert abs(cx(found, "T_in") - xs[0]) < 2 and found["T_in"]["symbol"]["y"] < found["s1"]["symbol"]["y"]
    assert abs(cx(found, "n_out") - xs[7]) < 2 and found["n_out"]["symbol"]["y"] > found["s8"]["symbol"]["y"]
    # fitted at a zoom of about 0.5 (15 parts in a row; the old one-row placement of all 17 was 0.36)
    assert found["s1"]["symbol"]["w"] > 84 * 0.45
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "layout-chain8.png"))
    # Undo goes back to the drawing before Open (the empty one), in one step
    page.get_by_role("button", name="Undo", exact=True).click()
    expect(ed.nodes(page)).to_have_count(0)


def test_a_long_layout_less_chain_is_cut_into_rows(page: Page) -> None:
    """100 shafts in one row are unreadable at any zoom: the rows read like lines of text."""
    n = 100
    doc = chain(n, symbolic=False)
    open_doc(page, doc, "chain100.json")
    found = assert_laid_out(page, doc)
    centres = [(found[f"s{i}"]["symbol"]["y"], cx(found, f"s{i}")) for i in range(1, n + 1)]
    rows = sorted({round(y) for y, _ in centres})
    assert len(rows) >= 5, rows
    reading = sorted(range(n), key=lambda i: (round(centres[i][0]), centres[i][1]))
    assert reading == list(range(n)), "shafts out of chain order in reading order"
    # fitted, the shafts are drawn at a third of their size or more (one row: 0.05)
    assert found["s1"]["symbol"]["w"] > 84 * 0.3, found["s1"]["symbol"]
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "layout-chain100.png"))


def test_a_layout_less_ravigneaux_is_laid_out(page: Page) -> None:
    doc = ed.example("ravigneaux")
    del doc["layout"]
    open_doc(page, doc, "ravigneaux-no-layout.json")
    found = assert_laid_out(page, doc)
    assert_connectors_between(found, doc)
    assert cx(found, "turbine") < cx(found, "carrier") < cx(found, "ring")
    assert ed.wait_checked(page) == "No problems found: ready to compute."
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "layout-ravigneaux.png"))


TRANSFORMS_JS = """() => Object.fromEntries(
    [...document.querySelectorAll('[data-testid="canvas"] .react-flow__node')].map((n) => [n.dataset.id, n.style.transform]))"""

WAIT_LAYOUT_JS = """([key, want, equal]) => {
    const text = localStorage.getItem(key);
    const got = text ? JSON.stringify(JSON.parse(text).layout) : null;
    return (got === JSON.stringify(want)) === equal;
}"""


def wait_autosaved_layout(page: Page, layout: dict[str, Any], *, equal: bool) -> None:
    page.wait_for_function(WAIT_LAYOUT_JS, arg=[ed.AUTOSAVE_KEY, layout, equal], polling=100)


def test_tidy_layout_then_undo_restores_the_messy_drawing(page: Page) -> None:
    doc = ed.example("paper_fig3")
    # a messy drawing: everything piled up on a diagonal
    doc["layout"] = {c["id"]: {"x": 12 * i, "y": 9 * i} for i, c in enumerate(doc["components"])}
    open_doc(page, doc, "messy.json")
    messy = ed.autosaved(page)
    assert messy == doc
    assert overlapping(boxes(page)) != []
    placed = page.evaluate(TRANSFORMS_JS)  # node positions on the canvas (flow coordinates)

    page.get_by_role("button", name="Tidy layout", exact=True).click()
    wait_autosaved_layout(page, messy["layout"], equal=False)
    tidy = ed.autosaved(page)
    assert tidy["components"] == doc["components"]
    assert sorted(tidy["layout"]) == sorted(messy["layout"])
    ed.assert_all_in_view(page)
    found = boxes(page)
    assert overlapping(found) == []
    assert_connectors_between(found, doc)
    assert page.evaluate(TRANSFORMS_JS) != placed

    page.get_by_role("button", name="Undo", exact=True).click()  # one step back: the messy drawing
    wait_autosaved_layout(page, messy["layout"], equal=True)
    assert ed.autosaved(page) == messy
    expect(page.locator('[data-testid="canvas"] .react-flow__node').first).to_be_visible()
    assert page.evaluate(TRANSFORMS_JS) == placed
    page.get_by_role("button", name="Redo", exact=True).click()
    wait_autosaved_layout(page, tidy["layout"], equal=True)
    assert ed.autosaved(page) == tidy
