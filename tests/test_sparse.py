"""Sparse answers (issue 9): LabeledMatrix.sparse / entries / to_dict(format=...) against the dense forms."""

from __future__ import annotations

import json
import time
from typing import Any

import numpy as np
import pytest
import scipy.sparse
import sympy
from hypothesis import HealthCheck, given, settings

import gearspace
from gearspace.core.matrix import SPARSE_ABOVE
from gearspace.core.printing import SymbolicForm
from tests.cases import chain
from tests.helpers import EXAMPLES, load_json, present
from tests.strategies import topologies

EXAMPLE_NAMES = sorted(p.stem for p in EXAMPLES.glob("*.json"))


def dense_of(sparse: dict[str, Any], zero: Any) -> list[list[Any]]:
    rows, cols = sparse["shape"]
    grid = [[zero] * cols for _ in range(rows)]
    for i, j, value in sparse["entries"]:
        grid[i][j] = value
    return grid


def check_model(model: gearspace.Model, form: SymbolicForm = "compact") -> None:
    """Every matrix: sparse == dense (numbers, exact values, text), zeros absent, row-major order, labels."""
    dense = model.to_dict(form, "dense")
    sparse = model.to_dict(form, "sparse")
    assert {k: v for k, v in dense.items() if k != "matrices"} == {k: v for k, v in sparse.items() if k != "matrices"}
    for name, matrix in model.matrices.items():
        d, s = dense["matrices"][name], sparse["matrices"][name]
        assert (d["format"], s["format"]) == ("dense", "sparse")
        assert (
            (s["rows"], s["cols"], s["latex"])
            == (d["rows"], d["cols"], d["latex"])
            == (
                list(matrix.rows),
                list(matrix.cols),
                d["latex"],
            )
        )
        if d["numeric"] is None:
            assert s["numeric"] is None and matrix.sparse is None and matrix.entries() is None
        else:
            assert s["numeric"]["shape"] == list(matrix.shape)
            positions = [(i, j) for i, j, _ in s["numeric"]["entries"]]
            assert positions == sorted(set(positions)), name  # row by row, each position once
            exact = present(matrix.exact)
            assert all(exact[i, j] != 0 for i, j in positions), name  # zero entries absent
            assert len(positions) == sum(1 for v in exact if v != 0), name  # every nonzero present
            assert dense_of(s["numeric"], 0.0) == d["numeric"], name
            # the exact rationals, and scipy's array, at the same positions
            assert [(i, j, v) for i, j, v in present(matrix.entries())] == [(i, j, exact[i, j]) for i, j in positions]
            array = matrix.sparse
            assert isinstance(array, scipy.sparse.csr_array) and array.shape == matrix.shape
            assert array.nnz == len(positions) and array.dtype == np.float64
            assert np.array_equal(array.toarray(), present(matrix.numeric)), name
        if d["symbolic"] is None:
            assert s["symbolic"] is None and matrix.entries("symbolic") is None
        else:
            assert s["symbolic"]["shape"] == list(matrix.shape)
            texts = s["symbolic"]["entries"]
            assert all(text != "0" for _, _, text in texts), name
            assert [(i, j) for i, j, _ in texts] == sorted({(i, j) for i, j, _ in texts}), name
            # the same texts at the same positions as the dense form, and "0" everywhere else
            assert dense_of(s["symbolic"], "0") == d["symbolic"], name
            assert [list(e) for e in present(matrix.entries("symbolic", form))] == texts


@pytest.mark.parametrize("name", EXAMPLE_NAMES)
def test_sparse_equals_dense_for_every_shipped_example(name: str) -> None:
    model = gearspace.build_model(load_json(EXAMPLES / f"{name}.json"))
    check_model(model, "compact")
    check_model(model, "expanded")


@pytest.mark.slow  # property-based
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(topologies())
def test_sparse_equals_dense_for_random_numeric_documents(doc: dict[str, Any]) -> None:
    check_model(gearspace.build_model(doc))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(topologies(symbolic=True, max_shafts=4))
def test_sparse_equals_dense_for_random_symbolic_documents(doc: dict[str, Any]) -> None:
    check_model(gearspace.build_model(doc))


def test_numeric_only_and_symbolic_only_models() -> None:
    doc = load_json(EXAMPLES / "paper_fig3.json")
    check_model(gearspace.build_model(doc, symbolic=False))
    check_model(gearspace.build_model(doc, numeric=False))


def test_sparse_entries_by_hand() -> None:
    model = gearspace.build_model(load_json(EXAMPLES / "paper_fig3.json"))
    J_x = model.J_x.to_dict(format="sparse")
    assert J_x["rows"] == ["w1", "w4", "w5", "w2", "w3", "fs"] and J_x["cols"] == ["w1", "w4", "w5", "fs"]
    # the differential carrier w3 (row 4) turns at the mean of the wheel speeds w4, w5 (columns 1, 2)
    row4 = [e for e in J_x["symbolic"]["entries"] if e[0] == 4]
    assert row4 == [[4, 1, "z_pR/(z_pR + z_pS)"], [4, 2, "z_pS/(z_pR + z_pS)"]]
    assert [e for e in present(model.J_x.entries()) if e[0] == 3] == [(3, 0, sympy.Rational(-13, 41))]
    # the array is a new one on every access: changing it does not change the model
    array = model.J_x.sparse
    assert array is not None
    array[0, 0] = 5.0
    assert present(model.J_x.sparse)[0, 0] == 1.0 and present(model.J_x.numeric)[0, 0] == 1.0


def test_auto_is_sparse_above_the_threshold() -> None:
    small = gearspace.build_model(chain(60, symbolic=False), symbolic=False)  # A: 61 x 61
    big = gearspace.build_model(chain(140, symbolic=False), symbolic=False)  # A: 141 x 141 > 10,000 entries
    for model in (small, big):
        data = model.to_dict(format="auto")
        for name, matrix in model.matrices.items():
            rows, cols = matrix.shape
            expected = "sparse" if rows * cols > SPARSE_ABOVE else "dense"
            assert matrix.format_for("auto") == data["matrices"][name]["format"] == expected, name
    assert big.A.shape[0] * big.A.shape[1] > SPARSE_ABOVE >= small.A.shape[0] * small.A.shape[1]
    assert big.to_dict(format="auto")["matrices"]["A"]["format"] == "sparse"
    assert small.to_dict()["matrices"]["A"]["format"] == "dense"  # Model.to_dict's default: dense


def test_an_invalid_format_is_a_value_error() -> None:
    model = gearspace.build_model(load_json(EXAMPLES / "paper_fig3.json"))
    with pytest.raises(ValueError, match="format must be one of dense, sparse, auto"):
        model.to_dict(format="coo")  # type: ignore[arg-type]  # the wrong value on purpose
    with pytest.raises(ValueError, match="format must be one of"):
        model.A.to_dict(format="csr")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="kind must be one of"):
        model.A.entries("float")  # type: ignore[arg-type]


def test_a_1000_shaft_chain_answers_small_and_linear_in_the_nonzeros() -> None:
    model = gearspace.build_model(chain(1000, symbolic=False), symbolic=False)
    nonzeros = sum(len(m.entries("numeric") or []) for m in model.matrices.values())
    entries = sum(m.shape[0] * m.shape[1] for m in model.matrices.values())
    assert nonzeros < entries / 100  # a chain is very sparse
    start = time.perf_counter()
    text = json.dumps(model.to_dict(format="sparse"))
    took = time.perf_counter() - start
    # each nonzero is "[i, j, value]," at most ~40 bytes; the labels are the rest
    labels = sum(len(json.dumps([list(m.rows), list(m.cols)])) for m in model.matrices.values())
    assert len(text) < 45 * nonzeros + labels + 10_000, (len(text), nonzeros)
    assert took < 5.0, took  # about 0.1 s; dense would write 15 million numbers
    assert model.A.sparse is not None and model.A.sparse.nnz == len(model.A.entries() or [])
