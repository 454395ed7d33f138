"""Diagnostics found by computing, not by reading the document (that is :mod:`gearspace.core.parse`).

Planetary teeth that do not fit, redundant constraints, locked shafts, a fully locked drivetrain,
ineffective planetary sets, a singular mass matrix, a structure that depends on the values, and
symbols without values. :func:`gearspace.build_model` collects them (``core/model.py``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import sympy

from .arithmetic import Arithmetic
from .assembly import StepOne
from .diagnostics import Code, Diagnostic, error, pointer, quote_ids, warning
from .parse import symbols_used
from .reduction import Singularity, StepTwo, kinematics
from .topology import Clutch, Ground, PlanetaryGear, Topology


def value_warnings(topology: Topology, values: Mapping[str, sympy.Rational | None]) -> list[Diagnostic]:
    """Warnings about the parameter values themselves: planetary teeth that do not fit."""
    out: list[Diagnostic] = []
    for index, c in enumerate(topology.components):
        if not isinstance(c, PlanetaryGear) or c.n_planets != 1:
            continue
        teeth = [c.teeth_sun, c.teeth_ring, c.teeth_planets[0]]
        if any(t is None for t in teeth):
            continue
        known = [t.value if t.symbol is None else values.get(t.symbol) for t in teeth if t is not None]
        if any(v is None for v in known):
            continue
        z_s, z_r, z_p = known
        assert z_s is not None and z_r is not None and z_p is not None
        if z_s != z_r and z_r != z_s + 2 * z_p:  # z_S = z_R: a (bevel) differential
            out.append(
                warning(
                    Code.PLANETARY_TEETH_MISMATCH,
                    teeth_mismatch_message(c.id, int(z_s), int(z_r), int(z_p)),
                    [c.id],
                    pointer("components", index),
                )
            )
    return out


# The largest |z_R - (z_S + 2 z_P)| that profile-shifted gears take up. The planet's centre distance is
# m (z_S + z_P) / 2 + y_1 m to the sun and m (z_R - z_P) / 2 + y_2 m to the ring (y_1, y_2: the centre
# distance modification coefficients of the two meshes, from the profile shifts); one carrier needs
# (z_R - z_S - 2 z_P) / 2 = y_1 - y_2, and the shift coefficients in use (|x| up to about 0.5 to 1) give
# |y_1 - y_2| up to about one module: a difference of up to 2 teeth.
PROFILE_SHIFT_TEETH = 2


def teeth_mismatch_message(component: str, z_s: int, z_r: int, z_p: int) -> str:
    """The text of ``planetary_teeth_mismatch``: what standard gears need, and when profile shift explains it.

    Standard (unshifted) gears need z_R = z_S + 2 z_P for the planets to mesh with the sun and the ring at
    one centre distance. Production sets often differ from it by a tooth or two, taken up by profile-shifted
    pinions (the Toyota THS-II's published power-split teeth, sun 30, pinions 23, ring 78, are such a set):
    then the warning says that the teeth are plausible as published; a larger difference cannot be taken up
    and the warning asks to check them. Either way the model uses the numbers as given, since the pinions'
    teeth enter no speed relation between sun, carrier and ring.

    Parameters
    ----------
    component : str
        The planetary set's id.
    z_s, z_r, z_p : int
        The teeth of its sun, ring and (single) planet set.

    Returns
    -------
    str
        The diagnostic's message.
    """
    standard = z_s + 2 * z_p
    difference = z_r - standard
    head = (
        f"The planetary set '{component}' has z_S = {z_s}, z_R = {z_r}, z_P = {z_p}: standard (unshifted) gears "
        f"need z_R = z_S + 2 z_P = {standard} for the planets to fit between sun and ring."
    )
    tail = (
        " The model uses the numbers as given: the pinions' teeth do not change the ratios between sun, carrier "
        "and ring."
    )
    if abs(difference) <= PROFILE_SHIFT_TEETH:
        teeth = "tooth" if abs(difference) == 1 else "teeth"
        return (
            f"{head} A difference of {abs(difference)} {teeth} is taken up by profile-shifted pinions, which "
            "production sets use: the published teeth of the Toyota THS-II's power-split device (sun 30, pinions "
            "23, ring 78) are such a set, so published teeth like these are plausible as given." + tail
        )
    return (
        f"{head} A difference of {abs(difference)} teeth is more than profile-shifted gears take up "
        f"({PROFILE_SHIFT_TEETH} at most): check the teeth." + tail
    )


def structure_diagnostics(topology: Topology, one: StepOne, two: StepTwo, arithmetic: Arithmetic) -> list[Diagnostic]:
    """What Step II found about the structure of the drivetrain.

    Redundant constraints, locked shafts, a fully locked drivetrain and ineffective planetary sets
    are warnings; singular mass matrices are errors.

    Parameters
    ----------
    topology : Topology
        The drivetrain.
    one, two : StepOne, StepTwo
        Its Step I and Step II in ``arithmetic``.
    arithmetic : Arithmetic
        The arithmetic of the two steps (the permanently locked shafts are found in it again).
    """
    out: list[Diagnostic] = []
    index_of = {c.id: i for i, c in enumerate(topology.components)}
    for red in two.redundancies:
        row = one.constraints[red.row]
        others = [one.constraints[r].component for r in red.implied_by]
        out.append(
            warning(
                Code.REDUNDANT_CONSTRAINT,
                f"The constraint of '{row.component}' already follows from {quote_ids(dict.fromkeys(others))} "
                "(a closed loop whose ratios agree). It is redundant: the model is fine, but check that the loop is "
                "intended.",
                list(dict.fromkeys([row.component, *others])),
                pointer("components", index_of[row.component]),
            )
        )
    grounded = {one.state_index[g.shaft] for g in topology.of_type(Ground)}
    locked = two.kinematics.locked_states() - grounded
    # Shafts held by engaged clutches to grounded ones are a shift state, not a mistake: warn
    # about shafts that cannot turn whatever the clutches do, and about contradictions.
    permanently_locked: set[int] = set()
    if locked:
        permanent_rows = [c for c in one.constraints if not isinstance(topology.by_id(c.component), Clutch)]
        permanently_locked = kinematics(len(one.states), permanent_rows, arithmetic).locked_states()
    for cluster in two.clusters:
        components = list(dict.fromkeys(one.constraints[r].component for r in cluster.rows))
        has_ground = any(isinstance(topology.by_id(c), Ground) for c in components)
        held = [
            s
            for s in cluster.states
            if s in locked and one.states[s].kind == "speed" and (not has_ground or s in permanently_locked)
        ]
        if not held:
            continue
        ids = [one.states[s].id for s in held]
        if has_ground:
            roots = [one.states[s].id for s in cluster.states if s in grounded]
            message = (
                f"{'Shaft' if len(ids) == 1 else 'Shafts'} {quote_ids(ids)} can never turn: gears or planetary sets "
                f"tie {'it' if len(ids) == 1 else 'them'} to grounded shaft(s) {quote_ids(roots)} whatever the clutches do."
            )
        else:
            message = (
                f"The constraints of {quote_ids(components)} contradict each other and force "
                f"{quote_ids(ids)} to stand still although nothing is grounded (for example a closed loop of gears whose "
                "ratios do not multiply to one, or clutches that lock a set against itself)."
            )
        out.append(warning(Code.LOCKED_SHAFTS, message, ids + [c for c in components if c not in ids]))
    if not two.coordinates:
        out.append(
            warning(
                Code.FULLY_LOCKED,
                "The whole drivetrain is locked: nothing can move, so the model has no coordinates and empty matrices.",
            )
        )
    for pg_index, c in enumerate(topology.components):
        if isinstance(c, PlanetaryGear) and not any(row.component == c.id for row in one.constraints):
            out.append(
                warning(
                    Code.INEFFECTIVE_PLANETARY,
                    f"The planetary set '{c.id}' connects too few members to constrain anything (a planetary set "
                    "has two degrees of freedom: connect at least three members).",
                    [c.id],
                    pointer("components", pg_index),
                )
            )
    out += [singular_mass_matrix(one, s) for s in two.singularities]
    return out


def singular_mass_matrix(one: StepOne, singularity: Singularity) -> Diagnostic:
    """The error for a cluster whose shafts can move without moving any inertia."""
    ids = [one.states[s].id for s in singularity.moving]
    return error(
        Code.SINGULAR_MASS_MATRIX,
        f"{'Shaft' if len(ids) == 1 else 'Shafts'} {quote_ids(ids)} can move without moving any inertia, so "
        "the mass matrix M_q is singular and the motion is undetermined. Give one of them an inertia, or "
        "connect or ground them.",
        ids,
    )


def value_dependent_structure(sym_one: StepOne, sym_two: StepTwo, num_two: StepTwo) -> Diagnostic:
    """The warning when the constraints' rank at the values differs from their symbolic rank.

    Parameters
    ----------
    sym_one, sym_two : StepOne, StepTwo
        The symbolic pass's Step I and Step II.
    num_two : StepTwo
        The numeric pass's Step II.
    """
    components = sorted({c.component for c in sym_one.constraints})
    return warning(
        Code.VALUE_DEPENDENT_STRUCTURE,
        f"At the given values the constraints have rank {num_two.rank}, but for general values of the symbols rank "
        f"{sym_two.rank}: the symbolic model (coordinates {', '.join(sym_one.states[s].id for s in sym_two.coordinates)}) "
        "does not hold at these values, so no numeric model is given. Replace the symbols of the teeth counts in the "
        "loop by fixed numbers to get the model at these values.",
        components,
    )


def missing_values(topology: Topology, missing: Sequence[str]) -> Diagnostic:
    """The warning that there is no numeric model because these symbols have no value."""
    used = symbols_used(topology)
    return warning(
        Code.MISSING_VALUES,
        f"These symbols have no value, so there is no numeric model: {', '.join(missing)}. Give each a "
        '"value" to get numbers.',
        sorted({cid for name in missing for cid in used[name]}),
    )
