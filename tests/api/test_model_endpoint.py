"""`POST /api/v1/model` in process: the engine's answer (the paper example, numeric and symbolic text, every preset,
random documents, the query parameters), and its errors (a 422 carries the diagnostics /validate gives;
too_many_components).
"""

from __future__ import annotations

import copy
import json
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings

import gearspace
from tests.api.support import (
    JSON,
    MATRICES,
    MAX_COMPONENTS,
    PRESETS,
    TestClient,
    assert_error,
    engine,
    example,
    model,
    validate,
)
from tests.helpers import (
    assert_same,
    document,
    gear,
    planetary,
    shaft,
    substituted_answer,
    sym,
    torque,
)
from tests.strategies import broken_documents, topologies

# -- /model: the engine's answer ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def paper_engine() -> dict[str, Any]:
    return engine(example("paper_fig3"))


def test_model_of_the_paper_equals_the_engine(client: TestClient, paper_engine: dict[str, Any]) -> None:
    doc = example("paper_fig3")
    answer = model(client, doc)
    assert answer == paper_engine

    in_process = gearspace.build_model(copy.deepcopy(doc))
    assert answer["coordinates"] == ["w1", "w4", "w5", "fs"] == list(in_process.coordinates)
    assert answer["dof"] == 4
    assert [s["id"] for s in answer["states"]] == ["w1", "w4", "w5", "w2", "w3", "fs"]
    assert [s["label"] for s in answer["states"]][:2] == ["Engine and flywheel", "Left wheel (differential ring side)"]
    assert [u["id"] for u in answer["inputs"]] == ["T_engine", "T_wheel_L", "T_wheel_R"]
    assert [y["target"] for y in answer["outputs"]] == ["w1", "w4", "w5"]
    assert set(answer["matrices"]) == set(MATRICES)
    for name in MATRICES:
        matrix, expected = answer["matrices"][name], in_process[name]
        assert set(matrix) == {"rows", "cols", "format", "symbolic", "latex", "numeric"}
        assert matrix["format"] == "dense"  # auto: every matrix of the paper's example is small
        assert (matrix["rows"], matrix["cols"]) == (list(expected.rows), list(expected.cols))
        rows, cols = expected.shape
        # numbers: float64 of the in-process model, exactly (JSON keeps every double)
        assert expected.numeric is not None
        assert matrix["numeric"] == expected.numeric.tolist(), name
        assert len(matrix["numeric"]) == rows and all(len(r) == cols for r in matrix["numeric"])
        # symbolic text and LaTeX as in process (compact form), and sympy reads the text back
        assert matrix["symbolic"] == expected.symbolic_strings(), name
        assert matrix["latex"] == expected.latex
    # a few entries by hand (eq. 44 ff.): the differential carrier w3 turns at the mean of the wheel speeds
    assert answer["matrices"]["J_x"]["symbolic"][4][:3] == ["0", "z_pR/(z_pR + z_pS)", "z_pS/(z_pR + z_pS)"]
    assert [d["name"] for d in answer["definitions"]] == ["Delta_1", "Delta_2"]
    assert answer["matrices"]["A"]["symbolic"][0][0] == "(-d*z_ip**2 - d_1*z_is**2 - d_2*z_ip**2)/Delta_1"
    parsed = substituted_answer(answer, set(in_process.symbols))
    for name in MATRICES:
        assert_same(parsed[name], in_process[name].symbolic)


def test_expanded_form_has_no_definitions(client: TestClient) -> None:
    doc = example("paper_fig3")
    answer = model(client, doc, "?symbolic_form=expanded")
    assert answer["symbolic_form"] == "expanded" and answer["definitions"] == []
    assert (
        answer["matrices"]["A"]["symbolic"][0][0]
        == "(-d*z_ip**2 - d_1*z_is**2 - d_2*z_ip**2)/(J_1*z_is**2 + J_2*z_ip**2)"
    )
    in_process = gearspace.build_model(copy.deepcopy(doc))
    parsed = substituted_answer(answer, set(in_process.symbols))
    for name in MATRICES:
        assert_same(parsed[name], in_process[name].symbolic)
    assert_error(client.post("/api/v1/model?symbolic_form=pretty", json=doc), 422, "invalid_request")
    assert answer["matrices"]["J_x"]["numeric"][4][:3] == [0.0, 0.5, 0.5]
    assert "J_1" in answer["matrices"]["M_q"]["symbolic"][0][0]
    assert answer["matrices"]["M_q"]["numeric"][0][0] > 0.2


@pytest.mark.parametrize("preset", PRESETS)
def test_model_of_every_preset_equals_the_engine(client: TestClient, preset: str) -> None:
    assert model(client, example(preset)) == engine(example(preset))


@pytest.mark.parametrize(
    ("query", "options"),
    [
        ("?numeric=false", {"numeric": False}),
        ("?symbolic=false", {"symbolic": False}),
        ("?symbolic=false&numeric=false", {"symbolic": False, "numeric": False}),
        ("?symbolic=true&numeric=true", {}),
        ("?symbolic=0&numeric=1", {"symbolic": False}),
    ],
)
def test_model_query_parameters(client: TestClient, query: str, options: dict[str, bool]) -> None:
    doc = example("paper_fig3")
    answer = model(client, doc, query)
    assert answer == engine(doc, **options)
    symbolic, numeric = options.get("symbolic", True), options.get("numeric", True)
    for name in MATRICES:
        matrix = answer["matrices"][name]
        assert (matrix["symbolic"] is not None) is symbolic, (name, matrix)
        assert (matrix["latex"] is not None) is symbolic, (name, matrix)
        assert (matrix["numeric"] is not None) is numeric, (name, matrix)
    assert answer["dof"] == 4


@pytest.mark.parametrize("value", ["maybe", "2", ""])
def test_model_bad_query_parameter(client: TestClient, value: str) -> None:
    response = client.post("/api/v1/model", params={"symbolic": value}, json=example("paper_fig3"))
    body = assert_error(response, 422, "invalid_request")
    assert "symbolic" in body["message"]


def test_model_missing_values(client: TestClient) -> None:
    doc = example("paper_fig3")
    w1 = next(c for c in doc["components"] if c["id"] == "w1")
    del w1["inertia"]["value"]
    answer = model(client, doc)
    assert answer == engine(doc)
    assert all(answer["matrices"][name]["numeric"] is None for name in MATRICES)
    assert all(answer["matrices"][name]["symbolic"] is not None for name in MATRICES)
    missing = [w for w in answer["warnings"] if w["code"] == "missing_values"]
    assert len(missing) == 1, answer["warnings"]
    assert "J_1" in missing[0]["message"]
    assert missing[0]["components"] == ["w1"]
    assert missing[0]["severity"] == "warning"


@pytest.mark.slow  # property-based
@given(doc=topologies(max_shafts=5))
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
def test_model_of_random_topologies_equals_the_engine(client: TestClient, doc: dict[str, Any]) -> None:
    assert model(client, doc, "?symbolic=false") == engine(doc, symbolic=False)


# -- /model: errors --------------------------------------------------------------------------------------

BROKEN: dict[str, Any] = {
    "unknown shaft": document(shaft("a"), gear("g", "a", "nowhere", 10, 20), torque("T", "a")),
    "duplicate id": document(shaft("a"), shaft("a"), torque("T", "a")),
    "missing parameter": document({"id": "a", "type": "rigid_shaft", "inertia": 1}, torque("T", "a")),
    "several problems": document(shaft("a", inertia=-1), shaft("b"), gear("g", "a", "b", 0, 2.5), state_priority=["z"]),
    "singular mass matrix": document(shaft("a", inertia=0, damping=1), torque("T", "a")),
    "singular mass matrix and a warning": document(
        shaft("s"),
        shaft("r"),
        shaft("c"),
        planetary("p", sun="s", ring="r", carrier="c", z_sun=10, z_ring=50, z_planets=[10]),
        shaft("idle", inertia=0, damping=1),
        torque("T", "idle"),
    ),
    "singular at the given values": document(shaft("a", inertia=sym("J", 0), damping=1), torque("T", "a")),
    "not an object": [],
}


@pytest.mark.parametrize("name", BROKEN)
@pytest.mark.parametrize("query", ["", "?symbolic=false"])
def test_model_invalid_topology_carries_the_validate_diagnostics(client: TestClient, name: str, query: str) -> None:
    doc = BROKEN[name]
    expected = validate(client, doc)
    assert expected["valid"] is False
    response = client.post("/api/v1/model" + query, content=json.dumps(doc), headers=JSON)
    body = assert_error(response, 422, "invalid_topology")
    assert body["errors"] == expected["errors"]
    assert body["warnings"] == expected["warnings"]
    assert body["message"].startswith(expected["errors"][0]["message"])
    if len(expected["errors"]) > 1:
        assert f"{len(expected['errors']) - 1} more problem" in body["message"]


def test_model_422_warnings_equal_validate_without_numeric(client: TestClient) -> None:
    doc = document(shaft("a", inertia=0, damping=sym("d")), torque("T", "a"))
    expected = validate(client, doc)
    body = assert_error(
        client.post("/api/v1/model?numeric=false", content=json.dumps(doc), headers=JSON), 422, "invalid_topology"
    )
    assert body["errors"] == expected["errors"]
    assert body["warnings"] == expected["warnings"]


@pytest.mark.slow  # property-based
@given(doc=broken_documents())
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
def test_model_and_validate_agree_on_random_documents(client: TestClient, doc: Any) -> None:
    text = json.dumps(doc)  # may hold NaN or Infinity, which are not JSON: then both answer 400
    checked = client.post("/api/v1/validate", content=text, headers=JSON)
    response = client.post("/api/v1/model?symbolic=false", content=text, headers=JSON)
    if checked.status_code == 400:
        assert_error(checked, 400, "invalid_json")
        assert_error(response, 400, "invalid_json")
        return
    assert checked.status_code == 200, checked.text[:500]
    verdict = checked.json()
    if verdict["valid"]:
        assert response.status_code == 200, response.text[:500]
        assert response.json()["warnings"] == verdict["warnings"]
    else:
        body = assert_error(response, 422, "invalid_topology")
        assert (body["errors"], body["warnings"]) == (verdict["errors"], verdict["warnings"])


def test_model_too_many_components(client: TestClient) -> None:
    doc = document(*[shaft(f"s{i}") for i in range(MAX_COMPONENTS + 1)])
    body = assert_error(client.post("/api/v1/model", json=doc), 422, "too_many_components")
    assert str(MAX_COMPONENTS) in body["message"]
    assert str(MAX_COMPONENTS + 1) in body["message"]
    # at the limit the document is read (and here rejected for what it is: shafts attached to nothing;
    # the list of 500 problems is cut at 200)
    at_limit = document(*[shaft(f"s{i}") for i in range(MAX_COMPONENTS)])
    body = assert_error(client.post("/api/v1/model", json=at_limit), 422, "invalid_topology")
    assert [e["code"] for e in body["errors"]] == ["unconnected_component"] * 199 + ["too_many_problems"]
