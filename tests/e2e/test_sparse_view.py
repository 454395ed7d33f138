"""Issue 9, the editor half of "sparse answers": a large matrix is shown as a sparsity picture with
zoom, the entry under the pointer and a list of its nonzeros, never as a table of every entry.
Both ways a large matrix reaches the editor are checked: sent sparse by the service (its default
for more than 10,000 entries) and sent dense (``?format=dense``, forced here by rewriting the
editor's request)."""

from __future__ import annotations

import json
import re
from typing import Any

import httpx
import pytest
from playwright.sync_api import FilePayload, Locator, Page, Route, expect

from tests.cases import chain
from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS
from tests.live import Server

# the largest table the results may hold (the numeric view of A would be 151 x 151 = 22,801 cells)
MAX_TABLE_CELLS = 4_000
LARGEST_TABLE_JS = """() => Math.max(0, ...[...document.querySelectorAll('table')].map(
    (t) => t.querySelectorAll('td, th').length))"""


def open_doc(page: Page, doc: dict[str, Any], name: str) -> None:
    payload: FilePayload = {"name": name, "mimeType": "application/json", "buffer": json.dumps(doc).encode()}
    page.get_by_test_id("open-file").set_input_files(files=[payload])
    expect(page.get_by_test_id("message")).to_contain_text(f"Opened {name}.", timeout=60_000)
    expect(ed.nodes(page)).to_have_count(len(doc["components"]))


def nonzeros(matrix: dict[str, Any]) -> dict[tuple[int, int], float | None]:
    """(i, j) -> value of the nonzero entries of a matrix's numbers, dense or sparse."""
    numeric = matrix["numeric"]
    if matrix["format"] == "sparse":
        return {(i, j): v for i, j, v in numeric["entries"] if v != 0}
    return {(i, j): v for i, row in enumerate(numeric) for j, v in enumerate(row) if v != 0}


def window(canvas: Locator) -> tuple[int, int, int, int]:
    """The zoom window (row0, col0, rows, cols) the picture shows."""
    row0, col0, rows, cols = (int(x) for x in (canvas.get_attribute("data-window") or "").split(","))
    return row0, col0, rows, cols


def point_at(canvas: Locator, i: int, j: int) -> tuple[float, float]:
    """The page coordinates of the middle of entry (i, j) on the picture."""
    row0, col0, rows, cols = window(canvas)
    box = canvas.bounding_box()
    assert box is not None
    return box["x"] + (j - col0 + 0.5) / cols * box["width"], box["y"] + (i - row0 + 0.5) / rows * box["height"]


def readout_value(text: str) -> float:
    m = re.search(r"= (\S+) \(row", text)
    assert m, text
    return ed.shown_number(m.group(1))


def check_large_numeric_view(page: Page, matrix: dict[str, Any], shot: str) -> None:
    """The numeric A as a sparsity picture: summary, keyboard zoom, hover readout, list filter."""
    found = nonzeros(matrix)
    rows, cols = matrix["rows"], matrix["cols"]
    card = page.get_by_role("region", name="Matrix A", exact=True)
    summary = card.get_by_test_id("sparse-summary-A")
    total = len(rows) * len(cols)
    expect(summary).to_contain_text(f"{total:,} entries, {len(found):,} nonzero (")
    assert summary.get_attribute("data-nonzeros") == str(len(found))
    assert card.get_by_role("table", name="A numeric").count() == 0
    assert page.evaluate(LARGEST_TABLE_JS) <= MAX_TABLE_CELLS

    canvas = card.get_by_role("application", name="Sparsity picture of A")
    expect(canvas).to_be_visible()
    expect(canvas).to_have_accessible_description(re.compile(f"{len(found):,} nonzero"))
    assert window(canvas) == (0, 0, len(rows), len(cols))
    card.screenshot(path=str(ARTIFACTS / f"{shot}-zoomed-out.png"))

    # zoomed out, a pixel holds several entries: the readout names the largest of them
    x, y = point_at(canvas, 0, 0)
    page.mouse.move(x, y)
    readout = card.get_by_test_id("sparse-readout-A")
    expect(readout).to_contain_text("A[")

    # zoom in with the keyboard: + three times (8x), then pan down and right
    canvas.focus()
    for _ in range(3):
        canvas.press("+")
    row0, col0, wr, wc = window(canvas)
    assert (wr, wc) == (round(len(rows) / 8), round(len(cols) / 8)), window(canvas)
    canvas.press("ArrowDown")
    canvas.press("ArrowRight")
    moved = window(canvas)
    assert moved[0] > row0 and moved[1] > col0 and moved[2:] == (wr, wc)
    zoom = max(len(rows) / wr, len(cols) / wc)
    expect(card.get_by_test_id("sparse-window-A")).to_contain_text(f"(zoom {zoom:.1f}×)")
    row0, col0, wr, wc = moved
    inside = sorted((i, j) for i, j in found if row0 <= i < row0 + wr and col0 <= j < col0 + wc)
    assert inside, "the zoomed window shows no nonzero"

    # hover a nonzero: its labels and value; then a zero next to nothing
    for i, j in (inside[0], inside[-1]):
        page.mouse.move(*point_at(canvas, i, j))
        expect(readout).to_contain_text(f"A[{rows[i]}, {cols[j]}] = ")
        expect(readout).to_contain_text(f"(row {i + 1}, column {j + 1})")
        value = found[(i, j)]
        assert value is not None
        assert readout_value(readout.inner_text()) == pytest.approx(value, rel=1e-5)
    zero = next(((i, j) for i in range(row0, row0 + wr) for j in range(col0, col0 + wc) if (i, j) not in found), None)
    assert zero is not None
    page.mouse.move(*point_at(canvas, *zero))
    expect(readout).to_contain_text(f"A[{rows[zero[0]]}, {cols[zero[1]]}] = 0 (row")
    page.mouse.move(*point_at(canvas, *inside[0]))
    card.screenshot(path=str(ARTIFACTS / f"{shot}-zoomed-in.png"))

    # 0 resets the zoom
    canvas.press("0")
    assert window(canvas) == (0, 0, len(rows), len(cols))
    # the wheel zooms about the pointer; zoomed out all the way, it scrolls the page instead
    page.mouse.move(*point_at(canvas, 0, 0))
    page.mouse.wheel(0, -100)
    expect(canvas).not_to_have_attribute("data-window", f"0,0,{len(rows)},{len(cols)}")
    r0, c0, nr, _ = window(canvas)
    assert (r0, c0) == (0, 0) and nr < len(rows)
    card.get_by_role("button", name="Reset zoom").click()
    assert window(canvas) == (0, 0, len(rows), len(cols))

    # the list of nonzeros: pages of 100, filtered by row label
    table = card.get_by_role("table", name="A nonzeros")
    expect(table.locator("tbody tr")).to_have_count(min(100, len(found)))
    expect(card.get_by_test_id("sparse-range-A")).to_have_text(f"1–{min(100, len(found))} of {len(found):,}")
    label = rows[len(rows) // 2]
    wanted = sorted((i, j) for i, j in found if label.lower() in rows[i].lower())
    assert 0 < len(wanted) <= 100
    card.get_by_role("searchbox", name="Filter the nonzeros of A by row label").fill(label)
    expect(table.locator("tbody tr")).to_have_count(len(wanted))
    expect(card.get_by_test_id("sparse-range-A")).to_have_text(f"1–{len(wanted)} of {len(wanted)}")
    shown = table.locator("tbody tr").evaluate_all(
        "trs => trs.map(r => [Number(r.dataset.row), Number(r.dataset.col), r.cells[2].textContent])"
    )
    assert [(i, j) for i, j, _ in shown] == wanted
    for i, j, text in shown:
        assert ed.shown_number(text) == pytest.approx(found[(i, j)], rel=1e-5)
    card.locator(".gs-sparse__list").screenshot(path=str(ARTIFACTS / f"{shot}-nonzero-list.png"))
    # a line of the list shows its entry in the picture (zoomed to it, kept in the readout)
    i, j = wanted[-1]
    table.locator("tbody tr").last.get_by_role("button", name=rows[i]).click()
    r0, c0, nr, nc = window(canvas)
    assert r0 <= i < r0 + nr and c0 <= j < c0 + nc and nr <= 24
    page.mouse.move(0, 0)
    expect(readout).to_contain_text(f"A[{rows[i]}, {cols[j]}] = ")
    assert readout_value(readout.inner_text()) == pytest.approx(found[(i, j)], rel=1e-5)
    card.get_by_role("searchbox", name="Filter the nonzeros of A by row label").fill("")
    expect(table.locator("tbody tr")).to_have_count(min(100, len(found)))

    # copies: the sparse form
    card.get_by_role("button", name="Copy NumPy").click()
    expect(card.get_by_role("status").first).to_have_text("Copied NumPy")
    numpy = page.evaluate("navigator.clipboard.readText()")
    assert numpy.startswith("scipy.sparse.coo_array((np.array([")
    assert numpy.endswith(f"shape=({len(rows)}, {len(cols)}))")
    card.get_by_role("button", name="Copy JSON").click()
    expect(card.get_by_role("status").first).to_have_text("Copied JSON")
    copied = json.loads(page.evaluate("navigator.clipboard.readText()"))
    assert copied["format"] == "sparse" and copied["rows"] == rows
    assert {(i, j): v for i, j, v in copied["numeric"]["entries"]} == found


def compute_numeric(page: Page, doc: dict[str, Any]) -> None:
    open_doc(page, doc, "chain150.json")
    ed.compute(page)
    page.get_by_role("radio", name="Numeric").check()
    # the results over the whole editor, so that the screenshots show the whole card
    page.get_by_role("button", name="Full height").click()
    expect(page.get_by_role("region", name="Results")).to_have_attribute("data-view", "full")


def test_sparse_answer_is_a_sparsity_picture(page: Page, server: Server) -> None:
    doc = chain(150, symbolic=False)
    answer = httpx.post(f"{server.base_url}/api/v1/model", json=doc, timeout=60).json()
    a = answer["matrices"]["A"]
    assert a["format"] == "sparse"  # 151 x 151 > 10,000 entries: the service's default
    assert answer["matrices"]["B"]["format"] == "dense"
    compute_numeric(page, doc)
    card = page.get_by_role("region", name="Matrix A", exact=True)
    expect(card.get_by_test_id("sparse-summary-A")).to_contain_text("sent sparse by the service")
    # a small matrix stays a table
    expect(page.get_by_role("table", name="B numeric", exact=True)).to_be_visible()
    check_large_numeric_view(page, a, "sparse-view")

    # the symbolic side: the nonzero entries as a list, each typeset as it comes into view
    page.get_by_role("radio", name="Symbolic").check()
    entries = card.get_by_role("table", name="A symbolic entries")
    expect(entries.locator("tbody tr")).to_have_count(100)
    expect(card.get_by_test_id("sparse-summary-A")).to_contain_text(f"{len(nonzeros(a)):,} nonzero")
    first = entries.locator("tbody tr").first
    first.scroll_into_view_if_needed()
    expect(first.locator(".katex")).not_to_have_count(0)
    assert page.evaluate(LARGEST_TABLE_JS) <= MAX_TABLE_CELLS
    card.screenshot(path=str(ARTIFACTS / "sparse-view-symbolic.png"))


def test_dense_large_matrix_has_the_same_view(page: Page, server: Server) -> None:
    doc = chain(150, symbolic=False)
    answer = httpx.post(f"{server.base_url}/api/v1/model?format=dense&symbolic=false", json=doc, timeout=60).json()
    a = answer["matrices"]["A"]
    assert a["format"] == "dense"

    def dense(route: Route) -> None:
        url = route.request.url
        route.continue_(url=url + ("&" if "?" in url else "?") + "format=dense")

    page.route(re.compile(r".*/api/v1/model(\?.*)?$"), dense)
    page.get_by_role("checkbox", name="Include symbolic matrices").uncheck()
    compute_numeric(page, doc)
    card = page.get_by_role("region", name="Matrix A", exact=True)
    expect(card.get_by_test_id("sparse-summary-A")).to_contain_text("too large for a table")
    check_large_numeric_view(page, a, "dense-large-view")
