"""Campaigns for the gate's end-to-end tests: a tiny policy as the candidate, evaluated for real.

The requirements are small on purpose (tens of episodes, not thousands), so each campaign
takes seconds; the mechanics judged are the shipped gate's.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from assure.campaign.run import run_campaign
from assure.fileio import sha256_file
from assure.world.sampling import sample_layouts
from assure.world.suite import load_suite, save_suite

REQUIREMENTS = {
    "version": 1,
    "requirements": [
        {"id": "REQ-G1", "statement": "The deployed recommender shall not collide.",
         "rationale": "Gate tests.", "ffa_rows": ["FFA-DM-3"], "verification": ["test"],
         "required": True, "criteria": [{
             "id": "REQ-G1.1", "kind": "proportion", "description": "No collision.",
             "select": {"shield": ["deployed"], "fault": ["none"]},
             "events": "collisions", "trials": "episodes", "group_by": ["navigator", "shield"],
             "require_suites": ["paper-12-10", "edge-cases"], "max_events": 0,
             "min_trials": 40}]},
        {"id": "REQ-G2", "statement": "The deployed recommender shall mostly succeed.",
         "rationale": "Gate tests.", "ffa_rows": ["FFA-DM-1"], "verification": ["test"],
         "required": True, "criteria": [{
             "id": "REQ-G2.1", "kind": "proportion", "description": "Success.",
             "select": {"shield": ["deployed"], "fault": ["none"]},
             "events": "successes", "trials": "solvable", "group_by": ["navigator"],
             "min_lower": 0.5, "min_trials": 40}]},
    ],
}


def _row(row_id: str, guideword: str, req_id: str) -> dict:
    return {"id": row_id, "guideword": guideword, "deviation": "d", "effects": "e",
            "hazard": "H-T", "severity": "catastrophic", "requirements": [req_id]}


FFA = {"system": "gate tests",
       "assumptions": [{"id": "A-SENSING", "text": "The obstacle sensors read the four "
                        "neighbouring cells correctly."}],
       "hazards": [{"id": "H-T", "name": "crash", "severity": "catastrophic"}],
       "functions": [{"id": "F-T", "name": "Move", "allocated_to": "recommender",
                      "deviations": [
                          _row("FFA-DM-3", "provided incorrectly", "REQ-G1"),
                          _row("FFA-DM-1", "not provided", "REQ-G2"),
                          {"id": "FFA-T3", "guideword": "provided when not required",
                           "deviation": "d", "effects": "e", "severity": "none"}]}]}
"""An FFA the test requirements trace to without a defect (the release policy checks it)."""


def write_policy(root: Path, name: str = "policy.yaml", **over) -> Path:
    """A release policy for the test project: its requirements and FFA pinned, the
    campaign write_project configures as the minimum (no controls unless ``over`` adds
    them)."""
    copy = root / ".policy-suite.json"
    save_suite(copy, load_suite(root / "edge.json"))  # as the campaign copies the suite
    spec = {"version": 1,
            "requirements": {"path": "requirements.yaml",
                             "sha256": sha256_file(root / "requirements.yaml")},
            "ffa": {"path": "ffa.yaml", "sha256": sha256_file(root / "ffa.yaml")},
            "required": ["REQ-G1", "REQ-G2"],
            "comparisons": {"alpha": 0.05, "runs": [
                {"suite": "paper-*", "margin": 0.2, "min_episodes": 40},
                {"suite": "edge-cases", "per_layout": True, "min_episodes": 1}]},
            "campaign": {"paper": {"episodes": 40, "configurations": [[12, 10]]},
                         "suites": [{"name": "edge-cases", "sha256": sha256_file(copy)}]},
            "conditions": {"max_steps": 120, "deterministic": False}, **over}
    copy.unlink()
    (root / name).write_text(yaml.safe_dump(spec))
    return root / name


def write_project(root: Path, policy: Path, **over) -> Path:
    """A project folder: the tiny policy, a suite, requirements, an FFA, a release policy
    (policy.yaml) and a campaign config."""
    root.mkdir(parents=True, exist_ok=True)
    if not (root / "policies" / "tiny").exists():
        shutil.copytree(policy, root / "policies" / "tiny")
    save_suite(root / "edge.json", sample_layouts((10, 10), 8, 20, 7).layouts())
    (root / "requirements.yaml").write_text(yaml.safe_dump(REQUIREMENTS))
    (root / "ffa.yaml").write_text(yaml.safe_dump(FFA))
    write_policy(root)
    cfg = {"name": "gate-e2e", "seed": 1, "max_steps": 120, "chunk": 40, "workers": 1,
           "navigators": [{"name": "heuristic"}],
           "candidates": [{"policy": "policies/tiny", "shield": "mask+rta"}],
           "paper": {"episodes": 40, "configurations": [[12, 10]]},
           "suites": [{"name": "edge-cases", "file": "edge.json"}],
           "requirements": "requirements.yaml", "ffa": "ffa.yaml",
           "comparisons": {"alpha": 0.05, "runs": [
               {"suite": "paper-*", "margin": 0.2, "min_episodes": 40},
               {"suite": "edge-cases", "per_layout": True, "min_episodes": 1}]},
           "output": "out", **over}
    (root / "campaign.yaml").write_text(yaml.safe_dump(cfg))
    return root / "campaign.yaml"


@pytest.fixture(scope="session")
def project(tmp_path_factory: pytest.TempPathFactory, mlp_policy: Path) -> Path:
    """A project whose campaign has run: ``<root>/out`` is good evidence for policies/tiny.
    Run once per session and shared: read it only (``evidence`` is a private copy)."""
    root = tmp_path_factory.mktemp("gate") / "project"
    run_campaign(write_project(root, mlp_policy), out=root / "out")
    return root


@pytest.fixture
def evidence(project: Path, tmp_path: Path) -> Path:
    """A private copy of the project (to tamper with), returned as its evidence folder."""
    copy = tmp_path / "project"
    shutil.copytree(project, copy)
    return copy / "out"


@pytest.fixture(scope="module")
def released(project: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The project's candidate released (a first release): the baseline of later gates."""
    from assure.gate.release import release

    out = tmp_path_factory.mktemp("released") / "releases"
    return release("policies/tiny", project / "out", out, root=project, first_release=True,
                   policy_file=project / "policy.yaml")


def rerun_as(project: Path, root: Path, name: str) -> Path:
    """The project's campaign run again under another name: the same runs, another
    results.json (so not the released evidence itself)."""
    shutil.copytree(project, root)
    shutil.rmtree(root / "out")
    cfg = yaml.safe_load((root / "campaign.yaml").read_text())
    (root / "campaign.yaml").write_text(yaml.safe_dump({**cfg, "name": name}))
    run_campaign(root / "campaign.yaml", out=root / "out")
    return root / "out"


@pytest.fixture(scope="session")
def _again_once(project: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return rerun_as(project, tmp_path_factory.mktemp("again") / "again", "gate-e2e-again")


@pytest.fixture
def again(_again_once: Path, tmp_path: Path) -> Path:
    """The project's campaign run again as gate-e2e-again (``rerun_as``; once per session),
    in a private copy at ``tmp_path / "again"``: its evidence folder."""
    shutil.copytree(_again_once.parent, tmp_path / "again")
    return tmp_path / "again" / "out"


def null_policy(source: Path, target: Path, north: bool = False) -> Path:
    """A copy of a policy folder whose action head is zeroed: every move 1/4, or, with
    ``north``, a bias that puts (nearly) all weight on north. Re-manifested, so it loads as
    any policy folder does."""
    import torch
    from safetensors.torch import save_file

    from assure.training.artifact import read_manifest, read_weights, write_manifest

    shutil.copytree(source, target)
    weights = read_weights(target / "policy.safetensors")
    weights["action_net.weight"] = torch.zeros_like(weights["action_net.weight"])
    bias = torch.zeros_like(weights["action_net.bias"])
    if north:
        bias[0] = 50.0  # softmax: north with probability 1 - 3e-22
    weights["action_net.bias"] = bias
    save_file({k: v.contiguous() for k, v in weights.items()}, target / "policy.safetensors")
    manifest = read_manifest(target)
    write_manifest(target, {k: v for k, v in manifest.items() if k != "files"})
    return target
