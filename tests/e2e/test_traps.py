"""The small traps of issue 18, each as a user meets it: the message bar (a message belongs to the action that
made it, and it overlays the canvas instead of pushing it down), the toolbar on one row with the longest preset
name, the plots (a scrolling Bode legend, coinciding curves marked, the unit of dB, a real mode's time
constant), the THS-II preset's planet-fit warning, and the python-control script that prints a summary when run.
(The Shift table's edit mode is in test_shift_table.py.)"""

from __future__ import annotations

import csv
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import httpx
from playwright.sync_api import FilePayload, FloatRect, Locator, Page, expect

from tests.e2e import editor as ed
from tests.live import Server

SHOTS = ed.ARTIFACTS


def screenshot(page: Page, name: str) -> None:
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / name))


def message(page: Page) -> Locator:
    return page.get_by_test_id("message")


def box(locator: Locator) -> FloatRect:
    found = locator.bounding_box()
    assert found is not None, f"{locator} is not visible"
    return found


# -- the message bar ------------------------------------------------------------------------------------------


def test_the_message_bar_overlays_the_canvas_and_a_drop_lands_where_aimed(page: Page, tmp_path: Path) -> None:
    page.set_viewport_size({"width": 1440, "height": 900})
    page.get_by_role("button", name="Add rigid shaft", exact=True).click()
    ed.settle(page)
    canvas = page.get_by_test_id("canvas")
    shaft = page.get_by_test_id("node-shaft1")
    canvas_before, shaft_before = box(canvas), box(shaft)
    expect(message(page)).to_have_count(0)

    # a message appears (a file that is no document): nothing below the toolbar moves
    bad = tmp_path / "notes.json"
    bad.write_text("{ not json", encoding="utf-8")
    page.get_by_test_id("open-file").set_input_files(str(bad))
    expect(message(page)).to_contain_text("notes.json was not opened")
    ed.settle(page)
    assert box(canvas) == canvas_before
    assert box(shaft) == shaft_before
    bar = box(message(page))
    # over the canvas' top edge, inside its width
    assert canvas_before["y"] <= bar["y"] < canvas_before["y"] + 40, (bar, canvas_before)
    assert canvas_before["x"] <= bar["x"] and bar["x"] + bar["width"] <= canvas_before["x"] + canvas_before["width"]
    screenshot(page, "traps-message-over-the-canvas-1440x900.png")

    # a drop aimed at a point under the message lands there: the pointer passes through the bar
    x = bar["x"] + bar["width"] / 3 - canvas_before["x"]
    y = bar["y"] + bar["height"] / 2 - canvas_before["y"]
    ed.drop(page, "rigid_shaft", x, y)
    # (a shaft dropped is centred on the point, to the canvas' grid)
    cx, cy = ed.centre(page.get_by_test_id("node-shaft2"))
    assert abs(cx - (canvas_before["x"] + x)) <= 25 and abs(cy - (canvas_before["y"] + y)) <= 25, (cx, cy, x, y)
    # the drop is the next action: the message of the one before is gone
    expect(message(page)).to_have_count(0)
    assert box(canvas) == canvas_before


def test_an_error_goes_when_fixed_and_an_info_message_with_the_next_action(page: Page, tmp_path: Path) -> None:
    page.set_viewport_size({"width": 1440, "height": 900})
    ed.load_preset(page, "paper_fig3")
    ed.wait_checked(page)
    ed.select_node(page, "w1")
    value = ed.inspector(page).get_by_role("textbox", name="Inertia value", exact=True)

    # the case: a value refused, Compute refused; fixed, computed: no old error above good results
    value.fill("-0.5")
    expect(ed.inspector(page).get_by_role("alert")).to_be_visible()
    page.get_by_role("button", name="Compute", exact=True).click()
    expect(message(page)).to_contain_text('Not computed: Inertia value of w1 ("-0.5") is not accepted')
    value.fill("0.5")
    expect(message(page)).to_have_count(0)
    ed.compute(page)
    expect(message(page)).to_have_count(0)

    # refused again and Reset: the refusal goes with its cause
    value.fill("-0.5")
    page.get_by_role("button", name="Compute", exact=True).click()
    expect(message(page)).to_contain_text("Not computed:")
    ed.inspector(page).get_by_role("button", name="Reset Inertia value", exact=True).click()
    expect(message(page)).to_have_count(0)

    # an info message (an export's report) does not linger past the next Compute
    page.get_by_role("button", name="Export", exact=True).click()
    with page.expect_download(timeout=120_000) as info:
        page.get_by_role("menu", name="Export").get_by_role("menuitem").first.click()
    info.value.save_as(tmp_path / "model.py")
    expect(message(page)).to_contain_text("Exported ")
    ed.compute(page)
    expect(message(page)).to_have_count(0)
    screenshot(page, "traps-no-old-message-after-compute-1440x900.png")


# -- the toolbar ----------------------------------------------------------------------------------------------

ROW_JS = """() => {
    const bar = document.querySelector('.gs-toolbar').getBoundingClientRect();
    const parts = [...document.querySelectorAll('.gs-toolbar > *')]
        .map((e) => e.getBoundingClientRect())
        .filter((r) => r.width > 0 && r.height > 0);
    return { height: bar.height, right: bar.right, tops: parts.map((r) => r.top), bottoms: parts.map((r) => r.bottom),
             rights: parts.map((r) => r.right) };
}"""


def assert_one_row(page: Page, width: int) -> None:
    row = page.evaluate(ROW_JS)
    assert row["height"] < 60, row
    centres = [(t + b) / 2 for t, b in zip(row["tops"], row["bottoms"], strict=True)]
    assert max(centres) - min(centres) <= 4, row
    assert max(row["rights"]) <= width, row  # nothing cut off at the right either


def longest_preset(server: Server) -> tuple[str, str]:
    """The preset with the longest name, as the service lists them now (new presets come with longer names)."""
    presets: list[dict[str, Any]] = httpx.get(server.base_url + "/api/v1/presets", timeout=30).json()
    best = max(presets, key=lambda p: len(p["name"]))
    return best["id"], best["name"]


def test_the_toolbar_keeps_one_row_with_the_longest_preset_name(page: Page, server: Server) -> None:
    preset, name = longest_preset(server)
    compute = page.get_by_role("button", name="Compute", exact=True)
    brand = page.get_by_test_id("document-name")
    for width in (1280, 1440, 1920):
        page.set_viewport_size({"width": width, "height": 800})
        ed.load_preset(page, "simple_planetary")
        expect(brand).to_have_text(re.compile(r"^Simple planetary"))
        short_name_at = box(compute)
        assert_one_row(page, width)
        ed.load_preset(page, preset)
        expect(brand).to_have_attribute("title", name)
        assert_one_row(page, width)
        assert box(compute) == short_name_at, f"Compute moved at {width} px"
        # cut with an ellipsis where it does not fit, the whole name in the title
        if width < 1920:
            assert brand.evaluate("e => e.scrollWidth > e.clientWidth && getComputedStyle(e).textOverflow"), width
        screenshot(page, f"traps-toolbar-{preset}-{width}.png")

    # a value not accepted adds its note to the toolbar: still one row, Compute in its place
    page.set_viewport_size({"width": 1280, "height": 800})
    at = box(compute)
    shaft = next(c["id"] for c in ed.autosaved(page)["components"] if c["type"] == "rigid_shaft")
    ed.select_node(page, shaft)
    ed.inspector(page).get_by_role("textbox", name="Inertia value", exact=True).fill("-1")
    expect(page.get_by_test_id("compute-refused")).to_have_text("1 value not accepted")
    assert_one_row(page, 1280)
    assert box(compute) == at
    screenshot(page, "traps-toolbar-refused-1280.png")


# -- the plots ------------------------------------------------------------------------------------------------


def open_analysis(page: Page) -> None:
    ed.wait_checked(page)
    page.get_by_role("tab", name="Analysis").click()
    expect(page.get_by_test_id("analysis-summary")).to_be_visible(timeout=60_000)
    expect(page.get_by_test_id("analysis-running")).to_have_count(0)


def test_bode_legend_scrolls_coinciding_curves_are_marked_db_has_a_unit_and_real_modes_a_tau(
    page: Page, tmp_path: Path
) -> None:
    page.set_viewport_size({"width": 1440, "height": 900})
    ed.load_preset(page, "paper_fig3")
    open_analysis(page)
    page.get_by_role("button", name="Full height").click()
    magnitude = page.get_by_test_id("plot-bode-magnitude")
    legend = magnitude.locator(".u-legend")
    expect(legend).to_be_visible()

    # the legend of 9 curves scrolls inside the figure, its last entry reachable (not clipped)
    sizes = legend.evaluate("e => [e.scrollHeight, e.clientHeight, getComputedStyle(e).overflowY]")
    assert sizes[0] > sizes[1] and sizes[2] == "auto", sizes
    assert box(legend)["y"] + box(legend)["height"] <= box(magnitude)["y"] + box(magnitude)["height"] + 0.5
    last = legend.locator(".u-series").last
    last.scroll_into_view_if_needed()
    shown, frame = box(last), box(legend)
    assert frame["y"] - 0.5 <= shown["y"] and shown["y"] + shown["height"] <= frame["y"] + frame["height"] + 0.5
    assert legend.evaluate("e => e.scrollTop") > 0

    # coinciding curves (reciprocity, the left and right wheels) say so and are dashed
    expect(legend).to_contain_text("T_engine → n_wheel_R = T_engine → n_wheel_L")
    expect(legend).to_contain_text("T_wheel_R → n_wheel_R = T_wheel_L → n_wheel_L")
    assert int(magnitude.get_attribute("data-coinciding") or "0") == 5
    dashed = legend.locator(".u-series", has_text="T_engine → n_wheel_R = ").locator(".u-marker")
    assert "dashed" in dashed.evaluate("e => getComputedStyle(e).borderStyle")
    # the step response: the wheels' speeds coincide too
    expect(page.get_by_test_id("plot-step-response").locator(".u-legend")).to_contain_text("n_wheel_R = n_wheel_L")

    # dB of which ratio: on the axis and in the CSV header
    # (uPlot draws the axes' labels on its canvas: the figure carries the y axis' text)
    expect(magnitude).to_have_attribute("data-y-label", "dB re 1 (rad/s)/(N·m)")
    expect(page.get_by_test_id("plot-bode-phase")).to_have_attribute("data-y-label", "Phase (deg)")
    with page.expect_download() as download:
        page.get_by_role("button", name="CSV of Bode magnitude").click()
    path = tmp_path / "bode.csv"
    download.value.save_as(path)
    with path.open(encoding="utf-8", newline="") as f:
        header = next(csv.reader(f))
    assert "T_engine → n_engine (dB re 1 (rad/s)/(N·m))" in header, header

    # a real mode shows its time constant, not a frequency
    modes = page.get_by_role("table", name="Modes of the drivetrain")
    expect(modes.locator("thead th")).to_contain_text(["#", "Kind", "f (Hz)", "τ (s)", "ζ"])
    real = page.locator('[data-testid="analysis-mode"][data-kind="real"]').first
    expect(real.locator('td[data-col="frequency"]')).to_have_text("—")
    assert float(real.locator('td[data-col="time-constant"]').inner_text()) == 80
    oscillating = page.locator('[data-testid="analysis-mode"][data-kind="oscillating"]').first
    assert 7.5 < float(oscillating.locator('td[data-col="frequency"]').inner_text()) < 8.5
    screenshot(page, "traps-analysis-paper-1440x900.png")
    page.get_by_role("button", name="Back to the drawing").click()
    real.click()
    expect(page.get_by_test_id("mode-shown")).to_contain_text("Mode 1 (real, τ = 80 s) on the canvas")


# -- the THS-II preset ----------------------------------------------------------------------------------------


def test_the_ths_ii_warning_explains_its_profile_shifted_pinions(page: Page) -> None:
    page.set_viewport_size({"width": 1440, "height": 900})
    ed.load_preset(page, "ths_ii_power_split")
    assert ed.wait_checked(page) == "1 warning"
    problem = page.get_by_role("list", name="Problem list").locator('li[data-code="planetary_teeth_mismatch"]')
    expect(problem).to_contain_text("standard (unshifted) gears need z_R = z_S + 2 z_P = 76")
    expect(problem).to_contain_text("is taken up by profile-shifted pinions")
    expect(problem).to_contain_text("the published teeth of the Toyota THS-II's power-split device")
    # a warning, not styled as an error: on the list and on the canvas
    expect(problem.locator(".gs-severity--warning")).to_have_text("Warning")
    expect(problem.locator(".gs-severity--error")).to_have_count(0)
    node = page.get_by_test_id("node-psd")
    expect(node).to_have_attribute("data-problem", "warning")
    expect(node).to_have_class(re.compile(r"\bgs-node--warning\b"))
    expect(node).not_to_have_class(re.compile(r"\bgs-node--error\b"))
    expect(message(page)).to_have_count(0)
    screenshot(page, "traps-ths-ii-warning-1440x900.png")


# -- the python-control script --------------------------------------------------------------------------------


def test_the_exported_python_control_script_prints_a_summary_when_run(page: Page, tmp_path: Path) -> None:
    ed.load_preset(page, "paper_fig3")
    ed.wait_checked(page)
    page.get_by_role("button", name="Export", exact=True).click()
    item = page.get_by_role("menu", name="Export").locator('[data-format="python-control"]')
    with page.expect_download(timeout=120_000) as info:
        item.click()
    script = tmp_path / info.value.suggested_filename
    info.value.save_as(script)
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120, check=False)
    assert run.returncode == 0 and run.stderr == "", run.stderr
    lines = run.stdout.splitlines()
    assert lines[0] == "paper_fig_3_conventional_drivetrain_with_differential: 4 states, 3 inputs, 3 outputs"
    assert lines[1] == "  states: w1, w4, w5, fs"
    assert lines[4] == "  poles (1/s), 4:"
    assert re.match(r"^ {4}-\S+ \+/- \S+j {3}8\.0\d+ Hz, damping ratio ", lines[-1]), lines
    # imported it prints nothing
    imported = subprocess.run(
        [sys.executable, "-c", f"import {script.stem}"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert (imported.returncode, imported.stdout, imported.stderr) == (0, "", "")


def test_in_the_full_results_view_the_message_leaves_the_tabs_visible(page: Page) -> None:
    """With the canvas hidden, a message takes its own row: it must not cover the results' tabs."""
    page.set_viewport_size({"width": 1440, "height": 900})
    ed.load_preset(page, "paper_fig3")
    ed.compute(page)
    page.get_by_role("button", name="Full height").click()
    payload: FilePayload = {"name": "again.json", "mimeType": "application/json", "buffer": b"{}"}
    page.get_by_test_id("open-file").set_input_files(files=[payload])
    message = page.get_by_test_id("message")
    expect(message).to_be_visible()
    tab = page.get_by_role("tab", name="Analysis")
    box, tab_box = message.bounding_box(), tab.bounding_box()
    assert box is not None and tab_box is not None
    assert box["y"] + box["height"] <= tab_box["y"] + 1, (box, tab_box)  # above the tabs, not over them
    tab.click()  # and they still take a click
    expect(tab).to_have_attribute("aria-selected", "true")
