"""Execution of study points: in-process, on local cores, or on a Dask cluster, with one code path.

Every backend is a :class:`concurrent.futures.Executor`:

* in-process: :class:`InlineExecutor` (computes on ``submit``);
* local cores: :class:`concurrent.futures.ProcessPoolExecutor` (workers ignore Ctrl-C, so the
  main process handles it);
* Dask: ``distributed.Client(address).get_executor()``.

:func:`map_points` submits the points that are not in the cache, in batches of points on a pool or
a cluster (one task computes a batch, so the process start, the imports and the base case of a
study are paid once per worker, not per point), writes each result to the cache as its batch
completes, reports progress and returns the results in the order of the points. Ctrl-C cancels
the batches not yet started and re-raises :class:`KeyboardInterrupt`; what finished stays in the
cache.

A study step gets its backend from the current :class:`ExecutionSession` (a context variable set
by the CLI or the API), so the case file says *what* to compute and the command line *where*.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextvars
import multiprocessing
import os
import signal
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from ..progress import Progress, ProgressSink
from .cache import PointCache

#: the result type of a study's point function
R = TypeVar("R")


class InlineExecutor(cf.Executor):
    """An executor that runs each call in the calling thread when it is submitted."""

    def submit(self, fn: Callable, /, *args: Any, **kwargs: Any) -> cf.Future:
        future: cf.Future = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except KeyboardInterrupt:
            raise
        except BaseException as exc:  # noqa: BLE001 - delivered through the future, like a pool
            future.set_exception(exc)
        return future


def ignore_sigint() -> None:
    """Worker initializer: Ctrl-C is the main process's business (clean cancel, cache kept)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def process_pool(workers: int, fork: bool = False) -> cf.ProcessPoolExecutor:
    """A process pool of ``workers`` processes whose workers ignore SIGINT.

    ``fork=True`` starts them with the ``fork`` start method where the platform has it (:func:`can_fork`):
    a worker is then a copy of this process, with the take-off kernel, the imports and the base problems
    of the studies already in memory, so a pool pays from a few points on (the automatic workers of a
    case run, :data:`AUTO`); otherwise the platform's default start method.
    """
    context = multiprocessing.get_context("fork") if fork and can_fork() else None
    return cf.ProcessPoolExecutor(max_workers=workers, initializer=ignore_sigint, mp_context=context)


#: ``ExecutionSettings.workers`` meaning "as many as pay": the usable cores (:func:`auto_workers`) for the
#: studies of at least :data:`MIN_POOL_POINTS` points to compute, on forked workers; in-process otherwise
AUTO = 0
#: fewest points to compute for which the automatic workers start a pool (below, in-process)
MIN_POOL_POINTS = 4


def can_fork() -> bool:
    """Whether worker processes can be forked here: Linux (fork is not safe on macOS, absent on Windows)."""
    import sys

    return sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()


def auto_workers() -> int:
    """The workers of :data:`AUTO`: the cores this process may use where workers can be forked, else 1."""
    if not can_fork():
        return 1
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    return max(1, cores)


def _same(result: Any) -> Any:
    return result


def evaluate_batch(fn: Callable[[Any], R], points: Sequence[Any]) -> list[R]:
    """``[fn(p) for p in points]``: one task of a pool or a cluster computes a batch of points."""
    return [fn(p) for p in points]


#: most points in one batch: a batch reports progress and reaches the cache when it is complete
MAX_BATCH = 256
#: batches per worker: a few, so that workers finishing unevenly leave a short tail
BATCHES_PER_WORKER = 4


def batch_size(n: int, parallelism: int) -> int:
    """Points per batch for ``n`` points on ``parallelism`` workers: a few chunks of consecutive points
    per worker (:data:`BATCHES_PER_WORKER`), at most :data:`MAX_BATCH`.

    A task carries a chunk, not a point: the pickling of the study's base case, the task's round trip
    and the worker's first use of the base problem are paid per chunk, and the points of a chunk come
    in order, so each one's VR search starts from its neighbour's (:attr:`~tocert.studies.points.Point.warm_start`).
    """
    per_worker = -(-n // max(1, parallelism))
    return max(1, min(MAX_BATCH, -(-per_worker // BATCHES_PER_WORKER)))


def executor_parallelism(executor: cf.Executor | None, default: int) -> int:
    """Workers computing at once on ``executor``: a Dask client's threads, a pool's processes, else ``default``."""
    client = getattr(executor, "_client", None)
    if client is not None and hasattr(client, "nthreads"):
        try:
            return max(1, sum(client.nthreads().values()))
        except Exception:  # noqa: BLE001 - a cluster that does not answer: the default
            return max(1, default)
    return max(1, getattr(executor, "_max_workers", None) or default)


def map_points(fn: Callable[[Any], R], points: Sequence[Any],
               executor: cf.Executor | Callable[[int], cf.Executor] | None = None, *,
               cache: PointCache | None = None, progress: ProgressSink | None = None, label: str = "points",
               max_in_flight: int | None = None, encode: Callable[[R], dict] = _same,
               decode: Callable[[dict], R] = _same, batch: int = 1) -> list[R]:
    """Evaluate ``fn(point)`` for each point on ``executor``; results in the order of ``points``.

    Parameters
    ----------
    fn : module-level function of one point returning a picklable result
    points : objects with a ``key`` attribute (content hash) when ``cache`` is given
    executor : any :class:`concurrent.futures.Executor`; ``None`` runs in-process; or a function of the
        number of points to compute (those not in the cache) returning the executor, called once
    cache : results are read from it before and written to it as each batch completes
    progress : called with a :class:`~tocert.progress.Progress` (``label``, points done and
        cached, elapsed time) before the first point and after each batch
    label : name of the study for the progress display
    max_in_flight : most batches submitted and not finished at once (default: all)
    encode, decode : a result to the JSON mapping the cache stores (``{"status": "ok", ...}``)
        and back (default: results are such mappings already)
    batch : points per task (:func:`evaluate_batch`); in-process every point is its own batch

    Raises
    ------
    KeyboardInterrupt
        After cancelling the batches not yet started; finished points are in the cache.
    """
    n = len(points)
    results: list[R | None] = [None] * n
    todo: list[int] = []
    n_cached = 0
    for i, p in enumerate(points):
        hit = cache.get(p.key) if cache is not None else None
        if hit is not None:
            results[i] = decode(hit)
            n_cached += 1
        else:
            todo.append(i)
    if executor is None:
        executor = InlineExecutor()
    elif not isinstance(executor, cf.Executor):
        executor = executor(len(todo))
    start = time.perf_counter()
    done = n_cached
    if progress:
        progress(Progress(done, n, "", label, n_cached, 0.0))
    # in-process, a point is computed when submitted: one at a time, so progress is per point
    inline = isinstance(executor, InlineExecutor)
    size = 1 if inline else max(1, batch)
    batches = [todo[k:k + size] for k in range(0, len(todo), size)]
    window = 1 if inline else (max_in_flight or len(batches) or 1)
    pending: dict[cf.Future, list[int]] = {}
    queue = iter(batches)
    try:
        while True:
            while len(pending) < window:
                nxt = next(queue, None)
                if nxt is None:
                    break
                task: cf.Future = (executor.submit(fn, points[nxt[0]]) if size == 1
                                   else executor.submit(evaluate_batch, fn, [points[i] for i in nxt]))
                pending[task] = nxt
            if not pending:
                break
            finished, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
            for fut in finished:
                idx = pending.pop(fut)
                out: list[R] = [fut.result()] if size == 1 else fut.result()
                for i, result in zip(idx, out, strict=True):
                    results[i] = result
                    if cache is not None:
                        cache.put(points[i].key, encode(result))
                done += len(idx)
                if progress:
                    progress(Progress(done, n, "", label, n_cached, time.perf_counter() - start))
    except BaseException:
        for fut in pending:
            fut.cancel()
        raise
    return results  # type: ignore[return-value]


@dataclass
class ExecutionSettings:
    """Where and how study points run.

    Attributes
    ----------
    workers : local processes; 1 runs in-process; :data:`AUTO` (0): :func:`auto_workers` forked processes
        for a study with at least :data:`MIN_POOL_POINTS` points to compute, in-process for fewer (the
        default of ``tocert run``)
    scheduler : address of a Dask scheduler (``tcp://host:8786``); overrides ``workers``
    cache_root : cache folder; ``None``: :func:`tocert.cachedir.cache_root`
    use_cache : read and write the point cache
    progress : progress callback (the CLI's rich bar); ``None``: the step's status messages
    lean : lean study points (:class:`tocert.studies.points.PointFactory`): the swept values
        applied to the validated base case and problem, only what the outputs need computed;
        ``False``: every point re-validated and computed in full (the reference path)
    batch : points per task on a pool or a cluster; ``None``: :func:`batch_size`; 1: one task
        per point
    warm_start : the VR of 25.107(e) of sweep points searched from the neighbouring point's
        (:func:`tocert.studies.sweep.warm_start`); ``None``: for sweeps of many points
    """

    workers: int = 1
    scheduler: str | None = None
    cache_root: Path | None = None
    use_cache: bool = True
    progress: ProgressSink | None = None
    lean: bool = True
    batch: int | None = None
    warm_start: bool | None = None


class ExecutionSession:
    """Settings plus a lazily started executor, shared by all studies of a run and shut down at its end."""

    def __init__(self, settings: ExecutionSettings | None = None, executor: cf.Executor | None = None) -> None:
        self.settings = settings or ExecutionSettings()
        self._executor = executor
        self._owned: list[Callable[[], None]] = []
        #: the local processes of ``settings.workers`` (:func:`auto_workers` for :data:`AUTO`)
        self.workers = auto_workers() if self.settings.workers == AUTO else max(1, self.settings.workers)
        #: workers computing at once (the Dask cluster's threads, a given pool's processes, else
        #: :attr:`workers`)
        self.parallelism = executor_parallelism(executor, self.workers)

    @property
    def cache(self) -> PointCache | None:
        return PointCache(self.settings.cache_root) if self.settings.use_cache else None

    @property
    def description(self) -> str:
        s = self.settings
        if self._executor is not None and not isinstance(self._executor, InlineExecutor):
            return type(self._executor).__name__
        if s.scheduler:
            return f"Dask scheduler {s.scheduler}"
        return f"{self.workers} local processes" if self.workers > 1 else "in-process"

    def executor(self) -> cf.Executor:
        if self._executor is None:
            s = self.settings
            if s.scheduler:
                from distributed import Client

                client = Client(s.scheduler)
                self._executor = client.get_executor()
                self._owned.append(client.close)
                self.parallelism = max(1, sum(client.nthreads().values()))
            elif self.workers > 1:
                pool = process_pool(self.workers, fork=s.workers == AUTO)
                self._executor = pool
                self._owned.append(lambda: pool.shutdown(wait=True, cancel_futures=True))
            else:
                self._executor = InlineExecutor()
        return self._executor

    def map(self, fn: Callable[[Any], R], points: Sequence[Any], label: str,
            message: Callable[[str], None] | None = None, *, encode: Callable[[R], dict] = _same,
            decode: Callable[[dict], R] = _same, progress: ProgressSink | None = None,
            cached: bool = True) -> list[R]:
        """:func:`map_points` on this session's executor, cache and progress display.

        ``progress`` replaces the session's display and ``message`` lines; ``cached=False`` leaves the point
        cache out (work items without a content hash: :func:`map_on_session`)."""
        if progress is None:
            progress = self.settings.progress
            message = message or _POINT_MESSAGES.get()
            if progress is None and message is not None:
                progress = status_message(message)
        batch = self.settings.batch or batch_size(len(points), self.parallelism)
        return map_points(fn, points, self._executor_for, cache=self.cache if cached else None, progress=progress,
                          label=label, max_in_flight=max(8, 4 * self.parallelism), encode=encode, decode=decode,
                          batch=batch)

    def _executor_for(self, todo: int) -> cf.Executor:
        """The executor of a study with ``todo`` points to compute: in-process for automatic workers and fewer
        than :data:`MIN_POOL_POINTS` (a pool would not pay), else :meth:`executor`."""
        if (self.settings.workers == AUTO and self._executor is None and not self.settings.scheduler
                and todo < MIN_POOL_POINTS):
            return InlineExecutor()
        return self.executor()

    def close(self) -> None:
        while self._owned:
            self._owned.pop()()


def map_on_session(fn: Callable[[Any], R], items: list[Any], label: str,
                   message: Callable[[str], None] | None = None) -> list[R]:
    """``fn`` of each item on the current session's workers (:meth:`ExecutionSession.map`, without the point
    cache), in order, with a progress line ``label: done/total`` at each tenth of the items
    (:attr:`tocert.pipeline.Context.map_tasks`).

    Parameters
    ----------
    fn : module-level function of one item returning a picklable result
    items : the work items (picklable)
    label : what the progress lines name
    message : called with each progress line
    """
    every = max(1, len(items) // 10)

    def progress(p: Progress) -> None:
        if message is not None and p.done and (p.done == p.total or p.done % every == 0):
            message(f"{label}: {p.done}/{p.total}")

    return current_session().map(fn, items, label, progress=progress, cached=False)


def status_message(message: Callable[[str], None]) -> ProgressSink:
    """A progress sink writing one status line per record: done/total, rate and ETA."""
    def progress(p: Progress) -> None:
        eta = p.eta
        eta_text = f", ETA {eta:.0f} s" if eta == eta else ""
        message(f"{p.label}: {p.done}/{p.total} points ({p.cached} cached), {p.rate:.2f} points/s{eta_text}")
    return progress


_POINT_MESSAGES: contextvars.ContextVar[Callable[[str], None] | None] = contextvars.ContextVar(
    "tocert_point_messages", default=None)


@contextmanager
def point_messages(message: Callable[[str], None] | None) -> Iterator[None]:
    """Inside the block, study points without a progress display of their own (no
    :attr:`ExecutionSettings.progress`, no ``message`` of their study) write their status lines to
    ``message``: a case run shows them as details of the study's stage (:func:`tocert.run.run_analyses`)."""
    token = _POINT_MESSAGES.set(message)
    try:
        yield
    finally:
        _POINT_MESSAGES.reset(token)


_SESSION: contextvars.ContextVar[ExecutionSession | None] = contextvars.ContextVar("tocert_study_session",
                                                                                   default=None)


def current_session() -> ExecutionSession:
    """The session of the current run (in-process with the default cache when none is set)."""
    s = _SESSION.get()
    return s if s is not None else ExecutionSession(ExecutionSettings(
        use_cache=os.environ.get("TOCERT_NO_CACHE", "") == ""))


@contextmanager
def execution(settings: ExecutionSettings | None = None, executor: cf.Executor | None = None
              ) -> Iterator[ExecutionSession]:
    """Run the studies inside the block with these settings (or this executor); cleans up after."""
    session = ExecutionSession(settings, executor)
    token = _SESSION.set(session)
    try:
        yield session
    finally:
        _SESSION.reset(token)
        session.close()
