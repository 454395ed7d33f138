"""The worker pool on its own: time limits, a full queue, crashed and replaced workers."""

from __future__ import annotations

import asyncio
import json
from typing import Any

import pytest

from gearspace.api.workers import ComputationTimeout, PoolBusy, WorkerFailed, WorkerPool
from tests.cases import planetary_ladder
from tests.helpers import EXAMPLES

pytestmark = pytest.mark.slow  # worker processes started, stopped and replaced


def paper() -> dict[str, Any]:
    return {"document": json.loads((EXAMPLES / "paper_fig3.json").read_text()), "symbolic": False, "numeric": True}


def model_of(result: dict[str, Any]) -> dict[str, Any]:
    """A model job's answer as the service sends it: the head (data) and the tail (JSON text encoded in the worker)."""
    return {**result["head"], **json.loads(result["tail"])}


def test_limits_queue_and_replacement() -> None:
    async def scenario() -> None:
        pool = WorkerPool(size=1, timeout=1.5, queue_timeout=0.3)
        await pool.start()
        try:
            slow = asyncio.create_task(
                pool.run("model", {"document": planetary_ladder(7), "symbolic": True, "numeric": False})
            )
            await asyncio.sleep(0.1)
            with pytest.raises(PoolBusy):  # the only worker is busy
                await pool.run("model", paper())
            with pytest.raises(ComputationTimeout) as info:
                await slow
            assert info.value.limit == 1.5
            for _ in range(300):  # the killed worker's replacement starts (imports) within seconds
                if pool.idle:
                    break
                await asyncio.sleep(0.05)
            result = await pool.run("model", paper())
            assert model_of(result)["dof"] == 4
            assert pool.alive == 1
        finally:
            await pool.close()

    asyncio.run(scenario())


def test_a_worker_that_died_while_idle_is_replaced_before_the_job() -> None:
    async def scenario() -> None:
        pool = WorkerPool(size=1, timeout=10, queue_timeout=30)
        await pool.start()
        try:
            (worker,) = list(pool._all)
            worker.process.kill()
            worker.process.join()
            result = await pool.run("model", paper())  # waits for the replacement, which computes it
            assert model_of(result)["coordinates"] == ["w1", "w4", "w5", "fs"]
            assert pool.alive == 1 and worker not in pool._all
        finally:
            await pool.close()

    asyncio.run(scenario())


def test_a_failing_job_is_reported_and_the_worker_keeps_serving() -> None:
    async def scenario() -> None:
        pool = WorkerPool(size=1, timeout=10)
        await pool.start()
        try:
            with pytest.raises(WorkerFailed, match="unknown job"):
                await pool.run("no-such-job", {})
            assert (await pool.run("ping", {})) == "pong"
        finally:
            await pool.close()

    asyncio.run(scenario())


def test_log_lines_about_a_job_carry_its_request_id(caplog: pytest.LogCaptureFixture) -> None:
    """Given, or the request being served (the context the service's request runs in)."""
    from gearspace.api.errors import SERVED, Served

    async def scenario() -> None:
        pool = WorkerPool(size=1, timeout=10)
        await pool.start()
        try:
            with pytest.raises(WorkerFailed):
                await pool.run("no-such-job", {}, request_id="given-7")
            SERVED.set(Served("served-8"))
            with pytest.raises(WorkerFailed):
                await pool.run("no-such-job", {})
        finally:
            await pool.close()

    with caplog.at_level("ERROR", logger="gearspace.workers"):
        asyncio.run(scenario())
    failed = [r for r in caplog.records if "the job failed" in r.getMessage()]
    assert [getattr(r, "request_id", None) for r in failed] == ["given-7", "served-8"]
    assert [r.getMessage().endswith(f"(request {rid})") for r, rid in zip(failed, ("given-7", "served-8"))] == [
        True,
        True,
    ]
