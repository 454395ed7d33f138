"""The ``modelica`` export: a Modelica package (one ``.mo`` text) for the Modelica Standard Library 4.0.

The package holds two models and a helper:

``Drivetrain``
    The drivetrain rebuilt from ``Modelica.Mechanics.Rotational`` components, the same topology as the
    document, so that a Modelica user gets an editable model and not only a matrix:

    * a rigid shaft: an ``Components.Inertia`` (``J``); its damping to ground a ``Components.Damper``
      (``d``) to one shared ``Components.Fixed`` (left out where the damping is the constant 0);
    * a flexible shaft: a ``Components.SpringDamper`` (``c`` the stiffness, ``d`` the damping) from
      shaft ``a`` to shaft ``b``;
    * a ground: a ``Components.Fixed`` on its shaft;
    * a spur gear: a ``Components.IdealGear`` from the primary (``flange_a``) to the secondary
      (``flange_b``) with ``ratio = -z_secondary/z_primary`` (IdealGear: ``flange_a.phi = ratio *
      flange_b.phi``; Gearspace: ``z_p w_p + z_s w_s = 0``, external gears reverse);
    * a planetary set with exactly sun, ring and carrier connected and one planet set: a
      ``Components.IdealPlanetary`` with ``ratio = z_R/z_S`` (Willis: ``z_S w_S + z_R w_R = (z_S + z_R)
      w_C``); every other planetary set (planet ports, missing members, two planet sets as in a
      Ravigneaux set) a ``GearConstraint`` of this package: a massless ideal gear set whose flanges
      turn as ``phi = G v`` for free internal coordinates ``v`` (the carrier angle and the first planet
      set's tooth angle, :mod:`gearspace.core.planetary`) and, by virtual work, ``transpose(G) tau = 0``.
      Planet ports keep Gearspace's convention: a shaft on a planet port turns at the planet's speed
      relative to the carrier. A set with one connected member constrains nothing and is left out (a
      comment says so);
    * a clutch: engaged, a rigid ``connect`` of its two shafts; slipping, a ``Sources.Torque`` with
      ``useSupport = true`` between them (the torque, an input, acts +1 on ``a`` through ``flange`` and
      -1 on ``b`` through ``support``, as in Gearspace's B);
    * a torque input: a ``Sources.Torque`` on its shaft, driven by a ``Blocks.Interfaces.RealInput``;
    * a speed sensor: a ``Sensors.SpeedSensor``, a torsion sensor a ``Sensors.RelAngleSensor``
      (``flange_a`` on shaft ``b``, ``flange_b`` on shaft ``a``: ``phi_rel = phi_a - phi_b``), each
      feeding a ``Blocks.Interfaces.RealOutput``.

    Every connection goes to a shaft's ``flange_a`` (except the flexible shaft's end ``a``, on
    ``flange_b``). The inputs are ``u_<id>`` and the outputs ``y_<id>``, in the order of u and y.
    The parameter symbols are ``parameter`` declarations (``Modelica.Units.SI`` types where their
    use has one unit, ``Real`` otherwise) with the document's values; constants are written inline.

``LinearModel``
    ``Modelica.Blocks.Continuous.StateSpace`` with the numeric A, B, C, D (float64, ``repr``), its
    inputs and outputs named as in ``Drivetrain``, the coordinates q named in a comment.

Identifiers: a component id becomes a Modelica identifier by writing each character other than a
letter, a digit or ``_`` as ``_``; a name that is then a Modelica keyword, a name the package uses
(``Modelica``, ``time``, the package's and its classes' names, ...) or already taken gets trailing
``_``. A parameter symbol keeps its name unless reserved (then the same rule). The header lists every
renamed one.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np

from gearspace.core.topology import (
    Clutch,
    FlexibleShaft,
    Ground,
    Parameter,
    PlanetaryGear,
    RigidShaft,
    SpeedSensor,
    SpurGear,
    TorqueInput,
    TorsionSensor,
)
from gearspace.version import __version__

from .common import (
    MODELICA_NUMBERS,
    SYSTEM_MATRICES,
    UniqueNames,
    document_name,
    float_matrix,
    one_line,
    require_values,
    stem,
)

if TYPE_CHECKING:
    import sympy

    from gearspace.core.model import Model

KEYWORDS = frozenset(
    [
        "algorithm",
        "and",
        "annotation",
        "block",
        "break",
        "class",
        "connect",
        "connector",
        "constant",
        "constrainedby",
        "der",
        "discrete",
        "each",
        "else",
        "elseif",
        "elsewhen",
        "encapsulated",
        "end",
        "enumeration",
        "equation",
        "expandable",
        "extends",
        "external",
        "false",
        "final",
        "flow",
        "for",
        "function",
        "if",
        "import",
        "impure",
        "in",
        "initial",
        "inner",
        "input",
        "loop",
        "model",
        "not",
        "operator",
        "or",
        "outer",
        "output",
        "package",
        "parameter",
        "partial",
        "protected",
        "public",
        "pure",
        "record",
        "redeclare",
        "replaceable",
        "return",
        "stream",
        "then",
        "true",
        "type",
        "when",
        "while",
        "within",
    ]
)
DRIVETRAIN, LINEAR, CONSTRAINT = "Drivetrain", "LinearModel", "GearConstraint"
# Names a component or parameter may not take: they would hide what the models refer to.
RESERVED = KEYWORDS | {"Modelica", "time", "Real", "Integer", "Boolean", "String", DRIVETRAIN, LINEAR, CONSTRAINT}
ROT = "Modelica.Mechanics.Rotational"
SI = "Modelica.Units.SI"
UNITS = {
    ("rigid_shaft", "inertia"): f"{SI}.Inertia",
    ("rigid_shaft", "damping"): f"{SI}.RotationalDampingConstant",
    ("flexible_shaft", "stiffness"): f"{SI}.RotationalSpringConstant",
    ("flexible_shaft", "damping"): f"{SI}.RotationalDampingConstant",
}
MSL_VERSION = "4.0.0"


def modelica_identifier(text: str) -> str:
    """The base of a component's Modelica name: ``text`` as a Modelica identifier.

    Every character other than a letter, a digit or ``_`` becomes ``_``, and a leading digit gets a ``_`` in front.
    """
    out = re.sub(r"[^A-Za-z0-9_]", "_", text)
    return out if out and not out[0].isdigit() else "_" + out


class ModelicaNames(UniqueNames):
    """Unique, non-reserved Modelica identifiers: a wanted name as :func:`modelica_identifier`, then made unique."""

    def take(self, wanted: str, original: str | None = None) -> str:
        """A free Modelica identifier for ``wanted`` (see :meth:`UniqueNames.take`)."""
        return super().take(modelica_identifier(wanted), original)


def package(model: Model) -> str:
    """The package text (see the module's docstring).

    Raises
    ------
    MissingValues
        For a model with symbols without a value.
    NotRepresentable
        For a numeric entry that is not finite (Modelica has no literal for it).
    """
    require_values(model, "The modelica export writes the parameters' values and the numeric linear model")
    source, version = document_name(model), __version__
    package = stem(model.topology.name)
    if package in RESERVED:
        package += "_"
    names = ModelicaNames(RESERVED | {package})
    symbols = {s: names.take(s, s) for s in model.symbols}
    components = {c.id: names.take(c.id, c.id) for c in model.topology}
    drivetrain = _drivetrain(model, names, symbols, components)
    linear = _linear(model, names, components)
    renamed = [f"{old} as {new}" for old, new in names.renamed]
    lines = [
        f"// Modelica package of {source}",
        f"// exported by Gearspace {version} for the Modelica Standard Library {MSL_VERSION}.",
        f"// {DRIVETRAIN}: the drivetrain from Modelica.Mechanics.Rotational components (the same topology);",
        f"// {LINEAR}: its linear model q' = A q + B u, y = C q + D u as Modelica.Blocks.Continuous.StateSpace.",
        "// Inputs u_<id> (torques, N.m), outputs y_<id> (speeds in rad/s, torsions in rad).",
    ]
    if renamed:
        lines.append("// Renamed (not valid or reserved Modelica names): " + ", ".join(renamed) + ".")
    lines += [
        f"package {package} {_string(one_line(model.topology.name) or 'Gearspace model')}",
        *_indented([*drivetrain, "", *linear, "", *_constraint_model()]),
        "",
        f'  annotation(uses(Modelica(version = "{MSL_VERSION}")));',
        f"end {package};",
    ]
    return "\n".join(lines) + "\n"


def _drivetrain(model: Model, names: ModelicaNames, symbols: dict[str, str], ids: dict[str, str]) -> list[str]:
    topology = model.topology
    units: dict[str, set[str]] = {}
    uses: dict[str, list[str]] = {}
    for c in topology:
        for field, p in c.parameters().items():
            if p.symbol is not None:
                units.setdefault(p.symbol, set()).add(UNITS.get((c.type, field), "Real"))
                uses.setdefault(p.symbol, []).append(f"{field.replace('/', ' ')} of {c.id}")

    def value(p: Parameter | None) -> str:
        assert p is not None, "the parser requires the teeth of every connected member"
        return symbols[p.symbol] if p.symbol is not None else _number(p.value)

    def flange(shaft: str) -> str:
        return f"{ids[shaft]}.flange_a"

    decls: list[str] = []
    eqs: list[str] = []
    inputs = {u.id: names.take("u_" + u.id) for u in model.inputs}
    outputs = {y.id: names.take("y_" + y.id) for y in model.outputs}
    fixed: str | None = None
    for c in topology:
        name, label = ids[c.id], _description(c.label)
        if isinstance(c, RigidShaft):
            decls.append(f"  {ROT}.Components.Inertia {name}(J = {value(c.inertia)}){label};")
            if c.damping.symbol is not None or c.damping.value != 0:
                if fixed is None:
                    fixed = names.take("fixed")
                damper = names.take(f"{name}_damping")
                decls.append(
                    f'  {ROT}.Components.Damper {damper}(d = {value(c.damping)}) "damping of {c.id} to ground";'
                )
                eqs += [
                    f"  connect({flange(c.id)}, {damper}.flange_a);",
                    f"  connect({damper}.flange_b, {fixed}.flange);",
                ]
        elif isinstance(c, FlexibleShaft):
            decls.append(
                f"  {ROT}.Components.SpringDamper {name}(c = {value(c.stiffness)}, d = {value(c.damping)}){label};"
            )
            eqs += [f"  connect({ids[c.a]}.flange_b, {name}.flange_a);", f"  connect({name}.flange_b, {flange(c.b)});"]
        elif isinstance(c, Ground):
            decls.append(f"  {ROT}.Components.Fixed {name}{label};")
            eqs.append(f"  connect({name}.flange, {flange(c.shaft)});")
        elif isinstance(c, SpurGear):
            ratio = f"-{value(c.teeth_secondary)}/{value(c.teeth_primary)}"
            decls.append(f"  {ROT}.Components.IdealGear {name}(ratio = {ratio}){label};")
            eqs += [
                f"  connect({flange(c.primary)}, {name}.flange_a);",
                f"  connect({name}.flange_b, {flange(c.secondary)});",
            ]
        elif isinstance(c, PlanetaryGear):
            d, e = _planetary(c, name, label, value, flange)
            decls += d
            eqs += e
        elif isinstance(c, Clutch):
            if c.engaged:
                eqs += [f"  // clutch {c.id}: engaged, a rigid connection", f"  connect({flange(c.a)}, {flange(c.b)});"]
            else:
                decls.append(
                    f"  {ROT}.Sources.Torque {name}(useSupport = true)"
                    + _description(f"slipping clutch: its torque +1 on {c.a}, -1 on {c.b}" + _suffix(c.label))
                    + ";"
                )
                eqs += [
                    f"  connect({inputs[c.id]}, {name}.tau);",
                    f"  connect({name}.flange, {flange(c.a)});",
                    f"  connect({name}.support, {flange(c.b)});",
                ]
        elif isinstance(c, TorqueInput):
            decls.append(f"  {ROT}.Sources.Torque {name}(useSupport = false){label};")
            eqs += [f"  connect({inputs[c.id]}, {name}.tau);", f"  connect({name}.flange, {flange(c.shaft)});"]
        elif isinstance(c, SpeedSensor):
            decls.append(f"  {ROT}.Sensors.SpeedSensor {name}{label};")
            eqs += [f"  connect({name}.flange, {flange(c.shaft)});", f"  connect({name}.w, {outputs[c.id]});"]
        elif isinstance(c, TorsionSensor):
            f = topology.by_id(c.flexible_shaft)
            assert isinstance(f, FlexibleShaft)
            decls.append(f"  {ROT}.Sensors.RelAngleSensor {name}{label};")
            eqs += [
                f"  connect({name}.flange_a, {flange(f.b)});",
                f"  connect({name}.flange_b, {flange(f.a)});",
                f"  connect({name}.phi_rel, {outputs[c.id]});",
            ]
    if fixed is not None:
        decls.append(f'  {ROT}.Components.Fixed {fixed} "ground of the shafts\' damping";')
    params = []
    for symbol, v in model.symbols.items():
        kinds = units.get(symbol, {"Real"})
        kind = next(iter(kinds)) if len(kinds) == 1 else "Real"
        params.append(
            f"  parameter {kind} {symbols[symbol]} = {_number(v)}{_description(', '.join(uses.get(symbol, [])))};"
        )
    signals = [
        *(
            f"  Modelica.Blocks.Interfaces.RealInput {inputs[u.id]} {_string(_signal(u.id, u.kind))};"
            for u in model.inputs
        ),
        *(
            f"  Modelica.Blocks.Interfaces.RealOutput {outputs[y.id]} {_string(_signal(y.id, y.kind, y.target))};"
            for y in model.outputs
        ),
    ]
    return [
        f"model {DRIVETRAIN} {_string('The drivetrain from Modelica.Mechanics.Rotational components')}",
        *params,
        *decls,
        *signals,
        "equation",
        *eqs,
        f"end {DRIVETRAIN};",
    ]


def _planetary(
    c: PlanetaryGear, name: str, label: str, z: Callable[[Parameter | None], str], at: Callable[[str], str]
) -> tuple[list[str], list[str]]:
    members = c.members()
    present = {m for m, _ in members}
    if c.n_planets == 1 and present == {"sun", "ring", "carrier"}:
        ratio = f"{z(c.teeth_ring)}/{z(c.teeth_sun)}"
        return [f"  {ROT}.Components.IdealPlanetary {name}(ratio = {ratio}){label};"], [
            f"  connect({name}.sun, {at(c.sun or '')});",
            f"  connect({name}.ring, {at(c.ring or '')});",
            f"  connect({name}.carrier, {at(c.carrier or '')});",
        ]
    if len(members) < 2:
        return [], [f"  // planetary set {c.id}: {len(members)} member connected, no constraint (left out)"]
    rows: list[list[str]] = []
    for member, _ in members:
        if member == "carrier":
            rows.append(["1", "0"])
        elif member == "sun":
            rows.append(["1", f"-1/{z(c.teeth_sun)}"])
        elif member == "ring":
            rows.append(["1", f"{'' if c.n_planets % 2 == 1 else '-'}1/{z(c.teeth_ring)}"])
        else:
            i = int(member.split("/")[1])
            rows.append(["0", f"{'' if i % 2 == 0 else '-'}1/{z(c.teeth_planets[i])}"])
    if all(row[0] == "0" for row in rows):  # only planets: one degree of freedom (the tooth angle)
        rows = [[row[1]] for row in rows]
    order = ", ".join(f"{m} ({shaft})" for m, shaft in members)
    decl = (
        f"  {CONSTRAINT} {name}(n = {len(rows)}, r = {len(rows[0])}, G = {_matrix(rows)})"
        + _description(f"planetary set, flanges: {order}" + _suffix(c.label))
        + ";"
    )
    return [decl], [f"  connect({name}.flange[{k + 1}], {at(shaft)});" for k, (_, shaft) in enumerate(members)]


def _constraint_model() -> list[str]:
    return [
        f"model {CONSTRAINT} {_string('A massless ideal gear set: flange angles phi = G v, and transpose(G) tau = 0')}",
        '  parameter Integer n "number of flanges";',
        '  parameter Integer r "degrees of freedom of the set";',
        '  parameter Real G[n, r] "flange angle per internal coordinate";',
        f'  {ROT}.Interfaces.Flange_a flange[n] "the connected members";',
        f'  {SI}.Angle v[r] "internal coordinates: the carrier angle and the first planet set\'s tooth angle";',
        "equation",
        "  for i in 1:n loop",
        "    flange[i].phi = sum(G[i, j] * v[j] for j in 1:r);",
        "  end for;",
        "  for j in 1:r loop",
        "    0 = sum(G[i, j] * flange[i].tau for i in 1:n);",
        "  end for;",
        f"end {CONSTRAINT};",
    ]


def _linear(model: Model, names: ModelicaNames, ids: dict[str, str]) -> list[str]:
    local = ModelicaNames(RESERVED | {"stateSpace"})
    inputs = [local.take("u_" + u.id) for u in model.inputs]
    outputs = [local.take("y_" + y.id) for y in model.outputs]
    mats = {name: float_matrix(model[name]) for name in SYSTEM_MATRICES}
    args = ", ".join(f"{name} = {_numeric(mats[name])}" for name in SYSTEM_MATRICES)
    lines = [
        f"model {LINEAR} {_string('The linear model: q = ' + ', '.join(model.coordinates))}",
        f"  // q: {', '.join(model.coordinates) or '(none)'}",
        f"  Modelica.Blocks.Continuous.StateSpace stateSpace({args});",
        *(f"  Modelica.Blocks.Interfaces.RealInput {n} {_string(u.id)};" for n, u in zip(inputs, model.inputs)),
        *(f"  Modelica.Blocks.Interfaces.RealOutput {n} {_string(y.id)};" for n, y in zip(outputs, model.outputs)),
        "equation",
        *(f"  connect({n}, stateSpace.u[{k + 1}]);" for k, n in enumerate(inputs)),
        *(f"  connect(stateSpace.y[{k + 1}], {n});" for k, n in enumerate(outputs)),
        f"end {LINEAR};",
    ]
    return lines


def _indented(lines: Sequence[str]) -> list[str]:
    return [f"  {line}" if line else line for line in lines]


def _numeric(matrix: np.ndarray) -> str:
    rows, cols = matrix.shape
    if rows == 0 or cols == 0:
        return f"fill(0.0, {rows}, {cols})"
    return _matrix([[MODELICA_NUMBERS.float(x) for x in row] for row in matrix])


def _matrix(rows: Sequence[Sequence[str]]) -> str:
    return "[" + "; ".join(", ".join(row) for row in rows) + "]"


def _number(value: sympy.Rational | None) -> str:
    assert value is not None, "require_values checked every symbol's value"
    return MODELICA_NUMBERS.rational(value)


def _signal(id: str, kind: str, target: str | None = None) -> str:
    return f"{kind} {id}" + (f" of {target}" if target else "")


def _suffix(label: str | None) -> str:
    return f" ({one_line(label)})" if label else ""


def _description(text: str | None) -> str:
    return f" {_string(one_line(text))}" if text else ""


def _string(text: str) -> str:
    """A Modelica string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
