"""A pool of computation processes that the event loop never waits on.

Each worker is a spawned process joined to the parent by a socket pair. A job goes to an idle
worker; the event loop sends it and reads the reply with asyncio streams, so health checks and
cached answers keep flowing while workers compute. This module imports no web framework, so the
workers start with only the engine.

Messages are pickled and framed by an 8-byte length. The parent's end of the socket is driven by
the event loop only (non-blocking, ``readexactly``: a reply of any size is read whole, however the
kernel splits it); the worker's end is a separate, blocking socket that only the worker uses. (The
pool used to wait with ``loop.add_reader`` and then call ``Connection.recv`` in a thread; uvloop's
``add_reader`` makes the descriptor non-blocking, so a reply larger than the socket buffer failed
with EAGAIN half-way: "[Errno 11] Resource temporarily unavailable".)

Faults, each with a known cause:

- past the time limit, or cancelled (its client left), the worker is killed and replaced (sympy
  cannot be interrupted from inside, a process can);
- past its memory limit the worker is killed and replaced: the parent watches its resident memory
  (``/proc/<pid>/statm``) while it computes, and the worker caps its own data segment
  (``RLIMIT_DATA``) as a backstop against bursts faster than the watch. Hitting the cap in the
  worker gives ``MemoryError`` (the worker exits with ``MEMORY_EXIT``) or an abort (FLINT and GMP
  abort when an allocation fails): both are taken as the memory limit, never retried;
- a worker that dies otherwise (a crash, ``kill -9``) is replaced and the job retried once on
  another worker; a second death is reported as ``WorkerDied``.

Every replacement is warmed up (a small real model) before it takes jobs. The pool's log lines about a job end with
the id of the request it computes for (``(request <id>)``, and as the record's ``request_id``).
"""

from __future__ import annotations

import asyncio
import contextlib
import gc
import logging
import multiprocessing
import os
import pickle
import resource
import signal
import socket
import struct
from multiprocessing.process import BaseProcess
from typing import Any

from gearspace.core.gc_pause import cyclic_gc_paused

from .errors import current_request_id

log = logging.getLogger("gearspace.workers")

MEMORY_EXIT = 86  # a worker's exit status after a MemoryError
START_LIMIT = 120.0  # s: a new worker imports the engine and warms up by then
MEMORY_POLL = 0.05  # s: how often the parent reads a computing worker's resident memory
_FRAME = struct.Struct("!Q")
_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


class ComputationTimeout(Exception):
    """A job ran past the time limit (``limit`` seconds); its worker was stopped."""

    def __init__(self, limit: float) -> None:
        super().__init__(f"computation exceeded {limit:g} s")
        self.limit = limit


class ComputationTooLarge(Exception):
    """The job needed more memory than a worker may use."""

    def __init__(self, limit_mb: int, used: int | None = None) -> None:
        seen = f" (it reached {used / 2**20:.0f} MB)" if used is not None else ""
        super().__init__(f"computation exceeded the worker memory limit of {limit_mb} MB{seen}")
        self.limit_mb = limit_mb
        self.used = used


class WorkerFailed(Exception):
    """The job raised in the worker: a bug, never the user's input."""


class WorkerDied(WorkerFailed):
    """The worker process ended mid-job, and so did the one that took the job again."""


class PoolBusy(Exception):
    """No worker became free within the queue limit."""

    def __init__(self, waited: float) -> None:
        super().__init__(f"no computation worker was free within {waited:g} s")
        self.waited = waited


class _Crashed(Exception):
    """The worker ended mid-job for a reason other than memory (internal: the job is retried)."""


# -- the worker process ---------------------------------------------------------------------------------------


def _send_frame(sock: socket.socket, data: bytes) -> None:
    sock.sendall(_FRAME.pack(len(data)))
    sock.sendall(data)


def _recv_exactly(sock: socket.socket, size: int) -> bytearray | None:
    buffer = bytearray(size)
    view = memoryview(buffer)
    got = 0
    while got < size:
        n = sock.recv_into(view[got:])
        if n == 0:
            return None  # the parent closed its end
        got += n
    return buffer


def _recv_frame(sock: socket.socket) -> bytearray | None:
    header = _recv_exactly(sock, _FRAME.size)
    return None if header is None else _recv_exactly(sock, _FRAME.unpack(header)[0])


def _serve(sock: socket.socket, warm_up: dict[str, Any] | None, memory_limit: int | None) -> None:  # in the worker
    try:
        from gearspace.api import jobs

        jobs.warm_up(warm_up)
        # What the engine holds from now on (modules, sympy's tables, the warm-up's caches) is never garbage: out
        # of the collector's sight, so that a collection of the oldest generation does not walk it every time.
        gc.collect()
        gc.freeze()
        _cap_data_segment(memory_limit)
        _send_frame(sock, pickle.dumps(("ready", None)))
        while True:
            frame = _recv_frame(sock)
            if frame is None:
                return
            kind, payload = pickle.loads(frame)
            # The job pauses the cyclic garbage collector (it allocates millions of objects); the collection that
            # follows the pause takes milliseconds with a large young generation. Paused until the reply is sent,
            # it runs before this worker waits for its next job instead of before the client gets its answer.
            with cyclic_gc_paused():
                try:
                    data = pickle.dumps(job_reply(kind, payload), protocol=pickle.HIGHEST_PROTOCOL)
                except MemoryError:
                    os._exit(MEMORY_EXIT)  # the parent reports the memory limit and replaces this worker
                except Exception as exc:  # a reply that cannot be pickled: report, keep serving
                    data = pickle.dumps(("error", f"{type(exc).__name__}: {exc}"))
                _send_frame(sock, data)
            _collect_young()
    except MemoryError:
        os._exit(MEMORY_EXIT)
    except (KeyboardInterrupt, BrokenPipeError, ConnectionResetError):
        return  # the server is stopping


def _collect_young() -> None:
    """Collect the young generations now (after the job's reply), if the job's allocations call for it.

    Left to the collector it would run at the first allocation of the next job. The oldest generation stays
    automatic (its collection is rare and also waits for a quarter of the old objects to be new).
    """
    counts, thresholds = gc.get_count(), gc.get_threshold()
    if counts[1] > thresholds[1]:
        gc.collect(1)
    elif counts[0] > thresholds[0]:
        gc.collect(0)


def job_reply(kind: str, payload: dict[str, Any]) -> tuple[str, Any]:
    """What a worker replies to a job: ``("ok", its answer)`` (``jobs.answer``), or ``("error", text)``.

    An exception is a bug: ``WorkerPool.run`` raises the text as WorkerFailed. A MemoryError propagates (the worker
    exits).
    """
    from gearspace.api import jobs

    try:
        return ("ok", jobs.answer(kind, payload))
    except MemoryError:
        raise
    except Exception as exc:  # report, keep serving
        return ("error", f"{type(exc).__name__}: {exc}")


def _cap_data_segment(limit: int | None) -> None:
    """Cap this worker's data segment (private writable memory, reserved or touched) below ``limit`` bytes.

    The cap is what the warmed-up worker has now, plus its remaining headroom under ``limit`` and a margin: the
    parent's watch of the resident memory stops it first, at ``limit``, unless memory grows faster than the watch
    looks.
    """
    if limit is None:
        return
    status = _proc_status("self")
    if status is None:
        return
    data, resident = status.get("VmData"), status.get("VmRSS")
    if data is None or resident is None:
        return
    cap = data + max(limit - resident, 0) + max(limit // 10, 32 * 2**20)
    _, hard = resource.getrlimit(resource.RLIMIT_DATA)
    if hard != resource.RLIM_INFINITY:
        cap = min(cap, hard)
    resource.setrlimit(resource.RLIMIT_DATA, (cap, hard))


def _proc_status(pid: str) -> dict[str, int] | None:
    """The ``Vm*`` sizes of /proc/<pid>/status, in bytes; None where there is no /proc."""
    try:
        with open(f"/proc/{pid}/status", encoding="ascii", errors="replace") as f:
            lines = f.read().splitlines()
    except OSError:
        return None
    sizes = {}
    for line in lines:
        key, _, value = line.partition(":")
        parts = value.split()
        if key.startswith("Vm") and len(parts) == 2 and parts[1] == "kB" and parts[0].isdigit():
            sizes[key] = int(parts[0]) * 1024
    return sizes


def resident_memory(pid: int) -> int | None:
    """Resident memory of a process in bytes (RSS, as ``top`` shows it); None if it is gone or there is no /proc."""
    try:
        with open(f"/proc/{pid}/statm", encoding="ascii") as f:
            return int(f.read().split()[1]) * _PAGE
    except (OSError, ValueError, IndexError):
        return None


def _of(request_id: str | None) -> str:
    """The end of a log line about a job: the request it computes for."""
    return f" (request {request_id})" if request_id else ""


# -- the pool -------------------------------------------------------------------------------------------------


class _Worker:
    def __init__(self, process: BaseProcess, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.process = process
        self.reader = reader
        self.writer = writer
        self.busy = False  # taken by a job (whose reply watch notices if it dies)
        self.watched = False  # its exit is watched while idle (loop.add_reader on its sentinel)

    @property
    def pid(self) -> int:
        return self.process.pid or 0


class WorkerPool:
    """The worker processes that compute the service's jobs, each job in one worker, within time and memory limits.

    Parameters
    ----------
    size
        The number of workers.
    timeout
        The time limit of a job in seconds.
    queue_timeout
        How long a job may wait for a free worker before PoolBusy, in seconds (None: twice ``timeout``, long
        enough for every worker to finish one job at the limit).
    memory_limit_mb
        The memory limit of a worker in MiB (None: no limit).
    warm_up
        The document a new worker computes before it takes jobs (None: a built-in one).
    """

    def __init__(
        self,
        size: int,
        timeout: float,
        queue_timeout: float | None = None,
        *,
        memory_limit_mb: int | None = None,
        warm_up: dict[str, Any] | None = None,
    ) -> None:
        self.size = size
        self.timeout = timeout
        # How long a job may wait for a free worker; by default long enough for every worker to
        # finish one job at the limit, so a queue behind slow jobs drains but never hangs.
        self.queue_timeout = queue_timeout if queue_timeout is not None else 2 * timeout
        self.memory_limit_mb = memory_limit_mb
        self.warm_up = warm_up  # the document a new worker computes before it takes jobs (None: a built-in one)
        self._context = multiprocessing.get_context("spawn")
        self._idle: asyncio.Queue[_Worker] = asyncio.Queue()
        self._all: set[_Worker] = set()
        self._starting: set[asyncio.Task[None]] = set()
        self._closed = False
        self.jobs = 0  # jobs run (each request that computes runs one; identical requests in flight share one)

    @property
    def memory_limit(self) -> int | None:
        """The memory limit of a worker in bytes (None: no limit)."""
        return None if self.memory_limit_mb is None else self.memory_limit_mb * 2**20

    async def start(self) -> None:
        """Start the workers, on the running event loop."""
        self._idle = asyncio.Queue()  # bound to the running event loop
        self._closed = False
        await asyncio.gather(*(self._add_worker() for _ in range(self.size)))

    async def close(self) -> None:
        """Stop every worker; the pool can be started again (an app may run several lifespans)."""
        self._closed = True
        for task in list(self._starting):
            task.cancel()
        for worker in list(self._all):
            self._kill(worker)
        self._idle = asyncio.Queue()

    @property
    def idle(self) -> int:
        """The number of workers free for a job."""
        return self._idle.qsize()

    @property
    def alive(self) -> int:
        """The number of worker processes alive."""
        return sum(1 for w in self._all if w.process.is_alive())

    async def run(self, kind: str, payload: dict[str, Any], request_id: str | None = None) -> Any:
        """Run a job in a worker and return its answer.

        Raises ComputationTimeout past the time limit, ComputationTooLarge past the memory limit, WorkerDied when the
        worker died and so did the one that took the job again, WorkerFailed when the job raised, PoolBusy when no
        worker is free in time. Cancelling it (a client that left) stops the worker.

        ``request_id`` (default: the request being served) goes into the log lines about the job.
        """
        rid = request_id if request_id is not None else current_request_id()
        extra = {"request_id": rid}
        frame = pickle.dumps((kind, payload), protocol=pickle.HIGHEST_PROTOCOL)
        first_death: str | None = None
        self.jobs += 1
        while True:
            worker = await self._take()
            try:
                status, value = await self._exchange(worker, frame, self.timeout, rid)
            except _Crashed as exc:
                self._replace(worker)
                if first_death is not None:
                    log.warning("worker %s ended during a job (%s) again%s", worker.pid, exc, _of(rid), extra=extra)
                    raise WorkerDied(
                        f"the worker process ended during the computation ({first_death}), and so did the one that "
                        f"took it again ({exc})"
                    ) from None
                first_death = str(exc)
                log.warning(
                    "worker %s ended during a job (%s); the job goes to another worker%s",
                    worker.pid,
                    exc,
                    _of(rid),
                    extra=extra,
                )
                continue
            except asyncio.CancelledError:
                log.info("job cancelled; worker %s stopped%s", worker.pid, _of(rid), extra=extra)
                self._replace(worker)
                raise
            except ComputationTimeout as exc:
                log.warning("worker %s: %s; stopping it%s", worker.pid, exc, _of(rid), extra=extra)
                self._replace(worker)
                raise
            except BaseException:
                self._replace(worker)
                raise
            self._make_idle(worker)
            if status != "ok":
                log.error("worker %s: the job failed: %s%s", worker.pid, value, _of(rid), extra=extra)
                raise WorkerFailed(value)
            return value

    def _make_idle(self, worker: _Worker) -> None:
        worker.busy = False
        if not worker.watched:
            # Its exit pipe becomes readable when it ends: an idle worker that dies (killed, a crash) is replaced at
            # once, so /api/health counts only live workers and the next job does not wait for the replacement.
            asyncio.get_running_loop().add_reader(worker.process.sentinel, self._ended_while_idle, worker)
            worker.watched = True
        self._idle.put_nowait(worker)

    def _ended_while_idle(self, worker: _Worker) -> None:
        self._unwatch(worker)
        if worker.busy or worker not in self._all:
            return  # a job has it (its reply watch reports the death) or it is already being replaced
        log.warning("worker %s ended while idle (exit status %s); replacing it", worker.pid, worker.process.exitcode)
        others = [w for w in (self._idle.get_nowait() for _ in range(self._idle.qsize())) if w is not worker]
        for other in others:
            self._idle.put_nowait(other)
        self._replace(worker)

    def _unwatch(self, worker: _Worker) -> None:
        if worker.watched:
            worker.watched = False
            with contextlib.suppress(RuntimeError, ValueError, OSError):  # the loop may be closed already
                asyncio.get_running_loop().remove_reader(worker.process.sentinel)

    async def _take(self) -> _Worker:
        try:
            async with asyncio.timeout(self.queue_timeout):
                while True:
                    worker = await self._idle.get()
                    if worker.process.is_alive():
                        worker.busy = True
                        return worker
                    self._replace(worker)  # died while idle (and not noticed yet): no job lost
        except TimeoutError:
            raise PoolBusy(self.queue_timeout) from None

    async def _exchange(
        self, worker: _Worker, frame: bytes | None, limit: float, request_id: str | None = None
    ) -> tuple[str, Any]:
        """Send ``frame`` (if any) and read the worker's reply whole, within ``limit`` seconds, watching its memory.

        Raises ComputationTimeout, ComputationTooLarge or _Crashed; the caller replaces the worker then.
        """
        loop = asyncio.get_running_loop()
        deadline = loop.time() + limit
        talk = asyncio.ensure_future(self._talk(worker, frame))
        try:
            while not talk.done():
                remaining = deadline - loop.time()
                if remaining <= 0:
                    raise ComputationTimeout(limit)
                await asyncio.wait({talk}, timeout=min(MEMORY_POLL, remaining))
                if not talk.done():
                    self._check_memory(worker, request_id)
        finally:
            if not talk.done():
                talk.cancel()
        try:
            reply: tuple[str, Any] = pickle.loads(talk.result())
        except (asyncio.IncompleteReadError, ConnectionError, OSError) as exc:
            raise await self._death(worker, exc, request_id) from None
        return reply

    @staticmethod
    async def _talk(worker: _Worker, frame: bytes | None) -> bytes:
        if frame is not None:
            worker.writer.write(_FRAME.pack(len(frame)))
            worker.writer.write(frame)
            await worker.writer.drain()
        header = await worker.reader.readexactly(_FRAME.size)
        return await worker.reader.readexactly(_FRAME.unpack(header)[0])

    def _check_memory(self, worker: _Worker, request_id: str | None = None) -> None:
        limit = self.memory_limit
        if limit is None or self.memory_limit_mb is None:
            return
        used = resident_memory(worker.pid)
        if used is not None and used > limit:
            log.warning(
                "worker %s uses %.1f MB, past its limit of %d MB; stopping it%s",
                worker.pid,
                used / 2**20,
                limit >> 20,
                _of(request_id),
                extra={"request_id": request_id},
            )
            raise ComputationTooLarge(self.memory_limit_mb, used)

    async def _death(self, worker: _Worker, exc: BaseException, request_id: str | None = None) -> Exception:
        """Why the worker's connection ended: the memory limit, or a crash (to retry)."""
        code = worker.process.exitcode
        for _ in range(100):  # its end of the socket closes as it exits; its status follows at once
            if code is not None:
                break
            await asyncio.sleep(0.01)
            code = worker.process.exitcode
        if self.memory_limit_mb is not None and code in (MEMORY_EXIT, -signal.SIGABRT):
            log.warning(
                "worker %s ran out of memory (exit status %s)%s",
                worker.pid,
                code,
                _of(request_id),
                extra={"request_id": request_id},
            )
            return ComputationTooLarge(self.memory_limit_mb)
        if code is None:
            return _Crashed(f"it closed its connection: {exc}")
        if code < 0:
            with contextlib.suppress(ValueError):
                return _Crashed(f"killed by {signal.Signals(-code).name}")
            return _Crashed(f"killed by signal {-code}")
        return _Crashed(f"exit status {code}")

    def _replace(self, worker: _Worker) -> None:
        self._kill(worker)
        if self._closed:
            return  # a job cancelled as the server stops: no replacement
        task = asyncio.get_running_loop().create_task(self._add_worker_retrying())
        self._starting.add(task)
        task.add_done_callback(self._starting.discard)

    async def _add_worker_retrying(self) -> None:
        """Start a replacement, trying again (with growing pauses) until one starts."""
        delay = 0.5
        while True:
            try:
                await self._add_worker()
                return
            except Exception:
                log.exception("a replacement worker failed to start; trying again in %.1f s", delay)
                await asyncio.sleep(delay)
                delay = min(delay * 2, 30.0)

    async def _add_worker(self) -> None:
        parent, child = socket.socketpair()
        process = self._context.Process(
            target=_serve, args=(child, self.warm_up, self.memory_limit), daemon=True, name="gearspace-worker"
        )
        try:
            process.start()
        finally:
            child.close()
        try:
            reader, writer = await asyncio.open_connection(sock=parent, limit=2**20)
        except BaseException:
            parent.close()
            process.kill()
            raise
        worker = _Worker(process, reader, writer)
        self._all.add(worker)
        # Ready once it has imported the engine and computed a small model, so no job pays for a cold start.
        try:
            await self._exchange(worker, None, START_LIMIT)
        except ComputationTooLarge as exc:
            self._kill(worker)
            reached = f" (it reached {exc.used / 2**20:.0f} MB)" if exc.used is not None else ""
            raise WorkerFailed(
                f"a warmed-up worker needs more memory than GEARSPACE_WORKER_MEMORY_MB={exc.limit_mb} allows{reached}"
            ) from None
        except ComputationTimeout:
            self._kill(worker)
            raise WorkerFailed(f"a worker process did not start within {START_LIMIT:g} s") from None
        except _Crashed as exc:
            self._kill(worker)
            raise WorkerFailed(f"a worker process ended while starting: {exc}") from None
        except BaseException:
            self._kill(worker)
            raise
        self._make_idle(worker)
        log.info("worker %s ready", worker.pid)

    def _kill(self, worker: _Worker) -> None:
        self._unwatch(worker)
        self._all.discard(worker)
        worker.process.kill()
        worker.process.join(timeout=5)
        worker.writer.close()
