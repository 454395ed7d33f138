"""Issue 18: large drawings you can read. After Tidy layout the wires of the 8- and 10-speed run
along ELK's orthogonal routes (bends at right angles), the power flows left to right (the input
left of the output, nothing under the minimap), and the captions say what an engineer reads on a
drawing (a gear's teeth and ratio, a planetary set's teeth, a clutch's state), in full on hover
and keyboard focus. Screenshots of the presets before and after Tidy layout at 1440 x 900."""

from __future__ import annotations

import json
import re
from collections import deque
from collections.abc import Iterator
from typing import Any

import pytest
from playwright.sync_api import Browser, FilePayload, Page, expect

from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS
from tests.live import Server

# Per node: its symbol and the texts of its caption (id, data line, label), in screen pixels; the
# canvas zoom; the font sizes of the caption texts on screen; the parts under the canvas overlays.
MEASURE_JS = """() => {
    const t = document.querySelector('.react-flow__viewport').style.transform;
    const zoom = parseFloat((t.match(/scale\\(([^)]+)\\)/) || [0, '1'])[1]);
    const parts = '.gs-node__id, .gs-node__spec, .gs-node__label';
    const rect = (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; };
    const nodes = Object.fromEntries([...document.querySelectorAll('[data-testid="canvas"] .react-flow__node')]
        .map((n) => [n.dataset.id, {
            symbol: rect(n),
            parts: [n, ...n.querySelectorAll(parts)].map(rect).filter((r) => r.w > 0 && r.h > 0),
        }]));
    const overlays = [...document.querySelectorAll('.react-flow__minimap, .react-flow__controls')].map(rect);
    const meets = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
    const covered = Object.entries(nodes)
        .filter(([, n]) => n.parts.some((p) => overlays.some((o) => meets(p, o))))
        .map(([id]) => id);
    const fonts = [...document.querySelectorAll(parts)].map((e) => parseFloat(getComputedStyle(e).fontSize) * zoom);
    return { zoom, nodes, covered, minFont: Math.min(...fonts), minimaps: document.querySelectorAll('.react-flow__minimap').length };
}"""

# Every wire: how it is drawn (along the layout's route or a step path) and the points of its path.
WIRES_JS = """() => Object.fromEntries([...document.querySelectorAll('.react-flow__edge')].map((e) => {
    const path = e.querySelector('path.gs-wire');
    const d = path.getAttribute('d');
    return [e.dataset.id, { route: path.dataset.route, points: (d.match(/[MLQ]/g) || []).length, d }];
}))"""

SATELLITES = {"torque_input", "speed_sensor", "ground", "torsion_sensor"}
PRESETS = sorted(p.stem for p in ed.EXAMPLES.glob("*.json"))
# The wire routes of the last automatic layout, kept beside the autosave (store/slices/files.ts).
ROUTES_KEY = "gearspace.editor.routes"


def flow_ends(doc: dict[str, Any]) -> tuple[str, set[str]]:
    """The input shaft and the output shafts: the shift table's, else the first torque input's shaft
    and the shafts with a torque input or speed sensor farthest from it (as the layout reads them)."""
    shafts = {c["id"] for c in doc["components"] if c["type"] == "rigid_shaft"}
    on = [
        (c["type"], c["ports"].get("shaft")) for c in doc["components"] if c["type"] in ("torque_input", "speed_sensor")
    ]
    table = doc.get("shift_table") or {}
    start = table.get("input") or next(s for t, s in on if t == "torque_input" and s in shafts)
    if table.get("output"):
        return start, {table["output"]}
    neighbours: dict[str, set[str]] = {s: set() for s in shafts}
    for c in doc["components"]:
        if c["type"] == "rigid_shaft":
            continue
        ports = [v for k, v in c.get("ports", {}).items() if k != "planets"] + list(
            c.get("ports", {}).get("planets") or []
        )
        joined = [v for v in ports if v in shafts]
        for a in joined:
            neighbours[a] |= set(joined) - {a}
    distance = {start: 0}
    queue = deque([start])
    while queue:
        a = queue.popleft()
        for b in neighbours[a]:
            if b not in distance:
                distance[b] = distance[a] + 1
                queue.append(b)
    marked = {s for _, s in on if s in distance and s != start}
    far = max(distance[s] for s in marked)
    return start, {s for s in marked if distance[s] == far}


@pytest.fixture
def wide(browser: Browser, server: Server) -> Iterator[Page]:
    """The editor at 1440 x 900 (a laptop screen), empty local storage."""
    context = browser.new_context(viewport={"width": 1440, "height": 900})
    page = context.new_page()
    page.set_default_timeout(20_000)
    page.goto(server.base_url + "/")
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    yield page
    context.close()


def measure(page: Page) -> dict[str, Any]:
    ed.settle(page)
    return page.evaluate(MEASURE_JS)  # type: ignore[no-any-return]


def wires(page: Page) -> dict[str, dict[str, Any]]:
    return page.evaluate(WIRES_JS)  # type: ignore[no-any-return]


def overlap(a: dict[str, float], b: dict[str, float]) -> bool:
    return (
        a["x"] < b["x"] + b["w"] and b["x"] < a["x"] + a["w"] and a["y"] < b["y"] + b["h"] and b["y"] < a["y"] + a["h"]
    )


def overlapping(nodes: dict[str, dict[str, Any]]) -> list[str]:
    ids = sorted(nodes)
    return [
        f"{a} / {b}"
        for i, a in enumerate(ids)
        for b in ids[i + 1 :]
        if any(overlap(p, q) for p in nodes[a]["parts"] for q in nodes[b]["parts"])
    ]


def cx(nodes: dict[str, dict[str, Any]], node: str) -> float:
    s = nodes[node]["symbol"]
    return float(s["x"] + s["w"] / 2)


def tidy(page: Page) -> None:
    """Press Tidy layout and wait for its routes (kept beside the autosave). A preset is stored as
    Tidy layout lays it out, so its positions do not change: the routes say the layout is done."""
    page.evaluate(f"localStorage.removeItem({ROUTES_KEY!r})")
    page.get_by_role("button", name="Tidy layout", exact=True).click()
    page.wait_for_function(
        f"() => !!localStorage.getItem({ROUTES_KEY!r})",
        polling=100,
        timeout=30_000,
    )
    ed.assert_all_in_view(page)


def wait_routed(page: Page, doc: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Wait until every wire between two boxes is drawn along the layout's route; return the wires."""
    between = [
        f"{c['id']}:{port}"
        for c in doc["components"]
        if c["type"] not in SATELLITES
        for port, v in (c.get("ports") or {}).items()
        if isinstance(v, str)
    ]
    page.wait_for_function(
        """(ids) => ids.every((id) => {
            const p = document.querySelector(`.react-flow__edge[data-id="${id}"] path.gs-wire`);
            return !p || p.dataset.route === 'layout';
        })""",
        arg=between,
        polling=100,
        timeout=30_000,
    )
    return wires(page)


def shot(page: Page, name: str) -> None:
    ed.settle(page)
    page.screenshot(path=str(ARTIFACTS / f"{name}.png"))


# Caption texts keep 9.5 px on screen down to this zoom (styles/canvas.css: they grow in the drawing).
READABLE_ZOOM = 0.4


def assert_readable(page: Page, doc: dict[str, Any]) -> dict[str, Any]:
    """Nothing under the minimap or the zoom buttons, no symbol or caption text over another, and,
    fitted at 40 % or more, captions at least 9.5 px (a drawing fitted smaller at 1440 x 900, the
    long drivetrain presets, is too long for one screen: its text stops growing at 40 %)."""
    found = measure(page)
    assert found["minimaps"] == 1, "the minimap is shown at 1440 x 900"
    assert sorted(found["nodes"]) == sorted(c["id"] for c in doc["components"])
    assert found["covered"] == [], "under the minimap or the zoom buttons"
    assert overlapping(found["nodes"]) == [], overlapping(found["nodes"])
    if found["zoom"] >= READABLE_ZOOM:
        assert found["minFont"] >= 9.5 - 0.01, found["minFont"]
    return found


@pytest.mark.parametrize("preset", ["eight_speed_automatic", "ten_speed_automatic"])
def test_tidy_layout_draws_orthogonal_wires_from_input_to_output(wide: Page, preset: str) -> None:
    page = wide
    doc = ed.example(preset)
    ed.load_preset(page, preset)
    ed.assert_all_in_view(page)
    # the preset is stored as Tidy layout lays it out: its wires follow the routes without Tidy
    # layout (laid out in the background), and opening it changed nothing: no unsaved mark
    wait_routed(page, doc)
    assert ed.autosaved(page)["layout"] == doc["layout"]
    expect(page.get_by_test_id("unsaved")).to_have_count(0)
    shot(page, f"readable-{preset}-before")

    tidy(page)
    shot(page, f"readable-{preset}-after")
    found = assert_readable(page, doc)
    assert found["zoom"] >= READABLE_ZOOM, found["zoom"]
    nodes = found["nodes"]
    # the power flows left to right: the input shaft and its torque input left of the output and its sensor
    table = doc["shift_table"]
    assert cx(nodes, table["input"]) < cx(nodes, table["output"])
    assert cx(nodes, "T_engine") < cx(nodes, "n_out")
    connectors = [c["id"] for c in doc["components"] if c["type"] in ("planetary_gear", "clutch")]
    assert all(cx(nodes, table["input"]) < cx(nodes, c) < cx(nodes, table["output"]) for c in connectors)
    # every wire between two boxes along its route, many with bends; the satellites' wires are short and straight
    drawn = wires(page)
    kinds = {c["id"]: c["type"] for c in doc["components"]}
    between = {w: v for w, v in drawn.items() if kinds[w.split(":")[0]] not in SATELLITES}
    assert between and all(v["route"] == "layout" for v in between.values()), between
    bent = [w for w, v in between.items() if v["points"] > 2]
    assert len(bent) >= len(between) // 2, bent

    # a reload draws the same wires along the same routes
    page.reload()
    expect(ed.nodes(page)).to_have_count(len(doc["components"]))
    ed.settle(page)
    assert {w: v["d"] for w, v in wires(page).items() if w in between} == {w: v["d"] for w, v in between.items()}

    # a node dragged away: its wires become step paths, the others keep their routes
    node = page.locator('.react-flow__node[data-id="PS2"]')
    box = node.bounding_box()
    assert box is not None
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 + 40, box["y"] + box["height"] / 2 + 60, steps=8)
    page.mouse.up()
    page.wait_for_function(
        "() => document.querySelector('.react-flow__edge[data-id=\"PS2:carrier\"] path.gs-wire').dataset.route === 'step'"
    )
    after = wires(page)
    moved = {w for w in after if w.startswith("PS2:")}
    assert moved and all(after[w]["route"] == "step" and "NaN" not in after[w]["d"] for w in moved)
    assert all(after[w]["route"] == "layout" for w in between if w not in moved)
    shot(page, f"readable-{preset}-dragged")


def test_captions_say_teeth_ratio_and_state_in_full_on_hover_and_focus(wide: Page) -> None:
    page = wide
    doc = ed.example("ten_speed_automatic")
    ed.load_preset(page, "ten_speed_automatic")
    tidy(page)
    for c in doc["components"]:
        spec = page.get_by_test_id(f"spec-{c['id']}")
        if c["type"] == "clutch":
            # a filled mark and "engaged", or a hollow one and "slipping"
            expect(spec).to_have_text("● engaged" if c["engaged"] else "○ slipping")
        elif c["type"] == "planetary_gear":
            planets = "/".join(str(p["value"]) for p in c["teeth_planets"])
            expect(spec).to_have_text(f"S{c['teeth_sun']['value']} R{c['teeth_ring']['value']} P{planets}")
        else:
            expect(spec).to_have_count(0)
    # a long label is cut in the caption and shown in full on hover ...
    label = "Clutch F (carrier 3 to carrier 1 / ring 4)"
    node = page.locator('.react-flow__node[data-id="clutch_F"]')
    tip = page.get_by_test_id("tip-clutch_F")
    expect(tip).to_be_hidden()
    node.hover()
    expect(tip).to_be_visible()
    expect(tip).to_have_text(f"Clutch clutch_F: {label}, ○ slipping")
    tip_box = tip.bounding_box()
    assert tip_box is not None and tip_box["height"] >= 11
    shot(page, "readable-caption-hover")
    # ... and on keyboard focus: Tab from the node before it (through its ports) onto brake_A
    page.mouse.move(5, 5)
    expect(tip).to_be_hidden()
    page.locator('.react-flow__node[data-id="PS4"]').focus()
    for _ in range(12):
        page.keyboard.press("Tab")
        if page.evaluate("() => document.activeElement?.dataset.id") == "brake_A":
            break
    assert page.evaluate("() => document.activeElement?.dataset.id") == "brake_A"
    expect(page.get_by_test_id("tip-brake_A")).to_be_visible()
    expect(page.get_by_test_id("tip-brake_A")).to_have_text("Clutch brake_A: Brake A (ring 1), ● engaged")
    # engaging clutch F in the inspector: its caption says so
    ed.select_node(page, "clutch_F")
    ed.inspector(page).get_by_role("radio", name="Engaged", exact=True).check()
    expect(page.get_by_test_id("spec-clutch_F")).to_have_text("● engaged")
    # a node clicked keeps the focus, not its tooltip, once the pointer has left it
    expect(page.get_by_test_id("tip-clutch_F")).to_be_hidden()


@pytest.mark.parametrize("preset", ["paper_fig3", "ths_ii_power_split"])
def test_a_spur_gear_shows_its_teeth_and_ratio(wide: Page, preset: str) -> None:
    page = wide
    doc = ed.example(preset)
    ed.load_preset(page, preset)
    gears = [c for c in doc["components"] if c["type"] == "spur_gear"]
    assert gears
    for g in gears:
        zp, zs = (ed.value_of(g["teeth_primary"]), ed.value_of(g["teeth_secondary"]))
        ratio = f"{round(zs / zp, 3):g}"
        # (the two spaces of the data line read as one)
        expect(page.get_by_test_id(f"spec-{g['id']}")).to_have_text(
            re.compile(rf"^{zp:g}:{zs:g}\s+i = {re.escape(ratio)}$")
        )
    tidy(page)
    assert assert_readable(page, doc)["zoom"] >= READABLE_ZOOM
    shot(page, f"readable-{preset}-after")


@pytest.mark.parametrize("preset", PRESETS)
def test_every_preset_reads_left_to_right_after_tidy_layout(wide: Page, preset: str) -> None:
    """Every preset (the directory: presets added later too), at its own layout and after Tidy
    layout: nothing overlaps, nothing under the minimap, captions at least 9.5 px; after Tidy layout
    the input shaft left of every output shaft and the wires between boxes along their routes."""
    page = wide
    doc = ed.example(preset)
    ed.load_preset(page, preset)
    ed.assert_all_in_view(page)
    assert measure(page)["covered"] == [], "under the minimap or the zoom buttons"
    tidy(page)
    nodes = assert_readable(page, doc)["nodes"]
    start, outputs = flow_ends(doc)
    assert outputs
    for out in outputs:
        assert cx(nodes, start) < cx(nodes, out), f"{start} left of {out}"
    kinds = {c["id"]: c["type"] for c in doc["components"]}
    drawn = wires(page)
    assert all(v["route"] == "layout" for w, v in drawn.items() if kinds[w.split(":")[0]] not in SATELLITES)
    shot(page, f"readable-preset-{preset}")


@pytest.mark.parametrize("preset", ["eight_speed_automatic", "ten_speed_automatic"])
def test_a_preset_opens_with_routed_wires(wide: Page, preset: str) -> None:
    """Opened from the Presets menu, the 8- and 10-speed draw their wires between boxes along the
    layout's routes without Tidy layout (the preset's positions are Tidy layout's), without an undo
    step or an unsaved mark; the same drawing opened with positions of its own keeps step paths."""
    page = wide
    doc = ed.example(preset)
    ed.load_preset(page, preset)
    drawn = wait_routed(page, doc)
    kinds = {c["id"]: c["type"] for c in doc["components"]}
    between = {w: v for w, v in drawn.items() if kinds[w.split(":")[0]] not in SATELLITES}
    assert between and all(v["route"] == "layout" for v in between.values()), between
    assert any(v["points"] > 2 for v in between.values())  # bends: orthogonal routes, not straight lines
    expect(page.get_by_test_id("unsaved")).to_have_count(0)
    assert ed.autosaved(page)["layout"] == doc["layout"]
    shot(page, f"readable-{preset}-opened")
    # opening was one undo step (the routes added none): Undo goes back to the empty drawing
    page.get_by_role("button", name="Undo", exact=True).click()
    expect(ed.nodes(page)).to_have_count(0)
    page.get_by_role("button", name="Redo", exact=True).click()
    expect(ed.nodes(page)).to_have_count(len(doc["components"]))

    # the same drawing with one shaft moved, opened as a file: step paths, and it stays as stored
    moved = json.loads(json.dumps(doc))
    shaft = doc["shift_table"]["input"]
    moved["layout"][shaft]["y"] += 40
    page.get_by_test_id("open-file").set_input_files(
        FilePayload(name="moved.json", mimeType="application/json", buffer=json.dumps(moved).encode())
    )
    expect(page.get_by_text("Opened moved.json.")).to_be_visible()
    page.wait_for_timeout(3_000)  # time for a background layout (0.1 to 0.5 s) to answer
    drawn = wires(page)
    assert {v["route"] for v in drawn.values()} == {"step"}, drawn
    assert ed.autosaved(page)["layout"] == moved["layout"]
