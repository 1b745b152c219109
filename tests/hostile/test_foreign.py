"""Foreign navigators (plugins) that attack the run: blind the shield, fake success, pass
the load-time probe and misbehave after it, hang. Each is refused in one line, exit 2,
with nothing written, or (the blinder) cannot change what the shield sees."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from foreign_navigators import Blinder, Uniform

from assure import limits
from assure.evaluation.runner import evaluate_config
from assure.navigators.registry import checked
from assure.shield.modes import ShieldMode

EVAL = ["--size", "12", "--obstacles", "30", "--episodes", "20"]


def _one_line(res) -> str:
    assert res.code == 2, (res.code, res.err)
    assert res.err.count("\n") == 1 and res.err.startswith("assure: error: "), res.err
    assert "Traceback" not in res.err
    return res.err


def _collisions(navigator) -> int:
    result = evaluate_config(ShieldMode.parse("mask").wrap(navigator), 16, 60, 100, seed=2)
    return int((result.columns["outcome"] == "collision").sum())


def test_a_navigator_that_zeroes_the_view_cannot_blind_the_shield() -> None:
    # The attack works on an unguarded navigator: the mask reads the zeroed flags...
    assert _collisions(Blinder()) > 0
    # ...and not through the guard every loaded navigator is behind: the shield reads
    # what the sensors saw, and the blinder flies as the honest uniform walker does.
    assert _collisions(checked(Blinder())) == 0
    guarded = evaluate_config(ShieldMode.parse("mask").wrap(checked(Blinder())), 16, 60, 50, 3)
    honest = evaluate_config(ShieldMode.parse("mask").wrap(checked(Uniform())), 16, 60, 50, 3)
    assert guarded.columns["outcome"].tolist() == honest.columns["outcome"].tolist()


@pytest.mark.parametrize(("plugin", "needle"), [
    ("NaNRows", "(rows): row 0 holds [nan"),
    ("NegativeRows", "(rows): row 0 has probability -0.5 for E"),
    ("ThreeColumns", "(shape): probabilities have shape (20, 3)"),
    ("Exiter", "raised SystemExit(0)"),
    ("Interrupter", "raised KeyboardInterrupt without a Ctrl-C"),
])
def test_a_navigator_that_breaks_the_contract_after_the_probe_fails_the_run(
        run_cli, tmp_path: Path, plugin: str, needle: str) -> None:
    records = tmp_path / "records.jsonl"
    res = run_cli("evaluate", "--navigator", f"foreign_navigators:{plugin}", *EVAL,
                  "--records", str(records), "--json")
    err = _one_line(res)
    assert needle in err and f"foreign_navigators:{plugin}" in err
    assert res.out == "" and not records.exists()  # no summary, no records: no success


def test_a_plugin_that_exits_while_being_built_is_refused(run_cli) -> None:
    err = _one_line(run_cli("evaluate", "--navigator", "foreign_navigators:ExitAtBuild", *EVAL))
    assert "ExitAtBuild(): raised SystemExit(0)" in err


def test_a_navigator_call_is_bounded_in_time(run_cli, monkeypatch) -> None:
    monkeypatch.setattr(limits, "MAX_NAVIGATOR_CALL_S", 0.5)
    err = _one_line(run_cli("evaluate", "--navigator", "foreign_navigators:Sleeper", *EVAL))
    assert "still running after 0.5 s" in err


def test_the_guard_checks_every_call_vectorised() -> None:
    from assure.navigators.guard import rows_ok

    good = np.array([[0.25] * 4, [0.0] * 4, [1.0, 0, 0, 0]])
    assert rows_ok(good, True) and not rows_ok(good[:1], False) and rows_ok(good[1:], False)
    for bad in ([np.nan, 0, 0, 1], [np.inf, 0, 0, 0], [0.5, 0.5, 0.5, -0.5], [0.5, 0, 0, 0]):
        assert not rows_ok(np.array([bad, [0.25] * 4]), True), bad


def test_an_honest_plugin_still_runs(run_cli) -> None:
    res = run_cli("evaluate", "--navigator", "foreign_navigators:Uniform", *EVAL, "--json")
    assert res.code == 0, res.err
    assert json.loads(res.out)["episodes"] == 20


def test_torch_warnings_add_no_line_to_the_error(tmp_path: Path) -> None:
    # In a process of its own (what reaches fd 2 is what a user sees): a plugin whose
    # construction makes torch warn (torch.nn.modules.rnn), then fails the run, under
    # PYTHONWARNINGS=always as a user's shell may have it (issue 29 item 30).
    import os
    import subprocess
    import sys

    root, hostile = Path(__file__).parents[2], Path(__file__).parent
    env = {**os.environ, "PYTHONWARNINGS": "always", "PYTHONPATH": f"{root}:{hostile}"}
    res = subprocess.run([sys.executable, "-m", "assure", "evaluate", "--navigator",
                          "foreign_navigators:TorchWarner", *EVAL], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=300, check=False)
    assert res.returncode == 2, res.stderr
    assert res.stderr.count("\n") == 1 and "(rows): row 0 holds [nan" in res.stderr, \
        res.stderr
    assert list(tmp_path.iterdir()) == []
