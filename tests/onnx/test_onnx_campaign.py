"""Campaigns with ONNX and plugin candidates, and the deployment-equivalence requirement.

The gate tests' tiny project (tests/gate/conftest.py), with the candidate exported to ONNX:
as the candidate itself, and as the deployment artifact of the policy folder.
"""

from __future__ import annotations

import copy
import json
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml

pytest.importorskip("onnxruntime")

from assure.campaign.run import run_campaign  # noqa: E402
from assure.results.equivalence import EquivalenceSection  # noqa: E402

sys.path.insert(0, str(Path(__file__).parents[1] / "gate"))
from conftest import FFA, REQUIREMENTS, write_policy, write_project  # noqa: E402

SCHEMA = Path(__file__).parents[2] / "docs" / "results.schema.json"

EQUIVALENCE = {
    "id": "REQ-E1", "statement": "The deployed artifact shall behave as the verified policy.",
    "rationale": "Campaign tests.", "ffa_rows": ["FFA-DM-3"], "verification": ["test"],
    "required": True, "criteria": [
        {"id": "REQ-E1.1", "kind": "value", "path": "equivalence.*.episodes", "op": ">=",
         "value": 40},
        {"id": "REQ-E1.2", "kind": "value", "path": "equivalence.*.equivalent", "op": "==",
         "value": True},
        {"id": "REQ-E1.3", "kind": "value", "path": "equivalence.*.source_matches",
         "op": "==", "value": True}]}


def _project(root: Path, policy: Path, model_from: Path, **over) -> Path:
    from assure.training.export_onnx import export_onnx

    config = write_project(root, policy, **over)
    export_onnx(model_from, root / "deploy" / "tiny.onnx")
    return config


def _with_equivalence_requirement(root: Path) -> None:
    reqs = copy.deepcopy(REQUIREMENTS)
    reqs["requirements"].append(EQUIVALENCE)
    (root / "requirements.yaml").write_text(yaml.safe_dump(reqs))
    ffa = copy.deepcopy(FFA)  # the FFA row cites it back (the policy checks the trace)
    ffa["functions"][0]["deviations"][0]["requirements"].append("REQ-E1")
    (root / "ffa.yaml").write_text(yaml.safe_dump(ffa))
    write_policy(root)


def test_onnx_candidate_is_judged_and_gated_like_its_policy(tmp_path: Path, mlp_policy: Path,
                                                            run_cli) -> None:
    root = tmp_path / "project"
    config = _project(root, mlp_policy, mlp_policy, candidates=[
        {"policy": "deploy/tiny.onnx", "shield": "mask+rta"},
        {"policy": "policies/tiny", "shield": "mask+rta"}])
    outcome = run_campaign(config, out=root / "out")
    assert (root / "out" / "report.html").is_file()
    runs = {(r["navigator"], r["suite"], r["shield"]): r for r in outcome.results["runs"]}
    # Its own runs, on the same layouts as the policy folder's (the move seed derives from
    # the unit, navigator included; the equivalence phase is what flies both on one seed).
    mine = [key for key in runs if key[0] == "deploy/tiny.onnx"]
    assert {k[2] for k in mine} == {"off", "mask+rta"}
    for nav, suite, shield in mine:
        twin = runs[("policies/tiny", suite, shield)]
        assert runs[(nav, suite, shield)]["layout_source"] == twin["layout_source"]
    case = next(c for c in outcome.evidence.cases
                if c.candidate["name"] == "deploy/tiny.onnx@mask+rta")
    judged = {r.id: r.verdict for r in case.requirements}
    assert judged["REQ-G1"] in ("holds", "fails") and judged["REQ-G2"] in ("holds", "fails")
    gate = run_cli("gate", "--evidence", str(root / "out"), "--root", str(root),
                   "--candidate", "deploy/tiny.onnx@mask+rta",
                   "--policy", str(root / "policy.yaml"))
    assert gate.code == (0 if case.verdict == "holds" else 1), gate.out + gate.err


def test_deployment_equivalence_is_evidence_and_gates(tmp_path: Path, mlp_policy: Path,
                                                      lstm_policy: Path, run_cli) -> None:
    root = tmp_path / "same"
    config = _project(root, mlp_policy, mlp_policy, candidates=[
        {"policy": "policies/tiny", "shield": "mask+rta", "deployment": "deploy/tiny.onnx"}])
    _with_equivalence_requirement(root)
    outcome = run_campaign(config, out=root / "out")
    found = outcome.results["equivalence"]["policies/tiny@mask+rta"]
    assert found["equivalent"] and found["source_matches"] and found["episodes"] == 40
    case = outcome.evidence.cases[0]
    assert {r.id: r.verdict for r in case.requirements}["REQ-E1"] == "holds"

    # The artifact of another policy: the same campaign says it is not what was verified.
    other = tmp_path / "other"
    config = _project(other, mlp_policy, lstm_policy, candidates=[
        {"policy": "policies/tiny", "shield": "mask+rta", "deployment": "deploy/tiny.onnx"}])
    _with_equivalence_requirement(other)
    outcome = run_campaign(config, out=other / "out")
    found = outcome.results["equivalence"]["policies/tiny@mask+rta"]
    assert not found["source_matches"] and found["max_prob_diff"] > 0.01
    case = outcome.evidence.cases[0]
    assert {r.id: r.verdict for r in case.requirements}["REQ-E1"] == "fails"
    gate = run_cli("gate", "--evidence", str(other / "out"), "--root", str(other),
                   "--policy", str(other / "policy.yaml"))
    assert gate.code == 1 and "REQ-E1" in gate.out
    saved = json.loads((other / "out" / "results.json").read_text())
    assert saved["equivalence"] == outcome.results["equivalence"]
    typed = EquivalenceSection.from_dict(saved["equivalence"])  # read back as written
    assert typed.to_dict() == saved["equivalence"]
    assert not typed.records["policies/tiny@mask+rta"].source_matches
    jsonschema.validate(saved, json.loads(SCHEMA.read_text()))  # equivalence as documented


def test_plugin_is_a_campaign_navigator(tmp_path: Path, mlp_policy: Path) -> None:
    root = tmp_path / "project"
    config = write_project(root, mlp_policy, navigators=[
        {"name": "assure.examples.wall_follower:WallFollower"}])
    outcome = run_campaign(config, out=root / "out")
    navs = {r["navigator"] for r in outcome.results["runs"]}
    assert "assure.examples.wall_follower:WallFollower" in navs
