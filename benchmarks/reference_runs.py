"""The naive sympy reference (tests/reference.py) on gearspace's Step I matrices, in a fresh process per case
(multiprocessing, 'spawn'), killed after its timeout; the child also checks that the reference and the engine agree
and, when its run was fast, measures the reference's peak memory in a second, untimed run."""

from __future__ import annotations

import contextlib
import gc
import multiprocessing
import resource
import time
import tracemalloc
from dataclasses import dataclass
from typing import Any

import sympy
from sympy.core.cache import clear_cache
from tests.reference import STEP_TWO, reference, step_one

from benchmarks.cases import Case

REFERENCE_MEMORY_BELOW = 5.0  # s: measure the reference's memory only when its run was this fast
QUICK_REFERENCE_MEMORY_BELOW = 0.5  # s: the same with --quick (tracemalloc slows sympy 3-4x)
PREPARE_TIMEOUT = 600.0  # s: for the child to build its Step I input (untimed)
REFERENCE_MEMORY_CAP = 8 * 2**30  # bytes of address space for a reference child


def same(a: sympy.MatrixBase, b: sympy.MatrixBase, exact: bool) -> bool:
    if a.shape != b.shape:
        return False
    difference = sympy.Matrix(a) - sympy.Matrix(b)
    return bool(difference.is_zero_matrix if exact else difference.applyfunc(sympy.cancel).is_zero_matrix)


def reference_child(case: Case, conn: Any, memory_below: float) -> None:
    """Runs in a fresh process. Messages: ready, done seconds | error text, check list, memory bytes."""
    with contextlib.suppress(ValueError, OSError):  # a guard, not a requirement
        resource.setrlimit(resource.RLIMIT_AS, (REFERENCE_MEMORY_CAP, REFERENCE_MEMORY_CAP))
    try:
        model = case.build(case.document())
        inputs = step_one(model, exact=case.exact)
        clear_cache()
        gc.collect()
        conn.send(("ready", None))
        start = time.perf_counter()
        result = reference(**inputs)
        seconds = time.perf_counter() - start
        conn.send(("done", seconds))
    except MemoryError:
        conn.send(("error", f"out of memory (capped at {REFERENCE_MEMORY_CAP / 2**30:.0f} GiB)"))
        return
    except Exception as exc:  # a report, not a crash
        conn.send(("error", f"{type(exc).__name__}: {exc}"[:300]))
        return
    # the cross-check: the reference and the engine must agree exactly
    disagree = []
    for name in STEP_TWO:
        labeled = model.matrices[name]
        engine = labeled.exact if case.exact else labeled.symbolic
        if not same(engine, result[name], case.exact):
            disagree.append(name)
    conn.send(("check", disagree))
    if seconds < memory_below:
        del result
        clear_cache()
        gc.collect()
        tracemalloc.start()
        reference(**inputs)
        conn.send(("memory", tracemalloc.get_traced_memory()[1]))
        tracemalloc.stop()


@dataclass
class ReferenceRun:
    seconds: float | None = None  # None: not finished
    status: str = "ok"  # ok | timeout | error | after-timeout (a smaller N did not finish) | quick
    note: str = ""
    memory: int | None = None
    disagree: list[str] | None = None  # None: not checked


def wait(conn: Any, process: Any, timeout: float) -> tuple[str, Any] | None:
    """The child's next message, or None when it is late or gone."""
    deadline = time.monotonic() + timeout
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        if conn.poll(min(left, 0.5)):
            try:
                return conn.recv()  # type: ignore[no-any-return]
            except EOFError:
                return None
        if not process.is_alive() and not conn.poll():
            return None


def run_reference(case: Case, timeout: float, memory_below: float) -> ReferenceRun:
    context = multiprocessing.get_context("spawn")
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=reference_child, args=(case, sender, memory_below), daemon=True)
    process.start()
    sender.close()
    run = ReferenceRun()
    try:
        message = wait(receiver, process, PREPARE_TIMEOUT)
        if message is None or message[0] != "ready":
            run.status, run.note = "error", f"could not prepare the input: {message[1] if message else 'no answer'}"
            return run
        message = wait(receiver, process, timeout)
        if message is None:
            if process.is_alive():
                run.status = "timeout"
            else:
                run.status, run.note = "error", f"the process died (exit code {process.exitcode})"
            return run
        if message[0] == "error":
            run.status, run.note = "error", str(message[1])
            return run
        run.seconds = float(message[1])
        message = wait(receiver, process, max(timeout, 60.0))
        if message is not None and message[0] == "check":
            run.disagree = list(message[1])
            if run.seconds < memory_below:
                message = wait(receiver, process, max(timeout, 60.0))
                if message is not None and message[0] == "memory":
                    run.memory = int(message[1])
        return run
    finally:
        if process.is_alive():
            process.kill()
        process.join()
        receiver.close()
