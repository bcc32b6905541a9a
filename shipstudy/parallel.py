"""Independent tasks run in parallel on Dask: the study's one engine for "do this for each of these".

:func:`map_tasks` ``(fn, items, workers=None, desc, progress, label) -> [fn(item) for item in items]``
computes the same list as the loop it stands for, on several processes. The agents' trainings
(:func:`shipstudy.agents.registry.build_all`) and the evaluations
(:func:`shipstudy.evaluation.runner.evaluate_all`) run on it.

**Why Dask** (``dask.distributed``): it is an existing, well-kept engine rather than a process
pool of our own, and the same code runs on a laptop and on a cluster. With ``workers > 1`` the
tasks run on a :class:`distributed.LocalCluster` of that many processes (one thread each, no
dashboard, quiet logs), made by the first call that needs it and kept for the later calls of the
same process (a notebook maps tasks several times), closed when the process exits, when a call
needs more workers than it has, or when the package's source has changed since its workers started
(:func:`package_fingerprint`: a worker keeps the code it first imported, and an edited module would
otherwise run old in the workers and new here). When the environment
variable ``SHIPSTUDY_SCHEDULER`` holds a scheduler's address (``tcp://host:8786``), they run on
that cluster instead; its workers must import the same ``shipstudy`` and see the same data folder
(a shared file system). With ``workers <= 1`` (the default) and no scheduler address the tasks run
in this process, one after the other, with no cluster and no overhead (``workers=0``: here, even
with a scheduler address). Inside a Dask worker (a task that maps tasks of its own) they run in
that worker, too. A script that starts workers needs the ``if __name__ == "__main__":`` guard (the
workers are spawned, and import the script's module). A local cluster costs seconds: about 1.5 s
(one worker) to 3.5 s (two) to start on the study's two busy cores, up to 4 s to close once its
workers have loaded torch, and each worker imports what its tasks need (torch: several seconds);
kept from call to call, these are paid once per process.

**Results do not depend on the number of workers**: every task's randomness comes from its own
seed (carried by its item), never from a stream shared between tasks or from which process runs
it, and the results are gathered in the order the items were given, whatever the order they
finish in. A task must therefore not rely on state left by an earlier task in the same process.

**What an item carries.** Each item is pickled with its task (tens of kB cost nothing). A task
that loads something costly by name does the load again in every task: load it once in the caller
and put the object in the items (:func:`shipstudy.evaluation.runner.evaluate_all` sends each task
its agent, already loaded, since loading ``irl-dqn`` runs the reward selection again, tens of seconds).

**Threads.** The machine has few cores: each worker process runs torch, numba and the BLAS on
one thread (:data:`THREAD_VARIABLES`, set before the worker process starts), so that ``n``
workers use ``n`` cores. The parent's ``PROFILE`` and ``SHIPSTUDY_*`` variables (profile, data
folders) reach every worker (:func:`worker_environment`), with each task as well, so that a
worker of a remote cluster reads the same profile as the caller.

**Errors.** A task's exception is raised again here naming the task (:func:`map_tasks`'s
``label``): an :class:`~shipstudy.errors.InputError` stays one (the command line prints it on
one line), any other becomes a :class:`TaskError` chained to it; the tasks not yet run are
cancelled.
"""

from __future__ import annotations

import atexit
import contextlib
import hashlib
import logging
import os
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

from shipstudy.errors import InputError

SCHEDULER_VARIABLE = "SHIPSTUDY_SCHEDULER"
"""The environment variable holding a Dask scheduler's address (``tcp://host:8786``); unset or empty:
a local cluster per call."""
THREAD_VARIABLES = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
                    "NUMBA_NUM_THREADS": "1"}
"""Thread counts of every worker process (torch's and the BLAS's OpenMP, MKL, numba): one core each."""
CONNECT_TIMEOUT_S = 20.0
"""How long to try to reach the scheduler at ``$SHIPSTUDY_SCHEDULER`` [s]."""
PASSED_PREFIXES = ("PROFILE", "SHIPSTUDY_")
"""The caller's environment variables that reach the workers: names equal to or starting with these."""


class TaskError(RuntimeError):
    """A task of :func:`map_tasks` failed; the message names it, ``__cause__`` is the task's exception."""

    def __init__(self, message: str, label: str, index: int):
        super().__init__(message)
        self.label = label
        """The task's label (see :func:`map_tasks`)."""
        self.index = index
        """The task's position in ``items``."""


def scheduler_address() -> str | None:
    """The scheduler address in ``$SHIPSTUDY_SCHEDULER`` (None when unset or empty)."""
    return os.environ.get(SCHEDULER_VARIABLE, "").strip() or None


def worker_environment() -> dict[str, str]:
    """The environment variables set in every worker: :data:`THREAD_VARIABLES` and the caller's
    ``PROFILE`` / ``SHIPSTUDY_*`` (:data:`PASSED_PREFIXES`), ``SHIPSTUDY_SCHEDULER`` left out."""
    passed = {k: v for k, v in os.environ.items() if k.startswith(PASSED_PREFIXES) and k != SCHEDULER_VARIABLE}
    return {**passed, **THREAD_VARIABLES}


def runs_in_process(workers: int | None = None, n_tasks: int | None = None) -> bool:
    """Whether :func:`map_tasks` with these ``workers`` (and ``n_tasks`` tasks) runs in this process.

    True with ``workers <= 0``, inside a Dask worker, and, without a scheduler address, when fewer
    than two workers would run (``workers``, None meaning one, capped by ``n_tasks``).
    """
    if (workers is not None and workers <= 0) or _in_dask_worker():
        return True
    if scheduler_address():
        return False
    n = 1 if workers is None else int(workers)
    return min(n, n_tasks if n_tasks is not None else n) <= 1


def map_tasks(fn: Callable[[Any], Any], items: Iterable, workers: int | None = None, desc: str = "tasks",
              progress: bool = True, label: Callable[[Any], str] | None = None) -> list:
    """``[fn(item) for item in items]``, the items as tasks on ``workers`` Dask worker processes.

    Args:
        fn: called once per item, as ``fn(item)``; sent to the workers by cloudpickle (a function of
            a module, a lambda, a :func:`functools.partial`); it must take its randomness from its
            item (a seed), not from state shared between tasks.
        items: the tasks' arguments (each picklable); the tasks are started in this order.
        workers: worker processes of the local cluster, capped by the number of items (more than
            the cores only oversubscribe them); ``1`` or None (default): run in this process.
            Ignored when ``$SHIPSTUDY_SCHEDULER`` holds an address (that cluster's workers run the
            tasks), except ``0`` (or less): always in this process (for tasks that must share this
            process's state).
        desc: the progress bar's title, also in error messages.
        progress: a tqdm bar over the completed tasks.
        label: names a task from its item, in the bar and in errors (default: ``repr``, shortened).

    Returns:
        The results, in the order of ``items`` (the same for any number of workers).

    Raises:
        TaskError: a task raised; the message names the task and the error (``__cause__``: the
            task's exception). An :class:`~shipstudy.errors.InputError` of a task is raised as an
            ``InputError`` prefixed with the task's label.
        InputError: ``$SHIPSTUDY_SCHEDULER`` names no reachable scheduler.
    """
    from shipstudy.progress import progress_bar

    items = list(items)
    labels = [(label or _short_repr)(item) for item in items]
    if not items:
        return []
    in_process = runs_in_process(workers, len(items))
    n_workers = 1 if in_process else min(int(workers or 1), len(items))
    where = "in this process" if in_process else (f"on {scheduler_address()}" if scheduler_address()
                                                   else f"{n_workers} workers")
    with progress_bar(total=len(items), desc=f"{desc} ({where})", progress=progress) as bar:
        if in_process:
            return list(_run_here(fn, items, labels, desc, bar))
        with _client(n_workers) as client:
            return _run_on(client, fn, items, labels, desc, bar)


# --- the two ways of running ------------------------------------------------------------------

def _run_here(fn, items, labels, desc, bar) -> Iterator:
    for i, item in enumerate(items):
        try:
            result = fn(item)
        except Exception as error:
            raise _named(error, desc, labels[i], i) from error
        bar.set_postfix_str(labels[i], refresh=False)
        bar.update()
        yield result


def _run_on(client, fn, items, labels, desc, bar) -> list:
    """Submit every item (the first with the highest priority), gather the results in submission order."""
    from distributed import as_completed

    env = worker_environment()
    futures = [client.submit(_call, fn, item, env, priority=len(items) - i, key=f"{desc}-{i}-{os.urandom(4).hex()}")
               for i, item in enumerate(items)]  # a key of its own: equal items are still separate tasks
    index = {future.key: i for i, future in enumerate(futures)}
    results: list = [None] * len(items)
    try:
        for future in as_completed(futures, loop=client.loop):
            i = index[future.key]
            try:
                results[i] = future.result()  # a task's error is raised here, with the worker's traceback
            except Exception as error:
                raise _named(error, desc, labels[i], i) from error
            bar.set_postfix_str(labels[i], refresh=False)
            bar.update()
    finally:
        client.cancel([f for f in futures if not f.done()])
    return results


def _call(fn, item, env: dict[str, str]):
    """A task, on a worker: the caller's environment first (for a remote worker), then ``fn(item)``.

    numba and torch read their thread counts when imported: in a worker that imported them before
    (unpickling a task whose module imports them, on a cluster started without
    :data:`THREAD_VARIABLES`), the counts are set here too.
    """
    import sys

    os.environ.update(env)
    threads = int(env.get("NUMBA_NUM_THREADS", "0") or 0)
    if threads > 0 and "numba" in sys.modules:
        import numba

        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    if threads > 0 and "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(threads)
    return fn(item)


def _named(error: BaseException, desc: str, label: str, index: int) -> Exception:
    if isinstance(error, InputError):
        return InputError(f"{label}: {error}")
    return TaskError(f"{desc}: task {label} failed: {type(error).__name__}: {error}", label, index)


def _short_repr(item, width: int = 60) -> str:
    text = repr(item)
    return text if len(text) <= width else text[: width - 3] + "..."


def _in_dask_worker() -> bool:
    import sys

    if "distributed" not in sys.modules:  # never imported: not a worker (and no import cost)
        return False
    from distributed import get_worker

    try:
        get_worker()
    except ValueError:
        return False
    return True


# --- the cluster ----------------------------------------------------------------------------------

_LOCAL: dict = {}
"""The local cluster kept for this process's calls: ``{"cluster", "client", "workers", "code"}`` (empty: none yet;
``code``: the :func:`package_fingerprint` its workers started with)."""


@contextlib.contextmanager
def _client(n_workers: int):
    """A Dask client: on ``$SHIPSTUDY_SCHEDULER``'s cluster if set, else on this process's local
    cluster of at least ``n_workers`` processes (made, or made again larger, when needed)."""
    from distributed import Client

    address = scheduler_address()
    if address:
        try:
            client = Client(address, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
        except (OSError, TimeoutError) as error:
            raise InputError(f"{SCHEDULER_VARIABLE}={address!r}: no Dask scheduler answers there ({error})") from None
        with client:
            yield client
        return
    yield _local_client(n_workers)


def package_fingerprint(root: Path | None = None) -> str:
    """SHA-256 over the names and bytes of the package's source files (every ``*.py`` under ``root``, default
    ``shipstudy/``): what the workers of a kept cluster imported (each file hashed once while it stays as
    it is, :func:`shipstudy.filecache.sha256`)."""
    from shipstudy import filecache

    root = Path(root) if root is not None else Path(__file__).resolve().parent
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        h.update(f"{path.relative_to(root).as_posix()}\0{filecache.sha256(path)}\n".encode())
    return h.hexdigest()


def _local_client(n_workers: int):
    """The client of the kept local cluster, started (again) when there is none, it has fewer than
    ``n_workers`` workers, it is not running, or the package's source changed since it started."""
    from distributed import Client

    kept, code = _LOCAL, package_fingerprint()
    if kept and (kept["workers"] < n_workers or kept["client"].status != "running" or kept["code"] != code):
        close_local_cluster()
    if not kept:
        cluster = _local_cluster(n_workers)
        kept.update(cluster=cluster, client=Client(cluster, set_as_default=False), workers=n_workers, code=code)
    return kept["client"]


@atexit.register
def close_local_cluster() -> None:
    """Close the kept local cluster, if any (at exit; a call needing more workers does it too)."""
    if not _LOCAL:
        return
    client, cluster = _LOCAL.pop("client"), _LOCAL.pop("cluster")
    _LOCAL.clear()
    with contextlib.suppress(Exception):
        client.close()
    with contextlib.suppress(Exception):
        cluster.close()


def _local_cluster(n_workers: int):
    """A :class:`distributed.LocalCluster` of ``n_workers`` single-threaded processes.

    The thread variables must be in a process's environment before it starts (the BLAS reads them
    when numpy is imported): they are put in this process's environment while the workers are
    spawned (which copies it), and the environment is put back as it was afterwards, since Dask's
    nannies, which run in this process, also write some variables of their own into it.
    """
    from distributed import LocalCluster

    before = dict(os.environ)
    os.environ.update(THREAD_VARIABLES)
    try:
        cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR,
                               scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},  # its health page: any port
                               memory_limit=0,  # no memory policing (as a plain process), no spilling
                               env=worker_environment())
    finally:
        for key in set(os.environ) - set(before):
            del os.environ[key]
        os.environ.update(before)
    return cluster
