"""Shared fixtures: a CLI runner (exit code + captured output) and small layouts."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from assure.cli import main


@dataclass
class CliResult:
    code: int
    out: str
    err: str


@pytest.fixture
def run_cli(capsys: pytest.CaptureFixture[str]):
    """Run ``assure ARGS...`` in-process; argparse exits become exit codes."""

    def run(*args: str) -> CliResult:
        try:
            code = main(list(args))
        except SystemExit as exc:
            code = int(exc.code or 0)
        captured = capsys.readouterr()
        return CliResult(code, captured.out, captured.err)

    return run
