"""The Analysis tab's modes per gear (docs/dynamics.md, "Modes per gear"): the 8-speed in its car lists every gear of
its shift table with its shuffle, damper mode and other modes, the shuffle falling as the ratio rises, and plots the
shuffle against the ratio; a document without a shift table has no such section."""

from __future__ import annotations

import itertools

from playwright.sync_api import Page, expect

from tests.e2e import editor as ed

EIGHT_SPEED_GEARS = ["1", "2", "3", "4", "5", "6", "7", "8", "R"]


def open_analysis(page: Page) -> None:
    ed.wait_checked(page)
    page.get_by_role("tab", name="Analysis").click()
    expect(page.get_by_test_id("analysis-summary")).to_be_visible(timeout=60_000)
    expect(page.get_by_test_id("analysis-running")).to_have_count(0)
    expect(page.get_by_test_id("analysis-error")).to_have_count(0)


def test_the_eight_speed_drivetrain_shows_its_modes_per_gear(page: Page) -> None:
    page.set_viewport_size({"width": 1600, "height": 1000})
    ed.load_preset(page, "eight_speed_drivetrain")
    open_analysis(page)
    section = page.get_by_role("region", name="Modes per gear")
    expect(section).to_be_visible()
    rows = section.get_by_test_id("gear-modes-row")
    expect(rows).to_have_count(len(EIGHT_SPEED_GEARS))
    assert [rows.nth(i).get_attribute("data-gear") for i in range(rows.count())] == EIGHT_SPEED_GEARS

    ratios: dict[str, float] = {}
    shuffle: dict[str, float] = {}
    damper: dict[str, float] = {}
    for i, gear in enumerate(EIGHT_SPEED_GEARS):
        row = rows.nth(i)
        ratios[gear] = float(row.get_by_test_id("gear-modes-ratio").inner_text())
        cell = row.get_by_test_id("gear-modes-shuffle")
        shown = float(cell.inner_text().split()[0])
        exact = float(cell.get_attribute("data-hz") or "nan")
        assert abs(shown - exact) < 0.01 * exact, (gear, shown, exact)  # three significant digits
        shuffle[gear] = exact
        damper[gear] = float(row.get_by_test_id("gear-modes-damper").get_attribute("data-hz") or "nan")
        # the other modes are listed too: the differential's and the propeller shaft's, with their springs
        others = row.get_by_test_id("gear-modes-others")
        expect(others).to_contain_text("prop_shaft")
    assert ratios["1"] == 4.696 and ratios["8"] == 0.667 and ratios["R"] == -3.297
    forward = sorted((g for g in EIGHT_SPEED_GEARS if g != "R"), key=lambda g: ratios[g])
    in_order = [shuffle[g] for g in forward]
    assert all(a > b for a, b in itertools.pairwise(in_order)), in_order  # the shuffle falls as the ratio rises
    assert 2 < shuffle["1"] < 3.5 and 7 < shuffle["8"] < 10  # a few Hz: 2.6 Hz in 1st, 8.9 Hz in 8th
    assert all(10 < damper[g] < 40 for g in EIGHT_SPEED_GEARS), damper  # the damper mode: tens of Hz

    # the plot: the shuffle and the damper mode against the ratio of the eight forward gears
    plot = page.get_by_test_id("plot-shuffle-by-ratio")
    expect(plot).to_have_attribute("data-series", "2")
    expect(plot.locator("canvas")).to_have_count(1)
    section.scroll_into_view_if_needed()
    ed.ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ed.ARTIFACTS / "analysis-gear-modes-1600x1000.png"))

    # the power split in its car: one row without a ratio, its shuffle and damper mode
    page.get_by_role("tab", name="State space").click()  # the next preset opens the tab anew
    ed.load_preset(page, "ths_ii_drivetrain")
    open_analysis(page)
    row = page.get_by_test_id("gear-modes-row")
    expect(row).to_have_count(1)
    expect(row.get_by_test_id("gear-modes-ratio")).to_have_text("power split")
    assert 5 < float(row.get_by_test_id("gear-modes-shuffle").get_attribute("data-hz") or "nan") < 15
    expect(page.get_by_test_id("plot-shuffle-by-ratio")).to_have_count(0)  # no ratio to plot against

    # no shift table: no modes per gear
    page.get_by_role("tab", name="State space").click()
    ed.load_preset(page, "paper_fig3")
    open_analysis(page)
    expect(page.get_by_test_id("analysis-mode").first).to_be_visible()
    expect(page.get_by_test_id("gear-modes")).to_have_count(0)
