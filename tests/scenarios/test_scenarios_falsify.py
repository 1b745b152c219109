"""Falsification finds minimal, tagged, re-checkable counterexamples within its budget."""

from __future__ import annotations

import json

from assure.navigators.heuristic import HeuristicNavigator
from assure.navigators.planner import PlannerNavigator
from assure.scenarios import FalsifyOptions, falsify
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
    res = run_cli("falsify", "--navigator", "heuristic", "--size", "8", "--budget", "0",
                  "--out", str(tmp_path / "none.json"))
    assert res.code == 2 and "--budget" in res.err and not (tmp_path / "none.json").exists()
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
