"""Where independent episodes run: in this process, in a pool of worker processes, or on a Ray cluster.

DAgger's rollouts within one iteration, the directions of an evaluation and the runs of a bench
are independent of each other (thesis §4.5.1 solved each training direction on its own
processor). Every backend maps a module-level function `fn(context, item)` over items and
returns the results in the order of the items; the context (worlds, tasks, the model's layout)
goes to each worker once, and each item carries everything else that decides its outcome,
seeds included. So a result never depends on how many workers there were or which ran what.
"""

from __future__ import annotations

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable, Iterable, Iterator, Optional

INSTALL_RAY = "pip install -e '.[cluster]' (or pip install 'ray>=2.9')"


class BackendError(ValueError):
    """A backend that cannot be used as asked (bad --jobs, Ray not installed or not reachable)."""


def default_jobs() -> int:
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


@dataclass(frozen=True)
class Workers:
    """How to spread episodes: `jobs` local processes, or the Ray cluster at `ray` (an address
    for `ray.init`: "auto" for a running cluster, "local" for a new one on this machine)."""

    jobs: int = 1
    ray: Optional[str] = None

    def __post_init__(self):
        if not isinstance(self.jobs, int) or self.jobs < 1:
            raise BackendError(f"--jobs must be a whole number of at least 1, got {self.jobs!r}")

    @contextmanager
    def open(self, context=None) -> Iterator["Backend"]:
        if self.ray is not None:
            backend = RayCluster(self.ray, context)
        elif self.jobs > 1:
            backend = ProcessPool(self.jobs, context)
        else:
            backend = Serial(context)
        try:
            yield backend
        finally:
            backend.close()


def add_arguments(parser) -> None:
    """`--jobs` and `--ray` for every command that runs episodes."""
    parser.add_argument("--jobs", type=int, default=default_jobs(),
                        help="worker processes for the episodes (default: this machine's cores, %(default)s)")
    parser.add_argument("--ray", default=None, metavar="ADDRESS",
                        help="run the episodes on the Ray cluster at ADDRESS ('auto': the running one, 'local': a new "
                             f"one here); needs the cluster extra: {INSTALL_RAY}")


def from_args(args) -> Workers:
    """The flags' workers; BackendError (naming the fix) when Ray is asked for and not installed."""
    workers = Workers(int(args.jobs), args.ray)
    if workers.ray is not None:
        _import_ray()
    return workers


def _import_ray():
    try:
        import ray
    except ImportError:
        raise BackendError(f"--ray needs Ray, which is not installed: {INSTALL_RAY}") from None
    return ray


class Backend:
    def map(self, fn: Callable, items: Iterable) -> Iterator:
        raise NotImplementedError

    def close(self) -> None:
        pass


class Serial(Backend):
    """Everything in this process, one item after another."""

    def __init__(self, context=None):
        self.context = context

    def map(self, fn, items):
        return (fn(self.context, item) for item in items)


_CONTEXT = None   # the context of the pool this worker process serves


def _install(context) -> None:
    global _CONTEXT
    _CONTEXT = context


def _call(job):
    fn, item = job
    return fn(_CONTEXT, item)


class ProcessPool(Backend):
    """`jobs` worker processes on this machine, each given the context once when it starts.

    Workers come from a fork server, not a fork of this process: a forked child would share this
    process's open WordNet files, and reads from two processes through one file offset corrupt
    each other."""

    def __init__(self, jobs: int, context=None):
        self.pool = ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("forkserver"),
                                        initializer=_install, initargs=(context,))

    def map(self, fn, items):
        return self.pool.map(_call, [(fn, item) for item in items], chunksize=1)

    def close(self) -> None:
        self.pool.shutdown(cancel_futures=True)


_RAY_CONTEXTS: dict = {}   # object-store id → the context, in each Ray worker


def _ray_call(fn, boxed, item):
    """Runs on a Ray worker. The context comes boxed in a list so that Ray hands over its reference,
    and each worker fetches and unpickles it once rather than once per item."""
    import ray

    ref = boxed[0]
    key = ref.hex()
    if key not in _RAY_CONTEXTS:
        _RAY_CONTEXTS.clear()
        _RAY_CONTEXTS[key] = ray.get(ref)
    return fn(_RAY_CONTEXTS[key], item)


class RayCluster(Backend):
    """The same items as Ray tasks; the context is put in the cluster's object store once."""

    def __init__(self, address: str, context=None):
        self.ray = ray = _import_ray()
        if not ray.is_initialized():
            try:
                if address == "local":
                    ray.init(include_dashboard=False, log_to_driver=False)
                else:
                    ray.init(address=address, log_to_driver=False)
            except (ConnectionError, RuntimeError, ValueError) as exc:
                raise BackendError(f"--ray {address}: cannot join the Ray cluster ({exc})") from None
        self.context = [ray.put(context)]
        self.remote = ray.remote(_ray_call)

    def map(self, fn, items):
        futures = [self.remote.remote(fn, self.context, item) for item in items]
        return (self.ray.get(f) for f in futures)
