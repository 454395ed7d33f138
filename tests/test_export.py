"""Exports (issue 12): each one run in its real tool and compared with the model.

python-control scripts run through runpy with python-control installed; MATLAB scripts run in GNU
Octave with its control package (``make test`` installs both Debian packages when missing, so these
tests fail, not skip, without Octave); JSON is the model answer.
"""

from __future__ import annotations

import ast
import copy
import functools
import inspect
import json
import re
import runpy
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import gearspace
from gearspace import __version__
from gearspace.__main__ import main
from gearspace.core import exporters
from gearspace.export import EXPORT_FORMATS, ExportError, MissingValues, export, stem, to_control
from tests.helpers import EXAMPLES, document, flex, gear, ground, load_json, present, shaft, speed_sensor, sym, torque

CASES = ["paper_fig3", "eight_speed_automatic"]
# Other values for build(**values) and for the edited .m script: an inertia, a damping, a stiffness.
OTHER_VALUES: dict[str, dict[str, float]] = {
    "paper_fig3": {"k": 7000.0, "J_1": 0.3, "d_2": 0.004},
    "eight_speed_automatic": {"J_input": 0.07, "d_output": 0.003},
}
MATRICES = ("A", "B", "C", "D")


def example(name: str) -> dict[str, Any]:
    doc: dict[str, Any] = load_json(EXAMPLES / f"{name}.json")
    return doc


def with_values(doc: dict[str, Any], values: dict[str, float]) -> dict[str, Any]:
    """A copy of ``doc`` whose parameters with these symbols have these values."""
    out = copy.deepcopy(doc)
    found: set[str] = set()

    def visit(node: Any) -> None:
        if isinstance(node, dict):
            if node.get("symbol") in values:
                node["value"] = values[node["symbol"]]
                found.add(node["symbol"])
            for value in node.values():
                visit(value)
        elif isinstance(node, list):
            for value in node:
                visit(value)

    visit(out)
    assert found == set(values), found
    return out


def names(model: gearspace.Model, control: bool = False) -> dict[str, list[str]]:
    """The ids; python-control's (``control``): a '.' in an input or output id is '_' there."""

    def signal(name: str) -> str:
        return name.replace(".", "_") if control else name

    return {
        "states": list(model.coordinates),
        "inputs": [signal(u.id) for u in model.inputs],
        "outputs": [signal(y.id) for y in model.outputs],
    }


def assert_matrices(actual: dict[str, np.ndarray], model: gearspace.Model) -> None:
    for name in MATRICES:
        expected = model[name].numeric
        assert expected is not None
        got = np.asarray(actual[name], dtype=float).reshape(expected.shape)
        atol = 1e-12 * max(1.0, float(np.abs(expected).max(initial=0.0)))
        assert np.allclose(got, expected, rtol=1e-12, atol=atol), (name, got, expected)


def assert_poles(actual: Any, model: gearspace.Model) -> None:
    """The same multiset of eigenvalues as eig(A), each matched to its nearest."""
    expected = list(np.linalg.eigvals(np.asarray(model.A)))
    got = list(np.asarray(actual, dtype=complex))
    assert len(got) == len(expected)
    tol = 1e-9 * max(1.0, max(abs(p) for p in expected))
    for p in expected:
        nearest = min(range(len(got)), key=lambda k: abs(got[k] - p))
        assert abs(got[nearest] - p) <= tol, (p, got)
        got.pop(nearest)


def run_python(text: str, tmp_path: Path) -> dict[str, Any]:
    path = tmp_path / "exported.py"
    path.write_text(text, encoding="utf-8")
    return runpy.run_path(str(path))


def assert_control_system(system: Any, model: gearspace.Model) -> None:
    assert_matrices({name: getattr(system, name) for name in MATRICES}, model)
    expected = names(model, control=True)
    assert (system.state_labels, system.input_labels, system.output_labels) == (
        expected["states"],
        expected["inputs"],
        expected["outputs"],
    )
    assert_poles(system.poles(), model)


# -- python-control ---------------------------------------------------------------------------------


@pytest.mark.parametrize("case", CASES)
def test_python_control_script_rebuilds_the_model(case: str, tmp_path: Path) -> None:
    model = gearspace.build_model(example(case))
    out = model.export("python-control")
    assert out.media_type == "text/x-python" and out.file_name == stem(model.topology.name) + ".py"
    assert model.topology.name is not None
    assert model.topology.name in out.text and f"Gearspace {__version__}" in out.text.split("import control")[0]
    namespace = run_python(out.text, tmp_path)
    assert_control_system(namespace["sys_model"], model)
    # every symbol a keyword argument of build, its value the default; build() is sys_model
    build = namespace["build"]
    defaults = {name: p.default for name, p in inspect.signature(build).parameters.items()}
    assert defaults == {name: float(present(value)) for name, value in model.symbols.items()}


@pytest.mark.parametrize("case", CASES)
def test_build_with_other_values_is_the_model_of_those_values(case: str, tmp_path: Path) -> None:
    values = OTHER_VALUES[case]
    namespace = run_python(gearspace.build_model(example(case)).export("python-control").text, tmp_path)
    changed = gearspace.build_model(with_values(example(case), values))
    assert_control_system(namespace["build"](**values), changed)
    assert not np.allclose(np.asarray(changed.A), namespace["sys_model"].A)  # the values do change it


@pytest.mark.parametrize("case", CASES)
def test_to_control(case: str) -> None:
    model = gearspace.build_model(example(case))
    system = model.to_control()
    assert_control_system(system, model)
    assert system.name == stem(model.topology.name)


def test_to_control_without_python_control(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "control", None)  # import control raises ImportError
    with pytest.raises(ImportError, match=r"python-control \(the package 'control'"):
        gearspace.build_model(example("paper_fig3")).to_control()


def test_a_model_without_symbols_is_written_as_numbers(tmp_path: Path) -> None:
    doc = document(
        shaft("a", 0.2, 0.01),
        shaft("b", 1.5, 0),
        gear("g", "a", "b", 13, 41),
        shaft("c", 2, 0.1),
        flex("f", "b", "c", 1e4, 1.5),
        torque("T", "a"),
        speed_sensor("n", "c"),
    )
    model = gearspace.build_model(doc)
    assert not model.symbols
    out = model.export("python-control")
    assert "def build" not in out.text and "sys_model = control.ss(" in out.text
    assert out.file_name == "model.py"  # a document without a name
    assert repr(float(present(model.A.numeric)[0, 0])) in out.text  # repr: round-trips float64
    system = run_python(out.text, tmp_path)["sys_model"]
    for name in MATRICES:
        assert np.array_equal(getattr(system, name), present(model[name].numeric))  # exactly
    assert_control_system(system, model)


def test_models_built_without_one_part(tmp_path: Path) -> None:
    """symbolic=False: the numbers (no build); numeric=False: build from the symbolic entries."""
    numeric_only = gearspace.build_model(example("paper_fig3"), symbolic=False)
    out = numeric_only.export("python-control")
    assert "def build" not in out.text
    assert_control_system(run_python(out.text, tmp_path)["sys_model"], numeric_only)
    symbolic_only = gearspace.build_model(example("paper_fig3"), numeric=False)
    out = symbolic_only.export("python-control")
    assert "def build" in out.text
    assert_control_system(run_python(out.text, tmp_path)["sys_model"], gearspace.build_model(example("paper_fig3")))
    with pytest.raises(ValueError, match="numeric=False"):
        symbolic_only.to_control()


def reserved_names_document() -> dict[str, Any]:
    """Symbols named like what the scripts use (np, A, ss, end, control, build); Python keywords are refused by the
    parser (tests/test_diagnostics.py), so the Python script's keyword renaming is not reached from a document."""
    return document(
        shaft("a", sym("np", 0.2), sym("A", 0.01)),
        shaft("b", sym("ss", 1.5), sym("end", 0.3)),
        gear("g", "a", "b", sym("control", 13), sym("build", 41)),
        shaft("c", sym("sys_model", 2), 0.1),
        flex("f", "b", "c", sym("D", 1e4), sym("zeros", 1.5)),
        torque("T.in", "a"),
        speed_sensor("n-out", "c"),
        name="Reserved's names: A, ss & np",
    )


def test_reserved_symbol_names_are_renamed_in_python(tmp_path: Path) -> None:
    model = gearspace.build_model(reserved_names_document())
    out = model.export("python-control")
    assert "np as np_" in out.text and "A as A_" in out.text
    assert "INPUTS = ['T_in']" in out.text and "OUTPUTS = ['n-out']" in out.text
    namespace = run_python(out.text, tmp_path)
    assert_control_system(namespace["sys_model"], model)
    changed = gearspace.build_model(with_values(reserved_names_document(), {"np": 0.4, "D": 2e4}))
    assert_control_system(namespace["build"](np_=0.4, D_=2e4), changed)


# A pole line of the summary: "    -1.3002 +/- 50.489j   8.03824 Hz, damping ratio 0.02574" or "    -0.0125   time ..."
POLE_LINE = re.compile(r"^ {4}(?P<re>\S+)(?: \+/- (?P<im>\S+)j)? {3}(?P<what>.+)$")


def run_script(path: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """The venv's Python (the tests' own, with python-control) on ``args``, in the script's folder."""
    return subprocess.run(
        [sys.executable, *args], cwd=path.parent, capture_output=True, text=True, timeout=120, check=False
    )


@pytest.mark.parametrize("case", CASES)
def test_python_control_script_run_as_a_program_prints_a_summary(case: str, tmp_path: Path) -> None:
    """Issue 18: it printed nothing. States, inputs, outputs by name, then every pole (a pair once)."""
    model = gearspace.build_model(example(case))
    path = tmp_path / "exported.py"
    path.write_text(model.export("python-control").text, encoding="utf-8")
    done = run_script(path, str(path))
    assert done.returncode == 0 and done.stderr == "", done.stderr
    lines = done.stdout.splitlines()
    ids = names(model, control=True)
    n = len(ids["states"])
    assert lines[0] == (
        f"{stem(model.topology.name)}: {n} states, {len(ids['inputs'])} inputs, {len(ids['outputs'])} outputs"
    )
    assert lines[1:4] == [f"  {kind}: {', '.join(ids[kind])}" for kind in ("states", "inputs", "outputs")]
    assert lines[4] == f"  poles (1/s), {n}:"
    shown: list[complex] = []
    for line in lines[5:]:
        match = POLE_LINE.match(line)
        assert match, line
        re_part, im_part = float(match["re"]), float(match["im"] or 0)
        shown += [complex(re_part, im_part), complex(re_part, -im_part)] if match["im"] else [complex(re_part)]
        # a pair's frequency and damping ratio, a real pole's time constant: of the pole printed (6 digits)
        if match["im"]:
            pole = complex(re_part, im_part)
            pair = re.fullmatch(r"(\S+) Hz, damping ratio (\S+)", match["what"])
            assert pair, line
            assert float(pair[1]) == pytest.approx(abs(pole) / (2 * np.pi), rel=1e-5)
            assert float(pair[2]) == pytest.approx(-re_part / abs(pole), rel=1e-3)
        elif re_part != 0:
            tau = re.fullmatch(r"time constant (\S+) s", match["what"])
            assert tau and float(tau[1]) == pytest.approx(-1 / re_part, rel=1e-5)
    # every eigenvalue of A, each to the 6 significant digits printed
    expected = sorted(np.linalg.eigvals(np.asarray(model.A)), key=lambda p: (p.real, p.imag))
    assert len(shown) == len(expected) == n
    for got, want in zip(sorted(shown, key=lambda p: (p.real, p.imag)), expected, strict=True):
        assert abs(got - want) <= 1e-5 * max(abs(want), 1e-300), (got, want)


def test_python_control_script_imported_or_run_by_runpy_prints_nothing(tmp_path: Path) -> None:
    path = tmp_path / "exported.py"
    path.write_text(gearspace.build_model(example("paper_fig3")).export("python-control").text, encoding="utf-8")
    imported = run_script(path, "-c", "import exported; print(exported.sys_model.nstates, end='')")
    assert (imported.returncode, imported.stdout, imported.stderr) == (0, "4", "")
    by_runpy = run_script(path, "-c", f"import runpy; runpy.run_path({str(path)!r})")
    assert (by_runpy.returncode, by_runpy.stdout, by_runpy.stderr) == (0, "", "")
    # print_summary is there to call, on sys_model or another system
    called = run_script(path, "-c", "import exported; exported.print_summary(exported.build(k=7000.0))")
    assert called.stdout.startswith("paper_fig_3_conventional_drivetrain_with_differential: 4 states"), called.stderr


def test_python_control_summary_of_a_model_without_states(tmp_path: Path) -> None:
    model = gearspace.build_model(document(shaft("a", 0.2, 0.1), ground("gnd", "a"), torque("T", "a")), symbolic=False)
    assert model.dof == 0
    path = tmp_path / "locked.py"
    path.write_text(model.export("python-control").text, encoding="utf-8")
    done = run_script(path, str(path))
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[0] == "model: 0 states, 1 inputs, 0 outputs"
    assert "  states: none" in done.stdout and done.stdout.splitlines()[-1] == "  poles: none"


# -- MATLAB / GNU Octave ----------------------------------------------------------------------------

DRIVER = """\
run('{script}');
f = fopen('{result}', 'w');
labels = {{'A', 'B', 'C', 'D'}};
values = {{sys_model.a, sys_model.b, sys_model.c, sys_model.d}};
for k = 1:4
  m = values{{k}};
  fprintf(f, '%s %d %d', labels{{k}}, rows(m), columns(m));
  fprintf(f, ' %.17g', m.');
  fprintf(f, '\\n');
end
p = pole(sys_model);
fprintf(f, 'poles %d', numel(p));
fprintf(f, ' %.17g %.17g', [real(p(:)), imag(p(:))].');
fprintf(f, '\\n');
fprintf(f, 'states %s\\n', strjoin(sys_model.stname(:).', ','));
fprintf(f, 'inputs %s\\n', strjoin(sys_model.inname(:).', ','));
fprintf(f, 'outputs %s\\n', strjoin(sys_model.outname(:).', ','));
fclose(f);
"""


def octave() -> str:
    found = shutil.which("octave-cli") or shutil.which("octave")
    assert found, "GNU Octave is not installed: `make unit` installs it (apt-get install octave octave-control)"
    return found


def run_octave(text: str, tmp_path: Path) -> dict[str, Any]:
    """Run an exported .m script in Octave; what its sys_model holds."""
    script = tmp_path / "exported.m"
    script.write_text(text, encoding="utf-8")
    result = tmp_path / "result.txt"
    driver = tmp_path / "driver.m"
    driver.write_text(DRIVER.format(script=script, result=result), encoding="utf-8")
    done = subprocess.run(
        [octave(), "--no-gui", "--quiet", "--no-init-file", str(driver)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0 and result.exists(), (done.returncode, done.stdout, done.stderr)
    out: dict[str, Any] = {}
    for line in result.read_text(encoding="utf-8").splitlines():
        key, _, rest = line.partition(" ")
        if key in MATRICES:
            r, c, *numbers = rest.split()
            out[key] = np.array([float(x) for x in numbers]).reshape(int(r), int(c))
        elif key == "poles":
            _, *numbers = rest.split()
            pairs = np.array([float(x) for x in numbers]).reshape(-1, 2)
            out[key] = pairs[:, 0] + 1j * pairs[:, 1]
        else:
            out[key] = rest.split(",") if rest else []
    return out


def assert_octave_system(result: dict[str, Any], model: gearspace.Model) -> None:
    assert_matrices(result, model)
    assert_poles(result["poles"], model)
    assert {key: result[key] for key in ("states", "inputs", "outputs")} == names(model)


@pytest.mark.tools  # GNU Octave
@pytest.mark.parametrize("case", CASES)
def test_matlab_script_runs_in_octave(case: str, tmp_path: Path) -> None:
    model = gearspace.build_model(example(case))
    out = model.export("matlab")
    assert out.media_type == "text/x-matlab" and out.file_name == stem(model.topology.name) + ".m"
    assert model.topology.name is not None
    header = out.text.split("if exist")[0]
    assert model.topology.name in header and f"Gearspace {__version__}" in header
    assert "pkg load control" in out.text
    for name, given in model.symbols.items():  # the parameters are variables at the top
        value = float(present(given))
        assert f"\n{name} = {value:g};" in out.text or f"\n{name} = {value!r};" in out.text
    assert_octave_system(run_octave(out.text, tmp_path), model)


@pytest.mark.tools  # GNU Octave
@pytest.mark.parametrize("case", CASES)
def test_matlab_script_with_an_edited_value(case: str, tmp_path: Path) -> None:
    """The user edits a parameter's value at the top of the script and runs it again."""
    model = gearspace.build_model(example(case))
    text = model.export("matlab").text
    values = OTHER_VALUES[case]
    for name, value in values.items():
        line = next(line for line in text.splitlines() if line.startswith(f"{name} = "))
        text = text.replace(f"\n{line}\n", f"\n{name} = {value!r};\n")
    changed = gearspace.build_model(with_values(example(case), values))
    assert_octave_system(run_octave(text, tmp_path), changed)


@pytest.mark.tools  # GNU Octave
def test_matlab_numbers_and_reserved_names_in_octave(tmp_path: Path) -> None:
    model = gearspace.build_model(reserved_names_document())
    out = model.export("matlab")
    assert "ss as ss_" in out.text and "end as end_" in out.text and "\nnp = 0.2;" in out.text
    (tmp_path / "reserved").mkdir()
    assert_octave_system(run_octave(out.text, tmp_path / "reserved"), model)
    plain = gearspace.build_model(document(shaft("a", 0.2, 0.01), torque("T", "a"), speed_sensor("n", "a")))
    text = plain.export("matlab").text
    assert "A = [\n  -0.05\n];" in text
    (tmp_path / "plain").mkdir()
    assert_octave_system(run_octave(text, tmp_path / "plain"), plain)


# -- JSON, errors, command line ---------------------------------------------------------------------


@pytest.mark.parametrize("case", CASES)
def test_json_export_is_the_model_answer(case: str) -> None:
    model = gearspace.build_model(example(case))
    out = model.export("json")
    assert out.media_type == "application/json" and out.file_name.endswith(".json")
    assert json.loads(out.text) == json.loads(json.dumps(model.to_dict(format="dense")))


def test_unknown_format() -> None:
    model = gearspace.build_model(example("paper_fig3"))
    with pytest.raises(
        ValueError, match="Unknown export format 'simulink'; the formats are python-control, matlab, json"
    ):
        model.export("simulink")
    assert EXPORT_FORMATS[:3] == ("python-control", "matlab", "json") and "fmu" in EXPORT_FORMATS


def test_scripts_need_every_value() -> None:
    doc = example("paper_fig3")
    for c in doc["components"]:
        for field in ("inertia", "stiffness"):
            if isinstance(c.get(field), dict) and c[field]["symbol"] in ("J_1", "k"):
                del c[field]["value"]
    model = gearspace.build_model(doc)
    for format in ("python-control", "matlab"):
        with pytest.raises(ValueError, match=r"2 parameters have no value: J_1, k\."):
            model.export(format)
    with pytest.raises(ValueError, match="J_1, k"):
        model.to_control()
    assert json.loads(model.export("json").text)["matrices"]["A"]["numeric"] is None  # JSON: the symbolic model


def test_missing_values_is_one_exception_for_every_format() -> None:
    """Every format that needs the numbers raises MissingValues (an ExportError and a ValueError: the request's
    problem), naming the symbols, with one message shape; the LaTeX document and JSON need no values."""
    doc = example("paper_fig3")
    for c in doc["components"]:
        for field in ("inertia", "stiffness"):
            if isinstance(c.get(field), dict) and c[field]["symbol"] in ("J_1", "k"):
                del c[field]["value"]
    model = gearspace.build_model(doc)
    attempts: dict[str, Callable[[], object]] = {
        name: functools.partial(model.export, name) for name in ("python-control", "matlab", "fmu", "modelica")
    }
    attempts["to_control"] = model.to_control
    for name, attempt in attempts.items():
        with pytest.raises(MissingValues) as raised:
            attempt()
        assert raised.value.missing == ("J_1", "k"), name
        assert isinstance(raised.value, ExportError) and isinstance(raised.value, ValueError)
        assert str(raised.value).endswith(", and 2 parameters have no value: J_1, k. Give them values in the document.")
    for name in ("latex", "json"):
        assert model.export(name).text


def test_model_export_is_what_gearspace_export_registered(monkeypatch: pytest.MonkeyPatch) -> None:
    """Model.export and Model.to_control call the functions gearspace.export registered in the engine (which imports
    nothing of it); without them they say what to import."""
    model = gearspace.build_model(example("paper_fig3"))
    assert model.export("matlab") == export(model, "matlab")
    assert exporters.REGISTERED["to_control"] is to_control
    monkeypatch.delitem(exporters.REGISTERED, "export")
    monkeypatch.delitem(exporters.REGISTERED, "to_control")
    with pytest.raises(RuntimeError, match=r"registered: they are in the package gearspace\.export"):
        model.export("matlab")
    with pytest.raises(RuntimeError, match="import gearspace"):
        model.to_control()
    assert export(model, "json").file_name.endswith(".json")  # gearspace.export itself needs no registry


def test_the_engine_imports_no_export_format() -> None:
    """No module of gearspace.core imports gearspace.export, or anything of the package above it (such as
    gearspace.__version__), not even inside a function or under TYPE_CHECKING."""
    core = Path(gearspace.__file__).parent / "core"
    for path in sorted(core.rglob("*.py")):
        package = ".".join(("gearspace", *path.relative_to(core.parent).parent.parts))
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = package.rsplit(".", node.level - 1)[0] if node.level else ""
                module = ".".join(part for part in (base, node.module) if part)
                targets = [module] if node.module else [f"{module}.{alias.name}" for alias in node.names]
            else:
                continue
            for target in targets:
                inside = target == "gearspace.core" or target.startswith("gearspace.core.")
                assert inside or not (target == "gearspace" or target.startswith("gearspace.")), (path, target)


def test_file_names() -> None:
    assert stem("Paper Fig. 3: conventional drivetrain") == "paper_fig_3_conventional_drivetrain"
    assert stem("8-speed") == "model_8_speed"
    assert stem(None) == stem("") == stem("  ---  ") == stem("ÄÖÜ") == "model"
    assert len(stem("x" * 500)) == 60


def test_cli_writes_the_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source = str(EXAMPLES / "paper_fig3.json")
    model = gearspace.build_model(source)
    target = tmp_path / "paper.m"
    assert main(["export", source, "--format", "matlab", "-o", str(target)]) == 0
    assert target.read_text(encoding="utf-8") == model.export("matlab").text
    assert main(["export", source, "--format", "python-control"]) == 0
    assert capsys.readouterr().out == model.export("python-control").text
    doc = example("paper_fig3")
    del doc["components"][0]["inertia"]["value"]
    missing = tmp_path / "missing.json"
    missing.write_text(json.dumps(doc), encoding="utf-8")
    assert main(["export", str(missing), "--format", "matlab"]) == 1
    assert "J_1" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["export", source, "--format", "simulink"])


def test_a_model_without_inputs_or_outputs_explains_itself_in_octave(tmp_path: Path) -> None:
    # MATLAB's ss takes a system without inputs or outputs; Octave's control package refuses it: the script says
    # so and still leaves A, B, C and D.
    doc = document(shaft("a", 1, 0.1), shaft("b", 2, 0.1), flex("f", "a", "b", 100, 1))
    text = gearspace.build_model(doc, symbolic=False).export("matlab").text
    script = tmp_path / "free_pair.m"
    script.write_text(text, encoding="utf-8")
    driver = f"try\n  run('{script}');\ncatch e\n  disp(e.message);\nend\ndisp(size(A));\n"
    done = subprocess.run(
        [octave(), "--no-gui", "--quiet", "--no-init-file", "--eval", driver],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert "has no inputs and no outputs (sensors)" in done.stdout, (done.stdout, done.stderr)
    assert "3   3" in done.stdout
