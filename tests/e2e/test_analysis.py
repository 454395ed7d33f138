"""The Analysis tab (POST /api/v1/analysis, docs/dynamics.md): the paper example's modes (the
propeller shaft's oscillation), Bode plots of its 3 x 3 input/output pairs, the step response, a
mode's shape on the canvas, PNG and CSV export; a 1 -> 2 shift of the 8-speed with its energy lost."""

from __future__ import annotations

import re
from pathlib import Path

from playwright.sync_api import Locator, Page, expect

from tests.e2e import editor as ed

PAPER_STEM = "paper_fig_3_conventional_drivetrain_with_differential"


def screenshot(page: Page, name: str) -> None:
    ed.ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ed.ARTIFACTS / name))


def open_analysis(page: Page) -> None:
    """The Analysis tab of a valid drawing: it is analysed by itself."""
    ed.wait_checked(page)
    page.get_by_role("tab", name="Analysis").click()
    expect(page.get_by_role("tab", name="Analysis")).to_have_attribute("aria-selected", "true")
    expect(page.get_by_test_id("analysis-summary")).to_be_visible(timeout=60_000)
    expect(page.get_by_test_id("analysis-running")).to_have_count(0)
    expect(page.get_by_test_id("analysis-error")).to_have_count(0)


def plot(page: Page, plot_id: str) -> Locator:
    return page.get_by_test_id(f"plot-{plot_id}")


def curves(figure: Locator) -> int:
    """The series uPlot draws: its legend's rows but the x row."""
    return figure.locator(".u-legend .u-series").count() - 1


def test_analysis_of_the_paper_example(page: Page, tmp_path: Path) -> None:
    page.set_viewport_size({"width": 1280, "height": 720})
    ed.load_preset(page, "paper_fig3")
    open_analysis(page)

    # the modes: the propeller shaft's torsion is an oscillating mode
    modes = page.get_by_test_id("analysis-mode")
    expect(modes.first).to_be_visible()
    shaft_mode = page.locator('[data-testid="analysis-mode"][data-kind="oscillating"][data-dominant~="fs"]').first
    expect(shaft_mode).to_be_visible()
    frequency = float(shaft_mode.locator("td").nth(2).inner_text())
    assert frequency > 0

    # Bode plots: a curve per input/output pair (3 x 3), drawn on a canvas, log frequency axis
    for plot_id in ("bode-magnitude", "bode-phase"):
        figure = plot(page, plot_id)
        expect(figure).to_have_attribute("data-series", "9")
        expect(figure.locator("canvas")).to_have_count(1)
        assert curves(figure) == 9
    magnitude = plot(page, "bode-magnitude")
    expect(magnitude.locator(".u-legend")).to_contain_text("T_engine → n_engine")
    # a legend entry toggles its curve
    entry = magnitude.locator(".u-legend .u-series").nth(1)
    entry.click()
    expect(entry).to_have_class(re.compile(r"\bu-off\b"))
    entry.click()
    expect(entry).not_to_have_class(re.compile(r"\bu-off\b"))
    # the cursor reads the values out in the legend
    magnitude.locator(".u-over").scroll_into_view_if_needed()
    box = magnitude.locator(".u-over").bounding_box()
    assert box is not None
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    expect(magnitude.locator(".u-legend .u-series").nth(1).locator(".u-value")).not_to_have_text("—")

    # the step response of the first input: a curve per output
    step = plot(page, "step-response")
    expect(step).to_be_visible()
    expect(step.locator("canvas")).to_have_count(1)
    assert curves(step) == 3

    # the mode's shape on the canvas: the propeller shaft is marked, by amplitude
    shaft_mode.click()
    expect(shaft_mode).to_have_attribute("aria-selected", "true")
    mark = page.get_by_test_id("mode-mark-fs")
    expect(mark).to_be_visible()
    amplitudes = {
        sid: float(page.get_by_test_id(f"mode-mark-{sid}").get_attribute("data-amplitude") or "nan")
        for sid in ("w1", "w2", "w3", "w4", "w5", "fs")
        if page.get_by_test_id(f"mode-mark-{sid}").count()
    }
    assert "fs" in amplitudes and max(amplitudes.values()) == 1.0, amplitudes
    page.get_by_test_id("mode-animate").check()
    expect(mark).to_have_class(re.compile(r"gs-mode-mark--animate"))
    screenshot(page, "analysis-paper-1280x720.png")

    # exports: the plot as PNG, its data as CSV
    with page.expect_download() as download:
        page.get_by_role("button", name="PNG of Bode magnitude").click()
    assert download.value.suggested_filename == f"{PAPER_STEM}-bode-magnitude.png"
    png = tmp_path / "plot.png"
    download.value.save_as(png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with page.expect_download() as download:
        page.get_by_role("button", name="CSV of Bode magnitude").click()
    assert download.value.suggested_filename == f"{PAPER_STEM}-bode-magnitude.csv"
    csv = tmp_path / "plot.csv"
    download.value.save_as(csv)
    lines = csv.read_text(encoding="utf-8").splitlines()
    header = lines[0].split(",")
    assert header[0] == "Frequency (Hz)" and len(header) == 10, header
    assert "T_engine → n_engine (dB re 1 (rad/s)/(N·m))" in header  # the unit of dB (issue 18)
    assert len(lines) > 10 and len(lines[1].split(",")) == 10
    with page.expect_download() as download:
        page.get_by_role("button", name="CSV of Step response to T_engine").click()
    assert download.value.suggested_filename == f"{PAPER_STEM}-step-response.csv"

    # deselecting the mode clears the canvas
    shaft_mode.click()
    expect(page.get_by_test_id("mode-mark-fs")).to_have_count(0)
    shaft_mode.click()
    page.set_viewport_size({"width": 1920, "height": 1080})
    page.get_by_role("button", name="Full height").click()
    expect(plot(page, "bode-phase")).to_be_visible()
    screenshot(page, "analysis-paper-1920x1080-full.png")
    page.get_by_role("button", name="Back to the drawing").click()
    expect(page.get_by_test_id("mode-mark-fs")).to_be_visible()
    screenshot(page, "analysis-paper-1920x1080.png")


def test_shift_of_the_eight_speed(page: Page) -> None:
    page.set_viewport_size({"width": 1920, "height": 1080})
    ed.load_preset(page, "eight_speed_automatic")
    open_analysis(page)

    page.get_by_test_id("analysis-settings").click()
    page.get_by_test_id("shift-enabled").check()
    expect(page.get_by_test_id("shift-row-mode-0")).to_have_value("1")
    expect(page.get_by_test_id("shift-row-time-1")).to_have_value("0.5")
    expect(page.get_by_test_id("shift-row-mode-1")).to_have_value("2")
    expect(page.get_by_test_id("analysis-stale")).to_be_visible()
    page.get_by_test_id("analyze").click()
    expect(page.get_by_test_id("analysis-summary")).to_be_visible(timeout=60_000)
    expect(page.get_by_test_id("analysis-error")).to_have_count(0)

    events = page.get_by_test_id("shift-event")
    expect(events).to_have_count(1)
    expect(events.first).to_contain_text("1 → 2")
    energy = events.first.get_by_test_id("shift-energy").inner_text()
    assert re.fullmatch(r"\S+ J", energy), energy
    assert float(energy.removesuffix(" J")) > 0, energy
    shift = plot(page, "shift")
    expect(shift).to_be_visible()
    expect(shift.locator("canvas")).to_have_count(1)
    assert curves(shift) > 1
    page.get_by_role("button", name="Full height").click()
    page.get_by_test_id("shift-events").scroll_into_view_if_needed()  # below the modes per gear
    expect(page.get_by_test_id("shift-events")).to_be_in_viewport()
    screenshot(page, "analysis-shift-1920x1080.png")
    page.set_viewport_size({"width": 1280, "height": 720})
    shift.scroll_into_view_if_needed()
    screenshot(page, "analysis-shift-1280x720.png")


PRESETS = [
    "paper_fig3",
    "simple_planetary",
    "ravigneaux",
    "simpson_three_speed",
    "eight_speed_automatic",
    "ten_speed_automatic",
    "ths_ii_power_split",
    "eight_speed_drivetrain",
    "ten_speed_drivetrain",
    "ths_ii_drivetrain",
]


def test_every_preset_shows_modes_bode_and_time_plots(page: Page) -> None:
    page.set_viewport_size({"width": 1280, "height": 720})
    for preset in PRESETS:
        ed.load_preset(page, preset)
        open_analysis(page)
        expect(page.get_by_test_id("analysis-mode").first).to_be_visible()
        for plot_id in ("bode-magnitude", "bode-phase", "step-response"):
            figure = plot(page, plot_id)
            expect(figure.locator("canvas")).to_have_count(1)
            assert curves(figure) >= 1, (preset, plot_id)
        page.get_by_role("tab", name="State space").click()  # the next preset opens the tab anew
    page.get_by_role("tab", name="Analysis").click()
    screenshot(page, "analysis-ths-1280x720.png")
