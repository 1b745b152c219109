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



def test_train_leaves_no_temporary_folder_behind(tmp_path: Path) -> None:
    # In a process of its own, as a user runs it: SB3 without a logger of its own makes an
    # empty SB3-<date> folder in $TMPDIR, torch's optimisers an empty torchinductor_<user>
    # one, and the staging folder of --out must not outlive the run (issue 29, item 28).
    import os
    import subprocess
    import sys

    temp, parent = tmp_path / "tmp", tmp_path / "runs"
    temp.mkdir()
    parent.mkdir()
    (parent / "kept.txt").write_text("mine")
    cur = tmp_path / "c.yaml"
    cur.write_text(TINY_YAML)
    env = {k: v for k, v in os.environ.items() if k != "TORCHINDUCTOR_CACHE_DIR"}
    env.update(TMPDIR=str(temp), PYTHONPATH=str(Path(__file__).parents[2]))
    res = subprocess.run(
        [sys.executable, "-m", "assure", "train", "--algo", "ppo", "--curriculum", str(cur),
         "--out", str(parent / "pol"), "--eval-episodes", "0", "--no-progress", "--seed", "1"],
        env=env, capture_output=True, text=True, timeout=600, check=False)
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in parent.iterdir()) == ["kept.txt", "pol"]  # no .pol.* left
    assert sorted(p.name for p in temp.iterdir()) == []
    assert not (parent / "pol" / "checkpoint").exists()


def test_a_torch_cache_folder_that_was_there_is_kept(tmp_path: Path, monkeypatch) -> None:
    import tempfile

    from assure import cli

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    monkeypatch.delenv("TORCHINDUCTOR_CACHE_DIR", raising=False)
    (tmp_path / "torchinductor_old").mkdir()
    before = cli._torch_cache_folders()
    (tmp_path / "torchinductor_new").mkdir()
    (tmp_path / "torchinductor_full").mkdir()
    (tmp_path / "torchinductor_full" / "x").write_text("cached")
    cli._remove_new_empty(before)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["torchinductor_full",
                                                         "torchinductor_old"]
    monkeypatch.setenv("TORCHINDUCTOR_CACHE_DIR", str(tmp_path / "torchinductor_old"))
    assert cli._torch_cache_folders() is None  # the user's choice: left alone
