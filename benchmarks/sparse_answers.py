"""Sparse answers (issue 9): to_dict and JSON of the numeric chain, dense vs sparse; target (g)."""

from __future__ import annotations

import copy
import gc
import multiprocessing
import resource
import time
from dataclasses import dataclass
from typing import Any

from tests.cases import chain

import gearspace
from benchmarks.reporting import REPEAT_BELOW, human_bytes, human_time, ratio

SPARSE_CHAIN = (1000, 10000)
QUICK_SPARSE_CHAIN = (1000,)
DENSE_MAX_N = 1000  # dense at N=10,000 is 975 million entries (about 100x N=1,000: ~3.7 GB of JSON): not run
SPARSE_TIME_LIMIT = 600.0  # s: per child


@dataclass
class SparseRow:
    n: int
    format: str
    build: float = float("nan")  # s: build_model(symbolic=False)
    to_dict: float = float("nan")  # s: Model.to_dict(format=...)
    encode: float = float("nan")  # s: the JSON bytes of it (jobs.to_json, as a worker encodes)
    size: int | None = None  # bytes of JSON
    nonzeros: int = 0  # of all 13 matrices
    entries: int = 0  # rows x cols of all 13 matrices
    peak_rss: int | None = None  # bytes: the child's peak resident memory
    note: str = ""


def sparse_child(n: int, format: str, conn: Any) -> None:
    """In a fresh process: build the numeric chain, then to_dict in the format and encode it; best of 3 (each
    on a new model, so nothing is cached) while a run takes under REPEAT_BELOW."""
    from gearspace.api import jobs

    jobs.warm_up(None)
    doc = chain(n, symbolic=False)
    best: list[float] = []
    size = nonzeros = entries = 0
    for _ in range(3):
        gc.collect()
        start = time.perf_counter()
        model = gearspace.build_model(copy.deepcopy(doc), symbolic=False)
        built = time.perf_counter()
        data = model.to_dict(format=format)  # type: ignore[arg-type]
        dumped = time.perf_counter()
        body = jobs.to_json(data)
        encoded = time.perf_counter()
        run = [built - start, dumped - built, encoded - dumped]
        best = run if not best else [min(a, b) for a, b in zip(best, run, strict=True)]
        size = len(body)
        nonzeros = sum(len(m.entries() or []) for m in model.matrices.values())
        entries = sum(m.shape[0] * m.shape[1] for m in model.matrices.values())
        del model, data, body
        if encoded - start >= REPEAT_BELOW:
            break
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    conn.send((best, size, nonzeros, entries, peak))


def run_sparse(quick: bool) -> list[SparseRow]:
    context = multiprocessing.get_context("spawn")
    out = []
    for n in QUICK_SPARSE_CHAIN if quick else SPARSE_CHAIN:
        for format in ("dense", "sparse"):
            row = SparseRow(n, format)
            if format == "dense" and n > DENSE_MAX_N:
                row.note = "not run"
                out.append(row)
                print(f"numeric chain N={n:,}, {format}: not run (~100x the entries of N=1,000)", flush=True)
                continue
            parent, child = context.Pipe()
            process = context.Process(target=sparse_child, args=(n, format, child))
            process.start()
            if parent.poll(SPARSE_TIME_LIMIT):
                (row.build, row.to_dict, row.encode), row.size, row.nonzeros, row.entries, row.peak_rss = parent.recv()
            else:
                row.note = f"> {human_time(SPARSE_TIME_LIMIT)}"
                process.kill()
            process.join(timeout=10)
            print(
                f"numeric chain N={n:,}, {format}: build {human_time(row.build)}, to_dict {human_time(row.to_dict)}, "
                f"JSON {human_time(row.encode)}, {human_bytes(row.size)} {row.note}",
                flush=True,
            )
            out.append(row)
    return out


def sparse_lines(rows: list[SparseRow]) -> list[str]:
    lines = [
        "| case | format | nonzeros / entries | build_model | to_dict | JSON encoding | answer size | bytes / nonzero "
        "| peak RSS |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for row in rows:
        label = f"numeric chain N={row.n:,}"
        if row.note == "not run":
            lines.append(
                f"| {label} | {row.format} | - | - | not run: 100x the entries of N=1,000 (~3.7 GB of JSON, "
                "~65 GB resident) | - | - | - | - |"
            )
            continue
        if row.size is None:
            lines.append(f"| {label} | {row.format} | - | - | {row.note} | - | - | - | - |")
            continue
        lines.append(
            f"| {label} | {row.format} | {row.nonzeros:,} / {row.entries:,} | {human_time(row.build)} "
            f"| {human_time(row.to_dict)} | {human_time(row.encode)} | {human_bytes(row.size)} "
            f"| {row.size / max(row.nonzeros, 1):.1f} | {human_bytes(row.peak_rss)} |"
        )
    sparse = {row.n: row for row in rows if row.format == "sparse" and row.size is not None}
    small, large = sparse.get(SPARSE_CHAIN[0]), sparse.get(SPARSE_CHAIN[-1])
    if small is not None and large is not None and small.size is not None and large.size is not None:
        grow = large.nonzeros / small.nonzeros
        size_grow = large.size / small.size
        time_grow = (large.to_dict + large.encode) / (small.to_dict + small.encode)
        ok = size_grow <= 1.25 * grow and time_grow <= 1.5 * grow
        lines += [
            "",
            f"- (g) sparse answer, N=1,000 -> 10,000: size and time (to_dict + JSON) grow linearly with the "
            f"nonzeros (at most 1.25x / 1.5x their growth): **{'PASS' if ok else 'FAIL'}** (nonzeros "
            f"{ratio(grow)}, size {ratio(size_grow)}, time {ratio(time_grow)})",
        ]
    return lines


def sparse_section(rows: list[SparseRow]) -> list[str]:
    return [
        "## Sparse answers (`Model.to_dict(format=...)` of the numeric chain, dense vs sparse)",
        "",
        "Each case in a fresh process warmed up like a service worker: `build_model(symbolic=False)`, "
        "`to_dict(format=...)` and its JSON bytes (`jobs.to_json`), each best of 3 below 5 s (a new model each "
        "run, nothing cached); nonzeros / entries: of all 13 matrices; peak RSS: the process's.",
        "",
        *sparse_lines(rows),
    ]
