"""Files the project wrote earlier, read back as untrusted input: a checkpoint's state.json,
a policy's training log, a training-set spec, the store. Each is one line, exit 2, and no
error advises deleting what may be valid."""

from __future__ import annotations

import json
import os
import sqlite3
from pathlib import Path

import pytest

from assure.campaign.store import _open_error
from assure.campaign.training_logs import _read_log
from assure.distinct.spec import read_training_spec
from assure.errors import InputError


def _state(tmp_path: Path) -> Path:
    (tmp_path / "run" / "checkpoint").mkdir(parents=True)
    return tmp_path / "run" / "checkpoint" / "state.json"


def test_a_fifo_state_is_refused_without_blocking(run_cli, tmp_path: Path) -> None:
    os.mkfifo(_state(tmp_path))
    res = run_cli("train", "--resume", str(tmp_path / "run"))
    assert res.code == 2 and "is a FIFO" in res.err and res.err.count("\n") == 1, res.err


@pytest.mark.parametrize(("state", "needle"), [
    ([1, 2], "a JSON list, not an object"),
    ({"format": "x"}, "format 'x'"),
])
def test_a_damaged_state_is_one_line(run_cli, tmp_path: Path, state, needle) -> None:
    _state(tmp_path).write_text(json.dumps(state))
    res = run_cli("train", "--resume", str(tmp_path / "run"))
    assert res.code == 2 and needle in res.err and res.err.count("\n") == 1, res.err


def _one_line_refusal(res, needle: str) -> None:
    assert res.code == 2, (res.code, res.err)
    assert res.err.count("\n") == 1 and res.err.startswith("assure: error: "), res.err
    assert needle in res.err and "Traceback" not in res.err, res.err


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and not p.is_symlink()}


def test_a_state_linked_to_dev_zero_is_refused_without_reading(run_cli, tmp_path) -> None:
    _state(tmp_path).symlink_to("/dev/zero")
    res = run_cli("train", "--resume", str(tmp_path / "run"))
    _one_line_refusal(res, "state.json")
    assert (tmp_path / "run" / "checkpoint" / "state.json").is_symlink()  # left as it was


def _valid_state() -> dict:
    """What a checkpoint's state.json holds, every field a resume reads present and valid."""
    from assure.training.checkpoint import FORMAT
    from assure.training.loop import TrainOptions
    from tests.conftest import TINY

    options = TrainOptions("ppo-lstm", TINY, memory=4, seed=3)
    return {"format": FORMAT, "options": options.to_meta(), "command": "tests",
            "eval_episodes": 0, "lesson": 0, "num_timesteps": 0, "total_steps": 0,
            "draws": [], "log": [], "summaries": [], "elapsed_s": 0.0, "param_groups": []}


def _write_checkpoint(tmp_path: Path, state: dict) -> Path:
    from safetensors.torch import save

    from assure.training.checkpoint import TENSORS

    _state(tmp_path).write_text(json.dumps(state))
    (tmp_path / "run" / "checkpoint" / TENSORS).write_bytes(save({}))
    return tmp_path / "run"


@pytest.mark.parametrize(("change", "needle"), [
    ({"options": None}, "field 'options' is missing"),
    ({"eval_episodes": None}, "field 'eval_episodes' is missing"),
    ({"options": [1]}, "field 'options' is a list"),
    ({"options.seed": -1}, "options.seed -1"),
    ({"options.seed": 2**64}, f"options.seed {2**64}"),
    ({"options.seed": "7"}, "options.seed '7' is not a whole number"),
    ({"options.memory": 10**7}, "options.memory 10000000"),
    ({"options.memory": 0}, "options.memory 0"),
    ({"eval_episodes": 10**9}, "eval_episodes 1000000000"),
    ({"eval_episodes": -1}, "field 'eval_episodes' is -1, below 0"),
    ({"options.time_budget_s": float("inf")}, "options.time_budget_s inf"),
    ({"options.algo": "dqn"}, "options.algo 'dqn'"),
    ({"options.curriculum": 5}, "field 'options' cannot be read"),
])
def test_a_state_a_resume_could_not_use_is_refused_before_training(
        run_cli, tmp_path: Path, change: dict, needle: str) -> None:
    state = _valid_state()
    for key, value in change.items():
        holder, field = (state["options"], key[8:]) if key.startswith("options.") else \
            (state, key)
        if value is None:
            del holder[field]
        else:
            holder[field] = value
    run = _write_checkpoint(tmp_path, state)
    before = _snapshot(tmp_path)
    res = run_cli("train", "--resume", str(run), "--no-progress")
    _one_line_refusal(res, needle)
    assert "state.json" in res.err
    assert _snapshot(tmp_path) == before  # no staging folder, no policy, the checkpoint kept
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]


@pytest.mark.parametrize("log", [{"windows": 5}, [1, 2], [{"steps": [1]}]])
def test_a_training_log_that_is_not_windows_is_refused(tmp_path: Path, log) -> None:
    (tmp_path / "training_log.json").write_text(json.dumps(log))
    with pytest.raises(InputError, match="training_log.json"):
        _read_log(tmp_path)


def test_a_training_spec_claiming_too_many_layouts_is_refused(tmp_path: Path) -> None:
    lesson = {"lesson": 0, "size": [8, 8], "n_obstacles": 2, "seed": 1, "n_layouts": 10**12}
    spec = {"sampler": "assure.world.sampling.LayoutStream", "chunk": 0, "lessons": [lesson]}
    from assure.world.sampling import CHUNK

    spec["chunk"] = CHUNK
    with pytest.raises(InputError, match="beyond the limit"):
        read_training_spec(spec)


def test_a_store_error_never_says_delete() -> None:
    io_error = sqlite3.OperationalError("disk I/O error")
    message = str(_open_error(Path("out/campaign.sqlite"), io_error))
    assert "may be valid" in message and "delete" not in message
    not_db = sqlite3.DatabaseError("file is not a database")
    assert "delete" not in str(_open_error(Path("out/campaign.sqlite"), not_db))
