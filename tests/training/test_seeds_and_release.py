"""Multi-seed training dispatch and releasing a policy through the gate."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from assure.errors import CheckFailed
from assure.fileio import atomic_write_json, sha256_file
from assure.gate.release import release
from assure.navigators.registry import make_navigator
from assure.safety.evidence import EvidenceItem, EvidenceSet, RequirementVerdict, write_evidence
from assure.training.loop import TrainOptions
from assure.training.seeds import train_seeds


def test_each_seed_trains_its_own_policy(tmp_path: Path, tiny_curriculum) -> None:
    options = TrainOptions("ppo", tiny_curriculum, seed=0)
    done = train_seeds(options, [4, 5], str(tmp_path / "p"), "tests", eval_episodes=0)
    folders = sorted(run.out for run, _ in done)
    assert folders == [str(tmp_path / "p-seed4"), str(tmp_path / "p-seed5")]
    weights = {sha256_file(Path(f) / "policy.safetensors") for f in folders}
    assert len(weights) == 2  # different seeds, different networks
    for folder in folders:
        assert json.loads((Path(folder) / "manifest.json").read_text())["seeds"]
        make_navigator(folder)


def _evidence(folder: Path, verdict: str, inputs: dict[str, str]) -> Path:
    item = EvidenceItem("R.1", "R", "R.1", "value", verdict, f"R {verdict}", inputs=inputs)
    req = RequirementVerdict("R", verdict, True, "R holds", (item,))
    write_evidence(folder / "evidence.json", EvidenceSet((req,), inputs, "t", "2026"))
    atomic_write_json(folder / "results.json", {"runs": []})
    return folder


def test_release_copies_a_policy_that_passed(mlp_policy: Path, tmp_path: Path) -> None:
    inputs = {"ppo/manifest.json": sha256_file(mlp_policy / "manifest.json")}
    ev = _evidence(tmp_path / "ev", "holds", inputs)
    target = release(mlp_policy, ev, tmp_path / "releases", root=mlp_policy.parent)
    manifest = json.loads((target / "release.json").read_text())
    assert manifest["gate"]["passed"] and manifest["evidence_sha256"] == sha256_file(
        ev / "evidence.json")
    assert manifest["files"]["manifest.json"] == inputs["ppo/manifest.json"]
    make_navigator(str(target))  # the released copy still loads, hashes checked


def test_release_refuses_a_failed_gate_or_foreign_evidence(mlp_policy: Path, tmp_path: Path):
    inputs = {"ppo/manifest.json": sha256_file(mlp_policy / "manifest.json")}
    failed = _evidence(tmp_path / "failed", "fails", inputs)
    with pytest.raises(CheckFailed, match="gate failed"):
        release(mlp_policy, failed, tmp_path / "r", root=mlp_policy.parent)
    foreign = _evidence(tmp_path / "foreign", "holds", {})
    with pytest.raises(CheckFailed, match="not made from this policy"):
        release(mlp_policy, foreign, tmp_path / "r", root=mlp_policy.parent)
    assert not (tmp_path / "r").exists() or not any((tmp_path / "r").iterdir())
