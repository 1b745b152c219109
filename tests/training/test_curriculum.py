"""The incremental curriculum's extend/stop rule on synthetic reward series."""

from __future__ import annotations

import numpy as np

from assure.training.config import Rule
from assure.training.curriculum import CONTINUE, END, EXTEND, decide, is_rising, is_stable

RULE = Rule(compare_windows=5, min_rise=0.01, increment=0.1, cap=1.5, stable_windows=8,
            stable_band=0.02, stable_success=0.95, min_fraction=0.5)
BUDGET = 100_000


def test_rising_reward_at_budget_extends_by_one_increment() -> None:
    means = list(np.linspace(0.0, 0.8, 12))
    d = decide(means, [0.5] * 12, steps_done=BUDGET, target=BUDGET, budget=BUDGET, rule=RULE)
    assert (d.action, d.reason, d.target) == (EXTEND, "rising", 110_000)


def test_flat_reward_at_budget_ends_the_lesson() -> None:
    means = [0.5, 0.52, 0.49, 0.51, 0.5] * 3
    d = decide(means, [0.5] * 15, steps_done=BUDGET, target=BUDGET, budget=BUDGET, rule=RULE)
    assert (d.action, d.reason) == (END, "budget")


def test_before_budget_the_lesson_continues() -> None:
    means = list(np.linspace(0.0, 0.8, 12))
    d = decide(means, [0.5] * 12, steps_done=40_000, target=BUDGET, budget=BUDGET, rule=RULE)
    assert (d.action, d.target) == (CONTINUE, BUDGET)


def test_stable_high_success_ends_early_but_not_before_min_fraction() -> None:
    means, succ = [0.9, 0.91, 0.905, 0.9, 0.895, 0.9, 0.91, 0.9], [0.99] * 8
    early = decide(means, succ, steps_done=60_000, target=BUDGET, budget=BUDGET, rule=RULE)
    assert (early.action, early.reason) == (END, "stable")
    too_early = decide(means, succ, steps_done=30_000, target=BUDGET, budget=BUDGET, rule=RULE)
    assert too_early.action == CONTINUE
    low_success = decide(means, [0.7] * 8, steps_done=60_000, target=BUDGET, budget=BUDGET,
                         rule=RULE)
    assert low_success.action == CONTINUE


def test_cap_ends_even_a_rising_lesson() -> None:
    means = list(np.linspace(0.0, 0.8, 30))
    d = decide(means, [0.5] * 30, steps_done=150_000, target=150_000, budget=BUDGET, rule=RULE)
    assert (d.action, d.reason) == (END, "cap")
    near = decide(means, [0.5] * 30, steps_done=145_000, target=145_000, budget=BUDGET,
                  rule=RULE)
    assert near.action == EXTEND and near.target == 150_000


def test_helpers_need_enough_windows() -> None:
    assert is_rising([0.1, 0.2], RULE)  # too few windows to call it settled
    assert not is_stable([0.9] * 3, [1.0] * 3, RULE)
    assert not is_rising([0.5] * 10, RULE)
    assert not is_stable([0.8, 0.9] * 4, [1.0] * 8, RULE)
