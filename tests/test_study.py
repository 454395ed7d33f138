"""Parameter studies (gearspace.study): the batch evaluation against build_model + the analysis at every point,
zero values and failing points computed exactly, teeth groups, mode tracking through a crossing, executors giving
the same bits, sampled designs, and every refusal naming its field."""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
import pandas as pd
import pytest

import gearspace
from gearspace import analysis
from gearspace.study import MAX_POINTS, Parameter, Study, StudyError, StudyResult, design_points, study
from gearspace.study.structure import with_values
from tests.helpers import EXAMPLES, document, flex, ground, load_json, shaft, speed_sensor, sym, torque

PAPER = load_json(EXAMPLES / "paper_fig3.json")
EIGHT = load_json(EXAMPLES / "eight_speed_drivetrain.json")
RTOL = 1e-9


def expected_point(doc: dict[str, Any], values: dict[str, Any]) -> analysis.LinearModel:
    return analysis.linear_model(gearspace.build_model(with_values(doc, values), symbolic=False))


def close(a: float, b: float, scale: float = 0.0) -> bool:
    return math.isclose(a, b, rel_tol=RTOL, abs_tol=RTOL * scale)


def check_point(frame: pd.DataFrame, i: int, lm: analysis.LinearModel, outputs: list[Any]) -> None:
    """Row i of a study's frame equals the one-by-one model and its analysis."""
    row = frame.iloc[i]
    assert row["status"] == "ok", row["error_message"]
    modes = lm.modes()
    scale = max(m.frequency_hz for m in modes)
    for j, m in enumerate(modes, start=1):
        assert row[f"mode_{j}_kind"] == m.kind
        assert close(row[f"mode_{j}_hz"], m.frequency_hz, scale), (i, j, row[f"mode_{j}_hz"], m.frequency_hz)
        if m.damping_ratio is None:
            assert math.isnan(row[f"mode_{j}_zeta"])
        else:
            assert close(row[f"mode_{j}_zeta"], m.damping_ratio, 1.0), (i, j)
    assert f"mode_{len(modes) + 1}_hz" not in frame or math.isnan(row[f"mode_{len(modes) + 1}_hz"])
    gains = lm.dc_gains()
    assert gains is not None
    for o in outputs:
        if isinstance(o, dict) and "dc_gain" in o:
            pair = o["dc_gain"]
            want = gains[lm.outputs.index(pair["output"]), lm.inputs.index(pair["input"])]
            got = row[f"dc_gain_{pair['input']}_{pair['output']}"]
            finite = np.abs(gains[np.isfinite(gains)])
            assert close(got, want, float(finite.max()) if finite.size else 1.0), (i, pair, got, want)
        if isinstance(o, dict) and "entry" in o:
            e = o["entry"]
            M = getattr(lm, e["matrix"])
            rows = lm.outputs if e["matrix"] in "CD" else lm.coordinates
            cols = lm.inputs if e["matrix"] in "BD" else lm.coordinates
            want = M[rows.index(e["row"]), cols.index(e["column"])]
            got = row[f"{e['matrix']}[{e['row']},{e['column']}]"]
            assert close(got, want, float(np.max(np.abs(M)))), (i, e, got, want)


PAPER_OUTPUTS: list[Any] = [
    "modes",
    {"dc_gain": {"input": "T_engine", "output": "n_wheel_L"}},
    {"dc_gain": {"input": "T_wheel_R", "output": "n_engine"}},
    {"entry": {"matrix": "A", "row": "w1", "column": "fs"}},
    {"entry": {"matrix": "B", "row": "w4", "column": "T_wheel_L"}},
    {"entry": {"matrix": "C", "row": "n_engine", "column": "w1"}},
]


def test_paper_grid_in_batch_equals_build_model_at_every_point() -> None:
    vary = [
        Parameter("k", start=1000, stop=20000, count=3, scale="log"),
        Parameter("d", values=[0.5, 5, 40]),
        Parameter("J_1", start=0.1, stop=0.4, count=2),
    ]
    result = study(PAPER, vary, outputs=PAPER_OUTPUTS, executor="serial")
    frame = result.to_dataframe()
    assert len(frame) == 18 and list(frame.columns[:3]) == ["k", "d", "J_1"]
    assert (frame["evaluation"] == "batch").all()
    for i, (k, d, j1) in enumerate(result.points):
        check_point(frame, i, expected_point(PAPER, {"k": k, "d": d, "J_1": j1}), PAPER_OUTPUTS)
    ds = result.to_dataset()
    assert ds["mode_3_hz"].dims == ("k", "d", "J_1") and ds["mode_3_hz"].shape == (3, 3, 2)
    assert float(ds["mode_3_hz"].sel(k=20000.0, d=40.0, J_1=0.4)) == frame["mode_3_hz"].iloc[17]


def test_eight_speed_drivetrain_grid_in_batch_equals_build_model() -> None:
    outputs: list[Any] = [
        "modes",
        {"dc_gain": {"input": "T_engine", "output": "tw_prop"}},
        {"entry": {"matrix": "A", "row": "engine", "column": "damper"}},
    ]
    vary = [
        Parameter("k_damper", values=[400, 1200, 5000]),
        Parameter("d_half", values=[5, 15]),
        Parameter("J_engine", values=[0.15, 0.25]),
        Parameter("k_prop", values=[15000, 30000]),
    ]
    result = study(EIGHT, vary, outputs=outputs, executor="serial")
    frame = result.to_dataframe()
    assert (frame["evaluation"] == "batch").all() and len(frame) == 24
    for i, row in enumerate(result.points):
        check_point(frame, i, expected_point(EIGHT, dict(zip(result.symbols, row, strict=True))), outputs)


def test_zero_values_are_computed_exactly() -> None:
    # d = 0 drops the propeller shaft's damping; d_1 = 0 the engine's damping to ground: both exact, one by one
    vary = [Parameter("d", values=[0, 5, 10, 20]), Parameter("d_1", values=[0, 0.01, 0.02, 0.03])]
    result = study(PAPER, vary, outputs=PAPER_OUTPUTS, executor="serial")
    frame = result.to_dataframe()
    zero = (frame["d"] == 0) | (frame["d_1"] == 0)
    assert (frame.loc[zero, "evaluation"] == "exact").all() and (frame.loc[~zero, "evaluation"] == "batch").all()
    for i, (d, d1) in enumerate(result.points):
        check_point(frame, i, expected_point(PAPER, {"d": d, "d_1": d1}), PAPER_OUTPUTS)


def test_zero_dampings_to_ground_give_a_rigid_mode_exactly() -> None:
    zeros = {f"d_{i}": [0.0] for i in range(1, 6)}
    vary = [Parameter(s, values=v) for s, v in zeros.items()] + [Parameter("k", values=[1000, 2000])]
    frame = study(PAPER, vary, outputs=PAPER_OUTPUTS, executor="serial").to_dataframe()
    assert list(frame["mode_1_kind"]) == ["rigid", "rigid"] and (frame["evaluation"] == "exact").all()
    for i, k in enumerate(frame["k"]):
        check_point(frame, i, expected_point(PAPER, {**{s: 0 for s in zeros}, "k": k}), PAPER_OUTPUTS)
    assert np.isinf(frame["dc_gain_T_engine_n_wheel_L"]).all()  # a free rotation: the speed has a pole at 0


def test_a_failing_point_is_recorded_in_its_row() -> None:
    result = study(PAPER, [Parameter("k", values=[0, 1000, 5000])], executor="serial")
    frame = result.to_dataframe()
    assert list(frame["status"]) == ["failed", "ok", "ok"]
    assert frame["error_code"][0] == "nonpositive_stiffness" and "stiffness" in frame["error_message"][0].lower()
    assert pd.isna(frame["error_code"][1]) and math.isnan(frame["mode_1_hz"][0])
    assert result.failed.tolist() == [True, False, False]


def test_teeth_groups_each_get_their_structure() -> None:
    vary = [Parameter("z_ip", values=[11, 13]), Parameter("k", start=2000, stop=9000, count=8)]
    result = study(PAPER, vary, outputs=PAPER_OUTPUTS, executor="serial")
    frame = result.to_dataframe()
    assert (frame["evaluation"] == "batch").all() and frame["z_ip"].tolist() == [11.0] * 8 + [13.0] * 8
    for i, (z, k) in enumerate(result.points):
        check_point(frame, i, expected_point(PAPER, {"z_ip": int(z), "k": k}), PAPER_OUTPUTS)
    assert not np.allclose(frame["mode_3_hz"][:8], frame["mode_3_hz"][8:])  # the ratio moves the mode
    small = study(PAPER, [Parameter("z_ip", values=[11, 12, 13])], executor="serial").to_dataframe()
    assert (small["evaluation"] == "exact").all()  # one point per teeth value: one by one


def two_oscillators() -> dict[str, Any]:
    """Two inertias, each on its own spring to a grounded shaft: sqrt(k_1/J_1) and sqrt(k_2/J_2), uncoupled."""
    return document(
        shaft("w0", 1, 0),
        ground("g", "w0"),
        shaft("w1", sym("J_1", 1), sym("d_1", 0.01)),
        shaft("w2", sym("J_2", 1), sym("d_2", 0.01)),
        flex("f1", "w0", "w1", sym("k_1", 100), 0),
        flex("f2", "w0", "w2", sym("k_2", 100), 0),
        torque("T", "w1"),
        speed_sensor("n1", "w1"),
    )


def test_tracking_follows_a_mode_through_a_crossing() -> None:
    k1 = Parameter("k_1", start=20, stop=500, count=24, scale="log")  # crosses k_2 = 100 between two points
    frame = study(two_oscillators(), [k1], executor="serial").to_dataframe()
    f1 = np.sqrt(frame["k_1"].to_numpy()) / (2 * np.pi)  # the w1 oscillator, J_1 = 1
    f2 = np.full_like(f1, 10 / (2 * np.pi))
    assert np.allclose(frame["mode_1_hz"], np.minimum(f1, f2), rtol=1e-3)  # sorted: mode 1 jumps shape
    assert np.allclose(frame["mode_2_hz"], np.maximum(f1, f2), rtol=1e-3)
    tracks = {c: frame[c].to_numpy() for c in ("track_1_hz", "track_2_hz")}
    assert len([c for c in frame.columns if c.startswith("track_") and c.endswith("_hz")]) == 2
    assert np.allclose(tracks["track_1_hz"], f1, rtol=1e-3)  # track 1 starts as the lower mode: w1's
    assert np.allclose(tracks["track_2_hz"], f2, rtol=1e-3)
    assert frame["track_1_mac"][1:].min() > 0.999
    chunked = study(two_oscillators(), [k1], executor="serial", chunk_size=5).to_dataframe()  # pairs across chunks
    assert np.allclose(chunked["track_1_hz"], f1, rtol=1e-3) and np.allclose(chunked["track_2_hz"], f2, rtol=1e-3)


def test_tracking_on_a_grid_follows_lines_and_the_first_column() -> None:
    vary = [Parameter("k_2", values=[60, 150]), Parameter("k_1", start=20, stop=500, count=12, scale="log")]
    result = study(two_oscillators(), vary, executor="serial")
    frame = result.to_dataframe()
    f1 = np.sqrt(frame["k_1"].to_numpy()) / (2 * np.pi)
    assert np.allclose(frame["track_1_hz"], f1, rtol=1e-3)  # the w1 oscillator on every line
    assert np.allclose(frame["track_2_hz"], np.sqrt(frame["k_2"].to_numpy()) / (2 * np.pi), rtol=1e-3)
    assert result.to_dataset()["track_1_hz"].shape == (2, 12)


def test_executors_give_the_same_bits() -> None:
    vary = [Parameter("k", start=1000, stop=20000, count=15, scale="log"), Parameter("d", values=[0, 1, 5, 20])]
    kwargs: dict[str, Any] = {"outputs": PAPER_OUTPUTS, "chunk_size": 16}
    serial = study(PAPER, vary, executor="serial", **kwargs)
    processes = study(PAPER, vary, executor="processes", workers=2, **kwargs)
    with ThreadPoolExecutor(2) as pool:
        threads = study(PAPER, vary, executor=pool, **kwargs)
    for other in (processes, threads):
        assert np.array_equal(serial.eigenvalues, other.eigenvalues, equal_nan=True)
        assert serial.tracks is not None and other.tracks is not None
        assert np.array_equal(serial.tracks, other.tracks)
        for name, values in serial.values.items():
            assert np.array_equal(values, other.values[name], equal_nan=True)
        assert serial.to_dataframe().equals(other.to_dataframe())


def test_sampled_designs() -> None:
    vary = [Parameter("k", start=100, stop=10000, scale="log"), Parameter("d", start=1, stop=9)]
    for design in ("random", "lhs", "sobol"):
        a = study(PAPER, vary, design=design, samples=32, seed=3, executor="serial")
        b = study(PAPER, vary, design=design, samples=32, seed=3, executor="serial")
        assert np.array_equal(a.points, b.points) and np.array_equal(a.eigenvalues, b.eigenvalues)
        assert a.tracks is None and "track_1_hz" not in a.to_dataframe()
        k, d = a.points.T
        assert k.min() >= 100 and k.max() <= 10000 and d.min() >= 1 and d.max() <= 9
        with pytest.raises(StudyError, match=r"^design: a .* design is not a grid"):
            a.to_dataset()
    lhs = design_points(vary, "lhs", samples=10, seed=1)
    strata = np.floor(np.log10(lhs[:, 0] / 100) / 2 * 10).astype(int)  # log space: one point per tenth
    assert sorted(strata.tolist()) == list(range(10))


@pytest.mark.parametrize(
    ("kwargs", "field", "text"),
    [
        ({"vary": [{"symbol": "nope", "values": [1]}]}, "vary[0].symbol", "unknown symbol 'nope'"),
        ({"vary": [{"symbol": "w1", "values": [1]}]}, "vary[0].symbol", "component id, not a number parameter"),
        ({"vary": [{"symbol": "inertia", "values": [1]}]}, "vary[0].symbol", "not a parameter symbol"),
        ({"vary": [{"symbol": "k", "values": []}]}, "vary[0].values", "empty"),
        ({"vary": [{"symbol": "k", "start": 5, "stop": 1, "count": 3}]}, "vary[0].stop", "reversed"),
        ({"vary": [{"symbol": "k", "start": 5, "stop": 5, "count": 3}]}, "vary[0].stop", "empty"),
        ({"vary": [{"symbol": "k", "start": 1, "stop": 5, "count": 0}]}, "vary[0].count", "at least 1"),
        ({"vary": [{"symbol": "k", "start": 0, "stop": 5, "count": 3, "scale": "log"}]}, "vary[0].start", "log"),
        ({"vary": [{"symbol": "k", "values": [-1, 2], "scale": "log"}]}, "vary[0].values", "log"),
        ({"vary": [{"symbol": "k", "start": 1, "stop": 5, "count": 2, "scale": "cubic"}]}, "vary[0].scale", "log"),
        ({"vary": [{"symbol": "z_ip", "values": [13.5]}]}, "vary[0].values", "whole number"),
        ({"vary": ["k=1:2:4", "k=3,4"]}, "vary[1].symbol", "varied twice"),
        ({"vary": []}, "vary", "at least one"),
        (
            {"vary": [{"symbol": s, "start": 1, "stop": 2, "count": 100} for s in ("k", "d", "J_1", "J_2")]},
            "vary",
            "more than the limit of 10,000,000",
        ),
        ({"vary": ["k=1:2"], "design": "lhs", "samples": MAX_POINTS + 1}, "samples", "more than the limit"),
        ({"vary": ["k=1:2"], "design": "lhs"}, "samples", "needs samples"),
        ({"vary": ["k=1:2:3"], "design": "halton"}, "design", "one of grid"),
        ({"vary": ["k=1:2"]}, "vary[0].count", "a grid needs count"),
        ({"outputs": ["poles"]}, "outputs[0]", "an output is 'modes'"),
        ({"outputs": [{"dc_gain": {"input": "T_x", "output": "n_engine"}}]}, "outputs[0].dc_gain.input", "no input"),
        ({"outputs": [{"dc_gain": {"input": "T_engine", "output": "w1"}}]}, "outputs[0].dc_gain.output", "no output"),
        ({"outputs": [{"entry": {"matrix": "M_q", "row": "w1", "column": "w1"}}]}, "outputs[0].entry.matrix", "A, B"),
        ({"outputs": [{"entry": {"matrix": "A", "row": "w2", "column": "w1"}}]}, "outputs[0].entry.row", "no row"),
        ({"outputs": [{"entry": {"matrix": "B", "row": "w1", "column": "w1"}}]}, "outputs[0].entry.column", "column"),
        ({"chunk_size": 0}, "chunk_size", "positive integer"),
    ],
)
def test_refusals_name_their_field(kwargs: dict[str, Any], field: str, text: str) -> None:
    arguments: dict[str, Any] = {"vary": ["k=1000:2000:3"], **kwargs}
    vary = arguments.pop("vary")
    with pytest.raises(StudyError, match=text) as info:
        Study(PAPER, vary, **arguments)
    assert info.value.field == field and str(info.value).startswith(f"{field}: ")
    assert isinstance(info.value, ValueError)


def test_unvalued_symbols_must_be_varied() -> None:
    doc = two_oscillators()
    doc["components"][4]["stiffness"] = {"symbol": "k_1"}  # no value
    with pytest.raises(StudyError, match=r"^document: these symbols have no value and are not varied: k_1"):
        Study(doc, ["J_1=1,2"])
    frame = study(doc, ["k_1=50,100"], executor="serial").to_dataframe()  # varied: it has values
    assert (frame["status"] == "ok").all()


def test_parameter_texts_and_ranges() -> None:
    assert Parameter.from_spec("k=100:10000:3:log").grid_values().tolist() == [100.0, 1000.0, 10000.0]
    assert Parameter.from_spec("d=0.5,1,2").values == (0.5, 1.0, 2.0)
    assert Parameter("k", start=1, stop=2, count=5).grid_values().tolist() == [1, 1.25, 1.5, 1.75, 2]
    assert Parameter("k", start=3, stop=3, count=1).grid_values().tolist() == [3.0]
    with pytest.raises(StudyError, match=r"^vary\[2\]: write symbol"):
        Parameter.from_spec("k", field="vary[2]")


def test_result_is_a_study_result() -> None:
    result = study(PAPER, ["k=1000:2000:2"], executor="serial")
    assert isinstance(result, StudyResult) and result.symbols == ("k",)


def test_given_points_are_evaluated_like_a_grid() -> None:
    points = np.array([[3000.0, 2.0], [0.0, 2.0], [8000.0, 0.0], [5000.0, 5.0]] * 4)
    result = Study.from_points(PAPER, ["k", "d"], points, outputs=PAPER_OUTPUTS).run("serial")
    frame = result.to_dataframe()
    assert result.tracks is None and frame["status"].tolist()[:4] == ["ok", "failed", "ok", "ok"]
    assert frame["evaluation"].tolist()[:4] == ["batch", "exact", "exact", "batch"]
    for i in (0, 2, 3):
        check_point(frame, i, expected_point(PAPER, {"k": points[i, 0], "d": points[i, 1]}), PAPER_OUTPUTS)
    with pytest.raises(StudyError, match=r"^points: points is a finite array of shape \(n, 2\)"):
        Study.from_points(PAPER, ["k", "d"], np.ones((3, 3)))


def test_batch_classification_is_the_analysis_one_row_by_row() -> None:
    from gearspace.analysis.eigen import CONJUGATE, classify_eigenvalues, vibration_modes

    rows = np.array(
        [
            [0, -2, 1e-12 + 3j, 1e-12 - 3j, -1 + 1e-13j],  # rigid, real, undamped pair, a real with rounding
            [-0.5 + 2j, -0.5 - 2j, -0.1 + 2j, -0.1 - 2j, -4],  # two pairs, listed by |lambda|
            [-1, -1, -3, 5e-10, -2 + 0j],  # a double real root, a near-zero
        ],
        dtype=complex,
    )
    codes, values, order = classify_eigenvalues(rows)
    expected = [
        ([0j, -1 + 0j, -2 + 0j, 3j], ["rigid", "real", "real", "oscillating"]),
        ([-0.1 + 2j, -0.5 + 2j, -4 + 0j], ["oscillating", "oscillating", "real"]),
        ([0j, -1 + 0j, -1 + 0j, -2 + 0j, -3 + 0j], ["rigid", "real", "real", "real", "real"]),
    ]
    for r, (want_values, want_kinds) in enumerate(expected):
        listed = [k for k in order[r] if codes[r, k] != CONJUGATE]
        assert [values[r, k] for k in listed] == want_values
        assert [("rigid", "real", "oscillating")[codes[r, k]] for k in listed] == want_kinds
    for r in range(len(rows)):
        modes = vibration_modes(rows[r], np.eye(5, dtype=complex), np.eye(5), list("abcde"), ["speed"] * 5)
        listed = [k for k in order[r] if codes[r, k] != CONJUGATE]
        assert [values[r, k] for k in listed] == [m.eigenvalue for m in modes]
        assert [("rigid", "real", "oscillating")[codes[r, k]] for k in listed] == [m.kind for m in modes]


def test_an_invalid_document_is_refused_unless_the_study_varies_what_is_wrong() -> None:
    doc = load_json(EXAMPLES / "paper_fig3.json")
    doc["components"][5]["stiffness"]["value"] = 0  # the propeller shaft's k: invalid as drawn
    frame = study(doc, ["k=1000,2000"], executor="serial").to_dataframe()
    assert (frame["status"] == "ok").all()
    with pytest.raises(StudyError, match=r"^document: the document is invalid: The stiffness of 'fs' is 0"):
        Study(doc, ["d=1,2"])
