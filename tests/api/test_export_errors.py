"""`POST /api/v1/export` answers each way an export fails by its cause (issue 17), not by a base class:

* parameters without a value (``MissingValues``), a value the format cannot write (``NotRepresentable``): the
  request's problem, 422 ``invalid_request``;
* no C compiler (``CompilerUnavailable``), the compiler past its time (``CompilerTimedOut``): the server's, 503
  ``worker_failed`` saying which;
* C that does not compile (``CompileFailed``), or any other exception (``RecursionError``, ``NotImplementedError``,
  a ``ValueError`` or ``RuntimeError`` of a bug): a bug, 500 ``internal_error`` with the request id.

Where a real fault needs a real machine (a compiler that rejects the C), a real worker runs it: ``$CC`` a script
that fails. The others run the export job in this process, with the exporter replaced (``jobs.export``), behind
the app's real routes: the pool's ``run`` answers as a worker does (``workers.job_reply``).
"""

from __future__ import annotations

import json
import stat
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi import FastAPI

from gearspace.api import jobs
from gearspace.api.workers import WorkerFailed, job_reply
from gearspace.export import (
    CompileFailed,
    CompilerTimedOut,
    CompilerUnavailable,
    MissingValues,
    NotRepresentable,
)
from tests.api.support import JSON, TestClient, assert_error, example, serve, unique_paper

REQUEST_ID = "export-fault-1"


@pytest.fixture
def exporter_raising(app: FastAPI, monkeypatch: pytest.MonkeyPatch) -> Iterator[Callable[[BaseException], None]]:
    """Make the session app's export jobs run here, their exporter raising the exception given."""

    async def in_this_process(kind: str, payload: dict[str, Any], request_id: str | None = None) -> Any:
        status, value = job_reply(kind, payload)
        if status != "ok":
            raise WorkerFailed(value)  # as WorkerPool.run does with a worker's ("error", text)
        return value

    def raising(exc: BaseException) -> None:
        def export(model: Any, format: str) -> Any:
            raise exc

        monkeypatch.setattr(jobs, "export", export)

    monkeypatch.setattr(app.state.pool, "run", in_this_process)
    yield raising


def post(client: TestClient, format: str = "fmu") -> Any:
    return client.post(
        "/api/v1/export",
        params={"format": format},
        content=json.dumps(unique_paper()),  # never answered from the cache
        headers={**JSON, "X-Request-ID": REQUEST_ID},
    )


@pytest.mark.parametrize(
    "exc",
    [
        MissingValues("The fmu export needs a value for every parameter; 1 parameter has no value: J_1.", ["J_1"]),
        NotRepresentable("The Modelica package cannot write the value inf of A[0][0]."),
    ],
)
def test_a_request_problem_is_422(client: TestClient, exporter_raising: Any, exc: Exception) -> None:
    exporter_raising(exc)
    body = assert_error(post(client), 422, "invalid_request")
    assert body["message"] == str(exc)


def test_no_compiler_is_503_saying_so(client: TestClient, exporter_raising: Any) -> None:
    exporter_raising(CompilerUnavailable("This machine has no C compiler: it cannot build FMUs."))
    body = assert_error(post(client), 503, "worker_failed")
    assert "no C compiler" in body["message"] and "Nothing is wrong with the request" in body["message"]


def test_a_compiler_time_out_is_503_saying_so(client: TestClient, exporter_raising: Any) -> None:
    exporter_raising(CompilerTimedOut("The C compiler cc did not build the FMU within 120 s; it was stopped."))
    body = assert_error(post(client), 503, "worker_failed")
    assert "in time" in body["message"] and "within 120 s" in body["message"], body["message"]
    assert "no C compiler" not in body["message"]


@pytest.mark.parametrize(
    "exc",
    [
        CompileFailed("The C compiler cc failed to build the FMU:\nmodel.c:1: error: expected ';'"),
        RecursionError("maximum recursion depth exceeded"),
        NotImplementedError("not written yet"),
        ValueError("a bug's ValueError"),  # no longer a 422: only the export's own request problems are
        RuntimeError("a bug's RuntimeError"),  # no longer a 503
    ],
)
def test_a_bug_is_500_with_the_request_id(client: TestClient, exporter_raising: Any, exc: Exception) -> None:
    exporter_raising(exc)
    response = post(client)
    body = assert_error(response, 500, "internal_error")
    assert body["request_id"] == REQUEST_ID == response.headers["x-request-id"]
    assert type(exc).__name__ in body["message"] and str(exc) in body["message"]


def test_the_other_formats_map_the_same(client: TestClient, exporter_raising: Any) -> None:
    exporter_raising(MissingValues("The matlab export needs a value for every parameter.", ["J_1"]))
    assert_error(post(client, "matlab"), 422, "invalid_request")
    exporter_raising(KeyError("w9"))
    assert_error(post(client, "python-control"), 500, "internal_error")


@pytest.mark.slow  # a real worker with a failing compiler
def test_generated_c_that_does_not_compile_is_500_on_a_real_worker(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """A compiler that rejects the C (here ``$CC``, a script that fails as cc would): a bug of Gearspace."""
    cc = tmp_path / "cc"
    cc.write_text("#!/bin/sh\necho 'model.c:1:1: error: expected declaration' >&2\nexit 1\n", encoding="utf-8")
    cc.chmod(cc.stat().st_mode | stat.S_IXUSR)
    monkeypatch.setenv("CC", str(cc))  # the workers start with it
    with serve(workers=1) as client:
        response = client.post(
            "/api/v1/export",
            params={"format": "fmu"},
            content=json.dumps(example("paper_fig3")),
            headers={**JSON, "X-Request-ID": REQUEST_ID},
        )
        body = assert_error(response, 500, "internal_error")
        assert body["request_id"] == REQUEST_ID
        assert "CompileFailed" in body["message"] and "expected declaration" in body["message"], body["message"]
        matlab = client.post(
            "/api/v1/export", params={"format": "matlab"}, content=json.dumps(example("paper_fig3")), headers=JSON
        )
        assert matlab.status_code == 200  # the worker serves on
