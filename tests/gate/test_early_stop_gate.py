"""Early stop and the release gate: a run stopped early passes the policy's minimum only by
the rule its own outcomes give, and only where the policy allows it (an adversary's stops,
forged flags and cut runs are refused, in the gate and in the criteria)."""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path

import pytest
import yaml

from assure.campaign.run import run_campaign
from assure.gate.policy import PolicyFile, ReleasePolicy, looser
from assure.gate.recheck import flown_units, plan_mismatches
from assure.gate.shortfalls import _early_stops, _faults
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.safety.early_stop import audit
from assure.safety.requirements import load_requirements
from assure.safety.verdicts import check_requirements

PLANNED, EVERY = 120, 20
CAND = Candidate.parse("policies/tiny@mask")


def _criterion(i: int, fault: str, **limit: float) -> dict:
    return {"id": f"REQ-E{i}", "statement": "s", "rationale": "r", "ffa_rows": ["FFA-MV-2"],
            "verification": ["test"], "required": False, "criteria": [{
                "id": f"REQ-E{i}.1", "kind": "proportion", "description": "d",
                "select": {"source": "faults", "suite": ["fault-8-6"], "shield": ["deployed"],
                           "fault": [fault]},
                "events": "collisions", "trials": "episodes",
                "group_by": ["navigator", "shield", "fault"], "min_trials": PLANNED,
                **limit}]}


@pytest.fixture(scope="module")
def project(tmp_path_factory: pytest.TempPathFactory, mlp_policy: Path) -> Path:
    """The tiny policy as the candidate: its wind 0.1 run decided at a look, its wind 0.2
    run read by a count limit (fixed-n), so flown in full."""
    root = tmp_path_factory.mktemp("early-gate")
    shutil.copytree(mlp_policy, root / "policies" / "tiny")
    (root / "requirements.yaml").write_text(yaml.safe_dump({"version": 1, "requirements": [
        _criterion(1, "wind=0.1", max_upper=0.95),
        _criterion(2, "wind=0.2", max_events=PLANNED)]}))
    cfg = {"name": "early-gate", "root": ".", "seed": 2, "max_steps": 60, "chunk": 500,
           "navigators": [{"name": "heuristic"}],
           "candidates": [{"policy": "policies/tiny", "shield": "mask"}],
           "paper": {"episodes": 20, "configurations": [[8, 6]]},
           "faults": {"navigators": [], "settings": ["wind=0.1", "wind=0.2"],
                      "configurations": [{"size": 8, "obstacles": 6}], "episodes": PLANNED},
           "early_stop": {"every": EVERY, "runs": [{"suite": ["fault-8-6"]}]},
           "requirements": "requirements.yaml", "controls": None, "output": "out"}
    (root / "c.yaml").write_text(yaml.safe_dump(cfg))
    run_campaign(root / "c.yaml", out=root / "out")
    return root


@pytest.fixture
def data(project: Path) -> dict:
    return json.loads((project / "out" / "results.json").read_text())


def _policy(early_stop: dict | None = None, compare: str = "paper-*") -> ReleasePolicy:
    faults = {"configurations": [[8, 6]], "settings": ["wind=0.1", "wind=0.2"],
              "episodes": PLANNED}
    if early_stop is not None:
        faults["early_stop"] = early_stop
    spec = PolicyFile.model_validate({
        "requirements": {"path": "r.yaml", "sha256": "0" * 64},
        "ffa": {"path": "f.yaml", "sha256": "0" * 64}, "required": ["REQ-E1"],
        "comparisons": {"alpha": 0.05, "runs": [{"suite": compare, "margin": 0.1,
                                                 "min_episodes": PLANNED}]},
        "campaign": {"paper": {"episodes": 20, "configurations": [[8, 6]]},
                     "faults": faults},
        "conditions": {"max_steps": 60, "deterministic": False}})
    return ReleasePolicy(spec, "", json.dumps(early_stop), "test", None, {})  # type: ignore


def _said(policy: ReleasePolicy, data: dict) -> str:
    results = CampaignResults.from_dict(data)
    return "\n".join(_early_stops(policy, results, CAND) + _faults(policy, results, CAND))


def _run(data: dict, fault: str) -> dict:
    return next(r for r in data["faults"] if r["fault"] == fault and r["shield"] == "mask")


def _items(project: Path, data: dict) -> dict:
    from assure.safety.case import candidate_view

    reqs = load_requirements(project / "requirements.yaml")
    case = check_requirements(reqs, candidate_view(data, CAND), "now")
    return {i.id.split("/")[0]: i for r in case.requirements for i in r.items}


def test_the_campaign_stopped_one_run_and_flew_the_other(data):
    assert _run(data, "wind=0.1")["early_stop"]["stopped"] is True
    fixed = _run(data, "wind=0.2")  # read by a count limit: not monitored
    assert fixed["episodes"] == PLANNED and "early_stop" not in fixed
    assert any("REQ-E2.1 has a count or point limit" in n for n in data["notes"])


def _stop(data: dict) -> int:
    return _run(data, "wind=0.1")["early_stop"]["episodes"]


def test_a_policy_without_early_stop_refuses_the_stopped_run(data):
    said = _said(_policy(), data)
    assert (f"stopped early after {_stop(data)} of 120 episodes; the policy allows no "
            "early stop") in said
    assert "fault study on 8/6 behind mask: no run of 1 setting(s) the policy asks for " \
           "(wind=0.1) with at least 120" in said


def test_a_policy_allowing_it_at_the_same_looks_accepts_it(data):
    assert _said(_policy({"every": EVERY}), data) == ""


def test_other_looks_than_the_policys_are_refused(data):
    said = _said(_policy({"every": 40}), data)
    assert f"looking every {EVERY}; the policy allows early stop with a look every 40" in said


def test_a_compared_run_may_not_stop_early(data):
    said = _said(_policy({"every": EVERY}, compare="fault-*"), data)
    assert "the policy compares fault-* on at least 120 episodes: fly it in full" in said


def test_a_forged_stopped_flag_is_refused_by_the_gate_and_the_criteria(project, data):
    """The full run cut to 40 episodes and marked stopped on a claim its first 40 episodes
    do not decide (failures after a look hidden): refused."""
    forged = copy.deepcopy(data)
    run = _run(forged, "wind=0.2")
    _cut(run, 40)
    rate = min(max(run["collisions"] / 40, 0.02), 0.98)  # at its own rate: undecidable
    record = copy.deepcopy(_run(data, "wind=0.1")["early_stop"])
    record["claims"][0].update(criterion="REQ-E2.1", limit=rate)
    run["early_stop"] = {**record, "stopped": True, "episodes": 40}
    assert "not the recorded rule" in audit(run)[1]
    said = _said(_policy({"every": EVERY}), forged)
    assert "its early-stop record says it stopped after 40 of 120" in said
    item = _items(project, forged)["REQ-E2.1"]
    assert item.verdict == "no-evidence" and "not the recorded rule" in item.sentence


def test_a_run_cut_after_its_decision_is_refused(project, data):
    """Stopped by the rule at its look; recorded as stopped a look later (episodes chosen)."""
    moved = copy.deepcopy(data)
    run, n = _run(moved, "wind=0.1"), _stop(data)
    flown = _run(data, "wind=0.2")  # more episodes from elsewhere, to make it a look longer
    for key in ("outcomes", "lengths", "episode_optimal"):
        run[key] = run[key] + flown[key][n:n + EVERY]
    _cut(run, n + EVERY)
    run["early_stop"]["episodes"] = n + EVERY
    assert f"decide them at {n}" in audit(run)[1]
    assert f"decide them at {n}" in _said(_policy({"every": EVERY}), moved)


def test_a_stopped_run_without_its_record_is_short_of_the_minimum(project, data):
    bare = copy.deepcopy(data)
    run = _run(bare, "wind=0.1")
    del run["early_stop"]
    assert "(wind=0.1) with at least 120" in _said(_policy({"every": EVERY}), bare)
    item = _items(project, bare)["REQ-E1.1"]
    assert item.verdict == "no-evidence" and "120 needed" in item.sentence


def test_a_stopped_run_is_judged_by_the_sequence_an_unmonitored_one_not(project, data):
    items = _items(project, data)
    assert items["REQ-E1.1"].verdict == "holds" and "stopped early" in items["REQ-E1.1"].sentence
    assert "anytime-valid" not in items["REQ-E2.1"].sentence  # not monitored: fixed-n


def test_a_stop_record_on_a_paper_run_is_refused(data):
    """The paper's tables keep their episodes: a paper run carrying a stop is refused,
    whatever the record says."""
    forged = copy.deepcopy(data)
    paper = next(r for r in forged["runs"] if r["shield"] == "mask")
    paper["early_stop"] = {**_run(data, "wind=0.1")["early_stop"], "planned": 40,
                           "episodes": 20, "stopped": True}
    results = CampaignResults.from_dict(forged)
    said = "\n".join(_early_stops(_policy({"every": EVERY}), results, CAND))
    assert "paper-8-6 | mask | none" in said


def test_a_looser_policy_than_the_releases_is_named():
    assert any("early stop allowed" in line
               for line in looser(_policy({"every": EVERY}), _policy()))
    assert any("looks every 40" in line
               for line in looser(_policy({"every": EVERY}), _policy({"every": 40})))
    assert not looser(_policy({"every": EVERY}), _policy({"every": EVERY}))
    assert not looser(_policy(), _policy({"every": EVERY}))  # forbidding it is stricter


def test_re_execution_accepts_a_stopped_run_and_skips_its_unflown_units(project, data):
    from assure.campaign.replan import replan

    results = CampaignResults.from_dict(data)
    units = replan(project / "out", project, results)
    assert plan_mismatches(units, results) == []
    flown = flown_units(units, results)
    cut = [u for u in units if u not in flown]
    assert cut and all(u.fault == "wind=0.1" and u.start >= _stop(data) for u in cut)
    assert [u.run_key for u in units if u.monitored] == [
        u.run_key for u in units if u.fault == "wind=0.1" and u.shield == "mask"]
    bare = copy.deepcopy(data)  # the record dropped, so the narrower fixed-n bound applies
    del _run(bare, "wind=0.1")["early_stop"]
    assert any("monitors run policies/tiny | fault-8-6 | mask | wind=0.1 for early stop; "
               "results.json holds no early-stop record" in line
               for line in plan_mismatches(units, CampaignResults.from_dict(bare)))
    added = copy.deepcopy(data)
    _run(added, "wind=0.2")["early_stop"] = _run(data, "wind=0.1")["early_stop"]
    assert any("flies run policies/tiny | fault-8-6 | mask | wind=0.2 in full" in line
               for line in plan_mismatches(units, CampaignResults.from_dict(added)))
    forged = copy.deepcopy(data)
    _cut(_run(forged, "wind=0.2"), 40)  # cut, no stop recorded: the plan says 120
    assert any("holds 40 episodes, the campaign's plan 120" in line
               for line in plan_mismatches(units, CampaignResults.from_dict(forged)))


def _cut(run: dict, n: int) -> None:
    for key in ("outcomes", "lengths", "episode_optimal"):
        run[key] = run[key][:n]
    tally = {"successes": "success", "collisions": "collision", "timeouts": "timeout",
             "halted": "halted"}
    run.update({k: run["outcomes"].count(v) for k, v in tally.items()}, episodes=n,
               solvable=sum(o != -1 for o in run["episode_optimal"]))
