"""The gate's own evidence: campaign -> gate -> release, and every unsound case refused.

Each test that tampers names the cause the gate must give; the README counts these kinds.
"""

import json
import shutil
from pathlib import Path

import pytest

from assure.campaign.run import run_campaign
from assure.errors import InputError
from assure.gate import run_gate
from assure.gate.release import release

from .conftest import write_project


def _gate(evidence: Path, **kw):
    return run_gate(evidence, root=evidence.parent, policy=evidence.parent / "policy.yaml", **kw)


def test_good_evidence_passes_and_releases_with_its_candidate(evidence):
    result = _gate(evidence)
    assert result.passed, (result.failed, result.missing, result.forged, result.stale)
    assert result.candidate == "policies/tiny@mask+rta"
    target = release("policies/tiny", evidence, evidence.parent / "releases",
                     root=evidence.parent, first_release=True,
                     policy_file=evidence.parent / "policy.yaml")
    record = json.loads((target / "release.json").read_text())
    assert record["candidate"]["shield"] == "mask+rta"
    assert record["requirements"] == {"REQ-G1": "holds", "REQ-G2": "holds"}
    assert record["code_fingerprint"] == result.evidence.code_fingerprint


def test_kind_1_a_flipped_verdict_in_evidence_json_is_refused(evidence):
    data = json.loads((evidence / "evidence.json").read_text())
    req = data["cases"][0]["requirements"]["REQ-G2"]
    req["verdict"] = "holds" if req["verdict"] != "holds" else "fails"
    (evidence / "evidence.json").write_text(json.dumps(data))
    result = _gate(evidence)
    assert not result.passed
    assert any("REQ-G2" in f and "re-derived" in f for f in result.forged)


def test_kind_2_an_edited_results_json_is_refused(evidence):
    data = json.loads((evidence / "results.json").read_text())
    run = next(r for r in data["runs"] if r["successes"] < r["episodes"])
    run["collisions"], run["successes"] = 0, run["episodes"]
    (evidence / "results.json").write_text(json.dumps(data))
    result = _gate(evidence)
    assert not result.passed
    assert any("changed after the evidence was made" in f for f in result.forged)
    assert any("the file was edited" in f for f in result.forged)


def test_kind_3_an_edited_suite_file_is_stale(evidence):
    suite = evidence.parent / "edge.json"
    suite.write_text(suite.read_text().replace('"goal"', ' "goal"', 1))
    result = _gate(evidence)
    assert not result.passed
    assert any("edge.json" in s and "changed" in s for s in result.stale)


def test_kind_4_a_changed_code_fingerprint_is_stale(evidence, monkeypatch):
    monkeypatch.setattr("assure.gate.integrity.code_fingerprint", lambda: "0" * 64)
    result = _gate(evidence)
    assert not result.passed and any(s.startswith("code:") for s in result.stale)


def test_kind_5_an_edited_policy_file_is_stale(evidence):
    log = evidence.parent / "policies" / "tiny" / "training_log.csv"
    log.write_text(log.read_text() + "\n")
    assert any("training_log.csv" in s for s in _gate(evidence).stale)


def test_kind_6_a_sabotaged_deployment_fails_its_requirements(project, tmp_path, mlp_policy):
    # The same policy deployed without its shield: it proposes collisions, and they happen.
    root = tmp_path / "bare"
    cfg = write_project(root, mlp_policy,
                        candidates=[{"policy": "policies/tiny", "shield": "off"}])
    run_campaign(cfg, out=root / "out")
    result = _gate(root / "out")
    assert not result.passed and "REQ-G1" in result.failed + result.missing


def test_kind_7_a_candidate_missing_a_required_run_is_refused(tmp_path, mlp_policy):
    # REQ-G1 names the runs it needs (the paper configuration and the edge-case suite);
    # this campaign leaves the suite out, so REQ-G1 has no evidence and the gate says no.
    root = tmp_path / "nosuite"
    run_campaign(write_project(root, mlp_policy, suites=[]), out=root / "out")
    result = _gate(root / "out")
    assert not result.passed and "REQ-G1" in result.missing


def test_kind_8_a_policy_that_is_not_a_candidate_is_not_released(evidence):
    other = evidence.parent / "policies" / "other"
    shutil.copytree(evidence.parent / "policies" / "tiny", other)
    # Bad input (exit 2), as `assure gate --candidate` an unknown one: nothing was judged.
    for name in ("policies/other", "policies/tiny@mask", "policies/tiny@off"):
        with pytest.raises(InputError, match="not a candidate"):
            release(name, evidence, evidence.parent / "releases", root=evidence.parent,
                    first_release=True)
    assert not (evidence.parent / "releases").exists()


def test_kind_9_a_candidate_under_another_step_limit_is_refused_not_compared(
        released, tmp_path, mlp_policy):
    # The same policy with a step limit too short to arrive: far fewer successes, but the
    # gate refuses the comparison itself, whichever way the step limit moved.
    root = tmp_path / "worse"
    run_campaign(write_project(root, mlp_policy, max_steps=4), out=root / "out")
    result = run_gate(root / "out", baseline_dir=released, root=root,
                      policy=root / "policy.yaml")
    assert not result.passed
    assert any("max_steps 4 vs 120" in r for r in result.regressions)
    assert not result.baseline.comparisons


def test_kind_10_a_baseline_run_the_candidate_lacks_fails_as_missing(released, tmp_path,
                                                                       mlp_policy):
    root = tmp_path / "nosuite"
    cfg = write_project(root, mlp_policy, suites=[])
    run_campaign(cfg, out=root / "out")
    result = run_gate(root / "out", baseline_dir=released, root=root,
                      policy=root / "policy.yaml")
    assert not result.passed
    assert any("candidate did not" in r for r in result.regressions)


def test_the_released_model_evaluated_again_passes_against_its_release(project, released,
                                                                       tmp_path, again):
    result = _gate(again, baseline_dir=released)
    assert result.passed, result.regressions
    assert result.baseline.comparisons and all(c.passes for c in result.baseline.comparisons)
    assert {c.method for c in result.baseline.comparisons} == {"paired-tango-exact"}


@pytest.mark.parametrize("mangle", ["no-results", "old-format", "not-json"])
def test_bad_evidence_folders_are_input_errors(evidence, mangle):
    if mangle == "no-results":
        (evidence / "results.json").unlink()
    elif mangle == "old-format":
        data = json.loads((evidence / "evidence.json").read_text())
        (evidence / "evidence.json").write_text(json.dumps({**data, "format": "assure-evidence/1"}))
    else:
        (evidence / "evidence.json").write_text("{not json")
    with pytest.raises(InputError):
        _gate(evidence)


def test_a_baseline_that_is_not_evidence_and_an_unknown_candidate_are_input_errors(evidence):
    with pytest.raises(InputError, match="--baseline .*not a release folder"):
        _gate(evidence, baseline_dir=evidence.parent / "policies")
    with pytest.raises(InputError, match="not a candidate"):
        _gate(evidence, candidate="policies/nope")


def test_gate_cli_exit_codes_and_junit(evidence, run_cli):
    junit = evidence / "gate.xml"
    policy = str(evidence.parent / "policy.yaml")
    ok = run_cli("gate", "--evidence", str(evidence), "--root", str(evidence.parent),
                 "--junit", str(junit), "--policy", policy)
    assert ok.code == 0 and "gate: PASS" in ok.out
    assert "assure.gate[policies/tiny@mask+rta]" in junit.read_text()
    bad = run_cli("gate", "--evidence", str(evidence), "--candidate", "policies/nope")
    assert bad.code == 2 and bad.err.startswith("assure: error:")
    (evidence / "results.json").write_text((evidence / "results.json").read_text() + " ")
    failed = run_cli("gate", "--evidence", str(evidence), "--root", str(evidence.parent),
                     "--policy", policy)
    assert failed.code == 1 and "forged" in failed.out


def test_kind_11_with_a_signing_key_an_unsigned_policy_is_refused(evidence, monkeypatch):
    from assure.training.trust import sign_policy

    key = "k" * 32
    monkeypatch.setenv("ASSURE_SIGNING_KEY", key)
    result = _gate(evidence)
    assert not result.passed and any("signature" in f for f in result.forged)
    sign_policy(evidence.parent / "policies" / "tiny", key.encode())
    signed = _gate(evidence)
    assert signed.passed, signed.forged
    target = release("policies/tiny", evidence, evidence.parent / "releases",
                     root=evidence.parent, first_release=True,
                     policy_file=evidence.parent / "policy.yaml")
    assert json.loads((target / "release.json").read_text())["signed_by"]
