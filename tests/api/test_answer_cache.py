"""The answer cache is bounded by count and by bytes (GEARSPACE_CACHE_SIZE, GEARSPACE_CACHE_BYTES): the least recently
used answers leave first, an answer larger than the byte bound is not kept."""

from __future__ import annotations

import json
import re

import pytest

from gearspace.api.cache import LRUCache, answer_size
from gearspace.api.settings import Settings
from tests.api.support import JSON, example, serve, unique_paper
from tests.helpers import ROOT

MB = 2**20


def blob(megabytes: float) -> dict[str, bytes]:
    """A reply like a job's: its answer's bytes."""
    return {"analysis": b"x" * int(megabytes * MB)}


def test_answer_size_counts_the_bytes_held() -> None:
    assert MB <= answer_size(blob(1)) < MB + 1024
    reply = {"head": {"states": [{"id": f"s{i}", "label": None} for i in range(100)]}, "tail": b"y" * 5000}
    assert answer_size(reply) > 5000 + 100 * 2 * 50  # a dict and two strings per state, at least 50 bytes each


def test_least_recently_used_answers_leave_to_stay_under_the_bytes() -> None:
    cache = LRUCache(size=100, max_bytes=int(3.6 * MB))
    for key in "abc":
        cache.put(key, blob(1))
    assert len(cache) == 3 and cache.bytes <= 3.6 * MB
    assert cache.get("a") is not None  # a is now the most recently used: b leaves first
    cache.put("d", blob(1))
    assert cache.get("b") is None
    assert all(cache.get(key) is not None for key in "acd")  # looked up in this order: a is now the least recent
    assert cache.bytes <= 3.6 * MB
    cache.put("e", blob(2.5))  # a, then c leave
    assert len(cache) == 2 and cache.bytes <= 3.6 * MB
    assert cache.get("e") is not None and cache.get("d") is not None


def test_an_answer_larger_than_the_bound_is_not_kept() -> None:
    cache = LRUCache(size=100, max_bytes=MB)
    cache.put("small", blob(0.5))
    cache.put("large", blob(2))
    assert cache.get("large") is None
    assert cache.get("small") is not None and cache.bytes == answer_size(blob(0.5))
    cache.put("small", blob(1.5))  # an answer replaced by one too large: neither is kept
    assert cache.get("small") is None and cache.bytes == 0 and len(cache) == 0


def test_the_count_still_bounds_it() -> None:
    cache = LRUCache(size=2, max_bytes=100 * MB)
    for key in "abc":
        cache.put(key, blob(0.01))
    assert len(cache) == 2 and cache.get("a") is None
    assert cache.bytes == 2 * answer_size(blob(0.01))
    off = LRUCache(size=2, max_bytes=0)
    off.put("a", {"x": 1})
    assert len(off) == 0


def test_the_setting_and_its_default() -> None:
    assert Settings.model_fields["cache_bytes"].default == 256 * MB


@pytest.mark.slow  # fills the cache with large answers
def test_the_service_keeps_what_fits() -> None:
    """With a bound of 8 KiB the paper's model (~18 KB) is not kept, its validation (a few bytes) is."""
    with serve(workers=1, cache_bytes=8 * 1024) as client:
        cache = client.app.state.cache  # type: ignore[attr-defined]
        doc = unique_paper()
        for _ in range(2):
            assert client.post("/api/v1/model", content=json.dumps(doc), headers=JSON).status_code == 200
        assert (cache.hits, len(cache)) == (0, 0)
        for _ in range(2):
            assert client.post("/api/v1/validate", content=json.dumps(example("paper_fig3")), headers=JSON).json()[
                "valid"
            ]
        assert (cache.hits, len(cache)) == (1, 1)
        assert 0 < cache.bytes <= 8 * 1024


def test_the_setting_is_documented() -> None:
    """In the README's configuration table and the container's environment."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert re.search(r"^\| `GEARSPACE_CACHE_BYTES` \| `268435456` \(256 MiB\) \|", readme, re.M)
    compose = (ROOT / "docker-compose.yml").read_text(encoding="utf-8")
    assert 'GEARSPACE_CACHE_BYTES: "268435456"' in compose
