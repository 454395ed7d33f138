"""The dynamic analysis (gearspace.analysis, and its request adapter gearspace.api.analysis_request) against closed
forms, an independent undamped eigenproblem in angles, numpy on the model's own A, momentum conservation at a clutch,
and DC gains; the modes and DC gains computed once per model."""

from __future__ import annotations

import dataclasses
import math
import re
from typing import Any

import numpy as np
import pytest
import scipy.linalg
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gearspace
from gearspace import analysis
from gearspace.analysis import AnalysisError, Signal
from gearspace.api.analysis_request import analyze_request
from tests.helpers import (
    EXAMPLES,
    ROOT,
    clutch,
    document,
    flex,
    gear,
    ground,
    load_json,
    present,
    shaft,
    speed_sensor,
    torque,
    torsion_sensor,
)


def linear_of(doc: dict[str, Any]) -> analysis.LinearModel:
    return analysis.linear_model(gearspace.build_model(doc, symbolic=False))


def one_shaft(J: float = 2.0, d: float = 0.5) -> dict[str, Any]:
    return document(shaft("s", J, d), torque("T", "s"), speed_sensor("n", "s"))


# -- closed forms ------------------------------------------------------------------------------------------------


def test_a_damped_shaft_is_a_first_order_lag() -> None:
    J, d = 2.0, 0.5
    linear = linear_of(one_shaft(J, d))
    (mode,) = analysis.modes(linear)
    assert mode.kind == "real" and mode.eigenvalue == pytest.approx(-d / J)
    assert mode.time_constant_s == pytest.approx(J / d) and mode.damping_ratio == pytest.approx(1.0)
    response = analysis.time_response(linear, "step", t_end=20, points=201)
    t = response.t
    assert response.outputs["n"] == pytest.approx((1 - np.exp(-d * t / J)) / d, abs=1e-12)  # J w' = -d w + 1
    assert response.final_value == {"n": pytest.approx(1 / d)}
    impulse = analysis.time_response(linear, "impulse", t_end=20, points=201)
    assert impulse.outputs["n"] == pytest.approx(np.exp(-d * t / J) / J, abs=1e-12)


def two_inertias(J1: float, J2: float, k: float, damping: float = 0.0) -> dict[str, Any]:
    return document(
        shaft("a", J1),
        shaft("b", J2),
        flex("f", "a", "b", k, damping),
        torque("T", "a"),
        speed_sensor("n_b", "b"),
        torsion_sensor("phi", "f"),
    )


def test_two_inertias_on_a_spring() -> None:
    J1, J2, k = 0.5, 2.0, 800.0
    result = analyze_request(two_inertias(J1, J2, k), {"frequency_response": {"points": 400}})
    kinds = [m["kind"] for m in result["modes"]]
    assert kinds == ["rigid", "oscillating"]
    omega = math.sqrt(k * (J1 + J2) / (J1 * J2))
    spring = result["modes"][1]
    assert spring["frequency_hz"] == pytest.approx(omega / (2 * math.pi), rel=1e-12)
    assert spring["damping_ratio"] == pytest.approx(0.0, abs=1e-9)
    # The shapes: the two shafts swing against each other, the lighter one J2/J1 times as far.
    shape = {s: complex(v["re"], v["im"]) for s, v in spring["shape"].items()}
    assert shape["a"] / shape["b"] == pytest.approx(-J2 / J1)
    assert set(spring["dominant"]) == {"a", "f"}
    assert [w["code"] for w in result["warnings"]] == ["undamped_modes"]
    # A free pair has no DC gain to the speed (it spins up), but the torsion settles: T J2 / (k (J1 + J2)).
    gains = {(p["input"], p["output"]): p["dc_gain"] for p in result["frequency_response"]["pairs"]}
    assert gains[("T", "n_b")] is None
    assert gains[("T", "phi")] == pytest.approx(J2 / (k * (J1 + J2)))
    assert result["frequency_response"]["resonances_hz"] == [pytest.approx(omega / (2 * math.pi))]


def test_a_gear_reflects_inertia_by_the_square_of_its_ratio() -> None:
    # Motor J1 geared down (z1 = 12 to z2 = 48: the load side turns 4 times slower) to J2, whose spring k holds it
    # to the ground: omega^2 = k / (J2 + n^2 J1), n = 4.
    J1, J2, k, z1, z2 = 0.01, 0.3, 5000.0, 12, 48
    doc = document(
        shaft("motor", J1),
        shaft("load", J2),
        shaft("frame"),
        ground("g", "frame"),
        gear("pair", "motor", "load", z1, z2),
        flex("spring", "load", "frame", k, 0),
        torque("T", "motor"),
    )
    (mode,) = analysis.modes(linear_of(doc))
    n = z2 / z1
    assert mode.frequency_hz == pytest.approx(math.sqrt(k / (J2 + n**2 * J1)) / (2 * math.pi), rel=1e-12)


# -- the paper's example -----------------------------------------------------------------------------------------


def paper() -> dict[str, Any]:
    doc: dict[str, Any] = load_json(EXAMPLES / "paper_fig3.json")
    return doc


def test_the_paper_example_against_numpy_on_its_own_A() -> None:
    model = gearspace.build_model(paper(), symbolic=False)
    A = np.asarray(model.A.numeric)
    result = analyze_request(paper(), {"frequency_response": {}})
    expected = sorted(np.linalg.eigvals(A), key=lambda z: (abs(z), z.imag))
    found = [complex(m["eigenvalue"]["re"], m["eigenvalue"]["im"]) for m in result["modes"]]
    listed = [z for z in expected if z.imag >= -1e-12]  # one per conjugate pair
    assert sorted(found, key=lambda z: (abs(z), z.imag)) == pytest.approx(listed, rel=1e-9)
    propeller = next(m for m in result["modes"] if m["kind"] == "oscillating")
    assert "fs" in propeller["dominant"]  # the propeller shaft's torsional mode
    # DC gain = -C A^-1 B + D (every shaft is damped: A is invertible)
    B, C, D = (np.asarray(model[n].numeric) for n in ("B", "C", "D"))
    dc = D - C @ np.linalg.solve(A, B)
    for pair in result["frequency_response"]["pairs"]:
        i, j = model.C.rows.index(pair["output"]), model.B.cols.index(pair["input"])
        assert pair["dc_gain"] == pytest.approx(dc[i, j], rel=1e-9)
        assert pair["magnitude_db"][0] == pytest.approx(
            20 * math.log10(abs(dc[i, j])), abs=0.2
        )  # a decade below the slowest mode


def undamped(doc: dict[str, Any]) -> dict[str, Any]:
    """The same drivetrain without any damping."""
    out = dataclasses.replace(gearspace.load(doc))
    components = []
    for c in out.components:
        if isinstance(c, (gearspace.RigidShaft, gearspace.FlexibleShaft)):
            c = dataclasses.replace(c, damping=gearspace.Parameter(None, sympy.Integer(0)))
        components.append(c)
    undamped_doc: dict[str, Any] = dataclasses.replace(out, components=tuple(components)).to_document()
    return undamped_doc


def test_undamped_frequencies_equal_the_eigenproblem_in_angles() -> None:
    """DESIGN.md: theta are the angles of the speed coordinates; M_theta = G^T M_bar G with G the speed rows and
    columns of J_x; a flexible shaft between a and b twists by g^T theta with g = G[a] - G[b]; K = sum k g g^T;
    omega^2 are the generalized eigenvalues of (K, M_theta). Built here from the exact J_x, not from A."""
    doc = undamped(paper())
    model = gearspace.build_model(doc, symbolic=False)
    states = [s.id for s in model.states]
    speed_rows = [i for i, s in enumerate(model.states) if s.kind == "speed"]
    speed_cols = [k for k, q in enumerate(model.coordinates) if model.states[states.index(q)].kind == "speed"]
    J_x = np.array(model.J_x.exact, dtype=object).astype(float)
    G = J_x[np.ix_(speed_rows, speed_cols)]
    inertias = np.array([float(present(model.M_bar.exact)[i, i]) for i in speed_rows])
    M_theta = G.T @ np.diag(inertias) @ G
    K = np.zeros_like(M_theta)
    row_of = {states[i]: r for r, i in enumerate(speed_rows)}
    topology = gearspace.load(doc)
    for fs in topology.of_type(gearspace.FlexibleShaft):
        g = G[row_of[fs.a]] - G[row_of[fs.b]]
        K += float(fs.stiffness.value) * np.outer(g, g)  # type: ignore[arg-type]
    omega2 = scipy.linalg.eigh(K, M_theta, eigvals_only=True)
    expected = sorted(math.sqrt(w) / (2 * math.pi) for w in omega2 if w > 1e-9 * omega2.max())
    found = sorted(m.frequency_hz for m in analysis.modes(analysis.linear_model(model)) if m.kind == "oscillating")
    assert found == pytest.approx(expected, rel=1e-9)
    assert len(found) == 1  # the propeller shaft; the rest are rigid-body modes


# -- shifts ------------------------------------------------------------------------------------------------------


def test_a_clutch_engagement_keeps_the_momentum_and_loses_the_classical_energy() -> None:
    J1, J2, w1, w2 = 0.3, 1.2, 100.0, 20.0
    doc = document(shaft("a", J1), shaft("b", J2), clutch("c", "a", "b", False), speed_sensor("n_a", "a"))
    simulation = analysis.simulate_shift(
        gearspace.load(doc),
        [{"time": 0, "engaged": []}, {"time": 0.2, "engaged": ["c"]}],
        t_end=0.5,
        points=51,
        initial_state={"a": w1, "b": w2},
    )
    (event,) = simulation.events
    final = (J1 * w1 + J2 * w2) / (J1 + J2)
    assert simulation.states["a"][-1] == pytest.approx(final) and simulation.states["b"][-1] == pytest.approx(final)
    assert event["energy_lost_j"] == pytest.approx(J1 * J2 * (w1 - w2) ** 2 / (2 * (J1 + J2)))
    assert event["applied"] == ["c"] and event["released"] == []
    switch = int(np.flatnonzero(simulation.t == 0.2)[0])  # the switch time twice: before, then after
    assert simulation.states["a"][switch] == pytest.approx(w1) and simulation.states["a"][switch + 1] == pytest.approx(
        final
    )
    # opening it again: the speeds stay
    reopened = analysis.simulate_shift(
        gearspace.load(doc),
        [{"time": 0, "engaged": ["c"]}, {"time": 0.1, "engaged": []}],
        t_end=0.3,
        points=31,
        initial_state={"a": 5.0},
    )
    assert reopened.events[0]["energy_lost_j"] == pytest.approx(0.0, abs=1e-12)
    assert reopened.states["b"][-1] == pytest.approx(5.0)


def test_an_upshift_of_the_eight_speed() -> None:
    doc = load_json(EXAMPLES / "eight_speed_automatic.json")
    result = analyze_request(
        doc,
        {
            "shift": {
                "sequence": [{"time": 0, "mode": "1"}, {"time": 0.5, "mode": "2"}],
                "inputs": {"T_engine": {"kind": "constant", "value": 100}},
                "initial_state": {"input": 100},
                "t_end": 1.0,
                "points": 201,
            }
        },
    )
    shift = result["shift"]
    (event,) = shift["events"]
    assert (event["from"], event["to"], event["applied"], event["released"]) == ("1", "2", ["clutch_E"], ["clutch_C"])
    assert event["energy_lost_j"] > 0
    # Before and after the switch each gear's ratio holds.
    speeds = {s: np.array(v) for s, v in shift["states"].items()}
    t = np.array(shift["t"])
    before, after = t < 0.5, t > 0.5
    assert speeds["input"][before] / speeds["output"][before] == pytest.approx(108 / 23)
    assert speeds["input"][after] / speeds["output"][after] == pytest.approx(72 / 23)
    # The momentum M_q q is kept across the switch, in the coordinates of the new mode.
    assert [s["dof"] for s in shift["segments"]] == [1, 1]


# -- limits and diagnostics --------------------------------------------------------------------------------------


def test_a_very_stiff_shaft_does_not_blow_up_and_the_grid_is_flagged() -> None:
    doc = two_inertias(0.5, 2.0, 1e12, damping=1.0)
    result = analyze_request(doc, {"time_response": {"kind": "step", "t_end": 1.0, "points": 101}})
    values = result["time_response"]["outputs"]["n_b"]
    assert all(v is not None and math.isfinite(v) for v in values)
    # the rigid rotation under a unit torque: w = t / (J1 + J2) (the spring's wiggle is tiny at this stiffness)
    assert values[-1] == pytest.approx(1.0 / 2.5, rel=1e-3)
    assert "coarse_time_grid" in [w["code"] for w in result["warnings"]]


def test_an_unstable_model_is_reported() -> None:
    # No document gives one (every component is passive); a model changed by hand does.
    linear = linear_of(one_shaft())
    grown = dataclasses.replace(linear, A=-linear.A)
    codes = [d.code.value for d in analysis.mode_warnings(grown)]
    assert codes == ["unstable_model"]
    response = analysis.time_response(grown, "step", t_end=1e5, points=101)
    assert np.isnan(response.outputs["n"][-1])  # diverged: no number, not garbage


def test_bad_requests_name_the_problem() -> None:
    with pytest.raises(AnalysisError, match="'nope' is not an input"):
        analyze_request(paper(), {"time_response": {"input": "nope"}})
    with pytest.raises(AnalysisError, match="2 to 5000 points"):
        analyze_request(paper(), {"frequency_response": {"points": 10**6}})
    with pytest.raises(AnalysisError, match="breaks the constraints"):
        analyze_request(paper(), {"time_response": {"initial_state": {"w1": 1.0, "w2": 1.0}}})
    with pytest.raises(AnalysisError, match="mode '9'"):
        analyze_request(
            load_json(EXAMPLES / "eight_speed_automatic.json"),
            {"shift": {"sequence": [{"time": 0, "mode": "9"}], "t_end": 1}},
        )
    with pytest.raises(AnalysisError, match="needs a numeric model"):
        analyze_request(document(shaft("s", {"symbol": "J"}), torque("T", "s")), {})
    with pytest.raises(AnalysisError, match="kinds: constant"):
        Signal.from_dict({"kind": "square"}, "T")


def test_signals() -> None:
    t = np.linspace(0, 2, 5)
    assert Signal.from_dict({"kind": "step", "value": 2, "time": 1}, "T").sample(t).tolist() == [0, 0, 2, 2, 2]
    assert Signal.from_dict({"kind": "ramp", "slope": 2, "time": 0.5}, "T").sample(t).tolist() == [0, 0, 1, 2, 3]
    table = Signal.from_dict({"kind": "table", "points": [[0, 0], [1, 10]]}, "T")
    assert table.sample(t).tolist() == [0, 5, 10, 10, 10]
    sine = Signal.from_dict({"kind": "sine", "amplitude": 2, "frequency_hz": 0.25, "offset": 1}, "T").sample(t)
    assert sine == pytest.approx([1, 1 + 2 * math.sin(math.pi / 4), 3, 1 + 2 * math.sin(3 * math.pi / 4), 1])


def test_a_ramp_simulation_is_exact() -> None:
    # J w' = -d w + s t  ->  w = (s/d) (t - tau (1 - e^{-t/tau})), tau = J/d: exact at any step (first-order hold)
    J, d, s = 2.0, 0.5, 3.0
    linear = linear_of(one_shaft(J, d))
    response = analysis.time_response(linear, "simulation", inputs={"T": Signal("ramp", slope=s)}, t_end=10, points=11)
    tau = J / d
    t = response.t
    assert response.outputs["n"] == pytest.approx(s / d * (t - tau * (1 - np.exp(-t / tau))), abs=1e-10)


@st.composite
def stable_chains(draw: st.DrawFn) -> dict[str, Any]:
    """A chain of damped shafts joined by damped springs and gears: every mode decays."""
    n = draw(st.integers(1, 4))
    components: list[dict[str, Any]] = []
    for i in range(n):
        components.append(shaft(f"s{i}", draw(st.integers(1, 10)) / 10, draw(st.integers(1, 10)) / 10))
        if i:
            if draw(st.booleans()):
                components.append(
                    flex(f"f{i}", f"s{i - 1}", f"s{i}", draw(st.integers(10, 2000)), draw(st.integers(0, 5)) / 10)
                )
            else:
                components.append(
                    gear(f"g{i}", f"s{i - 1}", f"s{i}", draw(st.integers(10, 50)), draw(st.integers(10, 50)))
                )
    components += [torque("T", "s0"), speed_sensor("n", f"s{n - 1}")]
    return document(*components)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(stable_chains())
def test_step_responses_of_stable_models_settle_at_the_dc_gain(doc: dict[str, Any]) -> None:
    linear = linear_of(doc)
    found = analysis.modes(linear)
    assert all(m.eigenvalue.real < 0 for m in found)
    slowest = max(m.time_constant_s or 0 for m in found)
    dc = analysis.dc_gains(linear)
    response = analysis.time_response(linear, "step", t_end=30 * slowest, points=3000)
    assert dc is not None
    assert response.outputs["n"][-1] == pytest.approx(dc[0, 0], rel=1e-6, abs=1e-9)
    assert response.final_value["n"] == pytest.approx(dc[0, 0])


def test_large_models_use_the_modal_form_and_agree_with_the_solves(monkeypatch: pytest.MonkeyPatch) -> None:
    from gearspace.analysis import frequency
    from tests.cases import chain

    linear = linear_of(chain(30, symbolic=False))  # 31 coordinates: above MODAL_ABOVE with the limit lowered
    s = 2j * np.pi * np.logspace(-2, 3, 200)
    monkeypatch.setattr(frequency, "MODAL_ABOVE", 10)
    modal = frequency.responses(linear, s)
    monkeypatch.setattr(frequency, "MODAL_ABOVE", 10**9)
    direct = frequency.responses(linear, s)
    assert np.max(np.abs(modal - direct)) <= 1e-9 * np.max(np.abs(direct))


def test_only_the_lowest_modes_carry_their_shapes() -> None:
    from tests.cases import chain

    linear = linear_of(chain(10, symbolic=False))
    found = analysis.modes(linear, shaped=3)
    assert [bool(m.shape) for m in found] == [True] * 3 + [False] * (len(found) - 3)
    assert all(m.dominant for m in found)  # named for every mode
    assert [m.eigenvalue for m in found] == [m.eigenvalue for m in analysis.modes(linear)]


# -- the library's shape: a model in, values out; what several analyses need computed once ----------------------


def test_the_modes_and_dc_gains_are_computed_once_per_model(monkeypatch: pytest.MonkeyPatch) -> None:
    from gearspace.analysis import frequency, gains
    from tests.cases import chain

    calls = {"eig": 0, "dc": 0}
    eig = np.linalg.eig

    def counted_eig(a: Any) -> Any:
        calls["eig"] += 1
        return eig(a)

    def counted_gains(*arrays: Any) -> Any:
        calls["dc"] += 1
        return gains.steady_state_gains(*arrays)

    monkeypatch.setattr(np.linalg, "eig", counted_eig)
    monkeypatch.setattr("gearspace.analysis.linear.steady_state_gains", counted_gains)
    doc = chain(50, symbolic=False)
    lm = linear_of(doc)
    assert len(lm.coordinates) > frequency.MODAL_ABOVE  # the responses come from the eigendecomposition too
    assert lm.modes() is lm.modes() and analysis.modes(lm) == list(lm.modes())
    analysis.frequency_response(lm, points=50)
    analysis.time_response(lm, "step", points=50)
    analysis.mode_warnings(lm)
    assert calls == {"eig": 1, "dc": 1}
    # ... and once per request of the service, which asks for all of them
    analyze_request(doc, {"frequency_response": {"points": 50}, "time_response": {"points": 50}})
    assert calls == {"eig": 2, "dc": 2}
    # A changed model is a new one, with its own modes; the kept values cannot go stale under a change in place.
    grown = dataclasses.replace(lm, A=-lm.A)
    assert grown.modes()[0].eigenvalue == pytest.approx(-lm.modes()[0].eigenvalue)
    with pytest.raises(ValueError, match="read-only"):
        lm.A[0, 0] = 1.0
    dc = analysis.dc_gains(lm)
    assert dc is not None and dc is not lm.dc_gains()  # the old function's copy may be changed by its caller
    dc[0, 0] = 0.0


def test_the_request_adapter_answers_with_the_library_values() -> None:
    doc = paper()
    options = {
        "modes": True,
        "frequency_response": {"pairs": [{"input": "T_engine", "output": "n_wheel_L"}], "points": 100},
        "time_response": {"kind": "step", "t_end": 5, "points": 101},
    }
    answer = analyze_request(doc, options)
    lm = linear_of(doc)
    assert answer["modes"] == [m.to_dict() for m in lm.modes()]
    bode = analysis.frequency_response(lm, [("T_engine", "n_wheel_L")], points=100)
    assert answer["frequency_response"] == bode.to_dict()
    assert answer["time_response"] == analysis.time_response(lm, "step", t_end=5, points=101).to_dict()
    assert analyze_request(doc, {"modes": False})["modes"] is None
    assert analysis.Mode is analysis.VibrationMode  # the name before issue 17
    with pytest.raises(AnalysisError, match="no part 'colour'"):
        analyze_request(doc, {"colour": "red"})
    with pytest.raises(AnalysisError, match="time_response of an analysis request is an object"):
        analyze_request(doc, {"time_response": [1]})
    with pytest.raises(gearspace.TopologyError):
        analyze_request({"schema_version": 1, "components": [{"id": "s", "type": "rigid_shaft", "inertia": -1}]}, {})


def test_a_shift_of_a_linear_model_defaults_its_horizon_to_the_model_s_modes() -> None:
    doc = load_json(EXAMPLES / "eight_speed_automatic.json")
    lm = analysis.linear_model(gearspace.build_model(doc, symbolic=False))
    sequence = [{"time": 0, "mode": "1"}, {"time": 0.05, "mode": "2"}]
    of_model = analysis.simulate_shift(lm, sequence, points=101)
    assert of_model.t[-1] == pytest.approx(analysis.default_horizon(lm, 101))
    of_topology = analysis.simulate_shift(gearspace.load(doc), sequence, points=101)
    assert of_topology.t.tolist() == of_model.t.tolist()
    assert of_topology.events == of_model.events


def test_the_python_block_of_docs_dynamics_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    block = re.search(r"```python\n(.*?)```", (ROOT / "docs" / "dynamics.md").read_text(), re.S)
    assert block is not None
    namespace: dict[str, Any] = {}
    exec(compile(block.group(1), "docs/dynamics.md", "exec"), namespace)
    assert namespace["modes"] == namespace["lm"].modes() and namespace["warnings"] == []
    assert namespace["bode"].pairs[0].dc_gain == pytest.approx(-2.8504, abs=1e-4)


def test_the_request_adapter_s_example_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    """The service's modules are not among tests/test_readme.py's documented ones: the adapter's Examples run here."""
    import doctest

    from gearspace.api import analysis_request

    monkeypatch.chdir(ROOT)
    (test,) = doctest.DocTestFinder(exclude_empty=True).find(analysis_request.analyze_request)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    report: list[str] = []
    runner.run(test, out=report.append)
    assert runner.failures == 0 and runner.tries >= 3, "".join(report)
