"""Every code the service answers, provoked through the API, and documented.

Two enums hold every code: ``ErrorCode`` (the ``code`` of an error answer) and ``Code`` (the ``code``
of a diagnostic). Each member has an entry in a table below: a request (or a fault) that makes the
service answer it. The walk sends each and checks the answer: the status that goes with the code, the
body as ``ErrorResponse`` documents it, its ``request_id`` the request's own ``X-Request-ID``; a
member without an entry fails it. The cheap ones go to the session app (conftest.py); the faults
are real, on live servers (tests/live.py) whose settings make them happen: a worker killed twice, an
allocation abort, a one-second time limit, a queue past its limit, a client that leaves. Only
``internal_error`` needs a broken deployment (an editor file the server cannot read), since no input
reaches it.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import signal
import socket
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest

from gearspace import Code
from gearspace.api import Settings, create_app
from gearspace.api.errors import ErrorCode
from gearspace.api.models import ErrorResponse
from tests.api.live_support import (
    Posting,
    access_log,
    live_post,
    paper,
    pool_back,
    slow_chain,
    the_busy_worker,
    vary,
    wait_for,
)
from tests.api.support import (
    JSON,
    MAX_BODY_BYTES,
    MAX_COMPONENTS,
    TestClient,
    slow_document,
    strict_json,
    without_values,
)
from tests.helpers import ROOT, clutch, document, flex, gear, ground, planetary, shaft, sym, torque
from tests.live import Server, running_server

# -- where the codes are provoked -----------------------------------------------------------------------------------


class Services:
    """The session app, and the live servers and the broken deployment, each started when a code first needs it."""

    def __init__(self, client: TestClient, stack: contextlib.ExitStack, tmp: Path) -> None:
        self.client = client
        self._stack = stack
        self._tmp = tmp
        self._faults: Server | None = None
        self._hurried: Server | None = None
        self._deployment: TestClient | None = None

    @property
    def faults(self) -> Server:
        """One worker with a minute's time limit; room for long chains; answers of at most 8 KiB."""
        if self._faults is None:
            settings = {
                "GEARSPACE_WORKERS": "1",
                "GEARSPACE_TIMEOUT_SECONDS": "60",
                "GEARSPACE_MAX_COMPONENTS": "5000",
                "GEARSPACE_MAX_RESPONSE_BYTES": str(RESPONSE_BYTES),
            }
            self._faults = self._stack.enter_context(running_server(settings))
        return self._faults

    @property
    def hurried(self) -> Server:
        """One worker with a one-second time limit (and so a two-second queue)."""
        if self._hurried is None:
            self._hurried = self._stack.enter_context(
                running_server({"GEARSPACE_WORKERS": "1", "GEARSPACE_TIMEOUT_SECONDS": "1"})
            )
        return self._hurried

    @property
    def deployment(self) -> TestClient:
        """CORS open to one origin, and an editor build with a file the server cannot read (a symlink loop). Nothing
        computes there, so it runs without its lifespan."""
        if self._deployment is None:
            editor = self._tmp / "editor"
            (editor / "assets").mkdir(parents=True)
            (editor / "index.html").write_text("<!doctype html><title>Gearspace</title>", encoding="utf-8")
            os.symlink("loop.js", editor / "assets" / "loop.js")
            app = create_app(Settings(workers=1, editor_dir=editor, cors_origins=[EDITOR_ORIGIN]))
            self._deployment = TestClient(app, raise_server_exceptions=False)
        return self._deployment


@pytest.fixture(scope="module")
def services(client: TestClient, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Services]:
    with contextlib.ExitStack() as stack:
        yield Services(client, stack, tmp_path_factory.mktemp("deployment"))


EDITOR_ORIGIN = "http://editor.example"
RESPONSE_BYTES = 8192  # the paper example's full answer is 12 KiB
PAIR = (shaft("a"), shaft("b"), gear("g", "a", "b", 10, 20))


@dataclass
class Seen:
    """What the service answered: the status and the body (None where no client receives one: then the code as the
    access log records it)."""

    status: int
    code: str
    request_id: str | None
    body: dict[str, Any] | None
    header_id: str | None = None


def seen(response: httpx.Response) -> Seen:
    assert response.headers["content-type"].startswith("application/json"), (response.status_code, response.text)
    body = strict_json(response.content)
    assert isinstance(body, dict), body
    return Seen(
        response.status_code, body.get("code", ""), body.get("request_id"), body, response.headers["x-request-id"]
    )


# -- ErrorCode: one provoking request each ---------------------------------------------------------------------------


def computation_timeout(s: Services, rid: str) -> Seen:
    pool_back(s.hurried, 1)
    return seen(live_post(s.hurried, "/api/v1/model", slow_document(), rid))


def computation_too_large(s: Services, rid: str) -> Seen:
    """FLINT and GMP abort() when an allocation fails: a worker ending by SIGABRT is past its memory limit."""
    (worker,) = pool_back(s.faults, 1)
    job = Posting(s.faults, slow_chain(249), rid)
    assert the_busy_worker(s.faults) == worker
    os.kill(worker, signal.SIGABRT)
    return seen(job.join(30))


def client_disconnected(s: Services, rid: str) -> Seen:
    """No client receives it: the access log records it."""
    (worker,) = pool_back(s.faults, 1)
    body = json.dumps(slow_chain(600)).encode()
    port = int(s.faults.base_url.rsplit(":", 1)[1])
    with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
        head = (
            "POST /api/v1/model HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
            f"Content-Length: {len(body)}\r\nX-Request-ID: {rid}\r\n\r\n"
        )
        sock.sendall(head.encode() + body)
        assert the_busy_worker(s.faults) == worker
    (entry,) = wait_for("the access log line of the client that left", lambda: access_log(s.faults, rid), 5, s.faults)
    return Seen(entry["status"], entry["code"], entry["request_id"], None)


def service_busy(s: Services, rid: str) -> Seen:
    """Three slow jobs for one worker: the first runs into the time limit (1 s), the second gets the worker only once
    its replacement is up, the third waits past the queue limit (2 s) whatever happens."""
    pool_back(s.hurried, 1)
    jobs = [Posting(s.hurried, vary(slow_document()), f"{rid}.{i}") for i in range(3)]
    answers = [seen(job.join(30)) for job in jobs]
    codes = sorted(a.code for a in answers)
    assert codes.count("service_busy") >= 1 and set(codes) <= {"service_busy", "computation_timeout"}, codes
    return next(a for a in answers if a.code == "service_busy")


def worker_failed(s: Services, rid: str) -> Seen:
    (first,) = pool_back(s.faults, 1)
    job = Posting(s.faults, slow_chain(600), rid)
    assert the_busy_worker(s.faults) == first
    os.kill(first, signal.SIGKILL)

    def second_took_it() -> int | None:  # the replacement is warmed up, ready, and has the job again
        pids = s.faults.worker_pids() or set()
        if len(pids) == 1 and first not in pids:
            (pid,) = pids
            if f"worker {pid} ready" in s.faults.log_text():
                with httpx.Client(base_url=s.faults.base_url, timeout=5) as c:
                    if s.faults.health(c)["idle_workers"] == 0:
                        return pid
        return None

    second = wait_for("the replacement takes the job again", second_took_it, 30, s.faults)
    os.kill(second, signal.SIGKILL)
    answer = seen(job.join(30))
    log = s.faults.log_text()
    assert f"worker {first} ended during a job (killed by SIGKILL); the job goes to another worker (request {rid})" in (
        log
    ), s.faults.log_tail()
    assert f"worker {second} ended during a job (killed by SIGKILL) again (request {rid})" in log, s.faults.log_tail()
    return answer


def preflight(s: Services, rid: str) -> Seen:
    headers = {"Origin": "http://evil.example", "Access-Control-Request-Method": "POST", "X-Request-ID": rid}
    return seen(s.deployment.options("/api/v1/model", headers=headers))


ERROR_CODES: dict[ErrorCode, Callable[[Services, str], Seen]] = {
    ErrorCode.INVALID_JSON: lambda s, rid: seen(
        s.client.post("/api/v1/model", content=b'{"schema_version": 1,', headers={**JSON, "X-Request-ID": rid})
    ),
    ErrorCode.CORS_REJECTED: preflight,
    ErrorCode.PAYLOAD_TOO_LARGE: lambda s, rid: seen(
        s.client.post("/api/v1/validate", content=b" " * (MAX_BODY_BYTES + 1), headers={**JSON, "X-Request-ID": rid})
    ),
    ErrorCode.INVALID_TOPOLOGY: lambda s, rid: seen(
        s.client.post("/api/v1/model", json=document(*PAIR, shaft("lonely")), headers={"X-Request-ID": rid})
    ),
    ErrorCode.TOO_MANY_COMPONENTS: lambda s, rid: seen(
        s.client.post(
            "/api/v1/model",
            json=document(*[shaft(f"s{i}") for i in range(MAX_COMPONENTS + 1)]),
            headers={"X-Request-ID": rid},
        )
    ),
    ErrorCode.COMPUTATION_TIMEOUT: computation_timeout,
    ErrorCode.COMPUTATION_TOO_LARGE: computation_too_large,
    ErrorCode.RESPONSE_TOO_LARGE: lambda s, rid: seen(live_post(s.faults, "/api/v1/model", paper(), rid)),
    ErrorCode.INVALID_REQUEST: lambda s, rid: seen(
        s.client.post("/api/v1/model?symbolic_form=pretty", json=document(*PAIR), headers={"X-Request-ID": rid})
    ),
    ErrorCode.NOT_FOUND: lambda s, rid: seen(s.client.get("/api/v1/nothing", headers={"X-Request-ID": rid})),
    ErrorCode.PRESET_NOT_FOUND: lambda s, rid: seen(
        s.client.get("/api/v1/presets/nope", headers={"X-Request-ID": rid})
    ),
    ErrorCode.METHOD_NOT_ALLOWED: lambda s, rid: seen(s.client.get("/api/v1/model", headers={"X-Request-ID": rid})),
    ErrorCode.CLIENT_DISCONNECTED: client_disconnected,
    ErrorCode.SERVICE_BUSY: service_busy,
    ErrorCode.WORKER_FAILED: worker_failed,
    ErrorCode.INTERNAL_ERROR: lambda s, rid: seen(s.deployment.get("/assets/loop.js", headers={"X-Request-ID": rid})),
}


def check_error_code(s: Services, code: ErrorCode) -> None:
    rid = f"walk-{code.value}"
    answer = ERROR_CODES[code](s, rid)
    assert (answer.status, answer.code) == (code.status, code.value), answer
    assert answer.request_id is not None and answer.request_id.startswith(rid), answer
    if answer.body is not None:
        assert answer.header_id == answer.request_id, answer
        assert isinstance(answer.body["message"], str) and answer.body["message"], answer
        assert ErrorResponse.model_validate(answer.body).model_dump(mode="json", exclude_none=True) == answer.body
    if code is ErrorCode.TOO_MANY_COMPONENTS:
        assert answer.body is not None
        assert [e["code"] for e in answer.body["errors"]] == [Code.TOO_MANY_COMPONENTS.value], answer.body


# -- Code: one provoking document each (through /api/v1/validate, or /model) ------------------------------------------------


def _without(doc: dict[str, Any], index: int, *keys: str) -> dict[str, Any]:
    node = doc["components"][index]
    for key in keys[:-1]:
        node = node[key]
    del node[keys[-1]]
    return doc


def _port(doc: dict[str, Any], index: int, port: str, value: Any) -> dict[str, Any]:
    doc["components"][index]["ports"][port] = value
    return doc


def _with(doc: dict[str, Any], **fields: Any) -> dict[str, Any]:
    return {**doc, **fields}


def _planetary_set(**teeth: Any) -> tuple[dict[str, Any], ...]:
    return (
        shaft("s"),
        shaft("c"),
        shaft("r"),
        planetary("p", sun="s", carrier="c", ring="r", **teeth),
    )


DIAGNOSTICS: dict[Code, Any] = {
    Code.INVALID_DOCUMENT: [1, 2],
    Code.TOO_MANY_PROBLEMS: document(*PAIR, *[shaft(f"lonely{i}") for i in range(300)]),
    Code.TOO_MANY_COMPONENTS: document(*[shaft(f"s{i}") for i in range(MAX_COMPONENTS + 1)]),
    Code.UNSUPPORTED_SCHEMA_VERSION: _with(document(*PAIR), schema_version=99),
    Code.MISSING_FIELD: {"components": list(PAIR)},
    Code.UNKNOWN_FIELD: _with(document(*PAIR), colour="red"),
    Code.INVALID_FIELD: document(*PAIR, name=5),
    Code.INVALID_ID: document(shaft("1st shaft")),
    Code.DUPLICATE_ID: document(*PAIR, shaft("a")),
    Code.UNKNOWN_COMPONENT_TYPE: document(*PAIR, {"id": "x", "type": "belt_drive"}),
    Code.MISSING_PORT: _without(document(*PAIR), 2, "ports", "secondary"),
    Code.INVALID_PORT: _port(document(*PAIR), 2, "secondary", 7),
    Code.UNKNOWN_SHAFT: document(shaft("a"), gear("g", "a", "nowhere", 10, 20)),
    Code.NOT_A_RIGID_SHAFT: document(shaft("a"), shaft("b"), flex("f", "a", "b"), gear("g", "a", "f", 10, 20)),
    Code.NOT_A_FLEXIBLE_SHAFT: document(*PAIR, {"id": "t", "type": "torsion_sensor", "ports": {"flexible_shaft": "a"}}),
    Code.SAME_SHAFT_TWICE: document(shaft("a"), gear("g", "a", "a", 10, 20)),
    Code.PLANET_COUNT_MISMATCH: document(
        shaft("s"),
        shaft("c"),
        shaft("r"),
        planetary("p", sun="s", carrier="c", ring="r", planets=[None, None], z_sun=20, z_ring=60, z_planets=[20]),
    ),
    Code.UNCONNECTED_COMPONENT: document(*PAIR, shaft("lonely")),
    Code.MISSING_PARAMETER: _without(document(*PAIR), 0, "inertia"),
    Code.INVALID_PARAMETER: document(shaft("a", "heavy"), shaft("b"), PAIR[2]),
    Code.INVALID_SYMBOL_NAME: document(shaft("a", {"symbol": "__import__('os')"}), shaft("b"), PAIR[2]),
    Code.NEGATIVE_PARAMETER: document(shaft("a", -1), shaft("b"), PAIR[2]),
    Code.NONPOSITIVE_STIFFNESS: document(shaft("a"), shaft("b"), flex("f", "a", "b", stiffness=0)),
    Code.INVALID_TEETH_COUNT: document(shaft("a"), shaft("b"), gear("g", "a", "b", 0, 20)),
    Code.PARAMETER_TOO_LARGE: document(shaft("a", 1e300), shaft("b"), PAIR[2]),
    Code.CONFLICTING_SYMBOL_VALUES: document(shaft("a", sym("J", 1)), shaft("b", sym("J", 2)), PAIR[2]),
    Code.UNKNOWN_STATE: document(*PAIR, state_priority=["zz"]),
    Code.NOT_A_STATE: document(*PAIR, state_priority=["g"]),
    Code.DUPLICATE_STATE: document(*PAIR, state_priority=["a", "a"]),
    Code.INVALID_LAYOUT: document(*PAIR, layout={"a": {"x": "left", "y": 0}}),
    Code.SINGULAR_MASS_MATRIX: document(
        shaft("m", 1), shaft("a", 0), shaft("b", 0), gear("g", "a", "b", 10, 20), flex("f", "m", "a")
    ),
    Code.REDUNDANT_CONSTRAINT: document(
        shaft("a"), shaft("b"), gear("g1", "a", "b", 10, 20), gear("g2", "a", "b", 15, 30)
    ),
    Code.LOCKED_SHAFTS: document(shaft("a"), shaft("b"), gear("g1", "a", "b", 10, 20), gear("g2", "a", "b", 10, 30)),
    Code.FULLY_LOCKED: document(shaft("a"), ground("gnd", "a")),
    Code.PLANETARY_TEETH_MISMATCH: document(*_planetary_set(z_sun=30, z_ring=80, z_planets=[24])),
    Code.MISSING_VALUES: document(shaft("a", sym("J_a")), shaft("b", sym("J_b", 2)), PAIR[2]),
    Code.VALUE_DEPENDENT_STRUCTURE: document(
        shaft("a"),
        shaft("b"),
        gear("g1", "a", "b", sym("z_1", 10), sym("z_2", 20)),
        gear("g2", "a", "b", sym("z_3", 15), sym("z_4", 30)),
    ),
    Code.INEFFECTIVE_PLANETARY: document(
        shaft("s"), shaft("r"), planetary("p", sun="s", ring="r", z_sun=30, z_ring=78, z_planets=[24])
    ),
    Code.INVALID_SHIFT_TABLE: document(*PAIR, shift_table={"input": "a", "output": "b", "modes": "1st"}),
    Code.UNKNOWN_CLUTCH: document(*PAIR, shift_table={"modes": [{"name": "1", "engaged": ["nowhere"]}]}),
    Code.NOT_A_CLUTCH: document(*PAIR, shift_table={"modes": [{"name": "1", "engaged": ["g"]}]}),
    Code.DUPLICATE_MODE: document(
        *PAIR, shift_table={"modes": [{"name": "1", "engaged": []}, {"name": "1", "engaged": []}]}
    ),
    # 13 clutches: 8192 combinations to enumerate, above the limit of 4096
    Code.TOO_MANY_MODES: document(
        *PAIR,
        *[clutch(f"c{i}", "a", "b", False) for i in range(13)],
        shift_table={"input": "a", "output": "b", "modes": []},
    ),
    # the dynamic analysis: a spring between two free inertias without damping; a stiff one sampled too coarsely
    Code.UNDAMPED_MODES: document(shaft("a"), shaft("b"), flex("f", "a", "b", stiffness=100, damping=0)),
    Code.COARSE_TIME_GRID: document(shaft("a"), shaft("b", damping=0.1), flex("f", "a", "b", stiffness=1e9)),
    # a slip-phase shift (SLIP_SHIFTS): a clutch too weak to bring a driven shaft into step; one that locks and then
    # loses its torque capacity
    Code.CLUTCH_NOT_LOCKED: document(shaft("a", 0.5), shaft("b", 1.5), clutch("c", "a", "b", False), torque("T", "a")),
    Code.CLUTCH_SLIPS_AFTER_LOCK: document(
        shaft("a", 0.5), shaft("b", 1.5), clutch("c", "a", "b", False), torque("T", "a")
    ),
    # two engaged clutches side by side: their share of the torque is not fixed by the balance
    Code.INDETERMINATE_TORQUES: document(
        shaft("a"),
        shaft("b"),
        clutch("c1", "a", "b", True),
        clutch("c2", "a", "b", True),
        shift_table={"input": "a", "output": "b", "modes": [{"name": "both", "engaged": ["c1", "c2"]}]},
    ),
}
WARNINGS = {
    Code.REDUNDANT_CONSTRAINT,
    Code.LOCKED_SHAFTS,
    Code.FULLY_LOCKED,
    Code.PLANETARY_TEETH_MISMATCH,
    Code.MISSING_VALUES,
    Code.VALUE_DEPENDENT_STRUCTURE,
    Code.INEFFECTIVE_PLANETARY,
    Code.INDETERMINATE_TORQUES,
    Code.UNSTABLE_MODEL,
    Code.UNDAMPED_MODES,
    Code.COARSE_TIME_GRID,
    Code.CLUTCH_NOT_LOCKED,
    Code.CLUTCH_SLIPS_AFTER_LOCK,
    Code.CHECKS_INCOMPLETE,
}
# Found by the transmission analysis (/modes): an enumeration refused, a warning of one mode.
FROM_THE_MODES = {Code.TOO_MANY_MODES, Code.INDETERMINATE_TORQUES}
# Found by the dynamic analysis (/analysis with a time response).
FROM_THE_ANALYSIS = {Code.UNDAMPED_MODES, Code.COARSE_TIME_GRID}
# Found by a slip-phase shift (/analysis with shift.slip): the shift asked for.
_SLIP = {"from": [], "to": ["c"], "start": 0.5, "output": "b", "engine": "a"}
SLIP_SHIFTS: dict[Code, dict[str, Any]] = {
    Code.CLUTCH_NOT_LOCKED: {"slip": {**_SLIP, "clutch_torque": {"kind": "constant", "value": 10}}},
    Code.CLUTCH_SLIPS_AFTER_LOCK: {
        "slip": {**_SLIP, "clutch_torque": {"kind": "table", "points": [[0, 120], [1.0, 120], [1.1, 1]]}}
    },
}
for _shift in SLIP_SHIFTS.values():
    _shift.update(inputs={"T": {"kind": "constant", "value": 30}}, initial_state={"a": 50}, t_end=3, points=31)
# Found when the symbolic model is computed, not by /validate (whose checks compute at the values): /model warns.
FROM_THE_MODEL = {Code.VALUE_DEPENDENT_STRUCTURE}
# Not a document's diagnostic through the API: a body that is not JSON is the error answer of the same code (the
# diagnostic is what gearspace.load gives for a file); /validate's checks that did not finish; and an unstable
# model, which no document gives (every component is passive: tests/test_analysis.py changes a model by hand).
SPECIAL = {Code.INVALID_JSON, Code.CHECKS_INCOMPLETE, Code.UNSTABLE_MODEL}


def check_diagnostic_code(s: Services, code: Code) -> None:
    if code is Code.INVALID_JSON:
        answer = seen(s.client.post("/api/v1/validate", content=b"[1,", headers=JSON))
        assert (answer.status, answer.code) == (400, code.value), answer
        return
    if code is Code.CHECKS_INCOMPLETE:
        pool_back(s.hurried, 1)
        response = live_post(s.hurried, "/api/v1/validate", without_values(slow_document()), "walk-checks")
    elif code in FROM_THE_MODEL:
        response = s.client.post("/api/v1/model", json=DIAGNOSTICS[code])
    elif code is Code.UNSTABLE_MODEL:
        return
    elif code in SLIP_SHIFTS:
        body = {"topology": DIAGNOSTICS[code], "modes": False, "shift": SLIP_SHIFTS[code]}
        response = s.client.post("/api/v1/analysis", json=body)
        assert response.status_code == 200, response.text[:300]
        assert code.value in [d["code"] for d in strict_json(response.content)["warnings"]], response.text[:500]
        return
    elif code in FROM_THE_ANALYSIS:
        body = {"topology": DIAGNOSTICS[code], "time_response": {"kind": "simulation", "t_end": 1, "points": 11}}
        response = s.client.post("/api/v1/analysis", json=body)
        assert response.status_code == 200, response.text[:300]
        assert code.value in [d["code"] for d in strict_json(response.content)["warnings"]], response.text[:500]
        return
    elif code in FROM_THE_MODES:
        response = s.client.post("/api/v1/modes?enumerate=true", json=DIAGNOSTICS[code])
        if code in WARNINGS:
            assert response.status_code == 200, response.text[:300]
            codes = [d["code"] for mode in strict_json(response.content)["modes"] for d in mode["warnings"]]
        else:
            assert response.status_code == 422, response.text[:300]
            codes = [d["code"] for d in strict_json(response.content)["errors"]]
        assert code.value in codes, (code, response.text[:1000])
        return
    else:
        response = s.client.post("/api/v1/validate", json=DIAGNOSTICS[code])
    assert response.status_code == 200, response.text[:300]
    verdict = strict_json(response.content)
    found = "warnings" if code in WARNINGS else "errors"
    codes = [d["code"] for d in verdict[found]]
    assert code.value in codes, (code, verdict)


# -- the walks ---------------------------------------------------------------------------------------------------------


def test_every_code_has_a_provoking_request() -> None:
    assert set(ERROR_CODES) == set(ErrorCode), set(ErrorCode) ^ set(ERROR_CODES)
    assert set(DIAGNOSTICS) | SPECIAL == set(Code), set(Code) ^ (set(DIAGNOSTICS) | SPECIAL)


def walk(members: list[Any], check: Callable[[Any], None]) -> None:
    failures = {}
    for member in members:
        try:
            check(member)
        except (AssertionError, KeyError, pytest.fail.Exception) as exc:
            failures[member.value] = f"{type(exc).__name__}: {exc}"[:2000]
    assert not failures, "\n".join(f"{code}: {why}" for code, why in failures.items())


@pytest.mark.slow  # provokes every error code, worker faults included
def test_every_error_code_is_provoked_through_the_api(services: Services) -> None:
    """The walk of ErrorCode: the cheap codes first, then the live servers' (each server starts when first needed)."""
    walk(list(ErrorCode), lambda code: check_error_code(services, code))


@pytest.mark.slow  # provokes every diagnostic code through the API
def test_every_diagnostic_code_is_provoked_through_the_api(services: Services) -> None:
    walk(list(Code), lambda code: check_diagnostic_code(services, code))


# -- documented ------------------------------------------------------------------------------------------------------


def test_every_code_is_documented(client: TestClient) -> None:
    """In the OpenAPI spec (the enums of ErrorResponse.code and DiagnosticOut.code; each error code under a response of
    its status of some route) and in the README (a row of the error table with its status; the diagnostics table)."""
    spec = client.get("/openapi.json").json()
    schemas = spec["components"]["schemas"]
    assert schemas["ErrorResponse"]["properties"]["code"]["$ref"] == "#/components/schemas/ErrorCode"
    assert schemas["ErrorCode"]["enum"] == [c.value for c in ErrorCode]
    assert schemas["DiagnosticOut"]["properties"]["code"]["$ref"] == "#/components/schemas/Code"
    assert schemas["Code"]["enum"] == [c.value for c in Code]
    assert "request_id" in schemas["ErrorResponse"]["required"]
    documented: dict[str, set[str]] = {}
    for operations in spec["paths"].values():
        for operation in operations.values():
            for status, response in operation["responses"].items():
                for code in re.findall(r"`([a-z_]+)`", response.get("description", "")):
                    documented.setdefault(code, set()).add(status)
    for code in ErrorCode:
        assert str(code.status) in documented.get(code.value, set()), (code, documented.get(code.value))

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    table = dict(re.findall(r"^\| `([a-z_]+)` \| (\d{3}) \|", readme, re.M))
    assert table == {c.value: str(c.status) for c in ErrorCode}, table
    rows = re.findall(r"^\| [a-z ]+ \| (error|warning) \| (.+) \|$", readme, re.M)
    listed = {code: severity for severity, codes in rows for code in re.findall(r"(?:^|, )`([a-z_]+)`", codes)}
    assert listed == {c.value: ("warning" if c in WARNINGS else "error") for c in Code}, set(listed) ^ {
        c.value for c in Code
    }
