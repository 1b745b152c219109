"""Output paths checked before any work runs, and cleanup of what a refused run created.

A command calls :func:`check_file_target` / :func:`check_dir_target` for every path it
will write before it evaluates anything, so an unwritable path is one line at once, not a
traceback after an hour. The same calls take the command's ``inputs``: an output that
resolves to one of them (the same path, a link to it, a hard link, or a place inside an
input folder) is refused, so no command can destroy what it reads. Files a command writes
that the user did not name (``report``'s summary.md beside report.html) go through
:func:`check_unnamed_outputs`: an existing one is refused unless ``--force``.
:class:`CreatedGuard` removes, when the run is refused (an AssureError), every path under
the watched folders that did not exist when it began: a refused run leaves nothing
half-written behind.
"""

from __future__ import annotations

import errno
import os
import shutil
import stat
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path
from types import TracebackType
from typing import TypeVar

from assure.errors import AssureError, InputError

T = TypeVar("T")


def _nearest_existing(path: Path) -> Path:
    probe = path
    while _status(probe, "output") is None and probe != probe.parent:
        probe = probe.parent
    return probe


def _check_parent(path: Path, what: str) -> None:
    """The folder that will hold ``path`` exists or can be made, and is writable."""
    base = _nearest_existing(path.parent.absolute())
    if not base.is_dir():
        raise InputError(f"{what} {path}: {base} is a file, not a folder; choose another path")
    _probe(base, f"{what} {path}")


def _probe(folder: Path, what: str) -> None:
    """Create and remove a file in ``folder``: the only sure test that it takes writes
    (os.access says yes to root in a read-only mount or /proc)."""
    try:
        fd, name = tempfile.mkstemp(dir=folder, prefix=".assure-probe-")
    except OSError as exc:
        raise InputError(f"{what}: {folder} is not writable ({exc.strerror or exc}); "
                         "choose another path") from None
    os.close(fd)
    os.unlink(name)


PathLike = str | os.PathLike[str]


def _status(path: Path, what: str) -> os.stat_result | None:
    """``path``'s status (None: absent); a name the OS refuses is one line."""
    try:
        return os.stat(path)
    except (FileNotFoundError, NotADirectoryError):  # the parent check names the file
        return None
    except OSError as exc:  # ENAMETOOLONG, ELOOP, EACCES: Path.exists raises them
        reason = "file name too long" if exc.errno == errno.ENAMETOOLONG else exc.strerror
        raise InputError(f"{what} {path}: {reason}; choose another path") from None


def _same(out: Path, given: Path, info: os.stat_result | None) -> bool:
    """Whether writing ``out`` would write over (or into) the input ``given``."""
    try:
        target, source = out.resolve(), given.resolve()
    except (OSError, RuntimeError):
        return False
    if target == source or source in target.parents:
        return True
    try:
        mine = os.stat(out)
    except OSError:
        return False
    return info is not None and (mine.st_dev, mine.st_ino) == (info.st_dev, info.st_ino)


def check_not_inputs(path: PathLike | None, what: str,
                     inputs: Iterable[PathLike | None] = ()) -> None:
    """``path`` is none of ``inputs`` (files, or folders it would write into)."""
    if path is None:
        return
    out = Path(path)
    for given in inputs:
        if given is None:
            continue
        source = Path(given)
        try:
            info = os.stat(source)
        except OSError:
            info = None
        if _same(out, source, info):
            inside = info is not None and stat.S_ISDIR(info.st_mode)
            how = "is inside the input folder" if inside else "is the input"
            raise InputError(f"{what} {out}: {how} {source}; writing it would destroy what "
                             "the command reads: choose another path")


def check_file_target(path: PathLike | None, what: str,
                      inputs: Iterable[PathLike | None] = ()) -> None:
    """``path`` can be written as a file, and is none of ``inputs`` (None: nothing)."""
    if path is None:
        return
    path = Path(path)
    info = _status(path, what)
    if info is not None and stat.S_ISDIR(info.st_mode):
        raise InputError(f"{what} {path}: is a folder; give a file name inside it")
    if info is not None and not stat.S_ISREG(info.st_mode):
        raise InputError(f"{what} {path}: exists and is not a regular file; choose another")
    check_not_inputs(path, what, inputs)
    _check_parent(path, what)


def check_unnamed_outputs(paths: Iterable[PathLike], what: str, force: bool,
                          inputs: Iterable[PathLike | None] = ()) -> None:
    """Files a command writes beside what the user named: none is an input, and none
    exists unless ``force`` (it may be the user's own file of that name)."""
    inputs = list(inputs)
    for path in map(Path, paths):
        check_file_target(path, what, inputs)
        if _status(path, what) is not None and not force:
            raise InputError(f"{what}: would also write {path}, which exists; add --force to "
                             "replace it, or choose another folder")


def check_dir_target(path: PathLike | None, what: str,
                     inputs: Iterable[PathLike | None] = ()) -> None:
    """``path`` is, or can be made, a writable folder that is none of ``inputs`` and lies
    inside none of them (None: nothing to check)."""
    if path is None:
        return
    path = Path(path)
    info = _status(path, what)
    check_not_inputs(path, what, inputs)
    if info is not None:
        if not stat.S_ISDIR(info.st_mode):
            raise InputError(f"{what} {path}: exists and is not a folder; choose another path")
        _probe(path, f"{what} {path}")
        return
    _check_parent(path, what)


def _snapshot(root: Path) -> set[Path]:
    if not root.exists():
        return set()
    if not root.is_dir():
        return {root}
    return {root, *root.rglob("*")}


class CreatedGuard:
    """On an AssureError, remove every path under ``roots`` created since entering.

    Other exceptions (an interrupt) keep what was made: a campaign's store must survive
    Ctrl-C to be resumed. Files that existed before are never touched.
    """

    def __init__(self, *roots: str | os.PathLike[str] | None) -> None:
        self.roots = [Path(r).absolute() for r in roots if r is not None]
        self.before: set[Path] = set()

    def __enter__(self) -> CreatedGuard:
        for root in self.roots:
            self.before |= _snapshot(root)
            self.before |= {p for p in root.parents if p.exists()}  # never an old ancestor
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if kind is not None and issubclass(kind, AssureError):
            self.remove_created()

    def remove_created(self) -> None:
        created = {p for root in self.roots for p in _snapshot(root)} - self.before
        # Deepest first, so a folder is empty of our files before it goes.
        for path in sorted(created, key=lambda p: len(p.parts), reverse=True):
            _remove(path)
        for root in self.roots:
            _remove_new_parents(root, self.before)


def _remove(path: Path) -> None:
    try:
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
    except OSError:
        pass  # best effort: the refusal itself is what the user must see


def _remove_new_parents(root: Path, before: set[Path]) -> None:
    """Empty folders made above ``root`` by this run (mkdir -p of a new --out)."""
    for parent in [root, *root.parents]:
        if parent in before:
            return
        try:
            parent.rmdir()
        except FileNotFoundError:
            continue  # the removed file itself
        except OSError:
            return


def check_new_folder(path: PathLike, what: str, force: bool,
                     inputs: Iterable[PathLike | None] = ()) -> None:
    """``path`` can become a new folder: absent, or present and ``force`` given; with
    ``force`` it is replaced whole, so no input may lie inside it."""
    path = Path(path)
    if _status(path, what) is not None and not force:
        raise InputError(f"{what} {path}: already exists; add --force to replace it, or "
                         "choose another path")
    check_dir_target(path, what, inputs)
    for given in inputs:
        if given is not None and _same(Path(given), path, None):
            raise InputError(f"{what} {path}: holds the input {given}; replacing the folder "
                             "would destroy it: choose another path")


def replace_folder(target: str | os.PathLike[str], write: Callable[[Path], T]) -> T:
    """Call ``write(folder)`` on a fresh hidden folder, then swap it in for ``target``.

    The folder keeps ``target``'s name (it sits inside a hidden staging folder), so what
    ``write`` records about its own name is right; the old ``target``, if any, is removed
    only once the new one is complete. A failure leaves ``target`` as it was.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        result = write(staging / target.name)
        old = staging / ".old"
        if target.exists():
            os.rename(target, old)
        os.rename(staging / target.name, target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return result
