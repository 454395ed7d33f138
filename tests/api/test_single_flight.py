"""Identical requests in flight share one computation, and each keeps its request id through it.

The real service (tests/live.py) with one worker: a second request for the model being computed
waits for that computation (the access log says ``"answer": "joined"`` and whose computation it
was); a client that leaves does not stop it while another waits, the last one to leave does; an
error reaches every waiter, each with its own ``request_id``; the worker pool's log lines about the
job carry the id of the request that started it.
"""

from __future__ import annotations

import json
import os
import signal
import socket
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, TypeVar

import httpx
import pytest

import gearspace
from tests.api.live_support import Posting, access_log, health, pool_back, slow_chain, the_busy_worker, wait_for
from tests.live import Server, running_server

pytestmark = pytest.mark.slow  # a live server and a slow document per test

N = 400  # shafts of the symbolic chain: seconds of work, time enough to join and leave
T = TypeVar("T")


@pytest.fixture(scope="module")
def server() -> Iterator[Server]:
    settings = {"GEARSPACE_WORKERS": "1", "GEARSPACE_TIMEOUT_SECONDS": "60", "GEARSPACE_MAX_COMPONENTS": "5000"}
    with running_server(settings) as live:
        yield live


def send(server: Server, doc: dict[str, Any], request_id: str) -> socket.socket:
    """POST the document on a raw connection and return it open (the answer unread)."""
    body = json.dumps(doc).encode()
    sock = socket.create_connection(("127.0.0.1", int(server.base_url.rsplit(":", 1)[1])), timeout=10)
    head = (
        "POST /api/v1/model HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
        f"Content-Length: {len(body)}\r\nX-Request-ID: {request_id}\r\n\r\n"
    )
    sock.sendall(head.encode() + body)
    return sock


def waiting(server: Server, count: int) -> None:
    """Until one computation is in flight with ``count`` requests waiting for it."""
    wait_for(
        f"{count} requests wait for one computation",
        lambda: (lambda h: h["computations"] == 1 and h["waiting"] == count)(health(server)),
        10,
        server,
    )


def entry(server: Server, request_id: str) -> dict[str, Any]:
    (line,) = wait_for(f"the access log line of {request_id}", lambda: access_log(server, request_id), 10, server)
    assert isinstance(line, dict)
    return line


@dataclass
class Computing:
    """The one worker, idle, and a slow document for it; :meth:`start` sends the first request for it."""

    server: Server
    worker: int
    doc: dict[str, Any]

    def start(self, send: Callable[[Server, dict[str, Any], str], T], request_id: str) -> T:
        """The first request (``send``: ``Posting`` or a raw ``send``), once the worker computes it."""
        first = send(self.server, self.doc, request_id)
        assert the_busy_worker(self.server) == self.worker
        return first


@pytest.fixture
def computing(server: Server) -> Computing:
    """The worker back and idle (the test before may have had it stopped), and the slow document."""
    (worker,) = pool_back(server, 1)
    return Computing(server, worker, slow_chain(N))


def test_two_identical_requests_share_one_computation(server: Server, computing: Computing) -> None:
    worker, doc = computing.worker, computing.doc
    first = computing.start(Posting, "shared-1")
    labelled = json.loads(json.dumps(doc))
    labelled["components"][0]["label"] = "Motor"  # labels do not change the model: the same computation
    second = Posting(server, labelled, "shared-2")
    waiting(server, 2)
    a, b = first.join(60), second.join(60)
    assert a.status_code == b.status_code == 200, (a.text[:300], b.text[:300])
    assert a.json()["matrices"] == b.json()["matrices"]
    assert a.json()["states"][0]["label"] is None and b.json()["states"][0]["label"] == "Motor"
    assert (entry(server, "shared-1")["answer"], entry(server, "shared-1")["job"]) == ("computed", "shared-1")
    assert (entry(server, "shared-2")["answer"], entry(server, "shared-2")["job"]) == ("joined", "shared-1")
    assert server.worker_pids() == {worker}  # one job, on the same worker
    with httpx.Client(base_url=server.base_url, timeout=30) as c:  # and then it is cached
        c.post("/api/v1/model", json=doc, headers={"X-Request-ID": "shared-3"})
    assert entry(server, "shared-3")["answer"] == "cached"
    assert health(server)["computations"] == 0


def test_the_first_client_leaving_does_not_fail_the_second(server: Server, computing: Computing) -> None:
    worker, doc = computing.worker, computing.doc
    leaving = computing.start(send, "leaves-1")
    staying = Posting(server, doc, "stays-2")
    waiting(server, 2)
    leaving.close()
    assert (entry(server, "leaves-1")["status"], entry(server, "leaves-1")["code"]) == (499, "client_disconnected")
    assert health(server)["waiting"] == 1
    response = staying.join(60)
    assert response.status_code == 200, response.text[:300]
    assert response.json()["dof"] == gearspace.build_model(doc, symbolic=False).dof
    assert entry(server, "stays-2")["answer"] == "joined"
    assert server.worker_pids() == {worker}  # not stopped
    assert f"job cancelled; worker {worker} stopped" not in server.log_text()


def test_the_last_client_leaving_stops_the_computation(server: Server, computing: Computing) -> None:
    worker, doc = computing.worker, computing.doc
    first = computing.start(send, "gone-1")
    second = send(server, doc, "gone-2")
    waiting(server, 2)
    first.close()
    second.close()
    wait_for("the worker is stopped", lambda: worker not in (server.worker_pids() or set()), 5, server)
    assert f"job cancelled; worker {worker} stopped (request gone-1)" in server.log_text()
    assert {entry(server, rid)["status"] for rid in ("gone-1", "gone-2")} == {499}
    pool_back(server, 1, old={worker})
    assert health(server)["computations"] == 0


def test_an_error_reaches_every_waiter_with_its_own_request_id(server: Server, computing: Computing) -> None:
    worker, doc = computing.worker, computing.doc
    first = computing.start(Posting, "abort-1")
    second = Posting(server, doc, "abort-2")
    waiting(server, 2)
    os.kill(worker, signal.SIGABRT)  # FLINT's abort when an allocation fails: the memory limit
    for response, rid in ((first.join(30), "abort-1"), (second.join(30), "abort-2")):
        assert response.status_code == 422, response.text[:300]
        body = response.json()
        assert (body["code"], body["request_id"], response.headers["x-request-id"]) == (
            "computation_too_large",
            rid,
            rid,
        )
        assert entry(server, rid)["code"] == "computation_too_large"
    assert f"worker {worker} ran out of memory (exit status -6) (request abort-1)" in server.log_text()
    pool_back(server, 1, old={worker})
