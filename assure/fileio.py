"""Atomic file output: a reader never sees a half-written file."""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path
from typing import Any

from assure import strict_json


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_MODE = 0o666 & ~_umask()
"""Mode of written files: what open() would give (mkstemp's own is 0600)."""
DIR_MODE = 0o777 & ~_umask()
"""Mode of folders made through mkdtemp (its own is 0700): what mkdir would give."""


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to a temp file beside ``path``, fsync it, then rename over ``path``."""
    target = Path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    except OSError as exc:
        raise _unwritable(target, exc) from None
    try:
        os.fchmod(fd, _MODE)
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, target)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise _unwritable(target, exc) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def _unwritable(target: Path, exc: OSError) -> Exception:
    # Commands check their outputs up front (assure.outputs); this is the last line.
    from assure.errors import InputError

    return InputError(f"{target}: cannot write ({exc.strerror or exc}); choose another path")


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Atomically write UTF-8 text."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_json(path: str | os.PathLike[str], obj: Any, indent: int | None = 2) -> Path:
    """Atomically write ``obj`` as strict JSON (assure.strict_json: NaN and Infinity as
    null), keys sorted, so output is reproducible."""
    return atomic_write_text(path, strict_json.dumps(obj, indent=indent, sort_keys=True) + "\n")


def read_input_text(path: str | os.PathLike[str], what: str = "file") -> str:
    """A user-named input file's text, bounded and checked (assure.inputs.read_text): a
    missing, non-regular, oversized, unreadable or non-UTF-8 file raises InputError naming it.
    """
    from assure.inputs import read_text

    return read_text(path, what)


def sha256_file(path: str | os.PathLike[str]) -> str:
    """Hex sha256 of a regular file's bytes, read in chunks; a FIFO, device or other special
    file, or a file over MAX_HASHED_BYTES, is an InputError before anything is read (a
    /proc file, which claims 0 bytes, is cut off at the bound)."""
    import stat

    from assure.errors import InputError
    from assure.limits import MAX_HASHED_BYTES

    digest, n = hashlib.sha256(), 0
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as handle:
            info = os.fstat(handle.fileno())
            if not stat.S_ISREG(info.st_mode):
                raise InputError(f"{path}: not a regular file; give the file itself")
            if info.st_size > MAX_HASHED_BYTES:
                raise InputError(f"{path}: {info.st_size:,} bytes, over the "
                                 f"{MAX_HASHED_BYTES:,}-byte limit of hashed files "
                                 "(docs/limits.md)")
            for chunk in iter(lambda: handle.read(1 << 20), b""):
                n += len(chunk)
                if n > MAX_HASHED_BYTES:
                    raise InputError(f"{path}: more than {MAX_HASHED_BYTES:,} bytes "
                                     "(docs/limits.md)")
                digest.update(chunk)
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror or exc})") from None
    return digest.hexdigest()


PACKAGE_INPUT = "<assure>/"
"""How evidence names an input shipped inside the installed assure package (the default FFA
and requirements): an absolute path would tie the evidence to the machine it was made on."""


def input_name(path: Path, root: Path) -> str:
    """An input's name in the evidence: relative to ``root``, else to the installed package
    (``<assure>/data/ffa.yaml``), else (a file outside both) its path as given."""
    resolved, package = path.resolve(), Path(__file__).resolve().parent
    for base, prefix in ((root.resolve(), ""), (package, PACKAGE_INPUT)):
        try:
            return prefix + resolved.relative_to(base).as_posix()
        except ValueError:
            continue
    return path.as_posix()


def input_path(name: str, root: str | os.PathLike[str]) -> Path:
    """The file an input name stands for (the inverse of :func:`input_name`)."""
    if name.startswith(PACKAGE_INPUT):
        return Path(__file__).resolve().parent / name[len(PACKAGE_INPUT):]
    path = Path(name)
    return path if path.is_absolute() else Path(root) / path
