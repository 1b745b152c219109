"""The judge ends a memoryless drone's loop at its first repeated cell, and nothing else.

Each test compares against the same episodes flown to the step limit: the verdicts (and the
outcome and step columns) must not move; the control shows the short cut is taken only
where the navigator declares itself memoryless, because a drone with memory that comes
back to a cell may still arrive.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from assure.evaluation.build import build_navigator
from assure.evaluation.runner import run_batch
from assure.navigators.base import Navigator
from assure.navigators.heuristic import HeuristicNavigator
from assure.scenarios.judge import Judge
from assure.world.actions import MOVES
from assure.world.gridbatch import View
from assure.world.layout import Layout
from assure.world.sampling import sample_layouts

E, W = (int(np.flatnonzero((MOVES == m).all(axis=1))[0]) for m in ([1, 0], [-1, 0]))


def _layouts(n: int = 96):
    return sample_layouts((12, 12), 30, n, 5)


def _flown(nav: Navigator, end_loops: bool) -> dict[str, np.ndarray]:
    return run_batch(nav, _layouts(), deterministic=True, seed=3, max_steps=300,
                     end_loops=end_loops)


@pytest.mark.parametrize("which", ["mlp", "heuristic"])
def test_outcomes_and_steps_are_those_of_the_full_run(which: str, mlp_policy) -> None:
    nav = build_navigator(str(mlp_policy), "off") if which == "mlp" else HeuristicNavigator()
    assert nav.memoryless
    full, cut = _flown(nav, False), _flown(nav, True)
    timeouts = full["outcome"] == "timeout"
    assert timeouts.sum() >= 3  # the loops the short cut is for are there to be cut
    for key in ("outcome", "steps", "optimal", "layout"):
        np.testing.assert_array_equal(cut[key], full[key], err_msg=key)


def test_the_judges_verdicts_are_unchanged(mlp_policy) -> None:
    nav = build_navigator(str(mlp_policy), "off")
    batch = _layouts()
    layouts = [Layout.create([12, 12], np.argwhere(b).tolist(), s.tolist(), g.tolist())
               for b, s, g in zip(batch.blocked, batch.start, batch.goal, strict=True)]
    judged = Judge(nav, max_steps=300)(layouts)
    assert nav.memoryless
    nav.inner.memoryless = False  # the same drone, flown to the limit
    full = Judge(nav, max_steps=300)(layouts)
    assert judged.fails.any()
    np.testing.assert_array_equal(judged.fails, full.fails)
    np.testing.assert_array_equal(judged.robustness, full.robustness)
    assert judged.outcome == full.outcome


class _Remembers(Navigator):
    """East, west, then east to the goal: it comes back to its start and still arrives."""

    stochastic = False

    def initial_state(self, n: int, view: View) -> Any:
        return np.zeros(n, dtype=int)

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        probs = np.zeros((len(view.obs), 4))
        probs[:, E] = 1.0
        probs[state == 1, E], probs[state == 1, W] = 0.0, 1.0
        return probs, state + 1


def test_a_drone_with_memory_is_flown_to_its_end() -> None:
    corridor = [Layout.create([6, 3], [], [0, 1], [4, 1])]
    assert not _Remembers().memoryless
    assert Judge(_Remembers(), max_steps=50)(corridor).outcome == ("success",)
    # The control: declared memoryless, its return to the start would end it as a timeout.
    liar = _Remembers()
    liar.memoryless = True
    assert Judge(liar, max_steps=50)(corridor).outcome == ("timeout",)


@pytest.mark.parametrize("case", ["recurrent", "sampled", "faults"])
def test_end_loops_is_refused_where_a_repeat_proves_nothing(case: str, lstm_policy,
                                                            mlp_policy) -> None:
    from assure.shield.faults import parse_faults

    nav = build_navigator(str(lstm_policy if case == "recurrent" else mlp_policy), "off")
    kwargs: dict[str, Any] = {"deterministic": case != "sampled", "end_loops": True}
    if case == "faults":
        kwargs["disturbance"] = parse_faults("wind=0.05")
    with pytest.raises(ValueError, match="end_loops"):
        run_batch(nav, _layouts(4), **kwargs)
