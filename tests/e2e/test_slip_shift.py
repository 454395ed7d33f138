"""A shift with its slip phase in the Analysis tab (issue 18): the 8-speed drivetrain from 1st to 2nd, clutch E's
torque ramped from 50 to 300 N m, under 150 N m of engine torque: the torques (the prop shaft's torque hole), the
engine and slip speeds, the energy dissipated and the time to lock. The README's picture is made here
(GEARSPACE_README_SHOTS=1 writes docs/slip-shift.png)."""

from __future__ import annotations

import os
import re

from playwright.sync_api import Page, expect

from tests.e2e import editor as ed
from tests.e2e.test_analysis import curves, open_analysis, plot, screenshot
from tests.helpers import ROOT


def test_a_shift_with_its_slip_phase_of_the_eight_speed_drivetrain(page: Page) -> None:
    page.set_viewport_size({"width": 1600, "height": 1000})
    ed.load_preset(page, "eight_speed_drivetrain")
    open_analysis(page)

    page.get_by_test_id("analysis-settings").click()
    page.get_by_test_id("shift-enabled").check()
    page.get_by_test_id("shift-kind").select_option("slip")
    form = page.get_by_test_id("slip-shift-form")
    expect(form).to_be_visible()
    # the defaults: 1st to 2nd, the elements from the shift table, the prop shaft's torque, the engine's speed
    expect(page.get_by_test_id("slip-from")).to_have_value("1")
    expect(page.get_by_test_id("slip-to")).to_have_value("2")
    expect(page.get_by_test_id("slip-elements")).to_have_text("on-coming clutch_E, off-going clutch_C")
    expect(page.get_by_test_id("slip-output")).to_have_value("prop_shaft")
    expect(page.get_by_test_id("slip-profile")).to_have_value("ramp")
    expect(page.get_by_test_id("slip-initial")).to_have_value("50")
    expect(page.get_by_test_id("slip-final")).to_have_value("300")
    expect(page.get_by_test_id("slip-duration")).to_have_value("0.2")
    expect(page.get_by_test_id("slip-input-T_engine")).to_have_value("150")
    expect(page.get_by_test_id("slip-initial-speed")).to_have_value("200")
    expect(page.get_by_test_id("analysis-settings")).to_contain_text("slip shift 1 → 2 at 0.5 s")
    # a shift of two elements at once is refused before it is sent
    page.get_by_test_id("slip-to").select_option("4")
    expect(page.get_by_test_id("slip-elements")).to_contain_text("choose gears one element apart")
    page.get_by_test_id("analyze").click()
    expect(page.get_by_test_id("analysis-error")).to_contain_text("engages exactly one")
    page.get_by_test_id("slip-to").select_option("2")

    page.get_by_test_id("analyze").click()
    expect(page.get_by_test_id("analysis-summary")).to_be_visible(timeout=60_000)
    expect(page.get_by_test_id("analysis-error")).to_have_count(0)
    expect(page.get_by_test_id("analysis-stale")).to_have_count(0)

    figures = page.get_by_test_id("slip-figures")
    expect(figures).to_be_visible()
    lock = page.get_by_test_id("slip-figure-time-to-lock").locator("td").inner_text()
    assert re.fullmatch(r"0\.\d+ s", lock), lock
    assert 0.1 < float(lock.removesuffix(" s")) < 1.0
    energy = page.get_by_test_id("slip-figure-dissipated").locator("td").inner_text()
    assert float(energy.removesuffix(" J")) > 0, energy
    before = float(page.get_by_test_id("slip-figure-torque-before").locator("td").inner_text().removesuffix(" N·m"))
    hole = float(page.get_by_test_id("slip-figure-torque-hole").locator("td").inner_text().removesuffix(" N·m"))
    assert hole < 0.5 * before, (hole, before)  # the torque hole
    residual = page.get_by_test_id("slip-figure-balance").locator("td").inner_text()
    assert re.search(r"\(\d(\.\d+)?e-1\d\)$|\(0\)$", residual), residual  # relative residual 1e-10 or less

    for plot_id, count in (("slip-torques", 4), ("slip-speeds", 2), ("slip-energy", 1)):
        figure = plot(page, plot_id)
        expect(figure).to_be_visible()
        expect(figure.locator("canvas")).to_have_count(1)
        assert curves(figure) == count, plot_id
    expect(plot(page, "slip-torques").locator(".u-legend")).to_contain_text("output torque (prop_shaft)")
    expect(plot(page, "slip-speeds").locator(".u-legend")).to_contain_text("slip speed (clutch_E)")
    events = page.get_by_test_id("shift-event")
    expect(events).to_have_count(2)

    page.get_by_role("button", name="Full height").click()
    page.get_by_test_id("analysis-settings").click()  # fold the settings: the figures and the plots in view
    figures.scroll_into_view_if_needed()
    shots = os.environ.get("GEARSPACE_SLIP_SHOTS")
    if shots:
        os.makedirs(shots, exist_ok=True)
        page.screenshot(path=os.path.join(shots, "slip-shift-1600x1000.png"))
        plot(page, "slip-speeds").scroll_into_view_if_needed()
        page.screenshot(path=os.path.join(shots, "slip-shift-speeds-1600x1000.png"))
    screenshot(page, "analysis-slip-shift-1600x1000.png")
    if os.environ.get("GEARSPACE_README_SHOTS"):  # the README's picture: the figures, the torques, the speeds
        figures.scroll_into_view_if_needed()
        boxes = [b for b in (figures.bounding_box(), plot(page, "slip-speeds").bounding_box()) if b is not None]
        assert len(boxes) == 2
        top, bottom = boxes[0]["y"] - 4, boxes[1]["y"] + boxes[1]["height"] + 4
        width = float(page.viewport_size["width"]) if page.viewport_size else 1600.0
        page.screenshot(
            path=str(ROOT / "docs" / "slip-shift.png"),
            clip={"x": 0.0, "y": top, "width": width, "height": bottom - top},
        )
