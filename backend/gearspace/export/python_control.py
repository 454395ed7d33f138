"""The ``python-control`` export: a Python script building the ``control.StateSpace`` into ``sys_model``.

And :func:`to_control`, the same system without a script (:meth:`Model.to_control <gearspace.Model.to_control>`).

Where the model's parameters are symbols, the script is a function of them: ``build(J_1=0.2, ...)`` (each symbol a
keyword argument, its value the default) and ``sys_model = build()``; see :mod:`gearspace.export.scripts`.

Run as a program (``python model.py``) the script prints a short summary: the numbers of states, inputs and outputs
with their names, and the poles (each complex pair once, with its frequency and damping ratio; a real pole with its
time constant). Imported, or run with ``runpy.run_path``, it prints nothing (issue 18).
"""

from __future__ import annotations

import json
import keyword
from collections.abc import Sequence
from typing import TYPE_CHECKING

from gearspace.version import __version__

from .common import PYTHON_NUMBERS, SYSTEM_MATRICES, document_name, float_matrix, require_values
from .scripts import expressions, is_symbolic, parameter_names, renamed_note, substitute, system_names

if TYPE_CHECKING:
    import control

    from gearspace.core.model import Model

# Names a parameter may not take in the script: Python's keywords and the names the script uses.
PYTHON_RESERVED = frozenset(keyword.kwlist) | {
    "control",
    "np",
    "float",
    "build",
    "sys_model",
    "STATES",
    "INPUTS",
    "OUTPUTS",
    "NAME",
    "print_summary",
    *SYSTEM_MATRICES,
}

# The summary printed when the script runs as a program (not when it is imported): its names are the
# script's own (``print_summary``, reserved above), and it only reads ``sys_model``, NAME and the labels.
SUMMARY = '''

def print_summary(system=None):
    """Print the numbers of states, inputs and outputs, their names and the poles (1/s) of the system."""
    system = sys_model if system is None else system
    poles = np.linalg.eigvals(np.asarray(system.A, dtype=float)) if system.nstates else np.zeros(0, dtype=complex)
    print(f"{NAME}: {system.nstates} states, {system.ninputs} inputs, {system.noutputs} outputs")
    print("  states: " + (", ".join(system.state_labels) or "none"))
    print("  inputs: " + (", ".join(system.input_labels) or "none"))
    print("  outputs: " + (", ".join(system.output_labels) or "none"))
    print(f"  poles (1/s), {len(poles)}:" if len(poles) else "  poles: none")
    scale = max([1.0, *(abs(p) for p in poles)])
    for p in sorted(poles, key=lambda p: (abs(p), -p.imag)):
        if abs(p.imag) <= 1e-12 * scale:  # a real pole
            tau = "rigid (a free motion)" if abs(p.real) <= 1e-12 * scale else f"time constant {-1 / p.real:.6g} s"
            print(f"    {p.real:.6g}   {tau}")
        elif p.imag > 0:  # a complex pair, once
            hz, zeta = abs(p) / (2 * np.pi), -p.real / abs(p)
            print(f"    {p.real:.6g} +/- {p.imag:.6g}j   {hz:.6g} Hz, damping ratio {zeta:.4g}")


if __name__ == "__main__":
    print_summary()
'''.splitlines()


def to_control(model: Model) -> control.StateSpace:
    """The numeric model as a python-control ``StateSpace``: ``control.ss(A, B, C, D)``, named.

    Its states (q), inputs and outputs are named by their ids (see
    :meth:`Model.to_control <gearspace.Model.to_control>`).

    Parameters
    ----------
    model : Model
        From :func:`~gearspace.build_model`.

    Returns
    -------
    control.StateSpace
        Named like the script's ``sys_model``.

    Raises
    ------
    ImportError
        When python-control (the package ``control``) is not installed.
    MissingValues
        When a symbol has no value (there is no numeric model).
    ValueError
        When the model was built with ``numeric=False`` (and has symbols).
    """
    try:
        import control
    except ImportError:
        raise ImportError(
            "Model.to_control needs python-control (the package 'control': pip install control)"
        ) from None
    require_values(model, "Model.to_control gives the numeric model")
    A, B, C, D = (float_matrix(model[name]) for name in SYSTEM_MATRICES)
    return control.ss(A, B, C, D, **system_names(model))


def script(model: Model) -> str:
    """The Python script (see the module's docstring); :class:`MissingValues` for symbols without a value."""
    require_values(model, "The python-control export is a script that computes the numeric model")
    names = system_names(model)
    source = document_name(model)
    symbolic = is_symbolic(model)
    lines = [
        f'"""State-space model of {_docstring(source)}, exported by Gearspace {__version__} for python-control.',
        "",
        "q' = A q + B u, y = C q + D u (q: the generalized coordinates, shaft speeds and torsions; u: the torque",
        "inputs; y: the sensors). Run it, or runpy.run_path it: it leaves the control.StateSpace in sys_model.",
    ]
    if any("." in u.id for u in model.inputs) or any("." in y.id for y in model.outputs):
        lines.append("Input and output ids with '.' (not allowed in python-control signal names) are written with '_'.")
    renamed: dict[str, str] = {}
    if symbolic:
        renamed = parameter_names(model.symbols, PYTHON_RESERVED)
        lines += [
            "build(**parameters) builds the system at other parameter values (defaults: the document's).",
        ]
        note = renamed_note(renamed)
        if note:
            lines.append("Parameters renamed (reserved names in this script): " + note + ".")
    lines += [
        '"""',
        "",
        f"# Exported by Gearspace {__version__} from the document {json.dumps(source, ensure_ascii=False)}",
        "import control",
        "import numpy as np",
        "",
        f"NAME = {names['name']!r}",
        f"STATES = {names['states']!r}",
        f"INPUTS = {names['inputs']!r}",
        f"OUTPUTS = {names['outputs']!r}",
        "",
    ]
    call = "control.ss(A, B, C, D, states=STATES, inputs=INPUTS, outputs=OUTPUTS, name=NAME)"
    if symbolic:
        lines += [
            "",
            "def build(",
            *(f"    {renamed[s]}={PYTHON_NUMBERS.rational(v)}," for s, v in model.symbols.items() if v is not None),
            "):",
            '    """The state-space model at these parameter values."""',
        ]
        for name in SYSTEM_MATRICES:
            matrix = model[name]
            rows = [[substitute(t, renamed) for t in row] for row in expressions(matrix)]
            lines += _matrix(name, rows, matrix.shape, "    ")
        lines += [f"    return {call}", "", "", "sys_model = build()"]
    else:
        for name in SYSTEM_MATRICES:
            matrix = model[name]
            rows = [[PYTHON_NUMBERS.float(x) for x in row] for row in float_matrix(matrix)]
            lines += _matrix(name, rows, matrix.shape, "")
        lines += [f"sys_model = {call}"]
    lines += SUMMARY
    return "\n".join(lines) + "\n"


def _matrix(name: str, rows: Sequence[Sequence[str]], shape: tuple[int, int], indent: str) -> list[str]:
    if not rows:
        return [f"{indent}{name} = np.zeros({shape})"]
    body = [f"{indent}    [{', '.join(row)}]," for row in rows]
    return [f"{indent}{name} = np.array(", f"{indent}  [", *body, f"{indent}  ], dtype=float).reshape{shape}"]


def _docstring(text: str) -> str:
    return text.replace("\\", "\\\\").replace('"""', '\\"\\"\\"')
