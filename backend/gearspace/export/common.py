"""What every export format shares, written once.

The file's name, the document's name on one line, the check that every parameter has a value, numbers as literals
of the target language, unique names, the numeric matrices.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import sympy

from .errors import MissingValues, NotRepresentable

if TYPE_CHECKING:
    from gearspace.core.matrix import LabeledMatrix
    from gearspace.core.model import Model

SYSTEM_MATRICES = ("A", "B", "C", "D")
UNNAMED = "(a document without a name)"


def stem(name: str | None) -> str:
    """A file name (and a system name python-control accepts) from a document's name.

    Parameters
    ----------
    name : str or None
        The document's name.

    Returns
    -------
    str
        Lower case letters, digits and ``_``, starting with a letter, at most 60 characters; ``model`` without a
        name.

    Examples
    --------
    >>> stem("Paper Fig. 3: conventional drivetrain"), stem("8-speed"), stem(None)
    ('paper_fig_3_conventional_drivetrain', 'model_8_speed', 'model')
    """
    text = re.sub(r"[^a-z0-9]+", "_", (name or "").lower()).strip("_")[:60].rstrip("_")
    if not text:
        return "model"
    return text if text[0].isalpha() else f"model_{text}"[:60].rstrip("_")


def one_line(text: str | None) -> str:
    """A text on one line, its runs of white space as one space (for a comment or a description)."""
    return " ".join((text or "").split())


def document_name(model: Model) -> str:
    """The document's name on one line, for the files' headers; ``(a document without a name)`` without one."""
    return one_line(model.topology.name) or UNNAMED


def require_values(model: Model, what: str) -> None:
    """Raise :class:`MissingValues` when a parameter of ``model`` has no value.

    Parameters
    ----------
    model : Model
        The model to write.
    what : str
        Why the format needs the values, the message's first clause (``"The fmu export is a numeric model"``).

    Raises
    ------
    MissingValues
        ``"<what>, and 2 parameters have no value: J_1, k. Give them values in the document."``
    """
    missing = model.missing_values
    if not missing:
        return
    several = len(missing) > 1
    raise MissingValues(
        f"{what}, and {len(missing)} parameter{'s have' if several else ' has'} no value: {', '.join(missing)}. "
        f"Give {'them values' if several else 'it a value'} in the document.",
        missing,
    )


@dataclass(frozen=True)
class NumberSyntax:
    """How a target language writes numbers.

    A float as Python's ``repr`` (the shortest text that round-trips float64) or to ``digits`` significant digits,
    and the language's spellings of NaN and the infinities.

    Attributes
    ----------
    language : str
        The language's name, for the message when it cannot write a value.
    nan, infinity, negative_infinity : str or None
        The spellings; None where the language has none (then such a value raises :class:`NotRepresentable`).
    digits : int or None
        Significant digits (``format(x, ".6g")``); None: ``repr``, exact.
    point : bool
        Whether an integral float needs a decimal point (``1.0``, not ``1``).
    exponent : callable or None
        ``exponent(mantissa, power)``: how ``1.5e-07`` is written (None: as it is).
    """

    language: str
    nan: str | None
    infinity: str | None
    negative_infinity: str | None
    digits: int | None = None
    point: bool = False
    exponent: Callable[[str, int], str] | None = None

    def float(self, x: float) -> str:
        """``x`` as a literal of the language.

        Raises
        ------
        NotRepresentable
            For NaN or an infinity in a language without a spelling for it.

        Examples
        --------
        >>> PYTHON_NUMBERS.float(0.1), C_NUMBERS.float(float("-inf")), MODELICA_NUMBERS.float(2.0)
        ('0.1', '-INFINITY', '2.0')
        """
        x = float(x)  # a numpy scalar's repr names its type
        if not math.isfinite(x):
            spelling = self.nan if math.isnan(x) else self.infinity if x > 0 else self.negative_infinity
            if spelling is None:
                raise NotRepresentable(
                    f"The numeric model has an entry that is not finite; {self.language} has no literal for it."
                )
            return spelling
        text = repr(x) if self.digits is None else f"{x:.{self.digits}g}"
        if self.exponent is not None and "e" in text:
            mantissa, power = text.split("e")
            return self.exponent(mantissa, int(power))
        if self.point and not any(ch in text for ch in ".e"):
            text += ".0"
        return text

    def rational(self, value: sympy.Rational) -> str:
        """A parameter's (exact) value as a literal: an integer as one, otherwise the nearest float."""
        return str(int(value.p)) if value.q == 1 else self.float(float(value))


PYTHON_NUMBERS = NumberSyntax("Python", "float('nan')", "float('inf')", "-float('inf')")
MATLAB_NUMBERS = NumberSyntax("MATLAB", "NaN", "Inf", "-Inf")
C_NUMBERS = NumberSyntax("C", "NAN", "INFINITY", "-INFINITY")
MODELICA_NUMBERS = NumberSyntax("Modelica", None, None, None, point=True)
LATEX_NUMBERS = NumberSyntax(
    "LaTeX",
    r"\text{nan}",
    r"\text{inf}",
    r"\text{-inf}",
    digits=6,
    exponent=lambda mantissa, power: rf"{mantissa} \cdot 10^{{{power}}}",
)


class UniqueNames:
    """Hands out names that are unique among themselves and not reserved.

    A wanted name as it is when it is free, otherwise with trailing ``_`` until it is (cut first where the language
    limits a name's ``length``).

    Parameters
    ----------
    reserved : iterable of str
        Names never handed out (the language's keywords, the names the file uses itself).
    length : int, optional
        The longest name the language takes.

    Attributes
    ----------
    renamed : list of (str, str)
        ``(original, name)`` for every name taken with an ``original`` that it differs from.

    Examples
    --------
    >>> names = UniqueNames({"end"})
    >>> names.take("end", original="end"), names.take("end"), names.take("x"), names.renamed
    ('end_', 'end__', 'x', [('end', 'end_')])
    """

    def __init__(self, reserved: Iterable[str] = (), *, length: int | None = None) -> None:
        self.reserved = frozenset(reserved)
        self.taken: set[str] = set(self.reserved)
        self.length = length
        self.renamed: list[tuple[str, str]] = []

    def claim(self, name: str) -> None:
        """Mark ``name`` as used, as it is (a name the file keeps, so that no renamed one becomes it)."""
        self.taken.add(name)

    def take(self, wanted: str, original: str | None = None) -> str:
        """A free name for ``wanted`` (itself when free), now taken.

        Parameters
        ----------
        wanted : str
            The name the file would like.
        original : str, optional
            The name it stands for (a symbol's, a component's id); the pair is recorded in :attr:`renamed` when the
            name handed out differs from it.

        Returns
        -------
        str
            The name, taken from now on.
        """
        name, k = wanted, 0
        while name in self.taken or (self.length is not None and len(name) > self.length):
            k += 1
            base = wanted if self.length is None else wanted[: max(self.length - k, 0)]
            name = base + "_" * k
        self.taken.add(name)
        if original is not None and name != original:
            self.renamed.append((original, name))
        return name


def float_matrix(matrix: LabeledMatrix) -> np.ndarray:
    """The matrix in float64, from its symbolic entries when the model was built with ``numeric=False``.

    Raises
    ------
    ValueError
        When it has neither numeric entries nor symbolic ones free of symbols.
    """
    if matrix.numeric is not None:
        return np.array(matrix.numeric, dtype=np.float64)
    if matrix.symbolic is None or matrix.symbolic.free_symbols:
        raise ValueError(f"{matrix.name} has no numeric entries: the model was built with numeric=False")
    return np.array(matrix.symbolic.tolist(), dtype=np.float64).reshape(matrix.shape)
