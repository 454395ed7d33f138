"""Exact parameter derivatives of the numeric model ``q' = A q + B u, y = C q + D u`` at a point.

The engine gives every matrix symbolically, as rational functions of the parameter symbols held in FLINT. Of
those, M_q, A_q and B_q are small (``J_x^T M_bar J_x`` etc.: polynomial in the inertias, dampings and stiffnesses,
rational in the teeth counts), while A = M_q^-1 A_q can be large (a 4-DOF cluster's determinant in every entry).
So the derivatives are taken of the small ones, exactly (FLINT's polynomial derivative, the quotient rule,
evaluated at the point in exact rationals, rounded once), and carried to A and B by

    dA/dp = M_q^-1 (dA_q/dp - dM_q/dp A),    dB/dp = M_q^-1 (dB_q/dp - dM_q/dp B)

(from M_q A = A_q), with M_q, A and B the numeric model's; C and D are differentiated directly. That holds for
every symbol, teeth counts included (through J_x). docs/studies.md, "Sensitivities", has the decisions.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint
import numpy as np
import sympy
from numpy.typing import NDArray

from ..analysis import AnalysisError, LinearModel, linear_model
from ..core import Model, Parameter, Topology, build_model, load
from ..core.domains import RationalFunction
from ..core.parse import exact
from .parameters import StudyError

Array = NDArray[np.float64]
Values = Mapping[str, float | int | Fraction | sympy.Rational]

__all__ = ["ModelDerivatives", "model_at", "model_derivatives", "topology_with_values"]


@dataclass(frozen=True)
class ModelDerivatives:
    """The numeric model at a point and the exact derivatives of its matrices by each parameter.

    Made by :func:`model_derivatives`.

    Attributes
    ----------
    linear : LinearModel
        The numeric model at the point (its A, B, C, D, modes and DC gains).
    parameters : tuple of str
        The symbols differentiated by, in order.
    values : dict of str to float
        Every symbol's value at the point.
    dA, dB, dC, dD : dict of str to ndarray
        Per parameter, the derivative of A, B, C and D (same shapes as the matrices).
    """

    linear: LinearModel
    parameters: tuple[str, ...]
    values: dict[str, float]
    dA: dict[str, Array]
    dB: dict[str, Array]
    dC: dict[str, Array]
    dD: dict[str, Array]


def topology_with_values(topology: Topology, values: Values) -> Topology:
    """The topology with some symbols given other values (every use of each symbol).

    Parameters
    ----------
    topology : Topology
        The drivetrain.
    values : mapping of str to number
        New values by symbol; a float is read as the shortest decimal that gives it back, as a document's numbers
        are (``0.1`` is one tenth).

    Returns
    -------
    Topology
        A new topology, not marked checked: :func:`gearspace.load` (and so :func:`gearspace.build_model`) checks it
        again, so a value the component cannot take (a negative inertia) is its diagnostic.

    Raises
    ------
    StudyError
        ``values.<symbol>`` for a symbol the document does not have, or a value that is not a finite number.
    """
    known = {p.symbol for c in topology for p in c.parameters().values() if p.symbol is not None}
    exact_values: dict[str, sympy.Rational] = {}
    for name, value in values.items():
        if name not in known:
            raise StudyError(f"values.{name}", f"unknown symbol {name!r}: the document's symbols are {_names(known)}")
        if isinstance(value, sympy.Rational):
            exact_values[name] = value
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float, Fraction, np.integer, np.floating)):
            raise StudyError(f"values.{name}", f"a value is a number, not {value!r}")
        if isinstance(value, (float, np.floating)) and not np.isfinite(value):
            raise StudyError(f"values.{name}", f"a value is a finite number, not {value!r}")
        exact_values[name] = exact(value)

    def changed(p: Any) -> Any:
        if isinstance(p, Parameter) and p.symbol in exact_values:
            return Parameter(p.symbol, exact_values[p.symbol])
        if isinstance(p, tuple) and any(isinstance(x, Parameter) for x in p):
            return tuple(changed(x) for x in p)
        return p

    components = []
    for c in topology.components:
        updates = {f.name: changed(getattr(c, f.name)) for f in dataclasses.fields(c)}
        updates = {k: v for k, v in updates.items() if v is not getattr(c, k)}
        components.append(dataclasses.replace(c, **updates) if updates else c)
    return dataclasses.replace(topology, components=tuple(components))


def model_at(source: Model | Topology | Mapping[str, Any] | str, values: Values | None = None) -> Model:
    """The symbolic and numeric model of a document at a point.

    Parameters
    ----------
    source : Model, Topology, dict or path
        A model (from :func:`gearspace.build_model`), or anything :func:`gearspace.load` reads.
    values : mapping of str to number, optional
        Values of some symbols, instead of the document's.

    Returns
    -------
    Model
        With symbolic entries and numbers (the given model itself when it has both and no values are given).

    Raises
    ------
    StudyError
        For an unknown symbol or a value that is not a number (:func:`topology_with_values`).
    TopologyError
        When there is no model at the point (a value the component cannot take, a singular mass matrix).
    AnalysisError
        When a symbol has no value, or the model's structure at the point differs from the symbolic one (a zero
        inertia, damping or stiffness where the symbolic model has a symbol): there are no derivatives there.
    """
    if isinstance(source, Model):
        if not values and source.A.symbolic_entries is not None and source.A.exact_entries is not None:
            return source
        topology = source.topology
    else:
        topology = load(source)
    if values:
        topology = topology_with_values(topology, values)
    model = build_model(topology, symbolic=True, numeric=True)
    if model.A.exact_entries is None:
        missing = model.missing_values
        reason = f"these symbols have no value: {', '.join(missing)}" if missing else "the model has no numbers"
        structure = [d.message for d in model.warnings if d.code.value == "value_dependent_structure"]
        if structure:
            reason = structure[0]
        raise AnalysisError(f"Sensitivities need the numeric model at the point, but {reason}.")
    return model


def model_derivatives(
    source: Model | Topology | Mapping[str, Any] | str,
    values: Values | None = None,
    parameters: Sequence[str] | None = None,
) -> ModelDerivatives:
    """Differentiate A, B, C and D of a drivetrain's model by its parameters, exactly, at a point.

    Parameters
    ----------
    source : Model, Topology, dict or path
        The drivetrain (a model needs its symbolic entries; one without is built again from its topology).
    values : mapping of str to number, optional
        The point: values of some symbols instead of the document's.
    parameters : sequence of str, optional
        The symbols to differentiate by (default: every symbol of the document, teeth counts included).

    Returns
    -------
    ModelDerivatives

    Raises
    ------
    StudyError
        ``parameters[i]`` for a symbol the document does not have or one named twice; ``values.<symbol>`` as
        :func:`topology_with_values` says.
    AnalysisError, TopologyError
        As :func:`model_at` says.

    Examples
    --------
    >>> import gearspace
    >>> md = model_derivatives(gearspace.example("paper_fig3"), parameters=["k"])
    >>> md.linear.coordinates, md.dA["k"][3].round(3).tolist()  # the torsion's row does not depend on k
    (('w1', 'w4', 'w5', 'fs'), [0.0, 0.0, 0.0, 0.0])
    """
    model = model_at(source, values)
    names = _parameters(model, parameters)
    lm = linear_model(model)
    point = {name: value for name, value in model.symbols.items() if value is not None}
    evaluator = _Evaluator(point)
    M_q = np.asarray(model.M_q.numeric, dtype=float).reshape(model.M_q.shape)
    dM_q = evaluator.derivatives(model.M_q.symbolic_entries, model.M_q.shape, names)
    dA_q = evaluator.derivatives(model.A_q.symbolic_entries, model.A_q.shape, names)
    dB_q = evaluator.derivatives(model.B_q.symbolic_entries, model.B_q.shape, names)
    dC = evaluator.derivatives(model.C.symbolic_entries, model.C.shape, names)
    dD = evaluator.derivatives(model.D.symbolic_entries, model.D.shape, names)
    dA: dict[str, Array] = {}
    dB: dict[str, Array] = {}
    for p in names:
        if lm.A.size:
            dA[p] = np.asarray(np.linalg.solve(M_q, dA_q[p] - dM_q[p] @ lm.A), dtype=float)
            dB[p] = np.asarray(np.linalg.solve(M_q, dB_q[p] - dM_q[p] @ lm.B), dtype=float)
        else:
            dA[p], dB[p] = np.zeros(lm.A.shape), np.zeros(lm.B.shape)
    return ModelDerivatives(
        linear=lm,
        parameters=names,
        values={name: float(value) for name, value in point.items()},
        dA=dA,
        dB=dB,
        dC=dC,
        dD=dD,
    )


def _parameters(model: Model, parameters: Sequence[str] | None) -> tuple[str, ...]:
    if parameters is None:
        return tuple(model.symbols)
    if isinstance(parameters, str):
        parameters = [parameters]
    seen: set[str] = set()
    for i, name in enumerate(parameters):
        if name not in model.symbols:
            raise StudyError(
                f"parameters[{i}]", f"unknown symbol {name!r}: the document's symbols are {_names(model.symbols)}"
            )
        if name in seen:
            raise StudyError(f"parameters[{i}]", f"{name} is named twice")
        seen.add(name)
    return tuple(parameters)


def _names(symbols: Iterable[str], most: int = 12) -> str:
    names = sorted(symbols)
    text = ", ".join(names[:most]) or "none"
    return text + (f" and {len(names) - most} more" if len(names) > most else "")


class _Evaluator:
    """Values and parameter derivatives of symbolic entries at one point, exactly (FLINT), rounded once."""

    def __init__(self, point: Mapping[str, sympy.Rational]) -> None:
        self.point = point
        self.fmpq_point = {name: flint.fmpq(int(v.p), int(v.q)) for name, v in point.items()}
        self._contexts: dict[tuple[str, ...], Any] = {}

    def derivatives(
        self, entries: Mapping[tuple[int, int], Any] | None, shape: tuple[int, int], names: Sequence[str]
    ) -> dict[str, Array]:
        """Per parameter, the matrix of the entries' derivatives at the point."""
        out = {p: np.zeros(shape) for p in names}
        if entries is None:
            raise AnalysisError("Sensitivities need the symbolic model, which was not computed.")
        for (i, j), entry in entries.items():
            for p, value in self.entry_derivatives(entry, names).items():
                out[p][i, j] = value
        return out

    def entry_derivatives(self, entry: Any, names: Sequence[str]) -> dict[str, float]:
        """The nonzero derivatives of one entry by the parameters among ``names`` it depends on."""
        if isinstance(entry, RationalFunction):
            return self._rational_function(entry, names)
        expr = sympy.sympify(entry)
        found: dict[str, float] = {}
        for symbol in expr.free_symbols:
            if symbol.name in names:
                derivative = sympy.diff(expr, symbol).subs({sympy.Symbol(k): v for k, v in self.point.items()})
                found[symbol.name] = float(derivative)
        return found

    def _rational_function(self, entry: RationalFunction, names: Sequence[str]) -> dict[str, float]:
        num, den = entry.value.num, entry.value.den
        variables = tuple(num.context().names())
        used = [p for p in names if p in variables]
        if not used:
            return {}
        args = [self.fmpq_point[v] for v in variables]
        n_value, d_value = self._at(num, variables, args), self._at(den, variables, args)
        found: dict[str, float] = {}
        for p in used:
            dn = self._at(num.derivative(p), variables, args)
            dd = self._at(den.derivative(p), variables, args)
            derivative = (dn * d_value - n_value * dd) / (d_value * d_value)
            if derivative != 0:
                found[p] = float(Fraction(int(derivative.p), int(derivative.q)))
        return found

    def _at(self, poly: Any, variables: tuple[str, ...], args: list[Any]) -> Any:
        """An fmpz_mpoly's exact value at the point (as an fmpq)."""
        if poly.is_zero():
            return flint.fmpq(0)
        if poly.is_constant():
            return flint.fmpq(int(poly.leading_coefficient()))
        ctx = self._contexts.get(variables)
        if ctx is None:
            ctx = self._contexts[variables] = flint.fmpq_mpoly_ctx.get(variables, "lex")
        rational = ctx.from_dict({m: flint.fmpq(int(c)) for m, c in poly.to_dict().items()})
        return rational(*args)
