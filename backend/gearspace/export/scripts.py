"""What the two scripts (python-control, MATLAB/Octave) share.

The system's names, whether the script is a function of the parameters, the entries as expressions, the
parameters' names in the script.

Every script leaves the system in a variable ``sys_model`` (states q, inputs u and outputs y named by their ids).
Where the model's parameters are symbols, the script is a function of them; the entries are the expanded symbolic
form (one rational function of the parameters each), so the script needs no definitions; a symbol whose name the
target language reserves (a keyword, a name the script itself uses such as ``A`` or ``ss``) is written with a
trailing ``_`` (the header says so). Without symbols the matrices are numbers, each written with ``repr``
(round-trips float64).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from .common import UniqueNames, stem

if TYPE_CHECKING:
    from gearspace.core.matrix import LabeledMatrix
    from gearspace.core.model import Model

IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def signal_names(ids: Sequence[str]) -> list[str]:
    """Ids as python-control signal names: ``.`` (read as ``system.signal``) as ``_``, made unique with ``_``.

    Examples
    --------
    >>> signal_names(["T.in", "T_in", "n"])
    ['T_in_', 'T_in', 'n']
    """
    names = UniqueNames()
    for name in ids:
        if "." not in name:
            names.claim(name)
    return [names.take(name.replace(".", "_")) if "." in name else name for name in ids]


def system_names(model: Model) -> dict[str, Any]:
    """The names of the system, as python-control takes them.

    ``states``, ``inputs``, ``outputs`` (:func:`signal_names` of the ids) and ``name``
    (:func:`~gearspace.export.common.stem` of the document's name).
    """
    return {
        "states": list(model.coordinates),
        "inputs": signal_names([u.id for u in model.inputs]),
        "outputs": signal_names([y.id for y in model.outputs]),
        "name": stem(model.topology.name),
    }


def is_symbolic(model: Model) -> bool:
    """Whether the script is a function of the parameters: the model has symbols and their entries."""
    return bool(model.symbols) and model.matrices["A"].symbolic_entries is not None


def parameter_names(symbols: Iterable[str], reserved: frozenset[str], length: int | None = None) -> dict[str, str]:
    """Each symbol's name in the script: itself, or a free name ending in ``_``.

    Parameters
    ----------
    symbols : iterable of str
        The model's symbols.
    reserved : frozenset of str
        The names a symbol cannot have in the script (the language's keywords, the script's own names).
    length : int, optional
        The longest name the language takes.

    Returns
    -------
    dict of str to str
        Each symbol's name in the script: itself unless it is reserved or longer than ``length``.
    """
    names = list(symbols)
    allocator = UniqueNames(reserved, length=length)
    kept = {name for name in names if name not in reserved and (length is None or len(name) <= length)}
    for name in kept:
        allocator.claim(name)
    return {name: name if name in kept else allocator.take(name) for name in names}


def renamed_note(renamed: Mapping[str, str]) -> str | None:
    """``"lambda as lambda_, A as A_"``: the renamed parameters, or None."""
    changed = [f"{old} as {new}" for old, new in renamed.items() if old != new]
    return ", ".join(changed) if changed else None


def substitute(text: str, names: Mapping[str, str]) -> str:
    """``text`` with every identifier in ``names`` replaced by its name there."""
    return IDENTIFIER.sub(lambda m: names.get(m.group(0), m.group(0)), text)


def expressions(matrix: LabeledMatrix) -> list[list[str]]:
    """Every entry in the expanded symbolic form (sympy text: numbers, symbols, + - * / ** and parentheses)."""
    texts = matrix.symbolic_strings("expanded")
    if texts is None:
        raise ValueError(f"{matrix.name} has no symbolic entries")
    return texts
