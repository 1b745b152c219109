"""The analyses that run side by side with several workers (falsification per navigator,
distinctness per lesson) give the results they give on one."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import yaml

from assure.campaign.run import run_campaign

FIXTURE = Path(__file__).parent / "fixtures" / "small"


def _run(tmp_path: Path, workers: int) -> dict:
    root = tmp_path / f"w{workers}"
    shutil.copytree(FIXTURE, root, ignore=shutil.ignore_patterns("expected", "out"))
    cfg = yaml.safe_load((root / "campaign.yaml").read_text())
    cfg.update(workers=workers, faults=None, paper={"episodes": 10, "configurations": [[12, 10]]})
    cfg["falsification"] = {**cfg["falsification"], "navigators": ["heuristic", "random"],
                            "budget_episodes": 64}
    (root / "campaign.yaml").write_text(yaml.safe_dump(cfg))
    run_campaign(root / "campaign.yaml", out=root / "out")
    return json.loads((root / "out" / "results.json").read_text())


def test_two_workers_give_the_falsification_and_distinctness_of_one(tmp_path):
    one, two = _run(tmp_path, 1), _run(tmp_path, 2)
    assert [r["navigator"] for r in two["falsification"]["runs"]] == ["heuristic", "random"]
    assert two["falsification"] == one["falsification"]
    assert two["distinctness"] == one["distinctness"]
