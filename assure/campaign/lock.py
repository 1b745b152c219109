"""An exclusive lock on a campaign store: one campaign writes an --out folder at a time.

Two campaigns on one store would both run every unit. The lock is ``fcntl.flock`` on
``campaign.sqlite.lock``, held until the process ends (the kernel drops it even on
``kill -9``, so a stale lock never blocks a resume); the file holds the holder's pid.
"""

from __future__ import annotations

import os
from pathlib import Path

from assure.errors import InputError

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows: no lock, as before
    fcntl = None  # type: ignore[assignment]


class StoreLock:
    """Held from :meth:`acquire` to :meth:`release`; a second taker is refused at once."""

    def __init__(self, store_path: Path) -> None:
        self.path = store_path.with_name(store_path.name + ".lock")
        self._fd: int | None = None

    def acquire(self) -> None:
        if fcntl is None:
            return
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 32, 0).decode("ascii", "replace").strip() or "unknown"
            os.close(fd)
            raise InputError(f"{self.path.parent}: another campaign (pid {holder}) is writing "
                             "this store; wait for it or choose another output folder") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        self._fd = fd

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing drops the flock
            self._fd = None
