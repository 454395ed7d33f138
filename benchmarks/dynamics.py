"""The dynamic analysis (/api/v1/analysis) of three presets against the numpy/scipy floor; target (h)."""

from __future__ import annotations

import copy
import multiprocessing
import time
from dataclasses import replace
from typing import Any

from tests.cases import example

import gearspace
from benchmarks.reporting import human_bytes, human_time

# The dynamic analysis: modes + Bode with 500 points + a 10 s step of 1,000 samples, against the numpy/scipy floor.
ANALYSIS_CASES = ("paper_fig3", "eight_speed_automatic", "ten_speed_automatic")
ANALYSIS_REQUEST = {
    "frequency_response": {"points": 500},
    "time_response": {"kind": "step", "t_end": 10, "points": 1000},
}
ANALYSIS_TARGET = 5.0  # the analysis at most this many times the floor


def analysis_child(preset: str, conn: Any) -> None:
    """In a fresh process warmed up like a worker, best of 5 each: the whole answer (jobs.run: build_model, the
    analysis, JSON), the analysis of a built model, and the floor: numpy's eig, one batched solve of the 500
    frequencies and scipy.signal.lsim of the step on the same matrices."""
    import numpy as np
    import scipy.signal

    from gearspace import analysis
    from gearspace.api import jobs

    jobs.warm_up(None)
    doc = example(preset)
    model = gearspace.build_model(copy.deepcopy(doc), symbolic=False)
    linear = analysis.linear_model(model)
    A, B, C, D = linear.A, linear.B, linear.C, linear.D
    frequencies = np.logspace(-2, 3, 500)
    t = np.linspace(0, 10, 1000)

    def whole() -> None:
        jobs.run("analysis", {"document": copy.deepcopy(doc), "options": ANALYSIS_REQUEST})

    def engine() -> None:
        fresh = replace(linear)  # without the modes and DC gains a previous run kept
        fresh.modes()
        analysis.frequency_response(fresh, points=500)
        analysis.time_response(fresh, "step", t_end=10, points=1000)

    def floor() -> None:
        np.linalg.eig(A)
        s = 2j * np.pi * frequencies
        C @ np.linalg.solve(s[:, None, None] * np.eye(len(A)) - A, np.broadcast_to(B, (len(s), *B.shape))) + D
        u = np.zeros((len(t), B.shape[1]))
        u[:, 0] = 1
        scipy.signal.lsim((A, B, C, D), u, t)

    def best(run: Any) -> float:
        times = []
        for _ in range(5):
            start = time.perf_counter()
            run()
            times.append(time.perf_counter() - start)
        return min(times)

    size = len(jobs.run("analysis", {"document": copy.deepcopy(doc), "options": ANALYSIS_REQUEST})["analysis"])
    conn.send((len(linear.coordinates), best(whole), best(engine), best(floor), size))


def run_analysis() -> list[tuple[str, int, float, float, float, int]]:
    context = multiprocessing.get_context("spawn")
    out = []
    for preset in ANALYSIS_CASES:
        parent, child = context.Pipe()
        process = context.Process(target=analysis_child, args=(preset, child))
        process.start()
        n, whole, engine, floor, size = parent.recv() if parent.poll(600) else (0, *(float("nan"),) * 3, 0)
        process.join(timeout=10)
        print(
            f"{preset}: whole {human_time(whole)}, analysis {human_time(engine)}, floor {human_time(floor)}", flush=True
        )
        out.append((preset, n, whole, engine, floor, size))
    return out


def analysis_section(rows: list[tuple[str, int, float, float, float, int]]) -> list[str]:
    lines = [
        "## Dynamic analysis (`/api/v1/analysis`: modes + Bode with 500 points + a 10 s step of 1,000 samples)",
        "",
        "Each case in a fresh process warmed up like a service worker, best of 5: the whole answer as a worker makes "
        "it (`jobs.run('analysis')`: `build_model`, the analysis, JSON), the analysis of the built model alone "
        "(modes with their shapes, the grid, every input/output pair, DC gains, the exact step response), and the "
        "numpy/scipy floor on the same matrices (`numpy.linalg.eig`, one batched solve of 500 frequencies, "
        "`scipy.signal.lsim` of the step).",
        "",
        "| preset | n_q | whole answer | analysis | numpy/scipy floor | analysis / floor | answer size |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    worst = 0.0
    for preset, n, whole, engine, floor, size in rows:
        ratio_ = engine / floor if floor > 0 else float("nan")
        worst = max(worst, ratio_)
        lines.append(
            f"| {preset} | {n} | {human_time(whole)} | {human_time(engine)} | {human_time(floor)} | {ratio_:.1f}x "
            f"| {human_bytes(size)} |"
        )
    lines += [
        "",
        f"- (h) the analysis at most {ANALYSIS_TARGET:g}x the numpy/scipy floor: "
        f"**{'PASS' if worst <= ANALYSIS_TARGET else 'FAIL'}** (worst {worst:.1f}x)",
    ]
    return lines
