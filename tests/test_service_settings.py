"""Service settings come from GEARSPACE_* environment variables, with documented defaults."""

from __future__ import annotations

import pytest

from gearspace.api.settings import Settings


def test_defaults() -> None:
    s = Settings()
    assert (s.host, s.port) == ("127.0.0.1", 8000)
    assert s.timeout_seconds == 30 and s.max_body_bytes == 1024 * 1024 and s.max_components == 500
    assert s.cors_origins == [] and s.workers >= 2
    assert (s.schema_dir / "topology.schema.json").is_file()


def test_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GEARSPACE_PORT", "9001")
    monkeypatch.setenv("GEARSPACE_TIMEOUT_SECONDS", "2.5")
    monkeypatch.setenv("GEARSPACE_CORS_ORIGINS", "http://a.example, http://b.example")
    s = Settings()
    assert s.port == 9001 and s.timeout_seconds == 2.5
    assert s.cors_origins == ["http://a.example", "http://b.example"]


def test_bad_values_are_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GEARSPACE_TIMEOUT_SECONDS", "-1")
    with pytest.raises(ValueError, match="timeout_seconds"):
        Settings()


def test_worker_memory_defaults_to_a_fair_share(monkeypatch: pytest.MonkeyPatch) -> None:
    from gearspace.api.settings import total_memory

    monkeypatch.delenv("GEARSPACE_WORKER_MEMORY_MB", raising=False)
    s = Settings(workers=4)
    assert s.worker_memory_mb == int(total_memory() * 0.75 / 4) // 2**20
    assert Settings(workers=2).worker_memory_mb == int(total_memory() * 0.75 / 2) // 2**20
    assert s.max_response_bytes == 20_000_000


def test_worker_memory_and_response_limit_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GEARSPACE_WORKER_MEMORY_MB", "300")
    monkeypatch.setenv("GEARSPACE_MAX_RESPONSE_BYTES", "5000000")
    s = Settings()
    assert (s.worker_memory_mb, s.max_response_bytes) == (300, 5_000_000)
    monkeypatch.setenv("GEARSPACE_WORKER_MEMORY_MB", "1")
    with pytest.raises(ValueError, match="worker_memory_mb"):
        Settings()


def test_schema_dir_defaults_to_the_package_data() -> None:
    """The presets and the schema come from the package itself (gearspace/data/), not from a checkout."""
    import gearspace
    from gearspace.api.presets import Presets
    from gearspace.data import SCHEMA_DIR

    s = Settings()
    assert s.schema_dir == SCHEMA_DIR
    presets = Presets(s.schema_dir)
    assert list(presets.documents) == gearspace.examples() and "eight_speed_automatic" in presets.documents
    assert presets.documents["paper_fig3"] == gearspace.example("paper_fig3")
    assert presets.schema["$schema"].startswith("https://json-schema.org/")
