"""The ``latex`` export (issue 12): every preset's document compiles with pdfLaTeX (``make test`` installs
Debian's texlive-latex-base and texlive-latex-recommended when missing, ``make tex``: these tests fail, not
skip, without it) and holds the parameters, the coordinates, the definitions and every matrix."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

import gearspace
from gearspace import __version__
from gearspace.export import stem
from gearspace.export.latex import escape
from tests.helpers import EXAMPLES, document, load_json, shaft, speed_sensor, sym, torque

PRESETS = sorted(p.stem for p in EXAMPLES.glob("*.json"))


def compile_tex(text: str, tmp_path: Path) -> str:
    """Runs pdflatex (twice, for the long tables) and returns its log; fails on an error."""
    pdflatex = shutil.which("pdflatex")
    assert pdflatex, "pdflatex is missing: make tex installs it (texlive-latex-base, texlive-latex-recommended)"
    (tmp_path / "model.tex").write_text(text, encoding="utf-8")
    for _ in range(2):
        run = subprocess.run(
            [pdflatex, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "model.tex"],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            errors="replace",
            timeout=120,
        )
        assert run.returncode == 0, run.stdout[-3000:]
    assert (tmp_path / "model.pdf").stat().st_size > 1000
    return (tmp_path / "model.log").read_text(encoding="utf-8", errors="replace")


@pytest.mark.tools  # pdfLaTeX
@pytest.mark.parametrize("preset", PRESETS)
def test_every_preset_compiles(preset: str, tmp_path: Path) -> None:
    model = gearspace.build_model(EXAMPLES / f"{preset}.json")
    out = model.export("latex")
    assert out.media_type == "application/x-tex" and out.file_name == stem(model.topology.name) + ".tex"
    log = compile_tex(out.text, tmp_path)
    assert "Rerun" not in log.split("Output written")[-1]
    for line in log.splitlines():  # nothing wider than the page (the matrices are scaled down to fit)
        if line.startswith("Overfull \\hbox"):
            width = float(line.split("(")[1].split("pt")[0])
            assert width < 20, line


@pytest.mark.parametrize("preset", ["paper_fig3", "eight_speed_automatic"])
def test_the_document_holds_the_model(preset: str) -> None:
    model = gearspace.build_model(EXAMPLES / f"{preset}.json")
    text = model.export("latex").text
    assert text.startswith(f"% State-space model of {model.topology.name}, exported by Gearspace {__version__}")
    assert r"\section*{" + escape(model.topology.name) + "}" in text
    assert escape(model.topology.description) in text
    for name, matrix in model.matrices.items():  # every matrix in the compact symbolic form
        assert matrix.latex is not None and matrix.latex in text, name
    for d in model.definition_texts():
        assert d["latex"] in text
    for symbol, value in model.symbols.items():  # one row per symbol with its value
        row = next(line for line in text.splitlines() if line.startswith(f"${gearspace_symbol(symbol)}$ & "))
        assert value is not None
        shown = row.split(" & ")[1].strip("$")
        assert float(shown.replace(r" \cdot 10^{", "e").rstrip("}")) == pytest.approx(float(value), rel=1e-5)
    for item in [*model.coordinates, *(u.id for u in model.inputs), *(y.id for y in model.outputs)]:
        assert r"\texttt{" + escape(item) + "}" in text
    assert r"\item[Coordinates $q$] " + ", ".join(r"\texttt{" + escape(q) + "}" for q in model.coordinates) in text


def gearspace_symbol(name: str) -> str:
    import sympy

    return str(sympy.latex(sympy.Symbol(name)))


def test_units_and_where() -> None:
    text = gearspace.build_model(EXAMPLES / "paper_fig3.json").export("latex").text
    assert r"$J_{1}$ & $0.2$ & kg\,m$^2$ & inertia of \texttt{w1} \\" in text
    assert r"$k$ & 5000 & N\,m/rad & stiffness of \texttt{fs} \\" in text
    assert r"$z_{ip}$ & 13 & teeth & teeth\_primary of \texttt{gear} \\" in text


@pytest.mark.tools  # pdfLaTeX
def test_text_is_escaped(tmp_path: Path) -> None:
    """Every character LaTeX treats specially, and characters pdfLaTeX does not know, in the name, the description
    and the ids: the document still compiles."""
    weird = "50% & $x_1$ {braces} back\\slash ~tilde^ #hash <a|b> ω Ω ² é — ✓ 中"
    doc = document(
        shaft("w_1", sym("J_1", 0.5), 0),
        shaft("w.2-x", 2, sym("d_2")),  # a symbol without a value: the document needs none
        torque("T_in", "w_1"),
        torque("T-2", "w.2-x"),
        speed_sensor("n_1.x", "w_1"),
        name=weird,
        description=weird + "\nsecond line",
    )
    text = gearspace.build_model(doc).export("latex").text
    assert r"50\% \& \$x\_1\$ \{braces\} back\textbackslash{}slash \textasciitilde{}tilde\textasciicircum{}" in text
    assert r"$\omega$ $\Omega$ ² é — [U+2713] [U+4E2D]" in text
    assert r"$d_{2}$ & (no value)" in text
    compile_tex(text, tmp_path)


def test_a_model_without_symbolic_entries(tmp_path: Path) -> None:
    model = gearspace.build_model(load_json(EXAMPLES / "paper_fig3.json"), symbolic=False)
    text = model.export("latex").text
    assert "-2.53887" in text  # A's first entry, to six digits
    compile_tex(text, tmp_path)
