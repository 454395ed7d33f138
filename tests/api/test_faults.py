"""No failed answers under load and faults: the real service (``gearspace serve``) on loopback.

Each fixture starts the server its tests need (tests/live.py) with its own settings; the tests
speak to it over HTTP only, and nothing of the engine is mocked. Worker processes are found in
/proc (the server's children started by multiprocessing) and killed with real signals where a
test needs a crash. Every wait is bounded in count and time.

The slow jobs are symbolic chains (tests.cases.chain): their cost grows with the length
whatever the engine's symbolic form, which the all-slipping 8-speed's does not (it went from
seconds to about one).
"""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import statistics
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from gearspace.api.models import ModelResponse
from tests.api.live_support import (
    START_LIMIT,
    Background,
    big_chain,
    health,
    paper,
    pool_back,
    post_all,
    slow_chain,
    the_busy_worker,
    vary,
    wait_for,
)
from tests.cases import eight_speed_all_slipping
from tests.live import Server, running_server

pytestmark = pytest.mark.slow  # live servers whose workers are killed, starved and replaced

EXAMPLES = Path(__file__).resolve().parents[2] / "shared-schema" / "examples"
MANY_COMPONENTS = "5000"  # GEARSPACE_MAX_COMPONENTS of the servers that take the long chains


def assert_error(response: httpx.Response, status: int, code: str) -> dict[str, Any]:
    assert response.status_code == status, (response.status_code, response.text[:500])
    assert response.headers["content-type"].startswith("application/json"), response.headers
    body: dict[str, Any] = response.json()
    assert body["code"] == code, body
    assert isinstance(body["message"], str) and body["message"], body
    return body


# -- 1. large replies under concurrency (and 6., the response limit at its default) ---------------------------------


@pytest.fixture(scope="module")
def two_workers() -> Iterator[Server]:
    with running_server({"GEARSPACE_WORKERS": "2", "GEARSPACE_TIMEOUT_SECONDS": "60"}) as live:
        yield live


ROUNDS = 8  # x 4 concurrent answers of ~3 MB: the old add_reader + recv pool failed 30 of these 32


def test_large_replies_under_concurrency_all_arrive_whole(two_workers: Server) -> None:
    sizes = []
    for _ in range(ROUNDS):
        # dense (format=auto would answer these matrices sparse, and small)
        for response in post_all(two_workers.base_url, [big_chain() for _ in range(4)], {"format": "dense"}):
            assert response.status_code == 200, (response.status_code, response.text[:300], two_workers.log_tail())
            body = response.json()
            assert body["dof"] == len(body["coordinates"]) == 151  # 150 speeds, 75 torsions, 74 gear constraints
            assert len(body["matrices"]["A"]["numeric"]) == len(body["matrices"]["A"]["rows"]) == 151
            sizes.append(len(response.content))
    assert min(sizes) > 2_000_000, min(sizes)  # each far past the socket buffer (~200 KB)
    assert health(two_workers)["workers"] == 2


def test_a_cached_answer_carries_the_labels_of_its_own_request(two_workers: Server) -> None:
    doc = big_chain()
    labelled = json.loads(json.dumps(doc))
    labelled["components"][0]["label"] = "Motor ✓"
    with httpx.Client(base_url=two_workers.base_url, timeout=60.0) as c:
        first = c.post("/api/v1/model", json=doc)
        second = c.post("/api/v1/model", json=labelled)  # the same model: answered from the cache
    assert first.status_code == second.status_code == 200
    assert first.json()["states"][0]["label"] is None
    assert second.json()["states"][0]["label"] == "Motor ✓"
    assert first.json()["matrices"] == second.json()["matrices"]


# -- 2. a worker that dies mid-job; 4. a client that leaves; 5. warm workers ----------------------------------------


def test_four_concurrent_eight_speed_all_slipping_answers_are_correct(two_workers: Server) -> None:
    """The issue's case: four symbolic 8-speed all-slipping requests at once (each a new value, so each
    computes) all answer 200, each with the matrices the engine gives in process for its document."""
    import gearspace

    docs = [vary(eight_speed_all_slipping()) for _ in range(4)]
    for doc, response in zip(docs, post_all(two_workers.base_url, docs)):
        assert response.status_code == 200, (response.status_code, response.text[:300], two_workers.log_tail())
        body = response.json()
        expected = gearspace.build_model(doc)
        assert [d["name"] for d in body["definitions"]] == ["Delta_1"]
        for name in ("A", "B", "M_q", "J_x"):
            assert body["matrices"][name]["numeric"] == expected[name].numeric.tolist(), name  # type: ignore[union-attr]
            assert body["matrices"][name]["symbolic"] == expected[name].symbolic_strings(), name


@pytest.fixture(scope="module")
def one_worker() -> Iterator[Server]:
    settings = {
        "GEARSPACE_WORKERS": "1",
        "GEARSPACE_TIMEOUT_SECONDS": "60",
        "GEARSPACE_MAX_COMPONENTS": MANY_COMPONENTS,
    }
    with running_server(settings) as live:
        yield live


def test_a_worker_killed_mid_job_is_replaced_and_the_job_retried_once(one_worker: Server) -> None:
    (before,) = pool_back(one_worker, 1)
    job = Background(one_worker.base_url, slow_chain(249))
    pid = the_busy_worker(one_worker)
    assert pid == before
    os.kill(pid, signal.SIGKILL)
    response = job.join(90)
    assert response.status_code == 200, (response.text[:500], one_worker.log_tail())
    assert response.json()["dof"] == 249  # 249 speeds and 124 torsions, less 124 gear constraints
    (after,) = pool_back(one_worker, 1)
    assert after != before
    assert f"worker {before} ended during a job (killed by SIGKILL); the job goes to another worker" in (
        one_worker.log_text()
    )


def test_a_job_whose_second_worker_dies_too_is_a_503_worker_failed(one_worker: Server) -> None:
    (first,) = pool_back(one_worker, 1)
    job = Background(one_worker.base_url, slow_chain(600))
    assert the_busy_worker(one_worker) == first
    os.kill(first, signal.SIGKILL)

    def second_took_it() -> int | None:  # the replacement is warmed up, ready, and has the job again
        pids = one_worker.worker_pids() or set()
        if len(pids) == 1 and first not in pids:
            (pid,) = pids
            if f"worker {pid} ready" in one_worker.log_text() and health(one_worker)["idle_workers"] == 0:
                return pid
        return None

    second = wait_for("the replacement takes the job again", second_took_it, START_LIMIT, one_worker)
    os.kill(second, signal.SIGKILL)
    body = assert_error(job.join(30), 503, "worker_failed")
    assert "killed by SIGKILL" in body["message"] and "again" in body["message"], body["message"]
    pool_back(one_worker, 1, old={first, second})
    with httpx.Client(base_url=one_worker.base_url, timeout=30.0) as c:  # and the service computes again
        assert c.post("/api/v1/model", json=paper()).json()["dof"] == 4


def send_and_leave(server: Server, doc: dict[str, Any]) -> socket.socket:
    """POST the document on a raw connection and return it open (the answer unread)."""
    body = json.dumps(doc).encode()
    sock = socket.create_connection(("127.0.0.1", int(server.base_url.rsplit(":", 1)[1])), timeout=10)
    head = (
        "POST /api/v1/model HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
        f"Content-Length: {len(body)}\r\nX-Request-ID: leaving-client\r\n\r\n"
    )
    sock.sendall(head.encode() + body)
    return sock


def test_a_client_that_leaves_frees_its_worker(one_worker: Server) -> None:
    (first,) = pool_back(one_worker, 1)
    sock = send_and_leave(one_worker, slow_chain(600))  # seconds of work, if it were left to run
    assert the_busy_worker(one_worker) == first
    left = time.monotonic()
    sock.close()  # what the editor's Cancel does: the fetch is aborted, the connection closed

    wait_for(
        "the abandoned job's worker is stopped",
        lambda: first not in (one_worker.worker_pids() or set()),
        3.0,
        one_worker,
    )
    stopped = time.monotonic() - left
    pool_back(one_worker, 1, old={first})
    start = time.perf_counter()
    with httpx.Client(base_url=one_worker.base_url, timeout=30.0) as c:
        response = c.post("/api/v1/model", json=paper())
    served = time.perf_counter() - start
    assert response.status_code == 200 and response.json()["dof"] == 4
    assert served < 1.0, f"the next request took {served:.2f} s"
    assert stopped < 3.0
    log = [json.loads(line) for line in one_worker.log_text().splitlines() if line.startswith('{"event": "request"')]
    assert any(entry["request_id"] == "leaving-client" and entry["status"] == 499 for entry in log), log[-5:]


def test_fresh_and_replaced_workers_are_warm(one_worker: Server) -> None:
    """A new worker computes a small real model before it takes jobs: its first request costs what later ones do.
    Without the warm-up the first paper example of a replaced worker took 0.25-0.8 s against 30-60 ms warm, far past
    the bound below; two replacements, so that one slow moment of a shared machine is forgiven."""

    def first_and_warm() -> tuple[float, float]:
        times = []
        with httpx.Client(base_url=one_worker.base_url, timeout=30.0) as c:
            for _ in range(6):
                start = time.perf_counter()
                response = c.post("/api/v1/model", json=paper())  # symbolic and numeric, uncached
                times.append(time.perf_counter() - start)
                assert response.status_code == 200, response.text[:300]
        return times[0], statistics.median(times[1:])

    trials = []
    for _ in range(2):
        (pid,) = pool_back(one_worker, 1)
        os.kill(pid, signal.SIGKILL)  # an idle worker dies: it is replaced, and the replacement warmed up
        pool_back(one_worker, 1, old={pid})
        first, warm = first_and_warm()
        trials.append(f"first {first * 1000:.0f} ms, warm {warm * 1000:.0f} ms")
        if first < 2 * warm + 0.015:
            return
    pytest.fail(f"the first request of a replaced worker is slow: {trials}")


# -- 3. the memory limit; 6. the response limit ----------------------------------------------------------------------

MEMORY_MB = 250  # a warmed-up worker is ~110 MB resident; the 600-shaft symbolic chain needs over 500 MB dense
# (format=dense: sparse, the default for its matrices, it peaks at ~260 MB)
RESPONSE_BYTES = 2_000_000


@pytest.fixture(scope="module")
def limits() -> Iterator[Server]:
    settings = {
        "GEARSPACE_WORKERS": "1",
        "GEARSPACE_TIMEOUT_SECONDS": "60",
        "GEARSPACE_MAX_COMPONENTS": MANY_COMPONENTS,
        "GEARSPACE_WORKER_MEMORY_MB": str(MEMORY_MB),
        "GEARSPACE_MAX_RESPONSE_BYTES": str(RESPONSE_BYTES),
    }
    with running_server(settings) as live:
        yield live


def test_a_job_past_the_memory_limit_is_422_and_its_worker_replaced(limits: Server) -> None:
    (before,) = pool_back(limits, 1)
    limit = Path(f"/proc/{before}/limits").read_text()
    data = re.search(r"Max data size\s+(\d+)", limit)  # the worker's own backstop (RLIMIT_DATA)
    assert data is not None and int(data.group(1)) < 2 * MEMORY_MB * 2**20, limit

    start = time.perf_counter()
    with httpx.Client(base_url=limits.base_url, timeout=60.0) as c:
        response = c.post("/api/v1/model", params={"format": "dense"}, json=slow_chain(600))
    elapsed = time.perf_counter() - start
    body = assert_error(response, 422, "computation_too_large")
    assert f"{MEMORY_MB} MB" in body["message"] and "GEARSPACE_WORKER_MEMORY_MB" in body["message"], body
    log = limits.log_text()
    assert f"worker {before} uses" in log and f"past its limit of {MEMORY_MB} MB" in log, limits.log_tail()
    assert "the job goes to another worker" not in log  # the cause is known: not retried as a crash
    assert elapsed < 20, elapsed

    pool_back(limits, 1, old={before})  # replaced, and small models fit
    with httpx.Client(base_url=limits.base_url, timeout=30.0) as c:
        assert c.post("/api/v1/model", json=paper()).json()["dof"] == 4
        checked = c.post("/api/v1/validate", json=slow_chain(600))  # /validate of it: numeric checks only, fits
        assert checked.status_code == 200 and checked.json()["valid"] is True, checked.text[:300]


def test_an_allocation_abort_in_the_worker_is_the_memory_limit(limits: Server) -> None:
    """FLINT and GMP abort() when an allocation fails (here: past the worker's RLIMIT_DATA): a worker ending by
    SIGABRT mid-job is reported as the memory limit, not retried as a crash."""
    (before,) = pool_back(limits, 1)
    job = Background(limits.base_url, slow_chain(249))
    assert the_busy_worker(limits) == before
    os.kill(before, signal.SIGABRT)
    body = assert_error(job.join(30), 422, "computation_too_large")
    assert f"{MEMORY_MB} MB" in body["message"]
    pool_back(limits, 1, old={before})


def test_an_answer_past_the_response_limit_is_422_with_its_size(limits: Server, two_workers: Server) -> None:
    doc = big_chain()
    with httpx.Client(base_url=two_workers.base_url, timeout=60.0) as c:  # the default limit, 20 MB
        full = c.post("/api/v1/model", params={"format": "dense"}, json=doc)
    assert full.status_code == 200
    with httpx.Client(base_url=limits.base_url, timeout=60.0) as c:
        body = assert_error(c.post("/api/v1/model", params={"format": "dense"}, json=doc), 422, "response_too_large")
        assert f"would be {len(full.content)} bytes" in body["message"], (len(full.content), body["message"])
        assert (
            f"limit of {RESPONSE_BYTES} bytes" in body["message"] and "GEARSPACE_MAX_RESPONSE_BYTES" in body["message"]
        )
        assert "?symbolic=false" in body["message"] and "symbolic_form=compact" in body["message"], body["message"]
        assert "?format=sparse" in body["message"], body["message"]
        numeric = c.post("/api/v1/model", params={"symbolic": "false", "format": "dense"}, json=doc)  # as suggested
        assert numeric.status_code == 200, numeric.text[:300]
        sparse = c.post("/api/v1/model", params={"format": "sparse"}, json=doc)  # the other suggestion
        assert sparse.status_code == 200 and len(sparse.content) <= RESPONSE_BYTES, sparse.text[:300]
        assert len(numeric.content) <= RESPONSE_BYTES
        assert numeric.json()["matrices"]["A"]["numeric"] == full.json()["matrices"]["A"]["numeric"]


# -- the answer the worker encodes is the documented one ---------------------------------------------------------


@pytest.mark.parametrize("preset", sorted(p.stem for p in EXAMPLES.glob("*.json")))
def test_the_encoded_answer_is_the_documented_model(client: Any, preset: str) -> None:
    """The model's JSON is encoded in the worker and sent as it is (no response_model pass on the event loop): it
    has exactly the documented fields, with the values validation would give them (in-process app, conftest.py)."""
    doc = json.loads((EXAMPLES / f"{preset}.json").read_text(encoding="utf-8"))
    response = client.post("/api/v1/model", json=doc)
    assert response.status_code == 200, response.text[:300]
    assert response.headers["content-type"] == "application/json"
    data = json.loads(response.content)
    assert list(data) == list(ModelResponse.model_fields), list(data)
    assert ModelResponse.model_validate(data).model_dump(mode="json") == data
    labels = {c["id"]: c.get("label") for c in doc["components"]}
    assert [s["label"] for s in data["states"]] == [labels[s["id"]] for s in data["states"]]


NEW_CODES = {"computation_too_large": "422", "response_too_large": "422", "worker_failed": "503"}


def test_the_new_codes_and_settings_are_documented(client: Any) -> None:
    """Every code is in the README's table of errors and in the OpenAPI responses of /api/v1/model; the new settings
    are in the README's configuration table; the decisions are in docs/service.md."""
    responses = client.get("/openapi.json").json()["paths"]["/api/v1/model"]["post"]["responses"]
    root = EXAMPLES.parents[1]
    readme = (root / "README.md").read_text(encoding="utf-8")
    table = dict(re.findall(r"^\| `([a-z_]+)`(?:, `[a-z_]+`)? \| (\d{3}) \|", readme, re.M))
    for code, status in NEW_CODES.items():
        assert code in responses[status]["description"], (code, responses[status]["description"])
        assert table.get(code) == status, (code, table)
    for variable in ("GEARSPACE_WORKER_MEMORY_MB", "GEARSPACE_MAX_RESPONSE_BYTES"):
        assert re.search(rf"^\| `{variable}` \|", readme, re.M), variable
    service = (root / "docs" / "service.md").read_text(encoding="utf-8")
    assert all(code in service for code in NEW_CODES)
