"""Scenarios 4 to 6: Open refuses broken files, Save and Open round-trip, autosave survives a reload."""

from __future__ import annotations

import json
from pathlib import Path

import httpx
from playwright.sync_api import FilePayload, Page, expect

from tests.e2e import editor as ed
from tests.live import Server

# (file name, content, the reason the message gives)
BROKEN: list[tuple[str, bytes, str]] = [
    ("notes.json", b"{ this is not JSON", "The file is not valid JSON"),
    (
        "config.json",
        json.dumps({"name": "my settings", "colours": ["red"]}).encode(),
        'This is not a Gearspace topology: "schema_version" is missing',
    ),
    ("list.json", b"[1, 2, 3]", "This is not a Gearspace topology: expected a JSON object"),
    (
        "bad_component.json",
        json.dumps({"schema_version": 1, "components": [{"id": "w1", "type": "warp_drive"}]}).encode(),
        '"w1" has an unknown type "warp_drive"',
    ),
    (
        "from_the_future.json",
        json.dumps({"schema_version": 2, "components": []}).encode(),
        "The document was written by a newer version of Gearspace (schema_version 2)",
    ),
]


def test_open_refuses_broken_files_and_keeps_the_drawing(page: Page) -> None:
    ed.load_preset(page, "simple_planetary")
    before_nodes = ed.node_ids(page)
    before_edges = ed.edge_ids(page)
    before_doc = ed.autosaved(page)
    assert len(before_nodes) > 3 and before_edges
    message = page.get_by_test_id("message")
    opener = page.get_by_test_id("open-file")
    for name, content, reason in BROKEN:
        opener.set_input_files(files=[FilePayload(name=name, mimeType="application/json", buffer=content)])
        expect(message).to_be_visible()
        expect(message).to_have_attribute("role", "alert")
        expect(message).to_contain_text(f"{name} was not opened: {reason}")
        expect(message).to_contain_text("The current drawing is unchanged.")
        assert ed.node_ids(page) == before_nodes
        assert ed.edge_ids(page) == before_edges
        assert ed.autosaved(page) == before_doc
        message.get_by_role("button", name="Dismiss").click()
        expect(message).to_have_count(0)
    # Still the preset's drawing, still fine.
    assert ed.wait_checked(page) == "No problems found: ready to compute."
    opener.set_input_files(files=[FilePayload(name="notes.json", mimeType="application/json", buffer=b"nope")])
    expect(message).to_contain_text("notes.json was not opened")  # the end picture: the refusal


def test_save_then_open_gives_the_same_document(page: Page, server: Server, tmp_path: Path) -> None:
    preset = httpx.get(f"{server.base_url}/api/v1/presets/paper_fig3").json()
    ed.load_preset(page, "paper_fig3")
    first = ed.save(page, tmp_path / "first.json")
    assert first == preset  # the editor writes back exactly what it read (layout and texts included)
    assert list(first) == list(preset)  # in the schema's key order

    page.get_by_role("button", name="New", exact=True).click()
    expect(ed.nodes(page)).to_have_count(0)
    expect(page.get_by_role("button", name="Load the paper example (Fig. 3)")).to_be_visible()
    assert ed.autosaved(page)["components"] == []

    page.get_by_test_id("open-file").set_input_files(tmp_path / "first.json")
    expect(page.get_by_test_id("message")).to_have_text("Opened first.json.Dismiss")
    expect(ed.nodes(page)).to_have_count(len(preset["components"]))
    assert ed.node_ids(page) == sorted(c["id"] for c in preset["components"])
    second = ed.save(page, tmp_path / "second.json")
    assert second == first
    assert second["components"] == preset["components"]
    assert second["state_priority"] == preset["state_priority"] == ["w1", "w4", "w5"]
    assert (tmp_path / "second.json").read_text(encoding="utf-8") == (tmp_path / "first.json").read_text(
        encoding="utf-8"
    )
    assert ed.wait_checked(page) == "No problems found: ready to compute."


def test_reload_restores_the_autosaved_drawing(page: Page) -> None:
    ed.load_preset(page, "paper_fig3")
    ed.select_node(page, "w2")
    ed.inspector(page).get_by_role("textbox", name="Label", exact=True).fill("Output shaft, renamed")
    ed.select_node(page, "fs")
    ed.set_value(page, "Stiffness", 4321)
    expect(page.get_by_role("group", name="Rigid shaft w2: Output shaft, renamed")).to_be_visible()
    before_nodes = ed.node_ids(page)
    before_edges = ed.edge_ids(page)
    doc = ed.autosaved(page)
    assert ed.component(doc, "w2")["label"] == "Output shaft, renamed"
    assert ed.component(doc, "fs")["stiffness"] == {"symbol": "k", "value": 4321}

    page.reload()
    expect(ed.nodes(page)).to_have_count(len(before_nodes))
    ed.assert_all_in_view(page)  # the restored drawing is fitted into the view, all of it
    assert ed.node_ids(page) == before_nodes
    expect(page.locator(".react-flow__edge")).to_have_count(len(before_edges))
    assert ed.edge_ids(page) == before_edges
    expect(page.get_by_role("group", name="Rigid shaft w2: Output shaft, renamed")).to_be_visible()
    expect(page.get_by_test_id("node-w2")).to_contain_text("Output shaft, renamed")
    ed.select_node(page, "fs")
    expect(ed.inspector(page).get_by_role("textbox", name="Stiffness value", exact=True)).to_have_value("4321")
    ed.select_node(page, "w2")
    expect(ed.inspector(page).get_by_role("textbox", name="Label", exact=True)).to_have_value("Output shaft, renamed")
    assert ed.autosaved(page)["components"] == doc["components"]
