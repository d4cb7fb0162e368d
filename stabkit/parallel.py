"""Chunks of pure work on Dask: an embedded cluster of processes on this machine, or an
existing cluster reached by the address of its scheduler.

A tolerance study or a design sweep is many evaluations of one pure function: each chunk's
result depends only on its arguments (the design, the seed, the indices of its samples),
never on the worker, the machine or the order in which chunks run. :class:`Engine` maps such
a function over the chunks with ``distributed`` [1]_: by default a ``LocalCluster`` of
worker processes, one thread each (the core count of this machine, or ``workers``); with a
scheduler address (``scheduler=`` or the environment variable ``STABKIT_SCHEDULER``) the
same work goes to a cluster the user started (``dask scheduler`` and ``dask worker``,
dask-jobqueue on a batch system, or Kubernetes), which stabkit does not start or stop.
``Engine(workers=0)`` runs the chunks in this process, one after the other: the reference
the cluster runs are checked against.

With a ``folder``, every finished chunk is kept there under its key, written atomically; a
run with the same keys takes the kept ones instead of computing them, so an interrupted run
(Ctrl-C, a lost cluster) resumes where it stopped.

References
----------
.. [1] Dask Development Team, "Dask: library for dynamic task scheduling" and
   ``distributed``, https://distributed.dask.org
"""

from __future__ import annotations

import os
import pickle
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from .errors import InputError
from .files import replacing
from .progress import counter

__all__ = ["Chunk", "Engine", "SCHEDULER_VARIABLE", "WORKER_ENVIRONMENT"]

SCHEDULER_VARIABLE = "STABKIT_SCHEDULER"
"""Environment variable with the address of a Dask scheduler to use by default."""

WORKER_ENVIRONMENT = {"MALLOC_TRIM_THRESHOLD_": str(2 ** 27)}
"""Environment of the embedded cluster's workers, beside Dask's own (one BLAS thread): freed
memory is kept up to 128 MiB instead of Dask's 64 KiB. A sample allocates and frees its film
matrices thousands of times, and handing each back to the system made the bundled spindle's
samples 40 % slower in a worker (measured, the work of 200 samples: 54 s in a worker against
38 s in this process; 43 to 47 s with this setting). It applies to the embedded cluster;
workers started by the user take theirs from ``dask worker``'s configuration."""


@dataclass(frozen=True)
class Chunk:
    """One task: a key that names it (stable between runs: what it computes, e.g. the
    study's fingerprint, the seed and the sample indices) and the function's arguments.

    Attributes
    ----------
    key : str
        Name of the chunk, also its file name in a run's folder (letters, digits, ``-_.``).
    args : tuple
        Positional arguments of the function.
    """

    key: str
    args: tuple

    def __post_init__(self) -> None:
        if not self.key or not all(c.isalnum() or c in "-_." for c in self.key):
            raise InputError(f"chunk key must be letters, digits and -_. only, got "
                             f"{self.key!r}.")


class Engine:
    """Where the chunks run: ``with Engine() as engine: results = engine.map(f, chunks)``.

    Parameters
    ----------
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:port``); default the environment
        variable ``STABKIT_SCHEDULER``, else an embedded cluster.
    workers : int, optional
        Worker processes of the embedded cluster; default the core count; 0 runs the chunks
        in this process, in order. Not used with a scheduler address.
    connect_timeout : float
        How long to wait for the scheduler to answer [s].
    """

    def __init__(self, scheduler: str | None = None, workers: int | None = None,
                 connect_timeout: float = 10.0) -> None:
        self.connect_timeout = float(connect_timeout)
        self.scheduler = scheduler or os.environ.get(SCHEDULER_VARIABLE) or None
        if workers is not None and (int(workers) != workers or workers < 0):
            raise InputError(f"workers must be a whole number >= 0, got {workers}.")
        if self.scheduler and workers is not None:
            raise InputError("give either a scheduler address or a number of workers, not "
                             "both (the cluster behind the scheduler has its own workers).")
        self.workers = (os.cpu_count() or 1) if workers is None else int(workers)
        self._client = None
        self._cluster = None

    @property
    def serial(self) -> bool:
        """True when the chunks run in this process."""
        return not self.scheduler and self.workers == 0

    def __enter__(self) -> "Engine":
        if self.serial:
            return self
        import dask
        from distributed import Client, LocalCluster

        if self.scheduler:
            try:
                self._client = Client(self.scheduler, timeout=self.connect_timeout)
            except OSError as exc:
                raise InputError(f"no Dask scheduler answers at {self.scheduler} within "
                                 f"{self.connect_timeout:g} s ({exc}); "
                                 "start one with `dask scheduler` and workers with "
                                 "`dask worker ADDRESS`, or leave the address out to run "
                                 "on this machine.") from None
        else:
            spawn = {**dask.config.get("distributed.nanny.pre-spawn-environ"),
                     **WORKER_ENVIRONMENT}      # read by the C library as a worker starts
            with dask.config.set({"distributed.nanny.pre-spawn-environ": spawn}):
                self._cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1,
                                             processes=True, dashboard_address=":0")

            self._client = Client(self._cluster)
        return self

    def __exit__(self, *exc) -> None:
        if self._client is not None:
            self._client.close()
        if self._cluster is not None:
            self._cluster.close()
        self._client = self._cluster = None

    def wait_for_workers(self, n: int = 1, timeout: float = 60.0) -> None:
        """Wait until the cluster has ``n`` workers (a cluster started just before, say)."""
        if self._client is not None:
            self._client.wait_for_workers(n, timeout=timeout)

    def describe(self) -> str:
        """Where the chunks run, in a few words."""
        if self.serial:
            return "this process"
        if self.scheduler:
            return f"the Dask cluster at {self.scheduler}"
        return f"a local Dask cluster of {self.workers} worker processes"

    def map(self, function: Callable, chunks: Sequence[Chunk], folder=None,
            description: str = "chunks") -> list:
        """``function(*chunk.args)`` of every chunk, in the order of ``chunks``.

        Parameters
        ----------
        function : callable
            A pure function importable by the workers (a module-level function).
        chunks : sequence of Chunk
            The tasks; their keys must differ.
        folder : path, optional
            Folder that keeps every finished chunk (``<key>.pickle``) and from which a run
            with the same keys resumes.
        description : str
            Label of the progress bar.

        Returns
        -------
        list
            The results, chunk by chunk.
        """
        keys = [c.key for c in chunks]
        if len(set(keys)) != len(keys):
            raise InputError("every chunk needs its own key.")
        store = None if folder is None else Path(folder)
        if store is not None:
            store.mkdir(parents=True, exist_ok=True)
        results: dict[str, object] = {}
        for chunk in chunks:
            kept = None if store is None else store / f"{chunk.key}.pickle"
            if kept is not None and kept.exists():
                results[chunk.key] = pickle.loads(kept.read_bytes())
        todo = [c for c in chunks if c.key not in results]
        with counter(description, unit="chunk") as bar:
            bar.update(len(chunks) - len(todo))
            for key, result in self._run(function, todo):
                if store is not None:
                    with replacing(store / f"{key}.pickle") as (tmp,):
                        Path(tmp).write_bytes(pickle.dumps(result))
                results[key] = result
                bar.update()
        return [results[k] for k in keys]

    def _run(self, function: Callable, chunks: Sequence[Chunk]):
        """(key, result) of each chunk as it finishes."""
        if self.serial:
            for chunk in chunks:
                yield chunk.key, function(*chunk.args)
            return
        if self._client is None:
            raise InputError("an Engine runs chunks inside its `with` block.")
        from distributed import as_completed

        futures = {self._client.submit(function, *c.args, key=f"stabkit-{c.key}",
                                       pure=False): c.key for c in chunks}
        try:
            for future in as_completed(futures):
                yield futures[future], future.result()
        finally:
            for future in futures:
                if not future.done():
                    future.cancel()
