"""A re-run of a finished campaign writes no safety case again, unless a file of it changed."""

from __future__ import annotations

from pathlib import Path

import yaml

from assure.campaign.run import run_campaign
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite

CASE = ("evidence.json", "junit.xml", "report.html", "summary.md", "argument.gsn.yaml")


def _config(tmp_path: Path) -> Path:
    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 6, 20, 5).layouts())
    cfg = {"name": "tiny", "root": ".", "seed": 1, "max_steps": 100, "chunk": 20,
           "navigators": [{"name": "heuristic"}],
           "paper": {"episodes": 20, "configurations": [[12, 10]]},
           "suites": [{"name": "tiny", "file": "tiny.json"}], "output": "out"}
    path = tmp_path / "campaign.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def _stamps(out: Path) -> dict[str, int]:
    return {name: (out / name).stat().st_mtime_ns for name in CASE}


def test_a_finished_campaign_keeps_its_case_and_a_changed_file_is_written_again(tmp_path):
    cfg, out = _config(tmp_path), tmp_path / "o"
    run_campaign(cfg, out=out)
    first, evidence = _stamps(out), (out / "evidence.json").read_bytes()
    run_campaign(cfg, out=out)
    assert _stamps(out) == first  # nothing rewritten: not even evidence.json's date
    assert (out / "evidence.json").read_bytes() == evidence
    (out / "report.html").write_text("edited")
    run_campaign(cfg, out=out)
    assert (out / "report.html").read_text() != "edited"
    assert _stamps(out)["evidence.json"] != first["evidence.json"]  # the whole case again
    (out / "summary.md").unlink()
    run_campaign(cfg, out=out)
    assert (out / "summary.md").is_file()


def test_a_finished_campaign_keeps_its_results_json_and_an_edited_one_is_written_again(
        tmp_path):
    cfg, out = _config(tmp_path), tmp_path / "o"
    run_campaign(cfg, out=out)
    results = out / "results.json"
    first, stamp = results.read_bytes(), results.stat().st_mtime_ns
    run_campaign(cfg, out=out)
    assert results.stat().st_mtime_ns == stamp  # the same results: not serialised again
    results.write_bytes(first.replace(b'"tiny"', b'"forged"', 1))
    run_campaign(cfg, out=out)
    assert results.read_bytes() == first  # an edited file: the campaign's own bytes again
    results.unlink()
    run_campaign(cfg, out=out)
    assert results.read_bytes() == first


def test_results_that_change_are_written(tmp_path):
    cfg, out = _config(tmp_path), tmp_path / "o"
    run_campaign(cfg, out=out)
    first = (out / "results.json").read_bytes()
    cfg.write_text(cfg.read_text().replace("episodes: 20", "episodes: 25"))
    run_campaign(cfg, out=out)
    assert (out / "results.json").read_bytes() != first
