"""Unsaved work is never replaced without asking; an unreadable autosave is kept aside and reported."""

from __future__ import annotations

import json
from pathlib import Path

from playwright.sync_api import Browser, Page, expect

from tests.e2e import editor as ed
from tests.e2e.editor import ARTIFACTS
from tests.live import Server

UNREADABLE_PREFIX = "gearspace.editor.unreadable."


def test_presets_and_new_ask_before_replacing_unsaved_work(page: Page) -> None:
    ed.drop(page, "rigid_shaft", 300, 200)
    ed.drop(page, "rigid_shaft", 500, 200)
    expect(page.get_by_test_id("unsaved")).to_be_visible()
    drawn = ed.autosaved(page)
    dialog = page.get_by_role("dialog", name="Replace the drawing?")

    page.get_by_role("combobox", name="Load preset").select_option("paper_fig3")
    expect(dialog).to_be_visible()
    expect(dialog).to_contain_text("not saved to a file")
    expect(dialog).to_contain_text("the preset")
    expect(dialog.get_by_role("button", name="Keep editing")).to_be_focused()
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "replace_dialog.png"))
    dialog.get_by_role("button", name="Keep editing").click()
    expect(dialog).to_be_hidden()
    assert ed.node_ids(page) == ["shaft1", "shaft2"]

    # Escape keeps the drawing too
    page.get_by_role("button", name="New", exact=True).click()
    expect(dialog).to_be_visible()
    page.keyboard.press("Escape")
    expect(dialog).to_be_hidden()
    assert ed.autosaved(page) == drawn

    page.get_by_role("button", name="New", exact=True).click()
    dialog.get_by_role("button", name="Replace", exact=True).click()
    expect(ed.nodes(page)).to_have_count(0)
    expect(page.get_by_test_id("unsaved")).to_have_count(0)
    # Undo brings the drawing back, and it is unsaved work again
    page.get_by_role("button", name="Undo", exact=True).click()
    expect(ed.nodes(page)).to_have_count(2)
    expect(page.get_by_test_id("unsaved")).to_be_visible()

    # the preset, after saving the drawing first
    page.get_by_role("combobox", name="Load preset").select_option("paper_fig3")
    with page.expect_download() as info:
        dialog.get_by_role("button", name="Save, then replace").click()
    saved = json.loads(Path(info.value.path()).read_text(encoding="utf-8"))
    assert [c["id"] for c in saved["components"]] == ["shaft1", "shaft2"]
    expect(ed.nodes(page)).to_have_count(len(ed.example("paper_fig3")["components"]))
    expect(page.get_by_test_id("unsaved")).to_have_count(0)
    # a preset just loaded is replaced without a question
    ed.load_preset(page, "simple_planetary")
    expect(dialog).to_be_hidden()
    expect(ed.nodes(page)).to_have_count(len(ed.example("simple_planetary")["components"]))


def test_a_saved_drawing_is_replaced_without_asking(page: Page, tmp_path: Path) -> None:
    ed.drop(page, "rigid_shaft", 300, 200)
    ed.save(page, tmp_path / "one.json")
    expect(page.get_by_test_id("unsaved")).to_have_count(0)
    page.get_by_role("button", name="New", exact=True).click()
    expect(ed.nodes(page)).to_have_count(0)
    expect(page.get_by_role("dialog")).to_have_count(0)


def test_an_unreadable_autosave_is_kept_aside_and_offered(browser: Browser, server: Server) -> None:
    broken = '{"schema_version": 1, "components": [{"id": "w1", "type": "rigid_sh'
    context = browser.new_context(viewport={"width": 1600, "height": 1000}, accept_downloads=True)
    context.add_init_script(
        f"if (!sessionStorage.getItem('seeded')) {{ sessionStorage.setItem('seeded', '1'); "
        f"localStorage.setItem('gearspace.editor.document', {json.dumps(broken)}); }}"
    )
    page = context.new_page()
    page.goto(server.base_url + "/")
    message = page.get_by_test_id("message")
    expect(message).to_contain_text("The autosaved drawing could not be read")
    expect(message).to_contain_text("kept aside")
    aside = page.evaluate(
        f"Object.keys(localStorage).filter((k) => k.startsWith({json.dumps(UNREADABLE_PREFIX)}))"
        ".map((k) => localStorage.getItem(k))"
    )
    assert aside == [broken]
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "unreadable_autosave.png"))
    with page.expect_download() as info:
        message.get_by_role("button", name="Download it").click()
    assert Path(info.value.path()).read_text(encoding="utf-8") == broken
    # drawing on replaces the autosave, never the copy aside; a reload finds both
    ed.drop(page, "rigid_shaft", 300, 200)
    page.reload()
    expect(ed.nodes(page)).to_have_count(1)
    expect(page.get_by_test_id("message")).to_have_count(0)
    assert (
        page.evaluate(f"Object.keys(localStorage).filter((k) => k.startsWith({json.dumps(UNREADABLE_PREFIX)})).length")
        == 1
    )
    context.close()
