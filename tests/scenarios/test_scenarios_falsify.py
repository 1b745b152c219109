"""Falsification finds minimal, tagged, re-checkable counterexamples within its budget."""

from __future__ import annotations

import json
import time

import pytest

from assure.errors import InputError
from assure.navigators.heuristic import HeuristicNavigator
from assure.navigators.planner import PlannerNavigator
from assure.scenarios import FalsifyOptions, falsify
from assure.scenarios import judge as judge_module
from assure.scenarios.judge import Judge
from assure.world.suite import load_suite

FAST = FalsifyOptions(population=24, max_steps=150, max_counterexamples=3)
"""Small and quick; the generous budgets below only matter on a slow machine."""


def test_heuristic_counterexamples_fail_again_and_are_tagged():
    result = falsify(HeuristicNavigator(), 8, budget_s=20.0, seed=2, options=FAST)
    assert result.counterexamples, "the deterministic heuristic fails on simple layouts"
    assert len(result.counterexamples) >= 3 and result.elapsed_s < 20.0 + 5.0
    assert len({c.content_hash for c in result.counterexamples}) == len(result.counterexamples)
    verdict = Judge(HeuristicNavigator(), deterministic=True, max_steps=150)(
        result.counterexamples)
    assert verdict.fails.all()
    for cx in result.counterexamples:
        assert cx.tags[0] == "falsified" and "navigator=heuristic" in cx.tags
        assert any(t.startswith("outcome=") for t in cx.tags)
        assert any(t.startswith("found-by=") for t in cx.tags)
    data = json.loads(json.dumps(result.to_dict()))
    assert data["n_counterexamples"] == len(result.counterexamples)
    assert data["smallest"]["size"] == list(result.smallest.size)


def test_a_complete_planner_yields_no_counterexample():
    result = falsify(PlannerNavigator(), 8, budget_s=1.0, seed=0, options=FAST)
    assert result.counterexamples == [] and result.episodes > 0
    assert result.generations > 0  # no failure in hand: the mutation search ran


def test_cli_falsify_writes_a_regression_suite(tmp_path, run_cli):
    out = tmp_path / "cx.json"
    res = run_cli("falsify", "--navigator", "heuristic", "--size", "8", "--budget", "20",
                  "--max-steps", "150", "--stop-after", "2", "--out", str(out),
                  "--summary", str(tmp_path / "s.json"), "--pictures", str(tmp_path / "pics"))
    assert res.code == 0 and "distinct minimal counterexamples" in res.out
    suite = load_suite(out)
    summary = json.loads((tmp_path / "s.json").read_text())
    assert summary["n_counterexamples"] == len(suite) > 0
    pictures = sorted((tmp_path / "pics").glob("*.png"))
    assert len(pictures) == len(suite)
    assert pictures[0].read_bytes().startswith(b"\x89PNG")
    assert summary["complete"] is True and summary["budget_episodes"] == 2000
    for bad in (["--budget", "0"], ["--budget", "nan"], ["--budget", "inf"],
                ["--budget-episodes", "0"], ["--budget-episodes", "10"],
                ["--budget-episodes", "99999999999"]):
        res = run_cli("falsify", "--navigator", "heuristic", "--size", "8", *bad,
                      "--out", str(tmp_path / "none.json"))
        assert res.code == 2 and bad[0] in res.err and not (tmp_path / "none.json").exists()
    res = run_cli("falsify", "--navigator", "nobody", "--size", "8", "--budget", "1",
                  "--out", str(tmp_path / "none.json"))
    assert res.code == 2


def test_mutants_are_valid_layouts():
    import numpy as np

    from assure.scenarios.mutation import mutate, random_layout
    from assure.world.layout import Layout

    rng = np.random.default_rng(3)
    lay = random_layout(6, (0.2, 0.4), rng)
    changed = 0
    for _ in range(300):
        kid = mutate(lay, rng, 3)
        assert Layout.from_dict(kid.to_dict()) == kid  # passes full validation
        changed += kid.content_hash != lay.content_hash
        lay = kid
    assert changed > 200


def test_judge_scores_optimal_success_one_and_skips_unsolvable():
    from assure.world.layout import Layout

    judge = Judge(PlannerNavigator(), max_steps=50)
    open_grid = Layout.create([5, 5], [], [0, 0], [4, 4])
    sealed = Layout.create([5, 5], [[1, 2], [3, 2], [2, 1], [2, 3]], [0, 0], [2, 2])
    v = judge([open_grid, sealed])
    assert list(v.fails) == [False, False] and v.robustness[0] == 1.0
    assert v.outcome == ("success", "unsolvable") and judge.n_episodes == 2


def test_same_seed_same_counterexamples_when_the_budget_is_not_what_stops_it():
    runs = [falsify(HeuristicNavigator(), 7, budget_s=30.0, seed=5, options=FAST)
            for _ in range(2)]
    assert [c.content_hash for c in runs[0].counterexamples] == [
        c.content_hash for c in runs[1].counterexamples]


def _counterexamples(result) -> list[str]:
    return [c.content_hash for c in result.counterexamples]


@pytest.fixture
def slow_evaluator(monkeypatch):
    """Every evaluator call takes 20 ms longer, as on a loaded machine or a slow backend;
    gives the count of slowed calls (a count, not a clock: the test holds under any load)."""
    real = judge_module.run_batch
    calls = [0]

    def slowed(*args, **kwargs):
        calls[0] += 1
        time.sleep(0.02)
        return real(*args, **kwargs)

    monkeypatch.setattr(judge_module, "run_batch", slowed)
    return calls


EPISODE_BUDGET = FalsifyOptions(population=24, max_steps=150)


def test_an_episode_budget_gives_the_same_counterexamples_however_slow_the_evaluator(
        request):
    fast = [falsify(HeuristicNavigator(), 8, seed=3, options=EPISODE_BUDGET,
                    budget_episodes=200) for _ in range(2)]
    slowed = request.getfixturevalue("slow_evaluator")
    slow = falsify(HeuristicNavigator(), 8, budget_s=600.0, seed=3, options=EPISODE_BUDGET,
                   budget_episodes=200)
    assert _counterexamples(fast[0]) and slowed[0] > 0  # the slow run was slowed
    assert _counterexamples(fast[0]) == _counterexamples(fast[1]) == _counterexamples(slow)
    for run in (*fast, slow):
        assert run.stopped_by == "episodes" and run.complete
        assert run.episodes <= 200 and run.episodes == fast[0].episodes
        assert run.generations == fast[0].generations


def test_the_wall_clock_guard_is_recorded_when_it_stops_the_search(slow_evaluator):
    result = falsify(HeuristicNavigator(), 8, budget_s=0.3, seed=3, options=EPISODE_BUDGET,
                     budget_episodes=400)
    assert result.stopped_by == "time" and not result.complete and result.episodes < 400
    data = result.to_dict()
    assert data["complete"] is False and data["stopped_by"] == "time"
    assert data["budget_episodes"] == 400 and data["budget_s"] == 0.3


def test_a_budget_must_be_given_and_must_pay_for_one_population():
    with pytest.raises(InputError, match="needs budget_episodes N"):
        falsify(HeuristicNavigator(), 8, options=EPISODE_BUDGET)
    with pytest.raises(InputError, match="between 24"):
        falsify(HeuristicNavigator(), 8, options=EPISODE_BUDGET, budget_episodes=23)
    with pytest.raises(InputError, match="whole number"):
        falsify(HeuristicNavigator(), 8, options=EPISODE_BUDGET, budget_episodes=100.5)
