"""Flies a campaign's missing approaches on Dask distributed, keeping each record as it comes.

By default on a local cluster of this machine's cores (one single-threaded worker process per core,
started and stopped here); with an address, on a running cluster (README: "Campaigns on several
machines"). A task is a few approaches (`chunk`, 4 by default: Dask's own cost, about 2 ms a task
here, becomes a fiftieth of an approach's), each kept as its own record as soon as its task
returns. A worker that dies takes its task with it: the scheduler gives the task to another worker
(up to its `allowed-failures`, 3); approaches that still fail are reported missing, and the next run
of the command flies them.
"""

from __future__ import annotations

import logging
import os
import sys
import time
import uuid

from . import simulator as sim
from .store import Store


def cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def fly(todo: dict[int, tuple[tuple[str, str], ...]], store: Store, records: dict[int, dict], total: int,
        simulator: str, arguments: list[str], workers: int, scheduler: str | None, progress: bool,
        chunk: int = 4) -> tuple[list[int], float]:
    """Flies the approaches of todo, appending each record to store and records; returns the
    approaches that could not be flown, and the seconds from the first task's submission to the last
    record (the cluster's start and stop left out). Raises KeyboardInterrupt after closing the cluster."""
    import cloudpickle
    import dask
    from distributed import Client, LocalCluster, as_completed
    from tqdm import tqdm

    cloudpickle.register_pickle_by_value(sim)  # workers elsewhere need only distributed and the binary
    logging.getLogger("distributed.diskutils").setLevel(logging.WARNING)  # a killed run's stale worker folders
    # Dask's own upkeep, for tasks that wait for the simulation: its statistical profiler (every worker
    # thread sampled every 10 ms) off, its event loops' health checks every 20 ms and its system
    # monitor every 0.5 s less often: they took a few percent of a core per process, 5% of the cores.
    dask.config.set({"distributed.worker.profile.enabled": False, "distributed.admin.tick.interval": "500ms",
                     "distributed.admin.system-monitor.interval": "2s"})
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
        client = Client(cluster)
    else:
        client = Client(scheduler, timeout="20s")
    run = uuid.uuid4().hex[:8]  # keys of this run: a shared scheduler may hold an earlier run's
    bar = tqdm(total=total, initial=total - len(todo), unit="approach", desc="campaign", file=sys.stderr,
               disable=not progress, mininterval=0.5, smoothing=0.05, dynamic_ncols=True)
    failed: list[int] = []
    try:
        started = time.perf_counter()
        items = list(todo.items())
        tasks = [items[i:i + chunk] for i in range(0, len(items), chunk)]
        futures = {client.submit(sim.fly, simulator, arguments, task, key=f"approaches-{task[0][0]}-{run}",
                                 pure=False): task for task in tasks}
        for future in as_completed(futures):
            task = futures[future]
            try:
                done = future.result()
            except Exception as error:  # a worker died with it too often, or the cluster went away
                failed += [k for k, _ in task]
                bar.write(f"campaign: approaches {task[0][0]}-{task[-1][0]} not flown: {type(error).__name__}: {error}")
                continue
            for record in done:
                store.append(record)
                records[record["approach"]] = record
            bar.update(len(done))
        flying = time.perf_counter() - started
    finally:
        bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
    return sorted(failed), flying
