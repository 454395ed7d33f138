r"""The ``latex`` export: a standalone LaTeX document (``article``, ``amsmath``) of a model.

It holds the drivetrain's name and description, a table of its parameters (every symbol with its
value and unit, then the components' constant parameters), the coordinates (the states x, the
generalized coordinates q, the inputs u and the outputs y), the definitions ``\Delta_k`` of the
compact form, and every matrix of the method (:data:`gearspace.core.model.MATRIX_NAMES`) in the compact
symbolic form (the numbers, to six digits, for a model built with ``symbolic=False``). A matrix wider
than the text is scaled down to the text width (``\resizebox``), so large transmissions compile too.
It compiles with pdfLaTeX (packages from ``texlive-latex-base`` and ``texlive-latex-recommended``:
``inputenc``, ``fontenc``, ``lmodern``, ``geometry``, ``amsmath``, ``graphicx``, ``longtable``). Text from
the document is escaped; characters pdfLaTeX does not know are written as ``[U+XXXX]`` (Greek letters as
math symbols).
"""

from __future__ import annotations

import re
import unicodedata
from typing import TYPE_CHECKING

import sympy

from gearspace.core.component_table import COMPONENTS
from gearspace.version import __version__

from .common import LATEX_NUMBERS, document_name

if TYPE_CHECKING:
    from gearspace.core.matrix import LabeledMatrix
    from gearspace.core.model import Model

MATRIX_TEX = {
    "M_bar": r"\bar{M}",
    "A_bar": r"\bar{A}",
    "B_bar": r"\bar{B}",
    "C_bar": r"\bar{C}",
    "J_f": "J_f",
    "J_x": "J_x",
    "M_q": "M_q",
    "A_q": "A_q",
    "B_q": "B_q",
}
UNIT_TEX = {
    "kg m²": r"kg\,m$^2$",
    "N m s/rad": r"N\,m\,s/rad",
    "N m/rad": r"N\,m/rad",
    "teeth": "teeth",
}
SPECIALS = {
    "\\": r"\textbackslash{}",
    "{": r"\{",
    "}": r"\}",
    "$": r"\$",
    "&": r"\&",
    "#": r"\#",
    "^": r"\textasciicircum{}",
    "_": r"\_",
    "%": r"\%",
    "~": r"\textasciitilde{}",
    "<": r"\textless{}",
    ">": r"\textgreater{}",
    "|": r"\textbar{}",
}
# Beyond Latin-1, what pdfLaTeX's utf8 input with T1/TS1 fonts knows.
KNOWN = set("–—‘’‚“”„…•€†‡‰ŒœŠšŽžŸ−")
PREAMBLE = r"""\documentclass[11pt]{article}
\usepackage[utf8]{inputenc}
\usepackage[T1]{fontenc}
\usepackage{lmodern}
\usepackage[a4paper,margin=2cm]{geometry}
\usepackage{amsmath}
\usepackage{graphicx}
\usepackage{longtable}
\setcounter{MaxMatrixCols}{COLUMNS}
\newsavebox{\gsbox}
% \gsfit{...}: its content at its natural width, or scaled down to the line's width when wider.
\newcommand{\gsfit}[1]{\sbox{\gsbox}{#1}\ifdim\wd\gsbox>\linewidth\resizebox{\linewidth}{!}{\usebox{\gsbox}}\else\usebox{\gsbox}\fi}
\sloppy
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.5em}"""


def escape(text: str | None) -> str:
    """Text (a name, a description, an id) for LaTeX's text mode."""
    out = []
    for ch in text or "":
        if ch in SPECIALS:
            out.append(SPECIALS[ch])
        elif ch == "\n":
            out.append(" ")
        elif ord(ch) < 128 or ("\u00a0" <= ch <= "\u00ff") or ch in KNOWN:
            out.append("$-$" if ch == "−" else ch)
        else:
            out.append(_greek(ch) or f"[U+{ord(ch):04X}]")
    return "".join(out)


_CAPITALS = {"Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega"}


def _greek(ch: str) -> str | None:
    r"""A Greek letter as math (``$\omega$``), the Latin capitals (``A`` for Alpha) as letters."""
    found = re.fullmatch(r"GREEK (SMALL|CAPITAL) LETTER ([A-Z]+)", unicodedata.name(ch, ""))
    if not found:
        return None
    name = {"lamda": "lambda"}.get(found.group(2).lower(), found.group(2).lower())
    if found.group(1) == "SMALL":
        return "o" if name == "omicron" else f"$\\{name}$"
    name = name.capitalize()
    return f"$\\{name}$" if name in _CAPITALS else {"Eta": "H", "Rho": "P", "Chi": "X"}.get(name, name[0])


def document(model: Model) -> str:
    """The document's text (see the module's docstring).

    It needs no values: a symbol without one reads ``(no value)``.
    """
    topology = model.topology
    version = __version__
    title = escape(topology.name) if topology.name else "A drivetrain"
    columns = max([10, *(m.shape[1] for m in model.matrices.values())]) + 1
    lines = [
        f"% State-space model of {document_name(model)}, exported by Gearspace {version} as a LaTeX document.",
        "% Compile with pdflatex (texlive-latex-base and texlive-latex-recommended).",
        PREAMBLE.replace("COLUMNS", str(columns)),
        "",
        r"\begin{document}",
        r"\section*{" + title + "}",
        f"State-space model $\\dot q = A q + B u$, $y = C q + D u$, computed by Gearspace {escape(version)}.",
        "",
    ]
    if topology.description:
        lines += [escape(topology.description), ""]
    lines += _parameters(model)
    lines += _coordinates(model)
    definitions = model.definition_texts()
    if definitions:
        lines += [r"\subsection*{Definitions}", "The compact form of A and B is written over these determinants.", ""]
        for d in definitions:
            lines.append(r"\noindent\gsfit{$\displaystyle " + _symbol(d["name"]) + " = " + d["latex"] + r"$}\par")
            lines.append(f"(coordinates {_ids(d['coordinates'])}; $\\det M_q = {d['determinant_latex']}$)")
            lines.append("")
    lines.append(r"\subsection*{Matrices}")
    for name, matrix in model.matrices.items():
        lines += [
            r"\noindent\gsfit{$\displaystyle " + MATRIX_TEX.get(name, name) + " = " + _matrix(matrix) + r"$}\par",
            r"{\small rows " + _ids(matrix.rows) + "; columns " + _ids(matrix.cols) + "}",
            "",
        ]
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"


def _parameters(model: Model) -> list[str]:
    rows: list[str] = []
    where: dict[str, list[str]] = {}
    units: dict[str, set[str]] = {}
    constants: list[str] = []
    for c in model.topology:
        specs = {p.name: p for p in COMPONENTS[c.type].parameters}
        for field, p in c.parameters().items():
            spec = specs.get(field.split("/")[0])
            unit = UNIT_TEX.get(spec.unit, escape(spec.unit)) if spec else ""
            place = f"{escape(field.replace('/', ' '))} of \\texttt{{{escape(c.id)}}}"
            if p.symbol is not None:
                where.setdefault(p.symbol, []).append(place)
                units.setdefault(p.symbol, set()).add(unit)
            else:
                constants.append(f"--- & {_value(p.value)} & {unit} & {place} \\\\")
    for symbol, value in model.symbols.items():
        unit_set = units.get(symbol, set())
        unit = next(iter(unit_set)) if len(unit_set) == 1 else ""
        rows.append(f"${_symbol(symbol)}$ & {_value(value)} & {unit} & {', '.join(where.get(symbol, []))} \\\\")
    out = [r"\subsection*{Parameters}"]
    if not rows and not constants:
        return [*out, "The drivetrain has no parameters.", ""]
    return [
        *out,
        r"\begin{longtable}{lllp{0.5\linewidth}}",
        r"Symbol & Value & Unit & Where \\ \hline",
        r"\endhead",
        *rows,
        *([r"\hline"] if rows and constants else []),
        *constants,
        r"\end{longtable}",
        "",
    ]


def _coordinates(model: Model) -> list[str]:
    states = ", ".join(f"\\texttt{{{escape(s.id)}}} ({s.kind})" for s in model.states) or "none"
    inputs = ", ".join(f"\\texttt{{{escape(u.id)}}} ({u.kind})" for u in model.inputs) or "none"
    outputs = (
        ", ".join(f"\\texttt{{{escape(y.id)}}} ({y.kind} of \\texttt{{{escape(y.target)}}})" for y in model.outputs)
        or "none"
    )
    return [
        r"\subsection*{Coordinates}",
        r"\begin{description}",
        f"\\item[States $x$] {states}",
        f"\\item[Coordinates $q$] {_ids(model.coordinates)} ({model.dof} degree{'' if model.dof == 1 else 's'} of freedom)",
        f"\\item[Inputs $u$] {inputs}",
        f"\\item[Outputs $y$] {outputs}",
        r"\end{description}",
        "",
    ]


def _matrix(matrix: LabeledMatrix) -> str:
    latex = matrix.latex
    if latex is not None:
        return latex
    rows, cols = matrix.shape
    numeric = matrix.numeric
    if numeric is None or not rows or not cols:
        return r"\left[\begin{matrix}\end{matrix}\right]"
    environment = "matrix" if cols <= 10 else "array"
    spec = "" if cols <= 10 else "{" + "c" * cols + "}"
    body = r"\\".join(" & ".join(LATEX_NUMBERS.float(v) for v in row) for row in numeric.tolist())
    return rf"\left[\begin{{{environment}}}{spec}{body}\end{{{environment}}}\right]"


def _value(value: sympy.Rational | None) -> str:
    if value is None:
        return "(no value)"
    if value.q == 1:
        return str(int(value.p))
    return f"${LATEX_NUMBERS.float(float(value))}$"


def _symbol(name: str) -> str:
    return str(sympy.latex(sympy.Symbol(name)))


def _ids(ids: tuple[str, ...] | list[str]) -> str:
    return ", ".join(f"\\texttt{{{escape(i)}}}" for i in ids) or "none"
