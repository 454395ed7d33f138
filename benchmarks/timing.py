"""gearspace timed in this process (best of 3 below REPEAT_BELOW) and its peak memory (tracemalloc, untimed)."""

from __future__ import annotations

import copy
import gc
import time
import tracemalloc

from sympy.core.cache import clear_cache

import gearspace
from benchmarks.cases import Case
from benchmarks.reporting import REPEAT_BELOW


def time_gearspace(case: Case) -> tuple[float, gearspace.Model]:
    best = float("inf")
    model = None
    runs = 0
    while runs < 3 and (runs == 0 or best < REPEAT_BELOW):
        doc = copy.deepcopy(case.document())
        model = None
        clear_cache()
        gc.collect()
        start = time.perf_counter()
        model = case.build(doc)
        best = min(best, time.perf_counter() - start)
        runs += 1
    assert model is not None
    return best, model


def memory_gearspace(case: Case) -> int:
    doc = copy.deepcopy(case.document())
    clear_cache()
    gc.collect()
    tracemalloc.start()
    try:
        case.build(doc)
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
