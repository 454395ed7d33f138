"""A real ``gearspace serve`` in a subprocess on a free loopback port, for tests that need one."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[1]
STARTUP_LIMIT = 60.0  # s: the server and its spawned workers answer /api/health by then


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


class Server:
    def __init__(self, base_url: str, process: subprocess.Popen[bytes], log_path: Path) -> None:
        self.base_url = base_url
        self.process = process
        self.log_path = log_path

    def log_tail(self, lines: int = 40) -> str:
        try:
            return "\n".join(self.log_path.read_text(encoding="utf-8", errors="replace").splitlines()[-lines:])
        except OSError:
            return "(no log)"

    def health(self, client: httpx.Client) -> dict[str, Any]:
        response = client.get("/api/health")
        assert response.status_code == 200, response.text
        body: dict[str, Any] = response.json()
        return body

    def wait_idle(self, client: httpx.Client, idle: int, limit: float) -> tuple[bool, dict[str, Any]]:
        """Poll /api/health until ``idle`` workers are idle, for at most ``limit`` seconds."""
        deadline = time.monotonic() + limit
        body: dict[str, Any] = {}
        for _ in range(int(limit / 0.05) + 1):
            body = self.health(client)
            if body["idle_workers"] == idle or time.monotonic() > deadline:
                break
            time.sleep(0.05)
        return body["idle_workers"] == idle, body

    def log_text(self) -> str:
        try:
            return self.log_path.read_text(encoding="utf-8", errors="replace")
        except OSError:
            return ""

    def worker_pids(self) -> set[int] | None:
        """The server's computation workers (its children started by multiprocessing), from /proc; None elsewhere."""
        return worker_pids(self.process.pid)


def worker_pids(server_pid: int) -> set[int] | None:
    """The server's worker processes (its children started by multiprocessing), from /proc; None elsewhere."""
    proc = Path("/proc")
    if not (proc / str(server_pid)).is_dir():
        return None
    pids = set()
    for entry in proc.iterdir():
        if not entry.name.isdigit():
            continue
        try:
            ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            cmdline = (entry / "cmdline").read_bytes()
        except (OSError, IndexError, ValueError):
            continue  # ended meanwhile
        if ppid == server_pid and b"spawn_main" in cmdline:
            pids.add(int(entry.name))
    return pids


def stop(process: subprocess.Popen[bytes]) -> None:
    """SIGTERM to the server's process group (server and workers), then SIGKILL if it lingers."""
    if process.poll() is None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGTERM)
        with contextlib.suppress(subprocess.TimeoutExpired):
            process.wait(timeout=10)
    with contextlib.suppress(ProcessLookupError, PermissionError):  # workers left behind by an unclean exit
        os.killpg(process.pid, signal.SIGKILL)
    process.wait(timeout=10)


@contextlib.contextmanager
def running_server(settings: dict[str, str]) -> Iterator[Server]:
    """Start the service with these GEARSPACE_* settings (others at their defaults); stop it after."""
    port = free_port()
    script = Path(sys.executable).with_name("gearspace")
    command = [str(script)] if script.exists() else [sys.executable, "-m", "gearspace"]
    command += ["serve", "--host", "127.0.0.1", "--port", str(port)]
    env = {k: v for k, v in os.environ.items() if not k.startswith("GEARSPACE_")}
    env.update(settings)
    with tempfile.TemporaryDirectory(prefix="gearspace-live-") as tmp:
        log_path = Path(tmp) / "server.log"
        with log_path.open("wb") as log:
            process = subprocess.Popen(
                command, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
            )
        live = Server(f"http://127.0.0.1:{port}", process, log_path)
        try:
            deadline = time.monotonic() + STARTUP_LIMIT
            ready = False
            with httpx.Client(base_url=live.base_url, timeout=2.0) as client:
                for _ in range(int(STARTUP_LIMIT / 0.1)):
                    if process.poll() is not None or time.monotonic() > deadline:
                        break
                    try:
                        ready = client.get("/api/health").status_code == 200
                    except httpx.TransportError:
                        ready = False
                    if ready:
                        break
                    time.sleep(0.1)
            if not ready:
                pytest.fail(f"the server did not answer /api/health within {STARTUP_LIMIT:g} s:\n{live.log_tail()}")
            yield live
        finally:
            stop(process)
