"""Local and global sensitivities (gearspace.study.derivatives, .sensitivity, .sobol).

The exact derivatives of the eigenvalues and of the DC gains against central finite differences of the whole
numeric pipeline (a numeric build_model at p +- h, p +- 2h: Richardson's 4-point formula) on the paper's example and
on the 8-speed drivetrain in 1st gear, teeth counts against finite differences of the symbolic A (the document
takes only whole teeth), and closed forms: a mass-spring-damper (under- and overdamped), two free inertias on a
spring (a rigid mode, the group-inverse DC gain of the torsion), repeated eigenvalues flagged. Sobol indices of an
additive function (known exactly) and of a drivetrain's shuffle frequency (what the physics says for sure).
"""

from __future__ import annotations

import doctest
import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
import sympy

import gearspace
from gearspace import analysis
from gearspace.core import Topology, with_engagement
from gearspace.core.build import teeth_symbols
from gearspace.study import derivatives as derivatives_module
from gearspace.study import sensitivity as sensitivity_module
from gearspace.study import sobol as sobol_module
from gearspace.study.derivatives import model_derivatives, topology_with_values
from gearspace.study.parameters import StudyError
from gearspace.study.sensitivity import dc_gain_sensitivities, eigenvalue_sensitivities
from gearspace.study.sobol import SobolOutput, sobol_analysis, sobol_indices
from tests.helpers import document, flex, ground, shaft, speed_sensor, sym, torque, torsion_sensor

PAPER = gearspace.example("paper_fig3")


def first_gear() -> Topology:
    topology = gearspace.load(gearspace.example("eight_speed_drivetrain"))
    assert topology.shift_table is not None
    gear = topology.shift_table.modes[0]
    assert gear.name == "1"
    return with_engagement(topology, gear.engaged)


def linear_at(topology: Topology, values: dict[str, float]) -> analysis.LinearModel:
    return analysis.linear_model(gearspace.build_model(topology_with_values(topology, values), symbolic=False))


def richardson(f: Callable[[float], Any], v: float, h: float) -> Any:
    """The 4-point central difference (error O(h^4))."""
    return (8 * (f(v + h) - f(v - h)) - (f(v + 2 * h) - f(v - 2 * h))) / (12 * h)


def check_against_differences(
    topology: Topology, values: dict[str, float] | None = None, gain_noise: float = 1e-9
) -> int:
    """Every mode's d lambda, d f, d zeta and every finite DC gain's derivative against finite differences.

    ``gain_noise``: the gains' rounding relative to the largest (the group inverse of a singular A, from its null
    spaces, rounds to about 1e-12 instead of 1e-16), over the relative step 1e-3.
    """
    if values:
        topology = topology_with_values(topology, values)
    eig = eigenvalue_sensitivities(topology)
    dc = dc_gain_sensitivities(topology)
    teeth = teeth_symbols(topology)
    scale = max(abs(m.mode.eigenvalue) for m in eig.modes)
    checked = 0
    for p in eig.parameters:
        v = eig.values[p]
        if p in teeth:
            continue  # whole numbers only in a document: test_teeth_derivatives_against_the_symbolic_A
        if v == 0:  # a damping of 0 cannot go below: no central difference
            if p == "d_housing":  # the grounded housing's damping: A does not depend on it at all
                assert all(m.eigenvalue[p] == 0 for m in eig.modes), p
            continue
        h = 1e-3 * abs(v)
        models = {k: linear_at(topology, {p: v + k * h}) for k in (-2, -1, 1, 2)}
        lam = {k: np.array([m.eigenvalue for m in lm.modes()]) for k, lm in models.items()}
        fd = (8 * (lam[1] - lam[-1]) - (lam[2] - lam[-2])) / (12 * h)
        noise = 1e-11 * scale / abs(v)  # rounding of the eigenvalues (1e-16 scale) over the step h
        for m in eig.modes:
            exact = m.eigenvalue[p]
            assert m.repeated is None and exact is not None
            assert abs(fd[m.index] - exact) <= 1e-5 * abs(exact) + noise, (p, m.index, exact, fd[m.index])
            if m.mode.kind == "oscillating":
                freq = {k: lm.modes()[m.index].frequency_hz for k, lm in models.items()}
                zeta = {k: lm.modes()[m.index].damping_ratio for k, lm in models.items()}
                fd_f = (8 * (freq[1] - freq[-1]) - (freq[2] - freq[-2])) / (12 * h)
                fd_z = (8 * (zeta[1] - zeta[-1]) - (zeta[2] - zeta[-2])) / (12 * h)  # type: ignore[operator]
                assert m.frequency_hz[p] == pytest.approx(fd_f, rel=1e-5, abs=noise)
                assert m.damping_ratio[p] == pytest.approx(fd_z, rel=1e-5, abs=noise / max(1.0, abs(m.mode.eigenvalue)))
                checked += 1
        gains = {k: lm.dc_gains() for k, lm in models.items()}
        assert dc.gains is not None and all(g is not None for g in gains.values())
        finite = np.isfinite(dc.gains)
        assert finite.any()
        with np.errstate(invalid="ignore"):  # inf - inf where a pair has a pole at 0
            fd_gain = (8 * (gains[1] - gains[-1]) - (gains[2] - gains[-2])) / (12 * h)  # type: ignore[operator]
        size = float(np.max(np.abs(dc.gains[finite]))) / abs(v)
        np.testing.assert_allclose(dc.derivatives[p][finite], fd_gain[finite], rtol=1e-6, atol=gain_noise * size)
        assert np.all(np.isnan(dc.derivatives[p][~finite]))  # a pair with a pole at 0 has no derivative
    return checked


def test_eigenvalue_and_gain_derivatives_of_the_paper_example_against_finite_differences() -> None:
    assert check_against_differences(gearspace.load(PAPER)) > 0


def test_eigenvalue_and_gain_derivatives_of_the_eight_speed_drivetrain_in_first_gear() -> None:
    assert check_against_differences(first_gear()) > 0


def test_gain_derivatives_through_the_group_inverse_on_a_free_rolling_drivetrain() -> None:
    """Without damping to ground the 8-speed drivetrain rolls freely (a rigid mode, A singular): the shaft torsions
    per torque still settle (the group inverse), and their derivatives agree with finite differences too."""
    free = {s: 0.0 for s in ("d_engine", "d_input", "d_output", "d_pinion", "d_diff_case", "d_side", "d_vehicle")}
    free.update({s: 0.0 for s in ("d_sun12", "d_ring1", "d_ring2_sun3", "d_ring3_sun4", "d_carrier1_ring4")})
    free["d_carrier3"] = 0.0
    topology = topology_with_values(first_gear(), free)
    lm = analysis.linear_model(gearspace.build_model(topology, symbolic=False))
    assert [m.kind for m in lm.modes()].count("rigid") == 1
    gains = lm.dc_gains()
    assert gains is not None and np.isfinite(gains[lm.outputs.index("tw_prop")]).all()
    assert check_against_differences(topology, gain_noise=1e-7) > 0
    dc = dc_gain_sensitivities(topology, parameters=["d_vehicle", "k_prop"])
    # a damping to ground at 0 moves the zero eigenvalue: the torsions' gains jump there, no derivative
    assert dc.pair("T_engine", "tw_prop")["d_vehicle"] is None
    assert dc.pair("T_engine", "tw_prop")["k_prop"] is not None


def test_the_matrix_derivatives_are_those_of_the_symbolic_A() -> None:
    """dA/dp = M_q^-1 (dA_q - dM_q A) agrees with differentiating the expanded symbolic A, for every symbol."""
    md = model_derivatives(PAPER)
    model = md.linear.model
    A = model.A.symbolic
    assert A is not None
    point = {sympy.Symbol(k): v for k, v in model.symbols.items()}
    assert set(md.parameters) == set(model.symbols)
    for p in md.parameters:
        expected = np.array(A.diff(sympy.Symbol(p)).subs(point), dtype=float)
        np.testing.assert_allclose(md.dA[p], expected, rtol=1e-12, atol=1e-12 * float(np.max(np.abs(md.linear.A))))
        B, C = model.B.symbolic, model.C.symbolic
        assert B is not None and C is not None
        np.testing.assert_allclose(md.dB[p], np.array(B.diff(sympy.Symbol(p)).subs(point), dtype=float), atol=1e-12)
        np.testing.assert_allclose(md.dC[p], np.array(C.diff(sympy.Symbol(p)).subs(point), dtype=float), atol=1e-15)


@pytest.mark.parametrize("which", ["paper", "eight_speed"])
def test_teeth_derivatives_against_the_symbolic_A(which: str) -> None:
    """A teeth count is a whole number in a document: its derivative is checked on the symbolic A at real values."""
    topology = gearspace.load(PAPER) if which == "paper" else first_gear()
    model = gearspace.build_model(topology)
    teeth = sorted(teeth_symbols(topology))
    if which == "eight_speed":
        teeth = ["z_S1", "z_R4", "z_pinion", "z_crown"]
    sens = eigenvalue_sensitivities(model, parameters=teeth)
    names = [sympy.Symbol(s) for s in model.symbols]
    A = model.A.symbolic
    assert A is not None
    numeric_A = sympy.lambdify(names, A, "numpy")
    base = {s: float(v) for s, v in model.symbols.items() if v is not None}
    scale = max(abs(m.mode.eigenvalue) for m in sens.modes)
    for p in teeth:

        def eigenvalues(z: float, p: str = p) -> Any:
            values = dict(base, **{p: z})
            lam = np.linalg.eigvals(np.array(numeric_A(*[values[s] for s in model.symbols]), dtype=float))
            return np.array([lam[np.argmin(np.abs(lam - m.mode.eigenvalue))] for m in sens.modes])

        fd = richardson(eigenvalues, base[p], 1e-3 * base[p])
        for m, d in zip(sens.modes, fd):
            exact = m.eigenvalue[p]
            assert exact is not None
            assert abs(d - exact) <= 1e-5 * abs(exact) + 1e-10 * scale / base[p], (p, m.index, exact, d)
    if which == "paper":
        # the final drive's ratio z_is / z_ip moves the propeller shaft's mode; the differential's equal halves
        # enter the kinematics only as a ratio, so scaling both by the same factor changes nothing
        top = sens.modes[-1]
        assert top.relative_frequency["z_is"] != 0
        assert top.relative_frequency["z_pS"] + top.relative_frequency["z_pR"] == pytest.approx(0, abs=1e-9)  # type: ignore[operator]


# -- closed forms ----------------------------------------------------------------------------------------------


def mass_spring_damper(J: float, k: float, d: float) -> dict[str, Any]:
    """A shaft J on a spring k with damping d to a grounded shaft: J phi'' + d phi' + k phi = T."""
    return document(
        shaft("m", sym("J", J), 0),
        shaft("g", 1, 0),
        ground("ground", "g"),
        flex("spring", "m", "g", sym("k", k), sym("d", d)),
        torque("T", "m"),
        torsion_sensor("phi", "spring"),
        speed_sensor("n", "m"),
    )


def test_an_underdamped_mass_spring_damper_by_hand() -> None:
    J, k, d = 2.0, 800.0, 4.0
    s = eigenvalue_sensitivities(mass_spring_damper(J, k, d))
    (mode,) = s.modes
    q = 4 * J * k - d * d
    assert mode.mode.eigenvalue == pytest.approx(complex(-d / (2 * J), math.sqrt(q) / (2 * J)))
    expected = {
        "d": complex(-1 / (2 * J), -d / (2 * J * math.sqrt(q))),
        "k": complex(0, 1 / math.sqrt(q)),
        "J": complex(d / (2 * J**2), k / (J * math.sqrt(q)) - math.sqrt(q) / (2 * J**2)),
    }
    for p, value in expected.items():
        assert mode.eigenvalue[p] == pytest.approx(value, rel=1e-12)
    f = math.sqrt(k / J) / (2 * math.pi)
    zeta = d / (2 * math.sqrt(k * J))
    assert mode.frequency_hz == {
        "J": pytest.approx(-f / (2 * J)),
        "k": pytest.approx(f / (2 * k)),
        "d": pytest.approx(0, abs=1e-15),
    }
    assert mode.damping_ratio == {
        "J": pytest.approx(-zeta / (2 * J)),
        "k": pytest.approx(-zeta / (2 * k)),
        "d": pytest.approx(zeta / d),
    }
    # f ~ sqrt(k / J), zeta ~ d / sqrt(k J): the relative sensitivities are the exponents
    assert mode.relative_frequency == {
        "J": pytest.approx(-0.5),
        "k": pytest.approx(0.5),
        "d": pytest.approx(0, abs=1e-12),
    }
    assert mode.relative_damping == {"J": pytest.approx(-0.5), "k": pytest.approx(-0.5), "d": pytest.approx(1.0)}
    assert mode.condition >= 1
    # the DC gains: phi = T / k (d/dk = -1/k^2), the speed settles at 0
    dc = dc_gain_sensitivities(mass_spring_damper(J, k, d))
    assert dc.pair("T", "phi") == {
        "J": pytest.approx(0, abs=1e-18),
        "k": pytest.approx(-1 / k**2),
        "d": pytest.approx(0, abs=1e-18),
    }
    assert dc.relative("T", "phi")["k"] == pytest.approx(-1.0)


def test_an_overdamped_mass_spring_damper_by_hand() -> None:
    J, k, d = 1.0, 100.0, 50.0
    s = eigenvalue_sensitivities(mass_spring_damper(J, k, d))
    root = math.sqrt(d * d - 4 * J * k)
    slow, fast = s.modes  # by |lambda|
    assert slow.mode.kind == fast.mode.kind == "real"
    for m, sign in ((slow, 1), (fast, -1)):
        lam = (-d + sign * root) / (2 * J)
        assert m.mode.eigenvalue.real == pytest.approx(lam)
        assert m.eigenvalue["k"] == pytest.approx(-sign / root)
        assert m.eigenvalue["d"] == pytest.approx((-1 + sign * d / root) / (2 * J))
        assert m.eigenvalue["J"] == pytest.approx(-lam / J - sign * k / (J * root))
        assert m.frequency_hz["k"] == pytest.approx(sign / root / (2 * math.pi))  # f = -lambda / 2 pi
        assert m.damping_ratio["d"] == 0.0  # a real mode's zeta stays 1


def two_free_inertias(
    J1: float = 2.0, J2: float = 3.0, k: float = 500.0, d: float = 0.0, ground_damping: Any = 0
) -> dict[str, Any]:
    return document(
        shaft("a", sym("J_1", J1), ground_damping),
        shaft("b", sym("J_2", J2), 0),
        flex("s", "a", "b", sym("k", k), sym("d", d) if d else 0),
        torque("T", "a"),
        torsion_sensor("tw", "s"),
        speed_sensor("n", "b"),
    )


def test_two_inertias_on_a_spring_by_hand() -> None:
    J1, J2, k = 2.0, 3.0, 500.0
    s = eigenvalue_sensitivities(two_free_inertias(J1, J2, k))
    rigid, spring = s.modes
    assert rigid.mode.kind == "rigid" and spring.mode.kind == "oscillating"
    f = math.sqrt(k * (1 / J1 + 1 / J2)) / (2 * math.pi)
    assert spring.mode.frequency_hz == pytest.approx(f)
    assert spring.frequency_hz["k"] == pytest.approx(f / (2 * k))
    assert spring.frequency_hz["J_1"] == pytest.approx(-f / 2 / J1**2 / (1 / J1 + 1 / J2))
    assert spring.frequency_hz["J_2"] == pytest.approx(-f / 2 / J2**2 / (1 / J1 + 1 / J2))
    assert spring.eigenvalue["k"] == pytest.approx(complex(0, 2 * math.pi * f / (2 * k)))
    # undamped: zeta = 0 stays 0 to first order, and has no relative sensitivity
    assert spring.damping_ratio["k"] == pytest.approx(0, abs=1e-15) and spring.relative_damping["k"] is None
    # the free rotation stays free: d lambda = 0, and |lambda| has no derivative at 0
    assert rigid.repeated is None
    assert all(abs(v) < 1e-12 for v in rigid.eigenvalue.values() if v is not None)
    assert set(rigid.frequency_hz.values()) == {None} and set(rigid.damping_ratio.values()) == {None}


def test_the_group_inverse_dc_gain_of_a_free_pair_and_its_derivatives_by_hand() -> None:
    """Torque on J1 of a free pair: both accelerate at T/(J1+J2), the spring carries J2 T/(J1+J2): phi = J2/((J1+J2) k)."""
    J1, J2, k, d = 2.0, 3.0, 500.0, 0.5
    dc = dc_gain_sensitivities(two_free_inertias(J1, J2, k, d))
    assert dc.gains is not None
    assert dc.gains[dc.linear.outputs.index("tw"), 0] == pytest.approx(J2 / ((J1 + J2) * k))
    assert dc.pair("T", "tw") == {
        "J_1": pytest.approx(-J2 / ((J1 + J2) ** 2 * k)),
        "J_2": pytest.approx(J1 / ((J1 + J2) ** 2 * k)),
        "k": pytest.approx(-J2 / ((J1 + J2) * k**2)),
        "d": pytest.approx(0, abs=1e-15),
    }
    assert set(dc.pair("T", "n").values()) == {None}  # the speed grows without bound: no gain, no derivative


def test_a_parameter_that_moves_the_zero_eigenvalue() -> None:
    """A damping to ground that is 0 at the point: the rigid mode starts to decay at -d/(J1+J2); the gain jumps."""
    J1, J2 = 2.0, 3.0
    doc = two_free_inertias(J1, J2, 500.0, 0.5, ground_damping=sym("d_a", 0))
    s = eigenvalue_sensitivities(doc, parameters=["d_a", "k"])
    rigid = s.modes[0]
    assert rigid.mode.kind == "rigid"
    assert rigid.eigenvalue["d_a"] == pytest.approx(-1 / (J1 + J2))
    dc = dc_gain_sensitivities(doc, parameters=["d_a", "k"])
    assert dc.pair("T", "tw")["d_a"] is None  # the zero eigenvalue moves: the gain is not differentiable here
    assert dc.pair("T", "tw")["k"] == pytest.approx(-J2 / ((J1 + J2) * 500.0**2))


def test_repeated_eigenvalues_have_no_derivative() -> None:
    twins = document(
        shaft("a", sym("J_a", 2), 0),
        shaft("b", sym("J_b", 2), 0),
        shaft("g", 1, 0),
        ground("ground", "g"),
        flex("sa", "a", "g", sym("k_a", 800), sym("d_a", 4)),
        flex("sb", "b", "g", sym("k_b", 800), sym("d_b", 4)),
    )
    s = eigenvalue_sensitivities(twins)
    assert len(s.modes) == 2 and {m.repeated for m in s.modes} == {"repeated"}
    assert all(v is None for m in s.modes for v in m.eigenvalue.values())
    assert np.all(np.isnan(s.table("frequency_hz")))
    # told apart, each pair belongs to its own shaft
    apart = eigenvalue_sensitivities(twins, values={"k_b": 1200})
    assert {m.repeated for m in apart.modes} == {None}
    low, high = apart.modes
    assert low.eigenvalue["k_b"] == 0 and low.eigenvalue["k_a"] != 0
    assert high.eigenvalue["k_a"] == 0 and high.eigenvalue["k_b"] != 0
    free = document(shaft("a", sym("J_a", 2), 0), shaft("b", sym("J_b", 3), 0), torque("Ta", "a"), torque("Tb", "b"))
    assert {m.repeated for m in eigenvalue_sensitivities(free).modes} == {"repeated"}  # two free rotations


def test_values_parameters_and_errors() -> None:
    s = eigenvalue_sensitivities(PAPER, values={"k": 10000}, parameters=["k"])
    assert s.values["k"] == 10000 and s.parameters == ("k",)
    assert s.modes[-1].mode.frequency_hz == pytest.approx(
        analysis.linear_model(
            gearspace.build_model(topology_with_values(gearspace.load(PAPER), {"k": 10000}), symbolic=False)
        )
        .modes()[-1]
        .frequency_hz
    )
    with pytest.raises(StudyError, match=r"parameters\[1\]: unknown symbol 'kk'"):
        eigenvalue_sensitivities(PAPER, parameters=["k", "kk"])
    with pytest.raises(StudyError, match=r"values.nope: unknown symbol"):
        dc_gain_sensitivities(PAPER, values={"nope": 1})
    with pytest.raises(StudyError, match=r"parameters\[1\]: k is named twice"):
        eigenvalue_sensitivities(PAPER, parameters=["k", "k"])
    with pytest.raises(gearspace.TopologyError, match=r"J_1|inertia"):
        eigenvalue_sensitivities(PAPER, values={"J_1": -1})
    doc = mass_spring_damper(2.0, 800.0, 4.0)
    doc["components"][0]["inertia"] = {"symbol": "J"}  # no value
    with pytest.raises(analysis.AnalysisError, match="these symbols have no value: J"):
        eigenvalue_sensitivities(doc)
    md = model_derivatives(PAPER, parameters=["k"])
    assert eigenvalue_sensitivities(md).parameters == ("k",)  # the derivatives, reused
    with pytest.raises(ValueError, match="do not give them again"):
        dc_gain_sensitivities(md, parameters=["k"])
    data = eigenvalue_sensitivities(PAPER, parameters=["k"]).to_dict()
    assert data["modes"][-1]["d_frequency_hz"]["k"] > 0 and data["parameters"] == ["k"]
    assert dc_gain_sensitivities(PAPER, parameters=["d_4"]).to_dict()["pairs"][0]["input"] == "T_engine"


# -- Sobol indices ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("a", "b"), [(3.0, 1.0), (1.0, 2.0)])
def test_sobol_indices_of_an_additive_function(a: float, b: float) -> None:
    """f = a x1 + b x2 on uniform inputs: S_i = ST_i = a^2 / (a^2 + b^2) (x1 on [0, 1], x2 on [10, 11])."""
    s = sobol_analysis(lambda x: a * x[:, 0] + b * x[:, 1], {"x1": (0, 1), "x2": (10, 11)}, 1024, seed=7)
    exact = np.array([a * a, b * b]) / (a * a + b * b)
    np.testing.assert_allclose(s.S1, exact, atol=0.02)
    np.testing.assert_allclose(s.ST, exact, atol=0.02)
    assert np.all(s.S1_conf > 0) and np.all(np.abs(s.S1 - exact) <= 2 * s.S1_conf)
    assert s.evaluations == 1024 * 4 and s.variance == pytest.approx((a * a + b * b) / 12, rel=0.02)
    again = sobol_analysis(lambda x: a * x[:, 0] + b * x[:, 1], {"x1": (0, 1), "x2": (10, 11)}, 1024, seed=7)
    np.testing.assert_array_equal(again.S1, s.S1)  # the seed fixes the sample and the bootstrap


def test_sobol_indices_on_a_log_scale_and_with_an_interaction() -> None:
    """log x uniform on a log scale: f = ln x1 + 2 ln x2 is additive there. f = x1 x2 (centred) is pure interaction."""
    s = sobol_analysis(
        lambda x: np.log(x[:, 0]) + 2 * np.log(x[:, 1]),
        {"x1": (1, math.e, "log"), "x2": (1, math.e, "log")},
        1024,
        seed=1,
    )
    np.testing.assert_allclose(s.S1, [0.2, 0.8], atol=0.02)
    product = sobol_analysis(
        lambda x: x[:, 0] * x[:, 1], {"x1": (-1, 1), "x2": (-1, 1)}, 1024, seed=1, second_order=True
    )
    np.testing.assert_allclose(product.S1, [0, 0], atol=0.03)
    np.testing.assert_allclose(product.ST, [1, 1], atol=0.05)
    assert product.S2 is not None and product.S2[0, 1] == pytest.approx(1, abs=0.1)


def test_sobol_indices_of_the_shuffle_in_first_gear() -> None:
    """The shuffle (the lowest oscillating mode) of the 8-speed drivetrain in 1st gear, over +-20 % boxes.

    The softest spring seen from the wheels is the pair of half shafts (2 x 9,000 N m/rad against the propeller
    shaft's 15,000 (41/13)^2 and the damper's 1,200 i^2): it sets the frequency. In 1st gear the engine's inertia
    seen from the wheels (0.25 i^2, i about 14.8: about 55 kg m^2) is the smaller of the two swinging against each
    other, so it weighs more than the vehicle's 200 kg m^2; the half shafts' damping barely moves the natural
    frequency. Nearly additive over these boxes: the first-order indices sum to about 1. In batch: 7,168 points.
    """
    box = {
        "k_half": (9000 / 1.2, 9000 * 1.2, "log"),
        "k_prop": (15000 / 1.2, 15000 * 1.2, "log"),
        "J_engine": (0.25 / 1.2, 0.25 * 1.2, "log"),
        "J_vehicle": (200 / 1.2, 200 * 1.2, "log"),
        "d_half": (15 / 1.2, 15 * 1.2, "log"),
    }
    s = sobol_indices(first_gear(), box, "frequency_hz:0", 1024, seed=11, executor="serial")
    total = dict(zip(s.symbols, s.ST))
    assert s.ranking()[0] == "k_half"
    assert total["J_engine"] > 1.5 * total["J_vehicle"]
    # springs in series: each one's share of the compliance, squared (1/18,000 against 1/149,000 at the wheels)
    assert total["k_half"] > 20 * total["k_prop"]
    assert total["d_half"] < 0.01
    assert float(np.sum(s.S1)) == pytest.approx(1.0, abs=0.05)
    assert np.all(s.S1 - s.S1_conf <= s.ST)
    assert 2.3 < s.mean < 2.9  # about the 2.58 Hz of the drawing's values


@pytest.mark.parametrize("output", ["frequency_hz:0", "damping_ratio:0", "dc_gain:T_engine:n_wheel_L"])
def test_sobol_indices_in_batch_agree_with_the_loop_over_models(output: str) -> None:
    box = {"k": (2500, 10000, "log"), "J_1": (0.15, 0.25), "d_4": (0.4, 0.6)}
    batch = sobol_indices(PAPER, box, output, 32, seed=5)
    loop = sobol_indices(PAPER, box, output, 32, seed=5, exact=True)
    for name in ("S1", "ST", "S1_conf", "ST_conf"):
        np.testing.assert_allclose(getattr(batch, name), getattr(loop, name), rtol=1e-8, atol=1e-10)
    assert batch.mean == pytest.approx(loop.mean, rel=1e-12)


def test_sobol_outputs_and_errors() -> None:
    assert SobolOutput.from_spec("dc_gain:T_engine:n_wheel_L") == SobolOutput("dc_gain", 0, "T_engine", "n_wheel_L")
    assert SobolOutput.from_spec({"quantity": "damping_ratio", "mode": 1}).name == "damping_ratio:1"
    with pytest.raises(StudyError, match="output: the quantity is one of"):
        SobolOutput.from_spec("frequency")
    with pytest.raises(StudyError, match=r"box.kk.symbol: unknown symbol 'kk'"):
        sobol_indices(PAPER, {"kk": (1, 2)}, "frequency_hz:0", 8)
    with pytest.raises(StudyError, match=r"box.k.stop: k: the range is reversed"):
        sobol_indices(PAPER, {"k": (2, 1)}, "frequency_hz:0", 8)
    with pytest.raises(StudyError, match=r"box.k.start: k: a log scale needs start > 0"):
        sobol_indices(PAPER, {"k": (0, 1, "log")}, "frequency_hz:0", 8)
    with pytest.raises(StudyError, match="output: frequency_hz:5 has no finite value at"):
        sobol_indices(PAPER, {"k": (4000, 6000)}, "frequency_hz:5", 8, seed=1)
    with pytest.raises(StudyError, match="output: the model has no output 'nope'"):
        sobol_indices(PAPER, {"k": (4000, 6000)}, "dc_gain:T_engine:nope", 8, seed=1)
    with pytest.raises(StudyError, match="output: the model has no pair T_engine -> nope"):
        sobol_indices(PAPER, {"k": (4000, 6000)}, "dc_gain:T_engine:nope", 8, seed=1, exact=True)
    with pytest.raises(StudyError, match=r"box: there is no model at k = -\d"):  # a negative stiffness, named
        sobol_indices(PAPER, {"k": (-100, 100)}, "frequency_hz:0", 8, seed=1)
    # a DC gain of the paper's example: the wheel speed per engine torque is set by the dampings, not by k
    s = sobol_indices(PAPER, {"k": (2500, 10000, "log"), "d_4": (0.4, 0.6)}, "dc_gain:T_engine:n_wheel_L", 64, seed=2)
    assert s.ST[1] > 0.9 and s.ST[0] < 1e-6
    data = s.to_dict()
    assert data["output"] == "dc_gain:T_engine:n_wheel_L" and data["parameters"][0]["scale"] == "log"


def test_the_examples_in_the_docstrings() -> None:
    for module in (derivatives_module, sensitivity_module, sobol_module):
        for test in doctest.DocTestFinder(exclude_empty=True).find(module):
            runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
            runner.run(test)
            assert runner.failures == 0, test.name
