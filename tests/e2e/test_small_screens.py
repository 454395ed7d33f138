"""Issue 8, item 5: small screens. The panels (palette, details, results) collapse to a rail and
expand, the docked results and the details panel resize (mouse and keys), the results open in a
full-height view and back, and the canvas keeps a usable size.

"Readable" at 1280 x 720 after Compute, measured: the toolbar is one row (at most 60 px), the
canvas at least 300 px high and 700 px wide, the docked results at most 45 % of the window, every
node and every caption inside the canvas and not under the minimap or the zoom buttons, and
every node id rendered at least 9 px high (its computed font size times the canvas zoom), every
label at least 7.5 px.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from playwright.sync_api import Browser, Locator, Page, expect

from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS
from tests.live import Server

VIEW_KEY = "gearspace.editor.view"

MEASURE_JS = """() => {
    const box = (sel) => {
        const el = document.querySelector(sel);
        if (!el) return null;
        const r = el.getBoundingClientRect();
        return { x: r.x, y: r.y, w: r.width, h: r.height, bottom: r.bottom, right: r.right };
    };
    const t = document.querySelector('.react-flow__viewport').style.transform;
    const zoom = parseFloat((t.match(/scale\\(([^)]+)\\)/) || [0, '1'])[1]);
    const canvas = document.querySelector('[data-testid="canvas"]').getBoundingClientRect();
    const font = (sel) => [...document.querySelectorAll(sel)].map((e) => parseFloat(getComputedStyle(e).fontSize) * zoom);
    const outside = [...document.querySelectorAll('.gs-node__id, .gs-node__label')]
        .filter((e) => {
            const r = e.getBoundingClientRect();
            return r.height > 0 && (r.left < canvas.left - 1 || r.right > canvas.right + 1
                || r.top < canvas.top - 1 || r.bottom > canvas.bottom + 1);
        })
        .map((e) => e.closest('.react-flow__node').dataset.id);
    const overlays = [...document.querySelectorAll('.react-flow__minimap, .react-flow__controls')]
        .map((e) => e.getBoundingClientRect());
    const covered = [...document.querySelectorAll('.gs-node__id, .gs-node__label')]
        .filter((e) => {
            const r = e.getBoundingClientRect();
            return r.height > 0 && overlays.some((o) =>
                r.left < o.right && o.left < r.right && r.top < o.bottom && o.top < r.bottom);
        })
        .map((e) => e.closest('.react-flow__node').dataset.id);
    return {
        zoom,
        captionsCovered: covered,
        canvas: box('[data-testid="canvas"]'),
        toolbar: box('.gs-toolbar'),
        palette: box('.gs-palette'),
        side: box('.gs-side'),
        results: box('section[aria-label="Results"]'),
        idFont: Math.min(...font('.gs-node__id')),
        labelFont: Math.min(...font('.gs-node__label')),
        captionsOutside: outside,
        drawing: (() => {
            const rs = [...document.querySelectorAll('[data-testid="canvas"] .react-flow__node')]
                .map((n) => n.getBoundingClientRect());
            const left = Math.min(...rs.map((r) => r.left)), right = Math.max(...rs.map((r) => r.right));
            const top = Math.min(...rs.map((r) => r.top)), bottom = Math.max(...rs.map((r) => r.bottom));
            return { cx: (left + right) / 2, cy: (top + bottom) / 2, w: right - left, h: bottom - top };
        })(),
    };
}"""


def measure(page: Page) -> dict[str, Any]:
    ed.settle(page)
    return page.evaluate(MEASURE_JS)  # type: ignore[no-any-return]


@contextmanager
def editor_at(browser: Browser, server: Server, width: int, height: int) -> Iterator[Page]:
    context = browser.new_context(viewport={"width": width, "height": height})
    page = context.new_page()
    page.set_default_timeout(15_000)
    page.goto(server.base_url + "/")
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    try:
        yield page
    finally:
        context.close()


def shot(page: Page, name: str) -> None:
    ed.settle(page)
    page.screenshot(path=str(ARTIFACTS / f"{name}.png"))


def results(page: Page) -> Locator:
    return page.get_by_role("region", name="Results")


def splitter(page: Page) -> Locator:
    return page.get_by_role("separator", name="Resize results panel")


def side_splitter(page: Page) -> Locator:
    return page.get_by_role("separator", name="Resize the details panel")


def value_now(separator: Locator) -> int:
    return int(separator.get_attribute("aria-valuenow") or "nan")


def height_of(locator: Locator) -> float:
    box = locator.bounding_box()
    assert box is not None
    return box["height"]


def width_of(locator: Locator) -> float:
    box = locator.bounding_box()
    assert box is not None
    return box["width"]


def assert_centred(found: dict[str, Any]) -> None:
    """The drawing was fitted: centred across the canvas (captions below make it sit a little high)."""
    canvas, drawing = found["canvas"], found["drawing"]
    assert abs(drawing["cx"] - (canvas["x"] + canvas["w"] / 2)) <= 20, found


def assert_readable(found: dict[str, Any]) -> None:
    assert found["idFont"] >= 9, found
    assert found["labelFont"] >= 7.5, found
    assert found["captionsOutside"] == [], found
    assert found["captionsCovered"] == [], found  # by the minimap or the zoom buttons


def test_1280x720_after_compute_is_readable(browser: Browser, server: Server) -> None:
    with editor_at(browser, server, 1280, 720) as page:
        ed.load_preset(page, "paper_fig3")
        ed.assert_all_in_view(page)
        before = measure(page)
        shot(page, "small-1280x720-before-compute")
        assert before["toolbar"]["h"] <= 60, before  # one row
        assert_readable(before)

        ed.compute(page)
        expect(splitter(page)).to_be_visible()
        ed.assert_all_in_view(page)
        after = measure(page)
        shot(page, "small-1280x720-after-compute")
        assert after["toolbar"]["h"] <= 60, after
        assert after["canvas"]["h"] >= 300, after
        assert after["canvas"]["w"] >= 700, after
        assert after["results"]["h"] <= 0.45 * 720, after
        assert after["results"]["bottom"] <= 720.5, after
        assert_readable(after)
        # the results show their summary and the first matrix without scrolling the page
        expect(page.get_by_test_id("results-summary")).to_be_in_viewport()
        assert page.evaluate("document.scrollingElement.scrollHeight") <= 720
        # the narrower details panel (300 px) still fits a connector's inspector: nothing cut off
        ed.select_node(page, "gear")
        expect(ed.inspector(page).get_by_role("button", name="Disconnect port primary")).to_be_visible()
        assert page.evaluate(
            "(() => { const b = document.getElementById('gs-side-body'); return b.scrollWidth <= b.clientWidth; })()"
        )


def toggle(page: Page, name: str) -> Locator:
    return page.get_by_role("button", name=name, exact=True)


def test_each_panel_collapses_and_expands(browser: Browser, server: Server) -> None:
    with editor_at(browser, server, 1280, 720) as page:
        ed.load_preset(page, "paper_fig3")
        ed.compute(page)
        start = measure(page)

        # The palette: a rail with its expand button; the canvas gets the room; the drawing is fitted.
        hide = toggle(page, "Hide components")
        expect(hide).to_have_attribute("aria-expanded", "true")
        expect(hide).to_have_attribute("aria-controls", "gs-palette-body")
        hide.click()
        show = toggle(page, "Show components")
        expect(show).to_have_attribute("aria-expanded", "false")
        expect(show).to_be_focused()  # the same button: focus stays
        expect(page.get_by_test_id("palette-rigid_shaft")).to_be_hidden()
        ed.assert_all_in_view(page)
        collapsed = measure(page)
        assert collapsed["palette"]["w"] <= 40, collapsed
        assert collapsed["canvas"]["w"] >= start["canvas"]["w"] + 140, (start, collapsed)
        assert_centred(collapsed)  # fitted again into the wider canvas

        # The details panel.
        hide = toggle(page, "Hide details")
        expect(hide).to_have_attribute("aria-expanded", "true")
        expect(hide).to_have_attribute("aria-controls", "gs-side-body")
        hide.click()
        expect(toggle(page, "Show details")).to_have_attribute("aria-expanded", "false")
        expect(ed.inspector(page)).to_be_hidden()
        expect(side_splitter(page)).to_have_count(0)
        ed.assert_all_in_view(page)
        both = measure(page)
        assert both["side"]["w"] <= 40, both
        assert both["canvas"]["w"] >= 1280 - 2 * 40, both

        # The results: only their bar.
        hide = toggle(page, "Hide results")
        expect(hide).to_have_attribute("aria-expanded", "true")
        expect(hide).to_have_attribute("aria-controls", "gs-results-body")
        hide.click()
        expect(toggle(page, "Show results")).to_have_attribute("aria-expanded", "false")
        expect(page.get_by_test_id("results-summary")).to_have_count(0)
        expect(splitter(page)).to_have_count(0)
        ed.assert_all_in_view(page)
        all_collapsed = measure(page)
        shot(page, "small-1280x720-panels-collapsed")
        assert all_collapsed["results"]["h"] <= 60, all_collapsed
        assert all_collapsed["canvas"]["h"] >= 600, all_collapsed
        # (paper_fig3 at its Tidy layout positions, about 1,100 x 800 px with captions: 0.69 in 1208 x 629)
        assert all_collapsed["zoom"] >= 0.65 and all_collapsed["zoom"] > both["zoom"] + 0.2, (both, all_collapsed)
        assert_centred(all_collapsed)
        assert_readable(all_collapsed)

        # Remembered: a reload keeps the panels as they were.
        view = json.loads(page.evaluate(f"localStorage.getItem({json.dumps(VIEW_KEY)})"))
        assert view["palette"] is False and view["side"] is False and view["results"] == "collapsed", view
        page.reload()
        expect(toggle(page, "Show components")).to_be_visible()
        expect(toggle(page, "Show details")).to_be_visible()

        # Expanded again, each keeps working: add from the palette, inspect, read the results.
        toggle(page, "Show components").click()
        expect(toggle(page, "Hide components")).to_have_attribute("aria-expanded", "true")
        count = ed.nodes(page).count()
        page.get_by_test_id("palette-rigid_shaft").click()
        expect(ed.nodes(page)).to_have_count(count + 1)
        page.keyboard.press("Control+z")
        expect(ed.nodes(page)).to_have_count(count)
        toggle(page, "Show details").click()
        expect(ed.inspector(page)).to_be_visible()
        ed.select_node(page, "w1")
        # a result arriving keeps the results collapsed (their bar says it is there); a tab opens them
        page.get_by_role("button", name="Compute", exact=True).click()
        expect(page.get_by_test_id("results-brief")).to_have_text("4 generalized coordinates", timeout=30_000)
        expect(page.get_by_test_id("results-summary")).to_have_count(0)
        page.get_by_role("tab", name="Step I").click()
        expect(toggle(page, "Hide results")).to_have_attribute("aria-expanded", "true")
        expect(page.get_by_role("region", name="Matrix J_f", exact=True)).to_be_visible()
        ed.assert_all_in_view(page)


def test_results_and_details_resize_with_mouse_and_keys(browser: Browser, server: Server) -> None:
    with editor_at(browser, server, 1280, 720) as page:
        ed.load_preset(page, "paper_fig3")
        ed.compute(page)
        sep = splitter(page)
        expect(sep).to_have_attribute("aria-orientation", "horizontal")
        expect(sep).to_have_attribute("aria-controls", "gs-results-body")
        start = value_now(sep)
        assert start == 288, start  # 40 % of 720
        assert abs(height_of(results(page)) - start) <= 1
        room = 720 - measure(page)["toolbar"]["h"]
        assert int(sep.get_attribute("aria-valuemin") or "0") == 140
        assert abs(int(sep.get_attribute("aria-valuemax") or "0") - (room - 300)) <= 1

        # The mouse: 60 px up makes the results 60 px taller.
        box = sep.bounding_box()
        assert box is not None
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x, y - 30, steps=3)
        page.mouse.move(x, y - 60, steps=3)
        page.mouse.up()
        expect(sep).to_have_attribute("aria-valuenow", str(start + 60))
        assert abs(height_of(results(page)) - (start + 60)) <= 1
        # ... and not beyond the canvas' 300 px
        box = sep.bounding_box()
        assert box is not None
        page.mouse.move(x, box["y"] + box["height"] / 2)
        page.mouse.down()
        page.mouse.move(x, 10, steps=5)
        page.mouse.up()
        found = measure(page)
        assert found["canvas"]["h"] >= 299.5, found
        assert value_now(sep) == int(sep.get_attribute("aria-valuemax") or "0")

        # The keys: arrows by 24 px, Home and End to the ends.
        sep.focus()
        top = value_now(sep)
        page.keyboard.press("ArrowDown")
        expect(sep).to_have_attribute("aria-valuenow", str(top - 24))
        page.keyboard.press("ArrowUp")
        expect(sep).to_have_attribute("aria-valuenow", str(top))
        page.keyboard.press("Home")
        expect(sep).to_have_attribute("aria-valuenow", "140")
        assert abs(height_of(results(page)) - 140) <= 1
        page.keyboard.press("ArrowUp")
        expect(sep).to_have_attribute("aria-valuenow", "164")
        stored = json.loads(page.evaluate(f"localStorage.getItem({json.dumps(VIEW_KEY)})"))
        assert stored["resultsHeight"] == 164, stored
        shot(page, "small-1280x720-results-resized")

        # The details panel: its left edge, dragged left, widens it; arrows too.
        side = side_splitter(page)
        expect(side).to_have_attribute("aria-orientation", "vertical")
        width = value_now(side)
        assert width == 300, width  # about a fifth of 1280
        assert abs(width_of(page.locator(".gs-side")) - width) <= 1
        box = side.bounding_box()
        assert box is not None
        sx, sy = box["x"] + box["width"] / 2, box["y"] + 200
        page.mouse.move(sx, sy)
        page.mouse.down()
        page.mouse.move(sx - 80, sy, steps=4)
        page.mouse.up()
        expect(side).to_have_attribute("aria-valuenow", str(width + 80))
        assert abs(width_of(page.locator(".gs-side")) - (width + 80)) <= 1
        side.focus()
        page.keyboard.press("ArrowRight")
        expect(side).to_have_attribute("aria-valuenow", str(width + 56))
        page.keyboard.press("ArrowLeft")
        page.keyboard.press("ArrowLeft")
        expect(side).to_have_attribute("aria-valuenow", str(width + 104))
        # Inspector still works at its new width
        ed.select_node(page, "gear")
        found = measure(page)
        assert found["canvas"]["w"] >= 480, found


def test_the_palette_resizes_with_mouse_and_keys(browser: Browser, server: Server) -> None:
    with editor_at(browser, server, 1280, 720) as page:
        ed.load_preset(page, "paper_fig3")
        sep = page.get_by_role("separator", name="Resize the component palette")
        expect(sep).to_have_attribute("aria-orientation", "vertical")
        palette = page.get_by_role("navigation", name="Component palette")
        width = value_now(sep)
        assert width == 184, width
        assert abs(width_of(palette) - width) <= 1
        # dragged right, it widens; the items take three columns
        box = sep.bounding_box()
        assert box is not None
        x, y = box["x"] + box["width"] / 2, box["y"] + 200
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x + 80, y, steps=4)
        page.mouse.up()
        expect(sep).to_have_attribute("aria-valuenow", str(width + 80))
        assert abs(width_of(palette) - (width + 80)) <= 1
        tops = (
            palette.locator(".gs-palette__group")
            .first.locator(".gs-palette__item")
            .evaluate_all("els => els.map((e) => Math.round(e.getBoundingClientRect().top))")
        )
        assert len(tops) == 2 and tops[0] == tops[1], tops  # the two shafts side by side
        connectors = palette.get_by_role("group", name="Connectors").locator(".gs-palette__item")
        rows = connectors.evaluate_all("els => new Set(els.map((e) => Math.round(e.getBoundingClientRect().top))).size")
        assert rows == 2, rows  # four connectors in two rows of three (one row of two at 184 px)
        # the keys: ArrowLeft narrows, ArrowRight widens, Home to the narrowest
        sep.focus()
        page.keyboard.press("ArrowLeft")
        expect(sep).to_have_attribute("aria-valuenow", str(width + 56))
        page.keyboard.press("Home")
        expect(sep).to_have_attribute("aria-valuenow", "150")
        page.keyboard.press("ArrowRight")
        expect(sep).to_have_attribute("aria-valuenow", "174")
        stored = json.loads(page.evaluate(f"localStorage.getItem({json.dumps(VIEW_KEY)})"))
        assert stored["paletteWidth"] == 174, stored
        # dragging from the palette still works at the new width
        ed.drop(page, "rigid_shaft", 120, 60)
        found = measure(page)
        assert found["canvas"]["w"] >= 480, found
        shot(page, "small-1280x720-palette-resized")


def test_full_height_results_and_back(browser: Browser, server: Server) -> None:
    with editor_at(browser, server, 1280, 720) as page:
        ed.load_preset(page, "paper_fig3")
        ed.compute(page)
        page.get_by_role("button", name="Full height", exact=True).click()
        expect(results(page)).to_have_attribute("data-view", "full")
        expect(ed.nodes(page).first).to_be_hidden()
        expect(page.get_by_test_id("palette-rigid_shaft")).to_be_hidden()
        expect(ed.inspector(page)).to_be_hidden()
        expect(splitter(page)).to_have_count(0)
        found = measure(page)
        assert abs(found["results"]["y"] - found["toolbar"]["bottom"]) <= 1, found
        assert found["results"]["h"] >= 720 - found["toolbar"]["h"] - 1, found
        assert found["results"]["w"] >= 1279, found
        expect(page.get_by_role("region", name="Matrix A", exact=True)).to_be_visible()
        expect(page.get_by_role("region", name="Matrix B", exact=True)).to_be_in_viewport()
        shot(page, "small-1280x720-results-full")
        # the tabs and the display work in the full view
        page.get_by_role("radio", name="Numeric").check()
        expect(page.get_by_role("table", name="A numeric", exact=True)).to_be_visible()

        back = page.get_by_role("button", name="Back to the drawing", exact=True)
        back.click()
        expect(results(page)).to_have_attribute("data-view", "docked")
        expect(splitter(page)).to_be_visible()
        ed.assert_all_in_view(page)
        assert measure(page)["canvas"]["h"] >= 300

        # Escape leaves the full view too.
        page.get_by_role("button", name="Full height", exact=True).click()
        expect(results(page)).to_have_attribute("data-view", "full")
        page.get_by_role("tab", name="Coordinates").click()
        page.keyboard.press("Escape")
        expect(results(page)).to_have_attribute("data-view", "docked")
        expect(page.get_by_test_id("node-w1")).to_be_visible()
        ed.assert_all_in_view(page)
        # a reload shows the drawing with the results docked
        page.get_by_role("button", name="Full height", exact=True).click()
        page.reload()
        ed.compute(page)
        expect(results(page)).to_have_attribute("data-view", "docked")


def test_1920x1080_uses_the_space(browser: Browser, server: Server) -> None:
    with editor_at(browser, server, 1920, 1080) as page:
        ed.load_preset(page, "paper_fig3")
        ed.compute(page)
        ed.assert_all_in_view(page)
        found = measure(page)
        shot(page, "large-1920x1080-after-compute")
        assert found["toolbar"]["h"] <= 60, found
        assert found["side"]["w"] >= 390, found  # the details panel is wider than at 1280
        assert found["canvas"]["w"] >= 1300, found
        assert found["canvas"]["h"] >= 560, found
        assert 400 <= found["results"]["h"] <= 0.4 * 1080 + 1, found
        assert found["results"]["w"] >= 1919, found
        assert found["results"]["bottom"] <= 1080.5, found
        assert found["idFont"] >= 9.5, found  # the captions' least size on screen (styles/canvas.css)
        assert_readable(found)
        # the docked results fill their height: the matrices A and B side by side in it
        a = page.get_by_role("region", name="Matrix A", exact=True).bounding_box()
        b = page.get_by_role("region", name="Matrix B", exact=True).bounding_box()
        assert a is not None and b is not None
        assert abs(a["y"] - b["y"]) <= 1 and b["x"] > a["x"] + a["width"], (a, b)
