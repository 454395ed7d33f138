"""`POST /api/v1/model?format=dense|sparse|auto` (issue 9): sparse answers of large drivetrains."""

from __future__ import annotations

import json
from typing import Any

import pytest

import gearspace
from gearspace.api.models import ModelResponse
from gearspace.core.matrix import SPARSE_ABOVE
from tests.api.support import JSON, MATRICES, TestClient, assert_error, example, serve, strict_json
from tests.cases import chain


def post(client: TestClient, doc: Any, **params: str) -> tuple[dict[str, Any], int]:
    response = client.post("/api/v1/model", params=params, content=json.dumps(doc), headers=JSON)
    assert response.status_code == 200, response.text[:1000]
    body: dict[str, Any] = strict_json(response.content)
    return body, len(response.content)


def dense_of(sparse: dict[str, Any], zero: Any) -> list[list[Any]]:
    rows, cols = sparse["shape"]
    grid = [[zero] * cols for _ in range(rows)]
    for i, j, value in sparse["entries"]:
        grid[i][j] = value
    return grid


def assert_same_answer(dense: dict[str, Any], sparse: dict[str, Any]) -> None:
    assert {k: v for k, v in dense.items() if k != "matrices"} == {k: v for k, v in sparse.items() if k != "matrices"}
    assert list(sparse["matrices"]) == list(dense["matrices"])
    for name, d in dense["matrices"].items():
        s = sparse["matrices"][name]
        assert (d["format"], s["format"]) == ("dense", "sparse"), name
        assert (s["rows"], s["cols"], s["latex"]) == (d["rows"], d["cols"], d["latex"])
        for part, zero in (("numeric", 0.0), ("symbolic", "0")):
            if d[part] is None:
                assert s[part] is None, (name, part)
                continue
            assert s[part]["shape"] == [len(d["rows"]), len(d["cols"])], (name, part)
            assert all(value not in (0, "0") for _, _, value in s[part]["entries"]), (name, part)
            assert dense_of(s[part], zero) == d[part], (name, part)


def test_dense_sparse_and_auto_answers_of_the_paper_example(client: TestClient) -> None:
    doc = example("paper_fig3")
    dense, _ = post(client, doc, format="dense")
    sparse, _ = post(client, doc, format="sparse")
    auto, _ = post(client, doc)
    assert auto == dense  # every matrix is small: auto answers dense
    assert_same_answer(dense, sparse)
    assert sparse["matrices"]["J_x"]["numeric"]["entries"][:2] == [[0, 0, 1.0], [1, 1, 1.0]]
    # the service's bytes are the documented model's (the union of dense and sparse validates both ways)
    for body in (dense, sparse):
        assert ModelResponse.model_validate(body).model_dump(mode="json") == body
    # the same as in process
    model = gearspace.build_model(doc)
    in_process = json.loads(json.dumps(model.to_dict(format="sparse")))
    assert {name: sparse["matrices"][name] for name in MATRICES} == in_process["matrices"]


def test_symbolic_and_expanded_sparse_answers(client: TestClient) -> None:
    doc = example("simple_planetary")
    for query in ({"symbolic_form": "expanded"}, {"numeric": "false"}, {"symbolic": "false"}):
        dense, _ = post(client, doc, format="dense", **query)
        sparse, _ = post(client, doc, format="sparse", **query)
        assert_same_answer(dense, sparse)


def test_auto_answers_sparse_above_10000_entries_and_says_so(client: TestClient) -> None:
    doc = chain(140, symbolic=False)  # 281 components; A is 141 x 141 = 19,881 entries
    auto, auto_size = post(client, doc, symbolic="false")
    dense, dense_size = post(client, doc, symbolic="false", format="dense")
    sparse, sparse_size = post(client, doc, symbolic="false", format="sparse")
    for name, matrix in auto["matrices"].items():
        rows, cols = len(matrix["rows"]), len(matrix["cols"])
        chosen = "sparse" if rows * cols > SPARSE_ABOVE else "dense"
        assert matrix["format"] == chosen, name
        assert matrix == (sparse if chosen == "sparse" else dense)["matrices"][name], name
    assert auto_size < dense_size
    assert auto["matrices"]["A"]["format"] == "sparse" and auto["matrices"]["C"]["format"] == "dense"
    assert all(m["format"] == "dense" for m in dense["matrices"].values())
    assert_same_answer(dense, sparse)
    assert sparse_size * 5 < dense_size, (sparse_size, dense_size)


def test_the_cache_keeps_each_format_apart(client: TestClient) -> None:
    doc = chain(141, symbolic=False)
    first, _ = post(client, doc, symbolic="false", format="dense")
    again, _ = post(client, doc, symbolic="false", format="sparse")
    assert first["matrices"]["A"]["format"] == "dense" and again["matrices"]["A"]["format"] == "sparse"
    assert post(client, doc, symbolic="false", format="dense")[0] == first


def test_an_unknown_format_is_422_invalid_request(client: TestClient) -> None:
    for value in ("coo", "Sparse", ""):
        response = client.post("/api/v1/model", params={"format": value}, json=example("paper_fig3"))
        body = assert_error(response, 422, "invalid_request")
        assert "format" in body["message"], body


@pytest.mark.slow  # a 1,000-shaft chain through the service
def test_a_1000_shaft_chain_answers_sparse_and_small() -> None:
    doc = chain(1000, symbolic=False)  # 2,001 components
    with serve(workers=1, max_components=2500) as client:
        body, size = post(client, doc, symbolic="false")  # auto
        nonzeros = sum(len(m["numeric"]["entries"]) for m in body["matrices"].values() if m["format"] == "sparse")
        assert body["matrices"]["A"]["format"] == "sparse" and body["matrices"]["A"]["numeric"]["shape"] == [1001, 1001]
        labels = sum(len(json.dumps([m["rows"], m["cols"]])) for m in body["matrices"].values())
        # about 30 bytes per "[i,j,value]," plus the labels, instead of 16 million dense entries (> 20 MB)
        assert size < 45 * nonzeros + labels + 20_000, (size, nonzeros, labels)
        assert size < 1_000_000, size
        dense = client.post("/api/v1/model", params={"symbolic": "false", "format": "dense"}, json=doc)
        message = assert_error(dense, 422, "response_too_large")["message"]
        assert "?format=sparse" in message, message
