"""Step II (paper section 4.2): generalized coordinates and the state-space model.

    J_f J_x = 0 with J_x^T in reduced row echelon form,  q = the pivot states of J_x^T,
    M_q = J_x^T M_bar J_x,  A_q = J_x^T A_bar J_x,  B_q = J_x^T B_bar            (eq. 9)
    A = M_q^-1 A_q,  B = M_q^-1 B_q,  C = C_bar J_x,  D = 0                       (eq. 10)

The constraints split the states into *clusters*: states joined by constraint rows (gears,
grounds, planetary sets, engaged clutches). ``J_f`` is block diagonal over clusters, so its
null space is the direct sum of the clusters' null spaces and the unique RREF basis is the
union of the clusters' RREF bases. ``M_bar`` is diagonal, so ``M_q`` is block diagonal over
the same clusters. Everything below therefore runs cluster by cluster, each in a small exact
field of its own, and the cost grows with the size of the largest cluster, not of the whole
drivetrain.

RREF of J_x^T without computing a null space first: reduce J_f with its columns in *reverse*
state order. Its pivots are then the latest states that the constraints determine; the other
(free) states are the earliest independent ones, i.e. the pivots of RREF(J_x^T) (Appendix B),
and each determined state is a combination of free states that come before it.

That reduction is written once (``_null_space``) and runs in one of two eliminations: the model's
(:func:`kinematics`: rows of an :class:`Arithmetic`, reduced with ``DomainMatrix`` in a local field per
cluster) and the transmission analysis's (:func:`field_kinematics`: rows already in a given exact field,
``QQ`` or ``QQ(teeth)`` on FLINT polynomials, reduced by Gauss-Jordan elimination); both in core/elimination.py.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from .arithmetic import Arithmetic, Element
from .assembly import Constraint, Sparse, StepOne
from .domains import Determinant, Field, RationalField, RationalFunctionField
from .elimination import ArithmeticElimination, Elimination, FieldElimination


@dataclass
class Cluster:
    """States joined by constraint rows, with the rows that join them: reduced on their own.

    Attributes
    ----------
    states : list of int
        The state indices, ascending.
    rows : list of int
        The constraint row indices, in J_f order.
    coordinates : list of int
        The state indices chosen as generalized coordinates (filled by the reduction).
    """

    states: list[int]  # state indices, ascending
    rows: list[int]  # constraint row indices, in J_f order
    coordinates: list[int] = field(default_factory=list)  # state indices chosen as q


@dataclass
class Redundancy:
    """A constraint row implied by earlier rows (a closed loop whose ratios agree).

    Attributes
    ----------
    row : int
        The redundant row's index in J_f.
    implied_by : list of int
        The indices of the earlier rows it follows from.
    """

    row: int  # a constraint row implied by earlier rows
    implied_by: list[int]


@dataclass
class Singularity:
    """A cluster whose mass matrix M_q is singular: some motion moves no inertia.

    Attributes
    ----------
    cluster : Cluster
        The cluster.
    moving : list of int
        The states that move along a motion of zero kinetic energy.
    """

    cluster: Cluster
    moving: list[int]  # states that move along a motion of zero kinetic energy


@dataclass(frozen=True)
class ClusterDeterminant:
    """det M_q of a rigid cluster with symbolic entries: the denominator its rows of A and B share."""

    coordinates: list[int]  # global coordinate indices (columns of J_x) of the cluster
    determinant: Determinant
    field: RationalFunctionField


@dataclass
class StepTwo:
    """What Step II gives: the generalized coordinates, J_x and the state-space matrices (sparse).

    Attributes
    ----------
    coordinates : list of int
        The state index of each generalized coordinate, in order.
    J_x, M_q, A_q, B_q, A, B, C : Sparse
        The matrices of eqs. 9 and 10, ``{(row, col): entry}``.
    kinematics : Kinematics
        The null space of J_f the matrices were made with.
    singularities : list of Singularity
        The clusters whose mass matrix is singular (their rows of A and B are missing).
    determinants : list of ClusterDeterminant
        det M_q of each cluster with symbolic entries.
    """

    coordinates: list[int]  # state index of each generalized coordinate, in order
    J_x: Sparse
    M_q: Sparse
    A_q: Sparse
    B_q: Sparse
    A: Sparse
    B: Sparse
    C: Sparse
    kinematics: Kinematics
    singularities: list[Singularity]
    determinants: list[ClusterDeterminant] = field(default_factory=list)

    @property
    def clusters(self) -> list[Cluster]:
        """The clusters of the states."""
        return self.kinematics.clusters

    @property
    def rank(self) -> int:
        """The rank of J_f."""
        return self.kinematics.rank

    @property
    def redundancies(self) -> list[Redundancy]:
        """The constraint rows implied by earlier ones."""
        return self.kinematics.redundancies


def find_clusters(n_states: int, constraints: list[Constraint]) -> list[Cluster]:
    """The clusters of the states: the connected components of the graph the constraint rows make.

    Parameters
    ----------
    n_states : int
        The number of states (a state in no row is a cluster of its own).
    constraints : list of Constraint
        The rows of J_f.

    Returns
    -------
    list of Cluster
        Ordered by their first state, their coordinates not chosen yet.
    """
    parent = list(range(n_states))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for row in constraints:
        cols = list(row.coefficients)
        for other in cols[1:]:
            a, b = root(cols[0]), root(other)
            if a != b:
                parent[max(a, b)] = min(a, b)
    members: dict[int, list[int]] = defaultdict(list)
    for s in range(n_states):
        members[root(s)].append(s)
    rows: dict[int, list[int]] = defaultdict(list)
    for r, row in enumerate(constraints):
        rows[root(next(iter(row.coefficients)))].append(r)
    return [Cluster(states, rows[key]) for key, states in sorted(members.items())]


@dataclass
class Kinematics:
    """The null space of J_f: which states are generalized coordinates, and J_x.

    Attributes
    ----------
    clusters : list of Cluster
        The clusters, their coordinates chosen.
    J_x : Sparse
        The null space basis, keyed (state, coordinate state).
    rank : int
        The rank of J_f.
    redundancies : list of Redundancy
        The rows implied by earlier ones.
    """

    clusters: list[Cluster]
    J_x: Sparse  # keys (state, coordinate state)
    rank: int
    redundancies: list[Redundancy]

    def locked_states(self) -> set[int]:
        """The states that cannot move: in no column of J_x."""
        moving = {s for s, _ in self.J_x}
        return {s for c in self.clusters for s in c.states if s not in moving}


def kinematics(n_states: int, constraints: list[Constraint], ar: Arithmetic) -> Kinematics:
    """The null space of J_f (the rows ``constraints`` over ``n_states`` states) in the arithmetic ``ar``.

    The model's reduction: each cluster in a small local field of its own (``DomainMatrix``).

    Parameters
    ----------
    n_states : int
        The number of states (columns of J_f).
    constraints : list of Constraint
        The rows of J_f, their coefficients elements of ``ar``.
    ar : Arithmetic
        The arithmetic of the model (symbolic or numeric).
    """
    return _kinematics(n_states, constraints, ArithmeticElimination(ar))


def field_kinematics(n_states: int, constraints: Sequence[Constraint], field: Field) -> Kinematics:
    """The null space of constraint rows whose coefficients are elements of ``field`` already.

    The same reduction as :func:`kinematics` (the same clusters, coordinates, J_x in reduced row echelon form
    and redundancies), for callers that reduce many sets of rows in one field: the transmission analysis
    (:mod:`gearspace.transmission`) reduces the rows of each gear of a shift table in ``QQ`` (a
    :class:`~gearspace.core.domains.RationalField` of QQ elements) and in ``QQ(teeth)`` (a
    :class:`~gearspace.core.domains.RationalFunctionField`, FLINT polynomials: sympy's own ``QQ(symbols)`` is
    10x slower on these small blocks).

    Parameters
    ----------
    n_states : int
        The number of states (columns of J_f).
    constraints : sequence of Constraint
        The rows of J_f; each coefficient an element of ``field`` (no zero coefficients).
    field : Field
        The exact field to reduce in: its ``one`` and its elements' ``+ - * /``.

    Returns
    -------
    Kinematics
        Its ``J_x`` entries are elements of ``field``, keyed (state, coordinate state).

    Examples
    --------
    >>> from sympy.polys.domains import QQ
    >>> from gearspace.core.assembly import Constraint
    >>> from gearspace.core.domains import RationalField
    >>> rows = [Constraint("g", "g", {0: QQ(1), 1: QQ(3, 2)}), Constraint("c", "c", {1: QQ(1), 2: QQ(-1)})]
    >>> kin = field_kinematics(3, rows, RationalField(sympy_elements=False))
    >>> [c.coordinates for c in kin.clusters], sorted(kin.J_x.items())
    ([[0]], [((0, 0), 1), ((1, 0), -2/3), ((2, 0), -2/3)])
    """
    return _kinematics(n_states, constraints, FieldElimination(field))


def _kinematics(n_states: int, constraints: Sequence[Constraint], elimination: Elimination) -> Kinematics:
    rows = list(constraints)
    clusters = find_clusters(n_states, rows)
    J_x: Sparse = {}
    rank = 0
    redundancies: list[Redundancy] = []
    for cluster in clusters:
        rank += _null_space(rows, elimination, cluster, J_x, redundancies)
    return Kinematics(clusters, J_x, rank, redundancies)


def reduce(one: StepOne, ar: Arithmetic) -> StepTwo:
    """Step II: generalized coordinates, J_x and the state-space matrices (eqs. 9 and 10), cluster by cluster.

    Parameters
    ----------
    one : StepOne
        Step I's equations of free motion and constraint rows.
    ar : Arithmetic
        The arithmetic they are in.

    Returns
    -------
    StepTwo
        The matrices; a cluster with a singular mass matrix is listed in ``singularities`` instead.
    """
    kin = kinematics(len(one.states), one.constraints, ar)
    clusters, J_x = kin.clusters, kin.J_x
    coordinates = sorted(s for c in clusters for s in c.coordinates)
    qcol = {s: k for k, s in enumerate(coordinates)}
    jx_rows: dict[int, dict[int, Element]] = defaultdict(dict)
    for (s, q), v in J_x.items():
        jx_rows[s][qcol[q]] = v
    J_x_by_col: Sparse = {(s, k): v for s, row in jx_rows.items() for k, v in row.items()}

    a_rows: dict[int, list[tuple[int, Element]]] = defaultdict(list)
    for (i, j), v in one.A_bar.items():
        a_rows[i].append((j, v))
    b_rows: dict[int, list[tuple[int, Element]]] = defaultdict(list)
    for (i, u), v in one.B_bar.items():
        b_rows[i].append((u, v))

    out = _Products()
    singularities: list[Singularity] = []
    for cluster in clusters:
        if cluster.coordinates:
            singular = _project(one, ar, cluster, qcol, jx_rows, a_rows, b_rows, out)
            if singular is not None:
                singularities.append(singular)

    C: Sparse = {}
    for (y, s), v in one.C_bar.items():
        for k, jv in jx_rows.get(s, {}).items():
            C[(y, k)] = v * jv if v != ar.one else jv
    return StepTwo(
        coordinates, J_x_by_col, out.M_q, out.A_q, out.B_q, out.A, out.B, C, kin, singularities, out.determinants
    )


def _null_space(
    constraints: list[Constraint],
    elimination: Elimination,
    cluster: Cluster,
    J_x: Sparse,
    redundancies: list[Redundancy],
) -> int:
    """Fill J_x for one cluster (keys (state, coordinate state)); return the rank of its rows."""
    one = elimination.one
    if not cluster.rows:
        for s in cluster.states:
            cluster.coordinates.append(s)
            J_x[(s, s)] = one
        return 0
    coefficient_rows = [constraints[r].coefficients for r in cluster.rows]
    if len(coefficient_rows) == 1:
        # One constraint (a gear, ground or clutch on its own): its latest state is determined
        # by the earlier ones, which is the reduced row echelon form without a matrix.
        row = coefficient_rows[0]
        last = max(row)
        solved = elimination.solve_row(row, last)
        free = [s for s in cluster.states if s != last]
        cluster.coordinates.extend(free)
        for f in free:
            J_x[(f, f)] = one
            if f in row:
                J_x[(last, f)] = solved(row[f])
        return 1
    reversed_states = cluster.states[::-1]
    block = elimination.block(coefficient_rows, reversed_states)
    entries, pivots = block.rref()
    determined = {reversed_states[p] for p in pivots}
    free = [s for s in cluster.states if s not in determined]
    cluster.coordinates.extend(free)
    column = {s: j for j, s in enumerate(reversed_states)}
    for f in free:
        J_x[(f, f)] = one
    back = block.back
    for i, p in enumerate(pivots):
        d = reversed_states[p]
        for f in free:
            v = entries[i][column[f]]
            if v:
                J_x[(d, f)] = back(-v)
    if len(pivots) < len(cluster.rows):
        # Which rows are implied by earlier ones: reduce the rows as columns, in J_f order.
        listed, row_pivots = block.transpose().rref()
        for j in range(len(cluster.rows)):
            if j in row_pivots:
                continue
            implied_by = [cluster.rows[row_pivots[i]] for i in range(len(row_pivots)) if listed[i][j]]
            redundancies.append(Redundancy(cluster.rows[j], implied_by))
    return len(pivots)


@dataclass
class _Products:
    M_q: Sparse = field(default_factory=dict)
    A_q: Sparse = field(default_factory=dict)
    B_q: Sparse = field(default_factory=dict)
    A: Sparse = field(default_factory=dict)
    B: Sparse = field(default_factory=dict)
    determinants: list[ClusterDeterminant] = field(default_factory=list)


def _project(
    one: StepOne,
    ar: Arithmetic,
    cluster: Cluster,
    qcol: dict[int, int],
    jx_rows: dict[int, dict[int, Element]],
    a_rows: dict[int, list[tuple[int, Element]]],
    b_rows: dict[int, list[tuple[int, Element]]],
    out: _Products,
) -> Singularity | None:
    """M_q, A_q, B_q and the A, B rows of one cluster's coordinates (sparse sums over the cluster's states).

    Returns the singularity if the cluster's mass matrix is singular.
    """
    coords = [qcol[s] for s in cluster.coordinates]  # global columns of this cluster's coordinates
    local = {k: a for a, k in enumerate(coords)}
    states = cluster.states
    touched = sorted({t for s in states for t, _ in a_rows.get(s, ())})

    elements: list[Element] = [one.mass[s] for s in states]
    elements += [v for s in states for v in jx_rows.get(s, {}).values()]
    elements += [v for s in states for _, v in a_rows.get(s, ())]
    elements += [v for t in touched for v in jx_rows.get(t, {}).values()]
    field = ar.projection_field(elements)
    to = field.to
    G = {s: {local[k]: to(v) for k, v in jx_rows.get(s, {}).items()} for s in states}  # J_x block
    jx_touched = {t: {k: to(v) for k, v in jx_rows.get(t, {}).items()} for t in touched}

    n = len(coords)
    M = [[field.zero] * n for _ in range(n)]
    A_q: list[dict[int, Any]] = [{} for _ in range(n)]
    B_q: list[dict[int, Any]] = [{} for _ in range(n)]
    for s in states:
        g = G[s]
        if not g:
            continue  # a locked state moves nothing
        mass = to(one.mass[s])
        for a, ga in g.items():
            weighted = ga * mass
            for b, gb in g.items():
                M[a][b] = M[a][b] + weighted * gb
        for t, a_st in a_rows.get(s, ()):
            coupling = to(a_st)
            for k, j_tk in jx_touched[t].items():
                term = coupling * j_tk
                for a, ga in g.items():
                    A_q[a][k] = A_q[a][k] + ga * term if k in A_q[a] else ga * term
        for u, b_su in b_rows.get(s, ()):
            value = to(b_su)
            for a, ga in g.items():
                B_q[a][u] = B_q[a][u] + ga * value if u in B_q[a] else ga * value

    export = field.export
    for a in range(n):
        for b in range(n):
            if M[a][b]:
                out.M_q[(coords[a], coords[b])] = export(M[a][b])
        for k, v in A_q[a].items():
            if v:
                out.A_q[(coords[a], k)] = export(v)
        for u, v in B_q[a].items():
            if v:
                out.B_q[(coords[a], u)] = export(v)

    a_cols = sorted({k for row in A_q for k in row})
    b_cols = sorted({u for row in B_q for u in row})
    rhs = [[A_q[a].get(k, field.zero) for k in a_cols] + [B_q[a].get(u, field.zero) for u in b_cols] for a in range(n)]
    if isinstance(field, RationalFunctionField):
        weights = [to(one.mass[s]) for s in states]
        gram = [[G[s].get(a, field.zero) for a in range(n)] for s in states]
        solved = field.solve_cluster(M, rhs, gram, weights)
        if solved is None:
            return Singularity(cluster, _massless_motion(states, G, M, field))
        out.determinants.append(ClusterDeterminant(coords, solved.determinant, field))
        solution, denominators = solved.rows, solved.denominators
    else:
        assert isinstance(field, RationalField)
        rational = field.solve(M, rhs)
        if rational is None:
            return Singularity(cluster, _massless_motion(states, G, M, field))
        solution, denominators = rational, None
    for a in range(n):
        row = solution[a]
        for j, k in enumerate(a_cols):
            if row[j]:
                out.A[(coords[a], k)] = export(row[j], denominators and denominators[a][j])
        for j, u in enumerate(b_cols):
            c = len(a_cols) + j
            if row[c]:
                out.B[(coords[a], u)] = export(row[c], denominators and denominators[a][c])
    return None


def _massless_motion(states: list[int], G: dict[int, dict[int, Any]], M: list[list[Any]], field: Field) -> list[int]:
    """The states that move along a motion of zero kinetic energy.

    The motion is a null vector of M, through the cluster's J_x block G.
    """
    motion = field.null_vector(M)
    moving = []
    for s in states:
        speed = field.zero
        for a, g in G[s].items():
            speed = speed + g * motion[a]
        if speed:
            moving.append(s)
    return moving
