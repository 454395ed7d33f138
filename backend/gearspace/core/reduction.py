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
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from typing import Any

from sympy.polys.matrices import DomainMatrix

from .arithmetic import Arithmetic, Element
from .assembly import Constraint, Sparse, StepOne
from .fields import Determinant, Field, RationalField, RationalFunctionField


@dataclass
class Cluster:
    states: list[int]  # state indices, ascending
    rows: list[int]  # constraint row indices, in J_f order
    coordinates: list[int] = field(default_factory=list)  # state indices chosen as q


@dataclass
class Redundancy:
    row: int  # a constraint row implied by earlier rows
    implied_by: list[int]


@dataclass
class Singularity:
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
        return self.kinematics.clusters

    @property
    def rank(self) -> int:
        return self.kinematics.rank

    @property
    def redundancies(self) -> list[Redundancy]:
        return self.kinematics.redundancies


def find_clusters(n_states: int, constraints: list[Constraint]) -> list[Cluster]:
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
    """The null space of J_f: which states are generalized coordinates, and J_x."""

    clusters: list[Cluster]
    J_x: Sparse  # keys (state, coordinate state)
    rank: int
    redundancies: list[Redundancy]

    def locked_states(self) -> set[int]:
        moving = {s for s, _ in self.J_x}
        return {s for c in self.clusters for s in c.states if s not in moving}


def kinematics(n_states: int, constraints: list[Constraint], ar: Arithmetic) -> Kinematics:
    clusters = find_clusters(n_states, constraints)
    J_x: Sparse = {}
    rank = 0
    redundancies: list[Redundancy] = []
    for cluster in clusters:
        rank += _null_space(constraints, ar, cluster, J_x, redundancies)
    return Kinematics(clusters, J_x, rank, redundancies)


def reduce(one: StepOne, ar: Arithmetic) -> StepTwo:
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
    constraints: list[Constraint], ar: Arithmetic, cluster: Cluster, J_x: Sparse, redundancies: list[Redundancy]
) -> int:
    """Fill J_x for one cluster (keys (state, coordinate state)); return the rank of its rows."""
    if not cluster.rows:
        for s in cluster.states:
            cluster.coordinates.append(s)
            J_x[(s, s)] = ar.one
        return 0
    coefficient_rows = [constraints[r].coefficients for r in cluster.rows]
    if len(coefficient_rows) == 1:
        # One constraint (a gear, ground or clutch on its own): its latest state is determined
        # by the earlier ones, which is the reduced row echelon form without a matrix.
        row = coefficient_rows[0]
        last = max(row)
        field = ar.projection_field(row.values())  # canonical quotients, whatever the arithmetic
        pivot = field.to(row[last])
        free = [s for s in cluster.states if s != last]
        cluster.coordinates.extend(free)
        for f in free:
            J_x[(f, f)] = ar.one
            if f in row:
                J_x[(last, f)] = field.back(-field.to(row[f]) / pivot)
        return 1
    reversed_states = cluster.states[::-1]
    local = ar.local(v for row in coefficient_rows for v in row.values())
    K = local.domain
    block = DomainMatrix(
        [[local.to_domain(row[s]) if s in row else K.zero for s in reversed_states] for row in coefficient_rows],
        (len(cluster.rows), len(reversed_states)),
        K,
    )
    reduced, pivots = block.rref()
    determined = {reversed_states[p] for p in pivots}
    free = [s for s in cluster.states if s not in determined]
    cluster.coordinates.extend(free)
    column = {s: j for j, s in enumerate(reversed_states)}
    entries = reduced.to_list()
    for f in free:
        J_x[(f, f)] = ar.one
    for i, p in enumerate(pivots):
        d = reversed_states[p]
        for f in free:
            v = entries[i][column[f]]
            if v:
                J_x[(d, f)] = local.from_domain(-v)
    if len(pivots) < len(cluster.rows):
        # Which rows are implied by earlier ones: reduce the rows as columns, in J_f order.
        by_rows, row_pivots = block.transpose().rref()
        listed = by_rows.to_list()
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
    """M_q, A_q, B_q and A, B rows of one cluster's coordinates (sparse sums over the
    cluster's states). Returns the singularity if the cluster's mass matrix is singular."""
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
    """The states that move along a motion of zero kinetic energy (a null vector of M, through
    the cluster's J_x block G)."""
    motion = field.null_vector(M)
    moving = []
    for s in states:
        speed = field.zero
        for a, g in G[s].items():
            speed = speed + g * motion[a]
        if speed:
            moving.append(s)
    return moving
