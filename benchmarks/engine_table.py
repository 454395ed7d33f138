"""The main table: gearspace against the reference for each case, the cross-check, and the targets (a)-(c)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from benchmarks.cases import QUICK_REFERENCE_MAX_N, Case, cases
from benchmarks.reference_runs import ReferenceRun, run_reference
from benchmarks.reporting import human_bytes, human_time, ratio
from benchmarks.timing import memory_gearspace, time_gearspace


@dataclass
class Row:
    case: Case
    n_x: int
    n_q: int
    seconds: float
    memory: int
    ref: ReferenceRun = field(default_factory=ReferenceRun)


def run_rows(quick: bool, timeout: float, memory_below: float) -> list[Row]:
    """Every case: gearspace here, then the reference in its own process (not after a smaller N timed out)."""
    rows: list[Row] = []
    timed_out: dict[str, int] = {}  # family -> smallest N whose reference did not finish
    for case in cases(quick):
        began = time.perf_counter()
        print(f"{case.label}: gearspace ...", end=" ", flush=True)
        seconds, model = time_gearspace(case)
        row = Row(case, len(model.states), model.dof, seconds, 0)
        del model
        row.memory = memory_gearspace(case)
        print(f"{human_time(seconds)}, {human_bytes(row.memory)}; reference ...", end=" ", flush=True)
        if case.family in timed_out:
            row.ref = ReferenceRun(status="after-timeout", note=f"N={timed_out[case.family]:,} did not finish")
        elif quick and case.n is not None and case.n > QUICK_REFERENCE_MAX_N.get(case.family, case.n):
            row.ref = ReferenceRun(status="quick")
        else:
            row.ref = run_reference(case, timeout, memory_below)
            if row.ref.status in ("timeout", "error") and case.n is not None:
                timed_out[case.family] = case.n
        ref_time, speedup = reference_cell(row, timeout)
        print(f"{ref_time}, speed-up {speedup} [{time.perf_counter() - began:.0f} s]", flush=True)
        rows.append(row)
    return rows


def reference_cell(row: Row, timeout: float) -> tuple[str, str]:
    """The reference's time and the speed-up, as table cells."""
    ref = row.ref
    if ref.status == "ok":
        assert ref.seconds is not None
        return human_time(ref.seconds), ratio(ref.seconds / row.seconds)
    if ref.status == "timeout":
        return f"> {human_time(timeout)}", f"> {ratio(timeout / row.seconds)}"
    if ref.status == "after-timeout":  # bigger than a case that already took longer than the timeout
        return f"> {human_time(timeout)} (not run)", f"> {ratio(timeout / row.seconds)}"
    if ref.status == "quick":
        return "not run (--quick)", "-"
    return f"failed: {ref.note}", "-"


def target_lines(rows: list[Row], timeout: float) -> list[str]:
    by = {(r.case.family, r.case.n): r for r in rows}
    lines = []

    def verdict(ok: bool | None) -> str:
        return {True: "PASS", False: "FAIL", None: "NOT RUN"}[ok]

    # (a)
    row = by.get(("symbolic chain", 11))
    if row is None or row.ref.status == "quick":
        ok, text = None, "case or its reference not run"
    elif row.ref.status == "ok" and row.ref.seconds is not None:
        speedup = row.ref.seconds / row.seconds
        ok = speedup >= 100
        text = f"reference {human_time(row.ref.seconds)} / gearspace {human_time(row.seconds)} = {ratio(speedup)}"
    elif row.ref.status == "timeout":
        bound = timeout / row.seconds
        ok = bound >= 100
        text = f"reference > {human_time(timeout)} / gearspace {human_time(row.seconds)} = > {ratio(bound)}"
        if not ok:
            text += " (inconclusive: raise --reference-timeout)"
    else:
        ok, text = False, f"the reference failed: {row.ref.note}"
    lines.append(f"- (a) symbolic chain N=11, gearspace >= 100x faster than the reference: **{verdict(ok)}** ({text})")

    # (b), (c)
    for tag, family, small, large, limit in (
        ("(b)", "symbolic chain", 11, 101, 20),
        ("(c)", "numeric chain", 1000, 10000, 15),
    ):
        a, b = by.get((family, small)), by.get((family, large))
        title = f"{tag} {family}, time from N={small:,} to N={large:,} grows at most {limit}x"
        if a is None or b is None:
            lines.append(f"- {title}: **NOT RUN**")
            continue
        growth = b.seconds / a.seconds
        lines.append(
            f"- {title}: **{verdict(growth <= limit)}** "
            f"({human_time(a.seconds)} -> {human_time(b.seconds)} = {growth:.3g}x)"
        )
    return lines


def engine_section(rows: list[Row], timeout: float, memory_below: float) -> list[str]:
    """The table, what its columns mean, the cross-check and the targets."""
    lines = [
        "| case | n_x | n_q | gearspace | reference | speed-up | peak memory |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for row in rows:
        ref_time, speedup = reference_cell(row, timeout)
        memory = f"{human_bytes(row.memory)} / {human_bytes(row.ref.memory)}"
        lines.append(
            f"| {row.case.label} | {row.n_x:,} | {row.n_q:,} | {human_time(row.seconds)} | {ref_time} "
            f"| {speedup} | {memory} |"
        )
    lines += [
        "",
        "gearspace: `build_model` from the JSON document (Step I and II), best of 3 below 5 s. "
        "reference: naive sympy `Matrix` Step II from gearspace's Step I matrices, one cold run in a "
        "fresh process. speed-up: reference / gearspace. peak memory: gearspace / reference, "
        f"tracemalloc peak (Python allocations), reference only where its run took < {memory_below:g} s. "
        '"> t (not run)": not run because a smaller N already exceeded the timeout (or failed).',
        "",
        "## Cross-check (reference vs engine: J_x, M_q, A_q, B_q, A, B, C)",
        "",
    ]
    for row in rows:
        ref = row.ref
        if ref.disagree is None:
            state = "not checked" + {
                "ok": " (the check did not finish)",
                "timeout": " (timed out)",
                "error": " (failed)",
            }.get(ref.status, " (not run)")
        elif ref.disagree:
            state = f"**DISAGREE** on {', '.join(ref.disagree)}"
        else:
            state = "agree"
        lines.append(f"- {row.case.label}: {state}")
    lines += ["", "## Targets", "", *target_lines(rows, timeout)]
    return lines
