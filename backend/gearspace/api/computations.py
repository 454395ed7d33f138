"""The service's computations: the answer cache, the worker pool and single flight, as one object.

A route asks :meth:`Computations.answer` for the answer of a job (a kind of :data:`~gearspace.api.jobs.JOBS` and a
checked topology); it comes from the cache, from the identical job already in flight, or from a new job on a worker.
The pool's faults become the service's error answers here (:class:`~gearspace.api.errors.ApiError`), and
:func:`refuse` turns a reply that is not an answer (diagnostics, a refusal, too large) into one.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any

from gearspace.core import Topology

from .cache import LRUCache, cache_key
from .errors import SERVED, ApiError, ErrorCode, current_request_id, invalid_topology
from .jobs import job_document
from .settings import Settings
from .workers import ComputationTimeout, ComputationTooLarge, PoolBusy, WorkerDied, WorkerFailed, WorkerPool


class Flight:
    """One computation in flight and the requests waiting for it: identical requests share it (single flight).

    Each waiter awaits it shielded, so a waiter that leaves (its client disconnected) does not stop it while another
    still waits; the last one to leave cancels it (and so its worker). Its result, or its error, reaches every
    waiter.
    """

    def __init__(self, task: asyncio.Task[Any], request_id: str | None, abandon: Callable[[Flight], None]) -> None:
        self.task = task
        self.request_id = request_id  # of the request that started it: the worker pool logs the job under it
        self.waiters = 0
        self._abandon = abandon

    async def join(self) -> Any:
        """Wait for the computation's result (or error) as one more waiter."""
        self.waiters += 1
        try:
            return await asyncio.shield(self.task)
        finally:
            self.waiters -= 1
            if self.waiters == 0 and not self.task.done():
                self._abandon(self)
                self.task.cancel()


class Computations:
    """The cache, the pool of workers and the computations in flight of one app.

    Parameters
    ----------
    settings
        The service's limits: workers, time and memory, cache size and bytes, response bytes.
    warm_up
        The document each new worker computes before it takes jobs (None: a built-in one).

    Attributes
    ----------
    cache : LRUCache
        The answers computed, by key (``cache_key``).
    pool : WorkerPool
        The worker processes.
    flights : dict[str, Flight]
        The computations in flight, by key.
    """

    def __init__(self, settings: Settings, warm_up: dict[str, Any] | None = None) -> None:
        self.max_response_bytes = settings.max_response_bytes
        self.cache = LRUCache(settings.cache_size, settings.cache_bytes)
        self.pool = WorkerPool(
            settings.workers, settings.timeout_seconds, memory_limit_mb=settings.worker_memory_mb, warm_up=warm_up
        )
        self.flights: dict[str, Flight] = {}

    async def start(self) -> None:
        """Start the workers (the app's lifespan)."""
        await self.pool.start()

    async def close(self) -> None:
        """Stop the workers; :meth:`start` may follow again."""
        await self.pool.close()

    @property
    def waiting(self) -> int:
        """Requests waiting for the computations in flight."""
        return sum(flight.waiters for flight in self.flights.values())

    async def answer(self, kind: str, topology: Topology, payload: dict[str, Any], **options: bool | str | None) -> Any:
        """The reply of the job ``kind`` on ``topology``: cached, joined or computed.

        ``payload`` is what the worker receives besides the document; ``options`` are what changes the answer (the
        cache key's, with the kind and the document). The access log line of the request says how it was answered.
        Raises ApiError for the pool's faults (time, memory, a busy pool, a dead worker, a bug).
        """
        document = job_document(kind, topology)
        key = cache_key(kind, document, **options)
        served = SERVED.get()
        cached = self.cache.get(key)
        if cached is not None:
            if served is not None:
                served.answer = "cached"
            return cached
        flight = self.flights.get(key)
        if flight is None:
            job = {"document": document, "max_response_bytes": self.max_response_bytes, **payload}
            flight = Flight(asyncio.ensure_future(self._compute(key, kind, job)), current_request_id(), self._abandon)
            self.flights[key] = flight
            flight.task.add_done_callback(lambda task: self._landed(flight, task))
            how = "computed"
        else:
            how = "joined"
        if served is not None:
            served.answer, served.job = how, flight.request_id
        return await flight.join()

    def _abandon(self, flight: Flight) -> None:
        """Its last waiter left: a request that comes now starts a computation of its own."""
        for key, other in list(self.flights.items()):
            if other is flight:
                del self.flights[key]

    def _landed(self, flight: Flight, task: asyncio.Task[Any]) -> None:
        self._abandon(flight)
        if not task.cancelled():
            task.exception()  # retrieved, even when its last waiter left just as it failed

    async def _compute(self, key: str, kind: str, job: dict[str, Any]) -> Any:
        try:
            result = await self.pool.run(kind, job)
        except ComputationTimeout as exc:
            raise ApiError(
                ErrorCode.COMPUTATION_TIMEOUT,
                f"The computation took longer than the limit of {exc.limit:g} s (GEARSPACE_TIMEOUT_SECONDS) and was "
                "stopped. Ask for numeric results only (?symbolic=false), use fewer symbols, or raise the limit.",
            ) from None
        except PoolBusy as exc:
            raise ApiError(
                ErrorCode.SERVICE_BUSY,
                f"Every computation worker stayed busy for {exc.waited:g} s; try again shortly.",
                headers={"Retry-After": "5"},
            ) from None
        except ComputationTooLarge as exc:
            raise ApiError(
                ErrorCode.COMPUTATION_TOO_LARGE,
                f"The computation needed more memory than the limit of {exc.limit_mb} MB per worker "
                "(GEARSPACE_WORKER_MEMORY_MB) and was stopped. Ask for numeric results only (?symbolic=false), use "
                "fewer symbols, or raise the limit.",
            ) from None
        except WorkerDied as exc:
            raise ApiError(
                ErrorCode.WORKER_FAILED,
                f"The computation could not be finished: {exc}. Nothing is wrong with the request.",
            ) from None
        except WorkerFailed as exc:
            raise ApiError(ErrorCode.INTERNAL_ERROR, f"The computation failed unexpectedly: {exc}") from None
        self.cache.put(key, result)
        return result


def refuse(result: dict[str, Any], what: str, instead: str, limit: int) -> None:
    """Raise the error answer of a job's reply that is not an answer.

    An invalid topology (its diagnostics), a request the job cannot answer (the analyses, the exports:
    ``invalid_request`` with the reason), a file this server cannot build, or not in time (503 ``worker_failed``,
    not the request's fault), an answer past the size ``limit`` (``what`` would be so many bytes; ``instead`` says what to ask for).
    """
    if "diagnostics" in result:
        raise invalid_topology(result["diagnostics"])
    if "refused" in result:
        raise ApiError(ErrorCode.INVALID_REQUEST, result["refused"])
    if "unavailable" in result:
        raise ApiError(
            ErrorCode.WORKER_FAILED,
            f"This server cannot build the file: {result['unavailable']} Nothing is wrong with the request.",
        )
    if "timed_out" in result:
        raise ApiError(
            ErrorCode.WORKER_FAILED,
            f"This server did not build the file in time: {result['timed_out']} Nothing is wrong with the request; "
            "try again later, or export with the command line (gearspace export).",
        )
    if "too_large" in result:
        raise ApiError(
            ErrorCode.RESPONSE_TOO_LARGE,
            f"{what} would be {result['too_large']} bytes, larger than the limit of {limit} bytes "
            f"(GEARSPACE_MAX_RESPONSE_BYTES). {instead}",
        )
