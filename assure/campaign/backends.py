"""Execution backends: where work units run. Results always come back to the caller,
which alone writes the store, so every backend gives the same evidence."""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed

import numpy as np

from assure.campaign.units import Unit, execute
from assure.errors import InputError

Result = tuple[Unit, dict[str, np.ndarray]]


def _init_worker() -> None:
    # Small networks run faster single-threaded, and two workers must not fight over cores.
    import torch

    torch.set_num_threads(1)


def run_local(units: Sequence[Unit], workers: int) -> Iterator[Result]:
    """In this process (workers=1) or a process pool; yields units as they finish."""
    if workers <= 1 or len(units) <= 1:
        _init_worker()
        for unit in units:
            yield unit, execute(unit)
        return
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=ctx, initializer=_init_worker) as pool:
        futures = {pool.submit(execute, u): u for u in units}
        for future in as_completed(futures):
            yield futures[future], future.result()


def run_ray(units: Sequence[Unit], workers: int) -> Iterator[Result]:
    """Ray tasks (``pip install assure[ray]``); uses a running cluster if RAY_ADDRESS is set."""
    try:
        import ray
    except ImportError:
        raise InputError(
            "backend 'ray': Ray is not installed; pip install 'assure[ray]' or use backend local"
        ) from None
    started = not ray.is_initialized()
    if started:
        ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
    try:
        remote = ray.remote(num_cpus=1)(_ray_execute)
        pending = {remote.remote(u): u for u in units}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            ref = done[0]
            yield pending.pop(ref), ray.get(ref)
    finally:
        if started:
            ray.shutdown()


def _ray_execute(unit: Unit) -> dict[str, np.ndarray]:
    _init_worker()
    return execute(unit)


BACKENDS: dict[str, Callable[[Sequence[Unit], int], Iterator[Result]]] = {
    "local": run_local,
    "ray": run_ray,
}


def get_backend(name: str) -> Callable[[Sequence[Unit], int], Iterator[Result]]:
    if name not in BACKENDS:
        raise InputError(f"backend {name!r}: choose one of {', '.join(BACKENDS)} "
                         "(--backend or the campaign's 'backend' key)")
    return BACKENDS[name]


