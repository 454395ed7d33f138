"""The Python API as python-control, numpy and sympy users expect it (issue 9): errors that are
ValueErrors and pickle, numbers of any numeric type, array-like read-only matrices, short reprs."""

from __future__ import annotations

import copy
import fractions
import json
import numbers
import pickle
from concurrent.futures import ProcessPoolExecutor
from decimal import Decimal
from typing import Any

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gearspace
from gearspace.core.component_table import COMPONENTS
from gearspace.core.parse import exact, is_number
from tests.helpers import EXAMPLES, gear, present, shaft, torque
from tests.strategies import topologies

PAPER = EXAMPLES / "paper_fig3.json"
EIGHT_SPEED = EXAMPLES / "eight_speed_automatic.json"
INVALID = {
    "schema_version": 1,
    "components": [
        {"id": "s", "type": "rigid_shaft", "inertia": -1, "damping": 0},
        {"id": "g", "type": "spur_gear", "ports": {"primary": "s", "secondary": "nowhere"}},
    ],
}


def invalid_error() -> gearspace.TopologyError:
    with pytest.raises(gearspace.TopologyError) as info:
        gearspace.build_model(INVALID)
    return info.value


# -- TopologyError ---------------------------------------------------------------------------


def test_topology_error_is_a_value_error() -> None:
    error = invalid_error()
    assert isinstance(error, ValueError)
    with pytest.raises(ValueError, match="negative_parameter"):
        gearspace.load(INVALID)
    assert {d.code.value for d in error.errors} >= {"negative_parameter", "unknown_shaft", "missing_parameter"}
    assert str(error).startswith("invalid topology:\n  ")
    assert error.args == (str(error),)


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_topology_error_pickles_with_its_diagnostics(protocol: int) -> None:
    error = invalid_error()
    error.add_note("while building the 8-speed")
    copied = pickle.loads(pickle.dumps(error, protocol=protocol))
    assert type(copied) is gearspace.TopologyError
    assert copied.diagnostics == error.diagnostics
    assert copied.errors == error.errors
    assert str(copied) == str(error)
    assert copied.args == error.args
    assert copied.__notes__ == ["while building the 8-speed"]


def test_topology_error_of_warnings_only_and_empty() -> None:
    empty = gearspace.TopologyError()
    assert empty.diagnostics == () and empty.errors == [] and str(empty) == "invalid topology"
    assert pickle.loads(pickle.dumps(empty)).diagnostics == ()
    from_list = gearspace.TopologyError(list(invalid_error().diagnostics))
    assert isinstance(from_list.diagnostics, tuple)


def test_topology_error_crosses_a_process_pool() -> None:
    with ProcessPoolExecutor(max_workers=1) as pool:
        future = pool.submit(gearspace.build_model, INVALID)
        with pytest.raises(gearspace.TopologyError) as info:
            future.result(timeout=120)
        assert info.value.diagnostics == invalid_error().diagnostics
        # and the pool still works afterwards (no BrokenProcessPool)
        model = pool.submit(gearspace.build_model, PAPER, symbolic=False).result(timeout=120)
    assert model.coordinates == ("w1", "w4", "w5", "fs")


def test_model_pickles() -> None:
    """Models come back from worker processes too (numeric ones; symbolic entries are FLINT objects)."""
    model = gearspace.build_model(PAPER, symbolic=False)
    copied = pickle.loads(pickle.dumps(model))
    assert copied.A.exact == model.A.exact
    assert copied.coordinates == model.coordinates


# -- numbers of the scientific Python stack --------------------------------------------------


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        (0.1, sp.Rational(1, 10)),
        (np.float64(0.1), sp.Rational(1, 10)),
        (np.float32(0.1), sp.Rational(1, 10)),
        (np.float16(0.5), sp.Rational(1, 2)),
        (np.longdouble("0.25"), sp.Rational(1, 4)),
        (np.float64(1e-300), sp.Rational(1, 10**300)),
        (np.float32(3.0e-8), sp.Rational(3, 10**8)),
        (np.int64(7), sp.Integer(7)),
        (np.uint8(200), sp.Integer(200)),
        (np.int8(-3), sp.Integer(-3)),
        (10**40, sp.Integer(10**40)),
        (fractions.Fraction(1, 3), sp.Rational(1, 3)),
        (sp.Rational(2, 7), sp.Rational(2, 7)),
        (sp.Integer(5), sp.Integer(5)),
        (sp.Float("0.1"), sp.Rational(1, 10)),
    ],
)
def test_exact_values(value: numbers.Real, expected: sp.Rational) -> None:
    assert is_number(value)
    assert exact(value) == expected


@pytest.mark.parametrize("value", [True, False, np.bool_(True), "1", None, 1j, np.complex128(1), Decimal("0.1"), [1]])
def test_not_numbers(value: Any) -> None:
    assert not is_number(value)


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_numpy_float64_is_read_like_a_python_float(x: float) -> None:
    assert exact(np.float64(x)) == exact(x) == sp.Rational(repr(x))


@given(st.floats(allow_nan=False, allow_infinity=False, width=32))
def test_numpy_float32_is_read_as_its_shortest_decimal(x: float) -> None:
    value = np.float32(x)
    assert exact(value) == sp.Rational(str(value))
    assert np.float32(float(exact(value))) == value  # the decimal reads back as the same float32


def _numpy_doc(doc: dict[str, Any], kinds: list[str]) -> dict[str, Any]:
    """The document with each number (parameters, symbol values, teeth) of another numeric type."""
    out = copy.deepcopy(doc)
    choice = iter(kinds * 1000)

    def convert(value: Any) -> Any:
        kind = next(choice)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return value
        if isinstance(value, int) or value.is_integer():
            integer = int(value)
            if kind == "fraction":
                return fractions.Fraction(integer)
            if kind == "float32":
                return np.float32(integer)
            sizes: dict[str, type[np.integer[Any]]] = {"int8": np.int8, "uint16": np.uint16, "int32": np.int32}
            small = sizes.get(kind, np.int64)
            info = np.iinfo(small)
            return (small if info.min <= integer <= info.max else np.int64)(integer)
        if kind == "fraction":
            return fractions.Fraction(repr(value))  # the decimal the float stands for
        if kind == "float32" and str(np.float32(value)) == repr(value):
            return np.float32(value)
        return np.float64(value)

    def parameter(raw: Any) -> Any:
        if isinstance(raw, dict):
            return {k: convert(v) if k == "value" else v for k, v in raw.items()}
        return convert(raw)

    for c in out["components"]:
        # the parameters of each type, from the one component table (generated from the schema)
        for spec in COMPONENTS[c["type"]].parameters:
            if spec.name in c:
                c[spec.name] = [parameter(p) for p in c[spec.name]] if spec.many else parameter(c[spec.name])
    return out


def _outcome(doc: dict[str, Any], symbolic: bool) -> Any:
    try:
        model = gearspace.build_model(doc, symbolic=symbolic)
    except gearspace.TopologyError as exc:
        return ("error", exc.diagnostics)
    return (
        model.states,
        model.coordinates,
        model.inputs,
        model.outputs,
        model.diagnostics,
        dict(model.symbols),
        {name: (m.exact, m.symbolic) for name, m in model.matrices.items()},
    )


kinds = st.lists(st.sampled_from(["int64", "int8", "uint16", "int32", "float32", "float64", "fraction"]), min_size=1)


@pytest.mark.slow  # property-based
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(topologies(), kinds)
def test_numpy_numbers_give_the_same_model(doc: dict[str, Any], chosen: list[str]) -> None:
    converted = _numpy_doc(doc, chosen)
    assert _outcome(converted, symbolic=False) == _outcome(doc, symbolic=False)
    assert gearspace.validate(converted) == gearspace.validate(doc)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(topologies(symbolic=True, max_shafts=4), kinds)
def test_numpy_symbol_values_give_the_same_model(doc: dict[str, Any], chosen: list[str]) -> None:
    converted = _numpy_doc(doc, chosen)
    assert _outcome(converted, symbolic=True) == _outcome(doc, symbolic=True)


def test_numpy_numbers_in_the_paper_example() -> None:
    doc = json.loads(PAPER.read_text())
    converted = _numpy_doc(doc, ["float64", "int64", "float32"])
    assert any(isinstance(c.get("inertia", {}).get("value"), np.floating) for c in converted["components"])
    assert _outcome(converted, symbolic=True) == _outcome(doc, symbolic=True)


def _codes(doc: dict[str, Any]) -> list[str]:
    return [d.code.value for d in gearspace.validate(doc) if d.is_error]


def _gear_doc(zp: Any, zs: Any = 20, inertia: Any = 1) -> dict[str, Any]:
    return {
        "schema_version": 1,
        "components": [shaft("a", inertia), shaft("b"), gear("g", "a", "b", zp, zs), torque("T", "a")],
    }


@pytest.mark.parametrize(
    ("teeth", "code"),
    [
        (np.int64(0), "invalid_teeth_count"),
        (np.float64(12.5), "invalid_teeth_count"),
        (fractions.Fraction(25, 2), "invalid_teeth_count"),
        (np.int64(100_001), "parameter_too_large"),
        (10**5000, "parameter_too_large"),  # more digits than int() prints: the message says its size
        (np.float32("nan"), "invalid_parameter"),
        (np.float64("inf"), "invalid_parameter"),
        (np.bool_(True), "invalid_parameter"),
        (True, "invalid_parameter"),
        (Decimal("12"), "invalid_parameter"),
        (1 + 0j, "invalid_parameter"),
    ],
    ids=lambda v: v if isinstance(v, str) else f"{type(v).__name__}",
)
def test_bad_numbers_are_diagnosed(teeth: Any, code: str) -> None:
    assert _codes(_gear_doc(teeth)) == [code]
    with pytest.raises(gearspace.TopologyError):
        gearspace.build_model(_gear_doc(teeth))


def test_bad_number_messages() -> None:
    (huge,) = gearspace.validate(_gear_doc(10**5000))
    assert huge.code.value == "parameter_too_large" and "about 5000 digits" in huge.message
    (boolean,) = gearspace.validate(_gear_doc(np.bool_(True)))
    assert boolean.code.value == "invalid_parameter" and "not true/false" in boolean.message
    (negative,) = gearspace.validate(_gear_doc(12, inertia=np.float32(-0.5)))
    assert negative.code.value == "negative_parameter" and "is -0.5:" in negative.message
    (half,) = gearspace.validate(_gear_doc(fractions.Fraction(25, 2)))
    assert half.code.value == "invalid_teeth_count" and "is 25/2:" in half.message


def test_whole_numbers_of_other_types_are_teeth() -> None:
    reference = gearspace.build_model(_gear_doc(12, 30))
    for zp, zs in [(np.int64(12), np.uint16(30)), (np.float32(12), fractions.Fraction(30)), (sp.Integer(12), 30.0)]:
        model = gearspace.build_model(_gear_doc(zp, zs))
        assert model.A.symbolic == reference.A.symbolic and model.A.exact == reference.A.exact


def test_fraction_is_exact_and_engaged_takes_numpy_bool() -> None:
    doc = {
        "schema_version": 1,
        "components": [
            shaft("a", {"symbol": "J", "value": fractions.Fraction(1, 3)}),
            shaft("b", 1),
            {"id": "c", "type": "clutch", "ports": {"a": "a", "b": "b"}, "engaged": np.bool_(True)},
            torque("T", "a"),
        ],
        "layout": {"a": {"x": np.float32(1.5), "y": np.int64(2)}},
    }
    model = gearspace.build_model(doc)
    assert model.symbols["J"] == sp.Rational(1, 3)
    assert present(model.M_q.exact)[0, 0] == sp.Rational(4, 3)  # J + 1, exactly
    document = model.topology.to_document()
    assert document["layout"] == {"a": {"x": 1.5, "y": 2}}
    assert [type(v) for v in document["layout"]["a"].values()] == [float, int]
    assert json.loads(json.dumps(document)) == document


# -- LabeledMatrix ---------------------------------------------------------------------------


def test_numeric_is_read_only_and_stays_the_same() -> None:
    model = gearspace.build_model(PAPER)
    numeric = model.A.numeric
    assert numeric is not None and not numeric.flags.writeable
    before = numeric.copy()
    with pytest.raises(ValueError, match="read-only"):
        numeric[0, 0] = 1.0
    assert np.array_equal(present(model.A.numeric), before)
    copied = numeric.copy()
    copied[0, 0] = 1.0  # a copy is the user's to change
    assert np.array_equal(present(model.A.numeric), before)


def test_array_protocol() -> None:
    model = gearspace.build_model(PAPER)
    array = np.asarray(model.A)
    assert array is model.A.numeric and array.dtype == np.float64
    assert np.array(model.A) is not model.A.numeric and np.array(model.A).flags.writeable  # copy=True
    assert np.array_equal(np.array(model.A, copy=True), model.A.numeric)
    assert np.asarray(model.A, dtype=np.float32).dtype == np.float32
    with pytest.raises(ValueError, match="copy"):
        np.asarray(model.A, dtype=np.float32, copy=False)
    assert np.array_equal(model.A.__array__(copy=False), model.A.numeric)
    assert np.allclose(np.asarray(model.A) @ np.ones(4), model.A.numeric.sum(axis=1))
    assert np.linalg.eigvals(model.A).real.max() < 0  # numpy functions take it directly
    symbolic_only = gearspace.build_model(PAPER, numeric=False)
    with pytest.raises(ValueError, match="no numeric values"):
        np.asarray(symbolic_only.A)


def test_entry_by_labels() -> None:
    model = gearspace.build_model(PAPER)
    assert model.A.entry("w1", "fs") == present(model.A.symbolic)[0, 3]
    assert model.J_x.entry("w4", "w1") == 0
    with pytest.raises(KeyError, match="A has no row 'nope'; its rows: w1, w4, w5, fs"):
        model.A.entry("nope", "w1")
    with pytest.raises(KeyError, match="B has no column 'w1'; its columns: T_engine, T_wheel_L, T_wheel_R"):
        model.B.entry("w1", "w1")
    with pytest.raises(ValueError, match="symbolic=False"):
        gearspace.build_model(PAPER, symbolic=False).A.entry("w1", "w1")


def test_repr_latex() -> None:
    model = gearspace.build_model(PAPER)
    latex = model.A._repr_latex_()
    assert latex == rf"$\displaystyle {model.A.latex}$"
    numeric_only = gearspace.build_model(PAPER, symbolic=False)
    assert numeric_only.C._repr_latex_() == (
        r"$\displaystyle \left[\begin{matrix}1 & 0 & 0 & 0\\0 & 1 & 0 & 0\\0 & 0 & 1 & 0\end{matrix}\right]$"
    )
    chain = {
        "schema_version": 1,
        "components": [shaft(f"s{i}") for i in range(45)]
        + [gear(f"g{i}", f"s{i}", f"s{i + 1}", 10, 11) for i in range(44)],
    }
    big = gearspace.build_model(chain, symbolic=False)
    assert big.M_bar.shape == (45, 45) and big.M_bar._repr_latex_() is None  # a notebook shows the repr instead


def test_matrix_repr() -> None:
    model = gearspace.build_model(PAPER)
    assert repr(model.A) == "LabeledMatrix('A', 4x4, rows=['w1', 'w4', 'w5', 'fs'], cols=['w1', 'w4', 'w5', 'fs'])"
    assert repr(model.J_x) == ("LabeledMatrix('J_x', 6x4, rows=['w1', 'w4', ..., 'fs'], cols=['w1', 'w4', 'w5', 'fs'])")
    assert repr(model.D) == (
        "LabeledMatrix('D', 3x3, rows=['n_engine', 'n_wheel_L', 'n_wheel_R'], cols=['T_engine', 'T_wheel_L', 'T_wheel_R'])"
    )


# -- Model -----------------------------------------------------------------------------------


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.json")), ids=lambda p: p.stem)
def test_model_repr_is_one_screen(path: Any) -> None:
    model = gearspace.build_model(path)
    text = repr(model)
    lines = text.splitlines()
    assert len(lines) <= 15
    assert max(len(line) for line in lines) <= 120
    assert lines[0] == f"Model({model.topology.name!r})"
    # the THS-II presets' one documented warning: their profile-shifted power-split pinions
    warnings = 1 if path.stem.startswith("ths_ii") else 0
    assert f"coordinates ({model.dof}):" in text and f"warnings ({warnings}):" in text
    assert f"symbols ({len(model.symbols)}):" in text if model.symbols else "symbols (0):" in text


def test_model_repr_of_the_eight_speed() -> None:
    text = repr(gearspace.build_model(EIGHT_SPEED))
    assert len(text) < 1200
    assert "states (9):" in text and "... (3 more)" in text and "symbols (30):" in text
    assert "M_bar A_bar B_bar C_bar J_f J_x M_q A_q B_q A B C D (symbolic and numeric)" in text


def test_model_repr_names_missing_values_and_warnings() -> None:
    doc = {"schema_version": 1, "components": [shaft("a", {"symbol": "J"}, 0)]}
    text = repr(gearspace.build_model(doc))
    assert text.splitlines()[0] == "Model"
    assert "symbols (1):     J; 1 without a value: J" in text
    assert "warnings (1):    missing_values" in text
    assert "(symbolic)" in text


# -- exports ---------------------------------------------------------------------------------

PUBLIC_CLASSES = [
    "Model",
    "LabeledMatrix",
    "Topology",
    "TopologyError",
    "Diagnostic",
    "State",
    "Input",
    "Output",
    "Parameter",
    "RigidShaft",
    "FlexibleShaft",
    "Ground",
    "SpurGear",
    "PlanetaryGear",
    "Clutch",
    "TorqueInput",
    "SpeedSensor",
    "TorsionSensor",
]


def test_public_names_are_exported() -> None:
    for name in [*PUBLIC_CLASSES, "build_model", "validate", "load", "migrate", "MATRIX_NAMES", "Code", "Severity"]:
        assert name in gearspace.__all__, name
        assert getattr(gearspace, name) is getattr(gearspace.core, name)
    # The engine's names, the transmission analysis's (gearspace.transmission, above the engine) and the examples.
    analysis = ["GearResult", "Quantity", "ShiftTableAnalysis", "SpeedRelation", "Step", "analyze_shift_table"]
    first_names = ["ModeAnalysis", "ModeResult", "analyze_modes"]
    for name in analysis + first_names:
        assert getattr(gearspace, name) is getattr(gearspace.transmission, name), name
    assert gearspace.with_engagement is gearspace.transmission.with_engagement
    assert sorted(gearspace.__all__) == sorted(
        [*gearspace.core.__all__, *analysis, *first_names, "example", "examples"]
    )
    namespace: dict[str, Any] = {}
    exec("from gearspace import *", namespace)
    assert set(gearspace.__all__) <= set(namespace)
    model = gearspace.build_model(PAPER)
    assert isinstance(model.states[0], gearspace.State)
    assert isinstance(model.inputs[0], gearspace.Input)
    assert isinstance(model.outputs[0], gearspace.Output)
    assert isinstance(model.topology.components[0], gearspace.RigidShaft)


@pytest.mark.parametrize("name", PUBLIC_CLASSES)
def test_public_classes_are_documented(name: str) -> None:
    assert (getattr(gearspace, name).__doc__ or "").strip()


@pytest.mark.parametrize(
    "function",
    [
        gearspace.build_model,
        gearspace.validate,
        gearspace.load,
        gearspace.migrate,
        gearspace.Model.to_dict,
        gearspace.Model.definition_texts,
        gearspace.LabeledMatrix.symbolic_strings,
        gearspace.LabeledMatrix.entry,
    ],
    ids=lambda f: f.__qualname__,
)
def test_public_functions_have_numpydoc_sections(function: Any) -> None:
    doc = function.__doc__ or ""
    never_raises = function is gearspace.validate
    for section in (
        ("Parameters", "Returns", "Examples") if never_raises else ("Parameters", "Returns", "Raises", "Examples")
    ):
        assert f"{section}\n" in doc and "-" * len(section) in doc, f"{function.__qualname__}: no {section}"
