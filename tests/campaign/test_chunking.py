"""How a run is cut into work units, and how many workers run them, change no outcome."""

import json
from pathlib import Path

import numpy as np
import yaml

from assure.campaign.run import run_campaign
from assure.campaign.units import execute, split
from assure.results.layout_source import RandomLayouts
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite


def _run_of(chunk: int) -> list[dict]:
    template = {"navigator": "random", "navigator_path": "random", "navigator_sha256": "",
                "shield": "mask", "fault": "wind=0.2", "suite": "paper-8-6",
                "source": RandomLayouts(8, 6, 3, 500), "deterministic": False,
                "max_steps": 30, "kind": "paper", "campaign_seed": 1}
    parts = [execute(u) for u in split(template, 500, chunk)]
    return {k: np.concatenate([p[k] for p in parts]).tolist() for k in parts[0]}


def test_chunk_500_199_and_1_give_the_same_episodes():
    runs = [_run_of(chunk) for chunk in (500, 199, 1)]
    assert runs[0] == runs[1] == runs[2]
    outcomes = runs[0]["outcome"]  # the draws matter: the sampled walker both wins and loses
    assert 0 < outcomes.count("success") < 500 and "collision" in outcomes


def _campaign(tmp_path: Path, chunk: int, workers: int) -> dict:
    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 6, 12, 5).layouts())
    cfg = {"name": "chunks", "root": ".", "seed": 2, "max_steps": 60, "chunk": chunk,
           "workers": workers, "navigators": [{"name": "random"}, {"name": "heuristic"}],
           "paper": {"episodes": 20, "configurations": [[8, 6]]},
           "suites": [{"name": "tiny", "file": "tiny.json"}],
           "faults": {"navigators": ["random"], "settings": ["wind=0.2"],
                      "configurations": [{"size": 8, "obstacles": 6}], "episodes": 12},
           "output": "out"}
    path = tmp_path / f"c{chunk}-{workers}.yaml"
    path.write_text(yaml.safe_dump(cfg))
    out = tmp_path / f"o{chunk}-{workers}"
    run_campaign(path, out=out)
    return json.loads((out / "results.json").read_text())


def _outcomes(results: dict) -> list:
    runs = [*results["runs"], *results["faults"]]
    return sorted(json.dumps(r, sort_keys=True) for r in runs)


def test_a_campaign_gives_the_same_results_at_any_chunk_and_worker_count(tmp_path):
    base = _campaign(tmp_path, 20, 1)
    assert base["runs"]
    for chunk, workers in ((1, 1), (7, 2)):
        assert _outcomes(_campaign(tmp_path, chunk, workers)) == _outcomes(base)
