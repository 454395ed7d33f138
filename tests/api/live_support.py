"""Helpers of the tests that run live servers (test_faults, test_error_codes, test_single_flight):
documents no cache has answered yet, concurrent requests, waiting on a server, its workers."""

from __future__ import annotations

import itertools
import json
import threading
import time
from typing import Any

import httpx
import pytest

from tests.cases import chain
from tests.helpers import EXAMPLES
from tests.live import Server

START_LIMIT = 30.0  # s: a replaced worker is up (imports, warm-up) by then

_unique = itertools.count(1)


def vary(doc: dict[str, Any]) -> dict[str, Any]:
    """The document with a parameter value no earlier request used, so that no cache answers it."""
    first = doc["components"][0]
    inertia = first["inertia"]
    value = 0.1 + next(_unique) * 1e-6
    first["inertia"] = {**inertia, "value": value} if isinstance(inertia, dict) else value
    return doc


def big_chain(n: int = 150) -> dict[str, Any]:
    """A numeric chain of ``n`` shafts: its full answer (the numbers also in symbolic and LaTeX form) is several
    MB, about 3 MB for 150."""
    return vary(chain(n, symbolic=False))


def slow_chain(n: int) -> dict[str, Any]:
    """A symbolic chain: about 2.5 s of work for 249 shafts (the largest under the default component limit),
    4-10 s and half a GB for 600, on our 2-core machine."""
    return vary(chain(n, symbolic=True))


def paper() -> dict[str, Any]:
    doc: dict[str, Any] = json.loads((EXAMPLES / "paper_fig3.json").read_text(encoding="utf-8"))
    w1 = next(c for c in doc["components"] if c["id"] == "w1")
    w1["inertia"]["value"] = 0.2 + next(_unique) * 1e-6
    return doc


def post_all(base_url: str, docs: list[dict[str, Any]], params: dict[str, str] | None = None) -> list[httpx.Response]:
    """POST every document to /api/v1/model at the same time, each from its own thread and connection."""
    answers: list[httpx.Response | BaseException | None] = [None] * len(docs)

    def one(i: int) -> None:
        try:
            with httpx.Client(base_url=base_url, timeout=120.0) as c:
                answers[i] = c.post("/api/v1/model", params=params, json=docs[i])
        except BaseException as exc:
            answers[i] = exc

    threads = [threading.Thread(target=one, args=(i,), daemon=True) for i in range(len(docs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join(150)
    out = []
    for answer in answers:
        assert isinstance(answer, httpx.Response), repr(answer)
        out.append(answer)
    return out


class Background:
    """One POST /api/v1/model in a thread, with its answer and its duration."""

    def __init__(self, base_url: str, doc: dict[str, Any], params: dict[str, str] | None = None) -> None:
        self.response: httpx.Response | None = None
        self.error: BaseException | None = None
        self.elapsed = 0.0
        self._args = (base_url, doc, params)
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        base_url, doc, params = self._args
        start = time.perf_counter()
        try:
            with httpx.Client(base_url=base_url, timeout=120.0) as c:
                self.response = c.post("/api/v1/model", params=params, json=doc)
        except BaseException as exc:
            self.error = exc
        self.elapsed = time.perf_counter() - start

    def join(self, timeout: float) -> httpx.Response:
        self._thread.join(timeout)
        assert not self._thread.is_alive(), f"the request did not end within {timeout:g} s"
        assert self.error is None, repr(self.error)
        assert self.response is not None
        return self.response


def wait_for(what: str, condition: Any, limit: float, server: Server) -> Any:
    """Poll ``condition()`` until it returns something truthy, for at most ``limit`` seconds."""
    deadline = time.monotonic() + limit
    for _ in range(int(limit / 0.02) + 1):
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            break
        time.sleep(0.02)
    pytest.fail(f"{what}: not within {limit:g} s\n{server.log_tail()}")


def health(server: Server) -> dict[str, Any]:
    with httpx.Client(base_url=server.base_url, timeout=5.0) as c:
        return server.health(c)


def the_busy_worker(server: Server, limit: float = 10.0) -> int:
    """The pid of the only worker of a one-worker server, once it has taken a job (no idle worker left)."""

    def busy() -> int | None:
        pids = server.worker_pids()
        assert pids is not None, "these tests need /proc"
        if len(pids) == 1 and health(server)["idle_workers"] == 0:
            return next(iter(pids))
        return None

    pid: int = wait_for("the worker takes the job", busy, limit, server)
    return pid


def pool_back(server: Server, workers: int, old: set[int] | None = None) -> set[int]:
    """Wait until ``workers`` workers are alive and idle (none of them in ``old``); their pids."""

    def back() -> set[int] | None:
        body = health(server)
        pids = server.worker_pids() or set()
        complete = body["workers"] == body["idle_workers"] == len(pids) == workers
        return pids if complete and not (old and pids & old) else None

    pids: set[int] = wait_for(f"{workers} fresh idle workers", back, START_LIMIT, server)
    return pids


def live_post(server: Server, path: str, doc: Any, request_id: str, timeout: float = 120.0) -> httpx.Response:
    with httpx.Client(base_url=server.base_url, timeout=timeout) as c:
        return c.post(path, json=doc, headers={"X-Request-ID": request_id})


class Posting:
    """A POST to a live server in a thread."""

    def __init__(self, server: Server, doc: Any, request_id: str, path: str = "/api/v1/model") -> None:
        self.response: httpx.Response | BaseException | None = None
        self._thread = threading.Thread(target=self._run, args=(server, path, doc, request_id), daemon=True)
        self._thread.start()

    def _run(self, server: Server, path: str, doc: Any, request_id: str) -> None:
        try:
            self.response = live_post(server, path, doc, request_id)
        except BaseException as exc:
            self.response = exc

    def join(self, timeout: float) -> httpx.Response:
        self._thread.join(timeout)
        assert not self._thread.is_alive(), f"no answer within {timeout:g} s"
        assert isinstance(self.response, httpx.Response), repr(self.response)
        return self.response


def access_log(server: Server, request_id: str) -> list[dict[str, Any]]:
    lines = [line for line in server.log_text().splitlines() if line.startswith('{"event": "request"')]
    return [entry for entry in map(json.loads, lines) if entry["request_id"] == request_id]
