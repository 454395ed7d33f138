"""No hand-written source file grows past about 600 lines without saying at its top why (issue 17).

A file over the limit either splits by concern or says in its first lines why it stays whole, with the words
"on purpose" (e.g. "(Longer than 600 lines on purpose: ...)"). Generated files (their first lines say
GENERATED) are left out: their size follows the schema they are generated from.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LIMIT = 650  # "about 600"
SOURCES = ("backend", "frontend/src", "frontend/scripts", "tests", "benchmarks", "tools")
SUFFIXES = {".py", ".ts", ".tsx", ".css", ".c", ".mjs"}


def source_files() -> list[Path]:
    """The repository's source files, tracked or new (not ignored), under ``SOURCES``."""
    listed = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard", *SOURCES],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    return [ROOT / name for name in listed if Path(name).suffix in SUFFIXES and (ROOT / name).is_file()]


def test_the_scan_sees_the_sources() -> None:
    names = {p.relative_to(ROOT).as_posix() for p in source_files()}
    assert "backend/gearspace/core/model.py" in names and "frontend/src/App.tsx" in names


def test_long_files_say_why() -> None:
    unexplained = []
    for path in source_files():
        lines = path.read_text(encoding="utf-8").splitlines()
        head = "\n".join(lines[:25])
        if len(lines) > LIMIT and "GENERATED" not in head and "on purpose" not in head:
            unexplained.append(f"{path.relative_to(ROOT)}: {len(lines)} lines")
    assert not unexplained, "split these by concern, or say at the top why they stay whole:\n" + "\n".join(unexplained)
