"""A pause of Python's cyclic garbage collector around work that allocates millions of objects."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def cyclic_gc_paused() -> Iterator[None]:
    """Pause the cyclic garbage collector for the ``with`` block.

    Building a model (and encoding its answer) allocates millions of small objects and frees them all at the end;
    the cyclic collector would traverse the growing heap again and again meanwhile (half the time of a 10,000-shaft
    chain, and what made its cost grow faster than linearly). Reference counting still frees everything; the
    collector runs again afterwards (unless it was off before).
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()
