"""``assure train``: a tiny run from the CLI writes a loadable folder; bad flags exit 2."""

from __future__ import annotations

import json
from pathlib import Path

TINY_YAML = """
hyperparameters: {n_envs: 8, n_steps: 32, batch_size: 64, n_epochs: 1}
network: {net_arch: [8], lstm_hidden_size: 4}
rule: {window_steps: 256, compare_windows: 2, stable_windows: 3}
lessons:
  - {size: [6, 6], n_obstacles: 2, steps: 512, max_steps: 40}
"""


def test_train_command_writes_a_policy(run_cli, tmp_path: Path) -> None:
    cur = tmp_path / "c.yaml"
    cur.write_text(TINY_YAML)
    out = tmp_path / "pol"
    res = run_cli("train", "--algo", "ppo", "--curriculum", str(cur), "--out", str(out),
                  "--eval-episodes", "2", "--no-progress", "--seed", "1")
    assert res.code == 0, res.err
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["algorithm"] == "ppo" and len(manifest["evaluation"]["rows"]) == 8
    assert manifest["command"].startswith("assure ")
    ev = run_cli("evaluate", "--navigator", str(out), "--size", "8", "--obstacles", "4",
                 "--episodes", "5", "--json")
    assert ev.code == 0 and json.loads(ev.out)["episodes"] == 5


def test_bad_flags_exit_2_and_write_nothing(run_cli, tmp_path: Path) -> None:
    out = tmp_path / "pol"
    res = run_cli("train", "--algo", "ppo", "--memory", "8", "--out", str(out))
    assert res.code == 2 and "--memory" in res.err and not out.exists()
    res = run_cli("train", "--algo", "ppo-lstm", "--memory", "0", "--out", str(out))
    assert res.code == 2 and not out.exists()
    res = run_cli("train", "--algo", "ppo", "--curriculum", str(tmp_path / "x.yaml"),
                  "--out", str(out))
    assert res.code == 2 and "x.yaml" in res.err and not out.exists()
