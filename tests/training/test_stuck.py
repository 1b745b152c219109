"""Training with the stuck monitor in the loop: episodes end where the RTA would take over."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from assure.errors import InputError
from assure.shield.monitor import RTAOptions
from assure.training.config import load_curriculum
from assure.training.stuck import STUCK_OPTIONS, StuckEndsVecEnv
from assure.world.actions import TIMEOUT

ROOT = Path(__file__).resolve().parents[2]


def _env(stuck: bool) -> StuckEndsVecEnv:
    env = StuckEndsVecEnv(4, (8, 8), 0, seed=3, max_steps=200)
    env.stuck_ends = stuck
    env.reset()
    return env


def _oscillate(env: StuckEndsVecEnv, steps: int) -> list[tuple]:
    """Move each drone back and forth (N then S, or E then W, whichever is free)."""
    out = []
    for t in range(steps):
        blocked = env.world.observe()[:, :4] > 0.5
        first = np.where(blocked[:, 0] | blocked[:, 2], 1, 0)  # N/S, else E/W
        act = np.where(t % 2 == 0, first, first + 2)
        out.append(env.step(act))
    return out


def test_an_oscillating_drone_ends_as_a_terminated_failure_when_the_monitor_fires() -> None:
    env = _env(stuck=True)
    steps = _oscillate(env, 2 * STUCK_OPTIONS.max_visits + 2)
    ended = [(t, i) for t, (_, _, done, _) in enumerate(steps) for i in np.flatnonzero(done)]
    assert ended, "no episode ended"
    t, i = ended[0]
    info = steps[t][3][i]
    # A cell visited more than max_visits times: A B A B A (A's third visit) ends it.
    assert t + 1 <= 2 * STUCK_OPTIONS.max_visits
    assert info["outcome"] == "timeout" and info["TimeLimit.truncated"] is False
    assert not info["is_success"]
    assert env.stuck_episodes >= 1


def test_without_the_flag_the_same_moves_run_on() -> None:
    env = _env(stuck=False)
    steps = _oscillate(env, 2 * STUCK_OPTIONS.max_visits + 2)
    assert not any(done.any() for _, _, done, _ in steps)
    assert env.stuck_episodes == 0 and not (env.world.outcome == TIMEOUT).any()


def test_the_monitor_restarts_for_each_new_episode() -> None:
    env = _env(stuck=True)
    _oscillate(env, 2 * STUCK_OPTIONS.max_visits)
    ended_before = env.stuck_episodes
    assert ended_before > 0
    # Fresh episodes were loaded where the old ones ended: their monitor saw the start only.
    assert int(env._monitor.here.max()) <= STUCK_OPTIONS.max_visits
    assert (env._monitor.since_best < RTAOptions().window).all()


def test_stuck_ends_is_read_from_a_lesson_and_refused_unless_boolean(tmp_path: Path) -> None:
    good = tmp_path / "c.yaml"
    good.write_text("lessons: [{size: [8, 8], n_obstacles: 1, steps: 10, stuck_ends: true},"
                    " {size: [8, 8], n_obstacles: 1, steps: 10}]")
    first, second = load_curriculum(good).lessons
    assert first.stuck_ends and not second.stuck_ends
    bad = tmp_path / "bad.yaml"
    bad.write_text("lessons: [{size: [8, 8], n_obstacles: 1, steps: 10, stuck_ends: 1}]")
    with pytest.raises(InputError, match=r"lessons\[0\].stuck_ends: must be true or false"):
        load_curriculum(bad)


def test_the_shipped_stuck_curriculum_ends_episodes_in_every_lesson() -> None:
    cur = load_curriculum(ROOT / "scenarios" / "curriculum-stuck.yaml")
    assert all(ls.stuck_ends for ls in cur.lessons)
