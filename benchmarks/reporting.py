"""What every section of the benchmark shares: where results go, how times and sizes read, the machine."""

from __future__ import annotations

import os
import platform
import subprocess
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

import sympy

import gearspace

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "latest.md"
REPEAT_BELOW = 5.0  # s: best of 3 for runs faster than this (a single 1 s run varies by 30% here)


def human_time(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} µs"
    if seconds < 1:
        return f"{seconds * 1e3:.3g} ms"
    return f"{seconds:.3g} s" if seconds < 100 else f"{seconds:.0f} s"


def human_bytes(size: int | None) -> str:
    if size is None:
        return "-"
    if size < 2**20:
        return f"{size / 2**10:.0f} KiB"
    return f"{size / 2**20:.3g} MiB" if size < 100 * 2**20 else f"{size / 2**20:.0f} MiB"


def ratio(x: float) -> str:
    return f"{x:,.0f}x" if x >= 100 else f"{x:.3g}x"


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def machine_lines(timeout: float, quick: bool) -> list[str]:
    def version(package: str) -> str:
        try:
            return metadata.version(package)
        except metadata.PackageNotFoundError:
            return "not installed"

    try:
        commit = subprocess.run(
            ["git", "-C", str(HERE), "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(HERE), "status", "--porcelain", "--", "../backend"], capture_output=True, text=True
        ).stdout.strip()
        commit += " (backend/ has uncommitted changes)" if dirty else ""
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"
    return [
        f"- date: {datetime.now(UTC).strftime('%Y-%m-%d %H:%M UTC')}",
        f"- python {platform.python_version()} ({platform.python_implementation()}), "
        f"sympy {sympy.__version__}, python-flint {version('python-flint')}, "
        f"gearspace {gearspace.__version__}, git {commit}",
        f"- {platform.system()} {platform.machine()}, {cpu_model()}, {os.cpu_count()} CPUs",
        f"- mode: {'--quick' if quick else 'full'}, reference timeout {timeout:g} s",
    ]


def write_results(text: str, path: Path) -> None:
    """Writes a report under benchmarks/results/ and says where."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    print(f"\n(written to {path.relative_to(HERE.parent)})")
