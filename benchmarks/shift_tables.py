"""The transmission analysis of the shipped presets: analyze_modes, and the /modes answer as a worker makes it."""

from __future__ import annotations

import copy
import multiprocessing
import time
from typing import Any

from sympy.core.cache import clear_cache
from tests.cases import example

import gearspace
from benchmarks.reporting import human_bytes, human_time

MODES_CASES: tuple[tuple[str, str, dict[str, Any]], ...] = (
    ("eight_speed_automatic", "table (9 modes)", {}),
    ("eight_speed_automatic", "all 32 combinations", {"enumerate": True}),
    ("eight_speed_automatic", "all 32 combinations with models", {"enumerate": True, "models": True}),
    ("ten_speed_automatic", "table (11 modes)", {}),
    ("ten_speed_automatic", "all 64 combinations with models", {"enumerate": True, "models": True}),
)


def modes_child(preset: str, options: dict[str, Any], conn: Any) -> None:
    """In a fresh process warmed up like a worker: analyze_modes, and the whole answer (jobs.run: analysis,
    to_dict, JSON), each best of 3."""
    from gearspace.api import jobs

    jobs.warm_up(None)
    doc = example(preset)
    analyze = answer = float("inf")
    size = n_modes = 0
    for _ in range(3):
        clear_cache()
        start = time.perf_counter()
        analysis = gearspace.analyze_modes(copy.deepcopy(doc), **options)
        analyze = min(analyze, time.perf_counter() - start)
        n_modes = len(analysis.modes)
        clear_cache()
        start = time.perf_counter()
        body = jobs.run("modes", {"document": copy.deepcopy(doc), **options})["modes"]
        answer = min(answer, time.perf_counter() - start)
        size = len(body)
    conn.send((analyze, answer, size, n_modes))


def run_modes() -> list[tuple[str, str, float, float, int, int]]:
    context = multiprocessing.get_context("spawn")
    out = []
    for preset, label, options in MODES_CASES:
        parent, child = context.Pipe()
        process = context.Process(target=modes_child, args=(preset, options, child))
        process.start()
        analyze, answer, size, n_modes = parent.recv() if parent.poll(600) else (float("nan"),) * 2 + (0, 0)
        process.join(timeout=10)
        print(f"{preset}, {label}: {human_time(analyze)}, answer {human_time(answer)}, {human_bytes(size)}", flush=True)
        out.append((preset, label, analyze, answer, size, n_modes))
    return out


def modes_section(rows: list[tuple[str, str, float, float, int, int]]) -> list[str]:
    lines = [
        "## Transmission analysis (`analyze_modes`, and the `/api/v1/modes` answer as a worker makes it)",
        "",
        "Each case in a fresh process warmed up like a service worker, best of 3 (sympy's cache cleared before each "
        "run): `analyze_modes` alone, and `jobs.run('modes')` (the analysis, `to_dict` and the JSON bytes); models "
        "are numeric. The presets' teeth are symbols with values, so every ratio, speed, slip and torque is "
        "computed exactly and as a rational function of the teeth.",
        "",
        "| preset | modes | analyze_modes | whole answer | answer size |",
        "| --- | --- | ---: | ---: | ---: |",
    ]
    for preset, label, analyze, answer, size, _ in rows:
        lines.append(f"| {preset} | {label} | {human_time(analyze)} | {human_time(answer)} | {human_bytes(size)} |")
    return lines
