import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from assure.campaign.run import CampaignOutcome, run_campaign
from assure.errors import InputError
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite


def _config(tmp_path: Path, **over) -> Path:
    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 6, 30, 5).layouts())
    cfg = {
        "name": "tiny", "root": ".", "seed": 1, "max_steps": 200, "chunk": 20,
        "navigators": [{"name": "heuristic"}, {"name": "planner"},
                       {"name": "policies/none", "optional": True}],
        "paper": {"episodes": 40, "configurations": [[12, 10], [16, 30]]},
        "suites": [{"name": "tiny", "file": "tiny.json"}],
        "output": "out",
        **over,
    }
    path = tmp_path / "campaign.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def _strip(results: dict) -> dict:
    return {k: v for k, v in results.items() if k not in ("code_version",)}


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, CampaignOutcome]:
    """The tiny campaign (``_config``) run once into ``<root>/o``: the tests read it, or copy
    it to change it."""
    root = tmp_path_factory.mktemp("tiny")
    return root, run_campaign(_config(root), out=root / "o")


@pytest.fixture
def copied(finished: tuple[Path, CampaignOutcome], tmp_path: Path) -> Path:
    """A private copy of the finished campaign's folder (config, suite, store in ``o``)."""
    shutil.copytree(finished[0], tmp_path, dirs_exist_ok=True)
    return tmp_path


def test_quick_campaign_end_to_end(finished):
    root, outcome = finished
    runs = outcome.results["runs"]
    assert {(r["navigator"], r["suite"]) for r in runs} == {
        (n, s) for n in ("heuristic", "planner") for s in ("paper-12-10", "paper-16-30", "tiny")
    }
    assert all(r["episodes"] == (30 if r["suite"] == "tiny" else 40) for r in runs)
    assert any("policies/none" in note for note in outcome.notes)
    saved = json.loads((root / "o" / "results.json").read_text())
    assert saved["runs"][0]["successes"] == runs[0]["successes"]


def test_same_config_same_results_and_resume_skips_done_units(tmp_path):
    cfg = _config(tmp_path)
    a = run_campaign(cfg, out=tmp_path / "a")
    b = run_campaign(cfg, out=tmp_path / "b")
    again = run_campaign(cfg, out=tmp_path / "a")
    assert _strip(a.results) == _strip(b.results) == _strip(again.results)
    assert a.n_units_run > 0 and again.n_units_run == 0


def test_a_store_of_another_campaign_is_refused(copied):
    with pytest.raises(InputError, match="another campaign"):
        run_campaign(_config(copied, name="other"), out=copied / "o")
    with pytest.raises(InputError, match="another campaign"):
        run_campaign(_config(copied), out=copied / "o", quick=True)


def test_an_edited_config_re_runs_only_what_it_changed(finished, copied):
    first = finished[1]
    more = {"episodes": 40, "configurations": [[12, 10], [16, 30], [10, 5]]}
    again = run_campaign(_config(copied, paper=more), out=copied / "o")
    assert 0 < again.n_units_run < first.n_units_run  # the new configuration's units only
    assert again.n_units_run == 2 * 2  # two navigators x 40 episodes in chunks of 20


@pytest.mark.parametrize(
    ("over", "needle"),
    [({"navigators": []}, "key 'navigators'"), ({"chunk": 0}, "key 'chunk'"),
     ({"colour": 1}, "key 'colour'"), ({"navigators": [{"name": "policies/none"}]}, "optional"),
     ({"navigators": [{"name": "heuristic", "seed_of": "policies/p"}]}, "seed_of"),
     ({"navigators": [{"name": "planner"}, {"name": "heuristic", "seed_of": "heuristic"}]},
      "seed_of")],
)
def test_bad_config_is_refused_with_the_key(tmp_path, over, needle):
    with pytest.raises(InputError, match=needle):
        run_campaign(_config(tmp_path, **over), out=tmp_path / "o")


def _units_in(db: Path) -> int:
    try:
        with sqlite3.connect(db) as con:
            return con.execute("SELECT COUNT(*) FROM units").fetchone()[0]
    except sqlite3.Error:
        return 0


def test_resume_after_sigkill_loses_and_doubles_nothing(tmp_path):
    cfg = _config(tmp_path, navigators=[{"name": "planner"}], chunk=10,
                  paper={"episodes": 200, "configurations": [[32, 200], [24, 100]]})
    out = tmp_path / "killed"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parents[2])}
    proc = subprocess.Popen([sys.executable, "-m", "assure", "run-campaign", "--config",
                             str(cfg), "--out", str(out), "--workers", "1"], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300  # a loaded machine imports and plans slowly
    while _units_in(out / "campaign.sqlite") < 3 and time.time() < deadline:
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    stored = _units_in(out / "campaign.sqlite")
    total = 40 + 3  # two paper configurations of 20 units, the 30-layout suite in 3
    assert 3 <= stored < total, "the kill should land part-way"
    resumed = run_campaign(cfg, out=out, workers=1)
    fresh = run_campaign(cfg, out=tmp_path / "fresh", workers=1)
    assert resumed.n_units_run == total - stored
    assert _strip(resumed.results) == _strip(fresh.results)
    assert sum(r["episodes"] for r in resumed.results["runs"]) == 430
