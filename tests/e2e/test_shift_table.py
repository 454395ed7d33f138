"""The Shift table tab: the 8-speed's gears with their ratios (POST /api/v1/shift-table), ticking a
shift element in edit mode ("Edit table"; outside it a click on a cell applies the row like the rest of
the row), "Find all gears" (every combination of the 5 clutches), applying a gear to the drawing (its
clutches' engaged flags, the model computed) and undoing it."""

from __future__ import annotations

import re

from playwright.sync_api import Locator, Page, expect

from tests.e2e import editor as ed

CLUTCHES = ["brake_A", "brake_B", "clutch_C", "clutch_D", "clutch_E"]
# ratio input speed / output speed of the 8-speed's table, 4 decimals
RATIOS = {
    "1": "4.6957",
    "2": "3.1304",
    "3": "2.1039",
    "4": "1.6667",
    "5": "1.2845",
    "6": "1.0000",
    "7": "0.8392",
    "8": "0.6667",
    "R": "-3.2968",
}


def engaged(page: Page) -> list[str]:
    """The clutches engaged in the drawing (as autosaved)."""
    doc = ed.autosaved(page)
    return [cid for cid in CLUTCHES if ed.component(doc, cid)["engaged"]]


def shift_table(page: Page) -> Locator:
    return page.get_by_role("table", name="Shift table", exact=True)


def row(table: Locator, gear: str) -> Locator:
    return table.locator(f'tbody tr[data-gear="{gear}"]')


def cell(table: Locator, gear: str, column: str) -> Locator:
    return row(table, gear).locator(f'td[data-col="{column}"]')


def element_cell(table: Locator, gear: str, element: str) -> Locator:
    """The cell of a shift element in a gear's row (a dot outside edit mode)."""
    return row(table, gear).locator(f'td.gs-shift__cell[data-element="{element}"]')


def edit_button(page: Page) -> Locator:
    return page.get_by_role("button", name="Edit table", exact=True)


def screenshot(page: Page, name: str) -> None:
    ed.ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ed.ARTIFACTS / name))


def test_shift_table_of_the_eight_speed(page: Page) -> None:
    page.set_viewport_size({"width": 1280, "height": 720})
    ed.load_preset(page, "eight_speed_automatic")
    assert engaged(page) == ["brake_A", "brake_B", "clutch_C"]

    page.get_by_role("tab", name="Shift table").click()
    expect(page.get_by_role("tab", name="Shift table")).to_have_attribute("aria-selected", "true")
    table = shift_table(page)
    expect(table).to_be_visible()
    expect(table.locator("tbody tr")).to_have_count(len(RATIOS))
    expect(page.get_by_role("combobox", name="Input shaft")).to_have_value("input")
    expect(page.get_by_role("combobox", name="Output shaft")).to_have_value("output")
    # the columns are the shift elements, the cells filled dots where engaged; not buttons outside edit mode
    expect(edit_button(page)).to_have_attribute("aria-pressed", "false")
    expect(table).to_have_attribute("data-editing", "false")
    expect(element_cell(table, "1", "brake_A")).to_have_text("●")
    expect(element_cell(table, "1", "clutch_D")).to_have_text("○")
    expect(table.locator("td.gs-shift__cell button")).to_have_count(0)
    expect(table.get_by_role("textbox")).to_have_count(0)
    expect(table.get_by_role("button", name=re.compile(r"^Delete gear "))).to_have_count(0)
    # the drawing's engagement is 1st gear
    expect(row(table, "1")).to_have_attribute("aria-current", "true")

    page.get_by_role("button", name="Analyze", exact=True).click()
    for gear, ratio in RATIOS.items():
        expect(cell(table, gear, "ratio")).to_have_text(ratio)
    expect(cell(table, "1", "ratio")).to_have_attribute("title", re.compile(r"exactly 108/23"))
    expect(cell(table, "1", "step")).to_have_text("1.50")
    expect(cell(table, "R", "status")).to_have_text("gear (reverse)")
    expect(page.get_by_test_id("shift-spread")).to_have_text("Spread 7.04")
    expect(page.get_by_test_id("shift-table-stale")).to_have_count(0)
    screenshot(page, "shift_table_1280x720.png")

    # in edit mode (Edit table, pressed) the cells are buttons: ticking one changes the table (saved in
    # the document), and the analysis is stale
    edit_button(page).click()
    expect(edit_button(page)).to_have_attribute("aria-pressed", "true")
    expect(table).to_have_attribute("data-editing", "true")
    expect(page.get_by_test_id("shift-table-editing")).to_contain_text("Editing the table")
    expect(table.get_by_role("button", name="brake_A engaged in 1", exact=True)).to_have_attribute(
        "aria-pressed", "true"
    )
    expect(table.get_by_role("button", name="brake_A engaged in 1", exact=True)).to_have_text("●")
    tick = table.get_by_role("button", name="clutch_D engaged in 1", exact=True)
    expect(tick).to_have_attribute("aria-pressed", "false")
    tick.click()
    expect(tick).to_have_attribute("aria-pressed", "true")
    expect(tick).to_have_text("●")
    assert ed.autosaved(page)["shift_table"]["modes"][0]["engaged"] == ["brake_A", "brake_B", "clutch_C", "clutch_D"]
    expect(page.get_by_test_id("shift-table-stale")).to_contain_text("The table changed")
    # by keyboard too: Space on the focused cell
    tick.focus()
    page.keyboard.press("Space")
    expect(tick).to_have_attribute("aria-pressed", "false")
    assert ed.autosaved(page)["shift_table"]["modes"][0]["engaged"] == ["brake_A", "brake_B", "clutch_C"]
    # the drawing was not touched by the edits: still in 1st gear
    assert engaged(page) == ["brake_A", "brake_B", "clutch_C"]
    edit_button(page).click()
    expect(edit_button(page)).to_have_attribute("aria-pressed", "false")
    expect(page.get_by_test_id("shift-table-editing")).to_have_count(0)
    expect(table.locator("td.gs-shift__cell button")).to_have_count(0)

    # every combination of the five clutches
    page.get_by_role("button", name="Find all gears", exact=True).click()
    found = page.get_by_role("table", name="Gears found", exact=True)
    expect(found.locator("tbody tr")).to_have_count(32)
    expect(page.get_by_test_id("found-gears")).to_contain_text("Every combination (32): 9 gears")
    expect(row(found, "1").get_by_text("in the table as 1")).to_be_visible()

    # applying 3rd gear: the drawing's clutches follow, the model is computed; one undo step back
    cell(table, "3", "ratio").click()
    expect(row(table, "3")).to_have_attribute("aria-current", "true")
    expect(page.get_by_test_id("shift-model-status")).to_contain_text(
        "The model of the drawing is computed", timeout=60_000
    )
    assert engaged(page) == ["brake_B", "clutch_C", "clutch_E"]
    # the analysis stays valid: it does not depend on the clutches' own flags
    expect(page.get_by_test_id("shift-table-stale")).to_have_count(0)
    expect(cell(table, "3", "ratio")).to_have_text("2.1039")

    page.get_by_role("button", name="Undo", exact=True).click()
    expect(row(table, "1")).to_have_attribute("aria-current", "true")
    assert engaged(page) == ["brake_A", "brake_B", "clutch_C"]

    # Enter on a row applies it too
    row(table, "R").focus()
    page.keyboard.press("Enter")
    expect(row(table, "R")).to_have_attribute("aria-current", "true")
    assert engaged(page) == ["brake_A", "brake_B", "clutch_D"]

    page.set_viewport_size({"width": 1920, "height": 1080})
    expect(table).to_be_visible()
    screenshot(page, "shift_table_1920x1080.png")


def test_a_click_on_a_cell_applies_its_row_and_edits_only_in_edit_mode(page: Page) -> None:
    """Issue 18: a click on a ●/○ cell used to edit a published table while the rest of the row applied it."""
    page.set_viewport_size({"width": 1280, "height": 720})
    ed.load_preset(page, "eight_speed_automatic")
    page.get_by_role("tab", name="Shift table").click()
    table = shift_table(page)
    expect(cell(table, "3", "ratio")).to_have_text(RATIOS["3"])  # analyzed by itself
    published = ed.autosaved(page)["shift_table"]

    # outside edit mode a click on an open cell of 3rd gear applies 3rd gear, the table unchanged
    element_cell(table, "3", "brake_A").click()
    expect(row(table, "3")).to_have_attribute("aria-current", "true")
    assert engaged(page) == ["brake_B", "clutch_C", "clutch_E"]
    expect(page.get_by_test_id("shift-model-status")).to_contain_text(
        "The model of the drawing is computed", timeout=60_000
    )
    assert ed.autosaved(page)["shift_table"] == published
    expect(element_cell(table, "3", "brake_A")).to_have_text("○")
    # an engaged cell the same way (5th gear)
    element_cell(table, "5", "clutch_C").click()
    expect(row(table, "5")).to_have_attribute("aria-current", "true")
    assert ed.autosaved(page)["shift_table"] == published
    expect(page.get_by_test_id("shift-table-stale")).to_have_count(0)

    # in edit mode a cell edits the gear and does not apply it; the rest of a row still applies it
    edit_button(page).click()
    table.get_by_role("button", name="brake_A engaged in 3", exact=True).click()
    expect(table.get_by_role("button", name="brake_A engaged in 3", exact=True)).to_have_attribute(
        "aria-pressed", "true"
    )
    modes = ed.autosaved(page)["shift_table"]["modes"]
    assert modes[2] == {"name": "3", "engaged": ["brake_A", "brake_B", "clutch_C", "clutch_E"]}
    expect(row(table, "5")).to_have_attribute("aria-current", "true")  # the drawing stays in 5th
    screenshot(page, "shift_table_edit_mode_1280x720.png")
    page.get_by_role("button", name="Undo", exact=True).click()
    assert ed.autosaved(page)["shift_table"] == published
    cell(table, "2", "ratio").click()
    expect(row(table, "2")).to_have_attribute("aria-current", "true")
    assert ed.autosaved(page)["shift_table"] == published


def test_shift_table_edits_and_problems(page: Page) -> None:
    page.set_viewport_size({"width": 1280, "height": 720})
    ed.load_preset(page, "eight_speed_automatic")
    page.get_by_role("tab", name="Shift table").click()
    table = shift_table(page)
    expect(table.locator("tbody tr")).to_have_count(9)

    # a new gear, named uniquely (Add gear turns edit mode on: its cells are to be ticked)
    page.get_by_role("button", name="Add gear", exact=True).click()
    expect(row(table, "9")).to_have_count(1)
    expect(edit_button(page)).to_have_attribute("aria-pressed", "true")
    name = table.get_by_role("textbox", name="Name of gear 9", exact=True)
    name.fill("R")
    expect(name).to_have_attribute("aria-invalid", "true")
    expect(row(table, "9").get_by_role("alert")).to_have_text('Another gear is called "R".')
    name.fill("N")
    expect(row(table, "N")).to_have_count(1)
    assert [m["name"] for m in ed.autosaved(page)["shift_table"]["modes"]][-1] == "N"
    table.get_by_role("button", name="clutch_C engaged in N", exact=True).click()
    assert ed.autosaved(page)["shift_table"]["modes"][-1] == {"name": "N", "engaged": ["clutch_C"]}
    table.get_by_role("button", name="Delete gear N", exact=True).click()
    expect(table.locator("tbody tr")).to_have_count(9)

    # a bad table: the service's diagnostics (paths /shift_table/...) in Problems and for Analyze
    page.get_by_role("combobox", name="Output shaft").select_option("input")
    problems = page.get_by_role("list", name="Problem list")
    problem = problems.locator('li[data-code="same_shaft_twice"]')
    expect(problem).to_contain_text("input and output are both 'input'")
    page.get_by_role("tab", name="State space").click()
    problem.get_by_role("button").click()
    expect(page.get_by_role("tab", name="Shift table")).to_have_attribute("aria-selected", "true")
    page.get_by_role("button", name="Analyze", exact=True).click()
    error = page.get_by_test_id("shift-table-error")
    expect(error).to_contain_text("The shift table could not be analyzed")
    expect(error.locator('li[data-code="same_shaft_twice"]')).to_have_count(1)
    screenshot(page, "shift_table_problems_1280x720.png")

    page.get_by_role("button", name="Undo", exact=True).click()
    expect(page.get_by_role("combobox", name="Output shaft")).to_have_value("output")
    expect(problems.locator('li[data-code="same_shaft_twice"]')).to_have_count(0)
    expect(page.get_by_text("The drawing or the table changed since this error")).to_be_visible()


# The published ratios of every preset with a shift table, as the editor shows them (4 decimals; the sources are in
# each preset's description, tests/test_presets_shift_tables.py checks them against the engine).
PRESET_RATIOS = {
    "simpson_three_speed": {"1": "2.4795", "2": "1.4795", "3": "1.0000", "R": "-2.0857"},
    "ravigneaux": {"1": "2.4000", "2": "1.4667", "3": "1.0000", "4": "0.6667", "R": "-2.0000"},
    "ten_speed_automatic": {
        "1": "4.6957",
        "2": "2.9851",
        "3": "2.1462",
        "4": "1.7690",
        "5": "1.5201",
        "6": "1.2751",
        "7": "1.0000",
        "8": "0.8536",
        "9": "0.6892",
        "10": "0.6357",
        "R": "-4.8661",
    },
}


def test_every_preset_shows_its_published_ratios(page: Page) -> None:
    page.set_viewport_size({"width": 1280, "height": 720})
    for preset, ratios in PRESET_RATIOS.items():
        ed.load_preset(page, preset)
        page.get_by_role("tab", name="Shift table").click()
        table = shift_table(page)
        expect(table.locator("tbody tr")).to_have_count(len(ratios))
        # analyzed by itself when the tab opens (no Analyze needed)
        for gear, ratio in ratios.items():
            expect(cell(table, gear, "ratio")).to_have_text(ratio)
            expect(cell(table, gear, "status")).to_have_text("gear (reverse)" if gear == "R" else "gear")
        # the drawing's own engagement in detail: its element torques and slip speeds
        details = page.get_by_test_id("gear-details")
        expect(details).to_be_visible()
        expect(details.get_by_test_id("gear-torques")).to_contain_text("output: -")
    screenshot(page, "shift_table_ten_speed_1280x720.png")
    page.get_by_role("button", name="Full height", exact=True).click()
    expect(page.get_by_test_id("gear-details")).to_be_in_viewport()
    screenshot(page, "shift_table_ten_speed_full_height_1280x720.png")


def test_the_power_split_mode_shows_its_lever_relation(page: Page) -> None:
    page.set_viewport_size({"width": 1280, "height": 720})
    ed.load_preset(page, "ths_ii_power_split")
    page.get_by_role("tab", name="Shift table").click()
    table = shift_table(page)
    expect(table.locator("tbody tr")).to_have_count(1)
    page.get_by_role("button", name="Analyze", exact=True).click()
    expect(cell(table, "Power split", "status")).to_have_text("multi-DOF")
    expect(cell(table, "Power split", "ratio")).to_have_text("—")
    speeds = page.get_by_test_id("gear-speeds")
    # (z_S + z_R) w_carrier = z_S w_sun + z_R w_ring: MG1 = 3.6 engine - 2.6 ring, the ring 4235/1296 x the output
    expect(speeds).to_contain_text("= 3.6000 engine − 8.4961 output")
    # the further shafts reported come from the table's shafts: MG2 taken away and added again
    chooser = page.get_by_test_id("shift-shafts")
    expect(chooser.locator("summary")).to_contain_text("Also report mg1, mg2")
    chooser.locator("summary").click()
    chooser.get_by_role("checkbox", name=re.compile(r"^mg2")).uncheck()
    assert ed.autosaved(page)["shift_table"]["shafts"] == ["mg1"]
    expect(speeds).not_to_contain_text("mg2 =")  # analyzed again by itself
    chooser.get_by_role("checkbox", name=re.compile(r"^mg2")).check()
    assert ed.autosaved(page)["shift_table"]["shafts"] == ["mg1", "mg2"]
    screenshot(page, "shift_table_shafts_1280x720.png")
    chooser.locator("summary").click()
    expect(page.get_by_test_id("gear-torques")).to_contain_text("-0.2778")  # MG1 reacts 30/108 of the engine torque
    screenshot(page, "shift_table_power_split_1280x720.png")
