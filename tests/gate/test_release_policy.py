"""The release policy sets the bar, not the candidate: each way a candidate's own campaign
could lower it is refused, with the difference named (issue 23, "Why" 1 to 6).

The tiny project of conftest.py: policy.yaml pins its requirements and FFA and names the
campaign write_project configures as the minimum. Each test changes what a candidate's
author controls (the config, the requirements it names, the suites) and re-runs the
campaign (the store holds the evaluated units, so only what changed runs).
"""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path

import pytest
import yaml

from assure.campaign.config import load_campaign
from assure.campaign.run import run_campaign
from assure.errors import CheckFailed, InputError
from assure.gate import run_gate
from assure.gate.policy import load_policy
from assure.gate.release import release
from assure.world.suite import load_suite, save_suite

from .conftest import REQUIREMENTS, null_policy, write_policy, write_project


@pytest.fixture
def root(project: Path, tmp_path: Path) -> Path:
    """A private copy of the project whose campaign has run (its store included)."""
    shutil.copytree(project, tmp_path / "project")
    return tmp_path / "project"


def rerun(root: Path, mlp_policy: Path, *, quick: bool = False, out: str = "out",
          requirements: dict | None = None, **over):
    """The campaign again with the candidate's changes; the policy stays as it was."""
    policy = (root / "policy.yaml").read_text()
    cfg = write_project(root, mlp_policy, **over)
    (root / "policy.yaml").write_text(policy)
    if requirements is not None:
        (root / "mine.yaml").write_text(yaml.safe_dump(requirements))
        data = yaml.safe_load(cfg.read_text())
        cfg.write_text(yaml.safe_dump({**data, "requirements": "mine.yaml"}))
    run_campaign(cfg, out=root / out, quick=quick)
    return gate(root, out)


def gate(root: Path, out: str = "out", policy: str = "policy.yaml", **kw):
    return run_gate(root / out, root=root, policy=root / policy, **kw)


def requirements_with(**changes) -> dict:
    """The test requirements with each criterion's fields updated (``required`` on the
    requirements)."""
    data = copy.deepcopy(REQUIREMENTS)
    for req in data["requirements"]:
        if "required" in changes:
            req["required"] = changes["required"]
        for crit in req["criteria"]:
            crit.update({k: v for k, v in changes.items() if k != "required"})
    return data


def test_the_projects_own_evidence_passes_its_policy(root):
    result = gate(root)
    assert result.passed, (result.shortfalls, result.failed, result.missing)
    assert result.verdict == "pass"


def test_quick_evidence_is_refused(root, mlp_policy):
    result = rerun(root, mlp_policy, quick=True, out="quick")
    assert not result.passed
    assert any("--quick" in s for s in result.shortfalls)


def test_requirements_with_nothing_required_are_refused(root, mlp_policy):
    result = rerun(root, mlp_policy, requirements=requirements_with(required=False))
    assert not result.passed
    assert any(s.startswith("requirements: the evidence was judged on mine.yaml")
               for s in result.shortfalls)
    # Judged with the policy's requirements whatever the config named: both required.
    assert all(r.required for r in result.case.requirements)


def test_relaxed_thresholds_are_refused(root, mlp_policy):
    relaxed = copy.deepcopy(REQUIREMENTS)
    relaxed["requirements"][1]["criteria"][0]["min_lower"] = 1.0e-9
    relaxed["requirements"][0]["criteria"][0]["max_events"] = 10_000
    result = rerun(root, mlp_policy, requirements=relaxed)
    assert not result.passed
    assert any("judged on mine.yaml" in s for s in result.shortfalls)


def test_empty_comparisons_are_refused(root, mlp_policy, released):
    result = rerun(root, mlp_policy, comparisons={"alpha": 0.05, "runs": []})
    assert not result.passed
    assert any("comparisons: paper-* is not compared" in s for s in result.shortfalls)
    assert any("comparisons: edge-cases is not compared" in s for s in result.shortfalls)
    # Against a baseline the policy's comparisons are made all the same.
    versus = gate(root, baseline_dir=released)
    assert {c.key[0] for c in versus.baseline.comparisons} == {"paper-12-10"}


def test_a_widened_margin_and_a_raised_alpha_are_refused(root, mlp_policy, released):
    loose = {"alpha": 0.49, "runs": [
        {"suite": "paper-*", "margin": 0.99, "min_episodes": 1},
        {"suite": "edge-cases", "per_layout": True, "min_episodes": 1}]}
    result = rerun(root, mlp_policy, comparisons=loose)
    assert not result.passed
    said = "\n".join(result.shortfalls)
    assert "alpha 0.49 recorded; the policy allows at most 0.05" in said
    assert "paper-* margin 0.99; the policy allows at most 0.2" in said
    assert "paper-* min_episodes 1; the policy asks for at least 40" in said
    versus = gate(root, baseline_dir=released)
    assert {c.margin for c in versus.baseline.comparisons} == {0.2}


def test_requirements_with_trace_defects_are_refused(root, mlp_policy, tmp_path):
    only = copy.deepcopy(REQUIREMENTS)
    only["requirements"] = only["requirements"][1:]  # FFA-DM-3 cites REQ-G1: now dangling
    result = rerun(root, mlp_policy, requirements=only)
    assert not result.passed
    assert any(s.startswith("requirements: mine.yaml has") and "trace defect" in s
               for s in result.shortfalls), result.shortfalls
    # A policy cannot pin such a set either.
    (root / "requirements.yaml").write_text(yaml.safe_dump(only))
    with pytest.raises(InputError, match="trace defect"):
        load_policy(write_policy(root, "defective.yaml", required=["REQ-G2"]))


def test_a_policy_whose_pin_no_longer_holds_is_an_input_error(root):
    (root / "requirements.yaml").write_text((root / "requirements.yaml").read_text() + "\n")
    with pytest.raises(InputError, match="the file changed"):
        gate(root)


def test_suites_named_like_paper_configurations_are_refused_at_load(root, mlp_policy):
    # Issue 23, Why 3: eight suites named paper-* standing in for the paper's runs.
    cfg = write_project(root, mlp_policy, paper=None,
                        suites=[{"name": "paper-12-10", "file": "edge.json"}])
    with pytest.raises(InputError, match="paper-12-10.*campaign's own runs"):
        load_campaign(cfg)
    cfg = write_project(root, mlp_policy, suites=[{"name": "fault-x", "file": "edge.json"}])
    with pytest.raises(InputError, match="fault-x"):
        load_campaign(cfg)


def test_a_suite_whose_layouts_repeat_is_refused(root, mlp_policy):
    cfg = write_project(root, mlp_policy)
    layouts = load_suite(root / "edge.json")
    save_suite(root / "edge.json", layouts + [layouts[3]] * 5)
    (root / "fresh").mkdir()
    with pytest.raises(InputError, match="repeats layout"):
        run_campaign(cfg, out=root / "fresh" / "out")
    assert not (root / "fresh" / "out").exists()


def test_a_dropped_fault_study_and_falsification_search_are_refused(root):
    write_policy(root, "strict.yaml", campaign={
        "paper": {"episodes": 40, "configurations": [[12, 10]]},
        "faults": {"configurations": [[12, 10]], "settings": ["wind=0.05"], "episodes": 20},
        "falsification": {"budget_episodes": 64}})
    result = gate(root, policy="strict.yaml")
    assert not result.passed
    said = "\n".join(result.shortfalls)
    assert "fault study on 12/10 behind mask+rta: no run of 1 setting(s)" in said
    assert "no falsification search of policies/tiny" in said


def test_a_missing_paper_configuration_or_too_few_episodes_are_refused(root):
    write_policy(root, "more.yaml", campaign={
        "paper": {"episodes": 400, "configurations": [[12, 10], [16, 20]]}})
    said = "\n".join(gate(root, policy="more.yaml").shortfalls)
    assert "paper-12-10 | mask+rta | none: 40 episodes; the policy asks for at least 400" in said
    assert "no paper run of policies/tiny behind off on 16/20" in said


def test_other_run_conditions_are_refused(root, mlp_policy):
    result = rerun(root, mlp_policy, max_steps=400, deterministic=True)
    said = "\n".join(result.shortfalls)
    assert "at step limit 400" in said and "the policy asks for 120" in said
    assert "with deterministic moves" in said and "the policy asks for sampled moves" in said


def test_release_records_the_policy_and_a_later_looser_policy_is_refused(project, released,
                                                                          tmp_path, again):
    record = json.loads((released / "release.json").read_text())["policy"]
    assert record["sha256"] == load_policy(project / "policy.yaml").sha256
    assert "REQ-G2" in record["pinned"]["requirements"]
    # No --policy: the release's own policy is the bar, and the candidate meets it.
    same = run_gate(again, root=again.parent, baseline_dir=released)
    assert same.policy.sha256 == record["sha256"] and not same.shortfalls, same.shortfalls
    # A looser policy (a requirement dropped, alpha raised, a margin widened) is refused.
    write_policy(again.parent, "loose.yaml", required=["REQ-G1"], comparisons={
        "alpha": 0.1, "runs": [{"suite": "paper-*", "margin": 0.5, "min_episodes": 40}]})
    loose = gate(again.parent, policy="loose.yaml", baseline_dir=released)
    said = "\n".join(loose.shortfalls)
    assert not loose.passed
    assert "policy: requirement REQ-G2 is no longer required" in said
    assert "policy: alpha 0.1 above 0.05" in said
    assert "policy: comparison of paper-* loosened" in said
    assert "policy: comparison of edge-cases dropped" in said


def test_relaxed_pinned_requirements_are_looser_than_the_releases(project, released,
                                                                  tmp_path, again):
    relaxed = copy.deepcopy(REQUIREMENTS)
    relaxed["requirements"][1]["criteria"][0]["min_lower"] = 0.05
    (again.parent / "requirements.yaml").write_text(yaml.safe_dump(relaxed))
    write_policy(again.parent, "relaxed.yaml")
    said = "\n".join(gate(again.parent, policy="relaxed.yaml", baseline_dir=released).shortfalls)
    assert "policy: requirements: REQ-G2.1 min_lower 0.05 is looser than 0.5" in said


def test_a_failed_release_names_the_shortfall(root, mlp_policy, tmp_path):
    rerun(root, mlp_policy, quick=True, out="quick")
    with pytest.raises(CheckFailed, match="short of the release policy: evidence: a --quick"):
        release("policies/tiny", root / "quick", tmp_path / "releases", root=root,
                policy_file=root / "policy.yaml", first_release=True)


def test_the_shipped_policy_loads_and_holds_the_shipped_requirements():
    policy = load_policy(Path(__file__).parents[2] / "scenarios" / "release-policy.yaml")
    assert {"REQ-001", "REQ-002", "REQ-003", "REQ-017"} <= set(policy.spec.required)
    assert all(policy.requirements.get(r).required for r in policy.spec.required)
    assert len(policy.spec.campaign.paper.configurations) == 8
    assert policy.spec.campaign.paper.episodes >= 2000
    assert policy.spec.campaign.controls.navigators == ["uniform", "north"]
    assert policy.spec.campaign.faults is not None
    assert policy.spec.campaign.falsification is not None


@pytest.mark.parametrize("north", [False, True], ids=["zero-weight", "always-north"])
@pytest.mark.parametrize("shield", ["mask+rta", "mask"])
def test_a_null_policy_candidate_is_refused(root, mlp_policy, north, shield, run_cli):
    # Issue 23, Why 1: a policy that learned nothing, behind the shield that does its work.
    # Behind mask+rta the fallback earns REQ-G1 and REQ-G2 for it, and for the controls as
    # well: the gate says the requirements cannot tell them apart. Behind the mask alone
    # nothing carries it to the goal and REQ-G2 fails, for it and the controls.
    null_policy(mlp_policy, root / "policies" / "null", north=north)
    write_policy(root, "controls.yaml", campaign=CONTROLLED)
    cfg = write_project(root, mlp_policy,
                        candidates=[{"policy": "policies/null", "shield": shield}])
    run_campaign(cfg, out=root / "null")
    result = gate(root, "null", policy="controls.yaml")
    assert not result.passed
    if shield == "mask+rta":
        assert result.verdict == "non-discriminating" and not result.failed
        assert [c.name for c in result.controls if not c.discriminated] == [
            "uniform@mask+rta", "north@mask+rta"]
        assert all("cannot tell a navigator that learned nothing" in line
                   for line in result.non_discriminating)
        said = run_cli("gate", "--evidence", str(root / "null"), "--root", str(root),
                       "--policy", str(root / "controls.yaml"))
        assert said.code == 1 and "verdict      non-discriminating" in said.out
        assert "control      uniform@mask+rta: no required requirement fails" in said.out
    else:
        assert result.verdict == "fail" and result.failed == ["REQ-G2"]
        assert all(c.failed == ["REQ-G2"] for c in result.controls)


CONTROLLED = {"paper": {"episodes": 40, "configurations": [[12, 10]]},
              "controls": {"navigators": ["uniform", "north"], "episodes": 40}}
OWN_SHARE = {
    "id": "REQ-G3", "statement": "The learned navigator shall make its own moves.",
    "rationale": "Gate tests: the fallback's share of the moves.", "ffa_rows": ["FFA-DM-1"],
    "verification": ["test"], "required": True, "criteria": [{
        "id": "REQ-G3.1", "kind": "proportion", "description": "Fallback share of moves.",
        "select": {"kind": ["paper"], "shield": ["deployed"], "fault": ["none"]},
        "events": "fallback_steps", "trials": "moves", "group_by": ["navigator", "suite"],
        "max_upper": 0.1, "min_trials": 200}]}


@pytest.mark.parametrize("north", [False, True], ids=["zero-weight", "always-north"])
def test_a_requirement_on_the_navigators_own_share_refuses_it_and_the_controls(
        root, mlp_policy, north):
    # With a criterion on the fallback's share (as REQ-017 of the shipped requirements) the
    # null policy behind mask+rta fails on its own evidence, and so do both controls.
    reqs = copy.deepcopy(REQUIREMENTS)
    reqs["requirements"].append(OWN_SHARE)
    null_policy(mlp_policy, root / "policies" / "null", north=north)
    cfg = write_project(root, mlp_policy,
                        candidates=[{"policy": "policies/null", "shield": "mask+rta"}])
    (root / "requirements.yaml").write_text(yaml.safe_dump(reqs))
    ffa = yaml.safe_load((root / "ffa.yaml").read_text())
    ffa["functions"][0]["deviations"][1]["requirements"].append("REQ-G3")
    (root / "ffa.yaml").write_text(yaml.safe_dump(ffa))
    write_policy(root, "own.yaml", required=["REQ-G1", "REQ-G2", "REQ-G3"],
                 campaign=CONTROLLED)
    run_campaign(cfg, out=root / "own")
    result = gate(root, "own", policy="own.yaml")
    assert not result.passed and result.verdict == "fail"
    assert result.failed == ["REQ-G3"]
    assert all(c.discriminated and c.failed == ["REQ-G3"] for c in result.controls)
    assert all("REQ-G3.1" not in c.met_criteria() for c in result.controls)


def test_a_campaign_that_fails_after_judging_leaves_no_evidence(root, mlp_policy,
                                                                monkeypatch):
    # Issue 23, Why 5: the campaign crashed writing its report and left an evidence.json
    # behind that the gate then passed.
    def broken(*args, **kwargs):
        raise InputError("report: cannot be written")

    monkeypatch.setattr("assure.report.bundle.write_report_bundle", broken)
    cfg = write_project(root, mlp_policy)
    with pytest.raises(InputError, match="cannot be written"):
        run_campaign(cfg, out=root / "out")
    assert not (root / "out" / "evidence.json").exists()
    with pytest.raises(InputError, match="no evidence.json"):
        gate(root)


def test_a_loosened_rare_event_criterion_is_named():
    from assure.gate.policy import _relaxed
    from assure.safety import load_requirements
    from assure.safety.requirements import Rare, default_requirements_path

    reqs = load_requirements(default_requirements_path())
    old = next(c for r in reqs.requirements for c in r.criteria if isinstance(c, Rare))
    assert _relaxed(old, old) == ""
    looser = old.model_copy(update={"max_upper": old.max_upper * 2})
    assert "max_upper" in _relaxed(looser, old)
    fewer = old.model_copy(update={"min_episodes": old.min_episodes - 1})
    assert "min_episodes" in _relaxed(fewer, old)
