"""A cache of computed answers, bounded by count and by bytes, keyed by the canonical document.

The key leaves out what does not change the answer (for a model: layout, labels, name, description, the fields the
schema marks ``x-gearspace-model-neutral``, ``Topology.model_document``; see ``jobs.job_document``); labels are put
back into a cached answer from the request's own document.

The answers live in the server process, outside every worker's limits: at most ``size`` of them and at most
``max_bytes`` together (``GEARSPACE_CACHE_SIZE``, ``GEARSPACE_CACHE_BYTES``), the least recently used leaving first;
an answer larger than ``max_bytes`` is not kept at all.
"""

from __future__ import annotations

import hashlib
import json
import sys
from collections import OrderedDict
from typing import Any


def cache_key(kind: str, document: dict[str, Any], **options: bool | str | None) -> str:
    """The key of a job: its kind, the document it computes from and the options that change its answer."""
    text = json.dumps([kind, document, options], sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def answer_size(value: Any) -> int:
    """Bytes of memory an answer holds: its objects' sizes (``sys.getsizeof``), containers and their contents.

    Objects an answer shares with itself (the same string twice) count twice: the bound errs on the safe side.
    """
    total = 0
    stack = [value]
    while stack:
        item = stack.pop()
        total += sys.getsizeof(item)
        if isinstance(item, dict):
            stack.extend(item.keys())
            stack.extend(item.values())
        elif isinstance(item, (list, tuple)):
            stack.extend(item)
    return total


class LRUCache:
    """Answers by key, least recently used evicted first, within a count and a byte bound.

    Parameters
    ----------
    size
        At most this many answers (0: none, the cache is off).
    max_bytes
        At most this many bytes of answers together (:func:`answer_size`; 0: none). None: no byte bound.

    Attributes
    ----------
    hits, misses
        Lookups that found an answer, and that did not.
    bytes
        The size of the answers held.
    """

    def __init__(self, size: int, max_bytes: int | None = None) -> None:
        self.size = size
        self.max_bytes = max_bytes
        self._entries: OrderedDict[str, tuple[Any, int]] = OrderedDict()
        self.bytes = 0
        self.hits = 0
        self.misses = 0

    def get(self, key: str) -> Any | None:
        """The answer of ``key`` (now the most recently used), or None."""
        entry = self._entries.get(key)
        if entry is None:
            self.misses += 1
            return None
        self._entries.move_to_end(key)
        self.hits += 1
        return entry[0]

    def put(self, key: str, value: Any) -> None:
        """Keep ``value`` under ``key``, evicting the least recently used answers past either bound.

        An answer larger than the byte bound is not kept.
        """
        if self.size <= 0:
            return
        size = answer_size(value) if self.max_bytes is not None else 0
        self._drop(key)
        if self.max_bytes is not None and size > self.max_bytes:
            return
        self._entries[key] = (value, size)
        self.bytes += size
        while len(self._entries) > self.size or (self.max_bytes is not None and self.bytes > self.max_bytes):
            _, (_, evicted) = self._entries.popitem(last=False)
            self.bytes -= evicted

    def _drop(self, key: str) -> None:
        entry = self._entries.pop(key, None)
        if entry is not None:
            self.bytes -= entry[1]

    def __len__(self) -> int:
        return len(self._entries)
