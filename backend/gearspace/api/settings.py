"""Service settings, from environment variables (prefix ``GEARSPACE_``)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated

from pydantic import Field, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from ..data import SCHEMA_DIR

REPOSITORY = Path(__file__).resolve().parents[3]


class Settings(BaseSettings):
    """Every limit of the service; documented in the README (section "Configuration")."""

    model_config = SettingsConfigDict(env_prefix="GEARSPACE_", extra="ignore")

    host: str = "127.0.0.1"
    port: int = Field(8000, ge=1, le=65535)
    workers: int = Field(max(2, os.cpu_count() or 2), ge=1, le=64, description="computation worker processes")
    timeout_seconds: float = Field(30.0, gt=0, description="limit of one computation")
    max_body_bytes: int = Field(1024 * 1024, ge=1024)
    max_components: int = Field(500, ge=1)
    cache_size: int = Field(128, ge=0, description="models and validations kept (0: no cache)")
    cache_bytes: int = Field(
        256 * 2**20, ge=0, description="bytes of memory the cached answers may hold together (0: no cache)"
    )
    worker_memory_mb: int | None = Field(
        None, ge=32, description="resident memory of one worker, MB; default: 75% of the machine's memory / workers"
    )
    max_response_bytes: int = Field(20_000_000, ge=1024, description="largest JSON answer, bytes")
    # Comma-separated in the environment (NoDecode: not JSON).
    cors_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="allowed origins; empty: CORS closed"
    )
    log_level: str = "info"
    # the package's own copy (gearspace/data/), so that an installed service needs no checkout
    schema_dir: Path = SCHEMA_DIR
    editor_dir: Path = REPOSITORY / "frontend" / "dist"

    @model_validator(mode="after")
    def _fair_share(self) -> Settings:
        """Workers that all reach their limit together still leave a quarter of the memory to the rest."""
        if self.worker_memory_mb is None:
            self.worker_memory_mb = max(32, int(total_memory() * 0.75 / self.workers) // 2**20)
        return self

    @field_validator("cors_origins", mode="before")
    @classmethod
    def _split(cls, value: object) -> object:
        if isinstance(value, str):
            return [v.strip() for v in value.split(",") if v.strip()]
        return value


def total_memory() -> int:
    """Bytes of memory this process may use: the machine's, or its container's (cgroup) limit if lower."""
    total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    for limit in (Path("/sys/fs/cgroup/memory.max"), Path("/sys/fs/cgroup/memory/memory.limit_in_bytes")):
        try:
            text = limit.read_text().strip()
        except OSError:
            continue
        if text.isdigit():
            total = min(total, int(text))
    return total
