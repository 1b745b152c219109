"""The ``assure`` command: argument parsing, printing and exit codes, nothing else.

Each area's subcommands live in ``assure/commands/<area>.py`` with a ``register(sub)``
function; the library code they call returns values and raises AssureError on bad input.
Whatever else ends a command is one stderr line too (docs/limits.md): a ``SystemExit``
from foreign code (never exit 0 having written nothing), an OS error, a closed stdout
(``| head``), a deleted working directory, Ctrl-C at any time, imports included.
"""

from __future__ import annotations

import os
import signal
import sys


def _interrupted_at_import(signum: int, frame: object) -> None:
    os.write(2, b"assure: interrupted\n")
    os._exit(130)


# Before anything heavier is imported: Ctrl-C during the imports is the one line too (main
# installs the handler that raises KeyboardInterrupt once it can catch it).
signal.signal(signal.SIGINT, _interrupted_at_import)

import argparse  # noqa: E402
import errno  # noqa: E402
import importlib  # noqa: E402
import re  # noqa: E402
import warnings  # noqa: E402
from collections.abc import Sequence  # noqa: E402
from typing import Any, NoReturn  # noqa: E402

from assure.errors import AssureError, printable  # noqa: E402

COMMAND_MODULES = (
    "assure.commands.evaluate",
    "assure.commands.layout",
    "assure.commands.campaign",
    "assure.commands.gate",
    "assure.commands.train",
    "assure.commands.distinct",
    "assure.commands.scenarios",
    "assure.commands.safety",
    "assure.commands.sign",
    "assure.commands.export",
    "assure.commands.estimate",
)
EXIT_INTERRUPTED = 130
EXIT_BROKEN_PIPE = 141
"""128 + SIGPIPE: what a shell reports for a command whose reader went away."""


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is the project's one stderr line and exit code 2
    (argparse's own prints the usage block first: several lines a script cannot parse),
    and numbers are ASCII digits only (``int('١٠')`` is 10 to Python)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        from assure.limits import ascii_float, ascii_int

        self.register("type", int, ascii_int)
        self.register("type", float, ascii_float)

    def error(self, message: str) -> NoReturn:
        first = message.splitlines()[0] if message else "bad arguments"
        _say(f"assure: error: {self.prog}: {printable(first)}; see {self.prog} --help")
        sys.exit(2)


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="assure", description="Safety assurance for a learned drone navigator."
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point: returns the exit code (0 ok, 1 a check failed, 2 bad input)."""
    before = _torch_cache_folders()
    try:
        return _main(argv)
    except KeyboardInterrupt:  # here only before the handlers below exist (imports)
        _say("assure: interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        return _broken_pipe()
    finally:
        _remove_new_empty(before)


TORCH_CACHE_PREFIX = "torchinductor_"
"""Importing torch's optimisers imports torch._dynamo, which makes an (empty, for assure:
nothing is compiled) ``$TMPDIR/torchinductor_<user>`` folder: a command leaves none behind."""


def _torch_cache_folders(first: bool = True) -> set[str] | None:
    """The torch cache folders in $TMPDIR now (None: $TMPDIR cannot be listed, or, at the
    ``first`` look, the folder is chosen by $TORCHINDUCTOR_CACHE_DIR: left alone; torch
    sets that variable itself once it has made its folder)."""
    if first and "TORCHINDUCTOR_CACHE_DIR" in os.environ:
        return None
    import tempfile

    try:
        return {e.name for e in os.scandir(tempfile.gettempdir())
                if e.name.startswith(TORCH_CACHE_PREFIX)}
    except OSError:
        return None


def _remove_new_empty(before: set[str] | None) -> None:
    """Remove each torch cache folder the command made that is still empty (a folder that
    was there before, or that holds anything, is kept: rmdir refuses a non-empty one)."""
    after = _torch_cache_folders(first=False) if before is not None else None
    if before is None or after is None:
        return
    import tempfile

    for name in sorted(after - before):
        try:
            os.rmdir(os.path.join(tempfile.gettempdir(), name))
        except OSError:
            pass  # not empty, or gone: either way nothing of the user's is touched


def _main(argv: Sequence[str] | None) -> int:
    from assure.navigators.bound import watch_interrupts

    watch_interrupts()
    _quiet_libraries()
    cwd_error = _missing_cwd()
    if cwd_error:
        _say(cwd_error)
        return 2
    args = build_parser().parse_args(argv)
    try:
        code = int(args.run(args) or 0)
        sys.stdout.flush()  # a closed pipe is reported here, inside the handlers
        return code
    except AssureError as exc:
        _say(f"assure: error: {_elided(printable(str(exc)))}")
        return exc.exit_code
    except KeyboardInterrupt:
        _say("assure: interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        return _broken_pipe()
    except OSError as exc:  # the OS said no where no check could foresee it
        _say(f"assure: error: {_elided(_os_message(exc))}")
        return 2
    except SystemExit as exc:  # foreign code not run through the navigator guard
        _say(f"assure: error: the command was ended by SystemExit({exc.code!r}) before it "
             "had written its outputs; nothing it promised can be trusted")
        return 2


def _say(line: str) -> None:
    try:
        print(line, file=sys.stderr, flush=True)
    except OSError:
        pass  # stderr itself is gone: the exit code is all that is left


def _quiet_libraries() -> None:
    """torch's and onnx's warnings are not the user's business: they would add lines to
    the one-line error (onnxruntime logs from C: its loader sets its level)."""
    warnings.filterwarnings("ignore", module=r"(torch|onnx|onnxruntime)(\..*)?")


def _missing_cwd() -> str | None:
    try:
        os.getcwd()
    except FileNotFoundError:
        return ("assure: error: the working directory no longer exists (it was deleted); "
                "cd to an existing folder and run again")
    return None


def _broken_pipe() -> int:
    """stdout's reader went away (``assure layout show big.json | head``): stop quietly."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so the exit-time flush does not fail again
    except (OSError, ValueError):
        pass
    return EXIT_BROKEN_PIPE


def _os_message(exc: OSError) -> str:
    where = printable(str(exc.filename)) if exc.filename is not None else "a file"
    reason = exc.strerror or str(exc)
    if exc.errno == errno.ENAMETOOLONG:
        return f"{_short(where)}: file name too long; choose a shorter path"
    return f"{_short(where)}: {reason}; check the path and its folder"


def _short(text: str, limit: int = 200) -> str:
    return text if len(text) <= limit else f"{text[:limit // 2]}...{text[-limit // 2:]}"


_LONG_WORD = re.compile(r"\S{201,}")


def _elided(message: str) -> str:
    """A 5,000-character path shown by its two ends: the line stays readable."""
    return _LONG_WORD.sub(lambda m: _short(m.group()), message)


if __name__ == "__main__":
    sys.exit(main())
