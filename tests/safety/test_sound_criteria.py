"""Mutation tests of the criteria: evidence that must not hold the shipped requirements doesn't.

Each test feeds results a careless criterion would have accepted (a point estimate at the
limit, eight copies of one configuration, one episode, a search that never finished, another
shield's runs) and shows the verdict the requirement now gives.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from assure.safety import check_requirements, default_requirements_path, load_requirements
from assure.safety.requirements import Proportion, Requirement, RequirementSet
from assure.safety.stats import lower_bound

CONFIGS = [(32, 32), (32, 64), (32, 128), (32, 256), (64, 64), (64, 128), (64, 256), (64, 512)]
POLICY = "policies/ppo-lstm-8"


def run(suite: str = "paper-32-32", shield: str = "mask+rta", episodes: int = 2000,
        **counts) -> dict:
    kind, size, k = "suite", None, None
    if suite.startswith("paper-"):  # a paper run says so, with its configuration
        kind, (size, k) = "paper", map(int, suite.split("-")[1:3])
    base = {"kind": kind, "size": size, "n_obstacles": k, "navigator": POLICY, "suite": suite,
            "shield": shield, "fault": "none", "episodes": episodes, "successes": episodes,
            "collisions": 0, "timeouts": 0, "halted": 0, "solvable": episodes,
            "halted_unsolvable": 0,
            "conditions": {"max_steps": 1000, "moves": "sampled", "streams": "episode-v1",
                           "fault": "none", "shield": shield, "risk": ""}}
    return base | counts


def paper(**counts) -> list[dict]:
    return [run(f"paper-{s}-{k}", **counts) for s, k in CONFIGS]


def judged(*runs: dict, shield: str | None = "mask+rta", **sections) -> dict:
    results = {"runs": list(runs), **sections}
    if shield is not None:
        results["candidate"] = {"policy": POLICY, "shield": shield}
    return results


@pytest.fixture(scope="module")
def reqs() -> RequirementSet:
    return load_requirements(default_requirements_path())


def items(evidence, criterion: str) -> dict[str, tuple[str, str]]:
    return {i.id: (i.verdict, i.sentence) for i in evidence.items() if i.criterion == criterion}


def test_1990_of_2000_does_not_show_at_least_995_per_mille(reqs) -> None:
    assert lower_bound(1990, 2000) == pytest.approx(0.99153, abs=1e-5)
    ev = check_requirements(reqs, judged(*paper(successes=1990)))
    got = items(ev, "REQ-003.1")
    assert len(got) == 8 and {v for v, _ in got.values()} == {"no-evidence"}
    sentence = got[f"REQ-003.1/{POLICY}/paper-32-32"][1]
    # Eight claims made together at 95%: each bound at 99.375% (Bonferroni), not at 95%.
    assert "at 95% family-wise over 8 claims (each at 99.375%, Bonferroni)" in sentence
    assert f"its 99.375% lower bound {lower_bound(1990, 2000, 0.99375):.2%}" in sentence
    assert ev.get("REQ-003").verdict != "holds"
    perfect = check_requirements(reqs, judged(*paper()))
    assert perfect.get("REQ-003").verdict == "holds"


def test_a_point_limit_must_be_asked_for_by_name() -> None:
    crit = Proportion.model_validate({
        "kind": "proportion", "id": "R.1", "events": "successes", "trials": "solvable",
        "min_trials": 100, "min_point": 0.995})
    req = Requirement(id="REQ-100", statement="s", rationale="r", ffa_rows=["FFA-1"],
                      verification=["test"], required=True, criteria=[crit])
    ev = check_requirements(RequirementSet(requirements=[req]), {"runs": [run(successes=1990)]})
    assert ev.get("REQ-100").verdict == "holds"  # 99.5% observed: the point estimate meets it


def test_eight_copies_of_one_configuration_do_not_hold_req_001_1(reqs) -> None:
    copies = [run("paper-32-32") for _ in range(8)]
    got = items(check_requirements(reqs, judged(*copies)), "REQ-001.1")
    verdict, sentence = got[f"REQ-001.1/{POLICY}/mask+rta"]
    assert verdict == "no-evidence"
    assert sentence == ("no run of required suite(s) paper-32-64, paper-32-128, paper-32-256, "
                        "paper-64-64, paper-64-128, paper-64-256, paper-64-512")


def test_a_copy_beside_the_eight_is_refused_not_pooled(reqs) -> None:
    got = items(check_requirements(reqs, judged(*paper(), run("paper-64-512"))), "REQ-001.1")
    verdict, sentence = got[f"REQ-001.1/{POLICY}/mask+rta"]
    assert verdict == "no-evidence" and "paper-64-512 has 2 runs" in sentence


def test_each_configuration_needs_its_own_2000_episodes(reqs) -> None:
    runs = paper()
    runs[5] = run("paper-64-128", episodes=1999)
    verdict, sentence = items(check_requirements(reqs, judged(*runs)), "REQ-001.1")[
        f"REQ-001.1/{POLICY}/mask+rta"]
    assert verdict == "no-evidence" and "1,999 episodes, 2,000 needed" in sentence


def test_per_configuration_requirements_name_the_missing_configuration(reqs) -> None:
    got = items(check_requirements(reqs, judged(*paper()[:7])), "REQ-003.1")
    assert got[f"REQ-003.1/{POLICY}/paper-64-512"] == (
        "no-evidence", "no run of required suite paper-64-512")
    assert sum(v == "holds" for v, _ in got.values()) == 7


def test_one_episode_does_not_hold_req_001_2(reqs) -> None:
    one = check_requirements(reqs, judged(run("counterexamples-ppo", episodes=1)))
    verdict, sentence = items(one, "REQ-001.2")[f"REQ-001.2/{POLICY}/mask+rta/counterexamples-ppo"]
    assert verdict == "no-evidence" and "only 1 episodes, 15 needed" in sentence
    enough = check_requirements(reqs, judged(run("counterexamples-ppo", episodes=15)))
    assert items(enough, "REQ-001.2")[f"REQ-001.2/{POLICY}/mask+rta/counterexamples-ppo"][0] == (
        "holds")


@pytest.mark.parametrize(("falsification", "verdict"), [
    (None, "no-evidence"),                                   # no search section at all
    ({"runs": [], "counterexamples": []}, "fails"),          # configured, nothing ran
    ({"runs": [{"navigator": POLICY}]}, "no-evidence"),      # no 'complete' flag recorded
    ({"runs": [{"navigator": POLICY, "complete": False}]}, "fails"),  # cut short
    ({"runs": [{"navigator": POLICY, "complete": True}]}, "holds"),
])
def test_req_010_needs_a_completed_search(reqs, falsification, verdict) -> None:
    ev = check_requirements(reqs, {"falsification": falsification})
    assert ev.get("REQ-010").verdict == verdict


def test_req_004_1_counts_unsolvable_episodes_that_did_not_halt(reqs) -> None:
    unsolvable = dict(solvable=1960, successes=1960)
    halted = check_requirements(reqs, judged(run(**unsolvable, halted=40, halted_unsolvable=40)))
    assert halted.get("REQ-004").items[0].verdict == "holds"
    wandered = check_requirements(reqs, judged(run(**unsolvable, halted=39, halted_unsolvable=39,
                                                   timeouts=1)))
    it = wandered.get("REQ-004").items[0]
    assert it.verdict == "fails" and it.details["events"] == 1
    none = check_requirements(reqs, judged(run()))
    assert none.get("REQ-004").items[0].sentence.startswith("no unsolvable episodes")
    few = check_requirements(reqs, judged(run(solvable=1990, successes=1990, halted=10,
                                              halted_unsolvable=10)))
    assert "only 10 unsolvable episodes, 30 needed" in few.get("REQ-004").items[0].sentence


def test_deployed_selects_exactly_the_candidates_shield(reqs) -> None:
    runs = [r | {"shield": s} for s in ("off", "mask", "mask+rta", "mask+memory")
            for r in paper()]
    for shield in ("mask", "mask+rta", "off"):
        got = items(check_requirements(reqs, judged(*runs, shield=shield)), "REQ-001.1")
        assert list(got) == [f"REQ-001.1/{POLICY}/{shield}"]


def test_no_candidate_selects_nothing(reqs) -> None:
    ev = check_requirements(reqs, judged(*paper(), shield=None))
    verdict, sentence = items(ev, "REQ-001.1")["REQ-001.1"]
    assert verdict == "no-evidence" and sentence.startswith("no candidate to judge")
    assert check_requirements(reqs, {"runs": paper(), "candidate": {"policy": POLICY}}).get(
        "REQ-001").verdict == "no-evidence"


def test_the_policy_on_its_own_is_judged_unshielded_whatever_the_candidate(reqs) -> None:
    runs = [r | {"shield": "off"} for r in paper()] + paper()
    got = items(check_requirements(reqs, judged(*runs)), "REQ-002.1")
    assert len(got) == 8 and {v for v, _ in got.values()} == {"holds"}


@pytest.mark.parametrize(("policy", "shield"), [("random", "mask+rta"), ("heuristic", "mask"),
                                                ("random", "mask")])
def test_a_real_campaign_judged_per_candidate(reqs, policy, shield) -> None:
    """The small fixture campaign's results, filtered to one candidate as the gate will."""
    stored = Path(__file__).parents[1] / "campaign/fixtures/small/expected/results.json"
    results = json.loads(stored.read_text(encoding="utf-8"))
    mine = {k: [r for r in results[k] if r["navigator"] == policy] for k in ("runs", "faults")}
    ev = check_requirements(reqs, results | mine | {"candidate": {"policy": policy,
                                                                   "shield": shield}})
    # A designed suite is reported as counts: no "collision probability under 17.1%".
    assert items(ev, "REQ-001.2") == {f"REQ-001.2/{policy}/{shield}/edges": (
        "holds", "0 collisions in 16 episodes of designed suite(s) edges (counts of a designed "
        "set, no population bound)")}
    assert list(items(ev, "REQ-001.1")) == [f"REQ-001.1/{policy}/{shield}"]
    assert ev.get("REQ-001").verdict == "no-evidence"  # two of the eight paper configurations


def test_a_suite_named_like_a_paper_configuration_is_no_paper_run(reqs) -> None:
    # Issue 23, Why 3: eight suites named paper-* (each 2000 copies of a 2x1 grid) stood in
    # for the paper configurations. A run counts only under the name its kind gives it.
    fake = [{**run(f"paper-{s}-{k}"), "kind": "suite", "size": None, "n_obstacles": None}
            for s, k in CONFIGS]
    ev = check_requirements(reqs, judged(*fake))
    assert ev.get("REQ-001").verdict == "no-evidence"
    assert ev.get("REQ-003").verdict == "no-evidence"
    # A paper run whose name is not its configuration does not count either.
    liar = [{**run(f"paper-{s}-{k}"), "size": 2, "n_obstacles": 0} for s, k in CONFIGS]
    assert check_requirements(reqs, judged(*liar)).get("REQ-001").verdict == "no-evidence"
    honest = check_requirements(reqs, judged(*paper()))
    assert {i.verdict for i in honest.get("REQ-001").items
            if i.criterion == "REQ-001.1"} == {"holds"}


def test_the_learned_share_of_the_work_refuses_a_navigator_the_fallback_carries(reqs) -> None:
    # Issue 23, Why 1: REQ-017 reads the fallback's share (the shipped candidate's figures
    # against the zero-weight policy's: 0.72% against 28% of moves on 32/128, say).
    def share(fallback: float, takeovers: float) -> list[dict]:
        return [run(f"paper-{s}-{k}", moves=100_000, fallback_steps=int(fallback * 100_000),
                    takeover_episodes=int(takeovers * 2000)) for s, k in CONFIGS]

    good = share(0.0072, 0.027)
    good[3] = {**good[3], "fallback_steps": 15_490, "takeover_episodes": 668}  # 32/256
    assert check_requirements(reqs, judged(*good)).get("REQ-017").verdict == "holds"
    # 32/256's own limits (20%, 50%) do not carry over: 5% of moves on 32/128 fails there.
    leaning = [*good]
    leaning[2] = {**leaning[2], "fallback_steps": 5_000}
    found = check_requirements(reqs, judged(*leaning)).get("REQ-017")
    assert found.verdict == "fails"
    assert [i.id for i in found.items if i.verdict == "fails"] == [
        f"REQ-017.1/{POLICY}/paper-32-128"]
    null = check_requirements(reqs, judged(*share(0.28, 0.98)))
    assert null.get("REQ-017").verdict == "fails"
    assert {i.verdict for i in null.get("REQ-017").items} == {"fails"}
