"""Scenario 2: the symbolic results of a preset, rendered with KaTeX and copied as the service's LaTeX."""

from __future__ import annotations

import httpx
from playwright.sync_api import Page, expect

from tests.e2e import editor as ed
from tests.live import Server


def clipboard(page: Page) -> str:
    text: str = page.evaluate("navigator.clipboard.readText()")
    return text


def test_symbolic_results_of_the_paper_preset(page: Page, server: Server) -> None:
    ed.load_preset(page, "paper_fig3")
    expect(page.get_by_test_id("node-diff")).to_be_visible()
    expect(page.get_by_role("checkbox", name="Include symbolic matrices")).to_be_checked()
    ed.compute(page)
    expect(page.get_by_role("radio", name="Symbolic")).to_be_checked()

    preset = httpx.get(f"{server.base_url}/api/v1/presets/paper_fig3").json()
    answer = httpx.post(f"{server.base_url}/api/v1/model", json=preset, timeout=30).json()
    latex = {name: m["latex"] for name, m in answer["matrices"].items()}
    assert "z_{ip}" in latex["J_x"] and "z_{is}" in latex["J_x"]

    # A, typeset by KaTeX: the symbols of the paper (J_1, k, z_ip ...) in the rendered HTML.
    matrix_a = page.get_by_role("region", name="Matrix A", exact=True)
    formula = matrix_a.locator(".katex-display .katex-html")
    expect(formula).to_have_count(1)
    rendered = formula.inner_text()
    for piece in ("J", "k", "z", "ip", "is"):
        assert piece in rendered, (piece, rendered)
    expect(matrix_a.locator(".katex-error")).to_have_count(0)
    assert matrix_a.get_by_role("table").count() == 0  # not the numeric view

    matrix_a.get_by_role("button", name="Copy LaTeX").click()
    expect(matrix_a.get_by_role("status")).to_have_text("Copied LaTeX")
    assert clipboard(page) == latex["A"]

    # Coordinates: x = J_x q with the gear ratio z_ip / z_is and the differential's teeth.
    page.get_by_role("tab", name="Coordinates").click()
    expect(page.get_by_role("tab", name="Coordinates")).to_have_attribute("aria-selected", "true")
    matrix_jx = page.get_by_role("region", name="Matrix J_x", exact=True)
    jx = matrix_jx.locator(".katex-display .katex-html")
    expect(jx).to_have_count(1)
    text = jx.inner_text()
    for piece in ("z", "ip", "is", "pR", "pS"):
        assert piece in text, (piece, text)
    expect(page.get_by_role("region", name="Vector q", exact=True).locator(".katex")).not_to_have_count(0)
    expect(page.get_by_role("region", name="Vector q", exact=True)).to_contain_text("fs torsion")
    matrix_jx.get_by_role("button", name="Copy LaTeX").click()
    expect(matrix_jx.get_by_role("status")).to_have_text("Copied LaTeX")
    assert clipboard(page) == latex["J_x"]
    expect(page.get_by_test_id("coordinates-summary")).to_contain_text("q = (w1, w4, w5, fs)")
