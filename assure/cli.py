"""The ``assure`` command: argument parsing, printing and exit codes, nothing else.

Each area's subcommands live in ``assure/commands/<area>.py`` with a ``register(sub)``
function; the library code they call returns values and raises AssureError on bad input.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from typing import NoReturn

from assure.errors import AssureError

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


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is the project's one stderr line and exit code 2
    (argparse's own prints the usage block first: several lines a script cannot parse)."""

    def error(self, message: str) -> NoReturn:
        first = message.splitlines()[0] if message else "bad arguments"
        print(f"assure: error: {self.prog}: {first}; see {self.prog} --help", file=sys.stderr)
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
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except AssureError as exc:
        print(f"assure: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("assure: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
