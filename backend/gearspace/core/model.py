"""The model: the matrices of the method with their labels, printed forms and summaries."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from os import PathLike
from typing import TYPE_CHECKING, Any

import sympy

from .assembly import Input, Output, State
from .diagnostics import Diagnostic
from .exporters import ExportedFile, export_model, model_to_control
from .gc_pause import cyclic_gc_paused
from .matrix import MATRIX_FORMATS, LabeledMatrix, MatrixFormat
from .printing import (
    SYMBOLIC_FORMS,
    Definition,
    Style,
    Sum,
    SymbolicForm,
    Term,
    Text,
    definition_product_text,
    polynomial_printer,
)
from .topology import Topology

if TYPE_CHECKING:
    import control

MATRIX_NAMES = ("M_bar", "A_bar", "B_bar", "C_bar", "J_f", "J_x", "M_q", "A_q", "B_q", "A", "B", "C", "D")
Source = Topology | Mapping[str, Any] | str | PathLike[str]


@dataclass(frozen=True, repr=False)
class Model:
    """A drivetrain's state-space model ``q' = A q + B u, y = C q + D u`` and how it was made.

    Made by :func:`build_model`. ``matrices`` holds every matrix of the method (Step I:
    ``M_bar, A_bar, B_bar, C_bar, J_f``; Step II: ``J_x, M_q, A_q, B_q, A, B, C, D``), each a
    :class:`LabeledMatrix`, also reachable as an attribute (``model.A``) or an item
    (``model["J_x"]``).

    Attributes
    ----------
    topology : Topology
        The checked topology the model was computed from.
    states : tuple of State
        x, the shaft speeds and torsions, in priority order.
    coordinates : tuple of str
        q, the ids of the states chosen as generalized coordinates.
    inputs : tuple of Input
        u, the torque inputs and the torques of slipping clutches.
    outputs : tuple of Output
        y, the sensors.
    constraints : tuple of str
        The row labels of J_f (a component id, ``id:k`` for the k-th row of a planetary set).
    matrices : mapping of str to LabeledMatrix
        Every matrix, by name (:data:`MATRIX_NAMES`).
    diagnostics : tuple of Diagnostic
        What the computation found: warnings only (errors raise :class:`TopologyError`).
    symbols : mapping of str to sympy.Rational or None
        Every parameter symbol and its value (``None``: no value, so no numeric model).
    definitions : tuple of Definition
        The named determinants (``Delta_1``, ...) the compact form of A and B is written over.

    Examples
    --------
    >>> import gearspace
    >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
    >>> model.coordinates, model.dof
    (('w1', 'w4', 'w5', 'fs'), 4)
    >>> model.A.shape, model["B"].cols
    ((4, 4), ('T_engine', 'T_wheel_L', 'T_wheel_R'))
    """

    topology: Topology
    states: tuple[State, ...]  # x, in priority order
    coordinates: tuple[str, ...]  # q: the ids of the states chosen as generalized coordinates
    inputs: tuple[Input, ...]  # u
    outputs: tuple[Output, ...]  # y
    constraints: tuple[str, ...]  # row labels of J_f
    matrices: Mapping[str, LabeledMatrix]
    diagnostics: tuple[Diagnostic, ...]
    symbols: Mapping[str, sympy.Rational | None]  # every symbol and its value (None: no value)
    definitions: tuple[Definition, ...] = ()  # named denominators of the compact A and B

    def __getitem__(self, name: str) -> LabeledMatrix:
        """The matrix called ``name`` (one of :data:`MATRIX_NAMES`); ``KeyError`` for another name."""
        return self.matrices[name]

    def __getattr__(self, name: str) -> LabeledMatrix:
        if name in MATRIX_NAMES:
            return self.matrices[name]
        raise AttributeError(name)

    @property
    def dof(self) -> int:
        """Mechanical degrees of freedom of the speeds plus the number of torsions: n_q."""
        return len(self.coordinates)

    @property
    def warnings(self) -> list[Diagnostic]:
        """The diagnostics that did not stop the computation (redundant constraints, ...)."""
        return [d for d in self.diagnostics if not d.is_error]

    @property
    def missing_values(self) -> list[str]:
        """The symbols without a value (when there are any, there is no numeric model)."""
        return [name for name, value in self.symbols.items() if value is None]

    def __repr__(self) -> str:
        """A one-screen summary (at most 12 lines); the matrices themselves are ``model.A`` etc."""
        first = next(iter(self.matrices.values()), None)
        forms = [
            form
            for form, present in (
                ("symbolic", first is not None and first.symbolic_entries is not None),
                ("numeric", first is not None and first.exact_entries is not None),
            )
            if present
        ]
        missing = self.missing_values
        symbols = _listed(list(self.symbols))
        if missing:
            symbols += f"; {len(missing)} without a value: {_listed(missing, 40)}"
        elif self.symbols:
            symbols += "; all with values"
        rows: list[tuple[str, str]] = [
            (f"states ({len(self.states)})", _listed([s.id for s in self.states])),
            (f"coordinates ({self.dof})", _listed(self.coordinates)),
            (f"inputs ({len(self.inputs)})", _listed([u.id for u in self.inputs])),
            (f"outputs ({len(self.outputs)})", _listed([y.id for y in self.outputs])),
            (f"constraints ({len(self.constraints)})", _listed(self.constraints)),
            ("dof", str(self.dof)),
            (f"symbols ({len(self.symbols)})", symbols),
        ]
        if self.definitions:
            rows.append((f"definitions ({len(self.definitions)})", _listed([d.name for d in self.definitions])))
        rows.append((f"warnings ({len(self.warnings)})", _listed([d.code.value for d in self.warnings])))
        rows.append(("matrices", " ".join(self.matrices) + f" ({' and '.join(forms) or 'no entries computed'})"))
        width = max(len(label) for label, _ in rows) + 1
        title = "Model" if self.topology.name is None else f"Model({_short(self.topology.name, 90)!r})"
        return "\n".join([title, *(f"  {label + ':':<{width}} {text or '-'}" for label, text in rows)])

    def definition_texts(self, form: SymbolicForm = "compact") -> list[dict[str, Any]]:
        """The definitions the compact form refers to (none for the expanded form).

        Parameters
        ----------
        form : {"compact", "expanded"}
            The symbolic form; ``expanded`` has no definitions.

        Returns
        -------
        list of dict
            Per definition: ``name``, ``symbolic``, ``latex``, ``coordinates``, ``determinant``,
            ``determinant_latex`` and ``description``.

        Raises
        ------
        ValueError
            When ``form`` is not one of the two.

        Examples
        --------
        >>> import gearspace
        >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
        >>> [(d["name"], d["symbolic"], d["coordinates"]) for d in model.definition_texts()][0]
        ('Delta_1', 'J_1*z_is**2 + J_2*z_ip**2', ['w1'])
        """
        if form not in SYMBOLIC_FORMS:
            raise ValueError(f"symbolic_form must be one of {', '.join(SYMBOLIC_FORMS)}, not {form!r}")
        if form != "compact":
            return []
        collect = self.matrices["A"].collect
        out = []
        for d in self.definitions:
            text = d.text(Style(form, collect))
            ids = [self.coordinates[k] for k in d.coordinates]
            det = _determinant_text(d, Style(form, collect))
            out.append(
                {
                    "name": d.name,
                    "symbolic": text.sympy,
                    "latex": text.latex,
                    "coordinates": ids,
                    "determinant": det.sympy,
                    "determinant_latex": det.latex,
                    "description": f"The determinant of M_q over the rigid cluster of {', '.join(ids)} is "
                    f"det M_q = {det.sympy}; the rows of A and B of these coordinates are written over {d.name}.",
                }
            )
        return out

    def to_dict(self, symbolic_form: SymbolicForm = "compact", format: MatrixFormat = "dense") -> dict[str, Any]:
        """Everything as JSON-ready data, as the service's ``POST /api/v1/model`` answers it.

        Parameters
        ----------
        symbolic_form : {"compact", "expanded"}
            How symbolic entries are written: ``compact`` (A and B over the named determinants in
            ``definitions``) or ``expanded`` (every entry one rational function of the parameters).
        format : {"dense", "sparse", "auto"}
            How each matrix's entries are written (:meth:`LabeledMatrix.to_dict`): ``dense`` (lists of
            rows, the default here), ``sparse`` (``{"shape", "entries": [[i, j, value], ...]}``, the
            nonzeros) or ``auto`` (sparse for matrices of more than 10,000 entries; the service's default).

        Returns
        -------
        dict
            ``states``, ``coordinates``, ``inputs``, ``outputs``, ``constraints``, ``dof``,
            ``warnings``, ``symbolic_form``, ``definitions`` and ``matrices`` (each as
            :meth:`LabeledMatrix.to_dict`).

        Raises
        ------
        ValueError
            When ``symbolic_form`` or ``format`` is not one of the above.

        Examples
        --------
        >>> import gearspace, json
        >>> data = gearspace.build_model(gearspace.example("paper_fig3")).to_dict("expanded")
        >>> data["dof"], data["definitions"], len(json.dumps(data)) > 1000
        (4, [], True)
        """
        if format not in MATRIX_FORMATS:
            raise ValueError(f"format must be one of {', '.join(MATRIX_FORMATS)}, not {format!r}")
        with cyclic_gc_paused():  # millions of new lists for a large dense answer (a sparse one: its nonzeros)
            return self._to_dict(symbolic_form, format)

    def export(self, format: str) -> ExportedFile:
        """The model as a file for another tool (python-control, MATLAB/Octave, JSON, FMU, Modelica, LaTeX).

        This is :func:`gearspace.export.export`, which see for the :class:`~gearspace.export.Export` it
        returns and the exceptions (:class:`~gearspace.export.MissingValues` for symbols without a value, ...).

        Parameters
        ----------
        format : str
            One of :data:`gearspace.export.EXPORT_FORMATS`: ``"python-control"``, ``"matlab"``, ``"json"``,
            ``"fmu"``, ``"modelica"`` or ``"latex"``.

        Returns
        -------
        ExportedFile
            The file: its text or bytes, media type and file name.

        Raises
        ------
        RuntimeError
            When no export formats are registered (:mod:`gearspace.export` was not imported).

        Examples
        --------
        >>> import gearspace
        >>> out = gearspace.build_model(gearspace.example("paper_fig3")).export("python-control")
        >>> out.file_name, "sys_model = build()" in out.text
        ('paper_fig_3_conventional_drivetrain_with_differential.py', True)
        """
        return export_model(self, format)  # registered by gearspace.export (core/exporters.py says why)

    def to_control(self) -> control.StateSpace:
        """The numeric model as a python-control ``StateSpace``, its states, inputs and outputs named by their ids.

        ``sys.state_labels`` is :attr:`coordinates`. This is :func:`gearspace.export.to_control`, which see (an
        ImportError without python-control, :class:`~gearspace.export.MissingValues` for symbols without a value).

        Examples
        --------
        >>> import gearspace
        >>> sys = gearspace.build_model(gearspace.example("paper_fig3")).to_control()
        >>> sys.state_labels, sys.input_labels[0]
        (['w1', 'w4', 'w5', 'fs'], 'T_engine')
        """
        return model_to_control(self)

    def _to_dict(self, symbolic_form: SymbolicForm, format: MatrixFormat) -> dict[str, Any]:
        definitions = self.definition_texts(symbolic_form)
        return {
            "states": [{"id": s.id, "kind": s.kind, "label": s.label} for s in self.states],
            "coordinates": list(self.coordinates),
            "inputs": [{"id": u.id, "kind": u.kind, "label": u.label} for u in self.inputs],
            "outputs": [{"id": y.id, "kind": y.kind, "target": y.target, "label": y.label} for y in self.outputs],
            "constraints": list(self.constraints),
            "dof": self.dof,
            "warnings": [d.to_dict() for d in self.warnings],
            "symbolic_form": symbolic_form,
            "definitions": definitions,
            "matrices": {name: m.to_dict(symbolic_form, format) for name, m in self.matrices.items()},
        }


def _listed(items: Sequence[str], width: int = 60) -> str:
    """Items joined by commas, cut with '... (N more)' where the line would pass ``width``."""
    shown: list[str] = []
    used = 0
    for k, item in enumerate(items):
        rest = len(items) - k
        if used + len(item) > width and rest > 1:
            shown.append(f"... ({rest} more)")
            break
        shown.append(item)
        used += len(item) + 2
    return ", ".join(shown)


def _short(text: str, width: int) -> str:
    return text if len(text) <= width else text[: width - 3] + "..."


def _determinant_text(d: Definition, style: Style) -> Text:
    """The definition's text: det M_q = content * name / den."""
    polys = polynomial_printer(d.field.ctx, style)
    return definition_product_text(Sum((Term(d.content),)), (d.name, d.latex), polys.polynomial(d.determinant.den))
