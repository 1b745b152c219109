"""A candidate outside the project root (a model downloaded beside the checkout, the usual CI
case): its campaign runs end to end and its evidence gates when the gate's caller names the
folder; a folder only results.json names is never read."""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

from assure.campaign.run import run_campaign
from assure.gate.decision import run_gate

from .conftest import write_project


def _project(tmp_path: Path, mlp_policy: Path) -> tuple[Path, Path]:
    root = tmp_path / "project"
    write_project(root, mlp_policy)
    elsewhere = tmp_path / "downloads" / "tiny"
    elsewhere.parent.mkdir()
    shutil.move(root / "policies" / "tiny", elsewhere)
    cfg = yaml.safe_load((root / "campaign.yaml").read_text())
    cfg["candidates"] = [{"policy": str(elsewhere), "shield": "mask+rta"}]
    (root / "campaign.yaml").write_text(yaml.safe_dump(cfg))
    run_campaign(root / "campaign.yaml", out=root / "out")
    return root, elsewhere


def test_a_candidate_outside_the_root_gates_when_its_folder_is_named(tmp_path, mlp_policy):
    root, elsewhere = _project(tmp_path, mlp_policy)
    named = run_gate(root / "out", f"{elsewhere}@mask+rta", root=root,
                     policy=root / "policy.yaml")
    assert named.passed, (named.stale, named.forged, named.shortfalls, named.failed)
    # Not named by the caller: the gate does not read a folder results.json alone names.
    unnamed = run_gate(root / "out", None, root=root, policy=root / "policy.yaml")
    assert not unnamed.passed and len(unnamed.stale) == 1
    assert "lies outside" in unnamed.stale[0] and "--candidate" in unnamed.stale[0]
    # Named, and then changed: stale, as inside the root.
    weights = elsewhere / "policy.safetensors"
    weights.write_bytes(weights.read_bytes() + b"\0")
    changed = run_gate(root / "out", f"{elsewhere}@mask+rta", root=root,
                       policy=root / "policy.yaml")
    assert not changed.passed and any("changed since" in s for s in changed.stale)
