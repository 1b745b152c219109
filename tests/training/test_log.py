"""The training log's windows: episodes are assigned to the window they ended in."""

from __future__ import annotations

import numpy as np

from assure.training.log import LOG_FIELDS, TrainingLog
from assure.world.actions import COLLISION, SUCCESS
from assure.world.vecenv import Finished


def _finished(at: list[int], reward: list[float], outcome: list[int]) -> Finished:
    return Finished(np.array(at), np.array(reward), np.full(len(at), 5), np.array(outcome))


def test_windows_average_the_episodes_that_ended_in_them() -> None:
    log = TrainingLog(window_steps=100)
    log.start_lesson(0, 0)
    assert log.add(_finished([10, 90], [1.0, 0.0], [SUCCESS, COLLISION]), now=95) == 0
    assert log.add(_finished([120, 250], [0.5, -1.0], [SUCCESS, COLLISION]), now=260) == 2
    first, second = log.rows
    assert (first["steps"], first["episodes"], first["mean_reward"]) == (100, 2, 0.5)
    assert first["success_rate"] == 0.5 and np.isclose(first["std_reward"], 0.5)
    assert (second["steps"], second["episodes"], second["mean_reward"]) == (200, 1, 0.5)
    log.add(_finished([], [], []), now=300)  # the -1.0 at 250 closes the third window
    assert log.rows[-1]["mean_reward"] == -1.0 and log.rows[-1]["steps"] == 300


def test_new_lesson_restarts_windows_and_csv_has_every_row() -> None:
    log = TrainingLog(window_steps=50)
    log.start_lesson(0, 0)
    log.add(_finished([20], [1.0], [SUCCESS]), now=60)
    log.start_lesson(1, 60)
    log.add(_finished([70, 100], [0.2, 0.4], [SUCCESS, SUCCESS]), now=110)
    assert [(r["lesson"], r["steps"]) for r in log.rows] == [(0, 50), (1, 110)]
    lines = log.to_csv().splitlines()
    assert lines[0] == ",".join(LOG_FIELDS) and len(lines) == 3
    assert log.to_json()["windows"] == log.rows
