"""Issue 8, items 2 and 4: a value the inspector does not accept is a problem like any other
(listed, outlined, Compute refuses, nothing reverts silently), a result or error that no longer
matches the drawing is marked stale, and the symbolic view says what is a symbol (with "Make all
parameters symbolic" and the "fixed numbers as decimals" display option)."""

from __future__ import annotations

import json
import re

import httpx
from playwright.sync_api import FilePayload, Locator, Page, expect

from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS
from tests.live import Server


def shot(page: Page, name: str) -> None:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / f"test_inputs-{name}.png"), full_page=True)


def problem_list(page: Page) -> Locator:
    return page.get_by_role("list", name="Problem list")


def refused_compute(page: Page) -> None:
    """Compute explains that it refuses, and nothing is computed."""
    message = page.get_by_test_id("message")
    if message.count():
        message.get_by_role("button", name="Dismiss").click()
    expect(message).to_have_count(0)
    page.get_by_role("button", name="Compute", exact=True).click()
    expect(page.get_by_test_id("message")).to_contain_text("Not computed:")
    expect(page.get_by_test_id("computing")).to_have_count(0)


def test_bad_values_are_problems_until_fixed_or_reset(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    assert ed.wait_checked(page) == "No problems found: ready to compute."
    ed.compute(page)
    ed.select_node(page, "w1")
    panel = ed.inspector(page)
    box = panel.get_by_role("textbox", name="Inertia value", exact=True)
    expect(box).to_have_value("0.2")

    # abc: a hint under the field, a problem on w1 (listed and outlined), Compute refuses
    box.fill("abc")
    expect(panel.get_by_role("alert")).to_contain_text("Enter a number, e.g. 0.25 or 1e-3.")
    expect(panel.get_by_role("alert")).to_contain_text("the drawing keeps 0.2")
    item = problem_list(page).locator('li[data-code="invalid_input"]')
    expect(item).to_have_count(1)
    expect(item).to_contain_text('Inertia value of w1 is not accepted: "abc"')
    expect(page.get_by_test_id("validation-status")).to_contain_text("1 value is not accepted")
    expect(page.get_by_test_id("validation-status")).not_to_contain_text("No problems found")
    expect(page.get_by_test_id("node-w1")).to_have_attribute("data-problem", "error")
    expect(page.get_by_test_id("node-w1")).to_have_class(re.compile(r"\bgs-node--error\b"))
    expect(page.get_by_test_id("compute-refused")).to_have_text("1 value not accepted")
    # the shown result is of the drawing without the typed text: marked stale
    expect(page.get_by_test_id("results-stale")).to_contain_text("values that are not accepted")
    refused_compute(page)
    shot(page, "abc-refused")
    page.get_by_role("region", name="Problems").screenshot(path=str(ARTIFACTS / "test_inputs-abc-problems.png"))

    # blur and a selection change do not revert it: the text and its hint stay
    panel.get_by_role("textbox", name="Label", exact=True).click()
    expect(box).to_have_value("abc")
    ed.select_node(page, "w2")
    ed.select_node(page, "w1")
    expect(box).to_have_value("abc")
    expect(panel.get_by_role("alert")).to_contain_text("Enter a number")
    assert ed.component(ed.autosaved(page), "w1")["inertia"] == {"symbol": "J_1", "value": 0.2}

    # fixing it clears the problem, and Compute works with the typed value
    box.fill("0.25")
    expect(item).to_have_count(0)
    expect(page.get_by_test_id("node-w1")).not_to_have_attribute("data-problem", re.compile("."))
    assert ed.wait_checked(page) == "No problems found: ready to compute."
    assert ed.component(ed.autosaved(page), "w1")["inertia"] == {"symbol": "J_1", "value": 0.25}
    ed.compute(page)
    expect(page.get_by_test_id("results-stale")).to_have_count(0)
    box.blur()
    expect(box).to_have_value("0.25")

    # 1,5: explained, a problem, Compute refuses; Reset drops the text and says what is kept
    box.fill("1,5")
    expect(panel.get_by_role("alert")).to_contain_text("Use a point for decimals: 1.5, not 1,5.")
    expect(item).to_contain_text('"1,5"')
    refused_compute(page)
    box.blur()
    expect(box).to_have_value("1,5")
    reset = panel.get_by_role("button", name="Reset Inertia value", exact=True)
    expect(reset).to_have_text("Reset to 0.25")
    reset.click()
    expect(box).to_have_value("0.25")
    expect(item).to_have_count(0)
    expect(page.get_by_test_id("compute-refused")).to_have_count(0)

    # a negative inertia, as a fixed number: the rule of the parameter, the same treatment
    panel.get_by_role("switch", name="Inertia is symbolic", exact=True).uncheck()
    box.fill("-1")
    expect(panel.get_by_role("alert")).to_contain_text("Must be 0 or more.")
    expect(item).to_contain_text('Inertia value of w1 is not accepted: "-1"')
    expect(page.get_by_test_id("node-w1")).to_have_attribute("data-problem", "error")
    refused_compute(page)
    box.blur()
    expect(box).to_have_value("-1")
    shot(page, "negative-refused")
    assert ed.component(ed.autosaved(page), "w1")["inertia"] == 0.25
    box.fill("0.5")
    expect(item).to_have_count(0)
    ed.compute(page)
    assert ed.component(ed.autosaved(page), "w1")["inertia"] == 0.5


def test_deleting_the_component_an_error_named_marks_it_stale(page: Page) -> None:
    for name in ("Add rigid shaft", "Add torque input"):
        before = ed.nodes(page).count()
        page.get_by_role("button", name=name, exact=True).click()
        expect(ed.nodes(page)).to_have_count(before + 1)
    page.get_by_role("button", name="Compute", exact=True).click()
    error = page.get_by_test_id("compute-error")
    expect(error).to_contain_text("torque1")
    expect(page.get_by_test_id("results-stale")).to_have_count(0)

    ed.select_node(page, "torque1")
    ed.inspector(page).get_by_role("button", name="Delete component").click()
    expect(page.get_by_test_id("node-torque1")).to_have_count(0)
    expect(error.get_by_test_id("results-stale")).to_have_text(
        "The drawing changed since this error: press Compute to check it again."
    )
    shot(page, "stale-error")


LONG = {
    "schema_version": 1,
    "name": "long fixed number",
    "components": [
        {"id": "w", "type": "rigid_shaft", "inertia": 0.30000000000000004, "damping": 1},
        {"id": "T", "type": "torque_input", "ports": {"shaft": "w"}},
        {"id": "n", "type": "speed_sensor", "ports": {"shaft": "w"}},
    ],
}


def formula_text(page: Page, matrix: str) -> str:
    formula = page.get_by_role("region", name=f"Matrix {matrix}", exact=True).locator(".katex-display .katex-html")
    expect(formula).to_have_count(1)
    return formula.inner_text()


def test_decimals_option_changes_the_display_only(page: Page, server: Server) -> None:
    page.get_by_test_id("open-file").set_input_files(
        files=[FilePayload(name="long.json", mimeType="application/json", buffer=json.dumps(LONG).encode())]
    )
    expect(page.get_by_test_id("node-w")).to_be_visible()
    ed.compute(page)
    answer = httpx.post(f"{server.base_url}/api/v1/model", json=LONG, timeout=30).json()
    exact = answer["matrices"]["A"]["latex"]
    assert "7500000000000001" in exact, exact

    params = page.get_by_role("region", name="Parameters")
    expect(params.get_by_test_id("parameter-symbols")).to_contain_text("Symbols (0): none")
    expect(params.get_by_test_id("parameter-fixed")).to_contain_text(
        "inertia of w = 0.30000000000000004 (exactly 7500000000000001/25000000000000000)"
    )
    expect(params.get_by_test_id("parameter-fixed")).to_contain_text("appear in the formulas as exact numbers")
    decimals = params.get_by_role("checkbox", name="Fixed numbers as decimals")
    expect(decimals).to_be_checked()  # the default: 0.30000000000000004 is not a short fraction
    expect(params).to_contain_text("On by default here")
    matrix_a = page.get_by_role("region", name="Matrix A", exact=True)
    expect(matrix_a.locator(".katex-display .katex-html")).to_contain_text("3.33333")
    assert "7500000000000001" not in formula_text(page, "A")
    shot(page, "decimals-on")
    matrix_a.get_by_role("button", name="Copy LaTeX").click()
    expect(matrix_a.get_by_role("status")).to_have_text("Copied LaTeX")
    assert page.evaluate("navigator.clipboard.readText()") == exact

    decimals.uncheck()
    expect(matrix_a.locator(".katex-display .katex-html")).to_contain_text("7500000000000001")
    assert "3.33333" not in formula_text(page, "A")
    shot(page, "decimals-off")
    matrix_a.get_by_role("button", name="Copy LaTeX").click()
    assert page.evaluate("navigator.clipboard.readText()") == exact
    # the drawing did not change: no stale mark, nothing to undo from the option
    expect(page.get_by_test_id("results-stale")).to_have_count(0)


def test_make_all_parameters_symbolic(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    ed.compute(page)
    params = page.get_by_role("region", name="Parameters")
    expect(params.get_by_test_id("parameter-symbols")).to_contain_text("Symbols (16):")
    expect(params.get_by_test_id("parameter-fixed")).to_contain_text("teeth planet 1 of diff = 10")
    expect(params.get_by_role("checkbox", name="Fixed numbers as decimals")).not_to_be_checked()
    matrix_a = page.get_by_role("region", name="Matrix A", exact=True)
    matrix_a.get_by_role("button", name="Copy NumPy").click()
    numbers_before = page.evaluate("navigator.clipboard.readText()")
    shot(page, "parameters-before")

    params.get_by_role("button", name="Make all parameters symbolic").click()
    expect(page.get_by_test_id("message")).to_contain_text("1 fixed number is now a symbol")
    expect(page.get_by_test_id("results-stale")).to_be_visible()
    doc = ed.autosaved(page)
    assert ed.component(doc, "diff")["teeth_planets"] == [{"symbol": "z_diff_P1", "value": 10}]
    for c in doc["components"]:
        for key in ("inertia", "damping", "stiffness", "teeth_primary", "teeth_secondary", "teeth_sun", "teeth_ring"):
            if key in c:
                assert isinstance(c[key], dict), (c["id"], key, c[key])
        for p in c.get("teeth_planets", []):
            assert isinstance(p, dict), (c["id"], p)

    ed.compute(page)
    expect(page.get_by_test_id("results-stale")).to_have_count(0)
    expect(params.get_by_test_id("parameter-symbols")).to_contain_text("Symbols (17):")
    expect(params.locator('code[data-symbol="z_diff_P1"]')).to_have_count(1)
    expect(params.get_by_test_id("parameter-fixed")).to_have_text("Fixed numbers (0): none.")
    expect(params.get_by_role("button", name="Make all parameters symbolic")).to_have_count(0)
    matrix_a.get_by_role("button", name="Copy NumPy").click()
    expect(matrix_a.get_by_role("status")).to_have_text("Copied NumPy")
    assert page.evaluate("navigator.clipboard.readText()") == numbers_before  # the same values
    shot(page, "parameters-after")

    # one undo step takes it back
    page.get_by_role("button", name="Undo", exact=True).click()
    assert ed.component(ed.autosaved(page), "diff")["teeth_planets"] == [10]
