"""The command line, ``gearspace`` (or ``python -m gearspace``).

``gearspace validate FILE``, ``gearspace model FILE``, ``gearspace shift-table FILE`` (its first name, ``gearspace
modes FILE``, kept), ``gearspace export FILE --format F``, ``gearspace study FILE --vary ...``, ``gearspace openapi``
and ``gearspace serve``; ``gearspace --help`` says what each does.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import sympy
from sympy.parsing.sympy_parser import parse_expr

from . import MATRIX_NAMES, TopologyError, analyze_shift_table, build_model, validate
from .core.printing import SymbolicForm
from .export import EXPORT_FORMATS, ExportError


def _print_diagnostics(diagnostics: Sequence[object]) -> None:
    for d in diagnostics:
        code, severity, message = d.code.value, d.severity.value, d.message  # type: ignore[attr-defined]
        where = f" [{', '.join(d.components)}]" if d.components else ""  # type: ignore[attr-defined]
        print(f"{severity}: {code}{where}: {message}")


def _validate(args: argparse.Namespace) -> int:
    diagnostics = validate(args.file)
    _print_diagnostics(diagnostics)
    errors = [d for d in diagnostics if d.is_error]
    if not diagnostics:
        print("valid: no problems found")
    return 1 if errors else 0


def _model(args: argparse.Namespace) -> int:
    try:
        model = build_model(args.file, symbolic=not args.numeric_only, numeric=not args.symbolic_only)
    except TopologyError as exc:
        _print_diagnostics(exc.diagnostics)
        return 1
    form: SymbolicForm = "expanded" if args.expanded else "compact"
    if args.json:
        json.dump(model.to_dict(symbolic_form=form), sys.stdout, indent=1)
        print()
        return 0
    names = args.matrix or ["J_x", "M_q", "A", "B", "C"]
    print(f"states x       = [{', '.join(s.id for s in model.states)}]")
    print(f"coordinates q  = [{', '.join(model.coordinates)}]   (n_q = {model.dof})")
    print(f"inputs u       = [{', '.join(u.id for u in model.inputs)}]")
    print(f"outputs y      = [{', '.join(y.id for y in model.outputs)}]")
    _print_diagnostics(model.warnings)
    np.set_printoptions(precision=5, suppress=False, linewidth=150)
    definitions = model.definition_texts(form) if model.matrices["A"].symbolic_entries is not None else []
    # Everything printed from the answer's own text (compact: over the named determinants), which
    # stays readable and fast where the expanded sympy matrices of a transmission would not.
    known = {name: sympy.Symbol(name) for name in [*model.symbols, *(d["name"] for d in definitions)]}
    for d in definitions:
        print(
            f"\n{d['name']} = {d['symbolic']}\n    (cluster {', '.join(d['coordinates'])}: det M_q = {d['determinant']})"
        )
    for name in names:
        matrix = model[name]
        print(f"\n{name}  rows [{', '.join(matrix.rows)}]  cols [{', '.join(matrix.cols)}]")
        texts = matrix.symbolic_strings(form)
        if texts is not None:
            rows = [[parse_expr(t, local_dict=known) for t in row] for row in texts]
            print(
                sympy.pretty(
                    sympy.Matrix(len(rows), len(matrix.cols), [e for row in rows for e in row]), wrap_line=False
                )
            )
        if matrix.numeric is not None:
            print(matrix.numeric)
    return 0


def _shift_table(args: argparse.Namespace) -> int:
    try:
        analysis = analyze_shift_table(args.file, input=args.input, output=args.output, enumerate=args.enumerate)
    except TopologyError as exc:
        _print_diagnostics(exc.diagnostics)
        return 1
    if args.json:
        data = analysis.to_dict()
        if args.rows_key != "gears":  # `gearspace modes --json`: the first shape, the rows under "modes"
            data = {(args.rows_key if key == "gears" else key): value for key, value in data.items()}
        json.dump(data, sys.stdout, indent=1)
        print()
        return 0
    elements = analysis.shift_elements
    step_to = {s.from_gear: s for s in analysis.steps}
    print(f"input {analysis.input}, output {analysis.output}; shift elements: {', '.join(elements) or '(none)'}")
    letters = [str(k + 1) for k in range(len(elements))]
    width = max([4, *(len(g.name) for g in analysis.gears)])
    print(f"{'gear':<{width}}  {' '.join(f'{x:>2}' for x in letters)}  dof  {'status':<9}  {'ratio':>9}  step")
    for gear in analysis.gears:
        dots = " ".join(f"{'●' if e in gear.engaged else '·':>2}" for e in elements)
        ratio = f"{gear.ratio.value:9.4f}" if gear.ratio is not None and gear.ratio.value is not None else f"{'-':>9}"
        step = step_to.get(gear.name)
        shift = ""
        if step is not None and step.step.value is not None:
            shift = f"{step.step.value:.3f} to {step.to_gear}" + (" (single-element)" if step.single_element else "")
        print(f"{gear.name:<{width}}  {dots}  {gear.dof:>3}  {gear.status:<9}  {ratio}  {shift}")
    print("columns: " + ", ".join(f"{x} = {e}" for x, e in zip(letters, elements, strict=True)))
    if analysis.spread is not None and analysis.spread.value is not None:
        print(f"spread {analysis.spread.value:.3f}")
    for gear in analysis.gears:
        _print_diagnostics(gear.warnings)
    return 0


def _export(args: argparse.Namespace) -> int:
    try:
        model = build_model(args.file)
    except TopologyError as exc:
        _print_diagnostics(exc.diagnostics)
        return 1
    if args.format == "fmu" and not args.output:
        print("error: an FMU is a binary file: write it with --output FILE.fmu", file=sys.stderr)
        return 1
    try:
        out = model.export(args.format)
    except (ValueError, ExportError) as exc:  # ExportError: e.g. an FMU without a C compiler
        print(f"error: {exc}", file=sys.stderr)
        return 1
    if out.binary:
        Path(args.output).write_bytes(out.content)
    elif args.output:
        Path(args.output).write_text(out.text, encoding="utf-8")
    else:
        sys.stdout.write(out.text)
    return 0


def _study(args: argparse.Namespace) -> int:
    from .study import StudyError, study

    outputs: list[str | dict[str, dict[str, str]]] = []
    for spec in args.output or ["modes"]:
        if spec.startswith("dc_gain="):  # dc_gain=INPUT:OUTPUT
            pair = spec.removeprefix("dc_gain=").split(":")
            if len(pair) != 2:
                print(f"error: --output {spec}: a DC gain is dc_gain=INPUT:OUTPUT", file=sys.stderr)
                return 1
            outputs.append({"dc_gain": {"input": pair[0], "output": pair[1]}})
        else:
            outputs.append(spec)
    out = Path(args.out) if args.out else None
    if out is not None and out.suffix not in (".csv", ".parquet"):
        print(f"error: --out {out}: the results are written as .csv or .parquet", file=sys.stderr)
        return 1
    shown = {"last": -1.0}

    def progress(done: int, total: int) -> None:  # a bar on stderr, at most every 2 %
        if args.quiet or (done < total and done / max(total, 1) - shown["last"] < 0.02):
            return
        shown["last"] = done / max(total, 1)
        filled = int(30 * done / max(total, 1))
        end = "\n" if done == total else ""
        print(f"\r[{'#' * filled}{'.' * (30 - filled)}] {done:,}/{total:,} points", end=end, file=sys.stderr)

    try:
        result = study(
            args.file,
            args.vary,
            design=args.design,
            samples=args.samples,
            seed=args.seed,
            outputs=outputs,
            executor=args.executor,
            progress=progress,
        )
    except TopologyError as exc:
        _print_diagnostics(exc.diagnostics)
        return 1
    except StudyError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    frame = result.to_dataframe()
    failed = int((frame["status"] != "ok").sum()) if "status" in frame else 0
    if out is None:
        sys.stdout.write(frame.to_csv(index=False))
    elif out.suffix == ".csv":
        frame.to_csv(out, index=False)
    else:
        frame.to_parquet(out, index=False)
    if not args.quiet:
        where = f" to {out}" if out is not None else ""
        print(f"{len(frame):,} points{where}" + (f", {failed:,} without a model" if failed else ""), file=sys.stderr)
    return 0


def _openapi(args: argparse.Namespace) -> int:
    from .api import Settings, create_app

    # the defaults, not this shell's GEARSPACE_* variables: the committed spec is the same everywhere
    spec = create_app(Settings.model_construct()).openapi()
    text = json.dumps(spec, indent=2, ensure_ascii=False) + "\n"
    if args.output:
        Path(args.output).write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)
    return 0


def _serve(args: argparse.Namespace) -> int:
    import logging

    import uvicorn

    from .api import Settings

    settings = Settings()
    logging.basicConfig(level=settings.log_level.upper(), format="%(message)s")
    uvicorn.run(
        "gearspace.api:app",
        host=args.host or settings.host,
        port=args.port or settings.port,
        log_level=settings.log_level,
        access_log=False,  # the app writes its own structured access log
    )
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program's name; None: ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status: 0, or 1 when the command failed (the document has errors, the export cannot be written).
    """
    parser = argparse.ArgumentParser(
        prog="gearspace", description="From a drivetrain topology to its state-space model."
    )
    sub = parser.add_subparsers(dest="command", required=True)
    check = sub.add_parser("validate", help="check a topology document and list its problems")
    check.add_argument("file")
    check.set_defaults(run=_validate)
    show = sub.add_parser("model", help="compute and print the model of a topology document")
    show.add_argument("file")
    show.add_argument("--matrix", action="append", choices=MATRIX_NAMES, help="a matrix to print (repeatable)")
    show.add_argument("--json", action="store_true", help="print the whole model as JSON")
    only = show.add_mutually_exclusive_group()
    only.add_argument("--symbolic-only", action="store_true", help="skip the numeric model")
    only.add_argument("--numeric-only", action="store_true", help="skip the symbolic model")
    show.add_argument(
        "--expanded", action="store_true", help="symbolic entries written out (default: compact, over Delta_k)"
    )
    show.set_defaults(run=_model)
    about = "analyze the transmission's gears (the document's shift table): ratios, steps, torques"
    shift_table = sub.add_parser("shift-table", help=about, description=about[0].upper() + about[1:] + ".")
    first_name = (
        'the first name of shift-table, kept: the same analysis; its --json has the rows under "modes" '
        '(shift-table --json: "gears")'
    )
    old_name = sub.add_parser("modes", help=first_name, description=first_name[0].upper() + first_name[1:] + ".")
    for command, rows_key in ((shift_table, "gears"), (old_name, "modes")):
        command.add_argument("file")
        command.add_argument("--input", help="the input shaft (default: the shift table's)")
        command.add_argument("--output", help="the output shaft (default: the shift table's)")
        command.add_argument("--enumerate", action="store_true", help="every combination of engaged clutches")
        command.add_argument(
            "--json", action="store_true", help=f'print the whole analysis as JSON (the gears under "{rows_key}")'
        )
        command.set_defaults(run=_shift_table, rows_key=rows_key)
    exporting = sub.add_parser(
        "export", help="write the model for python-control, MATLAB/GNU Octave, as JSON, an FMU, Modelica or LaTeX"
    )
    exporting.add_argument("file")
    exporting.add_argument("--format", "-f", required=True, choices=EXPORT_FORMATS, help="the file's format")
    exporting.add_argument("--output", "-o", help="write it to this file (default: print it; fmu: required)")
    exporting.set_defaults(run=_export)
    studying = sub.add_parser(
        "study",
        help="a parameter study: the modes (or DC gains) at every point of a grid or sample of the symbols' values",
        description="A parameter study (docs/studies.md): every point computed in batch, one row each.",
    )
    studying.add_argument("file")
    studying.add_argument(
        "--vary",
        action="append",
        required=True,
        metavar="SYMBOL=START:STOP:COUNT[:log] | SYMBOL=V1,V2,...",
        help="a varied symbol (repeatable; several make a grid, or the box of a sampled design)",
    )
    studying.add_argument(
        "--output",
        action="append",
        metavar="modes | dc_gain=INPUT:OUTPUT",
        help="what to compute at each point (repeatable; default: modes)",
    )
    studying.add_argument("--design", default="grid", choices=("grid", "random", "lhs", "sobol"))
    studying.add_argument("--samples", type=int, help="points of a sampled design")
    studying.add_argument("--seed", type=int, help="seed of a sampled design")
    studying.add_argument(
        "--executor", choices=("serial", "processes"), help="where the chunks run (default: processes on >1 CPU)"
    )
    studying.add_argument("--out", "-o", help="write the results to FILE.csv or FILE.parquet (default: CSV on stdout)")
    studying.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    studying.set_defaults(run=_study)
    spec = sub.add_parser("openapi", help="print the service's OpenAPI spec (JSON; the defaults of the settings)")
    spec.add_argument("--output", "-o", help="write it to this file")
    spec.set_defaults(run=_openapi)
    serve = sub.add_parser("serve", help="run the HTTP service (settings from GEARSPACE_* variables)")
    serve.add_argument("--host", help="overrides GEARSPACE_HOST")
    serve.add_argument("--port", type=int, help="overrides GEARSPACE_PORT")
    serve.set_defaults(run=_serve)
    args = parser.parse_args(argv)
    return int(args.run(args))


if __name__ == "__main__":
    sys.exit(main())
