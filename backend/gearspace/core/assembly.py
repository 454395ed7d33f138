"""Step I (paper section 4.1): the equations of free motion and the constraint Jacobian.

    M_bar x' = A_bar x + B_bar u,   y = C_bar x,   J_f x = 0

All matrices are kept sparse ({(row, col): entry}); M_bar is diagonal and kept as its diagonal.
Orders (reproducible, documented in the schema): states = ``state_priority`` first, then the
other rigid shafts, then the other flexible shafts, each in document order; inputs = torque
inputs, then slipping clutches; outputs = sensors; constraint rows = grounds, spur gears,
planetary sets, engaged clutches, each in document order (eq. 28, clutches last).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from .arithmetic import Arithmetic, Element
from .planetary import planetary_constraints
from .topology import (
    Clutch,
    FlexibleShaft,
    Ground,
    PlanetaryGear,
    RigidShaft,
    SpeedSensor,
    SpurGear,
    Topology,
    TorqueInput,
    TorsionSensor,
)

Sparse = dict[tuple[int, int], Element]


@dataclass(frozen=True)
class State:
    """One state of x: a rigid shaft's speed or a flexible shaft's torsion.

    Attributes
    ----------
    id : str
        The shaft's id (also the label of its row and column in the matrices).
    kind : {"speed", "torsion"}
        A rigid shaft's speed, or a flexible shaft's torsion.
    label : str or None
        The shaft's label in the document.
    """

    id: str  # the shaft's id
    kind: Literal["speed", "torsion"]
    label: str | None


@dataclass(frozen=True)
class Input:
    """One input of u: a torque input's torque or a slipping clutch's torque (+1 on ``a``, -1 on ``b``).

    Attributes
    ----------
    id : str
        The torque input's or the slipping clutch's id.
    kind : {"torque", "clutch"}
        Which of the two.
    label : str or None
        Its label in the document.
    """

    id: str  # the torque input's or the slipping clutch's id
    kind: Literal["torque", "clutch"]
    label: str | None


@dataclass(frozen=True)
class Output:
    """One output of y: a sensor.

    Attributes
    ----------
    id : str
        The sensor's id.
    kind : {"speed", "torsion"}
        A speed sensor on a rigid shaft, or a torsion sensor on a flexible shaft.
    target : str
        The id of the shaft it measures.
    label : str or None
        Its label in the document.
    """

    id: str  # the sensor's id
    kind: Literal["speed", "torsion"]
    target: str  # the shaft it measures
    label: str | None


@dataclass(frozen=True)
class Constraint:
    """One row of the constraint Jacobian J_f: a linear relation ``sum_j c_j x_j = 0`` between states.

    Attributes
    ----------
    label : str
        The row's label: the component's id, with ``:k`` for the k-th row of a planetary set.
    component : str
        The id of the component that makes the row.
    coefficients : dict of int to Element
        The nonzero coefficients, by state index.
    """

    label: str  # the component id, with ":k" for the k-th row of a planetary set
    component: str
    coefficients: dict[int, Element]  # state index -> coefficient


@dataclass
class StepOne:
    """What Step I gives: the sparse equations of free motion and the constraint rows.

    Attributes
    ----------
    states, inputs, outputs : list
        The :class:`State`, :class:`Input` and :class:`Output` objects, in the orders of the module docstring.
    mass : list of Element
        The diagonal of M_bar (inertias for speeds, 1 for torsions).
    A_bar, B_bar, C_bar : Sparse
        The free-motion matrices, ``{(row, col): entry}``.
    constraints : list of Constraint
        The rows of J_f.
    """

    states: list[State]
    inputs: list[Input]
    outputs: list[Output]
    mass: list[Element]  # diagonal of M_bar
    A_bar: Sparse
    B_bar: Sparse
    C_bar: Sparse
    constraints: list[Constraint]

    @property
    def state_index(self) -> dict[str, int]:
        """The index of each state in x, by shaft id."""
        return {s.id: i for i, s in enumerate(self.states)}


def order_states(topology: Topology) -> list[State]:
    """The states of x in their order: ``state_priority`` first, then rigid, then flexible shafts.

    Parameters
    ----------
    topology : Topology
        A checked drivetrain.
    """
    shafts = {c.id: c for c in topology if isinstance(c, (RigidShaft, FlexibleShaft))}
    ordered = list(topology.state_priority)
    ordered += [c.id for c in topology.of_type(RigidShaft) if c.id not in topology.state_priority]
    ordered += [c.id for c in topology.of_type(FlexibleShaft) if c.id not in topology.state_priority]
    return [
        State(sid, "speed" if isinstance(shafts[sid], RigidShaft) else "torsion", shafts[sid].label) for sid in ordered
    ]


def assemble(topology: Topology, ar: Arithmetic) -> StepOne:
    """Step I: the equations of free motion (eqs. 11-14) and the constraint rows (eqs. 15-28).

    Parameters
    ----------
    topology : Topology
        A checked drivetrain.
    ar : Arithmetic
        The arithmetic of the entries (symbolic or numeric).

    Returns
    -------
    StepOne
        The sparse M_bar, A_bar, B_bar, C_bar and J_f with their row and column labels.

    Raises
    ------
    ValueError
        In numeric arithmetic, when a parameter the equations need has no value.
    """
    states = order_states(topology)
    index = {s.id: i for i, s in enumerate(states)}

    mass = [ar.one] * len(states)  # torsions have unit "mass" (eq. 11)
    A_bar: Sparse = {}

    def add(i: int, j: int, value: Element) -> None:
        total = A_bar.get((i, j), ar.zero) + value
        if ar.is_zero(total):
            A_bar.pop((i, j), None)
        else:
            A_bar[(i, j)] = total

    for shaft in topology.of_type(RigidShaft):
        i = index[shaft.id]
        mass[i] = ar.param(shaft.inertia)
        damping = ar.param(shaft.damping)
        if not ar.is_zero(damping):
            add(i, i, ar.neg(damping))  # eq. 13: -d_i (the paper's eq. 39 misprints +d_i)
    for fs in topology.of_type(FlexibleShaft):
        # eq. 14: torsion m = phi_a - phi_b between the speeds of a (the paper's j) and b (its l)
        a, m, b = index[fs.a], index[fs.id], index[fs.b]
        k, d = ar.param(fs.stiffness), ar.param(fs.damping)
        if not ar.is_zero(d):
            add(a, a, ar.neg(d))
            add(a, b, d)
            add(b, a, d)
            add(b, b, ar.neg(d))
        add(a, m, ar.neg(k))
        add(b, m, k)
        add(m, a, ar.one)
        add(m, b, ar.neg(ar.one))

    inputs: list[Input] = []
    B_bar: Sparse = {}
    for ti in topology.of_type(TorqueInput):
        B_bar[(index[ti.shaft], len(inputs))] = ar.one
        inputs.append(Input(ti.id, "torque", ti.label))
    for clutch in topology.of_type(Clutch):
        if not clutch.engaged:  # slipping: its torque acts +1 on a, -1 on b
            B_bar[(index[clutch.a], len(inputs))] = ar.one
            B_bar[(index[clutch.b], len(inputs))] = ar.neg(ar.one)
            inputs.append(Input(clutch.id, "clutch", clutch.label))

    outputs: list[Output] = []
    C_bar: Sparse = {}
    for c in topology:
        if isinstance(c, SpeedSensor):
            C_bar[(len(outputs), index[c.shaft])] = ar.one
            outputs.append(Output(c.id, "speed", c.shaft, c.label))
        elif isinstance(c, TorsionSensor):
            C_bar[(len(outputs), index[c.flexible_shaft])] = ar.one
            outputs.append(Output(c.id, "torsion", c.flexible_shaft, c.label))

    constraints = constraint_rows(topology, ar, index)
    return StepOne(states, inputs, outputs, mass, A_bar, B_bar, C_bar, constraints)


def constraint_rows(topology: Topology, ar: Arithmetic, index: dict[str, int]) -> list[Constraint]:
    """The rows of J_f: grounds, spur gears, planetary sets, engaged clutches, each in document order.

    Only teeth counts enter, so the transmission analysis (:mod:`gearspace.transmission`) runs this
    without inertias or stiffnesses.

    Parameters
    ----------
    topology : Topology
        A checked drivetrain.
    ar : Arithmetic
        The arithmetic of the coefficients.
    index : dict of str to int
        The column of each rigid shaft's speed, by shaft id.
    """
    constraints: list[Constraint] = []
    for g in topology.of_type(Ground):
        constraints.append(Constraint(g.id, g.id, {index[g.shaft]: ar.one}))  # eq. 15
    for sg in topology.of_type(SpurGear):
        # eq. 17: w_primary + w_secondary * z_secondary / z_primary = 0
        ratio = ar.div(ar.param(sg.teeth_secondary), ar.param(sg.teeth_primary))
        constraints.append(Constraint(sg.id, sg.id, {index[sg.primary]: ar.one, index[sg.secondary]: ratio}))
    for pg in topology.of_type(PlanetaryGear):
        rows = planetary_constraints(pg, ar, index)
        for k, row in enumerate(rows):
            label = pg.id if len(rows) == 1 else f"{pg.id}:{k + 1}"
            constraints.append(Constraint(label, pg.id, row))
    for clutch in topology.of_type(Clutch):
        if clutch.engaged:
            constraints.append(
                Constraint(clutch.id, clutch.id, {index[clutch.a]: ar.one, index[clutch.b]: ar.neg(ar.one)})
            )
    return constraints
