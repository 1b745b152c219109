"""The comparison with a released baseline reads more than success: episodes without a
fallback takeover (the navigator's own share) and efficient successes (path length)."""

from assure.gate.baseline import compare_with_baseline
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate


def test_the_baseline_is_compared_on_takeovers_and_path_length_not_success_alone():
    # Issue 23, Why 1: a null policy behind mask+rta matches the candidate's successes; the
    # fallback took over in every episode and its paths are long, so it is inferior there.
    def results(policy: str, takeovers: int, steps: int) -> CampaignResults:
        n = 400
        run = {"kind": "paper", "navigator": policy, "shield": "mask+rta", "fault": "none",
               "suite": "paper-32-256", "size": 32, "n_obstacles": 256,
               "deterministic": False, "episodes": n, "successes": n, "collisions": 0,
               "timeouts": 0, "halted": 0, "solvable": n, "halted_unsolvable": 0,
               "lengths": [steps] * n, "outcomes": ["success"] * n, "layout_source": "same",
               "episode_optimal": [40] * n,
               "episode_takeovers": [1] * takeovers + [0] * (n - takeovers),
               "conditions": {"max_steps": 1000, "moves": "sampled", "streams": "episode-v1",
                              "fault": "none", "shield": "mask+rta", "risk": ""}}
        return CampaignResults.from_dict({
            "format": "assure-results/1", "campaign": "c", "runs": [run], "faults": [],
            "inputs": {}, "candidates": [{"name": f"{policy}@mask+rta", "policy": policy,
                                          "shield": "mask+rta"}]})

    spec = {"alpha": 0.05, "runs": [{"suite": "paper-*", "margin": 0.05, "min_episodes": 100,
                                      "metrics": ["success", "no-takeover", "efficient"]}]}
    good, null = results("policies/good", 40, 45), results("policies/null", 400, 80)
    verdict = compare_with_baseline(null, Candidate.parse("policies/null"), good,
                                    Candidate.parse("policies/good"), spec=spec)
    by_key = {c.key: c for c in verdict.comparisons}
    assert by_key[("paper-32-256", "mask+rta", "none")].passes  # success alone: no change
    takeover = by_key[("paper-32-256", "mask+rta", "none", "no fallback takeover")]
    efficient = by_key[("paper-32-256", "mask+rta", "none",
                        "success within 1.5x the shortest path")]
    assert takeover.status.value == "inferior" and takeover.method == "paired-tango-exact"
    assert efficient.status.value == "inferior"
    assert len(verdict.failures) == 2
    same = compare_with_baseline(good, Candidate.parse("policies/good"), good,
                                 Candidate.parse("policies/good"), spec=spec)
    assert all(c.passes for c in same.comparisons) and len(same.comparisons) == 3
