"""Full answers: what /api/v1/model computes (build, symbolic text and LaTeX, JSON), in a fresh worker-like process;
targets (d)-(f)."""

from __future__ import annotations

import copy
import multiprocessing
import time
from typing import Any

from tests.cases import eight_speed_all_slipping, example, ten_speed_all_slipping

from benchmarks.reporting import human_bytes, human_time

ANSWER_CASES: tuple[tuple[str, str, str], ...] = (
    # (label, document, symbolic_form)
    ("paper example (Fig. 3)", "paper", "compact"),
    ("8-speed automatic, all 5 shift elements slipping", "8-speed", "compact"),
    ("8-speed automatic, all 5 shift elements slipping", "8-speed", "expanded"),
    ("10-speed automatic, all 6 shift elements slipping", "10-speed", "compact"),
    ("10-speed automatic, all 6 shift elements slipping", "10-speed", "expanded"),
)
ANSWER_DOCUMENTS = {
    "paper": lambda: example("paper_fig3"),
    "8-speed": eight_speed_all_slipping,
    "10-speed": ten_speed_all_slipping,
}
DEFAULT_TIME_LIMIT = 30.0  # s: GEARSPACE_TIMEOUT_SECONDS' default


def answer_child(document: str, form: str, conn: Any) -> None:
    """In a fresh process, warmed up like a service worker: the first answer and a repeat, each
    ``jobs.answer`` (build_model symbolic and numeric, to_dict in the form, JSON encoding)."""
    from gearspace.api import jobs

    jobs.warm_up(None)
    payload = {"document": ANSWER_DOCUMENTS[document](), "symbolic": True, "numeric": True, "symbolic_form": form}
    times = []
    for _ in range(2):
        start = time.perf_counter()
        reply = jobs.answer("model", copy.deepcopy(payload))
        times.append(time.perf_counter() - start)
    size = len(jobs.to_json(reply["head"])) + len(reply["tail"])
    conn.send((times[0], times[1], size))


def run_answers(quick: bool) -> list[tuple[str, str, float, float, int]]:
    context = multiprocessing.get_context("spawn")
    out = []
    for label, document, form in ANSWER_CASES:
        if quick and document == "10-speed":
            continue
        parent, child = context.Pipe()
        process = context.Process(target=answer_child, args=(document, form, child))
        process.start()
        first, repeat, size = parent.recv() if parent.poll(600) else (float("nan"), float("nan"), 0)
        process.join(timeout=10)
        print(f"{label}, {form}: {human_time(first)} (repeat {human_time(repeat)}), {human_bytes(size)}", flush=True)
        out.append((label, form, first, repeat, size))
    return out


def answer_lines(answers: list[tuple[str, str, float, float, int]]) -> list[str]:
    lines = [
        "| case | symbolic_form | first answer | repeat | answer size |",
        "| --- | --- | ---: | ---: | ---: |",
    ]
    lines += [
        f"| {label} | {form} | {human_time(first)} | {human_time(repeat)} | {human_bytes(size)} |"
        for label, form, first, repeat, size in answers
    ]
    by = {(label.split(",")[0], form): (first, size) for label, form, first, _, size in answers}

    def verdict(ok: bool) -> str:
        return "PASS" if ok else "FAIL"

    lines.append("")
    compact = by.get(("8-speed automatic", "compact"))
    if compact is not None:
        first, size = compact
        lines.append(
            f"- (d) 8-speed all slipping, complete answer in the default (compact) form at most 1 s and 500 kB: "
            f"**{verdict(first <= 1.0 and size <= 500_000)}** ({human_time(first)}, {human_bytes(size)})"
        )
    expanded = by.get(("8-speed automatic", "expanded"))
    if expanded is not None:
        lines.append(
            f"- (e) 8-speed all slipping, expanded form at most 5 s: **{verdict(expanded[0] <= 5.0)}** "
            f"({human_time(expanded[0])}, {human_bytes(expanded[1])})"
        )
    ten = by.get(("10-speed automatic", "compact"))
    if ten is not None:
        lines.append(
            f"- (f) 10-speed all slipping answered within the default time limit ({DEFAULT_TIME_LIMIT:g} s): "
            f"**{verdict(ten[0] <= DEFAULT_TIME_LIMIT)}** ({human_time(ten[0])}, {human_bytes(ten[1])})"
        )
    return lines


def answers_section(answers: list[tuple[str, str, float, float, int]]) -> list[str]:
    return [
        "## Full answers (`/api/v1/model` in-process: build, symbolic text and LaTeX, JSON)",
        "",
        "Each case in a fresh process warmed up like a service worker (`jobs.warm_up`); first answer: "
        "`jobs.answer` as a worker runs it for a new document (symbolic and numeric); repeat: the same "
        "document again (printing caches warm). Size: the JSON body.",
        "",
        *answer_lines(answers),
    ]
