"""The backend stands on its own: its wheel, installed into a fresh virtual environment outside the checkout,
loads a preset, builds its model and serves the API (issue 17, "The Python package stands on its own").

Slow (a wheel build, a virtual environment, a server with its worker): ``make quick`` skips it, ``make test`` runs it.
No network: the wheel's dependencies come from the checkout's ``.venv`` through a ``.pth`` line, which adds that
``site-packages`` to the path without running the ``.pth`` files in it, so the checkout's editable gearspace (a
finder installed by such a file) stays invisible; the test asserts that gearspace is imported from the new
environment.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import time
import venv
from pathlib import Path

import httpx
import pytest

from tests.live import ROOT, free_port, stop

pytestmark = pytest.mark.slow

STEP_LIMIT = 300.0  # s: one build, install or script on a busy 2-core machine
STARTUP_LIMIT = 60.0  # s: the server and its worker answer /api/health by then

# Run in the new environment, from a directory outside the checkout: where gearspace comes from, and the
# 8-speed's model built from the packaged preset.
BUILD_A_PRESET = """
import json, sys
import gearspace
model = gearspace.build_model(gearspace.example("eight_speed_automatic"))
print(json.dumps({
    "file": gearspace.__file__,
    "path": sys.path,
    "examples": gearspace.examples(),
    "coordinates": list(model.coordinates),
    "A": model.A.numeric.tolist(),
}))
"""


def run(command: list[str], cwd: Path) -> str:
    """Runs a command to its end (within STEP_LIMIT), failing the test with its output if it fails."""
    done = subprocess.run(
        command, cwd=cwd, env=clean_environment(), capture_output=True, text=True, timeout=STEP_LIMIT, check=False
    )
    assert done.returncode == 0, f"{command} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}"
    return done.stdout


def clean_environment() -> dict[str, str]:
    """This process's environment without anything that would lead Python or the service back to the checkout."""
    return {k: v for k, v in os.environ.items() if not k.startswith(("GEARSPACE_", "PYTHON", "VIRTUAL_ENV"))}


def build_wheel(work: Path) -> Path:
    """A wheel of backend/, built from a copy of backend/ and shared-schema/ side by side (as the Dockerfile copies
    them): the package's data are links into ../shared-schema, and a build in the checkout would leave (and reuse)
    a build/ directory there."""
    source = work / "source"
    shutil.copytree(
        ROOT / "backend",
        source / "backend",
        symlinks=True,  # the links of gearspace/data stay links, into the copy of shared-schema below
        ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"),
    )
    shutil.copytree(ROOT / "shared-schema", source / "shared-schema")
    wheels = work / "wheels"
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "--no-input"]
    run(
        [*pip, "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-w", str(wheels), str(source / "backend")],
        source,
    )
    (wheel,) = wheels.glob("gearspace-*.whl")
    return wheel


def fresh_environment(work: Path, wheel: Path) -> Path:
    """A new virtual environment with the wheel installed and the checkout's dependencies visible; its python."""
    environment = work / "venv"
    venv.create(environment, with_pip=False)
    python = environment / "bin" / "python"
    site_packages = Path(
        run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], work).strip()
    )
    # only the directory: the .pth files in it (the editable gearspace's finder among them) are not run
    (site_packages / "checkout-dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "--no-input", "--python", str(python)]
    run([*pip, "install", "--no-deps", "--no-index", str(wheel)], work)
    return python


def test_the_wheel_outside_the_checkout_builds_a_preset_and_serves_the_api(tmp_path: Path) -> None:
    assert not tmp_path.resolve().is_relative_to(ROOT), "the temporary directory must lie outside the checkout"
    python = fresh_environment(tmp_path, build_wheel(tmp_path))
    environment = python.parent.parent
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()

    built = json.loads(run([str(python), "-c", BUILD_A_PRESET], elsewhere))
    assert Path(built["file"]).is_relative_to(environment), f"gearspace came from {built['file']}, not the wheel"
    assert not any(Path(p).resolve().is_relative_to(ROOT / "backend") for p in built["path"] if p), built["path"]
    assert "eight_speed_automatic" in built["examples"] and "paper_fig3" in built["examples"]
    assert built["coordinates"] == ["input"] and len(built["A"]) == 1
    packaged = Path(built["file"]).parent / "data" / "shared-schema"  # the files themselves, not the checkout's link
    assert not packaged.is_symlink() and (packaged / "topology.schema.json").is_file()

    port = free_port()
    with (tmp_path / "server.log").open("wb") as log:
        server = subprocess.Popen(
            [str(environment / "bin" / "gearspace"), "serve", "--host", "127.0.0.1", "--port", str(port)],
            cwd=elsewhere,
            env={**clean_environment(), "GEARSPACE_WORKERS": "1", "GEARSPACE_LOG_LEVEL": "warning"},
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # stop() ends its process group: the server and its worker
        )
    try:
        with httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=STEP_LIMIT) as client:
            health = wait_for_health(client, server, tmp_path / "server.log")
            assert health["status"] == "ok" and health["workers"] == 1
            presets = client.get("/api/v1/presets")
            assert presets.status_code == 200
            assert sorted(p["id"] for p in presets.json()) == built["examples"]
            preset = client.get("/api/v1/presets/paper_fig3")
            assert preset.status_code == 200
            answer = client.post("/api/v1/model", json=preset.json())
            assert answer.status_code == 200, answer.text
            assert answer.json()["coordinates"] == ["w1", "w4", "w5", "fs"]
    finally:
        stop(server)


def wait_for_health(client: httpx.Client, server: subprocess.Popen[bytes], log: Path) -> dict[str, object]:
    """The server's first answer to GET /api/health (within STARTUP_LIMIT); fails with its log if none comes."""
    deadline = time.monotonic() + STARTUP_LIMIT
    while time.monotonic() < deadline and server.poll() is None:
        try:
            response = client.get("/api/health", timeout=2.0)
        except httpx.TransportError:
            time.sleep(0.2)
            continue
        if response.status_code == 200:
            body: dict[str, object] = response.json()
            return body
        time.sleep(0.2)
    pytest.fail(f"the installed service did not answer /api/health:\n{log.read_text(errors='replace')}")
