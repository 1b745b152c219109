"""A candidate deployed behind a shield with the risk part runs end to end through the CLI.

Its declaration (the disturbance model the risk part assumes, delta, fallback) is what the
config says, is recorded in results.json and evidence.json, and is the model the shield
flew: every stored work unit of the candidate's deployed runs was built from it, and the
run records carry the figures computed with it.
"""

from __future__ import annotations

import json
import shutil
import sqlite3
from pathlib import Path

import pytest
import yaml

from assure.gate.decision import run_gate
from assure.shield.risk import episode_bound

DECLARED = {"assume": "wind=0.02,sensor-miss=0", "delta": 0.05, "fallback": "least-risky"}
CANONICAL = "wind=0.02,sensor-miss=0;delta=0.05;fallback=least-risky"


def _project(root: Path, policy: Path) -> Path:
    shutil.copytree(policy, root / "policies" / "tiny")
    cfg = {"name": "risk-candidate", "seed": 1, "max_steps": 60, "chunk": 20, "workers": 1,
           "navigators": [{"name": "heuristic"}],
           "candidates": [{"policy": "policies/tiny", "shield": "mask+risk",
                           "assume": "wind=0.02", "risk_delta": 0.05}],
           "paper": {"episodes": 20, "configurations": [[8, 4]]}, "output": "out"}
    (root / "campaign.yaml").write_text(yaml.safe_dump(cfg))
    return root / "campaign.yaml"


def test_a_risk_candidate_runs_and_its_declaration_is_recorded_and_flown(
        run_cli, tmp_path: Path, mlp_policy: Path) -> None:
    config = _project(tmp_path, mlp_policy)
    res = run_cli("run-campaign", "--config", str(config), "--out", str(tmp_path / "out"))
    assert res.code == 0, res.err
    assert "Traceback" not in res.err
    out = tmp_path / "out"
    results = json.loads((out / "results.json").read_text())
    (cand,) = results["candidates"]
    assert cand["name"] == "policies/tiny@mask+risk" and cand["risk"] == DECLARED
    (case,) = json.loads((out / "evidence.json").read_text())["cases"]
    assert case["candidate"]["risk"] == DECLARED

    deployed = [r for r in results["runs"]
                if r["navigator"] == "policies/tiny" and r["shield"] == "mask+risk"]
    assert deployed, "the candidate's deployed run is missing"
    for run in deployed:
        assert run["risk"] == DECLARED
        # The analytic bound beside the measured rate is computed at the declared delta.
        assert run["risk_bound"] == pytest.approx(episode_bound(0.05, run["lengths"]))
    with sqlite3.connect(out / "campaign.sqlite") as db:
        specs = [json.loads(s) for (s,) in db.execute("SELECT spec FROM units")]
    flown = {s["risk"] for s in specs if s["shield"] == "mask+risk"}
    assert flown == {CANONICAL}  # what assure.campaign.units.execute builds the shield from

    # The gate reads the declaration back and re-derives the same evidence.
    gate = run_gate(out, root=tmp_path)
    assert gate.forged == [] and gate.candidate == cand["name"]
