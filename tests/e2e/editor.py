"""What the end-to-end scenarios do with the editor: drop, wire, fill in, save, read results.

Everything goes through the page as a user would (mouse, keyboard, file input, download); the
only peeks behind the UI are the autosaved document in ``localStorage`` and the clipboard.
"""

from __future__ import annotations

import contextlib
import json
import math
import re
from pathlib import Path
from typing import Any

from playwright.sync_api import Locator, Page, expect
from playwright.sync_api import TimeoutError as PlaywrightTimeoutError

AUTOSAVE_KEY = "gearspace.editor.document"
EXAMPLES = Path(__file__).resolve().parents[2] / "shared-schema" / "examples"
# Screenshots of the scenarios (every scenario leaves one of its end state, see conftest.py).
ARTIFACTS = Path(__file__).resolve().parents[2] / "test-artifacts" / "e2e"


def example(name: str) -> dict[str, Any]:
    document: dict[str, Any] = json.loads((EXAMPLES / f"{name}.json").read_text(encoding="utf-8"))
    return document


# -- the canvas -----------------------------------------------------------------------------------


def nodes(page: Page) -> Locator:
    return page.get_by_test_id("canvas").locator(".react-flow__node")


def node_ids(page: Page) -> list[str]:
    return sorted(nodes(page).evaluate_all("els => els.map(e => e.getAttribute('data-id'))"))


def edge_ids(page: Page) -> list[str]:
    return sorted(page.locator(".react-flow__edge").evaluate_all("els => els.map(e => e.getAttribute('data-id'))"))


def drop(page: Page, component_type: str, x: float, y: float) -> None:
    """HTML5 drag of a palette item onto the canvas at (x, y) from the canvas' top left corner."""
    before = nodes(page).count()
    page.get_by_test_id(f"palette-{component_type}").drag_to(
        page.get_by_test_id("canvas"), target_position={"x": x, "y": y}
    )
    expect(nodes(page)).to_have_count(before + 1)


OUTSIDE_JS = """() => {
    const canvas = document.querySelector('[data-testid="canvas"]').getBoundingClientRect();
    return [...document.querySelectorAll('[data-testid="canvas"] .react-flow__node')]
        .filter((n) => {
            const b = n.getBoundingClientRect();
            return b.left < canvas.left || b.top < canvas.top || b.right > canvas.right || b.bottom > canvas.bottom;
        })
        .map((n) => n.dataset.id);
}"""


def assert_all_in_view(page: Page) -> None:
    """Every node lies inside the visible canvas (the drawing was fitted into the view)."""
    with contextlib.suppress(PlaywrightTimeoutError):
        page.wait_for_function(f"({OUTSIDE_JS})().length === 0", timeout=5_000, polling=100)
    settle(page)
    assert page.evaluate(OUTSIDE_JS) == [], "these nodes are outside the visible canvas"


def centre(locator: Locator) -> tuple[float, float]:
    box = locator.bounding_box()
    assert box is not None, f"{locator} is not visible"
    return box["x"] + box["width"] / 2, box["y"] + box["height"] / 2


SETTLE_JS = """() => new Promise((resolve) => {
    const viewport = document.querySelector('.react-flow__viewport');
    let last = null, since = performance.now();
    const started = since;
    const tick = () => {
        const now = performance.now();
        const t = viewport ? viewport.style.transform : '';
        if (t !== last) { last = t; since = now; }
        if (now - since > 150 || now - started > 3000) resolve(t); else requestAnimationFrame(tick);
    };
    tick();
})"""


def settle(page: Page) -> None:
    """Wait until the canvas view stands still (fit and centre animations take up to 250 ms)."""
    page.evaluate(SETTLE_JS)


def drag_wire(page: Page, source: str, target: str) -> None:
    """A connection drag with the mouse from one handle (test id) to another, as xyflow expects."""
    settle(page)
    x0, y0 = centre(page.get_by_test_id(source))
    x1, y1 = centre(page.get_by_test_id(target))
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(x1, y1, steps=10)
    page.mouse.up()


def connect(page: Page, node: str, port: str, shaft: str) -> None:
    """Wire ``node``'s ``port`` to ``shaft`` and check that the wire is drawn."""
    drag_wire(page, f"handle-{node}-{port}", f"handle-{shaft}-target")
    wire = page.locator(f'.react-flow__edge[data-id="{node}:{port}"]')
    expect(wire).to_have_count(1)
    expect(wire).to_have_attribute("aria-label", re.compile(rf" to {re.escape(shaft)}$"))


def select_node(page: Page, node_id: str) -> None:
    page.get_by_test_id(f"node-{node_id}").click()
    expect(inspector(page).get_by_role("textbox", name="Id", exact=True)).to_have_value(node_id)


# -- the inspector --------------------------------------------------------------------------------


def inspector(page: Page) -> Locator:
    return page.get_by_role("region", name="Inspector")


def rename(page: Page, new_id: str, label: str | None = None) -> None:
    """Give the selected component a new id (Enter commits) and, optionally, a label."""
    box = inspector(page).get_by_role("textbox", name="Id", exact=True)
    box.fill(new_id)
    box.press("Enter")
    expect(box).to_have_value(new_id)
    expect(page.get_by_test_id(f"node-{new_id}")).to_be_visible()
    if label is not None:
        inspector(page).get_by_role("textbox", name="Label", exact=True).fill(label)


def set_value(page: Page, param: str, value: float | int) -> None:
    """A fixed number for a parameter of the selected component."""
    inspector(page).get_by_role("textbox", name=f"{param} value", exact=True).fill(str(value))


def set_symbol(page: Page, param: str, symbol: str, value: float | int) -> None:
    """A named symbol with a value for a parameter of the selected component."""
    panel = inspector(page)
    switch = panel.get_by_role("switch", name=f"{param} is symbolic", exact=True)
    if not switch.is_checked():
        switch.check()
    panel.get_by_role("textbox", name=f"{param} symbol", exact=True).fill(symbol)
    panel.get_by_role("textbox", name=f"{param} value", exact=True).fill(str(value))


# -- the document ---------------------------------------------------------------------------------


def autosaved(page: Page) -> dict[str, Any]:
    text = page.evaluate(f"localStorage.getItem({json.dumps(AUTOSAVE_KEY)})")
    assert text, "nothing autosaved"
    document: dict[str, Any] = json.loads(text)
    return document


def component(doc: dict[str, Any], cid: str) -> dict[str, Any]:
    found: list[dict[str, Any]] = [c for c in doc["components"] if c["id"] == cid]
    assert len(found) == 1, f"{cid} in {[c['id'] for c in doc['components']]}"
    return found[0]


def save(page: Page, to: Path) -> dict[str, Any]:
    """Press Save, keep the download at ``to`` and return the document it holds."""
    with page.expect_download() as info:
        page.get_by_role("button", name="Save", exact=True).click()
    download = info.value
    assert download.suggested_filename.endswith(".json"), download.suggested_filename
    download.save_as(to)
    document: dict[str, Any] = json.loads(to.read_text(encoding="utf-8"))
    return document


def load_preset(page: Page, preset: str) -> None:
    combo = page.get_by_role("combobox", name="Load preset")
    expect(combo.locator(f'option[value="{preset}"]')).to_have_count(1)
    combo.select_option(preset)
    expect(nodes(page)).not_to_have_count(0)


def wait_checked(page: Page) -> str:
    """Wait until validation of the current drawing has answered; return the status text."""
    status = page.get_by_test_id("validation-status")
    expect(status).not_to_have_text(re.compile(r"Checking|^$"))
    return status.inner_text()


# -- results --------------------------------------------------------------------------------------


def compute(page: Page) -> None:
    page.get_by_role("button", name="Compute", exact=True).click()
    expect(page.get_by_test_id("results-summary")).to_be_visible(timeout=30_000)
    expect(page.get_by_test_id("computing")).to_have_count(0)


def numeric_table(page: Page, name: str) -> tuple[list[str], list[str], list[list[str]]]:
    """Column labels, row labels and the cell texts of a matrix' numeric table, as shown."""
    table = page.get_by_role("region", name=f"Matrix {name}", exact=True).get_by_role(
        "table", name=f"{name} numeric", exact=True
    )
    expect(table).to_be_visible()
    shown = table.evaluate(
        """t => ({
            cols: [...t.tHead.rows[0].cells].slice(1).map(c => c.textContent.trim()),
            rows: [...t.tBodies[0].rows].map(r => r.cells[0].textContent.trim()),
            cells: [...t.tBodies[0].rows].map(r => [...r.cells].slice(1).map(c => c.textContent.trim())),
        })"""
    )
    return shown["cols"], shown["rows"], shown["cells"]


def shown_number(text: str) -> float:
    """A number as the numeric table prints it (6 significant digits, 1.2e-5 for small ones)."""
    return float(text.replace("−", "-"))


# -- the paper example, as the scenarios check it -------------------------------------------------


def value_of(parameter: Any) -> float:
    value: float = parameter["value"] if isinstance(parameter, dict) else parameter
    return value


def assert_same_topology(saved: dict[str, Any], paper: dict[str, Any]) -> None:
    """Same components, types, wires and parameter values (symbols aside) as the paper example."""
    assert sorted(c["id"] for c in saved["components"]) == sorted(c["id"] for c in paper["components"])
    for expected in paper["components"]:
        got = component(saved, expected["id"])
        assert got["type"] == expected["type"], expected["id"]
        assert got.get("ports") == expected.get("ports"), expected["id"]
        assert got.get("label") == expected.get("label"), expected["id"]
        for key in ("inertia", "damping", "stiffness", "teeth_primary", "teeth_secondary", "teeth_sun", "teeth_ring"):
            if key in expected:
                assert value_of(got[key]) == value_of(expected[key]), (expected["id"], key)
        if "teeth_planets" in expected:
            assert [value_of(p) for p in got["teeth_planets"]] == expected["teeth_planets"]
    assert component(saved, "w1")["inertia"] == {"symbol": "J_1", "value": 0.2}
    assert component(saved, "gear")["teeth_primary"] == {"symbol": "z_ip", "value": 13}
    assert saved["state_priority"] == ["w1", "w4", "w5"]


def assert_table_shows(page: Page, name: str, expected: dict[str, Any]) -> None:
    cols, rows, cells = numeric_table(page, name)
    assert cols == expected["cols"], name
    assert rows == expected["rows"], name
    assert len(cells) == len(expected["numeric"])
    for r, (shown_row, want_row) in enumerate(zip(cells, expected["numeric"])):
        assert len(shown_row) == len(want_row)
        for c, (text, want) in enumerate(zip(shown_row, want_row)):
            got = shown_number(text)
            assert math.isclose(got, want, rel_tol=2e-5, abs_tol=1e-12), (
                f"{name}[{rows[r]}, {cols[c]}]: {text} != {want}"
            )
