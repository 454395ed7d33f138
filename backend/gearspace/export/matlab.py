"""The ``matlab`` export: an ``.m`` script for MATLAB and GNU Octave that builds the state-space system.

The script builds ``ss(A, B, C, D, 'StateName', ...)`` into ``sys_model``, for MATLAB (Control System Toolbox) and
GNU Octave (control package, loaded by the script).

Where the model's parameters are symbols, they are variables at the top of the script and the matrices expressions
of them (change a value and run the script again); see :mod:`gearspace.export.scripts`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from gearspace.version import __version__

from .common import MATLAB_NUMBERS, SYSTEM_MATRICES, document_name, float_matrix, require_values, stem
from .scripts import expressions, is_symbolic, parameter_names, renamed_note, substitute

if TYPE_CHECKING:
    from gearspace.core.model import Model

# Names a parameter may not take in the script: MATLAB's and Octave's keywords and the names the script uses.
MATLAB_RESERVED = frozenset(
    {
        # MATLAB's iskeyword and Octave's extra keywords
        *[
            "break",
            "case",
            "catch",
            "classdef",
            "continue",
            "else",
            "elseif",
            "end",
            "for",
            "function",
            "global",
            "if",
            "otherwise",
            "parfor",
            "persistent",
            "return",
            "spmd",
            "switch",
            "try",
            "while",
            "do",
            "until",
            "unwind_protect",
            "unwind_protect_cleanup",
            "end_try_catch",
            "endfor",
            "endif",
            "endwhile",
            "endfunction",
            "endswitch",
            "end_unwind_protect",
            "endparfor",
            "endspmd",
            "endclassdef",
            "methods",
            "events",
            "properties",
            "enumeration",
            "arguments",
        ],
        # what the script calls or defines
        *["ss", "exist", "pkg", "zeros", "Inf", "NaN", "sys_model", "ans"],
        *SYSTEM_MATRICES,
    }
)
MATLAB_NAME_LENGTH = 63  # namelengthmax; a symbol may have 64 characters


def script(model: Model) -> str:
    """The ``.m`` script (see the module's docstring); :class:`MissingValues` for symbols without a value."""
    require_values(model, "The matlab export is a script that computes the numeric model")
    source = document_name(model)
    symbolic = is_symbolic(model)
    lines = [
        f"% State-space model of {source}",
        f"% exported by Gearspace {__version__} for MATLAB (Control System Toolbox) and GNU Octave (control package).",
        "% q' = A q + B u, y = C q + D u (q: the generalized coordinates, shaft speeds and torsions; u: the torque",
        "% inputs; y: the sensors). Run it: it leaves the system in sys_model.",
    ]
    renamed: dict[str, str] = {}
    if symbolic:
        renamed = parameter_names(model.symbols, MATLAB_RESERVED, MATLAB_NAME_LENGTH)
        lines.append("% The parameters are the variables below: change a value and run the script again.")
        note = renamed_note(renamed)
        if note:
            lines.append("% Parameters renamed (reserved or too long names): " + note + ".")
    lines += ["", "if exist('OCTAVE_VERSION', 'builtin')", "  pkg load control", "end", ""]
    if symbolic:
        lines += [f"{renamed[s]} = {MATLAB_NUMBERS.rational(v)};" for s, v in model.symbols.items() if v is not None]
        lines.append("")
    for name in SYSTEM_MATRICES:
        matrix = model[name]
        if symbolic:
            rows = [[_expression(substitute(t, renamed)) for t in row] for row in expressions(matrix)]
        else:
            rows = [[MATLAB_NUMBERS.float(x) for x in row] for row in float_matrix(matrix)]
        lines += _matrix(name, rows, matrix.shape)
    if not model.inputs or not model.outputs:
        # MATLAB takes a system without inputs or outputs; Octave's control package (3.4) refuses one in ss.
        missing = " and no ".join(
            what for what, present in (("inputs", model.inputs), ("outputs (sensors)", model.outputs)) if not present
        )
        lines += [
            "",
            "if exist('OCTAVE_VERSION', 'builtin')",
            f"  error(['The drivetrain has no {missing}: the control package of Octave cannot make a system ' ...",
            "    'without inputs or outputs (MATLAB can). A, B, C and D are set; add a torque input and a sensor ' ...",
            "    'to the drawing to get sys_model.']);",
            "end",
        ]
    # MATLAB's signal names may contain '.': the ids as they are
    lines += [
        "",
        "sys_model = ss(A, B, C, D, ...",
        f"  'StateName', {_cell(model.coordinates)}, ...",
        f"  'InputName', {_cell([u.id for u in model.inputs])}, ...",
        f"  'OutputName', {_cell([y.id for y in model.outputs])}, ...",
        f"  'Name', {_string(stem(model.topology.name))});",
    ]
    return "\n".join(lines) + "\n"


def _expression(text: str) -> str:
    """Sympy text as a MATLAB scalar expression: ``^`` for powers, no spaces.

    Without spaces, a binary minus inside ``[...]`` cannot read as a new element.
    """
    return text.replace("**", "^").replace(" ", "")


def _matrix(name: str, rows: Sequence[Sequence[str]], shape: tuple[int, int]) -> list[str]:
    if not rows or not rows[0]:
        return [f"{name} = zeros({shape[0]}, {shape[1]});"]
    return [
        f"{name} = [",
        *(f"  {', '.join(row)}" + (";" if k < len(rows) - 1 else "") for k, row in enumerate(rows)),
        "];",
    ]


def _string(text: str) -> str:
    return "'" + text.replace("'", "''") + "'"


def _cell(items: Sequence[str]) -> str:
    return "{" + ", ".join(_string(s) for s in items) + "}"
