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
