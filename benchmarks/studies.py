"""A parameter study (gearspace.study) in batch against the plain loop over points; issue 19's speed row.

    python benchmarks/run.py --only studies     # results/studies.md

The paper's example on a 300 x 300 grid of the propeller shaft's stiffness k (1,000 to 100,000 N m/rad, log) and
damping d (0.5 to 50 N m s/rad), the modes at every point (frequency, damping ratio, kind, tracked by shape), end to
end in the library (planning, the chunks, gathering, tracking, the DataFrame): serially and on 2 local processes.
The plain loop is a numeric ``build_model`` plus ``numpy.linalg.eig`` of A per point; it is timed on an evenly spread
subset of the points and extrapolated to the whole grid (said so in the table), and its eigenvalues are compared with
the batch's on that subset.
"""

from __future__ import annotations

import time
from typing import Any, Literal

import numpy as np
from tests.cases import example

import gearspace
from benchmarks.reporting import human_time
from gearspace.study import Parameter, study
from gearspace.study.structure import with_values

GRID = 300
LOOP_SUBSET = 300  # points of the plain loop, timed and extrapolated
QUICK_GRID = 100
TARGET_SPEEDUP = 50.0
TARGET_SECONDS = 5.0


def _vary(n: int) -> list[Parameter]:
    return [
        Parameter("k", start=1000, stop=100000, count=n, scale="log"),
        Parameter("d", start=0.5, stop=50, count=n),
    ]


def run_studies(quick: bool = False) -> dict[str, Any]:
    """Time the study serially, on 2 processes, and the plain loop on a subset.

    Parameters
    ----------
    quick : bool
        A 100 x 100 grid instead of 300 x 300.

    Returns
    -------
    dict
        The times and the check.
    """
    n = QUICK_GRID if quick else GRID
    doc = example("paper_fig3")
    vary = _vary(n)
    times: dict[str, float] = {}
    results = {}
    runs: list[tuple[str, Literal["serial", "processes"], int | None]] = [
        ("batch, serial", "serial", None),
        ("batch, 2 processes", "processes", 2),
    ]
    for name, executor, workers in runs:
        start = time.perf_counter()
        result = study(doc, vary, executor=executor, workers=workers)
        frame = result.to_dataframe()
        times[name] = time.perf_counter() - start
        results[name] = result
        print(f"  {name}: {human_time(times[name])} ({len(frame):,} rows, {frame.shape[1]} columns)", flush=True)
    points = results["batch, serial"].points
    subset = np.linspace(0, len(points) - 1, LOOP_SUBSET).round().astype(int)
    start = time.perf_counter()
    loop_eigenvalues = []
    for i in subset:
        k, d = points[i]
        model = gearspace.build_model(with_values(doc, {"k": float(k), "d": float(d)}), symbolic=False)
        loop_eigenvalues.append(np.linalg.eig(np.asarray(model.A.numeric, dtype=float)).eigenvalues)
    loop_time = time.perf_counter() - start
    per_point = loop_time / len(subset)
    # the batch's modes against the loop's eigenvalues (Im >= 0, one per pair; rigid and real as they are)
    worst = 0.0
    batch = results["batch, serial"].eigenvalues
    for i, lam in zip(subset, loop_eigenvalues, strict=True):
        listed = sorted((complex(v) for v in lam if v.imag >= -1e-12), key=abs)
        mine = sorted((complex(v) for v in batch[i] if not np.isnan(v)), key=abs)
        assert len(listed) == len(mine)
        worst = max(worst, max(abs(a - b) / abs(a) for a, b in zip(listed, mine, strict=True)))
    serial, processes = results["batch, serial"], results["batch, 2 processes"]
    same = np.array_equal(serial.eigenvalues, processes.eigenvalues, equal_nan=True)
    print(f"  plain loop: {human_time(per_point)} per point on {len(subset)} points", flush=True)
    return {
        "grid": n,
        "points": len(points),
        "times": times,
        "loop_per_point": per_point,
        "loop_points": len(subset),
        "worst_relative": worst,
        "same_bits": same,
    }


def studies_section(run: dict[str, Any]) -> list[str]:
    """The Markdown table of :func:`run_studies`.

    Parameters
    ----------
    run : dict
        From :func:`run_studies`.

    Returns
    -------
    list of str
        The lines.
    """
    n, points = run["grid"], run["points"]
    loop = run["loop_per_point"] * points
    lines = [
        f"## Parameter study (issue 19): paper example, {n} x {n} grid of k and d ({points:,} points), modes",
        "",
        "| method | time | per point | speed-up over the loop |",
        "| --- | ---: | ---: | ---: |",
        f"| plain loop (build_model + numpy.linalg.eig), timed on {run['loop_points']} points and extrapolated "
        f"| {human_time(loop)} | {human_time(run['loop_per_point'])} | 1x |",
    ]
    for name, seconds in run["times"].items():
        lines.append(
            f"| {name} (end to end, with tracking and the DataFrame) | {human_time(seconds)} | "
            f"{human_time(seconds / points)} | {loop / seconds:,.0f}x |"
        )
    best = min(run["times"].values())
    lines += [
        "",
        f"- batch against the loop's eigenvalues on its {run['loop_points']} points: largest relative difference "
        f"{run['worst_relative']:.1e}; serial and 2 processes identical to the bit: {run['same_bits']}",
        f"- {'PASS' if loop / best >= TARGET_SPEEDUP else 'FAIL'}: at least {TARGET_SPEEDUP:.0f}x faster than the loop "
        f"({loop / best:,.0f}x)",
        f"- {'PASS' if best <= TARGET_SECONDS else 'FAIL'}: at most {TARGET_SECONDS:.0f} s in the library "
        f"({human_time(best)}; the issue's target is through the service, not built yet)",
    ]
    return lines
