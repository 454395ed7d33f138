"""Issue 7: large symbolic results never freeze the editor; definitions; the expanded download.

The 8-speed automatic with every shift element slipping has symbolic A and B of megabytes of
LaTeX (expanded) or a compact form with named determinants (Delta_1, ...). While the answer is
awaited and typeset, the page must keep answering: every ``page.evaluate`` round trip within
250 ms, and no long task over 200 ms (a PerformanceObserver installed before the page loads).
"""

from __future__ import annotations

import json
import re
import time
from pathlib import Path
from typing import Any

import httpx
import pytest
from playwright.sync_api import FilePayload, Page, Response, Route, expect

from tests.cases import eight_speed_all_slipping
from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS
from tests.live import Server

ANSWER_LIMIT = 90.0  # s: ~20 s for this case before issue 7, ~1 s since
RENDER_LIMIT = 30.0  # s: typesetting what is visible, once the answer is there
ROUND_TRIP_LIMIT = 0.250  # s: every probe of the page
LONG_TASK_LIMIT = 200.0  # ms

LONG_TASKS_JS = """
window.__longTasks = [];
try {
    new PerformanceObserver((list) => {
        for (const e of list.getEntries()) window.__longTasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
} catch (e) {
    window.__longTasks = null;
}
"""

# One probe: is the page alive, and where is the rendering?
STATE_JS = """() => {
    const summary = document.querySelector('[data-testid="results-summary"]');
    const typesetting = document.querySelector('[data-testid="typesetting"]');
    return {
        summary: summary !== null,
        computing: document.querySelector('[data-testid="computing"]') !== null,
        error: document.querySelector('[data-testid="compute-error"]')?.textContent ?? null,
        pending: typesetting ? Number(typesetting.dataset.pending) : -1,
        matrixA: document.querySelector('[aria-label="Matrix A"]') !== null,
    };
}"""


def open_document(page: Page, doc: dict[str, Any], name: str) -> None:
    """Open a topology file with the Open button's file input, as a user would."""
    payload: FilePayload = {"name": name, "mimeType": "application/json", "buffer": json.dumps(doc).encode()}
    page.get_by_test_id("open-file").set_input_files(files=[payload])
    expect(page.get_by_test_id("message")).to_contain_text(f"Opened {name}.")
    expect(ed.nodes(page)).to_have_count(len(doc["components"]))


def wait_typeset(page: Page) -> None:
    """Until nothing waits for KaTeX for half a second."""
    page.wait_for_function(
        """() => new Promise((resolve) => {
            let quiet = 0;
            const tick = () => {
                const n = Number(document.querySelector('[data-testid="typesetting"]')?.dataset.pending ?? -1);
                quiet = n === 0 ? quiet + 1 : 0;
                if (quiet >= 5) resolve(true); else setTimeout(tick, 100);
            };
            tick();
        })""",
        timeout=RENDER_LIMIT * 1000,
    )


def results_shot(page: Page, name: str) -> None:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.get_by_role("region", name="Results").screenshot(path=str(ARTIFACTS / f"{name}.png"))


@pytest.mark.parametrize("form", ["compact", "expanded"])
def test_eight_speed_all_slipping_keeps_the_page_responsive(page: Page, server: Server, form: str) -> None:
    """compact: the service's default answer (~0.3 MB, A and B over Delta_1); expanded: Compute
    asks for the expanded form (what the service answered before issue 7: ~6 MB, megabytes of
    LaTeX in A and B)."""
    if form == "expanded":
        page.route(
            "**/api/v1/model",
            lambda route: route.continue_(url=route.request.url + "?symbolic_form=expanded"),
        )
    page.add_init_script(LONG_TASKS_JS)
    page.reload()
    doc = eight_speed_all_slipping()
    assert all(not c["engaged"] for c in doc["components"] if c["type"] == "clutch")
    open_document(page, doc, "eight_speed_all_slipping.json")
    ed.wait_checked(page)
    expect(page.get_by_role("checkbox", name="Include symbolic matrices")).to_be_checked()
    assert page.evaluate("Array.isArray(window.__longTasks)"), "no longtask observer"

    answers: list[Response] = []
    page.on("response", lambda r: answers.append(r) if "/api/v1/model" in r.url else None)
    mark = page.evaluate("performance.now()")
    page.get_by_role("button", name="Compute", exact=True).click()
    clicked = time.monotonic()

    # Probe every 100 ms until the answer is there and everything requested is typeset.
    round_trips: list[float] = []
    answered_at: float | None = None
    quiet = 0
    state: dict[str, Any] = {}
    while True:
        t0 = time.monotonic()
        state = page.evaluate(STATE_JS)
        round_trips.append(time.monotonic() - t0)
        assert state["error"] is None, state["error"]
        now = time.monotonic()
        if answered_at is None:
            if state["summary"] and not state["computing"]:
                answered_at = now
            assert now - clicked < ANSWER_LIMIT, "no answer from the service"
        else:
            quiet = quiet + 1 if state["pending"] == 0 else 0
            if quiet >= 5:  # half a second with nothing left to typeset
                break
            assert now - answered_at < RENDER_LIMIT, f"still typesetting: {state}"
        page.wait_for_timeout(100)
    rendered_at = time.monotonic()

    slowest = max(round_trips)
    assert slowest < ROUND_TRIP_LIMIT, f"the page did not answer for {slowest * 1000:.0f} ms"
    long_tasks = page.evaluate(f"window.__longTasks.filter((t) => t.start >= {mark})")
    too_long = [t for t in long_tasks if t["duration"] > LONG_TASK_LIMIT]
    assert not too_long, f"long tasks over {LONG_TASK_LIMIT} ms: {too_long}"

    # What the service answered, and what the page shows of it.
    assert answers and answers[0].ok, answers
    answer = answers[0].json()
    matrices = answer["matrices"]
    for name in ("A", "B"):
        region = page.get_by_role("region", name=f"Matrix {name}", exact=True)
        expect(region).to_be_visible()
        size = len(matrices[name]["latex"])
        if size > 100_000:  # too large to show usefully: it says so and offers the files
            notice = region.get_by_test_id(f"large-{name}")
            expect(notice).to_contain_text(f"{name} is too large to show usefully")
            for kind in ("LaTeX", "JSON", "NumPy"):
                expect(notice.get_by_role("button", name=f"Download {kind}")).to_be_enabled()
        for kind in ("LaTeX", "JSON", "NumPy"):
            expect(region.get_by_role("button", name=f"Copy {kind}")).to_be_enabled()
        # the entries, typeset or collapsed behind their size
        if size > 3000:
            expect(region.get_by_role("table", name=f"{name} symbolic")).to_be_visible()
            rows, cols = len(matrices[name]["rows"]), len(matrices[name]["cols"])
            expect(region.locator("td")).to_have_count(rows * cols)
        expect(region.locator(".katex-error")).to_have_count(0)
    definitions = answer.get("definitions") or []
    if definitions:
        listed = page.get_by_role("region", name="Definitions")
        expect(listed).to_be_visible()
        shown = listed.locator("[data-definition]").evaluate_all("els => els.map((e) => e.dataset.definition)")
        assert shown == [d["name"] for d in definitions]
        first = definitions[0]
        expect(listed.locator(f'[data-definition="{first["name"]}"]')).to_contain_text(", ".join(first["coordinates"]))
    print(
        f"answer after {answered_at - clicked:.1f} s, {len(answers[0].body()) / 1e6:.2f} MB,"
        f" form {answer.get('symbolic_form')}, {len(definitions)} definitions;"
        f" rendered {rendered_at - answered_at:.1f} s later; slowest probe {slowest * 1000:.0f} ms;"
        f" longest task after Compute {max((t['duration'] for t in long_tasks), default=0):.0f} ms"
    )
    results_shot(page, f"results-eight-speed-all-slipping-{form}")

    # Collapsed entries open (typeset line by line, or their text when too long) without a freeze:
    # one entry of A, then every entry of B.
    matrix_a = page.get_by_role("region", name="Matrix A", exact=True)
    toggle = matrix_a.get_by_role("button", name=re.compile(r"^Expand A\["))
    expect(toggle).not_to_have_count(0)
    label = toggle.first.get_attribute("aria-label") or ""
    start = page.evaluate("performance.now()")
    toggle.first.click()
    expect(matrix_a.get_by_role("button", name=label.replace("Expand", "Collapse", 1))).to_have_attribute(
        "aria-expanded", "true"
    )
    # Lines are typeset as they come into view, as the user scrolls to them (the parameter list above
    # the matrices can push the opened entry below the fold).
    matrix_a.locator(".gs-entry--open").first.scroll_into_view_if_needed()
    expect(matrix_a.locator(".gs-entry--open .katex, .gs-entry--open pre").first).to_be_visible()
    wait_typeset(page)  # (then nothing moves under the next click)
    results_shot(page, f"results-eight-speed-all-slipping-{form}-entry-open")
    matrix_b = page.get_by_role("region", name="Matrix B", exact=True)
    matrix_b.get_by_role("button", name="Expand all").click()
    expect(matrix_b.get_by_role("button", name="Collapse all")).to_be_visible()
    matrix_b.scroll_into_view_if_needed()
    wait_typeset(page)
    later = page.evaluate(f"window.__longTasks.filter((t) => t.start >= {start} && t.duration > {LONG_TASK_LIMIT})")
    assert later == [], later
    expect(matrix_b.locator(".katex-error")).to_have_count(0)
    matrix_b.screenshot(path=str(ARTIFACTS / f"results-eight-speed-all-slipping-{form}-B-expanded.png"))


def test_small_results_and_the_expanded_download(page: Page, server: Server, tmp_path: Path) -> None:
    ed.load_preset(page, "paper_fig3")
    ed.compute(page)
    matrix_a = page.get_by_role("region", name="Matrix A", exact=True)
    expect(matrix_a.locator(".katex-display .katex-html")).to_have_count(1)  # one formula, as always
    expect(page.get_by_test_id("typesetting")).to_have_attribute("data-pending", "0")
    results_shot(page, "results-paper-example")

    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url) if "/api/v1/model" in r.url else None)
    with page.expect_download() as info:
        page.get_by_role("button", name="Download expanded form (JSON)").click()
    download = info.value
    assert download.suggested_filename == "paper_fig_3_conventional_drivetrain_with_differential-expanded.json"
    download.save_as(tmp_path / download.suggested_filename)
    saved = json.loads((tmp_path / download.suggested_filename).read_text(encoding="utf-8"))
    assert [u.split("/api/v1", 1)[1] for u in requests] == ["/model?symbolic_form=expanded"]
    # the file is the service's answer to that request, as it came
    preset = httpx.get(f"{server.base_url}/api/v1/presets/paper_fig3").json()
    expected = httpx.post(f"{server.base_url}/api/v1/model?symbolic_form=expanded", json=preset, timeout=60).json()
    assert saved == expected
    assert saved["coordinates"] == ["w1", "w4", "w5", "fs"]
    assert saved["symbolic_form"] == "expanded"
    assert saved["definitions"] == []
    expect(page.get_by_test_id("expanded-download")).to_contain_text(f"Saved {download.suggested_filename}")

    # A refusal of the service is explained, and the results stay.
    page.route(
        "**/api/v1/model?symbolic_form=expanded",
        lambda route: route.fulfill(
            status=422,
            content_type="application/json",
            body=json.dumps({"code": "response_too_large", "message": "The answer would be 80 MB, above 50 MB."}),
        ),
    )
    page.get_by_role("button", name="Download expanded form (JSON)").click()
    error = page.get_by_test_id("expanded-error")
    expect(error).to_contain_text("The expanded form could not be downloaded: the answer is too large to send.")
    expect(error).to_contain_text("The answer would be 80 MB, above 50 MB.")
    expect(matrix_a).to_be_visible()


def test_new_service_errors_are_explained(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    answers = iter(
        [
            (
                503,
                "worker_failed",
                "A computation worker stopped unexpectedly.",
                "The computation failed in the service",
            ),
            (422, "computation_too_large", "The symbolic model is too large.", "too large to compute"),
        ]
    )
    current: dict[str, Any] = {}

    def refuse(route: Route) -> None:
        status, code, message, _ = current["answer"]
        route.fulfill(
            status=status, content_type="application/json", body=json.dumps({"code": code, "message": message})
        )

    page.route("**/api/v1/model", refuse)
    for answer in answers:
        current["answer"] = answer
        _, code, message, title = answer
        page.get_by_role("button", name="Compute", exact=True).click()
        error = page.get_by_test_id("compute-error")
        expect(error).to_contain_text(title)
        expect(error).to_contain_text(message)
        numbers_only = error.get_by_role("button", name="Compute numeric matrices only")
        expect(numbers_only).to_have_count(1 if code == "computation_too_large" else 0)
