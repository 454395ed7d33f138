"""The bad-input corpus: each input gets its 4xx with a JSON error body, and the server keeps answering.

For every input both endpoints are asked. /validate answers 400 for a body that is not JSON and 200
(``valid: false``, the diagnostic at its JSON pointer) for any JSON; /model answers 400 or 422 with the
same diagnostics. After each test /api/health still answers (an autouse fixture), and the last test
computes a model again, so the worker processes survived the corpus too.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

import pytest

from tests.api.support import (
    JSON,
    MAX_BODY_BYTES,
    MAX_COMPONENTS,
    WORKERS,
    TestClient,
    assert_error,
    example,
    post_raw,
    resolve_parent,
    strict_json,
    validate,
)
from tests.helpers import document, flex, gear, planetary, shaft, sym, torque

ENDPOINTS = ("/api/v1/validate", "/api/v1/model")


@pytest.fixture(autouse=True)
def server_keeps_answering(client: TestClient) -> Iterator[None]:
    yield
    response = client.get("/api/health")
    assert response.status_code == 200, response.text
    assert response.json()["status"] == "ok"


def assert_not_json(client: TestClient, body: bytes, **headers: str) -> None:
    """Both endpoints: 400 invalid_json."""
    for path in ENDPOINTS:
        assert_error(post_raw(client, path, body, **headers), 400, "invalid_json")


def assert_rejected(client: TestClient, body: bytes, code: str, path: str) -> dict[str, Any]:
    """JSON that is no valid topology: /validate 200 with ``code`` at ``path``; /model 422, same diagnostics."""
    response = post_raw(client, "/api/v1/validate", body)
    assert response.status_code == 200, response.text[:500]
    verdict: dict[str, Any] = strict_json(response.content)
    assert verdict["valid"] is False
    found = [(d["code"], d["path"]) for d in verdict["errors"]]
    assert (code, path) in found, found
    answer = assert_error(post_raw(client, "/api/v1/model", body), 422, "invalid_topology")
    assert answer["errors"] == verdict["errors"]
    assert answer["warnings"] == verdict["warnings"]
    return verdict


def encoded(doc: Any) -> bytes:
    return json.dumps(doc).encode()


def one_shaft(**fields: Any) -> dict[str, Any]:
    """A valid one-shaft document whose shaft has ``fields`` changed."""
    return document({**shaft("a"), **fields}, torque("T", "a"))


def two_shafts(connector: dict[str, Any]) -> dict[str, Any]:
    return document(shaft("a"), shaft("b"), connector, torque("T", "a"))


# -- not JSON ---------------------------------------------------------------------------------------------

MALFORMED = {
    "empty body": b"",
    "whitespace only": b" \n\t ",
    "truncated": b'{"schema_version": 1, "components": [',
    "lone brace": b"{",
    "bare word": b"not json",
    "single quotes": b"{'schema_version': 1}",
    "trailing comma": b'{"schema_version": 1, "components": [],}',
    "comment": b'{"schema_version": 1 /* one */, "components": []}',
    "two documents": b'{"schema_version": 1, "components": []}{}',
    "trailing garbage": b'{"schema_version": 1, "components": []} x',
    "unquoted key": b"{schema_version: 1}",
    "raw control character": b'{"schema_version": 1, "components": [], "name": "a\x00b"}',
    "bad escape": b'{"schema_version": 1, "components": [], "name": "\\x41"}',
    "form encoded": b"schema_version=1&components=",
    "python literal": b"{'components': None, 'schema_version': True}",
}


@pytest.mark.parametrize("body", MALFORMED.values(), ids=MALFORMED.keys())
def test_malformed_json(client: TestClient, body: bytes) -> None:
    assert_not_json(client, body)


NON_FINITE = {
    "NaN document": b"NaN",
    "NaN inertia": b'{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": NaN, "damping": 0}]}',
    "Infinity stiffness": b'{"schema_version": 1, "components": [{"id": "f", "type": "flexible_shaft", "stiffness": Infinity}]}',
    "-Infinity layout": b'{"schema_version": 1, "components": [], "layout": {"a": {"x": -Infinity, "y": 0}}}',
    "Infinity schema_version": b'{"schema_version": Infinity, "components": []}',
    "NaN symbol value": b'{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": {"symbol": "J", "value": NaN}, "damping": 0}]}',
}


@pytest.mark.parametrize("body", NON_FINITE.values(), ids=NON_FINITE.keys())
def test_nan_and_infinity_literals_are_not_json(client: TestClient, body: bytes) -> None:
    for path in ENDPOINTS:
        answer = assert_error(post_raw(client, path, body), 400, "invalid_json")
        assert "NaN" in answer["message"] or "Infinity" in answer["message"], answer["message"]


NON_UTF8 = {
    "latin-1 text": '{"schema_version": 1, "components": [], "name": "Getriebe für Zahnräder"}'.encode("latin-1"),
    "invalid continuation byte": b'{"schema_version": 1, "components": [], "name": "\xc3\x28"}',
    "lone continuation byte": b'{"schema_version": 1, "components": [], "name": "\x80"}',
    "overlong encoding": b'{"schema_version": 1, "components": [], "name": "\xc0\xaf"}',
    "BOM-like garbage": b"\xff\xfe{}",
    "random bytes": bytes(range(128, 256)),
}


ENCODED_SURROGATES = {  # ED A0 80 is U+D800 encoded like a character: not UTF-8 (RFC 3629 section 3)
    "UTF-8-encoded surrogate in the name": b'{"schema_version": 1, "components": [], "name": "\xed\xa0\x80"}',
    "UTF-8-encoded surrogate in a key": b'{"schema_version": 1, "components": [], "\xed\xa0\x80": 1}',
}


@pytest.mark.parametrize(
    "body", [*NON_UTF8.values(), *ENCODED_SURROGATES.values()], ids=[*NON_UTF8, *ENCODED_SURROGATES]
)
def test_non_utf8_body(client: TestClient, body: bytes) -> None:
    assert_not_json(client, body)


@pytest.mark.parametrize("encoding", ["utf-16", "utf-32", "utf-16-le"])
def test_utf16_and_utf32_bodies_are_not_accepted(client: TestClient, encoding: str) -> None:
    assert_not_json(client, json.dumps(example("simple_planetary")).encode(encoding))


# -- lone surrogates: JSON escapes that decode to no Unicode text ---------------------------------------------
# RFC 8259 section 8.2 leaves their meaning open; the service refuses them (400 invalid_json), since no answer
# echoing them (a diagnostic naming an unknown key, a label in the model) could be written as UTF-8.

LONE_SURROGATES = {
    "in the name": b'{"schema_version": 1, "components": [], "name": "\\ud800"}',
    "in an id": b'{"schema_version": 1, "components": [{"id": "\\ud800", "type": "rigid_shaft"}]}',
    "in a type": b'{"schema_version": 1, "components": [{"id": "a", "type": "\\udfff"}]}',
    "in a symbol": b'{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": {"symbol": "\\ud800"}, "damping": 0}]}',
    "in a top-level key": b'{"schema_version": 1, "components": [], "\\ud800": 1}',
    "in a component key": b'{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": 1, "damping": 0, "\\ud83d": 1}]}',
    "in a label": b'{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "label": "\\ud800", "inertia": 1, "damping": 0}, {"id": "T", "type": "torque_input", "ports": {"shaft": "a"}}]}',
}


@pytest.mark.parametrize("body", LONE_SURROGATES.values(), ids=LONE_SURROGATES.keys())
def test_lone_surrogate_escapes(client: TestClient, body: bytes) -> None:
    for path in ENDPOINTS:
        answer = assert_error(post_raw(client, path, body), 400, "invalid_json")
        assert "surrogate" in answer["message"]


def test_paired_surrogate_escapes_are_text(client: TestClient) -> None:
    body = b'{"schema_version": 1, "components": [], "name": "gear \\ud83d\\ude00"}'
    assert post_raw(client, "/api/v1/validate", body).json()["valid"] is True


# -- sizes: 10 MB, 10,000 components, deep nesting -------------------------------------------------------------

TEN_MB = b'{"schema_version": 1, "components": [], "name": "' + b"x" * (10 * 1024 * 1024) + b'"}'


@pytest.mark.parametrize("path", ENDPOINTS)
def test_ten_megabyte_body(client: TestClient, path: str) -> None:
    answer = assert_error(post_raw(client, path, TEN_MB), 413, "payload_too_large")
    assert str(MAX_BODY_BYTES) in answer["message"]


@pytest.mark.parametrize("path", ENDPOINTS)
def test_ten_megabyte_body_without_content_length(client: TestClient, path: str) -> None:
    def chunks() -> Iterator[bytes]:  # chunked: the service counts while it reads
        for offset in range(0, len(TEN_MB), 256 * 1024):
            yield TEN_MB[offset : offset + 256 * 1024]

    response = client.post(path, content=chunks(), headers=JSON)
    assert "content-length" not in response.request.headers
    assert_error(response, 413, "payload_too_large")


def test_ten_thousand_components(client: TestClient) -> None:
    doc = document(*[shaft(f"s{i}") for i in range(10_000)], torque("T", "s0"))
    body = encoded(doc)
    assert len(body) < MAX_BODY_BYTES  # under the size limit: the component limit answers
    verdict = strict_json(post_raw(client, "/api/v1/validate", body).content)
    assert verdict["valid"] is False
    assert [e["path"] for e in verdict["errors"]] == ["/components"]
    assert str(MAX_COMPONENTS) in verdict["errors"][0]["message"]
    answer = assert_error(post_raw(client, "/api/v1/model", body), 422, "too_many_components")
    assert str(MAX_COMPONENTS) in answer["message"]
    assert answer["errors"] == verdict["errors"]


NESTED = {
    "100,000 nested arrays": b"[" * 100_000 + b"]" * 100_000,
    "100,000 nested objects": b'{"a":' * 100_000 + b"1" + b"}" * 100_000,
    "100,000 unclosed arrays": b"[" * 100_000,
    "nested arrays in a component": b'{"schema_version": 1, "components": [' + b"[" * 100_000 + b"]" * 100_000 + b"]}",
}


@pytest.mark.parametrize("body", NESTED.values(), ids=NESTED.keys())
def test_deeply_nested_json(client: TestClient, body: bytes) -> None:
    assert_not_json(client, body)


def test_moderately_nested_values_are_diagnosed(client: TestClient) -> None:
    nested = b"[" * 500 + b"]" * 500  # deep, but within what the service reads
    body = b'{"schema_version": 1, "components": [{"id": "a", "type": ' + nested + b"}]}"
    assert_rejected(client, body, "unknown_component_type", "/components/0/type")
    body = b'{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": {"symbol": ' + nested
    body += b'}, "damping": 0}, {"id": "T", "type": "torque_input", "ports": {"shaft": "a"}}]}'
    assert_rejected(client, body, "invalid_symbol_name", "/components/0/inertia/symbol")


# -- huge and extreme numbers ---------------------------------------------------------------------------------

DIGITS_4000 = "9" * 4000  # below Python's 4300-digit limit of int() from text

HUGE = {
    "1e400 inertia": (
        '{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": 1e400, "damping": 0}]}',
        "invalid_parameter",
        "/components/0/inertia",
    ),
    "-1e400 damping": (
        '{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": 1, "damping": -1e400}]}',
        "invalid_parameter",
        "/components/0/damping",
    ),
    "1e400 symbol value": (
        '{"schema_version": 1, "components": [{"id": "a", "type": "rigid_shaft", "inertia": {"symbol": "J", "value": 1e400}, "damping": 0}]}',
        "invalid_parameter",
        "/components/0/inertia/value",
    ),
    "1e400 layout": (
        '{"schema_version": 1, "components": [], "layout": {"a": {"x": 1e400, "y": 0}}}',
        "invalid_layout",
        "/layout/a",
    ),
    "1e400 schema_version": (
        '{"schema_version": 1e400, "components": []}',
        "unsupported_schema_version",
        "/schema_version",
    ),
    "1e308 inertia": (
        encoded(one_shaft(inertia=1e308)).decode(),
        "parameter_too_large",
        "/components/0/inertia",
    ),
    "4000-digit inertia": (
        f'{{"schema_version": 1, "components": [{{"id": "a", "type": "rigid_shaft", "inertia": {DIGITS_4000}, "damping": 0}}]}}',
        "parameter_too_large",
        "/components/0/inertia",
    ),
    "4000-digit teeth": (
        encoded(two_shafts(gear("g", "a", "b", 10, 20)))
        .decode()
        .replace('"teeth_primary": 10', f'"teeth_primary": {DIGITS_4000}'),
        "parameter_too_large",
        "/components/2/teeth_primary",
    ),
    "-4000-digit stiffness": (
        encoded(two_shafts(flex("f", "a", "b"))).decode().replace('"stiffness": 100', f'"stiffness": -{DIGITS_4000}'),
        "parameter_too_large",
        "/components/2/stiffness",
    ),
    "1e300 teeth": (
        encoded(two_shafts(gear("g", "a", "b", 1e300, 20))).decode(),
        "parameter_too_large",
        "/components/2/teeth_primary",
    ),
    "4000-digit schema_version": (
        f'{{"schema_version": {DIGITS_4000}, "components": []}}',
        "unsupported_schema_version",
        "/schema_version",
    ),
}


@pytest.mark.parametrize(("text", "code", "path"), HUGE.values(), ids=HUGE.keys())
def test_huge_numbers(client: TestClient, text: str, code: str, path: str) -> None:
    verdict = assert_rejected(client, text.encode(), code, path)
    assert all(len(d["message"]) < 5000 for d in verdict["errors"])


DIGITS_400 = "9" * 400  # an integer above the largest double (about 1.8e308)
HUGE_LAYOUT = {
    "400-digit layout x": (
        f'{{"schema_version": 1, "components": [], "layout": {{"a": {{"x": {DIGITS_400}, "y": 0}}}}}}',
        "invalid_layout",
        "/layout/a",
    ),
    "-400-digit layout y": (
        encoded({**one_shaft(), "layout": {"a": {"x": 1, "y": 0}}}).decode().replace('"y": 0', f'"y": -{DIGITS_400}'),
        "invalid_layout",
        "/layout/a",
    ),
}


@pytest.mark.parametrize(("text", "code", "path"), HUGE_LAYOUT.values(), ids=HUGE_LAYOUT.keys())
def test_huge_layout_numbers(client: TestClient, text: str, code: str, path: str) -> None:
    assert_rejected(client, text.encode(), code, path)


@pytest.mark.parametrize("where", ["inertia", "schema_version"])
def test_five_thousand_digit_integer(client: TestClient, where: str) -> None:
    """Above Python's limit for int() from text: read as invalid_json (a parser limit RFC 8259 section 9 allows)
    or diagnosed like a 4000-digit number; a JSON error either way."""
    digits = "7" * 5000
    if where == "inertia":
        text = f'{{"schema_version": 1, "components": [{{"id": "a", "type": "rigid_shaft", "inertia": {digits}, "damping": 0}}]}}'
    else:
        text = f'{{"schema_version": {digits}, "components": []}}'
    response = post_raw(client, "/api/v1/validate", text.encode())
    if response.status_code == 200:
        assert strict_json(response.content)["valid"] is False
        assert_error(post_raw(client, "/api/v1/model", text.encode()), 422, "invalid_topology")
    else:
        assert_not_json(client, text.encode())


@pytest.mark.parametrize(
    "doc",
    [
        one_shaft(inertia=5e-324, damping=1e-320),
        document(shaft("a", 1e-300, 1e15), torque("T", "a")),
        document(shaft("a", 5e-324, 1e15), shaft("b", 5e-324, 1e15), flex("f", "a", "b", 1e15, 1e15), torque("T", "a")),
        document(shaft("a", 1e-300, 1e15), shaft("b", 1e-300, 0), gear("g", "a", "b", 1, 100_000), torque("T", "a")),
    ],
    ids=["subnormal", "overflowing ratio", "overflowing flexible shaft", "overflowing gear"],
)
def test_extreme_values_give_strict_json(client: TestClient, doc: dict[str, Any]) -> None:
    """Entries that overflow a double are null: the answer never holds NaN or Infinity."""
    response = post_raw(client, "/api/v1/model", encoded(doc))
    assert response.status_code == 200, response.text[:500]
    answer = strict_json(response.content)
    for matrix in answer["matrices"].values():
        for row in matrix["numeric"]:
            assert all(v is None or isinstance(v, float) for v in row), row


# -- wrong types everywhere, unknown component types -------------------------------------------------------------

WRONG_TYPES: dict[str, tuple[Any, str, str]] = {
    "document is an array": ([], "invalid_document", ""),
    "document is a string": ("topology", "invalid_document", ""),
    "document is a number": (1, "invalid_document", ""),
    "document is null": (None, "invalid_document", ""),
    "document is true": (True, "invalid_document", ""),
    "schema_version is a string": (
        {"schema_version": "1", "components": []},
        "unsupported_schema_version",
        "/schema_version",
    ),
    "schema_version missing": ({"components": []}, "missing_field", "/schema_version"),
    "name is a number": (document(name=5), "invalid_field", "/name"),
    "description is a list": (document(description=["a"]), "invalid_field", "/description"),
    "components is a string": ({"schema_version": 1, "components": "w1, w2"}, "invalid_field", "/components"),
    "components is an object": ({"schema_version": 1, "components": {"w1": {}}}, "invalid_field", "/components"),
    "components is null": ({"schema_version": 1, "components": None}, "invalid_field", "/components"),
    "components missing": ({"schema_version": 1}, "missing_field", "/components"),
    "a component is a number": (document(shaft("a"), torque("T", "a"), 7), "invalid_document", "/components/2"),  # type: ignore[arg-type]
    "a component is a list": (document(["rigid_shaft"]), "invalid_document", "/components/0"),  # type: ignore[arg-type]
    "a component is a string": (document("shaft"), "invalid_document", "/components/0"),  # type: ignore[arg-type]
    "id is a number": (one_shaft(id=1), "invalid_id", "/components/0/id"),
    "id is null": (one_shaft(id=None), "invalid_id", "/components/0/id"),
    "id missing": (document({"type": "rigid_shaft", "inertia": 1, "damping": 0}), "missing_field", "/components/0/id"),
    "type is a list": (one_shaft(type=["rigid_shaft"]), "unknown_component_type", "/components/0/type"),
    "type is a number": (one_shaft(type=1), "unknown_component_type", "/components/0/type"),
    "type missing": (document({"id": "a", "inertia": 1}), "missing_field", "/components/0/type"),
    "inertia is a string": (one_shaft(inertia="1"), "invalid_parameter", "/components/0/inertia"),
    "inertia is a list": (one_shaft(inertia=[1]), "invalid_parameter", "/components/0/inertia"),
    "inertia is true": (one_shaft(inertia=True), "invalid_parameter", "/components/0/inertia"),
    "inertia is null": (one_shaft(inertia=None), "invalid_parameter", "/components/0/inertia"),
    "symbol value is a string": (
        one_shaft(inertia={"symbol": "J", "value": "1"}),
        "invalid_parameter",
        "/components/0/inertia/value",
    ),
    "symbol is a number": (one_shaft(inertia={"symbol": 1}), "invalid_symbol_name", "/components/0/inertia/symbol"),
    "symbol is an object": (
        one_shaft(inertia={"symbol": {"name": "J"}}),
        "invalid_symbol_name",
        "/components/0/inertia/symbol",
    ),
    "symbol is a Python keyword": (
        one_shaft(inertia={"symbol": "lambda", "value": 1}),
        "invalid_symbol_name",
        "/components/0/inertia/symbol",
    ),
    "parameter has an extra field": (
        one_shaft(inertia={"symbol": "J", "unit": "kg m^2"}),
        "unknown_field",
        "/components/0/inertia",
    ),
    "label is a number": (one_shaft(label=3), "invalid_field", "/components/0/label"),
    "ports is a list": (
        two_shafts({**gear("g", "a", "b", 1, 2), "ports": ["a", "b"]}),
        "invalid_port",
        "/components/2/ports",
    ),
    "ports is a string": (
        two_shafts({**gear("g", "a", "b", 1, 2), "ports": "a"}),
        "invalid_port",
        "/components/2/ports",
    ),
    "ports missing": (
        two_shafts({k: v for k, v in gear("g", "a", "b", 1, 2).items() if k != "ports"}),
        "missing_port",
        "/components/2/ports",
    ),
    "port target is a number": (two_shafts(gear("g", "a", 2, 1, 2)), "invalid_port", "/components/2/ports/secondary"),  # type: ignore[arg-type]
    "port target is an object": (
        two_shafts(gear("g", {"id": "a"}, "b", 1, 2)),  # type: ignore[arg-type]
        "invalid_port",
        "/components/2/ports/primary",
    ),
    "port target is null": (two_shafts(gear("g", None, "b", 1, 2)), "missing_port", "/components/2/ports/primary"),  # type: ignore[arg-type]
    "unknown port": (
        two_shafts({**gear("g", "a", "b", 1, 2), "ports": {"primary": "a", "secondary": "b", "third": "a"}}),
        "unknown_field",
        "/components/2/ports/third",
    ),
    "teeth is a string": (
        two_shafts(gear("g", "a", "b", "13", 41)),
        "invalid_parameter",
        "/components/2/teeth_primary",
    ),
    "teeth is fractional": (
        two_shafts(gear("g", "a", "b", 2.5, 41)),
        "invalid_teeth_count",
        "/components/2/teeth_primary",
    ),
    "planets is a string": (
        two_shafts(
            {
                **planetary("p", sun="a", ring="b", z_sun=10, z_ring=30, z_planets=[10]),
                "ports": {"sun": "a", "ring": "b", "carrier": None, "planets": "a"},
            }
        ),
        "invalid_port",
        "/components/2/ports/planets",
    ),
    "planets has a number": (
        two_shafts(planetary("p", sun="a", ring="b", planets=[1], z_sun=10, z_ring=30, z_planets=[10])),  # type: ignore[list-item]
        "invalid_port",
        "/components/2/ports/planets",
    ),
    "teeth_planets is a number": (
        two_shafts({**planetary("p", sun="a", ring="b", z_sun=10, z_ring=30, z_planets=[10]), "teeth_planets": 10}),
        "invalid_parameter",
        "/components/2/teeth_planets",
    ),
    "teeth_planets is empty": (
        two_shafts({**planetary("p", sun="a", ring="b", z_sun=10, z_ring=30, z_planets=[10]), "teeth_planets": []}),
        "invalid_parameter",
        "/components/2/teeth_planets",
    ),
    "engaged is a string": (
        two_shafts({"id": "c", "type": "clutch", "ports": {"a": "a", "b": "b"}, "engaged": "yes"}),
        "invalid_field",
        "/components/2/engaged",
    ),
    "engaged is a number": (
        two_shafts({"id": "c", "type": "clutch", "ports": {"a": "a", "b": "b"}, "engaged": 1}),
        "invalid_field",
        "/components/2/engaged",
    ),
    "state_priority is a string": ({**one_shaft(), "state_priority": "a"}, "invalid_field", "/state_priority"),
    "state_priority has a number": ({**one_shaft(), "state_priority": [0]}, "invalid_field", "/state_priority/0"),
    "state_priority names a torque": ({**one_shaft(), "state_priority": ["T"]}, "not_a_state", "/state_priority/0"),
    "layout is a list": ({**one_shaft(), "layout": [{"x": 0, "y": 0}]}, "invalid_layout", "/layout"),
    "layout entry is a string": ({**one_shaft(), "layout": {"a": "0,0"}}, "invalid_layout", "/layout/a"),
    "layout x is a string": ({**one_shaft(), "layout": {"a": {"x": "0", "y": 0}}}, "invalid_layout", "/layout/a"),
}


@pytest.mark.parametrize(("doc", "code", "path"), WRONG_TYPES.values(), ids=WRONG_TYPES.keys())
def test_wrong_types(client: TestClient, doc: Any, code: str, path: str) -> None:
    verdict = assert_rejected(client, encoded(doc), code, path)
    for diagnostic in verdict["errors"]:
        assert resolve_parent(doc, diagnostic["path"]), diagnostic


UNKNOWN_TYPES = [
    "warp_drive",
    "",
    "Rigid_Shaft",
    "rigid_shaft ",
    "rigid-shaft",
    "component",
    "__import__('os')",
    "x" * 10_000,
]


@pytest.mark.parametrize("ctype", UNKNOWN_TYPES, ids=[t[:20] for t in UNKNOWN_TYPES])
def test_unknown_component_types(client: TestClient, ctype: str) -> None:
    doc = document(shaft("a"), {"id": "x", "type": ctype, "ports": {"shaft": "a"}}, torque("T", "a"))
    verdict = assert_rejected(client, encoded(doc), "unknown_component_type", "/components/1/type")
    assert all(len(d["message"]) < 1000 for d in verdict["errors"]), "the type is echoed at a bounded length"


# -- injection-looking strings: matched against patterns, never evaluated ------------------------------------------

INJECTIONS = [
    "__import__('os')",
    "__import__('os').system('touch /tmp/gearspace-pwned')",
    "os.system('ls')",
    "exec('1')",
    "J_1; import os",
    "lambda: 0",
    "J_1 + 1",
    "1",
    "1e3",
    "J 1",
    "_J",
    "J.real",
    "J__class__.__mro__",
    "Symbol('x')",
    "x**2",
    "{J}",
    "J\n",
    " J",
    "",
    "é",
    "J" * 65,
    "${jndi:ldap://x}",
    "'; DROP TABLE models; --",
    "<script>alert(1)</script>",
]


@pytest.mark.parametrize("name", INJECTIONS, ids=[repr(n)[:40] for n in INJECTIONS])
def test_injection_looking_symbol_names(client: TestClient, name: str) -> None:
    doc = one_shaft(inertia=sym(name, 1))
    verdict = assert_rejected(client, encoded(doc), "invalid_symbol_name", "/components/0/inertia/symbol")
    assert [e["code"] for e in verdict["errors"]] == ["invalid_symbol_name"]
    assert verdict["errors"][0]["components"] == ["a"]


@pytest.mark.parametrize("cid", ["__import__('os')", "os.system('ls')", "a;b", "<script>", "1a", "a b", "a/b", "é"])
def test_injection_looking_ids(client: TestClient, cid: str) -> None:
    doc = document({**shaft("a"), "id": cid}, torque("T", "a"))
    assert_rejected(client, encoded(doc), "invalid_id", "/components/0/id")


@pytest.mark.parametrize("key", ["__class__", "__import__('os')", "$where", "constructor"])
def test_injection_looking_field_names(client: TestClient, key: str) -> None:
    assert_rejected(client, encoded({**one_shaft(), key: 1}), "unknown_field", "/" + key.replace("/", "~1"))
    assert_rejected(client, encoded(one_shaft(**{key: 1})), "unknown_field", "/components/0/" + key)


def test_symbol_names_that_mean_something_to_sympy_stay_plain_symbols(client: TestClient) -> None:
    """I, E, pi, oo, nan, zoo, S, N, Q, exec ... are symbol names like any other: were any text sympified,
    I would be the imaginary unit and the numbers would change. (Python's keywords, lambda, None, True ..., are
    refused: the answer's sympy text could not be read back with them; see the next test.)"""
    names = ["I", "E", "pi", "oo", "nan", "zoo", "S", "N", "O", "Q", "exec", "eval", "print", "match", "type"]
    values = list(range(1, len(names) + 1))
    special = document(
        *[shaft(f"s{i}", sym(n, v), 0) for i, (n, v) in enumerate(zip(names, values))], torque("T", "s0")
    )
    for i in range(len(names) - 1):
        special["components"].append(gear(f"g{i}", f"s{i}", f"s{i + 1}", 1, 1))
    plain = json.loads(json.dumps(special))
    for i, component in enumerate(plain["components"][: len(names)]):
        component["inertia"]["symbol"] = f"J_{i}"

    response = post_raw(client, "/api/v1/model", encoded(special))
    assert response.status_code == 200, response.text[:500]
    answer = strict_json(response.content)
    reference = strict_json(post_raw(client, "/api/v1/model", encoded(plain)).content)
    assert answer["matrices"]["M_q"]["numeric"] == reference["matrices"]["M_q"]["numeric"] == [[float(sum(values))]]
    assert [answer["matrices"]["M_bar"]["symbolic"][i][i] for i in range(len(names))] == names


@pytest.mark.parametrize("name", ["lambda", "None", "True", "class", "import"])
def test_python_keywords_are_refused_as_symbol_names(client: TestClient, name: str) -> None:
    """sympy.sympify cannot read ``lambda*x`` (nor ``None*x``): a diagnostic that names the symbol and the component."""
    doc = document(shaft("a", sym("J", 1)), shaft("b", sym(name, 2)), gear("g", "a", "b", 1, 2), torque("T", "a"))
    verdict = assert_rejected(client, encoded(doc), "invalid_symbol_name", "/components/1/inertia/symbol")
    [error] = verdict["errors"]
    assert error["components"] == ["b"]
    assert f"'{name}'" in error["message"] and "'b'" in error["message"] and "keyword" in error["message"]


# -- afterwards -------------------------------------------------------------------------------------------------------


def test_the_workers_still_compute_after_the_corpus(client: TestClient) -> None:
    health = client.get("/api/health").json()
    assert health["workers"] == WORKERS
    doc = document(shaft("after", inertia=2, damping=1), torque("T", "after"))
    response = client.post("/api/v1/model", json=doc)
    assert response.status_code == 200, response.text
    assert response.json()["matrices"]["A"]["numeric"] == [[-0.5]]
    assert validate(client, example("ravigneaux"))["valid"] is True
