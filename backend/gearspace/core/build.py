"""The library entry points: :func:`load`, :func:`validate` and :func:`build_model`."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping
from os import PathLike
from pathlib import Path
from typing import Any

from .arithmetic import NumericArithmetic, SymbolicArithmetic
from .assembly import StepOne, assemble
from .computed_diagnostics import (
    missing_values,
    singular_mass_matrix,
    structure_diagnostics,
    value_dependent_structure,
    value_warnings,
)
from .diagnostics import Code, Diagnostic, TopologyError, error
from .domains import Factored, RationalFunction
from .gc_pause import cyclic_gc_paused
from .matrix import LabeledMatrix
from .model import Model, Source
from .parse import check_topology, parse_topology, symbol_values
from .printing import Definition
from .reduction import StepTwo, reduce
from .topology import PlanetaryGear, SpurGear, Topology, is_checked


def read_document(source: str | PathLike[str]) -> Any:
    """The JSON document in the file at ``source``.

    Parameters
    ----------
    source : str or os.PathLike
        The file's path.

    Raises
    ------
    TopologyError
        When the file cannot be read (``invalid_document``) or is not JSON (``invalid_json``).
    """
    try:
        text = Path(source).read_text(encoding="utf-8")
    except (OSError, ValueError) as exc:  # ValueError: a path with a null byte
        reason = getattr(exc, "strerror", None) or exc
        raise TopologyError([error(Code.INVALID_DOCUMENT, f"Cannot read {source}: {reason}.")]) from None
    try:
        return json.loads(text)
    except (json.JSONDecodeError, RecursionError) as exc:
        raise TopologyError([error(Code.INVALID_JSON, f"{source} is not valid JSON: {exc}.")]) from None


def validate(source: Source) -> list[Diagnostic]:
    """Every diagnostic for a document (errors and warnings), without raising.

    Includes what only the computation finds (redundant constraints, locked shafts, a
    singular mass matrix). Runs one pass only: the fast exact numeric one when every symbol
    has a value, else the symbolic one; so it cannot notice ``value_dependent_structure``,
    which needs both.

    Parameters
    ----------
    source : dict, str, os.PathLike or Topology
        A topology document (a dict; numbers may be numpy scalars or fractions), the path of a
        JSON file, or a topology (from :func:`load`, or built by hand: checked as :func:`load` says).

    Returns
    -------
    list of Diagnostic
        Empty for a valid document without warnings. A file that cannot be read or is not JSON
        gives an ``invalid_document`` or ``invalid_json`` error.

    Examples
    --------
    >>> import gearspace
    >>> gearspace.validate(gearspace.example("paper_fig3"))
    []
    >>> [d.code.value for d in gearspace.validate({"schema_version": 1, "components": "none"})]
    ['invalid_field']
    """
    try:
        topology = load(source)
    except TopologyError as exc:
        return list(exc.diagnostics)
    try:
        return list(build_model(topology, symbolic=False, numeric=True).diagnostics)
    except TopologyError as exc:
        return list(exc.diagnostics)


def load(source: Source) -> Topology:
    """A checked topology from a document (dict), a path to a JSON file, or a Topology.

    Parameters
    ----------
    source : dict, str, os.PathLike or Topology
        A topology document (a dict: JSON data, whose numbers may also be numpy scalars or
        :class:`fractions.Fraction`), the path of a JSON file, or a topology. A topology from
        :func:`load` is returned as it is; one built by hand (``Topology(...)``, ``RigidShaft(...)``,
        ...) is checked with the rules of a document, and the topology its document form reads as
        is returned (equal to it, its values exact rationals). A document of an older
        ``schema_version`` is migrated first (:func:`migrate`).

    Returns
    -------
    Topology
        Immutable; every reference in it is valid.

    Raises
    ------
    TopologyError
        With every diagnostic, when the document (or the topology built by hand) is invalid or the
        file cannot be read.

    Examples
    --------
    >>> import gearspace
    >>> topology = gearspace.load(gearspace.example("paper_fig3"))
    >>> topology.name, len(topology.components)
    ('Paper Fig. 3: conventional drivetrain with differential', 14)

    A topology built by hand is checked like a document (the paths point into its document form):

    >>> from gearspace import Parameter, RigidShaft, Topology, TorqueInput
    >>> shaft = RigidShaft("w1", inertia=Parameter(None, 1), damping=Parameter(None, 0))
    >>> by_hand = Topology((shaft, TorqueInput("T", shaft="w2")))
    >>> [(d.code.value, d.path) for d in gearspace.validate(by_hand)]
    [('unknown_shaft', '/components/1/ports/shaft'), ('unconnected_component', '/components/0')]
    """
    if isinstance(source, Topology):
        if is_checked(source):  # made by the parser: checked already
            return source
        topology, diagnostics = check_topology(source)  # built by hand: the rules of a document
    else:
        doc = read_document(source) if isinstance(source, (str, PathLike)) else source
        topology, diagnostics = parse_topology(doc)
    if topology is None:
        raise TopologyError(diagnostics)
    return topology


def build_model(source: Source, *, symbolic: bool = True, numeric: bool = True) -> Model:
    """Compute a drivetrain's state-space model ``q' = A q + B u, y = C q + D u``.

    Parameters
    ----------
    source : dict, str, os.PathLike or Topology
        A topology document (a dict: JSON data, whose numbers may also be numpy scalars or
        :class:`fractions.Fraction`), the path of a JSON file, or a topology from :func:`load`.
    symbolic : bool, default True
        Compute the matrices in terms of the parameter symbols (``False`` is much faster for
        large drivetrains).
    numeric : bool, default True
        Compute the matrices at the symbols' values (exactly, then rounded to float64). Without
        a value for every symbol there is no numeric model, whatever this says.

    Returns
    -------
    Model
        The coordinates, inputs, outputs, every matrix and the warnings.

    Raises
    ------
    TopologyError
        With every diagnostic, when no model exists (an invalid document, a singular mass
        matrix, ...); never anything else for any input document.

    Examples
    --------
    >>> import gearspace
    >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
    >>> model.A.rows
    ('w1', 'w4', 'w5', 'fs')
    >>> doc = {
    ...     "schema_version": 1,
    ...     "components": [
    ...         {"id": "a", "type": "rigid_shaft", "inertia": {"symbol": "J", "value": 2}, "damping": 0.5},
    ...         {"id": "T", "type": "torque_input", "ports": {"shaft": "a"}},
    ...     ],
    ... }
    >>> model = gearspace.build_model(doc)
    >>> model.A.symbolic, model.B.numeric
    (Matrix([[-1/(2*J)]]), array([[0.5]]))
    """
    with cyclic_gc_paused():
        return _build_model(source, symbolic, numeric)


def _build_model(source: Source, symbolic: bool, numeric: bool) -> Model:
    topology = load(source)
    values = symbol_values(topology)
    missing = [name for name, value in values.items() if value is None]
    diagnostics: list[Diagnostic] = value_warnings(topology, values)

    run_numeric = numeric and not missing
    run_symbolic = symbolic or not run_numeric  # structure needs one pass at least
    sym = _Pass(topology, SymbolicArithmetic()) if run_symbolic else None
    num = None
    if run_numeric:
        # Without symbols the symbolic pass already computed exact numbers.
        num = sym if (sym is not None and not values) else _Pass(topology, NumericArithmetic(values))
    structure = sym if sym is not None else num
    assert structure is not None
    diagnostics += structure_diagnostics(topology, structure.one, structure.two, structure.arithmetic)
    if (
        sym is not None
        and num is not None
        and num is not sym
        and (num.two.coordinates != sym.two.coordinates or num.two.rank != sym.two.rank)
    ):
        diagnostics.append(value_dependent_structure(sym.one, sym.two, num.two))
        num = None
    if num is not None and num.two.singularities and structure is not num:
        diagnostics += [singular_mass_matrix(structure.one, s) for s in num.two.singularities]
    if missing:
        diagnostics.append(missing_values(topology, missing))
    if any(d.is_error for d in diagnostics):
        raise TopologyError(diagnostics)

    one, two = structure.one, structure.two
    state_ids = tuple(s.id for s in one.states)
    coordinate_ids = tuple(one.states[s].id for s in two.coordinates)
    input_ids = tuple(u.id for u in one.inputs)
    output_ids = tuple(y.id for y in one.outputs)
    constraint_ids = tuple(c.label for c in one.constraints)
    shapes = {
        "M_bar": (state_ids, state_ids),
        "A_bar": (state_ids, state_ids),
        "B_bar": (state_ids, input_ids),
        "C_bar": (output_ids, state_ids),
        "J_f": (constraint_ids, state_ids),
        "J_x": (state_ids, coordinate_ids),
        "M_q": (coordinate_ids, coordinate_ids),
        "A_q": (coordinate_ids, coordinate_ids),
        "B_q": (coordinate_ids, input_ids),
        "A": (coordinate_ids, coordinate_ids),
        "B": (coordinate_ids, input_ids),
        "C": (output_ids, coordinate_ids),
        "D": (output_ids, input_ids),
    }
    sym_entries = sym.entries() if (sym is not None and symbolic) else None
    num_entries = num.entries() if num is not None else None
    definitions = _definitions(two, sym_entries, set(values)) if sym_entries is not None else ()
    row_definitions = {k: d for d in definitions for k in d.coordinates}
    collect = frozenset(values) - teeth_symbols(topology)
    matrices = {
        name: LabeledMatrix(
            name,
            rows,
            cols,
            None if sym_entries is None else sym_entries[name],
            None if num_entries is None else num_entries[name],
            collect=collect,
            row_definitions=row_definitions if name in ("A", "B") else None,
        )
        for name, (rows, cols) in shapes.items()
    }
    return Model(
        topology,
        tuple(one.states),
        coordinate_ids,
        tuple(one.inputs),
        tuple(one.outputs),
        constraint_ids,
        matrices,
        tuple(diagnostics),
        values,
        definitions,
    )


def teeth_symbols(topology: Topology) -> set[str]:
    """The symbols of the teeth counts (of spur gears and planetary sets): the kinematics' only parameters.

    Examples
    --------
    >>> import gearspace
    >>> sorted(teeth_symbols(gearspace.load(gearspace.example("eight_speed_automatic"))))[:4]
    ['z_P1', 'z_P2', 'z_P3', 'z_P4']
    """
    return {
        p.symbol
        for c in topology.components
        if isinstance(c, (SpurGear, PlanetaryGear))
        for p in c.parameters().values()
        if p.symbol is not None
    }


def _definitions(
    two: StepTwo, entries: Mapping[str, Mapping[tuple[int, int], Any]], taken: set[str]
) -> tuple[Definition, ...]:
    """A name for each cluster's det M_q that the compact A and B are written over.

    Those are the clusters whose determinant's numerator has more than one term and divides some
    entry's denominator.
    """
    denominators: dict[int, list[Factored]] = {}  # row of A or B -> its entries' factored denominators
    for name in ("A", "B"):
        for (i, _), v in entries[name].items():
            if isinstance(v, RationalFunction) and v.denominator is not None:
                denominators.setdefault(i, []).append(v.denominator)
    candidates: list[Definition] = []
    for cd in two.determinants:
        det = cd.determinant
        content = det.numerator.content
        polynomial = det.value.num / content
        if len(polynomial) <= 1:
            continue
        candidate = Definition(
            "",
            "",
            tuple(cd.coordinates),
            polynomial,
            Factored(1, det.numerator.factors),
            det.value,
            content,
            cd.field,
            str(polynomial),
        )
        if any(candidate.divides(den) is not None for i in cd.coordinates for den in denominators.get(i, ())):
            candidates.append(candidate)
    base = "Delta"
    while any(f"{base}_{k}" in taken for k in range(1, len(candidates) + 1)):
        base += "_"
    prime = "'" * (len(base) - len("Delta"))
    return tuple(
        dataclasses.replace(c, name=f"{base}_{k}", latex=rf"\Delta{prime}_{{{k}}}")
        for k, c in enumerate(candidates, start=1)
    )


class _Pass:
    """Step I and Step II in one arithmetic."""

    def __init__(self, topology: Topology, arithmetic: SymbolicArithmetic | NumericArithmetic) -> None:
        self.topology = topology
        self.arithmetic = arithmetic
        self.one: StepOne = assemble(topology, arithmetic)
        self.two: StepTwo = reduce(self.one, arithmetic)

    def entries(self) -> dict[str, Mapping[tuple[int, int], Any]]:
        one, two = self.one, self.two
        mass = {(i, i): m for i, m in enumerate(one.mass) if m != 0}
        J_f = {(r, s): v for r, c in enumerate(one.constraints) for s, v in c.coefficients.items()}
        return {
            "M_bar": mass,
            "A_bar": one.A_bar,
            "B_bar": one.B_bar,
            "C_bar": one.C_bar,
            "J_f": J_f,
            "J_x": two.J_x,
            "M_q": two.M_q,
            "A_q": two.A_q,
            "B_q": two.B_q,
            "A": two.A,
            "B": two.B,
            "C": two.C,
            "D": {},
        }
