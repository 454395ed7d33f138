"""Property-based tests on random drivetrains: the method's invariants and physics."""

from __future__ import annotations

import copy
import json
import random
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gearspace
from gearspace.core.parse import parse_topology
from tests.helpers import ROOT, present
from tests.strategies import broken_documents, topologies

pytestmark = pytest.mark.slow  # property-based runs on random drivetrains

SCHEMA = json.loads(Path(ROOT / "shared-schema" / "topology.schema.json").read_text())
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
fast = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
symbolic_settings = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def labeled(matrix: gearspace.LabeledMatrix) -> dict[tuple[str, str], sp.Expr]:
    assert matrix.exact is not None
    return {
        (matrix.rows[i], matrix.cols[j]): matrix.exact[i, j]
        for i in range(matrix.shape[0])
        for j in range(matrix.shape[1])
        if matrix.exact[i, j] != 0
    }


@fast
@given(topologies())
def test_null_space_invariants(doc: dict[str, Any]) -> None:
    model = gearspace.build_model(doc)
    J_f, J_x = present(model.J_f.exact), present(model.J_x.exact)
    n_x = len(model.states)
    # J_f J_x = 0, and n_q = n_x - rank(J_f) (eq. 7)
    assert (J_f * J_x).is_zero_matrix
    assert model.dof == n_x - J_f.rank()
    # J_x^T is in reduced row echelon form, its pivots are the coordinates
    reduced, pivots = J_x.T.rref()
    assert reduced == J_x.T
    assert [model.states[p].id for p in pivots] == list(model.coordinates)
    # Every generalized coordinate is a state that keeps its own meaning (identity rows)
    for k, q in enumerate(model.coordinates):
        row = [s.id for s in model.states].index(q)
        assert list(J_x.row(row)) == [1 if j == k else 0 for j in range(model.dof)]


@fast
@given(topologies())
def test_state_space_equations(doc: dict[str, Any]) -> None:
    model = gearspace.build_model(doc)
    names = ("M_q", "A_q", "B_q", "J_x", "M_bar", "A_bar", "B_bar", "A", "B", "C", "C_bar", "D")
    exact = {name: present(model[name].exact) for name in names}
    M_q, A_q, B_q, J_x = exact["M_q"], exact["A_q"], exact["B_q"], exact["J_x"]
    assert M_q == J_x.T * exact["M_bar"] * J_x
    assert A_q == J_x.T * exact["A_bar"] * J_x
    assert B_q == J_x.T * exact["B_bar"]
    assert M_q * exact["A"] == A_q
    assert M_q * exact["B"] == B_q
    assert exact["C"] == exact["C_bar"] * J_x
    assert exact["D"].is_zero_matrix
    # The mass matrix is symmetric positive definite
    assert M_q == M_q.T
    if model.dof:
        assert np.all(np.linalg.eigvalsh(present(model.M_q.numeric)) > 0)


def energy_weight(model: gearspace.Model) -> np.ndarray:
    """W with E = q^T W q / 2: M_q for speeds, stiffness k for each torsion coordinate."""
    W = present(model.M_q.numeric).copy()
    stiffness = {
        c.id: float(present(c.stiffness.value))
        for c in model.topology.components
        if isinstance(c, gearspace.FlexibleShaft)
    }
    for k, q in enumerate(model.coordinates):
        if q in stiffness:
            W[k, k] = stiffness[q]
    return W


@fast
@given(topologies())
def test_energy_is_dissipated_never_created(doc: dict[str, Any]) -> None:
    model = gearspace.build_model(doc)
    if not model.dof:
        return
    W = energy_weight(model)
    rate = W @ present(model.A.numeric)
    symmetric = rate + rate.T  # dE/dt = q^T (W A + A^T W) q / 2 with u = 0
    assert np.max(np.linalg.eigvalsh(symmetric)) <= 1e-9 * max(1.0, np.abs(symmetric).max())
    # Power of the inputs: q^T W B u is the speed of the shaft a torque acts on, times the torque.
    power = (W @ present(model.B.numeric)).T  # rows: inputs, cols: coordinates
    speed_of = dict(zip([s.id for s in model.states], present(model.J_x.numeric)))
    for u, inp in enumerate(model.inputs):
        component = model.topology.by_id(inp.id)
        # a torque input acts on its shaft; a slipping clutch +1 on a, -1 on b
        if inp.kind == "torque":
            assert isinstance(component, gearspace.TorqueInput)
            expected = speed_of[component.shaft]
        else:
            assert isinstance(component, gearspace.Clutch)
            expected = speed_of[component.a] - speed_of[component.b]
        np.testing.assert_allclose(power[u], expected, atol=1e-9)


@fast
@given(topologies(damping=False))
def test_energy_is_conserved_without_damping(doc: dict[str, Any]) -> None:
    model = gearspace.build_model(doc)
    if not model.dof:
        return
    rate = energy_weight(model) @ present(model.A.numeric)
    np.testing.assert_allclose(rate + rate.T, 0, atol=1e-9)


@symbolic_settings
@given(topologies(symbolic=True, max_shafts=4))
def test_numeric_equals_symbolic_at_values(doc: dict[str, Any]) -> None:
    model = gearspace.build_model(doc)
    values = {sp.Symbol(name): value for name, value in model.symbols.items()}
    for name, matrix in model.matrices.items():
        if 0 in matrix.shape:
            continue
        at_values = present(matrix.symbolic).subs(values)
        assert at_values == matrix.exact, name


def transfer(model: gearspace.Model, s: complex) -> dict[tuple[str, str], complex]:
    """G(s) = C (sI - A)^-1 B + D keyed by (output, input): independent of the coordinates."""
    if not model.dof:
        G = present(model.D.numeric).astype(complex)
    else:
        A, B, C = present(model.A.numeric), present(model.B.numeric), present(model.C.numeric)
        G = C @ np.linalg.solve(s * np.eye(model.dof) - A, B)
    return {(y.id, u.id): G[i, j] for i, y in enumerate(model.outputs) for j, u in enumerate(model.inputs)}


@fast
@given(topologies(), st.randoms(use_true_random=False))
def test_document_order_does_not_change_the_model(doc: dict[str, Any], rnd: random.Random) -> None:
    model = gearspace.build_model(doc)
    shuffled = copy.deepcopy(doc)
    rnd.shuffle(shuffled["components"])
    other = gearspace.build_model(shuffled)
    # Same physics in any coordinates: identical transfer functions.
    for s in (0.7j, 2.0 + 3.0j):
        G1, G2 = transfer(model, s), transfer(other, s)
        assert G1.keys() == G2.keys()
        for key in G1:
            assert abs(G1[key] - G2[key]) <= 1e-8 * (1 + abs(G1[key]))
    # With every state in the priority list, the very same matrices (rows and columns by label).
    full = copy.deepcopy(doc)
    full["state_priority"] = [s.id for s in model.states]
    fixed = gearspace.build_model(full)
    reordered = copy.deepcopy(full)
    rnd.shuffle(reordered["components"])
    again = gearspace.build_model(reordered)
    assert fixed.coordinates == again.coordinates
    for name in gearspace.MATRIX_NAMES:
        if name == "J_f":  # rows may come in another order; the null space may not
            continue
        assert labeled(fixed[name]) == labeled(again[name]), name


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(broken_documents())
def test_any_document_gives_a_model_or_diagnostics(doc: Any) -> None:
    try:
        model = gearspace.build_model(doc)
    except gearspace.TopologyError as exc:
        assert exc.errors, "a TopologyError always carries at least one error"
        for d in exc.diagnostics:
            assert d.code.value and d.message
    else:
        assert isinstance(model, gearspace.Model)
    for d in gearspace.validate(doc):
        assert isinstance(d, gearspace.Diagnostic)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(broken_documents() | topologies())
def test_engine_agrees_with_the_schema(doc: Any) -> None:
    topology, diagnostics = parse_topology(doc)
    schema_valid = VALIDATOR.is_valid(doc)
    if topology is not None:
        # What the engine accepts, the schema accepts.
        assert schema_valid, list(VALIDATOR.iter_errors(doc))[:3]
    if not schema_valid:
        # What the schema rejects, the engine rejects.
        assert topology is None
        assert any(d.is_error for d in diagnostics)
