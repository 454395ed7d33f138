"""How long the editor takes to open a drawing without a layout: a numeric chain of N shafts (issue 17).

    python benchmarks/editor_open.py                     # N = 200 and 1,000 (make bench-editor)
    python benchmarks/editor_open.py --sizes 100,200,400,1000 --runs 3

Starts the service serving the built editor (``frontend/dist``: ``make editor``) and drives Debian's Chromium
headless through Playwright, as the end-to-end tests do (tests/e2e/conftest.py). For each N it opens
tests/cases.py's ``chain(N)`` (N rigid shafts joined alternately by flexible shafts and spur gears, a torque input on
the first shaft, a speed sensor on the last, numeric, no layout) through the Open file input of a fresh page (so
the layout engine, ELK, is loaded on first use each time, as for a user who opens one file), and times it in the
page's clock:

- open: from the file input's change event until the automatic layout starts (reading and checking the file);
- layout: the automatic layout (the editor's performance measure ``gearspace:layout``, model/layout.ts);
- draw: from the layout's end until every component's node is drawn and measured (xyflow hides a node until it has
  measured it), every wire is drawn and the editor says "Opened ...";
- total: open + layout + draw, against the target (10 s, issue 17).

Also the CPU time that the browser's processes spent meanwhile and the load average: a busy machine stretches the
wall-clock times, the CPU time much less. With ``--runs`` above 1, the run with the shortest total is shown.
Prints a Markdown table and writes it to ``benchmarks/results/editor_open.md``. Exits 0 whatever the verdicts (it
is a report); 1 when the editor is not built or the service does not start.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import platform
import signal
import sys
import threading
import time
import traceback
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

# The chain and the service are the tests' (tests/cases.py, tests/live.py): from the repository's top.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import pytest
from playwright.sync_api import Browser, FilePayload, ViewportSize, sync_playwright
from playwright.sync_api import Error as PlaywrightError
from tests.cases import chain
from tests.e2e.conftest import CHROMIUM_ARGS, EDITOR, chromium_path
from tests.live import running_server

RESULTS = Path(__file__).resolve().parent / "results" / "editor_open.md"
SIZES = (200, 1000)
TARGET = 10.0  # s, open + layout + draw (issue 17)
LIMIT = 120.0  # s: an open that takes longer is reported as not finished
VIEWPORT: ViewportSize = {"width": 1600, "height": 1000}  # the end-to-end tests' window

# Set before the file is handed over: the moment the editor gets it (capture phase: before React's handler).
MARK_OPEN_JS = """() => {
    window.__gsOpenedAt = undefined;
    window.addEventListener('change', () => { window.__gsOpenedAt = performance.now(); }, { capture: true, once: true });
}"""

# The moment everything is drawn, or false (polled every animation frame).
DRAWN_JS = """([components, wires, name]) => {
    const canvas = document.querySelector('[data-testid="canvas"]');
    const nodes = canvas ? canvas.querySelectorAll('.react-flow__node') : [];
    if (nodes.length !== components) return false;
    for (const node of nodes) if (node.style.visibility === 'hidden') return false;
    if (canvas.querySelectorAll('.react-flow__edge').length !== wires) return false;
    const message = document.querySelector('[data-testid="message"]');
    if (!message || !message.textContent.includes(`Opened ${name}.`)) return false;
    return performance.now();
}"""

LAYOUT_JS = """() => performance.getEntriesByName('gearspace:layout', 'measure')
    .map((m) => ({ start: m.startTime, duration: m.duration, runs: m.detail ? m.detail.runs : null }))"""


@dataclass
class Row:
    n: int
    components: int
    open: float | None  # s
    layout: float | None  # s
    draw: float | None  # s
    total: float | None  # s; None: not finished within the limit
    cpu: float | None  # s, the browser's processes
    elk_runs: int | None
    load: float | None  # 1-minute load average before the run

    @property
    def verdict(self) -> str:
        return "PASS" if self.total is not None and self.total <= TARGET else "FAIL"


def wires(doc: dict[str, Any]) -> int:
    """The wires the editor draws for a chain: one per connected port (every port of chain(n) is connected)."""
    count = 0
    for c in doc["components"]:
        for value in c.get("ports", {}).values():
            count += isinstance(value, str)
    return count


def browser_processes() -> list[tuple[int, bytes, float]] | None:
    """This process's descendants whose command line names Chromium: pid, command line, CPU seconds; None off Linux."""
    proc = Path("/proc")
    if not proc.is_dir():
        return None
    parents: dict[int, int] = {}
    found: dict[int, tuple[bytes, float]] = {}
    ticks = os.sysconf("SC_CLK_TCK")
    for entry in proc.iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            cmdline = (entry / "cmdline").read_bytes()
        except (OSError, IndexError):
            continue  # ended meanwhile
        parents[int(entry.name)] = int(fields[1])
        if b"chrom" in cmdline:
            found[int(entry.name)] = (cmdline, (int(fields[11]) + int(fields[12])) / ticks)
    me = os.getpid()
    out = []
    for pid, (cmdline, seconds) in found.items():
        ancestor = parents.get(pid)
        while ancestor is not None and ancestor not in (me, 0, 1):
            ancestor = parents.get(ancestor)
        if ancestor == me:
            out.append((pid, cmdline, seconds))
    return out


def browser_cpu() -> float | None:
    """CPU seconds (user + system) that the browser's processes have spent."""
    processes = browser_processes()
    return None if processes is None else sum(seconds for _, _, seconds in processes)


def end_renderers() -> None:
    """Kill the browser's page processes (a page still busy after the limit)."""
    for pid, cmdline, _ in browser_processes() or []:
        if b"--type=renderer" in cmdline:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)


def load_average() -> float | None:
    try:
        return os.getloadavg()[0]
    except OSError:
        return None


def open_once(browser: Browser, base_url: str, n: int, limit: float = LIMIT) -> Row:
    """Open chain(n) in a fresh page and time it; not finished after `limit` seconds, the page is ended."""
    doc = chain(n, symbolic=False)
    name = f"chain{n}.json"
    context = browser.new_context(viewport=VIEWPORT)
    try:
        page = context.new_page()
        page.goto(base_url + "/")
        page.get_by_test_id("open-file").wait_for(state="attached")
        page.evaluate(MARK_OPEN_JS)
        load = load_average()
        cpu_before = browser_cpu()
        payload: FilePayload = {"name": name, "mimeType": "application/json", "buffer": json.dumps(doc).encode()}
        page.get_by_test_id("open-file").set_input_files(files=[payload])
        drawn: float | None
        # Playwright's own time-out waits for a page that is busy for minutes in one task: a watchdog ends it
        watchdog = threading.Timer(limit, end_renderers)
        watchdog.start()
        try:
            handle = page.wait_for_function(
                DRAWN_JS, arg=[len(doc["components"]), wires(doc), name], polling="raf", timeout=limit * 1000
            )
            drawn = float(handle.json_value())
        except PlaywrightError:  # timed out, or the page ended by the watchdog
            drawn = None
        finally:
            watchdog.cancel()
        if drawn is None:  # (the page's CPU time went with it)
            end_renderers()
            return Row(n, len(doc["components"]), None, None, None, None, None, None, load)
        cpu_after = browser_cpu()
        cpu = cpu_after - cpu_before if cpu_before is not None and cpu_after is not None else None
        opened_at = page.evaluate("() => window.__gsOpenedAt")
        layouts = page.evaluate(LAYOUT_JS)
        layout = layouts[-1] if layouts else None
        total = (drawn - opened_at) / 1000 if opened_at is not None else None
        row = Row(n, len(doc["components"]), None, None, None, total, cpu, None, load)
        if layout is not None and opened_at is not None:
            row.open = (layout["start"] - opened_at) / 1000
            row.layout = layout["duration"] / 1000
            row.elk_runs = layout["runs"]
            row.draw = (drawn - layout["start"] - layout["duration"]) / 1000
        return row
    finally:
        context.close()


def seconds(value: float | None, unfinished: str = "-") -> str:
    return unfinished if value is None else f"{value:.2f} s"


def table(rows: list[Row], chromium: str, limit: float = LIMIT) -> list[str]:
    cpus = os.cpu_count()
    lines = [
        f"Editor, opening a layout-less numeric chain (`make bench-editor`, {datetime.now(UTC):%Y-%m-%d}, "
        f"Chromium {chromium} headless, {cpus} CPUs, {platform.machine()}; a fresh page per run, ELK loaded on "
        f"first use; target: open + layout + draw <= {TARGET:g} s):",
        "",
        "| drawing | components | open | layout (ELK runs) | draw | total | browser CPU | load | verdict |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |",
    ]
    for r in rows:
        layout = seconds(r.layout) + (f" ({r.elk_runs})" if r.elk_runs is not None else "")
        load = "-" if r.load is None else f"{r.load:.1f}"
        lines.append(
            f"| chain of {r.n:,} shafts | {r.components:,} | {seconds(r.open)} | {layout} | {seconds(r.draw)} | "
            f"{seconds(r.total, f'> {limit:g} s')} | {seconds(r.cpu)} | {load} | **{r.verdict}** |"
        )
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0] if __doc__ else None)
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)), help="shafts per chain, comma-separated")
    parser.add_argument("--runs", type=int, default=1, help="runs per size; the shortest total is shown")
    parser.add_argument("--limit", type=float, default=LIMIT, help="seconds after which an open counts as not finished")
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
    if not (EDITOR / "index.html").is_file():
        print(f"The editor is not built ({EDITOR}): run `make editor`.", file=sys.stderr)
        return 1
    settings = {"GEARSPACE_WORKERS": "1", "GEARSPACE_EDITOR_DIR": str(EDITOR), "GEARSPACE_LOG_LEVEL": "warning"}
    rows: list[Row] = []
    try:
        with running_server(settings) as live, sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=chromium_path(), headless=True, args=CHROMIUM_ARGS)
            try:
                for n in sizes:
                    runs = []
                    for _ in range(max(1, args.runs)):
                        started = time.monotonic()
                        runs.append(open_once(browser, live.base_url, n, args.limit))
                        r = runs[-1]
                        print(
                            f"chain of {n:,} shafts: total {seconds(r.total, 'not finished')}, layout "
                            f"{seconds(r.layout)}, draw {seconds(r.draw)} ({time.monotonic() - started:.1f} s)",
                            flush=True,
                        )
                    rows.append(min(runs, key=lambda r: r.total if r.total is not None else float("inf")))
                chromium = browser.version
            finally:
                browser.close()
    except (Exception, pytest.fail.Exception) as error:  # the service or the browser did not start
        traceback.print_exc()
        print(f"The benchmark could not run: {error}", file=sys.stderr)
        return 1
    lines = table(rows, chromium, args.limit)
    print("\n".join(lines))
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
