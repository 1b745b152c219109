"""A report section drawn in a forked process while the parent draws the rest.

Matplotlib draws in one thread: the fault study's panels were half the report's time
(docs/benchmarks.md, "Campaign profile"), and the length box plots and training curves
most of the rest. The fault section is drawn in a child forked from the process that holds
the results, so nothing is sent to it (the child inherits the call) and only the section
comes back. Its figures' ids lie in a space of their own, so the report is the same bytes
on every run, drawn aside or, where fork is not available, here.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from typing import Any

_inherited: dict[int, tuple[Callable[[Any], Any], Any, str]] = {}
"""Calls a forked child finds in its copy of this module (never pickled)."""


def _draw(key: int) -> Any:
    draw, arg, space = _inherited[key]
    return _in_space(draw, arg, space)


def _in_space(draw: Callable[[Any], Any], arg: Any, space: str) -> Any:
    from assure.report.svg import id_state, reset_ids, set_id_state

    saved = id_state()
    reset_ids(space)
    try:
        return draw(arg)
    finally:
        set_id_state(saved)


class Aside:
    """``draw(arg)``, under way in a child process; :meth:`result` waits for it."""

    def __init__(self, draw: Callable[[Any], Any], arg: Any, space: str) -> None:
        self._call = (draw, arg, space)
        self._pool: ProcessPoolExecutor | None = None
        self._future: Future | None = None
        if "fork" not in multiprocessing.get_all_start_methods():
            return
        key = id(self)
        _inherited[key] = self._call
        try:
            self._pool = ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("fork"))
            self._future = self._pool.submit(_draw, key)  # forks now: the child has the call
        except OSError:  # no process to spare: drawn here, in result()
            self._pool, self._future = None, None
        finally:
            del _inherited[key]

    def result(self) -> Any:
        if self._future is None or self._pool is None:
            return _in_space(*self._call)
        try:
            return self._future.result()
        finally:
            self._pool.shutdown()
