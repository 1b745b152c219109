"""Fuzz the real CLI with hostile inputs: each must be refused as the README promises.

For every generated input: exit code 2, exactly one stderr line starting
``assure: error:``, no traceback, no new file anywhere under the working directory (which
holds --out), and a finish within TIME_BOUND_S. A few examples per kind by default (CI);
``pytest -m slow`` runs many more.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import (
    BASE_SUITE_SPEC,
    GOOD_LAYOUT,
    bad_arguments,
    bad_campaign,
    bad_suite_file,
    bad_suite_spec,
    base_campaign,
)

TIME_BOUND_S = 30.0
"""A refusal is quick: no input may make assure work (or hang) this long before saying no."""
FAST = settings(max_examples=30, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
SLOW = settings(max_examples=300, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


def _tree(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


def _workdir() -> Path:
    """A fresh working directory per example, holding the inputs the strategies name."""
    cwd = Path(tempfile.mkdtemp(prefix="assure-fuzz-"))
    # Three distinct layouts (a suite whose layouts repeat is refused: one trial counted twice).
    tiny = [{**GOOD_LAYOUT, "goal": [7, y]} for y in (7, 6, 5)]
    (cwd / "tiny.json").write_text(json.dumps({"layouts": tiny}))
    (cwd / "bad.json").write_text('{"layouts": [{"size": [8, 8]}]}')
    (cwd / "spec.yaml").write_text(yaml.safe_dump(BASE_SUITE_SPEC))
    (cwd / "c.yaml").write_text(yaml.safe_dump(base_campaign()))
    return cwd


def assert_refused(cli, argv: list[str], cwd: Path) -> None:
    before = _tree(cwd)
    try:
        run = cli.run(argv, cwd, timeout=TIME_BOUND_S)
        lines = run.err.splitlines()
        context = f"assure {' '.join(argv)}\nstderr: {run.err[-2000:]}"
        assert not run.timed_out, f"no answer within {TIME_BOUND_S} s: {context}"
        assert "Traceback" not in run.err, context
        assert run.code == 2, context
        assert len(lines) == 1 and lines[0].startswith("assure: error: "), context
        assert _tree(cwd) == before, f"files left behind: {_tree(cwd) - before}; {context}"
    finally:
        shutil.rmtree(cwd, ignore_errors=True)


def _layouts(cli, suite: tuple[str, bytes], command: str) -> None:
    cwd = _workdir()
    name, data = suite
    (cwd / name).write_bytes(data)
    argv = {"check": ["layout", "check", name],
            "evaluate": ["evaluate", "--navigator", "heuristic", "--suite", name,
                         "--records", "out/r.jsonl"],
            "coverage": ["scenarios", "coverage", name, "--fill-gaps", "out/f.json"]}[command]
    assert_refused(cli, argv, cwd)


def _spec(cli, data: bytes) -> None:
    cwd = _workdir()
    (cwd / "bad-spec.yaml").write_bytes(data)
    assert_refused(cli, ["scenarios", "generate", "--suite", "bad-spec.yaml",
                         "--out", "out/s.json"], cwd)


def _campaign(cli, data: bytes) -> None:
    cwd = _workdir()
    (cwd / "c.yaml").write_bytes(data)
    assert_refused(cli, ["run-campaign", "--config", "c.yaml", "--out", "out/run"], cwd)


def _arguments(cli, argv: list[str]) -> None:
    assert_refused(cli, argv, _workdir())


COMMANDS = st.sampled_from(["check", "evaluate", "coverage"])


@FAST
@given(suite=bad_suite_file(), command=COMMANDS)
def test_malformed_layout_suites_are_refused(cli, suite, command) -> None:
    _layouts(cli, suite, command)


@FAST
@given(data=bad_suite_spec())
def test_malformed_scenario_suites_are_refused(cli, data) -> None:
    _spec(cli, data)


@FAST
@given(data=bad_campaign())
def test_malformed_campaign_configs_are_refused(cli, data) -> None:
    _campaign(cli, data)


@FAST
@given(argv=bad_arguments())
def test_hostile_arguments_are_refused(cli, argv) -> None:
    _arguments(cli, argv)


@pytest.mark.slow
@SLOW
@given(suite=bad_suite_file(), command=COMMANDS)
def test_many_malformed_layout_suites(cli, suite, command) -> None:
    _layouts(cli, suite, command)


@pytest.mark.slow
@SLOW
@given(data=bad_suite_spec())
def test_many_malformed_scenario_suites(cli, data) -> None:
    _spec(cli, data)


@pytest.mark.slow
@SLOW
@given(data=bad_campaign())
def test_many_malformed_campaign_configs(cli, data) -> None:
    _campaign(cli, data)


@pytest.mark.slow
@SLOW
@given(argv=bad_arguments())
def test_many_hostile_arguments(cli, argv) -> None:
    _arguments(cli, argv)


def test_the_unmutated_inputs_are_accepted(cli) -> None:
    """The strategies break valid inputs: the originals must pass, or the fuzz proves nothing."""
    cwd = _workdir()
    try:
        for argv in (["layout", "check", "tiny.json"],
                     ["scenarios", "generate", "--suite", "spec.yaml", "--out", "out/s.json"],
                     ["evaluate", "--navigator", "heuristic", "--size", "8", "--obstacles", "2",
                      "--episodes", "3"],
                     ["run-campaign", "--config", "c.yaml", "--out", "out/run"],
                     ["distinct", "--train", "tiny.json", "--test", "tiny.json"]):
            run = cli.run(argv, cwd, timeout=120)
            # 1 is a check saying no (tiny.json is not distinct from itself): input accepted.
            assert run.code in (0, 1) and not run.err.strip(), f"{argv}: {run.err[-1500:]}"
        assert (cwd / "out" / "run" / "evidence.json").is_file()
    finally:
        shutil.rmtree(cwd, ignore_errors=True)


@pytest.mark.parametrize("argv", [
    ["evaluate", "--navigator", "heuristic", "--size", "1e20", "--obstacles", "1"],
    ["layout", "check", "/dev/zero"],
])
def test_the_installed_script_refuses_as_the_server_does(cli, argv) -> None:
    """The fork server runs what the console script runs: check both give the same answer."""
    script = shutil.which("assure")
    if script is None:
        pytest.skip("the assure script is not on PATH")
    cwd = _workdir()
    try:
        real = subprocess.run([script, *argv], cwd=cwd, capture_output=True, text=True,
                              timeout=120, env={**os.environ, "COLUMNS": "100"})
        served = cli.run(argv, cwd)
        assert (real.returncode, real.stderr) == (served.code, served.err)
        assert real.returncode == 2 and real.stderr.count("\n") == 1
    finally:
        shutil.rmtree(cwd, ignore_errors=True)
