"""End-to-end fixtures: the real service (serving the built editor) and a headless Chromium.

Chromium is Debian's (``/usr/bin/chromium``, or ``GEARSPACE_CHROMIUM``); Playwright only drives it
(no browser download). Every scenario leaves a screenshot in ``test-artifacts/e2e/``.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
from playwright.sync_api import Browser, Page, sync_playwright

from tests.e2e.editor import ARTIFACTS
from tests.live import ROOT, Server, running_server

# The built editor; GEARSPACE_E2E_EDITOR points the scenarios at another build.
EDITOR = Path(os.environ.get("GEARSPACE_E2E_EDITOR") or ROOT / "frontend" / "dist")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def chromium_path() -> str:
    path = os.environ.get("GEARSPACE_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(path).exists():
        pytest.fail("Chromium is missing: `make test` installs Debian's chromium (apt-get install chromium).")
    return path


@pytest.fixture(scope="session")
def server() -> Iterator[Server]:
    if not (EDITOR / "index.html").is_file():
        pytest.fail("The editor is not built: run `make editor` (make test does).")
    settings = {
        "GEARSPACE_WORKERS": "2",
        "GEARSPACE_EDITOR_DIR": str(EDITOR),
        "GEARSPACE_LOG_LEVEL": "warning",
        # the 8-speed with every clutch slipping, expanded (test_large_results), took ~20 s of
        # symbolic work on a busy 2-core machine before issue 7: the default 30 s is too close
        "GEARSPACE_TIMEOUT_SECONDS": "120",
    }
    with running_server(settings) as live:
        yield live


@pytest.fixture(scope="session")
def browser() -> Iterator[Browser]:
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=chromium_path(), headless=True, args=CHROMIUM_ARGS)
        yield browser
        browser.close()


@pytest.fixture
def page(browser: Browser, server: Server, request: pytest.FixtureRequest) -> Iterator[Page]:
    """A fresh browser context (empty local storage) on the editor; a screenshot of the end state."""
    context = browser.new_context(viewport={"width": 1600, "height": 1000}, accept_downloads=True)
    context.grant_permissions(["clipboard-read", "clipboard-write"])
    page = context.new_page()
    page.set_default_timeout(15_000)
    page.goto(server.base_url + "/")
    yield page
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / f"{request.node.name}.png"), full_page=True)
    context.close()


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Every end-to-end scenario needs Chromium (and the built editor): marked ``tools``, like the Octave and
    pdfLaTeX tests (``make quick`` leaves them out). A conftest's hook sees every item of the run: only ours."""
    here = Path(__file__).parent
    for item in items:
        if item.path.is_relative_to(here):
            item.add_marker(pytest.mark.tools)
