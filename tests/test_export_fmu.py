"""The ``fmu`` export (issue 12): an FMI 2.0 Model Exchange FMU of the linear model, checked by FMPy.

For the paper's example and the 8-speed preset: FMPy's own checks of the FMU (``validate_fmu``, the schema and
the structure of ``modelDescription.xml``) find nothing; the names of the states, inputs, outputs and parameters
survive; and the FMU, simulated by FMPy (Model Exchange, CVode at relative tolerance 1e-10), gives the step
response of its first input that scipy computes from the same matrices (``scipy.signal.lsim``: the matrix
exponential, exact for a constant input).

Tolerance: 1e-5 of each output's largest magnitude on the interval. Measured, CVode stays within 1e-6 of it (the
paper example's lightly damped 50 rad/s mode is the worst, about 9e-7); a wrong entry, a wrong sign or two mixed up
variables give errors of the order of the response itself. The tunable parameters are checked the same way: the
FMU with J_1 set differently equals the model built with that value.
"""

from __future__ import annotations

import json
import subprocess
import time
import xml.etree.ElementTree as ET
import zipfile
from io import BytesIO
from pathlib import Path
from typing import Any

import fmpy  # FMPy (requirements-dev.lock): not skipped when missing, the check must run
import fmpy.validation
import numpy as np
import pytest
import scipy.signal
from fmpy.validation import validate_fmu

import gearspace
from gearspace.__main__ import main
from gearspace.export import CompileFailed, CompilerTimedOut, CompilerUnavailable, ExportError
from gearspace.export import fmu as fmu_export
from gearspace.export.fmu import compiler
from tests.api.support import example
from tests.helpers import present

PRESETS = ["paper_fig3", "eight_speed_automatic"]
T_END = 2.0
POINTS = 401
RTOL = 1e-5


def write_fmu(tmp_path: Path, doc: dict[str, Any]) -> tuple[gearspace.Model, Path]:
    model = gearspace.build_model(doc)
    out = model.export("fmu")
    assert out.binary and out.text == "" and out.data is not None
    path = tmp_path / out.file_name
    path.write_bytes(out.content)
    return model, path


def description(path: Path) -> ET.Element:
    with zipfile.ZipFile(path) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


def step_of_fmu(path: Path, model: gearspace.Model, start_values: dict[str, float] | None = None) -> np.ndarray:
    """FMPy's simulation of the FMU: a unit step on the first input from t = 0, the others 0."""
    names = [u.id for u in model.inputs]
    signals = np.array(
        [
            (0.0, *[1.0 if k == 0 else 0.0 for k in range(len(names))]),
            (T_END, *[1.0 if k == 0 else 0.0 for k in range(len(names))]),
        ],
        dtype=[("time", np.float64), *[(name, np.float64) for name in names]],
    )
    result = fmpy.simulate_fmu(
        str(path),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        stop_time=T_END,
        output_interval=T_END / (POINTS - 1),
        input=signals,
        output=[y.id for y in model.outputs],
        start_values=start_values or {},
    )
    assert np.allclose(result["time"], np.linspace(0.0, T_END, POINTS), rtol=0, atol=1e-12)
    return np.column_stack([result[y.id] for y in model.outputs])


def step_of_scipy(model: gearspace.Model) -> np.ndarray:
    A, B, C, D = (np.array(model[name].numeric, dtype=np.float64) for name in "ABCD")
    u = np.zeros((POINTS, B.shape[1]))
    u[:, 0] = 1.0
    _, y, _ = scipy.signal.lsim(scipy.signal.StateSpace(A, B, C, D), u, np.linspace(0.0, T_END, POINTS))
    return np.asarray(y).reshape(POINTS, -1)


def assert_same_response(fmu: np.ndarray, reference: np.ndarray) -> None:
    scale = np.max(np.abs(reference), axis=0)
    assert np.all(scale > 0)
    error = np.max(np.abs(fmu - reference), axis=0)
    assert np.all(error <= RTOL * scale), (error / scale).tolist()


@pytest.mark.parametrize("preset", PRESETS)
def test_fmpy_s_checks_pass(tmp_path: Path, preset: str) -> None:
    _, path = write_fmu(tmp_path, example(preset))
    assert validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path), validate=True)
    assert md.fmiVersion == "2.0" and md.modelExchange is not None and md.coSimulation is None
    assert md.generationTool == f"Gearspace {gearspace.__version__}"
    with zipfile.ZipFile(path) as archive:
        files = set(archive.namelist())
    identifier = md.modelExchange.modelIdentifier
    assert {f"binaries/linux64/{identifier}.so", f"sources/{identifier}.c", "modelDescription.xml"} <= files
    assert fmpy.fmi2.FMU2Model is not None and md.numberOfEventIndicators == 0


@pytest.mark.parametrize("preset", PRESETS)
def test_names_survive(tmp_path: Path, preset: str) -> None:
    model, path = write_fmu(tmp_path, example(preset))
    md = fmpy.read_model_description(str(path))
    by = {c: [v.name for v in md.modelVariables if v.causality == c] for c in ("input", "output", "parameter")}
    assert by["input"] == [u.id for u in model.inputs]
    assert by["output"] == [y.id for y in model.outputs]
    assert by["parameter"] == list(model.symbols)  # the symbols as tunable parameters, the document's values
    starts = {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"}
    assert starts == {s: float(present(v)) for s, v in model.symbols.items()}
    assert [d.variable.derivative.name for d in md.derivatives] == list(model.coordinates)  # der(q) of the state q
    assert [d.variable.name for d in md.derivatives] == [f"der({q})" for q in model.coordinates]
    assert [o.variable.name for o in md.outputs] == [y.id for y in model.outputs]
    assert model.topology.name and model.topology.name in (md.description or "")
    root = description(path)
    assert root.get("modelName") == model.topology.name
    initial = [int(u.get("index", 0)) for u in root.iterfind("ModelStructure/InitialUnknowns/Unknown")]
    assert initial == sorted(initial) and len(initial) == len(model.outputs) + len(model.coordinates)


@pytest.mark.parametrize("preset", PRESETS)
def test_the_simulated_fmu_is_scipy_s_step_response(tmp_path: Path, preset: str) -> None:
    model, path = write_fmu(tmp_path, example(preset))
    assert_same_response(step_of_fmu(path, model), step_of_scipy(model))


def test_parameters_are_tunable(tmp_path: Path) -> None:
    """J_1 set in the FMU (a start value) is J_1 changed in the document."""
    _, path = write_fmu(tmp_path, example("paper_fig3"))
    doc = example("paper_fig3")
    w1 = next(c for c in doc["components"] if c["id"] == "w1")
    w1["inertia"]["value"] = 0.35
    changed = gearspace.build_model(doc)
    response = step_of_fmu(path, changed, {"J_1": 0.35})
    assert_same_response(response, step_of_scipy(changed))
    assert not np.allclose(response, step_of_scipy(gearspace.build_model(example("paper_fig3"))), rtol=1e-3)


def test_numeric_model_has_constant_matrices(tmp_path: Path) -> None:
    """Built with symbolic=False, the matrices are constants: no parameters, the symbols named in the description."""
    model = gearspace.build_model(example("paper_fig3"), symbolic=False)
    path = tmp_path / "numeric.fmu"
    path.write_bytes(model.export("fmu").content)
    assert validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path), validate=True)
    assert [v for v in md.modelVariables if v.causality == "parameter"] == []
    assert "J_1 = 0.2" in (md.description or "")
    assert_same_response(step_of_fmu(path, model), step_of_scipy(model))


def test_the_fmu_needs_every_value() -> None:
    doc = example("paper_fig3")
    for c in doc["components"]:
        for field in ("inertia", "stiffness"):
            if isinstance(c.get(field), dict) and c[field]["symbol"] in ("J_1", "k"):
                del c[field]["value"]
    with pytest.raises(
        ValueError, match=r"The fmu export is a numeric model, and 2 parameters have no value: J_1, k\."
    ):
        gearspace.build_model(doc).export("fmu")


def test_without_a_c_compiler(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(CompilerUnavailable, match="no C compiler"):
        compiler()
    with pytest.raises(CompilerUnavailable, match="cannot build FMUs"):
        gearspace.build_model(example("paper_fig3")).export("fmu")


def fake_compiler(tmp_path: Path, text: str) -> Path:
    """An executable ``cc`` in ``tmp_path`` with this text."""
    path = tmp_path / "cc"
    path.write_text(text, encoding="utf-8")
    path.chmod(0o755)
    return path


def test_a_compiler_that_cannot_run_is_unavailable(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """$CC names an executable file that is no program (no #! line, no binary): CompilerUnavailable, not a crash."""
    monkeypatch.setenv("CC", str(fake_compiler(tmp_path, "not a program\n")))
    with pytest.raises(CompilerUnavailable, match="could not be run") as raised:
        gearspace.build_model(example("paper_fig3")).export("fmu")
    assert not isinstance(raised.value, (ValueError, RuntimeError))


def test_a_compiler_past_its_time_is_a_time_out(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """A compiler that runs past COMPILE_TIMEOUT is stopped, with the processes it started (here a sleep that holds
    the pipe, as cc1 would): CompilerTimedOut, said as a time-out, not as a missing compiler."""
    monkeypatch.setenv("CC", str(fake_compiler(tmp_path, "#!/bin/sh\nsleep 60 &\nwait\n")))
    monkeypatch.setattr(fmu_export, "COMPILE_TIMEOUT", 0.5)
    started = time.monotonic()
    with pytest.raises(CompilerTimedOut, match=r"did not build the FMU within 0\.5 s") as raised:
        gearspace.build_model(example("paper_fig3")).export("fmu")
    assert time.monotonic() - started < 20  # the sleep was stopped too, else the pipe stays open for 60 s
    assert isinstance(raised.value, ExportError) and not isinstance(raised.value, CompilerUnavailable)


def test_c_that_does_not_compile_is_a_compile_failure(monkeypatch: pytest.MonkeyPatch) -> None:
    """Generated C the compiler rejects is a bug of Gearspace: CompileFailed with the compiler's message (not a
    missing compiler, not a request problem)."""
    monkeypatch.setattr(fmu_export, "model_header", lambda *args: "#error the model's part is broken\n")
    with pytest.raises(CompileFailed, match="the model's part is broken") as raised:
        gearspace.build_model(example("paper_fig3")).export("fmu")
    assert not isinstance(raised.value, (ValueError, RuntimeError, CompilerUnavailable))
    assert str(raised.value).startswith(f"The C compiler {compiler()} failed to build the FMU:")


def test_the_runtime_is_a_c_file_beside_the_module() -> None:
    """The C that is the same for every model is fmu_runtime.c (package data with the FMI headers); the Python
    writes only the model's part, in place of the runtime's include of it."""
    runtime = fmu_export.RUNTIME.read_text(encoding="utf-8")
    assert runtime.count(fmu_export.MODEL_INCLUDE) == 1 and "fmi2Instantiate" in runtime
    assert {p.name for p in fmu_export.HEADERS.glob("*.h")} == {
        "fmi2Functions.h",
        "fmi2FunctionTypes.h",
        "fmi2TypesPlatform.h",
    }
    model = gearspace.build_model(example("paper_fig3"))
    out = zipfile.ZipFile(BytesIO(model.export("fmu").content))
    source = next(out.read(name).decode() for name in out.namelist() if name.startswith("sources/"))
    assert fmu_export.MODEL_INCLUDE not in source and runtime.split(fmu_export.MODEL_INCLUDE)[1] in source
    assert "#define NX 4" in source and "static void matrices(const fmi2Real *p" in source


def test_the_archive_is_an_fmu(tmp_path: Path) -> None:
    """The zip holds the model description, the shared library (loadable: it exports the FMI 2.0 functions) and the
    source, which compiles on its own against the FMI headers."""
    _, path = write_fmu(tmp_path, example("paper_fig3"))
    md = fmpy.read_model_description(str(path))
    identifier = md.modelExchange.modelIdentifier
    with zipfile.ZipFile(path) as archive:
        source = archive.read(f"sources/{identifier}.c").decode()
        library = archive.read(f"binaries/linux64/{identifier}.so")
    assert "Paper Fig. 3" in source.splitlines()[0] and f"Gearspace {gearspace.__version__}" in source
    symbols = subprocess.run(["nm", "-D", "--defined-only", "-"], input=library, capture_output=True, check=False)
    if symbols.returncode == 0:
        for function in ("fmi2Instantiate", "fmi2GetDerivatives", "fmi2SetContinuousStates", "fmi2GetReal"):
            assert function.encode() in symbols.stdout
    assert zipfile.ZipFile(BytesIO(path.read_bytes())).testzip() is None
    # the source builds against FMPy's copy of the official FMI 2.0 headers (not only the ones Gearspace ships)
    (tmp_path / "model.c").write_text(source, encoding="utf-8")
    headers = Path(fmpy.__file__).parent / "c-code"
    build = [compiler(), "-shared", "-fPIC", "-O2", "-Wall", "-Werror", f"-I{headers}", "-o", str(tmp_path / "m.so")]
    built = subprocess.run([*build, str(tmp_path / "model.c"), "-lm"], capture_output=True, text=True, check=False)
    assert built.returncode == 0, built.stderr


def test_cli_writes_the_fmu(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source = tmp_path / "paper.json"
    source.write_text(json.dumps(example("paper_fig3")), encoding="utf-8")
    assert main(["export", str(source), "--format", "fmu"]) == 1  # a binary file: not to the terminal
    assert "--output" in capsys.readouterr().err
    target = tmp_path / "paper.fmu"
    assert main(["export", str(source), "--format", "fmu", "-o", str(target)]) == 0
    assert validate_fmu(str(target)) == []
    assert compiler()
