"""LabeledMatrix: its text, LaTeX and numbers agree with sympy's own and with each other."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import gearspace
from tests.helpers import EXAMPLES, assert_same, document, gear, parse_symbolic, present, shaft, sym


@pytest.mark.parametrize("name", ["paper_fig3", "simple_planetary", "ravigneaux"])
def test_text_and_numbers_agree_with_sympy(name: str) -> None:
    """The expanded text reads back as the sympy matrix (the compact form: test_symbolic_forms)."""
    model = gearspace.build_model(EXAMPLES / f"{name}.json")
    for matrix in model.matrices.values():
        dense = sp.Matrix(matrix.symbolic)
        texts = matrix.symbolic_strings("expanded")
        assert texts is not None
        assert_same(
            sp.Matrix(
                matrix.shape[0], matrix.shape[1], [parse_symbolic(t, set(model.symbols)) for row in texts for t in row]
            ),
            dense,
        )
        np.testing.assert_allclose(
            present(matrix.numeric), np.array(dense.subs(_values(model)).evalf(), dtype=float).reshape(matrix.shape)
        )


def _values(model: gearspace.Model) -> dict[sp.Symbol, sp.Rational]:
    return {sp.Symbol(k): v for k, v in model.symbols.items() if v is not None}


def test_to_dict_shapes_and_missing_values() -> None:
    doc = document(shaft("a", sym("J_a")), shaft("b"), gear("g", "a", "b", 10, 20))
    data = gearspace.build_model(doc).to_dict()
    A = data["matrices"]["A"]
    assert A["rows"] == A["cols"] == ["a"]
    assert A["symbolic"] == [["0"]] and A["numeric"] is None
    assert data["matrices"]["J_x"]["symbolic"] == [["1"], ["-1/2"]]  # w_a + 2 w_b = 0


def test_empty_matrices() -> None:
    model = gearspace.build_model(document(shaft("a"), {"id": "g", "type": "ground", "ports": {"shaft": "a"}}))
    assert model.A.shape == (0, 0) and model.A.latex == r"\left[\begin{matrix}\end{matrix}\right]"
    assert model.B.to_dict()["numeric"] == []
