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


def test_a_search_that_fails_in_its_process_is_reported_by_name(tmp_path):
    import multiprocessing

    import pytest

    from assure.campaign.falsification import _FalsifyJob, _receive, _search
    from assure.errors import InputError

    job = _FalsifyJob("k", "policies/none", str(tmp_path / "missing"), "off", 8, None, 0,
                      50, 16)
    spawn = multiprocessing.get_context("spawn")
    mine, theirs = spawn.Pipe(duplex=False)
    process = spawn.Process(target=_search, args=(job, theirs), daemon=True)
    process.start()
    theirs.close()
    with pytest.raises(InputError, match=r"^falsification of policies/none: ") as err:
        _receive(job, process, mine)
    assert "\n" not in str(err.value)
    assert not process.is_alive()
