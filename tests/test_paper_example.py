"""The paper's section 5 example (Fig. 3), symbolically and exactly, with the errata in docs/engine.md."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import gearspace
from tests.helpers import EXAMPLES, assert_same, present

J1, J2, J3, J4, J5 = sp.symbols("J_1 J_2 J_3 J_4 J_5")
d1, d2, d3, d4, d5 = sp.symbols("d_1 d_2 d_3 d_4 d_5")
k, d = sp.symbols("k d")
z_is, z_ip, z_pS, z_pR = sp.symbols("z_is z_ip z_pS z_pR")


@pytest.fixture(scope="module")
def model() -> gearspace.Model:
    return gearspace.build_model(EXAMPLES / "paper_fig3.json")


def differential(m: sp.MatrixBase) -> sp.Matrix:
    """The example's planetary set is a differential: z_pS = z_pR."""
    return m.subs(z_pR, z_pS).applyfunc(sp.cancel)


def test_state_order_follows_priority(model: gearspace.Model) -> None:
    # eq. 37: x = [w1 w4 w5 w2 w3 dphi]
    assert [s.id for s in model.states] == ["w1", "w4", "w5", "w2", "w3", "fs"]
    assert [s.kind for s in model.states] == ["speed"] * 5 + ["torsion"]


def test_step_one_matrices(model: gearspace.Model) -> None:
    # eq. 38 and eq. 13 (eq. 39 misprints +d_i): diagonal in state order w1 w4 w5 w2 w3 fs
    assert_same(model.M_bar.symbolic, sp.diag(J1, J4, J5, J2, J3, 1))
    # eq. 40: the flexible shaft between w2 (a) and w3 (b), permuted by P
    expected_A = sp.zeros(6, 6)
    expected_A[:5, :5] = -sp.diag(d1, d4, d5, d2, d3)
    w2, w3, phi = 3, 4, 5
    expected_A[w2, w2] += -d
    expected_A[w2, w3] += d
    expected_A[w3, w2] += d
    expected_A[w3, w3] += -d
    expected_A[w2, phi] = -k
    expected_A[w3, phi] = k
    expected_A[phi, w2] = 1
    expected_A[phi, w3] = -1
    assert_same(model.A_bar.symbolic, expected_A)
    # eq. 41
    unit = sp.Matrix([[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0]])
    assert_same(model.B_bar.symbolic, unit.T)
    assert_same(model.C_bar.symbolic, unit)


def test_constraint_jacobian_eq42_and_eq43(model: gearspace.Model) -> None:
    eq42 = sp.Matrix(
        [
            [1, 0, 0, z_is / z_ip, 0, 0],
            [0, 1, z_pS / z_pR, 0, -(1 + z_pS / z_pR), 0],
        ]
    )
    assert_same(model.J_f.symbolic, eq42)
    eq43 = sp.Matrix([[1, 0, 0, z_is / z_ip, 0, 0], [0, 1, 1, 0, -2, 0]])
    assert_same(differential(model.J_f.symbolic), eq43)
    assert model.constraints == ("gear", "diff")


def test_null_space_eq44(model: gearspace.Model) -> None:
    eq44 = sp.Matrix(
        [
            [1, 0, 0, 0],
            [0, 1, 0, 0],
            [0, 0, 1, 0],
            [-z_ip / z_is, 0, 0, 0],
            [0, sp.Rational(1, 2), sp.Rational(1, 2), 0],
            [0, 0, 0, 1],
        ]
    )
    assert_same(differential(model.J_x.symbolic), eq44)
    assert model.coordinates == ("w1", "w4", "w5", "fs")  # q = [w1 w4 w5 dphi]
    assert model.dof == 4


def test_mass_matrix_eq45(model: gearspace.Model) -> None:
    eq45 = sp.Matrix(
        [
            [J1 + J2 * z_ip**2 / z_is**2, 0, 0, 0],
            [0, J3 / 4 + J4, J3 / 4, 0],
            [0, J3 / 4, J3 / 4 + J5, 0],
            [0, 0, 0, 1],
        ]
    )
    assert_same(differential(model.M_q.symbolic), eq45)


def test_dynamics_eq46_with_erratum(model: gearspace.Model) -> None:
    r = z_ip / z_is
    eq46 = sp.Matrix(
        [
            # entry (1,1) as corrected in docs/engine.md (errata): the printed text lost a fraction bar
            [(-d1 * z_is**2 - (d2 + d) * z_ip**2) / z_is**2, -d / 2 * r, -d / 2 * r, k * r],
            [-d / 2 * r, (-d - d3 - 4 * d4) / 4, -d / 4 - d3 / 4, k / 2],
            [-d / 2 * r, -d / 4 - d3 / 4, (-d - d3 - 4 * d5) / 4, k / 2],
            [-r, -sp.Rational(1, 2), -sp.Rational(1, 2), 0],
        ]
    )
    assert_same(differential(model.A_q.symbolic), eq46)


def test_input_matrix_eq47_with_erratum(model: gearspace.Model) -> None:
    # The paper prints [0 1 0] as the third row; J_x^T B_bar gives [0 0 1].
    eq47 = sp.Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]])
    assert_same(model.B_q.symbolic, eq47)


def test_state_space_eq48_eq49(model: gearspace.Model) -> None:
    M_q, A_q, B_q = present(model.M_q.symbolic), model.A_q.symbolic, model.B_q.symbolic
    assert_same(M_q * model.A.symbolic, A_q)
    assert_same(M_q * model.B.symbolic, B_q)
    assert_same(model.C.symbolic, present(model.C_bar.symbolic) * model.J_x.symbolic)
    assert model.D.shape == (3, 3)
    assert present(model.D.symbolic).is_zero_matrix


def test_numeric_equals_symbolic_at_values(model: gearspace.Model) -> None:
    values = {sp.Symbol(name): value for name, value in model.symbols.items()}
    assert all(v is not None for v in values.values())
    for name, matrix in model.matrices.items():
        at_values = np.array(present(matrix.symbolic).subs(values).evalf(), dtype=np.float64).reshape(matrix.shape)
        np.testing.assert_allclose(present(matrix.numeric), at_values, rtol=1e-12, atol=1e-12, err_msg=name)


def test_numeric_values_by_hand(model: gearspace.Model) -> None:
    # q1 = engine speed: M_q[0,0] = J_1 + J_2 (z_ip/z_is)^2 with J_1 = 0.2, J_2 = 0.02, 13/41 teeth
    J_1, J_2 = (float(present(model.symbols[n])) for n in ("J_1", "J_2"))
    assert present(model.M_q.numeric)[0, 0] == pytest.approx(J_1 + J_2 * (13 / 41) ** 2, rel=1e-15)
    # The torsion rate is w2 - w3 = -(13/41) w1 - (w4 + w5)/2
    np.testing.assert_allclose(present(model.A.numeric)[3], [-13 / 41, -0.5, -0.5, 0.0], rtol=1e-15)
