"""Modes per gear: the vibration modes of the drivetrain in each gear of its shift table, the shuffle first.

For each gear (a row of the document's shift table) the model with that engagement
(:func:`gearspace.core.topology.with_engagement`, through the transmission analysis, which also gives the gear's
exact ratio), numeric, and its modes (:meth:`~gearspace.analysis.LinearModel.modes`). Of those, the oscillating
ones matter here, each with the share of its strain energy that each flexible shaft stores, and two of them by
name (docs/dynamics.md, "Modes per gear"):

- the **shuffle**: the lowest oscillating mode of the gear (lowest undamped natural frequency |lambda| / 2 pi).
  The rigid-body roll of the whole drivetrain with the vehicle (lambda = 0, or a slow real mode when dampings to
  ground hold it) and overdamped modes do not oscillate and are not it; the shuffle is the first mode in which
  the drivetrain's springs work: in a vehicle, the engine and gearbox against the vehicle's inertia on the half
  shafts, a few Hz.
- the **damper mode**: of the other oscillating modes, the one that stores the largest share of its strain energy
  in the damper (a flexible shaft: by default the first one of the drawing with an end on the shift table's input
  shaft, the engine's torsional damper in front of a gearbox).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from ..core import Topology, TopologyError, load
from ..core.model import Source
from ..core.parse import symbol_values
from ..core.topology import FlexibleShaft
from ..transmission import analyze_shift_table
from .eigen import VibrationMode
from .linear import AnalysisError, linear_model

MAX_STRAIN_ENERGY_SHARES = 4  # per mode, the flexible shafts of the largest shares (at least 1 %) in the answer
MIN_STRAIN_ENERGY_SHARE = 0.01


@dataclass(frozen=True)
class GearMode:
    """One oscillating mode of a gear, with where it stores its strain energy.

    Attributes
    ----------
    mode : VibrationMode
        The mode (its frequency, damping ratio, shape and dominant shafts).
    strain_energy : dict of str to float
        Per flexible shaft: its share of the mode's strain energy, ``k |dphi|^2`` over the sum of all flexible
        shafts' (dphi: the shaft's torsion in the shape; the shares sum to 1; the peak energies of a damped
        mode, whose torsions differ in phase); empty when the mode carries no shape (past the 100 lowest) or no
        spring twists.
    """

    mode: VibrationMode
    strain_energy: dict[str, float]

    @property
    def spring(self) -> str | None:
        """The flexible shaft storing the largest share of the strain energy (None without shares)."""
        return max(self.strain_energy, key=lambda s: self.strain_energy[s]) if self.strain_energy else None

    def to_dict(self) -> dict[str, Any]:
        """Return the mode as JSON-ready data: the answer's mode without its shape, plus ``spring`` and shares.

        ``strain_energy`` lists the largest shares (at most 4, each at least 1 %), largest first.
        """
        m = self.mode
        ranked = sorted(self.strain_energy.items(), key=lambda item: -item[1])
        shares = [{"shaft": s, "share": v} for s, v in ranked if v >= MIN_STRAIN_ENERGY_SHARE]
        return {
            "eigenvalue": {"re": m.eigenvalue.real, "im": m.eigenvalue.imag},
            "frequency_hz": m.frequency_hz,
            "damped_frequency_hz": m.damped_frequency_hz,
            "damping_ratio": m.damping_ratio,
            "dominant": list(m.dominant),
            "spring": self.spring,
            "strain_energy": shares[:MAX_STRAIN_ENERGY_SHARES],
        }


@dataclass(frozen=True)
class GearModes:
    """The modes of the drivetrain in one gear of its shift table.

    Attributes
    ----------
    gear : str
        The gear's name in the shift table.
    engaged : tuple of str
        The clutches engaged in it.
    status : str
        The transmission analysis' status of the gear (``gear``, ``multi_dof`` for a power split, ...).
    ratio : float or None
        Input over output speed of the shift table (None unless the status is ``gear``).
    ratio_exact : str or None
        The same as an exact rational (text).
    modes : tuple of GearMode
        The oscillating modes, lowest first.
    real_modes, rigid_modes : int
        How many modes do not oscillate: real (first-order or overdamped) and rigid-body ones.
    shuffle : GearMode or None
        The lowest oscillating mode (None when nothing oscillates).
    damper : str or None
        The flexible shaft taken as the damper (the same in every gear).
    damper_mode : GearMode or None
        Of the other oscillating modes, the one storing the largest share of its strain energy in the damper
        (None without a damper or without a second oscillating mode).
    """

    gear: str
    engaged: tuple[str, ...]
    status: str
    ratio: float | None
    ratio_exact: str | None
    modes: tuple[GearMode, ...]
    real_modes: int
    rigid_modes: int
    shuffle: GearMode | None
    damper: str | None
    damper_mode: GearMode | None

    def to_dict(self) -> dict[str, Any]:
        """Return the gear's modes as JSON-ready data (docs/dynamics.md, the answer's ``gears``)."""
        index = {id(m): i for i, m in enumerate(self.modes)}
        return {
            "gear": self.gear,
            "engaged": list(self.engaged),
            "status": self.status,
            "ratio": self.ratio,
            "ratio_exact": self.ratio_exact,
            "modes": [m.to_dict() for m in self.modes],
            "real_modes": self.real_modes,
            "rigid_modes": self.rigid_modes,
            "shuffle": None if self.shuffle is None else index[id(self.shuffle)],
            "damper": self.damper,
            "damper_mode": None if self.damper_mode is None else index[id(self.damper_mode)],
        }


@dataclass(frozen=True)
class GearModesAnalysis:
    """The modes per gear of a shift table.

    Attributes
    ----------
    damper : str or None
        The flexible shaft taken as the damper (given, or found next to the table's input shaft).
    gears : tuple of GearModes
        One per gear, in the order of the shift table.
    """

    damper: str | None
    gears: tuple[GearModes, ...]

    def __getitem__(self, name: str) -> GearModes:
        """The gear of that name (KeyError naming the gears there are)."""
        for g in self.gears:
            if g.gear == name:
                return g
        raise KeyError(f"no gear {name!r} (gears: {', '.join(g.gear for g in self.gears)})")

    def to_dict(self) -> list[dict[str, Any]]:
        """Return the analysis as JSON-ready data: the gears' (docs/dynamics.md, the answer's ``gears``)."""
        return [g.to_dict() for g in self.gears]


def gear_modes(
    document: Source,
    gears: Iterable[str] | None = None,
    *,
    damper: str | None = None,
) -> GearModesAnalysis:
    """Return the vibration modes of the drivetrain in each gear of its shift table.

    Parameters
    ----------
    document : dict, str, os.PathLike or Topology
        The drivetrain with a ``shift_table``; every symbol needs a value.
    gears : iterable of str, optional
        The names of the gears to analyze (default: every gear of the table, in its order).
    damper : str, optional
        The flexible shaft whose mode is the damper mode; default: the first flexible shaft of the drawing with
        an end on the shift table's input shaft (none: no damper mode).

    Returns
    -------
    GearModesAnalysis

    Raises
    ------
    TopologyError
        The document or its shift table is invalid.
    AnalysisError
        No shift table (or one without gears), an unknown gear or damper, a gear without a model, or a gear whose
        model has a symbol without a value (the message names the gear and the symbols).

    Examples
    --------
    >>> import gearspace
    >>> from gearspace import analysis
    >>> result = analysis.gear_modes(gearspace.example("eight_speed_drivetrain"))
    >>> first, top = result["1"], result["8"]
    >>> round(first.ratio, 3), round(first.shuffle.mode.frequency_hz, 2), first.shuffle.spring
    (4.696, 2.58, 'half_L')
    >>> round(top.ratio, 3), round(top.shuffle.mode.frequency_hz, 2), result.damper
    (0.667, 8.92, 'damper')
    >>> round(first.damper_mode.mode.frequency_hz, 1), first.damper_mode.spring
    (18.7, 'damper')
    """
    topology = load(document)
    table = topology.shift_table
    if table is None or not table.modes:
        raise AnalysisError(
            "Modes per gear need the document's shift table with its gears (shift_table.modes): "
            + ("it has none." if table is None else "its table lists no gear.")
        )
    names = [g.name for g in table.modes]
    wanted = names if gears is None else [str(g) for g in gears]
    unknown = [g for g in wanted if g not in names]
    if unknown:
        raise AnalysisError(
            f"The shift table has no gear {', '.join(map(repr, unknown))} (its gears: {', '.join(names)})."
        )
    springs = {fs.id: fs for fs in topology.of_type(FlexibleShaft)}
    chosen = _damper(topology, damper, springs)
    try:
        analysis = analyze_shift_table(topology, models=True)
    except TopologyError as exc:  # the table's input or output missing: say it in the analysis' words
        raise AnalysisError(f"Modes per gear need the shift table's analysis: {exc.diagnostics[0].message}") from exc
    stiffness = _stiffnesses(topology, springs)
    out = []
    for g in analysis.gears:
        if g.name not in wanted:
            continue
        if g.model is None:
            reasons = "; ".join(d.message for d in g.model_errors) or "the engine gave no model"
            raise AnalysisError(f"Gear '{g.name}' of the shift table has no model: {reasons}")
        try:
            linear = linear_model(g.model)
        except AnalysisError as exc:
            raise AnalysisError(f"Gear '{g.name}' of the shift table: {exc}") from exc
        every = linear.modes()
        oscillating = tuple(GearMode(m, _strain_energy(m, stiffness)) for m in every if m.kind == "oscillating")
        shuffle = oscillating[0] if oscillating else None
        out.append(
            GearModes(
                gear=g.name,
                engaged=tuple(g.engaged),
                status=g.status,
                ratio=g.ratio.value if g.ratio is not None else None,
                ratio_exact=None if g.ratio is None or g.ratio.exact is None else str(g.ratio.exact),
                modes=oscillating,
                real_modes=sum(m.kind == "real" for m in every),
                rigid_modes=sum(m.kind == "rigid" for m in every),
                shuffle=shuffle,
                damper=chosen,
                damper_mode=_damper_mode(oscillating[1:], chosen),
            )
        )
    order = {name: i for i, name in enumerate(wanted)}
    out.sort(key=lambda gm: order[gm.gear])
    return GearModesAnalysis(chosen, tuple(out))


def _damper(topology: Topology, given: str | None, springs: Mapping[str, FlexibleShaft]) -> str | None:
    if given is not None:
        if given not in springs:
            raise AnalysisError(
                f"The damper '{given}' is not a flexible shaft of the drawing"
                + (f" (its flexible shafts: {', '.join(springs)})." if springs else " (it has none).")
            )
        return given
    table = topology.shift_table
    near = table.input if table is not None else None
    return next((fs.id for fs in springs.values() if near in (fs.a, fs.b)), None)


def _stiffnesses(topology: Topology, springs: Mapping[str, FlexibleShaft]) -> dict[str, float]:
    values = symbol_values(topology)
    out = {}
    for sid, fs in springs.items():
        k = fs.stiffness.value if fs.stiffness.symbol is None else values.get(fs.stiffness.symbol)
        if k is not None:  # no value: the gear's model says so first (linear_model)
            out[sid] = float(k)
    return out


def _strain_energy(mode: VibrationMode, stiffness: Mapping[str, float]) -> dict[str, float]:
    energy = {s: k * abs(mode.shape[s]) ** 2 for s, k in stiffness.items() if s in mode.shape}
    total = sum(energy.values())
    if not total > 0:
        return {}
    return {s: e / total for s, e in energy.items()}


def _damper_mode(candidates: tuple[GearMode, ...], damper: str | None) -> GearMode | None:
    if damper is None or not candidates:
        return None
    return max(candidates, key=lambda m: m.strain_energy.get(damper, 0.0))
