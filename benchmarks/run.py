"""Benchmark gearspace against the naive sympy reference of eqs. (9)-(10).

    python benchmarks/run.py                 # everything (a few minutes)
    python benchmarks/run.py --quick         # a fast subset
    python benchmarks/run.py --reference-timeout 30
    python benchmarks/run.py --only sparse   # only the dense vs sparse answers (results/sparse.md)
    python benchmarks/run.py --only modes    # only the transmission analysis (results/modes.md)
    python benchmarks/run.py --only analysis # only the dynamic analysis (results/analysis.md)
    python benchmarks/run.py --only studies  # only the parameter studies in batch vs a loop (results/studies.md)

For each case: gearspace's ``build_model`` is timed in this process (``time.perf_counter``,
best of 3 when a run takes under 5 s, sympy's cache cleared before each run) and its peak
memory measured with ``tracemalloc`` in a separate, untimed run. The reference
(``benchmarks/reference.py``) runs on the same Step I matrices in a fresh process per case
(multiprocessing, 'spawn'), killed after the timeout; its time covers Step II only, from the
Step I matrices as gearspace hands them out (so it includes their conversion to dense
``sympy.Matrix``). When it finishes, the child also checks that its matrices agree with the
engine's, and, if it took under a few seconds, measures its own peak memory in a second,
untimed run. Prints a Markdown report and writes it to ``benchmarks/results/latest.md``.
Exits 0 whatever the targets say: it is a report.

The sections, one module each: ``cases`` (the drivetrains of the main table), ``timing`` (gearspace in this
process), ``reference_runs`` (the reference in a child), ``engine_table`` (the main table, cross-check and targets),
``answers``, ``sparse_answers``, ``shift_tables``, ``dynamics``; ``reporting`` has what they share.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

# The drivetrains and the reference implementation are the tests' (tests/cases.py, tests/reference.py), and the
# sections are benchmarks.*: both from the repository's top.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.answers import answers_section, run_answers
from benchmarks.cases import QUICK_REFERENCE_MAX_N
from benchmarks.dynamics import analysis_section, run_analysis
from benchmarks.engine_table import engine_section, run_rows
from benchmarks.reference_runs import QUICK_REFERENCE_MEMORY_BELOW, REFERENCE_MEMORY_BELOW
from benchmarks.reporting import RESULTS, machine_lines, write_results
from benchmarks.shift_tables import modes_section, run_modes
from benchmarks.sparse_answers import run_sparse, sparse_section
from benchmarks.studies import run_studies, studies_section

# --only NAME: the section's title, how it runs and reads (quick -> lines), and its file in results/
ONLY: dict[str, tuple[str, Callable[[bool], list[str]], str]] = {
    "sparse": ("sparse answers", lambda quick: sparse_section(run_sparse(quick)), "sparse.md"),
    "modes": ("transmission analysis", lambda quick: modes_section(run_modes()), "modes.md"),
    "analysis": ("dynamic analysis", lambda quick: analysis_section(run_analysis()), "analysis.md"),
    "studies": ("parameter studies", lambda quick: studies_section(run_studies(quick)), "studies.md"),
}


def run_only(name: str, timeout: float, quick: bool) -> None:
    """One section alone, with the machine's lines, printed and written to its own file."""
    title, run_section, file_name = ONLY[name]
    head = [f"# gearspace benchmark: {title}", "", *machine_lines(timeout, quick), ""]
    print("\n".join(head), flush=True)
    text = "\n".join([*head, *run_section(quick)]) + "\n"
    print()
    print(text, end="")
    write_results(text, RESULTS.with_name(file_name))


def run_all(timeout: float, quick: bool) -> None:
    """The main table, then every section; the whole report printed and written to results/latest.md."""
    memory_below = QUICK_REFERENCE_MEMORY_BELOW if quick else REFERENCE_MEMORY_BELOW
    head = ["# gearspace benchmark", "", *machine_lines(timeout, quick), ""]
    print("\n".join(head), flush=True)
    rows = run_rows(quick, timeout, memory_below)
    print("\nFull answers:", flush=True)
    answers = run_answers(quick)
    print("\nSparse answers:", flush=True)
    sparse_rows = run_sparse(quick)
    print("\nTransmission analysis:", flush=True)
    modes_rows = run_modes()
    print("\nDynamic analysis:", flush=True)
    analysis_rows = run_analysis()
    lines = [*head, *engine_section(rows, timeout, memory_below)]
    for section in (
        answers_section(answers) if answers else [],
        sparse_section(sparse_rows) if sparse_rows else [],
        modes_section(modes_rows) if modes_rows else [],
        analysis_section(analysis_rows) if analysis_rows else [],
    ):
        if section:
            lines += ["", *section]
    text = "\n".join(lines) + "\n"
    print()
    print(text, end="")
    write_results(text, RESULTS)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument(
        "--quick",
        action="store_true",
        help="a fast subset: no 8-speed, no symbolic chains 21/51, the reference only up to "
        f"symbolic N={QUICK_REFERENCE_MAX_N['symbolic chain']} and numeric N={QUICK_REFERENCE_MAX_N['numeric chain']:,}",
    )
    parser.add_argument(
        "--reference-timeout", type=float, default=60.0, metavar="SECONDS", help="per reference run (default 60)"
    )
    parser.add_argument(
        "--only",
        choices=list(ONLY),
        help="run only one section: sparse, the dense vs sparse answers of the numeric chain (written to "
        "results/sparse.md); modes, the transmission analysis of the presets (results/modes.md); analysis, the dynamic "
        "analysis (results/analysis.md); studies, a parameter study in batch against the plain loop (results/studies.md)",
    )
    args = parser.parse_args(argv)
    if args.only:
        run_only(args.only, args.reference_timeout, args.quick)
    else:
        run_all(args.reference_timeout, args.quick)
    return 0


if __name__ == "__main__":
    sys.exit(main())
