"""Kinematic constraints of a planetary gear set with any subset of members connected.

The meshing equations (paper eqs. 19-20) leave a planetary set two degrees of freedom. Take
them as the carrier speed ``c`` and the "tooth speed" ``s = z_P1 * w_P1`` of the first planet
set; solving (19)-(20) for every member gives its speed as a combination of ``(c, s)``:

    carrier   w_C  = c
    sun       w_S  = c - s / z_S
    ring      w_R  = c + (-1)^(n_p - 1) s / z_R
    planet i  w_Pi = (-1)^(i - 1) s / z_Pi        (relative to the carrier, i = 1..n_p)

If the connected members' speeds are ``G @ (c, s)`` (one row of G per member), the shaft speeds
``x`` must satisfy ``E x = G v`` for some ``v``, where ``E`` picks each member's shaft. The
constraints on the shafts are therefore ``L E x = 0`` with ``L`` a basis of the left null space
of ``G``: ``k - 2`` rows for ``k`` independent members (eq. 25), Willis (21) for sun, ring and
carrier, the rows of Table 2 for three members with a planet, and the right answer in the
degenerate cases (members sharing a shaft, only planets connected).
"""

from __future__ import annotations

from sympy.polys.matrices import DomainMatrix

from .arithmetic import Arithmetic, Element
from .topology import Parameter, PlanetaryGear


def member_speeds(pg: PlanetaryGear, ar: Arithmetic) -> dict[str, tuple[Element, Element]]:
    """Speed of each connected member as coefficients of (c, s); keys as in ``pg.members()``."""
    n_p = pg.n_planets
    out: dict[str, tuple[Element, Element]] = {}

    def z(teeth: Parameter | None) -> Element:
        assert teeth is not None, "the parser requires teeth for every connected member"
        return ar.param(teeth)

    for member, _shaft in pg.members():
        if member == "carrier":
            out[member] = (ar.one, ar.zero)
        elif member == "sun":
            out[member] = (ar.one, ar.neg(ar.div(ar.one, z(pg.teeth_sun))))
        elif member == "ring":
            ring = ar.div(ar.one, z(pg.teeth_ring))
            out[member] = (ar.one, ring if n_p % 2 == 1 else ar.neg(ring))
        else:
            i = int(member.split("/")[1])  # 0-based: (-1)^(i) for planet set i + 1
            planet = ar.div(ar.one, z(pg.teeth_planets[i]))
            out[member] = (ar.zero, planet if i % 2 == 0 else ar.neg(planet))
    return out


def planetary_constraints(pg: PlanetaryGear, ar: Arithmetic, state_index: dict[str, int]) -> list[dict[int, Element]]:
    """A planetary set's constraint rows (state index -> coefficient) in reduced row echelon form.

    The columns are the set's shafts in state order, so the first shaft of each row has
    coefficient 1 (as in eq. 42).

    Parameters
    ----------
    pg : PlanetaryGear
        The set.
    ar : Arithmetic
        The arithmetic of the coefficients.
    state_index : dict of str to int
        The state index of each rigid shaft, by id.
    """
    members = pg.members()
    if len(members) < 2:
        return []
    speeds = member_speeds(pg, ar)
    shafts = sorted({shaft for _, shaft in members}, key=lambda s: state_index[s])
    column = {shaft: j for j, shaft in enumerate(shafts)}
    local = ar.local(e for pair in speeds.values() for e in pair)
    K = local.domain
    G = DomainMatrix(
        [[local.to_domain(speeds[m][0]), local.to_domain(speeds[m][1])] for m, _ in members],
        (len(members), 2),
        K,
    )
    left_null = G.transpose().nullspace()  # rows l with l @ G = 0
    if left_null.shape[0] == 0:
        return []
    rows = []
    for l_row in left_null.to_list():
        on_shafts = [K.zero] * len(shafts)
        for coefficient, (_, shaft) in zip(l_row, members):
            on_shafts[column[shaft]] += coefficient
        rows.append(on_shafts)
    reduced, pivots = DomainMatrix(rows, (len(rows), len(shafts)), K).rref()
    out = []
    for row in reduced.to_list()[: len(pivots)]:
        out.append({state_index[shafts[j]]: local.from_domain(v) for j, v in enumerate(row) if v})
    return out
