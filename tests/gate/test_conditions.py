"""A comparison with the baseline across run conditions is refused, naming the difference."""

from dataclasses import replace

from assure.gate.baseline import compare_with_baseline
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.results.conditions import RunConditions
from assure.results.records import Counts, RunKind, RunRecord

CAND = Candidate.parse("policies/p@mask+rta")
DEPLOYED = RunConditions(1000, "sampled", "episode-v1", "none", "mask+rta", "")
RULES = {"alpha": 0.05, "runs": [{"suite": "paper-*", "margin": 0.01, "min_episodes": 50}]}


def _results(wins: int, n: int = 60, conditions: RunConditions | None = DEPLOYED
             ) -> CampaignResults:
    outcomes = ("success",) * wins + ("timeout",) * (n - wins)
    run = RunRecord(RunKind.PAPER, "policies/p", "mask+rta", "none", "paper-32-128", 32, 128,
                    False, Counts(n, wins, 0, n - wins, 0, n, 0), (10,) * n, outcomes,
                    layout_source="same-layouts", conditions=conditions)
    return CampaignResults(campaign="c", quick=False, runs=(run,), faults=(), notes=(),
                           coverage=None, distinctness=None, falsification=None, training=[],
                           inputs={}, code_version="0", comparisons=RULES)


def _verdict(candidate: CampaignResults, baseline: CampaignResults):
    return compare_with_baseline(candidate, CAND, baseline, CAND)


def test_a_20000_step_candidate_is_not_paired_with_a_1000_step_baseline():
    # The old gate paired these: 60/60 against 12/60 "passed" on the longer step limit.
    long = _verdict(_results(60, conditions=replace(DEPLOYED, max_steps=20000)), _results(12))
    assert not long.comparisons  # refused, not compared (paired or unpaired)
    (why,) = long.failures
    assert "other conditions" in why and "max_steps 20000 vs 1000" in why


def test_a_deterministic_candidate_is_not_compared_with_a_sampled_baseline():
    greedy = replace(DEPLOYED, moves="deterministic")
    (why,) = _verdict(_results(60, conditions=greedy), _results(60)).failures
    assert "moves deterministic vs sampled" in why


def test_other_streams_faults_or_shield_options_are_named_too():
    other = replace(DEPLOYED, streams="episode-v0", risk="wind=0.05")
    (why,) = _verdict(_results(60, conditions=other), _results(60)).failures
    assert "streams episode-v0 vs episode-v1" in why and "risk wind=0.05 vs -" in why


def test_a_run_without_recorded_conditions_pairs_with_nothing():
    (why,) = _verdict(_results(60), _results(60, conditions=None)).failures
    assert "baseline's run records no run conditions" in why


def test_the_same_conditions_and_layouts_compare_episode_by_episode():
    verdict = _verdict(_results(60), _results(59))
    (c,) = verdict.comparisons
    assert c.method == "paired-tango-exact" and not verdict.unmatched
