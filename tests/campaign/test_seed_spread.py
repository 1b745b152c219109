"""Other training seeds in a campaign: paper configurations only, listed under their policy,
and drawn as the training section's seed spread."""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

from assure.campaign.run import run_campaign
from assure.data import paper_tables
from assure.results.training import TrainingSection
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite


def test_a_seed_runs_the_paper_configurations_only_and_is_spread_in_the_report(
    tmp_path: Path, lstm_policy: Path
) -> None:
    for name in ("p", "p-seed1"):
        shutil.copytree(lstm_policy, tmp_path / "policies" / name)
    save_suite(tmp_path / "edge.json", sample_layouts((8, 8), 4, 5, 2).layouts())
    configs = [[int(x) for x in c.split("/")] for c in paper_tables()["configurations"][:2]]
    cfg = {"name": "seeds", "root": ".", "seed": 1, "max_steps": 60, "chunk": 10,
           "navigators": [{"name": "policies/p", "shields": ["off"]},
                          {"name": "policies/p-seed1", "shields": ["off"],
                           "seed_of": "policies/p"}],
           "paper": {"episodes": 10, "configurations": configs},
           "suites": [{"name": "edge", "file": "edge.json"}],
           "output": "out"}
    (tmp_path / "campaign.yaml").write_text(yaml.safe_dump(cfg))
    outcome = run_campaign(tmp_path / "campaign.yaml", out=tmp_path / "out")
    suites = {(r["navigator"], r["suite"]) for r in outcome.results["runs"]}
    assert ("policies/p", "edge") in suites and ("policies/p-seed1", "edge") not in suites
    assert ("policies/p-seed1", "paper-32-32") in suites
    (entry,) = outcome.results["training"]
    assert entry["policy"] == "policies/p" and entry["seeds"][0]["policy"] == "policies/p-seed1"
    training = TrainingSection.from_dict(outcome.results["training"])  # read back as written
    assert training.to_dict() == outcome.results["training"]
    assert training.seed_names() == {"policies/p-seed1"}
    html = (tmp_path / "out" / "report.html").read_text()
    assert "Seed spread: policies/p" in html and "policies/p-seed1 (seed 3)" in html

