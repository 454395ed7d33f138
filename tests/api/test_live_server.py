"""The real service, end to end: ``gearspace serve`` in a subprocess, spoken to over loopback.

One server for the module (GEARSPACE_WORKERS=2, GEARSPACE_TIMEOUT_SECONDS=3). The slow job is
the 8-speed automatic with every clutch slipping, symbolic (several seconds of sympy), so it
runs past the 3 s limit and gets its worker killed. Every wait here is bounded in count and time.
"""

from __future__ import annotations

import copy
import itertools
import json
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.cases import planetary_ladder
from tests.live import Server, running_server, worker_pids

pytestmark = pytest.mark.slow  # a live server (gearspace serve) per test

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "shared-schema" / "examples"
WORKERS = 2
TIMEOUT_SECONDS = 3
HEALTH_LATENCY = 0.5  # s: every health check while a worker computes
SMALL_MODEL_LATENCY = 1.0  # s: a small numeric model while the other worker computes
REPLACE_LIMIT = 15.0  # s: a killed worker is replaced by then

_unique = itertools.count(1)


def _example(name: str) -> dict[str, Any]:
    doc: dict[str, Any] = json.loads((EXAMPLES / f"{name}.json").read_text(encoding="utf-8"))
    return doc


def paper(vary: bool = True) -> dict[str, Any]:
    """The paper example; with ``vary``, J_1 differs from every earlier request, so the cache cannot answer."""
    doc = _example("paper_fig3")
    if vary:
        w1 = next(c for c in doc["components"] if c["id"] == "w1")
        w1["inertia"]["value"] = 0.2 + next(_unique) * 1e-6
    return doc


def slow_job() -> dict[str, Any]:
    """Minutes of symbolic work: a 7-DOF cluster of planetary sets."""
    return planetary_ladder(7)


@pytest.fixture(scope="module")
def server() -> Iterator[Server]:
    settings = {
        "GEARSPACE_WORKERS": str(WORKERS),
        "GEARSPACE_TIMEOUT_SECONDS": str(TIMEOUT_SECONDS),
        "GEARSPACE_LOG_LEVEL": "info",
    }
    with running_server(settings) as live:
        yield live


@pytest.fixture
def client(server: Server) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=server.base_url, timeout=10.0) as c:
        yield c


class Background:
    """A request in a thread (its own client), with its answer and duration."""

    def __init__(self, base_url: str, path: str, body: dict[str, Any]) -> None:
        self.response: httpx.Response | None = None
        self.error: BaseException | None = None
        self.elapsed = 0.0
        self._thread = threading.Thread(target=self._run, args=(base_url, path, body), daemon=True)

    def _run(self, base_url: str, path: str, body: dict[str, Any]) -> None:
        start = time.perf_counter()
        try:
            with httpx.Client(base_url=base_url, timeout=30.0) as c:
                self.response = c.post(path, json=body)
        except BaseException as exc:
            self.error = exc
        self.elapsed = time.perf_counter() - start

    def start(self) -> Background:
        self._thread.start()
        return self

    def join(self, timeout: float) -> httpx.Response:
        self._thread.join(timeout)
        assert not self._thread.is_alive(), f"the background request did not end within {timeout:g} s"
        assert self.error is None, repr(self.error)
        assert self.response is not None
        return self.response


def start_slow_job(server: Server, client: httpx.Client) -> Background:
    """Start the slow job and wait until a worker has taken it (one worker left idle)."""
    ok, body = server.wait_idle(client, WORKERS, REPLACE_LIMIT)
    assert ok, f"the pool is not idle before the slow job: {body}"
    job = Background(server.base_url, "/api/v1/model", slow_job()).start()
    ok, body = server.wait_idle(client, WORKERS - 1, 5.0)
    assert ok, f"no worker took the slow job: {body}\n{server.log_tail()}"
    return job


def assert_timed_out(job: Background) -> None:
    response = job.join(TIMEOUT_SECONDS + 15)
    assert response.status_code == 422, response.text
    body = response.json()
    assert body["code"] == "computation_timeout", body
    assert f"{TIMEOUT_SECONDS} s" in body["message"], body["message"]
    # stopped at the limit, not when sympy happened to finish
    assert TIMEOUT_SECONDS - 0.2 <= job.elapsed < TIMEOUT_SECONDS + 3, job.elapsed


def test_event_loop_answers_while_a_worker_computes(server: Server, client: httpx.Client) -> None:
    job = start_slow_job(server, client)
    started = time.perf_counter()

    latencies = []
    for _ in range(50):
        start = time.perf_counter()
        response = client.get("/api/health")
        latencies.append(time.perf_counter() - start)
        assert response.status_code == 200
    slow = [round(t, 3) for t in latencies if t >= HEALTH_LATENCY]
    assert not slow, f"health checks slower than {HEALTH_LATENCY} s while a worker computes: {slow}"

    start = time.perf_counter()
    response = client.post("/api/v1/model", params={"symbolic": "false"}, json=paper())
    small = time.perf_counter() - start
    assert response.status_code == 200, response.text
    assert response.json()["dof"] == 4
    assert small < SMALL_MODEL_LATENCY, f"a small model took {small:.3f} s while the other worker computed"

    # all of the above happened while the slow job was still running
    assert job.response is None and time.perf_counter() - started < TIMEOUT_SECONDS - 0.5
    assert_timed_out(job)


def test_service_recovers_after_a_timeout(server: Server, client: httpx.Client) -> None:
    job = start_slow_job(server, client)
    before = worker_pids(server.process.pid)
    assert_timed_out(job)

    # at once, while the killed worker is being replaced: the other worker answers
    response = client.post("/api/v1/model", json=paper())
    assert response.status_code == 200, response.text
    model = response.json()
    assert model["dof"] == 4
    assert model["matrices"]["A"]["symbolic"] is not None
    response = client.post("/api/v1/model", params={"symbolic": "false"}, json=paper())
    assert response.status_code == 200, response.text
    assert response.json()["dof"] == 4

    ok, body = server.wait_idle(client, WORKERS, REPLACE_LIMIT)
    assert ok, f"the pool did not get back to {WORKERS} idle workers within {REPLACE_LIMIT:g} s: {body}"
    assert body["workers"] == WORKERS
    after = worker_pids(server.process.pid)
    if before is not None and after is not None:  # one worker killed, a new one in its place
        assert len(before) == len(after) == WORKERS, (before, after)
        assert len(before & after) == WORKERS - 1, (before, after)

    # both workers compute again: two uncached jobs side by side
    jobs = [Background(server.base_url, "/api/v1/model", paper()).start() for _ in range(WORKERS)]
    for background in jobs:
        response = background.join(15)
        assert response.status_code == 200, response.text
        assert response.json()["dof"] == 4


def test_bad_inputs_do_not_take_the_server_down(server: Server, client: httpx.Client) -> None:
    headers = {"content-type": "application/json"}
    big = b'{"components": [' + b" " * (10 * 1024 * 1024) + b"]}"

    response = client.post("/api/v1/model", content=big, headers=headers)
    assert response.status_code == 413, response.text
    assert response.json()["code"] == "payload_too_large"

    def chunks() -> Iterator[bytes]:  # no Content-Length: the server counts while it reads
        for offset in range(0, len(big), 256 * 1024):
            yield big[offset : offset + 256 * 1024]

    streamed: httpx.Response | None
    try:
        streamed = client.post("/api/v1/model", content=chunks(), headers=headers)
    except httpx.WriteError:  # the server may answer and close before the client has sent everything
        streamed = None
    if streamed is not None:
        response = streamed
        assert response.status_code == 413, response.text
        assert response.json()["code"] == "payload_too_large"

    for body in (b'{"components": [', b"not json", b"", b"\xff\xfe{}", b"[" * 100_000, b'{"a": NaN}'):
        response = client.post("/api/v1/model", content=body, headers=headers)
        assert response.status_code == 400, (body[:20], response.status_code, response.text)
        assert response.json()["code"] == "invalid_json"
        response = client.post("/api/v1/validate", content=body, headers=headers)
        assert response.status_code == 400, (body[:20], response.status_code, response.text)

    assert server.process.poll() is None, server.log_tail()
    assert server.health(client)["status"] == "ok"
    response = client.post("/api/v1/model", params={"symbolic": "false"}, json=copy.deepcopy(paper(vary=False)))
    assert response.status_code == 200, response.text
    assert response.json()["dof"] == 4
