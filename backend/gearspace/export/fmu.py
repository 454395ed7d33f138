"""The ``fmu`` export: an FMI 2.0 Model Exchange FMU of the linear model ``x' = A x + B u, y = C x + D u``.

The C that is the same for every model is ``fmu_runtime.c`` beside this module (the FMI 2.0 Model Exchange API,
and the Co-Simulation functions as stubs answering ``fmi2Error``, so that every function of ``fmi2Functions.h``
exists). :func:`fmu` writes only the model's part, :func:`model_header` (the GUID, the sizes, the parameters'
start values and the C computing A, B, C and D), puts it in place of the runtime's ``#include
"gearspace_model.h"`` (:func:`c_source`: one C file), writes a ``modelDescription.xml``, compiles the C file with
the machine's C compiler (:func:`compiler`; ``-shared -fPIC -O2`` against the official FMI 2.0 headers shipped in
``gearspace/export/fmi2``, 2-clause BSD, Modelica Association) into ``binaries/<platform>/<modelIdentifier>.so``
and zips both with the source under ``sources/``.

The FMU is numeric: every symbol needs a value (else :class:`~gearspace.export.MissingValues` naming them). Where
the model has its symbolic entries, the document's symbols are the FMU's **tunable real parameters**
(``causality="parameter"``, ``variability="tunable"``, their values the start values) and the C code computes A, B,
C and D from them (the symbolic entries, through ``sympy.ccode``) whenever one is set; otherwise (a model built
with ``symbolic=False``, or entries too long to compile) the matrices are numeric constants and the symbols only
named in the description. Variables: the states (the generalized coordinates q, named by their ids, start 0),
their derivatives ``der(q)``, the inputs (``causality="input"``, start 0), the outputs (``causality="output"``)
and the parameters, in this order (value references 0, 1, ...).

The compiler runs as a child process, the only one any export starts. A machine without a C compiler cannot build
an FMU: :class:`~gearspace.export.CompilerUnavailable`; a compiler that runs past :data:`COMPILE_TIMEOUT` is
stopped: :class:`~gearspace.export.CompilerTimedOut`; C that does not compile is a bug of Gearspace:
:class:`~gearspace.export.CompileFailed` with the compiler's messages.
"""

from __future__ import annotations

import functools
import hashlib
import io
import os
import platform
import shutil
import signal
import subprocess
import sys
import tempfile
import uuid
import zipfile
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING
from xml.sax.saxutils import quoteattr

import sympy

from gearspace.version import __version__

from .common import C_NUMBERS, SYSTEM_MATRICES, UniqueNames, document_name, float_matrix, require_values, stem
from .errors import CompileFailed, CompilerTimedOut, CompilerUnavailable

if TYPE_CHECKING:
    from gearspace.core.model import Model

HEADERS = Path(__file__).with_name("fmi2")
RUNTIME = Path(__file__).with_name("fmu_runtime.c")
MODEL_INCLUDE = '#include "gearspace_model.h"'  # the line of the runtime that the model's header replaces
COMPILE_TIMEOUT = 120.0  # seconds the C compiler may take
MAX_SYMBOLIC_C = 2_000_000  # characters of C for the matrices' entries; beyond, the matrices are constants
ZIP_DATE = (2020, 1, 1, 0, 0, 0)  # fixed, so that the same model gives the same archive entries' dates


def compiler() -> str:
    """The C compiler: ``$CC``, else ``cc``, else ``gcc`` on the PATH.

    Raises
    ------
    CompilerUnavailable
        When there is none.
    """
    for name in (os.environ.get("CC"), "cc", "gcc"):
        if name:
            found = shutil.which(name)
            if found:
                return found
    raise CompilerUnavailable(
        "The fmu export compiles C code, and this machine has no C compiler (cc or gcc, or $CC): it cannot build "
        "FMUs. Install one (Debian: apt-get install gcc) or export another format."
    )


def fmu_platform() -> tuple[str, str]:
    """The FMI 2.0 binaries folder and shared-library extension of this machine."""
    bits = "64" if sys.maxsize > 2**32 else "32"
    system = platform.system()
    if system == "Darwin":
        return f"darwin{bits}", ".dylib"
    if system == "Windows":
        return f"win{bits}", ".dll"
    return f"linux{bits}", ".so"


def fmu(model: Model) -> bytes:
    """The FMU (the zip's bytes) of the numeric model; its modelIdentifier is the file name's stem.

    Parameters
    ----------
    model : Model
        The model to export; every symbol needs a value.

    Returns
    -------
    bytes
        The zip: ``modelDescription.xml``, the compiled library under ``binaries/`` and the C under ``sources/``.

    Raises
    ------
    MissingValues
        For a model with symbols without a value.
    CompilerUnavailable, CompilerTimedOut, CompileFailed
        When the C cannot be compiled (see the module's docstring).
    """
    require_values(model, "The fmu export is a numeric model")
    identifier = stem(model.topology.name)
    source = document_name(model)
    names = _variables(model)
    entries = _symbolic_entries(model)
    guid = _guid(model, names, entries)
    c_text = c_source(model, identifier, guid, names, entries)
    xml = _model_description(model, identifier, guid, source, names, tunable=entries is not None)
    folder, extension = fmu_platform()
    binary = compile_c(c_text, identifier, extension)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as archive:
        for path, data in (
            ("modelDescription.xml", xml.encode("utf-8")),
            (f"binaries/{folder}/{identifier}{extension}", binary),
            (f"sources/{identifier}.c", c_text.encode("utf-8")),
        ):
            info = zipfile.ZipInfo(path, ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, data)
    return out.getvalue()


# -- names -------------------------------------------------------------------------------------------


def _variables(model: Model) -> dict[str, list[str]]:
    """The variables' names, unique: states, derivatives, inputs, outputs, parameters (a clash gets ``_``)."""
    names = UniqueNames()
    states = [names.take(q) for q in model.coordinates]
    return {
        "states": states,
        "derivatives": [names.take(f"der({q})") for q in states],
        "inputs": [names.take(u.id) for u in model.inputs],
        "outputs": [names.take(y.id) for y in model.outputs],
        "parameters": [names.take(s) for s in model.symbols],
    }


def _guid(model: Model, names: dict[str, list[str]], entries: dict[str, list[list[str]]] | None) -> str:
    digest = hashlib.sha256()
    digest.update(repr((__version__, model.topology.name, sorted(names.items()), entries)).encode())
    for name in SYSTEM_MATRICES:
        digest.update(float_matrix(model[name]).tobytes())
    digest.update(repr(list(_values(model).values())).encode())
    return "{" + str(uuid.UUID(digest.hexdigest()[:32])) + "}"


def _values(model: Model) -> dict[str, float]:
    """Each symbol's value (:func:`require_values` checked that every symbol has one)."""
    return {symbol: float(value) for symbol, value in model.symbols.items() if value is not None}


# -- C -----------------------------------------------------------------------------------------------


@functools.cache
def runtime_source() -> str:
    """The text of ``fmu_runtime.c``, the C that is the same for every model."""
    return RUNTIME.read_text(encoding="utf-8")


def _symbolic_entries(model: Model) -> dict[str, list[list[str]]] | None:
    """Each matrix's entries as C expressions of ``p[k]`` (the k-th parameter), or None (constants)."""
    if not model.symbols or any(model[name].symbolic is None for name in SYSTEM_MATRICES):
        return None
    replace = {sympy.Symbol(s): sympy.Symbol(f"p[{k}]", real=True) for k, s in enumerate(model.symbols)}
    out: dict[str, list[list[str]]] = {}
    size = 0
    for name in SYSTEM_MATRICES:
        matrix = model[name].symbolic
        assert matrix is not None
        by_name = {s.name: s for s in matrix.free_symbols}
        subs = {by_name[s.name]: v for s, v in replace.items() if s.name in by_name}
        rows = []
        for i in range(matrix.shape[0]):
            row = []
            for j in range(matrix.shape[1]):
                expr = matrix[i, j].xreplace(subs)
                if expr.free_symbols - set(replace.values()):
                    return None  # a symbol the document does not give: no parameter for it
                text = sympy.ccode(expr)
                size += len(text)
                if size > MAX_SYMBOLIC_C:
                    return None
                row.append(text)
            rows.append(row)
        out[name] = rows
    return out


def _c_comment(text: str) -> str:
    return text.replace("*/", "* /")


def c_source(
    model: Model,
    identifier: str,
    guid: str,
    names: dict[str, list[str]],
    entries: dict[str, list[list[str]]] | None,
) -> str:
    """The FMU's one C file: a comment naming the model, then the runtime with the model's header.

    Parameters
    ----------
    model : Model
        The model exported.
    identifier : str
        The FMU's modelIdentifier (the C file's stem).
    guid : str
        The GUID of the FMU, also in ``modelDescription.xml``.
    names : dict of str to list of str
        The variables' names by kind (``states``, ``derivatives``, ``inputs``, ``outputs``, ``parameters``).
    entries : dict of str to list of list of str, or None
        Each matrix's entries as C expressions of the parameters ``p[k]``; None: the matrices are constants.

    Returns
    -------
    str
        The comment, then ``fmu_runtime.c`` with :func:`model_header` in place of its
        ``#include "gearspace_model.h"``.
    """
    lines = [
        f"/* {identifier}.c: FMI 2.0 Model Exchange FMU of the state-space model of {_c_comment(document_name(model))},",
        f"   exported by Gearspace {__version__}. x' = A x + B u, y = C x + D u",
        f"   states x: {_c_comment(', '.join(names['states']))}",
        f"   inputs u: {_c_comment(', '.join(names['inputs']))}",
        f"   outputs y: {_c_comment(', '.join(names['outputs']))}",
    ]
    if entries is not None:
        lines.append(
            "   The matrices are computed from the tunable parameters p: "
            + _c_comment(", ".join(f"p[{k}] = {s}" for k, s in enumerate(names["parameters"])))
            + "."
        )
    elif model.symbols:
        lines.append(
            "   The matrices are constants, at the document's values of its symbols: "
            + _c_comment(", ".join(f"{s} = {v!r}" for s, v in _values(model).items()))
            + "."
        )
    lines.append(
        "   Build: cc -shared -fPIC -O2 -I<FMI 2.0 headers> -o " + identifier + ".so " + identifier + ".c -lm */"
    )
    runtime = runtime_source()
    assert runtime.count(MODEL_INCLUDE) == 1, f"{RUNTIME.name} includes the model's header once"
    header = model_header(model, guid, names, entries)
    return "\n".join(lines) + "\n\n" + runtime.replace(MODEL_INCLUDE, header.rstrip("\n"))


def model_header(
    model: Model, guid: str, names: dict[str, list[str]], entries: dict[str, list[list[str]]] | None
) -> str:
    """The model's part of the C, what the runtime includes as ``gearspace_model.h``.

    It defines ``GUID``, ``NX``, ``NU``, ``NY``, ``NP``, ``P_START`` and ``matrices(p, A, B, C, D)``, which sets the
    nonzero entries. The parameters are those of :func:`c_source`.
    """
    nx, nu, ny = len(names["states"]), len(names["inputs"]), len(names["outputs"])
    npar = len(names["parameters"]) if entries is not None else 0
    lines = [
        "/* gearspace_model.h: the model's part, written by the fmu export */",
        f'#define GUID "{guid}"',
        f"#define NX {nx}",
        f"#define NU {nu}",
        f"#define NY {ny}",
        f"#define NP {npar}",
        "",
    ]
    if npar:
        values = ", ".join(C_NUMBERS.float(v) for v in _values(model).values())
        lines += [f"static const fmi2Real P_START[NP] = {{{values}}};", ""]
    lines += [
        "static void matrices(const fmi2Real *p, fmi2Real A[DIM(NX)][DIM(NX)], fmi2Real B[DIM(NX)][DIM(NU)],",
        "                     fmi2Real C[DIM(NY)][DIM(NX)], fmi2Real D[DIM(NY)][DIM(NU)]) {",
        "    (void)p; (void)A; (void)B; (void)C; (void)D;",
    ]
    for name in SYSTEM_MATRICES:
        if entries is not None:
            rows = entries[name]
        else:
            rows = [[C_NUMBERS.float(x) for x in row] for row in float_matrix(model[name])]
        for i, row in enumerate(rows):
            for j, text in enumerate(row):
                if text not in ("0", "0.0"):
                    lines.append(f"    {name}[{i}][{j}] = {text};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def compile_c(c_text: str, identifier: str, extension: str) -> bytes:
    """The shared library compiled from ``c_text``.

    Parameters
    ----------
    c_text : str
        The C file (:func:`c_source`).
    identifier : str
        The stem of the C file and of the library.
    extension : str
        The library's extension on this machine (:func:`fmu_platform`).

    Returns
    -------
    bytes
        The library.

    Raises
    ------
    CompilerUnavailable
        Without a C compiler, or when it cannot be started.
    CompilerTimedOut
        When it runs past :data:`COMPILE_TIMEOUT` (it is killed, with every process it started).
    CompileFailed
        When it rejects the C (its messages, the last 4,000 characters, in the exception's).
    """
    cc = compiler()
    with tempfile.TemporaryDirectory(prefix="gearspace-fmu-") as tmp:
        src = Path(tmp, f"{identifier}.c")
        src.write_text(c_text, encoding="utf-8")
        lib = Path(tmp, f"{identifier}{extension}")
        command = [cc, "-shared", "-fPIC", "-O2", "-std=c99", f"-I{HEADERS}", "-o", str(lib), str(src), "-lm"]
        returncode, messages = _run(command, cc)
        if returncode != 0:
            raise CompileFailed(f"The C compiler {cc} failed to build the FMU:\n{messages.strip()[-4000:]}")
        return lib.read_bytes()


def _run(command: Sequence[str], cc: str) -> tuple[int, str]:
    """Run the compiler; its exit status and messages.

    In a session of its own, so that a time-out stops the processes it started too (cc1, as), which would
    otherwise keep the pipe open.
    """
    try:
        process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True
        )
    except OSError as exc:
        raise CompilerUnavailable(f"The C compiler {cc} could not be run to build the FMU: {exc}") from None
    try:
        messages, _ = process.communicate(timeout=COMPILE_TIMEOUT)
    except subprocess.TimeoutExpired:
        _kill(process)
        raise CompilerTimedOut(
            f"The C compiler {cc} did not build the FMU within {COMPILE_TIMEOUT:g} s; it was stopped."
        ) from None
    return process.returncode, messages


def _kill(process: subprocess.Popen[str]) -> None:
    try:
        if hasattr(os, "killpg"):
            os.killpg(process.pid, signal.SIGKILL)
        else:  # pragma: no cover - Windows
            process.kill()
    except ProcessLookupError:  # it ended meanwhile
        pass
    process.communicate()


# -- modelDescription.xml -------------------------------------------------------------------------------


def _model_description(
    model: Model, identifier: str, guid: str, source: str, names: dict[str, list[str]], *, tunable: bool
) -> str:
    nx, nu, ny = len(names["states"]), len(names["inputs"]), len(names["outputs"])
    description = f"State-space model of {source}, exported by Gearspace {__version__}: x' = A x + B u, y = C x + D u."
    if model.symbols and not tunable:
        description += " The matrices are constants at the document's parameter values: " + ", ".join(
            f"{s} = {v!r}" for s, v in _values(model).items()
        )
    labels = {u.id: u for u in model.inputs}
    sensors = {y.id: y for y in model.outputs}
    variables: list[str] = []
    vr = 0

    def add(name: str, attributes: str, real: str, comment: str | None = None) -> None:
        nonlocal vr
        text = f" description={quoteattr(comment)}" if comment else ""
        variables.append(
            f'    <ScalarVariable name={quoteattr(name)} valueReference="{vr}"{text} {attributes}>\n'
            f"      <Real{real}/>\n    </ScalarVariable>"
        )
        vr += 1

    for name in names["states"]:
        add(name, 'causality="local" variability="continuous" initial="exact"', ' start="0"', "generalized coordinate")
    for k, name in enumerate(names["derivatives"]):
        add(name, 'causality="local" variability="continuous" initial="calculated"', f' derivative="{k + 1}"')
    for u, name in zip(model.inputs, names["inputs"], strict=True):
        add(name, 'causality="input" variability="continuous"', ' start="0"', _label(labels.get(u.id)))
    for y, name in zip(model.outputs, names["outputs"], strict=True):
        add(name, 'causality="output" variability="continuous" initial="calculated"', "", _label(sensors.get(y.id)))
    if tunable:
        for name, value in zip(names["parameters"], _values(model).values(), strict=True):
            add(name, 'causality="parameter" variability="tunable" initial="exact"', f' start="{value!r}"')
    first_output = 2 * nx + nu + 1
    first_derivative = nx + 1
    outputs = [f'      <Unknown index="{first_output + k}"/>' for k in range(ny)]
    derivatives = [f'      <Unknown index="{first_derivative + k}"/>' for k in range(nx)]
    initial = sorted([first_derivative + k for k in range(nx)] + [first_output + k for k in range(ny)])
    parts = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<fmiModelDescription",
        '  fmiVersion="2.0"',
        f"  modelName={quoteattr(source)}",
        f'  guid="{guid}"',
        f"  description={quoteattr(description)}",
        f"  generationTool={quoteattr(f'Gearspace {__version__}')}",
        '  variableNamingConvention="flat"',
        '  numberOfEventIndicators="0">',
        f'  <ModelExchange modelIdentifier="{identifier}" canNotUseMemoryManagementFunctions="false"'
        ' canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false">',
        f'    <SourceFiles>\n      <File name="{identifier}.c"/>\n    </SourceFiles>',
        "  </ModelExchange>",
        "  <ModelVariables>",
        *variables,
        "  </ModelVariables>",
        "  <ModelStructure>",
        *(["    <Outputs>", *outputs, "    </Outputs>"] if outputs else []),
        *(["    <Derivatives>", *derivatives, "    </Derivatives>"] if derivatives else []),
        *(
            ["    <InitialUnknowns>", *(f'      <Unknown index="{i}"/>' for i in initial), "    </InitialUnknowns>"]
            if initial
            else []
        ),
        "  </ModelStructure>",
        "</fmiModelDescription>",
    ]
    return "\n".join(parts) + "\n"


def _label(port: object) -> str | None:
    """An input's or output's description: its label, if it has one."""
    value = getattr(port, "label", None)
    return " ".join(value.split()) if isinstance(value, str) and value.strip() else None
